//! The morphing glide aircraft (seed 000) by multibody Newton–Euler, by hand.
//!
//! # System
//!
//! Exactly the five-body system of `docs/mga-model.md` (the paper's
//! structure, with that page's documented geometry choices):
//!
//! - Ground `O-XoYoZo` inertial, `Yo` **up**, gravity `−g Yo`.
//! - Body axes `O1-XbYbZb` at the fuselage mass centre `O1`: `x` forward,
//!   `y` up, `z` starboard. Orientation `θ` about `z`, then `ψ` about `y′`,
//!   then `φ` about `x″`, so the matrix taking body components to ground
//!   components is `C = Rz(θ) Ry(ψ) Rx(φ)` (elementary active rotations,
//!   `Rz(a) = [[cos a, −sin a, 0], [sin a, cos a, 0], [0, 0, 1]]` etc.).
//! - State `[x, y, z, θ, ψ, φ, u, v, w, p, q, r]`: `O1`'s ground position, the
//!   three angles, `V = (u, v, w)` the velocity of `O1` in body axes and
//!   `ω = (p, q, r)` the body angular velocity in body axes (`r` is the pitch
//!   rate).
//! - Four wing segments of mass `m_w` (index 0 = `WL1` inner left, 1 = `WL2`
//!   outer left, 2 = `WR1` inner right, 3 = `WR2` outer right), sliding along
//!   `d_L = (−sin η, 0, −cos η)` (left) and `d_R = (−sin η, 0, +cos η)`
//!   (right). Segment `i`'s mass centre is `r_i = (H, 0, 0) + L_i d` with
//!   `L_0 = L_in + Δ1`, `L_1 = L_out + Δ1 + Δ2`, `L_2 = L_in + Δ3`,
//!   `L_3 = L_out + Δ3 + Δ4` (the Δ's prescribed functions of time).
//! - The segments only translate relative to the fuselage, so each has the
//!   body's angular velocity `ω`, and its central inertia is constant in body
//!   axes: with the segment frames `WL = rotate(B, y, +η)`,
//!   `WR = rotate(B, y, −η)` whose `x, y, z` are the principal axes 1, 2, 3,
//!   `I_L = Ry(+η) diag(I1, I2, I3) Ry(+η)ᵀ`, `I_R = Ry(−η) diag(I1, I2, I3)
//!   Ry(−η)ᵀ`, i.e. `I_xx = cos²η I1 + sin²η I3`, `I_yy = I2`,
//!   `I_zz = sin²η I1 + cos²η I3`, `I_xz = ±sin η cos η (I3 − I1)` (upper
//!   sign left). (Axis 3 of `WL` is `(sin η, 0, cos η) = −d_L`, of `WR` it is
//!   `d_R`: the span.) The fuselage's central inertia is
//!   `diag(Ix, Iy, Iz)`.
//!
//! # Kinematics
//!
//! In body components, with `ṙ_i`, `r̈_i` the derivatives of `r_i` *in the
//! body frame*, `ṙ_i = L̇_i d`, `r̈_i = L̈_i d` (`L̇_0 = Δ̇1`,
//! `L̇_1 = Δ̇1 + Δ̇2`, …):
//!
//! ```text
//! a_O1 = V̇ + ω × V
//! v_i  = V + ω × r_i + ṙ_i
//! a_i  = a_O1 + ω̇ × r_i + ω × (ω × r_i) + 2 ω × ṙ_i + r̈_i
//! ```
//!
//! (`V̇ = (u̇, v̇, ẇ)` and `ω̇ = (ṗ, q̇, ṙ)` are body-frame derivatives; for
//! `ω` the body and ground derivatives coincide.) Writing `[r×]` for the
//! matrix of `x ↦ r × x`, `ω̇ × r_i = −[r_i×] ω̇`, so
//! `a_i = V̇ − [r_i×] ω̇ + k_i` with the velocity-dependent part
//! `k_i = ω × V + ω × (ω × r_i) + 2 ω × ṙ_i + r̈_i`; the fuselage is the body
//! with `r = 0`, `k = ω × V`.
//!
//! # Dynamics
//!
//! The interaction forces and couples between the bodies (slide normal
//! reactions, actuator forces `F1..F4`) are internal: they cancel in the sum
//! of forces, and, being equal and opposite at common points or pure
//! couples, in the sum of moments about any point. Applied loads: gravity
//! `m g_b` on every body at its mass centre, with
//! `g_b = Cᵀ (0, −g, 0) = −g (sin θ cos ψ, sin θ sin ψ sin φ + cos θ cos φ,
//! sin θ sin ψ cos φ − cos θ sin φ)`; the aerodynamic force `F_a` and moment
//! `M_a` on the fuselage at `O1`. Newton for the system and Euler about the
//! (moving) point `O1` with absolute accelerations:
//!
//! ```text
//! Σ_k m_k a_k                                   = F_a + Σ_k m_k g_b
//! Σ_k [ r_k × m_k a_k + I_k ω̇ + ω × (I_k ω) ]  = M_a + Σ_k r_k × m_k g_b
//! ```
//!
//! (the second is `Σ r_k × m_k a_k + Σ Ḣ_k = Σ M_O1`, valid for any point
//! because `a_k` are absolute; `Ḣ_k = I_k ω̇ + ω × I_k ω` since `I_k` is
//! constant in body axes.) Substituting `a_k = V̇ − [r_k×] ω̇ + k_k` gives six
//! linear equations `A x = b` in `x = (u̇, v̇, ẇ, ṗ, q̇, ṙ)`, assembled body by
//! body in [`equations`]:
//!
//! ```text
//! A = Σ_k [ m_k 1        −m_k [r_k×]               ]
//!         [ m_k [r_k×]   −m_k [r_k×][r_k×] + I_k   ]
//! b = Σ_k [ f_k                            ]     f_k = F_k − m_k k_k
//!         [ r_k × f_k + M_k − ω × (I_k ω)  ]
//! ```
//!
//! with `F_k`, `M_k` the applied force and moment (about its mass centre) on
//! body `k`. `A` is the system's spatial inertia about `O1` (its lower right
//! block is the composite inertia about `O1`, [`inertia_about_o1`]); it is
//! symmetric positive definite, and [`solve_linear`] solves the system by
//! Gaussian elimination with partial pivoting.
//!
//! # Actuator forces
//!
//! Along the slide direction only the actuator forces and gravity act on a
//! segment (the slide's normal reactions are perpendicular to `d`, and
//! couples have no force). `WL2` feels `+F2 d_L` from `WL1`; `WL1` feels
//! `+F1 d_L` from the fuselage and `−F2 d_L` from `WL2`:
//!
//! ```text
//! F2      = m_w (a_WL2 − g_b) · d_L        F4      = m_w (a_WR2 − g_b) · d_R
//! F1 − F2 = m_w (a_WL1 − g_b) · d_L        F3 − F4 = m_w (a_WR1 − g_b) · d_R
//! ```
//!
//! With ideal slides the constraint forces do no net work except through
//! the actuators, `d(T + V)/dt = F1 Δ̇1 + F2 Δ̇2 + F3 Δ̇3 + F4 Δ̇4 +
//! F_a · V + M_a · ω` (checked in the tests).
//!
//! # Euler-angle rates
//!
//! `ω = θ̇ Zo + ψ̇ y′ + φ̇ x_b`; in body components `x_b = (1, 0, 0)`,
//! `y′ = Rx(φ)ᵀ (0, 1, 0) = (0, cos φ, −sin φ)`,
//! `Zo = Rx(φ)ᵀ Ry(ψ)ᵀ (0, 0, 1) = (−sin ψ, cos ψ sin φ, cos ψ cos φ)`, so
//! `p = φ̇ − θ̇ sin ψ`, `q = ψ̇ cos φ + θ̇ cos ψ sin φ`,
//! `r = −ψ̇ sin φ + θ̇ cos ψ cos φ`, whence
//!
//! ```text
//! θ̇ = (q sin φ + r cos φ) / cos ψ
//! ψ̇ = q cos φ − r sin φ
//! φ̇ = p + tan ψ (q sin φ + r cos φ)
//! ```
//!
//! as in `docs/mga-model.md` (singular at `ψ = ±90°`).
//!
//! # Aerodynamic force
//!
//! `α = atan2(−v, u)`, `β = atan2(w, √(u² + v²))`, so that
//! `V = |V| (cos β cos α, −cos β sin α, sin β)`. Drag opposes `V`, lift
//! `(sin α, cos α, 0)` and side force `(−sin β cos α, sin β sin α, cos β)`
//! complete an orthonormal triad:
//!
//! ```text
//! F_a = D (−cos β cos α, cos β sin α, −sin β) + L (sin α, cos α, 0)
//!     + Y (−sin β cos α, sin β sin α, cos β)
//! ```
//!
//! which is the aerodynamic part of the paper's eq. (5).

