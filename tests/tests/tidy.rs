//! Tidy: the repository's own hygiene rules, checked over the source tree
//! (after rust-analyzer's `tidy.rs`).
//!
//! - no merge-conflict markers in any tracked text file;
//! - ARCHITECTURE.md's codemap names every hand-written source file, and every
//!   path it names exists;
//! - no function longer than [`MAX_FN_LINES`] lines outside generated code
//!   (the justified exceptions are listed in [`LONG_FN_EXCEPTIONS`]);
//! - no `Result<_, String>` in library crates (typed errors instead);
//! - no import circle among the generator's top-level modules;
//! - the engine knows nothing of rotors: no generator module imports the
//!   rotor layer but the orchestration above it ([`ROTOR_USERS`]).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use syn::spanned::Spanned;
use syn::visit::Visit;

/// The longest function the codebase allows outside generated code.
const MAX_FN_LINES: usize = 200;

/// Functions allowed over [`MAX_FN_LINES`], each with the reason.
const LONG_FN_EXCEPTIONS: &[(&str, &str, &str)] = &[
    // (file, function, why)
    (
        "models/src/helicopter.rs",
        "build",
        "the nine-DOF helicopter as engine calls; issue 13 replaces it with a declaration",
    ),
    (
        "tests/src/reference/helicopter.rs",
        "evaluate",
        "Chen's Table 1 transcribed row by row, kept in the paper's order to be read beside it",
    ),
    (
        "firmware/host/tests/c_program.rs",
        "c_program_calls_every_kernel_and_matches_rust",
        "one C program's source written out in full, so the test reads like the program",
    ),
];

/// Directories whose files are generator output or fetched peers' output,
/// never written by hand (relative to the repository root); `tests/fixtures/`
/// holds frozen copies of earlier generator output (`rotor_tpp_frozen.rs`).
const GENERATED: &[&str] = &["generated/", "benches/peers/gen/", "tests/fixtures/"];

/// Directories that hold no project source.
const SKIP: &[&str] = &["target/", ".git/", "firmware/target/"];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ has a parent")
        .to_path_buf()
}

/// Every file under the repository root (relative paths, `/`-separated),
/// without build output, virtual environments and caches.
fn files() -> Vec<String> {
    fn walk(dir: &Path, root: &Path, out: &mut Vec<String>) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for entry in entries.flatten() {
            let path = entry.path();
            let rel = path
                .strip_prefix(root)
                .expect("below the root")
                .to_string_lossy()
                .replace('\\', "/");
            let name = entry.file_name().to_string_lossy().to_string();
            if path.is_dir() {
                let rel_dir = format!("{rel}/");
                if SKIP.iter().any(|s| rel_dir.starts_with(s))
                    || name == "target"
                    || name.starts_with('.')
                    || name == "__pycache__"
                    || name == "node_modules"
                {
                    continue;
                }
                walk(&path, root, out);
            } else {
                out.push(rel);
            }
        }
    }
    let root = root();
    let mut out = Vec::new();
    walk(&root, &root, &mut out);
    out.sort();
    out
}

fn is_generated(rel: &str) -> bool {
    GENERATED.iter().any(|g| rel.starts_with(g))
}

fn read(rel: &str) -> String {
    std::fs::read_to_string(root().join(rel)).unwrap_or_default()
}

fn rust_sources() -> Vec<String> {
    files()
        .into_iter()
        .filter(|f| f.ends_with(".rs") && !is_generated(f))
        .collect()
}

#[test]
fn no_merge_conflict_markers() {
    let mut bad = Vec::new();
    for f in files() {
        let text = read(&f);
        for (i, line) in text.lines().enumerate() {
            if line.starts_with("<<<<<<< ")
                || line.starts_with(">>>>>>> ")
                || line == "======="
                || line.starts_with("||||||| ")
            {
                bad.push(format!("{f}:{}: {line}", i + 1));
            }
        }
    }
    assert!(
        bad.is_empty(),
        "merge-conflict markers:\n{}",
        bad.join("\n")
    );
}

