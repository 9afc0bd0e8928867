//! The 3-vector and 3×3-matrix algebra the reference modules share, by
//! value on plain arrays (`[f64; 3]`, rows first), written out so every
//! product sums in the order x, y, z, and [`solve_linear`], their one
//! dense linear solve. Algebra only: no dynamics here, so
//! the references stay independent derivations.

/// A 3-vector.
pub type Vec3 = [f64; 3];
/// A 3×3 matrix, row-major.
pub type Mat3 = [[f64; 3]; 3];

/// a · b.
pub fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// |a|.
pub fn norm(a: Vec3) -> f64 {
    dot(a, a).sqrt()
}

/// a × b.
pub fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// a + b.
pub fn add(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// a − b.
pub fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// s a.
pub fn scale(a: Vec3, s: f64) -> Vec3 {
    [a[0] * s, a[1] * s, a[2] * s]
}

/// `[r×]`, the matrix with `[r×] x = r × x`.
pub fn skew(r: Vec3) -> Mat3 {
    [[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]]
}

/// A x.
pub fn mat_vec(a: &Mat3, x: Vec3) -> Vec3 {
    [dot(a[0], x), dot(a[1], x), dot(a[2], x)]
}

/// A B.
pub fn mat_mul(a: &Mat3, b: &Mat3) -> Mat3 {
    let mut c = [[0.0; 3]; 3];
    for (i, row) in c.iter_mut().enumerate() {
        for (j, cij) in row.iter_mut().enumerate() {
            *cij = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

/// Aᵀ.
pub fn transpose(a: &Mat3) -> Mat3 {
    let mut t = [[0.0; 3]; 3];
    for (i, row) in t.iter_mut().enumerate() {
        for (j, tij) in row.iter_mut().enumerate() {
            *tij = a[j][i];
        }
    }
    t
}

/// A + B.
pub fn mat_add(a: &Mat3, b: &Mat3) -> Mat3 {
    let mut c = *a;
    for (rc, rb) in c.iter_mut().zip(b) {
        for (x, y) in rc.iter_mut().zip(rb) {
            *x += y;
        }
    }
    c
}

/// A − B.
pub fn mat_sub(a: &Mat3, b: &Mat3) -> Mat3 {
    mat_add(a, &mat_scale(b, -1.0))
}

/// s A.
pub fn mat_scale(a: &Mat3, s: f64) -> Mat3 {
    let mut c = *a;
    for row in c.iter_mut() {
        for x in row.iter_mut() {
            *x *= s;
        }
    }
    c
}

/// Explicit inverse of a 3×3 matrix by the adjugate (cofactor transpose)
/// divided by the determinant (no check: the references invert inertias).
pub fn inverse3(a: &Mat3) -> Mat3 {
    let c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
    let c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
    let c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
    let det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
    let c10 = a[0][2] * a[2][1] - a[0][1] * a[2][2];
    let c11 = a[0][0] * a[2][2] - a[0][2] * a[2][0];
    let c12 = a[0][1] * a[2][0] - a[0][0] * a[2][1];
    let c20 = a[0][1] * a[1][2] - a[0][2] * a[1][1];
    let c21 = a[0][2] * a[1][0] - a[0][0] * a[1][2];
    let c22 = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    let s = 1.0 / det;
    [
        [c00 * s, c10 * s, c20 * s],
        [c01 * s, c11 * s, c21 * s],
        [c02 * s, c12 * s, c22 * s],
    ]
}

/// Solves `A x = b` by Gaussian elimination with partial pivoting (row
/// swaps to the largest remaining pivot in each column), then back
/// substitution. Panics on an exactly singular matrix.
pub fn solve_linear<const N: usize>(mut a: [[f64; N]; N], mut b: [f64; N]) -> [f64; N] {
    for col in 0..N {
        let piv = (col..N)
            .max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))
            .expect("non-empty pivot range");
        a.swap(col, piv);
        b.swap(col, piv);
        let d = a[col][col];
        assert!(d != 0.0, "singular matrix");
        for row in col + 1..N {
            let f = a[row][col] / d;
            if f != 0.0 {
                let pivot_row = a[col];
                for (x, y) in a[row][col..].iter_mut().zip(&pivot_row[col..]) {
                    *x -= f * y;
                }
                b[row] -= f * b[col];
            }
        }
    }
    let mut x = [0.0; N];
    for row in (0..N).rev() {
        let s: f64 = (row + 1..N).map(|k| a[row][k] * x[k]).sum();
        x[row] = (b[row] - s) / a[row][row];
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::TestRng;

    #[test]
    fn gaussian_elimination_solves_and_pivots() {
        let mut rng = TestRng::new(17);
        for _ in 0..50 {
            let mut a = [[0.0; 6]; 6];
            for row in a.iter_mut() {
                for x in row.iter_mut() {
                    *x = rng.uniform(-1.0, 1.0);
                }
            }
            let x: [f64; 6] = std::array::from_fn(|_| rng.uniform(-5.0, 5.0));
            let b: [f64; 6] = std::array::from_fn(|i| (0..6).map(|k| a[i][k] * x[k]).sum());
            let y = solve_linear(a, b);
            for k in 0..6 {
                assert!((x[k] - y[k]).abs() < 1e-9, "{x:?} vs {y:?}");
            }
        }
        // A zero leading pivot needs the row swap.
        let a = [[0.0, 1.0], [2.0, 3.0]];
        assert_eq!(solve_linear(a, [4.0, 14.0]), [1.0, 4.0]);
        let mut a = [[0.0; 6]; 6];
        for (i, row) in a.iter_mut().enumerate() {
            row[(i + 1) % 6] = (i + 1) as f64;
        }
        assert_eq!(solve_linear(a, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]), [1.0; 6]);
    }
}
