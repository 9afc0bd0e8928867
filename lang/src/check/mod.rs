//! The checks: resolves every name of a parsed declaration, types every
//! expression (scalar or vector), checks connectivity (frames and points
//! reach the inertial frame, in declaration order), counts (no more speeds
//! than coordinates, dependent speeds against constraints, one kinematic
//! equation per coordinate and per first-order state), use (every
//! constraint force, constraint torque and auxiliary speed applied, every
//! constraint torque seen by an auxiliary angular velocity) and the literal values (masses, inertias, the kinematic map),
//! and produces the [`ir::Model`] the interpreter builds.
//!
//! Split by what each part does (the layout of serde_derive's internals):
//! [`names`] (pass 1: every declaration; lookups), [`types`] (expressions),
//! [`items`] (pass 2: one function per statement kind; the kinematic
//! equations and their shorthands in [`kinematics`]), [`uses`] (the
//! counts and uses that need every statement) and [`validate`] (literal
//! values and the structure of the kinematic map). [`check`] runs them in
//! that order.
//!
//! Errors are collected rather than stopping at the first, and combined into
//! one `syn::Error`; each is spanned on the offending tokens and says what to
//! do.

mod implicit;
mod items;
mod kinematics;
mod names;
mod rotor;
mod types;
mod uses;
mod validate;

use crate::ast::{self, ConstraintLoad, Expr, Item, Sp};
use crate::ir::{self, Scalar, ScalarKind};
use proc_macro2::{Span, TokenStream, TokenTree};
use std::collections::HashMap;

/// A `syn::Error` underlining the tokens from `sp.lo` to `sp.hi`.
pub fn error(sp: Sp, msg: impl std::fmt::Display) -> syn::Error {
    let mut ts = TokenStream::new();
    ts.extend([
        TokenTree::Ident(proc_macro2::Ident::new("lo", sp.lo)),
        TokenTree::Ident(proc_macro2::Ident::new("hi", sp.hi)),
    ]);
    syn::Error::new_spanned(ts, msg)
}

fn err_at(span: Span, msg: impl std::fmt::Display) -> syn::Error {
    syn::Error::new(span, msg)
}

/// What a name is.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Kind {
    Frame(usize),
    Point(usize),
    Scalar(ScalarKind, usize),
    /// `r_dot`, `r_ddot` of a specified function `r`: (slot, 1 or 2).
    SpecifiedRate(usize, u8),
    /// The derivative of a speed (an unknown of the equations).
    SpeedRate,
    Body,
    Particle,
    Output,
    /// A `let` definition: (slot in `Checker::lets`).
    Let(usize),
    /// A `rotor`.
    Rotor,
    /// A rotor's flapping coordinate or its rate.
    Flapping,
}

fn kind_name(k: Kind) -> &'static str {
    match k {
        Kind::Frame(_) => "a frame",
        Kind::Point(_) => "a point",
        Kind::Scalar(ScalarKind::Parameter, _) => "a parameter",
        Kind::Scalar(ScalarKind::Input, _) => "an input",
        Kind::Scalar(ScalarKind::Coordinate, _) => "a coordinate",
        Kind::Scalar(ScalarKind::Speed, _) => "a speed",
        Kind::Scalar(ScalarKind::Specified, _) => "a specified function",
        Kind::Scalar(ScalarKind::AuxiliarySpeed, _) => "an auxiliary speed",
        Kind::Scalar(ScalarKind::ConstraintForce, _) => "a constraint force",
        Kind::Scalar(ScalarKind::ConstraintTorque, _) => "a constraint torque",
        Kind::Scalar(ScalarKind::State, _) => "a first-order state",
        Kind::Scalar(ScalarKind::Rotor, _) => "a mounted rotor's quantity",
        Kind::Scalar(ScalarKind::Implicit, _) => "an implicit unknown",
        Kind::SpecifiedRate(_, 1) => "the rate of a specified function",
        Kind::SpecifiedRate(..) => "the acceleration of a specified function",
        Kind::SpeedRate => "the derivative of a speed",
        Kind::Body => "a body",
        Kind::Particle => "a particle",
        Kind::Output => "an output",
        Kind::Let(_) => "a `let` definition",
        Kind::Rotor => "a rotor",
        Kind::Flapping => "a rotor's flapping coordinate or rate",
    }
}

