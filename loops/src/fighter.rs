//! Seed 001's plant, the one fighter of the tree: the generated
//! variable-mass model `kanegen_kernels::aircraft_ejection` (body axes at
//! the reference point o in the plane of symmetry, quaternion attitude)
//! with `kanegen_flight`'s aerodynamics and thrust, on the state of
//! `kanegen_flight::attitude`, whose array is the kernels' `[q; u]`. The
//! kernels' `rhs` gives the whole state's rate — the position's and the
//! Euler parameters' (ė = ½ e ⊗ ω, regular through θ = 90°, which the
//! cobra passes) and the accelerations with the current mass properties;
//! [`rk4`] steps it and renormalises the quaternion with the kernel
//! `normalized_q`; `impulse_response` gives the jump of the speeds when
//! the port store leaves ([`fire_store`]). The scenarios
//! (`kanegen simulate cobra|herbst`) and the flight tests fly it, and
//! summarise their runs with [`summarise`].

use crate::{nan_max as max, RunError};
use kanegen_flight::actuators::{ActuatorSetLimits, EffectorPositions};
use kanegen_flight::atmosphere::us1976;
use kanegen_flight::attitude::{quat_from_euler, wrap, State, STATE_LEN};
use kanegen_flight::fighter_aero::{
    trim_level_flight, AeroState, AeroUncertainty, FighterAero, MassProperties, Propulsion,
    Surfaces, Trim, TrimError,
};
use kanegen_flight::manoeuvres::Reference;
use kanegen_flight::smc::{Deflections, Measurements};
use kanegen_kernels::aircraft_ejection as plant_kernels;

/// The port store: position of its port from o, m.
pub const STORE_POSITION: [f64; 3] = [0.0, -1.76, 0.45];
/// Its ejection velocity relative to the aircraft, body axes, m/s.
pub const STORE_VELOCITY: [f64; 3] = [100.0, 0.0, 10.0];
/// Its mass, kg.
pub const STORE_MASS: f64 = 900.0;

/// The flying aircraft: aerodynamics (with the run's uncertainty),
/// propulsion and current mass properties.
#[derive(Clone, Copy, Debug)]
pub struct Aircraft {
    /// Aerodynamics.
    pub aero: FighterAero,
    /// Engine and thrust vectoring.
    pub propulsion: Propulsion,
    /// Current mass properties.
    pub mass: MassProperties,
}

impl Aircraft {
    /// The paper's aircraft with its ±10 % random aerodynamic uncertainty
    /// (`seed`) and the given mass properties: the "true" aircraft a run flies.
    pub fn uncertain(seed: u64, mass: MassProperties) -> Self {
        Aircraft {
            aero: FighterAero::PAPER.with_uncertainty(AeroUncertainty::random(seed, 0.10)),
            propulsion: Propulsion::PAPER,
            mass,
        }
    }
}

/// Altitude of the runs' trimmed start, m.
pub const TRIM_ALTITUDE: f64 = 3000.0;

/// The paper's aircraft trimmed in level flight at Mach 0.6 and
/// [`TRIM_ALTITUDE`] (α searched up to 25°): where every run starts.
pub fn trim() -> Result<Trim, TrimError> {
    const DEG: f64 = core::f64::consts::PI / 180.0;
    trim_level_flight(
        &FighterAero::PAPER,
        &Propulsion::PAPER,
        &MassProperties::PAPER,
        TRIM_ALTITUDE,
        0.6,
        25.0 * DEG,
    )
}

/// The state (heading north, wings level, at [`TRIM_ALTITUDE`]) and the
/// effector positions of the trimmed level flight `t`.
pub fn trimmed_start(t: &Trim) -> (State, EffectorPositions) {
    let s = State {
        pos: [0.0, 0.0, -TRIM_ALTITUDE],
        quat: quat_from_euler(0.0, t.alpha, 0.0),
        v: [
            t.airspeed * libm::cos(t.alpha),
            0.0,
            t.airspeed * libm::sin(t.alpha),
        ],
        w: [0.0; 3],
    };
    let e = EffectorPositions {
        elevator: t.elevator,
        throttle: t.throttle,
        ..EffectorPositions::default()
    };
    (s, e)
}

/// What the sliding-mode controller measures: the state itself and the
/// effectors' positions.
pub fn measurements(s: &State, eff: &EffectorPositions) -> Measurements {
    Measurements {
        velocity: s.v,
        rates: s.w,
        down: s.down(),
        altitude: s.altitude(),
        deflections: Deflections {
            elevator: eff.elevator,
            aileron: eff.aileron,
            rudder: eff.rudder,
            pitch_vector: eff.pitch_vector,
            yaw_vector: eff.yaw_vector,
        },
        throttle: eff.throttle,
    }
}

