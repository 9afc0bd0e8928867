//! Reference profiles of seed 001's post-stall manoeuvres, with the
//! derivatives the sliding-mode controller needs (§3.2 of the paper):
//!
//! - **Cobra**: a bell-shaped α command from the trim value up to ~90° and
//!   back, β = μ = 0; 6 s starting at t = 5 s.
//! - **Herbst**: α up to 60–70°, then a velocity-axis bank to a high angle
//!   at a high rate, held, then the bank and α returned; 18 s starting at
//!   t = 5 s ([`HerbstTiming`]).
//!
//! The defaults ([`Cobra::paper`], [`Herbst::paper`]) are sized to what
//! the aircraft of [`crate::fighter_aero`] can fly with ±20° vectoring:
//! α to 80° in the cobra (the pitch angle then passes 90°, "90° or even
//! more" in the paper), α 70° and μ 150° in the Herbst (α up in 3 s; μ
//! from t = 8 s, up in 4 s, held 6 s, back in 2.5 s; α back in the last
//! 2.5 s).
//!
//! In both the throttle, open loop, is raised from its trim value during
//! the manoeuvre (the paper: "throttle is approximately doubled by the
//! pilot during the maneuver time"; see `docs/seed001-aero.md` for why the
//! defaults here go to full afterburner).
//!
//! Every profile is built from [`Pulse`]: base → peak → base with
//! quintic "smootherstep" transitions `s(x) = 10x³ − 15x⁴ + 6x⁵`, so the
//! command, its rate and its acceleration are continuous (the rate and
//! acceleration vanish at the ends of each transition). A pulse with no
//! hold is bell-shaped.

use crate::smc::Commands;

const DEG: f64 = core::f64::consts::PI / 180.0;

/// `s(x) = 10x³ − 15x⁴ + 6x⁵` on [0, 1] (0 below, 1 above) with its first
/// and second derivatives.
pub fn smootherstep(x: f64) -> (f64, f64, f64) {
    if x <= 0.0 {
        (0.0, 0.0, 0.0)
    } else if x >= 1.0 {
        (1.0, 0.0, 0.0)
    } else {
        let x2 = x * x;
        let x3 = x2 * x;
        (
            x3 * (10.0 - 15.0 * x + 6.0 * x2),
            30.0 * x2 * (1.0 - x) * (1.0 - x),
            60.0 * x * (1.0 - x) * (1.0 - 2.0 * x),
        )
    }
}

/// A smooth pulse: `base` until `start`, a transition of `rise` seconds to
/// `peak`, `hold` seconds there, a transition of `fall` seconds back.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pulse {
    /// Start time, s.
    pub start: f64,
    /// Duration of the rise, s (> 0).
    pub rise: f64,
    /// Duration at the peak, s.
    pub hold: f64,
    /// Duration of the fall, s (> 0).
    pub fall: f64,
    /// Value outside the pulse.
    pub base: f64,
    /// Value at the peak.
    pub peak: f64,
}

impl Pulse {
    /// Total duration rise + hold + fall, s.
    pub fn duration(&self) -> f64 {
        self.rise + self.hold + self.fall
    }

    /// End of the fall, s.
    pub fn end(&self) -> f64 {
        self.start + self.duration()
    }

    /// Value, rate and acceleration at time `t`.
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        let amplitude = self.peak - self.base;
        let up = (t - self.start) / self.rise;
        let down_start = self.start + self.rise + self.hold;
        let down = (t - down_start) / self.fall;
        let (s1, d1, a1) = smootherstep(up);
        let (s2, d2, a2) = smootherstep(down);
        (
            self.base + amplitude * (s1 - s2),
            amplitude * (d1 / self.rise - d2 / self.fall),
            amplitude * (a1 / (self.rise * self.rise) - a2 / (self.fall * self.fall)),
        )
    }
}

/// The reference at one instant: the controller's commands and the
/// open-loop throttle.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Reference {
    /// α, β, μ commands and their rates.
    pub commands: Commands,
    /// Throttle command, 0…1.
    pub throttle: f64,
}

impl Reference {
    /// The reference at time `t` of an α command, a velocity-axis bank
    /// command (none: μ = 0) and the throttle; β = 0.
    fn at(t: f64, alpha: &Pulse, mu: Option<&Pulse>, throttle: &Pulse) -> Self {
        let (alpha, alpha_dot, _) = alpha.at(t);
        let (mu, mu_dot, _) = mu.map_or((0.0, 0.0, 0.0), |mu| mu.at(t));
        Self {
            commands: Commands {
                alpha,
                alpha_dot,
                mu,
                mu_dot,
                ..Commands::default()
            },
            throttle: throttle.at(t).0,
        }
    }
}

/// The cobra manoeuvre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cobra {
    /// The α command.
    pub alpha: Pulse,
    /// The throttle command.
    pub throttle: Pulse,
}

