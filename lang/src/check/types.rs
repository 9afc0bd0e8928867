//! Typing: every expression inferred as a scalar, a vector, a component
//! list, a matrix or a dyadic, with `let` definitions inlined where they
//! are named, the functions of the language and the phase rules (only
//! declared velocities in the declarations and kinematic equations).

use super::{err_at, error, kind_name, Checker, Kind, Phase};
use crate::ast::{BinOp, Expr, Sp};
use crate::ir::{Func, Matrix, ScalarKind, S, V};
use proc_macro2::Span;
use syn::Ident;

/// The functions of expressions (for messages).
const FUNCTIONS: &str = "sin, cos, tan, atan, atan2(y, x), exp, ln, sqrt, abs, sign, dot(a, b), \
     cross(a, b), velocity(P), angular_velocity(F), position(P), diag(a, b, c) and inertia(Ixx, Iyy, Izz, Ixy, Iyz, Izx)";

/// A typed expression.
pub(super) enum T {
    S(S),
    V(V),
    /// `[a, b, c]` without a frame.
    Triple(Box<[S; 3]>),
    /// `[[…], […], […]]` or `diag(a, b, c)` without a frame.
    Matrix(Matrix),
    /// A matrix `in F`.
    Dyadic(usize, Matrix),
}

pub(super) fn t_name(t: &T) -> &'static str {
    match t {
        T::S(_) => "a scalar",
        T::V(_) => "a vector",
        T::Triple(_) => "a component list without a frame",
        T::Matrix(_) => "a matrix without a frame",
        T::Dyadic(..) => "a matrix",
    }
}

impl Checker {
    // ----- expressions -------------------------------------------------------------

    pub(super) fn scalar(&mut self, e: &Expr, phase: Phase) -> Option<S> {
        let message = match self.infer(e, phase)? {
            T::S(s) => return Some(s),
            T::V(_) => {
                "expected a scalar, found a vector: take a component with `dot(v, F.x)`".into()
            }
            t => format!("expected a scalar, found {}", t_name(&t)),
        };
        self.push(error(e.sp(), message));
        None
    }

    pub(super) fn vector(&mut self, e: &Expr, phase: Phase) -> Option<V> {
        let message: String = match self.infer(e, phase)? {
            T::V(v) => return Some(v),
            T::S(_) => "expected a vector, found a scalar: write a vector as `[a, b, c] in F`, \
                        `k * F.x`, `velocity(P)`, …"
                .into(),
            T::Triple(_) => "a vector's components need their frame: write `[a, b, c] in F`".into(),
            t => format!("expected a vector, found {}", t_name(&t)),
        };
        self.push(error(e.sp(), message));
        None
    }

    /// `[a, b, c]` (components in a frame given by the context).
    pub(super) fn triple(&mut self, e: &Expr, phase: Phase, what: &str) -> Option<Box<[S; 3]>> {
        if let Expr::In(_, f) = e {
            self.push(err_at(
                f.span(),
                format!("{what} are components in the new frame: write `[a, b, c]` without `in`"),
            ));
            return None;
        }
        match self.infer(e, phase)? {
            T::Triple(t) => Some(t),
            t => {
                self.push(error(
                    e.sp(),
                    format!(
                        "{what} are a component list `[a, b, c]`, found {}",
                        t_name(&t)
                    ),
                ));
                None
            }
        }
    }

