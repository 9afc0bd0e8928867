//! kanegen: derives equations of motion symbolically and emits specialised,
//! allocation-free `#![no_std]` Rust kernels.
//!
//! Layers, bottom up (see ARCHITECTURE.md):
//! - [`number`], [`expr`]: the hash-consed expression arena and its canonical
//!   constructors;
//! - [`calculus`], [`poly`], [`series`], [`print`](mod@print): differentiation,
//!   substitution, interpretation, `simplify`, the polynomial view, series
//!   truncation and copying expressions between contexts, printing;
//! - [`lower`], [`emit`]: lowering to a CSE'd straight-line program and Rust
//!   emission;
//! - [`mechanics`]: frames, bodies, loads and Kane's method;
//! - [`model`]: a model ready for emission;
//! - [`rotor`]: a layer on the engine, not part of it — Chen's rotor by
//!   harmonic balance, as a model of its own or mounted on a
//!   [`mechanics::System`], its document and modes; no engine module imports
//!   it (only [`codegen`] writes its document);
//! - [`files`]: generated files — headers, layouts, the freshness check and
//!   the all-or-nothing writer (the leaf of the output layers);
//! - [`lowered`]: a model lowered once, with one signature per kernel;
//! - the backends, siblings that each turn a lowered model into files:
//!   [`rust`] (model modules, crate root, [`support`]'s `real.rs`),
//!   [`manifest`], [`registry`], [`c_abi`] (entry points and headers),
//!   [`casadi`], [`sympy`] (the SymPy module), [`nalgebra_views`] (the
//!   kernels over nalgebra types), [`batch`] (the kernels on several states
//!   at once), [`report`] (the equations report, printed
//!   by [`latex`]);
//! - [`codegen`]: the orchestration (models → lowered → every backend → the
//!   file set), for this repository's kernels crate and for self-contained
//!   crates;
//! - [`evaluate`]: what the `kanegen` binary's `eval` runs (the command
//!   line itself is the binary's, in `models/`, which also injects the
//!   scenarios `simulate` flies).
#![warn(missing_docs)]

pub mod batch;
pub mod c_abi;
pub mod calculus;
pub mod casadi;
pub mod codegen;
pub mod emit;
pub mod evaluate;
pub mod expr;
pub mod files;
pub mod latex;
pub mod looped;
pub mod lower;
pub mod lowered;
pub mod manifest;
pub mod mechanics;
pub mod model;
pub mod nalgebra_views;
pub mod newton;
pub mod number;
pub mod poly;
pub mod print;
pub mod registry;
pub mod report;
pub mod rotor;
pub mod rust;
pub mod series;
pub mod support;
pub mod sympy;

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
    /// Kane's equations of a model could not be derived.
    #[error("model `{model}`: {source}")]
    Kane {
        /// the model
        model: String,
        /// what is inconsistent
        source: mechanics::kane::KaneError,
    },
    /// No model of that name.
    #[error("unknown model `{name}` (known: {known})")]
    UnknownModel {
        /// the name asked for
        name: String,
        /// the names known
        known: String,
    },
    /// No scenario of that name.
    #[error("unknown scenario `{name}` (known: {known})")]
    UnknownScenario {
        /// the name asked for
        name: String,
        /// the names known
        known: String,
    },
    /// A scenario failed.
    #[error("scenario `{name}`: {message}")]
    Scenario {
        /// the scenario
        name: String,
        /// what went wrong
        message: String,
    },
    /// Reading or writing files failed.
    #[error("i/o: {0}")]
    Io(String),
    /// Writing generated files failed (the path is named); nothing changed.
    #[error(transparent)]
    Files(#[from] files::Error),
    /// A crate name that cargo would refuse.
    #[error("crate name `{name}`: {reason}")]
    CrateName {
        /// the name given
        name: String,
        /// why it is refused
        reason: &'static str,
    },
    /// Two models of one name in one crate.
    #[error("model `{name}` is given twice")]
    DuplicateModel {
        /// the name
        name: String,
    },
    /// A manifest is unreadable or not a manifest.
    #[error("manifest {path}: {message}")]
    Manifest {
        /// its path
        path: String,
        /// what is wrong
        message: String,
    },
    /// `eval` cannot run this model's kernels.
    #[error("model `{model}` cannot be evaluated: {reason}")]
    NotEvaluable {
        /// the model
        model: String,
        /// why
        reason: String,
    },
    /// The values file is unreadable, not JSON, or not an object.
    #[error("values file {path}: {message}")]
    ValuesFile {
        /// its path
        path: String,
        /// what is wrong
        message: String,
    },
    /// Values that are not numbers.
    #[error("values file {path}: not numbers: {}", .names.join(", "))]
    NotNumbers {
        /// the values file
        path: String,
        /// each name with its value
        names: Vec<String>,
    },
    /// Names the model needs that the values file lacks.
    #[error(
        "values file {path} lacks {} value(s) model `{model}` needs: {}{}",
        .names.len(),
        .names.join(", "),
        if .unexpected.is_empty() { String::new() } else {
            format!("; it has names the model does not take: {}", .unexpected.join(", "))
        }
    )]
    MissingNames {
        /// the model
        model: String,
        /// the values file
        path: String,
        /// every missing name, in manifest order
        names: Vec<String>,
        /// names in the file the model does not take (likely misspellings)
        unexpected: Vec<String>,
    },
    /// Names in the values file the model does not take.
    #[error(
        "values file {path}: model `{model}` does not take {} (it takes {})",
        .names.join(", "),
        .expected.join(", ")
    )]
    UnexpectedNames {
        /// the model
        model: String,
        /// the values file
        path: String,
        /// the unexpected names
        names: Vec<String>,
        /// every name the model takes
        expected: Vec<String>,
    },
    /// Bare names that are members of more than one group.
    #[error(
        "values file {path}: ambiguous for model `{model}`, write group.name: {}",
        .names.join(", ")
    )]
    AmbiguousNames {
        /// the model
        model: String,
        /// the values file
        path: String,
        /// each name with its qualified forms
        names: Vec<String>,
    },
    /// Values given twice (as `name` and as `group.name`).
    #[error("values file {path}: given twice: {}", .names.join(", "))]
    DuplicateNames {
        /// the values file
        path: String,
        /// the names
        names: Vec<String>,
    },
    /// The manifest and the compiled kernels are of different declarations.
    #[error(
        "model `{model}`: the manifest is of declaration {manifest}, the compiled kernels of \
         {compiled}; regenerate and rebuild"
    )]
    Stale {
        /// the model
        model: String,
        /// the manifest's declaration hash
        manifest: String,
        /// the compiled kernels' declaration hash
        compiled: String,
    },
    /// A kernel failed (e.g. a mass matrix that is not positive definite).
    #[error("model `{model}`: {message}")]
    Kernel {
        /// the model
        model: String,
        /// the kernel's error
        message: String,
    },
}
