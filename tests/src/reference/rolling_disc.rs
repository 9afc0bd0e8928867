//! A thin uniform disc rolling without slipping on a horizontal plane.
//!
//! # Source
//!
//! The classic nonholonomic example of Kane & Levinson, *Dynamics: Theory
//! and Applications* (McGraw-Hill, 1985), the rolling disc, with their
//! choice of generalized speeds (angular-velocity components in the lean
//! frame). The equations below were re-derived by hand with the Newton–Euler
//! laws about the mass centre, eliminating the unknown contact force; the
//! derivation is summarised here so it can be checked line by line.
//!
//! # Frames and coordinates
//!
//! - `N` (inertial): `n₁`, `n₂` horizontal, `n₃` vertical **up**; the plane
//!   is `z = 0`.
//! - `A` (heading): rotate `N` by the yaw `q1` about `n₃`:
//!   `a₁ = cos q1 n₁ + sin q1 n₂`, `a₂ = −sin q1 n₁ + cos q1 n₂`, `a₃ = n₃`.
//!   `a₁` is the horizontal direction of travel (tangent to the contact path).
//! - `B` (lean): rotate `A` by the lean `q2` about `a₁`:
//!   `b₁ = a₁`, `b₂ = cos q2 a₂ + sin q2 a₃`, `b₃ = −sin q2 a₂ + cos q2 a₃`.
//!   `b₂` is the disc's symmetry (spin) axis; `b₁` and `b₃` span the disc
//!   plane, `b₃` pointing from the contact point `P` to the centre `C*`:
//!   `r(C*) = r(P) + R b₃`. Upright is `q2 = 0`; the centre height is
//!   `R cos q2`. Positive `q2` leans the disc towards `−a₂`.
//! - `C` (disc): rotate `B` by the spin `q3` about `b₂`.
//! - `x`, `y`: the contact point `P` on the plane, `r(P) = x n₁ + y n₂`.
//!
//! The disc's angular velocity is `ω = q̇1 a₃ + q̇2 b₁ + q̇3 b₂`. The
//! generalized speeds are its components in `B`:
//!
//! ```text
//! u1 = ω·b₁ = q̇2,   u2 = ω·b₂ = q̇3 + q̇1 sin q2,   u3 = ω·b₃ = q̇1 cos q2
//! ```
//!
//! so the kinematic differential equations are
//! `q̇1 = u3 / cos q2`, `q̇2 = u1`, `q̇3 = u2 − u3 tan q2` (singular when the
//! disc lies flat, `q2 = ±90°`).
//!
//! # Rolling constraint
//!
//! The material point of the disc at `P` has zero velocity, so
//! `v(C*) = ω × R b₃ = R (u2 b₁ − u1 b₂)`. The geometric contact point moves
//! with `ṙ(P) = v(C*) − R ω_B × b₃` where `ω_B = u1 b₁ + u3 tan q2 b₂ +
//! u3 b₃` is the angular velocity of the lean frame, which gives
//! `ṙ(P) = R q̇3 a₁`, i.e. `ẋ = R q̇3 cos q1`, `ẏ = R q̇3 sin q1`.
//!
//! # Dynamics
//!
//! Inertias about `C*`: axial `I₂ = ½ m R²` (about `b₂`), diametral
//! `I₁ = ¼ m R²`. Because the disc is axisymmetric about `b₂`, its central
//! inertia is constant in `B`, so `Ḣ = I₁ u̇1 b₁ + I₂ u̇2 b₂ + I₁ u̇3 b₃ +
//! ω_B × H` with `H = I₁ u1 b₁ + I₂ u2 b₂ + I₁ u3 b₃`. With contact force
//! `F` at `P` and gravity `−m g n₃`, Newton gives `F = m (a(C*) + g n₃)` and
//! Euler about `C*` gives `Ḣ = (−R b₃) × F`. In `B` components,
//! `a(C*) = R (u̇2 + u1 u3, −u̇1 + u2 u3, −u1² − u2 u3 tan q2)` and
//! `n₃ = sin q2 b₂ + cos q2 b₃`. Eliminating `F`:
//!
//! ```text
//! (I₁ + mR²) u̇1 = −I₁ u3² tan q2 + (I₂ + mR²) u2 u3 + m g R sin q2
//! (I₂ + mR²) u̇2 = −mR² u1 u3
//!        I₁ u̇3 = −I₂ u1 u2 + I₁ u1 u3 tan q2
//! ```
//!
//! and with the thin-disc inertias
//!
//! ```text
//! u̇1 = (4 g / 5 R) sin q2 − (1/5) u3² tan q2 + (6/5) u2 u3
//! u̇2 = −(2/3) u1 u3
//! u̇3 = −2 u1 u2 + u1 u3 tan q2
//! ```
//!
//! The contact force does no work (its point of application is at rest), so
//! the total energy `½ m |v(C*)|² + ½ (I₁ u1² + I₂ u2² + I₁ u3²) +
//! m g R cos q2` is conserved.

