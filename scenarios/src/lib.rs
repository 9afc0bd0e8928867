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
//!   montecarlo`).
//!
//! The binary (`models/src/lib.rs`, `SCENARIOS`) registers each scenario's
//! `run_cli`/`run_*` under its name; its `montecarlo` subcommand calls
//! [`montecarlo::run_campaign`] and [`montecarlo::run_merge`]. Seed 000's
//! particle-swarm tuning (`kanegen tune mga-adrc`) is the crate
//! `kanegen-tune` (`scenarios/tune/`), so that argmin stays out of this
//! crate's dependencies; nothing here derives (no generator).

pub mod fighter;
pub mod figures;
pub mod mga_adrc;
pub mod montecarlo;
pub mod rotor;

/// Writes a CSV file: a header row and one row per sample.
pub fn write_csv(path: &std::path::Path, header: &[&str], rows: &[Vec<f64>]) -> Result<(), String> {
    let mut text = header.join(",");
    text.push('\n');
    for row in rows {
        let cells: Vec<String> = row.iter().map(|x| format!("{x:.9e}")).collect();
        text.push_str(&cells.join(","));
        text.push('\n');
    }
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
}