use super::algebra::{
    add, cross, dot, mat_mul, mat_vec, scale, skew, solve_linear, sub, transpose,
};
/// 3-vectors in body (or ground) components, 3×3 matrices row-major.
pub use super::algebra::{Mat3, Vec3};
use super::TestRng;

/// Mass, inertia and geometry of the MGA (see `docs/mga-model.md`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MgaParams {
    /// Fuselage mass `M_F`.
    pub m_f: f64,
    /// Mass of each wing segment `M_W`.
    pub m_w: f64,
    /// Fuselage central inertia about body `x` (roll).
    pub ix: f64,
    /// Fuselage central inertia about body `y` (yaw).
    pub iy: f64,
    /// Fuselage central inertia about body `z` (pitch).
    pub iz: f64,
    /// Segment principal central inertia about its axis 1 (`x` of its frame).
    pub i1: f64,
    /// Segment principal central inertia about its axis 2 (`y`, = body `y`).
    pub i2: f64,
    /// Segment principal central inertia about its axis 3 (along the span).
    pub i3: f64,
    /// Sweep angle `η` (rad).
    pub eta: f64,
    /// Distance `H` of the wing root reference point ahead of `O1`.
    pub h: f64,
    /// Span distance of an inner segment's mass centre when retracted.
    pub l_in: f64,
    /// Span distance of an outer segment's mass centre when retracted.
    pub l_out: f64,
    /// Gravitational acceleration (along `−Yo`).
    pub g: f64,
}

impl MgaParams {
    /// The values of the table in `docs/mga-model.md`; `g` is not fixed
    /// there, standard gravity 9.80665 m/s² is used.
    pub fn documented() -> Self {
        Self {
            m_f: 1550.0,
            m_w: 30.0,
            ix: 300.0,
            iy: 2612.0,
            iz: 2612.0,
            i1: 50.0,
            i2: 20.0,
            i3: 50.0,
            eta: 0.7,
            h: 0.3,
            l_in: 0.9,
            l_out: 1.5968,
            g: 9.80665,
        }
    }

    /// Total mass `M_T = M_F + 4 M_W`.
    pub fn total_mass(&self) -> f64 {
        self.m_f + 4.0 * self.m_w
    }
}

/// The prescribed extensions `Δ1..Δ4` and their first and second time
/// derivatives (`Δ1`: `WL1` out of the fuselage, `Δ2`: `WL2` out of `WL1`,
/// `Δ3`, `Δ4` likewise on the right).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Morphing {
    /// `Δ1..Δ4`.
    pub delta: [f64; 4],
    /// `Δ̇1..Δ̇4`.
    pub delta_dot: [f64; 4],
    /// `Δ̈1..Δ̈4`.
    pub delta_ddot: [f64; 4],
}

impl Morphing {
    /// Extensions held fixed at `delta`.
    pub fn fixed(delta: [f64; 4]) -> Self {
        Self {
            delta,
            ..Self::default()
        }
    }
}

/// Aerodynamic loads on the fuselage: drag `D`, lift `L`, side force `Y`
/// (resolved with `α`, `β` as in the module documentation) and the moment
/// `(Mx, My, Mz)` about `O1` in body axes (roll, yaw, pitch: the paper's
/// axes, `y` up and `z` to the right).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aero {
    /// Drag `D`.
    pub drag: f64,
    /// Lift `L`.
    pub lift: f64,
    /// Side force `Y`.
    pub side: f64,
    /// Roll moment `Mx`.
    pub roll: f64,
    /// Yaw moment `My`.
    pub yaw: f64,
    /// Pitch moment `Mz`.
    pub pitch: f64,
}

impl Aero {
    /// No aerodynamic load.
    pub const NONE: Aero = Aero {
        drag: 0.0,
        lift: 0.0,
        side: 0.0,
        roll: 0.0,
        yaw: 0.0,
        pitch: 0.0,
    };

    /// The loads `(D, L, Y)` and `(Mx, My, Mz)`.
    pub fn new(force: [f64; 3], moment: [f64; 3]) -> Aero {
        let ([drag, lift, side], [roll, yaw, pitch]) = (force, moment);
        Aero {
            drag,
            lift,
            side,
            roll,
            yaw,
            pitch,
        }
    }

    /// Random loads, drawn in the order `D, L, Y, Mx, My, Mz`: the drag
    /// uniform in `[0, bound[0]]`, every other component in `±bound[k]`.
    pub fn random(rng: &mut TestRng, bound: [f64; 6]) -> Aero {
        let [d, l, y, mx, my, mz] = bound;
        Aero {
            drag: rng.uniform(0.0, d),
            lift: rng.uniform(-l, l),
            side: rng.uniform(-y, y),
            roll: rng.uniform(-mx, mx),
            yaw: rng.uniform(-my, my),
            pitch: rng.uniform(-mz, mz),
        }
    }
}

