//! The seed-002 paper's printed rotor equations (R. T. N. Chen, "A
//! simplified rotor system mathematical model for piloted flight dynamics
//! simulation", NASA Technical Memorandum TM-78575, NASA Ames Research
//! Center, 1979), transcribed by hand from an OCR copy of the report, in
//! nondimensional form:
//! rates p̄ = p/Ω, accelerations ṗ̄ = ṗ/Ω², flapping rates ȧ/Ω, ä/Ω².
//!
//! Each equation is given as printed ([`Reading::Printed`], with OCR
//! glyph damage resolved where it is unambiguous: `r` for ε², `Ω̇` for
//! Ω, `K_H` for K_β, `R_1c` for B_1c, `ε_t` for θ_t, `1_F` for i_F) and, where
//! the printed equation is wrong, as corrected ([`Reading::Corrected`]);
//! every correction is listed at its equation and argued in
//! `docs/paper-notes.md` (section "Seed 002").
//!
//! Nothing here comes from the generator.

/// Which form of an equation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reading {
    /// As printed (OCR damage resolved).
    Printed,
    /// With the corrections documented in `docs/paper-notes.md`.
    Corrected,
}

/// The arguments, in the paper's symbols (nondimensional).
#[derive(Clone, Copy, Debug, Default)]
pub struct Args {
    /// Lock number γ.
    pub gamma: f64,
    /// ε = e/R.
    pub eps: f64,
    /// K_β/(I_βΩ²).
    pub kbeta: f64,
    /// Pitch–flap coupling K1.
    pub k1: f64,
    /// e M_β/I_β.
    pub em: f64,
    /// e²m_b/I_β (blade mass; only in the corrected hub moments' Coriolis
    /// shear).
    pub e2m: f64,
    /// δ/a.
    pub delta_a: f64,
    /// μ.
    pub mu: f64,
    /// λ.
    pub lambda: f64,
    /// θ0.
    pub theta0: f64,
    /// θ_t.
    pub theta_t: f64,
    /// A1c.
    pub a1c: f64,
    /// B1c.
    pub b1c: f64,
    /// p/Ω.
    pub p: f64,
    /// q/Ω.
    pub q: f64,
    /// ṗ/Ω².
    pub pdot: f64,
    /// q̇/Ω².
    pub qdot: f64,
    /// Rotor sideslip β_w.
    pub beta_w: f64,
    /// M_β/(I_βΩ²)·[(ẇ − uq + pv) − g].
    pub nz_term: f64,
    /// a0, a1, b1.
    pub a: [f64; 3],
    /// ȧ0/Ω, ȧ1/Ω, ḃ1/Ω.
    pub ad: [f64; 3],
    /// ä0/Ω², ä1/Ω², b̈1/Ω².
    pub add: [f64; 3],
    /// Azimuth ψ.
    pub psi: f64,
    /// β, β̇/Ω, β̈/Ω².
    pub beta: [f64; 3],
}

impl Args {
    /// p_w/Ω = (p cos β_w + q sin β_w)/Ω.
    pub fn pw(&self) -> f64 {
        self.p * self.beta_w.cos() + self.q * self.beta_w.sin()
    }
    /// q_w/Ω = (−p sin β_w + q cos β_w)/Ω (nomenclature).
    pub fn qw(&self) -> f64 {
        -self.p * self.beta_w.sin() + self.q * self.beta_w.cos()
    }
    /// ṗ_w/Ω².
    pub fn pdw(&self) -> f64 {
        self.pdot * self.beta_w.cos() + self.qdot * self.beta_w.sin()
    }
    /// q̇_w/Ω².
    pub fn qdw(&self) -> f64 {
        -self.pdot * self.beta_w.sin() + self.qdot * self.beta_w.cos()
    }
}

