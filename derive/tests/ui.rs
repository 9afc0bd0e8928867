//! Compile-fail cases of `model!` (one per check, with the expected
//! diagnostics in `ui/*.stderr`) and one declaration, `ui/pass.rs`, that
//! expands, compiles and derives. Regenerate the `.stderr` files with
//! `TRYBUILD=overwrite cargo test -p kanegen-derive --test ui`.

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.pass("tests/ui/pass.rs");
    let mut cases: Vec<_> = std::fs::read_dir("tests/ui")
        .expect("tests/ui exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "rs") && !p.ends_with("pass.rs"))
        .collect();
    cases.sort();
    assert!(cases.len() >= 50, "{} compile-fail cases", cases.len());
    for case in cases {
        t.compile_fail(case);
    }
}
