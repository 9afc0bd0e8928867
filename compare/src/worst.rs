//! The one NaN-propagating comparison and reduction of the repository.
//!
//! `f64::max` drops NaN (`f64::NAN.max(1.0) == 1.0`), so the idiom
//! `worst = worst.max(err)` lets a kernel that returns NaN pass every
//! tolerance. Everything here propagates it instead: a NaN or infinite error
//! is a failure, whatever the tolerance.

use core::fmt;

/// The relative error of `got` against the reference `want`:
/// |got − want| / max(|want|, `floor`).
///
/// `floor` is the magnitude below which the comparison becomes absolute
/// (a channel that is zero by symmetry, say); 1.0 is common for quantities
/// of order one. NaN on either side gives NaN and an infinity gives +∞,
/// even against the same infinity: a non-finite output is a failure, never
/// a match. Equal finite values give 0, even with a zero floor.
///
/// ```
/// use kanegen_compare::rel_err;
/// assert!((rel_err(101.0, 100.0, 1.0) - 0.01).abs() < 1e-15);
/// assert_eq!(rel_err(1e-3, 0.0, 1.0), 1e-3); // absolute below the floor
/// assert!(rel_err(f64::NAN, 1.0, 1.0).is_nan());
/// assert_eq!(rel_err(f64::INFINITY, f64::INFINITY, 1.0), f64::INFINITY);
/// ```
pub fn rel_err(got: f64, want: f64, floor: f64) -> f64 {
    if got.is_nan() || want.is_nan() || floor.is_nan() {
        return f64::NAN;
    }
    if got.is_infinite() || want.is_infinite() {
        return f64::INFINITY;
    }
    let d = (got - want).abs();
    if d == 0.0 {
        return 0.0;
    }
    let scale = if want.abs() > floor {
        want.abs()
    } else {
        floor
    };
    if scale > 0.0 {
        d / scale
    } else {
        f64::INFINITY
    }
}

/// Whether `got` is within `tol` of `want` in the sense of [`rel_err`]
/// (|got − want| ≤ tol · max(|want|, `floor`)), by [`approx`]'s absolute
/// comparison with that bound; NaN and infinities are never close.
///
/// ```
/// use kanegen_compare::close;
/// assert!(close(1.0 + 1e-13, 1.0, 1e-12, 1.0));
/// assert!(!close(1.0 + 1e-11, 1.0, 1e-12, 1.0));
/// assert!(!close(f64::NAN, f64::NAN, 1.0, 1.0));
/// assert!(!close(f64::INFINITY, f64::INFINITY, 1.0, 1.0));
/// ```
pub fn close(got: f64, want: f64, tol: f64, floor: f64) -> bool {
    if !(got.is_finite() && want.is_finite() && tol.is_finite() && floor.is_finite()) {
        return false;
    }
    let scale = if want.abs() > floor {
        want.abs()
    } else {
        floor
    };
    approx::abs_diff_eq!(got, want, epsilon = tol * scale)
}

/// The larger of `a` and `b`, NaN if either is NaN: the fold for a
/// reduction (`errors.fold(0.0, nan_max)`), where `f64::max` would drop a
/// NaN.
///
/// ```
/// use kanegen_compare::nan_max;
/// assert_eq!(nan_max(1.0, 2.0), 2.0);
/// assert!(nan_max(f64::NAN, 2.0).is_nan());
/// assert!([0.5, f64::NAN, 0.1].into_iter().fold(0.0, nan_max).is_nan());
/// ```
pub fn nan_max(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else if b > a {
        b
    } else {
        a
    }
}

/// The smaller of `a` and `b`, NaN if either is NaN (`f64::min` drops a
/// NaN the same way `f64::max` does): for a bound that must hold from below,
/// such as "the printed formula is off by at least 0.2".
///
/// ```
/// use kanegen_compare::nan_min;
/// assert_eq!(nan_min(1.0, 2.0), 1.0);
/// assert!([0.5, f64::NAN].into_iter().fold(f64::INFINITY, nan_min).is_nan());
/// ```
pub fn nan_min(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else if b < a {
        b
    } else {
        a
    }
}

