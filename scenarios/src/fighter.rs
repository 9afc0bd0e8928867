//! Seed 001's scenarios: the cobra and the Herbst manoeuvre of the combat
//! aircraft, flown by the cascaded sliding-mode controller
//! (`kanegen_flight::smc`) with and without firing the port store just
//! before the manoeuvre, with the nominal, ad-hoc and accurate controllers.
//!
//! The plant is the generated variable-mass model
//! `kanegen_kernels::aircraft_ejection` (body axes at the reference point o
//! in the plane of symmetry, quaternion attitude): its `rhs` gives the
//! rates of the position, of the Euler parameters (ė = ½ e ⊗ ω, regular
//! through θ = 90°, which the cobra passes) and of the speeds with the
//! current mass properties, its `normalized_q` renormalises the quaternion
//! after each step, and its `impulse_response` gives the jump of the speeds
//! when the 900 kg store leaves with 100 m/s forward and 10 m/s down relative
//! to the aircraft (eq. 52, mass properties before the ejection); the mass
//! properties then change by the store's point mass. Aerodynamics, thrust vectoring, actuators
//! (first order, position and rate limits) and ±10 % random uncertainty on
//! the aerodynamic data come from `kanegen_flight` (`docs/seed001-aero.md`).
//! RK4 at 2 ms; trim at Mach 0.6, 3000 m.
//!
//! The margin estimate follows the paper's §3.2: a pure gain k (or a pure
//! delay τ) is inserted between the controller and the actuators of the
//! nominal Herbst until the closed loop no longer settles; the gain margin
//! is 20 log₁₀ k_c, the phase margin ω τ_c at the frequency of the resulting
//! oscillation.
//!
//! The module by what it does: the plant is `kanegen_loops::fighter` (the
//! aircraft and its RK4 step on the generated kernels), [`flight`] (one closed-loop run: trim, SMC,
//! actuators, the store's firing), [`summary`] (a run's figures),
//! [`margins`] (the §3.2 estimate) and [`report`] (the CSV, figures and
//! summary of `kanegen simulate cobra|herbst`).

mod flight;
mod margins;
mod report;
mod summary;

pub use flight::{fly, fly_until_departure, Departure};
pub use kanegen_flight::attitude::{wrap, State};
pub use margins::{margins, ChannelMargins};
pub use report::{run_cobra, run_herbst};
pub use summary::{opposite_deviation, summarise, Summary};

use kanegen_flight::smc::SmcVariant;

pub(super) const DEG: f64 = std::f64::consts::PI / 180.0;
pub(super) const DT: f64 = 0.002;
/// The store is fired just before the manoeuvre starts (t = 5 s).
pub(super) const FIRE_TIME: f64 = 4.9;

/// The manoeuvres.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Manoeuvre {
    /// Pitch up past the vertical and back.
    Cobra,
    /// High-α turn reversal.
    Herbst,
}

/// Where the margin estimate's gain and delay are inserted (§3.2: one
/// channel at a time).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Channel {
    /// Every effector.
    All,
    /// The longitudinal (α) channel: stabilator and pitch vectoring.
    Alpha,
    /// The lateral–directional (bank) channel: aileron, rudder, yaw
    /// vectoring.
    Bank,
}

/// One closed-loop run's setting.
#[derive(Clone, Copy, Debug)]
pub struct RunSpec {
    /// Which manoeuvre.
    pub manoeuvre: Manoeuvre,
    /// Fire the port store at t = 4.9 s.
    pub ejection: bool,
    /// The controller.
    pub variant: SmcVariant,
    /// Loop gain inserted between controller and actuators (1: none).
    pub loop_gain: f64,
    /// Pure delay inserted there, s (0: none).
    pub delay: f64,
    /// The channel the gain and delay act on.
    pub channel: Channel,
    /// Seed of the ±10 % aerodynamic uncertainty.
    pub seed: u64,
}

impl RunSpec {
    /// The symmetric aircraft (no store fired) under the nominal SMC with
    /// nothing inserted, uncertainty seed 1.
    pub fn nominal(manoeuvre: Manoeuvre) -> Self {
        Self {
            manoeuvre,
            ejection: false,
            variant: SmcVariant::Nominal,
            loop_gain: 1.0,
            delay: 0.0,
            channel: Channel::All,
            seed: 1,
        }
    }

    fn label(&self) -> String {
        let ej = if self.ejection {
            "store fired"
        } else {
            "no ejection"
        };
        format!("{:?} SMC, {ej}", self.variant)
    }
}

pub use kanegen_loops::fighter::Sample;

/// The four runs of a manoeuvre: symmetric, then the store fired with each
/// controller.
pub fn runs(manoeuvre: Manoeuvre) -> [RunSpec; 4] {
    let spec = |ejection, variant| RunSpec {
        ejection,
        variant,
        ..RunSpec::nominal(manoeuvre)
    };
    [
        spec(false, SmcVariant::Nominal),
        spec(true, SmcVariant::Nominal),
        spec(true, SmcVariant::AdHoc),
        spec(true, SmcVariant::Accurate),
    ]
}
