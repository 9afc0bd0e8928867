kanegen_derive::model! {
    name pendulum;
    title "Simple pendulum";
    inertial N, origin O;
    parameter m "kg", l "m", g "m/s^2";
    coordinates x "m";
    speeds ux "m/s", uy "m/s";
    point P = O + [x, 0, 0] in N;
    particle bob { mass: m, at: P }
    kinematics { dot(x) = ux + uy; }
    gravity [0, -g, 0] in N;
}

fn main() {}
