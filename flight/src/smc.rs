//! The cascaded sliding-mode controller of seed 001 (Mukherjee & Sinha
//! 2017, §3, eqs. 53–59) for high-α manoeuvres with thrust vectoring, in
//! the paper's three variants.
//!
//! # Outer loop (slow variables a = α, β, μ)
//!
//! Sliding surfaces `S_a = e_a + k_a ∫e_a`, `e_a = a_d − a` (eq. 53), and
//! the reaching law `(ȧ_d − ȧ) + k_a e_a = −k′_a sat(S_a)` (eqs. 54–55,
//! `sat` with the linear band ±b of the paper, b = 0.05, instead of
//! `sgn`). The wind-axis kinematics of the paper's Appendix B,
//! `ȧ = A(α, β) ω + F_a`, with
//!
//! ```text
//!     ⎡ −cos α tan β   1   −sin α tan β ⎤
//! A = ⎢    sin α       0     −cos α     ⎥
//!     ⎣  cos α sec β   0    sin α sec β ⎦
//! F_α = (F_Zw + m g cos γ cos μ) / (m V cos β)
//! F_β = (F_Yw + m g cos γ sin μ) / (m V)
//! F_μ = −F_Zw (tan γ sin μ + tan β)/(m V) + F_Yw tan γ cos μ/(m V)
//!       − (g/V) cos γ cos μ tan β
//! ```
//!
//! (`F_w = [F_Xw, F_Yw, F_Zw]` the aerodynamic plus propulsive force in
//! wind axes), give the commanded body rates (eq. 56)
//! `ω_d = A⁻¹ (ȧ_d + k_a e_a + k′_a sat(S_a) − F_a)`, with A⁻¹ in closed
//! form through the stability-axis rates.
//!
//! # Inner loop (fast variables c = p, q, r)
//!
//! `S_c = e_c + k_c ∫e_c`, `e_c = ω_d − ω` (eq. 57), reaching law
//! `(ω̇_d − ω̇) + k_c e_c = −k′_c sat(S_c)` (eq. 58), so the angular
//! acceleration to produce is `ν = ω̇_d + k_c e_c + k′_c sat(S_c)`. The
//! rotational dynamics `I ω̇ + ω × Iω = M_free + G δ` (Appendix A; the
//! deflections `δ = [δe, δa, δr, δp, δy]` enter linearly through the
//! control-effectiveness matrix G, 3×5) give the moment demand
//! `d = I ν + ω × Iω − M_free` and the deflections by the (weighted)
//! pseudo-inverse `δ = W Gᵀ (G W Gᵀ)⁻¹ d` (eq. 59; W = E is the paper's
//! minimum-energy allocation). ω̇_d is the derivative of the outer loop's
//! output, by a backward difference through a first-order filter.
//! As the paper assumes, the deflections are taken to change the moments
//! only, not the forces (the outer loop uses the force at the measured
//! deflections).
//!
//! # Variants (§3.2–3.4)
//!
//! - [`SmcVariant::Nominal`]: the symmetric model, CG at o; the model's CG
//!   offset is ignored.
//! - [`SmcVariant::AdHoc`]: the standard equations about o plus the
//!   gravity moment of the CG offset, `r_cg × m g` (the first term of the
//!   paper's eq. 51), with the model's inertia about o (which includes the
//!   remaining store).
//! - [`SmcVariant::Accurate`]: the equations written at the shifted CG:
//!   velocity `V′ = V_o + ω × r_cg` (eq. 64) and so α′, β′, μ′ for the outer
//!   loop; moments about the CG `M_o − r_cg × F`; inertia about the CG by
//!   the parallel-axis theorem. The aerodynamic tables are still entered
//!   with α, β at o, as the paper prescribes.
//!
//! # Gains (Table 2) and time scales (eqs. 60–62)
//!
//! Inside the saturation band each channel obeys
//! `ë + (k + k′/b) ė + (k k′/b) e = 0`, i.e. poles `−k` and `−k′/b`; the
//! paper's time constant is `τ = 1/(ζ ω_n) = 2/(k + k′/b)`
//! ([`SmcGains::time_constants`]). Table 2 read with these relations (the
//! only reading that reproduces the paper's 0.97 s, 0.99 s, 0.1 s and
//! 0.07 s): outer `k_a = [0.01, 0.01, 0.01]` (cobra) or
//! `[0.05, 0.01, 0.01]` (Herbst), `k′_a = [0.1, 0.1, 0.1]`; inner
//! `k_c = [0.05, 0.01, 0.05]`, `k′_c = [1.5, 1.0, 1.5]` (p, q, r).
//!
//! Nothing panics; a failed step leaves the controller unchanged.

use crate::actuators::{ActuatorLimits, ActuatorSetLimits};
use crate::atmosphere::{us1976, AtmosphereError};
use crate::attitude::wrap;
use crate::fighter_aero::{
    AeroState, FighterAero, FighterAeroError, Loads, MassProperties, Propulsion, Surfaces,
};
use crate::saturate;
use crate::vec3::{cross, dot, inverse3, mat_vec, Mat3, Vec3};

/// Which model the controller is designed on (§3.2–3.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SmcVariant {
    /// Symmetric aircraft, CG at o (§3.2).
    Nominal,
    /// Standard equations about o plus the CG offset's gravity moment (§3.3).
    AdHoc,
    /// Equations at the shifted CG (§3.4, eq. 64).
    Accurate,
}