impl Cobra {
    /// The cobra of `docs/seed001-aero.md`: [`Cobra::new`] with α up to
    /// 80° (the pitch angle then passes 90°) and full throttle.
    pub fn paper(alpha_trim: f64, throttle_trim: f64) -> Self {
        Self::new(alpha_trim, throttle_trim, 80.0 * DEG, 1.0)
    }

    /// A cobra from a trim at `alpha_trim` (rad) and `throttle_trim`: 6 s
    /// from t = 5 s, α a bell (3 s up, 3 s down) to `alpha_peak`; the
    /// throttle raised to `throttle_peak` over the manoeuvre (1 s
    /// transitions).
    pub fn new(alpha_trim: f64, throttle_trim: f64, alpha_peak: f64, throttle_peak: f64) -> Self {
        let start = 5.0;
        Self {
            alpha: Pulse {
                start,
                rise: 3.0,
                hold: 0.0,
                fall: 3.0,
                base: alpha_trim,
                peak: alpha_peak,
            },
            throttle: Pulse {
                start,
                rise: 1.0,
                hold: 4.0,
                fall: 1.0,
                base: throttle_trim,
                peak: throttle_peak,
            },
        }
    }

    /// The reference at time `t`.
    pub fn reference(&self, t: f64) -> Reference {
        Reference::at(t, &self.alpha, None, &self.throttle)
    }

    /// End of the manoeuvre, s.
    pub fn end(&self) -> f64 {
        self.alpha.end()
    }
}

/// The timing of a Herbst manoeuvre (all s; the manoeuvre starts at
/// t = 5 s): α rises, the bank follows once α is up, is held, and comes
/// back; α comes back after it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HerbstTiming {
    /// Duration of α's rise.
    pub alpha_rise: f64,
    /// Start of the bank after the manoeuvre's start.
    pub mu_delay: f64,
    /// Duration of the bank's rise (a high rate: short).
    pub mu_rise: f64,
    /// Duration at the peak bank.
    pub mu_hold: f64,
    /// Duration of the bank's return.
    pub mu_fall: f64,
    /// Duration of α's return (it starts when the bank is back).
    pub alpha_fall: f64,
}

impl HerbstTiming {
    /// The paper's description (§3.2): pitch up to 60–70°, then a bank at a
    /// high rate, then pitch and bank back after a few seconds, 18 s in all
    /// (`docs/seed001-aero.md`).
    pub const PAPER: Self = Self {
        alpha_rise: 3.0,
        mu_delay: 3.0,
        mu_rise: 4.0,
        mu_hold: 6.0,
        mu_fall: 2.5,
        alpha_fall: 2.5,
    };

    /// Total duration, s.
    pub fn duration(&self) -> f64 {
        self.mu_delay + self.mu_rise + self.mu_hold + self.mu_fall + self.alpha_fall
    }
}

/// The Herbst manoeuvre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Herbst {
    /// The α command.
    pub alpha: Pulse,
    /// The velocity-axis bank command.
    pub mu: Pulse,
    /// The throttle command.
    pub throttle: Pulse,
}

impl Herbst {
    /// The Herbst manoeuvre of `docs/seed001-aero.md`: [`Herbst::new`]
    /// with [`HerbstTiming::PAPER`], α up to 70°, μ up to 150° and full
    /// throttle.
    pub fn paper(alpha_trim: f64, throttle_trim: f64) -> Self {
        Self::new(
            alpha_trim,
            throttle_trim,
            70.0 * DEG,
            150.0 * DEG,
            1.0,
            &HerbstTiming::PAPER,
        )
    }

    /// A Herbst manoeuvre from a trim at `alpha_trim` (rad) and
    /// `throttle_trim`, starting at t = 5 s with `timing`: α up to
    /// `alpha_peak`, μ up to `mu_peak` once α is up, held, back, then α
    /// back; the throttle raised to `throttle_peak` over the manoeuvre (1 s
    /// transitions).
    pub fn new(
        alpha_trim: f64,
        throttle_trim: f64,
        alpha_peak: f64,
        mu_peak: f64,
        throttle_peak: f64,
        timing: &HerbstTiming,
    ) -> Self {
        let start = 5.0;
        let t = timing;
        let duration = t.duration();
        Self {
            alpha: Pulse {
                start,
                rise: t.alpha_rise,
                hold: duration - t.alpha_rise - t.alpha_fall,
                fall: t.alpha_fall,
                base: alpha_trim,
                peak: alpha_peak,
            },
            mu: Pulse {
                start: start + t.mu_delay,
                rise: t.mu_rise,
                hold: t.mu_hold,
                fall: t.mu_fall,
                base: 0.0,
                peak: mu_peak,
            },
            throttle: Pulse {
                start,
                rise: 1.0,
                hold: duration - 2.0,
                fall: 1.0,
                base: throttle_trim,
                peak: throttle_peak,
            },
        }
    }

    /// The reference at time `t`.
    pub fn reference(&self, t: f64) -> Reference {
        Reference::at(t, &self.alpha, Some(&self.mu), &self.throttle)
    }

    /// End of the manoeuvre, s.
    pub fn end(&self) -> f64 {
        self.alpha.end()
    }
}