/// The symbols the in-plane forces, hub moments and torque share:
/// `((ε, μ, λ), [a0, a1, b1], [ȧ0, ȧ1, ḃ1]/Ω, (p_w, q_w)/Ω,
/// (ḃ1/Ω − a1, ȧ1/Ω + b1))`.
type InPlane = ((f64, f64, f64), [f64; 3], [f64; 3], (f64, f64), (f64, f64));

impl Args {
    fn in_plane(&self) -> InPlane {
        let ([_, a1, b1], [_, a1d, b1d]) = (self.a, self.ad);
        (
            (self.eps, self.mu, self.lambda),
            self.a,
            self.ad,
            (self.pw(), self.qw()),
            (b1d - a1, a1d + b1),
        )
    }
}

/// P² of (A2) and of the tip-path-plane section:
/// 1 + eM_β/I_β + K_β/(I_βΩ²) + γK1/8 (1 − 4ε/3).
pub fn p2(a: &Args) -> f64 {
    1.0 + a.em + a.kbeta + a.gamma * a.k1 / 8.0 * (1.0 - 4.0 / 3.0 * a.eps)
}

/// (A2), the N-bladed non-teetering rotor's flapping equation, as the
/// residual LHS − RHS (divided by Ω²).
///
/// Correction: the angular-acceleration terms ṗ, q̇ carry the factor
/// (1 + eM_β/I_β) like the Coriolis terms (printed without it). Both
/// readings put the two last aerodynamic rate terms inside Ω²{…}, the only
/// dimensionally consistent placement.
pub fn a2(a: &Args, reading: Reading) -> f64 {
    let (e, g, mu) = (a.eps, a.gamma, a.mu);
    let (s, c) = a.psi.sin_cos();
    let (s2, c2) = (2.0 * a.psi).sin_cos();
    let (s3, c3) = (3.0 * a.psi).sin_cos();
    let h = 0.5 - e + e * e / 2.0;
    let lhs = a.beta[2]
        + g / 2.0
            * ((0.25 - 2.0 / 3.0 * e + e * e / 2.0) + mu * (1.0 / 3.0 - e + e * e) * s)
            * a.beta[1]
        + (p2(a)
            + g / 2.0 * (mu * (1.0 / 3.0 - e / 2.0) * c + mu * mu / 2.0 * h * s2)
            + g * a.k1 / 2.0 * (mu * (2.0 / 3.0 - e) * s + mu * mu / 2.0 * h * (1.0 - c2)))
            * a.beta[0];
    let acc = match reading {
        Reading::Printed => 1.0,
        Reading::Corrected => 1.0 + a.em,
    };
    let rhs = 2.0 * (1.0 + a.em) * ((a.p * a.beta_w.sin() - a.q * a.beta_w.cos()) * s + a.pw() * c)
        + acc * (a.pdw() * s - (a.pdot * a.beta_w.sin() - a.qdot * a.beta_w.cos()) * c)
        + a.nz_term
        + g / 2.0
            * ((0.25 - e / 3.0) + (2.0 / 3.0 - e) * mu * s + mu * mu / 2.0 * h * (1.0 - c2))
            * a.theta0
        - g / 2.0
            * ((0.25 - e / 3.0) * c
                + mu * (1.0 / 3.0 - e / 2.0) * s2
                + mu * mu / 4.0 * h * (c - c3))
            * a.a1c
        - g / 2.0
            * ((0.25 - e / 3.0) * s
                + mu * (1.0 / 3.0 - e / 2.0) * (1.0 - c2)
                + mu * mu / 4.0 * h * (3.0 * s - s3))
            * a.b1c
        + g / 2.0
            * ((0.2 - e / 4.0)
                + mu * (0.5 - 2.0 / 3.0 * e) * s
                + mu * mu / 2.0 * (1.0 / 3.0 - e / 2.0) * (1.0 - c2))
            * a.theta_t
        + g / 2.0 * ((1.0 / 3.0 - e / 2.0) + mu * h * s) * a.lambda
        + g / 2.0
            * (0.25 - e / 3.0)
            * (a.pw() * s - (a.p * a.beta_w.sin() - a.q * a.beta_w.cos()) * c)
        + g / 8.0
            * mu
            * (2.0 / 3.0 - e)
            * (a.pw() * (1.0 - c2) - (a.p * a.beta_w.sin() - a.q * a.beta_w.cos()) * s2);
    lhs - rhs
}

