//! The comparison itself: both sides evaluated over a seeded sample of a
//! [`Space`], the worst relative error per named channel with the state
//! that produced it, and a readable [`Report`].

use crate::{rel_err, Error, Space, Worst};
use core::convert::Infallible;
use core::fmt;

/// What one side of a comparison returns at a state: its outputs, in the
/// order of the comparison's channels, or a failure to evaluate.
///
/// Implemented for `[f64; N]`, `Vec<f64>` and `&[f64]` (a side that cannot
/// fail: its error is [`Infallible`]) and for `Result<T, E>` of those with
/// any `E: Display` (a generated kernel's `Result<[f64; N], KernelError>`,
/// whose error passes through as it is): an `Err` is a failure of the
/// comparison, never skipped, and the report prints it.
pub trait Outputs {
    /// Why the side failed to evaluate.
    type Error: fmt::Display;
    /// The outputs, or why there are none.
    fn outputs(self) -> Result<Vec<f64>, Self::Error>;
}

impl<const N: usize> Outputs for [f64; N] {
    type Error = Infallible;
    fn outputs(self) -> Result<Vec<f64>, Infallible> {
        Ok(self.to_vec())
    }
}

impl Outputs for Vec<f64> {
    type Error = Infallible;
    fn outputs(self) -> Result<Vec<f64>, Infallible> {
        Ok(self)
    }
}

impl Outputs for &[f64] {
    type Error = Infallible;
    fn outputs(self) -> Result<Vec<f64>, Infallible> {
        Ok(self.to_vec())
    }
}

impl<T: Outputs<Error = Infallible>, E: fmt::Display> Outputs for Result<T, E> {
    type Error = E;
    fn outputs(self) -> Result<Vec<f64>, E> {
        self.map(|v| match v.outputs() {
            Ok(v) => v,
            Err(never) => match never {},
        })
    }
}

/// A comparison of a generated kernel (or any function under test) with a
/// hand-written reference over a [`Space`]: `samples` states drawn with
/// `seed`, outputs compared channel by channel by [`rel_err`] with the
/// reference (hand-written) side as the denominator, floored at `floor`.
///
/// Defaults: seed 0, 1000 samples, floor 1.0.
#[derive(Clone, Debug)]
pub struct Comparison {
    space: Space,
    channels: Vec<String>,
    seed: u64,
    samples: usize,
    floor: f64,
}

impl Comparison {
    /// A comparison over `space` of outputs named `channels` (in the order
    /// both sides return them).
    pub fn new<S: Into<String>>(space: Space, channels: impl IntoIterator<Item = S>) -> Self {
        Self {
            space,
            channels: channels.into_iter().map(Into::into).collect(),
            seed: 0,
            samples: 1000,
            floor: 1.0,
        }
    }

    /// The sampler's seed (the same seed draws the same states).
    pub fn seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// How many states are drawn.
    pub fn samples(mut self, samples: usize) -> Self {
        self.samples = samples;
        self
    }

    /// The magnitude below which errors are absolute (see [`rel_err`]).
    pub fn floor(mut self, floor: f64) -> Self {
        self.floor = floor;
        self
    }

