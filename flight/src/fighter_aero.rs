//! An aerodynamic and propulsion model of a thrust-vectoring combat aircraft
//! for seed 001 (Mukherjee & Sinha, *Extreme aircraft maneuver under sudden
//! lateral CG movement*, Aerosp. Sci. Technol. 2017), with the structure of
//! the paper's Appendix C:
//!
//! ```text
//! C_X = C_X,α(α) + C_X,β(α,β) + C_X,δe(α) δe                    (+ C_X,q q̂, see below)
//! C_Y = C_Y,β(α,β) + C_Y,p(α) p̂ + C_Y,r(α) r̂ + C_Y,δa(α) δa + C_Y,δr(α) δr
//! C_Z = C_Z,α(α) + C_Z,β(α,β) + C_Z,q(α) q̂ + C_Z,δe(α) δe
//! C_l = C_l,β(α,β) + C_l,p(α) p̂ + C_l,r(α) r̂ + C_l,δa(α) δa + C_l,δr(α) δr
//! C_m = C_m,α(α) + C_m,q(α) q̂ + C_m,α̇ α̇̂ + C_m,δe(α) δe
//! C_n = C_n,β(α,β) + C_n,p(α) p̂ + C_n,r(α) r̂ + C_n,δa(α) δa + C_n,δr(α) δr
//! ```
//!
//! with `p̂ = p b/(2V)`, `q̂ = q c̄/(2V)`, `r̂ = r b/(2V)`, `α̇̂ = α̇ c̄/(2V)`.
//!
//! The paper's tables (its ref. \[21\]) are not available. The tables here
//! are a reduction of the F-16 low-speed wind-tunnel data of NASA TP-1538
//! (Nguyen, Ogburn, Gilbert, Kibler, Brown, Deal, 1979) as distributed with
//! the University of Minnesota F-16 simulation (leading-edge flap at 0°):
//! the β = 0 slices, least-squares control slopes, β-increments symmetrised
//! (C_X, C_Z) or antisymmetrised (C_Y, C_l, C_n) over ±β, the damping
//! derivatives as tabulated (with Morelli's correction of C_Y,p at 45°),
//! α from −10° to 90° (18 points), |β| ≤ 30° (0, 4, 10, 20, 30°). The
//! nondimensional coefficients are applied to the paper's aircraft
//! (Appendix C geometry). Every choice is documented, value by value, in
//! `docs/seed001-aero.md`.
//!
//! Axes: body axes x forward, y right, z down, origin at the reference point
//! o in the plane of symmetry. Forces and moments are about o. Signs follow
//! the data source: δe > 0 (stabilator trailing edge down) gives C_m < 0,
//! δa > 0 gives C_l < 0, δr > 0 gives C_n < 0; the thrust-vector
//! deflections follow the same rule (δp > 0 pitches the nose down, δy > 0
//! yaws it left).
//!
//! Inputs are saturated into the tables (α to −10°…90°, |β| to 30°);
//! everything is total and panic-free.

use crate::atmosphere::{us1976, Atmosphere, AtmosphereError};
use crate::saturate;
use crate::vec3::{cross, Mat3, Vec3};

const DEG: f64 = core::f64::consts::PI / 180.0;

/// α breakpoints of the tables, degrees.
pub const ALPHA_BREAKPOINTS_DEG: [f64; 18] = [
    -10.0, -5.0, 0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0, 45.0, 50.0, 55.0, 60.0, 70.0,
    80.0, 90.0,
];

/// |β| breakpoints of the sideslip tables, degrees (the β = 0 row is zero).
pub const BETA_BREAKPOINTS_DEG: [f64; 5] = [0.0, 4.0, 10.0, 20.0, 30.0];

/// The data's moment reference, fraction of c̄ from the leading edge of
/// the mean aerodynamic chord (see [`FighterAero::reference_shift`]).
pub const DATA_REFERENCE_CHORD_FRACTION: f64 = 0.35;

/// Reference geometry, m and m².
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Geometry {
    /// Wing reference area S, m².
    pub s_ref: f64,
    /// Wing span b, m.
    pub b_ref: f64,
    /// Mean aerodynamic chord c̄, m.
    pub c_ref: f64,
}

impl Geometry {
    /// The paper's Appendix C: S = 39.90 m², b = 11.80 m, c̄ = 4.4 m (as
    /// printed; S/b = 3.38 m, see `docs/seed001-aero.md` on its
    /// plausibility).
    pub const PAPER: Self = Self {
        s_ref: 39.90,
        b_ref: 11.80,
        c_ref: 4.4,
    };
}

/// Mass, inertia about o and centre of gravity of the aircraft.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassProperties {
    /// Mass m, kg.
    pub mass: f64,
    /// Inertia matrix about o in body axes (`[[Ixx, −Ixy, −Ixz], …]`, i.e.
    /// the matrix itself, products of inertia with their sign), kg m².
    pub inertia: Mat3,
    /// Position of the centre of gravity from o, body axes, m.
    pub cg: Vec3,
}

impl MassProperties {
    /// The paper's Appendix C aircraft: 24 000 kg, Ixx = 3.512e4,
    /// Iyy = 2.643e5, Izz = 2.911e5 kg m² (no product of inertia is
    /// printed: Ixz = 0), CG at o.
    pub const PAPER: Self = Self {
        mass: 24_000.0,
        inertia: [
            [3.512e4, 0.0, 0.0],
            [0.0, 2.643e5, 0.0],
            [0.0, 0.0, 2.911e5],
        ],
        cg: [0.0, 0.0, 0.0],
    };

