//! The polynomial view: an expression expanded as a polynomial in chosen
//! variables (any expressions treated as atoms: a symbol `x`, `cos ψ`,
//! `sin ψ`) with expression coefficients; exact integrals of such
//! polynomials; truncation by total order in designated small quantities.
//!
//! Harmonic balance is built on this: the projection
//! ∫₀^{2π} cosᵐψ sinⁿψ dψ has a closed form and radial integrals of
//! polynomials in x are exact, so no quadrature error enters the derived
//! equations.

use crate::expr::{Context, Expr, Node};
use crate::number::Number;
use std::collections::{BTreeMap, HashMap};
use std::ops::Mul;

/// Why an expression has no polynomial view in the requested variables.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PolyError {
    /// A variable appears inside a function, a non-integer or negative power.
    #[error("expression is not a polynomial in the chosen variables: a variable occurs in `{0}`")]
    NotPolynomial(String),
}

/// A polynomial Σ cₖ · Π varsᵢ^kᵢ with expression coefficients; the map key
/// is the exponent vector (one entry per variable).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Poly {
    /// The variables (atoms), in order.
    pub vars: Vec<Expr>,
    /// Exponent vector → coefficient (never zero).
    pub terms: BTreeMap<Vec<u32>, Expr>,
}

impl Poly {
    fn zero(vars: &[Expr]) -> Poly {
        Poly {
            vars: vars.to_vec(),
            terms: BTreeMap::new(),
        }
    }

    fn constant(ctx: &Context, vars: &[Expr], c: Expr) -> Poly {
        let mut p = Poly::zero(vars);
        if !ctx.is_zero(c) {
            p.terms.insert(vec![0; vars.len()], c);
        }
        p
    }

    /// The coefficient of a monomial (zero if absent).
    pub fn coefficient(&self, ctx: &mut Context, exps: &[u32]) -> Expr {
        match self.terms.get(exps) {
            Some(&c) => c,
            None => ctx.zero(),
        }
    }

    /// Highest total degree (0 for the zero polynomial).
    pub fn degree(&self) -> u32 {
        self.terms.keys().map(|k| k.iter().sum()).max().unwrap_or(0)
    }

    /// Drops every monomial whose weighted order Σ wᵢkᵢ exceeds `max_order`
    /// (weights 0 for variables that are not small quantities).
    pub fn truncate(&self, weights: &[u32], max_order: u32) -> Poly {
        let mut p = Poly::zero(&self.vars);
        for (k, &c) in &self.terms {
            let order: u32 = k
                .iter()
                .zip(weights.iter().chain(std::iter::repeat(&0)))
                .map(|(a, w)| a * w)
                .sum();
            if order <= max_order {
                p.terms.insert(k.clone(), c);
            }
        }
        p
    }
}

