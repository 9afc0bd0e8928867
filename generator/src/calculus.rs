//! Differentiation, substitution, numeric interpretation and `simplify`.
//!
//! All passes walk the reachable DAG in id order (children first) with a
//! per-pass table, so shared subexpressions are processed once and deep
//! graphs never recurse. Derivatives with respect to a symbol are memoised in
//! the context across calls.

use crate::expr::{Context, Expr, Func, Node, Symbol};
use crate::number::Number;
use rustc_hash::FxHashMap;
use std::collections::HashMap;
use std::ops::Add;

impl Context {
    /// ∂e/∂s, memoised across calls.
    ///
    /// ```
    /// use kanegen::Context;
    /// let mut c = Context::default();
    /// let x = c.symbol("x");
    /// let xe = c.sym(x);
    /// let s = c.sin(xe);
    /// let e = c.mul(xe, s); // x sin x
    /// let d = c.diff(e, x); // sin x + x cos x
    /// let at = |v: f64| c.eval(d, &|_| v);
    /// assert!((at(0.5) - (0.5f64.sin() + 0.5 * 0.5f64.cos())).abs() < 1e-15);
    /// ```
    pub fn diff(&mut self, e: Expr, s: Symbol) -> Expr {
        if let Some(&d) = self.diff_cache.get(&(e, s)) {
            return d;
        }
        // the nodes below e not yet differentiated by s; the walk stops at
        // a differentiated node (all of whose descendants are, too), so a
        // row sharing most of its DAG with earlier ones (Kane's rows and
        // their accelerations) costs only its own nodes. The same nodes are
        // differentiated, in the same (id) order, as by a walk over all of
        // reachable(e), except those free of s (derivative 0).
        let mut table: FxHashMap<Expr, Expr> = FxHashMap::default();
        let mut todo: Vec<Expr> = Vec::new();
        let mut stack = vec![e];
        while let Some(x) = stack.pop() {
            if table.contains_key(&x) {
                continue;
            }
            if let Some(&d) = self.diff_cache.get(&(x, s)) {
                table.insert(x, d);
                continue;
            }
            // a node free of s: its derivative is 0, nothing below it need
            // be visited (nor differentiated)
            if !self.may_depend_on(x, s) {
                let zero = self.zero();
                table.insert(x, zero);
                continue;
            }
            // a placeholder marks x visited; replaced below, before use
            table.insert(x, x);
            todo.push(x);
            match self.node(x) {
                Node::Num(_) | Node::Sym(_) | Node::Pi => {}
                Node::Add(_, t) | Node::Mul(_, t) => stack.extend(t.iter().map(|&(c, _)| c)),
                Node::Pow(b, p) => stack.extend([*b, *p]),
                Node::Call(_, a) => stack.extend(a.iter().copied()),
            }
        }
        todo.sort_unstable();
        for n in todo {
            let d = self.differentiate_node(n, &table, &|sym| (sym == s).then_some(Number::ONE));
            self.diff_cache.insert((n, s), d);
            table.insert(n, d);
        }
        table[&e]
    }

    /// Directional (forward-mode) derivative: Σₛ ∂e/∂s · ds, where `ds`
    /// gives each symbol's derivative (absent = 0). With `ds` the time
    /// derivatives of the coordinates, speeds and time, this is the total time
    /// derivative. Many roots at once share one table.
    pub fn derivative_along(&mut self, roots: &[Expr], ds: &HashMap<Symbol, Expr>) -> Vec<Expr> {
        let order = self.reachable(roots);
        let mut table: FxHashMap<Expr, Expr> =
            FxHashMap::with_capacity_and_hasher(order.len(), Default::default());
        let zero = self.zero();
        for &n in &order {
            let d = match self.node(n) {
                Node::Sym(s) => ds.get(s).copied().unwrap_or(zero),
                _ => self.differentiate_node(n, &table, &|_| None),
            };
            table.insert(n, d);
        }
        roots.iter().map(|r| table[r]).collect()
    }

    /// Total time derivative of one expression (see [`Context::derivative_along`]).
    pub fn time_derivative(&mut self, e: Expr, ds: &HashMap<Symbol, Expr>) -> Expr {
        self.derivative_along(&[e], ds)[0]
    }

