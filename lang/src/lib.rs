//! kanegen-lang: the front end of the kanegen declaration language, shared
//! by its two doors — the `kanegen_derive::model!` proc macro and `.kane`
//! declaration files (a `.kane` file holds exactly what goes between the
//! macro's braces; the language is specified in
//! `docs/declaration-language.md`).
//!
//! One code path serves both doors:
//!
//! 1. **lexing**: the macro receives compiler tokens; a file is lexed with
//!    `proc_macro2::TokenStream::from_str` (with `span-locations`, so every
//!    token knows its byte range, line and column);
//! 2. **parsing** (`parse`, a `syn::parse::Parse` for the syntax tree) and
//!    **checking** (`check`: names, kinds, connectivity, counts, types and
//!    literal validation) produce the checked [`ir::Model`]; every mistake is
//!    a spanned `syn::Error`, and every independent one is reported;
//! 3. **interpreting** (feature `build`, on by default): walks the checked
//!    model and calls `kanegen::mechanics::System` in the phase order of the
//!    specification, producing a `kanegen::model::Model`. The macro expands
//!    to a `build()` that calls [`build_declaration`] on its own declaration
//!    text, so the macro and files derive through the same calls.
//!
//! Entry points: [`check_tokens`] (tokens → checked model, what the macro
//! uses at compile time), [`parse_str`] (text → checked model, or
//! [`Diagnostics`]), and with `build`, [`load_str`] / [`load_file`] (text or
//! file → derived `Model`, or [`Diagnostics`]) and [`build_declaration`].
//! No input, whatever its bytes, makes any of them panic.

#![warn(missing_docs)]

// the syntax tree keeps every keyword token (for spans), not all are read yet
#[allow(dead_code)]
mod ast;
mod check;
mod diagnostics;
mod family;
#[cfg(feature = "build")]
mod interpret;
pub mod ir;
mod parse;

pub use diagnostics::{Diagnostic, Diagnostics, Location};

use proc_macro2::TokenStream;
use std::str::FromStr;

/// Parses and checks a declaration's tokens (what goes between the braces of
/// `model! { … }`): the checked model, or every independent error combined
/// into one `syn::Error` (iterate it for the individual, spanned errors).
///
/// This is what the proc macro runs at compile time; each error becomes a
/// spanned `compile_error!`.
///
/// ```
/// let tokens: proc_macro2::TokenStream = "name m; title \"T\"; inertial N, origin O;"
///     .parse()
///     .unwrap();
/// let model = kanegen_lang::check_tokens(tokens).unwrap();
/// assert_eq!(model.name, "m");
///
/// let bad: proc_macro2::TokenStream = "name m; title \"T\";".parse().unwrap();
/// let err = kanegen_lang::check_tokens(bad).err().unwrap();
/// assert!(err.to_string().starts_with("missing `inertial`"));
/// ```
pub fn check_tokens(tokens: TokenStream) -> Result<ir::Model, syn::Error> {
    check_tokens_with(tokens, &[])
}

/// [`check_tokens`] with the values of top-level `const`s overridden (a
/// family instantiated with another count); overriding a `const` the
/// declaration does not declare is an error.
pub fn check_tokens_with(
    tokens: TokenStream,
    constants: &[(&str, i64)],
) -> Result<ir::Model, syn::Error> {
    let flat = family::expand(tokens, constants)?;
    let mut model = syn::parse2::<ast::Model>(flat.tokens.clone())
        .and_then(|m| check::check(&m))
        .map_err(|e| flat.remap(e))?;
    model.constants = flat.constants;
    Ok(model)
}

/// How to instantiate a declaration: values for its top-level `const`s (a
/// family's counts) and whether to derive the linearisation kernels.
#[derive(Clone, Copy, Debug)]
pub struct Instance<'a> {
    /// `(name, value)` of each overridden `const`.
    pub constants: &'a [(&'a str, i64)],
    /// Derive `jacobian_state` / `jacobian_inputs` (the default, as
    /// `kanegen::mechanics::System::set_jacobians`).
    pub jacobians: bool,
}

impl Default for Instance<'_> {
    fn default() -> Self {
        Instance {
            constants: &[],
            jacobians: true,
        }
    }
}

/// Lexes, parses and checks a declaration's text (the contents of a `.kane`
/// file): the checked model, or the [`Diagnostics`] of every independent
/// error, rendered against `name` (the file's path as it should be shown).
///
/// ```
/// let src = "name m;\ntitle \"T\";\ninertial N, origin O;\npoint P = O + lenght * N.x;\n";
/// let err = kanegen_lang::parse_str("m.kane", src).err().unwrap();
/// assert_eq!(err.len(), 1);
/// assert!(err.to_string().contains("m.kane:4:15"), "{err}");
/// ```
pub fn parse_str(name: &str, source: &str) -> Result<ir::Model, Diagnostics> {
    let tokens = lex(name, source)?;
    check_tokens(tokens).map_err(|e| Diagnostics::from_syn(name, source, e))
}

/// Lexes text into tokens with locations; a lex error is a diagnostic.
fn lex(name: &str, source: &str) -> Result<TokenStream, Diagnostics> {
    TokenStream::from_str(source).map_err(|e| Diagnostics::from_lex(name, source, &e))
}

