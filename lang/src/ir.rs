//! The checked model: every name resolved to an index of the interpreter's
//! tables (scalar slots, frame and point indices), every expression typed
//! (scalar [`S`] or vector [`V`]) and every statement sorted into its
//! building phase. The interpreter only walks this: the checks have
//! resolved everything it needs.

/// A coordinate axis.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Axis {
    /// x
    X,
    /// y
    Y,
    /// z
    Z,
}

/// Declares [`Func`] and the name each function is called by in the
/// language, from one table (so that the two cannot drift apart).
macro_rules! functions {
    ($($name:literal => $func:ident,)*) => {
        /// A one-argument scalar function, called by its name in the
        /// language ([`Func::named`]).
        #[derive(Clone, Copy, PartialEq, Eq, Debug)]
        pub enum Func {
            $(#[doc = $name] $func,)*
        }

        impl Func {
            /// The one-argument function called `name`, if there is one.
            pub fn named(name: &str) -> Option<Func> {
                match name {
                    $($name => Some(Func::$func),)*
                    _ => None,
                }
            }
        }
    };
}

functions! {
    "sin" => Sin,
    "cos" => Cos,
    "tan" => Tan,
    "atan" => Atan,
    "exp" => Exp,
    "ln" => Ln,
    "sqrt" => Sqrt,
    "abs" => Abs,
    "sign" => Sign,
}

/// A scalar expression.
#[derive(Clone)]
pub enum S {
    /// An exact integer.
    Int(i64),
    /// A float constant.
    Float(f64),
    /// A declared scalar (its slot).
    Var(usize),
    /// π.
    Pi,
    /// Time.
    Time,
    /// −a.
    Neg(Box<S>),
    /// a + b.
    Add(Box<S>, Box<S>),
    /// a − b.
    Sub(Box<S>, Box<S>),
    /// a · b.
    Mul(Box<S>, Box<S>),
    /// a / b.
    Div(Box<S>, Box<S>),
    /// aᵏ, k an integer.
    Powi(Box<S>, i64),
    /// aᵇ.
    Pow(Box<S>, Box<S>),
    /// f(a).
    Call(Func, Box<S>),
    /// atan2(y, x).
    Atan2(Box<S>, Box<S>),
    /// a · b of vectors.
    Dot(Box<V>, Box<V>),
}

/// A vector expression.
#[derive(Clone)]
pub enum V {
    /// Components in a frame's basis.
    Components(usize, Box<[S; 3]>),
    /// A frame's unit vector.
    Unit(usize, Axis),
    /// A point's inertial velocity.
    Velocity(usize),
    /// A frame's inertial angular velocity.
    AngularVelocity(usize),
    /// A point's position from the inertial origin.
    Position(usize),
    /// The zero vector.
    Zero,
    /// a × b.
    Cross(Box<V>, Box<V>),
    /// a + b.
    Add(Box<V>, Box<V>),
    /// a − b.
    Sub(Box<V>, Box<V>),
    /// −a.
    Neg(Box<V>),
    /// k · a.
    Scale(Box<S>, Box<V>),
}

/// A 3×3 matrix of scalars.
pub type Matrix = Box<[[S; 3]; 3]>;

/// What a scalar slot is (phase 1).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum ScalarKind {
    /// A parameter (`ctx.var`).
    Parameter,
    /// An input (`ctx.var`).
    Input,
    /// A generalized coordinate.
    Coordinate,
    /// A generalized speed.
    Speed,
    /// A specified function: this slot and the next two (rate, acceleration).
    Specified,
    /// An auxiliary speed.
    AuxiliarySpeed,
    /// A constraint-force magnitude.
    ConstraintForce,
    /// A constraint-torque magnitude.
    ConstraintTorque,
    /// A first-order state (a coordinate of the engine after all the
    /// others, its rate declared with `dot(x) = …`).
    State,
    /// A quantity a mounted rotor declares (its flapping, inflow, advance
    /// ratios, loads): a placeholder the rotor's coupling replaces.
    Rotor,
    /// An `implicit` unknown: the raw unknown inside its residual, its
    /// Newton solution everywhere else.
    Implicit,
}

/// A scalar declared in phase 1.
pub struct Scalar {
    /// What it is.
    pub kind: ScalarKind,
    /// Its name.
    pub name: String,
    /// Its unit.
    pub unit: Option<String>,
    /// Its slot (the specified functions use three).
    pub slot: usize,
}

