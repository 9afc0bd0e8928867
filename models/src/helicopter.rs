//! Seed 002: the nine-degree-of-freedom helicopter of Chen's Table 1 — the
//! rigid airframe (six DOF, by Kane's method: `kanegen::mechanics`) with the
//! main rotor's three second-order tip-path-plane DOF (`kanegen::rotor`,
//! exact in ε, hub-body system) and simple fuselage, tailplane, fin and
//! tail-rotor models for ΔX…ΔN (`docs/rotor-helicopters.md`).
//!
//! Body axes x forward, y right, z down at the centre of gravity; 3-2-1
//! Euler angles ψ, θ, φ; speeds u, v, w, p, q, r in body axes. The shaft
//! leans forward by i_s; the hub is at (x_h, y_h, z_h). Flapping a0, a1,
//! b1 in the hub-body system (a1 > 0: disc tilted back, b1 > 0: to the
//! right); ȧ in rad/s. Controls: collective θ0, lateral cyclic A1s,
//! longitudinal cyclic B1s (θ = θ0 − A1s cos ψ′ − B1s sin ψ′ + xθ_t − K1β,
//! ψ′ from the tail, anticlockwise seen from above), tail-rotor collective.
//!
//! The accelerations are coupled (the thrust carries −N M_β ä0 and the hub
//! moments eM_β ä1, eM_β b̈1; the flapping is forced by ṗ, q̇ and the hub's
//! normal acceleration), so the nine speeds' equations are M u̇ = f with a
//! constant, non-symmetric M (the airframe's Kane mass matrix and the
//! rotor's inertial couplings), solved by Gaussian elimination. Uniform
//! inflow from momentum theory, λ = μ_z − C_T/(2√(μ² + μ_y² + λ²)), solved
//! in the kernels by eight Newton steps from the hover value.

// row/column loops over the 9×9 system read best with indices
#![allow(clippy::needless_range_loop)]

use kanegen::emit::{ArgSpec, CompositeSpec, KernelSpec, Shape};
use kanegen::mechanics::{gauss_solve, Axis, Load, System, Vector};
use kanegen::model::{fingerprint, Group, Model, Signal};
use kanegen::rotor::{self, cross, dot, names, vadd as add, vscale as scale, Options};
use kanegen::{Context, Expr, Symbol};
use kanegen_rotor_data::PARAMETERS;
use std::collections::HashMap;

/// The controls: name, unit, description.
pub const INPUTS: [(&str, &str, &str); 4] = [
    ("theta0", "rad", "main-rotor collective pitch"),
    ("A1s", "rad", "lateral cyclic (hub-body)"),
    ("B1s", "rad", "longitudinal cyclic (hub-body)"),
    ("theta_tr", "rad", "tail-rotor collective pitch"),
];

/// The outputs: name, unit, description.
#[rustfmt::skip]
pub const OUTPUTS: [(&str, &str, &str); 19] = [
    ("thrust", "N", "main-rotor thrust T (up the shaft)"),
    ("h_force", "N", "main-rotor H force (aft in the hub plane)"),
    ("y_force", "N", "main-rotor Y force (right in the hub plane)"),
    ("pitch_moment", "N m", "main-rotor hub pitching moment M_H"),
    ("roll_moment", "N m", "main-rotor hub rolling moment L_H"),
    ("torque", "N m", "main-rotor torque Q"),
    ("lambda", "1", "inflow ratio (w_hub − v_i)/(ΩR)"),
    ("inflow_residual", "1", "momentum-theory residual of λ after the Newton steps"),
    ("mu", "1", "advance ratio toward the tail, u_hub/(ΩR)"),
    ("mu_y", "1", "advance ratio toward ψ′ = 90°, −v_hub/(ΩR)"),
    ("ct", "1", "thrust coefficient T/(ρπR²(ΩR)²)"),
    ("tail_thrust", "N", "tail-rotor thrust (to the right)"),
    ("power", "W", "main-rotor shaft power QΩ"),
    ("rotor_X", "N", "main-rotor force on the airframe, body x (the paper's X_F)"),
    ("rotor_Y", "N", "main-rotor force, body y (Y_F)"),
    ("rotor_Z", "N", "main-rotor force, body z (Z_F)"),
    ("rotor_L", "N m", "main-rotor moment about the centre of gravity, body x (L_F)"),
    ("rotor_M", "N m", "main-rotor moment, body y (M_F)"),
    ("rotor_N", "N m", "main-rotor moment, body z (N_F)"),
];

