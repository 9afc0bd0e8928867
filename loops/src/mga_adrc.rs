//! Seed 000 closed loop: the morphing glide aircraft at Mach 6, 30 km under
//! the paper's ADRC, with the generated plant `mga` in precision `T`. This
//! module is the one MGA plant of the tree (command, retraction ramp, trim,
//! plant inputs, g₁, RK4 step): `kanegen simulate mga-adrc`
//! (`scenarios/src/mga_adrc.rs`) flies it in f64 and records more. The US 1976 atmosphere, the aerodynamic model and the
//! controller are `kanegen-flight`'s, in f64; the state is converted at the
//! boundary (exactly, from f32).
//!
//! Samples: `[t, x (12: q then u), δz, r*, z12, z22]`.

use crate::precision::{convert, widen, Precision};
use crate::{Options, Outcome, RunError, Sink};
use kanegen_flight::adrc::{MgaAdrc, MgaAdrcConfig};
use kanegen_flight::atmosphere::us1976;
use kanegen_flight::mga_aero::{cmz_delta_z, forces, trim_elevator, AeroParams, AeroState};
use kanegen_kernels::mga;

/// The run's name.
pub const RUN: &str = "mga_adrc";
/// Values per sample.
pub const CHANNELS: usize = 1 + 12 + 4;
/// Channel of the elevator δz in a sample.
pub const ELEVATOR: usize = 13;

const DEG: f64 = core::f64::consts::PI / 180.0;
/// Total extension per side, wings out (eq. 18).
pub const EXTENSION_MAX: f64 = 1.376;
const RETRACTION_RATE: f64 = 0.5504;
const BLEND: f64 = 0.1;
/// M_F, M_W, I_x, I_y, I_z, I1, I2, I3 (as the scenario).
const VEHICLE: [f64; 8] = [1550.0, 30.0, 300.0, 2612.0, 2612.0, 50.0, 20.0, 50.0];

/// Total extension per side Δ(t), its rate and acceleration (the scenario's).
pub fn extension(t: f64) -> (f64, f64, f64) {
    let (t1, t2, h) = (2.0, 4.5, BLEND / 2.0);
    let k = RETRACTION_RATE / BLEND;
    if t <= t1 - h {
        (EXTENSION_MAX, 0.0, 0.0)
    } else if t < t1 + h {
        let s = t - (t1 - h);
        (EXTENSION_MAX - 0.5 * k * s * s, -k * s, -k)
    } else if t <= t2 - h {
        let d = EXTENSION_MAX - RETRACTION_RATE * (t - t1);
        (d, -RETRACTION_RATE, 0.0)
    } else if t < t2 + h {
        let s = (t2 + h) - t;
        (0.5 * k * s * s, -k * s, k)
    } else {
        (0.0, 0.0, 0.0)
    }
}

/// The command α*(t) = 3·sign(sin t) + 7 deg, rad.
pub fn alpha_command(t: f64) -> f64 {
    let s = libm::sin(t);
    let sign = if s > 0.0 {
        1.0
    } else if s < 0.0 {
        -1.0
    } else {
        0.0
    };
    (3.0 * sign + 7.0) * DEG
}

/// The kernels' `specified` array: Δ1…Δ4 with rates and accelerations,
/// each slide taking half of the side's extension.
pub fn specified(t: f64) -> [f64; mga::specified::LEN] {
    let (d, dd, ddd) = extension(t);
    let mut s = [0.0; mga::specified::LEN];
    for c in s.chunks_exact_mut(3) {
        if let [a, b, c] = c {
            *a = d / 2.0;
            *b = dd / 2.0;
            *c = ddd / 2.0;
        }
    }
    s
}

/// Angle of attack, sideslip and airspeed of body-axis velocity (u, v, w).
pub fn air_angles(u: f64, v: f64, w: f64) -> (f64, f64, f64) {
    (
        libm::atan2(-v, u),
        libm::atan2(w, libm::hypot(u, v)),
        libm::sqrt(u * u + v * v + w * w),
    )
}

