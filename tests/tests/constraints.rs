//! Constrained systems from the generated kernels against hand derivations:
//!
//! - `rolling_disc` (motion constraints, dependent speeds eliminated) against
//!   the Newton–Euler equations of `reference::rolling_disc` at random
//!   states, and its energy along a long RK4 run;
//! - `collar_pendulum` (prescribed motion r(t), auxiliary speeds exposing
//!   the drive and normal forces) against `reference::collar_pendulum`;
//! - `cartesian_pendulum` (a configuration constraint x² + y² = l²) against
//!   the simple pendulum written in its angle.

use kanegen_compare::{nan_max, nan_min, rel_err, Worst};
use kanegen_kernels::{cartesian_pendulum, collar_pendulum, rolling_disc};
use kanegen_tests::reference::collar_pendulum::{CollarPendulum, Prescribed};
use kanegen_tests::reference::rolling_disc::{self as disc_ref, Disc};
use kanegen_tests::reference::{rk4_step, TestRng};

const DISC: Disc = Disc {
    m: 1.3,
    r: 0.4,
    g: 9.81,
};

fn disc_params() -> [f64; rolling_disc::params::LEN] {
    let mut p = [0.0; rolling_disc::params::LEN];
    p[rolling_disc::params::M] = DISC.m;
    p[rolling_disc::params::R] = DISC.r;
    p[rolling_disc::params::G] = DISC.g;
    p
}

/// The generated right-hand side on the reference's state layout
/// [q1, q2, q3, x, y, u1, u2, u3].
fn disc_rhs(s: &[f64; 8]) -> [f64; 8] {
    let q = [s[0], s[1], s[2], s[3], s[4]];
    let u = [s[5], s[6], s[7]];
    rolling_disc::rhs(0.0, &q, &u, &disc_params(), &[], &[])
        .expect("disc mass matrix is positive definite")
}

#[test]
fn rolling_disc_matches_hand_equations_at_random_states() {
    let mut rng = TestRng::new(0xd15c_0001);
    let mut worst = Worst::new();
    for _ in 0..1000 {
        let s = [
            rng.uniform(-3.0, 3.0),
            rng.uniform(-1.2, 1.2), // lean away from flat (tan q2 singular at ±90°)
            rng.uniform(-3.0, 3.0),
            rng.uniform(-5.0, 5.0),
            rng.uniform(-5.0, 5.0),
            rng.uniform(-4.0, 4.0),
            rng.uniform(-4.0, 4.0),
            rng.uniform(-4.0, 4.0),
        ];
        let got = disc_rhs(&s);
        let want = disc_ref::rhs(&DISC, s);
        for i in 0..8 {
            worst.record(rel_err(got[i], want[i], 1.0));
        }
        // the eliminated speeds are the contact point's velocity (constant
        // constraint pivots; the kernel fails only at the kinematic
        // equations' singular lean cos q2 = 0, which no sample reaches)
        let dep = rolling_disc::dependent_speeds(
            0.0,
            &[s[0], s[1], s[2], s[3], s[4]],
            &[s[5], s[6], s[7]],
            &disc_params(),
            &[],
            &[],
        )
        .expect("a regular configuration");
        worst.record(rel_err(dep[0], want[3], 1.0));
        worst.record(rel_err(dep[1], want[4], 1.0));
    }
    let worst = worst.value();
    println!("rolling disc: worst relative error {worst:.3e} over 1000 states");
    assert!(worst < 1e-12, "worst relative error {worst}");
}

#[test]
fn rolling_disc_conserves_energy() {
    // a wobbling, rolling disc: leaning 0.3 rad, spinning, yawing
    let mut s = [0.0, 0.3, 0.0, 0.0, 0.0, 0.4, 6.0, 1.0];
    let e0 = disc_ref::energy(&DISC, s);
    let dt = 1e-3;
    let mut drift = 0.0f64;
    let mut lean_range = (s[1], s[1]);
    for _ in 0..30_000 {
        s = rk4_step(disc_rhs, &s, dt);
        drift = nan_max(drift, (disc_ref::energy(&DISC, s) - e0).abs());
        lean_range = (nan_min(lean_range.0, s[1]), nan_max(lean_range.1, s[1]));
    }
    println!(
        "rolling disc: max |ΔE| {drift:.3e} J over 30 s (E0 = {e0:.6} J), lean in [{:.3}, {:.3}] rad",
        lean_range.0, lean_range.1
    );
    // the run must actually wobble, or energy conservation says little
    assert!(lean_range.1 - lean_range.0 > 0.05);
    assert!(drift < 1e-9 * e0.abs(), "energy drift {drift}");
}

