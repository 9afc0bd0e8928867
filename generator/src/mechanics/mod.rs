//! Multibody mechanics and Kane's method.
//!
//! Submodules: [`vector`] holds vectors over the frame tree and their
//! algebra, [`kane`] forms the equations (with constraint elimination
//! and auxiliary speeds), [`linalg`] holds the unrolled symbolic solves,
//! [`package`] turns a system into a [`crate::model::Model`] with its
//! kernels, [`quaternion`] orients frames by Euler parameters, [`states`]
//! adds first-order states and [`torques`] constraint torques with
//! auxiliary angular velocities.
//!
//! A [`System`] holds reference frames (each oriented relative to a parent by
//! a direction-cosine matrix, with its angular velocity relative to the
//! parent), generalized coordinates q with their kinematic differential
//! equations q̇ = W(q,t)u + w(q,t), generalized speeds u, specified functions
//! of time (value, rate and acceleration are kernel inputs), rigid bodies
//! and particles, and loads.
//!
//! [`System::kane`] forms, for every speed u_r, the partial velocities
//! v_r = ∂v/∂u_r and partial angular velocities ω_r, the generalized active
//! forces F_r = Σ v_r·R + ω_r·T and the generalized inertia forces
//! F*_r = Σ v_r·(−m a) + ω_r·(−I·α − ω×I·ω), and returns the mass-matrix form
//! M(q,t) u̇ = f(q,u,t) with M = −∂F*/∂u̇ and f = F + F*|_{u̇=0}.
//! Accelerations are total time derivatives of the velocities (through the
//! kinematic differential equations), so they are exact, not approximated.

pub mod kane;
pub mod linalg;
pub mod package;
pub mod quaternion;
pub mod recursive;
pub mod solve;
pub mod states;
pub mod torques;
pub mod vector;

pub use kane::Equations;
pub use linalg::{gauss_solve, ldlt_solve, Ldlt};
pub use package::{use_unrolled_udot, ModelInfo, Param};
pub use vector::{Vector, Vectors};

use crate::expr::{Context, Expr, Symbol};
use std::collections::HashMap;

/// A reference frame of a [`System`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct FrameId(usize);

/// A point of a [`System`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PointId(usize);

/// A rigid body or particle of a [`System`] (returned by [`System::body`]
/// and [`System::particle`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct BodyId(usize);

/// A 3×3 dyadic given by its components in one frame's basis.
#[derive(Clone, Debug)]
struct Dyadic {
    /// The basis.
    frame: FrameId,
    /// Components.
    m: [[Expr; 3]; 3],
}

/// A frame's angular velocity relative to its parent.
#[derive(Clone, Copy, Debug)]
enum Rate {
    /// Declared, with components in the frame's own basis.
    Given([Expr; 3]),
    /// Derived from a simple rotation: the angle's time derivative (through
    /// the kinematic equations, evaluated when needed) about the axis.
    Angle(Axis, Expr),
}

struct Frame {
    name: String,
    parent: Option<FrameId>,
    /// columns: this frame's basis vectors in the parent's basis
    /// (v_parent = dcm · v_self)
    dcm: Dcm,
    rate: Rate,
    /// auxiliary angular velocity (terms in auxiliary speeds) relative to
    /// the parent, inherited by every frame declared from this one
    auxiliary: Vector,
}

struct Point {
    name: String,
    /// The nearest point this one is declared from whose velocity is
    /// declared (the inertial origin if there is none); `position` is
    /// relative to it.
    anchor: PointId,
    /// position relative to the anchor
    position: Vector,
    /// velocity in the inertial frame, when declared (else the anchor's
    /// velocity plus ᴺd/dt of position)
    velocity: Option<Vector>,
    /// auxiliary velocity (terms in auxiliary speeds), added to the above
    /// and inherited by the points declared from this one
    auxiliary: Vector,
    /// the point this one is declared from (`None` for the origin and
    /// velocity-declared points)
    from: Option<PointId>,
}

/// A rigid body (or, with zero inertia, a particle).
struct Body {
    name: String,
    mass: Expr,
    /// Mass centre.
    centre: PointId,
    /// Body frame.
    frame: FrameId,
    /// Central inertia dyadic (components in any frame's basis).
    inertia: Dyadic,
    /// The point the inertia was declared about, if not the mass centre
    /// (the reference point of a variable-mass body, e.g. seed 001's o).
    about: Option<PointId>,
}

