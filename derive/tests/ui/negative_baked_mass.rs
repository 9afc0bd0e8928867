kanegen_derive::model! {
    name pendulum;
    title "Simple pendulum";
    inertial N, origin O;
    parameter m "kg" = -2, l "m", g "m/s^2";
    coordinates q "rad";
    speeds u "rad/s";
    frame A = rotate(N, z, q);
    point P = O - l * A.y;
    particle bob { mass: 2 * m, at: P }
    kinematics { dot(q) = u; }
    gravity [0, -g, 0] in N;
}

fn main() {}
