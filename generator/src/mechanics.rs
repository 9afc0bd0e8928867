//! Multibody mechanics and Kane's method.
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

use crate::expr::{Context, Expr, Symbol};
use std::collections::HashMap;

/// A reference frame of a [`System`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct FrameId(usize);

/// A point of a [`System`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PointId(usize);

/// A vector: a sum of blocks of components, each in the basis of one frame.
#[derive(Clone, Debug, Default)]
pub struct Vector(pub Vec<(FrameId, [Expr; 3])>);

/// A 3×3 dyadic given by its components in one frame's basis.
#[derive(Clone, Debug)]
pub struct Dyadic {
    /// The basis.
    pub frame: FrameId,
    /// Components.
    pub m: [[Expr; 3]; 3],
}

struct Frame {
    name: String,
    parent: Option<FrameId>,
    /// columns: this frame's basis vectors in the parent's basis
    /// (v_parent = dcm · v_self)
    dcm: [[Expr; 3]; 3],
    /// angular velocity relative to the parent, in this frame's basis
    omega: [Expr; 3],
}

struct Point {
    name: String,
    /// position relative to the inertial origin
    position: Vector,
    /// velocity in the inertial frame, when declared (else d/dt of position)
    velocity: Option<Vector>,
}

/// A rigid body (or, with zero inertia, a particle).
pub struct Body {
    /// Name.
    pub name: String,
    /// Mass.
    pub mass: Expr,
    /// Mass centre.
    pub centre: PointId,
    /// Body frame.
    pub frame: FrameId,
    /// Central inertia dyadic.
    pub inertia: Dyadic,
}

/// An applied load.
pub enum Load {
    /// A force applied at a point.
    Force(PointId, Vector),
    /// A torque applied to a frame's body.
    Torque(FrameId, Vector),
}

/// Kane's equations of a system.
pub struct Equations {
    /// M(q,t), n×n, row-major.
    pub mass_matrix: Vec<Vec<Expr>>,
    /// f(q,u,t).
    pub forcing: Vec<Expr>,
    /// q̇ as functions of (q, u, t).
    pub qdot: Vec<Expr>,
}

