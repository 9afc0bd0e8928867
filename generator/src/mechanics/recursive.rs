//! u̇ by an order-n recursion over the declared tree: Featherstone's
//! articulated-body algorithm (ABA), unrolled symbolically into
//! straight-line code, for systems whose bodies are particles joined by
//! one-speed joints.
//!
//! The tree is the declaration's own: every point declared from another
//! ([`System::point`]) is a node whose parent is that point, the origin the
//! root. A node's *joint* is its velocity relative to its parent,
//! w = ᴺd/dt(offset) = s·u_k + w₀: it may involve at most one speed u_k
//! (with q̇ = u for every coordinate), and no speed may move two joints.
//! Then, with everything in the inertial basis (3-vectors; a particle's
//! articulated inertia is a 3 × 3 matrix),
//!
//! - tip to root: Iᴬ = m·1 + Σ_children Iᵃ, pᴬ = −F + Σ_children pᵃ (F
//!   the applied force at the point, gravity included); at a joint
//!   U = Iᴬ s, D = sᵀU, 𝓊 = −sᵀpᴬ, and the parent receives
//!   Iᵃ = Iᴬ − U Uᵀ/D, pᵃ = pᴬ + Iᵃ c + U 𝓊/D, with c = ∂w/∂q·q̇ (+ ∂w/∂t)
//!   the joint's velocity-product acceleration (u held fixed);
//! - root to tip: a′ = a_parent + c, u̇_k = (𝓊 − Uᵀa′)/D, a = a′ + s u̇_k.
//!
//! That is O(n) arithmetic, against the dense LDLᵀ's n³/6. One point of
//! the arena matters: its sums are flat (a sum added into a sum is merged
//! term by term), so Iᴬ = m·1 + Iᵃ_child written as sums would carry every
//! descendant's terms, O(n²) in all. Each quantity handed to the parent or
//! child is therefore kept as a product, D⁻¹·(…) — Iᵃ = D⁻¹(D·Iᴬ − U Uᵀ),
//! pᵃ = D⁻¹(D·(pᴬ + Iᵃc) + U𝓊), a = D⁻¹(D·a′ + s(𝓊 − Uᵀa′)) — which the
//! arena does not expand, so every node's expressions stay O(1) in size.
//!
//! Where the system is not such a tree — constraints, auxiliary speeds,
//! impulses, ejections, quaternion frames or first-order states, a body
//! with rotational inertia, a torque, a joint moved by two speeds or a
//! speed moving two joints, q̇ ≠ u — [`System::recursive_udot`] returns a
//! [`RecursiveError`] naming why, and the caller keeps the LDLᵀ (see
//! [`super::package`]). Rigid bodies with inertia need the 6-D spatial
//! form of the same recursion (not built yet).

use super::vector::{dot3, mat_vec3};
use super::{Load, PointId, System, Vector};
use crate::expr::{Expr, Symbol};
use std::collections::HashMap;

/// Systems of at least this many speeds that need u̇ only numerically
/// (no Jacobians, constraint forces or impulses) get `udot` by this
/// recursion when they are trees of particles on one-speed joints; below
/// it, and for every other system, the unrolled LDLᵀ (and from
/// [`crate::looped::LOOPED_FROM`] on, the looped solve). See
/// [`super::package`].
///
/// Why 9: measured on the n-link carts (BENCHMARKS.md, issue 17; the
/// peers bench's `nlink_large::udot_recursive_<n>` beside
/// `udot_unrolled_<n>`, the same member with the unrolled LDLᵀ put back by
/// [`super::use_unrolled_udot`]), the recursion is the faster at
/// every size timed, n = 8, 12, 16, 24 links (9 … 25 speeds): 250 against
/// 267 ns at n = 8, 0.37× at n = 24 (817 ns against 2.22 µs), the gap
/// growing as the LDLᵀ's n³/6 against the recursion's O(n). Below 8 links
/// it was not timed, so the unrolled LDLᵀ stays there. Registered models
/// all derive their Jacobians, so this changes none of their kernels.
pub const RECURSIVE_FROM: usize = 9;

