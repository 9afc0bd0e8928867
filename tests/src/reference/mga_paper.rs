//! The seed-000 paper's printed symmetric MGA equations, transcribed by hand.
//!
//! # Source
//!
//! Chen Tie Biao et al., "Modeling and Control for a Near-space Morphing
//! Glide Aircraft" (seed `000`), the symmetric simplification `Δ1 = Δ3`,
//! `Δ2 = Δ4` of its Kane equations: the equivalent inertias and angular
//! accelerations of eqs. (12)–(13), the symmetric force equations printed
//! (unnumbered) after eq. (14), and the longitudinal reduction (14)–(15).
//! Only an OCR of the paper is available and it is garbled in places: the
//! dotted symbols come out as glyphs such as `&`, `δ`, `太`, `⊗`, `Å`, `Ψ`.
//! Every such reading below is flagged **(guess)** with the reason; the
//! full term-by-term list, with what is illegible and where the printed
//! equations are wrong, is `docs/mga-paper-equations.md`.
//!
//! Nothing here is derived: the functions write out what is printed (as
//! read). The tests then hold the transcription against the independent
//! Newton–Euler reference [`crate::reference::mga`] — where they agree the
//! readings of the glyphs are confirmed, where they disagree the test pins
//! the size of the paper's error.
//!
//! # Notation
//!
//! The paper's `L_1`, `L_2` are the span distances of the left inner and
//! outer segments' mass centres from the wing root point `(H, 0, 0)`
//! (`L_1 = L_in + Δ1`, `L_2 = L_out + Δ1 + Δ2`), equal to the right ones in
//! the symmetric case. The paper pairs `L_1` with the rate of `Δ1` and `L_2`
//! with the rate of `Δ_L`, the *total* left extension, `Δ_L = Δ1 + Δ2` (the
//! paper's text says `Δ_L = Δ1 + Δ3`, inconsistent with its own body
//! numbering; see `docs/paper-notes.md`). So `Δ̇1 = L̇_1`, `Δ̇_L = L̇_2`,
//! `Δ̈1 = L̈_1`, `Δ̈_L = L̈_2`. `m = M_W`, `s = sin η`, `c = cos η`,
//! `M_T = M_F + 4 M_W`. The state array is that of [`crate::reference::mga`]:
//! `[x, y, z, θ, ψ, φ, u, v, w, p, q, r]`, `r` the pitch rate.
//!
//! The printed angular accelerations are not explicit: `q̇` contains `ẇ`
//! and `ṙ` contains `v̇`, which the force equations in turn couple to `q̇`
//! and `ṙ`. [`q_dot`] and [`r_dot`] therefore take `ẇ` and `v̇` as inputs,
//! and [`solve`] solves the printed symmetric equations simultaneously.

use crate::reference::algebra::solve_linear;
use crate::reference::mga::{aero_force_body, Aero, MgaParams, Morphing};

/// The symmetric morphing state in the paper's variables.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SymmetricSpan {
    /// `L_1`: inner segments' span distance.
    pub l1: f64,
    /// `L_2`: outer segments' span distance.
    pub l2: f64,
    /// `Δ̇1` (= `L̇_1`).
    pub d1_dot: f64,
    /// `Δ̇_L` (= `Δ̇1 + Δ̇2` = `L̇_2`).
    pub dl_dot: f64,
    /// `Δ̈1` (= `L̈_1`).
    pub d1_ddot: f64,
    /// `Δ̈_L` (= `Δ̈1 + Δ̈2` = `L̈_2`).
    pub dl_ddot: f64,
}

impl SymmetricSpan {
    /// From the extensions of the left side of `m` (the paper's symmetric
    /// case assumes `Δ3 = Δ1`, `Δ4 = Δ2`; the right side is not read).
    pub fn from_morphing(p: &MgaParams, m: &Morphing) -> Self {
        Self {
            l1: p.l_in + m.delta[0],
            l2: p.l_out + m.delta[0] + m.delta[1],
            d1_dot: m.delta_dot[0],
            dl_dot: m.delta_dot[0] + m.delta_dot[1],
            d1_ddot: m.delta_ddot[0],
            dl_ddot: m.delta_ddot[0] + m.delta_ddot[1],
        }
    }
}

