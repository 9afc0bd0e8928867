//! `kanegen simulate cobra|herbst`: the four runs of a manoeuvre, their
//! CSV, SVG figures and summary table, and (Herbst) the margins.

use super::flight::fly;
use super::margins::margins;
use super::summary::{summarise, Summary};
use super::{runs, Manoeuvre, RunSpec, Sample, DEG};
use crate::figures::{write_svg, Curve, Figure};
use std::path::Path;
pub(super) fn table(title: &str, rows: &[(String, Summary)]) -> String {
    let mut s = format!(
        "## {title}\n\n| run | max θ (deg) | max nose elevation (deg) | max α (deg) | max \\|β\\| (deg) | heading change (deg) | max / RMS α error (deg) | max μ error (deg) | max lateral deviation (m) |\n|---|---|---|---|---|---|---|---|---|\n"
    );
    for (name, x) in rows {
        s.push_str(&format!(
            "| {name} | {:.1} | {:.1} | {:.1} | {:.2} | {:.1} | {:.2} / {:.2} | {:.2} | {:.0} |\n",
            x.max_pitch_deg,
            x.max_nose_elevation_deg,
            x.max_alpha_deg,
            x.max_abs_beta_deg,
            x.heading_change_deg,
            x.max_alpha_error_deg,
            x.rms_alpha_error_deg,
            x.max_mu_error_deg,
            x.max_lateral_deviation_m
        ));
    }
    s
}

/// The four runs of a manoeuvre: CSV, figures, and the summary's section.
pub(super) fn run_manoeuvre(manoeuvre: Manoeuvre, out: &Path) -> Result<String, String> {
    let name = match manoeuvre {
        Manoeuvre::Cobra => "cobra",
        Manoeuvre::Herbst => "herbst",
    };
    let mut rows = Vec::new();
    let mut flown = Vec::new();
    for spec in runs(manoeuvre) {
        let run = fly(&spec)?;
        rows.push((spec.label(), summarise(&run)));
        flown.push((spec, run));
    }
    write_csv(name, out, &flown)?;
    write_figures(name, out, &flown)?;
    let outcome = match manoeuvre {
        Manoeuvre::Cobra => "The paper reports: nominal SMC after the ejection keeps the pitch below 70° (instead of ~90°) with a large sideslip and lateral deviation; the accurate SMC nearly recovers the nominal manoeuvre.",
        Manoeuvre::Herbst => "(The nose elevation in the initial heading's vertical plane is the cobra's measure; in the Herbst turn it reads 180° once the heading has reversed past 90° of bank-turn geometry and is not meaningful.) With this aerodynamic model the nominal turn reverses the flight path by about 56°, not the paper's 180° (`docs/seed001-aero.md`). The paper reports: a 180° reversal nominally; after the ejection the nominal SMC's bank-angle error is excessive and the ground track first deviates the wrong way; ad-hoc reasonably recovers, accurate almost completely.",
    };
    Ok(format!(
        "{}\n{outcome}\n",
        table(&format!("Seed 001, {name}"), &rows)
    ))
}

/// `NAME.csv`: every 10th sample of every run.
fn write_csv(name: &str, out: &Path, flown: &[(RunSpec, Vec<Sample>)]) -> Result<(), String> {
    let mut csv_rows = Vec::new();
    for (i, (_, run)) in flown.iter().enumerate() {
        for x in run.iter().step_by(10) {
            let (phi, _, psi) = x.state.euler();
            let e = &x.effectors;
            csv_rows.push(vec![
                i as f64,
                x.t,
                x.state.alpha() / DEG,
                x.reference.commands.alpha / DEG,
                x.state.beta() / DEG,
                x.mu / DEG,
                x.reference.commands.mu / DEG,
                x.state.nose_elevation() / DEG,
                phi / DEG,
                psi / DEG,
                x.state.heading() / DEG,
                x.state.pos[0],
                x.state.pos[1],
                -x.state.pos[2],
                x.state.airspeed(),
                e.elevator / DEG,
                e.aileron / DEG,
                e.rudder / DEG,
                e.pitch_vector / DEG,
                e.yaw_vector / DEG,
                e.throttle,
            ]);
        }
    }
    crate::write_csv(
        &out.join(format!("{name}.csv")),
        &[
            "run",
            "t_s",
            "alpha_deg",
            "alpha_cmd_deg",
            "beta_deg",
            "mu_deg",
            "mu_cmd_deg",
            "pitch_deg",
            "roll_deg",
            "yaw_deg",
            "heading_deg",
            "north_m",
            "east_m",
            "altitude_m",
            "airspeed_m_s",
            "elevator_deg",
            "aileron_deg",
            "rudder_deg",
            "pitch_vector_deg",
            "yaw_vector_deg",
            "throttle",
        ],
        &csv_rows,
    )
}

