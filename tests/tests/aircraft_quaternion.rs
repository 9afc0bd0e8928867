//! Issue 13: seed 001's aircraft (`models/src/aircraft_ejection.rs`)
//! declared with quaternion attitude derives the same dynamics as its
//! 3-2-1 Euler-angle declaration. The kernels that declaration generated
//! are kept as a frozen copy (`tests/fixtures/aircraft_ejection_euler_frozen.rs`);
//! at 1000 seeded random states (Euler angles with |θ| < 1.4, mapped to
//! the Euler parameters by `reference::attitude`, written by hand) every
//! kernel of the regenerated `kanegen_kernels::aircraft_ejection` equals
//! its frozen twin to 1e-12 relative (each entry against the larger of its
//! magnitude and 1e-3 of the largest entry of its output, or of its row in
//! either model's Jacobian, at least 1e-3; errors reduced through
//! kanegen-compare: NaN fails):
//!
//! - `mass_matrix`, `forcing`, `udot`, `impulse_response`,
//!   `mass_property_rates` as they are;
//! - `qdot`, `rhs`, `rhs_with_mass`: the position rates as they are, the
//!   Euler parameters' rates against ė = (∂e/∂η) η̇ of the Euler rates η̇;
//! - `jacobian_state` and `jacobian_inputs`: every row so mapped, and the
//!   derivatives along the attitude through the chain rule,
//!   ∂f/∂η = (∂f/∂e)(∂e/∂η) (and, in the Euler parameters' rows,
//!   ∂ė/∂η = (∂²e/∂η²) η̇ + (∂e/∂η) ∂η̇/∂η); only the derivative along |e|,
//!   which the Euler-angle model has no coordinate for, is not compared.
//!
//! `normalized_q` leaves a unit quaternion as it is and takes any other to
//! the same attitude.

// the frozen copy names `crate::real` and `crate::registry`, as in the
// kernels crate it was generated for
use kanegen_kernels::{real, registry};
// kept byte for byte as the generator wrote it (prettyplease, not rustfmt)
#[allow(dead_code, clippy::all)]
#[rustfmt::skip]
#[path = "../fixtures/aircraft_ejection_euler_frozen.rs"]
mod frozen;

use kanegen_compare::{nan_max, rel_err, Worst};
use kanegen_kernels::aircraft_ejection::{self as now, inputs, params};
use kanegen_tests::error_floor;
use kanegen_tests::reference::attitude::{self, Quat};
use kanegen_tests::reference::TestRng;
use kanegen_tests::twin::{flat, record_named};

/// Speeds (6), the Euler model's coordinates (6) and the quaternion
/// model's (7).
const NU: usize = 6;
const NE: usize = 6;
const NQ: usize = 7;

/// One sampled point: the Euler angles, both models' coordinates, the
/// speeds, parameters and inputs.
struct Point {
    angles: [f64; 3],
    euler_q: [f64; NE],
    quat_q: [f64; NQ],
    u: [f64; NU],
    p: [f64; params::LEN],
    i: [f64; inputs::LEN],
}

/// Sampling ranges (low, high) in the kernels' order (the first and last
/// names of each group are checked in [`sample`]): aircraft scale, the CG
/// off o, products of inertia (M positive definite: the central inertia's
/// diagonal dominates), a port, loads and an ejection.
#[rustfmt::skip]
const SPEEDS: [(f64, f64); NU] = [
    // u, v, w (m/s), p, q, r (rad/s)
    (50.0, 250.0), (-30.0, 30.0), (-30.0, 30.0), (-1.5, 1.5), (-1.5, 1.5), (-1.5, 1.5),
];
#[rustfmt::skip]
const PARAMS: [(f64, f64); params::LEN] = [
    // m, xcg, ycg, zcg
    (5e3, 3e4), (-0.5, 0.5), (-0.5, 0.5), (-0.5, 0.5),
    // Ixx, Iyy, Izz, Ixy, Iyz, Ixz
    (3e4, 6e4), (1e5, 3e5), (1e5, 3e5), (-2e3, 2e3), (-2e3, 2e3), (-5e3, 5e3),
    // xe, ye, ze, g
    (-3.0, 3.0), (-3.0, 3.0), (-1.0, 1.0), (9.7, 9.9),
];
#[rustfmt::skip]
const INPUTS: [(f64, f64); inputs::LEN] = [
    // X, Y, Z (N), L, M, N (N m)
    (-1e5, 1e5), (-3e4, 3e4), (-3e5, 3e5), (-1e5, 1e5), (-3e5, 3e5), (-1e5, 1e5),
    // mdot, VRx, VRy, VRz, dm
    (-500.0, 0.0), (-150.0, 150.0), (-20.0, 20.0), (-20.0, 20.0), (-2000.0, -10.0),
];

