//! First-order states: a scalar x with a declared rate ẋ = g(q, u, x, t,
//! inputs) (an actuator lag, rotor inflow), coupled into the system.
//!
//! A state is carried as a coordinate of [`System::q`] whose kinematic
//! equation is its rate (so it is in the state vector `[q; u]`, in `rhs`
//! through `qdot`, and in the Jacobians, and forces and outputs may use
//! it), declared after every coordinate so that the states are the last
//! entries of `q`; [`System::states`] lists them for the manifest's
//! `first_order_states` group. Their rates may use the speeds but not the
//! speeds' derivatives.

use super::System;
use crate::expr::Expr;

impl System {
    /// Declares a first-order state (after every coordinate); its rate is
    /// set with [`System::set_qdot`] at its index in [`System::q`].
    /// Returns the state as an expression.
    pub fn state(&mut self, name: &str) -> Expr {
        let e = self.coordinate(name);
        if let Some(&s) = self.q.last() {
            self.states.push(s);
        }
        e
    }
}
