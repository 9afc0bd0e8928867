//! u̇ for large systems: M and f emitted straight-line into local arrays,
//! then a looped (not unrolled) in-place LDLᵀ solve, `real::ldlt_solve` in
//! the kernels crate (its text in [`crate::support`]).
//!
//! The unrolled symbolic LDLᵀ ([`crate::mechanics::Ldlt`]) costs ≈ n³/2
//! operations of straight-line code (10 432 at n = 24, 125 952 at n = 64)
//! and its derivation over a dense M grows about as n⁵; the looped solve
//! is O(n²) code (M's entries and f), n³/6 multiply-adds at run time and
//! nothing symbolic beyond M and f. Which one a model gets is chosen by its
//! number of speeds, [`LOOPED_FROM`]; [`use_looped_udot`] (and
//! [`crate::mechanics::use_unrolled_udot`], back to the unrolled LDLᵀ)
//! switches an
//! already packaged model (to compare the two at one size).
//!
//! A looped kernel is a [`KernelSpec`] of [`KernelForm::LoopedSolve`]: its
//! outputs are M (n × n, row-major) then f, its result (shape
//! `Vector(n)`) M⁻¹ f. The pivots are checked in the loop with the unrolled
//! kernels' semantics: `NonPositivePivot { index: k }` unless
//! dₖ − 64 ε·Mₖₖ > 0 (NaN fails), k the speed. Its other guards (singular
//! configurations) stay in the straight-line part, before M and f.

use crate::emit::{KernelSpec, Shape};
use crate::expr::Expr;
use crate::lower::{Tolerance, PIVOT_ERROR_DOC};
use crate::model::Model;

pub use crate::emit::KernelForm;

/// Models with at least this many speeds get the looped `udot` (and are
/// derived without the symbolic LDLᵀ), unless they need u̇ symbolically
/// (Jacobians, constraint forces, impulses: see
/// [`crate::mechanics::System::derive`]).
///
/// Why 32: measured on the n-link carts (BENCHMARKS.md, issue 17), the
/// unrolled kernel is still the faster one at n ≤ 24 (it drops M's
/// symbolic zeros and keeps everything in registers), while its code and
/// derivation time (≈ n³/2 operations, derive + emit growing as n⁵) are out
/// of hand from n ≈ 32 on; every registered model has far fewer speeds, so
/// their kernels are unchanged.
pub const LOOPED_FROM: usize = 32;

/// The looped `udot` kernel: M (row-major) then f as outputs, `guards` the
/// straight-line guards (singular configurations; not the pivots, which
/// the loop checks).
pub fn udot_kernel(
    base: &KernelSpec,
    m_flat: &[Expr],
    f: &[Expr],
    guards: Vec<Expr>,
    doc: String,
) -> KernelSpec {
    KernelSpec {
        name: base.name.clone(),
        doc,
        args: base.args.clone(),
        shape: Shape::Vector(f.len()),
        outputs: m_flat.iter().chain(f).copied().collect(),
        guards,
        form: KernelForm::LoopedSolve,
    }
}

/// The doc comment of a looped `udot` (`guard_doc`: what its errors mean).
pub fn udot_doc(guard_doc: &str) -> String {
    format!(
        "u̇ = M⁻¹ f: M and f straight-line, then a looped in-place LDLᵀ solve \
         (`real::ldlt_solve`). {guard_doc}"
    )
}

/// Why [`use_looped_udot`] could not switch a model.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SwitchError {
    /// The model lacks a kernel the looped `udot` is built from.
    #[error("model `{model}` has no `{kernel}` kernel")]
    Missing {
        /// the model
        model: String,
        /// the kernel
        kernel: &'static str,
    },
}

/// Replaces `udot` of a packaged model by the looped solve over its own
/// `mass_matrix` and `forcing` (keeping `udot`'s singular-configuration
/// guards, dropping its pivot guards — the unrolled LDLᵀ's or the
/// articulated-body recursion's — which the loop replaces): the same model
/// with the other form of u̇, to compare the two.
pub fn use_looped_udot(model: &mut Model) -> Result<(), SwitchError> {
    let (mi, fi, ui) = (
        find(model, "mass_matrix")?,
        find(model, "forcing")?,
        find(model, "udot")?,
    );
    let guards = singular_guards(model, ui);
    let doc = udot_doc(PIVOT_ERROR_DOC);
    let k = udot_kernel(
        &model.kernels[ui],
        &model.kernels[mi].outputs,
        &model.kernels[fi].outputs,
        guards,
        doc,
    );
    model.kernels[ui] = k;
    Ok(())
}

