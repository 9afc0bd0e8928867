//! The seed 002 scenario on the generated nine-degree-of-freedom helicopter:
//! trim converges everywhere and is physical, the teetering rotor shows the
//! feathering–flapping equivalence, the control phasing decouples, the
//! generated Jacobians are the derivatives of the generated right-hand side,
//! and the compiled rotor's Jacobian has the modes of its compiled D, K (the
//! kernels against the derivation itself: `tests/tests/rotor.rs`).

use kanegen_compare::nan_max;
use kanegen_kernels::helicopter as heli;
use kanegen_rotor_data::{self as data, HELICOPTERS};
use kanegen_scenarios::rotor::{
    compiled_flap_modes, eigenvalue_distance, flap_modes, hover_flapping, hover_p2, params,
    step_response, tpp_params, trim, PhasingParameters, RotorError, ADVANCE_RATIOS,
};

const DEG: f64 = std::f64::consts::PI / 180.0;

#[test]
fn every_data_set_trims_from_hover_to_mu_0_3() {
    for h in HELICOPTERS.iter() {
        for &mu in &ADVANCE_RATIOS {
            let t = trim(h, mu).unwrap_or_else(|e| panic!("{e}"));
            assert!(
                t.residual < 1e-10,
                "{} μ={mu}: residual {}",
                h.name,
                t.residual
            );
            let o = &t.outputs;
            assert!(
                o[heli::outputs::INFLOW_RESIDUAL].abs() < 1e-12,
                "{} μ={mu}: inflow residual",
                h.name
            );
            assert!(o[heli::outputs::POWER] > 0.0);
            // the hub's advance ratio is the nominal one to the shaft tilt
            assert!(
                (o[heli::outputs::MU] - mu).abs() < 0.1 * mu + 1e-9,
                "{} μ = {}",
                h.name,
                o[heli::outputs::MU]
            );
            // collective and attitudes stay in a sane range
            assert!(t.controls[0] > 0.0 && t.controls[0] < 30.0 * DEG);
            assert!(t.attitude[0].abs() < 10.0 * DEG && t.attitude[1].abs() < 12.0 * DEG);
        }
        // hover: the thrust carries the weight (no fuselage download is
        // modelled) and the inflow is momentum theory's v_i = √(T/2ρA)
        let t = trim(h, 0.0).expect("hover");
        let o = &t.outputs;
        let weight = h.get("m") * h.get("g");
        let thrust = o[heli::outputs::THRUST];
        assert!(
            (thrust / weight - 1.0).abs() < 0.02,
            "{}: T/W = {}",
            h.name,
            thrust / weight
        );
        let area = std::f64::consts::PI * h.get("R").powi(2);
        let vi = (thrust / (2.0 * h.get("rho") * area)).sqrt();
        let lambda = o[heli::outputs::LAMBDA];
        let omr = h.get("Omega") * h.get("R");
        assert!(
            (-lambda * omr / vi - 1.0).abs() < 1e-6,
            "{}: v_i {} vs {vi}",
            h.name,
            -lambda * omr
        );
    }
}

#[test]
fn teetering_rotor_shows_feathering_flapping_equivalence_at_hover() {
    // no offset, no spring, no δ3, hub still: the disc tilts by the cyclic
    // exactly (a1 = −B1s, b1 = A1s), and its coning is the held precone
    let h = data::find("teeter").expect("teeter");
    let t = trim(h, 0.0).expect("hover");
    assert!(
        (t.flapping[1] + t.controls[2]).abs() < 1e-9,
        "{:?} {:?}",
        t.flapping,
        t.controls
    );
    assert!((t.flapping[2] - t.controls[1]).abs() < 1e-9);
    assert_eq!(t.flapping[0], data::TEETER_PRECONE);
}

#[test]
fn control_phasing_decouples_the_steady_flapping() {
    for h in HELICOPTERS.iter() {
        let pp = PhasingParameters::of(h);
        let g = pp.matrix();
        let p = tpp_params(h);
        let p2 = hover_p2(h);
        // lateral stick: b1 only; longitudinal stick: a1 only
        let lat = hover_flapping(&p, g[0][0] * DEG, g[1][0] * DEG);
        let lon = hover_flapping(&p, g[0][1] * DEG, g[1][1] * DEG);
        assert!((lat[1] / lat[2]).abs() < 1e-12, "{}: {lat:?}", h.name);
        assert!((lon[2] / lon[1]).abs() < 1e-12, "{}: {lon:?}", h.name);
        // with k1 = k2 = 1 the flapping is the stick
        assert!((lat[2] - DEG).abs() < 1e-12 && (lon[1] - DEG).abs() < 1e-12);
        // without phasing the rotors above 1/rev couple
        let plain = hover_flapping(&p, DEG, 0.0);
        if p2 > 1.05 {
            assert!((plain[1] / plain[2]).abs() > 0.05, "{}", h.name);
        }
        // φ = 0 exactly for P² = 1 (the teetering data set)
        if (p2 - 1.0).abs() < 1e-12 {
            assert!(pp.advance().abs() < 1e-12);
        }
    }
    // φ grows with the spring and falls with the Lock number
    let at = |gamma: f64, kbeta: f64| {
        PhasingParameters {
            gamma,
            epsilon: 0.05,
            kbeta,
            k1: 0.0,
            mbeta: 1.5 / 0.95,
        }
        .advance()
    };
    let (a, b, c) = (at(8.0, 0.1), at(8.0, 0.2), at(4.0, 0.1));
    assert!(b > a && c > a);
}