    /// These properties with a point mass `m` (kg) added at `r` (m from
    /// o): the new mass, CG, and inertia about o (`+ m (|r|² E − r rᵀ)`).
    /// A negative `m` removes a point mass (a store that leaves).
    pub fn with_point_mass(&self, m: f64, r: [f64; 3]) -> Self {
        let total = self.mass + m;
        let mut cg = [0.0; 3];
        for (c, (own, add)) in cg.iter_mut().zip(self.cg.iter().zip(r.iter())) {
            *c = if total != 0.0 {
                (self.mass * own + m * add) / total
            } else {
                0.0
            };
        }
        Self {
            mass: total,
            inertia: mat_add(&self.inertia, &point_inertia(m, &r)),
            cg,
        }
    }

    /// The inertia about the CG in body axes (parallel-axis theorem):
    /// `I_cg = I_o − m (|r|² E − r rᵀ)`.
    pub fn inertia_about_cg(&self) -> [[f64; 3]; 3] {
        mat_add(&self.inertia, &point_inertia(-self.mass, &self.cg))
    }
}

/// `m (|r|² E − r rᵀ)`.
pub(crate) fn point_inertia(m: f64, r: &[f64; 3]) -> [[f64; 3]; 3] {
    let [x, y, z] = *r;
    let r2 = x * x + y * y + z * z;
    [
        [m * (r2 - x * x), -m * x * y, -m * x * z],
        [-m * y * x, m * (r2 - y * y), -m * y * z],
        [-m * z * x, -m * z * y, m * (r2 - z * z)],
    ]
}

pub(crate) fn mat_add(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut out = [[0.0; 3]; 3];
    for (o, (ra, rb)) in out.iter_mut().zip(a.iter().zip(b.iter())) {
        for (x, (p, q)) in o.iter_mut().zip(ra.iter().zip(rb.iter())) {
            *x = p + q;
        }
    }
    out
}

/// Two afterburning engines with pitch and yaw thrust vectoring.
///
/// Thrust `T = δT T_max,SL σ^n (1 + k_M M)` (σ = ρ/ρ0, δT ∈ [0, 1] of full
/// afterburner), along the nozzle direction
/// `[cos δp cos δy, cos δp sin δy, −sin δp]` at the nozzle point
/// `(x_n, 0, z_n)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Propulsion {
    /// Sea-level static thrust at full throttle (both engines), N.
    pub max_thrust_sl: f64,
    /// Density-ratio exponent n.
    pub density_exponent: f64,
    /// Ram gain k_M (thrust grows by k_M per unit Mach).
    pub mach_gain: f64,
    /// x of the nozzles from o, m (negative: aft).
    pub nozzle_x: f64,
    /// z of the nozzles from o, m (0: thrust line through o).
    pub nozzle_z: f64,
}

/// Sea-level density of the US 1976 atmosphere, kg/m³.
const RHO0: f64 = 1.225;

impl Propulsion {
    /// Values for the paper's aircraft (`docs/seed001-aero.md`): 245 kN
    /// sea-level maximum thrust — two engines of the class of the Saturn
    /// AL-31FP (published static thrust 122.6 kN with afterburner each), the
    /// thrust-vectoring engines of the Su-30MKI, a ≈ 25 t fighter —
    /// thrust-to-weight 1.04 at 24 t; n = 0.7, k_M = 0.25, nozzles 6.0 m
    /// behind o on the thrust line through o.
    pub const PAPER: Self = Self {
        max_thrust_sl: 245_000.0,
        density_exponent: 0.7,
        mach_gain: 0.25,
        nozzle_x: -6.0,
        nozzle_z: 0.0,
    };

    /// Maximum thrust at this atmosphere and Mach number, N.
    pub fn max_thrust(&self, atmosphere: &Atmosphere, mach: f64) -> f64 {
        let sigma = atmosphere.density_kg_m3 / RHO0;
        let sigma = if sigma > 0.0 { sigma } else { 0.0 };
        let m = saturate(mach, 0.0, 2.0);
        self.max_thrust_sl * libm::pow(sigma, self.density_exponent) * (1.0 + self.mach_gain * m)
    }

    /// Thrust for throttle `throttle` (saturated to 0..=1), N.
    pub fn thrust(&self, throttle: f64, atmosphere: &Atmosphere, mach: f64) -> f64 {
        saturate(throttle, 0.0, 1.0) * self.max_thrust(atmosphere, mach)
    }

    /// Force and moment about o (body axes) of thrust `thrust` (N) vectored
    /// by `pitch` (δp) and `yaw` (δy), rad.
    pub fn loads(&self, thrust: f64, pitch: f64, yaw: f64) -> Loads {
        let (sp, cp) = (libm::sin(pitch), libm::cos(pitch));
        let (sy, cy) = (libm::sin(yaw), libm::cos(yaw));
        let force = [thrust * cp * cy, thrust * cp * sy, -thrust * sp];
        let arm = [self.nozzle_x, 0.0, self.nozzle_z];
        Loads {
            force,
            moment: cross(&arm, &force),
        }
    }
}

/// Multipliers on the aerodynamic data, per coefficient
/// (`[C_X, C_Y, C_Z, C_l, C_m, C_n]`) and per group of terms: static (the
/// α, β terms), damping (rate terms) and control (deflection terms). The
/// paper flies with ±10 % random uncertainty on the aerodynamic data:
/// [`AeroUncertainty::random`] draws every multiplier uniformly from
/// `1 ± level`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AeroUncertainty {
    /// Multipliers on the static terms.
    pub static_terms: [f64; 6],
    /// Multipliers on the rate (damping) terms.
    pub damping: [f64; 6],
    /// Multipliers on the control terms.
    pub control: [f64; 6],
}

impl AeroUncertainty {
    /// Every multiplier 1.
    pub const NOMINAL: Self = Self {
        static_terms: [1.0; 6],
        damping: [1.0; 6],
        control: [1.0; 6],
    };

