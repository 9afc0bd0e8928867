//! The Kane's-method free rigid body (`models/src/rigid_body.rs`, generated
//! into `kanegen_kernels::rigid_body`) against the hand-written Newton–Euler
//! equations of seed 001, Appendix A (`kanegen_tests::reference::rigid_body`),
//! through the comparison kit (`kanegen-compare`) the way a user's test uses
//! it — inputs named and ordered by the kernel's manifest, and a kernel made
//! to return NaN in one channel must fail naming that channel and the
//! state — and against NESC check case 2 (tumbling brick).

use kanegen_compare::{nan_max, Comparison, Manifest, Space};
use kanegen_kernels::rigid_body::{params, rhs, udot};
use kanegen_kernels::KernelError;
use kanegen_models::workspace_root;
use kanegen_tests::reference::nesc;
use kanegen_tests::reference::rigid_body::{
    body_accelerations, dcm_body_from_inertial, euler_rates, gravity_body, RigidBody,
};
use kanegen_tests::reference::rk4_step;
use kanegen_tests::slot_values;

/// The kernel's parameter array for a body and gravity, by manifest name.
fn kernel_params(b: &RigidBody, g: f64) -> [f64; params::LEN] {
    slot_values!(params;
        M = b.m, IXX = b.ixx, IYY = b.iyy, IZZ = b.izz,
        IXY = b.ixy, IYZ = b.iyz, IXZ = b.ixz, G = g)
}

/// The groups the comparison samples, in the manifest's order.
const GROUPS: [&str; 4] = ["q", "u", "params", "inputs"];

fn manifest() -> Manifest {
    Manifest::load(workspace_root().join("generated/manifests/rigid_body.json"))
        .expect("the committed manifest")
}

/// Every sampled input by name: the principal inertias dominate the
/// products, so the inertia is positive definite everywhere in the space.
fn space(m: &Manifest) -> Space {
    let ranges: [(&[&str], f64, f64); 11] = [
        (&["x", "y", "z"], -1e3, 1e3),
        (&["phi", "psi"], -3.0, 3.0),
        (&["theta"], -1.4, 1.4),
        (&["u", "v", "w"], -50.0, 50.0),
        (&["p", "q", "r"], -3.0, 3.0),
        (&["m"], 0.5, 50.0),
        (&["Ixx", "Iyy", "Izz"], 2.0, 10.0),
        (&["Ixy", "Iyz", "Ixz"], -0.3, 0.3),
        (&["g"], 9.80665, 9.80665),
        (&["X", "Y", "Z"], -100.0, 100.0),
        (&["L", "M", "N"], -10.0, 10.0),
    ];
    let mut s = Space::from_manifest(m, &GROUPS).expect("groups of the manifest");
    for (names, lo, hi) in ranges {
        for name in names {
            s = s.range(name, lo, hi);
        }
    }
    s
}

/// The output channels: q̇ then u̇, named after the manifest's states.
fn channels(m: &Manifest) -> Vec<String> {
    m.names(&["q", "u"])
        .expect("states")
        .into_iter()
        .map(|n| format!("{n}_dot"))
        .collect()
}

/// The generated side: `rhs` with the sample split into its groups.
fn generated(x: &[f64]) -> Result<[f64; 12], kanegen_kernels::KernelError> {
    let (q, rest) = x.split_at(6);
    let (u, rest) = rest.split_at(6);
    let (p, inputs) = rest.split_at(params::LEN);
    let arr = |s: &[f64]| -> [f64; 6] { std::array::from_fn(|i| s[i]) };
    let p: [f64; params::LEN] = std::array::from_fn(|i| p[i]);
    rhs(0.0, &arr(q), &arr(u), &p, &[], &arr(inputs))
}

/// The hand-written side: Newton–Euler in body axes, Euler-angle rates and
/// the body-to-inertial rotation of the velocity.
fn hand_written(x: &[f64]) -> [f64; 12] {
    let (q, u, p, f) = (&x[0..6], &x[6..12], &x[12..20], &x[20..26]);
    let body = RigidBody {
        m: p[params::M],
        ixx: p[params::IXX],
        iyy: p[params::IYY],
        izz: p[params::IZZ],
        ixy: p[params::IXY],
        iyz: p[params::IYZ],
        ixz: p[params::IXZ],
    };
    let (phi, theta, psi) = (q[3], q[4], q[5]);
    let grav = gravity_body(phi, theta, body.m * p[params::G]);
    let force = [f[0] + grav[0], f[1] + grav[1], f[2] + grav[2]];
    let (vdot, wdot) = body_accelerations(
        &body,
        [u[0], u[1], u[2]],
        [u[3], u[4], u[5]],
        force,
        [f[3], f[4], f[5]],
    );
    let rates = euler_rates(phi, theta, [u[3], u[4], u[5]]);
    let cbn = dcm_body_from_inertial(phi, theta, psi);
    let pos: [f64; 3] = std::array::from_fn(|i| (0..3).map(|k| cbn[k][i] * u[k]).sum());
    [
        pos[0], pos[1], pos[2], rates[0], rates[1], rates[2], vdot[0], vdot[1], vdot[2], wdot[0],
        wdot[1], wdot[2],
    ]
}

