//! Standard 6-DOF rigid-body equations of motion in body axes.
//!
//! # Source
//!
//! Seed paper `001` (combat aircraft with asymmetric store ejection),
//! Appendix A, "Standard equations of motion in body axes", which quotes the
//! usual symmetric-aircraft form (only `Ixz`) from the flight-dynamics
//! textbooks:
//!
//! ```text
//! u̇ = r v − q w + X/m        (X includes −m g sin θ)
//! v̇ = p w − r u + Y/m        (Y includes  m g cos θ sin φ)
//! ẇ = q u − p v + Z/m        (Z includes  m g cos θ cos φ)
//! ```
//!
//! and the rotational equations with the inertia matrix
//! `[[Ixx, 0, −Ixz], [0, Iyy, 0], [−Ixz, 0, Izz]]`. The OCR of that appendix
//! is partly garbled, so the equations here are re-derived from the
//! Newton–Euler laws for a general (non-symmetric) rigid body, which contain
//! the appendix as the special case `Ixy = Iyz = 0`.
//!
//! # Derivation and conventions
//!
//! - Body axes `x` forward, `y` right, `z` down, origin at the centre of
//!   mass (CG). Velocity of the CG relative to the inertial frame, expressed
//!   in body axes: `V = (u, v, w)`. Angular velocity of the body relative to
//!   the inertial frame, in body axes: `ω = (p, q, r)`.
//! - Applied force `F = (X, Y, Z)` and moment about the CG `M = (L, M, N)`,
//!   both in body axes. Gravity is *not* added implicitly; use
//!   [`gravity_body`] and add it to `F`.
//! - Inertia tensor about the CG, in body axes:
//!   `J = [[Ixx, −Ixy, −Ixz], [−Ixy, Iyy, −Iyz], [−Ixz, −Iyz, Izz]]`, with
//!   moments `Ixx = ∫(y² + z²) dm` etc. and products *defined positive*,
//!   `Ixy = ∫x y dm`, `Iyz = ∫y z dm`, `Ixz = ∫x z dm`. Then the angular
//!   momentum about the CG is `H = J ω`.
//! - Translational: the inertial derivative of `V` seen from the rotating
//!   body frame is `V̇ + ω × V`, so `m (V̇ + ω × V) = F`.
//! - Rotational: about the CG, `dH/dt = J ω̇ + ω × (J ω) = M` (J is constant
//!   in body axes), solved here as `ω̇ = J⁻¹ (M − ω × J ω)` with the explicit
//!   adjugate inverse of the 3×3 matrix.
//! - Attitude: 3-2-1 Euler angles, yaw `ψ` about inertial `z` (down), then
//!   pitch `θ` about the new `y`, then roll `φ` about body `x`. The inertial
//!   frame is a flat-Earth NED frame: `x` north, `y` east, `z` down, so
//!   gravity is `(0, 0, +g)` inertially.
//! - The direction-cosine matrix `C` of [`dcm_body_from_inertial`] maps
//!   inertial components to body components, `v_b = C v_i`, with
//!   `C = R₁(φ) R₂(θ) R₃(ψ)` (passive elementary rotations).
//! - Euler-angle kinematics (singular at `θ = ±90°`):
//!   `φ̇ = p + (q sin φ + r cos φ) tan θ`, `θ̇ = q cos φ − r sin φ`,
//!   `ψ̇ = (q sin φ + r cos φ) / cos θ`.

use super::algebra::{cross, dot, inverse3, mat_mul, mat_vec};

/// Mass and inertia of a rigid body about its centre of mass, in body axes.
///
/// Products of inertia are the integrals `ixy = ∫x y dm`, `iyz = ∫y z dm`,
/// `ixz = ∫x z dm`; they enter the inertia tensor with a minus sign (see
/// [`RigidBody::inertia_matrix`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidBody {
    /// Mass `m`.
    pub m: f64,
    /// Moment of inertia about body `x`, `∫(y² + z²) dm`.
    pub ixx: f64,
    /// Moment of inertia about body `y`, `∫(x² + z²) dm`.
    pub iyy: f64,
    /// Moment of inertia about body `z`, `∫(x² + y²) dm`.
    pub izz: f64,
    /// Product of inertia `∫x y dm`.
    pub ixy: f64,
    /// Product of inertia `∫y z dm`.
    pub iyz: f64,
    /// Product of inertia `∫x z dm`.
    pub ixz: f64,
}

