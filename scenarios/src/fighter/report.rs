//! `kanegen simulate cobra|herbst`: the four runs of a manoeuvre, their
//! CSV, SVG figures and summary table, and (Herbst) the margins.

use super::flight::fly;
use super::margins::{margins, ChannelMargins};
use super::summary::{opposite_deviation, summarise, Summary};
use super::{runs, Channel, Manoeuvre, RunSpec, Sample, DEG};
use crate::figures::{write_svg, write_svg_xy, Curve, Figure};
use crate::Error;
use std::path::Path;
pub(super) fn table(title: &str, rows: &[(String, Summary, f64)]) -> String {
    let mut s = format!(
        "## {title}\n\n| run | max θ (deg) | max nose elevation (deg) | max α (deg) | max \\|β\\| (deg) | heading change (deg) | max / RMS α error (deg) | max μ error (deg) | max lateral deviation (m) | largest deviation opposite the turn (m) |\n|---|---|---|---|---|---|---|---|---|---|\n"
    );
    for (name, x, opposite) in rows {
        s.push_str(&format!(
            "| {name} | {:.1} | {:.1} | {:.1} | {:.2} | {:.1} | {:.2} / {:.2} | {:.2} | {:.0} | {:.0} |
",
            x.max_pitch_deg,
            x.max_nose_elevation_deg,
            x.max_alpha_deg,
            x.max_abs_beta_deg,
            x.heading_change_deg,
            x.max_alpha_error_deg,
            x.rms_alpha_error_deg,
            x.max_mu_error_deg,
            x.max_lateral_deviation_m,
            opposite
        ));
    }
    s
}

/// The four runs of a manoeuvre: CSV, figures, and the summary's section.
pub(super) fn run_manoeuvre(manoeuvre: Manoeuvre, out: &Path) -> Result<String, Error> {
    let name = match manoeuvre {
        Manoeuvre::Cobra => "cobra",
        Manoeuvre::Herbst => "herbst",
    };
    let mut rows = Vec::new();
    let mut flown = Vec::new();
    for spec in runs(manoeuvre) {
        let run = fly(&spec)?;
        let summary = summarise(&run);
        let opposite = opposite_deviation(&run, summary.heading_change_deg);
        rows.push((spec.label(), summary, opposite));
        flown.push((spec, run));
    }
    write_csv(name, out, &flown)?;
    write_figures(name, out, &flown)?;
    let outcome = match manoeuvre {
        Manoeuvre::Cobra => "The paper reports: nominal SMC after the ejection keeps the pitch below 70° (instead of ~90°) with a large sideslip and lateral deviation; the accurate SMC nearly recovers the nominal manoeuvre.",
        Manoeuvre::Herbst => return Ok(format!(
            "{}\n{}",
            table(&format!("Seed 001, {name}"), &rows),
            herbst_beside_paper(&rows)
        )),
    };
    Ok(format!(
        "{}\n{outcome}\n",
        table(&format!("Seed 001, {name}"), &rows)
    ))
}

/// The paper's outcomes of the four Herbst runs (§3.2–3.4, Fig. 5 and the
/// ejection figures) beside this project's.
fn herbst_beside_paper(rows: &[(String, Summary, f64)]) -> String {
    const PAPER: [&str; 4] = [
        "reverses the flight direction by 180° within about 18 s",
        "the ground track first deviates the wrong way; the bank-angle error is excessive",
        "reverses, still with the initial opposite deviation",
        "nearly the nominal manoeuvre",
    ];
    let mut s = String::from(
        "(The nose elevation in the initial heading's vertical plane is the cobra's measure; it is not meaningful in the Herbst turn.) Beside the paper:\n\n| run | the paper | here |\n|---|---|---|\n",
    );
    for ((name, x, opposite), paper) in rows.iter().zip(PAPER) {
        s.push_str(&format!(
            "| {name} | {paper} | heading change {:.0}°, max μ error {:.1}°, {:.0} m opposite the turn, max \\|β\\| {:.1}° |\n",
            x.heading_change_deg, x.max_mu_error_deg, opposite, x.max_abs_beta_deg
        ));
    }
    s
}

/// `NAME.csv`: every 10th sample of every run.
fn write_csv(name: &str, out: &Path, flown: &[(RunSpec, Vec<Sample>)]) -> Result<(), Error> {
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
    )?;
    Ok(())
}

/// `NAME-*.svg`: α, β, μ, nose elevation, heading, ground track, stabilator
/// and aileron of every run against time.
fn write_figures(name: &str, out: &Path, flown: &[(RunSpec, Vec<Sample>)]) -> Result<(), Error> {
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
    let track: Vec<Curve> = labels
        .iter()
        .zip(flown)
        .map(|(label, (_, run))| Curve {
            label,
            points: run
                .iter()
                .step_by(10)
                .map(|x| (x.state.pos[1], x.state.pos[0]))
                .collect(),
            reference: false,
        })
        .collect();
    let fig = Figure {
        title: "Ground track (north against east)",
        y_label: "north [m]",
        curves: track,
    };
    write_svg_xy(
        &out.join(format!("{name}-ground-track.svg")),
        &fig,
        "east [m]",
    )?;
    Ok(())
}

