//! The `kinematics { … }` block (phase 3): `dot(q) = rate;` for one
//! coordinate or first-order state, and two shorthands giving three
//! coordinates their rates at once, expanded here into exactly the
//! equations they stand for:
//!
//! - `dot([x, y, z]) = v in F;` — the components of a vector in a frame's
//!   basis: `dot(x) = dot(v, F.x);`, `dot(y) = dot(v, F.y);`,
//!   `dot(z) = dot(v, F.z);` (the position rates of an aircraft's mass
//!   centre, `v` = `velocity(G)`, `F` = `N`); with `v` a component list
//!   `[a, b, c] in F` the rates are `a`, `b`, `c`;
//! - `dot([phi, theta, psi]) = euler_rates(B);` — the angle rates of a
//!   three-angle `sequence` frame from the body rates it declares (`with
//!   angular velocity [p, q, r]`), [`euler_rates`]: the inverse of the
//!   frame's kinematics, derived for every sequence of three rotations
//!   (the six Tait–Bryan and the six proper Euler ones).

use super::items::Statements;
use super::names::Declared;
use super::{err_at, error, kind_name, Checker, Kind, Phase};
use crate::ast::{Expr, FrameDef, KinEq, Sp};
use crate::ir::{Axis, Func, ScalarKind, S, V};
use proc_macro2::Span;
use syn::Ident;

impl Statements<'_> {
    pub(super) fn kinematics(&mut self, c: &mut Checker, d: &Declared<'_>, eqs: &[KinEq]) {
        for eq in eqs {
            let target = match &eq.lhs {
                Expr::Call { func, args, .. } if func == "dot" => args.as_slice(),
                _ => &[],
            };
            match target {
                [Expr::List { sp, items }] => {
                    self.three_at_once(c, d, *sp, items, &eq.rhs);
                    continue;
                }
                [Expr::Name(id)] => {
                    let rate = c.scalar(&eq.rhs, Phase::Kinematics);
                    self.rate(c, d, id, rate, false);
                }
                _ => {
                    // the rate's own mistakes too
                    let _ = c.scalar(&eq.rhs, Phase::Kinematics);
                    c.push(error(
                        eq.lhs.sp(),
                        "the left-hand side of a kinematic equation is `dot(q)` for a coordinate q \
                         (or `dot([a, b, c])` for three, `= v in F` or `= euler_rates(B)`)",
                    ));
                }
            }
        }
    }

    /// Sets the rate of the coordinate or state `id` (`None`: its rate has
    /// a mistake, reported; it still counts as given). `listed`: from a
    /// `dot([…]) = …` shorthand.
    fn rate(
        &mut self,
        c: &mut Checker,
        d: &Declared<'_>,
        id: &Ident,
        rate: Option<S>,
        listed: bool,
    ) {
        let Some((kind, _)) = c.lookup(id, "a coordinate or state", false) else {
            return;
        };
        let index = match kind {
            Kind::Scalar(ScalarKind::Coordinate, _) => {
                d.coordinates.iter().position(|x| x.name == *id)
            }
            Kind::Scalar(ScalarKind::State, _) => d
                .states
                .iter()
                .position(|x| x.name == *id)
                .map(|k| d.coordinates.len() + k),
            _ => {
                c.push(err_at(
                    id.span(),
                    format!(
                        "`{id}` is {}, not a coordinate: kinematic equations give `dot(q)` of the \
                         coordinates (declare it in `coordinates`)",
                        kind_name(kind)
                    ),
                ));
                return;
            }
        };
        let Some(index) = index else {
            return;
        };
        if let Some(Some(_)) = self.kin_first.get(index) {
            let shorthand = listed || self.kin_listed.get(index).copied().unwrap_or(false);
            let msg = match self.kin_given.get(index).cloned().flatten() {
                Some(f) => format!(
                    "`{id}` is an Euler parameter of the quaternion frame `{f}`, whose rates \
                     (½ e ⊗ ω) are derived: remove this equation"
                ),
                None if index >= d.coordinates.len() => format!(
                    "a second equation for the state `{id}`: each first-order state has exactly \
                     one `dot({id}) = …;` (remove one)"
                ),
                None if shorthand => format!(
                    "a second kinematic equation for `{id}`: each coordinate has exactly one, and \
                     `dot([…]) = …` gives one to every coordinate it lists (remove `{id}` from one \
                     of them)"
                ),
                None => format!(
                    "a second kinematic equation for `{id}`: each coordinate has exactly one"
                ),
            };
            c.push(err_at(id.span(), msg));
            return;
        }
        if let Some(slot) = self.kin_first.get_mut(index) {
            *slot = Some(id.span());
        }
        if let Some(slot) = self.kin_listed.get_mut(index) {
            *slot = listed;
        }
        if let (Some(slot), Some(rate)) = (self.kin.get_mut(index), rate) {
            *slot = Some(rate);
        }
    }

    /// `dot([a, b, c]) = v in F;` or `dot([a, b, c]) = euler_rates(B);`.
    fn three_at_once(
        &mut self,
        c: &mut Checker,
        d: &Declared<'_>,
        sp: Sp,
        items: &[Expr],
        rhs: &Expr,
    ) {
        let mut names = Vec::with_capacity(items.len());
        for e in items {
            match e {
                Expr::Name(id) => names.push(id),
                _ => c.push(error(
                    e.sp(),
                    "`dot([a, b, c])` lists coordinates by their names",
                )),
            }
        }
        let rates = match rhs {
            Expr::Call { func, args, close } if func == "euler_rates" => {
                euler_call(c, d, (sp, items.len()), &mut names, func, args, *close)
            }
            Expr::In(inner, f) => components(c, (sp, items.len()), rhs, inner, f),
            _ => {
                let _ = c.infer(rhs, Phase::Kinematics);
                c.push(error(
                    rhs.sp(),
                    "`dot([a, b, c]) = …` gives three rates at once: the components of a vector \
                     in a frame's basis, `v in F` (`velocity(G) in N`: `dot(a) = dot(v, F.x)`, …), \
                     or the angle rates of a `sequence` frame, `euler_rates(B)`",
                ));
                None
            }
        };
        // the listed coordinates count as given even after a mistake (no
        // cascade of "no kinematic equation")
        let mut rates = rates.map(Vec::from).unwrap_or_default().into_iter();
        for id in names {
            let rate = rates.next();
            self.rate(c, d, id, rate, true);
        }
    }
}

