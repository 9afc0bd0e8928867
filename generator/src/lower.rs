//! Lowering: the expression DAG reachable from a kernel's outputs becomes a
//! straight-line program of scalar operations in topological order.
//!
//! - Common subexpressions are shared twice over: the DAG is hash-consed, and
//!   every operation is value-numbered as it is pushed (so `x·x` made for
//!   `x²` and for `x³` is one operation).
//! - Operations on constants are folded.
//! - Small integer powers become products (square-and-multiply), half-integer
//!   powers a square root times a product, negative powers a division — or,
//!   for a base that is a denominator in several products, a multiplication
//!   by its reciprocal, computed once.
//! - Sums become chains of `+`/`−` with positive terms first; terms that
//!   share a coefficient other than 1 are summed before one multiplication
//!   by it (`k·a + k·b → k·(a + b)`); products keep their numeric
//!   coefficient as one multiplication.
//!
//! - Guards (values that must be > 0, e.g. an LDLᵀ pivot less its
//!   tolerance) are lowered first, one after the other, so each check
//!   precedes every division it protects; their thresholds are
//!   [`Tolerance`]s of the scalar type.
//!
//! The program is what gets emitted as Rust, and [`Program::eval`] runs it
//! directly, so tests can check that lowering never changes a value.

use crate::expr::{clamp, Context, Expr, Func, Node, Symbol};
use std::collections::HashMap;
use std::ops::Neg;

/// A slot: the index of an operation in a [`Program`].
pub type Slot = u32;

/// One scalar operation. Operands are earlier slots.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Op {
    /// The i-th input of the program.
    Input(u32),
    /// A constant (f64 bits).
    Const(u64),
    /// π.
    Pi,
    /// a + b
    Add(Slot, Slot),
    /// a − b
    Sub(Slot, Slot),
    /// a · b
    Mul(Slot, Slot),
    /// a / b
    Div(Slot, Slot),
    /// −a
    Neg(Slot),
    /// √a
    Sqrt(Slot),
    /// a^b (real exponent)
    Powf(Slot, Slot),
    /// a one-argument function
    Call1(Func, Slot),
    /// atan2(y, x)
    Atan2(Slot, Slot),
    /// clamp(x, lo, hi)
    Clamp(Slot, Slot, Slot),
    /// A run-time guard's tolerance, a constant of the scalar type.
    Tolerance(Tolerance),
}

/// The documented error of a kernel whose LDLᵀ pivots are guarded by
/// [`Tolerance::Pivot`] (unrolled, looped or `solve`).
pub const PIVOT_ERROR_DOC: &str = "`Err(NonPositivePivot { index })` if the LDLᵀ pivot of speed `index` is not > 64 ε·M_kk (M not numerically positive definite).";

/// The relative tolerances of the kernels' run-time guards. Each is a
/// constant of the scalar type the kernel computes in (`Real::epsilon()`
/// based, so that `f32` kernels get an `f32` threshold), written in a guard
/// expression as a reserved symbol ([`Tolerance::expr`]) and lowered to
/// [`Op::Tolerance`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Tolerance {
    /// `Real::pivot_tolerance()` = 64 ε (f64: 1.42e-14, f32: 7.63e-6): an
    /// LDLᵀ pivot dₖ ≤ 64 ε · Mₖₖ is rounding noise of the factorisation,
    /// M is numerically singular in that direction.
    Pivot,
    /// `Real::singular_tolerance()` = √ε (f64: 1.49e-8, f32: 3.45e-4): a
    /// configuration-dependent denominator |d| ≤ √ε · scale is a singular
    /// configuration (the divided value amplified beyond 1/√ε).
    Singular,
}

impl Tolerance {
    /// The reserved symbol name standing for the tolerance in guards.
    pub fn symbol_name(self) -> &'static str {
        match self {
            Tolerance::Pivot => "__kanegen_pivot_tolerance",
            Tolerance::Singular => "__kanegen_singular_tolerance",
        }
    }

    /// The tolerance as an expression (the reserved symbol).
    pub fn expr(self, ctx: &mut Context) -> Expr {
        ctx.var(self.symbol_name())
    }

    /// Its value in f64 (what [`Program::eval`] uses).
    pub fn f64_value(self) -> f64 {
        match self {
            Tolerance::Pivot => 64.0 * f64::EPSILON,
            Tolerance::Singular => libm::sqrt(f64::EPSILON),
        }
    }

    /// The `Real` method that yields it in a generated kernel.
    pub fn method(self) -> &'static str {
        match self {
            Tolerance::Pivot => "pivot_tolerance",
            Tolerance::Singular => "singular_tolerance",
        }
    }

    fn of_symbol(name: &str) -> Option<Tolerance> {
        [Tolerance::Pivot, Tolerance::Singular]
            .into_iter()
            .find(|t| t.symbol_name() == name)
    }
}

