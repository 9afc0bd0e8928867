//! Random points for a registered model's kernels, and the compiled
//! kernels' values there: what the CasADi, SymPy and interpreter tests
//! (`tests/tests/{casadi,sympy,interpreter}.rs`) each compare against.
//!
//! - [`draw`] and [`draw_values`]: one value per argument group (positive
//!   parameters over two decades, small specified functions, t in [0, 10]);
//! - [`arguments`] and [`evaluate_compiled`]: M (row-major), f, q̇ and u̇ of
//!   the compiled kernels through the generated registry's `evaluate`;
//! - [`expected_values`]: every kernel's values at a point, the compiled
//!   ones where the registry reaches them;
//! - [`python_with`]: the Python the peers' tests run (`$KANEGEN_PYTHON`,
//!   else the peers' venv `benches/peers/.venv`), if it imports a module
//!   ([`python_or_skip`]: or the test says it is skipped),
//!   and [`run_python`], one of `tests/python/`'s scripts on a request.

use crate::reference::TestRng;
use kanegen::emit::{emit_kernel, CompositeSpec, KernelSpec};
use kanegen::lower::Program;
use kanegen::model::Model;
use kanegen_kernels::registry;
use kanegen_kernels::registry::{Arguments, Evaluate, Evaluation, ModelKernels};
use kanegen_kernels::KernelError;
use std::collections::btree_map::Entry;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Values of one argument group for one point: positive parameters over two
/// decades (masses, lengths, inertias, g), specified functions in
/// [−0.5, 0.5], t in [0, 10], `solve`'s `m` diagonally dominant (diagonal
/// in [2n, 2n + 1]), anything else in [−1, 1].
pub fn draw(rng: &mut TestRng, arg: &str, n: usize) -> Vec<f64> {
    // `solve`'s M (side × side, row-major): diagonally dominant, so that
    // it is regular (and, read symmetrically, positive definite)
    let side = (n as f64).sqrt() as usize;
    (0..n)
        .map(|k| match arg {
            "m" if k / side == k % side => 2.0 * side as f64 + rng.uniform(0.0, 1.0),
            "params" => 10f64.powf(rng.uniform(-1.0, 1.0)),
            "specified" => rng.uniform(-0.5, 0.5),
            "t" => rng.uniform(0.0, 10.0),
            _ => rng.uniform(-1.0, 1.0),
        })
        .collect()
}

/// One point for a model's kernels: a value per argument name, shared by
/// the kernels that take it, drawn in the kernels' order by [`draw`].
pub fn draw_values<'a>(
    rng: &mut TestRng,
    kernels: impl IntoIterator<Item = &'a KernelSpec>,
) -> BTreeMap<String, Vec<f64>> {
    let mut values = BTreeMap::new();
    let mut solve_args = Vec::new();
    for k in kernels {
        for a in &k.args {
            let n = if a.scalar { 1 } else { a.symbols.len() };
            if SOLVE_ARGS.contains(&a.name.as_str()) {
                solve_args.push((a.name.clone(), n));
            } else if !values.contains_key(&a.name) {
                let v = draw(rng, &a.name, n);
                values.insert(a.name.clone(), v);
            }
        }
    }
    // `solve`'s m and f from a stream of their own, seeded by this point's
    // other values: adding `solve` to a model leaves its other draws as
    // they were
    let seed = values
        .values()
        .flatten()
        .fold(0x5eed_u64, |h, x| h.rotate_left(7) ^ x.to_bits());
    let mut own = TestRng::new(seed);
    for (name, n) in solve_args {
        if let Entry::Vacant(slot) = values.entry(name) {
            let v = draw(&mut own, slot.key(), n);
            slot.insert(v);
        }
    }
    values
}

/// The arguments of the `solve` kernel (a given M and f).
const SOLVE_ARGS: [&str; 2] = ["m", "f"];

/// The registry's arguments at a point of [`draw_values`]' values,
/// borrowing them (a group no kernel takes is empty; t is 0 if none takes
/// it).
pub fn arguments(values: &BTreeMap<String, Vec<f64>>) -> Arguments<'_> {
    let v = |n: &str| values.get(n).map_or(&[][..], Vec::as_slice);
    Arguments {
        t: v("t").first().copied().unwrap_or(0.0),
        q: v("q"),
        u: v("u"),
        params: v("params"),
        specified: v("specified"),
        inputs: v("inputs"),
    }
}

