//! Unit tests of the parser, the checks and the interpreter over
//! `proc_macro2` tokens and text, and property tests that no input makes
//! them panic — the derivation included.

use crate::ast::{BinOp, Expr, Item};
use proc_macro2::{Delimiter, Spacing, TokenStream, TokenTree};
use proptest::prelude::*;

/// The model declarations of the workspace (file name, text).
const MODELS: &[(&str, &str)] = &[
    ("rigid_body", include_str!("../../models/src/rigid_body.rs")),
    (
        "rolling_disc",
        include_str!("../../models/src/rolling_disc.rs"),
    ),
    (
        "collar_pendulum",
        include_str!("../../models/src/collar_pendulum.rs"),
    ),
    (
        "cartesian_pendulum",
        include_str!("../../models/src/cartesian_pendulum.rs"),
    ),
    ("nlink_cart_3", include_str!("../../models/src/nlink.rs")),
    (
        "rigid_body_quaternion",
        include_str!("../../models/src/rigid_body_quaternion.rs"),
    ),
    (
        "lagged_pendulum",
        include_str!("../../models/src/lagged_pendulum.rs"),
    ),
    (
        "skewed_disc",
        include_str!("../../models/src/skewed_disc.rs"),
    ),
];

/// The body of a file's `model! { … }` (the macro input), searched into
/// the file's `{ … }` groups (a declaration may sit inside a `mod`).
fn declaration(file: &str) -> TokenStream {
    fn find(ts: TokenStream) -> Option<TokenStream> {
        let mut bang = false;
        for t in ts {
            match t {
                TokenTree::Group(g) if g.delimiter() == Delimiter::Brace => {
                    if bang {
                        return Some(g.stream());
                    }
                    if let Some(found) = find(g.stream()) {
                        return Some(found);
                    }
                    bang = false;
                }
                TokenTree::Punct(p) => bang = p.as_char() == '!',
                _ => bang = false,
            }
        }
        None
    }
    find(file.parse().unwrap_or_default()).unwrap_or_default()
}

/// Parses and checks; the error messages joined by " | ".
fn check_str(src: &str) -> Result<crate::ir::Model, String> {
    let ts: TokenStream = src.parse().map_err(|e| format!("lex: {e}"))?;
    check_tokens(ts)
}

fn check_tokens(ts: TokenStream) -> Result<crate::ir::Model, String> {
    crate::check_tokens(ts).map_err(|e| {
        e.into_iter()
            .map(|e| e.to_string())
            .collect::<Vec<_>>()
            .join(" | ")
    })
}

const HEAD: &str = r#"
    name test_model;
    title "A test model";
    inertial N, origin O;
    parameter m "kg", l "m", g "m/s^2";
"#;

/// A small valid declaration, with `extra` appended.
fn pendulum(extra: &str) -> String {
    format!(
        "{HEAD}
        coordinates q \"rad\";
        speeds u \"rad/s\";
        frame A = rotate(N, z, q);
        point P = O - l * A.y;
        particle bob {{ mass: m, at: P }}
        kinematics {{ dot(q) = u; }}
        gravity [0, -g, 0] in N;
        {extra}"
    )
}

fn errors_of(src: &str) -> String {
    match check_str(src) {
        Ok(_) => String::from("<no error>"),
        Err(e) => e,
    }
}

fn assert_error(src: &str, needle: &str) {
    let e = errors_of(src);
    assert!(
        e.contains(needle),
        "expected an error containing {needle:?}, got: {e}"
    );
}

#[test]
fn the_model_declarations_check_and_build() {
    for (name, text) in MODELS {
        let decl = declaration(text);
        assert!(!decl.is_empty(), "{name}: no model! invocation");
        let m = check_tokens(decl.clone()).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(m.name, *name);
        let model = crate::build_declaration("models.rs", &decl.to_string())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(model.name, *name);
        assert_eq!(model.source, "models.rs");
    }
}

