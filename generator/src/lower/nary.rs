//! The passes after value numbering, over n-ary products and sums (after
//! wrenfold's `control_flow_graph.cc`): (a) products and sums are
//! flattened to n-ary form through every operand used only once
//! (`(a·b)·c → a·b·c`, `a − (b − c) → a − b + c`, the numeric factors of a
//! product folded into one positive constant and its sign into the term);
//! (b) each sum of products is factored by its symbolic common factors
//! ([`super::factor`]); (c) the n-ary operations are binarised, the operand
//! pair used by the most of them across the whole program first (so
//! `m·l` common to products in different outputs is computed once); then
//! the program is rebuilt, value-numbered and folded, guards' operations
//! first.
//!
//! [`optimise`] keeps whichever of the program as lowered, the program
//! binarised without factoring and the program factored and binarised has
//! the fewest operations: the passes never make a kernel longer.

use super::factor::{self, Item};
use super::{Builder, Op, Program, Slot};
use std::collections::HashMap;

/// A node of the n-ary graph.
type Id = u32;

#[derive(Clone, Debug)]
enum Node {
    /// An operation of the program, its operands node ids.
    Op(Op),
    /// ± the product of the factors (at most one of them a constant,
    /// positive and not 1).
    Prod { neg: bool, factors: Vec<Id> },
    /// The sum of the terms, each subtracted if its flag is set.
    Sum(Vec<(Id, bool)>),
}

/// A pair of operands of n-ary operations: `a·b`, or `a ± b` (`true`:
/// both terms with the same sign), `a ≤ b`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
enum Pair {
    Mul(Id, Id),
    Add(Id, Id, bool),
}

struct Graph {
    nodes: Vec<Node>,
    /// Uses of each node (as an operand, an output, a guard) in the
    /// flattened program; a node used once is owned by its user.
    uses: Vec<u32>,
    consts: HashMap<u64, Id>,
    /// The guards' nodes, then the outputs'.
    roots: Vec<Id>,
}

/// The program after the n-ary passes, or as it is if they do not shorten
/// it.
pub(super) fn optimise(program: Program) -> Program {
    let plain = rebuilt(&program, false);
    let factored = rebuilt(&program, true);
    [plain, factored].into_iter().fold(program, |best, p| {
        if p.op_count() < best.op_count() {
            p
        } else {
            best
        }
    })
}

fn rebuilt(program: &Program, factor_sums: bool) -> Program {
    let mut g = Graph::flatten(program);
    if factor_sums {
        let live = g.live();
        for (id, &alive) in live.iter().enumerate() {
            if alive && matches!(g.nodes[id], Node::Sum(_)) {
                g.factor_sum(id as Id);
            }
        }
    }
    g.binarise();
    g.rebuild(program)
}

impl Graph {
    fn flatten(p: &Program) -> Graph {
        let slot_uses = p.use_counts();
        let mut g = Graph {
            nodes: Vec::with_capacity(p.ops.len()),
            uses: Vec::with_capacity(p.ops.len()),
            consts: HashMap::new(),
            roots: Vec::new(),
        };
        let mut id_of: Vec<Id> = Vec::with_capacity(p.ops.len());
        for (s, op) in p.ops.iter().enumerate() {
            let id = |x: Slot| id_of[x as usize];
            let node = match *op {
                Op::Mul(a, b) => {
                    let (mut neg, mut k, mut factors) = (false, 1.0, Vec::new());
                    for x in [id(a), id(b)] {
                        g.absorb_factor(x, &mut neg, &mut k, &mut factors);
                    }
                    g.product(neg, k, factors)
                }
                Op::Add(a, b) | Op::Sub(a, b) => {
                    let mut terms = Vec::new();
                    g.absorb_term(id(a), false, &mut terms);
                    g.absorb_term(id(b), matches!(op, Op::Sub(..)), &mut terms);
                    Node::Sum(terms)
                }
                Op::Neg(a) if g.owned(id(a)) => match &mut g.nodes[id(a) as usize] {
                    Node::Prod { neg, factors } => Node::Prod {
                        neg: !*neg,
                        factors: std::mem::take(factors),
                    },
                    Node::Sum(terms) => Node::Sum(
                        std::mem::take(terms)
                            .into_iter()
                            .map(|(t, n)| (t, !n))
                            .collect(),
                    ),
                    Node::Op(_) => Node::Op(Op::Neg(id(a))),
                },
                op => Node::Op(remap(op, &|x| id(x))),
            };
            let new = g.add(node, slot_uses[s]);
            if let Op::Const(bits) = op {
                g.consts.entry(*bits).or_insert(new);
            }
            id_of.push(new);
        }
        g.roots = p
            .guards
            .iter()
            .chain(&p.outputs)
            .map(|&s| id_of[s as usize])
            .collect();
        g
    }

