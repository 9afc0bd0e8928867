//! Variable-mass 6-DOF aircraft with an asymmetric store ejection (seed 001),
//! by hand.
//!
//! # Source
//!
//! Seed paper `001`: B. K. Mukherjee and M. Sinha, "Extreme aircraft
//! maneuver under sudden lateral CG movement: Modeling and control",
//! Aerospace Science and Technology, 2017, read in an OCR copy (heavily
//! garbled). §2 derives the equations of motion of an aircraft
//! whose body axes stay at a reference point `o` in the plane of symmetry
//! while mass leaves it at a port `r_e` with a relative velocity `V_R`:
//! eqs. (16) and (44) (force and moment balance), (45)–(48) (mass-property
//! rates), (49) (compact matrix form), (50)–(51) (external loads, gravity
//! included) and (52) (the jump at a discrete ejection). §3.4 rewrites the
//! motion about the shifted CG, eqs. (63)–(64). Appendix C gives the
//! aircraft's mass, size and inertias; §3.3 the two-store case.
//! The per-equation transcription, every guessed OCR reading and the paper's
//! problems are in `docs/seed001-equations.md`; `docs/paper-notes.md`
//! ("Seed 001") summarises the problems.
//!
//! # Conventions
//!
//! - Earth axes NED (flat, non-rotating Earth): `x` north, `y` east, `z`
//!   down; gravity `+g` along Earth `z`.
//! - Body axes at `o`, fixed in the airframe, `x` forward, `y` right
//!   (starboard), `z` down. `o` lies in the plane of symmetry; in the
//!   paper's case it is the pre-ejection CG.
//! - Attitude: 3-2-1 Euler angles, yaw `ψ`, pitch `θ`, roll `φ`, the DCM
//!   `C = R₁(φ) R₂(θ) R₃(ψ)` maps Earth components to body components
//!   (`reference::rigid_body::dcm_body_from_inertial`, same conventions).
//! - State `[x, y, z, φ, θ, ψ, u, v, w, p, q, r]`: `r_o = (x, y, z)` the Earth
//!   position of `o`, `V = (u, v, w)` the inertial velocity of `o` in body
//!   axes, `ω = (p, q, r)` the body rates (rad/s; the paper's nomenclature
//!   says deg/s, the equations need rad/s).
//! - Mass properties of everything still on board (airframe plus any store
//!   not yet fired): mass `m`, CG `r_cg = (x_cg, y_cg, z_cg)` from `o` in body
//!   axes, inertia `I_o` about `o` in body axes,
//!   `I_o = [[Ixx, −Ixy, −Ixz], [−Ixy, Iyy, −Iyz], [−Ixz, −Iyz, Izz]]` with
//!   `Ixy = ∫x y dm` etc. (products enter with minus signs), i.e.
//!   `I_o = ∫(|ρ|² 1 − ρ ρᵀ) dm`.
//! - Ejection port at `r_e` (body axes) with mass rate `ṁ ≤ 0`; the ejected
//!   mass leaves with velocity `V_R` relative to the airframe at the port
//!   (body axes), i.e. with inertial velocity `V + ω × r_e + V_R`.
//! - External loads: a force `F` and a moment `M_o` about `o`, body axes,
//!   **not** including gravity, which every function adds itself from
//!   `m g` (eqs. 50–51). `[a×]` is the matrix of `x ↦ a × x`; the paper's
//!   `S(a)` of eq. (48) is its transpose, `S(a) x = x × a`, and
//!   `S(a) S(a)ᵀ = [a×][a×]ᵀ = |a|² 1 − a aᵀ` (the inertia of a unit point
//!   mass at `a`).
//!
//! # Mass-property rates, eqs. (45)–(47)
//!
//! A mass `dm = −ṁ dt > 0` leaving at `r_e` removes `dm` from `m`, `r_e dm`
//! from the first moment `c = m r_cg` and `dm S(r_e) S(r_e)ᵀ` from `I_o`
//! (the stores are point masses at the port):
//!
//! ```text
//! ṁ = f(t)                                  (45)
//! d(m r_cg)/dt = ṁ r_e  ⇔  ṙ_cg = (ṁ/m)(r_e − r_cg)       (46)
//! İ_o = ṁ S(r_e) S(r_e)ᵀ                     (47)
//! ```
//!
//! (derivatives in the body frame). [`mass_property_rates`] returns them;
//! [`mass_after`] is their exact integral for a finite `Δm`.
//!
//! # Continuous ejection: momentum balance about `o`
//!
//! Control-volume argument. At time `t` take the closed system "body (mass
//! `m`) + the parcel `dm = −ṁ dt` about to leave". At `t + dt` the parcel
//! is outside, moving with `v_e = V + ω × r_e + V_R` (inertial, written in
//! body axes). With `P = m V + ω × c` the body's linear momentum and `F_t =
//! F + m g_b` the total external force (`g_b = C (0, 0, g)`):
//!
//! ```text
//! P(t+dt) + dm v_e − P(t) = F_t dt   ⇒   dP/dt = F_t + ṁ v_e .
//! ```
//!
//! The inertial derivative of `P` is `ṁ V + m a_o + ω̇ × c + ω × (ċ + ω × c)`
//! with `a_o = V̇ + ω × V` (the inertial acceleration of `o`, body axes,
//! `V̇ = (u̇, v̇, ẇ)`) and `ċ = ṁ r_e` (46). The terms `ṁ V + ṁ ω × r_e`
//! cancel against `ṁ v_e`, leaving
//!
//! ```text
//! m (a_o + ω̇ × r_cg + ω × (ω × r_cg)) = F + m g_b + ṁ V_R .        (16)
//! ```
//!
//! Angular momentum about the fixed Earth origin `O`:
//! `h = r_o × P + H_o`, `H_o = ∫ρ × v dm = c × V + I_o ω` (absolute
//! velocities, moment point `o`). The same closed-system argument gives
//! `dh/dt = r_o × F_t + M_t + ṁ (r_o + r_e) × v_e`, with `M_t = M_o + r_cg × m
//! g_b` the total moment about `o`. Using `dr_o/dt = V` and `dP/dt` above,
//! `V × (ω × c) + dH_o/dt = M_t + ṁ r_e × v_e`. Now
//! `dH_o/dt = (ṁ r_e + ω × c) × V + c × a_o + İ_o ω + I_o ω̇ + ω × I_o ω`;
//! the `(ω × c) × V` term cancels `V × (ω × c)`, `ṁ r_e × V` cancels the same
//! part of `ṁ r_e × v_e`, and `İ_o ω = ṁ S(r_e)S(r_e)ᵀ ω = ṁ r_e × (ω × r_e)`
//! (47) cancels `ṁ r_e × (ω × r_e)`:
//!
//! ```text
//! I_o ω̇ + ω × (I_o ω) + m r_cg × a_o = M_o + r_cg × m g_b + ṁ r_e × V_R .   (44)
//! ```
//!
//! So the mass-rate terms that survive are the "thrust" `ṁ V_R` and its
//! moment `ṁ r_e × V_R` only; a store released with `V_R = 0` causes no
//! reaction (the paper says so too). [`accelerations_newton_euler`] solves
//! these two equations by block elimination: with `b₁`, `b₂` the right-hand
//! sides minus the velocity terms, `V̇ = b₁/m + r_cg × ω̇` and
//! `I_cg ω̇ = b₂ − r_cg × b₁`, `I_cg = I_o − m S(r_cg)S(r_cg)ᵀ`.
//!
//! # The compact form (49)
//!
//! The paper stacks (16)/m and (44) into `A ẋ = b`, `ẋ = (u̇, v̇, ẇ, ṗ, q̇,
//! ṙ)`:
//!
//! ```text
//! A = [ 1      0      0      0    z_cg  −y_cg ]
//!     [ 0      1      0   −z_cg    0     x_cg ]
//!     [ 0      0      1    y_cg −x_cg    0    ]
//!     [ 0   −m z_cg  m y_cg  Ixx  −Ixy  −Ixz  ]
//!     [ m z_cg  0   −m x_cg −Ixy   Iyy  −Iyz  ]
//!     [ −m y_cg m x_cg  0   −Ixz  −Iyz   Izz  ]
//!
//! b₁ = −q w + r v + (q² + r²) x_cg − p q y_cg − r p z_cg + F_x/m + ṁ V_Rx/m
//! b₂ = −r u + p w − p q x_cg + (r² + p²) y_cg − q r z_cg + F_y/m + ṁ V_Ry/m
//! b₃ = −p v + q u − r p x_cg − q r y_cg + (p² + q²) z_cg + F_z/m + ṁ V_Rz/m
//! b₄ = Ixz p q + (Iyy − Izz) q r − Ixy r p + Iyz (q² − r²)
//!      + m (q u − p v) y_cg + m (r u − p w) z_cg + M_x + ṁ (y_e V_Rz − z_e V_Ry)
//! b₅ = Ixy q r + (Izz − Ixx) r p + Ixz (r² − p²) − Iyz p q
//!      + m (p v − q u) x_cg + m (r v − q w) z_cg + M_y + ṁ (z_e V_Rx − x_e V_Rz)
//! b₆ = (Ixx − Iyy) p q − Ixz q r + Iyz r p + Ixy (p² − q²)
//!      + m (p w − r u) x_cg + m (q w − r v) y_cg + M_z + ṁ (x_e V_Ry − y_e V_Rx)
//! ```
//!
//! with `F = F_G + F_A + F_T`, `F_G = m g (−sin θ, cos θ sin φ, cos θ cos φ)`
//! (50) and `M = M_G + M_A + M_T`, `M_G = m g (−z_cg cos θ sin φ + y_cg cos θ
//! cos φ, −z_cg sin θ − x_cg cos θ cos φ, y_cg sin θ + x_cg cos θ sin φ)`
//! (the moment eq. is labelled (51) in the text, (42)/(43) in the OCR's
//! displaced labels). [`accelerations_eq49`] is this, transcribed, solved
//! by Gaussian elimination with partial pivoting.
//!
//! **OCR readings that had to be guessed** (glyphs lost or displaced; each
//! settled by dimensions and by agreement with the independent derivation,
//! test `eq49_agrees_with_newton_euler_at_1000_random_states`):
//! 1. The inertias carry a lost accent (`I  xx`, `I  xy`): read as the
//!    components of `I_o`, the whole on-board inertia about `o`.
//! 2. `V er x` is read as `V_R,x` (the relative ejection velocity).
//! 3. The ejection vector is preceded by `+m ⎢ ˙ ⎥`: read as `+ ṁ [·]`, with
//!    `1/m` inside the top three entries (`1 V m er x` = `V_Rx / m`).
//! 4. Squares: `(q + r )xcg` with a stray `2 2` is `(q² + r²) x_cg`; in
//!    `b₆` the `2` after `(p² − q )` belongs to `q²`.
//! 5. The displaced subscripts `cg cg` belong to `y_cg`, `z_cg` in `b₄`,
//!    `x_cg`, `z_cg` in `b₅` and row 3 of `A`; `I  I xz yy … − I zz` is
//!    `Ixz p q + (Iyy − Izz) q r`; the trailing `zz xx xz` of `b₅` are
//!    `(Izz − Ixx) r p + Ixz (r² − p²)`.
//! 6. The sign in front of `q r Ixz` in `b₆` is not in the OCR at all: read
//!    as `−` (physics; `+` fails the comparison).
//!
//! With these readings the printed (49)–(51) agree with the derivation
//! above term by term: **no sign or term of (49) is wrong**, so there is no
//! `_as_printed` variant of it.
//!
//! # Discrete ejection, eq. (52)
//!
//! A store of mass `μ = −Δm > 0` at `r_e` leaves in an instant; attitude
//! and position do not change, finite forces give no impulse. Let the jump
//! be `Δx = (ΔV, Δω)`. If `V_R` is the store's velocity relative to the
//! airframe **after** separation (what an ejector imparts),
//! `v_s = V⁺ + ω⁺ × r_e + V_R`. Conservation of linear momentum, and of
//! angular momentum about the point where `o` is:
//!
//! ```text
//! m V + ω × c                 = m⁺ V⁺ + ω⁺ × c⁺ + μ v_s
//! c × V + I_o ω               = c⁺ × V⁺ + I_o⁺ ω⁺ + μ r_e × v_s
//! ```
//!
//! with `m⁺ = m − μ`, `c⁺ = c − μ r_e`, `I_o⁺ = I_o − μ S(r_e)S(r_e)ᵀ`
//! ([`mass_after`]). Substituting `v_s`, the store's share recombines with
//! the airframe's into the **pre-ejection** properties, and the result is
//! exact and linear:
//!
//! ```text
//! m (ΔV + Δω × r_cg)       = Δm V_R
//! m r_cg × ΔV + I_o Δω     = Δm r_e × V_R           (52)
//! ```
//!
//! which is the paper's eq. (52), `Δx = m₀ A₅₂⁻¹ [V_R; r_e × V_R]` with `m₀ =
//! Δm < 0` and `A₅₂` the (49) matrix with rows 1–3 multiplied by `m`,
//! built from the mass properties **before** the ejection (airframe + the
//! store). The jump does not depend on the state. If instead `V_R` is
//! relative to the motion **before** separation (`v_s = V + ω × r_e + V_R`),
//! the same algebra gives the same equations with the **after** properties
//! ([`impulse_pre_motion_relative`]); integrating (49) through an ever
//! shorter burst gives a third answer (the rocket equation, `ΔV = V_R
//! ln(m⁺/m)` in pure translation) between the two. All three agree to first
//! order in `μ/m`; in the paper's case (`μ/m = 3.75 %`) the post-ejection
//! form is larger than (52) by 5 % (`Δu`, `Δq`, `Δr`) to 14 % (`Δw`, `Δp`),
//! with the burst limit in between (test `paper_store_case_numbers`).
//!
//! # Shifted CG, eqs. (63)–(64)
//!
//! `V′ = V + ω × r_cg` (64) is the velocity of the airframe point at the CG
//! (in the paper's matrix form, `V′ = V + S(r_cg) ω`); its body-frame rate
//! is `V̇′ = V̇ + ω̇ × r_cg + ω × ṙ_cg` with `m ṙ_cg = ṁ (r_e − r_cg)` (46).
//! Substituting into (16), and eliminating `m a_o` from (44) with (16),
//! gives, exactly, with `I_cg = I_o − m S(r_cg)S(r_cg)ᵀ` (parallel axes)
//!
//! ```text
//! m (V̇′ + ω × V′)        = F + m g_b + ṁ [V_R + ω × (r_e − r_cg)]
//! I_cg ω̇ + ω × (I_cg ω)  = M_o − r_cg × F + ṁ (r_e − r_cg) × V_R
//! ```
//!
//! ([`accelerations_shifted_cg`]; `F`, `M_o` the non-gravitational loads:
//! the gravity moment cancels about the CG; `m r_cg × (ω̇ × r_cg) = m
//! S(r_cg)S(r_cg)ᵀ ω̇` turns `I_o` into `I_cg`, and the identity
//! `ω × (m S(r_cg)S(r_cg)ᵀ ω) = m r_cg × (ω × (ω × r_cg))` removes the
//! remaining cross term). With `ṁ = 0` this is (63) with the standard
//! rotational equations about the CG. The paper says the rotational
//! equations need "no modification apart from" the parallel-axis inertia:
//! that omits the transfer `− r_cg × F` of the force (aerodynamic,
//! propulsive) to the new moment point, and (63) itself holds only after
//! the ejection (`ṁ = 0`). [`accelerations_shifted_cg_as_printed`] keeps
//! that reading.
//!
//! # Appendix C and the store case
//!
//! [`APPENDIX_C_AIRCRAFT`] holds the printed data; [`paper_store_case`]
//! builds the pre- and post-ejection mass properties of §3.3 (reading: the
//! "loaded mass" and inertias include both stores, `o` is the loaded CG, the
//! stores are point masses with no inertia of their own, at `x = 0`).

