//! A free rigid body in body axes (seed 001, Appendix A): coordinates are
//! the inertial position of the mass centre (north, east, down) and the
//! 3-2-1 Euler angles (ψ about z, θ about y′, φ about x″); speeds are the
//! body-axis velocity components u, v, w and the body rates p, q, r of the
//! body frame in the inertial frame. Gravity acts along the inertial z (down);
//! the applied force X, Y, Z and moment L, M, N (body axes) are inputs.
//! Derived by Kane's method.
//!
//! (`N` is both the inertial frame and the yaw moment: frames and scalars
//! are separate namespaces.)

kanegen_derive::model! {
    name rigid_body;
    title "Free rigid body in body axes (seed 001, Appendix A), by Kane's method";
    inertial N, origin O;

    // mass, inertia about the mass centre (products Ixy = ∫xy dm, entering
    // the tensor with a minus sign), gravity
    parameter m "kg", Ixx "kg m^2", Iyy "kg m^2", Izz "kg m^2",
        Ixy "kg m^2", Iyz "kg m^2", Ixz "kg m^2", g "m/s^2";
    // applied force and moment in body axes
    input X "N", Y "N", Z "N", L "N m", M "N m", N "N m";

    coordinates x "m", y "m", z "m", phi "rad", theta "rad", psi "rad";
    speeds u "m/s", v "m/s", w "m/s", p "rad/s", q "rad/s", r "rad/s";

    frame B = sequence(N, z psi, y theta, x phi) with angular velocity [p, q, r];
    point G with velocity [u, v, w] in B;
    body airframe {
        mass: m,
        centre: G,
        frame: B,
        inertia: [[Ixx, -Ixy, -Ixz], [-Ixy, Iyy, -Iyz], [-Ixz, -Iyz, Izz]] in B,
    }

    kinematics {
        // position rates: the body-axis velocity in N's basis
        dot([x, y, z]) = velocity(G) in N;
        // 3-2-1 Euler-angle rates from the body rates
        dot([phi, theta, psi]) = euler_rates(B);
    }

    gravity [0, 0, g] in N;
    force on G: [X, Y, Z] in B;
    torque on B: [L, M, N] in B;
}
