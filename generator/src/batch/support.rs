//! The text of the batched kernels' support module, `generated/src/batch.rs`
//! (feature `batch` of the kernels crate): the [`Lanes`]-style trait the
//! batched kernels are generic over, its implementations (the `wide` SIMD
//! vectors and the portable `Pack`), the per-lane guard record and the
//! `Batch` result. Kept here as text, like [`crate::support`], so that
//! everything under `generated/src` is generator output; the model list is
//! appended by [`super::root_rs`].
//!
//! [`Lanes`]: the trait in the emitted text

/// Contents of `generated/src/batch.rs` (after the header, before the
/// model modules).
pub const BATCH_RS: &str = r#"//! Batched kernels (feature `batch`): each model's kernels evaluated on `L`
//! states at once, one state per lane of a SIMD vector, for dispersion
//! campaigns and trim searches. The scalar kernels are untouched (firmware
//! keeps them); the batched ones are the same emitted bodies, generic over
//! [`Lanes`] instead of [`Real`], with every guard recording a per-lane
//! failure instead of returning early.
//!
//! `batch::<model>::<kernel>::<V, L>` takes the scalar kernel's arguments
//! with each value a lane vector `V` (structure of arrays: `q: &[V; n]`,
//! lane i of every entry is state i). An infallible kernel returns its
//! values as lane vectors; a fallible one returns a [`Batch`]: the values
//! and, per lane, the error the scalar kernel gives for that lane's state
//! (the first guard that fails, in the scalar kernel's order), so one
//! singular state costs only its own lane. [`Batch::results`] turns it into
//! `[Result<[S; n], KernelError>; L]`.
//!
//! Lane types: `wide::f64x4`, `f64x8`, `f32x4`, `f32x8` (SIMD where the
//! target has it; arithmetic, `sqrt` and division per lane exactly as the
//! scalar kernel, `sin`/`cos`/`tan`/`atan`/`atan2`/`exp`/`ln` by `wide`'s
//! polynomials, a few ulps from `libm`), and [`Pack`] (`[T; L]` for any
//! [`Real`], every operation the scalar one: bit for bit the scalar
//! kernel's results, arithmetic left to the compiler's vectoriser).
//! No heap, no panic, `no_std`.

use crate::real::{KernelError, Real};
use core::ops::{Add, Div, Mul, Neg, Sub};

/// The SIMD crate of the lane types (`wide::f64x4`, …), re-exported so that
/// callers name the same version.
pub use wide;

