//! Seed 001: the cascaded sliding-mode controller (eqs. 53–59) flies the
//! cobra and the Herbst manoeuvre on a hand-written rigid-body model of
//! the paper's Appendix A (tests/common) with the fighter aerodynamic
//! model, the actuators and ±10 % random aerodynamic uncertainty; the
//! controller's building blocks are checked against the plant.
//!
//! `cargo test -p kanegen-flight --release --test seed001_smc -- --nocapture`
//! prints the figures.
// test helpers expect: a failure is a test failure (the workspace lints
// deny expect outside `#[test]` functions)
#![allow(clippy::needless_range_loop, clippy::expect_used)]

mod common;

use common::*;
use kanegen_compare::{nan_max, nan_min};
use kanegen_flight::actuators::{ActuatorSetLimits, EffectorPositions};
use kanegen_flight::fighter_aero::{FighterAero, MassProperties, Propulsion, Trim};
use kanegen_flight::manoeuvres::{Cobra, Herbst, Reference};
use kanegen_flight::smc::{
    outer_model, wind_state, Allocation, Commands, ControlModel, Deflections, Smc, SmcConfig,
    SmcError, SmcGains, SmcVariant,
};

const DT: f64 = 0.002;

/// Trimmed level flight at Mach 0.6, 3000 m (`kanegen_loops::fighter::trim`).
fn trim() -> Trim {
    fighter::trim().expect("trim")
}

fn run(
    gains: SmcGains,
    variant: SmcVariant,
    allocation: Allocation,
    plant: &Aircraft,
    model: &ControlModel,
    reference: &dyn Fn(f64) -> Reference,
    duration: f64,
) -> Summary {
    let t = trim();
    let (s0, e0) = fighter::trimmed_start(&t);
    let mut cfg = SmcConfig::paper(gains, variant);
    cfg.allocation = allocation;
    let mut smc = Smc::new(cfg).expect("config");
    let samples = fly(plant, model, &mut smc, s0, e0, reference, duration, DT).expect("flight");
    summarise(&samples)
}

/// The paper's two manoeuvres.
#[derive(Clone, Copy)]
enum Manoeuvre {
    Cobra,
    Herbst,
}

/// The nominal SMC on the symmetric aircraft flying `manoeuvre` from the
/// trimmed start to 5 s past its end, with the pseudo-inverse and with the
/// redistributed allocation (in that order), each reported as
/// `"{name}, nominal SMC, {allocation}"` and within the actuator limits.
fn nominal_both_allocations(manoeuvre: Manoeuvre) -> [Summary; 2] {
    let t = trim();
    let (cobra, herbst) = (
        Cobra::paper(t.alpha, t.throttle),
        Herbst::paper(t.alpha, t.throttle),
    );
    let cobra_reference = |x| cobra.reference(x);
    let herbst_reference = |x| herbst.reference(x);
    let (name, gains, reference, duration): (_, _, &dyn Fn(f64) -> Reference, _) = match manoeuvre {
        Manoeuvre::Cobra => ("cobra", SmcGains::COBRA, &cobra_reference, cobra.end()),
        Manoeuvre::Herbst => ("Herbst", SmcGains::HERBST, &herbst_reference, herbst.end()),
    };
    let ac = Aircraft::uncertain(1, MassProperties::PAPER);
    let m = ControlModel::paper(MassProperties::PAPER);
    [
        (Allocation::PseudoInverse, "pseudo-inverse"),
        (Allocation::Redistributed, "redistributed"),
    ]
    .map(|(allocation, label)| {
        let s = run(
            gains,
            SmcVariant::Nominal,
            allocation,
            &ac,
            &m,
            reference,
            duration + 5.0,
        );
        report(&format!("{name}, nominal SMC, {label}"), &s);
        assert_limits(&s);
        s
    })
}

fn report(name: &str, s: &Summary) {
    println!(
        "{name}: max α {:.1}°, max θ (Euler) {:.1}°, max nose elevation {:.1}°, max |β| {:.2}°, \
         heading change {:.1}°, α error max {:.2}° rms {:.2}°, μ error max {:.2}°, min V {:.1} m/s, \
         Δh {:.0} m, max |δe| {:.1}°, |δa| {:.1}°, |δr| {:.1}°, |δp| {:.1}°, |δy| {:.1}°, \
         max rate/limit {:.3}, max position/limit {:.3}",
        s.max_alpha_deg,
        s.max_pitch_deg,
        s.max_nose_elevation_deg,
        s.max_abs_beta_deg,
        s.heading_change_deg,
        s.max_alpha_error_deg,
        s.rms_alpha_error_deg,
        s.max_mu_error_deg,
        s.min_airspeed,
        s.altitude_change,
        s.max_elevator_deg,
        s.max_aileron_deg,
        s.max_rudder_deg,
        s.max_pitch_vector_deg,
        s.max_yaw_vector_deg,
        s.max_rate_fraction,
        s.max_position_fraction,
    );
}