/// What a failed guard reports: the kernel error it becomes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GuardError {
    /// `KernelError::NonPositivePivot { index }` (an LDLᵀ pivot of M).
    Pivot(usize),
    /// `KernelError::SingularConfiguration { index }` (a denominator of
    /// the kinematic equations or a pivot of the constraint solve).
    Singular(usize),
}

impl Op {
    /// The operand slots, in order (without allocating).
    pub fn operands(&self) -> impl Iterator<Item = Slot> {
        let (slots, n) = match *self {
            Op::Input(_) | Op::Const(_) | Op::Pi | Op::Tolerance(_) => ([0; 3], 0),
            Op::Neg(a) | Op::Sqrt(a) | Op::Call1(_, a) => ([a, 0, 0], 1),
            Op::Add(a, b)
            | Op::Sub(a, b)
            | Op::Mul(a, b)
            | Op::Div(a, b)
            | Op::Powf(a, b)
            | Op::Atan2(a, b) => ([a, b, 0], 2),
            Op::Clamp(a, b, c) => ([a, b, c], 3),
        };
        slots.into_iter().take(n)
    }

    /// True for leaves (inputs and constants), which cost nothing.
    pub fn is_leaf(&self) -> bool {
        matches!(
            self,
            Op::Input(_) | Op::Const(_) | Op::Pi | Op::Tolerance(_)
        )
    }
}

/// Why an expression could not be lowered.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum LowerError {
    /// The expression uses a symbol that is not an input of the kernel.
    #[error("symbol `{0}` is used by the kernel's outputs but is not one of its inputs")]
    UnboundSymbol(String),
}

/// A straight-line program.
#[derive(Debug)]
pub struct Program {
    /// The inputs, in order: `Op::Input(i)` reads `inputs[i]`.
    pub inputs: Vec<Symbol>,
    /// Operations in topological order.
    pub ops: Vec<Op>,
    /// The output slots.
    pub outputs: Vec<Slot>,
    /// The run-time guards, checked where their slots are computed (each
    /// guard's operations are lowered before anything else that uses them,
    /// so the check precedes the divisions it protects).
    pub guards: Vec<Guard>,
}

/// A run-time guard of a [`Program`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Guard {
    /// The slot that must be strictly positive.
    pub slot: Slot,
    /// The error the kernel returns when it is not.
    pub error: GuardError,
}

impl Program {
    /// Number of arithmetic operations and function calls (leaves excluded):
    /// the "operation count after CSE".
    pub fn op_count(&self) -> usize {
        self.ops.iter().filter(|o| !o.is_leaf()).count()
    }

    /// Runs the program on input values (in `inputs` order); returns the
    /// outputs, or `Err(k)` if guard k is not strictly positive.
    pub fn eval(&self, inputs: &[f64]) -> Result<Vec<f64>, usize> {
        let mut v: Vec<f64> = Vec::with_capacity(self.ops.len());
        let guard_at = self.guard_of_slot();
        for (i, op) in self.ops.iter().enumerate() {
            let x = apply(op, &|s| v[s as usize], inputs);
            v.push(x);
            if let Some(&k) = guard_at.get(&(i as Slot)) {
                if x.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
                    return Err(k);
                }
            }
        }
        Ok(self.outputs.iter().map(|&s| v[s as usize]).collect())
    }

    /// The guard index checked at each guarded slot (the first guard on a
    /// slot names it when several guards share one value).
    pub fn guard_of_slot(&self) -> HashMap<Slot, usize> {
        self.guards
            .iter()
            .enumerate()
            .rev()
            .map(|(k, g)| (g.slot, k))
            .collect()
    }

    /// How many times each slot is used (as an operand, an output, a guard).
    pub fn use_counts(&self) -> Vec<u32> {
        let mut n = vec![0u32; self.ops.len()];
        for op in &self.ops {
            for a in op.operands() {
                n[a as usize] += 1;
            }
        }
        for s in self
            .outputs
            .iter()
            .copied()
            .chain(self.guards.iter().map(|g| g.slot))
        {
            n[s as usize] += 1;
        }
        n
    }
}

