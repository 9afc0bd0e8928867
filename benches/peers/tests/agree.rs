//! Every implementation in the harness computes the same thing: the peers
//! (SymPy-printed Rust, CasADi C, wrenfold's and SymForce's Rust, and with
//! the venv Pinocchio's ABA) against kanegen's kernels at random points,
//! SymForce 0.12's unpatched printer shown wrong on the MGA's forcing, the runtime-geometry MGA against the baked one at the documented
//! geometry, and kanegen's u̇ against the hand-written Newton–Euler MGA.
//! This is what makes the benchmark's ratios comparisons of equals.

use kanegen_peers::{kanegen as kg, symforce, sympy, wrenfold};

#[path = "../hand_written.rs"]
mod hand_written;
#[path = "../lu.rs"]
mod lu;
use hand_written::hand_written_mga;
use kanegen_compare::nan_max;
use kanegen_tests::reference::mga::{self as hw, MgaParams};
use kanegen_tests::reference::TestRng;
use lu::lu_solve;

/// max |x|, at least 1; NaN if any element is.
fn scale_of(want: &[f64]) -> f64 {
    want.iter().fold(1.0, |a, x| nan_max(a, x.abs()))
}

/// max |got − want| / scale_of(want); NaN if any value is NaN.
fn rel_err(got: &[f64], want: &[f64]) -> f64 {
    assert_eq!(got.len(), want.len(), "length");
    let scale = scale_of(want);
    got.iter()
        .zip(want)
        .fold(0.0, |a, (g, w)| nan_max(a, (g - w).abs() / scale))
}

/// `got` equals `want` to 1e-10 relative to max(1, max |want|); a NaN
/// anywhere fails (the comparisons are false for NaN).
fn close(what: &str, got: &[f64], want: &[f64]) {
    assert_eq!(got.len(), want.len(), "{what}: length");
    let scale = scale_of(want);
    assert!(scale.is_finite(), "{what}: reference not finite: {want:?}");
    for (k, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(
            (g - w).abs() <= 1e-10 * scale,
            "{what}[{k}]: {g} vs {w} (scale {scale})"
        );
    }
}

fn draw<const N: usize>(rng: &mut TestRng, lo: f64, hi: f64) -> [f64; N] {
    std::array::from_fn(|_| rng.uniform(lo, hi))
}

/// `(label, M, f, q̇)` of the peer module `$m` at the kernel arguments
/// `$a = (q, u, p, s, i)` (t = 0).
macro_rules! peer_outputs {
    ($label:expr, $($m:ident)::+, $a:expr) => {{
        let (q, u, p, s, i) = $a;
        (
            $label,
            $($m)::+::mass_matrix(0.0, q, u, p, s, i),
            $($m)::+::forcing(0.0, q, u, p, s, i),
            $($m)::+::qdot(0.0, q, u, p, s, i),
        )
    }};
}

/// A peer's `(label, M, f, q̇)` equals kanegen's `M`, `f`, `q̇` ([`close`]).
fn close_peer<const N: usize>(
    (what, pm, pf, pq): (&str, [[f64; N]; N], [f64; N], [f64; N]),
    m: &[[f64; N]; N],
    f: &[f64],
    qd: &[f64],
) {
    close(&format!("{what} M"), pm.as_flattened(), m.as_flattened());
    close(&format!("{what} f"), &pf, f);
    close(&format!("{what} qdot"), &pq, qd);
}

/// CasADi's `M` (flattened), `f` and `q̇` of an `n`-coordinate model at the
/// kernel arguments `a` (t = 0).
#[cfg(casadi)]
fn casadi_outputs(
    [mut cm, mut cf, mut cq]: [kanegen_peers::casadi::Function; 3],
    a: [&[f64]; 5],
    n: usize,
) -> [Vec<f64>; 3] {
    let (mut mo, mut fo, mut qo) = (vec![0.0; n * n], vec![0.0; n], vec![0.0; n]);
    cm.call(0.0, a, &mut mo);
    cf.call(0.0, a, &mut fo);
    cq.call(0.0, a, &mut qo);
    [mo, fo, qo]
}