const Q: [&str; 9] = ["x", "y", "z", "phi", "theta", "psi", "a0", "a1", "b1"];
const U: [&str; 9] = ["u", "v", "w", "p", "q", "r", "a0_dot", "a1_dot", "b1_dot"];
const NEWTON_STEPS: usize = 8;

/// Uniform momentum inflow: λ solving λ = μ_z − C_T(λ)/(2√(μ² + λ²)) for
/// C_T(λ) = c0 + c1 λ, by `NEWTON_STEPS` Newton steps from the hover
/// value; returns (λ, the residual of the last iterate).
fn inflow(c: &mut Context, c0: Expr, c1: Expr, mu2: Expr, mu_z: Expr) -> (Expr, Expr) {
    let (one, two, half) = (c.one(), c.int(2), c.rat(1, 2));
    let tiny = c.float(1e-10);
    let ct_z = {
        let t = c.mul(c1, mu_z);
        c.add(c0, t)
    };
    // λ0 = μ_z − √(|C_T(μ_z)|/2)
    let v0 = {
        let sq = c.powi(ct_z, 2);
        let s = c.add(sq, tiny);
        let a = c.sqrt(s);
        let h = c.mul(half, a);
        c.sqrt(h)
    };
    let mut lam = c.sub(mu_z, v0);
    let residual = |c: &mut Context, lam: Expr| -> (Expr, Expr, Expr) {
        let l2 = c.powi(lam, 2);
        let s2 = c.add(mu2, l2);
        let s = c.sqrt(s2);
        let ct = {
            let t = c.mul(c1, lam);
            c.add(c0, t)
        };
        let inv2s = {
            let t = c.mul(two, s);
            c.powi(t, -1)
        };
        let g = {
            let a = c.sub(lam, mu_z);
            let b = c.mul(ct, inv2s);
            c.add(a, b)
        };
        (g, s, ct)
    };
    for _ in 0..NEWTON_STEPS {
        let (g, s, ct) = residual(c, lam);
        // g′ = 1 + c1/(2s) − C_T λ/(2s³)
        let dg = {
            let a = {
                let t = c.mul(two, s);
                c.div(c1, t)
            };
            let b = {
                let s3 = c.powi(s, 3);
                let t = c.mul(two, s3);
                let n = c.mul(ct, lam);
                c.div(n, t)
            };
            let nb = c.neg(b);
            c.add_all([one, a, nb])
        };
        let step = c.div(g, dg);
        lam = c.sub(lam, step);
    }
    let (g, _, _) = residual(c, lam);
    (lam, g)
}

