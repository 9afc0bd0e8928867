//! The expression arena: hash-consed nodes addressed by small `Copy` ids, and
//! the canonicalising constructors.
//!
//! Every expression is built through [`Context`]'s constructors, which put it
//! in canonical form before interning it:
//! - sums are flat `c + Σ kᵢ·tᵢ` with like terms collected, terms sorted by id;
//! - products are flat `c · Π bᵢ^eᵢ` with like bases collected (exponents
//!   added), bases sorted by id; a numeric factor distributes over a sum;
//! - constants are exact rationals where possible ([`Number`]) and are folded;
//! - the usual identities hold by construction (x+0, x·0, x·1, x⁰, x¹,
//!   sin(−x) = −sin x, cos(−x) = cos x, |−x| = |x|, …).
//!
//! A node is interned after its children, so a child's id is always smaller
//! than its parent's: sorting ids ascending is a topological order, which
//! every pass uses instead of recursion (no stack overflow on deep graphs).

use crate::number::Number;
use rustc_hash::FxHashMap;
use std::ops::{Add, Mul};

/// An expression: an index into a [`Context`]. Equal ids ⇔ equal structure.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Expr(pub(crate) u32);

impl Expr {
    /// The raw index (stable within one context).
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// A symbol: an index into the context's symbol table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Symbol(pub(crate) u32);

/// Elementary functions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Func {
    /// sine
    Sin,
    /// cosine
    Cos,
    /// tangent
    Tan,
    /// arctangent
    Atan,
    /// natural exponential
    Exp,
    /// natural logarithm
    Ln,
    /// absolute value
    Abs,
    /// sign: −1, 0 or 1
    Sign,
    /// `atan2(y, x)`
    Atan2,
    /// `clamp(x, lo, hi)` = min(max(x, lo), hi): saturation
    Clamp,
}

impl Func {
    /// Number of arguments.
    pub fn arity(self) -> usize {
        match self {
            Func::Atan2 => 2,
            Func::Clamp => 3,
            _ => 1,
        }
    }

    /// Lower-case name (as printed).
    pub fn name(self) -> &'static str {
        match self {
            Func::Sin => "sin",
            Func::Cos => "cos",
            Func::Tan => "tan",
            Func::Atan => "atan",
            Func::Exp => "exp",
            Func::Ln => "ln",
            Func::Abs => "abs",
            Func::Sign => "sign",
            Func::Atan2 => "atan2",
            Func::Clamp => "clamp",
        }
    }

    /// Numeric value, through `libm` (deterministic on every machine).
    pub fn apply(self, a: &[f64]) -> f64 {
        let x = a.first().copied().unwrap_or(f64::NAN);
        match self {
            Func::Sin => libm::sin(x),
            Func::Cos => libm::cos(x),
            Func::Tan => libm::tan(x),
            Func::Atan => libm::atan(x),
            Func::Exp => libm::exp(x),
            Func::Ln => libm::log(x),
            Func::Abs => libm::fabs(x),
            Func::Sign => sign(x),
            Func::Atan2 => libm::atan2(x, a.get(1).copied().unwrap_or(f64::NAN)),
            Func::Clamp => {
                let lo = a.get(1).copied().unwrap_or(f64::NAN);
                let hi = a.get(2).copied().unwrap_or(f64::NAN);
                clamp(x, lo, hi)
            }
        }
    }
}

/// sign(x): −1, 0 or 1 (NaN stays NaN). The emitted kernels use the same rule.
pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        x
    }
}

/// min(max(x, lo), hi), never panicking (unlike `f64::clamp` with lo > hi).
pub fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    let y = if x < lo { lo } else { x };
    if y > hi {
        hi
    } else {
        y
    }
}