    fn add(&mut self, node: Node, uses: u32) -> Id {
        self.nodes.push(node);
        self.uses.push(uses);
        (self.nodes.len() - 1) as Id
    }

    fn owned(&self, x: Id) -> bool {
        self.uses[x as usize] == 1
    }

    fn constant(&mut self, x: f64) -> Id {
        let bits = x.to_bits();
        if let Some(&c) = self.consts.get(&bits) {
            return c;
        }
        let c = self.add(Node::Op(Op::Const(bits)), u32::MAX);
        self.consts.insert(bits, c);
        c
    }

    fn const_value(&self, x: Id) -> Option<f64> {
        match self.nodes[x as usize] {
            Node::Op(Op::Const(b)) => Some(f64::from_bits(b)),
            _ => None,
        }
    }

    /// Adds x to a product's factors: its factors if it is a product
    /// owned here, its value to the numeric factor if it is a constant.
    fn absorb_factor(&mut self, x: Id, neg: &mut bool, k: &mut f64, factors: &mut Vec<Id>) {
        if let Some(c) = self.const_value(x) {
            *k *= c;
            return;
        }
        if self.owned(x) {
            match &mut self.nodes[x as usize] {
                Node::Prod {
                    neg: n,
                    factors: fs,
                } => {
                    *neg ^= *n;
                    for f in std::mem::take(fs) {
                        self.absorb_factor(f, neg, k, factors);
                    }
                    return;
                }
                Node::Op(Op::Neg(y)) => {
                    let y = *y;
                    *neg = !*neg;
                    self.absorb_factor(y, neg, k, factors);
                    return;
                }
                _ => {}
            }
        }
        factors.push(x);
    }

    fn product(&mut self, mut neg: bool, mut k: f64, mut factors: Vec<Id>) -> Node {
        if k < 0.0 {
            neg = !neg;
            k = -k;
        }
        if factors.is_empty() {
            return Node::Op(Op::Const((if neg { -k } else { k }).to_bits()));
        }
        if k != 1.0 {
            factors.insert(0, self.constant(k));
        }
        Node::Prod { neg, factors }
    }

    /// Adds ±x to a sum's terms: its terms if it is a sum owned here, the
    /// sign of an owned product or negation moved into the term.
    fn absorb_term(&mut self, x: Id, sub: bool, terms: &mut Vec<(Id, bool)>) {
        if self.owned(x) {
            match &mut self.nodes[x as usize] {
                Node::Sum(ts) => {
                    terms.extend(std::mem::take(ts).into_iter().map(|(t, n)| (t, n ^ sub)));
                    return;
                }
                Node::Op(Op::Neg(y)) => {
                    let y = *y;
                    self.absorb_term(y, !sub, terms);
                    return;
                }
                Node::Prod { neg, .. } if *neg => {
                    *neg = false;
                    terms.push((x, !sub));
                    return;
                }
                _ => {}
            }
        }
        terms.push((x, sub));
    }

