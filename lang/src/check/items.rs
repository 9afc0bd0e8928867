//! Pass 2: one function per statement kind, in declaration order — frames,
//! points, bodies and particles (phase 2), kinematic equations (phase 3,
//! in `kinematics.rs`), gravity, loads, constraint forces and torques,
//! ejections, impulses and auxiliary (angular) velocities (phase 4),
//! constraints, dependent speeds and outputs (phase 5) — each typing its
//! expressions and producing its
//! part of the checked model. A `quaternion` frame gives its Euler
//! parameters' rates (the engine derives them; a stand-in with the same
//! speeds serves the structural checks).

use super::names::distance;
use super::names::Declared;
use super::types::{t_name, Geometry, T};
use super::{err_at, error, kind_name, validate, Checker, Kind, Phase};
use crate::ast::{self, BinOp, ConstraintLoad, Expr, Field, FrameDef, Item, Sp};
use crate::ir::{Closing, Load, Orientation, ScalarKind, Step, S, V};
use proc_macro2::Span;
use std::collections::HashMap;
use syn::Ident;

/// What pass 2 builds, and what the later checks count.
pub(super) struct Statements<'a> {
    pub(super) steps: Vec<Step>,
    /// The kinematic equation of each coordinate (then of each first-order
    /// state), and where it is.
    pub(super) kin: Vec<Option<S>>,
    pub(super) kin_first: Vec<Option<Span>>,
    /// The quaternion frame (its name) whose Euler parameter a coordinate
    /// is: its rate comes from the engine (`kin` holds a stand-in with the
    /// same speeds, for the structural checks).
    pub(super) kin_given: Vec<Option<String>>,
    /// Whether a coordinate's rate is from a `dot([…]) = …` shorthand.
    pub(super) kin_listed: Vec<bool>,
    /// Constraint torques applied (slots), with the frame they act on and
    /// its name's token.
    pub(super) applied_ct: Vec<(usize, usize, Span)>,
    /// Frames with an auxiliary angular velocity.
    pub(super) aux_angular: Vec<usize>,
    /// Each frame's parent (frame index → parent index), as declared.
    pub(super) parents: HashMap<usize, usize>,
    pub(super) loads: Vec<Load>,
    /// Bodies and particles in declaration order (the mechanics' body
    /// indices): name → (index, declared about a reference point?).
    body_index: HashMap<String, (usize, bool)>,
    pub(super) closing: Vec<Closing>,
    pub(super) applied_cf: Vec<usize>,
    pub(super) constraints: Vec<&'a Ident>,
    pub(super) dependent: Vec<&'a Ident>,
    pub(super) dependent_kw: Option<&'a Ident>,
    gravity_seen: bool,
    frame_k: usize,
    point_k: usize,
    /// The checked rotors (one at most is allowed, `check::rotor_alone`).
    pub(super) rotors: Vec<crate::ir::Rotor>,
    /// The checked mounted rotors (one at most).
    pub(super) mounts: Vec<crate::ir::Mount>,
    /// The checked `implicit` unknowns.
    pub(super) implicits: Vec<crate::ir::Implicit>,
}

