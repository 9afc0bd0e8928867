//! Seed 001's variable-mass aircraft (`models/src/aircraft_ejection.rs`,
//! the extended Kane equations) against the hand-written references of
//! `reference::ejection` (the paper's eq. 49 transcribed, an independent
//! Newton–Euler derivation, eqs. 45–47 and 52) and Appendix A:
//!
//! - u̇ at 1000 random states, mass properties and ejections, 1e-10 relative;
//! - with r_cg = 0 and ṁ = 0, Appendix A's standard equations;
//! - the mass-property rates (eqs. 45–47) and the discrete-ejection jump
//!   (eq. 52);
//! - conservation of the linear and angular momentum of airframe plus
//!   ejected mass through a discrete and through a continuous ejection,
//!   integrating the generated model with its mass properties,
//!   `rhs_with_mass`;
//! - the shifted-CG formulation (§3.4) on the same motion.
//!
//! The references take the state with 3-2-1 Euler angles
//! `[x, y, z, φ, θ, ψ, u, v, w, p, q, r]`; the kernels' attitude is the
//! Euler parameters, mapped from (and, after an integration, back to) the
//! angles by `reference::attitude`.

use kanegen_compare::{rel_err, worst_rel_err, Worst};
use kanegen_kernels::aircraft_ejection::{
    impulse_response, inputs, mass_property_rates as rates, params, rhs_with_mass, udot,
};
use kanegen_loops::integrate::rk4_infallible;
use kanegen_tests::reference::attitude;
use kanegen_tests::reference::ejection::{
    self as ej, accelerations_eq49, accelerations_newton_euler, stack, Loads, MassProperties, Port,
};
use kanegen_tests::reference::rigid_body::{body_accelerations, gravity_body};
use kanegen_tests::reference::TestRng;
use kanegen_tests::{by_slot, error_floor};

const G: f64 = 9.80665;

/// Mass, mass centre and inertia about o (products ∫xy dm, entering the
/// tensor with a minus sign) in the kernels' order: the first ten
/// parameters, and the outputs of `mass_property_rates` for their rates.
fn mass_slots(m: f64, cg: [f64; 3], i: &[[f64; 3]; 3]) -> [f64; 10] {
    assert_eq!((params::M, params::IXZ), (0, 9));
    assert_eq!((rates::AIRFRAME_M_DOT, rates::AIRFRAME_IXZ_DOT), (0, 9));
    let [x, y, z] = cg;
    [
        m, x, y, z, i[0][0], i[1][1], i[2][2], -i[0][1], -i[1][2], -i[0][2],
    ]
}

fn kernel_params(mp: &MassProperties, port: &Port, g: f64) -> [f64; params::LEN] {
    let mut p = by_slot(&[
        (params::XE, port.r_e[0]),
        (params::YE, port.r_e[1]),
        (params::ZE, port.r_e[2]),
        (params::G, g),
    ]);
    p[..10].copy_from_slice(&mass_slots(mp.m, mp.cg, &mp.inertia_o));
    p
}

fn kernel_inputs(
    force: [f64; 3],
    moment: [f64; 3],
    port: &Port,
    mdot: f64,
    dm: f64,
) -> [f64; inputs::LEN] {
    by_slot(&[
        (inputs::X, force[0]),
        (inputs::Y, force[1]),
        (inputs::Z, force[2]),
        (inputs::L, moment[0]),
        (inputs::M, moment[1]),
        (inputs::N, moment[2]),
        (inputs::MDOT, mdot),
        (inputs::VRX, port.v_rel[0]),
        (inputs::VRY, port.v_rel[1]),
        (inputs::VRZ, port.v_rel[2]),
        (inputs::DM, dm),
    ])
}

/// The kernels' coordinates (position, Euler parameters) and speeds of a
/// reference state (position, 3-2-1 Euler angles, speeds).
fn split(s: &[f64; 12]) -> ([f64; 7], [f64; 6]) {
    let [x, y, z, phi, theta, psi, u, v, w, p, q, r] = *s;
    let [e0, e1, e2, e3] = attitude::quaternion([phi, theta, psi]);
    ([x, y, z, e0, e1, e2, e3], [u, v, w, p, q, r])
}

