//! Property tests of the symbolic engine: canonicalisation, `simplify`,
//! differentiation, lowering (CSE) and emission preserve values; the compiled
//! emitted Rust agrees with the interpreter in f64 and f32; generation is
//! deterministic.

use kanegen::emit::{emit_kernel, ArgSpec, KernelSpec, Shape};
use kanegen::lower::lower;
use kanegen::Context;
use kanegen_compare::close;
use kanegen_tests::random_expr::{
    ast, compiled_sample, sample_points, symbols, Ast, COMPILED_COUNT, VARS,
};
use proptest::prelude::*;

mod random_kernels {
    use kanegen_kernels::Real;
    include!(concat!(env!("OUT_DIR"), "/random_kernels.rs"));
}

fn point() -> impl Strategy<Value = [f64; VARS]> {
    proptest::array::uniform3(-1.5f64..1.5)
}

/// |got − want| within `rel` of the rounding magnitude m + |want| (the
/// kit's comparison: a NaN or an infinity on either side is a failure).
fn within(got: f64, want: f64, magnitude: f64, rel: f64) -> bool {
    close(got, want, rel, magnitude + want.abs())
}

fn interp(ctx: &Context, e: kanegen::Expr, x: &[f64; VARS]) -> f64 {
    let syms = (0..VARS)
        .map(|i| ctx.find_symbol(&format!("x{i}")))
        .collect::<Vec<_>>();
    ctx.eval(e, &|s| {
        syms.iter()
            .position(|&t| t == Some(s))
            .map(|i| x[i])
            .unwrap_or(f64::NAN)
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn canonical_form_preserves_value(a in ast(false), x in point()) {
        let (want, m) = a.eval(&x);
        let mut ctx = Context::new();
        let e = a.build(&mut ctx);
        let got = interp(&ctx, e, &x);
        prop_assert!(within(got, want, m, 1e-12), "{} = {got}, tree says {want} (m = {m})", ctx.display(e));
    }

    #[test]
    fn simplify_preserves_value(a in ast(false), x in point()) {
        let (want, m) = a.eval(&x);
        let mut ctx = Context::new();
        let e = a.build(&mut ctx);
        let s = ctx.simplify(e);
        let got = interp(&ctx, s, &x);
        prop_assert!(within(got, want, m, 1e-12), "simplify gave {got}, tree says {want}");
    }

    #[test]
    fn derivative_matches_central_differences(a in ast(true), x in point(), var in 0..VARS) {
        let mut ctx = Context::new();
        let syms = symbols(&mut ctx);
        let e = a.build(&mut ctx);
        let d = ctx.diff(e, syms[var]);
        let got = interp(&ctx, d, &x);
        // fourth-order central differences at steps h and h/2
        let f = |t: f64| { let mut y = x; y[var] += t; a.eval(&y).0 };
        let central = |h: f64| (8.0 * (f(h) - f(-h)) - (f(2.0 * h) - f(-2.0 * h))) / (12.0 * h);
        let (fd_h, fd) = (central(1e-3), central(5e-4));
        // rounding O(ε·m/h) scales with the magnitude; truncation O(h⁴·f⁽⁵⁾)
        // is estimated from the two steps (fast oscillations such as
        // sin(16x⁴) make it large), as Richardson's estimate |fd_h − fd_h/2|
        let (_, m) = a.eval(&x);
        let tol = 1e-6 * (1.0 + got.abs() + m) + (fd_h - fd).abs();
        prop_assert!((got - fd).abs() <= tol, "d/dx{var} {} = {got}, finite differences {fd}", ctx.display(e));
    }

    #[test]
    fn lowering_and_cse_preserve_value(a in ast(false), b in ast(false), x in point()) {
        let mut ctx = Context::new();
        let syms = symbols(&mut ctx);
        let ea = a.build(&mut ctx);
        let eb = b.build(&mut ctx);
        // shared structure on purpose: the outputs reuse each other
        let prod = ctx.mul(ea, eb);
        let sum = ctx.add(prod, ea);
        let outs = [ea, eb, prod, sum];
        let program = lower(&ctx, &syms, &outs, &[]).expect("all symbols are inputs");
        let got = program.eval(&x).expect("no guards");
        for (k, &o) in outs.iter().enumerate() {
            let want = interp(&ctx, o, &x);
            let (_, ma) = a.eval(&x);
            let (_, mb) = b.eval(&x);
            let m = (ma + 1.0) * (mb + 1.0);
            prop_assert!(within(got[k], want, m, 1e-12), "output {k}: program {} vs interpreter {want}", got[k]);
        }
    }

    #[test]
    fn generation_is_deterministic(a in ast(false)) {
        let emit = |a: &Ast| {
            let mut ctx = Context::new();
            let syms = symbols(&mut ctx);
            let e = a.build(&mut ctx);
            let d = ctx.diff(e, syms[0]);
            let spec = KernelSpec {
                name: "k".into(), doc: String::new(),
                args: vec![ArgSpec { name: "x".into(), symbols: syms, scalar: false }],
                shape: Shape::Vector(2), outputs: vec![e, d], guards: vec![], form: Default::default(),
            };
            let k = emit_kernel(&ctx, &spec).expect("emits");
            kanegen::emit::format_file("h", proc_macro2::TokenStream::new(), vec![k.item])
        };
        prop_assert_eq!(emit(&a), emit(&a));
    }

    #[test]
    fn polynomial_view_round_trips(a in ast(true), x in point()) {
        // a polynomial in x0 with the tree as coefficient: p = a·x0² + 3·x0·a + a
        let mut ctx = Context::new();
        let x0 = ctx.var("x1");
        let e = a.build(&mut ctx);
        let x0sq = ctx.powi(x0, 2);
        let t1 = ctx.mul(e, x0sq);
        let three = ctx.int(3);
        let t2 = ctx.mul_all([three, x0, e]);
        let p_expr = ctx.add_all([t1, t2, e]);
        let (va, m) = a.eval(&x);
        let want = va * x[1] * x[1] + 3.0 * x[1] * va + va;
        if a.eval(&x).0.is_finite() && !format!("{a:?}").contains("Var(1)") {
            let p = ctx.to_poly(p_expr, &[x0]).expect("polynomial in x1");
            prop_assert!(p.degree() <= 2);
            let back = ctx.poly_to_expr(&p);
            let got = interp(&ctx, back, &x);
            prop_assert!(within(got, want, m * 10.0, 1e-12));
        }
    }
}

/// ∫₀^{2π} of a polynomial in cos ψ, sin ψ against trapezoidal quadrature
/// (spectrally accurate for trigonometric polynomials).
#[test]
fn period_integrals_match_quadrature() {
    let mut ctx = Context::new();
    let psi = ctx.var("psi");
    let a = ctx.var("a");
    let c = ctx.cos(psi);
    let s = ctx.sin(psi);
    let cases = [
        (0u32, 0u32),
        (2, 0),
        (0, 2),
        (2, 2),
        (4, 2),
        (3, 1),
        (1, 0),
        (6, 4),
        (0, 8),
    ];
    for (m, n) in cases {
        let cm = ctx.powi(c, m as i64);
        let sn = ctx.powi(s, n as i64);
        let e = ctx.mul_all([a, cm, sn]);
        let p = ctx.to_poly(e, &[c, s]).expect("polynomial");
        let r = ctx.integrate_period(&p, 0, 1);
        let v = ctx.poly_to_expr(&r);
        let sa = ctx.symbol("a");
        let got = ctx.eval(v, &|sym| if sym == sa { 1.7 } else { f64::NAN });
        let steps = 64;
        let quad: f64 = (0..steps)
            .map(|k| {
                let t = 2.0 * std::f64::consts::PI * k as f64 / steps as f64;
                1.7 * t.cos().powi(m as i32) * t.sin().powi(n as i32)
            })
            .sum::<f64>()
            * 2.0
            * std::f64::consts::PI
            / steps as f64;
        assert!(
            (got - quad).abs() < 1e-12,
            "cos^{m} sin^{n}: {got} vs {quad}"
        );
    }
}

/// Truncation by total order in small quantities keeps exactly the low-order
/// monomials.
#[test]
fn truncation_by_order() {
    let mut ctx = Context::new();
    let a1 = ctx.var("a1");
    let b1 = ctx.var("b1");
    let k = ctx.var("k");
    let one = ctx.one();
    let s = ctx.add_all([one, a1, b1]);
    let cube = ctx.powi(s, 3);
    let e = ctx.mul(k, cube);
    let p = ctx.to_poly(e, &[a1, b1]).expect("polynomial");
    assert_eq!(p.terms.len(), 10);
    let t = p.truncate(&[1, 1], 1);
    assert_eq!(t.terms.len(), 3);
    let lin = ctx.poly_to_expr(&t);
    // k + 3·k·a1 + 3·k·b1 (coefficients times monomials)
    let three = ctx.int(3);
    let ta = ctx.mul_all([three, k, a1]);
    let tb = ctx.mul_all([three, k, b1]);
    assert_eq!(lin, ctx.add_all([k, ta, tb]));
}

/// The emitted Rust, compiled by the build script, agrees with the
/// interpreter: f64 to 1e-12 relative (to the rounding magnitude), f32 to
/// 1e-5 relative where the expression is well conditioned.
#[test]
fn compiled_kernels_agree_with_interpreter() {
    let sample = compiled_sample(COMPILED_COUNT);
    assert_eq!(sample.len(), COMPILED_COUNT);
    let points = sample_points(20);
    let (mut f32_checked, mut f32_skipped) = (0, 0);
    for (i, a) in sample.iter().enumerate() {
        let mut ctx = Context::new();
        let e = a.build(&mut ctx);
        for x in &points {
            let want = interp(&ctx, e, x);
            let (_, m) = a.eval(x);
            let got = random_kernels::call_f64(i, x);
            assert!(
                within(got, want, m, 1e-12),
                "expr {i} at {x:?}: kernel {got}, interpreter {want}"
            );
            let xf = [x[0] as f32, x[1] as f32, x[2] as f32];
            let got32 = random_kernels::call_f32(i, &xf) as f64;
            let xr = [xf[0] as f64, xf[1] as f64, xf[2] as f64];
            let want_r = interp(&ctx, e, &xr);
            let (_, mr) = a.eval(&xr);
            // rounding bound ε₃₂·m ≤ 6e-6·|value|: well conditioned
            if mr <= 100.0 * want_r.abs() && want_r.abs() < 1e30 {
                f32_checked += 1;
                assert!(
                    (got32 - want_r).abs() <= 1e-5 * want_r.abs(),
                    "expr {i} f32 at {x:?}: {got32} vs {want_r}"
                );
            } else {
                f32_skipped += 1;
            }
        }
    }
    // the condition filter must leave most cases checked
    assert!(
        f32_checked > 3 * f32_skipped,
        "f32 checked {f32_checked}, skipped {f32_skipped}"
    );
}