impl<'a> Statements<'a> {
    pub(super) fn new(coordinates: usize) -> Statements<'a> {
        Statements {
            steps: Vec::new(),
            kin: (0..coordinates).map(|_| None).collect(),
            kin_first: vec![None; coordinates],
            kin_given: vec![None; coordinates],
            kin_listed: vec![false; coordinates],
            applied_ct: Vec::new(),
            aux_angular: Vec::new(),
            parents: HashMap::new(),
            loads: Vec::new(),
            body_index: HashMap::new(),
            closing: Vec::new(),
            applied_cf: Vec::new(),
            constraints: Vec::new(),
            dependent: Vec::new(),
            dependent_kw: None,
            gravity_seen: false,
            frame_k: 0,
            point_k: 0,
            rotors: Vec::new(),
            mounts: Vec::new(),
            implicits: Vec::new(),
        }
    }

    /// One statement (the declarations of pass 1 are skipped).
    pub(super) fn item(&mut self, c: &mut Checker, d: &Declared<'_>, i: usize, item: &'a Item) {
        let early = Phase::Declarations(i);
        let late = Phase::Late;
        match item {
            Item::Frame(frame) => self.frame(c, d, early, frame),
            Item::Point(point) => self.point(c, d, early, point),
            Item::Body { name, fields, .. } => self.body(c, early, name, fields),
            Item::Particle { name, fields, .. } => self.particle(c, early, name, fields),
            Item::Rotor { name, fields, .. } if super::rotor::mounted(fields) => {
                if let Some(m) = super::rotor::check_mounted(c, name, fields) {
                    self.mounts.push(m);
                }
            }
            Item::Implicit { name, fields, .. } => {
                if let Some(m) = super::implicit::check(c, name, fields) {
                    self.implicits.push(m);
                }
            }
            Item::Rotor { name, fields, .. } => {
                if let Some(r) = super::rotor::check(c, name, fields) {
                    self.rotors.push(r);
                }
            }
            Item::Kinematics(_, eqs) => self.kinematics(c, d, eqs),
            Item::Gravity(kw, e) => {
                if self.gravity_seen {
                    c.push(err_at(kw.span(), "`gravity` is given twice: keep one"));
                    return;
                }
                self.gravity_seen = true;
                if let Some(v) = c.vector(e, late) {
                    self.loads.push(Load::Gravity(v));
                }
            }
            Item::Force(_, at, e) => self.load(c, Geometry::Point, at, e, false, Load::Force),
            Item::Torque(_, on, e) => self.load(c, Geometry::Frame, on, e, false, Load::Torque),
            Item::ConstraintForce(load) => self.constraint_force(c, load),
            Item::Ejection {
                body,
                at,
                rate,
                velocity,
                ..
            } => self.ejection(c, body, at, rate, velocity),
            Item::Impulse(_, at, e) => self.load(c, Geometry::Point, at, e, false, Load::Impulse),
            Item::AuxiliaryVelocity(_, at, e) => {
                self.load(c, Geometry::Point, at, e, true, Load::AuxiliaryVelocity)
            }
            Item::ConstraintTorque(load) => self.constraint_torque(c, load),
            Item::AuxiliaryAngularVelocity(_, on, e) => self.load(
                c,
                Geometry::Frame,
                on,
                e,
                true,
                Load::AuxiliaryAngularVelocity,
            ),
            Item::MotionConstraint(kw, l, r) | Item::ConfigurationConstraint(kw, l, r) => {
                self.constraints.push(kw);
                let l = c.scalar(l, late);
                let r = c.scalar(r, late);
                if let (Some(l), Some(r)) = (l, r) {
                    let res = match r {
                        S::Int(0) => l,
                        r => S::Sub(Box::new(l), Box::new(r)),
                    };
                    self.closing
                        .push(if matches!(item, Item::MotionConstraint(..)) {
                            Closing::Motion(res)
                        } else {
                            Closing::Configuration(res)
                        });
                }
            }
            Item::DependentSpeeds(kw, ids) => self.dependent_speeds(c, kw, ids),
            Item::Output(x, e) => {
                if let Some(v) = c.scalar(e, late) {
                    self.closing.push(Closing::Output(x.name.to_string(), v));
                }
            }
            _ => {}
        }
    }

    /// A load on the point or frame named `at`: types its vector `e` (an
    /// auxiliary velocity's when `aux`, where auxiliary speeds may appear)
    /// and records `load(at, vector)` when both are good. The frame of an
    /// auxiliary angular velocity is noted as such (`has_aux_angular`)
    /// whatever its vector.
    fn load(
        &mut self,
        c: &mut Checker,
        geometry: Geometry,
        at: &Ident,
        e: &Expr,
        aux: bool,
        load: fn(usize, V) -> Load,
    ) {
        let at = match geometry {
            Geometry::Point => c.point(at, Phase::Late),
            Geometry::Frame => c.frame(at, Phase::Late),
        };
        c.in_aux_velocity = aux;
        let v = c.vector(e, Phase::Late);
        c.in_aux_velocity = false;
        if let (true, Geometry::Frame, Some(f)) = (aux, geometry, at) {
            self.aux_angular.push(f);
        }
        if let (Some(at), Some(v)) = (at, v) {
            self.loads.push(load(at, v));
        }
    }

    fn frame(&mut self, c: &mut Checker, d: &Declared<'_>, early: Phase, decl: &ast::FrameDecl) {
        let (kw, name) = (&decl.kw, &decl.name);
        self.frame_k += 1;
        let frame = self.frame_k;
        let Some(spec) = &decl.spec else {
            c.push(error(
                Sp::one(kw.span()).to(Sp::one(name.span())),
                format!(
                    "frame `{name}` is not connected to the inertial frame {}: give its orientation, \
                     e.g. `frame {name} = rotate({}, z, q);`",
                    c.inertial, c.inertial
                ),
            ));
            return;
        };
        let n = name.to_string();
        let parent_id = match &spec.def {
            FrameDef::Rotate { parent, .. }
            | FrameDef::Sequence { parent, .. }
            | FrameDef::Dcm { parent, .. }
            | FrameDef::Quaternion { parent, .. } => parent,
        };
        let parent = c.frame(parent_id, early);
        if let Some(p) = parent {
            self.parents.insert(frame, p);
        }
        let omega = match &spec.omega {
            Some((w, e)) => {
                if matches!(spec.def, FrameDef::Rotate { .. }) {
                    c.push(err_at(
                        *w,
                        "`rotate` derives its angular velocity from the angle's rate: drop `with \
                         angular velocity …` (or use `sequence(P, z q) with angular velocity …`)",
                    ));
                    None
                } else {
                    c.triple(e, early, "the angular velocity's components")
                }
            }
            None => None,
        };
        let declared = spec.omega.is_some()
            && parent.is_some_and(|p| c.frame_declared_rate.get(p).copied().unwrap_or(false));
        if let Some(slot) = c.frame_declared_rate.get_mut(frame) {
            *slot = declared;
        }
        let orientation = match &spec.def {
            FrameDef::Rotate { axis, angle, .. } => {
                let axis = c.axis(axis);
                let angle = c.scalar(angle, early);
                axis.zip(angle)
                    .map(|(axis, angle)| Orientation::Rotate { axis, angle })
            }
            FrameDef::Sequence { steps: st, .. } => {
                let mut out = Vec::new();
                let mut ok = true;
                for (axis, angle) in st {
                    let a = c.axis(axis);
                    let s = c.scalar(angle, early);
                    match (a, s) {
                        (Some(a), Some(s)) => out.push((a, s)),
                        _ => ok = false,
                    }
                }
                // (a declared angular velocity with a mistake: no frame)
                let omega_ok = spec.omega.is_none() || omega.is_some();
                (ok && omega_ok).then_some(Orientation::Sequence { steps: out, omega })
            }
            FrameDef::Dcm { matrix, .. } => {
                let m = match c.infer(matrix, early) {
                    Some(T::Matrix(m)) => Some(m),
                    Some(t) => {
                        c.push(error(
                            matrix.sp(),
                            format!(
                                "a direction-cosine matrix is `[[a, b, c], [d, e, f], [g, h, i]]` \
                                 (columns: the new basis in the parent's), found {}",
                                t_name(&t)
                            ),
                        ));
                        None
                    }
                    None => None,
                };
                if spec.omega.is_none() {
                    c.push(err_at(
                        spec.kind.span(),
                        format!(
                            "a `dcm` frame needs its angular velocity: add `with angular velocity \
                             [w1, w2, w3]` (components in `{name}`)"
                        ),
                    ));
                }
                m.zip(omega)
                    .map(|(dcm, omega)| Orientation::Dcm { dcm, omega })
            }
            FrameDef::Quaternion { parts, close, .. } => {
                let parts = self.quaternion_parts(c, d, name, &spec.kind, parts, *close);
                if spec.omega.is_none() {
                    c.push(error(
                        Sp::one(spec.kind.span()).to(Sp::one(*close)),
                        format!(
                            "a `quaternion` frame needs its body rates: add `with angular velocity \
                             [p, q, r]` (speeds or expressions of them, components in `{name}`); \
                             its Euler parameters' rates ½ e ⊗ ω are derived from them"
                        ),
                    ));
                }
                // a stand-in rate with the same speeds (for the structural
                // checks): every row of ½ e ⊗ ω holds all three components
                let stand_in = omega.as_ref().map(|w| {
                    let [w0, w1, w2] = (**w).clone();
                    S::Add(Box::new(S::Add(Box::new(w0), Box::new(w1))), Box::new(w2))
                });
                // the named coordinates have their rate from this frame even
                // if it has a mistake (no cascade of "no kinematic equation")
                for &k in &parts.0 {
                    if let (Some(slot), Some(r)) = (self.kin.get_mut(k), &stand_in) {
                        *slot = Some(r.clone());
                    }
                    if let Some(slot) = self.kin_first.get_mut(k) {
                        *slot = Some(name.span());
                    }
                    if let Some(slot) = self.kin_given.get_mut(k) {
                        *slot = Some(n.clone());
                    }
                }
                let parts: Option<[usize; 4]> = match parts {
                    (found, true) => found.try_into().ok(),
                    _ => None,
                };
                parts
                    .zip(omega)
                    .map(|(parts, omega)| Orientation::Quaternion { parts, omega })
            }
        };
        if let (Some(parent), Some(orientation)) = (parent, orientation) {
            self.steps.push(Step::Frame {
                frame,
                name: n,
                parent,
                orientation,
            });
        }
    }

    /// The four Euler parameters of a `quaternion` frame: distinct
    /// coordinates without a kinematic equation of their own. Their
    /// indices among the coordinates, those that are right, and whether
    /// all four are.
    fn quaternion_parts(
        &mut self,
        c: &mut Checker,
        d: &Declared<'_>,
        name: &Ident,
        kind: &Ident,
        parts: &[Expr],
        close: Span,
    ) -> (Vec<usize>, bool) {
        let mut ok = parts.len() == 4;
        if !ok {
            c.push(error(
                Sp::one(kind.span()).to(Sp::one(close)),
                format!(
                    "a quaternion frame is oriented by four Euler parameters, found {}: write \
                     `quaternion(P, e0, e1, e2, e3)` with four coordinates (scalar part first)",
                    parts.len()
                ),
            ));
        }
        let mut out = Vec::with_capacity(4);
        for e in parts {
            let Expr::Name(id) = e else {
                c.push(error(
                    e.sp(),
                    "an Euler parameter of a quaternion frame is a coordinate's name (declare it \
                     in `coordinates`), not an expression",
                ));
                continue;
            };
            let Some((kind, _)) = c.lookup(id, "a coordinate", false) else {
                continue;
            };
            let Kind::Scalar(ScalarKind::Coordinate, _) = kind else {
                c.push(err_at(
                    id.span(),
                    format!(
                        "`{id}` is {}, not a coordinate: the Euler parameters of a quaternion frame \
                         are coordinates (declare it in `coordinates`)",
                        kind_name(kind)
                    ),
                ));
                continue;
            };
            let Some(index) = d.coordinates.iter().position(|x| x.name == *id) else {
                continue;
            };
            if out.contains(&index) {
                c.push(err_at(
                    id.span(),
                    format!(
                        "`{id}` is named twice: the four Euler parameters are distinct coordinates"
                    ),
                ));
                continue;
            }
            if let Some(Some(_)) = self.kin_first.get(index) {
                let by = match self.kin_given.get(index).cloned().flatten() {
                    Some(f) => format!("it is already an Euler parameter of frame `{f}`"),
                    None => String::from("it already has a kinematic equation"),
                };
                c.push(err_at(
                    id.span(),
                    format!(
                        "`{id}` cannot orient frame `{name}`: {by} (a coordinate has one rate: \
                         remove the other)"
                    ),
                ));
                continue;
            }
            out.push(index);
        }
        ok &= out.len() == parts.len();
        (out, ok)
    }

    fn point(&mut self, c: &mut Checker, d: &Declared<'_>, early: Phase, decl: &ast::PointDecl) {
        let (kw, name) = (&decl.kw, &decl.name);
        self.point_k += 1;
        let point = self.point_k;
        let n = name.to_string();
        match &decl.def {
            None => c.push(error(
                Sp::one(kw.span()).to(Sp::one(name.span())),
                format!(
                    "point `{name}` is not connected to the inertial frame {}: give its position, \
                     e.g. `point {name} = {} + [x, y, 0] in {};`, or its velocity, `point {name} \
                     with velocity …;`",
                    c.inertial,
                    d.inertial.map_or(String::from("O"), |(_, o)| o.to_string()),
                    c.inertial
                ),
            )),
            Some(ast::PointDef::Velocity(_, e)) => {
                if let Some(slot) = c.point_declared_velocity.get_mut(point) {
                    *slot = true;
                }
                if let Some(velocity) = c.vector(e, early) {
                    self.steps.push(Step::PointVelocity {
                        point,
                        name: n,
                        velocity,
                    });
                }
            }
            Some(ast::PointDef::Position(e)) => {
                if let Some((from, offset)) = position(c, early, name, e) {
                    self.steps.push(Step::Point {
                        point,
                        name: n,
                        from,
                        offset,
                    });
                }
            }
        }
    }

    fn body(&mut self, c: &mut Checker, early: Phase, name: &Ident, fs: &[Field]) {
        let f = Fields::new(
            c,
            "body",
            name,
            &["mass", "centre", "frame", "inertia", "about"],
            fs,
        );
        let about = f
            .get("about")
            .and_then(|fd| {
                c.name_arg_of(
                    &fd.value,
                    "a point (the reference point the inertia is about)",
                )
            })
            .and_then(|id| c.point(id, early));
        let next = self.body_index.len();
        self.body_index
            .insert(name.to_string(), (next, f.get("about").is_some()));
        let frame_name = match f.get("frame").map(|fd| &fd.value) {
            Some(Expr::Name(id)) => id.to_string(),
            _ => String::from("B"),
        };
        let mass = f.mass(c, early);
        let centre = f.geometry(
            c,
            early,
            "centre",
            Geometry::Point,
            "P` (the mass centre, a point)",
        );
        let frame = f.geometry(
            c,
            early,
            "frame",
            Geometry::Frame,
            "B` (the body-fixed frame)",
        );
        let example = format!(
            "diag(Ixx, Iyy, Izz) in {frame_name}` or `[[Ixx, -Ixy, -Ixz], [-Ixy, Iyy, -Iyz], \
             [-Ixz, -Iyz, Izz]] in {frame_name}` (the central inertia, components in a frame's basis)"
        );
        let inertia = f.required(c, "inertia", &example).and_then(|fd| {
            match c.infer(&fd.value, early) {
                Some(T::Dyadic(fr, m)) => Some((Some(fr), m)),
                Some(T::Matrix(m)) => Some((None, m)),
                Some(t) => {
                    c.push(error(
                        fd.value.sp(),
                        format!(
                            "an inertia is a matrix `[[Ixx, -Ixy, -Ixz], [-Ixy, Iyy, -Iyz], [-Ixz, -Iyz, \
                             Izz]] in B` or `diag(Ixx, Iyy, Izz) in B`, found {}",
                            t_name(&t)
                        ),
                    ));
                    None
                }
                None => None,
            }
            .filter(|(_, m)| validate::inertia(c, &fd.value, m))
        });
        if let (Some(mass), Some(centre), Some(frame), Some((inf, inertia))) =
            (mass, centre, frame, inertia)
        {
            self.steps.push(Step::Body {
                name: name.to_string(),
                mass,
                centre,
                frame,
                inertia,
                inertia_frame: inf.unwrap_or(frame),
                about,
            });
        }
    }

    fn particle(&mut self, c: &mut Checker, early: Phase, name: &Ident, fs: &[Field]) {
        let f = Fields::new(c, "particle", name, &["mass", "at"], fs);
        let mass = f.mass(c, early);
        let at = f.geometry(c, early, "at", Geometry::Point, "P` (a point)");
        let next = self.body_index.len();
        self.body_index.insert(name.to_string(), (next, false));
        if let (Some(mass), Some(at)) = (mass, at) {
            self.steps.push(Step::Particle {
                name: name.to_string(),
                mass,
                at,
            });
        }
    }

    fn constraint_force(&mut self, c: &mut Checker, load: &ConstraintLoad) {
        let (lambda, at) = (&load.magnitude, &load.on);
        let slot = match c.lookup(lambda, "a constraint force", false) {
            Some((Kind::Scalar(ScalarKind::ConstraintForce, s), _)) => Some(s),
            Some((k, _)) => {
                c.push(err_at(
                    lambda.span(),
                    format!(
                        "`{lambda}` is {}, not a constraint force: declare it with `constraint forces \
                         {lambda};`",
                        kind_name(k)
                    ),
                ));
                None
            }
            None => None,
        };
        let p = c.point(at, Phase::Late);
        let v = c.vector(&load.direction, Phase::Late);
        if let Some(s) = slot {
            self.applied_cf.push(s);
        }
        if let (Some(s), Some(p), Some(v)) = (slot, p, v) {
            self.loads.push(Load::ConstraintForce(s, p, v));
        }
    }

    fn constraint_torque(&mut self, c: &mut Checker, load: &ConstraintLoad) {
        let (magnitude, on) = (&load.magnitude, &load.on);
        let slot = match c.lookup(magnitude, "a constraint torque", false) {
            Some((Kind::Scalar(ScalarKind::ConstraintTorque, s), _)) => Some(s),
            Some((k, _)) => {
                if let Kind::Scalar(ScalarKind::ConstraintForce, s) = k {
                    self.applied_cf.push(s); // reported here, not as unapplied
                }
                c.push(err_at(
                    magnitude.span(),
                    format!(
                        "`{magnitude}` is {}, not a constraint torque: declare it with `constraint \
                         torques {magnitude};`",
                        kind_name(k)
                    ),
                ));
                None
            }
            None => None,
        };
        let f = c.frame(on, Phase::Late);
        let v = c.vector(&load.direction, Phase::Late);
        if let (Some(s), Some(f)) = (slot, f) {
            self.applied_ct.push((s, f, on.span()));
        }
        if let (Some(s), Some(f), Some(v)) = (slot, f, v) {
            self.loads.push(Load::ConstraintTorque(s, f, v));
        }
    }

    /// Whether frame `f` or one it is declared from has an auxiliary
    /// angular velocity.
    pub(super) fn has_aux_angular(&self, f: usize) -> bool {
        let mut cur = Some(f);
        let mut steps = 0;
        while let Some(g) = cur {
            if self.aux_angular.contains(&g) {
                return true;
            }
            steps += 1;
            if steps > self.parents.len() + 1 {
                return false;
            }
            cur = self.parents.get(&g).copied();
        }
        false
    }

    fn ejection(
        &mut self,
        c: &mut Checker,
        body: &Ident,
        at: &Ident,
        rate: &Expr,
        velocity: &Expr,
    ) {
        let b = match c.lookup(body, "a body", true) {
            Some((Kind::Body, _)) => {
                match self.body_index.get(&body.to_string()) {
                    Some(&(b, true)) => Some(b),
                    Some(_) => {
                        c.push(err_at(
                        body.span(),
                        format!(
                            "mass leaving `{body}` changes its mass properties about a reference point: \
                             give the body's inertia about that point (`about: O` in `body {body} {{ … }}`)"
                        ),
                    ));
                        None
                    }
                    None => {
                        c.push(err_at(
                        body.span(),
                        format!("body `{body}` is declared after its ejection: declare the body first"),
                    ));
                        None
                    }
                }
            }
            Some((k, _)) => {
                c.push(err_at(
                    body.span(),
                    format!(
                        "`{body}` is {}, not a body: mass can only leave a `body`",
                        kind_name(k)
                    ),
                ));
                None
            }
            None => None,
        };
        let p = c.point(at, Phase::Late);
        let r = c.scalar(rate, Phase::Late);
        let v = c.vector(velocity, Phase::Late);
        if let (Some(b), Some(p), Some(r), Some(v)) = (b, p, r, v) {
            self.loads.push(Load::Ejection(b, p, r, v));
        }
    }

    fn dependent_speeds(&mut self, c: &mut Checker, kw: &'a Ident, ids: &'a [Ident]) {
        self.dependent_kw.get_or_insert(kw);
        let mut slots = Vec::new();
        for id in ids {
            if self.dependent.contains(&id) {
                c.push(err_at(
                    id.span(),
                    format!("`{id}` is already a dependent speed"),
                ));
                continue;
            }
            self.dependent.push(id);
            match c.lookup(id, "a speed", false) {
                Some((Kind::Scalar(ScalarKind::Speed, s), _)) => slots.push(s),
                Some((k, _)) => c.push(err_at(
                    id.span(),
                    format!(
                        "`{id}` is {}, not a speed: the dependent speeds are chosen among the \
                         generalized speeds",
                        kind_name(k)
                    ),
                )),
                None => {}
            }
        }
        self.closing.push(Closing::Dependent(slots));
    }
}

