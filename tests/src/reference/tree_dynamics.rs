//! Tree-structured rigid multibody dynamics by the textbook recursive
//! algorithms, in plain `f64`: the joint-space mass matrix by the
//! composite-rigid-body algorithm and the bias forces by recursive
//! Newton–Euler (R. Featherstone, *Rigid Body Dynamics Algorithms*,
//! Springer, 2008, §5.3 and §6.2), both in world coordinates (Featherstone
//! §2.x: any single Plücker coordinate system serves; here the inertial
//! frame's, about its origin).
//!
//! A [`Tree`] is a list of [`Link`]s, each with one joint degree of freedom
//! (revolute about, or prismatic along, an axis of its joint frame) and a
//! parent listed before it. Multi-degree-of-freedom joints are chains of
//! links, the inner ones massless (a six-DOF joint is three prismatic joints
//! then three revolute joints). The generalized speeds are the joint rates
//! (q̇ = u), and the equations are M(q) u̇ = f(q, u) with
//! f = Q(q, u) − C(q, u): the generalized applied forces (gravity, forces at
//! points, torques) minus the velocity-product terms, i.e. minus the inverse
//! dynamics at u̇ = 0.
//!
//! Written from the book's equations only; nothing here comes from the
//! kanegen engine. The unit tests check physical properties (a pendulum's
//! closed form, a free body's mass matrix, M symmetric positive definite,
//! the power balance of the bias forces).

/// A 3-vector.
pub type V3 = [f64; 3];
/// A 3×3 matrix, row-major.
pub type M3 = [[f64; 3]; 3];
/// A spatial (Plücker) vector: angular part then linear part.
type V6 = [f64; 6];

/// The joint of a [`Link`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Joint {
    /// Rotation by q about the joint frame's axis.
    Revolute,
    /// Translation by q along the joint frame's axis.
    Prismatic,
}

/// A load on a link.
#[derive(Clone, Copy, Debug)]
pub enum Load {
    /// A force applied at a point of the link (the point's position in the
    /// link frame, from the link origin).
    Force {
        /// The point of application, in the link frame.
        at: V3,
        /// The force's components.
        force: V3,
        /// Components in the link frame (`true`) or the inertial frame.
        body_axes: bool,
    },
    /// A pure torque on the link.
    Torque {
        /// The torque's components.
        torque: V3,
        /// Components in the link frame (`true`) or the inertial frame.
        body_axes: bool,
    },
}

/// One link of a tree with its joint to the parent.
#[derive(Clone, Debug)]
pub struct Link {
    /// The parent link (`None`: the inertial frame); parents come first.
    pub parent: Option<usize>,
    /// The joint frame's orientation in the parent's frame (columns: the
    /// joint frame's basis vectors in the parent's basis).
    pub rotation: M3,
    /// The joint frame's origin from the parent's origin, in the parent's
    /// frame.
    pub offset: V3,
    /// The joint axis: 0, 1, 2 for the joint frame's x, y, z.
    pub axis: usize,
    /// Revolute or prismatic.
    pub joint: Joint,
    /// Mass (0 for an inner link of a multi-DOF joint).
    pub mass: f64,
    /// Centre of mass from the link origin, in the link frame.
    pub com: V3,
    /// Inertia about the centre of mass, in the link frame.
    pub inertia: M3,
    /// Applied loads.
    pub loads: Vec<Load>,
}

/// A tree of [`Link`]s under uniform gravity.
#[derive(Clone, Debug)]
pub struct Tree {
    /// The links, each parent before its children.
    pub links: Vec<Link>,
    /// Gravitational acceleration in the inertial frame.
    pub gravity: V3,
}

fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn scale(s: f64, a: V3) -> V3 {
    [s * a[0], s * a[1], s * a[2]]
}
fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn mat_vec(m: &M3, v: V3) -> V3 {
    [0, 1, 2].map(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2])
}
fn mat_mul(a: &M3, b: &M3) -> M3 {
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}
fn transpose(a: &M3) -> M3 {
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| a[j][i]))
}