/// Mass leaving a body: at a port point, at rate `rate` (kg/s, negative
/// for mass lost). Its thrust ṁ·C (C the ejected mass's velocity relative
/// to the body) is applied as a load at the port when the ejection is
/// declared ([`System::ejection`]): the generalized thrust Σ ṁ C·v_r of Ge
/// & Cheng's extended Kane equations. The body's mass properties are those
/// of the instant (frozen in the derivatives) and their rates are the
/// kernel `mass_property_rates`, from this record.
struct Ejection {
    body: BodyId,
    /// The port.
    at: PointId,
    /// Mass rate ṁ.
    rate: Expr,
}

/// A constraint force or torque: an unknown magnitude along a direction,
/// acting at a point (`At` = [`PointId`], a force) or on a frame's body
/// (`At` = [`FrameId`], a torque, [`torques`]); it enters only the
/// equations of the auxiliary speeds.
pub(crate) struct ConstraintLoad<At> {
    /// The magnitude's symbol.
    pub(crate) magnitude: Symbol,
    /// Point of application (of a force), frame (of a torque).
    pub(crate) at: At,
    /// Direction (the load is magnitude · direction).
    pub(crate) direction: Vector,
}

/// A direction-cosine matrix: the components of a frame's basis vectors
/// in its parent's.
type Dcm = [[Expr; 3]; 3];

/// An applied load.
pub enum Load {
    /// A force applied at a point.
    Force(PointId, Vector),
    /// A torque applied to a frame's body.
    Torque(FrameId, Vector),
}

/// A multibody system under construction: the declaration API (frames,
/// points, bodies, loads, constraints, outputs), its kinematics and the
/// derivation ([`System::kane`], [`System::into_model`]). What is declared
/// is read back only through the derivation; the vector algebra is
/// [`System::vectors`].
pub struct System {
    /// The expression arena. Public because a declaration builds its
    /// scalars (parameters, sums, products, functions) in it directly, and
    /// a field, unlike an accessor, lets those borrows stay disjoint from
    /// the rest of the system; the arena only grows, so no write through it
    /// can make the declaration inconsistent.
    pub ctx: Context,
    frames: Vec<Frame>,
    points: Vec<Point>,
    /// Generalized coordinates.
    q: Vec<Symbol>,
    /// Their kinematic differential equations q̇ᵢ = …
    qdot: Vec<Expr>,
    /// Generalized speeds.
    u: Vec<Symbol>,
    /// Time.
    t: Symbol,
    /// Specified functions: (value, rate, acceleration) symbols.
    specified: Vec<[Symbol; 3]>,
    bodies: Vec<Body>,
    loads: Vec<Load>,
    /// Auxiliary generalized speeds (zero in the motion; they expose
    /// constraint forces).
    auxiliary: Vec<Symbol>,
    /// Constraint forces, the unknowns of the auxiliary speeds' equations.
    constraint_forces: Vec<ConstraintLoad<PointId>>,
    /// Motion constraints: residuals linear in the speeds, = 0.
    motion_constraints: Vec<Expr>,
    /// Configuration (holonomic) constraints: residuals f(q, t) = 0.
    configuration_constraints: Vec<Expr>,
    /// The speeds eliminated by the constraints, one per constraint.
    dependent: Vec<Symbol>,
    /// Extra scalar outputs.
    outputs: Vec<(String, Expr)>,
    /// Declared units, by name.
    units: HashMap<String, String>,
    /// Whether [`System::into_model`] emits the linearisation kernels
    /// (set with [`System::set_jacobians`]).
    jacobians: bool,
    /// Mass ejections (variable-mass bodies).
    ejections: Vec<Ejection>,
    /// Impulses (point, impulse vector): the kernel `impulse_response` gives
    /// the jump of the speeds they cause.
    impulses: Vec<(PointId, Vector)>,
    /// Inconsistencies found while declaring, reported by [`System::kane`].
    errors: Vec<String>,
    /// The first-order states ([`System::state`]): coordinates whose rate
    /// is a declared equation, the last entries of `q`.
    states: Vec<Symbol>,
    /// Quaternion-oriented frames ([`System::frame_quaternion`]): the
    /// indices in `q` of their Euler parameters (scalar first).
    quaternions: Vec<[usize; 4]>,
    /// Constraint torques, unknowns of the auxiliary speeds' equations like
    /// the constraint forces.
    constraint_torques: Vec<ConstraintLoad<FrameId>>,
}

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    /// x
    X,
    /// y
    Y,
    /// z
    Z,
}

impl Axis {
    /// 0, 1, 2 for x, y, z.
    pub fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }
}

