//! Frozen-twin tests (issue 13): a model that became a declaration is
//! compared kernel by kernel with a frozen copy of the kernels its old
//! build generated (`tests/fixtures/<model>_frozen.rs`). This is their
//! shared plumbing: [`frozen_twin!`] declares the copy as `mod frozen`,
//! generic over this module's [`real::Real`], which besides `f32` and `f64`
//! is implemented for the double-double [`Dd`] (about 106 bits), so a test
//! can evaluate the frozen kernels far beyond f64 and tell which of two f64
//! builds is the inaccurate one; [`record_rel_err`] and
//! [`assert_each_within`] keep a per-kernel table of worst errors.

use kanegen_compare::Worst;

/// The double-double scalar (`twofloat`): a pair of f64 whose sum carries
/// about 106 significant bits. Its `sqrt` and arithmetic are accurate to
/// about 1e-31 relative and `sin`/`cos` to about 1e-21 (measured), its
/// `tan` only to about f64's 1e-16 (to avoid where that matters).
pub type Dd = twofloat::TwoFloat;

/// The `crate::real` a frozen kernel copy names: its error type, and of
/// the kernels crate's `Real` the part the frozen copies call (`lit`,
/// `positive`), re-stated so that it can also be implemented for [`Dd`]
/// (the kernels crate's own trait cannot be implemented outside it for a
/// type from another crate).
pub mod real {
    pub use kanegen_kernels::real::KernelError;

    /// The frozen kernels' scalar.
    pub trait Real: num_traits::Float + num_traits::FloatConst + 'static {
        /// A literal constant, rounded to this precision.
        fn lit(x: f64) -> Self;

        /// The guards' test: strictly positive (false for NaN).
        fn positive(x: Self) -> bool {
            x > Self::zero()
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

    impl Real for super::Dd {
        fn lit(x: f64) -> Self {
            Self::from(x)
        }
    }
}

/// Declares `mod frozen` from the frozen kernel copy at `$path` (relative
/// to the invoking test file), with the `crate::real` ([`real`]) and
/// `crate::registry` it names, as in the kernels crate it was generated for.
#[macro_export]
macro_rules! frozen_twin {
    ($path:literal) => {
        mod real {
            pub use $crate::twin::real::*;
        }
        mod registry {
            pub use kanegen_kernels::registry::*;
        }
        #[allow(dead_code, clippy::all)]
        #[path = $path]
        mod frozen;
    };
}

/// Asserts that each layout item (a path below the kernel module, e.g.
/// `q::LEN` or `KERNELS.name`) of the test's `now` module equals its
/// `frozen` twin's ([`frozen_twin!`]).
#[macro_export]
macro_rules! assert_layout_frozen {
    ($($($seg:ident)::+ $(.$field:ident)?),+ $(,)?) => {
        $(assert_eq!(now::$($seg)::+ $(.$field)?, frozen::$($seg)::+ $(.$field)?);)+
    };
}

/// `x` in double-double (exactly).
pub fn dd<const N: usize>(x: &[f64; N]) -> [Dd; N] {
    x.map(Dd::from)
}

/// A double-double value rounded to f64.
pub fn to_f64(x: Dd) -> f64 {
    x.hi() + x.lo()
}

/// A matrix kernel's output as one row-major `Vec`.
pub fn flat<const R: usize, const C: usize, T: Copy>(m: [[T; C]; R]) -> Vec<T> {
    m.iter().flatten().copied().collect()
}

/// The largest magnitude of `want`, at least 1 (NaN propagates): the scale
/// of a normwise comparison.
pub fn norm_scale(want: &[f64]) -> f64 {
    want.iter()
        .fold(1.0, |m, x| kanegen_compare::nan_max(m, x.abs()))
}

/// Records `value` into the [`Worst`] named `name` in `worst`, adding that
/// entry at its first value (the per-kernel tables of the frozen-twin
/// tests).
pub fn record_named(worst: &mut Vec<(&'static str, Worst)>, name: &'static str, value: f64) {
    let k = match worst.iter().position(|(n, _)| *n == name) {
        Some(k) => k,
        None => {
            worst.push((name, Worst::new()));
            worst.len() - 1
        }
    };
    worst[k].1.record(value);
}

/// [`record_named`] of the worst relative error of `got` against `want`
/// (relative to `scale`, [`kanegen_compare::worst_rel_err`]); the lengths
/// must agree.
#[track_caller]
pub fn record_rel_err(
    worst: &mut Vec<(&'static str, Worst)>,
    name: &'static str,
    (got, want): (&[f64], &[f64]),
    scale: f64,
) {
    assert_eq!(got.len(), want.len(), "{name}: output count");
    let e = kanegen_compare::worst_rel_err(got, want, scale).value();
    record_named(worst, name, e);
}

/// Prints, then asserts, that each named [`Worst`] of a [`record_rel_err`]
/// table saw `count` values and is within `tol` (`label` names the table).
#[track_caller]
pub fn assert_each_within(label: &str, worst: &[(&str, Worst)], count: usize, tol: f64) {
    for (name, w) in worst {
        println!("{label}: {name}: worst relative error {:e}", w.value());
    }
    for (name, w) in worst {
        assert_eq!(w.count(), count, "{label}: {name}");
        w.assert_within(tol, name);
    }
}
