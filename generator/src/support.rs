//! The support module written into the kernels crate beside the models
//! (`generated/src/real.rs`): the scalar trait every kernel is generic over,
//! and the kernels' error type. Kept here as text so that everything under
//! `generated/src` is written by the generator and fresh-checked.

/// Contents of `generated/src/real.rs` (after the header).
pub const REAL_RS: &str = r#"//! The scalar type of every kernel, and the kernels' error type.
//!
//! Kernels are generic over [`Real`], implemented for `f32` and `f64`: one
//! generated source serves both precisions. The math functions come from
//! `num_traits::Float` (through `libm` on `no_std` targets).

use num_traits::{Float, FloatConst};

/// A floating-point scalar that kernels compute in.
pub trait Real: Float + FloatConst + 'static {
    /// A literal constant, rounded to this precision.
    fn lit(x: f64) -> Self;

    /// sign(x): −1, 0 or 1 (NaN stays NaN).
    fn sign(self) -> Self {
        if self > Self::zero() {
            Self::one()
        } else if self < Self::zero() {
            -Self::one()
        } else {
            self
        }
    }

    /// min(max(x, lo), hi): saturation that never panics, whatever lo and hi.
    fn saturate(self, lo: Self, hi: Self) -> Self {
        let y = if self < lo { lo } else { self };
        if y > hi {
            hi
        } else {
            y
        }
    }

    /// True if strictly positive (false for NaN): the guard test.
    fn positive(x: Self) -> bool {
        x > Self::zero()
    }

    /// The relative threshold of the mass matrix's LDLᵀ pivot guards,
    /// 64 ε (f64: 1.42e-14, f32: 7.63e-6): a pivot dₖ ≤ 64 ε · Mₖₖ is
    /// rounding noise of the factorisation (M is numerically singular in
    /// the direction of speed k), reported as `NonPositivePivot`.
    fn pivot_tolerance() -> Self {
        Self::epsilon() * Self::lit(64.0)
    }

    /// The threshold of the singular-configuration guards, √ε (f64:
    /// 1.49e-8, f32: 3.45e-4): a denominator d of the kinematic equations
    /// (scale 1, e.g. cos θ of an Euler sequence) or a pivot of the
    /// constraint solve (scale: the sum of the magnitudes of its row's
    /// speed coefficients) with |d| ≤ √ε · scale is reported as
    /// `SingularConfiguration`: the division would amplify by more than 1/√ε.
    fn singular_tolerance() -> Self {
        Self::epsilon().sqrt()
    }
}

impl Real for f64 {
    fn lit(x: f64) -> Self {
        x
    }
}

impl Real for f32 {
    fn lit(x: f64) -> Self {
        x as f32
    }
}

/// Why a kernel could not produce a result.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum KernelError {
    /// The mass matrix is not (numerically) positive definite: pivot
    /// `index` dₖ of its LDLᵀ factorisation is NaN or dₖ ≤ 64 ε · Mₖₖ
    /// ([`Real::pivot_tolerance`]).
    NonPositivePivot {
        /// which pivot (0-based, in speed order)
        index: usize,
    },
    /// The configuration is singular for the model's equations: a
    /// configuration-dependent denominator d (of the kinematic equations,
    /// e.g. cos θ of an Euler sequence, or a pivot of the dependent-speed
    /// solve) is NaN or |d| ≤ √ε · scale ([`Real::singular_tolerance`]).
    /// Checked before the division; the kernel's documentation lists which
    /// denominator each index is.
    SingularConfiguration {
        /// which guard (0-based: the constraint solve's pivots, then the
        /// kinematic equations' denominators)
        index: usize,
    },
    /// A slice handed to a slice-based entry point (`registry`) does not
    /// have the length the model's kernels take or produce.
    Length {
        /// the argument or output (`q`, `params`, `mass_matrix`, …)
        argument: &'static str,
        /// the length the kernels need
        expected: usize,
        /// the length given
        got: usize,
    },
}

impl core::fmt::Display for KernelError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            KernelError::NonPositivePivot { index } => {
                write!(
                    f,
                    "mass matrix is not positive definite (pivot {index} is not > 64 eps times its diagonal entry)"
                )
            }
            KernelError::SingularConfiguration { index } => {
                write!(
                    f,
                    "singular configuration (denominator {index} is not > sqrt(eps) times its scale)"
                )
            }
            KernelError::Length {
                argument,
                expected,
                got,
            } => {
                write!(f, "`{argument}` has {got} values; the kernels need {expected}")
            }
        }
    }
}

/// Solves M x = f in place by an LDLᵀ factorisation, looped (the large
/// models' `udot`: M and f computed straight-line, then this): only M's
/// lower triangle is read, and it is overwritten by L (unit diagonal
/// implied) with D on the diagonal; `f` becomes x. About n³/6
/// multiply-adds, no heap, no pivot search, no indexing the compiler cannot
/// prove in bounds. `Err(NonPositivePivot { index: k })`, as the unrolled
/// kernels, unless dₖ − 64 ε·Mₖₖ > 0 ([`Real::pivot_tolerance`]; NaN fails).
pub fn ldlt_solve<T: Real, const N: usize>(
    m: &mut [[T; N]; N],
    f: &mut [T; N],
) -> Result<(), KernelError> {
    let tol = T::pivot_tolerance();
    // the pivots dₖ, and vₖ = Lⱼₖ dₖ of the row being factored
    let mut d = [T::zero(); N];
    let mut v = [T::zero(); N];
    for j in 0..N {
        let (upper, lower) = m.split_at_mut(j + 1);
        let row = &mut upper[j];
        let mjj = row[j];
        let mut dj = mjj;
        for ((vk, &l), &dk) in v.iter_mut().zip(row.iter()).zip(d.iter()).take(j) {
            *vk = l * dk;
            dj = dj - l * *vk;
        }
        if !T::positive(dj - tol * mjj) {
            return Err(KernelError::NonPositivePivot { index: j });
        }
        row[j] = dj;
        d[j] = dj;
        let dinv = T::one() / dj;
        for r in lower.iter_mut() {
            let mut s = r[j];
            for (&l, &vk) in r.iter().zip(v.iter()).take(j) {
                s = s - l * vk;
            }
            r[j] = s * dinv;
        }
    }
    // L y = f, D z = y, Lᵀ x = z (by rows of L: each xᵢ, once known, is
    // taken out of the entries before it)
    for (i, row) in m.iter().enumerate() {
        let (head, tail) = f.split_at_mut(i);
        if let Some(fi) = tail.first_mut() {
            for (&l, &y) in row.iter().zip(head.iter()) {
                *fi = *fi - l * y;
            }
        }
    }
    for (x, &dk) in f.iter_mut().zip(d.iter()) {
        *x = *x / dk;
    }
    for (i, row) in m.iter().enumerate().rev() {
        let (head, tail) = f.split_at_mut(i);
        if let Some(&x) = tail.first() {
            for (y, &l) in head.iter_mut().zip(row.iter()) {
                *y = *y - l * x;
            }
        }
    }
    Ok(())
}
"#;
