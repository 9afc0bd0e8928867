//! The paper's scenario on a longitudinal model: the ADRC cascade
//! ([`MgaAdrc`]) with the MGA aerodynamic model and the US 1976 atmosphere.
//!
//! Plant (my own, for this test only): a rigid body in the vertical plane,
//! point-mass flight-path dynamics over a flat Earth with `g(h)`,
//! `V̇ = (−D − m g sin γ)/m`, `γ̇ = (L − m g cos γ)/(m V)`, `θ̇ = r`,
//! `ṙ = Mz / I_zequ(Δ)`, `ḣ = V sin γ`, `α = θ − γ`, with `I_zequ` from the
//! paper's eq. (13) and `docs/mga-model.md`'s geometry. It leaves out what
//! only the multibody model has (the wings' inertial forces, the moving
//! mass centre); the wing extension enters through the aerodynamics and
//! `I_zequ`. Scenario: Mach 6 at 30 km, `α* = 3 sign(sin t) + 7` deg, the
//! wings retracting at constant speed between t = 2 s and 4.5 s
//! (eq. (18) read as `Δ = 1.376 − 0.5504 (t − 2)`, see
//! `docs/paper-notes.md`), 10 s at 1 kHz.
// the plant and the run are this test's own: a failure unwraps into a test
// failure (the workspace lints deny unwrap outside `#[test]` functions)
#![allow(clippy::unwrap_used)]

use kanegen_compare::{nan_max, nan_min};
use kanegen_flight::adrc::{MgaAdrc, MgaAdrcConfig};
use kanegen_flight::atmosphere::us1976;
use kanegen_flight::mga_aero::{forces, pitch_control_gain, trim_elevator, AeroParams, AeroState};
use kanegen_loops::integrate::rk4_infallible;
/// The command α* = 3 sign(sin t) + 7 deg (the scenario's).
use kanegen_loops::mga_adrc::alpha_command as alpha_cmd;

const DEG: f64 = std::f64::consts::PI / 180.0;
const MASS: f64 = 1550.0 + 4.0 * 30.0;
const EXT_MAX: f64 = 1.376;

/// The paper's eq. (13) `I_zequ` for a symmetric extension Δ per side
/// (Δ1 = Δ2 = Δ/2 as in `docs/mga-model.md`).
fn i_zequ(ext: f64) -> f64 {
    let (iz, i1, i3, mw, h, eta) = (2612.0, 50.0, 50.0, 30.0, 0.3, 0.7_f64);
    let l1 = 0.9 + ext / 2.0;
    let l2 = 1.5968 + ext;
    let (s, c) = (eta.sin(), eta.cos());
    iz + 4.0 * s * s * i1
        + 4.0 * c * c * i3
        + 4.0 * mw * h * h
        + 2.0 * mw * s * s * (l1 * l1 + l2 * l2)
        - 4.0 * mw * h * s * (l1 + l2)
}

/// Eq. (18), retracting.
fn extension(t: f64) -> f64 {
    if t < 2.0 {
        EXT_MAX
    } else if t < 4.5 {
        EXT_MAX - 0.5504 * (t - 2.0)
    } else {
        0.0
    }
}

/// State: V, γ, θ, r, h.
type X = [f64; 5];

fn deriv(x: &X, elevator: f64, ext: f64, p: &AeroParams) -> X {
    let [v, gamma, theta, r, h] = *x;
    let atm = us1976(h).unwrap();
    let g = atm.gravity_m_s2;
    let st = AeroState::longitudinal(theta - gamma, r, v, elevator, ext);
    let f = forces(&st, &atm, p).unwrap();
    [
        (-f.d - MASS * g * gamma.sin()) / MASS,
        (f.l - MASS * g * gamma.cos()) / (MASS * v),
        r,
        f.mz / i_zequ(ext),
        v * gamma.sin(),
    ]
}

fn rk4(x: &X, elevator: f64, t: f64, h: f64, p: &AeroParams) -> X {
    rk4_infallible(|t, y| deriv(y, elevator, extension(t), p), t, h, x)
}

struct Summary {
    settled_error: f64,
    morph_error: f64,
    overshoot: f64,
    elevator: (f64, f64),
    z12: (f64, f64),
    z22: (f64, f64),
    altitude_change: f64,
    mach_end: f64,
}