use super::algebra::{
    add, cross, dot, inverse3, mat_add, mat_mul, mat_scale, mat_sub, mat_vec, scale, solve_linear,
    sub, transpose,
};
pub use super::algebra::{Mat3, Vec3};
use super::rigid_body::{dcm_body_from_inertial, euler_rates, RigidBody};

/// Mass properties of everything on board, about the body-axis origin `o`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassProperties {
    /// Mass `m` (kg).
    pub m: f64,
    /// CG position `r_cg = (x_cg, y_cg, z_cg)` from `o`, body axes (m).
    pub cg: Vec3,
    /// Inertia about `o` in body axes,
    /// `[[Ixx, −Ixy, −Ixz], [−Ixy, Iyy, −Iyz], [−Ixz, −Iyz, Izz]]` (kg m²).
    pub inertia_o: Mat3,
}

impl MassProperties {
    /// The Appendix A rigid body of this mass with the inertia about `o`
    /// (moments as they are; products `∫xy dm`, the tensor's off-diagonal
    /// negated): the body when `o` is its mass centre.
    pub fn rigid_body_about_o(&self) -> RigidBody {
        RigidBody::from_inertia_matrix(self.m, &self.inertia_o)
    }

    /// The mass properties about `o` of a set of point masses `(mᵢ, rᵢ)`:
    /// `m = Σ mᵢ`, `m r_cg = Σ mᵢ rᵢ`, `I_o = Σ mᵢ S(rᵢ)S(rᵢ)ᵀ`.
    pub fn from_point_masses(points: &[(f64, Vec3)]) -> Self {
        let mut m = 0.0;
        let mut c = [0.0; 3];
        let mut i = [[0.0; 3]; 3];
        for &(mi, ri) in points {
            m += mi;
            c = add(c, scale(ri, mi));
            i = mat_add(&i, &point_inertia(mi, ri));
        }
        Self {
            m,
            cg: scale(c, 1.0 / m),
            inertia_o: i,
        }
    }

    /// The first moment of mass about `o`, `c = m r_cg`.
    pub fn first_moment(&self) -> Vec3 {
        scale(self.cg, self.m)
    }

    /// The inertia about the CG by the parallel-axis theorem,
    /// `I_cg = I_o − m S(r_cg)S(r_cg)ᵀ`.
    pub fn inertia_cg(&self) -> Mat3 {
        mat_sub(&self.inertia_o, &point_inertia(self.m, self.cg))
    }
}

/// An ejection port: the position `r_e` of the ejected mass and its
/// velocity `V_R` relative to the airframe, both in body axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Port {
    /// `r_e = (x_e, y_e, z_e)` from `o` (m).
    pub r_e: Vec3,
    /// `V_R = (V_Rx, V_Ry, V_Rz)` (m/s).
    pub v_rel: Vec3,
}

/// The paper's `S(r)` of eq. (48),
/// `[[0, z, −y], [−z, 0, x], [y, −x, 0]]`, so that `S(r) a = a × r`.
pub fn s_matrix(r: Vec3) -> Mat3 {
    [[0.0, r[2], -r[1]], [-r[2], 0.0, r[0]], [r[1], -r[0], 0.0]]
}

/// The inertia about `o` of a point mass `m` at `r`:
/// `m S(r)S(r)ᵀ = m (|r|² 1 − r rᵀ)`.
pub fn point_inertia(m: f64, r: Vec3) -> Mat3 {
    let s = s_matrix(r);
    let sst = mat_mul(&s, &transpose(&s));
    mat_scale(&sst, m)
}

/// Eqs. (45)–(47): `(ṁ, ṙ_cg, İ_o)` for mass leaving at `port.r_e` at the
/// rate `mdot ≤ 0`: `ṙ_cg = (ṁ/m)(r_e − r_cg)`, `İ_o = ṁ S(r_e)S(r_e)ᵀ`.
pub fn mass_property_rates(mp: &MassProperties, port: &Port, mdot: f64) -> (f64, Vec3, Mat3) {
    let rcg_dot = scale(sub(port.r_e, mp.cg), mdot / mp.m);
    (mdot, rcg_dot, point_inertia(mdot, port.r_e))
}

/// The mass properties after a point mass `−delta_m > 0` has left at
/// `port.r_e` (the exact integral of (45)–(47)): `m⁺ = m + Δm`,
/// `m⁺ r_cg⁺ = m r_cg + Δm r_e`, `I_o⁺ = I_o + Δm S(r_e)S(r_e)ᵀ`.
pub fn mass_after(mp: &MassProperties, port: &Port, delta_m: f64) -> MassProperties {
    let m = mp.m + delta_m;
    let c = add(mp.first_moment(), scale(port.r_e, delta_m));
    MassProperties {
        m,
        cg: scale(c, 1.0 / m),
        inertia_o: mat_add(&mp.inertia_o, &point_inertia(delta_m, port.r_e)),
    }
}

/// Gravity in body axes per unit mass, `g_b = C (0, 0, g) = g (−sin θ,
/// cos θ sin φ, cos θ cos φ)`.
pub fn gravity_body(state: &[f64; 12], g: f64) -> Vec3 {
    let (sf, cf) = state[3].sin_cos();
    let (st, ct) = state[4].sin_cos();
    [-g * st, g * ct * sf, g * ct * cf]
}

/// Eq. (50), gravity part: `F_G = (−m g sin θ, m g cos θ sin φ, m g cos θ
/// cos φ)`.
pub fn gravity_force_eq50(mp: &MassProperties, state: &[f64; 12], g: f64) -> Vec3 {
    let (sf, cf) = state[3].sin_cos();
    let (st, ct) = state[4].sin_cos();
    let mg = mp.m * g;
    [-mg * st, mg * ct * sf, mg * ct * cf]
}

