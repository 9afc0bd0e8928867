//! The main rotor of Chen's simplified model for piloted simulation (seed
//! 002, NASA TM-78575), derived from first principles on the engine:
//! the blade flapping equation, its harmonic balance (the tip-path-plane
//! dynamics, the paper's missing equation (1)), the rotor loads summed
//! exactly over N blades, and the control phasing (16)–(18).
//!
//! This is a layer on the engine, not part of it: it uses the arena, the
//! series operations ([`crate::series`]), the component vector algebra
//! ([`crate::mechanics::vector`]) and the polynomial view, and no engine
//! module uses it. Its parts, by what they do: [`symbols`], [`blade`] (the
//! element, the radial and mass integrals, the flapping equation),
//! [`balance`] (harmonic balance and blade sums), [`loads`], [`teeter`],
//! [`phasing`], [`component`](mod@component) (a rotor alone as a model), [`mounted`] (a
//! rotor on a vehicle), [`modes`] and [`docs`](mod@docs); this file keeps
//! [`Options`] and [`derive`](fn@derive), the steps in order.
//!
//! # The blade
//!
//! A rigid blade on a flapping hinge at ε = e/R from the shaft, with a
//! hinge spring K_β, pitch–flap coupling K1 = tan δ3 and linear twist θ_t,
//! rotating at Ω on a hub that moves with the airframe. Everything is
//! nondimensional: lengths by R, time by 1/Ω (so ()′ = d/dψ), rates by Ω,
//! moments by I_βΩ², forces by I_βΩ²/R. The hub frame H has x at ψ = 0, y
//! at ψ = 90° and z up the shaft; in it the free stream relative to the hub
//! is (μ, μ_y, λ) and the hub rotates at ω̄ = (−p̄, q̄, 0) with ω̄′ = (−ṗ̄, q̇̄, 0)
//! (roll about the upwind axis, pitch about y). In the paper's wind-hub
//! system μ_y = 0 and p̄, q̄ are p_w/Ω, q_w/Ω; the 9-DOF helicopter uses the
//! hub-body system (x aft, azimuth ψ′ from the tail) with both μ and μ_y.
//!
//! A blade element at y = r′/R from the hinge (x = ε + y from the shaft) is
//! at r̄ = (ε + y cos β) e_r + y sin β e_z; its acceleration is r̄″ + 2ω̄×r̄′
//! (relative and Coriolis) + ω̄′×r̄ + ω̄×(ω̄×r̄) + the hub's normal
//! acceleration less gravity, n̄ = (ẇ − uq + pv − g)/(Ω²R) (assumption 3).
//! The air's velocity relative to the element, W̄ − (r̄′ + ω̄×r̄), gives
//! Ū_T (from ahead) and Ū_P (up through the blade) — which reproduces the
//! paper's (B3a, b) — and quasi-steady strip theory the normal and
//! tangential forces per unit span (per ½ρac(ΩR)²):
//! f_n = Ū_T²θ + Ū_TŪ_P, f_t = Ū_TŪ_Pθ + Ū_P² − (δ/a)Ū_T², with
//! θ = θ0 − A1c cos ψ − B1c sin ψ + xθ_t − K1β (B3c).
//!
//! # Small quantities and truncation
//!
//! The paper's assumptions 1–6 become a bookkeeping parameter η: β and its
//! derivatives, the hub rates and accelerations, n̄, λ and the pitch angles
//! are O(η), δ/a is O(η²); μ is not small. Every expression is expanded in
//! η by Taylor series (so sin β → β, cos β → 1 − β²/2 fall out) and cut at
//! the order of the quantity: the flapping equation, thrust and hub moments
//! at O(η) (linear), the H and Y forces and the torque at O(η²) (their
//! natural quadratic order). Radial integrals are exact (`poly`); with
//! [`Options::epsilon_order`] each radial integral is cut at that power of
//! ε, which is the paper's rule (it keeps ε² and drops ε³ inside every
//! radial integral, e.g. ∫_ε^1 x² dx → 1/3).
//!
//! Blade inertia enters through the mass moments about the hinge,
//! (R²/I_β)∫yᵏ dm: `mblade` (k = 0), `mbeta` = R M_β/I_β (k = 1, so
//! eM_β/I_β = ε·mbeta) and 1 (k = 2).
//!
//! # What the airframe carries
//!
//! The flapping equation uses the blade's full acceleration. The rotor
//! loads carry the aerodynamics, the hinge spring and the inertia of the
//! blades' motion relative to the hub (relative and Coriolis
//! accelerations); the transport part (hub acceleration, ω̄′×r̄, ω̄×(ω̄×r̄))
//! and the blades' weight are the airframe's, whose mass and inertia are the
//! whole helicopter's (as in the paper's Table 1 and its eq. (2), which drops
//! the blade weight and normal-acceleration terms of (B9)).
//!
//! # Harmonic balance and blade sums
//!
//! β = a0 − a1 cos ψ − b1 sin ψ with time-varying coefficients (eq. 7 of
//! the paper's list; β′ and β″ by differentiation along ψ) is substituted
//! into the blade's residual E = β″ + … and E is projected exactly on 1,
//! cos ψ, sin ψ: R0 = ⟨E⟩, R1 = −2⟨E cos ψ⟩, R2 = −2⟨E sin ψ⟩ (⟨·⟩ the mean
//! over a revolution, from `poly`'s closed-form period integrals). Then
//! R = a″ + D a′ + K a − f, i.e. ä + Ω D ȧ + Ω² K a = Ω² f.
//!
//! Loads are summed over the blades at ψᵢ = ψ + 2πi/N exactly: the sum
//! keeps the harmonics that are multiples of N ([`blade_sum`]); the model
//! drops them (the paper's "with the harmonic terms dropped"), leaving N
//! times the mean.