/// Lengths of every function, method and closure-free item fn in a file:
/// `(name, first line, line count)`.
fn function_lengths(source: &str) -> Vec<(String, usize, usize)> {
    struct Lengths(Vec<(String, usize, usize)>);
    impl<'ast> Visit<'ast> for Lengths {
        fn visit_item_fn(&mut self, f: &'ast syn::ItemFn) {
            let span = f.span();
            let (a, b) = (span.start().line, span.end().line);
            self.0.push((f.sig.ident.to_string(), a, b + 1 - a));
            syn::visit::visit_item_fn(self, f);
        }
        fn visit_impl_item_fn(&mut self, f: &'ast syn::ImplItemFn) {
            let span = f.span();
            let (a, b) = (span.start().line, span.end().line);
            self.0.push((f.sig.ident.to_string(), a, b + 1 - a));
            syn::visit::visit_impl_item_fn(self, f);
        }
        fn visit_trait_item_fn(&mut self, f: &'ast syn::TraitItemFn) {
            let span = f.span();
            let (a, b) = (span.start().line, span.end().line);
            self.0.push((f.sig.ident.to_string(), a, b + 1 - a));
            syn::visit::visit_trait_item_fn(self, f);
        }
    }
    let Ok(file) = syn::parse_file(source) else {
        return Vec::new();
    };
    let mut v = Lengths(Vec::new());
    v.visit_file(&file);
    v.0
}

#[test]
fn function_length_is_checked() {
    // the checker itself: a 3-line function is measured as 3 lines
    let src = "fn a() {\n    let x = 1;\n}\n";
    assert_eq!(function_lengths(src), vec![("a".to_string(), 1, 3)]);
}

#[test]
fn no_function_over_the_limit() {
    let mut bad = Vec::new();
    let mut unparsed = Vec::new();
    for f in rust_sources() {
        let text = read(&f);
        if syn::parse_file(&text).is_err() {
            // trybuild cases are deliberately malformed
            if !f.contains("/tests/ui/") {
                unparsed.push(f.clone());
            }
            continue;
        }
        for (name, line, len) in function_lengths(&text) {
            let excused = LONG_FN_EXCEPTIONS
                .iter()
                .any(|(file, func, _)| *file == f && *func == name);
            if len > MAX_FN_LINES && !excused {
                bad.push(format!("{f}:{line}: fn {name} is {len} lines"));
            }
        }
    }
    assert!(
        unparsed.is_empty(),
        "sources syn cannot parse: {unparsed:?}"
    );
    assert!(
        bad.is_empty(),
        "functions over {MAX_FN_LINES} lines (split them, or list a justified exception):\n{}",
        bad.join("\n")
    );
}

/// The library crates: everything but binaries, tests, benches and build
/// scripts.
fn library_sources() -> Vec<String> {
    rust_sources()
        .into_iter()
        .filter(|f| {
            let in_src = f.contains("/src/") || f.starts_with("src/");
            in_src
                && !f.ends_with("/main.rs")
                && !f.contains("/src/bin/")
                && !f.starts_with("tests/")
                && !f.starts_with("benches/")
                && !f.contains("/tests/")
                && !f.ends_with("/tests.rs")
        })
        .collect()
}

/// Library files that still return `Result<_, String>`, to be converted to
/// typed errors (issue 15); the list may only shrink: a file not on it that
/// gains one fails, and a file on it that no longer has one fails too (so the
/// list is kept exact).
const STRING_ERROR_DEBT: &[&str] = &[];

#[test]
fn no_string_errors_in_libraries() {
    let pattern = regex_free_result_string;
    let mut bad = Vec::new();
    let mut paid = Vec::new();
    for f in library_sources() {
        let has = read(&f).lines().any(pattern);
        let listed = STRING_ERROR_DEBT.contains(&f.as_str());
        if listed {
            if !has {
                paid.push(f.clone());
            }
            continue;
        }
        for (i, line) in read(&f).lines().enumerate() {
            if pattern(line) {
                bad.push(format!("{f}:{}: {}", i + 1, line.trim()));
            }
        }
    }
    assert!(
        bad.is_empty(),
        "`Result<_, String>` in library code (use a thiserror enum):\n{}",
        bad.join("\n")
    );
    assert!(
        paid.is_empty(),
        "no longer return `Result<_, String>`: remove from STRING_ERROR_DEBT: {paid:?}"
    );
}

