//! Every registered model's compiled kernels (`mass_matrix`, `forcing`,
//! `qdot`, `udot`, through the generated slice registry) against the
//! symbolic interpreter evaluating the same model's expressions, derived
//! afresh from its declaration, at random arguments.
//!
//! This is the check behind the regeneration workflow: change a model's
//! geometry (a sweep angle, an offset, a parameter baked or made runtime),
//! run `cargo run --release -- generate`, and this test proves the new
//! kernels compute what the new declaration says (while `freshness` proves
//! the committed files are the regenerated ones).

use kanegen::Symbol;
use kanegen_compare::Worst;
use kanegen_kernels::registry;
use kanegen_tests::kernel_points::{draw, evaluate_compiled};
use kanegen_tests::reference::TestRng;
use std::collections::HashMap;

const KERNELS: [&str; 4] = ["mass_matrix", "forcing", "qdot", "udot"];

#[test]
fn compiled_kernels_agree_with_the_interpreter() {
    let mut rng = TestRng::new(0x1a7e_4b12);
    let mut checked = 0;
    for entry in kanegen_models::REGISTRY {
        let Some(compiled) = registry::find(entry.name) else {
            panic!(
                "model `{}` is not in the generated registry: regenerate",
                entry.name
            );
        };
        let Some(evaluate) = compiled.evaluate else {
            continue; // no Kane kernels (e.g. euler_body)
        };
        let model = (entry.build)().expect("derives");
        let spec = |name: &str| {
            model
                .kernels
                .iter()
                .find(|k| k.name == name)
                .expect("Kane kernel")
        };
        let (mut worst, mut ok, mut samples) = (Worst::new(), 0, 0);
        // random inertias need not be positive definite: draw until 30
        // samples evaluate
        while ok < 30 && samples < 3000 {
            samples += 1;
            // positive parameters over two decades (masses, lengths,
            // inertias, g; products of inertia then vary in sign-free size)
            let t = rng.uniform(0.0, 10.0);
            let q = draw(&mut rng, "q", compiled.n_q);
            let u = draw(&mut rng, "u", compiled.n_u);
            let params = draw(&mut rng, "params", compiled.n_params);
            let specified = draw(&mut rng, "specified", compiled.n_specified);
            let inputs = draw(&mut rng, "inputs", compiled.n_inputs);
            let point = registry::Arguments {
                t,
                q: &q,
                u: &u,
                params: &params,
                specified: &specified,
                inputs: &inputs,
            };
            let Ok([m, f, qd, ud]) = evaluate_compiled(compiled, evaluate, &point) else {
                continue;
            };
            ok += 1;
            let compiled_values = [&m, &f, &qd, &ud];
            for (name, got) in KERNELS.iter().zip(compiled_values) {
                let k = spec(name);
                // arguments by name: a uniform kernel takes any of these
                let by_name = |name: &str| -> &[f64] {
                    match name {
                        "t" => std::slice::from_ref(&point.t),
                        "q" => point.q,
                        "u" => point.u,
                        "params" => point.params,
                        "specified" => point.specified,
                        "inputs" => point.inputs,
                        other => panic!("{}: unexpected argument {other}", entry.name),
                    }
                };
                let mut env: HashMap<Symbol, f64> = HashMap::new();
                for a in &k.args {
                    let v = by_name(&a.name);
                    assert_eq!(
                        a.symbols.len(),
                        v.len(),
                        "{}: argument {}",
                        entry.name,
                        a.name
                    );
                    env.extend(a.symbols.iter().copied().zip(v.iter().copied()));
                }
                let want = model
                    .ctx
                    .eval_many(&k.outputs, &|s| env.get(&s).copied().unwrap_or(f64::NAN));
                let scale = want.iter().fold(1.0f64, |acc, x| acc.max(x.abs()));
                for (g, w) in got.iter().zip(&want) {
                    worst.record((g - w).abs() / scale);
                }
            }
        }
        let worst = worst.value();
        println!(
            "{}: compiled vs interpreter, worst {worst:.3e} over {ok} of {samples} samples",
            entry.name
        );
        assert!(
            ok == 30,
            "{}: only {ok} positive-definite samples in {samples}",
            entry.name
        );
        assert!(
            worst < 1e-10,
            "{}: compiled kernels differ from the interpreter by {worst}",
            entry.name
        );
        checked += 1;
    }
    assert!(checked >= 7, "only {checked} models checked");
}
