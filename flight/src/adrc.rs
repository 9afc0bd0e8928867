//! Active disturbance rejection control (ADRC), after the MGA paper's
//! eqs. (14)–(17), and the MGA's pitch cascade of its Fig. 3.
//!
//! # Building blocks
//!
//! - [`fal`]: the paper's eq. (17), `|e|^α sign e` outside `|e| ≤ δ`, linear
//!   `e / δ^(1−α)` inside (continuous at `|e| = δ`, odd in `e`).
//! - [`Eso`]: a second-order extended state observer for a first-order plant
//!   `ẏ = f + b0 u`: `z1 ≈ y`, `z2 ≈ f` (the *total disturbance*),
//!   `e = z1 − y`, `ż1 = z2 − β1 e + b0 u`, `ż2 = −β2 fal(e, α, δ)`.
//! - [`Nlsef`]: the nonlinear error feedback `U0 = β fal(e, α, δ)`.
//! - [`AdrcLoop`]: the two combined, `u = (U0 − z2)/b0`, with output
//!   saturation and a rate clamp.
//! - [`MgaAdrc`]: the cascade — outer loop α → pitch-rate command `r*`
//!   (plant `α̇ = f_r + g2 r`, `g2 = 1`), inner loop `r` → elevator `δz`
//!   (plant `ṙ = f_α + g1 δz`, `g1 = C_mz,δz Q S l / I_zequ`, computed by the
//!   caller each step).
//!
//! # Discretisation
//!
//! The observer is integrated by forward Euler, as in Han's discrete ADRC:
//! at step k, with `e_k = z1_k − y_k`,
//! `z1_{k+1} = z1_k + h (z2_k − β1 e_k + b0 u_k)`,
//! `z2_{k+1} = z2_k − h β2 fal(e_k, α, δ)`, where `u_k` is the command
//! computed at step k from `z2_k` and *actually applied* (after saturation),
//! so the observer never winds up. Linearised about `e = 0` the observer's
//! error obeys `s² + β1 s + β2 k = 0` with `k = δ^(α−1)`, the steepest slope
//! of `fal` (for `α ≤ 1`, which the observer requires); forward Euler is
//! stable for `h < 2/|s_fast|` (real roots) or `h < β1/(β2 k)` (complex
//! roots). [`Eso::max_stable_dt`] returns that bound and
//! [`Eso::update`] refuses larger steps with [`AdrcError::StepTooLarge`]
//! (larger errors only reduce `fal`'s gain, so the bound is the worst
//! case). With the paper's gains the inner observer needs `h < 2.17 ms`
//! and the outer `h < 7.0 ms`: run the cascade at 1 kHz.
//!
//! # Errors
//!
//! Nothing here panics: parameters are checked when a loop is built,
//! measurements, the step and the control gain `b0` at every step
//! ([`AdrcError`]). A failed step leaves the controller's state unchanged,
//! so the caller may hold the previous command and retry.

use crate::saturate;

/// `fal(e, α, δ)` of the paper's eq. (17): `|e|^α sign(e)` for `|e| > δ`,
/// `e / δ^(1−α)` for `|e| ≤ δ`.
///
/// Continuous at `|e| = δ` (both branches give `δ^α sign e`) and odd in
/// `e`. For `δ ≤ 0` or NaN the linear zone is empty and the pure power law
/// (the `δ → 0` limit) is returned; a NaN `e` gives NaN. Never panics.
pub fn fal(e: f64, alpha: f64, delta: f64) -> f64 {
    let magnitude = libm::fabs(e);
    if delta > 0.0 && magnitude <= delta {
        e / libm::pow(delta, 1.0 - alpha)
    } else if e > 0.0 {
        libm::pow(magnitude, alpha)
    } else if e < 0.0 {
        -libm::pow(magnitude, alpha)
    } else {
        // 0 (or NaN, which propagates).
        e
    }
}