/// Eq. (51) (OCR labels (42)/(43)), gravity part: the moment of the weight
/// about `o`,
/// `M_G = m g (−z_cg cos θ sin φ + y_cg cos θ cos φ, −z_cg sin θ − x_cg cos θ
/// cos φ, y_cg sin θ + x_cg cos θ sin φ)`.
pub fn gravity_moment_eq51(mp: &MassProperties, state: &[f64; 12], g: f64) -> Vec3 {
    let (sf, cf) = state[3].sin_cos();
    let (st, ct) = state[4].sin_cos();
    let mg = mp.m * g;
    let [x, y, z] = mp.cg;
    [
        -z * mg * ct * sf + y * mg * ct * cf,
        -z * mg * st - x * mg * ct * cf,
        y * mg * st + x * mg * ct * sf,
    ]
}

/// The loads on the body besides its inertia: the mass flow `mdot` (ṁ ≤ 0
/// while mass leaves) out of `port`, the non-gravitational force and moment
/// about `o` in body axes (`F_A + F_T`, `M_A + M_T`), and the magnitude `g`
/// of gravity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Loads {
    /// Where the mass flow leaves and how fast (its loads vanish with ṁ).
    pub port: Port,
    /// ṁ (kg/s).
    pub mdot: f64,
    /// Non-gravitational force, body axes.
    pub force: Vec3,
    /// Non-gravitational moment about `o`, body axes.
    pub moment_o: Vec3,
    /// Gravity's magnitude.
    pub g: f64,
}

impl Loads {
    /// Gravity alone: no mass flow (so no port: one at `o`, at rest), no
    /// other force or moment.
    pub const fn gravity_only(g: f64) -> Self {
        let port = Port {
            r_e: [0.0; 3],
            v_rel: [0.0; 3],
        };
        Self::new(port, 0.0, [0.0; 3], [0.0; 3], g)
    }

    /// The loads from their parts.
    pub const fn new(port: Port, mdot: f64, force: Vec3, moment_o: Vec3, g: f64) -> Self {
        Self {
            port,
            mdot,
            force,
            moment_o,
            g,
        }
    }
}

/// The paper's eq. (49) transcribed by hand (see the module docs for the
/// matrix, the right-hand side and the OCR readings that were guessed).
///
/// `loads.force` and `loads.moment_o` (about `o`) are the
/// non-gravitational loads in body axes (`F_A + F_T`, `M_A + M_T`); gravity
/// is added by (50) and (51) with `loads.g` its magnitude. Returns `(u̇, v̇, ẇ, ṗ, q̇, ṙ)`.
pub fn accelerations_eq49(mp: &MassProperties, state: &[f64; 12], loads: &Loads) -> [f64; 6] {
    let (m, mdot) = (mp.m, loads.mdot);
    let [x, y, z] = mp.cg;
    let i = &mp.inertia_o;
    let (ixx, iyy, izz) = (i[0][0], i[1][1], i[2][2]);
    // products of inertia, entering I_o with minus signs
    let (ixy, ixz, iyz) = (-i[0][1], -i[0][2], -i[1][2]);
    let [u, v, w] = [state[6], state[7], state[8]];
    let [p, q, r] = [state[9], state[10], state[11]];
    let [xe, ye, ze] = loads.port.r_e;
    let [vrx, vry, vrz] = loads.port.v_rel;
    let fg = gravity_force_eq50(mp, state, loads.g);
    let mg = gravity_moment_eq51(mp, state, loads.g);
    let f = add(loads.force, fg);
    let mo = add(loads.moment_o, mg);

    let a = [
        [1.0, 0.0, 0.0, 0.0, z, -y],
        [0.0, 1.0, 0.0, -z, 0.0, x],
        [0.0, 0.0, 1.0, y, -x, 0.0],
        [0.0, -m * z, m * y, ixx, -ixy, -ixz],
        [m * z, 0.0, -m * x, -ixy, iyy, -iyz],
        [-m * y, m * x, 0.0, -ixz, -iyz, izz],
    ];
    let b = [
        -q * w + r * v + (q * q + r * r) * x - p * q * y - r * p * z + f[0] / m + mdot * vrx / m,
        -r * u + p * w - p * q * x + (r * r + p * p) * y - q * r * z + f[1] / m + mdot * vry / m,
        -p * v + q * u - r * p * x - q * r * y + (p * p + q * q) * z + f[2] / m + mdot * vrz / m,
        ixz * p * q + (iyy - izz) * q * r - ixy * r * p
            + iyz * (q * q - r * r)
            + m * (q * u - p * v) * y
            + m * (r * u - p * w) * z
            + mo[0]
            + mdot * (ye * vrz - ze * vry),
        ixy * q * r + (izz - ixx) * r * p + ixz * (r * r - p * p) - iyz * p * q
            + m * (p * v - q * u) * x
            + m * (r * v - q * w) * z
            + mo[1]
            + mdot * (ze * vrx - xe * vrz),
        (ixx - iyy) * p * q - ixz * q * r
            + iyz * r * p
            + ixy * (p * p - q * q)
            + m * (p * w - r * u) * x
            + m * (q * w - r * v) * y
            + mo[2]
            + mdot * (xe * vry - ye * vrx),
    ];
    solve_linear(a, b)
}

/// The independent derivation: linear and angular momentum balance of the
/// variable-mass body about `o` (module docs),
///
/// ```text
/// m (a_o + ω̇ × r_cg + ω × (ω × r_cg))  = F + m g_b + ṁ V_R
/// I_o ω̇ + ω × (I_o ω) + m r_cg × a_o    = M_o + r_cg × m g_b + ṁ r_e × V_R
/// ```
///
/// with `a_o = V̇ + ω × V`, solved by block elimination through the central
/// inertia (no 6×6 solve). Same arguments and result as
/// [`accelerations_eq49`].
pub fn accelerations_newton_euler(
    mp: &MassProperties,
    state: &[f64; 12],
    loads: &Loads,
) -> [f64; 6] {
    let (m, port) = (mp.m, &loads.port);
    let rc = mp.cg;
    let (vel, om) = velocity_and_rate(state);
    let weight = scale(gravity_body(state, loads.g), m);
    let wxv = cross(om, vel);
    // m (V̇ + ω̇ × r_cg) = b1
    let b1 = sub(
        add(add(loads.force, weight), scale(port.v_rel, loads.mdot)),
        scale(add(wxv, cross(om, cross(om, rc))), m),
    );
    // m r_cg × V̇ + I_o ω̇ = b2
    let b2 = sub(
        add(
            add(loads.moment_o, cross(rc, weight)),
            scale(cross(port.r_e, port.v_rel), loads.mdot),
        ),
        add(
            cross(om, mat_vec(&mp.inertia_o, om)),
            scale(cross(rc, wxv), m),
        ),
    );
    // V̇ = b1/m + r_cg × ω̇ ⇒ (I_o − m S Sᵀ) ω̇ = b2 − r_cg × b1
    let wdot = mat_vec(&inverse3(&mp.inertia_cg()), sub(b2, cross(rc, b1)));
    let vdot = add(scale(b1, 1.0 / m), cross(rc, wdot));
    stack(vdot, wdot)
}

/// The body-axis velocity `V = (u, v, w)` of `o` and the rate
/// `ω = (p, q, r)` of a 12-state.
pub fn velocity_and_rate(state: &[f64; 12]) -> (Vec3, Vec3) {
    (
        [state[6], state[7], state[8]],
        [state[9], state[10], state[11]],
    )
}

/// `(u̇, v̇, ẇ, ṗ, q̇, ṙ)` from `V̇` and `ω̇`.
pub fn stack(vdot: Vec3, wdot: Vec3) -> [f64; 6] {
    [vdot[0], vdot[1], vdot[2], wdot[0], wdot[1], wdot[2]]
}

/// The full 12-state derivative `[ẋ, ẏ, ż, φ̇, θ̇, ψ̇, u̇, v̇, ẇ, ṗ, q̇, ṙ]`:
/// Earth velocity of `o` `Cᵀ V`, the 3-2-1 Euler-angle rates and the
/// accelerations of [`accelerations_newton_euler`].
pub fn state_derivative(mp: &MassProperties, state: &[f64; 12], loads: &Loads) -> [f64; 12] {
    let c = dcm(state);
    let (vel, om) = velocity_and_rate(state);
    let xd = mat_vec(&transpose(&c), vel);
    let er = euler_rates(state[3], state[4], om);
    let a = accelerations_newton_euler(mp, state, loads);
    [
        xd[0], xd[1], xd[2], er[0], er[1], er[2], a[0], a[1], a[2], a[3], a[4], a[5],
    ]
}

/// Linear momentum and angular momentum about the Earth origin of the
/// on-board mass, both in Earth (NED) axes:
/// `P = Cᵀ m (V + ω × r_cg)`,
/// `h_O = r_o × P + Cᵀ (m r_cg × V + I_o ω)`.
pub fn momenta(mp: &MassProperties, state: &[f64; 12]) -> (Vec3, Vec3) {
    let ct = transpose(&dcm(state));
    let ro = [state[0], state[1], state[2]];
    let (vel, om) = velocity_and_rate(state);
    let p_b = scale(add(vel, cross(om, mp.cg)), mp.m);
    let h_o = add(scale(cross(mp.cg, vel), mp.m), mat_vec(&mp.inertia_o, om));
    let p = mat_vec(&ct, p_b);
    (p, add(cross(ro, p), mat_vec(&ct, h_o)))
}

/// Earth position and Earth-axes inertial velocity of mass leaving the port
/// at this state: `r_o + Cᵀ r_e`, `Cᵀ (V + ω × r_e + V_R)`.
pub fn ejection_point_and_velocity(state: &[f64; 12], port: &Port) -> (Vec3, Vec3) {
    let ct = transpose(&dcm(state));
    let ro = [state[0], state[1], state[2]];
    let (vel, om) = velocity_and_rate(state);
    let pos = add(ro, mat_vec(&ct, port.r_e));
    let v = mat_vec(&ct, add(add(vel, cross(om, port.r_e)), port.v_rel));
    (pos, v)
}

/// Linear momentum and angular momentum about the Earth origin (Earth axes)
/// of a point mass `mass` leaving the port at this state with `V_R`
/// relative to the airframe: `(mass v_e, mass r_p × v_e)`. Without gravity
/// both stay constant while it coasts.
pub fn ejected_momenta(state: &[f64; 12], port: &Port, mass: f64) -> (Vec3, Vec3) {
    let (pos, v) = ejection_point_and_velocity(state, port);
    (scale(v, mass), scale(cross(pos, v), mass))
}

