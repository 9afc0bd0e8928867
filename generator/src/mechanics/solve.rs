//! The `solve` kernel: u̇ = M⁻¹ f from a given M and f, so that a control
//! loop (or firmware short of flash) can compose `mass_matrix`, `forcing`
//! and `solve` — paying for M once when it needs M too, and keeping each
//! piece a separate function — instead of calling `udot`, which repeats
//! M's and f's code around its own solve.
//!
//! The kernel takes `m` (n × n, row-major, as `mass_matrix` returns it) and
//! `f` (n). Its solve is specialised to the structure of the model's M: an
//! entry that is identically zero or a number in the model's M is that
//! number in the solve (and not read from `m`); every other entry is read.
//! - [`ldlt_kernel`] (Kane models, M symmetric): only the lower triangle is
//!   read; the LDLᵀ unrolled over the structure (pivots guarded as `udot`'s:
//!   `NonPositivePivot { index }` unless dₖ > 64 ε·Mₖₖ), or for a model of
//!   at least [`crate::looped::LOOPED_FROM`] speeds the looped in-place LDLᵀ
//!   of its `udot` (`real::ldlt_solve`, the same errors);
//! - [`gauss_kernel`] (a non-symmetric M, e.g. the helicopter's): Gaussian
//!   elimination with structural pivoting ([`super::gauss_solve_scaled`]),
//!   `SingularConfiguration { index }` if pivot `index` is within √ε of its
//!   row's scale.

use super::linalg::{gauss_solve_scaled, Ldlt};
use crate::emit::{ArgSpec, KernelForm, KernelSpec, Shape};
use crate::expr::{Context, Expr, Symbol};
use crate::lower::PIVOT_ERROR_DOC;

/// The kernel's name.
pub const NAME: &str = "solve";

/// A fresh symbol `base` (with `_` appended until no symbol of the context
/// has the name), so that `m`'s and `f`'s entries never alias a model's.
fn fresh(c: &mut Context, base: String) -> Symbol {
    let mut name = base;
    while c.find_symbol(&name).is_some() {
        name.push('_');
    }
    c.symbol(&name)
}

/// The arguments `m` and `f` and the matrix the solve sees: `model_m`'s
/// numeric entries kept, every other entry of the lower triangle (of the
/// whole matrix if not `symmetric`) a symbol of `m`, the upper triangle
/// mirrored when `symmetric`.
fn arguments(
    c: &mut Context,
    model_m: &[Vec<Expr>],
    symmetric: bool,
) -> (Vec<ArgSpec>, Vec<Vec<Expr>>, Vec<Expr>) {
    let n = model_m.len();
    // one symbol per slot of `m` (the unread ones stay unused)
    let mut m_syms = Vec::with_capacity(n * n);
    for i in 0..n {
        for j in 0..n {
            m_syms.push(fresh(c, format!("m_{i}_{j}")));
        }
    }
    let mut m: Vec<Vec<Expr>> = Vec::with_capacity(n);
    for (i, row) in model_m.iter().enumerate() {
        let read: Vec<Expr> = row
            .iter()
            .zip(&m_syms[i * n..])
            .map(|(&e, &s)| {
                if c.as_number(e).is_some() {
                    e
                } else {
                    c.sym(s)
                }
            })
            .collect();
        m.push(read);
    }
    if symmetric {
        // the upper triangle mirrors the lower one (never read by the LDLᵀ)
        let lower = m.clone();
        for (i, row) in m.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate().skip(i + 1) {
                *x = lower[j][i];
            }
        }
    }
    let f_syms: Vec<Symbol> = (0..n).map(|i| fresh(c, format!("f_{i}"))).collect();
    let f: Vec<Expr> = f_syms.iter().map(|&s| c.sym(s)).collect();
    let args = vec![
        ArgSpec {
            name: "m".into(),
            symbols: m_syms,
            scalar: false,
        },
        ArgSpec {
            name: "f".into(),
            symbols: f_syms,
            scalar: false,
        },
    ];
    (args, m, f)
}

