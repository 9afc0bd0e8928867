//! Name resolution: the declarations of pass 1 (every name with its kind
//! and the statement declaring it, scalar slots in kernel order), lookups
//! with "did you mean" suggestions, and the order rule of the declarations
//! (frames and points used only after they are declared).

use super::{err_at, geometric, kind_name, Checker, Entry, Kind, Phase};
use crate::ast::{self, Decl, Item};
use crate::ir::{Axis, Param, Scalar, ScalarKind};
use proc_macro2::Span;
use syn::Ident;

impl Checker {
    pub(super) fn declare(&mut self, ident: &Ident, kind: Kind, item: usize) {
        self.declare_name(ident.to_string(), ident.span(), kind, item);
    }

    pub(super) fn declare_name(&mut self, key: String, span: Span, kind: Kind, item: usize) {
        if key == "pi" || key == "t" {
            let what = if key == "pi" {
                "the constant π"
            } else {
                "time"
            };
            self.push(err_at(
                span,
                format!("`{key}` is reserved ({what}): choose another name"),
            ));
            return;
        }
        let ns = geometric(kind);
        if let Some(first) = self.names.get(&(ns, key.clone())) {
            let mut e = err_at(
                span,
                format!(
                    "`{key}` is already declared as {}: every {} name is declared once (rename one of them)",
                    kind_name(first.kind),
                    if ns { "frame, point or body" } else { "scalar" }
                ),
            );
            e.combine(err_at(
                first.span,
                format!("`{key}` is first declared here"),
            ));
            self.push(e);
            return;
        }
        self.names.insert((ns, key), Entry { kind, span, item });
    }

    pub(super) fn new_scalar(&mut self, kind: ScalarKind, d: &Decl, item: usize) -> usize {
        let slot = self.scalars.last().map_or(0, |s| {
            s.slot
                + if s.kind == ScalarKind::Specified {
                    3
                } else {
                    1
                }
        });
        self.declare(&d.name, Kind::Scalar(kind, slot), item);
        if kind == ScalarKind::Specified {
            let n = d.name.to_string();
            for (suffix, k) in [("_dot", 1u8), ("_ddot", 2u8)] {
                self.declare_name(
                    format!("{n}{suffix}"),
                    d.name.span(),
                    Kind::SpecifiedRate(slot, k),
                    item,
                );
            }
        }
        if kind == ScalarKind::Speed {
            self.declare_name(
                format!("{}_dot", d.name),
                d.name.span(),
                Kind::SpeedRate,
                item,
            );
        }
        self.scalars.push(Scalar {
            kind,
            name: d.name.to_string(),
            unit: d.unit.as_ref().map(syn::LitStr::value),
            slot,
        });
        slot
    }

    /// The closest declared name, for "did you mean".
    pub(super) fn suggest(&self, name: &str, geometry: bool) -> Option<&str> {
        if name.chars().count() < 2 {
            return None;
        }
        let mut best: Option<(usize, &str)> = None;
        for (ns, k) in self.names.keys() {
            if *ns != geometry {
                continue;
            }
            let d = distance(name, k);
            let better = match best {
                None => true,
                Some((bd, bk)) => d < bd || (d == bd && k.as_str() < bk),
            };
            if better {
                best = Some((d, k));
            }
        }
        let limit = (name.chars().count() / 3).max(1);
        best.filter(|(d, _)| *d <= limit).map(|(_, k)| k)
    }