/// Eq. (13): `I_xequ = I_x + 4 cos²η I1 + 4 sin²η I3 + 2 M_W cos²η (L1² + L2²)`.
pub fn i_xequ(p: &MgaParams, sp: &SymmetricSpan) -> f64 {
    let (s, c) = p.eta.sin_cos();
    p.ix + 4.0 * c * c * p.i1
        + 4.0 * s * s * p.i3
        + 2.0 * p.m_w * c * c * (sp.l1 * sp.l1 + sp.l2 * sp.l2)
}

/// Eq. (13): `I_yequ = I_y + 4 I2 + 2 M_W (L1² + L2²) + 4 M_W H² −
/// 4 M_W H sin η (L1 + L2)`.
pub fn i_yequ(p: &MgaParams, sp: &SymmetricSpan) -> f64 {
    let s = p.eta.sin();
    p.iy + 4.0 * p.i2 + 2.0 * p.m_w * (sp.l1 * sp.l1 + sp.l2 * sp.l2) + 4.0 * p.m_w * p.h * p.h
        - 4.0 * p.m_w * p.h * s * (sp.l1 + sp.l2)
}

/// Eq. (13) (printed twice, identically, also under eq. 15):
/// `I_zequ = I_z + 4 sin²η I1 + 4 cos²η I3 + 4 M_W H² + 2 M_W sin²η (L1² +
/// L2²) − 4 M_W H sin η (L1 + L2)`.
pub fn i_zequ(p: &MgaParams, sp: &SymmetricSpan) -> f64 {
    let (s, c) = p.eta.sin_cos();
    p.iz + 4.0 * s * s * p.i1
        + 4.0 * c * c * p.i3
        + 4.0 * p.m_w * p.h * p.h
        + 2.0 * p.m_w * s * s * (sp.l1 * sp.l1 + sp.l2 * sp.l2)
        - 4.0 * p.m_w * p.h * s * (sp.l1 + sp.l2)
}

/// Eq. (12), first line (OCR `δ=`, read as `ṗ`):
///
/// ```text
/// ṗ = { q r (I_y − I_z + 4 cos²η (I2 − I3) + 4 sin²η (I2 − I1)
///            + 2 M_W cos²η (L1² + L2²))
///       − 4 p M_W cos²η (Δ̇1 L1 + Δ̇_L L2) + M_x } / I_xequ
/// ```
///
/// **(guess)** OCR `δ_1^{α_1} L_1 + &_L L_2` read as `Δ̇1 L1 + Δ̇_L L2`: the
/// term `p M_W (…)` is a moment only if `(…)` is length × speed.
pub fn p_dot(p: &MgaParams, state: &[f64; 12], sp: &SymmetricSpan, aero: &Aero) -> f64 {
    let (s, c) = p.eta.sin_cos();
    let [_, _, _, _, _, _, _, _, _, pr, q, r] = *state;
    let ll = sp.l1 * sp.l1 + sp.l2 * sp.l2;
    let num = q
        * r
        * (p.iy - p.iz
            + 4.0 * c * c * (p.i2 - p.i3)
            + 4.0 * s * s * (p.i2 - p.i1)
            + 2.0 * p.m_w * c * c * ll)
        - 4.0 * pr * p.m_w * c * c * (sp.d1_dot * sp.l1 + sp.dl_dot * sp.l2)
        + aero.roll;
    num / i_xequ(p, sp)
}

/// The wing quantities eqs. (12)–(13) share: `sin η`, `cos η`, `M_W`, `H`
/// and `L1² + L2²`.
struct Wing {
    s: f64,
    c: f64,
    mw: f64,
    h: f64,
    ll: f64,
}

impl Wing {
    fn of(p: &MgaParams, sp: &SymmetricSpan) -> Self {
        let (s, c) = p.eta.sin_cos();
        Wing {
            s,
            c,
            mw: p.m_w,
            h: p.h,
            ll: sp.l1 * sp.l1 + sp.l2 * sp.l2,
        }
    }
}

