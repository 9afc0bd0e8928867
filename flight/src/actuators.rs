//! First-order actuators with position and rate limits for the seed 001
//! aircraft: stabilator, aileron, rudder, pitch and yaw thrust vectoring
//! (closed loop) and the throttle (open loop, ten times slower).
//!
//! Each actuator follows `ẋ = ω (c − x)` with the command `c` saturated to
//! the position limits, `|ẋ|` limited to the rate limit, and `x` kept
//! within the position limits. A step of length `dt` uses the exact
//! discretisation of the linear part, `Δx = (1 − e^(−ω dt)) (c − x)`,
//! clamped to `±rate · dt`: stable for every `dt`, and the rate limit is
//! respected exactly.
//!
//! The paper's Table 1 (position limits, rate limits, bandwidths) is not
//! legible in the available text; the paper states that the actuator time
//! constant is about 0.02 s and that the throttle is ten times slower.
//! [`ActuatorSetLimits::PAPER`] uses ω = 50 rad/s (τ = 0.02 s) for the five
//! closed-loop effectors and 5 rad/s for the throttle, with limits typical
//! of a thrust-vectoring fighter (documented in `docs/seed001-aero.md`):
//!
//! | effector | position | rate | ω |
//! |---|---|---|---|
//! | stabilator δe | ±25° | 60°/s | 50 rad/s |
//! | aileron δa | ±21.5° | 80°/s | 50 rad/s |
//! | rudder δr | ±30° | 120°/s | 50 rad/s |
//! | pitch vectoring δp | ±20° | 80°/s | 50 rad/s |
//! | yaw vectoring δy | ±20° | 80°/s | 50 rad/s |
//! | throttle δT | 0…1 | 1 /s | 5 rad/s |

use crate::saturate;

const DEG: f64 = core::f64::consts::PI / 180.0;

/// Position and rate limits and bandwidth of one actuator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ActuatorLimits {
    /// Lowest position (rad, or fraction for the throttle).
    pub min: f64,
    /// Highest position.
    pub max: f64,
    /// Largest |rate|, per second.
    pub rate: f64,
    /// Bandwidth ω of the first-order lag, rad/s (time constant 1/ω).
    pub bandwidth: f64,
}

impl ActuatorLimits {
    /// Symmetric limits `±position`, rate `rate`, bandwidth `bandwidth`.
    pub const fn symmetric(position: f64, rate: f64, bandwidth: f64) -> Self {
        Self {
            min: -position,
            max: position,
            rate,
            bandwidth,
        }
    }

    /// The time constant 1/ω, s.
    pub fn time_constant(&self) -> f64 {
        1.0 / self.bandwidth
    }

    fn validate(&self) -> Result<(), ActuatorError> {
        let values = [self.min, self.max, self.rate, self.bandwidth];
        if values.iter().any(|v| !v.is_finite()) {
            return Err(ActuatorError::NonFinite);
        }
        if self.min > self.max || self.rate <= 0.0 || self.bandwidth <= 0.0 {
            return Err(ActuatorError::InvalidLimits);
        }
        Ok(())
    }
}

/// Why an actuator could not be built or stepped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ActuatorError {
    /// A limit, command, position or step is NaN or infinite.
    NonFinite,
    /// `min > max`, or a non-positive rate limit or bandwidth.
    InvalidLimits,
    /// The step is not positive.
    NonPositiveStep,
}

impl_display! {
    ActuatorError,
    NonFinite => "non-finite actuator input",
    InvalidLimits => "actuator limits are inconsistent",
    NonPositiveStep => "actuator step must be positive",
}

/// A first-order actuator with position and rate limits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Actuator {
    limits: ActuatorLimits,
    position: f64,
    rate: f64,
}

impl Actuator {
    /// An actuator at `position` (saturated into the limits).
    pub fn new(limits: ActuatorLimits, position: f64) -> Result<Self, ActuatorError> {
        limits.validate()?;
        if !position.is_finite() {
            return Err(ActuatorError::NonFinite);
        }
        Ok(Self {
            limits,
            position: saturate(position, limits.min, limits.max),
            rate: 0.0,
        })
    }

    /// The limits.
    pub fn limits(&self) -> &ActuatorLimits {
        &self.limits
    }

    /// The current position.
    pub fn position(&self) -> f64 {
        self.position
    }

    /// The mean rate over the last step, per second.
    pub fn rate(&self) -> f64 {
        self.rate
    }

    /// Move the actuator to `position` at rest (saturated into the limits).
    pub fn reset(&mut self, position: f64) -> Result<(), ActuatorError> {
        if !position.is_finite() {
            return Err(ActuatorError::NonFinite);
        }
        self.position = saturate(position, self.limits.min, self.limits.max);
        self.rate = 0.0;
        Ok(())
    }

