//! The `kanegen` command line (this crate's binary): the registry of models,
//! the evaluator and the scenarios are passed in by `main`.
//!
//! - `generate [MODEL...]` derives and writes kernels into this repository's
//!   `generated/` crate (all or nothing; orphaned generated files are
//!   removed and named), printing one row per model (name, states,
//!   operations after CSE, derivation time) with a progress bar while it
//!   works;
//! - `generate --check` writes nothing and exits non-zero naming every stale,
//!   missing or orphaned file (orphans whatever models are named);
//! - `generate [MODEL...] [--model PATH.kane...] --out DIR [--crate-name
//!   NAME] [--check]` writes (or checks) a self-contained `#![no_std]`
//!   kernels crate of those models in DIR
//!   ([`kanegen::codegen::standalone_crate`]); `--model` derives models
//!   declared in files (`kanegen_lang::load_file`), nothing compiled; a
//!   declaration error prints every `path:line:col` diagnostic and writes
//!   nothing;
//! - `list` lists the models;
//! - `eval MODEL --json FILE` evaluates the compiled kernels of a model at
//!   the values in FILE and prints JSON ([`kanegen::evaluate`]); the
//!   evaluation itself is injected by `main`, since only the binary may
//!   depend on the generated crate; `eval --model PATH.kane --json FILE`
//!   prints the same report for a model declared in a file, through its
//!   lowered programs ([`kanegen::evaluate::run_lowered`]);
//! - `describe MODEL` / `describe --model PATH.kane` prints what a values
//!   file for `eval` must hold: every name, in order, with its unit;
//! - `explain MODEL` / `explain --model PATH.kane` prints the model's
//!   equations report ([`kanegen::report`], the text of
//!   `docs/equations/MODEL.md`);
//! - `simulate NAME [--out DIR]` flies a closed-loop scenario (also injected,
//!   [`Scenario`]) and writes its CSV, figures and summary;
//! - `montecarlo SCENARIO --runs N [--seed S] [--shard K/M] [--store
//!   none|nominal|adhoc|accurate] [--out DIR]` flies a dispersion campaign
//!   (or one shard of it) and `montecarlo merge DIR... --out DIR` merges
//!   shards; `tune mga-adrc [--particles N] [--iterations N] [--seed S]
//!   [--out DIR]` tunes the MGA's inner observer (both with the `simulate`
//!   feature, through `kanegen_scenarios::montecarlo` and `kanegen_tune`);
//! - `rotor-modes` prints the linearised tip-path-plane flapping modes (per
//!   rev) of the derived rotor equations ([`kanegen::rotor::modes`]) for
//!   given γ, P², ε, K1 and μ, or for the documented helicopters
//!   ([`kanegen_rotor_data`]).