/// How the moment demand is distributed over the five effectors.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Allocation {
    /// The paper's weighted pseudo-inverse; the result is clipped to the
    /// position limits.
    PseudoInverse,
    /// The pseudo-inverse, then effectors beyond a limit are fixed at it
    /// and the rest of the demand is redistributed over the others
    /// (cascaded generalised inverse, up to five passes).
    Redistributed,
}

/// The sliding-mode gains (paper's Table 2), per channel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SmcGains {
    /// Outer-loop surface constants k_a (α, β, μ), 1/s.
    pub k_outer: [f64; 3],
    /// Outer-loop switching gains k′_a, rad/s.
    pub k_outer_switch: [f64; 3],
    /// Inner-loop surface constants k_c (p, q, r), 1/s.
    pub k_inner: [f64; 3],
    /// Inner-loop switching gains k′_c, rad/s².
    pub k_inner_switch: [f64; 3],
    /// Half-width b of the saturation function's linear band (0.05).
    pub boundary: f64,
}

impl SmcGains {
    /// Table 2, cobra manoeuvre.
    pub const COBRA: Self = Self {
        k_outer: [0.01, 0.01, 0.01],
        k_outer_switch: [0.1, 0.1, 0.1],
        k_inner: [0.05, 0.01, 0.05],
        k_inner_switch: [1.5, 1.0, 1.5],
        boundary: 0.05,
    };

    /// Table 2, Herbst manoeuvre: the cobra's gains but k_α = 0.05.
    pub const HERBST: Self = Self {
        k_outer: [0.05, 0.01, 0.01],
        ..Self::COBRA
    };

    /// Closed-loop time constants and poles of every channel in the linear
    /// band of `sat` (eqs. 61–62).
    pub fn time_constants(&self) -> TimeConstants {
        let b = self.boundary;
        let (outer, outer_poles) = channel_poles(&self.k_outer, &self.k_outer_switch, b);
        let (inner, inner_poles) = channel_poles(&self.k_inner, &self.k_inner_switch, b);
        TimeConstants {
            outer,
            inner,
            outer_poles,
            inner_poles,
        }
    }

    fn validate(&self) -> Result<(), SmcError> {
        let all = self
            .k_outer
            .iter()
            .chain(self.k_outer_switch.iter())
            .chain(self.k_inner.iter())
            .chain(self.k_inner_switch.iter());
        for g in all {
            if !g.is_finite() || *g <= 0.0 {
                return Err(SmcError::InvalidConfig);
            }
        }
        if !self.boundary.is_finite() || self.boundary <= 0.0 {
            return Err(SmcError::InvalidConfig);
        }
        Ok(())
    }
}

/// Time constants `τ = 2/(k + k′/b)` (the paper's `1/(ζ ω_n)`) and the
/// poles `(−k, −k′/b)` of each channel's error dynamics, eq. 62.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeConstants {
    /// Outer loop (α, β, μ), s.
    pub outer: [f64; 3],
    /// Inner loop (p, q, r), s.
    pub inner: [f64; 3],
    /// Outer-loop poles, 1/s.
    pub outer_poles: [[f64; 2]; 3],
    /// Inner-loop poles, 1/s.
    pub inner_poles: [[f64; 2]; 3],
}

/// Everything the controller is configured with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SmcConfig {
    /// Sliding-mode gains.
    pub gains: SmcGains,
    /// Design model.
    pub variant: SmcVariant,
    /// Allocation scheme.
    pub allocation: Allocation,
    /// Diagonal allocation weights W (δe, δa, δr, δp, δy); all 1 is the
    /// paper's pseudo-inverse.
    pub weights: [f64; 5],
    /// Position limits the commands are kept within (δe, δa, δr, δp, δy).
    pub limits: [ActuatorLimits; 5],
    /// Time constant of the filter on the commanded-rate derivative ω̇_d, s.
    pub rate_filter_tau: f64,
}

impl SmcConfig {
    /// The paper's controller: `gains`, `variant`, plain pseudo-inverse,
    /// the limits of [`ActuatorSetLimits::PAPER`], ω̇_d filtered at 0.02 s.
    pub fn paper(gains: SmcGains, variant: SmcVariant) -> Self {
        Self {
            gains,
            variant,
            allocation: Allocation::PseudoInverse,
            weights: [1.0; 5],
            limits: ActuatorSetLimits::PAPER.closed_loop(),
            rate_filter_tau: 0.02,
        }
    }

    fn validate(&self) -> Result<(), SmcError> {
        self.gains.validate()?;
        if self.weights.iter().any(|w| !w.is_finite() || *w <= 0.0) {
            return Err(SmcError::InvalidConfig);
        }
        for l in self.limits.iter() {
            if !(l.min.is_finite() && l.max.is_finite()) || l.min > l.max {
                return Err(SmcError::InvalidConfig);
            }
        }
        if !self.rate_filter_tau.is_finite() || self.rate_filter_tau < 0.0 {
            return Err(SmcError::InvalidConfig);
        }
        Ok(())
    }
}

