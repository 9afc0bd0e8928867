//! Rust emission: a lowered [`Program`] becomes one generic, allocation-free,
//! panic-free function, built with `quote` and formatted with `prettyplease`.
//!
//! Emitted functions are generic over `T: Real` (the `real` module of the
//! kernels crate: `num_traits::Float` plus a literal conversion), so one
//! source serves f32 and f64. Inputs arrive as fixed-size arrays and are
//! destructured (no indexing, so no bounds checks); outputs are arrays or
//! nested arrays built as literals. Every slot used more than once is one
//! `let`; single-use operations are inlined with the parentheses their
//! precedence needs (evaluation order is the program's, so the emitted code
//! computes bit-for-bit what [`Program::eval`] computes, up to the math
//! library).

use crate::expr::{Context, Expr, Func, Symbol};
/// How a kernel's result is computed from its outputs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum KernelForm {
    /// The outputs are the result (every kernel but a large model's `udot`).
    #[default]
    Straight,
    /// The outputs are M (row-major) then f; the result is M⁻¹ f by the
    /// looped LDLᵀ (`real::ldlt_solve`; the `looped` module).
    LoopedSolve,
}
use crate::lower::{lower, GuardError, LowerError, Op, Program};
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};
use std::collections::HashSet;

/// One argument of a kernel: a scalar or a fixed-size array of symbols.
#[derive(Clone, Debug)]
pub struct ArgSpec {
    /// The Rust argument name.
    pub name: String,
    /// The symbols it carries, in order.
    pub symbols: Vec<Symbol>,
    /// A scalar argument (`name: T`) rather than an array.
    pub scalar: bool,
}

/// The shape of a kernel's result.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// `T`
    Scalar,
    /// `[T; n]`
    Vector(usize),
    /// `[[T; cols]; rows]`, row-major outputs
    Matrix(usize, usize),
}

impl Shape {
    /// Number of scalar outputs.
    pub fn len(self) -> usize {
        match self {
            Shape::Scalar => 1,
            Shape::Vector(n) => n,
            Shape::Matrix(r, c) => r * c,
        }
    }

    /// True for an empty shape.
    pub fn is_empty(self) -> bool {
        self.len() == 0
    }
}

/// A kernel to emit.
#[derive(Clone, Debug)]
pub struct KernelSpec {
    /// Function name.
    pub name: String,
    /// Doc comment (Markdown).
    pub doc: String,
    /// Arguments in order.
    pub args: Vec<ArgSpec>,
    /// Result shape.
    pub shape: Shape,
    /// Outputs, row-major, `shape.len()` of them.
    pub outputs: Vec<Expr>,
    /// Expressions that must be strictly positive, checked before anything
    /// that uses them: `dₖ − τ_p·Mₖₖ` for LDLᵀ pivots (the kernel returns
    /// `Err(KernelError::NonPositivePivot { index })` otherwise), `|d| − τ_s·s`
    /// for configuration-dependent denominators (`SingularConfiguration`),
    /// with τ the [`crate::lower::Tolerance`] symbols.
    pub guards: Vec<Expr>,
    /// How the result comes from the outputs: they are the result
    /// (`Straight`), or M and f of a looped solve (the `looped` module).
    pub form: KernelForm,
}

impl KernelSpec {
    /// Whether the kernel returns a `Result`: it has guards, or it is a
    /// looped solve (whose pivots are checked in the loop).
    pub fn fallible(&self) -> bool {
        !self.guards.is_empty() || self.form == KernelForm::LoopedSolve
    }
}

/// A kernel that concatenates the vector results of other kernels of the
/// same model, calling them instead of repeating their code (e.g. `rhs` =
/// [`qdot`; `udot`]). It takes the same arguments as its parts.
#[derive(Clone, Debug)]
pub struct CompositeSpec {
    /// Function name.
    pub name: String,
    /// Doc comment (Markdown).
    pub doc: String,
    /// Names of the parts, in order; each must be a vector kernel of the
    /// model with the same arguments.
    pub parts: Vec<String>,
}

