//! The rotor derivation's symbols: their names ([`names`], which the rotor
//! models' kernels use too), each as symbol and expression ([`Var`]), all
//! of them in one context ([`RotorSymbols`]), and which are small
//! quantities of which order in the bookkeeping of the truncation.

use crate::expr::{Context, Expr, Symbol};

/// Symbol names used by the derivation (and by the rotor models' kernels).
pub mod names {
    /// Lock number γ = ρacR⁴/I_β.
    pub const GAMMA: &str = "gamma";
    /// Hinge offset ε = e/R.
    pub const EPSILON: &str = "epsilon";
    /// Hinge spring K_β/(I_βΩ²).
    pub const KBETA: &str = "kbeta";
    /// Pitch–flap coupling K1 = tan δ3.
    pub const K1: &str = "K1";
    /// First mass moment about the hinge, R M_β/I_β.
    pub const MBETA: &str = "mbeta";
    /// Blade mass, R² m_b/I_β.
    pub const MBLADE: &str = "mblade";
    /// Profile drag coefficient over lift-curve slope, δ/a.
    pub const DELTA: &str = "delta_a";
    /// Advance ratio along the azimuth origin (μ).
    pub const MU: &str = "mu";
    /// Advance ratio along ψ = 90° (zero in the wind-hub system).
    pub const MU_Y: &str = "mu_y";
    /// Inflow ratio λ (up through the disc).
    pub const LAMBDA: &str = "lambda";
    /// Collective pitch θ0.
    pub const THETA0: &str = "theta0";
    /// Linear twist θ_t (tip with respect to the shaft axis).
    pub const THETA_T: &str = "theta_t";
    /// Cyclic pitch A1c (cos ψ).
    pub const A1C: &str = "A1c";
    /// Cyclic pitch B1c (sin ψ).
    pub const B1C: &str = "B1c";
    /// Hub roll rate p/Ω (about the upwind axis).
    pub const P: &str = "p";
    /// Hub pitch rate q/Ω.
    pub const Q: &str = "q";
    /// Hub roll acceleration ṗ/Ω².
    pub const PDOT: &str = "pdot";
    /// Hub pitch acceleration q̇/Ω².
    pub const QDOT: &str = "qdot";
    /// Normal acceleration less gravity, (ẇ − uq + pv − g)/(Ω²R).
    pub const NZ: &str = "nz";
    /// Azimuth ψ.
    pub const PSI: &str = "psi";
    /// Radial station from the hinge, y = r′/R.
    pub const Y: &str = "y";
    /// Blade flapping β, β′, β″.
    pub const BETA: [&str; 3] = ["beta", "beta_d", "beta_dd"];
    /// Tip-path-plane coefficients a0, a1, b1 (value, ′, ″).
    pub const TPP: [[&str; 3]; 3] = [
        ["a0", "a0_d", "a0_dd"],
        ["a1", "a1_d", "a1_dd"],
        ["b1", "b1_d", "b1_dd"],
    ];
    /// Control sensitivities k1 = ∂a1s/∂δ_L, k2 = ∂b1s/∂δ_A of (16)–(17).
    pub const K_SENS: [&str; 2] = ["k1", "k2"];
}

/// One symbol as both its id and its expression.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Var {
    /// The symbol.
    pub sym: Symbol,
    /// The symbol as an expression.
    pub e: Expr,
}

fn var(c: &mut Context, name: &str) -> Var {
    let sym = c.symbol(name);
    Var { sym, e: c.sym(sym) }
}

/// Every symbol of the derivation.
#[derive(Clone, Debug)]
pub struct RotorSymbols {
    /// γ
    pub gamma: Var,
    /// ε
    pub epsilon: Var,
    /// K_β/(I_βΩ²)
    pub kbeta: Var,
    /// K1
    pub k1: Var,
    /// R M_β/I_β
    pub mbeta: Var,
    /// R² m_b/I_β
    pub mblade: Var,
    /// δ/a
    pub delta: Var,
    /// μ
    pub mu: Var,
    /// μ_y
    pub mu_y: Var,
    /// λ
    pub lambda: Var,
    /// θ0
    pub theta0: Var,
    /// θ_t
    pub theta_t: Var,
    /// A1c
    pub a1c: Var,
    /// B1c
    pub b1c: Var,
    /// p/Ω
    pub p: Var,
    /// q/Ω
    pub q: Var,
    /// ṗ/Ω²
    pub pdot: Var,
    /// q̇/Ω²
    pub qdot: Var,
    /// n̄
    pub nz: Var,
    /// ψ
    pub psi: Var,
    /// cos ψ
    pub cos_psi: Expr,
    /// sin ψ
    pub sin_psi: Expr,
    /// y
    pub y: Var,
    /// β, β′, β″
    pub beta: [Var; 3],
    /// a0, a1, b1 with their first and second derivatives: `tpp[k][d]`.
    pub tpp: [[Var; 3]; 3],
}

impl RotorSymbols {
    /// Creates (or finds) every symbol in `c`.
    pub fn new(c: &mut Context) -> RotorSymbols {
        use names::*;
        let psi = var(c, PSI);
        let cos_psi = c.cos(psi.e);
        let sin_psi = c.sin(psi.e);
        let tpp = TPP.map(|row| row.map(|n| var(c, n)));
        RotorSymbols {
            gamma: var(c, GAMMA),
            epsilon: var(c, EPSILON),
            kbeta: var(c, KBETA),
            k1: var(c, K1),
            mbeta: var(c, MBETA),
            mblade: var(c, MBLADE),
            delta: var(c, DELTA),
            mu: var(c, MU),
            mu_y: var(c, MU_Y),
            lambda: var(c, LAMBDA),
            theta0: var(c, THETA0),
            theta_t: var(c, THETA_T),
            a1c: var(c, A1C),
            b1c: var(c, B1C),
            p: var(c, P),
            q: var(c, Q),
            pdot: var(c, PDOT),
            qdot: var(c, QDOT),
            nz: var(c, NZ),
            psi,
            cos_psi,
            sin_psi,
            y: var(c, Y),
            beta: BETA.map(|n| var(c, n)),
            tpp,
        }
    }

    /// The small quantities of the bookkeeping and their orders in η.
    pub(super) fn small(&self) -> Vec<(Symbol, u32)> {
        let mut v: Vec<(Symbol, u32)> = [
            self.beta[0],
            self.beta[1],
            self.beta[2],
            self.p,
            self.q,
            self.pdot,
            self.qdot,
            self.nz,
            self.lambda,
            self.theta0,
            self.theta_t,
            self.a1c,
            self.b1c,
        ]
        .iter()
        .map(|v| (v.sym, 1))
        .collect();
        v.push((self.delta.sym, 2));
        v
    }
}
