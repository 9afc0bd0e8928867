//! A pendulum driven at its pivot by a motor whose torque T follows the
//! command Tc through a first-order lag, Ṫ = (Tc − T)/τ: T is a
//! first-order state (`state T`), the last entry of q, in `rhs` and the
//! Jacobians; it drives the pendulum (`torque on A`) and enters an output
//! (the motor's power T·ω).

kanegen_derive::model! {
    name lagged_pendulum;
    title "Pendulum driven through a first-order actuator lag (a first-order state)";
    inertial N, origin O;

    parameter m "kg", l "m", g "m/s^2", tau "s";
    input Tc "N m";                     // the torque command

    coordinates theta "rad";
    speeds omega "rad/s";
    state T "N m";                      // the motor's torque, lagging the command

    frame A = rotate(N, z, theta);      // the rod points along -A.y
    point P = O - l * A.y;
    particle bob { mass: m, at: P }

    kinematics {
        dot(theta) = omega;
        dot(T) = (Tc - T) / tau;        // the actuator lag
    }

    gravity [0, -g, 0] in N;
    torque on A: T * N.z;

    output power "W" = T * omega;
}