/// A thin uniform disc: mass `m`, radius `r`, gravitational acceleration `g`
/// (acting along `−n₃`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Disc {
    /// Mass.
    pub m: f64,
    /// Radius.
    pub r: f64,
    /// Gravitational acceleration (magnitude).
    pub g: f64,
}

/// Time derivative of the state `[q1, q2, q3, x, y, u1, u2, u3]`.
///
/// `q1` yaw (heading) about the vertical `n₃`, `q2` lean about the travel
/// direction `a₁`, `q3` spin about the disc axis `b₂`; `x`, `y` the contact
/// point; `u1`, `u2`, `u3` the disc's angular velocity components along
/// `b₁`, `b₂`, `b₃` (see the module documentation for the frames).
pub fn rhs(d: &Disc, state: [f64; 8]) -> [f64; 8] {
    let [q1, q2, _q3, _x, _y, u1, u2, u3] = state;
    let (s2, c2) = q2.sin_cos();
    let t2 = s2 / c2;
    let q1d = u3 / c2;
    let q2d = u1;
    let q3d = u2 - u3 * t2;
    let xd = d.r * q3d * q1.cos();
    let yd = d.r * q3d * q1.sin();
    let u1d = 0.8 * d.g / d.r * s2 - 0.2 * u3 * u3 * t2 + 1.2 * u2 * u3;
    let u2d = -2.0 / 3.0 * u1 * u3;
    let u3d = -2.0 * u1 * u2 + u1 * u3 * t2;
    [q1d, q2d, q3d, xd, yd, u1d, u2d, u3d]
}

/// Total mechanical energy: translational kinetic energy of the mass centre
/// (`½ m R² (u1² + u2²)`, from `v(C*) = R (u2 b₁ − u1 b₂)`), rotational
/// kinetic energy about the mass centre (`½ (¼ m R² (u1² + u3²) +
/// ½ m R² u2²)`) and potential energy `m g R cos q2` (mass centre height
/// above the plane).
pub fn energy(d: &Disc, state: [f64; 8]) -> f64 {
    let [_q1, q2, _q3, _x, _y, u1, u2, u3] = state;
    let mr2 = d.m * d.r * d.r;
    let trans = 0.5 * mr2 * (u1 * u1 + u2 * u2);
    let rot = 0.5 * (0.25 * mr2 * (u1 * u1 + u3 * u3) + 0.5 * mr2 * u2 * u2);
    trans + rot + d.m * d.g * d.r * q2.cos()
}

#[cfg(test)]
mod tests {
    //! The tests rebuild the geometry in `N` from elementary rotation
    //! matrices (`N ← disc = Rz(q1) Rx(q2) Ry(q3)`), independently of the
    //! `B`-frame formulas used by [`rhs`].
    use super::*;
    use crate::reference::algebra::{cross, dot, norm};
    use crate::reference::{rk4_step, TestRng};
    use kanegen_compare::nan_max;

    type M3 = [[f64; 3]; 3];

    fn disc() -> Disc {
        Disc {
            m: 1.3,
            r: 0.4,
            g: 9.81,
        }
    }

