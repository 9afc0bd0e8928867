//! u̇ per state, scalar against batched (issue 17): the MGA and the 8-link
//! cart, eight states per iteration (divan's items: states), through
//! - `scalar_f64` / `scalar_f32`: the scalar `udot`, eight calls;
//! - `f64x4`, `f64x8`, `f32x4`, `f32x8`: the batched `udot` over `wide`'s
//!   SIMD vectors, 8 / L calls;
//! - `pack_f64x4`, `pack_f32x8`: the batched `udot` over `Pack` (the
//!   scalar operations lane by lane, bit for bit the scalar results).
//!
//! The states are seeded random perturbations of a regular state (the
//! peers harness's MGA state; links at moderate angles), the same for every
//! variant; the batched inputs are gathered into lanes before timing, as a
//! campaign keeps its states in lanes. Run:
//! `cargo bench -p kanegen-batch-bench --bench batch` (BENCHMARKS.md,
//! "Batched kernels", with and without `RUSTFLAGS="-C target-cpu=native"`).

use divan::counter::ItemsCount;
use divan::{black_box, Bencher};
use kanegen_batch_bench::batch::wide::{f32x4, f32x8, f64x4, f64x8};
use kanegen_batch_bench::batch::{gather, Lanes, Pack};
use kanegen_batch_bench::real::Real;
use kanegen_compare::Space;

fn main() {
    divan::main();
}

/// States per iteration.
const STATES: usize = 8;

/// `STATES` states: `base` + `spread` × uniform(−1, 1), entry by entry,
/// seeded.
fn states<S: Real, const N: usize>(
    seed: u64,
    base: &[f64; N],
    spread: &[f64; N],
) -> [[S; N]; STATES] {
    let mut sample = Space::new((0..N).map(|k| format!("x{k}")))
        .rest(-1.0, 1.0)
        .sampler(seed)
        .expect("space");
    core::array::from_fn(|_| {
        let r = sample();
        core::array::from_fn(|k| S::lit(base[k] + spread[k] * r[k]))
    })
}

/// The `L`-state chunks of `states`, each gathered into lanes.
fn chunks<V: Lanes<L>, const N: usize, const L: usize>(
    states: &[[V::Scalar; N]; STATES],
) -> Vec<[V; N]> {
    states
        .chunks(L)
        .map(|c| gather::<V, N, L>(&core::array::from_fn(|i| c[i])))
        .collect()
}

/// One divan benchmark `$name` per variant, running `$run(bencher)`.
macro_rules! benches {
    ($($name:ident: $run:expr),+ $(,)?) => {
        $(
            #[divan::bench]
            fn $name(b: Bencher) {
                $run(b)
            }
        )+
    };
}

macro_rules! model {
    ($name:ident, $scalar:path, $batched:path, $base:expr, $spread:expr) => {
        mod $name {
            use super::*;
            use $batched as b;
            use $scalar as s;

            const NQ: usize = s::q::LEN;
            const NU: usize = s::u::LEN;
            const NP: usize = s::params::LEN;
            const NS: usize = s::specified::LEN;
            const NI: usize = s::inputs::LEN;

            type States<S> = (
                [[S; NQ]; STATES],
                [[S; NU]; STATES],
                [[S; NP]; STATES],
                [[S; NS]; STATES],
                [[S; NI]; STATES],
            );

            fn all<S: Real>() -> States<S> {
                let (q, u, p, sp, i) = $base;
                let (dq, du, dp, dsp, di) = $spread;
                (
                    states(1, &q, &dq),
                    states(2, &u, &du),
                    states(3, &p, &dp),
                    states(4, &sp, &dsp),
                    states(5, &i, &di),
                )
            }

            fn scalar<S: Real>(bencher: Bencher) {
                let (q, u, p, sp, i) = all::<S>();
                let t = S::lit(0.0);
                for k in 0..STATES {
                    s::udot(t, &q[k], &u[k], &p[k], &sp[k], &i[k]).expect("a regular state");
                }
                bencher.counter(ItemsCount::new(STATES)).bench_local(|| {
                    for k in 0..STATES {
                        let _ = black_box(s::udot(
                            t,
                            black_box(&q[k]),
                            black_box(&u[k]),
                            black_box(&p[k]),
                            black_box(&sp[k]),
                            black_box(&i[k]),
                        ));
                    }
                });
            }

            fn lanes<V: Lanes<L>, const L: usize>(bencher: Bencher) {
                let (q, u, p, sp, i) = all::<V::Scalar>();
                let (q, u, p, sp, i) = (
                    chunks::<V, NQ, L>(&q),
                    chunks::<V, NU, L>(&u),
                    chunks::<V, NP, L>(&p),
                    chunks::<V, NS, L>(&sp),
                    chunks::<V, NI, L>(&i),
                );
                let t = V::lit(0.0);
                for k in 0..q.len() {
                    assert!(b::udot::<V, L>(t, &q[k], &u[k], &p[k], &sp[k], &i[k]).all_ok());
                }
                bencher.counter(ItemsCount::new(STATES)).bench_local(|| {
                    for k in 0..q.len() {
                        black_box(b::udot::<V, L>(
                            t,
                            black_box(&q[k]),
                            black_box(&u[k]),
                            black_box(&p[k]),
                            black_box(&sp[k]),
                            black_box(&i[k]),
                        ));
                    }
                });
            }

            benches!(
                scalar_f64: scalar::<f64>,
                f64x4: lanes::<super::f64x4, 4>,
                f64x8: lanes::<super::f64x8, 8>,
                pack_f64x4: lanes::<Pack<f64, 4>, 4>,
                scalar_f32: scalar::<f32>,
                f32x4: lanes::<super::f32x4, 4>,
                f32x8: lanes::<super::f32x8, 8>,
                pack_f32x8: lanes::<Pack<f32, 8>, 8>,
            );
        }
    };
}

model!(
    mga,
    kanegen_kernels::mga,
    kanegen_kernels::batch::mga,
    (
        [10.0, 3.0e4, -5.0, 0.1, 0.2, -0.3],
        [1800.0, -120.0, 40.0, 0.8, -0.5, 0.6],
        [1550.0, 30.0, 300.0, 2612.0, 2612.0, 50.0, 20.0, 50.0, 9.80665],
        [0.3, 0.1, 0.02, 0.2, -0.05, 0.01, 0.25, 0.08, -0.03, 0.15, 0.04, 0.02],
        [3.0e3, 1.5e4, -2.0e3, 300.0, -200.0, 800.0]
    ),
    (
        [1.0, 100.0, 1.0, 0.1, 0.1, 0.1],
        [100.0, 20.0, 10.0, 0.2, 0.2, 0.2],
        [0.0; 9],
        [0.05, 0.02, 0.01, 0.05, 0.02, 0.01, 0.05, 0.02, 0.01, 0.05, 0.02, 0.01],
        [300.0, 1.0e3, 300.0, 30.0, 30.0, 30.0]
    )
);

model!(
    nlink_cart_8,
    kanegen_batch_bench::nlink_cart_8,
    kanegen_batch_bench::batch_nlink_cart_8,
    (
        [0.0, 0.3, -0.2, 0.4, -0.1, 0.2, 0.5, -0.3, 0.1],
        [0.0; 9],
        [1.0, 1.0, 1.0, 9.81],
        [0.0; 0],
        [0.0]
    ),
    (
        [1.0, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5],
        [1.0; 9],
        [0.5, 0.5, 0.5, 0.0],
        [0.0; 0],
        [1.0]
    )
);
