//! The C ABI of the kernels crate (feature `c-abi` of `kanegen-kernels`):
//! for every kernel of every model, `extern "C"` entry points in f64 and
//! f32, and the C header declaring them, generated with the kernels and
//! fresh-checked like them.
//!
//! Files:
//! - `generated/src/c_abi.rs` (from the model names only, like the
//!   registry): status codes, the pointer checks, the `Entry` table type,
//!   `MODELS`, and one submodule per model;
//! - `generated/src/c_abi/<model>.rs`: the entry points
//!   `kanegen_<model>_<kernel>_<f64|f32>` and the model's `ENTRIES`;
//! - `generated/include/kanegen.h` (umbrella), `generated/include/kanegen/common.h`
//!   (status codes) and `generated/include/kanegen/<model>.h` (index
//!   constants of every group, the prototypes).
//!
//! An entry point takes the kernel's arguments in order (a scalar as a
//! value, an array as a pointer to its first element) and a pointer to the
//! output (row-major for matrices); it returns 0 on success, −1 if a
//! pointer to a non-empty array is null or misaligned, 1 + i if pivot i
//! of the mass matrix is not positive (relative to its diagonal entry), and
//! −100 − i if singular-configuration guard i fails. The output is written only on
//! success, after every input has been read, so it may alias an input.
//! Raw pointers need `unsafe`: it is confined to the generated `c_abi`
//! module (`#![allow(unsafe_code)]` there, `deny` elsewhere; the crate
//! forbids it when the feature is off).

use crate::emit::{doc_attrs, format_file, inner_doc, rust_name, Shape};
use crate::files::{GeneratedFile, Layout};
use crate::lowered::{Arg, LoweredModel, Signature};
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

/// The two precisions: (Rust type, C type, suffix).
const PRECISIONS: [(&str, &str); 2] = [("f64", "double"), ("f32", "float")];

/// The C symbol of a kernel in a precision.
pub fn symbol(model: &str, kernel: &str, precision: &str) -> String {
    format!("kanegen_{model}_{kernel}_{precision}")
}

fn out_name(k: &Signature) -> &'static str {
    if k.args.iter().any(|a| a.name == "out") {
        "out_values"
    } else {
        "out"
    }
}

