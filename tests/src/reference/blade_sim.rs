//! An independent, blade-by-blade time simulation of Chen's rotor (seed
//! 002): N rigid blades on flapping hinges (or one teetering pair), each
//! integrating its own flapping equation at ψᵢ = ψ + 2πi/N with its own
//! loads from numerical radial quadrature. No harmonic balance anywhere:
//! the flapping is whatever the integration gives, the loads are summed
//! over the blades at every instant and averaged over a revolution.
//!
//! Written by hand from the physical model (nothing here is produced by the
//! generator): quasi-steady strip theory with the small-angle velocities
//!
//! - Ū_T = x + μ sin ψ − μ_y cos ψ,
//! - Ū_P = λ − β(μ cos ψ + μ_y sin ψ) − β′(x − ε) + x(p̄ sin ψ + q̄ cos ψ),
//! - θ = θ0 − A1c cos ψ − B1c sin ψ + x θ_t − K1 β,
//! - normal force f_n = Ū_T²θ + Ū_TŪ_P, in-plane (direction of rotation)
//!   f_t = Ū_TŪ_Pθ + Ū_P² − (δ/a)Ū_T² per ½ρac(ΩR)²,
//!
//! and the blade's inertia about its hinge (per I_βΩ², time ψ = Ωt):
//! β″ + (1 + εm̄)β = (γ/2)∫_ε^1 (x − ε) f_n dx + (1 + εm̄)[2(p̄ cos ψ −
//! q̄ sin ψ) + ṗ̄ sin ψ + q̇̄ cos ψ] + m̄ n̄ − k̄_β β, with m̄ = R M_β/I_β: the
//! centrifugal, Coriolis and angular-acceleration loads of the element mass
//! ∫(ε + y) y dm = (I_β + e M_β)/R² and the hub's normal acceleration n̄.
//! The radial integrals use 12-point Gauss–Legendre quadrature on [ε, 1].
//!
//! Loads one blade applies to the hub (forces per I_βΩ²/R, moments per
//! I_βΩ², hub frame x at ψ = 0, y at 90°, z up):
//! - F_z = (γ/2)∫f_n dx − m̄β″ + 2(εm̃ + m̄)(p̄ cos ψ − q̄ sin ψ), with
//!   m̃ = R²m_b/I_β (relative and Coriolis accelerations only: the airframe
//!   carries the rest);
//! - F_x = (γ/2)∫(−β cos ψ f_n − sin ψ f_t) dx and
//!   F_y = (γ/2)∫(−β sin ψ f_n + cos ψ f_t) dx;
//! - pitching moment −cos ψ(εF_z + k̄_ββ), rolling moment
//!   −sin ψ(εF_z + k̄_ββ), torque −(γ/2)∫x f_t dx.

use core::convert::Infallible;
use kanegen_loops::integrate::{rk4_in_place, Stages};

/// Gauss–Legendre nodes and weights on [−1, 1] (12 points).
const GL12: [(f64, f64); 6] = [
    (0.125_233_408_511_468_9, 0.249_147_045_813_402_8),
    (0.367_831_498_998_180_2, 0.233_492_536_538_354_8),
    (0.587_317_954_286_617_4, 0.203_167_426_723_065_9),
    (0.769_902_674_194_304_7, 0.160_078_328_543_346_2),
    (0.904_117_256_370_474_9, 0.106_939_325_995_318_4),
    (0.981_560_634_246_719_3, 0.047_175_336_386_511_8),
];

/// ∫ₐᵇ f(x) dx by 12-point Gauss–Legendre quadrature.
pub fn quadrature(a: f64, b: f64, f: impl Fn(f64) -> f64) -> f64 {
    let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
    GL12.iter()
        .map(|&(x, w)| w * (f(m + h * x) + f(m - h * x)))
        .sum::<f64>()
        * h
}

/// The rotor.
#[derive(Clone, Copy, Debug)]
pub struct Rotor {
    /// Number of blades (2 for the teetering rotor).
    pub blades: usize,
    /// A teetering pair (blade 2 flaps a0 − δ when blade 1 flaps a0 + δ).
    pub teetering: bool,
    /// Lock number γ.
    pub gamma: f64,
    /// Hinge offset ε = e/R (0 for the teetering rotor).
    pub epsilon: f64,
    /// Hinge spring K_β/(I_βΩ²) per blade (half the teeter spring).
    pub kbeta: f64,
    /// Pitch–flap coupling K1.
    pub k1: f64,
    /// R M_β/I_β.
    pub mbeta: f64,
    /// R² m_b/I_β.
    pub mblade: f64,
    /// Profile drag over lift slope, δ/a.
    pub delta_a: f64,
    /// Precone a0 of the teetering rotor.
    pub precone: f64,
}

