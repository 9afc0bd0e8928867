//! Compile-fail cases of `model!` (one per check, with the expected
//! diagnostics in `ui/*.stderr`) and one declaration, `ui/pass.rs`, that
//! expands, compiles and derives. Regenerate the `.stderr` files with
//! `TRYBUILD=overwrite cargo test -p kanegen-derive --test ui`.

mod cases;

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.pass("tests/ui/pass.rs");
    for case in cases::compile_fail(std::path::Path::new("tests/ui")) {
        t.compile_fail(case);
    }
}