/// [`Lanes`] methods that are one scalar constant in every lane:
/// `name: Trait;` is `Self::splat(<Self::Scalar as Trait>::name())`.
macro_rules! splat_constants {
    ($($(#[$attr:meta])* $name:ident: $tr:path;)*) => {$(
        $(#[$attr])*
        fn $name() -> Self {
            Self::splat(<Self::Scalar as $tr>::$name())
        }
    )*};
}

/// [`Lanes`] math functions that default to the scalar function on each
/// lane: `name(self) = f;` maps `f` over the lanes, `name(self, x) = f;`
/// zips the lanes of `self` and `x` through it.
macro_rules! per_lane {
    () => {};
    ($(#[$attr:meta])* $name:ident(self) = $f:path; $($rest:tt)*) => {
        $(#[$attr])*
        fn $name(self) -> Self {
            self.map($f)
        }
        per_lane!($($rest)*);
    };
    ($(#[$attr:meta])* $name:ident(self, $x:ident) = $f:path; $($rest:tt)*) => {
        $(#[$attr])*
        fn $name(self, $x: Self) -> Self {
            self.zip_map($x, $f)
        }
        per_lane!($($rest)*);
    };
}

/// A vector of `L` scalars that batched kernels compute in, lane by lane.
///
/// Arithmetic is per lane; the math functions default to the scalar
/// [`Real`] function on each lane, and SIMD types override them.
pub trait Lanes<const L: usize>:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + 'static
{
    /// The scalar of one lane.
    type Scalar: Real;

    /// The vector of these lanes (lane i = `x[i]`).
    fn from_lanes(x: [Self::Scalar; L]) -> Self;

    /// The lanes (lane i = element i).
    fn to_lanes(self) -> [Self::Scalar; L];

    /// Every lane `x`.
    fn splat(x: Self::Scalar) -> Self;

    /// Bit i set iff lane i is strictly positive (clear for NaN): the
    /// guard test of every lane.
    fn positive(x: Self) -> u32 {
        let mut bits = 0u32;
        for (i, v) in x.to_lanes().into_iter().enumerate() {
            if Real::positive(v) {
                bits |= 1u32.checked_shl(i as u32).unwrap_or(0);
            }
        }
        bits
    }

    /// Every lane `map` of the lane.
    fn map(self, f: impl Fn(Self::Scalar) -> Self::Scalar) -> Self {
        Self::from_lanes(self.to_lanes().map(f))
    }

    /// Every lane `f` of the two lanes.
    fn zip_map(self, x: Self, f: impl Fn(Self::Scalar, Self::Scalar) -> Self::Scalar) -> Self {
        let mut out = self.to_lanes();
        for (a, b) in out.iter_mut().zip(x.to_lanes()) {
            *a = f(*a, b);
        }
        Self::from_lanes(out)
    }

    /// A literal constant, rounded to the lanes' precision.
    fn lit(x: f64) -> Self {
        Self::splat(<Self::Scalar as Real>::lit(x))
    }

    splat_constants! {
        /// [`Real::pivot_tolerance`] in every lane.
        pivot_tolerance: Real;
        /// [`Real::singular_tolerance`] in every lane.
        singular_tolerance: Real;
        /// π in every lane.
        #[allow(non_snake_case)]
        PI: num_traits::FloatConst;
        /// NaN in every lane.
        nan: num_traits::Float;
        /// +∞ in every lane.
        infinity: num_traits::Float;
        /// −∞ in every lane.
        neg_infinity: num_traits::Float;
    }

    per_lane! {
        /// Square root per lane.
        sqrt(self) = num_traits::Float::sqrt;
        /// Sine per lane.
        sin(self) = num_traits::Float::sin;
        /// Cosine per lane.
        cos(self) = num_traits::Float::cos;
        /// Tangent per lane.
        tan(self) = num_traits::Float::tan;
        /// Arctangent per lane.
        atan(self) = num_traits::Float::atan;
        /// atan2(self, x) per lane.
        atan2(self, x) = num_traits::Float::atan2;
        /// Exponential per lane.
        exp(self) = num_traits::Float::exp;
        /// Natural logarithm per lane.
        ln(self) = num_traits::Float::ln;
        /// Absolute value per lane.
        abs(self) = num_traits::Float::abs;
        /// self^n per lane.
        powf(self, n) = num_traits::Float::powf;
        /// [`Real::sign`] per lane.
        sign(self) = Real::sign;
    }

    /// [`Real::saturate`] per lane.
    fn saturate(self, lo: Self, hi: Self) -> Self {
        let mut out = self.to_lanes();
        for ((x, l), h) in out.iter_mut().zip(lo.to_lanes()).zip(hi.to_lanes()) {
            *x = Real::saturate(*x, l, h);
        }
        Self::from_lanes(out)
    }
}

/// `L` scalars of any [`Real`], every operation the scalar one lane by
/// lane: a batched kernel over `Pack` computes bit for bit what the scalar
/// kernel computes for each lane (the math functions are the same calls),
/// and the compiler vectorises the arithmetic where it can.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pack<T, const L: usize>(pub [T; L]);

macro_rules! pack_op {
    ($tr:ident, $f:ident, $op:tt) => {
        impl<T: Real, const L: usize> $tr for Pack<T, L> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, rhs: Self) -> Self {
                let mut out = self.0;
                for (a, b) in out.iter_mut().zip(rhs.0) {
                    *a = *a $op b;
                }
                Pack(out)
            }
        }
    };
}
pack_op!(Add, add, +);
pack_op!(Sub, sub, -);
pack_op!(Mul, mul, *);
pack_op!(Div, div, /);

impl<T: Real, const L: usize> Neg for Pack<T, L> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Pack(self.0.map(|x| -x))
    }
}

impl<T: Real, const L: usize> Lanes<L> for Pack<T, L> {
    type Scalar = T;
    #[inline(always)]
    fn from_lanes(x: [T; L]) -> Self {
        Pack(x)
    }
    #[inline(always)]
    fn to_lanes(self) -> [T; L] {
        self.0
    }
    #[inline(always)]
    fn splat(x: T) -> Self {
        Pack([x; L])
    }
}

/// `wide`'s own vector functions as the [`Lanes`] math functions of `$v`.
macro_rules! wide_math {
    ($v:ty; $($f:ident),*) => {$(
        #[inline(always)]
        fn $f(self) -> Self {
            <$v>::$f(self)
        }
    )*};
}

/// `wide`'s SIMD vectors as lanes: arithmetic, comparisons and `sqrt` are
/// the SIMD instructions (IEEE, the scalar kernel's results per lane), the
/// transcendental functions `wide`'s vector polynomials.
macro_rules! wide_lanes {
    ($v:ty, $s:ty, $l:literal) => {
        impl Lanes<$l> for $v {
            type Scalar = $s;
            #[inline(always)]
            fn from_lanes(x: [$s; $l]) -> Self {
                <$v>::new(x)
            }
            #[inline(always)]
            fn to_lanes(self) -> [$s; $l] {
                self.to_array()
            }
            #[inline(always)]
            fn splat(x: $s) -> Self {
                <$v>::splat(x)
            }
            #[inline(always)]
            fn positive(x: Self) -> u32 {
                x.simd_gt(<$v>::splat(0.0)).to_bitmask()
            }
            wide_math!($v; sqrt, sin, cos, tan, atan, exp, ln, abs);
            #[inline(always)]
            fn atan2(self, x: Self) -> Self {
                <$v>::atan2(self, x)
            }
        }
    };
}
wide_lanes!(wide::f64x4, f64, 4);
wide_lanes!(wide::f64x8, f64, 8);
wide_lanes!(wide::f32x4, f32, 4);
wide_lanes!(wide::f32x8, f32, 8);

/// A batched kernel's per-lane guard record: for each lane, the first
/// guard that failed (the error the scalar kernel returns for that lane).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Guards<const L: usize> {
    failed: u32,
    errors: [Option<KernelError>; L],
}

impl<const L: usize> Default for Guards<L> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const L: usize> Guards<L> {
    /// No lane has failed.
    pub const fn new() -> Self {
        Guards {
            failed: 0,
            errors: [None; L],
        }
    }

    /// A guard: the lanes whose bit is clear in `positive` (from
    /// [`Lanes::positive`]) fail with `error`, unless they failed before.
    #[inline(always)]
    pub fn check(&mut self, positive: u32, error: KernelError) {
        let lanes = 1u32.checked_shl(L as u32).map_or(u32::MAX, |b| b - 1);
        let new = !positive & lanes & !self.failed;
        if new != 0 {
            self.failed |= new;
            for (i, e) in self.errors.iter_mut().enumerate() {
                if new.checked_shr(i as u32).unwrap_or(0) & 1 == 1 {
                    *e = Some(error);
                }
            }
        }
    }

    /// The kernel's result: its values and the lanes' errors.
    pub fn finish<V>(self, values: V) -> Batch<V, L> {
        Batch {
            values,
            errors: self.errors,
        }
    }
}

/// What a fallible batched kernel returns: the values, lane by lane within
/// each entry, and each lane's error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Batch<V, const L: usize> {
    /// The values as lane vectors. A lane with an error holds unspecified
    /// values (what the arithmetic gave past the failed guard: NaN,
    /// infinities or finite numbers); read [`Batch::errors`] first.
    pub values: V,
    /// Each lane's error, `None` where the lane's values are the kernel's.
    pub errors: [Option<KernelError>; L],
}

