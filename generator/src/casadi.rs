//! The CasADi form of a model: `generated/casadi/<model>.py`, a Python
//! module that rebuilds every kernel as a CasADi SX expression from the
//! same lowered [`Program`] the Rust kernel is emitted from, so CasADi users
//! can trim and optimise on kanegen's equations.
//!
//! The module has one Python function per kernel, taking the kernel's
//! arguments in the manifest's order (scalars as 1×1, arrays as column
//! vectors: anything CasADi can index, SX or MX symbols or numbers) and
//! returning its result (a column vector, or a matrix of the kernel's
//! shape), and `functions()`, a `casadi.Function` per kernel over fresh SX
//! symbols named as the manifest names the arguments. Composite kernels
//! (`rhs`) concatenate their parts. The LDLᵀ pivot guards of the Rust
//! kernels are not checked here: a non-positive pivot gives NaN or a wrong
//! value instead of `Err`.

use crate::emit::{inlined_depth, KernelForm, KernelSpec, Shape};
use crate::expr::Func;
use crate::files::{GeneratedFile, Layout};
use crate::lower::{Op, Program};
use crate::lowered::LoweredModel;
use crate::sympy::{self, py_str, MAX_INLINE_DEPTH};
use std::fmt::Write;

/// A Python float literal that reads back as the same f64.
fn float(x: f64) -> String {
    if x.is_nan() {
        "ca.nan".into()
    } else if x.is_infinite() {
        if x > 0.0 { "ca.inf" } else { "(-ca.inf)" }.into()
    } else {
        // Rust's shortest round-trip form, with a `.0` where it is integral
        let s = format!("{x:?}");
        if x < 0.0 {
            format!("({s})")
        } else {
            s
        }
    }
}

fn func(f: Func) -> &'static str {
    match f {
        Func::Sin => "ca.sin",
        Func::Cos => "ca.cos",
        Func::Tan => "ca.tan",
        Func::Atan => "ca.atan",
        Func::Exp => "ca.exp",
        Func::Ln => "ca.log",
        Func::Abs => "ca.fabs",
        Func::Sign => "ca.sign",
        Func::Atan2 => "ca.atan2",
        Func::Clamp => "_saturate",
    }
}

/// The body of one kernel's Python function: straight-line assignments,
/// single-use operations inlined (parenthesised), then the return.
fn kernel_body(spec: &KernelSpec, program: &Program, out: &mut String) {
    // each flat input as `arg[k]` (`arg` for a scalar)
    let mut inputs = Vec::new();
    for a in &spec.args {
        if a.scalar {
            inputs.push(a.name.clone());
        } else {
            inputs.extend((0..a.symbols.len()).map(|k| format!("{}[{k}]", a.name)));
        }
    }
    let uses = program.use_counts();
    let mut text: Vec<String> = Vec::with_capacity(program.ops.len());
    let mut depth: Vec<u32> = Vec::with_capacity(program.ops.len());
    let mut next = 0usize;
    for (i, op) in program.ops.iter().enumerate() {
        let g = |s: u32| text[s as usize].clone();
        let e = match *op {
            Op::Input(k) => inputs
                .get(k as usize)
                .cloned()
                .unwrap_or_else(|| "ca.nan".into()),
            Op::Const(b) => float(f64::from_bits(b)),
            Op::Pi => "ca.pi".into(),
            Op::Tolerance(t) => float(t.f64_value()),
            Op::Add(a, b) => format!("({} + {})", g(a), g(b)),
            Op::Sub(a, b) => format!("({} - {})", g(a), g(b)),
            Op::Mul(a, b) => format!("({} * {})", g(a), g(b)),
            Op::Div(a, b) => format!("({} / {})", g(a), g(b)),
            Op::Neg(a) => format!("(-{})", g(a)),
            Op::Sqrt(a) => format!("ca.sqrt({})", g(a)),
            Op::Powf(a, b) => format!("ca.power({}, {})", g(a), g(b)),
            Op::Call1(f, a) => format!("{}({})", func(f), g(a)),
            Op::Atan2(y, x) => format!("ca.atan2({}, {})", g(y), g(x)),
            Op::Clamp(x, lo, hi) => format!("_saturate({}, {}, {})", g(x), g(lo), g(hi)),
        };
        let d = inlined_depth(op, &depth);
        if !op.is_leaf() && (uses[i] > 1 || d > MAX_INLINE_DEPTH) {
            let v = format!("v{next}");
            next += 1;
            let _ = writeln!(out, "    {v} = {e}");
            text.push(v);
            depth.push(0);
        } else {
            text.push(e);
            depth.push(if op.is_leaf() { 0 } else { d });
        }
    }
    let values: Vec<&str> = program
        .outputs
        .iter()
        .map(|&s| text[s as usize].as_str())
        .collect();
    let _ = writeln!(out, "    out = [");
    for v in &values {
        let _ = writeln!(out, "        {v},");
    }
    let _ = writeln!(out, "    ]");
    if spec.form == KernelForm::LoopedSolve {
        // M (row-major) then f: u̇ = M⁻¹ f (the Rust kernel's looped LDLᵀ)
        let n = spec.shape.len();
        let _ = writeln!(
            out,
            "    return ca.solve(_matrix(out[:{nn}], {n}, {n}), _vector(out[{nn}:]))",
            nn = n * n
        );
        return;
    }
    match spec.shape {
        Shape::Matrix(r, c) => {
            let _ = writeln!(out, "    return _matrix(out, {r}, {c})");
        }
        _ => {
            let _ = writeln!(out, "    return _vector(out)");
        }
    }
}

