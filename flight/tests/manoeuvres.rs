//! Seed 001 reference profiles: the derivatives are those of the values,
//! the transitions are smooth, and the timing is the paper's.

use kanegen_flight::manoeuvres::{smootherstep, Cobra, Herbst, HerbstTiming, Pulse};

const DEG: f64 = std::f64::consts::PI / 180.0;

#[test]
fn pulse_derivatives_match_finite_differences() {
    let p = Pulse {
        start: 1.0,
        rise: 2.0,
        hold: 0.7,
        fall: 3.0,
        base: 0.1,
        peak: 1.4,
    };
    let h = 1e-5;
    let mut t = 0.0;
    while t < 8.0 {
        let (v, d, a) = p.at(t);
        let fd = (p.at(t + h).0 - p.at(t - h).0) / (2.0 * h);
        let fa = (p.at(t + h).1 - p.at(t - h).1) / (2.0 * h);
        assert!((fd - d).abs() < 1e-6, "t = {t}: {fd} vs {d}");
        assert!((fa - a).abs() < 1e-5, "t = {t}: {fa} vs {a}");
        assert!((0.1 - 1e-12..=1.4 + 1e-12).contains(&v));
        t += 0.013;
    }
    // Continuity of value, rate and acceleration at every junction.
    for j in [1.0, 3.0, 3.7, 6.7] {
        let (a, b) = (p.at(j - 1e-9), p.at(j + 1e-9));
        assert!((a.0 - b.0).abs() < 1e-8 && (a.1 - b.1).abs() < 1e-6 && (a.2 - b.2).abs() < 1e-4);
    }
    assert_eq!(smootherstep(0.5).0, 0.5);
}

#[test]
fn cobra_and_herbst_timing() {
    let (trim_alpha, trim_throttle) = (4.9 * DEG, 0.17);
    let c = Cobra::paper(trim_alpha, trim_throttle);
    assert_eq!(c.reference(4.99).commands.alpha, trim_alpha);
    assert!((c.reference(8.0).commands.alpha - 80.0 * DEG).abs() < 1e-12);
    assert!((c.reference(11.0).commands.alpha - trim_alpha).abs() < 1e-12);
    assert_eq!(c.end(), 11.0);
    assert!((c.reference(7.0).throttle - 1.0).abs() < 1e-12);
    let r = c.reference(6.5).commands;
    assert_eq!((r.beta, r.mu, r.beta_dot, r.mu_dot), (0.0, 0.0, 0.0, 0.0));

    let h = Herbst::paper(trim_alpha, trim_throttle);
    assert_eq!(h.end(), 23.0);
    assert!((h.reference(10.0).commands.alpha - 70.0 * DEG).abs() < 1e-12);
    assert_eq!(h.reference(8.0).commands.mu, 0.0);
    // the bank once α is up (t = 8 s), held from 12 s to 18 s, back by
    // 20.5 s; α back in the last 2.5 s, 18 s from t = 5 s in all
    assert!((h.reference(12.0).commands.mu - 150.0 * DEG).abs() < 1e-12);
    assert!((h.reference(18.0).commands.mu - 150.0 * DEG).abs() < 1e-12);
    assert!(h.reference(20.5).commands.mu.abs() < 1e-12);
    assert!((h.reference(20.5).commands.alpha - 70.0 * DEG).abs() < 1e-12);
    assert!((h.reference(23.0).commands.alpha - trim_alpha).abs() < 1e-12);
    assert_eq!(HerbstTiming::PAPER.duration(), 18.0);
}