/// Why a kernel could not be emitted.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum EmitError {
    /// Lowering failed.
    #[error("kernel `{kernel}`: {source}")]
    Lower {
        /// the kernel
        kernel: String,
        /// the cause
        source: LowerError,
    },
    /// A composite names a part that is not a vector kernel of the model
    /// with the composite's arguments.
    #[error(
        "composite kernel `{kernel}`: part `{part}` is not a vector kernel with the same arguments"
    )]
    Part {
        /// the composite
        kernel: String,
        /// the part
        part: String,
    },
    /// A kernel takes a name the generated module reserves (the registry
    /// adapter `evaluate` and its descriptor `KERNELS`).
    #[error("kernel `{kernel}`: the name is reserved in generated modules")]
    Reserved {
        /// the kernel
        kernel: String,
    },
    /// A looped-solve kernel (the `looped` module) could not be emitted.
    #[error("kernel `{kernel}`: looped solve: {reason}")]
    Looped {
        /// the kernel
        kernel: String,
        /// what was wrong
        reason: String,
    },
    /// The output count does not match the shape.
    #[error("kernel `{kernel}`: {got} outputs for a result of {want}")]
    Shape {
        /// the kernel
        kernel: String,
        /// outputs given
        got: usize,
        /// outputs the shape needs
        want: usize,
    },
}

/// An emitted kernel and its figures.
pub struct EmittedKernel {
    /// The function.
    pub item: syn::ItemFn,
    /// The lowered program.
    pub program: Program,
}

/// Transliterates a declared name into a Rust identifier fragment.
pub fn rust_name(name: &str) -> String {
    const GREEK: &[(char, &str)] = &[
        ('α', "alpha"),
        ('β', "beta"),
        ('γ', "gamma"),
        ('δ', "delta"),
        ('Δ', "Delta"),
        ('ε', "epsilon"),
        ('ζ', "zeta"),
        ('η', "eta"),
        ('θ', "theta"),
        ('Θ', "Theta"),
        ('κ', "kappa"),
        ('λ', "lambda"),
        ('μ', "mu"),
        ('ν', "nu"),
        ('ξ', "xi"),
        ('π', "pi"),
        ('ρ', "rho"),
        ('σ', "sigma"),
        ('τ', "tau"),
        ('φ', "phi"),
        ('Φ', "Phi"),
        ('χ', "chi"),
        ('ψ', "psi"),
        ('Ψ', "Psi"),
        ('ω', "omega"),
        ('Ω', "Omega"),
    ];
    let mut s = String::new();
    for ch in name.chars() {
        if ch.is_ascii_alphanumeric() || ch == '_' {
            s.push(ch);
        } else if let Some((_, t)) = GREEK.iter().find(|(g, _)| *g == ch) {
            s.push_str(t);
        } else {
            s.push('_');
        }
    }
    if s.is_empty() || s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert(0, 'v');
    }
    s
}

fn is_reserved(s: &str) -> bool {
    const KEYWORDS: &[&str] = &[
        "as", "break", "const", "continue", "crate", "else", "enum", "extern", "false", "fn",
        "for", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub", "ref",
        "return", "self", "Self", "static", "struct", "super", "trait", "true", "type", "unsafe",
        "use", "where", "while", "async", "await", "dyn", "abstract", "become", "box", "do",
        "final", "macro", "override", "priv", "typeof", "unsized", "virtual", "yield", "try",
        "gen", "T", "_",
    ];
    KEYWORDS.contains(&s)
        || (s.len() > 1 && s.starts_with('t') && s[1..].chars().all(|c| c.is_ascii_digit()))
}

/// Unique, valid Rust identifiers for the symbols of all arguments.
fn binding_names(ctx: &Context, args: &[ArgSpec]) -> Vec<Vec<String>> {
    let mut used: HashSet<String> = args.iter().map(|a| a.name.clone()).collect();
    args.iter()
        .map(|a| {
            if a.scalar {
                return vec![a.name.clone()];
            }
            a.symbols
                .iter()
                .map(|&s| {
                    let mut n = rust_name(ctx.symbol_name(s));
                    if is_reserved(&n) {
                        n.push('_');
                    }
                    let base = n.clone();
                    let mut k = 1;
                    while used.contains(&n) {
                        k += 1;
                        n = format!("{base}_{k}");
                    }
                    used.insert(n.clone());
                    n
                })
                .collect()
        })
        .collect()
}