/// A point's position `Q ± offset ± …`: the left spine of `+`/`-` is a
/// point, then offsets; (the point it starts from, the summed offset).
fn position(c: &mut Checker, early: Phase, name: &Ident, e: &Expr) -> Option<(usize, V)> {
    let mut terms: Vec<(BinOp, &Expr)> = Vec::new();
    let mut cur = e;
    while let Expr::Binary {
        op: op @ (BinOp::Add | BinOp::Sub),
        l,
        r,
        ..
    } = cur
    {
        terms.push((*op, r));
        cur = l;
    }
    let base = match cur {
        Expr::Name(id)
            if !c.names.contains_key(&(false, id.to_string()))
                || c.names.contains_key(&(true, id.to_string())) =>
        {
            c.point(id, early)
        }
        _ => {
            c.push(error(
                cur.sp(),
                format!(
                    "a point's position starts from an earlier point: `point {name} = Q + \
                     offset;` with Q a point"
                ),
            ));
            None
        }
    };
    let mut offset: Option<V> = Some(V::Zero);
    let mut first = true;
    for (op, t) in terms.into_iter().rev() {
        let v = c.vector(t, early);
        offset = match (offset, v) {
            (Some(acc), Some(v)) => Some(match (first, op) {
                (true, BinOp::Sub) => V::Neg(Box::new(v)),
                (true, _) => v,
                (false, BinOp::Sub) => V::Sub(Box::new(acc), Box::new(v)),
                (false, _) => V::Add(Box::new(acc), Box::new(v)),
            }),
            _ => None,
        };
        first = false;
    }
    Some((base?, offset?))
}