/// The 6×6 matrix of eq. (52): (49)'s matrix with rows 1–3 multiplied by
/// `m`, i.e. the spatial inertia about `o`,
/// `[[m 1, −m [r_cg×]], [m [r_cg×], I_o]]`.
pub fn matrix_eq52(mp: &MassProperties) -> [[f64; 6]; 6] {
    let m = mp.m;
    let [x, y, z] = mp.cg;
    let i = &mp.inertia_o;
    [
        [m, 0.0, 0.0, 0.0, m * z, -m * y],
        [0.0, m, 0.0, -m * z, 0.0, m * x],
        [0.0, 0.0, m, m * y, -m * x, 0.0],
        [0.0, -m * z, m * y, i[0][0], i[0][1], i[0][2]],
        [m * z, 0.0, -m * x, i[1][0], i[1][1], i[1][2]],
        [-m * y, m * x, 0.0, i[2][0], i[2][1], i[2][2]],
    ]
}

/// Eq. (52): the jump `Δ(u, v, w, p, q, r) = m₀ A₅₂⁻¹ [V_R; r_e × V_R]` at a
/// discrete ejection of mass `−delta_m > 0` (`m₀ = Δm < 0`).
///
/// `mp_before` are the mass properties **before** the ejection (airframe
/// plus the store); with them (52) is exact when `V_R` is the store's
/// velocity relative to the airframe after separation (module docs). The
/// jump does not depend on the state; `_state` is accepted so the call
/// matches the continuous functions.
pub fn impulse_eq52(
    mp_before: &MassProperties,
    _state: &[f64; 12],
    port: &Port,
    delta_m: f64,
) -> [f64; 6] {
    let rv = cross(port.r_e, port.v_rel);
    let b = [
        delta_m * port.v_rel[0],
        delta_m * port.v_rel[1],
        delta_m * port.v_rel[2],
        delta_m * rv[0],
        delta_m * rv[1],
        delta_m * rv[2],
    ];
    solve_linear(matrix_eq52(mp_before), b)
}

/// The jump when `V_R` is relative to the airframe's motion **before**
/// separation (`v_s = V + ω × r_e + V_R`): the same equations as (52) with
/// the mass properties after the ejection.
pub fn impulse_pre_motion_relative(
    mp_before: &MassProperties,
    port: &Port,
    delta_m: f64,
) -> [f64; 6] {
    impulse_eq52(
        &mass_after(mp_before, port, delta_m),
        &[0.0; 12],
        port,
        delta_m,
    )
}

/// A discrete ejection: the post-ejection mass properties ([`mass_after`])
/// and the state with the jump of [`impulse_eq52`] added to `u … r`.
pub fn apply_discrete_ejection(
    mp_before: &MassProperties,
    state: &[f64; 12],
    port: &Port,
    delta_m: f64,
) -> (MassProperties, [f64; 12]) {
    let d = impulse_eq52(mp_before, state, port, delta_m);
    let mut s = *state;
    for (x, dx) in s[6..].iter_mut().zip(d) {
        *x += dx;
    }
    (mass_after(mp_before, port, delta_m), s)
}

/// Eq. (64): the velocity, in body axes, of the airframe point at the CG,
/// `V′ = V + ω × r_cg`, i.e. `(u′, v′, w′) = (u, v, w) + S(r_cg) (p, q, r)`.
pub fn shifted_cg_velocity(state: &[f64; 12], cg: Vec3) -> Vec3 {
    let (vel, om) = velocity_and_rate(state);
    add(vel, mat_vec(&s_matrix(cg), om))
}

/// Angle of attack and sideslip `(α, β)` of a body-axis velocity,
/// `α = atan2(w, u)`, `β = asin(v / |V|)`. With [`shifted_cg_velocity`] this
/// gives the paper's `α′, β′` (the aerodynamic tables use `α, β` of `o`).
pub fn aero_angles(vel: Vec3) -> (f64, f64) {
    let speed = dot(vel, vel).sqrt();
    (vel[2].atan2(vel[0]), (vel[1] / speed).asin())
}

/// The state of the shifted-CG formulation: Earth position of the airframe
/// point at the CG (`r_o + Cᵀ r_cg`), the same Euler angles and rates, and
/// `V′` of eq. (64) in place of `V`.
pub fn shifted_cg_state(state: &[f64; 12], cg: Vec3) -> [f64; 12] {
    let ct = transpose(&dcm(state));
    let pos = add([state[0], state[1], state[2]], mat_vec(&ct, cg));
    let v = shifted_cg_velocity(state, cg);
    let mut s = *state;
    s[..3].copy_from_slice(&pos);
    s[6..9].copy_from_slice(&v);
    s
}

/// The shifted-CG equations, physically complete (module docs):
///
/// ```text
/// m (V̇′ + ω × V′)        = F + m g_b + ṁ [V_R + ω × (r_e − r_cg)]
/// I_cg ω̇ + ω × (I_cg ω)  = M_o − r_cg × F + ṁ (r_e − r_cg) × V_R
/// ```
///
/// `state_cg` is a [`shifted_cg_state`] (only `φ, θ`, `V′` and `ω` are
/// used); `force`, `moment_o` the non-gravitational loads, the moment about
/// `o`. Returns `(u̇′, v̇′, ẇ′, ṗ, q̇, ṙ)`. With `mdot = 0` the force
/// equation is the paper's (63).
pub fn accelerations_shifted_cg(
    mp: &MassProperties,
    state_cg: &[f64; 12],
    loads: &Loads,
) -> [f64; 6] {
    let (m, rc, port) = (mp.m, mp.cg, &loads.port);
    let (vc, om) = velocity_and_rate(state_cg);
    let arm = sub(port.r_e, rc);
    let thrust = scale(add(port.v_rel, cross(om, arm)), loads.mdot);
    let f_t = add(
        add(loads.force, scale(gravity_body(state_cg, loads.g), m)),
        thrust,
    );
    let vdot = sub(scale(f_t, 1.0 / m), cross(om, vc));
    let i_cg = mp.inertia_cg();
    let m_cg = add(
        sub(loads.moment_o, cross(rc, loads.force)),
        scale(cross(arm, port.v_rel), loads.mdot),
    );
    let wdot = mat_vec(&inverse3(&i_cg), sub(m_cg, cross(om, mat_vec(&i_cg, om))));
    stack(vdot, wdot)
}

/// §3.4 as the paper states it: eq. (63) `V̇′ = −ω × V′ + F/m` (gravity
/// included in `F`) and the standard rotational equations with the
/// parallel-axis inertia `I_cg` but the moment `moment_o` unchanged (no
/// transfer to the CG, no gravity moment) and no ejection terms. Agrees
/// with [`accelerations_shifted_cg`] only when `ṁ = 0` and `r_cg × F = 0`.
pub fn accelerations_shifted_cg_as_printed(
    mp: &MassProperties,
    state_cg: &[f64; 12],
    force: Vec3,
    moment_o: Vec3,
    g: f64,
) -> [f64; 6] {
    let (vc, om) = velocity_and_rate(state_cg);
    let f_t = add(force, scale(gravity_body(state_cg, g), mp.m));
    let vdot = sub(scale(f_t, 1.0 / mp.m), cross(om, vc));
    let i_cg = mp.inertia_cg();
    let wdot = mat_vec(
        &inverse3(&i_cg),
        sub(moment_o, cross(om, mat_vec(&i_cg, om))),
    );
    stack(vdot, wdot)
}

/// The aircraft of the paper's Appendix C ("Aircraft model", "Geometric
/// model"); the paper does not name the type.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AircraftData {
    /// "Loaded mass" (kg).
    pub loaded_mass: f64,
    /// Length (m).
    pub length: f64,
    /// Wingspan `b` (m).
    pub wingspan: f64,
    /// Wing area `S` (m²).
    pub wing_area: f64,
    /// "Mean chord" `c̄` as printed (m); see [`APPENDIX_C_AIRCRAFT`].
    pub mean_chord: f64,
    /// Roll-axis inertia (kg m²).
    pub ixx: f64,
    /// Pitch-axis inertia (kg m²).
    pub iyy: f64,
    /// Yaw-axis inertia (kg m²).
    pub izz: f64,
}

/// Appendix C as printed: loaded mass 24000 kg, length 17.20 m, wingspan
/// 11.80 m, wing area 39.90 m², mean chord 4.4 m, `Ixx = 3.512e4`, `Iyy =
/// 2.643e5`, `Izz = 2.911e5` kg m². No product of inertia is given (taken
/// as zero).
///
/// Doubt about the chord: the geometric mean chord is `S/b = 3.381 m`; a
/// straight-tapered wing of this `S` and `b` has a mean aerodynamic chord of
/// 4.4 m only with a taper ratio of about 0.025 (an almost pointed delta,
/// `MAC = (4/3) S/b` at zero taper = 4.51 m). The printed 4.4 m is kept;
/// it may be the MAC of a delta-like planform or a misprint (e.g. 3.4).
pub const APPENDIX_C_AIRCRAFT: AircraftData = AircraftData {
    loaded_mass: 24000.0,
    length: 17.20,
    wingspan: 11.80,
    wing_area: 39.90,
    mean_chord: 4.4,
    ixx: 3.512e4,
    iyy: 2.643e5,
    izz: 2.911e5,
};

/// Mass of each of the two wing stores of §3.3 (kg).
pub const STORE_MASS: f64 = 900.0;
/// Lateral distance of each store from the plane of symmetry (m).
pub const STORE_SPAN_POSITION: f64 = 1.76;
/// Distance of the stores below the nominal CG (m, body `+z`).
pub const STORE_DROP: f64 = 0.45;
/// The port store's relative ejection velocity: 100 m/s forward, 10 m/s
/// down (body axes).
pub const STORE_EJECTION_VELOCITY: Vec3 = [100.0, 0.0, 10.0];

/// The paper's §3.3 store case.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StoreCase {
    /// Before the ejection: the loaded aircraft with both stores.
    pub before: MassProperties,
    /// After the port store has gone.
    pub after: MassProperties,
    /// The port (left, `y < 0`) store's position and relative velocity.
    pub port: Port,
    /// `Δm = −900 kg`.
    pub delta_m: f64,
}

/// The §3.3 case built on [`APPENDIX_C_AIRCRAFT`]. Reading and assumptions:
/// - `o` is the pre-ejection ("nominal") CG in the plane of symmetry, so
///   `r_cg = 0` before; the Appendix C loaded mass and inertias are those of
///   the aircraft *with* both stores, about `o`, with zero products;
/// - the stores are point masses (no inertia of their own) at
///   `(0, ±1.76, +0.45)` m: the paper gives no `x` position, `x = 0` is
///   assumed;
/// - "port" is the left wing, `y = −1.76 m`; it is fired with `V_R = (100,
///   0, 10)` m/s.
///
/// After the ejection `m = 23100 kg`, `r_cg = 900 (0, 1.76, −0.45)/23100`
/// and `I_o` loses `900 S(r_e)S(r_e)ᵀ`.
pub fn paper_store_case() -> StoreCase {
    let a = APPENDIX_C_AIRCRAFT;
    let before = MassProperties {
        m: a.loaded_mass,
        cg: [0.0; 3],
        inertia_o: [[a.ixx, 0.0, 0.0], [0.0, a.iyy, 0.0], [0.0, 0.0, a.izz]],
    };
    let port = Port {
        r_e: [0.0, -STORE_SPAN_POSITION, STORE_DROP],
        v_rel: STORE_EJECTION_VELOCITY,
    };
    let delta_m = -STORE_MASS;
    StoreCase {
        before,
        after: mass_after(&before, &port, delta_m),
        port,
        delta_m,
    }
}

