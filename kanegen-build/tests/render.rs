//! The one file `kanegen_build` writes: its modules, no path from the crate
//! root left outside doc text, the same kernels as the crate form, and the
//! rerun and failure behaviour of `compile_to`.

use std::path::PathBuf;

const PENDULUM: &str = r#"
    name pendulum;
    title "Simple pendulum";
    inertial N, origin O;
    parameter m "kg", l "m", g "m/s^2";
    coordinates q "rad";
    speeds u "rad/s";
    frame A = rotate(N, z, q);
    point P = O - l * A.y;
    particle bob { mass: m, at: P }
    kinematics { dot(q) = u; }
    gravity [0, -g, 0] in N;
"#;

fn scratch(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kanegen-build-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Every identifier path of the file, outside doc attributes.
fn code_tokens(text: &str) -> Vec<String> {
    fn walk(ts: proc_macro2::TokenStream, out: &mut Vec<String>) {
        for t in ts {
            match t {
                proc_macro2::TokenTree::Group(g) => walk(g.stream(), out),
                proc_macro2::TokenTree::Literal(_) => {}
                other => out.push(other.to_string()),
            }
        }
    }
    let mut out = Vec::new();
    walk(text.parse().unwrap(), &mut out);
    out
}

#[test]
fn the_file_holds_inline_modules_without_crate_paths() {
    let model = kanegen_lang::load_str("pendulum.kane", PENDULUM).unwrap();
    let text = kanegen_build::render(&mut [model]).unwrap();
    let file: syn::File = syn::parse_str(&text).unwrap();
    let mods: Vec<String> = file
        .items
        .iter()
        .filter_map(|i| match i {
            syn::Item::Mod(m) if m.content.is_some() => Some(m.ident.to_string()),
            _ => None,
        })
        .collect();
    assert_eq!(mods, ["real", "registry", "pendulum"]);
    let tokens = code_tokens(&text);
    let crate_paths = tokens
        .windows(2)
        .filter(|w| w[0] == "crate" && w[1] == ":")
        .count();
    assert_eq!(
        crate_paths, 0,
        "a `crate::` path would break under include!"
    );
    assert!(tokens.windows(2).any(|w| w[0] == "super" && w[1] == ":"));
    // the same kernel functions as the self-contained crate's module
    let model = kanegen_lang::load_str("pendulum.kane", PENDULUM).unwrap();
    let set = kanegen::codegen::standalone_crate(&mut [model], "k").unwrap();
    let crate_rs = &set
        .files
        .iter()
        .find(|f| f.path == "src/pendulum.rs")
        .unwrap()
        .contents;
    let fns = |f: &syn::File| -> Vec<String> {
        f.items
            .iter()
            .filter_map(|i| match i {
                syn::Item::Fn(f) => Some(f.sig.ident.to_string()),
                _ => None,
            })
            .collect()
    };
    let in_crate = fns(&syn::parse_str(crate_rs).unwrap());
    let included = file
        .items
        .iter()
        .find_map(|i| match i {
            syn::Item::Mod(m) if m.ident == "pendulum" => m.content.as_ref(),
            _ => None,
        })
        .map(|(_, items)| {
            fns(&syn::File {
                shebang: None,
                attrs: vec![],
                items: items.clone(),
            })
        })
        .unwrap();
    assert!(in_crate.iter().any(|n| n == "rhs"), "{in_crate:?}");
    assert_eq!(included, in_crate);
}

#[test]
fn every_error_of_every_file_and_nothing_written() {
    let dir = scratch("errors");
    let a = dir.join("a.kane");
    let b = dir.join("b.kane");
    std::fs::write(&a, PENDULUM.replace("O - l * A.y", "O - len * A.y")).unwrap();
    std::fs::write(
        &b,
        "name b;\ntitle \"B\";\ninertial N, origin O;\npoint P = O + k * N.x;\n",
    )
    .unwrap();
    let err = kanegen_build::compile_to(&[&a, &b], &dir).unwrap_err();
    let text = err.to_string();
    assert!(text.contains("a.kane:9:"), "{text}");
    assert!(text.contains("unknown name `len`"), "{text}");
    assert!(text.contains("b.kane:4:15"), "{text}");
    // Debug is the rendered text (what a build script's `main` prints)
    assert_eq!(format!("{err:?}"), text);
    assert!(!dir.join(kanegen_build::OUTPUT).exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn compile_outside_a_build_script_is_a_typed_error() {
    // cargo sets OUT_DIR for build scripts only, not for integration tests
    if std::env::var_os("OUT_DIR").is_none() {
        let err = kanegen_build::compile(&["no/such.kane"]).unwrap_err();
        assert!(matches!(err, kanegen_build::Error::OutDir), "{err}");
    }
}