/// The five closed-loop effectors' deflections, rad.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Deflections {
    /// Stabilator δe.
    pub elevator: f64,
    /// Aileron δa.
    pub aileron: f64,
    /// Rudder δr.
    pub rudder: f64,
    /// Pitch thrust vector δp.
    pub pitch_vector: f64,
    /// Yaw thrust vector δy.
    pub yaw_vector: f64,
}

impl Deflections {
    /// As an array in allocation order (δe, δa, δr, δp, δy).
    pub fn to_array(&self) -> [f64; 5] {
        [
            self.elevator,
            self.aileron,
            self.rudder,
            self.pitch_vector,
            self.yaw_vector,
        ]
    }

    /// From an array in allocation order.
    pub fn from_array(a: &[f64; 5]) -> Self {
        let [elevator, aileron, rudder, pitch_vector, yaw_vector] = *a;
        Self {
            elevator,
            aileron,
            rudder,
            pitch_vector,
            yaw_vector,
        }
    }

    /// The aerodynamic surfaces.
    pub fn surfaces(&self) -> Surfaces {
        Surfaces {
            elevator: self.elevator,
            aileron: self.aileron,
            rudder: self.rudder,
        }
    }
}

/// Full-state feedback, in the frame fixed at o (as the paper assumes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measurements {
    /// Velocity of o relative to the air, body axes (u, v, w), m/s.
    pub velocity: [f64; 3],
    /// Body rates (p, q, r), rad/s.
    pub rates: [f64; 3],
    /// The local vertical (down) in body axes, a unit vector:
    /// `(−sin θ, sin φ cos θ, cos φ cos θ)` ([`down_from_euler`]); it has
    /// no singularity at θ = ±90°.
    pub down: [f64; 3],
    /// Geometric altitude, m (for the atmosphere).
    pub altitude: f64,
    /// Current positions of the five closed-loop effectors.
    pub deflections: Deflections,
    /// Current throttle position, 0…1.
    pub throttle: f64,
}

/// The local vertical in body axes from the roll and pitch angles.
pub fn down_from_euler(roll: f64, pitch: f64) -> [f64; 3] {
    let (sp, cp) = (libm::sin(pitch), libm::cos(pitch));
    [-sp, libm::sin(roll) * cp, libm::cos(roll) * cp]
}

/// Commanded wind-axis angles and their rates (the manoeuvre profile).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Commands {
    /// α_d, rad.
    pub alpha: f64,
    /// β_d, rad.
    pub beta: f64,
    /// μ_d (velocity-axis bank), rad.
    pub mu: f64,
    /// α̇_d, rad/s.
    pub alpha_dot: f64,
    /// β̇_d, rad/s.
    pub beta_dot: f64,
    /// μ̇_d, rad/s.
    pub mu_dot: f64,
}

/// The controller's model of the aircraft.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlModel {
    /// Aerodynamic model (nominal data, normally).
    pub aero: FighterAero,
    /// Engines and thrust vectoring.
    pub propulsion: Propulsion,
    /// Mass, inertia about o, CG.
    pub mass: MassProperties,
}

impl ControlModel {
    /// The paper's nominal aerodynamics and propulsion with the mass
    /// properties the controller assumes.
    pub fn paper(mass: MassProperties) -> Self {
        ControlModel {
            aero: FighterAero::PAPER,
            propulsion: Propulsion::PAPER,
            mass,
        }
    }
}

/// Airspeed and wind-axis angles of a velocity with an attitude.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WindState {
    /// Airspeed V, m/s.
    pub airspeed: f64,
    /// Angle of attack α, rad.
    pub alpha: f64,
    /// Sideslip β, rad.
    pub beta: f64,
    /// Velocity-axis bank μ, rad.
    pub mu: f64,
    /// Flight-path angle γ, rad.
    pub gamma: f64,
}

/// Airspeed, α, β, μ and γ of body-axis velocity `velocity` with local
/// vertical `down` (body axes): `sin γ = −x_w·d`, `cos γ sin μ = y_w·d`,
/// `cos γ cos μ = z_w·d` with `x_w, y_w, z_w` the wind axes in body axes.
pub fn wind_state(velocity: &[f64; 3], down: &[f64; 3]) -> Result<WindState, SmcError> {
    let [u, v, w] = *velocity;
    let airspeed = libm::sqrt(u * u + v * v + w * w);
    if !airspeed.is_finite() || down.iter().any(|d| !d.is_finite()) {
        return Err(SmcError::NonFinite);
    }
    if airspeed < MIN_AIRSPEED {
        return Err(SmcError::LowAirspeed);
    }
    let alpha = libm::atan2(w, u);
    let beta = libm::asin(saturate(v / airspeed, -1.0, 1.0));
    let [xw, yw, zw] = wind_axes(alpha, beta);
    let sin_gamma = -dot(&xw, down);
    let gamma = libm::asin(saturate(sin_gamma, -1.0, 1.0));
    let mu = libm::atan2(dot(&yw, down), dot(&zw, down));
    Ok(WindState {
        airspeed,
        alpha,
        beta,
        mu,
        gamma,
    })
}

