//! An engineering-estimate aerodynamic model of the morphing glide aircraft
//! (MGA) at hypersonic speed, with the wing extension as an input.
//!
//! The paper gives no aerodynamic data; this model builds the loads up from
//! components with classical hypersonic/supersonic estimates, documented
//! value by value in `docs/mga-aero.md`:
//!
//! - **body** — a slender cone-derived body: slender-body normal force
//!   `C_Nα = 2` (on its base area, the reference area S) plus the
//!   Allen–Perkins viscous crossflow `η C_dc (S_p/S) sin²α`, both at 2/3 of
//!   the length; the same in sideslip (axisymmetric); pitch/yaw damping
//!   from the slender-body distribution about O1;
//! - **wings** (left and right, each with its own extension) — flat plates
//!   with linear supersonic theory for a swept wing with supersonic leading
//!   edges, `C_Nα = 4 cos Λ / √(M² cos² Λ − 1)` per unit exposed area,
//!   acting at the exposed area's centroid, which moves outboard *and aft*
//!   as the swept wing extends; roll damping and the effect of pitch rate
//!   by strip theory (local incidence);
//! - **body flaps** (the elevator δz) and **fins** — flat plates,
//!   `4/√(M² − 1)` per unit area, at the base;
//! - a constant axial force (wave, base and friction drag) plus each wing's
//!   friction and wave drag per exposed area.
//!
//! Axes and signs are those of `docs/mga-model.md` (x forward, y up,
//! z starboard; α = atan2(−v, u), β = atan2(w, √(u²+v²)); roll p, yaw q,
//! pitch r about x, y, z), with the Chinese (GB/T 14410) control
//! convention: δz > 0 is trailing edge down and gives a nose-down moment,
//! so `C_mz,δz < 0`. Moments are about O1, the fuselage mass centre, where
//! the paper applies the aerodynamic loads (eq. 5). Rates are made
//! dimensionless with the one reference length: `ω̄ = ω l / V`.
//!
//! Validity: Mach 3–10 (saturated to that range), |α|, |β| ≲ 20° (the
//! incidences are saturated to ±30°); linear in the control deflection.
//! It is a plausible model for control design, not vehicle data.

use crate::atmosphere::Atmosphere;
use crate::saturate;

/// Geometry and coefficient values of the model (every value is explained
/// in `docs/mga-aero.md`). Positions `x` are forward of O1, m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AeroParams {
    /// Reference area S, m² (paper).
    pub s_ref: f64,
    /// Reference length l, m (paper); also the body length.
    pub l_ref: f64,
    /// Body slender-body normal-force slope on S, 1/rad.
    pub body_cn_alpha: f64,
    /// Body crossflow factor `η C_dc S_p / S` (multiplies `sin α |sin α|`).
    pub body_crossflow: f64,
    /// Body centre of pressure, m (positive: ahead of O1).
    pub body_x_cp: f64,
    /// Body pitch (and yaw) damping about O1, per `ω̄ = ω l / V`.
    pub body_damping: f64,
    /// Pitching moment at zero incidence and deflection.
    pub cm0: f64,
    /// Axial-force coefficient of everything but the wings.
    pub axial_fixed: f64,
    /// Wing streamwise chord, m.
    pub wing_chord: f64,
    /// Wing leading-edge sweep Λ (the span direction's sweep η), rad.
    pub wing_sweep: f64,
    /// x of the wing root reference point (the paper's H), m.
    pub wing_root_x: f64,
    /// Distance along the span line from the root reference point to the
    /// exposed root (the body side), m.
    pub wing_root_offset: f64,
    /// Exposed length along the span line of one wing when retracted, m.
    pub wing_exposed_retracted: f64,
    /// Largest extension of one wing (the paper's Δ_max = 1.376 m), m.
    pub wing_extension_max: f64,
    /// Axial-force coefficient per m² of exposed wing (friction, both
    /// faces, and thickness wave drag), 1/m².
    pub wing_axial_per_area: f64,
    /// Total area of the body flaps (elevator), m².
    pub flap_area: f64,
    /// x of the flaps' centre of pressure, m.
    pub flap_x: f64,
    /// Total area of the (dorsal + ventral) fins, m².
    pub fin_area: f64,
    /// x of the fins' centre of pressure, m.
    pub fin_x: f64,
    /// Rolling moment due to sideslip not captured by the wing model, 1/rad.
    pub cmx_beta_extra: f64,
    /// Lower end of the Mach range (inputs are saturated into it).
    pub mach_min: f64,
    /// Upper end of the Mach range.
    pub mach_max: f64,
    /// Incidence saturation for α and β, rad.
    pub max_incidence: f64,
}

