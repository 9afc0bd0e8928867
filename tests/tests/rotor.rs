//! Seed 002 (Chen's simplified rotor model): the equations derived by
//! `kanegen::rotor` against
//! - the paper's printed equations (2), (7), (8), (11), (12), (14), (17),
//!   (18), (A1), (A2), (B8), transcribed by hand in
//!   `kanegen_tests::reference::chen_rotor`, at random arguments — where
//!   they disagree, the corrected reading is checked and the printed one is
//!   shown to differ (`docs/paper-notes.md`, "Seed 002");
//! - the independent blade-by-blade simulation
//!   (`kanegen_tests::reference::blade_sim`): exact at hover, within 1 % for
//!   μ ≤ 0.3 for articulated, hingeless and teetering rotors, and the
//!   arbiter of the paper's disputed terms;
//! - the wind-hub/hub-body transformations (5), (6), (9), (10);
//! - the compiled `rotor_tpp` kernels the scenarios use in place of the
//!   derivation (control phasing, D and K and their flapping modes).

#![allow(clippy::needless_range_loop)] // index loops over small matrices read best

use kanegen::rotor::{self, names, Derivation, Options};
use kanegen::{Context, Expr, Symbol};
use kanegen_compare::{nan_max, nan_min};
use kanegen_tests::assert_each_below;
use kanegen_tests::reference::blade_sim::{self, Condition, Pitch, Rotor};
use kanegen_tests::reference::chen_rotor::{self as paper, Args, Reading};
use kanegen_tests::reference::TestRng;
use std::collections::HashMap;

/// Evaluates derived expressions with symbols looked up by name.
fn eval(c: &Context, e: Expr, values: &HashMap<&str, f64>) -> f64 {
    c.eval(e, &|s: Symbol| {
        values
            .get(c.symbol_name(s))
            .copied()
            .unwrap_or_else(|| panic!("no value for `{}`", c.symbol_name(s)))
    })
}

/// Random paper arguments: moderate sizes, every term active.
fn random_args(rng: &mut TestRng) -> Args {
    let mut u = |lo: f64, hi: f64| rng.uniform(lo, hi);
    Args {
        gamma: u(3.0, 12.0),
        eps: u(0.02, 0.2),
        kbeta: u(0.0, 0.4),
        k1: u(-0.5, 0.5),
        em: u(0.02, 0.3),
        e2m: u(0.0, 0.05),
        delta_a: u(0.0, 0.004),
        mu: u(0.0, 0.4),
        lambda: u(-0.1, 0.05),
        theta0: u(0.0, 0.3),
        theta_t: u(-0.3, 0.0),
        a1c: u(-0.1, 0.1),
        b1c: u(-0.1, 0.1),
        p: u(-0.05, 0.05),
        q: u(-0.05, 0.05),
        pdot: u(-0.02, 0.02),
        qdot: u(-0.02, 0.02),
        beta_w: u(-1.0, 1.0),
        nz_term: u(-0.01, 0.01),
        a: [u(-0.1, 0.1), u(-0.1, 0.1), u(-0.1, 0.1)],
        ad: [u(-0.05, 0.05), u(-0.05, 0.05), u(-0.05, 0.05)],
        add: [u(-0.05, 0.05), u(-0.05, 0.05), u(-0.05, 0.05)],
        psi: u(0.0, 6.3),
        beta: [u(-0.1, 0.1), u(-0.05, 0.05), u(-0.05, 0.05)],
    }
}

/// The derivation's symbols at the paper's arguments (wind-hub system:
/// μ_y = 0, rates p_w, q_w; mbeta = (eM_β/I_β)/ε, mblade = (e²m_b/I_β)/ε²).
fn values(a: &Args) -> HashMap<&'static str, f64> {
    let mbeta = a.em / a.eps;
    let mut v = HashMap::from([
        (names::GAMMA, a.gamma),
        (names::EPSILON, a.eps),
        (names::KBETA, a.kbeta),
        (names::K1, a.k1),
        (names::MBETA, mbeta),
        (names::MBLADE, a.e2m / (a.eps * a.eps)),
        (names::DELTA, a.delta_a),
        (names::MU, a.mu),
        (names::MU_Y, 0.0),
        (names::LAMBDA, a.lambda),
        (names::THETA0, a.theta0),
        (names::THETA_T, a.theta_t),
        (names::A1C, a.a1c),
        (names::B1C, a.b1c),
        (names::P, a.pw()),
        (names::Q, a.qw()),
        (names::PDOT, a.pdw()),
        (names::QDOT, a.qdw()),
        (names::NZ, a.nz_term / mbeta),
        (names::PSI, a.psi),
    ]);
    for i in 0..3 {
        v.insert(names::BETA[i], a.beta[i]);
        v.insert(names::TPP[i][0], a.a[i]);
        v.insert(names::TPP[i][1], a.ad[i]);
        v.insert(names::TPP[i][2], a.add[i]);
    }
    v
}

/// Largest |derived − paper| over `n` random arguments, relative to the
/// largest |paper| seen, for both readings.
fn compare(
    n: usize,
    seed: u64,
    derived: impl Fn(&Args) -> f64,
    printed: impl Fn(&Args) -> f64,
    corrected: impl Fn(&Args) -> f64,
) -> (f64, f64) {
    let mut rng = TestRng::new(seed);
    let (mut ep, mut ec, mut scale) = (0.0f64, 0.0f64, 0.0f64);
    for _ in 0..n {
        let a = random_args(&mut rng);
        let d = derived(&a);
        ep = nan_max(ep, (d - printed(&a)).abs());
        ec = nan_max(ec, (d - corrected(&a)).abs());
        scale = scale.max(d.abs());
    }
    (ep / scale, ec / scale)
}