/// The rates of `dot([a, b, c]) = v in F;`: `dot(v, F.x)`, `dot(v, F.y)`,
/// `dot(v, F.z)` (or `a`, `b`, `c` of a component list `[a, b, c] in F`),
/// in the listed order (`sp` the list's brackets, `listed` how many
/// elements it holds); `None` after a mistake.
fn components(
    c: &mut Checker,
    (sp, listed): (Sp, usize),
    rhs: &Expr,
    inner: &Expr,
    f: &Ident,
) -> Option<[S; 3]> {
    let rates = if matches!(inner, Expr::List { .. }) {
        match c.vector(rhs, Phase::Kinematics)? {
            V::Components(_, parts) => Some(*parts),
            _ => None,
        }
    } else {
        let v = c.vector(inner, Phase::Kinematics);
        let frame = c.frame(f, Phase::Kinematics);
        let (v, frame) = (v?, frame?);
        Some(
            [Axis::X, Axis::Y, Axis::Z]
                .map(|a| S::Dot(Box::new(v.clone()), Box::new(V::Unit(frame, a)))),
        )
    };
    if listed != 3 {
        c.push(error(
            sp,
            format!(
                "`dot([…]) = v in {f}` gives the three components of a vector: list three \
                 coordinates, found {listed} (for fewer, write `dot(x) = dot(v, {f}.x);` for each)"
            ),
        ));
        return None;
    }
    rates
}

