//! Issue 13: `helicopter` declared with `model!` (an airframe with a
//! `rotor` mounted at its hub, fuselage/tailplane/fin forces, the tail
//! rotor's inflow an `implicit` unknown) derives the same kernels as the
//! 750-line hand build of engine calls it replaced. The kernels that build
//! generated are kept as a frozen copy (`tests/fixtures/helicopter_frozen.rs`,
//! [`kanegen_tests::frozen_twin!`]); every kernel of the regenerated
//! `kanegen_kernels::helicopter` is compared with its frozen twin at 1000
//! seeded random states (parameters: the four data sets of
//! `kanegen_rotor_data`, each value scaled by a random factor in
//! [0.8, 1.2]), relative to the call's largest entry (normwise, floor 1),
//! errors reduced through kanegen-compare (NaN fails).
//!
//! **Where the main rotor's momentum inflow has converged** (the
//! `inflow_residual` output |g| ≤ 1e-12 after its eight Newton steps: 993
//! of the 1000 states) the two builds agree to 1e-12 ([`TOLERANCE`];
//! measured ≤ 1.9e-14 normwise, `mass_matrix` and `qdot` bit for bit).
//!
//! **Where it has not** (7 states, |g| from 8e-8 to 0.61, the worst two in
//! steep descents of 7 and 27 m/s, the vortex-ring and windmill-brake
//! region where the uniform momentum equation has no root near the hover
//! start, so the kernels return the eighth iterate of a Newton map that
//! has not settled) no f64 formulation can promise 1e-12: the rounding of
//! any f64 evaluation is amplified through the unsettled iteration. This
//! was measured against the truth, the frozen kernels evaluated in
//! double-double ([`kanegen_tests::twin::Dd`], about 106 bits), at each
//! such state and [`NEIGHBOURS`] f64 neighbours of it (inputs moved by up
//! to an ulp): at g = 0.087 both builds agree bit for bit in the Jacobians
//! and are both 1.5e-11 off the truth; at g = −0.61 the frozen build is up
//! to 6.5e-12 off it and the declared one up to 1.05e-11 (2.4 times the
//! frozen's), while the two differ by 4.8e-12 at the state itself. The
//! difference does not come from how the inflow is solved: writing the
//! Newton slope as the hand build did (g′ = 1 + c1/(2s) − C_T λ/(2s³)) or
//! C_T as T̄ N I_β/(ρπR⁵) regenerates bit-identical kernels (the engine's
//! canonical forms). The iteration's inputs are rounded differently
//! upstream (the hub kinematics: at g = −0.61 the builds' μ differ by one
//! ulp), and the unsettled iteration amplifies such differences about
//! 10⁴-fold (λ: 1.9e-12 apart). There
//! the builds are asserted within [`UNSETTLED_TOLERANCE`] of each other and
//! the declared one no less accurate than the frozen one to a factor
//! [`ACCURACY_RATIO`]. The random state distribution is not narrowed:
//! every state is checked, by the bound that holds there.

kanegen_tests::frozen_twin!("../fixtures/helicopter_frozen.rs");

use kanegen_compare::{nan_max, Worst};
use kanegen_kernels::helicopter as now;
use kanegen_rotor_data::{HELICOPTERS, PARAMETERS};
use kanegen_tests::reference::TestRng;
use kanegen_tests::twin::{
    assert_each_within, dd, flat, norm_scale, record_named, record_rel_err, to_f64,
};

type Args<T> = ([T; 9], [T; 9], [T; 42], [T; 4]);