    pub(super) fn unknown(&mut self, ident: &Ident, what: &str, geometry: bool) {
        let n = ident.to_string();
        for suffix in ["_ddot", "_dot"] {
            if let Some(base) = n.strip_suffix(suffix) {
                if base.is_empty() {
                    continue;
                }
                let msg = match self.names.get(&(false, base.to_string())).map(|e| e.kind) {
                    Some(k) => format!(
                        "`{n}` would be a rate of the specified function `{base}`, but `{base}` is {}: \
                         only specified functions have `_dot`/`_ddot` names (declare `specified {base};` \
                         if it is a prescribed function of time)",
                        kind_name(k)
                    ),
                    None => format!(
                        "unknown name `{n}`: it is a rate of a specified function, but `{base}` is never \
                         declared: declare `specified {base};`"
                    ),
                };
                self.push(err_at(ident.span(), msg));
                return;
            }
        }
        let hint = match self.suggest(&n, geometry) {
            Some(s) => format!(" (did you mean `{s}`?)"),
            None => String::new(),
        };
        let how = match what {
            "a frame" => format!("declare the frame with `frame {n} = rotate(…);` (or `sequence`, `dcm`)"),
            "a point" => format!("declare the point with `point {n} = O + …;` (or `with velocity …`)"),
            "a coordinate" => String::from("declare it in `coordinates …;`"),
            "a coordinate or state" => String::from(
                "declare it in `coordinates …;` (or `state …;` for a first-order state with \
                 `dot(x) = …`)",
            ),
            "a constraint torque" => String::from("declare it in `constraint torques …;`"),
            "a speed" => String::from("declare it in `speeds …;`"),
            "a constraint force" => String::from("declare it in `constraint forces …;`"),
            _ => format!(
                "declare it (`parameter {n};`, `input {n};`, `coordinates {n};`, `specified {n};`, …)"
            ),
        };
        self.push(err_at(
            ident.span(),
            format!("unknown name `{n}`{hint}: {how}"),
        ));
    }

    /// Looks a name up in its expected namespace first (`geometry`), then in
    /// the other (so that the caller can say it is of the wrong kind).
    pub(super) fn lookup(
        &mut self,
        ident: &Ident,
        what: &str,
        geometry: bool,
    ) -> Option<(Kind, usize)> {
        let n = ident.to_string();
        let found = self
            .names
            .get(&(geometry, n.clone()))
            .or_else(|| self.names.get(&(!geometry, n)));
        match found {
            Some(e) => Some((e.kind, e.item)),
            None => {
                self.unknown(ident, what, geometry);
                None
            }
        }
    }

    pub(super) fn frame(&mut self, ident: &Ident, phase: Phase) -> Option<usize> {
        self.geometry(ident, phase, "frame", |k| match k {
            Kind::Frame(i) => Some(i),
            _ => None,
        })
    }

    pub(super) fn point(&mut self, ident: &Ident, phase: Phase) -> Option<usize> {
        self.geometry(ident, phase, "point", |k| match k {
            Kind::Point(i) => Some(i),
            _ => None,
        })
    }

    /// A frame or point by name (`index` picks its kind's index): in the
    /// declarations it must be declared before the statement using it.
    pub(super) fn geometry(
        &mut self,
        ident: &Ident,
        phase: Phase,
        what: &str,
        index: fn(Kind) -> Option<usize>,
    ) -> Option<usize> {
        let (kind, item) = self.lookup(ident, &format!("a {what}"), true)?;
        let Some(i) = index(kind) else {
            self.push(err_at(
                ident.span(),
                format!(
                    "`{ident}` is {}, but a {what} is expected here",
                    kind_name(kind)
                ),
            ));
            return None;
        };
        if let Phase::Declarations(cur) = phase {
            if i != 0 && item >= cur {
                self.push(err_at(
                    ident.span(),
                    format!(
                        "{what} `{ident}` is used before it is declared, so it is not connected to the \
                         inertial frame {} here: declare `{ident}` earlier",
                        self.inertial
                    ),
                ));
                return None;
            }
        }
        Some(i)
    }

    pub(super) fn axis(&mut self, ident: &Ident) -> Option<Axis> {
        match ident.to_string().as_str() {
            "x" => Some(Axis::X),
            "y" => Some(Axis::Y),
            "z" => Some(Axis::Z),
            _ => {
                self.push(err_at(
                    ident.span(),
                    format!("`{ident}` is not an axis: use `x`, `y` or `z`"),
                ));
                None
            }
        }
    }
}