/// One wing segment's mass centre and inertia, in body axes at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// Position of the mass centre from `O1`, `r = (H, 0, 0) + L d`.
    pub r: Vec3,
    /// Body-frame derivative `ṙ = L̇ d`.
    pub r_dot: Vec3,
    /// Body-frame second derivative `r̈ = L̈ d`.
    pub r_ddot: Vec3,
    /// Slide direction `d` (`d_L` or `d_R`).
    pub d: Vec3,
    /// Central inertia in body axes.
    pub inertia: Mat3,
}

/// The span distances `L_i` of the four segments and their first and second
/// derivatives, in the order `WL1, WL2, WR1, WR2`.
pub fn span_distances(p: &MgaParams, m: &Morphing) -> ([f64; 4], [f64; 4], [f64; 4]) {
    let tele = |x: &[f64; 4], base_in: f64, base_out: f64| {
        [
            base_in + x[0],
            base_out + x[0] + x[1],
            base_in + x[2],
            base_out + x[2] + x[3],
        ]
    };
    (
        tele(&m.delta, p.l_in, p.l_out),
        tele(&m.delta_dot, 0.0, 0.0),
        tele(&m.delta_ddot, 0.0, 0.0),
    )
}

/// The slide directions `(d_L, d_R)` in body axes.
pub fn slide_directions(p: &MgaParams) -> (Vec3, Vec3) {
    let (s, c) = p.eta.sin_cos();
    ([-s, 0.0, -c], [-s, 0.0, c])
}

/// Central inertia of a left (`left = true`) or right segment in body axes,
/// `Ry(±η) diag(I1, I2, I3) Ry(±η)ᵀ`.
pub fn segment_inertia(p: &MgaParams, left: bool) -> Mat3 {
    let a = if left { p.eta } else { -p.eta };
    let (s, c) = a.sin_cos();
    let ry = [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]];
    let d = [[p.i1, 0.0, 0.0], [0.0, p.i2, 0.0], [0.0, 0.0, p.i3]];
    mat_mul(&mat_mul(&ry, &d), &transpose(&ry))
}

/// The four segments (`WL1, WL2, WR1, WR2`) at the morphing state `m`.
pub fn segments(p: &MgaParams, m: &Morphing) -> [Segment; 4] {
    let (l, ld, ldd) = span_distances(p, m);
    let (dl, dr) = slide_directions(p);
    let root = [p.h, 0.0, 0.0];
    let (il, ir) = (segment_inertia(p, true), segment_inertia(p, false));
    std::array::from_fn(|i| {
        let (d, inertia) = if i < 2 { (dl, il) } else { (dr, ir) };
        Segment {
            r: add(root, scale(d, l[i])),
            r_dot: scale(d, ld[i]),
            r_ddot: scale(d, ldd[i]),
            d,
            inertia,
        }
    })
}

/// `C = Rz(θ) Ry(ψ) Rx(φ)`: body components to ground components.
pub fn dcm_ground_from_body(theta: f64, psi: f64, phi: f64) -> Mat3 {
    let (st, ct) = theta.sin_cos();
    let (ss, cs) = psi.sin_cos();
    let (sf, cf) = phi.sin_cos();
    let rz = [[ct, -st, 0.0], [st, ct, 0.0], [0.0, 0.0, 1.0]];
    let ry = [[cs, 0.0, ss], [0.0, 1.0, 0.0], [-ss, 0.0, cs]];
    let rx = [[1.0, 0.0, 0.0], [0.0, cf, -sf], [0.0, sf, cf]];
    mat_mul(&rz, &mat_mul(&ry, &rx))
}

/// Gravitational acceleration in body axes (paper eq. 5):
/// `−g (sin θ cos ψ, sin θ sin ψ sin φ + cos θ cos φ,
/// sin θ sin ψ cos φ − cos θ sin φ)`.
pub fn gravity_body(g: f64, theta: f64, psi: f64, phi: f64) -> Vec3 {
    let (st, ct) = theta.sin_cos();
    let (ss, cs) = psi.sin_cos();
    let (sf, cf) = phi.sin_cos();
    [
        -g * st * cs,
        -g * (st * ss * sf + ct * cf),
        -g * (st * ss * cf - ct * sf),
    ]
}

/// Angle of attack and sideslip of `O1`'s velocity `(u, v, w)` in body axes:
/// `α = atan2(−v, u)`, `β = atan2(w, √(u² + v²))`.
pub fn alpha_beta(u: f64, v: f64, w: f64) -> (f64, f64) {
    ((-v).atan2(u), w.atan2(u.hypot(v)))
}

/// The aerodynamic force on the fuselage in body axes for drag, lift and
/// side force of `a` at the body velocity `(u, v, w)`.
pub fn aero_force_body(a: &Aero, u: f64, v: f64, w: f64) -> Vec3 {
    let (al, be) = alpha_beta(u, v, w);
    let (sa, ca) = al.sin_cos();
    let (sb, cb) = be.sin_cos();
    let (d, l, y) = (a.drag, a.lift, a.side);
    [
        -d * cb * ca + l * sa - y * sb * ca,
        d * cb * sa + l * ca + y * sb * sa,
        -d * sb + y * cb,
    ]
}

/// Position and Euler-angle rates `(ẋ, ẏ, ż, θ̇, ψ̇, φ̇)`: the ground
/// components `C (u, v, w)` and the rates of the module documentation.
pub fn kinematics(state: &[f64; 12]) -> [f64; 6] {
    let [_, _, _, theta, psi, phi, u, v, w, p, q, r] = *state;
    let pos = mat_vec(&dcm_ground_from_body(theta, psi, phi), [u, v, w]);
    let (sf, cf) = phi.sin_cos();
    let (ss, cs) = psi.sin_cos();
    let a = q * sf + r * cf;
    [
        pos[0],
        pos[1],
        pos[2],
        a / cs,
        q * cf - r * sf,
        p + ss / cs * a,
    ]
}