/// The compiled kernels' M (row-major), f, q̇ and u̇ at a point, in that
/// order (the order of their names in the registry's `Evaluation`).
pub fn evaluate_compiled(
    compiled: &ModelKernels,
    evaluate: Evaluate,
    point: &Arguments<'_>,
) -> Result<[Vec<f64>; 4], KernelError> {
    let n = compiled.n_u;
    let (mut m, mut f, mut qd, mut ud) = (
        vec![0.0; n * n],
        vec![0.0; n],
        vec![0.0; compiled.n_q],
        vec![0.0; n],
    );
    let mut out = Evaluation {
        mass_matrix: &mut m,
        forcing: &mut f,
        qdot: &mut qd,
        udot: &mut ud,
    };
    evaluate(point, &mut out)?;
    Ok([m, f, qd, ud])
}

/// What a model's kernels return at a point, by kernel name: each lowered
/// program's values, M, f, q̇ and u̇ those of the compiled kernels where the
/// registry reaches them, and each composite whose parts all have values,
/// the parts' concatenation. `None` where a program fails (a non-positive
/// pivot: draw another point).
pub fn expected_values(
    programs: &[(&KernelSpec, Program)],
    composites: &[CompositeSpec],
    compiled: Option<(&ModelKernels, Evaluate)>,
    values: &BTreeMap<String, Vec<f64>>,
) -> Option<BTreeMap<String, Vec<f64>>> {
    let mut want = BTreeMap::new();
    for (k, p) in programs {
        let flat: Vec<f64> = k
            .args
            .iter()
            .flat_map(|a| values[&a.name].clone())
            .collect();
        want.insert(k.name.clone(), p.eval(&flat).ok()?);
    }
    if let Some((c, evaluate)) = compiled {
        let [m, f, qd, ud] = evaluate_compiled(c, evaluate, &arguments(values))
            .expect("the interpreter's pivots were positive");
        want.insert("mass_matrix".into(), m);
        want.insert("forcing".into(), f);
        want.insert("qdot".into(), qd);
        want.insert("udot".into(), ud);
    }
    for comp in composites {
        let parts: Option<Vec<Vec<f64>>> =
            comp.parts.iter().map(|p| want.get(p).cloned()).collect();
        if let Some(parts) = parts {
            want.insert(comp.name.clone(), parts.concat());
        }
    }
    Some(want)
}

/// The argument values of one point ([`draw_values`]) and what the kernels
/// return there ([`expected_values`]).
pub struct ValidPoint {
    /// A value per argument name.
    pub values: BTreeMap<String, Vec<f64>>,
    /// The expected values, by kernel name.
    pub want: BTreeMap<String, Vec<f64>>,
}

/// `n` points of model `model` at which every program evaluates, drawn in
/// turn by [`draw_values`] (a point where a program fails, a non-positive
/// pivot, is drawn again); panics, naming the model, after 5000 draws.
pub fn valid_points(
    rng: &mut TestRng,
    model: &str,
    programs: &[(&KernelSpec, Program)],
    composites: &[CompositeSpec],
    compiled: Option<(&ModelKernels, Evaluate)>,
    n: usize,
) -> Vec<ValidPoint> {
    let mut points = Vec::new();
    let mut tries = 0;
    while points.len() < n {
        tries += 1;
        assert!(tries < 5000, "{model}: no valid points");
        let values = draw_values(rng, programs.iter().map(|(k, _)| *k));
        if let Some(want) = expected_values(programs, composites, compiled, &values) {
            points.push(ValidPoint { values, want });
        }
    }
    points
}

/// For each registered model, derived: `each(name, model, programs,
/// points)` with the lowered programs of the kernels `include` keeps and
/// `n` of their [`valid_points`], drawn from one generator seeded `seed`
/// (in registry order).
pub fn for_each_model(
    seed: u64,
    include: impl Fn(&KernelSpec) -> bool,
    n: usize,
    mut each: impl FnMut(&str, &Model, &[(&KernelSpec, Program)], Vec<ValidPoint>),
) {
    let mut rng = TestRng::new(seed);
    for entry in kanegen_models::REGISTRY {
        let model = (entry.build)().expect("derives");
        let programs: Vec<_> = model
            .kernels
            .iter()
            .filter(|k| include(k))
            .map(|k| (k, emit_kernel(&model.ctx, k).expect("emits").program))
            .collect();
        let compiled = registry::find(entry.name).and_then(|c| c.evaluate.map(|e| (c, e)));
        let points = valid_points(
            &mut rng,
            entry.name,
            &programs,
            &model.composites,
            compiled,
            n,
        );
        each(entry.name, &model, &programs, points);
    }
}