    /// Multipliers `1 + level · u` from 18 samples `u` (clamped to
    /// [−1, 1]): the first six scale the static terms, the next six the
    /// damping, the last six the control terms.
    pub fn from_samples(samples: &[f64; 18], level: f64) -> Self {
        let mut out = Self::NOMINAL;
        let targets = out
            .static_terms
            .iter_mut()
            .chain(out.damping.iter_mut())
            .chain(out.control.iter_mut());
        for (t, u) in targets.zip(samples.iter()) {
            *t = 1.0 + level * saturate(*u, -1.0, 1.0);
        }
        out
    }

    /// Multipliers drawn uniformly from `1 ± level` with a SplitMix64
    /// generator seeded by `seed` (deterministic, no_std).
    pub fn random(seed: u64, level: f64) -> Self {
        let mut state = seed;
        let mut samples = [0.0; 18];
        for s in samples.iter_mut() {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            // 53 random bits → [0, 1) → [−1, 1)
            let unit = (z >> 11) as f64 / (1u64 << 53) as f64;
            *s = 2.0 * unit - 1.0;
        }
        Self::from_samples(&samples, level)
    }
}

impl Default for AeroUncertainty {
    fn default() -> Self {
        Self::NOMINAL
    }
}

/// The aerodynamic model: tables (module constants), geometry, moment
/// reference and uncertainty multipliers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FighterAero {
    /// Reference geometry.
    pub geometry: Geometry,
    /// Distance of o ahead of the data's moment reference (0.35 c̄), in
    /// fractions of c̄: the moments about o are
    /// `C_m,o = C_m + Δ C_Z`, `C_n,o = C_n − Δ (c̄/b) C_Y` (the transfer of
    /// the UMN F-16 model). 0 keeps o at 0.35 c̄ (near-neutral: the
    /// data's relaxed static stability); 0.05 puts o at 0.30 c̄,
    /// statically stable (and costs the cobra its top, see the docs).
    pub reference_shift: f64,
    /// `C_m,α̇`, per `α̇ c̄/(2V)` (0: the forced-oscillation C_m,q of the data
    /// already contains it).
    pub cm_alpha_dot: f64,
    /// Multipliers on the data.
    pub uncertainty: AeroUncertainty,
}

impl FighterAero {
    /// The model of `docs/seed001-aero.md`: the paper's geometry, o at the
    /// data's reference 0.35 c̄ (the F-16's relaxed static stability),
    /// C_m,α̇ = 0, no uncertainty.
    pub const PAPER: Self = Self {
        geometry: Geometry::PAPER,
        reference_shift: 0.0,
        cm_alpha_dot: 0.0,
        uncertainty: AeroUncertainty::NOMINAL,
    };

    /// These tables with other multipliers.
    pub fn with_uncertainty(&self, uncertainty: AeroUncertainty) -> Self {
        Self {
            uncertainty,
            ..*self
        }
    }
}

impl Default for FighterAero {
    fn default() -> Self {
        Self::PAPER
    }
}

/// The flight state the coefficients depend on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AeroState {
    /// Angle of attack α, rad.
    pub alpha: f64,
    /// Sideslip β, rad.
    pub beta: f64,
    /// Airspeed V, m/s.
    pub airspeed: f64,
    /// Body rates p, q, r, rad/s.
    pub rates: [f64; 3],
    /// α̇, rad/s (only with a non-zero [`FighterAero::cm_alpha_dot`]).
    pub alpha_dot: f64,
}

/// Aerodynamic surface deflections, rad.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Surfaces {
    /// Stabilator δe (trailing edge down > 0).
    pub elevator: f64,
    /// Aileron δa (> 0 rolls left).
    pub aileron: f64,
    /// Rudder δr (> 0 yaws left).
    pub rudder: f64,
}

/// Body-axis force and moment coefficients about o.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Coefficients {
    /// Axial force along x.
    pub c_x: f64,
    /// Side force along y.
    pub c_y: f64,
    /// Normal force along z.
    pub c_z: f64,
    /// Rolling moment (on S b).
    pub c_l: f64,
    /// Pitching moment (on S c̄).
    pub c_m: f64,
    /// Yawing moment (on S b).
    pub c_n: f64,
}

/// The coefficients' derivatives with respect to the surfaces at one
/// (α, β), 1/rad, about o (the model is linear in the deflections, so
/// these are exact).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ControlDerivatives {
    /// `∂C_X/∂δe`.
    pub cx_de: f64,
    /// `∂C_Z/∂δe`.
    pub cz_de: f64,
    /// `∂C_m/∂δe` (with the reference transfer).
    pub cm_de: f64,
    /// `∂C_Y/∂δa`.
    pub cy_da: f64,
    /// `∂C_Y/∂δr`.
    pub cy_dr: f64,
    /// `∂C_l/∂δa`.
    pub cl_da: f64,
    /// `∂C_l/∂δr`.
    pub cl_dr: f64,
    /// `∂C_n/∂δa` (with the reference transfer).
    pub cn_da: f64,
    /// `∂C_n/∂δr` (with the reference transfer).
    pub cn_dr: f64,
}

/// A force and a moment in body axes, N and N m.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Loads {
    /// Force, N.
    pub force: [f64; 3],
    /// Moment about o, N m.
    pub moment: [f64; 3],
}

impl Loads {
    /// The sum of two loads (same reference point).
    pub fn plus(&self, other: &Loads) -> Loads {
        let mut out = *self;
        for (a, b) in out.force.iter_mut().zip(other.force.iter()) {
            *a += b;
        }
        for (a, b) in out.moment.iter_mut().zip(other.moment.iter()) {
            *a += b;
        }
        out
    }
}

/// Why the aerodynamic model could not be evaluated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FighterAeroError {
    /// An input is NaN or infinite.
    NonFinite,
    /// The airspeed is not positive.
    NonPositiveAirspeed,
}