/// The linear system `A x = b` for `x = (u̇, v̇, ẇ, ṗ, q̇, ṙ)` of the module
/// documentation, assembled body by body.
pub fn equations(
    p: &MgaParams,
    state: &[f64; 12],
    morph: &Morphing,
    aero: &Aero,
) -> ([[f64; 6]; 6], [f64; 6]) {
    let vel = [state[6], state[7], state[8]];
    let om = [state[9], state[10], state[11]];
    let gb = gravity_body(p.g, state[3], state[4], state[5]);
    let fa = aero_force_body(aero, vel[0], vel[1], vel[2]);
    let w_x_v = cross(om, vel);

    struct Body {
        m: f64,
        r: Vec3,
        r_dot: Vec3,
        r_ddot: Vec3,
        inertia: Mat3,
        force: Vec3,
        moment: Vec3,
    }
    let fuselage = Body {
        m: p.m_f,
        r: [0.0; 3],
        r_dot: [0.0; 3],
        r_ddot: [0.0; 3],
        inertia: [[p.ix, 0.0, 0.0], [0.0, p.iy, 0.0], [0.0, 0.0, p.iz]],
        force: add(fa, scale(gb, p.m_f)),
        moment: [aero.roll, aero.yaw, aero.pitch],
    };
    let segs = segments(p, morph).map(|s| Body {
        m: p.m_w,
        r: s.r,
        r_dot: s.r_dot,
        r_ddot: s.r_ddot,
        inertia: s.inertia,
        force: scale(gb, p.m_w),
        moment: [0.0; 3],
    });

    let mut a = [[0.0; 6]; 6];
    let mut b = [0.0; 6];
    for body in std::iter::once(&fuselage).chain(segs.iter()) {
        let m = body.m;
        let r = body.r;
        // k = ω × V + ω × (ω × r) + 2 ω × ṙ + r̈
        let k = add(
            add(w_x_v, cross(om, cross(om, r))),
            add(scale(cross(om, body.r_dot), 2.0), body.r_ddot),
        );
        let f = sub(body.force, scale(k, m));
        let rx = skew(r);
        let rxrx = mat_mul(&rx, &rx);
        for i in 0..3 {
            a[i][i] += m;
            for j in 0..3 {
                a[i][3 + j] -= m * rx[i][j];
                a[3 + i][j] += m * rx[i][j];
                a[3 + i][3 + j] += -m * rxrx[i][j] + body.inertia[i][j];
            }
        }
        let gyro = cross(om, mat_vec(&body.inertia, om));
        let mo = sub(add(cross(r, f), body.moment), gyro);
        for i in 0..3 {
            b[i] += f[i];
            b[3 + i] += mo[i];
        }
    }
    (a, b)
}

/// Body-axis derivatives of the speeds, `(u̇, v̇, ẇ, ṗ, q̇, ṙ)`.
pub fn accelerations(p: &MgaParams, state: &[f64; 12], morph: &Morphing, aero: &Aero) -> [f64; 6] {
    let (a, b) = equations(p, state, morph, aero);
    solve_linear(a, b)
}

/// Absolute accelerations (body components) of the four segments' mass
/// centres, `a_i = V̇ + ω × V + ω̇ × r_i + ω × (ω × r_i) + 2 ω × ṙ_i + r̈_i`,
/// for given speed derivatives `acc = (u̇, v̇, ẇ, ṗ, q̇, ṙ)`.
pub fn segment_accelerations(
    p: &MgaParams,
    state: &[f64; 12],
    morph: &Morphing,
    acc: &[f64; 6],
) -> [Vec3; 4] {
    let vel = [state[6], state[7], state[8]];
    let om = [state[9], state[10], state[11]];
    let a_o1 = add([acc[0], acc[1], acc[2]], cross(om, vel));
    let al = [acc[3], acc[4], acc[5]];
    segments(p, morph).map(|s| {
        add(
            add(a_o1, cross(al, s.r)),
            add(
                cross(om, cross(om, s.r)),
                add(scale(cross(om, s.r_dot), 2.0), s.r_ddot),
            ),
        )
    })
}

/// The actuator forces `F1..F4` that maintain the prescribed morphing
/// (positive pushing the segment outward along its slide direction).
pub fn actuator_forces(
    p: &MgaParams,
    state: &[f64; 12],
    morph: &Morphing,
    aero: &Aero,
) -> [f64; 4] {
    let acc = accelerations(p, state, morph, aero);
    let a = segment_accelerations(p, state, morph, &acc);
    let gb = gravity_body(p.g, state[3], state[4], state[5]);
    let (dl, dr) = slide_directions(p);
    let along = |i: usize, d: Vec3| p.m_w * dot(sub(a[i], gb), d);
    let f2 = along(1, dl);
    let f1 = f2 + along(0, dl);
    let f4 = along(3, dr);
    let f3 = f4 + along(2, dr);
    [f1, f2, f3, f4]
}

/// Time derivative of the state `[x, y, z, θ, ψ, φ, u, v, w, p, q, r]`.
pub fn rhs(p: &MgaParams, state: &[f64; 12], morph: &Morphing, aero: &Aero) -> [f64; 12] {
    let k = kinematics(state);
    let a = accelerations(p, state, morph, aero);
    let mut out = [0.0; 12];
    out[..6].copy_from_slice(&k);
    out[6..].copy_from_slice(&a);
    out
}

/// First moment of mass about `O1` in body axes, `Σ m_i r_i` (the fuselage
/// contributes nothing); the system mass centre is at `S / M_T`.
pub fn first_moment(p: &MgaParams, morph: &Morphing) -> Vec3 {
    segments(p, morph)
        .iter()
        .fold([0.0; 3], |s, seg| add(s, scale(seg.r, p.m_w)))
}

/// Composite inertia tensor of the five bodies about `O1`, body axes:
/// `diag(Ix, Iy, Iz) + Σ [I_i + m_w (|r_i|² 1 − r_i r_iᵀ)]`.
pub fn inertia_about_o1(p: &MgaParams, morph: &Morphing) -> Mat3 {
    let mut j = [[p.ix, 0.0, 0.0], [0.0, p.iy, 0.0], [0.0, 0.0, p.iz]];
    for s in segments(p, morph) {
        let rr = dot(s.r, s.r);
        for (a, row) in j.iter_mut().enumerate() {
            for (b, jab) in row.iter_mut().enumerate() {
                let delta = if a == b { rr } else { 0.0 };
                *jab += s.inertia[a][b] + p.m_w * (delta - s.r[a] * s.r[b]);
            }
        }
    }
    j
}

/// Total linear momentum in ground axes and total angular momentum about
/// the system mass centre in ground axes.
pub fn momenta(p: &MgaParams, state: &[f64; 12], morph: &Morphing) -> (Vec3, Vec3) {
    let c = dcm_ground_from_body(state[3], state[4], state[5]);
    let vel = [state[6], state[7], state[8]];
    let om = [state[9], state[10], state[11]];
    let rg = scale(first_moment(p, morph), 1.0 / p.total_mass());
    let fus_inertia = [[p.ix, 0.0, 0.0], [0.0, p.iy, 0.0], [0.0, 0.0, p.iz]];
    // fuselage: mass centre at O1 (r = 0), velocity V
    let mut lin = scale(vel, p.m_f);
    let mut ang = add(
        cross(scale(rg, -1.0), scale(vel, p.m_f)),
        mat_vec(&fus_inertia, om),
    );
    for s in segments(p, morph) {
        let v = add(add(vel, cross(om, s.r)), s.r_dot);
        lin = add(lin, scale(v, p.m_w));
        ang = add(
            ang,
            add(
                cross(sub(s.r, rg), scale(v, p.m_w)),
                mat_vec(&s.inertia, om),
            ),
        );
    }
    (mat_vec(&c, lin), mat_vec(&c, ang))
}

