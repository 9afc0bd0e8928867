kanegen_derive::model! {
    name lagged;
    title "Pendulum with an actuator lag";
    inertial N, origin O;
    parameter m "kg", l "m", g "m/s^2", tau "s";
    input Tc "N m";
    coordinates theta "rad";
    speeds omega "rad/s";
    frame A = rotate(N, z, theta);
    point P = O - l * A.y;
    particle bob { mass: m, at: P }
    gravity [0, -g, 0] in N;
    kinematics { dot(theta) = omega; dot(Tm) = Tc / tau; }
}

fn main() {}
