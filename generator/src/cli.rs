//! The `kanegen` command line, as a library: the binary in `models/` passes
//! its registry of models and the workspace root.
//!
//! - `generate [MODEL...]` derives and writes kernels, printing one row per
//!   model (name, states, operations after CSE, derivation time) with a
//!   progress bar while it works;
//! - `generate --check` writes nothing and exits non-zero naming every stale
//!   file;
//! - `explain MODEL` prints the model's equations report
//!   ([`crate::report`], the text of `docs/equations/MODEL.md`);
//! - `list` lists the models;
//! - `eval MODEL --json FILE` evaluates the compiled kernels of a model at
//!   the values in FILE and prints JSON ([`crate::evaluate`]); the
//!   evaluation itself is injected by the binary, which alone may depend on
//!   the generated crate;
//! - `simulate NAME [--out DIR]` flies a closed-loop scenario (also injected
//!   by the binary, [`Scenario`]) and writes its CSV, figures and summary;
//! - `rotor-modes` prints the linearised tip-path-plane flapping modes (per
//!   rev) of the derived rotor equations ([`crate::rotor::modes`]) for given
//!   γ, P², ε, K1 and μ, or for the documented helicopters
//!   ([`crate::rotor::data`]).

use crate::codegen::{self, GeneratedFile, ModelReport};
use crate::evaluate::{self, Evaluator};
use crate::model::Model;
use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Builds a model (its derivation).
pub type BuildFn = fn() -> Result<Model, crate::Error>;

/// One entry of the model registry.
#[derive(Clone, Copy)]
pub struct ModelEntry {
    /// Module name of the model.
    pub name: &'static str,
    /// One line about it.
    pub about: &'static str,
    /// Derives it.
    pub build: BuildFn,
}

#[derive(Parser)]
#[command(
    name = "kanegen",
    version,
    about = "Derives equations of motion symbolically and emits no_std Rust kernels"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Derive every model (or the named ones) and write its kernels.
    Generate {
        /// Models to generate (default: all).
        models: Vec<String>,
        /// Write nothing; exit non-zero if any committed file is stale.
        #[arg(long)]
        check: bool,
        /// Workspace root (default: the one this binary was built in).
        #[arg(long)]
        root: Option<PathBuf>,
    },
    /// Print a model's equations report (the Markdown of
    /// docs/equations/MODEL.md) to stdout.
    // (`--model FILE.kane` comes with the declaration front-end)
    Explain {
        /// The model (see `list`).
        model: String,
    },
    /// List the models and the scenarios.
    List,
    /// Fly a closed-loop scenario on the compiled kernels; write its CSV,
    /// figures (SVG) and summary, and print the summary.
    Simulate {
        /// The scenario (see `list`).
        name: String,
        /// Output directory (default: docs/results/NAME under the root).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Workspace root (default: the one this binary was built in).
        #[arg(long)]
        root: Option<PathBuf>,
    },
    /// Print the tip-path-plane flapping modes (eigenvalues per rev) of the
    /// derived rotor equations, for the given rotor or a documented
    /// helicopter.
    RotorModes {
        /// A documented helicopter (lynx, bo105, uh60, teeter) or `all`;
        /// overrides the rotor parameters below.
        #[arg(long)]
        helicopter: Option<String>,
        /// Lock number γ.
        #[arg(long, default_value_t = 8.0)]
        gamma: f64,
        /// Hover flapping frequency squared P² (per rev²).
        #[arg(long, default_value_t = 1.0)]
        p2: f64,
        /// Hinge offset ε = e/R.
        #[arg(long, default_value_t = 0.0)]
        epsilon: f64,
        /// Pitch–flap coupling K1 = tan δ3.
        #[arg(long, default_value_t = 0.0)]
        k1: f64,
        /// R M_β/I_β (default: a uniform blade, 3/(2(1 − ε))).
        #[arg(long)]
        mbeta: Option<f64>,
        /// Advance ratios (comma-separated).
        #[arg(long, value_delimiter = ',', default_value = "0,0.1,0.2,0.3")]
        mu: Vec<f64>,
    },
    /// Evaluate a model's compiled kernels at named values and print JSON.
    ///
    /// FILE is a JSON object of name: number pairs, the names those of the
    /// model's manifest (generated/manifests/MODEL.json): `t` and every member
    /// of its groups q, u, params, specified and inputs (a member can also be
    /// written group.name, e.g. "u.q"; required where a name is in two
    /// groups). Every name is required and no other is allowed.
    ///
    /// Prints {"model", "q_names", "u_names", "mass_matrix", "forcing",
    /// "udot", "qdot"}: the mass matrix M is row-major, an array of rows in
    /// u order; forcing f (M u̇ = f) and udot in u order, qdot in q order.
    /// Non-finite results print as null.
    #[command(verbatim_doc_comment)]
    Eval {
        /// The model (see `list`).
        model: String,
        /// The values file.
        #[arg(long, value_name = "FILE")]
        json: PathBuf,
        /// Workspace root holding generated/manifests (default: the one this
        /// binary was built in).
        #[arg(long)]
        root: Option<PathBuf>,
    },
}