fn paper_derivation() -> Derivation {
    rotor::derive(Options::PAPER)
}

#[test]
fn blade_flapping_equation_is_the_papers_a2() {
    let d = paper_derivation();
    let (printed, corrected) = compare(
        300,
        0xa2,
        |a| eval(&d.ctx, d.blade.residual, &values(a)),
        |a| paper::a2(a, Reading::Printed),
        |a| paper::a2(a, Reading::Corrected),
    );
    println!("(A2): printed {printed:.2e}, corrected {corrected:.2e}");
    assert!(corrected < 1e-13, "(A2) corrected differs by {corrected}");
    assert!(
        printed > 1e-2,
        "(A2) as printed should lack (1 + eMβ/Iβ) on ṗ, q̇"
    );
    // the difference is exactly eMβ/Iβ (ṗ_w sin ψ + q̇_w cos ψ)
    let mut rng = TestRng::new(7);
    for _ in 0..100 {
        let a = random_args(&mut rng);
        let diff = paper::a2(&a, Reading::Printed) - paper::a2(&a, Reading::Corrected);
        let want = a.em * (a.pdw() * a.psi.sin() + a.qdw() * a.psi.cos());
        assert!((diff - want).abs() < 1e-15);
    }
}

#[test]
fn teetering_equation_is_the_papers_a1() {
    let mut d = paper_derivation();
    let teeter = rotor::teetering_equation(&mut d.ctx, &d.sym, &d.blade);
    let mut rng = TestRng::new(0xa1);
    let (mut worst, mut scale) = (0.0f64, 0.0f64);
    for _ in 0..300 {
        let mut a = random_args(&mut rng);
        a.eps = 0.0;
        let mut v = values(&a);
        v.insert(names::EPSILON, 0.0);
        v.insert(names::MBETA, 1.5);
        v.insert(names::TPP[0][0], 0.0); // no precone in (A1)
        let got = eval(&d.ctx, teeter.residual, &v);
        worst = nan_max(worst, (got - paper::a1(&a)).abs());
        scale = scale.max(got.abs());
    }
    println!("(A1): {:.2e}", worst / scale);
    assert!(worst / scale < 1e-13);
}

#[test]
fn teetering_tip_path_plane_is_the_n_bladed_one_at_zero_offset() {
    let mut d = paper_derivation();
    let teeter = rotor::teetering_equation(&mut d.ctx, &d.sym, &d.blade);
    let tt = rotor::teetering_tpp(&mut d.ctx, &d.sym, &teeter);
    let mut rng = TestRng::new(0x7ee);
    for _ in 0..100 {
        let a = random_args(&mut rng);
        let mut v = values(&a);
        v.insert(names::EPSILON, 0.0);
        for k in 1..3 {
            v.insert(names::TPP[0][k], 0.0);
        }
        for row in 1..3 {
            let t = eval(&d.ctx, tt.residual[row], &v);
            let n = eval(&d.ctx, d.tpp.residual[row], &v);
            assert!(
                (t - n).abs() < 1e-14 * (1.0 + n.abs()),
                "row {row}: {t} vs {n}"
            );
        }
    }
}

#[test]
fn thrust_is_the_papers_2_and_its_third_harmonic_b8() {
    let mut d = paper_derivation();
    let (printed, _) = compare(
        300,
        0x2,
        |a| eval(&d.ctx, d.loads.values[0], &values(a)),
        |a| a.gamma / 2.0 * paper::thrust(a) - a.em / a.eps * a.add[0],
        |_| 0.0,
    );
    println!("(2): {printed:.2e}");
    assert!(printed < 1e-13);
    // (B8): the three-bladed rotor's 3/rev thrust, kept by the exact blade sum
    let thrust = d.blade_loads.thrust;
    let with = rotor::blade_sum(&mut d.ctx, &d.sym, thrust, 3, true);
    let without = rotor::blade_sum(&mut d.ctx, &d.sym, thrust, 3, false);
    let harmonic = d.ctx.sub(with, without);
    let (b8, _) = compare(
        300,
        0xb8,
        |a| eval(&d.ctx, harmonic, &values(a)),
        |a| a.gamma / 2.0 * paper::thrust_3_per_rev(a),
        |_| 0.0,
    );
    println!("(B8): {b8:.2e}");
    assert!(b8 < 1e-12);
    // four blades: no harmonic survives in the thrust (O(4) = 0)
    let with4 = rotor::blade_sum(&mut d.ctx, &d.sym, thrust, 4, true);
    let h4 = d.ctx.sub(with4, without);
    let mut rng = TestRng::new(4);
    for _ in 0..50 {
        let a = random_args(&mut rng);
        assert!(eval(&d.ctx, h4, &values(&a)).abs() < 1e-15);
    }
}

/// One of the paper's loads in both readings, as the derivation's load
/// `idx` (times the scale to the derivation's normalisation).
type PaperLoad = fn(&Args, Reading) -> f64;

/// (equation, load, the paper's, its scale, seed, corrected within,
/// printed off by more than).
type PaperCase = (
    &'static str,
    usize,
    PaperLoad,
    fn(&Args) -> f64,
    u64,
    f64,
    f64,
);