    /// Evaluates both sides at every sampled state and reports.
    ///
    /// A misconfigured comparison (bad space, a side returning the wrong
    /// number of outputs, no samples) is an [`Error`]; a disagreement, a NaN
    /// or infinite output and a side's `Err` are in the [`Report`], as
    /// failures.
    ///
    /// ```
    /// use kanegen_compare::{Comparison, Space};
    /// // a kernel that fails for x < 0 (a guarded pivot, say)
    /// let kernel = |x: &[f64]| if x[0] < 0.0 { Err("pivot") } else { Ok([x[0].sqrt()]) };
    /// let hand = |x: &[f64]| [x[0].abs().sqrt()];
    /// let report = Comparison::new(Space::new(["x"]).range("x", -1.0, 1.0), ["y"])
    ///     .run(kernel, hand)
    ///     .unwrap();
    /// assert!(!report.is_within(1.0));
    /// assert!(report.to_string().contains("pivot"));
    /// ```
    pub fn run<G, H>(
        &self,
        mut generated: impl FnMut(&[f64]) -> G,
        mut hand: impl FnMut(&[f64]) -> H,
    ) -> Result<Report, Error>
    where
        G: Outputs,
        H: Outputs,
    {
        if self.samples == 0 {
            return Err(Error::NoSamples);
        }
        for (i, c) in self.channels.iter().enumerate() {
            if self.channels[..i].contains(c) {
                return Err(Error::DuplicateName(c.clone()));
            }
        }
        let mut draw = self.space.sampler(self.seed)?;
        let n = self.channels.len();
        let mut states = Vec::with_capacity(self.samples);
        let mut values = Vec::with_capacity(self.samples);
        let mut worst: Vec<Worst<usize>> = vec![Worst::located(); n];
        let mut failed = Vec::new();
        let mut failed_count = 0;
        for k in 0..self.samples {
            let x = draw();
            let sides = (generated(&x).outputs(), hand(&x).outputs());
            let (g, h) = match sides {
                (Ok(g), Ok(h)) => (g, h),
                (g, h) => {
                    failed_count += 1;
                    if failed.len() < 3 {
                        let message = match (g, h) {
                            (Err(e), _) => format!("generated: {e}"),
                            (_, Err(e)) => format!("hand-written: {e}"),
                            _ => String::new(),
                        };
                        failed.push(Failure {
                            sample: k,
                            message,
                            state: x.clone(),
                        });
                    }
                    states.push(x);
                    values.push((Vec::new(), Vec::new()));
                    continue;
                }
            };
            for (side, got) in [("generated", g.len()), ("hand-written", h.len())] {
                if got != n {
                    return Err(Error::OutputCount { side, got, want: n });
                }
            }
            for c in 0..n {
                worst[c].record_at(rel_err(g[c], h[c], self.floor), k);
            }
            states.push(x);
            values.push((g, h));
        }
        let channels = self
            .channels
            .iter()
            .zip(worst)
            .enumerate()
            .map(|(c, (name, worst))| {
                let at = worst.at().copied();
                Channel {
                    name: name.clone(),
                    state: at.map(|k| states[k].clone()),
                    got: at.and_then(|k| values[k].0.get(c).copied()),
                    want: at.and_then(|k| values[k].1.get(c).copied()),
                    worst,
                }
            })
            .collect();
        Ok(Report {
            names: self.space.names().to_vec(),
            channels,
            samples: self.samples,
            seed: self.seed,
            floor: self.floor,
            failed,
            failed_count,
        })
    }
}

/// One output channel's result: its worst error and where.
#[derive(Clone, Debug)]
pub struct Channel {
    /// The channel's name.
    pub name: String,
    /// Its worst relative error, and the sample number where it occurred.
    pub worst: Worst<usize>,
    /// The state of that sample, in the space's order.
    pub state: Option<Vec<f64>>,
    /// The generated side's value there.
    pub got: Option<f64>,
    /// The hand-written side's value there.
    pub want: Option<f64>,
}

#[derive(Clone, Debug)]
struct Failure {
    sample: usize,
    message: String,
    state: Vec<f64>,
}

/// The result of a [`Comparison::run`]; `Display` prints it as a table.
#[derive(Clone, Debug)]
pub struct Report {
    names: Vec<String>,
    channels: Vec<Channel>,
    samples: usize,
    seed: u64,
    floor: f64,
    failed: Vec<Failure>,
    failed_count: usize,
}

impl Report {
    /// The channels, in order.
    pub fn channels(&self) -> &[Channel] {
        &self.channels
    }

    /// The channel named `name`.
    pub fn channel(&self, name: &str) -> Option<&Channel> {
        self.channels.iter().find(|c| c.name == name)
    }

