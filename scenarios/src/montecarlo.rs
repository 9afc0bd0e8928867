//! Dispersion campaigns (`kanegen montecarlo SCENARIO --runs N [--seed S]
//! [--shard K/M] [--out DIR]`, `kanegen montecarlo merge A B ... --out DIR`):
//! N closed-loop runs of seed 001's cobra or Herbst (nominal SMC and no
//! store fired, or `--store VARIANT`: the port store fired and that
//! controller) under the paper's ±10 % random uncertainty of every aerodynamic
//! coefficient, drawn independently per run
//! (`kanegen_flight::fighter_aero::AeroUncertainty`), flown in parallel
//! (rayon) with a progress bar (indicatif).
//!
//! Run i's random stream is seeded by [`run_seed`]`(S, i)` alone, and shard
//! K of M flies the contiguous block [`shard_range`] of run indices, so
//! shards flown anywhere merge into exactly the campaign one machine flies:
//! [`write_campaign`] of the merged records writes the same bytes. Numbers
//! are written in Rust's shortest round-trip form, so reading a shard back
//! gives the very same f64s.
//!
//! Files: `campaign.csv` (scenario, runs, seed, shard), `runs.csv` (one row
//! per run: its seed and figures), `traces.csv` (α, β, μ, heading every
//! 0.1 s of every run), `summary.md` (5/50/95 % of the figures) and
//! percentile-envelope SVGs. CSV rather than Parquet: the files are small
//! (a 1000-run cobra is ≈ 10 MB of traces), diff and merge as text,
//! open in any tool, and need no arrow/parquet dependency tree
//! (`docs/campaigns.md`).

use crate::fighter::{fly_until_departure, summarise, Manoeuvre, RunSpec};
use crate::figures::{write_svg, Curve, Figure};
use kanegen_flight::smc::SmcVariant;
use rayon::prelude::*;
use std::fmt::Write as _;
use std::ops::Range;
use std::path::{Path, PathBuf};

const DEG: f64 = std::f64::consts::PI / 180.0;
/// Trace sampling: every 50th step of 2 ms (0.1 s).
const TRACE_EVERY: usize = 50;

/// What can go wrong in a campaign.
#[derive(Debug)]
pub enum CampaignError {
    /// A scenario name no campaign knows.
    UnknownScenario(String),
    /// A malformed `--shard K/M`.
    BadShard(String),
    /// A `--store` that names no SMC variant.
    BadStore(String),
    /// `merge` given no shard directories.
    NoShards,
    /// A file could not be read or written.
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A shard file is not what `write_campaign` writes.
    Parse {
        /// The file.
        path: PathBuf,
        /// 1-based line.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// Shards that do not make one campaign.
    Mismatch(String),
    /// A run failed to start (trim, controller).
    Run {
        /// Run index.
        run: usize,
        /// Why.
        message: String,
    },
    /// A figure could not be written.
    Figure(String),
}

impl std::fmt::Display for CampaignError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::UnknownScenario(s) => {
                write!(f, "unknown campaign scenario `{s}` (known: cobra, herbst)")
            }
            Self::BadShard(s) => write!(f, "bad shard `{s}`: expected K/M with 1 <= K <= M"),
            Self::BadStore(s) => {
                write!(f, "--store {s}: expected none, nominal, adhoc or accurate")
            }
            Self::NoShards => write!(f, "merge: no shard directories"),
            Self::Io { path, source } => write!(f, "{}: {source}", path.display()),
            Self::Parse {
                path,
                line,
                message,
            } => write!(f, "{}, line {line}: {message}", path.display()),
            Self::Mismatch(s) => write!(f, "the shards do not make one campaign: {s}"),
            Self::Run { run, message } => write!(f, "run {run}: {message}"),
            Self::Figure(s) => write!(f, "figure: {s}"),
        }
    }
}

impl std::error::Error for CampaignError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}

/// The scenarios a campaign can fly.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scenario {
    /// Seed 001's cobra.
    Cobra,
    /// Seed 001's Herbst manoeuvre.
    Herbst,
}

impl Scenario {
    /// By command-line name.
    pub fn parse(name: &str) -> Result<Self, CampaignError> {
        match name {
            "cobra" => Ok(Self::Cobra),
            "herbst" => Ok(Self::Herbst),
            _ => Err(CampaignError::UnknownScenario(name.into())),
        }
    }
    /// Command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Cobra => "cobra",
            Self::Herbst => "herbst",
        }
    }
    fn manoeuvre(self) -> Manoeuvre {
        match self {
            Self::Cobra => Manoeuvre::Cobra,
            Self::Herbst => Manoeuvre::Herbst,
        }
    }
}