    fn mm(a: &M3, b: &M3) -> M3 {
        let mut c = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                c[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
            }
        }
        c
    }

    fn mv(a: &M3, x: [f64; 3]) -> [f64; 3] {
        [0, 1, 2].map(|i| a[i][0] * x[0] + a[i][1] * x[1] + a[i][2] * x[2])
    }

    fn tr(a: &M3) -> M3 {
        let mut t = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                t[i][j] = a[j][i];
            }
        }
        t
    }

    /// Orientation of the disc in `N`: columns are the disc-fixed axes.
    fn orientation(s: &[f64; 8]) -> M3 {
        let (s1, c1) = s[0].sin_cos();
        let (s2, c2) = s[1].sin_cos();
        let (s3, c3) = s[2].sin_cos();
        let rz = [[c1, -s1, 0.0], [s1, c1, 0.0], [0.0, 0.0, 1.0]];
        let rx = [[1.0, 0.0, 0.0], [0.0, c2, -s2], [0.0, s2, c2]];
        let ry = [[c3, 0.0, s3], [0.0, 1.0, 0.0], [-s3, 0.0, c3]];
        mm(&rz, &mm(&rx, &ry))
    }

    /// Disc axis (the disc-fixed `y` axis) in `N`.
    fn axis(s: &[f64; 8]) -> [f64; 3] {
        let o = orientation(s);
        [o[0][1], o[1][1], o[2][1]]
    }

    /// Mass centre in `N`: the contact point plus `R` times the unit vector,
    /// in the disc plane, that points most upwards.
    fn centre(d: &Disc, s: &[f64; 8]) -> [f64; 3] {
        let k = axis(s);
        let up = [0.0, 0.0, 1.0];
        let mut e = [
            up[0] - k[2] * k[0],
            up[1] - k[2] * k[1],
            up[2] - k[2] * k[2],
        ];
        let n = norm(e);
        e = e.map(|c| c / n);
        [s[3] + d.r * e[0], s[4] + d.r * e[1], d.r * e[2]]
    }

    /// The lowest material point of the disc rim, in `N`.
    fn lowest_point(d: &Disc, s: &[f64; 8]) -> [f64; 3] {
        let c = centre(d, s);
        let k = axis(s);
        let down = [0.0, 0.0, -1.0];
        let mut e = [
            down[0] - dot(down, k) * k[0],
            down[1] - dot(down, k) * k[1],
            down[2] - dot(down, k) * k[2],
        ];
        let n = norm(e);
        e = e.map(|x| x / n);
        [c[0] + d.r * e[0], c[1] + d.r * e[1], c[2] + d.r * e[2]]
    }

    /// State displaced along its own time derivative: `s + h ṡ`.
    fn along(d: &Disc, s: &[f64; 8], h: f64) -> [f64; 8] {
        let f = rhs(d, *s);
        let mut out = *s;
        for i in 0..8 {
            out[i] += h * f[i];
        }
        out
    }

    /// Angular velocity in `N` from `Ω = Ṙ Rᵀ` (directional derivative of the
    /// orientation along the state rates).
    fn omega_n(d: &Disc, s: &[f64; 8]) -> [f64; 3] {
        let h = 1e-6;
        let (rp, rm, r0) = (
            orientation(&along(d, s, h)),
            orientation(&along(d, s, -h)),
            orientation(s),
        );
        let mut rdot = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                rdot[i][j] = (rp[i][j] - rm[i][j]) / (2.0 * h);
            }
        }
        let om = mm(&rdot, &tr(&r0));
        [om[2][1], om[0][2], om[1][0]]
    }

    /// Mass-centre velocity in `N` (directional derivative of `centre`).
    fn centre_velocity(d: &Disc, s: &[f64; 8]) -> [f64; 3] {
        let h = 1e-6;
        let (cp, cm) = (centre(d, &along(d, s, h)), centre(d, &along(d, s, -h)));
        [0, 1, 2].map(|k| (cp[k] - cm[k]) / (2.0 * h))
    }

    fn generic_state() -> [f64; 8] {
        [0.3, 0.25, -0.4, 0.1, -0.2, 0.5, 7.0, 1.5]
    }

    #[test]
    fn energy_is_conserved() {
        let d = disc();
        let mut s = generic_state();
        let e0 = energy(&d, s);
        let dt = 1e-4;
        let mut max_rel: f64 = 0.0;
        let mut lean_range = (f64::MAX, f64::MIN);
        for _ in 0..100_000 {
            s = rk4_step(|x| rhs(&d, *x), &s, dt);
            max_rel = nan_max(max_rel, (energy(&d, s) - e0).abs() / e0.abs());
            lean_range = (lean_range.0.min(s[1]), lean_range.1.max(s[1]));
        }
        // The motion is non-trivial (the lean oscillates) but the disc never
        // falls flat.
        assert!(
            lean_range.1 - lean_range.0 > 0.05,
            "lean range {lean_range:?}"
        );
        assert!(
            lean_range.0 > -1.2 && lean_range.1 < 1.2,
            "lean range {lean_range:?}"
        );
        assert!(max_rel < 1e-8, "energy drift {max_rel:e}");
    }

    /// `n` seeded random states: every entry within `±bound`, the lean
    /// `q2` within `±lean`.
    fn random_states(seed: u64, n: usize, bound: f64, lean: f64) -> impl Iterator<Item = [f64; 8]> {
        let mut rng = TestRng::new(seed);
        (0..n).map(move |_| rng.array_narrowed(bound, 1, lean))
    }

    /// Energy computed independently in `N`: ½ m |v(C*)|² + ½ ωᵀ I ω +
    /// m g z(C*), with the inertia rotated by the disc orientation.
    #[test]
    fn energy_matches_independent_computation() {
        let d = disc();
        for s in random_states(21, 50, 3.0, 1.0) {
            let v = centre_velocity(&d, &s);
            let w = omega_n(&d, &s);
            let o = orientation(&s);
            let mr2 = d.m * d.r * d.r;
            let i_disc = [
                [0.25 * mr2, 0.0, 0.0],
                [0.0, 0.5 * mr2, 0.0],
                [0.0, 0.0, 0.25 * mr2],
            ];
            let i_n = mm(&o, &mm(&i_disc, &tr(&o)));
            let e =
                0.5 * d.m * dot(v, v) + 0.5 * dot(w, mv(&i_n, w)) + d.m * d.g * centre(&d, &s)[2];
            let e_ref = energy(&d, s);
            crate::assert_each_below("energy", &[e], &[e_ref], |w| 1e-7 * (1.0 + w.abs()));
        }
    }

    /// Upright rolling in a straight line at any constant spin is an
    /// equilibrium: no lean acceleration, no change of the speeds.
    #[test]
    fn upright_straight_rolling_is_an_equilibrium() {
        let d = disc();
        for spin in [-10.0, -1.0, 0.0, 0.5, 3.0, 25.0] {
            let s = [0.7, 0.0, 0.2, 1.0, 2.0, 0.0, spin, 0.0];
            let f = rhs(&d, s);
            for k in [0, 1, 5, 6, 7] {
                assert!(f[k].abs() < 1e-15, "spin {spin}: ṡ[{k}] = {}", f[k]);
            }
            // The contact point moves straight along the heading at R·spin.
            assert!((f[3] - d.r * spin * 0.7f64.cos()).abs() < 1e-14);
            assert!((f[4] - d.r * spin * 0.7f64.sin()).abs() < 1e-14);
        }
        // Without spin a leaning disc falls like a pendulum pivoting about
        // the contact line: (¼ + 1) m R² q̈2 = m g R sin q2.
        for q2 in [-0.5, 0.1, 0.8] {
            let f = rhs(&d, [0.0, q2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
            let expect = d.g * q2.sin() / (1.25 * d.r);
            assert!(
                (f[5] - expect).abs() < 1e-12,
                "q2 {q2}: {} vs {expect}",
                f[5]
            );
        }
    }

    /// The disc's material point at the contact has zero velocity:
    /// `v(C*) + ω × (r_low − r(C*)) = 0`, with `v(C*)`, `ω` and the lowest
    /// rim point all computed in `N` from the coordinates and their rates.
    /// Also checks that `(x, y)` is where the rim touches the plane.
    #[test]
    fn rolling_constraint_holds() {
        let d = disc();
        for s in random_states(33, 100, 5.0, 1.2) {
            let low = lowest_point(&d, &s);
            assert!(
                low[2].abs() < 1e-12
                    && (low[0] - s[3]).abs() < 1e-12
                    && (low[1] - s[4]).abs() < 1e-12
            );
            let c = centre(&d, &s);
            let v = centre_velocity(&d, &s);
            let w = omega_n(&d, &s);
            let rel = [low[0] - c[0], low[1] - c[1], low[2] - c[2]];
            let wxr = cross(w, rel);
            let vp = [v[0] + wxr[0], v[1] + wxr[1], v[2] + wxr[2]];
            let scale = 1.0 + d.r * norm(w);
            assert!(
                norm(vp) < 1e-7 * scale,
                "contact slips: {vp:?} (state {s:?})"
            );
            // ω components in the lean frame are the generalized speeds.
            let (s1, c1) = s[0].sin_cos();
            let (s2, c2) = s[1].sin_cos();
            let b1 = [c1, s1, 0.0];
            let b2 = [-s1 * c2, c1 * c2, s2];
            let b3 = [s1 * s2, -c1 * s2, c2];
            for (b, u) in [(b1, s[5]), (b2, s[6]), (b3, s[7])] {
                assert!((dot(w, b) - u).abs() < 1e-7 * scale);
            }
        }
    }

    /// Newton–Euler residual along a trajectory, computed in `N` by finite
    /// differences: with `F = m (a(C*) + g n₃)` the contact force, the
    /// central angular momentum must satisfy `dH/dt = (r_low − r(C*)) × F`.
    /// This checks the gyroscopic terms, which energy conservation cannot.
    #[test]
    fn newton_euler_balance_about_mass_centre() {
        let d = disc();
        let mut s = generic_state();
        let f = |x: &[f64; 8]| rhs(&d, *x);
        let mr2 = d.m * d.r * d.r;
        let i_disc = [
            [0.25 * mr2, 0.0, 0.0],
            [0.0, 0.5 * mr2, 0.0],
            [0.0, 0.0, 0.25 * mr2],
        ];
        let h_of = |x: &[f64; 8]| {
            let o = orientation(x);
            mv(&mm(&o, &mm(&i_disc, &tr(&o))), omega_n(&d, x))
        };
        let h = 1e-3;
        let sub = 10;
        let step = |x: &[f64; 8], dt: f64| {
            let mut y = *x;
            for _ in 0..sub {
                y = rk4_step(f, &y, dt / sub as f64);
            }
            y
        };
        for _ in 0..20 {
            for _ in 0..50 {
                s = rk4_step(f, &s, 1e-3);
            }
            let (sp, sm) = (step(&s, h), step(&s, -h));
            let (cp, c0, cm) = (centre(&d, &sp), centre(&d, &s), centre(&d, &sm));
            let a = [0, 1, 2].map(|k| (cp[k] - 2.0 * c0[k] + cm[k]) / (h * h));
            let force = [d.m * a[0], d.m * a[1], d.m * (a[2] + d.g)];
            let (hp, hm) = (h_of(&sp), h_of(&sm));
            let hdot = [0, 1, 2].map(|k| (hp[k] - hm[k]) / (2.0 * h));
            let low = lowest_point(&d, &s);
            let torque = cross([low[0] - c0[0], low[1] - c0[1], low[2] - c0[2]], force);
            let scale = mr2 * (1.0 + dot(omega_n(&d, &s), omega_n(&d, &s))) + d.m * d.g * d.r;
            for k in 0..3 {
                assert!(
                    (hdot[k] - torque[k]).abs() < 2e-5 * scale,
                    "k {k}: dH/dt {} vs moment {} (scale {scale})",
                    hdot[k],
                    torque[k]
                );
            }
        }
    }
}
