//! The SymPy form of a model: `generated/sympy/<model>.py`, a Python module
//! that rebuilds the model's kernels as `sympy.Matrix` expressions from the
//! model's *symbolic* expressions (the hash-consed DAG in [`Context`], not
//! the CSE'd straight-line [`crate::lower::Program`] the Rust and CasADi
//! forms come from), so `sympy.simplify`, `.jacobian`, `.subs`, `lambdify`
//! and `latex` work on kanegen's equations.
//!
//! Why a module of its own rather than a section of the CasADi module: the
//! two need different Python packages (a SymPy user need not install
//! CasADi) and are built from different forms of the equations.
//!
//! Layout of the module:
//! - `ARGUMENTS`: each argument group (`t`, `q`, `u`, `params`, …) with its
//!   manifest names, in order; `KERNELS`: each kernel's argument groups and
//!   shape;
//! - `symbols()`: `{group: [sympy.Symbol]}`, the symbols named as the
//!   manifest names them (real);
//! - `equations(values=None)`: `{kernel: sympy.Matrix}` in those symbols,
//!   or, given `values` (`{group: [numbers or expressions]}`), with the
//!   values in their place (the same construction, so evaluating through it
//!   checks the symbolic form). The DAG's shared subexpressions are local
//!   variables (`_x<n>`), each built once, so the file stays small while
//!   every value is an ordinary SymPy expression.
//!
//! Kernels: every kernel of the model except the Jacobians (`jacobian_*`:
//! take `.jacobian` of `udot`, or of `forcing` and `mass_matrix`); composites
//! (`rhs`) are their parts stacked. The LDLᵀ pivot guards of the Rust kernels
//! are not checked.

use crate::emit::{KernelForm, KernelSpec, Shape};
use crate::expr::{Context, Expr, Func, Node, Symbol};
use crate::files::{GeneratedFile, Layout};
use crate::model::Model;
use crate::number::Number;
use std::collections::HashMap;
use std::fmt::Write;

/// Deepest expression inlined into another before it gets its own variable
/// (keeps the nesting far below Python's parser limits).
pub(crate) const MAX_INLINE_DEPTH: u32 = 12;

/// Python keywords and the names the module's function uses itself.
const RESERVED: [&str; 40] = [
    "False", "None", "True", "and", "as", "assert", "async", "await", "break", "class", "continue",
    "def", "del", "elif", "else", "except", "finally", "for", "from", "global", "if", "import",
    "in", "is", "lambda", "nonlocal", "not", "or", "pass", "raise", "return", "try", "while",
    "with", "yield", "sp", "values", "s", "out", "print",
];

/// The kernels the module carries (all but the Jacobians).
pub fn included(spec: &KernelSpec) -> bool {
    !spec.name.starts_with("jacobian_")
}