/// Everything the generator produces for the given models: their files
/// (plus `lib.rs`, `registry.rs`, `real.rs` and `docs/rotor-equations.md`)
/// and reports.
pub fn generate_all(
    registry: &[ModelEntry],
    selected: &[ModelEntry],
    progress: Option<&ProgressBar>,
) -> Result<(Vec<GeneratedFile>, Vec<ModelReport>), crate::Error> {
    let mut files = Vec::new();
    let mut reports = Vec::new();
    for entry in selected {
        if let Some(p) = progress {
            p.set_message(entry.name.to_string());
        }
        let t0 = Instant::now();
        let mut model = (entry.build)()?;
        let derive_time = t0.elapsed();
        let t1 = Instant::now();
        let (fs, ops, kernel_ops) = codegen::emit_model(&model)?;
        let emit_time = t1.elapsed();
        files.extend(fs);
        // after the kernels: the report adds W = ∂q̇/∂u to the context
        files.push(crate::report::file(&mut model));
        reports.push(ModelReport {
            name: model.name.clone(),
            states: model.states,
            ops,
            kernel_ops,
            derive_time,
            emit_time,
        });
        if let Some(p) = progress {
            p.inc(1);
        }
    }
    let titles: Vec<(String, String)> = registry
        .iter()
        .map(|e| (e.name.to_string(), e.about.to_string()))
        .collect();
    files.push(codegen::lib_rs(&titles));
    let names: Vec<String> = registry.iter().map(|e| e.name.to_string()).collect();
    files.push(codegen::registry_rs(&names));
    files.push(codegen::real_rs());
    files.push(crate::c_abi::root_rs(&names));
    files.push(crate::nalgebra_views::root_rs(&names));
    files.push(crate::c_abi::umbrella_h(&names));
    files.push(crate::c_abi::common_h());
    // the derived rotor equations, printed from the symbolic result
    files.push(crate::rotor::docs::file());
    Ok((files, reports))
}

/// A closed-loop scenario the binary can fly (`simulate NAME`): it runs on
/// the compiled kernels, so it is injected by the binary like the evaluator.
#[derive(Clone, Copy)]
pub struct Scenario {
    /// Its name on the command line.
    pub name: &'static str,
    /// One line about it.
    pub about: &'static str,
    /// Runs it, writing its files (CSV, figures, summary) under the given
    /// directory; returns the summary to print.
    pub run: fn(&Path) -> Result<String, String>,
}