impl<V, const L: usize> Batch<V, L> {
    /// True if no lane failed.
    pub fn all_ok(&self) -> bool {
        self.errors.iter().all(Option::is_none)
    }
}

impl<T: Lanes<L>, const N: usize, const L: usize> Batch<[T; N], L> {
    /// Lane i's result: `Ok` with its values, or the scalar kernel's error
    /// for its state.
    pub fn results(&self) -> [Result<[T::Scalar; N], KernelError>; L] {
        let zero = <T::Scalar as num_traits::Zero>::zero();
        let mut out = [Ok([zero; N]); L];
        let states = scatter(&self.values);
        for ((slot, error), state) in out.iter_mut().zip(self.errors).zip(states) {
            *slot = match error {
                Some(e) => Err(e),
                None => Ok(state),
            };
        }
        out
    }
}

/// Lane i's first error of `a` then `b` (a composite's parts, in order:
/// the scalar composite returns its first failing part's error).
pub fn first_errors<const L: usize>(
    a: [Option<KernelError>; L],
    b: [Option<KernelError>; L],
) -> [Option<KernelError>; L] {
    let mut out = a;
    for (x, y) in out.iter_mut().zip(b) {
        if x.is_none() {
            *x = y;
        }
    }
    out
}

/// Lanes from `L` arrays (array of structures → structure of arrays):
/// entry j of the result holds entry j of every state, state i in lane i.
pub fn gather<T: Lanes<L>, const N: usize, const L: usize>(states: &[[T::Scalar; N]; L]) -> [T; N] {
    let zero = <T::Scalar as num_traits::Zero>::zero();
    let mut columns = [[zero; L]; N];
    for (lane, state) in states.iter().enumerate() {
        for (column, x) in columns.iter_mut().zip(state) {
            if let Some(slot) = column.get_mut(lane) {
                *slot = *x;
            }
        }
    }
    columns.map(T::from_lanes)
}

/// The lanes of every entry (structure of arrays → array of structures):
/// state i from lane i of every entry.
pub fn scatter<T: Lanes<L>, const N: usize, const L: usize>(values: &[T; N]) -> [[T::Scalar; N]; L] {
    let zero = <T::Scalar as num_traits::Zero>::zero();
    let mut states = [[zero; N]; L];
    for (j, v) in values.iter().enumerate() {
        for (state, x) in states.iter_mut().zip(v.to_lanes()) {
            if let Some(slot) = state.get_mut(j) {
                *slot = x;
            }
        }
    }
    states
}
"#;
