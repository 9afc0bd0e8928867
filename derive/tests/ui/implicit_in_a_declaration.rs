kanegen_derive::model! {
    name lagged;
    title "A pendulum with an implicit unknown";
    inertial N, origin O;
    parameter m "kg", L "m", g "m/s^2", k "1";
    coordinates th "rad";
    speeds om "rad/s";
    frame A = rotate(N, z, th);
    point P = O + L * A.x;
    particle bob { mass: m, at: P }
    kinematics { dot(th) = om; }
    gravity [g, 0, 0] in N;
    implicit s { residual: s^3 + s - k * om, start: 0, steps: 4 }
    point Q = P + s * A.y;
}

fn main() {}
