//! Derivation time of the planar n-link pendulum on a cart, n = 1…24
//! (Kane's equations, LDLᵀ solve, lowering and emission of all kernels).
//! Target: n = 24 derives in under 0.2 s. The operation counts after CSE are
//! printed once before the timings.

fn main() {
    for n in [1usize, 2, 4, 8, 12, 16, 24] {
        let t0 = std::time::Instant::now();
        let model = kanegen_models::nlink::build(n).expect("derives");
        let derive = t0.elapsed();
        let (_, ops, per_kernel) = kanegen::codegen::emit_model(&model).expect("emits");
        let mm = per_kernel
            .iter()
            .find(|(k, _)| k == "mass_matrix")
            .map(|k| k.1)
            .unwrap_or(0);
        let f = per_kernel
            .iter()
            .find(|(k, _)| k == "forcing")
            .map(|k| k.1)
            .unwrap_or(0);
        let ud = per_kernel
            .iter()
            .find(|(k, _)| k == "udot")
            .map(|k| k.1)
            .unwrap_or(0);
        println!("n = {n:2}: derive {:8.2} ms; ops after CSE: M {mm}, f {f}, udot {ud}, all kernels {ops}", derive.as_secs_f64() * 1e3);
    }
    divan::main();
}

#[divan::bench(args = [1, 2, 4, 8, 12, 16, 24], sample_count = 5)]
fn derive(n: usize) -> kanegen::model::Model {
    kanegen_models::nlink::build(n).expect("derives")
}

#[divan::bench(args = [1, 4, 12, 24], sample_count = 5)]
fn derive_and_emit(n: usize) -> usize {
    let model = kanegen_models::nlink::build(n).expect("derives");
    kanegen::codegen::emit_model(&model).expect("emits").1
}
