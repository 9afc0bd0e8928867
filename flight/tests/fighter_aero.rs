//! The seed 001 fighter model: the tables against the NASA TP-1538 values
//! they were reduced from, symmetry, linearity in the deflections, the
//! reference transfer, the uncertainty multipliers, thrust vectoring, mass
//! properties and the level-flight trim at Mach 0.6, 3000 m (US 1976).
// test helpers expect: a failure is a test failure (the workspace lints
// deny expect outside `#[test]` functions)
#![allow(clippy::needless_range_loop, clippy::expect_used)]

use kanegen_flight::atmosphere::us1976;
use kanegen_flight::fighter_aero::{
    trim_level_flight, AeroState, AeroUncertainty, FighterAero, FighterAeroError, MassProperties,
    Propulsion, Surfaces, TrimError,
};

const DEG: f64 = std::f64::consts::PI / 180.0;

fn state(alpha_deg: f64, beta_deg: f64) -> AeroState {
    AeroState {
        alpha: alpha_deg * DEG,
        beta: beta_deg * DEG,
        airspeed: 150.0,
        rates: [0.0; 3],
        alpha_dot: 0.0,
    }
}

fn at(alpha_deg: f64, beta_deg: f64, s: &Surfaces) -> kanegen_flight::fighter_aero::Coefficients {
    FighterAero::PAPER
        .coefficients(&state(alpha_deg, beta_deg), s)
        .expect("coefficients")
}

#[test]
fn breakpoints_reproduce_the_source_data() {
    let zero = Surfaces::default();
    // TP-1538 (UMN tables), β = 0, δh = 0: C_Z(0°) = −0.025, C_Z(40°) =
    // −2.328, C_X(30°) = 0.1536, C_m(90°) = −0.6184 + ΔC_m 0.06.
    assert!((at(0.0, 0.0, &zero).c_z + 0.025).abs() < 1e-12);
    assert!((at(40.0, 0.0, &zero).c_z + 2.328).abs() < 1e-12);
    assert!((at(30.0, 0.0, &zero).c_x - 0.1536).abs() < 1e-12);
    assert!((at(90.0, 0.0, &zero).c_m + 0.5584).abs() < 1e-12);
    // Sideslip: C_Y at α = 0, β = 10° is (−0.2172 − 0.1976)/2; C_n at
    // α = 40°, β = 10° is (−0.0586 − 0.036)/2 (directionally unstable).
    assert!((at(0.0, 10.0, &zero).c_y + 0.5 * (0.2172 + 0.1976)).abs() < 1e-12);
    assert!((at(40.0, 10.0, &zero).c_n + 0.5 * (0.0586 + 0.036)).abs() < 1e-12);
    // Rudder at α = 0: (C_n(δr = 30°) − C_n) / 30° = (−0.0445 − 0.0006)/30 per degree.
    let d = FighterAero::PAPER.control_derivatives(0.0, 0.0);
    // (the tables keep six significant digits)
    assert!((d.cn_dr - (-0.0445 - 0.0006) / (30.0 * DEG)).abs() < 1e-6);
    // Interpolation halfway between breakpoints.
    let mid = at(62.5, 0.0, &zero).c_z;
    assert!((mid - (-2.208 + 0.25 * (-2.134 + 2.208))).abs() < 1e-12);
}

#[test]
fn symmetric_and_antisymmetric_in_sideslip() {
    let zero = Surfaces::default();
    for alpha in [-10.0, 0.0, 12.0, 37.0, 55.0, 75.0, 90.0] {
        let c0 = at(alpha, 0.0, &zero);
        assert_eq!((c0.c_y, c0.c_l, c0.c_n), (0.0, 0.0, 0.0), "α = {alpha}");
        for beta in [3.0, 7.0, 15.0, 27.0] {
            let p = at(alpha, beta, &zero);
            let m = at(alpha, -beta, &zero);
            assert!((p.c_y + m.c_y).abs() < 1e-15 && (p.c_l + m.c_l).abs() < 1e-15);
            assert!((p.c_n + m.c_n).abs() < 1e-15);
            assert!((p.c_x - m.c_x).abs() < 1e-15 && (p.c_z - m.c_z).abs() < 1e-15);
            assert!((p.c_m - m.c_m).abs() < 1e-15);
        }
    }
}