/// The wind axes' unit vectors in body axes (rows of the body-to-wind
/// matrix of the paper's Appendix B).
fn wind_axes(alpha: f64, beta: f64) -> [[f64; 3]; 3] {
    let (sa, ca) = (libm::sin(alpha), libm::cos(alpha));
    let (sb, cb) = (libm::sin(beta), libm::cos(beta));
    [
        [ca * cb, sb, sa * cb],
        [-ca * sb, cb, -sa * sb],
        [-sa, 0.0, ca],
    ]
}

/// Below this airspeed the wind-axis kinematics are not used, m/s.
pub const MIN_AIRSPEED: f64 = 1.0;
/// Smallest |cos β| and cos γ the kinematics accept.
const MIN_COS: f64 = 1e-3;

/// The controller's prediction of the wind-axis rates at one measurement:
/// the angles `a`, `A(α, β)` and the drift `F_a` of `ȧ = A ω + F_a`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OuterModel {
    /// The variant's wind state (at o, or at the CG for `Accurate`).
    pub wind: WindState,
    /// A(α, β).
    pub a_matrix: Mat3,
    /// F_a = (F_α, F_β, F_μ), rad/s.
    pub drift: Vec3,
}

impl OuterModel {
    /// `A ω + F_a`: the predicted (α̇, β̇, μ̇).
    pub fn rates(&self, omega: &Vec3) -> Vec3 {
        let aw = mat_vec(&self.a_matrix, omega);
        [
            aw[0] + self.drift[0],
            aw[1] + self.drift[1],
            aw[2] + self.drift[2],
        ]
    }
}

/// Intermediate quantities of the last successful step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SmcDiagnostics {
    /// The variant's wind state.
    pub wind: WindState,
    /// Outer-loop errors a_d − a, rad.
    pub outer_error: [f64; 3],
    /// Outer sliding surfaces S_a.
    pub outer_surface: [f64; 3],
    /// Commanded body rates ω_d, rad/s.
    pub rate_command: [f64; 3],
    /// Their filtered derivative ω̇_d, rad/s².
    pub rate_command_dot: [f64; 3],
    /// Inner sliding surfaces S_c.
    pub inner_surface: [f64; 3],
    /// Moment demand d = I ν + ω × Iω − M_free, N m.
    pub moment_demand: [f64; 3],
    /// Control effectiveness G (3×5), N m/rad.
    pub effectiveness: [[f64; 5]; 3],
    /// The allocation before clipping to the limits, rad.
    pub unconstrained: [f64; 5],
    /// Thrust used, N.
    pub thrust: f64,
    /// Dynamic pressure, Pa.
    pub dynamic_pressure: f64,
}

/// Why a controller step failed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SmcError {
    /// A gain, weight or limit is invalid.
    InvalidConfig,
    /// A measurement or command is NaN or infinite.
    NonFinite,
    /// The step is not positive.
    NonPositiveStep,
    /// The airspeed is below [`MIN_AIRSPEED`].
    LowAirspeed,
    /// |β| or |γ| too close to 90°: the wind-axis kinematics are singular.
    SingularKinematics,
    /// The effectors have no authority (no dynamic pressure, no thrust).
    NoControlPower,
    /// The inertia matrix is singular.
    SingularInertia,
    /// The altitude is outside the atmosphere model.
    Atmosphere(AtmosphereError),
    /// The aerodynamic model failed.
    Aero(FighterAeroError),
}

impl_display! {
    SmcError,
    InvalidConfig => "invalid sliding-mode configuration",
    NonFinite => "non-finite measurement or command",
    NonPositiveStep => "controller step must be positive",
    LowAirspeed => "airspeed too low for the wind-axis kinematics",
    SingularKinematics => "sideslip or flight-path angle near 90 deg",
    NoControlPower => "the effectors have no control power",
    SingularInertia => "singular inertia matrix",
    Atmosphere(e) => "atmosphere: {e}",
    Aero(e) => "aerodynamics: {e}",
}

/// Per channel of one loop in the linear band of `sat`: the time constant
/// `2 / (k + k_s/b)` and the poles `[−k, −k_s/b]`.
fn channel_poles(k: &[f64; 3], k_switch: &[f64; 3], b: f64) -> ([f64; 3], [[f64; 2]; 3]) {
    let (mut time, mut poles) = ([0.0; 3], [[0.0; 2]; 3]);
    for ((t, p), (k, ks)) in time
        .iter_mut()
        .zip(poles.iter_mut())
        .zip(k.iter().zip(k_switch))
    {
        *t = 2.0 / (k + ks / b);
        *p = [-k, -ks / b];
    }
    (time, poles)
}

/// The integral sliding-mode law of one loop (eqs. 53–59), per channel:
/// the error `e`'s integral advances by `e dt`, the surface is
/// `s = e + k ∫e`, the output `feedforward + k e + k_s sat(s, b) − drift`
/// (`[k, k_s, drift]` per channel). Returns (surface, output).
fn sliding_law(
    integral: &mut [f64; 3],
    error: &[f64; 3],
    feedforward: &[f64; 3],
    [k, k_switch, drift]: [&[f64; 3]; 3],
    boundary: f64,
    dt: f64,
) -> ([f64; 3], [f64; 3]) {
    let mut surface = [0.0; 3];
    let mut output = [0.0; 3];
    for ((o, si), (ii, (e, (ff, ((k, ks), d))))) in output.iter_mut().zip(surface.iter_mut()).zip(
        integral.iter_mut().zip(
            error
                .iter()
                .zip(feedforward.iter().zip(k.iter().zip(k_switch).zip(drift))),
        ),
    ) {
        *ii += e * dt;
        *si = e + k * *ii;
        *o = ff + k * e + ks * sat(*si, boundary) - d;
    }
    (surface, output)
}

