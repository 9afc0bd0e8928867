//! Constraint torques and inherited auxiliary velocities: the bearing
//! reactions of the skewed, off-centre disc on a driven shaft
//! (`models/src/skewed_disc.rs`) from its `constraint_forces` kernel,
//! against Newton–Euler by hand at 1000 random states, through the
//! comparison kit.
//!
//! The disc (mass m, inertia diag(I, I, J) in its frame D, D turned by β
//! about the shaft frame's x) has its mass centre G at e·A.x from the
//! bearing S on the shaft's axis A.z = N.z, and turns at u about it under
//! the torque Tz and gravity −g N.z. In the shaft's axes A, with s = sin β,
//! c = cos β, the angular momentum about G is
//! H = (0, (I − J) u s c, (I s² + J c²) u), so
//! ᴺdH/dt = (−(I − J) u² s c, (I − J) u̇ s c, (I s² + J c²) u̇); G's
//! acceleration is (−e u², e u̇, 0). Newton: R − m g A.z = m a_G, so
//! R = (−m e u², m e u̇, m g). Euler about G with the bearing's couple
//! M = (Mx, My, 0): M + Tz A.z + (S − G) × R = ᴺdH/dt, (S − G) = −e A.x, so
//! u̇ = Tz / (I s² + J c² + m e²), Mx = −(I − J) u² s c,
//! My = (I − J) u̇ s c − m e g.
//!
//! The force rows need G to inherit S's auxiliary velocity (G is declared
//! from S), and the moment rows need the disc's frame D to inherit the
//! shaft's auxiliary angular velocity (D is declared from A) and G's
//! velocity to take the auxiliary rotation about S.

use kanegen_compare::{Comparison, Manifest, Space};
use kanegen_kernels::skewed_disc::{constraint_forces, params, udot};
use kanegen_models::workspace_root;

fn manifest() -> Manifest {
    Manifest::load(workspace_root().join("generated/manifests/skewed_disc.json"))
        .expect("the committed manifest")
}

#[test]
fn bearing_force_and_moment_agree_with_newton_euler() {
    let m = manifest();
    assert_eq!(
        m.names(&["constraint_forces"]).expect("group"),
        ["Rx", "Ry", "Rz", "Mx", "My"]
    );
    // I ≥ J/2 keeps the disc's inertia physical (triangle inequality)
    let space = Space::from_manifest(&m, &["q", "u", "params", "inputs"])
        .expect("groups of the manifest")
        .range("q", -3.0, 3.0)
        .range("u", -20.0, 20.0)
        .range("m", 0.1, 10.0)
        .range("I", 0.5, 2.0)
        .range("J", 0.1, 1.0)
        .range("e", -0.2, 0.2)
        .range("beta", -1.0, 1.0)
        .range("g", 1.0, 20.0)
        .range("Tz", -10.0, 10.0);
    let channels = ["u_dot", "Rx", "Ry", "Rz", "Mx", "My"];
    let generated = |x: &[f64]| -> Result<Vec<f64>, kanegen_kernels::KernelError> {
        let (q, u) = ([x[0]], [x[1]]);
        let p: [f64; params::LEN] = std::array::from_fn(|i| x[2 + i]);
        let inputs = [x[8]];
        let mut out = udot(0.0, &q, &u, &p, &[], &inputs)?.to_vec();
        out.extend(constraint_forces(0.0, &q, &u, &p, &[], &inputs)?);
        Ok(out)
    };
    let hand = |x: &[f64]| -> Vec<f64> {
        let u = x[1];
        let (m, i, j, e, beta, g, tz) = (x[2], x[3], x[4], x[5], x[6], x[7], x[8]);
        let (s, c) = beta.sin_cos();
        let u_dot = tz / (i * s * s + j * c * c + m * e * e);
        vec![
            u_dot,
            -m * e * u * u,
            m * e * u_dot,
            m * g,
            -(i - j) * u * u * s * c,
            (i - j) * u_dot * s * c - m * e * g,
        ]
    };
    let report = Comparison::new(space, channels)
        .seed(0xd15c)
        .samples(1000)
        .run(generated, hand)
        .expect("a well-formed comparison");
    kanegen_tests::assert_report_within(&report, 1e-12);
}