impl System {
    /// A system with an inertial frame `name` and its origin point `origin`.
    pub fn new(inertial: &str, origin: &str) -> System {
        let mut ctx = Context::new();
        let t = ctx.symbol("t");
        let (zero, one) = (ctx.zero(), ctx.one());
        let id = [[one, zero, zero], [zero, one, zero], [zero, zero, one]];
        System {
            ctx,
            frames: vec![Frame {
                name: inertial.into(),
                parent: None,
                dcm: id,
                rate: Rate::Given([zero; 3]),
                auxiliary: Vector::default(),
            }],
            points: vec![Point {
                name: origin.into(),
                anchor: PointId(0),
                position: Vector::default(),
                velocity: Some(Vector::default()),
                auxiliary: Vector::default(),
                from: None,
            }],
            q: vec![],
            qdot: vec![],
            u: vec![],
            t,
            specified: vec![],
            bodies: vec![],
            loads: vec![],
            auxiliary: vec![],
            constraint_forces: vec![],
            motion_constraints: vec![],
            configuration_constraints: vec![],
            dependent: vec![],
            outputs: vec![],
            units: HashMap::new(),
            jacobians: true,
            ejections: vec![],
            impulses: vec![],
            errors: vec![],
            states: vec![],
            quaternions: vec![],
            constraint_torques: vec![],
        }
    }

    /// The inertial frame.
    pub fn inertial(&self) -> FrameId {
        FrameId(0)
    }

    /// The inertial origin.
    pub fn origin(&self) -> PointId {
        PointId(0)
    }

    /// Time, as an expression.
    pub fn time(&mut self) -> Expr {
        self.ctx.sym(self.t)
    }

    /// Whether [`System::into_model`] emits the linearisation kernels
    /// `jacobian_state` and `jacobian_inputs` (default: yes).
    pub fn set_jacobians(&mut self, on: bool) {
        self.jacobians = on;
    }

    /// A frame's name.
    fn frame_name(&self, f: FrameId) -> &str {
        &self.frames[f.0].name
    }

    /// A point's name.
    fn point_name(&self, p: PointId) -> &str {
        &self.points[p.0].name
    }

    /// Declares a generalized coordinate (its kinematic equation q̇ = 0
    /// until [`System::set_qdot`] sets it); returns it as an expression.
    pub fn coordinate(&mut self, name: &str) -> Expr {
        let s = self.ctx.symbol(name);
        self.q.push(s);
        let z = self.ctx.zero();
        self.qdot.push(z);
        self.ctx.sym(s)
    }

    /// Sets the kinematic differential equation q̇ = `rate` of the
    /// coordinate `q` (the expression [`System::coordinate`] returned); any
    /// other expression is an inconsistency reported by [`System::kane`].
    pub fn set_qdot(&mut self, q: Expr, rate: Expr) {
        let sym = match *self.ctx.node(q) {
            crate::Node::Sym(s) => Some(s),
            _ => None,
        };
        match sym.and_then(|s| self.q.iter().position(|&c| c == s)) {
            Some(i) => self.qdot[i] = rate,
            None => {
                let what = match sym {
                    Some(s) => format!("`{}`", self.ctx.symbol_name(s)),
                    None => "an expression".to_string(),
                };
                self.errors.push(format!(
                    "a kinematic equation is set for {what}, which is not a generalized coordinate"
                ));
            }
        }
    }

    /// Declares a generalized speed.
    pub fn speed(&mut self, name: &str) -> Expr {
        let s = self.ctx.symbol(name);
        self.u.push(s);
        self.ctx.sym(s)
    }

    /// Declares a specified function of time; returns its value, rate and
    /// acceleration as expressions (all three are kernel inputs).
    pub fn specified(&mut self, name: &str) -> [Expr; 3] {
        let v = self.ctx.symbol(name);
        let r = self.ctx.symbol(&format!("{name}_dot"));
        let a = self.ctx.symbol(&format!("{name}_ddot"));
        self.specified.push([v, r, a]);
        [self.ctx.sym(v), self.ctx.sym(r), self.ctx.sym(a)]
    }

    /// A frame oriented relative to `parent` by a direction-cosine matrix
    /// (columns: the new basis in the parent's basis) with angular velocity
    /// relative to the parent given in the new frame's basis.
    pub fn frame_dcm(
        &mut self,
        name: &str,
        parent: FrameId,
        dcm: [[Expr; 3]; 3],
        omega: [Expr; 3],
    ) -> FrameId {
        self.push_frame(name, parent, dcm, Rate::Given(omega))
    }

