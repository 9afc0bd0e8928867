//! 1. Compiles the CasADi-generated C (`gen/casadi/*.c`, written by
//!    `derive.py`) with `cc` at `-O3`, when it exists (`cfg(casadi)`).
//! 2. Compiles Pinocchio's ABA benchmark (`cpp/pinocchio_aba.cpp`) with `cc`
//!    at `-O3` against the `pin` wheel of the peers' venv
//!    (`$KANEGEN_PEERS_VENV`, default `.venv`: headers and
//!    `libpinocchio_default` under `site-packages/cmeel.prefix`, Eigen from
//!    `cmeel-eigen`), when the venv has them (`cfg(pinocchio)`); an rpath
//!    to the wheel's `lib` lets the test and benchmark load the library.
//! 3. Derives with kanegen and emits into `OUT_DIR` the kernels the
//!    benchmark needs beyond the generated crate: the n-link pendulum on a
//!    cart for each n of [`NS`] (`kanegen_models::nlink::build`, the API
//!    build the `nlink` benchmark times; from n = 8 on, `udot` by the
//!    articulated-body recursion) and the MGA with runtime geometry
//!    (`src/mga_runtime_geometry.rs`, a declaration); the large members
//!    [`LARGE_NS`] (`udot` by the recursion too) and, for comparison,
//!    [`LOOPED_NS`] with the looped `udot` switched on and [`UNROLLED_NS`]
//!    with the unrolled LDLᵀ `udot` put back. No generated code is
//!    edited by hand: the emitted module is the generator's, with its
//!    module-level doc and attributes dropped so that it can be `include!`d.

#[path = "src/mga_runtime_geometry.rs"]
mod mga_runtime_geometry;

#[path = "module_body.rs"]
mod module_body;
use module_body::module_body;

use std::path::{Path, PathBuf};

/// n of the n-link family with kernels (also `KERNEL_NS` in derive.py).
const NS: [usize; 7] = [1, 2, 4, 8, 12, 16, 24];

/// The large members, at or above `kanegen::looped::LOOPED_FROM`: their
/// `udot` is the articulated-body recursion (`kanegen::mechanics::recursive`,
/// O(n) code; the looped solve, O(n²) code, for a model that is not a tree
/// of particles), so they compile in seconds. Emitted
/// here rather than committed: only this harness needs them (about 2 MB
/// of Rust for the three), and regenerating them costs ≈ 1 s.
const LARGE_NS: [usize; 3] = [32, 48, 64];

/// Members also emitted with the looped `udot` (`nlink_cart_<n>_looped`,
/// `kanegen::looped::use_looped_udot`): below its threshold, to time the
/// looped against the unrolled form at one size; at and above it, against
/// the articulated-body recursion the large members get
/// (`kanegen::mechanics::recursive`); and to test them equal
/// (`tests/looped.rs`).
const LOOPED_NS: [usize; 7] = [8, 12, 16, 24, 32, 48, 64];

/// Members also emitted with the unrolled LDLᵀ `udot`
/// (`nlink_cart_<n>_unrolled`, `kanegen::mechanics::use_unrolled_udot`): to
/// time it against the articulated-body recursion these members get
/// from `kanegen::mechanics::recursive::RECURSIVE_FROM` speeds on (the
/// measurement behind that threshold), and to test them equal
/// (`tests/looped.rs`).
const UNROLLED_NS: [usize; 4] = [8, 12, 16, 24];

fn emit(model: &kanegen::model::Model, out: &Path) {
    let (files, _, _) = kanegen::codegen::emit_model(model).expect("emits");
    let rs = &files
        .iter()
        .find(|f| f.path.ends_with(".rs"))
        .expect("a Rust module")
        .contents;
    let body = module_body(rs);
    let body = format!(
        "#[allow(non_snake_case, clippy::all)]\npub mod {} {{\n{body}}}\n",
        model.name
    );
    std::fs::write(out.join(format!("kanegen_{}.rs", model.name)), body).expect("writes");
}