/// The operating condition (constant in time).
#[derive(Clone, Copy, Debug, Default)]
pub struct Condition {
    /// μ along ψ = 0.
    pub mu: f64,
    /// μ along ψ = 90°.
    pub mu_y: f64,
    /// λ.
    pub lambda: f64,
    /// The blade pitch.
    pub pitch: Pitch,
    /// p/Ω.
    pub p: f64,
    /// q/Ω.
    pub q: f64,
    /// ṗ/Ω².
    pub pdot: f64,
    /// q̇/Ω².
    pub qdot: f64,
    /// n̄.
    pub nz: f64,
}

/// The blade pitch θ = θ0 − A1c cos ψ − B1c sin ψ + x θ_t (before the
/// pitch–flap coupling).
#[derive(Clone, Copy, Debug, Default)]
pub struct Pitch {
    /// Collective θ0.
    pub theta0: f64,
    /// Twist θ_t.
    pub theta_t: f64,
    /// Lateral cyclic A1c.
    pub a1c: f64,
    /// Longitudinal cyclic B1c.
    pub b1c: f64,
}

/// Section loads of one element at x: (f_n, f_t).
pub fn section(r: &Rotor, c: &Condition, psi: f64, beta: f64, beta_d: f64, x: f64) -> (f64, f64) {
    let (s, co) = psi.sin_cos();
    let ut = x + c.mu * s - c.mu_y * co;
    let up = c.lambda - beta * (c.mu * co + c.mu_y * s) - beta_d * (x - r.epsilon)
        + x * (c.p * s + c.q * co);
    let th = &c.pitch;
    let theta = th.theta0 - th.a1c * co - th.b1c * s + x * th.theta_t - r.k1 * beta;
    let f_n = ut * ut * theta + ut * up;
    let f_t = ut * up * theta + up * up - r.delta_a * ut * ut;
    (f_n, f_t)
}

/// Every moment on one blade about its hinge except its inertia β″ and its
/// spring, per I_βΩ².
fn hinge_moment(r: &Rotor, c: &Condition, psi: f64, beta: f64, beta_d: f64) -> f64 {
    let (s, co) = psi.sin_cos();
    let aero = 0.5
        * r.gamma
        * quadrature(r.epsilon, 1.0, |x| {
            (x - r.epsilon) * section(r, c, psi, beta, beta_d, x).0
        });
    let k = 1.0 + r.epsilon * r.mbeta;
    aero - k * beta + k * (2.0 * (c.p * co - c.q * s) + c.pdot * s + c.qdot * co) + r.mbeta * c.nz
}

/// The flapping states: (β, β′) of every blade (teetering: δ, δ′ only).
pub type State = Vec<[f64; 2]>;

fn derivative(r: &Rotor, c: &Condition, psi: f64, x: &State) -> State {
    if r.teetering {
        let [d, dd] = x[0];
        let m1 = hinge_moment(r, c, psi, r.precone + d, dd);
        let m2 = hinge_moment(r, c, psi + std::f64::consts::PI, r.precone - d, -dd);
        // 2δ″ = M₁ − M₂ − 2k̄δ
        return vec![[dd, 0.5 * (m1 - m2) - r.kbeta * d]];
    }
    let n = r.blades as f64;
    x.iter()
        .enumerate()
        .map(|(i, &[b, bd])| {
            let psi_i = psi + 2.0 * std::f64::consts::PI * i as f64 / n;
            [bd, hinge_moment(r, c, psi_i, b, bd) - r.kbeta * b]
        })
        .collect()
}

fn rk4(r: &Rotor, c: &Condition, psi: f64, x: &State, h: f64) -> State {
    // the integrator works on flat slices: (β, β′) of blade i at 2i, 2i + 1
    let f = |psi: f64, y: &[f64], dy: &mut [f64]| -> Result<(), Infallible> {
        let y: State = y.chunks_exact(2).map(|b| [b[0], b[1]]).collect();
        dy.copy_from_slice(derivative(r, c, psi, &y).as_flattened());
        Ok(())
    };
    let mut out = x.clone();
    let n = 2 * x.len();
    let mut buf = vec![0.0; 5 * n];
    let mut parts = buf.chunks_exact_mut(n);
    let mut part = || parts.next().unwrap_or_default();
    let (k1, k2, k3, k4, y) = (part(), part(), part(), part(), part());
    let stages = Stages {
        k: [k1, k2, k3, k4],
        y,
    };
    match rk4_in_place(f, psi, h, out.as_flattened_mut(), stages) {
        Ok(()) => out,
        Err(never) => match never {},
    }
}

