//! The generated 3-link pendulum on a cart (`kanegen_kernels::nlink_cart_3`)
//! against an independent hand computation: with no push force the total
//! energy (from hand-written positions and velocities of the bobs) is
//! conserved along an RK4 trajectory of the generated right-hand side, and
//! the generated mass matrix equals the hand-derived one, Mᵢⱼ = Σ_{k≥max(i,j)}
//! m l² cos(qᵢ − qⱼ) for the links, with the cart row from ẋ coupling.

use kanegen_compare::nan_max;
use kanegen_kernels::nlink_cart_3::{mass_matrix, params, rhs};
use kanegen_tests::reference::rk4_step;

const N: usize = 3;
const P: [f64; params::LEN] = [2.0, 0.7, 0.9, 9.81]; // m0, m, l, g

fn energy(s: &[f64; 2 * N + 2]) -> f64 {
    let (m0, m, l, g) = (P[0], P[1], P[2], P[3]);
    let (x_dot, mut kin, mut pot) = (s[N + 1], 0.0, 0.0);
    kin += 0.5 * m0 * x_dot * x_dot;
    let (mut vx, mut vy, mut y) = (x_dot, 0.0, 0.0);
    for k in 0..N {
        let (q, u) = (s[1 + k], s[N + 2 + k]);
        // bob k: x = x0 + l Σ sin q, y = −l Σ cos q
        vx += l * q.cos() * u;
        vy += l * q.sin() * u;
        y -= l * q.cos();
        kin += 0.5 * m * (vx * vx + vy * vy);
        pot += m * g * y;
    }
    kin + pot
}

#[test]
fn energy_is_conserved_without_push() {
    let mut s = [0.0f64; 2 * N + 2];
    s[1] = 1.2;
    s[2] = -0.4;
    s[3] = 2.5;
    s[N + 1] = 0.3;
    s[N + 3] = 1.0;
    let e0 = energy(&s);
    let f = |x: &[f64; 2 * N + 2]| -> [f64; 2 * N + 2] {
        let q = [x[0], x[1], x[2], x[3]];
        let u = [x[4], x[5], x[6], x[7]];
        rhs(0.0, &q, &u, &P, &[], &[0.0]).expect("positive definite")
    };
    let dt = 1e-4;
    let mut drift = 0.0f64;
    for _ in 0..100_000 {
        s = rk4_step(f, &s, dt);
        drift = nan_max(drift, (energy(&s) - e0).abs());
    }
    println!("3-link cart: max energy drift {drift:.3e} J over 10 s (E0 = {e0:.6} J)");
    assert!(drift < 1e-8 * e0.abs().max(1.0), "energy drift {drift}");
}

#[test]
fn mass_matrix_matches_hand_derivation() {
    let (m0, m, l) = (P[0], P[1], P[2]);
    let q = [0.3, 0.9, -1.7, 2.2];
    let got = mass_matrix(0.0, &q, &[0.0; 4], &P, &[], &[0.0]);
    let mut want = [[0.0; 4]; 4];
    want[0][0] = m0 + N as f64 * m;
    for i in 0..N {
        let bobs_below = (N - i) as f64;
        want[0][i + 1] = bobs_below * m * l * q[i + 1].cos();
        want[i + 1][0] = want[0][i + 1];
        for j in 0..N {
            let below = (N - i.max(j)) as f64;
            want[i + 1][j + 1] = below * m * l * l * (q[i + 1] - q[j + 1]).cos();
        }
    }
    for i in 0..4 {
        for j in 0..4 {
            assert!(
                (got[i][j] - want[i][j]).abs() < 1e-12,
                "M[{i}][{j}] = {} vs {}",
                got[i][j],
                want[i][j]
            );
        }
    }
}