    fn push_frame(&mut self, name: &str, parent: FrameId, dcm: Dcm, rate: Rate) -> FrameId {
        self.frames.push(Frame {
            name: name.into(),
            parent: Some(parent),
            dcm,
            rate,
            auxiliary: Vector::default(),
        });
        FrameId(self.frames.len() - 1)
    }

    /// A frame rotated from `parent` by the coordinate expression `angle`
    /// about their common `axis`; its angular velocity is the angle's time
    /// derivative through the kinematic equations, taken when it is needed
    /// (so the kinematic equations may be set after the frame is declared).
    pub fn frame_rotate(
        &mut self,
        name: &str,
        parent: FrameId,
        axis: Axis,
        angle: Expr,
    ) -> FrameId {
        let dcm = self.frame_simple_dcm(axis, angle);
        self.push_frame(name, parent, dcm, Rate::Angle(axis, angle))
    }

    /// A frame rotated from `parent` by `angle` about their common `axis`,
    /// with its angular velocity declared as `angle_rate` about that axis
    /// (e.g. a generalized speed).
    pub fn frame_simple(
        &mut self,
        name: &str,
        parent: FrameId,
        axis: Axis,
        angle: Expr,
        angle_rate: Expr,
    ) -> FrameId {
        let dcm = self.frame_simple_dcm(axis, angle);
        let zero = self.ctx.zero();
        let mut omega = [zero; 3];
        omega[axis.index()] = angle_rate;
        self.frame_dcm(name, parent, dcm, omega)
    }

    /// The direction-cosine matrix of a body-fixed rotation sequence (e.g.
    /// 3-2-1: ψ about z, θ about y′, φ about x″): the product of the simple
    /// rotations, columns the final basis in the parent's basis.
    fn sequence_dcm(&mut self, axes: &[Axis], angles: &[Expr]) -> [[Expr; 3]; 3] {
        let (zero, one) = (self.ctx.zero(), self.ctx.one());
        let mut acc = [[one, zero, zero], [zero, one, zero], [zero, zero, one]];
        for (&axis, &angle) in axes.iter().zip(angles) {
            let tmp = self.frame_simple_dcm(axis, angle);
            let mut next = acc;
            for (i, row) in next.iter_mut().enumerate() {
                for (j, cell) in row.iter_mut().enumerate() {
                    let terms: Vec<Expr> =
                        (0..3).map(|k| self.ctx.mul(acc[i][k], tmp[k][j])).collect();
                    *cell = self.ctx.add_all(terms);
                }
            }
            acc = next;
        }
        acc
    }

    fn frame_simple_dcm(&mut self, axis: Axis, angle: Expr) -> [[Expr; 3]; 3] {
        let c = &mut self.ctx;
        let (co, si, zero, one) = (c.cos(angle), c.sin(angle), c.zero(), c.one());
        let nsi = c.neg(si);
        match axis {
            Axis::X => [[one, zero, zero], [zero, co, nsi], [zero, si, co]],
            Axis::Y => [[co, zero, si], [zero, one, zero], [nsi, zero, co]],
            Axis::Z => [[co, nsi, zero], [si, co, zero], [zero, zero, one]],
        }
    }

    /// A frame oriented by a body-fixed sequence. With `omega` given (its
    /// components in the new frame, e.g. body-rate speeds p, q, r), the
    /// frame's angular velocity is declared; without, it is derived from the
    /// orientation through intermediate frames `name_0`, `name_1`, … (each
    /// angle's rate from the kinematic equations, taken lazily).
    pub fn frame_sequence(
        &mut self,
        name: &str,
        parent: FrameId,
        axes: &[Axis],
        angles: &[Expr],
        omega: Option<[Expr; 3]>,
    ) -> FrameId {
        match omega {
            Some(w) => {
                let dcm = self.sequence_dcm(axes, angles);
                self.frame_dcm(name, parent, dcm, w)
            }
            None => {
                let mut cur = parent;
                for (k, (&axis, &angle)) in axes.iter().zip(angles).enumerate() {
                    let n = if k + 1 == axes.len() {
                        name.to_string()
                    } else {
                        format!("{name}_{k}")
                    };
                    cur = self.frame_rotate(&n, cur, axis, angle);
                }
                cur
            }
        }
    }

    /// The time derivative of a coordinate expression through the kinematic
    /// equations (e.g. θ̇ for a coordinate θ).
    fn rate_of(&mut self, e: Expr) -> Expr {
        let map = self.first_derivative_map();
        self.ctx.time_derivative(e, &map)
    }

