//! A rotor mounted on a vehicle: the harmonic-balance rotor
//! ([`super::derive`] with [`Options::EXACT`]) at a hub point of a
//! [`System`] with a shaft frame fixed in the vehicle, its tip-path-plane
//! flapping three more second-order degrees of freedom, its hub forces and
//! moments coupled into the vehicle's Kane equations, and its uniform
//! momentum inflow solved by Newton steps ([`crate::newton`]). This is what
//! the declaration language's `rotor` with a `hub` builds (the helicopter,
//! `models/src/helicopter.rs`).
//!
//! The shaft frame has x forward in the hub plane, y to the right and z
//! down the shaft. The hub's motion gives the rotor's inputs: the advance
//! ratios μ = v_H·x/(ΩR), μ_y = −v_H·y/(ΩR), μ_z = v_H·z/(ΩR), the hub rates
//! p̄ = ω·x/Ω, q̄ = ω·y/Ω and accelerations ω̇·x/Ω², ω̇·y/Ω², and the normal
//! load n̄ = (a_H − g)·z/(Ω²R), with u̇ as unknowns. The inflow ratio
//! solves λ = μ_z − C_T/(2√(μ² + μ_y² + λ²)) with C_T the aerodynamic thrust
//! coefficient at zero acceleration (linear in λ: C_T = c0 + c1 λ), from the
//! hover value λ0 = μ_z − √(½√(C_T(μ_z)² + 10⁻¹⁰)). The loads per blade
//! become the hub force −T z − H x + Y y at the hub and the moment
//! L x + M y + Q z on the shaft (times N I_βΩ²/R and N I_βΩ²), so the
//! vehicle's rows read M u̇ − f(loads) = 0; the flapping rows are
//! Ω²(a″ + D a′ + K a − f), the coning row blended with ä0 by `teeter`
//! (1 holds the coning). All rows are linear in the accelerations with a
//! constant, non-symmetric M, solved by Gaussian elimination.

use super::{derive, names, Options};
use crate::emit::{ArgSpec, CompositeSpec, KernelSpec, Shape};
use crate::expr::{Context, Expr, Node, Symbol};
use crate::mechanics::{gauss_solve, FrameId, Load, ModelInfo, Param, PointId, System, Vector};
use crate::model::{fingerprint, Group, Model, Signal};
use crate::series::transplant;
use std::collections::HashMap;