/// Shard K of M (1-based).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// K.
    pub index: usize,
    /// M.
    pub count: usize,
}

impl Shard {
    /// The whole campaign.
    pub const ALL: Self = Self { index: 1, count: 1 };

    /// Parses `K/M`.
    pub fn parse(text: &str) -> Result<Self, CampaignError> {
        let bad = || CampaignError::BadShard(text.into());
        let (k, m) = text.split_once('/').ok_or_else(bad)?;
        let (index, count) = (
            k.trim().parse().map_err(|_| bad())?,
            m.trim().parse().map_err(|_| bad())?,
        );
        if index == 0 || index > count {
            return Err(bad());
        }
        Ok(Self { index, count })
    }
}

/// A campaign, or one shard of it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Campaign {
    /// What is flown.
    pub scenario: Scenario,
    /// Runs in the whole campaign.
    pub runs: usize,
    /// Campaign seed S.
    pub seed: u64,
    /// Which part this is.
    pub shard: Shard,
    /// `Some(variant)`: the port store is fired at t = 4.9 s and `variant`
    /// flies; `None`: the symmetric aircraft under the nominal SMC.
    pub store: Option<SmcVariant>,
}

fn variant_name(v: Option<SmcVariant>) -> &'static str {
    match v {
        None => "none",
        Some(SmcVariant::Nominal) => "nominal",
        Some(SmcVariant::AdHoc) => "adhoc",
        Some(SmcVariant::Accurate) => "accurate",
    }
}

/// Parses `--store none|nominal|adhoc|accurate` ([`Campaign::store`]).
pub fn parse_store(name: &str) -> Result<Option<SmcVariant>, CampaignError> {
    match name {
        "none" => Ok(None),
        "nominal" => Ok(Some(SmcVariant::Nominal)),
        "adhoc" => Ok(Some(SmcVariant::AdHoc)),
        "accurate" => Ok(Some(SmcVariant::Accurate)),
        _ => Err(CampaignError::BadStore(name.into())),
    }
}

/// One figure read off a record.
type Read<T> = fn(&T) -> f64;

/// SplitMix64's finaliser.
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed of run `run`'s uncertainty draw: a function of (S, i) alone.
pub fn run_seed(seed: u64, run: usize) -> u64 {
    mix(mix(seed ^ 0x9E37_79B9_7F4A_7C15).wrapping_add(run as u64))
}

/// The run indices of a shard: contiguous blocks ⌊(K−1)N/M⌋..⌊KN/M⌋.
pub fn shard_range(runs: usize, shard: Shard) -> Range<usize> {
    let at = |k: usize| k * runs / shard.count.max(1);
    at(shard.index - 1)..at(shard.index)
}

/// One trace sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TracePoint {
    /// Time, s.
    pub t: f64,
    /// α, deg.
    pub alpha: f64,
    /// β, deg.
    pub beta: f64,
    /// μ, deg.
    pub mu: f64,
    /// Flight-path heading change from the start (unwrapped), deg.
    pub heading: f64,
}

/// One run's outcome.
#[derive(Clone, Debug, PartialEq)]
pub struct RunRecord {
    /// Run index i.
    pub run: usize,
    /// Its uncertainty seed, [`run_seed`].
    pub seed: u64,
    /// Departed from controlled flight before the end (figures so far).
    pub departed: bool,
    /// Largest |β|, deg.
    pub max_beta: f64,
    /// Heading change, deg.
    pub heading_change: f64,
    /// Largest |α − α*|, deg.
    pub alpha_error: f64,
    /// RMS |α − α*|, deg.
    pub alpha_rms: f64,
    /// Largest |μ − μ*|, deg.
    pub mu_error: f64,
    /// The trace.
    pub trace: Vec<TracePoint>,
}