#[test]
fn the_pendulum_builds_with_its_declared_units_and_outputs() {
    let src = pendulum("output height \"m\" = dot(position(P), N.y);");
    let model = crate::load_str("pendulum.kane", &src).unwrap_or_else(|e| panic!("{e}"));
    let kernels: Vec<&str> = model.kernels.iter().map(|k| k.name.as_str()).collect();
    assert!(kernels.contains(&"outputs"), "{kernels:?}");
    let units: Vec<(String, Option<String>)> = model
        .groups
        .iter()
        .flat_map(|g| g.members.iter().map(|e| (e.name.clone(), e.unit.clone())))
        .collect();
    assert!(
        units.contains(&(String::from("height"), Some(String::from("m")))),
        "{units:?}"
    );
    assert!(
        units.contains(&(String::from("q"), Some(String::from("rad")))),
        "{units:?}"
    );
}

#[test]
fn inertial_frame_and_a_scalar_may_share_a_name() {
    // the rigid body's inertial frame N and yaw moment N
    let src = format!(
        "{HEAD} input N \"N m\"; coordinates q; speeds u; frame A = rotate(N, z, q); \
        kinematics {{ dot(q) = u; }} torque on A: [0, 0, N] in N;"
    );
    check_str(&src).unwrap_or_else(|e| panic!("{e}"));
}

fn show(e: &Expr) -> String {
    match e {
        Expr::Int(v, _) => v.to_string(),
        Expr::Float(v, _) => v.to_string(),
        Expr::Name(i) => i.to_string(),
        Expr::Neg(_, e) => format!("(neg {})", show(e)),
        Expr::Binary { op, l, r, .. } => {
            let o = match op {
                BinOp::Add => "+",
                BinOp::Sub => "-",
                BinOp::Mul => "*",
                BinOp::Div => "/",
                BinOp::Pow => "^",
            };
            format!("({o} {} {})", show(l), show(r))
        }
        Expr::Call { func, args, .. } => {
            format!(
                "{func}({})",
                args.iter().map(show).collect::<Vec<_>>().join(", ")
            )
        }
        Expr::List { items, .. } => format!(
            "[{}]",
            items.iter().map(show).collect::<Vec<_>>().join(", ")
        ),
        Expr::In(e, f) => format!("({} in {f})", show(e)),
        Expr::Unit(f, a) => format!("{f}.{a}"),
        Expr::Paren(_, e) => show(e),
    }
}

fn parse_output(src: &str) -> String {
    let ts: TokenStream = format!("output o = {src};").parse().unwrap_or_default();
    match syn::parse2::<crate::ast::Model>(ts) {
        Ok(m) => match m.items.first() {
            Some(Item::Output(_, e)) => show(e),
            _ => String::from("?"),
        },
        Err(e) => format!("error: {e}"),
    }
}

#[test]
fn precedence() {
    assert_eq!(parse_output("-x^2"), "(neg (^ x 2))");
    assert_eq!(parse_output("a^b^c"), "(^ a (^ b c))");
    assert_eq!(parse_output("a - b - c"), "(- (- a b) c)");
    assert_eq!(parse_output("a + b * c ^ 2"), "(+ a (* b (^ c 2)))");
    assert_eq!(parse_output("2 * -x"), "(* 2 (neg x))");
    assert_eq!(parse_output("x^-1"), "(^ x (neg 1))");
    assert_eq!(parse_output("a / b / c"), "(/ (/ a b) c)");
    assert_eq!(parse_output("-R * B.z"), "(* (neg R) B.z)");
    assert_eq!(parse_output("2 * [a, b, c] in N"), "(* 2 ([a, b, c] in N))");
    assert_eq!(
        parse_output("dot(velocity(G), N.x)"),
        "dot(velocity(G), N.x)"
    );
    assert_eq!(parse_output("(a + b) * c"), "(* (+ a b) c)");
    assert!(parse_output("a +").starts_with("error"));
    assert!(parse_output("a b").starts_with("error"));
}

#[test]
fn deep_nesting_is_an_error_not_a_crash() {
    let deep = format!("{}x{}", "(".repeat(500), ")".repeat(500));
    assert!(parse_output(&deep).contains("nested too deeply"));
    let long = vec!["x"; 5000].join(" + ");
    assert!(parse_output(&long).contains("nested too deeply"));
    let pow = vec!["x"; 5000].join(" ^ ");
    assert!(parse_output(&pow).contains("nested too deeply"));
    let neg = format!("{}x", "-".repeat(5000));
    assert!(parse_output(&neg).contains("nested too deeply"));
}