fn dcm(state: &[f64; 12]) -> Mat3 {
    dcm_body_from_inertial(state[3], state[4], state[5])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::algebra::norm;
    use crate::reference::rigid_body;
    use crate::reference::{rk4_step, TestRng};
    use kanegen_compare::{nan_max, Worst};

    /// A physical (positive-definite, triangle-inequality) set of mass
    /// properties about `o`: a cloud of seven point masses, CG off `o`.
    fn random_mass_properties(rng: &mut TestRng) -> MassProperties {
        let pts: Vec<(f64, Vec3)> = (0..7)
            .map(|_| (rng.uniform(0.5, 3.0), rng.vec3(-1.5, 1.5)))
            .collect();
        MassProperties::from_point_masses(&pts)
    }

    fn random_state(rng: &mut TestRng) -> [f64; 12] {
        let pos = rng.vec3(-100.0, 100.0);
        let att = [
            rng.uniform(-3.1, 3.1),
            rng.uniform(-1.3, 1.3),
            rng.uniform(-3.1, 3.1),
        ];
        let vel = rng.vec3(-30.0, 30.0);
        let om = rng.vec3(-2.0, 2.0);
        [
            pos[0], pos[1], pos[2], att[0], att[1], att[2], vel[0], vel[1], vel[2], om[0], om[1],
            om[2],
        ]
    }

    fn random_port(rng: &mut TestRng) -> Port {
        Port {
            r_e: rng.vec3(-2.0, 2.0),
            v_rel: rng.vec3(-20.0, 20.0),
        }
    }

    /// Random mass properties, state and port, drawn in that order.
    fn random_body(rng: &mut TestRng) -> (MassProperties, [f64; 12], Port) {
        let mp = random_mass_properties(rng);
        let s = random_state(rng);
        (mp, s, random_port(rng))
    }

    /// Runs `each` `n` times with a generator seeded `seed`.
    fn for_draws(seed: u64, n: usize, mut each: impl FnMut(&mut TestRng)) {
        let mut rng = TestRng::new(seed);
        for _ in 0..n {
            each(&mut rng);
        }
    }

    /// The worst (NaN-propagating) of `each` over `n` draws from `rng`.
    fn worst_over(rng: &mut TestRng, n: usize, mut each: impl FnMut(&mut TestRng) -> f64) -> f64 {
        (0..n).fold(0.0, |worst, _| nan_max(worst, each(rng)))
    }

    /// Prints `worst` after `label` and asserts it is below `tol`.
    fn assert_worst(label: &str, worst: f64, tol: f64) {
        println!("{label} {worst:.2e}");
        assert!(worst < tol, "{worst:e}");
    }

    /// A mass flow (ṁ in [−5, 0]) and a force and moment (±50 each).
    fn random_flow_and_loads(rng: &mut TestRng) -> (f64, Vec3, Vec3) {
        let mdot = rng.uniform(-5.0, 0.0);
        let f = rng.vec3(-50.0, 50.0);
        let mo = rng.vec3(-50.0, 50.0);
        (mdot, f, mo)
    }

    /// max |aᵢ − bᵢ| / (1 + max |bᵢ|), NaN-propagating (different lengths:
    /// NaN).
    fn max_rel_diff(a: &[f64], b: &[f64]) -> f64 {
        let scale = 1.0 + b.iter().fold(0.0_f64, |s, x| nan_max(s, x.abs()));
        let mut worst = Worst::new();
        for (x, y) in a.iter().zip(b) {
            worst.record((x - y).abs() / scale);
        }
        if a.len() != b.len() {
            worst.record(f64::NAN);
        }
        worst.value()
    }

    /// `S(r) a = a × r` (eq. 48), and the inertia of a point cloud from
    /// [`MassProperties::from_point_masses`] reproduces the angular momentum
    /// `Σ mᵢ rᵢ × (ω × rᵢ) = I_o ω` and `I_cg` the one about the centroid.
    #[test]
    fn s_matrix_and_point_mass_inertia() {
        let mut rng = TestRng::new(2);
        let pts: Vec<(f64, Vec3)> = (0..6)
            .map(|_| (rng.uniform(0.5, 2.0), rng.vec3(-1.0, 1.0)))
            .collect();
        let mp = MassProperties::from_point_masses(&pts);
        for _ in 0..20 {
            let (r, a) = (rng.vec3(-2.0, 2.0), rng.vec3(-2.0, 2.0));
            let sa = mat_vec(&s_matrix(r), a);
            let axr = cross(a, r);
            assert!(norm(sub(sa, axr)) < 1e-14);
            let w = rng.vec3(-2.0, 2.0);
            let mut h_o = [0.0; 3];
            let mut h_c = [0.0; 3];
            for &(m, p) in &pts {
                h_o = add(h_o, scale(cross(p, cross(w, p)), m));
                let d = sub(p, mp.cg);
                h_c = add(h_c, scale(cross(d, cross(w, d)), m));
            }
            assert!(norm(sub(h_o, mat_vec(&mp.inertia_o, w))) < 1e-12);
            assert!(norm(sub(h_c, mat_vec(&mp.inertia_cg(), w))) < 1e-12);
        }
        // products of inertia enter with minus signs: I_o[0][1] = −Σ m x y
        let ixy: f64 = pts.iter().map(|(m, p)| m * p[0] * p[1]).sum();
        assert!((mp.inertia_o[0][1] + ixy).abs() < 1e-12 && ixy.abs() > 1e-3);
    }

    /// Eqs. (45)–(47) integrated by RK4 at constant `ṁ` reproduce
    /// [`mass_after`], which is the point cloud without the ejected mass.
    #[test]
    fn mass_rates_integrate_to_mass_after() {
        for_draws(4, 20, |rng| {
            let mut pts: Vec<(f64, Vec3)> = (0..5)
                .map(|_| (rng.uniform(0.5, 3.0), rng.vec3(-1.5, 1.5)))
                .collect();
            let port = random_port(rng);
            let store = rng.uniform(0.2, 2.0);
            pts.push((store, port.r_e));
            let before = MassProperties::from_point_masses(&pts);
            pts.pop();
            let airframe = MassProperties::from_point_masses(&pts);
            let after = mass_after(&before, &port, -store);
            assert!((after.m - airframe.m).abs() < 1e-13);
            assert!(norm(sub(after.cg, airframe.cg)) < 1e-12);
            assert!(max_rel_diff(&after.inertia_o.concat(), &airframe.inertia_o.concat()) < 1e-12);

            // integrate (m, r_cg, I_o) over a burn of 1 s at ṁ = −store
            let mdot = -store;
            let f = |x: &[f64; 13]| -> [f64; 13] {
                let (md, rd, id) = mass_property_rates(&read_mass_properties(x), &port, mdot);
                let mut d = [0.0; 13];
                write_mass_properties(md, rd, &id, &mut d);
                d
            };
            let mut x = [0.0; 13];
            write_mass_properties(before.m, before.cg, &before.inertia_o, &mut x);
            for _ in 0..200 {
                x = rk4_step(f, &x, 1.0 / 200.0);
            }
            let integ = read_mass_properties(&x);
            assert!((integ.m - after.m).abs() < 1e-12);
            assert!(
                norm(sub(integ.cg, after.cg)) < 1e-9,
                "{integ:?} vs {after:?}"
            );
            assert!(max_rel_diff(&integ.inertia_o.concat(), &after.inertia_o.concat()) < 1e-12);
        });
    }

    /// Eqs. (50)–(51): the gravity force is `C (0, 0, m g)` and its moment
    /// about `o` is `r_cg × F_G`.
    #[test]
    fn gravity_terms_are_the_weight_at_the_cg() {
        for_draws(6, 100, |rng| {
            let mp = random_mass_properties(rng);
            let s = random_state(rng);
            let g = 9.80665;
            let fg = gravity_force_eq50(&mp, &s, g);
            let expect = mat_vec(&dcm(&s), [0.0, 0.0, mp.m * g]);
            assert!(norm(sub(fg, expect)) < 1e-12 * mp.m * g);
            assert!(
                norm(sub(gravity_moment_eq51(&mp, &s, g), cross(mp.cg, fg))) < 1e-12 * mp.m * g
            );
        });
    }

    /// Deliverable 3: the transcribed compact form (49) and the independent
    /// momentum balance agree at 1000 random states (random mass
    /// properties with the CG off `o`, ports, `ṁ`, loads and gravity).
    #[test]
    fn eq49_agrees_with_newton_euler_at_1000_random_states() {
        let mut rng = TestRng::new(49);
        let random = worst_over(&mut rng, 1000, |rng| {
            let (mp, s, port) = random_body(rng);
            let (mdot, f, mo) = random_flow_and_loads(rng);
            let g = rng.uniform(0.0, 10.0);
            let loads = Loads::new(port, mdot, f, mo, g);
            let a49 = accelerations_eq49(&mp, &s, &loads);
            let ane = accelerations_newton_euler(&mp, &s, &loads);
            max_rel_diff(&a49, &ane)
        });
        // the aircraft-scale store case as well
        let case = paper_store_case();
        let store = worst_over(&mut rng, 100, |rng| {
            let mut s = random_state(rng);
            s[6] += 200.0;
            let f = rng.vec3(-3e5, 3e5);
            let mo = rng.vec3(-3e5, 3e5);
            let loads = Loads::new(case.port, -900.0, f, mo, 9.80665);
            let diff = |mp: &MassProperties| {
                let a49 = accelerations_eq49(mp, &s, &loads);
                let ane = accelerations_newton_euler(mp, &s, &loads);
                max_rel_diff(&a49, &ane)
            };
            nan_max(diff(&case.before), diff(&case.after))
        });
        assert_worst(
            "eq. (49) vs Newton–Euler: max relative difference",
            nan_max(random, store),
            1e-13,
        );
    }

    /// Deliverable 5: with `r_cg = 0` and `ṁ = 0` both forms are the
    /// Appendix A rigid body ([`rigid_body::body_accelerations`], CG at `o`,
    /// gravity added to the force, products with its sign convention).
    #[test]
    fn reduces_to_appendix_a_rigid_body() {
        let worst = worst_over(&mut TestRng::new(5), 500, |rng| {
            let (mut mp, s, port) = random_body(rng);
            mp.inertia_o = mp.inertia_cg();
            mp.cg = [0.0; 3];
            let f = rng.vec3(-50.0, 50.0);
            let mo = rng.vec3(-50.0, 50.0);
            let g = 9.81;
            let body = mp.rigid_body_about_o();
            let weight = rigid_body::gravity_body(s[3], s[4], mp.m * g);
            let (vd, wd) = rigid_body::body_accelerations(
                &body,
                [s[6], s[7], s[8]],
                [s[9], s[10], s[11]],
                add(f, weight),
                mo,
            );
            let expect = stack(vd, wd);
            let a49 = accelerations_eq49(&mp, &s, &Loads::new(port, 0.0, f, mo, g));
            let ane = accelerations_newton_euler(&mp, &s, &Loads::new(port, 0.0, f, mo, g));
            nan_max(max_rel_diff(&a49, &expect), max_rel_diff(&ane, &expect))
        });
        assert_worst("r_cg = 0, ṁ = 0 vs Appendix A rigid body:", worst, 1e-14);
    }

    /// Mass leaving with `V_R = 0` causes no reaction: the accelerations do
    /// not depend on `ṁ` (the paper's remark after eq. 51).
    #[test]
    fn release_without_relative_velocity_has_no_reaction() {
        for_draws(8, 100, |rng| {
            let mp = random_mass_properties(rng);
            let s = random_state(rng);
            let port = Port {
                v_rel: [0.0; 3],
                ..random_port(rng)
            };
            let (f, mo) = (rng.vec3(-5.0, 5.0), rng.vec3(-5.0, 5.0));
            let a0 = accelerations_newton_euler(&mp, &s, &Loads::new(port, 0.0, f, mo, 9.81));
            for a in [
                accelerations_newton_euler(&mp, &s, &Loads::new(port, -7.0, f, mo, 9.81)),
                accelerations_eq49(&mp, &s, &Loads::new(port, -7.0, f, mo, 9.81)),
            ] {
                assert!(max_rel_diff(&a, &a0) < 1e-12);
            }
        });
    }

    /// Under gravity alone (CG off `o`, products of inertia, no ejection) the
    /// CG has inertial acceleration `(0, 0, g)` and the body turns
    /// torque-free about its CG: `I_cg ω̇ + ω × I_cg ω = 0`.
    #[test]
    fn gravity_alone_accelerates_the_cg_at_g_without_torque() {
        let g = 9.80665;
        for_draws(10, 200, |rng| {
            let (mp, s, port) = random_body(rng);
            let loads = Loads {
                port,
                ..Loads::gravity_only(g)
            };
            let a = accelerations_eq49(&mp, &s, &loads);
            let (vel, om) = velocity_and_rate(&s);
            let (vd, wd) = ([a[0], a[1], a[2]], [a[3], a[4], a[5]]);
            let a_o = add(vd, cross(om, vel));
            let a_cg = add(add(a_o, cross(wd, mp.cg)), cross(om, cross(om, mp.cg)));
            let a_i = mat_vec(&transpose(&dcm(&s)), a_cg);
            assert!(norm(sub(a_i, [0.0, 0.0, g])) < 1e-10, "{a_i:?}");
            let ic = mp.inertia_cg();
            let res = add(mat_vec(&ic, wd), cross(om, mat_vec(&ic, om)));
            assert!(
                norm(res) < 1e-10 * (1.0 + norm(mat_vec(&ic, om))),
                "{res:?}"
            );
        });
    }

    /// Without loads or ejection the kinetic energy
    /// `½ m |V|² + m V · (ω × r_cg) + ½ ωᵀ I_o ω` is conserved along a
    /// tumbling RK4 trajectory of (49).
    #[test]
    fn kinetic_energy_is_conserved_without_loads() {
        let mut rng = TestRng::new(12);
        let mp = random_mass_properties(&mut rng);
        let port = random_port(&mut rng);
        let energy = |s: &[f64; 12]| {
            let (vel, om) = velocity_and_rate(s);
            0.5 * mp.m * dot(vel, vel)
                + mp.m * dot(vel, cross(om, mp.cg))
                + 0.5 * dot(om, mat_vec(&mp.inertia_o, om))
        };
        let loads = Loads {
            port,
            ..Loads::gravity_only(0.0)
        };
        let f = |s: &[f64; 12]| -> [f64; 12] {
            let mut d = state_derivative(&mp, s, &loads);
            let a = accelerations_eq49(&mp, s, &loads);
            d[6..].copy_from_slice(&a);
            d
        };
        let mut s = [0.0, 0.0, 0.0, 0.1, 0.2, 0.3, 3.0, -1.0, 0.5, 0.8, -0.6, 0.7];
        let e0 = energy(&s);
        let mut worst: f64 = 0.0;
        for _ in 0..3000 {
            s = rk4_step(f, &s, 1e-3);
            worst = nan_max(worst, (energy(&s) - e0).abs() / e0);
        }
        assert!(worst < 1e-10, "{worst:e}");
    }

    // ---- conservation through ejections -------------------------------

    /// Augmented state for a continuous ejection: the 12 states, m, r_cg,
    /// I_o (9) and the ejected stream's momentum and angular momentum about
    /// the Earth origin (Earth axes).
    const NA: usize = 12 + 1 + 3 + 9 + 3 + 3;

    /// Writes `m, r_cg, I_o` (by rows) into the 13 values of `x`.
    fn write_mass_properties(m: f64, cg: Vec3, inertia_o: &Mat3, x: &mut [f64]) {
        x[0] = m;
        x[1..4].copy_from_slice(&cg);
        x[4..13].copy_from_slice(&inertia_o.concat());
    }

    /// The mass properties in the 13 values of `x` (as
    /// [`write_mass_properties`]).
    fn read_mass_properties(x: &[f64]) -> MassProperties {
        MassProperties {
            m: x[0],
            cg: [x[1], x[2], x[3]],
            inertia_o: [
                [x[4], x[5], x[6]],
                [x[7], x[8], x[9]],
                [x[10], x[11], x[12]],
            ],
        }
    }

    fn pack(mp: &MassProperties, s: &[f64; 12], pe: Vec3, he: Vec3) -> [f64; NA] {
        let mut x = [0.0; NA];
        x[..12].copy_from_slice(s);
        write_mass_properties(mp.m, mp.cg, &mp.inertia_o, &mut x[12..25]);
        x[25..28].copy_from_slice(&pe);
        x[28..31].copy_from_slice(&he);
        x
    }

    fn unpack(x: &[f64; NA]) -> (MassProperties, [f64; 12], Vec3, Vec3) {
        let mp = read_mass_properties(&x[12..25]);
        let s: [f64; 12] = std::array::from_fn(|i| x[i]);
        (mp, s, [x[25], x[26], x[27]], [x[28], x[29], x[30]])
    }

    /// Free flight (no loads, no gravity) while mass leaves at `mdot`; the
    /// ejected mass coasts in straight lines, so its momenta are just the
    /// accumulated fluxes `∫ −ṁ v_e` and `∫ −ṁ r_p × v_e`.
    fn ejecting_rhs(x: &[f64; NA], port: &Port, mdot: f64, use_eq49: bool) -> [f64; NA] {
        let (mp, s, _, _) = unpack(x);
        let mut sd = state_derivative(&mp, &s, &Loads::new(*port, mdot, [0.0; 3], [0.0; 3], 0.0));
        if use_eq49 {
            let a = accelerations_eq49(&mp, &s, &Loads::new(*port, mdot, [0.0; 3], [0.0; 3], 0.0));
            sd[6..].copy_from_slice(&a);
        }
        let (md, rd, id) = mass_property_rates(&mp, port, mdot);
        let (pos, ve) = ejection_point_and_velocity(&s, port);
        let mut d = [0.0; NA];
        d[..12].copy_from_slice(&sd);
        write_mass_properties(md, rd, &id, &mut d[12..25]);
        d[25..28].copy_from_slice(&scale(ve, -mdot));
        d[28..31].copy_from_slice(&scale(cross(pos, ve), -mdot));
        d
    }

    fn total_momenta(x: &[f64; NA]) -> (Vec3, Vec3) {
        let (mp, s, pe, he) = unpack(x);
        let (p, h) = momenta(&mp, &s);
        (add(p, pe), add(h, he))
    }

    /// Deliverable 6(b): through a continuous ejection (2 s burn taking 30 %
    /// of the mass, then 1 s coast), total linear momentum and angular
    /// momentum about the Earth origin of airframe + ejected mass are
    /// conserved, integrating (49) and the Newton–Euler form.
    #[test]
    fn continuous_ejection_conserves_total_momenta() {
        let mut rng = TestRng::new(61);
        let mp0 = random_mass_properties(&mut rng);
        let port = Port {
            r_e: [-0.8, 1.1, 0.4],
            v_rel: [-6.0, 2.0, 3.0],
        };
        let s0 = [
            5.0, -3.0, 2.0, 0.2, -0.1, 0.4, 4.0, 1.0, -0.5, 0.4, -0.3, 0.35,
        ];
        let mdot = -0.15 * mp0.m;
        let dt = 1e-3;
        for use_eq49 in [false, true] {
            let mut x = pack(&mp0, &s0, [0.0; 3], [0.0; 3]);
            let (p0, h0) = total_momenta(&x);
            let (pb0, hb0) = momenta(&mp0, &s0);
            let (mut dp, mut dh): (f64, f64) = (0.0, 0.0);
            let mut max_theta: f64 = 0.0;
            for k in 0..3000 {
                let md = if k < 2000 { mdot } else { 0.0 };
                x = rk4_step(|y| ejecting_rhs(y, &port, md, use_eq49), &x, dt);
                let (p, h) = total_momenta(&x);
                dp = nan_max(dp, norm(sub(p, p0)));
                dh = nan_max(dh, norm(sub(h, h0)));
                max_theta = nan_max(max_theta, x[4].abs());
            }
            let (mp, s, pe, he) = unpack(&x);
            let (pb, hb) = momenta(&mp, &s);
            // the motion and the exchange are non-trivial...
            assert!((mp.m - 0.7 * mp0.m).abs() < 1e-9 && max_theta < 1.3);
            assert!(norm(sub(pb, pb0)) > 0.1 * norm(pb0) && norm(pe) > 0.1 * norm(p0));
            assert!(norm(sub(hb, hb0)) > 0.1 * norm(hb0) && norm(he) > 0.1 * norm(h0));
            // ...and the totals are conserved
            let (rp, rh) = (dp / norm(p0), dh / norm(h0));
            println!(
                "continuous ejection (eq49 = {use_eq49}): |ΔP|/|P| {rp:.2e}, |Δh|/|h| {rh:.2e}"
            );
            assert!(rp < 1e-11 && rh < 1e-11, "{rp:e} {rh:e}");
        }
    }

    /// Deliverable 6(a): a discrete ejection by eq. (52) with the
    /// pre-ejection properties, then free flight; airframe + store
    /// (coasting with `V⁺ + ω⁺ × r_e + V_R` from the port) conserve both
    /// momenta at the jump and afterwards.
    #[test]
    fn discrete_ejection_conserves_total_momenta() {
        let mut rng = TestRng::new(62);
        let (mut at_jump, mut after): (f64, f64) = (0.0, 0.0);
        for _ in 0..5 {
            let mp = random_mass_properties(&mut rng);
            let port = Port {
                r_e: rng.vec3(-1.5, 1.5),
                v_rel: rng.vec3(-5.0, 5.0),
            };
            let delta_m = -0.15 * mp.m;
            let mut s = random_state(&mut rng);
            s[4] = rng.uniform(-0.5, 0.5);
            for w in &mut s[9..] {
                *w *= 0.3;
            }
            let (p0, h0) = momenta(&mp, &s);
            let (mp1, s1) = apply_discrete_ejection(&mp, &s, &port, delta_m);
            let (ps, hs) = ejected_momenta(&s1, &port, -delta_m);
            let (p1, h1) = momenta(&mp1, &s1);
            let ep = norm(sub(add(p1, ps), p0)) / norm(p0);
            let eh = norm(sub(add(h1, hs), h0)) / norm(h0);
            assert!(ep < 1e-13 && eh < 1e-13, "jump: {ep:e} {eh:e}");
            at_jump = nan_max(nan_max(at_jump, ep), eh);
            // the jump is substantial
            assert!(norm(sub(p1, p0)) > 0.05 * norm(p0));
            // then coast 2 s
            let coasting = Loads {
                port,
                ..Loads::gravity_only(0.0)
            };
            let mut x = s1;
            let mut worst: f64 = 0.0;
            let mut max_theta: f64 = 0.0;
            for _ in 0..2000 {
                x = rk4_step(|y| state_derivative(&mp1, y, &coasting), &x, 1e-3);
                let (p, h) = momenta(&mp1, &x);
                max_theta = nan_max(max_theta, x[4].abs());
                worst = nan_max(worst, norm(sub(add(p, ps), p0)) / norm(p0));
                worst = nan_max(worst, norm(sub(add(h, hs), h0)) / norm(h0));
            }
            assert!(max_theta < 1.4, "θ = {max_theta}");
            assert!(worst < 1e-11, "coast: {worst:e}");
            after = nan_max(after, worst);
        }
        println!("discrete ejection: relative momentum error at the jump {at_jump:.2e}, coasting {after:.2e}");
    }

    /// Deliverable 4: eq. (52) is exact momentum conservation when built
    /// with the properties **before** the ejection and `V_R` is relative to
    /// the motion after; with the properties **after** it is exact when
    /// `V_R` is relative to the motion before; and the two differ at first
    /// order in `μ/m`, so the choice matters.
    #[test]
    fn eq52_matrix_uses_pre_ejection_properties() {
        let mut gap: f64 = 0.0;
        for_draws(52, 200, |rng| {
            let mp = random_mass_properties(rng);
            let port = random_port(rng);
            let s = random_state(rng);
            let delta_m = -rng.uniform(0.02, 0.4) * mp.m;
            let after = mass_after(&mp, &port, delta_m);
            let (p0, h0) = momenta(&mp, &s);

            // the jump `j` conserves the total momenta, `V_R` relative to
            // the motion after the jump or (`relative_to_after` false) before
            let conserves = |j: [f64; 6], relative_to_after: bool| {
                let mut sj = s;
                for (x, d) in sj[6..].iter_mut().zip(j) {
                    *x += d;
                }
                let (pj, hj) = momenta(&after, &sj);
                let ejected_from = if relative_to_after { &sj } else { &s };
                let (pe, he) = ejected_momenta(ejected_from, &port, -delta_m);
                assert!(norm(sub(add(pj, pe), p0)) < 1e-12 * norm(p0));
                assert!(norm(sub(add(hj, he), h0)) < 1e-12 * norm(h0));
            };
            let ja = impulse_eq52(&mp, &s, &port, delta_m);
            conserves(ja, true);
            let jb = impulse_pre_motion_relative(&mp, &port, delta_m);
            conserves(jb, false);

            // the jump does not depend on the state
            let other = impulse_eq52(&mp, &random_state(rng), &port, delta_m);
            assert_eq!(ja, other);

            // the paper's form Δx = m₀ A₅₂⁻¹ [V_R; r_e × V_R] literally: A₅₂ Δx
            let a52 = matrix_eq52(&mp);
            let rv = cross(port.r_e, port.v_rel);
            let rhs = stack(port.v_rel, rv);
            for (i, row) in a52.iter().enumerate() {
                let lhs: f64 = row.iter().zip(ja).map(|(a, d)| a * d).sum();
                assert!((lhs - delta_m * rhs[i]).abs() < 1e-10 * (1.0 + (delta_m * rhs[i]).abs()));
            }
            gap = nan_max(gap, max_rel_diff(&ja, &jb) / (-delta_m / mp.m));
        });
        // A and B differ by O(μ/m) relative to the jump
        assert!(gap > 0.1, "{gap}");
    }

    /// Integrates the Newton–Euler form through a burst of duration `tau`
    /// ejecting `μ` from rest (no loads); returns the velocity change.
    fn burst(mp: &MassProperties, port: &Port, mu: f64, tau: f64) -> [f64; 6] {
        let mut x = pack(mp, &[0.0; 12], [0.0; 3], [0.0; 3]);
        let n = 400;
        for _ in 0..n {
            x = rk4_step(
                |y| ejecting_rhs(y, port, -mu / tau, false),
                &x,
                tau / n as f64,
            );
        }
        std::array::from_fn(|i| x[6 + i])
    }

    /// A continuous burst shrunk to an instant (integrating (49)) gives the
    /// rocket equation `ΔV = V_R ln(m⁺/m)` in pure translation, between
    /// (52) with pre- and with post-ejection properties; in general it
    /// agrees with both to first order in `μ/m` (differences scale as
    /// `(μ/m)²`).
    #[test]
    fn short_burst_limit_lies_between_the_two_jump_forms() {
        // pure translation: port and CG at o
        let mp = MassProperties {
            m: 10.0,
            cg: [0.0; 3],
            inertia_o: [[2.0, 0.1, 0.0], [0.1, 3.0, 0.0], [0.0, 0.0, 4.0]],
        };
        let port = Port {
            r_e: [0.0; 3],
            v_rel: [30.0, -10.0, 5.0],
        };
        let mu = 2.0;
        let b = burst(&mp, &port, mu, 1e-6);
        let a = impulse_eq52(&mp, &[0.0; 12], &port, -mu);
        let c = impulse_pre_motion_relative(&mp, &port, -mu);
        for k in 0..3 {
            let rocket = port.v_rel[k] * (1.0 - mu / mp.m).ln();
            assert!((b[k] - rocket).abs() < 1e-9 * port.v_rel[k].abs(), "{b:?}");
            let (lo, hi) = (a[k].min(c[k]), a[k].max(c[k]));
            assert!(lo < b[k] && b[k] < hi);
        }
        // general geometry: second-order differences
        let mut rng = TestRng::new(53);
        let mp = random_mass_properties(&mut rng);
        let port = random_port(&mut rng);
        let diffs: Vec<(f64, f64)> = [1e-2, 1e-3]
            .iter()
            .map(|eps| {
                let mu = eps * mp.m;
                let b = burst(&mp, &port, mu, 1e-7);
                let a = impulse_eq52(&mp, &[0.0; 12], &port, -mu);
                let c = impulse_pre_motion_relative(&mp, &port, -mu);
                let size = a.iter().fold(0.0_f64, |s, x| s.max(x.abs()));
                let d = |x: &[f64; 6]| {
                    x.iter()
                        .zip(&b)
                        .fold(0.0_f64, |s, (p, q)| nan_max(s, (p - q).abs()))
                        / size
                };
                (d(&a), d(&c))
            })
            .collect();
        println!(
            "burst vs (52) pre / post, μ/m = 1e-2: {:?}, 1e-3: {:?}",
            diffs[0], diffs[1]
        );
        for k in 0..2 {
            let (d1, d2) = if k == 0 {
                (diffs[0].0, diffs[1].0)
            } else {
                (diffs[0].1, diffs[1].1)
            };
            // relative difference O(μ/m): shrinks ~10× when μ/m does
            assert!(d1 < 0.1 && (7.0..13.0).contains(&(d1 / d2)), "{diffs:?}");
        }
    }

    // ---- §3.4 shifted CG -------------------------------------------------

    /// Eq. (64) is `V + ω × r_cg`, and it is the Earth-axes rate of the
    /// Earth position of the CG point (`shifted_cg_state`) along the motion
    /// (finite differences, no ejection).
    #[test]
    fn shifted_cg_velocity_is_the_velocity_of_the_cg_point() {
        for_draws(64, 50, |rng| {
            let mp = random_mass_properties(rng);
            let port = random_port(rng);
            let s = random_state(rng);
            let v1 = shifted_cg_velocity(&s, mp.cg);
            let om = [s[9], s[10], s[11]];
            let [x, y, z] = mp.cg;
            let [p, q, r] = om;
            let printed = [
                s[6] + z * q - y * r,
                s[7] - z * p + x * r,
                s[8] + y * p - x * q,
            ];
            assert!(norm(sub(v1, printed)) < 1e-13 * (1.0 + norm(v1)));
            assert!(norm(sub(v1, add([s[6], s[7], s[8]], cross(om, mp.cg)))) < 1e-12);
            let loads = Loads {
                port,
                ..Loads::gravity_only(9.8)
            };
            let f = |y: &[f64; 12]| state_derivative(&mp, y, &loads);
            let h = 1e-4;
            let (sp, sm) = (rk4_step(f, &s, h), rk4_step(f, &s, -h));
            let (cp, cm) = (shifted_cg_state(&sp, mp.cg), shifted_cg_state(&sm, mp.cg));
            let rate: Vec3 = std::array::from_fn(|k| (cp[k] - cm[k]) / (2.0 * h));
            let expect = mat_vec(&transpose(&dcm(&s)), v1);
            assert!(
                norm(sub(rate, expect)) < 1e-6 * (1.0 + norm(expect)),
                "{rate:?} {expect:?}"
            );
        });
    }

    /// Deliverable 7: on the same motion the shifted-CG equations give the
    /// Newton–Euler accelerations transported to the CG point,
    /// `V̇′ = V̇ + ω̇ × r_cg + ω × ṙ_cg`, the same `ω̇` (random states,
    /// `ṁ ≠ 0`, loads, gravity). The printed reading agrees when `ṁ = 0` and
    /// the non-gravitational force is zero, and otherwise misses exactly the
    /// moment transfer `−r_cg × F`.
    #[test]
    fn shifted_cg_equations_match_transported_newton_euler() {
        let worst = worst_over(&mut TestRng::new(63), 500, |rng| {
            let (mp, s, port) = random_body(rng);
            let (mdot, f, mo) = random_flow_and_loads(rng);
            let g = 9.81;
            let a = accelerations_newton_euler(&mp, &s, &Loads::new(port, mdot, f, mo, g));
            let om = [s[9], s[10], s[11]];
            let wd = [a[3], a[4], a[5]];
            let (_, rcg_dot, _) = mass_property_rates(&mp, &port, mdot);
            let vd_cg = add(
                add([a[0], a[1], a[2]], cross(wd, mp.cg)),
                cross(om, rcg_dot),
            );
            let expect = stack(vd_cg, wd);
            let sc = shifted_cg_state(&s, mp.cg);
            let got = accelerations_shifted_cg(&mp, &sc, &Loads::new(port, mdot, f, mo, g));
            let transported = max_rel_diff(&got, &expect);

            // the printed reading: right with ṁ = 0 and no force
            let a0 = accelerations_newton_euler(&mp, &s, &Loads::new(port, 0.0, [0.0; 3], mo, g));
            let wd0 = [a0[3], a0[4], a0[5]];
            let vd0 = add([a0[0], a0[1], a0[2]], cross(wd0, mp.cg));
            let printed = accelerations_shifted_cg_as_printed(&mp, &sc, [0.0; 3], mo, g);
            let e0 = stack(vd0, wd0);
            let printed_reading = max_rel_diff(&printed, &e0);
            // ...and with a force it misses I_cg⁻¹ (r_cg × F) in ω̇
            let full = accelerations_shifted_cg(&mp, &sc, &Loads::new(port, 0.0, f, mo, g));
            let printed = accelerations_shifted_cg_as_printed(&mp, &sc, f, mo, g);
            let miss = mat_vec(&inverse3(&mp.inertia_cg()), cross(mp.cg, f));
            for k in 0..3 {
                assert!((printed[k] - full[k]).abs() < 1e-12 * (1.0 + full[k].abs()));
                let d = printed[3 + k] - full[3 + k];
                assert!((d - miss[k]).abs() < 1e-10 * (1.0 + miss[k].abs()));
            }
            nan_max(transported, printed_reading)
        });
        assert_worst("shifted-CG vs transported Newton–Euler:", worst, 1e-13);
    }

    /// The two formulations integrated side by side through a continuous
    /// ejection (mass properties from (45)–(47)) stay on the same motion:
    /// `V′` of the shifted one equals (64) applied to the `o` one.
    #[test]
    fn shifted_cg_trajectory_follows_the_o_trajectory() {
        let mut rng = TestRng::new(65);
        let mp0 = random_mass_properties(&mut rng);
        let port = random_port(&mut rng);
        let s0 = [
            0.0, 0.0, 0.0, 0.1, 0.2, -0.3, 5.0, -1.0, 2.0, 0.3, 0.5, -0.2,
        ];
        let (f, mo, g, mdot) = ([3.0, -2.0, 1.0], [1.0, 0.5, -0.7], 9.81, -0.1 * mp0.m);
        // [o-state (12), V′ (3), ω (3) of the shifted form, m, r_cg, I_o]
        const N: usize = 12 + 6 + 13;
        let rhs = |x: &[f64; N]| -> [f64; N] {
            let mp = read_mass_properties(&x[18..]);
            let s: [f64; 12] = std::array::from_fn(|i| x[i]);
            let mut sc = s;
            sc[6..12].copy_from_slice(&x[12..18]);
            let mut d = [0.0; N];
            let loads = Loads::new(port, mdot, f, mo, g);
            d[..12].copy_from_slice(&state_derivative(&mp, &s, &loads));
            d[12..18].copy_from_slice(&accelerations_shifted_cg(&mp, &sc, &loads));
            let (md, rd, id) = mass_property_rates(&mp, &port, mdot);
            write_mass_properties(md, rd, &id, &mut d[18..]);
            d
        };
        let mut x = [0.0; N];
        x[..12].copy_from_slice(&s0);
        x[12..15].copy_from_slice(&shifted_cg_velocity(&s0, mp0.cg));
        x[15..18].copy_from_slice(&s0[9..]);
        write_mass_properties(mp0.m, mp0.cg, &mp0.inertia_o, &mut x[18..]);
        for _ in 0..2000 {
            x = rk4_step(rhs, &x, 1e-3);
        }
        let s: [f64; 12] = std::array::from_fn(|i| x[i]);
        let vc = shifted_cg_velocity(&s, [x[19], x[20], x[21]]);
        let e = norm(sub(vc, [x[12], x[13], x[14]]))
            + norm(sub([x[15], x[16], x[17]], [s[9], s[10], s[11]]));
        assert!(e < 1e-9, "{e:e}");
        assert!(norm(sub([x[19], x[20], x[21]], mp0.cg)) > 0.01);
    }

    // ---- Appendix C and the store case ---------------------------------

    /// The store case: mass properties after the port store leaves, and the
    /// jump of eq. (52) checked against hand arithmetic (`r_cg = 0` before,
    /// so `ΔV = Δm V_R / m`, `Δω = Δm I_o⁻¹ (r_e × V_R)`).
    #[test]
    fn paper_store_case_numbers() {
        let case = paper_store_case();
        let a = APPENDIX_C_AIRCRAFT;
        assert_eq!(case.before.m, 24000.0);
        assert_eq!(case.after.m, 23100.0);
        let cg = case.after.cg;
        assert!((cg[0]).abs() < 1e-15);
        assert!((cg[1] - 900.0 * 1.76 / 23100.0).abs() < 1e-15);
        assert!((cg[2] + 900.0 * 0.45 / 23100.0).abs() < 1e-15);
        // the airframe alone by point masses: the same
        let i = case.after.inertia_o;
        assert!((i[0][0] - (a.ixx - 900.0 * (1.76_f64.powi(2) + 0.45_f64.powi(2)))).abs() < 1e-9);
        assert!((i[1][1] - (a.iyy - 900.0 * 0.45_f64.powi(2))).abs() < 1e-9);
        assert!((i[2][2] - (a.izz - 900.0 * 1.76_f64.powi(2))).abs() < 1e-9);
        // Iyz = ∫ y z dm loses 900 · (−1.76)(0.45): I_o[1][2] = −Iyz
        assert!((i[1][2] - (-900.0 * 1.76 * 0.45)).abs() < 1e-9);
        assert!(i[0][1] == 0.0 && i[0][2] == 0.0);

        let s = [
            0.0, 0.0, -3000.0, 0.0, 0.05, 0.0, 197.0, 0.0, 10.0, 0.0, 0.0, 0.0,
        ];
        let j = impulse_eq52(&case.before, &s, &case.port, case.delta_m);
        let rv = cross(case.port.r_e, case.port.v_rel);
        assert_eq!(rv, [-17.6, 45.0, 176.0]);
        let expect = [
            -900.0 * 100.0 / 24000.0,
            0.0,
            -900.0 * 10.0 / 24000.0,
            -900.0 * rv[0] / a.ixx,
            -900.0 * rv[1] / a.iyy,
            -900.0 * rv[2] / a.izz,
        ];
        assert!(max_rel_diff(&j, &expect) < 1e-14, "{j:?}");
        let jb = impulse_pre_motion_relative(&case.before, &case.port, case.delta_m);
        let deg = 180.0 / std::f64::consts::PI;
        println!(
            "store case jump (52), pre-ejection matrix: Δu {:.4} Δv {:.4} Δw {:.4} m/s, \
             Δp {:.3} Δq {:.3} Δr {:.3} deg/s",
            j[0],
            j[1],
            j[2],
            j[3] * deg,
            j[4] * deg,
            j[5] * deg
        );
        println!(
            "post-ejection matrix:                      Δu {:.4} Δv {:.4} Δw {:.4} m/s, \
             Δp {:.3} Δq {:.3} Δr {:.3} deg/s",
            jb[0],
            jb[1],
            jb[2],
            jb[3] * deg,
            jb[4] * deg,
            jb[5] * deg
        );
        // signs: recoil aft, nose left (r < 0), right wing down (p > 0),
        // nose down (q < 0)
        assert!(j[0] < 0.0 && j[3] > 0.0 && j[4] < 0.0 && j[5] < 0.0);
        // the continuous-burst limit of (49) for the same store
        let jc = burst(&case.before, &case.port, STORE_MASS, 1e-6);
        println!(
            "short-burst limit of (49):                 Δu {:.4} Δv {:.4} Δw {:.4} m/s, \
             Δp {:.3} Δq {:.3} Δr {:.3} deg/s",
            jc[0],
            jc[1],
            jc[2],
            jc[3] * deg,
            jc[4] * deg,
            jc[5] * deg
        );
        // pre vs post form, per component (Δv is zero in the pre form)
        for k in [0, 2, 3, 4, 5] {
            let rel = (jb[k] - j[k]) / j[k];
            println!("  component {k}: post/pre − 1 = {rel:+.4}");
            assert!(rel > 0.04 && rel < 0.15);
            // the burst lies between the two forms
            assert!((jc[k] - j[k]) * (jc[k] - jb[k]) < 0.0, "{k}: {jc:?}");
        }

        // α′, β′ after the jump, with the post-ejection CG
        let (_, s1) = apply_discrete_ejection(&case.before, &s, &case.port, case.delta_m);
        let (al, be) = aero_angles([s1[6], s1[7], s1[8]]);
        let (al1, be1) = aero_angles(shifted_cg_velocity(&s1, case.after.cg));
        println!(
            "after the jump: α {:.4}° β {:.4}° at o; α′ {:.4}° β′ {:.4}° at the CG",
            al * deg,
            be * deg,
            al1 * deg,
            be1 * deg
        );
        assert!((al1 - al).abs() > 1e-6 && (be1 - be).abs() > 1e-6);

        // the chord remark: S/b and the delta-wing MAC
        let mgc = a.wing_area / a.wingspan;
        assert!((mgc - 3.381).abs() < 1e-3);
        assert!(a.mean_chord > mgc && a.mean_chord < 4.0 / 3.0 * mgc);
    }

    /// The §3.4 moment-transfer error of the printed reading, sized for the
    /// store case at a lift equal to the weight: `r_cg × L` (N m) against
    /// the roll inertia.
    #[test]
    fn shifted_cg_moment_transfer_is_not_negligible_in_the_store_case() {
        let case = paper_store_case();
        let lift = [0.0, 0.0, -case.after.m * 9.80665];
        let miss = cross(case.after.cg, lift);
        let roll_acc = miss[0] / case.after.inertia_cg()[0][0];
        println!(
            "r_cg × L = {miss:?} N m, roll acceleration {:.2} deg/s²",
            roll_acc.to_degrees()
        );
        assert!(miss[0].abs() > 1.0e4 && roll_acc.abs().to_degrees() > 10.0);
    }
}
