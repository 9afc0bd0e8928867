//! A run's figures: extremes of θ, nose elevation, α, β, the heading
//! change, the α and μ tracking errors, the lateral deviation (and to the
//! side opposite the turn); the tail
//! error and oscillation period the margin estimate reads.

use super::{Sample, DEG};
/// The larger of two values, NaN if either is (`f64::max` drops NaN).
pub fn nan_max(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.max(b)
    }
}

/// An angle wrapped to [−π, π), rad.
pub fn wrap(a: f64) -> f64 {
    (a + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI
}

/// Figures of a run.
#[derive(Clone, Copy, Debug)]
pub struct Summary {
    /// Largest Euler pitch angle θ, deg.
    pub max_pitch: f64,
    /// Largest elevation of the nose in the initial heading's vertical
    /// plane (past 90° when the nose passes vertical), deg: the cobra's
    /// measure.
    pub max_nose_elevation: f64,
    /// Largest α, deg.
    pub max_alpha: f64,
    /// Largest |β|, deg.
    pub max_beta: f64,
    /// Change of the flight-path heading, deg (unwrapped).
    pub heading_change: f64,
    /// Largest and RMS |α − α*|, deg.
    pub alpha_error: (f64, f64),
    /// Largest |μ − μ*|, deg.
    pub mu_error: f64,
    /// Largest lateral deviation of the ground track from the initial line, m.
    pub lateral_deviation: f64,
    /// Largest deviation of the ground track from the initial line to the
    /// side opposite the turn (the sign of the heading change), m: the
    /// paper's "deviates the wrong way".
    pub opposite_deviation: f64,
}

/// Summarises a run.
pub fn summarise(run: &[Sample]) -> Summary {
    let (mut s, mut sq) = (
        Summary {
            max_pitch: f64::MIN,
            max_nose_elevation: f64::MIN,
            max_alpha: f64::MIN,
            max_beta: 0.0,
            heading_change: 0.0,
            alpha_error: (0.0, 0.0),
            mu_error: 0.0,
            lateral_deviation: 0.0,
            opposite_deviation: 0.0,
        },
        0.0,
    );
    let mut heading = run.first().map_or(0.0, |x| x.state.heading());
    let mut unwrapped = 0.0;
    for x in run {
        s.max_pitch = nan_max(s.max_pitch, x.state.euler().1 / DEG);
        s.max_nose_elevation = nan_max(s.max_nose_elevation, x.state.nose_elevation() / DEG);
        s.max_alpha = nan_max(s.max_alpha, x.state.alpha() / DEG);
        s.max_beta = nan_max(s.max_beta, x.state.beta().abs() / DEG);
        let h = x.state.heading();
        unwrapped += wrap(h - heading);
        heading = h;
        let e = (x.state.alpha() - x.reference.commands.alpha).abs() / DEG;
        s.alpha_error.0 = nan_max(s.alpha_error.0, e);
        sq += e * e;
        s.mu_error = nan_max(s.mu_error, wrap(x.mu - x.reference.commands.mu).abs() / DEG);
        s.lateral_deviation = nan_max(s.lateral_deviation, x.state.pos[1].abs());
    }
    s.heading_change = unwrapped / DEG;
    let side = s.heading_change.signum();
    s.opposite_deviation = run
        .iter()
        .map(|x| -side * x.state.pos[1])
        .fold(0.0, nan_max);
    s.alpha_error.1 = (sq / run.len().max(1) as f64).sqrt();
    s
}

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
