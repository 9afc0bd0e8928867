//! The syntax tree of a declaration, as parsed (names unresolved, types
//! unchecked). Every node keeps the spans of its tokens so that the checks
//! can point at the offending token.

use proc_macro2::Span;
use syn::{Ident, LitStr};

/// The first and last token of a construct (an error underlines the range).
#[derive(Clone, Copy)]
pub struct Sp {
    /// First token.
    pub lo: Span,
    /// Last token.
    pub hi: Span,
}

impl Sp {
    /// One token.
    pub fn one(s: Span) -> Sp {
        Sp { lo: s, hi: s }
    }

    /// From the first token of `self` to the last of `other`.
    pub fn to(self, other: Sp) -> Sp {
        Sp {
            lo: self.lo,
            hi: other.hi,
        }
    }
}

/// A whole declaration: its statements in order.
pub struct Model {
    /// The statements.
    pub items: Vec<Item>,
}

/// A declared name with an optional unit (`q1 "rad"`).
pub struct Decl {
    /// The name.
    pub name: Ident,
    /// Its unit.
    pub unit: Option<LitStr>,
}

/// A number literal, possibly negated (baked parameter values).
pub struct Number {
    /// Its value.
    pub value: f64,
    /// Its tokens.
    pub sp: Sp,
}

/// How a frame is oriented relative to its parent.
pub enum FrameDef {
    /// `rotate(P, axis, angle)`.
    Rotate {
        /// The parent frame.
        parent: Ident,
        /// `x`, `y` or `z`.
        axis: Ident,
        /// The angle.
        angle: Expr,
    },
    /// `sequence(P, z psi, y theta, x phi)`.
    Sequence {
        /// The parent frame.
        parent: Ident,
        /// (axis, angle) in order.
        steps: Vec<(Ident, Expr)>,
    },
    /// `dcm(P, [[..], [..], [..]])`.
    Dcm {
        /// The parent frame.
        parent: Ident,
        /// The direction-cosine matrix (a component list of component lists).
        matrix: Expr,
    },
    /// `quaternion(P, e0, e1, e2, e3)`: Euler parameters (scalar first),
    /// four coordinates whose rates the front end derives (½ e ⊗ ω).
    Quaternion {
        /// The parent frame.
        parent: Ident,
        /// The Euler parameters as written (four coordinates when right).
        parts: Vec<Expr>,
        /// The closing parenthesis.
        close: Span,
    },
}

/// A frame's orientation, with an optional declared angular velocity.
pub struct FrameSpec {
    /// The keyword (`rotate`, `sequence`, `dcm`).
    pub kind: Ident,
    /// The orientation.
    pub def: FrameDef,
    /// `with angular velocity [a, b, c]`: (the `with` token, the components).
    pub omega: Option<(Span, Expr)>,
}

/// How a point is placed.
pub enum PointDef {
    /// `= O + offset` (any expression whose leftmost term is a point).
    Position(Expr),
    /// `with velocity v`.
    Velocity(Span, Expr),
}

/// `field: value` in a body or particle.
pub struct Field {
    /// The field name.
    pub name: Ident,
    /// Its value.
    pub value: Expr,
}

/// `dot(q) = rate;` in `kinematics { … }`.
pub struct KinEq {
    /// The left-hand side (must be `dot(q)`).
    pub lhs: Expr,
    /// The rate.
    pub rhs: Expr,
}

/// `frame A = …;` (or `frame A;`, an error)
pub struct FrameDecl {
    /// The `frame` keyword.
    pub kw: Ident,
    /// The frame's name.
    pub name: Ident,
    /// Its orientation.
    pub spec: Option<FrameSpec>,
}

/// `point P = O + …;`, `point G with velocity …;` (or `point P;`)
pub struct PointDecl {
    /// The `point` keyword.
    pub kw: Ident,
    /// The point's name.
    pub name: Ident,
    /// Where it is.
    pub def: Option<PointDef>,
}

/// `constraint force lam on S: direction;` or `constraint torque Mz on
/// B: direction;`
pub struct ConstraintLoad {
    /// The `constraint` keyword.
    pub kw: Ident,
    /// The constraint force's (torque's) magnitude.
    pub magnitude: Ident,
    /// The point of application of a force, the frame whose body a torque
    /// acts on.
    pub on: Ident,
    /// The direction.
    pub direction: Expr,
}

