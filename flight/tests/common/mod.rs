//! The seed 001 closed-loop runner of the flight tests: the one fighter
//! plant (`kanegen_loops::fighter`: the generated `aircraft_ejection`
//! kernels with `kanegen_flight`'s aerodynamics and thrust, the quaternion
//! attitude in the kernels, RK4 through `kanegen_loops::integrate`), the SMC and the
//! actuators stepped together, and the run's summary figures.
#![allow(dead_code, clippy::needless_range_loop)]

use kanegen_flight::actuators::{ActuatorSet, ActuatorSetLimits, EffectorPositions};
pub use kanegen_flight::attitude::{quat_from_euler, State};
use kanegen_flight::manoeuvres::Reference;
use kanegen_flight::smc::{ControlModel, Smc};
pub use kanegen_flight::vec3::cross;
pub use kanegen_loops::fighter::{self, measurements, summarise, Aircraft, Sample, Summary};

pub const DEG: f64 = std::f64::consts::PI / 180.0;

/// One RK4 step of the fighter (`kanegen_loops::fighter`, quaternion
/// renormalised by the kernel `normalized_q`).
pub fn rk4(ac: &Aircraft, s: &State, eff: &EffectorPositions, dt: f64) -> State {
    fighter::rk4(ac, s, eff, dt).expect("the plant flies")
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
