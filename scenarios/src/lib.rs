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
//! [`dispatch`] runs the subcommands that live here (`montecarlo`, `tune`)
//! for the binary.

pub mod fighter;
pub mod figures;
pub mod mga_adrc;
pub mod montecarlo;
pub mod rotor;
pub mod tune;

use kanegen::scenario::Scenario;

/// Every scenario, for the `kanegen` binary.
pub const SCENARIOS: &[Scenario] = &[
    Scenario {
        name: "mga-adrc",
        about: "Morphing glide aircraft (seed 000) under the paper's ADRC, wings retracting in flight",
        run: mga_adrc::run_cli,
    },
    Scenario {
        name: "cobra",
        about: "Combat aircraft (seed 001): cobra with and without the store fired, nominal/ad-hoc/accurate SMC",
        run: fighter::run_cobra,
    },
    Scenario {
        name: "herbst",
        about: "Combat aircraft (seed 001): Herbst manoeuvre with and without the store fired, and the SMC's margins",
        run: fighter::run_herbst,
    },
    Scenario {
        name: "rotor",
        about: "Chen's 9-DOF helicopter (seed 002): trim to μ = 0.3, cyclic steps, control phasing, modes",
        run: rotor::run_cli,
    },
];

/// Runs `kanegen montecarlo ...` or `kanegen tune ...` when the command line names it: `Some`
/// exit code, or `None` for every other command (the generator's CLI).
/// Results go under `root/docs/results/` unless `--out` says otherwise.
pub fn dispatch(args: &[String], root: &std::path::Path) -> Option<i32> {
    let (command, rest) = args.split_first()?;
    let result = match command.as_str() {
        "montecarlo" => {
            montecarlo::cli(rest, &root.join("docs").join("results")).map_err(|e| e.to_string())
        }
        "tune" => tune::cli(rest, &root.join("docs").join("results")).map_err(|e| e.to_string()),
        _ => return None,
    };
    Some(match result {
        Ok(text) => {
            println!("{text}");
            0
        }
        Err(e) => {
            eprintln!("error: {e}");
            1
        }
    })
}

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