    /// Advance by `dt` toward `command`; returns the new position. On error
    /// the state is unchanged.
    pub fn step(&mut self, command: f64, dt: f64) -> Result<f64, ActuatorError> {
        if !command.is_finite() || !dt.is_finite() {
            return Err(ActuatorError::NonFinite);
        }
        if dt <= 0.0 {
            return Err(ActuatorError::NonPositiveStep);
        }
        let l = &self.limits;
        let target = saturate(command, l.min, l.max);
        let linear = (1.0 - libm::exp(-l.bandwidth * dt)) * (target - self.position);
        let max_step = l.rate * dt;
        let delta = saturate(linear, -max_step, max_step);
        let next = saturate(self.position + delta, l.min, l.max);
        self.rate = (next - self.position) / dt;
        self.position = next;
        Ok(next)
    }
}

/// Positions (or commands) of the six effectors, rad (throttle: 0…1).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EffectorPositions {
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
    /// Throttle δT.
    pub throttle: f64,
}

/// Limits of the six effectors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ActuatorSetLimits {
    /// Stabilator.
    pub elevator: ActuatorLimits,
    /// Aileron.
    pub aileron: ActuatorLimits,
    /// Rudder.
    pub rudder: ActuatorLimits,
    /// Pitch thrust vectoring.
    pub pitch_vector: ActuatorLimits,
    /// Yaw thrust vectoring.
    pub yaw_vector: ActuatorLimits,
    /// Throttle.
    pub throttle: ActuatorLimits,
}

impl ActuatorSetLimits {
    /// The limits of the module documentation's table.
    pub const PAPER: Self = Self {
        elevator: ActuatorLimits::symmetric(25.0 * DEG, 60.0 * DEG, 50.0),
        aileron: ActuatorLimits::symmetric(21.5 * DEG, 80.0 * DEG, 50.0),
        rudder: ActuatorLimits::symmetric(30.0 * DEG, 120.0 * DEG, 50.0),
        pitch_vector: ActuatorLimits::symmetric(20.0 * DEG, 80.0 * DEG, 50.0),
        yaw_vector: ActuatorLimits::symmetric(20.0 * DEG, 80.0 * DEG, 50.0),
        throttle: ActuatorLimits {
            min: 0.0,
            max: 1.0,
            rate: 1.0,
            bandwidth: 5.0,
        },
    };

    /// The five closed-loop effectors' limits in the order δe, δa, δr, δp,
    /// δy (the controller's allocation order).
    pub fn closed_loop(&self) -> [ActuatorLimits; 5] {
        [
            self.elevator,
            self.aileron,
            self.rudder,
            self.pitch_vector,
            self.yaw_vector,
        ]
    }
}

/// The six actuators.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ActuatorSet {
    /// Stabilator.
    pub elevator: Actuator,
    /// Aileron.
    pub aileron: Actuator,
    /// Rudder.
    pub rudder: Actuator,
    /// Pitch thrust vectoring.
    pub pitch_vector: Actuator,
    /// Yaw thrust vectoring.
    pub yaw_vector: Actuator,
    /// Throttle.
    pub throttle: Actuator,
}

impl ActuatorSet {
    /// Actuators with `limits`, at rest at `initial`.
    pub fn new(
        limits: &ActuatorSetLimits,
        initial: &EffectorPositions,
    ) -> Result<Self, ActuatorError> {
        Ok(Self {
            elevator: Actuator::new(limits.elevator, initial.elevator)?,
            aileron: Actuator::new(limits.aileron, initial.aileron)?,
            rudder: Actuator::new(limits.rudder, initial.rudder)?,
            pitch_vector: Actuator::new(limits.pitch_vector, initial.pitch_vector)?,
            yaw_vector: Actuator::new(limits.yaw_vector, initial.yaw_vector)?,
            throttle: Actuator::new(limits.throttle, initial.throttle)?,
        })
    }

    /// The current positions.
    pub fn positions(&self) -> EffectorPositions {
        EffectorPositions {
            elevator: self.elevator.position(),
            aileron: self.aileron.position(),
            rudder: self.rudder.position(),
            pitch_vector: self.pitch_vector.position(),
            yaw_vector: self.yaw_vector.position(),
            throttle: self.throttle.position(),
        }
    }

    /// The mean rates over the last step.
    pub fn rates(&self) -> EffectorPositions {
        EffectorPositions {
            elevator: self.elevator.rate(),
            aileron: self.aileron.rate(),
            rudder: self.rudder.rate(),
            pitch_vector: self.pitch_vector.rate(),
            yaw_vector: self.yaw_vector.rate(),
            throttle: self.throttle.rate(),
        }
    }

    /// Advance every actuator by `dt` toward `commands`. Either all move or,
    /// on error, none does.
    pub fn step(
        &mut self,
        commands: &EffectorPositions,
        dt: f64,
    ) -> Result<EffectorPositions, ActuatorError> {
        let mut next = *self;
        next.elevator.step(commands.elevator, dt)?;
        next.aileron.step(commands.aileron, dt)?;
        next.rudder.step(commands.rudder, dt)?;
        next.pitch_vector.step(commands.pitch_vector, dt)?;
        next.yaw_vector.step(commands.yaw_vector, dt)?;
        next.throttle.step(commands.throttle, dt)?;
        *self = next;
        Ok(self.positions())
    }
}
