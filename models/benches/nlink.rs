//! Derivation time of the planar n-link pendulum on a cart, n = 1…24:
//! Kane's equations, the LDLᵀ solve and the kernels `mass_matrix`,
//! `forcing`, `qdot`, `udot`, `rhs` ("equations"), and the same with the
//! linearisation kernels `jacobian_state`, `jacobian_inputs` added.
//! Target: the equations for n = 24 derive in under 0.2 s. The large members
//! n = 32, 48, 64 (u̇ by the looped solve, `kanegen::looped`): derivation
//! plus lowering and emission, target under 2 s at n = 64. Operation counts
//! after CSE are printed once before the timings.

fn ops_of(per_kernel: &[(String, usize)], name: &str) -> usize {
    per_kernel
        .iter()
        .find(|(k, _)| k == name)
        .map(|k| k.1)
        .unwrap_or(0)
}

fn main() {
    for n in [1usize, 2, 4, 8, 12, 16, 24] {
        let t0 = std::time::Instant::now();
        let model = kanegen_models::nlink::build(n, false).expect("derives");
        let derive = t0.elapsed();
        let (_, ops, per_kernel) = kanegen::codegen::emit_model(&model).expect("emits");
        let t1 = std::time::Instant::now();
        let with_jacobians = kanegen_models::nlink::build(n, true).expect("derives");
        let derive_jac = t1.elapsed();
        let (_, _, per_kernel_jac) = kanegen::codegen::emit_model(&with_jacobians).expect("emits");
        println!(
            "n = {n:2}: derive {:8.2} ms; ops after CSE: M {}, f {}, udot {}, all kernels {ops}; with Jacobians: derive {:8.2} ms, jacobian_state {} ops",
            derive.as_secs_f64() * 1e3,
            ops_of(&per_kernel, "mass_matrix"),
            ops_of(&per_kernel, "forcing"),
            ops_of(&per_kernel, "udot"),
            derive_jac.as_secs_f64() * 1e3,
            ops_of(&per_kernel_jac, "jacobian_state"),
        );
    }
    // the large members: u̇ by the looped solve (`kanegen::looped`), so no
    // symbolic LDLᵀ; target: derive + lower + emit of n = 64 under 2 s
    for n in LARGE {
        let t0 = std::time::Instant::now();
        let model = kanegen_models::nlink::build(n, false).expect("derives");
        let derive = t0.elapsed();
        let (_, ops, per_kernel) = kanegen::codegen::emit_model(&model).expect("emits");
        let total = t0.elapsed();
        println!(
            "n = {n:2}: derive {:8.2} ms, derive + lower + emit {:8.2} ms; ops after CSE: M {}, f {}, udot {} (looped), all kernels {ops}",
            derive.as_secs_f64() * 1e3,
            total.as_secs_f64() * 1e3,
            ops_of(&per_kernel, "mass_matrix"),
            ops_of(&per_kernel, "forcing"),
            ops_of(&per_kernel, "udot"),
        );
    }
    divan::main();
}

/// The members above `kanegen::looped::LOOPED_FROM`.
const LARGE: [usize; 3] = [32, 48, 64];

/// Derivation plus lowering and emission (every file of `emit_model`) of
/// the large members.
#[divan::bench(args = LARGE, sample_count = 3)]
fn derive_and_emit_large(n: usize) -> usize {
    let model = kanegen_models::nlink::build(n, false).expect("derives");
    kanegen::codegen::emit_model(&model).expect("emits").1
}

#[divan::bench(args = [1, 2, 4, 8, 12, 16, 24], sample_count = 5)]
fn derive(n: usize) -> kanegen::model::Model {
    kanegen_models::nlink::build(n, false).expect("derives")
}

#[divan::bench(args = [1, 4, 12, 24], sample_count = 5)]
fn derive_and_emit(n: usize) -> usize {
    let model = kanegen_models::nlink::build(n, false).expect("derives");
    kanegen::codegen::emit_model(&model).expect("emits").1
}

#[divan::bench(args = [1, 4, 12, 24], sample_count = 3)]
fn derive_with_jacobians(n: usize) -> kanegen::model::Model {
    kanegen_models::nlink::build(n, true).expect("derives")
}
