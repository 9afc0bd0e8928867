//! The counts and uses that need every statement: no more speeds than
//! coordinates, one kinematic equation per coordinate and per first-order
//! state, one dependent speed per constraint, every constraint force and
//! torque applied (each torque on a frame with an auxiliary angular
//! velocity), every auxiliary speed and `let` used, and the required
//! singletons.

use super::items::Statements;
use super::names::Declared;
use super::{err_at, keyword, Checker, Kind};
use crate::ast::{self, Item};
use proc_macro2::Span;
use syn::Ident;

fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}

/// Speeds against coordinates: the kinematic equations give every
/// coordinate's rate from the speeds, so there are at most as many speeds
/// as coordinates (more coordinates than speeds: a quaternion's four
/// Euler parameters and three body rates; a coordinate's rate that uses
/// no speed).
pub(super) fn speed_count(c: &mut Checker, d: &Declared<'_>) {
    let (coordinates, speeds) = (&d.coordinates, &d.speeds);
    if speeds.len() <= coordinates.len() {
        return;
    }
    let msg = format!(
        "{} coordinate{} but {} speed{}: the kinematic equations cannot give the coordinates' \
         rates from more speeds than there are coordinates (the map from the speeds to q̇ would be \
         singular): declare a coordinate per speed, or fewer speeds",
        coordinates.len(),
        plural(coordinates.len()),
        speeds.len(),
        plural(speeds.len()),
    );
    let span = if let Some(extra) = speeds.get(coordinates.len()) {
        Some(extra.name.span())
    } else if let Some(last) = speeds.last() {
        Some(last.name.span())
    } else {
        d.coordinates_kw.map(Ident::span)
    };
    c.push(err_at(span.unwrap_or_else(Span::call_site), msg));
}

/// Everything checked once every statement has been seen.
pub(super) fn every_statement(
    c: &mut Checker,
    d: &Declared<'_>,
    st: &Statements<'_>,
    model: &ast::Model,
) {
    for (x, k) in d.coordinates.iter().zip(&st.kin_first) {
        if k.is_none() {
            c.push(err_at(
                x.name.span(),
                format!(
                    "coordinate `{}` has no kinematic equation: add `dot({}) = …;` to `kinematics {{ … }}`",
                    x.name, x.name
                ),
            ));
        }
    }
    for (k, x) in d.states.iter().enumerate() {
        let missing = st
            .kin_first
            .get(d.coordinates.len() + k)
            .is_some_and(Option::is_none);
        if missing {
            c.push(err_at(
                x.name.span(),
                format!(
                    "state `{}` has no equation: add `dot({}) = …;` (its rate) to `kinematics {{ … }}`",
                    x.name, x.name
                ),
            ));
        }
    }
    for (x, s) in &d.ctorques {
        if !st.applied_ct.iter().any(|(slot, _, _)| slot == s) {
            c.push(err_at(
                x.name.span(),
                format!(
                    "constraint torque `{}` is declared but never applied: add `constraint torque {} \
                     on B: direction;`",
                    x.name, x.name
                ),
            ));
        }
    }
    for &(_, f, span) in &st.applied_ct {
        if !st.has_aux_angular(f) {
            c.push(err_at(
                span,
                "a constraint torque does no work on the real motion, so it shows only through an \
                 auxiliary angular velocity of its frame: add `auxiliary speeds w;` and `auxiliary \
                 angular velocity F += w * direction;` for this frame (or one it is declared from)",
            ));
        }
    }
    dependent_count(c, st);
    for (x, s) in &d.cforces {
        if !st.applied_cf.contains(s) {
            c.push(err_at(
                x.name.span(),
                format!(
                    "constraint force `{}` is declared but never applied: add `constraint force {} on P: \
                     direction;`",
                    x.name, x.name
                ),
            ));
        }
    }
    for (x, s) in &d.aux {
        if !c.aux_used.contains(s) {
            c.push(err_at(
                x.name.span(),
                format!(
                    "auxiliary speed `{}` is declared but never used: add `auxiliary velocity P += {} * \
                     direction;`",
                    x.name, x.name
                ),
            ));
        }
    }
    for item in &model.items {
        if let Item::Let(_, n, _) = item {
            let used = c
                .names
                .get(&(false, n.to_string()))
                .and_then(|e| match e.kind {
                    Kind::Let(slot) => c.lets.get(slot).map(|l| l.1),
                    _ => None,
                })
                .unwrap_or(true);
            if !used {
                c.push(err_at(
                    n.span(),
                    format!("`{n}` is defined but never used: use it in an expression or remove the `let`"),
                ));
            }
        }
    }
    let required =
        "a declaration starts with `name <module>;`, `title \"…\";` and `inertial N, origin O;`";
    // no token is missing: point at the first statement
    let anchor = model.items.first().map_or_else(Span::call_site, keyword);
    if d.name.is_none() {
        c.push(err_at(anchor, format!("missing `name`: {required}")));
    }
    if d.title.is_none() {
        c.push(err_at(anchor, format!("missing `title`: {required}")));
    }
    // a rotor declared alone has no frames (`check::rotor_alone`)
    let rotor = model
        .items
        .iter()
        .any(|it| matches!(it, ast::Item::Rotor { .. }));
    if d.inertial.is_none() && !rotor {
        c.push(err_at(anchor, format!("missing `inertial`: {required}")));
    }
}

/// Dependent speeds against motion and configuration constraints.
fn dependent_count(c: &mut Checker, st: &Statements<'_>) {
    let (dependent, constraints) = (&st.dependent, &st.constraints);
    if dependent.len() == constraints.len() {
        return;
    }
    let msg = format!(
        "{} dependent speed{} for {} constraint{}: name one dependent speed per motion or \
         configuration constraint",
        dependent.len(),
        plural(dependent.len()),
        constraints.len(),
        plural(constraints.len()),
    );
    let span = match (
        dependent.get(constraints.len()),
        st.dependent_kw,
        constraints.first(),
    ) {
        (Some(extra), _, _) => extra.span(),
        (None, Some(kw), _) => kw.span(),
        (None, None, Some(first)) => first.span(),
        (None, None, None) => Span::call_site(),
    };
    let msg = if dependent.is_empty() {
        format!("{msg} (add `dependent speeds …;`)")
    } else {
        msg
    };
    c.push(err_at(span, msg));
}