/// Flies one run of a campaign.
pub fn fly_run(c: &Campaign, run: usize) -> Result<RunRecord, CampaignError> {
    let spec = RunSpec {
        seed: run_seed(c.seed, run),
        ejection: c.store.is_some(),
        variant: c.store.unwrap_or(SmcVariant::Nominal),
        ..RunSpec::nominal(c.scenario.manoeuvre())
    };
    let (samples, departure) =
        fly_until_departure(&spec).map_err(|message| CampaignError::Run { run, message })?;
    let s = summarise(&samples);
    let mut trace = Vec::with_capacity(samples.len() / TRACE_EVERY + 1);
    let (mut heading, mut last) = (0.0, samples.first().map_or(0.0, |x| x.state.heading()));
    for (k, x) in samples.iter().enumerate() {
        let h = x.state.heading();
        heading += crate::fighter::wrap(h - last);
        last = h;
        if k % TRACE_EVERY == 0 {
            trace.push(TracePoint {
                t: x.t,
                alpha: x.state.alpha() / DEG,
                beta: x.state.beta() / DEG,
                mu: x.mu / DEG,
                heading: heading / DEG,
            });
        }
    }
    Ok(RunRecord {
        run,
        seed: spec.seed,
        departed: departure.is_some(),
        max_beta: s.max_abs_beta_deg,
        heading_change: s.heading_change_deg,
        alpha_error: s.max_alpha_error_deg,
        alpha_rms: s.rms_alpha_error_deg,
        mu_error: s.max_mu_error_deg,
        trace,
    })
}

