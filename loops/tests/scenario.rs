//! The closed loop the firmware flies is `kanegen simulate mga-adrc`'s:
//! flown in f64 for 1 s, it reproduces the scenario's samples.

mod common;

use common::mga_paper;
use kanegen_compare::nan_max;
use kanegen_flight::adrc::MgaAdrcConfig;
use kanegen_loops::{mga_adrc, Outcome};
use kanegen_scenarios::mga_adrc as scenario;

#[test]
fn the_firmware_loop_is_the_scenario() {
    let k = mga_paper::<f64>(1000, 1);
    assert_eq!(k.outcome, Some(Outcome::Completed { steps: 1000 }));
    let s = scenario::simulate(&scenario::Options {
        config: MgaAdrcConfig::PAPER,
        duration: 1.0,
        dt: 1e-3,
    })
    .expect("the scenario flies");
    assert_eq!(s.len(), k.samples.len());
    // (channel of the loop's sample, the scenario's value, scale)
    let mut worst = 0.0f64;
    for (sc, (step, v)) in s.iter().zip(&k.samples) {
        assert!((sc.t - *step as f64 * 1e-3).abs() < 1e-12);
        let alpha = (-v[1 + 7]).atan2(v[1 + 6]);
        for (ours, theirs, scale) in [
            (alpha, sc.alpha, 0.2),
            (v[mga_adrc::ELEVATOR], sc.elevator, 0.5),
            (v[1 + 3], sc.theta, 0.2),
            (v[1 + 1], sc.altitude, 30_000.0),
            (v[1 + 11], sc.r, 1.0),
            (v[mga_adrc::ELEVATOR + 1], sc.r_cmd, 1.0),
            (v[mga_adrc::ELEVATOR + 2], sc.z12, 1.0),
            (v[mga_adrc::ELEVATOR + 3], sc.z22, 10.0),
        ] {
            worst = nan_max(worst, (ours - theirs).abs() / scale);
        }
    }
    // one plant (this crate's), flown by both; α here is std's arctangent
    // of the loop's velocity, the scenario's libm's
    assert!(
        worst < 1e-9,
        "the loop departs from the scenario by {worst:e}"
    );
}