/// (A1), the two-bladed teetering rotor's flapping equation (residual),
/// with P² = 1 + K_β/(I_βΩ²) + K1γ/8. As printed.
pub fn a1(a: &Args) -> f64 {
    let (g, mu) = (a.gamma, a.mu);
    let (s, c) = a.psi.sin_cos();
    let (s2, c2) = (2.0 * a.psi).sin_cos();
    let (s3, c3) = (3.0 * a.psi).sin_cos();
    let (sb, cb) = a.beta_w.sin_cos();
    let p2 = 1.0 + a.kbeta + a.k1 * g / 8.0;
    let lhs = a.beta[2]
        + g / 8.0 * a.beta[1]
        + (p2 + g * mu * mu / 8.0 * s2 + g * a.k1 * mu * mu / 8.0 * (1.0 - c2)) * a.beta[0];
    let rhs = (2.0 * (a.p * sb - a.q * cb)
        + (a.pdot * cb + a.qdot * sb)
        + g / 8.0 * (a.p * cb + a.q * sb))
        * s
        + (2.0 * (a.p * cb + a.q * sb)
            - (a.pdot * sb - a.qdot * cb)
            - g / 8.0 * (a.p * sb - a.q * cb))
            * c
        + g * mu / 3.0 * s * a.theta0
        - g / 8.0 * ((1.0 + mu * mu / 2.0) * c - mu * mu / 2.0 * c3) * a.a1c
        - g / 8.0 * ((1.0 + 1.5 * mu * mu) * s - mu * mu / 2.0 * s3) * a.b1c
        + g * mu / 4.0 * s * a.theta_t
        + g * mu / 4.0 * s * a.lambda;
    lhs - rhs
}

/// The braces {…} of (2): T_F = (N/2)ρacR(ΩR)²{…} − N M_β ä0. As printed
/// (no correction).
pub fn thrust(a: &Args) -> f64 {
    let (e, mu) = (a.eps, a.mu);
    let [a0, a1, b1] = a.a;
    let [a0d, _, b1d] = a.ad;
    0.5 * (1.0 - e * e) * a.lambda
        + a.theta0 * (1.0 / 3.0 + mu * mu / 2.0 * (1.0 - e))
        + a.theta_t * (0.25 + mu * mu / 4.0 * (1.0 - e * e))
        - mu / 2.0 * (1.0 - e * e) * (a.b1c - a.k1 * b1)
        - a0 * (1.0 / 3.0 + mu * mu / 2.0 * (1.0 - e)) * a.k1
        + a1 * (mu / 2.0 * e * (1.0 - e))
        - a0d * (1.0 / 3.0 - e / 2.0)
        + b1d * (mu / 4.0 * (1.0 - e).powi(2))
        + mu / 4.0 * (1.0 - e * e) * a.pw()
}

/// (B8) for N = 3: the 3/rev part O(3)/N of the thrust's braces (the
/// harmonic terms (B9) drops), at the reference azimuth ψ.
pub fn thrust_3_per_rev(a: &Args) -> f64 {
    let (e, mu) = (a.eps, a.mu);
    let [_, a1, b1] = a.a;
    let (s3, c3) = (3.0 * a.psi).sin_cos();
    let m = mu * mu * (1.0 - e);
    let o3 = 0.75 * (m * a.b1c - b1 * m * a.k1 + a1 * m) * s3
        + 0.75 * (m * a.a1c - m * (a1 * a.k1 + b1)) * c3;
    o3 / 3.0
}

