kanegen_derive::model! {
    name shaft;
    title "Disc on a shaft";
    inertial N, origin O;
    parameter m "kg", I "kg m^2", J "kg m^2";
    coordinates q "rad";
    speeds u "rad/s";
    frame A = rotate(N, z, q);
    body disc { mass: m, centre: O, frame: A, inertia: diag(I, I, J) }
    kinematics { dot(q) = u; }
    auxiliary speeds wx "rad/s";
    constraint torques Mx "N m", My "N m";
    auxiliary angular velocity A += wx * A.x;
    constraint torque Mx on A: A.x;
}

fn main() {}