/// Why a system's u̇ cannot be had by the particle-tree recursion.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RecursiveError {
    /// Constraints, auxiliary speeds, impulses, ejections, quaternion
    /// frames or first-order states: not a free tree of one-speed joints.
    #[error("the system has {0}: the recursion needs a free tree of one-speed joints")]
    NotATree(&'static str),
    /// A body with rotational inertia (the recursion is built for
    /// particles; rigid bodies need its 6-D spatial form).
    #[error("body `{0}` has rotational inertia: the recursion handles particles only")]
    RotationalInertia(String),
    /// A torque load (particles take forces only).
    #[error("a torque acts on frame `{0}`: the recursion handles forces on particles only")]
    Torque(String),
    /// A coordinate whose kinematic equation is not q̇ = (one speed).
    #[error("coordinate `{0}`: the recursion needs q̇ = u, one speed per coordinate")]
    Kinematics(String),
    /// A point with a declared velocity (not a node of the position tree).
    #[error("point `{0}` has a declared velocity, not a position in the tree")]
    DeclaredVelocity(String),
    /// A point that moves relative to its parent point by more than one speed.
    #[error("point `{0}` moves relative to the point it is declared from by more than one speed")]
    MultiSpeedJoint(String),
    /// A speed that moves two joints (e.g. two points of one rigid link).
    #[error("speed `{0}` moves more than one point relative to its parent")]
    SharedSpeed(String),
    /// A speed that moves no joint at all.
    #[error("speed `{0}` moves no point of the tree")]
    UnusedSpeed(String),
}

/// The recursion's result: u̇ in the order of the speeds, and the pivots
/// Dₖ (> 0 for a positive-definite M; in the order of the speeds too).
pub struct RecursiveUdot {
    /// u̇ₖ for every speed.
    pub udot: Vec<Expr>,
    /// The pivot D of the joint each speed moves.
    pub pivots: Vec<Expr>,
}

/// One node of the tree: a point, its parent, its joint.
struct TreeNode {
    point: PointId,
    /// index into the node list (the root has none)
    parent: Option<usize>,
    mass: Expr,
    force: [Expr; 3],
    /// the joint: its speed's index, s, c (velocity-product acceleration);
    /// `None` for a joint without a speed (c alone)
    speed: Option<(usize, [Expr; 3])>,
    c: [Expr; 3],
}

type Mat3 = [[Expr; 3]; 3];

/// What the forward pass needs of a joint: U = Iᴬs, D = sᵀU, D⁻¹, 𝓊.
#[derive(Clone, Copy)]
struct Joint {
    u: [Expr; 3],
    d: Expr,
    dinv: Expr,
    script_u: Expr,
}

impl System {
    /// u̇ by the articulated-body recursion over the declared point tree
    /// (see the [module documentation](self)), or why the system is not a
    /// tree of particles on one-speed joints.
    pub fn recursive_udot(&mut self) -> Result<RecursiveUdot, RecursiveError> {
        self.check_free_tree()?;
        let speed_index: HashMap<Symbol, usize> =
            self.u.iter().enumerate().map(|(i, &u)| (u, i)).collect();
        let nodes = self.tree_nodes(&speed_index)?;
        Ok(self.articulated_body(&nodes))
    }

    /// Constraints and the other features the recursion does not cover.
    fn check_free_tree(&self) -> Result<(), RecursiveError> {
        let not = [
            (!self.motion_constraints.is_empty(), "motion constraints"),
            (
                !self.configuration_constraints.is_empty(),
                "configuration constraints",
            ),
            (!self.auxiliary.is_empty(), "auxiliary speeds"),
            (!self.constraint_forces.is_empty(), "constraint forces"),
            (!self.constraint_torques.is_empty(), "constraint torques"),
            (!self.impulses.is_empty(), "impulses"),
            (!self.ejections.is_empty(), "mass ejections"),
            (!self.quaternions.is_empty(), "quaternion frames"),
            (!self.states.is_empty(), "first-order states"),
        ];
        if let Some((_, what)) = not.iter().find(|(bad, _)| *bad) {
            return Err(RecursiveError::NotATree(what));
        }
        for (j, &qd) in self.qdot.iter().enumerate() {
            let ok = matches!(self.ctx.node(qd), crate::Node::Sym(s) if self.u.contains(s));
            if !ok {
                let name = self.ctx.symbol_name(self.q[j]).to_string();
                return Err(RecursiveError::Kinematics(name));
            }
        }
        Ok(())
    }

