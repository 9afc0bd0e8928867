//! Kernel time per call, kanegen against its peers, on one machine in one
//! run: `cargo bench -p kanegen-peers --bench peers`.
//!
//! For each system (the n-link pendulum on a cart, n ∈ `NS`; the seed 000
//! MGA with baked and with runtime geometry) and each implementation —
//! `kanegen` (the generated kernels), `sympy` (SymPy `KanesMethod` +
//! `sympy.cse`, printed as Rust), `casadi` (CasADi SX → C, `-O3`),
//! `wrenfold` and `symforce` (the same SymPy expressions through each
//! tool's Rust code generation; SymForce's printer patched, see
//! `derive.py`),
//! `hand_written` (the Newton–Euler MGA of `tests/src/reference/mga.rs`) —
//! the benchmarks are
//!
//! - `mass_matrix`, `forcing`: M and f of M u̇ = f (the hand-written
//!   model assembles both at once: `mass_matrix_and_forcing`);
//! - `udot`: u̇ including the solve — kanegen's `udot` (LDLᵀ unrolled over
//!   M's structure), the peers' M and f plus an `nalgebra` LU
//!   (`lu.rs`; `kanegen_mf_lu` is kanegen's M and f with the same LU), the
//!   hand-written model's Gaussian elimination, and (`cfg(pinocchio)`)
//!   Pinocchio's `aba()` from kanegen's state (`pinocchio_aba`; on the MGA
//!   with its segments locked, `pinocchio_aba_locked`; also on the free
//!   rigid body, `rigid_body/udot`);
//! - `rhs`: [q̇; u̇], the full right-hand side.
//!
//! The arguments are one fixed state per system (`args_nlink`, `args_mga`);
//! every value goes through `black_box`. Kernels: 200 samples of 1000
//! calls each (medians reported).

use divan::{black_box, Bencher};
use kanegen_peers::{kanegen as kg, symforce, sympy, wrenfold, NS};

#[path = "../hand_written.rs"]
mod hand_written;
#[path = "../lu.rs"]
mod lu;
use hand_written::hand_written_mga;
use lu::lu_solve;

#[path = "../src/mga_runtime_geometry.rs"]
mod mga_runtime_geometry;

/// kanegen's operations after CSE per kernel, one JSON line per model
/// (`table.py` reads them), then the timings.
fn main() {
    let mut models: Vec<(String, kanegen::model::Model)> = NS
        .iter()
        .map(|&n| {
            (
                format!("nlink_cart_{n}"),
                kanegen_models::nlink::build(n, false).expect("derives"),
            )
        })
        .collect();
    models.push(("mga".into(), kanegen_models::mga::build().expect("derives")));
    models.push((
        "mga_runtime".into(),
        mga_runtime_geometry::build().expect("derives"),
    ));
    for &n in &LARGE_NS {
        models.push((
            format!("nlink_cart_{n}"),
            kanegen_models::nlink::build(n, false).expect("derives"),
        ));
    }
    for (name, model) in &models {
        let (_, _, ops) = kanegen::codegen::emit_model(model).expect("emits");
        let fields: Vec<String> = ops.iter().map(|(k, n)| format!("\"{k}\": {n}")).collect();
        println!("kanegen-ops {name} {{{}}}", fields.join(", "));
    }
    divan::main();
}

/// kanegen's derivation, to compare with SymPy's `KanesMethod`
/// (`gen/figures.json`): Kane's equations, the symbolic LDLᵀ solve and the
/// kernel list, before lowering and emission. The MGA's derivation also
/// builds its Jacobians, constraint forces and outputs, which SymPy's does
/// not.
mod derive {
    #[divan::bench(args = kanegen_peers::NS, sample_count = 5)]
    fn nlink(n: usize) -> kanegen::model::Model {
        kanegen_models::nlink::build(n, false).expect("derives")
    }
    #[divan::bench(sample_count = 10)]
    fn mga() -> kanegen::model::Model {
        kanegen_models::mga::build().expect("derives")
    }
    #[divan::bench(sample_count = 10)]
    fn mga_runtime() -> kanegen::model::Model {
        super::mga_runtime_geometry::build().expect("derives")
    }
    /// Derivation plus lowering and emission (every file of `emit_model`)
    /// of the large family members (`LARGE_NS`; their `udot` is the
    /// articulated-body recursion, so no symbolic LDLᵀ is derived).
    #[divan::bench(args = super::LARGE_NS, sample_count = 3)]
    fn nlink_large_and_emit(n: usize) -> usize {
        let model = kanegen_models::nlink::build(n, false).expect("derives");
        kanegen::codegen::emit_model(&model).expect("emits").1
    }
    /// Derivation plus lowering and emission (Rust, manifest, CasADi
    /// Python) of the largest family member.
    #[divan::bench(sample_count = 5)]
    fn nlink_24_and_emit() -> usize {
        let model = kanegen_models::nlink::build(24, false).expect("derives");
        kanegen::codegen::emit_model(&model).expect("emits").1
    }
}

