//! Vectors over a system's frame tree and their algebra.
//!
//! A [`Vector`] is a sum of blocks of components, each in the basis of one
//! frame of a [`System`]; it is not resolved into one basis until a
//! component is needed. The algebra — components in a basis
//! ([`Vectors::express`]), frame transforms, sums, scaling, dot and cross
//! products — needs the expression arena and the frames' direction-cosine
//! matrices, and nothing else of the system: [`System::vectors`] lends
//! exactly those two as a [`Vectors`] view. Kinematics (positions,
//! velocities, angular velocities, time derivatives) depend on the
//! declaration and stay on [`System`].
//!
//! Below that sits the algebra of component triples in one basis,
//! [`Components`] with no frames ([`add3`], [`sub3`], [`scale3`], [`dot3`],
//! [`cross3`], [`mat_vec3`]): what [`Vectors`] uses once it has chosen a
//! basis, and what the articulated-body recursion and the rotor layer
//! (which work in one basis throughout) use directly.

use super::{Axis, Frame, FrameId, System};
use crate::expr::{Context, Expr};

/// The components of a vector in one basis (the component algebra's
/// operand).
pub type Components = [Expr; 3];

/// a + b, componentwise.
pub fn add3(c: &mut Context, a: &Components, b: &Components) -> Components {
    [c.add(a[0], b[0]), c.add(a[1], b[1]), c.add(a[2], b[2])]
}

/// a − b, componentwise.
pub fn sub3(c: &mut Context, a: &Components, b: &Components) -> Components {
    [c.sub(a[0], b[0]), c.sub(a[1], b[1]), c.sub(a[2], b[2])]
}

/// a k for a scalar k.
pub fn scale3(c: &mut Context, a: &Components, k: Expr) -> Components {
    [c.mul(a[0], k), c.mul(a[1], k), c.mul(a[2], k)]
}

/// a · b of components in one basis.
pub fn dot3(c: &mut Context, a: &Components, b: &Components) -> Expr {
    let t: Vec<Expr> = (0..3).map(|i| c.mul(a[i], b[i])).collect();
    c.add_all(t)
}

/// a × b of components in one (right-handed) basis.
pub fn cross3(c: &mut Context, a: &Components, b: &Components) -> Components {
    let mut out = [a[0]; 3];
    for (i, o) in out.iter_mut().enumerate() {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        let p = c.mul(a[j], b[k]);
        let q = c.mul(a[k], b[j]);
        *o = c.sub(p, q);
    }
    out
}

/// m v for a 3×3 matrix given by rows.
pub fn mat_vec3(c: &mut Context, m: &[Components; 3], v: &Components) -> Components {
    let mut out = [v[0]; 3];
    for (i, o) in out.iter_mut().enumerate() {
        *o = dot3(c, &m[i], v);
    }
    out
}

/// A vector: a sum of blocks of components, each in the basis of one frame.
#[derive(Clone, Debug, Default)]
pub struct Vector(pub(super) Vec<(FrameId, [Expr; 3])>);

impl Vector {
    /// The vector with components `c` in the basis of `frame`.
    pub fn new(frame: FrameId, c: [Expr; 3]) -> Vector {
        Vector(vec![(frame, c)])
    }

    /// The basis the vector is simplest in: its frame if it has one block,
    /// else the inertial frame (where a sum over a chain of frames has plain
    /// components, and differentiating them needs no transport term).
    pub(super) fn natural_basis(&self) -> FrameId {
        match self.0.as_slice() {
            [(f, _)] => *f,
            _ => FrameId(0),
        }
    }
}

/// The vector algebra of one system: its expression arena and its frames
/// (from [`System::vectors`]).
pub struct Vectors<'a> {
    pub(super) ctx: &'a mut Context,
    pub(super) frames: &'a [Frame],
}

impl System {
    /// The vector algebra over this system's frames.
    pub fn vectors(&mut self) -> Vectors<'_> {
        Vectors {
            ctx: &mut self.ctx,
            frames: &self.frames,
        }
    }
}

