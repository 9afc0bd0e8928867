//! The batched-kernels backend (feature `batch` of the kernels crate):
//! `src/batch/<model>.rs`, every kernel of the model but the Jacobians (and
//! every composite) evaluated on `L` states at once, and `src/batch.rs`,
//! the support module ([`BATCH_RS`]: the `Lanes` trait, its SIMD and
//! portable implementations, the per-lane guard record `Guards`, the result
//! `Batch`) with the model list.
//!
//! A batched kernel is the scalar kernel's emitted function rewritten, not
//! emitted again: the same body (the same operations in the same order,
//! so each lane computes what the scalar kernel computes for its state, up
//! to the lane type's math functions), generic over `T: Lanes<L>` instead
//! of `T: Real`. Each guard `if !T::positive(v) { return Err(e); }` becomes
//! `guards.check(T::positive(v), e);` — `Lanes::positive` is the lanes'
//! bit mask — and the final `Ok(values)` becomes `guards.finish(values)`, a
//! `Batch` of the values and each lane's first error. A kernel whose body
//! has any other early exit (a `return`, a `?`) is not batched; the
//! module's documentation names it and why. The scalar kernels and their
//! files are untouched.

mod support;
pub use support::BATCH_RS;

use crate::emit::{doc_attrs, inner_doc};
use crate::files::{GeneratedFile, Layout};
use crate::lowered::{LoweredComposite, LoweredModel};
use proc_macro2::{TokenStream, TokenTree};
use quote::{format_ident, quote, ToTokens};
use std::collections::HashSet;
use std::fmt::Write;
use syn::parse::Parser;

/// Why a kernel has no batched form.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum BatchError {
    /// The kernel is a Jacobian (large, and a batch of finite differences
    /// of `udot` serves a trim search as well).
    #[error("a Jacobian: not batched")]
    Jacobian,
    /// The body leaves early other than through the recognised guards.
    #[error("its body has an early exit that is not a guard (`{0}`)")]
    EarlyExit(String),
    /// The body does not end in `Ok(values)`.
    #[error("its body does not end in `Ok(values)`")]
    Tail,
    /// A composite's part has no batched form.
    #[error("its part `{0}` has no batched form")]
    Part(String),
}

/// The rewritten doc: a line naming the scalar kernel, then its doc.
fn doc(model: &str, name: &str, scalar_doc: &str) -> Vec<TokenStream> {
    doc_attrs(&format!(
        "Batched [`crate::{model}::{name}`]: `L` states per call, state i in lane i of every \
         argument (see [`crate::batch`]).\n\n{scalar_doc}"
    ))
}

fn is_doc(attr: &syn::Attribute) -> bool {
    attr.path().is_ident("doc")
}

/// The scalar item's doc text (its `#[doc]` lines).
fn doc_text(item: &syn::ItemFn) -> String {
    let mut s = String::new();
    for attr in item.attrs.iter().filter(|a| is_doc(a)) {
        if let syn::Meta::NameValue(nv) = &attr.meta {
            if let syn::Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Str(l),
                ..
            }) = &nv.value
            {
                let line = l.value();
                let _ = writeln!(s, "{}", line.strip_prefix(' ').unwrap_or(&line));
            }
        }
    }
    s.trim_end().to_string()
}

/// `Result<X, _>` → `X`.
fn ok_type(ty: &syn::ReturnType) -> Option<syn::Type> {
    let syn::ReturnType::Type(_, ty) = ty else {
        return None;
    };
    let syn::Type::Path(p) = ty.as_ref() else {
        return None;
    };
    let last = p.path.segments.last()?;
    if last.ident != "Result" {
        return None;
    }
    let syn::PathArguments::AngleBracketed(args) = &last.arguments else {
        return None;
    };
    match args.args.first()? {
        syn::GenericArgument::Type(t) => Some(t.clone()),
        _ => None,
    }
}

fn tokens_of(x: &impl ToTokens) -> String {
    x.to_token_stream().to_string()
}