    /// Which nodes the roots reach.
    fn live(&self) -> Vec<bool> {
        let mut live = vec![false; self.nodes.len()];
        let mut stack: Vec<Id> = self.roots.clone();
        while let Some(x) = stack.pop() {
            if std::mem::replace(&mut live[x as usize], true) {
                continue;
            }
            stack.extend(self.operands(x));
        }
        live
    }

    fn operands(&self, x: Id) -> Vec<Id> {
        match &self.nodes[x as usize] {
            Node::Op(op) => op.operands(),
            Node::Prod { factors, .. } => factors.clone(),
            Node::Sum(terms) => terms.iter().map(|&(t, _)| t).collect(),
        }
    }

    /// (b): the sum's terms replaced by their best factoring, if any.
    fn factor_sum(&mut self, id: Id) {
        let Node::Sum(terms) = &self.nodes[id as usize] else {
            return;
        };
        let terms = terms.clone();
        // each term's factors, a factor's k-th occurrence in a term its own
        let mut index: HashMap<(Id, u32), usize> = HashMap::new();
        let mut factor_of: Vec<Id> = Vec::new();
        let mut rows: Vec<u128> = Vec::with_capacity(terms.len());
        for &(t, _) in &terms {
            let fs = match &self.nodes[t as usize] {
                Node::Prod {
                    neg: false,
                    factors,
                } if self.owned(t) => factors.clone(),
                _ => vec![t],
            };
            let mut row = 0u128;
            let mut seen: HashMap<Id, u32> = HashMap::new();
            for f in fs {
                let k = seen.entry(f).or_insert(0);
                let key = (f, *k);
                *k += 1;
                let next = factor_of.len();
                let i = *index.entry(key).or_insert(next);
                if i == next {
                    factor_of.push(f);
                }
                if i >= factor::MAX {
                    return;
                }
                row |= 1 << i;
            }
            rows.push(row);
        }
        if rows.len() > factor::MAX {
            return;
        }
        let Some(items) = factor::factor(&rows) else {
            return;
        };
        let new_terms = self.build_items(&items, &terms, &rows, &factor_of);
        self.nodes[id as usize] = Node::Sum(new_terms);
    }

    fn build_items(
        &mut self,
        items: &[Item],
        terms: &[(Id, bool)],
        rows: &[u128],
        factor_of: &[Id],
    ) -> Vec<(Id, bool)> {
        let ids = |bits: u128| -> Vec<Id> {
            (0..factor::MAX)
                .filter(|&i| bits >> i & 1 == 1)
                .map(|i| factor_of[i])
                .collect()
        };
        let mut out = Vec::with_capacity(items.len());
        for item in items {
            match item {
                Item::Term(i, rest) => {
                    let (t, sub) = terms[*i];
                    if *rest == rows[*i] {
                        out.push((t, sub));
                        continue;
                    }
                    let fs = ids(*rest);
                    let v = match fs.len() {
                        0 => self.constant(1.0),
                        1 => fs[0],
                        _ => self.add(
                            Node::Prod {
                                neg: false,
                                factors: fs,
                            },
                            1,
                        ),
                    };
                    out.push((v, sub));
                }
                Item::Factored(common, inner) => {
                    let mut inner = self.build_items(inner, terms, rows, factor_of);
                    // an inner sum of subtracted terms: its negation, subtracted
                    let flip = inner.iter().all(|&(_, n)| n);
                    if flip {
                        inner.iter_mut().for_each(|(_, n)| *n = false);
                    }
                    let sum = self.add(Node::Sum(inner), 1);
                    let mut fs = ids(*common);
                    fs.push(sum);
                    let p = self.add(
                        Node::Prod {
                            neg: false,
                            factors: fs,
                        },
                        1,
                    );
                    out.push((p, flip));
                }
            }
        }
        out
    }

