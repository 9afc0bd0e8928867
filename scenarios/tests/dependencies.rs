//! Issue 15: the scenarios run on the generated kernels alone — the
//! crate's normal dependency tree (`cargo tree -p kanegen-scenarios -e
//! normal`) has no generator, no proc-macro stack (syn, and through it
//! thiserror), no command line (clap), no pretty-printer and no optimiser
//! (argmin, which lives in `kanegen-tune`).

use std::process::Command;

#[test]
fn the_scenarios_tree_has_no_generator_and_no_proc_macros() {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let manifest = concat!(env!("CARGO_MANIFEST_DIR"), "/../Cargo.toml");
    let out = Command::new(cargo)
        .args(["tree", "--offline", "--manifest-path", manifest])
        .args([
            "-p",
            "kanegen-scenarios",
            "-e",
            "normal",
            "--prefix",
            "none",
        ])
        .output()
        .expect("cargo tree runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let tree = String::from_utf8_lossy(&out.stdout);
    let crates: Vec<&str> = tree
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    assert!(crates.contains(&"kanegen-kernels"), "{tree}");
    for banned in [
        "kanegen",
        "syn",
        "clap",
        "prettyplease",
        "thiserror",
        "argmin",
    ] {
        assert!(!crates.contains(&banned), "`{banned}` in\n{tree}");
    }
}