/// The `cmeel.prefix` of the venv's site-packages, if Pinocchio's wheel and
/// Eigen's headers are installed there.
fn cmeel_prefix() -> Option<PathBuf> {
    let venv = std::env::var_os("KANEGEN_PEERS_VENV")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(".venv"));
    let lib = std::fs::read_dir(venv.join("lib")).ok()?;
    lib.filter_map(|e| e.ok())
        .map(|e| e.path().join("site-packages/cmeel.prefix"))
        .find(|p| {
            p.join("include/pinocchio/algorithm/aba.hpp").exists()
                && p.join("include/eigen3/Eigen/Dense").exists()
                && p.join("lib/libpinocchio_default.so").exists()
        })
}

fn pinocchio() {
    println!("cargo::rustc-check-cfg=cfg(pinocchio)");
    println!("cargo::rerun-if-changed=cpp/pinocchio_aba.cpp");
    println!("cargo::rerun-if-env-changed=KANEGEN_PEERS_VENV");
    // (the venv is not watched, it is large: after creating it, `touch
    // benches/peers/build.rs`)
    println!("cargo::rerun-if-changed=setup.sh");
    let Some(prefix) = cmeel_prefix() else {
        return;
    };
    let prefix = prefix.canonicalize().expect("the venv's cmeel.prefix");
    let mut build = cc::Build::new();
    build
        .cpp(true)
        .file("cpp/pinocchio_aba.cpp")
        .std("c++17")
        .opt_level(3)
        // no debug info: it triples the compile's time and memory (Pinocchio
        // is template-heavy)
        .debug(false)
        .warnings(false)
        .include(prefix.join("include"))
        .include(prefix.join("include/eigen3"))
        .define("NDEBUG", None);
    // the compile definitions of the wheel's pinocchio::pinocchio_default
    // CMake target
    for (k, v) in [
        ("BOOST_MPL_LIMIT_LIST_SIZE", Some("30")),
        ("BOOST_MPL_LIMIT_VECTOR_SIZE", Some("30")),
        ("BOOST_MPL_CFG_NO_PREPROCESSED_HEADERS", None),
        ("BOOST_FUSION_INVOKE_MAX_ARITY", Some("12")),
        ("PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION", None),
    ] {
        build.define(k, v);
    }
    build.compile("peers_pinocchio");
    let lib = prefix.join("lib");
    println!("cargo::rustc-link-search=native={}", lib.display());
    println!("cargo::rustc-link-lib=dylib=pinocchio_default");
    println!("cargo::rustc-link-arg=-Wl,-rpath,{}", lib.display());
    println!("cargo::rustc-cfg=pinocchio");
}

fn main() {
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR"));
    println!("cargo::rustc-check-cfg=cfg(casadi)");
    println!("cargo::rerun-if-changed=gen/casadi");
    println!("cargo::rerun-if-changed=src/mga_runtime_geometry.rs");

    let mut c_files: Vec<PathBuf> = std::fs::read_dir("gen/casadi")
        .map(|d| {
            d.filter_map(|e| e.ok())
                .map(|e| e.path())
                .filter(|p| p.extension().is_some_and(|x| x == "c"))
                .collect()
        })
        .unwrap_or_default();
    c_files.sort();
    if !c_files.is_empty() {
        for f in &c_files {
            println!("cargo::rerun-if-changed={}", f.display());
        }
        cc::Build::new()
            .files(&c_files)
            .opt_level(3)
            .warnings(false)
            .compile("peers_casadi");
        println!("cargo::rustc-cfg=casadi");
    }

    pinocchio();

    for n in NS {
        emit(
            &kanegen_models::nlink::build(n, false).expect("derives"),
            &out,
        );
    }
    for n in LARGE_NS {
        emit(
            &kanegen_models::nlink::build(n, false).expect("derives"),
            &out,
        );
    }
    for n in LOOPED_NS {
        let mut model = kanegen_models::nlink::build(n, false).expect("derives");
        kanegen::looped::use_looped_udot(&mut model).expect("has udot");
        model.name = format!("{}_looped", model.name);
        emit(&model, &out);
    }
    for n in UNROLLED_NS {
        let mut model = kanegen_models::nlink::build(n, false).expect("derives");
        kanegen::mechanics::use_unrolled_udot(&mut model).expect("has udot");
        model.name = format!("{}_unrolled", model.name);
        emit(&model, &out);
    }
    emit(&mga_runtime_geometry::build().expect("derives"), &out);
}