/// A body's or particle's fields by name (unknown and repeated ones
/// reported), with the known fields suggested for misspelt ones (not
/// reported missing again).
struct Fields<'a, 'n> {
    /// What the item is (`body`, `particle`) and its name.
    what: &'static str,
    name: &'n Ident,
    given: HashMap<String, &'a Field>,
    suggested: Vec<String>,
}

impl<'a, 'n> Fields<'a, 'n> {
    fn new(
        c: &mut Checker,
        what: &'static str,
        name: &'n Ident,
        known: &[&str],
        fs: &'a [Field],
    ) -> Fields<'a, 'n> {
        let mut given: HashMap<String, &Field> = HashMap::new();
        let mut suggested = Vec::new();
        let list = known
            .iter()
            .map(|k| format!("`{k}`"))
            .collect::<Vec<_>>()
            .join(", ");
        for f in fs {
            let n = f.name.to_string();
            if !known.contains(&n.as_str()) {
                let close = known.iter().find(|k| distance(&n, k) <= 2);
                if let Some(k) = close {
                    suggested.push(k.to_string());
                }
                let hint = close.map_or(String::new(), |k| format!(" (did you mean `{k}`?)"));
                c.push(err_at(
                    f.name.span(),
                    format!("unknown field `{n}` of a {what}{hint}: the fields are {list}"),
                ));
            } else if let std::collections::hash_map::Entry::Vacant(slot) = given.entry(n.clone()) {
                slot.insert(f);
            } else {
                c.push(err_at(f.name.span(), format!("field `{n}` is given twice")));
            }
        }
        Fields {
            what,
            name,
            given,
            suggested,
        }
    }

