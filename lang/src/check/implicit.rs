//! The `implicit` item: an algebraic unknown solved by a declared number of
//! Newton steps (`kanegen::newton`). Inside its `residual` the name is the
//! unknown; everywhere else (kinematics, loads, outputs) it is the last
//! Newton iterate. The `start` may not name the unknown, and the residual
//! must.

use super::{err_at, error, Checker, Kind, Phase};
use crate::ast::{Expr, Field};
use crate::ir::{self, ScalarKind};
use proc_macro2::Ident;

const FIELDS: [&str; 3] = ["residual", "start", "steps"];

/// Pass 2: an `implicit` item's fields; `None` after reporting its errors.
pub(super) fn check(c: &mut Checker, name: &Ident, fields: &[Field]) -> Option<ir::Implicit> {
    let slot = match c.lookup(name, "an implicit unknown", false) {
        Some((Kind::Scalar(ScalarKind::Implicit, slot), _)) => slot,
        _ => return None,
    };
    let (mut residual, mut start, mut steps) = (None, None, None);
    let mut ok = true;
    for f in fields {
        let key = f.name.to_string();
        match key.as_str() {
            "residual" | "start"
                if (if key == "residual" { &residual } else { &start }).is_some() =>
            {
                c.push(err_at(
                    f.name.span(),
                    format!("`{key}` is given twice: keep one"),
                ));
                ok = false;
            }
            "residual" => residual = c.scalar(&f.value, Phase::Late),
            "start" => {
                start = c.scalar(&f.value, Phase::Late);
                if start.as_ref().is_some_and(|s| s.uses(slot)) {
                    c.push(error(
                        f.value.sp(),
                        format!("the start of `{name}` names `{name}`: start from a value free of the unknown"),
                    ));
                    ok = false;
                }
            }
            "steps" => {
                match &f.value {
                    Expr::Int(v, _) if (1..=50).contains(v) => steps = usize::try_from(*v).ok(),
                    _ => {
                        c.push(error(
                        f.value.sp(),
                        format!("the `steps` of `{name}` is an integer from 1 to 50 (the Newton steps)"),
                    ));
                        ok = false;
                    }
                }
            }
            _ => {
                c.push(err_at(
                    f.name.span(),
                    format!("unknown field `{key}` of `implicit {name}`: it has `residual`, `start`, `steps`"),
                ));
                ok = false;
            }
        }
    }
    let given = [residual.is_some(), start.is_some(), steps.is_some()];
    let missing: Vec<String> = FIELDS
        .iter()
        .zip(given)
        .filter(|(_, g)| !g)
        .map(|(f, _)| format!("`{f}`"))
        .collect();
    if !missing.is_empty() && ok {
        c.push(err_at(
            name.span(),
            format!(
                "`implicit {name}` lacks {}: give `residual`, `start` and `steps`",
                missing.join(", ")
            ),
        ));
        return None;
    }
    let residual = residual?;
    if !residual.uses(slot) {
        c.push(err_at(
            name.span(),
            format!("the residual of `{name}` does not name `{name}`: nothing to solve for"),
        ));
        return None;
    }
    if !ok {
        return None;
    }
    Some(ir::Implicit {
        slot,
        residual,
        start: start?,
        steps: steps?,
    })
}
