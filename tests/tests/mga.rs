//! The generated morphing glide aircraft (seed 000, `models/src/mga.rs`)
//! against the hand-written five-body Newton–Euler reference
//! (`reference::mga`) and the paper's printed symmetric equations
//! (`reference::mga_paper`):
//!
//! - u̇ of the general (asymmetric) model at 1000 random states, random
//!   extensions Δ, Δ̇, Δ̈ and random aerodynamic loads, to 1e-10 relative;
//! - the morphing actuator forces (constraint forces through auxiliary
//!   speeds) against Newton's law along each slide;
//! - the symmetric specialisation against the general model with
//!   Δ3 = Δ1, Δ4 = Δ2, and against the paper's eqs. (12)–(13) and its
//!   symmetric force equations;
//! - the paper's equivalent inertias (eq. 13) against the generated mass
//!   matrix; the longitudinal control effectiveness g₁ (eq. 15) against
//!   ∂ṙ/∂M_z of the generated model.

use kanegen_compare::{nan_min, rel_err, Worst};
use kanegen_kernels::{mga, mga_symmetric};
use kanegen_tests::reference::mga::{self as ne, Aero, MgaParams, Morphing};
use kanegen_tests::reference::mga_paper::{self as paper, SymmetricSpan};
use kanegen_tests::reference::TestRng;
use kanegen_tests::{assert_worst, error_floor, slot_values, split_state as split};

/// The documented parameters with I3 ≠ I1, so that the segments' products
/// of inertia in body axes are not zero and get tested; the geometry is the
/// one the kernels were generated with (baked in the declaration), so the
/// comparison follows a change of geometry. With them the kernels'
/// parameter array.
fn params() -> (MgaParams, [f64; mga::params::LEN]) {
    let p = MgaParams {
        i3: 35.0,
        eta: mga::baked::ETA,
        h: mga::baked::H,
        l_in: mga::baked::L_IN,
        l_out: mga::baked::L_OUT,
        ..MgaParams::documented()
    };
    let kp = kernel_params(&p);
    (p, kp)
}

fn kernel_params(p: &MgaParams) -> [f64; mga::params::LEN] {
    slot_values!(mga::params;
        M_F = p.m_f, M_W = p.m_w, IX = p.ix, IY = p.iy, IZ = p.iz,
        I1 = p.i1, I2 = p.i2, I3 = p.i3, G = p.g)
}

/// Value, rate and acceleration of Δ1…Δ4, in the kernels' order.
fn kernel_specified(m: &Morphing) -> [f64; mga::specified::LEN] {
    let mut v = [0.0; mga::specified::LEN];
    for i in 0..4 {
        v[3 * i] = m.delta[i];
        v[3 * i + 1] = m.delta_dot[i];
        v[3 * i + 2] = m.delta_ddot[i];
    }
    v
}

fn kernel_inputs(a: &Aero) -> [f64; mga::inputs::LEN] {
    slot_values!(mga::inputs;
        D = a.drag, L = a.lift, Y = a.side, MX = a.roll, MY = a.yaw, MZ = a.pitch)
}

fn random_state(rng: &mut TestRng) -> [f64; 12] {
    let mut s = [0.0; 12];
    for (i, x) in s.iter_mut().enumerate() {
        *x = match i {
            0..=2 => rng.uniform(-1e3, 1e3),
            3 | 5 => rng.uniform(-3.0, 3.0),
            4 => rng.uniform(-1.3, 1.3), // ψ away from ±90° (Euler singularity)
            6 => rng.uniform(1200.0, 2000.0),
            7 | 8 => rng.uniform(-200.0, 200.0),
            _ => rng.uniform(-1.0, 1.0),
        };
    }
    s
}

fn random_morphing(rng: &mut TestRng, symmetric: bool) -> Morphing {
    let mut m = Morphing {
        delta: std::array::from_fn(|_| rng.uniform(0.0, 0.688)),
        delta_dot: std::array::from_fn(|_| rng.uniform(-0.6, 0.6)),
        delta_ddot: std::array::from_fn(|_| rng.uniform(-3.0, 3.0)),
    };
    if symmetric {
        for i in 0..2 {
            m.delta[i + 2] = m.delta[i];
            m.delta_dot[i + 2] = m.delta_dot[i];
            m.delta_ddot[i + 2] = m.delta_ddot[i];
        }
    }
    m
}

