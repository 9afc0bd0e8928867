//! The hand-written Newton–Euler MGA (`kanegen_tests::reference::mga`) at
//! a point given in the kernels' argument layout (`params` with g last,
//! `specified` Δₖ, Δ̇ₖ, Δ̈ₖ per slide, `inputs` D, L, Y, Mx, My, Mz).
//! Included (`#[path]`) by `benches/peers.rs` and `tests/agree.rs`.

use kanegen_tests::reference::mga::{Aero, MgaParams, Morphing};

/// The reference's parameters (documented geometry, the kernels' g),
/// state `[q; u]`, morphing and loads.
pub fn hand_written_mga(
    params: &[f64; 9],
    q: &[f64; 6],
    u: &[f64; 6],
    s: &[f64; 12],
    i: &[f64; 6],
) -> (MgaParams, [f64; 12], Morphing, Aero) {
    let params = MgaParams {
        g: params[8],
        ..MgaParams::documented()
    };
    let mut state = [0.0; 12];
    state[..6].copy_from_slice(q);
    state[6..].copy_from_slice(u);
    let morph = Morphing {
        delta: [s[0], s[3], s[6], s[9]],
        delta_dot: [s[1], s[4], s[7], s[10]],
        delta_ddot: [s[2], s[5], s[8], s[11]],
    };
    let aero = Aero::new([i[0], i[1], i[2]], [i[3], i[4], i[5]]);
    (params, state, morph, aero)
}