/// (7), (2C_H/aσ)_w.
///
/// Corrections: `(−ȧ1/Ω + b1)` in the A1c group is (ȧ1/Ω + b1) (β̇ has no
/// other combination); the group μ/4{…} loses a fragment at the page break
/// (printed `(1 − r)[a1(ḃ1/Ω − a1)`, read as (1 − ε²)a1(ḃ1/Ω − a1)), and
/// its first bracket is −¼(1−ε)²[a1(ḃ1/Ω − a1) + b1(ȧ1/Ω + b1)] + ½(1 −
/// ε²)[same] in the corrected reading (the total −¼(1−ε)²[…], which the
/// blade-by-blade simulation confirms).
pub fn h_force(a: &Args, reading: Reading) -> f64 {
    let ((e, mu, lam), [a0, a1, b1], [a0d, a1d, _], (pw, qw), (bm, ap)) = a.in_plane();
    let a1c_rate = match reading {
        Reading::Printed => -a1d + b1,
        Reading::Corrected => ap,
    };
    let fragment = match reading {
        Reading::Printed => (1.0 - e * e) * a1 * bm,
        Reading::Corrected => {
            (0.5 * (1.0 - e * e) - 0.25 * (1.0 - e).powi(2)) * (a1 * bm + b1 * ap)
        }
    };
    a.delta_a * mu / 2.0 * (1.0 - e * e)
        - 0.25
            * (a.theta0 - a.k1 * a0)
            * (2.0 * lam * mu * (1.0 - e)
                - mu * (1.0 - e).powi(2) * a0d
                - (e - 2.0 / 3.0) * bm
                - 2.0 / 3.0 * a1
                + 2.0 / 3.0 * pw)
        - a.theta_t / 4.0
            * (mu * lam * (1.0 - e * e) + a0d * mu * (e - 2.0 / 3.0)
                - 2.0 * (e / 3.0 - 0.25) * bm
                - a1 / 2.0
                + 0.5 * pw)
        + 0.25
            * (a.a1c - a.k1 * a1)
            * (-b1 * mu / 4.0 * (1.0 - e * e)
                + 0.25 * mu * (1.0 - e).powi(2) * a1c_rate
                + 2.0 / 3.0 * a0
                + mu / 4.0 * (1.0 - e * e) * qw)
        + 0.25
            * (a.b1c - a.k1 * b1)
            * (0.75 * mu * (1.0 - e).powi(2) * bm
                + (1.0 - e * e) * (lam - a1 * mu / 4.0)
                + (e - 2.0 / 3.0) * a0d
                + 0.75 * mu * (1.0 - e * e) * pw)
        + 0.25
            * (e * (1.0 - e) * bm * 4.0 * lam
                - (1.0 - e * e) * (2.0 * lam * bm - a1 * lam)
                - (2.0 / 3.0 - e) * (a1 * a0d + a0 * ap)
                - 2.0 * a0 / 3.0 * qw
                - (2.0 * (1.0 - e * e) * lam - 4.0 * (1.0 / 3.0 - e / 2.0) * a0d) * pw
                + 4.0 * a0d * bm * (1.0 / 3.0 - e + e * e))
        + mu / 4.0
            * (fragment
                - 0.5
                    * (1.0 - e * e)
                    * (a1 * bm + b1 * ap - 2.0 * a0 * a0 - b1 * b1 / 2.0 - 1.5 * a1 * a1)
                - a1 / 4.0 * (1.0 - e * e) * pw
                - b1 / 4.0 * (1.0 - e * e) * qw)
}

