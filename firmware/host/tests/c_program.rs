//! The C ABI from C: a program compiled with gcc against the generated
//! header (`generated/include/kanegen.h`, with `-Wall -Wextra -Werror
//! -pedantic`, so a prototype that disagrees with a call is an error) and
//! linked with the static library `libkanegen_c_abi.a` calls every entry
//! point of every kernel in f64 and f32; its outputs must match the Rust
//! kernels'. The error paths (null pointer, non-positive pivot, nothing
//! written) are checked from C too, misaligned pointers from Rust.

use kanegen_firmware_host::{
    call_entry, cargo, nested_target_dir, repo_root, run_checked, vector_deviation,
};
use kanegen_kernels::c_abi::{self, Entry};
use kanegen_loops::setup;
use std::collections::HashMap;
use std::fmt::Write as _;
use std::process::Command;

fn c_f64(v: f64) -> String {
    format!("bits64(0x{:016x}ULL)", v.to_bits())
}

fn c_f32(v: f32) -> String {
    format!("bits32(0x{:08x}UL)", v.to_bits())
}

/// The C statements calling one entry point on the values of `setup` (an
/// argument another kernel produces, `setup::produced_by`, that kernel's
/// result, as the firmware and `call_entry` do), into `out`.
fn call(e: &Entry, precision: &str) -> String {
    let mut s = String::from("    {\n");
    invoke(e, precision, &mut s, "out");
    let _ = writeln!(
        s,
        "        print_{precision}(\"{}\", \"{}\", status, out, {});\n    }}",
        e.model, e.kernel, e.out_len
    );
    s
}

/// Declares `e`'s arguments and `out` (its output array) in `s` and calls
/// `e` into it, the status in `status`.
fn invoke(e: &Entry, precision: &str, s: &mut String, out: &str) {
    let (ty, lit): (&str, &dyn Fn(f64) -> String) = match precision {
        "f64" => ("double", &|v| c_f64(v)),
        _ => ("float", &|v| c_f32(v as f32)),
    };
    let mut args = Vec::new();
    for a in e.args {
        if a.scalar {
            args.push(lit(setup::value(e.model, a.name, 0, 1)));
        } else if a.len == 0 {
            args.push("NULL".into());
        } else if let Some(src) = source(e, a.name) {
            // the producing kernel in a block of its own, into `a.name`
            let _ = writeln!(s, "        {ty} {}[{}];", a.name, a.len);
            s.push_str("        {\n");
            invoke(src, precision, s, a.name);
            s.push_str("        (void)status;\n        }\n");
            args.push(a.name.to_string());
        } else {
            let _ = writeln!(s, "        {ty} {}[{}];", a.name, a.len);
            for i in 0..a.len {
                let _ = writeln!(
                    s,
                    "        {}[{i}] = {};",
                    a.name,
                    lit(setup::value(e.model, a.name, i, a.len))
                );
            }
            args.push(a.name.to_string());
        }
    }
    let symbol = if precision == "f64" {
        e.symbol_f64
    } else {
        e.symbol_f32
    };
    if out == "out" {
        let n = e.out_len.max(1);
        let _ = writeln!(s, "        {ty} out[{n}];");
    }
    args.push(if e.out_len == 0 {
        "NULL".into()
    } else {
        out.into()
    });
    let _ = writeln!(s, "        int32_t status = {symbol}({});", args.join(", "));
}

/// The entry of `e`'s model whose result argument `arg` of `e` is.
fn source(e: &Entry, arg: &str) -> Option<&'static Entry> {
    let kernel = setup::produced_by(e.kernel, arg)?;
    c_abi::MODELS
        .iter()
        .filter(|(m, _)| *m == e.model)
        .flat_map(|(_, entries)| entries.iter())
        .find(|s| s.kernel == kernel)
}

const PRELUDE: &str = r#"/* written by firmware/host/tests/c_program.rs */
#include <inttypes.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "kanegen.h"

