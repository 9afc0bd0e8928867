//! First-order actuators with position and rate limits (seed 001).

use kanegen_compare::nan_max;
use kanegen_flight::actuators::{
    Actuator, ActuatorError, ActuatorLimits, ActuatorSet, ActuatorSetLimits, EffectorPositions,
};

const DEG: f64 = std::f64::consts::PI / 180.0;

#[test]
fn small_steps_follow_the_first_order_lag() {
    let l = ActuatorSetLimits::PAPER.elevator;
    let mut a = Actuator::new(l, 0.0).unwrap();
    let dt = 0.001;
    let step = 0.5 * DEG; // small enough to stay below the rate limit
    let n = (l.time_constant() / dt).round() as usize;
    for _ in 0..n {
        a.step(step, dt).unwrap();
    }
    let expected = step * (1.0 - (-1.0f64).exp());
    assert!(
        (a.position() - expected).abs() < 1e-9,
        "{} vs {expected}",
        a.position()
    );
}

#[test]
fn rate_and_position_limits_hold() {
    let limits = ActuatorSetLimits::PAPER;
    for l in limits.closed_loop() {
        let mut a = Actuator::new(l, 0.0).unwrap();
        let dt = 0.002;
        let mut max_rate: f64 = 0.0;
        for k in 0..2000 {
            let cmd = if (k / 250) % 2 == 0 { 10.0 } else { -10.0 };
            let before = a.position();
            a.step(cmd, dt).unwrap();
            max_rate = nan_max(max_rate, (a.position() - before).abs() / dt);
            assert!(a.position() <= l.max + 1e-15 && a.position() >= l.min - 1e-15);
        }
        assert!(
            max_rate <= l.rate * (1.0 + 1e-12),
            "{max_rate} > {}",
            l.rate
        );
        assert!(
            max_rate >= l.rate * (1.0 - 1e-9),
            "large steps run at the rate limit"
        );
    }
}

#[test]
fn time_scales() {
    let l = ActuatorSetLimits::PAPER;
    for a in l.closed_loop() {
        assert!((a.time_constant() - 0.02).abs() < 1e-15);
    }
    assert!((l.throttle.time_constant() / l.elevator.time_constant() - 10.0).abs() < 1e-12);
    assert!((l.elevator.max - 25.0 * DEG).abs() < 1e-15);
}

#[test]
fn errors_leave_the_state_alone() {
    let l = ActuatorLimits::symmetric(0.3, 1.0, 50.0);
    let mut a = Actuator::new(l, 0.1).unwrap();
    a.step(0.2, 0.01).unwrap();
    let before = a;
    assert_eq!(a.step(f64::NAN, 0.01), Err(ActuatorError::NonFinite));
    assert_eq!(a.step(0.2, 0.0), Err(ActuatorError::NonPositiveStep));
    assert_eq!(a, before);
    assert_eq!(
        Actuator::new(ActuatorLimits::symmetric(0.3, -1.0, 50.0), 0.0),
        Err(ActuatorError::InvalidLimits)
    );
    let mut set =
        ActuatorSet::new(&ActuatorSetLimits::PAPER, &EffectorPositions::default()).unwrap();
    let snapshot = set;
    let bad = EffectorPositions {
        throttle: f64::INFINITY,
        elevator: 0.1,
        ..EffectorPositions::default()
    };
    assert_eq!(set.step(&bad, 0.01), Err(ActuatorError::NonFinite));
    assert_eq!(set, snapshot, "all or nothing");
}
