//! Seed 002's scenario: Chen's nine-degree-of-freedom helicopter
//! (`kanegen_kernels::helicopter`, generated from `models/src/helicopter.rs`)
//! and its tip-path-plane rotor (`kanegen_kernels::rotor_tpp`) for the data
//! sets of `kanegen::rotor::data` (Lynx, Bo105, UH-60A, a teetering rotor):
//!
//! - **trim** in level flight at hover and μ = 0.1, 0.2, 0.3 (V = μΩR, no
//!   sideslip): Newton's method on the nine accelerations, the Jacobian
//!   assembled from the generated `jacobian_state` and `jacobian_inputs`;
//! - **cyclic steps**: 1° of longitudinal and of lateral cyclic from trim
//!   at μ = 0.1, RK4 at 2 ms on the generated `rhs`;
//! - **control phasing** (the paper's (16)–(18)): the advance angle against
//!   K_β, ε, γ and K1 from the derived equations, and its effect: the
//!   steady off-axis flapping of the compiled `rotor_tpp` at hover with and
//!   without the phasing;
//! - **modes**: the flapping eigenvalues (per rev) from the derived D, K and
//!   from the compiled `rotor_tpp` Jacobian, and the helicopter's at trim.

use crate::figures::{write_svg, write_svg_xy, Curve, Figure};
use crate::write_csv;
use kanegen::rotor::data::{self, Helicopter, HELICOPTERS};
use kanegen::rotor::modes::{eigenvalues, solve_dyn, FlapModel, FlapParameters};
use kanegen_kernels::{helicopter as heli, rotor_tpp as tpp};
use kanegen_loops::integrate::rk4;
use std::path::Path;

const DEG: f64 = std::f64::consts::PI / 180.0;

/// The advance ratios of the trim table.
pub const ADVANCE_RATIOS: [f64; 4] = [0.0, 0.1, 0.2, 0.3];

/// A trimmed flight condition.
#[derive(Clone, Debug)]
pub struct Trim {
    /// The data set.
    pub helicopter: &'static str,
    /// The nominal advance ratio (V = μΩR).
    pub mu: f64,
    /// Airspeed, m/s.
    pub speed: f64,
    /// θ0, A1s, B1s, θ_tr, rad.
    pub controls: [f64; 4],
    /// Roll and pitch attitude φ, θ, rad.
    pub attitude: [f64; 2],
    /// a0, a1, b1, rad.
    pub flapping: [f64; 3],
    /// The state q, u.
    pub q: [f64; heli::q::LEN],
    /// The speeds.
    pub u: [f64; heli::u::LEN],
    /// The model's outputs there.
    pub outputs: [f64; heli::outputs::LEN],
    /// Newton iterations.
    pub iterations: usize,
    /// The largest |acceleration| left (m/s², rad/s²).
    pub residual: f64,
}

/// The kernels' parameter array of a data set.
pub fn params(h: &Helicopter) -> [f64; heli::params::LEN] {
    let mut p = [0.0; heli::params::LEN];
    p.copy_from_slice(&h.values);
    p
}

fn is_teetering(h: &Helicopter) -> bool {
    h.get("teeter") > 0.5
}

/// State of level, unaccelerated flight at `speed` with attitude and
/// flapping from the unknowns z = [θ0, A1s, B1s, θ_tr, φ, θ, a0, a1, b1].
fn state(z: &[f64; 9], speed: f64) -> ([f64; 9], [f64; 9]) {
    let (phi, theta) = (z[4], z[5]);
    let q = [0.0, 0.0, 0.0, phi, theta, 0.0, z[6], z[7], z[8]];
    let u = [
        speed * theta.cos(),
        0.0,
        speed * theta.sin(),
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ];
    (q, u)
}

fn controls(z: &[f64; 9]) -> [f64; 4] {
    [z[0], z[1], z[2], z[3]]
}

/// Trims the helicopter at V = μΩR: the nine accelerations zero (eight for
/// the teetering rotor, whose coning is held at its precone). Newton's
/// method continued from hover in steps of Δμ ≤ 0.025, each started from
/// the previous solution.
pub fn trim(h: &'static Helicopter, mu: f64) -> Result<Trim, String> {
    let mut z = [0.12, 0.0, 0.0, 0.1, 0.0, 0.0, 0.06, 0.0, 0.0];
    if is_teetering(h) {
        z[6] = data::TEETER_PRECONE;
    }
    let steps = (mu / 0.025).ceil() as usize;
    let mut last = None;
    for k in 0..=steps {
        let m = if steps == 0 {
            mu
        } else {
            mu * k as f64 / steps as f64
        };
        let t = trim_from(h, m, z)?;
        z = [
            t.controls[0],
            t.controls[1],
            t.controls[2],
            t.controls[3],
            t.attitude[0],
            t.attitude[1],
            t.flapping[0],
            t.flapping[1],
            t.flapping[2],
        ];
        last = Some(t);
    }
    last.ok_or_else(|| "no trim".into())
}