#[test]
fn in_plane_forces_and_hub_moments_against_the_papers_7_8_11_12() {
    let d = paper_derivation();
    // as printed (7), (8) differ, (11), (12) lack the Coriolis shear
    let cases: [PaperCase; 4] = [
        (
            "(7)",
            1,
            paper::h_force,
            |a| a.gamma / 2.0,
            0x78 + 1,
            1e-14,
            5e-2,
        ),
        (
            "(8)",
            2,
            paper::y_force,
            |a| a.gamma / 2.0,
            0x78 + 2,
            1e-14,
            5e-2,
        ),
        (
            "(11)",
            3,
            paper::pitch_moment,
            |_| 0.5,
            0x11 + 3,
            1e-13,
            0.3,
        ),
        ("(12)", 4, paper::roll_moment, |_| 0.5, 0x11 + 4, 1e-13, 0.3),
    ];
    for (name, idx, f, scale, seed, within, off) in cases {
        let (printed, corrected) = compare(
            300,
            seed,
            |a| eval(&d.ctx, d.loads.values[idx], &values(a)),
            |a| scale(a) * f(a, Reading::Printed),
            |a| scale(a) * f(a, Reading::Corrected),
        );
        println!("{name}: printed {printed:.2e}, corrected {corrected:.2e}");
        assert!(
            corrected < within,
            "{name} corrected differs by {corrected}"
        );
        assert!(
            printed > off,
            "{name} as printed should differ, by {printed}"
        );
    }
}

/// The Taylor coefficients of f(ε) at ε = 0 up to ε², from f at eight
/// points (f a polynomial of degree ≤ 7 in ε).
fn low_order_in_eps(f: impl Fn(f64) -> f64) -> [f64; 3] {
    let n = 8;
    let xs: Vec<f64> = (0..n).map(|k| 0.05 * k as f64).collect();
    let ys: Vec<f64> = xs.iter().map(|&x| f(x)).collect();
    // Newton divided differences, then expand to monomials
    let mut coef = ys.clone();
    for j in 1..n {
        for i in (j..n).rev() {
            coef[i] = (coef[i] - coef[i - 1]) / (xs[i] - xs[i - j]);
        }
    }
    let mut poly = vec![0.0; n];
    for i in (0..n).rev() {
        // poly = poly·(x − xs[i]) + coef[i]
        let mut next = vec![0.0; n];
        for k in 0..n {
            if k + 1 < n {
                next[k + 1] += poly[k];
            }
            next[k] -= poly[k] * xs[i];
        }
        next[0] += coef[i];
        poly = next;
    }
    [poly[0], poly[1], poly[2]]
}

#[test]
fn torque_against_the_papers_14_through_epsilon_squared() {
    let d = paper_derivation();
    let mut rng = TestRng::new(0x14);
    let (mut ep, mut ec, mut scale) = (0.0f64, 0.0f64, 0.0f64);
    for _ in 0..100 {
        let a = random_args(&mut rng);
        let at = |eps: f64, reading: Reading| {
            let mut b = a;
            b.eps = eps;
            // keep eMβ/Iβ ∝ ε (the hub moments are not involved here)
            let derived = {
                let mut v = values(&a);
                v.insert(names::EPSILON, eps);
                eval(&d.ctx, d.loads.values[5], &v)
            };
            derived - b.gamma / 2.0 * paper::torque(&b, reading)
        };
        let p = low_order_in_eps(|e| at(e, Reading::Printed));
        let c = low_order_in_eps(|e| at(e, Reading::Corrected));
        ep = nan_max(ep, p.iter().fold(0.0, |m, x| nan_max(m, x.abs())));
        ec = nan_max(ec, c.iter().fold(0.0, |m, x| nan_max(m, x.abs())));
        let mut v = values(&a);
        v.insert(names::EPSILON, 0.0);
        scale = scale.max(eval(&d.ctx, d.loads.values[5], &v).abs());
    }
    println!(
        "(14) through ε²: printed {:.2e}, corrected {:.2e}",
        ep / scale,
        ec / scale
    );
    assert!(
        ec / scale < 1e-8,
        "(14) corrected differs through ε²: {}",
        ec / scale
    );
    assert!(ep / scale > 1e-2);
}

#[test]
fn torque_sign_of_the_cyclic_groups_follows_from_feathering_equivalence() {
    // Hover, ε = 0, no spring: cyclic pitch gives the flapping a1 = −B1c,
    // b1 = A1c, the rotor seen from its tip-path plane is unchanged, so the
    // torque must not change. The derived (and corrected) torque keeps it;
    // the printed signs do not.
    let d = paper_derivation();
    let base = Args {
        gamma: 8.0,
        theta0: 0.12,
        theta_t: -0.08,
        lambda: -0.06,
        delta_a: 0.0015,
        em: 0.0,
        ..Args::default()
    };
    let mut tilted = base;
    tilted.a1c = 0.04;
    tilted.b1c = -0.03;
    tilted.a = [0.0, 0.03, 0.04];
    // a0 from the hover coning equation; the same in both
    let cone =
        |a: &mut Args| a.a[0] = a.gamma * (a.theta0 / 8.0 + a.theta_t / 10.0 + a.lambda / 6.0);
    let (mut b, mut t) = (base, tilted);
    cone(&mut b);
    cone(&mut t);
    for reading in [Reading::Corrected, Reading::Printed] {
        let dq = paper::torque(&t, reading) - paper::torque(&b, reading);
        println!("{reading:?}: ΔQ = {dq:.3e}");
        match reading {
            Reading::Corrected => assert!(dq.abs() < 1e-15),
            Reading::Printed => assert!(dq.abs() > 5e-4),
        }
    }
    let mut vb = values(&Args { eps: 1e-9, ..b });
    let mut vt = values(&Args { eps: 1e-9, ..t });
    for v in [&mut vb, &mut vt] {
        v.insert(names::EPSILON, 0.0);
    }
    let dq = eval(&d.ctx, d.loads.values[5], &vt) - eval(&d.ctx, d.loads.values[5], &vb);
    assert!(dq.abs() < 1e-15, "derived ΔQ = {dq}");
}

