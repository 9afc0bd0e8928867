//! A disc mounted skewed (by β) and off-centre (by e) on a vertical shaft
//! turned by the torque Tz, and the reactions of the shaft's bearing at S:
//! the force (Rx, Ry, Rz), through an auxiliary velocity of S that the
//! disc's mass centre G, declared from S, inherits, and the moment (Mx,
//! My) about the axes across the shaft, through an auxiliary angular
//! velocity of the shaft's frame that the disc's frame, declared from it,
//! inherits. All reactions are in the shaft's axes A.

kanegen_derive::model! {
    name skewed_disc;
    title "Disc skewed on a driven shaft: bearing reaction force and moment (constraint torques)";
    inertial N, origin O;

    parameter m "kg", I "kg m^2", J "kg m^2", e "m", beta "rad", g "m/s^2";
    input Tz "N m";

    coordinates q "rad";
    speeds u "rad/s";
    auxiliary speeds vx "m/s", vy "m/s", vz "m/s", wx "rad/s", wy "rad/s";
    constraint forces Rx "N", Ry "N", Rz "N";
    constraint torques Mx "N m", My "N m";

    frame A = rotate(N, z, q);          // the shaft
    frame D = rotate(A, x, beta);       // the disc, skewed on the shaft
    point S = O;                        // the bearing
    point G = S + e * A.x;              // the disc's mass centre, off the axis
    body disc { mass: m, centre: G, frame: D, inertia: diag(I, I, J) }

    kinematics { dot(q) = u; }

    gravity [0, 0, -g] in N;
    torque on A: Tz * A.z;

    // the bearing holds S in place and the shaft's axis in direction
    auxiliary velocity S += vx * A.x + vy * A.y + vz * A.z;
    auxiliary angular velocity A += wx * A.x + wy * A.y;
    constraint force Rx on S: A.x;
    constraint force Ry on S: A.y;
    constraint force Rz on S: A.z;
    constraint torque Mx on A: A.x;
    constraint torque My on A: A.y;
}