/// Whether a kind lives in the geometry namespace (frames, points, bodies,
/// particles) rather than the scalar one.
fn geometric(k: Kind) -> bool {
    matches!(
        k,
        Kind::Frame(_) | Kind::Point(_) | Kind::Body | Kind::Particle | Kind::Rotor
    )
}

struct Entry {
    kind: Kind,
    /// Where it is declared.
    span: Span,
    /// The statement that declares it.
    item: usize,
}

/// Where an expression is: what it may refer to.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Phase {
    /// Frames, points and bodies (phase 2): frames and points must be
    /// declared earlier, and only declared velocities are available.
    Declarations(usize),
    /// Kinematic equations (phase 3): only declared velocities.
    Kinematics,
    /// Loads, constraints, outputs: everything.
    Late,
}

struct Checker {
    /// (geometry namespace?, name) → its declaration.
    names: HashMap<(bool, String), Entry>,
    errors: Vec<syn::Error>,
    scalars: Vec<Scalar>,
    frames: usize,
    points: usize,
    /// Frames whose angular velocity is declared all the way to N.
    frame_declared_rate: Vec<bool>,
    /// Points whose velocity is declared.
    point_declared_velocity: Vec<bool>,
    /// Auxiliary speeds used in an `auxiliary velocity`, by slot.
    aux_used: Vec<usize>,
    in_aux_velocity: bool,
    inertial: String,
    /// `let` definitions (inlined where they are named) and whether each is used.
    lets: Vec<(Expr, bool)>,
    /// The definitions being expanded (to reject one that names itself).
    let_stack: Vec<usize>,
    /// Baked parameter values by slot (literal values for the validation).
    baked: HashMap<usize, f64>,
}

/// The first token of a statement.
pub(super) fn keyword(item: &Item) -> Span {
    match item {
        Item::Name(k, _)
        | Item::Title(k, _)
        | Item::Inertial { kw: k, .. }
        | Item::Parameter(k, _)
        | Item::Input(k, _)
        | Item::Coordinates(k, _)
        | Item::Speeds(k, _)
        | Item::Specified(k, _)
        | Item::AuxiliarySpeeds(k, _)
        | Item::ConstraintForces(k, _)
        | Item::ConstraintTorques(k, _)
        | Item::States(k, _)
        | Item::ConstraintTorque(ConstraintLoad { kw: k, .. })
        | Item::AuxiliaryAngularVelocity(k, _, _)
        | Item::Frame(ast::FrameDecl { kw: k, .. })
        | Item::Point(ast::PointDecl { kw: k, .. })
        | Item::Body { kw: k, .. }
        | Item::Particle { kw: k, .. }
        | Item::Rotor { kw: k, .. }
        | Item::Implicit { kw: k, .. }
        | Item::Kinematics(k, _)
        | Item::Gravity(k, _)
        | Item::Force(k, _, _)
        | Item::Torque(k, _, _)
        | Item::ConstraintForce(ConstraintLoad { kw: k, .. })
        | Item::MotionConstraint(k, _, _)
        | Item::ConfigurationConstraint(k, _, _)
        | Item::DependentSpeeds(k, _)
        | Item::AuxiliaryVelocity(k, _, _)
        | Item::Ejection { kw: k, .. }
        | Item::Impulse(k, _, _)
        | Item::Let(k, _, _) => k.span(),
        Item::Output(d, _) => d.name.span(),
    }
}

impl Checker {
    fn new() -> Checker {
        Checker {
            names: HashMap::new(),
            errors: Vec::new(),
            scalars: Vec::new(),
            frames: 1,
            points: 1,
            frame_declared_rate: vec![true],
            point_declared_velocity: vec![true],
            aux_used: Vec::new(),
            in_aux_velocity: false,
            inertial: String::from("N"),
            lets: Vec::new(),
            let_stack: Vec::new(),
            baked: HashMap::new(),
        }
    }

