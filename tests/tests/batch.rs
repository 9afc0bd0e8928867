//! Batched kernels (feature `batch`, issue 17) against the scalar kernels,
//! lane by lane: 1000 seeded random states per model and lane type, every
//! lane's values compared through kanegen-compare's `rel_err` and `Worst`
//! (NaN counts as a failure), every lane's error required to be the scalar
//! kernel's error for that state; and batches with one singular lane.
//!
//! Tolerances: `Pack` (every operation the scalar one) must agree bit for
//! bit. `wide`'s f64 vectors agree to 1e-12 relative: arithmetic, division
//! and `sqrt` are the IEEE operations, only `sin`/`cos`/`tan` are `wide`'s
//! polynomials (within a few ulps of `libm`; the helicopter, ill-conditioned
//! at random parameters, gets [`HELICOPTER_F64_TOL`]). `wide`'s f32 vectors against
//! the f32 scalar kernels: the same few-ulp differences in f32, amplified
//! by the f32 LDLᵀ, bounded here by [`F32_TOL`]. Every relative error has its
//! floor at the largest magnitude of the state's result (near-cancelling
//! entries carry the result's rounding, not their own).

use kanegen_compare::{nan_max, rel_err, Space, Worst};
use kanegen_kernels::batch::wide::{f32x4, f32x8, f64x4, f64x8};
use kanegen_kernels::batch::{self, gather, Batch, Lanes, Pack};
use kanegen_kernels::{KernelError, Real};

const STATES: usize = 1000;
/// f64 lanes (wide): relative agreement with the scalar f64 kernels.
const F64_TOL: f64 = 1e-12;
/// f32 lanes (wide): agreement with the scalar f32 kernels, relative to
/// the largest entry of the state's result.
const F32_TOL: f64 = 1e-5;
/// The helicopter at random parameters (42 of them, none near Chen's
/// aircraft): its M is far worse conditioned than the other models', and
/// the few-ulp differences of the trigonometry grow accordingly (measured
/// 2.0e-12 in f64, 1.4e-4 in f32 over these states).
const HELICOPTER_F64_TOL: f64 = 1e-11;
/// See [`HELICOPTER_F64_TOL`].
const HELICOPTER_F32_TOL: f64 = 1e-3;

/// A scalar of the kernels, as f64 for the comparison.
trait Scalar: Real + core::fmt::Debug {
    fn f64(self) -> f64;
}
impl Scalar for f64 {
    fn f64(self) -> f64 {
        self
    }
}
impl Scalar for f32 {
    fn f64(self) -> f64 {
        f64::from(self)
    }
}

/// What one comparison found.
struct Outcome {
    /// worst relative error over every entry of every Ok lane
    worst: Worst<usize>,
    /// lanes whose bits all equal the scalar kernel's
    exact: bool,
    ok: usize,
    failed: usize,
}

impl Outcome {
    /// At least half the states regular (the comparison is not vacuous).
    #[track_caller]
    fn assert_mostly_regular(&self, what: &str) {
        assert!(
            self.ok >= STATES / 2,
            "{}: only {} regular states",
            what,
            self.ok
        );
    }

    /// Printed, mostly regular, and every Ok lane within `tol` relative.
    #[track_caller]
    fn assert_close(&self, what: &str, tol: f64) {
        eprintln!(
            "{}: worst {:e} over {} regular, {} singular lanes, exact {}",
            what,
            self.worst.value(),
            self.ok,
            self.failed,
            self.exact
        );
        self.assert_mostly_regular(what);
        self.worst.assert_within(tol, what);
    }

    /// Every Ok lane bit for bit the scalar kernel's.
    #[track_caller]
    fn assert_exact(&self, what: &str) {
        assert!(
            self.exact,
            "{}: Pack differs from the scalar kernel ({})",
            what, self.worst
        );
    }
}

