//! Seed 000's scenario: the morphing glide aircraft at Mach 6, 30 km (US
//! Standard Atmosphere 1976), tracking α* = 3·sign(sin t) + 7 deg with the
//! paper's ADRC (`kanegen_flight::adrc::MgaAdrc`, eqs. 16–17) while its wings
//! retract from 1.376 m to 0 between t = 2 s and 4.5 s (eq. 18, read as a
//! decreasing ramp: `docs/paper-notes.md`).
//!
//! The plant is the full generated five-body model `kanegen_kernels::mga`
//! (12 states; general asymmetric kernel, flown with Δ3 = Δ1, Δ4 = Δ2 and
//! each slide taking half of the extension, Δ1 = Δ2 = Δ/2), with the
//! aerodynamic model of `kanegen_flight::mga_aero` (`docs/mga-aero.md`) and
//! gravity g(h) of the atmosphere model. Fixed-step RK4 at the controller's
//! 1 kHz, elevator held over each step. The corners of the retraction ramp
//! are blended over 0.1 s (constant Δ̈ in the blend, the same total stroke) so
//! that the segments' accelerations, and the actuator forces, stay finite.
//!
//! The controller's b0 = g₁ = C_mz,δz Q S l / I_zequ takes I_zequ from the
//! generated mass matrix at the current extension (entry (r, r), which is the
//! paper's eq. (13) — `tests/tests/mga.rs`). The true total disturbances the
//! observers estimate are computed from the plant: f_α = ṙ − g₁ δz (inner
//! loop) and f_r = α̇ − r (outer loop).

use crate::figures::{write_svg, Curve, CurveSpec, Figure};
use crate::Error;
use kanegen_flight::adrc::{MgaAdrc, MgaAdrcConfig};
use kanegen_flight::atmosphere::us1976;
use kanegen_flight::mga_aero::{trim_elevator, AeroParams};
use kanegen_kernels::mga;
use kanegen_loops::mga_adrc::{self as plant, air_angles, args, plant_inputs, rk4};
pub use kanegen_loops::mga_adrc::{alpha_command, extension, EXTENSION_MAX};
use kanegen_loops::{nan_max, RunError};
use std::path::Path;

const DEG: f64 = std::f64::consts::PI / 180.0;

/// What to fly.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    /// The controller's gains and limits.
    pub config: MgaAdrcConfig,
    /// Duration, s.
    pub duration: f64,
    /// Step (controller period and integration step), s.
    pub dt: f64,
}

impl Options {
    /// The paper's scenario with the paper's gains: 10 s at 1 kHz.
    pub const PAPER: Options = Options {
        config: MgaAdrcConfig::PAPER,
        duration: 10.0,
        dt: 1e-3,
    };
}

/// One recorded instant.
#[derive(Clone, Copy, Debug)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// Extension per side Δ, m.
    pub extension: f64,
    /// α*, α (rad).
    pub alpha_cmd: f64,
    /// α, rad.
    pub alpha: f64,
    /// Pitch rate r and its command r*, rad/s.
    pub r: f64,
    /// r*, rad/s.
    pub r_cmd: f64,
    /// Elevator δz, rad.
    pub elevator: f64,
    /// Outer observer's disturbance estimate z12 and the true f_r, rad/s.
    pub z12: f64,
    /// True f_r = α̇ − r, rad/s.
    pub f_r: f64,
    /// Inner observer's estimate z21 of the pitch rate r, rad/s.
    pub z21: f64,
    /// Inner observer's disturbance estimate z22 and the true f_α, rad/s².
    pub z22: f64,
    /// True f_α = ṙ − g₁ δz, rad/s².
    pub f_alpha: f64,
    /// g₁, 1/s² per rad.
    pub g1: f64,
    /// Mach number.
    pub mach: f64,
    /// Altitude, m.
    pub altitude: f64,
    /// Pitch angle θ, rad.
    pub theta: f64,
    /// Sideslip, rad, and roll rate p, rad/s (stay zero by symmetry).
    pub beta: f64,
    /// Roll rate p, rad/s.
    pub p: f64,
    /// Morphing actuator forces F1…F4 (N).
    pub actuators: [f64; 4],
}

