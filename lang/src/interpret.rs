//! The interpreter: walks a checked [`ir::Model`] and calls
//! `kanegen::mechanics::System` in the phase order of the specification
//! (declarations, frames/points/bodies, kinematics, loads, constraints and
//! outputs, `into_model`), producing the derived `kanegen::model::Model`.
//!
//! The calls, their arguments and their order are those the macro's former
//! code generation printed (operands left to right, each before the call
//! that combines them), so the expression arena — and so every derived
//! expression and generated kernel — is the same whichever door a
//! declaration comes through.

use crate::ir::{self, Axis, Closing, Func, Load, Orientation, ScalarKind, Step, S, V};
use kanegen::mechanics::{self, BodyId, FrameId, PointId, System, Vector, Vectors};
use kanegen::Expr;

/// The locals of a build: the system and what each index of the checked
/// model names (scalar slots, frames, points, coordinates, bodies).
struct Interp {
    s: System,
    model: String,
    /// Scalar slots, frames and points by the checked model's index
    /// (`None` until built: they are built in phase order).
    vars: Vec<Option<Expr>>,
    frames: Vec<Option<FrameId>>,
    points: Vec<Option<PointId>>,
    /// The coordinates, pushed in declaration order (the checked model's
    /// coordinate index), so every entry is `Some`: one lookup serves all
    /// the tables (`lookups!`).
    coordinates: Vec<Option<Expr>>,
    /// The bodies and particles, pushed in declaration order (the checked
    /// model's body index).
    bodies: Vec<Option<BodyId>>,
}

type R<T> = Result<T, kanegen::Error>;

fn axis(a: Axis) -> mechanics::Axis {
    match a {
        Axis::X => mechanics::Axis::X,
        Axis::Y => mechanics::Axis::Y,
        Axis::Z => mechanics::Axis::Z,
    }
}

fn set<T: Copy>(v: &mut Vec<Option<T>>, i: usize, x: T) {
    if v.len() <= i {
        v.resize(i + 1, None);
    }
    if let Some(slot) = v.get_mut(i) {
        *slot = Some(x);
    }
}

/// The interpreter's lookups, one per table: `name(i)` is what the build
/// made of the checked model's index `i`, or the internal error naming it.
macro_rules! lookups {
    ($($name:ident: $table:ident -> $t:ty, $what:literal;)*) => {$(
        fn $name(&self, i: usize) -> R<$t> {
            self.$table
                .get(i)
                .copied()
                .flatten()
                .ok_or_else(|| self.internal($what))
        }
    )*};
}

impl Interp {
    /// An inconsistency of the checked model (a bug of the checks, never a
    /// user's mistake): an error, not a panic.
    fn internal(&self, what: &str) -> kanegen::Error {
        kanegen::Error::Model {
            model: self.model.clone(),
            message: format!("internal: {what} of the checked declaration is undefined"),
        }
    }

    lookups! {
        var: vars -> Expr, "a scalar";
        frame: frames -> FrameId, "a frame";
        point: points -> PointId, "a point";
        coordinate: coordinates -> Expr, "a coordinate";
        body: bodies -> BodyId, "a body";
    }

    fn bin(&mut self, a: &S, b: &S, f: fn(&mut kanegen::Context, Expr, Expr) -> Expr) -> R<Expr> {
        let a = self.scalar(a)?;
        let b = self.scalar(b)?;
        Ok(f(&mut self.s.ctx, a, b))
    }