#[test]
fn linear_in_the_deflections_with_the_published_signs() {
    let aero = FighterAero::PAPER;
    for alpha in [0.0, 20.0, 45.0, 80.0] {
        let s = state(alpha, 5.0);
        let zero = aero.coefficients(&s, &Surfaces::default()).unwrap();
        let defl = Surfaces {
            elevator: 7.0 * DEG,
            aileron: -4.0 * DEG,
            rudder: 9.0 * DEG,
        };
        let c = aero.coefficients(&s, &defl).unwrap();
        let d = aero.control_derivatives(s.alpha, s.beta);
        let de = defl.elevator;
        let (da, dr) = (defl.aileron, defl.rudder);
        assert!((c.c_x - zero.c_x - d.cx_de * de).abs() < 1e-12);
        assert!((c.c_z - zero.c_z - d.cz_de * de).abs() < 1e-12);
        assert!((c.c_m - zero.c_m - d.cm_de * de).abs() < 1e-12);
        assert!((c.c_y - zero.c_y - d.cy_da * da - d.cy_dr * dr).abs() < 1e-12);
        assert!((c.c_l - zero.c_l - d.cl_da * da - d.cl_dr * dr).abs() < 1e-12);
        assert!((c.c_n - zero.c_n - d.cn_da * da - d.cn_dr * dr).abs() < 1e-12);
    }
    // Positive deflection, negative moment (at low α, where the data is
    // unambiguous).
    let d = aero.control_derivatives(5.0 * DEG, 0.0);
    assert!(d.cm_de < 0.0 && d.cl_da < 0.0 && d.cn_dr < 0.0 && d.cz_de < 0.0);
}

#[test]
fn reference_transfer_and_rates() {
    let base = FighterAero::PAPER;
    let moved = FighterAero {
        reference_shift: 0.05,
        ..base
    };
    let s = AeroState {
        rates: [0.2, -0.3, 0.1],
        ..state(25.0, 6.0)
    };
    let defl = Surfaces {
        elevator: -3.0 * DEG,
        aileron: 2.0 * DEG,
        rudder: -5.0 * DEG,
    };
    let a = base.coefficients(&s, &defl).unwrap();
    let b = moved.coefficients(&s, &defl).unwrap();
    let g = base.geometry;
    assert!((b.c_m - a.c_m - 0.05 * a.c_z).abs() < 1e-12);
    assert!((b.c_n - a.c_n + 0.05 * g.c_ref / g.b_ref * a.c_y).abs() < 1e-12);
    assert_eq!((a.c_x, a.c_y, a.c_z, a.c_l), (b.c_x, b.c_y, b.c_z, b.c_l));
    // Pitch damping acts with q̂ = q c̄ / 2V.
    let still = base.coefficients(&state(25.0, 6.0), &defl).unwrap();
    assert!(a.c_m > still.c_m, "negative q with C_m,q < 0 raises C_m");
}

#[test]
fn inputs_saturate_or_fail() {
    let zero = Surfaces::default();
    let close = |a: kanegen_flight::fighter_aero::Coefficients,
                 b: kanegen_flight::fighter_aero::Coefficients| {
        let d = [
            a.c_x - b.c_x,
            a.c_y - b.c_y,
            a.c_z - b.c_z,
            a.c_l - b.c_l,
            a.c_m - b.c_m,
            a.c_n - b.c_n,
        ];
        d.iter().all(|x| x.abs() < 1e-12)
    };
    assert!(close(at(95.0, 0.0, &zero), at(90.0, 0.0, &zero)));
    assert!(close(at(-30.0, 0.0, &zero), at(-10.0, 0.0, &zero)));
    assert!(close(at(20.0, 40.0, &zero), at(20.0, 30.0, &zero)));
    let aero = FighterAero::PAPER;
    let mut s = state(10.0, 0.0);
    s.airspeed = 0.0;
    assert_eq!(
        aero.coefficients(&s, &zero),
        Err(FighterAeroError::NonPositiveAirspeed)
    );
    s.airspeed = 100.0;
    s.rates[2] = f64::NAN;
    assert_eq!(
        aero.coefficients(&s, &zero),
        Err(FighterAeroError::NonFinite)
    );
}

#[test]
fn uncertainty_multipliers() {
    let u = AeroUncertainty::random(7, 0.10);
    let all: Vec<f64> = u
        .static_terms
        .iter()
        .chain(u.damping.iter())
        .chain(u.control.iter())
        .copied()
        .collect();
    assert!(all.iter().all(|m| (0.9..=1.1).contains(m)), "{all:?}");
    assert!(
        all.iter().any(|m| (m - 1.0).abs() > 0.01),
        "not all nominal"
    );
    assert_eq!(u, AeroUncertainty::random(7, 0.10), "deterministic");
    assert_ne!(u, AeroUncertainty::random(8, 0.10));
    let mut samples = [0.0; 18];
    samples[4] = 1.0; // static C_m
    samples[16] = -2.0; // control C_m, clamped to −1
    let v = AeroUncertainty::from_samples(&samples, 0.1);
    assert!((v.static_terms[4] - 1.1).abs() < 1e-15 && (v.control[4] - 0.9).abs() < 1e-15);
    let scaled = FighterAero::PAPER.with_uncertainty(v);
    let s = state(30.0, 0.0);
    let e = Surfaces {
        elevator: 0.1,
        ..Surfaces::default()
    };
    let c0 = FighterAero::PAPER
        .coefficients(&s, &Surfaces::default())
        .unwrap();
    let c1 = scaled.coefficients(&s, &Surfaces::default()).unwrap();
    assert!((c1.c_m - 1.1 * c0.c_m).abs() < 1e-12, "static C_m scaled");
    let d0 = FighterAero::PAPER.coefficients(&s, &e).unwrap().c_m - c0.c_m;
    let d1 = scaled.coefficients(&s, &e).unwrap().c_m - c1.c_m;
    assert!((d1 - 0.9 * d0).abs() < 1e-12, "control C_m scaled");
}