/// Flies the scenario; one sample per step.
pub fn simulate(opts: &Options) -> Result<Vec<Sample>, Error> {
    let aero = AeroParams::MGA;
    let atm0 = us1976(30_000.0).map_err(Error::Atmosphere)?;
    let speed = 6.0 * atm0.speed_of_sound_m_s;
    let alpha0 = 7.0 * DEG;
    let trim = trim_elevator(alpha0, 6.0, EXTENSION_MAX, &aero).map_err(Error::ElevatorTrim)?;
    // level flight (γ = 0): θ = α
    let mut x = [0.0; 12];
    x[1] = 30_000.0;
    x[3] = alpha0;
    x[6] = speed * alpha0.cos();
    x[7] = -speed * alpha0.sin();
    let at = |t: f64| move |e: RunError| Error::Plant { t, error: e };
    let p0 = plant_inputs(0.0, &x, trim, &aero).map_err(at(0.0))?;
    let mut ctl =
        MgaAdrc::new(&opts.config, plant::g1(0.0, &x, &p0, &aero)).map_err(Error::Adrc)?;
    ctl.reset(alpha0, 0.0, trim).map_err(Error::Adrc)?;
    let steps = (opts.duration / opts.dt).round() as usize;
    let mut elevator = trim;
    let mut out = Vec::with_capacity(steps + 1);
    for k in 0..=steps {
        let t = k as f64 * opts.dt;
        let (alpha, beta, _) = air_angles(x[6], x[7], x[8]);
        let r = x[11];
        let p_now = plant_inputs(t, &x, elevator, &aero).map_err(at(t))?;
        let g1 = plant::g1(t, &x, &p_now, &aero);
        let cmd = alpha_command(t);
        let command = ctl
            .step(alpha, r, cmd, g1, opts.dt)
            .map_err(|error| Error::AdrcStep { t, error })?;
        elevator = command.delta_z;
        // the plant at this instant with the new elevator: true disturbances
        let p = plant_inputs(t, &x, elevator, &aero).map_err(at(t))?;
        let a = args(&x, &p);
        let (q, u) = (a.q, a.u);
        let xd =
            mga::rhs(t, &q, &u, &p.params, &p.specified, &p.inputs).map_err(|e| at(t)(e.into()))?;
        let alpha_dot = (x[7] * xd[6] - x[6] * xd[7]) / (x[6] * x[6] + x[7] * x[7]);
        let forces = mga::constraint_forces(t, &q, &u, &p.params, &p.specified, &p.inputs)
            .map_err(|e| at(t)(e.into()))?;
        use mga::constraint_forces as cf;
        out.push(Sample {
            t,
            extension: extension(t).0,
            alpha_cmd: cmd,
            alpha,
            r,
            r_cmd: command.pitch_rate_cmd,
            elevator,
            z12: command.z12,
            f_r: alpha_dot - r,
            z21: command.z21,
            z22: command.z22,
            f_alpha: xd[6 + 5] - g1 * elevator,
            g1,
            mach: p.mach,
            altitude: x[1],
            theta: x[3],
            beta,
            p: x[9],
            actuators: [
                forces[cf::F1],
                forces[cf::F2],
                forces[cf::F3],
                forces[cf::F4],
            ],
        });
        if k < steps {
            x = rk4(t, &x, elevator, opts.dt, &aero).map_err(at(t))?;
        }
    }
    Ok(out)
}

/// The tracking figures of a run.
#[derive(Clone, Debug)]
pub struct Summary {
    /// For each step of α*: (time, from, to (deg), 10–90 % rise time (s),
    /// overshoot (% of the step)).
    pub steps: Vec<(f64, f64, f64, f64, f64)>,
    /// Max |α − α*| (deg) more than 1.5 s after a step of α*, in the windows
    /// before (t < 2 s), during (2–4.5 s) and after (t > 4.5 s) morphing.
    pub settled_error: [f64; 3],
    /// RMS of α − α* (deg) in the same windows, transients included.
    pub rms_error: [f64; 3],
    /// Elevator range (deg).
    pub elevator: (f64, f64),
    /// Max |F| of the morphing actuators (N).
    pub max_actuator_force: f64,
    /// Max |β| (deg) and |p| (deg/s): the lateral motion, zero by symmetry.
    pub lateral: (f64, f64),
    /// Final Mach number and altitude change (m).
    pub end: (f64, f64),
}

