//! The values the open loops (and the firmware's per-kernel measurements)
//! start from: for each model and argument group (`q`, `u`, `x`, `params`,
//! `specified`, `inputs`), the model's own values where listed here and of
//! the group's length, else defaults — parameters 1, coordinates
//! 0.1·(i + 1), speeds 0.2 − 0.05·i, specified functions and inputs 0 —
//! so that a model added to the registry is flown without a change here
//! (add an entry when its defaults are not a sensible state, e.g. products
//! of inertia that make the inertia indefinite).

/// A model's own values for one group.
struct Values {
    model: &'static str,
    group: &'static str,
    values: &'static [f64],
}

/// The row of [`VALUES`] giving `model`'s own `values` for `group`.
const fn own(model: &'static str, group: &'static str, values: &'static [f64]) -> Values {
    Values {
        model,
        group,
        values,
    }
}

/// The MGA's parameters: M_F, M_W, I_x, I_y, I_z, I1, I2, I3 (as
/// `kanegen simulate mga-adrc`) and g at 30 km.
const MGA_PARAMS: &[f64] = &[
    1550.0, 30.0, 300.0, 2612.0, 2612.0, 50.0, 20.0, 50.0, 9.7143,
];
/// Level flight at 30 km, θ = α = 7°, Mach 6.
const MGA_Q: &[f64] = &[0.0, 30_000.0, 0.0, 0.122_173_047_639_603_07, 0.0, 0.0];
const MGA_U: &[f64] = &[1797.6, -220.7, 0.0, 0.0, 0.0, 0.0];
/// The free rigid body's parameters (m, Ixx, Iyy, Izz, Ixy, Iyz, Ixz, g)
/// and speeds, for both attitude forms (`rigid_body`,
/// `rigid_body_quaternion`).
const RIGID_BODY_PARAMS: &[f64] = &[2.0, 1.5, 2.5, 4.0, 0.0, 0.0, 0.0, 9.81];
const RIGID_BODY_U: &[f64] = &[1.2, -0.7, 0.4, 0.5, -0.8, 0.3];

