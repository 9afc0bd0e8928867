//! Random expressions for property tests of the symbolic engine.
//!
//! An [`Ast`] is a plain tree evaluated directly in f64 in its own order
//! ([`Ast::eval`]), independently of the engine; [`Ast::build`] constructs
//! the same expression through the engine's canonicalising constructors.
//! Every operation is defined on the whole real line (divisions by 1 + b²,
//! logarithms of 1 + a², …), so random points never leave the domain.
//!
//! [`Ast::eval`] also returns a rounding-error magnitude `m` (absolute error
//! bound divided by machine epsilon, propagated through the derivative of
//! each operation), so that comparisons can use a tolerance that is honest
//! for cancelling sums.
//!
//! This file is also compiled into the crate's build script (by `#[path]`),
//! which emits a set of these expressions as Rust kernels.

use kanegen::{Context, Expr, Symbol};
use proptest::prelude::*;

/// A random expression over variables `x0`, `x1`, `x2`.
#[derive(Clone, Debug)]
pub enum Ast {
    /// variable `x{i}`
    Var(usize),
    /// rational constant n/d
    Const(i32, i32),
    /// a + b
    Add(Box<Ast>, Box<Ast>),
    /// a − b
    Sub(Box<Ast>, Box<Ast>),
    /// a · b
    Mul(Box<Ast>, Box<Ast>),
    /// a / (1 + b²)
    Div(Box<Ast>, Box<Ast>),
    /// −a
    Neg(Box<Ast>),
    /// aⁿ, 0 ≤ n ≤ 4
    PowI(Box<Ast>, i32),
    /// (1 + a²)^(p/q)
    PowQ(Box<Ast>, i32, i32),
    /// sin a
    Sin(Box<Ast>),
    /// cos a
    Cos(Box<Ast>),
    /// exp(a / (1 + a²))
    Exp(Box<Ast>),
    /// ln(1 + a²)
    Ln(Box<Ast>),
    /// atan2(a, 1 + b²)
    Atan2(Box<Ast>, Box<Ast>),
    /// √(1 + a²)
    Sqrt(Box<Ast>),
    /// |a| (not smooth)
    Abs(Box<Ast>),
    /// clamp(a, −1/2, 1/2) (not smooth)
    Clamp(Box<Ast>),
}

/// Number of variables.
pub const VARS: usize = 3;

/// The strategy: trees of depth ≤ 5; `smooth` leaves out |a| and clamp.
pub fn ast(smooth: bool) -> BoxedStrategy<Ast> {
    let leaf = prop_oneof![
        3 => (0..VARS).prop_map(Ast::Var),
        1 => (-5i32..=5, 1i32..=4).prop_map(|(n, d)| Ast::Const(n, d)),
    ];
    leaf.prop_recursive(5, 48, 2, move |inner| {
        let b = |a: Ast| Box::new(a);
        type Weighted = (u32, BoxedStrategy<Ast>);
        let unary = |w: u32, op: fn(Box<Ast>) -> Ast| -> Weighted {
            (w, inner.clone().prop_map(move |x| op(b(x))).boxed())
        };
        let binary = |w: u32, op: fn(Box<Ast>, Box<Ast>) -> Ast| -> Weighted {
            let pair = (inner.clone(), inner.clone());
            (w, pair.prop_map(move |(x, y)| op(b(x), b(y))).boxed())
        };
        let mut options: Vec<Weighted> = vec![
            binary(4, Ast::Add),
            binary(3, Ast::Sub),
            binary(4, Ast::Mul),
            binary(2, Ast::Div),
            unary(1, Ast::Neg),
            (
                2,
                (inner.clone(), 0i32..=4)
                    .prop_map(move |(x, n)| Ast::PowI(b(x), n))
                    .boxed(),
            ),
            (
                1,
                (inner.clone(), -3i32..=3, 1i32..=3)
                    .prop_map(move |(x, p, q)| Ast::PowQ(b(x), p, q))
                    .boxed(),
            ),
            unary(2, Ast::Sin),
            unary(2, Ast::Cos),
            unary(1, Ast::Exp),
            unary(1, Ast::Ln),
            binary(1, Ast::Atan2),
            unary(1, Ast::Sqrt),
        ];
        if !smooth {
            options.push(unary(1, Ast::Abs));
            options.push(unary(1, Ast::Clamp));
        }
        proptest::strategy::Union::new_weighted(options)
    })
    .boxed()
}