/// Eq. (12), second line (OCR `&=`, read as `q̇`):
///
/// ```text
/// q̇ = { r p [I_z − I_x − 4 cos 2η (I1 − I3) − 2 M_W (L1² + L2²) cos 2η
///             − 4 M_W H sin η (L1 + L2) + 4 M_W H²]
///       − 4 M_W q (L1 Δ̇1 + L2 Δ̇_L) + 4 M_W q H sin η (Δ̇1 + Δ̇_L)
///       − 2 M_W (g sin θ sin ψ cos φ − g cos θ sin φ + ẇ + p v − q u)
///             ((L1 + L2) sin η − 2 H)
///       + M_y } / I_yequ
/// ```
///
/// **(guess)** OCR `L_1 α_1 + L_2 δ_L` and `太_1 + 太_L` read as the rates
/// `Δ̇1`, `Δ̇_L` (dimensions, as in [`p_dot`]). **(guess)** OCR `q&` in the
/// gravity bracket read as `ẇ`: the bracket must be an acceleration (a `q̇`
/// there would be 1/s², not m/s²), and `ẇ + p v − q u` is the `z` component
/// of `O1`'s acceleration.
pub fn q_dot(p: &MgaParams, state: &[f64; 12], sp: &SymmetricSpan, aero: &Aero, w_dot: f64) -> f64 {
    let Wing { s, c, mw, h, ll } = Wing::of(p, sp);
    let [_, _, _, th, ps, ph, u, v, _w, pr, q, r] = *state;
    let g = p.g;
    let cos2 = c * c - s * s;
    let num = r
        * pr
        * (p.iz
            - p.ix
            - 4.0 * cos2 * (p.i1 - p.i3)
            - 2.0 * mw * ll * cos2
            - 4.0 * mw * h * s * (sp.l1 + sp.l2)
            + 4.0 * mw * h * h)
        - 4.0 * mw * q * (sp.l1 * sp.d1_dot + sp.l2 * sp.dl_dot)
        + 4.0 * mw * q * h * s * (sp.d1_dot + sp.dl_dot)
        - 2.0
            * mw
            * (g * th.sin() * ps.sin() * ph.cos() - g * th.cos() * ph.sin() + w_dot + pr * v
                - q * u)
            * ((sp.l1 + sp.l2) * s - 2.0 * h)
        + aero.yaw;
    num / i_yequ(p, sp)
}

/// Eq. (13), first part (OCR `&<`, read as `ṙ`):
///
/// ```text
/// ṙ = { p q (I_x − I_y − 4 I2 + 4 sin²η I3 + 4 cos²η I1
///            − 2 M_W sin²η (L1² + L2²) + 4 M_W H sin η (L1 + L2) − 4 M_W H²)
///       − 4 M_W r sin²η (L1 Δ̇1 + L2 Δ̇_L) + 4 M_W r H sin η (Δ̇1 + Δ̇_L)
///       + 2 M_W (g sin θ sin ψ sin φ + g cos θ cos φ + v̇ + u r − p w)
///             ((L1 + L2) sin η − 2 H)
///       + M_z } / I_zequ
/// ```
///
/// **(guess)** OCR `L_1 太_1 + L_2 ⊗_L` and `太_1 + 太_L` read as the rates
/// `Δ̇1`, `Δ̇_L`. **(guess)** OCR `ψ` in the gravity bracket read as `v̇`
/// (an acceleration is needed; `v̇ + u r − p w` is the `y` component of
/// `O1`'s acceleration).
pub fn r_dot(p: &MgaParams, state: &[f64; 12], sp: &SymmetricSpan, aero: &Aero, v_dot: f64) -> f64 {
    let Wing { s, c, mw, h, ll } = Wing::of(p, sp);
    let [_, _, _, th, ps, ph, u, _v, w, pr, q, r] = *state;
    let g = p.g;
    let num = pr
        * q
        * (p.ix - p.iy - 4.0 * p.i2 + 4.0 * s * s * p.i3 + 4.0 * c * c * p.i1
            - 2.0 * mw * s * s * ll
            + 4.0 * mw * h * s * (sp.l1 + sp.l2)
            - 4.0 * mw * h * h)
        - 4.0 * mw * r * s * s * (sp.l1 * sp.d1_dot + sp.l2 * sp.dl_dot)
        + 4.0 * mw * r * h * s * (sp.d1_dot + sp.dl_dot)
        + 2.0
            * mw
            * (g * th.sin() * ps.sin() * ph.sin() + g * th.cos() * ph.cos() + v_dot + u * r
                - pr * w)
            * ((sp.l1 + sp.l2) * s - 2.0 * h)
        + aero.pitch;
    num / i_zequ(p, sp)
}

