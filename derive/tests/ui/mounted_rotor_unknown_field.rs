kanegen_derive::model! {
    name heli;
    title "A rotor mounted on a body";
    inertial N, origin O;
    parameter m "kg", I "kg m^2", Omega "rad/s", R "m", Nb "1", Ib "kg m^2", rho "kg/m^3",
        gamma "1", h "m";
    input theta0 "rad", A1s "rad", B1s "rad";
    coordinates x "m", z "m";
    speeds u "m/s", w "m/s";
    frame B = rotate(N, y, 0);
    point G with velocity [u, 0, w] in B;
    body airframe { mass: m, centre: G, frame: B, inertia: diag(I, I, I) }
    kinematics { dot(x) = u; dot(z) = w; }
    point Hub = G - h * B.z;
    rotor main {
        hub: Hub, shaft: B, speed: Omega, radius: R, blades: Nb, blade_inertia: Ib,
        density: rho, lock: gamma, hinge_offset: 0, flap_spring: 0, pitch_flap: 0,
        first_moment: 1.5, blade_mass: 3, drag: 0.002, collective: theta0, twist: 0,
        cyclic: [A1s, B1s], teeter: 0, inflow_steps: 8, flapping: [a0, a1, b1],
        rates: [a0_dot, a1_dot, b1_dot], wind: [mu, mu_y], inflow: lam,
        inflow_residual: lam_res, loads: [T, H, Y, MH, LH, Q],
        hub_rates: [u, w],
    }
    output thrust "N" = T;
}

fn main() {}