/// The sampled state: q, u, params, specified, inputs ranges (params
/// positive: masses, inertias, lengths).
fn space(
    (nq, nu, np, ns, ni): (usize, usize, usize, usize, usize),
    overrides: &[(&str, f64, f64)],
) -> Space {
    let mut names = Vec::new();
    for (g, n) in [("q", nq), ("u", nu), ("p", np), ("s", ns), ("i", ni)] {
        names.extend((0..n).map(|k| format!("{g}{k}")));
    }
    let mut s = Space::new(names.clone());
    for name in &names {
        let (lo, hi) = match name.as_bytes()[0] {
            b'q' | b'u' | b'i' => (-1.0, 1.0),
            b'p' => (0.5, 2.0),
            _ => (-0.3, 0.3),
        };
        s = s.range(name, lo, hi);
    }
    for &(name, lo, hi) in overrides {
        s = s.range(name, lo, hi);
    }
    s
}

fn take<S: Scalar, const N: usize>(x: &mut impl Iterator<Item = f64>) -> [S; N] {
    core::array::from_fn(|_| S::lit(x.next().expect("sampled")))
}

/// `STATES` states, `L` per batched call, against the scalar kernel on each.
#[allow(clippy::type_complexity)]
fn compare<
    V: Lanes<L>,
    const L: usize,
    const NQ: usize,
    const NU: usize,
    const NP: usize,
    const NS: usize,
    const NI: usize,
    const NO: usize,
>(
    seed: u64,
    scalar: impl Fn(
        V::Scalar,
        &[V::Scalar; NQ],
        &[V::Scalar; NU],
        &[V::Scalar; NP],
        &[V::Scalar; NS],
        &[V::Scalar; NI],
    ) -> Result<[V::Scalar; NO], KernelError>,
    batched: impl Fn(V, &[V; NQ], &[V; NU], &[V; NP], &[V; NS], &[V; NI]) -> Batch<[V; NO], L>,
    overrides: &[(&str, f64, f64)],
) -> Outcome
where
    V::Scalar: Scalar,
{
    let mut sample = space((NQ, NU, NP, NS, NI), overrides)
        .sampler(seed)
        .expect("space");
    let mut out = Outcome {
        worst: Worst::located(),
        exact: true,
        ok: 0,
        failed: 0,
    };
    let zero = V::Scalar::lit(0.0);
    for call in 0..STATES / L {
        let mut qs = [[zero; NQ]; L];
        let mut us = [[zero; NU]; L];
        let mut ps = [[zero; NP]; L];
        let mut ss = [[zero; NS]; L];
        let mut is = [[zero; NI]; L];
        for lane in 0..L {
            let mut x = sample().into_iter();
            qs[lane] = take(&mut x);
            us[lane] = take(&mut x);
            ps[lane] = take(&mut x);
            ss[lane] = take(&mut x);
            is[lane] = take(&mut x);
        }
        let got = batched(
            V::splat(zero),
            &gather(&qs),
            &gather(&us),
            &gather(&ps),
            &gather(&ss),
            &gather(&is),
        )
        .results();
        for lane in 0..L {
            let want = scalar(zero, &qs[lane], &us[lane], &ps[lane], &ss[lane], &is[lane]);
            let state = call * L + lane;
            match (&got[lane], &want) {
                (Ok(g), Ok(w)) => {
                    out.ok += 1;
                    let floor = w.iter().fold(0.0, |m, x| nan_max(m, x.f64().abs()));
                    for (a, b) in g.iter().zip(w) {
                        out.worst.record_at(rel_err(a.f64(), b.f64(), floor), state);
                        out.exact &= a.f64().to_bits() == b.f64().to_bits();
                    }
                }
                (Err(g), Err(w)) => {
                    assert_eq!(
                        g, w,
                        "state {state}: the lane's error is the scalar kernel's"
                    );
                    out.failed += 1;
                }
                (g, w) => panic!("state {state}: batched {g:?}, scalar {w:?}"),
            }
        }
    }
    out
}

/// No range but the defaults.
const NONE: &[(&str, f64, f64)] = &[];
/// The rigid body's products of inertia small beside its moments (a
/// positive definite inertia).
const RIGID_BODY: &[(&str, f64, f64)] = &[("p4", -0.1, 0.1), ("p5", -0.1, 0.1), ("p6", -0.1, 0.1)];

/// The combat aircraft: inertia about the reference point o with the CG
/// and the products of inertia small (M positive definite).
const AIRCRAFT: &[(&str, f64, f64)] = &[
    ("p1", -0.1, 0.1),
    ("p2", -0.1, 0.1),
    ("p3", -0.1, 0.1),
    ("p7", -0.1, 0.1),
    ("p8", -0.1, 0.1),
    ("p9", -0.1, 0.1),
];

