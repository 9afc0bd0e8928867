//! The aircraft: its state (quaternion attitude, NED position, body-axis
//! velocity and rates), its mass properties, aerodynamics and propulsion,
//! and one RK4 step of the generated variable-mass kernel
//! `aircraft_ejection` with the effectors held.

use super::{STORE_POSITION, STORE_VELOCITY};
use kanegen_flight::actuators::EffectorPositions;
use kanegen_flight::atmosphere::us1976;
use kanegen_flight::fighter_aero::{AeroState, FighterAero, MassProperties, Propulsion, Surfaces};
use kanegen_kernels::aircraft_ejection as plant_kernels;
use kanegen_loops::integrate;

/// The aircraft state: NED position of o, attitude quaternion (body → NED,
/// w x y z), body-axis velocity of o, body rates.
#[derive(Clone, Copy, Debug)]
pub struct State {
    /// NED position of o, m.
    pub pos: [f64; 3],
    /// Attitude quaternion.
    pub quat: [f64; 4],
    /// Velocity of o, body axes, m/s.
    pub v: [f64; 3],
    /// Body rates, rad/s.
    pub w: [f64; 3],
}

pub(super) fn dcm(q: &[f64; 4]) -> [[f64; 3]; 3] {
    let [w, x, y, z] = *q;
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

pub(super) fn quat_from_euler(roll: f64, pitch: f64, yaw: f64) -> [f64; 4] {
    let (sr, cr) = (roll / 2.0).sin_cos();
    let (sp, cp) = (pitch / 2.0).sin_cos();
    let (sy, cy) = (yaw / 2.0).sin_cos();
    [
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    ]
}

impl State {
    /// The local vertical (down) in body axes.
    pub fn down(&self) -> [f64; 3] {
        let c = dcm(&self.quat);
        [c[2][0], c[2][1], c[2][2]]
    }
    /// 3-2-1 Euler angles (roll, pitch, yaw), rad.
    pub fn euler(&self) -> (f64, f64, f64) {
        let c = dcm(&self.quat);
        (
            c[2][1].atan2(c[2][2]),
            -(c[2][0].clamp(-1.0, 1.0)).asin(),
            c[1][0].atan2(c[0][0]),
        )
    }
    /// Elevation of the nose in the vertical plane of the initial heading
    /// (passes 90° when the nose goes beyond vertical), rad.
    pub fn nose_elevation(&self) -> f64 {
        let c = dcm(&self.quat);
        (-c[2][0]).atan2(c[0][0])
    }
    fn velocity_ned(&self) -> [f64; 3] {
        let c = dcm(&self.quat);
        std::array::from_fn(|i| (0..3).map(|k| c[i][k] * self.v[k]).sum())
    }
    /// Airspeed, m/s.
    pub fn airspeed(&self) -> f64 {
        (self.v[0] * self.v[0] + self.v[1] * self.v[1] + self.v[2] * self.v[2]).sqrt()
    }
    /// α, rad.
    pub fn alpha(&self) -> f64 {
        self.v[2].atan2(self.v[0])
    }
    /// β, rad.
    pub fn beta(&self) -> f64 {
        (self.v[1] / self.airspeed()).asin()
    }
    /// Heading of the flight path, rad.
    pub fn heading(&self) -> f64 {
        let v = self.velocity_ned();
        v[1].atan2(v[0])
    }
}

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
    let [qw, qx, qy, qz] = s.quat;
    let [p, qq, r] = s.w;
    Ok(State {
        pos: s.velocity_ned(),
        quat: [
            0.5 * (-qx * p - qy * qq - qz * r),
            0.5 * (qw * p + qy * r - qz * qq),
            0.5 * (qw * qq + qz * p - qx * r),
            0.5 * (qw * r + qx * qq - qy * p),
        ],
        v: [acc[0], acc[1], acc[2]],
        w: [acc[3], acc[4], acc[5]],
    })
}

impl State {
    /// The state as one array: position, quaternion, velocity, rates.
    fn to_array(self) -> [f64; 13] {
        let mut x = [0.0; 13];
        let (pos, rest) = x.split_at_mut(3);
        let (quat, rest) = rest.split_at_mut(4);
        let (v, w) = rest.split_at_mut(3);
        pos.copy_from_slice(&self.pos);
        quat.copy_from_slice(&self.quat);
        v.copy_from_slice(&self.v);
        w.copy_from_slice(&self.w);
        x
    }
    /// The state of [`State::to_array`]'s array.
    fn from_array(x: &[f64; 13]) -> State {
        let [p0, p1, p2, q0, q1, q2, q3, v0, v1, v2, w0, w1, w2] = *x;
        State {
            pos: [p0, p1, p2],
            quat: [q0, q1, q2, q3],
            v: [v0, v1, v2],
            w: [w0, w1, w2],
        }
    }
}

pub(super) fn rk4(
    ac: &Aircraft,
    s: &State,
    eff: &EffectorPositions,
    dt: f64,
) -> Result<State, String> {
    let x = integrate::rk4(
        |_, y| derivative(ac, &State::from_array(y), eff).map(State::to_array),
        0.0,
        dt,
        &s.to_array(),
    )?;
    let mut out = State::from_array(&x);
    let n = out.quat.iter().map(|x| x * x).sum::<f64>().sqrt();
    for x in out.quat.iter_mut() {
        *x /= n;
    }
    Ok(out)
}
