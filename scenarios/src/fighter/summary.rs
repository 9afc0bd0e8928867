//! A run's figures: `kanegen_loops::fighter::summarise` (extremes of θ,
//! nose elevation, α, β, the heading change, the α and μ tracking errors,
//! the lateral deviation, the effectors; shared with the flight tests),
//! the deviation to the side opposite the turn, and the tail error and
//! oscillation period the margin estimate reads.

use super::{Sample, DEG};
pub use kanegen_loops::fighter::{summarise, Summary};
use kanegen_loops::nan_max;

/// Largest deviation of the ground track from the initial line to the side
/// opposite the turn (the sign of `heading_change_deg`), m: the paper's
/// "deviates the wrong way".
pub fn opposite_deviation(run: &[Sample], heading_change_deg: f64) -> f64 {
    let side = heading_change_deg.signum();
    run.iter()
        .map(|x| -side * x.state.pos[1])
        .fold(0.0, nan_max)
}

/// The largest α error plus body rates over the last 3 s of a run, deg.
pub(super) fn tail_error(run: &[Sample]) -> f64 {
    let end = run.last().map_or(0.0, |x| x.t);
    run.iter()
        .filter(|x| x.t > end - 3.0)
        .map(|x| {
            (x.state.alpha() - x.reference.commands.alpha).abs() / DEG
                + x.state.w.iter().map(|w| w.abs()).sum::<f64>() / DEG
        })
        .fold(0.0, nan_max)
}

/// The oscillation period (s) of body rate `axis` (0: p, 1: q, 2: r) over
/// the last 3 s of a run, from its mean-crossings; NaN with fewer than
/// three crossings.
pub(super) fn oscillation_period(run: &[Sample], axis: usize) -> f64 {
    let end = run.last().map_or(0.0, |x| x.t);
    let tail: Vec<(f64, f64)> = run
        .iter()
        .filter(|x| x.t > end - 3.0)
        .map(|x| (x.t, x.state.w[axis]))
        .collect();
    let mean = tail.iter().map(|x| x.1).sum::<f64>() / tail.len().max(1) as f64;
    let crossings: Vec<f64> = tail
        .windows(2)
        .filter(|w| (w[0].1 - mean) * (w[1].1 - mean) < 0.0)
        .map(|w| w[1].0)
        .collect();
    if crossings.len() < 3 {
        return f64::NAN;
    }
    2.0 * (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64
}