impl AeroParams {
    /// The MGA values of `docs/mga-aero.md`.
    pub const MGA: Self = Self {
        s_ref: 0.4536,
        l_ref: 4.69,
        body_cn_alpha: 2.0,
        body_crossflow: 4.715,
        body_x_cp: 0.2593,
        body_damping: -0.117,
        cm0: 0.012,
        axial_fixed: 0.070,
        wing_chord: 0.40,
        wing_sweep: 0.7,
        wing_root_x: 0.3,
        wing_root_offset: 0.5,
        wing_exposed_retracted: 0.55,
        wing_extension_max: 1.376,
        wing_axial_per_area: 0.0112,
        flap_area: 0.40,
        flap_x: -1.054,
        fin_area: 0.45,
        fin_x: -1.054,
        cmx_beta_extra: -0.01,
        mach_min: 3.0,
        mach_max: 10.0,
        max_incidence: 30.0 * core::f64::consts::PI / 180.0,
    };
}

impl Default for AeroParams {
    fn default() -> Self {
        Self::MGA
    }
}

/// The flight state the loads depend on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AeroState {
    /// Angle of attack α, rad.
    pub alpha: f64,
    /// Sideslip β, rad.
    pub beta: f64,
    /// Roll rate p (about x), rad/s.
    pub p: f64,
    /// Yaw rate q (about y), rad/s.
    pub q: f64,
    /// Pitch rate r (about z), rad/s.
    pub r: f64,
    /// Airspeed V, m/s.
    pub airspeed: f64,
    /// Elevator (body-flap) deflection δz, rad, trailing edge down > 0.
    pub elevator: f64,
    /// Left wing's total extension Δ_L, m (saturated to 0..=Δ_max).
    pub extension_left: f64,
    /// Right wing's total extension Δ_R, m.
    pub extension_right: f64,
}

impl AeroState {
    /// A symmetric longitudinal state: β = p = q = 0, Δ_L = Δ_R = Δ.
    pub fn longitudinal(alpha: f64, r: f64, airspeed: f64, elevator: f64, extension: f64) -> Self {
        Self {
            alpha,
            beta: 0.0,
            p: 0.0,
            q: 0.0,
            r,
            airspeed,
            elevator,
            extension_left: extension,
            extension_right: extension,
        }
    }
}

/// Aerodynamic coefficients (on S, and S·l for moments).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AeroCoefficients {
    /// Drag (along −velocity).
    pub c_d: f64,
    /// Lift (in the symmetry plane, ⟂ velocity, up at α = 0).
    pub c_l: f64,
    /// Side force (⟂ both, starboard at β = 0).
    pub c_y: f64,
    /// Rolling moment about x.
    pub c_mx: f64,
    /// Yawing moment about y.
    pub c_my: f64,
    /// Pitching moment about z.
    pub c_mz: f64,
    /// Body-axis axial force (along −x).
    pub c_a: f64,
    /// Body-axis normal force (along +y).
    pub c_n: f64,
    /// Body-axis side force (along +z).
    pub c_side: f64,
}

/// Aerodynamic loads at O1: the paper's D, L, Y and Mx, My, Mz (eq. 5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AeroLoads {
    /// Drag D, N.
    pub d: f64,
    /// Lift L, N.
    pub l: f64,
    /// Side force Y, N.
    pub y: f64,
    /// Rolling moment Mx, N m.
    pub mx: f64,
    /// Yawing moment My, N m.
    pub my: f64,
    /// Pitching moment Mz, N m.
    pub mz: f64,
    /// Dynamic pressure used, Pa.
    pub dynamic_pressure: f64,
    /// Mach number used (before saturation into the model's range).
    pub mach: f64,
}

/// Why the loads could not be evaluated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AeroError {
    /// An input is NaN or infinite.
    NonFinite,
    /// The airspeed is not positive.
    NonPositiveAirspeed,
    /// The atmosphere's density or speed of sound is not positive.
    InvalidAtmosphere,
    /// The pitch inertia passed in is not positive.
    NonPositiveInertia,
}

