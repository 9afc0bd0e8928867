//! `kanegen eval`, through the built binary: the free rigid body's mass
//! matrix and accelerations against hand-written formulas, and the errors
//! (missing and unexpected names, non-numbers, bad JSON, unknown models,
//! models without the uniform kernels, a mass matrix that is not positive
//! definite, a singular configuration) exit non-zero with a message and without a panic.

use serde_json::{json, Map, Value};
use std::path::PathBuf;
use std::process::Command;

/// A values file in the temporary directory, its name unique to this
/// process and test.
fn values_file(test: &str, contents: &str) -> PathBuf {
    let path =
        std::env::temp_dir().join(format!("kanegen-eval-{}-{test}.json", std::process::id()));
    std::fs::write(&path, contents).expect("values file written");
    path
}

struct Run {
    code: Option<i32>,
    stdout: String,
    stderr: String,
}

fn eval(model: &str, test: &str, contents: &str) -> Run {
    let path = values_file(test, contents);
    let out = Command::new(env!("CARGO_BIN_EXE_kanegen"))
        .args(["eval", model, "--json"])
        .arg(&path)
        .output()
        .expect("kanegen runs");
    let _ = std::fs::remove_file(&path);
    let run = Run {
        code: out.status.code(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    };
    assert!(
        !run.stderr.contains("panicked"),
        "kanegen panicked: {}",
        run.stderr
    );
    run
}

/// Fails with the error message; returns stderr.
fn eval_err(model: &str, test: &str, contents: &str) -> String {
    let r = eval(model, test, contents);
    assert!(
        r.code.is_some_and(|c| c != 0),
        "expected failure, got {:?}: {}",
        r.code,
        r.stdout
    );
    assert!(r.stdout.is_empty(), "no report on failure: {}", r.stdout);
    assert!(r.stderr.starts_with("error: "), "{}", r.stderr);
    r.stderr
}

const MASS: f64 = 2.0;
const IXX: f64 = 1.5;
const IYY: f64 = 2.5;
const IZZ: f64 = 4.0;
const G: f64 = 9.80665;
// phi, theta, psi; u, v, w; p, q, r
const ANGLES: [f64; 3] = [0.3, -0.2, 1.1];
const VEL: [f64; 3] = [1.2, -0.7, 0.4];
const RATES: [f64; 3] = [0.5, -0.8, 0.3];

/// A rigid body of mass 2 with diagonal inertia, no applied loads.
fn rigid_body_values() -> Map<String, Value> {
    let [phi, theta, psi] = ANGLES;
    let [u, v, w] = VEL;
    let [p, q, r] = RATES;
    let v = json!({
        "t": 0.0,
        "x": 10.0, "y": -3.0, "z": -100.0, "phi": phi, "theta": theta, "psi": psi,
        "u": u, "v": v, "w": w, "p": p, "q": q, "r": r,
        "m": MASS, "Ixx": IXX, "Iyy": IYY, "Izz": IZZ, "Ixy": 0, "Iyz": 0, "Ixz": 0, "g": G,
        "X": 0, "Y": 0, "Z": 0, "L": 0, "M": 0, "N": 0,
    });
    match v {
        Value::Object(m) => m,
        _ => unreachable!(),
    }
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("an array")
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect()
}

fn close(a: &[f64], b: &[f64], what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: lengths");
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            (x - y).abs() <= 1e-12 * (1.0 + y.abs()),
            "{what}[{i}]: {x} vs {y}"
        );
    }
}

/// `eval_err` on the rigid body's values with `changes` inserted.
fn rigid_body_err<const N: usize>(test: &str, changes: [(&str, Value); N]) -> String {
    let mut values = rigid_body_values();
    for (name, value) in changes {
        values.insert(name.into(), value);
    }
    eval_err(
        "rigid_body",
        test,
        &serde_json::to_string(&values).expect("json"),
    )
}