#[test]
fn generated_jacobians_are_derivatives_of_the_right_hand_side() {
    for h in HELICOPTERS.iter() {
        let t = trim(h, 0.2).expect("trim");
        let p = params(h);
        // perturb the trim state so that every term is active
        let mut q = t.q;
        let mut u = t.u;
        q[3] += 0.05;
        q[6] += 0.01;
        q[8] -= 0.01;
        u[1] += 1.0;
        u[3] += 0.05;
        u[4] -= 0.04;
        u[5] += 0.03;
        u[7] += 0.1;
        let c = t.controls;
        let js = heli::jacobian_state(&q, &u, &p, &c).expect("jacobian");
        let ji = heli::jacobian_inputs(&q, &u, &p, &c).expect("jacobian");
        let rhs = |q: &[f64; 9], u: &[f64; 9], c: &[f64; 4]| heli::rhs(q, u, &p, c).expect("rhs");
        let mut worst = 0.0f64;
        for k in 0..22 {
            let h_ = 1e-5;
            let (mut qp, mut up, mut cp) = (q, u, c);
            let (mut qm, mut um, mut cm) = (q, u, c);
            match k {
                0..=8 => {
                    qp[k] += h_;
                    qm[k] -= h_;
                }
                9..=17 => {
                    up[k - 9] += h_;
                    um[k - 9] -= h_;
                }
                _ => {
                    cp[k - 18] += h_;
                    cm[k - 18] -= h_;
                }
            }
            let (fp, fm) = (rhs(&qp, &up, &cp), rhs(&qm, &um, &cm));
            for i in 0..18 {
                let fd = (fp[i] - fm[i]) / (2.0 * h_);
                let an = if k < 18 { js[i][k] } else { ji[i][k - 18] };
                worst = nan_max(worst, (fd - an).abs() / (1.0 + an.abs()));
            }
        }
        println!("{}: Jacobians vs central differences {worst:.2e}", h.name);
        assert!(worst < 1e-5, "{}: {worst}", h.name);
    }
}

#[test]
fn compiled_jacobian_has_the_modes_of_the_compiled_damping_and_stiffness() {
    for h in HELICOPTERS.iter() {
        for mu in [0.0, 0.15, 0.3] {
            let from_dk = flap_modes(h, mu).expect("modes");
            let compiled = compiled_flap_modes(h, mu).expect("modes");
            assert_eq!(from_dk.len(), 6);
            let d = eigenvalue_distance(&from_dk, &compiled);
            assert!(d < 1e-10, "{} μ={mu}: {d}", h.name);
        }
    }
}

#[test]
fn eigenvalue_distance_propagates_nan() {
    let a = [(-0.5, 1.0), (-0.5, -1.0)];
    assert_eq!(eigenvalue_distance(&a, &a), 0.0);
    assert!(eigenvalue_distance(&a, &[(f64::NAN, 1.0), (-0.5, -1.0)]).is_nan());
    assert!(eigenvalue_distance(&[(f64::NAN, 0.0)], &a).is_nan());
}

#[test]
fn trim_errors_are_typed() {
    // a data set with no rotor speed cannot trim: NaN accelerations are
    // reported as a failure, never as convergence
    let mut broken = *data::find("lynx").expect("lynx");
    let i = data::index("Omega").expect("Omega");
    broken.values[i] = 0.0;
    let broken: &'static data::Helicopter = Box::leak(Box::new(broken));
    match trim(broken, 0.1) {
        Err(RotorError::NoConvergence { residual, .. }) => {
            assert!(residual.is_nan() || residual > 1e-8, "{residual}")
        }
        Err(RotorError::SingularJacobian { .. } | RotorError::Kernel { .. }) => {}
        other => panic!("{other:?}"),
    }
}

#[test]
fn cyclic_steps_pitch_and_roll_the_right_way() {
    for h in HELICOPTERS.iter() {
        let t = trim(h, 0.1).expect("trim");
        // forward cyclic: the disc tilts forward at once (a1 falls within a
        // few revolutions), then the helicopter pitches nose down (q < 0);
        // later the disc lags the pitching hub, so a1 relative to the
        // shaft need not stay below trim
        let early = |run: &[kanegen_scenarios::rotor::Sample], i: usize| -> (f64, f64) {
            let w = run.iter().filter(|s| s.t <= 0.15);
            let v: Vec<f64> = w.map(|s| s.q[i]).collect();
            (
                v.iter().copied().fold(f64::INFINITY, f64::min),
                v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            )
        };
        let run = step_response(h, &t, [0.0, 0.0, DEG, 0.0], 0.0, 0.5, 0.002).expect("flies");
        let end = run.last().expect("samples");
        assert!(end.u[4] < t.u[4], "{}: q {}", h.name, end.u[4]);
        assert!(early(&run, 7).0 < t.q[7] - 0.3 * DEG, "{}: a1", h.name);
        // right cyclic: the disc tilts right, the helicopter rolls right
        let run = step_response(h, &t, [0.0, DEG, 0.0, 0.0], 0.0, 0.5, 0.002).expect("flies");
        let end = run.last().expect("samples");
        assert!(end.u[3] > t.u[3], "{}: p {}", h.name, end.u[3]);
        assert!(early(&run, 8).1 > t.q[8] + 0.3 * DEG, "{}: b1", h.name);
    }
}