/// A random point: Euler angles (|θ| < 1.4), position, and the ranges above.
fn sample(rng: &mut TestRng) -> Point {
    assert_eq!(
        (params::M, params::G, inputs::X, inputs::DM),
        (0, 13, 0, 10)
    );
    let angles = [
        rng.uniform(-3.1, 3.1),
        rng.uniform(-1.4, 1.4),
        rng.uniform(-3.1, 3.1),
    ];
    let pos = rng.vec3(-1e3, 1e3);
    let [e0, e1, e2, e3] = attitude::quaternion(angles);
    let [phi, theta, psi] = angles;
    let mut draw = |(lo, hi): (f64, f64)| rng.uniform(lo, hi);
    let (u, p, i) = (
        SPEEDS.map(&mut draw),
        PARAMS.map(&mut draw),
        INPUTS.map(&mut draw),
    );
    Point {
        angles,
        euler_q: [pos[0], pos[1], pos[2], phi, theta, psi],
        quat_q: [pos[0], pos[1], pos[2], e0, e1, e2, e3],
        u,
        p,
        i,
    }
}

/// A rate vector of the Euler model (position rates, Euler rates η̇, then
/// `rest`) in the quaternion model's layout: ė = (∂e/∂η) η̇.
fn quaternion_rates(old: &[f64], jac: &[Quat; 3]) -> Vec<f64> {
    let mut out = old[..3].to_vec();
    out.extend((0..4).map(|i| (0..3).map(|k| jac[k][i] * old[3 + k]).sum::<f64>()));
    out.extend_from_slice(&old[NE..]);
    out
}

/// A row over the quaternion model's state `[x, y, z, e; u]` as a row over
/// the Euler model's `[x, y, z, η; u]`: the attitude columns by the chain
/// rule, ∂f/∂η_k = Σ_j ∂f/∂e_j ∂e_j/∂η_k.
fn euler_columns(row: &[f64; NQ + NU], jac: &[Quat; 3]) -> Vec<f64> {
    let mut out = row[..3].to_vec();
    out.extend((0..3).map(|k| (0..4).map(|j| row[3 + j] * jac[k][j]).sum::<f64>()));
    out.extend_from_slice(&row[NQ..]);
    out
}

/// The frozen `jacobian_state` (Euler rows and columns) with its rows in
/// the quaternion model's layout, for comparison with [`euler_columns`] of
/// the new one: ∂ė_i/∂η_k = Σ_l (∂²e_i/∂η_l∂η_k) η̇_l + Σ_l (∂e_i/∂η_l) ∂η̇_l/∂η_k.
fn frozen_jacobian_in_quaternion_rows(
    old: &[[f64; NE + NU]; NE + NU],
    angles: [f64; 3],
    euler_rates: &[f64],
) -> Vec<Vec<f64>> {
    let jac = attitude::jacobian(angles);
    let columns: Vec<Vec<f64>> = (0..NE + NU)
        .map(|c| {
            let col: Vec<f64> = old.iter().map(|row| row[c]).collect();
            quaternion_rates(&col, &jac)
        })
        .collect();
    let mut rows: Vec<Vec<f64>> = (0..NQ + NU)
        .map(|r| columns.iter().map(|col| col[r]).collect())
        .collect();
    for k in 0..3 {
        for l in 0..3 {
            let mut orders = [0; 3];
            orders[k] += 1;
            orders[l] += 1;
            let second = attitude::derivative(angles, orders);
            for i in 0..4 {
                rows[3 + i][3 + k] += second[i] * euler_rates[l];
            }
        }
    }
    rows
}

