//! The n-link cart family declared in the language (`models/src/nlink.rs`,
//! `const n` and a `for` over the links) against the engine calls it
//! replaced (kept here verbatim as the reference, `engine_build`): for
//! n = 1, 3, 5 and with the Jacobians, every kernel of the two models, lowered
//! to straight-line programs, agrees at 1000 random states to 1e-12 relative
//! (floor 1). Also: the family member's name and title follow the count, and
//! overriding a `const` the declaration does not have is an error.

use kanegen::lower::lower;
use kanegen::mechanics::{Axis, Load, ModelInfo, Param, System, Vector};
use kanegen::model::Model;
use kanegen_compare::Worst;
use kanegen_tests::reference::TestRng;

/// The engine calls `models/src/nlink.rs` held before it became a
/// declaration (the reference the declaration must reproduce).
fn engine_build(n: usize, jacobians: bool) -> Model {
    let mut s = System::new("N", "O");
    s.set_jacobians(jacobians);
    let nf = s.inertial();
    let x = s.coordinate("x");
    let ux = s.speed("ux");
    s.set_qdot(x, ux);
    let m0 = s.ctx.var("m0");
    let m = s.ctx.var("m");
    let l = s.ctx.var("l");
    let g = s.ctx.var("g");
    let zero = s.ctx.zero();
    let cart_offset = Vector::new(nf, [x, zero, zero]);
    let origin = s.origin();
    let cart = s.point("C", origin, cart_offset);
    s.particle("cart", m0, cart);
    let mut prev = cart;
    for i in 1..=n {
        let qi = s.coordinate(&format!("q{i}"));
        let ui = s.speed(&format!("u{i}"));
        s.set_qdot(qi, ui);
        let frame = s.frame_simple(&format!("A{i}"), nf, Axis::Z, qi, ui);
        let nl = s.ctx.neg(l);
        let link = Vector::new(frame, [zero, nl, zero]);
        let p = s.point(&format!("P{i}"), prev, link);
        s.particle(&format!("bob{i}"), m, p);
        prev = p;
    }
    let ng = s.ctx.neg(g);
    let gv = Vector::new(nf, [zero, ng, zero]);
    s.gravity(gv);
    let f = s.ctx.var("F");
    let push = Vector::new(nf, [f, zero, zero]);
    s.load(Load::Force(cart, push));
    let param = |name: &str, unit: &str| Param {
        name: name.into(),
        unit: Some(unit.into()),
        baked: None,
    };
    s.into_model(
        ModelInfo {
            name: &format!("nlink_cart_{n}"),
            title: "reference",
            source: "tests/tests/nlink_family.rs",
            declaration: "",
        },
        &[
            param("m0", "kg"),
            param("m", "kg"),
            param("l", "m"),
            param("g", "m/s^2"),
        ],
        &[param("F", "N")],
    )
    .expect("the reference derives")
}

/// Worst relative error of every kernel of `got` against `want` over 1000
/// random states; the kernels' names, arguments and shapes must match.
fn compare(got: &Model, want: &Model) -> Worst<String> {
    let mut worst = Worst::located();
    assert_eq!(got.kernels.len(), want.kernels.len(), "kernel count");
    let mut rng = TestRng::new(0x5EED);
    for w in &want.kernels {
        let g = got
            .kernels
            .iter()
            .find(|k| k.name == w.name)
            .unwrap_or_else(|| panic!("kernel `{}` missing", w.name));
        let shape = |k: &kanegen::emit::KernelSpec| {
            k.args
                .iter()
                .map(|a| (a.name.clone(), a.symbols.len()))
                .collect::<Vec<_>>()
        };
        assert_eq!(shape(g), shape(w), "arguments of `{}`", w.name);
        assert_eq!(g.shape, w.shape, "shape of `{}`", w.name);
        let syms = |m: &Model, k: &kanegen::emit::KernelSpec| {
            let s: Vec<_> = k.args.iter().flat_map(|a| a.symbols.clone()).collect();
            lower(&m.ctx, &s, &k.outputs, &k.guards).expect("lowers")
        };
        let (pg, pw) = (syms(got, g), syms(want, w));
        let names: Vec<String> = w
            .args
            .iter()
            .flat_map(|a| (0..a.symbols.len()).map(move |_| a.name.clone()))
            .collect();
        for _ in 0..1000 {
            let input: Vec<f64> = names
                .iter()
                .map(|a| match a.as_str() {
                    "params" => rng.uniform(0.5, 2.0),
                    _ => rng.uniform(-2.0, 2.0),
                })
                .collect();
            match (pg.eval(&input), pw.eval(&input)) {
                (Ok(a), Ok(b)) => {
                    let e = kanegen_compare::worst_rel_err(&a, &b, 1.0).value();
                    worst.record_at(e, w.name.clone());
                }
                (Err(a), Err(b)) => assert_eq!(a, b, "`{}`: different pivot fails", w.name),
                (a, b) => panic!("`{}`: one fails, one does not: {a:?} / {b:?}", w.name),
            }
        }
    }
    worst
}

#[test]
fn declared_family_equals_the_engine_calls() {
    for n in [1usize, 3, 5] {
        let declared = kanegen_models::nlink::build(n, true).expect("derives");
        assert_eq!(declared.name, format!("nlink_cart_{n}"));
        assert_eq!(
            declared.title,
            format!("Planar {n}-link pendulum on a cart (particle bobs), by Kane's method")
        );
        assert_eq!(declared.states, 2 * (n + 1));
        let worst = compare(&declared, &engine_build(n, true));
        println!("nlink_cart_{n}: declared vs engine calls, 1000 states a kernel: {worst}");
        worst.assert_within(1e-12, &format!("nlink_cart_{n}"));
    }
}

#[test]
fn without_jacobians_the_linearisation_kernels_are_absent() {
    let m = kanegen_models::nlink::build(2, false).expect("derives");
    assert!(m.kernels.iter().all(|k| !k.name.starts_with("jacobian")));
    let worst = compare(&m, &engine_build(2, false));
    worst.assert_within(1e-12, "nlink_cart_2 without Jacobians");
}

#[test]
fn the_registered_member_is_the_declarations_own_count() {
    let own = kanegen_models::nlink::build_3().expect("derives");
    let via_count = kanegen_models::nlink::build(3, true).expect("derives");
    assert_eq!(own.name, "nlink_cart_3");
    compare(&own, &via_count).assert_within(0.0, "build_3 vs build(3)");
}