/// Why an ADRC element could not be built or stepped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AdrcError {
    /// A parameter is out of its allowed range (named by the string).
    InvalidParameter(&'static str),
    /// A measurement, reference or applied input is NaN or infinite.
    NonFiniteInput,
    /// The time step is not a positive finite number.
    InvalidStep,
    /// The time step exceeds the forward-Euler stability bound of an
    /// observer.
    StepTooLarge {
        /// The step asked for, s.
        dt: f64,
        /// The observer's bound, s.
        max: f64,
    },
    /// The control gain `b0` is NaN, infinite or too close to zero
    /// (`|b0| < MIN_B0`) to divide by.
    ControlGain {
        /// The gain passed in.
        b0: f64,
    },
    /// The observer's state would become non-finite.
    Diverged,
}

impl_display! {
    AdrcError,
    InvalidParameter(what) => "invalid ADRC parameter: {what}",
    NonFiniteInput => "non-finite measurement, reference or input",
    InvalidStep => "time step must be positive and finite",
    StepTooLarge { dt, max } => "time step {dt} s exceeds the observer's Euler stability bound {max} s",
    ControlGain { b0 } => "unusable control gain b0 = {b0}",
    Diverged => "observer state would become non-finite",
}

/// The smallest `|b0|` a loop will divide by.
pub const MIN_B0: f64 = 1.0e-9;

fn check_finite(values: &[f64]) -> Result<(), AdrcError> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(AdrcError::NonFiniteInput)
    }
}

fn check_b0(b0: f64) -> Result<(), AdrcError> {
    if b0.is_finite() && libm::fabs(b0) >= MIN_B0 {
        Ok(())
    } else {
        Err(AdrcError::ControlGain { b0 })
    }
}

fn check_dt(dt: f64) -> Result<(), AdrcError> {
    if dt.is_finite() && dt > 0.0 {
        Ok(())
    } else {
        Err(AdrcError::InvalidStep)
    }
}

/// Gains of an extended state observer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EsoGains {
    /// β1: the output-error gain of `ż1`, 1/s.
    pub beta1: f64,
    /// β2: the gain of `ż2 = −β2 fal(e, α, δ)`.
    pub beta2: f64,
    /// α of `fal`, in (0, 1].
    pub alpha: f64,
    /// δ of `fal` (width of the linear zone), > 0.
    pub delta: f64,
}

/// `value` must be finite and positive, else `InvalidParameter(what)`.
fn check_positive(value: f64, what: &'static str) -> Result<(), AdrcError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(AdrcError::InvalidParameter(what))
    }
}

impl EsoGains {
    fn validate(&self) -> Result<(), AdrcError> {
        check_positive(self.beta1, "ESO beta1 must be positive")?;
        check_positive(self.beta2, "ESO beta2 must be positive")?;
        if !(self.alpha > 0.0 && self.alpha <= 1.0) {
            return Err(AdrcError::InvalidParameter("ESO alpha must be in (0, 1]"));
        }
        check_positive(self.delta, "ESO delta must be positive")?;
        Ok(())
    }

    /// The forward-Euler stability bound of the observer linearised about
    /// `e = 0` (see the module documentation), s.
    pub fn max_stable_dt(&self) -> f64 {
        let a = self.beta1;
        let b = self.beta2 * libm::pow(self.delta, self.alpha - 1.0);
        let disc = a * a - 4.0 * b;
        if disc >= 0.0 {
            // Real roots; the faster one is −(a + √disc)/2.
            4.0 / (a + libm::sqrt(disc))
        } else {
            a / b
        }
    }
}

/// A second-order extended state observer for `ẏ = f + b0 u`:
/// `z1` estimates `y`, `z2` the total disturbance `f`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Eso {
    z1: f64,
    z2: f64,
    gains: EsoGains,
    b0: f64,
    max_dt: f64,
}

impl Eso {
    /// An observer with state `z1 = z2 = 0` and control gain `b0`.
    pub fn new(gains: EsoGains, b0: f64) -> Result<Self, AdrcError> {
        gains.validate()?;
        check_b0(b0)?;
        Ok(Self {
            z1: 0.0,
            z2: 0.0,
            gains,
            b0,
            max_dt: gains.max_stable_dt(),
        })
    }