/// Trims at V = μΩR by Newton's method from the unknowns `z0` =
/// [θ0, A1s, B1s, θ_tr, φ, θ, a0, a1, b1].
pub fn trim_from(h: &'static Helicopter, mu: f64, z0: [f64; 9]) -> Result<Trim, String> {
    let p = params(h);
    let speed = mu * h.get("Omega") * h.get("R");
    let teeter = is_teetering(h);
    let mut z = z0;
    let active: Vec<usize> = (0..9).filter(|&i| !(teeter && i == 6)).collect();
    let err = |e: kanegen_kernels::KernelError| format!("{}: kernel error {e}", h.name);
    let residual = |z: &[f64; 9]| -> Result<[f64; 9], String> {
        let (q, u) = state(z, speed);
        heli::udot(&q, &u, &p, &controls(z)).map_err(err)
    };
    let norm = |r: &[f64; 9]| active.iter().map(|&i| r[i].abs()).fold(0.0, f64::max);
    let mut r = residual(&z)?;
    let mut iterations = 0;
    while norm(&r) > 1e-10 && iterations < 60 {
        iterations += 1;
        let (q, u) = state(&z, speed);
        let js = heli::jacobian_state(&q, &u, &p, &controls(&z)).map_err(err)?;
        let ji = heli::jacobian_inputs(&q, &u, &p, &controls(&z)).map_err(err)?;
        let theta = z[5];
        let column = |row: usize, k: usize| -> f64 {
            match k {
                0..=3 => ji[row][k],
                4 => js[row][3],
                5 => {
                    js[row][4] - js[row][9] * speed * theta.sin()
                        + js[row][11] * speed * theta.cos()
                }
                _ => js[row][k],
            }
        };
        let a: Vec<Vec<f64>> = active
            .iter()
            .map(|&i| active.iter().map(|&k| column(9 + i, k)).collect())
            .collect();
        let b: Vec<f64> = active.iter().map(|&i| -r[i]).collect();
        let dz = solve_dyn(&a, &b).ok_or_else(|| format!("{}: singular trim Jacobian", h.name))?;
        // damped step: halve until the residual falls
        let mut step = 1.0;
        loop {
            let mut trial = z;
            for (k, &i) in active.iter().enumerate() {
                trial[i] += step * dz[k];
            }
            let rt = residual(&trial)?;
            if norm(&rt) < norm(&r) || step < 1e-3 {
                z = trial;
                r = rt;
                break;
            }
            step *= 0.5;
        }
    }
    let res = norm(&r);
    if res > 1e-8 {
        return Err(format!(
            "{} at μ = {mu}: trim did not converge (residual {res:e})",
            h.name
        ));
    }
    let (q, u) = state(&z, speed);
    let outputs = heli::outputs(&q, &u, &p, &controls(&z)).map_err(err)?;
    Ok(Trim {
        helicopter: h.name,
        mu,
        speed,
        controls: controls(&z),
        attitude: [z[4], z[5]],
        flapping: [z[6], z[7], z[8]],
        q,
        u,
        outputs,
        iterations,
        residual: res,
    })
}

/// One sample of a simulated response.
#[derive(Clone, Copy, Debug)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// q (positions, attitude, flapping).
    pub q: [f64; 9],
    /// u (velocities, rates, flapping rates).
    pub u: [f64; 9],
}

