//! The rigid aircraft's state as the simulations fly it, and its attitude:
//! NED position of the reference point o, attitude quaternion (body → NED,
//! w x y z: no singularity at θ = 90°, which the cobra passes), body-axis
//! velocity of o and body rates; the direction-cosine matrix, 3-2-1 Euler
//! angles, air angles and headings read from it, and the angle wrap. Its
//! array ([`State::to_array`]) is the generated `aircraft_ejection`
//! kernels' `[q; u]`: the quaternion's rate and its renormalisation are
//! those kernels' (`kanegen_loops::fighter`), not this module's. One
//! module for the scenarios (`scenarios/src/fighter/`) and the flight
//! tests, `no_std` (libm) like the rest of the crate.

use crate::saturate;
use crate::vec3::{mat_vec, Mat3, Vec3};

/// The aircraft state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// NED position of o, m.
    pub pos: Vec3,
    /// Attitude quaternion, body → NED, (w, x, y, z).
    pub quat: [f64; 4],
    /// Velocity of o, body axes, m/s.
    pub v: Vec3,
    /// Body rates (p, q, r), rad/s.
    pub w: Vec3,
}

/// Values in [`State::to_array`].
pub const STATE_LEN: usize = 13;

/// Body → NED rotation matrix of a unit quaternion (w, x, y, z).
pub fn dcm(q: &[f64; 4]) -> Mat3 {
    let [w, x, y, z] = *q;
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

/// The quaternion of 3-2-1 Euler angles (roll, pitch, yaw), rad.
pub fn quat_from_euler(roll: f64, pitch: f64, yaw: f64) -> [f64; 4] {
    let (sr, cr) = (libm::sin(roll / 2.0), libm::cos(roll / 2.0));
    let (sp, cp) = (libm::sin(pitch / 2.0), libm::cos(pitch / 2.0));
    let (sy, cy) = (libm::sin(yaw / 2.0), libm::cos(yaw / 2.0));
    [
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    ]
}

/// An angle wrapped into (−π, π] (the remainder is exact).
pub fn wrap(angle: f64) -> f64 {
    let two_pi = 2.0 * core::f64::consts::PI;
    let mut a = libm::fmod(angle, two_pi);
    if a > core::f64::consts::PI {
        a -= two_pi;
    } else if a <= -core::f64::consts::PI {
        a += two_pi;
    }
    a
}

impl State {
    /// The body → NED rotation matrix.
    pub fn dcm(&self) -> Mat3 {
        dcm(&self.quat)
    }
    /// The local vertical (down) in body axes.
    pub fn down(&self) -> Vec3 {
        let [_, _, row] = self.dcm();
        row
    }
    /// 3-2-1 Euler angles (roll, pitch, yaw), rad.
    pub fn euler(&self) -> (f64, f64, f64) {
        let [[c00, _, _], [c10, _, _], [c20, c21, c22]] = self.dcm();
        (
            libm::atan2(c21, c22),
            -libm::asin(saturate(c20, -1.0, 1.0)),
            libm::atan2(c10, c00),
        )
    }
    /// Elevation of the nose in the vertical plane of the initial heading
    /// (passes 90° when the nose goes beyond vertical), rad.
    pub fn nose_elevation(&self) -> f64 {
        let [[c00, _, _], _, [c20, _, _]] = self.dcm();
        libm::atan2(-c20, c00)
    }
    /// Velocity of o in NED, m/s.
    pub fn velocity_ned(&self) -> Vec3 {
        mat_vec(&self.dcm(), &self.v)
    }
    /// Altitude (−down), m.
    pub fn altitude(&self) -> f64 {
        let [_, _, d] = self.pos;
        -d
    }
    /// Airspeed |v|, m/s.
    pub fn airspeed(&self) -> f64 {
        let [u, v, w] = self.v;
        libm::sqrt(u * u + v * v + w * w)
    }
    /// α, rad.
    pub fn alpha(&self) -> f64 {
        let [u, _, w] = self.v;
        libm::atan2(w, u)
    }
    /// β, rad.
    pub fn beta(&self) -> f64 {
        let [_, v, _] = self.v;
        libm::asin(v / self.airspeed())
    }
    /// Heading of the flight path (of the velocity of o), rad.
    pub fn heading(&self) -> f64 {
        let [n, e, _] = self.velocity_ned();
        libm::atan2(e, n)
    }
    /// The state as one array: position, quaternion, velocity, rates (the
    /// integrator's storage, and the `aircraft_ejection` kernels' `[q; u]`).
    pub fn to_array(&self) -> [f64; STATE_LEN] {
        let ([p0, p1, p2], [q0, q1, q2, q3], [v0, v1, v2], [w0, w1, w2]) =
            (self.pos, self.quat, self.v, self.w);
        [p0, p1, p2, q0, q1, q2, q3, v0, v1, v2, w0, w1, w2]
    }
    /// The state of a [`State::to_array`] array.
    pub fn from_array(x: &[f64; STATE_LEN]) -> State {
        let [p0, p1, p2, q0, q1, q2, q3, v0, v1, v2, w0, w1, w2] = *x;
        State {
            pos: [p0, p1, p2],
            quat: [q0, q1, q2, q3],
            v: [v0, v1, v2],
            w: [w0, w1, w2],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn euler_angles_round_trip_and_wrap_stays_in_range() {
        let (roll, pitch, yaw) = (0.3, -0.7, 2.5);
        let s = State {
            pos: [0.0; 3],
            quat: quat_from_euler(roll, pitch, yaw),
            v: [100.0, 5.0, 10.0],
            w: [0.0; 3],
        };
        let (r, p, y) = s.euler();
        assert!((r - roll).abs() < 1e-12 && (p - pitch).abs() < 1e-12 && (y - yaw).abs() < 1e-12);
        assert_eq!(State::from_array(&s.to_array()), s);
        let pi = core::f64::consts::PI;
        for a in [-7.0, -pi, -1.0, 0.0, pi, 4.0, 13.0] {
            let w = wrap(a);
            assert!(w > -pi && w <= pi);
            assert!((libm::sin(w) - libm::sin(a)).abs() < 1e-12);
        }
    }
}