fn assert_limits(s: &Summary) {
    assert!(
        s.max_rate_fraction <= 1.0 + 1e-9,
        "rate limit exceeded: {}",
        s.max_rate_fraction
    );
    assert!(
        s.max_position_fraction <= 1.0 + 1e-9,
        "position limit exceeded: {}",
        s.max_position_fraction
    );
}

#[test]
fn time_scale_separation_from_the_gains() {
    // Eqs. 61–62: τ = 2/(k + k′/b); the paper: outer ≈ 0.97 s (α, Herbst)
    // and ≈ 0.99 s (β–μ), inner ≈ 0.1 s (q) and ≈ 0.07 s (p, r), actuator
    // ≈ 0.02 s.
    let actuator = ActuatorSetLimits::PAPER.elevator.time_constant();
    for (name, g) in [("cobra", SmcGains::COBRA), ("Herbst", SmcGains::HERBST)] {
        let tc = g.time_constants();
        println!(
            "{name}: outer τ (α, β, μ) = {:.3?} s, inner τ (p, q, r) = {:.4?} s, actuator τ = {actuator} s; \
             outer poles {:?}, inner poles {:?}",
            tc.outer, tc.inner, tc.outer_poles, tc.inner_poles
        );
        let slowest_inner = tc.inner.iter().cloned().fold(0.0, nan_max);
        let fastest_outer = tc.outer.iter().cloned().fold(f64::MAX, nan_min);
        assert!(
            fastest_outer / slowest_inner > 9.5,
            "outer/inner separation"
        );
        let fastest_inner = tc.inner.iter().cloned().fold(f64::MAX, nan_min);
        assert!(fastest_inner / actuator > 3.0, "inner/actuator separation");
    }
    let h = SmcGains::HERBST.time_constants();
    assert!((h.outer[0] - 0.97).abs() < 0.01, "{}", h.outer[0]);
    assert!((h.outer[1] - 0.99).abs() < 0.01 && (h.outer[2] - 0.99).abs() < 0.01);
    assert!((h.inner[1] - 0.10).abs() < 0.001);
    assert!((h.inner[0] - 0.07).abs() < 0.005 && (h.inner[2] - 0.07).abs() < 0.005);
    // The poles are −k and −k′/b.
    assert!(
        (h.outer_poles[0][0] + 0.05).abs() < 1e-12 && (h.outer_poles[0][1] + 2.0).abs() < 1e-12
    );
}

fn sample_state(k: usize) -> (State, EffectorPositions) {
    // A few states across the envelope: α from 5° to 80°, sideslip, rates,
    // bank, deflections.
    let f = k as f64;
    let alpha = (5.0 + 15.0 * f) * DEG;
    let beta = (3.0 - 2.0 * f) * DEG;
    let v = 90.0 + 20.0 * f;
    let s = State {
        v: [
            v * alpha.cos() * beta.cos(),
            v * beta.sin(),
            v * alpha.sin() * beta.cos(),
        ],
        w: [0.3 - 0.1 * f, 0.4 * (f - 2.0) / 2.0, -0.2 + 0.07 * f],
        quat: quat_from_euler((20.0 - 10.0 * f) * DEG, (10.0 + 12.0 * f) * DEG, 0.3 * f),
        pos: [0.0, 0.0, -3000.0 - 100.0 * f],
    };
    let e = EffectorPositions {
        elevator: (-5.0 + 2.0 * f) * DEG,
        aileron: (3.0 - f) * DEG,
        rudder: (2.0 * f - 4.0) * DEG,
        pitch_vector: (-4.0 + f) * DEG,
        yaw_vector: (1.0 - f) * DEG,
        throttle: 0.3 + 0.1 * f,
    };
    (s, e)
}