    /// d(node) from the derivatives of its children (in `table`); `sym_d`
    /// gives a constant derivative for a symbol (used by `diff`).
    fn differentiate_node(
        &mut self,
        n: Expr,
        table: &FxHashMap<Expr, Expr>,
        sym_d: &dyn Fn(Symbol) -> Option<Number>,
    ) -> Expr {
        let d = |x: &Expr| table[x];
        match self.node(n).clone() {
            Node::Num(_) | Node::Pi => self.zero(),
            Node::Sym(s) => {
                let k = sym_d(s).unwrap_or(Number::ZERO);
                self.num(k)
            }
            Node::Add(_, ts) => {
                let items: Vec<(Expr, Number)> = ts.iter().map(|(t, k)| (d(t), *k)).collect();
                self.linear_combination(items)
            }
            Node::Mul(_, fs) => {
                // d(Π bᵢ^eᵢ) = (Π bᵢ^eᵢ) · Σ eᵢ · dbᵢ / bᵢ ; exponents merge, so
                // the 1/bᵢ cancels exactly against bᵢ^eᵢ.
                let mut terms = Vec::new();
                for (b, k) in fs.iter() {
                    let db = d(b);
                    if self.is_zero(db) {
                        continue;
                    }
                    let inv = self.powi(*b, -1);
                    let kn = self.num(*k);
                    terms.push(self.mul_all([n, kn, db, inv]));
                }
                self.add_all(terms)
            }
            Node::Pow(b, x) => {
                // d(b^x) = b^x (dx ln b + x db / b)
                let (db, dx) = (d(&b), d(&x));
                let lnb = self.ln(b);
                let t1 = self.mul(dx, lnb);
                let inv = self.powi(b, -1);
                let t2 = self.mul_all([x, db, inv]);
                let s = self.add(t1, t2);
                self.mul(n, s)
            }
            Node::Call(f, a) => {
                let x = a[0];
                let dx = d(&x);
                match f {
                    Func::Sin => {
                        let c = self.cos(x);
                        self.mul(c, dx)
                    }
                    Func::Cos => {
                        let s = self.sin(x);
                        let m = self.mul(s, dx);
                        self.neg(m)
                    }
                    Func::Tan => {
                        let t2 = self.powi(n, 2);
                        let one = self.one();
                        let s = self.add(one, t2);
                        self.mul(s, dx)
                    }
                    Func::Atan => {
                        let x2 = self.powi(x, 2);
                        let one = self.one();
                        let s = self.add(one, x2);
                        self.div(dx, s)
                    }
                    Func::Exp => self.mul(n, dx),
                    Func::Ln => self.div(dx, x),
                    Func::Abs => {
                        let s = self.sign(x);
                        self.mul(s, dx)
                    }
                    Func::Sign => self.zero(),
                    Func::Atan2 => {
                        // atan2(y, x): (x dy − y dx) / (x² + y²)
                        let (y, xx) = (a[0], a[1]);
                        let (dy, dxx) = (d(&y), d(&xx));
                        let p = self.mul(xx, dy);
                        let q = self.mul(y, dxx);
                        let num = self.sub(p, q);
                        let y2 = self.powi(y, 2);
                        let x2 = self.powi(xx, 2);
                        let den = self.add(y2, x2);
                        self.div(num, den)
                    }
                    Func::Clamp => {
                        // almost everywhere: dx inside (lo, hi), dlo below, dhi above
                        let (lo, hi) = (a[1], a[2]);
                        let (dlo, dhi) = (d(&lo), d(&hi));
                        let half = self.rat(1, 2);
                        let xl = self.sub(x, lo);
                        let hx = self.sub(hi, x);
                        let s_lo = self.sign(xl);
                        let s_hi = self.sign(hx);
                        let inside = {
                            let s = self.add(s_lo, s_hi);
                            self.mul(half, s)
                        };
                        let one = self.one();
                        let below = {
                            let s = self.sub(one, s_lo);
                            self.mul(half, s)
                        };
                        let above = {
                            let s = self.sub(one, s_hi);
                            self.mul(half, s)
                        };
                        let t1 = self.mul(inside, dx);
                        let t2 = self.mul(below, dlo);
                        let t3 = self.mul(above, dhi);
                        self.add_all([t1, t2, t3])
                    }
                }
            }
        }
    }