use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use kanegen::codegen::{self, ModelEntry, ModelReport};
use kanegen::evaluate::{self, Evaluator};
use kanegen::files::{self, FileSet, Problem};
use kanegen::lowered::LoweredModel;
use kanegen::model::Model;
use kanegen::Error;
use std::path::{Path, PathBuf};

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
        /// Registered models to generate (default: all, unless `--model`
        /// files are given).
        models: Vec<String>,
        /// A declaration file (`.kane`) to derive and generate, with `--out`;
        /// repeatable.
        #[arg(long = "model", value_name = "PATH.kane", requires = "out")]
        files: Vec<PathBuf>,
        /// Write nothing; exit non-zero naming every stale, missing or
        /// orphaned file.
        #[arg(long)]
        check: bool,
        /// Write a self-contained kernels crate of the models into DIR
        /// instead of this repository's `generated/` crate.
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// The self-contained crate's name (with `--out`; default: DIR's name).
        #[arg(long, value_name = "NAME", requires = "out")]
        crate_name: Option<String>,
        /// Workspace root (default: the one this binary was built in).
        #[arg(long)]
        root: Option<PathBuf>,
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
    /// Fly a dispersion campaign of seed 001's manoeuvres under ±10 %
    /// aerodynamic uncertainty (or one shard of it), or merge shards.
    Montecarlo(Montecarlo),
    /// Tune a controller by particle swarm.
    Tune {
        #[command(subcommand)]
        target: TuneTarget,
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
        #[arg(long, default_value_t = 8.0, value_parser = arg_gamma)]
        gamma: f64,
        /// Hover flapping frequency squared P² (per rev²).
        #[arg(long, default_value_t = 1.0, value_parser = arg_p2)]
        p2: f64,
        /// Hinge offset ε = e/R.
        #[arg(long, default_value_t = 0.0, value_parser = arg_epsilon)]
        epsilon: f64,
        /// Pitch–flap coupling K1 = tan δ3.
        #[arg(long, default_value_t = 0.0, value_parser = arg_k1)]
        k1: f64,
        /// R M_β/I_β (default: a uniform blade, 3/(2(1 − ε))).
        #[arg(long, value_parser = arg_mbeta)]
        mbeta: Option<f64>,
        /// Advance ratios (comma-separated).
        #[arg(long, value_delimiter = ',', default_value = "0,0.1,0.2,0.3", value_parser = arg_mu)]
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
    /// A NaN or infinite result is an error naming the kernel and entry.
    #[command(verbatim_doc_comment)]
    Eval {
        /// The registered model (see `list`).
        #[arg(required_unless_present = "file")]
        model: Option<String>,
        /// A declaration file (`.kane`) to evaluate instead, through its
        /// lowered programs (nothing compiled).
        #[arg(long = "model", value_name = "PATH.kane", conflicts_with = "model")]
        file: Option<PathBuf>,
        /// The values file.
        #[arg(long, value_name = "FILE")]
        json: PathBuf,
        /// Workspace root holding generated/manifests (default: the one this
        /// binary was built in).
        #[arg(long)]
        root: Option<PathBuf>,
    },
    /// Print what a values file for `eval` must hold: every name, in order,
    /// with its unit, grouped by kernel argument (t, q, u, params,
    /// specified, inputs).
    Describe {
        /// The registered model (see `list`).
        #[arg(required_unless_present = "file")]
        model: Option<String>,
        /// A declaration file (`.kane`) instead.
        #[arg(long = "model", value_name = "PATH.kane", conflicts_with = "model")]
        file: Option<PathBuf>,
    },
    /// Print a model's equations report (the Markdown of
    /// docs/equations/MODEL.md: frames, points, bodies, q̇ = W u + w, partial
    /// velocities, M and f with named subexpressions) to stdout.
    Explain {
        /// The registered model (see `list`).
        #[arg(required_unless_present = "file")]
        model: Option<String>,
        /// A declaration file (`.kane`) instead.
        #[arg(long = "model", value_name = "PATH.kane", conflicts_with = "model")]
        file: Option<PathBuf>,
    },
}

/// `kanegen montecarlo`: a campaign, or `merge`.
#[derive(clap::Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
struct Montecarlo {
    #[command(subcommand)]
    merge: Option<MontecarloMerge>,
    /// The manoeuvre: cobra or herbst.
    #[arg(required = true)]
    scenario: Option<String>,
    /// Runs in the whole campaign.
    #[arg(long, required = true)]
    runs: Option<usize>,
    /// Campaign seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Fly only shard K of M (1-based).
    #[arg(long, value_name = "K/M", default_value = "1/1")]
    shard: String,
    /// Fire the port store at t = 4.9 s under this SMC variant: none,
    /// nominal, adhoc or accurate.
    #[arg(long, default_value = "none")]
    store: String,
    /// Output directory (default: docs/results/montecarlo-SCENARIO under
    /// the root).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
}

#[derive(Subcommand)]
enum MontecarloMerge {
    /// Merge the shards of one campaign into the whole campaign's files.
    Merge {
        /// The shards' output directories.
        #[arg(required = true)]
        shards: Vec<PathBuf>,
        /// Output directory.
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
    },
}