    /// Whether a scalar slot is a generalized speed.
    fn is_speed(&self, slot: usize) -> bool {
        self.scalars
            .iter()
            .any(|s| s.slot == slot && s.kind == ScalarKind::Speed)
    }

    fn push(&mut self, e: syn::Error) {
        self.errors.push(e);
    }
}

/// Checks a parsed declaration and resolves it into the model the
/// interpreter builds.
pub fn check(model: &ast::Model) -> Result<ir::Model, syn::Error> {
    let mut c = Checker::new();
    let decl = names::declare_all(&mut c, model);
    uses::speed_count(&mut c, &decl);
    let mut st = items::Statements::new(decl.coordinates.len() + decl.states.len());
    for (i, item) in model.items.iter().enumerate() {
        st.item(&mut c, &decl, i, item);
    }
    uses::every_statement(&mut c, &decl, &st, model);
    rotor_alone(&mut c, &st, model);
    validate::kinematic_map(&mut c, &decl, &st);

    let required =
        "a declaration starts with `name <module>;`, `title \"…\";` and `inertial N, origin O;`";
    let mut errors = std::mem::take(&mut c.errors).into_iter();
    if let Some(mut first) = errors.next() {
        for e in errors {
            first.combine(e);
        }
        return Err(first);
    }
    let rotor = st.rotors.pop();
    let inertial = match (decl.inertial, &rotor) {
        (Some((f, o)), _) => Some((f.to_string(), o.to_string())),
        // a rotor alone has no frames of its own
        (None, Some(_)) => Some(("N".to_string(), "O".to_string())),
        (None, None) => None,
    };
    let (Some(name), Some(title), Some((frame, origin))) = (decl.name, decl.title, inertial) else {
        return Err(err_at(Span::call_site(), required));
    };
    let mut kinematics = Vec::new();
    for (i, (k, given)) in st.kin.into_iter().zip(st.kin_given).enumerate() {
        match k {
            // a quaternion's Euler parameter: the engine sets its rate
            Some(_) if given.is_some() => {}
            Some(s) => kinematics.push((i, s)),
            None => {
                return Err(err_at(
                    Span::call_site(),
                    "internal: a kinematic equation is missing",
                ))
            }
        }
    }
    Ok(ir::Model {
        name: name.to_string(),
        title: title.value(),
        inertial: frame,
        origin,
        scalars: c.scalars,
        output_units: decl.output_units,
        params: decl.params,
        inputs: decl.inputs,
        steps: st.steps,
        kinematics,
        loads: st.loads,
        closing: st.closing,
        constants: Vec::new(),
        rotor,
        mount: st.mounts.pop(),
        implicits: st.implicits,
    })
}

/// One rotor per declaration; a rotor without a `hub` is declared alone
/// (no frames, points, bodies, coordinates or loads beside it).
fn rotor_alone(c: &mut Checker, st: &items::Statements<'_>, model: &ast::Model) {
    let mut rotors = model.items.iter().filter_map(|it| match it {
        Item::Rotor { kw, .. } => Some(kw.span()),
        _ => None,
    });
    if rotors.next().is_none() {
        return;
    }
    for extra in rotors {
        c.push(err_at(
            extra,
            "a declaration holds one rotor so far: declare each rotor in its own model",
        ));
    }
    // a rotor with a `hub` is mounted on the vehicle (`rotor::check_mounted`)
    if model.items.iter().any(|it| match it {
        Item::Rotor { fields, .. } => rotor::mounted(fields),
        _ => false,
    }) {
        return;
    }
    let coupled = model.items.iter().find(|it| {
        matches!(
            it,
            Item::Frame(_)
                | Item::Point(_)
                | Item::Body { .. }
                | Item::Particle { .. }
                | Item::Coordinates(..)
                | Item::Speeds(..)
                | Item::States(..)
                | Item::Gravity(..)
                | Item::Force(..)
                | Item::Torque(..)
        )
    });
    if let Some(it) = coupled {
        c.push(err_at(
            keyword(it),
            "a rotor is declared alone so far: its coupling to frames, bodies and loads is not in the language yet (declare the rotor in a model of its own)",
        ));
    }
    let _ = st;
}