/// A multibody system under construction.
pub struct System {
    /// The expression arena.
    pub ctx: Context,
    frames: Vec<Frame>,
    points: Vec<Point>,
    /// Generalized coordinates.
    pub q: Vec<Symbol>,
    /// Their kinematic differential equations q̇ᵢ = …
    pub qdot: Vec<Expr>,
    /// Generalized speeds.
    pub u: Vec<Symbol>,
    /// Time.
    pub t: Symbol,
    /// Specified functions: (value, rate, acceleration) symbols.
    pub specified: Vec<[Symbol; 3]>,
    /// Bodies.
    pub bodies: Vec<Body>,
    /// Loads.
    pub loads: Vec<Load>,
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
    fn index(self) -> usize {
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
                omega: [zero; 3],
            }],
            points: vec![Point {
                name: origin.into(),
                position: Vector::default(),
                velocity: Some(Vector::default()),
            }],
            q: vec![],
            qdot: vec![],
            u: vec![],
            t,
            specified: vec![],
            bodies: vec![],
            loads: vec![],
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

    /// A frame's name.
    pub fn frame_name(&self, f: FrameId) -> &str {
        &self.frames[f.0].name
    }

    /// A point's name.
    pub fn point_name(&self, p: PointId) -> &str {
        &self.points[p.0].name
    }

    /// Declares a generalized coordinate with its kinematic equation
    /// q̇ = `rate` (set later with [`System::set_qdot`] if it needs speeds).
    pub fn coordinate(&mut self, name: &str) -> Expr {
        let s = self.ctx.symbol(name);
        self.q.push(s);
        let z = self.ctx.zero();
        self.qdot.push(z);
        self.ctx.sym(s)
    }

    /// Sets the kinematic differential equation of coordinate `i`.
    pub fn set_qdot(&mut self, i: usize, rate: Expr) {
        self.qdot[i] = rate;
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
        self.frames.push(Frame {
            name: name.into(),
            parent: Some(parent),
            dcm,
            omega,
        });
        FrameId(self.frames.len() - 1)
    }

    /// A frame rotated from `parent` by `angle` about their common `axis`;
    /// its angular velocity is `angle_rate` about that axis. With the
    /// coordinate's time derivative as the rate, the angular velocity is
    /// derived from the orientation.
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
    pub fn sequence_dcm(&mut self, axes: &[Axis], angles: &[Expr]) -> [[Expr; 3]; 3] {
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
    /// orientation through intermediate frames (each angle's rate from the
    /// kinematic equations).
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
                    let rate = self.rate_of(angle);
                    let n = if k + 1 == axes.len() {
                        name.to_string()
                    } else {
                        format!("{name}_{k}")
                    };
                    cur = self.frame_simple(&n, cur, axis, angle, rate);
                }
                cur
            }
        }
    }

    /// The time derivative of a coordinate expression through the kinematic
    /// equations (e.g. θ̇ for a coordinate θ).
    pub fn rate_of(&mut self, e: Expr) -> Expr {
        let map = self.first_derivative_map();
        self.ctx.time_derivative(e, &map)
    }

    /// A point at `offset` from `from`.
    pub fn point(&mut self, name: &str, from: PointId, offset: Vector) -> PointId {
        let mut position = self.points[from.0].position.clone();
        position.0.extend(offset.0);
        self.points.push(Point {
            name: name.into(),
            position,
            velocity: None,
        });
        PointId(self.points.len() - 1)
    }

    /// A point whose inertial velocity is declared (e.g. body-axis speeds);
    /// its position is not needed by the dynamics.
    pub fn point_with_velocity(&mut self, name: &str, velocity: Vector) -> PointId {
        self.points.push(Point {
            name: name.into(),
            position: Vector::default(),
            velocity: Some(velocity),
        });
        PointId(self.points.len() - 1)
    }

    /// A vector with components in one frame.
    pub fn vector(&self, frame: FrameId, c: [Expr; 3]) -> Vector {
        Vector(vec![(frame, c)])
    }

    /// Adds a rigid body.
    pub fn body(
        &mut self,
        name: &str,
        mass: Expr,
        centre: PointId,
        frame: FrameId,
        inertia: [[Expr; 3]; 3],
    ) {
        self.bodies.push(Body {
            name: name.into(),
            mass,
            centre,
            frame,
            inertia: Dyadic { frame, m: inertia },
        });
    }

    /// Adds a load.
    pub fn load(&mut self, load: Load) {
        self.loads.push(load);
    }

    /// Uniform gravity `g` (a vector) on every body.
    pub fn gravity(&mut self, g: Vector) {
        for i in 0..self.bodies.len() {
            let m = self.bodies[i].mass;
            let w = self.scale(&g, m);
            self.loads.push(Load::Force(self.bodies[i].centre, w));
        }
    }

    // ----- vector algebra ---------------------------------------------------------

    fn ancestors(&self, f: FrameId) -> Vec<FrameId> {
        let mut v = vec![f];
        let mut cur = f;
        while let Some(p) = self.frames[cur.0].parent {
            v.push(p);
            cur = p;
        }
        v
    }

    fn mat_vec(&mut self, m: &[[Expr; 3]; 3], v: &[Expr; 3], transpose: bool) -> [Expr; 3] {
        let c = &mut self.ctx;
        let mut out = [v[0]; 3];
        for (i, o) in out.iter_mut().enumerate() {
            let terms: Vec<Expr> = (0..3)
                .map(|j| c.mul(if transpose { m[j][i] } else { m[i][j] }, v[j]))
                .collect();
            *o = c.add_all(terms);
        }
        out
    }

    /// Components of `c` (in frame `from`) in the basis of frame `to`, through
    /// their lowest common ancestor.
    pub fn transform(&mut self, c: [Expr; 3], from: FrameId, to: FrameId) -> [Expr; 3] {
        if from == to {
            return c;
        }
        let up = self.ancestors(from);
        let down = self.ancestors(to);
        let common = *up.iter().find(|f| down.contains(f)).unwrap_or(&FrameId(0));
        let mut v = c;
        for f in up.iter().take_while(|&&f| f != common) {
            let dcm = self.frames[f.0].dcm;
            v = self.mat_vec(&dcm, &v, false);
        }
        let path: Vec<FrameId> = down.iter().take_while(|&&f| f != common).copied().collect();
        for f in path.iter().rev() {
            let dcm = self.frames[f.0].dcm;
            v = self.mat_vec(&dcm, &v, true);
        }
        v
    }

    /// The vector's components in frame `f`.
    pub fn express(&mut self, v: &Vector, f: FrameId) -> [Expr; 3] {
        let zero = self.ctx.zero();
        let mut acc = [zero; 3];
        for &(g, c) in &v.0 {
            let t = self.transform(c, g, f);
            for i in 0..3 {
                acc[i] = self.ctx.add(acc[i], t[i]);
            }
        }
        acc
    }

    /// k·v.
    pub fn scale(&mut self, v: &Vector, k: Expr) -> Vector {
        Vector(
            v.0.iter()
                .map(|&(f, c)| (f, c.map(|x| self.ctx.mul(k, x))))
                .collect(),
        )
    }

    /// a·b.
    pub fn dot(&mut self, a: &Vector, b: &Vector) -> Expr {
        let mut terms = Vec::new();
        for &(f, c) in &a.0 {
            let bc = self.express(b, f);
            for i in 0..3 {
                terms.push(self.ctx.mul(c[i], bc[i]));
            }
        }
        self.ctx.add_all(terms)
    }

    fn cross3(&mut self, a: &[Expr; 3], b: &[Expr; 3]) -> [Expr; 3] {
        let c = &mut self.ctx;
        let mut out = [a[0]; 3];
        for (i, o) in out.iter_mut().enumerate() {
            let (j, k) = ((i + 1) % 3, (i + 2) % 3);
            let p = c.mul(a[j], b[k]);
            let q = c.mul(a[k], b[j]);
            *o = c.sub(p, q);
        }
        out
    }

    /// a×b, in the basis of `f`.
    pub fn cross_in(&mut self, a: &Vector, b: &Vector, f: FrameId) -> Vector {
        let ac = self.express(a, f);
        let bc = self.express(b, f);
        let c = self.cross3(&ac, &bc);
        Vector(vec![(f, c)])
    }

    /// Angular velocity of frame `f` in the inertial frame.
    pub fn angular_velocity(&self, f: FrameId) -> Vector {
        let mut v = Vector::default();
        let mut cur = f;
        loop {
            let fr = &self.frames[cur.0];
            match fr.parent {
                Some(p) => {
                    v.0.push((cur, fr.omega));
                    cur = p;
                }
                None => return v,
            }
        }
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
            let wc = self.express(&w, f);
            let t = self.cross3(&wc, &c);
            out.0.push((f, t));
        }
        out
    }

    /// Inertial velocity of a point.
    pub fn velocity(&mut self, p: PointId) -> Vector {
        if let Some(v) = self.points[p.0].velocity.clone() {
            return v;
        }
        let pos = self.points[p.0].position.clone();
        let map = self.first_derivative_map();
        self.dt_inertial(&pos, &map)
    }

    /// Kane's equations in mass-matrix form.
    pub fn kane(&mut self) -> Equations {
        let n = self.u.len();
        let udot: Vec<Symbol> = self
            .u
            .clone()
            .iter()
            .map(|&u| {
                let name = format!("{}_dot", self.ctx.symbol_name(u));
                self.ctx.symbol(&name)
            })
            .collect();
        let amap = self.second_derivative_map(&udot);
        let zero = self.ctx.zero();
        let mut fr = vec![zero; n];
        let mut frstar = vec![zero; n];

        // generalized active forces: each load and its point's velocity (or
        // its frame's angular velocity) expressed once, in the velocity's
        // natural basis; partial velocities are derivatives of the components
        for li in 0..self.loads.len() {
            let (vel, load) = match &self.loads[li] {
                Load::Force(p, f) => (Ok(*p), f.clone()),
                Load::Torque(fr_id, t) => (Err(*fr_id), t.clone()),
            };
            let vel = match vel {
                Ok(p) => self.velocity(p),
                Err(f) => self.angular_velocity(f),
            };
            let basis = natural_basis(&vel);
            let lc = self.express(&load, basis);
            let vc = self.express(&vel, basis);
            for (r, acc) in fr.iter_mut().enumerate() {
                let ur = self.u[r];
                let terms: Vec<Expr> = (0..3)
                    .map(|i| {
                        let d = self.ctx.diff(vc[i], ur);
                        self.ctx.mul(d, lc[i])
                    })
                    .collect();
                let d = self.ctx.add_all(terms);
                *acc = self.ctx.add(*acc, d);
            }
        }

        // generalized inertia forces: translation in the velocity's natural
        // basis, rotation in the body frame
        for bi in 0..self.bodies.len() {
            let (mass, centre, frame, inertia) = {
                let b = &self.bodies[bi];
                (b.mass, b.centre, b.frame, b.inertia.m)
            };
            let v = self.velocity(centre);
            let basis = natural_basis(&v);
            let vc = self.express(&v, basis);
            let vb = Vector(vec![(basis, vc)]);
            let a = self.dt_inertial(&vb, &amap);
            let ac = self.express(&a, basis);
            let w = self.angular_velocity(frame);
            let wc = self.express(&w, frame);
            // α = ᴺdω/dt = ᴮdω/dt (ω × ω = 0): differentiate B-components
            let alpha = self.ctx.derivative_along(&wc, &amap);
            let iw = self.mat_vec(&inertia, &wc, false);
            let ia = self.mat_vec(&inertia, &[alpha[0], alpha[1], alpha[2]], false);
            let gyro = self.cross3(&wc, &iw);
            let tstar: [Expr; 3] = std::array::from_fn(|i| {
                let s = self.ctx.add(ia[i], gyro[i]);
                self.ctx.neg(s)
            });
            let rstar: [Expr; 3] = std::array::from_fn(|i| {
                let s = self.ctx.mul(mass, ac[i]);
                self.ctx.neg(s)
            });
            for (r, acc) in frstar.iter_mut().enumerate() {
                let ur = self.u[r];
                let mut terms = vec![*acc];
                for i in 0..3 {
                    let dv = self.ctx.diff(vc[i], ur);
                    terms.push(self.ctx.mul(dv, rstar[i]));
                    let dw = self.ctx.diff(wc[i], ur);
                    terms.push(self.ctx.mul(dw, tstar[i]));
                }
                *acc = self.ctx.add_all(terms);
            }
        }

        // M = −∂F*/∂u̇, f = F + F*|u̇=0
        let zero_udot: HashMap<Symbol, Expr> = udot.iter().map(|&s| (s, zero)).collect();
        let mut mass_matrix = vec![vec![zero; n]; n];
        let mut forcing = vec![zero; n];
        for r in 0..n {
            for s in 0..n {
                let d = self.ctx.diff(frstar[r], udot[s]);
                mass_matrix[r][s] = self.ctx.neg(d);
            }
            let rest = self.ctx.subst(frstar[r], &zero_udot);
            forcing[r] = self.ctx.add(fr[r], rest);
        }
        Equations {
            mass_matrix,
            forcing,
            qdot: self.qdot.clone(),
        }
    }
}

