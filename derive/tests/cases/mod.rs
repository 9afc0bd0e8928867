//! The compile-fail cases of `model!` in `derive/tests/ui/`, shared by the
//! trybuild test (`derive/tests/ui.rs`) and the file door's
//! (`lang/tests/file_door.rs`), so that both run the same list.

use std::path::{Path, PathBuf};

/// Every compile-fail case under `dir` (each `.rs` file but `pass.rs`),
/// sorted; there are at least 50, one per check.
pub fn compile_fail(dir: &Path) -> Vec<PathBuf> {
    let mut cases: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "rs") && !p.ends_with("pass.rs"))
        .collect();
    cases.sort();
    assert!(cases.len() >= 50, "{} compile-fail cases", cases.len());
    cases
}