/// A 4-argument kernel `(q, u, params, inputs)` in the 6-argument form.
macro_rules! four {
    ($m:ident, $k:ident, $s:ty, $v:ty, $l:literal) => {
        (
            four!(@six $m, $s, kanegen_kernels::$m::$k),
            four!(@six $m, $v, batch::$m::$k::<$v, $l>),
        )
    };
    // kernel `$f` of model `$m` over `$x` behind the 6-argument signature
    (@six $m:ident, $x:ty, $($f:tt)+) => {
        |_t: $x,
         q: &[$x; kanegen_kernels::$m::q::LEN],
         u: &[$x; kanegen_kernels::$m::u::LEN],
         p: &[$x; kanegen_kernels::$m::params::LEN],
         _s: &[$x; 0],
         i: &[$x; kanegen_kernels::$m::inputs::LEN]| $($f)+(q, u, p, i)
    };
}

/// Every model's fallible `udot` and `rhs` through `$check!($args name,
/// scalar fn, batched fn, ranges)`, for lane type `$v` of `$l` lanes over `$s`.
macro_rules! every_model {
    ($check:ident $args:tt, $s:ty, $v:ty, $l:literal) => {
        $check!(
            $args "mga udot",
            kanegen_kernels::mga::udot::<$s>,
            batch::mga::udot::<$v, $l>,
            NONE
        );
        $check!(
            $args "mga rhs",
            kanegen_kernels::mga::rhs::<$s>,
            batch::mga::rhs::<$v, $l>,
            NONE
        );
        $check!(
            $args "mga_symmetric udot",
            kanegen_kernels::mga_symmetric::udot::<$s>,
            batch::mga_symmetric::udot::<$v, $l>,
            NONE
        );
        $check!(
            $args "nlink_cart_3 udot",
            kanegen_kernels::nlink_cart_3::udot::<$s>,
            batch::nlink_cart_3::udot::<$v, $l>,
            NONE
        );
        $check!(
            $args "rigid_body udot",
            kanegen_kernels::rigid_body::udot::<$s>,
            batch::rigid_body::udot::<$v, $l>,
            RIGID_BODY
        );
        $check!(
            $args "rigid_body rhs",
            kanegen_kernels::rigid_body::rhs::<$s>,
            batch::rigid_body::rhs::<$v, $l>,
            RIGID_BODY
        );
        $check!(
            $args "aircraft_ejection udot",
            kanegen_kernels::aircraft_ejection::udot::<$s>,
            batch::aircraft_ejection::udot::<$v, $l>,
            AIRCRAFT
        );
        $check!(
            $args "cartesian_pendulum udot",
            kanegen_kernels::cartesian_pendulum::udot::<$s>,
            batch::cartesian_pendulum::udot::<$v, $l>,
            NONE
        );
        $check!(
            $args "collar_pendulum udot",
            kanegen_kernels::collar_pendulum::udot::<$s>,
            batch::collar_pendulum::udot::<$v, $l>,
            NONE
        );
        $check!(
            $args "rolling_disc udot",
            kanegen_kernels::rolling_disc::udot::<$s>,
            batch::rolling_disc::udot::<$v, $l>,
            NONE
        );
        let (scalar, batched) = four!(helicopter, udot, $s, $v, $l);
        $check!($args "helicopter udot", scalar, batched, NONE, loose);
    };
}

/// One model's lanes within a tolerance of the scalar kernel (most states
/// regular): `(seed, tolerance, the helicopter's tolerance)`.
macro_rules! close {
    (($seed:expr, $tol:expr, $loose_tol:expr) $what:expr, $scalar:expr, $batched:expr, $over:expr, loose) => {
        compare($seed, $scalar, $batched, $over).assert_close($what, $loose_tol)
    };
    (($seed:expr, $tol:expr, $loose_tol:expr) $what:expr, $scalar:expr, $batched:expr, $over:expr) => {
        compare($seed, $scalar, $batched, $over).assert_close($what, $tol)
    };
}