#[test]
fn control_phasing_is_the_papers_17_and_18() {
    let mut d = paper_derivation();
    let cp = rotor::control_phasing(&mut d.ctx, &d.sym, &d.tpp);
    let mut rng = TestRng::new(0x17);
    let (mut worst, mut printed_min, mut tan_printed_min) = (0.0f64, f64::INFINITY, f64::INFINITY);
    for _ in 0..300 {
        let a = random_args(&mut rng);
        let (k1s, k2s) = (rng.uniform(0.5, 2.0), rng.uniform(0.5, 2.0));
        let mut v = values(&a);
        v.insert(names::K_SENS[0], k1s);
        v.insert(names::K_SENS[1], k2s);
        let corrected = paper::phasing(&a, k1s, k2s, Reading::Corrected);
        let printed = paper::phasing(&a, k1s, k2s, Reading::Printed);
        for i in 0..2 {
            for j in 0..2 {
                let g = eval(&d.ctx, cp.g[i][j], &v);
                worst = nan_max(worst, (g - corrected[i][j]).abs() / (1.0 + g.abs()));
            }
        }
        printed_min = nan_min(printed_min, (printed[1][1] - corrected[1][1]).abs());
        let tan = eval(&d.ctx, cp.tan_phi, &v);
        worst = nan_max(
            worst,
            (tan - paper::tan_advance(&a, Reading::Corrected)).abs() / (1.0 + tan.abs()),
        );
        tan_printed_min = nan_min(
            tan_printed_min,
            (tan - paper::tan_advance(&a, Reading::Printed)).abs(),
        );
    }
    println!("(17), (18): corrected {worst:.2e}");
    assert!(worst < 1e-12);
    assert!(printed_min > 1e-6 && tan_printed_min > 1e-3);
    // articulated, e = 0, no spring, no δ3: the classical 90° lag needs no
    // control advance, which the corrected (18) gives and the printed not
    let a = Args {
        gamma: 8.0,
        ..Args::default()
    };
    assert_eq!(paper::tan_advance(&a, Reading::Corrected), 0.0);
    assert!((paper::tan_advance(&a, Reading::Printed) - 1.0).abs() < 1e-15);
}

#[test]
fn compiled_phasing_and_flap_matrices_are_the_derived_ones() {
    use kanegen::rotor::modes::{FlapModel, FlapParameters};
    use kanegen_kernels::rotor_tpp as tpp;
    // the scenarios evaluate these kernels instead of deriving: each against
    // the exact derivation, interpreted, at random rotors
    let flap = FlapModel::new();
    let mut d = rotor::derive(Options::EXACT);
    let cp = rotor::control_phasing(&mut d.ctx, &d.sym, &d.tpp);
    let mut rng = TestRng::new(0x7a5e);
    let mut worst = [0.0f64; 3];
    for _ in 0..100 {
        let a = random_args(&mut rng);
        let mut v = values(&a);
        v.insert(names::K_SENS[0], 1.0);
        v.insert(names::K_SENS[1], 1.0);
        let p = kanegen::rotor::COMPONENT_PARAMS.map(|n| v[n]);
        let g = tpp::control_phasing(&p);
        let [tan_phi] = tpp::control_advance(&p);
        for i in 0..2 {
            for j in 0..2 {
                let want = eval(&d.ctx, cp.g[i][j], &v);
                worst[0] = nan_max(worst[0], (g[i][j] - want).abs() / (1.0 + want.abs()));
            }
        }
        let want = eval(&d.ctx, cp.tan_phi, &v);
        worst[0] = nan_max(worst[0], (tan_phi - want).abs() / (1.0 + want.abs()));
        // D, K and the modes at μ against FlapModel's (hinge spring from P²)
        let fp = FlapParameters {
            gamma: a.gamma,
            p2: 1.0 + a.kbeta,
            epsilon: a.eps,
            k1: a.k1,
            mbeta: v[names::MBETA],
            mu: a.mu,
        };
        let m = flap.matrices(&fp);
        // FlapModel's blade mass and drag are zero (they enter neither D nor K)
        let mut pk = p;
        pk[tpp::params::KBETA] = m.kbeta;
        pk[tpp::params::MBLADE] = 0.0;
        pk[tpp::params::DELTA_A] = 0.0;
        let mut inputs = [0.0; tpp::inputs::LEN];
        inputs[tpp::inputs::MU] = a.mu;
        let (dc, kc) = (
            tpp::tpp_damping(&pk, &inputs),
            tpp::tpp_stiffness(&pk, &inputs),
        );
        for i in 0..3 {
            for j in 0..3 {
                worst[1] = nan_max(
                    worst[1],
                    (dc[i][j] - m.d[i][j]).abs() / (1.0 + m.d[i][j].abs()),
                );
                worst[1] = nan_max(
                    worst[1],
                    (kc[i][j] - m.k[i][j]).abs() / (1.0 + m.k[i][j].abs()),
                );
            }
        }
        let derived = flap.modes(&fp).expect("modes");
        let j = tpp::jacobian_state(&[0.0; 3], &[0.0; 3], &pk, &inputs);
        let rows: Vec<Vec<f64>> = j.iter().map(|r| r.to_vec()).collect();
        let compiled = kanegen::rotor::modes::eigenvalues(&rows).expect("modes");
        assert_eq!(derived.len(), compiled.len());
        for e in &derived {
            let nearest = compiled
                .iter()
                .map(|c| (e.0 - c.0).hypot(e.1 - c.1))
                .fold(f64::INFINITY, nan_min);
            worst[2] = nan_max(worst[2], nearest);
        }
    }
    println!(
        "phasing {:.1e}, D and K {:.1e}, modes {:.1e}",
        worst[0], worst[1], worst[2]
    );
    assert!(
        worst[0] < 1e-12 && worst[1] < 1e-12 && worst[2] < 1e-9,
        "{worst:?}"
    );
}