const COLLAR: CollarPendulum = CollarPendulum {
    big_m: 1.7,
    m: 0.6,
    l: 1.4,
    g: 9.81,
};

fn collar_params() -> [f64; collar_pendulum::params::LEN] {
    use collar_pendulum::params as p;
    let mut v = [0.0; p::LEN];
    v[p::M] = COLLAR.big_m;
    v[p::M_] = COLLAR.m;
    v[p::L] = COLLAR.l;
    v[p::G] = COLLAR.g;
    v
}

#[test]
fn collar_pendulum_forces_match_newton_euler() {
    use collar_pendulum::specified as sp;
    let mut rng = TestRng::new(0xc011_a400);
    let mut worst = Worst::new();
    for _ in 0..1000 {
        let (theta, omega) = (rng.uniform(-3.0, 3.0), rng.uniform(-5.0, 5.0));
        let pres = Prescribed {
            r: rng.uniform(0.0, 1.4),
            r_dot: rng.uniform(-2.0, 2.0),
            r_ddot: rng.uniform(-10.0, 10.0),
        };
        let mut spec = [0.0; sp::LEN];
        spec[sp::R] = pres.r;
        spec[sp::R_DOT] = pres.r_dot;
        spec[sp::R_DDOT] = pres.r_ddot;
        let args = (&[theta], &[omega], &collar_params(), &spec);
        let acc = collar_pendulum::udot(0.0, args.0, args.1, args.2, args.3, &[])
            .expect("positive definite");
        let forces = collar_pendulum::constraint_forces(0.0, args.0, args.1, args.2, args.3, &[])
            .expect("positive definite");
        let (f, nt) = COLLAR.collar_forces(theta, omega, pres);
        use collar_pendulum::constraint_forces as cf;
        worst.record(rel_err(acc[0], COLLAR.theta_ddot(theta, omega, pres), 1.0));
        worst.record(rel_err(forces[cf::F], f, 1.0));
        worst.record(rel_err(forces[cf::NT], nt, 1.0));
    }
    let worst = worst.value();
    println!("collar pendulum: worst relative error {worst:.3e} (θ̈, drive force, normal force)");
    assert!(worst < 1e-12, "worst relative error {worst}");
}

const PEND: [f64; 3] = [0.8, 1.3, 9.81]; // m, l, g

#[test]
fn cartesian_pendulum_matches_the_angle_form() {
    let (l, g) = (PEND[1], PEND[2]);
    let mut rng = TestRng::new(0xca27_e5a1);
    let mut worst = Worst::new();
    for _ in 0..1000 {
        // below the pivot (y < 0) the dependent speed uy is well defined
        let (theta, omega) = (rng.uniform(-1.4, 1.4), rng.uniform(-3.0, 3.0));
        let (x, y) = (l * theta.sin(), -l * theta.cos());
        let ux = l * theta.cos() * omega;
        let theta_ddot = -g / l * theta.sin();
        let ux_dot = -l * theta.sin() * omega * omega + l * theta.cos() * theta_ddot;
        let uy = l * theta.sin() * omega;
        let got = cartesian_pendulum::rhs(0.0, &[x, y], &[ux], &PEND, &[], &[])
            .expect("off the singular line y = 0");
        worst.record(rel_err(got[0], ux, 1.0));
        worst.record(rel_err(got[1], uy, 1.0));
        worst.record(rel_err(got[2], ux_dot, 1.0));
    }
    let worst = worst.value();
    println!("cartesian pendulum: worst relative error {worst:.3e}");
    assert!(worst < 1e-12, "worst relative error {worst}");
    // on the singular line the kernel reports it instead of dividing by zero
    assert!(cartesian_pendulum::rhs(0.0, &[l, 0.0], &[0.0], &PEND, &[], &[]).is_err());
}

#[test]
fn cartesian_pendulum_residual_stays_small() {
    let l = PEND[1];
    let theta = 0.9f64;
    let mut s = [l * theta.sin(), -l * theta.cos(), 0.0];
    let f = |x: &[f64; 3]| {
        cartesian_pendulum::rhs(0.0, &[x[0], x[1]], &[x[2]], &PEND, &[], &[]).expect("y < 0")
    };
    let mut worst = Worst::new();
    for _ in 0..5_000 {
        s = rk4_step(f, &s, 1e-3);
        let r = cartesian_pendulum::configuration_residuals(
            0.0,
            &[s[0], s[1]],
            &[s[2]],
            &PEND,
            &[],
            &[],
        );
        worst.record(r[0].abs());
    }
    let worst = worst.value();
    println!("cartesian pendulum: max |x² + y² − l²| {worst:.3e} m² over 5 s");
    assert!(worst < 1e-9, "constraint drift {worst}");
}