impl RigidBody {
    /// The body of mass `m` whose [`RigidBody::inertia_matrix`] is `j` (the
    /// products read above the diagonal, negated).
    pub fn from_inertia_matrix(m: f64, j: &[[f64; 3]; 3]) -> Self {
        RigidBody {
            m,
            ixx: j[0][0],
            iyy: j[1][1],
            izz: j[2][2],
            ixy: -j[0][1],
            iyz: -j[1][2],
            ixz: -j[0][2],
        }
    }

    /// The inertia tensor about the CG in body axes,
    /// `[[Ixx, −Ixy, −Ixz], [−Ixy, Iyy, −Iyz], [−Ixz, −Iyz, Izz]]`.
    pub fn inertia_matrix(&self) -> [[f64; 3]; 3] {
        [
            [self.ixx, -self.ixy, -self.ixz],
            [-self.ixy, self.iyy, -self.iyz],
            [-self.ixz, -self.iyz, self.izz],
        ]
    }

    /// Angular momentum about the CG in body axes, `H = J ω`.
    pub fn angular_momentum(&self, omega: [f64; 3]) -> [f64; 3] {
        mat_vec(&self.inertia_matrix(), omega)
    }

    /// Rotational kinetic energy `½ ωᵀ J ω`.
    pub fn rotational_energy(&self, omega: [f64; 3]) -> f64 {
        0.5 * dot(omega, self.angular_momentum(omega))
    }
}

/// Body-axis accelerations from the Newton–Euler equations.
///
/// `vel = (u, v, w)`, `omega = (p, q, r)`, `force = (X, Y, Z)` (all applied
/// forces *including* gravity, see [`gravity_body`]), `moment = (L, M, N)`
/// about the CG. Returns `((u̇, v̇, ẇ), (ṗ, q̇, ṙ))` from
/// `m (V̇ + ω × V) = F` and `J ω̇ + ω × J ω = M`.
pub fn body_accelerations(
    b: &RigidBody,
    vel: [f64; 3],
    omega: [f64; 3],
    force: [f64; 3],
    moment: [f64; 3],
) -> ([f64; 3], [f64; 3]) {
    let wxv = cross(omega, vel);
    let vdot = [
        force[0] / b.m - wxv[0],
        force[1] / b.m - wxv[1],
        force[2] / b.m - wxv[2],
    ];
    let h = b.angular_momentum(omega);
    let wxh = cross(omega, h);
    let rhs = [moment[0] - wxh[0], moment[1] - wxh[1], moment[2] - wxh[2]];
    let jinv = inverse3(&b.inertia_matrix());
    (vdot, mat_vec(&jinv, rhs))
}

/// Weight `m g` in body axes for 3-2-1 Euler angles roll `phi`, pitch
/// `theta` (radians); `g_m` is the weight magnitude `m g`.
///
/// Gravity is `(0, 0, m g)` in the NED inertial frame; rotated into body
/// axes it is `(−m g sin θ, m g sin φ cos θ, m g cos φ cos θ)` (independent of
/// yaw).
pub fn gravity_body(phi: f64, theta: f64, g_m: f64) -> [f64; 3] {
    [
        -g_m * theta.sin(),
        g_m * phi.sin() * theta.cos(),
        g_m * phi.cos() * theta.cos(),
    ]
}

/// 3-2-1 Euler-angle rates `(φ̇, θ̇, ψ̇)` from roll `phi`, pitch `theta`
/// (radians) and body rates `omega = (p, q, r)`.
///
/// `φ̇ = p + (q sin φ + r cos φ) tan θ`, `θ̇ = q cos φ − r sin φ`,
/// `ψ̇ = (q sin φ + r cos φ) / cos θ`; singular at `θ = ±90°`.
pub fn euler_rates(phi: f64, theta: f64, omega: [f64; 3]) -> [f64; 3] {
    let [p, q, r] = omega;
    let (sp, cp) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let a = q * sp + r * cp;
    [p + a * st / ct, q * cp - r * sp, a / ct]
}

