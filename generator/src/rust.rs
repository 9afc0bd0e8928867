//! The Rust backend: every model's module (`src/<model>.rs`: its group
//! index constants, its kernels and composites as emitted at lowering, the
//! registry entry the orchestration hands over from [`crate::registry`]), the crate root `src/lib.rs` and the support module
//! `src/real.rs` (the `Real` trait and `KernelError`, [`crate::support`]), so
//! that everything under `src` is generator output.
//!
//! Output is a pure function of the models: no timestamps, no paths of the
//! machine, no hash-map iteration order.

use crate::emit::{doc_attrs, format_file, inner_doc};
use crate::files::{GeneratedFile, Layout};
use crate::lowered::LoweredModel;
use crate::model::{Group, Model};
use crate::support::REAL_RS;
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

/// A model's module: its group constants, its kernels and composites, and
/// its registry entry (`descriptor` and `adapters`, from the registry
/// backend's `entry`).
pub fn model_module(
    layout: &Layout,
    lowered: &LoweredModel<'_>,
    (descriptor, adapters): (TokenStream, Vec<syn::ItemFn>),
) -> GeneratedFile {
    let model = lowered.model;
    let mut items: Vec<syn::ItemFn> = lowered.kernels.iter().map(|k| k.item.clone()).collect();
    items.extend(lowered.composites.iter().map(|c| c.item.clone()));
    items.extend(adapters);
    let consts = group_constants(&model.groups);
    let mut module_doc = format!(
        "{}\n\nGenerated from `{}`; kernels are generic over [`Real`] (f32 and f64).\n",
        model.title, model.source
    );
    module_doc.push_str(&format!(
        "\nInput and output orderings are the constants below and `{}`.",
        layout.manifest(&model.name)
    ));
    let doc = inner_doc(&module_doc);
    let tokens = quote! {
        #doc
        #![allow(non_snake_case)]
        use crate::real::Real;
        #consts
        #descriptor
    };
    model_file(layout, model, layout.module_rs(&model.name), tokens, items)
}

/// One of a model's Rust files, at `path`: the model's header, then the
/// prelude tokens and the functions, formatted ([`format_file`]).
pub fn model_file(
    layout: &Layout,
    model: &Model,
    path: String,
    prelude: TokenStream,
    items: Vec<syn::ItemFn>,
) -> GeneratedFile {
    GeneratedFile {
        path,
        contents: format_file(
            &layout.model_header(&model.source, &model.name),
            prelude,
            items,
        ),
    }
}

/// `pub mod <group> { pub const NAME: usize = i; … pub const LEN: usize = n; }`
fn group_constants(groups: &[Group]) -> TokenStream {
    let mods = groups.iter().map(|g| {
        let m = format_ident!("{}", g.name);
        let valued = g.members.iter().all(|s| s.value.is_some()) && !g.members.is_empty();
        let doc = doc_attrs(&if valued {
            format!("{}.", g.description)
        } else {
            format!("{} (indices into the `{}` array).", g.description, g.name)
        });
        let mut used = std::collections::HashSet::new();
        let consts = g.members.iter().enumerate().map(|(i, s)| {
            let mut n = crate::emit::rust_name(&s.name).to_uppercase();
            while !used.insert(n.clone()) {
                n.push('_');
            }
            let id = format_ident!("{}", n);
            let d = match &s.unit {
                Some(u) => format!(" `{}` [{}]", s.name, u),
                None => format!(" `{}`", s.name),
            };
            if let (true, Some(v)) = (valued, s.value) {
                let v = proc_macro2::Literal::f64_suffixed(v);
                return quote!(#[doc = #d] pub const #id: f64 = #v;);
            }
            let i = proc_macro2::Literal::usize_unsuffixed(i);
            quote!(#[doc = #d] pub const #id: usize = #i;)
        });
        let n = proc_macro2::Literal::usize_unsuffixed(g.members.len());
        quote! {
            #(#doc)*
            pub mod #m {
                #(#consts)*
                /// Number of entries.
                pub const LEN: usize = #n;
            }
        }
    });
    quote!(#(#mods)*)
}

/// The crate root listing every model module (`(name, title)`, in order).
pub fn lib_rs(layout: &Layout, models: &[(String, String)]) -> GeneratedFile {
    let mods = models.iter().map(|(name, title)| {
        let m = format_ident!("{}", name);
        let d = format!(" {title}");
        quote!(#[doc = #d] #[rustfmt::skip] pub mod #m;)
    });
    let doc = inner_doc(&format!(
        "Generated flight-dynamics kernels: `#![no_std]`, no heap, no `unsafe`,\n\
         no panicking paths. Every model module is generic over [`Real`]\n\
         (`f32`, `f64`); see each module's constants and\n\
         `{}` for state and input ordering.\n\n\
         Feature `c-abi`: the module [`c_abi`], `extern \"C\"` entry points of every\n\
         kernel in f64 and f32 (header `{}`); it is the only\n\
         module with `unsafe` code, which the crate forbids without the feature.",
        layout.manifest("*"),
        layout.path("include/kanegen.h"),
    ));
    let tokens = quote! {
        #doc
        #![no_std]
        #![cfg_attr(not(feature = "c-abi"), forbid(unsafe_code))]
        #![cfg_attr(feature = "c-abi", deny(unsafe_code))]
        #[rustfmt::skip]
        pub mod real;
        #[rustfmt::skip]
        pub mod registry;
        #[cfg(feature = "c-abi")]
        #[rustfmt::skip]
        pub mod c_abi;
        #[doc = " nalgebra views of the kernels (feature `nalgebra`)."]
        #[cfg(feature = "nalgebra")]
        #[rustfmt::skip]
        pub mod nalgebra;
        #[doc = " Batched kernels, several states per call (feature `batch`)."]
        #[cfg(feature = "batch")]
        #[rustfmt::skip]
        pub mod batch;
        pub use real::{KernelError, Real};
        #(#mods)*
    };
    GeneratedFile {
        path: layout.path("src/lib.rs"),
        contents: format_file(&layout.crate_header(), tokens, vec![]),
    }
}

/// The support module: the `Real` trait and `KernelError`.
pub fn real_rs(layout: &Layout) -> GeneratedFile {
    let mut text = String::new();
    for line in layout.support_header("support module").lines() {
        text.push_str("// ");
        text.push_str(line);
        text.push('\n');
    }
    text.push_str(REAL_RS);
    GeneratedFile {
        path: layout.path("src/real.rs"),
        contents: text,
    }
}