/// Whether a line names a `Result` whose error type is `String`.
fn regex_free_result_string(line: &str) -> bool {
    let code = line.split("//").next().unwrap_or("");
    let mut rest = code;
    while let Some(i) = rest.find("Result<") {
        let after = &rest[i + "Result<".len()..];
        // find the matching '>' at depth 0 and the last top-level comma
        let mut depth = 0i32;
        let mut last_comma = None;
        let mut end = None;
        for (j, c) in after.char_indices() {
            match c {
                '<' | '(' | '[' => depth += 1,
                '>' | ')' | ']' if depth > 0 => depth -= 1,
                '>' => {
                    end = Some(j);
                    break;
                }
                ',' if depth == 0 => last_comma = Some(j),
                _ => {}
            }
        }
        if let (Some(c), Some(e)) = (last_comma, end) {
            if after[c + 1..e].trim() == "String" {
                return true;
            }
        }
        rest = after;
    }
    false
}

#[test]
fn string_error_pattern_is_recognised() {
    assert!(regex_free_result_string("fn f() -> Result<f64, String> {"));
    assert!(regex_free_result_string(
        "fn f() -> Result<Vec<(u8, u8)>, String>"
    ));
    assert!(!regex_free_result_string("fn f() -> Result<String, Error>"));
    assert!(!regex_free_result_string("// Result<f64, String>"));
}

/// The generator's top-level modules (`generator/src/<m>.rs` or
/// `<m>/mod.rs`) and, for each, the other top-level modules it imports
/// (`crate::<m>` anywhere in its files).
fn generator_module_graph() -> BTreeMap<String, BTreeSet<String>> {
    let src = "generator/src/";
    let mut modules: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for f in rust_sources() {
        let Some(rel) = f.strip_prefix(src) else {
            continue;
        };
        let top = rel
            .split('/')
            .next()
            .unwrap_or(rel)
            .trim_end_matches(".rs")
            .to_string();
        if top == "lib" || top == "main" {
            continue;
        }
        modules.entry(top).or_default().push(f);
    }
    let names: BTreeSet<String> = modules.keys().cloned().collect();
    let mut graph = BTreeMap::new();
    for (m, files) in &modules {
        let mut deps = BTreeSet::new();
        for f in files {
            // code only: a doc link to a sibling is not an import
            let text: String = read(f)
                .lines()
                .filter(|l| !l.trim_start().starts_with("//"))
                .collect::<Vec<_>>()
                .join("\n");
            for (i, _) in text.match_indices("crate::") {
                let after = &text[i + "crate::".len()..];
                let name: String = after
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                if names.contains(&name) && &name != m {
                    deps.insert(name);
                }
                // `use crate::{a, b::c}`
                if let Some(group) = after.strip_prefix('{') {
                    let inner: String = group.chars().take_while(|c| *c != '}').collect();
                    for part in inner.split(',') {
                        let name = part.trim().split("::").next().unwrap_or("").trim();
                        if names.contains(name) && name != m {
                            deps.insert(name.to_string());
                        }
                    }
                }
            }
        }
        graph.insert(m.clone(), deps);
    }
    graph
}

/// A cycle in a directed graph, if there is one.
fn find_cycle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        New,
        Open,
        Done,
    }
    fn visit(
        n: &str,
        graph: &BTreeMap<String, BTreeSet<String>>,
        marks: &mut BTreeMap<String, Mark>,
        stack: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        marks.insert(n.to_string(), Mark::Open);
        stack.push(n.to_string());
        for d in graph.get(n).into_iter().flatten() {
            match marks.get(d.as_str()).copied().unwrap_or(Mark::New) {
                Mark::Open => {
                    let start = stack.iter().position(|s| s == d).unwrap_or(0);
                    let mut cycle = stack[start..].to_vec();
                    cycle.push(d.clone());
                    return Some(cycle);
                }
                Mark::New => {
                    if let Some(c) = visit(d, graph, marks, stack) {
                        return Some(c);
                    }
                }
                Mark::Done => {}
            }
        }
        stack.pop();
        marks.insert(n.to_string(), Mark::Done);
        None
    }
    let mut marks: BTreeMap<String, Mark> = BTreeMap::new();
    for n in graph.keys() {
        if marks.get(n.as_str()).copied().unwrap_or(Mark::New) == Mark::New {
            let mut stack = Vec::new();
            if let Some(c) = visit(n, graph, &mut marks, &mut stack) {
                return Some(c);
            }
        }
    }
    None
}

