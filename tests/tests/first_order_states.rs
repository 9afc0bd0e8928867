//! A first-order state in the kernels: the actuator-lag pendulum
//! (`models/src/lagged_pendulum.rs`, a `state T` with `dot(T) = (Tc − T)/τ`
//! driving the pendulum) against its equations written out by hand —
//! m l² θ̈ = T − m g l sin θ, Ṫ = (Tc − T)/τ — through the comparison kit at
//! 1000 random states: `rhs` (so the state is in x = [θ, T, ω] and its rate
//! in ẋ), `jacobian_state` and `jacobian_inputs` (∂ẋ/∂x and ∂ẋ/∂Tc by hand),
//! and the output T·ω.

use kanegen_compare::{Comparison, Manifest, Space};
use kanegen_kernels::lagged_pendulum::{
    jacobian_inputs, jacobian_state, outputs, params, q, rhs, u,
};
use kanegen_models::workspace_root;

fn manifest() -> Manifest {
    Manifest::load(workspace_root().join("generated/manifests/lagged_pendulum.json"))
        .expect("the committed manifest")
}

fn space(m: &Manifest) -> Space {
    Space::from_manifest(m, &["q", "u", "params", "inputs"])
        .expect("groups of the manifest")
        .range("theta", -3.0, 3.0)
        .range("T", -20.0, 20.0)
        .range("omega", -5.0, 5.0)
        .range("m", 0.1, 10.0)
        .range("l", 0.1, 3.0)
        .range("g", 1.0, 20.0)
        .range("tau", 0.01, 1.0)
        .range("Tc", -20.0, 20.0)
}

/// The sample split into the kernels' arguments.
struct Args {
    q: [f64; q::LEN],
    u: [f64; u::LEN],
    p: [f64; params::LEN],
    inputs: [f64; 1],
}

fn args(x: &[f64]) -> Args {
    Args {
        q: [x[0], x[1]],
        u: [x[2]],
        p: [x[3], x[4], x[5], x[6]],
        inputs: [x[7]],
    }
}

/// The state's members in the manifest: the state follows the coordinate
/// in q, and the group of first-order states names it.
#[test]
fn the_state_is_the_last_entry_of_q() {
    let m = manifest();
    assert_eq!(m.names(&["q"]).expect("q"), ["theta", "T"]);
    assert_eq!(m.names(&["first_order_states"]).expect("group"), ["T"]);
    assert_eq!((q::THETA, q::T, q::LEN), (0, 1, 2));
}

#[test]
fn rhs_jacobians_and_output_agree_with_the_hand_written_equations() {
    let m = manifest();
    let mut channels: Vec<String> = ["theta_dot", "T_dot", "omega_dot"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    for r in ["theta", "T", "omega"] {
        for c in ["theta", "T", "omega"] {
            channels.push(format!("d{r}_dot/d{c}"));
        }
    }
    for r in ["theta", "T", "omega"] {
        channels.push(format!("d{r}_dot/dTc"));
    }
    channels.push("power".into());
    let generated = |x: &[f64]| -> Result<Vec<f64>, kanegen_kernels::KernelError> {
        let a = args(x);
        let mut out = rhs(0.0, &a.q, &a.u, &a.p, &[], &a.inputs)?.to_vec();
        out.extend(jacobian_state(0.0, &a.q, &a.u, &a.p, &[], &a.inputs)?.concat());
        out.extend(jacobian_inputs(0.0, &a.q, &a.u, &a.p, &[], &a.inputs)?.concat());
        out.push(outputs(0.0, &a.q, &a.u, &a.p, &[], &a.inputs)[0]);
        Ok(out)
    };
    let hand = |x: &[f64]| -> Vec<f64> {
        let (theta, torque, omega) = (x[0], x[1], x[2]);
        let (m, l, g, tau, tc) = (x[3], x[4], x[5], x[6], x[7]);
        let inertia = m * l * l;
        let omega_dot = (torque - m * g * l * theta.sin()) / inertia;
        let mut out = vec![omega, (tc - torque) / tau, omega_dot];
        // ∂[θ̇, Ṫ, ω̇]/∂[θ, T, ω]
        out.extend([0.0, 0.0, 1.0]);
        out.extend([0.0, -1.0 / tau, 0.0]);
        out.extend([-g * theta.cos() / l, 1.0 / inertia, 0.0]);
        // ∂[θ̇, Ṫ, ω̇]/∂Tc
        out.extend([0.0, 1.0 / tau, 0.0]);
        out.push(torque * omega);
        out
    };
    let report = Comparison::new(space(&m), channels)
        .seed(0x1a6)
        .samples(1000)
        .run(generated, hand)
        .expect("a well-formed comparison");
    kanegen_tests::assert_report_within(&report, 1e-12);
}