/// Summarises a run.
pub fn summarise(run: &[Sample]) -> Summary {
    let mut steps = Vec::new();
    let mut switches = vec![0.0];
    for w in run.windows(2) {
        if w[1].alpha_cmd != w[0].alpha_cmd {
            let (from, to) = (w[0].alpha_cmd, w[1].alpha_cmd);
            let t0 = w[1].t;
            switches.push(t0);
            let next = run
                .iter()
                .find(|s| s.t > t0 && s.alpha_cmd != to)
                .map_or(f64::INFINITY, |s| s.t);
            let seg: Vec<&Sample> = run.iter().filter(|s| s.t >= t0 && s.t < next).collect();
            let frac = |s: &Sample| (s.alpha - from) / (to - from);
            let t10 = seg.iter().find(|s| frac(s) >= 0.1).map(|s| s.t);
            let t90 = seg.iter().find(|s| frac(s) >= 0.9).map(|s| s.t);
            let rise = match (t10, t90) {
                (Some(a), Some(b)) => b - a,
                _ => f64::NAN,
            };
            let overshoot = seg.iter().map(|s| frac(s) - 1.0).fold(0.0f64, nan_max) * 100.0;
            steps.push((t0, from / DEG, to / DEG, rise, overshoot));
        }
    }
    let window = |t: f64| {
        if t < 2.0 {
            0
        } else if t < 4.5 {
            1
        } else {
            2
        }
    };
    let mut settled = [0.0f64; 3];
    let (mut sq, mut n) = ([0.0f64; 3], [0usize; 3]);
    for s in run {
        let e = (s.alpha - s.alpha_cmd) / DEG;
        let w = window(s.t);
        sq[w] += e * e;
        n[w] += 1;
        let since = switches
            .iter()
            .filter(|&&x| x <= s.t)
            .fold(0.0f64, |a, &b| nan_max(a, b));
        if s.t - since > 1.5 {
            settled[w] = nan_max(settled[w], e.abs());
        }
    }
    let rms = std::array::from_fn(|i| {
        if n[i] > 0 {
            (sq[i] / n[i] as f64).sqrt()
        } else {
            f64::NAN
        }
    });
    let elevator = run
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
            (lo.min(s.elevator / DEG), hi.max(s.elevator / DEG))
        });
    let max_actuator_force = run
        .iter()
        .flat_map(|s| s.actuators)
        .fold(0.0f64, |m, f| nan_max(m, f.abs()));
    let lateral = run.iter().fold((0.0f64, 0.0f64), |(b, p), s| {
        (nan_max(b, s.beta.abs() / DEG), nan_max(p, s.p.abs() / DEG))
    });
    let last = run.last();
    let end = last.map_or((f64::NAN, f64::NAN), |s| (s.mach, s.altitude - 30_000.0));
    Summary {
        steps,
        settled_error: settled,
        rms_error: rms,
        elevator,
        max_actuator_force,
        lateral,
        end,
    }
}

impl Summary {
    /// As a Markdown report.
    pub fn to_markdown(&self, name: &str) -> String {
        let mut s = format!("## {name}\n\n| step at t (s) | α* from → to (deg) | rise 10–90 % (s) | overshoot (% of step) |\n|---|---|---|---|\n");
        for (t, a, b, rise, over) in &self.steps {
            let rise = if rise.is_finite() {
                format!("{rise:.3}")
            } else {
                "not reached by the end of the run".into()
            };
            s.push_str(&format!(
                "| {t:.3} | {a:.0} → {b:.0} | {rise} | {over:.2} |\n"
            ));
        }
        s.push_str(
            "\n| window | max \\|α − α*\\| settled (deg) | RMS α − α* (deg) |\n|---|---|---|\n",
        );
        for (i, w) in [
            "before morphing (t < 2 s)",
            "during (2–4.5 s)",
            "after (t > 4.5 s)",
        ]
        .iter()
        .enumerate()
        {
            s.push_str(&format!(
                "| {w} | {:.2e} | {:.3} |\n",
                self.settled_error[i], self.rms_error[i]
            ));
        }
        s.push_str(&format!(
            "\nElevator range {:.2}° … {:.2}°; max morphing actuator force {:.1} N; max |β| {:.1e}°, max |p| {:.1e}°/s; final Mach {:.3}, altitude change {:.1} m.\n",
            self.elevator.0, self.elevator.1, self.max_actuator_force, self.lateral.0, self.lateral.1, self.end.0, self.end.1
        ));
        s
    }
}

const CSV_HEADER: [&str; 21] = [
    "t_s",
    "extension_m",
    "alpha_cmd_deg",
    "alpha_deg",
    "r_rad_s",
    "r_cmd_rad_s",
    "elevator_deg",
    "z12_rad_s",
    "f_r_rad_s",
    "z22_rad_s2",
    "f_alpha_rad_s2",
    "g1",
    "mach",
    "altitude_m",
    "theta_deg",
    "beta_deg",
    "p_rad_s",
    "F1_N",
    "F2_N",
    "F3_N",
    "F4_N",
];