impl_display! {
    FighterAeroError,
    NonFinite => "non-finite aerodynamic input",
    NonPositiveAirspeed => "airspeed must be positive",
}

/// Where α falls in the table: the lower breakpoint's index and the
/// fraction towards the next one.
#[derive(Clone, Copy, Debug)]
struct Weight {
    index: usize,
    frac: f64,
}

fn weight(x: f64, breakpoints: &[f64]) -> Weight {
    let first = breakpoints.first().copied().unwrap_or(0.0);
    let last = breakpoints.last().copied().unwrap_or(0.0);
    let x = saturate(x, first, last);
    let mut out = Weight {
        index: 0,
        frac: 0.0,
    };
    for (i, pair) in breakpoints.windows(2).enumerate() {
        if let [lo, hi] = *pair {
            if x >= lo && x <= hi {
                out = Weight {
                    index: i,
                    frac: if hi > lo { (x - lo) / (hi - lo) } else { 0.0 },
                };
                break;
            }
        }
    }
    out
}

fn interp(table: &[f64; 18], w: Weight) -> f64 {
    let lo = table.get(w.index).copied().unwrap_or(0.0);
    let hi = table.get(w.index + 1).copied().unwrap_or(lo);
    lo + w.frac * (hi - lo)
}

/// Bilinear interpolation in (|β|, α) of a sideslip table whose β = 0 row
/// is zero.
fn interp_beta(grid: &[[f64; 18]; 4], wa: Weight, wb: Weight) -> f64 {
    let row = |j: usize| -> f64 {
        if j == 0 {
            0.0
        } else {
            grid.get(j - 1).map(|r| interp(r, wa)).unwrap_or(0.0)
        }
    };
    let lo = row(wb.index);
    let hi = row(wb.index + 1);
    lo + wb.frac * (hi - lo)
}

fn sign(x: f64) -> f64 {
    if x < 0.0 {
        -1.0
    } else {
        1.0
    }
}

impl FighterAero {
    /// The surface derivatives at (α, β), 1/rad, about o, with the
    /// control multipliers applied.
    pub fn control_derivatives(&self, alpha: f64, beta: f64) -> ControlDerivatives {
        let _ = beta; // the control tables are the β = 0 slices
        let wa = weight(alpha / DEG, &ALPHA_BREAKPOINTS_DEG);
        let u = &self.uncertainty.control;
        let [ux, uy, uz, ul, um, un] = *u;
        let shift = self.reference_shift;
        let cb = self.geometry.c_ref / self.geometry.b_ref;
        let cx_de = ux * interp(&CX_DE, wa);
        let cz_de = uz * interp(&CZ_DE, wa);
        let cy_da = uy * interp(&CY_DA, wa);
        let cy_dr = uy * interp(&CY_DR, wa);
        ControlDerivatives {
            cx_de,
            cz_de,
            cm_de: um * interp(&CM_DE, wa) + shift * cz_de,
            cy_da,
            cy_dr,
            cl_da: ul * interp(&CL_DA, wa),
            cl_dr: ul * interp(&CL_DR, wa),
            cn_da: un * interp(&CN_DA, wa) - shift * cb * cy_da,
            cn_dr: un * interp(&CN_DR, wa) - shift * cb * cy_dr,
        }
    }

    /// The coefficients about o.
    pub fn coefficients(
        &self,
        state: &AeroState,
        surfaces: &Surfaces,
    ) -> Result<Coefficients, FighterAeroError> {
        let [p, q, r] = state.rates;
        let inputs = [
            state.alpha,
            state.beta,
            state.airspeed,
            p,
            q,
            r,
            state.alpha_dot,
            surfaces.elevator,
            surfaces.aileron,
            surfaces.rudder,
        ];
        if inputs.iter().any(|x| !x.is_finite()) {
            return Err(FighterAeroError::NonFinite);
        }
        if state.airspeed <= 0.0 {
            return Err(FighterAeroError::NonPositiveAirspeed);
        }
        let g = &self.geometry;
        let two_v = 2.0 * state.airspeed;
        let (ph, qh, rh) = (
            p * g.b_ref / two_v,
            q * g.c_ref / two_v,
            r * g.b_ref / two_v,
        );
        let adh = state.alpha_dot * g.c_ref / two_v;

        let wa = weight(state.alpha / DEG, &ALPHA_BREAKPOINTS_DEG);
        let wb = weight(libm::fabs(state.beta) / DEG, &BETA_BREAKPOINTS_DEG);
        let sb = sign(state.beta);
        let us = &self.uncertainty.static_terms;
        let ud = &self.uncertainty.damping;
        let [sx, sy, sz, sl, sm, sn] = *us;
        let [dx, dy, dz, dl, dm, dn] = *ud;
        let c = self.control_derivatives(state.alpha, state.beta);
        let (de, da, dr) = (surfaces.elevator, surfaces.aileron, surfaces.rudder);

        // X and Z: static (α and β tables) and pitch damping, times their
        // multipliers s and d
        let longitudinal =
            |alpha: &[f64; 18], beta: &[[f64; 18]; 4], q: &[f64; 18], s: f64, d: f64| {
                s * (interp(alpha, wa) + interp_beta(beta, wa, wb)) + d * interp(q, wa) * qh
            };
        // Y, l and n: static (odd in β) and roll and yaw damping
        let lateral = |beta: &[[f64; 18]; 4], p: &[f64; 18], r: &[f64; 18], s: f64, d: f64| {
            s * sb * interp_beta(beta, wa, wb) + d * (interp(p, wa) * ph + interp(r, wa) * rh)
        };
        let c_x = longitudinal(&CX_ALPHA, &CX_BETA, &CX_Q, sx, dx) + c.cx_de * de;
        let c_y = lateral(&CY_BETA, &CY_P, &CY_R, sy, dy) + c.cy_da * da + c.cy_dr * dr;
        let c_z = longitudinal(&CZ_ALPHA, &CZ_BETA, &CZ_Q, sz, dz) + c.cz_de * de;
        let c_l = lateral(&CL_BETA, &CL_P, &CL_R, sl, dl) + c.cl_da * da + c.cl_dr * dr;
        // The surface derivatives already carry the reference transfer;
        // transfer the rest here.
        let shift = self.reference_shift;
        let cb = g.c_ref / g.b_ref;
        let c_z_free = c_z - c.cz_de * de;
        let c_y_free = c_y - c.cy_da * da - c.cy_dr * dr;
        let c_m = sm * interp(&CM_ALPHA, wa)
            + dm * (interp(&CM_Q, wa) * qh + self.cm_alpha_dot * adh)
            + shift * c_z_free
            + c.cm_de * de;
        let c_n = lateral(&CN_BETA, &CN_P, &CN_R, sn, dn) - shift * cb * c_y_free
            + c.cn_da * da
            + c.cn_dr * dr;
        Ok(Coefficients {
            c_x,
            c_y,
            c_z,
            c_l,
            c_m,
            c_n,
        })
    }

