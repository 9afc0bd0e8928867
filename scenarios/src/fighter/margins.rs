//! The margin estimate of the paper's §3.2: a pure gain k (or a pure delay
//! τ) inserted between the controller and the actuators of the nominal
//! Herbst until the closed loop no longer settles; the gain margin is
//! 20 log₁₀ k_c, the phase margin ω τ_c at the frequency of the resulting
//! oscillation.

use super::flight::{fly, fly_until_departure};
use super::summary::{oscillation_frequency, tail_error};
use super::{Manoeuvre, RunSpec, DEG};
use kanegen_flight::smc::SmcVariant;
/// Whether a run settles: its α error over the last 3 s (after the
/// manoeuvre) stays below 3× that of the reference run.
pub(super) fn settles(spec: &RunSpec, baseline_tail: f64) -> bool {
    match fly(spec) {
        Ok(run) => tail_error(&run) < 3.0 * baseline_tail.max(0.05),
        Err(_) => false,
    }
}

/// The paper's margin estimate (§3.2) for the nominal Herbst: the critical
/// inserted gain and delay found by bisection. Returns (k_c, gain margin dB,
/// τ_c s, oscillation frequency rad/s, phase margin deg).
pub fn margins() -> Result<(f64, f64, f64, f64, f64), String> {
    let base = RunSpec {
        manoeuvre: Manoeuvre::Herbst,
        ejection: false,
        variant: SmcVariant::Nominal,
        loop_gain: 1.0,
        delay: 0.0,
        seed: 1,
    };
    let baseline = tail_error(&fly(&base)?);
    let (mut lo, mut hi) = (1.0, 64.0);
    if settles(
        &RunSpec {
            loop_gain: hi,
            ..base
        },
        baseline,
    ) {
        return Err("still settles with a loop gain of 64".into());
    }
    for _ in 0..8 {
        let mid = (lo * hi).sqrt();
        if settles(
            &RunSpec {
                loop_gain: mid,
                ..base
            },
            baseline,
        ) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let k_c = lo;
    let (mut lo_d, mut hi_d) = (0.0, 0.5);
    if settles(
        &RunSpec {
            delay: hi_d,
            ..base
        },
        baseline,
    ) {
        return Err("still settles with a delay of 0.5 s".into());
    }
    for _ in 0..8 {
        let mid = 0.5 * (lo_d + hi_d);
        if settles(&RunSpec { delay: mid, ..base }, baseline) {
            lo_d = mid;
        } else {
            hi_d = mid;
        }
    }
    let tau_c = lo_d;
    // the frequency of the oscillation that grows just beyond the critical
    // delay, measured before the aircraft departs
    let (run, _) = fly_until_departure(&RunSpec {
        delay: hi_d,
        ..base
    })?;
    let omega = oscillation_frequency(&run);
    Ok((k_c, 20.0 * k_c.log10(), tau_c, omega, omega * tau_c / DEG))
}
