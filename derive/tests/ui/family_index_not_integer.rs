kanegen_derive::model! {
    const n = 2;
    name chain;
    title "A chain of {n} links";
    inertial N, origin O;
    parameter m "kg", l "m", g "m/s^2";
    point P[0] = O;
    for i in 1..=n {
        coordinates q[i] "rad";
        speeds u[i] "rad/s";
        frame A[i] = rotate(N, z, q[i]);
        point P[i] = P[i - 1] - l * A[i].y;
        particle bob[i] { mass: m, at: P[l] }
        kinematics { dot(q[i]) = u[i]; }
    }
    gravity [0, -g, 0] in N;
}

fn main() {}