#[derive(Subcommand)]
enum TuneTarget {
    /// Seed 000's morphing glide aircraft: the inner observer's (β1, β2,
    /// α1, δ1), against the paper's optimum.
    MgaAdrc {
        /// Particles in the swarm.
        #[arg(long, default_value_t = 30)]
        particles: usize,
        /// Iterations.
        #[arg(long, default_value_t = 40)]
        iterations: u64,
        /// Seed of the swarm's generator.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Output directory (default: docs/results/tune-mga-adrc under the
        /// root).
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
}

/// The declaration errors of [`load_files`]: every file's rendered
/// diagnostics, in one text.
struct Declarations(String);

/// Derives the models declared in `paths`; on any declaration error, every
/// file's rendered diagnostics (`path:line:col`, the line, the span
/// underlined), all of them in one text.
fn load_files(paths: &[PathBuf]) -> Result<Vec<Model>, Declarations> {
    let mut models = Vec::new();
    let mut errors = String::new();
    for path in paths {
        match kanegen_lang::load_file(path) {
            Ok(m) => models.push(m),
            Err(d) => errors.push_str(&d.to_string()),
        }
    }
    if errors.is_empty() {
        Ok(models)
    } else {
        Err(Declarations(errors))
    }
}

/// Prints declaration diagnostics and the summary line; the exit code.
fn declaration_errors(diagnostics: &Declarations, what: &str) -> i32 {
    eprint!("{}", diagnostics.0);
    eprintln!("error: the declaration has errors; {what}");
    1
}

/// A registered model by name.
fn registered(registry: &[ModelEntry], name: &str) -> Result<ModelEntry, Error> {
    registry
        .iter()
        .find(|e| e.name == name)
        .copied()
        .ok_or_else(|| unknown_model(registry, name))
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
    match run(
        Cli::parse().command,
        registry,
        default_root,
        evaluator,
        scenarios,
    ) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e}");
            1
        }
    }
}

/// Runs `montecarlo` (a campaign of `kanegen_scenarios::montecarlo`, or
/// the merge of its shards); the text to print. Results go under
/// `root/docs/results/` unless `--out` says otherwise.
#[cfg(feature = "simulate")]
fn montecarlo(m: Montecarlo, root: &Path) -> Result<String, Box<dyn std::error::Error>> {
    use kanegen_scenarios::montecarlo::{self as mc, Campaign, Scenario, Shard};
    if let Some(MontecarloMerge::Merge { shards, out }) = m.merge {
        return Ok(mc::run_merge(&shards, &out)?);
    }
    let scenario = Scenario::parse(m.scenario.as_deref().unwrap_or_default())?;
    let c = Campaign {
        scenario,
        runs: m.runs.unwrap_or_default(),
        seed: m.seed,
        shard: Shard::parse(&m.shard)?,
        store: mc::parse_store(&m.store)?,
    };
    let out = m.out.unwrap_or_else(|| {
        root.join("docs")
            .join("results")
            .join(format!("montecarlo-{}", scenario.name()))
    });
    Ok(mc::run_campaign(&c, &out)?)
}

/// Runs `tune` (`kanegen_tune`); the text to print.
#[cfg(feature = "simulate")]
fn tune(target: TuneTarget, root: &Path) -> Result<String, Box<dyn std::error::Error>> {
    use kanegen_tune::{self as tune, TuneSpec};
    let TuneTarget::MgaAdrc {
        particles,
        iterations,
        seed,
        out,
    } = target;
    let spec = TuneSpec {
        particles,
        iterations,
        seed,
        ..TuneSpec::DEFAULT
    };
    let out = out.unwrap_or_else(|| root.join("docs").join("results").join("tune-mga-adrc"));
    Ok(tune::run(&spec, &out)?)
}

/// Without the `simulate` feature there are no campaigns to fly.
#[cfg(not(feature = "simulate"))]
fn montecarlo(_: Montecarlo, _: &Path) -> Result<String, Box<dyn std::error::Error>> {
    Err(WITHOUT_SIMULATE.into())
}

/// Without the `simulate` feature there is nothing to tune.
#[cfg(not(feature = "simulate"))]
fn tune(_: TuneTarget, _: &Path) -> Result<String, Box<dyn std::error::Error>> {
    Err(WITHOUT_SIMULATE.into())
}

/// Why a campaign cannot run in a binary built without its scenarios.
#[cfg(not(feature = "simulate"))]
const WITHOUT_SIMULATE: &str = "this kanegen was built without the `simulate` feature";