/// The generated u̇ at state `s` with body-axis loads and ejection rate
/// `mdot` (no discrete jump).
fn generated_udot(
    mp: &MassProperties,
    s: &[f64; 12],
    port: &Port,
    force: [f64; 3],
    moment: [f64; 3],
    mdot: f64,
) -> [f64; 6] {
    let (q, u) = split(s);
    udot(
        0.0,
        &q,
        &u,
        &kernel_params(mp, port, G),
        &[],
        &kernel_inputs(force, moment, port, mdot, 0.0),
    )
    .expect("positive definite")
}

/// Random body-axis force and moment at aircraft scale (N, N m).
fn random_loads(rng: &mut TestRng) -> ([f64; 3], [f64; 3]) {
    let force = [
        rng.uniform(-1e5, 1e5),
        rng.uniform(-3e4, 3e4),
        rng.uniform(-3e5, 3e5),
    ];
    let moment = [
        rng.uniform(-1e5, 1e5),
        rng.uniform(-3e5, 3e5),
        rng.uniform(-1e5, 1e5),
    ];
    (force, moment)
}

/// Random physically valid mass properties: a principal-axis body at a
/// random CG plus point masses (so products of inertia appear).
fn random_mass(rng: &mut TestRng) -> MassProperties {
    let mut points = vec![(
        rng.uniform(5e3, 2e4),
        [
            rng.uniform(-0.5, 0.5),
            rng.uniform(-0.3, 0.3),
            rng.uniform(-0.3, 0.3),
        ],
    )];
    for _ in 0..3 {
        points.push((
            rng.uniform(100.0, 1500.0),
            [
                rng.uniform(-5.0, 5.0),
                rng.uniform(-4.0, 4.0),
                rng.uniform(-1.0, 1.0),
            ],
        ));
    }
    let mut mp = MassProperties::from_point_masses(&points);
    // the airframe's own distributed inertia (about o, positive definite)
    let own = [
        rng.uniform(2e4, 4e4),
        rng.uniform(1e5, 3e5),
        rng.uniform(1e5, 3e5),
    ];
    for (k, x) in own.iter().enumerate() {
        mp.inertia_o[k][k] += x;
    }
    mp
}

fn random_state(rng: &mut TestRng) -> [f64; 12] {
    std::array::from_fn(|i| match i {
        0..=2 => rng.uniform(-1e3, 1e3),
        4 => rng.uniform(-1.4, 1.4),
        3 | 5 => rng.uniform(-3.0, 3.0),
        6 => rng.uniform(50.0, 250.0),
        7 | 8 => rng.uniform(-30.0, 30.0),
        _ => rng.uniform(-1.5, 1.5),
    })
}

/// A port within the airframe, ejecting forward (±150 m/s) and sideways.
fn random_port(rng: &mut TestRng) -> Port {
    Port {
        r_e: [
            rng.uniform(-3.0, 3.0),
            rng.uniform(-3.0, 3.0),
            rng.uniform(-1.0, 1.0),
        ],
        v_rel: [
            rng.uniform(-150.0, 150.0),
            rng.uniform(-20.0, 20.0),
            rng.uniform(-20.0, 20.0),
        ],
    }
}

/// One random case: mass properties, state, port, ejection rate and loads.
struct Case {
    mp: MassProperties,
    s: [f64; 12],
    port: Port,
    mdot: f64,
    force: [f64; 3],
    moment: [f64; 3],
}

fn random_case(rng: &mut TestRng) -> Case {
    let mp = random_mass(rng);
    let s = random_state(rng);
    let port = random_port(rng);
    let mdot = rng.uniform(-500.0, 0.0);
    let (force, moment) = random_loads(rng);
    Case {
        mp,
        s,
        port,
        mdot,
        force,
        moment,
    }
}

/// Calls `each` on `n` random cases from a generator seeded `seed`, with
/// the generator for what else `each` draws after its case.
fn for_random_cases(seed: u64, n: usize, mut each: impl FnMut(&mut TestRng, Case)) {
    let mut rng = TestRng::new(seed);
    for _ in 0..n {
        let c = random_case(&mut rng);
        each(&mut rng, c);
    }
}

