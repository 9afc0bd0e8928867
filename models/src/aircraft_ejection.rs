//! Seed 001: a combat aircraft that ejects mass (fires a store) — the
//! variable-mass 6-DOF model with body axes fixed at the reference point o
//! in the plane of symmetry, not at the mass centre (paper §2, eqs. 44–52).
//!
//! Coordinates: the inertial position of o (north, east, down) and the
//! Euler parameters e0 (scalar), e1, e2, e3 of the body axes B relative to
//! N (quaternion attitude: the cobra passes θ = 90°, where 3-2-1 Euler
//! angles are singular); speeds: the body-axis velocity u, v, w of o and
//! the body rates p, q, r. The Euler parameters' rates ė = ½ e ⊗ (0, ω)
//! are derived by the front end; |e| is not enforced by the equations, and
//! the kernel `normalized_q` renormalises a state after an integration step
//! (`kanegen_loops::fighter::rk4` does, after every step). Until issue 13
//! the attitude was declared as 3-2-1 Euler angles; those kernels are kept as
//! `tests/fixtures/aircraft_ejection_euler_frozen.rs`, and
//! `tests/tests/aircraft_quaternion.rs` checks that these equal them
//! through the attitude mapping.
//!
//! The mass properties at the instant — mass m, mass centre (xcg, ycg,
//! zcg) from o, inertia about o — are parameters, frozen in the derivatives
//! (Ge & Cheng's extended Kane equations F_r + F*_r + Σ ṁ C·v_r = 0); their
//! rates (eqs. 45–47) are the kernel `mass_property_rates`, and
//! `rhs_with_mass` is the whole model (the 13 states and the 10 mass
//! properties). Mass leaves at the port
//! (xe, ye, ze) at rate ṁ (< 0) with velocity (VRx, VRy, VRz) relative to
//! the airframe; `impulse_response` is the jump of the speeds when a
//! discrete mass dm (< 0) leaves at once (eq. 52), with the mass
//! properties before the ejection. The external force X, Y, Z acts at o and
//! the moment L, M, N is about o (body axes: aerodynamic and propulsive);
//! gravity acts along the inertial z (down).

kanegen_derive::model! {
    name aircraft_ejection;
    title "Combat aircraft ejecting mass, body axes at the reference point o, quaternion attitude (seed 001), by the extended Kane equations";
    inertial N, origin O;

    // mass properties at the instant (the caller integrates them with
    // `mass_property_rates`): products of inertia are ∫xy dm and enter the
    // tensor with a minus sign; the inertia is about o
    parameter m "kg", xcg "m", ycg "m", zcg "m",
        Ixx "kg m^2", Iyy "kg m^2", Izz "kg m^2", Ixy "kg m^2", Iyz "kg m^2", Ixz "kg m^2";
    // the ejection port from o, and gravity
    parameter xe "m", ye "m", ze "m", g "m/s^2";
    // external force at o and moment about o (body axes), the mass rate and
    // relative velocity of the ejected mass, and a discrete ejected mass
    input X "N", Y "N", Z "N", L "N m", M "N m", N "N m",
        mdot "kg/s", VRx "m/s", VRy "m/s", VRz "m/s", dm "kg";

    coordinates x "m", y "m", z "m", e0, e1, e2, e3;
    speeds u "m/s", v "m/s", w "m/s", p "rad/s", q "rad/s", r "rad/s";

    // the Euler parameters' rates ½ e ⊗ (0, [p, q, r]) are derived
    frame B = quaternion(N, e0, e1, e2, e3) with angular velocity [p, q, r];
    point o with velocity [u, v, w] in B;
    point G = o + [xcg, ycg, zcg] in B;
    point E = o + [xe, ye, ze] in B;
    body airframe {
        mass: m,
        centre: G,
        frame: B,
        inertia: [[Ixx, -Ixy, -Ixz], [-Ixy, Iyy, -Iyz], [-Ixz, -Iyz, Izz]] in B,
        about: o,
    }

    gravity [0, 0, g] in N;
    force on o: [X, Y, Z] in B;
    torque on B: [L, M, N] in B;
    ejection from airframe at E: rate mdot, relative velocity [VRx, VRy, VRz] in B;
    impulse at E: dm * [VRx, VRy, VRz] in B;

    // the position rates: o's velocity in N's basis
    kinematics {
        dot([x, y, z]) = velocity(o) in N;
    }
}