    /// Aerodynamic force and moment about o, body axes, at dynamic
    /// pressure `dynamic_pressure` (Pa).
    pub fn loads(
        &self,
        state: &AeroState,
        surfaces: &Surfaces,
        dynamic_pressure: f64,
    ) -> Result<Loads, FighterAeroError> {
        if !dynamic_pressure.is_finite() {
            return Err(FighterAeroError::NonFinite);
        }
        let c = self.coefficients(state, surfaces)?;
        let g = &self.geometry;
        let qs = dynamic_pressure * g.s_ref;
        Ok(Loads {
            force: [qs * c.c_x, qs * c.c_y, qs * c.c_z],
            moment: [
                qs * g.b_ref * c.c_l,
                qs * g.c_ref * c.c_m,
                qs * g.b_ref * c.c_n,
            ],
        })
    }
}

/// A trimmed wings-level, straight and level flight condition.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trim {
    /// Angle of attack (= pitch angle), rad.
    pub alpha: f64,
    /// Stabilator δe, rad.
    pub elevator: f64,
    /// Throttle δT, fraction of full afterburner.
    pub throttle: f64,
    /// Thrust, N.
    pub thrust: f64,
    /// True airspeed, m/s.
    pub airspeed: f64,
    /// Dynamic pressure, Pa.
    pub dynamic_pressure: f64,
    /// The atmosphere at the trim altitude.
    pub atmosphere: Atmosphere,
}

/// Why [`trim_level_flight`] found no trim.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TrimError {
    /// The altitude is outside the atmosphere model.
    Atmosphere(AtmosphereError),
    /// A non-finite or non-positive Mach number or mass.
    InvalidInput,
    /// The aerodynamic model failed.
    Aero(FighterAeroError),
    /// No α in −10°…30° balances weight with lift (too slow, too heavy).
    NoSolution,
    /// The trim needs more than full throttle (or negative thrust).
    ThrottleOutOfRange {
        /// The throttle the trim would need.
        throttle: f64,
    },
    /// The trim needs a stabilator deflection beyond `elevator_limit`.
    ElevatorOutOfRange {
        /// The deflection the trim would need, rad.
        elevator: f64,
    },
}

impl_display! {
    TrimError,
    Atmosphere(e) => "atmosphere: {e}",
    InvalidInput => "Mach number and mass must be finite and positive",
    Aero(e) => "aerodynamics: {e}",
    NoSolution => "no angle of attack in -10..30 deg trims the weight",
    ThrottleOutOfRange { throttle } => "trim needs throttle {throttle}, outside 0..=1",
    ElevatorOutOfRange { elevator } => "trim needs stabilator {elevator} rad, beyond the limit",
}