/// Mistakes appended to the pendulum, each with (a part of) the error it
/// must give.
const PENDULUM_MISTAKES: &[(&str, &str)] = &[
    ("output o = zz;", "unknown name `zz`"),
    ("output o = mm;", "did you mean `m`?"),
    ("parameter l;", "`l` is already declared as a parameter"),
    (
        "frame Q = rotate(P, z, q);",
        "`P` is a point, but a frame is expected",
    ),
    (
        "frame Q;",
        "frame `Q` is not connected to the inertial frame N",
    ),
    (
        "frame Q = rotate(R, z, q); frame R = rotate(N, x, q);",
        "used before it is declared",
    ),
    (
        "point Q;",
        "point `Q` is not connected to the inertial frame N",
    ),
    (
        "body b { centre: P, frame: A, inertia: diag(1, 1, 1) }",
        "body `b` has no `mass`",
    ),
    (
        "body b { mass: m, centre: P, frame: A }",
        "body `b` has no `inertia`",
    ),
    (
        "body b { mass: m, center: P, frame: A, inertia: diag(1, 1, 1) }",
        "did you mean `centre`?",
    ),
    ("speeds u2;", "1 coordinate but 2 speeds"),
    ("dependent speeds u;", "1 dependent speed for 0 constraints"),
    (
        "configuration constraint q = 1;",
        "0 dependent speeds for 1 constraint",
    ),
    (
        "dependent speeds q; motion constraint u = 0;",
        "`q` is a coordinate, not a speed",
    ),
    (
        "kinematics { dot(u) = 1; }",
        "`u` is a speed, not a coordinate",
    ),
    (
        "kinematics { dot(q) = 1; }",
        "a second kinematic equation for `q`",
    ),
    ("output o = r_dot;", "declare `specified r;`"),
    ("output o = q_dot;", "`q` is a coordinate"),
    ("output o = u_dot;", "derivative of a speed"),
    ("output o = A.x;", "expected a scalar, found a vector"),
    ("gravity m;", "`gravity` is given twice"),
    ("force on P: m;", "expected a vector, found a scalar"),
    ("force on P: [1, 2, 3];", "write `[a, b, c] in F`"),
    ("output o = A.x + 1;", "between a scalar and a vector"),
    (
        "output o = dot(A.x * A.y, A.x);",
        "cannot multiply two vectors",
    ),
    (
        "output o = dot(q);",
        "only the left-hand side of a kinematic equation",
    ),
    ("output o = foo(q);", "unknown function `foo`"),
    ("output o = sin(q, q);", "`sin` takes 1 argument, found 2"),
    (
        "constraint forces lam;",
        "constraint force `lam` is declared but never applied",
    ),
    (
        "auxiliary speeds ua;",
        "auxiliary speed `ua` is declared but never used",
    ),
    (
        "frame D = dcm(N, [[1, 0, 0], [0, 1, 0], [0, 0, 1]]);",
        "needs its angular velocity",
    ),
    (
        "point G with velocity velocity(P);",
        "`velocity(P)` would be derived",
    ),
    ("parameter t;", "`t` is reserved"),
    ("output o = A;", "`A` is a frame"),
    ("frame D = rotate(N, w, q);", "`w` is not an axis"),
    ("output o = [1, 2];", "exactly three elements"),
    ("output o = 99999999999999999999;", "integer too large"),
    ("output o = 1e999;", "out of range"),
    ("output o = 2u8;", "suffix"),
    ("fram A;", "unknown statement `fram`"),
    ("output o = q", "expected `;`"),
];

#[test]
fn checks() {
    for (extra, needle) in PENDULUM_MISTAKES {
        assert_error(&pendulum(extra), needle);
    }
    assert_error(
        "coordinates q; speeds u; kinematics { dot(q) = u; }",
        "missing `name`",
    );
    // several errors at once
    let e = errors_of(&pendulum("output a = zz; output b = yy;"));
    assert!(e.contains("`zz`") && e.contains("`yy`"), "{e}");
}

// ----- no input panics ---------------------------------------------------------------