/// One model's lanes bit for bit the scalar kernel's (most states regular):
/// `(seed)`.
macro_rules! exact {
    (($seed:expr) $what:expr, $scalar:expr, $batched:expr, $over:expr $(, $loose:ident)?) => {{
        let o = compare($seed, $scalar, $batched, $over);
        o.assert_exact($what);
        o.assert_mostly_regular($what);
    }};
}

/// The f64 lanes: `wide`'s within [`F64_TOL`] relative, `Pack` bit for bit;
/// most states regular (the comparison is not vacuous).
#[test]
fn f64_lanes_agree_with_the_scalar_kernels() {
    every_model!(close(7, F64_TOL, HELICOPTER_F64_TOL), f64, f64x4, 4);
    every_model!(close(7, F64_TOL, HELICOPTER_F64_TOL), f64, f64x8, 8);
    every_model!(exact(7), f64, Pack<f64, 4>, 4);
}

/// The f32 lanes: `wide`'s within [`F32_TOL`] of the f32 scalar kernels,
/// `Pack` bit for bit.
#[test]
fn f32_lanes_agree_with_the_scalar_kernels() {
    every_model!(close(11, F32_TOL, HELICOPTER_F32_TOL), f32, f32x8, 8);
    every_model!(close(11, F32_TOL, HELICOPTER_F32_TOL), f32, f32x4, 4);
    every_model!(exact(11), f32, Pack<f32, 8>, 8);
}

/// `(q, u, params, specified, inputs)` of the MGA.
type MgaArgs = ([f64; 6], [f64; 6], [f64; 9], [f64; 12], [f64; 6]);

/// A regular MGA state (gliding fast, small angles, wings partly out).
fn mga_args() -> MgaArgs {
    let q = [0.0, 0.0, -3.0e4, 0.05, 0.02, -0.01];
    let u = [1800.0, 5.0, 60.0, 0.01, 0.02, -0.01];
    let p = [800.0, 50.0, 120.0, 900.0, 950.0, 2.0, 3.0, 1.5, 9.81];
    let s = [
        0.2, 0.01, 0.0, 0.3, -0.02, 0.0, 0.2, 0.01, 0.0, 0.3, -0.02, 0.0,
    ];
    let i = [4.0e3, 2.0e4, 100.0, 50.0, -200.0, 30.0];
    (q, u, p, s, i)
}

/// The batched MGA `udot` over four `V` lanes at t = 0: lane k's speeds
/// `us[k]`, parameters `ps[k]`, the other arguments shared.
fn mga_udot_lanes<V: Lanes<4, Scalar = f64>>(
    q: [f64; 6],
    us: &[[f64; 6]; 4],
    ps: &[[f64; 9]; 4],
    s: [f64; 12],
    i: [f64; 6],
) -> Batch<[V; 6], 4> {
    batch::mga::udot::<V, 4>(
        V::splat(0.0),
        &gather(&[q; 4]),
        &gather(us),
        &gather(ps),
        &gather(&[s; 4]),
        &gather(&[i; 4]),
    )
}

/// One lane with a negative total mass fails its first pivot; the other
/// three lanes are the scalar kernel's values, and the failed lane's error
/// is the scalar kernel's.
#[test]
fn a_singular_lane_reports_its_error_and_the_others_their_values() {
    let (q, u, p, s, i) = mga_args();
    let mut ps = [p; 4];
    ps[2][0] = -1.0e4; // M_F + 4 M_W < 0
    let mut us = [u; 4];
    us[1][0] = 1500.0;
    us[3][0] = 2100.0;
    let scalar: Vec<_> = (0..4)
        .map(|k| kanegen_kernels::mga::udot(0.0, &q, &us[k], &ps[k], &s, &i))
        .collect();
    assert_eq!(scalar[2], Err(KernelError::NonPositivePivot { index: 0 }));
    let b = mga_udot_lanes::<f64x4>(q, &us, &ps, s, i);
    assert!(!b.all_ok());
    assert_eq!(
        b.errors,
        [
            None,
            None,
            Some(KernelError::NonPositivePivot { index: 0 }),
            None
        ]
    );
    let got = b.results();
    let mut worst = Worst::located();
    for k in [0, 1, 3] {
        let (g, w) = (got[k].expect("regular lane"), scalar[k].expect("regular"));
        for (a, b) in g.iter().zip(&w) {
            worst.record_at(rel_err(*a, *b, f64::MIN_POSITIVE), k);
        }
    }
    worst.assert_within(F64_TOL, "regular lanes beside a singular one");
    assert_eq!(got[2], scalar[2]);
    // a NaN lane fails its first guard too, like the scalar kernel
    ps[2] = p;
    ps[0][1] = f64::NAN; // M_W: the first pivot is NaN
    let b = mga_udot_lanes::<Pack<f64, 4>>(q, &us, &ps, s, i);
    for (k, r) in b.results().iter().enumerate() {
        assert_eq!(
            *r,
            kanegen_kernels::mga::udot(0.0, &q, &us[k], &ps[k], &s, &i),
            "lane {k}"
        );
    }
}