    /// A point at `offset` from `from`. Its velocity is derived: ᴺd/dt of
    /// its position, plus the velocity of the point it is ultimately
    /// declared from if that point's velocity is declared.
    pub fn point(&mut self, name: &str, from: PointId, offset: Vector) -> PointId {
        let (anchor, mut position) = if from.0 != 0 && self.points[from.0].velocity.is_some() {
            (from, Vector::default())
        } else {
            let f = &self.points[from.0];
            (f.anchor, f.position.clone())
        };
        position.0.extend(offset.0);
        self.points.push(Point {
            name: name.into(),
            anchor,
            position,
            velocity: None,
            auxiliary: Vector::default(),
            from: Some(from),
        });
        PointId(self.points.len() - 1)
    }

    /// A point whose inertial velocity is declared (e.g. body-axis speeds);
    /// its position is not needed by the dynamics.
    pub fn point_with_velocity(&mut self, name: &str, velocity: Vector) -> PointId {
        self.points.push(Point {
            name: name.into(),
            anchor: PointId(0),
            position: Vector::default(),
            velocity: Some(velocity),
            auxiliary: Vector::default(),
            from: None,
        });
        PointId(self.points.len() - 1)
    }

    /// Adds a rigid body: mass, mass centre, body frame (whose angular
    /// velocity is the body's) and central inertia, its components given in
    /// the basis of `inertia_frame` (any frame: the lean frame of an
    /// axisymmetric wheel, or the body frame itself).
    pub fn body(
        &mut self,
        name: &str,
        mass: Expr,
        centre: PointId,
        frame: FrameId,
        inertia: [[Expr; 3]; 3],
        inertia_frame: FrameId,
    ) -> BodyId {
        self.bodies.push(Body {
            name: name.into(),
            mass,
            centre,
            frame,
            inertia: Dyadic {
                frame: inertia_frame,
                m: inertia,
            },
            about: None,
        });
        BodyId(self.bodies.len() - 1)
    }

    /// Declares that the inertia given to [`System::body`] for `body` is
    /// about the point `about` (e.g. an aircraft's reference point in its
    /// plane of symmetry, off the mass centre), not about its mass centre:
    /// the central inertia follows by the parallel-axis theorem,
    /// I_G = I_about − m (|r|² 1 − r rᵀ) with r from `about` to the mass
    /// centre. Both points must be declared from the same point.
    pub fn inertia_about(&mut self, body: BodyId, about: PointId) {
        let b = &self.bodies[body.0];
        let (mass, centre, inertia_frame) = (b.mass, b.centre, b.inertia.frame);
        let inertia = b.inertia.m;
        let r = match self.offset(about, centre) {
            Some(r) => self.vectors().express(&r, inertia_frame),
            None => {
                self.errors.push(format!(
                    "body `{}`: its mass centre `{}` and the point `{}` its inertia is about are not declared from the same point",
                    self.bodies[body.0].name,
                    self.point_name(centre),
                    self.point_name(about)
                ));
                let zero = self.ctx.zero();
                [zero; 3]
            }
        };
        let shift = self.point_mass_inertia(mass, &r);
        let mut central = inertia;
        for i in 0..3 {
            for j in 0..3 {
                central[i][j] = self.ctx.sub(inertia[i][j], shift[i][j]);
            }
        }
        let b = &mut self.bodies[body.0];
        b.inertia.m = central;
        b.about = Some(about);
    }

    /// The position of `to` relative to `from`, when both are declared from
    /// the same point (so that their positions share an anchor).
    fn offset(&mut self, from: PointId, to: PointId) -> Option<Vector> {
        let (a, b) = (&self.points[from.0], &self.points[to.0]);
        let anchor_of = |p: PointId, pt: &Point| {
            if pt.velocity.is_some() && p.0 != 0 {
                p
            } else {
                pt.anchor
            }
        };
        if anchor_of(from, a) != anchor_of(to, b) {
            return None;
        }
        let (pa, pb) = (a.position.clone(), b.position.clone());
        Some(self.vectors().sub(&pb, &pa))
    }

    /// The inertia of a point mass m at r: m (|r|² 1 − r rᵀ).
    fn point_mass_inertia(&mut self, m: Expr, r: &[Expr; 3]) -> [[Expr; 3]; 3] {
        let c = &mut self.ctx;
        let sq: Vec<Expr> = r.iter().map(|&x| c.powi(x, 2)).collect();
        let r2 = c.add_all(sq);
        let mut out = [[r2; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                let rr = c.mul(r[i], r[j]);
                let e = if i == j { c.sub(r2, rr) } else { c.neg(rr) };
                out[i][j] = c.mul(m, e);
            }
        }
        out
    }