/// sat(S/b): linear in the band ±b, ±1 outside.
pub fn sat(s: f64, boundary: f64) -> f64 {
    saturate(s / boundary, -1.0, 1.0)
}

/// The loads, frames and effectiveness the controller derives from one
/// measurement with its model.
struct Plant {
    outer: OuterModel,
    inertia: [[f64; 3]; 3],
    free_moment: [f64; 3],
    effectiveness: [[f64; 5]; 3],
    thrust: f64,
    dynamic_pressure: f64,
}

/// The model's loads at o for one measurement: what every variant starts
/// from.
struct LoadsAtO {
    /// Wind state at o.
    at_o: WindState,
    /// Gravity, m/s².
    gravity: f64,
    /// Dynamic pressure, Pa.
    qbar: f64,
    /// Thrust, N.
    thrust: f64,
    /// Aerodynamic loads at the measured deflections.
    aero_now: Loads,
    /// The total force at the measured deflections, N.
    force: [f64; 3],
    /// The moment with every effector at zero (thrust unvectored), N m.
    free_moment: [f64; 3],
    /// The thrust's loads, unvectored.
    thrust_free: Loads,
}

fn loads_at_o(meas: &Measurements, model: &ControlModel) -> Result<LoadsAtO, SmcError> {
    let at_o = wind_state(&meas.velocity, &meas.down)?;
    let atmosphere = us1976(meas.altitude).map_err(SmcError::Atmosphere)?;
    let qbar = atmosphere.dynamic_pressure(at_o.airspeed);
    let mach = atmosphere.mach(at_o.airspeed);
    let thrust = model.propulsion.thrust(meas.throttle, &atmosphere, mach);
    let state = AeroState {
        alpha: at_o.alpha,
        beta: at_o.beta,
        airspeed: at_o.airspeed,
        rates: meas.rates,
        alpha_dot: 0.0,
    };
    let d = &meas.deflections;
    let aero_now = model
        .aero
        .loads(&state, &d.surfaces(), qbar)
        .map_err(SmcError::Aero)?;
    let aero_free = model
        .aero
        .loads(&state, &Surfaces::default(), qbar)
        .map_err(SmcError::Aero)?;
    let thrust_now = model.propulsion.loads(thrust, d.pitch_vector, d.yaw_vector);
    let thrust_free = model.propulsion.loads(thrust, 0.0, 0.0);
    Ok(LoadsAtO {
        at_o,
        gravity: atmosphere.gravity_m_s2,
        qbar,
        thrust,
        aero_now,
        force: aero_now.plus(&thrust_now).force,
        free_moment: aero_free.plus(&thrust_free).moment,
        thrust_free,
    })
}

/// Control effectiveness G about o (rows l, m, n; columns δe, δa, δr, δp,
/// δy), thrust vectoring linearised at 0.
fn effectiveness_at_o(
    model: &ControlModel,
    at_o: &WindState,
    qbar: f64,
    thrust: f64,
) -> [[f64; 5]; 3] {
    let geo = &model.aero.geometry;
    let cd = model.aero.control_derivatives(at_o.alpha, at_o.beta);
    let qsb = qbar * geo.s_ref * geo.b_ref;
    let qsc = qbar * geo.s_ref * geo.c_ref;
    let xn = model.propulsion.nozzle_x;
    let zn = model.propulsion.nozzle_z;
    [
        [0.0, qsb * cd.cl_da, qsb * cd.cl_dr, 0.0, -zn * thrust],
        [qsc * cd.cm_de, 0.0, 0.0, xn * thrust, 0.0],
        [0.0, qsb * cd.cn_da, qsb * cd.cn_dr, 0.0, xn * thrust],
    ]
}

/// The outer-loop kinematics (ȧ = A ω + F_a) at the variant's velocity.
fn outer_kinematics(
    velocity: &[f64; 3],
    down: &[f64; 3],
    force: &[f64; 3],
    mass: f64,
    gravity: f64,
) -> Result<OuterModel, SmcError> {
    let wind = wind_state(velocity, down)?;
    let (sa, ca) = (libm::sin(wind.alpha), libm::cos(wind.alpha));
    let cb = libm::cos(wind.beta);
    let cg = libm::cos(wind.gamma);
    if libm::fabs(cb) < MIN_COS || cg < MIN_COS {
        return Err(SmcError::SingularKinematics);
    }
    let tb = libm::tan(wind.beta);
    let tg = libm::tan(wind.gamma);
    let axes = wind_axes(wind.alpha, wind.beta);
    let fw = mat_vec(&axes, force);
    let (fyw, fzw) = (fw[1], fw[2]);
    let v = wind.airspeed;
    let mv = mass * v;
    let (smu, cmu) = (libm::sin(wind.mu), libm::cos(wind.mu));
    let drift = [
        (fzw + mass * gravity * cg * cmu) / (mv * cb),
        (fyw + mass * gravity * cg * smu) / mv,
        -fzw * (tg * smu + tb) / mv + fyw * tg * cmu / mv - gravity / v * cg * cmu * tb,
    ];
    let a_matrix = [
        [-ca * tb, 1.0, -sa * tb],
        [sa, 0.0, -ca],
        [ca / cb, 0.0, sa / cb],
    ];
    Ok(OuterModel {
        wind,
        a_matrix,
        drift,
    })
}

