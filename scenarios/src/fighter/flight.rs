//! One closed-loop run: trim, the SMC on the measured state, the inserted
//! loop gain or delay (for the margins), the actuators, the store's firing
//! (eq. 52) and the plant's step, until the end or a departure.

use super::{Channel, Manoeuvre, RunSpec, Sample, DT, FIRE_TIME};
use crate::Error;
use kanegen_flight::actuators::{ActuatorSet, ActuatorSetLimits, EffectorPositions};
use kanegen_flight::attitude::State;
use kanegen_flight::fighter_aero::MassProperties;
use kanegen_flight::manoeuvres::{Cobra, Herbst, Reference};
use kanegen_flight::smc::{
    ControlModel, Deflections, Smc, SmcConfig, SmcError, SmcGains, SmcVariant,
};
use kanegen_loops::fighter::{
    fire_store, measurements, rk4, trim, trimmed_start, Aircraft, STORE_MASS, STORE_POSITION,
};
use kanegen_loops::RunError;
use std::collections::VecDeque;

/// A departure from controlled flight at time `t` (s).
#[derive(Clone, Copy, Debug)]
pub enum Departure {
    /// The controller refused the state.
    Controller {
        /// When.
        t: f64,
        /// Why.
        error: SmcError,
    },
    /// The plant could not be stepped.
    Plant {
        /// When.
        t: f64,
        /// Why.
        error: RunError,
    },
    /// The state left the flight envelope (not finite, airspeed below
    /// 5 m/s or below the ground).
    Departed {
        /// When.
        t: f64,
    },
}

impl std::fmt::Display for Departure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Departure::Controller { t, error } => write!(f, "t = {t:.3} s: {error}"),
            Departure::Plant { t, error } => write!(f, "t = {t:.3} s: {error}"),
            Departure::Departed { t } => write!(f, "the aircraft departed at t = {t:.2} s"),
        }
    }
}

/// Flies one run.
pub fn fly(spec: &RunSpec) -> Result<Vec<Sample>, Error> {
    match fly_until_departure(spec)? {
        (run, None) => Ok(run),
        (_, Some(e)) => Err(Error::Departure(e)),
    }
}

/// Flies one run; on a departure from controlled flight returns the
/// samples so far with the reason.
pub fn fly_until_departure(spec: &RunSpec) -> Result<(Vec<Sample>, Option<Departure>), Error> {
    let mut flight = Flight::new(spec)?;
    let duration = match spec.manoeuvre {
        Manoeuvre::Cobra => 16.0,
        Manoeuvre::Herbst => 28.0,
    };
    let steps = (duration / DT).round() as usize;
    let mut out = Vec::with_capacity(steps);
    for k in 0..steps {
        if let Some(departure) = flight.step(k as f64 * DT, &mut out)? {
            return Ok((out, Some(departure)));
        }
    }
    Ok((out, None))
}

/// The manoeuvre's reference profile.
#[derive(Clone, Copy, Debug)]
enum Profile {
    Cobra(Cobra),
    Herbst(Herbst),
}

impl Profile {
    fn reference(&self, t: f64) -> Reference {
        match self {
            Profile::Cobra(c) => c.reference(t),
            Profile::Herbst(h) => h.reference(t),
        }
    }
}

/// A run in flight: everything its steps change, and what they read.
#[derive(Clone, Debug)]
struct Flight {
    spec: RunSpec,
    profile: Profile,
    /// Mass properties before and after the store leaves.
    before: MassProperties,
    after: MassProperties,
    ac: Aircraft,
    smc: Smc,
    /// The trimmed effectors (the inserted gain scales departures from them).
    trim_eff: EffectorPositions,
    actuators: ActuatorSet,
    s: State,
    /// The inserted delay, in steps, and the commands it holds.
    delay_steps: usize,
    pipeline: VecDeque<EffectorPositions>,
    fired: bool,
}