/// The largest magnitude among `xs` (NaN propagates).
fn largest<'a>(xs: impl IntoIterator<Item = &'a f64>) -> f64 {
    xs.into_iter().fold(0.0, |m, x| nan_max(m, x.abs()))
}

/// The rows of the Euler model's state rate that row `r` of the quaternion
/// model's is compared with: the same row for a position rate or a speed's,
/// the three Euler-angle rates for an Euler parameter's.
fn old_source_rows(r: usize) -> std::ops::Range<usize> {
    match r {
        0..=2 => r..r + 1,
        3..=6 => 3..6,
        _ => r - 1..r,
    }
}

/// Worst relative error per kernel, in the order first recorded.
#[derive(Default)]
struct Tally(Vec<(&'static str, Worst)>);

impl Tally {
    /// `got` against `want`, each entry relative to the larger of its
    /// magnitude and 1e-3 of the largest of 1, `want`'s entries and `scale`
    /// (the magnitude of the kernels' own entries the compared ones are
    /// combined from).
    fn record(&mut self, name: &'static str, got: &[f64], want: &[f64], scale: f64) {
        assert_eq!(got.len(), want.len(), "{name}: output count");
        let floor = error_floor(want, nan_max(1.0, scale));
        let mut call = Worst::new();
        for (g, w) in got.iter().zip(want) {
            call.record(rel_err(*g, *w, floor));
        }
        record_named(&mut self.0, name, call.value());
    }

    /// A kernel's output (`got`, the quaternion model's) against `want`.
    fn record_output(&mut self, name: &'static str, got: &[f64], want: &[f64]) {
        self.record(name, got, want, largest(got));
    }
}

#[test]
fn quaternion_kernels_equal_the_frozen_euler_ones_through_the_attitude_mapping() {
    let mut rng = TestRng::new(0x5eed_0013);
    let points: Vec<Point> = (0..1000).map(|_| sample(&mut rng)).collect();
    let mut tally = Tally::default();
    for x in &points {
        let jac = attitude::jacobian(x.angles);
        let a = (&x.quat_q, &x.u, &x.p, &[], &x.i);
        let b = (&x.euler_q, &x.u, &x.p, &[], &x.i);
        tally.record_output(
            "mass_matrix",
            &flat(now::mass_matrix(0.0, a.0, a.1, a.2, a.3, a.4)),
            &flat(frozen::mass_matrix(0.0, b.0, b.1, b.2, b.3, b.4)),
        );
        tally.record_output(
            "forcing",
            &now::forcing(0.0, a.0, a.1, a.2, a.3, a.4),
            &frozen::forcing(0.0, b.0, b.1, b.2, b.3, b.4),
        );
        let ok = "regular state, M positive definite";
        tally.record_output(
            "udot",
            &now::udot(0.0, a.0, a.1, a.2, a.3, a.4).expect(ok),
            &frozen::udot(0.0, b.0, b.1, b.2, b.3, b.4).expect(ok),
        );
        tally.record_output(
            "impulse_response",
            &now::impulse_response(0.0, a.0, a.1, a.2, a.3, a.4).expect(ok),
            &frozen::impulse_response(0.0, b.0, b.1, b.2, b.3, b.4).expect(ok),
        );
        tally.record_output(
            "mass_property_rates",
            &now::mass_property_rates(0.0, a.0, a.1, a.2, a.3, a.4),
            &frozen::mass_property_rates(0.0, b.0, b.1, b.2, b.3, b.4),
        );
        let old_qdot = frozen::qdot(0.0, b.0, b.1, b.2, b.3, b.4).expect(ok);
        tally.record_output(
            "qdot",
            &now::qdot(0.0, a.0, a.1, a.2, a.3, a.4),
            &quaternion_rates(&old_qdot, &jac),
        );
        tally.record_output(
            "rhs",
            &now::rhs(0.0, a.0, a.1, a.2, a.3, a.4).expect(ok),
            &quaternion_rates(&frozen::rhs(0.0, b.0, b.1, b.2, b.3, b.4).expect(ok), &jac),
        );
        tally.record_output(
            "rhs_with_mass",
            &now::rhs_with_mass(0.0, a.0, a.1, a.2, a.3, a.4).expect(ok),
            &quaternion_rates(
                &frozen::rhs_with_mass(0.0, b.0, b.1, b.2, b.3, b.4).expect(ok),
                &jac,
            ),
        );
        // the Jacobians row by row: each row's floor also from the rows of
        // both kernels it is combined from (for an Euler parameter's rate,
        // the three Euler-angle rates' rows)
        let new_js = now::jacobian_state(0.0, a.0, a.1, a.2, a.3, a.4).expect(ok);
        let old_js = frozen::jacobian_state(0.0, b.0, b.1, b.2, b.3, b.4).expect(ok);
        let want = frozen_jacobian_in_quaternion_rows(&old_js, x.angles, &old_qdot[3..]);
        for (r, (row, want)) in new_js.iter().zip(&want).enumerate() {
            let old_rows = old_source_rows(r);
            let scale = nan_max(largest(row), largest(old_js[old_rows].iter().flatten()));
            tally.record("jacobian_state", &euler_columns(row, &jac), want, scale);
        }
        let new_ji = now::jacobian_inputs(0.0, a.0, a.1, a.2, a.3, a.4).expect(ok);
        let old_ji = frozen::jacobian_inputs(0.0, b.0, b.1, b.2, b.3, b.4).expect(ok);
        let want_columns: Vec<Vec<f64>> = (0..inputs::LEN)
            .map(|c| {
                let col: Vec<f64> = old_ji.iter().map(|row| row[c]).collect();
                quaternion_rates(&col, &jac)
            })
            .collect();
        for (r, row) in new_ji.iter().enumerate() {
            let want: Vec<f64> = want_columns.iter().map(|col| col[r]).collect();
            let scale = nan_max(
                largest(row),
                largest(old_ji[old_source_rows(r)].iter().flatten()),
            );
            tally.record("jacobian_inputs", row, &want, scale);
        }
    }
    assert_eq!(tally.0.len(), 10, "every kernel compared");
    for (name, worst) in &tally.0 {
        println!(
            "aircraft_ejection {name}: quaternion vs frozen Euler-angle kernels, worst {worst}"
        );
    }
    for (name, worst) in &tally.0 {
        worst.assert_within(1e-12, name);
    }
}

#[test]
fn normalized_q_keeps_the_attitude_and_makes_the_quaternion_unit() {
    let mut rng = TestRng::new(0x5eed_0014);
    let mut worst = Worst::new();
    for (x, k) in (0..200).map(|_| (sample(&mut rng), rng.uniform(0.5, 2.0))) {
        let mut q = x.quat_q;
        for e in &mut q[3..] {
            *e *= k;
        }
        let n = now::normalized_q(0.0, &q, &x.u, &x.p, &[], &x.i);
        for (got, want) in n.iter().zip(&x.quat_q) {
            worst.record(rel_err(*got, *want, 1.0));
        }
        let unit = now::normalized_q(0.0, &x.quat_q, &x.u, &x.p, &[], &x.i);
        for (got, want) in unit.iter().zip(&x.quat_q) {
            worst.record(rel_err(*got, *want, 1.0));
        }
    }
    worst.assert_within(1e-14, "normalized_q");
}