    pub(super) fn resolve_name(&mut self, id: &Ident, phase: Phase) -> Option<T> {
        let n = id.to_string();
        if n == "pi" {
            return Some(T::S(S::Pi));
        }
        if n == "t" {
            return Some(T::S(S::Time));
        }
        let (kind, _) = self.lookup(id, "a scalar", false)?;
        match kind {
            Kind::Scalar(ScalarKind::Implicit, _) if matches!(phase, Phase::Declarations(_)) => {
                self.push(err_at(
                    id.span(),
                    format!(
                        "`{n}` is an implicit unknown, known only after the frames, points and \
                         bodies: use it in kinematics, loads and outputs"
                    ),
                ));
                None
            }
            Kind::Scalar(ScalarKind::Rotor, _) if phase != Phase::Late => {
                self.push(err_at(
                    id.span(),
                    format!(
                        "`{n}` is a mounted rotor's quantity, known only with the rotor coupled \
                         into the equations: use it in loads and outputs"
                    ),
                ));
                None
            }
            Kind::Scalar(k, slot) => {
                if k == ScalarKind::AuxiliarySpeed && self.in_aux_velocity {
                    self.aux_used.push(slot);
                }
                Some(T::S(S::Var(slot)))
            }
            Kind::SpecifiedRate(slot, k) => Some(T::S(S::Var(slot + usize::from(k)))),
            Kind::Let(slot) => {
                if self.let_stack.contains(&slot) {
                    self.push(err_at(
                        id.span(),
                        format!("`{n}` is defined in terms of itself (directly or through other `let`s)"),
                    ));
                    return None;
                }
                let e = self.lets.get(slot)?.0.clone();
                if let Some(entry) = self.lets.get_mut(slot) {
                    entry.1 = true;
                }
                self.let_stack.push(slot);
                let t = self.infer(&e, phase);
                self.let_stack.pop();
                t
            }
            Kind::SpeedRate => {
                self.push(err_at(
                    id.span(),
                    format!(
                        "`{n}` is the derivative of a speed, an unknown of the equations of motion: it \
                         cannot be used in a declaration"
                    ),
                ));
                None
            }
            Kind::Frame(_) => {
                self.push(err_at(
                    id.span(),
                    format!(
                        "`{n}` is a frame, not a scalar or a vector: use `{n}.x` for a unit vector or \
                         `angular_velocity({n})`"
                    ),
                ));
                None
            }
            Kind::Point(_) => {
                self.push(err_at(
                    id.span(),
                    format!(
                        "`{n}` is a point, not a scalar or a vector: use `position({n})` or `velocity({n})`"
                    ),
                ));
                None
            }
            k => {
                self.push(err_at(
                    id.span(),
                    format!(
                        "`{n}` is {} and cannot be used in an expression",
                        kind_name(k)
                    ),
                ));
                None
            }
        }
    }

    pub(super) fn infer(&mut self, e: &Expr, phase: Phase) -> Option<T> {
        match e {
            Expr::Int(v, _) => Some(T::S(S::Int(*v))),
            Expr::Float(v, _) => Some(T::S(S::Float(*v))),
            Expr::Name(id) => self.resolve_name(id, phase),
            Expr::Paren(_, inner) => self.infer(inner, phase),
            Expr::Neg(op, inner) => match self.infer(inner, phase)? {
                T::S(s) => Some(T::S(S::Neg(Box::new(s)))),
                T::V(v) => Some(T::V(V::Neg(Box::new(v)))),
                t => {
                    self.push(err_at(*op, format!("cannot negate {}", t_name(&t))));
                    None
                }
            },
            Expr::Binary { op, op_span, l, r } => self.binary(*op, *op_span, l, r, phase),
            Expr::Unit(f, a) => {
                let f = self.frame(f, phase);
                let a = self.axis(a);
                Some(T::V(V::Unit(f?, a?)))
            }
            Expr::List { sp, items } => self.list(*sp, items, phase),
            Expr::In(inner, f) => {
                let t = self.infer(inner, phase);
                let f = self.frame(f, phase)?;
                match t? {
                    T::Triple(c) => Some(T::V(V::Components(f, c))),
                    T::Matrix(m) => Some(T::Dyadic(f, m)),
                    t => {
                        self.push(error(
                            inner.sp(),
                            format!(
                                "`in {}` gives the frame of a component list `[a, b, c]` (or of a matrix), \
                                 but this is {}",
                                f_name(e),
                                t_name(&t)
                            ),
                        ));
                        None
                    }
                }
            }
            Expr::Call { func, args, close } => self.call(func, args, *close, phase),
        }
    }

