//! The file door gives the macro's diagnostics: every compile-fail case of
//! `derive/tests/ui/` (the proc macro's trybuild cases) is run through
//! `kanegen_lang::load_str` as a `.kane` text, and each error's message,
//! line, column and underline length must be those rustc printed in the
//! case's `.stderr`. The macro body is cut out with everything around it
//! blanked (newlines kept), so lines and columns are the `.rs` file's.
//!
//! Also: a snapshot of one rendered file diagnostic, and the fingerprint of
//! a model read from text equal to the one the macro gives.

use proc_macro2::{Delimiter, TokenStream, TokenTree};
use std::path::{Path, PathBuf};

#[path = "../../derive/tests/cases/mod.rs"]
mod cases;

/// One error of a `.stderr`: message, line, column, caret count (if shown).
#[derive(Debug, PartialEq)]
struct Expected {
    message: String,
    line: usize,
    column: usize,
    carets: Option<usize>,
}

fn ui_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../derive/tests/ui")
}

/// The `.stderr`'s errors, in order.
fn expected(stderr: &str) -> Vec<Expected> {
    let lines: Vec<&str> = stderr.lines().collect();
    let mut out = Vec::new();
    for (i, l) in lines.iter().enumerate() {
        let Some(message) = l.strip_prefix("error: ") else {
            continue;
        };
        let Some(loc) = lines
            .get(i + 1)
            .and_then(|l| l.trim_start().strip_prefix("--> "))
        else {
            continue;
        };
        let mut parts = loc.rsplitn(3, ':');
        let column = parts.next().and_then(|c| c.parse().ok()).unwrap_or(0);
        let line = parts.next().and_then(|c| c.parse().ok()).unwrap_or(0);
        // error, -->, blank gutter, source line, underline
        let carets = lines.get(i + 5).and_then(|u| {
            let (_, marks) = u.split_once('|')?;
            let n = marks.trim().chars().take_while(|c| *c == '^').count();
            (n > 0 && marks.trim().chars().all(|c| c == '^')).then_some(n)
        });
        out.push(Expected {
            message: message.to_string(),
            line,
            column,
            carets,
        });
    }
    out
}

/// The case's file with everything but the `model!` body blanked.
fn body_in_place(rs: &str) -> Option<String> {
    let tokens: TokenStream = rs.parse().ok()?;
    let mut after_bang = false;
    for t in tokens {
        match &t {
            TokenTree::Punct(p) if p.as_char() == '!' => after_bang = true,
            TokenTree::Group(g) if after_bang && g.delimiter() == Delimiter::Brace => {
                let r = g.span().byte_range();
                let (lo, hi) = (r.start + 1, r.end.saturating_sub(1));
                let blanked: String = rs
                    .char_indices()
                    .map(|(i, c)| {
                        if (lo..hi).contains(&i) || c == '\n' {
                            c
                        } else {
                            ' '
                        }
                    })
                    .collect();
                return Some(blanked);
            }
            _ => after_bang = false,
        }
    }
    None
}

#[test]
fn every_ui_case_gives_the_same_diagnostics_through_the_file_door() {
    let cases = cases::compile_fail(&ui_dir());
    let mut compared = 0;
    for case in &cases {
        let rs = std::fs::read_to_string(case).expect("readable");
        let stderr = std::fs::read_to_string(case.with_extension("stderr")).expect("a .stderr");
        let want = expected(&stderr);
        assert!(
            !want.is_empty(),
            "{}: no error in its .stderr",
            case.display()
        );
        let text =
            body_in_place(&rs).unwrap_or_else(|| panic!("{}: no model! body", case.display()));
        let name = case.display().to_string();
        let got = kanegen_lang::load_str(&name, &text)
            .err()
            .unwrap_or_else(|| panic!("{name}: accepted through the file door"));
        let got: Vec<Expected> = got
            .iter()
            .map(|d| {
                let loc = d.location.clone().expect("a compile-fail case has a place");
                let span = text.get(loc.range.clone()).unwrap_or_default();
                Expected {
                    message: d.message.clone(),
                    line: loc.line,
                    column: loc.column,
                    carets: (!span.contains('\n')).then(|| span.chars().count().max(1)),
                }
            })
            .collect();
        // rustc shows no underline for multi-line spans: compare what it shows
        let got: Vec<Expected> = got
            .into_iter()
            .zip(&want)
            .map(|(g, w)| Expected {
                carets: w.carets.and(g.carets),
                ..g
            })
            .chain(std::iter::repeat_with(|| Expected {
                message: String::from("(missing)"),
                line: 0,
                column: 0,
                carets: None,
            }))
            .take(want.len().max(1))
            .collect();
        assert_eq!(got, want, "{name}");
        compared += want.len();
    }
    eprintln!("{} cases, {compared} diagnostics compared", cases.len());
}

#[test]
fn every_error_is_reported_not_only_the_first_and_the_counts_match() {
    let case = ui_dir().join("duplicate_name.rs");
    let rs = std::fs::read_to_string(&case).expect("readable");
    let text = body_in_place(&rs).expect("a body");
    let d = kanegen_lang::load_str("x.kane", &text)
        .err()
        .expect("a duplicate");
    assert_eq!(d.len(), 2, "{d}");
}

/// A rendered diagnostic, whole: `path:line:col`, the line, the underline.
#[test]
fn a_rendered_file_diagnostic() {
    let src = "name pendulum;\ntitle \"P\";\ninertial N, origin O;\nparameter m \"kg\", l \"m\";\n\
               coordinates q;\nspeeds u;\nframe A = rotate(N, z, q);\npoint P = O - lenght * A.y;\n\
               particle bob { mass: m, at: P }\nkinematics { dot(q) = u; }\n";
    let d = kanegen_lang::load_str("x.kane", src)
        .err()
        .expect("a misspelt name");
    let want = "\
error: unknown name `lenght`: declare it (`parameter lenght;`, `input lenght;`, `coordinates lenght;`, `specified lenght;`, …)
  --> x.kane:8:15
  |
8 | point P = O - lenght * A.y;
  |               ^^^^^^

";
    // (no "did you mean": the declared `l` is too far from `lenght`)
    assert_eq!(d.to_string(), want);
}

/// A lex error is a diagnostic with a place, not a panic.
#[test]
fn a_lex_error_is_a_diagnostic() {
    let d = kanegen_lang::load_str("x.kane", "name m;\ntitle \"unterminated;\n")
        .err()
        .expect("an unterminated string");
    let loc = d.iter().next().and_then(|d| d.location.clone());
    assert!(loc.is_some(), "{d}");
    assert!(d.to_string().contains("x.kane:"), "{d}");
}

/// A file's fingerprint is of its tokens: layout and comments do not
/// change it, a value does. (It is not the macro's: the compiler renders
/// tokens as text with its own spacing, and the macro's fingerprint stays
/// that of the compiler's text, as the committed manifests carry it.)
#[test]
fn a_file_fingerprint_is_of_its_tokens() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let rs = std::fs::read_to_string(root.join("models/src/rigid_body.rs")).expect("model");
    let text = body_in_place(&rs).expect("a body");
    let hash = |t: &str| {
        kanegen_lang::load_str("rigid_body.kane", t)
            .map(|m| m.declaration_hash)
            .unwrap_or_else(|e| panic!("{e}"))
    };
    let a = hash(&text);
    let relaid = format!("// a comment\n{}", text.replace(';', " ;\n\n"));
    assert_eq!(hash(&relaid), a);
    let changed = text.replacen("parameter", "parameter extra_unused_param,", 1);
    assert_ne!(hash(&changed), a);
}
