//! The margin estimate of the paper's §3.2, one channel at a time: a pure
//! gain k (then a pure delay τ) is inserted between the controller and the
//! actuators of one channel of the nominal Herbst — the α channel
//! (stabilator, pitch vectoring) or the bank channel (aileron, rudder, yaw
//! vectoring) — and raised until the closed loop no longer settles
//! (sustained or growing oscillation). The gain margin is 20 log₁₀ k_c; the
//! period T of the oscillation at the onset is measured from the channel's
//! body rate (q, or p), and the phase margin is 360° τ_c / T.

use super::flight::{fly, fly_until_departure};
use super::summary::{oscillation_period, tail_error};
use super::{Channel, Manoeuvre, RunSpec, Sample};
use crate::Error;

/// Whether a run settles: its α error and rates over the last 3 s (after
/// the manoeuvre) stay below 3× those of the reference run.
pub(super) fn settles(spec: &RunSpec, baseline_tail: f64) -> bool {
    match fly(spec) {
        Ok(run) => tail_error(&run) < 3.0 * baseline_tail.max(0.05),
        Err(_) => false,
    }
}

/// One channel's margins.
#[derive(Clone, Debug)]
pub struct ChannelMargins {
    /// The channel.
    pub channel: Channel,
    /// Critical inserted gain k_c.
    pub gain: f64,
    /// 20 log₁₀ k_c, dB.
    pub gain_db: f64,
    /// Oscillation period just beyond k_c, s.
    pub gain_period: f64,
    /// Critical inserted delay τ_c, s.
    pub delay: f64,
    /// Oscillation period just beyond τ_c, s.
    pub delay_period: f64,
    /// 360° τ_c / T, deg.
    pub phase_margin: f64,
    /// The onsets, for the figures: runs at 0.9 k_c and just beyond k_c,
    /// at 0.9 τ_c and just beyond τ_c (up to a departure).
    pub onsets: [Vec<Sample>; 4],
}

/// Bisection of the largest value of `param` that still settles, within
/// `[lo, hi]` (geometric for gains, arithmetic for delays): (last settled,
/// first unsettled).
///
/// The estimate assumes "settles" is monotonic in `param`; for the α
/// channel's gain it is not. When seed 001's aircraft moved to quaternion
/// attitude (2026-12-20) the α-channel k_c went from 17.31 to 34.80 with
/// the manoeuvre tables unchanged: k = 16 does not settle, 17–34 do, and a
/// change of 1e-12 relative in k moves the tail error by about 1e-3. The
/// bisection's first point, k = 22.6, settled with the quaternion plant and
/// not with the Euler-angle one, which recovered θ through `asin` near 90°,
/// so the two took different halves. The figure this returns is the upper
/// edge of the settling interval the bisection happens to walk into, not
/// the smallest gain that fails: read the gain margin as fragile.
fn critical(
    base: &RunSpec,
    baseline: f64,
    (mut lo, mut hi): (f64, f64),
    geometric: bool,
    set: fn(&RunSpec, f64) -> RunSpec,
) -> Result<(f64, f64), Error> {
    if settles(&set(base, hi), baseline) {
        return Err(Error::StillSettles {
            channel: base.channel,
            at: hi,
        });
    }
    for _ in 0..9 {
        let mid = if geometric {
            (lo * hi).sqrt()
        } else {
            0.5 * (lo + hi)
        };
        if settles(&set(base, mid), baseline) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok((lo, hi))
}

/// The §3.2 estimate for one channel of the nominal Herbst.
pub fn channel_margins(channel: Channel) -> Result<ChannelMargins, Error> {
    let base = RunSpec {
        channel,
        ..RunSpec::nominal(Manoeuvre::Herbst)
    };
    let baseline = tail_error(&fly(&base)?);
    let with_gain = |s: &RunSpec, k| RunSpec { loop_gain: k, ..*s };
    let with_delay = |s: &RunSpec, d| RunSpec { delay: d, ..*s };
    let (k_c, k_over) = critical(&base, baseline, (1.0, 64.0), true, with_gain)?;
    let (tau_c, tau_over) = critical(&base, baseline, (0.0, 0.5), false, with_delay)?;
    let rate = match channel {
        Channel::Bank => 0,
        Channel::Alpha | Channel::All => 1,
    };
    let beyond = |s: RunSpec| fly_until_departure(&s).map(|(run, _)| run);
    let onsets = [
        fly(&with_gain(&base, 0.9 * k_c))?,
        beyond(with_gain(&base, k_over))?,
        fly(&with_delay(&base, 0.9 * tau_c))?,
        beyond(with_delay(&base, tau_over))?,
    ];
    let gain_period = oscillation_period(&onsets[1], rate);
    let delay_period = oscillation_period(&onsets[3], rate);
    Ok(ChannelMargins {
        channel,
        gain: k_c,
        gain_db: 20.0 * k_c.log10(),
        gain_period,
        delay: tau_c,
        delay_period,
        phase_margin: 360.0 * tau_c / delay_period,
        onsets,
    })
}

/// Both channels' margins (α, then bank), computed in parallel.
pub fn margins() -> Result<[ChannelMargins; 2], Error> {
    let (alpha, bank) = rayon::join(
        || channel_margins(Channel::Alpha),
        || channel_margins(Channel::Bank),
    );
    Ok([alpha?, bank?])
}
