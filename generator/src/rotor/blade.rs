//! One blade: the kinematics and section loads of a blade element in the
//! hub frame ([`element`]), the integrals along the blade ([`radial_integral`])
//! and over its mass ([`mass_integral`]), and its flapping equation
//! ([`blade_equation`]), all as in the [rotor documentation](super).

use super::balance::expanded_in_azimuth;
use super::{Options, RotorSymbols};
use crate::expr::{Context, Expr, Symbol};
use crate::mechanics::vector::{add3, cross3, dot3, scale3, sub3, Components};
use crate::series::truncate;
use std::collections::HashMap;

/// The kinematics and section loads of one blade element (before
/// truncation), in the hub frame H.
#[derive(Clone, Debug)]
pub struct Element {
    /// Position r̄ of the element relative to the hub centre.
    pub position: Components,
    /// Unit span vector e_s (from the hinge along the blade).
    pub span: Components,
    /// Unit tangential vector e_t (direction of rotation).
    pub tangential: Components,
    /// Unit flap normal n.
    pub normal: Components,
    /// Ū_T: air speed at the element from ahead (per ΩR).
    pub ut: Expr,
    /// Ū_P: air speed up through the element (per ΩR).
    pub up: Expr,
    /// Blade pitch θ.
    pub theta: Expr,
    /// Aerodynamic force per unit span per ½ρac(ΩR)²: f_n n + f_t e_t.
    pub aero_force: Components,
    /// Relative and Coriolis acceleration r̄″ + 2ω̄×r̄′ (per Ω²R).
    pub accel_relative: Components,
    /// Transport acceleration ω̄′×r̄ + ω̄×(ω̄×r̄) + hub normal acceleration
    /// less gravity (per Ω²R).
    pub accel_transport: Components,
}

/// The blade element of the module documentation.
pub fn element(c: &mut Context, s: &RotorSymbols) -> Element {
    let (cp, sp) = (s.cos_psi, s.sin_psi);
    let zero = c.zero();
    let one = c.one();
    let e_r = [cp, sp, zero];
    let msp = c.neg(sp);
    let e_t = [msp, cp, zero];
    let e_z = [zero, zero, one];
    let beta = s.beta[0].e;
    let (cb, sb) = (c.cos(beta), c.sin(beta));
    let y = s.y.e;
    let eps = s.epsilon.e;
    // r = (ε + y cos β) e_r + y sin β e_z
    let ycb = c.mul(y, cb);
    let rho = c.add(eps, ycb);
    let ysb = c.mul(y, sb);
    let r1 = scale3(c, &e_r, rho);
    let r2 = scale3(c, &e_z, ysb);
    let r = add3(c, &r1, &r2);
    let span = {
        let a = scale3(c, &e_r, cb);
        let b = scale3(c, &e_z, sb);
        add3(c, &a, &b)
    };
    let normal = {
        let msb = c.neg(sb);
        let a = scale3(c, &e_r, msb);
        let b = scale3(c, &e_z, cb);
        add3(c, &a, &b)
    };
    // derivatives along ψ in the hub frame
    let mut ds: HashMap<Symbol, Expr> = HashMap::new();
    ds.insert(s.psi.sym, one);
    ds.insert(s.beta[0].sym, s.beta[1].e);
    ds.insert(s.beta[1].sym, s.beta[2].e);
    let rd: Vec<Expr> = c.derivative_along(&r, &ds);
    let rd = [rd[0], rd[1], rd[2]];
    let rdd: Vec<Expr> = c.derivative_along(&rd, &ds);
    let rdd = [rdd[0], rdd[1], rdd[2]];
    let mp = c.neg(s.p.e);
    let mpd = c.neg(s.pdot.e);
    let omega = [mp, s.q.e, zero];
    let omega_d = [mpd, s.qdot.e, zero];
    // velocity of the element relative to the hub centre (inertial rates)
    let wxr = cross3(c, &omega, &r);
    let v = add3(c, &rd, &wxr);
    let wind = [s.mu.e, s.mu_y.e, s.lambda.e];
    let air = sub3(c, &wind, &v);
    let ut = {
        let d = dot3(c, &air, &e_t);
        c.neg(d)
    };
    let up = dot3(c, &air, &normal);
    // θ = θ0 − A1c cos ψ − B1c sin ψ + x θt − K1 β
    let x = c.add(eps, y);
    let theta = {
        let a = c.mul(s.a1c.e, cp);
        let b = c.mul(s.b1c.e, sp);
        let t = c.mul(x, s.theta_t.e);
        let k = c.mul(s.k1.e, beta);
        let (na, nb, nk) = (c.neg(a), c.neg(b), c.neg(k));
        c.add_all([s.theta0.e, na, nb, t, nk])
    };
    let ut2 = c.powi(ut, 2);
    let fn_ = {
        let a = c.mul(ut2, theta);
        let b = c.mul(ut, up);
        c.add(a, b)
    };
    let ft = {
        let a = c.mul_all([ut, up, theta]);
        let b = c.powi(up, 2);
        let d = c.mul(s.delta.e, ut2);
        let nd = c.neg(d);
        c.add_all([a, b, nd])
    };
    let aero_force = {
        let a = scale3(c, &normal, fn_);
        let b = scale3(c, &e_t, ft);
        add3(c, &a, &b)
    };
    let two = c.int(2);
    let coriolis = {
        let w2 = scale3(c, &omega, two);
        cross3(c, &w2, &rd)
    };
    let accel_relative = add3(c, &rdd, &coriolis);
    let accel_transport = {
        let a = cross3(c, &omega_d, &r);
        let wr = cross3(c, &omega, &r);
        let b = cross3(c, &omega, &wr);
        let mnz = c.neg(s.nz.e);
        let hub = [zero, zero, mnz];
        let ab = add3(c, &a, &b);
        add3(c, &ab, &hub)
    };
    Element {
        position: r,
        span,
        tangential: e_t,
        normal,
        ut,
        up,
        theta,
        aero_force,
        accel_relative,
        accel_transport,
    }
}

