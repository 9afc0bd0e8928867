//! The kinematic shorthands `dot([x, y, z]) = v in F` and
//! `dot([…]) = euler_rates(B)`:
//!
//! - `euler_rates` inverts the body rates of every sequence of three
//!   rotations (the six Tait–Bryan and six proper Euler ones): the derived
//!   `qdot` kernel, run through its lowered program, gives angle rates
//!   whose body rates — from the frame's direction cosines built
//!   independently with nalgebra and differentiated numerically,
//!   [ω]× = Rᵀ Ṙ — are the declared ones;
//! - both expand to exactly the equations they stand for: a declaration
//!   with the shorthands emits the same files, byte for byte but the
//!   declaration hash, as the same declaration with the six equations
//!   written out (rigid_body's 3-2-1 and the MGA's z-y-x of its own names
//!   and order).

use kanegen::lowered::LoweredModel;
use kanegen_compare::Worst;
use nalgebra::{Matrix3, Rotation3, Unit, Vector3};
use std::path::Path;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

/// A body on a frame of the given sequence (axes `x`, `y`, `z`), its
/// angles `a`, `b`, `c` and its body rates `p`, `q`, `r`.
fn sequence_model(axes: [char; 3]) -> String {
    let [i, j, k] = axes;
    format!(
        "name seq_{i}{j}{k};
         title \"A body on a {i}-{j}-{k} sequence\";
         inertial N, origin O;
         parameter m \"kg\", I1 \"kg m^2\", I2 \"kg m^2\", I3 \"kg m^2\";
         coordinates a \"rad\", b \"rad\", c \"rad\";
         speeds p \"rad/s\", q \"rad/s\", r \"rad/s\";
         frame B = sequence(N, {i} a, {j} b, {k} c) with angular velocity [p, q, r];
         point G = O;
         body body {{ mass: m, centre: G, frame: B, inertia: diag(I1, I2, I3) in B }}
         kinematics {{ dot([c, a, b]) = euler_rates(B); }}"
    )
}

fn axis(a: char) -> Unit<Vector3<f64>> {
    match a {
        'x' => Vector3::x_axis(),
        'y' => Vector3::y_axis(),
        _ => Vector3::z_axis(),
    }
}

/// The direction cosines of the sequence (columns: B's basis in N's).
fn dcm(axes: [char; 3], angles: [f64; 3]) -> Matrix3<f64> {
    let mut r = Rotation3::identity();
    for (a, t) in axes.into_iter().zip(angles) {
        r *= Rotation3::from_axis_angle(&axis(a), t);
    }
    r.into_inner()
}

/// Evaluates the model's `qdot` kernel at `q`, `u` (other arguments 1).
fn qdot(lowered: &LoweredModel<'_>, q: &[f64], u: &[f64]) -> Vec<f64> {
    let k = lowered
        .kernels
        .iter()
        .find(|k| k.spec.name == "qdot")
        .expect("a qdot kernel");
    let mut inputs = Vec::new();
    for a in &k.spec.args {
        match a.name.as_str() {
            "q" => inputs.extend_from_slice(q),
            "u" => inputs.extend_from_slice(u),
            _ => inputs.extend(std::iter::repeat_n(1.0, a.symbols.len())),
        }
    }
    k.eval(&inputs).expect("qdot has no pivot")
}

#[test]
fn euler_rates_invert_the_body_rates_of_every_three_rotation_sequence() {
    let mut sequences = Vec::new();
    for i in ['x', 'y', 'z'] {
        for j in ['x', 'y', 'z'] {
            for k in ['x', 'y', 'z'] {
                if i != j && j != k {
                    sequences.push([i, j, k]);
                }
            }
        }
    }
    assert_eq!(sequences.len(), 12);
    // away from every sequence's singularity (cos b = 0 or sin b = 0)
    let states = [
        ([0.3, 0.7, -0.4], [0.2, -0.5, 0.9]),
        ([-1.2, -0.45, 2.1], [-1.3, 0.4, 0.25]),
        ([2.8, 1.1, 0.05], [0.0, 0.0, 1.0]),
    ];
    let h = 1e-6;
    for axes in sequences {
        let text = sequence_model(axes);
        let model = kanegen_lang::load_str("seq.kane", &text).unwrap_or_else(|e| panic!("{e}"));
        let lowered = LoweredModel::new(&model).expect("lowers");
        let mut worst = Worst::located();
        for (angles, omega) in states {
            // q = [a, b, c]; the kernel's rates in the coordinates' order
            let rates = qdot(&lowered, &angles, &omega);
            let step = |s: f64| {
                let mut t = angles;
                for (t, r) in t.iter_mut().zip(&rates) {
                    *t += s * h * r;
                }
                dcm(axes, t)
            };
            let r_dot = (step(1.0) - step(-1.0)) / (2.0 * h);
            let w = dcm(axes, angles).transpose() * r_dot;
            let body = [w[(2, 1)], w[(0, 2)], w[(1, 0)]];
            for (k, (got, want)) in body.iter().zip(omega).enumerate() {
                worst.record_at(kanegen_compare::rel_err(*got, want, 1.0), (angles, k));
            }
        }
        let [i, j, k] = axes;
        worst.assert_within(1e-8, &format!("{i}-{j}-{k}: body rates of the angle rates"));
    }
}

