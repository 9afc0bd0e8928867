//! The kernels' run-time guards (issue 14): LDLᵀ pivots relative to the
//! mass matrix's diagonal, and singular configurations (a vanishing
//! denominator of the kinematic equations or of the constraint solve)
//! reported as `KernelError::SingularConfiguration` before the division.

use core::f64::consts::FRAC_PI_2;
use kanegen_kernels::{cartesian_pendulum, rigid_body, KernelError};

const RB_U: [f64; 6] = [1.0, 0.5, -0.3, 0.2, 0.1, 0.3];

fn rb_q(theta: f64) -> [f64; 6] {
    [0.0, 0.0, 0.0, 0.3, theta, 0.2]
}

/// m = 1, diagonal inertia (1, 2, 3), g = 9.81.
const RB_P: [f64; rigid_body::params::LEN] = [1.0, 1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 9.81];

#[test]
fn rigid_body_qdot_at_gimbal_lock_is_a_singular_configuration() {
    let p = RB_P;
    let qdot = |q: &[f64; 6]| rigid_body::qdot(0.0, q, &RB_U, &p, &[], &[0.0; 6]);
    // θ = π/2: cos θ = 6.1e-17 in f64; before the guard ψ̇ came out ≈ 8e14
    assert_eq!(
        qdot(&rb_q(FRAC_PI_2)),
        Err(KernelError::SingularConfiguration { index: 0 })
    );
    assert_eq!(
        qdot(&rb_q(-FRAC_PI_2)),
        Err(KernelError::SingularConfiguration { index: 0 })
    );
    // within √ε = 1.49e-8 of π/2: singular; 1e-6 away: a finite answer
    assert!(qdot(&rb_q(FRAC_PI_2 - 1e-9)).is_err());
    let near = qdot(&rb_q(FRAC_PI_2 - 1e-6)).expect("1e-6 rad from gimbal lock is not singular");
    assert!(near.iter().all(|x| x.is_finite()), "{near:?}");
    // the rest of the state space is untouched
    let level = qdot(&rb_q(0.1)).expect("θ = 0.1 is regular");
    assert!(level.iter().all(|x| x.is_finite()));
    // NaN in the guarded angle fails the guard instead of flowing through
    assert!(qdot(&rb_q(f64::NAN)).is_err());
    // rhs = [qdot; udot] reports the same error
    let r = rigid_body::rhs(0.0, &rb_q(FRAC_PI_2), &RB_U, &p, &[], &[0.0; 6]);
    assert_eq!(r, Err(KernelError::SingularConfiguration { index: 0 }));
    // udot does not divide by cos θ: it still works at θ = π/2 (the
    // quaternion-flown scenarios call it there)
    let ud = rigid_body::udot(0.0, &rb_q(FRAC_PI_2), &RB_U, &p, &[], &[0.0; 6]);
    assert!(ud.is_ok(), "{ud:?}");
}

#[test]
fn the_f32_kernels_use_an_f32_threshold() {
    let p = RB_P.map(|x| x as f32);
    let u = RB_U.map(|x| x as f32);
    let qdot = |theta: f32| {
        let q = [0.0, 0.0, 0.0, 0.3, theta, 0.2];
        rigid_body::qdot(0.0f32, &q, &u, &p, &[], &[0.0; 6])
    };
    // f32: √ε = 3.45e-4; cos(π/2 as f32) = −4.4e-8
    assert_eq!(
        qdot(core::f32::consts::FRAC_PI_2),
        Err(KernelError::SingularConfiguration { index: 0 })
    );
    assert!(qdot(core::f32::consts::FRAC_PI_2 - 1e-4).is_err());
    assert!(qdot(core::f32::consts::FRAC_PI_2 - 1e-2).is_ok());
}

#[test]
fn cartesian_pendulum_guards_y_relative_to_the_constraint_row() {
    let p = [1.0, 1.0, 9.81];
    let qdot = |x: f64, y: f64| cartesian_pendulum::qdot(0.0, &[x, y], &[0.4], &p, &[], &[]);
    let singular = KernelError::SingularConfiguration { index: 0 };
    // the constraint row is (2x, 2y): ẏ = −x ẋ / y
    assert_eq!(qdot(1.0, 0.0), Err(singular));
    assert_eq!(qdot(1.0, 1e-9), Err(singular));
    let ok = qdot(1.0, 1e-6).expect("|y| = 1e-6 |x| is above √ε");
    assert!((ok[1] - (-0.4 / 1e-6)).abs() <= 1e-9 * 0.4 / 1e-6);
    assert!(qdot(0.6, -0.8).is_ok());
    // the same guard in udot and dependent_speeds
    let ud = cartesian_pendulum::udot(0.0, &[1.0, 0.0], &[0.4], &p, &[], &[]);
    assert_eq!(ud, Err(singular));
    let dep = cartesian_pendulum::dependent_speeds(0.0, &[1.0, 0.0], &[0.4], &p, &[], &[]);
    assert_eq!(dep, Err(singular));
}

#[test]
fn a_nearly_singular_mass_matrix_is_a_non_positive_pivot() {
    // all ones: Ixx = Ixy = 1, so pivot 4 is Iyy − Ixy²/Ixx = Iyy − 1
    let mut p = [1.0; rigid_body::params::LEN];
    let udot = |p: &[f64; rigid_body::params::LEN]| {
        rigid_body::udot(0.0, &[0.0; 6], &[0.0; 6], p, &[], &[0.0; 6])
    };
    // pivot 1.1e-15 > 0 but below 64 ε · M₄₄ = 1.4e-14: numerically singular
    p[rigid_body::params::IYY] = 1.0 + 1e-15;
    let pivot = p[rigid_body::params::IYY] - 1.0;
    assert!(pivot > 0.0 && pivot < 64.0 * f64::EPSILON);
    assert_eq!(udot(&p), Err(KernelError::NonPositivePivot { index: 4 }));
    // a small but resolved pivot (1e-6 of M₄₄) passes the guard
    p[rigid_body::params::IYY] = 1.0 + 1e-6;
    assert!(
        !matches!(udot(&p), Err(KernelError::NonPositivePivot { index: 4 })),
        "{:?}",
        udot(&p)
    );
    // a small scale is not a singular matrix: M = 1e-20·(all-ones params
    // with Ixy = Ixz = Iyz = 0)
    let mut tiny = [0.0; rigid_body::params::LEN];
    for i in [
        rigid_body::params::M,
        rigid_body::params::IXX,
        rigid_body::params::IYY,
        rigid_body::params::IZZ,
    ] {
        tiny[i] = 1e-20;
    }
    assert!(udot(&tiny).is_ok(), "{:?}", udot(&tiny));
}
