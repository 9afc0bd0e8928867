//! Regeneration without recompiling: edit a geometry value (`L_in`, the
//! inner wing segments' offset) in a copy of the MGA's declaration file and
//! run `kanegen generate --model … --out …`, the built binary, wall clock
//! from process start to exit. Target: ≤ 1 s. Every sample writes a
//! different value, so every run derives, emits and writes the crate anew
//! (checked: the run must report files written).
//!
//! `cargo bench -p kanegen-models --bench regenerate`

use std::path::PathBuf;
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The declaration, as committed.
const MGA: &str = include_str!("../kane/mga.kane");

/// A scratch directory for this process.
fn scratch() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kanegen-regenerate-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

static EDIT: AtomicUsize = AtomicUsize::new(0);

/// Writes the declaration with `L_in` changed to a value not used before.
fn edit(kane: &std::path::Path) {
    let k = EDIT.fetch_add(1, Ordering::Relaxed);
    let value = format!("L_in \"m\" = {}", 0.9 + 1e-3 * (k as f64 + 1.0));
    let text = MGA.replacen("L_in \"m\" = 0.9", &value, 1);
    assert_ne!(text, MGA, "the geometry value is in the declaration");
    std::fs::write(kane, text).expect("declaration written");
}

fn generate(kane: &std::path::Path, out: &std::path::Path) {
    let run = Command::new(env!("CARGO_BIN_EXE_kanegen"))
        .arg("generate")
        .arg("--model")
        .arg(kane)
        .arg("--out")
        .arg(out)
        .output()
        .expect("kanegen runs");
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert!(!stdout.starts_with("0 file(s) written"), "{stdout}");
}

fn main() {
    let dir = scratch();
    let (kane, out) = (dir.join("mga.kane"), dir.join("mga-kernels"));
    // one timed run printed for the record, before divan's samples
    edit(&kane);
    let t = std::time::Instant::now();
    generate(&kane, &out);
    println!(
        "edit L_in in mga.kane + kanegen generate --model … --out …: {:.0} ms wall",
        t.elapsed().as_secs_f64() * 1e3
    );
    divan::main();
    let _ = std::fs::remove_dir_all(&dir);
}

/// Edit the declaration, then regenerate the MGA's crate from it.
#[divan::bench(sample_count = 10, sample_size = 1)]
fn edit_and_generate_mga(bencher: divan::Bencher) {
    let dir = scratch();
    let (kane, out) = (dir.join("mga.kane"), dir.join("mga-kernels"));
    bencher.bench_local(|| {
        edit(&kane);
        generate(&kane, &out);
    });
}
