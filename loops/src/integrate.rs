//! The one fixed-step integrator of the tree: classical fourth-order
//! Runge–Kutta, generic over the precision ([`Precision`]: `f32`, `f64`) and
//! over the state's storage (an array `[T; N]` or a slice `[T]`), with a
//! fallible right-hand side whose error is passed through. No heap, no
//! panic: it runs in the firmware as on the host.
//!
//! Every simulation (the loops, the scenarios, the flight and reference
//! tests) steps through [`rk4`] (a state array, derivatives returned by
//! value; [`rk4_infallible`] when they cannot fail) or [`rk4_in_place`] (caller-owned buffers, derivatives written into
//! a slice: the registry's slice kernels). The arithmetic, per component:
//!
//! ```text
//! k1 = f(t,        x)
//! k2 = f(t + h/2,  x + (h/2)·k1)
//! k3 = f(t + h/2,  x + (h/2)·k2)
//! k4 = f(t + h,    x + h·k3)
//! x ← x + (h/6)·(k1 + 2·k2 + 2·k3 + k4)
//! ```
//!
//! with the times in f64 and h/2, h, h/6 rounded to `T` (h/6 as
//! `T(h) / 6`). A state with an invariant (a unit quaternion) is
//! renormalised by the caller after the step.

use crate::Precision;
use core::convert::Infallible;

/// The stage buffers of one step: the four slopes and the stage state,
/// each as long as the state.
pub struct Stages<'a, S: ?Sized> {
    /// k1 … k4.
    pub k: [&'a mut S; 4],
    /// The state at which the next slope is evaluated.
    pub y: &'a mut S,
}

/// `out = a + s·k`, component by component.
fn axpy<T: Precision>(out: &mut [T], a: &[T], s: T, k: &[T]) {
    for ((o, a), k) in out.iter_mut().zip(a).zip(k) {
        *o = *a + s * *k;
    }
}

/// One RK4 step of `x` from `t` over `dt`, in place, with caller-owned
/// stage buffers. `f(t, y, dy)` writes the derivative at `(t, y)` into `dy`;
/// its first error ends the step and is returned (`x` is then unchanged).
/// The buffers of `stages` must be as long as `x` (a shorter one cuts the
/// step to its length: pass slices of the state's length).
pub fn rk4_in_place<T, S, E>(
    mut f: impl FnMut(f64, &S, &mut S) -> Result<(), E>,
    t: f64,
    dt: f64,
    x: &mut S,
    stages: Stages<'_, S>,
) -> Result<(), E>
where
    T: Precision,
    S: AsRef<[T]> + AsMut<[T]> + ?Sized,
{
    let Stages {
        k: [k1, k2, k3, k4],
        y,
    } = stages;
    let half = T::from_f64(dt / 2.0);
    let full = T::from_f64(dt);
    let t_half = t + dt / 2.0;
    f(t, x, k1)?;
    axpy(y.as_mut(), x.as_ref(), half, k1.as_ref());
    f(t_half, y, k2)?;
    axpy(y.as_mut(), x.as_ref(), half, k2.as_ref());
    f(t_half, y, k3)?;
    axpy(y.as_mut(), x.as_ref(), full, k3.as_ref());
    f(t + dt, y, k4)?;
    let (two, sixth) = (T::from_f64(2.0), full / T::from_f64(6.0));
    let k = k1
        .as_ref()
        .iter()
        .zip(k2.as_ref())
        .zip(k3.as_ref())
        .zip(k4.as_ref());
    for (x, (((a, b), c), d)) in x.as_mut().iter_mut().zip(k) {
        *x = *x + sixth * (*a + two * *b + two * *c + *d);
    }
    Ok(())
}

/// One RK4 step of the state array `x` from `t` over `dt`: the new state.
/// `f(t, y)` returns the derivative at `(t, y)`; its first error is
/// returned.
pub fn rk4<T: Precision, E, const N: usize>(
    mut f: impl FnMut(f64, &[T; N]) -> Result<[T; N], E>,
    t: f64,
    dt: f64,
    x: &[T; N],
) -> Result<[T; N], E> {
    let mut out = *x;
    let mut k = [[T::zero(); N]; 4];
    let mut y = [T::zero(); N];
    let [k1, k2, k3, k4] = &mut k;
    rk4_in_place(
        |t, y: &[T; N], dy: &mut [T; N]| {
            *dy = f(t, y)?;
            Ok(())
        },
        t,
        dt,
        &mut out,
        Stages {
            k: [k1, k2, k3, k4],
            y: &mut y,
        },
    )?;
    Ok(out)
}

/// [`rk4`] with a right-hand side that cannot fail.
pub fn rk4_infallible<T: Precision, const N: usize>(
    mut f: impl FnMut(f64, &[T; N]) -> [T; N],
    t: f64,
    dt: f64,
    x: &[T; N],
) -> [T; N] {
    match rk4(|t, y| Ok::<_, Infallible>(f(t, y)), t, dt, x) {
        Ok(x) => x,
        Err(never) => match never {},
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ẋ = λx over one step: RK4 is the degree-4 Taylor polynomial of
    /// e^{λh}, whatever the storage.
    #[test]
    fn one_step_is_the_fourth_order_taylor_polynomial() {
        let (lambda, h) = (-0.7_f64, 0.3_f64);
        let z = lambda * h;
        let taylor = 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0;
        let x = rk4(
            |_, y: &[f64; 1]| Ok::<_, Infallible>([lambda * y[0]]),
            0.0,
            h,
            &[1.0],
        );
        assert!(matches!(x, Ok([v]) if (v - taylor).abs() < 1e-15));

        let mut xs = [1.0_f64, 2.0];
        let mut buf = [[0.0_f64; 2]; 5];
        let [a, b, c, d, e] = &mut buf;
        let r = rk4_in_place(
            |_, y: &[f64], dy: &mut [f64]| {
                for (d, y) in dy.iter_mut().zip(y) {
                    *d = lambda * y;
                }
                Ok::<_, Infallible>(())
            },
            0.0,
            h,
            &mut xs[..],
            Stages {
                k: [&mut a[..], &mut b[..], &mut c[..], &mut d[..]],
                y: &mut e[..],
            },
        );
        assert!(r.is_ok());
        assert!((xs[0] - taylor).abs() < 1e-15 && (xs[1] - 2.0 * taylor).abs() < 1e-15);
    }

    /// ẋ = t³ is integrated exactly (RK4 is Simpson's rule in t), so the
    /// stage times are t, t + h/2, t + h/2, t + h.
    #[test]
    fn stage_times_integrate_a_cubic_exactly() {
        let (t0, h) = (1.0_f64, 0.5_f64);
        let x = rk4(
            |t, _: &[f64; 1]| Ok::<_, Infallible>([t * t * t]),
            t0,
            h,
            &[0.0],
        );
        let exact = ((t0 + h).powi(4) - t0.powi(4)) / 4.0;
        assert!(matches!(x, Ok([v]) if (v - exact).abs() < 1e-14));
    }

    /// The right-hand side's error ends the step and is returned.
    #[test]
    fn the_first_error_is_returned() {
        let mut calls = 0;
        let x = rk4(
            |t, y: &[f32; 1]| {
                calls += 1;
                if t > 0.0 {
                    Err("stage 2")
                } else {
                    Ok([y[0]])
                }
            },
            0.0,
            0.1,
            &[1.0],
        );
        assert_eq!(x, Err("stage 2"));
        assert_eq!(calls, 2);
    }
}