/// The loads, frames and effectiveness of `variant` for one measurement:
/// the loads at o, then the variant's reference point (o, or the CG with
/// the ad-hoc weight moment, or the CG's velocity and moments for the
/// accurate one), then the outer-loop kinematics.
fn evaluate(
    variant: SmcVariant,
    meas: &Measurements,
    model: &ControlModel,
) -> Result<Plant, SmcError> {
    let mass = model.mass.mass;
    if !(mass.is_finite() && mass > 0.0) {
        return Err(SmcError::InvalidConfig);
    }
    let r = match variant {
        SmcVariant::Nominal => [0.0; 3],
        SmcVariant::AdHoc | SmcVariant::Accurate => model.mass.cg,
    };
    let inertia = match variant {
        SmcVariant::Nominal | SmcVariant::AdHoc => model.mass.inertia,
        SmcVariant::Accurate => model.mass.inertia_about_cg(),
    };
    let omega = meas.rates;
    let o = loads_at_o(meas, model)?;
    let thrust = o.thrust;
    let mut g = effectiveness_at_o(model, &o.at_o, o.qbar, thrust);
    let mut free_moment = o.free_moment;
    let gravity = o.gravity;
    let weight = [
        mass * gravity * meas.down[0],
        mass * gravity * meas.down[1],
        mass * gravity * meas.down[2],
    ];
    let velocity = match variant {
        SmcVariant::Nominal | SmcVariant::AdHoc => meas.velocity,
        SmcVariant::Accurate => {
            let wr = cross(&omega, &r);
            [
                meas.velocity[0] + wr[0],
                meas.velocity[1] + wr[1],
                meas.velocity[2] + wr[2],
            ]
        }
    };
    match variant {
        SmcVariant::Nominal => {}
        SmcVariant::AdHoc => {
            let m_g = cross(&r, &weight);
            for (m, x) in free_moment.iter_mut().zip(m_g.iter()) {
                *m += x;
            }
        }
        SmcVariant::Accurate => {
            // Moments about the CG: M_o − r × F (controls change moments
            // only: the force at the measured surfaces, thrust unvectored).
            let f_free = o.aero_now.plus(&o.thrust_free).force;
            let transfer = cross(&r, &f_free);
            for (m, x) in free_moment.iter_mut().zip(transfer.iter()) {
                *m -= x;
            }
            // Vectoring columns: − r × ∂F_T/∂δ.
            let dp = cross(&r, &[0.0, 0.0, -thrust]);
            let dy = cross(&r, &[0.0, thrust, 0.0]);
            for (row, (p, y)) in g.iter_mut().zip(dp.iter().zip(dy.iter())) {
                row[3] -= p;
                row[4] -= y;
            }
        }
    }
    Ok(Plant {
        outer: outer_kinematics(&velocity, &meas.down, &o.force, mass, gravity)?,
        inertia,
        free_moment,
        effectiveness: g,
        thrust,
        dynamic_pressure: o.qbar,
    })
}

/// The outer-loop model (`ȧ = A ω + F_a`) a variant's controller uses at
/// one measurement; exposed to check it against a simulation.
pub fn outer_model(
    variant: SmcVariant,
    meas: &Measurements,
    model: &ControlModel,
) -> Result<OuterModel, SmcError> {
    evaluate(variant, meas, model).map(|p| p.outer)
}

/// The body rates that give wind-axis rates `y` (= ȧ − F_a): A⁻¹ y in
/// closed form through the stability-axis rates
/// (`p_s = y_μ cos β`, `r_s = −y_β`, `q = y_α + y_μ sin β`).
fn rates_from_wind(alpha: f64, beta: f64, y: &[f64; 3]) -> [f64; 3] {
    let (sa, ca) = (libm::sin(alpha), libm::cos(alpha));
    let ps = y[2] * libm::cos(beta);
    let rs = -y[1];
    let q = y[0] + y[2] * libm::sin(beta);
    [ps * ca - rs * sa, q, ps * sa + rs * ca]
}

/// The columns of G (one per effector).
fn columns(g: &[[f64; 5]; 3]) -> [[f64; 3]; 5] {
    let [r0, r1, r2] = g;
    let mut c = [[0.0; 3]; 5];
    for (col, ((a, b), d)) in c.iter_mut().zip(r0.iter().zip(r1.iter()).zip(r2.iter())) {
        *col = [*a, *b, *d];
    }
    c
}