/// Loads a declaration from its text: lexes, parses, checks, then builds and
/// derives the model through the interpreter. `name` is the file's path as
/// it should be shown in diagnostics and recorded as the model's source.
///
/// The model's declaration fingerprint (its `declaration_hash`) is taken of
/// the lexed tokens' text, as the macro's is of its input tokens, so that
/// comments and layout do not change it.
///
/// ```
/// let src = r#"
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
/// "#;
/// let model = kanegen_lang::load_str("pendulum.kane", src).unwrap();
/// assert_eq!(model.name, "pendulum");
///
/// // a misspelt name: `file:line:col`, the line, the span underlined
/// let bad = src.replace("O - l * A.y", "O - len * A.y");
/// let err = kanegen_lang::load_str("pendulum.kane", &bad).err().unwrap();
/// let text = err.to_string();
/// assert!(text.contains("pendulum.kane:9:19"), "{text}");
/// assert!(text.contains("unknown name `len`"), "{text}");
/// ```
#[cfg(feature = "build")]
pub fn load_str(name: &str, source: &str) -> Result<kanegen::model::Model, Diagnostics> {
    load_str_with(name, source, &Instance::default())
}

/// [`load_str`] of one instance of a declaration: its `const`s overridden
/// (a family with another count) and the Jacobians on or off.
///
/// ```
/// let src = r#"
///     const n = 2;
///     name chain_[n];
///     title "A {n}-link chain";
///     inertial N, origin O;
///     parameter m "kg", l "m", g "m/s^2";
///     point P[0] = O;
///     for i in 1..=n {
///         coordinates q[i] "rad";
///         speeds u[i] "rad/s";
///         frame A[i] = rotate(N, z, q[i]);
///         point P[i] = P[i-1] - l * A[i].y;
///         particle bob[i] { mass: m, at: P[i] }
///         kinematics { dot(q[i]) = u[i]; }
///     }
///     gravity [0, -g, 0] in N;
/// "#;
/// let two = kanegen_lang::load_str("chain.kane", src).unwrap();
/// assert_eq!(two.name, "chain_2");
/// let five = kanegen_lang::Instance { constants: &[("n", 5)], ..Default::default() };
/// let five = kanegen_lang::load_str_with("chain.kane", src, &five).unwrap();
/// assert_eq!((five.name.as_str(), five.title.as_str()), ("chain_5", "A 5-link chain"));
/// ```
#[cfg(feature = "build")]
pub fn load_str_with(
    name: &str,
    source: &str,
    instance: &Instance<'_>,
) -> Result<kanegen::model::Model, Diagnostics> {
    let tokens = lex(name, source)?;
    let declaration = tokens.to_string();
    let model = check_tokens_with(tokens, instance.constants)
        .map_err(|e| Diagnostics::from_syn(name, source, e))?;
    interpret::build(&model, name, &declaration, instance.jacobians)
        .map_err(|e| Diagnostics::whole(name, source, e.to_string()))
}

/// Loads a `.kane` declaration file (see [`load_str`]); an unreadable file
/// is a diagnostic too.
///
/// ```
/// let err = kanegen_lang::load_file("no/such/model.kane").err().unwrap();
/// assert!(err.to_string().contains("no/such/model.kane"), "{err}");
/// ```
#[cfg(feature = "build")]
pub fn load_file(path: impl AsRef<std::path::Path>) -> Result<kanegen::model::Model, Diagnostics> {
    let path = path.as_ref();
    let shown = path.display().to_string();
    let source = std::fs::read_to_string(path)
        .map_err(|e| Diagnostics::whole(&shown, "", format!("cannot read `{shown}`: {e}")))?;
    load_str(&shown, &source)
}

/// What the `build()` of a `model!` calls at run time: re-lexes the
/// declaration text the macro recorded (its input tokens, already checked at
/// compile time), checks it and builds the model through the same
/// interpreter as [`load_str`]. `source` is the declaring file (the macro
/// passes `file!()`); the declaration's fingerprint is of `declaration`
/// itself, as before the front end moved here.
///
/// A declaration that fails to check (possible only if the text is not one
/// the macro accepted) is a `kanegen::Error::Model` carrying the rendered
/// diagnostics; derivation errors are the engine's own.
///
/// ```
/// let model = kanegen_lang::build_declaration(
///     "example.rs",
///     "name m ; title \"T\" ; inertial N , origin O ;",
/// )
/// .unwrap();
/// assert_eq!(model.name, "m");
/// let err = kanegen_lang::build_declaration("example.rs", "name m ;").err().unwrap();
/// assert!(err.to_string().contains("missing `title`"), "{err}");
/// ```
#[cfg(feature = "build")]
pub fn build_declaration(
    source: &str,
    declaration: &str,
) -> Result<kanegen::model::Model, kanegen::Error> {
    build_declaration_with(source, declaration, &Instance::default())
}

/// [`build_declaration`] of one instance of a declaration (what the
/// `build_with` of a `model!` with `const`s calls): its `const`s overridden
/// and the Jacobians on or off. Overriding an undeclared `const` is a
/// `kanegen::Error::Model`.
#[cfg(feature = "build")]
pub fn build_declaration_with(
    source: &str,
    declaration: &str,
    instance: &Instance<'_>,
) -> Result<kanegen::model::Model, kanegen::Error> {
    let checked = lex(source, declaration).and_then(|t| {
        check_tokens_with(t, instance.constants)
            .map_err(|e| Diagnostics::from_syn(source, declaration, e))
    });
    match checked {
        Ok(model) => interpret::build(&model, source, declaration, instance.jacobians),
        Err(d) => Err(kanegen::Error::Model {
            model: source.to_string(),
            message: d.to_string(),
        }),
    }
}

#[cfg(all(test, feature = "build"))]
mod tests;