#[test]
fn hub_body_loads_are_the_wind_hub_ones_rotated_by_the_papers_5_6_9_10() {
    // the derivation in the hub-body system (wind (μ cos β_w, −μ sin β_w),
    // azimuth from the tail, hub-body rates, cyclic and flapping) equals the
    // wind-hub one (μ, p_w, q_w, A1c, B1c, a1, b1) rotated by β_w
    let d = rotor::derive(Options::EXACT);
    let mut rng = TestRng::new(0x56);
    for _ in 0..200 {
        let a = random_args(&mut rng);
        let (sb, cb) = a.beta_w.sin_cos();
        let wind = values(&a);
        let mut hub = wind.clone();
        hub.insert(names::MU, a.mu * cb);
        hub.insert(names::MU_Y, -a.mu * sb);
        hub.insert(names::P, a.p);
        hub.insert(names::Q, a.q);
        hub.insert(names::PDOT, a.pdot);
        hub.insert(names::QDOT, a.qdot);
        // hub-body cyclic and flapping (A1s, B1s), (a1s, b1s): the
        // wind-hub ones are A1c = A1s cos β_w − B1s sin β_w, B1c = A1s sin β_w + B1s cos β_w
        let rot = |x: f64, y: f64| (x * cb + y * sb, -x * sb + y * cb); // inverse rotation
        let (a1s, b1s) = rot(a.a1c, a.b1c);
        hub.insert(names::A1C, a1s);
        hub.insert(names::B1C, b1s);
        for k in 0..3 {
            let (x, y) = rot(wind[names::TPP[1][k]], wind[names::TPP[2][k]]);
            hub.insert(names::TPP[1][k], x);
            hub.insert(names::TPP[2][k], y);
        }
        let w = d.loads.values.map(|e| eval(&d.ctx, e, &wind));
        let h = d.loads.values.map(|e| eval(&d.ctx, e, &hub));
        let want = [
            w[0],
            w[1] * cb + w[2] * sb,  // (5)
            -w[1] * sb + w[2] * cb, // (6)
            w[3] * cb + w[4] * sb,  // (9)
            -w[3] * sb + w[4] * cb, // (10)
            w[5],
        ];
        assert_each_below("load", &h, &want, |w| 1e-14 * (1.0 + w.abs()));
        // the flapping equations rotate the same way
        let rw = d.tpp.residual.map(|e| eval(&d.ctx, e, &wind));
        let rh = d.tpp.residual.map(|e| eval(&d.ctx, e, &hub));
        let (x, y) = rot(rw[1], rw[2]);
        assert!(
            (rh[0] - rw[0]).abs() < 1e-14 && (rh[1] - x).abs() < 1e-14 && (rh[2] - y).abs() < 1e-14
        );
    }
}

/// The configurations of the convergence check.
fn rotors() -> [(&'static str, Rotor); 3] {
    [
        (
            "articulated",
            Rotor {
                blades: 4,
                teetering: false,
                gamma: 8.0,
                epsilon: 0.05,
                kbeta: 0.0,
                k1: 0.0,
                mbeta: 1.5 / 0.95,
                mblade: 3.0 / 0.9025,
                delta_a: 0.0016,
                precone: 0.0,
            },
        ),
        (
            "hingeless",
            Rotor {
                blades: 4,
                teetering: false,
                gamma: 5.5,
                epsilon: 0.12,
                kbeta: 0.08,
                k1: 0.1,
                mbeta: 1.5 / 0.88,
                mblade: 3.0 / 0.7744,
                delta_a: 0.0016,
                precone: 0.0,
            },
        ),
        (
            "teetering",
            Rotor {
                blades: 2,
                teetering: true,
                gamma: 6.0,
                epsilon: 0.0,
                kbeta: 0.02,
                k1: 0.0,
                mbeta: 1.5,
                mblade: 3.0,
                delta_a: 0.0016,
                precone: 0.04,
            },
        ),
    ]
}

/// Symbol values of a rotor and condition (hub frame, a's zero).
fn rotor_values(r: &Rotor, c: &Condition) -> HashMap<&'static str, f64> {
    let pitch = &c.pitch;
    let mut v = HashMap::from([
        (names::GAMMA, r.gamma),
        (names::EPSILON, r.epsilon),
        (names::KBETA, r.kbeta),
        (names::K1, r.k1),
        (names::MBETA, r.mbeta),
        (names::MBLADE, r.mblade),
        (names::DELTA, r.delta_a),
        (names::MU, c.mu),
        (names::MU_Y, c.mu_y),
        (names::LAMBDA, c.lambda),
        (names::THETA0, pitch.theta0),
        (names::THETA_T, pitch.theta_t),
        (names::A1C, pitch.a1c),
        (names::B1C, pitch.b1c),
        (names::P, c.p),
        (names::Q, c.q),
        (names::PDOT, c.pdot),
        (names::QDOT, c.qdot),
        (names::NZ, c.nz),
    ]);
    for row in names::TPP {
        for n in row {
            v.insert(n, 0.0);
        }
    }
    v
}