/// Weighted damped pseudo-inverse over the effectors in `free`:
/// `δ = W Gᵀ (G W Gᵀ + λ E)⁻¹ d`, `λ = 1e-9 tr(G W Gᵀ)`.
fn allocate(
    cols: &[[f64; 3]; 5],
    weights: &[f64; 5],
    free: &[bool; 5],
    demand: &[f64; 3],
) -> Result<[f64; 5], SmcError> {
    let mut h = [[0.0; 3]; 3];
    for ((col, w), f) in cols.iter().zip(weights.iter()).zip(free.iter()) {
        if *f {
            for (hrow, ci) in h.iter_mut().zip(col.iter()) {
                for (hij, cj) in hrow.iter_mut().zip(col.iter()) {
                    *hij += ci * w * cj;
                }
            }
        }
    }
    let trace = h[0][0] + h[1][1] + h[2][2];
    if !(trace.is_finite() && trace > 1e-12) {
        return Err(SmcError::NoControlPower);
    }
    let lambda = 1e-9 * trace;
    h[0][0] += lambda;
    h[1][1] += lambda;
    h[2][2] += lambda;
    let hinv = inverse3(&h).ok_or(SmcError::NoControlPower)?;
    let y = mat_vec(&hinv, demand);
    let mut out = [0.0; 5];
    for ((o, col), (w, f)) in out
        .iter_mut()
        .zip(cols.iter())
        .zip(weights.iter().zip(free.iter()))
    {
        if *f {
            *o = w * dot(col, &y);
        }
    }
    Ok(out)
}

/// The outer loop's results at one step.
struct OuterStep {
    error: [f64; 3],
    integral: [f64; 3],
    surface: [f64; 3],
    rate_command: [f64; 3],
}

/// The inner loop's results at one step.
struct InnerStep {
    integral: [f64; 3],
    surface: [f64; 3],
    nu: [f64; 3],
}

/// Every input finite and the step positive.
fn check_inputs(meas: &Measurements, cmd: &Commands, dt: f64) -> Result<(), SmcError> {
    let numbers = [
        cmd.alpha,
        cmd.beta,
        cmd.mu,
        cmd.alpha_dot,
        cmd.beta_dot,
        cmd.mu_dot,
        meas.altitude,
        meas.throttle,
        dt,
    ];
    let vectors = meas
        .velocity
        .iter()
        .chain(meas.rates.iter())
        .chain(meas.down.iter());
    let deflections = meas.deflections.to_array();
    if numbers
        .iter()
        .chain(vectors)
        .chain(deflections.iter())
        .any(|x| !x.is_finite())
    {
        return Err(SmcError::NonFinite);
    }
    if dt <= 0.0 {
        return Err(SmcError::NonPositiveStep);
    }
    Ok(())
}

/// The moment demand I ν + ω × I ω − M_free.
fn moment_demand(plant: &Plant, nu: &[f64; 3], omega: &[f64; 3]) -> Result<[f64; 3], SmcError> {
    if inverse3(&plant.inertia).is_none() {
        return Err(SmcError::SingularInertia);
    }
    let i_nu = mat_vec(&plant.inertia, nu);
    let i_omega = mat_vec(&plant.inertia, omega);
    let gyro = cross(omega, &i_omega);
    Ok([
        i_nu[0] + gyro[0] - plant.free_moment[0],
        i_nu[1] + gyro[1] - plant.free_moment[1],
        i_nu[2] + gyro[2] - plant.free_moment[2],
    ])
}

/// The deflections for a moment demand: the unconstrained allocation, and
/// the one within the limits (redistributed over the effectors still free
/// when configured, then saturated).
fn allocate_within_limits(
    cfg: &SmcConfig,
    cols: &[[f64; 3]; 5],
    demand: &[f64; 3],
) -> Result<([f64; 5], [f64; 5]), SmcError> {
    let mut free = [true; 5];
    let unconstrained = allocate(cols, &cfg.weights, &free, demand)?;
    let mut delta = unconstrained;
    if cfg.allocation == Allocation::Redistributed {
        let mut fixed = [0.0; 5];
        let mut remaining = *demand;
        for _ in 0..5 {
            let trial = allocate(cols, &cfg.weights, &free, &remaining)?;
            let mut violated = false;
            for ((t, (l, col)), (f, fx)) in trial
                .iter()
                .zip(cfg.limits.iter().zip(cols.iter()))
                .zip(free.iter_mut().zip(fixed.iter_mut()))
            {
                if *f && (*t > l.max || *t < l.min) {
                    violated = true;
                    *f = false;
                    *fx = saturate(*t, l.min, l.max);
                    for (rem, c) in remaining.iter_mut().zip(col.iter()) {
                        *rem -= c * *fx;
                    }
                }
            }
            for ((d, t), (f, fx)) in delta
                .iter_mut()
                .zip(trial.iter())
                .zip(free.iter().zip(fixed.iter()))
            {
                *d = if *f { *t } else { *fx };
            }
            if !violated || !free.iter().any(|f| *f) {
                break;
            }
        }
    }
    for (d, l) in delta.iter_mut().zip(cfg.limits.iter()) {
        *d = saturate(*d, l.min, l.max);
    }
    if delta.iter().any(|d| !d.is_finite()) {
        return Err(SmcError::NonFinite);
    }
    Ok((unconstrained, delta))
}

/// The cascaded sliding-mode controller.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Smc {
    config: SmcConfig,
    outer_integral: [f64; 3],
    inner_integral: [f64; 3],
    previous_rate_command: Option<[f64; 3]>,
    rate_command_dot: [f64; 3],
    diagnostics: SmcDiagnostics,
}