#[test]
fn agrees_with_newton_euler_at_1000_random_states() {
    let m = manifest();
    let report = Comparison::new(space(&m), channels(&m))
        .seed(0x5eed_c0de)
        .samples(1000)
        .run(generated, hand_written)
        .expect("a well-formed comparison");
    kanegen_tests::assert_report_within(&report, 1e-12);
}

#[test]
fn a_nan_in_one_channel_fails_and_is_named_with_its_state() {
    let m = manifest();
    // the generated side with its pitch acceleration replaced by NaN above
    // 30° of roll: the kind of failure `f64::max` reductions let through
    let broken = |x: &[f64]| {
        generated(x).map(|mut out| {
            if x[3] > 0.5 {
                out[10] = f64::NAN;
            }
            out
        })
    };
    let report = Comparison::new(space(&m), channels(&m))
        .seed(0x5eed_c0de)
        .samples(200)
        .run(broken, hand_written)
        .expect("a well-formed comparison");
    assert!(!report.is_within(f64::INFINITY));
    let q_dot = report
        .channel("q_dot")
        .expect("channel named from the manifest");
    assert!(q_dot.worst.value().is_nan());
    assert!(q_dot.worst.failures() > 0);
    let state = q_dot.state.as_ref().expect("the failing state");
    assert!(
        state[3] > 0.5,
        "the state reported is one that produced the NaN"
    );
    for c in report.channels().iter().filter(|c| c.name != "q_dot") {
        assert!(c.worst.is_within(1e-12), "{}: {}", c.name, c.worst);
    }
    let text = std::panic::catch_unwind(|| report.assert_within(1e-12))
        .expect_err("the assertion fails")
        .downcast::<String>()
        .expect("a message");
    assert!(
        text.contains("q_dot at sample") && text.contains("phi = "),
        "{text}"
    );
}

#[test]
fn singular_mass_matrix_is_an_error_not_nan() {
    let mut p = [1.0; params::LEN];
    p[params::IYY] = 0.0; // with Ixy = 1: Iyy − Ixy²/Ixx = −1 < 0
    let r = udot(0.0, &[0.0; 6], &[0.0; 6], &p, &[], &[0.0; 6]);
    assert_eq!(r, Err(KernelError::NonPositivePivot { index: 4 }));
    p[params::M] = 0.0;
    let r = udot(0.0, &[0.0; 6], &[0.0; 6], &p, &[], &[0.0; 6]);
    assert_eq!(r, Err(KernelError::NonPositivePivot { index: 0 }));
}

/// NESC check case 2: torque-free tumbling brick from p, q, r = 10, 20, 30
/// deg/s. The generated kernel, integrated by RK4 at 1 ms, against the
/// reference body rates of simulation tool 1 (tool 2's own rates are only
/// good to about 1e-3 deg/s over the 30 s: see `reference::nesc`).
#[test]
fn nesc_case_2_tumbling_brick_body_rates() {
    let brick = nesc::brick_inertia().expect("brick inertia model");
    let table = nesc::load(&nesc::data_dir().join("Atmos_02_sim_01.csv")).expect("check-case data");
    let time = table.column("time").expect("time column");
    let cols: Vec<Vec<f64>> = ["Roll", "Pitch", "Yaw"]
        .iter()
        .map(|a| {
            table
                .column(&format!("bodyAngularRateWrtEi_deg_s_{a}"))
                .expect("rate column")
        })
        .collect();
    let p = kernel_params(&brick, 32.174);
    let deg = std::f64::consts::PI / 180.0;
    let mut x = [0.0f64; 12];
    x[9] = 10.0 * deg;
    x[10] = 20.0 * deg;
    x[11] = 30.0 * deg;
    let f = |s: &[f64; 12]| -> [f64; 12] {
        let q = [s[0], s[1], s[2], s[3], s[4], s[5]];
        let u = [s[6], s[7], s[8], s[9], s[10], s[11]];
        rhs(0.0, &q, &u, &p, &[], &[0.0; 6]).expect("brick inertia is positive definite")
    };
    let dt = 1e-3;
    let mut t = 0.0;
    let mut max_err = 0.0f64;
    for (row, &tr) in time.iter().enumerate() {
        while t < tr - 1e-9 {
            x = rk4_step(f, &x, dt);
            t += dt;
        }
        for a in 0..3 {
            max_err = nan_max(max_err, (x[9 + a] / deg - cols[a][row]).abs());
        }
    }
    assert!(time.last().copied().unwrap_or(0.0) >= 30.0 - 1e-9);
    println!(
        "NESC case 2: max |body-rate error| = {max_err:.3e} deg/s over {} samples",
        time.len()
    );
    assert!(max_err < 1e-8, "max body-rate error {max_err} deg/s");
}
