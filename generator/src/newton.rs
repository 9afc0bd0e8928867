//! Implicit scalar unknowns solved symbolically by a fixed number of Newton
//! steps: x ← x − g(x)/g′(x) from a start value, g′ by differentiation.
//! The kernels evaluate the unrolled iteration (no loop, no convergence
//! test), so a declaration chooses the number of steps; the residual of
//! the last iterate is returned for an output that monitors convergence.
//! The declaration language's `implicit` item and the mounted rotor's
//! momentum inflow (`crate::rotor::mounted`) use it.

use crate::expr::{Context, Expr, Symbol};
use std::collections::HashMap;

/// `steps` Newton steps on `residual` (an expression in the unknown `x`)
/// from `start`: returns the last iterate and the residual there.
pub fn newton(
    c: &mut Context,
    residual: Expr,
    x: Symbol,
    start: Expr,
    steps: usize,
) -> (Expr, Expr) {
    let slope = c.diff(residual, x);
    let mut at = start;
    for _ in 0..steps {
        let map = HashMap::from([(x, at)]);
        let g = c.subst(residual, &map);
        let dg = c.subst(slope, &map);
        let step = c.div(g, dg);
        at = c.sub(at, step);
    }
    let g = c.subst(residual, &HashMap::from([(x, at)]));
    (at, g)
}
