//! Seed 002, Chen's Table 1: the Earth-to-body direction-cosine matrix
//! `L_B-E` as printed against the product of the three elementary rotations
//! (ψ about z, then θ about y, then φ about x), the reference's
//! `dcm_body_from_inertial`. Row 2 is printed with `sin ψ` in two places
//! where the rotation has `cos ψ` (docs/paper-notes.md, seed 002).

use kanegen_tests::reference::rigid_body::dcm_body_from_inertial;

type M3 = [[f64; 3]; 3];

/// Table 1's `L_B-E` transcribed as printed (`fixed = false`), or with the
/// two `sin ψ` of row 2 read as `cos ψ` (`fixed = true`).
fn table1(theta: f64, phi: f64, psi: f64, fixed: bool) -> M3 {
    let (sf, cf) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = psi.sin_cos();
    // printed: sinθ sinφ sinψ − cosφ sinψ | sinθ sinφ sinψ + cosφ sinψ
    let (a, b) = if fixed { (cp, cp) } else { (sp, sp) };
    [
        [ct * cp, ct * sp, -st],
        [st * sf * a - cf * sp, st * sf * sp + cf * b, sf * ct],
        [st * cf * cp + sf * sp, st * cf * sp - sf * cp, cf * ct],
    ]
}

fn angles() -> Vec<(f64, f64, f64)> {
    // a deterministic spread over the attitudes a helicopter flies
    (0..200)
        .map(|k| {
            let k = k as f64;
            (
                1.2 * (0.37 * k).sin(),
                2.9 * (0.53 * k + 0.2).sin(),
                3.1 * (0.71 * k + 0.4).sin(),
            )
        })
        .collect()
}

fn max_abs_diff(a: &M3, b: &M3) -> f64 {
    (0..9)
        .map(|k| (a[k / 3][k % 3] - b[k / 3][k % 3]).abs())
        .fold(0.0, kanegen_compare::nan_max)
}

#[test]
fn corrected_row_two_is_the_rotation_product() {
    for (theta, phi, psi) in angles() {
        let d = max_abs_diff(
            &table1(theta, phi, psi, true),
            &dcm_body_from_inertial(phi, theta, psi),
        );
        assert!(
            d < 1e-15,
            "corrected Table 1 differs by {d} at ({theta}, {phi}, {psi})"
        );
    }
}

#[test]
fn printed_row_two_is_not_a_rotation() {
    let mut off = 0;
    for (theta, phi, psi) in angles() {
        let l = table1(theta, phi, psi, false);
        let norm2: f64 = l[1].iter().map(|x| x * x).sum();
        if (norm2 - 1.0).abs() > 1e-3 {
            off += 1;
        }
    }
    // row 2 is a unit vector only where sin ψ = cos ψ happens to hold
    assert!(
        off > 180,
        "printed row 2 not unit at only {off} of 200 attitudes"
    );
}
