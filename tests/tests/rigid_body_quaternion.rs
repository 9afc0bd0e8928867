//! The quaternion-attitude free rigid body (`models/src/rigid_body_quaternion.rs`,
//! generated into `kanegen_kernels::rigid_body_quaternion`) flown through
//! NESC check case 2 (tumbling brick) with the one RK4
//! (`kanegen_loops::integrate`): body rates and 3-2-1 Euler angles against
//! simulation tool 1's, and the drift of the quaternion's norm; and its
//! outputs (Euler angles, DCM) against the Euler-angle model's attitude.
//!
//! The check case's Euler angles are of the body relative to the local
//! north-east-down frame, which turns with the Earth; the model's N is
//! inertial (the check case's ECI, coincident with the Earth-fixed frame at
//! t = 0). The reference attitude is mapped through NED(t) = the local
//! level frame at the check case's own latitude and longitude, with the
//! Earth turned by ω_E t about the polar axis (WGS-84 ω_E, as the check
//! cases use): C_NED←B = C_NED←ECEF(lat, lon) · C_ECEF←ECI(ω_E t) · C_ECI←B.

use kanegen_compare::nan_max;
use kanegen_kernels::rigid_body_quaternion::{normalized_q, outputs, params, q, rhs};
use kanegen_loops::integrate::rk4;
use kanegen_tests::reference::nesc;

const DEG: f64 = std::f64::consts::PI / 180.0;
/// WGS-84 rotation rate of the Earth (rad/s).
const OMEGA_EARTH: f64 = 7.292_115e-5;

type M3 = [[f64; 3]; 3];

fn mat_mul(a: &M3, b: &M3) -> M3 {
    let mut out = [[0.0; 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            *cell = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    out
}

fn transpose(a: &M3) -> M3 {
    let mut out = [[0.0; 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            *cell = a[j][i];
        }
    }
    out
}

/// The rotation matrix of a unit quaternion (scalar first, Hamilton):
/// columns the body axes in the reference frame (written out from
/// R = (e0² − e·e) 1 + 2 e eᵀ + 2 e0 [e]×, independently of the engine).
fn quaternion_matrix(e: [f64; 4]) -> M3 {
    let [w, x, y, z] = e;
    let d = w * w - (x * x + y * y + z * z);
    let v = [x, y, z];
    let mut r = [[0.0; 3]; 3];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            *cell = 2.0 * v[i] * v[j] + if i == j { d } else { 0.0 };
        }
    }
    r[0][1] -= 2.0 * w * z;
    r[1][0] += 2.0 * w * z;
    r[0][2] += 2.0 * w * y;
    r[2][0] -= 2.0 * w * y;
    r[1][2] -= 2.0 * w * x;
    r[2][1] += 2.0 * w * x;
    r
}

/// Columns: the local north, east and down axes in Earth-fixed axes at
/// geodetic latitude `lat` and longitude `lon` (rad).
fn ecef_from_ned(lat: f64, lon: f64) -> M3 {
    let (sl, cl) = lat.sin_cos();
    let (so, co) = lon.sin_cos();
    [
        [-sl * co, -so, -cl * co],
        [-sl * so, co, -cl * so],
        [cl, 0.0, -sl],
    ]
}

/// Earth-fixed components from inertial ones, the Earth turned by ω_E t.
fn ecef_from_eci(t: f64) -> M3 {
    let (s, c) = (OMEGA_EARTH * t).sin_cos();
    [[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]]
}

/// 3-2-1 Euler angles (roll, pitch, yaw) of a body-to-reference DCM.
fn euler_321(c: &M3) -> [f64; 3] {
    [
        c[2][1].atan2(c[2][2]),
        (-c[2][0]).atan2(c[0][0].hypot(c[1][0])),
        c[1][0].atan2(c[0][0]),
    ]
}

/// The smallest difference of two angles (rad), in (−π, π].
fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(2.0 * std::f64::consts::PI);
    if d > std::f64::consts::PI {
        d - 2.0 * std::f64::consts::PI
    } else {
        d
    }
}