/// Angular acceleration `ω̇ = J⁻¹ (−ω × J ω)` of a torque-free rigid body
/// (Euler's equations for a general inertia tensor).
pub fn torque_free_omega_dot(j: &RigidBody, omega: [f64; 3]) -> [f64; 3] {
    body_accelerations(j, [0.0; 3], omega, [0.0; 3], [0.0; 3]).1
}

/// Direction-cosine matrix from the NED inertial frame to body axes for 3-2-1
/// Euler angles (radians): `v_body = C v_inertial`, `C = R₁(φ) R₂(θ) R₃(ψ)`.
/// Its transpose maps body components back to inertial ones.
pub fn dcm_body_from_inertial(phi: f64, theta: f64, psi: f64) -> [[f64; 3]; 3] {
    let (sf, cf) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let (ss, cs) = psi.sin_cos();
    let r1 = [[1.0, 0.0, 0.0], [0.0, cf, sf], [0.0, -sf, cf]];
    let r2 = [[ct, 0.0, -st], [0.0, 1.0, 0.0], [st, 0.0, ct]];
    let r3 = [[cs, ss, 0.0], [-ss, cs, 0.0], [0.0, 0.0, 1.0]];
    mat_mul(&r1, &mat_mul(&r2, &r3))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::algebra::{norm, transpose};
    use crate::reference::{rk4_step, TestRng};
    use kanegen_compare::nan_max;

    /// A body with all three products of inertia non-zero (positive
    /// definite, satisfies the triangle inequalities of principal moments).
    fn asymmetric_body() -> RigidBody {
        RigidBody {
            m: 3.0,
            ixx: 1.2,
            iyy: 2.1,
            izz: 2.7,
            ixy: 0.15,
            iyz: -0.2,
            ixz: 0.3,
        }
    }

    #[test]
    fn inverse_is_an_inverse() {
        // The inertia tensor, and a non-symmetric matrix so that a transposed
        // cofactor would be caught too.
        let general = [[2.0, -1.0, 0.5], [0.3, 1.5, -0.7], [-0.4, 0.9, 3.0]];
        for a in [asymmetric_body().inertia_matrix(), general] {
            for p in [mat_mul(&a, &inverse3(&a)), mat_mul(&inverse3(&a), &a)] {
                for (i, row) in p.iter().enumerate() {
                    for (j, &pij) in row.iter().enumerate() {
                        let expect = if i == j { 1.0 } else { 0.0 };
                        assert!((pij - expect).abs() < 1e-14, "A A⁻¹[{i}][{j}] = {pij}");
                    }
                }
            }
        }
    }

    /// The sign convention of the products of inertia: for a cloud of point
    /// masses with centroid at the origin, `H = Σ mᵢ rᵢ × (ω × rᵢ)` must equal
    /// `J ω` with `Ixy = Σ m x y` etc. entering `J` with a minus sign.
    #[test]
    fn inertia_convention_matches_point_masses() {
        let mut rng = TestRng::new(7);
        let mut pts: Vec<(f64, [f64; 3])> = (0..7)
            .map(|_| (rng.uniform(0.5, 2.0), rng.vec3(-1.0, 1.0)))
            .collect();
        let mtot: f64 = pts.iter().map(|p| p.0).sum();
        let mut cg = [0.0; 3];
        for (m, r) in &pts {
            for k in 0..3 {
                cg[k] += m * r[k] / mtot;
            }
        }
        for (_, r) in pts.iter_mut() {
            for k in 0..3 {
                r[k] -= cg[k];
            }
        }
        let mut b = RigidBody {
            m: mtot,
            ixx: 0.0,
            iyy: 0.0,
            izz: 0.0,
            ixy: 0.0,
            iyz: 0.0,
            ixz: 0.0,
        };
        for (m, [x, y, z]) in &pts {
            b.ixx += m * (y * y + z * z);
            b.iyy += m * (x * x + z * z);
            b.izz += m * (x * x + y * y);
            b.ixy += m * x * y;
            b.iyz += m * y * z;
            b.ixz += m * x * z;
        }
        assert!(b.ixy.abs() > 1e-2 && b.iyz.abs() > 1e-2 && b.ixz.abs() > 1e-2);
        for _ in 0..20 {
            let w = rng.vec3(-2.0, 2.0);
            let mut h = [0.0; 3];
            let mut t = 0.0;
            for (m, r) in &pts {
                let v = cross(w, *r);
                let hi = cross(*r, v);
                for k in 0..3 {
                    h[k] += m * hi[k];
                }
                t += 0.5 * m * dot(v, v);
            }
            let hj = b.angular_momentum(w);
            crate::assert_each_below("H", &h, &hj, |_| 1e-12);
            assert!((t - b.rotational_energy(w)).abs() < 1e-12);
        }
    }

    /// Torque-free motion conserves |H| (H is constant inertially, and body
    /// axes only rotate it) and the kinetic energy ½ωᵀJω.
    #[test]
    fn torque_free_conserves_momentum_magnitude_and_energy() {
        let b = asymmetric_body();
        let mut w = [0.7, -1.1, 0.9];
        let h0 = norm(b.angular_momentum(w));
        let t0 = b.rotational_energy(w);
        let dt = 1e-3;
        let mut max_dh: f64 = 0.0;
        let mut max_dt: f64 = 0.0;
        let mut max_change: f64 = 0.0;
        for _ in 0..10_000 {
            w = rk4_step(|x| torque_free_omega_dot(&b, *x), &w, dt);
            max_dh = nan_max(max_dh, (norm(b.angular_momentum(w)) - h0).abs() / h0);
            max_dt = nan_max(max_dt, (b.rotational_energy(w) - t0).abs() / t0);
            max_change = nan_max(max_change, (w[0] - 0.7).abs());
        }
        // The motion is genuinely non-trivial...
        assert!(max_change > 0.1, "ω barely moved: {max_change}");
        // ...and the invariants hold.
        assert!(max_dh < 1e-9, "|H| drift {max_dh:e}");
        assert!(max_dt < 1e-9, "T drift {max_dt:e}");
    }

    /// With principal axes, the general equations reduce to Euler's
    /// textbook equations `ṗ = ((Iyy − Izz) q r + L)/Ixx` etc.
    #[test]
    fn diagonal_inertia_reduces_to_euler_equations() {
        let mut rng = TestRng::new(42);
        for _ in 0..100 {
            let [ixx, iyy, izz] = rng.vec3(0.5, 3.0);
            let b = RigidBody {
                m: rng.uniform(0.5, 5.0),
                ixx,
                iyy,
                izz,
                ixy: 0.0,
                iyz: 0.0,
                ixz: 0.0,
            };
            let [p, q, r] = rng.vec3(-3.0, 3.0);
            let [l, m, n] = rng.vec3(-2.0, 2.0);
            let textbook = [
                ((iyy - izz) * q * r + l) / ixx,
                ((izz - ixx) * r * p + m) / iyy,
                ((ixx - iyy) * p * q + n) / izz,
            ];
            let (_, wd) =
                body_accelerations(&b, rng.vec3(-5.0, 5.0), [p, q, r], [0.0; 3], [l, m, n]);
            let tf = torque_free_omega_dot(&b, [p, q, r]);
            for k in 0..3 {
                assert!((wd[k] - textbook[k]).abs() < 1e-12 * (1.0 + textbook[k].abs()));
            }
            let tf_book = [
                (iyy - izz) * q * r / ixx,
                (izz - ixx) * r * p / iyy,
                (ixx - iyy) * p * q / izz,
            ];
            for k in 0..3 {
                assert!((tf[k] - tf_book[k]).abs() < 1e-12 * (1.0 + tf_book[k].abs()));
            }
        }
    }

    /// The symmetric-aircraft case of the seed paper's Appendix A (only
    /// `Ixz`): the rotational equations `Ixx ṗ − Ixz ṙ = L + (Iyy − Izz) q r
    /// + Ixz p q`, `Iyy q̇ = M + (Izz − Ixx) r p − Ixz (p² − r²)`,
    /// `Izz ṙ − Ixz ṗ = N + (Ixx − Iyy) p q − Ixz q r` must be satisfied.
    #[test]
    fn symmetric_aircraft_form_is_satisfied() {
        let mut rng = TestRng::new(3);
        for _ in 0..100 {
            let b = RigidBody {
                m: 1.0,
                ixx: rng.uniform(1.0, 2.0),
                iyy: rng.uniform(2.0, 4.0),
                izz: rng.uniform(3.0, 5.0),
                ixy: 0.0,
                iyz: 0.0,
                ixz: rng.uniform(-0.4, 0.4),
            };
            let [p, q, r] = rng.vec3(-3.0, 3.0);
            let [l, m, n] = rng.vec3(-2.0, 2.0);
            let (_, [pd, qd, rd]) =
                body_accelerations(&b, [0.0; 3], [p, q, r], [0.0; 3], [l, m, n]);
            let e1 = b.ixx * pd - b.ixz * rd - (l + (b.iyy - b.izz) * q * r + b.ixz * p * q);
            let e2 = b.iyy * qd - (m + (b.izz - b.ixx) * r * p - b.ixz * (p * p - r * r));
            let e3 = b.izz * rd - b.ixz * pd - (n + (b.ixx - b.iyy) * p * q - b.ixz * q * r);
            for e in [e1, e2, e3] {
                assert!(e.abs() < 1e-12, "residual {e:e}");
            }
        }
    }

    /// Frame invariance: describing the same body in rotated body axes
    /// (`J' = R J Rᵀ`, `ω' = R ω`, `M' = R M`) must give `ω̇' = R ω̇`.
    #[test]
    fn rotational_equations_are_frame_invariant() {
        let mut rng = TestRng::new(11);
        let b = asymmetric_body();
        for _ in 0..20 {
            let [a1, a2, a3] = rng.vec3(-1.5, 1.5);
            let rot = dcm_body_from_inertial(a1, a2, a3);
            let j = b.inertia_matrix();
            let jr = mat_mul(&rot, &mat_mul(&j, &transpose(&rot)));
            let br = RigidBody::from_inertia_matrix(b.m, &jr);
            let w = rng.vec3(-2.0, 2.0);
            let mo = rng.vec3(-1.0, 1.0);
            let (_, wd) = body_accelerations(&b, [0.0; 3], w, [0.0; 3], mo);
            let (_, wdr) =
                body_accelerations(&br, [0.0; 3], mat_vec(&rot, w), [0.0; 3], mat_vec(&rot, mo));
            let expect = mat_vec(&rot, wd);
            crate::assert_each_below("R ω̇", &wdr, &expect, |_| 1e-12);
        }
    }

    /// `gravity_body` is the NED gravity vector rotated by the 3-2-1 DCM, and
    /// a body under gravity alone has inertial acceleration `(0, 0, g)`
    /// whatever its attitude, velocity and rates.
    #[test]
    fn gravity_only_gives_inertial_g_down() {
        let mut rng = TestRng::new(5);
        let g = 9.80665;
        for _ in 0..100 {
            let b = RigidBody {
                m: rng.uniform(0.5, 10.0),
                ..asymmetric_body()
            };
            let [phi, theta, psi] = [
                rng.uniform(-3.1, 3.1),
                rng.uniform(-1.5, 1.5),
                rng.uniform(-3.1, 3.1),
            ];
            let c = dcm_body_from_inertial(phi, theta, psi);
            let fg = gravity_body(phi, theta, b.m * g);
            let fg_rot = mat_vec(&c, [0.0, 0.0, b.m * g]);
            for k in 0..3 {
                assert!((fg[k] - fg_rot[k]).abs() < 1e-12 * b.m * g);
            }
            let vel = rng.vec3(-50.0, 50.0);
            let omega = rng.vec3(-2.0, 2.0);
            let (vdot, _) = body_accelerations(&b, vel, omega, fg, [0.0; 3]);
            let wxv = cross(omega, vel);
            let a_body = [vdot[0] + wxv[0], vdot[1] + wxv[1], vdot[2] + wxv[2]];
            let a_inertial = mat_vec(&transpose(&c), a_body);
            assert!(a_inertial[0].abs() < 1e-10 && a_inertial[1].abs() < 1e-10);
            assert!((a_inertial[2] - g).abs() < 1e-10);
        }
    }

    /// The Euler-angle rates reproduce the DCM kinematics `Ċ = −[ω×] C`
    /// (finite difference of `C` along the returned rates).
    #[test]
    fn euler_rates_match_dcm_kinematics() {
        let mut rng = TestRng::new(9);
        let h = 1e-6;
        for _ in 0..100 {
            let ang = [
                rng.uniform(-3.1, 3.1),
                rng.uniform(-1.3, 1.3),
                rng.uniform(-3.1, 3.1),
            ];
            let w = rng.vec3(-2.0, 2.0);
            let rates = euler_rates(ang[0], ang[1], w);
            let at = |s: f64| {
                dcm_body_from_inertial(
                    ang[0] + s * rates[0],
                    ang[1] + s * rates[1],
                    ang[2] + s * rates[2],
                )
            };
            let (cp, cm, c) = (at(h), at(-h), at(0.0));
            let wx = [[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]];
            let expect = mat_mul(&wx, &c);
            for i in 0..3 {
                for j in 0..3 {
                    let cdot = (cp[i][j] - cm[i][j]) / (2.0 * h);
                    assert!(
                        (cdot + expect[i][j]).abs() < 1e-7,
                        "Ċ[{i}][{j}] {cdot} vs {}",
                        -expect[i][j]
                    );
                }
            }
        }
    }

    /// Full 6-DOF free fall of a tumbling body from rest: integrating the
    /// Euler angles, body velocities and rates (and the inertial position
    /// from `Cᵀ V`) must give exactly the parabola `z = ½ g t²`, `ż = g t`.
    #[test]
    fn tumbling_free_fall_follows_parabola() {
        let b = asymmetric_body();
        let g = 9.81;
        // state: φ θ ψ, u v w, p q r, x y z (NED)
        let f = |s: &[f64; 12]| -> [f64; 12] {
            let (phi, theta, psi) = (s[0], s[1], s[2]);
            let vel = [s[3], s[4], s[5]];
            let w = [s[6], s[7], s[8]];
            let er = euler_rates(phi, theta, w);
            let (vd, wd) =
                body_accelerations(&b, vel, w, gravity_body(phi, theta, b.m * g), [0.0; 3]);
            let xd = mat_vec(&transpose(&dcm_body_from_inertial(phi, theta, psi)), vel);
            [
                er[0], er[1], er[2], vd[0], vd[1], vd[2], wd[0], wd[1], wd[2], xd[0], xd[1], xd[2],
            ]
        };
        let mut s = [0.2, -0.3, 1.0, 0.0, 0.0, 0.0, 0.4, 0.3, -0.5, 0.0, 0.0, 0.0];
        let dt = 1e-3;
        let mut max_theta: f64 = 0.0;
        for _ in 0..3000 {
            s = rk4_step(f, &s, dt);
            max_theta = nan_max(max_theta, s[1].abs());
        }
        assert!(max_theta < 1.3, "passed near gimbal lock: θ = {max_theta}");
        let t = 3.0;
        assert!(
            s[9].abs() < 1e-9 && s[10].abs() < 1e-9,
            "drifted horizontally: {s:?}"
        );
        assert!((s[11] - 0.5 * g * t * t).abs() < 1e-9, "z = {}", s[11]);
        let v_i = mat_vec(
            &transpose(&dcm_body_from_inertial(s[0], s[1], s[2])),
            [s[3], s[4], s[5]],
        );
        assert!(v_i[0].abs() < 1e-9 && v_i[1].abs() < 1e-9 && (v_i[2] - g * t).abs() < 1e-9);
        // The body velocity components are non-trivial (the body tumbled).
        assert!(s[3].abs() > 1.0 && s[4].abs() > 1.0);
    }
}