/// One statement.
pub enum Item {
    /// `name rolling_disc;`
    Name(Ident, Ident),
    /// `title "…";`
    Title(Ident, LitStr),
    /// `inertial N, origin O;`
    Inertial {
        /// The `inertial` keyword.
        kw: Ident,
        /// The inertial frame.
        frame: Ident,
        /// Its origin point.
        origin: Ident,
    },
    /// `parameter m "kg", g "m/s^2" = 9.81;` (`= value`: baked at
    /// generation time)
    Parameter(Ident, Vec<(Decl, Option<Number>)>),
    /// `input F "N";`
    Input(Ident, Vec<Decl>),
    /// `coordinates q1, q2;`
    Coordinates(Ident, Vec<Decl>),
    /// `speeds u1, u2;`
    Speeds(Ident, Vec<Decl>),
    /// `specified r "m";`
    Specified(Ident, Vec<Decl>),
    /// `auxiliary speeds ua, ub;`
    AuxiliarySpeeds(Ident, Vec<Decl>),
    /// `constraint forces lam, mu;`
    ConstraintForces(Ident, Vec<Decl>),
    /// `constraint torques Mz;`
    ConstraintTorques(Ident, Vec<Decl>),
    /// `state z "unit";` (a first-order state, its rate `dot(z) = …`)
    States(Ident, Vec<Decl>),
    /// `frame A = …;` (or `frame A;`, an error)
    Frame(FrameDecl),
    /// `point P = O + …;`, `point G with velocity …;` (or `point P;`)
    Point(PointDecl),
    /// `body b { … }`
    Body {
        /// The `body` keyword.
        kw: Ident,
        /// The body's name.
        name: Ident,
        /// Its fields.
        fields: Vec<Field>,
        /// The closing brace.
        close: Span,
    },
    /// `particle p { … }`
    Particle {
        /// The `particle` keyword.
        kw: Ident,
        /// The particle's name.
        name: Ident,
        /// Its fields.
        fields: Vec<Field>,
        /// The closing brace.
        close: Span,
    },
    /// `rotor main { lock: gamma, …, flapping: [a0, a1, b1], … }`
    Rotor {
        /// The `rotor` keyword.
        kw: Ident,
        /// The rotor's name.
        name: Ident,
        /// Its fields.
        fields: Vec<Field>,
        /// The closing brace.
        close: Span,
    },
    /// `implicit x { residual: …, start: …, steps: 8 }`: an algebraic
    /// unknown solved by Newton steps.
    Implicit {
        /// The `implicit` keyword.
        kw: Ident,
        /// The unknown's name.
        name: Ident,
        /// Its fields.
        fields: Vec<Field>,
        /// The closing brace.
        close: Span,
    },
    /// `kinematics { dot(q) = …; … }`
    Kinematics(Ident, Vec<KinEq>),
    /// `gravity v;`
    Gravity(Ident, Expr),
    /// `force on P: v;`
    Force(Ident, Ident, Expr),
    /// `torque on F: v;`
    Torque(Ident, Ident, Expr),
    /// `constraint force lam on S: direction;`
    ConstraintForce(ConstraintLoad),
    /// `constraint torque Mz on B: direction;`
    ConstraintTorque(ConstraintLoad),
    /// `auxiliary angular velocity B += v;`
    AuxiliaryAngularVelocity(Ident, Ident, Expr),
    /// `motion constraint lhs = rhs;`
    MotionConstraint(Ident, Expr, Expr),
    /// `configuration constraint lhs = rhs;`
    ConfigurationConstraint(Ident, Expr, Expr),
    /// `dependent speeds u4, u5;`
    DependentSpeeds(Ident, Vec<Ident>),
    /// `auxiliary velocity S += v;`
    AuxiliaryVelocity(Ident, Ident, Expr),
    /// `output h "m" = value;`
    Output(Decl, Expr),
    /// `let alpha = value;` (a named expression, scalar or vector, used
    /// where it is named)
    Let(Ident, Ident, Expr),
    /// `ejection from b at E: rate mdot, relative velocity v;`
    Ejection {
        /// The `ejection` keyword.
        kw: Ident,
        /// The body mass leaves.
        body: Ident,
        /// The port.
        at: Ident,
        /// The mass rate.
        rate: Expr,
        /// The ejected mass's velocity relative to the body.
        velocity: Expr,
    },
    /// `impulse at P: J;`
    Impulse(Ident, Ident, Expr),
}

/// Binary operators.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum BinOp {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`
    Div,
    /// `^`
    Pow,
}

/// An expression (scalar, vector, component list or matrix: the checks
/// decide which).
#[derive(Clone)]
pub enum Expr {
    /// An integer literal (exact).
    Int(i64, Span),
    /// A floating-point literal.
    Float(f64, Span),
    /// A name (`pi` included).
    Name(Ident),
    /// `-e`.
    Neg(Span, Box<Expr>),
    /// `l op r`.
    Binary {
        /// The operator.
        op: BinOp,
        /// The operator's token.
        op_span: Span,
        /// Left operand.
        l: Box<Expr>,
        /// Right operand.
        r: Box<Expr>,
    },
    /// `f(args)`.
    Call {
        /// The function's name.
        func: Ident,
        /// The arguments.
        args: Vec<Expr>,
        /// The closing parenthesis.
        close: Span,
    },
    /// `[a, b, c]`.
    List {
        /// The brackets.
        sp: Sp,
        /// The elements.
        items: Vec<Expr>,
    },
    /// `e in F`.
    In(Box<Expr>, Ident),
    /// `F.x`.
    Unit(Ident, Ident),
    /// `(e)`.
    Paren(Sp, Box<Expr>),
}

impl Expr {
    /// The expression's first and last tokens.
    pub fn sp(&self) -> Sp {
        match self {
            Expr::Int(_, s) | Expr::Float(_, s) => Sp::one(*s),
            Expr::Name(i) => Sp::one(i.span()),
            Expr::Neg(s, e) => Sp::one(*s).to(e.sp()),
            Expr::Binary { l, r, .. } => l.sp().to(r.sp()),
            Expr::Call { func, close, .. } => Sp {
                lo: func.span(),
                hi: *close,
            },
            Expr::List { sp, .. } | Expr::Paren(sp, _) => *sp,
            Expr::In(e, f) => e.sp().to(Sp::one(f.span())),
            Expr::Unit(f, a) => Sp {
                lo: f.span(),
                hi: a.span(),
            },
        }
    }
}