/// The blades' flap angles, rates and accelerations at ψ (blade i at
/// ψ + 2πi/N; a teetering pair as two blades a0 ± δ).
fn blades(r: &Rotor, c: &Condition, psi: f64, x: &State) -> Vec<(f64, f64, f64, f64)> {
    let dx = derivative(r, c, psi, x);
    if r.teetering {
        let [d, dd] = x[0];
        let ddd = dx[0][1];
        let pi = std::f64::consts::PI;
        return vec![
            (psi, r.precone + d, dd, ddd),
            (psi + pi, r.precone - d, -dd, -ddd),
        ];
    }
    let n = r.blades as f64;
    x.iter()
        .zip(&dx)
        .enumerate()
        .map(|(i, (&[b, bd], d))| (psi + 2.0 * std::f64::consts::PI * i as f64 / n, b, bd, d[1]))
        .collect()
}

/// The revolution-averaged loads [T, H, Y, M_H, L_H, Q] of N blades whose
/// flapping is imposed as β = a0 − a1 cos ψ − b1 sin ψ, the coefficients
/// with rates `ad` (ȧ/Ω) and accelerations `add` (ä/Ω²) frozen over the
/// revolution, by quadrature over `steps` azimuths: the tip-path-plane
/// loads computed numerically, no dynamics and no symbolic algebra.
pub fn loads_of_imposed_flapping(
    r: &Rotor,
    c: &Condition,
    a: [f64; 3],
    ad: [f64; 3],
    add: [f64; 3],
    steps: usize,
) -> [f64; 6] {
    let mut out = [0.0; 6];
    let free = Rotor {
        blades: 1,
        teetering: false,
        ..*r
    };
    for k in 0..steps {
        let psi = 2.0 * std::f64::consts::PI * k as f64 / steps as f64;
        let (s, co) = psi.sin_cos();
        let beta = a[0] - a[1] * co - a[2] * s;
        let beta_d = ad[0] - (ad[1] + a[2]) * co - (ad[2] - a[1]) * s;
        let beta_dd =
            add[0] - (add[1] + 2.0 * ad[2] - a[1]) * co - (add[2] - 2.0 * ad[1] - a[2]) * s;
        let hg = 0.5 * r.gamma;
        let fz =
            hg * quadrature(r.epsilon, 1.0, |x| {
                section(&free, c, psi, beta, beta_d, x).0
            }) - r.mbeta * beta_dd
                + 2.0 * (r.epsilon * r.mblade + r.mbeta) * (c.p * co - c.q * s);
        let fx = hg
            * quadrature(r.epsilon, 1.0, |x| {
                let (f_n, f_t) = section(&free, c, psi, beta, beta_d, x);
                -beta * co * f_n - s * f_t
            });
        let fy = hg
            * quadrature(r.epsilon, 1.0, |x| {
                let (f_n, f_t) = section(&free, c, psi, beta, beta_d, x);
                -beta * s * f_n + co * f_t
            });
        let q = -hg
            * quadrature(r.epsilon, 1.0, |x| {
                x * section(&free, c, psi, beta, beta_d, x).1
            });
        let hinge = r.epsilon * fz + r.kbeta * beta;
        let v = [fz, fx, fy, -co * hinge, -s * hinge, q];
        for (o, x) in out.iter_mut().zip(v) {
            *o += x * r.blades as f64 / steps as f64;
        }
    }
    out
}

/// Instantaneous rotor loads summed over the blades: [T, H, Y, M_H, L_H, Q].
pub fn loads(r: &Rotor, c: &Condition, psi: f64, x: &State) -> [f64; 6] {
    let mut out = [0.0; 6];
    for (psi_i, b, bd, bdd) in blades(r, c, psi, x) {
        let (s, co) = psi_i.sin_cos();
        let hg = 0.5 * r.gamma;
        let fz = hg * quadrature(r.epsilon, 1.0, |xx| section(r, c, psi_i, b, bd, xx).0)
            - r.mbeta * bdd
            + 2.0 * (r.epsilon * r.mblade + r.mbeta) * (c.p * co - c.q * s);
        let fx = hg
            * quadrature(r.epsilon, 1.0, |xx| {
                let (f_n, f_t) = section(r, c, psi_i, b, bd, xx);
                -b * co * f_n - s * f_t
            });
        let fy = hg
            * quadrature(r.epsilon, 1.0, |xx| {
                let (f_n, f_t) = section(r, c, psi_i, b, bd, xx);
                -b * s * f_n + co * f_t
            });
        let q = -hg * quadrature(r.epsilon, 1.0, |xx| xx * section(r, c, psi_i, b, bd, xx).1);
        let hinge = r.epsilon * fz + r.kbeta * b;
        out[0] += fz;
        out[1] += fx;
        out[2] += fy;
        out[3] += -co * hinge;
        out[4] += -s * hinge;
        out[5] += q;
    }
    out
}

