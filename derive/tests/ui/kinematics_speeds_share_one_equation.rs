kanegen_derive::model! {
    name planar;
    title "A particle with two speeds in one rate";
    inertial N, origin O;
    parameter m "kg";
    coordinates x "m", y "m", z "m";
    speeds u1 "m/s", u2 "m/s";
    point P = O + [x, y, z] in N;
    particle bob { mass: m, at: P }
    kinematics { dot(x) = u1 + u2; dot(y) = 0; dot(z) = 0; }
}

fn main() {}