impl Vectors<'_> {
    /// The frame and its ancestors, up to the inertial frame.
    fn ancestors(&self, f: FrameId) -> Vec<FrameId> {
        let mut v = vec![f];
        let mut cur = f;
        while let Some(p) = self.frames[cur.0].parent {
            v.push(p);
            cur = p;
        }
        v
    }

    /// The deepest frame that is an ancestor of (or is) the frame of every
    /// block of `v`: the basis in which `v` is expressed with the fewest
    /// frame transforms (the inertial frame for an empty vector).
    pub(crate) fn common_basis(&self, v: &Vector) -> FrameId {
        let mut blocks = v.0.iter().map(|(f, _)| *f);
        let Some(first) = blocks.next() else {
            return FrameId(0);
        };
        // root-first chain of the first block's frame, cut to the common prefix
        let mut chain: Vec<FrameId> = self.ancestors(first).into_iter().rev().collect();
        for f in blocks {
            let other: Vec<FrameId> = self.ancestors(f).into_iter().rev().collect();
            let k = chain.iter().zip(&other).take_while(|(a, b)| a == b).count();
            chain.truncate(k);
        }
        chain.last().copied().unwrap_or(FrameId(0))
    }

    /// m·v (or mᵀ·v).
    pub(super) fn mat_vec(
        &mut self,
        m: &[[Expr; 3]; 3],
        v: &[Expr; 3],
        transpose: bool,
    ) -> [Expr; 3] {
        let m = if transpose {
            [0, 1, 2].map(|i| [m[0][i], m[1][i], m[2][i]])
        } else {
            *m
        };
        mat_vec3(self.ctx, &m, v)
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

    /// a×b of components in one basis ([`cross3`] on this arena).
    pub(super) fn cross3(&mut self, a: &[Expr; 3], b: &[Expr; 3]) -> [Expr; 3] {
        cross3(self.ctx, a, b)
    }

    /// The unit vector along `axis` of frame `f`.
    pub fn unit(&mut self, f: FrameId, axis: Axis) -> Vector {
        let (zero, one) = (self.ctx.zero(), self.ctx.one());
        let mut c = [zero; 3];
        c[axis.index()] = one;
        Vector(vec![(f, c)])
    }

    /// a + b.
    pub fn add(&mut self, a: &Vector, b: &Vector) -> Vector {
        let mut v = a.clone();
        v.0.extend(b.0.iter().copied());
        v
    }

    /// −a.
    pub fn neg(&mut self, a: &Vector) -> Vector {
        let m = self.ctx.int(-1);
        self.scale(a, m)
    }

    /// a − b.
    pub fn sub(&mut self, a: &Vector, b: &Vector) -> Vector {
        let nb = self.neg(b);
        self.add(a, &nb)
    }

    /// a×b, in the basis of `a`'s natural frame (its frame if it has one
    /// block, else the inertial frame).
    pub fn cross(&mut self, a: &Vector, b: &Vector) -> Vector {
        let f = a.natural_basis();
        self.cross_in(a, b, f)
    }

    /// a×b, in the basis of `f`.
    pub fn cross_in(&mut self, a: &Vector, b: &Vector, f: FrameId) -> Vector {
        let ac = self.express(a, f);
        let bc = self.express(b, f);
        let c = self.cross3(&ac, &bc);
        Vector(vec![(f, c)])
    }
}

#[cfg(test)]
mod tests {
    use super::super::Axis;
    use crate::expr::Symbol;