/// (8), (2C_Y/aσ)_w.
///
/// Corrections: the B1c group's rate term μ/4·q_w carries (1 − ε²) like
/// its counterparts; in the −μ/4[…] group the flapping–rate products
/// `2b1(1−ε²)p_w − 2a1(1−ε²)q_w` are −(5/4)b1(1−ε²)p_w − (7/4)a1(1−ε²)q_w
/// (derivation in `docs/paper-notes.md`; the blade-by-blade simulation
/// confirms them).
pub fn y_force(a: &Args, reading: Reading) -> f64 {
    let ((e, mu, lam), [a0, a1, b1], [a0d, _, _], (pw, qw), (bm, ap)) = a.in_plane();
    let (b1c_rate, rate_products) = match reading {
        Reading::Printed => (
            0.25 * qw,
            2.0 * b1 * (1.0 - e * e) * pw - 2.0 * a1 * (1.0 - e * e) * qw,
        ),
        Reading::Corrected => (
            0.25 * (1.0 - e * e) * qw,
            -1.25 * b1 * (1.0 - e * e) * pw - 1.75 * a1 * (1.0 - e * e) * qw,
        ),
    };
    -0.25
        * (a.theta0 - a.k1 * a0)
        * (((e - 2.0 / 3.0) * ap - 2.0 / 3.0 * b1) + 3.0 * a0 * (1.0 - e * e) * mu
            - 2.0 * b1 * (1.0 - e) * mu * mu
            - 2.0 / 3.0 * qw)
        - a.theta_t / 4.0
            * (((2.0 * e / 3.0 - 0.5) * ap - b1 / 2.0) + 2.0 * a0 * mu
                - b1 * (1.0 - e * e) * mu * mu
                - 0.5 * qw)
        - 0.25
            * (a.a1c - a.k1 * a1)
            * (((e - 2.0 / 3.0) * a0d + lam * (1.0 - e * e))
                + mu * (1.25 * a1 * (1.0 - e * e) + 0.25 * (1.0 - e).powi(2) * bm)
                + mu / 4.0 * (1.0 - e * e) * pw)
        - 0.25
            * (a.b1c - a.k1 * b1)
            * (-2.0 / 3.0 * a0
                + mu * (1.75 * b1 * (1.0 - e * e) + 0.25 * (1.0 - e).powi(2) * ap + b1c_rate)
                - mu * mu * (2.0 * a0 * (1.0 - e)))
        - 0.25
            * (4.0 * (1.0 / 3.0 - e + e * e) * a0d * ap - 2.0 * lam * (1.0 - e).powi(2) * ap
                + 2.0 * a0 / 3.0 * pw
                + 2.0 * a0 * (1.0 / 3.0 - e / 2.0) * bm
                - 2.0 * b1 * (lam / 2.0 * (1.0 - e * e) - a0d * (1.0 / 3.0 - e / 2.0))
                + (4.0 * (1.0 / 3.0 - e / 2.0) * a0d - 2.0 * (1.0 - e * e) * lam) * qw)
        - mu / 4.0
            * (6.0 * a0 * lam * (1.0 - e)
                - a1 * b1 / 2.0 * (1.0 - e * e)
                - 3.0 * (1.0 - e).powi(2) * a0 * a0d
                - 1.75 * (1.0 - e).powi(2) * a1 * ap
                + rate_products
                - 1.25 * (1.0 - e).powi(2) * b1 * bm)
        - mu * mu * (a0 * a1 * (1.0 - e))
}

/// The Coriolis shear at the hinges that the printed hub moments omit,
/// 2(eM_β/I_β + e²m_b/I_β)·`rate` (`rate` −p_w/Ω in the pitch moment, q_w/Ω
/// in the roll moment); 0 as printed.
fn coriolis_shear(a: &Args, reading: Reading, rate: f64) -> f64 {
    match reading {
        Reading::Printed => 0.0,
        Reading::Corrected => 2.0 * (a.em + a.e2m) * rate,
    }
}

