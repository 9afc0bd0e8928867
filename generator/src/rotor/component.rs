//! A rotor alone as a model (the declaration language's `rotor` item
//! without a hub): the exact derivation moved into the model's context
//! under the declaration's names, its tip-path-plane equations as the
//! dynamics, and the loads, matrices and control phasing as kernels
//! ([`component`]).

use super::{control_phasing, derive, names, Derivation, Options};
use crate::expr::{Context, Expr, Symbol};
use crate::series::transplant;
use std::collections::HashMap;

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
/// ([`derive`](fn@derive) with [`Options::EXACT`]) moved into the model's context under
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
        declaration_hash: fingerprint(&format!("{}{}", n.declaration, super::SOURCE)),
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