/// A token as text, and whether it is glued to the next (joint punctuation).
fn flatten(ts: TokenStream, out: &mut Vec<(String, bool)>) {
    for t in ts {
        match t {
            TokenTree::Group(g) => {
                let (o, c) = match g.delimiter() {
                    Delimiter::Parenthesis => ("(", ")"),
                    Delimiter::Bracket => ("[", "]"),
                    Delimiter::Brace => ("{", "}"),
                    Delimiter::None => ("", ""),
                };
                out.push((o.into(), false));
                flatten(g.stream(), out);
                out.push((c.into(), false));
            }
            TokenTree::Punct(p) => {
                out.push((p.as_char().to_string(), p.spacing() == Spacing::Joint))
            }
            t => out.push((t.to_string(), false)),
        }
    }
}

/// Joins tokens, closing any delimiter left open so that the text lexes.
fn join(tokens: &[(String, bool)]) -> String {
    let mut s = String::new();
    let mut open = Vec::new();
    for (t, glued) in tokens {
        match t.as_str() {
            "(" => open.push(')'),
            "[" => open.push(']'),
            "{" => open.push('}'),
            ")" | "]" | "}" => {
                if open.last().map(|c| c.to_string()) != Some(t.clone()) {
                    continue; // drop an unbalanced closer
                }
                open.pop();
            }
            _ => {}
        }
        s.push_str(t);
        if !glued {
            s.push(' ');
        }
    }
    while let Some(c) = open.pop() {
        s.push(c);
    }
    s
}

fn all_declarations() -> Vec<Vec<(String, bool)>> {
    let mut v: Vec<Vec<(String, bool)>> = MODELS
        .iter()
        .map(|(_, text)| {
            let mut out = Vec::new();
            flatten(declaration(text), &mut out);
            out
        })
        .collect();
    let mut p = Vec::new();
    flatten(pendulum("").parse().unwrap_or_default(), &mut p);
    v.push(p);
    v
}

/// Runs the whole front end on text, through the file door: lex, parse,
/// check and, for a declaration that checks, the interpreter and the
/// derivation (so errors raised while deriving are covered too); only a
/// panic fails. Returns whether the text built a model.
///
/// Fuzzing's other checks, on every case: a rejected text carries at least
/// one diagnostic with a message; the same text lexed and given to the
/// token door (`check_tokens`, the macro's) does not panic and, when it
/// fails, says why; and the case takes less than [`CASE_BOUND`] (a hang is
/// a failure, not a stuck CI).
fn run(text: &str) -> bool {
    let start = std::time::Instant::now();
    let built = match crate::load_str("fuzz.kane", text) {
        Ok(_) => true,
        Err(d) => {
            // every diagnostic renders, with its place when it has one
            let shown = d.to_string();
            assert!(
                !d.is_empty() && shown.contains("error: "),
                "no diagnostic for {text:?}: {shown}"
            );
            false
        }
    };
    if let Ok(tokens) = text.parse::<TokenStream>() {
        if let Err(e) = crate::check_tokens(tokens) {
            assert!(
                !e.to_string().trim().is_empty(),
                "an empty error for {text:?}"
            );
        }
    }
    let took = start.elapsed();
    assert!(
        took < CASE_BOUND,
        "{took:?} (bound {CASE_BOUND:?}) for {text:?}"
    );
    let n = FUZZ_EXECUTIONS.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
    println!("fuzz: {n} front-end executions, this one {took:?}");
    built
}

/// The longest one fuzz case may take (debug build, derivation included).
const CASE_BOUND: std::time::Duration = std::time::Duration::from_secs(20);