/// The large n-link members, n = 32, 48, 64: derivation and emission are
/// timed (`derive/nlink_large_and_emit`), their operation counts printed,
/// and their `udot` — the articulated-body recursion
/// (`kanegen::mechanics::recursive`), and the looped solve
/// (`kanegen::looped`) beside it — timed against Pinocchio's ABA
/// (`nlink_large`); SymPy's derivation is out of reach (12.7 s at n = 24,
/// growing faster than n³).
const LARGE_NS: [usize; 3] = kanegen_peers::LARGE_NS;

/// kanegen's `udot` on the large n-link carts (`kanegen_udot_<n>`: the
/// recursion; `udot_looped_<n>`: the looped solve; both beside Pinocchio's
/// ABA in one run) and on n = 8…24 in three forms (`udot_looped_<n>` beside
/// `udot_unrolled_<n>`: the measurement behind
/// `kanegen::looped::LOOPED_FROM`; `udot_recursive_<n>`, these members' own
/// `udot`, beside `udot_unrolled_<n>`: the measurement behind
/// `kanegen::mechanics::recursive::RECURSIVE_FROM`).
mod nlink_large {
    use super::*;
    type Args<const N: usize> = (f64, [f64; N], [f64; N], [f64; 4], [f64; 0], [f64; 1]);
    fn args<const N: usize>() -> Args<N> {
        (
            0.0,
            arr::<N>(&lcg(1, N)),
            arr::<N>(&lcg(2, N)),
            [2.0, 0.5, 0.4, 9.81],
            [],
            [1.5],
        )
    }
    macro_rules! udot {
        ($name:ident, $m:ident, $n:literal) => {
            #[divan::bench(sample_count = 200, sample_size = 100)]
            fn $name(b: Bencher) {
                let (t, q, u, p, s, i) = args::<$n>();
                b.bench_local(|| {
                    kg::$m::udot::<f64>(
                        black_box(t),
                        black_box(&q),
                        black_box(&u),
                        black_box(&p),
                        black_box(&s),
                        black_box(&i),
                    )
                });
            }
        };
    }
    udot!(kanegen_udot_32, nlink_cart_32, 33);
    udot!(kanegen_udot_48, nlink_cart_48, 49);
    udot!(kanegen_udot_64, nlink_cart_64, 65);
    udot!(udot_looped_32, nlink_cart_32_looped, 33);
    udot!(udot_looped_48, nlink_cart_48_looped, 49);
    udot!(udot_looped_64, nlink_cart_64_looped, 65);
    udot!(udot_looped_8, nlink_cart_8_looped, 9);
    udot!(udot_looped_12, nlink_cart_12_looped, 13);
    udot!(udot_looped_16, nlink_cart_16_looped, 17);
    udot!(udot_looped_24, nlink_cart_24_looped, 25);
    udot!(udot_unrolled_8, nlink_cart_8_unrolled, 9);
    udot!(udot_unrolled_12, nlink_cart_12_unrolled, 13);
    udot!(udot_unrolled_16, nlink_cart_16_unrolled, 17);
    udot!(udot_unrolled_24, nlink_cart_24_unrolled, 25);
    udot!(udot_recursive_8, nlink_cart_8, 9);
    udot!(udot_recursive_12, nlink_cart_12, 13);
    udot!(udot_recursive_16, nlink_cart_16, 17);
    udot!(udot_recursive_24, nlink_cart_24, 25);

    #[cfg(pinocchio)]
    fn bench<const N: usize>(b: Bencher) {
        let (_, q, u, p, _, i) = args::<N>();
        let mut aba = kanegen_peers::pinocchio::nlink::<N>(&p).expect("builds");
        b.bench_local(|| aba.udot(black_box(&q), black_box(&u), black_box(&i)));
    }
    #[cfg(pinocchio)]
    #[divan::bench(sample_count = 200, sample_size = 100)]
    fn pinocchio_aba_32(b: Bencher) {
        bench::<33>(b)
    }
    #[cfg(pinocchio)]
    #[divan::bench(sample_count = 200, sample_size = 100)]
    fn pinocchio_aba_48(b: Bencher) {
        bench::<49>(b)
    }
    #[cfg(pinocchio)]
    #[divan::bench(sample_count = 200, sample_size = 100)]
    fn pinocchio_aba_64(b: Bencher) {
        bench::<65>(b)
    }
}

