//! Engine throughput: build, differentiate, lower (CSE) and emit an
//! expression DAG of more than 10⁵ nodes. Target: under 1 s in all.

use kanegen::emit::{emit_kernel, format_file, ArgSpec, KernelSpec, Shape};
use kanegen::{Context, Expr, Symbol};

fn main() {
    let (nodes, ops, chars) = pipeline();
    println!("DAG nodes {nodes}, ops after CSE {ops}, emitted {chars} characters");
    divan::main();
}

const VARS: usize = 12;
const STEPS: usize = 12_000;

/// A recurrence that keeps every step alive and shares earlier values:
/// eᵢ = sin(x_{i mod n}·e_{i−1}) + (i/7)·e_{i−2}·cos(x_{(i+3) mod n}) + e_{i−5}/(1 + x²).
fn build(c: &mut Context) -> (Vec<Symbol>, Expr) {
    let syms: Vec<Symbol> = (0..VARS).map(|i| c.symbol(&format!("x{i}"))).collect();
    let xs: Vec<Expr> = syms.iter().map(|&s| c.sym(s)).collect();
    let mut e: Vec<Expr> = xs.clone();
    let one = c.one();
    for i in VARS..STEPS {
        let a = c.mul(xs[i % VARS], e[i - 1]);
        let s = c.sin(a);
        let k = c.rat(i as i64, 7);
        let co = c.cos(xs[(i + 3) % VARS]);
        let b = c.mul_all([k, e[i - 2], co]);
        let x2 = c.powi(xs[(i + 5) % VARS], 2);
        let den = c.add(one, x2);
        let q = c.div(e[i - 5], den);
        e.push(c.add_all([s, b, q]));
    }
    (syms, e[STEPS - 1])
}

fn pipeline() -> (usize, usize, usize) {
    let mut c = Context::new();
    let (syms, root) = build(&mut c);
    let d = c.diff(root, syms[0]);
    let nodes = c.dag_size(&[root, d]);
    let spec = KernelSpec {
        name: "big".into(),
        doc: String::new(),
        args: vec![ArgSpec {
            name: "x".into(),
            symbols: syms,
            scalar: false,
        }],
        shape: Shape::Vector(2),
        outputs: vec![root, d],
        guards: vec![],
        form: Default::default(),
    };
    let k = emit_kernel(&c, &spec).expect("all symbols are inputs");
    let text = format_file("bench", proc_macro2::TokenStream::new(), vec![k.item]);
    (nodes, k.program.op_count(), text.len())
}

#[divan::bench(sample_count = 10)]
fn build_diff_cse_emit_100k_nodes() -> (usize, usize, usize) {
    let r = pipeline();
    assert!(r.0 >= 100_000, "DAG has {} nodes", r.0);
    r
}

#[divan::bench(sample_count = 10)]
fn build_only() -> usize {
    let mut c = Context::new();
    let (_, root) = build(&mut c);
    c.dag_size(&[root])
}
