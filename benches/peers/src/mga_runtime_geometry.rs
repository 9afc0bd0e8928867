//! The seed 000 MGA with its geometry (η, H, L_in, L_out) as runtime
//! parameters rather than baked: the declaration of `models/kane/mga.kane`
//! with the `= value` of its geometry line removed (and another name). The
//! build script derives it and emits its kernels into `OUT_DIR`, the
//! runtime-geometry variant of the benchmark; `tests/agree.rs` checks that
//! the declaration differs from `models/kane/mga.kane` in nothing else and
//! that the kernels equal the baked model's at the documented geometry.

kanegen_derive::model! {
    name mga_runtime;
    title "Morphing glide aircraft (seed 000), geometry as runtime parameters";
    inertial N, origin O;

    parameter M_F "kg", M_W "kg", Ix "kg m^2", Iy "kg m^2", Iz "kg m^2",
        I1 "kg m^2", I2 "kg m^2", I3 "kg m^2", g "m/s^2";
    // geometry, runtime parameters here (docs/mga-model.md)
    parameter eta "rad", H "m", L_in "m", L_out "m";
    input D "N", L "N", Y "N", Mx "N m", My "N m", Mz "N m";

    coordinates x "m", y "m", z "m", theta "rad", psi "rad", phi "rad";
    speeds u "m/s", v "m/s", w "m/s", p "rad/s", q "rad/s", r "rad/s";
    specified Delta1 "m", Delta2 "m", Delta3 "m", Delta4 "m";
    auxiliary speeds ua1 "m/s", ua2 "m/s", ua3 "m/s", ua4 "m/s";
    constraint forces F1 "N", F2 "N", F3 "N", F4 "N";

    frame B = sequence(N, z theta, y psi, x phi) with angular velocity [p, q, r];
    frame WL = rotate(B, y, eta);       // left segments: span axis WL.z, slide along -WL.z
    frame WR = rotate(B, y, -eta);      // right segments: slide along +WR.z

    point O1 with velocity [u, v, w] in B;
    point CL1 = O1 + H * B.x - (L_in + Delta1) * WL.z;
    point CL2 = O1 + H * B.x - (L_out + Delta1 + Delta2) * WL.z;
    point CR1 = O1 + H * B.x + (L_in + Delta3) * WR.z;
    point CR2 = O1 + H * B.x + (L_out + Delta3 + Delta4) * WR.z;

    body fuselage { mass: M_F, centre: O1, frame: B, inertia: diag(Ix, Iy, Iz) in B }
    body WL1 { mass: M_W, centre: CL1, frame: WL, inertia: diag(I1, I2, I3) in WL }
    body WL2 { mass: M_W, centre: CL2, frame: WL, inertia: diag(I1, I2, I3) in WL }
    body WR1 { mass: M_W, centre: CR1, frame: WR, inertia: diag(I1, I2, I3) in WR }
    body WR2 { mass: M_W, centre: CR2, frame: WR, inertia: diag(I1, I2, I3) in WR }

    kinematics {
        // O1's velocity in N's basis; the rates of B's angles (z theta, y psi,
        // x phi) from its body rates
        dot([x, y, z]) = velocity(O1) in N;
        dot([theta, psi, phi]) = euler_rates(B);
    }

    gravity [0, -g, 0] in N;
    // angle of attack and sideslip of O1's velocity (paper eq. 5's resolution)
    let alpha = atan2(-v, u);
    let beta = atan2(w, sqrt(u^2 + v^2));
    force on O1: D * [-cos(beta) * cos(alpha), cos(beta) * sin(alpha), -sin(beta)] in B
        + L * [sin(alpha), cos(alpha), 0] in B
        + Y * [-sin(beta) * cos(alpha), sin(beta) * sin(alpha), cos(beta)] in B;
    torque on B: [Mx, My, Mz] in B;

    // the morphing actuators: F1 pushes WL1 out of the fuselage, F2 pushes
    // WL2 out of WL1 (WL1 feels the reaction); the right wing likewise
    auxiliary velocity CL1 += -ua1 * WL.z;
    auxiliary velocity CL2 += -(ua1 + ua2) * WL.z;
    auxiliary velocity CR1 += ua3 * WR.z;
    auxiliary velocity CR2 += (ua3 + ua4) * WR.z;
    constraint force F1 on CL1: -WL.z;
    constraint force F2 on CL2: -WL.z;
    constraint force F2 on CL1: WL.z;
    constraint force F3 on CR1: WR.z;
    constraint force F4 on CR2: WR.z;
    constraint force F4 on CR1: -WR.z;

    output angle_of_attack "rad" = alpha;
    output sideslip "rad" = beta;
    output airspeed "m/s" = sqrt(u^2 + v^2 + w^2);
}