/// A parameter or input of the kernels.
pub struct Param {
    /// Name.
    pub name: String,
    /// Unit.
    pub unit: Option<String>,
    /// Baked value.
    pub baked: Option<f64>,
}

/// How a frame is oriented in its parent.
pub enum Orientation {
    /// `frame_rotate`: about one axis.
    Rotate {
        /// Axis.
        axis: Axis,
        /// Angle.
        angle: S,
    },
    /// `frame_sequence`: about successive axes.
    Sequence {
        /// Axes and angles.
        steps: Vec<(Axis, S)>,
        /// Declared angular velocity (components in the new frame).
        omega: Option<Box<[S; 3]>>,
    },
    /// `frame_dcm`: by its direction cosines.
    Dcm {
        /// Direction cosines.
        dcm: Matrix,
        /// Angular velocity (components in the new frame).
        omega: Box<[S; 3]>,
    },
    /// `frame_quaternion`: the DCM and the kinematic equations of the
    /// Euler parameters come from the engine.
    Quaternion {
        /// The Euler parameters' indices among the coordinates (scalar first).
        parts: [usize; 4],
        /// Angular velocity (components in the new frame).
        omega: Box<[S; 3]>,
    },
}

/// Phase 2: frames, points and bodies in declaration order.
pub enum Step {
    /// A frame (`frame_rotate`, `frame_sequence`, `frame_dcm` or
    /// `frame_quaternion`).
    Frame {
        /// Frame index.
        frame: usize,
        /// Name.
        name: String,
        /// Parent frame index.
        parent: usize,
        /// How it is oriented in its parent.
        orientation: Orientation,
    },
    /// `point`.
    Point {
        /// Point index.
        point: usize,
        /// Name.
        name: String,
        /// The point it is placed from.
        from: usize,
        /// Offset.
        offset: V,
    },
    /// `point_with_velocity`.
    PointVelocity {
        /// Point index.
        point: usize,
        /// Name.
        name: String,
        /// Inertial velocity.
        velocity: V,
    },
    /// `body`.
    Body {
        /// Name.
        name: String,
        /// Mass.
        mass: S,
        /// Mass-centre point index.
        centre: usize,
        /// Body frame index.
        frame: usize,
        /// Central inertia.
        inertia: Matrix,
        /// The frame the inertia's components are in.
        inertia_frame: usize,
        /// The point the inertia is about (point index), if not the centre.
        about: Option<usize>,
    },
    /// `particle`.
    Particle {
        /// Name.
        name: String,
        /// Mass.
        mass: S,
        /// Point index.
        at: usize,
    },
}

/// Phase 4: gravity, loads, constraint forces and torques, auxiliary
/// velocities and angular velocities.
pub enum Load {
    /// Uniform gravity.
    Gravity(V),
    /// A force at a point.
    Force(usize, V),
    /// A torque on a frame.
    Torque(usize, V),
    /// A constraint force: magnitude slot, point, direction.
    ConstraintForce(usize, usize, V),
    /// An auxiliary velocity at a point.
    AuxiliaryVelocity(usize, V),
    /// A constraint torque: magnitude slot, frame, direction.
    ConstraintTorque(usize, usize, V),
    /// An auxiliary angular velocity of a frame.
    AuxiliaryAngularVelocity(usize, V),
    /// Mass leaving a body: body index (in declaration order of bodies and
    /// particles), port point, rate, relative velocity.
    Ejection(usize, usize, S, V),
    /// An impulse at a point.
    Impulse(usize, V),
}

/// Phase 5: constraints, dependent speeds, outputs.
pub enum Closing {
    /// A motion constraint's residual.
    Motion(S),
    /// A configuration constraint's residual.
    Configuration(S),
    /// The dependent speeds (slots).
    Dependent(Vec<usize>),
    /// An output.
    Output(String, S),
}

