//! A self-contained kernels crate (`kanegen::codegen::standalone_crate`) of
//! two registered models, written into a temporary directory outside the
//! workspace: it builds for `thumbv7em-none-eabihf` as is (with and without
//! the `c-abi` feature), depends on no path, and its check is clean right
//! after; a changed, a removed and an orphaned file are each named.
//!
//! The build shells out to cargo. Without the target installed
//! (`rustup target add thumbv7em-none-eabihf`; CI installs it) the build is
//! skipped with a note on stderr, and everything else is still checked.

use kanegen::codegen::standalone_crate;
use kanegen::files::{check, write, Problem};
use kanegen_models::REGISTRY;
use std::path::{Path, PathBuf};
use std::process::Command;

const TARGET: &str = "thumbv7em-none-eabihf";

fn models() -> Vec<kanegen::model::Model> {
    ["rigid_body", "cartesian_pendulum"]
        .iter()
        .map(|n| {
            let e = REGISTRY.iter().find(|e| e.name == *n).expect("registered");
            (e.build)().expect("derives")
        })
        .collect()
}

fn target_installed() -> bool {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let Ok(out) = Command::new(rustc).args(["--print", "sysroot"]).output() else {
        return false;
    };
    let sysroot = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
    sysroot.join("lib/rustlib").join(TARGET).is_dir()
}

fn build(dir: &Path, target_dir: &Path, features: &[&str]) {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    cmd.current_dir(dir)
        .args(["build", "--release", "--target", TARGET])
        .args(features)
        .env("CARGO_TARGET_DIR", target_dir)
        .env_remove("RUSTFLAGS")
        .env_remove("CARGO_ENCODED_RUSTFLAGS");
    let out = cmd.output().expect("cargo runs");
    assert!(
        out.status.success(),
        "cargo build {features:?} of the standalone crate failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn a_standalone_crate_builds_for_thumbv7em_and_checks_clean() {
    let base = std::env::temp_dir().join(format!("kanegen-standalone-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&base);
    let dir = base.join("my-kernels");
    let set = standalone_crate(&models(), "my-kernels").expect("a crate");

    // self-contained: registry dependencies only, every file marked generated
    let cargo_toml = &set
        .files
        .iter()
        .find(|f| f.path == "Cargo.toml")
        .expect("Cargo.toml");
    assert!(
        !cargo_toml.contents.contains("path"),
        "{}",
        cargo_toml.contents
    );
    assert!(cargo_toml.contents.contains("num-traits"));
    for f in &set.files {
        assert!(
            kanegen::files::is_generated(f.contents.as_bytes()),
            "{} carries no do-not-edit header",
            f.path
        );
        assert!(
            !f.contents.contains("generated/"),
            "{} cites this repository's paths",
            f.path
        );
    }
    for path in [
        "src/lib.rs",
        "src/real.rs",
        "src/registry.rs",
        "src/rigid_body.rs",
        "src/cartesian_pendulum.rs",
        "src/c_abi.rs",
        "src/c_abi/rigid_body.rs",
        "manifests/rigid_body.json",
        "include/kanegen.h",
        "include/kanegen/common.h",
        "include/kanegen/cartesian_pendulum.h",
        "casadi/cartesian_pendulum.py",
    ] {
        assert!(set.files.iter().any(|f| f.path == path), "no {path}");
    }

    let written = write(&dir, &set).expect("writes");
    assert_eq!(written.written.len(), set.files.len());
    if target_installed() {
        build(&dir, &base.join("target"), &[]);
        build(&dir, &base.join("target"), &["--features", "c-abi"]);
    } else {
        eprintln!(
            "note: target {TARGET} is not installed; the standalone crate's build is skipped"
        );
    }
    assert_eq!(
        check(&dir, &set),
        [],
        "the check right after writing (and building)"
    );

    // one changed file, one removed, one orphan: each is named
    let module = dir.join("src/rigid_body.rs");
    let mut text = std::fs::read_to_string(&module).expect("readable");
    text.push_str("// an edit\n");
    std::fs::write(&module, text).expect("written");
    std::fs::remove_file(dir.join("casadi/rigid_body.py")).expect("removed");
    let orphan = set
        .files
        .iter()
        .find(|f| f.path == "src/cartesian_pendulum.rs")
        .expect("a module")
        .contents
        .clone();
    std::fs::write(dir.join("src/old_model.rs"), orphan).expect("written");
    let problems = check(&dir, &set);
    let _ = std::fs::remove_dir_all(&base);
    assert_eq!(
        problems,
        [
            Problem::Stale("src/rigid_body.rs".into()),
            Problem::Missing("casadi/rigid_body.py".into()),
            Problem::Orphan("src/old_model.rs".into()),
        ]
    );
}

#[test]
fn bad_crate_names_and_duplicate_models_are_typed_errors() {
    let m = models();
    for bad in ["", "9lives", "my kernels", "ker/nels"] {
        assert!(
            matches!(
                standalone_crate(&m, bad),
                Err(kanegen::Error::CrateName { .. })
            ),
            "{bad:?} accepted"
        );
    }
    let twice = vec![
        (REGISTRY[1].build)().expect("derives"),
        (REGISTRY[1].build)().expect("derives"),
    ];
    assert!(matches!(
        standalone_crate(&twice, "k"),
        Err(kanegen::Error::DuplicateModel { .. })
    ));
}
