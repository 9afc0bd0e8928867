//! Closed-loop scenarios flown on the generated kernels, for
//! `kanegen simulate NAME`: each writes a CSV of its trajectory, SVG figures
//! and a summary under an output directory (by default
//! `docs/results/NAME/`, committed so the README can show them).
//!
//! - [`mga_adrc`]: seed 000's morphing glide aircraft (the full generated
//!   five-body 6-DOF model) under the paper's ADRC, Mach 6 at 30 km, with the
//!   wings retracting between t = 2 s and 4.5 s;
//! - [`fighter`]: seed 001's combat aircraft (the generated variable-mass
//!   model) in the cobra and the Herbst manoeuvre under cascaded SMC, with
//!   and without firing a store;
//! - [`rotor`]: seed 002's nine-degree-of-freedom helicopter (Lynx, Bo105,
//!   UH-60A, a teetering rotor): trim from hover to μ = 0.3 by Newton's
//!   method on the generated Jacobians, cyclic steps, control phasing, modes;
//! - [`montecarlo`]: dispersion campaigns of seed 001's manoeuvres under
//!   ±10 % aerodynamic uncertainty, sharded and merged (`kanegen
//!   montecarlo`);
//! - [`tune`]: seed 000's particle-swarm tuning of the MGA's inner observer
//!   (`kanegen tune mga-adrc`).
//!
//! The binary's `montecarlo` and `tune` subcommands call
//! [`montecarlo::run_campaign`], [`montecarlo::run_merge`] and [`tune::run`].

mod error;
pub mod fighter;
pub mod figures;
pub mod mga_adrc;
pub mod montecarlo;
pub mod rotor;
pub mod tune;

pub use error::{Error, WriteError};
use kanegen::scenario::Scenario;

/// Every scenario, for the `kanegen` binary.
pub const SCENARIOS: &[Scenario] = &[
    Scenario {
        name: "mga-adrc",
        about: "Morphing glide aircraft (seed 000) under the paper's ADRC, wings retracting in flight",
        run: |out| mga_adrc::run_cli(out).map_err(Into::into),
    },
    Scenario {
        name: "cobra",
        about: "Combat aircraft (seed 001): cobra with and without the store fired, nominal/ad-hoc/accurate SMC",
        run: |out| fighter::run_cobra(out).map_err(Into::into),
    },
    Scenario {
        name: "herbst",
        about: "Combat aircraft (seed 001): Herbst manoeuvre with and without the store fired, and the SMC's margins",
        run: |out| fighter::run_herbst(out).map_err(Into::into),
    },
    Scenario {
        name: "rotor",
        about: "Chen's 9-DOF helicopter (seed 002): trim to μ = 0.3, cyclic steps, control phasing, modes",
        run: |out| rotor::run_cli(out).map_err(Into::into),
    },
];

/// Writes a file of a scenario; the error names the path.
pub fn write_file(path: &std::path::Path, contents: &str) -> Result<(), WriteError> {
    std::fs::write(path, contents).map_err(|source| WriteError {
        path: path.to_path_buf(),
        source,
    })
}

/// Writes a CSV file: a header row and one row per sample.
pub fn write_csv(
    path: &std::path::Path,
    header: &[&str],
    rows: &[Vec<f64>],
) -> Result<(), WriteError> {
    let mut text = header.join(",");
    text.push('\n');
    for row in rows {
        let cells: Vec<String> = row.iter().map(|x| format!("{x:.9e}")).collect();
        text.push_str(&cells.join(","));
        text.push('\n');
    }
    write_file(path, &text)
}
