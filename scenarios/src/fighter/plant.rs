//! The aircraft: its mass properties, aerodynamics and propulsion on the
//! state of `kanegen_flight::attitude` (quaternion attitude, NED position,
//! body-axis velocity and rates), and one RK4 step of the generated variable-mass kernel
//! `aircraft_ejection` with the effectors held.

use super::{STORE_POSITION, STORE_VELOCITY};
use kanegen_flight::actuators::EffectorPositions;
use kanegen_flight::atmosphere::us1976;
use kanegen_flight::attitude::State;
use kanegen_flight::fighter_aero::{AeroState, FighterAero, MassProperties, Propulsion, Surfaces};
use kanegen_kernels::aircraft_ejection as plant_kernels;
use kanegen_loops::integrate;

/// The flying aircraft: aerodynamics (with the run's uncertainty),
/// propulsion and current mass properties.
#[derive(Clone, Copy, Debug)]
pub(super) struct Aircraft {
    pub(super) aero: FighterAero,
    pub(super) propulsion: Propulsion,
    pub(super) mass: MassProperties,
}

pub(super) fn kernel_params(mass: &MassProperties, g: f64) -> [f64; plant_kernels::params::LEN] {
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

pub(super) fn kernel_inputs(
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

/// The kernel's coordinates and speeds for a state (position and Euler
/// angles; only the attitude's vertical enters the accelerations).
pub(super) fn kernel_state(s: &State) -> ([f64; 6], [f64; 6]) {
    let (phi, theta, psi) = s.euler();
    (
        [s.pos[0], s.pos[1], s.pos[2], phi, theta, psi],
        [s.v[0], s.v[1], s.v[2], s.w[0], s.w[1], s.w[2]],
    )
}

pub(super) fn derivative(
    ac: &Aircraft,
    s: &State,
    eff: &EffectorPositions,
) -> Result<State, String> {
    let atm = us1976(-s.pos[2]).map_err(|e| format!("atmosphere: {e}"))?;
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
        .map_err(|e| format!("aerodynamics: {e}"))?;
    let thrust = ac.propulsion.thrust(eff.throttle, &atm, atm.mach(speed));
    let loads = aero.plus(
        &ac.propulsion
            .loads(thrust, eff.pitch_vector, eff.yaw_vector),
    );
    let (q, u) = kernel_state(s);
    let acc = plant_kernels::udot(
        0.0,
        &q,
        &u,
        &kernel_params(&ac.mass, atm.gravity_m_s2),
        &[],
        &kernel_inputs(loads.force, loads.moment, 0.0),
    )
    .map_err(|e| e.to_string())?;
    Ok(State {
        pos: s.velocity_ned(),
        quat: s.quat_rate(),
        v: [acc[0], acc[1], acc[2]],
        w: [acc[3], acc[4], acc[5]],
    })
}

pub(super) fn rk4(
    ac: &Aircraft,
    s: &State,
    eff: &EffectorPositions,
    dt: f64,
) -> Result<State, String> {
    let x = integrate::rk4(
        |_, y| derivative(ac, &State::from_array(y), eff).map(|d| d.to_array()),
        0.0,
        dt,
        &s.to_array(),
    )?;
    Ok(State::from_array(&x).renormalised())
}