/// A numeric argument clap rejects: not a number, or outside its range.
#[derive(Debug)]
enum NumberError {
    /// Not a number.
    NotANumber(String),
    /// Not finite, or outside `lo..hi` (`[`/`]` closed, `(`/`)` open).
    OutOfRange {
        text: String,
        lo: f64,
        lo_closed: bool,
        hi: f64,
        hi_closed: bool,
    },
}

impl std::fmt::Display for NumberError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NotANumber(s) => write!(f, "`{s}` is not a number"),
            Self::OutOfRange {
                text,
                lo,
                lo_closed,
                hi,
                hi_closed,
            } => {
                let l = if *lo_closed { '[' } else { '(' };
                let h = if *hi_closed { ']' } else { ')' };
                write!(f, "{text} is outside the accepted range {l}{lo}, {hi}{h}")
            }
        }
    }
}

impl std::error::Error for NumberError {}

/// A finite number in the range `lo..hi` (each end open or closed as
/// `lo_closed`/`hi_closed` say): the checks of the numeric arguments, whose
/// message clap prints with a non-zero exit (`1e308` or `nan` would print
/// infinities and NaN as results otherwise).
fn finite_in(
    s: &str,
    lo: f64,
    lo_closed: bool,
    hi: f64,
    hi_closed: bool,
) -> Result<f64, NumberError> {
    let x: f64 = s
        .trim()
        .parse()
        .map_err(|_| NumberError::NotANumber(s.to_string()))?;
    let above = if lo_closed { x >= lo } else { x > lo };
    let below = if hi_closed { x <= hi } else { x < hi };
    if !x.is_finite() || !above || !below {
        return Err(NumberError::OutOfRange {
            text: s.trim().to_string(),
            lo,
            lo_closed,
            hi,
            hi_closed,
        });
    }
    Ok(x)
}
fn arg_gamma(s: &str) -> Result<f64, NumberError> {
    finite_in(s, 0.0, false, 1e3, true)
}
fn arg_p2(s: &str) -> Result<f64, NumberError> {
    finite_in(s, 0.0, false, 1e2, true)
}
fn arg_epsilon(s: &str) -> Result<f64, NumberError> {
    finite_in(s, 0.0, true, 1.0, false)
}
fn arg_k1(s: &str) -> Result<f64, NumberError> {
    finite_in(s, -1e2, true, 1e2, true)
}
fn arg_mbeta(s: &str) -> Result<f64, NumberError> {
    finite_in(s, 0.0, false, 1e2, true)
}
fn arg_mu(s: &str) -> Result<f64, NumberError> {
    finite_in(s, 0.0, true, 1.0, true)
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
) -> Result<String, Error> {
    use kanegen::rotor::modes;
    use kanegen_rotor_data as data;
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
                vec![data::find(name).ok_or_else(|| Error::UnknownModel {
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
            let ev = model.modes(&q).map_err(|e| Error::Model {
                model: "rotor".into(),
                message: e.to_string(),
            })?;
            out.push_str(&format!("{title}, μ = {m}\n\n{}\n", modes::describe(&ev)));
        }
    }
    Ok(out)
}

/// Why a scenario failed: any error of the scenario's own crate (its
/// files, trims and flights have their own typed errors, which this crate
/// does not know), boxed so the binary can print it; `Send + Sync` so a
/// scenario may fail on a worker thread.
pub type ScenarioError = Box<dyn std::error::Error + Send + Sync>;

/// A closed-loop scenario the binary can fly (`simulate NAME`). The
/// scenarios run on the compiled kernels and live downstream of this
/// crate's models, so the binary injects them ([`crate::SCENARIOS`]).
#[derive(Clone, Copy)]
pub struct Scenario {
    /// Its name on the command line.
    pub name: &'static str,
    /// One line about it.
    pub about: &'static str,
    /// Runs it, writing its files (CSV, figures, summary) under the given
    /// directory; returns the summary to print.
    pub run: fn(&Path) -> Result<String, ScenarioError>,
}

fn unknown_model(registry: &[ModelEntry], name: &str) -> Error {
    let known: Vec<&str> = registry.iter().map(|e| e.name).collect();
    Error::UnknownModel {
        name: name.to_string(),
        known: known.join(", "),
    }
}

/// `simulate NAME [--out DIR] [--root DIR]`: flies the scenario and writes
/// its CSV, figures and summary.
fn simulate(
    name: String,
    out: Option<PathBuf>,
    root: Option<PathBuf>,
    default_root: &Path,
    scenarios: &[Scenario],
) -> Result<i32, Box<dyn std::error::Error>> {
    let Some(scenario) = scenarios.iter().find(|s| s.name == name) else {
        let known: Vec<&str> = scenarios.iter().map(|s| s.name).collect();
        return Err(Error::UnknownScenario {
            name,
            known: if known.is_empty() {
                "none: this kanegen was built without the `simulate` feature".into()
            } else {
                known.join(", ")
            },
        }
        .into());
    };
    let root = root.unwrap_or_else(|| default_root.to_path_buf());
    let out = out.unwrap_or_else(|| root.join("docs").join("results").join(scenario.name));
    std::fs::create_dir_all(&out).map_err(|e| files::Error::new("create directory", &out, e))?;
    let summary = (scenario.run)(&out).map_err(|e| Error::Scenario {
        name: scenario.name.to_string(),
        message: e.to_string(),
    })?;
    println!("{summary}");
    let shown = out.canonicalize().unwrap_or(out);
    println!("files written under {}", shown.display());
    Ok(0)
}

fn run(
    command: Command,
    registry: &[ModelEntry],
    default_root: &Path,
    evaluator: Option<Evaluator>,
    scenarios: &[Scenario],
) -> Result<i32, Box<dyn std::error::Error>> {
    match command {
        Command::Montecarlo(m) => {
            println!("{}", montecarlo(m, default_root)?);
            Ok(0)
        }
        Command::Tune { target } => {
            println!("{}", tune(target, default_root)?);
            Ok(0)
        }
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
        Command::Simulate { name, out, root } => simulate(name, out, root, default_root, scenarios),
        Command::Eval {
            file: Some(file),
            json,
            ..
        } => {
            let models = match load_files(std::slice::from_ref(&file)) {
                Ok(m) => m,
                Err(d) => return Ok(declaration_errors(&d, "nothing evaluated")),
            };
            let lowered = LoweredModel::new(&models[0])?;
            println!("{}", evaluate::run_lowered(&lowered, &json)?);
            Ok(0)
        }
        Command::Describe { model, file } => {
            let built = match (file, model) {
                (Some(file), _) => match load_files(std::slice::from_ref(&file)) {
                    Ok(mut m) => m.remove(0),
                    Err(d) => return Ok(declaration_errors(&d, "nothing described")),
                },
                (None, Some(name)) => (registered(registry, &name)?.build)()?,
                (None, None) => return Err(unknown_model(registry, "").into()),
            };
            let lowered = LoweredModel::new(&built)?;
            print!("{}", evaluate::describe(&evaluate::manifest_of(&lowered)?)?);
            Ok(0)
        }
        Command::Explain { model, file } => {
            let mut built = match (file, model) {
                (Some(file), _) => match load_files(std::slice::from_ref(&file)) {
                    Ok(mut m) => m.remove(0),
                    Err(d) => return Ok(declaration_errors(&d, "nothing explained")),
                },
                (None, Some(name)) => (registered(registry, &name)?.build)()?,
                (None, None) => return Err(unknown_model(registry, "").into()),
            };
            let layout = if registry.iter().any(|e| e.name == built.name) {
                kanegen::files::Layout::workspace()
            } else {
                kanegen::files::Layout::standalone(&built.name)
            };
            print!("{}", kanegen::report::markdown(&layout, &mut built));
            Ok(0)
        }
        Command::Eval {
            model: None,
            file: None,
            ..
        } => Err(unknown_model(registry, "").into()),
        Command::Eval {
            model: Some(model),
            json,
            root,
            ..
        } => {
            if !registry.iter().any(|e| e.name == model) {
                return Err(unknown_model(registry, &model).into());
            }
            let evaluator = evaluator.ok_or_else(|| Error::NotEvaluable {
                model: model.clone(),
                reason: "this kanegen was built without the `eval` feature".to_string(),
            })?;
            let root = root.unwrap_or_else(|| default_root.to_path_buf());
            println!("{}", evaluate::run(&root, &model, &json, evaluator)?);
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
            files,
            check,
            out,
            crate_name,
            root,
        } => {
            let selected: Vec<ModelEntry> = if models.is_empty() && files.is_empty() {
                registry.to_vec()
            } else {
                let mut v = Vec::new();
                for m in &models {
                    v.push(registered(registry, m)?);
                }
                v
            };
            // the declaration files first: a mistake writes nothing
            let from_files = match load_files(&files) {
                Ok(m) => m,
                Err(d) => return Ok(declaration_errors(&d, "nothing written")),
            };
            let bar = ProgressBar::new(selected.len() as u64);
            bar.set_style(
                ProgressStyle::with_template("{spinner} [{bar:30}] {pos}/{len} deriving {msg}")
                    .unwrap_or_else(|_| ProgressStyle::default_bar()),
            );
            let mut progress = |i: usize, name: &str| {
                bar.set_position(i as u64);
                bar.set_message(name.to_string());
            };
            match out {
                Some(dir) => {
                    let name = match crate_name {
                        Some(n) => n,
                        None => dir
                            .file_name()
                            .map(|n| n.to_string_lossy().into_owned())
                            .unwrap_or_default(),
                    };
                    let mut built = Vec::new();
                    for (i, e) in selected.iter().enumerate() {
                        progress(i, e.name);
                        built.push((e.build)()?);
                    }
                    built.extend(from_files);
                    let set = codegen::standalone_crate(&mut built, &name)?;
                    bar.finish_and_clear();
                    let what = format!("crate `{name}` in {}", dir.display());
                    let mut args: Vec<String> = models.clone();
                    args.extend(files.iter().map(|f| format!("--model {}", f.display())));
                    let fix = format!(
                        "run `kanegen generate {} --out {}`",
                        args.join(" "),
                        dir.display()
                    );
                    Ok(finish(&dir, &set, check, &what, &fix)?)
                }
                None => {
                    let root = root.unwrap_or_else(|| default_root.to_path_buf());
                    let generation = codegen::generate_all(registry, &selected, &mut progress)?;
                    bar.finish_and_clear();
                    print_reports(&generation.reports);
                    let fix = "run `cargo run --release -- generate`";
                    Ok(finish(
                        &root,
                        &generation.files,
                        check,
                        "generated code",
                        fix,
                    )?)
                }
            }
        }
    }
}

/// The rows `generate` prints, one per model.
fn print_reports(reports: &[ModelReport]) {
    println!(
        "{:<28} {:>7} {:>10} {:>12} {:>10}",
        "model", "states", "ops (CSE)", "derive (ms)", "emit (ms)"
    );
    for r in reports {
        println!(
            "{:<28} {:>7} {:>10} {:>12.1} {:>10.1}",
            r.name,
            r.states,
            r.ops,
            r.derive_time.as_secs_f64() * 1e3,
            r.emit_time.as_secs_f64() * 1e3
        );
    }
}

/// Checks (`check`) or writes the file set under `root`; the exit code.
fn finish(root: &Path, set: &FileSet, check: bool, what: &str, fix: &str) -> Result<i32, Error> {
    if check {
        let problems: Vec<Problem> = files::check(root, set);
        if problems.is_empty() {
            println!("{what} is fresh");
            Ok(0)
        } else {
            eprintln!("stale generated files ({fix}):");
            for p in &problems {
                eprintln!("  {p}");
            }
            Ok(1)
        }
    } else {
        let written = files::write(root, set)?;
        for r in &written.removed {
            println!("removed {r} (no longer generated)");
        }
        println!(
            "{} file(s) written, {} unchanged, {} orphan(s) removed",
            written.written.len(),
            written.unchanged,
            written.removed.len()
        );
        Ok(0)
    }
}
