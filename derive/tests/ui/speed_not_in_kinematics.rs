kanegen_derive::model! {
    name double;
    title "Two coordinates, one speed used";
    inertial N, origin O;
    parameter m "kg", l "m", g "m/s^2";
    coordinates q1 "rad", q2 "rad";
    speeds u1 "rad/s", u2 "rad/s";
    frame A = rotate(N, z, q1);
    frame B = rotate(A, z, q2);
    point P = O - l * A.y;
    point Q = P - l * B.y;
    particle p1 { mass: m, at: P }
    particle p2 { mass: m, at: Q }
    kinematics { dot(q1) = u1; dot(q2) = 2 * u1; }
    gravity [0, -g, 0] in N;
}

fn main() {}