static double bits64(uint64_t b) { double x; memcpy(&x, &b, sizeof x); return x; }
static float bits32(uint32_t b) { float x; memcpy(&x, &b, sizeof x); return x; }

static void print_f64(const char *model, const char *kernel, int32_t status, const double *out, size_t n) {
    size_t i;
    printf("%s %s f64 %d", model, kernel, (int)status);
    for (i = 0; i < n; i++) { uint64_t b; memcpy(&b, &out[i], sizeof b); printf(" %016" PRIx64, b); }
    printf("\n");
}

static void print_f32(const char *model, const char *kernel, int32_t status, const float *out, size_t n) {
    size_t i;
    printf("%s %s f32 %d", model, kernel, (int)status);
    for (i = 0; i < n; i++) { uint32_t b; memcpy(&b, &out[i], sizeof b); printf(" %08" PRIx32, b); }
    printf("\n");
}

/* the error paths, on the rigid body */
static void errors(void) {
    const double q[KANEGEN_RIGID_BODY_Q_LEN] = {0, 0, 0, 0.3, -0.2, 1.1};
    const double u[KANEGEN_RIGID_BODY_U_LEN] = {1.2, -0.7, 0.4, 0.5, -0.8, 0.3};
    double params[KANEGEN_RIGID_BODY_PARAMS_LEN] = {2.0, 1.5, 2.5, 4.0, 0, 0, 0, 9.81};
    const double inputs[KANEGEN_RIGID_BODY_INPUTS_LEN] = {0, 0, 0, 0, 0, 0};
    double out[KANEGEN_RIGID_BODY_U_LEN] = {7, 7, 7, 7, 7, 7};
    int32_t s;
    size_t i;
    int untouched = 1;
    s = kanegen_rigid_body_udot_f64(0.0, NULL, u, params, NULL, inputs, out);
    printf("check null %d\n", (int)s);
    s = kanegen_rigid_body_udot_f64(0.0, q, u, params, NULL, inputs, NULL);
    printf("check null-out %d\n", (int)s);
    params[KANEGEN_RIGID_BODY_PARAMS_M] = 0.0; /* M = diag(m, m, m, I): pivot 0 vanishes */
    s = kanegen_rigid_body_udot_f64(0.0, q, u, params, NULL, inputs, out);
    for (i = 0; i < KANEGEN_RIGID_BODY_U_LEN; i++) untouched &= out[i] == 7.0;
    printf("check pivot %d %d\n", (int)s, untouched);
}

int main(void) {
    errors();
"#;

fn native_libs() -> Vec<&'static str> {
    // what `rustc --print native-static-libs` lists for a std staticlib on Linux
    vec![
        "-lgcc_s",
        "-lutil",
        "-lrt",
        "-lpthread",
        "-lm",
        "-ldl",
        "-lc",
    ]
}

