//! Seed 002's scenario: Chen's nine-degree-of-freedom helicopter
//! (`kanegen_kernels::helicopter`, generated from `models/src/helicopter.rs`)
//! and its tip-path-plane rotor (`kanegen_kernels::rotor_tpp`) for the data
//! sets of `kanegen_rotor_data` (Lynx, Bo105, UH-60A, a teetering rotor):
//!
//! - **trim** in level flight at hover and μ = 0.1, 0.2, 0.3 (V = μΩR, no
//!   sideslip): Newton's method on the nine accelerations, the Jacobian
//!   assembled from the generated `jacobian_state` and `jacobian_inputs`;
//! - **cyclic steps**: 1° of longitudinal and of lateral cyclic from trim
//!   at μ = 0.1, RK4 at 2 ms on the generated `rhs`;
//! - **control phasing** (the paper's (16)–(18)): the advance angle against
//!   K_β, ε, γ and K1 from the generated `control_phasing` and
//!   `control_advance` kernels, and its effect: the steady off-axis flapping
//!   of the compiled `rotor_tpp` at hover with and without the phasing;
//! - **modes**: the flapping eigenvalues (per rev) from the compiled D, K
//!   (`tpp_damping`, `tpp_stiffness`) and from the compiled `rotor_tpp`
//!   Jacobian, and the helicopter's at trim.
//!
//! Nothing is derived here: every rotor quantity is a generated kernel
//! (the kernels against the derivation: `tests/tests/rotor.rs`); the dense
//! numerics (LU solves, eigenvalues by the real Schur form) are nalgebra's.

use crate::figures::{write_svg, write_svg_xy, Curve, CurveSpec, Figure};
use crate::{write_csv, Error};
use kanegen_kernels::{helicopter as heli, rotor_tpp as tpp, KernelError};
use kanegen_loops::integrate::rk4;
use kanegen_loops::nan_max;
use kanegen_rotor_data::{self as data, Helicopter, HELICOPTERS};
use std::path::Path;

/// What can go wrong in the rotor scenario.
#[derive(Debug)]
pub enum RotorError {
    /// A helicopter kernel failed.
    Kernel {
        /// The data set.
        helicopter: &'static str,
        /// The kernel's error.
        error: KernelError,
    },
    /// The trim Jacobian is singular (or its solve is not finite).
    SingularJacobian {
        /// The data set.
        helicopter: &'static str,
        /// The advance ratio.
        mu: f64,
    },
    /// Newton's method left a residual above 1e-8 (or NaN).
    NoConvergence {
        /// The data set.
        helicopter: &'static str,
        /// The advance ratio.
        mu: f64,
        /// The largest |acceleration| left.
        residual: f64,
    },
    /// The trim table has no entry at that advance ratio.
    NoTrim {
        /// The data set.
        helicopter: &'static str,
        /// The advance ratio.
        mu: f64,
    },
    /// The QR iteration of the real Schur form did not converge.
    Eigenvalues,
}

impl std::fmt::Display for RotorError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Kernel { helicopter, error } => write!(f, "{helicopter}: kernel error {error}"),
            Self::SingularJacobian { helicopter, mu } => {
                write!(f, "{helicopter} at μ = {mu}: singular trim Jacobian")
            }
            Self::NoConvergence {
                helicopter,
                mu,
                residual,
            } => write!(
                f,
                "{helicopter} at μ = {mu}: trim did not converge (residual {residual:e})"
            ),
            Self::NoTrim { helicopter, mu } => write!(f, "{helicopter}: no trim at μ = {mu}"),
            Self::Eigenvalues => write!(f, "eigenvalues: the QR iteration did not converge"),
        }
    }
}

impl std::error::Error for RotorError {}

/// x = A⁻¹ b (LU with partial pivoting, nalgebra); `None` if A is
/// singular or the solution not finite.
fn lu_solve(
    a: nalgebra::DMatrix<f64>,
    b: &nalgebra::DVector<f64>,
) -> Option<nalgebra::DVector<f64>> {
    a.lu().solve(b).filter(|x| x.iter().all(|v| v.is_finite()))
}

