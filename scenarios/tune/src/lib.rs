//! `kanegen tune mga-adrc`: seed 000's particle-swarm tuning of the inner
//! extended state observer's β1, β2, α1, δ1 (the paper: "particle swarm
//! optimization (PSO) algorithm is adopted to optimize the controller
//! parameters β1, β2, α1, δ1, objective function is integration of the
//! error of the extended state observer"; its result 1063.78, 1983.13,
//! 0.2296, 0.004296).
//!
//! The objective flies the paper's scenario ([`kanegen_scenarios::mga_adrc`]: the
//! generated `mga` plant, wings retracting, α* = 3 sign(sin t) + 7 deg) with
//! the candidate gains and integrates the inner observer's output error,
//! J = ∫ |z21 − r| dt (rad); gains the observer cannot run at 1 kHz, or runs
//! that fail, cost [`PENALTY`]. argmin's `ParticleSwarm` searches the box
//! [`BOUNDS`] with a seeded Xoroshiro128+ generator (the same seed gives
//! the same swarm, and argmin's rayon feature evaluates a swarm's costs in
//! parallel, in order, so the result does not depend on the thread count).
//! Then the scenario is flown for 12.5 s (past the last α* step at
//! t = 3π ≈ 9.42 s) with the paper's gains and with the optimum.

use argmin::core::observers::{Observe, ObserverMode};
use argmin::core::{CostFunction, Error as ArgminError, Executor, State, KV};
use argmin::solver::particleswarm::{Particle, ParticleSwarm};
use kanegen_flight::adrc::{EsoGains, MgaAdrcConfig};
use kanegen_scenarios::figures::{write_svg_xy, Curve, Figure};
use kanegen_scenarios::mga_adrc::{simulate, summarise, Options, Sample};
use rand_xoshiro::rand_core::SeedableRng;
use std::path::Path;
use std::sync::{Arc, Mutex};

/// The cost of gains the observer cannot run with, or of a failed run.
pub const PENALTY: f64 = 1.0e3;

/// The search box of (β1, β2, α1, δ1).
pub const BOUNDS: ([f64; 4], [f64; 4]) = ([100.0, 100.0, 0.05, 0.001], [3000.0, 5000.0, 1.0, 0.05]);

/// What can go wrong.
#[derive(Debug, thiserror::Error)]
pub enum TuneError {
    /// The optimiser failed.
    #[error("particle swarm: {0}")]
    Optimiser(String),
    /// A flight of the scenario failed.
    #[error("mga-adrc: {0}")]
    Flight(String),
    /// A file could not be written.
    #[error("{0}")]
    Io(String),
}

/// The swarm's size and the seed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TuneSpec {
    /// Particles.
    pub particles: usize,
    /// Iterations.
    pub iterations: u64,
    /// Seed of the swarm's generator.
    pub seed: u64,
    /// Duration of the objective's flight, s (the paper's 10 s).
    pub duration: f64,
}

impl TuneSpec {
    /// The default swarm: 30 particles, 40 iterations (≈ 1230 flights).
    pub const DEFAULT: Self = Self {
        particles: 30,
        iterations: 40,
        seed: 1,
        duration: 10.0,
    };
}

fn config(gains: &[f64]) -> MgaAdrcConfig {
    MgaAdrcConfig {
        inner_eso: EsoGains {
            beta1: gains[0],
            beta2: gains[1],
            alpha: gains[2],
            delta: gains[3],
        },
        ..MgaAdrcConfig::PAPER
    }
}

/// J = ∫ |z21 − r| dt of one flight with inner-observer gains `gains`
/// (β1, β2, α1, δ1); [`PENALTY`] if it cannot fly or J is not finite.
pub fn objective(gains: &[f64], duration: f64) -> f64 {
    if gains.len() != 4 {
        return PENALTY;
    }
    let opts = Options {
        config: config(gains),
        duration,
        ..Options::PAPER
    };
    match simulate(&opts) {
        Ok(run) => {
            let j: f64 = run.iter().map(|s| (s.z21 - s.r).abs()).sum::<f64>() * opts.dt;
            if j.is_finite() {
                j.min(PENALTY)
            } else {
                PENALTY
            }
        }
        Err(_) => PENALTY,
    }
}

