//! The descriptor of a closed-loop scenario that the `kanegen` binary can fly
//! (`simulate NAME`). The scenarios run on the compiled kernels, so the
//! binary injects them; the type lives here, in a crate both the scenarios
//! and the binary see, without the command line's dependencies.

use std::path::Path;

/// Why a scenario failed: any error of the scenario's own crate (its
/// files, trims and flights have their own typed errors, which this crate
/// does not know), boxed so the binary can print it. A boxed trait object
/// rather than an enum here, because the scenarios live downstream of the
/// generator; `Send + Sync` so a scenario may fail on a worker thread.
pub type ScenarioError = Box<dyn std::error::Error + Send + Sync>;

/// A closed-loop scenario the binary can fly.
#[derive(Clone, Copy)]
pub struct Scenario {
    /// Its name on the command line.
    pub name: &'static str,
    /// One line about it.
    pub about: &'static str,
    /// Runs it, writing its files (CSV, figures, summary) under the given
    /// directory; returns the summary to print.
    pub run: fn(&Path) -> Result<String, ScenarioError>,
}