impl_display! {
    AeroError,
    NonFinite => "non-finite aerodynamic input",
    NonPositiveAirspeed => "airspeed must be positive",
    InvalidAtmosphere => "density and speed of sound must be positive",
    NonPositiveInertia => "pitch inertia must be positive",
}

/// Normal-force slope per unit area of a flat plate with leading-edge sweep
/// `sweep` (linear supersonic theory, supersonic leading edge):
/// `4 cos Λ / √(M² cos² Λ − 1)`, 1/rad. `mach` is saturated into the
/// model's range; for a subsonic leading edge (`M cos Λ ≤ 1.05`) the slope
/// of `M cos Λ = 1.05` is used.
pub fn plate_cn_alpha(mach: f64, sweep: f64, params: &AeroParams) -> f64 {
    let m = saturate(mach, params.mach_min, params.mach_max);
    let c = libm::cos(sweep);
    let mn = m * libm::fabs(c);
    let mn = if mn > 1.05 { mn } else { 1.05 };
    4.0 * libm::fabs(c) / libm::sqrt(mn * mn - 1.0)
}

/// `C_mz,δz`, the elevator's pitching-moment derivative, 1/rad (negative):
/// `4/√(M²−1) · (S_flap/S) · x_flap / l`. Exact for this model, which is
/// linear in δz.
pub fn cmz_delta_z(mach: f64, params: &AeroParams) -> f64 {
    plate_cn_alpha(mach, 0.0, params) * params.flap_area / params.s_ref * params.flap_x
        / params.l_ref
}

/// The inner ADRC loop's control gain `g1 = C_mz,δz Q S l / I_zequ`
/// (paper eq. 15), 1/s² per rad, for dynamic pressure `q_dyn` (Pa), Mach
/// number `mach` and the equivalent pitch inertia `i_zequ` (kg m²).
pub fn pitch_control_gain(
    q_dyn: f64,
    mach: f64,
    i_zequ: f64,
    params: &AeroParams,
) -> Result<f64, AeroError> {
    if !(q_dyn.is_finite() && mach.is_finite() && i_zequ.is_finite()) {
        return Err(AeroError::NonFinite);
    }
    if i_zequ <= 0.0 {
        return Err(AeroError::NonPositiveInertia);
    }
    Ok(cmz_delta_z(mach, params) * q_dyn * params.s_ref * params.l_ref / i_zequ)
}

/// Exposed planform of one wing with extension `extension` (m, saturated):
/// (exposed area m², centroid x m, inboard and outboard edge |z| m,
/// centroid |z| m).
pub fn wing_planform(extension: f64, params: &AeroParams) -> (f64, f64, f64, f64, f64) {
    let ext = saturate(extension, 0.0, params.wing_extension_max);
    let e = params.wing_exposed_retracted + ext;
    let (s, c) = (libm::sin(params.wing_sweep), libm::cos(params.wing_sweep));
    let area = params.wing_chord * e * c;
    let s_centroid = params.wing_root_offset + 0.5 * e;
    let x = params.wing_root_x - s_centroid * s;
    let z1 = params.wing_root_offset * c;
    let z2 = (params.wing_root_offset + e) * c;
    (area, x, z1, z2, s_centroid * c)
}

/// Slender-body plus crossflow normal force of the body at incidence `a`.
fn body_normal(a: f64, params: &AeroParams) -> f64 {
    let s = libm::sin(a);
    0.5 * params.body_cn_alpha * libm::sin(2.0 * a) * libm::cos(0.5 * a)
        + params.body_crossflow * s * libm::fabs(s)
}