    /// The nodes (parents before children; index 0 the origin) with their
    /// masses, applied forces (inertial basis) and joints.
    fn tree_nodes(
        &mut self,
        speed_index: &HashMap<Symbol, usize>,
    ) -> Result<Vec<TreeNode>, RecursiveError> {
        let nf = self.inertial();
        // the points that carry mass or load, and every point above them
        let mut used = vec![false; self.points.len()];
        used[0] = true;
        let mut mark: Vec<PointId> = self.bodies.iter().map(|b| b.centre).collect();
        for l in &self.loads {
            match l {
                Load::Force(p, _) => mark.push(*p),
                Load::Torque(f, _) => {
                    return Err(RecursiveError::Torque(self.frame_name(*f).to_string()))
                }
            }
        }
        for p in mark {
            let mut cur = Some(p);
            while let Some(c) = cur.filter(|c| !used[c.0]) {
                used[c.0] = true;
                cur = self.points[c.0].from;
            }
        }
        let zero = self.ctx.zero();
        let mut index: HashMap<usize, usize> = HashMap::new();
        let mut nodes: Vec<TreeNode> = Vec::new();
        // acceleration map with the speeds held fixed: q → u, t → 1,
        // specified value → rate → acceleration
        let mut acc_map = self.first_derivative_map();
        for s in self.specified.clone() {
            let a = self.ctx.sym(s[2]);
            acc_map.insert(s[1], a);
        }
        let mut owner: Vec<Option<usize>> = vec![None; self.u.len()];
        for p in (0..self.points.len()).filter(|&p| used[p]) {
            let pt = &self.points[p];
            if p != 0 && (pt.velocity.is_some() || pt.from.is_none()) {
                return Err(RecursiveError::DeclaredVelocity(pt.name.clone()));
            }
            let Some(from) = pt.from else {
                index.insert(p, nodes.len());
                nodes.push(TreeNode {
                    point: PointId(p),
                    parent: None,
                    mass: zero,
                    force: [zero; 3],
                    speed: None,
                    c: [zero; 3],
                });
                continue;
            };
            let parent_pt = &self.points[from.0];
            if parent_pt.velocity.is_some() && from.0 != 0 {
                return Err(RecursiveError::DeclaredVelocity(parent_pt.name.clone()));
            }
            // the position is the parent's blocks then the offset's
            let k = parent_pt.position.0.len();
            let name = pt.name.clone();
            let offset = Vector(pt.position.0[k.min(pt.position.0.len())..].to_vec());
            let fd = self.first_derivative_map();
            let w = self.dt_inertial(&offset, &fd);
            let w = self.vectors().express(&w, nf);
            let speeds: Vec<usize> = {
                let mut s: Vec<usize> = self
                    .ctx
                    .free_symbols(&w)
                    .iter()
                    .filter_map(|s| speed_index.get(s).copied())
                    .collect();
                s.sort_unstable();
                s.dedup();
                s
            };
            let speed = match speeds.as_slice() {
                [] => None,
                &[k] => {
                    if owner[k].is_some() {
                        let u = self.ctx.symbol_name(self.u[k]).to_string();
                        return Err(RecursiveError::SharedSpeed(u));
                    }
                    owner[k] = Some(nodes.len());
                    let uk = self.u[k];
                    let s = w.map(|e| self.ctx.diff(e, uk));
                    // w must be linear in its speed: s free of it
                    if self.ctx.free_symbols(&s).contains(&uk) {
                        return Err(RecursiveError::MultiSpeedJoint(name));
                    }
                    Some((k, s))
                }
                _ => return Err(RecursiveError::MultiSpeedJoint(name)),
            };
            let c = self.ctx.derivative_along(&w, &acc_map);
            let parent = index.get(&from.0).copied();
            index.insert(p, nodes.len());
            nodes.push(TreeNode {
                point: PointId(p),
                parent,
                mass: zero,
                force: [zero; 3],
                speed,
                c: [c[0], c[1], c[2]],
            });
        }
        if let Some(k) = owner.iter().position(|o| o.is_none()) {
            let u = self.ctx.symbol_name(self.u[k]).to_string();
            return Err(RecursiveError::UnusedSpeed(u));
        }
        for b in 0..self.bodies.len() {
            let body = &self.bodies[b];
            if body
                .inertia
                .m
                .iter()
                .flatten()
                .any(|&e| !self.ctx.is_zero(e))
            {
                return Err(RecursiveError::RotationalInertia(body.name.clone()));
            }
            let (i, m) = (index[&body.centre.0], body.mass);
            nodes[i].mass = self.ctx.add(nodes[i].mass, m);
        }
        for l in 0..self.loads.len() {
            if let Load::Force(p, f) = &self.loads[l] {
                let (i, f) = (index[&p.0], f.clone());
                let f = self.vectors().express(&f, nf);
                for (acc, fi) in nodes[i].force.iter_mut().zip(f) {
                    *acc = self.ctx.add(*acc, fi);
                }
            }
        }
        debug_assert!(nodes.iter().all(|n| n.point.0 < self.points.len()));
        Ok(nodes)
    }

