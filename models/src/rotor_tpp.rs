//! Seed 002: the tip-path-plane flapping dynamics of Chen's rotor, built
//! directly on `kanegen::rotor` (exact in ε, hub-body system with the
//! in-plane wind (μ, μ_y), so smooth through hover), nondimensional: time is
//! the azimuth ψ = Ωt, so the state derivatives are per radian of azimuth
//! and the eigenvalues of `jacobian_state` are per rev.
//!
//! State q = (a0, a1, b1), u = (a0′, a1′, b1′); a″ = f − D a′ − K a
//! (`docs/rotor-equations.md`). `loads` gives the rotor loads per blade
//! (forces per I_βΩ²/R, moments per I_βΩ²; multiply by N), with a″ from
//! the dynamics; `tpp_damping`, `tpp_stiffness`, `tpp_forcing` the matrices;
//! `control_phasing` and `control_advance` the hover control phasing of the
//! paper's (16)–(18) (`kanegen::rotor::control_phasing`, k1 = k2 = 1), so
//! that the scenarios evaluate compiled kernels instead of deriving.

use kanegen::emit::{ArgSpec, CompositeSpec, KernelSpec, Shape};
use kanegen::model::{fingerprint, Group, Model, Signal};
use kanegen::rotor::{self, names, Options};
use kanegen::{Context, Expr, Symbol};
use std::collections::HashMap;

/// Parameters: (kernel name, derivation symbol, unit, description).
pub const PARAMS: [(&str, &str, &str); 7] = [
    ("gamma", names::GAMMA, "Lock number ρacR⁴/I_β"),
    ("epsilon", names::EPSILON, "hinge offset e/R"),
    ("kbeta", names::KBETA, "hinge spring K_β/(I_βΩ²)"),
    ("K1", names::K1, "pitch–flap coupling tan δ3"),
    ("mbeta", names::MBETA, "R M_β/I_β"),
    ("mblade", names::MBLADE, "R² m_b/I_β"),
    (
        "delta_a",
        names::DELTA,
        "profile drag coefficient / lift slope",
    ),
];

/// Inputs: (kernel name, derivation symbol, description).
pub const INPUTS: [(&str, &str, &str); 12] = [
    ("mu", names::MU, "in-plane wind toward the tail, per ΩR"),
    ("mu_y", names::MU_Y, "in-plane wind toward ψ′ = 90°, per ΩR"),
    (
        "lambda",
        names::LAMBDA,
        "inflow ratio (up through the disc)",
    ),
    ("theta0", names::THETA0, "collective pitch"),
    ("theta_t", names::THETA_T, "linear twist"),
    ("A1s", names::A1C, "lateral cyclic (cos ψ′)"),
    ("B1s", names::B1C, "longitudinal cyclic (sin ψ′)"),
    ("p_bar", names::P, "hub roll rate p/Ω"),
    ("q_bar", names::Q, "hub pitch rate q/Ω"),
    ("pdot_bar", names::PDOT, "hub roll acceleration ṗ/Ω²"),
    ("qdot_bar", names::QDOT, "hub pitch acceleration q̇/Ω²"),
    ("nz_bar", names::NZ, "(normal acceleration − g)/(Ω²R)"),
];

const STATES: [&str; 3] = ["a0", "a1", "b1"];
const SPEEDS: [&str; 3] = ["a0_d", "a1_d", "b1_d"];

/// The control phasing of the derivation with unit sensitivities
/// k1 = k2 = 1: G row-major, then tan φ.
fn unit_phasing(d: &mut rotor::Derivation) -> [Expr; 5] {
    let cp = rotor::control_phasing(&mut d.ctx, &d.sym, &d.tpp);
    let one = d.ctx.one();
    let unit: HashMap<Symbol, Expr> = names::K_SENS
        .iter()
        .map(|n| (d.ctx.symbol(n), one))
        .collect();
    let [[g00, g01], [g10, g11]] = cp.g;
    [g00, g01, g10, g11, cp.tan_phi].map(|e| d.ctx.subst(e, &unit))
}