/// The symmetric force equations printed (unnumbered) after eq. (14),
/// as residuals (each printed as `0 = …`), for given speed derivatives
/// `acc = (u̇, v̇, ẇ, ṗ, q̇, ṙ)`:
///
/// ```text
/// 0 = −M_T (g sin θ cos ψ + u̇ + q w − r v) − D cos β cos α + L sin α
///     − Y sin β cos α + 2 M_W [2H − sin η (L1 + L2)] (r² + q²)
///     + 2 M_W sin η (Δ̈1 + Δ̈_L)
/// 0 = −M_T (g sin θ sin ψ sin φ + g cos θ cos φ + v̇ − p w + r u)
///     + D cos β sin α + L cos α + Y sin β sin α
///     − 2 M_W [2H − sin η (L1 + L2)] (ṙ + p q) + 4 M_W r sin η (Δ̇1 + Δ̇_L)
/// 0 = −M_T (g sin θ sin ψ cos φ − g cos θ sin φ + ẇ + p v − q u)
///     − D sin β + Y cos β
///     − 2 M_W [2H − sin η (L1 + L2)] (r p − q̇) − 4 M_W q sin η (Δ̇1 + Δ̇_L)
/// ```
///
/// The aerodynamic terms are those of eq. (5) (here via
/// [`aero_force_body`], which resolves `D, L, Y` exactly as printed there).
/// Glyph readings, all **(guess)**: `τα` → `u̇`; `K_1 + Ψ_L` → `Δ̈1 + Δ̈_L`
/// (`2 M_W sin η (…)` must be a force, so `(…)` is an acceleration);
/// `κ ← p w` → `v̇ − p w`; `δ∉ pq` → `ṙ + p q` (as the general eq. (7)'s
/// `4 M_W H (ṙ + p q)`); `δ_1 + δ_L` → `Δ̇1 + Δ̇_L` (`M_W r (…)` a force);
/// `w ∉ v ν − q u` → `ẇ + p v − q u`; `(r p − $` → `(r p − q̇)`, whose
/// closing parenthesis is lost; `§_1 + ℵ_L` → `Δ̇1 + Δ̇_L`.
pub fn force_residuals(
    p: &MgaParams,
    state: &[f64; 12],
    sp: &SymmetricSpan,
    aero: &Aero,
    acc: &[f64; 6],
) -> [f64; 3] {
    let s = p.eta.sin();
    let [_, _, _, th, ps, ph, u, v, w, pr, q, r] = *state;
    let [ud, vd, wd, _pd, qd, rd] = *acc;
    let g = p.g;
    let mt = p.total_mass();
    let fa = aero_force_body(aero, u, v, w);
    let k = 2.0 * p.m_w * (2.0 * p.h - s * (sp.l1 + sp.l2));
    [
        -mt * (g * th.sin() * ps.cos() + ud + q * w - r * v)
            + fa[0]
            + k * (r * r + q * q)
            + 2.0 * p.m_w * s * (sp.d1_ddot + sp.dl_ddot),
        -mt * (g * th.sin() * ps.sin() * ph.sin() + g * th.cos() * ph.cos() + vd - pr * w + r * u)
            + fa[1]
            - k * (rd + pr * q)
            + 4.0 * p.m_w * r * s * (sp.d1_dot + sp.dl_dot),
        -mt * (g * th.sin() * ps.sin() * ph.cos() - g * th.cos() * ph.sin() + wd + pr * v - q * u)
            + fa[2]
            - k * (r * pr - qd)
            - 4.0 * p.m_w * q * s * (sp.d1_dot + sp.dl_dot),
    ]
}

