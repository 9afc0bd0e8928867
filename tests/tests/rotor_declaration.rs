//! Issue 13: `rotor_tpp` declared with `model!` (a `rotor` item of the
//! declaration language) derives the same kernels as the hand-assembled
//! build it replaced. The kernels that build generated are kept as a frozen
//! copy (`tests/fixtures/rotor_tpp_frozen.rs`); every kernel of the
//! regenerated `kanegen_kernels::rotor_tpp` must equal its frozen twin at
//! 1000 seeded random states to 1e-12 relative (floor 1), errors reduced
//! through kanegen-compare (NaN fails).

kanegen_tests::frozen_twin!("../fixtures/rotor_tpp_frozen.rs");

use kanegen_compare::Worst;
use kanegen_kernels::rotor_tpp as now;
use kanegen_tests::reference::TestRng;
use kanegen_tests::twin::{assert_each_within, flat, record_rel_err};

type Args = ([f64; 3], [f64; 3], [f64; 7], [f64; 12]);

/// A random state, parameters and inputs: every term active, moderate sizes.
fn sample(rng: &mut TestRng) -> Args {
    let mut u = |lo: f64, hi: f64| rng.uniform(lo, hi);
    let q = [u(-0.2, 0.2), u(-0.2, 0.2), u(-0.2, 0.2)];
    let v = [u(-0.5, 0.5), u(-0.5, 0.5), u(-0.5, 0.5)];
    // γ, ε, K̄β, K1, mβ, m_blade, δ/a
    let p = [
        u(3.0, 12.0),
        u(0.0, 0.15),
        u(0.0, 0.3),
        u(-0.5, 0.5),
        u(1.0, 2.0),
        u(2.0, 4.0),
        u(0.001, 0.01),
    ];
    let mut i = [0.0; 12];
    for x in &mut i {
        *x = u(-0.3, 0.3);
    }
    (q, v, p, i)
}

fn vec<const N: usize>(v: [f64; N]) -> Vec<f64> {
    v.to_vec()
}

/// `$record(name, got, want)` for each kernel `$k` of both builds, called
/// with `($arg, …)`, its output turned into a `Vec` by `$out` (`flat` for
/// matrices, `vec` for vectors).
macro_rules! record_kernels {
    ($record:ident, $args:tt, $($out:ident $k:ident),+) => {
        $($record(
            stringify!($k),
            $out(now::$k $args),
            $out(frozen::$k $args),
        );)+
    };
}

#[test]
fn declared_rotor_kernels_equal_the_frozen_hand_built_ones() {
    let mut rng = TestRng::new(13);
    let mut worst: Vec<(&str, Worst)> = Vec::new();
    let mut record = |name: &'static str, got: Vec<f64>, want: Vec<f64>| {
        record_rel_err(&mut worst, name, (&got, &want), 1.0)
    };
    for _ in 0..1000 {
        let (q, u, p, i) = sample(&mut rng);
        record_kernels!(record, (&q, &u, &p, &i),
            flat mass_matrix, vec forcing, vec qdot, vec udot,
            vec loads, flat jacobian_state, vec rhs);
        record_kernels!(record, (&p, &i), flat tpp_damping, flat tpp_stiffness, vec tpp_forcing);
        record_kernels!(record, (&p), flat control_phasing, vec control_advance);
    }
    assert_eq!(worst.len(), 12);
    assert_each_within("declared vs frozen", &worst, 1000, 1e-12);
}

#[test]
fn the_layouts_are_the_frozen_ones() {
    kanegen_tests::assert_layout_frozen!(
        KERNELS.name,
        q::LEN,
        params::LEN,
        inputs::LEN,
        inputs::NZ_BAR,
        params::DELTA_A,
    );
}
