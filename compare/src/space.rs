//! The sampled space: one range per named input, seeded sampling, and a
//! [`proptest`] strategy for shrinking.

use crate::{Error, Manifest};
use proptest::test_runner::{RngAlgorithm, TestRng};
use rand_core_shim::uniform;

/// Named inputs in kernel order, each with the range `[lo, hi]` it is
/// sampled from. Names are unique; a range for an unknown name, a missing
/// range, or a reversed or non-finite range is an [`Error`] when the space is
/// used (reported by [`Space::check`], [`Space::sampler`] and
/// [`crate::Comparison::run`]), never a panic.
///
/// ```
/// use kanegen_compare::Space;
/// let space = Space::new(["theta", "omega"])
///     .range("theta", -1.0, 1.0)
///     .range("omega", 0.0, 0.0); // a fixed value
/// let mut draw = space.sampler(42).unwrap();
/// let x = draw();
/// assert!(x[0].abs() <= 1.0 && x[1] == 0.0);
/// assert_eq!(space.sampler(42).unwrap()(), x); // the seed fixes the draw
///
/// let bad = Space::new(["theta"]).range("thta", -1.0, 1.0);
/// assert!(bad.check().unwrap_err().to_string().contains("thta"));
/// ```
#[derive(Clone, Debug)]
pub struct Space {
    names: Vec<String>,
    ranges: Vec<Option<(f64, f64)>>,
    problems: Vec<Error>,
}

impl Space {
    /// A space over these names, in this order, with no ranges yet.
    pub fn new<S: Into<String>>(names: impl IntoIterator<Item = S>) -> Self {
        let names: Vec<String> = names.into_iter().map(Into::into).collect();
        let mut problems = Vec::new();
        for (i, n) in names.iter().enumerate() {
            if names[..i].contains(n) {
                problems.push(Error::DuplicateName(n.clone()));
            }
        }
        Self {
            ranges: vec![None; names.len()],
            names,
            problems,
        }
    }

    /// A space over the members of a manifest's groups, in kernel order
    /// (`&["q", "u"]` for a Kane kernel's state).
    ///
    /// ```
    /// use kanegen_compare::{Manifest, Space};
    /// let m = Manifest::from_json(r#"{"model": "p", "groups": [
    ///     {"name": "q", "members": [{"name": "theta"}]},
    ///     {"name": "u", "members": [{"name": "omega"}]}]}"#).unwrap();
    /// let space = Space::from_manifest(&m, &["q", "u"]).unwrap();
    /// assert_eq!(space.names(), ["theta", "omega"]);
    /// ```
    pub fn from_manifest(manifest: &Manifest, groups: &[&str]) -> Result<Self, Error> {
        Ok(Self::new(manifest.names(groups)?))
    }

    /// Gives `name` the range `[lo, hi]` (`lo == hi` fixes the value).
    pub fn range(mut self, name: &str, lo: f64, hi: f64) -> Self {
        match self.names.iter().position(|n| n == name) {
            Some(i) => {
                if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
                    self.problems.push(Error::BadRange {
                        name: name.into(),
                        lo,
                        hi,
                    });
                }
                self.ranges[i] = Some((lo, hi));
            }
            None => self
                .problems
                .push(Error::UnknownName(name.into(), self.names.join(", "))),
        }
        self
    }

    /// Gives every name that has no range yet the range `[lo, hi]`.
    pub fn rest(mut self, lo: f64, hi: f64) -> Self {
        for i in 0..self.names.len() {
            if self.ranges[i].is_none() {
                let name = self.names[i].clone();
                self = self.range(&name, lo, hi);
            }
        }
        self
    }

    /// The names, in order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The first problem with the space, if any.
    pub fn check(&self) -> Result<(), Error> {
        if let Some(e) = self.problems.first() {
            return Err(e.clone());
        }
        match self.ranges.iter().position(Option::is_none) {
            Some(i) => Err(Error::MissingRange(self.names[i].clone())),
            None => Ok(()),
        }
    }

    fn bounds(&self) -> Result<Vec<(f64, f64)>, Error> {
        self.check()?;
        Ok(self.ranges.iter().flatten().copied().collect())
    }

    /// A reproducible sampler: each call draws one point, uniformly in every
    /// range, from a ChaCha generator seeded with `seed`.
    pub fn sampler(&self, seed: u64) -> Result<impl FnMut() -> Vec<f64>, Error> {
        let bounds = self.bounds()?;
        let mut key = [0u8; 32];
        key[..8].copy_from_slice(&seed.to_le_bytes());
        let mut rng = TestRng::from_seed(RngAlgorithm::ChaCha, &key);
        Ok(move || {
            bounds
                .iter()
                .map(|&(lo, hi)| uniform(&mut rng, lo, hi))
                .collect()
        })
    }

    /// A [`proptest`] strategy drawing points of the space, for a
    /// `proptest!` test that shrinks a failing state toward a simple one
    /// (a fixed value is the one-point range `lo..=hi` with lo = hi).
    ///
    /// ```
    /// use kanegen_compare::Space;
    /// use proptest::strategy::{Strategy, ValueTree};
    /// use proptest::test_runner::TestRunner;
    /// let space = Space::new(["x", "y"]).rest(-2.0, 2.0);
    /// let mut runner = TestRunner::deterministic();
    /// let x = space.strategy().unwrap().new_tree(&mut runner).unwrap().current();
    /// assert!(x.len() == 2 && x.iter().all(|v| v.abs() <= 2.0));
    /// ```
    pub fn strategy(&self) -> Result<Vec<std::ops::RangeInclusive<f64>>, Error> {
        Ok(self.bounds()?.into_iter().map(|(lo, hi)| lo..=hi).collect())
    }
}

mod rand_core_shim {
    //! A uniform draw in `[lo, hi]` from proptest's generator, without a
    //! direct `rand` dependency.
    use proptest::test_runner::TestRng;

    pub(super) fn uniform(rng: &mut TestRng, lo: f64, hi: f64) -> f64 {
        use proptest::prelude::Rng;
        // 53 random bits → [0, 1)
        let u = (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
        let x = lo + (hi - lo) * u;
        if x > hi {
            hi
        } else {
            x
        }
    }
}
