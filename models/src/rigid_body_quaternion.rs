//! The free rigid body of [`crate::rigid_body`] with quaternion attitude:
//! coordinates are the inertial position of the mass centre (north, east,
//! down) and the Euler parameters e0 (scalar), e1, e2, e3 of the body frame
//! B relative to N; speeds are the body-axis velocity u, v, w and the body
//! rates p, q, r. The Euler parameters' rates ė = ½ e ⊗ (0, ω) are derived
//! by the front end (not written here), so the model has seven coordinates
//! and six speeds, and no singular attitude. The norm |e| is not enforced:
//! RK4 (`kanegen_loops::integrate`) keeps it within 1.3e-14 of 1 over NESC
//! check case 2 at 1 ms steps (`tests/tests/rigid_body_quaternion.rs`), and
//! the kernel `normalized_q` renormalises a state when a caller wants to.
//! The outputs are the 3-2-1 Euler angles of B relative to N and the
//! direction-cosine matrix (C_ij = N_i · B_j: columns B's axes in N).

kanegen_derive::model! {
    name rigid_body_quaternion;
    title "Free rigid body in body axes with quaternion attitude (Euler parameters), by Kane's method";
    inertial N, origin O;

    coordinates x "m", y "m", z "m", e0, e1, e2, e3;
    speeds u "m/s", v "m/s", w "m/s", p "rad/s", q "rad/s", r "rad/s";
    // as in `rigid_body`: mass, central inertia, gravity; force and moment
    parameter m "kg", Ixx "kg m^2", Iyy "kg m^2", Izz "kg m^2",
        Ixy "kg m^2", Iyz "kg m^2", Ixz "kg m^2", g "m/s^2";
    input X "N", Y "N", Z "N", L "N m", M "N m", N "N m";

    // the Euler parameters' rates ½ e ⊗ (0, [p, q, r]) are derived
    frame B = quaternion(N, e0, e1, e2, e3) with angular velocity [p, q, r];
    point G with velocity [u, v, w] in B;
    body airframe {
        mass: m,
        centre: G,
        frame: B,
        // about G, in B's basis
        inertia: [[Ixx, -Ixy, -Ixz],
                  [-Ixy, Iyy, -Iyz],
                  [-Ixz, -Iyz, Izz]] in B,
    }

    gravity [0, 0, g] in N;
    force on G: [X, Y, Z] in B;
    torque on B: [L, M, N] in B;

    // the position rates: G's velocity in N's basis
    kinematics {
        dot([x, y, z]) = velocity(G) in N;
    }

    // 3-2-1 Euler angles (ψ about z, θ about y′, φ about x″) from the DCM
    output phi "rad" = atan2(dot(N.z, B.y), dot(N.z, B.z));
    output theta "rad" = atan2(-dot(N.z, B.x), sqrt(dot(N.x, B.x)^2 + dot(N.y, B.x)^2));
    output psi "rad" = atan2(dot(N.y, B.x), dot(N.x, B.x));
    // the direction-cosine matrix, row-major: C_ij = N_i · B_j
    output C11 = dot(N.x, B.x);
    output C12 = dot(N.x, B.y);
    output C13 = dot(N.x, B.z);
    output C21 = dot(N.y, B.x);
    output C22 = dot(N.y, B.y);
    output C23 = dot(N.y, B.z);
    output C31 = dot(N.z, B.x);
    output C32 = dot(N.z, B.y);
    output C33 = dot(N.z, B.z);
}