#[test]
fn thrust_and_vectoring() {
    let p = Propulsion::PAPER;
    let atm = us1976(0.0).unwrap();
    // two AL-31FP-class engines, 12 500 kgf each with afterburner
    assert!((p.max_thrust(&atm, 0.0) - 2.0 * 12_500.0 * 9.80665).abs() < 500.0);
    let t = p.thrust(0.5, &atm, 0.0);
    assert!((t - 0.5 * p.max_thrust(&atm, 0.0)).abs() < 1e-6);
    assert_eq!(p.thrust(1.5, &atm, 0.0), p.thrust(1.0, &atm, 0.0));
    let high = us1976(3000.0).unwrap();
    assert!(p.max_thrust(&high, 0.6) < p.max_thrust(&atm, 0.6));
    let pitch = p.loads(t, 10.0 * DEG, 0.0);
    assert!(pitch.moment[1] < 0.0, "δp > 0 pitches the nose down");
    assert!((pitch.moment[1] + 6.0 * t * (10.0 * DEG).sin()).abs() < 1e-6);
    let yaw = p.loads(t, 0.0, 10.0 * DEG);
    assert!(yaw.moment[2] < 0.0, "δy > 0 yaws the nose left");
    let f = p.loads(t, 12.0 * DEG, -7.0 * DEG).force;
    assert!(((f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt() - t).abs() < 1e-6);
}

#[test]
fn mass_properties() {
    let base = MassProperties::PAPER;
    let r = [0.0, -1.76, 0.45];
    let after = base.with_point_mass(-900.0, r);
    assert!((after.mass - 23_100.0).abs() < 1e-9);
    assert!((after.cg[1] - 900.0 * 1.76 / 23_100.0).abs() < 1e-12);
    let back = after.with_point_mass(900.0, r);
    for i in 0..3 {
        assert!(back.cg[i].abs() < 1e-15);
        for j in 0..3 {
            assert!((back.inertia[i][j] - base.inertia[i][j]).abs() < 1e-6);
        }
    }
    // Parallel axes: I_o = I_cg + m (|r|² E − r rᵀ).
    let icg = after.inertia_about_cg();
    let c = after.cg;
    let r2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    assert!((after.inertia[0][0] - icg[0][0] - after.mass * (r2 - c[0] * c[0])).abs() < 1e-6);
    assert!((after.inertia[1][2] - icg[1][2] + after.mass * c[1] * c[2]).abs() < 1e-6);
}

#[test]
fn trim_at_mach_0_6_and_3000_m() {
    let aero = FighterAero::PAPER;
    let prop = Propulsion::PAPER;
    let mass = MassProperties::PAPER;
    let t = trim_level_flight(&aero, &prop, &mass, 3000.0, 0.6, 25.0 * DEG).expect("trim");
    println!(
        "trim at Mach 0.6, 3000 m: α = {:.3}°, δe = {:.3}°, throttle = {:.4} (thrust {:.0} N), V = {:.2} m/s, q̄ = {:.0} Pa",
        t.alpha / DEG,
        t.elevator / DEG,
        t.throttle,
        t.thrust,
        t.airspeed,
        t.dynamic_pressure
    );
    assert!((t.airspeed - 0.6 * 328.58).abs() < 0.1);
    assert!(t.alpha > 3.0 * DEG && t.alpha < 8.0 * DEG);
    assert!(t.elevator.abs() < 10.0 * DEG);
    assert!(t.throttle > 0.05 && t.throttle < 0.5);
    // The three equations hold.
    let s = AeroState {
        alpha: t.alpha,
        beta: 0.0,
        airspeed: t.airspeed,
        rates: [0.0; 3],
        alpha_dot: 0.0,
    };
    let surf = Surfaces {
        elevator: t.elevator,
        ..Surfaces::default()
    };
    let l = aero.loads(&s, &surf, t.dynamic_pressure).unwrap();
    let w = mass.mass * t.atmosphere.gravity_m_s2;
    assert!((l.force[0] + t.thrust - w * t.alpha.sin()).abs() < 1e-6 * w);
    assert!((l.force[2] + w * t.alpha.cos()).abs() < 1e-6 * w);
    assert!(l.moment[1].abs() < 1e-6 * w);
    // Too slow: no trim below 30°; out of the atmosphere: an error.
    assert_eq!(
        trim_level_flight(&aero, &prop, &mass, 3000.0, 0.1, 25.0 * DEG),
        Err(TrimError::NoSolution)
    );
    assert!(matches!(
        trim_level_flight(&aero, &prop, &mass, -10.0, 0.6, 25.0 * DEG),
        Err(TrimError::Atmosphere(_))
    ));
    assert!(matches!(
        trim_level_flight(&aero, &prop, &mass, 3000.0, 0.6, 1.0 * DEG),
        Err(TrimError::ElevatorOutOfRange { .. })
    ));
}