macro_rules! nlink_agrees {
    ($test:ident, $m:ident, $n:literal) => {
        #[test]
        fn $test() {
            let mut rng = TestRng::new($n);
            for _ in 0..50 {
                let q: [f64; $n] = draw(&mut rng, -2.0, 2.0);
                let u: [f64; $n] = draw(&mut rng, -2.0, 2.0);
                let p: [f64; 4] = std::array::from_fn(|_| 10f64.powf(rng.uniform(-1.0, 1.0)));
                let (s, i) = ([0.0; 0], [rng.uniform(-5.0, 5.0)]);
                let m = kg::$m::mass_matrix::<f64>(0.0, &q, &u, &p, &s, &i);
                let f = kg::$m::forcing::<f64>(0.0, &q, &u, &p, &s, &i);
                let qd = kg::$m::qdot::<f64>(0.0, &q, &u, &p, &s, &i);
                let ud = kg::$m::udot::<f64>(0.0, &q, &u, &p, &s, &i).expect("positive definite");
                let args = (&q, &u, &p, &s, &i);
                let sympy = peer_outputs!("sympy", sympy::$m, args);
                close_peer(sympy, &m, &f, &qd);
                close(
                    "LU of sympy's M, f",
                    &lu_solve(&sympy.1, &sympy.2).expect("regular"),
                    &ud,
                );
                for peer in [
                    peer_outputs!("wrenfold", wrenfold::$m, args),
                    peer_outputs!("symforce", symforce::$m, args),
                ] {
                    close_peer(peer, &m, &f, &qd);
                }
                #[cfg(pinocchio)]
                {
                    let mut aba = kanegen_peers::pinocchio::nlink::<$n>(&p).expect("builds");
                    close("pinocchio aba", &aba.udot(&q, &u, &i).expect("runs"), &ud);
                }
                #[cfg(casadi)]
                {
                    let fs = kanegen_peers::casadi::$m::functions();
                    let [mo, fo, qo] = casadi_outputs(fs, [&q, &u, &p, &s, &i], $n);
                    close("casadi M", &mo, m.as_flattened());
                    close("casadi f", &fo, &f);
                    close("casadi qdot", &qo, &qd);
                }
            }
        }
    };
}

nlink_agrees!(nlink_1, nlink_cart_1, 2);
nlink_agrees!(nlink_2, nlink_cart_2, 3);
nlink_agrees!(nlink_3, nlink_cart_3, 4);
nlink_agrees!(nlink_4, nlink_cart_4, 5);
nlink_agrees!(nlink_8, nlink_cart_8, 9);
nlink_agrees!(nlink_12, nlink_cart_12, 13);
nlink_agrees!(nlink_16, nlink_cart_16, 17);
nlink_agrees!(nlink_24, nlink_cart_24, 25);

struct MgaPoint {
    q: [f64; 6],
    u: [f64; 6],
    p: [f64; 9],
    s: [f64; 12],
    i: [f64; 6],
}

fn mga_point(rng: &mut TestRng) -> MgaPoint {
    let d = MgaParams::documented();
    let mut q: [f64; 6] = draw(rng, -0.6, 0.6);
    q[1] = rng.uniform(0.0, 3.0e4);
    let mut u: [f64; 6] = draw(rng, -1.0, 1.0);
    u[0] = rng.uniform(200.0, 2000.0);
    u[1] *= 100.0;
    u[2] *= 100.0;
    let mut s = [0.0; 12];
    for k in 0..4 {
        s[3 * k] = rng.uniform(0.0, 0.688);
        s[3 * k + 1] = rng.uniform(-0.3, 0.3);
        s[3 * k + 2] = rng.uniform(-0.5, 0.5);
    }
    MgaPoint {
        q,
        u,
        p: [d.m_f, d.m_w, d.ix, d.iy, d.iz, d.i1, d.i2, d.i3, d.g],
        s,
        i: std::array::from_fn(|_| rng.uniform(-2.0e4, 2.0e4)),
    }
}

fn runtime(p: &[f64; 9]) -> [f64; 13] {
    let mut out = [0.0; 13];
    out[..9].copy_from_slice(p);
    out[9..].copy_from_slice(&[0.7, 0.3, 0.9, 1.5968]);
    out
}

