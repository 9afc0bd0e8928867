//! ADRC behaviour tests: the observer against a known disturbance, and the
//! pitch cascade on a hand-written short-period model.
// the step run is this test's own: a failure unwraps into a test failure
// (the workspace lints deny unwrap outside `#[test]` functions)
#![allow(clippy::unwrap_used)]

use kanegen_compare::nan_max;
use kanegen_flight::adrc::{AdrcLoop, Eso, EsoGains, MgaAdrc, MgaAdrcConfig, Nlsef, OutputLimits};
use kanegen_loops::integrate::rk4_infallible;

/// The extended state observer on `ẏ = f(t) + b u` with a known `f` and a
/// known open-loop input `u`: after the transient `z2` follows `f`.
///
/// Expected error: linearised, `z2` lags `f` by `β1 / (β2 δ^(α−1))`, so
/// `|z2 − f| ≈ max|ḟ| · β1/(β2 δ^(α−1))` = 8.0e-3 (inner gains) and 6.7e-2
/// (outer gains) for `f = sin t + 0.5`; measured 7.6e-3 and 6.6e-2. The
/// bounds are those with some margin.
#[test]
fn eso_estimates_a_known_disturbance() {
    let f = |t: f64| libm::sin(t) + 0.5;
    let big_f = |t: f64| 1.0 - libm::cos(t) + 0.5 * t; // ∫₀ᵗ f
    let u = |t: f64| 0.3 * libm::sin(2.0 * t);
    let big_u = |t: f64| 0.15 * (1.0 - libm::cos(2.0 * t)); // ∫₀ᵗ u
    let b = 2.0;
    for (name, gains, bound) in [
        ("inner (paper)", MgaAdrcConfig::PAPER.inner_eso, 0.02),
        ("outer (paper)", MgaAdrcConfig::PAPER.outer_eso, 0.08),
    ] {
        let mut eso = Eso::new(gains, b).unwrap();
        let dt = 1e-3;
        let mut worst: f64 = 0.0;
        let mut worst_y: f64 = 0.0;
        for k in 0..10_000 {
            let t = k as f64 * dt;
            let y = big_f(t) + b * big_u(t); // exact plant output, y(0) = 0
                                             // u is held over the step (zero-order hold): use its midpoint
                                             // value so the observer's input is what the plant integrates.
            let u_step = (big_u(t + dt) - big_u(t)) / dt;
            if t >= 1.0 {
                worst = nan_max(worst, (eso.z2() - f(t)).abs());
                worst_y = nan_max(worst_y, (eso.z1() - y).abs());
            }
            eso.update(y, u_step, dt).unwrap();
        }
        let _ = u;
        println!(
            "ESO {name}: max |z2 - f| = {worst:.3e}, max |z1 - y| = {worst_y:.3e} over 1..10 s"
        );
        assert!(worst < bound, "{name}: {worst}");
    }
}

/// A short-period model of my own (not the paper's):
/// `α̇ = r + Zα α`, `ṙ = Mα α + Mq r + Mδ δ + d(t)`.
struct ShortPeriod {
    z_alpha: f64,
    m_alpha: f64,
    m_q: f64,
    m_delta: f64,
}

impl ShortPeriod {
    fn deriv(&self, x: [f64; 2], delta: f64, d: f64) -> [f64; 2] {
        let [alpha, r] = x;
        [
            r + self.z_alpha * alpha,
            self.m_alpha * alpha + self.m_q * r + self.m_delta * delta + d,
        ]
    }

    fn rk4(&self, x: [f64; 2], delta: f64, d: f64, h: f64) -> [f64; 2] {
        rk4_infallible(|_, y| self.deriv(*y, delta, d), 0.0, h, &x)
    }
}

struct StepResult {
    overshoot: f64,
    settle_2pct: f64,
    final_error: f64,
    worst_after_disturbance: f64,
    max_elevator: f64,
}

