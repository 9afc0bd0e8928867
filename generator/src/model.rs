//! A model ready for emission: its expression context, its kernels and its
//! manifest entries. The mechanics and rotor layers produce these; the
//! code-generation layer writes them.

use crate::emit::{CompositeSpec, KernelSpec};
use crate::expr::{Context, Expr, Symbol};
use serde::Serialize;

/// A named group of kernel inputs or outputs, listed in the manifest in
/// the order the kernels take them.
#[derive(Clone, Debug, Serialize)]
pub struct Signal {
    /// Name as declared.
    pub name: String,
    /// Unit, where declared.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    /// The value, for a parameter baked into the kernels at generation time.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub value: Option<f64>,
}

impl Signal {
    /// A signal with its name and unit (no baked value).
    pub fn new(name: impl Into<String>, unit: Option<String>) -> Signal {
        Signal {
            name: name.into(),
            unit,
            value: None,
        }
    }
}

/// A manifest section: e.g. `"q"` with its coordinate names in order.
#[derive(Clone, Debug, Serialize)]
pub struct Group {
    /// Section name (also the kernel argument name where it is one).
    pub name: String,
    /// What it is.
    pub description: String,
    /// Its members, in order.
    pub members: Vec<Signal>,
}

/// A derived model.
pub struct Model {
    /// Module name (snake case): `generated/src/<name>.rs`.
    pub name: String,
    /// One-line description.
    pub title: String,
    /// The declaration it comes from, e.g. `models/src/rigid_body.rs`.
    pub source: String,
    /// A fingerprint of the declaration (changes when the declaration does).
    pub declaration_hash: String,
    /// The expression arena holding every kernel's outputs.
    pub ctx: Context,
    /// Number of first-order states (for the `generate` report).
    pub states: usize,
    /// Manifest sections (coordinates, speeds, parameters, inputs, outputs…).
    pub groups: Vec<Group>,
    /// Kernels to emit, in order.
    pub kernels: Vec<KernelSpec>,
    /// Kernels made by calling others (emitted after `kernels`).
    pub composites: Vec<CompositeSpec>,
    /// The mechanics it was declared with, for the equations report
    /// (`None` for models not built by [`crate::mechanics::System::into_model`]).
    pub mechanics: Option<Mechanics>,
}

/// A named part of a declaration and a line about it (frames, points).
#[derive(Clone, Debug)]
pub struct Described {
    /// Its name as declared.
    pub name: String,
    /// What it is (parent, rotation, offset…), as text.
    pub about: String,
}

/// A body of the declaration.
#[derive(Clone, Debug)]
pub struct BodySummary {
    /// Its name.
    pub name: String,
    /// Its mass (parameters baked as in the kernels).
    pub mass: Expr,
    /// Its mass centre's point name.
    pub centre: String,
    /// Its frame's name.
    pub frame: String,
}

/// One row of the partial-velocity table: a point's partial velocities or a
/// frame's partial angular velocities, one 3-vector per independent speed.
#[derive(Clone, Debug)]
pub struct PartialRow {
    /// e.g. `v of P` or `ω of B`.
    pub label: String,
    /// The frame whose basis the components are in.
    pub basis: String,
    /// Components per speed, in the order of [`Mechanics::speeds`].
    pub columns: Vec<[Expr; 3]>,
}

/// What a Kane model was declared with, captured at `into_model` time (in
/// the model's context, parameters baked as in the kernels).
#[derive(Clone, Debug)]
pub struct Mechanics {
    /// Frames.
    pub frames: Vec<Described>,
    /// Points.
    pub points: Vec<Described>,
    /// Bodies.
    pub bodies: Vec<BodySummary>,
    /// The speeds the partial velocities are taken with respect to.
    pub speeds: Vec<Symbol>,
    /// Partial velocities of the mass centres, partial angular velocities
    /// of the body frames.
    pub partials: Vec<PartialRow>,
}

/// FNV-1a 64-bit hash, as hex: a stable fingerprint of a declaration's text.
pub fn fingerprint(text: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{h:016x}")
}

impl Model {
    /// A specialisation of this model in which each symbol `from` of the
    /// pairs is identified with the symbol `to` (e.g. the symmetric aircraft
    /// from the general one: the right wing's extensions are the left's).
    /// The `from` symbols disappear from every kernel's arguments and from
    /// the manifest; the kernels are otherwise the same expressions.
    pub fn specialise(
        mut self,
        name: &str,
        title: &str,
        identify: &[(&str, &str)],
    ) -> Result<Model, crate::Error> {
        let error = |message: String| crate::Error::Model {
            model: name.to_string(),
            message,
        };
        let mut map = std::collections::HashMap::new();
        let mut removed = Vec::new();
        for (from, to) in identify {
            let f = self.ctx.find_symbol(from).ok_or_else(|| {
                error(format!("`{from}` is not a symbol of model `{}`", self.name))
            })?;
            let t = self
                .ctx
                .find_symbol(to)
                .ok_or_else(|| error(format!("`{to}` is not a symbol of model `{}`", self.name)))?;
            let te = self.ctx.sym(t);
            map.insert(f, te);
            removed.push(f);
        }
        for k in &mut self.kernels {
            k.outputs = self.ctx.subst_many(&k.outputs, &map);
            k.guards = self.ctx.subst_many(&k.guards, &map);
            for a in &mut k.args {
                a.symbols.retain(|s| !removed.contains(s));
            }
        }
        let removed_names: Vec<String> = removed
            .iter()
            .map(|&s| self.ctx.symbol_name(s).to_string())
            .collect();
        for g in &mut self.groups {
            g.members.retain(|m| !removed_names.contains(&m.name));
        }
        self.name = name.into();
        self.title = title.into();
        Ok(self)
    }
}
