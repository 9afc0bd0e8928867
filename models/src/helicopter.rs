//! Seed 002: the nine-degree-of-freedom helicopter of Chen's Table 1,
//! declared: the rigid airframe (six DOF, by Kane's method) with the main
//! rotor mounted at its hub (a `rotor` with a `hub`: the three second-order
//! tip-path-plane DOF of `kanegen::rotor`, exact in ε, hub-body system, its
//! hub loads coupled into the airframe's equations and its uniform momentum
//! inflow solved by eight Newton steps, `kanegen::rotor::mounted`) and
//! simple fuselage, tailplane, fin and tail-rotor forces for ΔX…ΔN
//! (`docs/rotor-helicopters.md`).
//!
//! Body axes x forward, y right, z down at the centre of gravity; 3-2-1
//! Euler angles ψ, θ, φ; speeds u, v, w, p, q, r in body axes. The shaft
//! leans forward by i_s; the hub is at (x_h, y_h, z_h). Flapping a0, a1,
//! b1 in the hub-body system (a1 > 0: disc tilted back, b1 > 0: to the
//! right); ȧ in rad/s. Controls: collective θ0, lateral cyclic A1s,
//! longitudinal cyclic B1s (θ = θ0 − A1s cos ψ′ − B1s sin ψ′ + xθ_t − K1β,
//! ψ′ from the tail, anticlockwise seen from above), tail-rotor collective.
//! The parameters are `kanegen_rotor_data::PARAMETERS`, in its order.
//!
//! The accelerations are coupled (the thrust carries −N M_β ä0 and the hub
//! moments eM_β ä1, eM_β b̈1; the flapping is forced by ṗ, q̇ and the hub's
//! normal acceleration), so the nine speeds' equations are M u̇ = f with a
//! constant, non-symmetric M, solved by Gaussian elimination. The tail
//! rotor's inflow, λ_t = μ_z − C_T/(2√(μ² + λ_t²)), is an `implicit`
//! unknown solved by eight Newton steps from the hover value.

