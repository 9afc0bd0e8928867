//! The interpreter's doors (feature `build`): a declaration's text, a
//! `.kane` file or the text a `model!` recorded, lexed, checked and built
//! into a `kanegen::model::Model` through the interpreter, in one instance
//! ([`Instance`]) or the default one.

use crate::{check_tokens_with, interpret, lex, Diagnostics, Instance};
use kanegen::model::Model;

/// [`load_str`] of one instance of a declaration: its `const`s overridden
/// (a family with another count) and the Jacobians on or off.
///
/// ```
/// let src = r#"
///     const n = 2;
///     name chain_[n];
///     title "A {n}-link chain";
///     inertial N, origin O;
///     parameter m "kg", l "m", g "m/s^2";
///     point P[0] = O;
///     for i in 1..=n {
///         coordinates q[i] "rad";
///         speeds u[i] "rad/s";
///         frame A[i] = rotate(N, z, q[i]);
///         point P[i] = P[i-1] - l * A[i].y;
///         particle bob[i] { mass: m, at: P[i] }
///         kinematics { dot(q[i]) = u[i]; }
///     }
///     gravity [0, -g, 0] in N;
/// "#;
/// let two = kanegen_lang::load_str("chain.kane", src).unwrap();
/// assert_eq!(two.name, "chain_2");
/// let five = kanegen_lang::Instance { constants: &[("n", 5)], ..Default::default() };
/// let five = kanegen_lang::load_str_with("chain.kane", src, &five).unwrap();
/// assert_eq!((five.name.as_str(), five.title.as_str()), ("chain_5", "A 5-link chain"));
/// ```
pub fn load_str_with(
    name: &str,
    source: &str,
    instance: &Instance<'_>,
) -> Result<Model, Diagnostics> {
    let tokens = lex(name, source)?;
    let declaration = tokens.to_string();
    let model = check_tokens_with(tokens, instance.constants)
        .map_err(|e| Diagnostics::from_syn(name, source, e))?;
    interpret::build(&model, name, &declaration, instance.jacobians)
        .map_err(|e| Diagnostics::whole(name, source, e.to_string()))
}

/// Loads a declaration from its text: lexes, parses, checks, then builds and
/// derives the model through the interpreter. `name` is the file's path as
/// it should be shown in diagnostics and recorded as the model's source.
///
/// The model's declaration fingerprint (its `declaration_hash`) is taken of
/// the lexed tokens' text, as the macro's is of its input tokens, so that
/// comments and layout do not change it.
///
/// ```
/// let src = r#"
///     name pendulum;
///     title "Simple pendulum";
///     inertial N, origin O;
///     parameter m "kg", l "m", g "m/s^2";
///     coordinates q "rad";
///     speeds u "rad/s";
///     frame A = rotate(N, z, q);
///     point P = O - l * A.y;
///     particle bob { mass: m, at: P }
///     kinematics { dot(q) = u; }
///     gravity [0, -g, 0] in N;
/// "#;
/// let model = kanegen_lang::load_str("pendulum.kane", src).unwrap();
/// assert_eq!(model.name, "pendulum");
///
/// // a misspelt name: `file:line:col`, the line, the span underlined
/// let bad = src.replace("O - l * A.y", "O - len * A.y");
/// let err = kanegen_lang::load_str("pendulum.kane", &bad).err().unwrap();
/// let text = err.to_string();
/// assert!(text.contains("pendulum.kane:9:19"), "{text}");
/// assert!(text.contains("unknown name `len`"), "{text}");
/// ```
pub fn load_str(name: &str, source: &str) -> Result<Model, Diagnostics> {
    load_str_with(name, source, &Instance::default())
}

/// Loads a `.kane` declaration file (see [`load_str`]); an unreadable file
/// is a diagnostic too.
///
/// ```
/// let err = kanegen_lang::load_file("no/such/model.kane").err().unwrap();
/// assert!(err.to_string().contains("no/such/model.kane"), "{err}");
/// ```
pub fn load_file(path: impl AsRef<std::path::Path>) -> Result<Model, Diagnostics> {
    let path = path.as_ref();
    let shown = path.display().to_string();
    let source = std::fs::read_to_string(path)
        .map_err(|e| Diagnostics::whole(&shown, "", format!("cannot read `{shown}`: {e}")))?;
    load_str(&shown, &source)
}

/// [`build_declaration`] of one instance of a declaration (what the
/// `build_with` of a `model!` with `const`s calls): its `const`s overridden
/// and the Jacobians on or off. Overriding an undeclared `const` is a
/// `kanegen::Error::Model`.
pub fn build_declaration_with(
    source: &str,
    declaration: &str,
    instance: &Instance<'_>,
) -> Result<Model, kanegen::Error> {
    let checked = lex(source, declaration).and_then(|t| {
        check_tokens_with(t, instance.constants)
            .map_err(|e| Diagnostics::from_syn(source, declaration, e))
    });
    match checked {
        Ok(model) => interpret::build(&model, source, declaration, instance.jacobians),
        Err(d) => Err(kanegen::Error::Model {
            model: source.to_string(),
            message: d.to_string(),
        }),
    }
}

/// What the `build()` of a `model!` calls at run time: re-lexes the
/// declaration text the macro recorded (its input tokens, already checked at
/// compile time), checks it and builds the model through the same
/// interpreter as [`load_str`]. `source` is the declaring file (the macro
/// passes `file!()`); the declaration's fingerprint is of `declaration`
/// itself, as before the front end moved here.
///
/// A declaration that fails to check (possible only if the text is not one
/// the macro accepted) is a `kanegen::Error::Model` carrying the rendered
/// diagnostics; derivation errors are the engine's own.
///
/// ```
/// let model = kanegen_lang::build_declaration(
///     "example.rs",
///     "name m ; title \"T\" ; inertial N , origin O ;",
/// )
/// .unwrap();
/// assert_eq!(model.name, "m");
/// let err = kanegen_lang::build_declaration("example.rs", "name m ;").err().unwrap();
/// assert!(err.to_string().contains("missing `title`"), "{err}");
/// ```
pub fn build_declaration(source: &str, declaration: &str) -> Result<Model, kanegen::Error> {
    build_declaration_with(source, declaration, &Instance::default())
}