    pub(super) fn list(&mut self, sp: Sp, items: &[Expr], phase: Phase) -> Option<T> {
        let [a, b, c] = items else {
            self.push(error(
                sp,
                format!(
                    "a component list has exactly three elements `[a, b, c]` (a matrix three rows), found {}",
                    items.len()
                ),
            ));
            return None;
        };
        let ts = [
            self.infer(a, phase),
            self.infer(b, phase),
            self.infer(c, phase),
        ];
        let [Some(ta), Some(tb), Some(tc)] = ts else {
            return None;
        };
        match (ta, tb, tc) {
            (T::S(a), T::S(b), T::S(c)) => Some(T::Triple(Box::new([a, b, c]))),
            (T::Triple(a), T::Triple(b), T::Triple(c)) => {
                let [a0, a1, a2] = *a;
                let [b0, b1, b2] = *b;
                let [c0, c1, c2] = *c;
                Some(T::Matrix(Box::new([
                    [a0, a1, a2],
                    [b0, b1, b2],
                    [c0, c1, c2],
                ])))
            }
            (ta, tb, tc) => {
                let bad = [(&ta, a), (&tb, b), (&tc, c)]
                    .into_iter()
                    .find(|(t, _)| !matches!(t, T::S(_) | T::Triple(_)))
                    .map_or(sp, |(_, e)| e.sp());
                self.push(error(
                    bad,
                    "a component list holds three scalars `[a, b, c]`, a matrix three such rows",
                ));
                None
            }
        }
    }

    pub(super) fn binary(
        &mut self,
        op: BinOp,
        op_span: Span,
        l: &Expr,
        r: &Expr,
        phase: Phase,
    ) -> Option<T> {
        let tl = self.infer(l, phase);
        let tr = self.infer(r, phase);
        let (tl, tr) = (tl?, tr?);
        let sym = match op {
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Div => "/",
            BinOp::Pow => "^",
        };
        fn bx<X>(x: X) -> Box<X> {
            Box::new(x)
        }
        match (op, tl, tr) {
            (BinOp::Add, T::S(a), T::S(b)) => Some(T::S(S::Add(bx(a), bx(b)))),
            (BinOp::Sub, T::S(a), T::S(b)) => Some(T::S(S::Sub(bx(a), bx(b)))),
            (BinOp::Mul, T::S(a), T::S(b)) => Some(T::S(S::Mul(bx(a), bx(b)))),
            (BinOp::Div, T::S(a), T::S(b)) => Some(T::S(S::Div(bx(a), bx(b)))),
            (BinOp::Pow, T::S(a), T::S(b)) => Some(T::S(match int_value(&b) {
                Some(k) => S::Powi(bx(a), k),
                None => S::Pow(bx(a), bx(b)),
            })),
            (BinOp::Add, T::V(a), T::V(b)) => Some(T::V(V::Add(bx(a), bx(b)))),
            (BinOp::Sub, T::V(a), T::V(b)) => Some(T::V(V::Sub(bx(a), bx(b)))),
            (BinOp::Mul, T::S(k), T::V(v)) | (BinOp::Mul, T::V(v), T::S(k)) => {
                Some(T::V(V::Scale(bx(k), bx(v))))
            }
            (BinOp::Div, T::V(v), T::S(k)) => {
                Some(T::V(V::Scale(bx(S::Div(bx(S::Int(1)), bx(k))), bx(v))))
            }
            (BinOp::Add | BinOp::Sub, T::S(_), T::V(_))
            | (BinOp::Add | BinOp::Sub, T::V(_), T::S(_)) => {
                self.push(err_at(
                    op_span,
                    format!("`{sym}` between a scalar and a vector: both sides must be scalars, or both vectors"),
                ));
                None
            }
            (BinOp::Mul, T::V(_), T::V(_)) => {
                self.push(err_at(
                    op_span,
                    "cannot multiply two vectors: use `dot(a, b)` or `cross(a, b)`",
                ));
                None
            }
            (BinOp::Div, _, T::V(_)) => {
                self.push(err_at(op_span, "cannot divide by a vector"));
                None
            }
            (BinOp::Pow, _, _) => {
                self.push(err_at(op_span, "`^` takes scalars: a vector has no power"));
                None
            }
            (_, a, b) => {
                self.push(err_at(
                    op_span,
                    format!("`{sym}` cannot combine {} and {}", t_name(&a), t_name(&b)),
                ));
                None
            }
        }
    }

