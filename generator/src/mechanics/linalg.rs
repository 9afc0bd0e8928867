//! Symbolic linear solves unrolled over the structure of the matrix:
//! LDLᵀ for symmetric positive-definite mass matrices (no pivot search, the
//! pivots become run-time guards relative to M's diagonal) and Gaussian
//! elimination with structural pivoting for the small general systems of
//! constraint elimination (dependent speeds, constraint forces), whose
//! symbolic pivots come with their row's scale for run-time guards.

use crate::expr::{Context, Expr};
use crate::lower::Tolerance;

/// An LDLᵀ factorisation of a symmetric matrix, unrolled over its
/// structure (symbolic zeros drop out); reused for many right-hand sides
/// (u̇, and the columns of the Jacobian).
pub struct Ldlt {
    l: Vec<Vec<Expr>>,
    d: Vec<Expr>,
    dinv: Vec<Expr>,
}

impl Ldlt {
    /// Factors M = L D Lᵀ with no pivot search.
    pub fn factor(ctx: &mut Context, m: &[Vec<Expr>]) -> Ldlt {
        let n = m.len();
        let zero = ctx.zero();
        let mut l = vec![vec![zero; n]; n];
        let mut d = vec![zero; n];
        let mut dinv = vec![zero; n];
        for j in 0..n {
            let mut terms = vec![m[j][j]];
            for k in 0..j {
                if !ctx.is_zero(l[j][k]) {
                    let l2 = ctx.powi(l[j][k], 2);
                    let t = ctx.mul(l2, d[k]);
                    terms.push(ctx.neg(t));
                }
            }
            d[j] = ctx.add_all(terms);
            dinv[j] = ctx.powi(d[j], -1);
            for i in j + 1..n {
                let mut terms = vec![m[i][j]];
                for k in 0..j {
                    if !ctx.is_zero(l[i][k]) && !ctx.is_zero(l[j][k]) {
                        let t = ctx.mul_all([l[i][k], l[j][k], d[k]]);
                        terms.push(ctx.neg(t));
                    }
                }
                let s = ctx.add_all(terms);
                l[i][j] = ctx.mul(s, dinv[j]);
            }
        }
        Ldlt { l, d, dinv }
    }

    /// The pivots dᵢ: strictly positive for M symmetric positive definite.
    pub fn pivots(&self) -> &[Expr] {
        &self.d
    }

    /// The run-time guards of the pivots, relative to M's scale: dₖ − τ·Mₖₖ
    /// must be > 0, τ = [`Tolerance::Pivot`] (64 ε of the kernel's scalar).
    /// dₖ/Mₖₖ is the fraction of Mₖₖ left once the speeds before k are
    /// eliminated; at dₖ ≤ 64 ε·Mₖₖ it is rounding noise (M is numerically
    /// singular in that direction). Mₖₖ ≥ dₖ for M positive definite, and a
    /// NaN anywhere fails the guard.
    pub fn pivot_guards(&self, ctx: &mut Context, m: &[Vec<Expr>]) -> Vec<Expr> {
        let tol = Tolerance::Pivot.expr(ctx);
        self.d
            .iter()
            .zip(m)
            .enumerate()
            .map(|(k, (&d, row))| {
                let t = ctx.mul(tol, row[k]);
                ctx.sub(d, t)
            })
            .collect()
    }

    /// x = M⁻¹ f: L y = f, D z = y, Lᵀ x = z.
    pub fn solve(&self, ctx: &mut Context, f: &[Expr]) -> Vec<Expr> {
        let n = f.len();
        let (l, dinv) = (&self.l, &self.dinv);
        let zero = ctx.zero();
        let mut y = vec![zero; n];
        for i in 0..n {
            let mut terms = vec![f[i]];
            for k in 0..i {
                if !ctx.is_zero(l[i][k]) && !ctx.is_zero(y[k]) {
                    let t = ctx.mul(l[i][k], y[k]);
                    terms.push(ctx.neg(t));
                }
            }
            y[i] = ctx.add_all(terms);
        }
        let mut x = vec![zero; n];
        for i in (0..n).rev() {
            let mut terms = vec![ctx.mul(y[i], dinv[i])];
            for k in i + 1..n {
                if !ctx.is_zero(l[k][i]) && !ctx.is_zero(x[k]) {
                    let t = ctx.mul(l[k][i], x[k]);
                    terms.push(ctx.neg(t));
                }
            }
            x[i] = ctx.add_all(terms);
        }
        x
    }
}

