//! kanegen's SymPy modules (`generated/sympy/<model>.py`) against the Rust
//! kernels: every kernel the module carries, of every registered model, at
//! random points, through Python and SymPy, to 1e-12 relative (to the
//! kernel's largest value, at least 1; NaN fails).
//!
//! The module is evaluated through `equations(values)` with 30-digit
//! `sympy.Float` values: the module's own construction, in SymPy's
//! arithmetic. For every model but the helicopter (whose symbolic form
//! SymPy takes more than ten minutes to build: its automatic expansion of
//! the rotor's polynomials), the symbolic matrices `equations()` are built
//! too, checked to contain only the manifest's symbols, and evaluated at the
//! first point through `sympy.lambdify` (mpmath, 30 digits).
//!
//! Expected values: the compiled kernels through the generated registry for
//! `mass_matrix`, `forcing`, `qdot`, `udot` (and `rhs`); the lowered program
//! (`Program::eval`, which `interpreter.rs` checks against the compiled
//! code) for the others.
//!
//! Needs Python with `sympy` and `mpmath`: `$KANEGEN_PYTHON`, else the peers'
//! venv `benches/peers/.venv` (`benches/peers/setup.sh`). Without one the
//! test says so and passes, unless `KANEGEN_REQUIRE_CASADI` is set (as in
//! `.ci/run`, which installs the venv).

use kanegen::emit::KernelSpec;
use kanegen_compare::nan_max;
use kanegen_tests::kernel_points::{for_each_model, python_models, python_or_skip};
use std::collections::BTreeMap;

const POINTS: usize = 6;
const TOLERANCE: f64 = 1e-12;
/// Models whose symbolic build is too slow for a test (see the module doc).
const NUMERIC_ONLY: [&str; 1] = ["helicopter"];

/// Worst relative difference of `got` against `want` (NaN if any is NaN or
/// missing, or the lengths differ).
fn relative(got: &serde_json::Value, want: &[f64]) -> f64 {
    let Some(got) = got.as_array() else {
        return f64::NAN;
    };
    if got.len() != want.len() {
        return f64::NAN;
    }
    let scale = want
        .iter()
        .fold(1.0f64, |a, x| if x.abs() > a { x.abs() } else { a });
    let mut worst = 0.0f64;
    for (g, w) in got.iter().zip(want) {
        let g = g.as_f64().unwrap_or(f64::NAN);
        let err = (g - w).abs() / scale;
        worst = nan_max(worst, err);
    }
    worst
}

#[test]
fn sympy_modules_evaluate_equal_to_the_rust_kernels() {
    let Some(py) = python_or_skip("sympy, mpmath", "sympy") else {
        return;
    };
    let mut request = BTreeMap::new();
    // model → per point: kernel → expected values
    let mut expected: BTreeMap<String, Vec<BTreeMap<String, Vec<f64>>>> = BTreeMap::new();
    let included = |k: &KernelSpec| kanegen::sympy::included(k);
    for_each_model(0x051a_b1e5, included, POINTS, |name, _, _, points| {
        let (points, wants): (Vec<_>, Vec<_>) =
            points.into_iter().map(|p| (p.values, p.want)).unzip();
        request.insert(
            name.to_string(),
            serde_json::json!({
                "points": points,
                "symbolic": !NUMERIC_ONLY.contains(&name),
            }),
        );
        expected.insert(name.to_string(), wants);
    });

    let result = python_models(&py, "sympy_eval.py", serde_json::json!(request))
        .unwrap_or_else(|e| panic!("{e}"));

    let mut compared = 0;
    for (model, wants) in &expected {
        let mut worst = 0.0f64;
        let mut kernels = 0;
        for (i, want) in wants.iter().enumerate() {
            for (kernel, w) in want {
                let got = &result[model]["points"][i][kernel];
                let err = relative(got, w);
                assert!(
                    err <= TOLERANCE,
                    "{model}.{kernel} at point {i}: SymPy {got} vs Rust {w:?} (relative {err:e})"
                );
                worst = nan_max(worst, err);
                kernels += 1;
            }
        }
        let mut symbolic = String::from("numeric construction only");
        if let Some(s) = result[model]["symbolic"].as_object() {
            let mut worst_s = 0.0f64;
            for (kernel, w) in &wants[0] {
                let err = relative(&s[kernel], w);
                assert!(
                    err <= TOLERANCE,
                    "{model}.{kernel}: lambdified SymPy {} vs Rust {w:?} (relative {err:e})",
                    s[kernel]
                );
                worst_s = nan_max(worst_s, err);
            }
            symbolic = format!("symbolic matrices lambdified: worst {worst_s:.2e}");
        }
        println!(
            "{model}: SymPy vs Rust, {kernels} kernel evaluations, worst relative difference {worst:.2e}; {symbolic}"
        );
        compared += kernels;
    }
    assert!(compared > 0);
}
