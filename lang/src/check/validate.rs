//! Validation at the source: what the declaration's literal values and
//! structure already decide. A literal mass is positive; an inertia's
//! matrix is symmetric (the same expression, or the same number, on both
//! sides of the diagonal); its literal diagonal (principal or not) is
//! non-negative (zero: a slender rod's axis) and satisfies the triangle inequality; and the kinematic map
//! from the speeds to q̇ is structurally invertible (every speed appears in
//! some kinematic equation, and the equations can be matched one to one
//! with the speeds they contain; with more coordinates than speeds, each
//! speed to an equation of its own).

use super::items::Statements;
use super::names::Declared;
use super::{err_at, error, Checker, Kind};
use crate::ast::{Expr, Sp};
use crate::ir::{Func, Matrix, ScalarKind, S, V};

/// The value of a scalar made of literals, π and baked parameters only.
fn value(c: &Checker, s: &S) -> Option<f64> {
    let bin = |a: &S, b: &S, f: fn(f64, f64) -> f64| Some(f(value(c, a)?, value(c, b)?));
    match s {
        S::Int(v) => Some(*v as f64),
        S::Float(v) => Some(*v),
        S::Pi => Some(std::f64::consts::PI),
        S::Var(slot) => c.baked.get(slot).copied(),
        S::Neg(a) => value(c, a).map(|v| -v),
        S::Add(a, b) => bin(a, b, |x, y| x + y),
        S::Sub(a, b) => bin(a, b, |x, y| x - y),
        S::Mul(a, b) => bin(a, b, |x, y| x * y),
        S::Div(a, b) => bin(a, b, |x, y| x / y),
        S::Pow(a, b) => bin(a, b, f64::powf),
        S::Atan2(a, b) => bin(a, b, f64::atan2),
        S::Powi(a, k) => Some(value(c, a)?.powi(i32::try_from(*k).ok()?)),
        S::Call(f, a) => {
            let x = value(c, a)?;
            Some(match f {
                Func::Sin => x.sin(),
                Func::Cos => x.cos(),
                Func::Tan => x.tan(),
                Func::Atan => x.atan(),
                Func::Exp => x.exp(),
                Func::Ln => x.ln(),
                Func::Sqrt => x.sqrt(),
                Func::Abs => x.abs(),
                Func::Sign => {
                    if x > 0.0 {
                        1.0
                    } else if x < 0.0 {
                        -1.0
                    } else {
                        0.0
                    }
                }
            })
        }
        S::Time | S::Dot(..) => None,
    }
    .filter(|v: &f64| !v.is_nan())
}

/// A literal mass is positive (and finite).
pub(super) fn mass(c: &mut Checker, e: &Expr, m: &S) -> bool {
    match value(c, m) {
        Some(v) if !(v > 0.0 && v.is_finite()) => {
            c.push(error(
                e.sp(),
                format!("a mass is positive: this one is {v}"),
            ));
            false
        }
        _ => true,
    }
}

/// The expression of the (i, j) component of a written inertia, if it can
/// be found (for the error's span).
fn component(e: &Expr, i: usize, j: usize) -> Option<Sp> {
    match e {
        Expr::In(inner, _) | Expr::Paren(_, inner) => component(inner, i, j),
        Expr::List { items, .. } => match items.get(i)? {
            Expr::List { items, .. } => items.get(j).map(Expr::sp),
            _ => None,
        },
        Expr::Call { func, args, .. } if (func == "diag" || func == "inertia") && i == j => {
            args.get(i).map(Expr::sp)
        }
        _ => None,
    }
}

/// Two scalars that are the same: equal values if both are literal,
/// otherwise the same expression.
fn same(c: &Checker, a: &S, b: &S) -> bool {
    if let (Some(x), Some(y)) = (value(c, a), value(c, b)) {
        return x == y || (x - y).abs() <= 1e-12 * x.abs().max(y.abs());
    }
    same_s(a, b)
}

fn same_s(a: &S, b: &S) -> bool {
    match (a, b) {
        (S::Int(x), S::Int(y)) => x == y,
        (S::Float(x), S::Float(y)) => x.to_bits() == y.to_bits(),
        (S::Var(x), S::Var(y)) => x == y,
        (S::Pi, S::Pi) | (S::Time, S::Time) => true,
        (S::Neg(x), S::Neg(y)) => same_s(x, y),
        (S::Add(a, b), S::Add(x, y))
        | (S::Sub(a, b), S::Sub(x, y))
        | (S::Mul(a, b), S::Mul(x, y))
        | (S::Div(a, b), S::Div(x, y))
        | (S::Pow(a, b), S::Pow(x, y))
        | (S::Atan2(a, b), S::Atan2(x, y)) => same_s(a, x) && same_s(b, y),
        (S::Powi(a, k), S::Powi(x, l)) => k == l && same_s(a, x),
        (S::Call(f, a), S::Call(g, x)) => f == g && same_s(a, x),
        (S::Dot(a, b), S::Dot(x, y)) => same_v(a, x) && same_v(b, y),
        _ => false,
    }
}