/// Fuzz cases run in this test binary (printed by the fuzz tests).
static FUZZ_EXECUTIONS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// The property tests' case count: `KANEGEN_FUZZ_CASES` (the `.ci/run`
/// fuzz step raises it), 512 by default.
fn fuzz_cases() -> u32 {
    std::env::var("KANEGEN_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(512)
}

const VOCABULARY: &[&str] = &[
    "const",
    "for",
    "..=",
    "n",
    "i",
    "q[i]",
    "name",
    "title",
    "inertial",
    "origin",
    "parameter",
    "input",
    "coordinates",
    "speeds",
    "specified",
    "auxiliary",
    "constraint",
    "forces",
    "force",
    "frame",
    "point",
    "body",
    "particle",
    "kinematics",
    "gravity",
    "torque",
    "on",
    "motion",
    "configuration",
    "dependent",
    "velocity",
    "output",
    "with",
    "angular",
    "rotate",
    "sequence",
    "dcm",
    "quaternion",
    "state",
    "torques",
    "mass",
    "centre",
    "inertia",
    "at",
    "dot",
    "cross",
    "diag",
    "position",
    "angular_velocity",
    "euler_rates",
    "sin",
    "atan2",
    "in",
    "N",
    "O",
    "A",
    "P",
    "q",
    "u",
    "x",
    "y",
    "z",
    "m",
    "r_dot",
    "t",
    "pi",
    "fn",
    "0",
    "1",
    "2.5",
    "1e999",
    "\"kg\"",
    ";",
    ",",
    ":",
    "=",
    "+=",
    "+",
    "-",
    "*",
    "/",
    "^",
    ".",
    "(",
    ")",
    "[",
    "]",
    "{",
    "}",
    "'a",
    "#",
    "!",
    "==",
];

proptest! {
    #![proptest_config(ProptestConfig { cases: fuzz_cases(), ..ProptestConfig::default() })]

    /// Arbitrary bytes (as text where they are UTF-8, lossily otherwise),
    /// alone and after a valid head.
    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        let text = String::from_utf8_lossy(&bytes);
        run(&text);
        run(&format!("{HEAD} {text}"));
    }

    #[test]
    fn token_soups_never_panic(words in proptest::collection::vec(0..VOCABULARY.len(), 0..80)) {
        let tokens: Vec<(String, bool)> = words
            .iter()
            .filter_map(|&i| VOCABULARY.get(i))
            .map(|w| (w.to_string(), false))
            .collect();
        run(&join(&tokens));
        // and after a valid head
        run(&format!("{HEAD} {}", join(&tokens)));
    }

    #[test]
    fn arbitrary_text_never_panics(text in "\\PC{0,160}", bytes in proptest::collection::vec(any::<u8>(), 0..160)) {
        run(&text);
        run(&String::from_utf8_lossy(&bytes));
        run(&format!("{HEAD} {text}"));
    }

    #[test]
    fn mangled_declarations_never_panic(
        which in 0usize..64,
        cut in 0usize..2000,
        edits in proptest::collection::vec((0usize..2000, 0usize..3, 0..VOCABULARY.len()), 0..6),
    ) {
        let decls = all_declarations();
        let Some(base) = decls.get(which % decls.len()) else { return Ok(()); };
        let mut tokens = base.clone();
        tokens.truncate(cut.max(1) % (base.len() + 1));
        run(&join(&tokens));
        let mut tokens = base.clone();
        for (at, what, word) in edits {
            let at = at % (tokens.len() + 1);
            let w = VOCABULARY.get(word).map_or(String::new(), |w| w.to_string());
            match what {
                0 if at < tokens.len() => { tokens.remove(at); }
                1 => tokens.insert(at, (w, false)),
                _ if at < tokens.len() => { if let Some(t) = tokens.get_mut(at) { *t = (w, false); } }
                _ => {}
            }
        }
        run(&join(&tokens));
    }
}

#[test]
fn every_truncation_of_every_declaration_is_handled() {
    for base in all_declarations() {
        for n in 0..=base.len() {
            run(&join(base.get(..n).unwrap_or_default()));
        }
    }
}

/// The whole-file error of a declaration that checks but fails to derive.
fn derivation_error(src: &str) -> String {
    match crate::load_str("x.kane", src) {
        Ok(_) => String::from("(derived)"),
        Err(d) => {
            assert!(
                d.iter().all(|x| x.location.is_none()),
                "a check error, not a derivation error: {d}"
            );
            d.to_string()
        }
    }
}

#[test]
fn a_speed_that_moves_nothing_is_an_error_at_generation_naming_it() {
    let src = format!(
        "{HEAD} coordinates q1, q2; speeds u1, u2; frame A = rotate(N, z, q1); \
         point P = O - l * A.y; particle bob {{ mass: m, at: P }} \
         kinematics {{ dot(q1) = u1; dot(q2) = u2; }} gravity [0, -g, 0] in N;"
    );
    let e = derivation_error(&src);
    assert!(
        e.contains("pivot for speed `u2` is identically zero"),
        "{e}"
    );
    assert!(e.contains("--> x.kane"), "{e}");
}

