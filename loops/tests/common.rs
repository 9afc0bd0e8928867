//! A sink that keeps one run, and the MGA's closed loop flown into one.

use kanegen_flight::adrc::MgaAdrcConfig;
use kanegen_loops::{mga_adrc, Options, Outcome, Precision, Sink};

/// Every sample of one run and its outcome.
#[derive(Default)]
pub struct Keep {
    /// (step, values) of each sample.
    pub samples: Vec<(usize, Vec<f64>)>,
    /// How the run ended, once it has.
    pub outcome: Option<Outcome>,
}

impl Sink for Keep {
    fn begin(&mut self, _: &str, _: &str, _: usize) {}
    fn sample(&mut self, step: usize, values: &[f64]) {
        self.samples.push((step, values.to_vec()));
    }
    fn end(&mut self, outcome: Outcome) {
        self.outcome = Some(outcome);
    }
}

/// The MGA under the paper's ADRC (`MgaAdrcConfig::PAPER`) in `T` at 1 kHz:
/// `steps` steps, a sample every `sample_every`.
pub fn mga_paper<T: Precision>(steps: usize, sample_every: usize) -> Keep {
    let opts = Options {
        dt: 1e-3,
        steps,
        sample_every,
    };
    let mut k = Keep::default();
    mga_adrc::run::<T>(&opts, &MgaAdrcConfig::PAPER, &mut k);
    k
}
