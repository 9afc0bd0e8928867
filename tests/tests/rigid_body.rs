//! The Kane's-method free rigid body (`models/src/rigid_body.rs`, generated
//! into `kanegen_kernels::rigid_body`) against the hand-written Newton–Euler
//! equations of seed 001, Appendix A (`kanegen_tests::reference::rigid_body`),
//! and against NESC check case 2 (tumbling brick).

use kanegen_compare::{close, nan_max};
use kanegen_kernels::rigid_body::{params, rhs, udot};
use kanegen_kernels::KernelError;
use kanegen_tests::reference::nesc;
use kanegen_tests::reference::rigid_body::{
    body_accelerations, dcm_body_from_inertial, euler_rates, gravity_body, RigidBody,
};
use kanegen_tests::reference::{rk4_step, TestRng};

/// The kernel's parameter array for a body and gravity, by manifest name.
fn kernel_params(b: &RigidBody, g: f64) -> [f64; params::LEN] {
    let mut p = [0.0; params::LEN];
    p[params::M] = b.m;
    p[params::IXX] = b.ixx;
    p[params::IYY] = b.iyy;
    p[params::IZZ] = b.izz;
    p[params::IXY] = b.ixy;
    p[params::IYZ] = b.iyz;
    p[params::IXZ] = b.ixz;
    p[params::G] = g;
    p
}

#[test]
fn agrees_with_newton_euler_at_1000_random_states() {
    let mut rng = TestRng::new(0x1234_5678_9abc_def1);
    for case in 0..1000 {
        // a physically valid inertia: principal moments and a random rotation
        let (a, b, c) = (
            rng.uniform(1.0, 5.0),
            rng.uniform(1.0, 5.0),
            rng.uniform(1.0, 5.0),
        );
        let (ixx, iyy, izz) = (b + c, a + c, a + b);
        let (ixy, iyz, ixz) = (
            rng.uniform(-0.3, 0.3),
            rng.uniform(-0.3, 0.3),
            rng.uniform(-0.3, 0.3),
        );
        let body = RigidBody {
            m: rng.uniform(0.5, 50.0),
            ixx,
            iyy,
            izz,
            ixy,
            iyz,
            ixz,
        };
        let g = 9.80665;
        let q = [
            rng.uniform(-1e3, 1e3),
            rng.uniform(-1e3, 1e3),
            rng.uniform(-1e3, 1e3),
            rng.uniform(-3.0, 3.0),
            rng.uniform(-1.4, 1.4),
            rng.uniform(-3.0, 3.0),
        ];
        let u = [
            rng.uniform(-50.0, 50.0),
            rng.uniform(-50.0, 50.0),
            rng.uniform(-50.0, 50.0),
            rng.uniform(-3.0, 3.0),
            rng.uniform(-3.0, 3.0),
            rng.uniform(-3.0, 3.0),
        ];
        let inputs = [
            rng.uniform(-100.0, 100.0),
            rng.uniform(-100.0, 100.0),
            rng.uniform(-100.0, 100.0),
            rng.uniform(-10.0, 10.0),
            rng.uniform(-10.0, 10.0),
            rng.uniform(-10.0, 10.0),
        ];
        let p = kernel_params(&body, g);
        let got = rhs(0.0, &q, &u, &p, &[], &inputs).expect("positive definite inertia");

        let (phi, theta, psi) = (q[3], q[4], q[5]);
        let grav = gravity_body(phi, theta, body.m * g);
        let force = [
            inputs[0] + grav[0],
            inputs[1] + grav[1],
            inputs[2] + grav[2],
        ];
        let moment = [inputs[3], inputs[4], inputs[5]];
        let (vdot, wdot) =
            body_accelerations(&body, [u[0], u[1], u[2]], [u[3], u[4], u[5]], force, moment);
        let rates = euler_rates(phi, theta, [u[3], u[4], u[5]]);
        let cbn = dcm_body_from_inertial(phi, theta, psi);
        let pos_rate: Vec<f64> = (0..3)
            .map(|i| (0..3).map(|k| cbn[k][i] * u[k]).sum())
            .collect();
        let want = [
            pos_rate[0],
            pos_rate[1],
            pos_rate[2],
            rates[0],
            rates[1],
            rates[2],
            vdot[0],
            vdot[1],
            vdot[2],
            wdot[0],
            wdot[1],
            wdot[2],
        ];
        let scale = got.iter().chain(&want).fold(0.0f64, |m, x| m.max(x.abs()));
        for k in 0..12 {
            assert!(
                close(got[k], want[k], 1e-12, scale.max(1.0)),
                "case {case}, state derivative {k}: generated {} vs Newton–Euler {}",
                got[k],
                want[k]
            );
        }
    }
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
