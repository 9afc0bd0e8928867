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
#[cfg(feature = "build")]
mod load;
mod parse;

pub use diagnostics::{Diagnostic, Diagnostics, Location};
#[cfg(feature = "build")]
pub use load::{build_declaration, build_declaration_with, load_file, load_str, load_str_with};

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

#[cfg(all(test, feature = "build"))]
mod tests;