#[test]
fn rigid_body_matches_hand_formulas() {
    let text = serde_json::to_string(&rigid_body_values()).expect("json");
    let r = eval("rigid_body", "rigid_body", &text);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let out: Value = serde_json::from_str(&r.stdout).expect("the report is JSON");

    assert_eq!(out["model"], "rigid_body");
    assert_eq!(
        out["q_names"],
        json!(["x", "y", "z", "phi", "theta", "psi"])
    );
    assert_eq!(out["u_names"], json!(["u", "v", "w", "p", "q", "r"]));

    // M = diag(m, m, m, Ixx, Iyy, Izz), as rows
    let rows = out["mass_matrix"].as_array().expect("rows");
    assert_eq!(rows.len(), 6);
    let diag = [MASS, MASS, MASS, IXX, IYY, IZZ];
    for (i, row) in rows.iter().enumerate() {
        let row = numbers(row);
        let want: Vec<f64> = (0..6).map(|j| if i == j { diag[i] } else { 0.0 }).collect();
        close(&row, &want, &format!("mass_matrix row {i}"));
    }

    // torque-free Euler equations; gravity [0, 0, g] in N (z down) in body
    // axes, minus ω × v
    let [phi, theta, psi] = ANGLES;
    let [u, v, w] = VEL;
    let [p, q, r] = RATES;
    let (sf, cf, st, ct, ss, cs) = (
        phi.sin(),
        phi.cos(),
        theta.sin(),
        theta.cos(),
        psi.sin(),
        psi.cos(),
    );
    let udot = [
        r * v - q * w - G * st,
        p * w - r * u + G * sf * ct,
        q * u - p * v + G * cf * ct,
        (IYY - IZZ) * q * r / IXX,
        (IZZ - IXX) * r * p / IYY,
        (IXX - IYY) * p * q / IZZ,
    ];
    close(&numbers(&out["udot"]), &udot, "udot");
    // with a diagonal M, forcing = M u̇
    let forcing: Vec<f64> = udot.iter().zip(diag).map(|(a, m)| a * m).collect();
    close(&numbers(&out["forcing"]), &forcing, "forcing");

    // body-axis velocity to the inertial frame (3-2-1), Euler-angle rates
    let qdot = [
        ct * cs * u + (sf * st * cs - cf * ss) * v + (cf * st * cs + sf * ss) * w,
        ct * ss * u + (sf * st * ss + cf * cs) * v + (cf * st * ss - sf * cs) * w,
        -st * u + sf * ct * v + cf * ct * w,
        p + (q * sf + r * cf) * theta.tan(),
        q * cf - r * sf,
        (q * sf + r * cf) / ct,
    ];
    close(&numbers(&out["qdot"]), &qdot, "qdot");
}

#[test]
fn qualified_names_are_accepted() {
    let mut values = rigid_body_values();
    let q = values.remove("q").expect("q");
    values.insert("u.q".into(), q);
    let theta = values.remove("theta").expect("theta");
    values.insert("q.theta".into(), theta);
    let r = eval(
        "rigid_body",
        "qualified",
        &serde_json::to_string(&values).expect("json"),
    );
    assert_eq!(r.code, Some(0), "{}", r.stderr);
}

#[test]
fn missing_names_are_all_listed() {
    let mut values = rigid_body_values();
    let gone = ["t", "theta", "q", "Izz", "g", "N"];
    for k in gone {
        values.remove(k);
    }
    values.insert("thetaa".into(), json!(0.1));
    let err = eval_err(
        "rigid_body",
        "missing",
        &serde_json::to_string(&values).expect("json"),
    );
    assert!(err.contains("lacks 6 value(s)"), "{err}");
    let listed = err
        .split("needs: ")
        .nth(1)
        .and_then(|s| s.split(';').next())
        .unwrap_or_default()
        .trim();
    assert_eq!(listed, gone.join(", "), "{err}");
    assert!(err.contains("thetaa"), "misspelling named: {err}");
}

#[test]
fn unexpected_names_are_errors() {
    let err = rigid_body_err("unexpected", [("mass", json!(2.0)), ("zeta", json!(0.0))]);
    assert!(err.contains("does not take mass, zeta"), "{err}");
}

#[test]
fn values_must_be_numbers() {
    let err = rigid_body_err("numbers", [("theta", json!("0.1")), ("g", Value::Null)]);
    assert!(err.contains("not numbers"), "{err}");
    assert!(err.contains("theta") && err.contains("g (null)"), "{err}");
}

#[test]
fn bad_json_and_unreadable_files() {
    let err = eval_err("rigid_body", "bad_json", "{\"t\": 0,");
    assert!(err.contains("not valid JSON"), "{err}");
    let err = eval_err("rigid_body", "array", "[1, 2]");
    assert!(err.contains("expected a JSON object"), "{err}");

    let out = Command::new(env!("CARGO_BIN_EXE_kanegen"))
        .args(["eval", "rigid_body", "--json", "/nonexistent/values.json"])
        .output()
        .expect("kanegen runs");
    assert_ne!(out.status.code(), Some(0));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("values file /nonexistent/values.json"),
        "{err}"
    );
}

#[test]
fn unknown_model_errors_cleanly() {
    let err = eval_err("no_such_model", "unknown", "{}");
    assert!(err.contains("unknown model `no_such_model`"), "{err}");
    assert!(err.contains("rigid_body"), "known models listed: {err}");
}

#[test]
fn models_without_kane_kernels_say_what_they_lack() {
    let err = eval_err("euler_body", "euler_body", "{}");
    assert!(err.contains("cannot be evaluated"), "{err}");
    assert!(
        err.contains("mass_matrix, forcing, qdot, udot") && err.contains("rhs"),
        "{err}"
    );
}

#[test]
fn a_mass_matrix_that_is_not_positive_definite_is_an_error() {
    let err = rigid_body_err("pivot", [("Ixx", json!(-1.0))]);
    assert!(err.contains("not positive definite (pivot 3"), "{err}");
}

#[test]
fn gimbal_lock_is_a_singular_configuration_error() {
    let err = rigid_body_err("gimbal", [("theta", json!(std::f64::consts::FRAC_PI_2))]);
    assert!(
        err.contains("singular configuration (denominator 0"),
        "{err}"
    );
}