/// The basis a vector is simplest in: its frame if it has one block, else
/// the inertial frame (where a sum over a chain of frames has plain
/// components, and differentiating them needs no transport term).
fn natural_basis(v: &Vector) -> FrameId {
    match v.0.as_slice() {
        [(f, _)] => *f,
        _ => FrameId(0),
    }
}

/// Solves M x = f symbolically by an LDLᵀ factorisation unrolled over the
/// structure of M (symbolic zeros drop out). Returns x and the pivots dᵢ,
/// which must be strictly positive for M symmetric positive definite.
pub fn ldlt_solve(ctx: &mut Context, m: &[Vec<Expr>], f: &[Expr]) -> (Vec<Expr>, Vec<Expr>) {
    let n = f.len();
    let zero = ctx.zero();
    let mut l = vec![vec![zero; n]; n];
    let mut d = vec![zero; n];
    let mut dinv = vec![zero; n];
    for j in 0..n {
        let mut terms = vec![m[j][j]];
        for k in 0..j {
            if !ctx.is_zero(l[j][k]) {
                let l2 = ctx.powi(l[j][k], 2);
                let t = ctx.mul(l2, d[k]);
                terms.push(ctx.neg(t));
            }
        }
        d[j] = ctx.add_all(terms);
        dinv[j] = ctx.powi(d[j], -1);
        for i in j + 1..n {
            let mut terms = vec![m[i][j]];
            for k in 0..j {
                if !ctx.is_zero(l[i][k]) && !ctx.is_zero(l[j][k]) {
                    let t = ctx.mul_all([l[i][k], l[j][k], d[k]]);
                    terms.push(ctx.neg(t));
                }
            }
            let s = ctx.add_all(terms);
            l[i][j] = ctx.mul(s, dinv[j]);
        }
    }
    // L y = f
    let mut y = vec![zero; n];
    for i in 0..n {
        let mut terms = vec![f[i]];
        for k in 0..i {
            if !ctx.is_zero(l[i][k]) {
                let t = ctx.mul(l[i][k], y[k]);
                terms.push(ctx.neg(t));
            }
        }
        y[i] = ctx.add_all(terms);
    }
    // D z = y ; Lᵀ x = z
    let mut x = vec![zero; n];
    for i in (0..n).rev() {
        let mut terms = vec![ctx.mul(y[i], dinv[i])];
        for k in i + 1..n {
            if !ctx.is_zero(l[k][i]) {
                let t = ctx.mul(l[k][i], x[k]);
                terms.push(ctx.neg(t));
            }
        }
        x[i] = ctx.add_all(terms);
    }
    (x, d)
}