/// Straight, wings-level, unaccelerated flight at `altitude_m` (US 1976)
/// and Mach `mach`: β = p = q = r = 0, no thrust vectoring, θ = α. For each
/// α the pitching moment and the axial force fix δe and the thrust (a
/// 2×2 linear solve, exact since the model is linear in δe); α is then
/// found by bisection on the normal-force balance in −10°…30°. Fails if
/// the throttle leaves 0..=1 or |δe| exceeds `elevator_limit` (rad).
pub fn trim_level_flight(
    aero: &FighterAero,
    propulsion: &Propulsion,
    mass: &MassProperties,
    altitude_m: f64,
    mach: f64,
    elevator_limit: f64,
) -> Result<Trim, TrimError> {
    if !(mach.is_finite() && mach > 0.0 && mass.mass.is_finite() && mass.mass > 0.0) {
        return Err(TrimError::InvalidInput);
    }
    let atmosphere = us1976(altitude_m).map_err(TrimError::Atmosphere)?;
    let airspeed = mach * atmosphere.speed_of_sound_m_s;
    let qbar = atmosphere.dynamic_pressure(airspeed);
    let weight = mass.mass * atmosphere.gravity_m_s2;
    let g = &aero.geometry;
    let qs = qbar * g.s_ref;

    // For a given α: δe and T from the pitching moment and axial force,
    // then the normal-force residual.
    let solve = |alpha: f64| -> Result<(f64, f64, f64), TrimError> {
        let state = AeroState {
            alpha,
            beta: 0.0,
            airspeed,
            rates: [0.0; 3],
            alpha_dot: 0.0,
        };
        let c0 = aero
            .coefficients(&state, &Surfaces::default())
            .map_err(TrimError::Aero)?;
        let d = aero.control_derivatives(alpha, 0.0);
        // qs c̄ (Cm0 + Cm_de δe) + z_n T = 0
        // qs (CX0 + CX_de δe) + T = W sin α
        let a11 = qs * g.c_ref * d.cm_de;
        let a12 = propulsion.nozzle_z;
        let b1 = -qs * g.c_ref * c0.c_m;
        let a21 = qs * d.cx_de;
        let a22 = 1.0;
        let b2 = weight * libm::sin(alpha) - qs * c0.c_x;
        let det = a11 * a22 - a12 * a21;
        if det == 0.0 || !det.is_finite() {
            return Err(TrimError::NoSolution);
        }
        let elevator = (b1 * a22 - a12 * b2) / det;
        let thrust = (a11 * b2 - a21 * b1) / det;
        let residual = qs * (c0.c_z + d.cz_de * elevator) + weight * libm::cos(alpha);
        Ok((elevator, thrust, residual))
    };

    let (mut lo, mut hi) = (-10.0 * DEG, 30.0 * DEG);
    let (_, _, f_lo) = solve(lo)?;
    let (_, _, f_hi) = solve(hi)?;
    if !(f_lo > 0.0 && f_hi < 0.0) {
        return Err(TrimError::NoSolution);
    }
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        let (_, _, f_mid) = solve(mid)?;
        if f_mid > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let alpha = 0.5 * (lo + hi);
    let (elevator, thrust, _) = solve(alpha)?;
    let max_thrust = propulsion.max_thrust(&atmosphere, mach);
    let throttle = if max_thrust > 0.0 {
        thrust / max_thrust
    } else {
        f64::INFINITY
    };
    if !(0.0..=1.0).contains(&throttle) {
        return Err(TrimError::ThrottleOutOfRange { throttle });
    }
    if elevator.is_nan() || libm::fabs(elevator) > elevator_limit {
        return Err(TrimError::ElevatorOutOfRange { elevator });
    }
    Ok(Trim {
        alpha,
        elevator,
        throttle,
        thrust,
        airspeed,
        dynamic_pressure: qbar,
        atmosphere,
    })
}

// ---------------------------------------------------------------------------
// Tables: data, not generated. Reduced once, off line, from the NASA TP-1538
// F-16 low-speed wind-tunnel tables (Nguyen et al., 1979) as distributed with
// the University of Minnesota F-16 simulation; neither the source tables nor
// the reduction's script are in this repository. The reduction (β = 0
// slices, least-squares control slopes, β-increments (anti)symmetrised over
// ±β, the 18 α and five |β| breakpoints kept) is described value by value in
// docs/seed001-aero.md; a change to these numbers is a change of data.
// Rows are the α breakpoints −10°…90°; derivatives are per radian.
// ---------------------------------------------------------------------------

/// `C_X,α(α)`: C_X at β = 0, δe = 0.
const CX_ALPHA: [f64; 18] = [
    -0.0982, -0.0784, -0.0489, -0.0066, 0.049, 0.1072, 0.1283, 0.13, 0.1536, 0.1605, 0.1552,
    0.1382, 0.1281, 0.12, 0.1147, 0.1025, 0.0821, 0.0864,
];

/// `C_Z,α(α)`: C_Z at β = 0, δe = 0.
const CZ_ALPHA: [f64; 18] = [
    0.692, 0.287, -0.025, -0.367, -0.75, -1.112, -1.418, -1.658, -2.008, -2.2, -2.328, -2.311,
    -2.326, -2.252, -2.208, -2.134, -2.004, -2.14,
];

/// `C_m,α(α)`: C_m at β = 0, δe = 0 (with the data set's ΔC_m(α)), about the data reference (0.35 c̄).
const CM_ALPHA: [f64; 18] = [
    -0.0835, -0.0554, -0.0408, -0.0308, -0.0237, -0.0007, 0.0058, -0.0007, 0.0141, -0.0005,
    -0.0235, -0.0323, -0.0226, -0.0138, -0.0814, -0.2616, -0.4078, -0.5584,
];

/// `C_X,δe(α)`, 1/rad (least-squares slope over δe = ±10°, ±25°).
const CX_DE: [f64; 18] = [
    0.0173863, 0.00902902, 0.00606545, -0.0101947, -0.024736, -0.0399292, -0.0893419, -0.108289,
    -0.125735, -0.140434, -0.15701, -0.154699, -0.139308, -0.148495, -0.142805, -0.109573,
    -0.202294, -0.210434,
];

/// `C_Z,δe(α)`, 1/rad.
const CZ_DE: [f64; 18] = [
    -0.797794, -0.39949, -0.448685, -0.464491, -0.489583, -0.470023, -0.434065, -0.440585,
    -0.472789, -0.421025, -0.37341, -0.354839, -0.363137, -0.274822, -0.307817, -0.393563,
    -0.0914757, -0.113209,
];

/// `C_m,δe(α)`, 1/rad.
const CM_DE: [f64; 18] = [
    -0.578747, -0.468502, -0.46943, -0.492428, -0.517578, -0.504519, -0.503037, -0.504973,
    -0.449396, -0.384336, -0.329984, -0.240543, -0.23023, -0.197018, -0.136641, 0.0397712,
    -0.150253, -0.129311,
];