/// The generated slice interface itself: lengths are checked before any
/// kernel runs, nothing is written on error, and the adapter computes what
/// the typed kernels compute.
mod registry {
    use kanegen_kernels::registry::{find, Arguments, Evaluation, MODELS};
    use kanegen_kernels::{nlink_cart_3 as cart, KernelError};

    const Q: [f64; 4] = [0.1, 0.4, -0.3, 1.2];
    const U: [f64; 4] = [0.5, -1.0, 0.2, 0.7];
    const P: [f64; 4] = [1.5, 0.4, 0.8, 9.81];
    const I: [f64; 1] = [2.0];

    struct Buffers {
        mm: [f64; 16],
        f: [f64; 4],
        qd: [f64; 4],
        ud: [f64; 4],
    }

    fn call(q: &[f64], params: &[f64], mm_len: usize) -> (Result<(), KernelError>, Buffers) {
        let entry = find("nlink_cart_3").expect("registered");
        let evaluate = entry.evaluate.expect("uniform kernels");
        let mut b = Buffers {
            mm: [7.0; 16],
            f: [7.0; 4],
            qd: [7.0; 4],
            ud: [7.0; 4],
        };
        let args = Arguments {
            t: 0.0,
            q,
            u: &U,
            params,
            specified: &[],
            inputs: &I,
        };
        let r = evaluate(
            &args,
            &mut Evaluation {
                mass_matrix: &mut b.mm[..mm_len],
                forcing: &mut b.f,
                qdot: &mut b.qd,
                udot: &mut b.ud,
            },
        );
        (r, b)
    }

    #[test]
    fn adapter_matches_the_typed_kernels() {
        let (r, b) = call(&Q, &P, 16);
        assert_eq!(r, Ok(()));
        let m = cart::mass_matrix(0.0, &Q, &U, &P, &[], &I);
        let flat: Vec<f64> = m.iter().flatten().copied().collect();
        assert_eq!(b.mm.to_vec(), flat);
        assert_eq!(b.f, cart::forcing(0.0, &Q, &U, &P, &[], &I));
        assert_eq!(b.qd, cart::qdot(0.0, &Q, &U, &P, &[], &I));
        assert_eq!(Ok(b.ud), cart::udot(0.0, &Q, &U, &P, &[], &I));
    }

    #[test]
    fn wrong_lengths_are_errors_and_write_nothing() {
        let (r, b) = call(&Q[..3], &P, 16);
        assert_eq!(
            r,
            Err(KernelError::Length {
                argument: "q",
                expected: 4,
                got: 3
            })
        );
        assert!(b.mm.iter().chain(&b.f).all(|&x| x == 7.0));
        let (r, _) = call(&Q, &P, 15);
        assert_eq!(
            r,
            Err(KernelError::Length {
                argument: "mass_matrix",
                expected: 16,
                got: 15
            })
        );
    }

    #[test]
    fn kernel_errors_write_nothing() {
        // zero cart mass and bob mass: M is singular
        let (r, b) = call(&Q, &[0.0, 0.0, 0.8, 9.81], 16);
        assert!(
            matches!(r, Err(KernelError::NonPositivePivot { .. })),
            "{r:?}"
        );
        assert!(b
            .mm
            .iter()
            .chain(&b.f)
            .chain(&b.qd)
            .chain(&b.ud)
            .all(|&x| x == 7.0));
    }

    #[test]
    fn models_without_kane_kernels_are_listed_with_what_they_lack() {
        let euler = find("euler_body").expect("listed");
        assert!(euler.evaluate.is_none());
        assert_eq!(euler.lacks, ["mass_matrix", "forcing", "qdot", "udot"]);
        assert!(MODELS
            .iter()
            .any(|m| m.name == "rigid_body" && m.evaluate.is_some()));
    }
}

#[test]
fn a_manifest_of_another_declaration_is_stale() {
    // a root whose manifest records another declaration hash
    let root = std::env::temp_dir().join(format!("kanegen-eval-{}-root", std::process::id()));
    let dir = root.join("generated/manifests");
    std::fs::create_dir_all(&dir).expect("temp root");
    let manifest = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../generated/manifests/rigid_body.json"),
    )
    .expect("committed manifest");
    let mut m: Value = serde_json::from_str(&manifest).expect("manifest JSON");
    m["declaration_hash"] = json!("0000000000000000");
    std::fs::write(dir.join("rigid_body.json"), m.to_string()).expect("written");
    let values = values_file(
        "stale",
        &serde_json::to_string(&rigid_body_values()).expect("json"),
    );
    let out = Command::new(env!("CARGO_BIN_EXE_kanegen"))
        .args(["eval", "rigid_body", "--json"])
        .arg(&values)
        .arg("--root")
        .arg(&root)
        .output()
        .expect("kanegen runs");
    let _ = std::fs::remove_dir_all(&root);
    let _ = std::fs::remove_file(&values);
    assert_ne!(out.status.code(), Some(0));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("declaration 0000000000000000") && err.contains("regenerate and rebuild"),
        "{err}"
    );
}