/// Total mechanical energy `T + V`: kinetic energy of the five bodies
/// (`½ m |v|² + ½ ωᵀ I ω` each) plus the gravitational potential
/// `Σ m g Y` with `Y` the ground height of each mass centre.
pub fn energy(p: &MgaParams, state: &[f64; 12], morph: &Morphing) -> f64 {
    let c = dcm_ground_from_body(state[3], state[4], state[5]);
    let vel = [state[6], state[7], state[8]];
    let om = [state[9], state[10], state[11]];
    let fus_inertia = [[p.ix, 0.0, 0.0], [0.0, p.iy, 0.0], [0.0, 0.0, p.iz]];
    let mut e = 0.5 * p.m_f * dot(vel, vel)
        + 0.5 * dot(om, mat_vec(&fus_inertia, om))
        + p.m_f * p.g * state[1];
    for s in segments(p, morph) {
        let v = add(add(vel, cross(om, s.r)), s.r_dot);
        let height = state[1] + mat_vec(&c, s.r)[1];
        e +=
            0.5 * p.m_w * dot(v, v) + 0.5 * dot(om, mat_vec(&s.inertia, om)) + p.m_w * p.g * height;
    }
    e
}

#[cfg(test)]
pub(crate) mod draws {
    //! Shared by the tests of [`super`] and of `reference::mga_paper`: the
    //! parameters they use and random states, morphing and loads.
    use super::{Aero, MgaParams, Morphing};
    use crate::reference::TestRng;

    /// The documented parameters but with `I1 ≠ I3`, so that the segments'
    /// products of inertia in body axes are non-zero and exercised.
    pub fn params() -> MgaParams {
        MgaParams {
            i3: 35.0,
            ..MgaParams::documented()
        }
    }

    /// A state in general flight; `x` and `z` random (±100 m) with
    /// `horizontal`, else 0 (and not drawn).
    pub fn random_state(rng: &mut TestRng, horizontal: bool) -> [f64; 12] {
        let horizontal_position = |rng: &mut TestRng| {
            if horizontal {
                rng.uniform(-100.0, 100.0)
            } else {
                0.0
            }
        };
        let x = horizontal_position(rng);
        let altitude = rng.uniform(0.0, 3.0e4);
        let z = horizontal_position(rng);
        [
            x,
            altitude,
            z,
            rng.uniform(-1.4, 1.4),
            rng.uniform(-1.3, 1.3),
            rng.uniform(-3.0, 3.0),
            rng.uniform(100.0, 2000.0),
            rng.uniform(-100.0, 100.0),
            rng.uniform(-100.0, 100.0),
            rng.uniform(-2.0, 2.0),
            rng.uniform(-2.0, 2.0),
            rng.uniform(-2.0, 2.0),
        ]
    }

    /// Independent random extensions, rates and accelerations of the four
    /// segments within the stroke.
    pub fn random_morphing(rng: &mut TestRng) -> Morphing {
        Morphing {
            delta: std::array::from_fn(|_| rng.uniform(0.0, 0.688)),
            delta_dot: std::array::from_fn(|_| rng.uniform(-0.6, 0.6)),
            delta_ddot: std::array::from_fn(|_| rng.uniform(-2.0, 2.0)),
        }
    }

    /// Random aerodynamic loads of every component.
    pub fn random_aero(rng: &mut TestRng) -> Aero {
        Aero::random(rng, [2.0e4, 5.0e4, 1.0e4, 2.0e3, 2.0e3, 5.0e3])
    }