/// Everything the plant needs at one instant (f64).
pub struct PlantInputs {
    /// The kernels' `params` (vehicle and g(h)).
    pub params: [f64; mga::params::LEN],
    /// The kernels' `specified` (the extension).
    pub specified: [f64; mga::specified::LEN],
    /// The kernels' `inputs` (aerodynamic loads).
    pub inputs: [f64; mga::inputs::LEN],
    /// Dynamic pressure, Pa.
    pub dynamic_pressure: f64,
    /// Mach number.
    pub mach: f64,
}

/// The plant's inputs at time `t`, state `x` (q then u) and elevator.
pub fn plant_inputs(
    t: f64,
    x: &[f64; 12],
    elevator: f64,
    aero: &AeroParams,
) -> Result<PlantInputs, RunError> {
    let [_, y, _, _, _, _, u, v, w, p, q, r] = *x;
    let atm = us1976(y).map_err(|_| RunError::Atmosphere)?;
    let (alpha, beta, speed) = air_angles(u, v, w);
    let (d, _, _) = extension(t);
    let state = AeroState {
        alpha,
        beta,
        p,
        q,
        r,
        airspeed: speed,
        elevator,
        extension_left: d,
        extension_right: d,
    };
    let loads = forces(&state, &atm, aero).map_err(|_| RunError::Aerodynamics)?;
    let [m_f, m_w, ix, iy, iz, i1, i2, i3] = VEHICLE;
    Ok(PlantInputs {
        params: [m_f, m_w, ix, iy, iz, i1, i2, i3, atm.gravity_m_s2],
        specified: specified(t),
        inputs: [loads.d, loads.l, loads.y, loads.mx, loads.my, loads.mz],
        dynamic_pressure: loads.dynamic_pressure,
        mach: loads.mach,
    })
}

/// The plant's arguments in `T`.
pub struct Args<T> {
    /// Coordinates.
    pub q: [T; 6],
    /// Speeds.
    pub u: [T; 6],
    /// Parameters.
    pub params: [T; mga::params::LEN],
    /// Specified functions.
    pub specified: [T; mga::specified::LEN],
    /// Inputs.
    pub inputs: [T; mga::inputs::LEN],
}

impl<T: Precision> Args<T> {
    /// `kernel` (one of the generated `mga` kernels) at time `t` on these
    /// arguments.
    #[allow(clippy::type_complexity)]
    pub fn call<R>(
        &self,
        t: f64,
        kernel: impl FnOnce(
            T,
            &[T; 6],
            &[T; 6],
            &[T; mga::params::LEN],
            &[T; mga::specified::LEN],
            &[T; mga::inputs::LEN],
        ) -> R,
    ) -> R {
        kernel(
            T::from_f64(t),
            &self.q,
            &self.u,
            &self.params,
            &self.specified,
            &self.inputs,
        )
    }
}

/// The kernels' arguments for state `x` and the plant's inputs, in `T`.
pub fn args<T: Precision>(x: &[T; 12], p: &PlantInputs) -> Args<T> {
    let [q0, q1, q2, q3, q4, q5, u0, u1, u2, u3, u4, u5] = *x;
    let mut a = Args {
        q: [q0, q1, q2, q3, q4, q5],
        u: [u0, u1, u2, u3, u4, u5],
        params: [T::zero(); mga::params::LEN],
        specified: [T::zero(); mga::specified::LEN],
        inputs: [T::zero(); mga::inputs::LEN],
    };
    convert(&p.params, &mut a.params);
    convert(&p.specified, &mut a.specified);
    convert(&p.inputs, &mut a.inputs);
    a
}

fn wide<T: Precision>(x: &[T; 12]) -> [f64; 12] {
    let mut o = [0.0; 12];
    widen(x, &mut o);
    o
}

/// The state derivative at `(t, x)` with the elevator held.
pub fn derivative<T: Precision>(
    t: f64,
    x: &[T; 12],
    elevator: f64,
    aero: &AeroParams,
) -> Result<[T; 12], RunError> {
    let p = plant_inputs(t, &wide(x), elevator, aero)?;
    Ok(args(x, &p).call(t, mga::rhs)?)
}