/// Runs the command line; returns the process exit code. `evaluator` runs
/// compiled kernels for `eval` (`None` in a binary built without them);
/// `scenarios` are what `simulate` can fly (empty without them).
pub fn main(
    registry: &[ModelEntry],
    default_root: &Path,
    evaluator: Option<Evaluator>,
    scenarios: &[Scenario],
) -> i32 {
    let cli = Cli::parse();
    match run(cli, registry, default_root, evaluator, scenarios) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e}");
            1
        }
    }
}

/// The text `rotor-modes` prints: one eigenvalue table per rotor and μ.
pub fn rotor_modes(
    helicopter: Option<&str>,
    gamma: f64,
    p2: f64,
    epsilon: f64,
    k1: f64,
    mbeta: Option<f64>,
    mu: &[f64],
) -> Result<String, crate::Error> {
    use crate::rotor::{data, modes};
    let model = modes::FlapModel::new();
    let mut rotors: Vec<(String, modes::FlapParameters)> = Vec::new();
    match helicopter {
        None => rotors.push((
            format!("γ = {gamma}, P² = {p2}, ε = {epsilon}, K1 = {k1}"),
            modes::FlapParameters {
                gamma,
                p2,
                epsilon,
                k1,
                mbeta: mbeta.unwrap_or(1.5 / (1.0 - epsilon)),
                mu: 0.0,
            },
        )),
        Some(name) => {
            let chosen: Vec<&data::Helicopter> = if name == "all" {
                data::HELICOPTERS.iter().collect()
            } else {
                vec![data::find(name).ok_or_else(|| crate::Error::UnknownModel {
                    name: name.to_string(),
                    known: data::HELICOPTERS
                        .iter()
                        .map(|h| h.name)
                        .collect::<Vec<_>>()
                        .join(", "),
                })?]
            };
            for h in chosen {
                let base = modes::FlapParameters {
                    gamma: h.lock_number(),
                    p2: 1.0,
                    epsilon: h.get("epsilon"),
                    k1: h.get("K1"),
                    mbeta: h.mbeta(),
                    mu: 0.0,
                };
                // the spring that gives P² = 1, against the data set's spring
                let k0 = model.matrices(&base).kbeta;
                let p = modes::FlapParameters {
                    p2: 1.0 + h.kbeta() - k0,
                    ..base
                };
                rotors.push((
                    format!(
                        "{} ({} rotor): γ = {:.3}, P² = {:.4}, ε = {}, K1 = {}",
                        h.title, h.rotor, p.gamma, p.p2, p.epsilon, p.k1
                    ),
                    p,
                ));
            }
        }
    }
    let mut out = String::new();
    for (title, p) in rotors {
        for &m in mu {
            let q = modes::FlapParameters { mu: m, ..p };
            let ev = model.modes(&q).map_err(|message| crate::Error::Model {
                model: "rotor".into(),
                message,
            })?;
            out.push_str(&format!("{title}, μ = {m}\n\n{}\n", modes::describe(&ev)));
        }
    }
    Ok(out)
}

fn unknown_model(registry: &[ModelEntry], name: &str) -> crate::Error {
    let known: Vec<&str> = registry.iter().map(|e| e.name).collect();
    crate::Error::UnknownModel {
        name: name.to_string(),
        known: known.join(", "),
    }
}