/// The kernel's `params`: mass properties, the store's port, gravity.
pub fn kernel_params(mass: &MassProperties, g: f64) -> [f64; plant_kernels::params::LEN] {
    use plant_kernels::params as k;
    let mut p = [0.0; k::LEN];
    let i = &mass.inertia;
    p[k::M] = mass.mass;
    p[k::XCG] = mass.cg[0];
    p[k::YCG] = mass.cg[1];
    p[k::ZCG] = mass.cg[2];
    p[k::IXX] = i[0][0];
    p[k::IYY] = i[1][1];
    p[k::IZZ] = i[2][2];
    p[k::IXY] = -i[0][1];
    p[k::IYZ] = -i[1][2];
    p[k::IXZ] = -i[0][2];
    p[k::XE] = STORE_POSITION[0];
    p[k::YE] = STORE_POSITION[1];
    p[k::ZE] = STORE_POSITION[2];
    p[k::G] = g;
    p
}

/// The kernel's `inputs`: loads at o, the store's relative velocity and
/// the mass rate (or, for `impulse_response`, the mass that leaves).
pub fn kernel_inputs(
    force: [f64; 3],
    moment: [f64; 3],
    dm: f64,
) -> [f64; plant_kernels::inputs::LEN] {
    use plant_kernels::inputs as k;
    let mut u = [0.0; k::LEN];
    u[k::X] = force[0];
    u[k::Y] = force[1];
    u[k::Z] = force[2];
    u[k::L] = moment[0];
    u[k::M] = moment[1];
    u[k::N] = moment[2];
    u[k::VRX] = STORE_VELOCITY[0];
    u[k::VRY] = STORE_VELOCITY[1];
    u[k::VRZ] = STORE_VELOCITY[2];
    u[k::DM] = dm;
    u
}

/// The kernels' coordinates (NED position of o, Euler parameters) and
/// speeds (body-axis velocity of o, body rates) of a state.
pub fn kernel_state(s: &State) -> ([f64; plant_kernels::q::LEN], [f64; plant_kernels::u::LEN]) {
    let [x, y, z] = s.pos;
    let [e0, e1, e2, e3] = s.quat;
    let ([u, v, w], [p, q, r]) = (s.v, s.w);
    ([x, y, z, e0, e1, e2, e3], [u, v, w, p, q, r])
}

/// The state's time derivative [q̇; u̇] (the kernels' `rhs`, in
/// [`State::to_array`]'s order), effectors held.
pub fn derivative(
    ac: &Aircraft,
    s: &State,
    eff: &EffectorPositions,
) -> Result<[f64; STATE_LEN], RunError> {
    let atm = us1976(s.altitude()).map_err(|_| RunError::Atmosphere)?;
    let speed = s.airspeed();
    let aero_state = AeroState {
        alpha: s.alpha(),
        beta: s.beta(),
        airspeed: speed,
        rates: s.w,
        alpha_dot: 0.0,
    };
    let surfaces = Surfaces {
        elevator: eff.elevator,
        aileron: eff.aileron,
        rudder: eff.rudder,
    };
    let aero = ac
        .aero
        .loads(&aero_state, &surfaces, atm.dynamic_pressure(speed))
        .map_err(|_| RunError::Aerodynamics)?;
    let thrust = ac.propulsion.thrust(eff.throttle, &atm, atm.mach(speed));
    let loads = aero.plus(
        &ac.propulsion
            .loads(thrust, eff.pitch_vector, eff.yaw_vector),
    );
    let (q, u) = kernel_state(s);
    Ok(plant_kernels::rhs(
        0.0,
        &q,
        &u,
        &kernel_params(&ac.mass, atm.gravity_m_s2),
        &[],
        &kernel_inputs(loads.force, loads.moment, 0.0),
    )?)
}

/// One RK4 step (`crate::integrate`) of the kernels' `rhs`, then the
/// quaternion renormalised by the kernel `normalized_q` (which reads only
/// `q`).
pub fn rk4(ac: &Aircraft, s: &State, eff: &EffectorPositions, dt: f64) -> Result<State, RunError> {
    let x = crate::integrate::rk4(
        |_, y| derivative(ac, &State::from_array(y), eff),
        0.0,
        dt,
        &s.to_array(),
    )?;
    let next = State::from_array(&x);
    let (q, u) = kernel_state(&next);
    let [x, y, z, e0, e1, e2, e3] = plant_kernels::normalized_q(
        0.0,
        &q,
        &u,
        &[0.0; plant_kernels::params::LEN],
        &[],
        &[0.0; plant_kernels::inputs::LEN],
    );
    Ok(State {
        pos: [x, y, z],
        quat: [e0, e1, e2, e3],
        ..next
    })
}

