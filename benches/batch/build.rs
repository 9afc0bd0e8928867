//! Derives the 8-link pendulum on a cart (`kanegen_models::nlink::build`,
//! not a registered model) and writes its scalar module and its batched
//! module, as the generator emits them, into `OUT_DIR` for `src/lib.rs` to
//! `include!` (module-level doc and attributes dropped; no generated code
//! is edited by hand).

use std::path::PathBuf;

fn main() {
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR"));
    let model = kanegen_models::nlink::build(8, false).expect("derives");
    let (files, _, _) = kanegen::codegen::emit_model(&model).expect("emits");
    let layout = kanegen::files::Layout::workspace();
    for (path, file) in [
        (layout.module_rs(&model.name), "nlink_cart_8.rs"),
        (layout.batch_rs(&model.name), "nlink_cart_8_batch.rs"),
    ] {
        let text = &files
            .iter()
            .find(|f| f.path == path)
            .expect("the generator writes the module")
            .contents;
        let body: String = text
            .lines()
            .filter(|l| !l.starts_with("//!") && !l.starts_with("#!["))
            .map(|l| format!("{l}\n"))
            .collect();
        std::fs::write(out.join(file), body).expect("writes");
    }
}
