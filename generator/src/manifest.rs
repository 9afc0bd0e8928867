//! The manifest backend: a model's JSON manifest (`manifests/<model>.json`),
//! its groups in the kernels' order and every kernel's signature, read by
//! `kanegen eval` and by tools that call the kernels by name.

use crate::files::{GeneratedFile, Layout, GENERATOR_VERSION};
use crate::lowered::LoweredModel;
use crate::model::Group;
use serde::Serialize;

#[derive(Serialize)]
struct KernelManifest<'a> {
    name: &'a str,
    arguments: Vec<&'a str>,
    result: String,
    operations: usize,
    fallible: bool,
}

#[derive(Serialize)]
struct Manifest<'a> {
    model: &'a str,
    title: &'a str,
    source: &'a str,
    declaration_hash: &'a str,
    generator_version: &'a str,
    states: usize,
    groups: &'a [Group],
    kernels: Vec<KernelManifest<'a>>,
}

/// The model's manifest.
pub fn file(layout: &Layout, lowered: &LoweredModel<'_>) -> GeneratedFile {
    let model = lowered.model;
    let manifest = Manifest {
        model: &model.name,
        title: &model.title,
        source: &model.source,
        declaration_hash: &model.declaration_hash,
        generator_version: GENERATOR_VERSION,
        states: model.states,
        groups: &model.groups,
        kernels: lowered
            .signatures()
            .map(|s| KernelManifest {
                name: &s.name,
                arguments: s.args.iter().map(|a| a.name.as_str()).collect(),
                result: format!("{:?}", s.shape),
                operations: s.operations,
                fallible: s.fallible,
            })
            .collect(),
    };
    let json = serde_json::to_string_pretty(&manifest).unwrap_or_default() + "\n";
    GeneratedFile {
        path: layout.manifest(&model.name),
        contents: json,
    }
}