/// A Python string literal (only `\\`, `"` and newlines escaped); the
/// CasADi module writes its strings with it too.
pub(crate) fn py_str(s: &str) -> String {
    let mut out = String::from("\"");
    for ch in s.chars() {
        match ch {
            '\\' => out.push_str("\\\\"),
            '"' => out.push_str("\\\""),
            '\n' => out.push_str("\\n"),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A Python module's import line, then its `MODEL` and `DECLARATION_HASH`
/// constants (the CasADi module starts the same way).
pub(crate) fn module_identity(s: &mut String, import: &str, name: &str, hash: &str) {
    let _ = writeln!(s, "{import}\n");
    let _ = writeln!(s, "MODEL = {}", py_str(name));
    let _ = writeln!(s, "DECLARATION_HASH = {}", py_str(hash));
}

/// A number as a SymPy-valued Python expression (exact where it is exact).
fn number(n: Number) -> String {
    match n {
        Number::Rat(p, 1) => format!("sp.Integer({p})"),
        Number::Rat(p, q) => format!("sp.Rational({p}, {q})"),
        Number::Float(x) if x.is_nan() => "sp.nan".into(),
        Number::Float(x) if x.is_infinite() => if x > 0.0 { "sp.oo" } else { "(-sp.oo)" }.into(),
        // the shortest text that reads back as the same f64; sp.Float of a
        // Python float is that binary value exactly
        Number::Float(x) => format!("sp.Float({x:?})"),
    }
}

/// A coefficient or exponent inside a product/sum: plain Python integers
/// where they are integers (SymPy's operators make them exact).
fn small(n: Number) -> String {
    match n {
        Number::Rat(p, 1) if p >= 0 => p.to_string(),
        Number::Rat(p, 1) => format!("({p})"),
        _ => number(n),
    }
}

fn func(f: Func) -> &'static str {
    match f {
        Func::Sin => "sp.sin",
        Func::Cos => "sp.cos",
        Func::Tan => "sp.tan",
        Func::Atan => "sp.atan",
        Func::Exp => "sp.exp",
        Func::Ln => "sp.log",
        Func::Abs => "sp.Abs",
        Func::Sign => "sp.sign",
        Func::Atan2 => "sp.atan2",
        Func::Clamp => "_saturate",
    }
}

/// A valid, unused Python identifier for a symbol: its name where that is
/// one (ASCII), else `_s<k>`.
fn identifier(name: &str, k: usize, taken: &mut Vec<String>) -> String {
    let ok = !name.is_empty()
        && !name.starts_with('_')
        && !name.starts_with(|c: char| c.is_ascii_digit())
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !RESERVED.contains(&name)
        && !taken.iter().any(|t| t == name);
    let id = if ok {
        name.to_string()
    } else {
        format!("_s{k}")
    };
    taken.push(id.clone());
    id
}

/// The argument groups of the included kernels, in first-use order, with
/// their symbols.
fn argument_groups(kernels: &[&KernelSpec]) -> Vec<(String, bool, Vec<Symbol>)> {
    let mut groups: Vec<(String, bool, Vec<Symbol>)> = Vec::new();
    for k in kernels {
        for a in &k.args {
            if !groups.iter().any(|(n, _, _)| n == &a.name) {
                groups.push((a.name.clone(), a.scalar, a.symbols.clone()));
            }
        }
    }
    groups
}

/// The statements building every root, and the text of each root.
fn build(ctx: &Context, roots: &[Expr], names: &HashMap<Symbol, String>) -> (String, Vec<String>) {
    let order = ctx.reachable(roots);
    let mut parents: HashMap<Expr, u32> = HashMap::new();
    for &e in &order {
        for c in ctx.node(e).children() {
            *parents.entry(c).or_default() += 1;
        }
    }
    for &r in roots {
        *parents.entry(r).or_default() += 1;
    }
    let mut text: HashMap<Expr, String> = HashMap::with_capacity(order.len());
    let mut depth: HashMap<Expr, u32> = HashMap::with_capacity(order.len());
    let mut body = String::new();
    let mut next = 0usize;
    for &e in &order {
        let g = |c: &Expr| text.get(c).cloned().unwrap_or_else(|| "sp.nan".into());
        let node = ctx.node(e);
        let leaf = matches!(node, Node::Num(_) | Node::Sym(_) | Node::Pi);
        let s = match node {
            Node::Num(n) => number(*n),
            Node::Sym(s) => names
                .get(s)
                .cloned()
                .unwrap_or_else(|| format!("sp.Symbol({})", py_str(ctx.symbol_name(*s)))),
            Node::Pi => "_pi".into(),
            Node::Add(c, ts) => {
                // the constant (if not 0), then each term times its coefficient
                let terms = ts.iter().map(|(t, k)| match g(t) {
                    t if k.is_one() => t,
                    t if *k == Number::MINUS_ONE => format!("-{t}"),
                    t => format!("{}*{t}", small(*k)),
                });
                let items: Vec<String> = (!c.is_zero())
                    .then(|| small(*c))
                    .into_iter()
                    .chain(terms)
                    .collect();
                format!("sp.Add({})", items.join(", "))
            }
            Node::Mul(c, fs) => {
                // the constant (if not 1), then each factor to its power
                let powers = fs.iter().map(|(b, k)| {
                    let b = g(b);
                    if k.is_one() {
                        b
                    } else {
                        format!("{b}**{}", small(*k))
                    }
                });
                let items: Vec<String> = (!c.is_one())
                    .then(|| small(*c))
                    .into_iter()
                    .chain(powers)
                    .collect();
                if items.len() == 1 {
                    // a lone power
                    format!("({})", items.join(""))
                } else {
                    format!("sp.Mul({})", items.join(", "))
                }
            }
            Node::Pow(b, x) => format!("sp.Pow({}, {})", g(b), g(x)),
            Node::Call(f, a) => {
                let a: Vec<String> = a.iter().map(g).collect();
                format!("{}({})", func(*f), a.join(", "))
            }
        };
        let d = 1 + node
            .children()
            .iter()
            .map(|c| depth.get(c).copied().unwrap_or(0))
            .max()
            .unwrap_or(0);
        if !leaf && (parents.get(&e).copied().unwrap_or(0) > 1 || d > MAX_INLINE_DEPTH) {
            let v = format!("_x{next}");
            next += 1;
            let _ = writeln!(body, "    {v} = {s}");
            text.insert(e, v);
            depth.insert(e, 0);
        } else {
            text.insert(e, s);
            depth.insert(e, if leaf { 0 } else { d });
        }
    }
    let roots = roots
        .iter()
        .map(|r| text.get(r).cloned().unwrap_or_else(|| "sp.nan".into()))
        .collect();
    (body, roots)
}

/// A kernel shape as (rows, columns).
pub(crate) fn shape(s: Shape) -> (usize, usize) {
    match s {
        Shape::Scalar => (1, 1),
        Shape::Vector(n) => (n, 1),
        Shape::Matrix(r, c) => (r, c),
    }
}

/// The model's SymPy module (`generated/sympy/<model>.py` in this
/// repository).
pub fn module(layout: &Layout, model: &Model) -> GeneratedFile {
    let header = layout.model_header(&model.source, &model.name);
    let kernels: Vec<&KernelSpec> = model.kernels.iter().filter(|k| included(k)).collect();
    let groups = argument_groups(&kernels);
    let mut s = String::new();
    for line in header.lines() {
        let _ = writeln!(s, "# {line}");
    }
    let _ = writeln!(
        s,
        "\"\"\"{title}\n\n\
         SymPy form of the equations of `{module_rs}`, built from the\n\
         model's symbolic expressions (shared subexpressions as local variables);\n\
         symbols named as `{manifest}` names them.\n\n\
         symbols()             -> {{group: [sympy.Symbol]}}\n\
         equations(values=None) -> {{kernel: sympy.Matrix}} in the symbols, or at\n\
         \x20                        values = {{group: [numbers or expressions]}}\n\n\
         e.g. `eq = equations(); M, f = eq[\"mass_matrix\"], eq[\"forcing\"]`,\n\
         `eq[\"qdot\"].jacobian(symbols()[\"q\"])`. The LDLT pivot guards of the Rust\n\
         kernels are not checked; the Jacobian kernels are left out (use `.jacobian`).\n\"\"\"\n",
        title = model.title,
        module_rs = layout.module_rs(&model.name),
        manifest = layout.manifest(&model.name),
    );
    module_identity(
        &mut s,
        "import sympy as sp",
        &model.name,
        &model.declaration_hash,
    );
    let _ = writeln!(s, "# argument group: manifest names, in order");
    let _ = writeln!(s, "ARGUMENTS = {{");
    for (g, _, syms) in &groups {
        let names: Vec<String> = syms
            .iter()
            .map(|&x| py_str(model.ctx.symbol_name(x)))
            .collect();
        let _ = writeln!(s, "    {}: [{}],", py_str(g), names.join(", "));
    }
    let _ = writeln!(s, "}}");
    let _ = writeln!(s, "# kernel: (argument groups, (rows, columns))");
    let _ = writeln!(s, "KERNELS = {{");
    for k in &kernels {
        let args: Vec<String> = k.args.iter().map(|a| py_str(&a.name)).collect();
        let (r, c) = shape(k.shape);
        let _ = writeln!(
            s,
            "    {}: ([{}], ({r}, {c})),",
            py_str(&k.name),
            args.join(", ")
        );
    }
    for comp in &model.composites {
        let parts: Vec<&&KernelSpec> = comp
            .parts
            .iter()
            .filter_map(|p| kernels.iter().find(|k| &k.name == p))
            .collect();
        if parts.len() != comp.parts.len() || parts.is_empty() {
            continue;
        }
        let args: Vec<String> = parts[0].args.iter().map(|a| py_str(&a.name)).collect();
        let n: usize = parts.iter().map(|p| p.shape.len()).sum();
        let _ = writeln!(
            s,
            "    {}: ([{}], ({n}, 1)),",
            py_str(&comp.name),
            args.join(", ")
        );
    }
    let _ = writeln!(s, "}}\n");
    s.push_str(
        "\ndef _saturate(x, lo, hi):\n    return sp.Min(sp.Max(x, lo), hi)\n\n\n\
         def symbols():\n    \
         \"\"\"The model's symbols by argument group, named as the manifest names them.\"\"\"\n    \
         return {g: [sp.Symbol(n, real=True) for n in names] for g, names in ARGUMENTS.items()}\n\n\n\
         def equations(values=None):\n    \
         \"\"\"Every kernel as a sympy.Matrix: in the symbols, or at the given values\n    \
         ({group: [value, ...]}, every group of ARGUMENTS).\"\"\"\n    \
         s = symbols() if values is None else values\n    \
         # at values, pi as a number (40 digits), so that the results are numbers\n    \
         _pi = sp.pi if values is None else sp.N(sp.pi, 40)\n",
    );
    // unpack the groups into local names
    let mut taken = Vec::new();
    let mut names: HashMap<Symbol, String> = HashMap::new();
    let mut k = 0usize;
    for (g, _, syms) in &groups {
        if syms.is_empty() {
            continue;
        }
        let ids: Vec<String> = syms
            .iter()
            .map(|&x| {
                k += 1;
                let id = identifier(model.ctx.symbol_name(x), k, &mut taken);
                names.insert(x, id.clone());
                id
            })
            .collect();
        let _ = writeln!(s, "    [{}] = s[{}]", ids.join(", "), py_str(g));
    }
    let roots: Vec<Expr> = kernels
        .iter()
        .flat_map(|k| k.outputs.iter().copied())
        .collect();
    let (body, texts) = build(&model.ctx, &roots, &names);
    s.push_str(&body);
    let _ = writeln!(s, "    out = {{}}");
    let mut at = 0usize;
    for k in &kernels {
        let (r, c) = shape(k.shape);
        let n = k.outputs.len();
        if k.form == KernelForm::LoopedSolve {
            // M (row-major) then f: u̇ = M⁻¹ f (the Rust kernel's looped LDLᵀ)
            let nn = n - r;
            let m_items = texts[at..at + nn].join(",\n        ");
            let f_items = texts[at + nn..at + n].join(",\n        ");
            at += n;
            let _ = writeln!(
                s,
                "    out[{}] = sp.Matrix({r}, {r}, [\n        {m_items},\n    ]).LUsolve(sp.Matrix({r}, 1, [\n        {f_items},\n    ]))",
                py_str(&k.name)
            );
            continue;
        }
        let items = texts[at..at + n].join(",\n        ");
        at += n;
        let _ = writeln!(
            s,
            "    out[{}] = sp.Matrix({r}, {c}, [\n        {items},\n    ])",
            py_str(&k.name)
        );
    }
    for comp in &model.composites {
        if !comp
            .parts
            .iter()
            .all(|p| kernels.iter().any(|k| &k.name == p))
        {
            continue;
        }
        let parts: Vec<String> = comp
            .parts
            .iter()
            .map(|p| format!("out[{}]", py_str(p)))
            .collect();
        let _ = writeln!(
            s,
            "    out[{}] = sp.Matrix.vstack({})",
            py_str(&comp.name),
            parts.join(", ")
        );
    }
    let _ = writeln!(s, "    return out");
    GeneratedFile {
        path: layout.sympy(&model.name),
        contents: s,
    }
}