/// Flies a campaign's (shard's) runs in parallel, in run order, with a
/// progress bar on a terminal when `progress`.
pub fn fly_campaign(c: &Campaign, progress: bool) -> Result<Vec<RunRecord>, CampaignError> {
    let range = shard_range(c.runs, c.shard);
    let bar = if progress {
        indicatif::ProgressBar::new(range.len() as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let records: Result<Vec<RunRecord>, CampaignError> = range
        .into_par_iter()
        .map(|i| {
            let r = fly_run(c, i);
            bar.inc(1);
            r
        })
        .collect();
    bar.finish_and_clear();
    records
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> CampaignError + '_ {
    move |source| CampaignError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Writes a campaign's files under `dir` (created): the same bytes for the
/// same campaign and records, however they were flown.
pub fn write_campaign(
    dir: &Path,
    c: &Campaign,
    records: &[RunRecord],
) -> Result<String, CampaignError> {
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    let meta = format!(
        "scenario,runs,seed,shard_index,shard_count,store\n{},{},{},{},{},{}\n",
        c.scenario.name(),
        c.runs,
        c.seed,
        c.shard.index,
        c.shard.count,
        variant_name(c.store)
    );
    let mut runs = String::from(
        "run,seed,departed,max_abs_beta_deg,heading_change_deg,max_alpha_error_deg,rms_alpha_error_deg,max_mu_error_deg\n",
    );
    let mut traces = String::from("run,t_s,alpha_deg,beta_deg,mu_deg,heading_change_deg\n");
    for r in records {
        let _ = writeln!(
            runs,
            "{},{},{},{},{},{},{},{}",
            r.run,
            r.seed,
            u8::from(r.departed),
            r.max_beta,
            r.heading_change,
            r.alpha_error,
            r.alpha_rms,
            r.mu_error
        );
        for p in &r.trace {
            let _ = writeln!(
                traces,
                "{},{},{},{},{},{}",
                r.run, p.t, p.alpha, p.beta, p.mu, p.heading
            );
        }
    }
    let summary = summary(c, records);
    for (name, text) in [
        ("campaign.csv", &meta),
        ("runs.csv", &runs),
        ("traces.csv", &traces),
        ("summary.md", &summary),
    ] {
        let path = dir.join(name);
        std::fs::write(&path, text).map_err(io(&path))?;
    }
    write_envelopes(dir, c, records)?;
    Ok(summary)
}

/// The p-th percentile (0–100) by linear interpolation between order
/// statistics; NaN if any value is NaN or there are none.
pub fn percentile(values: &[f64], p: f64) -> f64 {
    if values.is_empty() || values.iter().any(|x| x.is_nan()) {
        return f64::NAN;
    }
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    let x = p / 100.0 * (v.len() - 1) as f64;
    let (i, f) = (x.floor() as usize, x - x.floor());
    let j = (i + 1).min(v.len() - 1);
    v[i] + f * (v[j] - v[i])
}

fn summary(c: &Campaign, records: &[RunRecord]) -> String {
    let range = shard_range(c.runs, c.shard);
    let part = if c.shard.count > 1 {
        format!(
            " — shard {}/{} (runs {}..{})",
            c.shard.index, c.shard.count, range.start, range.end
        )
    } else {
        String::new()
    };
    let departed = records.iter().filter(|r| r.departed).count();
    let (flown, flag) = match c.store {
        None => ("Nominal SMC, no store fired".to_string(), String::new()),
        Some(v) => (
            format!("{v:?} SMC, the port store fired at t = 4.9 s"),
            format!(" --store {}", variant_name(c.store)),
        ),
    };
    let mut s = format!(
        "# Dispersion campaign: {} × {} runs, seed {}{part}\n\n\
         {flown}; every run draws the 18 multipliers of the aerodynamic \
         coefficients independently from 1 ± 10 % (seed of run i from (S, i) alone). \
         Generated by `kanegen montecarlo {} --runs {} --seed {}{flag}`. Runs that departed from \
         controlled flight: {departed} of {}.\n\n\
         | figure | 5 % | 50 % | 95 % |\n|---|---|---|---|\n",
        c.scenario.name(),
        c.runs,
        c.seed,
        c.scenario.name(),
        c.runs,
        c.seed,
        records.len()
    );
    let rows: [(&str, Read<RunRecord>); 5] = [
        ("max \\|β\\| (deg)", |r| r.max_beta),
        ("heading change (deg)", |r| r.heading_change),
        ("max α tracking error (deg)", |r| r.alpha_error),
        ("RMS α tracking error (deg)", |r| r.alpha_rms),
        ("max μ tracking error (deg)", |r| r.mu_error),
    ];
    for (name, f) in rows {
        let v: Vec<f64> = records.iter().map(f).collect();
        let _ = writeln!(
            s,
            "| {name} | {:.2} | {:.2} | {:.2} |",
            percentile(&v, 5.0),
            percentile(&v, 50.0),
            percentile(&v, 95.0)
        );
    }
    s
}

/// `envelope-{alpha,beta,mu,heading}.svg`: 5/50/95 % of the runs at each
/// trace instant (over the runs still flying then).
fn write_envelopes(dir: &Path, c: &Campaign, records: &[RunRecord]) -> Result<(), CampaignError> {
    if records.is_empty() {
        return Ok(());
    }
    let len = records.iter().map(|r| r.trace.len()).max().unwrap_or(0);
    let panels: [(&str, &str, Read<TracePoint>); 4] = [
        ("alpha", "Angle of attack α", |p| p.alpha),
        ("beta", "Sideslip β", |p| p.beta),
        ("mu", "Velocity-axis bank μ", |p| p.mu),
        ("heading", "Heading change", |p| p.heading),
    ];
    for (file, title, f) in panels {
        let mut bands: [Vec<(f64, f64)>; 3] = Default::default();
        for k in 0..len {
            let at: Vec<&TracePoint> = records.iter().filter_map(|r| r.trace.get(k)).collect();
            let v: Vec<f64> = at.iter().map(|p| f(p)).collect();
            let t = at[0].t;
            for (band, p) in bands.iter_mut().zip([5.0, 50.0, 95.0]) {
                band.push((t, percentile(&v, p)));
            }
        }
        let [p5, p50, p95] = bands;
        let title = format!("{} ({} runs): 5/50/95 %", title, records.len());
        let fig = Figure {
            title: &title,
            y_label: "[deg]",
            curves: vec![
                Curve {
                    label: "5 %",
                    points: p5,
                    reference: true,
                },
                Curve {
                    label: "median",
                    points: p50,
                    reference: false,
                },
                Curve {
                    label: "95 %",
                    points: p95,
                    reference: true,
                },
            ],
        };
        let path = dir.join(format!("{}-envelope-{file}.svg", c.scenario.name()));
        write_svg(&path, &fig).map_err(CampaignError::Figure)?;
    }
    Ok(())
}

/// The lines of a CSV file after its header, split at commas.
fn read_rows(path: &Path) -> Result<Vec<(usize, Vec<String>)>, CampaignError> {
    let text = std::fs::read_to_string(path).map_err(io(path))?;
    Ok(text
        .lines()
        .enumerate()
        .skip(1)
        .filter(|(_, l)| !l.is_empty())
        .map(|(i, l)| (i + 1, l.split(',').map(str::to_string).collect()))
        .collect())
}

fn field<T: std::str::FromStr>(
    path: &Path,
    line: usize,
    cells: &[String],
    i: usize,
) -> Result<T, CampaignError> {
    cells
        .get(i)
        .and_then(|c| c.parse().ok())
        .ok_or_else(|| CampaignError::Parse {
            path: path.to_path_buf(),
            line,
            message: format!("column {} missing or malformed", i + 1),
        })
}

/// Reads what [`write_campaign`] wrote under `dir`.
pub fn read_campaign(dir: &Path) -> Result<(Campaign, Vec<RunRecord>), CampaignError> {
    let path = dir.join("campaign.csv");
    let meta = read_rows(&path)?;
    let (line, cells) = meta.first().ok_or_else(|| CampaignError::Parse {
        path: path.clone(),
        line: 2,
        message: "no campaign row".into(),
    })?;
    let name: String = field(&path, *line, cells, 0)?;
    let campaign = Campaign {
        scenario: Scenario::parse(&name)?,
        runs: field(&path, *line, cells, 1)?,
        seed: field(&path, *line, cells, 2)?,
        shard: Shard {
            index: field(&path, *line, cells, 3)?,
            count: field(&path, *line, cells, 4)?,
        },
        store: parse_store(&field::<String>(&path, *line, cells, 5)?)?,
    };
    let path = dir.join("runs.csv");
    let mut records = Vec::new();
    for (line, c) in read_rows(&path)? {
        let f = |i| field::<f64>(&path, line, &c, i);
        records.push(RunRecord {
            run: field(&path, line, &c, 0)?,
            seed: field(&path, line, &c, 1)?,
            departed: field::<u8>(&path, line, &c, 2)? != 0,
            max_beta: f(3)?,
            heading_change: f(4)?,
            alpha_error: f(5)?,
            alpha_rms: f(6)?,
            mu_error: f(7)?,
            trace: Vec::new(),
        });
    }
    let path = dir.join("traces.csv");
    for (line, c) in read_rows(&path)? {
        let run: usize = field(&path, line, &c, 0)?;
        let f = |i| field::<f64>(&path, line, &c, i);
        let point = TracePoint {
            t: f(1)?,
            alpha: f(2)?,
            beta: f(3)?,
            mu: f(4)?,
            heading: f(5)?,
        };
        records
            .iter_mut()
            .find(|r| r.run == run)
            .ok_or_else(|| CampaignError::Parse {
                path: path.clone(),
                line,
                message: format!("run {run} is not in runs.csv"),
            })?
            .trace
            .push(point);
    }
    Ok((campaign, records))
}

/// Merges shard directories into the whole campaign under `out`: they must
/// share scenario, run count and seed and together hold every run once.
pub fn merge(shards: &[PathBuf], out: &Path) -> Result<String, CampaignError> {
    let mut campaign: Option<Campaign> = None;
    let mut records = Vec::new();
    for dir in shards {
        let (c, r) = read_campaign(dir)?;
        if let Some(first) = campaign {
            if (first.scenario, first.runs, first.seed, first.store)
                != (c.scenario, c.runs, c.seed, c.store)
            {
                return Err(CampaignError::Mismatch(format!(
                    "{} is {} × {} seed {} store {}, not {} × {} seed {} store {}",
                    dir.display(),
                    c.scenario.name(),
                    c.runs,
                    c.seed,
                    variant_name(c.store),
                    first.scenario.name(),
                    first.runs,
                    first.seed,
                    variant_name(first.store)
                )));
            }
        }
        campaign = Some(c);
        records.extend(r);
    }
    let c = campaign.ok_or(CampaignError::NoShards)?;
    records.sort_by_key(|r| r.run);
    let indices: Vec<usize> = records.iter().map(|r| r.run).collect();
    if indices != (0..c.runs).collect::<Vec<_>>() {
        return Err(CampaignError::Mismatch(format!(
            "expected runs 0..{} once each, found {} runs",
            c.runs,
            indices.len()
        )));
    }
    let whole = Campaign {
        shard: Shard::ALL,
        ..c
    };
    write_campaign(out, &whole, &records)
}

/// `kanegen montecarlo SCENARIO ...`: flies the campaign (or its shard)
/// with a progress bar and writes its files under `out`; returns the text to
/// print.
pub fn run_campaign(c: &Campaign, out: &Path) -> Result<String, CampaignError> {
    let records = fly_campaign(c, true)?;
    let summary = write_campaign(out, c, &records)?;
    Ok(format!("{summary}\nfiles written under {}", out.display()))
}

/// `kanegen montecarlo merge DIR... --out DIR`: [`merge`]; returns the text
/// to print.
pub fn run_merge(shards: &[PathBuf], out: &Path) -> Result<String, CampaignError> {
    let summary = merge(shards, out)?;
    Ok(format!("{summary}\nfiles written under {}", out.display()))
}