fn same_v(a: &V, b: &V) -> bool {
    match (a, b) {
        (V::Components(f, a), V::Components(g, b)) => {
            f == g && a.iter().zip(b.iter()).all(|(x, y)| same_s(x, y))
        }
        (V::Unit(f, a), V::Unit(g, b)) => f == g && a == b,
        (V::Velocity(x), V::Velocity(y))
        | (V::AngularVelocity(x), V::AngularVelocity(y))
        | (V::Position(x), V::Position(y)) => x == y,
        (V::Zero, V::Zero) => true,
        (V::Cross(a, b), V::Cross(x, y))
        | (V::Add(a, b), V::Add(x, y))
        | (V::Sub(a, b), V::Sub(x, y)) => same_v(a, x) && same_v(b, y),
        (V::Neg(a), V::Neg(x)) => same_v(a, x),
        (V::Scale(k, a), V::Scale(l, x)) => same_s(k, l) && same_v(a, x),
        _ => false,
    }
}

const AXES: [&str; 3] = ["x", "y", "z"];

/// An inertia is symmetric; its literal diagonal is non-negative and satisfies
/// the triangle inequality (true of the inertia about any point, in any
/// basis: I_xx + I_yy ≥ I_zz and its permutations).
pub(super) fn inertia(c: &mut Checker, e: &Expr, m: &Matrix) -> bool {
    let mut ok = true;
    for (i, j) in [(0, 1), (0, 2), (1, 2)] {
        let (Some(a), Some(b)) = (
            m.get(i).and_then(|r| r.get(j)),
            m.get(j).and_then(|r| r.get(i)),
        ) else {
            continue;
        };
        if !same(c, a, b) {
            let sp = component(e, j, i).unwrap_or_else(|| e.sp());
            c.push(error(
                sp,
                format!(
                    "an inertia is symmetric, but component ({}, {}) is not the same as ({}, {}): write the \
                     same product of inertia on both sides of the diagonal",
                    AXES[j], AXES[i], AXES[i], AXES[j]
                ),
            ));
            ok = false;
        }
    }
    let diag: Vec<Option<f64>> = (0..3)
        .map(|k| m.get(k).and_then(|r| r.get(k)).and_then(|s| value(c, s)))
        .collect();
    for (k, d) in diag.iter().enumerate() {
        if let Some(v) = d {
            // zero is a slender rod's moment about its axis
            if !(*v >= 0.0 && v.is_finite()) {
                let sp = component(e, k, k).unwrap_or_else(|| e.sp());
                let axis = AXES[k];
                c.push(error(
                    sp,
                    format!("a moment of inertia is never negative: I{axis}{axis} is {v}"),
                ));
                ok = false;
            }
        }
    }
    if let [Some(a), Some(b), Some(z)] = diag[..] {
        if ok {
            for (k, (x, y, w)) in [(b, z, a), (a, z, b), (a, b, z)].into_iter().enumerate() {
                if x + y < w * (1.0 - 1e-12) {
                    let axis = AXES[k];
                    let others: Vec<&str> = AXES.iter().copied().filter(|o| *o != axis).collect();
                    let (p, q) = (others[0], others[1]);
                    c.push(error(
                        component(e, k, k).unwrap_or_else(|| e.sp()),
                        format!(
                            "these moments of inertia violate the triangle inequality: I{axis}{axis} = {w} \
                             exceeds I{p}{p} + I{q}{q} = {}, which no mass distribution has",
                            x + y
                        ),
                    ));
                    ok = false;
                }
            }
        }
    }
    ok
}

/// The speed slots a scalar names; `None` if it names a derived or declared
/// velocity (whose speeds are not visible here: it may contain any).
fn speeds_in(c: &Checker, s: &S, out: &mut Vec<usize>) -> Option<()> {
    match s {
        S::Var(slot) => {
            if c.is_speed(*slot) && !out.contains(slot) {
                out.push(*slot);
            }
            Some(())
        }
        S::Int(_) | S::Float(_) | S::Pi | S::Time => Some(()),
        S::Neg(a) | S::Powi(a, _) | S::Call(_, a) => speeds_in(c, a, out),
        S::Add(a, b)
        | S::Sub(a, b)
        | S::Mul(a, b)
        | S::Div(a, b)
        | S::Pow(a, b)
        | S::Atan2(a, b) => {
            speeds_in(c, a, out)?;
            speeds_in(c, b, out)
        }
        S::Dot(a, b) => {
            speeds_in_v(c, a, out)?;
            speeds_in_v(c, b, out)
        }
    }
}

fn speeds_in_v(c: &Checker, v: &V, out: &mut Vec<usize>) -> Option<()> {
    match v {
        V::Components(_, t) => t.iter().try_for_each(|s| speeds_in(c, s, out)),
        V::Unit(..) | V::Zero | V::Position(_) => Some(()),
        V::Velocity(_) | V::AngularVelocity(_) => None,
        V::Cross(a, b) | V::Add(a, b) | V::Sub(a, b) => {
            speeds_in_v(c, a, out)?;
            speeds_in_v(c, b, out)
        }
        V::Neg(a) => speeds_in_v(c, a, out),
        V::Scale(k, a) => {
            speeds_in(c, k, out)?;
            speeds_in_v(c, a, out)
        }
    }
}