fn run(
    cli: Cli,
    registry: &[ModelEntry],
    default_root: &Path,
    evaluator: Option<Evaluator>,
    scenarios: &[Scenario],
) -> Result<i32, crate::Error> {
    match cli.command {
        Command::RotorModes {
            helicopter,
            gamma,
            p2,
            epsilon,
            k1,
            mbeta,
            mu,
        } => {
            print!(
                "{}",
                rotor_modes(helicopter.as_deref(), gamma, p2, epsilon, k1, mbeta, &mu)?
            );
            Ok(0)
        }
        Command::Simulate { name, out, root } => {
            let Some(scenario) = scenarios.iter().find(|s| s.name == name) else {
                let known: Vec<&str> = scenarios.iter().map(|s| s.name).collect();
                return Err(crate::Error::UnknownScenario {
                    name,
                    known: if known.is_empty() {
                        "none: this kanegen was built without the `simulate` feature".into()
                    } else {
                        known.join(", ")
                    },
                });
            };
            let root = root.unwrap_or_else(|| default_root.to_path_buf());
            let out = out.unwrap_or_else(|| root.join("docs").join("results").join(scenario.name));
            std::fs::create_dir_all(&out)
                .map_err(|e| crate::Error::Io(format!("{}: {e}", out.display())))?;
            let summary = (scenario.run)(&out).map_err(|message| crate::Error::Scenario {
                name: scenario.name.to_string(),
                message,
            })?;
            println!("{summary}");
            let shown = out.canonicalize().unwrap_or(out);
            println!("files written under {}", shown.display());
            Ok(0)
        }
        Command::Eval { model, json, root } => {
            if !registry.iter().any(|e| e.name == model) {
                return Err(unknown_model(registry, &model));
            }
            let evaluator = evaluator.ok_or_else(|| crate::Error::NotEvaluable {
                model: model.clone(),
                reason: "this kanegen was built without the `eval` feature".to_string(),
            })?;
            let root = root.unwrap_or_else(|| default_root.to_path_buf());
            println!("{}", evaluate::run(&root, &model, &json, evaluator)?);
            Ok(0)
        }
        Command::Explain { model } => {
            let entry = registry
                .iter()
                .find(|e| e.name == model)
                .ok_or_else(|| unknown_model(registry, &model))?;
            let mut m = (entry.build)()?;
            print!("{}", crate::report::markdown(&mut m));
            Ok(0)
        }
        Command::List => {
            for e in registry {
                println!("{:<28} {}", e.name, e.about);
            }
            for s in scenarios {
                println!("{:<28} (scenario) {}", s.name, s.about);
            }
            Ok(0)
        }
        Command::Generate {
            models,
            check,
            root,
        } => {
            let root = root.unwrap_or_else(|| default_root.to_path_buf());
            let selected: Vec<ModelEntry> = if models.is_empty() {
                registry.to_vec()
            } else {
                let mut v = Vec::new();
                for m in &models {
                    match registry.iter().find(|e| e.name == m) {
                        Some(e) => v.push(*e),
                        None => return Err(unknown_model(registry, m)),
                    }
                }
                v
            };
            let bar = ProgressBar::new(selected.len() as u64);
            bar.set_style(
                ProgressStyle::with_template("{spinner} [{bar:30}] {pos}/{len} deriving {msg}")
                    .unwrap_or_else(|_| ProgressStyle::default_bar()),
            );
            let (files, reports) = generate_all(registry, &selected, Some(&bar))?;
            bar.finish_and_clear();
            println!(
                "{:<28} {:>7} {:>10} {:>12} {:>10}",
                "model", "states", "ops (CSE)", "derive (ms)", "emit (ms)"
            );
            for r in &reports {
                println!(
                    "{:<28} {:>7} {:>10} {:>12.1} {:>10.1}",
                    r.name,
                    r.states,
                    r.ops,
                    r.derive_time.as_secs_f64() * 1e3,
                    r.emit_time.as_secs_f64() * 1e3
                );
            }
            if check {
                // partial generation cannot judge files of other models
                let mut stale = codegen::check(&root, &files);
                if !models.is_empty() {
                    stale.retain(|p| !p.ends_with("(no longer generated)"));
                }
                if stale.is_empty() {
                    println!("generated code is fresh");
                    Ok(0)
                } else {
                    eprintln!("stale generated files (run `cargo run --release -- generate`):");
                    for s in &stale {
                        eprintln!("  {s}");
                    }
                    Ok(1)
                }
            } else {
                let written =
                    codegen::write(&root, &files).map_err(|e| crate::Error::Io(e.to_string()))?;
                println!(
                    "{} file(s) written, {} unchanged",
                    written.len(),
                    files.len() - written.len()
                );
                Ok(0)
            }
        }
    }
}