/// A running worst error, with where it occurred (`A`: an index, a state, a
/// sample number — `()` when the place does not matter).
///
/// NaN propagates: once a NaN error is recorded the worst is NaN (and its
/// place the first NaN's). Every NaN or infinite error is also counted in
/// [`Worst::failures`], and [`Worst::is_within`] is false whenever there was
/// one, whatever the tolerance.
///
/// ```
/// use kanegen_compare::Worst;
/// let mut worst = Worst::located();
/// for (i, e) in [1e-14, 3e-13, 2e-15].into_iter().enumerate() {
///     worst.record_at(e, i);
/// }
/// assert_eq!(worst.value(), 3e-13);
/// assert_eq!(worst.at(), Some(&1));
/// worst.assert_within(1e-12, "pendulum q̈");
///
/// worst.record_at(f64::NAN, 3);
/// assert!(worst.value().is_nan());
/// assert!(!worst.is_within(f64::INFINITY));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Worst<A = ()> {
    value: f64,
    at: Option<A>,
    count: usize,
    failures: usize,
}

impl<A> Default for Worst<A> {
    fn default() -> Self {
        Self::located()
    }
}

impl Worst {
    /// No error recorded yet, places not tracked ([`Worst::record`]).
    pub fn new() -> Self {
        Self::located()
    }
}

impl<A> Worst<A> {
    /// No error recorded yet, places tracked ([`Worst::record_at`]): the
    /// worst is 0.
    pub fn located() -> Self {
        Self {
            value: 0.0,
            at: None,
            count: 0,
            failures: 0,
        }
    }

    /// Records an error whose place is not tracked.
    pub fn record(&mut self, err: f64) {
        self.push(err, None);
    }

    /// Records an error and where it occurred.
    pub fn record_at(&mut self, err: f64, at: A) {
        self.push(err, Some(at));
    }

    fn push(&mut self, err: f64, at: Option<A>) {
        self.count += 1;
        if !err.is_finite() {
            self.failures += 1;
        }
        if self.value.is_nan() {
            return;
        }
        if err.is_nan() || err > self.value {
            self.value = err;
            self.at = at;
        }
    }

    /// Folds another accumulator in (NaN still propagating).
    pub fn merge(&mut self, other: Worst<A>) {
        let (count, failures) = (self.count + other.count, self.failures + other.failures);
        self.push(other.value, other.at);
        self.count = count;
        self.failures = failures;
    }

    /// The worst error recorded (NaN if any was NaN; 0 if none recorded).
    pub fn value(&self) -> f64 {
        self.value
    }

    /// Where the worst error occurred, if it was recorded with a place.
    pub fn at(&self) -> Option<&A> {
        self.at.as_ref()
    }

    /// Errors recorded.
    pub fn count(&self) -> usize {
        self.count
    }

    /// Errors recorded that were NaN or infinite.
    pub fn failures(&self) -> usize {
        self.failures
    }

    /// No error was NaN or infinite, and the worst is ≤ `tol`.
    pub fn is_within(&self, tol: f64) -> bool {
        self.failures == 0 && self.value <= tol
    }
}

impl<A: fmt::Debug> Worst<A> {
    /// Panics, naming `what`, the worst error and its place, unless
    /// [`Worst::is_within`] `tol`.
    #[track_caller]
    pub fn assert_within(&self, tol: f64, what: &str) {
        assert!(
            self.is_within(tol),
            "{what}: worst error {self} exceeds the tolerance {tol:e}"
        );
    }
}

impl<A: fmt::Debug> fmt::Display for Worst<A> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:e}", self.value)?;
        if let Some(at) = &self.at {
            write!(f, " at {at:?}")?;
        }
        write!(f, " over {} values", self.count)?;
        if self.failures > 0 {
            write!(f, ", {} of them NaN or infinite", self.failures)?;
        }
        Ok(())
    }
}

