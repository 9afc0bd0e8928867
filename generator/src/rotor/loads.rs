//! The rotor loads: what one blade applies to the hub with the
//! tip-path-plane flapping substituted ([`loads_of_blade`], [`BladeLoads`]),
//! truncated at each load's natural order, and their sum over the blades
//! ([`Loads`]).

use super::balance::substitute_tpp;
use super::blade::{mass_integral, radial_integral};
use super::{Element, Options, RotorSymbols};
use crate::expr::{Context, Expr, Symbol};
use crate::mechanics::vector::{add3, cross3, scale3};
use crate::series::truncate;

/// The loads of one blade before summation, as trigonometric polynomials
/// in ψ with the tip-path-plane flapping substituted (hub frame H; forces
/// per I_βΩ²/R, moments per I_βΩ²).
#[derive(Clone, Debug)]
pub struct BladeLoads {
    /// Thrust T (force on the hub along z, up the shaft).
    pub thrust: Expr,
    /// H force (along x, ψ = 0).
    pub h: Expr,
    /// Y force (along y, ψ = 90°).
    pub y: Expr,
    /// Hub pitching moment M_H (about y).
    pub pitch: Expr,
    /// Hub rolling moment L_H (about −x, i.e. ψ = 90° side down).
    pub roll: Expr,
    /// Torque Q (drag torque, about −z).
    pub torque: Expr,
}

impl BladeLoads {
    /// The six loads in order T, H, Y, M_H, L_H, Q.
    pub fn all(&self) -> [Expr; 6] {
        [
            self.thrust,
            self.h,
            self.y,
            self.pitch,
            self.roll,
            self.torque,
        ]
    }
}

/// Rotor loads per blade, summed over the blades (mean, and the N/rev
/// harmonics if asked for): T, H, Y, M_H, L_H, Q in the units of
/// [`BladeLoads`]; multiply by N for the rotor.
#[derive(Clone, Debug)]
pub struct Loads {
    /// T, H, Y, M_H, L_H, Q.
    pub values: [Expr; 6],
}

/// The loads one blade applies to the hub, with the tip-path-plane
/// flapping substituted (see the module documentation for what is kept).
pub fn loads_of_blade(
    c: &mut Context,
    s: &RotorSymbols,
    el: &Element,
    small: &[(Symbol, u32)],
    opts: Options,
) -> BladeLoads {
    let half_gamma = {
        let h = c.rat(1, 2);
        c.mul(h, s.gamma.e)
    };
    // hinge force: (γ/2)∫ f dy − (R²/I_β)∫ ā_rel dm, truncated per component
    let force = |c: &mut Context, i: usize, order: u32| -> Expr {
        let fa = truncate(c, el.aero_force[i], small, order);
        let fa = radial_integral(c, s, fa, opts);
        let fa = c.mul(half_gamma, fa);
        let fi = truncate(c, el.accel_relative[i], small, 1);
        let fi = mass_integral(c, s, fi);
        c.sub(fa, fi)
    };
    let f1: Vec<Expr> = (0..3).map(|i| force(c, i, 1)).collect();
    let thrust = f1[2];
    let h = force(c, 0, 2);
    let yf = force(c, 1, 2);
    // hub moments at O(η): ε e_r × F + spring moment K_β β (−e_t)
    let zero = c.zero();
    let e_r = [s.cos_psi, s.sin_psi, zero];
    let hinge = scale3(c, &e_r, s.epsilon.e);
    let fv = [f1[0], f1[1], f1[2]];
    let m_shear = cross3(c, &hinge, &fv);
    let kb = c.mul(s.kbeta.e, s.beta[0].e);
    let axis = el.tangential.map(|e| c.neg(e));
    let m_spring = scale3(c, &axis, kb);
    let m = add3(c, &m_shear, &m_spring);
    let pitch = truncate(c, m[1], small, 1);
    let roll = {
        let t = truncate(c, m[0], small, 1);
        c.neg(t)
    };
    // torque: −[(γ/2)∫ (r̄ × f)·e_z dy − (R²/I_β)∫ (r̄ × ā_rel)·e_z dm]
    let torque = {
        let m = cross3(c, &el.position, &el.aero_force);
        let mz = truncate(c, m[2], small, 2);
        let ia = radial_integral(c, s, mz, opts);
        let ia = c.mul(half_gamma, ia);
        let mi = cross3(c, &el.position, &el.accel_relative);
        let mi = truncate(c, mi[2], small, 1);
        let ii = mass_integral(c, s, mi);
        let t = c.sub(ia, ii);
        c.neg(t)
    };
    let all = [thrust, h, yf, pitch, roll, torque].map(|e| substitute_tpp(c, s, e));
    BladeLoads {
        thrust: all[0],
        h: all[1],
        y: all[2],
        pitch: all[3],
        roll: all[4],
        torque: all[5],
    }
}