/// α* steps 0 → 0.1 rad at t = 0; a pitching-moment disturbance of
/// 0.3 rad/s² comes on at t = 3 s; run 6 s at 1 kHz.
fn run_step(plant: &ShortPeriod, g1_used: f64, cfg: &MgaAdrcConfig) -> StepResult {
    let mut ctl = MgaAdrc::new(cfg, g1_used).unwrap();
    ctl.reset(0.0, 0.0, 0.0).unwrap();
    let dt = 1e-3;
    let cmd = 0.1;
    let mut x = [0.0, 0.0];
    let mut peak: f64 = 0.0;
    let mut settle = 0.0;
    let mut worst_dist: f64 = 0.0;
    let mut max_elev: f64 = 0.0;
    for k in 0..6000 {
        let t = k as f64 * dt;
        let d = if t >= 3.0 { 0.3 } else { 0.0 };
        let out = ctl.step(x[0], x[1], cmd, g1_used, dt).unwrap();
        max_elev = nan_max(max_elev, out.delta_z.abs());
        x = plant.rk4(x, out.delta_z, d, dt);
        if t < 3.0 {
            peak = nan_max(peak, x[0]);
            if (x[0] - cmd).abs() > 0.02 * cmd {
                settle = t + dt;
            }
        } else if t >= 4.0 {
            worst_dist = nan_max(worst_dist, (x[0] - cmd).abs());
        }
    }
    StepResult {
        overshoot: (peak - cmd) / cmd,
        settle_2pct: settle,
        final_error: (x[0] - cmd).abs(),
        worst_after_disturbance: worst_dist,
        max_elevator: max_elev,
    }
}

#[test]
fn cascade_tracks_an_alpha_step_without_steady_error() {
    let cases = [
        // name, plant, g1 the controller is told
        (
            "mildly unstable, exact g1",
            ShortPeriod {
                z_alpha: -0.03,
                m_alpha: 1.0,
                m_q: -0.05,
                m_delta: -3.0,
            },
            -3.0,
        ),
        (
            "mildly unstable, g1 30% low",
            ShortPeriod {
                z_alpha: -0.03,
                m_alpha: 1.0,
                m_q: -0.05,
                m_delta: -3.0,
            },
            -2.1,
        ),
        (
            "stable, g1 30% high",
            ShortPeriod {
                z_alpha: -0.03,
                m_alpha: -4.0,
                m_q: -0.05,
                m_delta: -3.0,
            },
            -3.9,
        ),
    ];
    for (cfg_name, cfg) in [
        ("PAPER", MgaAdrcConfig::PAPER),
        ("RATE_LIMITED", MgaAdrcConfig::RATE_LIMITED),
    ] {
        for (name, plant, g1) in &cases {
            let r = run_step(plant, *g1, &cfg);
            println!(
            "{cfg_name}, {name}: overshoot {:.2}%, 2% settling {:.3} s, |e| at 6 s {:.2e} rad, \
             max |e| 1 s after a 0.3 rad/s² step disturbance {:.2e} rad, max |δz| {:.2} deg",
            100.0 * r.overshoot,
            r.settle_2pct,
            r.final_error,
            r.worst_after_disturbance,
            r.max_elevator.to_degrees()
        );
            assert!(r.final_error < 1e-5, "{name}: {}", r.final_error);
            assert!(r.worst_after_disturbance < 1e-4, "{name}");
            assert!(r.settle_2pct < 1.5, "{name}");
        }
    }
}

/// A generic first-order loop: `ẏ = −y + 2 + b u` regulated to a step.
#[test]
fn first_order_loop_rejects_unknown_dynamics() {
    let mut lp = AdrcLoop::new(
        EsoGains {
            beta1: 100.0,
            beta2: 300.0,
            alpha: 0.5,
            delta: 0.01,
        },
        Nlsef {
            beta: 10.0,
            alpha: 0.8,
            delta: 0.01,
        },
        OutputLimits {
            min: -5.0,
            max: 5.0,
            rate: f64::INFINITY,
        },
        1.5,
    )
    .unwrap();
    let b = 1.5;
    let dt = 1e-3;
    let mut y = 0.0;
    for _ in 0..5000 {
        let out = lp.step(y, 1.0, b, dt).unwrap();
        // Exact ZOH solution of ẏ = −y + 2 + b u over dt.
        let ss = 2.0 + b * out.u;
        y = ss + (y - ss) * libm::exp(-dt);
    }
    assert!((y - 1.0).abs() < 1e-6, "{y}");
    // z2 estimates f = −y + 2 = 1.
    assert!((lp.eso().z2() - 1.0).abs() < 1e-3, "{}", lp.eso().z2());
}