/// The `solve` kernel of a Kane model whose (baked) mass matrix is
/// `model_m`: unrolled LDLᵀ, or looped from `LOOPED_FROM` speeds.
pub fn ldlt_kernel(c: &mut Context, model_m: &[Vec<Expr>]) -> KernelSpec {
    let n = model_m.len();
    let (args, m, f) = arguments(c, model_m, true);
    let common = "u̇ = M⁻¹ f for a given `m` (n × n, row-major, as `mass_matrix` returns it; only its lower triangle is read, and not the entries that are numbers in this model's M) and `f` (as `forcing` returns it): compose `mass_matrix`, `forcing` and `solve` instead of `udot` to keep the pieces apart or to use M elsewhere too.";
    let errors = PIVOT_ERROR_DOC;
    if n >= crate::looped::LOOPED_FROM {
        let m_flat: Vec<Expr> = m.iter().flatten().copied().collect();
        return KernelSpec {
            name: NAME.into(),
            doc: format!("{common} The looped in-place LDLᵀ (`real::ldlt_solve`). {errors}"),
            args,
            shape: Shape::Vector(n),
            outputs: m_flat.into_iter().chain(f).collect(),
            guards: vec![],
            form: KernelForm::LoopedSolve,
        };
    }
    let factors = Ldlt::factor(c, &m);
    let outputs = factors.solve(c, &f);
    let guards = factors.pivot_guards(c, &m);
    KernelSpec {
        name: NAME.into(),
        doc: format!("{common} The LDLᵀ unrolled over the structure of this model's M. {errors}"),
        args,
        shape: Shape::Vector(n),
        outputs,
        guards,
        form: KernelForm::Straight,
    }
}

/// The `solve` kernel of a model whose M (`model_m`) is not symmetric:
/// Gaussian elimination with structural pivoting over `model_m`'s
/// structure; `None` if `model_m` is structurally singular.
pub fn gauss_kernel(c: &mut Context, model_m: &[Vec<Expr>]) -> Option<KernelSpec> {
    let n = model_m.len();
    let (args, m, f) = arguments(c, model_m, false);
    let b: Vec<Vec<Expr>> = f.iter().map(|&e| vec![e]).collect();
    let (x, pivots) = gauss_solve_scaled(c, &m, &b, 0)?;
    let guards = pivots.iter().map(|p| p.guard(c)).collect();
    Some(KernelSpec {
        name: NAME.into(),
        doc: "u̇ = M⁻¹ f for a given `m` (n × n, row-major, as `mass_matrix` returns it; the entries that are numbers in this model's M are not read) and `f` (as `forcing` returns it), by Gaussian elimination over the structure of this model's M: compose `mass_matrix`, `forcing` and `solve` instead of `udot` to keep the pieces apart. `Err(SingularConfiguration { index })` if pivot `index` of the elimination is within √ε of its row's scale.".into(),
        args,
        shape: Shape::Vector(n),
        outputs: x.into_iter().map(|row| row[0]).collect(),
        guards,
        form: KernelForm::Straight,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lower::lower;

    #[test]
    fn ldlt_solve_kernel_solves_and_keeps_the_structure() {
        // the model's M: [[a, 0], [0, 2]] — the solve reads m₀₀ only
        let mut c = Context::new();
        let a = c.var("a");
        let (zero, two) = (c.zero(), c.int(2));
        let k = ldlt_kernel(&mut c, &[vec![a, zero], vec![zero, two]]);
        assert_eq!(k.args[0].symbols.len(), 4);
        let inputs: Vec<Symbol> = k.args.iter().flat_map(|a| a.symbols.clone()).collect();
        let p = lower(&c, &inputs, &k.outputs, &k.guards).expect("lowers");
        // m = [[4, 9], [9, 9]] (entries other than m₀₀ not read), f = [2, 3]
        let x = p
            .eval(&[4.0, 9.0, 9.0, 9.0, 2.0, 3.0])
            .expect("positive pivots");
        assert_eq!(x, vec![0.5, 1.5]);
        // a non-positive pivot is pivot 0's error
        assert_eq!(p.eval(&[-4.0, 0.0, 0.0, 0.0, 2.0, 3.0]), Err(0));
    }

    #[test]
    fn gauss_solve_kernel_solves_a_non_symmetric_m() {
        // the model's M: [[a, 1], [b, c]]: m₀₁ = 1 is not read
        let mut c = Context::new();
        let (a, b, d) = (c.var("a"), c.var("b"), c.var("c"));
        let one = c.one();
        let k = gauss_kernel(&mut c, &[vec![a, one], vec![b, d]]).expect("regular");
        let inputs: Vec<Symbol> = k.args.iter().flat_map(|a| a.symbols.clone()).collect();
        let p = lower(&c, &inputs, &k.outputs, &k.guards).expect("lowers");
        // [[2, 1], [1, 3]] x = [3, 4]: x = [1, 1]
        let x = p.eval(&[2.0, 7.0, 1.0, 3.0, 3.0, 4.0]).expect("regular");
        assert!(
            (x[0] - 1.0).abs() < 1e-15 && (x[1] - 1.0).abs() < 1e-15,
            "{x:?}"
        );
    }
}