/// The six printed symmetric equations (the three force equations of
/// [`force_residuals`] and `ṗ`, `q̇`, `ṙ` of eqs. (12)–(13)) solved
/// simultaneously for `(u̇, v̇, ẇ, ṗ, q̇, ṙ)`.
///
/// All six are affine in the unknowns, so the residual vector
/// `R(x) = (force residuals, I_xequ (ṗ − p_dot), I_yequ (q̇ − q_dot(ẇ)),
/// I_zequ (ṙ − r_dot(v̇)))` is `R(0) + A x` with column `j` of `A` equal to
/// `R(e_j) − R(0)` (exact up to rounding); `x` solves `A x = −R(0)`.
pub fn solve(p: &MgaParams, state: &[f64; 12], sp: &SymmetricSpan, aero: &Aero) -> [f64; 6] {
    let (ix, iy, iz) = (i_xequ(p, sp), i_yequ(p, sp), i_zequ(p, sp));
    let resid = |x: &[f64; 6]| -> [f64; 6] {
        let f = force_residuals(p, state, sp, aero, x);
        [
            f[0],
            f[1],
            f[2],
            ix * (x[3] - p_dot(p, state, sp, aero)),
            iy * (x[4] - q_dot(p, state, sp, aero, x[2])),
            iz * (x[5] - r_dot(p, state, sp, aero, x[1])),
        ]
    };
    let r0 = resid(&[0.0; 6]);
    let mut a = [[0.0; 6]; 6];
    for j in 0..6 {
        let mut e = [0.0; 6];
        e[j] = 1.0;
        let rj = resid(&e);
        for i in 0..6 {
            a[i][j] = rj[i] - r0[i];
        }
    }
    solve_linear(a, r0.map(|x| -x))
}

/// The pitching-moment coefficients of eq. (15).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PitchCoefficients {
    /// `C_mz0`.
    pub c_mz0: f64,
    /// `C_mz,α` (printed without a factor `α`).
    pub c_mz_alpha: f64,
    /// `C_mz,ωz` (printed without a factor `ω_z`).
    pub c_mz_omega_z: f64,
    /// `C_mz,δz`, the elevator ("tiller") effectiveness.
    pub c_mz_delta_z: f64,
}

/// The aerodynamic pitching moment exactly as printed in eq. (15)'s `f_α`:
/// `(C_mz0 + C_mz,α + C_mz,ωz) Q S l`. The derivative coefficients are
/// printed *without* the factors `α` and `ω_z` (nondimensional pitch rate)
/// they multiply in any linear moment model — see
/// `docs/mga-paper-equations.md`.
pub fn pitch_moment_as_printed(c: &PitchCoefficients, q_dyn: f64, s_ref: f64, l_ref: f64) -> f64 {
    (c.c_mz0 + c.c_mz_alpha + c.c_mz_omega_z) * q_dyn * s_ref * l_ref
}

