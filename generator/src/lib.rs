//! kanegen: derives equations of motion symbolically and emits specialised,
//! allocation-free `#![no_std]` Rust kernels.
//!
//! Layers, bottom up (see ARCHITECTURE.md):
//! - [`number`], [`expr`]: the hash-consed expression arena and its canonical
//!   constructors;
//! - [`calculus`], [`poly`], [`print`]: differentiation, substitution,
//!   interpretation, `simplify`, the polynomial view, printing;
//! - [`lower`], [`emit`]: lowering to a CSE'd straight-line program and Rust
//!   emission;
//! - [`mechanics`]: frames, bodies, loads and Kane's method;
//! - [`model`], [`codegen`], [`cli`]: models, generated files, the command
//!   line.
#![warn(missing_docs)]

pub mod calculus;
pub mod cli;
pub mod codegen;
pub mod emit;
pub mod expr;
pub mod lower;
pub mod mechanics;
pub mod model;
pub mod number;
pub mod poly;
pub mod print;
pub mod support;

pub use expr::{Context, Expr, Func, Node, Symbol};
pub use number::Number;

/// Errors of the generator library and command line.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Emission failed.
    #[error(transparent)]
    Emit(#[from] emit::EmitError),
    /// A model definition is inconsistent.
    #[error("model `{model}`: {message}")]
    Model {
        /// the model
        model: String,
        /// what is wrong
        message: String,
    },
    /// No model of that name.
    #[error("unknown model `{name}` (known: {known})")]
    UnknownModel {
        /// the name asked for
        name: String,
        /// the names known
        known: String,
    },
    /// Reading or writing files failed.
    #[error("i/o: {0}")]
    Io(String),
}