    /// Replaces symbols by expressions (simultaneously), re-canonicalising.
    pub fn subst(&mut self, e: Expr, map: &HashMap<Symbol, Expr>) -> Expr {
        self.subst_many(&[e], map)[0]
    }

    /// [`Context::subst`] on many roots sharing one table.
    pub fn subst_many(&mut self, roots: &[Expr], map: &HashMap<Symbol, Expr>) -> Vec<Expr> {
        let mut by_expr: HashMap<Expr, Expr> = HashMap::with_capacity(map.len());
        for (&s, &v) in map {
            let k = self.sym(s);
            by_expr.insert(k, v);
        }
        self.replace_many(roots, &by_expr)
    }

    /// Replaces whole subexpressions (e.g. `sin ψ` by a fresh symbol),
    /// simultaneously, re-canonicalising bottom-up.
    pub fn replace_many(&mut self, roots: &[Expr], map: &HashMap<Expr, Expr>) -> Vec<Expr> {
        let order = self.reachable(roots);
        let mut table: FxHashMap<Expr, Expr> =
            FxHashMap::with_capacity_and_hasher(order.len(), Default::default());
        for &n in &order {
            let r = if let Some(&v) = map.get(&n) {
                v
            } else {
                let changed = self.node(n).children().iter().any(|c| table[c] != *c);
                if changed {
                    self.rebuild(n, &|c| table[&c])
                } else {
                    n
                }
            };
            table.insert(n, r);
        }
        roots.iter().map(|r| table[r]).collect()
    }

    /// Numeric value of each root, with `env` giving every symbol's value.
    /// Unknown symbols evaluate to NaN.
    pub fn eval_many(&self, roots: &[Expr], env: &dyn Fn(Symbol) -> f64) -> Vec<f64> {
        let order = self.reachable(roots);
        let mut table: FxHashMap<Expr, f64> =
            FxHashMap::with_capacity_and_hasher(order.len(), Default::default());
        for &n in &order {
            let v = match self.node(n) {
                Node::Num(k) => k.to_f64(),
                Node::Pi => std::f64::consts::PI,
                Node::Sym(s) => env(*s),
                Node::Add(c, ts) => ts
                    .iter()
                    .fold(c.to_f64(), |acc, (t, k)| acc + k.to_f64() * table[t]),
                Node::Mul(c, fs) => fs
                    .iter()
                    .fold(c.to_f64(), |acc, (b, k)| acc * pow_f64(table[b], *k)),
                Node::Pow(b, x) => libm::pow(table[b], table[x]),
                Node::Call(f, a) => {
                    let args: Vec<f64> = a.iter().map(|x| table[x]).collect();
                    f.apply(&args)
                }
            };
            table.insert(n, v);
        }
        roots.iter().map(|r| table[r]).collect()
    }

    /// Numeric value of one expression.
    pub fn eval(&self, e: Expr, env: &dyn Fn(Symbol) -> f64) -> f64 {
        self.eval_many(&[e], env)[0]
    }

    /// Simplifies with identities that are not applied at construction:
    /// `k·A·sin²x + k·A·cos²x → k·A` inside every sum, bottom-up, wherever a
    /// pair is found (each application shortens the expression).
    pub fn simplify(&mut self, e: Expr) -> Expr {
        self.simplify_many(&[e])[0]
    }

    /// [`Context::simplify`] on many roots sharing one table.
    pub fn simplify_many(&mut self, roots: &[Expr]) -> Vec<Expr> {
        let order = self.reachable(roots);
        let mut table: FxHashMap<Expr, Expr> =
            FxHashMap::with_capacity_and_hasher(order.len(), Default::default());
        for &n in &order {
            let changed = self.node(n).children().iter().any(|c| table[c] != *c);
            let r = if changed {
                self.rebuild(n, &|c| table[&c])
            } else {
                n
            };
            let r = self.pythagorean(r);
            table.insert(n, r);
        }
        roots.iter().map(|r| table[r]).collect()
    }

