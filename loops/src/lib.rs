//! Fixed-step RK4 loops over the generated kernels, generic over the
//! precision (`f32`, `f64`), `#![no_std]`, without heap or panics: the same
//! code runs in the firmware on the emulated Cortex-M4F (`firmware/`) and on
//! the host, whose results the firmware's are compared with.
//!
//! - [`open_loop`]: every model of the generated registry with a slice
//!   right-hand side (`registry::ModelKernels::rhs_f64`/`rhs_f32`), from the
//!   values of [`setup`] (defaults, or a model's own where the defaults make
//!   no sense), with constant specified functions and inputs. A model added
//!   to the registry is flown without any change here.
//! - [`mga_adrc`]: the morphing glide aircraft (seed 000) under
//!   `kanegen-flight`'s ADRC, the loop of `kanegen simulate mga-adrc`
//!   (`scenarios/src/mga_adrc.rs`) with the plant kernels in `T`; the
//!   atmosphere, aerodynamics and controller are f64 (as `kanegen-flight` is).
//! - [`compare`]: the relative deviation of two trajectories.
//! - [`fighter`]: seed 001's plant (the generated `aircraft_ejection` with
//!   the fighter aerodynamics), flown by the cobra/Herbst scenarios and the
//!   flight tests.
//! - [`integrate`]: the one fixed-step RK4 of the tree, which these loops,
//!   the scenarios and the flight and reference tests step with.
//!
//! Results go to a [`Sink`] as f64 values (exact for f32 runs): one sample
//! every [`Options::sample_every`] steps, then the run's [`Outcome`].
//!
//! No unsafe code and no panic path outside tests: the workspace's lints
//! (`[workspace.lints]` in the root `Cargo.toml`).
#![no_std]

pub mod compare;
pub mod fighter;
pub mod integrate;
pub mod mga_adrc;
pub mod open_loop;
pub mod precision;
pub mod setup;

pub use compare::nan_max;
pub use precision::Precision;

use kanegen_kernels::KernelError;

/// Where a run's results go.
pub trait Sink {
    /// A run starts: its name, precision and number of values per sample.
    fn begin(&mut self, run: &str, precision: &str, channels: usize);
    /// One sample: the step and its values (`t` first).
    fn sample(&mut self, step: usize, values: &[f64]);
    /// The run is over.
    fn end(&mut self, outcome: Outcome);
}

/// Step, length and sampling of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Time step (and controller period), s.
    pub dt: f64,
    /// Number of steps.
    pub steps: usize,
    /// A sample every this many steps (0 is taken as 1).
    pub sample_every: usize,
}

impl Options {
    /// What the firmware flies: 1 s at 1 kHz, a sample every 10 ms.
    pub const FIRMWARE: Options = Options {
        dt: 1e-3,
        steps: 1000,
        sample_every: 10,
    };

    fn sampled(&self, step: usize) -> bool {
        matches!(step.checked_rem(self.sample_every.max(1)), Some(0)) || step == self.steps
    }
}

/// Why a run stopped early.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RunError {
    /// A kernel failed (a non-positive pivot of the mass matrix, or a length).
    Kernel(KernelError),
    /// The altitude left the atmosphere model's range.
    Atmosphere,
    /// The aerodynamic model refused the state.
    Aerodynamics,
    /// The controller refused its inputs.
    Controller,
}

impl RunError {
    /// A number for reports: 100 + i for pivot i, 200 + i for singular
    /// configuration i, 2 for a length, 3 the atmosphere, 4 the
    /// aerodynamics, 5 the controller.
    pub fn code(&self) -> u32 {
        match self {
            RunError::Kernel(KernelError::NonPositivePivot { index }) => {
                u32::try_from(*index).map_or(u32::MAX, |i| i.saturating_add(100))
            }
            RunError::Kernel(KernelError::SingularConfiguration { index }) => {
                u32::try_from(*index).map_or(u32::MAX, |i| i.saturating_add(200))
            }
            RunError::Kernel(KernelError::Length { .. }) => 2,
            RunError::Atmosphere => 3,
            RunError::Aerodynamics => 4,
            RunError::Controller => 5,
        }
    }
}

impl core::fmt::Display for RunError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            RunError::Kernel(e) => write!(f, "{e}"),
            RunError::Atmosphere => f.write_str("the altitude left the atmosphere model's range"),
            RunError::Aerodynamics => f.write_str("the aerodynamic model refused the state"),
            RunError::Controller => f.write_str("the controller refused its inputs"),
        }
    }
}

impl From<KernelError> for RunError {
    fn from(e: KernelError) -> Self {
        RunError::Kernel(e)
    }
}

/// Why a run was not flown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Skip {
    /// The model has no slice right-hand side (not of the uniform Kane form).
    NoRhs,
    /// The model is larger than the loops' fixed buffers.
    TooLarge,
}

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// Every step was taken.
    Completed {
        /// steps taken
        steps: usize,
    },
    /// A step failed; the samples before it were delivered.
    Failed {
        /// the step that failed
        step: usize,
        /// why
        error: RunError,
    },
    /// Not flown.
    Skipped(Skip),
}
