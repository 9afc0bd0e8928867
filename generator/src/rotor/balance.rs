//! Harmonic balance: trigonometric polynomials in the azimuth ψ in
//! canonical form ([`trig_canonical`]), their mean over a revolution and
//! their sum over N blades ([`mean_over_psi`], [`blade_sum`]), the
//! tip-path-plane flapping β = a0 − a1 cos ψ − b1 sin ψ ([`tpp_flapping`])
//! and the projection of a blade equation on 1, cos ψ, sin ψ into the
//! tip-path-plane dynamics a″ + D a′ + K a = f ([`harmonic_balance`],
//! [`Tpp`]).

use super::{BladeEquation, RotorSymbols};
use crate::expr::{Context, Expr, Symbol};
use crate::poly::trig_moment;
use crate::series::{expand, symbols_of};
use std::collections::HashMap;

/// The canonical form of a trigonometric polynomial in ψ: every sin²ψ
/// replaced by 1 − cos²ψ, so that it is Σ (cᵢ + dᵢ sin ψ) cosⁱψ with
/// expanded coefficients (equal functions of ψ give equal ids).
pub fn trig_canonical(c: &mut Context, s: &RotorSymbols, e: Expr) -> Expr {
    let p = match c.to_poly(e, &[s.cos_psi, s.sin_psi]) {
        Ok(p) => p,
        Err(_) => return e,
    };
    let one = c.one();
    let cos2 = c.powi(s.cos_psi, 2);
    let sin2 = c.sub(one, cos2);
    let mut terms = Vec::new();
    for (k, &coef) in &p.terms {
        let (m, n) = (k[0], k[1]);
        let f = [
            coef,
            c.powi(s.cos_psi, m as i64),
            c.powi(s.sin_psi, (n % 2) as i64),
            c.powi(sin2, (n / 2) as i64),
        ];
        terms.push(c.mul_all(f));
    }
    let sum = c.add_all(terms);
    let mut vars = symbols_of(c, &[sum]);
    vars.retain(|&x| x != s.psi.e);
    vars.extend([s.cos_psi, s.sin_psi]);
    expand(c, sum, &vars)
}

/// The mean over a revolution, ⟨e⟩ = (1/2π)∫₀^{2π} e dψ, exactly (e a
/// polynomial in cos ψ and sin ψ).
pub fn mean_over_psi(c: &mut Context, s: &RotorSymbols, e: Expr) -> Expr {
    let p = match c.to_poly(e, &[s.cos_psi, s.sin_psi]) {
        Ok(p) => p,
        Err(err) => panic!("not a trigonometric polynomial in ψ: {err}"),
    };
    let mut terms = Vec::new();
    for (k, &coef) in &p.terms {
        if let Some(w) = trig_moment(k[0], k[1]) {
            let wn = c.num(w);
            terms.push(c.mul(wn, coef));
        }
    }
    c.add_all(terms)
}

/// cos kψ and sin kψ as polynomials in cos ψ, sin ψ.
pub fn harmonic(c: &mut Context, s: &RotorSymbols, k: u32) -> (Expr, Expr) {
    let (mut ck, mut sk) = (c.one(), c.zero());
    for _ in 0..k {
        let a = c.mul(ck, s.cos_psi);
        let b = c.mul(sk, s.sin_psi);
        let n_c = c.sub(a, b);
        let a = c.mul(sk, s.cos_psi);
        let b = c.mul(ck, s.sin_psi);
        let n_s = c.add(a, b);
        ck = expand(c, n_c, &[s.cos_psi, s.sin_psi]);
        sk = expand(c, n_s, &[s.cos_psi, s.sin_psi]);
    }
    (ck, sk)
}

/// The average over N blades at ψᵢ = ψ + 2πi/N of a load that is a
/// polynomial in cos ψ, sin ψ: exactly its mean plus its harmonics that are
/// multiples of N (the others cancel), `with_harmonics`; its mean alone
/// otherwise. Harmonics are written as polynomials in cos ψ, sin ψ of the
/// reference blade's azimuth.
pub fn blade_sum(c: &mut Context, s: &RotorSymbols, e: Expr, n: u32, with_harmonics: bool) -> Expr {
    let mut terms = vec![mean_over_psi(c, s, e)];
    if with_harmonics {
        let degree = match c.to_poly(e, &[s.cos_psi, s.sin_psi]) {
            Ok(p) => p.degree(),
            Err(_) => 0,
        };
        let mut k = n;
        while k <= degree {
            let (ck, sk) = harmonic(c, s, k);
            let two = c.int(2);
            let ec = c.mul(e, ck);
            let es = c.mul(e, sk);
            let ac = mean_over_psi(c, s, ec);
            let as_ = mean_over_psi(c, s, es);
            let tc = c.mul_all([two, ac, ck]);
            let ts = c.mul_all([two, as_, sk]);
            terms.push(tc);
            terms.push(ts);
            k += n;
        }
    }
    c.add_all(terms)
}

