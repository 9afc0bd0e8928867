//! Hand-written reference dynamics from the papers and independent
//! derivations, used by the integration tests in `tests/tests/`.
pub mod kernel_points;
pub mod random_expr;

pub mod reference;
pub mod twin;

/// Prints a comparison's report and asserts that both sides evaluated at
/// every sample and that every channel is within `tol` relative.
#[track_caller]
pub fn assert_report_within(report: &kanegen_compare::Report, tol: f64) {
    println!("{report}");
    assert_eq!(report.failed_evaluations(), 0);
    report.assert_within(tol);
}

/// Prints a test's worst errors, then asserts each below its bound (a NaN
/// fails): `assert_worst!("label"; "name" => worst < bound, …)`, each
/// `worst` a [`kanegen_compare::Worst`]; see [`assert_worst_below`].
#[macro_export]
macro_rules! assert_worst {
    ($label:expr; $($name:expr => $worst:ident < $bound:expr),+ $(,)?) => {
        $crate::assert_worst_below($label, &[$(($name, &$worst, $bound)),+])
    };
}

/// Prints a test's worst errors (`<label>: <name> <worst>, …`), then
/// asserts each below its bound, `(name, worst, bound)`; a NaN fails.
#[track_caller]
pub fn assert_worst_below(label: &str, checks: &[(&str, &kanegen_compare::Worst, f64)]) {
    let values: Vec<String> = checks
        .iter()
        .map(|(name, worst, _)| format!("{name} {:.3e}", worst.value()))
        .collect();
    println!("{label}: {}", values.join(", "));
    for &(name, worst, bound) in checks {
        let worst = worst.value();
        assert!(worst < bound, "{name} {worst}");
    }
}

/// Asserts `|got[k] − want[k]| < bound(want[k])` at every `k` (a NaN
/// fails), naming `what`, `k` and both values.
#[track_caller]
pub fn assert_each_below(what: &str, got: &[f64], want: &[f64], bound: impl Fn(f64) -> f64) {
    assert_eq!(got.len(), want.len(), "{what}: length");
    for (k, (&g, &w)) in got.iter().zip(want).enumerate() {
        assert!((g - w).abs() < bound(w), "{what}[{k}]: {g} vs {w}");
    }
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

/// [`by_slot`] of `SLOT = value` pairs, the slots named in the kernel's
/// index module: `slot_values!(mga::params; M_F = p.m_f, G = p.g)`.
#[macro_export]
macro_rules! slot_values {
    ($($group:ident)::+; $($slot:ident = $value:expr),+ $(,)?) => {{
        use $($group)::+ as slots;
        $crate::by_slot(&[$((slots::$slot, $value)),+])
    }};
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
