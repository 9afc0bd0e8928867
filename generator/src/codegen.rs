//! Orchestration, the one place where models become files: each model is
//! lowered once ([`LoweredModel`]), every backend turns it into its files —
//! Rust module ([`crate::rust`]), manifest ([`crate::manifest`]), CasADi
//! module ([`crate::casadi`]), C entry points and header ([`crate::c_abi`])
//! — and the crate-level files (crate root, support module, registry
//! ([`crate::registry`]), shared C ABI module and headers) are added from the
//! model names, giving the [`FileSet`] that [`crate::files::check`] compares
//! with the disk and [`crate::files::write`] writes all or nothing.
//!
//! Two destinations, one pipeline ([`Layout`]):
//! - [`generate_all`]: the registered models into this repository's
//!   committed `kanegen-kernels` crate (`generated/`), plus
//!   `docs/rotor-equations.md`;
//! - [`standalone_crate`]: any models into a self-contained `#![no_std]`
//!   crate of its own (`Cargo.toml` depending on registry crates only).
//!
//! Output is a pure function of the models: no timestamps, no paths of the
//! machine, no hash-map iteration order.

use crate::emit::EmitError;
use crate::files::{FileSet, Layout};
use crate::lowered::LoweredModel;
use crate::model::Model;
use std::time::{Duration, Instant};

use crate::files::GeneratedFile;

/// Builds a model (its derivation).
pub type BuildFn = fn() -> Result<Model, crate::Error>;

/// One entry of a model registry.
#[derive(Clone, Copy)]
pub struct ModelEntry {
    /// Module name of the model.
    pub name: &'static str,
    /// One line about it.
    pub about: &'static str,
    /// Derives it.
    pub build: BuildFn,
}

/// Figures for one generated model (the rows `generate` prints).
#[derive(Clone, Debug)]
pub struct ModelReport {
    /// Model name.
    pub name: String,
    /// First-order states.
    pub states: usize,
    /// Operations after CSE, summed over the model's kernels.
    pub ops: usize,
    /// Operations per kernel.
    pub kernel_ops: Vec<(String, usize)>,
    /// Time to derive (build the model).
    pub derive_time: Duration,
    /// Time to lower and emit.
    pub emit_time: Duration,
}

/// Every file one lowered model gives, in a fixed order: Rust module (first),
/// manifest, CasADi module, C entry points, C header, SymPy module, nalgebra
/// views. (The equations report, which adds to the model's context, comes
/// after: [`report_file`].)
pub fn model_files(layout: &Layout, lowered: &LoweredModel<'_>) -> Vec<GeneratedFile> {
    vec![
        crate::rust::model_module(layout, lowered, crate::registry::entry(lowered)),
        crate::manifest::file(layout, lowered),
        crate::casadi::module(layout, lowered),
        crate::c_abi::model_rs(layout, lowered),
        crate::c_abi::model_h(layout, lowered),
        crate::sympy::module(layout, lowered.model),
        crate::nalgebra_views::model_rs(layout, lowered.model),
        crate::batch::model_rs(layout, lowered),
    ]
}

/// A model's equations report, once its kernels are lowered (the report
/// derives W = ∂q̇/∂u in the model's context).
pub fn report_file(layout: &Layout, model: &mut Model) -> GeneratedFile {
    crate::report::file(layout, model)
}

/// The crate-level files, from the models' `(name, title)` in order: crate
/// root, registry, support module, shared C ABI module, umbrella and common
/// headers.
pub fn crate_files(layout: &Layout, models: &[(String, String)]) -> Vec<GeneratedFile> {
    let names: Vec<String> = models.iter().map(|(n, _)| n.clone()).collect();
    vec![
        crate::rust::lib_rs(layout, models),
        crate::registry::file(layout, &names),
        crate::rust::real_rs(layout),
        crate::c_abi::root_rs(layout, &names),
        crate::nalgebra_views::root_rs(layout, &names),
        crate::batch::root_rs(layout, &names),
        crate::c_abi::umbrella_h(layout, &names),
        crate::c_abi::common_h(layout),
    ]
}

/// What [`emit_model`] returns: the files, total operations, operations per kernel.
pub type EmittedModel = (Vec<GeneratedFile>, usize, Vec<(String, usize)>);

/// Emits one model into the committed crate's layout: its files (the Rust
/// module first) and its operation counts.
pub fn emit_model(model: &Model) -> Result<EmittedModel, EmitError> {
    let lowered = LoweredModel::new(model)?;
    Ok((
        model_files(&Layout::workspace(), &lowered),
        lowered.operations(),
        lowered.kernel_ops(),
    ))
}

/// One generation: the file set and a report per model.
#[derive(Clone, Debug)]
pub struct Generation {
    /// Every file, with the directories and reserved paths to judge orphans.
    pub files: FileSet,
    /// One report per generated model, in order.
    pub reports: Vec<ModelReport>,
}