struct Objective {
    duration: f64,
}

impl CostFunction for Objective {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, p: &Vec<f64>) -> Result<f64, ArgminError> {
        Ok(objective(p, self.duration))
    }
}

/// Records the best cost of every iteration and drives the progress bar.
struct Convergence {
    best: Arc<Mutex<Vec<f64>>>,
    bar: indicatif::ProgressBar,
}

impl<I: State<Float = f64>> Observe<I> for Convergence {
    fn observe_iter(&mut self, state: &I, _kv: &KV) -> Result<(), ArgminError> {
        if let Ok(mut v) = self.best.lock() {
            v.push(state.get_best_cost());
        }
        self.bar.inc(1);
        Ok(())
    }
}

/// The optimum and the convergence curve (best J per iteration).
#[derive(Clone, Debug)]
pub struct Tuned {
    /// (β1, β2, α1, δ1).
    pub gains: [f64; 4],
    /// Its J.
    pub cost: f64,
    /// Best J after each iteration.
    pub convergence: Vec<f64>,
}

/// Runs the particle swarm.
pub fn tune(spec: &TuneSpec, progress: bool) -> Result<Tuned, TuneError> {
    let rng = rand_xoshiro::Xoroshiro128Plus::seed_from_u64(spec.seed);
    let solver = ParticleSwarm::new((BOUNDS.0.to_vec(), BOUNDS.1.to_vec()), spec.particles)
        .with_rng_generator(rng);
    let best = Arc::new(Mutex::new(Vec::new()));
    let bar = if progress {
        indicatif::ProgressBar::new(spec.iterations)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let observer = Convergence {
        best: best.clone(),
        bar: bar.clone(),
    };
    let result = Executor::new(
        Objective {
            duration: spec.duration,
        },
        solver,
    )
    .configure(|s| s.max_iters(spec.iterations))
    .add_observer(observer, ObserverMode::Always)
    .run()
    .map_err(|e| TuneError::Optimiser(e.to_string()))?;
    bar.finish_and_clear();
    let state = result.state();
    let particle: &Particle<Vec<f64>, f64> = state
        .get_best_param()
        .ok_or_else(|| TuneError::Optimiser("no best particle".into()))?;
    let p = &particle.position;
    let convergence = best.lock().map(|v| v.clone()).unwrap_or_default();
    Ok(Tuned {
        gains: [p[0], p[1], p[2], p[3]],
        cost: state.get_best_cost(),
        convergence,
    })
}

/// The paper's optimum.
pub const PAPER_GAINS: [f64; 4] = [1063.78, 1983.13, 0.2296, 0.004296];

/// `kanegen tune mga-adrc [--particles N] [--iterations N] [--seed S]
/// [--out DIR]`: tunes with a progress bar and writes the optimum beside the
/// paper's, the convergence figure, and both flown for 12.5 s under `out`;
/// returns the text to print.
pub fn run(spec: &TuneSpec, out: &Path) -> Result<String, TuneError> {
    let tuned = tune(spec, true)?;
    report(spec, &tuned, out)
}

fn report(spec: &TuneSpec, tuned: &Tuned, out: &Path) -> Result<String, TuneError> {
    std::fs::create_dir_all(out).map_err(|e| TuneError::Io(format!("{}: {e}", out.display())))?;
    let paper_cost = objective(&PAPER_GAINS, spec.duration);
    let g = tuned.gains;
    let mut s = format!(
        "# `kanegen tune mga-adrc`: PSO of the inner ESO's β1, β2, α1, δ1\n\n\
         argmin `ParticleSwarm`, {} particles, {} iterations, seed {}; objective J = ∫ |z21 − r| dt \
         over the paper's {} s scenario on the generated `mga` plant (rad·s); search box β1 ∈ [{}, {}], \
         β2 ∈ [{}, {}], α1 ∈ [{}, {}], δ1 ∈ [{}, {}].\n\n\
         | | β1 | β2 | α1 | δ1 | J (rad·s) |\n|---|---|---|---|---|---|\n\
         | paper | 1063.78 | 1983.13 | 0.2296 | 0.004296 | {paper_cost:.6e} |\n\
         | PSO here | {:.2} | {:.2} | {:.4} | {:.6} | {:.6e} |\n",
        spec.particles,
        spec.iterations,
        spec.seed,
        spec.duration,
        BOUNDS.0[0],
        BOUNDS.1[0],
        BOUNDS.0[1],
        BOUNDS.1[1],
        BOUNDS.0[2],
        BOUNDS.1[2],
        BOUNDS.0[3],
        BOUNDS.1[3],
        g[0],
        g[1],
        g[2],
        g[3],
        tuned.cost
    );
    let names = ["β1", "β2", "α1", "δ1"];
    let edge: Vec<&str> = (0..4)
        .filter(|&i| g[i] <= BOUNDS.0[i] * (1.0 + 1e-6) || g[i] >= BOUNDS.1[i] * (1.0 - 1e-6))
        .map(|i| names[i])
        .collect();
    s.push_str(&format!(
        "\nJ of the PSO optimum / J of the paper's gains = {:.3}. Parameters on the search box's edge: {}. \
         (The observer error keeps falling towards a faster observer with a more nearly sign-like fal; the paper \
         prints neither its search box nor its flight, so its interior optimum is not reproduced.) Figures: \
         `convergence.svg`, `alpha.svg`.\n",
        tuned.cost / paper_cost,
        if edge.is_empty() { "none".to_string() } else { edge.join(", ") }
    ));
    let curve: Vec<(f64, f64)> = tuned
        .convergence
        .iter()
        .enumerate()
        .map(|(i, c)| ((i + 1) as f64, *c))
        .collect();
    let fig = Figure {
        title: "PSO convergence: best J = ∫|z21 − r| dt",
        y_label: "J [rad s]",
        curves: vec![Curve {
            label: "best so far",
            points: curve,
            reference: false,
        }],
    };
    write_svg_xy(&out.join("convergence.svg"), &fig, "iteration")
        .map_err(|e| TuneError::Io(e.to_string()))?;
    let mut runs: Vec<(&str, Vec<Sample>)> = Vec::new();
    for (name, gains) in [("paper's gains", PAPER_GAINS), ("PSO optimum", g)] {
        let opts = Options {
            config: config(&gains),
            duration: 12.5,
            ..Options::PAPER
        };
        let run = simulate(&opts).map_err(|e| TuneError::Flight(e.to_string()))?;
        s.push_str(&format!(
            "\n{}",
            summarise(&run).to_markdown(&format!("12.5 s, {name}"))
        ));
        runs.push((name, run));
    }
    let fig = Figure {
        title: "α over 12.5 s: the paper's gains and the PSO optimum",
        y_label: "α [deg]",
        curves: runs
            .iter()
            .map(|(name, run)| Curve {
                label: name,
                points: run
                    .iter()
                    .step_by(10)
                    .map(|x| (x.t, x.alpha.to_degrees()))
                    .collect(),
                reference: false,
            })
            .collect(),
    };
    write_svg_xy(&out.join("alpha.svg"), &fig, "t [s]")
        .map_err(|e| TuneError::Io(e.to_string()))?;
    std::fs::write(out.join("summary.md"), &s)
        .map_err(|e| TuneError::Io(format!("{}: {e}", out.display())))?;
    Ok(format!("{s}\nfiles written under {}", out.display()))
}