/// (11), (M_H)_w/((N/2) I_βΩ²).
///
/// The printed `2ḃ1Ω²` is read 2ḃ1Ω (the only dimensionally consistent
/// form; in nondimensional form both readings agree). Correction: the
/// Coriolis shear at the hinges, −2(eM_β/I_β + e²m_b/I_β)p_w/Ω (the
/// 2pΩ(M_β + e m) terms of (B1), which the hub moments omit).
pub fn pitch_moment(a: &Args, reading: Reading) -> f64 {
    let ((e, mu, _), [a0, a1, b1], [_, a1d, b1d], ..) = a.in_plane();
    let a1dd = a.add[1];
    let coriolis = coriolis_shear(a, reading, -a.pw());
    a.kbeta * a1
        - a.em * (a1dd + 2.0 * b1d - a1)
        - a.gamma
            * e
            * (-(1.0 / 6.0 + mu * mu / 8.0 * (1.0 - e)) * (a.a1c - a.k1 * a1)
                - mu / 4.0 * (1.0 - e * e) * a0
                + mu * mu / 8.0 * (1.0 - e) * b1
                + (1.0 / 6.0 - e / 4.0) * (a1d + b1)
                + 1.0 / 6.0 * a.qw())
        + coriolis
}

/// (12), (L_H)_w/((N/2) I_βΩ²). Correction: the Coriolis shear,
/// +2(eM_β/I_β + e²m_b/I_β)q_w/Ω.
pub fn roll_moment(a: &Args, reading: Reading) -> f64 {
    let ((e, mu, _), [a0, a1, b1], [a0d, a1d, b1d], ..) = a.in_plane();
    let b1dd = a.add[2];
    let coriolis = coriolis_shear(a, reading, a.qw());
    a.kbeta * b1
        - a.em * (b1dd - 2.0 * a1d - b1)
        - a.gamma
            * e
            * (mu / 2.0 * (1.0 - e * e) * (a.theta0 - a.k1 * a0)
                - (1.0 / 6.0 + 0.375 * mu * mu * (1.0 - e)) * (a.b1c - a.k1 * b1)
                + mu / 3.0 * a.theta_t
                + mu / 2.0 * (1.0 - e) * a.lambda
                + mu * mu / 8.0 * (1.0 - e) * a1
                - mu / 4.0 * (1.0 - e).powi(2) * a0d
                + (1.0 / 6.0 - e / 4.0) * (b1d - a1)
                + 1.0 / 6.0 * a.pw())
        + coriolis
}

/// (14), 2C_Q/(aσ).
///
/// Corrections: the A1c and B1c groups enter with + (printed −: with the
/// printed signs a hovering rotor's torque would change with cyclic pitch
/// even when the flapping is its exact feathering equivalent); the
/// B1c group's ȧ0 term is μ(ε/4 − 1/6)ȧ0/Ω (printed without μ, which the
/// azimuthal average requires); the θ_t group has +μ/8·p_w like the θ0
/// group's μ/6·p_w (printed without it).
pub fn torque(a: &Args, reading: Reading) -> f64 {
    let ((e, mu, lam), [a0, a1, b1], [a0d, _, b1d], (pw, qw), (bm, ap)) = a.in_plane();
    let (cyclic_sign, b1c_a0d, tt_rate) = match reading {
        Reading::Printed => (-1.0, e / 4.0 - 1.0 / 6.0, 0.0),
        Reading::Corrected => (1.0, mu * (e / 4.0 - 1.0 / 6.0), mu / 8.0 * pw),
    };
    a.delta_a / 4.0 * (1.0 + (1.0 - e * e) * mu * mu)
        - (a.theta0 - a.k1 * a0)
            * (lam / 3.0 + (e / 3.0 - 0.25) * a0d + mu / 6.0 * b1d - mu * e / 4.0 * bm
                + mu / 6.0 * pw)
        + cyclic_sign
            * (a.a1c - a.k1 * a1)
            * ((0.125 - e / 6.0) * ap - mu / 6.0 * a0
                + b1 / 16.0 * (1.0 - e * e) * mu * mu
                + 0.125 * qw)
        + cyclic_sign
            * (a.b1c - a.k1 * b1)
            * ((0.125 - e / 6.0) * bm
                + b1c_a0d * a0d
                + 0.5 * (1.0 - e * e) * (mu * lam / 2.0 + a1 / 8.0 * mu * mu)
                + 0.125 * pw)
        - a.theta_t
            * (lam / 4.0 + (e / 4.0 - 0.2) * a0d + mu / 8.0 * b1d - e * mu / 6.0 * bm + tt_rate)
        - 0.5
            * (1.0 - e * e)
            * (lam * lam
                + lam * mu * a1
                + 2.0 * lam * e * a0d
                + mu * e * (a1 * a0d + a0 * ap)
                + mu * mu * (a0 * a0 / 2.0 + 0.375 * a1 * a1 + 0.125 * b1 * b1))
        + mu / 3.0 * (a1 * a0d + a0 * ap)
        + 2.0 / 3.0 * lam * a0d
        - (-mu / 3.0 * a0 + (0.25 - e / 3.0) * ap) * qw
        - (0.25 - e / 3.0) * bm * pw
        - qw * qw / 8.0
        - pw * pw / 8.0
        - (0.25 - 2.0 / 3.0 * e + e * e / 2.0) * (a0d * a0d + 0.5 * (ap * ap + bm * bm))
}