/// The rates of `dot([…]) = euler_rates(B);`, in the listed order: the
/// listed coordinates must be B's three sequence angles (in any order);
/// `None` after a mistake (and a listed coordinate that is not one of the
/// angles is taken out of `names`, so that it has no second error; `sp`
/// the list's brackets, `listed` how many elements it holds).
fn euler_call(
    c: &mut Checker,
    d: &Declared<'_>,
    (sp, listed): (Sp, usize),
    names: &mut Vec<&Ident>,
    func: &Ident,
    args: &[Expr],
    close: Span,
) -> Option<[S; 3]> {
    let call = Sp {
        lo: func.span(),
        hi: close,
    };
    let [arg] = c.args_n(func, args, close, 1, "euler_rates(B)")? else {
        return None;
    };
    let id = c.name_arg(func, arg, "a frame")?;
    let frame = c.frame(id, Phase::Kinematics)?;
    let spec = frame
        .checked_sub(1)
        .and_then(|k| d.frames.get(k))
        .and_then(|f| f.spec.as_ref());
    let not_a_sequence = |what: &str| {
        err_at(
            id.span(),
            format!(
                "`euler_rates({id})` gives the angle rates of a `sequence` frame, but `{id}` is \
                 {what}: declare it `frame {id} = sequence(P, z psi, y theta, x phi) with angular \
                 velocity [p, q, r];`"
            ),
        )
    };
    let (steps, omega) = match spec.map(|s| (&s.def, &s.omega)) {
        Some((FrameDef::Sequence { steps, .. }, omega)) => (steps, omega),
        Some((FrameDef::Rotate { .. }, _)) => {
            c.push(not_a_sequence(
                "a `rotate` frame (its one angle's rate is an equation of its own, `dot(q) = …`)",
            ));
            return None;
        }
        Some((FrameDef::Dcm { .. }, _)) => {
            c.push(not_a_sequence("a `dcm` frame"));
            return None;
        }
        Some((FrameDef::Quaternion { .. }, _)) => {
            c.push(not_a_sequence(
                "a `quaternion` frame (its Euler parameters' rates are derived: write none)",
            ));
            return None;
        }
        // the inertial frame; a frame without orientation is an error of its own
        None if frame == 0 => {
            c.push(not_a_sequence("the inertial frame"));
            return None;
        }
        None => return None,
    };
    let Some((_, omega)) = omega else {
        c.push(error(
            call,
            format!(
                "`euler_rates({id})` inverts the body rates of `{id}`, but `{id}` declares none: add \
                 `with angular velocity [p, q, r]` (components in `{id}`) to its `sequence`"
            ),
        ));
        return None;
    };
    if steps.len() != 3 {
        c.push(error(
            call,
            format!(
                "`euler_rates({id})` takes a sequence of three rotations, and `{id}`'s has {}",
                steps.len()
            ),
        ));
        return None;
    }
    // the sequence's axes (a wrong one is the frame's error) and angles
    let mut axes = Vec::with_capacity(3);
    let mut angles = Vec::with_capacity(3);
    let mut written = Vec::with_capacity(3);
    for (axis, angle) in steps {
        axes.push(match axis.to_string().as_str() {
            "x" => Axis::X,
            "y" => Axis::Y,
            "z" => Axis::Z,
            _ => return None,
        });
        let coordinate = match angle {
            Expr::Name(a) => d.coordinates.iter().position(|x| x.name == *a).map(|_| a),
            _ => None,
        };
        let Some(a) = coordinate else {
            c.push(error(
                angle.sp(),
                format!(
                    "`euler_rates({id})` gives the rates of `{id}`'s angles, so each is a \
                     coordinate's name (declare it in `coordinates`), not an expression"
                ),
            ));
            return None;
        };
        if written.contains(&a) {
            c.push(err_at(
                a.span(),
                format!(
                    "`{a}` is two of `{id}`'s angles: `euler_rates({id})` needs three distinct \
                     coordinates"
                ),
            ));
            return None;
        }
        let Some(Kind::Scalar(_, slot)) = c.names.get(&(false, a.to_string())).map(|e| e.kind)
        else {
            return None;
        };
        angles.push(S::Var(slot));
        written.push(a);
    }
    let list = format!("`{}`, `{}` and `{}`", written[0], written[1], written[2]);
    // B's body rates, typed again quietly (the frame reports their mistakes)
    let before = c.errors.len();
    let w = c.triple(
        omega,
        Phase::Kinematics,
        "the angular velocity's components",
    );
    c.errors.truncate(before);
    let (axes, angles): ([Axis; 3], [S; 3]) = (axes.try_into().ok()?, angles.try_into().ok()?);
    let Some(rates) = euler_rates(axes, &angles, &*w?) else {
        c.push(error(
            call,
            format!(
                "`{id}`'s sequence turns about the same axis twice in a row, so its three angles \
                 are not independent and have no rates from its body rates: use a sequence whose \
                 consecutive axes differ (`z psi, y theta, x phi`, `z phi, x theta, z psi`, …)"
            ),
        ));
        return None;
    };
    if listed != 3 {
        c.push(error(
            sp,
            format!(
                "`dot([…]) = euler_rates({id})` lists the three angles of `{id}`'s sequence, \
                 {list} (in any order), found {listed}"
            ),
        ));
        return None;
    }
    let mut out = Vec::with_capacity(3);
    names.retain(|n| match written.iter().position(|a| a == n) {
        Some(k) => {
            out.push(rates[k].clone());
            true
        }
        // (a name that is not a coordinate is `rate`'s error)
        None if !d.coordinates.iter().any(|x| x.name == **n) => true,
        None => {
            c.push(err_at(
                n.span(),
                format!(
                    "`{n}` is not an angle of `{id}`'s sequence: `dot([…]) = euler_rates({id})` \
                     lists {list} (in any order)"
                ),
            ));
            false
        }
    });
    out.try_into().ok()
}

fn b(s: S) -> Box<S> {
    Box::new(s)
}

fn add(x: S, y: S) -> S {
    S::Add(b(x), b(y))
}

fn sub(x: S, y: S) -> S {
    S::Sub(b(x), b(y))
}

