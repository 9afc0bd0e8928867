//! Series operations on expressions: truncation of a Taylor series in a
//! bookkeeping parameter ([`truncate`]), full expansion as a polynomial
//! ([`expand`]), the symbols an expression reaches ([`symbols_of`]), and
//! copying expressions from one context into another under new names
//! ([`transplant`]).
//!
//! These are what a perturbation derivation needs of the engine (the rotor
//! layer's harmonic balance orders its small quantities with [`truncate`]
//! and hands its results to a model's context with [`transplant`]); they
//! know nothing of what the expressions mean.

use crate::expr::{Context, Expr, Node, Symbol};
use crate::number::Number;
use std::collections::HashMap;
use std::ops::Mul;

/// Taylor expansion in a bookkeeping parameter η to `order`: each small
/// symbol s of weight w is replaced by ηʷ s, the series in η is cut after
/// ηᵒʳᵈᵉʳ and η set to 1. Works on any expression (sin β → β at order 1,
/// cos β → 1 − β²/2 at order 2, …); symbols not in `small` are of order 0.
///
/// ```
/// use kanegen::{series, Context};
/// let mut c = Context::new();
/// let x = c.symbol("x");
/// let xe = c.sym(x);
/// let s = c.sin(xe);
/// let cut = series::truncate(&mut c, s, &[(x, 1)], 3); // x − x³/6
/// let want = 0.1 - 0.1f64.powi(3) / 6.0;
/// assert!((c.eval(cut, &|_| 0.1) - want).abs() < 1e-16);
/// ```
pub fn truncate(c: &mut Context, e: Expr, small: &[(Symbol, u32)], order: u32) -> Expr {
    let eta_sym = c.symbol("__eta");
    let eta = c.sym(eta_sym);
    let map: HashMap<Symbol, Expr> = small
        .iter()
        .map(|&(s, w)| {
            let se = c.sym(s);
            let ew = c.powi(eta, w as i64);
            (s, c.mul(ew, se))
        })
        .collect();
    let scaled = c.subst(e, &map);
    let zero = c.zero();
    let at_zero: HashMap<Symbol, Expr> = HashMap::from([(eta_sym, zero)]);
    let mut terms = Vec::new();
    let mut d = scaled;
    let mut factorial = Number::ONE;
    for k in 0..=order {
        if k > 0 {
            d = c.diff(d, eta_sym);
            factorial = factorial.mul(Number::int(k as i64));
        }
        let v = c.subst(d, &at_zero);
        let k_inv = c.num(factorial.recip());
        terms.push(c.mul(k_inv, v));
    }
    c.add_all(terms)
}

/// Fully expands `e` as a polynomial in `vars` (coefficients rational
/// numbers times the remaining factors), back as an expression; `e`
/// unchanged if it is not a polynomial in `vars`. Canonical: equal
/// polynomials give equal ids.
pub fn expand(c: &mut Context, e: Expr, vars: &[Expr]) -> Expr {
    match c.to_poly(e, vars) {
        Ok(p) => c.poly_to_expr(&p),
        Err(_) => e,
    }
}

/// Every symbol the roots reach, as expressions, in id order (the
/// variables to [`expand`] in).
pub fn symbols_of(c: &Context, roots: &[Expr]) -> Vec<Expr> {
    c.reachable(roots)
        .into_iter()
        .filter(|&n| matches!(c.node(n), Node::Sym(_)))
        .collect()
}