/// Flies `duration` s from trim with `delta` added to the controls from
/// t = `t_step` on; RK4 at `dt`.
pub fn step_response(
    h: &'static Helicopter,
    trim: &Trim,
    delta: [f64; 4],
    t_step: f64,
    duration: f64,
    dt: f64,
) -> Result<Vec<Sample>, String> {
    let p = params(h);
    let mut x = [0.0; 18];
    x[..9].copy_from_slice(&trim.q);
    x[9..].copy_from_slice(&trim.u);
    let inputs = |t: f64| {
        let mut c = trim.controls;
        if t >= t_step {
            for (ci, d) in c.iter_mut().zip(delta) {
                *ci += d;
            }
        }
        c
    };
    let f = |x: &[f64; 18], c: &[f64; 4]| -> Result<[f64; 18], String> {
        let mut q = [0.0; 9];
        let mut u = [0.0; 9];
        q.copy_from_slice(&x[..9]);
        u.copy_from_slice(&x[9..]);
        heli::rhs(&q, &u, &p, c).map_err(|e| format!("{}: {e}", h.name))
    };
    let n = (duration / dt).round() as usize;
    let mut out = Vec::with_capacity(n + 1);
    for k in 0..=n {
        let t = k as f64 * dt;
        let mut s = Sample {
            t,
            q: [0.0; 9],
            u: [0.0; 9],
        };
        s.q.copy_from_slice(&x[..9]);
        s.u.copy_from_slice(&x[9..]);
        out.push(s);
        if k == n {
            break;
        }
        // controls held over the step (a step input lands on a step boundary)
        let c = inputs(t + 0.5 * dt);
        x = rk4(|_, y| f(y, &c), t, dt, &x)?;
    }
    Ok(out)
}

/// The derived rotor's flapping parameters of a data set at advance ratio μ.
pub fn flap_parameters(h: &Helicopter, model: &FlapModel, mu: f64) -> FlapParameters {
    let gamma = h.lock_number();
    let eps = h.get("epsilon");
    let k1 = h.get("K1");
    let mbeta = h.mbeta();
    // P² from the data set's spring through the derived K00 (linear in k̄β)
    let base = FlapParameters {
        gamma,
        p2: 1.0,
        epsilon: eps,
        k1,
        mbeta,
        mu: 0.0,
    };
    let kb0 = model.matrices(&base).kbeta; // the spring that makes P² = 1
    FlapParameters {
        p2: 1.0 + h.kbeta() - kb0,
        mu,
        ..base
    }
}

/// The rotor_tpp kernels' parameter array of a data set.
pub fn tpp_params(h: &Helicopter) -> [f64; tpp::params::LEN] {
    let mut p = [0.0; tpp::params::LEN];
    p[tpp::params::GAMMA] = h.lock_number();
    p[tpp::params::EPSILON] = h.get("epsilon");
    p[tpp::params::KBETA] = h.kbeta();
    p[tpp::params::K1] = h.get("K1");
    p[tpp::params::MBETA] = h.mbeta();
    p[tpp::params::MBLADE] = h.mblade();
    p[tpp::params::DELTA_A] = h.get("delta") / h.get("a");
    p
}

/// The flapping eigenvalues (per rev) of the compiled rotor_tpp at μ.
pub fn compiled_flap_modes(h: &Helicopter, mu: f64) -> Result<Vec<(f64, f64)>, String> {
    let p = tpp_params(h);
    let mut inputs = [0.0; tpp::inputs::LEN];
    inputs[tpp::inputs::MU] = mu;
    let j = tpp::jacobian_state(&[0.0; 3], &[0.0; 3], &p, &inputs);
    let rows: Vec<Vec<f64>> = j.iter().map(|r| r.to_vec()).collect();
    eigenvalues(&rows)
}

/// Steady flapping of the compiled rotor_tpp at hover for cyclic (A1s, B1s).
pub fn hover_flapping(p: &[f64; tpp::params::LEN], a1s: f64, b1s: f64) -> [f64; 3] {
    let mut inputs = [0.0; tpp::inputs::LEN];
    inputs[tpp::inputs::A1S] = a1s;
    inputs[tpp::inputs::B1S] = b1s;
    inputs[tpp::inputs::THETA0] = 0.1;
    inputs[tpp::inputs::LAMBDA] = -0.05;
    let k = tpp::tpp_stiffness(p, &inputs);
    let f = tpp::tpp_forcing(p, &inputs);
    kanegen::rotor::modes::solve(&k, &f)
}

/// The control-phasing matrix G of (16)–(17) from the derived equations
/// (hover; k1 = k2 = 1): (A1s, B1s) = G (δ_A, δ_L), and tan φ.
pub struct Phasing {
    derivation: kanegen::rotor::Derivation,
    g: [[kanegen::Expr; 2]; 2],
    tan_phi: kanegen::Expr,
}

impl Phasing {
    /// Derives it (the paper's truncation is not used: exact in ε).
    pub fn new() -> Phasing {
        let mut d = kanegen::rotor::derive(kanegen::rotor::Options::EXACT);
        let cp = kanegen::rotor::control_phasing(&mut d.ctx, &d.sym, &d.tpp);
        Phasing {
            g: cp.g,
            tan_phi: cp.tan_phi,
            derivation: d,
        }
    }