/// The files `model` emits, each line holding `model`'s declaration hash
/// dropped.
fn emitted_without_hash(text: &str, name: &str) -> Vec<(String, String)> {
    let model = kanegen_lang::load_str(name, text).unwrap_or_else(|e| panic!("{e}"));
    let (files, _, _) = kanegen::codegen::emit_model(&model).expect("emits");
    files
        .into_iter()
        .map(|f| {
            let kept: Vec<&str> = f
                .contents
                .lines()
                .filter(|l| !l.contains(&model.declaration_hash))
                .collect();
            (f.path, kept.join("\n"))
        })
        .collect()
}

/// `text` with `shorthand` replaced by `written`.
fn written_out(text: &str, shorthand: &str, written: &str) -> String {
    assert!(
        text.contains(shorthand),
        "the declaration holds {shorthand:?}"
    );
    text.replace(shorthand, written)
}

fn assert_same_files(a: &[(String, String)], b: &[(String, String)], what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: the same files");
    for ((pa, ca), (pb, cb)) in a.iter().zip(b) {
        assert_eq!(pa, pb, "{what}");
        assert!(ca == cb, "{what}: {pa} differs beyond its declaration hash");
    }
}

#[test]
fn the_shorthands_expand_to_the_equations_they_stand_for() {
    // rigid_body: the model! body as a file's text
    let rs = std::fs::read_to_string(root().join("models/src/rigid_body.rs")).expect("readable");
    let start = rs.find("model! {").expect("a model! invocation") + "model! {".len();
    let end = rs.rfind('}').expect("its closing brace");
    let body = &rs[start..end];
    let written = written_out(
        &written_out(
            body,
            "dot([x, y, z]) = velocity(G) in N;",
            "dot(x) = dot(velocity(G), N.x);
             dot(y) = dot(velocity(G), N.y);
             dot(z) = dot(velocity(G), N.z);",
        ),
        "dot([phi, theta, psi]) = euler_rates(B);",
        "dot(phi) = p + (q * sin(phi) + r * cos(phi)) * tan(theta);
         dot(theta) = q * cos(phi) - r * sin(phi);
         dot(psi) = (q * sin(phi) + r * cos(phi)) / cos(theta);",
    );
    assert_same_files(
        &emitted_without_hash(body, "models/src/rigid_body.rs"),
        &emitted_without_hash(&written, "models/src/rigid_body.rs"),
        "rigid_body",
    );

    // the MGA: z theta, y psi, x phi, its equations as they were written
    let kane = std::fs::read_to_string(root().join("models/kane/mga.kane")).expect("readable");
    let written = written_out(
        &written_out(
            &kane,
            "dot([x, y, z]) = velocity(O1) in N;",
            "dot(x) = dot(velocity(O1), N.x);
             dot(y) = dot(velocity(O1), N.y);
             dot(z) = dot(velocity(O1), N.z);",
        ),
        "dot([theta, psi, phi]) = euler_rates(B);",
        "dot(theta) = (q * sin(phi) + r * cos(phi)) / cos(psi);
         dot(psi) = q * cos(phi) - r * sin(phi);
         dot(phi) = p + tan(psi) * (q * sin(phi) + r * cos(phi));",
    );
    assert_same_files(
        &emitted_without_hash(&kane, "models/kane/mga.kane"),
        &emitted_without_hash(&written, "models/kane/mga.kane"),
        "mga",
    );
}

/// A component list in a frame gives its components as the rates.
#[test]
fn a_component_list_gives_its_components() {
    let decl = |kinematics: &str| {
        format!(
            "name cart; title \"A point mass\"; inertial N, origin O;
             parameter m \"kg\";
             coordinates x \"m\", y \"m\", z \"m\";
             speeds u \"m/s\", v \"m/s\", w \"m/s\";
             point P = O + [x, y, z] in N;
             particle bob {{ mass: m, at: P }}
             kinematics {{ {kinematics} }}"
        )
    };
    assert_same_files(
        &emitted_without_hash(&decl("dot([x, y, z]) = [u, v, w] in N;"), "cart.kane"),
        &emitted_without_hash(&decl("dot(x) = u; dot(y) = v; dot(z) = w;"), "cart.kane"),
        "cart",
    );
}
