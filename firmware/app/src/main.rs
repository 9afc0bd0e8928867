//! Firmware for the emulated flight computer (QEMU `mps2-an386`, a
//! Cortex-M4F): links the generated kernels (`kanegen-kernels`, with its C
//! ABI) and the MGA's flight software (`kanegen-flight`), and reports over
//! semihosting, as text the host test parses:
//!
//! 1. every kernel of every model (the generated table
//!    `kanegen_kernels::c_abi::MODELS`), f64 and f32, called once through
//!    its C entry point on a painted stack: its status, its outputs and the
//!    stack it used (`kernel …` lines);
//! 2. every model of the registry open loop, 1 s of RK4 at 1 kHz
//!    (`kanegen_loops::open_loop`), f64 and f32;
//! 3. the MGA closed loop under its ADRC, 1 s (`kanegen_loops::mga_adrc`),
//!    f64 and f32.
//!
//! No heap, no formatting (numbers are written as hexadecimal bit patterns
//! by hand), and no panic: the release build must not link the panic
//! handler (`firmware/host/tests/firmware.rs` checks the ELF's symbols).
#![no_std]
#![no_main]

mod halt;

use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hio};
use kanegen_flight::adrc::MgaAdrcConfig;
use kanegen_kernels::c_abi::{self, Entry};
use kanegen_loops::{mga_adrc, open_loop, setup, Options, Outcome, Sink, Skip};

/// Buffered semihosting output to the host's stdout.
struct Out {
    stream: Option<hio::HostStream>,
    buf: [u8; 4096],
    len: usize,
}

impl Out {
    fn new() -> Self {
        Self {
            stream: hio::hstdout().ok(),
            buf: [0; 4096],
            len: 0,
        }
    }

    fn flush(&mut self) {
        if let (Some(s), Some(b)) = (self.stream.as_mut(), self.buf.get(..self.len)) {
            // nothing to do about a host that does not listen
            let _ = s.write_all(b);
        }
        self.len = 0;
    }

    fn byte(&mut self, b: u8) {
        if self.len >= self.buf.len() {
            self.flush();
        }
        if let Some(slot) = self.buf.get_mut(self.len) {
            *slot = b;
            self.len += 1;
        }
    }

    fn str(&mut self, s: &str) {
        for b in s.bytes() {
            self.byte(b);
        }
    }

    fn hex(&mut self, v: u64) {
        for i in (0..16u32).rev() {
            let d = ((v >> (4 * i)) & 0xf) as u8;
            self.byte(if d < 10 { b'0' + d } else { b'a' + d - 10 });
        }
    }

    fn dec(&mut self, v: u64) {
        let mut digits = [0u8; 20];
        let mut n = 0;
        let mut v = v;
        for slot in digits.iter_mut() {
            *slot = b'0' + (v % 10) as u8;
            n += 1;
            v /= 10;
            if v == 0 {
                break;
            }
        }
        for d in digits.iter().take(n).rev() {
            self.byte(*d);
        }
    }

    fn int(&mut self, v: i64) {
        if v < 0 {
            self.byte(b'-');
        }
        self.dec(v.unsigned_abs());
    }

    fn word(&mut self, s: &str) {
        self.byte(b' ');
        self.str(s);
    }
}

impl Sink for Out {
    fn begin(&mut self, run: &str, precision: &str, channels: usize) {
        self.str("run");
        self.word(run);
        self.word(precision);
        self.byte(b' ');
        self.dec(channels as u64);
        self.byte(b'\n');
    }

    fn sample(&mut self, step: usize, values: &[f64]) {
        self.str("s ");
        self.dec(step as u64);
        for v in values {
            self.byte(b' ');
            self.hex(v.to_bits());
        }
        self.byte(b'\n');
    }

    fn end(&mut self, outcome: Outcome) {
        self.str("end");
        match outcome {
            Outcome::Completed { steps } => {
                self.word("ok ");
                self.dec(steps as u64);
            }
            Outcome::Failed { step, error } => {
                self.word("fail ");
                self.dec(step as u64);
                self.byte(b' ');
                self.dec(u64::from(error.code()));
            }
            Outcome::Skipped(Skip::NoRhs) => self.word("skip no-rhs"),
            Outcome::Skipped(Skip::TooLarge) => self.word("skip too-large"),
        }
        self.byte(b'\n');
    }
}