kanegen_derive::model! {
    name helicopter;
    title "Chen's nine-degree-of-freedom helicopter (seed 002, Table 1): rigid body by Kane's method and tip-path-plane rotor";
    inertial N, origin O;

    // airframe (Table 1: m, I, g)
    parameter m "kg", Ixx "kg m^2", Iyy "kg m^2", Izz "kg m^2", Ixz "kg m^2", g "m/s^2";
    // main rotor
    parameter rho "kg/m^3", Nb "1", R "m", Omega "rad/s", a "1/rad", chord "m",
        I_beta "kg m^2", epsilon "1", K_beta "N m/rad", K1 "1", M_beta "kg m", m_blade "kg",
        theta_t "rad", delta "1", i_s "rad", x_h "m", y_h "m", z_h "m", teeter "1";
    // tail rotor, fuselage, tailplane, fin
    parameter R_t "m", Omega_t "rad/s", sigma_t "1", a_t "1/rad", x_t "m", z_t "m";
    parameter S_x "m^2", S_y "m^2", S_z "m^2", S_ht "m^2", a_ht "1/rad", x_ht "m",
        alpha_ht "rad", S_vf "m^2", a_vf "1/rad", x_vf "m", z_vf "m";
    input theta0 "rad", A1s "rad", B1s "rad", theta_tr "rad";

    coordinates x "m", y "m", z "m", phi "rad", theta "rad", psi "rad";
    speeds u "m/s", v "m/s", w "m/s", p "rad/s", q "rad/s", r "rad/s";

    frame B = sequence(N, z psi, y theta, x phi) with angular velocity [p, q, r];
    point G with velocity [u, v, w] in B;
    body airframe { mass: m, centre: G, frame: B,
        inertia: [[Ixx, 0, -Ixz], [0, Iyy, 0], [-Ixz, 0, Izz]] in B }
    kinematics {
        dot([x, y, z]) = velocity(G) in N;
        dot([phi, theta, psi]) = euler_rates(B);
    }
    gravity [0, 0, g] in N;

    // main rotor: shaft x forward in the hub plane, z down the shaft
    frame S = rotate(B, y, -i_s);
    point Hub = G + [x_h, y_h, z_h] in B;
    rotor main {
        hub: Hub, shaft: S, speed: Omega, radius: R, blades: Nb, blade_inertia: I_beta,
        density: rho,
        lock: rho * a * chord * R^4 / I_beta, hinge_offset: epsilon,
        flap_spring: K_beta / (I_beta * Omega^2), pitch_flap: K1,
        first_moment: R * M_beta / I_beta, blade_mass: R^2 * m_blade / I_beta, drag: delta / a,
        collective: theta0, twist: theta_t, cyclic: [A1s, B1s], teeter: teeter,
        inflow_steps: 8,
        flapping: [a0, a1, b1], rates: [a0_dot, a1_dot, b1_dot],
        wind: [mu_mr, mu_y_mr], inflow: lambda_mr, inflow_residual: residual_mr,
        loads: [T_mr, H_mr, Y_mr, M_mr, L_mr, Q_mr],
    }

    // fuselage drag, |V| smoothed by (0.1 m/s)² at hover
    let speed = sqrt(u^2 + v^2 + w^2 + 0.01);
    force on G: -rho / 2 * speed * (S_x * u * B.x + S_y * v * B.y + S_z * w * B.z);
    // tailplane: Z = −½ρ S a (w_t + α u_t)|u_t|
    point HT = G + x_ht * B.x;
    let u_ht = dot(velocity(HT), B.x);
    force on HT: -rho / 2 * S_ht * a_ht * sqrt(u_ht^2 + 0.01)
        * (dot(velocity(HT), B.z) + alpha_ht * u_ht) * B.z;
    // fin: Y = −½ρ S a v_f |u_f|
    point VF = G + [x_vf, 0, z_vf] in B;
    let u_vf = dot(velocity(VF), B.x);
    force on VF: -rho / 2 * S_vf * a_vf * sqrt(u_vf^2 + 0.01) * dot(velocity(VF), B.y) * B.y;
    // tail rotor, thrust to the right: C_T = (aσ/2)(θ(1/3 + μ²/2) + λ/2)
    point TR = G + [x_t, 0, z_t] in B;
    let mu2_t = (dot(velocity(TR), B.x)^2 + dot(velocity(TR), B.z)^2) / (Omega_t * R_t)^2;
    let muz_t = -dot(velocity(TR), B.y) / (Omega_t * R_t);
    let ct_t = a_t * sigma_t / 2 * (theta_tr * (1/3 + mu2_t / 2) + lambda_t / 2);
    let ct0_t = a_t * sigma_t / 2 * (theta_tr * (1/3 + mu2_t / 2) + muz_t / 2);
    implicit lambda_t {
        residual: lambda_t - muz_t + ct_t / (2 * sqrt(mu2_t + lambda_t^2)),
        start: muz_t - sqrt(sqrt(ct0_t^2 + 1e-10) / 2),
        steps: 8,
    }
    let tail_T = rho * pi * R_t^2 * (Omega_t * R_t)^2 * ct_t;
    force on TR: tail_T * B.y;

    // the main rotor's force and moment about the centre of gravity
    let F_mr = -T_mr * S.z - H_mr * S.x + Y_mr * S.y;
    let M_cg = L_mr * S.x + M_mr * S.y + Q_mr * S.z + cross([x_h, y_h, z_h] in B, F_mr);
    output thrust "N" = T_mr;
    output h_force "N" = H_mr;
    output y_force "N" = Y_mr;
    output pitch_moment "N m" = M_mr;
    output roll_moment "N m" = L_mr;
    output torque "N m" = Q_mr;
    output lambda "1" = lambda_mr;
    output inflow_residual "1" = residual_mr;
    output mu "1" = mu_mr;
    output mu_y "1" = mu_y_mr;
    output ct "1" = T_mr / (rho * pi * R^2 * (Omega * R)^2);
    output tail_thrust "N" = tail_T;
    output power "W" = Q_mr * Omega;
    output rotor_X "N" = dot(F_mr, B.x);
    output rotor_Y "N" = dot(F_mr, B.y);
    output rotor_Z "N" = dot(F_mr, B.z);
    output rotor_L "N m" = dot(M_cg, B.x);
    output rotor_M "N m" = dot(M_cg, B.y);
    output rotor_N "N m" = dot(M_cg, B.z);
}
