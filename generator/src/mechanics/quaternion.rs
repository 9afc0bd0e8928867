//! Quaternion (Euler-parameter) attitude: a frame oriented by four
//! coordinates e = (e0, e1, e2, e3) (scalar first, Hamilton's convention)
//! with its angular velocity declared by three body-rate components ω
//! (in the new frame's basis), so that there are more coordinates than
//! speeds.
//!
//! [`System::frame_quaternion`] sets the direction-cosine matrix from e
//! (columns: the new basis in the parent's, v_parent = R(e) v_frame) and
//! the four kinematic equations ė = ½ e ⊗ (0, ω), which the user does not
//! write. The unit norm is not enforced in the equations: the kernels
//! integrate ė = ½ e ⊗ ω, whose exact flow keeps |e| constant, and the
//! model gets the kernel `normalized_q` (q with every quaternion divided
//! by its norm) for callers that renormalise after an integration step.
//! R(e) is the homogeneous form (diagonal e0² + e1² − e2² − e3², …), which
//! is |e|² times a rotation for any e.

use super::{FrameId, System};
use crate::expr::{Context, Expr};

/// R(e): the direction-cosine matrix of the unit quaternion e (scalar
/// first), columns the rotated basis in the parent's basis.
pub fn quaternion_dcm(c: &mut Context, e: [Expr; 4]) -> [[Expr; 3]; 3] {
    let [e0, e1, e2, e3] = e;
    let sq = |c: &mut Context, x: Expr| c.powi(x, 2);
    let (s0, s1, s2, s3) = (sq(c, e0), sq(c, e1), sq(c, e2), sq(c, e3));
    let two = c.int(2);
    let twice = |c: &mut Context, a: Expr, b: Expr, d: Expr, f: Expr, plus: bool| {
        let p = c.mul(a, b);
        let q = c.mul(d, f);
        let s = if plus { c.add(p, q) } else { c.sub(p, q) };
        c.mul(two, s)
    };
    let diag = |c: &mut Context, pos: [Expr; 2], neg: [Expr; 2]| {
        let n0 = c.neg(neg[0]);
        let n1 = c.neg(neg[1]);
        c.add_all(vec![pos[0], pos[1], n0, n1])
    };
    let r00 = diag(c, [s0, s1], [s2, s3]);
    let r11 = diag(c, [s0, s2], [s1, s3]);
    let r22 = diag(c, [s0, s3], [s1, s2]);
    let r01 = twice(c, e1, e2, e0, e3, false);
    let r02 = twice(c, e1, e3, e0, e2, true);
    let r10 = twice(c, e1, e2, e0, e3, true);
    let r12 = twice(c, e2, e3, e0, e1, false);
    let r20 = twice(c, e1, e3, e0, e2, false);
    let r21 = twice(c, e2, e3, e0, e1, true);
    [[r00, r01, r02], [r10, r11, r12], [r20, r21, r22]]
}

/// ė = ½ e ⊗ (0, ω), ω the angular velocity's components in the rotated
/// frame: (−e1 p − e2 q − e3 r, e0 p − e3 q + e2 r, e3 p + e0 q − e1 r,
/// −e2 p + e1 q + e0 r) / 2.
pub fn quaternion_rates(c: &mut Context, e: [Expr; 4], w: [Expr; 3]) -> [Expr; 4] {
    let [e0, e1, e2, e3] = e;
    let [p, q, r] = w;
    // (coefficient sign, quaternion component, rate) terms of each row
    let rows: [[(i64, Expr, Expr); 3]; 4] = [
        [(-1, e1, p), (-1, e2, q), (-1, e3, r)],
        [(1, e0, p), (-1, e3, q), (1, e2, r)],
        [(1, e3, p), (1, e0, q), (-1, e1, r)],
        [(-1, e2, p), (1, e1, q), (1, e0, r)],
    ];
    let half = c.rat(1, 2);
    rows.map(|row| {
        let terms: Vec<Expr> = row
            .iter()
            .map(|&(sign, a, b)| {
                let k = c.int(sign);
                c.mul_all(vec![k, a, b])
            })
            .collect();
        let s = c.add_all(terms);
        c.mul(half, s)
    })
}

impl System {
    /// A frame oriented relative to `parent` by the Euler parameters `e`
    /// (four coordinates, as [`System::coordinate`] returned them, scalar
    /// first), with angular velocity relative to the parent `omega`
    /// (components in the new frame, e.g. body-rate speeds p, q, r). Sets
    /// the coordinates' kinematic equations ė = ½ e ⊗ (0, ω) and records
    /// the quaternion for the `normalized_q` kernel; an `e` that is not a
    /// coordinate is a declaration error reported by [`System::kane`].
    pub fn frame_quaternion(
        &mut self,
        name: &str,
        parent: FrameId,
        e: [Expr; 4],
        omega: [Expr; 3],
    ) -> FrameId {
        let dcm = quaternion_dcm(&mut self.ctx, e);
        let rates = quaternion_rates(&mut self.ctx, e, omega);
        let mut indices = Vec::with_capacity(4);
        for (&x, r) in e.iter().zip(rates) {
            self.set_qdot(x, r);
            if let crate::Node::Sym(s) = *self.ctx.node(x) {
                if let Some(i) = self.q.iter().position(|&c| c == s) {
                    indices.push(i);
                }
            }
        }
        if let Ok(indices) = <[usize; 4]>::try_from(indices) {
            self.quaternions.push(indices);
        }
        self.frame_dcm(name, parent, dcm, omega)
    }

    /// q with every quaternion of [`System::quaternions`] divided by its
    /// norm (the other coordinates unchanged): the outputs of the kernel
    /// `normalized_q`, empty without quaternions.
    pub fn normalized_q(&mut self) -> Vec<Expr> {
        if self.quaternions.is_empty() {
            return vec![];
        }
        let mut out: Vec<Expr> = self.q.iter().map(|&s| self.ctx.sym(s)).collect();
        for e in self.quaternions.clone() {
            let squares: Vec<Expr> = e
                .iter()
                .filter_map(|&i| out.get(i).copied())
                .map(|x| self.ctx.powi(x, 2))
                .collect();
            let norm2 = self.ctx.add_all(squares);
            let minus_half = self.ctx.rat(-1, 2);
            let inv = self.ctx.pow(norm2, minus_half);
            for &i in &e {
                if let Some(x) = out.get_mut(i) {
                    *x = self.ctx.mul(*x, inv);
                }
            }
        }
        out
    }
}