fn run(cfg: &MgaAdrcConfig, print: bool) -> Summary {
    let p = AeroParams::MGA;
    let atm = us1976(30_000.0).unwrap();
    let v0 = 6.0 * atm.speed_of_sound_m_s;
    let a0 = 7.0 * DEG;
    let trim = trim_elevator(a0, 6.0, EXT_MAX, &p).unwrap();
    let mut x: X = [v0, 0.0, a0, 0.0, 30_000.0];
    let g1_0 = pitch_control_gain(atm.dynamic_pressure(v0), 6.0, i_zequ(EXT_MAX), &p).unwrap();
    let mut ctl = MgaAdrc::new(cfg, g1_0).unwrap();
    ctl.reset(a0, 0.0, trim).unwrap();
    let dt = 1e-3;
    let mut s = Summary {
        settled_error: 0.0,
        morph_error: 0.0,
        overshoot: 0.0,
        elevator: (f64::INFINITY, f64::NEG_INFINITY),
        z12: (f64::INFINITY, f64::NEG_INFINITY),
        z22: (f64::INFINITY, f64::NEG_INFINITY),
        altitude_change: 0.0,
        mach_end: 0.0,
    };
    let mut last_switch = 0.0;
    let mut prev_cmd = alpha_cmd(0.0);
    for k in 0..10_000 {
        let t = k as f64 * dt;
        let cmd = alpha_cmd(t);
        if cmd != prev_cmd {
            last_switch = t;
            prev_cmd = cmd;
        }
        let [v, gamma, theta, r, h] = x;
        let alpha = theta - gamma;
        let atm = us1976(h).unwrap();
        let g1 = pitch_control_gain(
            atm.dynamic_pressure(v),
            atm.mach(v),
            i_zequ(extension(t)),
            &p,
        )
        .unwrap();
        let out = ctl.step(alpha, r, cmd, g1, dt).unwrap();
        let e = (alpha - cmd).abs();
        if t - last_switch > 1.5 {
            s.settled_error = nan_max(s.settled_error, e);
            if (2.0..=5.0).contains(&t) {
                s.morph_error = nan_max(s.morph_error, e);
            }
        }
        if t > 0.05 {
            // Overshoot past the command, relative to the 6° steps.
            let past = if cmd > 7.0 * DEG {
                alpha - cmd
            } else {
                cmd - alpha
            };
            s.overshoot = nan_max(s.overshoot, past / (6.0 * DEG));
            s.z12 = (nan_min(s.z12.0, out.z12), nan_max(s.z12.1, out.z12));
            s.z22 = (nan_min(s.z22.0, out.z22), nan_max(s.z22.1, out.z22));
        }
        s.elevator = (
            nan_min(s.elevator.0, out.delta_z),
            nan_max(s.elevator.1, out.delta_z),
        );
        if print && k % 250 == 0 {
            println!(
                "t {t:5.2}  Δ {:.3}  α* {:5.2}  α {:6.3}  r {:7.4}  r* {:7.4}  δz {:6.2}  z12 {:8.4}  z22 {:8.4}  g1 {:.3}  M {:.3}  h {:.0}",
                extension(t),
                cmd / DEG,
                alpha / DEG,
                r,
                out.pitch_rate_cmd,
                out.delta_z / DEG,
                out.z12,
                out.z22,
                g1,
                atm.mach(v),
                h
            );
        }
        x = rk4(&x, out.delta_z, t, dt, &p);
    }
    s.altitude_change = x[4] - 30_000.0;
    s.mach_end = us1976(x[4]).unwrap().mach(x[0]);
    s
}

#[test]
fn paper_scenario_tracks_through_the_morphing() {
    let print = std::env::var("MGA_PRINT").is_ok();
    // (name, configuration, bound on the settled error (deg), bound on
    // the overshoot (fraction of the 6° step))
    for (name, cfg, settled_deg, overshoot) in [
        ("PAPER", MgaAdrcConfig::PAPER, 1e-3, 0.03),
        ("RATE_LIMITED", MgaAdrcConfig::RATE_LIMITED, 1e-2, 0.08),
    ] {
        let s = run(&cfg, print);
        println!(
            "{name}: max |α − α*| 1.5 s after each switch {:.4} deg (during/after morphing 2–5 s: {:.4} deg), \
             overshoot {:.1}% of the 6° step, δz {:.2}..{:.2} deg, z12 {:.4}..{:.4} rad/s, z22 {:.4}..{:.4} rad/s², \
             Δh {:.0} m, Mach at 10 s {:.3}",
            s.settled_error / DEG,
            s.morph_error / DEG,
            100.0 * s.overshoot,
            s.elevator.0 / DEG,
            s.elevator.1 / DEG,
            s.z12.0,
            s.z12.1,
            s.z22.0,
            s.z22.1,
            s.altitude_change,
            s.mach_end
        );
        assert!(s.settled_error < settled_deg * DEG, "{name}");
        assert!(s.overshoot < overshoot, "{name}");
        assert!(s.elevator.0 >= -20.0 * DEG && s.elevator.1 <= 20.0 * DEG);
        // The retraction is a real disturbance: the inner observer's
        // estimate moves by more than 0.5 rad/s² (trim δz goes from about
        // −11.6° to +4.3° at α = 10°/4°), and is rejected.
        assert!(s.z22.1 - s.z22.0 > 0.5, "{name}");
    }
}