/// (17): [[∂A1s/∂δA, ∂A1s/∂δL], [∂B1s/∂δA, ∂B1s/∂δL]] for the control
/// sensitivities k1 = ∂a1s/∂δ_L, k2 = ∂b1s/∂δ_A.
///
/// Correction: the printed last entry ends with `K_1` (the pitch–flap
/// ratio); it is the sensitivity k1, like ∂A1s/∂δL.
pub fn phasing(a: &Args, k1s: f64, k2s: f64, reading: Reading) -> [[f64; 2]; 2] {
    let e = a.eps;
    let r = (1.0 - 8.0 / 3.0 * e + 2.0 * e * e) / (1.0 - 4.0 / 3.0 * e);
    let s = 8.0 * (p2(a) - 1.0) / (a.gamma * (1.0 - 4.0 / 3.0 * e));
    let last = match reading {
        Reading::Printed => a.k1,
        Reading::Corrected => k1s,
    };
    [[r * k2s, s * k1s], [s * k2s, -r * last]]
}

/// (18): tan φ of the control advance angle. Correction: the numerator is
/// P² − 1 (printed P²), as the ratio of the (17) entries it is defined as.
pub fn tan_advance(a: &Args, reading: Reading) -> f64 {
    let e = a.eps;
    let num = match reading {
        Reading::Printed => p2(a),
        Reading::Corrected => p2(a) - 1.0,
    };
    num / (a.gamma * (0.125 - e / 3.0 + e * e / 4.0))
}

/// (15): the main rotor's forces and moments in body axes at the centre of
/// gravity from thrust T, H, Y, the hub moments and torque in the
/// hub-body system, with shaft tilt i_F and hub offsets h_F (above),
/// ℓ_F (ahead) and d_F (to the left). The printed `N_F = … sin 1 i Y_F ℓ_F`
/// is read with + (the OCR's `i`), the only sign consistent with ℓ_F in M_F.
#[allow(clippy::too_many_arguments)]
pub fn body_loads(
    t: f64,
    h: f64,
    y: f64,
    lhf: f64,
    mhf: f64,
    q: f64,
    i_f: f64,
    h_f: f64,
    l_f: f64,
    d_f: f64,
) -> [f64; 6] {
    let (s, c) = i_f.sin_cos();
    [
        t * s - h * c,
        y,
        -t * c - h * s,
        lhf * c - q * s + y * h_f + (t * c + h * s) * d_f,
        mhf - (t * s - h * c) * h_f + (t * c + h * s) * l_f,
        q * c + lhf * s + y * l_f + (t * s - h * c) * d_f,
    ]
}