/// The painted window below the stack pointer.
const WINDOW: usize = 128 * 1024;
const PAINT: u32 = 0x5afe_c0de;

/// Bytes of stack below the caller's frame that `f` wrote: the window is
/// painted, `f` runs, and the deepest overwritten word is found.
#[inline(never)]
fn stack_used(f: &mut dyn FnMut()) -> usize {
    let sp: usize;
    // SAFETY: reads the stack pointer.
    unsafe { core::arch::asm!("mov {}, sp", out(reg) sp) };
    let bottom = sp.wrapping_sub(WINDOW);
    let mut a = bottom;
    while a < sp {
        // SAFETY: the window lies below the stack pointer, in RAM that
        // nothing else uses (no heap, no interrupts), 4 MiB of it.
        unsafe { (a as *mut u32).write_volatile(PAINT) };
        a += 4;
    }
    f();
    let mut a = bottom;
    // SAFETY: as above.
    while a < sp && unsafe { (a as *const u32).read_volatile() } == PAINT {
        a += 4;
    }
    sp - a
}

const MAX_ARGS: usize = 8;
const MAX_LEN: usize = 256;
const MAX_OUT: usize = 4096;

/// Calls one entry point in precision `T` on the values of `setup`, on a
/// painted stack, and reports its status, stack and outputs.
trait Call: kanegen_loops::Precision {
    fn entry(e: &Entry) -> c_abi::Call<Self>;
}

impl Call for f64 {
    fn entry(e: &Entry) -> c_abi::Call<f64> {
        e.f64
    }
}

impl Call for f32 {
    fn entry(e: &Entry) -> c_abi::Call<f32> {
        e.f32
    }
}

/// The kernel of the same model whose result is argument `arg` of
/// `kernel`: `solve` takes M and f as `mass_matrix` and `forcing` return
/// them (`kanegen_loops::setup::produced_by`).
fn source<'a>(entries: &'a [Entry], e: &Entry, arg: &str) -> Option<&'a Entry> {
    let kernel = setup::produced_by(e.kernel, arg)?;
    entries.iter().find(|s| s.kernel == kernel)
}

/// Fills the arguments of `e` (arrays into `arrays`, pointers to them in
/// `pointers`, scalars in `scalars`) with the setup values of its model, or
/// with the result of the kernel that produces them (`source`), called in
/// the same precision; returns the numbers of scalars and arrays, or `None`
/// if they do not fit the buffers or a producing kernel fails.
fn fill_args<T: Call>(
    entries: &[Entry],
    e: &Entry,
    arrays: &mut [[T; MAX_LEN]; MAX_ARGS],
    scalars: &mut [T; MAX_ARGS],
    pointers: &mut [*const T; MAX_ARGS],
) -> Option<(usize, usize)> {
    let (mut ns, mut na) = (0, 0);
    for a in e.args {
        if a.scalar {
            *scalars.get_mut(ns)? = T::from_f64(setup::value(e.model, a.name, 0, 1));
            ns += 1;
        } else {
            let values = arrays.get_mut(na)?.get_mut(..a.len)?;
            match source(entries, e, a.name) {
                Some(s) if s.out_len == a.len => {
                    let (mut sa, mut ss) =
                        ([[T::zero(); MAX_LEN]; MAX_ARGS], [T::zero(); MAX_ARGS]);
                    let mut sp = [core::ptr::null::<T>(); MAX_ARGS];
                    let (sn, sm) = fill_args(&[], s, &mut sa, &mut ss, &mut sp)?;
                    // SAFETY: the source's arguments are filled as `measure`
                    // fills them, `values` has room for its `out_len`.
                    let status =
                        unsafe { (T::entry(s))(ss.get(..sn)?, sp.get(..sm)?, values.as_mut_ptr()) };
                    if status != 0 {
                        return None;
                    }
                }
                _ => setup::fill(e.model, a.name, values),
            }
            *pointers.get_mut(na)? = values.as_ptr();
            na += 1;
        }
    }
    Some((ns, na))
}