    /// The field `field` if given.
    fn get(&self, field: &str) -> Option<&'a Field> {
        self.given.get(field).copied()
    }

    /// The field `field`, or the error that it is missing: `example`
    /// completes "add `field: …" (it ends where its code ends; a note may
    /// follow in the text).
    fn required(&self, c: &mut Checker, field: &str, example: &str) -> Option<&'a Field> {
        let f = self.get(field);
        if f.is_none() && !self.suggested.iter().any(|s| s == field) {
            // (a suggested field is reported as a misspelling)
            let (what, name) = (self.what, self.name);
            c.push(err_at(
                name.span(),
                format!("{what} `{name}` has no `{field}`: add `{field}: {example}"),
            ));
        }
        f
    }

    /// The required field `field` naming a point or a frame: its index.
    fn geometry(
        &self,
        c: &mut Checker,
        early: Phase,
        field: &str,
        geometry: Geometry,
        example: &str,
    ) -> Option<usize> {
        let fd = self.required(c, field, example)?;
        match geometry {
            Geometry::Point => {
                let id = c.name_arg_of(&fd.value, "a point")?;
                c.point(id, early)
            }
            Geometry::Frame => {
                let id = c.name_arg_of(&fd.value, "a frame")?;
                c.frame(id, early)
            }
        }
    }

    /// The required `mass`: a scalar, positive if it is a literal.
    fn mass(&self, c: &mut Checker, early: Phase) -> Option<S> {
        let fd = self.required(c, "mass", "m`")?;
        c.scalar(&fd.value, early)
            .filter(|m| validate::mass(c, &fd.value, m))
    }
}

impl Checker {
    /// A field whose value is a name (`centre: G`).
    fn name_arg_of<'e>(&mut self, e: &'e Expr, what: &str) -> Option<&'e Ident> {
        match e {
            Expr::Name(id) => Some(id),
            _ => {
                self.push(error(e.sp(), format!("expected the name of {what}")));
                None
            }
        }
    }
}