/// A random flight state, helicopter and control setting.
fn sample(rng: &mut TestRng, k: usize) -> Args<f64> {
    let mut u = |lo: f64, hi: f64| rng.uniform(lo, hi);
    let mut q = [0.0; 9];
    for (i, x) in q.iter_mut().enumerate() {
        *x = match i {
            0..=2 => u(-100.0, 100.0),
            3..=5 => u(-0.4, 0.4),
            _ => u(-0.1, 0.1),
        };
    }
    let mut v = [0.0; 9];
    for (i, x) in v.iter_mut().enumerate() {
        *x = match i {
            0..=2 => u(-30.0, 30.0),
            3..=5 => u(-0.5, 0.5),
            _ => u(-1.0, 1.0),
        };
    }
    let h = &HELICOPTERS[k % HELICOPTERS.len()];
    let mut p = h.values;
    for (x, spec) in p.iter_mut().zip(PARAMETERS) {
        // the teeter switch stays 0 or 1
        if spec.0 != "teeter" {
            *x *= u(0.8, 1.2);
        }
    }
    let i = [u(0.05, 0.3), u(-0.1, 0.1), u(-0.1, 0.1), u(-0.2, 0.3)];
    (q, v, p, i)
}

/// The two builds' worst difference where the main rotor's inflow has
/// converged (normwise, floor 1), and each build's worst distance from the
/// double-double truth where it has not (beyond that state's conditioning).
const TOLERANCE: f64 = 1e-12;

/// The two f64 builds' worst difference where the inflow has not converged
/// (measured 4.8e-12): rounding amplified by the unsettled Newton map.
const UNSETTLED_TOLERANCE: f64 = 1e-11;

/// |g| of the momentum equation after the Newton steps below which the
/// inflow counts as converged (converged states: |g| ≤ 4e-17 measured).
const CONVERGED: f64 = 1e-12;

/// How much less accurate than the frozen build the declared one may be
/// near an unconverged state (their worst distances from the truth there,
/// each at least [`TOLERANCE`]; measured 2.4, at the steepest descent).
const ACCURACY_RATIO: f64 = 4.0;

/// The f64 neighbours of an unconverged state at which both builds are
/// also compared with the truth.
const NEIGHBOURS: usize = 8;

/// The kernels, in the order of [`kernels!`]'s outputs.
const KERNELS: [&str; 8] = [
    "mass_matrix",
    "forcing",
    "qdot",
    "udot",
    "outputs",
    "jacobian_state",
    "jacobian_inputs",
    "rhs",
];

fn ok<T>(r: Result<T, kanegen_kernels::real::KernelError>) -> T {
    r.unwrap_or_else(|e| panic!("kernel error at a sampled state: {e:?}"))
}

/// Every kernel of the module `$m` at `$a` (an `&Args`), each output as a
/// `Vec`, in the order of [`KERNELS`].
macro_rules! kernels {
    ($m:ident, $a:expr) => {{
        let (q, u, p, i) = $a;
        [
            flat($m::mass_matrix(q, u, p, i)),
            $m::forcing(q, u, p, i).to_vec(),
            $m::qdot(q, u, p, i).to_vec(),
            ok($m::udot(q, u, p, i)).to_vec(),
            ok($m::outputs(q, u, p, i)).to_vec(),
            flat(ok($m::jacobian_state(q, u, p, i))),
            flat(ok($m::jacobian_inputs(q, u, p, i))),
            ok($m::rhs(q, u, p, i)).to_vec(),
        ]
    }};
}

/// The frozen kernels in double-double at `a`, rounded to f64.
fn truth(a: &Args<f64>) -> [Vec<f64>; 8] {
    let x = (dd(&a.0), dd(&a.1), dd(&a.2), dd(&a.3));
    kernels!(frozen, (&x.0, &x.1, &x.2, &x.3)).map(|v| v.into_iter().map(to_f64).collect())
}

/// A neighbour of `a` in f64: every input but the teeter switch moved by
/// up to an ulp, (1 + δ)x rounded, |δ| ≤ ε.
fn neighbour(a: &Args<f64>, rng: &mut TestRng) -> Args<f64> {
    let mut nudge = |x: f64| x * (1.0 + f64::EPSILON * rng.uniform(-1.0, 1.0));
    let mut p = a.2;
    for (k, x) in p.iter_mut().enumerate() {
        if k != frozen::params::TEETER {
            *x = nudge(*x);
        }
    }
    (
        a.0.map(&mut nudge),
        a.1.map(&mut nudge),
        p,
        a.3.map(&mut nudge),
    )
}

