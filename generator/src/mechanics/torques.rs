//! Constraint torques, the angular counterpart of constraint forces: an
//! unknown magnitude times a direction, acting on a frame's body, brought
//! into evidence by an auxiliary angular velocity (terms in auxiliary
//! speeds added to a frame's angular velocity, and so to every frame
//! declared from it and, through the transport theorem, to the velocities
//! of the points fixed in them). Like constraint forces they enter only
//! the auxiliary speeds' equations, which the `constraint_forces` kernel
//! solves for every magnitude.

use super::{FrameId, System, Vector};
use crate::expr::Expr;

impl System {
    /// Declares the magnitude of a constraint torque (an unknown of the
    /// auxiliary speeds' equations).
    pub fn constraint_torque(&mut self, name: &str) -> Expr {
        self.ctx.var(name)
    }

    /// Applies the constraint torque `magnitude · direction` to the body of
    /// frame `on`.
    pub fn apply_constraint_torque(&mut self, magnitude: Expr, on: FrameId, direction: Vector) {
        let load = self.constraint_load(magnitude, on, direction);
        self.constraint_torques.extend(load);
    }

    /// Adds auxiliary-speed terms to a frame's angular velocity relative to
    /// its parent (so to its inertial angular velocity and that of every
    /// frame declared from it).
    pub fn auxiliary_angular_velocity(&mut self, f: FrameId, w: Vector) {
        self.frames[f.0].auxiliary.0.extend(w.0);
    }
}
