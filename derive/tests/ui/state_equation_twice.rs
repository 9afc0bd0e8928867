kanegen_derive::model! {
    name lagged;
    title "Pendulum with an actuator lag";
    inertial N, origin O;
    parameter m "kg", l "m", g "m/s^2", tau "s";
    input Tc "N m";
    coordinates theta "rad";
    speeds omega "rad/s";
    state T "N m";
    frame A = rotate(N, z, theta);
    point P = O - l * A.y;
    particle bob { mass: m, at: P }
    gravity [0, -g, 0] in N;
    kinematics {
        dot(theta) = omega;
        dot(T) = (Tc - T) / tau;
        dot(T) = Tc / tau;
    }
    torque on A: T * N.z;
}

fn main() {}
