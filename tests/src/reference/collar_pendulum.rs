//! A pendulum with a driven collar: prescribed motion and the forces that
//! maintain it, by hand with Newton–Euler.
//!
//! # System
//!
//! A uniform rod (mass `M`, length `L`) is pinned at the inertial origin `O`
//! and swings in the vertical plane; `θ` is its angle from the downward
//! vertical (`N` has `y` up). A collar (a particle of mass `m`) is driven
//! along the rod so that its distance from the pin is the prescribed
//! function `r(t)`. Gravity `g` acts along `−y`.
//!
//! Unit vectors: `e_r = (sin θ, −cos θ)` along the rod (outward) and
//! `e_θ = (cos θ, sin θ)`, with `ė_r = θ̇ e_θ`, `ė_θ = −θ̇ e_r`, and
//! `e_r × e_θ = +z`.
//!
//! # Derivation
//!
//! The collar's acceleration is `(r̈ − r θ̇²) e_r + (r θ̈ + 2 ṙ θ̇) e_θ`. The
//! rod acts on it with the drive force `F e_r` (the actuator holding it on
//! its prescribed path) and the normal force `N_t e_θ`; gravity contributes
//! `m g cos θ` along `e_r` and `−m g sin θ` along `e_θ`. Newton for the
//! collar:
//!
//! ```text
//! F   = m (r̈ − r θ̇² − g cos θ)
//! N_t = m (r θ̈ + 2 ṙ θ̇ + g sin θ)
//! ```
//!
//! The rod (moment of inertia `M L²/3` about the pin) feels gravity at its
//! centre, torque `−M g (L/2) sin θ`, and the reactions `−F e_r` (no torque:
//! it acts along the rod) and `−N_t e_θ` at `r e_r` (torque `−r N_t`):
//!
//! ```text
//! (M L²/3) θ̈ = −M g (L/2) sin θ − r N_t
//! ```
//!
//! Eliminating `N_t`:
//!
//! ```text
//! θ̈ = −[(M L/2 + m r) g sin θ + 2 m r ṙ θ̇] / (M L²/3 + m r²)
//! ```

/// Parameters: rod mass `big_m`, collar mass `m`, rod length `l`, gravity `g`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CollarPendulum {
    /// Rod mass M.
    pub big_m: f64,
    /// Collar mass m.
    pub m: f64,
    /// Rod length L.
    pub l: f64,
    /// Gravitational acceleration.
    pub g: f64,
}

/// The prescribed collar position: distance `r`, rate `ṙ`, acceleration `r̈`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Prescribed {
    /// r
    pub r: f64,
    /// ṙ
    pub r_dot: f64,
    /// r̈
    pub r_ddot: f64,
}

impl CollarPendulum {
    /// θ̈ at angle `theta`, rate `omega`.
    pub fn theta_ddot(&self, theta: f64, omega: f64, p: Prescribed) -> f64 {
        let num = (self.big_m * self.l / 2.0 + self.m * p.r) * self.g * theta.sin()
            + 2.0 * self.m * p.r * p.r_dot * omega;
        let den = self.big_m * self.l * self.l / 3.0 + self.m * p.r * p.r;
        -num / den
    }

    /// The drive force `F` (along the rod, outward) and normal force `N_t`
    /// (along `e_θ`) the rod exerts on the collar.
    pub fn collar_forces(&self, theta: f64, omega: f64, p: Prescribed) -> (f64, f64) {
        let acc = self.theta_ddot(theta, omega, p);
        let f = self.m * (p.r_ddot - p.r * omega * omega - self.g * theta.cos());
        let nt = self.m * (p.r * acc + 2.0 * p.r_dot * omega + self.g * theta.sin());
        (f, nt)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kanegen_loops::integrate::rk4_infallible;

    /// The system of the static checks.
    const SYSTEM: CollarPendulum = CollarPendulum {
        big_m: 2.0,
        m: 0.5,
        l: 1.5,
        g: 9.81,
    };

    /// The collar held still at `r`.
    fn held_at(r: f64) -> Prescribed {
        Prescribed {
            r,
            r_dot: 0.0,
            r_ddot: 0.0,
        }
    }

    /// With the collar held still at the pin the rod is a compound
    /// pendulum: θ̈ = −(3 g / 2 L) sin θ.
    #[test]
    fn collar_at_the_pin_leaves_a_compound_pendulum() {
        let s = SYSTEM;
        let p = held_at(0.0);
        let want = -1.5 * 9.81 / 1.5 * 0.7f64.sin();
        assert!((s.theta_ddot(0.7, 0.3, p) - want).abs() < 1e-12);
    }

    /// Hanging straight down at rest with the collar held still, the drive
    /// force carries the collar's weight (F = −m g: the rod pulls it up
    /// along −e_r) and there is no normal force.
    #[test]
    fn hanging_at_rest_the_drive_carries_the_weight() {
        let s = SYSTEM;
        let p = held_at(0.8);
        let (f, nt) = s.collar_forces(0.0, 0.0, p);
        assert!((f + 0.5 * 9.81).abs() < 1e-12);
        assert!(nt.abs() < 1e-12);
    }

    /// Angular momentum about the pin, H = (M L²/3 + m r²) θ̇, changes only
    /// by the gravity torque: dH/dt = −(M L/2 + m r) g sin θ — checked by a
    /// central difference along a prescribed r(t) = 0.5 + 0.2 sin 3t.
    #[test]
    fn angular_momentum_balance_about_the_pin() {
        let s = CollarPendulum {
            big_m: 1.2,
            m: 0.7,
            l: 2.0,
            g: 9.81,
        };
        let pres = |t: f64| Prescribed {
            r: 0.5 + 0.2 * (3.0 * t).sin(),
            r_dot: 0.6 * (3.0 * t).cos(),
            r_ddot: -1.8 * (3.0 * t).sin(),
        };
        // integrate (θ, ω) with RK4 and compare dH/dt with the torque
        let f = |t: f64, x: [f64; 2]| [x[1], s.theta_ddot(x[0], x[1], pres(t))];
        let h = |t: f64, x: [f64; 2]| {
            let p = pres(t);
            (s.big_m * s.l * s.l / 3.0 + s.m * p.r * p.r) * x[1]
        };
        let dt = 1e-4;
        let mut x = [0.4, -0.2];
        let mut t = 0.0;
        let mut traj = vec![(t, x)];
        for _ in 0..20_000 {
            x = rk4_infallible(|t, y| f(t, *y), t, dt, &x);
            t += dt;
            traj.push((t, x));
        }
        for w in traj.windows(3).step_by(997) {
            let (t0, x0) = w[0];
            let (t1, x1) = w[1];
            let (t2, x2) = w[2];
            let dh = (h(t2, x2) - h(t0, x0)) / (t2 - t0);
            let p = pres(t1);
            let torque = -(s.big_m * s.l / 2.0 + s.m * p.r) * s.g * x1[0].sin();
            assert!((dh - torque).abs() < 1e-6, "dH/dt {dh} vs torque {torque}");
        }
    }
}