#[test]
fn mga_peers_runtime_geometry_and_hand_written_agree() {
    let mut rng = TestRng::new(0x6a);
    for _ in 0..50 {
        let MgaPoint { q, u, p, s, i } = mga_point(&mut rng);
        let pr = runtime(&p);
        let m = kg::mga::mass_matrix::<f64>(0.0, &q, &u, &p, &s, &i);
        let f = kg::mga::forcing::<f64>(0.0, &q, &u, &p, &s, &i);
        let qd = kg::mga::qdot::<f64>(0.0, &q, &u, &p, &s, &i).expect("a regular attitude");
        let ud = kg::mga::udot::<f64>(0.0, &q, &u, &p, &s, &i).expect("positive definite");
        // runtime geometry at the documented values = baked
        close(
            "runtime M",
            kg::mga_runtime::mass_matrix::<f64>(0.0, &q, &u, &pr, &s, &i).as_flattened(),
            m.as_flattened(),
        );
        close(
            "runtime f",
            &kg::mga_runtime::forcing::<f64>(0.0, &q, &u, &pr, &s, &i),
            &f,
        );
        close(
            "runtime udot",
            &kg::mga_runtime::udot::<f64>(0.0, &q, &u, &pr, &s, &i).expect("pd"),
            &ud,
        );
        // SymPy, baked and runtime
        let (baked, runtime) = ((&q, &u, &p, &s, &i), (&q, &u, &pr, &s, &i));
        for peer in [
            peer_outputs!("sympy mga", sympy::mga, baked),
            peer_outputs!("sympy mga_runtime", sympy::mga_runtime, runtime),
            peer_outputs!("wrenfold mga", wrenfold::mga, baked),
            peer_outputs!("wrenfold mga_runtime", wrenfold::mga_runtime, runtime),
            peer_outputs!("symforce mga (patched printer)", symforce::mga, baked),
            peer_outputs!(
                "symforce mga_runtime (patched printer)",
                symforce::mga_runtime,
                runtime
            ),
        ] {
            close_peer(peer, &m, &f, &qd);
        }
        #[cfg(casadi)]
        for (what, fs, pp) in [
            (
                "casadi mga",
                kanegen_peers::casadi::mga::functions(),
                &p[..],
            ),
            (
                "casadi mga_runtime",
                kanegen_peers::casadi::mga_runtime::functions(),
                &pr[..],
            ),
        ] {
            let [mo, fo, qo] = casadi_outputs(fs, [&q, &u, pp, &s, &i], 6);
            close(&format!("{what} M"), &mo, m.as_flattened());
            close(&format!("{what} f"), &fo, &f);
            close(&format!("{what} qdot"), &qo, &qd);
        }
        // hand-written Newton–Euler
        let (params, state, morph, aero) = hand_written_mga(&p, &q, &u, &s, &i);
        let rhs = hw::rhs(&params, &state, &morph, &aero);
        close("hand-written qdot", &rhs[..6], &qd);
        // u̇ to 1e-9 (the hand-written solve pivots differently)
        let scale = scale_of(&ud);
        for k in 0..6 {
            assert!(
                (rhs[6 + k] - ud[k]).abs() < 1e-9 * scale,
                "hand-written udot[{k}]: {} vs {}",
                rhs[6 + k],
                ud[k]
            );
        }
    }
}

/// SymForce 0.12's Rust printer as released (on SymPy 1.14) drops brackets
/// twice: its `_print_Pow` around a compound base (`(a + u²)^(-1/2)` →
/// `a + u.powf(2).powf(-1/2)`), and SymPy's `_print_Mul`, through the float
/// cast it applies to SymForce's real symbols, around a sum factor
/// (`e·(a·b + c·d)` → `e*a*b + c*d`). Its MGA forcing
/// (`gen/symforce_unpatched/mga.rs`) is wrong at every point, by orders of
/// magnitude; the patched printer (`gen/symforce/`, timed) is right
/// (`mga_peers_runtime_geometry_and_hand_written_agree`).
#[test]
fn symforce_unpatched_printer_gets_the_mga_forcing_wrong() {
    let mut rng = TestRng::new(0x5f);
    let (mut least_f, mut most_m) = (f64::INFINITY, 0.0f64);
    for _ in 0..50 {
        let MgaPoint { q, u, p, s, i } = mga_point(&mut rng);
        let f = kg::mga::forcing::<f64>(0.0, &q, &u, &p, &s, &i);
        let m = kg::mga::mass_matrix::<f64>(0.0, &q, &u, &p, &s, &i);
        let bad_f = kanegen_peers::symforce_unpatched::mga::forcing(0.0, &q, &u, &p, &s, &i);
        let bad_m = kanegen_peers::symforce_unpatched::mga::mass_matrix(0.0, &q, &u, &p, &s, &i);
        let (ef, em) = (
            rel_err(&bad_f, &f),
            rel_err(bad_m.as_flattened(), m.as_flattened()),
        );
        // NaN would count as wrong too, but it would hide the size of the error
        assert!(!ef.is_nan() && !em.is_nan(), "unpatched output NaN");
        least_f = least_f.min(ef);
        most_m = nan_max(most_m, em);
    }
    println!(
        "unpatched SymForce MGA: forcing's least relative error over 50 points {least_f:.3e}, \
         mass matrix's largest {most_m:.3e}"
    );
    assert!(
        least_f > 1e-3,
        "the unpatched printer's forcing is right somewhere: {least_f}"
    );
}