#[test]
fn matches_eq49_and_newton_euler_at_1000_random_states() {
    let (mut worst49, mut worst_ne) = (Worst::located(), Worst::located());
    for_random_cases(0x5eed_0001, 1000, |_, c| {
        let got = generated_udot(&c.mp, &c.s, &c.port, c.force, c.moment, c.mdot);
        let loads = Loads::new(c.port, c.mdot, c.force, c.moment, G);
        let a49 = accelerations_eq49(&c.mp, &c.s, &loads);
        let ane = accelerations_newton_euler(&c.mp, &c.s, &loads);
        let scale = error_floor(&a49, 0.0);
        worst49.merge(worst_rel_err(&got, &a49, scale));
        worst_ne.merge(worst_rel_err(&got, &ane, scale));
    });
    println!(
        "aircraft_ejection u̇: vs eq. (49) {worst49}, vs Newton–Euler {worst_ne} (1000 states)"
    );
    worst49.assert_within(1e-10, "u̇ vs eq. (49)");
    worst_ne.assert_within(1e-10, "u̇ vs Newton–Euler");
}

#[test]
fn reduces_to_appendix_a_without_offset_or_ejection() {
    let mut worst = Worst::located();
    for_random_cases(0x5eed_0002, 500, |_, c| {
        let mut mp = c.mp;
        mp.inertia_o = mp.inertia_cg();
        mp.cg = [0.0; 3];
        let port = Port {
            r_e: [1.0, -2.0, 0.5],
            v_rel: [100.0, 0.0, 10.0],
        };
        let got = generated_udot(&mp, &c.s, &port, c.force, c.moment, 0.0);
        let [_, _, _, phi, theta, _, u, v, w, p, q, r] = c.s;
        let grav = gravity_body(phi, theta, mp.m * G);
        let total: [f64; 3] = std::array::from_fn(|k| c.force[k] + grav[k]);
        let (vdot, wdot) = body_accelerations(
            &mp.rigid_body_about_o(),
            [u, v, w],
            [p, q, r],
            total,
            c.moment,
        );
        let want = stack(vdot, wdot);
        worst.merge(worst_rel_err(&got, &want, error_floor(&want, 0.0)));
    });
    println!("aircraft_ejection with r_cg = 0, ṁ = 0 vs Appendix A: {worst}");
    worst.assert_within(1e-12, "u̇ vs Appendix A");
}

#[test]
fn mass_property_rates_and_the_discrete_jump() {
    let (mut worst_rates, mut worst_jump) = (Worst::new(), Worst::located());
    for_random_cases(0x5eed_0003, 200, |rng, c| {
        let dm = rng.uniform(-2000.0, -10.0);
        let (q, u) = split(&c.s);
        let kp = kernel_params(&c.mp, &c.port, G);
        let ki = kernel_inputs([0.0; 3], [0.0; 3], &c.port, c.mdot, dm);
        let (m_dot, cg_dot, i_dot) = ej::mass_property_rates(&c.mp, &c.port, c.mdot);
        let k = kanegen_kernels::aircraft_ejection::mass_property_rates(0.0, &q, &u, &kp, &[], &ki);
        for (got, want) in k.iter().zip(mass_slots(m_dot, cg_dot, &i_dot)) {
            worst_rates.record(rel_err(*got, want, 1e-9));
        }
        let jump = impulse_response(0.0, &q, &u, &kp, &[], &ki).expect("positive definite");
        let want = ej::impulse_eq52(&c.mp, &c.s, &c.port, dm);
        worst_jump.merge(worst_rel_err(&jump, &want, error_floor(&want, 0.0)));
    });
    println!("mass_property_rates vs eqs. (45)–(47): {worst_rates}; impulse_response vs eq. (52): {worst_jump}");
    worst_rates.assert_within(1e-12, "mass_property_rates vs eqs. (45)–(47)");
    worst_jump.assert_within(1e-10, "impulse_response vs eq. (52)");
}

/// The kernels' state with the mass properties: position, Euler
/// parameters, speeds (13), then m, r_cg, and the moments and products of
/// inertia about o (the `mass_property_rates` order).
type Full = [f64; 23];