impl Context {
    /// Expands `e` as a polynomial in `vars`. Coefficients are expressions
    /// free of the variables (they are not expanded themselves).
    pub fn to_poly(&mut self, e: Expr, vars: &[Expr]) -> Result<Poly, PolyError> {
        let order = self.reachable(&[e]);
        let var_index: HashMap<Expr, usize> =
            vars.iter().enumerate().map(|(i, &v)| (v, i)).collect();
        // which nodes contain a variable
        let mut depends: HashMap<Expr, bool> = HashMap::with_capacity(order.len());
        for &n in &order {
            let d =
                var_index.contains_key(&n) || self.node(n).children().iter().any(|c| depends[c]);
            depends.insert(n, d);
        }
        let mut table: HashMap<Expr, Poly> = HashMap::new();
        for &n in &order {
            if !depends[&n] {
                continue;
            }
            let p = if let Some(&i) = var_index.get(&n) {
                let mut k = vec![0; vars.len()];
                k[i] = 1;
                let one = self.one();
                let mut p = Poly::zero(vars);
                p.terms.insert(k, one);
                p
            } else {
                match self.node(n).clone() {
                    Node::Add(c, ts) => {
                        let cn = self.num(c);
                        let mut acc = Poly::constant(self, vars, cn);
                        for (t, k) in ts.iter() {
                            let kt = self.num(*k);
                            let pt = self.poly_of(*t, &depends, &table, vars);
                            let scaled = self.poly_scale(&pt, kt);
                            acc = self.poly_add(&acc, &scaled);
                        }
                        acc
                    }
                    Node::Mul(c, fs) => {
                        let cn = self.num(c);
                        let mut acc = Poly::constant(self, vars, cn);
                        for (b, k) in fs.iter() {
                            if depends[b] {
                                let Some(p) = k.as_integer().filter(|&p| p >= 0) else {
                                    return Err(PolyError::NotPolynomial(self.display(n)));
                                };
                                let pb = table[b].clone();
                                for _ in 0..p {
                                    acc = self.poly_mul(&acc, &pb);
                                }
                            } else {
                                let kn = self.num(*k);
                                let f = self.pow(*b, kn);
                                acc = self.poly_scale(&acc, f);
                            }
                        }
                        acc
                    }
                    _ => return Err(PolyError::NotPolynomial(self.display(n))),
                }
            };
            table.insert(n, p);
        }
        Ok(self.poly_of(e, &depends, &table, vars))
    }

    fn poly_of(
        &self,
        e: Expr,
        depends: &HashMap<Expr, bool>,
        table: &HashMap<Expr, Poly>,
        vars: &[Expr],
    ) -> Poly {
        if depends[&e] {
            table[&e].clone()
        } else {
            Poly::constant(self, vars, e)
        }
    }

    /// Sum of two polynomials in the same variables.
    pub fn poly_add(&mut self, a: &Poly, b: &Poly) -> Poly {
        let mut r = a.clone();
        for (k, &c) in &b.terms {
            let v = match r.terms.get(k) {
                Some(&old) => self.add(old, c),
                None => c,
            };
            if self.is_zero(v) {
                r.terms.remove(k);
            } else {
                r.terms.insert(k.clone(), v);
            }
        }
        r
    }

    /// A polynomial times a variable-free expression.
    pub fn poly_scale(&mut self, a: &Poly, f: Expr) -> Poly {
        let mut r = Poly::zero(&a.vars);
        for (k, &c) in &a.terms {
            let v = self.mul(c, f);
            if !self.is_zero(v) {
                r.terms.insert(k.clone(), v);
            }
        }
        r
    }

    /// Product of two polynomials in the same variables.
    pub fn poly_mul(&mut self, a: &Poly, b: &Poly) -> Poly {
        let mut acc: BTreeMap<Vec<u32>, Vec<Expr>> = BTreeMap::new();
        for (ka, &ca) in &a.terms {
            for (kb, &cb) in &b.terms {
                let k: Vec<u32> = ka.iter().zip(kb).map(|(x, y)| x + y).collect();
                let c = self.mul(ca, cb);
                acc.entry(k).or_default().push(c);
            }
        }
        self.poly_collect(&a.vars, acc)
    }

    /// The polynomial in `vars` whose coefficient of each exponent vector is
    /// the sum of the terms gathered for it (zero sums dropped).
    fn poly_collect(&mut self, vars: &[Expr], acc: BTreeMap<Vec<u32>, Vec<Expr>>) -> Poly {
        let mut r = Poly::zero(vars);
        for (k, cs) in acc {
            let v = self.add_all(cs);
            if !self.is_zero(v) {
                r.terms.insert(k, v);
            }
        }
        r
    }

    /// The polynomial back as an expression.
    pub fn poly_to_expr(&mut self, p: &Poly) -> Expr {
        let mut terms = Vec::with_capacity(p.terms.len());
        for (k, &c) in &p.terms {
            let mut fs = vec![c];
            for (i, &e) in k.iter().enumerate() {
                if e > 0 {
                    fs.push(self.powi(p.vars[i], e as i64));
                }
            }
            terms.push(self.mul_all(fs));
        }
        self.add_all(terms)
    }