/// One interned node. Children always have smaller ids than the node.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// A constant.
    Num(Number),
    /// A symbol (coordinate, speed, parameter, input, time, …).
    Sym(Symbol),
    /// π.
    Pi,
    /// `c + Σ kᵢ·tᵢ`: at least one term, no term numeric, a sum, or a
    /// product with a coefficient ≠ 1; terms sorted by id; no kᵢ = 0.
    Add(Number, Box<[(Expr, Number)]>),
    /// `c · Π bᵢ^eᵢ`: bases sorted by id, no base numeric, no eᵢ = 0; not a
    /// lone base with c = 1 and e = 1; a lone base with e = 1 is not a sum.
    Mul(Number, Box<[(Expr, Number)]>),
    /// `b^e` with a non-numeric exponent.
    Pow(Expr, Expr),
    /// A function call.
    Call(Func, Box<[Expr]>),
}

impl Node {
    /// The children, in order.
    pub fn children(&self) -> Vec<Expr> {
        match self {
            Node::Num(_) | Node::Sym(_) | Node::Pi => Vec::new(),
            Node::Add(_, t) | Node::Mul(_, t) => t.iter().map(|&(e, _)| e).collect(),
            Node::Pow(b, e) => vec![*b, *e],
            Node::Call(_, a) => a.to_vec(),
        }
    }
}

/// A symbol's table entry.
#[derive(Clone, Debug)]
pub struct SymbolInfo {
    /// Name as declared (may be Unicode, e.g. `Δ1`).
    pub name: String,
}

/// The arena: nodes, their intern table, symbols and memo tables.
#[derive(Default)]
pub struct Context {
    nodes: Vec<Node>,
    /// Per node, a 64-bit summary of the symbols below it (bit `id % 64`
    /// of each): a clear bit proves the node does not depend on a symbol
    /// ([`Context::may_depend_on`]; a set bit proves nothing).
    symbol_bits: Vec<u64>,
    /// (the arena's maps hash with `rustc-hash`'s Fx hasher: keys are
    /// small ids and nodes, and SipHash was a tenth of a large derivation)
    intern: FxHashMap<Node, Expr>,
    symbols: Vec<SymbolInfo>,
    symbol_index: FxHashMap<String, Symbol>,
    pub(crate) diff_cache: FxHashMap<(Expr, Symbol), Expr>,
    /// Visit marks for [`Context::reachable`]: mark[i] == epoch ⇔ visited,
    /// so a traversal costs O(visited), not O(arena).
    marks: std::cell::RefCell<(Vec<u32>, u32)>,
}

/// Terms (or factors) sorted by expression, the numbers of equal ones added
/// (coefficients of a sum, exponents of a product), those summing to zero
/// dropped.
fn merge_like(mut terms: Vec<(Expr, Number)>) -> Vec<(Expr, Number)> {
    terms.sort_by_key(|&(e, _)| e);
    let mut merged: Vec<(Expr, Number)> = Vec::with_capacity(terms.len());
    for (e, k) in terms {
        match merged.last_mut() {
            Some((last, acc)) if *last == e => *acc = acc.add(k),
            _ => merged.push((e, k)),
        }
    }
    merged.retain(|&(_, k)| !k.is_zero());
    merged
}