/// Eq. (15), `f_α` (with `β = 0`, roll `= 0`, `p = q = 0`):
///
/// ```text
/// f_α = { −4 M_W r sin²η (L1 Δ̇1 + L2 Δ̇_L) + 4 M_W r H sin η (Δ̇1 + Δ̇_L)
///         + 2 M_W (g cos θ + v̇ + u r) ((L1 + L2) sin η − 2H)
///         + (C_mz0 + C_mz,α + C_mz,ωz) Q S l } / I_zequ
/// ```
///
/// `mz_aero` is the last numerator term, the aerodynamic pitching moment
/// without the control part (pass [`pitch_moment_as_printed`] for the
/// literal equation). **(guess)** OCR `L_1 &_1 + L_2 ⊗_L` and
/// `⊗_1 + ⊗_L` read as rates `Δ̇1`, `Δ̇_L`; OCR `1∉ u r` read as
/// `v̇ + u r` (as in eq. 13). Eq. (14) then reads `ṙ = f_α + g_1 δ_z`
/// **(guess)**: OCR `δ= f_α + g_1·δ_z`, and `f_α` is `ṙ` of eq. (13)
/// reduced, so the left side is the pitch acceleration, not `α̇`.
pub fn f_alpha(
    p: &MgaParams,
    sp: &SymmetricSpan,
    theta: f64,
    u: f64,
    r: f64,
    v_dot: f64,
    mz_aero: f64,
) -> f64 {
    let s = p.eta.sin();
    let (mw, h) = (p.m_w, p.h);
    let num = -4.0 * mw * r * s * s * (sp.l1 * sp.d1_dot + sp.l2 * sp.dl_dot)
        + 4.0 * mw * r * h * s * (sp.d1_dot + sp.dl_dot)
        + 2.0 * mw * (p.g * theta.cos() + v_dot + u * r) * ((sp.l1 + sp.l2) * s - 2.0 * h)
        + mz_aero;
    num / i_zequ(p, sp)
}

/// Eq. (15): `g_1 = C_mz,δz Q S l / I_zequ`.
pub fn g1(
    p: &MgaParams,
    sp: &SymmetricSpan,
    c_mz_delta_z: f64,
    q_dyn: f64,
    s_ref: f64,
    l_ref: f64,
) -> f64 {
    c_mz_delta_z * q_dyn * s_ref * l_ref / i_zequ(p, sp)
}

/// Eq. (15) as printed: `f_r = −(L + M_total g cos ϑ) / (M_total V)`, for
/// eq. (14)'s `α̇ = f_r + g_2 r`. `vartheta` is the printed `ϑ` (the paper
/// does not define it; it calls the pitch angle `θ`). The printed sign of
/// the gravity term is wrong (lift and the weight component normal to the
/// path oppose each other); see `docs/mga-paper-equations.md` and the test
/// `printed_f_r_has_the_wrong_gravity_sign`.
pub fn f_r_as_printed(lift: f64, m_total: f64, speed: f64, g: f64, vartheta: f64) -> f64 {
    -(lift + m_total * g * vartheta.cos()) / (m_total * speed)
}