    /// Estimate of the output `y`.
    pub fn z1(&self) -> f64 {
        self.z1
    }

    /// Estimate of the total disturbance `f`.
    pub fn z2(&self) -> f64 {
        self.z2
    }

    /// The control gain in use.
    pub fn b0(&self) -> f64 {
        self.b0
    }

    /// The gains.
    pub fn gains(&self) -> EsoGains {
        self.gains
    }

    /// The forward-Euler stability bound on `dt`, s.
    pub fn max_stable_dt(&self) -> f64 {
        self.max_dt
    }

    /// Set the control gain (`b0` may change every step, e.g. with dynamic
    /// pressure).
    pub fn set_b0(&mut self, b0: f64) -> Result<(), AdrcError> {
        check_b0(b0)?;
        self.b0 = b0;
        Ok(())
    }

    /// Set the state (e.g. `z1 = y`, `z2 = 0` at engagement).
    pub fn reset(&mut self, z1: f64, z2: f64) -> Result<(), AdrcError> {
        check_finite(&[z1, z2])?;
        self.z1 = z1;
        self.z2 = z2;
        Ok(())
    }

    /// The state after one forward-Euler step, without committing it.
    fn next(&self, y: f64, u: f64, dt: f64) -> Result<(f64, f64), AdrcError> {
        check_finite(&[y, u])?;
        check_dt(dt)?;
        if dt >= self.max_dt {
            return Err(AdrcError::StepTooLarge {
                dt,
                max: self.max_dt,
            });
        }
        let g = &self.gains;
        let e = self.z1 - y;
        let z1 = self.z1 + dt * (self.z2 - g.beta1 * e + self.b0 * u);
        let z2 = self.z2 - dt * g.beta2 * fal(e, g.alpha, g.delta);
        if z1.is_finite() && z2.is_finite() {
            Ok((z1, z2))
        } else {
            Err(AdrcError::Diverged)
        }
    }

    /// Advance the observer by `dt` with measurement `y` and the input `u`
    /// applied over the step. On error the state is unchanged.
    pub fn update(&mut self, y: f64, u: f64, dt: f64) -> Result<(), AdrcError> {
        let (z1, z2) = self.next(y, u, dt)?;
        self.z1 = z1;
        self.z2 = z2;
        Ok(())
    }
}

/// Nonlinear state error feedback `U0 = β fal(e, α, δ)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Nlsef {
    /// β: the gain.
    pub beta: f64,
    /// α of `fal`, > 0.
    pub alpha: f64,
    /// δ of `fal`, > 0.
    pub delta: f64,
}

impl Nlsef {
    fn validate(&self) -> Result<(), AdrcError> {
        check_positive(self.beta, "NLSEF beta must be positive")?;
        check_positive(self.alpha, "NLSEF alpha must be positive")?;
        check_positive(self.delta, "NLSEF delta must be positive")?;
        Ok(())
    }

    /// `β fal(e, α, δ)`.
    pub fn output(&self, e: f64) -> f64 {
        self.beta * fal(e, self.alpha, self.delta)
    }
}

/// Output limits of a loop: `min ≤ u ≤ max` and `|du/dt| ≤ rate`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutputLimits {
    /// Lower bound.
    pub min: f64,
    /// Upper bound.
    pub max: f64,
    /// Largest rate of change per second (`f64::INFINITY` for none).
    pub rate: f64,
}

impl OutputLimits {
    fn validate(&self) -> Result<(), AdrcError> {
        if !(self.min.is_finite() && self.max.is_finite() && self.min < self.max) {
            return Err(AdrcError::InvalidParameter(
                "output limits must be finite with min < max",
            ));
        }
        if self.rate.is_nan() || self.rate <= 0.0 {
            return Err(AdrcError::InvalidParameter(
                "output rate limit must be positive (or infinite)",
            ));
        }
        Ok(())
    }
}