    /// ∫₀^{2π} of the polynomial over ψ, where `cos_var` and `sin_var` are
    /// the indices of cos ψ and sin ψ among its variables (and nothing else
    /// depends on ψ). Exact: ∫₀^{2π} cosᵐψ sinⁿψ dψ = 2π (m−1)!!(n−1)!!/(m+n)!!
    /// for even m, n, and 0 otherwise. The result no longer has those two
    /// variables (their exponents are zero).
    pub fn integrate_period(&mut self, p: &Poly, cos_var: usize, sin_var: usize) -> Poly {
        let pi = self.pi();
        let mut acc: BTreeMap<Vec<u32>, Vec<Expr>> = BTreeMap::new();
        for (k, &c) in &p.terms {
            let (m, n) = (k[cos_var], k[sin_var]);
            let Some(w) = trig_moment(m, n) else { continue };
            let mut key = k.clone();
            key[cos_var] = 0;
            key[sin_var] = 0;
            let wn = self.num(w.mul(Number::int(2)));
            let t = self.mul_all([wn, pi, c]);
            acc.entry(key).or_default().push(t);
        }
        self.poly_collect(&p.vars, acc)
    }

    /// ∫ₐᵇ of the polynomial with respect to variable `var` (which must be a
    /// plain symbol, e.g. the radial station x), bounds any expressions.
    pub fn integrate_var(&mut self, p: &Poly, var: usize, lo: Expr, hi: Expr) -> Poly {
        let mut acc: BTreeMap<Vec<u32>, Vec<Expr>> = BTreeMap::new();
        for (k, &c) in &p.terms {
            let e = k[var] as i64 + 1;
            let hb = self.powi(hi, e);
            let lb = self.powi(lo, e);
            let diff = self.sub(hb, lb);
            let inv = self.rat(1, e);
            let t = self.mul_all([c, diff, inv]);
            let mut key = k.clone();
            key[var] = 0;
            acc.entry(key).or_default().push(t);
        }
        self.poly_collect(&p.vars, acc)
    }
}

/// (1/2π) ∫₀^{2π} cosᵐψ sinⁿψ dψ as an exact rational, None if zero.
pub fn trig_moment(m: u32, n: u32) -> Option<Number> {
    if m % 2 == 1 || n % 2 == 1 {
        return None;
    }
    let dfact = |k: u32| -> Number {
        let mut acc = Number::ONE;
        let mut i = k as i64;
        while i > 1 {
            acc = acc.mul(Number::int(i));
            i -= 2;
        }
        acc
    };
    let num = dfact(m.saturating_sub(1)).mul(dfact(n.saturating_sub(1)));
    Some(num.mul(dfact(m + n).recip()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trig_moments_match_known_values() {
        assert_eq!(trig_moment(0, 0), Some(Number::ONE));
        assert_eq!(trig_moment(2, 0), Some(Number::rational(1, 2)));
        assert_eq!(trig_moment(2, 2), Some(Number::rational(1, 8)));
        assert_eq!(trig_moment(4, 0), Some(Number::rational(3, 8)));
        assert_eq!(trig_moment(1, 1), None);
    }

    #[test]
    fn integrate_polynomial_in_x() {
        let mut c = Context::new();
        let x = c.var("x");
        let a = c.var("a");
        let e = {
            let x2 = c.powi(x, 2);
            c.mul(a, x2)
        };
        let p = c.to_poly(e, &[x]).unwrap();
        let zero = c.zero();
        let one = c.one();
        let r = c.integrate_var(&p, 0, zero, one);
        let v = c.poly_to_expr(&r);
        let third = c.rat(1, 3);
        assert_eq!(v, c.mul(third, a));
    }
}
