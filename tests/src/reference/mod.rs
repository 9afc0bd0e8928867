//! Independent, hand-written reference dynamics in plain `f64` Rust.
//!
//! Nothing in this module is produced by, or copied from, the kanegen
//! generator: every equation is written out by hand from the cited source or
//! from a Newton–Euler derivation documented in the module, and every unit
//! test checks a physical property (conservation laws, constraints,
//! equilibria, agreement with published check-case data) rather than
//! comparing against generated output.
//!
//! - [`algebra`]: the 3-vector and 3×3-matrix algebra they share.
//! - [`attitude`]: 3-2-1 Euler angles ↔ Euler parameters (quaternion
//!   products of the elementary rotations) and the mapping's derivatives.
//! - [`rigid_body`]: standard 6-DOF rigid-body equations in body axes.
//! - [`rolling_disc`]: thin disc rolling without slipping (nonholonomic).
//! - [`collar_pendulum`]: rod with a driven collar (prescribed motion,
//!   drive and normal forces).
//! - [`mga`]: the five-body morphing glide aircraft of seed 000
//!   (`docs/mga-model.md`) by multibody Newton–Euler, with actuator forces.
//! - [`mga_paper`]: the seed-000 paper's printed symmetric equations
//!   (12)–(15), transcribed by hand (see `docs/mga-paper-equations.md`).
//! - [`ejection`]: the variable-mass aircraft of seed 001 (asymmetric store
//!   ejection, body axes off the CG): the paper's eqs. (45)–(52), an
//!   independent momentum-balance derivation, the shifted-CG form (63)–(64)
//!   and the Appendix C data.
//! - [`blade_sim`]: seed 002's rotor as N individual blades integrated in
//!   time with numerical radial quadrature (no harmonic balance).
//! - [`chen_rotor`]: the seed-002 paper's printed rotor equations (2), (7),
//!   (8), (11), (12), (14), (17), (18), (A1), (A2), (B8), transcribed by hand
//!   (see `docs/paper-notes.md`).
//! - [`helicopter`]: seed 002's nine-degree-of-freedom helicopter assembled
//!   by hand from Newton–Euler and the paper's corrected rotor equations.
//! - [`tree_dynamics`]: tree-structured multibody M and f by CRBA and
//!   recursive Newton–Euler (Featherstone 2008), for the random-system oracle.
//! - [`nesc`]: loader for the NASA NESC 6-DOF check-case CSV and DAVE-ML files.

pub mod algebra;
pub mod attitude;
pub mod blade_sim;
pub mod chen_rotor;
pub mod collar_pendulum;
pub mod ejection;
pub mod helicopter;
pub mod mga;
pub mod mga_paper;
pub mod nesc;
pub mod rigid_body;
pub mod rolling_disc;
pub mod tree_dynamics;

/// One classical fourth-order Runge–Kutta step of size `dt` for the
/// autonomous system `ẋ = f(x)`: `kanegen_loops::integrate`'s RK4 (the one
/// integrator of the tree) with the time left out.
///
/// Shared by the reference modules' tests and by the NESC comparison; it is
/// the textbook scheme (Butcher tableau 0, ½, ½, 1 with weights 1/6, 1/3,
/// 1/3, 1/6) and has global error O(dt⁴).
pub fn rk4_step<const N: usize>(
    f: impl Fn(&[f64; N]) -> [f64; N],
    x: &[f64; N],
    dt: f64,
) -> [f64; N] {
    kanegen_loops::integrate::rk4_infallible(|_, y| f(y), 0.0, dt, x)
}

/// A small deterministic pseudo-random generator (xorshift64*) for the
/// tests' "random points"; no external crate needed.
pub struct TestRng(u64);

impl TestRng {
    /// A generator from a non-zero seed.
    pub fn new(seed: u64) -> Self {
        Self(seed.max(1))
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let bits = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11;
        lo + (hi - lo) * (bits as f64 / (1u64 << 53) as f64)
    }

    /// Three independent uniforms in `[lo, hi)`.
    pub fn vec3(&mut self, lo: f64, hi: f64) -> [f64; 3] {
        [
            self.uniform(lo, hi),
            self.uniform(lo, hi),
            self.uniform(lo, hi),
        ]
    }

    /// `N` independent uniforms in `[−bound, bound)`, entry `narrow` in
    /// `[−narrow_bound, narrow_bound)` (a lean or pitch angle kept off a
    /// singularity), drawn in order.
    pub fn array_narrowed<const N: usize>(
        &mut self,
        bound: f64,
        narrow: usize,
        narrow_bound: f64,
    ) -> [f64; N] {
        std::array::from_fn(|i| {
            let b = if i == narrow { narrow_bound } else { bound };
            self.uniform(-b, b)
        })
    }
}
