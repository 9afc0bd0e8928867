//! Seed 002: the tip-path-plane flapping dynamics of Chen's rotor, declared
//! as a `rotor` alone (the generator's `kanegen::rotor::component`: exact in
//! ε, hub-body system with the in-plane wind (μ, μ_y), so smooth through
//! hover), nondimensional: time is the azimuth ψ = Ωt, so the state
//! derivatives are per radian of azimuth and the eigenvalues of
//! `jacobian_state` are per rev.
//!
//! State q = (a0, a1, b1), u = (a0′, a1′, b1′); a″ = f − D a′ − K a
//! (`docs/rotor-equations.md`). `loads` gives the rotor loads per blade
//! (forces per I_βΩ²/R, moments per I_βΩ²; multiply by N), with a″ from
//! the dynamics; `tpp_damping`, `tpp_stiffness`, `tpp_forcing` the matrices;
//! `control_phasing` and `control_advance` the hover control phasing of the
//! paper's (16)–(18) (`kanegen::rotor::control_phasing`, k1 = k2 = 1), so
//! that the scenarios evaluate compiled kernels instead of deriving.
//!
//! Parameters: γ the Lock number ρacR⁴/I_β, ε the hinge offset e/R, K̄β the
//! hinge spring K_β/(I_βΩ²), K1 the pitch–flap coupling tan δ3, mβ = R M_β/I_β,
//! m_blade = R² m_b/I_β, δ/a the profile drag coefficient over the lift slope.
//! Inputs: μ, μ_y the in-plane wind toward the tail and toward ψ′ = 90° per
//! ΩR, λ the inflow ratio (up through the disc), θ0 the collective, θt the
//! linear twist, A1s, B1s the lateral (cos ψ′) and longitudinal (sin ψ′)
//! cyclic, p̄, q̄ the hub roll and pitch rates per Ω, ṗ̄, q̇̄ their
//! accelerations per Ω², n̄z = (normal acceleration − g)/(Ω²R).

kanegen_derive::model! {
    name rotor_tpp;
    title "Chen's rotor (seed 002): tip-path-plane flapping dynamics and loads, nondimensional (time ψ = Ωt)";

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
    }
}