/// A reproducible point: q, u in [−1, 1].
fn lcg(seed: u64, n: usize) -> Vec<f64> {
    let mut s = seed;
    (0..n)
        .map(|_| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        })
        .collect()
}

fn arr<const N: usize>(v: &[f64]) -> [f64; N] {
    v.try_into().expect("length")
}

/// Every argument of a kernel through `black_box`, once per call.
#[inline(always)]
#[allow(clippy::type_complexity)]
fn opaque<Q, U, P, S, I>((t, q, u, p, s, i): &(f64, Q, U, P, S, I)) -> (f64, &Q, &U, &P, &S, &I) {
    (
        black_box(*t),
        black_box(q),
        black_box(u),
        black_box(p),
        black_box(s),
        black_box(i),
    )
}

/// One kernel benchmark `$name` in a model's module (which defines
/// `args()`): `$body` evaluated per call on the black-boxed arguments
/// `(t, q, u, p, s, i)`.
macro_rules! bench {
    ($name:ident, |$t:ident, $q:ident, $u:ident, $p:ident, $s:ident, $i:ident| $body:expr) => {
        #[divan::bench(sample_count = 200, sample_size = 1000)]
        fn $name(b: Bencher) {
            let a = args();
            b.bench_local(|| {
                let ($t, $q, $u, $p, $s, $i) = opaque(&a);
                $body
            });
        }
    };
}

/// A CasADi benchmark `$name` in a model's module (which defines
/// `args()`): `$setup` once (CasADi's functions, output buffers), then
/// `$body` per call with `$t` the black-boxed time and `$a` the
/// black-boxed slice arguments.
macro_rules! casadi_bench {
    ($name:ident, { $($setup:tt)* }, |$t:ident, $a:ident| $body:expr) => {
        #[cfg(casadi)]
        #[divan::bench(sample_count = 200, sample_size = 1000)]
        fn $name(b: Bencher) {
            let (t, q, u, p, s, i) = args();
            $($setup)*
            b.bench_local(|| {
                let $t = black_box(t);
                let $a = [
                    black_box(&q[..]),
                    black_box(&u[..]),
                    black_box(&p[..]),
                    black_box(&s[..]),
                    black_box(&i[..]),
                ];
                $body
            });
        }
    };
}