    fn scalar(&mut self, e: &S) -> R<Expr> {
        Ok(match e {
            S::Int(v) => self.s.ctx.int(*v),
            // the parser rejects non-finite literals; stay total anyway
            S::Float(v) => self.s.ctx.float(if v.is_finite() { *v } else { f64::NAN }),
            S::Var(slot) => self.var(*slot)?,
            S::Pi => self.s.ctx.pi(),
            S::Time => self.s.time(),
            S::Neg(a) => {
                let a = self.scalar(a)?;
                self.s.ctx.neg(a)
            }
            S::Add(a, b) => self.bin(a, b, kanegen::Context::add)?,
            S::Sub(a, b) => self.bin(a, b, kanegen::Context::sub)?,
            S::Mul(a, b) => self.bin(a, b, kanegen::Context::mul)?,
            S::Div(a, b) => self.bin(a, b, kanegen::Context::div)?,
            S::Pow(a, b) => self.bin(a, b, kanegen::Context::pow)?,
            S::Atan2(a, b) => self.bin(a, b, kanegen::Context::atan2)?,
            S::Powi(a, k) => {
                let a = self.scalar(a)?;
                self.s.ctx.powi(a, *k)
            }
            S::Call(f, a) => {
                let a = self.scalar(a)?;
                let c = &mut self.s.ctx;
                match f {
                    Func::Sin => c.sin(a),
                    Func::Cos => c.cos(a),
                    Func::Tan => c.tan(a),
                    Func::Atan => c.atan(a),
                    Func::Exp => c.exp(a),
                    Func::Ln => c.ln(a),
                    Func::Sqrt => c.sqrt(a),
                    Func::Abs => c.abs(a),
                    Func::Sign => c.sign(a),
                }
            }
            S::Dot(a, b) => {
                let a = self.vector(a)?;
                let b = self.vector(b)?;
                self.s.vectors().dot(&a, &b)
            }
        })
    }

    fn triple(&mut self, c: &[S; 3]) -> R<[Expr; 3]> {
        let [a, b, cc] = c;
        let a = self.scalar(a)?;
        let b = self.scalar(b)?;
        let cc = self.scalar(cc)?;
        Ok([a, b, cc])
    }

    fn matrix(&mut self, m: &[[S; 3]; 3]) -> R<[[Expr; 3]; 3]> {
        let [r0, r1, r2] = m;
        let r0 = self.triple(r0)?;
        let r1 = self.triple(r1)?;
        let r2 = self.triple(r2)?;
        Ok([r0, r1, r2])
    }