/// `if !T::positive(v) { return Err(e); }` → `(v, e)`.
fn guard(stmt: &syn::Stmt) -> Option<(syn::Expr, syn::Expr)> {
    let syn::Stmt::Expr(syn::Expr::If(i), None) = stmt else {
        return None;
    };
    if i.else_branch.is_some() {
        return None;
    }
    let syn::Expr::Unary(syn::ExprUnary {
        op: syn::UnOp::Not(_),
        expr,
        ..
    }) = i.cond.as_ref()
    else {
        return None;
    };
    let syn::Expr::Call(call) = expr.as_ref() else {
        return None;
    };
    if tokens_of(&call.func) != "T :: positive" || call.args.len() != 1 {
        return None;
    }
    let value = call.args.first()?.clone();
    let [syn::Stmt::Expr(syn::Expr::Return(ret), Some(_))] = i.then_branch.stmts.as_slice() else {
        return None;
    };
    let syn::Expr::Call(err) = ret.expr.as_deref()? else {
        return None;
    };
    if tokens_of(&err.func) != "Err" || err.args.len() != 1 {
        return None;
    }
    Some((value, err.args.first()?.clone()))
}

/// The first early exit in `tokens`: a `return`, a `?`, an `Ok`/`Err`.
fn early_exit(tokens: TokenStream) -> Option<String> {
    for t in tokens {
        match t {
            TokenTree::Ident(i) if i == "return" || i == "Ok" || i == "Err" => {
                return Some(i.to_string())
            }
            TokenTree::Punct(p) if p.as_char() == '?' => return Some("?".into()),
            TokenTree::Group(g) => {
                if let Some(e) = early_exit(g.stream()) {
                    return Some(e);
                }
            }
            _ => {}
        }
    }
    None
}

/// Every identifier in `tokens`.
fn idents(tokens: TokenStream, out: &mut HashSet<String>) {
    for t in tokens {
        match t {
            TokenTree::Ident(i) => {
                out.insert(i.to_string());
            }
            TokenTree::Group(g) => idents(g.stream(), out),
            _ => {}
        }
    }
}

/// `base`, or `base` with `_` appended until no identifier of `item` is it
/// (a binding may be named `L`, e.g. a lift).
fn fresh(item: &impl ToTokens, base: &str) -> syn::Ident {
    let mut used = HashSet::new();
    idents(item.to_token_stream(), &mut used);
    let mut name = base.to_string();
    while used.contains(&name) {
        name.push('_');
    }
    format_ident!("{}", name)
}

