#![doc = include_str!("../../../docs/integration.md")]
//!
//! ---
//!
//! This crate is shared by the host tests of the firmware and the C ABI:
//! building the firmware and the static library with cargo (into a target
//! directory of their own, beside the tests'), running QEMU, parsing the
//! firmware's report, and the host's own runs of the same loops. The
//! integration guide above is its documentation, so that its examples are
//! compiled and run as doctests.

use kanegen_loops::{Outcome, Sink, Skip};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// The flight computer's target.
pub const TARGET: &str = "thumbv7em-none-eabihf";

/// The repository root.
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The target directory of the nested builds: `<tests' target dir>/nested`.
pub fn nested_target_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("the test knows its executable");
    // <target>/<profile>/deps/<test>
    let target = exe
        .ancestors()
        .nth(3)
        .map(Path::to_path_buf)
        .unwrap_or_else(|| repo_root().join("firmware/target"));
    target.join("nested")
}

/// Runs cargo on the firmware workspace; panics with its output on failure.
pub fn cargo(args: &[&str]) {
    let manifest = repo_root().join("firmware/Cargo.toml");
    run_checked(
        Command::new(env!("CARGO"))
            .args(args)
            .arg("--manifest-path")
            .arg(&manifest)
            .env("CARGO_TARGET_DIR", nested_target_dir())
            // v0 mangling names each monomorphisation (`udot::<f32>`), so that
            // the symbol sizes can be told apart per precision
            .env("CARGO_ENCODED_RUSTFLAGS", "-Csymbol-mangling-version=v0")
            .env_remove("RUSTFLAGS"),
        &format!("cargo {args:?}"),
    );
}

/// Runs `cmd` to its end and returns its output, asserting that it started
/// and succeeded (a failure names `what` and shows its stderr).
pub fn run_checked(cmd: &mut Command, what: &str) -> Output {
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("{what} does not start: {e}"));
    assert!(
        out.status.success(),
        "{what} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// Builds the release firmware (with `features`) and returns its ELF.
pub fn build_firmware(features: &[&str]) -> PathBuf {
    let features = features.join(",");
    let mut args = vec![
        "build",
        "--release",
        "-p",
        "kanegen-firmware",
        "--target",
        TARGET,
    ];
    if !features.is_empty() {
        args.extend(["--features", &features]);
    }
    cargo(&args);
    nested_target_dir().join(format!("{TARGET}/release/kanegen-firmware"))
}

/// Runs `elf` under `qemu-system-arm -machine mps2-an386 -cpu cortex-m4`
/// with semihosting; returns its standard output. Panics if QEMU is
/// missing, fails, or takes longer than `timeout`.
pub fn run_qemu(elf: &Path, timeout: Duration) -> String {
    let mut child = Command::new("qemu-system-arm")
        .args([
            "-machine",
            "mps2-an386",
            "-cpu",
            "cortex-m4",
            "-nographic",
            "-monitor",
            "none",
            "-serial",
            "none",
            "-semihosting-config",
            "enable=on,target=native",
            "-kernel",
        ])
        .arg(elf)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("qemu-system-arm runs (apt-get install qemu-system-arm)");
    let stdout = child.stdout.take().expect("piped");
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        std::io::Read::read_to_string(&mut std::io::BufReader::new(stdout), &mut s)
            .expect("qemu's output is text");
        s
    });
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().expect("qemu can be waited for") {
            break s;
        }
        if start.elapsed() > timeout {
            let _ = child.kill();
            let _ = child.wait();
            panic!("QEMU did not finish within {timeout:?}");
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    let out = reader.join().expect("reader thread");
    let mut err = String::new();
    if let Some(mut e) = child.stderr.take() {
        let _ = std::io::Read::read_to_string(&mut e, &mut err);
    }
    assert!(
        status.success(),
        "the firmware exited with {status} (stderr: {err})\n{}",
        &out[out.len().saturating_sub(2000)..]
    );
    out
}