    /// The worst error over all channels (NaN if any was NaN).
    pub fn worst(&self) -> f64 {
        let mut w = Worst::new();
        for c in &self.channels {
            w.record(c.worst.value());
        }
        w.value()
    }

    /// Samples at which a side returned an `Err`.
    pub fn failed_evaluations(&self) -> usize {
        self.failed_count
    }

    /// Every sample evaluated on both sides, no output NaN or infinite, and
    /// every channel's worst error ≤ `tol`.
    pub fn is_within(&self, tol: f64) -> bool {
        self.failed_count == 0 && self.channels.iter().all(|c| c.worst.is_within(tol))
    }

    /// Panics with the report, and the state of every channel over `tol`,
    /// unless [`Report::is_within`] `tol`.
    #[track_caller]
    pub fn assert_within(&self, tol: f64) {
        if self.is_within(tol) {
            return;
        }
        let mut text = format!("comparison failed at tolerance {tol:e}\n{self}");
        for c in &self.channels {
            if !c.worst.is_within(tol) {
                if let Some(state) = &c.state {
                    text.push_str(&format!(
                        "\n{} at sample {}: {}",
                        c.name,
                        c.worst.at().copied().unwrap_or(0),
                        self.state_text(state)
                    ));
                }
            }
        }
        panic!("{text}");
    }