/// One RK4 step of the plant, elevator held.
pub fn rk4<T: Precision>(
    t: f64,
    x: &[T; 12],
    elevator: f64,
    dt: f64,
    aero: &AeroParams,
) -> Result<[T; 12], RunError> {
    crate::integrate::rk4(|t, y| derivative(t, y, elevator, aero), t, dt, x)
}

/// g₁ = C_mz,δz Q S l / I_zequ, I_zequ from the generated mass matrix.
pub fn g1<T: Precision>(t: f64, x: &[T; 12], p: &PlantInputs, aero: &AeroParams) -> f64 {
    let m = args(x, p).call(t, mga::mass_matrix);
    let i_zequ = m
        .last()
        .and_then(|row| row.last())
        .map_or(f64::NAN, |v| v.wide());
    cmz_delta_z(p.mach, aero) * p.dynamic_pressure * aero.s_ref * aero.l_ref / i_zequ
}

/// Flies the closed loop in precision `T` with the controller `config`.
pub fn run<T: Precision>(opts: &Options, config: &MgaAdrcConfig, sink: &mut dyn Sink) {
    sink.begin(RUN, T::NAME, CHANNELS);
    let outcome = match fly::<T>(opts, config, sink) {
        Ok(steps) => Outcome::Completed { steps },
        Err((step, error)) => Outcome::Failed { step, error },
    };
    sink.end(outcome);
}

fn fly<T: Precision>(
    opts: &Options,
    config: &MgaAdrcConfig,
    sink: &mut dyn Sink,
) -> Result<usize, (usize, RunError)> {
    let at = |step: usize| move |e: RunError| (step, e);
    let aero = AeroParams::MGA;
    let atm0 = us1976(30_000.0).map_err(|_| (0, RunError::Atmosphere))?;
    let speed = 6.0 * atm0.speed_of_sound_m_s;
    let alpha0 = 7.0 * DEG;
    let trim = trim_elevator(alpha0, 6.0, EXTENSION_MAX, &aero)
        .map_err(|_| (0, RunError::Aerodynamics))?;
    let mut x0 = [0.0; 12];
    {
        let [_, y, _, theta, _, _, u, v, ..] = &mut x0;
        *y = 30_000.0;
        *theta = alpha0;
        *u = speed * libm::cos(alpha0);
        *v = -speed * libm::sin(alpha0);
    }
    let mut x = [T::zero(); 12];
    convert(&x0, &mut x);
    let p0 = plant_inputs(0.0, &wide(&x), trim, &aero).map_err(at(0))?;
    let mut ctl =
        MgaAdrc::new(config, g1(0.0, &x, &p0, &aero)).map_err(|_| (0, RunError::Controller))?;
    ctl.reset(alpha0, 0.0, trim)
        .map_err(|_| (0, RunError::Controller))?;
    let mut elevator = trim;
    for k in 0..=opts.steps {
        let t = k as f64 * opts.dt;
        let xf = wide(&x);
        let [.., u, v, w, _, _, r] = xf;
        let (alpha, _, _) = air_angles(u, v, w);
        let p_now = plant_inputs(t, &xf, elevator, &aero).map_err(at(k))?;
        let g = g1(t, &x, &p_now, &aero);
        let command = ctl
            .step(alpha, r, alpha_command(t), g, opts.dt)
            .map_err(|_| (k, RunError::Controller))?;
        elevator = command.delta_z;
        if opts.sampled(k) {
            let mut s = [0.0; CHANNELS];
            let (head, tail) = s.split_at_mut(1 + 12);
            let (first, states) = head.split_at_mut(1);
            for f in first.iter_mut() {
                *f = t;
            }
            states.copy_from_slice(&xf);
            for (d, v) in
                tail.iter_mut()
                    .zip([elevator, command.pitch_rate_cmd, command.z12, command.z22])
            {
                *d = v;
            }
            sink.sample(k, &s);
        }
        if k < opts.steps {
            x = rk4(t, &x, elevator, opts.dt, &aero).map_err(at(k))?;
        }
    }
    Ok(opts.steps)
}