/// The vehicle-side description of a mounted rotor: where it is, its
/// dimensional and nondimensional properties (expressions of the system's
/// context), and the names of what it declares.
pub struct Mount<'a> {
    /// The rotor's name (its placeholder loads are named after it).
    pub name: &'a str,
    /// The hub point.
    pub hub: PointId,
    /// The shaft frame (x forward in the hub plane, z down the shaft),
    /// fixed in the vehicle.
    pub shaft: FrameId,
    /// Uniform gravity, if the vehicle has it (it enters the normal load).
    pub gravity: Option<Vector>,
    /// The dimensional properties Ω, R, the number of blades N, I_β
    /// (blade flap inertia) and ρ.
    pub dimensional: [Expr; 5],
    /// γ, ε, K̄β, K1, mβ, m_blade, δ/a (as [`super::COMPONENT_PARAMS`]).
    pub params: [Expr; 7],
    /// θ0, θt, A1s, B1s.
    pub controls: [Expr; 4],
    /// 1: the coning is held (teetering), 0: it is free.
    pub teeter: Expr,
    /// Newton steps of the momentum inflow.
    pub inflow_steps: usize,
    /// The flapping coordinates a0, a1, b1 (rad).
    pub flapping: [&'a str; 3],
    /// Their rates (rad/s).
    pub rates: [&'a str; 3],
    /// The rotor's quantities the vehicle's expressions may name
    /// (placeholder symbols, replaced by their values): μ, μ_y, λ, the
    /// residual of λ, and the loads T, H, Y, M_H, L_H, Q (N, N m).
    pub quantities: Quantities<'a>,
}

/// The names of a mounted rotor's quantities.
pub struct Quantities<'a> {
    /// μ, μ_y.
    pub wind: [&'a str; 2],
    /// λ.
    pub inflow: &'a str,
    /// The momentum equation's residual at the last Newton iterate.
    pub inflow_residual: &'a str,
    /// T, H, Y, M_H, L_H, Q.
    pub loads: [&'a str; 6],
}

/// Kernel documentation lines and the groups' descriptions.
const GUARD_DOC: &str = "`Err` if a pivot of the elimination of M vanishes.";

fn model_error(info: &ModelInfo<'_>, message: String) -> crate::Error {
    crate::Error::Model {
        model: info.name.into(),
        message,
    }
}

/// The symbol of a bare symbol expression.
fn symbol_of(c: &Context, e: Expr) -> Option<Symbol> {
    match c.node(e) {
        Node::Sym(s) => Some(*s),
        _ => None,
    }
}

/// The hub's motion per the rotor's units: (μ, μ_y, μ_z), (p̄, q̄),
/// (ṗ̄, q̇̄), n̄.
struct HubMotion {
    wind: [Expr; 3],
    rates: [Expr; 2],
    accelerations: [Expr; 2],
    normal: Expr,
}

fn hub_motion(s: &mut System, r: &Mount<'_>, udot: &[Symbol]) -> HubMotion {
    let vh = s.velocity(r.hub);
    let w = s.angular_velocity(r.shaft);
    let wdot = s.inertial_rate(&w, udot);
    let ah = s.inertial_rate(&vh, udot);
    let rel = match &r.gravity {
        Some(g) => s.vectors().sub(&ah, g),
        None => ah,
    };
    let v = s.vectors().express(&vh, r.shaft);
    let wc = s.vectors().express(&w, r.shaft);
    let wd = s.vectors().express(&wdot, r.shaft);
    let along = s.vectors().express(&rel, r.shaft)[2];
    let c = &mut s.ctx;
    let [speed, radius, ..] = r.dimensional;
    let omr = c.mul(speed, radius);
    let inv_omr = c.powi(omr, -1);
    let inv_om = c.powi(speed, -1);
    let inv_om2 = c.powi(speed, -2);
    let mu = c.mul(v[0], inv_omr);
    let mu_y = {
        let t = c.mul(v[1], inv_omr);
        c.neg(t)
    };
    let mu_z = c.mul(v[2], inv_omr);
    let inv_r = c.powi(radius, -1);
    HubMotion {
        wind: [mu, mu_y, mu_z],
        rates: [c.mul(wc[0], inv_om), c.mul(wc[1], inv_om)],
        accelerations: [c.mul(wd[0], inv_om2), c.mul(wd[1], inv_om2)],
        normal: c.mul_all([along, inv_om2, inv_r]),
    }
}

/// The rotor's tip-path-plane residuals and loads per blade in the
/// system's context, λ still the unknown `lam`.
fn rotor_in(
    c: &mut Context,
    r: &Mount<'_>,
    hub: &HubMotion,
    lam: Expr,
    acc: &[Expr; 3],
) -> (Vec<Expr>, Vec<Expr>) {
    let d = derive(Options::EXACT);
    let [speed, ..] = r.dimensional;
    let inv_om = c.powi(speed, -1);
    let inv_om2 = c.powi(speed, -2);
    let mut rename: HashMap<&str, Expr> = super::COMPONENT_PARAMS
        .iter()
        .copied()
        .zip(r.params)
        .collect();
    let [theta0, theta_t, a1s, b1s] = r.controls;
    for (k, v) in [
        (names::MU, hub.wind[0]),
        (names::MU_Y, hub.wind[1]),
        (names::LAMBDA, lam),
        (names::THETA0, theta0),
        (names::THETA_T, theta_t),
        (names::A1C, a1s),
        (names::B1C, b1s),
        (names::P, hub.rates[0]),
        (names::Q, hub.rates[1]),
        (names::PDOT, hub.accelerations[0]),
        (names::QDOT, hub.accelerations[1]),
        (names::NZ, hub.normal),
    ] {
        rename.insert(k, v);
    }
    for (((tpp, q), u), &a) in names::TPP.iter().zip(r.flapping).zip(r.rates).zip(acc) {
        let q = c.var(q);
        let u = c.var(u);
        rename.insert(tpp[0], q);
        rename.insert(tpp[1], c.mul(u, inv_om));
        rename.insert(tpp[2], c.mul(a, inv_om2));
    }
    let mut map = |c: &mut Context, name: &str| -> Expr {
        // every symbol of the derivation is one of the above
        rename.get(name).copied().unwrap_or_else(|| c.var(name))
    };
    let mut roots = d.tpp.residual.to_vec();
    roots.extend(d.loads.values);
    let moved = transplant(&d.ctx, &roots, c, &mut map);
    let (tpp, loads) = moved.split_at(3);
    (tpp.to_vec(), loads.to_vec())
}

/// Placeholder hub loads (force at the hub, moment on the shaft, shaft
/// components), replaced by the rotor's after Kane's equations: their
/// symbols.
fn placeholder_loads(s: &mut System, r: &Mount<'_>) -> Vec<Symbol> {
    let place: Vec<Expr> = ["X", "Y", "Z", "L", "M", "N"]
        .iter()
        .map(|a| s.ctx.var(&format!("{}.{a}", r.name)))
        .collect();
    let force = Vector::new(r.shaft, [place[0], place[1], place[2]]);
    s.load(Load::Force(r.hub, force));
    let moment = Vector::new(r.shaft, [place[3], place[4], place[5]]);
    s.load(Load::Torque(r.shaft, moment));
    place.iter().filter_map(|&e| symbol_of(&s.ctx, e)).collect()
}

/// The vehicle of `s` with the rotor `r` mounted on it, as a model: the
/// kernels `mass_matrix`, `forcing`, `qdot`, `udot`, `outputs` (the
/// system's declared outputs, at the solved accelerations),
/// `jacobian_state`, `jacobian_inputs` and `rhs`. `q` is the system's
/// coordinates then the flapping, `u` its speeds then the flapping rates.
pub fn couple(
    mut s: System,
    r: &Mount<'_>,
    info: ModelInfo<'_>,
    params: &[Param],
    inputs: &[Param],
    outputs: &[(String, Option<String>)],
) -> Result<Model, crate::Error> {
    let place_syms = placeholder_loads(&mut s, r);
    let eqs = s.kane().map_err(|source| crate::Error::Kane {
        model: info.name.into(),
        source,
    })?;
    let hub = hub_motion(&mut s, r, &eqs.udot);
    let n = eqs.speeds.len();
    let q_sys: Vec<Symbol> = s.coordinate_symbols().to_vec();
    let c = &mut s.ctx;
    let zero = c.zero();
    let acc_r: [Expr; 3] = r.rates.map(|u| c.var(&format!("{u}_dot")));
    let mut acc: Vec<Expr> = eqs.udot.iter().map(|&x| c.sym(x)).collect();
    acc.extend(acc_r);
    let acc_syms: Vec<Symbol> = acc.iter().filter_map(|&e| symbol_of(c, e)).collect();
    let no_acc: HashMap<Symbol, Expr> = acc_syms.iter().map(|&x| (x, zero)).collect();

    // the rotor, λ an unknown until the momentum equation is solved
    let lam_sym = c.symbol(&format!("{}.lambda", r.name));
    let lam = c.sym(lam_sym);
    let (tpp, loads_nd) = rotor_in(c, r, &hub, lam, &acc_r);
    let [speed, radius, blades, blade_inertia, _] = r.dimensional;
    let o2 = c.powi(speed, 2);
    let ib_om2 = c.mul(blade_inertia, o2);
    let force_scale = {
        let t = c.mul(blades, ib_om2);
        c.div(t, radius)
    };
    let moment_scale = c.mul(blades, ib_om2);
    let thrust_aero = c.subst(loads_nd[0], &no_acc);
    let (lambda, lam_residual) = momentum_inflow(c, r, hub.wind, thrust_aero, force_scale, lam_sym)
        .ok_or_else(|| model_error(&info, "the rotor's thrust is not linear in λ".into()))?;
    let [mu, mu_y, _] = hub.wind;
    let set_lambda = HashMap::from([(lam_sym, lambda)]);
    let tpp = c.subst_many(&tpp, &set_lambda);
    let loads_nd = c.subst_many(&loads_nd, &set_lambda);
    let dim: Vec<Expr> = loads_nd
        .iter()
        .enumerate()
        .map(|(i, &e)| c.mul(e, if i < 3 { force_scale } else { moment_scale }))
        .collect();
    // the hub loads in the shaft frame, and the rotor's named quantities
    let mut values: HashMap<Symbol, Expr> = HashMap::new();
    let hub_loads = [c.neg(dim[1]), dim[2], c.neg(dim[0]), dim[4], dim[3], dim[5]];
    values.extend(place_syms.iter().copied().zip(hub_loads));
    let qn = &r.quantities;
    for (name, v) in qn.loads.iter().zip(&dim) {
        values.insert(c.symbol(name), *v);
    }
    values.insert(c.symbol(qn.wind[0]), mu);
    values.insert(c.symbol(qn.wind[1]), mu_y);
    values.insert(c.symbol(qn.inflow), lambda);
    values.insert(c.symbol(qn.inflow_residual), lam_residual);

    // the rows, linear in the accelerations
    let mut rows = Vec::with_capacity(n + 3);
    for i in 0..n {
        let mut terms: Vec<Expr> = (0..n)
            .map(|j| c.mul(eqs.mass_matrix[i][j], acc[j]))
            .collect();
        let f = c.subst(eqs.forcing[i], &values);
        terms.push(c.neg(f));
        rows.push(c.add_all(terms));
    }
    for (k, &rk) in tpp.iter().enumerate() {
        let row = c.mul(o2, rk);
        if k == 0 {
            let one = c.one();
            let keep = c.sub(one, r.teeter);
            let a = c.mul(keep, row);
            let b = c.mul(r.teeter, acc_r[0]);
            rows.push(c.add(a, b));
        } else {
            rows.push(row);
        }
    }
    let rows = c.subst_many(&rows, &values);
    let size = n + 3;
    let mut m = vec![vec![zero; size]; size];
    let mut forcing = Vec::with_capacity(size);
    for i in 0..size {
        for j in 0..size {
            m[i][j] = c.diff(rows[i], acc_syms[j]);
        }
        let r0 = c.subst(rows[i], &no_acc);
        forcing.push(c.neg(r0));
    }
    // the states and inputs, as the kernels' arguments order them
    let flap_q: Vec<Symbol> = r.flapping.iter().map(|x| c.symbol(x)).collect();
    let flap_u: Vec<Symbol> = r.rates.iter().map(|x| c.symbol(x)).collect();
    let q_all: Vec<Symbol> = q_sys.iter().chain(&flap_q).copied().collect();
    let u_all: Vec<Symbol> = eqs.speeds.iter().chain(&flap_u).copied().collect();
    let state_syms: Vec<Symbol> = q_all.iter().chain(&u_all).copied().collect();
    let runtime = |ps: &[Param]| -> Vec<String> {
        ps.iter()
            .filter(|p| p.baked.is_none())
            .map(|p| p.name.clone())
            .collect()
    };
    let (p_names, i_names) = (runtime(params), runtime(inputs));
    let input_syms: Vec<Symbol> = i_names.iter().map(|x| c.symbol(x)).collect();
    let m_flat: Vec<Expr> = m.iter().flatten().copied().collect();
    if let Some(sy) = c
        .free_symbols(&m_flat)
        .into_iter()
        .find(|x| state_syms.contains(x) || input_syms.contains(x))
    {
        return Err(model_error(
            &info,
            format!(
                "the mass matrix with the rotor `{}` depends on `{}`: a mounted rotor needs a constant mass matrix (body-axis speeds)",
                r.name,
                c.symbol_name(sy)
            ),
        ));
    }
    // columns: f, then ∂f/∂x for the states and the inputs
    let mut columns: Vec<Vec<Expr>> = vec![forcing.clone()];
    for &x in state_syms.iter().chain(&input_syms) {
        columns.push(forcing.iter().map(|&f| c.diff(f, x)).collect());
    }
    let rhs: Vec<Vec<Expr>> = (0..size)
        .map(|i| columns.iter().map(|col| col[i]).collect())
        .collect();
    let (sol, pivots) = gauss_solve(c, &m, &rhs)
        .ok_or_else(|| model_error(&info, "the mass matrix is singular".into()))?;
    let udot: Vec<Expr> = sol.iter().map(|row| row[0]).collect();
    let guards: Vec<Expr> = pivots.iter().map(|&p| c.abs(p)).collect();
    let mut qdot: Vec<Expr> = eqs.qdot.clone();
    qdot.extend(r.rates.map(|u| c.var(u)));
    let ns = state_syms.len();
    let mut jac_state = Vec::with_capacity(ns * ns);
    let mut jac_inputs = Vec::with_capacity(ns * input_syms.len());
    for &e in &qdot {
        for &x in &state_syms {
            jac_state.push(c.diff(e, x));
        }
    }
    for row in &sol {
        jac_state.extend(&row[1..=ns]);
    }
    for &e in &qdot {
        for &x in &input_syms {
            jac_inputs.push(c.diff(e, x));
        }
    }
    for row in &sol {
        jac_inputs.extend(&row[1 + ns..]);
    }
    let at_acc: HashMap<Symbol, Expr> =
        acc_syms.iter().copied().zip(udot.iter().copied()).collect();
    let outs = c.subst_many(&eqs.outputs, &values);
    let outs = c.subst_many(&outs, &at_acc);

    package(
        s,
        r,
        Declared {
            info,
            params,
            inputs,
            outputs,
        },
        Kernels {
            q: q_all,
            u: u_all,
            params: p_names,
            inputs: input_syms,
            mass_matrix: m_flat,
            forcing,
            qdot,
            udot,
            outputs: outs,
            jacobian_state: jac_state,
            jacobian_inputs: jac_inputs,
            guards,
            size,
        },
    )
}

/// The momentum inflow: λ solving λ = μ_z − C_T(λ)/(2√(μ² + μ_y² + λ²)),
/// C_T from the aerodynamic thrust per blade `thrust_aero` (accelerations
/// zero, λ the symbol `lam_sym`) times `force_scale`; the solution and the
/// residual at the last Newton iterate (`None` if C_T is not linear in λ).
fn momentum_inflow(
    c: &mut Context,
    r: &Mount<'_>,
    wind: [Expr; 3],
    thrust_aero: Expr,
    force_scale: Expr,
    lam_sym: Symbol,
) -> Option<(Expr, Expr)> {
    let zero = c.zero();
    // C_T = T/(ρπR²(ΩR)²)
    let pi = c.pi();
    let [speed, radius, _, _, density] = r.dimensional;
    let ct_per_thrust = {
        let r2 = c.powi(radius, 2);
        let omr = c.mul(speed, radius);
        let omr2 = c.powi(omr, 2);
        let den = c.mul_all([density, pi, r2, omr2]);
        c.powi(den, -1)
    };
    let ct_lam = c.mul_all([thrust_aero, force_scale, ct_per_thrust]);
    let c1 = c.diff(ct_lam, lam_sym);
    let c2 = c.diff(c1, lam_sym);
    if !c.is_zero(c2) {
        return None;
    }
    let c0 = c.subst(ct_lam, &HashMap::from([(lam_sym, zero)]));
    let [mu, mu_y, mu_z] = wind;
    let lam = c.sym(lam_sym);
    let residual = {
        let (m2, my2, l2) = (c.powi(mu, 2), c.powi(mu_y, 2), c.powi(lam, 2));
        let s2 = c.add_all([m2, my2, l2]);
        let sq = c.sqrt(s2);
        let two = c.int(2);
        let two_s = c.mul(two, sq);
        let ct = {
            let t = c.mul(c1, lam);
            c.add(c0, t)
        };
        let a = c.sub(lam, mu_z);
        let b = c.div(ct, two_s);
        c.add(a, b)
    };
    let start = {
        let t = c.mul(c1, mu_z);
        let ct_z = c.add(c0, t);
        let sq = c.powi(ct_z, 2);
        let tiny = c.float(1e-10);
        let s2 = c.add(sq, tiny);
        let a = c.sqrt(s2);
        let half = c.rat(1, 2);
        let h = c.mul(half, a);
        let v0 = c.sqrt(h);
        c.sub(mu_z, v0)
    };
    Some(crate::newton::newton(
        c,
        residual,
        lam_sym,
        start,
        r.inflow_steps,
    ))
}

/// The kernels' expressions and arguments of a coupled vehicle.
struct Kernels {
    q: Vec<Symbol>,
    u: Vec<Symbol>,
    params: Vec<String>,
    inputs: Vec<Symbol>,
    mass_matrix: Vec<Expr>,
    forcing: Vec<Expr>,
    qdot: Vec<Expr>,
    udot: Vec<Expr>,
    outputs: Vec<Expr>,
    jacobian_state: Vec<Expr>,
    jacobian_inputs: Vec<Expr>,
    guards: Vec<Expr>,
    size: usize,
}

/// What [`couple`] was called with, passed on to [`package`].
struct Declared<'a> {
    info: ModelInfo<'a>,
    params: &'a [Param],
    inputs: &'a [Param],
    outputs: &'a [(String, Option<String>)],
}

/// The model: kernels (baked parameters as numbers), groups, `rhs`.
fn package(
    mut s: System,
    r: &Mount<'_>,
    d: Declared<'_>,
    k: Kernels,
) -> Result<Model, crate::Error> {
    let Declared {
        info,
        params,
        inputs,
        outputs,
    } = d;
    let c = &mut s.ctx;
    // baked parameters become numbers
    let bake: HashMap<Symbol, Expr> = params
        .iter()
        .chain(inputs)
        .filter_map(|p| p.baked.map(|v| (c.symbol(&p.name), c.float(v))))
        .collect();
    let bake_all = |c: &mut Context, v: Vec<Expr>| c.subst_many(&v, &bake);
    let arg = |name: &str, symbols: Vec<Symbol>| ArgSpec {
        name: name.into(),
        symbols,
        scalar: false,
    };
    let p_syms: Vec<Symbol> = k.params.iter().map(|x| c.symbol(x)).collect();
    let args = vec![
        arg("q", k.q.clone()),
        arg("u", k.u.clone()),
        arg("params", p_syms),
        arg("inputs", k.inputs.clone()),
    ];
    let mut kernels = Vec::new();
    let size_s = 2 * k.size;
    let ni = k.inputs.len();
    for (name, doc, shape, outputs, guarded) in [
        ("mass_matrix", "M of M u̇ = f (row-major, constant, not symmetric: the vehicle's Kane mass matrix and the rotor's inertial couplings).".to_string(), Shape::Matrix(k.size, k.size), k.mass_matrix, false),
        ("forcing", "f of M u̇ = f.".to_string(), Shape::Vector(k.size), k.forcing, false),
        ("qdot", "Kinematics: the vehicle's coordinate rates, then the flapping rates.".to_string(), Shape::Vector(k.size), k.qdot, false),
        ("udot", format!("u̇ = M⁻¹ f by Gaussian elimination. {GUARD_DOC}"), Shape::Vector(k.size), k.udot, true),
        ("outputs", format!("The declared outputs at u̇ from `udot`. {GUARD_DOC}"), Shape::Vector(k.outputs.len()), k.outputs, true),
        ("jacobian_state", format!("∂[q̇; u̇]/∂[q; u] (row-major), = [∂q̇/∂x; M⁻¹ ∂f/∂x] (M is constant). {GUARD_DOC}"), Shape::Matrix(size_s, size_s), k.jacobian_state, true),
        ("jacobian_inputs", format!("∂[q̇; u̇]/∂inputs (row-major). {GUARD_DOC}"), Shape::Matrix(size_s, ni), k.jacobian_inputs, true),
    ] {
        let outputs = bake_all(c, outputs);
        let guards = if guarded { bake_all(c, k.guards.clone()) } else { vec![] };
        kernels.push(KernelSpec {
            name: name.into(),
            doc,
            args: args.clone(),
            shape,
            outputs,
            guards,
            form: Default::default(),
        });
        if name == "udot" {
            // M u̇ = f solved alone, over the (baked) structure of M
            let m = &kernels[0].outputs;
            let rows: Vec<Vec<Expr>> = m.chunks(k.size).map(<[Expr]>::to_vec).collect();
            let solve = crate::mechanics::solve::gauss_kernel(c, &rows).ok_or_else(|| {
                model_error(&info, "the mass matrix is structurally singular".into())
            })?;
            kernels.push(solve);
        }
    }
    let sig = |name: &str, unit: Option<String>| Signal {
        name: name.into(),
        unit,
        value: None,
    };
    let named =
        |c: &Context, xs: &[Symbol], units: &dyn Fn(&str) -> Option<String>| -> Vec<Signal> {
            xs.iter()
                .map(|&x| {
                    let n = c.symbol_name(x);
                    sig(n, units(n))
                })
                .collect()
        };
    let state_unit = |n: &str| -> Option<String> {
        if r.flapping.contains(&n) {
            Some("rad".into())
        } else if r.rates.contains(&n) {
            Some("rad/s".into())
        } else {
            s.unit_of(n).map(str::to_string)
        }
    };
    let of = |ps: &[Param]| -> Vec<Signal> {
        ps.iter()
            .filter(|p| p.baked.is_none())
            .map(|p| sig(&p.name, p.unit.clone()))
            .collect()
    };
    let groups = vec![
        Group {
            name: "q".into(),
            description: format!(
                "Coordinates, then the rotor `{}`'s tip-path-plane flapping (hub-body)",
                r.name
            ),
            members: named(&s.ctx, &k.q, &state_unit),
        },
        Group {
            name: "u".into(),
            description: "Speeds, then the flapping rates".into(),
            members: named(&s.ctx, &k.u, &state_unit),
        },
        Group {
            name: "params".into(),
            description: "Parameters".into(),
            members: of(params),
        },
        Group {
            name: "inputs".into(),
            description: "Inputs".into(),
            members: of(inputs),
        },
        Group {
            name: "outputs".into(),
            description: "Outputs of `outputs`".into(),
            members: outputs.iter().map(|(n, u)| sig(n, u.clone())).collect(),
        },
    ];
    Ok(Model {
        name: info.name.into(),
        title: info.title.into(),
        source: info.source.into(),
        declaration_hash: fingerprint(&format!(
            "{}{}{}",
            info.declaration,
            super::SOURCE,
            include_str!("mounted.rs")
        )),
        states: size_s,
        groups,
        kernels,
        composites: vec![CompositeSpec {
            name: "rhs".into(),
            doc: "State derivative [q̇; u̇] (calls `qdot` and `udot`); `Err` as `udot`.".into(),
            parts: vec!["qdot".into(), "udot".into()],
        }],
        mechanics: None,
        ctx: s.ctx,
    })
}