fn result_type(shape: Shape, t: &proc_macro2::Ident) -> TokenStream {
    match shape {
        Shape::Scalar => quote!(#t),
        Shape::Vector(n) => {
            let n = Literal::usize_unsuffixed(n);
            quote!([#t; #n])
        }
        Shape::Matrix(r, c) => {
            let (r, c) = (Literal::usize_unsuffixed(r), Literal::usize_unsuffixed(c));
            quote!([[#t; #c]; #r])
        }
    }
}

fn shape_text(shape: Shape) -> String {
    match shape {
        Shape::Scalar => "1 value".into(),
        Shape::Vector(n) => format!("{n} values"),
        Shape::Matrix(r, c) => format!("{} values, {r}×{c} row-major", r * c),
    }
}

/// `src/c_abi/<model>.rs`: the entry points and `ENTRIES`.
pub fn model_rs(layout: &Layout, lowered: &LoweredModel<'_>) -> GeneratedFile {
    let (model, title) = (lowered.model.name.as_str(), lowered.model.title.as_str());
    let header = layout.model_header(&lowered.model.source, model);
    let module = format_ident!("{}", model);
    let mut items: Vec<syn::ItemFn> = Vec::new();
    let mut entries = Vec::new();
    for k in lowered.signatures() {
        let kernel = format_ident!("{}", k.name);
        let out = format_ident!("{}", out_name(k));
        let mut calls = Vec::new();
        for (prec, _) in PRECISIONS {
            let t = format_ident!("{}", prec);
            let sym = symbol(model, &k.name, prec);
            let f = format_ident!("{}", sym);
            let params = k.args.iter().map(|a| {
                let id = format_ident!("{}", a.name);
                if a.scalar {
                    quote!(#id: #t)
                } else {
                    quote!(#id: *const #t)
                }
            });
            let arrays: Vec<&Arg> = k.args.iter().filter(|a| !a.scalar).collect();
            let checks = if arrays.is_empty() {
                quote!()
            } else {
                let pats = arrays.iter().map(|a| {
                    let id = format_ident!("{}", a.name);
                    quote!(Some(#id))
                });
                let vals = arrays.iter().map(|a| {
                    let id = format_ident!("{}", a.name);
                    let n = Literal::usize_unsuffixed(a.len);
                    quote!(super::input::<#t, #n>(#id))
                });
                quote! {
                    // SAFETY: null and misaligned pointers are refused; the
                    // caller guarantees that the others point to arrays of
                    // the prototype's lengths.
                    let (#(#pats,)*) = (#(unsafe { #vals },)*) else {
                        return super::KANEGEN_ERR_POINTER;
                    };
                }
            };
            let call_args = k.args.iter().map(|a| {
                let id = format_ident!("{}", a.name);
                quote!(#id)
            });
            let rt = result_type(k.shape, &t);
            let value = if k.fallible {
                quote! {
                    let value: #rt = match crate::#module::#kernel(#(#call_args),*) {
                        Ok(v) => v,
                        Err(e) => return super::status(e),
                    };
                }
            } else {
                quote!(let value: #rt = crate::#module::#kernel(#(#call_args),*);)
            };
            let n_out = Literal::usize_unsuffixed(k.shape.len());
            let first = k.doc.lines().next().unwrap_or("").trim().to_string();
            let doc = format!(
                "{first}\n\nC entry point of [`crate::{model}::{}`] in {prec}: the arguments in its order,\n\
                 arrays as pointers to their first value; `{}`: {}.\n\
                 Returns `KANEGEN_OK` (0), `KANEGEN_ERR_POINTER` (−1: a pointer to a non-empty\n\
                 array is null or misaligned), `KANEGEN_ERR_PIVOT + i` (pivot `i` of the mass\n\
                 matrix is not positive) or `KANEGEN_ERR_SINGULAR - i` (singular-configuration\n\
                 guard `i` failed); the output is written only on success, after every\n\
                 input has been read (it may alias an input).\n\n\
                 # Safety\n\n\
                 Every non-null pointer must point to as many values as its array has (see\n\
                 `{}`), readable (inputs) or writable (`{}`).",
                k.name,
                out_name(k),
                shape_text(k.shape),
                layout.header_h(model),
                out_name(k),
            );
            let doc = doc_attrs(&doc);
            let item: syn::ItemFn = syn::parse_quote! {
                #(#doc)*
                #[no_mangle]
                #[inline(never)]
                pub unsafe extern "C" fn #f(#(#params,)* #out: *mut #t) -> i32 {
                    #checks
                    if !super::writable(#out, #n_out) {
                        return super::KANEGEN_ERR_POINTER;
                    }
                    #value
                    // SAFETY: `out` is non-null and aligned (checked above) and,
                    // by the caller's contract, has room for the result; no
                    // input is borrowed any more.
                    unsafe { super::store(#out, value) };
                    super::KANEGEN_OK
                }
            };
            items.push(item);
            // the slice adapter of the entry table
            let adapter = format_ident!("call_{}_{}", k.name, prec);
            let scalars = k.args.iter().filter(|a| a.scalar).map(|a| {
                let id = format_ident!("{}", a.name);
                quote!(#id)
            });
            let arrays_pat = k.args.iter().filter(|a| !a.scalar).map(|a| {
                let id = format_ident!("{}", a.name);
                quote!(#id)
            });
            let all_args = k.args.iter().map(|a| {
                let id = format_ident!("{}", a.name);
                quote!(#id)
            });
            let adapter_item: syn::ItemFn = syn::parse_quote! {
                /// The entry table's adapter: scalars and array pointers as slices.
                unsafe fn #adapter(scalars: &[#t], arrays: &[*const #t], out: *mut #t) -> i32 {
                    let (&[#(#scalars),*], &[#(#arrays_pat),*]) = (scalars, arrays) else {
                        return super::KANEGEN_ERR_LENGTH;
                    };
                    // SAFETY: the caller's contract is the entry point's.
                    unsafe { #f(#(#all_args,)* out) }
                }
            };
            items.push(adapter_item);
            calls.push(adapter);
        }
        let name = &k.name;
        let (s64, s32) = (symbol(model, &k.name, "f64"), symbol(model, &k.name, "f32"));
        let args = k.args.iter().map(|a| {
            let n = &a.name;
            let len = Literal::usize_unsuffixed(a.len);
            let scalar = a.scalar;
            quote!(super::Arg { name: #n, len: #len, scalar: #scalar })
        });
        let out_len = Literal::usize_unsuffixed(k.shape.len());
        let fallible = k.fallible;
        let (c64, c32) = (&calls[0], &calls[1]);
        entries.push(quote! {
            super::Entry {
                model: #model,
                kernel: #name,
                symbol_f64: #s64,
                symbol_f32: #s32,
                args: &[#(#args),*],
                out_len: #out_len,
                fallible: #fallible,
                f64: #c64,
                f32: #c32,
            }
        });
    }
    let doc = inner_doc(&format!(
        "C entry points of model `{model}` ({title}), f64 and f32.\n\n\
         Prototypes: `{}`; orderings: the constants of\n\
         [`crate::{model}`] and `{}`.",
        layout.header_h(model),
        layout.manifest(model),
    ));
    let tokens = quote! {
        #doc
        #![allow(non_snake_case, clippy::too_many_arguments)]
        /// Every kernel of the model behind the entry table's uniform adapters.
        pub const ENTRIES: &[super::Entry] = &[#(#entries),*];
    };
    GeneratedFile {
        path: layout.c_abi_rs(model),
        contents: format_file(&header, tokens, items),
    }
}

/// `src/c_abi.rs`: the shared part, from the model names only.
pub fn root_rs(layout: &Layout, models: &[String]) -> GeneratedFile {
    let mods = models.iter().map(|m| {
        let id = format_ident!("{}", m);
        quote!(#[rustfmt::skip] pub mod #id;)
    });
    let table = models.iter().map(|m| {
        let id = format_ident!("{}", m);
        quote!((#m, #id::ENTRIES))
    });
    let doc = inner_doc(&format!(
        "The C ABI (feature `c-abi`): `extern \"C\"` entry points\n\
         `kanegen_<model>_<kernel>_<f64|f32>` for every kernel of every model, declared in\n\
         `{}`, and [`MODELS`], every entry point behind a uniform\n\
         adapter (for tools and tests that iterate over the kernels).\n\n\
         This module is the only place of the crate with `unsafe` code: raw pointers\n\
         from C are checked for null and alignment, read into the kernels' arrays, and\n\
         the result is written once the kernel has succeeded.",
        layout.path("include/kanegen.h")
    ));
    let tokens = quote! {
        #doc
        #![allow(unsafe_code)]
        use crate::real::KernelError;

        /// Success.
        pub const KANEGEN_OK: i32 = 0;
        /// A pointer to a non-empty array is null or misaligned; nothing was written.
        pub const KANEGEN_ERR_POINTER: i32 = -1;
        /// The adapters of [`Entry`] only: the wrong number of scalars or arrays.
        pub const KANEGEN_ERR_LENGTH: i32 = -2;
        /// `KANEGEN_ERR_PIVOT + i`: pivot `i` of the mass matrix's LDLᵀ is not
        /// positive (the mass matrix is not positive definite); nothing was written.
        pub const KANEGEN_ERR_PIVOT: i32 = 1;
        /// `KANEGEN_ERR_SINGULAR - i`: singular-configuration guard `i` failed (a
        /// denominator of the kinematic equations or of the constraint solve is
        /// within √ε of zero, `KernelError::SingularConfiguration`); nothing was written.
        pub const KANEGEN_ERR_SINGULAR: i32 = -100;

        /// The status code of a kernel error.
        pub fn status(e: KernelError) -> i32 {
            match e {
                KernelError::NonPositivePivot { index } => i32::try_from(index)
                    .map_or(i32::MAX, |i| i.saturating_add(KANEGEN_ERR_PIVOT)),
                KernelError::SingularConfiguration { index } => i32::try_from(index)
                    .map_or(i32::MIN, |i| KANEGEN_ERR_SINGULAR.saturating_sub(i)),
                KernelError::Length { .. } => KANEGEN_ERR_LENGTH,
            }
        }

        /// `p` as a reference to its `N` values; `None` if it is null or
        /// misaligned (any pointer will do for `N = 0`).
        ///
        /// # Safety
        ///
        /// A non-null, aligned `p` must point to `N` initialised values that
        /// are not written while the reference lives.
        pub(crate) unsafe fn input<'a, T, const N: usize>(p: *const T) -> Option<&'a [T; N]> {
            if N == 0 {
                // SAFETY: a dangling, aligned pointer is a valid reference to zero values.
                return Some(unsafe { &*core::ptr::NonNull::<[T; N]>::dangling().as_ptr() });
            }
            if p.is_null() || !p.is_aligned() {
                return None;
            }
            // SAFETY: the caller's contract.
            Some(unsafe { &*p.cast::<[T; N]>() })
        }

        /// Whether `p` can receive `len` values: non-null and aligned (any
        /// pointer for `len = 0`).
        pub(crate) fn writable<T>(p: *mut T, len: usize) -> bool {
            len == 0 || (!p.is_null() && p.is_aligned())
        }

        /// Writes `value` (an array of `T`, or of arrays of `T`) at `p`.
        ///
        /// # Safety
        ///
        /// `p` must be [`writable`] and have room for `value`.
        pub(crate) unsafe fn store<T, A>(p: *mut T, value: A) {
            if core::mem::size_of::<A>() != 0 {
                // SAFETY: the caller's contract; `A` has `T`'s alignment.
                unsafe { p.cast::<A>().write(value) }
            }
        }

        /// One argument of a kernel.
        #[derive(Clone, Copy, Debug)]
        pub struct Arg {
            /// Its name (`t`, `q`, `u`, `params`, …; the manifest's group).
            pub name: &'static str,
            /// Number of values (1 for a scalar).
            pub len: usize,
            /// Passed by value (else as a pointer).
            pub scalar: bool,
        }

        /// An entry point behind a uniform signature: the scalar arguments in
        /// order, the array arguments' pointers in order, the output.
        ///
        /// # Safety
        ///
        /// As the entry point's: each pointer valid for its [`Arg::len`] values,
        /// `out` for [`Entry::out_len`].
        pub type Call<T> = unsafe fn(scalars: &[T], arrays: &[*const T], out: *mut T) -> i32;

        /// One kernel's C entry points.
        #[derive(Clone, Copy)]
        pub struct Entry {
            /// The model.
            pub model: &'static str,
            /// The kernel.
            pub kernel: &'static str,
            /// Its f64 entry point's symbol.
            pub symbol_f64: &'static str,
            /// Its f32 entry point's symbol.
            pub symbol_f32: &'static str,
            /// Its arguments, in order.
            pub args: &'static [Arg],
            /// Number of output values.
            pub out_len: usize,
            /// Whether it can fail (mass-matrix pivots).
            pub fallible: bool,
            /// The f64 entry point behind the uniform signature.
            pub f64: Call<f64>,
            /// The f32 entry point behind the uniform signature.
            pub f32: Call<f32>,
        }

        /// Every model's entries, in registry order.
        pub const MODELS: &[(&str, &[Entry])] = &[#(#table),*];

        #(#mods)*
    };
    GeneratedFile {
        path: layout.path("src/c_abi.rs"),
        contents: format_file(&layout.crate_header(), tokens, vec![]),
    }
}

/// Text safe inside a C block comment.
fn c_comment(s: &str) -> String {
    s.replace("*/", "* /").replace("/*", "/ *")
}

/// `include/kanegen/common.h`: the status codes.
pub fn common_h(layout: &Layout) -> GeneratedFile {
    let mut text = c_header(&layout.support_header("C ABI support header"));
    text.push_str("#ifndef KANEGEN_COMMON_H\n#define KANEGEN_COMMON_H\n\n#include <stdint.h>\n\n\
/* Status codes of every kanegen_<model>_<kernel>_<f64|f32> entry point. */\n\
/* Success: the output has been written. */\n#define KANEGEN_OK 0\n\
/* A pointer to a non-empty array is null or misaligned; nothing was written. */\n#define KANEGEN_ERR_POINTER (-1)\n\
/* Not returned by the C entry points (Rust's uniform adapters only). */\n#define KANEGEN_ERR_LENGTH (-2)\n\
/* KANEGEN_ERR_PIVOT + i: pivot i of the mass matrix's LDL^T factorisation is\n   not positive (the mass matrix is not positive definite); nothing was written. */\n#define KANEGEN_ERR_PIVOT 1\n\
/* KANEGEN_ERR_SINGULAR - i: singular-configuration guard i failed (a denominator\n   of the kinematic equations or of the constraint solve is within sqrt(eps) of\n   zero); nothing was written. */\n#define KANEGEN_ERR_SINGULAR (-100)\n\n\
#endif /* KANEGEN_COMMON_H */\n");
    GeneratedFile {
        path: layout.path("include/kanegen/common.h"),
        contents: text,
    }
}

/// `include/kanegen.h`: every model's header.
pub fn umbrella_h(layout: &Layout, models: &[String]) -> GeneratedFile {
    let mut s = format!(
        "/* {} *\n\
         * The C ABI of the kanegen kernels (Rust crate {}, feature c-abi;\n\
         * {}). Every kernel of every\n\
         * model has two entry points, kanegen_<model>_<kernel>_f64 and _f32. */\n\
         #ifndef KANEGEN_H\n#define KANEGEN_H\n\n#include \"kanegen/common.h\"\n",
        c_comment(&layout.crate_header()).replace('\n', "\n * ") + "\n",
        layout.crate_name,
        layout.link,
    );
    for m in models {
        s.push_str(&format!("#include \"kanegen/{m}.h\"\n"));
    }
    s.push_str("\n#endif /* KANEGEN_H */\n");
    GeneratedFile {
        path: layout.path("include/kanegen.h"),
        contents: s,
    }
}

/// The C names of a group's members (the Rust constants' names).
fn member_names(g: &crate::model::Group) -> Vec<String> {
    let mut used = std::collections::HashSet::new();
    g.members
        .iter()
        .map(|s| {
            let mut n = rust_name(&s.name).to_uppercase();
            while !used.insert(n.clone()) {
                n.push('_');
            }
            n
        })
        .collect()
}

fn c_float(x: f64) -> String {
    let s = format!("{x:?}");
    if s.contains(['.', 'e', 'E']) || !x.is_finite() {
        s
    } else {
        format!("{s}.0")
    }
}

/// A C block comment of a header's lines.
fn c_header(header: &str) -> String {
    format!("/* {} */\n", c_comment(header).replace('\n', "\n * "))
}

/// `include/kanegen/<model>.h`: the group constants and prototypes.
pub fn model_h(layout: &Layout, lowered: &LoweredModel<'_>) -> GeneratedFile {
    let m = lowered.model;
    let (model, title, groups) = (m.name.as_str(), m.title.as_str(), &m.groups);
    let upper = model.to_uppercase();
    let mut s = c_header(&layout.model_header(&m.source, model));
    s.push_str(&format!(
        "/* {} */\n#ifndef KANEGEN_{upper}_H\n#define KANEGEN_{upper}_H\n\n#include \"common.h\"\n\n\
         #ifdef __cplusplus\nextern \"C\" {{\n#endif\n\n",
        c_comment(title)
    ));
    for g in groups {
        let gu = rust_name(&g.name).to_uppercase();
        let valued = !g.members.is_empty() && g.members.iter().all(|m| m.value.is_some());
        s.push_str(&format!(
            "/* {}: {}{} */\n",
            c_comment(&g.name),
            c_comment(&g.description),
            if valued {
                " (values baked into the kernels)"
            } else {
                " (indices)"
            }
        ));
        s.push_str(&format!(
            "#define KANEGEN_{upper}_{gu}_LEN {}\n",
            g.members.len()
        ));
        for (i, (m, n)) in g.members.iter().zip(member_names(g)).enumerate() {
            let unit = m
                .unit
                .as_ref()
                .map(|u| format!(" [{}]", c_comment(u)))
                .unwrap_or_default();
            let value = match (valued, m.value) {
                (true, Some(v)) => c_float(v),
                _ => i.to_string(),
            };
            s.push_str(&format!(
                "#define KANEGEN_{upper}_{gu}_{n} {value} /* {}{unit} */\n",
                c_comment(&m.name)
            ));
        }
        s.push('\n');
    }
    for k in lowered.signatures() {
        let first = k.doc.lines().next().unwrap_or("").trim();
        s.push_str(&format!(
            "/* {}\n * {}: {}; returns KANEGEN_OK, KANEGEN_ERR_POINTER{}. */\n",
            c_comment(first),
            out_name(k),
            shape_text(k.shape),
            if k.fallible {
                ", KANEGEN_ERR_PIVOT + i or KANEGEN_ERR_SINGULAR - i"
            } else {
                ""
            }
        ));
        for (prec, cty) in PRECISIONS {
            let mut params: Vec<String> = k
                .args
                .iter()
                .map(|a| {
                    if a.scalar {
                        format!("{cty} {}", a.name)
                    } else if a.len == 0 {
                        format!("const {cty} *{} /* no values: may be NULL */", a.name)
                    } else {
                        format!("const {cty} {}[{}]", a.name, a.len)
                    }
                })
                .collect();
            let n = k.shape.len();
            params.push(if n == 0 {
                format!("{cty} *{} /* no values: may be NULL */", out_name(k))
            } else {
                format!("{cty} {}[{n}]", out_name(k))
            });
            s.push_str(&format!(
                "int32_t {}({});\n",
                symbol(model, &k.name, prec),
                params.join(", ")
            ));
        }
        s.push('\n');
    }
    s.push_str(&format!(
        "#ifdef __cplusplus\n}}\n#endif\n\n#endif /* KANEGEN_{upper}_H */\n"
    ));
    GeneratedFile {
        path: layout.header_h(model),
        contents: s,
    }
}
