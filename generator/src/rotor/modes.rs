//! Linearised tip-path-plane modes: the eigenvalues (per rev) of
//! a″ + D a′ + K a = f, i.e. of [[0, I], [−K, −D]], with D and K the
//! derived matrices evaluated at given γ, P², ε, K1, μ (the hinge spring
//! follows from P², the hover flapping frequency); and the small dense
//! numerics they need (a linear solve, the eigenvalues of a real matrix),
//! by nalgebra.

// index arithmetic is the natural form of these dense algorithms
#![allow(clippy::needless_range_loop)]

use super::{derive, names, Derivation, Options};
use crate::expr::Symbol;
use std::collections::HashMap;

/// x = A⁻¹ b for a fixed-size A ([`solve_dyn`]; NaNs if A is singular).
pub fn solve<const N: usize>(a: &[[f64; N]; N], b: &[f64; N]) -> [f64; N] {
    let rows: Vec<Vec<f64>> = a.iter().map(|r| r.to_vec()).collect();
    let mut out = [f64::NAN; N];
    if let Some(x) = solve_dyn(&rows, b) {
        out.copy_from_slice(&x);
    }
    out
}

/// x = A⁻¹ b for a square A given by rows (LU with partial pivoting,
/// nalgebra); `None` if A is singular or not square.
pub fn solve_dyn(a: &[Vec<f64>], b: &[f64]) -> Option<Vec<f64>> {
    let n = b.len();
    if a.len() != n || a.iter().any(|r| r.len() != n) {
        return None;
    }
    let m = nalgebra::DMatrix::from_fn(n, n, |i, j| a[i][j]);
    let x = m.lu().solve(&nalgebra::DVector::from_column_slice(b))?;
    x.iter()
        .all(|v| v.is_finite())
        .then(|| x.iter().copied().collect())
}

/// Why the eigenvalues could not be computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ModesError {
    /// A row's length is not the number of rows.
    #[error("the matrix is not square ({rows} rows, one of {len} entries)")]
    NotSquare {
        /// Rows.
        rows: usize,
        /// The length of the first row that differs.
        len: usize,
    },
    /// The QR iteration of the real Schur decomposition did not converge.
    #[error("the QR iteration did not converge")]
    NoConvergence,
}

/// The eigenvalues (re, im) of a real square matrix given by rows, sorted
/// by decreasing real part, then imaginary part: nalgebra's real Schur
/// decomposition (Hessenberg reduction, Francis double-shift QR); an error
/// if it does not converge.
pub fn eigenvalues(a: &[Vec<f64>]) -> Result<Vec<(f64, f64)>, ModesError> {
    let n = a.len();
    if let Some(r) = a.iter().find(|r| r.len() != n) {
        return Err(ModesError::NotSquare {
            rows: n,
            len: r.len(),
        });
    }
    let m = nalgebra::DMatrix::from_fn(n, n, |i, j| a[i][j]);
    let schur = nalgebra::Schur::try_new(m, f64::EPSILON, 100 * n.max(1))
        .ok_or(ModesError::NoConvergence)?;
    let mut ev: Vec<(f64, f64)> = schur
        .complex_eigenvalues()
        .iter()
        .map(|z| (z.re, z.im))
        .collect();
    ev.sort_by(|x, y| y.0.total_cmp(&x.0).then(y.1.total_cmp(&x.1)));
    Ok(ev)
}

/// The rotor parameters of a mode calculation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlapParameters {
    /// Lock number γ.
    pub gamma: f64,
    /// Hover flapping frequency squared P² (per rev²): the a0 stiffness at
    /// μ = 0; the hinge spring K_β/(I_βΩ²) is what makes it so.
    pub p2: f64,
    /// Hinge offset ε.
    pub epsilon: f64,
    /// Pitch–flap coupling K1.
    pub k1: f64,
    /// R M_β/I_β (3/(2(1 − ε)) for a uniform blade).
    pub mbeta: f64,
    /// Advance ratio μ.
    pub mu: f64,
}

/// D and K evaluated, plus the hinge spring that gives P².
#[derive(Clone, Debug)]
pub struct FlapMatrices {
    /// K_β/(I_βΩ²).
    pub kbeta: f64,
    /// D (per rev).
    pub d: [[f64; 3]; 3],
    /// K (per rev²).
    pub k: [[f64; 3]; 3],
}

/// A reusable evaluator of the derived D, K.
pub struct FlapModel {
    derivation: Derivation,
}

impl Default for FlapModel {
    fn default() -> Self {
        FlapModel::new()
    }
}

impl FlapModel {
    /// Derives the tip-path-plane equations (exact in ε).
    pub fn new() -> FlapModel {
        FlapModel {
            derivation: derive(Options::EXACT),
        }
    }

    /// The derivation behind it.
    pub fn derivation(&self) -> &Derivation {
        &self.derivation
    }

    fn eval(&self, e: crate::Expr, v: &HashMap<&str, f64>) -> f64 {
        let c = &self.derivation.ctx;
        c.eval(e, &|s: Symbol| {
            v.get(c.symbol_name(s)).copied().unwrap_or(0.0)
        })
    }