/// One step's output of an [`AdrcLoop`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoopOutput {
    /// The command to apply (saturated and rate-limited).
    pub u: f64,
    /// `(U0 − z2)/b0` before the limits.
    pub u_demand: f64,
    /// The error feedback `U0`.
    pub u0: f64,
    /// `z1` used for this command.
    pub z1: f64,
    /// `z2` (the total-disturbance estimate) used for this command.
    pub z2: f64,
    /// True if a limit changed the command.
    pub limited: bool,
}

/// ADRC for a first-order plant `ẏ = f + b0 u`: an [`Eso`], an [`Nlsef`]
/// and `u = (U0 − z2)/b0` with [`OutputLimits`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdrcLoop {
    eso: Eso,
    nlsef: Nlsef,
    limits: OutputLimits,
    u_prev: f64,
}

impl AdrcLoop {
    /// A loop with observer state 0 and previous command 0 (clamped into
    /// the limits); `b0` is the initial control gain.
    pub fn new(
        eso: EsoGains,
        nlsef: Nlsef,
        limits: OutputLimits,
        b0: f64,
    ) -> Result<Self, AdrcError> {
        nlsef.validate()?;
        limits.validate()?;
        Ok(Self {
            eso: Eso::new(eso, b0)?,
            nlsef,
            limits,
            u_prev: saturate(0.0, limits.min, limits.max),
        })
    }

    /// The observer.
    pub fn eso(&self) -> &Eso {
        &self.eso
    }

    /// The error feedback.
    pub fn nlsef(&self) -> &Nlsef {
        &self.nlsef
    }

    /// The output limits.
    pub fn limits(&self) -> &OutputLimits {
        &self.limits
    }

    /// The last applied command.
    pub fn last_command(&self) -> f64 {
        self.u_prev
    }

    /// Set the observer state and the previous command (clamped into the
    /// limits), e.g. at engagement: `reset(y, 0.0, u_current)`.
    pub fn reset(&mut self, z1: f64, z2: f64, u: f64) -> Result<(), AdrcError> {
        check_finite(&[u])?;
        self.eso.reset(z1, z2)?;
        self.u_prev = saturate(u, self.limits.min, self.limits.max);
        Ok(())
    }

    /// The command for measurement `y` and reference `reference` from the
    /// current observer state, without changing anything.
    pub fn control(
        &self,
        y: f64,
        reference: f64,
        b0: f64,
        dt: f64,
    ) -> Result<LoopOutput, AdrcError> {
        check_finite(&[y, reference])?;
        check_b0(b0)?;
        check_dt(dt)?;
        let z1 = self.eso.z1();
        let z2 = self.eso.z2();
        let u0 = self.nlsef.output(reference - y);
        let u_demand = (u0 - z2) / b0;
        if !u_demand.is_finite() {
            return Err(AdrcError::Diverged);
        }
        let l = &self.limits;
        let step = l.rate * dt;
        let u = saturate(
            saturate(u_demand, self.u_prev - step, self.u_prev + step),
            l.min,
            l.max,
        );
        Ok(LoopOutput {
            u,
            u_demand,
            u0,
            z1,
            z2,
            limited: u != u_demand,
        })
    }

    /// Update the observer with measurement `y` and the input `u_applied`
    /// that acts over the next `dt` (normally the command [`Self::control`]
    /// returned; for a cascade's outer loop, the measured inner variable).
    /// On error nothing changes.
    pub fn observe(&mut self, y: f64, u_applied: f64, b0: f64, dt: f64) -> Result<(), AdrcError> {
        check_b0(b0)?;
        let mut eso = self.eso;
        eso.set_b0(b0)?;
        eso.update(y, u_applied, dt)?;
        self.eso = eso;
        Ok(())
    }

    /// [`Self::control`] then [`Self::observe`] with the command: one full
    /// step. On error nothing changes.
    pub fn step(
        &mut self,
        y: f64,
        reference: f64,
        b0: f64,
        dt: f64,
    ) -> Result<LoopOutput, AdrcError> {
        let out = self.control(y, reference, b0, dt)?;
        self.observe(y, out.u, b0, dt)?;
        self.u_prev = out.u;
        Ok(out)
    }
}

