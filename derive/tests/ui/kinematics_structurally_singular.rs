kanegen_derive::model! {
    name triple;
    title "Three coordinates whose rates need only two speeds";
    inertial N, origin O;
    parameter m "kg", l "m", g "m/s^2";
    coordinates q1 "rad", q2 "rad", q3 "rad";
    speeds u1 "rad/s", u2 "rad/s", u3 "rad/s";
    frame A = rotate(N, z, q1);
    frame B = rotate(A, z, q2);
    frame C = rotate(B, z, q3);
    point P = O - l * A.y;
    point Q = P - l * B.y;
    point R = Q - l * C.y;
    particle p1 { mass: m, at: P }
    particle p2 { mass: m, at: Q }
    particle p3 { mass: m, at: R }
    kinematics { dot(q1) = u1 + u2 + u3; dot(q2) = u1; dot(q3) = -u1; }
    gravity [0, -g, 0] in N;
}

fn main() {}