/// `$KANEGEN_PYTHON`, else the peers' venv (`benches/peers/.venv`, made by
/// `benches/peers/setup.sh`), if it can `import` the given modules
/// (`"casadi"`, `"sympy, mpmath"`).
pub fn python_with(modules: &str) -> Option<PathBuf> {
    let candidates: Vec<PathBuf> = match std::env::var_os("KANEGEN_PYTHON") {
        Some(p) => vec![PathBuf::from(p)],
        None => vec![kanegen_models::workspace_root().join("benches/peers/.venv/bin/python")],
    };
    candidates.into_iter().find(|p| {
        Command::new(p)
            .args(["-c", &format!("import {modules}")])
            .output()
            .map(|o| o.status.success())
            .unwrap_or(false)
    })
}

/// [`python_with`] for a peer's test: `None` (after saying the test is
/// skipped) where no Python imports `modules`, unless
/// `$KANEGEN_REQUIRE_CASADI` is set, then a panic naming `peer`.
pub fn python_or_skip(modules: &str, peer: &str) -> Option<PathBuf> {
    let python = python_with(modules);
    if python.is_none() {
        if std::env::var_os("KANEGEN_REQUIRE_CASADI").is_some() {
            panic!("KANEGEN_REQUIRE_CASADI is set but no Python with {peer} was found (run benches/peers/setup.sh)");
        }
        println!(
            "skipped: no Python with {peer} (run benches/peers/setup.sh, or set KANEGEN_PYTHON)"
        );
    }
    python
}

/// Why a peer script gave no result.
#[derive(Debug, thiserror::Error)]
pub enum PythonError {
    /// The request could not be written or Python not started.
    #[error("{script}: {source}")]
    Io {
        /// The script.
        script: String,
        /// Why.
        source: std::io::Error,
    },
    /// The script failed (its stderr).
    #[error("{script} failed: {stderr}")]
    Failed {
        /// The script.
        script: String,
        /// What it printed on stderr.
        stderr: String,
    },
    /// The script's output is not JSON.
    #[error("{script}: its result is not JSON: {source}")]
    NotJson {
        /// The script.
        script: String,
        /// Why.
        source: serde_json::Error,
    },
}

/// [`run_python`] on the request `{"models": models}`, its JSON result
/// parsed.
pub fn python_models(
    python: &Path,
    script: &str,
    models: serde_json::Value,
) -> Result<serde_json::Value, PythonError> {
    let request = serde_json::json!({ "models": models }).to_string();
    let output = run_python(python, script, &request)?;
    serde_json::from_slice(&output).map_err(|source| PythonError::NotJson {
        script: script.to_string(),
        source,
    })
}

/// Runs `tests/python/<script>` with `python` on a JSON request (written to
/// a temporary file, removed after): `python script <root> <request>`;
/// its stdout (a JSON result) when it succeeds.
pub fn run_python(python: &Path, script: &str, request_json: &str) -> Result<Vec<u8>, PythonError> {
    let io = |source| PythonError::Io {
        script: script.to_string(),
        source,
    };
    let output = run_script(python, script, request_json).map_err(io)?;
    if !output.status.success() {
        return Err(PythonError::Failed {
            script: script.to_string(),
            stderr: String::from_utf8_lossy(&output.stderr).into_owned(),
        });
    }
    Ok(output.stdout)
}

fn run_script(
    python: &Path,
    script: &str,
    request_json: &str,
) -> std::io::Result<std::process::Output> {
    let dir = std::env::temp_dir().join(format!(
        "kanegen-{}-{}",
        script.trim_end_matches(".py"),
        std::process::id()
    ));
    std::fs::create_dir_all(&dir)?;
    let request = dir.join("request.json");
    std::fs::write(&request, request_json)?;
    let root = kanegen_models::workspace_root();
    let output = Command::new(python)
        .arg(root.join("tests/python").join(script))
        .arg(&root)
        .arg(&request)
        .env("PYTHONDONTWRITEBYTECODE", "1")
        .output();
    let _ = std::fs::remove_dir_all(&dir);
    output
}