/// `<T: crate::batch::Lanes<L>, const L: usize>` with the lane count `l`.
fn lanes_generics(l: &syn::Ident) -> syn::Generics {
    syn::parse_quote!(<T: crate::batch::Lanes<#l>, const #l: usize>)
}

/// The batched form of one emitted scalar kernel of `model`.
pub fn kernel(model: &str, item: &syn::ItemFn) -> Result<syn::ItemFn, BatchError> {
    let name = item.sig.ident.to_string();
    if name.starts_with("jacobian_") {
        return Err(BatchError::Jacobian);
    }
    let mut out = item.clone();
    let scalar_doc = doc_text(item);
    let mut attrs: Vec<syn::Attribute> = Vec::new();
    for d in doc(model, &name, &scalar_doc) {
        attrs.extend(syn::Attribute::parse_outer.parse2(d).unwrap_or_default());
    }
    attrs.extend(item.attrs.iter().filter(|a| !is_doc(a)).cloned());
    out.attrs = attrs;
    let l = fresh(item, "L");
    let guards = fresh(item, "guards");
    out.sig.generics = lanes_generics(&l);
    let Some(values_ty) = ok_type(&item.sig.output) else {
        if let Some(e) = early_exit(item.block.to_token_stream()) {
            return Err(BatchError::EarlyExit(e));
        }
        return Ok(out);
    };
    out.sig.output = syn::parse_quote!(-> crate::batch::Batch<#values_ty, #l>);
    let mut stmts: Vec<syn::Stmt> =
        vec![syn::parse_quote!(let mut #guards = crate::batch::Guards::<#l>::new();)];
    let n = item.block.stmts.len();
    for (k, stmt) in item.block.stmts.iter().enumerate() {
        if let Some((value, error)) = guard(stmt) {
            stmts.push(syn::parse_quote!(#guards.check(T::positive(#value), #error);));
            continue;
        }
        if k + 1 == n {
            let syn::Stmt::Expr(syn::Expr::Call(call), None) = stmt else {
                return Err(BatchError::Tail);
            };
            if tokens_of(&call.func) != "Ok" || call.args.len() != 1 {
                return Err(BatchError::Tail);
            }
            let values = call.args.first().ok_or(BatchError::Tail)?;
            if let Some(e) = early_exit(values.to_token_stream()) {
                return Err(BatchError::EarlyExit(e));
            }
            stmts.push(syn::Stmt::Expr(
                syn::parse_quote!(#guards.finish(#values)),
                None,
            ));
            continue;
        }
        if let Some(e) = early_exit(stmt.to_token_stream()) {
            return Err(BatchError::EarlyExit(e));
        }
        stmts.push(stmt.clone());
    }
    out.block.stmts = stmts;
    Ok(out)
}

/// The batched form of a composite: its batched parts called in order,
/// values concatenated, each lane's error the first failing part's.
fn composite(
    model: &str,
    comp: &LoweredComposite<'_>,
    batched: &[String],
) -> Result<syn::ItemFn, BatchError> {
    if let Some(p) = comp.parts.iter().find(|p| !batched.contains(&p.name)) {
        return Err(BatchError::Part(p.name.clone()));
    }
    let args: Vec<syn::Ident> = comp
        .parts
        .first()
        .map(|p| p.args.iter().map(|a| format_ident!("{}", a.name)).collect())
        .unwrap_or_default();
    let l = fresh(&comp.item, "L");
    let mut stmts = Vec::new();
    let mut values = Vec::new();
    let mut errors: Option<TokenStream> = None;
    for (k, part) in comp.parts.iter().enumerate() {
        let names: Vec<syn::Ident> = (0..part.shape.len())
            .map(|i| format_ident!("p{}_{}", k, i))
            .collect();
        let f = format_ident!("{}", part.name);
        if part.guards.is_empty() {
            stmts.push(quote!(let [#(#names),*] = #f(#(#args),*);));
        } else {
            let e = format_ident!("e{}", k);
            stmts.push(quote!(
                let crate::batch::Batch { values: [#(#names),*], errors: #e } = #f(#(#args),*);
            ));
            errors = Some(match errors {
                None => quote!(#e),
                Some(acc) => quote!(crate::batch::first_errors(#acc, #e)),
            });
        }
        values.extend(names);
    }
    let total = proc_macro2::Literal::usize_unsuffixed(values.len());
    let (ret, value) = match errors {
        None => (quote!([T; #total]), quote!([#(#values),*])),
        Some(e) => (
            quote!(crate::batch::Batch<[T; #total], #l>),
            quote!(crate::batch::Batch { values: [#(#values),*], errors: #e }),
        ),
    };
    let name = format_ident!("{}", comp.spec.name);
    let params = &comp.item.sig.inputs;
    let docs = doc(model, &comp.spec.name, &comp.spec.doc);
    let generics = lanes_generics(&l);
    let params = params.iter();
    let params = quote!(#(#params),*);
    Ok(syn::parse_quote! {
        #(#docs)*
        pub fn #name #generics (#params) -> #ret {
            #(#stmts)*
            #value
        }
    })
}

/// `src/batch/<model>.rs`: the model's batched kernels and composites.
pub fn model_rs(layout: &Layout, lowered: &LoweredModel<'_>) -> GeneratedFile {
    let model = lowered.model;
    let mut items = Vec::new();
    let mut batched = Vec::new();
    let mut skipped = Vec::new();
    for k in &lowered.kernels {
        match kernel(&model.name, &k.item) {
            Ok(item) => {
                batched.push(k.spec.name.clone());
                items.push(item);
            }
            Err(e) => skipped.push(format!("`{}`: {e}", k.spec.name)),
        }
    }
    for c in &lowered.composites {
        match composite(&model.name, c, &batched) {
            Ok(item) => items.push(item),
            Err(e) => skipped.push(format!("`{}`: {e}", c.spec.name)),
        }
    }
    let mut text = format!(
        "Batched kernels of `{}` (feature `batch`): the kernels of [`crate::{}`] on `L` \
         states at once, generic over [`crate::batch::Lanes`].\n",
        model.name, model.name
    );
    if !skipped.is_empty() {
        text.push_str("\nNot batched:\n");
        for s in &skipped {
            let _ = writeln!(text, "- {s}");
        }
    }
    let doc = inner_doc(&text);
    let tokens = quote! {
        #doc
        #![allow(non_snake_case, clippy::too_many_arguments)]
    };
    crate::rust::model_file(layout, model, layout.batch_rs(&model.name), tokens, items)
}

/// `src/batch.rs`: the support module and the model modules, from the
/// model names only.
pub fn root_rs(layout: &Layout, models: &[String]) -> GeneratedFile {
    let mut text = String::new();
    for line in layout
        .support_header("batched kernels' support module")
        .lines()
    {
        let _ = writeln!(text, "// {line}");
    }
    text.push_str(BATCH_RS);
    for m in models {
        let _ = writeln!(text, "#[rustfmt::skip]\npub mod {m};");
    }
    GeneratedFile {
        path: layout.path("src/batch.rs"),
        contents: text,
    }
}
