//! The seed 000 scenario on the full generated multibody plant: the ADRC
//! tracks α* before, during and after the wing retraction (the paper's
//! Fig. 5 claim), the observers' estimates follow the plant's true total
//! disturbances (Fig. 6), and the symmetric flight stays symmetric.

use kanegen_compare::nan_max;
use kanegen_scenarios::mga_adrc::{extension, simulate, summarise, Options, EXTENSION_MAX};

#[test]
fn extension_profile_is_consistent() {
    // Δ̇ and Δ̈ are the derivatives of Δ (central differences), Δ is
    // continuous and covers the full stroke
    let h = 1e-6;
    let mut t = 0.0;
    while t < 6.0 {
        let (d, dd, _) = extension(t);
        let fd = (extension(t + h).0 - extension(t - h).0) / (2.0 * h);
        // (1e-5: the difference straddles the blends' corners, Δ̈ jumps by 5.5 m/s²)
        assert!((fd - dd).abs() < 1e-5, "t = {t}: Δ̇ {dd} vs {fd}");
        assert!((0.0..=EXTENSION_MAX).contains(&d));
        let fdd = (extension(t + h).1 - extension(t - h).1) / (2.0 * h);
        let blend_edge = [1.95, 2.05, 4.45, 4.55]
            .iter()
            .any(|&c| (t - c).abs() < 2.0 * h);
        if !blend_edge {
            assert!((fdd - extension(t).2).abs() < 1e-4, "t = {t}: Δ̈");
        }
        t += 1e-3;
    }
    assert_eq!(extension(1.0).0, EXTENSION_MAX);
    assert!(extension(5.0).0.abs() < 1e-12);
}

#[test]
fn paper_gains_track_through_the_morphing() {
    let run = simulate(&Options::PAPER).expect("flies");
    let s = summarise(&run);
    println!("{}", s.to_markdown("paper gains"));
    // settled tracking error below 0.001° in every window
    for (i, e) in s.settled_error.iter().enumerate() {
        assert!(*e < 1e-3, "window {i}: settled error {e}°");
    }
    // no large overshoot on any step of α*
    for (t, _, _, _, over) in &s.steps {
        assert!(*over < 10.0, "step at {t}: overshoot {over} %");
    }
    // the symmetric flight stays symmetric (lateral motion only rounding)
    assert!(
        s.lateral.0 < 1e-9 && s.lateral.1 < 1e-9,
        "lateral {:?}",
        s.lateral
    );
    // the inner observer follows the plant's true total disturbance: RMS
    // over the run within 2 % of the disturbance's range; the worst
    // deviations (≈ 10 %) come when the elevator jumps between its limits
    // in a few milliseconds, faster than the observer's bandwidth
    let tail: Vec<_> = run.iter().filter(|x| x.t > 0.2).collect();
    let rms = (tail
        .iter()
        .map(|x| (x.z22 - x.f_alpha).powi(2))
        .sum::<f64>()
        / tail.len() as f64)
        .sqrt();
    let worst = tail
        .iter()
        .map(|x| (x.z22 - x.f_alpha).abs())
        .fold(0.0f64, nan_max);
    let scale = run.iter().map(|x| x.f_alpha.abs()).fold(0.0f64, f64::max);
    println!(
        "inner ESO: |z22 − f_α| RMS {rms:.3e}, worst {worst:.3e} rad/s² (max |f_α| {scale:.3})"
    );
    assert!(rms < 0.02 * scale, "observer RMS error {rms} vs {scale}");
    assert!(worst < 0.2 * scale, "observer error {worst} vs {scale}");
    // retracting the wings is a real disturbance: f_α changes sign
    let before = run
        .iter()
        .find(|x| x.t > 1.5)
        .map(|x| x.f_alpha)
        .unwrap_or(0.0);
    let after = run
        .iter()
        .find(|x| x.t > 5.5)
        .map(|x| x.f_alpha)
        .unwrap_or(0.0);
    assert!(before * after < 0.0, "f_α before {before}, after {after}");
}
