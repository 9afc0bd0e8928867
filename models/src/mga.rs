//! The morphing glide aircraft of seed 000: a fuselage and four telescoping
//! wing segments (left inner/outer WL1, WL2; right inner/outer WR1, WR2),
//! five rigid bodies with six degrees of freedom — the segments' extensions
//! Δ1…Δ4 are prescribed functions of time (the paper's eq. 4). Geometry,
//! frames and parameter choices: `docs/mga-model.md`.
//!
//! Body axes at the fuselage mass centre O1: x forward, y up, z starboard;
//! orientation θ about z, ψ about y′, φ about x″ (eq. 5); ground y up.
//! Speeds: body-axis velocity u, v, w of O1 and body rates p, q, r (r is
//! the pitch rate). The aerodynamic force (drag D, lift L, side force Y,
//! resolved through α and β of O1's velocity) and moment (Mx, My, Mz) act
//! on the fuselage; gravity on every body. Auxiliary speeds along the slides
//! expose the morphing actuators' forces F1…F4.

/// The declaration, the text of `models/kane/mga.kane`.
pub const DECLARATION: &str = include_str!("../kane/mga.kane");

/// Derives the model `mga` from [`DECLARATION`] through the front end's file
/// door (`kanegen_lang::load_str`), the path `kanegen generate --model` takes.
pub fn build() -> Result<kanegen::model::Model, kanegen::Error> {
    kanegen_lang::load_str("models/kane/mga.kane", DECLARATION).map_err(|d| kanegen::Error::Model {
        model: "mga".into(),
        message: d.to_string(),
    })
}

/// The symmetric specialisation (the paper's Δ1 = Δ3, Δ2 = Δ4): the general
/// model with the right wing's extensions identified with the left's.
pub fn build_symmetric() -> Result<kanegen::model::Model, kanegen::Error> {
    let mut identify = Vec::new();
    for (right, left) in [("Delta3", "Delta1"), ("Delta4", "Delta2")] {
        for suffix in ["", "_dot", "_ddot"] {
            identify.push((format!("{right}{suffix}"), format!("{left}{suffix}")));
        }
    }
    let pairs: Vec<(&str, &str)> = identify
        .iter()
        .map(|(a, b)| (a.as_str(), b.as_str()))
        .collect();
    build()?.specialise(
        "mga_symmetric",
        "Morphing glide aircraft (seed 000), symmetric morphing (Δ3 = Δ1, Δ4 = Δ2)",
        &pairs,
    )
}
