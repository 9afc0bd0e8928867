//! A hand-written rigid-body aircraft for the seed 001 tests: the paper's
//! Appendix A equations (body axes at o, flat non-rotating Earth), written
//! with the CG at `r` from o (constant mass):
//!
//! ```text
//! m (V̇ + ω×V + ω̇×r + ω×(ω×r))      = F + m g
//! I_o ω̇ + ω×(I_o ω) + m r×(V̇ + ω×V) = M_o + r × m g
//! ```
//!
//! (r = 0 gives Appendix A exactly), attitude by a quaternion (no
//! singularity at θ = 90°, which the cobra reaches), position in NED,
//! fixed-step RK4; the aerodynamics and thrust of `kanegen_flight`.
#![allow(dead_code, clippy::needless_range_loop)]

use kanegen_flight::actuators::{ActuatorSet, ActuatorSetLimits, EffectorPositions};
use kanegen_flight::atmosphere::us1976;
use kanegen_flight::attitude::{dcm, wrap};
pub use kanegen_flight::attitude::{quat_from_euler, State};
use kanegen_flight::fighter_aero::{AeroState, FighterAero, MassProperties, Propulsion, Surfaces};
use kanegen_flight::manoeuvres::Reference;
use kanegen_flight::smc::{ControlModel, Deflections, Measurements, Smc};
pub use kanegen_flight::vec3::cross;
use kanegen_flight::vec3::mat_vec;
use kanegen_loops::integrate::rk4_infallible;

pub const DEG: f64 = std::f64::consts::PI / 180.0;

#[derive(Clone, Copy, Debug)]
pub struct Aircraft {
    pub aero: FighterAero,
    pub propulsion: Propulsion,
    pub mass: MassProperties,
}

/// Solve the 6×6 system `a x = b` (LU with partial pivoting, nalgebra).
fn solve6(a: [[f64; 6]; 6], b: [f64; 6]) -> [f64; 6] {
    let m = nalgebra::Matrix6::from_fn(|i, j| a[i][j]);
    let x = m
        .lu()
        .solve(&nalgebra::Vector6::from(b))
        .expect("regular mass matrix");
    std::array::from_fn(|i| x[i])
}

/// Time derivative of the state, surfaces and thrust held.
pub fn derivative(ac: &Aircraft, s: &State, eff: &EffectorPositions) -> State {
    let atm = us1976(s.altitude().clamp(0.0, 86_000.0)).expect("atmosphere");
    let vel = s.airspeed();
    let qbar = atm.dynamic_pressure(vel);
    let aero_state = AeroState {
        alpha: s.alpha(),
        beta: s.beta(),
        airspeed: vel,
        rates: s.w,
        alpha_dot: 0.0,
    };
    let surfaces = Surfaces {
        elevator: eff.elevator,
        aileron: eff.aileron,
        rudder: eff.rudder,
    };
    let aero = ac.aero.loads(&aero_state, &surfaces, qbar).expect("aero");
    let thrust = ac.propulsion.thrust(eff.throttle, &atm, atm.mach(vel));
    let tv = ac
        .propulsion
        .loads(thrust, eff.pitch_vector, eff.yaw_vector);
    let loads = aero.plus(&tv);
    let m = ac.mass.mass;
    let r = ac.mass.cg;
    let i = ac.mass.inertia;
    let d = s.down();
    let g = atm.gravity_m_s2;
    let weight = [m * g * d[0], m * g * d[1], m * g * d[2]];
    let w = s.w;
    let wxv = cross(&w, &s.v);
    let wxwxr = cross(&w, &cross(&w, &r));
    let iw = mat_vec(&i, &w);
    let gyro = cross(&w, &iw);
    let rxwxv = cross(&r, &wxv);
    let rxg = cross(&r, &weight);
    // [r×] as a matrix
    let rx = [[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]];
    let mut a = [[0.0; 6]; 6];
    let mut b = [0.0; 6];
    for k in 0..3 {
        a[k][k] = m;
        for j in 0..3 {
            a[k][3 + j] = -m * rx[k][j];
            a[3 + k][j] = m * rx[k][j];
            a[3 + k][3 + j] = i[k][j];
        }
        b[k] = loads.force[k] + weight[k] - m * wxv[k] - m * wxwxr[k];
        b[3 + k] = loads.moment[k] + rxg[k] - gyro[k] - m * rxwxv[k];
    }
    let x = solve6(a, b);
    State {
        v: [x[0], x[1], x[2]],
        w: [x[3], x[4], x[5]],
        quat: s.quat_rate(),
        pos: s.velocity_ned(),
    }
}

