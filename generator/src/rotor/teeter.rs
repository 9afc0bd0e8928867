//! The two-bladed teetering rotor: its teeter equation from the blade's
//! flapping equation ([`teetering_equation`]) and its harmonic balance with
//! the coning held at the precone ([`teetering_tpp`]).

use super::balance::{cyclic_projections, expanded_in_azimuth, tpp_flapping, tpp_from_residual};
use super::{BladeEquation, RotorSymbols, Tpp};
use crate::expr::{Context, Expr, Symbol};
use std::collections::HashMap;

/// The two-bladed teetering rotor's flapping equation: with teeter angle
/// δ and precone a0, blade 1 at ψ flaps a0 + δ and blade 2 at ψ + π flaps
/// a0 − δ; the teeter equation is ½[E₁(ψ, a0 + δ) − E₂(ψ + π, a0 − δ)] at
/// ε = 0 (one rigid hub, hinge on the shaft), with the per-blade spring
/// K_β (half the teeter spring). Returns it with δ, δ′, δ″ as β, β′, β″.
pub fn teetering_equation(
    c: &mut Context,
    s: &RotorSymbols,
    blade: &BladeEquation,
) -> BladeEquation {
    let zero = c.zero();
    let a0 = s.tpp[0][0].e;
    let eps0: HashMap<Symbol, Expr> = HashMap::from([(s.epsilon.sym, zero)]);
    let e = c.subst(blade.residual, &eps0);
    let [b, bd, bdd] = s.beta.map(|v| v.e);
    let plus = {
        let b1 = c.add(a0, b);
        let map = HashMap::from([(s.beta[0].sym, b1)]);
        c.subst(e, &map)
    };
    let minus = {
        let b2 = c.sub(a0, b);
        let (nd, ndd) = (c.neg(bd), c.neg(bdd));
        let (nc, ns) = (c.neg(s.cos_psi), c.neg(s.sin_psi));
        let map: HashMap<Expr, Expr> = HashMap::from([
            (b, b2),
            (bd, nd),
            (bdd, ndd),
            (s.cos_psi, nc),
            (s.sin_psi, ns),
        ]);
        c.replace_many(&[e], &map)[0]
    };
    let half = c.rat(1, 2);
    let diff = c.sub(plus, minus);
    let residual = c.mul(half, diff);
    let residual = expanded_in_azimuth(c, s, residual);
    BladeEquation::of_residual(c, s, residual)
}

/// Harmonic balance of the teetering equation with δ = −a1 cos ψ − b1 sin ψ
/// (a0 the preset precone, constant): rows a1, b1 (R1, R2); row 0 is
/// a0″ = 0 (a0 held).
pub fn teetering_tpp(c: &mut Context, s: &RotorSymbols, teeter: &BladeEquation) -> Tpp {
    let zero = c.zero();
    let hold: HashMap<Symbol, Expr> = HashMap::from([
        (s.tpp[0][0].sym, zero),
        (s.tpp[0][1].sym, zero),
        (s.tpp[0][2].sym, zero),
    ]);
    // δ = −a1 cos ψ − b1 sin ψ: the flapping without its coning (a0 is the
    // precone already in the residual)
    let delta = tpp_flapping(c, s).map(|b| c.subst(b, &hold));
    let map: HashMap<Symbol, Expr> = s.beta.iter().zip(delta).map(|(v, x)| (v.sym, x)).collect();
    let e = c.subst(teeter.residual, &map);
    let e = c.subst(e, &hold_rates(s, zero));
    let [r1, r2] = cyclic_projections(c, s, e);
    let r0 = s.tpp[0][2].e;
    tpp_from_residual(c, s, [r0, r1, r2])
}

fn hold_rates(s: &RotorSymbols, zero: Expr) -> HashMap<Symbol, Expr> {
    HashMap::from([(s.tpp[0][1].sym, zero), (s.tpp[0][2].sym, zero)])
}