    /// D and K at the parameters, the hinge spring solved from P².
    pub fn matrices(&self, p: &FlapParameters) -> FlapMatrices {
        let mut v: HashMap<&str, f64> = HashMap::from([
            (names::GAMMA, p.gamma),
            (names::EPSILON, p.epsilon),
            (names::K1, p.k1),
            (names::MBETA, p.mbeta),
            (names::KBETA, 0.0),
            (names::MU, 0.0),
        ]);
        let t = &self.derivation.tpp;
        // K00 at hover is linear in kbeta with unit coefficient
        let k00 = self.eval(t.k[0][0], &v);
        let kbeta = p.p2 - k00;
        v.insert(names::KBETA, kbeta);
        v.insert(names::MU, p.mu);
        let d = t.d.map(|r| r.map(|e| self.eval(e, &v)));
        let k = t.k.map(|r| r.map(|e| self.eval(e, &v)));
        FlapMatrices { kbeta, d, k }
    }

    /// The six eigenvalues (per rev) of [[0, I], [−K, −D]].
    pub fn modes(&self, p: &FlapParameters) -> Result<Vec<(f64, f64)>, ModesError> {
        let m = self.matrices(p);
        eigenvalues(&state_matrix(&m.d, &m.k))
    }
}

/// The first-order state matrix [[0, I], [−K, −D]] of a″ + D a′ + K a = f.
pub fn state_matrix(d: &[[f64; 3]; 3], k: &[[f64; 3]; 3]) -> Vec<Vec<f64>> {
    let mut a = vec![vec![0.0; 6]; 6];
    for i in 0..3 {
        a[i][i + 3] = 1.0;
        for j in 0..3 {
            a[i + 3][j] = -k[i][j];
            a[i + 3][j + 3] = -d[i][j];
        }
    }
    a
}

/// Text of a mode table: eigenvalue (per rev), frequency and damping ratio
/// of each complex pair or real root.
pub fn describe(ev: &[(f64, f64)]) -> String {
    let mut s =
        String::from("| eigenvalue (per rev) | |λ| (per rev) | damping ratio ζ |\n|---|---|---|\n");
    for &(re, im) in ev {
        if im < 0.0 {
            continue;
        }
        let mag = re.hypot(im);
        let zeta = if mag > 0.0 { -re / mag } else { 0.0 };
        let txt = if im == 0.0 {
            format!("{re:+.4}")
        } else {
            format!("{re:+.4} ± {im:.4} i")
        };
        s.push_str(&format!("| {txt} | {mag:.4} | {zeta:.4} |\n"));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eigenvalues_of_a_companion_matrix_are_the_polynomial_roots() {
        // (s − 1)(s + 2)(s² + 2s + 5) = s⁴ + 3s³ + 5s² + 11s − 10... build
        // from roots: 1, −2, −1 ± 2i
        let c = [3.0, 5.0, 1.0, -10.0]; // s⁴ + 3s³ + 5s² + s − 10
                                        // check the coefficients first: (s − 1)(s + 2) = s² + s − 2
                                        // (s² + s − 2)(s² + 2s + 5) = s⁴ + 3s³ + 5s² + s − 10
        let mut a = vec![vec![0.0; 4]; 4];
        for (j, cj) in c.iter().enumerate() {
            a[0][j] = -cj;
        }
        for i in 1..4 {
            a[i][i - 1] = 1.0;
        }
        let ev = eigenvalues(&a).expect("converges");
        let want = [(1.0, 0.0), (-1.0, 2.0), (-1.0, -2.0), (-2.0, 0.0)];
        for (g, w) in ev.iter().zip(want) {
            assert!(
                (g.0 - w.0).abs() < 1e-12 && (g.1 - w.1).abs() < 1e-12,
                "{ev:?}"
            );
        }
    }

    #[test]
    fn solve_recovers_a_known_solution() {
        let a = [[0.0, 2.0, 1.0], [1.0, -1.0, 3.0], [4.0, 1.0, 1.0]];
        let x = [1.5, -2.0, 0.25];
        let b: Vec<f64> = a
            .iter()
            .map(|r| r.iter().zip(&x).map(|(p, q)| p * q).sum())
            .collect();
        let got = solve(&a, &[b[0], b[1], b[2]]);
        for i in 0..3 {
            assert!((got[i] - x[i]).abs() < 1e-14);
        }
    }

    #[test]
    fn hover_articulated_modes_are_the_classical_ones() {
        // e = 0, no spring, no δ3, hover: β″ + (γ/8)β′ + β = 0 for every
        // blade: the coning root −γ/16 ± i√(1 − (γ/16)²), and in the
        // non-rotating frame the cyclic ones shifted by ±i
        let m = FlapModel::new();
        let p = FlapParameters {
            gamma: 8.0,
            p2: 1.0,
            epsilon: 0.0,
            k1: 0.0,
            mbeta: 1.5,
            mu: 0.0,
        };
        let ev = m.modes(&p).expect("modes");
        let g: f64 = 8.0 / 16.0;
        let w = (1.0 - g * g).sqrt();
        for want in [(-g, w), (-g, w + 1.0), (-g, w - 1.0)] {
            assert!(
                ev.iter()
                    .any(|e| (e.0 - want.0).abs() < 1e-10
                        && (e.1.abs() - want.1.abs()).abs() < 1e-10),
                "{want:?} not in {ev:?}"
            );
        }
        assert!(m.matrices(&p).kbeta.abs() < 1e-15);
    }
}
