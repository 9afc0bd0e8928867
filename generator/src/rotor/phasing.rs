//! Control phasing at hover (the paper's (16)–(18)): the cyclic pitch that
//! gives decoupled steady flapping, from the tip-path-plane equations
//! ([`control_phasing`]).

use super::{names, RotorSymbols, Tpp};
use crate::expr::{Context, Expr, Symbol};
use std::collections::HashMap;

/// Control phasing at hover (the paper's (16)–(17)): the cyclic (A1, B1)
/// that gives the decoupled steady flapping a1 = k1 δ_L, b1 = k2 δ_A, as
/// (A1, B1)ᵀ = G (δ_A, δ_L)ᵀ, and tan φ = G₁₀/G₀₀ (eq. 18).
#[derive(Clone, Debug)]
pub struct ControlPhasing {
    /// [[∂A1/∂δ_A, ∂A1/∂δ_L], [∂B1/∂δ_A, ∂B1/∂δ_L]].
    pub g: [[Expr; 2]; 2],
    /// tan φ = (∂B1/∂δ_A)/(∂A1/∂δ_A).
    pub tan_phi: Expr,
    /// The hover cyclic stiffness block K_c (rows a1, b1; columns a1, b1).
    pub k_cyclic: [[Expr; 2]; 2],
    /// The hover cyclic control block B = ∂(f1, f2)/∂(A1c, B1c).
    pub b_cyclic: [[Expr; 2]; 2],
}

/// Control phasing from the tip-path-plane equations at hover (μ = μ_y = 0,
/// no hub motion): steady K_c a = B u for the cyclic part, solved for u.
pub fn control_phasing(c: &mut Context, s: &RotorSymbols, tpp: &Tpp) -> ControlPhasing {
    let zero = c.zero();
    let hover: HashMap<Symbol, Expr> = [s.mu, s.mu_y, s.p, s.q, s.pdot, s.qdot]
        .iter()
        .map(|v| (v.sym, zero))
        .collect();
    let mut kc = [[zero; 2]; 2];
    let mut bc = [[zero; 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            kc[i][j] = c.subst(tpp.k[i + 1][j + 1], &hover);
            let fi = c.subst(tpp.f[i + 1], &hover);
            let u = [s.a1c.sym, s.b1c.sym][j];
            bc[i][j] = c.diff(fi, u);
        }
    }
    // G0 = B⁻¹ K_c; a = (a1, b1) = (k1 δ_L, k2 δ_A)
    let det = {
        let a = c.mul(bc[0][0], bc[1][1]);
        let b = c.mul(bc[0][1], bc[1][0]);
        c.sub(a, b)
    };
    let inv_det = c.powi(det, -1);
    let binv = {
        let n01 = c.neg(bc[0][1]);
        let n10 = c.neg(bc[1][0]);
        [[bc[1][1], n01], [n10, bc[0][0]]].map(|r| r.map(|e| c.mul(e, inv_det)))
    };
    let mut g0 = [[zero; 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            let a = c.mul(binv[i][0], kc[0][j]);
            let b = c.mul(binv[i][1], kc[1][j]);
            g0[i][j] = c.add(a, b);
        }
    }
    let k1s = c.var(names::K_SENS[0]);
    let k2s = c.var(names::K_SENS[1]);
    // (A1, B1) = G0 (k1 δ_L, k2 δ_A): ∂/∂δ_A = G0[·][1] k2, ∂/∂δ_L = G0[·][0] k1
    let g = [
        [c.mul(g0[0][1], k2s), c.mul(g0[0][0], k1s)],
        [c.mul(g0[1][1], k2s), c.mul(g0[1][0], k1s)],
    ];
    let inv = c.powi(g[0][0], -1);
    let tan_phi = c.mul(g[1][0], inv);
    ControlPhasing {
        g,
        tan_phi,
        k_cyclic: kc,
        b_cyclic: bc,
    }
}