/// ∫₀^{1−ε} `integrand` dy (a polynomial in y), each result cut after
/// εᵏ when `epsilon_order` is `Some(k)`.
pub fn radial_integral(c: &mut Context, s: &RotorSymbols, integrand: Expr, opts: Options) -> Expr {
    let p = match c.to_poly(integrand, &[s.y.e]) {
        Ok(p) => p,
        Err(e) => panic!("radial integrand is not polynomial in y: {e}"),
    };
    let zero = c.zero();
    let one = c.one();
    let hi = c.sub(one, s.epsilon.e);
    let integrated = c.integrate_var(&p, 0, zero, hi);
    let r = c.poly_to_expr(&integrated);
    cut_epsilon(c, s, r, opts)
}

fn cut_epsilon(c: &mut Context, s: &RotorSymbols, e: Expr, opts: Options) -> Expr {
    match opts.epsilon_order {
        None => e,
        Some(k) => match c.to_poly(e, &[s.epsilon.e]) {
            Ok(p) => {
                let t = p.truncate(&[1], k);
                c.poly_to_expr(&t)
            }
            Err(_) => e,
        },
    }
}

/// ∫ `integrand` dm over the blade (a polynomial in y): each yᵏ becomes
/// the mass moment (R²/I_β)∫yᵏ dm — `mblade`, `mbeta`, 1 for k = 0, 1, 2.
pub fn mass_integral(c: &mut Context, s: &RotorSymbols, integrand: Expr) -> Expr {
    let p = match c.to_poly(integrand, &[s.y.e]) {
        Ok(p) => p,
        Err(e) => panic!("inertial integrand is not polynomial in y: {e}"),
    };
    let mut terms = Vec::new();
    for (k, &coef) in &p.terms {
        let moment = match k[0] {
            0 => s.mblade.e,
            1 => s.mbeta.e,
            2 => c.one(),
            n => panic!("mass moment of order {n} needed (only 0, 1, 2 are parameters)"),
        };
        terms.push(c.mul(coef, moment));
    }
    c.add_all(terms)
}

/// The blade's flapping equation: residual E = β″ + d(ψ)β′ + k(ψ)β − F(ψ)
/// (zero on a solution).
#[derive(Clone, Debug)]
pub struct BladeEquation {
    /// E, linear in β, β′, β″.
    pub residual: Expr,
    /// d(ψ), the coefficient of β′.
    pub damping: Expr,
    /// k(ψ), the coefficient of β.
    pub stiffness: Expr,
    /// F(ψ) = −E at β = β′ = β″ = 0.
    pub forcing: Expr,
}

/// The flapping equation of one blade: moments about the flap hinge
/// (axis −e_t, flap up positive) of the aerodynamic forces, the blade's
/// inertia (d'Alembert, full acceleration) and the spring, per I_βΩ².
pub fn blade_equation(
    c: &mut Context,
    s: &RotorSymbols,
    el: &Element,
    small: &[(Symbol, u32)],
    opts: Options,
) -> BladeEquation {
    let axis = el.tangential.map(|e| c.neg(e));
    let y = s.y.e;
    // aerodynamic moment: (γ/2) ∫ (y e_s × f)·a dy
    let lever = scale3(c, &el.span, y);
    let m_aero = {
        let m = cross3(c, &lever, &el.aero_force);
        let m = dot3(c, &m, &axis);
        let m = truncate(c, m, small, 1);
        let i = radial_integral(c, s, m, opts);
        let half = c.rat(1, 2);
        c.mul_all([half, s.gamma.e, i])
    };
    // inertial moment: −(R²/I_β) ∫ (y e_s × ā)·a dm
    let m_inertia = {
        let acc = add3(c, &el.accel_relative, &el.accel_transport);
        let m = cross3(c, &lever, &acc);
        let m = dot3(c, &m, &axis);
        let m = truncate(c, m, small, 1);
        let i = mass_integral(c, s, m);
        c.neg(i)
    };
    let spring = c.mul(s.kbeta.e, s.beta[0].e);
    // E = −(M_aero + M_inertia − K_β β)
    let total = {
        let ns = c.neg(spring);
        c.add_all([m_aero, m_inertia, ns])
    };
    let residual = c.neg(total);
    let residual = expanded_in_azimuth(c, s, residual);
    let inertia = c.diff(residual, s.beta[2].sym);
    assert!(
        c.as_number(inertia).is_some_and(|n| n.is_one()),
        "the coefficient of β″ is not 1: {}",
        c.display(inertia)
    );
    BladeEquation::of_residual(c, s, residual)
}

impl BladeEquation {
    /// The equation of a residual linear in β, β′ with unit β″: its
    /// damping and stiffness coefficients and forcing (β = β′ = 0).
    pub(super) fn of_residual(c: &mut Context, s: &RotorSymbols, residual: Expr) -> BladeEquation {
        let damping = c.diff(residual, s.beta[1].sym);
        let stiffness = c.diff(residual, s.beta[0].sym);
        let zero = c.zero();
        let at0: HashMap<Symbol, Expr> = s.beta.iter().map(|b| (b.sym, zero)).collect();
        let f0 = c.subst(residual, &at0);
        let forcing = c.neg(f0);
        BladeEquation {
            residual,
            damping,
            stiffness,
            forcing,
        }
    }
}
