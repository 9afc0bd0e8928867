kanegen_derive::model! {
    name pendulum;
    title "Compound pendulum";
    inertial N, origin O;
    parameter m "kg", l "m", g "m/s^2", J "kg m^2", K "kg m^2";
    coordinates q "rad";
    speeds u "rad/s";
    frame A = rotate(N, z, q);
    point G = O - l * A.y;
    body rod { mass: m, centre: G, frame: A, inertia: diag(1, -0.25, 1) in A }
    kinematics { dot(q) = u; }
    gravity [0, -g, 0] in N;
}

fn main() {}