/// The coefficients at `state` and Mach `mach`.
pub fn coefficients(
    state: &AeroState,
    mach: f64,
    params: &AeroParams,
) -> Result<AeroCoefficients, AeroError> {
    let st = state;
    let inputs = [
        st.alpha,
        st.beta,
        st.p,
        st.q,
        st.r,
        st.airspeed,
        st.elevator,
        st.extension_left,
        st.extension_right,
        mach,
    ];
    if !inputs.iter().all(|v| v.is_finite()) {
        return Err(AeroError::NonFinite);
    }
    if st.airspeed <= 0.0 {
        return Err(AeroError::NonPositiveAirspeed);
    }
    let pr = params;
    let l = pr.l_ref;
    let lim = pr.max_incidence;
    let alpha = saturate(st.alpha, -lim, lim);
    let beta = saturate(st.beta, -lim, lim);
    let v = st.airspeed;
    let p_bar = st.p * l / v;
    let q_bar = st.q * l / v;
    let r_bar = st.r * l / v;

    // Body: normal force, side force (axisymmetric), damping.
    let n_body = body_normal(alpha, pr);
    let side_body = -body_normal(beta, pr);
    let mut c_n = n_body;
    let mut c_side = side_body;
    let mut c_mz = pr.cm0 + n_body * pr.body_x_cp / l + pr.body_damping * r_bar;
    let mut c_my = -pr.body_x_cp * side_body / l + pr.body_damping * q_bar;
    let mut c_mx = pr.cmx_beta_extra * beta;
    let mut c_a = pr.axial_fixed;

    // Wings, by strip theory across the span. Right wing: local incidence
    // α − r x/V + p z/V; its effective sweep in sideslip is Λ − β.
    let k0 = plate_cn_alpha(mach, 0.0, pr);
    for (ext, side) in [(st.extension_right, 1.0), (st.extension_left, -1.0)] {
        let (area, x, z1, z2, zc) = wing_planform(ext, pr);
        let k = plate_cn_alpha(mach, pr.wing_sweep - side * beta, pr);
        let kc = k * pr.wing_chord / pr.s_ref;
        let a_local = alpha - st.r * x / v;
        // side · p̄ z / l is the roll-rate incidence at |z| on this side.
        let n = kc * (a_local * (z2 - z1) + side * p_bar * (z2 * z2 - z1 * z1) / (2.0 * l));
        let roll = -side
            * kc
            * (a_local * (z2 * z2 - z1 * z1) / 2.0
                + side * p_bar * (z2 * z2 * z2 - z1 * z1 * z1) / (3.0 * l))
            / l;
        let axial = pr.wing_axial_per_area * area;
        c_n += n;
        c_mz += n * x / l;
        c_mx += roll;
        c_a += axial;
        // Axial force −axial at z = side·zc: M_y = z F_x.
        c_my += -side * zc * axial / l;
    }

    // Body flaps: local incidence α + δz − r x/V; their normal force tilts
    // back with the deflection, adding N sin δz of axial force.
    let kf = k0 * pr.flap_area / pr.s_ref;
    let n_flap = kf * (alpha + st.elevator - st.r * pr.flap_x / v);
    c_n += n_flap;
    c_mz += n_flap * pr.flap_x / l;
    c_a += n_flap * libm::sin(st.elevator);

    // Fins: local sideslip β − q x/V, side force opposes it.
    let side_fin = -k0 * pr.fin_area / pr.s_ref * (beta - st.q * pr.fin_x / v);
    c_side += side_fin;
    c_my += -pr.fin_x * side_fin / l;

    // Body axes → D, L, Y (mga-model.md): F = −D v̂ + L l̂ + Y ŷ with
    // v̂ = (cα cβ, −sα cβ, sβ), l̂ = (sα, cα, 0), ŷ = (−sβ cα, sβ sα, cβ).
    let (sa, ca) = (libm::sin(alpha), libm::cos(alpha));
    let (sb, cb) = (libm::sin(beta), libm::cos(beta));
    let (fx, fy, fz) = (-c_a, c_n, c_side);
    let c_d = -(fx * ca * cb - fy * sa * cb + fz * sb);
    let c_l = fx * sa + fy * ca;
    let c_y = -fx * sb * ca + fy * sb * sa + fz * cb;
    Ok(AeroCoefficients {
        c_d,
        c_l,
        c_y,
        c_mx,
        c_my,
        c_mz,
        c_a,
        c_n,
        c_side,
    })
}

/// The loads at `state` in atmosphere `atm`: Mach `V/a`, `Q = ½ρV²`,
/// forces `Q S C`, moments `Q S l C`.
pub fn forces(
    state: &AeroState,
    atm: &Atmosphere,
    params: &AeroParams,
) -> Result<AeroLoads, AeroError> {
    if !(atm.density_kg_m3.is_finite() && atm.speed_of_sound_m_s.is_finite()) {
        return Err(AeroError::NonFinite);
    }
    if atm.density_kg_m3 <= 0.0 || atm.speed_of_sound_m_s <= 0.0 {
        return Err(AeroError::InvalidAtmosphere);
    }
    let mach = state.airspeed / atm.speed_of_sound_m_s;
    let c = coefficients(state, mach, params)?;
    let q = atm.dynamic_pressure(state.airspeed);
    let qs = q * params.s_ref;
    let qsl = qs * params.l_ref;
    Ok(AeroLoads {
        d: qs * c.c_d,
        l: qs * c.c_l,
        y: qs * c.c_y,
        mx: qsl * c.c_mx,
        my: qsl * c.c_my,
        mz: qsl * c.c_mz,
        dynamic_pressure: q,
        mach,
    })
}