/// The periodic steady state of a simulation: blade 1's first-harmonic
/// flapping and the revolution-averaged rotor loads.
#[derive(Clone, Debug)]
pub struct Steady {
    /// a0, a1, b1 of blade 1 (β = a0 − a1 cos ψ − b1 sin ψ + higher
    /// harmonics), from its last revolution.
    pub flapping: [f64; 3],
    /// The revolution-averaged loads [T, H, Y, M_H, L_H, Q] summed over the
    /// blades.
    pub loads: [f64; 6],
    /// The largest change of a0, a1, b1 between the last two revolutions
    /// (convergence to the periodic state).
    pub drift: f64,
    /// The amplitude of blade 1's harmonics above the first in its last
    /// revolution (what harmonic balance neglects).
    pub higher_harmonics: f64,
}

/// Integrates `revolutions` revolutions from rest at `steps` RK4 steps per
/// revolution and returns the last revolution's periodic state.
pub fn steady_state(r: &Rotor, c: &Condition, revolutions: usize, steps: usize) -> Steady {
    let n_states = if r.teetering { 1 } else { r.blades };
    let mut x: State = vec![[0.0, 0.0]; n_states];
    let h = 2.0 * std::f64::consts::PI / steps as f64;
    let mut previous = [f64::NAN; 3];
    let mut result = None;
    for rev in 0..revolutions {
        let mut sums = [0.0; 3];
        let mut load_sum = [0.0; 6];
        let mut samples = Vec::with_capacity(steps);
        for k in 0..steps {
            let psi = (rev * steps + k) as f64 * h;
            let beta1 = blades(r, c, psi, &x)[0].1;
            samples.push((psi, beta1));
            sums[0] += beta1;
            sums[1] += -2.0 * beta1 * psi.cos();
            sums[2] += -2.0 * beta1 * psi.sin();
            let l = loads(r, c, psi, &x);
            for (acc, v) in load_sum.iter_mut().zip(l) {
                *acc += v;
            }
            x = rk4(r, c, psi, &x, h);
        }
        let a = sums.map(|s| s / steps as f64);
        let drift = (0..3)
            .map(|i| (a[i] - previous[i]).abs())
            .fold(0.0, kanegen_compare::nan_max);
        previous = a;
        if rev + 1 == revolutions {
            let higher = samples
                .iter()
                .map(|&(psi, b)| (b - (a[0] - a[1] * psi.cos() - a[2] * psi.sin())).abs())
                .fold(0.0, f64::max);
            result = Some(Steady {
                flapping: a,
                loads: load_sum.map(|s| s / steps as f64),
                drift,
                higher_harmonics: higher,
            });
        }
    }
    result.unwrap_or(Steady {
        flapping: [f64::NAN; 3],
        loads: [f64::NAN; 6],
        drift: f64::NAN,
        higher_harmonics: f64::NAN,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quadrature_is_exact_for_polynomials_of_degree_23() {
        let f = |x: f64| x.powi(23) - 3.0 * x.powi(7) + 1.0;
        let exact = |x: f64| x.powi(24) / 24.0 - 3.0 * x.powi(8) / 8.0 + x;
        let (a, b) = (0.07, 1.0);
        assert!((quadrature(a, b, f) - (exact(b) - exact(a))).abs() < 1e-15);
    }

    #[test]
    fn hover_with_collective_only_cones_without_tilt() {
        // classical: a0 = γ(θ0/8 + θt/10 + λ/6)/P² at ε = 0, k̄ = 0 (P² = 1)
        let r = Rotor {
            blades: 3,
            teetering: false,
            gamma: 8.0,
            epsilon: 0.0,
            kbeta: 0.0,
            k1: 0.0,
            mbeta: 1.5,
            mblade: 3.0,
            delta_a: 0.0,
            precone: 0.0,
        };
        let c = Condition {
            pitch: Pitch {
                theta0: 0.15,
                theta_t: -0.1,
                ..Pitch::default()
            },
            lambda: -0.06,
            ..Condition::default()
        };
        let s = steady_state(&r, &c, 30, 360);
        let a0 = 8.0 * (0.15 / 8.0 - 0.1 / 10.0 - 0.06 / 6.0);
        assert!((s.flapping[0] - a0).abs() < 1e-10, "{:?}", s.flapping);
        assert!(s.flapping[1].abs() < 1e-10 && s.flapping[2].abs() < 1e-10);
        // thrust: N (γ/2)(θ0/3 + θt/4 + λ/2)
        let t = 3.0 * 4.0 * (0.15 / 3.0 - 0.1 / 4.0 - 0.06 / 2.0);
        assert!((s.loads[0] - t).abs() < 1e-10, "{:?}", s.loads);
    }
}