/// The eigenvalues (re, im) of a real square matrix (nalgebra's
/// real Schur form: Hessenberg reduction, Francis double-shift QR), sorted
/// by decreasing real part rounded to 1e-9, then decreasing imaginary part:
/// modes whose real parts agree to round-off (the flapping modes at hover)
/// come in the order of their frequencies, not of their last bits.
pub fn eigenvalues(m: nalgebra::DMatrix<f64>) -> Result<Vec<(f64, f64)>, RotorError> {
    let n = m.nrows();
    let schur =
        nalgebra::Schur::try_new(m, f64::EPSILON, 100 * n.max(1)).ok_or(RotorError::Eigenvalues)?;
    let mut ev: Vec<(f64, f64)> = schur
        .complex_eigenvalues()
        .iter()
        .map(|z| (z.re, z.im))
        .collect();
    let re = |z: &(f64, f64)| (z.0 * 1e9).round();
    ev.sort_by(|x, y| re(y).total_cmp(&re(x)).then(y.1.total_cmp(&x.1)));
    Ok(ev)
}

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
    let mut u = [0.0; 9];
    (u[0], u[2]) = (speed * theta.cos(), speed * theta.sin());
    (q, u)
}

fn controls(z: &[f64; 9]) -> [f64; 4] {
    [z[0], z[1], z[2], z[3]]
}

/// Trims the helicopter at V = μΩR: the nine accelerations zero (eight for
/// the teetering rotor, whose coning is held at its precone). Newton's
/// method continued from hover in steps of Δμ ≤ 0.025, each started from
/// the previous solution.
pub fn trim(h: &'static Helicopter, mu: f64) -> Result<Trim, RotorError> {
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
    last.ok_or(RotorError::NoTrim {
        helicopter: h.name,
        mu,
    })
}

