//! The deviation of one trajectory from another, channel by channel, and
//! [`nan_max`], the NaN-propagating reduction of the no_std crates (which
//! cannot use `kanegen_compare`'s, a std crate).

/// The larger of two values, NaN if either is (`f64::max` drops a NaN, so
/// a reduction with it would let a NaN error pass): the same as
/// `kanegen_compare::nan_max`, for the loops, the scenarios and the firmware.
pub fn nan_max(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else if b > a {
        b
    } else {
        a
    }
}

/// The largest number of channels [`Deviation`] tracks.
pub const MAX_CHANNELS: usize = 64;

/// Accumulates, for each channel c, max_k |a_kc − b_kc| and max_k |b_kc|
/// over the samples k of a reference trajectory b and another a.
#[derive(Clone, Debug)]
pub struct Deviation {
    error: [f64; MAX_CHANNELS],
    scale: [f64; MAX_CHANNELS],
    /// Samples compared.
    pub samples: usize,
    /// Samples with a different number of channels, or channels past
    /// [`MAX_CHANNELS`]: a mismatch.
    pub mismatched: usize,
}

impl Default for Deviation {
    fn default() -> Self {
        Self {
            error: [0.0; MAX_CHANNELS],
            scale: [0.0; MAX_CHANNELS],
            samples: 0,
            mismatched: 0,
        }
    }
}

impl Deviation {
    /// Adds one sample of both trajectories.
    pub fn add(&mut self, other: &[f64], reference: &[f64]) {
        self.samples += 1;
        if other.len() != reference.len() || reference.len() > MAX_CHANNELS {
            self.mismatched += 1;
        }
        for (((e, s), a), b) in self
            .error
            .iter_mut()
            .zip(self.scale.iter_mut())
            .zip(other)
            .zip(reference)
        {
            let d = (a - b).abs();
            // NaN in one and not the other is an infinite error
            let d = if d.is_nan() && !(a.is_nan() && b.is_nan()) {
                f64::INFINITY
            } else if d.is_nan() {
                0.0
            } else {
                d
            };
            *e = e.max(d);
            *s = s.max(b.abs());
        }
    }

    /// Channel c's error relative to its reference's largest magnitude over
    /// the trajectory (its absolute error where the reference is zero
    /// throughout).
    pub fn relative(&self, c: usize) -> f64 {
        match (self.error.get(c), self.scale.get(c)) {
            (Some(e), Some(s)) if *s > 0.0 => e / s,
            (Some(e), _) => *e,
            _ => 0.0,
        }
    }

    /// Channel c's largest absolute error.
    pub fn absolute(&self, c: usize) -> f64 {
        self.error.get(c).copied().unwrap_or(0.0)
    }

    /// Channel c's error relative to the larger of its reference's largest
    /// magnitude and `floor`: channels that stay near zero (by symmetry,
    /// say) are compared absolutely, against `floor`.
    pub fn relative_floor(&self, c: usize, floor: f64) -> f64 {
        match (self.error.get(c), self.scale.get(c)) {
            (Some(e), Some(s)) if s.max(floor) > 0.0 => e / s.max(floor),
            (Some(e), _) => *e,
            _ => 0.0,
        }
    }

    /// The largest [`Deviation::relative_floor`] over the channels, and its channel.
    pub fn max_relative_floor(&self, floor: f64) -> (f64, usize) {
        let mut best = (0.0, 0);
        for c in 0..MAX_CHANNELS {
            let r = self.relative_floor(c, floor);
            if r > best.0 || r.is_nan() {
                best = (r, c);
            }
        }
        best
    }

    /// The largest [`Deviation::relative`] over the channels, and its channel.
    pub fn max_relative(&self) -> (f64, usize) {
        let mut best = (0.0, 0);
        for c in 0..MAX_CHANNELS {
            let r = self.relative(c);
            if r > best.0 || r.is_nan() {
                best = (r, c);
            }
        }
        best
    }
}