/// Pinocchio's ABA on the free rigid body and on the MGA with its segments
/// locked (Δ drawn, Δ̇ = Δ̈ = 0) equals kanegen's u̇.
#[cfg(pinocchio)]
#[test]
fn pinocchio_rigid_body_and_locked_mga_agree() {
    use kanegen_peers::pinocchio;
    let mut rng = TestRng::new(0x9b);
    for _ in 0..50 {
        // rigid body: m, Ixx, Iyy, Izz, Ixy, Iyz, Ixz, g (products small
        // enough for a positive-definite tensor)
        let mut p = [0.0; 8];
        p[0] = rng.uniform(0.5, 5.0);
        for x in &mut p[1..4] {
            *x = rng.uniform(2.0, 4.0);
        }
        for x in &mut p[4..7] {
            *x = rng.uniform(-0.5, 0.5);
        }
        p[7] = 9.81;
        let q: [f64; 6] = draw(&mut rng, -1.2, 1.2);
        let u: [f64; 6] = draw(&mut rng, -3.0, 3.0);
        let i: [f64; 6] = draw(&mut rng, -10.0, 10.0);
        let want = kanegen_kernels::rigid_body::udot::<f64>(0.0, &q, &u, &p, &[], &i)
            .expect("positive definite");
        let mut aba = pinocchio::rigid_body(&p).expect("builds");
        close(
            "pinocchio rigid body",
            &aba.udot(&q, &u, &i).expect("runs"),
            &want,
        );

        // the MGA, segments locked
        let MgaPoint { q, u, p, mut s, i } = mga_point(&mut rng);
        for k in 0..4 {
            s[3 * k + 1] = 0.0;
            s[3 * k + 2] = 0.0;
        }
        let want = kg::mga::udot::<f64>(0.0, &q, &u, &p, &s, &i).expect("positive definite");
        let delta = [s[0], s[3], s[6], s[9]];
        let mut aba = pinocchio::mga_locked(&runtime(&p), &delta).expect("builds");
        close(
            "pinocchio locked mga",
            &aba.udot(&q, &u, &i).expect("runs"),
            &want,
        );
    }
}

/// The runtime-geometry declaration is the MGA's (`models/kane/mga.kane`,
/// which `models/src/mga.rs` builds) but for its name, its title and the
/// geometry line (values removed): statement lines compared, comments and
/// blank lines aside.
#[test]
fn runtime_geometry_declaration_is_the_mga_declaration() {
    let statements = |text: &str| -> Vec<String> {
        text.lines()
            .map(str::trim)
            .filter(|l| !l.is_empty() && !l.starts_with("//"))
            .map(str::to_string)
            .collect()
    };
    let root = kanegen_models::workspace_root();
    let baked =
        statements(&std::fs::read_to_string(root.join("models/kane/mga.kane")).expect("reads"));
    let runtime_file = include_str!("../src/mga_runtime_geometry.rs");
    let start = runtime_file
        .find("kanegen_derive::model! {")
        .expect("a declaration")
        + "kanegen_derive::model! {".len();
    let end = start + runtime_file[start..].find("\n}\n").expect("its end");
    let runtime = statements(&runtime_file[start..end]);
    assert_eq!(baked.len(), runtime.len(), "{baked:#?}\n{runtime:#?}");
    let differ: Vec<(&String, &String)> =
        baked.iter().zip(&runtime).filter(|(a, b)| a != b).collect();
    assert_eq!(differ.len(), 3, "{differ:#?}");
    for (a, b) in differ {
        let ok = (a.starts_with("name ") && b.starts_with("name "))
            || (a.starts_with("title ") && b.starts_with("title "))
            || (a.contains("parameter eta \"rad\" = 0.7")
                && b == "parameter eta \"rad\", H \"m\", L_in \"m\", L_out \"m\";");
        assert!(ok, "unexpected difference:\n{a}\n{b}");
    }
}
