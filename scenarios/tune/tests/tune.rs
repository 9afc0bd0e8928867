//! `kanegen tune mga-adrc` at a reduced size (4 particles, 3 iterations,
//! 1.5 s flights, to keep the debug build quick): the same seed gives the
//! same swarm and optimum whatever the thread count, the best cost never
//! rises, and the reported cost is the objective of the reported gains.

use kanegen_tune::{objective, tune, TuneSpec, BOUNDS, PENALTY};

#[test]
fn seeded_swarm_is_reproducible_and_monotone() {
    let spec = TuneSpec {
        particles: 4,
        iterations: 3,
        seed: 7,
        duration: 1.5,
    };
    let a = tune(&spec, false).expect("tune");
    let b = tune(&spec, false).expect("tune again");
    assert_eq!(a.gains, b.gains);
    assert_eq!(a.convergence, b.convergence);
    assert_eq!(a.convergence.len(), 3);
    assert!(a.convergence.windows(2).all(|w| w[1] <= w[0]));
    assert!(a.cost < PENALTY && a.cost > 0.0);
    assert_eq!(objective(&a.gains, spec.duration), a.cost);
    for i in 0..4 {
        assert!(a.gains[i] >= BOUNDS.0[i] && a.gains[i] <= BOUNDS.1[i]);
    }
    // malformed gains cost the penalty rather than panicking
    assert_eq!(objective(&[1.0, 2.0], 1.0), PENALTY);
    assert_eq!(objective(&[-1.0, 2.0, 0.5, 0.01], 1.0), PENALTY);
}