/// The reference state (Euler angles from the Euler parameters) and the
/// mass properties of a [`Full`].
fn unpack(x: &Full) -> ([f64; 12], MassProperties) {
    let [px, py, pz, e0, e1, e2, e3, u, v, w, p, q, r] = std::array::from_fn(|i| x[i]);
    let [phi, theta, psi] = attitude::euler_321([e0, e1, e2, e3]);
    let s = [px, py, pz, phi, theta, psi, u, v, w, p, q, r];
    let (ixx, iyy, izz, ixy, iyz, ixz) = (x[17], x[18], x[19], x[20], x[21], x[22]);
    let mp = MassProperties {
        m: x[13],
        cg: [x[14], x[15], x[16]],
        inertia_o: [[ixx, -ixy, -ixz], [-ixy, iyy, -iyz], [-ixz, -iyz, izz]],
    };
    (s, mp)
}

fn pack(s: &[f64; 12], mp: &MassProperties) -> Full {
    let (q, u) = split(s);
    let mut x = [0.0; 23];
    x[..7].copy_from_slice(&q);
    x[7..13].copy_from_slice(&u);
    x[13..].copy_from_slice(&mass_slots(mp.m, mp.cg, &mp.inertia_o));
    x
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// `|after + ejected − before|`: what a momentum balance leaves over.
fn imbalance(after: [f64; 3], ejected: [f64; 3], before: [f64; 3]) -> f64 {
    norm([
        after[0] + ejected[0] - before[0],
        after[1] + ejected[1] - before[1],
        after[2] + ejected[2] - before[2],
    ])
}

#[test]
fn momentum_is_conserved_through_discrete_and_continuous_ejection() {
    // the paper's store case, no gravity, no external loads
    let case = ej::paper_store_case();
    let mut s = [0.0; 12];
    s[6] = 200.0;
    s[8] = 5.0;
    s[9] = 0.2;
    s[10] = 0.1;
    s[11] = -0.05;

    // discrete: the generated jump with the pre-ejection properties, then
    // the post-ejection properties; the store leaves with v + ω × r_e + V_R
    // of the airframe after the jump
    let (q, u) = split(&s);
    let kp = kernel_params(&case.before, &case.port, 0.0);
    let ki = kernel_inputs([0.0; 3], [0.0; 3], &case.port, 0.0, case.delta_m);
    let jump = impulse_response(0.0, &q, &u, &kp, &[], &ki).expect("positive definite");
    let (p0, h0) = ej::momenta(&case.before, &s);
    let mut after = s;
    for k in 0..6 {
        after[6 + k] += jump[k];
    }
    let mp_after = ej::mass_after(&case.before, &case.port, case.delta_m);
    let (p1, h1) = ej::momenta(&mp_after, &after);
    let (ps, hs) = ej::ejected_momenta(&after, &case.port, -case.delta_m);
    let dp = imbalance(p1, ps, p0) / norm(p0);
    let dh = imbalance(h1, hs, h0) / norm(h0);
    println!(
        "discrete ejection (generated impulse_response): |ΔP|/|P| {dp:.3e}, |Δh|/|h| {dh:.3e}"
    );
    assert!(dp < 1e-12 && dh < 1e-12, "{dp} {dh}");

    // continuous: 30 % of the mass over 2 s through the port, integrating
    // the generated model with its mass properties (the kernels' own
    // quaternion state); the ejected stream's linear and angular momentum
    // (constant once it has left, without gravity) are integrated
    // alongside, d/dt = −ṁ (v_e, r_e × v_e) at the port
    let mdot = -0.3 * case.before.m / 2.0;
    let port = case.port;
    type Aug = [f64; 29];
    let f = |x: &Aug, mdot: f64| -> Aug {
        let full: Full = std::array::from_fn(|i| x[i]);
        let (s, mp) = unpack(&full);
        let q: [f64; 7] = std::array::from_fn(|i| full[i]);
        let u: [f64; 6] = std::array::from_fn(|i| full[7 + i]);
        let d = rhs_with_mass(
            0.0,
            &q,
            &u,
            &kernel_params(&mp, &port, 0.0),
            &[],
            &kernel_inputs([0.0; 3], [0.0; 3], &port, mdot, 0.0),
        )
        .expect("positive definite");
        let (pe, he) = ej::ejected_momenta(&s, &port, -mdot);
        std::array::from_fn(|i| match i {
            0..=22 => d[i],
            23..=25 => pe[i - 23],
            _ => he[i - 26],
        })
    };
    let rk4 =
        |x: &Aug, rate: f64, dt: f64| -> Aug { rk4_infallible(|_, y| f(y, rate), 0.0, dt, x) };
    let start = pack(&s, &case.before);
    let (p0, h0) = ej::momenta(&case.before, &s);
    let run = |dt: f64| -> (f64, f64, f64) {
        let mut x: Aug = std::array::from_fn(|i| if i < 23 { start[i] } else { 0.0 });
        let steps = (3.0 / dt).round() as usize;
        let burn = (2.0 / dt).round() as usize;
        for step in 0..steps {
            x = rk4(&x, if step < burn { mdot } else { 0.0 }, dt);
        }
        let (ps, hs) = ([x[23], x[24], x[25]], [x[26], x[27], x[28]]);
        let full: Full = std::array::from_fn(|i| x[i]);
        let (s_end, mp_end) = unpack(&full);
        let (p1, h1) = ej::momenta(&mp_end, &s_end);
        // relative to the size of the parts being balanced (the stream's
        // angular momentum about the origin grows with the distance flown,
        // far beyond the airframe's initial I ω)
        let dp = imbalance(p1, ps, p0) / (norm(p1) + norm(ps));
        let dh = imbalance(h1, hs, h0) / (norm(h1) + norm(hs));
        (dp, dh, mp_end.m)
    };
    let (dp1, dh1, m_end) = run(1e-3);
    let (dp2, dh2, _) = run(5e-4);
    println!(
        "continuous ejection (generated rhs_with_mass, 30 % of the mass in 2 s, RK4): |ΔP|/|P| {dp1:.3e} → {dp2:.3e}, |Δh|/|h| {dh1:.3e} → {dh2:.3e} as dt 1 ms → 0.5 ms; final mass {m_end:.1} kg"
    );
    assert!((m_end - 0.7 * case.before.m).abs() < 1e-6 * case.before.m);
    // conserved up to the integrator's truncation: the residue falls as dt⁴
    assert!(
        dp2 < dp1 / 10.0 && dh2 < dh1 / 10.0,
        "not converging at 4th order"
    );
    assert!(dp2 < 1e-9 && dh2 < 1e-8, "{dp2} {dh2}");
}

#[test]
fn shifted_cg_formulation_agrees_on_the_same_motion() {
    // after the ejection: the generated reference-point model's motion,
    // transported to the shifted CG, satisfies the reference's exact
    // shifted-CG equations (§3.4)
    let case = ej::paper_store_case();
    let mut rng = TestRng::new(0x5eed_0004);
    let mut worst = Worst::new();
    for _ in 0..200 {
        let s = random_state(&mut rng);
        let (force, moment) = random_loads(&mut rng);
        let mp = case.after;
        let got = generated_udot(&mp, &s, &case.port, force, moment, 0.0);
        // the same accelerations from the shifted-CG form: ω̇ equal, and the
        // CG point's acceleration a_cg = a_o + ω̇ × r_cg + ω × (ω × r_cg)
        let shifted = ej::accelerations_shifted_cg(
            &mp,
            &ej::shifted_cg_state(&s, mp.cg),
            &Loads::new(case.port, 0.0, force, moment, G),
        );
        // the CG's body-axis velocity is V + ω × r_cg (eq. 64), r_cg fixed
        // after the ejection: its derivative is V̇ + ω̇ × r_cg
        let r = mp.cg;
        let (w1, w2, w3) = (got[3], got[4], got[5]);
        let want_cg = [
            got[0] + w2 * r[2] - w3 * r[1],
            got[1] + w3 * r[0] - w1 * r[2],
            got[2] + w1 * r[1] - w2 * r[0],
        ];
        let scale = error_floor(&shifted, 0.0);
        for k in 0..3 {
            worst.record(rel_err(want_cg[k], shifted[k], scale));
        }
        for k in 3..6 {
            worst.record(rel_err(got[k], shifted[k], scale));
        }
    }
    let worst = worst.value();
    println!("shifted-CG equations (§3.4, with the moment transfer) vs the generated reference-point model: {worst:.3e}");
    assert!(worst < 1e-10, "{worst}");
}
