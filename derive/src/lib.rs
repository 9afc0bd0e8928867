//! kanegen-derive: the proc-macro door of the kanegen declaration language,
//! [`model!`] (see `docs/declaration-language.md`). A thin wrapper over the
//! front end in `kanegen-lang`, which also reads `.kane` files:
//!
//! - at compile time the macro parses and checks its input with
//!   `kanegen_lang::check_tokens`; every mistake becomes a `compile_error!`
//!   spanned on the offending tokens (no input makes the macro panic);
//! - a declaration that checks expands to a `build()` that hands the
//!   declaration's text to `kanegen_lang::build_declaration` at run time, so
//!   the model is built by the front end's one interpreter, the same that
//!   builds models from files. Nothing of the build logic lives here.
//!
//! The crate that invokes the macro depends on `kanegen` and `kanegen-lang`
//! (with its default `build` feature).

use proc_macro::TokenStream;
use proc_macro2::Literal;
use quote::quote;

/// Declares a kanegen model and expands to
/// `pub fn build() -> Result<::kanegen::model::Model, ::kanegen::Error>`;
/// a declaration with top-level `const`s (a family) also gets
/// `pub fn build_with(&kanegen_lang::Instance) -> Result<…>`, which builds
/// it with its `const`s overridden.
///
/// ```
/// kanegen_derive::model! {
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
/// }
///
/// fn main() {
///     let model = build().expect("derives");
///     assert_eq!(model.name, "pendulum");
/// }
/// ```
///
/// The language (statements, expressions, checks and the build's phase
/// order) is specified in `docs/declaration-language.md`.
#[proc_macro]
pub fn model(input: TokenStream) -> TokenStream {
    model_tokens(input.into()).into()
}

/// The whole macro over `proc_macro2` tokens: the `build` function, or the
/// errors as `compile_error!` invocations.
fn model_tokens(input: proc_macro2::TokenStream) -> proc_macro2::TokenStream {
    // the declaration's text: fingerprinted into the manifests, and what
    // `build()` re-reads at run time
    let declaration = input.to_string();
    match kanegen_lang::check_tokens(input) {
        Ok(model) => {
            let family = !model.constants.is_empty();
            let mut out = expand(&model.name, &declaration);
            if family {
                out.extend(expand_family(&model.name, &declaration));
            }
            out
        }
        Err(e) => e.to_compile_error(),
    }
}

/// The `build` function of a checked declaration.
fn expand(name: &str, declaration: &str) -> proc_macro2::TokenStream {
    let decl = Literal::string(declaration);
    let doc = Literal::string(&format!(
        " Derives the model `{name}` (declared with `kanegen_derive::model!`)."
    ));
    quote! {
        #[doc = #doc]
        pub fn build() -> ::core::result::Result<::kanegen::model::Model, ::kanegen::Error> {
            ::kanegen_lang::build_declaration(::core::file!(), #decl)
        }
    }
}

/// The `build_with` of a declaration with `const`s (a family): one member,
/// with the `const`s overridden, the Jacobians on or off.
fn expand_family(name: &str, declaration: &str) -> proc_macro2::TokenStream {
    let decl = Literal::string(declaration);
    let doc = Literal::string(&format!(
        " Derives one instance of the family `{name}`: its `const`s overridden by \
         `instance.constants`, the Jacobians derived if `instance.jacobians`."
    ));
    quote! {
        #[doc = #doc]
        pub fn build_with(
            instance: &::kanegen_lang::Instance<'_>,
        ) -> ::core::result::Result<::kanegen::model::Model, ::kanegen::Error> {
            ::kanegen_lang::build_declaration_with(::core::file!(), #decl, instance)
        }
    }
}

#[cfg(test)]
mod tests {
    /// The expansion of a declaration that checks is one `build` function
    /// handing the declaration's text to the front end; one that does not
    /// check is its errors.
    #[test]
    fn expands_to_build_or_errors() {
        let ok: proc_macro2::TokenStream = "name m; title \"T\"; inertial N, origin O;"
            .parse()
            .unwrap_or_default();
        let text = ok.to_string();
        let out = super::model_tokens(ok);
        let f: syn::ItemFn = syn::parse2(out.clone()).unwrap_or_else(|e| panic!("{e}: {out}"));
        assert_eq!(f.sig.ident, "build");
        let s = out.to_string();
        assert!(s.contains("build_declaration"), "{s}");
        assert!(s.contains(&format!("{text:?}")), "{s}");

        let bad: proc_macro2::TokenStream = "name m;".parse().unwrap_or_default();
        let s = super::model_tokens(bad).to_string();
        assert!(s.contains("compile_error"), "{s}");
        assert!(!s.contains("build_declaration"), "{s}");
    }
}