fn measure<T: Call>(out: &mut Out, entries: &[Entry], e: &Entry, baseline: usize) {
    out.str("kernel");
    out.word(e.model);
    out.word(e.kernel);
    out.word(T::NAME);
    let mut arrays = [[T::zero(); MAX_LEN]; MAX_ARGS];
    let mut scalars = [T::zero(); MAX_ARGS];
    let mut pointers = [core::ptr::null::<T>(); MAX_ARGS];
    let filled = fill_args(entries, e, &mut arrays, &mut scalars, &mut pointers);
    let (Some((ns, na)), false) = (filled, e.out_len > MAX_OUT) else {
        out.word("skip\n");
        return;
    };
    let (Some(scalars), Some(pointers)) = (scalars.get(..ns), pointers.get(..na)) else {
        out.word("skip\n");
        return;
    };
    let mut results = [T::zero(); MAX_OUT];
    let mut status = 0;
    let call = T::entry(e);
    let used = stack_used(&mut || {
        // SAFETY: every pointer points to as many values as the entry's
        // argument has (filled above), `results` has room for `out_len`.
        status = unsafe { call(scalars, pointers, results.as_mut_ptr()) };
    });
    out.byte(b' ');
    out.int(i64::from(status));
    out.byte(b' ');
    out.dec(used.saturating_sub(baseline) as u64);
    for v in results.iter().take(e.out_len) {
        out.byte(b' ');
        out.hex(v.wide().to_bits());
    }
    out.byte(b'\n');
}

/// One nalgebra view (feature `nalgebra` of the kernels), so that the panic
/// check covers the views: the rigid body's u̇ at the setup values, as
/// `nalgebra rigid_body udot STATUS VALUES…`.
fn nalgebra_view(out: &mut Out) {
    use kanegen_kernels::nalgebra::rigid_body;
    use nalgebra::SVector;
    let (mut q, mut u, mut params, mut inputs) =
        ([0.0f64; 6], [0.0f64; 6], [0.0f64; 8], [0.0f64; 6]);
    setup::fill("rigid_body", "q", &mut q);
    setup::fill("rigid_body", "u", &mut u);
    setup::fill("rigid_body", "params", &mut params);
    setup::fill("rigid_body", "inputs", &mut inputs);
    let result = rigid_body::udot(
        0.0,
        &SVector::from(q),
        &SVector::from(u),
        &SVector::from(params),
        &SVector::from([0.0f64; 0]),
        &SVector::from(inputs),
    );
    out.str("nalgebra rigid_body udot ");
    match result {
        Ok(v) => {
            out.int(0);
            let [column] = v.data.0;
            for x in column {
                out.byte(b' ');
                out.hex(x.to_bits());
            }
        }
        Err(_) => out.int(1),
    }
    out.byte(b'\n');
}

#[entry]
fn main() -> ! {
    let mut out = Out::new();
    out.str("kanegen-firmware 1\n");
    // the cost of the measurement itself (closure and call), subtracted
    let baseline = stack_used(&mut || {});
    out.str("stack-baseline ");
    out.dec(baseline as u64);
    out.byte(b'\n');
    for (_, entries) in c_abi::MODELS {
        for e in *entries {
            measure::<f64>(&mut out, entries, e, baseline);
            measure::<f32>(&mut out, entries, e, baseline);
        }
    }
    out.flush();
    let opts = Options::FIRMWARE;
    open_loop::run_all::<f64>(&opts, &mut out);
    open_loop::run_all::<f32>(&opts, &mut out);
    out.flush();
    mga_adrc::run::<f64>(&opts, &MgaAdrcConfig::PAPER, &mut out);
    mga_adrc::run::<f32>(&opts, &MgaAdrcConfig::PAPER, &mut out);
    nalgebra_view(&mut out);
    out.str("done\n");
    out.flush();
    halt::exit(debug::EXIT_SUCCESS)
}