/// Trims at V = μΩR by Newton's method from the unknowns `z0` =
/// [θ0, A1s, B1s, θ_tr, φ, θ, a0, a1, b1].
pub fn trim_from(h: &'static Helicopter, mu: f64, z0: [f64; 9]) -> Result<Trim, RotorError> {
    let p = params(h);
    let speed = mu * h.get("Omega") * h.get("R");
    let teeter = is_teetering(h);
    let mut z = z0;
    let active: Vec<usize> = (0..9).filter(|&i| !(teeter && i == 6)).collect();
    let err = |error: KernelError| RotorError::Kernel {
        helicopter: h.name,
        error,
    };
    let residual = |z: &[f64; 9]| -> Result<[f64; 9], RotorError> {
        let (q, u) = state(z, speed);
        heli::udot(&q, &u, &p, &controls(z)).map_err(err)
    };
    // NaN-propagating, and every comparison below is written so that a NaN
    // residual neither passes for converged nor for a descent
    let norm = |r: &[f64; 9]| active.iter().map(|&i| r[i].abs()).fold(0.0, nan_max);
    let within = |x: f64, tolerance: f64| x <= tolerance; // false for NaN
    let mut r = residual(&z)?;
    let mut iterations = 0;
    while !within(norm(&r), 1e-10) && iterations < 60 {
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
        let n = active.len();
        let a = nalgebra::DMatrix::from_fn(n, n, |i, k| column(9 + active[i], active[k]));
        let b = nalgebra::DVector::from_iterator(n, active.iter().map(|&i| -r[i]));
        let dz = lu_solve(a, &b).ok_or(RotorError::SingularJacobian {
            helicopter: h.name,
            mu,
        })?;
        // damped step: halve until the residual falls (the smallest step is
        // taken as it is unless its residual is NaN)
        let mut step = 1.0;
        loop {
            let mut trial = z;
            for (k, &i) in active.iter().enumerate() {
                trial[i] += step * dz[k];
            }
            let rt = residual(&trial)?;
            let nt = norm(&rt);
            if nt < norm(&r) || (step < 1e-3 && !nt.is_nan()) {
                z = trial;
                r = rt;
                break;
            }
            if step < 1e-3 {
                return Err(RotorError::NoConvergence {
                    helicopter: h.name,
                    mu,
                    residual: nt,
                });
            }
            step *= 0.5;
        }
    }
    let res = norm(&r);
    if !within(res, 1e-8) {
        return Err(RotorError::NoConvergence {
            helicopter: h.name,
            mu,
            residual: res,
        });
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
) -> Result<Vec<Sample>, RotorError> {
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
    let f = |x: &[f64; 18], c: &[f64; 4]| -> Result<[f64; 18], RotorError> {
        let mut q = [0.0; 9];
        let mut u = [0.0; 9];
        q.copy_from_slice(&x[..9]);
        u.copy_from_slice(&x[9..]);
        heli::rhs(&q, &u, &p, c).map_err(|error| RotorError::Kernel {
            helicopter: h.name,
            error,
        })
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

/// The inputs of the rotor_tpp kernels: all zero but μ.
fn tpp_inputs(mu: f64) -> [f64; tpp::inputs::LEN] {
    let mut inputs = [0.0; tpp::inputs::LEN];
    inputs[tpp::inputs::MU] = mu;
    inputs
}

/// The hover flapping frequency squared P² (per rev²) of a data set: the
/// compiled K₀₀ at μ = 0 (spring, offset and δ3 included).
pub fn hover_p2(h: &Helicopter) -> f64 {
    tpp::tpp_stiffness(&tpp_params(h), &tpp_inputs(0.0))[0][0]
}

/// The first-order state matrix [[0, I], [−K, −D]] of a″ + D a′ + K a = f.
fn state_matrix(d: &[[f64; 3]; 3], k: &[[f64; 3]; 3]) -> nalgebra::DMatrix<f64> {
    let block = |m: &[[f64; 3]; 3]| nalgebra::Matrix3::from_fn(|i, j| -m[i][j]);
    let mut a = nalgebra::DMatrix::zeros(6, 6);
    a.view_mut((0, 3), (3, 3)).fill_with_identity();
    a.view_mut((3, 0), (3, 3)).copy_from(&block(k));
    a.view_mut((3, 3), (3, 3)).copy_from(&block(d));
    a
}

/// The flapping eigenvalues (per rev) at μ from the compiled D and K
/// (`tpp_damping`, `tpp_stiffness`): those of [[0, I], [−K, −D]].
pub fn flap_modes(h: &Helicopter, mu: f64) -> Result<Vec<(f64, f64)>, RotorError> {
    let (p, inputs) = (tpp_params(h), tpp_inputs(mu));
    let d = tpp::tpp_damping(&p, &inputs);
    let k = tpp::tpp_stiffness(&p, &inputs);
    eigenvalues(state_matrix(&d, &k))
}

/// The flapping eigenvalues (per rev) of the compiled rotor_tpp's
/// `jacobian_state` at μ.
pub fn compiled_flap_modes(h: &Helicopter, mu: f64) -> Result<Vec<(f64, f64)>, RotorError> {
    let j = tpp::jacobian_state(&[0.0; 3], &[0.0; 3], &tpp_params(h), &tpp_inputs(mu));
    eigenvalues(nalgebra::DMatrix::from_fn(6, 6, |r, c| j[r][c]))
}

/// Steady flapping of the compiled rotor_tpp at hover for cyclic (A1s, B1s)
/// (NaN if K is singular).
pub fn hover_flapping(p: &[f64; tpp::params::LEN], a1s: f64, b1s: f64) -> [f64; 3] {
    let mut inputs = [0.0; tpp::inputs::LEN];
    inputs[tpp::inputs::A1S] = a1s;
    inputs[tpp::inputs::B1S] = b1s;
    inputs[tpp::inputs::THETA0] = 0.1;
    inputs[tpp::inputs::LAMBDA] = -0.05;
    let k = tpp::tpp_stiffness(p, &inputs);
    let f = tpp::tpp_forcing(p, &inputs);
    let k = nalgebra::DMatrix::from_fn(3, 3, |i, j| k[i][j]);
    match lu_solve(k, &nalgebra::DVector::from_column_slice(&f)) {
        Some(x) => [x[0], x[1], x[2]],
        None => [f64::NAN; 3],
    }
}

/// The rotor parameters the control phasing depends on (the rest of
/// rotor_tpp's parameters do not enter it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhasingParameters {
    /// Lock number γ.
    pub gamma: f64,
    /// Hinge offset ε.
    pub epsilon: f64,
    /// Hinge spring K_β/(I_βΩ²).
    pub kbeta: f64,
    /// Pitch–flap coupling K1.
    pub k1: f64,
    /// R M_β/I_β.
    pub mbeta: f64,
}

impl PhasingParameters {
    /// A data set's.
    pub fn of(h: &Helicopter) -> PhasingParameters {
        PhasingParameters {
            gamma: h.lock_number(),
            epsilon: h.get("epsilon"),
            kbeta: h.kbeta(),
            k1: h.get("K1"),
            mbeta: h.mbeta(),
        }
    }

    fn params(&self) -> [f64; tpp::params::LEN] {
        let mut p = [0.0; tpp::params::LEN];
        p[tpp::params::GAMMA] = self.gamma;
        p[tpp::params::EPSILON] = self.epsilon;
        p[tpp::params::KBETA] = self.kbeta;
        p[tpp::params::K1] = self.k1;
        p[tpp::params::MBETA] = self.mbeta;
        p
    }

    /// The control-phasing matrix G of (16)–(17) at hover, k1 = k2 = 1:
    /// (A1s, B1s) = G (δ_A, δ_L) (the generated `control_phasing`).
    pub fn matrix(&self) -> [[f64; 2]; 2] {
        tpp::control_phasing(&self.params())
    }

    /// The control advance angle φ = atan(G₁₀/G₀₀), rad (the generated
    /// `control_advance`).
    pub fn advance(&self) -> f64 {
        let [tan_phi] = tpp::control_advance(&self.params());
        tan_phi.atan()
    }
}

/// The largest distance from an eigenvalue of `a` to the nearest of `b`
/// (and back): zero when the two sets are the same.
pub fn eigenvalue_distance(a: &[(f64, f64)], b: &[(f64, f64)]) -> f64 {
    // the nearest as −max(−d), so that a NaN distance propagates too
    let one_way = |x: &[(f64, f64)], y: &[(f64, f64)]| {
        x.iter()
            .map(|p| {
                -y.iter()
                    .map(|q| -(p.0 - q.0).hypot(p.1 - q.1))
                    .fold(f64::NEG_INFINITY, nan_max)
            })
            .fold(0.0, nan_max)
    };
    nan_max(one_way(a, b), one_way(b, a))
}

fn deg(x: f64) -> f64 {
    x / DEG
}

fn uniform_mbeta(eps: f64) -> f64 {
    1.5 / (1.0 - eps)
}

/// The data sets as a Markdown table (every parameter, from
/// `kanegen_rotor_data`), with the derived nondimensional rotor numbers.
pub fn data_table() -> String {
    let mut s = String::from(
        "# The helicopter data sets\n\nWritten by `cargo run --release -- simulate rotor` from \
         `kanegen_rotor_data` (sources and estimates: `docs/rotor-helicopters.md`).\n\n| parameter | unit |",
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
pub fn run(out: &Path) -> Result<String, Error> {
    let write = |name: &str, text: &str| crate::write_file(&out.join(name), text);
    write("data-sets.md", &data_table())?;
    let mut md = String::from(SUMMARY_HEAD);
    let trims = trim_section(out, &mut md)?;
    steps_section(out, &mut md, &trims)?;
    phasing_section(out, &mut md)?;
    modes_section(&mut md, &trims)?;
    md.push_str(SUMMARY_TAIL);
    write("summary.md", &md)?;
    Ok(md)
}

/// The trim at μ = 0.1 of a data set from the trim table.
fn trim_at_0_1<'a>(trims: &'a [Trim], h: &Helicopter) -> Result<&'a Trim, RotorError> {
    trims
        .iter()
        .find(|t| t.helicopter == h.name && (t.mu - 0.1).abs() < 1e-12)
        .ok_or(RotorError::NoTrim {
            helicopter: h.name,
            mu: 0.1,
        })
}

/// The trim tables, `trim.csv` and the trim curves: every data set at
/// every advance ratio.
fn trim_section(out: &Path, md: &mut String) -> Result<Vec<Trim>, Error> {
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
        let curve = (0..=12)
            .map(|k| {
                let mu = 0.025 * k as f64;
                trim(h, mu).map(|t| (mu, t))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let curves = TRIM_CURVES
            .iter()
            .map(|spec| Curve::from_spec(spec, curve.iter().map(|(mu, t)| (*mu, t))))
            .collect();
        let title = format!("{}: trim against advance ratio", h.title);
        let figure = Figure {
            title: &title,
            y_label: "deg",
            curves,
        };
        write_svg_xy(
            &out.join(format!("trim-{}.svg", h.name)),
            &figure,
            "μ (V/ΩR)",
        )?;
    }
    Ok(trims)
}

/// The curves of the trim figures against μ (the trim's values in degrees).
const TRIM_CURVES: [CurveSpec<Trim>; 4] = [
    ("collective θ0", |t| deg(t.controls[0]), false),
    ("longitudinal cyclic B1s", |t| deg(t.controls[2]), false),
    ("lateral cyclic A1s", |t| deg(t.controls[1]), false),
    ("pitch attitude θ", |t| deg(t.attitude[1]), true),
];

/// The responses to 1° cyclic steps from trim at μ = 0.1, `steps.csv` and
/// their figures.
fn steps_section(out: &Path, md: &mut String, trims: &[Trim]) -> Result<(), Error> {
    // ----- cyclic steps ------------------------------------------------------
    md.push_str("## Responses to 1° cyclic steps from trim at μ = 0.1\n\n");
    md.push_str("Peak rate changes in the first second after the step (on-axis, off-axis) and the off-axis ratio; the last column flies the same stick step through the control phasing of (16)–(17) (hover G, k1 = k2 = 1).\n\n| helicopter | step | on-axis peak (°/s) | off-axis peak (°/s) | off/on | off/on with phasing |\n|---|---|---|---|---|---|\n");
    let mut step_rows = Vec::new();
    for h in HELICOPTERS.iter() {
        let g = PhasingParameters::of(h).matrix();
        let t0 = trim_at_0_1(trims, h)?.clone();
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
                        .fold(0.0, nan_max)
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

/// One curve of the advance angle: φ (deg) at each abscissa x of `xs`,
/// the parameters from `at(x)`; each point also a row of `phasing.csv`
/// (γ, ε, K̄β, K1, φ).
fn advance_curve(
    label: &'static str,
    xs: impl Iterator<Item = f64>,
    at: impl Fn(f64) -> PhasingParameters,
    rows: &mut Vec<Vec<f64>>,
    reference: bool,
) -> Curve<'static> {
    let points = xs
        .map(|x| {
            let p = at(x);
            let phi = deg(p.advance());
            rows.push(vec![p.gamma, p.epsilon, p.kbeta, p.k1, phi]);
            (x, phi)
        })
        .collect();
    Curve {
        label,
        points,
        reference,
    }
}

/// The control phasing: its advance against K̄β, γ and ε, `phasing.csv`,
/// and each data set's phasing.
fn phasing_section(out: &Path, md: &mut String) -> Result<(), Error> {
    // ----- control phasing ---------------------------------------------------
    md.push_str(PHASING_TEXT);
    let mut ph_rows = Vec::new();
    let uniform = |gamma: f64, epsilon: f64, kbeta: f64, k1: f64| PhasingParameters {
        gamma,
        epsilon,
        kbeta,
        k1,
        mbeta: uniform_mbeta(epsilon),
    };
    let labels_k = ["ε = 0", "ε = 0.05", "ε = 0.10", "ε = 0.15"];
    let mut curves_k = Vec::new();
    for (label, eps) in labels_k.into_iter().zip([0.0, 0.05, 0.1, 0.15]) {
        let kb = (0..=40).map(|k| 0.01 * k as f64);
        let at = |kb: f64| uniform(8.0, eps, kb, 0.0);
        curves_k.push(advance_curve(label, kb, at, &mut ph_rows, false));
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
    let labels_g = ["K̄β = 0.05", "K̄β = 0.1", "K̄β = 0.2", "K̄β = 0.1, K1 = 0.5"];
    let mut curves_g = Vec::new();
    for (i, (label, (kb, k1))) in labels_g
        .into_iter()
        .zip([(0.05, 0.0), (0.1, 0.0), (0.2, 0.0), (0.1, 0.5)])
        .enumerate()
    {
        let gamma = (0..=36).map(|k| 3.0 + 0.25 * k as f64);
        let at = |g: f64| uniform(g, 0.05, kb, k1);
        curves_g.push(advance_curve(label, gamma, at, &mut ph_rows, i == 3));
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
        let pp = PhasingParameters::of(h);
        let p = tpp_params(h);
        let g = pp.matrix();
        // pure lateral stick δ_A = 1° (wanted: b1 only); without phasing the
        // stick drives A1s alone, with phasing (A1s, B1s) = G (δ_A, 0)
        let plain = hover_flapping(&p, DEG, 0.0);
        let mixed = hover_flapping(&p, g[0][0] * DEG, g[1][0] * DEG);
        md.push_str(&format!(
            "| {} | {:.2} | {:.3} | {:.1} | a1/b1 = {:.3} | a1/b1 = {:.1e} |\n",
            h.name,
            pp.gamma,
            hover_p2(h),
            deg(pp.advance()),
            plain[1] / plain[2],
            mixed[1] / mixed[2]
        ));
    }
    md.push('\n');
    Ok(())
}

/// Eigenvalues as text: each complex pair once (`re ± imi`), real roots
/// alone, those with `keep(λ)` only.
fn eigenvalue_text(ev: &[(f64, f64)], keep: impl Fn(&(f64, f64)) -> bool) -> String {
    let txt: Vec<String> = ev
        .iter()
        .filter(|e| e.1 >= 0.0 && keep(e))
        .map(|e| {
            if e.1 == 0.0 {
                format!("{:.3}", e.0)
            } else {
                format!("{:.3} ± {:.3}i", e.0, e.1)
            }
        })
        .collect();
    txt.join(", ")
}

/// The flapping modes (from the compiled D, K and from the compiled
/// Jacobian) and the helicopter's rigid-body modes at trim.
fn modes_section(md: &mut String, trims: &[Trim]) -> Result<(), Error> {
    // ----- modes -------------------------------------------------------------
    md.push_str("## Flapping modes (per rev), compiled D, K and compiled `jacobian_state` of `rotor_tpp`\n\n| helicopter | μ | eigenvalues (per rev) | Jacobian − D, K |\n|---|---|---|---|\n");
    for h in HELICOPTERS.iter() {
        for mu in [0.0, 0.3] {
            let from_dk = flap_modes(h, mu)?;
            let compiled = compiled_flap_modes(h, mu)?;
            let diff = eigenvalue_distance(&from_dk, &compiled);
            md.push_str(&format!(
                "| {} | {mu:.1} | {} | {diff:.1e} |\n",
                h.name,
                eigenvalue_text(&from_dk, |_| true)
            ));
        }
    }
    md.push_str("\n## Helicopter modes at trim (μ = 0.1), rigid-body part\n\nEigenvalues of the generated `jacobian_state` without x, y, z, ψ (neutral); |λ| < 6 rad/s (the flapping modes are near Ω).\n\n| helicopter | eigenvalues (rad/s) |\n|---|---|\n");
    for h in HELICOPTERS.iter() {
        let t0 = trim_at_0_1(trims, h)?;
        let p = params(h);
        let j = heli::jacobian_state(&t0.q, &t0.u, &p, &t0.controls).map_err(|error| {
            RotorError::Kernel {
                helicopter: h.name,
                error,
            }
        })?;
        let keep: Vec<usize> = (0..18)
            .filter(|i| ![0, 1, 2, 5].contains(i))
            .filter(|&i| !(is_teetering(h) && (i == 6 || i == 15)))
            .collect();
        let n = keep.len();
        let ev = eigenvalues(nalgebra::DMatrix::from_fn(n, n, |r, c| j[keep[r]][keep[c]]))?;
        let text = eigenvalue_text(&ev, |e| e.0.hypot(e.1) < 6.0);
        md.push_str(&format!("| {} | {text} |\n", h.name));
    }
    Ok(())
}

/// `kanegen simulate rotor`.
pub fn run_cli(out: &Path) -> Result<String, Error> {
    run(out)
}

const SUMMARY_HEAD: &str = "# Seed 002: Chen's nine-degree-of-freedom helicopter

Written by `cargo run --release -- simulate rotor` (`scenarios/src/rotor.rs`)
from the generated kernels `kanegen_kernels::helicopter` and
`kanegen_kernels::rotor_tpp`; data sets and their sources in
`kanegen_rotor_data` and `docs/rotor-helicopters.md`. Angles in degrees;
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
