//! Emits a deterministic sample of random expressions as Rust kernels (with
//! the same emitter as the committed kernels), so that a test can check the
//! compiled code against the interpreter.

#[path = "src/random_expr.rs"]
#[allow(dead_code)]
mod random_expr;

use kanegen::emit::{emit_kernel, ArgSpec, KernelSpec, Shape};
use kanegen::Context;
use quote::quote;

fn main() {
    println!("cargo:rerun-if-changed=src/random_expr.rs");
    println!("cargo:rerun-if-changed=build.rs");
    let mut items = Vec::new();
    for (i, ast) in random_expr::compiled_sample(random_expr::COMPILED_COUNT)
        .iter()
        .enumerate()
    {
        let mut ctx = Context::new();
        let syms = random_expr::symbols(&mut ctx);
        let e = ast.build(&mut ctx);
        let spec = KernelSpec {
            name: format!("expr_{i}"),
            doc: format!("random expression {i}"),
            args: vec![ArgSpec {
                name: "x".into(),
                symbols: syms,
                scalar: false,
            }],
            shape: Shape::Scalar,
            outputs: vec![e],
            guards: vec![],
            form: Default::default(),
        };
        let k = emit_kernel(&ctx, &spec).expect("random expressions only use x0..x2");
        items.push(k.item);
    }
    let count = items.len();
    let arms64 = (0..count).map(|i| {
        let f = quote::format_ident!("expr_{}", i);
        quote!(#i => #f::<f64>(x),)
    });
    let arms32 = (0..count).map(|i| {
        let f = quote::format_ident!("expr_{}", i);
        quote!(#i => #f::<f32>(x),)
    });
    let dispatch = quote! {
        /// Calls expression `i` in f64.
        pub fn call_f64(i: usize, x: &[f64; 3]) -> f64 { match i { #(#arms64)* _ => f64::NAN } }
        /// Calls expression `i` in f32.
        pub fn call_f32(i: usize, x: &[f32; 3]) -> f32 { match i { #(#arms32)* _ => f32::NAN } }
    };
    let file = kanegen::emit::format_file(
        "random kernels for tests (build script output)",
        dispatch,
        items,
    );
    let out = std::path::PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"))
        .join("random_kernels.rs");
    std::fs::write(out, file).expect("OUT_DIR is writable");
}