/// `kanegen simulate cobra`.
pub fn run_cobra(out: &Path) -> Result<String, Error> {
    let report = header("cobra") + &run_manoeuvre(Manoeuvre::Cobra, out)?;
    crate::write_file(&out.join("summary.md"), &report)?;
    Ok(report)
}

/// `kanegen simulate herbst` (with the per-channel margins).
pub fn run_herbst(out: &Path) -> Result<String, Error> {
    let mut report = header("herbst") + &run_manoeuvre(Manoeuvre::Herbst, out)?;
    let margins = margins()?;
    report.push_str(&margins_table(&margins));
    for m in &margins {
        write_onsets(out, m)?;
    }
    crate::write_file(&out.join("summary.md"), &report)?;
    Ok(report)
}

/// The paper's §3.2 values per channel: gain, delay s, period s, PM ≥ deg.
const PAPER_MARGINS: [(&str, f64, f64, f64, f64); 2] = [
    ("α (longitudinal)", 3.5, 0.070, 1.2, 20.0),
    ("bank (lateral–directional)", 2.5, 0.050, 1.2, 15.0),
];

fn margins_table(margins: &[ChannelMargins; 2]) -> String {
    let mut s = String::from(
        "\n## Stability margins of the nominal Herbst, one channel at a time (paper §3.2 method)\n\n\
         A pure gain, then a pure delay, inserted between the SMC and the actuators of one channel \
         (α: stabilator and pitch vectoring; bank: aileron, rudder and yaw vectoring) and raised until \
         the closed loop no longer settles; the period is that of the channel's body rate (q; p) just \
         beyond the critical value, the phase margin 360° τ_c / T (delay onset). Figures \
         `herbst-margin-{alpha,bank}-{gain,delay}.svg`.\n\n\
         | channel | critical gain (dB) | paper | critical delay (ms) | paper | period at the gain / delay onset (s) | paper | phase margin (deg) | paper |\n\
         |---|---|---|---|---|---|---|---|---|\n",
    );
    for (m, (name, k, tau, period, pm)) in margins.iter().zip(PAPER_MARGINS) {
        s.push_str(&format!(
            "| {name} | {:.2} ({:.1} dB) | {k} ({:.1} dB) | {:.0} | {:.0} | {:.2} / {:.2} | {period} | {:.0} | ≥ {pm:.0} |\n",
            m.gain,
            m.gain_db,
            20.0 * k.log10(),
            m.delay * 1e3,
            tau * 1e3,
            m.gain_period,
            m.delay_period,
            m.phase_margin,
        ));
    }
    s
}

/// `herbst-margin-CHANNEL-{gain,delay}.svg`: the channel's angle (α or μ)
/// below and just beyond the critical gain and delay (Figs. 6–7 of the
/// paper show the onsets so).
fn write_onsets(out: &Path, m: &ChannelMargins) -> Result<(), Error> {
    let (file, angle, y): (&str, fn(&Sample) -> f64, &str) = match m.channel {
        Channel::Bank => ("bank", |x| x.mu / DEG, "μ [deg]"),
        Channel::Alpha | Channel::All => ("alpha", |x| x.state.alpha() / DEG, "α [deg]"),
    };
    let series = |run: &[Sample]| -> Vec<(f64, f64)> {
        run.iter().step_by(10).map(|x| (x.t, angle(x))).collect()
    };
    let labels = [
        (
            "gain",
            format!("0.9 k_c = {:.2}", 0.9 * m.gain),
            format!("beyond k_c = {:.2}", m.gain),
        ),
        (
            "delay",
            format!("0.9 τ_c = {:.0} ms", 0.9 * m.delay * 1e3),
            format!("beyond τ_c = {:.0} ms", m.delay * 1e3),
        ),
    ];
    for (i, (what, below, beyond)) in labels.iter().enumerate() {
        let title = format!("Herbst, inserted {what} in the {file} channel: onset");
        let fig = Figure {
            title: &title,
            y_label: y,
            curves: vec![
                Curve {
                    label: below,
                    points: series(&m.onsets[2 * i]),
                    reference: false,
                },
                Curve {
                    label: beyond,
                    points: series(&m.onsets[2 * i + 1]),
                    reference: false,
                },
            ],
        };
        write_svg(&out.join(format!("herbst-margin-{file}-{what}.svg")), &fig)?;
    }
    Ok(())
}

pub(super) fn header(name: &str) -> String {
    format!(
        "# Seed 001 scenario: `kanegen simulate {name}`\n\nTrim at Mach 0.6, 3000 m; the port store (900 kg at y = −1.76 m, z = 0.45 m) fired at t = 4.9 s with 100 m/s forward and 10 m/s down relative to the aircraft; ±10 % aerodynamic uncertainty (seed 1); plant: the generated variable-mass model `aircraft_ejection` (eq. 52 jump at the firing), RK4 at 2 ms. Generated by `cargo run --release -- simulate {name}`.\n\n"
    )
}