fn apply(op: &Op, g: &dyn Fn(Slot) -> f64, inputs: &[f64]) -> f64 {
    match *op {
        Op::Input(i) => inputs.get(i as usize).copied().unwrap_or(f64::NAN),
        Op::Const(b) => f64::from_bits(b),
        Op::Pi => std::f64::consts::PI,
        Op::Tolerance(t) => t.f64_value(),
        Op::Add(a, b) => g(a) + g(b),
        Op::Sub(a, b) => g(a) - g(b),
        Op::Mul(a, b) => g(a) * g(b),
        Op::Div(a, b) => g(a) / g(b),
        Op::Neg(a) => -g(a),
        Op::Sqrt(a) => libm::sqrt(g(a)),
        Op::Powf(a, b) => libm::pow(g(a), g(b)),
        Op::Call1(f, a) => f.apply(&[g(a)]),
        Op::Atan2(a, b) => libm::atan2(g(a), g(b)),
        Op::Clamp(a, b, c) => clamp(g(a), g(b), g(c)),
    }
}

struct Lowerer<'a> {
    ctx: &'a Context,
    input_index: HashMap<Symbol, u32>,
    ops: Vec<Op>,
    numbering: HashMap<Op, Slot>,
    slot_of: HashMap<Expr, Slot>,
    /// Bases with a negative integer power in two or more products.
    shared_denominators: std::collections::HashSet<Expr>,
}

