//! The registry backend: the crate's slice-based entry point
//! (`src/registry.rs`: `Arguments`, `Evaluation`, `ModelKernels`, the
//! length-checked `fixed` conversions, `MODELS`), from the model names only
//! so that partial generation writes it too, and each model module's
//! registry entry ([`entry`]): the descriptor `KERNELS` and, for a model
//! whose `mass_matrix`, `forcing`, `qdot` and `udot` have the uniform Kane
//! form, the f64 adapter `evaluate` and the generic `rhs_slices`.

use crate::emit::{binding, doc_attrs, format_file, inner_doc, KernelSpec, Shape};
use crate::files::{GeneratedFile, Layout};
use crate::lowered::LoweredModel;
use crate::model::Model;
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

/// The kernels the registry adapter calls, in the order of the fields of
/// `registry::Evaluation` (every Kane model has them).
pub const REGISTRY_KERNELS: [&str; 4] = ["mass_matrix", "forcing", "qdot", "udot"];

/// The documentation of each field of `registry::Evaluation`, in the
/// order of [`REGISTRY_KERNELS`].
const KERNEL_DOCS: [&str; 4] = [
    "Mass matrix M, row-major: `n_u × n_u`.",
    "Forcing f of M u̇ = f: `n_u`.",
    "q̇: `n_q`.",
    "u̇ = M⁻¹ f: `n_u`.",
];

/// The array arguments of `registry::Arguments`, in order; besides them the
/// kernels may take the scalar `t`.
pub const REGISTRY_ARRAYS: [&str; 5] = ["q", "u", "params", "specified", "inputs"];

/// The documentation of each of [`REGISTRY_ARRAYS`] in `registry::Arguments`.
const ARRAY_DOCS: [&str; 5] = [
    "Generalized coordinates.",
    "Generalized speeds.",
    "Runtime parameters.",
    "Specified functions of time (value, rate, acceleration).",
    "Inputs.",
];

/// Documented slice fields `pub <name>: <ty>`, one per name.
fn slice_fields<const N: usize>(
    names: [&str; N],
    docs: [&str; N],
    ty: TokenStream,
) -> Vec<TokenStream> {
    names
        .iter()
        .zip(docs)
        .map(|(name, doc)| {
            let (name, doc) = (format_ident!("{name}"), doc_attrs(doc));
            quote!(#(#doc)* pub #name: #ty)
        })
        .collect()
}

/// The registry's view of a model's kernels.
struct Uniform<'a> {
    /// `REGISTRY_KERNELS`, in order.
    kernels: Vec<&'a KernelSpec>,
    /// Length of each of `REGISTRY_ARRAYS` where some kernel takes it.
    lengths: [Option<usize>; 5],
    /// Coordinates (length of `qdot`) and speeds (length of `udot`).
    n_q: usize,
    n_u: usize,
}

/// The model's registry kernels if they have the uniform form: present;
/// arguments among `t` (scalar) and `REGISTRY_ARRAYS` (arrays, the same
/// length in every kernel); `mass_matrix` n×n, `forcing` and `udot` of n,
/// `qdot` a vector, `q` and `u` (where taken) as long as `qdot` and `udot`.
/// Otherwise the names of the kernels that are absent or not of that form.
fn uniform(model: &Model) -> Result<Uniform<'_>, Vec<&'static str>> {
    let mut lacks = Vec::new();
    let mut lengths: [Option<usize>; 5] = [None; 5];
    let mut kernels = Vec::new();
    for name in REGISTRY_KERNELS {
        let Some(spec) = model.kernels.iter().find(|k| k.name == name) else {
            lacks.push(name);
            continue;
        };
        let mut ok = true;
        for a in &spec.args {
            if a.name == "t" {
                ok &= a.scalar;
                continue;
            }
            match REGISTRY_ARRAYS.iter().position(|n| *n == a.name) {
                Some(i) if !a.scalar => match lengths[i] {
                    None => lengths[i] = Some(a.symbols.len()),
                    Some(n) => ok &= n == a.symbols.len(),
                },
                _ => ok = false,
            }
        }
        if ok {
            kernels.push(spec);
        } else {
            lacks.push(name);
        }
    }
    if !lacks.is_empty() {
        return Err(lacks);
    }
    let vector = |k: &KernelSpec| match k.shape {
        Shape::Vector(n) => Some(n),
        _ => None,
    };
    let (Some(n_q), Some(n_u)) = (vector(kernels[2]), vector(kernels[3])) else {
        return Err(vec!["qdot", "udot"]);
    };
    let checks = [
        kernels[0].shape == Shape::Matrix(n_u, n_u),
        kernels[1].shape == Shape::Vector(n_u),
        lengths[0].unwrap_or(n_q) == n_q,
        lengths[1].unwrap_or(n_u) == n_u,
    ];
    let bad: Vec<&'static str> = REGISTRY_KERNELS
        .iter()
        .zip(checks)
        .filter(|(_, ok)| !ok)
        .map(|(n, _)| *n)
        .collect();
    if !bad.is_empty() {
        return Err(bad);
    }
    Ok(Uniform {
        kernels,
        lengths,
        n_q,
        n_u,
    })
}