/// Derives the model.
pub fn build() -> Result<Model, kanegen::Error> {
    let err = |message: String| kanegen::Error::Model {
        model: "helicopter".into(),
        message,
    };
    // ----- the airframe by Kane's method ----------------------------------
    let mut s = System::new("N", "O");
    s.set_jacobians(false);
    let q6: Vec<Expr> = Q[..6].iter().map(|n| s.coordinate(n)).collect();
    let u6: Vec<Expr> = U[..6].iter().map(|n| s.speed(n)).collect();
    let p_names: Vec<&str> = PARAMETERS.iter().map(|p| p.0).collect();
    let pv: HashMap<&str, Expr> = p_names.iter().map(|&n| (n, s.ctx.var(n))).collect();
    let nf = s.inertial();
    let (phi, theta, psi) = (q6[3], q6[4], q6[5]);
    let (u, v, w, p, q, r) = (u6[0], u6[1], u6[2], u6[3], u6[4], u6[5]);
    let b = s.frame_sequence(
        "B",
        nf,
        &[Axis::Z, Axis::Y, Axis::X],
        &[psi, theta, phi],
        Some([p, q, r]),
    );
    let vg = Vector::new(b, [u, v, w]);
    let g_pt = s.point_with_velocity("G", vg.clone());
    let zero = s.ctx.zero();
    let nixz = s.ctx.neg(pv["Ixz"]);
    s.body(
        "airframe",
        pv["m"],
        g_pt,
        b,
        [
            [pv["Ixx"], zero, nixz],
            [zero, pv["Iyy"], zero],
            [nixz, zero, pv["Izz"]],
        ],
        b,
    );
    let grav = Vector::new(nf, [zero, zero, pv["g"]]);
    s.gravity(grav);
    let loads_b: Vec<Expr> = ["X", "Y", "Z", "L", "M", "N"]
        .iter()
        .map(|n| s.ctx.var(n))
        .collect();
    let fvec = Vector::new(b, [loads_b[0], loads_b[1], loads_b[2]]);
    s.load(Load::Force(g_pt, fvec));
    let tvec = Vector::new(b, [loads_b[3], loads_b[4], loads_b[5]]);
    s.load(Load::Torque(b, tvec));
    let vn = s.vectors().express(&vg, nf);
    for (&qi, &e) in q6.iter().zip(&vn) {
        s.set_qdot(qi, e);
    }
    {
        let c = &mut s.ctx;
        let (sp, cp) = (c.sin(phi), c.cos(phi));
        let (tt, ct) = (c.tan(theta), c.cos(theta));
        let qs = c.mul(q, sp);
        let rc = c.mul(r, cp);
        let qr = c.add(qs, rc);
        let t1 = c.mul(qr, tt);
        let phid = c.add(p, t1);
        let qc = c.mul(q, cp);
        let rs = c.mul(r, sp);
        let thetad = c.sub(qc, rs);
        let psid = c.div(qr, ct);
        s.set_qdot(phi, phid);
        s.set_qdot(theta, thetad);
        s.set_qdot(psi, psid);
    }
    let eqs = s.kane().map_err(|source| kanegen::Error::Kane {
        model: "helicopter".into(),
        source,
    })?;
    let c = &mut s.ctx;
    let udot6: Vec<Expr> = eqs.udot.iter().map(|&x| c.sym(x)).collect();

    // ----- flapping states and accelerations ------------------------------
    let qa: Vec<Expr> = Q[6..].iter().map(|n| c.var(n)).collect();
    let ua: Vec<Expr> = U[6..].iter().map(|n| c.var(n)).collect();
    let adot: Vec<Expr> = ["a0_dot_dot", "a1_dot_dot", "b1_dot_dot"]
        .iter()
        .map(|n| c.var(n))
        .collect();
    let mut acc: Vec<Expr> = udot6.clone();
    acc.extend(&adot);

    // ----- hub kinematics -------------------------------------------------
    let par = |n: &str| pv[n];
    let (om, rr) = (par("Omega"), par("R"));
    let omr = c.mul(om, rr);
    let inv_omr = c.powi(omr, -1);
    let inv_om = c.powi(om, -1);
    let inv_om2 = c.powi(om, -2);
    let (si, ci) = (c.sin(par("i_s")), c.cos(par("i_s")));
    let nsi = c.neg(si);
    let xh = [ci, zero, si]; // forward in the hub plane
    let one = c.one();
    let yh = [zero, one, zero];
    let zh = [nsi, zero, ci]; // down the shaft
    let rh = [par("x_h"), par("y_h"), par("z_h")];
    let vb = [u, v, w];
    let wb = [p, q, r];
    let wdot = [udot6[3], udot6[4], udot6[5]];
    let v_hub = {
        let wr = cross(c, wb, rh);
        add(c, vb, wr)
    };
    let (u_h, v_h, w_h) = (dot(c, v_hub, xh), dot(c, v_hub, yh), dot(c, v_hub, zh));
    let mu = c.mul(u_h, inv_omr);
    let mu_y = {
        let t = c.mul(v_h, inv_omr);
        c.neg(t)
    };
    let mu_z = c.mul(w_h, inv_omr);
    let pbar = {
        let t = dot(c, wb, xh);
        c.mul(t, inv_om)
    };
    let qbar = c.mul(q, inv_om);
    let pdbar = {
        let t = dot(c, wdot, xh);
        c.mul(t, inv_om2)
    };
    let qdbar = c.mul(udot6[4], inv_om2);
    // hub acceleration less gravity along the shaft (down), per Ω²R
    let nz = {
        let vdot = [udot6[0], udot6[1], udot6[2]];
        let wv = cross(c, wb, vb);
        let a1 = add(c, vdot, wv);
        let wr = cross(c, wdot, rh);
        let a2 = add(c, a1, wr);
        let wrh = cross(c, wb, rh);
        let wwr = cross(c, wb, wrh);
        let a_hub = add(c, a2, wwr);
        let (sth, cth, sph, cph) = (c.sin(theta), c.cos(theta), c.sin(phi), c.cos(phi));
        let g = par("g");
        let gb = [
            {
                let t = c.mul(g, sth);
                c.neg(t)
            },
            c.mul_all([g, sph, cth]),
            c.mul_all([g, cph, cth]),
        ];
        let m1 = c.int(-1);
        let ng = scale(c, gb, m1);
        let rel = add(c, a_hub, ng);
        let along = dot(c, rel, zh);
        let inv = c.powi(rr, -1);
        c.mul_all([along, inv_om2, inv])
    };

    // ----- the rotor: derivation moved into this context ------------------
    let d = rotor::derive(Options::EXACT);
    let i_beta = par("I_beta");
    let gamma = {
        let r4 = c.powi(rr, 4);
        let ib = c.powi(i_beta, -1);
        c.mul_all([par("rho"), par("a"), par("chord"), r4, ib])
    };
    let ib_om2 = {
        let o2 = c.powi(om, 2);
        c.mul(i_beta, o2)
    };
    let kbeta = c.div(par("K_beta"), ib_om2);
    let mbeta = {
        let t = c.mul(rr, par("M_beta"));
        c.div(t, i_beta)
    };
    let mblade = {
        let r2 = c.powi(rr, 2);
        let t = c.mul(r2, par("m_blade"));
        c.div(t, i_beta)
    };
    let delta_a = c.div(par("delta"), par("a"));
    // the inflow ratio λ: an unknown symbol until the momentum equation is
    // solved for it below
    let lam_sym = c.symbol("__lambda");
    let lam_unknown = c.sym(lam_sym);
    let mut rename: HashMap<&str, Expr> = HashMap::from([
        (names::GAMMA, gamma),
        (names::EPSILON, par("epsilon")),
        (names::KBETA, kbeta),
        (names::K1, par("K1")),
        (names::MBETA, mbeta),
        (names::MBLADE, mblade),
        (names::DELTA, delta_a),
        (names::MU, mu),
        (names::MU_Y, mu_y),
        (names::LAMBDA, lam_unknown),
        (names::THETA0, c.var("theta0")),
        (names::THETA_T, par("theta_t")),
        (names::A1C, c.var("A1s")),
        (names::B1C, c.var("B1s")),
        (names::P, pbar),
        (names::Q, qbar),
        (names::PDOT, pdbar),
        (names::QDOT, qdbar),
        (names::NZ, nz),
    ]);
    for k in 0..3 {
        rename.insert(names::TPP[k][0], qa[k]);
        let ad = c.mul(ua[k], inv_om);
        rename.insert(names::TPP[k][1], ad);
        let add_ = c.mul(adot[k], inv_om2);
        rename.insert(names::TPP[k][2], add_);
    }
    let mut map = |_: &mut Context, name: &str| -> Expr {
        *rename
            .get(name)
            .unwrap_or_else(|| panic!("rotor symbol `{name}` unmapped"))
    };
    let mut roots = d.tpp.residual.to_vec();
    roots.extend(d.loads.values);
    let moved = rotor::transplant(&d.ctx, &roots, c, &mut map);
    let (tpp_res, loads_nd) = moved.split_at(3);

    // inflow from the aerodynamic thrust (ä0 = 0), C_T = T̄ σa/γ
    let nb = par("Nb");
    let pi = c.pi();
    let sigma = {
        let t = c.mul(nb, par("chord"));
        let den = c.mul(pi, rr);
        c.div(t, den)
    };
    let ct_of_tbar = {
        let t = c.mul(sigma, par("a"));
        c.div(t, gamma)
    };
    let no_acc: HashMap<Symbol, Expr> = acc
        .iter()
        .map(|&e| match c.node(e) {
            kanegen::Node::Sym(sy) => (*sy, zero),
            _ => unreachable!(),
        })
        .collect();
    let thrust_aero = c.subst(loads_nd[0], &no_acc);
    let ct_lam = c.mul(thrust_aero, ct_of_tbar);
    let c1 = c.diff(ct_lam, lam_sym);
    let c0 = c.subst(ct_lam, &HashMap::from([(lam_sym, zero)]));
    let mu2 = {
        let a = c.powi(mu, 2);
        let b2 = c.powi(mu_y, 2);
        c.add(a, b2)
    };
    let (lambda, lam_residual) = inflow(c, c0, c1, mu2, mu_z);
    let set_lambda = HashMap::from([(lam_sym, lambda)]);
    let tpp_res = c.subst_many(tpp_res, &set_lambda);
    let loads_nd = c.subst_many(loads_nd, &set_lambda);

    // dimensional rotor loads, the rotor's force and moment on the airframe
    let force_scale = {
        let t = c.mul(nb, ib_om2);
        c.div(t, rr)
    };
    let moment_scale = c.mul(nb, ib_om2);
    let dim: Vec<Expr> = loads_nd
        .iter()
        .enumerate()
        .map(|(i, &e)| c.mul(e, if i < 3 { force_scale } else { moment_scale }))
        .collect();
    let (t_f, h_f, y_f, mh, lh, qf) = (dim[0], dim[1], dim[2], dim[3], dim[4], dim[5]);
    let f_rotor = {
        let nt = c.neg(t_f);
        let nh = c.neg(h_f);
        let a = scale(c, zh, nt);
        let bb = scale(c, xh, nh);
        let cc = scale(c, yh, y_f);
        let ab = add(c, a, bb);
        add(c, ab, cc)
    };
    let m_rotor = {
        let a = scale(c, xh, lh);
        let bb = scale(c, yh, mh);
        let cc = scale(c, zh, qf);
        let ab = add(c, a, bb);
        let hub = add(c, ab, cc);
        let arm = cross(c, rh, f_rotor);
        add(c, hub, arm)
    };

    // ----- ΔX…ΔN: fuselage, tailplane, fin, tail rotor --------------------
    let half_rho = {
        let h = c.rat(1, 2);
        c.mul(h, par("rho"))
    };
    let soft = c.float(0.01); // (0.1 m/s)² inside |V|: smooth at hover
    let speed_of = |c: &mut Context, a: Expr, b2: Expr| -> Expr {
        let a2 = c.powi(a, 2);
        let bq = c.powi(b2, 2);
        let s2 = c.add_all([a2, bq, soft]);
        c.sqrt(s2)
    };
    let vmag = {
        let (u2, v2, w2) = (c.powi(u, 2), c.powi(v, 2), c.powi(w, 2));
        let s2 = c.add_all([u2, v2, w2, soft]);
        c.sqrt(s2)
    };
    let f_fus = {
        let k = c.mul(half_rho, vmag);
        let fx = c.mul_all([k, par("S_x"), u]);
        let fy = c.mul_all([k, par("S_y"), v]);
        let fz = c.mul_all([k, par("S_z"), w]);
        [c.neg(fx), c.neg(fy), c.neg(fz)]
    };
    // tailplane at (x_ht, 0, 0): lift −z, Z = −½ρS a (w_t + α_ht u_t)|u_t|
    let (f_ht, m_ht) = {
        let rt = [par("x_ht"), zero, zero];
        let wr = cross(c, wb, rt);
        let vt = add(c, vb, wr);
        let sp = speed_of(c, vt[0], zero);
        let au = c.mul(par("alpha_ht"), vt[0]);
        let alpha_w = c.add(vt[2], au);
        let z = {
            let t = c.mul_all([half_rho, par("S_ht"), par("a_ht"), sp, alpha_w]);
            c.neg(t)
        };
        let f = [zero, zero, z];
        (f, cross(c, rt, f))
    };
    let (f_vf, m_vf) = {
        let rt = [par("x_vf"), zero, par("z_vf")];
        let wr = cross(c, wb, rt);
        let vt = add(c, vb, wr);
        let sp = speed_of(c, vt[0], zero);
        let yv = {
            let t = c.mul_all([half_rho, par("S_vf"), par("a_vf"), sp, vt[1]]);
            c.neg(t)
        };
        let f = [zero, yv, zero];
        (f, cross(c, rt, f))
    };
    // tail rotor at (x_t, 0, z_t), thrust to the right: C_T = (aσ/2)(θ(1/3 + μ²/2) + λ/2)
    let (f_tr, m_tr, t_tr) = {
        let rt = [par("x_t"), zero, par("z_t")];
        let wr = cross(c, wb, rt);
        let vt = add(c, vb, wr);
        let omr_t = c.mul(par("Omega_t"), par("R_t"));
        let inv = c.powi(omr_t, -1);
        let mux = c.mul(vt[0], inv);
        let muz_ = c.mul(vt[2], inv);
        let mu2t = {
            let a = c.powi(mux, 2);
            let bq = c.powi(muz_, 2);
            c.add(a, bq)
        };
        let mu_axial = {
            let t = c.mul(vt[1], inv);
            c.neg(t)
        };
        let k = {
            let h = c.rat(1, 2);
            c.mul_all([h, par("a_t"), par("sigma_t")])
        };
        let c0t = {
            let third = c.rat(1, 3);
            let hm = {
                let h = c.rat(1, 2);
                c.mul(h, mu2t)
            };
            let f = c.add(third, hm);
            let th = c.var("theta_tr");
            c.mul_all([k, th, f])
        };
        let c1t = {
            let h = c.rat(1, 2);
            c.mul(k, h)
        };
        let (lam_t, _) = inflow(c, c0t, c1t, mu2t, mu_axial);
        let ct_t = {
            let t = c.mul(c1t, lam_t);
            c.add(c0t, t)
        };
        let area = {
            let r2 = c.powi(par("R_t"), 2);
            c.mul(pi, r2)
        };
        let o2 = c.powi(omr_t, 2);
        let thrust = c.mul_all([par("rho"), area, o2, ct_t]);
        let f = [zero, thrust, zero];
        (f, cross(c, rt, f), thrust)
    };
    let mut body_force = f_rotor;
    let mut body_moment = m_rotor;
    for (f, m) in [(f_ht, m_ht), (f_vf, m_vf), (f_tr, m_tr)] {
        body_force = add(c, body_force, f);
        body_moment = add(c, body_moment, m);
    }
    body_force = add(c, body_force, f_fus);
    let mut xload: HashMap<Symbol, Expr> = HashMap::new();
    for (i, n) in ["X", "Y", "Z", "L", "M", "N"].iter().enumerate() {
        let sy = c.symbol(n);
        xload.insert(
            sy,
            if i < 3 {
                body_force[i]
            } else {
                body_moment[i - 3]
            },
        );
    }

    // ----- the nine speeds' equations, linear in the accelerations ---------
    let mut residuals = Vec::new();
    for i in 0..6 {
        let mut terms = Vec::new();
        for j in 0..6 {
            terms.push(c.mul(eqs.mass_matrix[i][j], udot6[j]));
        }
        let f = c.subst(eqs.forcing[i], &xload);
        terms.push(c.neg(f));
        residuals.push(c.add_all(terms));
    }
    let o2 = c.powi(om, 2);
    for (k, &rk) in tpp_res.iter().enumerate() {
        let row = c.mul(o2, rk);
        if k == 0 {
            // teetering: the coning is held, ä0 = 0
            let tau = par("teeter");
            let keep = c.sub(one, tau);
            let a = c.mul(keep, row);
            let b2 = c.mul(tau, adot[0]);
            residuals.push(c.add(a, b2));
        } else {
            residuals.push(row);
        }
    }
    let acc_syms: Vec<Symbol> = acc
        .iter()
        .map(|&e| match c.node(e) {
            kanegen::Node::Sym(sy) => *sy,
            _ => unreachable!(),
        })
        .collect();
    let mut m = vec![vec![zero; 9]; 9];
    let mut forcing = Vec::new();
    for i in 0..9 {
        for j in 0..9 {
            m[i][j] = c.diff(residuals[i], acc_syms[j]);
        }
        let r0 = c.subst(residuals[i], &no_acc);
        forcing.push(c.neg(r0));
    }
    // M is constant: it must not depend on the state or the controls
    let state_syms: Vec<Symbol> = Q.iter().chain(U.iter()).map(|n| c.symbol(n)).collect();
    let input_syms: Vec<Symbol> = INPUTS.iter().map(|i| c.symbol(i.0)).collect();
    let m_flat: Vec<Expr> = m.iter().flatten().copied().collect();
    let free = c.free_symbols(&m_flat);
    if let Some(sy) = free
        .iter()
        .find(|s| state_syms.contains(s) || input_syms.contains(s))
    {
        return Err(err(format!(
            "the mass matrix depends on `{}`",
            c.symbol_name(*sy)
        )));
    }
    // columns: f, then ∂f/∂x for the 18 states and 4 inputs
    let mut columns: Vec<Vec<Expr>> = vec![forcing.clone()];
    for &x in state_syms.iter().chain(&input_syms) {
        columns.push(forcing.iter().map(|&f| c.diff(f, x)).collect());
    }
    let rhs: Vec<Vec<Expr>> = (0..9)
        .map(|i| columns.iter().map(|col| col[i]).collect())
        .collect();
    let (sol, pivots) =
        gauss_solve(c, &m, &rhs).ok_or_else(|| err("singular mass matrix".into()))?;
    let udot: Vec<Expr> = sol.iter().map(|row| row[0]).collect();
    let guards: Vec<Expr> = pivots.iter().map(|&p| c.abs(p)).collect();

    let mut qdot: Vec<Expr> = eqs.qdot.clone();
    qdot.extend(&ua);
    let all_states: Vec<Expr> = Q.iter().chain(U.iter()).map(|n| c.var(n)).collect();
    let _ = &all_states;
    let mut jac_state = Vec::with_capacity(18 * 18);
    for &e in &qdot {
        for &x in &state_syms {
            jac_state.push(c.diff(e, x));
        }
    }
    for row in &sol {
        for k in 0..18 {
            jac_state.push(row[1 + k]);
        }
    }
    let mut jac_inputs = Vec::with_capacity(18 * 4);
    for &e in &qdot {
        for &x in &input_syms {
            jac_inputs.push(c.diff(e, x));
        }
    }
    for row in &sol {
        for k in 0..4 {
            jac_inputs.push(row[19 + k]);
        }
    }
    // outputs at the solved accelerations
    let at_acc: HashMap<Symbol, Expr> =
        acc_syms.iter().copied().zip(udot.iter().copied()).collect();
    let rr2 = c.powi(rr, 2);
    let omr2 = c.powi(omr, 2);
    let ct_out = {
        let den = c.mul_all([par("rho"), pi, rr2, omr2]);
        c.div(t_f, den)
    };
    let power = c.mul(qf, om);
    let mut raw_outputs = vec![
        t_f,
        h_f,
        y_f,
        mh,
        lh,
        qf,
        lambda,
        lam_residual,
        mu,
        mu_y,
        ct_out,
        t_tr,
        power,
    ];
    raw_outputs.extend(f_rotor);
    raw_outputs.extend(m_rotor);
    let outputs = c.subst_many(&raw_outputs, &at_acc);

    // ----- kernels and manifest -------------------------------------------
    let syms =
        |c: &mut Context, ns: &[&str]| -> Vec<Symbol> { ns.iter().map(|n| c.symbol(n)).collect() };
    let arg = |name: &str, symbols: Vec<Symbol>| ArgSpec {
        name: name.into(),
        symbols,
        scalar: false,
    };
    let inames: Vec<&str> = INPUTS.iter().map(|i| i.0).collect();
    let args = vec![
        arg("q", syms(c, &Q)),
        arg("u", syms(c, &U)),
        arg("params", syms(c, &p_names)),
        arg("inputs", syms(c, &inames)),
    ];
    let kernel =
        |name: &str, doc: &str, shape: Shape, outputs: Vec<Expr>, guards: Vec<Expr>| KernelSpec {
            name: name.into(),
            doc: doc.into(),
            args: args.clone(),
            shape,
            outputs,
            guards,
            form: Default::default(),
        };
    let guard_doc = "`Err` if a pivot of the elimination of M vanishes.";
    let solve = kanegen::mechanics::solve::gauss_kernel(c, &m)
        .ok_or_else(|| err("singular mass matrix".into()))?;
    let kernels = vec![
        kernel("mass_matrix", "M of M u̇ = f (row-major, constant, not symmetric: the airframe's Kane mass matrix and the rotor's inertial couplings).", Shape::Matrix(9, 9), m_flat, vec![]),
        kernel("forcing", "f of M u̇ = f.", Shape::Vector(9), forcing, vec![]),
        kernel("qdot", "Kinematics: position rates in N, 3-2-1 Euler-angle rates, flapping rates.", Shape::Vector(9), qdot, vec![]),
        kernel("udot", &format!("u̇ = M⁻¹ f by Gaussian elimination. {guard_doc}"), Shape::Vector(9), udot, guards.clone()),
        solve,
        kernel("outputs", &format!("Rotor loads (hub-body), inflow, advance ratios, C_T, tail-rotor thrust, power, at u̇ from `udot`. {guard_doc}"), Shape::Vector(OUTPUTS.len()), outputs, guards.clone()),
        kernel("jacobian_state", &format!("∂[q̇; u̇]/∂[q; u] (row-major), = [∂q̇/∂x; M⁻¹ ∂f/∂x] (M is constant). {guard_doc}"), Shape::Matrix(18, 18), jac_state, guards.clone()),
        kernel("jacobian_inputs", &format!("∂[q̇; u̇]/∂inputs (row-major). {guard_doc}"), Shape::Matrix(18, 4), jac_inputs, guards),
    ];
    let sig = |name: &str, unit: &str| Signal {
        name: name.into(),
        unit: Some(unit.into()),
        value: None,
    };
    let q_units = ["m", "m", "m", "rad", "rad", "rad", "rad", "rad", "rad"];
    let u_units = [
        "m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s", "rad/s", "rad/s", "rad/s",
    ];
    let hash_text = format!(
        "{}{}{}",
        include_str!("helicopter.rs"),
        include_str!("../../generator/src/rotor.rs"),
        include_str!("../../rotor-data/src/lib.rs")
    );
    Ok(Model {
        name: "helicopter".into(),
        title: "Chen's nine-degree-of-freedom helicopter (seed 002, Table 1): rigid body by Kane's method and tip-path-plane rotor".into(),
        source: "models/src/helicopter.rs".into(),
        declaration_hash: fingerprint(&hash_text),
        ctx: s.ctx,
        states: 18,
        groups: vec![
            Group {
                name: "q".into(),
                description: "Position (N: north, east, down), 3-2-1 Euler angles, tip-path-plane flapping (hub-body)".into(),
                members: Q.iter().zip(q_units).map(|(n, un)| sig(n, un)).collect(),
            },
            Group {
                name: "u".into(),
                description: "Body-axis velocity and rates, flapping rates".into(),
                members: U.iter().zip(u_units).map(|(n, un)| sig(n, un)).collect(),
            },
            Group {
                name: "params".into(),
                description: "Helicopter parameters (kanegen_rotor_data)".into(),
                members: PARAMETERS.iter().map(|p| sig(p.0, p.1)).collect(),
            },
            Group {
                name: "inputs".into(),
                description: "Controls".into(),
                members: INPUTS.iter().map(|i| sig(i.0, i.1)).collect(),
            },
            Group {
                name: "outputs".into(),
                description: "Outputs of `outputs`".into(),
                members: OUTPUTS.iter().map(|o| sig(o.0, o.1)).collect(),
            },
        ],
        kernels,
        composites: vec![CompositeSpec {
            name: "rhs".into(),
            doc: "State derivative [q̇; u̇] (calls `qdot` and `udot`); `Err` as `udot`.".into(),
            parts: vec!["qdot".into(), "udot".into()],
        }],
        mechanics: None,
    })
}
