kanegen_derive::model! {
    name rotor;
    title "A rotor alone";
    parameter gamma "1", epsilon "1", kbeta "1", K1 "1", mbeta "1", mblade "1", delta_a "1";
    input mu "1", mu_y "1", lambda "1", theta0 "rad", theta_t "rad", A1s "rad", B1s "rad",
        p_bar "1", q_bar "1", pdot_bar "1", qdot_bar "1", nz_bar "1";
    rotor main {
        lock: gamma, hinge_offset: epsilon, flap_spring: kbeta, pitch_flap: K1,
        first_moment: mbeta, blade_mass: mblade, drag: delta_a,
        wind: [mu, mu_y], inflow: lambda, collective: theta0, twist: theta_t,
        cyclic: [A1s, B1s], hub_rates: [p_bar, q_bar],
        hub_accelerations: [pdot_bar, qdot_bar], normal_load: nz_bar,
        flapping: [a0, a1, b1], rates: [a0_d, a1_d, b1_d],
        blade_count: gamma,
    }
}

fn main() {}
