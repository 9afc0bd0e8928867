//! f32 against f64: every model is available in both from one declaration;
//! how far the f32 trajectories stray from the f64 ones over the seed
//! scenarios (BENCHMARKS.md records the figures this prints).

mod common;

use common::{mga_paper, Keep};
use kanegen_compare::nan_max;
use kanegen_kernels::registry;
use kanegen_loops::compare::Deviation;
use kanegen_loops::{mga_adrc, open_loop, Options, Outcome, Precision};

/// Channels whose f64 values stay below this magnitude (lateral motion
/// that is zero by symmetry, say) are compared absolutely against it.
const FLOOR: f64 = 1e-3;

fn open<T: Precision>(m: &registry::ModelKernels, opts: &Options) -> Keep {
    let mut k = Keep::default();
    open_loop::run::<T>(m, opts, &mut k);
    k
}

fn deviation(a: &Keep, b: &Keep) -> Deviation {
    let mut d = Deviation::default();
    assert_eq!(a.samples.len(), b.samples.len());
    for ((_, x), (_, y)) in a.samples.iter().zip(&b.samples) {
        d.add(x, y);
    }
    d
}

/// The MGA closed loop, the whole scenario (10 s): α, δz, altitude.
#[test]
fn mga_closed_loop_in_f32() {
    let k64 = mga_paper::<f64>(10_000, 10);
    let k32 = mga_paper::<f32>(10_000, 10);
    assert_eq!(k64.outcome, Some(Outcome::Completed { steps: 10_000 }));
    assert_eq!(k32.outcome, k64.outcome);
    let deg = 180.0 / std::f64::consts::PI;
    let (mut alpha, mut elevator, mut altitude, mut speed) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let (mut alpha_sq, mut elevator_sq) = (0.0f64, 0.0f64);
    for ((_, a), (_, b)) in k32.samples.iter().zip(&k64.samples) {
        let aoa = |v: &[f64]| (-v[1 + 7]).atan2(v[1 + 6]);
        let vel = |v: &[f64]| (v[7] * v[7] + v[8] * v[8] + v[9] * v[9]).sqrt();
        let (da, de) = (
            (aoa(a) - aoa(b)).abs() * deg,
            (a[mga_adrc::ELEVATOR] - b[mga_adrc::ELEVATOR]).abs() * deg,
        );
        alpha = nan_max(alpha, da);
        elevator = nan_max(elevator, de);
        alpha_sq += da * da;
        elevator_sq += de * de;
        altitude = nan_max(altitude, (a[2] - b[2]).abs());
        speed = nan_max(speed, (vel(a) - vel(b)).abs() / vel(b));
    }
    // each run's own settled tracking error: max |α − α*| more than 1.5 s
    // after a step of α* (the scenario summary's measure)
    let settled = |k: &Keep| -> f64 {
        let mut last_switch = 0.0;
        let mut worst = 0.0f64;
        let mut prev = mga_adrc::alpha_command(0.0);
        for (_, v) in &k.samples {
            let t = v[0];
            let cmd = mga_adrc::alpha_command(t);
            if cmd != prev {
                last_switch = t;
                prev = cmd;
            }
            if t - last_switch > 1.5 {
                worst = nan_max(worst, ((-v[1 + 7]).atan2(v[1 + 6]) - cmd).abs() * deg);
            }
        }
        worst
    };
    println!(
        "settled max |α − α*|: f64 {:.2e}°, f32 {:.2e}°",
        settled(&k64),
        settled(&k32)
    );
    let n = k64.samples.len() as f64;
    let (alpha_rms, elevator_rms) = ((alpha_sq / n).sqrt(), (elevator_sq / n).sqrt());
    let d = deviation(&k32, &k64);
    let (dev, channel) = d.max_relative_floor(FLOOR);
    println!(
        "mga_adrc 10 s, f32 plant vs f64: max |Δα| {alpha:.2e}° (RMS {alpha_rms:.1e}°), max |Δδz| {elevator:.2e}° (RMS {elevator_rms:.1e}°), max |Δh| {altitude:.3} m, max |ΔV|/V {speed:.1e}; max channel-relative deviation {dev:.1e} (channel {channel})"
    );
    // the f32 plant flies the f64 one's α within 0.001°; the paper's gains
    // make the elevator chatter
    // at 2000°/s, so its instantaneous value differs by degrees where the
    // two runs switch a millisecond apart, while its RMS difference stays small
    assert!(alpha < 1e-3, "α in f32 departs by {alpha}°");
    assert!(
        elevator_rms < 1.0,
        "δz in f32 departs by {elevator_rms}° RMS"
    );
    assert!(speed < 1e-4);
}

/// Every model open loop over the firmware's second, and the rolling disc
/// over 10 s.
#[test]
fn open_loops_in_f32() {
    let mut rows = Vec::new();
    for (name, steps) in registry::MODELS
        .iter()
        .map(|m| (m.name, 1000))
        .chain([("rolling_disc", 10_000)])
    {
        let opts = Options {
            dt: 1e-3,
            steps,
            sample_every: 10,
        };
        let m = registry::find(name).expect("a registered model");
        let (k64, k32) = (open::<f64>(m, &opts), open::<f32>(m, &opts));
        if !matches!(k64.outcome, Some(Outcome::Completed { .. })) {
            rows.push(format!("{name}: not flown ({:?})", k64.outcome));
            continue;
        }
        assert_eq!(k32.outcome, k64.outcome, "{name}");
        let d = deviation(&k32, &k64);
        let (dev, channel) = d.max_relative_floor(FLOOR);
        rows.push(format!(
            "| {name} | {:.0} s | {dev:.1e} | {channel} | {:.1e} |",
            steps as f64 * 1e-3,
            d.absolute(channel)
        ));
        assert!(dev < 5e-2, "{name}: f32 departs from f64 by {dev:e}");
    }
    println!(
        "| model | flown | max relative deviation (floor {FLOOR}) | channel (0 = t, then q, u) | its absolute deviation |\n|---|---|---|---|---|\n{}",
        rows.join("\n")
    );
}
