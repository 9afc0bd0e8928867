//! The attitude mapping between 3-2-1 Euler angles and Euler parameters
//! (a unit quaternion, scalar first, Hamilton's product), written by hand
//! as products of the three elementary rotations, for comparing a
//! quaternion-attitude model with its Euler-angle twin (seed 001's aircraft).
//!
//! The body frame B is N turned by ψ about z, then θ about y′, then φ about
//! x″, so e = e_z(ψ) ⊗ e_y(θ) ⊗ e_x(φ) with e_k(a) = (cos a/2, sin a/2 n_k),
//! and a body vector v_B has the inertial components e ⊗ (0, v_B) ⊗ e*.
//! Each elementary factor depends on one angle only, so every partial
//! derivative of e with respect to (φ, θ, ψ), of any order, is the same
//! product with each factor differentiated as often as its angle is
//! ([`derivative`]): d/da (cos a/2, sin a/2 n) = ½ (−sin a/2, cos a/2 n).
//! The angles come back from e through the body axes' inertial components
//! ([`euler_321`]).

use super::algebra::Vec3;

/// A quaternion (w, x, y, z), scalar first.
pub type Quat = [f64; 4];

/// The Hamilton product a ⊗ b.
pub fn product(a: Quat, b: Quat) -> Quat {
    let [a0, a1, a2, a3] = a;
    let [b0, b1, b2, b3] = b;
    [
        a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
        a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
        a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
        a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0,
    ]
}

/// The `order`-th derivative with respect to `angle` of the elementary
/// rotation (cos angle/2, sin angle/2 along body axis `axis`): each
/// derivative advances the half angle by a quarter turn and halves.
fn elementary(axis: usize, angle: f64, order: u32) -> Quat {
    let shifted = angle / 2.0 + f64::from(order) * core::f64::consts::FRAC_PI_2;
    let k = 0.5_f64.powi(order as i32);
    let mut e = [k * shifted.cos(), 0.0, 0.0, 0.0];
    e[axis + 1] = k * shifted.sin();
    e
}

/// ∂^(a+b+c) e / ∂φ^a ∂θ^b ∂ψ^c at `angles` = (φ, θ, ψ) for `orders` =
/// (a, b, c); orders (0, 0, 0) is the quaternion itself.
pub fn derivative(angles: [f64; 3], orders: [u32; 3]) -> Quat {
    let [phi, theta, psi] = angles;
    let [a, b, c] = orders;
    product(
        elementary(2, psi, c),
        product(elementary(1, theta, b), elementary(0, phi, a)),
    )
}

/// The quaternion of the 3-2-1 Euler angles (φ, θ, ψ).
pub fn quaternion(angles: [f64; 3]) -> Quat {
    derivative(angles, [0, 0, 0])
}

/// The Jacobian ∂e/∂(φ, θ, ψ): column k is the derivative along angle k.
pub fn jacobian(angles: [f64; 3]) -> [Quat; 3] {
    [[1, 0, 0], [0, 1, 0], [0, 0, 1]].map(|o| derivative(angles, o))
}

/// The inertial components of the body vector `v` for the attitude `e`:
/// e ⊗ (0, v) ⊗ e*, with e* the conjugate.
pub fn rotate(e: Quat, v: Vec3) -> Vec3 {
    let [e0, e1, e2, e3] = e;
    let [_, x, y, z] = product(product(e, [0.0, v[0], v[1], v[2]]), [e0, -e1, -e2, -e3]);
    [x, y, z]
}

/// The 3-2-1 Euler angles (φ, θ, ψ) of a unit quaternion, from the
/// inertial components of the body axes: θ from the nose's vertical, φ
/// from the wing's and the belly's, ψ from the nose's horizontal.
pub fn euler_321(e: Quat) -> [f64; 3] {
    let [nx, ny, nz] = rotate(e, [1.0, 0.0, 0.0]);
    let [_, _, wing_down] = rotate(e, [0.0, 1.0, 0.0]);
    let [_, _, belly_down] = rotate(e, [0.0, 0.0, 1.0]);
    [
        wing_down.atan2(belly_down),
        (-nz).atan2((nx * nx + ny * ny).sqrt()),
        ny.atan2(nx),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::algebra::{mat_vec, transpose};
    use crate::reference::rigid_body::dcm_body_from_inertial;
    use crate::reference::TestRng;
    use kanegen_compare::{rel_err, Worst};

    fn random_angles(rng: &mut TestRng) -> [f64; 3] {
        [
            rng.uniform(-3.0, 3.0),
            rng.uniform(-1.5, 1.5),
            rng.uniform(-3.0, 3.0),
        ]
    }

    /// The quaternion rotates body vectors as the 3-2-1 direction-cosine
    /// matrix of `rigid_body` (written from elementary matrices), is a unit
    /// quaternion, and gives its angles back.
    #[test]
    fn quaternion_agrees_with_the_direction_cosines_and_round_trips() {
        let mut rng = TestRng::new(0xa771);
        let mut worst = Worst::new();
        for (a, v) in (0..500).map(|_| (random_angles(&mut rng), rng.vec3(-2.0, 2.0))) {
            let e = quaternion(a);
            let n2: f64 = e.iter().map(|x| x * x).sum();
            worst.record(rel_err(n2, 1.0, 1.0));
            let want = mat_vec(&transpose(&dcm_body_from_inertial(a[0], a[1], a[2])), v);
            let got = rotate(e, v);
            for k in 0..3 {
                worst.record(rel_err(got[k], want[k], 1.0));
            }
            let back = euler_321(e);
            for k in 0..3 {
                worst.record(rel_err(back[k], a[k], 1.0));
            }
        }
        worst.assert_within(1e-13, "quaternion of the Euler angles");
    }

    /// First and second partial derivatives against central differences.
    #[test]
    fn derivatives_match_central_differences() {
        let mut rng = TestRng::new(0xa772);
        let angles: Vec<[f64; 3]> = (0..200).map(|_| random_angles(&mut rng)).collect();
        let mut worst = Worst::new();
        let h = 1e-5;
        for &a in &angles {
            for k in 0..3 {
                let step = |s: f64| {
                    let mut b = a;
                    b[k] += s;
                    b
                };
                let mut order = [0; 3];
                order[k] = 1;
                let d = derivative(a, order);
                let (p, m) = (quaternion(step(h)), quaternion(step(-h)));
                for j in 0..4 {
                    worst.record(rel_err(d[j], (p[j] - m[j]) / (2.0 * h), 1.0));
                }
                for l in 0..3 {
                    let mut second = order;
                    second[l] += 1;
                    let d2 = derivative(a, second);
                    let mut first = [0; 3];
                    first[l] = 1;
                    let (p, m) = (derivative(step(h), first), derivative(step(-h), first));
                    for j in 0..4 {
                        worst.record(rel_err(d2[j], (p[j] - m[j]) / (2.0 * h), 1.0));
                    }
                }
            }
        }
        worst.assert_within(1e-9, "partial derivatives of the quaternion");
    }
}
