//! The `rotor` item: a rotor component whose tip-path-plane flapping and
//! hub loads the generator derives by harmonic balance
//! (`kanegen::rotor::component`). Each field names the declaration's
//! parameters or inputs (resolved here, spanned on the field's value), and
//! `flapping` / `rates` declare the rotor's flapping coordinates and their
//! rates (pass 1, [`declare`]). A rotor is so far declared alone: the
//! coupling into a vehicle's bodies is not in the language yet.

use super::{err_at, error, kind_name, Checker, Kind};
use crate::ast::{Expr, Field};
use crate::ir::{self, ScalarKind};
use proc_macro2::Ident;

/// What a field names.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Role {
    Parameter,
    Input,
    /// A new name the rotor declares (flapping coordinate or rate).
    New,
}

/// (field, what it names, how many names, first index in its role's array).
const FIELDS: [(&str, Role, usize, usize); 17] = [
    ("lock", Role::Parameter, 1, 0),
    ("hinge_offset", Role::Parameter, 1, 1),
    ("flap_spring", Role::Parameter, 1, 2),
    ("pitch_flap", Role::Parameter, 1, 3),
    ("first_moment", Role::Parameter, 1, 4),
    ("blade_mass", Role::Parameter, 1, 5),
    ("drag", Role::Parameter, 1, 6),
    ("wind", Role::Input, 2, 0),
    ("inflow", Role::Input, 1, 2),
    ("collective", Role::Input, 1, 3),
    ("twist", Role::Input, 1, 4),
    ("cyclic", Role::Input, 2, 5),
    ("hub_rates", Role::Input, 2, 7),
    ("hub_accelerations", Role::Input, 2, 9),
    ("normal_load", Role::Input, 1, 11),
    ("flapping", Role::New, 3, 0),
    ("rates", Role::New, 3, 3),
];

fn field_list() -> String {
    FIELDS
        .iter()
        .map(|f| format!("`{}`", f.0))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The names a field's value gives, or why it is not `n` names.
fn names(field: &Field, n: usize) -> Result<Vec<&Ident>, syn::Error> {
    let shape = if n == 1 {
        "one name".to_string()
    } else {
        format!("a list of {n} names `[…]`")
    };
    let wrong = || {
        error(
            field.value.sp(),
            format!("the rotor's `{}` is {shape}", field.name),
        )
    };
    match (&field.value, n) {
        (Expr::Name(i), 1) => Ok(vec![i]),
        (Expr::List { items, .. }, n) if n > 1 && items.len() == n => items
            .iter()
            .map(|e| match e {
                Expr::Name(i) => Ok(i),
                _ => Err(wrong()),
            })
            .collect(),
        _ => Err(wrong()),
    }
}

/// Pass 1: the flapping coordinates and rates a rotor declares.
pub(super) fn declare(c: &mut Checker, item: usize, fields: &[Field]) {
    for f in fields {
        let declares = FIELDS.iter().any(|x| x.1 == Role::New && f.name == x.0);
        if declares {
            if let Ok(ns) = names(f, 3) {
                for n in ns {
                    c.declare(n, Kind::Flapping, item);
                }
            }
        }
    }
}

/// Pass 2: resolves a rotor's fields; `None` after reporting its errors.
pub(super) fn check(c: &mut Checker, name: &Ident, fields: &[Field]) -> Option<ir::Rotor> {
    let mut params: [Option<String>; 7] = Default::default();
    let mut inputs: [Option<String>; 12] = Default::default();
    let mut new: [Option<String>; 6] = Default::default();
    let mut seen: Vec<&str> = Vec::new();
    let mut ok = true;
    for f in fields {
        let key = f.name.to_string();
        let Some(&(fname, role, n, at)) = FIELDS.iter().find(|x| x.0 == key) else {
            c.push(err_at(
                f.name.span(),
                format!("unknown rotor field `{key}`: a rotor has {}", field_list()),
            ));
            ok = false;
            continue;
        };
        if seen.contains(&fname) {
            c.push(err_at(
                f.name.span(),
                format!("the rotor's `{fname}` is given twice: keep one"),
            ));
            ok = false;
            continue;
        }
        seen.push(fname);
        let ns = match names(f, n) {
            Ok(ns) => ns,
            Err(e) => {
                c.push(e);
                ok = false;
                continue;
            }
        };
        for (k, id) in ns.into_iter().enumerate() {
            let s = id.to_string();
            let want = match role {
                Role::New => {
                    new[at + k] = Some(s);
                    continue;
                }
                Role::Parameter => ScalarKind::Parameter,
                Role::Input => ScalarKind::Input,
            };
            match c.lookup(
                id,
                if want == ScalarKind::Parameter {
                    "parameter"
                } else {
                    "input"
                },
                false,
            ) {
                Some((Kind::Scalar(kind, _), _)) if kind == want => {
                    if want == ScalarKind::Parameter {
                        params[at + k] = Some(s);
                    } else {
                        inputs[at + k] = Some(s);
                    }
                }
                Some((kind, _)) => {
                    c.push(err_at(
                        id.span(),
                        format!(
                            "`{s}` is {}: the rotor's `{fname}` names {} (declare it with `{}`)",
                            kind_name(kind),
                            kind_name(Kind::Scalar(want, 0)),
                            if want == ScalarKind::Parameter {
                                "parameter"
                            } else {
                                "input"
                            },
                        ),
                    ));
                    ok = false;
                }
                None => ok = false,
            }
        }
    }
    let missing: Vec<String> = FIELDS
        .iter()
        .filter(|x| !seen.contains(&x.0))
        .map(|x| format!("`{}`", x.0))
        .collect();
    if !missing.is_empty() {
        c.push(err_at(
            name.span(),
            format!(
                "rotor `{name}` lacks {}: a rotor gives every one of {}",
                missing.join(", "),
                field_list()
            ),
        ));
        return None;
    }
    if !ok {
        return None;
    }
    let take = |v: &[Option<String>]| {
        v.iter()
            .map(|x| x.clone().unwrap_or_default())
            .collect::<Vec<_>>()
    };
    let (p, i, fl) = (take(&params), take(&inputs), take(&new));
    Some(ir::Rotor {
        name: name.to_string(),
        params: p.try_into().ok()?,
        inputs: i.try_into().ok()?,
        flapping: fl.try_into().ok()?,
    })
}
