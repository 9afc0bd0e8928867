//! kanegen's CasADi models (`generated/casadi/<model>.py`) against the Rust
//! kernels: every kernel of every registered model, at random points,
//! through Python and CasADi.
//!
//! Expected values: the compiled kernels through the generated registry for
//! `mass_matrix`, `forcing`, `qdot`, `udot` (and `rhs` = [q̇; u̇]); the
//! lowered program (`Program::eval`, which the emitted Rust computes
//! operation for operation, checked by `interpreter.rs`) for the others.
//!
//! Needs Python with `casadi`: `$KANEGEN_PYTHON`, else the peers' venv
//! `benches/peers/.venv` (made by `benches/peers/setup.sh`). Without one the
//! test says so and passes, unless `KANEGEN_REQUIRE_CASADI` is set (as in
//! `.ci/run`, which installs the venv).

use kanegen::emit::KernelSpec;
use kanegen_compare::Worst;
use kanegen_tests::kernel_points::{for_each_model, python_models, python_or_skip, ValidPoint};
use std::collections::BTreeMap;

const POINTS: usize = 12;

struct Case {
    kernel: String,
    args: Vec<Vec<f64>>,
    want: Vec<f64>,
}

#[test]
fn casadi_models_evaluate_equal_to_the_rust_kernels() {
    let Some(py) = python_or_skip("casadi", "casadi") else {
        return;
    };
    let mut request = BTreeMap::new();
    let mut cases: BTreeMap<String, Vec<Case>> = BTreeMap::new();
    for_each_model(
        0xca5a_d100,
        |_| true,
        POINTS,
        |name, model, programs, points| {
            let mut model_cases = Vec::new();
            for ValidPoint { values, mut want } in points {
                let args_of = |k: &KernelSpec| -> Vec<Vec<f64>> {
                    k.args.iter().map(|a| values[&a.name].clone()).collect()
                };
                let mut point: Vec<Case> = programs
                    .iter()
                    .map(|(k, _)| Case {
                        kernel: k.name.clone(),
                        args: args_of(k),
                        want: want.remove(&k.name).expect("evaluated"),
                    })
                    .collect();
                for comp in &model.composites {
                    // a composite takes its first part's arguments
                    let (first, _) = programs
                        .iter()
                        .find(|(k, _)| k.name == comp.parts[0])
                        .expect("part");
                    point.push(Case {
                        kernel: comp.name.clone(),
                        args: args_of(first),
                        want: want.remove(&comp.name).expect("parts evaluated"),
                    });
                }
                model_cases.extend(point);
            }
            let mut kernels: BTreeMap<String, Vec<Vec<Vec<f64>>>> = BTreeMap::new();
            for c in &model_cases {
                kernels
                    .entry(c.kernel.clone())
                    .or_default()
                    .push(c.args.clone());
            }
            request.insert(name.to_string(), kernels);
            cases.insert(name.to_string(), model_cases);
        },
    );

    let result = python_models(&py, "casadi_eval.py", serde_json::json!(request))
        .unwrap_or_else(|e| panic!("{e}"));

    let mut compared = 0;
    for (model, model_cases) in &cases {
        let mut index: BTreeMap<&str, usize> = BTreeMap::new();
        let mut worst = Worst::new();
        for c in model_cases {
            let i = index.entry(c.kernel.as_str()).or_default();
            let got = &result[model][&c.kernel][*i];
            *i += 1;
            let got: Vec<Option<f64>> = got
                .as_array()
                .unwrap_or_else(|| panic!("{model}.{}: no result", c.kernel))
                .iter()
                .map(|x| x.as_f64())
                .collect();
            assert_eq!(
                got.len(),
                c.want.len(),
                "{model}.{}: result length",
                c.kernel
            );
            let scale = c.want.iter().fold(1.0f64, |a, x| a.max(x.abs()));
            for (k, (g, w)) in got.iter().zip(&c.want).enumerate() {
                let g = g.unwrap_or(f64::NAN);
                let err = (g - w).abs() / scale;
                assert!(
                    err < 1e-9,
                    "{model}.{}[{k}]: CasADi {g} vs Rust {w} (relative {err:e})",
                    c.kernel
                );
                worst.record(err);
            }
            compared += 1;
        }
        println!(
            "{model}: CasADi vs Rust, {} kernel evaluations, worst relative difference {:.2e}",
            model_cases.len(),
            worst.value()
        );
    }
    assert!(compared > 0);
}