    /// The component algebra satisfies identities it does not use:
    /// a × (b × c) = b (a·c) − c (a·b), (a × b)·a = 0, a − b + b = a, and
    /// m v for a rotation about z by θ turns (1, 0, 0) to (cos θ, sin θ, 0);
    /// checked by evaluation at fixed values.
    #[test]
    fn component_algebra_meets_the_vector_identities() {
        use super::{add3, cross3, dot3, mat_vec3, scale3, sub3};
        let mut c = crate::expr::Context::new();
        let names = ["a0", "a1", "a2", "b0", "b1", "b2", "c0", "c1", "c2"];
        let values = [0.3, -1.1, 2.0, 0.7, 0.25, -0.4, 1.5, -0.9, 0.6];
        let v: Vec<crate::Expr> = names.iter().map(|n| c.var(n)).collect();
        let (a, b, cc) = ([v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]);
        let bxc = cross3(&mut c, &b, &cc);
        let lhs = cross3(&mut c, &a, &bxc);
        let ac = dot3(&mut c, &a, &cc);
        let ab = dot3(&mut c, &a, &b);
        let r1 = scale3(&mut c, &b, ac);
        let r2 = scale3(&mut c, &cc, ab);
        let rhs = sub3(&mut c, &r1, &r2);
        let axb = cross3(&mut c, &a, &b);
        let perp = dot3(&mut c, &axb, &a);
        let amb = sub3(&mut c, &a, &b);
        let back = add3(&mut c, &amb, &b);
        let theta = c.var("theta");
        let (ct, st) = (c.cos(theta), c.sin(theta));
        let (zero, one) = (c.zero(), c.one());
        let mst = c.neg(st);
        let turned = mat_vec3(
            &mut c,
            &[[ct, mst, zero], [st, ct, zero], [zero, zero, one]],
            &[one, zero, zero],
        );
        let env = |s: Symbol| {
            let n = c.symbol_name(s);
            names
                .iter()
                .position(|&m| m == n)
                .map_or(0.8, |i| values[i])
        };
        let ev = |e: crate::Expr| c.eval(e, &env);
        for i in 0..3 {
            assert!(
                (ev(lhs[i]) - ev(rhs[i])).abs() < 1e-14,
                "BAC-CAB, component {i}"
            );
            assert!(
                (ev(back[i]) - values[i]).abs() < 1e-15,
                "a − b + b, component {i}"
            );
        }
        assert!(ev(perp).abs() < 1e-15, "(a × b)·a = {}", ev(perp));
        let want = [0.8f64.cos(), 0.8f64.sin(), 0.0];
        for i in 0..3 {
            assert!(
                (ev(turned[i]) - want[i]).abs() < 1e-15,
                "rotation, component {i}"
            );
        }
    }

    /// Frame A turned by θ about N's z: the products of the unit vectors
    /// across the two frames are those of the rotation (a_x·n_x = cos θ,
    /// a_x·n_y = sin θ, a_x × a_y = a_z = n_z, n_x × a_x = sin θ n_z), and
    /// v − v vanishes in every basis.
    #[test]
    fn dot_and_cross_across_frames_are_the_rotations() {
        let (mut s, n, a, _) = super::super::tests::turned_frame();
        let theta = 0.3f64;
        let env = |_: Symbol| theta;
        let mut v = s.vectors();
        let (ax, ay, az) = (v.unit(a, Axis::X), v.unit(a, Axis::Y), v.unit(a, Axis::Z));
        let (nx, ny, nz) = (v.unit(n, Axis::X), v.unit(n, Axis::Y), v.unit(n, Axis::Z));
        let dots = [v.dot(&ax, &nx), v.dot(&ax, &ny), v.dot(&az, &nz)];
        let axy = v.cross(&ax, &ay);
        let axy_n = v.express(&axy, n);
        let nxa = v.cross(&nx, &ax);
        let nxa_n = v.express(&nxa, n);
        let diff = v.sub(&ax, &ax);
        let diff_n = v.express(&diff, n);
        let sum = v.add(&ax, &ax);
        let two = v.ctx.int(2);
        let twice = v.scale(&ax, two);
        let (sum_n, twice_n) = (v.express(&sum, n), v.express(&twice, n));
        let ev = |e| s.ctx.eval(e, &env);
        let want_dots = [theta.cos(), theta.sin(), 1.0];
        for (d, w) in dots.iter().zip(want_dots) {
            assert!((ev(*d) - w).abs() < 1e-15, "{} vs {w}", ev(*d));
        }
        let close = |got: [crate::Expr; 3], want: [f64; 3]| {
            got.iter()
                .zip(want)
                .all(|(&g, w)| (s.ctx.eval(g, &env) - w).abs() < 1e-15)
        };
        assert!(close(axy_n, [0.0, 0.0, 1.0]), "a_x × a_y = n_z");
        assert!(close(nxa_n, [0.0, 0.0, theta.sin()]), "n_x × a_x");
        assert!(close(diff_n, [0.0; 3]), "v − v = 0");
        let twice_want = [2.0 * theta.cos(), 2.0 * theta.sin(), 0.0];
        assert!(
            close(sum_n, twice_want) && close(twice_n, twice_want),
            "v + v = 2v"
        );
    }
}