/// `C_X,β(α, β)` at |β| = 4°, 10°, 20°, 30° (even in β; 0 at β = 0).
const CX_BETA: [[f64; 18]; 4] = [
    [
        0.00635, 0.0012, 0.00125, 0.0008, 0.00145, 0.00035, 0.00215, 0.0041, 0.00005, 0.00015,
        -0.00315, -0.0034, -0.0038, -0.0026, 0.0008, 0.0022, 0.00015, -0.00295,
    ],
    [
        0.0082, 0.0069, 0.00475, 0.00345, 0.0013, -0.0044, -0.001, 0.0045, -0.01045, -0.0196,
        -0.017, -0.00825, -0.00695, -0.0028, -0.0038, -0.01235, -0.0071, -0.00345,
    ],
    [
        0.0075, 0.0159, 0.00935, 0.00805, -0.0032, -0.014, -0.0078, 0.0046, -0.03075, -0.042,
        -0.0402, -0.01735, -0.01285, -0.0091, -0.0053, -0.01175, -0.0045, -0.00795,
    ],
    [
        0.0125, 0.025, 0.01425, 0.00495, -0.0131, -0.0292, -0.0114, -0.0046, -0.05485, -0.0644,
        -0.0432, -0.01695, -0.01775, -0.01, -0.011, -0.01175, 0.001, -0.00305,
    ],
];

/// `C_Z,β(α, β)` (even in β).
const CZ_BETA: [[f64; 18]; 4] = [
    [
        0.0055, 0.011, -0.0025, -0.003, 0.0065, 0.0025, 0.0, 0.0015, 0.0045, 0.0215, 0.0125, 0.004,
        0.052, 0.074, 0.0695, 0.0485, -0.007, 0.028,
    ],
    [
        0.015, -0.013, -0.01, 0.001, 0.023, 0.036, 0.0375, 0.0295, 0.0835, 0.149, 0.1185, 0.0945,
        0.124, 0.088, 0.087, 0.138, 0.022, 0.0735,
    ],
    [
        0.016, -0.0265, -0.0185, 0.0145, 0.0705, 0.1225, 0.1425, 0.1465, 0.2535, 0.3665, 0.36,
        0.4175, 0.383, 0.2845, 0.235, 0.156, -0.0505, 0.171,
    ],
    [
        0.0195, -0.031, 0.019, 0.0835, 0.193, 0.2795, 0.304, 0.287, 0.473, 0.591, 0.597, 0.6475,
        0.7165, 0.4645, 0.32, 0.207, 0.025, 0.13,
    ],
];

/// `C_Y,β(α, β)` for β > 0 (odd in β).
const CY_BETA: [[f64; 18]; 4] = [
    [
        -0.0432, -0.07125, -0.0745, -0.0793, -0.0767, -0.0711, -0.06305, -0.06655, -0.06385,
        -0.0538, -0.0422, -0.0723, -0.0595, -0.0589, -0.05585, -0.0432, -0.04295, -0.0432,
    ],
    [
        -0.15275, -0.19525, -0.2074, -0.21005, -0.20935, -0.19465, -0.17715, -0.16675, -0.114,
        -0.09395, -0.09115, -0.1306, -0.1187, -0.1286, -0.1236, -0.09665, -0.10615, -0.10785,
    ],
    [
        -0.31985, -0.38795, -0.42615, -0.4362, -0.4286, -0.38605, -0.33315, -0.30245, -0.2517,
        -0.2197, -0.23, -0.0975, -0.12405, -0.1974, -0.208, -0.16365, -0.212, -0.1992,
    ],
    [
        -0.43745, -0.5666, -0.6309, -0.6529, -0.6313, -0.59925, -0.57405, -0.50175, -0.397, -0.339,
        -0.3356, -0.2148, -0.1687, -0.1921, -0.2166, -0.2515, -0.30045, -0.30625,
    ],
];

/// `C_l,β(α, β)` for β > 0 (odd in β).
const CL_BETA: [[f64; 18]; 4] = [
    [
        -0.0054, -0.00875, -0.0069, -0.0085, -0.0138, -0.01875, -0.0174, -0.0173, -0.01255, -0.007,
        -0.0116, -0.01495, -0.0107, -0.0073, -0.00745, -0.00985, -0.0061, -0.00555,
    ],
    [
        -0.01045, -0.01845, -0.01835, -0.0214, -0.0325, -0.04315, -0.04465, -0.04015, -0.0156,
        -0.0013, -0.0099, -0.0188, -0.01845, -0.01885, -0.02085, -0.02325, -0.0197, -0.01795,
    ],
    [
        -0.0094, -0.01875, -0.01975, -0.0292, -0.0491, -0.0631, -0.0687, -0.0667, -0.0326, -0.0358,
        -0.03505, -0.03475, -0.02995, -0.0333, -0.03665, -0.04095, -0.0419, -0.03845,
    ],
    [
        0.0105, -0.0091, -0.01555, -0.0314, -0.05055, -0.0723, -0.08895, -0.0883, -0.09115,
        -0.0758, -0.0768, -0.0761, -0.05715, -0.06, -0.06295, -0.06505, -0.0672, -0.06755,
    ],
];

/// `C_n,β(α, β)` for β > 0 (odd in β).
const CN_BETA: [[f64; 18]; 4] = [
    [
        0.0077, 0.0122, 0.01365, 0.01465, 0.01465, 0.0131, 0.0085, 0.008, -0.0016, -0.0125,
        -0.01335, -0.0288, -0.0161, 0.0006, 0.0161, 0.0172, -0.00095, -0.0025,
    ],
    [
        0.02995, 0.0382, 0.04135, 0.0418, 0.04215, 0.03895, 0.0302, 0.0249, -0.0055, -0.03455,
        -0.0473, -0.05725, -0.0401, -0.0149, 0.0021, 0.0028, -0.0104, -0.00495,
    ],
    [
        0.05485, 0.06785, 0.07475, 0.0758, 0.07225, 0.05515, 0.02845, 0.02325, -0.00785, -0.03415,
        -0.06525, -0.0412, -0.0202, -0.02425, -0.02475, -0.01755, -0.0226, -0.01145,
    ],
    [
        0.067, 0.09175, 0.10565, 0.10765, 0.0988, 0.0826, 0.0679, 0.05375, 0.0335, 0.0146, 0.01135,
        -0.00075, 0.0105, 0.01875, 0.0149, -0.0262, -0.02365, -0.02185,
    ],
];