/// The controller's ȧ = A ω + F_a against a finite difference of the
/// plant's (α, β, μ), for the symmetric aircraft (Nominal) and, with a CG
/// offset, in the shifted-CG frame (Accurate, exact by eq. 63–64).
#[test]
fn outer_loop_kinematics_match_the_plant() {
    let store = [0.0, -1.76, 0.45];
    let asymmetric = MassProperties::PAPER.with_point_mass(-900.0, store);
    for (variant, mass) in [
        (SmcVariant::Nominal, MassProperties::PAPER),
        (SmcVariant::Accurate, asymmetric),
    ] {
        let ac = Aircraft {
            aero: FighterAero::PAPER,
            propulsion: Propulsion::PAPER,
            mass,
        };
        let m = ControlModel::paper(mass);
        for k in 0..5 {
            let (s, e) = sample_state(k);
            let meas = measurements(&s, &e);
            let om = outer_model(variant, &meas, &m).expect("outer model");
            let predicted = om.rates(&s.w);
            let h = 1e-4;
            let angles = |st: &State| {
                let r = if variant == SmcVariant::Accurate {
                    mass.cg
                } else {
                    [0.0; 3]
                };
                let wr = cross(&st.w, &r);
                let v = [st.v[0] + wr[0], st.v[1] + wr[1], st.v[2] + wr[2]];
                let w = wind_state(&v, &st.down()).expect("wind");
                [w.alpha, w.beta, w.mu]
            };
            let plus = angles(&rk4(&ac, &s, &e, h));
            let minus = angles(&rk4(&ac, &s, &e, -h));
            for i in 0..3 {
                let fd = (plus[i] - minus[i]) / (2.0 * h);
                assert!(
                    (fd - predicted[i]).abs() < 1e-5 * (1.0 + fd.abs()),
                    "{variant:?} state {k} channel {i}: finite difference {fd}, model {}",
                    predicted[i]
                );
            }
        }
    }
}

fn step_once(variant: SmcVariant, mass: MassProperties) -> (Deflections, Smc) {
    let (s, e) = sample_state(1);
    let meas = measurements(&s, &e);
    let cmd = Commands {
        alpha: 25.0 * DEG,
        mu: 5.0 * DEG,
        alpha_dot: 0.1,
        ..Commands::default()
    };
    let mut smc = Smc::new(SmcConfig::paper(SmcGains::HERBST, variant)).expect("config");
    let d = smc
        .step(&meas, &cmd, &ControlModel::paper(mass), DT)
        .expect("step");
    (d, smc)
}

#[test]
fn variants_coincide_without_a_cg_offset_and_differ_with_one() {
    let (n, _) = step_once(SmcVariant::Nominal, MassProperties::PAPER);
    let (a, _) = step_once(SmcVariant::AdHoc, MassProperties::PAPER);
    let (c, _) = step_once(SmcVariant::Accurate, MassProperties::PAPER);
    for (x, y) in n
        .to_array()
        .iter()
        .zip(a.to_array().iter())
        .chain(n.to_array().iter().zip(c.to_array().iter()))
    {
        assert!((x - y).abs() < 1e-12, "{n:?} {a:?} {c:?}");
    }
    // With the remaining store: the ad-hoc demand differs from the nominal
    // one by exactly the gravity moment r_cg × m g (same frame, same α).
    let mass = MassProperties::PAPER.with_point_mass(-900.0, [0.0, -1.76, 0.45]);
    let (_, sn) = step_once(SmcVariant::Nominal, mass);
    let (_, sa) = step_once(SmcVariant::AdHoc, mass);
    let (s, _) = sample_state(1);
    let g = kanegen_flight::atmosphere::us1976(s.altitude())
        .unwrap()
        .gravity_m_s2;
    let d = s.down();
    let weight = [
        mass.mass * g * d[0],
        mass.mass * g * d[1],
        mass.mass * g * d[2],
    ];
    let rg = cross(&mass.cg, &weight);
    for i in 0..3 {
        let diff = sn.diagnostics().moment_demand[i] - sa.diagnostics().moment_demand[i];
        assert!(
            (diff - rg[i]).abs() < 1e-6 * (1.0 + rg[i].abs()),
            "{i}: {diff} vs {}",
            rg[i]
        );
    }
    // The accurate variant works in the CG frame: its α differs from o's.
    let (_, sc) = step_once(SmcVariant::Accurate, mass);
    assert!((sc.diagnostics().wind.alpha - sn.diagnostics().wind.alpha).abs() > 1e-6);
}

#[test]
fn allocation_meets_the_moment_demand_when_unconstrained() {
    let (_, smc) = step_once(SmcVariant::Nominal, MassProperties::PAPER);
    let d = smc.diagnostics();
    for i in 0..3 {
        let produced: f64 = (0..5)
            .map(|k| d.effectiveness[i][k] * d.unconstrained[k])
            .sum();
        assert!(
            (produced - d.moment_demand[i]).abs() < 1e-6 * (1.0 + d.moment_demand[i].abs()),
            "{i}: {produced} vs {}",
            d.moment_demand[i]
        );
    }
}