/// The Python list literal `[("t", 1, True), ("q", 4, False), …]`.
fn arguments(spec: &KernelSpec) -> String {
    let items: Vec<String> = spec
        .args
        .iter()
        .map(|a| {
            let n = if a.scalar { 1 } else { a.symbols.len() };
            let scalar = if a.scalar { "True" } else { "False" };
            format!("({}, {n}, {scalar})", py_str(&a.name))
        })
        .collect();
    format!("[{}]", items.join(", "))
}

fn shape(s: Shape) -> String {
    let (rows, cols) = sympy::shape(s);
    format!("({rows}, {cols})")
}

/// `casadi/<model>.py`: the model's kernels from their lowered programs
/// (in the model's order), then its composites.
pub fn module(layout: &Layout, lowered: &LoweredModel<'_>) -> GeneratedFile {
    let model = lowered.model;
    let kernels: Vec<(&KernelSpec, &Program)> = lowered
        .kernels
        .iter()
        .map(|k| (k.spec, &k.program))
        .collect();
    let composites: Vec<_> = lowered
        .composites
        .iter()
        .map(|c| (c.spec, &c.parts))
        .collect();
    let mut s = String::new();
    for line in layout.model_header(&model.source, &model.name).lines() {
        let _ = writeln!(s, "# {line}");
    }
    let _ = writeln!(
        s,
        "\"\"\"{title}\n\n\
         CasADi (SX) form of the kernels of `{module}`, built from the\n\
         same lowered programs; arguments and orderings as in\n\
         `{manifest}`. Each kernel is a Python function of its\n\
         arguments (anything CasADi can index: SX or MX symbols, DM, numbers) that\n\
         returns its result; `functions()` returns a `casadi.Function` per kernel.\n\
         The LDLT pivot guards of the Rust kernels are not checked here.\n\"\"\"\n",
        title = model.title,
        module = layout.module_rs(&model.name),
        manifest = layout.manifest(&model.name),
    );
    sympy::module_identity(
        &mut s,
        "import casadi as ca",
        &model.name,
        &model.declaration_hash,
    );
    let _ = writeln!(
        s,
        "# kernel: (arguments as (name, length, scalar), result shape)"
    );
    let _ = writeln!(s, "KERNELS = {{");
    for (spec, _) in &kernels {
        let _ = writeln!(
            s,
            "    {}: ({}, {}),",
            py_str(&spec.name),
            arguments(spec),
            shape(spec.shape)
        );
    }
    for (comp, parts) in &composites {
        let len: usize = parts.iter().map(|p| p.shape.len()).sum();
        if let Some(first) = parts.first() {
            let _ = writeln!(
                s,
                "    {}: ({}, ({len}, 1)),",
                py_str(&comp.name),
                arguments(first)
            );
        }
    }
    let _ = writeln!(s, "}}\n");
    s.push_str(
        "\ndef _saturate(x, lo, hi):\n    return ca.fmin(ca.fmax(x, lo), hi)\n\n\n\
         def _vector(out):\n    return ca.vertcat(*out)\n\n\n\
         def _matrix(out, rows, cols):\n    \
         # row-major values into a rows x cols matrix\n    \
         return ca.reshape(ca.vertcat(*out), cols, rows).T\n",
    );
    for (spec, program) in &kernels {
        let params: Vec<&str> = spec.args.iter().map(|a| a.name.as_str()).collect();
        let _ = writeln!(s, "\n\ndef {}({}):", spec.name, params.join(", "));
        let _ = writeln!(s, "    {}", py_str(spec.doc.lines().next().unwrap_or("")));
        kernel_body(spec, program, &mut s);
    }
    for (comp, parts) in &composites {
        let Some(first) = parts.first() else { continue };
        let params: Vec<&str> = first.args.iter().map(|a| a.name.as_str()).collect();
        let args = params.join(", ");
        let _ = writeln!(s, "\n\ndef {}({args}):", comp.name);
        let _ = writeln!(s, "    {}", py_str(comp.doc.lines().next().unwrap_or("")));
        let calls: Vec<String> = parts
            .iter()
            .map(|p| format!("{}({args})", p.name))
            .collect();
        let _ = writeln!(s, "    return ca.vertcat({})", calls.join(", "));
    }
    s.push_str(
        "\n\ndef functions():\n    \
         \"\"\"A `casadi.Function` per kernel, over SX symbols named as the manifest\n    \
         names the arguments (inputs), the kernel's name (output).\"\"\"\n    \
         result = {}\n    \
         for name, (args, _) in KERNELS.items():\n        \
         syms = [ca.SX.sym(a, n) for a, n, _ in args]\n        \
         value = globals()[name](*syms)\n        \
         result[name] = ca.Function(\n            \
         MODEL + \"_\" + name, syms, [value], [a for a, _, _ in args], [name]\n        \
         )\n    \
         return result\n",
    );
    GeneratedFile {
        path: layout.casadi(&model.name),
        contents: s,
    }
}
