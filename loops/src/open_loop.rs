//! Every model of the generated registry, open loop: RK4 over its slice
//! right-hand side from the values of [`crate::setup`], specified functions
//! and inputs held constant.

use crate::integrate::{rk4_in_place, Stages};
use crate::precision::Precision;
use crate::{setup, Options, Outcome, RunError, Sink, Skip};
use kanegen_kernels::registry::{ModelKernels, Rhs, MODELS};

/// The largest state (q and u together) the loops' buffers hold.
pub const MAX_STATES: usize = 64;
/// The largest `params`, `specified` or `inputs` group they hold.
pub const MAX_GROUP: usize = 64;

/// Flies every model of the registry in precision `T`.
pub fn run_all<T: Precision>(opts: &Options, sink: &mut dyn Sink) {
    for m in MODELS {
        run::<T>(m, opts, sink);
    }
}

/// The run's name for model `m`.
pub fn run_name(m: &ModelKernels) -> &'static str {
    m.name
}

/// Flies model `m` in precision `T`: samples of `[t, q…, u…]`.
pub fn run<T: Precision>(m: &ModelKernels, opts: &Options, sink: &mut dyn Sink) {
    let n_x = m.n_q + m.n_u;
    sink.begin(run_name(m), T::NAME, 1 + n_x);
    let Some(rhs) = T::rhs(m) else {
        sink.end(Outcome::Skipped(Skip::NoRhs));
        return;
    };
    let outcome = fly::<T>(m, rhs, opts, sink).unwrap_or_else(|o| o);
    sink.end(outcome);
}

/// The buffers of a run.
struct Work<T> {
    x: [T; MAX_STATES],
    k: [[T; MAX_STATES]; 4],
    tmp: [T; MAX_STATES],
    sample: [f64; MAX_STATES + 1],
}

fn fly<T: Precision>(
    m: &ModelKernels,
    rhs: Rhs<T>,
    opts: &Options,
    sink: &mut dyn Sink,
) -> Result<Outcome, Outcome> {
    let too_large = Outcome::Skipped(Skip::TooLarge);
    let n_x = m.n_q + m.n_u;
    let mut groups = [[T::zero(); MAX_GROUP]; 3];
    let [params, specified, inputs] = &mut groups;
    let params = params.get_mut(..m.n_params).ok_or(too_large)?;
    let specified = specified.get_mut(..m.n_specified).ok_or(too_large)?;
    let inputs = inputs.get_mut(..m.n_inputs).ok_or(too_large)?;
    setup::fill(m.name, "params", params);
    setup::fill(m.name, "specified", specified);
    setup::fill(m.name, "inputs", inputs);
    let mut w = Work {
        x: [T::zero(); MAX_STATES],
        k: [[T::zero(); MAX_STATES]; 4],
        tmp: [T::zero(); MAX_STATES],
        sample: [0.0; MAX_STATES + 1],
    };
    {
        let x = w.x.get_mut(..n_x).ok_or(too_large)?;
        let (q, u) = x.split_at_mut(m.n_q.min(n_x));
        setup::fill(m.name, "q", q);
        setup::fill(m.name, "u", u);
    }
    let (params, specified, inputs) = (&*params, &*specified, &*inputs);
    for step in 0..=opts.steps {
        let t = step as f64 * opts.dt;
        if opts.sampled(step) {
            let (first, rest) = w.sample.split_at_mut(1);
            for f in first.iter_mut() {
                *f = t;
            }
            crate::precision::widen(w.x.get(..n_x).ok_or(too_large)?, rest);
            sink.sample(step, w.sample.get(..1 + n_x).ok_or(too_large)?);
        }
        if step == opts.steps {
            break;
        }
        rk4(rhs, t, opts.dt, n_x, (params, specified, inputs), &mut w)
            .map_err(|error| Outcome::Failed { step, error })?;
    }
    Ok(Outcome::Completed { steps: opts.steps })
}

/// One RK4 step of `x` (in place) through the model's slice right-hand
/// side, over the first `n` values of the work buffers.
fn rk4<T: Precision>(
    rhs: Rhs<T>,
    t: f64,
    dt: f64,
    n: usize,
    (p, s, i): (&[T], &[T], &[T]),
    w: &mut Work<T>,
) -> Result<(), RunError> {
    let length = RunError::Kernel(kanegen_kernels::KernelError::Length {
        argument: "x",
        expected: n,
        got: MAX_STATES,
    });
    let x = w.x.get_mut(..n).ok_or(length)?;
    let y = w.tmp.get_mut(..n).ok_or(length)?;
    let [k1, k2, k3, k4] = &mut w.k;
    let k = [
        k1.get_mut(..n).ok_or(length)?,
        k2.get_mut(..n).ok_or(length)?,
        k3.get_mut(..n).ok_or(length)?,
        k4.get_mut(..n).ok_or(length)?,
    ];
    rk4_in_place(
        |t, y: &[T], dy: &mut [T]| rhs(T::from_f64(t), y, p, s, i, dy).map_err(RunError::from),
        t,
        dt,
        x,
        Stages { k, y },
    )
}