/// Levenshtein distance (for suggestions).
pub(super) fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev.get(j).copied().unwrap_or(0) + usize::from(ca != *cb);
            let del = prev.get(j + 1).copied().unwrap_or(0) + 1;
            let ins = cur.get(j).copied().unwrap_or(0) + 1;
            cur.push(sub.min(del).min(ins));
        }
        prev = cur;
    }
    prev.last().copied().unwrap_or(0)
}

/// What pass 1 found: the singletons, the kernels' parameters and inputs,
/// and the declarations later passes count against.
pub(super) struct Declared<'a> {
    pub(super) name: Option<&'a Ident>,
    pub(super) title: Option<&'a syn::LitStr>,
    pub(super) inertial: Option<(&'a Ident, &'a Ident)>,
    pub(super) params: Vec<Param>,
    pub(super) inputs: Vec<Param>,
    pub(super) output_units: Vec<(String, String)>,
    pub(super) coordinates: Vec<&'a Decl>,
    pub(super) speeds: Vec<&'a Decl>,
    pub(super) coordinates_kw: Option<&'a Ident>,
    /// Auxiliary speeds, constraint forces and torques with their slots.
    pub(super) aux: Vec<(&'a Decl, usize)>,
    pub(super) cforces: Vec<(&'a Decl, usize)>,
    pub(super) ctorques: Vec<(&'a Decl, usize)>,
    /// First-order states, in order (after the coordinates in `q`).
    pub(super) states: Vec<&'a Decl>,
    /// The frames but the inertial one, in order (`Kind::Frame(k)` is
    /// `frames[k - 1]`).
    pub(super) frames: Vec<&'a ast::FrameDecl>,
}

/// Pass 1: every declaration, in the slot order of the kernels (parameters
/// and inputs, coordinates and speeds, the other scalars, then frames,
/// points, bodies, `let`s and outputs).
pub(super) fn declare_all<'a>(c: &mut Checker, model: &'a ast::Model) -> Declared<'a> {
    let mut d = Declared {
        name: None,
        title: None,
        inertial: None,
        params: Vec::new(),
        inputs: Vec::new(),
        output_units: Vec::new(),
        coordinates: Vec::new(),
        speeds: Vec::new(),
        coordinates_kw: None,
        aux: Vec::new(),
        cforces: Vec::new(),
        ctorques: Vec::new(),
        states: Vec::new(),
        frames: Vec::new(),
    };
    for (i, item) in model.items.iter().enumerate() {
        singleton_or_kernel_scalar(c, &mut d, i, item);
    }
    for (i, item) in model.items.iter().enumerate() {
        match item {
            Item::Coordinates(kw, ds) => {
                d.coordinates_kw.get_or_insert(kw);
                for x in ds {
                    c.new_scalar(ScalarKind::Coordinate, x, i);
                    d.coordinates.push(x);
                }
            }
            Item::Speeds(_, ds) => {
                for x in ds {
                    c.new_scalar(ScalarKind::Speed, x, i);
                    d.speeds.push(x);
                }
            }
            _ => {}
        }
    }
    for (i, item) in model.items.iter().enumerate() {
        match item {
            Item::Specified(_, ds) => {
                for x in ds {
                    c.new_scalar(ScalarKind::Specified, x, i);
                }
            }
            Item::AuxiliarySpeeds(_, ds) => {
                for x in ds {
                    let s = c.new_scalar(ScalarKind::AuxiliarySpeed, x, i);
                    d.aux.push((x, s));
                }
            }
            Item::ConstraintForces(_, ds) => {
                for x in ds {
                    let s = c.new_scalar(ScalarKind::ConstraintForce, x, i);
                    d.cforces.push((x, s));
                }
            }
            Item::ConstraintTorques(_, ds) => {
                for x in ds {
                    let s = c.new_scalar(ScalarKind::ConstraintTorque, x, i);
                    d.ctorques.push((x, s));
                }
            }
            _ => {}
        }
    }
    // the first-order states after every coordinate (the engine's `q`)
    for (i, item) in model.items.iter().enumerate() {
        if let Item::States(_, ds) = item {
            for x in ds {
                c.new_scalar(ScalarKind::State, x, i);
                d.states.push(x);
            }
        }
    }
    for (i, item) in model.items.iter().enumerate() {
        geometry_or_definition(c, &mut d, i, item);
    }
    c.frame_declared_rate.resize(c.frames, false);
    c.point_declared_velocity.resize(c.points, false);
    d
}