/// Parameters of the MGA pitch cascade ([`MgaAdrc`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MgaAdrcConfig {
    /// Outer observer (on α, `b0 = g2 = 1`): β01, β02, α01, δ01.
    pub outer_eso: EsoGains,
    /// Outer error feedback: β03, α02, δ02.
    pub outer_nlsef: Nlsef,
    /// Largest pitch-rate command `|r*|`, rad/s.
    pub max_pitch_rate_cmd: f64,
    /// Inner observer (on r, `b0 = g1`): β1, β2, α1, δ1.
    pub inner_eso: EsoGains,
    /// Inner error feedback: β3, α2, δ2.
    pub inner_nlsef: Nlsef,
    /// Elevator deflection limit `|δz|`, rad.
    pub max_elevator: f64,
    /// Elevator rate limit `|δ̇z|`, rad/s.
    pub max_elevator_rate: f64,
}

impl MgaAdrcConfig {
    /// The paper's gains (its "simulation parameters of ADRC controller"),
    /// in radians and seconds, with these choices where it prints nothing:
    ///
    /// - α01 = 0.5 — the paper lists β01, β02 and δ01 for the outer
    ///   observer but not α01; 0.5 is Han's customary observer exponent
    ///   (between the inner observer's 0.2296 and linear).
    /// - `|r*| ≤ 0.15 rad/s` (8.6 deg/s). The MGA's pitch-acceleration
    ///   authority is about `a ≈ 1 rad/s²` (`docs/mga-aero.md`); a rate
    ///   command can be stopped without overshoot only where
    ///   `β03 |e|^α02 ≤ √(2 a |e|)`, which with β03 = 5, α02 = 0.8 holds up
    ///   to `|e| ≈ 0.015 rad`, i.e. `r* ≈ 0.17 rad/s`.
    /// - `|δz| ≤ 20 deg`, and a rate clamp of 2000 deg/s: the paper models
    ///   no actuator, and its inner feedback (β3 = 2000, α2 = 1.5,
    ///   δ2 = 0.1: a small-signal gain β3 δ2^(α2−1) = 632 1/s) needs an
    ///   elevator that fast — with a clamp below about 1000 deg/s the inner
    ///   loop falls into a rate-limit limit cycle (see
    ///   [`Self::RATE_LIMITED`] for a realistic actuator).
    ///
    /// The controller takes α and r in radians (the paper's command
    /// `α* = 3 sign(sin t) + 7` is in degrees: convert before calling).
    pub const PAPER: Self = Self {
        outer_eso: EsoGains {
            beta1: 300.0,
            beta2: 1000.0,
            alpha: 0.5,
            delta: 0.05,
        },
        outer_nlsef: Nlsef {
            beta: 5.0,
            alpha: 0.8,
            delta: 0.0001,
        },
        max_pitch_rate_cmd: 0.15,
        inner_eso: EsoGains {
            beta1: 1063.78,
            beta2: 1983.13,
            alpha: 0.2296,
            delta: 0.004296,
        },
        inner_nlsef: Nlsef {
            beta: 2000.0,
            alpha: 1.5,
            delta: 0.1,
        },
        max_elevator: 20.0 * DEG,
        max_elevator_rate: 2000.0 * DEG,
    };

    /// [`Self::PAPER`] for a realistic fin actuator: the elevator rate is
    /// clamped to 300 deg/s and the inner feedback gain lowered to
    /// β3 = 100 (small-signal bandwidth 32 1/s, still above the outer
    /// loop's ≈ 30 1/s near zero error) so that the rate clamp no longer
    /// drives a limit cycle. Everything else is the paper's.
    pub const RATE_LIMITED: Self = Self {
        inner_nlsef: Nlsef {
            beta: 100.0,
            alpha: 1.5,
            delta: 0.1,
        },
        max_elevator_rate: 300.0 * DEG,
        ..Self::PAPER
    };
}