/// One RK4 step (quaternion renormalised).
pub fn rk4(ac: &Aircraft, s: &State, eff: &EffectorPositions, dt: f64) -> State {
    let f = |_, y: &[f64; 13]| derivative(ac, &State::from_array(y), eff).to_array();
    State::from_array(&rk4_infallible(f, 0.0, dt, &s.to_array())).renormalised()
}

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

/// One sample of a closed-loop run.
#[derive(Clone, Copy, Debug)]
pub struct Sample {
    pub t: f64,
    pub state: State,
    pub reference: Reference,
    pub effectors: EffectorPositions,
    pub rates: EffectorPositions,
    pub mu: f64,
}

/// Fly `reference` with `smc` on `plant` from `initial`, actuators at
/// `trim`, for `duration` s at step `dt`.
#[allow(clippy::too_many_arguments)]
pub fn fly(
    plant: &Aircraft,
    model: &ControlModel,
    smc: &mut Smc,
    initial: State,
    trim: EffectorPositions,
    reference: &dyn Fn(f64) -> Reference,
    duration: f64,
    dt: f64,
) -> Result<Vec<Sample>, String> {
    let mut actuators =
        ActuatorSet::new(&ActuatorSetLimits::PAPER, &trim).map_err(|e| e.to_string())?;
    let mut s = initial;
    let mut t = 0.0;
    let steps = (duration / dt).round() as usize;
    let mut out = Vec::with_capacity(steps + 1);
    for _ in 0..steps {
        let eff = actuators.positions();
        let r = reference(t);
        let meas = measurements(&s, &eff);
        let cmd = smc
            .step(&meas, &r.commands, model, dt)
            .map_err(|e| format!("t = {t:.3} s: {e}"))?;
        out.push(Sample {
            t,
            state: s,
            reference: r,
            effectors: eff,
            rates: actuators.rates(),
            mu: smc.diagnostics().wind.mu,
        });
        let commands = EffectorPositions {
            elevator: cmd.elevator,
            aileron: cmd.aileron,
            rudder: cmd.rudder,
            pitch_vector: cmd.pitch_vector,
            yaw_vector: cmd.yaw_vector,
            throttle: r.throttle,
        };
        let eff = actuators.step(&commands, dt).map_err(|e| e.to_string())?;
        s = rk4(plant, &s, &eff, dt);
        t += dt;
        if !s.v.iter().chain(s.w.iter()).all(|x| x.is_finite()) {
            return Err(format!("diverged at t = {t:.3} s"));
        }
    }
    Ok(out)
}

/// Figures of a run.
#[derive(Clone, Copy, Debug)]
pub struct Summary {
    /// Largest Euler pitch angle (≤ 90°).
    pub max_pitch_deg: f64,
    /// Largest elevation of the nose in the initial heading's vertical
    /// plane, `atan2(−C31, C11)`: above 90° once the nose passes vertical.
    pub max_nose_elevation_deg: f64,
    pub max_alpha_deg: f64,
    pub max_abs_beta_deg: f64,
    pub heading_change_deg: f64,
    pub max_alpha_error_deg: f64,
    pub rms_alpha_error_deg: f64,
    pub max_mu_error_deg: f64,
    pub min_airspeed: f64,
    pub altitude_change: f64,
    pub max_elevator_deg: f64,
    pub max_pitch_vector_deg: f64,
    pub max_aileron_deg: f64,
    pub max_rudder_deg: f64,
    pub max_yaw_vector_deg: f64,
    pub max_elevator_rate_deg: f64,
    /// Largest |rate| / rate limit over the five closed-loop effectors.
    pub max_rate_fraction: f64,
    /// Largest |position| / position limit over all six effectors.
    pub max_position_fraction: f64,
}

