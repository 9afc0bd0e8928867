//! The generated linearisation kernels (`jacobian_state`, `jacobian_inputs`)
//! against central differences of the generated `rhs`, at random states:
//! the free rigid body (12 states, 6 inputs) and the rolling disc (8 states,
//! constraints eliminated).

use kanegen_compare::{rel_err, Worst};
use kanegen_kernels::{rigid_body, rolling_disc};
use kanegen_tests::reference::TestRng;
use kanegen_tests::{assert_worst, split_state as split};

/// Central differences of `f` at `x` (step scaled by each component).
fn numeric_jacobian<const N: usize, const M: usize>(
    f: impl Fn(&[f64; N]) -> [f64; M],
    x: &[f64; N],
) -> [[f64; N]; M] {
    let mut j = [[0.0; N]; M];
    for c in 0..N {
        let h = 1e-6 * x[c].abs().max(1.0);
        let (mut xp, mut xm) = (*x, *x);
        xp[c] += h;
        xm[c] -= h;
        let (fp, fm) = (f(&xp), f(&xm));
        for r in 0..M {
            j[r][c] = (fp[r] - fm[r]) / (2.0 * h);
        }
    }
    j
}

fn worst_difference<const N: usize, const M: usize>(
    got: &[[f64; N]; M],
    want: &[[f64; N]; M],
) -> Worst {
    let mut worst = Worst::new();
    for r in 0..M {
        for c in 0..N {
            worst.record(rel_err(got[r][c], want[r][c], 1.0));
        }
    }
    worst
}

/// The rolling disc's state as its `q` (5) and `u` (3).
fn disc_split(s: &[f64; 8]) -> ([f64; 5], [f64; 3]) {
    ([s[0], s[1], s[2], s[3], s[4]], [s[5], s[6], s[7]])
}

#[test]
fn rigid_body_jacobians_match_central_differences() {
    // m, Ixx, Iyy, Izz, Ixy, Iyz, Ixz, g
    let p = [3.0, 1.2, 2.3, 2.9, 0.1, -0.2, 0.15, 9.81];
    let mut rng = TestRng::new(0x5eed_1ac0);
    let (mut worst_state, mut worst_input) = (Worst::new(), Worst::new());
    for _ in 0..50 {
        let x: [f64; 12] = rng.array_narrowed(2.0, 4, 1.2); // θ off ±π/2
        let inputs: [f64; 6] = std::array::from_fn(|_| rng.uniform(-5.0, 5.0));
        let (q, u) = split(&x);
        let f_state = |x: &[f64; 12]| {
            let (q, u) = split(x);
            rigid_body::rhs(0.0, &q, &u, &p, &[], &inputs).expect("positive definite")
        };
        let f_input =
            |i: &[f64; 6]| rigid_body::rhs(0.0, &q, &u, &p, &[], i).expect("positive definite");
        let js =
            rigid_body::jacobian_state(0.0, &q, &u, &p, &[], &inputs).expect("positive definite");
        let ji =
            rigid_body::jacobian_inputs(0.0, &q, &u, &p, &[], &inputs).expect("positive definite");
        worst_state.merge(worst_difference(&js, &numeric_jacobian(f_state, &x)));
        worst_input.merge(worst_difference(&ji, &numeric_jacobian(f_input, &inputs)));
    }
    // against central differences
    assert_worst!("rigid body"; "jacobian_state" => worst_state < 1e-6, "jacobian_inputs" => worst_input < 1e-6);
}

#[test]
fn rolling_disc_state_jacobian_matches_central_differences() {
    let p = [1.3, 0.4, 9.81]; // m, R, g
    let f = |s: &[f64; 8]| {
        let (q, u) = disc_split(s);
        rolling_disc::rhs(0.0, &q, &u, &p, &[], &[]).expect("positive definite")
    };
    let mut rng = TestRng::new(0x1ac0_b1a5);
    let mut worst = Worst::new();
    for _ in 0..50 {
        let s: [f64; 8] = rng.array_narrowed(2.0, 1, 1.0);
        let (q, u) = disc_split(&s);
        let got =
            rolling_disc::jacobian_state(0.0, &q, &u, &p, &[], &[]).expect("positive definite");
        worst.merge(worst_difference(&got, &numeric_jacobian(f, &s)));
    }
    let worst = worst.value();
    println!("rolling disc: jacobian_state worst {worst:.3e} (vs central differences)");
    assert!(worst < 1e-6, "worst {worst}");
}