#[test]
fn a_structurally_singular_constraint_matrix_is_an_error_naming_the_dependent_speeds() {
    let src = format!(
        "{HEAD} coordinates x, y; speeds ux, uy; point P = O + [x, y, 0] in N; \
         particle bob {{ mass: m, at: P }} kinematics {{ dot(x) = ux; dot(y) = uy; }} \
         motion constraint ux = 0; dependent speeds uy;"
    );
    let e = derivation_error(&src);
    assert!(
        e.contains("do not determine the dependent speeds uy"),
        "{e}"
    );
}

#[test]
fn build_declaration_errors_are_typed() {
    // a declaration the macro would not accept, handed over at run time
    match crate::build_declaration("x.rs", "name m ; title \"T\" ;") {
        Err(kanegen::Error::Model { model, message }) => {
            assert_eq!(model, "x.rs");
            assert!(message.contains("missing `inertial`"), "{message}");
        }
        Err(e) => panic!("another error: {e}"),
        Ok(_) => panic!("accepted"),
    }
}

#[test]
fn literal_values_are_validated_at_the_source() {
    let body = |inertia: &str| {
        format!(
            "{HEAD} coordinates q; speeds u; frame A = rotate(N, z, q); point G = O - l * A.y; \
             body rod {{ mass: m, centre: G, frame: A, inertia: {inertia} }} \
             kinematics {{ dot(q) = u; }} gravity [0, -g, 0] in N;"
        )
    };
    // the six-component form is symmetric by construction, and builds
    let six = body("inertia(m, 2 * m, 2.5 * m, 0.1 * m, 0, m / 10) in A");
    crate::load_str("x.kane", &six).unwrap_or_else(|e| panic!("{e}"));
    assert_error(
        &body("inertia(1, 1, 3, 0, 0, 0) in A"),
        "violate the triangle inequality: Izz = 3 exceeds Ixx + Iyy = 2",
    );
    assert_error(
        &body("[[1, 0, 0], [0, 1, m], [0, l, 1]] in A"),
        "component (z, y) is not the same as (y, z)",
    );
    // the same expression on both sides is symmetric
    check_str(&body("[[1, 0, 0], [0, 1, -m * l], [0, -m * l, 1]] in A"))
        .unwrap_or_else(|e| panic!("{e}"));
    assert_error(
        &body("diag(1, -1e-3, 1) in A"),
        "a moment of inertia is never negative: Iyy is -0.001",
    );
    // a slender rod: zero about its axis
    check_str(&body("diag(1, 0, 1) in A")).unwrap_or_else(|e| panic!("{e}"));
    assert_error(
        &pendulum("particle two { mass: 0, at: P }"),
        "a mass is positive: this one is 0",
    );
    assert_error(
        &pendulum("parameter mb = -1; particle two { mass: 3 * mb, at: P }"),
        "a mass is positive: this one is -3",
    );
}

/// A chain family of `n` links, with `body` appended inside the loop.
fn chain(n: &str, body: &str) -> String {
    format!(
        "const n = {n};
        name chain_[n];
        title \"A {{n}}-link chain\";
        inertial N, origin O;
        parameter m \"kg\", l \"m\", g \"m/s^2\";
        point P[0] = O;
        for i in 1..=n {{
            coordinates q[i] \"rad\";
            speeds u[i] \"rad/s\";
            frame A[i] = rotate(N, z, q[i]);
            point P[i] = P[i - 1] - l * A[i].y;
            particle bob[i] {{ mass: m, at: P[i] }}
            kinematics {{ dot(q[i]) = u[i]; }}
            {body}
        }}
        gravity [0, -g, 0] in N;"
    )
}

#[test]
fn families_expand_to_members() {
    let m = check_str(&chain("3", "")).expect("checks");
    assert_eq!(m.name, "chain_3");
    assert_eq!(m.title, "A 3-link chain");
    assert_eq!(m.constants, vec![("n".to_string(), 3)]);
    assert_eq!(m.kinematics.len(), 3);
    // an index and a constant as a number; nested loops; `a..b` excludes b
    let nested = chain(
        "2",
        "for j in 0..i { output h[i][j] \"m\" = j * dot(position(P[i]), N.y) / n; }",
    );
    let m = check_str(&nested).expect("checks");
    let outputs: Vec<&str> = m
        .closing
        .iter()
        .filter_map(|c| match c {
            crate::ir::Closing::Output(n, _) => Some(n.as_str()),
            _ => None,
        })
        .collect();
    assert_eq!(outputs, ["h1_0", "h2_0", "h2_1"]);
    // overriding the count from Rust
    let ts: TokenStream = chain("3", "").parse().unwrap();
    let m = crate::check_tokens_with(ts, &[("n", 7)]).expect("checks");
    assert_eq!((m.name.as_str(), m.kinematics.len()), ("chain_7", 7));
    let ts: TokenStream = chain("3", "").parse().unwrap();
    let e = crate::check_tokens_with(ts, &[("k", 7)]).err().unwrap();
    assert!(e.to_string().contains("no `const k` is declared"), "{e}");
}