/// The variable names, as symbols of `ctx`.
pub fn symbols(ctx: &mut Context) -> Vec<Symbol> {
    (0..VARS).map(|i| ctx.symbol(&format!("x{i}"))).collect()
}

impl Ast {
    /// Builds the expression through the engine's constructors.
    pub fn build(&self, c: &mut Context) -> Expr {
        let one = c.one();
        let one_plus_sq = |c: &mut Context, e: Expr| {
            let s = c.powi(e, 2);
            c.add(one, s)
        };
        // `c.op(args)` of the built arguments
        macro_rules! apply {
            ($op:ident($($arg:ident),+)) => {{
                $(let $arg = $arg.build(c);)+
                c.$op($($arg),+)
            }};
        }
        match self {
            Ast::Var(i) => c.var(&format!("x{i}")),
            Ast::Const(n, d) => c.rat(*n as i64, *d as i64),
            Ast::Add(a, b) => apply!(add(a, b)),
            Ast::Sub(a, b) => apply!(sub(a, b)),
            Ast::Mul(a, b) => apply!(mul(a, b)),
            Ast::Div(a, b) => {
                let (a, b) = (a.build(c), b.build(c));
                let d = one_plus_sq(c, b);
                c.div(a, d)
            }
            Ast::Neg(a) => apply!(neg(a)),
            Ast::PowI(a, n) => {
                let a = a.build(c);
                c.powi(a, *n as i64)
            }
            Ast::PowQ(a, p, q) => {
                let a = a.build(c);
                let base = one_plus_sq(c, a);
                let e = c.rat(*p as i64, *q as i64);
                c.pow(base, e)
            }
            Ast::Sin(a) => apply!(sin(a)),
            Ast::Cos(a) => apply!(cos(a)),
            Ast::Exp(a) => {
                let a = a.build(c);
                let d = one_plus_sq(c, a);
                let q = c.div(a, d);
                c.exp(q)
            }
            Ast::Ln(a) => {
                let a = a.build(c);
                let d = one_plus_sq(c, a);
                c.ln(d)
            }
            Ast::Atan2(a, b) => {
                let (a, b) = (a.build(c), b.build(c));
                let d = one_plus_sq(c, b);
                c.atan2(a, d)
            }
            Ast::Sqrt(a) => {
                let a = a.build(c);
                let d = one_plus_sq(c, a);
                c.sqrt(d)
            }
            Ast::Abs(a) => apply!(abs(a)),
            Ast::Clamp(a) => {
                let a = a.build(c);
                let lo = c.rat(-1, 2);
                let hi = c.rat(1, 2);
                c.clamp(a, lo, hi)
            }
        }
    }