    fn state_text(&self, state: &[f64]) -> String {
        self.names
            .iter()
            .zip(state)
            .map(|(n, v)| format!("{n} = {v:e}"))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{} samples (seed {}), relative error floored at {:e}",
            self.samples, self.seed, self.floor
        )?;
        let width = self
            .channels
            .iter()
            .map(|c| c.name.chars().count())
            .max()
            .unwrap_or(0)
            .max(7);
        writeln!(
            f,
            "  {:width$}  {:>10}  {:>23}  {:>23}  {:>6}  non-finite",
            "channel", "worst", "generated", "hand-written", "sample"
        )?;
        for c in &self.channels {
            let num = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:e}"));
            writeln!(
                f,
                "  {:width$}  {:>10.3e}  {:>23}  {:>23}  {:>6}  {}",
                c.name,
                c.worst.value(),
                num(c.got),
                num(c.want),
                c.worst.at().map_or("-".to_string(), |k| k.to_string()),
                c.worst.failures()
            )?;
        }
        let mut overall = Worst::located();
        for (i, c) in self.channels.iter().enumerate() {
            overall.record_at(c.worst.value(), i);
        }
        if let Some(c) = overall.at().map(|&i| &self.channels[i]) {
            if let Some(state) = &c.state {
                writeln!(f, "  worst state ({}): {}", c.name, self.state_text(state))?;
            }
        }
        if self.failed_count > 0 {
            writeln!(f, "  {} samples failed to evaluate:", self.failed_count)?;
            for e in &self.failed {
                writeln!(
                    f,
                    "    sample {}: {} at {}",
                    e.sample,
                    e.message,
                    self.state_text(&e.state)
                )?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn space() -> Space {
        Space::new(["a", "b"])
            .range("a", -2.0, 2.0)
            .range("b", 0.5, 1.5)
    }

    #[test]
    fn a_nan_output_fails_and_is_reported_with_its_state() {
        let kernel = |x: &[f64]| [x[0] * x[1], if x[0] > 1.5 { f64::NAN } else { x[1] }];
        let hand = |x: &[f64]| [x[0] * x[1], x[1]];
        let r = Comparison::new(space(), ["ab", "b"])
            .seed(3)
            .run(kernel, hand)
            .unwrap();
        assert!(r.channel("ab").unwrap().worst.is_within(1e-15));
        let b = r.channel("b").unwrap();
        assert!(b.worst.value().is_nan());
        assert!(b.state.as_ref().unwrap()[0] > 1.5, "the NaN's own state");
        assert!(!r.is_within(f64::INFINITY));
        assert!(r.worst().is_nan());
        let text = std::panic::catch_unwind(|| r.assert_within(1.0))
            .unwrap_err()
            .downcast::<String>()
            .unwrap();
        assert!(
            text.contains("b at sample") && text.contains("a = "),
            "{text}"
        );
    }

    #[test]
    fn the_worst_state_is_the_one_that_produced_the_worst_error() {
        // error 1e-9·a²·|a| / max(|a|, 1) grows with |a|: the worst sample
        // is the one of largest |a|
        let kernel = |x: &[f64]| [x[0] + 1e-9 * x[0] * x[0] * x[0].abs()];
        let hand = |x: &[f64]| [x[0]];
        let r = Comparison::new(space(), ["a"])
            .samples(200)
            .run(kernel, hand)
            .unwrap();
        let c = &r.channels()[0];
        let a = c.state.as_ref().unwrap()[0];
        let mut largest = Worst::located();
        let mut draw = space().sampler(0).unwrap();
        for k in 0..200 {
            largest.record_at(draw()[0].abs(), k);
        }
        assert_eq!(c.worst.at(), largest.at());
        assert_eq!(a.abs(), largest.value());
        assert!(r.is_within(4.01e-9) && !r.is_within(1e-10));
    }

    #[test]
    fn kernel_errors_are_failures() {
        let kernel = |x: &[f64]| {
            if x[0] < -1.9 {
                Err("pivot")
            } else {
                Ok([x[0]])
            }
        };
        let r = Comparison::new(space(), ["a"])
            .samples(400)
            .run(kernel, |x: &[f64]| [x[0]])
            .unwrap();
        assert!(r.failed_evaluations() > 0);
        assert!(!r.is_within(1.0));
        assert!(
            r.channels()[0].worst.is_within(0.0),
            "the evaluated samples agree"
        );
    }

    #[test]
    fn misconfiguration_is_a_typed_error() {
        let same = |x: &[f64]| [x[0]];
        let missing = Comparison::new(Space::new(["a", "b"]).range("a", 0.0, 1.0), ["a"]);
        assert_eq!(
            missing.run(same, same).unwrap_err(),
            Error::MissingRange("b".into())
        );
        let reversed = Comparison::new(Space::new(["a"]).range("a", 1.0, 0.0), ["a"]);
        assert!(matches!(
            reversed.run(same, same),
            Err(Error::BadRange { .. })
        ));
        let nan = Comparison::new(Space::new(["a"]).range("a", f64::NAN, 0.0), ["a"]);
        assert!(matches!(nan.run(same, same), Err(Error::BadRange { .. })));
        let count = Comparison::new(space(), ["a", "b"]);
        assert!(matches!(
            count.run(same, same),
            Err(Error::OutputCount {
                got: 1,
                want: 2,
                ..
            })
        ));
        let dup = Space::new(["a", "a"]).rest(0.0, 1.0);
        assert_eq!(dup.check().unwrap_err(), Error::DuplicateName("a".into()));
        assert_eq!(
            Comparison::new(space(), ["a"])
                .samples(0)
                .run(same, same)
                .unwrap_err(),
            Error::NoSamples
        );
    }

    #[test]
    fn the_seed_fixes_the_states_and_a_new_seed_changes_them() {
        let mut a = space().sampler(1).unwrap();
        let mut b = space().sampler(1).unwrap();
        let mut c = space().sampler(2).unwrap();
        let (xa, xb, xc) = (a(), b(), c());
        assert_eq!(xa, xb);
        assert_ne!(xa, xc);
        for _ in 0..1000 {
            let x = a();
            assert!((-2.0..=2.0).contains(&x[0]) && (0.5..=1.5).contains(&x[1]));
        }
    }

    #[test]
    fn the_report_names_every_channel() {
        let f = |x: &[f64]| [x[0], x[1]];
        let r = Comparison::new(space(), ["alpha", "beta"])
            .run(f, f)
            .unwrap();
        let text = r.to_string();
        assert!(
            text.contains("alpha") && text.contains("beta") && text.contains("1000 samples"),
            "{text}"
        );
    }
}