/// `name`, `title`, `inertial`, parameters and inputs.
fn singleton_or_kernel_scalar<'a>(c: &mut Checker, d: &mut Declared<'a>, i: usize, item: &'a Item) {
    match item {
        Item::Name(kw, n) => {
            if d.name.is_some() {
                c.push(err_at(kw.span(), "`name` is given twice: keep one"));
            } else {
                d.name = Some(n);
            }
        }
        Item::Title(kw, t) => {
            if d.title.is_some() {
                c.push(err_at(kw.span(), "`title` is given twice: keep one"));
            } else if t.value().contains('\n') {
                c.push(err_at(
                    t.span(),
                    "the title is one line: remove the line breaks",
                ));
            } else {
                d.title = Some(t);
            }
        }
        Item::Inertial { kw, frame, origin } => {
            if d.inertial.is_some() {
                c.push(err_at(
                    kw.span(),
                    "`inertial` is given twice: a model has one inertial frame",
                ));
            } else {
                d.inertial = Some((frame, origin));
                c.inertial = frame.to_string();
                c.declare(frame, Kind::Frame(0), i);
                c.declare(origin, Kind::Point(0), i);
            }
        }
        Item::Parameter(_, ds) => {
            for (x, baked) in ds {
                let slot = c.new_scalar(ScalarKind::Parameter, x, i);
                if let Some(b) = baked {
                    c.baked.insert(slot, b.value);
                }
                d.params.push(Param {
                    name: x.name.to_string(),
                    unit: x.unit.as_ref().map(syn::LitStr::value),
                    baked: baked.as_ref().map(|n| n.value),
                });
            }
        }
        Item::Input(_, ds) => {
            for x in ds {
                c.new_scalar(ScalarKind::Input, x, i);
                d.inputs.push(Param {
                    name: x.name.to_string(),
                    unit: x.unit.as_ref().map(syn::LitStr::value),
                    baked: None,
                });
            }
        }
        _ => {}
    }
}

/// Frames, points, bodies, particles, `let`s and outputs.
fn geometry_or_definition<'a>(c: &mut Checker, d: &mut Declared<'a>, i: usize, item: &'a Item) {
    match item {
        Item::Frame(frame) => {
            let k = c.frames;
            c.frames += 1;
            c.declare(&frame.name, Kind::Frame(k), i);
            d.frames.push(frame);
        }
        Item::Point(ast::PointDecl { name, .. }) => {
            let k = c.points;
            c.points += 1;
            c.declare(name, Kind::Point(k), i);
        }
        Item::Body { name, .. } => c.declare(name, Kind::Body, i),
        Item::Particle { name, .. } => c.declare(name, Kind::Particle, i),
        Item::Rotor { name, fields, .. } => {
            c.declare(name, Kind::Rotor, i);
            super::rotor::declare(c, i, fields);
        }
        Item::Implicit { name, .. } => {
            let d = ast::Decl {
                name: name.clone(),
                unit: None,
            };
            c.new_scalar(ScalarKind::Implicit, &d, i);
        }
        Item::Let(_, n, e) => {
            let slot = c.lets.len();
            c.lets.push((e.clone(), false));
            c.declare(n, Kind::Let(slot), i);
        }
        Item::Output(x, _) => {
            c.declare(&x.name, Kind::Output, i);
            if let Some(u) = &x.unit {
                d.output_units.push((x.name.to_string(), u.value()));
            }
        }
        _ => {}
    }
}