    /// One sum: repeatedly merge `k·A·sin²x` with `k·A·cos²x` into `k·A`.
    fn pythagorean(&mut self, e: Expr) -> Expr {
        let Node::Add(c, ts) = self.node(e).clone() else {
            return e;
        };
        let mut terms: Vec<(Expr, Number)> = ts.to_vec();
        'outer: loop {
            for i in 0..terms.len() {
                let (t, k) = terms[i];
                let factors: Vec<(Expr, Number)> = match self.node(t) {
                    Node::Mul(_, fs) => fs.to_vec(),
                    _ => vec![(t, Number::ONE)],
                };
                for (j, &(b, p)) in factors.iter().enumerate() {
                    let Node::Call(Func::Sin, a) = self.node(b).clone() else {
                        continue;
                    };
                    if p.as_integer().is_none_or(|p| p < 2) {
                        continue;
                    }
                    let x = a[0];
                    let cos_x = self.cos(x);
                    let sin_x = self.sin(x);
                    // A = t / sin²x ; partner = A · cos²x
                    let mut rest: Vec<Expr> = Vec::new();
                    for (m, &(bb, pp)) in factors.iter().enumerate() {
                        let pn = self.num(pp);
                        if m != j {
                            rest.push(self.pow(bb, pn));
                        }
                    }
                    let reduced_sin = {
                        let pm2 = self.num(p.add(Number::int(-2)));
                        self.pow(sin_x, pm2)
                    };
                    rest.push(reduced_sin);
                    let a_expr = self.mul_all(rest);
                    let cos2 = self.powi(cos_x, 2);
                    let partner = self.mul(a_expr, cos2);
                    if let Some(pos) = terms.iter().position(|&(tt, kk)| tt == partner && kk == k) {
                        let (hi, lo) = if pos > i { (pos, i) } else { (i, pos) };
                        terms.remove(hi);
                        terms.remove(lo);
                        let cn = self.num(c);
                        let rest_sum =
                            self.linear_combination(terms.iter().copied().chain([(a_expr, k)]));
                        let new = self.add(cn, rest_sum);
                        let Node::Add(c2, ts2) = self.node(new).clone() else {
                            return new;
                        };
                        if c2 != c {
                            // the constant changed: restart from the new sum
                            return self.pythagorean(new);
                        }
                        terms = ts2.to_vec();
                        continue 'outer;
                    }
                }
            }
            break;
        }
        let cn = self.num(c);
        let s = self.linear_combination(terms);
        self.add(cn, s)
    }
}

/// `x^k` for a constant exponent, as the emitted code computes it.
pub fn pow_f64(x: f64, k: Number) -> f64 {
    if let Some(n) = k.as_integer() {
        if let Ok(n) = i32::try_from(n) {
            return powi_f64(x, n);
        }
    }
    libm::pow(x, k.to_f64())
}

/// Integer power by repeated squaring (the same multiplication tree as the
/// lowered code, so interpreter and kernels agree to rounding).
pub fn powi_f64(x: f64, n: i32) -> f64 {
    let mut e = n.unsigned_abs();
    let mut base = x;
    let mut acc = 1.0;
    while e > 0 {
        if e & 1 == 1 {
            acc *= base;
        }
        e >>= 1;
        if e > 0 {
            base *= base;
        }
    }
    if n < 0 {
        1.0 / acc
    } else {
        acc
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::tests::x_and_y as xy;

    #[test]
    fn diff_of_product_and_chain() {
        // d/dx (x sin x) = sin x + x cos x
        let (mut c, x, _) = xy();
        let (sin, cos) = (c.sin(x), c.cos(x));
        let e = c.mul(x, sin);
        let x_cos = c.mul(x, cos);
        let sx = c.symbol("x");
        assert_eq!(c.diff(e, sx), c.add(sin, x_cos));
    }

    #[test]
    fn pythagorean_identity() {
        // y sin²x + y cos²x + x = x + y
        let (mut c, x, y) = xy();
        let squares = [c.sin(x), c.cos(x)].map(|t| c.powi(t, 2));
        let terms = squares.map(|t| c.mul(y, t));
        let e = c.add_all(terms.into_iter().chain([x]));
        let r = c.simplify(e);
        assert_eq!(r, c.add(x, y));
    }

    #[test]
    fn substitution_recanonicalises() {
        // (x − y) with x → y is 0
        let (mut c, x, y) = xy();
        let e = c.sub(x, y);
        let sx = c.symbol("x");
        let r = c.subst(e, &HashMap::from([(sx, y)]));
        assert!(c.is_zero(r));
    }
}
