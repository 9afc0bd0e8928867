//! The two other forms of `udot` compute what the unrolled symbolic
//! LDLᵀ computes. The looped `udot` (`kanegen::looped`: M and f
//! straight-line, then `real::ldlt_solve`): the n-link carts n = 8…24
//! switched to it (`nlink_cart_<n>_looped`) against the same members
//! switched to the unrolled `udot` (`nlink_cart_<n>_unrolled`), and at
//! n = 32, 48, 64 against M⁻¹ f by `nalgebra`'s LU over kanegen's own M and
//! f (`lu.rs`). The articulated-body recursion
//! (`kanegen::mechanics::recursive`, the own `udot` of every member from
//! `RECURSIVE_FROM` speeds on): at n = 8…24 against the unrolled `udot`,
//! at n = 32, 48, 64 against the looped `udot`, and at every n against the
//! LU. 1000 seeded
//! random states each, to 1e-10 relative through `kanegen-compare`. A
//! singular M is the `NonPositivePivot` error (the looped form at the
//! unrolled kernels' index), and a NaN fails.

use kanegen_compare::{Comparison, Outputs, Space};
use kanegen_peers::kanegen as kg;
use kanegen_peers::real::KernelError;

#[path = "../lu.rs"]
mod lu;
use lu::lu_solve;

/// The sampled space of an n-link cart of `speeds` speeds: q, u, the
/// parameters m0, m, l (g fixed at 9.81) and the input F.
fn space(speeds: usize) -> Space {
    let q = (0..speeds).map(|i| format!("q{i}"));
    let u = (0..speeds).map(|i| format!("u{i}"));
    let names: Vec<String> = q
        .chain(u)
        .chain(["m0", "m", "l", "F"].map(String::from))
        .collect();
    let mut s = Space::new(names);
    for i in 0..speeds {
        s = s
            .range(&format!("q{i}"), -3.0, 3.0)
            .range(&format!("u{i}"), -2.0, 2.0);
    }
    s.range("m0", 0.5, 3.0)
        .range("m", 0.1, 2.0)
        .range("l", 0.2, 1.5)
        .range("F", -5.0, 5.0)
}

fn channels(speeds: usize) -> Vec<String> {
    (0..speeds).map(|i| format!("udot{i}")).collect()
}

type Args<const N: usize> = ([f64; N], [f64; N], [f64; 4], [f64; 1]);

/// A sampled state as the kernels' arguments.
fn args<const N: usize>(x: &[f64]) -> Args<N> {
    let mut q = [0.0; N];
    let mut u = [0.0; N];
    q.copy_from_slice(&x[..N]);
    u.copy_from_slice(&x[N..2 * N]);
    let p = [x[2 * N], x[2 * N + 1], x[2 * N + 2], 9.81];
    (q, u, p, [x[2 * N + 3]])
}

/// `looped` against `reference`, both given the kernels' arguments, at
/// 1000 seeded random states of an n-link cart of `N` speeds, to 1e-10
/// relative.
fn assert_agree<const N: usize, G: Outputs, H: Outputs>(
    seed: u64,
    mut looped: impl FnMut(Args<N>) -> G,
    mut reference: impl FnMut(Args<N>) -> H,
) {
    Comparison::new(space(N), channels(N))
        .seed(seed)
        .samples(1000)
        .run(|x| looped(args::<N>(x)), |x| reference(args::<N>(x)))
        .expect("comparison runs")
        .assert_within(1e-10);
}

macro_rules! looped_equals_unrolled {
    ($test:ident, $looped:ident, $unrolled:ident, $n:literal) => {
        #[test]
        fn $test() {
            assert_agree::<$n, _, _>(
                17,
                |(q, u, p, i)| kg::$looped::udot::<f64>(0.0, &q, &u, &p, &[], &i),
                |(q, u, p, i)| kg::$unrolled::udot::<f64>(0.0, &q, &u, &p, &[], &i),
            );
        }
    };
}

looped_equals_unrolled!(
    looped_equals_unrolled_8,
    nlink_cart_8_looped,
    nlink_cart_8_unrolled,
    9
);
looped_equals_unrolled!(
    looped_equals_unrolled_12,
    nlink_cart_12_looped,
    nlink_cart_12_unrolled,
    13
);
looped_equals_unrolled!(
    looped_equals_unrolled_16,
    nlink_cart_16_looped,
    nlink_cart_16_unrolled,
    17
);
looped_equals_unrolled!(
    looped_equals_unrolled_24,
    nlink_cart_24_looped,
    nlink_cart_24_unrolled,
    25
);

macro_rules! looped_equals_lu {
    ($test:ident, $m:ident, $n:literal) => {
        #[test]
        fn $test() {
            assert_agree::<$n, _, _>(
                18,
                |(q, u, p, i)| kg::$m::udot::<f64>(0.0, &q, &u, &p, &[], &i),
                |(q, u, p, i)| {
                    let m = kg::$m::mass_matrix::<f64>(0.0, &q, &u, &p, &[], &i);
                    let f = kg::$m::forcing::<f64>(0.0, &q, &u, &p, &[], &i);
                    lu_solve(&m, &f).ok_or("M is singular to nalgebra's LU")
                },
            );
        }
    };
}

