//! A free rigid body written directly against the symbolic engine (no
//! mechanics layer): Euler's equations ω̇ = I⁻¹(−ω × Iω) for the body rates
//! with a full inertia tensor, and uniform gravity on the inertial velocity
//! of the mass centre, v̇ = g·e_z (z down).

use kanegen::emit::{ArgSpec, KernelSpec, Shape};
use kanegen::model::{fingerprint, Group, Model, Signal};
use kanegen::{Context, Expr};

const PARAMS: [&str; 7] = ["Ixx", "Iyy", "Izz", "Ixy", "Iyz", "Izx", "g"];
const STATES: [&str; 6] = ["vx", "vy", "vz", "p", "q", "r"];

fn det3(c: &mut Context, m: &[[Expr; 3]; 3]) -> Expr {
    let mut terms = Vec::new();
    for (j, k, l, sign) in [
        (0, 1, 2, 1),
        (1, 2, 0, 1),
        (2, 0, 1, 1),
        (0, 2, 1, -1),
        (1, 0, 2, -1),
        (2, 1, 0, -1),
    ] {
        let p = c.mul_all([m[0][j], m[1][k], m[2][l]]);
        terms.push(if sign > 0 { p } else { c.neg(p) });
    }
    c.add_all(terms)
}

/// Derives the model.
pub fn build() -> Result<Model, kanegen::Error> {
    let mut c = Context::new();
    let p: Vec<Expr> = PARAMS.iter().map(|n| c.var(n)).collect();
    let x: Vec<Expr> = STATES.iter().map(|n| c.var(n)).collect();
    let (ixx, iyy, izz, ixy, iyz, izx, g) = (p[0], p[1], p[2], p[3], p[4], p[5], p[6]);
    // inertia tensor with products of inertia J_xy = -Ixy etc. (Ixy as the
    // product ∫xy dm, entering the tensor with a minus sign)
    let (nxy, nyz, nzx) = (c.neg(ixy), c.neg(iyz), c.neg(izx));
    let inertia = [[ixx, nxy, nzx], [nxy, iyy, nyz], [nzx, nyz, izz]];
    let w = [x[3], x[4], x[5]];
    let iw: Vec<Expr> = (0..3)
        .map(|i| {
            let t: Vec<Expr> = (0..3).map(|j| c.mul(inertia[i][j], w[j])).collect();
            c.add_all(t)
        })
        .collect();
    // torque: -ω × Iω
    let cross = |c: &mut Context, a: [Expr; 3], b: [Expr; 3], i: usize| {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        let t1 = c.mul(a[j], b[k]);
        let t2 = c.mul(a[k], b[j]);
        c.sub(t1, t2)
    };
    let torque: Vec<Expr> = (0..3)
        .map(|i| {
            let cr = cross(&mut c, w, [iw[0], iw[1], iw[2]], i);
            c.neg(cr)
        })
        .collect();
    // I⁻¹ by cofactors
    let det = det3(&mut c, &inertia);
    let inv_det = c.powi(det, -1);
    let mut wdot = Vec::new();
    for i in 0..3 {
        let mut acc = Vec::new();
        for (j, &tj) in torque.iter().enumerate() {
            // inverse[i][j] = cofactor[j][i] / det
            let (r0, r1) = ((j + 1) % 3, (j + 2) % 3);
            let (c0, c1) = ((i + 1) % 3, (i + 2) % 3);
            let a = c.mul(inertia[r0][c0], inertia[r1][c1]);
            let b = c.mul(inertia[r0][c1], inertia[r1][c0]);
            let cof = c.sub(a, b);
            acc.push(c.mul_all([cof, inv_det, tj]));
        }
        wdot.push(c.add_all(acc));
    }
    let zero = c.zero();
    let outputs = vec![zero, zero, g, wdot[0], wdot[1], wdot[2]];
    let param_syms = PARAMS.iter().map(|n| c.symbol(n)).collect();
    let state_syms = STATES.iter().map(|n| c.symbol(n)).collect();
    let kernel = KernelSpec {
        name: "rhs".into(),
        doc: "State derivative ẋ = [v̇; ω̇] for x = [vx, vy, vz, p, q, r].".into(),
        args: vec![
            ArgSpec {
                name: "x".into(),
                symbols: state_syms,
                scalar: false,
            },
            ArgSpec {
                name: "params".into(),
                symbols: param_syms,
                scalar: false,
            },
        ],
        shape: Shape::Vector(6),
        outputs,
        guards: vec![],
        form: Default::default(),
    };
    let sig = |n: &&str, u: &str| Signal {
        name: n.to_string(),
        unit: Some(u.to_string()),
        value: None,
    };
    Ok(Model {
        name: "euler_body".into(),
        title: "Torque-free rigid body (Euler's equations) with inertial-frame gravity".into(),
        source: "models/src/euler_body.rs".into(),
        declaration_hash: fingerprint(include_str!("euler_body.rs")),
        ctx: c,
        states: 6,
        groups: vec![
            Group {
                name: "x".into(),
                description: "State: inertial velocity of the mass centre, body rates".into(),
                members: STATES
                    .iter()
                    .map(|n| sig(n, if n.starts_with('v') { "m/s" } else { "rad/s" }))
                    .collect(),
            },
            Group {
                name: "params".into(),
                description: "Parameters: inertia about the mass centre (products ∫xy dm), gravity"
                    .into(),
                members: PARAMS
                    .iter()
                    .map(|n| sig(n, if *n == "g" { "m/s^2" } else { "kg m^2" }))
                    .collect(),
            },
        ],
        kernels: vec![kernel],
        composites: vec![],
        mechanics: None,
    })
}