/// The tip-path-plane steady state K a = f (teetering: a0 held at the
/// precone, rows a1, b1) and the rotor loads there (×N).
fn tpp_steady(d: &Derivation, r: &Rotor, c: &Condition) -> ([f64; 3], [f64; 6]) {
    let mut v = rotor_values(r, c);
    let k = d.tpp.k.map(|row| row.map(|e| eval(&d.ctx, e, &v)));
    let f = d.tpp.f.map(|e| eval(&d.ctx, e, &v));
    let (m, rhs, a0) = if r.teetering {
        let a0 = r.precone;
        (
            [[k[1][1], k[1][2]], [k[2][1], k[2][2]]],
            [f[1] - k[1][0] * a0, f[2] - k[2][0] * a0],
            Some(a0),
        )
    } else {
        ([[0.0; 2]; 2], [0.0; 2], None)
    };
    let a = match a0 {
        Some(a0) => {
            let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
            [
                a0,
                (rhs[0] * m[1][1] - m[0][1] * rhs[1]) / det,
                (m[0][0] * rhs[1] - m[1][0] * rhs[0]) / det,
            ]
        }
        None => kanegen::rotor::modes::solve(&k, &f),
    };
    for (i, n) in ["a0", "a1", "b1"].iter().enumerate() {
        v.insert(n, a[i]);
    }
    let n = r.blades as f64;
    (a, d.loads.values.map(|e| n * eval(&d.ctx, e, &v)))
}

#[test]
fn blade_by_blade_simulation_converges_to_the_tip_path_plane_model() {
    let d = rotor::derive(Options::EXACT);
    let mut table = String::new();
    for (name, r) in rotors() {
        for mu in [0.0, 0.1, 0.2, 0.3] {
            let c = Condition {
                mu,
                lambda: -0.05 + 0.05 * mu,
                pitch: Pitch {
                    theta0: 0.14,
                    theta_t: -0.12,
                    a1c: 0.02,
                    b1c: 0.03 + 0.1 * mu,
                },
                nz: -0.0015,
                ..Condition::default()
            };
            let sim = blade_sim::steady_state(&r, &c, 40, 720);
            assert!(
                sim.drift < 1e-12,
                "{name} μ={mu}: not periodic yet ({})",
                sim.drift
            );
            let (a, l) = tpp_steady(&d, &r, &c);
            let amax = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let flap = (0..3)
                .map(|i| (sim.flapping[i] - a[i]).abs() / amax)
                .fold(0.0, nan_max);
            let rel = |i: usize| (sim.loads[i] - l[i]).abs() / l[i].abs();
            let mmax = l[3].abs().max(l[4].abs());
            let moments = nan_max((sim.loads[3] - l[3]).abs(), (sim.loads[4] - l[4]).abs()) / mmax;
            table.push_str(&format!(
                "{name:<12} μ = {mu:.1}: flapping {flap:.1e}, thrust {:.1e}, hub moments {moments:.1e}; H {:.1e}, Y {:.1e}, Q {:.1e} (higher harmonics {:.1e} rad)\n",
                rel(0), rel(1), rel(2), rel(5), sim.higher_harmonics
            ));
            assert!(flap < 0.01, "{name} μ={mu}: flapping {flap}");
            assert!(rel(0) < 0.01, "{name} μ={mu}: thrust {}", rel(0));
            assert!(moments < 0.01, "{name} μ={mu}: hub moments {moments}");
            for (i, load) in [(1, "H"), (2, "Y"), (5, "Q")] {
                assert!(rel(i) < 0.025, "{name} μ={mu}: {load} {}", rel(i));
            }
            if mu == 0.0 {
                // constant coefficients: harmonic balance is exact
                assert!(flap < 1e-8 && moments < 1e-8);
                for i in 0..6 {
                    assert!(rel(i) < 1e-7, "{name} hover load {i}: {}", rel(i));
                }
            }
        }
    }
    println!("{table}");
}

