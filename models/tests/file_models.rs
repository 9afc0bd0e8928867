//! Models declared in files, through the built binary: `eval --model
//! kane/mga.kane` agrees with `eval mga` (the compiled kernels of the same
//! declaration) to 1e-14 relative at seeded states; `describe --model`
//! lists the committed manifest's names in order; `generate --model … --out`
//! writes a crate that `--check` finds fresh and that goes stale when the
//! declaration changes; a misspelt name fails with `path:line:col` and
//! writes nothing.

use kanegen_compare::{Comparison, Manifest, Space};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const MGA_KANE: &str = "kane/mga.kane";

fn kanegen(args: &[&str]) -> Output {
    let out = Command::new(env!("CARGO_BIN_EXE_kanegen"))
        .args(args)
        .output()
        .expect("kanegen runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("panicked"), "kanegen panicked: {stderr}");
    out
}

/// `kanegen args…`, which must succeed (its stderr shown if not).
fn kanegen_ok(args: &[&str]) -> Output {
    let out = kanegen(args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn scratch(test: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("kanegen-file-models-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

/// Every number of an `eval` report, in report order.
fn numbers(report: &serde_json::Value) -> Vec<f64> {
    let mut out = Vec::new();
    for key in ["mass_matrix", "forcing", "udot", "qdot"] {
        let flat: Vec<&serde_json::Value> = match &report[key] {
            serde_json::Value::Array(rows) if key == "mass_matrix" => rows
                .iter()
                .flat_map(|r| r.as_array().into_iter().flatten())
                .collect(),
            serde_json::Value::Array(v) => v.iter().collect(),
            other => panic!("{key}: {other}"),
        };
        // null (a non-finite result) is NaN: a failure, never a match
        out.extend(flat.iter().map(|v| v.as_f64().unwrap_or(f64::NAN)));
    }
    out
}

fn eval(args: &[&str], names: &[String], x: &[f64], file: &Path) -> Vec<f64> {
    let values: serde_json::Map<String, serde_json::Value> =
        std::iter::once(("t".to_string(), 0.3.into()))
            .chain(names.iter().zip(x).map(|(n, v)| (n.clone(), (*v).into())))
            .collect();
    std::fs::write(file, serde_json::to_string(&values).unwrap()).unwrap();
    let mut all: Vec<&str> = args.to_vec();
    all.extend(["--json", file.to_str().unwrap()]);
    let out = kanegen_ok(&all);
    numbers(&serde_json::from_slice(&out.stdout).expect("JSON report"))
}

#[test]
fn eval_of_the_file_agrees_with_the_compiled_kernels() {
    let dir = scratch("eval");
    let manifest = Manifest::load("../generated/manifests/mga.json").unwrap();
    let groups = ["q", "u", "params", "specified", "inputs"];
    let names = manifest.names(&groups).unwrap();
    let mut space = Space::from_manifest(&manifest, &groups)
        .unwrap()
        .range("u", 20.0, 40.0)
        .range("g", 9.0, 10.0);
    for n in ["M_F", "M_W", "Ix", "Iy", "Iz", "I1", "I2", "I3"] {
        space = space.range(n, 0.5, 20.0);
    }
    let space = space.rest(-1.0, 1.0);
    // six speeds and six coordinates: M 6×6, f, u̇, q̇
    let channels: Vec<String> = (0..36)
        .map(|i| format!("M[{}][{}]", i / 6, i % 6))
        .chain((0..6).map(|i| format!("f[{i}]")))
        .chain((0..6).map(|i| format!("udot[{i}]")))
        .chain((0..6).map(|i| format!("qdot[{i}]")))
        .collect();
    let file = dir.join("values.json");
    let report = Comparison::new(space, channels)
        .seed(12)
        .samples(12)
        .floor(1e-300)
        .run(
            |x| eval(&["eval", "--model", MGA_KANE], &names, x, &file),
            |x| eval(&["eval", "mga"], &names, x, &file),
        )
        .unwrap();
    report.assert_within(1e-14);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn describe_lists_the_manifest_names_in_order() {
    let out = kanegen_ok(&["describe", "--model", MGA_KANE]);
    let text = String::from_utf8_lossy(&out.stdout);
    let listed: Vec<&str> = text
        .lines()
        .filter_map(|l| {
            let mut w = l.split_whitespace();
            match (w.next(), w.next()) {
                (Some(i), Some(name)) if i.parse::<usize>().is_ok() => Some(name),
                _ => None,
            }
        })
        .collect();
    let manifest = Manifest::load("../generated/manifests/mga.json").unwrap();
    let want = manifest
        .names(&["q", "u", "params", "specified", "inputs"])
        .unwrap();
    assert_eq!(listed, want);
    assert!(
        !text.contains("L_in"),
        "baked geometry is not an input: {text}"
    );
    assert!(text.contains("Delta1_ddot [m/s^2]"), "{text}");
    // the registered model describes the same
    let registered = kanegen(&["describe", "mga"]);
    assert_eq!(registered.stdout, out.stdout);
}

#[test]
fn generate_from_a_file_then_check_then_edit() {
    let dir = scratch("generate");
    let out = dir.join("mga-kernels");
    let out_s = out.to_str().unwrap();
    kanegen_ok(&["generate", "--model", MGA_KANE, "--out", out_s]);
    assert!(out.join("src/mga.rs").is_file() && out.join("Cargo.toml").is_file());
    kanegen_ok(&["generate", "--model", MGA_KANE, "--out", out_s, "--check"]);
    // a new geometry value: the module, manifest, C ABI and CasADi go stale
    let edited = dir.join("mga.kane");
    let text = std::fs::read_to_string(MGA_KANE).unwrap();
    let changed = text.replacen("L_in \"m\" = 0.9", "L_in \"m\" = 0.95", 1);
    assert_ne!(changed, text);
    std::fs::write(&edited, changed).unwrap();
    let stale = kanegen(&[
        "generate",
        "--model",
        edited.to_str().unwrap(),
        "--out",
        out_s,
        "--check",
    ]);
    assert_eq!(stale.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&stale.stderr);
    assert!(stderr.contains("src/mga.rs"), "{stderr}");
    assert!(stderr.contains("manifests/mga.json"), "{stderr}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_misspelt_name_fails_with_its_location_and_writes_nothing() {
    let dir = scratch("typo");
    let bad = dir.join("bad.kane");
    let text = std::fs::read_to_string(MGA_KANE).unwrap();
    let line = text
        .lines()
        .position(|l| l.starts_with("point CL1 = O1 + H * B.x"))
        .expect("the declaration has CL1")
        + 1;
    std::fs::write(
        &bad,
        text.replacen("point CL1 = O1 + H * B.x", "point CL1 = O1 + Hh * B.x", 1),
    )
    .unwrap();
    let out = dir.join("never");
    for args in [
        vec![
            "generate",
            "--model",
            bad.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ],
        vec![
            "eval",
            "--model",
            bad.to_str().unwrap(),
            "--json",
            "unused.json",
        ],
        vec!["describe", "--model", bad.to_str().unwrap()],
    ] {
        let run = kanegen(&args);
        assert_eq!(run.status.code(), Some(1), "{args:?}");
        let stderr = String::from_utf8_lossy(&run.stderr);
        assert!(stderr.contains(&format!("bad.kane:{line}:18")), "{stderr}");
        assert!(stderr.contains("unknown name `Hh`"), "{stderr}");
        assert!(run.stdout.is_empty(), "{args:?}");
    }
    assert!(!out.exists());
    std::fs::remove_dir_all(&dir).unwrap();
}
