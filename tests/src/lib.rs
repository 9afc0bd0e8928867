//! Hand-written reference dynamics from the papers and independent
//! derivations, used by the integration tests in `tests/tests/`.
pub mod kernel_points;
pub mod random_expr;

pub mod reference;