fn random_aero(rng: &mut TestRng) -> Aero {
    Aero::random(rng, [5e3, 2e4, 2e3, 500.0, 500.0, 3e3])
}

/// The symmetric model's specified values: Δ1, Δ2 with their rates (Δ3,
/// Δ4 follow them).
fn symmetric_specified(m: &Morphing) -> [f64; mga_symmetric::specified::LEN] {
    let ks = kernel_specified(m);
    std::array::from_fn(|i| ks[i])
}

/// One random state, morphing and aerodynamic load, with the kernels'
/// arguments for them.
struct Draw {
    s: [f64; 12],
    morph: Morphing,
    aero: Aero,
    q: [f64; 6],
    u: [f64; 6],
    ks: [f64; mga::specified::LEN],
    ki: [f64; mga::inputs::LEN],
}

/// `n` seeded draws, each a random state, morphing (`symmetric`: the right
/// segments as the left) and load, in that order.
fn draws(seed: u64, n: usize, symmetric: bool) -> impl Iterator<Item = Draw> {
    let mut rng = TestRng::new(seed);
    (0..n).map(move |_| {
        let s = random_state(&mut rng);
        let morph = random_morphing(&mut rng, symmetric);
        let aero = random_aero(&mut rng);
        let (q, u) = split(&s);
        let (ks, ki) = (kernel_specified(&morph), kernel_inputs(&aero));
        Draw {
            s,
            morph,
            aero,
            q,
            u,
            ks,
            ki,
        }
    })
}

#[test]
fn general_model_matches_newton_euler_at_1000_random_states() {
    let (p, kp) = params();
    let (mut worst_acc, mut worst_force) = (Worst::new(), Worst::new());
    for d in draws(0x3a6a_0001, 1000, false) {
        let want = ne::accelerations(&p, &d.s, &d.morph, &d.aero);
        let got = mga::udot(0.0, &d.q, &d.u, &kp, &d.ks, &d.ki).expect("positive definite");
        // accelerations are compared relative to their own size, floored
        // at 1e-3 of the largest (u̇ carries g and the aero force)
        let scale = error_floor(&want, 0.0);
        for i in 0..6 {
            worst_acc.record(rel_err(got[i], want[i], scale));
        }
        let forces =
            mga::constraint_forces(0.0, &d.q, &d.u, &kp, &d.ks, &d.ki).expect("positive definite");
        let want_f = ne::actuator_forces(&p, &d.s, &d.morph, &d.aero);
        use mga::constraint_forces as cf;
        let scale_f = error_floor(&want_f, 1.0);
        for (k, i) in [cf::F1, cf::F2, cf::F3, cf::F4].into_iter().enumerate() {
            worst_force.record(rel_err(forces[i], want_f[k], scale_f));
        }
        let qd = mga::qdot(0.0, &d.q, &d.u, &kp, &d.ks, &d.ki).expect("away from cos ψ = 0");
        let want_qd = ne::kinematics(&d.s);
        for i in 0..6 {
            worst_acc.record(rel_err(qd[i], want_qd[i], 1.0));
        }
    }
    // the forces are small differences of large inertial and weight terms
    // (m a − m g along each slide): one decade more rounding than u̇
    assert_worst!("mga, 1000 states"; "u̇/q̇" => worst_acc < 1e-12, "actuator forces" => worst_force < 1e-9);
}