impl Lowerer<'_> {
    fn push(&mut self, op: Op) -> Slot {
        // fold operations on constants
        if !op.is_leaf()
            && op
                .operands()
                .all(|s| matches!(self.ops[s as usize], Op::Const(_)))
        {
            let ops = &self.ops;
            let x = apply(
                &op,
                &|s| {
                    if let Op::Const(b) = ops[s as usize] {
                        f64::from_bits(b)
                    } else {
                        f64::NAN
                    }
                },
                &[],
            );
            return self.constant(x);
        }
        if let Some(&s) = self.numbering.get(&op) {
            return s;
        }
        let s = self.ops.len() as Slot;
        self.ops.push(op);
        self.numbering.insert(op, s);
        s
    }

    fn constant(&mut self, x: f64) -> Slot {
        let x = if x == 0.0 { 0.0 } else { x };
        self.push(Op::Const(x.to_bits()))
    }

    fn powi(&mut self, b: Slot, n: u64) -> Slot {
        // square-and-multiply, the same tree as `calculus::powi_f64`
        let mut e = n;
        let mut base = b;
        let mut acc: Option<Slot> = None;
        while e > 0 {
            if e & 1 == 1 {
                acc = Some(match acc {
                    None => base,
                    Some(a) => self.push(Op::Mul(a, base)),
                });
            }
            e >>= 1;
            if e > 0 {
                base = self.push(Op::Mul(base, base));
            }
        }
        match acc {
            Some(a) => a,
            None => self.constant(1.0),
        }
    }

    /// Σ pos − Σ neg, positive terms first (at least one term).
    fn signed_sum(&mut self, pos: Vec<Slot>, mut neg: Vec<Slot>) -> Slot {
        let mut acc = match pos.split_first() {
            Some((&f, rest)) => rest.iter().fold(f, |a, &v| self.push(Op::Add(a, v))),
            None => {
                let f = neg.remove(0);
                self.push(Op::Neg(f))
            }
        };
        for v in neg {
            acc = self.push(Op::Sub(acc, v));
        }
        acc
    }

    fn product(&mut self, factors: &[Slot]) -> Option<Slot> {
        let mut it = factors.iter().copied();
        let first = it.next()?;
        Some(it.fold(first, |acc, f| self.push(Op::Mul(acc, f))))
    }

    fn lower_node(&mut self, e: Expr) -> Result<Slot, LowerError> {
        let s = |l: &Lowerer, x: &Expr| l.slot_of[x];
        Ok(match self.ctx.node(e) {
            Node::Num(n) => self.constant(n.to_f64()),
            Node::Pi => self.push(Op::Pi),
            Node::Sym(sym) => match self.input_index.get(sym) {
                Some(&i) => self.push(Op::Input(i)),
                None => match Tolerance::of_symbol(self.ctx.symbol_name(*sym)) {
                    Some(t) => self.push(Op::Tolerance(t)),
                    None => {
                        return Err(LowerError::UnboundSymbol(
                            self.ctx.symbol_name(*sym).to_string(),
                        ))
                    }
                },
            },
            Node::Add(c, ts) => {
                // terms grouped by the magnitude of their coefficient (in
                // order of first appearance): a group of two or more with a
                // coefficient other than 1 is summed first and multiplied
                // once, k·a + k·b − k·c → k·(a + b − c)
                let mut groups: Vec<(crate::number::Number, Vec<(Slot, bool)>)> = Vec::new();
                let mut group_of: HashMap<crate::number::Number, usize> = HashMap::new();
                for (t, k) in ts.iter() {
                    let st = s(self, t);
                    let mag = if k.is_negative() { k.neg() } else { *k };
                    let g = *group_of.entry(mag).or_insert_with(|| {
                        groups.push((mag, Vec::new()));
                        groups.len() - 1
                    });
                    groups[g].1.push((st, k.is_negative()));
                }
                let mut pos = Vec::new();
                let mut neg = Vec::new();
                for (mag, items) in groups {
                    if mag.is_one() || items.len() == 1 {
                        for (st, negative) in items {
                            let v = if mag.is_one() {
                                st
                            } else {
                                let kc = self.constant(mag.to_f64());
                                self.push(Op::Mul(kc, st))
                            };
                            if negative {
                                neg.push(v);
                            } else {
                                pos.push(v);
                            }
                        }
                        continue;
                    }
                    // factor −k where most terms are negative
                    let negatives = items.iter().filter(|(_, n)| *n).count();
                    let flip = 2 * negatives > items.len();
                    let (p, n): (Vec<_>, Vec<_>) = items.iter().partition(|(_, neg)| *neg == flip);
                    let inner = self.signed_sum(
                        p.iter().map(|(v, _)| *v).collect(),
                        n.iter().map(|(v, _)| *v).collect(),
                    );
                    let kc = self.constant(mag.to_f64());
                    let v = self.push(Op::Mul(kc, inner));
                    if flip {
                        neg.push(v);
                    } else {
                        pos.push(v);
                    }
                }
                let mut acc = self.signed_sum(pos, neg);
                if !c.is_zero() {
                    let cc = self.constant(c.to_f64().abs());
                    acc = if c.is_negative() {
                        self.push(Op::Sub(acc, cc))
                    } else {
                        self.push(Op::Add(acc, cc))
                    };
                }
                acc
            }
            Node::Mul(c, fs) => {
                let mut num = Vec::new();
                let mut den = Vec::new();
                for (b, k) in fs.iter() {
                    let sb = s(self, b);
                    match k.as_rational() {
                        Some((p, 1)) if p < 0 && self.shared_denominators.contains(b) => {
                            // a denominator of several products: its
                            // reciprocal once, then multiplications
                            let one = self.constant(1.0);
                            let r = self.push(Op::Div(one, sb));
                            num.push(self.powi(r, p.unsigned_abs() as u64));
                        }
                        Some((p, 1)) => {
                            let v = self.powi(sb, p.unsigned_abs() as u64);
                            if p < 0 {
                                den.push(v)
                            } else {
                                num.push(v)
                            }
                        }
                        Some((p, 2)) => {
                            let r = self.push(Op::Sqrt(sb));
                            let v = self.powi(r, p.unsigned_abs() as u64);
                            if p < 0 {
                                den.push(v)
                            } else {
                                num.push(v)
                            }
                        }
                        _ => {
                            let kc = self.constant(k.to_f64());
                            num.push(self.push(Op::Powf(sb, kc)));
                        }
                    }
                }
                let mag = if c.is_negative() { c.neg() } else { *c };
                let mut acc = self.product(&num);
                if !mag.is_one() {
                    let kc = self.constant(mag.to_f64());
                    acc = Some(match acc {
                        Some(a) => self.push(Op::Mul(kc, a)),
                        None => kc,
                    });
                }
                if let Some(d) = self.product(&den) {
                    let n = match acc {
                        Some(a) => a,
                        None => self.constant(1.0),
                    };
                    acc = Some(self.push(Op::Div(n, d)));
                }
                let acc = match acc {
                    Some(a) => a,
                    None => self.constant(1.0),
                };
                if c.is_negative() {
                    self.push(Op::Neg(acc))
                } else {
                    acc
                }
            }
            Node::Pow(b, x) => {
                let (sb, sx) = (s(self, b), s(self, x));
                self.push(Op::Powf(sb, sx))
            }
            Node::Call(f, a) => {
                let args: Vec<Slot> = a.iter().map(|x| s(self, x)).collect();
                match (f, args.as_slice()) {
                    (Func::Atan2, [y, x]) => self.push(Op::Atan2(*y, *x)),
                    (Func::Clamp, [x, lo, hi]) => self.push(Op::Clamp(*x, *lo, *hi)),
                    (f, [x]) => self.push(Op::Call1(*f, *x)),
                    _ => self.constant(f64::NAN),
                }
            }
        })
    }
}