pub fn summarise(run: &[Sample]) -> Summary {
    let mut s = Summary {
        max_pitch_deg: f64::MIN,
        max_nose_elevation_deg: f64::MIN,
        max_alpha_deg: f64::MIN,
        max_abs_beta_deg: 0.0,
        heading_change_deg: 0.0,
        max_alpha_error_deg: 0.0,
        rms_alpha_error_deg: 0.0,
        max_mu_error_deg: 0.0,
        min_airspeed: f64::MAX,
        altitude_change: 0.0,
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
    let mut heading = run[0].state.heading();
    let mut unwrapped = 0.0;
    let mut sq = 0.0;
    for x in run {
        let (_, pitch, _) = x.state.euler();
        s.max_pitch_deg = s.max_pitch_deg.max(pitch / DEG);
        let c = dcm(&x.state.quat);
        s.max_nose_elevation_deg = s
            .max_nose_elevation_deg
            .max((-c[2][0]).atan2(c[0][0]) / DEG);
        s.max_alpha_deg = s.max_alpha_deg.max(x.state.alpha() / DEG);
        s.max_abs_beta_deg = s.max_abs_beta_deg.max(x.state.beta().abs() / DEG);
        let h = x.state.heading();
        unwrapped += wrap(h - heading);
        heading = h;
        let ea = (x.state.alpha() - x.reference.commands.alpha).abs() / DEG;
        s.max_alpha_error_deg = s.max_alpha_error_deg.max(ea);
        sq += ea * ea;
        let em = wrap(x.mu - x.reference.commands.mu).abs() / DEG;
        s.max_mu_error_deg = s.max_mu_error_deg.max(em);
        s.min_airspeed = s.min_airspeed.min(x.state.airspeed());
        s.max_elevator_deg = s.max_elevator_deg.max(x.effectors.elevator.abs() / DEG);
        s.max_pitch_vector_deg = s
            .max_pitch_vector_deg
            .max(x.effectors.pitch_vector.abs() / DEG);
        s.max_aileron_deg = s.max_aileron_deg.max(x.effectors.aileron.abs() / DEG);
        s.max_rudder_deg = s.max_rudder_deg.max(x.effectors.rudder.abs() / DEG);
        s.max_yaw_vector_deg = s.max_yaw_vector_deg.max(x.effectors.yaw_vector.abs() / DEG);
        s.max_elevator_rate_deg = s.max_elevator_rate_deg.max(x.rates.elevator.abs() / DEG);
        let e = &x.effectors;
        let r = &x.rates;
        let pairs = [
            (e.elevator, r.elevator, l.elevator),
            (e.aileron, r.aileron, l.aileron),
            (e.rudder, r.rudder, l.rudder),
            (e.pitch_vector, r.pitch_vector, l.pitch_vector),
            (e.yaw_vector, r.yaw_vector, l.yaw_vector),
            (e.throttle, r.throttle, l.throttle),
        ];
        for (pos, rate, lim) in pairs {
            s.max_rate_fraction = s.max_rate_fraction.max(rate.abs() / lim.rate);
            let frac = if pos >= 0.0 {
                pos / lim.max.abs().max(1e-12)
            } else {
                pos / lim.min
            };
            s.max_position_fraction = s.max_position_fraction.max(frac);
        }
    }
    s.heading_change_deg = unwrapped / DEG;
    s.rms_alpha_error_deg = (sq / run.len() as f64).sqrt();
    s.altitude_change = run[run.len() - 1].state.altitude() - run[0].state.altitude();
    s
}