/// Precedence of emitted expressions: higher binds tighter.
const PREC_ADD: u8 = 1;
const PREC_MUL: u8 = 2;
const PREC_UNARY: u8 = 3;
const PREC_ATOM: u8 = 4;

/// Deepest expression inlined into another before it gets its own `let`.
const MAX_INLINE_DEPTH: u32 = 12;

/// The pattern binding `name` where it is `used`, else `_`.
pub(crate) fn binding(name: impl std::fmt::Display, used: bool) -> TokenStream {
    if used {
        let id = format_ident!("{}", name.to_string());
        quote!(#id)
    } else {
        quote!(_)
    }
}

/// How deep `op`'s expression nests once its operands are inlined: one
/// more than its deepest operand (`depth` by slot, 0 for a slot bound to
/// a variable).
pub(crate) fn inlined_depth(op: &Op, depth: &[u32]) -> u32 {
    1 + op.operands().map(|a| depth[a as usize]).max().unwrap_or(0)
}

/// The kernel's method for a function: its own name, but for `clamp`
/// (the support trait's `saturate`).
fn method(f: Func) -> &'static str {
    match f {
        Func::Clamp => "saturate",
        f => f.name(),
    }
}

/// Lowers and emits one kernel.
pub fn emit_kernel(ctx: &Context, spec: &KernelSpec) -> Result<EmittedKernel, EmitError> {
    if spec.form == KernelForm::LoopedSolve {
        return emit_looped_solve(ctx, spec);
    }
    if spec.outputs.len() != spec.shape.len() {
        return Err(EmitError::Shape {
            kernel: spec.name.clone(),
            got: spec.outputs.len(),
            want: spec.shape.len(),
        });
    }
    let inputs: Vec<Symbol> = spec
        .args
        .iter()
        .flat_map(|a| a.symbols.iter().copied())
        .collect();
    let program =
        lower(ctx, &inputs, &spec.outputs, &spec.guards).map_err(|source| EmitError::Lower {
            kernel: spec.name.clone(),
            source,
        })?;
    let item = emit_program(ctx, spec, &program);
    Ok(EmittedKernel { item, program })
}