    /// The two passes over the nodes (see the module documentation).
    fn articulated_body(&mut self, nodes: &[TreeNode]) -> RecursiveUdot {
        let c = &mut self.ctx;
        let zero = c.zero();
        let n = nodes.len();
        // tip to root: each node's Iᴬ, pᴬ, then its contribution to the parent
        let mut inertia: Vec<Mat3> = nodes
            .iter()
            .map(|nd| {
                let mut m = [[zero; 3]; 3];
                for (i, row) in m.iter_mut().enumerate() {
                    row[i] = nd.mass;
                }
                m
            })
            .collect();
        let mut bias: Vec<[Expr; 3]> = nodes.iter().map(|nd| nd.force.map(|f| c.neg(f))).collect();
        // per joint: U, D, D⁻¹, 𝓊
        let mut joint: Vec<Option<Joint>> = vec![None; n];
        for i in (1..n).rev() {
            let nd = &nodes[i];
            let (ia, pa) = (inertia[i], bias[i]);
            let (ia_up, pa_up) = match nd.speed {
                Some((_, s)) => {
                    let u = mat_vec3(c, &ia, &s);
                    let d = dot3(c, &s, &u);
                    let sp = dot3(c, &s, &pa);
                    let script_u = c.neg(sp);
                    let dinv = c.powi(d, -1);
                    joint[i] = Some(Joint {
                        u,
                        d,
                        dinv,
                        script_u,
                    });
                    let mut up = [[zero; 3]; 3];
                    for r in 0..3 {
                        for k in 0..3 {
                            let dm = c.mul(d, ia[r][k]);
                            let uu = c.mul(u[r], u[k]);
                            let inner = c.sub(dm, uu);
                            up[r][k] = c.mul(dinv, inner);
                        }
                    }
                    let iac = mat_vec3(c, &up, &nd.c);
                    let mut p_up = [zero; 3];
                    for r in 0..3 {
                        let sum = c.add(pa[r], iac[r]);
                        let ds = c.mul(d, sum);
                        let us = c.mul(u[r], script_u);
                        let inner = c.add(ds, us);
                        p_up[r] = c.mul(dinv, inner);
                    }
                    (up, p_up)
                }
                None => {
                    let iac = mat_vec3(c, &ia, &nd.c);
                    let p_up: [Expr; 3] = std::array::from_fn(|r| c.add(pa[r], iac[r]));
                    (ia, p_up)
                }
            };
            let Some(p) = nd.parent else { continue };
            for r in 0..3 {
                for k in 0..3 {
                    inertia[p][r][k] = c.add(inertia[p][r][k], ia_up[r][k]);
                }
                bias[p][r] = c.add(bias[p][r], pa_up[r]);
            }
        }
        // root to tip
        let ns = self.u.len();
        let (mut udot, mut pivots) = (vec![zero; ns], vec![zero; ns]);
        let mut acc: Vec<[Expr; 3]> = vec![[zero; 3]; n];
        for i in 1..n {
            let nd = &nodes[i];
            let parent = nd.parent.map_or([zero; 3], |p| acc[p]);
            let a1: [Expr; 3] = std::array::from_fn(|r| c.add(parent[r], nd.c[r]));
            acc[i] = match (nd.speed, joint[i]) {
                (
                    Some((k, s)),
                    Some(Joint {
                        u,
                        d,
                        dinv,
                        script_u,
                    }),
                ) => {
                    let ua = dot3(c, &u, &a1);
                    let r = c.sub(script_u, ua);
                    udot[k] = c.mul(dinv, r);
                    pivots[k] = d;
                    std::array::from_fn(|j| {
                        let da = c.mul(d, a1[j]);
                        let sr = c.mul(s[j], r);
                        let inner = c.add(da, sr);
                        c.mul(dinv, inner)
                    })
                }
                _ => a1,
            };
        }
        RecursiveUdot { udot, pivots }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mechanics::Axis;
    use kanegen_compare::{rel_err, Worst};

    /// A branched tree in 3-D: a trolley (x along N.x) carrying a massless
    /// hanger H (fixed offset, no speed) with a pendulum swinging about N.x
    /// (q2), and a pendulum swinging about N.z (q1) whose bob carries a
    /// third pendulum swinging about N.y (q3; about A1's y axis when
    /// `chained`: then the third bob's motion relative to the first
    /// involves u1 and u3, which particles cannot carry); gravity and a
    /// force at the last bob.
    fn tree_of(chained: bool) -> System {
        let mut s = System::new("N", "O");
        let n = s.inertial();
        let o = s.origin();
        let zero = s.ctx.zero();
        let speed = |s: &mut System, q: &str, u: &str| {
            let (q, u) = (s.coordinate(q), s.speed(u));
            s.set_qdot(q, u);
            q
        };
        let x = speed(&mut s, "x", "ux");
        let q1 = speed(&mut s, "q1", "u1");
        let q2 = speed(&mut s, "q2", "u2");
        let q3 = speed(&mut s, "q3", "u3");
        let [m0, m1, m2, m3, l1, l2, l3, h, g, fx, fz] = [
            "m0", "m1", "m2", "m3", "l1", "l2", "l3", "h", "g", "Fx", "Fz",
        ]
        .map(|v| s.ctx.var(v));
        let trolley = s.point("C", o, Vector::new(n, [x, zero, zero]));
        s.particle("trolley", m0, trolley);
        let hanger = s.point("H", trolley, Vector::new(n, [zero, zero, h]));
        let a1 = s.frame_rotate("A1", n, Axis::Z, q1);
        let a2 = s.frame_rotate("A2", n, Axis::X, q2);
        let a3 = s.frame_rotate("A3", if chained { a1 } else { n }, Axis::Y, q3);
        let (nl1, nl2, nl3) = (s.ctx.neg(l1), s.ctx.neg(l2), s.ctx.neg(l3));
        let b1 = s.point("B1", trolley, Vector::new(a1, [zero, nl1, zero]));
        let b2 = s.point("B2", hanger, Vector::new(a2, [zero, nl2, zero]));
        let b3 = s.point("B3", b1, Vector::new(a3, [nl3, zero, zero]));
        s.particle("bob1", m1, b1);
        s.particle("bob2", m2, b2);
        s.particle("bob3", m3, b3);
        let ng = s.ctx.neg(g);
        s.gravity(Vector::new(n, [zero, ng, zero]));
        s.load(Load::Force(b3, Vector::new(n, [fx, zero, fz])));
        s
    }

    fn tree() -> System {
        tree_of(false)
    }

    /// A value in [lo, hi) per symbol name and sample (reproducible).
    fn value(name: &str, sample: u64) -> f64 {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325 ^ sample.wrapping_mul(0x9e37_79b9_7f4a_7c15);
        for b in name.bytes() {
            h = (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3);
        }
        let unit = (h >> 11) as f64 / (1u64 << 53) as f64;
        let (lo, hi) = if name.starts_with('m') || name.starts_with('l') || name == "h" {
            (0.2, 2.0)
        } else {
            (-2.0, 2.0)
        };
        lo + (hi - lo) * unit
    }

    #[test]
    fn recursion_solves_kanes_equations_on_a_branched_tree() {
        let mut s = tree();
        let rec = s.recursive_udot().expect("a tree of particles");
        let eqs = s.kane().expect("derives");
        let n = eqs.speeds.len();
        let mut worst = Worst::new();
        for sample in 0..200 {
            let c = &s.ctx;
            let env = |sym: Symbol| value(c.symbol_name(sym), sample);
            let m = nalgebra::DMatrix::from_fn(n, n, |i, j| c.eval(eqs.mass_matrix[i][j], &env));
            let f = nalgebra::DVector::from_fn(n, |i, _| c.eval(eqs.forcing[i], &env));
            let want = m.lu().solve(&f).expect("M is regular");
            let got = c.eval_many(&rec.udot, &env);
            let scale = want
                .iter()
                .fold(1.0, |a: f64, &w| kanegen_compare::nan_max(a, w.abs()));
            for (g, w) in got.iter().zip(want.iter()) {
                worst.record(rel_err(*g, *w, scale));
            }
            for &d in &rec.pivots {
                assert!(c.eval(d, &env) > 0.0, "a pivot is not positive");
            }
        }
        worst.assert_within(1e-12, "recursive u̇ against Kane's M⁻¹ f");
    }

    #[test]
    fn the_recursion_stays_linear_in_the_tree() {
        // a chain of k particle pendulums: the recursion's DAG grows as k
        let size = |k: usize| {
            let mut s = System::new("N", "O");
            let n = s.inertial();
            let mut prev = s.origin();
            let (m, l) = (s.ctx.var("m"), s.ctx.var("l"));
            let zero = s.ctx.zero();
            for i in 0..k {
                let q = s.coordinate(&format!("q{i}"));
                let u = s.speed(&format!("u{i}"));
                s.set_qdot(q, u);
                let a = s.frame_rotate(&format!("A{i}"), n, Axis::Z, q);
                let nl = s.ctx.neg(l);
                prev = s.point(&format!("P{i}"), prev, Vector::new(a, [zero, nl, zero]));
                s.particle(&format!("b{i}"), m, prev);
            }
            let g = s.ctx.var("g");
            s.gravity(Vector::new(n, [zero, g, zero]));
            let rec = s.recursive_udot().expect("a chain");
            s.ctx.dag_size(&rec.udot)
        };
        let (a, b) = (size(20), size(40));
        // twice the links, about twice the nodes (the dense LDLᵀ: 8×)
        assert!(b < 2 * a + 2 * a / 10, "{a} nodes at 20 links, {b} at 40");
    }

    /// A particle at O + `position` (in N) in a fresh system.
    fn lone_particle(position: impl FnOnce(&mut System) -> [Expr; 3]) -> System {
        let mut s = System::new("N", "O");
        let (n, o) = (s.inertial(), s.origin());
        let r = position(&mut s);
        let p = s.point("P", o, Vector::new(n, r));
        let m = s.ctx.var("m");
        s.particle("p", m, p);
        s
    }

    #[test]
    fn what_is_not_a_tree_of_particles_is_a_typed_error() {
        let mut s = tree();
        let zero = s.ctx.zero();
        let (n, o) = (s.inertial(), s.origin());
        let one = s.ctx.one();
        s.body(
            "wheel",
            one,
            o,
            n,
            [[one, zero, zero], [zero, one, zero], [zero, zero, one]],
            n,
        );
        assert_eq!(
            s.recursive_udot().err(),
            Some(RecursiveError::RotationalInertia("wheel".into()))
        );

        let mut s = tree();
        let n = s.inertial();
        let zero = s.ctx.zero();
        let t = s.ctx.var("T");
        s.load(Load::Torque(n, Vector::new(n, [zero, zero, t])));
        assert!(matches!(s.recursive_udot(), Err(RecursiveError::Torque(_))));

        let mut s = tree();
        let ux = s.ctx.var("ux");
        s.motion_constraint(ux);
        assert_eq!(
            s.recursive_udot().err(),
            Some(RecursiveError::NotATree("motion constraints"))
        );

        // a bob swinging in a frame that turns with its parent's speed
        assert_eq!(
            tree_of(true).recursive_udot().err(),
            Some(RecursiveError::MultiSpeedJoint("B3".into()))
        );

        // one point moved by two speeds
        let mut s = lone_particle(|s| {
            let (x, y) = (s.coordinate("x"), s.coordinate("y"));
            let (ux, uy) = (s.speed("ux"), s.speed("uy"));
            s.set_qdot(x, ux);
            s.set_qdot(y, uy);
            [x, y, s.ctx.zero()]
        });
        assert_eq!(
            s.recursive_udot().err(),
            Some(RecursiveError::MultiSpeedJoint("P".into()))
        );

        // q̇ other than a speed
        let mut s = lone_particle(|s| {
            let (x, ux) = (s.coordinate("x"), s.speed("ux"));
            let ux2 = s.ctx.mul(ux, ux);
            s.set_qdot(x, ux2);
            [x, s.ctx.zero(), s.ctx.zero()]
        });
        assert_eq!(
            s.recursive_udot().err(),
            Some(RecursiveError::Kinematics("x".into()))
        );
    }
}