/// The brick's mass properties and gravity (ft/s²), in the kernel's
/// parameter order.
fn brick_params() -> [f64; params::LEN] {
    let b = nesc::brick_inertia().expect("brick inertia model");
    let order = [
        params::M,
        params::IXX,
        params::IYY,
        params::IZZ,
        params::IXY,
        params::IYZ,
        params::IXZ,
        params::G,
    ];
    assert_eq!(
        order,
        [0, 1, 2, 3, 4, 5, 6, 7],
        "the manifest's parameter order"
    );
    [b.m, b.ixx, b.iyy, b.izz, b.ixy, b.iyz, b.ixz, 32.174]
}

/// The worst errors over the case: body rate (deg/s), Euler angle (deg),
/// |‖e‖ − 1|, flown at step `dt`, renormalising after every step if asked.
fn fly_case_2(dt: f64, renormalise: bool) -> (f64, f64, f64) {
    let table = nesc::load(&nesc::data_dir().join("Atmos_02_sim_01.csv")).expect("check-case data");
    let col = |name: &str| table.column(name).expect("check-case column");
    let time = col("time");
    let rates: Vec<Vec<f64>> = ["Roll", "Pitch", "Yaw"]
        .iter()
        .map(|a| col(&format!("bodyAngularRateWrtEi_deg_s_{a}")))
        .collect();
    let angles: Vec<Vec<f64>> = ["Roll", "Pitch", "Yaw"]
        .iter()
        .map(|a| col(&format!("eulerAngle_deg_{a}")))
        .collect();
    let (lat, lon) = (col("latitude_deg"), col("longitude_deg"));
    let p = brick_params();
    // initial attitude: level (Euler angles zero) in the NED frame at
    // (lat, lon) of t = 0, i.e. C_ECI←B = C_ECEF←NED; its quaternion for a
    // rotation of −90° about the Earth's y axis at lat = lon = 0
    assert_eq!(
        (lat[0], lon[0]),
        (0.0, 0.0),
        "case 2 starts at lat = lon = 0"
    );
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let e_start = [h, 0.0, -h, 0.0];
    let start = quaternion_matrix(e_start);
    let want = ecef_from_ned(0.0, 0.0);
    for i in 0..3 {
        for j in 0..3 {
            assert!((start[i][j] - want[i][j]).abs() < 1e-15, "initial attitude");
        }
    }
    let mut x = [0.0f64; 13];
    x[q::E0..=q::E3].copy_from_slice(&e_start);
    x[7 + 3] = 10.0 * DEG;
    x[7 + 4] = 20.0 * DEG;
    x[7 + 5] = 30.0 * DEG;
    let f = |_t: f64, s: &[f64; 13]| {
        let (qs, us) = s.split_at(7);
        let qa: [f64; 7] = qs.try_into().expect("7 coordinates");
        let ua: [f64; 6] = us.try_into().expect("6 speeds");
        rhs(0.0, &qa, &ua, &p, &[], &[0.0; 6])
    };
    let (mut rate_err, mut angle_err, mut norm_err) = (0.0f64, 0.0f64, 0.0f64);
    let mut t = 0.0;
    for (row, &tr) in time.iter().enumerate() {
        while t < tr - 1e-9 {
            x = rk4(f, t, dt, &x).expect("brick inertia is positive definite");
            t += dt;
            if renormalise {
                let qa: [f64; 7] = x[..7].try_into().expect("7 coordinates");
                let ua: [f64; 6] = x[7..].try_into().expect("6 speeds");
                let qn = normalized_q(0.0, &qa, &ua, &p, &[], &[0.0; 6]);
                x[..7].copy_from_slice(&qn);
            }
        }
        for a in 0..3 {
            rate_err = nan_max(rate_err, (x[7 + 3 + a] / DEG - rates[a][row]).abs());
        }
        let e = [x[q::E0], x[q::E1], x[q::E2], x[q::E3]];
        let norm = e.iter().map(|v| v * v).sum::<f64>().sqrt();
        norm_err = nan_max(norm_err, (norm - 1.0).abs());
        let eci_from_b = quaternion_matrix(e);
        let ned_from_eci = mat_mul(
            &transpose(&ecef_from_ned(lat[row] * DEG, lon[row] * DEG)),
            &ecef_from_eci(tr),
        );
        let got = euler_321(&mat_mul(&ned_from_eci, &eci_from_b));
        for a in 0..3 {
            angle_err = nan_max(
                angle_err,
                angle_diff(got[a], angles[a][row] * DEG).abs() / DEG,
            );
        }
    }
    assert!(time.last().copied().unwrap_or(0.0) >= 30.0 - 1e-9);
    (rate_err, angle_err, norm_err)
}