/// One degree in radians.
const DEG: f64 = core::f64::consts::PI / 180.0;

impl Default for MgaAdrcConfig {
    fn default() -> Self {
        Self::PAPER
    }
}

/// One step's output of [`MgaAdrc::step`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElevatorCommand {
    /// Elevator deflection to apply, rad (saturated and rate-limited).
    pub delta_z: f64,
    /// The outer loop's pitch-rate command r*, rad/s (saturated).
    pub pitch_rate_cmd: f64,
    /// z11: the outer observer's estimate of α, rad. (All four estimates
    /// are those the command was computed from, before this step's update.)
    pub z11: f64,
    /// z12: the outer observer's total-disturbance estimate (≈ f_r), rad/s.
    pub z12: f64,
    /// z21: the inner observer's estimate of r, rad/s.
    pub z21: f64,
    /// z22: the inner observer's total-disturbance estimate (≈ f_α), rad/s².
    pub z22: f64,
    /// True if the elevator command hit its deflection or rate limit.
    pub elevator_limited: bool,
    /// True if the pitch-rate command hit its limit.
    pub rate_cmd_limited: bool,
}

/// The MGA's ADRC pitch cascade (paper Fig. 3, eqs. (14)–(17)).
///
/// Outer loop: `α̇ = f_r + r`; `r* = sat(β03 fal(α* − α, α02, δ02) − z12)`.
/// Its observer is driven by the *measured* pitch rate r (the input that
/// actually acts on α), so `z12` estimates `f_r` itself rather than `f_r`
/// plus the inner loop's tracking error.
///
/// Inner loop: `ṙ = f_α + g1 δz`;
/// `δz = sat((β3 fal(r* − r, α2, δ2) − z22)/g1)`, with `g1` from the caller.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MgaAdrc {
    outer: AdrcLoop,
    inner: AdrcLoop,
}

impl MgaAdrc {
    /// The cascade with zero observer states. `g1_initial` is only the
    /// inner observer's initial gain (every step passes its own).
    pub fn new(config: &MgaAdrcConfig, g1_initial: f64) -> Result<Self, AdrcError> {
        let r_max = config.max_pitch_rate_cmd;
        check_positive(r_max, "max pitch-rate command must be positive")?;
        let d_max = config.max_elevator;
        check_positive(d_max, "max elevator must be positive")?;
        let outer = AdrcLoop::new(
            config.outer_eso,
            config.outer_nlsef,
            OutputLimits {
                min: -r_max,
                max: r_max,
                rate: f64::INFINITY,
            },
            1.0,
        )?;
        let inner = AdrcLoop::new(
            config.inner_eso,
            config.inner_nlsef,
            OutputLimits {
                min: -d_max,
                max: d_max,
                rate: config.max_elevator_rate,
            },
            g1_initial,
        )?;
        Ok(Self { outer, inner })
    }

    /// Initialise at engagement: `z11 = α`, `z21 = r`, disturbance
    /// estimates 0 (or the values given), previous elevator `delta_z`.
    pub fn reset(&mut self, alpha: f64, r: f64, delta_z: f64) -> Result<(), AdrcError> {
        self.reset_with_disturbances(alpha, 0.0, r, 0.0, delta_z)
    }

    /// Initialise every observer state explicitly.
    pub fn reset_with_disturbances(
        &mut self,
        alpha: f64,
        z12: f64,
        r: f64,
        z22: f64,
        delta_z: f64,
    ) -> Result<(), AdrcError> {
        let mut outer = self.outer;
        let mut inner = self.inner;
        outer.reset(alpha, z12, 0.0)?;
        inner.reset(r, z22, delta_z)?;
        self.outer = outer;
        self.inner = inner;
        Ok(())
    }

    /// The observers' total-disturbance estimates `(z12, z22)` (the paper's
    /// Fig. 6).
    pub fn disturbance_estimates(&self) -> (f64, f64) {
        (self.outer.eso().z2(), self.inner.eso().z2())
    }