/// One run of a loop: its samples and how it ended.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Run {
    /// `open_loop` model name, or `mga_adrc`.
    pub name: String,
    /// `f64` or `f32`.
    pub precision: String,
    /// Values per sample.
    pub channels: usize,
    /// (step, values).
    pub samples: Vec<(usize, Vec<f64>)>,
    /// `ok N`, `fail STEP CODE`, `skip REASON`.
    pub end: String,
}

/// One kernel called once by the firmware.
#[derive(Clone, Debug, PartialEq)]
pub struct KernelCall {
    /// Model.
    pub model: String,
    /// Kernel.
    pub kernel: String,
    /// `f64` or `f32`.
    pub precision: String,
    /// Its status (0 = success).
    pub status: i32,
    /// Stack it used, bytes (the painted window's deepest write, less the
    /// measurement's own baseline).
    pub stack: usize,
    /// Its outputs (f32 widened exactly).
    pub outputs: Vec<f64>,
    /// False if the firmware's buffers were too small to call it.
    pub measured: bool,
}

/// The firmware's report.
#[derive(Clone, Debug, Default)]
pub struct Report {
    /// Runs, in order.
    pub runs: Vec<Run>,
    /// Kernel calls, in order.
    pub kernels: Vec<KernelCall>,
    /// The measurement's own stack, bytes (subtracted).
    pub stack_baseline: usize,
    /// Whether the report ended with `done`.
    pub done: bool,
}

fn bits(s: &str) -> f64 {
    f64::from_bits(u64::from_str_radix(s, 16).expect("hex bits"))
}

/// Parses the firmware's semihosting output.
pub fn parse(text: &str) -> Report {
    let mut r = Report::default();
    for line in text.lines() {
        let w: Vec<&str> = line.split_whitespace().collect();
        match w.first().copied() {
            Some("stack-baseline") => r.stack_baseline = w[1].parse().expect("number"),
            Some("kernel") if w.len() >= 6 => r.kernels.push(KernelCall {
                model: w[1].into(),
                kernel: w[2].into(),
                precision: w[3].into(),
                status: w[4].parse().expect("status"),
                stack: w[5].parse().expect("stack"),
                outputs: w[6..].iter().map(|s| bits(s)).collect(),
                measured: true,
            }),
            Some("kernel") if w.len() == 5 && w[4] == "skip" => r.kernels.push(KernelCall {
                model: w[1].into(),
                kernel: w[2].into(),
                precision: w[3].into(),
                status: 0,
                stack: 0,
                outputs: Vec::new(),
                measured: false,
            }),
            Some("kernel") => panic!("unreadable kernel line: {line}"),
            Some("run") => r.runs.push(Run {
                name: w[1].into(),
                precision: w[2].into(),
                channels: w[3].parse().expect("channels"),
                ..Run::default()
            }),
            Some("s") => {
                let run = r.runs.last_mut().expect("a sample belongs to a run");
                run.samples.push((
                    w[1].parse().expect("step"),
                    w[2..].iter().map(|s| bits(s)).collect(),
                ));
            }
            Some("end") => {
                r.runs.last_mut().expect("an end belongs to a run").end = w[1..].join(" ");
            }
            Some("done") => r.done = true,
            _ => {}
        }
    }
    r
}

/// A [`Sink`] that keeps every run, as the report has them.
#[derive(Default)]
pub struct Collect {
    /// The runs.
    pub runs: Vec<Run>,
}

impl Sink for Collect {
    fn begin(&mut self, run: &str, precision: &str, channels: usize) {
        self.runs.push(Run {
            name: run.into(),
            precision: precision.into(),
            channels,
            ..Run::default()
        });
    }

    fn sample(&mut self, step: usize, values: &[f64]) {
        if let Some(r) = self.runs.last_mut() {
            r.samples.push((step, values.to_vec()));
        }
    }