#[test]
fn c_program_calls_every_kernel_and_matches_rust() {
    cargo(&["build", "--release", "-p", "kanegen-c-abi"]);
    let lib = nested_target_dir().join("release/libkanegen_c_abi.a");
    assert!(lib.exists(), "{} built", lib.display());
    let dir = nested_target_dir().join("c-program");
    std::fs::create_dir_all(&dir).expect("a directory for the C program");
    let mut src = String::from(PRELUDE);
    for (_, entries) in c_abi::MODELS {
        for e in *entries {
            src.push_str(&call(e, "f64"));
            src.push_str(&call(e, "f32"));
        }
    }
    src.push_str("    return 0;\n}\n");
    let c = dir.join("main.c");
    std::fs::write(&c, &src).expect("the C program is written");
    let include = repo_root().join("generated/include");
    let exe = dir.join("main");
    run_checked(
        Command::new("gcc")
            .args([
                "-std=c99",
                "-Wall",
                "-Wextra",
                "-Werror",
                "-pedantic",
                "-O1",
            ])
            .arg("-I")
            .arg(&include)
            .arg(&c)
            .arg(&lib)
            .args(native_libs())
            .arg("-o")
            .arg(&exe),
        "gcc",
    );
    let run = run_checked(&mut Command::new(&exe), "the C program");
    let text = String::from_utf8(run.stdout).expect("text");

    // the error paths
    let check = |name: &str| -> Vec<i64> {
        text.lines()
            .find_map(|l| l.strip_prefix(&format!("check {name} ")))
            .unwrap_or_else(|| panic!("check {name} printed"))
            .split_whitespace()
            .map(|v| v.parse().expect("number"))
            .collect()
    };
    assert_eq!(check("null"), [i64::from(c_abi::KANEGEN_ERR_POINTER)]);
    assert_eq!(check("null-out"), [i64::from(c_abi::KANEGEN_ERR_POINTER)]);
    assert_eq!(
        check("pivot"),
        [i64::from(c_abi::KANEGEN_ERR_PIVOT), 1],
        "pivot 0, nothing written"
    );

    // every entry point against the Rust kernels
    let mut from_c: HashMap<(String, String, String), (i32, Vec<f64>)> = HashMap::new();
    for l in text.lines().filter(|l| !l.starts_with("check ")) {
        let w: Vec<&str> = l.split_whitespace().collect();
        let values = w[4..]
            .iter()
            .map(|h| match w[2] {
                "f64" => f64::from_bits(u64::from_str_radix(h, 16).expect("hex")),
                _ => f32::from_bits(u32::from_str_radix(h, 16).expect("hex")) as f64,
            })
            .collect();
        from_c.insert(
            (w[0].into(), w[1].into(), w[2].into()),
            (w[3].parse().expect("status"), values),
        );
    }
    let (mut calls, mut identical) = (0, 0);
    for (_, entries) in c_abi::MODELS {
        for e in *entries {
            for p in ["f64", "f32"] {
                let key = (e.model.to_string(), e.kernel.to_string(), p.to_string());
                let (status, values) = from_c
                    .get(&key)
                    .unwrap_or_else(|| panic!("{key:?} called from C"));
                let (rs, rv) = call_entry(e, p);
                assert_eq!((*status, values.len()), (rs, rv.len()), "{key:?}");
                if setup::has_values(e.model) {
                    assert_eq!(*status, 0, "{key:?} succeeds");
                }
                let dev = vector_deviation(values, &rv);
                assert!(dev <= 1e-12, "{key:?}: C and Rust differ by {dev:e}");
                calls += 1;
                identical += usize::from(
                    values
                        .iter()
                        .zip(&rv)
                        .all(|(a, b)| a.to_bits() == b.to_bits()),
                );
            }
        }
    }
    println!("{calls} entry points called from C, {identical} bit-identical to the Rust calls");

    // and the C entry points compute what the typed kernels compute: the
    // registry's f64 adapter (mass_matrix, forcing, qdot, udot) and its
    // f32 slice right-hand side (rhs) for every model that has them
    for m in kanegen_kernels::registry::MODELS {
        let Some(evaluate) = m.evaluate else { continue };
        let group = |g: &str, n: usize| -> Vec<f64> {
            (0..n).map(|i| setup::value(m.name, g, i, n)).collect()
        };
        let (q, u) = (group("q", m.n_q), group("u", m.n_u));
        let (params, specified, inputs) = (
            group("params", m.n_params),
            group("specified", m.n_specified),
            group("inputs", m.n_inputs),
        );
        let args = kanegen_kernels::registry::Arguments {
            t: setup::value(m.name, "t", 0, 1),
            q: &q,
            u: &u,
            params: &params,
            specified: &specified,
            inputs: &inputs,
        };
        let mut mm = vec![0.0; m.n_u * m.n_u];
        let (mut f, mut qd, mut ud) = (vec![0.0; m.n_u], vec![0.0; m.n_q], vec![0.0; m.n_u]);
        let mut out = kanegen_kernels::registry::Evaluation {
            mass_matrix: &mut mm,
            forcing: &mut f,
            qdot: &mut qd,
            udot: &mut ud,
        };
        if evaluate(&args, &mut out).is_err() {
            assert!(
                !setup::has_values(m.name),
                "{}: the typed kernels evaluate",
                m.name
            );
            continue;
        }
        for (kernel, typed) in [
            ("mass_matrix", &mm),
            ("forcing", &f),
            ("qdot", &qd),
            ("udot", &ud),
        ] {
            let key = (m.name.to_string(), kernel.to_string(), "f64".to_string());
            let (_, c) = &from_c[&key];
            assert_eq!(c.len(), typed.len(), "{key:?}");
            let dev = vector_deviation(c, typed);
            assert!(
                dev <= 1e-12,
                "{key:?}: C and the typed kernel differ by {dev:e}"
            );
        }
        if let (Some(rhs), Some((_, c))) = (
            m.rhs_f32,
            from_c.get(&(m.name.to_string(), "rhs".to_string(), "f32".to_string())),
        ) {
            let narrow = |v: &[f64]| -> Vec<f32> { v.iter().map(|&x| x as f32).collect() };
            let x: Vec<f32> = narrow(&q).into_iter().chain(narrow(&u)).collect();
            let mut xdot = vec![0.0f32; x.len()];
            rhs(
                args.t as f32,
                &x,
                &narrow(&params),
                &narrow(&specified),
                &narrow(&inputs),
                &mut xdot,
            )
            .expect("the typed f32 kernels evaluate");
            let typed: Vec<f64> = xdot.iter().map(|&v| v as f64).collect();
            let dev = vector_deviation(c, &typed);
            assert!(
                dev <= 1e-6,
                "{}: C rhs_f32 and the typed kernel differ by {dev:e}",
                m.name
            );
        }
    }

    // the header is valid C++ too (its extern "C" guards)
    if Command::new("g++").arg("--version").output().is_ok() {
        let cpp = dir.join("header.cpp");
        std::fs::write(
            &cpp,
            "#include \"kanegen.h\"\nint main() { return KANEGEN_OK; }\n",
        )
        .expect("written");
        run_checked(
            Command::new("g++")
                .args([
                    "-std=c++11",
                    "-Wall",
                    "-Wextra",
                    "-Werror",
                    "-pedantic",
                    "-fsyntax-only",
                ])
                .arg("-I")
                .arg(&include)
                .arg(&cpp),
            "g++ on the header as C++",
        );
    }
}