    pub(super) fn args_n<'e>(
        &mut self,
        func: &Ident,
        args: &'e [Expr],
        close: Span,
        n: usize,
        usage: &str,
    ) -> Option<&'e [Expr]> {
        if args.len() == n {
            Some(args)
        } else {
            self.push(error(
                Sp {
                    lo: func.span(),
                    hi: close,
                },
                format!(
                    "`{func}` takes {n} argument{}, found {}: write `{usage}`",
                    if n == 1 { "" } else { "s" },
                    args.len()
                ),
            ));
            None
        }
    }

    /// The two arguments of `usage` (`atan2(y, x)`, `dot(a, b)`, …), each
    /// typed by `typed` (both, so that both report their errors).
    fn two_args<X>(
        &mut self,
        func: &Ident,
        args: &[Expr],
        close: Span,
        phase: Phase,
        usage: &str,
        typed: fn(&mut Checker, &Expr, Phase) -> Option<X>,
    ) -> Option<(X, X)> {
        let [a, b] = self.args_n(func, args, close, 2, usage)? else {
            return None;
        };
        let a = typed(self, a, phase);
        let b = typed(self, b, phase);
        Some((a?, b?))
    }

    /// The index of the one argument of `position(P)`, `velocity(P)` or
    /// `angular_velocity(F)`: a point's or frame's name. With `rate`, in
    /// the declarations its velocity (angular velocity) must be declared:
    /// a derived one is known only once every statement is in.
    fn geometry_call(
        &mut self,
        func: &Ident,
        args: &[Expr],
        close: Span,
        phase: Phase,
        geometry: Geometry,
        rate: bool,
    ) -> Option<usize> {
        let (usage, what, kind, how) = match geometry {
            Geometry::Point => (format!("{func}(P)"), "a point", "point", "with velocity"),
            Geometry::Frame => (
                format!("{func}(F)"),
                "a frame",
                "frame",
                "with angular velocity",
            ),
        };
        let [a] = self.args_n(func, args, close, 1, &usage)? else {
            return None;
        };
        let id = self.name_arg(func, a, what)?;
        let (i, declared) = match geometry {
            Geometry::Point => {
                let i = self.point(id, phase)?;
                (i, self.point_declared_velocity.get(i))
            }
            Geometry::Frame => {
                let i = self.frame(id, phase)?;
                (i, self.frame_declared_rate.get(i))
            }
        };
        if rate && phase != Phase::Late && !declared.copied().unwrap_or(false) {
            self.push(derived_rate_error(func, close, id, kind, how));
            return None;
        }
        Some(i)
    }

    pub(super) fn name_arg<'e>(
        &mut self,
        func: &Ident,
        e: &'e Expr,
        what: &str,
    ) -> Option<&'e Ident> {
        match e {
            Expr::Name(id) => Some(id),
            _ => {
                self.push(error(
                    e.sp(),
                    format!("`{func}(…)` takes the name of {what}"),
                ));
                None
            }
        }
    }

    pub(super) fn call(
        &mut self,
        func: &Ident,
        args: &[Expr],
        close: Span,
        phase: Phase,
    ) -> Option<T> {
        let f = func.to_string();
        if let Some(fun) = Func::named(&f) {
            let [a] = self.args_n(func, args, close, 1, &format!("{f}(x)"))? else {
                return None;
            };
            let a = self.scalar(a, phase)?;
            return Some(T::S(S::Call(fun, Box::new(a))));
        }
        match f.as_str() {
            "atan2" => {
                let usage = "atan2(y, x)";
                let (y, x) = self.two_args(func, args, close, phase, usage, Checker::scalar)?;
                Some(T::S(S::Atan2(Box::new(y), Box::new(x))))
            }
            "dot" => {
                if args.len() == 1 {
                    self.push(error(
                        Sp {
                            lo: func.span(),
                            hi: close,
                        },
                        "`dot(x)` (a time derivative) is only the left-hand side of a kinematic equation; \
                         the dot product is `dot(a, b)`, the rate of a specified function `r` is `r_dot`",
                    ));
                    return None;
                }
                let usage = "dot(a, b)";
                let (a, b) = self.two_args(func, args, close, phase, usage, Checker::vector)?;
                Some(T::S(S::Dot(Box::new(a), Box::new(b))))
            }
            "cross" => {
                let usage = "cross(a, b)";
                let (a, b) = self.two_args(func, args, close, phase, usage, Checker::vector)?;
                Some(T::V(V::Cross(Box::new(a), Box::new(b))))
            }
            "position" => {
                let i = self.geometry_call(func, args, close, phase, Geometry::Point, false)?;
                Some(T::V(V::Position(i)))
            }
            "velocity" => {
                let i = self.geometry_call(func, args, close, phase, Geometry::Point, true)?;
                Some(T::V(V::Velocity(i)))
            }
            "angular_velocity" => {
                let i = self.geometry_call(func, args, close, phase, Geometry::Frame, true)?;
                Some(T::V(V::AngularVelocity(i)))
            }
            "euler_rates" => {
                self.push(error(
                    Sp {
                        lo: func.span(),
                        hi: close,
                    },
                    "`euler_rates(B)` is the three angle rates of a `sequence` frame: it is only the \
                     right-hand side of `dot([phi, theta, psi]) = euler_rates(B);` in `kinematics`",
                ));
                None
            }
            "diag" => {
                let [a, b, c] = self.args_n(func, args, close, 3, "diag(a, b, c)")? else {
                    return None;
                };
                let a = self.scalar(a, phase);
                let b = self.scalar(b, phase);
                let c = self.scalar(c, phase);
                let (a, b, c) = (a?, b?, c?);
                Some(T::Matrix(Box::new([
                    [a, S::Int(0), S::Int(0)],
                    [S::Int(0), b, S::Int(0)],
                    [S::Int(0), S::Int(0), c],
                ])))
            }
            "inertia" => {
                let [xx, yy, zz, xy, yz, zx] = self.args_n(
                    func,
                    args,
                    close,
                    6,
                    "inertia(Ixx, Iyy, Izz, Ixy, Iyz, Izx)",
                )?
                else {
                    return None;
                };
                let mut parts = Vec::with_capacity(6);
                for e in [xx, yy, zz, xy, yz, zx] {
                    parts.push(self.scalar(e, phase));
                }
                let mut it = parts.into_iter();
                let mut next = || it.next().flatten();
                let (xx, yy, zz, xy, yz, zx) = (next(), next(), next(), next(), next(), next());
                let (xx, yy, zz, xy, yz, zx) = (xx?, yy?, zz?, xy?, yz?, zx?);
                // the products of inertia ∫xy dm … enter the tensor negated
                let neg = |s: &S| S::Neg(Box::new(s.clone()));
                Some(T::Matrix(Box::new([
                    [xx, neg(&xy), neg(&zx)],
                    [neg(&xy), yy, neg(&yz)],
                    [neg(&zx), neg(&yz), zz],
                ])))
            }
            _ => {
                self.push(err_at(
                    func.span(),
                    format!("unknown function `{f}`: the functions are {FUNCTIONS}"),
                ));
                None
            }
        }
    }
}

/// A point or a frame: what a kinematic call takes, or where a load applies.
#[derive(Clone, Copy)]
pub(super) enum Geometry {
    Point,
    Frame,
}

pub(super) fn derived_rate_error(
    func: &Ident,
    close: Span,
    id: &Ident,
    what: &str,
    how: &str,
) -> syn::Error {
    error(
        Sp {
            lo: func.span(),
            hi: close,
        },
        format!(
            "`{func}({id})` would be derived from kinematic equations that are not all set at this point: \
             frames, points, bodies and kinematic equations can only use a {what} declared `{how}` \
             (loads, constraints and outputs can use any)"
        ),
    )
}

pub(super) fn f_name(e: &Expr) -> String {
    match e {
        Expr::In(_, f) => f.to_string(),
        _ => String::from("F"),
    }
}

/// An integer exponent (`2`, `-1`, `(3)`).
pub(super) fn int_value(s: &S) -> Option<i64> {
    match s {
        S::Int(k) => Some(*k),
        S::Neg(inner) => int_value(inner).and_then(i64::checked_neg),
        _ => None,
    }
}