/// `NAME-*.svg`: α, β, μ, nose elevation, heading, ground track, stabilator
/// and aileron of every run against time.
fn write_figures(name: &str, out: &Path, flown: &[(RunSpec, Vec<Sample>)]) -> Result<(), String> {
    let labels: Vec<String> = flown.iter().map(|(s, _)| s.label()).collect();
    let series = |f: &dyn Fn(&Sample) -> f64| -> Vec<Vec<(f64, f64)>> {
        flown
            .iter()
            .map(|(_, run)| run.iter().step_by(10).map(|x| (x.t, f(x))).collect())
            .collect()
    };
    let panel = |title: &'static str,
                 y: &'static str,
                 data: Vec<Vec<(f64, f64)>>,
                 reference: Option<Vec<(f64, f64)>>| {
        let mut curves: Vec<Curve> = Vec::new();
        if let Some(r) = reference {
            curves.push(Curve {
                label: "command",
                points: r,
                reference: true,
            });
        }
        for (label, points) in labels.iter().zip(data) {
            curves.push(Curve {
                label,
                points,
                reference: false,
            });
        }
        (title, y, curves)
    };
    let alpha_ref = flown[0]
        .1
        .iter()
        .step_by(10)
        .map(|x| (x.t, x.reference.commands.alpha / DEG))
        .collect();
    let mu_ref = flown[0]
        .1
        .iter()
        .step_by(10)
        .map(|x| (x.t, x.reference.commands.mu / DEG))
        .collect();
    let panels = [
        (
            "alpha",
            panel(
                "Angle of attack α",
                "[deg]",
                series(&|x| x.state.alpha() / DEG),
                Some(alpha_ref),
            ),
        ),
        (
            "beta",
            panel(
                "Sideslip β",
                "[deg]",
                series(&|x| x.state.beta() / DEG),
                None,
            ),
        ),
        (
            "mu",
            panel(
                "Velocity-axis bank μ",
                "[deg]",
                series(&|x| x.mu / DEG),
                Some(mu_ref),
            ),
        ),
        (
            "pitch",
            panel(
                "Pitch (nose elevation)",
                "[deg]",
                series(&|x| x.state.nose_elevation() / DEG),
                None,
            ),
        ),
        (
            "heading",
            panel(
                "Flight-path heading",
                "[deg]",
                series(&|x| x.state.heading() / DEG),
                None,
            ),
        ),
        (
            "track",
            panel(
                "Ground track: east vs time",
                "east [m]",
                series(&|x| x.state.pos[1]),
                None,
            ),
        ),
        (
            "controls",
            panel(
                "Stabilator",
                "δe [deg]",
                series(&|x| x.effectors.elevator / DEG),
                None,
            ),
        ),
        (
            "aileron",
            panel(
                "Aileron",
                "δa [deg]",
                series(&|x| x.effectors.aileron / DEG),
                None,
            ),
        ),
    ];
    for (file, (title, y_label, curves)) in panels {
        let fig = Figure {
            title,
            y_label,
            curves,
        };
        write_svg(&out.join(format!("{name}-{file}.svg")), &fig)?;
    }
    Ok(())
}

/// `kanegen simulate cobra`.
pub fn run_cobra(out: &Path) -> Result<String, String> {
    let report = header("cobra") + &run_manoeuvre(Manoeuvre::Cobra, out)?;
    std::fs::write(out.join("summary.md"), &report).map_err(|e| e.to_string())?;
    Ok(report)
}

/// `kanegen simulate herbst` (with the margin estimate).
pub fn run_herbst(out: &Path) -> Result<String, String> {
    let mut report = header("herbst") + &run_manoeuvre(Manoeuvre::Herbst, out)?;
    let (k_c, gm, tau, omega, pm) = margins()?;
    report.push_str(&format!(
        "\n## Stability margins of the nominal Herbst (paper §3.2 method)\n\nA pure gain and a pure delay inserted between the SMC and the actuators until the closed loop no longer settles: critical gain k_c = {k_c:.2} (gain margin {gm:.1} dB); critical delay τ_c = {:.0} ms, oscillation at ω = {omega:.2} rad/s, phase margin ω τ_c = {pm:.0}°.\n",
        tau * 1e3
    ));
    std::fs::write(out.join("summary.md"), &report).map_err(|e| e.to_string())?;
    Ok(report)
}

pub(super) fn header(name: &str) -> String {
    format!(
        "# Seed 001 scenario: `kanegen simulate {name}`\n\nTrim at Mach 0.6, 3000 m; the port store (900 kg at y = −1.76 m, z = 0.45 m) fired at t = 4.9 s with 100 m/s forward and 10 m/s down relative to the aircraft; ±10 % aerodynamic uncertainty (seed 1); plant: the generated variable-mass model `aircraft_ejection` (eq. 52 jump at the firing), RK4 at 2 ms. Generated by `cargo run --release -- simulate {name}`.\n\n"
    )
}