/// Derives the model.
pub fn build() -> Result<Model, kanegen::Error> {
    let mut d = rotor::derive(Options::EXACT);
    let phasing = unit_phasing(&mut d);
    let mut c = Context::new();
    // derivation symbol name → model symbol
    let mut rename: HashMap<&str, &str> = HashMap::new();
    for (k, n, _) in PARAMS.iter().chain(INPUTS.iter()) {
        rename.insert(n, k);
    }
    for i in 0..3 {
        rename.insert(names::TPP[i][0], STATES[i]);
        rename.insert(names::TPP[i][1], SPEEDS[i]);
        rename.insert(names::TPP[i][2], ["a0_dd", "a1_dd", "b1_dd"][i]);
    }
    let mut map = |c: &mut Context, name: &str| -> Expr {
        let n = rename.get(name).copied().unwrap_or(name);
        c.var(n)
    };
    let t = &d.tpp;
    let mut roots: Vec<Expr> = t.d.iter().flatten().copied().collect();
    roots.extend(t.k.iter().flatten().copied());
    roots.extend(t.f);
    roots.extend(d.loads.values);
    roots.extend(phasing);
    let moved = rotor::transplant(&d.ctx, &roots, &mut c, &mut map);
    let (dm, rest) = moved.split_at(9);
    let (km, rest) = rest.split_at(9);
    let (fv, rest) = rest.split_at(3);
    let (loads, phasing) = rest.split_at(rest.len() - 5);
    let q: Vec<Expr> = STATES.iter().map(|n| c.var(n)).collect();
    let u: Vec<Expr> = SPEEDS.iter().map(|n| c.var(n)).collect();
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
    let acc: HashMap<Symbol, Expr> = ["a0_dd", "a1_dd", "b1_dd"]
        .iter()
        .zip(&udot)
        .map(|(n, &e)| (c.symbol(n), e))
        .collect();
    let loads = c.subst_many(loads, &acc);
    let (zero, one) = (c.zero(), c.one());
    let identity: Vec<Expr> = (0..9)
        .map(|k| if k % 4 == 0 { one } else { zero })
        .collect();
    let states: Vec<Symbol> = STATES
        .iter()
        .chain(SPEEDS.iter())
        .map(|n| c.symbol(n))
        .collect();
    let rhs: Vec<Expr> = u.iter().chain(&udot).copied().collect();
    let mut jac = Vec::new();
    for &e in &rhs {
        for &x in &states {
            jac.push(c.diff(e, x));
        }
    }
    let syms =
        |c: &mut Context, ns: &[&str]| -> Vec<Symbol> { ns.iter().map(|n| c.symbol(n)).collect() };
    let pnames: Vec<&str> = PARAMS.iter().map(|p| p.0).collect();
    let inames: Vec<&str> = INPUTS.iter().map(|p| p.0).collect();
    let arg = |name: &str, symbols: Vec<Symbol>| ArgSpec {
        name: name.into(),
        symbols,
        scalar: false,
    };
    let args = vec![
        arg("q", syms(&mut c, &STATES)),
        arg("u", syms(&mut c, &SPEEDS)),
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
        };
    let kernels = vec![
        kernel("mass_matrix", "The identity: the tip-path-plane equations are a″ = f − D a′ − K a.", &args, Shape::Matrix(3, 3), identity),
        kernel("forcing", "f − D a′ − K a (per rad² of azimuth).", &args, Shape::Vector(3), udot.clone()),
        kernel("qdot", "a′ (per rad of azimuth).", &args, Shape::Vector(3), u.clone()),
        kernel("udot", "a″ = f − D a′ − K a (per rad² of azimuth).", &args, Shape::Vector(3), udot),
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
        name: "rotor_tpp".into(),
        title: "Chen's rotor (seed 002): tip-path-plane flapping dynamics and loads, nondimensional (time ψ = Ωt)".into(),
        source: "models/src/rotor_tpp.rs".into(),
        declaration_hash: fingerprint(&format!("{}{}", include_str!("rotor_tpp.rs"), include_str!("../../generator/src/rotor.rs"))),
        ctx: c,
        states: 6,
        groups: vec![
            Group {
                name: "q".into(),
                description: "Tip-path-plane flapping: coning, longitudinal and lateral tilt (hub-body)".into(),
                members: STATES.iter().map(|n| sig(n, "rad")).collect(),
            },
            Group {
                name: "u".into(),
                description: "Their rates per radian of azimuth".into(),
                members: SPEEDS.iter().map(|n| sig(n, "rad/rad")).collect(),
            },
            Group {
                name: "params".into(),
                description: "Rotor parameters (nondimensional)".into(),
                members: PARAMS.iter().map(|p| sig(p.0, "1")).collect(),
            },
            Group {
                name: "inputs".into(),
                description: "Operating condition, controls and hub motion (nondimensional)".into(),
                members: INPUTS.iter().map(|p| sig(p.0, if p.0.starts_with('m') || p.0 == "lambda" || p.0.ends_with("bar") { "1" } else { "rad" })).collect(),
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
