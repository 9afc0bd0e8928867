//! The Architecture Invariants of ARCHITECTURE.md that the source tree can
//! show: which crates may depend on which, and which parts of the
//! generator each crate may name. Each test is one call-out of
//! ARCHITECTURE.md; what a call-out says is deliberately absent, the test
//! fails on finding.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ has a parent")
        .to_path_buf()
}

/// The lines of one section (`[dependencies]`) of a crate's `Cargo.toml`
/// (`""` for the workspace's), comments and blank lines dropped.
fn section(krate: &str, name: &str) -> Vec<String> {
    let path = root().join(krate).join("Cargo.toml");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    let mut inside = false;
    let mut lines = Vec::new();
    for line in text.lines().map(str::trim) {
        if line.starts_with('[') {
            inside = line == format!("[{name}]");
        } else if inside && !line.is_empty() && !line.starts_with('#') {
            lines.push(line.to_string());
        }
    }
    lines
}

/// The dependency names of a crate's `[dependencies]` (`name = …` and
/// `name.workspace = true` alike).
fn dependencies(krate: &str) -> BTreeSet<String> {
    section(krate, "dependencies")
        .iter()
        .filter_map(|l| l.split(['=', '.']).next())
        .map(|k| k.trim().to_string())
        .collect()
}

/// The `[dependencies]` line of `dep` in a crate's `Cargo.toml`.
fn dependency_line(krate: &str, dep: &str) -> String {
    section(krate, "dependencies")
        .into_iter()
        .find(|l| l.split(['=', '.']).next().map(str::trim) == Some(dep))
        .unwrap_or_default()
}

