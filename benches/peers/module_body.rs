//! The body of a generated module, for `include!` inside another module:
//! its module-level doc (`//!`) and inner attributes (`#![…]`) dropped,
//! nothing else edited. Shared by the build scripts of `kanegen-peers` and
//! (`#[path]`-included) `kanegen-batch-bench`.

/// `text` without its `//!` and `#![` lines, each kept line ending in `\n`.
pub fn module_body(text: &str) -> String {
    text.lines()
        .filter(|l| !l.starts_with("//!") && !l.starts_with("#!["))
        .map(|l| format!("{l}\n"))
        .collect()
}