/// The benchmarks of one kernel (`mass_matrix`, `forcing`) of a model
/// (`$m`) against every peer; `$index` is its place among CasADi's
/// functions, `$len` its output's length.
macro_rules! output_benches {
    ($m:ident, $kernel:ident, $index:literal, $len:expr) => {
        mod $kernel {
            use super::*;
            bench!(kanegen, |t, q, u, p, s, i| kg::$m::$kernel::<f64>(
                t, q, u, p, s, i
            ));
            bench!(sympy, |t, q, u, p, s, i| sympy::$m::$kernel(
                t, q, u, p, s, i
            ));
            bench!(wrenfold, |t, q, u, p, s, i| wrenfold::$m::$kernel(
                t, q, u, p, s, i
            ));
            bench!(symforce, |t, q, u, p, s, i| symforce::$m::$kernel(
                t, q, u, p, s, i
            ));
            casadi_bench!(
                casadi,
                {
                    let mut function = kanegen_peers::casadi::$m::functions()
                        .into_iter()
                        .nth($index)
                        .expect("M, f and qdot");
                    let mut out = [0.0; $len];
                },
                |t, a| {
                    function.call(t, a, &mut out);
                    black_box(&out);
                }
            );
        }
    };
}
/// The benchmarks of one model's kernels against every peer, in the
/// model's module (which defines `N`, the number of speeds, and `args()`):
/// `mass_matrix`, `forcing`, `udot` (with the model's Pinocchio benchmark
/// `$aba`, timing `udot` of the `Aba` that `$build` makes, at `args()`) and
/// `rhs`.
macro_rules! kernel_benches {
    ($m:ident, $aba:ident = $build:expr) => {
        output_benches!($m, mass_matrix, 0, N * N);
        output_benches!($m, forcing, 1, N);

        mod udot {
            use super::*;
            bench!(kanegen, |t, q, u, p, s, i| kg::$m::udot::<f64>(
                t, q, u, p, s, i
            ));
            bench!(kanegen_mf_lu, |t, q, u, p, s, i| lu_solve(
                &kg::$m::mass_matrix::<f64>(t, q, u, p, s, i),
                &kg::$m::forcing::<f64>(t, q, u, p, s, i),
            ));
            bench!(sympy_lu, |t, q, u, p, s, i| lu_solve(
                &sympy::$m::mass_matrix(t, q, u, p, s, i),
                &sympy::$m::forcing(t, q, u, p, s, i),
            ));
            bench!(wrenfold_lu, |t, q, u, p, s, i| lu_solve(
                &wrenfold::$m::mass_matrix(t, q, u, p, s, i),
                &wrenfold::$m::forcing(t, q, u, p, s, i),
            ));
            bench!(symforce_lu, |t, q, u, p, s, i| lu_solve(
                &symforce::$m::mass_matrix(t, q, u, p, s, i),
                &symforce::$m::forcing(t, q, u, p, s, i),
            ));
            #[cfg(pinocchio)]
            #[divan::bench(sample_count = 200, sample_size = 1000)]
            fn $aba(b: Bencher) {
                let (_, q, u, _, _, i) = args();
                let mut aba = $build.expect("builds");
                b.bench_local(|| aba.udot(black_box(&q), black_box(&u), black_box(&i)));
            }
            casadi_bench!(
                casadi_lu,
                {
                    let [mut m, mut f, _] = kanegen_peers::casadi::$m::functions();
                    let (mut mo, mut fo) = ([[0.0; N]; N], [0.0; N]);
                },
                |t, a| {
                    m.call(t, a, mo.as_flattened_mut());
                    f.call(t, a, &mut fo);
                    lu_solve(&mo, &fo)
                }
            );
        }

        mod rhs {
            use super::*;
            bench!(kanegen, |t, q, u, p, s, i| kg::$m::rhs::<f64>(
                t, q, u, p, s, i
            ));
            bench!(sympy_lu, |t, q, u, p, s, i| (
                sympy::$m::qdot(t, q, u, p, s, i),
                lu_solve(
                    &sympy::$m::mass_matrix(t, q, u, p, s, i),
                    &sympy::$m::forcing(t, q, u, p, s, i),
                ),
            ));
            casadi_bench!(
                casadi_lu,
                {
                    let [mut m, mut f, mut k] = kanegen_peers::casadi::$m::functions();
                    let (mut mo, mut fo, mut ko) = ([[0.0; N]; N], [0.0; N], [0.0; N]);
                },
                |t, a| {
                    k.call(t, a, &mut ko);
                    m.call(t, a, mo.as_flattened_mut());
                    f.call(t, a, &mut fo);
                    (ko, lu_solve(&mo, &fo))
                }
            );
        }
    };
}

macro_rules! nlink {
    ($m:ident, $n:literal) => {
        mod $m {
            use super::*;
            const N: usize = $n;
            type Args = (f64, [f64; N], [f64; N], [f64; 4], [f64; 0], [f64; 1]);
            fn args() -> Args {
                (
                    0.0,
                    arr(&lcg(1, N)),
                    arr(&lcg(2, N)),
                    [2.0, 0.5, 0.4, 9.81],
                    [],
                    [1.5],
                )
            }

            kernel_benches!(
                $m,
                pinocchio_aba = kanegen_peers::pinocchio::nlink::<N>(&args().3)
            );
        }
    };
}

nlink!(nlink_cart_1, 2);
nlink!(nlink_cart_2, 3);
nlink!(nlink_cart_4, 5);
nlink!(nlink_cart_8, 9);
nlink!(nlink_cart_12, 13);
nlink!(nlink_cart_16, 17);
nlink!(nlink_cart_24, 25);

/// `(t, q, u, params, specified, inputs)` of the baked MGA.
pub type MgaArgs = (f64, [f64; 6], [f64; 6], [f64; 9], [f64; 12], [f64; 6]);

/// The MGA's state, morphing and loads (documented parameters).
pub fn args_mga() -> MgaArgs {
    (
        0.0,
        [10.0, 3.0e4, -5.0, 0.1, 0.2, -0.3],
        [1800.0, -120.0, 40.0, 0.8, -0.5, 0.6],
        [
            1550.0, 30.0, 300.0, 2612.0, 2612.0, 50.0, 20.0, 50.0, 9.80665,
        ],
        [
            0.3, 0.1, 0.02, 0.2, -0.05, 0.01, 0.25, 0.08, -0.03, 0.15, 0.04, 0.02,
        ],
        [3.0e3, 1.5e4, -2.0e3, 300.0, -200.0, 800.0],
    )
}