/// A composite's lane error is its first failing part's: the rigid body's
/// `rhs` at gimbal lock (θ = π/2) fails in `qdot` for that lane only, and
/// its `udot` (no division by cos θ) still succeeds there.
#[test]
fn a_composite_reports_the_first_failing_part_per_lane() {
    let p = [1.0, 1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 9.81];
    let u = [1.0, 0.5, -0.3, 0.2, 0.1, 0.3];
    let qs: [[f64; 6]; 8] = core::array::from_fn(|k| {
        let theta = if k == 5 {
            core::f64::consts::FRAC_PI_2
        } else {
            0.1 * k as f64
        };
        [0.0, 0.0, 0.0, 0.3, theta, 0.2]
    });
    let (t, q, u8, p8, i8) = (
        f64x8::splat(0.0),
        gather(&qs),
        gather(&[u; 8]),
        gather(&[p; 8]),
        gather(&[[0.0; 6]; 8]),
    );
    let rhs = batch::rigid_body::rhs::<f64x8, 8>(t, &q, &u8, &p8, &[], &i8);
    let udot = batch::rigid_body::udot::<f64x8, 8>(t, &q, &u8, &p8, &[], &i8);
    let (rhs, udot) = (rhs.results(), udot.results());
    for k in 0..8 {
        let scalar = kanegen_kernels::rigid_body::rhs(0.0, &qs[k], &u, &p, &[], &[0.0; 6]);
        assert_eq!(scalar.is_err(), k == 5, "lane {k}: {scalar:?}");
        match (&rhs[k], &scalar) {
            (Err(g), Err(w)) => assert_eq!(g, w),
            (Ok(g), Ok(w)) => {
                let mut worst = Worst::new();
                for (a, b) in g.iter().zip(w) {
                    worst.record(rel_err(*a, *b, f64::MIN_POSITIVE));
                }
                worst.assert_within(F64_TOL, "rigid_body rhs");
            }
            (g, w) => panic!("lane {k}: batched {g:?}, scalar {w:?}"),
        }
        assert!(udot[k].is_ok(), "lane {k}: udot is regular at gimbal lock");
    }
    assert_eq!(rhs[5], Err(KernelError::SingularConfiguration { index: 0 }));
}

/// Lanes in, lanes out: `gather` and `scatter` are inverse, lane i is
/// state i (the bit order `Lanes::positive` and the guards rely on).
#[test]
fn lanes_are_states_in_order() {
    let states: [[f64; 3]; 4] = [
        [1.0, -2.0, 0.0],
        [2.0, 3.0, -1.0],
        [-3.0, 4.0, 5.0],
        [4.0, 0.0, 6.0],
    ];
    let lanes: [f64x4; 3] = gather(&states);
    assert_eq!(batch::scatter(&lanes), states);
    assert_eq!(lanes[0].to_lanes(), [1.0, 2.0, -3.0, 4.0]);
    assert_eq!(<f64x4 as Lanes<4>>::positive(lanes[0]), 0b1011);
    assert_eq!(
        <Pack<f64, 4> as Lanes<4>>::positive(Pack([1.0, 2.0, -3.0, 4.0])),
        0b1011
    );
    let f: [f32x8; 1] = gather(&core::array::from_fn(|k| [k as f32 - 3.5]));
    assert_eq!(<f32x8 as Lanes<8>>::positive(f[0]), 0b1111_0000);
    assert_eq!(<f64x4 as Lanes<4>>::positive(f64x4::splat(f64::NAN)), 0);
}