    /// Mass leaves body `body` at `at` at rate `rate` with velocity
    /// `relative_velocity` relative to it: applies the generalized thrust
    /// (force ṁ·C at the port) and records the ejection for the kernel
    /// `mass_property_rates` (the body's inertia must be declared about a
    /// reference point, [`System::inertia_about`]).
    pub fn ejection(&mut self, body: BodyId, at: PointId, rate: Expr, relative_velocity: Vector) {
        let thrust = self.vectors().scale(&relative_velocity, rate);
        self.loads.push(Load::Force(at, thrust));
        self.ejections.push(Ejection { body, at, rate });
    }

    /// An impulse at a point: the kernel `impulse_response` gives the jump
    /// Δu = M⁻¹ Σ v_r·J of the speeds (impulses sum).
    pub fn impulse(&mut self, at: PointId, j: Vector) {
        self.impulses.push((at, j));
    }

    /// Adds a particle (a body without rotational inertia) at a point.
    pub fn particle(&mut self, name: &str, mass: Expr, at: PointId) -> BodyId {
        let zero = self.ctx.zero();
        let frame = self.inertial();
        self.body(name, mass, at, frame, [[zero; 3]; 3], frame)
    }

    /// Records the unit of a declared name (coordinate, speed, specified
    /// function, constraint force, output); it goes into the manifest.
    pub fn set_unit(&mut self, name: &str, unit: &str) {
        self.units.insert(name.into(), unit.into());
    }

    /// Declares an auxiliary generalized speed: zero in the motion, it is
    /// added to point velocities ([`System::auxiliary_velocity`]) to bring
    /// constraint forces into evidence.
    pub fn auxiliary_speed(&mut self, name: &str) -> Expr {
        let s = self.ctx.symbol(name);
        self.auxiliary.push(s);
        self.ctx.sym(s)
    }

    /// Adds auxiliary-speed terms to a point's inertial velocity. Points
    /// declared from it (by position, [`System::point`], directly or through
    /// other points) inherit the terms.
    pub fn auxiliary_velocity(&mut self, p: PointId, v: Vector) {
        self.points[p.0].auxiliary.0.extend(v.0);
    }

    /// Declares the magnitude of a constraint force (an unknown of the
    /// auxiliary speeds' equations, solved for by the `constraint_forces`
    /// kernel).
    pub fn constraint_force(&mut self, name: &str) -> Expr {
        self.ctx.var(name)
    }

    /// Applies the constraint force `magnitude · direction` at a point.
    /// Constraint forces do no work on the real speeds (they are what keeps
    /// the motion on the constraint), so they enter only the auxiliary
    /// speeds' equations.
    pub fn apply_constraint_force(&mut self, magnitude: Expr, at: PointId, direction: Vector) {
        let load = self.constraint_load(magnitude, at, direction);
        self.constraint_forces.extend(load);
    }

    /// The record of a constraint force or torque, if `magnitude` is a
    /// symbol (as [`System::constraint_force`] and
    /// [`System::constraint_torque`] make them; anything else is no
    /// unknown and is not recorded).
    fn constraint_load<At>(
        &self,
        magnitude: Expr,
        at: At,
        direction: Vector,
    ) -> Option<ConstraintLoad<At>> {
        match *self.ctx.node(magnitude) {
            crate::Node::Sym(magnitude) => Some(ConstraintLoad {
                magnitude,
                at,
                direction,
            }),
            _ => None,
        }
    }

    /// A motion (nonholonomic) constraint: `residual` (linear in the
    /// speeds) = 0.
    pub fn motion_constraint(&mut self, residual: Expr) {
        self.motion_constraints.push(residual);
    }

    /// A configuration (holonomic) constraint f(q, t) = 0. Its time
    /// derivative is enforced as a motion constraint; f itself is an output
    /// of the `configuration_residuals` kernel, to watch drift.
    pub fn configuration_constraint(&mut self, residual: Expr) {
        self.configuration_constraints.push(residual);
    }

    /// The speeds the constraints eliminate (one per motion or
    /// configuration constraint), in order.
    pub fn dependent_speeds(&mut self, speeds: &[Expr]) {
        for &e in speeds {
            if let crate::Node::Sym(s) = *self.ctx.node(e) {
                self.dependent.push(s);
            }
        }
    }