/// The elevator that trims `C_mz = 0` at α, zero rates, Mach `mach` and a
/// symmetric extension, rad (unsaturated; compare with the actuator limit).
pub fn trim_elevator(
    alpha: f64,
    mach: f64,
    extension: f64,
    params: &AeroParams,
) -> Result<f64, AeroError> {
    // V only scales the rates, which are zero here.
    let st = AeroState::longitudinal(alpha, 0.0, 1.0, 0.0, extension);
    let c = coefficients(&st, mach, params)?;
    Ok(-c.c_mz / cmz_delta_z(mach, params))
}

/// The aerodynamic centre (neutral point) at α, as x forward of O1 (m):
/// `x_ac = l (∂C_mz/∂α) / (∂C_N/∂α)` by central differences at δz = 0.
/// Negative = aft of O1 = statically stable.
pub fn aerodynamic_centre(
    alpha: f64,
    mach: f64,
    extension: f64,
    params: &AeroParams,
) -> Result<f64, AeroError> {
    let h = 1.0e-5;
    let lo = coefficients(
        &AeroState::longitudinal(alpha - h, 0.0, 1.0, 0.0, extension),
        mach,
        params,
    )?;
    let hi = coefficients(
        &AeroState::longitudinal(alpha + h, 0.0, 1.0, 0.0, extension),
        mach,
        params,
    )?;
    Ok(params.l_ref * (hi.c_mz - lo.c_mz) / (hi.c_n - lo.c_n))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::atmosphere::us1976;

    const P: AeroParams = AeroParams::MGA;
    const DEG: f64 = core::f64::consts::PI / 180.0;
    const EXT: f64 = 1.376;

    fn at(alpha_deg: f64, ext: f64) -> AeroCoefficients {
        coefficients(
            &AeroState::longitudinal(alpha_deg * DEG, 0.0, 1810.0, 0.0, ext),
            6.0,
            &P,
        )
        .unwrap()
    }

    #[test]
    fn plate_slopes() {
        // 4/√35 and the 40.1°-swept value at Mach 6.
        assert!((plate_cn_alpha(6.0, 0.0, &P) - 0.676_123).abs() < 1e-6);
        assert!((plate_cn_alpha(6.0, 0.7, &P) - 0.6833).abs() < 1e-3);
        // Saturated outside Mach 3..10; finite for a subsonic edge.
        assert_eq!(plate_cn_alpha(1.0, 0.0, &P), plate_cn_alpha(3.0, 0.0, &P));
        assert_eq!(plate_cn_alpha(40.0, 0.0, &P), plate_cn_alpha(10.0, 0.0, &P));
        assert!(plate_cn_alpha(3.0, 1.5, &P).is_finite());
    }

    #[test]
    fn trim_exists_with_moderate_elevator() {
        for ext in [0.0, 0.688, EXT] {
            for a in [4.0, 7.0, 10.0] {
                let d = trim_elevator(a * DEG, 6.0, ext, &P).unwrap() / DEG;
                assert!(d.abs() < 12.0, "Δ = {ext}, α = {a}: δz = {d}");
            }
        }
    }

    #[test]
    fn retracting_moves_the_aerodynamic_centre_forward() {
        let mut prev = f64::NEG_INFINITY;
        for i in 0..=10 {
            let ext = EXT * (10 - i) as f64 / 10.0;
            let x = aerodynamic_centre(7.0 * DEG, 6.0, ext, &P).unwrap();
            assert!(x > prev, "{ext}: {x}");
            prev = x;
        }
        let ext = aerodynamic_centre(7.0 * DEG, 6.0, EXT, &P).unwrap();
        let ret = aerodynamic_centre(7.0 * DEG, 6.0, 0.0, &P).unwrap();
        // Extended: ~3.7 % l stable; retracted: slightly unstable.
        assert!(ext < -0.1 && ext > -0.25, "{ext}");
        assert!(ret > 0.0 && ret < 0.05 * P.l_ref, "{ret}");
    }

    #[test]
    fn elevator_derivative_is_exact_and_negative() {
        let g = cmz_delta_z(6.0, &P);
        assert!(g < 0.0);
        let st = AeroState::longitudinal(7.0 * DEG, 0.0, 1810.0, 0.0, EXT);
        let c0 = coefficients(&st, 6.0, &P).unwrap();
        let c1 = coefficients(
            &AeroState {
                elevator: 0.1,
                ..st
            },
            6.0,
            &P,
        )
        .unwrap();
        assert!(((c1.c_mz - c0.c_mz) / 0.1 - g).abs() < 1e-12);
    }

    #[test]
    fn symmetric_flight_has_no_lateral_loads() {
        let c = at(7.0, EXT);
        assert_eq!(c.c_y, 0.0);
        assert_eq!(c.c_mx, 0.0);
        assert_eq!(c.c_my, 0.0);
        assert!(c.c_l > 0.0 && c.c_d > 0.0);
        let ld = c.c_l / c.c_d;
        assert!(ld > 2.5 && ld < 4.5, "{ld}");
    }

    #[test]
    fn stability_derivative_signs() {
        let base = AeroState::longitudinal(5.0 * DEG, 0.0, 1810.0, 0.0, EXT);
        let c0 = coefficients(&base, 6.0, &P).unwrap();
        let d = |s: AeroState| coefficients(&s, 6.0, &P).unwrap();
        let beta = d(AeroState { beta: 0.02, ..base });
        assert!(beta.c_y < 0.0, "C_Y,β");
        assert!(beta.c_mx < 0.0, "C_mx,β (dihedral effect)");
        assert!(beta.c_my < 0.0, "C_my,β (weathercock)");
        assert!(
            d(AeroState { p: 0.1, ..base }).c_mx < c0.c_mx,
            "roll damping"
        );
        assert!(
            d(AeroState { q: 0.1, ..base }).c_my < c0.c_my,
            "yaw damping"
        );
        assert!(
            d(AeroState { r: 0.1, ..base }).c_mz < c0.c_mz,
            "pitch damping"
        );
        // More right-wing extension: more lift on the right, right wing up.
        let asym = d(AeroState {
            extension_right: EXT,
            extension_left: 0.0,
            ..base
        });
        assert!(asym.c_mx < 0.0);
    }

    #[test]
    fn loads_scale_with_dynamic_pressure_and_keep_magnitude() {
        let atm = us1976(30_000.0).unwrap();
        let v = 6.0 * atm.speed_of_sound_m_s;
        let st = AeroState {
            beta: 2.0 * DEG,
            ..AeroState::longitudinal(7.0 * DEG, 0.05, v, 0.05, 1.0)
        };
        let loads = forces(&st, &atm, &P).unwrap();
        let c = coefficients(&st, 6.0, &P).unwrap();
        let q = atm.dynamic_pressure(v);
        assert!((loads.l - q * P.s_ref * c.c_l).abs() < 1e-9 * loads.l.abs());
        // D, L, Y are an orthonormal re-expression of the body-axis force.
        let wind = c.c_d * c.c_d + c.c_l * c.c_l + c.c_y * c.c_y;
        let body = c.c_a * c.c_a + c.c_n * c.c_n + c.c_side * c.c_side;
        assert!((wind - body).abs() < 1e-12);
    }

    #[test]
    fn bad_inputs_are_errors() {
        let atm = us1976(30_000.0).unwrap();
        let st = AeroState::longitudinal(0.1, 0.0, 1800.0, 0.0, 1.0);
        assert_eq!(
            forces(
                &AeroState {
                    alpha: f64::NAN,
                    ..st
                },
                &atm,
                &P
            ),
            Err(AeroError::NonFinite)
        );
        assert_eq!(
            forces(
                &AeroState {
                    airspeed: 0.0,
                    ..st
                },
                &atm,
                &P
            ),
            Err(AeroError::NonPositiveAirspeed)
        );
        assert_eq!(
            pitch_control_gain(30e3, 6.0, 0.0, &P),
            Err(AeroError::NonPositiveInertia)
        );
        // Out-of-range extension and incidence saturate.
        let over = forces(
            &AeroState {
                extension_left: 9.0,
                extension_right: 9.0,
                ..st
            },
            &atm,
            &P,
        );
        let max = forces(
            &AeroState {
                extension_left: EXT,
                extension_right: EXT,
                ..st
            },
            &atm,
            &P,
        );
        assert_eq!(over, max);
    }
}