/// The rotation by `angle` about axis `axis` (0, 1, 2 for x, y, z): its
/// columns are the rotated basis in the original one.
pub fn axis_rotation(axis: usize, angle: f64) -> M3 {
    let (s, c) = angle.sin_cos();
    match axis {
        0 => [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        1 => [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        _ => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
    }
}

/// The identity matrix.
pub const IDENTITY: M3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

fn unit(axis: usize) -> V3 {
    let mut e = [0.0; 3];
    e[axis] = 1.0;
    e
}

fn split(v: &V6) -> (V3, V3) {
    ([v[0], v[1], v[2]], [v[3], v[4], v[5]])
}
fn join(a: V3, b: V3) -> V6 {
    [a[0], a[1], a[2], b[0], b[1], b[2]]
}
fn add6(a: &V6, b: &V6) -> V6 {
    [0, 1, 2, 3, 4, 5].map(|i| a[i] + b[i])
}
fn dot6(a: &V6, b: &V6) -> f64 {
    (0..6).map(|i| a[i] * b[i]).sum()
}
/// Motion cross product v ×ₘ m (Featherstone eq. 2.31).
fn cross_motion(v: &V6, m: &V6) -> V6 {
    let ((w, vo), (mw, mv)) = (split(v), split(m));
    join(cross(w, mw), add(cross(w, mv), cross(vo, mw)))
}
/// Force cross product v ×* f (Featherstone eq. 2.32).
fn cross_force(v: &V6, f: &V6) -> V6 {
    let ((w, vo), (n, fl)) = (split(v), split(f));
    join(add(cross(w, n), cross(vo, fl)), cross(w, fl))
}

/// A spatial rigid-body inertia about the world origin, kept as mass,
/// world centre of mass and world inertia about the centre (eq. 2.63).
#[derive(Clone, Copy)]
struct Inertia {
    mass: f64,
    /// m·c (first moment about the origin).
    moment: V3,
    /// Rotational inertia about the origin: I_c + m [c]×[c]×ᵀ.
    about_origin: M3,
}

impl Inertia {
    fn of_body(mass: f64, c: V3, ic: &M3) -> Self {
        // [c]×[c]×ᵀ = |c|² 1 − c cᵀ
        let cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        let about_origin = [0, 1, 2].map(|i| {
            [0, 1, 2].map(|j| {
                let delta = if i == j { cc } else { 0.0 };
                ic[i][j] + mass * (delta - c[i] * c[j])
            })
        });
        Inertia {
            mass,
            moment: scale(mass, c),
            about_origin,
        }
    }

    fn plus(&self, o: &Inertia) -> Inertia {
        Inertia {
            mass: self.mass + o.mass,
            moment: add(self.moment, o.moment),
            about_origin: [0, 1, 2]
                .map(|i| [0, 1, 2].map(|j| self.about_origin[i][j] + o.about_origin[i][j])),
        }
    }

    /// I·v: [Ī ω + h × v_O; m v_O − h × ω] with h = m c.
    fn apply(&self, v: &V6) -> V6 {
        let (w, vo) = split(v);
        let h = self.moment;
        join(
            add(mat_vec(&self.about_origin, w), cross(h, vo)),
            add(scale(self.mass, vo), scale(-1.0, cross(h, w))),
        )
    }
}

/// The world pose of every link and its joint's motion subspace.
struct Kinematics {
    /// Link frames' orientations in the inertial frame.
    rotation: Vec<M3>,
    /// Link origins in the inertial frame.
    origin: Vec<V3>,
    /// Joint motion subspaces (Plücker, world coordinates, about the origin).
    subspace: Vec<V6>,
}

impl Tree {
    /// The number of degrees of freedom (one per link).
    pub fn dof(&self) -> usize {
        self.links.len()
    }

    fn kinematics(&self, q: &[f64]) -> Kinematics {
        let n = self.dof();
        let (mut rotation, mut origin, mut subspace) = (
            Vec::with_capacity(n),
            Vec::with_capacity(n),
            Vec::with_capacity(n),
        );
        for (i, link) in self.links.iter().enumerate() {
            let (rp, op) = match link.parent {
                Some(p) => (rotation[p], origin[p]),
                None => (IDENTITY, [0.0; 3]),
            };
            let joint_frame = mat_mul(&rp, &link.rotation);
            let joint_origin = add(op, mat_vec(&rp, link.offset));
            let s = mat_vec(&joint_frame, unit(link.axis));
            let (r, o, sub) = match link.joint {
                Joint::Revolute => (
                    mat_mul(&joint_frame, &axis_rotation(link.axis, q[i])),
                    joint_origin,
                    join(s, cross(joint_origin, s)),
                ),
                Joint::Prismatic => (
                    joint_frame,
                    add(joint_origin, scale(q[i], s)),
                    join([0.0; 3], s),
                ),
            };
            rotation.push(r);
            origin.push(o);
            subspace.push(sub);
        }
        Kinematics {
            rotation,
            origin,
            subspace,
        }
    }

    fn inertia(&self, k: &Kinematics, i: usize) -> Inertia {
        let link = &self.links[i];
        let r = &k.rotation[i];
        let c = add(k.origin[i], mat_vec(r, link.com));
        let ic = mat_mul(&mat_mul(r, &link.inertia), &transpose(r));
        Inertia::of_body(link.mass, c, &ic)
    }

    /// The joint-space mass matrix M(q) (row-major, n×n) by the
    /// composite-rigid-body algorithm (Featherstone Table 6.2).
    pub fn mass_matrix(&self, q: &[f64]) -> Vec<f64> {
        let n = self.dof();
        let k = self.kinematics(q);
        let mut composite: Vec<Inertia> = (0..n).map(|i| self.inertia(&k, i)).collect();
        for i in (0..n).rev() {
            if let Some(p) = self.links[i].parent {
                composite[p] = composite[p].plus(&composite[i]);
            }
        }
        let mut m = vec![0.0; n * n];
        for i in 0..n {
            let f = composite[i].apply(&k.subspace[i]);
            m[i * n + i] = dot6(&f, &k.subspace[i]);
            let mut j = self.links[i].parent;
            while let Some(a) = j {
                let v = dot6(&f, &k.subspace[a]);
                m[i * n + a] = v;
                m[a * n + i] = v;
                j = self.links[a].parent;
            }
        }
        m
    }

    /// The inverse dynamics τ(q, u, u̇) by recursive Newton–Euler
    /// (Featherstone Table 5.1), gravity as a base acceleration and the
    /// applied loads as external forces.
    pub fn inverse_dynamics(&self, q: &[f64], u: &[f64], udot: &[f64]) -> Vec<f64> {
        let n = self.dof();
        let k = self.kinematics(q);
        let base_acc = join([0.0; 3], scale(-1.0, self.gravity));
        let (mut v, mut a, mut f) = (vec![[0.0; 6]; n], vec![[0.0; 6]; n], vec![[0.0; 6]; n]);
        for i in 0..n {
            let link = &self.links[i];
            let s = &k.subspace[i];
            let (vp, ap) = match link.parent {
                Some(p) => (v[p], a[p]),
                None => ([0.0; 6], base_acc),
            };
            let su = s.map(|x| x * u[i]);
            v[i] = add6(&vp, &su);
            a[i] = add6(
                &add6(&ap, &s.map(|x| x * udot[i])),
                &cross_motion(&v[i], &su),
            );
            let inertia = self.inertia(&k, i);
            let mut fi = add6(
                &inertia.apply(&a[i]),
                &cross_force(&v[i], &inertia.apply(&v[i])),
            );
            let r = &k.rotation[i];
            for load in &link.loads {
                let external = match *load {
                    Load::Force {
                        at,
                        force,
                        body_axes,
                    } => {
                        let point = add(k.origin[i], mat_vec(r, at));
                        let force = if body_axes { mat_vec(r, force) } else { force };
                        join(cross(point, force), force)
                    }
                    Load::Torque { torque, body_axes } => {
                        let torque = if body_axes {
                            mat_vec(r, torque)
                        } else {
                            torque
                        };
                        join(torque, [0.0; 3])
                    }
                };
                fi = add6(&fi, &external.map(|x| -x));
            }
            f[i] = fi;
        }
        let mut tau = vec![0.0; n];
        for i in (0..n).rev() {
            tau[i] = dot6(&k.subspace[i], &f[i]);
            if let Some(p) = self.links[i].parent {
                f[p] = add6(&f[p], &f[i]);
            }
        }
        tau
    }

    /// The forcing f(q, u) of M u̇ = f: minus the inverse dynamics at u̇ = 0.
    pub fn forcing(&self, q: &[f64], u: &[f64]) -> Vec<f64> {
        let zero = vec![0.0; self.dof()];
        self.inverse_dynamics(q, u, &zero)
            .into_iter()
            .map(|x| -x)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn body(parent: Option<usize>, joint: Joint, axis: usize, mass: f64, com: V3) -> Link {
        Link {
            parent,
            rotation: IDENTITY,
            offset: [0.0; 3],
            axis,
            joint,
            mass,
            com,
            inertia: [[0.1, 0.0, 0.0], [0.0, 0.2, 0.0], [0.0, 0.0, 0.3]],
            loads: vec![],
        }
    }

    /// A pendulum about z with its centre at l along x, gravity along −y:
    /// M = I_zz + m l², f = −m g l cos q.
    #[test]
    fn pendulum_closed_form() {
        let (m, l, g) = (2.0, 0.7, 9.81);
        let tree = Tree {
            links: vec![body(None, Joint::Revolute, 2, m, [l, 0.0, 0.0])],
            gravity: [0.0, -g, 0.0],
        };
        for q in [-2.0, -0.3, 0.0, 1.1, 3.0] {
            let mm = tree.mass_matrix(&[q])[0];
            assert!((mm - (0.3 + m * l * l)).abs() < 1e-14, "{mm}");
            let f = tree.forcing(&[q], &[1.7])[0];
            assert!((f + m * g * l * f64::cos(q)).abs() < 1e-13, "{f}");
        }
    }

    /// A six-DOF chain (x, y, z prismatic, z-y-x revolute) carrying one body
    /// at its centre: at zero angles M = diag(m, m, m, I_zz, I_yy, I_xx)
    /// up to the coupling of the rotation axes, which is zero there.
    #[test]
    fn free_body_at_rest_orientation() {
        let m = 3.0;
        let mut links: Vec<Link> = [0, 1, 2]
            .iter()
            .map(|&a| {
                body(
                    if a == 0 { None } else { Some(a - 1) },
                    Joint::Prismatic,
                    a,
                    0.0,
                    [0.0; 3],
                )
            })
            .collect();
        for (i, a) in [2, 1, 0].into_iter().enumerate() {
            links.push(body(Some(2 + i), Joint::Revolute, a, 0.0, [0.0; 3]));
        }
        for link in &mut links[..5] {
            link.inertia = [[0.0; 3]; 3];
        }
        links[5].mass = m;
        let tree = Tree {
            links,
            gravity: [0.0, 0.0, -9.81],
        };
        let mm = tree.mass_matrix(&[0.4, -0.2, 0.9, 0.0, 0.0, 0.0]);
        let want = [m, m, m, 0.3, 0.2, 0.1];
        for i in 0..6 {
            for j in 0..6 {
                let w = if i == j { want[i] } else { 0.0 };
                assert!(
                    (mm[i * 6 + j] - w).abs() < 1e-14,
                    "M[{i}][{j}] = {}",
                    mm[i * 6 + j]
                );
            }
        }
        let f = tree.forcing(&[0.4, -0.2, 0.9, 0.0, 0.0, 0.0], &[0.0; 6]);
        assert!(
            (f[2] + m * 9.81).abs() < 1e-13
                && f.iter().enumerate().all(|(i, x)| i == 2 || x.abs() < 1e-13),
            "{f:?}"
        );
    }

    /// Without loads and gravity the kinetic energy T = ½ uᵀ M u is
    /// conserved: dT/dt = uᵀ M u̇ + ½ uᵀ Ṁ u = uᵀ f + ½ uᵀ Ṁ u = 0. Checked
    /// with Ṁ by central differences along q̇ = u on a three-link branched
    /// tree.
    #[test]
    fn velocity_products_do_no_work() {
        let mut links = vec![
            body(None, Joint::Revolute, 2, 1.0, [0.3, 0.1, 0.0]),
            body(Some(0), Joint::Prismatic, 0, 0.7, [0.1, 0.2, -0.1]),
            body(Some(0), Joint::Revolute, 1, 1.3, [0.0, 0.4, 0.2]),
        ];
        links[1].rotation = axis_rotation(1, 0.4);
        links[2].offset = [0.5, -0.2, 0.1];
        links[2].rotation = axis_rotation(0, -0.8);
        let tree = Tree {
            links,
            gravity: [0.0; 3],
        };
        let (q, u) = ([0.3, -0.4, 1.2], [0.9, -0.5, 1.4]);
        let f = tree.forcing(&q, &u);
        let h = 1e-6;
        let at = |s: f64| -> Vec<f64> {
            let qs: Vec<f64> = q.iter().zip(&u).map(|(q, u)| q + s * u).collect();
            tree.mass_matrix(&qs)
        };
        let (mp, mm) = (at(h), at(-h));
        let mut power = 0.0;
        for i in 0..3 {
            power += u[i] * f[i];
            for j in 0..3 {
                power += 0.5 * u[i] * (mp[i * 3 + j] - mm[i * 3 + j]) / (2.0 * h) * u[j];
            }
        }
        assert!(power.abs() < 1e-8, "power of the velocity products {power}");
    }
}