    /// An extra scalar output (kernel `outputs`).
    pub fn output(&mut self, name: &str, value: Expr) {
        self.outputs.push((name.into(), value));
    }

    /// Adds a load.
    pub fn load(&mut self, load: Load) {
        self.loads.push(load);
    }

    /// Uniform gravity `g` (a vector) on every body declared so far.
    pub fn gravity(&mut self, g: Vector) {
        for i in 0..self.bodies.len() {
            let m = self.bodies[i].mass;
            let w = self.vectors().scale(&g, m);
            self.loads.push(Load::Force(self.bodies[i].centre, w));
        }
    }

    // ----- kinematics -------------------------------------------------------------

    /// Position of a point relative to the inertial origin — or, for a point
    /// declared from a point whose velocity is declared (whose position the
    /// dynamics do not need), relative to that point.
    pub fn position(&mut self, p: PointId) -> Vector {
        self.points[p.0].position.clone()
    }

    /// Angular velocity of frame `f` in the inertial frame.
    pub fn angular_velocity(&mut self, f: FrameId) -> Vector {
        let mut v = Vector::default();
        let mut cur = f;
        while let Some(p) = self.frames[cur.0].parent {
            let omega = match self.frames[cur.0].rate {
                Rate::Given(w) => w,
                Rate::Angle(axis, angle) => {
                    let zero = self.ctx.zero();
                    let mut w = [zero; 3];
                    w[axis.index()] = self.rate_of(angle);
                    w
                }
            };
            v.0.push((cur, omega));
            v.0.extend(self.frames[cur.0].auxiliary.0.iter().copied());
            cur = p;
        }
        v
    }

    /// q → q̇ (kinematic equations), t → 1, specified → their rates.
    fn first_derivative_map(&mut self) -> HashMap<Symbol, Expr> {
        let mut m: HashMap<Symbol, Expr> = self
            .q
            .iter()
            .copied()
            .zip(self.qdot.iter().copied())
            .collect();
        m.insert(self.t, self.ctx.one());
        for s in &self.specified {
            let r = self.ctx.sym(s[1]);
            m.insert(s[0], r);
        }
        m
    }

    /// The acceleration map: the first-derivative map, u → u̇ symbols, and
    /// specified rates → their accelerations.
    fn second_derivative_map(&mut self, udot: &[Symbol]) -> HashMap<Symbol, Expr> {
        let mut m = self.first_derivative_map();
        for (u, ud) in self.u.clone().into_iter().zip(udot) {
            let e = self.ctx.sym(*ud);
            m.insert(u, e);
        }
        for s in self.specified.clone() {
            let a = self.ctx.sym(s[2]);
            m.insert(s[1], a);
        }
        m
    }

    /// ᴺd/dt of a vector: componentwise derivatives in each block's frame
    /// plus ω_frame × v (transport theorem), using the given symbol map.
    fn dt_inertial(&mut self, v: &Vector, map: &HashMap<Symbol, Expr>) -> Vector {
        let mut out = Vector::default();
        for &(f, c) in &v.0 {
            let dc = self.ctx.derivative_along(&c, map);
            out.0.push((f, [dc[0], dc[1], dc[2]]));
            let w = self.angular_velocity(f);
            let wc = self.vectors().express(&w, f);
            let t = self.vectors().cross3(&wc, &c);
            out.0.push((f, t));
        }
        out
    }

    /// ᴺd/dt of a vector with the independent speeds' derivatives as the
    /// symbols `udot` (e.g. [`Equations::udot`]): a point's acceleration
    /// from its velocity, a frame's angular acceleration from its angular
    /// velocity, for loads coupled in after [`System::kane`].
    pub fn inertial_rate(&mut self, v: &Vector, udot: &[Symbol]) -> Vector {
        let map = self.second_derivative_map(udot);
        self.dt_inertial(v, &map)
    }

    /// The unit declared for a scalar ([`System::set_unit`]), if any.
    pub fn unit_of(&self, name: &str) -> Option<&str> {
        self.units.get(name).map(String::as_str)
    }

    /// The generalized coordinates, then the first-order states (the
    /// kernels' `q`), in order.
    pub fn coordinate_symbols(&self) -> &[Symbol] {
        &self.q
    }