/// `CXq(α)`, per nondimensional rate.
const CX_Q: [f64; 18] = [
    0.953, 1.55, 1.9, 2.46, 2.92, 3.3, 2.76, 2.05, 1.5, 1.49, 1.83, 1.21, 1.33, 1.61, 0.91, 3.43,
    0.617, 0.273,
];

/// `CYp(α)`, per nondimensional rate.
const CY_P: [f64; 18] = [
    0.0333, -0.177, 0.0055, 0.0679, 0.31, 0.234, 0.344, 0.362, 0.611, 0.529, 0.298, -0.227, 0.971,
    1.02, 2.9, 0.451, -0.294, -0.261,
];

/// `CYr(α)`, per nondimensional rate.
const CY_R: [f64; 18] = [
    1.44, 1.05, 0.981, 0.939, 0.999, 0.981, 0.819, 0.483, 0.59, 1.21, -0.493, -1.04, -1.21, -1.58,
    -1.37, -0.0259, -0.127, 0.193,
];

/// `CZq(α)`, per nondimensional rate.
const CZ_Q: [f64; 18] = [
    -23.9, -29.5, -29.5, -30.5, -31.3, -30.1, -27.7, -28.2, -29.0, -29.8, -38.3, -35.3, -32.3,
    -27.3, -25.2, -27.3, -9.35, -2.16,
];

/// `Clp(α)`, per nondimensional rate.
const CL_P: [f64; 18] = [
    -0.366, -0.377, -0.345, -0.434, -0.408, -0.388, -0.329, -0.294, -0.317, -0.901, -0.0568, 0.594,
    -0.0218, -0.216, -0.25, -0.213, -0.233, -0.203,
];

/// `Clr(α)`, per nondimensional rate.
const CL_R: [f64; 18] = [
    -0.155, -0.201, -0.0024, 0.088, 0.205, 0.22, 0.319, 0.437, 0.68, 0.1, 0.447, -0.33, -0.068,
    0.118, 0.0802, 0.0529, 0.0868, -0.0183,
];

/// `Cmq(α)`, per nondimensional rate.
const CM_Q: [f64; 18] = [
    -6.84, -3.42, -5.48, -5.45, -6.02, -6.7, -5.69, -6.63, -7.97, -9.38, -11.2, -13.3, -13.4, -7.1,
    -7.73, 6.82, -5.6, -4.04,
];

/// `Cnp(α)`, per nondimensional rate.
const CN_P: [f64; 18] = [
    -0.0006, 0.0424, -0.0075, -0.0214, -0.0744, -0.0997, -0.0726, -0.0621, 0.0184, 0.158, -0.0671,
    -0.304, 0.437, 0.159, 0.525, -0.111, 0.0895, 0.0559,
];

/// `Cnr(α)`, per nondimensional rate.
const CN_R: [f64; 18] = [
    -0.517, -0.461, -0.414, -0.397, -0.373, -0.363, -0.478, -0.582, -0.72, -0.637, -1.02, -0.0762,
    -0.541, -0.185, -0.19, -0.28, -0.0311, -0.131,
];

/// `CY_DA(α)`, 1/rad.
const CY_DA: [f64; 18] = [
    0.0458366, 0.0435448, 0.0673225, 0.0825059, 0.08136, 0.0635983, 0.0518527, 0.0403935,
    0.0409665, 0.0191941, 0.00143239, -0.0716197, -0.118029, -0.155845, -0.14238, -0.0595876,
    -0.0232048, -0.0171887,
];

/// `CL_DA(α)`, 1/rad.
const CL_DA: [f64; 18] = [
    -0.0939651, -0.114878, -0.137796, -0.146391, -0.142953, -0.140661, -0.119748, -0.10657,
    -0.0882355, -0.0733386, -0.0475555, -0.0349504, -0.0217724, -0.0272155, -0.0263561, -0.0214859,
    -0.0117456, 0.00630254,
];

/// `CN_DA(α)`, 1/rad.
const CN_DA: [f64; 18] = [
    -0.0260696,
    -0.0317992,
    -0.0343775,
    -0.0300803,
    -0.0257831,
    -0.0189076,
    0.000286479,
    0.0128916,
    0.0186211,
    0.0283614,
    0.0126051,
    0.0277885,
    0.0372423,
    0.047842,
    0.0521392,
    0.0441178,
    0.0395341,
    0.0358099,
];

/// `CY_DR(α)`, 1/rad.
const CY_DR: [f64; 18] = [
    0.165967, 0.155654, 0.164057, 0.17628, 0.162529, 0.159282, 0.178763, 0.18984, 0.204546,
    0.169023, 0.143048, 0.0739116, 0.0479375, 0.0233003, 0.0126051, 0.0116501, 0.0334225,
    0.00993127,
];

/// `CL_DR(α)`, 1/rad.
const CL_DR: [f64; 18] = [
    0.0351414,
    0.0294118,
    0.0278839,
    0.027502,
    0.0261651,
    0.0257831,
    0.0261651,
    0.0280749,
    0.0240642,
    0.0217724,
    0.0112682,
    0.0013369,
    0.00496563,
    0.00362873,
    0.00286479,
    0.00152789,
    -0.00439268,
    0.00343775,
];

/// `CN_DR(α)`, 1/rad.
const CN_DR: [f64; 18] = [
    -0.0909093,
    -0.0857527,
    -0.0861347,
    -0.0859437,
    -0.0842248,
    -0.0851797,
    -0.0907183,
    -0.0922462,
    -0.0943471,
    -0.0857527,
    -0.0626434,
    -0.0309397,
    -0.0154699,
    -0.00763944,
    -0.00229183,
    -0.00286479,
    -0.0116501,
    -0.00458366,
];