/// NESC check case 2 through the quaternion kernels at 1 ms: body rates
/// within 1e-6 deg/s and Euler angles within 1e-6 deg of simulation tool 1,
/// and the quaternion's norm within 1e-12 of 1 without renormalisation.
#[test]
fn nesc_case_2_tumbling_brick_rates_attitude_and_norm() {
    let (rate_err, angle_err, norm_err) = fly_case_2(1e-3, false);
    println!(
        "NESC case 2 (quaternion, RK4 1 ms): max |body-rate error| = {rate_err:.3e} deg/s, \
         max |Euler-angle error| = {angle_err:.3e} deg, max |‖e‖ − 1| = {norm_err:.3e}"
    );
    assert!(rate_err < 1e-6, "body-rate error {rate_err} deg/s");
    assert!(angle_err < 1e-6, "Euler-angle error {angle_err} deg");
    assert!(norm_err < 1e-12, "quaternion norm drift {norm_err}");
}

/// At a coarse step (50 ms) the norm drifts measurably, and renormalising
/// with the generated `normalized_q` after every step holds it at 1.
#[test]
fn normalized_q_holds_the_norm_at_a_coarse_step() {
    let (_, _, drift) = fly_case_2(5e-2, false);
    let (_, _, held) = fly_case_2(5e-2, true);
    println!("RK4 50 ms: max |‖e‖ − 1| = {drift:.3e} free, {held:.3e} renormalised");
    assert!(
        drift > 1e-10,
        "the free drift at 50 ms is measurable: {drift}"
    );
    assert!(held < 1e-14, "renormalised: {held}");
}

/// The declared outputs (3-2-1 Euler angles and the DCM C_ij = N_i · B_j)
/// against the quaternion's rotation matrix and its angles, computed here
/// independently, at random unit quaternions.
#[test]
fn outputs_are_the_attitude_of_the_quaternion() {
    let mut rng = kanegen_tests::reference::TestRng::new(13);
    let p = brick_params();
    let mut worst = 0.0f64;
    for _ in 0..1000 {
        let mut e = [0.0; 4];
        for v in &mut e {
            *v = rng.uniform(-1.0, 1.0);
        }
        let n = e.iter().map(|v| v * v).sum::<f64>().sqrt();
        let e = e.map(|v| v / n);
        let qa = [0.0, 0.0, 0.0, e[0], e[1], e[2], e[3]];
        let out = kanegen_kernels::rigid_body_quaternion::outputs(
            0.0,
            &qa,
            &[0.0; 6],
            &p,
            &[],
            &[0.0; 6],
        );
        let c = quaternion_matrix(e);
        let angles = euler_321(&c);
        worst = nan_max(worst, angle_diff(out[outputs::PHI], angles[0]).abs());
        worst = nan_max(worst, angle_diff(out[outputs::THETA], angles[1]).abs());
        worst = nan_max(worst, angle_diff(out[outputs::PSI], angles[2]).abs());
        for i in 0..3 {
            for j in 0..3 {
                worst = nan_max(worst, (out[outputs::C11 + 3 * i + j] - c[i][j]).abs());
            }
        }
    }
    assert!(
        worst < 1e-12,
        "outputs against the quaternion's attitude: {worst}"
    );
}