    fn eval(&self, e: kanegen::Expr, gamma: f64, eps: f64, kbeta: f64, k1: f64, mbeta: f64) -> f64 {
        let c = &self.derivation.ctx;
        c.eval(e, &|s| match c.symbol_name(s) {
            "gamma" => gamma,
            "epsilon" => eps,
            "kbeta" => kbeta,
            "K1" => k1,
            "mbeta" => mbeta,
            "k1" | "k2" => 1.0,
            _ => 0.0,
        })
    }

    /// G at the parameters.
    pub fn matrix(&self, gamma: f64, eps: f64, kbeta: f64, k1: f64, mbeta: f64) -> [[f64; 2]; 2] {
        self.g
            .map(|r| r.map(|e| self.eval(e, gamma, eps, kbeta, k1, mbeta)))
    }

    /// The control advance angle φ, rad.
    pub fn advance(&self, gamma: f64, eps: f64, kbeta: f64, k1: f64, mbeta: f64) -> f64 {
        self.eval(self.tan_phi, gamma, eps, kbeta, k1, mbeta).atan()
    }
}

impl Default for Phasing {
    fn default() -> Self {
        Phasing::new()
    }
}

/// The largest distance from an eigenvalue of `a` to the nearest of `b`
/// (and back): zero when the two sets are the same.
pub fn eigenvalue_distance(a: &[(f64, f64)], b: &[(f64, f64)]) -> f64 {
    let one_way = |x: &[(f64, f64)], y: &[(f64, f64)]| {
        x.iter()
            .map(|p| {
                y.iter()
                    .map(|q| (p.0 - q.0).hypot(p.1 - q.1))
                    .fold(f64::INFINITY, f64::min)
            })
            .fold(0.0, f64::max)
    };
    one_way(a, b).max(one_way(b, a))
}

fn deg(x: f64) -> f64 {
    x / DEG
}

fn uniform_mbeta(eps: f64) -> f64 {
    1.5 / (1.0 - eps)
}