/// Normwise distance of `got` from `want` (floor 1).
fn normwise(got: &[f64], want: &[f64]) -> f64 {
    kanegen_compare::worst_rel_err(got, want, norm_scale(want)).value()
}

/// Each build's worst normwise distance from the truth, per kernel, over
/// `a` and [`NEIGHBOURS`] f64 neighbours of it: (declared, frozen).
fn accuracy_near(a: &Args<f64>, rng: &mut TestRng) -> ([f64; 8], [f64; 8]) {
    let (mut e_now, mut e_frozen) = ([0.0; 8], [0.0; 8]);
    for j in 0..=NEIGHBOURS {
        let x = if j == 0 { *a } else { neighbour(a, rng) };
        let args = (&x.0, &x.1, &x.2, &x.3);
        let exact = truth(&x);
        for (((n, e), g), w) in (0..8).zip(&mut e_now).zip(kernels!(now, args)).zip(&exact) {
            *e = nan_max(*e, normwise(&g, w));
            let f = &kernels!(frozen, args)[n];
            e_frozen[n] = nan_max(e_frozen[n], normwise(f, w));
        }
    }
    (e_now, e_frozen)
}

#[test]
fn declared_helicopter_kernels_equal_the_frozen_hand_built_ones() {
    let mut rng = TestRng::new(13);
    let mut neighbours = TestRng::new(31);
    let mut settled: Vec<(&str, Worst)> = Vec::new();
    let mut unsettled: Vec<(&str, Worst)> = Vec::new();
    // per unconverged state and kernel: distance from the truth over its bound
    let mut conditioned: Vec<(&str, Worst)> = Vec::new();
    for k in 0..1000 {
        let a = sample(&mut rng, k);
        let args = (&a.0, &a.1, &a.2, &a.3);
        let got = kernels!(now, args);
        let want = kernels!(frozen, args);
        let g = want[4][frozen::outputs::INFLOW_RESIDUAL];
        let table = if g.abs() <= CONVERGED {
            &mut settled
        } else {
            &mut unsettled
        };
        for ((name, x), y) in KERNELS.iter().zip(&got).zip(&want) {
            record_rel_err(table, name, (x, y), norm_scale(y));
        }
        if g.abs() <= CONVERGED {
            continue;
        }
        let (e_now, e_frozen) = accuracy_near(&a, &mut neighbours);
        for ((name, d), f) in KERNELS.iter().zip(e_now).zip(e_frozen) {
            println!("unconverged state {k} (g = {g:.2e}) {name}: from the truth, declared {d:.2e}, frozen {f:.2e}");
            record_named(&mut conditioned, name, d / nan_max(TOLERANCE, f));
        }
    }
    let n_unsettled = unsettled.first().map_or(0, |(_, w)| w.count());
    println!("{n_unsettled} of 1000 states with an unconverged main-rotor inflow");
    assert!(n_unsettled <= 10, "{n_unsettled} unconverged states");
    assert_each_within(
        "converged, declared vs frozen",
        &settled,
        1000 - n_unsettled,
        TOLERANCE,
    );
    assert_each_within(
        "unconverged, declared vs frozen",
        &unsettled,
        n_unsettled,
        UNSETTLED_TOLERANCE,
    );
    assert_each_within(
        "unconverged, declared's distance from the truth over the frozen's (floor 1e-12)",
        &conditioned,
        n_unsettled,
        ACCURACY_RATIO,
    );
}

#[test]
fn the_layouts_are_the_frozen_ones() {
    kanegen_tests::assert_layout_frozen!(
        KERNELS.name,
        q::LEN,
        u::LEN,
        params::LEN,
        inputs::LEN,
        outputs::LEN,
        q::B1,
        u::B1_DOT,
        params::Z_VF,
        inputs::THETA_TR,
        outputs::ROTOR_N,
        outputs::TAIL_THRUST,
    );
}
