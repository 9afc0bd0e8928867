//! Flight software for the morphing glide aircraft (MGA) of seed 000 and
//! the thrust-vectoring combat aircraft of seed 001.
//!
//! - [`atmosphere`]: the US Standard Atmosphere 1976, 0–86 km.
//! - [`adrc`]: active disturbance rejection control — `fal`, the extended
//!   state observer, the nonlinear error feedback, a generic first-order
//!   loop and the MGA's pitch cascade ([`adrc::MgaAdrc`], the paper's
//!   Fig. 3).
//! - [`mga_aero`]: an engineering-estimate aerodynamic model of the MGA at
//!   hypersonic speed, with the wing extension as an input
//!   (`docs/mga-aero.md`).
//! - [`fighter_aero`] (seed 001): a post-stall aerodynamic model of a
//!   combat aircraft (α −10°…90°, |β| ≤ 30°) reduced from NASA TP-1538
//!   F-16 data and applied to the paper's aircraft, thrust with pitch/yaw
//!   vectoring, mass properties, ±10 % uncertainty multipliers and
//!   [`fighter_aero::trim_level_flight`] (`docs/seed001-aero.md`).
//! - [`actuators`] (seed 001): first-order actuators with position and
//!   rate limits.
//! - [`smc`] (seed 001): the cascaded sliding-mode controller of the
//!   paper's eqs. 53–59 in its nominal, ad-hoc and accurate variants.
//! - [`manoeuvres`] (seed 001): the cobra and Herbst reference profiles.
//! - [`attitude`]: the rigid aircraft's state (quaternion attitude) as the
//!   simulations fly it, its DCM, Euler and air angles, the angle wrap.
//! - [`vec3`]: the f64 3-vector and 3×3 helpers every module here uses.
//!
//! Everything is `f64`, `#![no_std]`, heap-free and panic-free: invalid
//! inputs give typed errors (or saturate, where documented), never a panic.
//! Math goes through `libm`. Units are SI and radians throughout. The lints
//! that hold this (no unsafe code, no panic path outside tests) are the
//! workspace's, `[workspace.lints]` in the root `Cargo.toml`.
#![no_std]

/// `impl Display` for an error enum, one message per variant, each beside
/// its variant's name as `thiserror`'s `#[error]` would put it (without the
/// proc-macro stack this no_std crate's users keep out of their tree):
/// `impl_display! { AnError, Unit => "…", Wraps(e) => "…: {e}", Named { x } => "… {x}", }`,
/// a message naming the fields its variant binds.
macro_rules! impl_display {
    ($error:ident, $(
        $variant:ident $(($($tuple:ident),*))? $({ $($field:ident),* })? => $message:literal,
    )*) => {
        impl core::fmt::Display for $error {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                match self {
                    $(
                        Self::$variant $(($($tuple),*))? $({ $($field),* })? => {
                            write!(f, $message)
                        }
                    )*
                }
            }
        }
    };
}

pub mod actuators;
pub mod adrc;
pub mod atmosphere;
pub mod attitude;
pub mod fighter_aero;
pub mod manoeuvres;
pub mod mga_aero;
pub mod smc;
pub mod vec3;

/// `min(max(x, lo), hi)` that never panics (unlike `f64::clamp`, which
/// panics when `lo > hi` or either bound is NaN). A NaN `x` stays NaN.
#[inline]
pub(crate) fn saturate(x: f64, lo: f64, hi: f64) -> f64 {
    let y = if x < lo { lo } else { x };
    if y > hi {
        hi
    } else {
        y
    }
}