/// Eq. (52): the state just after the store (mass [`STORE_MASS`]) leaves
/// at time `t`, the jump of the speeds computed with the mass properties
/// before it leaves (`ac.mass`); the caller then removes the store's point
/// mass from the aircraft.
pub fn fire_store(ac: &Aircraft, s: &State, t: f64) -> Result<State, RunError> {
    let atm = us1976(s.altitude()).map_err(|_| RunError::Atmosphere)?;
    let (q, u) = kernel_state(s);
    let jump = plant_kernels::impulse_response(
        t,
        &q,
        &u,
        &kernel_params(&ac.mass, atm.gravity_m_s2),
        &[],
        &kernel_inputs([0.0; 3], [0.0; 3], -STORE_MASS),
    )?;
    let [j0, j1, j2, j3, j4, j5] = jump;
    let mut after = *s;
    for (v, j) in after.v.iter_mut().zip([j0, j1, j2]) {
        *v += j;
    }
    for (w, j) in after.w.iter_mut().zip([j3, j4, j5]) {
        *w += j;
    }
    Ok(after)
}

/// One recorded instant of a closed-loop run.
#[derive(Clone, Copy, Debug)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// The state.
    pub state: State,
    /// The reference.
    pub reference: Reference,
    /// Effector positions.
    pub effectors: EffectorPositions,
    /// Effector rates.
    pub rates: EffectorPositions,
    /// Velocity-axis bank μ measured by the controller, rad.
    pub mu: f64,
}

/// Figures of a run (the scenarios' tables and the flight tests' checks).
#[derive(Clone, Copy, Debug)]
pub struct Summary {
    /// Largest Euler pitch angle θ (≤ 90°), deg.
    pub max_pitch_deg: f64,
    /// Largest elevation of the nose in the initial heading's vertical
    /// plane, `atan2(−C31, C11)` (past 90° once the nose passes vertical):
    /// the cobra's measure, deg.
    pub max_nose_elevation_deg: f64,
    /// Largest α, deg.
    pub max_alpha_deg: f64,
    /// Largest |β|, deg.
    pub max_abs_beta_deg: f64,
    /// Change of the flight-path heading (unwrapped), deg.
    pub heading_change_deg: f64,
    /// Largest |α − α*|, deg.
    pub max_alpha_error_deg: f64,
    /// RMS of α − α*, deg.
    pub rms_alpha_error_deg: f64,
    /// Largest |μ − μ*|, deg.
    pub max_mu_error_deg: f64,
    /// Largest lateral deviation of the ground track from the initial line, m.
    pub max_lateral_deviation_m: f64,
    /// Smallest airspeed, m/s.
    pub min_airspeed: f64,
    /// Altitude at the end minus at the start, m.
    pub altitude_change: f64,
    /// Largest |δe|, deg.
    pub max_elevator_deg: f64,
    /// Largest |δp| (pitch vectoring), deg.
    pub max_pitch_vector_deg: f64,
    /// Largest |δa|, deg.
    pub max_aileron_deg: f64,
    /// Largest |δr|, deg.
    pub max_rudder_deg: f64,
    /// Largest |δy| (yaw vectoring), deg.
    pub max_yaw_vector_deg: f64,
    /// Largest |δe rate|, deg/s.
    pub max_elevator_rate_deg: f64,
    /// Largest |rate| / rate limit over the effectors.
    pub max_rate_fraction: f64,
    /// Largest |position| / position limit over the effectors.
    pub max_position_fraction: f64,
}

impl Summary {
    /// Every figure NaN (an empty run).
    pub const NAN: Summary = Summary {
        max_pitch_deg: f64::NAN,
        max_nose_elevation_deg: f64::NAN,
        max_alpha_deg: f64::NAN,
        max_abs_beta_deg: f64::NAN,
        heading_change_deg: f64::NAN,
        max_alpha_error_deg: f64::NAN,
        rms_alpha_error_deg: f64::NAN,
        max_mu_error_deg: f64::NAN,
        max_lateral_deviation_m: f64::NAN,
        min_airspeed: f64::NAN,
        altitude_change: f64::NAN,
        max_elevator_deg: f64::NAN,
        max_pitch_vector_deg: f64::NAN,
        max_aileron_deg: f64::NAN,
        max_rudder_deg: f64::NAN,
        max_yaw_vector_deg: f64::NAN,
        max_elevator_rate_deg: f64::NAN,
        max_rate_fraction: f64::NAN,
        max_position_fraction: f64::NAN,
    };
}