/// The worst [`rel_err`] of `got` against `want`, element by element, with
/// the index where it occurred. Slices of different lengths are a failure
/// (a NaN at the first index past the shorter one).
///
/// ```
/// use kanegen_compare::worst_rel_err;
/// let w = worst_rel_err(&[1.0, 2.0 + 2e-12, 3.0], &[1.0, 2.0, 3.0], 1.0);
/// assert_eq!(w.at(), Some(&1));
/// w.assert_within(1.1e-12, "vector");
/// assert!(!worst_rel_err(&[1.0, f64::NAN], &[1.0, 2.0], 1.0).is_within(1.0));
/// assert!(!worst_rel_err(&[1.0], &[1.0, 2.0], 1.0).is_within(1.0));
/// ```
pub fn worst_rel_err(got: &[f64], want: &[f64], floor: f64) -> Worst<usize> {
    let mut worst = Worst::located();
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        worst.record_at(rel_err(*g, *w, floor), i);
    }
    if got.len() != want.len() {
        worst.record_at(f64::NAN, got.len().min(want.len()));
    }
    worst
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bug this module exists for: `f64::max` drops NaN.
    #[test]
    fn f64_max_drops_nan_and_worst_does_not() {
        let errors = [1e-15, f64::NAN, 2e-15];
        let folded = errors.iter().fold(0.0_f64, |w, e| w.max(*e));
        assert!(folded <= 1e-12, "f64::max let the NaN pass ({folded})");

        let mut worst = Worst::new();
        for e in errors {
            worst.record(e);
        }
        assert!(worst.value().is_nan());
        assert_eq!(worst.failures(), 1);
        assert!(!worst.is_within(1e-12));
        assert!(!worst.is_within(f64::INFINITY));
        let caught = std::panic::catch_unwind(|| worst.assert_within(1e-12, "nan"));
        assert!(caught.is_err(), "assert_within must fail on a NaN");
    }

    #[test]
    fn a_nan_kernel_output_fails_the_comparison() {
        let w = worst_rel_err(&[1.0, f64::NAN, 3.0], &[1.0, 2.0, 3.0], 1.0);
        assert!(w.value().is_nan());
        assert_eq!(w.at(), Some(&1));
        assert!(!w.is_within(1e3));
        // NaN against NaN is a failure too, not a match
        assert!(!worst_rel_err(&[f64::NAN], &[f64::NAN], 1.0).is_within(1.0));
        assert!(!close(f64::NAN, f64::NAN, 1.0, 1.0));
    }

    #[test]
    fn the_first_nan_keeps_its_place() {
        let mut w = Worst::located();
        w.record_at(f64::NAN, 'a');
        w.record_at(5.0, 'b');
        w.record_at(f64::NAN, 'c');
        assert!(w.value().is_nan());
        assert_eq!(w.at(), Some(&'a'));
        assert_eq!(w.failures(), 2);
        assert_eq!(w.count(), 3);
    }

    #[test]
    fn infinities_fail_whatever_the_tolerance() {
        let mut w = Worst::located();
        w.record_at(rel_err(f64::INFINITY, f64::INFINITY, 1.0), 0);
        w.record_at(rel_err(-f64::INFINITY, 1.0, 1.0), 1);
        assert_eq!(w.value(), f64::INFINITY);
        assert_eq!(w.failures(), 2);
        assert!(!w.is_within(f64::INFINITY));
    }

    #[test]
    fn merge_propagates_nan_and_counts() {
        let mut a = Worst::located();
        a.record_at(1e-3, 0);
        let mut b = Worst::located();
        b.record_at(f64::NAN, 7);
        b.record_at(1.0, 8);
        a.merge(b);
        assert!(a.value().is_nan());
        assert_eq!(a.at(), Some(&7));
        assert_eq!((a.count(), a.failures()), (3, 1));
    }

    #[test]
    fn rel_err_is_relative_above_the_floor_and_absolute_below() {
        assert_eq!(rel_err(3.0, 2.0, 1.0), 0.5);
        assert_eq!(rel_err(0.25, 0.0, 1.0), 0.25);
        assert_eq!(rel_err(0.0, 0.0, 0.0), 0.0);
        assert_eq!(rel_err(1.0, 0.0, 0.0), f64::INFINITY);
        assert!(rel_err(1.0, 1.0, f64::NAN).is_nan());
        // close agrees with rel_err at the boundary's two sides
        assert!(close(2.0 + 1.9e-6, 2.0, 1e-6, 1.0));
        assert!(!close(2.0 + 2.1e-6, 2.0, 1e-6, 1.0));
    }

    #[test]
    fn nan_max_is_nan_either_side() {
        assert!(nan_max(f64::NAN, 0.0).is_nan());
        assert!(nan_max(0.0, f64::NAN).is_nan());
        assert_eq!(nan_max(-1.0, -2.0), -1.0);
        assert!(nan_min(f64::NAN, 0.0).is_nan());
        assert!(nan_min(0.0, f64::NAN).is_nan());
        assert_eq!(nan_min(-1.0, -2.0), -2.0);
    }
}