/// Copies expressions of `src` into `dst`, each symbol replaced by
/// `map(dst, name)` (an expression of `dst`), rebuilt through `dst`'s
/// canonical constructors: how a model uses a derivation made in a context
/// of its own with its own symbols and quantities (e.g. μ as the hub's
/// speed over ΩR). With `map` giving each name's symbol, a copy into the
/// source context itself returns the roots unchanged.
pub fn transplant(
    src: &Context,
    roots: &[Expr],
    dst: &mut Context,
    map: &mut dyn FnMut(&mut Context, &str) -> Expr,
) -> Vec<Expr> {
    let order = src.reachable(roots);
    let mut table: HashMap<Expr, Expr> = HashMap::with_capacity(order.len());
    for &n in &order {
        let r = match src.node(n).clone() {
            Node::Num(k) => dst.num(k),
            Node::Pi => dst.pi(),
            Node::Sym(sy) => map(dst, src.symbol_name(sy)),
            Node::Add(k, ts) => {
                let items: Vec<(Expr, Number)> = ts.iter().map(|&(t, w)| (table[&t], w)).collect();
                let kc = dst.num(k);
                let sum = dst.linear_combination(items);
                dst.add(kc, sum)
            }
            Node::Mul(k, fs) => {
                let mut items = vec![dst.num(k)];
                for &(b, e) in fs.iter() {
                    let en = dst.num(e);
                    items.push(dst.pow(table[&b], en));
                }
                dst.mul_all(items)
            }
            Node::Pow(b, e) => dst.pow(table[&b], table[&e]),
            Node::Call(f, args) => {
                let a: Vec<Expr> = args.iter().map(|x| table[x]).collect();
                dst.call(f, &a)
            }
        };
        table.insert(n, r);
    }
    roots.iter().map(|r| table[r]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn xy(c: &mut Context) -> (Symbol, Symbol, Expr, Expr) {
        let (x, y) = (c.symbol("x"), c.symbol("y"));
        let (xe, ye) = (c.sym(x), c.sym(y));
        (x, y, xe, ye)
    }

    /// (1 + x)³ cut at order 2 is 1 + 3x + 3x², and with y of weight 2,
    /// (x + y)² cut at order 2 is x² alone (2xy is of order 3, y² of 4):
    /// compared as canonical expansions, so a wrong coefficient or a kept
    /// term gives a different id.
    #[test]
    fn truncation_of_known_polynomials_keeps_exactly_the_low_orders() {
        let mut c = Context::new();
        let (x, y, xe, ye) = xy(&mut c);
        let one = c.one();
        let opx = c.add(one, xe);
        let cube = c.powi(opx, 3);
        let cut = truncate(&mut c, cube, &[(x, 1)], 2);
        let got = expand(&mut c, cut, &[xe]);
        let want = {
            let three = c.int(3);
            let a = c.mul(three, xe);
            let x2 = c.powi(xe, 2);
            let b = c.mul(three, x2);
            c.add_all([one, a, b])
        };
        assert_eq!(got, want, "{}", c.display(got));
        let sum = c.add(xe, ye);
        let square = c.powi(sum, 2);
        let cut = truncate(&mut c, square, &[(x, 1), (y, 2)], 2);
        let got = expand(&mut c, cut, &[xe, ye]);
        let x2 = c.powi(xe, 2);
        assert_eq!(got, x2, "{}", c.display(got));
        // order 0 keeps the part free of small quantities
        let cut = truncate(&mut c, cube, &[(x, 1)], 0);
        assert_eq!(cut, one);
    }

    /// cos x cut at order 2 is 1 − x²/2 (a function, not a polynomial,
    /// expanded by its derivatives at zero).
    #[test]
    fn truncation_expands_functions_by_their_taylor_series() {
        let mut c = Context::new();
        let (x, _, xe, _) = xy(&mut c);
        let cos = c.cos(xe);
        let cut = truncate(&mut c, cos, &[(x, 1)], 2);
        let got = expand(&mut c, cut, &[xe]);
        let want = {
            let one = c.one();
            let half = c.rat(-1, 2);
            let x2 = c.powi(xe, 2);
            let t = c.mul(half, x2);
            c.add(one, t)
        };
        assert_eq!(got, want, "{}", c.display(got));
    }

    /// (x + y)² and x² + 2xy + y² expand to the same id; an expression that
    /// is no polynomial in the variables comes back unchanged.
    #[test]
    fn expansion_is_canonical() {
        let mut c = Context::new();
        let (_, _, xe, ye) = xy(&mut c);
        let sum = c.add(xe, ye);
        let square = c.powi(sum, 2);
        let spelled = {
            let two = c.int(2);
            let x2 = c.powi(xe, 2);
            let y2 = c.powi(ye, 2);
            let xy2 = c.mul_all([two, xe, ye]);
            c.add_all([x2, xy2, y2])
        };
        assert_ne!(square, spelled, "the test needs two different forms");
        let a = expand(&mut c, square, &[xe, ye]);
        let b = expand(&mut c, spelled, &[xe, ye]);
        assert_eq!(a, b);
        let s = c.sin(xe);
        assert_eq!(expand(&mut c, s, &[xe]), s);
    }

    /// The symbols of y sin x + 3 are x and y, and a constant has none.
    #[test]
    fn symbols_of_finds_every_symbol_and_nothing_else() {
        let mut c = Context::new();
        let (_, _, xe, ye) = xy(&mut c);
        let z = c.var("z");
        let s = c.sin(xe);
        let p = c.mul(ye, s);
        let three = c.int(3);
        let e = c.add(p, three);
        let mut got = symbols_of(&c, &[e]);
        got.sort();
        let mut want = vec![xe, ye];
        want.sort();
        assert_eq!(got, want);
        assert!(!got.contains(&z));
        assert!(symbols_of(&c, &[three]).is_empty());
    }

    /// A copy into a fresh context evaluates as the original; a renaming
    /// x → 2z evaluates as the original at x = 2z; and copying the copy
    /// back into the source context returns the original ids.
    #[test]
    fn transplant_preserves_evaluation_and_round_trips() {
        let mut a = Context::new();
        let (x, _, xe, ye) = xy(&mut a);
        let e = {
            let s = a.sin(xe);
            let pi = a.pi();
            let q = a.div(ye, xe);
            let p = a.powi(s, 3);
            let at = a.call(crate::Func::Atan2, &[ye, xe]);
            a.add_all([p, q, pi, at])
        };
        let f = a.mul(xe, ye);
        let env_a = |s: Symbol| if s == x { 0.7 } else { -1.3 };
        let want = a.eval_many(&[e, f], &env_a);
        let mut b = Context::new();
        b.var("unrelated");
        let moved = transplant(&a, &[e, f], &mut b, &mut |c, n| c.var(n));
        let env_b = |s: Symbol| match b.symbol_name(s) {
            "x" => 0.7,
            "y" => -1.3,
            other => panic!("unexpected symbol {other}"),
        };
        assert_eq!(b.eval_many(&moved, &env_b), want);
        let back = transplant(&b, &moved, &mut a, &mut |c, n| c.var(n));
        assert_eq!(back, vec![e, f]);
        let mut r = Context::new();
        let renamed = transplant(&a, &[e], &mut r, &mut |c, n| match n {
            "x" => {
                let two = c.int(2);
                let z = c.var("z");
                c.mul(two, z)
            }
            other => c.var(other),
        });
        let env_r = |s: Symbol| match r.symbol_name(s) {
            "z" => 0.35,
            _ => -1.3,
        };
        let got = r.eval(renamed[0], &env_r);
        assert!((got - want[0]).abs() < 1e-15, "{got} vs {}", want[0]);
    }
}