#[test]
fn family_mistakes_are_errors() {
    assert_error(&chain("m", ""), "`m` is not a `const` or a `for` index");
    assert_error(&chain("3 +", ""), "an integer is missing");
    assert_error(&chain("3 / 0", ""), "division by zero");
    assert_error(&chain("9223372036854775807 + 1", ""), "integer overflow");
    assert_error(&chain("5000", ""), "at most 4096 members");
    assert_error(
        &chain("2", "output w \"m\" = dot(position(P[i - 2]), N.x);"),
        "index -1 of `P` is out of range",
    );
    assert_error(
        &chain("2", "output w[i] \"m\" = dot(position(P[i + 1]), N.x);"),
        "index 3 of `P` is out of range: `P[3]` (`P3`) is not declared (the declared members are P[0], P[1], P[2])",
    );
    // one mistake in the loop body is reported once, not once per member
    let e = errors_of(&chain("3", "output w[i] \"m\" = lenght;"));
    assert_eq!(e.matches("unknown name `lenght`").count(), 1, "{e}");
    assert_error(&chain("1..", ""), "unexpected `.`");
}

#[cfg(feature = "build")]
#[test]
fn a_family_member_builds_with_and_without_jacobians() {
    let src = chain("2", "");
    let with = crate::load_str("chain.kane", &src).expect("builds");
    let inst = crate::Instance {
        constants: &[("n", 4)],
        jacobians: false,
    };
    let without = crate::load_str_with("chain.kane", &src, &inst).expect("builds");
    assert_eq!((with.states, without.states), (4, 8));
    assert!(with.kernels.iter().any(|k| k.name == "jacobian_state"));
    assert!(without
        .kernels
        .iter()
        .all(|k| !k.name.starts_with("jacobian")));
    let err = crate::load_str_with(
        "chain.kane",
        &src,
        &crate::Instance {
            constants: &[("count", 4)],
            jacobians: true,
        },
    )
    .err()
    .unwrap();
    assert!(err.to_string().contains("no `const count`"), "{err}");
}

/// The new constructs reach the kernels: a quaternion frame gives 7
/// coordinates for 6 speeds and the `normalized_q` kernel, a state is the
/// last entry of `q` and named in `first_order_states`, constraint torques
/// follow the constraint forces in `constraint_forces`.
#[test]
fn quaternion_frames_states_and_constraint_torques_reach_the_kernels() {
    let build = |name: &str| {
        let (_, text) = MODELS
            .iter()
            .find(|(n, _)| *n == name)
            .unwrap_or_else(|| panic!("{name} is among MODELS"));
        crate::build_declaration("models.rs", &declaration(text).to_string())
            .unwrap_or_else(|e| panic!("{name}: {e}"))
    };
    let kernel_len = |m: &kanegen::model::Model, k: &str| {
        m.kernels
            .iter()
            .find(|s| s.name == k)
            .map(|s| s.outputs.len())
    };
    let members = |m: &kanegen::model::Model, g: &str| -> Option<Vec<String>> {
        m.groups
            .iter()
            .find(|x| x.name == g)
            .map(|x| x.members.iter().map(|s| s.name.clone()).collect())
    };
    let quat = build("rigid_body_quaternion");
    assert_eq!(kernel_len(&quat, "qdot"), Some(7));
    assert_eq!(kernel_len(&quat, "udot"), Some(6));
    assert_eq!(kernel_len(&quat, "normalized_q"), Some(7));
    let lag = build("lagged_pendulum");
    assert_eq!(
        members(&lag, "q"),
        Some(vec!["theta".to_string(), "T".to_string()])
    );
    assert_eq!(
        members(&lag, "first_order_states"),
        Some(vec!["T".to_string()])
    );
    assert_eq!(kernel_len(&lag, "normalized_q"), None);
    let disc = build("skewed_disc");
    assert_eq!(
        members(&disc, "constraint_forces"),
        Some(["Rx", "Ry", "Rz", "Mx", "My"].map(String::from).to_vec())
    );
}