/// A figure of `kanegen simulate mga-adrc`: file, title, y label and the
/// curves (legend label, a sample's value, drawn as a reference), every
/// fifth sample of the paper's run.
type FigureSpec = (
    &'static str,
    &'static str,
    &'static str,
    &'static [CurveSpec<Sample>],
);

/// The scenario's figures.
const FIGURES: [FigureSpec; 6] = [
    (
        "fig4-extension.svg",
        "Wing extension per side (eq. 18, retracting)",
        "Δ [m]",
        &[("Δ", |s| s.extension, false)],
    ),
    (
        "fig5-alpha.svg",
        "Angle of attack: command and response (full 6-DOF multibody plant)",
        "α [deg]",
        &[
            ("α*", |s| s.alpha_cmd / DEG, true),
            ("α", |s| s.alpha / DEG, false),
        ],
    ),
    (
        "fig6-disturbance.svg",
        "Inner-loop total disturbance: ESO estimate z22 and the plant's f_α = ṙ − g₁δz",
        "[rad/s²]",
        &[
            ("f_α (true)", |s| s.f_alpha, true),
            ("z22 (estimate)", |s| s.z22, false),
        ],
    ),
    (
        "fig6b-outer-disturbance.svg",
        "Outer-loop total disturbance: ESO estimate z12 and the plant's f_r = α̇ − r",
        "[rad/s]",
        &[
            ("f_r (true)", |s| s.f_r, true),
            ("z12 (estimate)", |s| s.z12, false),
        ],
    ),
    (
        "fig7-elevator.svg",
        "Elevator deflection",
        "δz [deg]",
        &[("δz", |s| s.elevator / DEG, false)],
    ),
    (
        "actuator-forces.svg",
        "Morphing actuator forces (constraint forces through auxiliary speeds)",
        "[N]",
        &[
            ("F1 (inner, fuselage → WL1)", |s| s.actuators[0], false),
            ("F2 (outer, WL1 → WL2)", |s| s.actuators[1], false),
        ],
    ),
];

/// `kanegen simulate mga-adrc`: flies the paper's gains (the figures) and
/// the rate-limited variant (summary only), writes `mga-adrc.csv` (every
/// 10th sample of the paper run), the SVG figures and `summary.md`.
pub fn run_cli(out: &Path) -> Result<String, Error> {
    let paper = simulate(&Options::PAPER)?;
    let limited = simulate(&Options {
        config: MgaAdrcConfig::RATE_LIMITED,
        ..Options::PAPER
    })?;
    let rows: Vec<Vec<f64>> = paper
        .iter()
        .step_by(10)
        .map(|s| {
            vec![
                s.t,
                s.extension,
                s.alpha_cmd / DEG,
                s.alpha / DEG,
                s.r,
                s.r_cmd,
                s.elevator / DEG,
                s.z12,
                s.f_r,
                s.z22,
                s.f_alpha,
                s.g1,
                s.mach,
                s.altitude,
                s.theta / DEG,
                s.beta / DEG,
                s.p,
                s.actuators[0],
                s.actuators[1],
                s.actuators[2],
                s.actuators[3],
            ]
        })
        .collect();
    crate::write_csv(&out.join("mga-adrc.csv"), &CSV_HEADER, &rows).map_err(Error::Write)?;
    for (file, title, y_label, curves) in FIGURES {
        let curves = curves
            .iter()
            .map(|spec| Curve::from_spec(spec, paper.iter().step_by(5).map(|s| (s.t, s))))
            .collect();
        let figure = Figure {
            title,
            y_label,
            curves,
        };
        write_svg(&out.join(file), &figure).map_err(Error::Figure)?;
    }
    let mut report = String::from(
        "# Seed 000 scenario: `kanegen simulate mga-adrc`\n\nMach 6 at 30 km, α* = 3·sign(sin t) + 7 deg, wings retracting 1.376 m → 0 between t = 2 s and 4.5 s; plant: the generated five-body model `mga`, RK4 at 1 kHz. Generated by `cargo run --release -- simulate mga-adrc`.\n\n",
    );
    report.push_str(
        &summarise(&paper)
            .to_markdown("The paper's gains (MgaAdrcConfig::PAPER, elevator rate ≤ 2000°/s)"),
    );
    report.push('\n');
    report.push_str(
        &summarise(&limited)
            .to_markdown("Rate-limited elevator (MgaAdrcConfig::RATE_LIMITED: 300°/s, β3 = 100)"),
    );
    crate::write_file(&out.join("summary.md"), &report).map_err(Error::Write)?;
    Ok(report)
}