/// How one symbol enters a Kane model's kernels.
#[derive(Clone, Debug)]
pub struct Param {
    /// Symbol name.
    pub name: String,
    /// Unit, if declared.
    pub unit: Option<String>,
    /// `Some(v)`: baked into the kernels as the number v at generation time.
    pub baked: Option<f64>,
}

/// What a Kane model is called and where it comes from.
pub struct ModelInfo<'a> {
    /// Module name.
    pub name: &'a str,
    /// One-line description.
    pub title: &'a str,
    /// Declaration file (relative to the workspace root).
    pub source: &'a str,
    /// The declaration's text (fingerprinted into the manifest).
    pub declaration: &'a str,
}

impl System {
    /// Derives Kane's equations and packages them as a [`crate::model::Model`]
    /// with kernels `mass_matrix`, `forcing`, `qdot`, `udot` (unrolled LDLᵀ,
    /// `Err` on a non-positive pivot) and `rhs` = [q̇; u̇]. Every kernel takes
    /// `(t, q, u, params, specified, inputs)`; `specified` holds value, rate
    /// and acceleration of each specified function in turn.
    pub fn into_model(
        mut self,
        info: ModelInfo<'_>,
        params: &[Param],
        inputs: &[Param],
    ) -> Result<crate::model::Model, crate::Error> {
        use crate::emit::{ArgSpec, CompositeSpec, KernelSpec, Shape};
        use crate::model::{fingerprint, Group, Model, Signal};
        let eqs = self.kane();
        let n = self.u.len();
        let nq = self.q.len();
        let c = &mut self.ctx;
        // bake parameters
        let mut bake: HashMap<Symbol, Expr> = HashMap::new();
        for p in params {
            if let Some(v) = p.baked {
                let s = c.symbol(&p.name);
                let k = c.float(v);
                bake.insert(s, k);
            }
        }
        let mut flat: Vec<Expr> = eqs.mass_matrix.iter().flatten().copied().collect();
        flat.extend(&eqs.forcing);
        flat.extend(&eqs.qdot);
        let flat = c.subst_many(&flat, &bake);
        let m: Vec<Vec<Expr>> = flat[..n * n].chunks(n.max(1)).map(|r| r.to_vec()).collect();
        let f = flat[n * n..n * n + n].to_vec();
        let qd = flat[n * n + n..].to_vec();
        let (udot, pivots) = ldlt_solve(c, &m, &f);

        let sym_list = |c: &mut Context, ps: &[Param]| -> Vec<Symbol> {
            ps.iter()
                .filter(|p| p.baked.is_none())
                .map(|p| c.symbol(&p.name))
                .collect()
        };
        let param_syms = sym_list(c, params);
        let input_syms = sym_list(c, inputs);
        let spec_syms: Vec<Symbol> = self.specified.iter().flatten().copied().collect();
        let args = vec![
            ArgSpec {
                name: "t".into(),
                symbols: vec![self.t],
                scalar: true,
            },
            ArgSpec {
                name: "q".into(),
                symbols: self.q.clone(),
                scalar: false,
            },
            ArgSpec {
                name: "u".into(),
                symbols: self.u.clone(),
                scalar: false,
            },
            ArgSpec {
                name: "params".into(),
                symbols: param_syms,
                scalar: false,
            },
            ArgSpec {
                name: "specified".into(),
                symbols: spec_syms.clone(),
                scalar: false,
            },
            ArgSpec {
                name: "inputs".into(),
                symbols: input_syms,
                scalar: false,
            },
        ];
        let kernel =
            |name: &str, doc: &str, shape: Shape, outputs: Vec<Expr>, guards: Vec<Expr>| {
                KernelSpec {
                    name: name.into(),
                    doc: doc.into(),
                    args: args.clone(),
                    shape,
                    outputs,
                    guards,
                }
            };
        let kernels = vec![
            kernel("mass_matrix", "Mass matrix M(q, t) of Kane's equations M u̇ = f (row-major, symmetric).", Shape::Matrix(n, n), m.iter().flatten().copied().collect(), vec![]),
            kernel("forcing", "Forcing f(q, u, t) of Kane's equations M u̇ = f.", Shape::Vector(n), f, vec![]),
            kernel("qdot", "Kinematic differential equations q̇ = W(q, t) u + w(q, t).", Shape::Vector(nq), qd, vec![]),
            kernel("udot", "u̇ = M⁻¹ f by an LDLᵀ factorisation unrolled over the structure of M; `Err` if a pivot is not > 0.", Shape::Vector(n), udot, pivots),
        ];
        let sig = |name: String, unit: Option<String>| Signal { name, unit };
        let names = |c: &Context, ss: &[Symbol]| -> Vec<Signal> {
            ss.iter()
                .map(|&s| sig(c.symbol_name(s).to_string(), None))
                .collect()
        };
        let runtime = |ps: &[Param]| -> Vec<Signal> {
            ps.iter()
                .filter(|p| p.baked.is_none())
                .map(|p| sig(p.name.clone(), p.unit.clone()))
                .collect()
        };
        let groups = vec![
            Group {
                name: "q".into(),
                description: "Generalized coordinates".into(),
                members: names(c, &self.q),
            },
            Group {
                name: "u".into(),
                description: "Generalized speeds".into(),
                members: names(c, &self.u),
            },
            Group {
                name: "params".into(),
                description: "Runtime parameters".into(),
                members: runtime(params),
            },
            Group {
                name: "specified".into(),
                description: "Specified functions of time: value, rate, acceleration".into(),
                members: names(c, &spec_syms),
            },
            Group {
                name: "inputs".into(),
                description: "Inputs (applied loads, controls)".into(),
                members: runtime(inputs),
            },
        ];
        Ok(Model {
            name: info.name.into(),
            title: info.title.into(),
            source: info.source.into(),
            declaration_hash: fingerprint(info.declaration),
            ctx: self.ctx,
            states: nq + n,
            groups,
            kernels,
            composites: vec![CompositeSpec {
                name: "rhs".into(),
                doc: "State derivative [q̇; u̇] for ODE integration (calls `qdot` and `udot`); `Err` if M is not positive definite.".into(),
                parts: vec!["qdot".into(), "udot".into()],
            }],
        })
    }
}