/// A checked declaration.
pub struct Model {
    /// Module name.
    pub name: String,
    /// Title.
    pub title: String,
    /// Inertial frame name.
    pub inertial: String,
    /// Origin name.
    pub origin: String,
    /// Phase 1, in order: parameters, inputs, then the rest.
    pub scalars: Vec<Scalar>,
    /// Units of outputs.
    pub output_units: Vec<(String, String)>,
    /// Kernel parameters.
    pub params: Vec<Param>,
    /// Kernel inputs.
    pub inputs: Vec<Param>,
    /// Phase 2.
    pub steps: Vec<Step>,
    /// Phase 3: (coordinate index, rate); the first-order states' indices
    /// follow the coordinates'. The Euler parameters of quaternion frames
    /// are not here (the engine sets their rates).
    pub kinematics: Vec<(usize, S)>,
    /// Phase 4.
    pub loads: Vec<Load>,
    /// Phase 5.
    pub closing: Vec<Closing>,
    /// The top-level `const`s of a family, with the values this model was
    /// expanded with (empty for a declaration without `const`).
    pub constants: Vec<(String, i64)>,
    /// A rotor declared alone (then the model is the rotor's: no frames,
    /// bodies or coordinates).
    pub rotor: Option<Rotor>,
    /// A rotor mounted on the vehicle (a `rotor` with a `hub`).
    pub mount: Option<Mount>,
    /// The `implicit` unknowns, in declaration order.
    pub implicits: Vec<Implicit>,
}

/// A rotor with a `hub`: mounted on the vehicle (`kanegen::rotor::mounted`).
pub struct Mount {
    /// The rotor's name.
    pub name: String,
    /// The hub point's index.
    pub hub: usize,
    /// The shaft frame's index.
    pub shaft: usize,
    /// In [`MOUNT_SCALARS`] order.
    pub scalars: Vec<S>,
    /// Newton steps of the momentum inflow.
    pub inflow_steps: usize,
    /// In [`MOUNT_NAMES`] order (each expanded: 3 flapping, 3 rates, 2
    /// wind, inflow, its residual, 6 loads).
    pub names: Vec<String>,
}

/// A mounted rotor's scalar fields, in [`Mount::scalars`] order (`cyclic`
/// gives two).
pub const MOUNT_SCALARS: [&str; 16] = [
    "speed",
    "radius",
    "blades",
    "blade_inertia",
    "density",
    "lock",
    "hinge_offset",
    "flap_spring",
    "pitch_flap",
    "first_moment",
    "blade_mass",
    "drag",
    "collective",
    "twist",
    "cyclic",
    "teeter",
];

/// The names a mounted rotor declares: field and count.
pub const MOUNT_NAMES: [(&str, usize); 6] = [
    ("flapping", 3),
    ("rates", 3),
    ("wind", 2),
    ("inflow", 1),
    ("inflow_residual", 1),
    ("loads", 6),
];

/// An `implicit` unknown.
pub struct Implicit {
    /// Its scalar slot.
    pub slot: usize,
    /// The residual, zero at the solution.
    pub residual: S,
    /// The Newton start (free of the unknown).
    pub start: S,
    /// The number of Newton steps.
    pub steps: usize,
}

impl S {
    /// Whether the expression names the scalar `slot`.
    pub fn uses(&self, slot: usize) -> bool {
        match self {
            S::Var(s) => *s == slot,
            S::Int(_) | S::Float(_) | S::Pi | S::Time => false,
            S::Neg(a) | S::Powi(a, _) | S::Call(_, a) => a.uses(slot),
            S::Add(a, b)
            | S::Sub(a, b)
            | S::Mul(a, b)
            | S::Div(a, b)
            | S::Pow(a, b)
            | S::Atan2(a, b) => a.uses(slot) || b.uses(slot),
            S::Dot(a, b) => a.uses(slot) || b.uses(slot),
        }
    }
}

impl V {
    /// Whether the expression names the scalar `slot`.
    pub fn uses(&self, slot: usize) -> bool {
        match self {
            V::Components(_, c) => c.iter().any(|s| s.uses(slot)),
            V::Unit(..) | V::Velocity(_) | V::AngularVelocity(_) | V::Position(_) | V::Zero => {
                false
            }
            V::Cross(a, b) | V::Add(a, b) | V::Sub(a, b) => a.uses(slot) || b.uses(slot),
            V::Neg(a) => a.uses(slot),
            V::Scale(k, a) => k.uses(slot) || a.uses(slot),
        }
    }
}

/// A `rotor`: the declaration's names for each of the rotor derivation's
/// parameters and inputs (in `kanegen::rotor::ComponentNames` order), its
/// flapping coordinates and their rates.
pub struct Rotor {
    /// The rotor's name.
    pub name: String,
    /// γ, ε, K̄β, K1, mβ, m_blade, δ/a.
    pub params: [String; 7],
    /// μ, μ_y, λ, θ0, θt, A1s, B1s, p̄, q̄, ṗ̄, q̇̄, n̄z.
    pub inputs: [String; 12],
    /// The flapping coordinates a0, a1, b1, then their rates.
    pub flapping: [String; 6],
}