/// Eq. (15): `g_2 = 1`.
pub const G2: f64 = 1.0;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::mga::draws::{params, random_aero, random_morphing};
    use crate::reference::mga::{self, first_moment};
    use crate::reference::TestRng;
    use kanegen_compare::close;

    /// Random morphing with the right segments following the left ones.
    fn symmetric_morphing(rng: &mut TestRng) -> Morphing {
        let mut m = random_morphing(rng);
        for x in [&mut m.delta, &mut m.delta_dot, &mut m.delta_ddot] {
            x[2] = x[0];
            x[3] = x[1];
        }
        m
    }

    /// Within `rel` of 1 + the larger magnitude (the kit's comparison: NaN
    /// and infinities never agree).
    fn agree(a: f64, b: f64, rel: f64) -> bool {
        close(a, b, rel, 1.0 + a.abs().max(b.abs()))
    }

    /// The equivalent inertias of eq. (13) are the diagonal of the composite
    /// inertia about `O1` (the Newton–Euler reference's), whose products
    /// vanish in the symmetric configuration.
    #[test]
    fn equivalent_inertias_are_the_composite_inertia_about_o1() {
        let p = params();
        let mut rng = TestRng::new(101);
        for _ in 0..50 {
            let m = symmetric_morphing(&mut rng);
            let sp = SymmetricSpan::from_morphing(&p, &m);
            let j = mga::inertia_about_o1(&p, &m);
            assert!(agree(i_xequ(&p, &sp), j[0][0], 1e-13));
            assert!(agree(i_yequ(&p, &sp), j[1][1], 1e-13));
            assert!(agree(i_zequ(&p, &sp), j[2][2], 1e-13));
            assert!(j[0][1].abs() + j[0][2].abs() + j[1][2].abs() < 1e-10);
        }
    }

    /// Each printed symmetric equation, fed the Newton–Euler accelerations,
    /// is satisfied at random states (general 6-DOF motion, all loads,
    /// symmetric morphing): `ṗ`, `q̇(ẇ)`, `ṙ(v̇)` agree and the three force
    /// residuals vanish. This confirms the glyph readings.
    #[test]
    fn printed_symmetric_equations_hold_for_the_newton_euler_solution() {
        let p = params();
        let mut rng = TestRng::new(103);
        for _ in 0..200 {
            let s = mga::draws::random_state(&mut rng, false);
            let m = symmetric_morphing(&mut rng);
            let aero = random_aero(&mut rng);
            let sp = SymmetricSpan::from_morphing(&p, &m);
            let acc = mga::accelerations(&p, &s, &m, &aero);
            assert!(agree(p_dot(&p, &s, &sp, &aero), acc[3], 1e-11));
            assert!(agree(q_dot(&p, &s, &sp, &aero, acc[2]), acc[4], 1e-11));
            assert!(agree(r_dot(&p, &s, &sp, &aero, acc[1]), acc[5], 1e-11));
            let f = force_residuals(&p, &s, &sp, &aero, &acc);
            let scale = p.total_mass() * (p.g + 2000.0 * 2.0);
            for x in f {
                assert!(x.abs() < 1e-11 * scale, "force residual {x}");
            }
            let x = solve(&p, &s, &sp, &aero);
            for k in 0..6 {
                assert!(agree(x[k], acc[k], 1e-10), "{k}: {} vs {}", x[k], acc[k]);
            }
        }
    }

    /// The longitudinal reduction: in symmetric flight (`w = p = q = 0`,
    /// `ψ = φ = 0`, no side force or lateral moments) `f_α + g_1 δ_z` is the
    /// Newton–Euler pitch acceleration when the aerodynamic pitching moment
    /// is `M_a + C_mz,δz δ_z Q S l` and `v̇` is the Newton–Euler one.
    #[test]
    fn f_alpha_and_g1_give_the_pitch_acceleration() {
        let p = params();
        let mut rng = TestRng::new(107);
        let (q_dyn, s_ref, l_ref) = (2.0e4, 0.4536, 4.69);
        for _ in 0..100 {
            let mut s = mga::draws::random_state(&mut rng, false);
            for k in [2, 4, 5, 8, 9, 10] {
                s[k] = 0.0;
            }
            let m = symmetric_morphing(&mut rng);
            let sp = SymmetricSpan::from_morphing(&p, &m);
            let c_dz = rng.uniform(-0.05, 0.0);
            let delta_z = rng.uniform(-0.3, 0.3);
            let m_other = rng.uniform(-5.0e3, 5.0e3);
            let aero = Aero {
                side: 0.0,
                roll: 0.0,
                yaw: 0.0,
                pitch: m_other + c_dz * delta_z * q_dyn * s_ref * l_ref,
                ..random_aero(&mut rng)
            };
            let acc = mga::accelerations(&p, &s, &m, &aero);
            let rd = f_alpha(&p, &sp, s[3], s[6], s[11], acc[1], m_other)
                + g1(&p, &sp, c_dz, q_dyn, s_ref, l_ref) * delta_z;
            assert!(agree(rd, acc[5], 1e-11), "{rd} vs {}", acc[5]);
        }
    }

    /// `f_α` treats `v̇` as known, but `v̇` depends on `ṙ` (the `y` force
    /// equation's `−2 M_W [2H − sin η (L1 + L2)] ṙ` term), so the true
    /// elevator effectiveness is `C_mz,δz Q S l / (I_zequ − S_x² / M_T)`
    /// (the pitch inertia about the system mass centre), not `g_1`. Checked
    /// by the response of the Newton–Euler `ṙ` to `δ_z`; prints the relative
    /// size of the difference for the paper's parameters, retracted and
    /// fully extended.
    #[test]
    fn g1_underestimates_the_elevator_effectiveness_slightly() {
        let p = MgaParams::documented();
        let (q_dyn, s_ref, l_ref, c_dz) = (2.0e4, 0.4536, 4.69, -0.02);
        for d in [0.0, 0.688] {
            let m = Morphing::fixed([d; 4]);
            let sp = SymmetricSpan::from_morphing(&p, &m);
            let s = [
                0.0, 3.0e4, 0.0, 0.1, 0.0, 0.0, 1800.0, -150.0, 0.0, 0.0, 0.0, 0.2,
            ];
            let rdot = |dz: f64| {
                let aero = Aero {
                    pitch: c_dz * dz * q_dyn * s_ref * l_ref,
                    ..Aero::NONE
                };
                mga::accelerations(&p, &s, &m, &aero)[5]
            };
            let effectiveness = rdot(1.0) - rdot(0.0);
            let sx = first_moment(&p, &m)[0];
            let i_cm = i_zequ(&p, &sp) - sx * sx / p.total_mass();
            let want = c_dz * q_dyn * s_ref * l_ref / i_cm;
            assert!(agree(effectiveness, want, 1e-10));
            let g = g1(&p, &sp, c_dz, q_dyn, s_ref, l_ref);
            println!(
                "Δ = {d}: S_x = {sx:.3} kg m, I_zequ = {:.2}, I_z about the mass centre = {i_cm:.2} kg m², g_1 / true = {:.6}",
                i_zequ(&p, &sp),
                g / effectiveness
            );
            assert!(g / effectiveness < 1.0 && g / effectiveness > 0.995);
        }
    }

    /// With the wings fixed and placed so that `O1` is the system mass
    /// centre (`S_x = 0`, here by moving the wing root to
    /// `H = sin η (L1 + L2) / 2`), the Newton–Euler angle-of-attack rate in
    /// longitudinal flight is exactly the textbook
    /// `α̇ = r − (L − M g cos γ) / (M V)`, `γ = θ − α` the flight-path angle.
    /// The printed `f_r = −(L + M g cos ϑ)/(M V)` has the opposite gravity
    /// sign: reading `ϑ` as `γ`, it is off by `−2 g cos γ / V`.
    #[test]
    fn printed_f_r_has_the_wrong_gravity_sign() {
        let mut rng = TestRng::new(109);
        for _ in 0..100 {
            let d = [rng.uniform(0.0, 0.688), rng.uniform(0.0, 0.688)];
            let base = MgaParams::documented();
            let l_sum = base.l_in + base.l_out + 2.0 * d[0] + d[1];
            let p = MgaParams {
                h: base.eta.sin() * l_sum / 2.0,
                ..base
            };
            let m = Morphing::fixed([d[0], d[1], d[0], d[1]]);
            assert!(first_moment(&p, &m)[0].abs() < 1e-12);
            let theta = rng.uniform(-0.5, 0.5);
            let (u, v) = (rng.uniform(1500.0, 2000.0), rng.uniform(-300.0, 100.0));
            let r = rng.uniform(-0.3, 0.3);
            let s = [0.0, 3.0e4, 0.0, theta, 0.0, 0.0, u, v, 0.0, 0.0, 0.0, r];
            let aero = Aero {
                drag: rng.uniform(0.0, 2.0e4),
                lift: rng.uniform(0.0, 5.0e4),
                pitch: rng.uniform(-5.0e3, 5.0e3),
                ..Aero::NONE
            };
            let acc = mga::accelerations(&p, &s, &m, &aero);
            let speed = u.hypot(v);
            let alpha_dot = (v * acc[0] - u * acc[1]) / (speed * speed);
            let (alpha, _) = mga::alpha_beta(u, v, 0.0);
            let gamma = theta - alpha;
            let mt = p.total_mass();
            let textbook = r - (aero.lift - mt * p.g * gamma.cos()) / (mt * speed);
            assert!(
                agree(alpha_dot, textbook, 1e-12),
                "{alpha_dot} vs {textbook}"
            );
            let printed = f_r_as_printed(aero.lift, mt, speed, p.g, gamma) + G2 * r;
            let err = printed - alpha_dot;
            assert!(agree(err, -2.0 * p.g * gamma.cos() / speed, 1e-9), "{err}");
        }
    }
}