    fn end(&mut self, outcome: Outcome) {
        if let Some(r) = self.runs.last_mut() {
            r.end = match outcome {
                Outcome::Completed { steps } => format!("ok {steps}"),
                Outcome::Failed { step, error } => format!("fail {step} {}", error.code()),
                Outcome::Skipped(Skip::NoRhs) => "skip no-rhs".into(),
                Outcome::Skipped(Skip::TooLarge) => "skip too-large".into(),
            };
        }
    }
}

/// What the firmware flies, flown on the host: every model open loop and
/// the MGA closed loop, f64 then f32 (the firmware's order).
pub fn host_runs() -> Vec<Run> {
    use kanegen_flight::adrc::MgaAdrcConfig;
    use kanegen_loops::{mga_adrc, open_loop, Options};
    let mut c = Collect::default();
    let opts = Options::FIRMWARE;
    open_loop::run_all::<f64>(&opts, &mut c);
    open_loop::run_all::<f32>(&opts, &mut c);
    mga_adrc::run::<f64>(&opts, &MgaAdrcConfig::PAPER, &mut c);
    mga_adrc::run::<f32>(&opts, &MgaAdrcConfig::PAPER, &mut c);
    c.runs
}

/// Calls an entry point of the C ABI on the host (through its uniform
/// adapter) with the inputs the firmware uses: status and outputs. An
/// argument another kernel produces (`kanegen_loops::setup::produced_by`:
/// `solve`'s M and f) is that kernel's result in the same precision, as in
/// the firmware.
pub fn call_entry(e: &kanegen_kernels::c_abi::Entry, precision: &str) -> (i32, Vec<f64>) {
    use kanegen_loops::setup;
    let mut scalars = Vec::new();
    let mut arrays: Vec<Vec<f64>> = Vec::new();
    for a in e.args {
        if a.scalar {
            scalars.push(setup::value(e.model, a.name, 0, 1));
        } else if let Some(s) = setup::produced_by(e.kernel, a.name).and_then(|k| {
            kanegen_kernels::c_abi::MODELS
                .iter()
                .filter(|(m, _)| *m == e.model)
                .flat_map(|(_, entries)| entries.iter())
                .find(|s| s.kernel == k && s.out_len == a.len)
        }) {
            let (status, values) = call_entry(s, precision);
            if status != 0 {
                return (status, Vec::new());
            }
            arrays.push(values);
        } else {
            arrays.push(
                (0..a.len)
                    .map(|i| setup::value(e.model, a.name, i, a.len))
                    .collect(),
            );
        }
    }
    match precision {
        "f64" => {
            let pointers: Vec<*const f64> = arrays.iter().map(|a| a.as_ptr()).collect();
            let mut out = vec![0.0f64; e.out_len];
            // SAFETY: every array has its argument's length, `out` has `out_len`.
            let status = unsafe { (e.f64)(&scalars, &pointers, out.as_mut_ptr()) };
            (status, out)
        }
        _ => {
            let scalars: Vec<f32> = scalars.iter().map(|&v| v as f32).collect();
            let arrays: Vec<Vec<f32>> = arrays
                .iter()
                .map(|a| a.iter().map(|&v| v as f32).collect())
                .collect();
            let pointers: Vec<*const f32> = arrays.iter().map(|a| a.as_ptr()).collect();
            let mut out = vec![0.0f32; e.out_len];
            // SAFETY: as above.
            let status = unsafe { (e.f32)(&scalars, &pointers, out.as_mut_ptr()) };
            (status, out.iter().map(|&v| v as f64).collect())
        }
    }
}

/// max_i |a_i − b_i| / max_i |b_i| (absolute where b is all zero).
pub fn vector_deviation(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let err = a
        .iter()
        .zip(b)
        .map(|(x, y)| {
            if x.to_bits() == y.to_bits() {
                0.0
            } else {
                (x - y).abs()
            }
        })
        .fold(
            0.0f64,
            |m, v| if v.is_nan() { f64::INFINITY } else { m.max(v) },
        );
    if a.len() != b.len() {
        return f64::INFINITY;
    }
    if scale > 0.0 {
        err / scale
    } else {
        err
    }
}
