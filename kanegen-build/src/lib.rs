//! kanegen-build: the build-script door of kanegen. One call,
//! [`compile`], in a crate's `build.rs` derives the models declared in
//! `.kane` files (the language of `kanegen_derive::model!`, read through
//! `kanegen_lang::load_file`) and writes their kernels into ONE Rust file,
//! `$OUT_DIR/kanegen.rs`, that the crate brings in with `include!` inside
//! any module:
//!
//! ```text
//! // build.rs
//! fn main() -> Result<(), kanegen_build::Error> {
//!     kanegen_build::compile(&["kane/plane.kane"])
//! }
//!
//! // src/lib.rs — a `#![no_std]` library is fine
//! pub mod kernels {
//!     include!(concat!(env!("OUT_DIR"), "/kanegen.rs"));
//! }
//! // kernels::plane::rhs::<f32>(t, &q, &u, &params, ...)
//! ```
//!
//! The file holds the same Rust the self-contained crate of `kanegen
//! generate --out DIR` holds (`kanegen::codegen::standalone_crate`): the
//! support module `real` (the `Real` trait, `KernelError`), `registry`, and
//! one module per model, each as an inline module; every path the crate
//! form writes from the crate root (`crate::real::…`) is written from the
//! including module instead (`super::real::…`), so the file works wherever
//! it is included. The including crate depends on `num-traits` with
//! `default-features = false, features = ["libm"]`; nothing else.
//!
//! Each file is announced with `cargo:rerun-if-changed`; a declaration
//! error fails the build script with the front end's diagnostics
//! (`path:line:col`, the line, the span underlined), every error of every
//! file, and writes nothing.

#![warn(missing_docs)]

use kanegen::model::Model;
use proc_macro2::{Ident, TokenStream, TokenTree};
use std::fmt;
use std::path::{Path, PathBuf};

/// The file [`compile`] writes into `OUT_DIR`.
pub const OUTPUT: &str = "kanegen.rs";

/// Why [`compile`] failed. `Debug` prints the same text as `Display`, so a
/// build script's `main` returning `Result<(), Error>` fails with the
/// diagnostics as they render, not escaped.
#[derive(thiserror::Error)]
pub enum Error {
    /// One or more declarations have errors: their rendered diagnostics.
    #[error("{0}")]
    Declaration(String),
    /// Derivation or emission failed.
    #[error(transparent)]
    Generate(#[from] kanegen::Error),
    /// `OUT_DIR` is not set (not running inside a build script).
    #[error(
        "OUT_DIR is not set: call kanegen_build::compile from a build script, or use compile_to"
    )]
    OutDir,
    /// The generated Rust did not re-parse (a generator bug).
    #[error("generated module `{module}` does not parse: {message}")]
    Parse {
        /// the module
        module: String,
        /// the parser's message
        message: String,
    },
    /// The output could not be written.
    #[error("cannot write `{path}`: {source}")]
    Write {
        /// the file
        path: PathBuf,
        /// the cause
        source: std::io::Error,
    },
}

impl fmt::Debug for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

/// Compiles the declaration files into `$OUT_DIR/kanegen.rs` ([`OUTPUT`]),
/// printing `cargo:rerun-if-changed` for each; call it from `build.rs`.
/// Relative paths are relative to the crate's directory (where cargo runs
/// build scripts).
///
/// ```no_run
/// // build.rs
/// fn main() -> Result<(), kanegen_build::Error> {
///     kanegen_build::compile(&["kane/pendulum.kane"])
/// }
/// ```
pub fn compile<P: AsRef<Path>>(files: &[P]) -> Result<(), Error> {
    for f in files {
        println!("cargo:rerun-if-changed={}", f.as_ref().display());
    }
    let out_dir = std::env::var_os("OUT_DIR").ok_or(Error::OutDir)?;
    compile_to(files, Path::new(&out_dir)).map(|_| ())
}