#[test]
fn cycle_finder_finds_cycles() {
    let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    g.insert("a".into(), ["b".to_string()].into());
    g.insert("b".into(), ["c".to_string()].into());
    g.insert("c".into(), BTreeSet::new());
    assert_eq!(find_cycle(&g), None);
    g.insert("c".into(), ["a".to_string()].into());
    assert!(find_cycle(&g).is_some());
}

#[test]
fn no_import_circles_in_the_generator() {
    let graph = generator_module_graph();
    assert!(graph.len() > 5, "the generator's modules were found");
    if let Some(cycle) = find_cycle(&graph) {
        panic!(
            "import circle among the generator's modules: {}",
            cycle.join(" → ")
        );
    }
}

/// The generator's modules above the rotor layer, the only ones that may
/// import it: the orchestration, which writes the rotor's document.
const ROTOR_USERS: &[&str] = &["codegen"];

/// The rotor layer (`generator/src/rotor.rs` and `rotor/`) sits on the
/// engine: it imports the engine's modules, and no engine module imports
/// it (ARCHITECTURE.md's "the engine knows nothing of rotors").
#[test]
fn the_engine_knows_nothing_of_rotors() {
    let graph = generator_module_graph();
    let rotor = graph.get("rotor").expect("the rotor layer is a module");
    for engine in ["expr", "series", "mechanics", "model"] {
        assert!(
            rotor.contains(engine),
            "the scanner sees the rotor layer import `{engine}`: {rotor:?}"
        );
    }
    let users: Vec<&String> = graph
        .iter()
        .filter(|(_, deps)| deps.contains("rotor"))
        .map(|(m, _)| m)
        .collect();
    assert!(
        users.iter().any(|m| m.as_str() == "codegen"),
        "the scanner sees codegen write the rotor's document: {users:?}"
    );
    let engine: Vec<&&String> = users
        .iter()
        .filter(|m| !ROTOR_USERS.contains(&m.as_str()))
        .collect();
    assert!(
        engine.is_empty(),
        "engine modules importing the rotor layer: {engine:?}"
    );
}

/// The codemap: the part of ARCHITECTURE.md under `## Codemap` up to the next
/// `## ` heading, cut into sections by `### ` headings whose first backticked
/// word is a directory (`generator/`).
fn codemap_sections() -> Vec<(String, String)> {
    let text = read("ARCHITECTURE.md");
    let start = text
        .find("## Codemap")
        .expect("ARCHITECTURE.md has a codemap");
    let body = &text[start + "## Codemap".len()..];
    let end = body.find("\n## ").unwrap_or(body.len());
    let body = &body[..end];
    let mut sections = Vec::new();
    for chunk in body.split("\n### ").skip(1) {
        let heading = chunk.lines().next().unwrap_or("");
        for dir in backticked(heading).into_iter().filter(|w| w.ends_with('/')) {
            sections.push((dir.trim_end_matches('/').to_string(), chunk.to_string()));
        }
    }
    sections
}

/// The backticked spans of a text.
fn backticked(text: &str) -> Vec<String> {
    text.split('`')
        .enumerate()
        .filter(|(i, _)| i % 2 == 1)
        .map(|(_, s)| s.to_string())
        .collect()
}

/// Expands `a/{b,c}.rs` into `a/b.rs`, `a/c.rs` (one brace group).
fn expand_braces(s: &str) -> Vec<String> {
    if let (Some(a), Some(b)) = (s.find('{'), s.find('}')) {
        if a < b {
            return s[a + 1..b]
                .split(',')
                .map(|part| format!("{}{}{}", &s[..a], part.trim(), &s[b + 1..]))
                .collect();
        }
    }
    vec![s.to_string()]
}