/// Solves M x = f symbolically by an LDLᵀ factorisation unrolled over the
/// structure of M. Returns x and the pivots dᵢ, which must be strictly
/// positive for M symmetric positive definite.
pub fn ldlt_solve(ctx: &mut Context, m: &[Vec<Expr>], f: &[Expr]) -> (Vec<Expr>, Vec<Expr>) {
    let fac = Ldlt::factor(ctx, m);
    let x = fac.solve(ctx, f);
    (x, fac.d)
}

/// Solves A X = B (A square, B with any number of columns) by Gaussian
/// elimination, choosing as pivot of each column the first remaining row
/// whose entry is not symbolically zero (preferring a nonzero constant).
/// Returns X and the pivots that are not constants (the caller guards them
/// at run time), or `None` if A is structurally singular.
pub fn gauss_solve(
    ctx: &mut Context,
    a: &[Vec<Expr>],
    b: &[Vec<Expr>],
) -> Option<(Vec<Vec<Expr>>, Vec<Expr>)> {
    let (x, pivots) = gauss_solve_scaled(ctx, a, b, 0)?;
    Some((x, pivots.into_iter().map(|p| p.pivot).collect()))
}

/// A symbolic pivot of [`gauss_solve_scaled`] and the scale of its row.
#[derive(Clone, Copy, Debug)]
pub struct ScaledPivot {
    /// The pivot (the eliminated diagonal entry).
    pub pivot: Expr,
    /// Σ |entries| of its row at elimination: A's from the pivot's column
    /// on, and B's first `scale_cols` columns.
    pub scale: Expr,
}

impl ScaledPivot {
    /// The run-time guard |pivot| − τ·scale (> 0 required), τ =
    /// [`Tolerance::Singular`] (√ε of the kernel's scalar): a pivot within
    /// √ε of its row's scale is a singular configuration.
    pub fn guard(&self, ctx: &mut Context) -> Expr {
        let tol = Tolerance::Singular.expr(ctx);
        let a = ctx.abs(self.pivot);
        let t = ctx.mul(tol, self.scale);
        ctx.sub(a, t)
    }
}

