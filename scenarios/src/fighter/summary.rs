//! A run's figures: extremes of θ, nose elevation, α, β, the heading
//! change, the α and μ tracking errors, the lateral deviation; the tail
//! error and oscillation frequency the margin estimate reads.

use super::{Sample, DEG};
use kanegen_flight::attitude::wrap;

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
        },
        0.0,
    );
    let mut heading = run.first().map_or(0.0, |x| x.state.heading());
    let mut unwrapped = 0.0;
    for x in run {
        s.max_pitch = s.max_pitch.max(x.state.euler().1 / DEG);
        s.max_nose_elevation = s.max_nose_elevation.max(x.state.nose_elevation() / DEG);
        s.max_alpha = s.max_alpha.max(x.state.alpha() / DEG);
        s.max_beta = s.max_beta.max(x.state.beta().abs() / DEG);
        let h = x.state.heading();
        unwrapped += wrap(h - heading);
        heading = h;
        let e = (x.state.alpha() - x.reference.commands.alpha).abs() / DEG;
        s.alpha_error.0 = s.alpha_error.0.max(e);
        sq += e * e;
        s.mu_error = s
            .mu_error
            .max(wrap(x.mu - x.reference.commands.mu).abs() / DEG);
        s.lateral_deviation = s.lateral_deviation.max(x.state.pos[1].abs());
    }
    s.heading_change = unwrapped / DEG;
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
        .fold(0.0, f64::max)
}

/// The oscillation frequency (rad/s) of the roll rate p over the last 3 s
/// of a run, from its mean-crossings.
pub(super) fn oscillation_frequency(run: &[Sample]) -> f64 {
    let end = run.last().map_or(0.0, |x| x.t);
    let tail: Vec<(f64, f64)> = run
        .iter()
        .filter(|x| x.t > end - 3.0)
        .map(|x| (x.t, x.state.w[0]))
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
    let period =
        2.0 * (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    2.0 * std::f64::consts::PI / period
}