use crate::expr::Context;
use crate::series::{expand, symbols_of};

pub mod balance;
pub mod blade;
pub mod component;
pub mod docs;
pub mod loads;
pub mod modes;
pub mod mounted;
pub mod phasing;
pub mod symbols;
pub mod teeter;

pub use balance::{
    blade_sum, harmonic, harmonic_balance, mean_over_psi, substitute_tpp, tpp_flapping,
    tpp_from_residual, trig_canonical, Tpp,
};
pub use blade::{blade_equation, element, mass_integral, radial_integral, BladeEquation, Element};
pub use component::{component, ComponentNames, COMPONENT_INPUTS, COMPONENT_PARAMS};
pub use loads::{loads_of_blade, BladeLoads, Loads};
pub use phasing::{control_phasing, ControlPhasing};
pub use symbols::{names, RotorSymbols, Var};
pub use teeter::{teetering_equation, teetering_tpp};

/// The source text of the derivation (this module and its parts that
/// derive), fingerprinted with a rotor declaration into its model's
/// `declaration_hash`, so that a change to the derivation changes it.
pub const SOURCE: &str = concat!(
    include_str!("rotor.rs"),
    include_str!("rotor/symbols.rs"),
    include_str!("rotor/blade.rs"),
    include_str!("rotor/balance.rs"),
    include_str!("rotor/loads.rs"),
    include_str!("rotor/teeter.rs"),
    include_str!("rotor/phasing.rs"),
    include_str!("rotor/component.rs"),
);

/// How the equations are derived.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Options {
    /// `None`: exact radial integrals (the models). `Some(k)`: every radial
    /// integral cut after εᵏ; `Some(2)` is the paper's rule.
    pub epsilon_order: Option<u32>,
}

impl Options {
    /// Exact in ε (what the generated models use).
    pub const EXACT: Options = Options {
        epsilon_order: None,
    };
    /// The paper's truncation: ε³ and higher dropped inside radial integrals.
    pub const PAPER: Options = Options {
        epsilon_order: Some(2),
    };
}

/// Everything derived, in one context.
pub struct Derivation {
    /// The arena.
    pub ctx: Context,
    /// The symbols.
    pub sym: RotorSymbols,
    /// The options used.
    pub options: Options,
    /// The blade element (untruncated).
    pub element: Element,
    /// The flapping equation of one blade.
    pub blade: BladeEquation,
    /// The tip-path-plane dynamics (harmonic balance).
    pub tpp: Tpp,
    /// The loads of one blade with β the tip-path plane, in ψ.
    pub blade_loads: BladeLoads,
    /// The loads with the harmonics dropped (N-independent per blade).
    pub loads: Loads,
}

/// Derives the flapping equation, the tip-path-plane dynamics and the
/// loads.
pub fn derive(opts: Options) -> Derivation {
    let mut c = Context::new();
    let s = RotorSymbols::new(&mut c);
    let el = element(&mut c, &s);
    let small = s.small();
    let blade = blade_equation(&mut c, &s, &el, &small, opts);
    let tpp = harmonic_balance(&mut c, &s, &blade);
    let blade_loads = loads_of_blade(&mut c, &s, &el, &small, opts);
    let loads = Loads {
        values: blade_loads.all().map(|e| {
            let m = blade_sum(&mut c, &s, e, 1, false);
            let vars = symbols_of(&c, &[m]);
            expand(&mut c, m, &vars)
        }),
    };
    Derivation {
        ctx: c,
        sym: s,
        options: opts,
        element: el,
        blade,
        tpp,
        blade_loads,
        loads,
    }
}