/// Summarises a run (NaN figures for an empty one).
pub fn summarise(run: &[Sample]) -> Summary {
    const DEG: f64 = core::f64::consts::PI / 180.0;
    let (Some(first), Some(last)) = (run.first(), run.last()) else {
        return Summary::NAN;
    };
    let mut s = Summary {
        max_pitch_deg: f64::MIN,
        max_nose_elevation_deg: f64::MIN,
        max_alpha_deg: f64::MIN,
        max_abs_beta_deg: 0.0,
        heading_change_deg: 0.0,
        max_alpha_error_deg: 0.0,
        rms_alpha_error_deg: 0.0,
        max_mu_error_deg: 0.0,
        max_lateral_deviation_m: 0.0,
        min_airspeed: f64::MAX,
        altitude_change: last.state.altitude() - first.state.altitude(),
        max_elevator_deg: 0.0,
        max_pitch_vector_deg: 0.0,
        max_aileron_deg: 0.0,
        max_rudder_deg: 0.0,
        max_yaw_vector_deg: 0.0,
        max_elevator_rate_deg: 0.0,
        max_rate_fraction: 0.0,
        max_position_fraction: 0.0,
    };
    let l = ActuatorSetLimits::PAPER;
    let mut heading = first.state.heading();
    let (mut unwrapped, mut sq) = (0.0, 0.0);
    for x in run {
        let st = &x.state;
        s.max_pitch_deg = max(s.max_pitch_deg, st.euler().1 / DEG);
        s.max_nose_elevation_deg = max(s.max_nose_elevation_deg, st.nose_elevation() / DEG);
        s.max_alpha_deg = max(s.max_alpha_deg, st.alpha() / DEG);
        s.max_abs_beta_deg = max(s.max_abs_beta_deg, st.beta().abs() / DEG);
        let h = st.heading();
        unwrapped += wrap(h - heading);
        heading = h;
        let ea = (st.alpha() - x.reference.commands.alpha).abs() / DEG;
        s.max_alpha_error_deg = max(s.max_alpha_error_deg, ea);
        sq += ea * ea;
        let em = wrap(x.mu - x.reference.commands.mu).abs() / DEG;
        s.max_mu_error_deg = max(s.max_mu_error_deg, em);
        let [_, east, _] = st.pos;
        s.max_lateral_deviation_m = max(s.max_lateral_deviation_m, east.abs());
        let v = st.airspeed();
        s.min_airspeed = if v.is_nan() || v < s.min_airspeed {
            v
        } else {
            s.min_airspeed
        };
        let (e, r) = (&x.effectors, &x.rates);
        s.max_elevator_deg = max(s.max_elevator_deg, e.elevator.abs() / DEG);
        s.max_pitch_vector_deg = max(s.max_pitch_vector_deg, e.pitch_vector.abs() / DEG);
        s.max_aileron_deg = max(s.max_aileron_deg, e.aileron.abs() / DEG);
        s.max_rudder_deg = max(s.max_rudder_deg, e.rudder.abs() / DEG);
        s.max_yaw_vector_deg = max(s.max_yaw_vector_deg, e.yaw_vector.abs() / DEG);
        s.max_elevator_rate_deg = max(s.max_elevator_rate_deg, r.elevator.abs() / DEG);
        let pairs = [
            (e.elevator, r.elevator, l.elevator),
            (e.aileron, r.aileron, l.aileron),
            (e.rudder, r.rudder, l.rudder),
            (e.pitch_vector, r.pitch_vector, l.pitch_vector),
            (e.yaw_vector, r.yaw_vector, l.yaw_vector),
            (e.throttle, r.throttle, l.throttle),
        ];
        for (pos, rate, lim) in pairs {
            s.max_rate_fraction = max(s.max_rate_fraction, rate.abs() / lim.rate);
            let frac = if pos >= 0.0 {
                pos / max(lim.max.abs(), 1e-12)
            } else {
                pos / lim.min
            };
            s.max_position_fraction = max(s.max_position_fraction, frac);
        }
    }
    s.heading_change_deg = unwrapped / DEG;
    s.rms_alpha_error_deg = libm::sqrt(sq / run.len().max(1) as f64);
    s
}