/// [`compile`] into a chosen directory, without the cargo directives:
/// writes `out_dir/kanegen.rs` (only if its contents change) and returns
/// its path. Nothing is written if any declaration has an error.
///
/// ```
/// let dir = std::env::temp_dir().join(format!("kanegen-build-doc-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// let kane = dir.join("pendulum.kane");
/// std::fs::write(&kane, r#"
///     name pendulum;
///     title "Simple pendulum";
///     inertial N, origin O;
///     parameter m "kg", l "m", g "m/s^2";
///     coordinates q "rad";
///     speeds u "rad/s";
///     frame A = rotate(N, z, q);
///     point P = O - l * A.y;
///     particle bob { mass: m, at: P }
///     kinematics { dot(q) = u; }
///     gravity [0, -g, 0] in N;
/// "#).unwrap();
/// let out = kanegen_build::compile_to(&[&kane], &dir).unwrap();
/// let text = std::fs::read_to_string(&out).unwrap();
/// assert!(text.contains("pub mod pendulum"));
///
/// // a misspelt name fails with `path:line:col`, and writes nothing new
/// let bad = dir.join("bad.kane");
/// std::fs::write(&bad, "name bad;\ntitle \"T\";\ninertial N, origin O;\npoint P = O + len * N.x;\n").unwrap();
/// let err = kanegen_build::compile_to(&[&bad], &dir).unwrap_err();
/// assert!(err.to_string().contains("bad.kane:4:15"), "{err}");
/// assert_eq!(std::fs::read_to_string(&out).unwrap(), text);
/// # std::fs::remove_dir_all(&dir).unwrap();
/// ```
pub fn compile_to<P: AsRef<Path>>(files: &[P], out_dir: &Path) -> Result<PathBuf, Error> {
    let mut models = Vec::new();
    let mut errors = String::new();
    for f in files {
        match kanegen_lang::load_file(f.as_ref()) {
            Ok(m) => models.push(m),
            Err(d) => errors.push_str(&d.to_string()),
        }
    }
    if !errors.is_empty() {
        return Err(Error::Declaration(errors));
    }
    let text = render(&mut models)?;
    let path = out_dir.join(OUTPUT);
    if std::fs::read_to_string(&path).ok().as_deref() != Some(text.as_str()) {
        std::fs::write(&path, text).map_err(|source| Error::Write {
            path: path.clone(),
            source,
        })?;
    }
    Ok(path)
}

/// The one Rust file of `models`' kernels for `include!`: the Rust modules
/// of their self-contained crate (`real`, `registry`, one per model) as
/// inline modules, paths from the crate root rewritten from the parent
/// module, and `pub use real::{KernelError, Real};`.
pub fn render(models: &mut [Model]) -> Result<String, Error> {
    let set = kanegen::codegen::standalone_crate(models, "kanegen-kernels")?;
    let mut modules: Vec<String> = vec!["real".into(), "registry".into()];
    modules.extend(models.iter().map(|m| m.name.clone()));
    let mut items: Vec<syn::Item> = Vec::new();
    for module in &modules {
        let path = format!("src/{module}.rs");
        let parse_err = |message: String| Error::Parse {
            module: module.clone(),
            message,
        };
        let contents = set
            .files
            .iter()
            .find(|f| f.path == path)
            .map(|f| f.contents.as_str())
            .ok_or_else(|| parse_err(format!("the crate has no `{path}`")))?;
        let tokens: TokenStream = contents.parse().map_err(|e| parse_err(format!("{e}")))?;
        let file: syn::File =
            syn::parse2(from_parent(tokens)).map_err(|e| parse_err(e.to_string()))?;
        let ident = syn::Ident::new(module, proc_macro2::Span::call_site());
        items.push(syn::Item::Mod(syn::ItemMod {
            attrs: file.attrs,
            vis: syn::parse_quote!(pub),
            unsafety: None,
            mod_token: Default::default(),
            ident,
            content: Some((Default::default(), file.items)),
            semi: None,
        }));
    }
    items.push(syn::parse_quote!(
        pub use real::{KernelError, Real};
    ));
    let names: Vec<&str> = models.iter().map(|m| m.name.as_str()).collect();
    let file = syn::File {
        shebang: None,
        attrs: vec![],
        items,
    };
    Ok(format!(
        "// @generated by kanegen-build {} from the models {}.\n\
         // Do not edit: change the declarations; the build script regenerates this file.\n\
         // Bring it in with `include!(concat!(env!(\"OUT_DIR\"), \"/{OUTPUT}\"));` in any module.\n\n{}",
        env!("CARGO_PKG_VERSION"),
        names.join(", "),
        prettyplease::unparse(&file)
    ))
}

/// Rewrites every path that starts at the crate root (`crate::x`) to start
/// at the parent module (`super::x`): the generated modules are siblings
/// under the including module, as they are under the crate root of the
/// crate form. `pub(crate)` (not followed by `::`) is left alone.
fn from_parent(tokens: TokenStream) -> TokenStream {
    let trees: Vec<TokenTree> = tokens.into_iter().collect();
    let mut out = Vec::with_capacity(trees.len());
    for (i, tree) in trees.iter().enumerate() {
        let starts_path = matches!(
            (trees.get(i + 1), trees.get(i + 2)),
            (Some(TokenTree::Punct(a)), Some(TokenTree::Punct(b)))
                if a.as_char() == ':' && b.as_char() == ':'
        );
        out.push(match tree {
            TokenTree::Ident(id) if id == "crate" && starts_path => {
                TokenTree::Ident(Ident::new("super", id.span()))
            }
            TokenTree::Group(g) => {
                let mut group = proc_macro2::Group::new(g.delimiter(), from_parent(g.stream()));
                group.set_span(g.span());
                TokenTree::Group(group)
            }
            other => other.clone(),
        });
    }
    out.into_iter().collect()
}
