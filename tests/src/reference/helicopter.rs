//! A hand-assembled nine-degree-of-freedom helicopter (seed 002, Table 1)
//! for checking the generated `helicopter` model: Newton–Euler rigid-body
//! equations in body axes and the main rotor from the paper's own
//! equations in their corrected readings ([`super::chen_rotor`]): loads (2),
//! (7), (8), (11), (12), (14) in the wind-hub system, rotated by (5), (6),
//! (9), (10) and moved to the centre of gravity by (15); the flapping rows
//! by a numerical harmonic balance (quadrature over ψ) of (A2). Nothing
//! here comes from the generator; the paper's equations are cut after ε²,
//! so the comparison is exact for ε = 0 rotors (Lynx, teetering).
//!
//! The fuselage, tailplane, fin and tail rotor follow the simple models of
//! `docs/rotor-helicopters.md`, written out again here. The residuals take
//! the accelerations as arguments: a state's accelerations from the model
//! must make them vanish.

use super::algebra::{add, cross, dot, scale};
use super::chen_rotor::{self as paper, Args, Reading};

/// Parameter values by name (the `helicopter` model's parameters).
pub trait Params {
    /// The value of a parameter.
    fn get(&self, name: &str) -> f64;
}

/// Uniform momentum inflow λ = μ_z − C_T(λ)/(2√(μ² + λ²)), C_T(λ) =
/// c0 + c1 λ, by bisection to full precision: g(λ) = λ − μ_z + C_T/(2√…)
/// is increasing away from axial descent, so the root lies below μ_z when
/// the thrust at λ = μ_z is positive, above it otherwise.
pub fn inflow(c0: f64, c1: f64, mu2: f64, mu_z: f64) -> f64 {
    let g = |l: f64| l - mu_z + (c0 + c1 * l) / (2.0 * (mu2 + l * l).sqrt());
    let dir = if g(mu_z) > 0.0 { -1.0 } else { 1.0 };
    let (mut a, mut b) = (mu_z, mu_z + dir * 0.01);
    while g(b) * g(a) > 0.0 {
        a = b;
        b += dir * 0.05;
    }
    let (mut lo, mut hi) = if a < b { (a, b) } else { (b, a) };
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if (g(mid) > 0.0) == (g(hi) > 0.0) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The residuals [airframe force (3), moment (3), flapping rows (3)] at a
/// state q, u, controls (θ0, A1s, B1s, θ_tr) and accelerations
/// `acc` = (u̇, v̇, ẇ, ṗ, q̇, ṙ, ä0, ä1, b̈1) — the flapping rows Ω² times
/// the paper-normalised projections (the model's rows) — and the main
/// rotor's hub-body loads [T, H, Y, L_HF, M_HF, Q, λ, μ] (N, N m).
pub fn evaluate(
    h: &dyn Params,
    q: &[f64; 9],
    u: &[f64; 9],
    controls: &[f64; 4],
    acc: &[f64; 9],
) -> ([f64; 9], [f64; 8]) {
    let v = |n: &str| h.get(n);
    let (phi, theta) = (q[3], q[4]);
    let vb = [u[0], u[1], u[2]];
    let wb = [u[3], u[4], u[5]];
    let vdot = [acc[0], acc[1], acc[2]];
    let wdot = [acc[3], acc[4], acc[5]];
    let (om, r) = (v("Omega"), v("R"));
    let omr = om * r;
    // hub-body axes: forward in the hub plane, right, down the shaft
    let (si, ci) = v("i_s").sin_cos();
    let xh = [ci, 0.0, si];
    let yh = [0.0, 1.0, 0.0];
    let zh = [-si, 0.0, ci];
    let rh = [v("x_h"), v("y_h"), v("z_h")];
    let v_hub = add(vb, cross(wb, rh));
    let (uh, vh, wh) = (dot(v_hub, xh), dot(v_hub, yh), dot(v_hub, zh));
    let p_h = dot(wb, xh);
    let pd_h = dot(wdot, xh);
    // the paper's wind-hub system: rotor sideslip β_w, μ along the wind
    let beta_w = vh.atan2(uh);
    let (sb, cb) = beta_w.sin_cos();
    let mu = uh.hypot(vh) / omr;
    let mu_z = wh / omr;
    // hub-body cyclic and flapping into the wind-hub system
    let to_wind = |x: f64, y: f64| (x * cb - y * sb, x * sb + y * cb);
    let (a1c, b1c) = to_wind(controls[1], controls[2]);
    let a_w = {
        let (x, y) = to_wind(q[7], q[8]);
        [q[6], x, y]
    };
    let ad_w = {
        let (x, y) = to_wind(u[7] / om, u[8] / om);
        [u[6] / om, x, y]
    };
    let add_w = {
        let (x, y) = to_wind(acc[7] / (om * om), acc[8] / (om * om));
        [acc[6] / (om * om), x, y]
    };
    // hub normal acceleration less gravity, along the shaft (down)
    let g = v("g");
    let gb = [
        -g * theta.sin(),
        g * phi.sin() * theta.cos(),
        g * phi.cos() * theta.cos(),
    ];
    let a_hub = add(
        add(add(vdot, cross(wb, vb)), cross(wdot, rh)),
        cross(wb, cross(wb, rh)),
    );
    let n_along = dot(add(a_hub, scale(gb, -1.0)), zh);
    let i_beta = v("I_beta");
    let eps = v("epsilon");
    let gamma = v("rho") * v("a") * v("chord") * r.powi(4) / i_beta;
    let nb = v("Nb");
    let mut args = Args {
        gamma,
        eps,
        kbeta: v("K_beta") / (i_beta * om * om),
        k1: v("K1"),
        em: v("epsilon") * r * v("M_beta") / i_beta,
        e2m: eps * eps * r * r * v("m_blade") / i_beta,
        delta_a: v("delta") / v("a"),
        mu,
        lambda: 0.0,
        theta0: controls[0],
        theta_t: v("theta_t"),
        a1c,
        b1c,
        p: p_h / om,
        q: u[4] / om,
        pdot: pd_h / (om * om),
        qdot: acc[4] / (om * om),
        beta_w,
        nz_term: v("M_beta") * n_along / (i_beta * om * om),
        a: a_w,
        ad: ad_w,
        add: add_w,
        psi: 0.0,
        beta: [0.0; 3],
    };
    // inflow: C_T = (σa/2)·(braces of (2)), linear in λ
    let sigma = nb * v("chord") / (std::f64::consts::PI * r);
    let braces = |a: &Args, lam: f64| {
        let mut b = *a;
        b.lambda = lam;
        paper::thrust(&b)
    };
    let c0 = sigma * v("a") / 2.0 * braces(&args, 0.0);
    let c1 = sigma * v("a") / 2.0 * (braces(&args, 1.0) - braces(&args, 0.0));
    args.lambda = inflow(c0, c1, mu * mu, mu_z);
    // wind-hub loads, per (N/2)ρacR(ΩR)² and (N/2)I_βΩ²
    let force_unit = nb / 2.0 * v("rho") * v("a") * v("chord") * r * omr * omr;
    let moment_unit = nb / 2.0 * i_beta * om * om;
    let thrust = force_unit * paper::thrust(&args) - nb * v("M_beta") * acc[6];
    let h_w = force_unit * paper::h_force(&args, Reading::Corrected);
    let y_w = force_unit * paper::y_force(&args, Reading::Corrected);
    let m_w = moment_unit * paper::pitch_moment(&args, Reading::Corrected);
    let l_w = moment_unit * paper::roll_moment(&args, Reading::Corrected);
    let q_f = force_unit * r * paper::torque(&args, Reading::Corrected);
    // (5), (6), (9), (10) to the hub-body system, then (15)
    let h_f = h_w * cb + y_w * sb;
    let y_f = -h_w * sb + y_w * cb;
    let m_hf = m_w * cb + l_w * sb;
    let l_hf = -m_w * sb + l_w * cb;
    let rotor = paper::body_loads(
        thrust,
        h_f,
        y_f,
        l_hf,
        m_hf,
        q_f,
        v("i_s"),
        -v("z_h"),
        v("x_h"),
        -v("y_h"),
    );
    // the other components
    let soft = 0.01;
    let vmag = (dot(vb, vb) + soft).sqrt();
    let k = 0.5 * v("rho") * vmag;
    let f_fus = [
        -k * v("S_x") * u[0],
        -k * v("S_y") * u[1],
        -k * v("S_z") * u[2],
    ];
    let r_ht = [v("x_ht"), 0.0, 0.0];
    let v_ht = add(vb, cross(wb, r_ht));
    let lift_ht = -0.5
        * v("rho")
        * v("S_ht")
        * v("a_ht")
        * (v_ht[0] * v_ht[0] + soft).sqrt()
        * (v_ht[2] + v("alpha_ht") * v_ht[0]);
    let f_ht = [0.0, 0.0, lift_ht];
    let r_vf = [v("x_vf"), 0.0, v("z_vf")];
    let v_vf = add(vb, cross(wb, r_vf));
    let side_vf =
        -0.5 * v("rho") * v("S_vf") * v("a_vf") * (v_vf[0] * v_vf[0] + soft).sqrt() * v_vf[1];
    let f_vf = [0.0, side_vf, 0.0];
    let r_tr = [v("x_t"), 0.0, v("z_t")];
    let v_tr = add(vb, cross(wb, r_tr));
    let omr_t = v("Omega_t") * v("R_t");
    let (mux, muz) = (v_tr[0] / omr_t, v_tr[2] / omr_t);
    let mu2t = mux * mux + muz * muz;
    let kt = 0.5 * v("a_t") * v("sigma_t");
    let c0t = kt * controls[3] * (1.0 / 3.0 + mu2t / 2.0);
    let c1t = kt / 2.0;
    let lam_t = inflow(c0t, c1t, mu2t, -v_tr[1] / omr_t);
    let t_tr =
        v("rho") * std::f64::consts::PI * v("R_t").powi(2) * omr_t * omr_t * (c0t + c1t * lam_t);
    let f_tr = [0.0, t_tr, 0.0];
    let mut force = [rotor[0], rotor[1], rotor[2]];
    let mut moment = [rotor[3], rotor[4], rotor[5]];
    force = add(force, f_fus);
    for (f, at) in [(f_ht, r_ht), (f_vf, r_vf), (f_tr, r_tr)] {
        force = add(force, f);
        moment = add(moment, cross(at, f));
    }
    // Newton–Euler: m(V̇ + ω × V) = F + m g; Iω̇ + ω × Iω = M
    let m = v("m");
    let lin = add(vdot, cross(wb, vb));
    let (ixx, iyy, izz, ixz) = (v("Ixx"), v("Iyy"), v("Izz"), v("Ixz"));
    let inertia = |w: [f64; 3]| {
        [
            ixx * w[0] - ixz * w[2],
            iyy * w[1],
            -ixz * w[0] + izz * w[2],
        ]
    };
    let ang = add(inertia(wdot), cross(wb, inertia(wb)));
    let mut out = [0.0; 9];
    for i in 0..3 {
        out[i] = m * lin[i] - force[i] - m * gb[i];
        out[3 + i] = ang[i] - moment[i];
    }
    // flapping: numerical harmonic balance of (A2) over ψ, wind-hub rows
    // R0 = ⟨E⟩, R1 = −2⟨E cos ψ⟩, R2 = −2⟨E sin ψ⟩, rotated to hub-body
    let n = 64;
    let mut rows = [0.0; 3];
    for kq in 0..n {
        let psi = 2.0 * std::f64::consts::PI * kq as f64 / n as f64;
        let (s, c) = psi.sin_cos();
        let [a0, a1, b1] = args.a;
        let [a0d, a1d, b1d] = args.ad;
        let [a0dd, a1dd, b1dd] = args.add;
        let mut b = args;
        b.psi = psi;
        b.beta = [
            a0 - a1 * c - b1 * s,
            a0d - (a1d + b1) * c - (b1d - a1) * s,
            a0dd - (a1dd + 2.0 * b1d - a1) * c - (b1dd - 2.0 * a1d - b1) * s,
        ];
        let e = paper::a2(&b, Reading::Corrected);
        rows[0] += e / n as f64;
        rows[1] -= 2.0 * e * c / n as f64;
        rows[2] -= 2.0 * e * s / n as f64;
    }
    let hub_rows = [
        rows[0],
        rows[1] * cb + rows[2] * sb,
        -rows[1] * sb + rows[2] * cb,
    ];
    let teeter = v("teeter") > 0.5;
    out[6] = if teeter {
        acc[6]
    } else {
        om * om * hub_rows[0]
    };
    out[7] = om * om * hub_rows[1];
    out[8] = om * om * hub_rows[2];
    (out, [thrust, h_f, y_f, l_hf, m_hf, q_f, args.lambda, mu])
}