    /// Direct evaluation in tree order: (value, rounding-error magnitude).
    pub fn eval(&self, x: &[f64]) -> (f64, f64) {
        // unary f with derivative df at the argument
        fn un(m: f64, f: f64, df: f64) -> (f64, f64) {
            (f, df.abs() * m + f.abs())
        }
        match self {
            Ast::Var(i) => (x[*i], x[*i].abs()),
            Ast::Const(n, d) => {
                let v = *n as f64 / *d as f64;
                (v, v.abs())
            }
            Ast::Add(a, b) | Ast::Sub(a, b) => {
                let ((va, ma), (vb, mb)) = (a.eval(x), b.eval(x));
                let v = if matches!(self, Ast::Add(..)) {
                    va + vb
                } else {
                    va - vb
                };
                (v, ma + mb + v.abs())
            }
            Ast::Mul(a, b) => {
                let ((va, ma), (vb, mb)) = (a.eval(x), b.eval(x));
                let v = va * vb;
                (v, vb.abs() * ma + va.abs() * mb + v.abs())
            }
            Ast::Div(a, b) => {
                let ((va, ma), (vb, mb)) = (a.eval(x), b.eval(x));
                let d = 1.0 + vb * vb;
                let v = va / d;
                // d(a/d)/db = −2ab/d²
                (
                    v,
                    ma / d + (2.0 * va * vb / (d * d)).abs() * mb + 3.0 * v.abs(),
                )
            }
            Ast::Neg(a) => {
                let (va, ma) = a.eval(x);
                (-va, ma)
            }
            Ast::PowI(a, n) => {
                let (va, ma) = a.eval(x);
                let v = va.powi(*n);
                let dv = if *n == 0 {
                    0.0
                } else {
                    *n as f64 * va.powi(*n - 1)
                };
                (v, dv.abs() * ma + (*n as f64) * v.abs())
            }
            Ast::PowQ(a, p, q) => {
                let (va, ma) = a.eval(x);
                let base = 1.0 + va * va;
                let k = *p as f64 / *q as f64;
                let v = base.powf(k);
                let dv = k * base.powf(k - 1.0) * 2.0 * va;
                (v, dv.abs() * ma + 4.0 * v.abs())
            }
            Ast::Sin(a) => {
                let (va, ma) = a.eval(x);
                un(ma, va.sin(), va.cos())
            }
            Ast::Cos(a) => {
                let (va, ma) = a.eval(x);
                un(ma, va.cos(), -va.sin())
            }
            Ast::Exp(a) => {
                let (va, ma) = a.eval(x);
                let d = 1.0 + va * va;
                let arg = va / d;
                let v = arg.exp();
                let darg = (1.0 - va * va) / (d * d);
                (v, (v * darg).abs() * ma + 4.0 * v.abs())
            }
            Ast::Ln(a) => {
                let (va, ma) = a.eval(x);
                let d = 1.0 + va * va;
                let v = d.ln();
                (v, (2.0 * va / d).abs() * ma + 2.0 * v.abs() + 1.0)
            }
            Ast::Atan2(a, b) => {
                let ((va, ma), (vb, mb)) = (a.eval(x), b.eval(x));
                let d = 1.0 + vb * vb;
                let v = va.atan2(d);
                let r2 = va * va + d * d;
                // ∂/∂a = d/r², ∂/∂b = −a·2b/r²
                (
                    v,
                    (d / r2) * ma + (2.0 * va * vb / r2).abs() * mb + 2.0 * v.abs(),
                )
            }
            Ast::Sqrt(a) => {
                let (va, ma) = a.eval(x);
                let d = 1.0 + va * va;
                let v = d.sqrt();
                (v, (va / v).abs() * ma + 2.0 * v)
            }
            Ast::Abs(a) => {
                let (va, ma) = a.eval(x);
                (va.abs(), ma)
            }
            Ast::Clamp(a) => {
                let (va, ma) = a.eval(x);
                let v = va.clamp(-0.5, 0.5);
                (v, if v == va { ma } else { v.abs() })
            }
        }
    }

    /// True if no non-smooth operation occurs.
    pub fn is_smooth(&self) -> bool {
        match self {
            Ast::Var(_) | Ast::Const(..) => true,
            Ast::Abs(_) | Ast::Clamp(_) => false,
            Ast::Add(a, b)
            | Ast::Sub(a, b)
            | Ast::Mul(a, b)
            | Ast::Div(a, b)
            | Ast::Atan2(a, b) => a.is_smooth() && b.is_smooth(),
            Ast::Neg(a)
            | Ast::PowI(a, _)
            | Ast::PowQ(a, ..)
            | Ast::Sin(a)
            | Ast::Cos(a)
            | Ast::Exp(a)
            | Ast::Ln(a)
            | Ast::Sqrt(a) => a.is_smooth(),
        }
    }
}

/// The expressions the build script compiles into kernels: a fixed,
/// deterministic sample (proptest's deterministic runner).
pub fn compiled_sample(count: usize) -> Vec<Ast> {
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let strategy = ast(false);
    (0..count)
        .filter_map(|_| strategy.new_tree(&mut runner).ok().map(|t| t.current()))
        .collect()
}

/// Number of expressions the build script compiles.
pub const COMPILED_COUNT: usize = 96;

/// Deterministic points in [−1.5, 1.5]³ for the compiled-kernel test.
pub fn sample_points(count: usize) -> Vec<[f64; VARS]> {
    let mut s: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 * 3.0 - 1.5
    };
    (0..count).map(|_| [next(), next(), next()]).collect()
}