/// Augmenting path for equation `e` (Kuhn's bipartite matching).
fn augment(e: usize, adj: &[Vec<usize>], owner: &mut [Option<usize>], seen: &mut [bool]) -> bool {
    for &u in adj.get(e).map_or(&[][..], Vec::as_slice) {
        if seen.get(u).copied().unwrap_or(true) {
            continue;
        }
        if let Some(s) = seen.get_mut(u) {
            *s = true;
        }
        let free = match owner.get(u).copied().flatten() {
            None => true,
            Some(other) => augment(other, adj, owner, seen),
        };
        if free {
            if let Some(o) = owner.get_mut(u) {
                *o = Some(e);
            }
            return true;
        }
    }
    false
}

/// With more coordinates than speeds: every speed can be matched to an
/// equation of its own (the map u → q̇ has full column rank structurally).
fn speeds_matched(c: &mut Checker, d: &Declared<'_>, adj: &[Vec<usize>]) {
    // speed → the equations that contain it
    let by_speed: Vec<Vec<usize>> = (0..d.speeds.len())
        .map(|k| {
            adj.iter()
                .enumerate()
                .filter(|(_, row)| row.contains(&k))
                .map(|(e, _)| e)
                .collect()
        })
        .collect();
    let mut owner: Vec<Option<usize>> = vec![None; adj.len()];
    for (k, x) in d.speeds.iter().enumerate() {
        let mut seen = vec![false; adj.len()];
        if !augment(k, &by_speed, &mut owner, &mut seen) {
            c.push(err_at(
                x.name.span(),
                format!(
                    "the kinematic equations are structurally singular: speed `{}` appears only in \
                     equations that other speeds already need, so the speeds cannot be recovered from \
                     the coordinates' rates: give `{}` a kinematic equation of its own",
                    x.name, x.name
                ),
            ));
            return;
        }
    }
}

/// The kinematic map u → q̇ is structurally invertible: each speed appears
/// in some kinematic equation, and the equations and speeds can be matched
/// one to one (a structurally singular map gives an identically zero pivot
/// in the derivation, and kernels that can never succeed).
pub(super) fn kinematic_map(c: &mut Checker, d: &Declared<'_>, st: &Statements<'_>) {
    let nq = d.coordinates.len();
    if d.speeds.len() > nq || st.kin.iter().take(nq).any(Option::is_none) {
        return; // reported by the counts
    }
    let speed_slots: Vec<usize> = d
        .speeds
        .iter()
        .filter_map(|x| match c.names.get(&(false, x.name.to_string())) {
            Some(e) => match e.kind {
                Kind::Scalar(ScalarKind::Speed, s) => Some(s),
                _ => None,
            },
            None => None,
        })
        .collect();
    if speed_slots.len() != d.speeds.len() {
        return; // a name error, reported
    }
    let mut adj: Vec<Vec<usize>> = Vec::new();
    for rate in st.kin.iter().take(nq).flatten() {
        let mut found = Vec::new();
        let row = match speeds_in(c, rate, &mut found) {
            Some(()) => found
                .iter()
                .filter_map(|s| speed_slots.iter().position(|x| x == s))
                .collect(),
            None => (0..speed_slots.len()).collect(), // undecidable here: may hold any
        };
        adj.push(row);
    }
    let mut absent = false;
    for (k, x) in d.speeds.iter().enumerate() {
        if !adj.iter().any(|row| row.contains(&k)) {
            c.push(err_at(
                x.name.span(),
                format!(
                    "speed `{}` appears in no kinematic equation, so the map from the speeds to the \
                     coordinates' rates is singular (its pivot would be identically zero): use `{}` in \
                     `kinematics {{ … }}`",
                    x.name, x.name
                ),
            ));
            absent = true;
        }
    }
    if absent {
        return;
    }
    if d.speeds.len() < nq {
        speeds_matched(c, d, &adj);
        return;
    }
    let mut owner: Vec<Option<usize>> = vec![None; d.speeds.len()];
    for e in 0..adj.len() {
        let mut seen = vec![false; d.speeds.len()];
        if !augment(e, &adj, &mut owner, &mut seen) {
            let coordinate = d.coordinates.get(e).map(|x| &x.name);
            let Some(q) = coordinate else { continue };
            let speeds: Vec<String> = adj
                .get(e)
                .map(|r| {
                    r.iter()
                        .filter_map(|k| d.speeds.get(*k).map(|x| format!("`{}`", x.name)))
                        .collect()
                })
                .unwrap_or_default();
            let span = st
                .kin_first
                .get(e)
                .copied()
                .flatten()
                .unwrap_or_else(|| q.span());
            c.push(err_at(
                span,
                format!(
                    "the kinematic equations are structurally singular: `dot({q})` uses only speeds \
                     ({}) that other equations already need, so the map from the speeds to the \
                     coordinates' rates cannot be inverted: give each coordinate's rate its own speed",
                    if speeds.is_empty() {
                        String::from("none")
                    } else {
                        speeds.join(", ")
                    }
                ),
            ));
            return;
        }
    }
}