    /// `n` seeded random states (`x`, `z` drawn), morphings and loads, each
    /// drawn in that order.
    pub fn random_points(seed: u64, n: usize) -> impl Iterator<Item = ([f64; 12], Morphing, Aero)> {
        let mut rng = TestRng::new(seed);
        (0..n).map(move |_| {
            let state = random_state(&mut rng, true);
            let morphing = random_morphing(&mut rng);
            (state, morphing, random_aero(&mut rng))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::draws::*;
    use super::*;
    use crate::reference::algebra::norm;
    use crate::reference::rigid_body::{self, RigidBody};
    use crate::reference::{rk4_step, TestRng};
    use kanegen_compare::nan_max;

    /// The state with time appended (`s[12] = t`) under [`manoeuvre`] and no
    /// aerodynamic load: its derivative.
    fn manoeuvre_rhs(p: &MgaParams, s: &[f64; 13]) -> [f64; 13] {
        let st: [f64; 12] = s[..12].try_into().unwrap();
        let d = rhs(p, &st, &manoeuvre(s[12]), &Aero::NONE);
        let mut out = [1.0; 13];
        out[..12].copy_from_slice(&d);
        out
    }

    /// A smooth asymmetric morphing manoeuvre: `Δ_k(t) = a_k + b_k sin(w_k t
    /// + c_k)`, within the 0..0.688 m stroke.
    fn manoeuvre(t: f64) -> Morphing {
        let a = [0.35, 0.3, 0.4, 0.35];
        let b = [0.3, 0.25, 0.2, 0.3];
        let w = [2.0, 3.1, 1.3, 2.7];
        let c = [0.0, 0.5, 1.0, 1.7];
        let mut m = Morphing::fixed([0.0; 4]);
        for k in 0..4 {
            let (s, co) = (w[k] * t + c[k]).sin_cos();
            m.delta[k] = a[k] + b[k] * s;
            m.delta_dot[k] = b[k] * w[k] * co;
            m.delta_ddot[k] = -b[k] * w[k] * w[k] * s;
        }
        m
    }

    /// The segment frames put axis 3 along the span and give the paper's
    /// body-axis inertias `cos²η I1 + sin²η I3` (roll), `I2` (yaw),
    /// `sin²η I1 + cos²η I3` (pitch); the two sides' products are opposite.
    #[test]
    fn segment_inertia_in_body_axes() {
        let p = params();
        let (s, c) = p.eta.sin_cos();
        let (l, r) = (segment_inertia(&p, true), segment_inertia(&p, false));
        let tol = 1e-12;
        assert!((l[0][0] - (c * c * p.i1 + s * s * p.i3)).abs() < tol);
        assert!((l[1][1] - p.i2).abs() < tol);
        assert!((l[2][2] - (s * s * p.i1 + c * c * p.i3)).abs() < tol);
        assert!((l[0][2] - s * c * (p.i3 - p.i1)).abs() < tol);
        assert!((l[0][2] + r[0][2]).abs() < tol && (l[2][0] - l[0][2]).abs() < tol);
        for i in 0..3 {
            for j in 0..3 {
                if i == j || (i, j) == (0, 2) || (i, j) == (2, 0) {
                    continue;
                }
                assert!(l[i][j].abs() < tol && r[i][j].abs() < tol);
            }
        }
        // The span direction (axis 3) is an eigenvector with eigenvalue I3.
        let (dl, dr) = slide_directions(&p);
        for (i, d) in [(l, dl), (r, dr)] {
            let id = mat_vec(&i, d);
            for k in 0..3 {
                assert!((id[k] - p.i3 * d[k]).abs() < tol);
            }
        }
    }

    #[test]
    fn gravity_and_euler_rates_match_the_dcm() {
        let mut rng = TestRng::new(3);
        let g = 9.81;
        let h = 1e-6;
        for _ in 0..100 {
            let s = random_state(&mut rng, true);
            let c = dcm_ground_from_body(s[3], s[4], s[5]);
            // g_b = Cᵀ (0, −g, 0)
            let gb = gravity_body(g, s[3], s[4], s[5]);
            let gt = mat_vec(&transpose(&c), [0.0, -g, 0.0]);
            for k in 0..3 {
                assert!((gb[k] - gt[k]).abs() < 1e-12);
            }
            // position rates C V, and Ċ = C [ω×] along the Euler rates
            let k = kinematics(&s);
            let cv = mat_vec(&c, [s[6], s[7], s[8]]);
            for i in 0..3 {
                assert!((k[i] - cv[i]).abs() < 1e-9);
            }
            let at =
                |e: f64| dcm_ground_from_body(s[3] + e * k[3], s[4] + e * k[4], s[5] + e * k[5]);
            let (cp, cm) = (at(h), at(-h));
            let want = mat_mul(&c, &skew([s[9], s[10], s[11]]));
            for i in 0..3 {
                for j in 0..3 {
                    let cdot = (cp[i][j] - cm[i][j]) / (2.0 * h);
                    assert!((cdot - want[i][j]).abs() < 1e-7, "Ċ[{i}][{j}]");
                }
            }
        }
    }

    /// `α`, `β` recover the velocity direction; drag opposes the velocity;
    /// drag, lift and side directions are orthonormal.
    #[test]
    fn aerodynamic_resolution() {
        let mut rng = TestRng::new(5);
        for _ in 0..100 {
            let v = [
                rng.uniform(-300.0, 300.0),
                rng.uniform(-300.0, 300.0),
                rng.uniform(-300.0, 300.0),
            ];
            let (al, be) = alpha_beta(v[0], v[1], v[2]);
            let vhat = [be.cos() * al.cos(), -be.cos() * al.sin(), be.sin()];
            for k in 0..3 {
                assert!((vhat[k] - v[k] / norm(v)).abs() < 1e-12);
            }
            let unit = |d, l, y| {
                aero_force_body(
                    &Aero {
                        drag: d,
                        lift: l,
                        side: y,
                        ..Aero::NONE
                    },
                    v[0],
                    v[1],
                    v[2],
                )
            };
            let (ed, el, ey) = (
                unit(1.0, 0.0, 0.0),
                unit(0.0, 1.0, 0.0),
                unit(0.0, 0.0, 1.0),
            );
            for k in 0..3 {
                assert!((ed[k] + vhat[k]).abs() < 1e-12);
            }
            for (a, b, want) in [
                (ed, ed, 1.0),
                (el, el, 1.0),
                (ey, ey, 1.0),
                (ed, el, 0.0),
                (ed, ey, 0.0),
                (el, ey, 0.0),
            ] {
                assert!((dot(a, b) - want).abs() < 1e-12);
            }
        }
    }

    /// `A` is the spatial inertia about `O1`: symmetric, its blocks are
    /// `M_T`, `[S×]` and the composite inertia about `O1`, and the
    /// composite inertia about the mass centre (parallel axes) is positive
    /// definite.
    #[test]
    fn system_matrix_is_the_spatial_inertia() {
        let p = params();
        for (s, m, aero) in random_points(23, 20) {
            let (a, _) = equations(&p, &s, &m, &aero);
            let sm = skew(first_moment(&p, &m));
            let j = inertia_about_o1(&p, &m);
            for (i, row) in a.iter().enumerate() {
                for (k, aik) in row.iter().enumerate() {
                    assert!((aik - a[k][i]).abs() < 1e-10);
                }
            }
            for i in 0..3 {
                for k in 0..3 {
                    let mt = if i == k { p.total_mass() } else { 0.0 };
                    assert!((a[i][k] - mt).abs() < 1e-10);
                    assert!((a[3 + i][k] - sm[i][k]).abs() < 1e-10);
                    assert!((a[3 + i][3 + k] - j[i][k]).abs() < 1e-9);
                }
            }
        }
    }

    /// Test (c): at rest in rotation, with the wings held still, the whole
    /// aircraft falls freely: `(u̇, v̇, ẇ) = g_b` whatever `V`, attitude and
    /// (asymmetric) extensions, `ω̇ = 0`, and the actuators carry nothing.
    /// With rotation and morphing the system mass centre still accelerates
    /// at exactly `g` (ground `(0, −g, 0)`).
    #[test]
    fn free_fall() {
        let p = params();
        let mut rng = TestRng::new(29);
        for _ in 0..100 {
            let mut s = random_state(&mut rng, true);
            s[9..12].copy_from_slice(&[0.0; 3]);
            let m = Morphing::fixed(std::array::from_fn(|_| rng.uniform(0.0, 0.688)));
            let acc = accelerations(&p, &s, &m, &Aero::NONE);
            let gb = gravity_body(p.g, s[3], s[4], s[5]);
            for k in 0..3 {
                assert!((acc[k] - gb[k]).abs() < 1e-11, "{acc:?} vs {gb:?}");
                assert!(acc[3 + k].abs() < 1e-12, "{acc:?}");
            }
            for f in actuator_forces(&p, &s, &m, &Aero::NONE) {
                assert!(f.abs() < 1e-9, "actuator force {f}");
            }

            let s = random_state(&mut rng, true);
            let m = random_morphing(&mut rng);
            let acc = accelerations(&p, &s, &m, &Aero::NONE);
            let seg = segment_accelerations(&p, &s, &m, &acc);
            let vel = [s[6], s[7], s[8]];
            let om = [s[9], s[10], s[11]];
            let a_o1 = add([acc[0], acc[1], acc[2]], cross(om, vel));
            let mut ma = scale(a_o1, p.m_f);
            for a in seg {
                ma = add(ma, scale(a, p.m_w));
            }
            let a_g = mat_vec(
                &dcm_ground_from_body(s[3], s[4], s[5]),
                scale(ma, 1.0 / p.total_mass()),
            );
            assert!(a_g[0].abs() < 1e-10 && a_g[2].abs() < 1e-10);
            assert!((a_g[1] + p.g).abs() < 1e-10, "{a_g:?}");
        }
    }

    /// The segment accelerations are the time derivatives of the segment
    /// velocities: central differences of the ground-frame velocity
    /// `C (V + ω × r_i + ṙ_i)` along an RK4 trajectory through a morphing
    /// manoeuvre agree with `C a_i`.
    #[test]
    fn segment_accelerations_are_velocity_derivatives() {
        let p = params();
        let aero = Aero::new([3.0e3, 1.5e4, -2.0e3], [300.0, -200.0, 800.0]);
        let f = |s: &[f64; 13]| -> [f64; 13] {
            let st: [f64; 12] = s[..12].try_into().unwrap();
            let d = rhs(&p, &st, &manoeuvre(s[12]), &aero);
            let mut out = [1.0; 13];
            out[..12].copy_from_slice(&d);
            out
        };
        let vel_ground = |s: &[f64; 13]| -> [Vec3; 4] {
            let m = manoeuvre(s[12]);
            let c = dcm_ground_from_body(s[3], s[4], s[5]);
            let om = [s[9], s[10], s[11]];
            segments(&p, &m)
                .map(|g| mat_vec(&c, add(add([s[6], s[7], s[8]], cross(om, g.r)), g.r_dot)))
        };
        let mut s = [
            0.0, 0.0, 0.0, 0.1, 0.2, -0.3, 250.0, -20.0, 10.0, 0.8, -0.5, 0.6, 0.0,
        ];
        let dt = 1e-4;
        let mut worst: f64 = 0.0;
        for step in 0..3000 {
            let s1 = rk4_step(f, &s, dt);
            if step % 500 == 1 {
                let s2 = rk4_step(f, &s1, dt);
                let (v0, v2) = (vel_ground(&s), vel_ground(&s2));
                let st: [f64; 12] = s1[..12].try_into().unwrap();
                let m = manoeuvre(s1[12]);
                let acc = accelerations(&p, &st, &m, &aero);
                let seg = segment_accelerations(&p, &st, &m, &acc);
                let c = dcm_ground_from_body(st[3], st[4], st[5]);
                for i in 0..4 {
                    let want = mat_vec(&c, seg[i]);
                    for k in 0..3 {
                        let fd = (v2[i][k] - v0[i][k]) / (2.0 * dt);
                        worst = nan_max(worst, (fd - want[k]).abs());
                    }
                }
            }
            s = s1;
        }
        assert!(worst < 1e-5, "worst |dv/dt − a| = {worst:e}");
    }

    /// Test (a): with no aerodynamic load and `g = 0`, the total linear
    /// momentum (ground axes) and the angular momentum about the system mass
    /// centre (ground axes) are conserved through an asymmetric morphing
    /// manoeuvre.
    #[test]
    fn momentum_conserved_while_morphing() {
        let p = MgaParams { g: 0.0, ..params() };
        let f = |s: &[f64; 13]| manoeuvre_rhs(&p, s);
        let mut s = [
            0.0, 0.0, 0.0, 0.2, -0.1, 0.4, 300.0, 15.0, -8.0, 1.0, 0.3, -0.6, 0.0,
        ];
        let mom = |s: &[f64; 13]| {
            let st: [f64; 12] = s[..12].try_into().unwrap();
            momenta(&p, &st, &manoeuvre(s[12]))
        };
        let (p0, h0) = mom(&s);
        let dt = 1e-3;
        let (mut dp, mut dh): (f64, f64) = (0.0, 0.0);
        for _ in 0..5000 {
            s = rk4_step(f, &s, dt);
            let (pl, h) = mom(&s);
            dp = nan_max(dp, norm(sub(pl, p0)) / norm(p0));
            dh = nan_max(dh, norm(sub(h, h0)) / norm(h0));
        }
        println!("momentum drift over 5 s: linear {dp:e}, angular {dh:e} (relative)");
        assert!(dp < 1e-12, "linear momentum drift {dp:e}");
        assert!(dh < 1e-10, "angular momentum drift {dh:e}");
        // The manoeuvre really did move the mass centre and change the
        // inertia (the body rates are not those of a rigid body).
        let st: [f64; 12] = s[..12].try_into().unwrap();
        assert!((st[9] - 1.0).abs() > 1e-3);
    }

    /// The power balance: `d(T + V)/dt = Σ F_k Δ̇_k + F_a · V + M_a · ω`,
    /// with `dT/dt = Σ m v_i · a_i + ω · I_i ω̇` and `dV/dt = −Σ m g_b · v_i`
    /// at random states (all loads on, asymmetric morphing).
    #[test]
    fn actuator_power_balances_energy_rate() {
        let p = params();
        for (s, m, aero) in random_points(31, 100) {
            let acc = accelerations(&p, &s, &m, &aero);
            let seg_a = segment_accelerations(&p, &s, &m, &acc);
            let gb = gravity_body(p.g, s[3], s[4], s[5]);
            let vel = [s[6], s[7], s[8]];
            let om = [s[9], s[10], s[11]];
            let al = [acc[3], acc[4], acc[5]];
            let a_o1 = add([acc[0], acc[1], acc[2]], cross(om, vel));
            let fus = [[p.ix, 0.0, 0.0], [0.0, p.iy, 0.0], [0.0, 0.0, p.iz]];
            let mut de = p.m_f * dot(vel, sub(a_o1, gb)) + dot(om, mat_vec(&fus, al));
            for (g, a) in segments(&p, &m).iter().zip(seg_a) {
                let v = add(add(vel, cross(om, g.r)), g.r_dot);
                de += p.m_w * dot(v, sub(a, gb)) + dot(om, mat_vec(&g.inertia, al));
            }
            let f = actuator_forces(&p, &s, &m, &aero);
            let fa = aero_force_body(&aero, vel[0], vel[1], vel[2]);
            let power: f64 = (0..4).map(|k| f[k] * m.delta_dot[k]).sum::<f64>()
                + dot(fa, vel)
                + dot([aero.roll, aero.yaw, aero.pitch], om);
            crate::assert_each_below("dE/dt vs power", &[de], &[power], |w| {
                1e-8 * (1.0 + w.abs())
            });
        }
    }

    /// The same balance along a trajectory: `E(t) − E(0)` equals the
    /// actuator work `∫ Σ F_k Δ̇_k dt` (Simpson on the RK4 grid), `g ≠ 0`.
    #[test]
    fn actuator_work_along_a_trajectory() {
        let p = params();
        let f = |s: &[f64; 13]| manoeuvre_rhs(&p, s);
        let power = |s: &[f64; 13]| {
            let st: [f64; 12] = s[..12].try_into().unwrap();
            let m = manoeuvre(s[12]);
            let fk = actuator_forces(&p, &st, &m, &Aero::NONE);
            (0..4).map(|k| fk[k] * m.delta_dot[k]).sum::<f64>()
        };
        let en = |s: &[f64; 13]| {
            let st: [f64; 12] = s[..12].try_into().unwrap();
            energy(&p, &st, &manoeuvre(s[12]))
        };
        let mut s = [
            0.0, 1.0e4, 0.0, 0.1, 0.2, -0.3, 250.0, -20.0, 10.0, 0.8, -0.5, 0.6, 0.0,
        ];
        let e0 = en(&s);
        let dt = 1e-3;
        let mut work = 0.0;
        let mut total_abs = 0.0;
        for _ in 0..1000 {
            let s1 = rk4_step(f, &s, dt);
            let s2 = rk4_step(f, &s1, dt);
            let (p0, p1, p2) = (power(&s), power(&s1), power(&s2));
            work += 2.0 * dt / 6.0 * (p0 + 4.0 * p1 + p2);
            total_abs += 2.0 * dt * p1.abs();
            s = s2;
        }
        let de = en(&s) - e0;
        println!("E − E0 = {de}, actuator work = {work} (∫|P| = {total_abs})");
        assert!(total_abs > 10.0, "the actuators did little work");
        assert!((de - work).abs() < 1e-6 * total_abs, "{de} vs {work}");
    }

    /// Test (b): with the extensions held fixed the aircraft is one rigid
    /// body. Build it independently as a [`RigidBody`] about its mass centre
    /// `G` (parallel-axis theorem), in that module's axes (`x` forward, `y`
    /// right, `z` down: `x′ = x`, `y′ = z`, `z′ = −y`), apply the loads
    /// there (gravity through `G`, the aerodynamic moment transferred from
    /// `O1` to `G`), and transfer the accelerations back to `O1`:
    /// `V̇_O1 = V̇_G − ω̇ × r_G`. Symmetric and asymmetric extensions.
    #[test]
    fn fixed_wings_are_a_rigid_body() {
        let p = params();
        let t = [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]];
        let tt = transpose(&t);
        let mut rng = TestRng::new(37);
        for case in 0..200 {
            let mut d: [f64; 4] = std::array::from_fn(|_| rng.uniform(0.0, 0.688));
            if case % 2 == 0 {
                d[2] = d[0];
                d[3] = d[1];
            }
            let m = Morphing::fixed(d);
            let s = random_state(&mut rng, true);
            let aero = random_aero(&mut rng);
            let mt = p.total_mass();
            let rg = scale(first_moment(&p, &m), 1.0 / mt);
            let j_o1 = inertia_about_o1(&p, &m);
            let mut j_g = j_o1;
            for a in 0..3 {
                for b in 0..3 {
                    let delta = if a == b { dot(rg, rg) } else { 0.0 };
                    j_g[a][b] -= mt * (delta - rg[a] * rg[b]);
                }
            }
            let jp = mat_mul(&t, &mat_mul(&j_g, &tt));
            let body = RigidBody::from_inertia_matrix(mt, &jp);
            let vel = [s[6], s[7], s[8]];
            let om = [s[9], s[10], s[11]];
            let v_g = add(vel, cross(om, rg));
            let fa = aero_force_body(&aero, vel[0], vel[1], vel[2]);
            let force = add(fa, scale(gravity_body(p.g, s[3], s[4], s[5]), mt));
            let m_g = sub([aero.roll, aero.yaw, aero.pitch], cross(rg, fa));
            let (vd, wd) = rigid_body::body_accelerations(
                &body,
                mat_vec(&t, v_g),
                mat_vec(&t, om),
                mat_vec(&t, force),
                mat_vec(&t, m_g),
            );
            let al = mat_vec(&tt, wd);
            let v_o1 = sub(mat_vec(&tt, vd), cross(al, rg));
            let want = [v_o1[0], v_o1[1], v_o1[2], al[0], al[1], al[2]];
            let got = accelerations(&p, &s, &m, &aero);
            let what = format!("case {case}");
            crate::assert_each_below(&what, &got, &want, |w| 1e-9 * (1.0 + w.abs()));
            if case % 2 == 0 {
                // symmetric: the mass centre is on the body x axis and the
                // composite inertia has no products
                assert!(rg[1].abs() < 1e-15 && rg[2].abs() < 1e-14);
                assert!(j_o1[0][2].abs() < 1e-11 && j_o1[0][1] == 0.0 && j_o1[1][2] == 0.0);
            }
        }
    }

    /// A random point of symmetric (longitudinal) flight, drawn in this
    /// order: a state with `z, ψ, φ, w, p, q` zero, a morphing whose right
    /// segments move as the left ones, and a load with no side force, roll
    /// or yaw moment.
    fn symmetric_point(rng: &mut TestRng) -> ([f64; 12], Morphing, Aero) {
        let mut s = random_state(rng, true);
        for k in [2, 4, 5, 8, 9, 10] {
            s[k] = 0.0; // z, ψ, φ, w, p, q
        }
        let mut m = random_morphing(rng);
        for x in [&mut m.delta, &mut m.delta_dot, &mut m.delta_ddot] {
            x[2] = x[0];
            x[3] = x[1];
        }
        let aero = Aero {
            side: 0.0,
            roll: 0.0,
            yaw: 0.0,
            ..random_aero(rng)
        };
        (s, m, aero)
    }

    /// Symmetric morphing in symmetric (longitudinal) flight keeps the
    /// motion in the plane of symmetry: `ẇ = ṗ = q̇ = 0`, and the left and
    /// right actuators carry equal forces.
    #[test]
    fn symmetric_morphing_keeps_longitudinal_flight() {
        let p = params();
        let mut rng = TestRng::new(41);
        for _ in 0..100 {
            let (s, m, aero) = symmetric_point(&mut rng);
            let acc = accelerations(&p, &s, &m, &aero);
            for k in [2, 3, 4] {
                assert!(acc[k].abs() < 1e-10, "{acc:?}");
            }
            let f = actuator_forces(&p, &s, &m, &aero);
            assert!(
                (f[0] - f[2]).abs() < 1e-8 && (f[1] - f[3]).abs() < 1e-8,
                "{f:?}"
            );
        }
    }
}