    fn vbin(
        &mut self,
        a: &V,
        b: &V,
        f: fn(&mut Vectors<'_>, &Vector, &Vector) -> Vector,
    ) -> R<Vector> {
        let a = self.vector(a)?;
        let b = self.vector(b)?;
        Ok(f(&mut self.s.vectors(), &a, &b))
    }

    fn vector(&mut self, e: &V) -> R<Vector> {
        Ok(match e {
            V::Components(f, c) => {
                let f = self.frame(*f)?;
                let c = self.triple(c)?;
                Vector::new(f, c)
            }
            V::Unit(f, a) => {
                let f = self.frame(*f)?;
                self.s.vectors().unit(f, axis(*a))
            }
            V::Velocity(p) => {
                let p = self.point(*p)?;
                self.s.velocity(p)
            }
            V::AngularVelocity(f) => {
                let f = self.frame(*f)?;
                self.s.angular_velocity(f)
            }
            V::Position(p) => {
                let p = self.point(*p)?;
                self.s.position(p)
            }
            V::Zero => {
                let z = self.s.ctx.zero();
                let n = self.s.inertial();
                Vector::new(n, [z, z, z])
            }
            V::Cross(a, b) => self.vbin(a, b, |v, a, b| v.cross(a, b))?,
            V::Add(a, b) => self.vbin(a, b, |v, a, b| v.add(a, b))?,
            V::Sub(a, b) => self.vbin(a, b, |v, a, b| v.sub(a, b))?,
            V::Neg(a) => {
                let a = self.vector(a)?;
                self.s.vectors().neg(&a)
            }
            V::Scale(k, a) => {
                let k = self.scalar(k)?;
                let a = self.vector(a)?;
                self.s.vectors().scale(&a, k)
            }
        })
    }

    /// Phase 1: parameters and inputs, then the other scalars in
    /// declaration order.
    fn declarations(&mut self, m: &ir::Model) {
        let order = [ScalarKind::Parameter, ScalarKind::Input];
        let firsts = m.scalars.iter().filter(|x| order.contains(&x.kind));
        let rest = m.scalars.iter().filter(|x| !order.contains(&x.kind));
        for sc in firsts.chain(rest) {
            let name = sc.name.as_str();
            let v = match sc.kind {
                // a rotor's quantity or an implicit unknown: a placeholder
                // (the coupling, resp. the Newton solution, replaces it)
                ScalarKind::Parameter
                | ScalarKind::Input
                | ScalarKind::Rotor
                | ScalarKind::Implicit => self.s.ctx.var(name),
                ScalarKind::Coordinate => {
                    let v = self.s.coordinate(name);
                    self.coordinates.push(Some(v));
                    v
                }
                ScalarKind::Speed => self.s.speed(name),
                ScalarKind::AuxiliarySpeed => self.s.auxiliary_speed(name),
                ScalarKind::ConstraintForce => self.s.constraint_force(name),
                ScalarKind::ConstraintTorque => self.s.constraint_torque(name),
                ScalarKind::State => {
                    // after every coordinate: its index follows theirs
                    let v = self.s.state(name);
                    self.coordinates.push(Some(v));
                    v
                }
                ScalarKind::Specified => {
                    // the value, then its rate and acceleration
                    let [v, r, a] = self.s.specified(name);
                    set(&mut self.vars, sc.slot + 1, r);
                    set(&mut self.vars, sc.slot + 2, a);
                    v
                }
            };
            set(&mut self.vars, sc.slot, v);
            let unit_kind = !order.contains(&sc.kind);
            if let (true, Some(u)) = (unit_kind, &sc.unit) {
                self.s.set_unit(name, u);
            }
        }
    }

    /// Phase 2: one frame, point, body or particle.
    fn step(&mut self, st: &Step) -> R<()> {
        match st {
            Step::Frame {
                frame,
                name,
                parent,
                orientation,
            } => {
                let p = self.frame(*parent)?;
                let f = match orientation {
                    Orientation::Rotate { axis: a, angle } => {
                        let angle = self.scalar(angle)?;
                        self.s.frame_rotate(name, p, axis(*a), angle)
                    }
                    Orientation::Sequence { steps, omega } => {
                        let mut angles = Vec::with_capacity(steps.len());
                        for (_, e) in steps {
                            angles.push(self.scalar(e)?);
                        }
                        let w = match omega {
                            Some(w) => Some(self.triple(w)?),
                            None => None,
                        };
                        let axes: Vec<_> = steps.iter().map(|(a, _)| axis(*a)).collect();
                        self.s.frame_sequence(name, p, &axes, &angles, w)
                    }
                    Orientation::Dcm { dcm, omega } => {
                        let d = self.matrix(dcm)?;
                        let w = self.triple(omega)?;
                        self.s.frame_dcm(name, p, d, w)
                    }
                    Orientation::Quaternion { parts, omega } => {
                        let e = [
                            self.coordinate(parts[0])?,
                            self.coordinate(parts[1])?,
                            self.coordinate(parts[2])?,
                            self.coordinate(parts[3])?,
                        ];
                        let w = self.triple(omega)?;
                        self.s.frame_quaternion(name, p, e, w)
                    }
                };
                set(&mut self.frames, *frame, f);
            }
            Step::Point {
                point,
                name,
                from,
                offset,
            } => {
                let from = self.point(*from)?;
                let o = self.vector(offset)?;
                let p = self.s.point(name, from, o);
                set(&mut self.points, *point, p);
            }
            Step::PointVelocity {
                point,
                name,
                velocity,
            } => {
                let v = self.vector(velocity)?;
                let p = self.s.point_with_velocity(name, v);
                set(&mut self.points, *point, p);
            }
            Step::Body {
                name,
                mass,
                centre,
                frame,
                inertia,
                inertia_frame,
                about,
            } => {
                let (c, f, fi) = (
                    self.point(*centre)?,
                    self.frame(*frame)?,
                    self.frame(*inertia_frame)?,
                );
                let about = match about {
                    Some(a) => Some(self.point(*a)?),
                    None => None,
                };
                let m = self.scalar(mass)?;
                let i = self.matrix(inertia)?;
                let b = self.s.body(name, m, c, f, i, fi);
                if let Some(a) = about {
                    self.s.inertia_about(b, a);
                }
                self.bodies.push(Some(b));
            }
            Step::Particle { name, mass, at } => {
                let p = self.point(*at)?;
                let m = self.scalar(mass)?;
                let b = self.s.particle(name, m, p);
                self.bodies.push(Some(b));
            }
        }
        Ok(())
    }

    /// Phase 4: gravity, one load, impulse, auxiliary (angular) velocity,
    /// constraint force or torque, or ejection.
    fn load(&mut self, l: &Load) -> R<()> {
        use mechanics::Load::{Force, Torque};
        match l {
            Load::Gravity(g) => self.vector(g).map(|g| self.s.gravity(g)),
            Load::Force(p, f) => self.apply(self.point(*p), f, |s, p, f| s.load(Force(p, f))),
            Load::Torque(fr, t) => self.apply(self.frame(*fr), t, |s, f, t| s.load(Torque(f, t))),
            Load::Impulse(p, j) => self.apply(self.point(*p), j, System::impulse),
            Load::AuxiliaryVelocity(p, v) => {
                self.apply(self.point(*p), v, System::auxiliary_velocity)
            }
            Load::AuxiliaryAngularVelocity(f, w) => {
                self.apply(self.frame(*f), w, System::auxiliary_angular_velocity)
            }
            Load::ConstraintForce(slot, p, d) => {
                let lam = self.var(*slot)?;
                self.apply(self.point(*p), d, |s, p, d| {
                    s.apply_constraint_force(lam, p, d)
                })
            }
            Load::ConstraintTorque(slot, f, d) => {
                let m = self.var(*slot)?;
                self.apply(self.frame(*f), d, |s, f, d| {
                    s.apply_constraint_torque(m, f, d)
                })
            }
            Load::Ejection(b, p, rate, vel) => {
                let b = self.body(*b)?;
                let p = self.point(*p)?;
                let r = self.scalar(rate)?;
                let v = self.vector(vel)?;
                self.s.ejection(b, p, r, v);
                Ok(())
            }
        }
    }

    /// Builds the vector `v` and hands it to `apply` with `at`, the point
    /// or frame looked up before it (the operands in order, left to right).
    fn apply<I>(&mut self, at: R<I>, v: &V, apply: impl FnOnce(&mut System, I, Vector)) -> R<()> {
        let at = at?;
        let v = self.vector(v)?;
        apply(&mut self.s, at, v);
        Ok(())
    }

    /// Phase 5: one constraint, the dependent speeds or an output.
    fn closing(&mut self, c: &Closing) -> R<()> {
        match c {
            Closing::Motion(r) => {
                let r = self.scalar(r)?;
                self.s.motion_constraint(r);
            }
            Closing::Configuration(r) => {
                let r = self.scalar(r)?;
                self.s.configuration_constraint(r);
            }
            Closing::Dependent(slots) => {
                let mut ids = Vec::with_capacity(slots.len());
                for x in slots {
                    ids.push(self.var(*x)?);
                }
                self.s.dependent_speeds(&ids);
            }
            Closing::Output(name, value) => {
                let v = self.scalar(value)?;
                self.s.output(name, v);
            }
        }
        Ok(())
    }
}

fn param(p: &ir::Param) -> mechanics::Param {
    mechanics::Param {
        name: p.name.clone(),
        unit: p.unit.clone(),
        baked: p.baked.map(|b| if b.is_finite() { b } else { f64::NAN }),
    }
}

/// Builds and derives a checked declaration. `source` is the declaring file
/// (recorded in the model), `declaration` the text fingerprinted into its
/// manifest.
pub fn build(
    m: &ir::Model,
    source: &str,
    declaration: &str,
    jacobians: bool,
) -> R<kanegen::model::Model> {
    if let Some(r) = &m.rotor {
        return rotor(m, r, source, declaration);
    }
    let mut s = System::new(&m.inertial, &m.origin);
    s.set_jacobians(jacobians);
    let (n, o) = (s.inertial(), s.origin());
    let mut it = Interp {
        s,
        model: m.name.clone(),
        vars: Vec::new(),
        frames: vec![Some(n)],
        points: vec![Some(o)],
        coordinates: Vec::new(),
        bodies: Vec::new(),
    };
    it.declarations(m);
    for st in &m.steps {
        it.step(st)?;
    }
    // the implicit unknowns: solved before anything names them
    for im in &m.implicits {
        let x = it.var(im.slot)?;
        let residual = it.scalar(&im.residual)?;
        let start = it.scalar(&im.start)?;
        let sym = match it.s.ctx.node(x) {
            kanegen::Node::Sym(s) => *s,
            _ => return Err(it.internal("an implicit unknown")),
        };
        let (solution, _) = kanegen::newton::newton(&mut it.s.ctx, residual, sym, start, im.steps);
        set(&mut it.vars, im.slot, solution);
    }
    // phase 3: kinematic equations
    for (i, rate) in &m.kinematics {
        let q = it.coordinate(*i)?;
        let r = it.scalar(rate)?;
        it.s.set_qdot(q, r);
    }
    for l in &m.loads {
        it.load(l)?;
    }
    for c in &m.closing {
        it.closing(c)?;
    }
    for (name, unit) in &m.output_units {
        it.s.set_unit(name, unit);
    }
    // phase 6
    let params: Vec<_> = m.params.iter().map(param).collect();
    let inputs: Vec<_> = m.inputs.iter().map(param).collect();
    if let Some(mt) = &m.mount {
        return mounted(it, m, mt, source, declaration, &params, &inputs);
    }
    it.s.into_model(
        mechanics::ModelInfo {
            name: &m.name,
            title: &m.title,
            source,
            declaration,
        },
        &params,
        &inputs,
    )
}

/// A vehicle with a mounted rotor: its system, the rotor's fields
/// evaluated, coupled by `kanegen::rotor::mounted::couple`.
fn mounted(
    mut it: Interp,
    m: &ir::Model,
    mt: &ir::Mount,
    source: &str,
    declaration: &str,
    params: &[mechanics::Param],
    inputs: &[mechanics::Param],
) -> R<kanegen::model::Model> {
    let mut v = Vec::with_capacity(mt.scalars.len());
    for s in &mt.scalars {
        v.push(it.scalar(s)?);
    }
    let gravity = match m.loads.iter().find_map(|l| match l {
        Load::Gravity(g) => Some(g),
        _ => None,
    }) {
        Some(g) => Some(it.vector(g)?),
        None => None,
    };
    let hub = it.point(mt.hub)?;
    let shaft = it.frame(mt.shaft)?;
    let n: Vec<&str> = mt.names.iter().map(String::as_str).collect();
    if v.len() != 17 || n.len() != 16 {
        return Err(it.internal("a mounted rotor's field"));
    }
    let mount = kanegen::rotor::mounted::Mount {
        name: &mt.name,
        hub,
        shaft,
        gravity,
        dimensional: [v[0], v[1], v[2], v[3], v[4]],
        params: [v[5], v[6], v[7], v[8], v[9], v[10], v[11]],
        controls: [v[12], v[13], v[14], v[15]],
        teeter: v[16],
        inflow_steps: mt.inflow_steps,
        flapping: [n[0], n[1], n[2]],
        rates: [n[3], n[4], n[5]],
        quantities: kanegen::rotor::mounted::Quantities {
            wind: [n[6], n[7]],
            inflow: n[8],
            inflow_residual: n[9],
            loads: [n[10], n[11], n[12], n[13], n[14], n[15]],
        },
    };
    let outputs: Vec<(String, Option<String>)> = m
        .closing
        .iter()
        .filter_map(|c| match c {
            Closing::Output(name, _) => Some((
                name.clone(),
                m.output_units
                    .iter()
                    .find(|(n, _)| n == name)
                    .map(|(_, u)| u.clone()),
            )),
            _ => None,
        })
        .collect();
    kanegen::rotor::mounted::couple(
        it.s,
        &mount,
        mechanics::ModelInfo {
            name: &m.name,
            title: &m.title,
            source,
            declaration,
        },
        params,
        inputs,
        &outputs,
    )
}

/// A rotor declared alone: the generator's rotor component under the
/// declaration's names, its `params` and `inputs` in declaration order
/// (unit "1" where the declaration gives none).
fn rotor(
    m: &ir::Model,
    r: &ir::Rotor,
    source: &str,
    declaration: &str,
) -> R<kanegen::model::Model> {
    fn layout(ps: &[ir::Param]) -> Vec<(&str, &str)> {
        ps.iter()
            .map(|p| (p.name.as_str(), p.unit.as_deref().unwrap_or("1")))
            .collect()
    }
    let [a0, a1, b1, a0_rate, a1_rate, b1_rate] = r.flapping.each_ref().map(String::as_str);
    kanegen::rotor::component(&kanegen::rotor::ComponentNames {
        name: &m.name,
        title: &m.title,
        source,
        declaration,
        params: r.params.each_ref().map(String::as_str),
        inputs: r.inputs.each_ref().map(String::as_str),
        flapping: [a0, a1, b1],
        rates: [a0_rate, a1_rate, b1_rate],
        param_layout: layout(&m.params),
        input_layout: layout(&m.inputs),
    })
}