looped_equals_lu!(looped_equals_lu_32, nlink_cart_32_looped, 33);
looped_equals_lu!(looped_equals_lu_48, nlink_cart_48_looped, 49);
looped_equals_lu!(looped_equals_lu_64, nlink_cart_64_looped, 65);
// the recursion (the own `udot` of every member from
// `kanegen::mechanics::recursive::RECURSIVE_FROM` speeds on) against
// nalgebra's LU
looped_equals_lu!(recursive_equals_lu_8, nlink_cart_8, 9);
looped_equals_lu!(recursive_equals_lu_12, nlink_cart_12, 13);
looped_equals_lu!(recursive_equals_lu_16, nlink_cart_16, 17);
looped_equals_lu!(recursive_equals_lu_24, nlink_cart_24, 25);
looped_equals_lu!(recursive_equals_lu_32, nlink_cart_32, 33);
looped_equals_lu!(recursive_equals_lu_48, nlink_cart_48, 49);
looped_equals_lu!(recursive_equals_lu_64, nlink_cart_64, 65);
// and against the unrolled LDLᵀ (n ≤ 24) or the looped solve of the same
// member
looped_equals_unrolled!(
    recursive_equals_unrolled_8,
    nlink_cart_8,
    nlink_cart_8_unrolled,
    9
);
looped_equals_unrolled!(
    recursive_equals_unrolled_12,
    nlink_cart_12,
    nlink_cart_12_unrolled,
    13
);
looped_equals_unrolled!(
    recursive_equals_unrolled_16,
    nlink_cart_16,
    nlink_cart_16_unrolled,
    17
);
looped_equals_unrolled!(
    recursive_equals_unrolled_24,
    nlink_cart_24,
    nlink_cart_24_unrolled,
    25
);
looped_equals_unrolled!(
    recursive_equals_looped_32,
    nlink_cart_32,
    nlink_cart_32_looped,
    33
);
looped_equals_unrolled!(
    recursive_equals_looped_48,
    nlink_cart_48,
    nlink_cart_48_looped,
    49
);
looped_equals_unrolled!(
    recursive_equals_looped_64,
    nlink_cart_64,
    nlink_cart_64_looped,
    65
);

/// The error of kernel module `$m`'s `udot` over `$t` at `(q, u, p)` (input
/// F = 1, no specified functions).
macro_rules! udot_err {
    ($m:ident::<$t:ty>($q:expr, $u:expr, $p:expr)) => {
        kg::$m::udot::<$t>(0.0, $q, $u, $p, &[], &[1.0]).err()
    };
}

#[test]
fn a_singular_mass_matrix_is_the_unrolled_pivot_error() {
    // bobs without mass: M is singular from the first link on (pivot 1)
    let (q, u) = ([0.3; 9], [0.1; 9]);
    let p = [2.0, 0.0, 0.4, 9.81];
    let want = Some(KernelError::NonPositivePivot { index: 1 });
    assert_eq!(udot_err!(nlink_cart_8_unrolled::<f64>(&q, &u, &p)), want);
    assert_eq!(udot_err!(nlink_cart_8_looped::<f64>(&q, &u, &p)), want);
    // (the recursion, n = 8's own `udot`: the massless tip, speed 8)
    assert_eq!(
        udot_err!(nlink_cart_8::<f64>(&q, &u, &p)),
        Some(KernelError::NonPositivePivot { index: 8 })
    );
    let (q, u) = ([0.3; 65], [0.1; 65]);
    assert_eq!(udot_err!(nlink_cart_64_looped::<f64>(&q, &u, &p)), want);
    // the recursion runs from the tip towards the root and reports the
    // first pivot it finds failing: the massless tip's D = 0 (speed 64)
    let tip = Some(KernelError::NonPositivePivot { index: 64 });
    assert_eq!(udot_err!(nlink_cart_64::<f64>(&q, &u, &p)), tip);
    // and in f32
    let (qf, uf, pf) = ([0.3f32; 65], [0.1f32; 65], [2.0f32, 0.0, 0.4, 9.81]);
    assert_eq!(udot_err!(nlink_cart_64_looped::<f32>(&qf, &uf, &pf)), want);
    assert_eq!(udot_err!(nlink_cart_64::<f32>(&qf, &uf, &pf)), tip);
    // no cart mass either: the looped LDLᵀ's pivot 0; the recursion still
    // meets the massless tip first
    let p = [0.0, 0.0, 0.4, 9.81];
    assert_eq!(
        udot_err!(nlink_cart_64_looped::<f64>(&q, &u, &p)),
        Some(KernelError::NonPositivePivot { index: 0 })
    );
    assert_eq!(udot_err!(nlink_cart_64::<f64>(&q, &u, &p)), tip);
    // two links folded onto each other are not singular (point masses at
    // distinct joints): the kernel returns Ok there
    let mut q = [0.0; 65];
    q[2] = q[1];
    for udot in [
        kg::nlink_cart_64::udot::<f64>,
        kg::nlink_cart_64_looped::udot::<f64>,
    ] {
        assert!(udot(0.0, &q, &u, &[2.0, 0.5, 0.4, 9.81], &[], &[1.0]).is_ok());
    }
}

#[test]
fn a_nan_state_fails_the_pivot_guard() {
    let mut q = [0.3; 33];
    q[5] = f64::NAN;
    let p = [2.0, 0.5, 0.4, 9.81];
    let got = kg::nlink_cart_32_looped::udot::<f64>(0.0, &q, &[0.1; 33], &p, &[], &[1.0]);
    // row 5 of M (cos(q₅ − qⱼ)) is NaN: pivots 0…4 pass, pivot 5 fails
    assert_eq!(got.err(), Some(KernelError::NonPositivePivot { index: 5 }));
    // the recursion, from the tip towards the root: joint 5's D is the
    // first NaN it meets (and every D nearer the root is NaN too)
    let got = kg::nlink_cart_32::udot::<f64>(0.0, &q, &[0.1; 33], &p, &[], &[1.0]);
    assert_eq!(got.err(), Some(KernelError::NonPositivePivot { index: 5 }));
}