    /// The outer loop.
    pub fn outer(&self) -> &AdrcLoop {
        &self.outer
    }

    /// The inner loop.
    pub fn inner(&self) -> &AdrcLoop {
        &self.inner
    }

    /// The largest step both observers allow, s.
    pub fn max_stable_dt(&self) -> f64 {
        let a = self.outer.eso().max_stable_dt();
        let b = self.inner.eso().max_stable_dt();
        if a < b {
            a
        } else {
            b
        }
    }

    /// One control step: measured α (rad) and pitch rate r (rad/s), the
    /// command α* (rad), the current `g1 = C_mz,δz Q S l / I_zequ`
    /// (1/s² per rad) and the step `dt` (s, below [`Self::max_stable_dt`]).
    /// Returns the elevator command to hold over the next `dt`. On error the
    /// controller's state is unchanged.
    pub fn step(
        &mut self,
        alpha: f64,
        r: f64,
        alpha_cmd: f64,
        g1: f64,
        dt: f64,
    ) -> Result<ElevatorCommand, AdrcError> {
        check_finite(&[alpha, r, alpha_cmd])?;
        let mut outer = self.outer;
        let mut inner = self.inner;
        let rate = outer.step_with_input(alpha, alpha_cmd, r, dt)?;
        let elevator = inner.step(r, rate.u, g1, dt)?;
        self.outer = outer;
        self.inner = inner;
        Ok(ElevatorCommand {
            delta_z: elevator.u,
            pitch_rate_cmd: rate.u,
            z11: rate.z1,
            z12: rate.z2,
            z21: elevator.z1,
            z22: elevator.z2,
            elevator_limited: elevator.limited,
            rate_cmd_limited: rate.limited,
        })
    }
}