#[test]
fn hub_motion_terms_are_exact_at_hover() {
    // rates, angular accelerations and normal acceleration at hover, where
    // harmonic balance is exact: the blade simulation confirms the
    // (1 + eMβ/Iβ) on ṗ, q̇ in the flapping and the Coriolis shear in the
    // hub moments (both missing from the printed equations)
    let d = rotor::derive(Options::EXACT);
    for (name, r) in rotors() {
        let c = Condition {
            lambda: -0.05,
            pitch: Pitch {
                theta0: 0.14,
                theta_t: -0.12,
                ..Pitch::default()
            },
            p: 0.012,
            q: -0.008,
            pdot: 0.004,
            qdot: 0.006,
            nz: -0.0015,
            ..Condition::default()
        };
        let sim = blade_sim::steady_state(&r, &c, 40, 720);
        let (a, l) = tpp_steady(&d, &r, &c);
        for i in 0..3 {
            assert!(
                (sim.flapping[i] - a[i]).abs() < 1e-10,
                "{name} a{i}: {} vs {}",
                sim.flapping[i],
                a[i]
            );
        }
        for i in 0..6 {
            assert!(
                (sim.loads[i] - l[i]).abs() < 1e-9 * (1.0 + l[i].abs()),
                "{name} load {i}: {} vs {}",
                sim.loads[i],
                l[i]
            );
        }
        if r.epsilon > 0.0 {
            // without the Coriolis shear the hub moments would be off by
            // N/2·2ε(m̄ + εm̃)(p, q) of the derived value
            let coriolis = r.blades as f64 * r.epsilon * (r.mbeta + r.epsilon * r.mblade);
            let off = (coriolis * c.p).abs() / l[3].abs().max(l[4].abs());
            println!(
                "{name}: Coriolis shear is {:.0} % of the hub moment",
                100.0 * off
            );
            assert!(off > 0.2);
        }
    }
}

#[test]
fn strip_theory_quadrature_decides_the_disputed_load_terms() {
    // The loads of the tip-path-plane flapping, by numerical quadrature
    // over x and ψ (no symbolic algebra): the derived loads are these
    // exactly, and through ε² (the paper's order) the corrected readings of
    // (2), (7), (8), (11), (12), (14) are too, while the printed (7), (8),
    // (11), (12), (14) are not.
    let d = rotor::derive(Options::EXACT);
    let mut rng = TestRng::new(0xd15);
    type Reader = fn(&Args, Reading) -> f64;
    let readings: [(&str, usize, Reader, bool); 6] = [
        ("(2) T", 0, |a, _| paper::thrust(a), true),
        ("(7) H", 1, paper::h_force, true),
        ("(8) Y", 2, paper::y_force, true),
        ("(11) M_H", 3, paper::pitch_moment, false),
        ("(12) L_H", 4, paper::roll_moment, false),
        ("(14) Q", 5, paper::torque, true),
    ];
    let mut worst = [(0.0f64, 0.0f64, 0.0f64); 6];
    for _ in 0..25 {
        let a = random_args(&mut rng);
        let (mbeta, mblade) = (a.em / a.eps, a.e2m / (a.eps * a.eps));
        let quad = |eps: f64| {
            let r = Rotor {
                blades: 1,
                teetering: false,
                gamma: a.gamma,
                epsilon: eps,
                kbeta: a.kbeta,
                k1: a.k1,
                mbeta,
                mblade,
                delta_a: a.delta_a,
                precone: 0.0,
            };
            let c = Condition {
                mu: a.mu,
                lambda: a.lambda,
                pitch: Pitch {
                    theta0: a.theta0,
                    theta_t: a.theta_t,
                    a1c: a.a1c,
                    b1c: a.b1c,
                },
                p: a.pw(),
                q: a.qw(),
                ..Condition::default()
            };
            blade_sim::loads_of_imposed_flapping(&r, &c, a.a, a.ad, a.add, 64)
        };
        let at = |eps: f64| {
            let mut b = a;
            b.eps = eps;
            b.em = eps * mbeta;
            b.e2m = eps * eps * mblade;
            b
        };
        let q0 = quad(a.eps);
        let v = values(&a);
        for (i, &(_, idx, f, aero)) in readings.iter().enumerate() {
            // derived = quadrature at the arguments' ε
            let got = eval(&d.ctx, d.loads.values[idx], &v);
            worst[i].0 = nan_max(worst[i].0, (got - q0[idx]).abs() / (1e-6 + q0[idx].abs()));
            let scale = q0[idx].abs().max(1e-9);
            for (k, reading) in [Reading::Printed, Reading::Corrected]
                .into_iter()
                .enumerate()
            {
                let dev = low_order_in_eps(|eps| {
                    let b = at(eps);
                    let paper = if aero {
                        let inertia = if idx == 0 { mbeta * b.add[0] } else { 0.0 };
                        b.gamma / 2.0 * f(&b, reading) - inertia
                    } else {
                        0.5 * f(&b, reading)
                    };
                    quad(eps)[idx] - paper
                });
                let m = dev.iter().fold(0.0f64, |m, x| nan_max(m, x.abs())) / scale;
                if k == 0 {
                    worst[i].1 = nan_max(worst[i].1, m);
                } else {
                    worst[i].2 = nan_max(worst[i].2, m);
                }
            }
        }
    }
    for (i, (name, ..)) in readings.iter().enumerate() {
        let (derived, printed, corrected) = worst[i];
        println!("{name}: derived vs quadrature {derived:.1e}; through ε²: printed {printed:.1e}, corrected {corrected:.1e}");
        assert!(
            derived < 1e-11,
            "{name}: derived differs from the quadrature by {derived}"
        );
        assert!(
            corrected < 1e-9,
            "{name}: corrected differs through ε² by {corrected}"
        );
        if i > 0 {
            assert!(printed > 1e-3, "{name}: the printed form should differ");
        }
    }
}