const VALUES: &[Values] = &[
    own("euler_body", "x", &[1.0, -0.5, 0.2, 0.5, -0.8, 0.3]),
    own(
        "euler_body",
        "params",
        &[1.5, 2.5, 4.0, 0.0, 0.0, 0.0, 9.81],
    ),
    own("rigid_body", "params", RIGID_BODY_PARAMS),
    own("rigid_body", "q", &[0.0, 0.0, 0.0, 0.3, -0.2, 1.1]),
    own("rigid_body", "u", RIGID_BODY_U),
    own("rigid_body_quaternion", "params", RIGID_BODY_PARAMS),
    // a unit quaternion (the Euler parameters of a 120° turn about [1, 1, 1])
    own(
        "rigid_body_quaternion",
        "q",
        &[0.0, 0.0, 0.0, 0.5, 0.5, 0.5, 0.5],
    ),
    own("rigid_body_quaternion", "u", RIGID_BODY_U),
    own("nlink_cart_3", "params", &[1.0, 0.5, 0.5, 9.81]),
    own("nlink_cart_3", "q", &[0.0, 0.3, -0.2, 0.1]),
    own("nlink_cart_3", "u", &[0.0, 0.0, 0.5, 0.0]),
    own("rolling_disc", "params", &[1.0, 0.5, 9.81]),
    own("rolling_disc", "q", &[0.0, 0.1, 0.0, 0.0, 0.0]),
    own("rolling_disc", "u", &[0.0, 6.0, 0.3]),
    own("collar_pendulum", "params", &[1.0, 0.5, 1.0, 9.81]),
    own("collar_pendulum", "specified", &[0.4, 0.0, 0.0]),
    own("collar_pendulum", "q", &[0.5]),
    own("collar_pendulum", "u", &[0.0]),
    own("cartesian_pendulum", "params", &[1.0, 1.0, 9.81]),
    // on the circle x² + y² = l²: (sin 0.5, −cos 0.5)
    own(
        "cartesian_pendulum",
        "q",
        &[0.479_425_538_604_203, -0.877_582_561_890_372_8],
    ),
    own("cartesian_pendulum", "u", &[0.0]),
    own("mga", "params", MGA_PARAMS),
    own(
        "mga",
        "specified",
        &[
            0.688, 0.0, 0.0, 0.688, 0.0, 0.0, 0.688, 0.0, 0.0, 0.688, 0.0, 0.0,
        ],
    ),
    own("mga", "q", MGA_Q),
    own("mga", "u", MGA_U),
    own("mga_symmetric", "params", MGA_PARAMS),
    own(
        "mga_symmetric",
        "specified",
        &[0.688, 0.0, 0.0, 0.688, 0.0, 0.0],
    ),
    own("mga_symmetric", "q", MGA_Q),
    own("mga_symmetric", "u", MGA_U),
    // seed 001 after the port store has gone (CG off the plane of
    // symmetry): m, r_cg, inertia about o, the port, g
    own(
        "aircraft_ejection",
        "params",
        &[
            23_100.0, 0.0, 0.068_571, -0.017_532, 3.2332e4, 2.6412e5, 2.8831e5, 0.0, 713.0, 0.0,
            0.0, -1.76, 0.45, 9.80665,
        ],
    ),
    // level at 3000 m, θ = 0.0859 rad: the Euler parameters
    // (cos θ/2, 0, sin θ/2, 0)
    own(
        "aircraft_ejection",
        "q",
        &[
            0.0,
            0.0,
            -3000.0,
            0.999_077_790_529_919_7,
            0.0,
            0.042_936_796_222_515_075,
            0.0,
        ],
    ),
    own("aircraft_ejection", "u", &[196.4, 0.0, 16.9, 0.0, 0.0, 0.0]),
    // seed 002: the Lynx data set trimmed at μ = 0.1 (`kanegen simulate
    // rotor`), and its tip-path-plane rotor in forward flight
    own("helicopter", "params", &kanegen_rotor_data::LYNX.values),
    own(
        "helicopter",
        "q",
        &[
            0.0,
            0.0,
            0.0,
            -0.033_929_588_487_955,
            0.042_897_486_022_067,
            0.0,
            0.045_363_429_125_303,
            0.007_711_776_484_328,
            -0.002_150_319_648_204,
        ],
    ),
    own(
        "helicopter",
        "u",
        &[
            22.782_222_057_842_65,
            0.0,
            0.977_899_967_863_778,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
    ),
    own(
        "helicopter",
        "inputs",
        &[
            0.212_351_072_788_580,
            -0.006_498_159_176_169,
            0.014_761_818_077_250,
            0.080_147_851_065_921,
        ],
    ),
    own(
        "rotor_tpp",
        "params",
        &[
            7.109_918_630_607_254,
            0.0,
            0.193_231_097_247_62,
            0.0,
            1.5,
            3.0,
            0.001_866_666_666_667,
        ],
    ),
    own("rotor_tpp", "q", &[0.045, 0.008, -0.002]),
    own(
        "rotor_tpp",
        "inputs",
        &[
            0.1, 0.0, -0.05, 0.21, -0.14, -0.0065, 0.015, 0.0, 0.0, 0.0, 0.0, 1.0,
        ],
    ),
    // thrust 25 kN, lift and the ejection's relative velocity
    own(
        "aircraft_ejection",
        "inputs",
        &[
            25_000.0, 0.0, -2.3e5, 0.0, 0.0, 0.0, 0.0, 100.0, 0.0, 10.0, -900.0,
        ],
    ),
];

/// Value `i` of group `group` (of `len` values) of `model`.
pub fn value(model: &str, group: &str, i: usize, len: usize) -> f64 {
    let own = VALUES
        .iter()
        .find(|v| v.model == model && v.group == group && v.values.len() == len)
        .and_then(|v| v.values.get(i));
    match own {
        Some(v) => *v,
        None => default(group, i),
    }
}

/// Whether `model` has its own values for `group` of `len` values.
pub fn has_own(model: &str, group: &str, len: usize) -> bool {
    VALUES
        .iter()
        .any(|v| v.model == model && v.group == group && v.values.len() == len)
}

/// Whether `model` has any values of its own here (the models whose runs
/// the tests require to complete; the others are flown from defaults,
/// which may not be a valid state, and their outcome is only reported).
pub fn has_values(model: &str) -> bool {
    VALUES.iter().any(|v| v.model == model)
}

/// The default of value `i` of a group.
pub fn default(group: &str, i: usize) -> f64 {
    let k = i as f64;
    match group {
        "params" => 1.0,
        "q" | "x" => 0.1 * (k + 1.0),
        "u" => 0.2 - 0.05 * k,
        _ => 0.0,
    }
}

/// Fills `dst` with group `group` of `model` (`dst.len()` values), rounded.
pub fn fill<T: crate::Precision>(model: &str, group: &str, dst: &mut [T]) {
    let len = dst.len();
    for (i, d) in dst.iter_mut().enumerate() {
        *d = T::from_f64(value(model, group, i, len));
    }
}

/// The kernel (of the same model) whose result argument `arg` of `kernel`
/// is, where it is not a group of values: `solve` takes `m` and `f` as
/// `mass_matrix` and `forcing` return them (the firmware and its host test
/// call those first, so that M is the model's, positive definite).
pub fn produced_by(kernel: &str, arg: &str) -> Option<&'static str> {
    match (kernel, arg) {
        ("solve", "m") => Some("mass_matrix"),
        ("solve", "f") => Some("forcing"),
        _ => None,
    }
}