#[test]
fn symmetric_specialisation_equals_the_general_model_and_the_paper() {
    let (p, kp) = params();
    let (mut worst_general, mut worst_paper) = (Worst::new(), Worst::new());
    for d in draws(0x3a6a_0002, 1000, true) {
        let general = mga::udot(0.0, &d.q, &d.u, &kp, &d.ks, &d.ki).expect("positive definite");
        let sym = mga_symmetric::udot(0.0, &d.q, &d.u, &kp, &symmetric_specified(&d.morph), &d.ki)
            .expect("positive definite");
        let printed = paper::solve(
            &p,
            &d.s,
            &SymmetricSpan::from_morphing(&p, &d.morph),
            &d.aero,
        );
        let scale = error_floor(&general, 0.0);
        for i in 0..6 {
            worst_general.record(rel_err(sym[i], general[i], scale));
            worst_paper.record(rel_err(sym[i], printed[i], scale));
        }
    }
    // the paper: its eqs. (12)–(13) and the force equations
    assert_worst!("mga_symmetric"; "vs general" => worst_general < 1e-12, "vs paper" => worst_paper < 2e-10);
}

#[test]
fn equivalent_inertias_are_the_mass_matrix_diagonal() {
    let (p, kp) = params();
    let mut rng = TestRng::new(0x3a6a_0003);
    let mut worst = Worst::new();
    for _ in 0..200 {
        let s = random_state(&mut rng);
        let morph = random_morphing(&mut rng, true);
        let (q, u) = split(&s);
        let m = mga_symmetric::mass_matrix(
            0.0,
            &q,
            &u,
            &kp,
            &symmetric_specified(&morph),
            &kernel_inputs(&Aero::NONE),
        );
        let sp = SymmetricSpan::from_morphing(&p, &morph);
        for (i, want) in [
            (3, paper::i_xequ(&p, &sp)),
            (4, paper::i_yequ(&p, &sp)),
            (5, paper::i_zequ(&p, &sp)),
        ] {
            worst.record(rel_err(m[i][i], want, 1.0));
        }
    }
    let worst = worst.value();
    println!(
        "mga_symmetric: mass-matrix diagonal vs I_xequ, I_yequ, I_zequ (eq. 13): worst {worst:.3e}"
    );
    assert!(worst < 1e-12, "worst {worst}");
}

/// The paper's g₁ = C_mz,δz Q S l / I_zequ treats the pitch moment as acting
/// on I_zequ alone; the generated model's ∂ṙ/∂M_z also carries the coupling
/// with v̇ through the wings' mass-centre offset. Both are measured; the
/// generated one must equal the Newton–Euler reference's, and the paper's
/// must be within 1 % (0.08–0.4 % at the documented geometry; see
/// docs/paper-notes.md).
#[test]
fn longitudinal_control_effectiveness() {
    let (p, kp) = params();
    let mut worst_ratio_gap = Worst::new();
    for (k, extension) in [0.0, 0.344, 0.688].into_iter().enumerate() {
        let morph = Morphing::fixed([extension; 4]);
        let s = [
            0.0, 30e3, 0.0, 0.12, 0.0, 0.0, 1800.0, -200.0, 0.0, 0.0, 0.0, 0.01,
        ];
        let (q, u) = split(&s);
        let ks = kernel_specified(&morph);
        let jac = mga::jacobian_inputs(0.0, &q, &u, &kp, &ks, &kernel_inputs(&Aero::NONE))
            .expect("positive definite");
        let generated = jac[6 + 5][mga::inputs::MZ];
        let unit = Aero {
            pitch: 1.0,
            ..Aero::NONE
        };
        let reference = ne::accelerations(&p, &s, &morph, &unit)[5]
            - ne::accelerations(&p, &s, &morph, &Aero::NONE)[5];
        assert!(
            rel_err(generated, reference, 1e-12) < 1e-9,
            "∂ṙ/∂Mz {generated} vs {reference}"
        );
        let printed = 1.0 / paper::i_zequ(&p, &SymmetricSpan::from_morphing(&p, &morph));
        let ratio = printed / generated;
        println!("Δ = {:.3} m: ∂ṙ/∂Mz generated {generated:.6e}, paper 1/I_zequ {printed:.6e}, ratio {ratio:.5}", 2.0 * extension);
        worst_ratio_gap.record((ratio - 1.0).abs());
        if k == 0 {
            assert!(
                ratio < 1.0,
                "the coupling raises the effective pitch inertia's inverse"
            );
        }
    }
    let worst_ratio_gap = worst_ratio_gap.value();
    assert!(
        worst_ratio_gap < 5e-3,
        "paper's g₁ differs by {worst_ratio_gap}"
    );
}

