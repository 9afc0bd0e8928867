//! The scenarios' one error type, hand-written (this crate's dependency
//! tree stays free of `syn`, so no `thiserror`): [`Error`], what a run, a
//! margin estimate or a report of `kanegen simulate` can fail with, and
//! [`WriteError`], a file that could not be written, with its path.

use crate::fighter::{Channel, Departure};
use crate::figures::FigureError;
use crate::rotor::RotorError;
use kanegen_flight::actuators::ActuatorError;
use kanegen_flight::adrc::AdrcError;
use kanegen_flight::atmosphere::AtmosphereError;
use kanegen_flight::fighter_aero::TrimError;
use kanegen_flight::mga_aero::AeroError;
use kanegen_flight::smc::SmcError;
use kanegen_loops::RunError;
use std::fmt;
use std::path::PathBuf;

/// A file of a scenario could not be written (the path is named).
#[derive(Debug)]
pub struct WriteError {
    /// The file.
    pub path: PathBuf,
    /// Why.
    pub source: std::io::Error,
}

impl fmt::Display for WriteError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.path.display(), self.source)
    }
}

impl std::error::Error for WriteError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(&self.source)
    }
}

/// Why a scenario (seed 000's MGA, seed 001's fighter) failed.
#[derive(Debug)]
pub enum Error {
    /// The fighter has no level-flight trim.
    Trim(TrimError),
    /// The fighter's controller could not be made.
    Smc(SmcError),
    /// The fighter's actuators refused a position or a command.
    Actuators(ActuatorError),
    /// The fighter's store could not be fired.
    FireStore(RunError),
    /// A fighter run that had to finish departed from controlled flight.
    Departure(Departure),
    /// The margins' bisection found no upper bound: the channel still
    /// settles at the largest gain or delay tried.
    StillSettles {
        /// The channel.
        channel: Channel,
        /// The largest value tried.
        at: f64,
    },
    /// The MGA's start is outside the atmosphere model.
    Atmosphere(AtmosphereError),
    /// The MGA has no trim elevator at the start.
    ElevatorTrim(AeroError),
    /// The MGA's controller refused its configuration or its initial state.
    Adrc(AdrcError),
    /// The MGA's controller refused a step at time `t` (s).
    AdrcStep {
        /// When.
        t: f64,
        /// Why.
        error: AdrcError,
    },
    /// The MGA's plant failed at time `t` (s).
    Plant {
        /// When.
        t: f64,
        /// Why.
        error: RunError,
    },
    /// Seed 002's helicopter could not be trimmed or flown.
    Rotor(RotorError),
    /// A CSV or summary file could not be written.
    Write(WriteError),
    /// A figure could not be written.
    Figure(FigureError),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Trim(e) => write!(f, "trim: {e}"),
            Error::Smc(e) => write!(f, "{e}"),
            Error::Actuators(e) => write!(f, "{e}"),
            Error::FireStore(e) => write!(f, "{e}"),
            Error::Departure(e) => write!(f, "{e}"),
            Error::StillSettles { channel, at } => {
                write!(f, "{channel:?} channel: still settles at {at}")
            }
            Error::Atmosphere(e) => write!(f, "{e}"),
            Error::ElevatorTrim(e) => write!(f, "{e}"),
            Error::Adrc(e) => write!(f, "{e}"),
            Error::AdrcStep { t, error } => write!(f, "t = {t:.3} s: {error}"),
            Error::Plant { t, error } => write!(f, "t = {t:.3} s: {error}"),
            Error::Rotor(e) => write!(f, "{e}"),
            Error::Write(e) => write!(f, "{e}"),
            Error::Figure(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Error::Write(e) => Some(e),
            Error::Figure(e) => Some(e),
            _ => None,
        }
    }
}

impl From<WriteError> for Error {
    fn from(e: WriteError) -> Self {
        Error::Write(e)
    }
}

impl From<RotorError> for Error {
    fn from(e: RotorError) -> Self {
        Error::Rotor(e)
    }
}

impl From<FigureError> for Error {
    fn from(e: FigureError) -> Self {
        Error::Figure(e)
    }
}