/// Lowers the outputs (and guards) over the given inputs.
///
/// ```
/// use kanegen::{lower::lower, Context};
/// let mut c = Context::default();
/// let (x, y) = (c.symbol("x"), c.symbol("y"));
/// let (xe, ye) = (c.sym(x), c.sym(y));
/// let s = c.sin(xe);
/// let a = c.mul(s, ye); // y sin x, computed once for both outputs
/// let b = c.add(a, ye);
/// let program = lower(&c, &[x, y], &[a, b], &[]).expect("lowers");
/// let out = program.eval(&[0.3, 2.0]).expect("no guard");
/// assert!((out[0] - 2.0 * 0.3f64.sin()).abs() < 1e-15);
/// assert!((out[1] - (2.0 * 0.3f64.sin() + 2.0)).abs() < 1e-15);
/// ```
pub fn lower(
    ctx: &Context,
    inputs: &[Symbol],
    outputs: &[Expr],
    guards: &[Expr],
) -> Result<Program, LowerError> {
    let mut l = Lowerer {
        ctx,
        input_index: inputs
            .iter()
            .enumerate()
            .map(|(i, &s)| (s, i as u32))
            .collect(),
        ops: Vec::new(),
        numbering: HashMap::new(),
        slot_of: HashMap::new(),
        shared_denominators: Default::default(),
    };
    let roots: Vec<Expr> = outputs.iter().chain(guards).copied().collect();
    let reachable = ctx.reachable(&roots);
    // a division is several times a multiplication's cost: a base divided
    // by in several products gets one reciprocal (e.g. an LDLᵀ pivot)
    let mut denominators: HashMap<Expr, u32> = HashMap::new();
    for &e in &reachable {
        if let Node::Mul(_, fs) = ctx.node(e) {
            for (b, k) in fs.iter() {
                if matches!(k.as_rational(), Some((p, 1)) if p < 0) {
                    *denominators.entry(*b).or_default() += 1;
                }
            }
        }
    }
    l.shared_denominators = denominators
        .into_iter()
        .filter(|&(_, n)| n >= 2)
        .map(|(b, _)| b)
        .collect();
    // each guard, in order, with what it needs and nothing more; then the
    // outputs: a guard's check precedes every division it protects
    for &g in guards {
        for e in ctx.reachable(&[g]) {
            if !l.slot_of.contains_key(&e) {
                let s = l.lower_node(e)?;
                l.slot_of.insert(e, s);
            }
        }
    }
    for e in reachable {
        if !l.slot_of.contains_key(&e) {
            let s = l.lower_node(e)?;
            l.slot_of.insert(e, s);
        }
    }
    let outputs = outputs.iter().map(|e| l.slot_of[e]).collect();
    // a guard written with the singular tolerance reports a singular
    // configuration; any other (an LDLᵀ pivot, a guard without tolerance)
    // a non-positive pivot
    // (each kind numbered on its own: pivots k = speed, singular
    // configurations in the model-wide order the guards list them)
    let singular = Tolerance::Singular.symbol_name();
    let (mut pivots, mut singulars) = (0, 0);
    let guards = guards
        .iter()
        .map(|&g| {
            let is_singular = ctx
                .free_symbols(&[g])
                .iter()
                .any(|&s| ctx.symbol_name(s) == singular);
            let (count, error): (&mut usize, fn(usize) -> GuardError) = if is_singular {
                (&mut singulars, GuardError::Singular)
            } else {
                (&mut pivots, GuardError::Pivot)
            };
            *count += 1;
            Guard {
                slot: l.slot_of[&g],
                error: error(*count - 1),
            }
        })
        .collect();
    Ok(Program {
        inputs: inputs.to_vec(),
        ops: l.ops,
        outputs,
        guards,
    })
}