/// The longitudinal reduction of eqs. (14)–(15), derived from the generated
/// symmetric model in longitudinal flight (p = q = 0, w = 0, ψ = φ = 0):
/// ṙ = f_α + g₁ δz and α̇ = f_r + r with α = atan2(−v, u). The paper's f_α
/// (which keeps v̇) must reproduce the generated ṙ; its f_r as printed has
/// the wrong gravity sign, while the corrected −(L − M g cos γ)/(M V),
/// γ = θ − α, matches the generated one up to the wings' mass-centre-offset
/// terms the paper drops.
#[test]
fn longitudinal_reduction() {
    let (p, kp) = params();
    let mut rng = TestRng::new(0x3a6a_0004);
    let (mut worst_f_alpha, mut worst_f_r, mut printed_gap) =
        (Worst::new(), Worst::new(), f64::INFINITY);
    for _ in 0..200 {
        let (speed, alpha, theta) = (
            rng.uniform(1500.0, 2000.0),
            rng.uniform(0.0, 0.2),
            rng.uniform(-0.2, 0.3),
        );
        let (u, v, r) = (
            speed * alpha.cos(),
            -speed * alpha.sin(),
            rng.uniform(-0.05, 0.05),
        );
        let s = [0.0, 30e3, 0.0, theta, 0.0, 0.0, u, v, 0.0, 0.0, 0.0, r];
        let mut morph = random_morphing(&mut rng, true);
        let aero = Aero {
            drag: rng.uniform(0.0, 3e3),
            lift: rng.uniform(5e3, 3e4),
            pitch: rng.uniform(-2e3, 2e3),
            ..Aero::NONE
        };
        let (q, uu) = split(&s);
        let symmetric_udot = |m: &Morphing| {
            mga_symmetric::udot(
                0.0,
                &q,
                &uu,
                &kp,
                &symmetric_specified(m),
                &kernel_inputs(&aero),
            )
            .expect("positive definite")
        };
        let acc = symmetric_udot(&morph);
        let sp = SymmetricSpan::from_morphing(&p, &morph);
        let f_alpha = paper::f_alpha(&p, &sp, theta, u, r, acc[1], aero.pitch);
        worst_f_alpha.record(rel_err(acc[5], f_alpha, 1e-6));

        // f_r with the wings held still: the offset terms remain, the
        // morphing ones vanish
        morph.delta_dot = [0.0; 4];
        morph.delta_ddot = [0.0; 4];
        let acc = symmetric_udot(&morph);
        let alpha_dot = (v * acc[0] - u * acc[1]) / (u * u + v * v);
        let f_r = alpha_dot - r;
        let m = p.total_mass();
        let corrected = -(aero.lift - m * p.g * (theta - alpha).cos()) / (m * speed);
        let printed = paper::f_r_as_printed(aero.lift, m, speed, p.g, theta - alpha);
        // on the scale of the two terms, L/(M V) and g/V
        let scale = aero.lift / (m * speed) + p.g / speed;
        worst_f_r.record((f_r - corrected).abs() / scale);
        printed_gap = nan_min(printed_gap, (f_r - printed).abs() / scale);
    }
    let (worst_f_alpha, worst_f_r) = (worst_f_alpha.value(), worst_f_r.value());
    println!(
        "longitudinal reduction: f_α vs generated ṙ {worst_f_alpha:.3e}; f_r generated vs corrected {worst_f_r:.3e}, printed f_r off by at least {printed_gap:.3} (on the scale L/(M V) + g/V)"
    );
    assert!(worst_f_alpha < 1e-9, "f_α {worst_f_alpha}");
    assert!(worst_f_r < 0.02, "f_r {worst_f_r}");
    assert!(
        printed_gap > 0.2,
        "the printed f_r should be visibly wrong: {printed_gap}"
    );
}