/// The one-argument function constructors of [`Context`]: `name => Func`.
macro_rules! unary {
    ($($(#[$doc:meta])* $name:ident => $func:ident;)*) => {
        $(
            $(#[$doc])*
            pub fn $name(&mut self, x: Expr) -> Expr {
                self.call(Func::$func, &[x])
            }
        )*
    };
}

impl Context {
    /// An empty context.
    pub fn new() -> Context {
        Context::default()
    }

    /// Number of interned nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// True when no node has been interned.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The node behind an id.
    pub fn node(&self, e: Expr) -> &Node {
        &self.nodes[e.index()]
    }

    fn intern(&mut self, n: Node) -> Expr {
        if let Some(&e) = self.intern.get(&n) {
            return e;
        }
        let id = Expr(u32::try_from(self.nodes.len()).expect("expression arena exceeds u32 ids"));
        let bits = match &n {
            Node::Num(_) | Node::Pi => 0,
            Node::Sym(s) => 1u64 << (s.0 % 64),
            Node::Add(_, t) | Node::Mul(_, t) => t
                .iter()
                .fold(0, |a, &(c, _)| a | self.symbol_bits[c.index()]),
            Node::Pow(b, x) => self.symbol_bits[b.index()] | self.symbol_bits[x.index()],
            Node::Call(_, a) => a.iter().fold(0, |acc, c| acc | self.symbol_bits[c.index()]),
        };
        self.symbol_bits.push(bits);
        self.nodes.push(n.clone());
        self.intern.insert(n, id);
        id
    }

    /// False only if `e` certainly does not depend on `s` (its symbol
    /// summary lacks `s`'s bit); true if it may.
    pub fn may_depend_on(&self, e: Expr, s: Symbol) -> bool {
        self.symbol_bits[e.index()] & (1u64 << (s.0 % 64)) != 0
    }

    // ----- symbols and constants -------------------------------------------------

    /// The symbol with this name (created on first use).
    pub fn symbol(&mut self, name: &str) -> Symbol {
        if let Some(&s) = self.symbol_index.get(name) {
            return s;
        }
        let s = Symbol(self.symbols.len() as u32);
        self.symbols.push(SymbolInfo {
            name: name.to_string(),
        });
        self.symbol_index.insert(name.to_string(), s);
        s
    }

    /// Looks a symbol up by name without creating it.
    pub fn find_symbol(&self, name: &str) -> Option<Symbol> {
        self.symbol_index.get(name).copied()
    }

    /// A symbol's name.
    pub fn symbol_name(&self, s: Symbol) -> &str {
        &self.symbols[s.0 as usize].name
    }

    /// The expression for a symbol.
    pub fn sym(&mut self, s: Symbol) -> Expr {
        self.intern(Node::Sym(s))
    }

    /// The symbol named `name`, as an expression.
    pub fn var(&mut self, name: &str) -> Expr {
        let s = self.symbol(name);
        self.sym(s)
    }

    /// A constant.
    pub fn num(&mut self, n: Number) -> Expr {
        self.intern(Node::Num(n))
    }

    /// An integer constant.
    pub fn int(&mut self, n: i64) -> Expr {
        self.num(Number::int(n))
    }

    /// The rational `n/d`.
    pub fn rat(&mut self, n: i64, d: i64) -> Expr {
        self.num(Number::rational(n as i128, d as i128))
    }

    /// A float constant.
    pub fn float(&mut self, x: f64) -> Expr {
        self.num(Number::float(x))
    }

    /// π.
    pub fn pi(&mut self) -> Expr {
        self.intern(Node::Pi)
    }

    /// 0.
    pub fn zero(&mut self) -> Expr {
        self.num(Number::ZERO)
    }

    /// 1.
    pub fn one(&mut self) -> Expr {
        self.num(Number::ONE)
    }

    /// The constant value, if `e` is a constant.
    pub fn as_number(&self, e: Expr) -> Option<Number> {
        match self.node(e) {
            Node::Num(n) => Some(*n),
            _ => None,
        }
    }

    /// True if `e` is exactly zero.
    pub fn is_zero(&self, e: Expr) -> bool {
        self.as_number(e).is_some_and(Number::is_zero)
    }

    // ----- sums ------------------------------------------------------------------

    /// `a + b`.
    pub fn add(&mut self, a: Expr, b: Expr) -> Expr {
        self.add_all([a, b])
    }

    /// `a − b`.
    pub fn sub(&mut self, a: Expr, b: Expr) -> Expr {
        let nb = self.neg(b);
        self.add_all([a, nb])
    }

    /// `−a`.
    pub fn neg(&mut self, a: Expr) -> Expr {
        self.scale(a, Number::MINUS_ONE)
    }

    /// `k·a` for a constant k.
    pub fn scale(&mut self, a: Expr, k: Number) -> Expr {
        let c = self.num(k);
        self.mul(c, a)
    }

    /// Σ of the terms, canonical.
    pub fn add_all<I: IntoIterator<Item = Expr>>(&mut self, items: I) -> Expr {
        let mut constant = Number::ZERO;
        let mut terms: Vec<(Expr, Number)> = Vec::new();
        for e in items {
            self.push_term(e, Number::ONE, &mut constant, &mut terms);
        }
        self.make_add(constant, terms)
    }

    /// Σ kᵢ·eᵢ, canonical.
    pub fn linear_combination<I: IntoIterator<Item = (Expr, Number)>>(&mut self, items: I) -> Expr {
        let mut constant = Number::ZERO;
        let mut terms: Vec<(Expr, Number)> = Vec::new();
        for (e, k) in items {
            self.push_term(e, k, &mut constant, &mut terms);
        }
        self.make_add(constant, terms)
    }

    fn push_term(
        &mut self,
        e: Expr,
        k: Number,
        constant: &mut Number,
        terms: &mut Vec<(Expr, Number)>,
    ) {
        if k.is_zero() {
            return;
        }
        match self.node(e).clone() {
            Node::Num(n) => *constant = constant.add(n.mul(k)),
            Node::Add(c, ts) => {
                *constant = constant.add(c.mul(k));
                terms.extend(ts.iter().map(|&(t, kt)| (t, kt.mul(k))));
            }
            Node::Mul(c, fs) if !c.is_one() => {
                let unit = self.make_mul(Number::ONE, fs.to_vec());
                terms.push((unit, c.mul(k)));
            }
            _ => terms.push((e, k)),
        }
    }

    fn make_add(&mut self, constant: Number, terms: Vec<(Expr, Number)>) -> Expr {
        let merged = merge_like(terms);
        match merged.len() {
            0 => self.num(constant),
            1 if constant.is_zero() => {
                let (e, k) = merged[0];
                let c = self.num(k);
                self.mul(c, e)
            }
            _ => self.intern(Node::Add(constant, merged.into_boxed_slice())),
        }
    }

    // ----- products --------------------------------------------------------------

    /// `a · b`.
    pub fn mul(&mut self, a: Expr, b: Expr) -> Expr {
        self.mul_all([a, b])
    }

    /// `a / b`.
    pub fn div(&mut self, a: Expr, b: Expr) -> Expr {
        let r = self.powi(b, -1);
        self.mul(a, r)
    }

    /// Π of the factors, canonical.
    pub fn mul_all<I: IntoIterator<Item = Expr>>(&mut self, items: I) -> Expr {
        let mut coef = Number::ONE;
        let mut factors: Vec<(Expr, Number)> = Vec::new();
        for e in items {
            match self.node(e) {
                Node::Num(n) => coef = coef.mul(*n),
                Node::Mul(c, fs) => {
                    coef = coef.mul(*c);
                    factors.extend(fs.iter().copied());
                }
                _ => factors.push((e, Number::ONE)),
            }
        }
        self.make_mul(coef, factors)
    }

    fn make_mul(&mut self, coef: Number, factors: Vec<(Expr, Number)>) -> Expr {
        if coef.is_zero() {
            return self.zero();
        }
        let merged = merge_like(factors);
        match merged.as_slice() {
            [] => self.num(coef),
            [(b, k)] if k.is_one() => {
                let b = *b;
                if coef.is_one() {
                    return b;
                }
                if let Node::Add(c, ts) = self.node(b).clone() {
                    // a numeric factor distributes over a sum
                    let mut terms: Vec<(Expr, Number)> =
                        ts.iter().map(|&(t, kt)| (t, kt.mul(coef))).collect();
                    terms.sort_by_key(|&(e, _)| e);
                    return self.make_add(c.mul(coef), terms);
                }
                self.intern(Node::Mul(coef, merged.into_boxed_slice()))
            }
            _ => self.intern(Node::Mul(coef, merged.into_boxed_slice())),
        }
    }

    /// `b^k` for an integer k.
    pub fn powi(&mut self, b: Expr, k: i64) -> Expr {
        let e = self.int(k);
        self.pow(b, e)
    }

    /// √x.
    pub fn sqrt(&mut self, x: Expr) -> Expr {
        let h = self.rat(1, 2);
        self.pow(x, h)
    }

    /// `b^e`.
    pub fn pow(&mut self, b: Expr, e: Expr) -> Expr {
        let Some(k) = self.as_number(e) else {
            if let Some(n) = self.as_number(b) {
                if n.is_one() {
                    return b;
                }
            }
            return self.intern(Node::Pow(b, e));
        };
        if k.is_zero() {
            return self.one();
        }
        if k.is_one() {
            return b;
        }
        match self.node(b).clone() {
            Node::Num(n) => self.num(n.pow(k)),
            Node::Mul(c, fs) if k.as_integer().is_some() => {
                let kk = k.as_integer().unwrap_or(1);
                let fs: Vec<(Expr, Number)> = fs.iter().map(|&(f, ef)| (f, ef.mul(k))).collect();
                self.make_mul(c.powi(kk), fs)
            }
            Node::Mul(c, fs) if fs.len() == 1 && c.is_one() => {
                // (x^a)^k = x^(a·k) for real x wherever x^a is defined, unless
                // a is an integer with |a| ≥ 2 ((x²)^½ = |x|, not x).
                let (f, ef) = fs[0];
                let keep_nested =
                    ef.as_integer().is_some_and(|a| a.abs() >= 2) || matches!(ef, Number::Float(_));
                if keep_nested {
                    self.make_mul(Number::ONE, vec![(b, k)])
                } else {
                    self.make_mul(Number::ONE, vec![(f, ef.mul(k))])
                }
            }
            _ => self.make_mul(Number::ONE, vec![(b, k)]),
        }
    }

    // ----- functions -------------------------------------------------------------

    /// True if `e` is in "negative form": a negative constant, a product with
    /// a negative coefficient, or a sum whose constant (or, if zero, first
    /// term's coefficient) is negative. Exactly one of e and −e is negative
    /// form (for e ≠ 0), which makes odd/even function rules canonical.
    pub fn is_negative_form(&self, e: Expr) -> bool {
        match self.node(e) {
            Node::Num(n) => n.is_negative(),
            Node::Mul(c, _) => c.is_negative(),
            Node::Add(c, ts) => {
                if !c.is_zero() {
                    c.is_negative()
                } else {
                    ts.first().is_some_and(|&(_, k)| k.is_negative())
                }
            }
            _ => false,
        }
    }

    fn odd(&mut self, f: Func, x: Expr) -> Option<Expr> {
        if self.is_negative_form(x) {
            let nx = self.neg(x);
            let r = self.call(f, &[nx]);
            return Some(self.neg(r));
        }
        None
    }

    /// A function call, canonical (folded, odd/even rules applied).
    pub fn call(&mut self, f: Func, args: &[Expr]) -> Expr {
        if args.len() != f.arity() {
            return self.float(f64::NAN);
        }
        let nums: Option<Vec<f64>> = args
            .iter()
            .map(|&a| self.as_number(a).map(Number::to_f64))
            .collect();
        let x = args[0];
        // exact folds first
        match f {
            Func::Sin | Func::Tan | Func::Atan if self.is_zero(x) => return self.zero(),
            Func::Cos | Func::Exp if self.is_zero(x) => return self.one(),
            Func::Ln if self.as_number(x).is_some_and(Number::is_one) => return self.zero(),
            Func::Abs | Func::Sign => {
                if let Some(n) = self.as_number(x) {
                    if let Some((p, q)) = n.as_rational() {
                        return match f {
                            Func::Abs => self.num(Number::rational(p.abs(), q)),
                            _ => self.int(p.signum() as i64),
                        };
                    }
                }
            }
            _ => {}
        }
        if let Some(v) = nums {
            return self.float(f.apply(&v));
        }
        // sin, cos, tan of atan2(y, x): y/r, x/r, y/x with r = √(x² + y²)
        // (no transcendental call; NaN rather than 0 or 1 at x = y = 0)
        if let (Func::Sin | Func::Cos | Func::Tan, Node::Call(Func::Atan2, a)) = (f, self.node(x)) {
            let (y, x) = (a[0], a[1]);
            if f == Func::Tan {
                return self.div(y, x);
            }
            let (x2, y2) = (self.powi(x, 2), self.powi(y, 2));
            let r2 = self.add(x2, y2);
            let r = self.sqrt(r2);
            return self.div(if f == Func::Sin { y } else { x }, r);
        }
        match f {
            Func::Sin | Func::Tan | Func::Atan | Func::Sign => {
                if let Some(r) = self.odd(f, x) {
                    return r;
                }
            }
            Func::Cos | Func::Abs => {
                if self.is_negative_form(x) {
                    let nx = self.neg(x);
                    return self.call(f, &[nx]);
                }
                if f == Func::Abs {
                    if let Node::Call(Func::Abs, _) = self.node(x) {
                        return x;
                    }
                }
            }
            Func::Ln => {
                if let Node::Call(Func::Exp, a) = self.node(x) {
                    return a[0];
                }
            }
            Func::Exp => {
                if let Node::Call(Func::Ln, a) = self.node(x) {
                    return a[0];
                }
            }
            _ => {}
        }
        self.intern(Node::Call(f, args.to_vec().into_boxed_slice()))
    }

    unary! {
        /// sin x
        sin => Sin;
        /// cos x
        cos => Cos;
        /// tan x
        tan => Tan;
        /// atan x
        atan => Atan;
        /// eˣ
        exp => Exp;
        /// ln x
        ln => Ln;
        /// |x|
        abs => Abs;
        /// sign x
        sign => Sign;
    }
    /// atan2(y, x)
    pub fn atan2(&mut self, y: Expr, x: Expr) -> Expr {
        self.call(Func::Atan2, &[y, x])
    }
    /// clamp(x, lo, hi)
    pub fn clamp(&mut self, x: Expr, lo: Expr, hi: Expr) -> Expr {
        self.call(Func::Clamp, &[x, lo, hi])
    }

    /// Rebuilds a node with new children through the canonical constructors.
    pub fn rebuild(&mut self, e: Expr, new: &dyn Fn(Expr) -> Expr) -> Expr {
        match self.node(e).clone() {
            Node::Num(_) | Node::Sym(_) | Node::Pi => e,
            Node::Add(c, ts) => {
                let items: Vec<(Expr, Number)> = ts.iter().map(|&(t, k)| (new(t), k)).collect();
                let c = self.num(c);
                let sum = self.linear_combination(items);
                self.add(c, sum)
            }
            Node::Mul(c, fs) => {
                let mut items = vec![self.num(c)];
                for (b, k) in fs.iter() {
                    let nb = new(*b);
                    let ke = self.num(*k);
                    items.push(self.pow(nb, ke));
                }
                self.mul_all(items)
            }
            Node::Pow(b, x) => {
                let (b, x) = (new(b), new(x));
                self.pow(b, x)
            }
            Node::Call(f, a) => {
                let a: Vec<Expr> = a.iter().map(|&x| new(x)).collect();
                self.call(f, &a)
            }
        }
    }

    /// All nodes reachable from the roots, in topological order (children
    /// first). Iterative: safe on arbitrarily deep graphs.
    pub fn reachable(&self, roots: &[Expr]) -> Vec<Expr> {
        let mut guard = self.marks.borrow_mut();
        let (marks, epoch) = &mut *guard;
        if marks.len() < self.nodes.len() {
            marks.resize(self.nodes.len(), 0);
        }
        *epoch = epoch.wrapping_add(1);
        if *epoch == 0 {
            marks.iter_mut().for_each(|m| *m = 0);
            *epoch = 1;
        }
        let epoch = *epoch;
        let mut stack: Vec<Expr> = roots.to_vec();
        let mut out = Vec::new();
        while let Some(e) = stack.pop() {
            if std::mem::replace(&mut marks[e.index()], epoch) == epoch {
                continue;
            }
            out.push(e);
            match &self.nodes[e.index()] {
                Node::Num(_) | Node::Sym(_) | Node::Pi => {}
                Node::Add(_, t) | Node::Mul(_, t) => stack.extend(t.iter().map(|&(c, _)| c)),
                Node::Pow(b, x) => stack.extend([*b, *x]),
                Node::Call(_, a) => stack.extend(a.iter().copied()),
            }
        }
        out.sort_unstable();
        out
    }

    /// The symbols an expression depends on, sorted.
    pub fn free_symbols(&self, roots: &[Expr]) -> Vec<Symbol> {
        let mut v: Vec<Symbol> = self
            .reachable(roots)
            .into_iter()
            .filter_map(|e| match self.node(e) {
                Node::Sym(s) => Some(*s),
                _ => None,
            })
            .collect();
        v.sort_unstable();
        v
    }

    /// Number of nodes in the DAG reachable from the roots.
    pub fn dag_size(&self, roots: &[Expr]) -> usize {
        self.reachable(roots).len()
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// sin, cos, tan of atan2 are rewritten without transcendental calls
    /// and keep their values (all four quadrants, negated arguments).
    #[test]
    fn trigonometry_of_atan2_is_algebraic() {
        let (mut c, x, y) = x_and_y();
        let ny = c.neg(y);
        for arg in [c.atan2(y, x), c.atan2(ny, x)] {
            let fs = [c.sin(arg), c.cos(arg), c.tan(arg)];
            for &f in &fs {
                assert!(!format!("{:?}", c.node(f)).contains("Atan2"));
            }
            for (xv, yv) in [(0.3, 0.7), (-1.2, 0.4), (-0.5, -2.0), (2.0, -0.1)] {
                let env = |s: Symbol| {
                    if s == c.find_symbol("x").unwrap() {
                        xv
                    } else {
                        yv
                    }
                };
                let a = c.eval(arg, &env);
                for (f, want) in fs.iter().zip([a.sin(), a.cos(), a.tan()]) {
                    let got = c.eval(*f, &env);
                    assert!(
                        (got - want).abs() < 1e-14 * (1.0 + want.abs()),
                        "{got} vs {want}"
                    );
                }
            }
        }
    }

    /// A context with the symbols `x` and `y` (also the calculus tests').
    pub(crate) fn x_and_y() -> (Context, Expr, Expr) {
        let mut c = Context::new();
        let (x, y) = (c.var("x"), c.var("y"));
        (c, x, y)
    }

    #[test]
    fn hash_consing_shares_equal_structure() {
        let (mut c, x, y) = x_and_y();
        let a = c.add(x, y);
        let b = c.add(y, x);
        assert_eq!(a, b);
        let s1 = c.sin(a);
        let s2 = c.sin(b);
        assert_eq!(s1, s2);
    }

    #[test]
    fn identities_hold_by_construction() {
        let mut c = Context::new();
        let x = c.var("x");
        let zero = c.zero();
        let one = c.one();
        assert_eq!(c.add(x, zero), x);
        assert_eq!(c.mul(x, zero), zero);
        assert_eq!(c.mul(x, one), x);
        assert_eq!(c.powi(x, 0), one);
        let xx = c.add(x, x);
        let two = c.int(2);
        assert_eq!(xx, c.mul(two, x));
        let nx = c.neg(x);
        let s = c.sin(nx);
        let sx = c.sin(x);
        assert_eq!(s, c.neg(sx));
        assert_eq!(c.cos(nx), c.cos(x));
        assert_eq!(c.sub(x, x), zero);
        let x2 = c.mul(x, x);
        assert_eq!(x2, c.powi(x, 2));
        let inv = c.div(x2, x);
        assert_eq!(inv, x);
    }

    #[test]
    fn numeric_factor_distributes_so_terms_cancel() {
        let (mut c, x, y) = x_and_y();
        let s = c.add(x, y);
        let two = c.int(2);
        let t = c.mul(two, s);
        let tx = c.mul(two, x);
        let ty = c.mul(two, y);
        let r = c.sub(t, tx);
        let r = c.sub(r, ty);
        assert!(c.is_zero(r));
    }
}