#[test]
fn bad_inputs_are_errors_and_leave_the_state_alone() {
    let (s, e) = sample_state(1);
    let good = measurements(&s, &e);
    let m = ControlModel::paper(MassProperties::PAPER);
    let mut smc = Smc::new(SmcConfig::paper(SmcGains::COBRA, SmcVariant::Nominal)).unwrap();
    smc.step(&good, &Commands::default(), &m, DT).unwrap();
    let before = smc;
    let mut bad = good;
    bad.rates[1] = f64::NAN;
    assert_eq!(
        smc.step(&bad, &Commands::default(), &m, DT),
        Err(SmcError::NonFinite)
    );
    assert_eq!(
        smc.step(&good, &Commands::default(), &m, 0.0),
        Err(SmcError::NonPositiveStep)
    );
    let mut slow = good;
    slow.velocity = [0.1, 0.0, 0.0];
    assert_eq!(
        smc.step(&slow, &Commands::default(), &m, DT),
        Err(SmcError::LowAirspeed)
    );
    let mut high = good;
    high.altitude = 90_000.0;
    assert!(matches!(
        smc.step(&high, &Commands::default(), &m, DT),
        Err(SmcError::Atmosphere(_))
    ));
    assert_eq!(smc, before);
    let mut cfg = SmcConfig::paper(SmcGains::COBRA, SmcVariant::Nominal);
    cfg.gains.boundary = 0.0;
    assert_eq!(Smc::new(cfg), Err(SmcError::InvalidConfig));
}

#[test]
fn nominal_cobra() {
    let [pinv, redis] = nominal_both_allocations(Manoeuvre::Cobra);
    for s in [&pinv, &redis] {
        assert!(s.max_alpha_deg > 75.0, "α reached {}", s.max_alpha_deg);
        assert!(s.max_nose_elevation_deg > 90.0, "the nose passes vertical");
        assert!(s.max_abs_beta_deg < 1e-6, "symmetric aircraft: no sideslip");
        assert!(s.heading_change_deg.abs() < 1e-6);
    }
    assert!(pinv.max_alpha_error_deg < 10.0 && pinv.rms_alpha_error_deg < 2.0);
    assert!(redis.max_alpha_error_deg < 5.0 && redis.rms_alpha_error_deg < 1.0);
}

#[test]
fn nominal_herbst() {
    let [pinv, redis] = nominal_both_allocations(Manoeuvre::Herbst);
    for s in [&pinv, &redis] {
        assert!(
            s.max_alpha_error_deg < 2.0,
            "α error {}",
            s.max_alpha_error_deg
        );
        // the bank to 150° in 4 s saturates the aileron and yaw vectoring
        // (position limit reached): μ lags by up to ~10°
        assert!(s.max_mu_error_deg < 12.0, "μ error {}", s.max_mu_error_deg);
        assert!(s.max_abs_beta_deg < 8.0, "β {}", s.max_abs_beta_deg);
        // the paper's Fig. 5: the flight direction reversed, 180° ± 10°
        assert!(
            (s.heading_change_deg - 180.0).abs() < 10.0,
            "heading change {}",
            s.heading_change_deg
        );
    }
}

/// §3.3–3.4: the port store is gone (900 kg at y = −1.76 m, z = 0.45 m),
/// so the CG sits 6.9 cm to starboard; the nominal SMC is designed on the
/// symmetric aircraft, the ad-hoc and accurate ones know the new mass
/// properties. (The impulsive ejection itself, eq. 52, is not modelled:
/// the aircraft starts asymmetric.)
#[test]
fn cobra_after_store_release() {
    let t = trim();
    let cobra = Cobra::paper(t.alpha, t.throttle);
    let mass = MassProperties::PAPER.with_point_mass(-900.0, [0.0, -1.76, 0.45]);
    println!("CG after release: {:?} m", mass.cg);
    let ac = Aircraft::uncertain(1, mass);
    let end = cobra.end() + 5.0;
    let mut out = Vec::new();
    for (variant, m) in [
        (
            SmcVariant::Nominal,
            ControlModel::paper(MassProperties::PAPER),
        ),
        (SmcVariant::AdHoc, ControlModel::paper(mass)),
        (SmcVariant::Accurate, ControlModel::paper(mass)),
    ] {
        let s = run(
            SmcGains::COBRA,
            variant,
            Allocation::PseudoInverse,
            &ac,
            &m,
            &|x| cobra.reference(x),
            end,
        );
        report(&format!("cobra with the CG offset, {variant:?} SMC"), &s);
        assert_limits(&s);
        out.push(s);
    }
    let (nominal, accurate) = (&out[0], &out[2]);
    assert!(accurate.max_abs_beta_deg <= nominal.max_abs_beta_deg + 1e-9);
    assert!(accurate.heading_change_deg.abs() <= nominal.heading_change_deg.abs() + 1e-9);
}