/// A model's registry entry: the descriptor `pub const KERNELS:
/// crate::registry::ModelKernels` and, for a model with uniform Kane
/// kernels, the adapter `pub fn evaluate` it points to. The adapter turns
/// the argument slices into the kernels' arrays with `try_into` and checks
/// every output slice's length before computing anything, returning
/// `KernelError::Length` rather than panicking; the call of each kernel is
/// built from its `KernelSpec` (its arguments in its order, `?` where it is
/// fallible, matrices flattened row-major). Nothing is written on error.
pub fn entry(lowered: &LoweredModel<'_>) -> (TokenStream, Vec<syn::ItemFn>) {
    let model = lowered.model;
    let name = &model.name;
    let hash = &model.declaration_hash;
    let u = match uniform(model) {
        Ok(u) => u,
        Err(lacks) => {
            let doc = format!(
                " Registry descriptor: this model lacks the uniform kernels {} (no `evaluate`).",
                lacks.join(", ")
            );
            let tokens = quote! {
                #[doc = #doc]
                pub const KERNELS: crate::registry::ModelKernels = crate::registry::ModelKernels {
                    name: #name,
                    declaration_hash: #hash,
                    n_q: 0,
                    n_u: 0,
                    n_params: 0,
                    n_specified: 0,
                    n_inputs: 0,
                    evaluate: None,
                    rhs_f64: None,
                    rhs_f32: None,
                    lacks: &[#(#lacks),*],
                };
            };
            return (tokens, Vec::new());
        }
    };
    let mut stmts = Vec::new();
    for (arg, len) in REGISTRY_ARRAYS.iter().zip(u.lengths) {
        if let Some(n) = len {
            let id = format_ident!("{}", arg);
            let n = proc_macro2::Literal::usize_unsuffixed(n);
            stmts.push(quote!(let #id: &[f64; #n] = fixed(#arg, args.#id)?;));
        }
    }
    let mut computes = Vec::new();
    let mut stores = Vec::new();
    for spec in &u.kernels {
        let kernel = format_ident!("{}", spec.name);
        let out = format_ident!("{}_out", spec.name);
        let value = format_ident!("{}_value", spec.name);
        let field = &spec.name;
        let n = proc_macro2::Literal::usize_unsuffixed(spec.shape.len());
        stmts.push(quote!(let #out: &mut [f64; #n] = fixed_mut(#field, out.#kernel)?;));
        let call_args = spec.args.iter().map(|a| {
            let id = format_ident!("{}", a.name);
            if a.scalar {
                quote!(args.#id)
            } else {
                quote!(#id)
            }
        });
        let fallible = if !spec.fallible() {
            quote!()
        } else {
            quote!(?)
        };
        computes.push(quote!(let #value = #kernel(#(#call_args),*)#fallible;));
        stores.push(match spec.shape {
            Shape::Matrix(..) => quote! {
                for (o, v) in #out.iter_mut().zip(#value.iter().flatten()) {
                    *o = *v;
                }
            },
            _ => quote!(*#out = #value;),
        });
    }
    let fn_doc = format!(
        "The registry adapter (f64): evaluates {} at `args` into `out`, whose\n\
         slices must have the lengths of [`KERNELS`]; `Err(KernelError::Length)`\n\
         for a slice of another length, the kernels' own errors otherwise.\n\
         Nothing is written unless every kernel succeeds.",
        crate::print::code_list(REGISTRY_KERNELS)
    );
    let fn_doc = doc_attrs(&fn_doc);
    let item: syn::ItemFn = syn::parse_quote! {
        #(#fn_doc)*
        pub fn evaluate(
            args: &crate::registry::Arguments<'_>,
            out: &mut crate::registry::Evaluation<'_>,
        ) -> Result<(), crate::real::KernelError> {
            use crate::registry::{fixed, fixed_mut};
            #(#stmts)*
            #(#computes)*
            #(#stores)*
            Ok(())
        }
    };
    let [n_params, n_specified, n_inputs] = [u.lengths[2], u.lengths[3], u.lengths[4]]
        .map(|n| proc_macro2::Literal::usize_unsuffixed(n.unwrap_or(0)));
    let (n_q, n_u) = (
        proc_macro2::Literal::usize_unsuffixed(u.n_q),
        proc_macro2::Literal::usize_unsuffixed(u.n_u),
    );
    let tokens = quote! {
        /// Registry descriptor: lengths of the adapter's slices, and the adapter.
        pub const KERNELS: crate::registry::ModelKernels = crate::registry::ModelKernels {
            name: #name,
            declaration_hash: #hash,
            n_q: #n_q,
            n_u: #n_u,
            n_params: #n_params,
            n_specified: #n_specified,
            n_inputs: #n_inputs,
            evaluate: Some(evaluate),
            rhs_f64: Some(rhs_slices::<f64>),
            rhs_f32: Some(rhs_slices::<f32>),
            lacks: &[],
        };
    };
    (tokens, vec![item, rhs_slices(&u)])
}

/// The generic slice form of the first-order right-hand side of a model
/// with uniform kernels: `x = [q; u]`, `ẋ = [q̇; u̇]`, every slice's length
/// checked (`KernelError::Length`) before anything is computed, `xdot`
/// written only on success. The registry holds it in f64 and f32, so that
/// tools (and the firmware loops) can integrate every model alike.
fn rhs_slices(u: &Uniform<'_>) -> syn::ItemFn {
    let n_x = u.n_q + u.n_u;
    let takes = |i: usize| u.lengths[i].is_some();
    let takes_t = u
        .kernels
        .iter()
        .any(|k| k.args.iter().any(|a| a.name == "t"));
    let xs: Vec<TokenStream> = (0..n_x)
        .map(|i| binding(format!("x{i}"), if i < u.n_q { takes(0) } else { takes(1) }))
        .collect();
    let n_x_lit = Literal::usize_unsuffixed(n_x);
    let mut stmts = vec![quote!(let [#(#xs),*] = *fixed::<T, #n_x_lit>("x", x)?;)];
    if takes(0) {
        let qs = (0..u.n_q).map(|i| format_ident!("x{}", i));
        stmts.push(quote!(let q = [#(#qs),*];));
    }
    if takes(1) {
        let us = (u.n_q..n_x).map(|i| format_ident!("x{}", i));
        stmts.push(quote!(let u = [#(#us),*];));
    }
    let mut params = vec![
        if takes_t { quote!(t: T) } else { quote!(_t: T) },
        quote!(x: &[T]),
    ];
    for (i, name) in REGISTRY_ARRAYS.iter().enumerate().skip(2) {
        let id = format_ident!("{}", name);
        if let Some(n) = u.lengths[i] {
            let n = Literal::usize_unsuffixed(n);
            params.push(quote!(#id: &[T]));
            stmts.push(quote!(let #id: &[T; #n] = fixed(#name, #id)?;));
        } else {
            let id = format_ident!("_{}", name);
            params.push(quote!(#id: &[T]));
        }
    }
    stmts.push(quote!(let xdot: &mut [T; #n_x_lit] = fixed_mut("xdot", xdot)?;));
    let mut values = Vec::new();
    for spec in [u.kernels[2], u.kernels[3]] {
        let kernel = format_ident!("{}", spec.name);
        let value = format_ident!("{}_value", spec.name);
        let call_args = spec.args.iter().map(|a| {
            let id = format_ident!("{}", a.name);
            match a.name.as_str() {
                "q" | "u" => quote!(&#id),
                _ => quote!(#id),
            }
        });
        let fallible = if !spec.fallible() {
            quote!()
        } else {
            quote!(?)
        };
        stmts.push(quote!(let #value = #kernel(#(#call_args),*)#fallible;));
        values.push(value);
    }
    let (qd, ud) = (&values[0], &values[1]);
    syn::parse_quote! {
        /// The first-order right-hand side over slices, in any precision:
        /// `x = [q; u]` (manifest order), `xdot = [q̇; u̇]`; every slice's
        /// length is checked (`Err(KernelError::Length)`) before anything is
        /// computed, and `xdot` is written only on success.
        pub fn rhs_slices<T: Real>(
            #(#params,)*
            xdot: &mut [T],
        ) -> Result<(), crate::real::KernelError> {
            use crate::registry::{fixed, fixed_mut};
            #(#stmts)*
            for (o, v) in xdot.iter_mut().zip(#qd.iter().chain(#ud.iter())) {
                *o = *v;
            }
            Ok(())
        }
    }
}

/// The slice-based entry point of the kernels crate: `Arguments`,
/// `Evaluation`, `ModelKernels`, the length-checking conversions the
/// adapters use, and `MODELS`, every model's descriptor in registry order.
/// It needs only the models' names (each module defines its own
/// `KERNELS`), so partial generation writes it too.
pub fn file(layout: &Layout, models: &[String]) -> GeneratedFile {
    let entries = models.iter().map(|m| {
        let m = format_ident!("{}", m);
        quote!(crate::#m::KERNELS)
    });
    let doc = inner_doc(&format!(
        "A uniform, slice-based entry point to every model's Kane kernels\n\
         (`mass_matrix`, `forcing`, `qdot`, `udot`), in f64, for tools such as\n\
         `kanegen eval`: no heap, no panics; outputs go into slices the caller\n\
         provides. Orderings are the models' manifests\n\
         (`{}`). Flight code should call the\n\
         typed kernels of each model module instead.",
        layout.manifest("<model>")
    ));
    let arguments = slice_fields(REGISTRY_ARRAYS, ARRAY_DOCS, quote!(&'a [f64]));
    let results = slice_fields(REGISTRY_KERNELS, KERNEL_DOCS, quote!(&'a mut [f64]));
    let tokens = quote! {
        #doc
        use crate::real::KernelError;

        /// The inputs of one evaluation, each slice in its manifest order.
        #[derive(Clone, Copy, Debug)]
        pub struct Arguments<'a> {
            /// Time.
            pub t: f64,
            #(#arguments,)*
        }

        /// Where an evaluation writes its results.
        #[derive(Debug)]
        pub struct Evaluation<'a> {
            #(#results,)*
        }

        /// A model's adapter: checks every slice's length, evaluates, writes.
        pub type Evaluate = fn(&Arguments<'_>, &mut Evaluation<'_>) -> Result<(), KernelError>;

        /// A model's first-order right-hand side over slices in one precision:
        /// `(t, x, params, specified, inputs, xdot)` with `x = [q; u]` and
        /// `xdot = [q̇; u̇]` (manifest order); lengths checked, `xdot` written
        /// only on success.
        pub type Rhs<T> = fn(T, &[T], &[T], &[T], &[T], &mut [T]) -> Result<(), KernelError>;

        /// One model's kernels behind the slice interface.
        #[derive(Clone, Copy)]
        pub struct ModelKernels {
            /// Module name of the model.
            pub name: &'static str,
            /// Fingerprint of its declaration (as in its manifest).
            pub declaration_hash: &'static str,
            /// Coordinates: length of `q` and `qdot`.
            pub n_q: usize,
            /// Speeds: length of `u`, `forcing`, `udot`; M is `n_u × n_u`.
            pub n_u: usize,
            /// Length of `params` (0 if no kernel takes it).
            pub n_params: usize,
            /// Length of `specified` (0 if no kernel takes it).
            pub n_specified: usize,
            /// Length of `inputs` (0 if no kernel takes it).
            pub n_inputs: usize,
            /// The adapter; `None` if the model lacks uniform kernels.
            pub evaluate: Option<Evaluate>,
            /// The right-hand side over slices in f64; `None` likewise.
            pub rhs_f64: Option<Rhs<f64>>,
            /// The right-hand side over slices in f32; `None` likewise.
            pub rhs_f32: Option<Rhs<f32>>,
            /// The kernels it lacks (absent, or not of the uniform form).
            pub lacks: &'static [&'static str],
        }

        /// Every model, in registry order.
        pub const MODELS: &[ModelKernels] = &[#(#entries),*];

        /// The model of that name.
        pub fn find(name: &str) -> Option<&'static ModelKernels> {
            MODELS.iter().find(|m| m.name == name)
        }

        /// `s` as an array of `N`, or `KernelError::Length`.
        pub fn fixed<'a, T, const N: usize>(
            argument: &'static str,
            s: &'a [T],
        ) -> Result<&'a [T; N], KernelError> {
            s.try_into().map_err(|_| KernelError::Length {
                argument,
                expected: N,
                got: s.len(),
            })
        }

        /// `s` as a mutable array of `N`, or `KernelError::Length`.
        pub fn fixed_mut<'a, T, const N: usize>(
            argument: &'static str,
            s: &'a mut [T],
        ) -> Result<&'a mut [T; N], KernelError> {
            let got = s.len();
            s.try_into().map_err(|_| KernelError::Length {
                argument,
                expected: N,
                got,
            })
        }
    };
    GeneratedFile {
        path: layout.path("src/registry.rs"),
        contents: format_file(&layout.crate_header(), tokens, vec![]),
    }
}