/// The data sets as a Markdown table (every parameter, from
/// `kanegen::rotor::data`), with the derived nondimensional rotor numbers.
pub fn data_table() -> String {
    let mut s = String::from(
        "# The helicopter data sets\n\nWritten by `cargo run --release -- simulate rotor` from \
         `kanegen::rotor::data` (sources and estimates: `docs/rotor-helicopters.md`).\n\n| parameter | unit |",
    );
    for h in HELICOPTERS.iter() {
        s.push_str(&format!(" {} |", h.name));
    }
    s.push_str("\n|---|---|");
    for _ in HELICOPTERS.iter() {
        s.push_str("---|");
    }
    s.push('\n');
    for (i, (name, unit, about)) in data::PARAMETERS.iter().enumerate() {
        s.push_str(&format!("| `{name}` ({about}) | {unit} |"));
        for h in HELICOPTERS.iter() {
            s.push_str(&format!(" {} |", h.values[i]));
        }
        s.push('\n');
    }
    type Derived = (&'static str, fn(&Helicopter) -> f64);
    let derived: [Derived; 5] = [
        ("Lock number γ", |h| h.lock_number()),
        ("solidity σ", |h| h.solidity()),
        ("K_β/(I_βΩ²)", |h| h.kbeta()),
        ("R M_β/I_β", |h| h.mbeta()),
        ("tip speed ΩR (m/s)", |h| h.get("Omega") * h.get("R")),
    ];
    for (name, f) in derived {
        s.push_str(&format!("| {name} | |"));
        for h in HELICOPTERS.iter() {
            s.push_str(&format!(" {:.4} |", f(h)));
        }
        s.push('\n');
    }
    s
}

/// Runs the scenario, writing its files under `out`; returns the summary.
pub fn run(out: &Path) -> Result<String, String> {
    std::fs::write(out.join("data-sets.md"), data_table())
        .map_err(|e| format!("{}: {e}", out.display()))?;
    let mut md = String::from(SUMMARY_HEAD);
    let phasing = Phasing::new();
    let flap = FlapModel::new();
    let trims = trim_section(out, &mut md)?;
    steps_section(out, &mut md, &trims, &phasing, &flap)?;
    phasing_section(out, &mut md, &phasing, &flap)?;
    modes_section(&mut md, &trims, &flap)?;
    md.push_str(SUMMARY_TAIL);
    std::fs::write(out.join("summary.md"), &md).map_err(|e| format!("{}: {e}", out.display()))?;
    Ok(md)
}

/// The trim tables, `trim.csv` and the trim curves: every data set at
/// every advance ratio.
fn trim_section(out: &Path, md: &mut String) -> Result<Vec<Trim>, String> {
    // ----- trim ------------------------------------------------------------
    let mut trims = Vec::new();
    let mut rows = Vec::new();
    md.push_str("## Trim (level flight, no sideslip)\n\n");
    for h in HELICOPTERS.iter() {
        md.push_str(&format!("**{}** ({} rotor)\n\n", h.title, h.rotor));
        md.push_str("| μ | V (m/s) | θ0 (°) | A1s (°) | B1s (°) | θ_tr (°) | φ (°) | θ (°) | a0 (°) | a1 (°) | b1 (°) | C_T | λ | power (kW) | Newton |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        for &mu in &ADVANCE_RATIOS {
            let t = trim(h, mu)?;
            let o = &t.outputs;
            md.push_str(&format!(
                "| {mu:.1} | {:.1} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.5} | {:.4} | {:.0} | {} |\n",
                t.speed,
                deg(t.controls[0]),
                deg(t.controls[1]),
                deg(t.controls[2]),
                deg(t.controls[3]),
                deg(t.attitude[0]),
                deg(t.attitude[1]),
                deg(t.flapping[0]),
                deg(t.flapping[1]),
                deg(t.flapping[2]),
                o[heli::outputs::CT],
                o[heli::outputs::LAMBDA],
                o[heli::outputs::POWER] / 1e3,
                t.iterations
            ));
            let mut row = vec![
                HELICOPTERS
                    .iter()
                    .position(|x| x.name == h.name)
                    .unwrap_or(0) as f64,
                mu,
                t.speed,
            ];
            row.extend(t.controls.map(deg));
            row.extend(t.attitude.map(deg));
            row.extend(t.flapping.map(deg));
            row.extend([
                o[heli::outputs::CT],
                o[heli::outputs::LAMBDA],
                o[heli::outputs::POWER] / 1e3,
                o[heli::outputs::INFLOW_RESIDUAL],
            ]);
            rows.push(row);
            trims.push(t);
        }
        md.push('\n');
    }
    write_csv(
        &out.join("trim.csv"),
        &[
            "helicopter",
            "mu",
            "V",
            "theta0_deg",
            "A1s_deg",
            "B1s_deg",
            "theta_tr_deg",
            "phi_deg",
            "theta_deg",
            "a0_deg",
            "a1_deg",
            "b1_deg",
            "CT",
            "lambda",
            "power_kW",
            "inflow_residual",
        ],
        &rows,
    )?;
    // trim curves against μ
    for h in HELICOPTERS.iter() {
        let mut pts: [Vec<(f64, f64)>; 4] = Default::default();
        for k in 0..=12 {
            let mu = 0.025 * k as f64;
            let t = trim(h, mu)?;
            for (i, v) in [t.controls[0], t.controls[2], t.controls[1], t.attitude[1]]
                .iter()
                .enumerate()
            {
                pts[i].push((mu, deg(*v)));
            }
        }
        let [a, b, c, d] = pts;
        write_svg_xy(
            &out.join(format!("trim-{}.svg", h.name)),
            &Figure {
                title: &format!("{}: trim against advance ratio", h.title),
                y_label: "deg",
                curves: vec![
                    Curve {
                        label: "collective θ0",
                        points: a,
                        reference: false,
                    },
                    Curve {
                        label: "longitudinal cyclic B1s",
                        points: b,
                        reference: false,
                    },
                    Curve {
                        label: "lateral cyclic A1s",
                        points: c,
                        reference: false,
                    },
                    Curve {
                        label: "pitch attitude θ",
                        points: d,
                        reference: true,
                    },
                ],
            },
            "μ (V/ΩR)",
        )?;
    }
    Ok(trims)
}

/// The responses to 1° cyclic steps from trim at μ = 0.1, `steps.csv` and
/// their figures.
fn steps_section(
    out: &Path,
    md: &mut String,
    trims: &[Trim],
    phasing: &Phasing,
    flap: &FlapModel,
) -> Result<(), String> {
    // ----- cyclic steps ------------------------------------------------------
    md.push_str("## Responses to 1° cyclic steps from trim at μ = 0.1\n\n");
    md.push_str("Peak rate changes in the first second after the step (on-axis, off-axis) and the off-axis ratio; the last column flies the same stick step through the control phasing of (16)–(17) (hover G, k1 = k2 = 1).\n\n| helicopter | step | on-axis peak (°/s) | off-axis peak (°/s) | off/on | off/on with phasing |\n|---|---|---|---|---|---|\n");
    let mut step_rows = Vec::new();
    for h in HELICOPTERS.iter() {
        let fp = flap_parameters(h, flap, 0.0);
        let g = phasing.matrix(fp.gamma, fp.epsilon, h.kbeta(), fp.k1, fp.mbeta);
        let t0 = trims
            .iter()
            .find(|t| t.helicopter == h.name && (t.mu - 0.1).abs() < 1e-12)
            .ok_or("no trim at μ = 0.1")?
            .clone();
        for (name, delta, on, off) in [
            ("longitudinal", [0.0, 0.0, DEG, 0.0], 4usize, 3usize),
            ("lateral", [0.0, DEG, 0.0, 0.0], 3, 4),
        ] {
            let run = step_response(h, &t0, delta, 0.5, 3.0, 0.002)?;
            let peaks = |run: &[Sample]| {
                let window: Vec<&Sample> = run.iter().filter(|s| s.t > 0.5 && s.t <= 1.5).collect();
                let peak = |i: usize| {
                    window
                        .iter()
                        .map(|s| deg(s.u[i] - t0.u[i]).abs())
                        .fold(0.0, f64::max)
                };
                (peak(on), peak(off))
            };
            let (pon, poff) = peaks(&run);
            // the stick through the phasing: (A1s, B1s) = G (δ_A, δ_L)
            let (da, dl) = (delta[1], delta[2]);
            let mixed = [
                0.0,
                g[0][0] * da + g[0][1] * dl,
                g[1][0] * da + g[1][1] * dl,
                0.0,
            ];
            let (qon, qoff) = peaks(&step_response(h, &t0, mixed, 0.5, 3.0, 0.002)?);
            md.push_str(&format!(
                "| {} | {name} | {pon:.2} | {poff:.2} | {:.2} | {:.2} |\n",
                h.name,
                poff / pon,
                qoff / qon
            ));
            for s in run.iter().step_by(10) {
                let mut row = vec![
                    HELICOPTERS
                        .iter()
                        .position(|x| x.name == h.name)
                        .unwrap_or(0) as f64,
                    if name == "lateral" { 1.0 } else { 0.0 },
                    s.t,
                ];
                row.extend([3, 4, 5].map(|i| deg(s.u[i])));
                row.extend([3, 4].map(|i| deg(s.q[i])));
                row.extend([6, 7, 8].map(|i| deg(s.q[i])));
                step_rows.push(row);
            }
            let series = |i: usize, velocity: bool| -> Vec<(f64, f64)> {
                run.iter()
                    .map(|s| {
                        (
                            s.t,
                            deg(if velocity {
                                s.u[i] - t0.u[i]
                            } else {
                                s.q[i] - t0.q[i]
                            }),
                        )
                    })
                    .collect()
            };
            write_svg(
                &out.join(format!("step-{name}-{}.svg", h.name)),
                &Figure {
                    title: &format!("{}: 1° {name} cyclic step at t = 0.5 s (μ = 0.1)", h.name),
                    y_label: "deg/s, deg (change from trim)",
                    curves: vec![
                        Curve {
                            label: "roll rate p",
                            points: series(3, true),
                            reference: false,
                        },
                        Curve {
                            label: "pitch rate q",
                            points: series(4, true),
                            reference: false,
                        },
                        Curve {
                            label: "disc tilt a1 (back)",
                            points: series(7, false),
                            reference: true,
                        },
                        Curve {
                            label: "disc tilt b1 (right)",
                            points: series(8, false),
                            reference: true,
                        },
                    ],
                },
            )?;
        }
    }
    md.push('\n');
    md.push_str(STEP_NOTE);
    write_csv(
        &out.join("steps.csv"),
        &[
            "helicopter",
            "lateral",
            "t",
            "p_dps",
            "q_dps",
            "r_dps",
            "phi_deg",
            "theta_deg",
            "a0_deg",
            "a1_deg",
            "b1_deg",
        ],
        &step_rows,
    )?;
    Ok(())
}

/// The control phasing: its advance against K̄β, γ and ε, `phasing.csv`,
/// and each data set's phasing.
fn phasing_section(
    out: &Path,
    md: &mut String,
    phasing: &Phasing,
    flap: &FlapModel,
) -> Result<(), String> {
    // ----- control phasing ---------------------------------------------------
    md.push_str(PHASING_TEXT);
    let mut ph_rows = Vec::new();
    let mut curves_k: Vec<Curve> = Vec::new();
    let labels_k = ["ε = 0", "ε = 0.05", "ε = 0.10", "ε = 0.15"];
    for (i, eps) in [0.0, 0.05, 0.1, 0.15].iter().enumerate() {
        let pts: Vec<(f64, f64)> = (0..=40)
            .map(|k| {
                let kb = 0.01 * k as f64;
                let phi = deg(phasing.advance(8.0, *eps, kb, 0.0, uniform_mbeta(*eps)));
                ph_rows.push(vec![8.0, *eps, kb, 0.0, phi]);
                (kb, phi)
            })
            .collect();
        curves_k.push(Curve {
            label: labels_k[i],
            points: pts,
            reference: false,
        });
    }
    write_svg_xy(
        &out.join("phasing-spring.svg"),
        &Figure {
            title: "Control advance angle φ against hinge spring (γ = 8, K1 = 0)",
            y_label: "φ (deg)",
            curves: curves_k,
        },
        "K_β/(I_βΩ²)",
    )?;
    let mut curves_g: Vec<Curve> = Vec::new();
    let labels_g = ["K̄β = 0.05", "K̄β = 0.1", "K̄β = 0.2", "K̄β = 0.1, K1 = 0.5"];
    for (i, (kb, k1)) in [(0.05, 0.0), (0.1, 0.0), (0.2, 0.0), (0.1, 0.5)]
        .iter()
        .enumerate()
    {
        let pts: Vec<(f64, f64)> = (0..=36)
            .map(|k| {
                let g = 3.0 + 0.25 * k as f64;
                let phi = deg(phasing.advance(g, 0.05, *kb, *k1, uniform_mbeta(0.05)));
                ph_rows.push(vec![g, 0.05, *kb, *k1, phi]);
                (g, phi)
            })
            .collect();
        curves_g.push(Curve {
            label: labels_g[i],
            points: pts,
            reference: i == 3,
        });
    }
    write_svg_xy(
        &out.join("phasing-lock.svg"),
        &Figure {
            title: "Control advance angle φ against Lock number (ε = 0.05)",
            y_label: "φ (deg)",
            curves: curves_g,
        },
        "γ",
    )?;
    write_csv(
        &out.join("phasing.csv"),
        &["gamma", "epsilon", "kbeta", "K1", "advance_deg"],
        &ph_rows,
    )?;
    md.push_str("| helicopter | γ | P² | φ (°) | off-axis flapping without phasing | with phasing |\n|---|---|---|---|---|---|\n");
    for h in HELICOPTERS.iter() {
        let fp = flap_parameters(h, flap, 0.0);
        let p = tpp_params(h);
        let g = phasing.matrix(fp.gamma, fp.epsilon, h.kbeta(), fp.k1, fp.mbeta);
        let adv = phasing.advance(fp.gamma, fp.epsilon, h.kbeta(), fp.k1, fp.mbeta);
        // pure lateral stick δ_A = 1° (wanted: b1 only); without phasing the
        // stick drives A1s alone, with phasing (A1s, B1s) = G (δ_A, 0)
        let plain = hover_flapping(&p, DEG, 0.0);
        let mixed = hover_flapping(&p, g[0][0] * DEG, g[1][0] * DEG);
        md.push_str(&format!(
            "| {} | {:.2} | {:.3} | {:.1} | a1/b1 = {:.3} | a1/b1 = {:.1e} |\n",
            h.name,
            fp.gamma,
            fp.p2,
            deg(adv),
            plain[1] / plain[2],
            mixed[1] / mixed[2]
        ));
    }
    md.push('\n');
    Ok(())
}

/// The flapping modes (derived and compiled) and the helicopter's
/// rigid-body modes at trim.
fn modes_section(md: &mut String, trims: &[Trim], flap: &FlapModel) -> Result<(), String> {
    // ----- modes -------------------------------------------------------------
    md.push_str("## Flapping modes (per rev), derived D, K and compiled `rotor_tpp`\n\n| helicopter | μ | eigenvalues (per rev) | compiled − derived |\n|---|---|---|---|\n");
    for h in HELICOPTERS.iter() {
        for mu in [0.0, 0.3] {
            let fp = flap_parameters(h, flap, mu);
            let derived = flap.modes(&fp)?;
            let compiled = compiled_flap_modes(h, mu)?;
            let diff = eigenvalue_distance(&derived, &compiled);
            let txt: Vec<String> = derived
                .iter()
                .filter(|e| e.1 >= 0.0)
                .map(|e| {
                    if e.1 == 0.0 {
                        format!("{:.3}", e.0)
                    } else {
                        format!("{:.3} ± {:.3}i", e.0, e.1)
                    }
                })
                .collect();
            md.push_str(&format!(
                "| {} | {mu:.1} | {} | {diff:.1e} |\n",
                h.name,
                txt.join(", ")
            ));
        }
    }
    md.push_str("\n## Helicopter modes at trim (μ = 0.1), rigid-body part\n\nEigenvalues of the generated `jacobian_state` without x, y, z, ψ (neutral); |λ| < 6 rad/s (the flapping modes are near Ω).\n\n| helicopter | eigenvalues (rad/s) |\n|---|---|\n");
    for h in HELICOPTERS.iter() {
        let t0 = trims
            .iter()
            .find(|t| t.helicopter == h.name && (t.mu - 0.1).abs() < 1e-12)
            .ok_or("no trim")?;
        let p = params(h);
        let j = heli::jacobian_state(&t0.q, &t0.u, &p, &t0.controls).map_err(|e| e.to_string())?;
        let keep: Vec<usize> = (0..18)
            .filter(|i| ![0, 1, 2, 5].contains(i))
            .filter(|&i| !(is_teetering(h) && (i == 6 || i == 15)))
            .collect();
        let a: Vec<Vec<f64>> = keep
            .iter()
            .map(|&i| keep.iter().map(|&k| j[i][k]).collect())
            .collect();
        let ev = eigenvalues(&a)?;
        let txt: Vec<String> = ev
            .iter()
            .filter(|e| e.1 >= 0.0 && e.0.hypot(e.1) < 6.0)
            .map(|e| {
                if e.1 == 0.0 {
                    format!("{:.3}", e.0)
                } else {
                    format!("{:.3} ± {:.3}i", e.0, e.1)
                }
            })
            .collect();
        md.push_str(&format!("| {} | {} |\n", h.name, txt.join(", ")));
    }
    Ok(())
}

/// `kanegen simulate rotor`.
pub fn run_cli(out: &Path) -> Result<String, String> {
    run(out)
}

const SUMMARY_HEAD: &str = "# Seed 002: Chen's nine-degree-of-freedom helicopter

Written by `cargo run --release -- simulate rotor` (`scenarios/src/rotor.rs`)
from the generated kernels `kanegen_kernels::helicopter` and
`kanegen_kernels::rotor_tpp`; data sets and their sources in
`kanegen::rotor::data` and `docs/rotor-helicopters.md`. Angles in degrees;
B1s > 0 is forward cyclic, A1s > 0 lateral cyclic to the right (hub-body
system, rotor anticlockwise seen from above), a1 > 0 the disc tilted back,
b1 > 0 to the right.

";

const STEP_NOTE: &str = "
The phasing removes the off-axis part of the *control-induced* steady
flapping exactly (next section), but the aircraft's off-axis rate response
also comes from the rate-induced flapping (a rolling or pitching hub drags
the disc, which the flapping's gyroscopic terms turn by 90°), the product of
inertia and the tail rotor, which the phasing does not address; and it is
derived for hover, not μ = 0.1. The table shows what is left: the phasing
clearly reduces the coupling where the control-induced part dominates and
not elsewhere.

";

const PHASING_TEXT: &str = "## Control phasing (the paper's (16)–(18))

The cyclic that gives decoupled steady flapping at hover is
(A1s, B1s) = G (δ_A, δ_L) with G from the derived tip-path-plane equations;
its advance angle φ = atan(G₁₀/G₀₀) grows with the flapping frequency above
1/rev (spring, hinge offset, δ3) and falls with the Lock number
(`phasing-spring.svg`, `phasing-lock.svg`). Below: each data set's φ, and the
steady flapping of the compiled `rotor_tpp` at hover for a pure lateral stick
input, without the phasing (the stick drives A1s only) and with it.

";

const SUMMARY_TAIL: &str = "
Figures: `trim-*.svg` (trim against μ), `step-longitudinal-*.svg`,
`step-lateral-*.svg` (changes from trim after 1° cyclic steps),
`phasing-spring.svg`, `phasing-lock.svg`. Data: `trim.csv` (helicopter index
in the order lynx, bo105, uh60, teeter), `steps.csv`, `phasing.csv`.
";