/// A free body for the kinematic shorthands, its frame and kinematics given.
fn free_body(frame: &str, kinematics: &str) -> String {
    format!(
        "{HEAD}
        coordinates x \"m\", y \"m\", z \"m\", phi \"rad\", theta \"rad\", psi \"rad\";
        speeds u \"m/s\", v \"m/s\", w \"m/s\", p \"rad/s\", q \"rad/s\", r \"rad/s\";
        {frame}
        point G with velocity [u, v, w] in B;
        body b {{ mass: m, centre: G, frame: B, inertia: diag(m, m, m) in B }}
        kinematics {{ {kinematics} }}"
    )
}

/// The shorthands' mistakes beyond the trybuild cases: each is an error
/// naming what to write, and the right declarations check.
#[test]
fn kinematic_shorthand_mistakes() {
    let seq = "frame B = sequence(N, z psi, y theta, x phi) with angular velocity [p, q, r];";
    let pos = "dot([x, y, z]) = velocity(G) in N;";
    let euler = "dot([phi, theta, psi]) = euler_rates(B);";
    assert!(check_str(&free_body(seq, &format!("{pos} {euler}"))).is_ok());
    // any order, and a component list in the frame
    assert!(check_str(&free_body(
        seq,
        "dot([x, y, z]) = [u, v, w] in N; dot([psi, phi, theta]) = euler_rates(B);"
    ))
    .is_ok());
    let rotate = "frame A = rotate(N, z, psi); frame B = sequence(A, y theta, x phi) with angular velocity [p, q, r];";
    assert_error(
        &free_body(
            rotate,
            &format!("{pos} dot([phi, theta, psi]) = euler_rates(A);"),
        ),
        "but `A` is a `rotate` frame",
    );
    assert_error(
        &free_body(
            rotate,
            &format!("{pos} dot([phi, theta, psi]) = euler_rates(B);"),
        ),
        "takes a sequence of three rotations, and `B`'s has 2",
    );
    assert_error(
        &free_body(
            seq,
            &format!("{pos} dot([phi, theta, psi]) = euler_rates(N);"),
        ),
        "but `N` is the inertial frame",
    );
    assert_error(
        &free_body(
            "frame B = sequence(N, z psi, y theta, x 2 * phi) with angular velocity [p, q, r];",
            &format!("{pos} {euler}"),
        ),
        "so each is a coordinate's name",
    );
    assert_error(
        &free_body(seq, &format!("{pos} dot([phi, theta]) = euler_rates(B); dot(psi) = r;")),
        "lists the three angles of `B`'s sequence, `psi`, `theta` and `phi` (in any order), found 2",
    );
    assert_error(
        &free_body(seq, &format!("{euler} dot([x, y, z]) = velocity(G);")),
        "gives three rates at once",
    );
    assert_error(
        &free_body(
            seq,
            &format!("{euler} dot([x, y, 2 * z]) = velocity(G) in N;"),
        ),
        "lists coordinates by their names",
    );
    assert_error(
        &free_body(
            seq,
            &format!("{pos} {euler} dot([x, y, z]) = velocity(G) in N;"),
        ),
        "a second kinematic equation for `x`",
    );
    assert_error(
        &free_body(
            seq,
            &format!("{pos} dot(phi) = euler_rates(B); dot(theta) = q; dot(psi) = r;"),
        ),
        "it is only the right-hand side of `dot([phi, theta, psi]) = euler_rates(B);`",
    );
}

/// A list element that is not a name is one error, not a count error too.
#[test]
fn a_listed_expression_is_one_error() {
    let seq = "frame B = sequence(N, z psi, y theta, x phi) with angular velocity [p, q, r];";
    let e = errors_of(&free_body(
        seq,
        "dot([phi, theta, psi]) = euler_rates(B); dot([x, y, 2 * z]) = velocity(G) in N;",
    ));
    assert!(e.contains("lists coordinates by their names"), "{e}");
    assert!(!e.contains("found 2"), "{e}");
}