/// A kernel's parameter list and the destructuring of its array
/// arguments: unused inputs as `_name` (scalars) or `_` patterns.
fn parameters(
    spec: &KernelSpec,
    names: &[Vec<String>],
    input_used: &[bool],
) -> (Vec<TokenStream>, Vec<TokenStream>) {
    let mut params = Vec::new();
    let mut destructure = Vec::new();
    let mut flat = 0usize;
    for (a, ns) in spec.args.iter().zip(names) {
        let an = format_ident!("{}", a.name);
        if a.scalar {
            let used = input_used.get(flat).copied().unwrap_or(false);
            let an = if used {
                an
            } else {
                format_ident!("_{}", a.name)
            };
            params.push(quote!(#an: T));
            flat += 1;
            continue;
        }
        let n = a.symbols.len();
        let any_used = (flat..flat + n).any(|i| input_used[i]);
        if any_used {
            let pats: Vec<TokenStream> = ns
                .iter()
                .enumerate()
                .map(|(k, nm)| binding(nm, input_used[flat + k]))
                .collect();
            let nl = Literal::usize_unsuffixed(n);
            params.push(quote!(#an: &[T; #nl]));
            destructure.push(quote!(let [#(#pats),*] = *#an;));
        } else {
            let an = format_ident!("_{}", a.name);
            let nl = Literal::usize_unsuffixed(n);
            params.push(quote!(#an: &[T; #nl]));
        }
        flat += n;
    }
    (params, destructure)
}

/// The early return of a guard on the value `v`: the kernel error its
/// kind names (an LDLᵀ pivot, or a singular configuration).
fn guard_stmt(error: GuardError, v: syn::Expr) -> syn::Stmt {
    let error: syn::Expr = match error {
        GuardError::Singular(j) => {
            let jl = Literal::usize_unsuffixed(j);
            syn::parse_quote!(crate::real::KernelError::SingularConfiguration { index: #jl })
        }
        GuardError::Pivot(j) => {
            let jl = Literal::usize_unsuffixed(j);
            syn::parse_quote!(crate::real::KernelError::NonPositivePivot { index: #jl })
        }
    };
    syn::parse_quote! {
        if !T::positive(#v) {
            return Err(#error);
        }
    }
}

fn emit_program(ctx: &Context, spec: &KernelSpec, program: &Program) -> syn::ItemFn {
    let names = binding_names(ctx, &spec.args);
    let input_names: Vec<&String> = names.iter().flatten().collect();
    let uses = program.use_counts();
    let guard_index = program.guard_of_slot();

    // which input bindings are used at all
    let mut input_used = vec![false; input_names.len()];
    for op in &program.ops {
        if let Op::Input(i) = op {
            input_used[*i as usize] = true;
        }
    }

    let (params, destructure) = parameters(spec, &names, &input_used);

    // slots: expressions and precedence; `let` for shared ones
    let mut body: Vec<syn::Stmt> = Vec::new();
    let mut expr: Vec<Option<(syn::Expr, u8)>> = Vec::with_capacity(program.ops.len());
    // nesting depth of each inlined expression: deep ones get a `let`, so
    // that neither rustc nor the formatter recurses without bound
    let mut depth: Vec<u32> = Vec::with_capacity(program.ops.len());
    let mut next_temp = 0usize;
    let input_idents: Vec<syn::Ident> =
        input_names.iter().map(|n| format_ident!("{}", n)).collect();
    for (i, op) in program.ops.iter().enumerate() {
        // an operand: a `let`-bound or leaf expression is cloned (cheap); an
        // inlined one is used exactly once, so it is moved
        let mut get = |s: u32, min: u8| -> syn::Expr {
            let slot = &mut expr[s as usize];
            let (e, p) = if uses[s as usize] > 1 || program.ops[s as usize].is_leaf() {
                slot.clone()
                    .unwrap_or_else(|| (path_expr(format_ident!("unreachable_slot")), PREC_ATOM))
            } else {
                slot.take()
                    .unwrap_or_else(|| (path_expr(format_ident!("unreachable_slot")), PREC_ATOM))
            };
            if p < min {
                paren(e)
            } else {
                e
            }
        };
        // `a op b` at precedence `prec` (left-associative: `b` binds tighter)
        macro_rules! infix {
            ($a:expr, $op:ident, $b:expr, $prec:expr) => {
                (
                    binary(
                        get($a, $prec),
                        syn::BinOp::$op(Default::default()),
                        get($b, $prec + 1),
                    ),
                    $prec,
                )
            };
        }
        let (e, prec) = match *op {
            Op::Input(k) => (path_expr(input_idents[k as usize].clone()), PREC_ATOM),
            Op::Const(b) => {
                let x = f64::from_bits(b);
                (lit(x), if x < 0.0 { PREC_UNARY } else { PREC_ATOM })
            }
            Op::Pi => (t_call("PI", vec![]), PREC_ATOM),
            Op::Tolerance(t) => (t_call(t.method(), vec![]), PREC_ATOM),
            Op::Add(a, b) => infix!(a, Add, b, PREC_ADD),
            Op::Sub(a, b) => infix!(a, Sub, b, PREC_ADD),
            Op::Mul(a, b) => infix!(a, Mul, b, PREC_MUL),
            Op::Div(a, b) => infix!(a, Div, b, PREC_MUL),
            Op::Neg(a) => (negate(get(a, PREC_UNARY + 1)), PREC_UNARY),
            Op::Sqrt(a) => (method_call(get(a, PREC_ATOM), "sqrt", vec![]), PREC_ATOM),
            Op::Powf(a, b) => {
                let base = get(a, PREC_ATOM);
                (method_call(base, "powf", vec![get(b, 0)]), PREC_ATOM)
            }
            Op::Call1(f, a) => (method_call(get(a, PREC_ATOM), method(f), vec![]), PREC_ATOM),
            Op::Atan2(y, x) => {
                let y = get(y, PREC_ATOM);
                (method_call(y, "atan2", vec![get(x, 0)]), PREC_ATOM)
            }
            Op::Clamp(x, lo, hi) => {
                let x = get(x, PREC_ATOM);
                let lo = get(lo, 0);
                (method_call(x, "saturate", vec![lo, get(hi, 0)]), PREC_ATOM)
            }
        };
        let d = inlined_depth(op, &depth);
        let guard = guard_index.get(&(i as u32)).copied();
        let shared = !op.is_leaf() && (uses[i] > 1 || guard.is_some() || d > MAX_INLINE_DEPTH);
        let value = if shared {
            let id = format_ident!("t{}", next_temp);
            next_temp += 1;
            body.push(let_stmt(id.clone(), e));
            depth.push(0);
            path_expr(id)
        } else {
            depth.push(d);
            e
        };
        if let Some(k) = guard {
            let v = value.clone();
            body.push(guard_stmt(program.guards[k].error, v));
        }
        expr.push(Some((value, if shared { PREC_ATOM } else { prec })));
    }
    let mut out = |s: u32| -> syn::Expr {
        let slot = &mut expr[s as usize];
        let e = if uses[s as usize] > 1 || program.ops[s as usize].is_leaf() {
            slot.clone()
        } else {
            slot.take()
        };
        e.map(|(e, _)| e)
            .unwrap_or_else(|| path_expr(format_ident!("unreachable_slot")))
    };
    let (ret_ty, value) = match spec.shape {
        Shape::Scalar => (quote!(T), out(program.outputs[0])),
        Shape::Vector(n) => {
            let n = Literal::usize_unsuffixed(n);
            let items: Vec<syn::Expr> = program.outputs.iter().map(|&s| out(s)).collect();
            (quote!([T; #n]), array(items))
        }
        Shape::Matrix(r, c) => {
            let rows: Vec<syn::Expr> = program
                .outputs
                .chunks(c.max(1))
                .map(|row| {
                    let items: Vec<syn::Expr> = row.iter().map(|&s| out(s)).collect();
                    array(items)
                })
                .collect();
            let (r, c) = (Literal::usize_unsuffixed(r), Literal::usize_unsuffixed(c));
            (quote!([[T; #c]; #r]), array(rows))
        }
    };
    let (ret_ty, value) = if program.guards.is_empty() {
        (ret_ty, value)
    } else {
        let ok: syn::Expr = syn::parse_quote!(Ok(#value));
        (quote!(Result<#ret_ty, crate::real::KernelError>), ok)
    };
    let name = format_ident!("{}", spec.name);
    let doc = doc_attrs(&spec.doc);
    let mut item: syn::ItemFn = syn::parse_quote! {
        #(#doc)*
        #[allow(clippy::excessive_precision, clippy::approx_constant)]
        pub fn #name<T: Real>(#(#params),*) -> #ret_ty {
            #(#destructure)*
        }
    };
    item.block.stmts.extend(body);
    item.block.stmts.push(syn::Stmt::Expr(value, None));
    item
}

fn path_expr(id: syn::Ident) -> syn::Expr {
    syn::Expr::Path(syn::ExprPath {
        attrs: vec![],
        qself: None,
        path: syn::Path::from(id),
    })
}

fn paren(e: syn::Expr) -> syn::Expr {
    syn::Expr::Paren(syn::ExprParen {
        attrs: vec![],
        paren_token: Default::default(),
        expr: Box::new(e),
    })
}

fn binary(l: syn::Expr, op: syn::BinOp, r: syn::Expr) -> syn::Expr {
    syn::Expr::Binary(syn::ExprBinary {
        attrs: vec![],
        left: Box::new(l),
        op,
        right: Box::new(r),
    })
}

fn negate(e: syn::Expr) -> syn::Expr {
    syn::Expr::Unary(syn::ExprUnary {
        attrs: vec![],
        op: syn::UnOp::Neg(Default::default()),
        expr: Box::new(e),
    })
}

fn method_call(receiver: syn::Expr, name: &str, args: Vec<syn::Expr>) -> syn::Expr {
    syn::Expr::MethodCall(syn::ExprMethodCall {
        attrs: vec![],
        receiver: Box::new(receiver),
        dot_token: Default::default(),
        method: format_ident!("{}", name),
        turbofish: None,
        paren_token: Default::default(),
        args: args.into_iter().collect(),
    })
}

/// `T::name(args)`
fn t_call(name: &str, args: Vec<syn::Expr>) -> syn::Expr {
    let mut path = syn::Path::from(format_ident!("T"));
    path.segments
        .push(syn::PathSegment::from(format_ident!("{}", name)));
    syn::Expr::Call(syn::ExprCall {
        attrs: vec![],
        func: Box::new(syn::Expr::Path(syn::ExprPath {
            attrs: vec![],
            qself: None,
            path,
        })),
        paren_token: Default::default(),
        args: args.into_iter().collect(),
    })
}

fn array(items: Vec<syn::Expr>) -> syn::Expr {
    syn::Expr::Array(syn::ExprArray {
        attrs: vec![],
        bracket_token: Default::default(),
        elems: items.into_iter().collect(),
    })
}

fn let_stmt(id: syn::Ident, e: syn::Expr) -> syn::Stmt {
    syn::Stmt::Local(syn::Local {
        attrs: vec![],
        let_token: Default::default(),
        pat: syn::Pat::Ident(syn::PatIdent {
            attrs: vec![],
            by_ref: None,
            mutability: None,
            ident: id,
            subpat: None,
        }),
        init: Some(syn::LocalInit {
            eq_token: Default::default(),
            expr: Box::new(e),
            diverge: None,
        }),
        semi_token: Default::default(),
    })
}

fn float_lit(x: f64) -> syn::Expr {
    syn::Expr::Lit(syn::ExprLit {
        attrs: vec![],
        lit: syn::Lit::Float(syn::LitFloat::from(Literal::f64_unsuffixed(x))),
    })
}

/// A constant: `T::lit(x)`, `T::lit(-x)`, or NaN/infinities.
fn lit(x: f64) -> syn::Expr {
    if x.is_nan() {
        t_call("nan", vec![])
    } else if x == f64::INFINITY {
        t_call("infinity", vec![])
    } else if x == f64::NEG_INFINITY {
        t_call("neg_infinity", vec![])
    } else if x < 0.0 {
        t_call("lit", vec![negate(float_lit(-x))])
    } else {
        t_call("lit", vec![float_lit(x)])
    }
}

/// Emits a composite kernel over `parts` (already validated specs, in
/// order); it is fallible if any part is.
pub fn emit_composite(
    spec: &CompositeSpec,
    parts: &[&KernelSpec],
) -> Result<syn::ItemFn, EmitError> {
    let part_error = |part: &str| EmitError::Part {
        kernel: spec.name.clone(),
        part: part.to_string(),
    };
    let first = parts.first().ok_or_else(|| part_error("(none)"))?;
    let arg_names: Vec<&str> = first.args.iter().map(|a| a.name.as_str()).collect();
    let mut params = Vec::new();
    for a in &first.args {
        let an = format_ident!("{}", a.name);
        if a.scalar {
            params.push(quote!(#an: T));
        } else {
            let n = Literal::usize_unsuffixed(a.symbols.len());
            params.push(quote!(#an: &[T; #n]));
        }
    }
    let call_args: Vec<syn::Ident> = arg_names.iter().map(|n| format_ident!("{}", n)).collect();
    let fallible = parts.iter().any(|p| p.fallible());
    let mut stmts = Vec::new();
    let mut values = Vec::new();
    for (k, part) in parts.iter().enumerate() {
        let Shape::Vector(len) = part.shape else {
            return Err(part_error(&part.name));
        };
        if part
            .args
            .iter()
            .map(|a| a.name.as_str())
            .ne(arg_names.iter().copied())
        {
            return Err(part_error(&part.name));
        }
        let names: Vec<syn::Ident> = (0..len).map(|i| format_ident!("p{}_{}", k, i)).collect();
        let f = format_ident!("{}", part.name);
        let call = if !part.fallible() {
            quote!(#f(#(#call_args),*))
        } else {
            quote!(#f(#(#call_args),*)?)
        };
        stmts.push(quote!(let [#(#names),*] = #call;));
        values.extend(names);
    }
    let total = Literal::usize_unsuffixed(values.len());
    let (ret_ty, value) = if fallible {
        (
            quote!(Result<[T; #total], crate::real::KernelError>),
            quote!(Ok([#(#values),*])),
        )
    } else {
        (quote!([T; #total]), quote!([#(#values),*]))
    };
    let name = format_ident!("{}", spec.name);
    let doc = doc_attrs(&spec.doc);
    Ok(syn::parse_quote! {
        #(#doc)*
        pub fn #name<T: Real>(#(#params),*) -> #ret_ty {
            #(#stmts)*
            #value
        }
    })
}

/// `#[doc = "…"]` attributes, one per line.
pub fn doc_attrs(doc: &str) -> Vec<TokenStream> {
    doc.lines()
        .map(|l| {
            let l = format!(" {l}");
            quote!(#[doc = #l])
        })
        .collect()
}

/// `#![doc = "…"]` attributes (a module's inner doc), one per line.
pub fn inner_doc(text: &str) -> TokenStream {
    let lines = text.lines().map(|l| {
        let l = format!(" {l}");
        quote!(#![doc = #l])
    });
    quote!(#(#lines)*)
}

/// Formats a module: a header comment (source declaration, "do not edit"),
/// then the prelude items (docs, constants), then the kernels, pretty-printed.
pub fn format_file(header: &str, prelude: TokenStream, kernels: Vec<syn::ItemFn>) -> String {
    let mut file: syn::File = match syn::parse2(prelude.clone()) {
        Ok(f) => f,
        // emission bug: keep the raw tokens so the failure is visible in the diff
        Err(e) => {
            return format!(
                "// {header}\ncompile_error!({:?});\n{prelude}\n",
                e.to_string()
            )
        }
    };
    file.items.extend(kernels.into_iter().map(syn::Item::Fn));
    let mut out = String::new();
    for line in header.lines() {
        out.push_str("// ");
        out.push_str(line);
        out.push('\n');
    }
    out.push_str(&prettyplease::unparse(&file));
    out
}

/// Emits a [`KernelForm::LoopedSolve`] kernel: the straight-line program
/// of M and f (as `emit_kernel` emits any kernel, here of shape
/// `Matrix(n + 1, n)`: M's rows then f), bound to two local arrays, then
/// `crate::real::ldlt_solve(&mut mass, &mut forcing)?` and `Ok(forcing)`.
fn emit_looped_solve(ctx: &Context, spec: &KernelSpec) -> Result<EmittedKernel, EmitError> {
    let looped_error = |reason: &str| EmitError::Looped {
        kernel: spec.name.clone(),
        reason: reason.into(),
    };
    let Shape::Vector(n) = spec.shape else {
        return Err(looped_error("its result is not a vector"));
    };
    if spec.outputs.len() != n * n + n {
        return Err(EmitError::Shape {
            kernel: spec.name.clone(),
            got: spec.outputs.len(),
            want: n * n + n,
        });
    }
    let system = KernelSpec {
        shape: Shape::Matrix(n + 1, n),
        form: KernelForm::Straight,
        ..spec.clone()
    };
    let EmittedKernel { mut item, program } = emit_kernel(ctx, &system)?;
    let value = match item.block.stmts.pop() {
        Some(syn::Stmt::Expr(e, None)) => e,
        _ => return Err(looped_error("no result expression")),
    };
    // `Ok([..])` when the straight-line part has guards
    let value = match value {
        syn::Expr::Call(call) if matches!(&*call.func, syn::Expr::Path(p) if p.path.is_ident("Ok")) => {
            call.args
                .into_iter()
                .next()
                .ok_or_else(|| looped_error("an empty `Ok`"))?
        }
        e => e,
    };
    let syn::Expr::Array(rows) = value else {
        return Err(looped_error("the result is not an array"));
    };
    let mut rows: Vec<syn::Expr> = rows.elems.into_iter().collect();
    let forcing = rows.pop().ok_or_else(|| looped_error("no forcing row"))?;
    let nl = proc_macro2::Literal::usize_unsuffixed(n);
    // the arrays are bound after every `let` of the program (shadowing an
    // input of the same name is harmless: their initialisers see the input)
    let tail: Vec<syn::Stmt> = syn::parse_quote! {
        let mut mass: [[T; #nl]; #nl] = [#(#rows),*];
        let mut forcing: [T; #nl] = #forcing;
        crate::real::ldlt_solve(&mut mass, &mut forcing)?;
    };
    item.block.stmts.extend(tail);
    item.block
        .stmts
        .push(syn::Stmt::Expr(syn::parse_quote!(Ok(forcing)), None));
    item.sig.output = syn::parse_quote!(-> Result<[T; #nl], crate::real::KernelError>);
    Ok(EmittedKernel { item, program })
}