/// The tip-path-plane dynamics a″ + D a′ + K a = f, a = (a0, a1, b1).
#[derive(Clone, Debug)]
pub struct Tpp {
    /// The projected residuals R0, R1, R2.
    pub residual: [Expr; 3],
    /// D (row i = equation of a_i).
    pub d: [[Expr; 3]; 3],
    /// K.
    pub k: [[Expr; 3]; 3],
    /// f.
    pub f: [Expr; 3],
}

/// `e` expanded as a polynomial in its symbols and cos ψ, sin ψ (ψ itself
/// excluded), in the canonical trigonometric form: a flapping residual
/// ready for its coefficients.
pub(super) fn expanded_in_azimuth(c: &mut Context, s: &RotorSymbols, e: Expr) -> Expr {
    let vars = {
        let mut v = symbols_of(c, &[e]);
        v.extend([s.cos_psi, s.sin_psi]);
        v.retain(|&x| x != s.psi.e);
        v
    };
    let e = expand(c, e, &vars);
    trig_canonical(c, s, e)
}

/// β, β′, β″ of the tip-path-plane representation β = a0 − a1 cos ψ −
/// b1 sin ψ with time-varying coefficients (the paper's eq. 7 and its
/// derivatives, obtained by differentiation along ψ).
pub fn tpp_flapping(c: &mut Context, s: &RotorSymbols) -> [Expr; 3] {
    let [a0, a1, b1] = [s.tpp[0][0].e, s.tpp[1][0].e, s.tpp[2][0].e];
    let t1 = c.mul(a1, s.cos_psi);
    let t2 = c.mul(b1, s.sin_psi);
    let (n1, n2) = (c.neg(t1), c.neg(t2));
    let beta = c.add_all([a0, n1, n2]);
    let mut ds: HashMap<Symbol, Expr> = HashMap::new();
    ds.insert(s.psi.sym, c.one());
    for row in &s.tpp {
        ds.insert(row[0].sym, row[1].e);
        ds.insert(row[1].sym, row[2].e);
    }
    let bd = c.time_derivative(beta, &ds);
    let bdd = c.time_derivative(bd, &ds);
    [beta, bd, bdd]
}

/// Substitutes the tip-path-plane flapping for β, β′, β″.
pub fn substitute_tpp(c: &mut Context, s: &RotorSymbols, e: Expr) -> Expr {
    let b = tpp_flapping(c, s);
    let map: HashMap<Symbol, Expr> = s.beta.iter().zip(b).map(|(v, x)| (v.sym, x)).collect();
    c.subst(e, &map)
}

/// Harmonic balance of a blade equation: R0 = ⟨E⟩, R1 = −2⟨E cos ψ⟩,
/// R2 = −2⟨E sin ψ⟩ with the tip-path-plane flapping substituted, and the
/// D, K, f of R = a″ + D a′ + K a − f.
pub fn harmonic_balance(c: &mut Context, s: &RotorSymbols, blade: &BladeEquation) -> Tpp {
    let e = substitute_tpp(c, s, blade.residual);
    let r0 = mean_over_psi(c, s, e);
    let [r1, r2] = cyclic_projections(c, s, e);
    tpp_from_residual(c, s, [r0, r1, r2])
}

/// −2⟨e cos ψ⟩ and −2⟨e sin ψ⟩: the a1 and b1 rows of a harmonic balance.
pub(super) fn cyclic_projections(c: &mut Context, s: &RotorSymbols, e: Expr) -> [Expr; 2] {
    let m2 = c.int(-2);
    [s.cos_psi, s.sin_psi].map(|h| {
        let eh = c.mul(e, h);
        let m = mean_over_psi(c, s, eh);
        c.mul(m2, m)
    })
}

/// D, K, f from projected residuals.
pub fn tpp_from_residual(c: &mut Context, s: &RotorSymbols, r: [Expr; 3]) -> Tpp {
    let vars = symbols_of(c, &r);
    let residual = r.map(|e| expand(c, e, &vars));
    let zero = c.zero();
    let mut d = [[zero; 3]; 3];
    let mut k = [[zero; 3]; 3];
    let mut f = [zero; 3];
    let mut at0: HashMap<Symbol, Expr> = HashMap::new();
    for row in &s.tpp {
        for v in row {
            at0.insert(v.sym, zero);
        }
    }
    for i in 0..3 {
        for j in 0..3 {
            d[i][j] = c.diff(residual[i], s.tpp[j][1].sym);
            k[i][j] = c.diff(residual[i], s.tpp[j][0].sym);
        }
        let r0 = c.subst(residual[i], &at0);
        f[i] = c.neg(r0);
    }
    Tpp { residual, d, k, f }
}
