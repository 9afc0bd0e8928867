//! The `rotor` item: a rotor component whose tip-path-plane flapping and
//! hub loads the generator derives by harmonic balance
//! (`kanegen::rotor::component`). Each field names the declaration's
//! parameters or inputs (resolved here, spanned on the field's value), and
//! `flapping` / `rates` declare the rotor's flapping coordinates and their
//! rates (pass 1, [`declare`]). A rotor with a `hub` is mounted on the
//! vehicle ([`check_mounted`], `kanegen::rotor::mounted`): its fields are
//! scalar expressions, and the quantities it declares (flapping, inflow,
//! advance ratios, loads) are scalars the vehicle's loads and outputs name.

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
    super::CodeList(&FIELDS.map(|f| f.0)).to_string()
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
    if mounted(fields) {
        declare_mounted(c, item, fields);
        return;
    }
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
    let mut seen: Vec<String> = Vec::new();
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
        if !first_time(c, f, &mut seen) {
            ok = false;
            continue;
        }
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
    if let Some(missing) = missing(FIELDS.map(|f| f.0), &seen) {
        c.push(err_at(
            name.span(),
            format!(
                "rotor `{name}` lacks {missing}: a rotor gives every one of {}",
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

/// The fields of `all` not among those `seen`, as a code list; `None` if
/// each was given.
fn missing(all: impl IntoIterator<Item = &'static str>, seen: &[String]) -> Option<String> {
    let missing: Vec<&str> = all
        .into_iter()
        .filter(|x| !seen.iter().any(|s| s == x))
        .collect();
    (!missing.is_empty()).then(|| super::CodeList(&missing).to_string())
}

/// Whether a field is given for the first time (reports a repeat).
fn first_time(c: &mut Checker, f: &Field, seen: &mut Vec<String>) -> bool {
    let key = f.name.to_string();
    if seen.contains(&key) {
        c.push(err_at(
            f.name.span(),
            format!("the rotor's `{key}` is given twice: keep one"),
        ));
        return false;
    }
    seen.push(key);
    true
}

/// Whether a rotor's fields mount it on the vehicle (it has a `hub`).
pub(super) fn mounted(fields: &[Field]) -> bool {
    fields.iter().any(|f| f.name == "hub")
}

/// The fields of a mounted rotor: the hub point and shaft frame, the
/// scalar expressions of [`ir::MOUNT_SCALARS`], the Newton steps and the
/// names of [`ir::MOUNT_NAMES`].
fn mounted_fields() -> Vec<&'static str> {
    let mut v = vec!["hub", "shaft"];
    v.extend(ir::MOUNT_SCALARS);
    v.push("inflow_steps");
    v.extend(ir::MOUNT_NAMES.iter().map(|x| x.0));
    v
}

/// Pass 1 of a mounted rotor: its quantities are scalars the vehicle's
/// loads and outputs may name.
fn declare_mounted(c: &mut Checker, item: usize, fields: &[Field]) {
    for f in fields {
        if let Some(&(_, n)) = ir::MOUNT_NAMES.iter().find(|x| f.name == x.0) {
            if let Ok(ns) = names(f, n) {
                for id in ns {
                    let d = crate::ast::Decl {
                        name: id.clone(),
                        unit: None,
                    };
                    c.new_scalar(ScalarKind::Rotor, &d, item);
                }
            }
        }
    }
}

/// Pass 2 of a mounted rotor; `None` after reporting its errors.
pub(super) fn check_mounted(c: &mut Checker, name: &Ident, fields: &[Field]) -> Option<ir::Mount> {
    let allowed = mounted_fields();
    let late = super::Phase::Late;
    let mut seen: Vec<String> = Vec::new();
    let (mut hub, mut shaft, mut steps) = (None, None, None);
    let mut scalars: Vec<Option<Vec<ir::S>>> = vec![None; ir::MOUNT_SCALARS.len()];
    let mut declared: Vec<Option<Vec<String>>> = vec![None; ir::MOUNT_NAMES.len()];
    let mut ok = true;
    for f in fields {
        let key = f.name.to_string();
        if !allowed.contains(&key.as_str()) {
            c.push(err_at(
                f.name.span(),
                format!(
                    "unknown field `{key}` of a rotor with a `hub` (mounted on the vehicle): it has {}",
                    super::CodeList(&allowed)
                ),
            ));
            ok = false;
            continue;
        }
        if !first_time(c, f, &mut seen) {
            ok = false;
            continue;
        }
        let one_name = |c: &mut Checker| match &f.value {
            Expr::Name(i) => Some(i.clone()),
            _ => {
                c.push(error(
                    f.value.sp(),
                    format!("the rotor's `{key}` is one name"),
                ));
                None
            }
        };
        match key.as_str() {
            "hub" => hub = one_name(c).and_then(|i| c.point(&i, late)),
            "shaft" => shaft = one_name(c).and_then(|i| c.frame(&i, late)),
            "inflow_steps" => match &f.value {
                Expr::Int(v, _) if (1..=50).contains(v) => steps = usize::try_from(*v).ok(),
                _ => c.push(error(
                    f.value.sp(),
                    "the rotor's `inflow_steps` is an integer from 1 to 50 (the Newton steps of the momentum inflow)",
                )),
            },
            k => {
                if let Some(at) = ir::MOUNT_SCALARS.iter().position(|x| *x == k) {
                    scalars[at] = if k == "cyclic" {
                        match &f.value {
                            Expr::List { items, .. } if items.len() == 2 => items
                                .iter()
                                .map(|e| c.scalar(e, late))
                                .collect::<Option<Vec<_>>>(),
                            _ => {
                                c.push(error(
                                    f.value.sp(),
                                    "the rotor's `cyclic` is a list of two scalars `[A1s, B1s]`",
                                ));
                                None
                            }
                        }
                    } else {
                        c.scalar(&f.value, late).map(|s| vec![s])
                    };
                } else if let Some(at) = ir::MOUNT_NAMES.iter().position(|x| x.0 == k) {
                    declared[at] = names(f, ir::MOUNT_NAMES[at].1)
                        .ok()
                        .map(|ns| ns.iter().map(|i| i.to_string()).collect());
                }
            }
        }
    }
    if let Some(missing) = missing(allowed, &seen) {
        c.push(err_at(
            name.span(),
            format!("rotor `{name}` (mounted: it has a `hub`) lacks {missing}"),
        ));
        return None;
    }
    let scalars: Vec<ir::S> = scalars.into_iter().collect::<Option<Vec<_>>>()?.concat();
    let names: Vec<String> = declared.into_iter().collect::<Option<Vec<_>>>()?.concat();
    if !ok {
        return None;
    }
    Some(ir::Mount {
        name: name.to_string(),
        hub: hub?,
        shaft: shaft?,
        scalars,
        inflow_steps: steps?,
        names,
    })
}