impl AdrcLoop {
    /// A step whose observer is driven by a measured input `u_measured`
    /// instead of the command (the cascade's outer loop, `b0 = 1`).
    fn step_with_input(
        &mut self,
        y: f64,
        reference: f64,
        u_measured: f64,
        dt: f64,
    ) -> Result<LoopOutput, AdrcError> {
        let b0 = self.eso.b0();
        let out = self.control(y, reference, b0, dt)?;
        self.observe(y, u_measured, b0, dt)?;
        self.u_prev = out.u;
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fal_is_odd_and_continuous() {
        for &(alpha, delta) in &[(0.5, 0.05), (0.2296, 0.004296), (1.5, 0.1), (0.8, 1e-4)] {
            for &e in &[0.0, 1e-6, 1e-3, 0.02, 0.3, 2.0, 50.0] {
                assert_eq!(fal(-e, alpha, delta), -fal(e, alpha, delta));
            }
            let inside = fal(delta * (1.0 - 1e-12), alpha, delta);
            let outside = fal(delta * (1.0 + 1e-12), alpha, delta);
            let edge = libm::pow(delta, alpha);
            assert!((inside - edge).abs() < 1e-10 * edge);
            assert!((outside - edge).abs() < 1e-10 * edge);
            assert!((fal(delta, alpha, delta) - edge).abs() < 1e-12 * edge);
        }
    }

    #[test]
    fn fal_branches() {
        // Linear zone: slope δ^(α−1).
        let (a, d) = (0.5, 0.04);
        assert!((fal(0.01, a, d) - 0.01 / libm::sqrt(0.04)).abs() < 1e-15);
        // Power law outside.
        assert!((fal(0.25, a, d) - 0.5).abs() < 1e-15);
        assert!((fal(-0.25, a, d) + 0.5).abs() < 1e-15);
        // α = 1 is linear everywhere.
        assert!((fal(3.0, 1.0, 0.1) - 3.0).abs() < 1e-15);
        // Monotone increasing.
        let mut prev = fal(-1.0, 0.3, 0.01);
        let mut e = -1.0;
        while e < 1.0 {
            e += 1e-3;
            let v = fal(e, 0.3, 0.01);
            assert!(v >= prev);
            prev = v;
        }
        // Degenerate δ: the power law; NaN propagates; no panic.
        assert!((fal(0.25, 0.5, 0.0) - 0.5).abs() < 1e-15);
        assert!((fal(0.25, 0.5, -1.0) - 0.5).abs() < 1e-15);
        assert!(fal(f64::NAN, 0.5, 0.1).is_nan());
        assert_eq!(fal(0.0, 0.5, 0.0), 0.0);
    }

    #[test]
    fn euler_bound() {
        let inner = MgaAdrcConfig::PAPER.inner_eso;
        let outer = MgaAdrcConfig::PAPER.outer_eso;
        let hi = inner.max_stable_dt();
        let ho = outer.max_stable_dt();
        assert!((hi - 2.173e-3).abs() < 2e-6, "{hi}");
        assert!((ho - 7.03e-3).abs() < 2e-5, "{ho}");
        // Complex-root branch: β1² < 4 β2 k.
        let g = EsoGains {
            beta1: 10.0,
            beta2: 1000.0,
            alpha: 1.0,
            delta: 1.0,
        };
        assert!((g.max_stable_dt() - 0.01).abs() < 1e-15);
    }

    #[test]
    fn rejects_bad_parameters_and_inputs() {
        let c = MgaAdrcConfig::PAPER;
        let mut bad = c;
        bad.inner_eso.alpha = 1.5;
        assert!(matches!(
            MgaAdrc::new(&bad, -3.0),
            Err(AdrcError::InvalidParameter(_))
        ));
        let mut bad = c;
        bad.outer_nlsef.delta = 0.0;
        assert!(MgaAdrc::new(&bad, -3.0).is_err());
        let mut bad = c;
        bad.max_elevator = f64::NAN;
        assert!(MgaAdrc::new(&bad, -3.0).is_err());
        assert!(matches!(
            MgaAdrc::new(&c, 0.0),
            Err(AdrcError::ControlGain { .. })
        ));

        let mut ctl = MgaAdrc::new(&c, -3.0).unwrap();
        ctl.reset(0.1, 0.0, 0.0).unwrap();
        let before = ctl;
        assert_eq!(
            ctl.step(f64::NAN, 0.0, 0.1, -3.0, 1e-3),
            Err(AdrcError::NonFiniteInput)
        );
        assert_eq!(
            ctl.step(0.1, 0.0, 0.1, 0.0, 1e-3),
            Err(AdrcError::ControlGain { b0: 0.0 })
        );
        assert_eq!(
            ctl.step(0.1, 0.0, 0.1, f64::INFINITY, 1e-3),
            Err(AdrcError::ControlGain { b0: f64::INFINITY })
        );
        assert_eq!(
            ctl.step(0.1, 0.0, 0.1, -3.0, 0.0),
            Err(AdrcError::InvalidStep)
        );
        assert!(matches!(
            ctl.step(0.1, 0.0, 0.1, -3.0, 0.01),
            Err(AdrcError::StepTooLarge { .. })
        ));
        // Failed steps change nothing.
        assert_eq!(ctl, before);
        assert!(ctl.step(0.1, 0.0, 0.1, -3.0, 1e-3).is_ok());
    }

    #[test]
    fn limits_hold() {
        let c = MgaAdrcConfig::PAPER;
        let mut ctl = MgaAdrc::new(&c, -3.0).unwrap();
        ctl.reset(0.0, 0.0, 0.0).unwrap();
        let dt = 1e-3;
        let mut prev = 0.0;
        for _ in 0..200 {
            // A huge α error: both limits engage.
            let cmd = ctl.step(0.0, 0.0, 1.0, -3.0, dt).unwrap();
            assert!(cmd.delta_z.abs() <= c.max_elevator);
            assert!((cmd.delta_z - prev).abs() <= c.max_elevator_rate * dt * (1.0 + 1e-12));
            assert!(cmd.pitch_rate_cmd.abs() <= c.max_pitch_rate_cmd);
            prev = cmd.delta_z;
        }
        assert_eq!(prev, -c.max_elevator);
    }
}