/// Whether a backticked word is meant as a path in the tree.
fn looks_like_path(s: &str) -> bool {
    !s.contains(' ')
        && !s.contains('<')
        && !s.contains('*')
        && !s.contains("::")
        && !s.starts_with("--")
        && (s.ends_with(".rs")
            || s.ends_with(".toml")
            || s.ends_with(".py")
            || s.ends_with(".sh")
            || (s.ends_with('/') && s.len() > 1))
}

#[test]
fn codemap_paths_exist() {
    let root = root();
    let mut missing = Vec::new();
    let sections = codemap_sections();
    for (dir, text) in &sections {
        // a heading may name several directories (`lang/` and `derive/`)
        let dirs: Vec<&String> = sections
            .iter()
            .filter(|(_, t)| t == text)
            .map(|(d, _)| d)
            .collect();
        if dirs.first() != Some(&dir) {
            continue;
        }
        for word in backticked(text) {
            for p in expand_braces(&word) {
                if !looks_like_path(&p) {
                    continue;
                }
                let p = p.trim_end_matches('/');
                let mut candidates = vec![root.join(p)];
                for d in &dirs {
                    candidates.push(root.join(d).join(p));
                    candidates.push(root.join(d).join("src").join(p));
                    candidates.push(root.join(d).join("tests").join(p));
                }
                candidates.extend([
                    // what the generator writes, named in its codemap
                    root.join("generated").join(p),
                    root.join("generated/src").join(p),
                ]);
                // a workspace of its own: its member crates (`firmware/app`)
                if let Ok(entries) = std::fs::read_dir(root.join(dir)) {
                    for e in entries.flatten().filter(|e| e.path().is_dir()) {
                        candidates.push(e.path().join(p));
                    }
                }
                // a bare file name may sit in a subdirectory the text names
                // just before it (`mechanics/` then `kane.rs`)
                let found = candidates.iter().any(|c| c.exists())
                    || (!p.contains('/')
                        && files().iter().any(|f| {
                            dirs.iter().any(|d| f.starts_with(&format!("{d}/")))
                                && f.ends_with(&format!("/{p}"))
                        }));
                if !found {
                    missing.push(format!("{dir}: `{p}`"));
                }
            }
        }
    }
    assert!(
        missing.is_empty(),
        "paths named in ARCHITECTURE.md's codemap that do not exist:\n{}",
        missing.join("\n")
    );
}

#[test]
fn codemap_names_every_source_file() {
    let sections = codemap_sections();
    let mut unnamed = Vec::new();
    for f in rust_sources() {
        if f.contains("/tests/ui/") {
            continue;
        }
        // the section of the deepest directory containing the file
        let Some((dir, text)) = sections
            .iter()
            .filter(|(d, _)| !d.is_empty() && f.starts_with(&format!("{d}/")))
            .max_by_key(|(d, _)| d.len())
        else {
            unnamed.push(format!("{f} (no codemap section for its directory)"));
            continue;
        };
        let rel_full = &f[dir.len() + 1..];
        let name = rel_full.rsplit('/').next().unwrap_or(rel_full);
        let words: Vec<String> = backticked(text)
            .iter()
            .flat_map(|w| expand_braces(w))
            .collect();
        // in a workspace of its own (`firmware/`), also relative to the
        // member crate (`app/src/main.rs` as `src/main.rs`)
        let member_rel = rel_full.split_once('/').map(|(_, r)| r);
        let named_as = |rel: &str| {
            let in_src = rel.strip_prefix("src/").unwrap_or(rel);
            words.iter().any(|w| {
            let w = w.trim_end_matches('/');
            w == rel
                || w == in_src
                || w == name && name != "mod.rs" && name != "lib.rs"
                // a directory named as a whole (`src/reference/`), not just a
                // crate's own `src/` or `tests/`
                || (w.contains('/')
                    && (rel.starts_with(&format!("{w}/")) || in_src.starts_with(&format!("{w}/"))))
            }) || ((name == "mod.rs" || name == "main.rs") && text.contains(name))
                // a crate's root is what its section describes
                || in_src == "lib.rs"
        };
        let named = named_as(rel_full) || member_rel.is_some_and(named_as);
        if !named {
            unnamed.push(f.clone());
        }
    }
    assert!(
        unnamed.is_empty(),
        "source files ARCHITECTURE.md's codemap does not name:\n{}",
        unnamed.join("\n")
    );
}
