//! The descriptor of a closed-loop scenario that the `kanegen` binary can fly
//! (`simulate NAME`). The scenarios run on the compiled kernels, so the
//! binary injects them; the type lives here, in a crate both the scenarios
//! and the binary see, without the command line's dependencies.

use std::path::Path;

/// A closed-loop scenario the binary can fly.
#[derive(Clone, Copy)]
pub struct Scenario {
    /// Its name on the command line.
    pub name: &'static str,
    /// One line about it.
    pub about: &'static str,
    /// Runs it, writing its files (CSV, figures, summary) under the given
    /// directory; returns the summary to print.
    pub run: fn(&Path) -> Result<String, String>,
}