/// [`gauss_solve`], returning with each non-constant pivot its row's scale:
/// the magnitudes of the row's entries in A and in B's first `scale_cols`
/// columns (e.g. the coefficients of the independent speeds, but not a
/// constant term of different units).
pub fn gauss_solve_scaled(
    ctx: &mut Context,
    a: &[Vec<Expr>],
    b: &[Vec<Expr>],
    scale_cols: usize,
) -> Option<(Vec<Vec<Expr>>, Vec<ScaledPivot>)> {
    let n = a.len();
    let cols = b.first().map_or(0, |r| r.len());
    let mut a: Vec<Vec<Expr>> = a.to_vec();
    let mut b: Vec<Vec<Expr>> = b.to_vec();
    let mut symbolic_pivots = Vec::new();
    for j in 0..n {
        let candidates: Vec<usize> = (j..n).filter(|&i| !ctx.is_zero(a[i][j])).collect();
        let p = candidates
            .iter()
            .copied()
            .find(|&i| ctx.as_number(a[i][j]).is_some())
            .or_else(|| candidates.first().copied())?;
        a.swap(j, p);
        b.swap(j, p);
        let piv = a[j][j];
        if ctx.as_number(piv).is_none() {
            let row: Vec<Expr> = a[j][j..]
                .iter()
                .chain(b[j].iter().take(scale_cols))
                .filter(|&&e| !ctx.is_zero(e))
                .copied()
                .collect();
            let magnitudes: Vec<Expr> = row.into_iter().map(|e| ctx.abs(e)).collect();
            let scale = ctx.add_all(magnitudes);
            symbolic_pivots.push(ScaledPivot { pivot: piv, scale });
        }
        let inv = ctx.powi(piv, -1);
        for i in j + 1..n {
            if ctx.is_zero(a[i][j]) {
                continue;
            }
            let factor = ctx.mul(a[i][j], inv);
            let (pivot_a, pivot_b) = (a[j].clone(), b[j].clone());
            for (x, &p) in a[i].iter_mut().zip(&pivot_a).skip(j) {
                let t = ctx.mul(factor, p);
                *x = ctx.sub(*x, t);
            }
            for (x, &p) in b[i].iter_mut().zip(&pivot_b) {
                let t = ctx.mul(factor, p);
                *x = ctx.sub(*x, t);
            }
        }
    }
    let zero = ctx.zero();
    let mut x = vec![vec![zero; cols]; n];
    for i in (0..n).rev() {
        let inv = ctx.powi(a[i][i], -1);
        for k in 0..cols {
            let mut terms = vec![b[i][k]];
            for (j, xj) in x.iter().enumerate().skip(i + 1) {
                if !ctx.is_zero(a[i][j]) {
                    let t = ctx.mul(a[i][j], xj[k]);
                    terms.push(ctx.neg(t));
                }
            }
            let s = ctx.add_all(terms);
            x[i][k] = ctx.mul(s, inv);
        }
    }
    Some((x, symbolic_pivots))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_solves_a_symbolic_system_with_a_structural_zero_pivot() {
        let mut c = Context::new();
        let (a, b, k) = (c.var("a"), c.var("b"), c.var("k"));
        let (zero, one, two) = (c.zero(), c.one(), c.int(2));
        // [[0, a], [b, 1]] x = [[1], [k]]  → x1 = 1/a, x0 = (k − 1/a)/b
        let m = vec![vec![zero, a], vec![b, one]];
        let rhs = vec![vec![one], vec![k]];
        let (x, piv) = gauss_solve(&mut c, &m, &rhs).expect("nonsingular");
        assert_eq!(piv.len(), 2);
        let env = |s| match c.symbol_name(s) {
            "a" => 2.0,
            "b" => 4.0,
            "k" => 3.0,
            _ => f64::NAN,
        };
        assert!((c.eval(x[1][0], &env) - 0.5).abs() < 1e-15);
        assert!((c.eval(x[0][0], &env) - 0.625).abs() < 1e-15);
        let singular = vec![vec![zero, a], vec![zero, two]];
        assert!(gauss_solve(&mut c, &singular, &rhs).is_none());
    }

    /// Evaluates a guard through lowering (the reserved tolerance symbols
    /// become their f64 values); `true` if it passes.
    fn passes(c: &Context, guard: Expr, names: &[&str], values: &[f64]) -> bool {
        let inputs: Vec<_> = names
            .iter()
            .map(|n| c.find_symbol(n).expect("symbol"))
            .collect();
        let p = crate::lower::lower(c, &inputs, &[], &[guard]).expect("lowers");
        p.eval(values).is_ok()
    }

    #[test]
    fn ldlt_pivot_guards_are_relative_to_the_diagonal() {
        let mut c = Context::new();
        let (a, b, d) = (c.var("a"), c.var("b"), c.var("d"));
        // M = [[a, b], [b, d]]: d₁ = d − b²/a
        let m = vec![vec![a, b], vec![b, d]];
        let fac = Ldlt::factor(&mut c, &m);
        let g = fac.pivot_guards(&mut c, &m);
        let names = ["a", "b", "d"];
        // well conditioned, a large scale: passes
        assert!(passes(&c, g[1], &names, &[1e6, 0.0, 1e6]));
        // d₁/M₁₁ = 1e-6: passes; = 1e-15 (below 64 ε): fails, though > 0
        assert!(passes(&c, g[1], &names, &[1.0, 1.0, 1.0 + 1e-6]));
        let tiny = 1.0 + 1e-15;
        assert!(tiny - 1.0 > 0.0);
        assert!(!passes(&c, g[1], &names, &[1.0, 1.0, tiny]));
        // a small scale alone does not fail a guard: M = 1e-20·I passes
        assert!(passes(&c, g[1], &names, &[1e-20, 0.0, 1e-20]));
        assert!(!passes(&c, g[0], &names, &[f64::NAN, 0.0, 1.0]));
    }

    #[test]
    fn constraint_pivot_guards_are_relative_to_the_row() {
        let mut c = Context::new();
        let (x, y) = (c.var("x"), c.var("y"));
        // x·ẋ + y·ẏ = 0 for the dependent ẏ: A = [y], B = [[−x]]
        let nx = c.neg(x);
        let (_, piv) = gauss_solve_scaled(&mut c, &[vec![y]], &[vec![nx]], 1).expect("solves");
        assert_eq!(piv.len(), 1);
        let g = piv[0].guard(&mut c);
        let names = ["x", "y"];
        assert!(passes(&c, g, &names, &[0.0, 1e-9]));
        assert!(passes(&c, g, &names, &[1.0, 1e-6]));
        assert!(!passes(&c, g, &names, &[1.0, 1e-9]));
        assert!(!passes(&c, g, &names, &[1.0, 0.0]));
    }
}
