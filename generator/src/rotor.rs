//! The main rotor of Chen's simplified model for piloted simulation (seed
//! 002, NASA TM-78575), derived from first principles on the engine:
//! the blade flapping equation, its harmonic balance (the tip-path-plane
//! dynamics, the paper's missing equation (1)), the rotor loads summed
//! exactly over N blades, and the control phasing (16)–(18).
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

use crate::expr::{Context, Expr, Node, Symbol};
use crate::number::Number;
use crate::poly::trig_moment;
use std::collections::HashMap;
use std::ops::Mul;

pub mod docs;
pub mod modes;
pub mod mounted;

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
    fn small(&self) -> Vec<(Symbol, u32)> {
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

/// A 3-vector of expressions.
pub type V3 = [Expr; 3];

/// a + b.
pub fn vadd(c: &mut Context, a: V3, b: V3) -> V3 {
    [c.add(a[0], b[0]), c.add(a[1], b[1]), c.add(a[2], b[2])]
}
/// a − b.
pub fn vsub(c: &mut Context, a: V3, b: V3) -> V3 {
    [c.sub(a[0], b[0]), c.sub(a[1], b[1]), c.sub(a[2], b[2])]
}
/// k a.
pub fn vscale(c: &mut Context, a: V3, k: Expr) -> V3 {
    [c.mul(a[0], k), c.mul(a[1], k), c.mul(a[2], k)]
}
/// a · b.
pub fn dot(c: &mut Context, a: V3, b: V3) -> Expr {
    let t: Vec<Expr> = (0..3).map(|i| c.mul(a[i], b[i])).collect();
    c.add_all(t)
}
/// a × b.
pub fn cross(c: &mut Context, a: V3, b: V3) -> V3 {
    let comp = |c: &mut Context, i: usize, j: usize| {
        let x = c.mul(a[i], b[j]);
        let y = c.mul(a[j], b[i]);
        c.sub(x, y)
    };
    [comp(c, 1, 2), comp(c, 2, 0), comp(c, 0, 1)]
}

/// The kinematics and section loads of one blade element (before
/// truncation), in the hub frame H.
#[derive(Clone, Debug)]
pub struct Element {
    /// Position r̄ of the element relative to the hub centre.
    pub position: V3,
    /// Unit span vector e_s (from the hinge along the blade).
    pub span: V3,
    /// Unit tangential vector e_t (direction of rotation).
    pub tangential: V3,
    /// Unit flap normal n.
    pub normal: V3,
    /// Ū_T: air speed at the element from ahead (per ΩR).
    pub ut: Expr,
    /// Ū_P: air speed up through the element (per ΩR).
    pub up: Expr,
    /// Blade pitch θ.
    pub theta: Expr,
    /// Aerodynamic force per unit span per ½ρac(ΩR)²: f_n n + f_t e_t.
    pub aero_force: V3,
    /// Relative and Coriolis acceleration r̄″ + 2ω̄×r̄′ (per Ω²R).
    pub accel_relative: V3,
    /// Transport acceleration ω̄′×r̄ + ω̄×(ω̄×r̄) + hub normal acceleration
    /// less gravity (per Ω²R).
    pub accel_transport: V3,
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
    let r1 = vscale(c, e_r, rho);
    let r2 = vscale(c, e_z, ysb);
    let r = vadd(c, r1, r2);
    let span = {
        let a = vscale(c, e_r, cb);
        let b = vscale(c, e_z, sb);
        vadd(c, a, b)
    };
    let normal = {
        let msb = c.neg(sb);
        let a = vscale(c, e_r, msb);
        let b = vscale(c, e_z, cb);
        vadd(c, a, b)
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
    let wxr = cross(c, omega, r);
    let v = vadd(c, rd, wxr);
    let wind = [s.mu.e, s.mu_y.e, s.lambda.e];
    let air = vsub(c, wind, v);
    let ut = {
        let d = dot(c, air, e_t);
        c.neg(d)
    };
    let up = dot(c, air, normal);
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
        let a = vscale(c, normal, fn_);
        let b = vscale(c, e_t, ft);
        vadd(c, a, b)
    };
    let two = c.int(2);
    let coriolis = {
        let w2 = vscale(c, omega, two);
        cross(c, w2, rd)
    };
    let accel_relative = vadd(c, rdd, coriolis);
    let accel_transport = {
        let a = cross(c, omega_d, r);
        let wr = cross(c, omega, r);
        let b = cross(c, omega, wr);
        let mnz = c.neg(s.nz.e);
        let hub = [zero, zero, mnz];
        let ab = vadd(c, a, b);
        vadd(c, ab, hub)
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

/// Taylor expansion in the bookkeeping parameter η to `order`: each small
/// symbol s of weight w is replaced by ηʷ s, the series in η is cut after
/// ηᵒʳᵈᵉʳ and η set to 1. Works on any expression (sin β, cos β, …).
pub fn truncate(c: &mut Context, e: Expr, small: &[(Symbol, u32)], order: u32) -> Expr {
    let eta = var(c, "__eta");
    let map: HashMap<Symbol, Expr> = small
        .iter()
        .map(|&(s, w)| {
            let se = c.sym(s);
            let ew = c.powi(eta.e, w as i64);
            (s, c.mul(ew, se))
        })
        .collect();
    let scaled = c.subst(e, &map);
    let zero = c.zero();
    let at_zero: HashMap<Symbol, Expr> = HashMap::from([(eta.sym, zero)]);
    let mut terms = Vec::new();
    let mut d = scaled;
    let mut factorial = Number::ONE;
    for k in 0..=order {
        if k > 0 {
            d = c.diff(d, eta.sym);
            factorial = factorial.mul(Number::int(k as i64));
        }
        let v = c.subst(d, &at_zero);
        let k_inv = c.num(factorial.recip());
        terms.push(c.mul(k_inv, v));
    }
    c.add_all(terms)
}

/// Fully expands `e` as a polynomial in `vars` (coefficients rational
/// numbers times the remaining factors), back as an expression. Canonical:
/// equal polynomials give equal ids.
pub fn expand(c: &mut Context, e: Expr, vars: &[Expr]) -> Expr {
    match c.to_poly(e, vars) {
        Ok(p) => c.poly_to_expr(&p),
        Err(_) => e,
    }
}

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

/// Every symbol of `e`, as expressions (for [`expand`]).
pub fn symbols_of(c: &Context, e: &[Expr]) -> Vec<Expr> {
    c.reachable(e)
        .into_iter()
        .filter(|&n| matches!(c.node(n), Node::Sym(_)))
        .collect()
}

/// Copies expressions of `src` into `dst`, each symbol replaced by
/// `map(name)` (an expression of `dst`), rebuilt through `dst`'s canonical
/// constructors: how a model uses the derivation with its own symbols and
/// quantities (e.g. μ as the hub's speed over ΩR).
pub fn transplant(
    src: &Context,
    roots: &[Expr],
    dst: &mut Context,
    map: &mut dyn FnMut(&mut Context, &str) -> Expr,
) -> Vec<Expr> {
    let order = src.reachable(roots);
    let mut table: HashMap<Expr, Expr> = HashMap::with_capacity(order.len());
    for &n in &order {
        let r = match src.node(n).clone() {
            Node::Num(k) => dst.num(k),
            Node::Pi => dst.pi(),
            Node::Sym(sy) => map(dst, src.symbol_name(sy)),
            Node::Add(k, ts) => {
                let items: Vec<(Expr, Number)> = ts.iter().map(|&(t, w)| (table[&t], w)).collect();
                let kc = dst.num(k);
                let sum = dst.linear_combination(items);
                dst.add(kc, sum)
            }
            Node::Mul(k, fs) => {
                let mut items = vec![dst.num(k)];
                for &(b, e) in fs.iter() {
                    let en = dst.num(e);
                    items.push(dst.pow(table[&b], en));
                }
                dst.mul_all(items)
            }
            Node::Pow(b, e) => dst.pow(table[&b], table[&e]),
            Node::Call(f, args) => {
                let a: Vec<Expr> = args.iter().map(|x| table[x]).collect();
                dst.call(f, &a)
            }
        };
        table.insert(n, r);
    }
    roots.iter().map(|r| table[r]).collect()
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

/// `e` expanded as a polynomial in its symbols and cos ψ, sin ψ (ψ itself
/// excluded), in the canonical trigonometric form: a flapping residual
/// ready for its coefficients.
fn expanded_in_azimuth(c: &mut Context, s: &RotorSymbols, e: Expr) -> Expr {
    let vars = {
        let mut v = symbols_of(c, &[e]);
        v.extend([s.cos_psi, s.sin_psi]);
        v.retain(|&x| x != s.psi.e);
        v
    };
    let e = expand(c, e, &vars);
    trig_canonical(c, s, e)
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
    let lever = vscale(c, el.span, y);
    let m_aero = {
        let m = cross(c, lever, el.aero_force);
        let m = dot(c, m, axis);
        let m = truncate(c, m, small, 1);
        let i = radial_integral(c, s, m, opts);
        let half = c.rat(1, 2);
        c.mul_all([half, s.gamma.e, i])
    };
    // inertial moment: −(R²/I_β) ∫ (y e_s × ā)·a dm
    let m_inertia = {
        let acc = vadd(c, el.accel_relative, el.accel_transport);
        let m = cross(c, lever, acc);
        let m = dot(c, m, axis);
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
    fn of_residual(c: &mut Context, s: &RotorSymbols, residual: Expr) -> BladeEquation {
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
fn cyclic_projections(c: &mut Context, s: &RotorSymbols, e: Expr) -> [Expr; 2] {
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
    let hinge = vscale(c, e_r, s.epsilon.e);
    let fv = [f1[0], f1[1], f1[2]];
    let m_shear = cross(c, hinge, fv);
    let kb = c.mul(s.kbeta.e, s.beta[0].e);
    let axis = el.tangential.map(|e| c.neg(e));
    let m_spring = vscale(c, axis, kb);
    let m = vadd(c, m_shear, m_spring);
    let pitch = truncate(c, m[1], small, 1);
    let roll = {
        let t = truncate(c, m[0], small, 1);
        c.neg(t)
    };
    // torque: −[(γ/2)∫ (r̄ × f)·e_z dy − (R²/I_β)∫ (r̄ × ā_rel)·e_z dm]
    let torque = {
        let m = cross(c, el.position, el.aero_force);
        let mz = truncate(c, m[2], small, 2);
        let ia = radial_integral(c, s, mz, opts);
        let ia = c.mul(half_gamma, ia);
        let mi = cross(c, el.position, el.accel_relative);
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

/// The names a declaration gives a rotor component (`rotor` in the
/// declaration language): each of the derivation's parameters and inputs
/// by role, the flapping coordinates and their rates, and the layout of the
/// model's `params` and `inputs` arguments (name and unit, in declaration
/// order).
#[derive(Clone, Debug)]
pub struct ComponentNames<'a> {
    /// The model (module) name.
    pub name: &'a str,
    /// Its title.
    pub title: &'a str,
    /// The declaring file, recorded in the model.
    pub source: &'a str,
    /// The declaration text, fingerprinted (with this derivation's source)
    /// into the manifest.
    pub declaration: &'a str,
    /// γ, ε, K̄β, K1, mβ, m_blade, δ/a.
    pub params: [&'a str; 7],
    /// μ, μ_y, λ, θ0, θt, A1s, B1s, p̄, q̄, ṗ̄, q̇̄, n̄z.
    pub inputs: [&'a str; 12],
    /// a0, a1, b1.
    pub flapping: [&'a str; 3],
    /// Their rates per radian of azimuth.
    pub rates: [&'a str; 3],
    /// The `params` argument: (name, unit) in declaration order.
    pub param_layout: Vec<(&'a str, &'a str)>,
    /// The `inputs` argument: (name, unit) in declaration order.
    pub input_layout: Vec<(&'a str, &'a str)>,
}

/// The derivation's parameter symbols, in the order of
/// [`ComponentNames::params`].
pub const COMPONENT_PARAMS: [&str; 7] = [
    names::GAMMA,
    names::EPSILON,
    names::KBETA,
    names::K1,
    names::MBETA,
    names::MBLADE,
    names::DELTA,
];

/// The derivation's input symbols, in the order of
/// [`ComponentNames::inputs`].
pub const COMPONENT_INPUTS: [&str; 12] = [
    names::MU,
    names::MU_Y,
    names::LAMBDA,
    names::THETA0,
    names::THETA_T,
    names::A1C,
    names::B1C,
    names::P,
    names::Q,
    names::PDOT,
    names::QDOT,
    names::NZ,
];

/// The control phasing of the derivation with unit sensitivities
/// k1 = k2 = 1: G row-major, then tan φ.
fn unit_phasing(d: &mut Derivation) -> [Expr; 5] {
    let cp = control_phasing(&mut d.ctx, &d.sym, &d.tpp);
    let one = d.ctx.one();
    let unit: HashMap<Symbol, Expr> = names::K_SENS
        .iter()
        .map(|n| (d.ctx.symbol(n), one))
        .collect();
    let [[g00, g01], [g10, g11]] = cp.g;
    [g00, g01, g10, g11, cp.tan_phi].map(|e| d.ctx.subst(e, &unit))
}

/// `solve` over the tip-path-plane equations' identity M: u̇ = f (m is not
/// read), for the uniform mass_matrix + forcing + solve composition.
fn identity_solve(
    c: &mut Context,
    identity: &[Expr],
    model: &str,
) -> Result<crate::emit::KernelSpec, crate::Error> {
    let rows: Vec<Vec<Expr>> = identity.chunks(3).map(<[Expr]>::to_vec).collect();
    crate::mechanics::solve::gauss_kernel(c, &rows).ok_or_else(|| crate::Error::Model {
        model: model.into(),
        message: "the identity is singular".into(),
    })
}

/// A rotor alone as a model: the exact (in ε) harmonic-balance derivation
/// ([`derive`] with [`Options::EXACT`]) moved into the model's context under
/// the declaration's names ([`transplant`]), with the tip-path-plane
/// equations a″ = f − D a′ − K a as its dynamics and the kernels `loads`
/// (per blade, a″ from the dynamics), `jacobian_state`, `tpp_damping`,
/// `tpp_stiffness`, `tpp_forcing`, `control_phasing` and `control_advance`
/// (the hover phasing with k1 = k2 = 1). Time is the azimuth ψ = Ωt.
///
/// This is what the declaration language's `rotor` item builds; nothing
/// else assembles these pieces.
pub fn component(n: &ComponentNames) -> Result<crate::model::Model, crate::Error> {
    use crate::emit::{ArgSpec, CompositeSpec, KernelSpec, Shape};
    use crate::model::{fingerprint, Group, Model, Signal};
    let mut d = derive(Options::EXACT);
    let phasing = unit_phasing(&mut d);
    let mut c = Context::new();
    let accelerations: Vec<String> = n.flapping.iter().map(|s| format!("{s}_dd")).collect();
    // derivation symbol name → model symbol
    let mut rename: HashMap<&str, &str> = HashMap::new();
    for (k, s) in n
        .params
        .iter()
        .zip(COMPONENT_PARAMS)
        .chain(n.inputs.iter().zip(COMPONENT_INPUTS))
    {
        rename.insert(s, k);
    }
    for ((tpp, (q, u)), a) in names::TPP
        .iter()
        .zip(n.flapping.iter().zip(&n.rates))
        .zip(&accelerations)
    {
        rename.insert(tpp[0], q);
        rename.insert(tpp[1], u);
        rename.insert(tpp[2], a);
    }
    let mut map = |c: &mut Context, name: &str| -> Expr {
        let m = rename.get(name).copied().unwrap_or(name);
        c.var(m)
    };
    let t = &d.tpp;
    let mut roots: Vec<Expr> = t.d.iter().flatten().copied().collect();
    roots.extend(t.k.iter().flatten().copied());
    roots.extend(t.f);
    roots.extend(d.loads.values);
    roots.extend(phasing);
    let moved = transplant(&d.ctx, &roots, &mut c, &mut map);
    let (dm, rest) = moved.split_at(9);
    let (km, rest) = rest.split_at(9);
    let (fv, rest) = rest.split_at(3);
    let (loads, phasing) = rest.split_at(rest.len() - 5);
    let q: Vec<Expr> = n.flapping.iter().map(|s| c.var(s)).collect();
    let u: Vec<Expr> = n.rates.iter().map(|s| c.var(s)).collect();
    // a″ = f − D a′ − K a
    let mut udot = Vec::new();
    for i in 0..3 {
        let mut terms = vec![fv[i]];
        for j in 0..3 {
            let a = c.mul(dm[3 * i + j], u[j]);
            let b = c.mul(km[3 * i + j], q[j]);
            terms.push(c.neg(a));
            terms.push(c.neg(b));
        }
        udot.push(c.add_all(terms));
    }
    let acc: HashMap<Symbol, Expr> = accelerations
        .iter()
        .zip(&udot)
        .map(|(s, &e)| (c.symbol(s), e))
        .collect();
    let loads = c.subst_many(loads, &acc);
    let (zero, one) = (c.zero(), c.one());
    let identity: Vec<Expr> = (0..9)
        .map(|k| if k % 4 == 0 { one } else { zero })
        .collect();
    let states: Vec<Symbol> = n
        .flapping
        .iter()
        .chain(n.rates.iter())
        .map(|s| c.symbol(s))
        .collect();
    let rhs: Vec<Expr> = u.iter().chain(&udot).copied().collect();
    let mut jac = Vec::new();
    for &e in &rhs {
        for &x in &states {
            jac.push(c.diff(e, x));
        }
    }
    let syms =
        |c: &mut Context, ns: &[&str]| -> Vec<Symbol> { ns.iter().map(|s| c.symbol(s)).collect() };
    let pnames: Vec<&str> = n.param_layout.iter().map(|p| p.0).collect();
    let inames: Vec<&str> = n.input_layout.iter().map(|p| p.0).collect();
    let arg = |name: &str, symbols: Vec<Symbol>| ArgSpec {
        name: name.into(),
        symbols,
        scalar: false,
    };
    let args = vec![
        arg("q", syms(&mut c, &n.flapping)),
        arg("u", syms(&mut c, &n.rates)),
        arg("params", syms(&mut c, &pnames)),
        arg("inputs", syms(&mut c, &inames)),
    ];
    let pi_args = vec![
        arg("params", syms(&mut c, &pnames)),
        arg("inputs", syms(&mut c, &inames)),
    ];
    let p_args = vec![arg("params", syms(&mut c, &pnames))];
    let kernel =
        |name: &str, doc: &str, args: &[ArgSpec], shape: Shape, outputs: Vec<Expr>| KernelSpec {
            name: name.into(),
            doc: doc.into(),
            args: args.to_vec(),
            shape,
            outputs,
            guards: vec![],
            form: Default::default(),
        };
    let solve = identity_solve(&mut c, &identity, n.name)?;
    let kernels = vec![
        kernel("mass_matrix", "The identity: the tip-path-plane equations are a″ = f − D a′ − K a.", &args, Shape::Matrix(3, 3), identity),
        kernel("forcing", "f − D a′ − K a (per rad² of azimuth).", &args, Shape::Vector(3), udot.clone()),
        kernel("qdot", "a′ (per rad of azimuth).", &args, Shape::Vector(3), u.clone()),
        kernel("udot", "a″ = f − D a′ − K a (per rad² of azimuth).", &args, Shape::Vector(3), udot),
        solve,
        kernel(
            "loads",
            "Rotor loads per blade [T, H, Y, M_H, L_H, Q] in the hub-body system (x aft, y at ψ′ = 90°, z up the shaft): forces per I_βΩ²/R, moments per I_βΩ² (multiply by N); a″ from the dynamics.",
            &args,
            Shape::Vector(6),
            loads,
        ),
        kernel("jacobian_state", "∂[a′; a″]/∂[a; a′] = [[0, I], [−K, −D]] (row-major): its eigenvalues are the flapping modes per rev.", &args, Shape::Matrix(6, 6), jac),
        kernel("tpp_damping", "D (row-major; rows the equations of a0, a1, b1).", &pi_args, Shape::Matrix(3, 3), dm.to_vec()),
        kernel("tpp_stiffness", "K (row-major).", &pi_args, Shape::Matrix(3, 3), km.to_vec()),
        kernel("tpp_forcing", "f.", &pi_args, Shape::Vector(3), fv.to_vec()),
        kernel(
            "control_phasing",
            "The hover control phasing G of the paper's (16)–(17) (row-major): the cyclic (A1s, B1s) = G (δ_A, δ_L) that gives the decoupled steady flapping a1 = δ_L, b1 = δ_A (k1 = k2 = 1; for other sensitivities scale column 0 by k2 and column 1 by k1).",
            &p_args,
            Shape::Matrix(2, 2),
            phasing[..4].to_vec(),
        ),
        kernel(
            "control_advance",
            "tan φ = G₁₀/G₀₀, the control advance angle's tangent (the paper's (18)); independent of k1, k2.",
            &p_args,
            Shape::Vector(1),
            phasing[4..].to_vec(),
        ),
    ];
    let sig = |name: &str, unit: &str| Signal {
        name: name.into(),
        unit: Some(unit.into()),
        value: None,
    };
    Ok(Model {
        name: n.name.into(),
        title: n.title.into(),
        source: n.source.into(),
        declaration_hash: fingerprint(&format!("{}{}", n.declaration, include_str!("rotor.rs"))),
        ctx: c,
        states: 6,
        groups: vec![
            Group {
                name: "q".into(),
                description:
                    "Tip-path-plane flapping: coning, longitudinal and lateral tilt (hub-body)"
                        .into(),
                members: n.flapping.iter().map(|s| sig(s, "rad")).collect(),
            },
            Group {
                name: "u".into(),
                description: "Their rates per radian of azimuth".into(),
                members: n.rates.iter().map(|s| sig(s, "rad/rad")).collect(),
            },
            Group {
                name: "params".into(),
                description: "Rotor parameters (nondimensional)".into(),
                members: n.param_layout.iter().map(|p| sig(p.0, p.1)).collect(),
            },
            Group {
                name: "inputs".into(),
                description: "Operating condition, controls and hub motion (nondimensional)".into(),
                members: n.input_layout.iter().map(|p| sig(p.0, p.1)).collect(),
            },
        ],
        kernels,
        composites: vec![CompositeSpec {
            name: "rhs".into(),
            doc: "[a′; a″] for ODE integration in ψ (calls `qdot` and `udot`).".into(),
            parts: vec!["qdot".into(), "udot".into()],
        }],
        mechanics: None,
    })
}
