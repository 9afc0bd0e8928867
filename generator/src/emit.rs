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
use crate::lower::{lower, LowerError, Op, Program};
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
    /// Expressions that must be strictly positive (e.g. LDLᵀ pivots); the
    /// kernel returns `Err(KernelError::NonPositivePivot { index })` otherwise.
    pub guards: Vec<Expr>,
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
    /// The function's tokens.
    pub tokens: TokenStream,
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

fn lit(x: f64) -> TokenStream {
    if x.is_nan() {
        quote!(T::nan())
    } else if x == f64::INFINITY {
        quote!(T::infinity())
    } else if x == f64::NEG_INFINITY {
        quote!(T::neg_infinity())
    } else if x < 0.0 {
        let l = Literal::f64_unsuffixed(-x);
        quote!(T::lit(-#l))
    } else {
        let l = Literal::f64_unsuffixed(x);
        quote!(T::lit(#l))
    }
}

fn method(f: Func) -> &'static str {
    match f {
        Func::Sin => "sin",
        Func::Cos => "cos",
        Func::Tan => "tan",
        Func::Atan => "atan",
        Func::Exp => "exp",
        Func::Ln => "ln",
        Func::Abs => "abs",
        Func::Sign => "sign",
        Func::Atan2 => "atan2",
        Func::Clamp => "saturate",
    }
}

/// Lowers and emits one kernel.
pub fn emit_kernel(ctx: &Context, spec: &KernelSpec) -> Result<EmittedKernel, EmitError> {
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
    let tokens = emit_program(ctx, spec, &program);
    Ok(EmittedKernel { tokens, program })
}

fn emit_program(ctx: &Context, spec: &KernelSpec, program: &Program) -> TokenStream {
    let names = binding_names(ctx, &spec.args);
    let input_names: Vec<&String> = names.iter().flatten().collect();
    let uses = program.use_counts();
    let guard_index: std::collections::HashMap<u32, usize> = program
        .guards
        .iter()
        .enumerate()
        .map(|(k, &s)| (s, k))
        .collect();

    // which input bindings are used at all
    let mut input_used = vec![false; input_names.len()];
    for op in &program.ops {
        if let Op::Input(i) = op {
            input_used[*i as usize] = true;
        }
    }

    // argument list and destructuring
    let mut params = Vec::new();
    let mut destructure = Vec::new();
    let mut flat = 0usize;
    for (a, ns) in spec.args.iter().zip(&names) {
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
                .map(|(k, nm)| {
                    if input_used[flat + k] {
                        let id = format_ident!("{}", nm);
                        quote!(#id)
                    } else {
                        quote!(_)
                    }
                })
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

    // slots: tokens and precedence; `let` for shared ones
    let mut body = Vec::new();
    let mut expr: Vec<(TokenStream, u8)> = Vec::with_capacity(program.ops.len());
    let mut next_temp = 0usize;
    for (i, op) in program.ops.iter().enumerate() {
        let get = |s: u32, min: u8| -> TokenStream {
            let (t, p) = &expr[s as usize];
            if *p < min {
                quote!((#t))
            } else {
                t.clone()
            }
        };
        let (tokens, prec) = match *op {
            Op::Input(k) => {
                let id = format_ident!("{}", input_names[k as usize]);
                (quote!(#id), PREC_ATOM)
            }
            Op::Const(b) => {
                let x = f64::from_bits(b);
                (lit(x), if x < 0.0 { PREC_UNARY } else { PREC_ATOM })
            }
            Op::Pi => (quote!(T::PI()), PREC_ATOM),
            Op::Add(a, b) => {
                let (a, b) = (get(a, PREC_ADD), get(b, PREC_ADD + 1));
                (quote!(#a + #b), PREC_ADD)
            }
            Op::Sub(a, b) => {
                let (a, b) = (get(a, PREC_ADD), get(b, PREC_ADD + 1));
                (quote!(#a - #b), PREC_ADD)
            }
            Op::Mul(a, b) => {
                let (a, b) = (get(a, PREC_MUL), get(b, PREC_MUL + 1));
                (quote!(#a * #b), PREC_MUL)
            }
            Op::Div(a, b) => {
                let (a, b) = (get(a, PREC_MUL), get(b, PREC_MUL + 1));
                (quote!(#a / #b), PREC_MUL)
            }
            Op::Neg(a) => {
                let a = get(a, PREC_UNARY + 1);
                (quote!(-#a), PREC_UNARY)
            }
            Op::Sqrt(a) => {
                let a = get(a, PREC_ATOM);
                (quote!(#a.sqrt()), PREC_ATOM)
            }
            Op::Powf(a, b) => {
                let (a, b) = (get(a, PREC_ATOM), get(b, 0));
                (quote!(#a.powf(#b)), PREC_ATOM)
            }
            Op::Call1(f, a) => {
                let a = get(a, PREC_ATOM);
                let m = format_ident!("{}", method(f));
                (quote!(#a.#m()), PREC_ATOM)
            }
            Op::Atan2(y, x) => {
                let (y, x) = (get(y, PREC_ATOM), get(x, 0));
                (quote!(#y.atan2(#x)), PREC_ATOM)
            }
            Op::Clamp(x, lo, hi) => {
                let (x, lo, hi) = (get(x, PREC_ATOM), get(lo, 0), get(hi, 0));
                (quote!(#x.saturate(#lo, #hi)), PREC_ATOM)
            }
        };
        let shared = !op.is_leaf() && (uses[i] > 1 || guard_index.contains_key(&(i as u32)));
        if shared {
            let id = format_ident!("t{}", next_temp);
            next_temp += 1;
            body.push(quote!(let #id = #tokens;));
            if let Some(&k) = guard_index.get(&(i as u32)) {
                let kl = Literal::usize_unsuffixed(k);
                body.push(quote!(if !T::positive(#id) { return Err(crate::real::KernelError::NonPositivePivot { index: #kl }); }));
            }
            expr.push((quote!(#id), PREC_ATOM));
        } else {
            if let Some(&k) = guard_index.get(&(i as u32)) {
                let kl = Literal::usize_unsuffixed(k);
                body.push(quote!(if !T::positive(#tokens) { return Err(crate::real::KernelError::NonPositivePivot { index: #kl }); }));
            }
            expr.push((tokens, prec));
        }
    }
    let out = |s: u32| expr[s as usize].0.clone();
    let (ret_ty, value) = match spec.shape {
        Shape::Scalar => (quote!(T), out(program.outputs[0])),
        Shape::Vector(n) => {
            let n = Literal::usize_unsuffixed(n);
            let items: Vec<TokenStream> = program.outputs.iter().map(|&s| out(s)).collect();
            (quote!([T; #n]), quote!([#(#items),*]))
        }
        Shape::Matrix(r, c) => {
            let rows: Vec<TokenStream> = program
                .outputs
                .chunks(c.max(1))
                .map(|row| {
                    let items: Vec<TokenStream> = row.iter().map(|&s| out(s)).collect();
                    quote!([#(#items),*])
                })
                .collect();
            let (r, c) = (Literal::usize_unsuffixed(r), Literal::usize_unsuffixed(c));
            (quote!([[T; #c]; #r]), quote!([#(#rows),*]))
        }
    };
    let (ret_ty, value) = if program.guards.is_empty() {
        (ret_ty, value)
    } else {
        (
            quote!(Result<#ret_ty, crate::real::KernelError>),
            quote!(Ok(#value)),
        )
    };
    let name = format_ident!("{}", spec.name);
    let doc = doc_attrs(&spec.doc);
    quote! {
        #(#doc)*
        #[allow(clippy::excessive_precision, clippy::approx_constant)]
        pub fn #name<T: Real>(#(#params),*) -> #ret_ty {
            #(#destructure)*
            #(#body)*
            #value
        }
    }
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

/// Formats a module: a header comment (source declaration, "do not edit"),
/// then the items, pretty-printed.
pub fn format_file(header: &str, items: TokenStream) -> String {
    let file: syn::File = match syn::parse2(items.clone()) {
        Ok(f) => f,
        // emission bug: keep the raw tokens so the failure is visible in the diff
        Err(e) => return format!("{header}\ncompile_error!({:?});\n{items}\n", e.to_string()),
    };
    let mut out = String::new();
    for line in header.lines() {
        out.push_str("// ");
        out.push_str(line);
        out.push('\n');
    }
    out.push_str(&prettyplease::unparse(&file));
    out
}