/// The runtime-geometry arguments: `params` extended by η, H, L_in, L_out.
pub fn runtime_params(p: &[f64; 9]) -> [f64; 13] {
    let mut out = [0.0; 13];
    out[..9].copy_from_slice(p);
    out[9..].copy_from_slice(&[0.7, 0.3, 0.9, 1.5968]);
    out
}

macro_rules! mga {
    ($m:ident, $np:literal, $params:expr) => {
        mod $m {
            use super::*;
            const N: usize = 6;
            type Args = (f64, [f64; 6], [f64; 6], [f64; $np], [f64; 12], [f64; 6]);
            fn args() -> Args {
                let (t, q, u, p, s, i) = args_mga();
                (t, q, u, $params(&p), s, i)
            }

            kernel_benches!(
                $m,
                pinocchio_aba_locked = {
                    // the baked parameters at the documented geometry, Δ frozen
                    let (_, _, _, p, s, _) = args_mga();
                    let delta = [s[0], s[3], s[6], s[9]];
                    kanegen_peers::pinocchio::mga_locked(&runtime_params(&p), &delta)
                }
            );
        }
    };
}

fn baked(p: &[f64; 9]) -> [f64; 9] {
    *p
}

mga!(mga, 9, baked);
mga!(mga_runtime, 13, runtime_params);

/// The free rigid body (`kanegen_kernels::rigid_body`) against Pinocchio's
/// ABA on one free-flyer joint.
mod rigid_body {
    use super::*;
    type Args = ([f64; 6], [f64; 6], [f64; 8], [f64; 6]);
    fn args() -> Args {
        (
            [1.0, -2.0, 3.0, 0.3, -0.2, 0.9],
            [5.0, -1.0, 0.5, 0.2, -0.4, 0.7],
            [2.0, 3.0, 3.5, 2.5, 0.1, -0.2, 0.15, 9.81],
            [1.0, -2.0, 3.0, 0.5, -0.3, 0.2],
        )
    }
    mod udot {
        use super::*;
        #[divan::bench(sample_count = 200, sample_size = 1000)]
        fn kanegen(b: Bencher) {
            let (q, u, p, i) = args();
            b.bench_local(|| {
                kanegen_kernels::rigid_body::udot::<f64>(
                    black_box(0.0),
                    black_box(&q),
                    black_box(&u),
                    black_box(&p),
                    black_box(&[0.0f64; 0]),
                    black_box(&i),
                )
            });
        }
        #[cfg(pinocchio)]
        #[divan::bench(sample_count = 200, sample_size = 1000)]
        fn pinocchio_aba(b: Bencher) {
            let (q, u, p, i) = args();
            let mut aba = kanegen_peers::pinocchio::rigid_body(&p).expect("builds");
            b.bench_local(|| aba.udot(black_box(&q), black_box(&u), black_box(&i)));
        }
    }
}

/// The hand-written Newton–Euler MGA (`tests/src/reference/mga.rs`): its
/// geometry is a runtime parameter (`MgaParams`).
mod mga_hand_written {
    use super::*;
    use kanegen_tests::reference::mga::{self as hw, Aero, MgaParams, Morphing};

    fn inputs() -> (MgaParams, [f64; 12], Morphing, Aero) {
        let (_, q, u, p, s, i) = args_mga();
        hand_written_mga(&p, &q, &u, &s, &i)
    }

    #[divan::bench(sample_count = 200, sample_size = 1000)]
    fn mass_matrix_and_forcing(b: Bencher) {
        let (p, s, m, a) = inputs();
        b.bench_local(|| hw::equations(black_box(&p), black_box(&s), black_box(&m), black_box(&a)));
    }
    #[divan::bench(sample_count = 200, sample_size = 1000)]
    fn udot(b: Bencher) {
        let (p, s, m, a) = inputs();
        b.bench_local(|| {
            hw::accelerations(black_box(&p), black_box(&s), black_box(&m), black_box(&a))
        });
    }
    #[divan::bench(sample_count = 200, sample_size = 1000)]
    fn udot_lu(b: Bencher) {
        let (p, s, m, a) = inputs();
        b.bench_local(|| {
            let (am, bv) =
                hw::equations(black_box(&p), black_box(&s), black_box(&m), black_box(&a));
            lu_solve(&am, &bv)
        });
    }
    #[divan::bench(sample_count = 200, sample_size = 1000)]
    fn rhs(b: Bencher) {
        let (p, s, m, a) = inputs();
        b.bench_local(|| hw::rhs(black_box(&p), black_box(&s), black_box(&m), black_box(&a)));
    }
}