/// Every `.rs` file under a directory of the repository.
fn rust_files(dir: &str) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut pending = vec![root().join(dir)];
    while let Some(d) = pending.pop() {
        for entry in std::fs::read_dir(&d).into_iter().flatten().flatten() {
            let p = entry.path();
            if p.is_dir() {
                pending.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// The items a file's code (comments dropped) names right under the crate
/// path `prefix` (`kanegen::`): `kanegen::mechanics::System` gives
/// `mechanics`, `kanegen::{model, Expr}` both.
fn named_under(path: &Path, prefix: &str) -> BTreeSet<String> {
    let text = std::fs::read_to_string(path).unwrap_or_default();
    let ident = |s: &str| -> String {
        s.trim_start()
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect()
    };
    let mut out = BTreeSet::new();
    for line in text.lines() {
        let mut rest = line.split("//").next().unwrap_or("");
        while let Some(i) = rest.find(prefix) {
            let boundary = rest[..i]
                .chars()
                .next_back()
                .is_none_or(|c| !(c.is_alphanumeric() || c == '_'));
            rest = &rest[i + prefix.len()..];
            if !boundary {
                continue;
            }
            match rest.strip_prefix('{') {
                Some(group) => {
                    let group = group.split('}').next().unwrap_or("");
                    out.extend(group.split(',').map(ident).filter(|s| !s.is_empty()));
                }
                None => {
                    let item = ident(rest);
                    if !item.is_empty() {
                        out.insert(item);
                    }
                }
            }
        }
    }
    out
}

/// Whether any file under `dir` names one of `crates` (as `crate::` paths
/// or `use crate`), with the offending files.
fn files_naming(dir: &str, crates: &[&str]) -> Vec<String> {
    rust_files(dir)
        .iter()
        .filter(|p| {
            crates
                .iter()
                .any(|c| !named_under(p, &format!("{c}::")).is_empty())
        })
        .map(|p| p.display().to_string())
        .collect()
}

fn set(names: &[&str]) -> BTreeSet<String> {
    names.iter().map(|s| s.to_string()).collect()
}

/// Fails on a file under `dir` naming a `kanegen::` item not in `allowed`.
fn assert_names_only_of_the_generator(dir: &str, allowed: &[&str]) {
    let allowed = set(allowed);
    for f in rust_files(dir) {
        let named = named_under(&f, "kanegen::");
        let extra: Vec<&String> = named.difference(&allowed).collect();
        assert!(
            extra.is_empty(),
            "{}: names kanegen::{extra:?}",
            f.display()
        );
    }
}

#[test]
fn the_scanner_sees_what_it_is_asked_about() {
    // not vacuous: the front end does name the mechanics, and a comment
    // or a longer identifier is no use
    let lang = root().join("lang/src/interpret.rs");
    assert!(named_under(&lang, "kanegen::").contains("mechanics"));
    let tmp = std::env::temp_dir().join(format!("kanegen-arch-{}.rs", std::process::id()));
    std::fs::write(
        &tmp,
        "// kanegen::codegen\nmy_kanegen::emit();\nkanegen::{model, mechanics};\n",
    )
    .expect("a temporary file");
    let got = named_under(&tmp, "kanegen::");
    let _ = std::fs::remove_file(&tmp);
    assert_eq!(got, set(&["mechanics", "model"]));
    assert_eq!(
        dependencies("derive"),
        set(&["kanegen-lang", "proc-macro2", "quote", "syn"])
    );
}

/// The kernels crate depends on `num-traits` only (and, behind its feature,
/// nalgebra without default features), and its sources name neither `std`
/// nor `alloc`.
#[test]
fn kernels_need_no_std_and_nothing_of_ours() {
    assert_eq!(
        dependencies("generated"),
        set(&["nalgebra", "num-traits", "wide"])
    );
    // the nalgebra views and the batched kernels are opt-in features that
    // stay no_std
    for optional in ["nalgebra", "wide"] {
        let line = dependency_line("generated", optional);
        assert!(
            line.contains("default-features = false") && line.contains("optional = true"),
            "{optional} must stay optional and without default features: {line}"
        );
    }
    let offenders = files_naming("generated/src", &["std", "alloc"]);
    assert!(
        offenders.is_empty(),
        "kernels naming std or alloc: {offenders:?}"
    );
    let lib = std::fs::read_to_string(root().join("generated/src/lib.rs")).unwrap_or_default();
    assert!(lib.contains("#![no_std]"));
    assert!(
        !lib.contains("extern crate"),
        "no extern crate (alloc, std) in the kernels"
    );
}

/// The flight software depends on `libm` only; the closed loops on the
/// kernels, the flight software, the rotor data and `libm`, both
/// `#![no_std]` and naming
/// neither `std` nor `alloc`; the comparison kit depends on nothing of ours
/// (a user's tests need no generator to use it).
#[test]
fn the_no_std_crates_and_the_comparison_kit_stand_alone() {
    for krate in ["flight", "loops"] {
        let lib =
            std::fs::read_to_string(root().join(krate).join("src/lib.rs")).unwrap_or_default();
        assert!(lib.contains("#![no_std]"), "{krate} is no_std");
        let offenders = files_naming(&format!("{krate}/src"), &["std", "alloc"]);
        assert!(
            offenders.is_empty(),
            "{krate} naming std or alloc: {offenders:?}"
        );
    }
    assert_eq!(dependencies("flight"), set(&["libm"]));
    assert_eq!(
        dependencies("loops"),
        set(&[
            "kanegen-flight",
            "kanegen-kernels",
            "kanegen-rotor-data",
            "libm"
        ])
    );
    let compare = dependencies("compare");
    let ours: Vec<&String> = compare
        .iter()
        .filter(|d| d.starts_with("kanegen"))
        .collect();
    assert!(ours.is_empty(), "kanegen-compare depends on {ours:?}");
}

/// The generator never depends on the generated code, the front end or a
/// command-line crate (the command line is the binary's, in `models/`).
#[test]
fn the_generator_depends_on_no_crate_of_ours_nor_a_command_line() {
    let deps = dependencies("generator");
    let bad: Vec<&String> = deps
        .iter()
        .filter(|d| d.starts_with("kanegen") || ["clap", "indicatif"].contains(&d.as_str()))
        .collect();
    assert!(bad.is_empty(), "the generator depends on {bad:?}");
}

/// The front end never generates code: it names only the declaration API
/// (`mechanics`, `rotor`'s component for a `rotor` item, `newton` for an
/// `implicit` unknown), the model it produces (`model`) and the shared
/// types (`Node` to read a symbol); the macro links the front end
/// without its interpreter, so not the engine.
#[test]
fn the_front_end_declares_and_never_emits() {
    assert_names_only_of_the_generator(
        "lang/src",
        &[
            "mechanics",
            "rotor",
            "newton",
            "model",
            "Error",
            "Expr",
            "Context",
            "Node",
        ],
    );
    assert!(
        !dependencies("derive").contains("kanegen"),
        "the macro links the engine"
    );
    let macro_lang = dependency_line("derive", "kanegen-lang");
    assert!(
        !macro_lang.contains("build"),
        "the macro enables the interpreter: {macro_lang}"
    );
    let workspace_lang = section("", "workspace.dependencies")
        .into_iter()
        .find(|l| l.starts_with("kanegen-lang "))
        .unwrap_or_default();
    assert!(
        workspace_lang.contains("default-features = false"),
        "the workspace's kanegen-lang must leave `build` off: {workspace_lang}"
    );
    let engine = dependency_line("lang", "kanegen");
    assert!(
        engine.contains("optional = true"),
        "lang's engine must be optional: {engine}"
    );
}

/// The hand-written reference dynamics never call the engine, the front
/// end, the registered models or the generated kernels (only the shared
/// RK4 of `kanegen-loops`, which knows no model, and the comparison kit).
#[test]
fn reference_dynamics_are_independent_of_the_engine() {
    let offenders = files_naming(
        "tests/src/reference",
        &[
            "kanegen",
            "kanegen_lang",
            "kanegen_models",
            "kanegen_kernels",
        ],
    );
    assert!(
        offenders.is_empty(),
        "reference dynamics naming the engine or kernels: {offenders:?}"
    );
    for f in rust_files("tests/src/reference") {
        let loops = named_under(&f, "kanegen_loops::");
        assert!(
            loops.iter().all(|m| m == "integrate"),
            "{}: kanegen_loops::{loops:?}",
            f.display()
        );
    }
}

/// Scenarios fly the generated kernels alone: their sources name nothing
/// of the generator (their dependency tree is `scenarios/tests/dependencies.rs`'s).
#[test]
fn scenarios_name_nothing_of_the_generator() {
    assert_names_only_of_the_generator("scenarios", &[]);
}
