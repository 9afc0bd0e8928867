//! nalgebra views of the generated kernels (feature `nalgebra` of
//! `kanegen-kernels`): `generated/src/nalgebra/<model>.rs`, one function per
//! kernel of the model (and per composite) with the kernel's name and
//! arguments, taking `&SVector<T, n>` for every array argument and returning
//! `SVector<T, n>` / `SMatrix<T, rows, cols>` (M, the Jacobians) — the same
//! values and the same `KernelError` as the array kernels, which they call.
//!
//! No indexing and no loops: each view destructures the kernel's row-major
//! arrays into named values and rebuilds nalgebra's column-major storage
//! from them, so the views add no panicking path (the firmware's panic
//! check runs with the feature). nalgebra is used with
//! `default-features = false`: the crate stays `no_std`.

use crate::emit::{KernelSpec, Shape};
use crate::files::{GeneratedFile, Layout};
use crate::model::Model;
use std::fmt::Write;

fn ty(shape: Shape) -> String {
    match shape {
        Shape::Scalar => "T".into(),
        Shape::Vector(n) => format!("SVector<T, {n}>"),
        Shape::Matrix(r, c) => format!("SMatrix<T, {r}, {c}>"),
    }
}

/// `let <pattern> = <value>;` and the nalgebra value built from it.
fn convert(shape: Shape) -> (String, String) {
    match shape {
        Shape::Scalar => ("v".into(), "v".into()),
        Shape::Vector(n) => {
            let names: Vec<String> = (0..n).map(|i| format!("v{i}")).collect();
            (
                format!("[{}]", names.join(", ")),
                format!(
                    "SVector::from_array_storage(ArrayStorage([[{}]]))",
                    names.join(", ")
                ),
            )
        }
        Shape::Matrix(r, c) => {
            let rows: Vec<String> = (0..r)
                .map(|i| {
                    let row: Vec<String> = (0..c).map(|j| format!("m{i}_{j}")).collect();
                    format!("[{}]", row.join(", "))
                })
                .collect();
            let cols: Vec<String> = (0..c)
                .map(|j| {
                    let col: Vec<String> = (0..r).map(|i| format!("m{i}_{j}")).collect();
                    format!("[{}]", col.join(", "))
                })
                .collect();
            (
                format!("[{}]", rows.join(", ")),
                format!(
                    "SMatrix::from_array_storage(ArrayStorage([{}]))",
                    cols.join(", ")
                ),
            )
        }
    }
}

/// One view: `args` as (name, length or None for a scalar).
fn view(
    out: &mut String,
    model: &str,
    name: &str,
    doc: &str,
    args: &[(String, Option<usize>)],
    shape: Shape,
    fallible: bool,
) {
    let params: Vec<String> = args
        .iter()
        .map(|(a, n)| match n {
            None => format!("{a}: T"),
            Some(n) => format!("{a}: &SVector<T, {n}>"),
        })
        .collect();
    let unpack: Vec<String> = args
        .iter()
        .filter(|(_, n)| n.is_some())
        .map(|(a, _)| format!("let [{a}] = &{a}.data.0;"))
        .collect();
    let call: Vec<&str> = args.iter().map(|(a, _)| a.as_str()).collect();
    let (pattern, value) = convert(shape);
    let ret = if fallible {
        format!("Result<{}, crate::real::KernelError>", ty(shape))
    } else {
        ty(shape)
    };
    let first = doc.lines().next().unwrap_or("");
    let _ = writeln!(
        out,
        "/// [`crate::{model}::{name}`] in nalgebra types: {first}\n\
         pub fn {name}<T: Real + Scalar>({}) -> {ret} {{\n{}\n\
         let {pattern} = crate::{model}::{name}({}){};\n{}\n}}\n",
        params.join(", "),
        unpack.join("\n"),
        call.join(", "),
        if fallible { "?" } else { "" },
        if fallible {
            format!("Ok({value})")
        } else {
            value
        },
    );
}

fn args_of(spec: &KernelSpec) -> Vec<(String, Option<usize>)> {
    spec.args
        .iter()
        .map(|a| {
            (
                a.name.clone(),
                if a.scalar {
                    None
                } else {
                    Some(a.symbols.len())
                },
            )
        })
        .collect()
}

/// The model's views (`generated/src/nalgebra/<model>.rs` in this
/// repository).
pub fn model_rs(layout: &Layout, model: &Model) -> GeneratedFile {
    let header = layout.model_header(&model.source, &model.name);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "//! nalgebra views of [`crate::{name}`] (feature `nalgebra`): every kernel\n\
         //! with `&SVector` arguments and an `SVector`/`SMatrix` result.\n\
         #![allow(non_snake_case, clippy::too_many_arguments, clippy::type_complexity)]\n\
         use crate::real::Real;\n\
         #[allow(unused_imports)]\n\
         use ::nalgebra::{{ArrayStorage, SMatrix, SVector, Scalar}};\n",
        name = model.name
    );
    for k in &model.kernels {
        view(
            &mut s,
            &model.name,
            &k.name,
            &k.doc,
            &args_of(k),
            k.shape,
            k.fallible(),
        );
    }
    for comp in &model.composites {
        let parts: Vec<&KernelSpec> = comp
            .parts
            .iter()
            .filter_map(|p| model.kernels.iter().find(|k| &k.name == p))
            .collect();
        let Some(first) = parts.first() else { continue };
        let len: usize = parts.iter().map(|p| p.shape.len()).sum();
        view(
            &mut s,
            &model.name,
            &comp.name,
            &comp.doc,
            &args_of(first),
            Shape::Vector(len),
            parts.iter().any(|p| p.fallible()),
        );
    }
    GeneratedFile {
        path: layout.nalgebra_rs(&model.name),
        contents: format(&header, &s),
    }
}

/// `src/nalgebra.rs` of the kernels crate: the module of the views, from the
/// model names only.
pub fn root_rs(layout: &Layout, models: &[String]) -> GeneratedFile {
    let mut s = String::from(
        "//! nalgebra views of every model's kernels (feature `nalgebra`): the same\n\
         //! kernels with `nalgebra::SVector` arguments and `SVector` / `SMatrix`\n\
         //! results (M as `SMatrix<T, n, n>`, the Jacobians as matrices), the same\n\
         //! errors. nalgebra without default features: still `no_std`.\n",
    );
    for m in models {
        let _ = writeln!(s, "#[rustfmt::skip]\npub mod {m};");
    }
    GeneratedFile {
        path: layout.path("src/nalgebra.rs"),
        contents: format(&layout.crate_header(), &s),
    }
}

fn format(header: &str, text: &str) -> String {
    let body = match syn::parse_file(text) {
        Ok(f) => prettyplease::unparse(&f),
        // emission bug: keep the text so the failure is visible in the diff
        Err(e) => format!("compile_error!({:?});\n{text}", e.to_string()),
    };
    let mut out = String::new();
    for line in header.lines() {
        out.push_str("// ");
        out.push_str(line);
        out.push('\n');
    }
    out.push_str(&body);
    out
}