/// Everything the generator produces for the `selected` models of the
/// `registry` in this repository: their files, the crate-level files of the
/// whole registry and `docs/rotor-equations.md`. The files of registered
/// models not selected are reserved (never orphans). `progress` is called
/// with each model's index and name before it is derived.
pub fn generate_all(
    registry: &[ModelEntry],
    selected: &[ModelEntry],
    progress: &mut dyn FnMut(usize, &str),
) -> Result<Generation, crate::Error> {
    let layout = Layout::workspace();
    let mut files = Vec::new();
    let mut reports = Vec::new();
    for (i, entry) in selected.iter().enumerate() {
        progress(i, entry.name);
        let t0 = Instant::now();
        let mut model = (entry.build)()?;
        let derive_time = t0.elapsed();
        let t1 = Instant::now();
        let lowered = LoweredModel::new(&model)?;
        files.extend(model_files(&layout, &lowered));
        let (ops, kernel_ops) = (lowered.operations(), lowered.kernel_ops());
        files.push(report_file(&layout, &mut model));
        let emit_time = t1.elapsed();
        reports.push(ModelReport {
            name: model.name.clone(),
            states: model.states,
            ops,
            kernel_ops,
            derive_time,
            emit_time,
        });
    }
    let titles: Vec<(String, String)> = registry
        .iter()
        .map(|e| (e.name.to_string(), e.about.to_string()))
        .collect();
    files.extend(crate_files(&layout, &titles));
    // the derived rotor equations, printed from the symbolic result
    files.push(crate::rotor::docs::file());
    let reserved = registry
        .iter()
        .filter(|e| !selected.iter().any(|s| s.name == e.name))
        .flat_map(|e| layout.model_paths(e.name))
        .collect();
    Ok(Generation {
        files: FileSet {
            files,
            dirs: layout.dirs(),
            reserved,
        },
        reports,
    })
}

/// Whether `name` can name a crate (and, with `-` as `_`, its library).
fn crate_name_error(name: &str) -> Option<&'static str> {
    let mut chars = name.chars();
    match chars.next() {
        None => Some("it is empty"),
        Some(c) if !c.is_ascii_alphabetic() => Some("it must begin with an ASCII letter"),
        _ if !chars.all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_') => {
            Some("it may hold only ASCII letters, digits, `-` and `_`")
        }
        _ => None,
    }
}

/// The `Cargo.toml` of a self-contained kernels crate.
fn cargo_toml(layout: &Layout, models: &[Model]) -> GeneratedFile {
    let mut s = String::new();
    for line in layout.crate_header().lines() {
        s.push_str("# ");
        s.push_str(line);
        s.push('\n');
    }
    let names: Vec<&str> = models.iter().map(|m| m.name.as_str()).collect();
    s.push_str(&format!(
        "\n[package]\n\
         name = \"{name}\"\n\
         version = \"0.1.0\"\n\
         edition = \"2021\"\n\
         description = \"Generated no_std flight-dynamics kernels of {models} (kanegen {version})\"\n\
         publish = false\n\n\
         [dependencies]\n\
         num-traits = {{ version = \"0.2\", default-features = false, features = [\"libm\"] }}\n\
         nalgebra = {{ version = \"0.35\", default-features = false, optional = true }}\n\
         wide = {{ version = \"1.7\", default-features = false, optional = true }}\n\n\
         [features]\n\
         # nalgebra views of every kernel (module `nalgebra`), still no_std.\n\
         nalgebra = [\"dep:nalgebra\"]\n\
         # batched kernels, several states per call (module `batch`), still no_std.\n\
         batch = [\"dep:wide\"]\n\
         # `extern \"C\"` entry points of every kernel (module `c_abi`, header\n\
         # `include/kanegen.h`); the only `unsafe` code of the crate.\n\
         c-abi = []\n",
        name = layout.crate_name,
        models = names.join(", "),
        version = crate::files::GENERATOR_VERSION,
    ));
    GeneratedFile {
        path: "Cargo.toml".into(),
        contents: s,
    }
}

/// A complete, self-contained `#![no_std]` kernels crate named `crate_name`
/// for `models`, its paths relative to the crate's directory: `Cargo.toml`
/// (depending on `num-traits` with `libm` only), `src/lib.rs`, a module per
/// model with its index constants, `src/real.rs` (`Real`, `KernelError`),
/// `src/registry.rs`, the C ABI (feature `c-abi`: `src/c_abi*`,
/// `include/`), `manifests/` and `casadi/`, all with do-not-edit headers.
/// Write it with [`crate::files::write`], check it with
/// [`crate::files::check`]. Models loaded from anywhere (registered or
/// declared in files) go through the same call.
pub fn standalone_crate(models: &mut [Model], crate_name: &str) -> Result<FileSet, crate::Error> {
    if let Some(reason) = crate_name_error(crate_name) {
        return Err(crate::Error::CrateName {
            name: crate_name.to_string(),
            reason,
        });
    }
    for (i, m) in models.iter().enumerate() {
        if models[..i].iter().any(|o| o.name == m.name) {
            return Err(crate::Error::DuplicateModel {
                name: m.name.clone(),
            });
        }
    }
    let layout = Layout::standalone(crate_name);
    let mut files = vec![cargo_toml(&layout, models)];
    for model in models.iter_mut() {
        let lowered = LoweredModel::new(model)?;
        files.extend(model_files(&layout, &lowered));
        files.push(report_file(&layout, model));
    }
    let titles: Vec<(String, String)> = models
        .iter()
        .map(|m| (m.name.clone(), m.title.clone()))
        .collect();
    files.extend(crate_files(&layout, &titles));
    Ok(FileSet {
        files,
        dirs: layout.dirs(),
        reserved: Default::default(),
    })
}