/// The kernel of `model` named `kernel`.
pub(crate) fn find(model: &Model, kernel: &'static str) -> Result<usize, SwitchError> {
    model
        .kernels
        .iter()
        .position(|k| k.name == kernel)
        .ok_or_else(|| SwitchError::Missing {
            model: model.name.clone(),
            kernel,
        })
}

/// Kernel `k`'s singular-configuration guards (those relative to
/// [`Tolerance::Singular`]).
pub(crate) fn singular_guards(model: &Model, k: usize) -> Vec<Expr> {
    let singular = Tolerance::Singular.symbol_name();
    let c = &model.ctx;
    model.kernels[k]
        .guards
        .iter()
        .copied()
        .filter(|&g| {
            c.free_symbols(&[g])
                .iter()
                .any(|&s| c.symbol_name(s) == singular)
        })
        .collect()
}

/// Operations of the looped solve of n speeds, counted as the loop runs
/// (`real::ldlt_solve`): the factorisation (vₖ = Lⱼₖdₖ, dⱼ, its guard,
/// 1/dⱼ, the column of L), the forward substitution, the division by D and
/// the backward substitution.
pub fn solve_ops(n: usize) -> usize {
    let mut ops = 0;
    for j in 0..n {
        // v: j products; d: j products, j differences; guard: 2; 1/d: 1
        ops += 3 * j + 3;
        // each row below: j products, j differences, the product by 1/d
        ops += (n - 1 - j) * (2 * j + 1);
    }
    // forward, backward: 2 per entry below the diagonal each; n divisions
    ops + 2 * n * n.saturating_sub(1) + n
}

/// The looped solve on the host, in the same order of operations as
/// `real::ldlt_solve`: `m` row-major n × n (only its lower triangle is
/// read; it is overwritten by L and D), `f` overwritten by M⁻¹ f.
/// `Err(k)` if pivot k fails its guard. For [`crate::lowered`]'s
/// interpreter (`kanegen eval --model`).
pub fn solve_f64(m: &mut [f64], f: &mut [f64]) -> Result<(), usize> {
    let n = f.len();
    if m.len() != n * n {
        return Err(0);
    }
    let tol = Tolerance::Pivot.f64_value();
    let mut v = vec![0.0; n];
    for j in 0..n {
        let mut d = m[j * n + j];
        for k in 0..j {
            v[k] = m[j * n + k] * m[k * n + k];
            d -= m[j * n + k] * v[k];
        }
        if (d - tol * m[j * n + j]).partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return Err(j);
        }
        m[j * n + j] = d;
        let dinv = 1.0 / d;
        for i in j + 1..n {
            let mut s = m[i * n + j];
            for k in 0..j {
                s -= m[i * n + k] * v[k];
            }
            m[i * n + j] = s * dinv;
        }
    }
    for i in 0..n {
        let mut s = f[i];
        for k in 0..i {
            s -= m[i * n + k] * f[k];
        }
        f[i] = s;
    }
    for i in 0..n {
        f[i] /= m[i * n + i];
    }
    for i in (0..n).rev() {
        let x = f[i];
        for k in 0..i {
            f[k] -= m[i * n + k] * x;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solve_ops_counts_the_loop() {
        // n = 1: d₀ = M₀₀ (nothing), its guard (2), 1/d₀, one division
        assert_eq!(solve_ops(1), 4);
        // n = 2: j = 0: 3 + 1 row × 1; j = 1: 6; forward, backward 2 each; 2 divisions
        assert_eq!(solve_ops(2), 3 + 1 + 6 + 4 + 2);
    }

    #[test]
    fn host_solve_solves_and_reports_the_failing_pivot() {
        // M = [[4, 2], [2, 3]], f = [2, 1]: x = [0.5, 0]
        let mut m = vec![4.0, 2.0, 2.0, 3.0];
        let mut f = vec![2.0, 1.0];
        solve_f64(&mut m, &mut f).expect("positive definite");
        assert!((f[0] - 0.5).abs() < 1e-15 && f[1].abs() < 1e-15, "{f:?}");
        // [[1, 1], [1, 1]]: pivot 1 is 0
        let mut m = vec![1.0, 1.0, 1.0, 1.0];
        assert_eq!(solve_f64(&mut m, &mut [1.0, 1.0]), Err(1));
        let mut m = vec![f64::NAN];
        assert_eq!(solve_f64(&mut m, &mut [1.0]), Err(0));
    }
}