impl Smc {
    /// A controller at rest (integrals zero).
    pub fn new(config: SmcConfig) -> Result<Self, SmcError> {
        config.validate()?;
        Ok(Self {
            config,
            outer_integral: [0.0; 3],
            inner_integral: [0.0; 3],
            previous_rate_command: None,
            rate_command_dot: [0.0; 3],
            diagnostics: SmcDiagnostics::default(),
        })
    }

    /// The configuration.
    pub fn config(&self) -> &SmcConfig {
        &self.config
    }

    /// The intermediate quantities of the last successful step.
    pub fn diagnostics(&self) -> &SmcDiagnostics {
        &self.diagnostics
    }

    /// Zero the integrals and forget the rate-command history.
    pub fn reset(&mut self) {
        self.outer_integral = [0.0; 3];
        self.inner_integral = [0.0; 3];
        self.previous_rate_command = None;
        self.rate_command_dot = [0.0; 3];
    }

    /// One control step of length `dt`: measurements and commands in,
    /// deflection commands (within the configured limits) out. The stages:
    /// [`check_inputs`], the model's loads and kinematics ([`evaluate`]),
    /// the outer loop (eqs. 53–56), the filtered rate-command derivative,
    /// the inner loop (eqs. 57–59), the moment demand, the allocation; the
    /// controller's state changes only when every stage succeeded.
    pub fn step(
        &mut self,
        meas: &Measurements,
        cmd: &Commands,
        model: &ControlModel,
        dt: f64,
    ) -> Result<Deflections, SmcError> {
        check_inputs(meas, cmd, dt)?;
        let cfg = &self.config;
        let plant = evaluate(cfg.variant, meas, model)?;
        let wind = plant.outer.wind;
        let outer = self.outer_loop(&plant.outer, cmd, dt);
        let rate_command_dot = self.rate_command_dot(&outer.rate_command, dt);
        let inner = self.inner_loop(&outer.rate_command, &rate_command_dot, &meas.rates, dt);
        let demand = moment_demand(&plant, &inner.nu, &meas.rates)?;
        let g = &plant.effectiveness;
        let (unconstrained, delta) = allocate_within_limits(cfg, &columns(g), &demand)?;

        // Commit.
        self.outer_integral = outer.integral;
        self.inner_integral = inner.integral;
        self.previous_rate_command = Some(outer.rate_command);
        self.rate_command_dot = rate_command_dot;
        self.diagnostics = SmcDiagnostics {
            wind,
            outer_error: outer.error,
            outer_surface: outer.surface,
            rate_command: outer.rate_command,
            rate_command_dot,
            inner_surface: inner.surface,
            moment_demand: demand,
            effectiveness: *g,
            unconstrained,
            thrust: plant.thrust,
            dynamic_pressure: plant.dynamic_pressure,
        };
        Ok(Deflections::from_array(&delta))
    }

    /// The outer loop, eqs. 53–56: errors of (α, β, μ), their integrals
    /// and sliding surfaces, and the body-rate command.
    fn outer_loop(&self, outer: &OuterModel, cmd: &Commands, dt: f64) -> OuterStep {
        let gains = &self.config.gains;
        let b = gains.boundary;
        let wind = outer.wind;
        let error = [
            cmd.alpha - wind.alpha,
            cmd.beta - wind.beta,
            wrap(cmd.mu - wind.mu),
        ];
        let a_d_dot = [cmd.alpha_dot, cmd.beta_dot, cmd.mu_dot];
        let mut integral = self.outer_integral;
        let (surface, y) = sliding_law(
            &mut integral,
            &error,
            &a_d_dot,
            [&gains.k_outer, &gains.k_outer_switch, &outer.drift],
            b,
            dt,
        );
        OuterStep {
            error,
            integral,
            surface,
            rate_command: rates_from_wind(wind.alpha, wind.beta, &y),
        }
    }

    /// ω̇_d: backward difference of the rate command through a first-order
    /// filter (zero until a previous command exists).
    fn rate_command_dot(&self, rate_command: &[f64; 3], dt: f64) -> [f64; 3] {
        let mut rate_command_dot = self.rate_command_dot;
        if let Some(prev) = self.previous_rate_command {
            let blend = dt / (self.config.rate_filter_tau + dt);
            for (d, (now, before)) in rate_command_dot
                .iter_mut()
                .zip(rate_command.iter().zip(prev.iter()))
            {
                let raw = (now - before) / dt;
                *d += blend * (raw - *d);
            }
        }
        rate_command_dot
    }

    /// The inner loop, eqs. 57–59: rate errors, their integrals and sliding
    /// surfaces, and the commanded angular acceleration ν.
    fn inner_loop(
        &self,
        rate_command: &[f64; 3],
        rate_command_dot: &[f64; 3],
        omega: &[f64; 3],
        dt: f64,
    ) -> InnerStep {
        let gains = &self.config.gains;
        let b = gains.boundary;
        let mut error = [0.0; 3];
        for (e, (wc, w)) in error.iter_mut().zip(rate_command.iter().zip(omega)) {
            *e = wc - w;
        }
        let mut integral = self.inner_integral;
        let (surface, nu) = sliding_law(
            &mut integral,
            &error,
            rate_command_dot,
            [&gains.k_inner, &gains.k_inner_switch, &[0.0; 3]],
            b,
            dt,
        );
        InnerStep {
            integral,
            surface,
            nu,
        }
    }
}
