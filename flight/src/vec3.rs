//! The f64 3-vector and 3×3-matrix helpers of the flight code (and of the
//! simulations built on it): plain arrays, no heap, no panic, no indexing.
//! One module, so that every dot product sums in the same order.

/// A 3-vector.
pub type Vec3 = [f64; 3];
/// A 3×3 matrix, rows first.
pub type Mat3 = [[f64; 3]; 3];

/// a · b, summed x, y, z.
#[inline]
pub fn dot(a: &Vec3, b: &Vec3) -> f64 {
    let ([a0, a1, a2], [b0, b1, b2]) = (*a, *b);
    a0 * b0 + a1 * b1 + a2 * b2
}

/// a × b.
#[inline]
pub fn cross(a: &Vec3, b: &Vec3) -> Vec3 {
    let ([a0, a1, a2], [b0, b1, b2]) = (*a, *b);
    [a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0]
}

/// m v.
#[inline]
pub fn mat_vec(m: &Mat3, v: &Vec3) -> Vec3 {
    let [r0, r1, r2] = m;
    [dot(r0, v), dot(r1, v), dot(r2, v)]
}

/// m⁻¹ by cofactors, or `None` when the determinant is zero or not finite.
pub fn inverse3(m: &Mat3) -> Option<Mat3> {
    let [[a, b, c], [d, e, f], [g, h, i]] = *m;
    let co = [
        [e * i - f * h, c * h - b * i, b * f - c * e],
        [f * g - d * i, a * i - c * g, c * d - a * f],
        [d * h - e * g, b * g - a * h, a * e - b * d],
    ];
    let [[c00, _, _], [c10, _, _], [c20, _, _]] = co;
    let det = a * c00 + b * c10 + c * c20;
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let mut out = [[0.0; 3]; 3];
    for (o, r) in out.iter_mut().zip(co.iter()) {
        for (x, y) in o.iter_mut().zip(r.iter()) {
            *x = y / det;
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cross_is_orthogonal_and_the_inverse_inverts() {
        let (a, b) = ([1.0, -2.0, 0.5], [0.3, 4.0, -1.0]);
        let c = cross(&a, &b);
        assert!(dot(&a, &c).abs() < 1e-12 && dot(&b, &c).abs() < 1e-12);
        let m = [[4.0, 1.0, 0.5], [1.0, 3.0, -0.2], [0.5, -0.2, 2.0]];
        let inv = inverse3(&m).expect("regular");
        for (i, col) in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
            .iter()
            .enumerate()
        {
            let x = mat_vec(&m, &mat_vec(&inv, col));
            for (j, v) in x.iter().enumerate() {
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((v - want).abs() < 1e-12);
            }
        }
        assert_eq!(
            inverse3(&[[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 0.0, 1.0]]),
            None
        );
    }
}