    /// The pairs of an n-ary node's operands (each once).
    fn pairs(&self, x: Id) -> Vec<Pair> {
        let mut v = Vec::new();
        match &self.nodes[x as usize] {
            Node::Prod { factors: f, .. } => {
                for i in 0..f.len() {
                    for j in i + 1..f.len() {
                        v.push(Pair::Mul(f[i].min(f[j]), f[i].max(f[j])));
                    }
                }
            }
            Node::Sum(t) => {
                for i in 0..t.len() {
                    for j in i + 1..t.len() {
                        let ((a, _), (b, _)) = if t[i].0 <= t[j].0 {
                            (t[i], t[j])
                        } else {
                            (t[j], t[i])
                        };
                        v.push(Pair::Add(a, b, t[i].1 == t[j].1));
                    }
                }
            }
            Node::Op(_) => {}
        }
        v.sort_unstable();
        v.dedup();
        v
    }

    fn arity(&self, x: Id) -> usize {
        match &self.nodes[x as usize] {
            Node::Prod { factors, .. } => factors.len(),
            Node::Sum(terms) => terms.len(),
            Node::Op(_) => 0,
        }
    }

    /// (c): operand pairs shared by two or more n-ary operations become one
    /// binary operation each, the most shared first (as counted at the
    /// start of the round: a pair an earlier one took apart is skipped),
    /// round after round until no pair is shared; what is left is chained
    /// by the rebuild.
    fn binarise(&mut self) {
        let live = self.live();
        let mut made: HashMap<Pair, Id> = HashMap::new();
        let mut wide: Vec<Id> = Vec::new();
        for x in 0..self.nodes.len() as Id {
            if !live[x as usize] {
                continue;
            }
            match self.arity(x) {
                2 => {
                    // a binary node that is exactly its pair's value
                    let exact = match &self.nodes[x as usize] {
                        Node::Prod { neg, .. } => !neg,
                        Node::Sum(t) => !t[usize::from(t[1].0 < t[0].0)].1,
                        Node::Op(_) => false,
                    };
                    if exact {
                        made.entry(self.pairs(x)[0]).or_insert(x);
                    }
                }
                n if n > 2 => wide.push(x),
                _ => {}
            }
        }
        loop {
            wide.retain(|&x| self.arity(x) > 2);
            let mut users: HashMap<Pair, Vec<Id>> = HashMap::new();
            for &x in &wide {
                for p in self.pairs(x) {
                    users.entry(p).or_default().push(x);
                }
            }
            let total = |made: &HashMap<Pair, Id>, p: &Pair, n: usize| {
                n + usize::from(made.contains_key(p))
            };
            let mut ranked: Vec<(usize, Pair)> = users
                .iter()
                .map(|(p, u)| (total(&made, p, u.len()), *p))
                .filter(|&(n, _)| n >= 2)
                .collect();
            if ranked.is_empty() {
                break;
            }
            ranked.sort_unstable_by(|a, b| b.0.cmp(&a.0).then(a.1.cmp(&b.1)));
            let mut applied = false;
            for (_, p) in ranked {
                let free: Vec<Id> = users[&p]
                    .iter()
                    .copied()
                    .filter(|&x| self.arity(x) > 2)
                    .collect();
                if total(&made, &p, free.len()) < 2 {
                    continue;
                }
                let node = match p {
                    Pair::Mul(a, b) => Node::Prod {
                        neg: false,
                        factors: vec![a, b],
                    },
                    Pair::Add(a, b, same) => Node::Sum(vec![(a, false), (b, !same)]),
                };
                let made_id = match made.get(&p) {
                    Some(&m) => m,
                    None => {
                        let m = self.add(node, 0);
                        made.insert(p, m);
                        m
                    }
                };
                for x in free {
                    applied |= self.replace_pair(x, p, made_id);
                }
            }
            if !applied {
                break;
            }
        }
    }

