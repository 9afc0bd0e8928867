//! Every kanegen model declaration, the registry the `kanegen` binary
//! generates from, the command line ([`cli`]), and (feature `eval`, on by
//! default) the evaluator of the compiled kernels behind `kanegen eval`.

pub mod aircraft_ejection;
pub mod cartesian_pendulum;
pub mod cli;
pub mod collar_pendulum;
pub mod euler_body;
#[cfg(feature = "eval")]
pub mod eval;
pub mod helicopter;
pub mod lagged_pendulum;
pub mod mga;
pub mod nlink;
pub mod rigid_body;
pub mod rigid_body_quaternion;
pub mod rolling_disc;
pub mod rotor_tpp;
pub mod skewed_disc;

use kanegen::codegen::ModelEntry;

/// What runs compiled kernels for `kanegen eval`: the generated crate's
/// registry with the `eval` feature (the default), nothing without it.
#[cfg(feature = "eval")]
pub const EVALUATOR: Option<kanegen::evaluate::Evaluator> = Some(eval::evaluate);
/// What runs compiled kernels for `kanegen eval`: the generated crate's
/// registry with the `eval` feature (the default), nothing without it.
#[cfg(not(feature = "eval"))]
pub const EVALUATOR: Option<kanegen::evaluate::Evaluator> = None;

/// A [`cli::Scenario`] for each `name, about => run` (a scenario's run
/// function, its error boxed).
#[cfg(feature = "simulate")]
macro_rules! scenarios {
    ($($name:literal, $about:literal => $run:path;)*) => {
        &[$(cli::Scenario { name: $name, about: $about, run: |out| $run(out).map_err(Into::into) }),*]
    };
}

/// The closed-loop scenarios `kanegen simulate` flies (feature `simulate`,
/// on by default): `kanegen-scenarios`' runs.
#[cfg(feature = "simulate")]
pub const SCENARIOS: &[cli::Scenario] = scenarios! {
    "mga-adrc", "Morphing glide aircraft (seed 000) under the paper's ADRC, wings retracting in flight" => kanegen_scenarios::mga_adrc::run_cli;
    "cobra", "Combat aircraft (seed 001): cobra with and without the store fired, nominal/ad-hoc/accurate SMC" => kanegen_scenarios::fighter::run_cobra;
    "herbst", "Combat aircraft (seed 001): Herbst manoeuvre with and without the store fired, and the SMC's margins" => kanegen_scenarios::fighter::run_herbst;
    "rotor", "Chen's 9-DOF helicopter (seed 002): trim to μ = 0.3, cyclic steps, control phasing, modes" => kanegen_scenarios::rotor::run_cli;
};

/// The closed-loop scenarios `kanegen simulate` flies (none without the
/// `simulate` feature).
#[cfg(not(feature = "simulate"))]
pub const SCENARIOS: &[cli::Scenario] = &[];

/// Every model, in generation order.
pub const REGISTRY: &[ModelEntry] = &[
    ModelEntry {
    name: "euler_body",
    about: "Torque-free rigid body (Euler's equations) with inertial-frame gravity, built directly on the engine",
        build: euler_body::build,
    },
    ModelEntry {
        name: "rigid_body",
        about: "Free rigid body in body axes (seed 001, Appendix A), by Kane's method",
        build: rigid_body::build,
    },
    ModelEntry {
        name: "nlink_cart_3",
        about: "Planar 3-link pendulum on a cart (particle bobs), by Kane's method",
        build: nlink::build_3,
    },
    ModelEntry {
        name: "rolling_disc",
        about: "Thin disc rolling without slipping (motion constraints)",
        build: rolling_disc::build,
    },
    ModelEntry {
        name: "collar_pendulum",
        about: "Rod with a driven collar (prescribed motion, auxiliary speeds)",
        build: collar_pendulum::build,
    },
    ModelEntry {
        name: "cartesian_pendulum",
        about: "Pendulum in Cartesian coordinates (configuration constraint)",
        build: cartesian_pendulum::build,
    },
    ModelEntry {
        name: "mga",
        about: "Morphing glide aircraft (seed 000): fuselage and four telescoping wing segments",
        build: mga::build,
    },
    ModelEntry {
        name: "mga_symmetric",
        about: "Morphing glide aircraft (seed 000), symmetric morphing (Δ3 = Δ1, Δ4 = Δ2)",
        build: mga::build_symmetric,
    },
    ModelEntry {
        name: "aircraft_ejection",
        about: "Combat aircraft ejecting mass, body axes at the reference point o (seed 001)",
        build: aircraft_ejection::build,
    },
    ModelEntry {
        name: "rotor_tpp",
        about: "Chen's rotor (seed 002): tip-path-plane flapping dynamics and loads, nondimensional",
        build: rotor_tpp::build,
    },
    ModelEntry {
        name: "helicopter",
        about: "Chen's nine-degree-of-freedom helicopter (seed 002): Kane rigid body and tip-path-plane rotor",
        build: helicopter::build,
    },
    ModelEntry {
        name: "rigid_body_quaternion",
        about: "Free rigid body in body axes with quaternion attitude (Euler parameters)",
        build: rigid_body_quaternion::build,
    },
    ModelEntry {
        name: "lagged_pendulum",
        about: "Pendulum driven through a first-order actuator lag (a first-order state)",
        build: lagged_pendulum::build,
    },
    ModelEntry {
        name: "skewed_disc",
        about: "Disc skewed on a driven shaft: bearing reaction force and moment (constraint torques)",
        build: skewed_disc::build,
    },
];

/// The workspace root this crate was built in.
pub fn workspace_root() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}