#[test]
fn misaligned_and_null_pointers_are_refused() {
    let q = [0.0f64; 8];
    let u = [1.0f64; 8];
    let p = [1.0f64; 8];
    let mut out = [7.0f64; 16];
    // a pointer one byte past an f64: misaligned
    let bad = (q.as_ptr() as *const u8).wrapping_add(1) as *const f64;
    // SAFETY: the entry point checks alignment before reading anything.
    let s = unsafe {
        kanegen_kernels::c_abi::rolling_disc::kanegen_rolling_disc_udot_f64(
            0.0,
            bad,
            u.as_ptr(),
            p.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            out.as_mut_ptr(),
        )
    };
    assert_eq!(s, c_abi::KANEGEN_ERR_POINTER);
    assert!(out.iter().all(|&v| v == 7.0), "nothing written");
    let bad_out = (out.as_mut_ptr() as *mut u8).wrapping_add(4) as *mut f64;
    // SAFETY: as above, for the output.
    let s = unsafe {
        kanegen_kernels::c_abi::rolling_disc::kanegen_rolling_disc_udot_f64(
            0.0,
            q.as_ptr(),
            u.as_ptr(),
            p.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            bad_out,
        )
    };
    assert_eq!(s, c_abi::KANEGEN_ERR_POINTER);
    assert!(out.iter().all(|&v| v == 7.0), "nothing written");
    // an adapter given the wrong number of arguments
    let e = &c_abi::MODELS[0].1[0];
    // SAFETY: the adapter refuses the call before reading anything.
    let s = unsafe { (e.f64)(&[], &[], out.as_mut_ptr()) };
    assert_eq!(s, c_abi::KANEGEN_ERR_LENGTH);
}
