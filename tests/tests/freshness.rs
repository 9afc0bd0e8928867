//! Generated code is committed and must be fresh: regenerate every model in
//! memory and compare with the files on disk.

use kanegen::cli::generate_all;
use kanegen_models::{workspace_root, REGISTRY};

#[test]
fn committed_generated_code_is_fresh() {
    let (files, _) = generate_all(REGISTRY, REGISTRY, None).expect("every model generates");
    let stale = kanegen::codegen::check(&workspace_root(), &files);
    assert!(
        stale.is_empty(),
        "stale generated files (run `cargo run --release -- generate`): {stale:#?}"
    );
}

#[test]
fn generation_is_byte_identical_across_runs() {
    let (a, _) = generate_all(REGISTRY, REGISTRY, None).expect("every model generates");
    let (b, _) = generate_all(REGISTRY, REGISTRY, None).expect("every model generates");
    assert_eq!(a, b);
}