fn mul(x: S, y: S) -> S {
    S::Mul(b(x), b(y))
}

fn div(x: S, y: S) -> S {
    S::Div(b(x), b(y))
}

fn call(f: Func, x: &S) -> S {
    S::Call(f, b(x.clone()))
}

fn index(a: Axis) -> usize {
    match a {
        Axis::X => 0,
        Axis::Y => 1,
        Axis::Z => 2,
    }
}

/// The angle rates (θ̇₁, θ̇₂, θ̇₃) of a frame B = `sequence(P, a₁ θ₁, a₂ θ₂,
/// a₃ θ₃)` from its angular velocity ω in P, components in B; `None` if
/// two consecutive axes are the same (the angles are then not
/// independent).
///
/// B's angular velocity is ω = θ̇₁ a₁ + θ̇₂ a₂′ + θ̇₃ a₃″, each axis of the
/// frame it turns. With ε = +1 if the axes (i, j, …) are in cyclic order
/// (x → y → z → x), −1 if not, and sₖ, cₖ the sine and cosine of θₖ:
///
/// - Tait–Bryan (i, j, k distinct): ω_i = θ̇₁ c₂c₃ + ε θ̇₂ s₃,
///   ω_j = −ε θ̇₁ c₂s₃ + θ̇₂ c₃, ω_k = ε θ̇₁ s₂ + θ̇₃; so with
///   T = ω_i c₃ − ε ω_j s₃: θ̇₁ = T / c₂, θ̇₂ = ω_j c₃ + ε ω_i s₃,
///   θ̇₃ = ω_k − ε T tan θ₂ (3-2-1, z-y-x, ε = −1: ψ̇ = (q sφ + r cφ)/cθ,
///   θ̇ = q cφ − r sφ, φ̇ = p + (q sφ + r cφ) tan θ);
/// - proper Euler (i, j, i; l the third axis, ε of (i, j, l)):
///   ω_i = θ̇₁ c₂ + θ̇₃, ω_j = θ̇₁ s₂s₃ + θ̇₂ c₃, ω_l = ε (θ̇₁ s₂c₃ − θ̇₂ s₃);
///   so with T = ω_j s₃ + ε ω_l c₃: θ̇₁ = T / s₂, θ̇₂ = ω_j c₃ − ε ω_l s₃,
///   θ̇₃ = ω_i − T c₂ / s₂.
///
/// The expressions are built as they are written above (the 3-2-1 ones
/// as a declaration writes them by hand).
pub(super) fn euler_rates(axes: [Axis; 3], angles: &[S; 3], w: &[S; 3]) -> Option<[S; 3]> {
    let [a1, a2, a3] = axes.map(index);
    if a1 == a2 || a2 == a3 {
        return None;
    }
    let cyclic = a2 == (a1 + 1) % 3;
    let [_, t2, t3] = angles;
    let (s3, c3) = (call(Func::Sin, t3), call(Func::Cos, t3));
    let w = |k: usize| w[k].clone();
    if a1 != a3 {
        // Tait–Bryan: i = a1, j = a2, k = a3
        let (wi, wj, wk) = (w(a1), w(a2), w(a3));
        let tan2 = call(Func::Tan, t2);
        let cos2 = call(Func::Cos, t2);
        Some(if cyclic {
            let t = sub(mul(wi.clone(), c3.clone()), mul(wj.clone(), s3.clone()));
            [
                div(t.clone(), cos2),
                add(mul(wj, c3), mul(wi, s3)),
                sub(wk, mul(t, tan2)),
            ]
        } else {
            let t = add(mul(wj.clone(), s3.clone()), mul(wi.clone(), c3.clone()));
            [
                div(t.clone(), cos2),
                sub(mul(wj, c3), mul(wi, s3)),
                add(wk, mul(t, tan2)),
            ]
        })
    } else {
        // proper Euler: i = a1 = a3, j = a2, l the third axis
        let l = 3 - a1 - a2;
        let (wi, wj, wl) = (w(a1), w(a2), w(l));
        let (sin2, cos2) = (call(Func::Sin, t2), call(Func::Cos, t2));
        let (t, r2) = if cyclic {
            (
                add(mul(wj.clone(), s3.clone()), mul(wl.clone(), c3.clone())),
                sub(mul(wj, c3), mul(wl, s3)),
            )
        } else {
            (
                sub(mul(wj.clone(), s3.clone()), mul(wl.clone(), c3.clone())),
                add(mul(wj, c3), mul(wl, s3)),
            )
        };
        Some([
            div(t.clone(), sin2.clone()),
            r2,
            sub(wi, div(mul(t, cos2), sin2)),
        ])
    }
}