    /// Replaces one occurrence of the pair's operands in x by `with`.
    fn replace_pair(&mut self, x: Id, p: Pair, with: Id) -> bool {
        match (&mut self.nodes[x as usize], p) {
            (Node::Prod { factors, .. }, Pair::Mul(a, b)) => {
                let Some(i) = factors.iter().position(|&f| f == a) else {
                    return false;
                };
                let Some(j) = (0..factors.len()).find(|&j| j != i && factors[j] == b) else {
                    return false;
                };
                factors[i] = with;
                factors.remove(j);
                true
            }
            (Node::Sum(terms), Pair::Add(a, b, same)) => {
                for i in 0..terms.len() {
                    if terms[i].0 != a {
                        continue;
                    }
                    let want = terms[i].1 ^ !same;
                    if let Some(j) = (0..terms.len()).find(|&j| j != i && terms[j] == (b, want)) {
                        terms[i].0 = with;
                        terms.remove(j);
                        return true;
                    }
                }
                false
            }
            _ => false,
        }
    }

    /// The program of the graph: the roots' operations in depth-first
    /// post-order (guards first), value-numbered.
    fn rebuild(&self, p: &Program) -> Program {
        let mut b = Builder::default();
        let mut slot: Vec<Option<Slot>> = vec![None; self.nodes.len()];
        for &root in &self.roots {
            let mut stack: Vec<(Id, bool)> = vec![(root, false)];
            while let Some((x, ready)) = stack.pop() {
                if slot[x as usize].is_some() {
                    continue;
                }
                if !ready {
                    stack.push((x, true));
                    for o in self.operands(x).into_iter().rev() {
                        if slot[o as usize].is_none() {
                            stack.push((o, false));
                        }
                    }
                    continue;
                }
                let s = |o: Id| slot[o as usize].unwrap_or(0);
                let v = match &self.nodes[x as usize] {
                    Node::Op(op) => b.push(remap(*op, &s)),
                    Node::Prod { neg, factors } => {
                        let mut neg = *neg;
                        let mut fs: Vec<Slot> = factors.iter().map(|&f| s(f)).collect();
                        // a sign goes into a numeric factor where there is one
                        if neg {
                            if let Some(i) =
                                factors.iter().position(|&f| self.const_value(f).is_some())
                            {
                                let c = self.const_value(factors[i]).unwrap_or(1.0);
                                fs[i] = b.constant(-c);
                                neg = false;
                            }
                        }
                        let acc = b.product(&fs).unwrap_or(0);
                        if neg {
                            b.push(Op::Neg(acc))
                        } else {
                            acc
                        }
                    }
                    Node::Sum(terms) => {
                        let signed = |sub: bool| -> Vec<Slot> {
                            terms
                                .iter()
                                .filter(|t| t.1 == sub)
                                .map(|t| s(t.0))
                                .collect()
                        };
                        b.signed_sum(signed(false), signed(true))
                    }
                };
                slot[x as usize] = Some(v);
            }
        }
        let at = |x: &Id| slot[*x as usize].unwrap_or(0);
        let (guards, outputs) = self.roots.split_at(p.guards.len());
        Program {
            inputs: p.inputs.clone(),
            ops: b.ops,
            outputs: outputs.iter().map(at).collect(),
            guards: guards.iter().map(at).collect(),
            guard_errors: p.guard_errors.clone(),
        }
    }
}

/// The operation with its operands renamed.
fn remap(op: Op, f: &dyn Fn(Slot) -> Slot) -> Op {
    match op {
        Op::Input(_) | Op::Const(_) | Op::Pi | Op::Tolerance(_) => op,
        Op::Add(a, b) => Op::Add(f(a), f(b)),
        Op::Sub(a, b) => Op::Sub(f(a), f(b)),
        Op::Mul(a, b) => Op::Mul(f(a), f(b)),
        Op::Div(a, b) => Op::Div(f(a), f(b)),
        Op::Neg(a) => Op::Neg(f(a)),
        Op::Sqrt(a) => Op::Sqrt(f(a)),
        Op::Powf(a, b) => Op::Powf(f(a), f(b)),
        Op::Call1(g, a) => Op::Call1(g, f(a)),
        Op::Atan2(a, b) => Op::Atan2(f(a), f(b)),
        Op::Clamp(a, b, c) => Op::Clamp(f(a), f(b), f(c)),
    }
}