    /// ᴬd/dt of a vector in frame `a` (transport theorem:
    /// ᴬdv/dt = ᴺdv/dt − ω_A × v), through the kinematic equations.
    pub fn dt_in(&mut self, v: &Vector, a: FrameId) -> Vector {
        let map = self.first_derivative_map();
        let dn = self.dt_inertial(v, &map);
        let w = self.angular_velocity(a);
        let wxv = self.vectors().cross(&w, v);
        self.vectors().sub(&dn, &wxv)
    }

    /// Inertial velocity of a point (with its auxiliary terms, if any).
    pub fn velocity(&mut self, p: PointId) -> Vector {
        let mut v = match self.points[p.0].velocity.clone() {
            Some(v) => v,
            None => {
                let pos = self.points[p.0].position.clone();
                let map = self.first_derivative_map();
                let mut v = self.dt_inertial(&pos, &map);
                let anchor = self.points[p.0].anchor;
                // the anchor's declared velocity (its auxiliary terms are its own)
                if let Some(base) = self.points[anchor.0].velocity.clone() {
                    v.0.extend(base.0);
                }
                v
            }
        };
        // its own auxiliary terms and those of the points it is declared from
        let mut cur = Some(p);
        while let Some(c) = cur {
            v.0.extend(self.points[c.0].auxiliary.0.iter().copied());
            cur = self.points[c.0].from;
        }
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A system with a frame A turned by θ (`theta`) about N's z, θ̇ = w
    /// (`w`): the system, N, A and w.
    pub(super) fn turned_frame() -> (System, FrameId, FrameId, Expr) {
        let mut s = System::new("N", "O");
        let n = s.inertial();
        let th = s.coordinate("theta");
        let w = s.speed("w");
        s.set_qdot(th, w);
        let a = s.frame_rotate("A", n, Axis::Z, th);
        (s, n, a, w)
    }

    /// A vector fixed in a spinning frame A has zero derivative in A and
    /// ω × v in N.
    #[test]
    fn transport_theorem() {
        let (mut s, n, a, w) = turned_frame();
        let ax = s.vectors().unit(a, Axis::X);
        let in_a = s.dt_in(&ax, a);
        let comps = s.vectors().express(&in_a, a);
        assert!(
            comps.iter().all(|&c| s.ctx.is_zero(c)),
            "ᴬd/dt of a fixed vector"
        );
        let in_n = s.dt_in(&ax, n);
        let comps = s.vectors().express(&in_n, a);
        let zero = s.ctx.zero();
        assert_eq!(comps, [zero, w, zero]);
    }

    /// A kinematic equation set for a speed (not a coordinate) is an error
    /// of the declaration, reported by `kane`, not a panic or a silent
    /// write to another coordinate's equation.
    #[test]
    fn set_qdot_of_a_non_coordinate_is_an_error() {
        let mut s = System::new("N", "O");
        let th = s.coordinate("theta");
        let w = s.speed("w");
        s.set_qdot(w, th);
        let zero = s.ctx.zero();
        assert_eq!(s.qdot, vec![zero], "theta's equation untouched");
        let err = match s.kane() {
            Ok(_) => String::new(),
            Err(e) => e.to_string(),
        };
        assert!(
            err.contains("`w`") && err.contains("not a generalized coordinate"),
            "{err}"
        );
    }

    /// A point fixed in a frame spinning at θ̇ = w, offset `l` along the
    /// frame's x from a point moving with declared velocity V along N.x:
    /// v = V n_x + l w n_y-rotated, i.e. (V − l w sin θ, l w cos θ, 0).
    #[test]
    fn point_from_a_velocity_declared_point_adds_its_velocity() {
        let (mut s, n, a, _) = turned_frame();
        let big_v = s.ctx.var("V");
        let l = s.ctx.var("l");
        let zero = s.ctx.zero();
        let vv = Vector::new(n, [big_v, zero, zero]);
        let carrier = s.point_with_velocity("C", vv);
        let off = Vector::new(a, [l, zero, zero]);
        let p = s.point("P", carrier, off);
        let v = s.velocity(p);
        let vn = s.vectors().express(&v, n);
        let env = |sym: Symbol| match s.ctx.symbol_name(sym) {
            "theta" => 0.7,
            "w" => 1.3,
            "V" => 2.0,
            "l" => 0.5,
            _ => f64::NAN,
        };
        let got: Vec<f64> = vn.iter().map(|&e| s.ctx.eval(e, &env)).collect();
        let want = [
            2.0 - 0.5 * 1.3 * 0.7f64.sin(),
            0.5 * 1.3 * 0.7f64.cos(),
            0.0,
        ];
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < 1e-14, "{got:?} vs {want:?}");
        }
    }
}