/// A data set as the reference's parameter source.
struct Data(&'static kanegen_rotor_data::Helicopter);

impl kanegen_tests::reference::helicopter::Params for Data {
    fn get(&self, name: &str) -> f64 {
        self.0.get(name)
    }
}

/// A random flight state near the envelope: forward speed up to 40 m/s,
/// sideslip, rates, attitudes and flapping — with both rotors out of axial
/// descent (the main rotor not sinking through its disc, the tail rotor not
/// moving against its thrust), where uniform momentum theory has a single
/// root (its several roots in descent are the vortex-ring region, outside
/// the model).
fn random_flight(rng: &mut TestRng) -> ([f64; 9], [f64; 9], [f64; 4]) {
    let mut u = |lo: f64, hi: f64| rng.uniform(lo, hi);
    let q = [
        0.0,
        0.0,
        0.0,
        u(-0.2, 0.2),
        u(-0.15, 0.15),
        0.0,
        u(0.02, 0.07),
        u(-0.05, 0.05),
        u(-0.05, 0.05),
    ];
    let v = [
        u(3.0, 40.0),
        u(1.5, 4.0),
        u(-3.0, 0.0),
        u(-0.3, 0.3),
        u(-0.3, 0.3),
        u(-0.1, 0.1),
        u(-0.3, 0.3),
        u(-0.5, 0.5),
        u(-0.5, 0.5),
    ];
    let c = [u(0.12, 0.22), u(-0.04, 0.04), u(-0.04, 0.06), u(0.02, 0.15)];
    (q, v, c)
}

#[test]
fn helicopter_model_is_newton_euler_with_the_papers_corrected_rotor() {
    use kanegen_kernels::helicopter as heli;
    // ε = 0 rotors: the paper's ε²-truncated equations are exact there
    for name in ["lynx", "teeter"] {
        let h = kanegen_rotor_data::find(name).expect("data set");
        let mut p = [0.0; heli::params::LEN];
        p.copy_from_slice(&h.values);
        let mut rng = TestRng::new(0x9d0f);
        let mut worst = [0.0f64; 3];
        for _ in 0..200 {
            let (mut q, u, c) = random_flight(&mut rng);
            if name == "teeter" {
                q[6] = kanegen_rotor_data::TEETER_PRECONE;
            }
            let acc = heli::udot(&q, &u, &p, &c).expect("udot");
            let r = kanegen_tests::reference::helicopter::evaluate(&Data(h), &q, &u, &c, &acc).0;
            let weight = h.get("m") * h.get("g");
            let om2 = h.get("Omega").powi(2);
            for i in 0..3 {
                worst[0] = nan_max(worst[0], r[i].abs() / weight);
                worst[1] = nan_max(worst[1], r[3 + i].abs() / (weight * h.get("R")));
                worst[2] = nan_max(worst[2], r[6 + i].abs() / om2);
            }
        }
        println!(
            "{name}: forces {:.1e}, moments {:.1e}, flapping {:.1e}",
            worst[0], worst[1], worst[2]
        );
        assert!(worst.iter().all(|&w| w < 1e-13), "{name}: {worst:?}");
    }
}

#[test]
fn rotor_body_loads_are_the_papers_15() {
    use heli::outputs::{H_FORCE, PITCH_MOMENT, ROLL_MOMENT, THRUST, TORQUE, Y_FORCE};
    use heli::outputs::{ROTOR_L, ROTOR_M, ROTOR_N, ROTOR_X, ROTOR_Y, ROTOR_Z};
    use kanegen_kernels::helicopter as heli;
    let mut rng = TestRng::new(0x15);
    for h in kanegen_rotor_data::HELICOPTERS.iter() {
        let mut p = [0.0; heli::params::LEN];
        p.copy_from_slice(&h.values);
        for _ in 0..50 {
            let (q, u, c) = random_flight(&mut rng);
            let o = heli::outputs(&q, &u, &p, &c).expect("outputs");
            let want = paper::body_loads(
                o[THRUST],
                o[H_FORCE],
                o[Y_FORCE],
                o[ROLL_MOMENT],
                o[PITCH_MOMENT],
                o[TORQUE],
                h.get("i_s"),
                -h.get("z_h"),
                h.get("x_h"),
                -h.get("y_h"),
            );
            let got = [ROTOR_X, ROTOR_Y, ROTOR_Z, ROTOR_L, ROTOR_M, ROTOR_N].map(|k| o[k]);
            let scale = o[THRUST].abs() * (1.0 + h.get("z_h").abs());
            for i in 0..6 {
                assert!(
                    (got[i] - want[i]).abs() < 1e-12 * scale,
                    "{} load {i}: {} vs {}",
                    h.name,
                    got[i],
                    want[i]
                );
            }
        }
    }
}

#[test]
fn rotor_modes_command_prints_the_classical_hover_roots() {
    // articulated, e = 0, no spring, γ = 8: −γ/16 ± i√(1 − (γ/16)²) ± i
    let text =
        kanegen_models::cli::rotor_modes(None, 8.0, 1.0, 0.0, 0.0, None, &[0.0]).expect("modes");
    println!("{text}");
    assert!(text.contains("-0.5000 ± 1.8660 i"), "{text}");
    assert!(text.contains("-0.5000 ± 0.8660 i"));
    assert!(text.contains("-0.5000 ± 0.1340 i"));
    let all = kanegen_models::cli::rotor_modes(Some("all"), 0.0, 0.0, 0.0, 0.0, None, &[0.0, 0.3])
        .expect("modes");
    for h in kanegen_rotor_data::HELICOPTERS.iter() {
        assert!(all.contains(h.title));
    }
    assert!(
        kanegen_models::cli::rotor_modes(Some("nope"), 0.0, 0.0, 0.0, 0.0, None, &[0.0]).is_err()
    );
}
