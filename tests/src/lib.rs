//! Hand-written reference dynamics from the papers and independent
//! derivations, used by the integration tests in `tests/tests/`.
pub mod kernel_points;
pub mod random_expr;

pub mod reference;

/// Prints a comparison's report and asserts that both sides evaluated at
/// every sample and that every channel is within `tol` relative.
#[track_caller]
pub fn assert_report_within(report: &kanegen_compare::Report, tol: f64) {
    println!("{report}");
    assert_eq!(report.failed_evaluations(), 0);
    report.assert_within(tol);
}

/// A 12-entry rigid-body state `[q; u]` as the kernels' `q` and `u`.
pub fn split_state(s: &[f64; 12]) -> ([f64; 6], [f64; 6]) {
    (
        std::array::from_fn(|i| s[i]),
        std::array::from_fn(|i| s[6 + i]),
    )
}

/// The relative-error floor of a comparison against `want`: 1e-3 of the
/// largest of `at_least` and `want`'s magnitudes (NaN propagates).
pub fn error_floor(want: &[f64], at_least: f64) -> f64 {
    want.iter()
        .fold(at_least, |m, x| kanegen_compare::nan_max(m, x.abs()))
        * 1e-3
}

/// A kernel's argument array from `(slot, value)` pairs, the slots named by
/// the kernel's index constants (`params::M`, …); unnamed slots 0.
pub fn by_slot<const N: usize>(pairs: &[(usize, f64)]) -> [f64; N] {
    let mut v = [0.0; N];
    for &(slot, x) in pairs {
        v[slot] = x;
    }
    v
}