impl Flight {
    /// Trimmed level flight at the start of the run.
    fn new(spec: &RunSpec) -> Result<Flight, Error> {
        let tr = trim().map_err(Error::Trim)?;
        let (gains, profile) = match spec.manoeuvre {
            Manoeuvre::Cobra => (
                SmcGains::COBRA,
                Profile::Cobra(Cobra::paper(tr.alpha, tr.throttle)),
            ),
            Manoeuvre::Herbst => (
                SmcGains::HERBST,
                Profile::Herbst(Herbst::paper(tr.alpha, tr.throttle)),
            ),
        };
        let before = MassProperties::PAPER;
        let after = before.with_point_mass(-STORE_MASS, STORE_POSITION);
        let ac = Aircraft::uncertain(spec.seed, before);
        let smc = Smc::new(SmcConfig::paper(gains, spec.variant)).map_err(Error::Smc)?;
        let (s, trim_eff) = trimmed_start(&tr);
        let actuators =
            ActuatorSet::new(&ActuatorSetLimits::PAPER, &trim_eff).map_err(Error::Actuators)?;
        Ok(Flight {
            spec: *spec,
            profile,
            before,
            after,
            ac,
            smc,
            trim_eff,
            actuators,
            s,
            delay_steps: (spec.delay / DT).round() as usize,
            pipeline: VecDeque::new(),
            fired: false,
        })
    }

    /// The mass properties the controller's model assumes.
    fn model_mass(&self) -> MassProperties {
        match (self.spec.variant, self.fired) {
            (SmcVariant::Nominal, _) | (_, false) => self.before,
            (_, true) => self.after,
        }
    }

    /// Eq. (52): the jump of the speeds with the mass properties before the
    /// store leaves; then the store's point mass is gone.
    fn fire_store(&mut self, t: f64) -> Result<(), Error> {
        self.s = fire_store(&self.ac, &self.s, t).map_err(Error::FireStore)?;
        self.ac.mass = self.after;
        self.fired = true;
        Ok(())
    }

    /// The command the actuators receive: the controller's through the
    /// inserted gain (on the deflections' departures from trim) and delay.
    /// Only the effectors of `spec.channel` pass through the gain and the
    /// delay; the others receive the controller's command directly.
    fn inserted(&mut self, cmd: &Deflections, throttle: f64) -> EffectorPositions {
        let (g, trim_eff) = (self.spec.loop_gain, self.trim_eff);
        let direct = EffectorPositions {
            elevator: cmd.elevator,
            aileron: cmd.aileron,
            rudder: cmd.rudder,
            pitch_vector: cmd.pitch_vector,
            yaw_vector: cmd.yaw_vector,
            throttle,
        };
        let scaled = EffectorPositions {
            elevator: trim_eff.elevator + g * (cmd.elevator - trim_eff.elevator),
            aileron: g * cmd.aileron,
            rudder: g * cmd.rudder,
            pitch_vector: g * cmd.pitch_vector,
            yaw_vector: g * cmd.yaw_vector,
            throttle,
        };
        self.pipeline.push_back(scaled);
        let passed = if self.pipeline.len() > self.delay_steps {
            self.pipeline.pop_front().unwrap_or(scaled)
        } else {
            trim_eff
        };
        let (alpha, bank) = match self.spec.channel {
            Channel::All => (passed, passed),
            Channel::Alpha => (passed, direct),
            Channel::Bank => (direct, passed),
        };
        EffectorPositions {
            elevator: alpha.elevator,
            pitch_vector: alpha.pitch_vector,
            aileron: bank.aileron,
            rudder: bank.rudder,
            yaw_vector: bank.yaw_vector,
            throttle,
        }
    }

    /// One step at time `t`: fire the store when due, control, record the
    /// sample, drive the actuators, integrate. `Some(reason)` on a departure
    /// from controlled flight.
    fn step(&mut self, t: f64, out: &mut Vec<Sample>) -> Result<Option<Departure>, Error> {
        if self.spec.ejection && !self.fired && t >= FIRE_TIME {
            self.fire_store(t)?;
        }
        let eff = self.actuators.positions();
        let r = self.profile.reference(t);
        let model = ControlModel::paper(self.model_mass());
        let cmd = match self
            .smc
            .step(&measurements(&self.s, &eff), &r.commands, &model, DT)
        {
            Ok(c) => c,
            Err(error) => return Ok(Some(Departure::Controller { t, error })),
        };
        out.push(Sample {
            t,
            state: self.s,
            reference: r,
            effectors: eff,
            rates: self.actuators.rates(),
            mu: self.smc.diagnostics().wind.mu,
        });
        let command = self.inserted(&cmd, r.throttle);
        let eff = self
            .actuators
            .step(&command, DT)
            .map_err(Error::Actuators)?;
        let s = match rk4(&self.ac, &self.s, &eff, DT) {
            Ok(next) => next,
            Err(error) => return Ok(Some(Departure::Plant { t, error })),
        };
        self.s = s;
        if !(s.v.iter().chain(&s.w).all(|x| x.is_finite()) && s.airspeed() > 5.0 && -s.pos[2] > 0.0)
        {
            return Ok(Some(Departure::Departed { t }));
        }
        Ok(None)
    }
}
