//! kanegen against its peers, one harness: for each system the same
//! argument layout `(t, q, u, params, specified, inputs)` in every
//! implementation, so that one benchmark (`benches/peers.rs`) and one test
//! (`tests/agree.rs`) call them all.
//!
//! - [`kanegen`]: kanegen's kernels. The registered `nlink_cart_3` and `mga`
//!   come from the committed crate `kanegen-kernels`; the other n-link sizes
//!   (up to n = 64, whose `udot` is the looped solve of `kanegen::looped`,
//!   and n = 8…24 with that `udot` too, `nlink_cart_<n>_looped`, and with
//!   the unrolled LDLᵀ `udot`, `nlink_cart_<n>_unrolled`) and the
//!   runtime-geometry MGA are derived and emitted by `build.rs`.
//! - [`sympy`]: SymPy's `KanesMethod` + `sympy.cse`, printed as Rust by
//!   `derive.py` (committed in `gen/sympy/`).
//! - [`casadi`]: the same expressions as CasADi SX functions, generated as C
//!   by CasADi (committed in `gen/casadi/`) and compiled at `-O3` by
//!   `build.rs`.
//!
//! - [`wrenfold`]: the same expressions through wrenfold (`from_sympy`,
//!   `transpile` with its default optimisation, `RustGenerator`), committed
//!   in `gen/wrenfold/`; its code is generic over the `wrenfold-traits`
//!   crate's `Span2D`/`OutputSpan2D`, implemented here for the harness's
//!   arrays ([`wrenfold_support`]).
//! - [`symforce`]: the same expressions through SymForce's `Codegen` with
//!   `RustConfig()` (nalgebra `SVector`/`SMatrix` arguments), its Rust
//!   printer's `_print_Pow` patched to bracket a compound base (committed in
//!   `gen/symforce/`); [`symforce_unpatched`] is the MGA through the printer
//!   as released (`gen/symforce_unpatched/`), which the agreement test shows
//!   to be wrong.
//! - [`pinocchio`] (`cfg(pinocchio)`, when the venv has Pinocchio's wheel):
//!   Pinocchio's `aba()` on the same n-link cart, the free rigid body and
//!   the MGA with its segments locked, C++ (`cpp/pinocchio_aba.cpp`)
//!   compiled by `build.rs` against the wheel's headers and
//!   `libpinocchio_default`.
//!
//! The peers' u̇ = M⁻¹ f, an `nalgebra` LU with partial pivoting (static
//! sizes), is `lu.rs`, included by the benchmark and the test.

pub use kanegen_kernels::{real, registry};

/// The n of the n-link family that have kernels (as `build.rs`, `derive.py`).
pub const NS: [usize; 7] = [1, 2, 4, 8, 12, 16, 24];

/// Calls `$mac!($pre, …, MODEL, …)` with every model the peers generate
/// (`gen/<peer>/<model>.*`): the one list of them.
macro_rules! with_peer_models {
    ($mac:ident $(, $pre:tt)*) => {
        $mac!(
            $($pre,)*
            nlink_cart_1,
            nlink_cart_2,
            nlink_cart_3,
            nlink_cart_4,
            nlink_cart_8,
            nlink_cart_12,
            nlink_cart_16,
            nlink_cart_24,
            mga,
            mga_runtime
        );
    };
}

/// One module per model, including the peer's generated Rust
/// `gen/<dir>/<model>.rs`.
macro_rules! rust_peer {
    ($dir:literal, $($m:ident),*) => {
        $(
            #[allow(clippy::all, clippy::pedantic, unused_parens, non_snake_case)]
            pub mod $m {
                include!(concat!(env!("CARGO_MANIFEST_DIR"), "/gen/", $dir, "/", stringify!($m), ".rs"));
            }
        )*
    };
}

/// kanegen's kernels.
pub mod kanegen {
    pub use kanegen_kernels::mga;
    pub use kanegen_kernels::nlink_cart_3;
    include!(concat!(env!("OUT_DIR"), "/kanegen_nlink_cart_1.rs"));
    include!(concat!(env!("OUT_DIR"), "/kanegen_nlink_cart_2.rs"));
    include!(concat!(env!("OUT_DIR"), "/kanegen_nlink_cart_4.rs"));
    include!(concat!(env!("OUT_DIR"), "/kanegen_nlink_cart_8.rs"));
    include!(concat!(env!("OUT_DIR"), "/kanegen_nlink_cart_12.rs"));
    include!(concat!(env!("OUT_DIR"), "/kanegen_nlink_cart_16.rs"));
    include!(concat!(env!("OUT_DIR"), "/kanegen_nlink_cart_24.rs"));
    include!(concat!(env!("OUT_DIR"), "/kanegen_mga_runtime.rs"));
    // the large members (`udot` by the articulated-body recursion:
    // `kanegen::mechanics::recursive`), and members switched to the looped
    // `udot` (`kanegen::looped`), for comparison
    include!(concat!(env!("OUT_DIR"), "/kanegen_nlink_cart_32.rs"));
    include!(concat!(env!("OUT_DIR"), "/kanegen_nlink_cart_48.rs"));
    include!(concat!(env!("OUT_DIR"), "/kanegen_nlink_cart_64.rs"));
    include!(concat!(env!("OUT_DIR"), "/kanegen_nlink_cart_8_looped.rs"));
    include!(concat!(env!("OUT_DIR"), "/kanegen_nlink_cart_12_looped.rs"));
    include!(concat!(env!("OUT_DIR"), "/kanegen_nlink_cart_16_looped.rs"));
    include!(concat!(env!("OUT_DIR"), "/kanegen_nlink_cart_24_looped.rs"));
    include!(concat!(env!("OUT_DIR"), "/kanegen_nlink_cart_32_looped.rs"));
    include!(concat!(env!("OUT_DIR"), "/kanegen_nlink_cart_48_looped.rs"));
    include!(concat!(env!("OUT_DIR"), "/kanegen_nlink_cart_64_looped.rs"));
    // members switched back to the unrolled LDLᵀ `udot`
    // (`kanegen::mechanics::use_unrolled_udot`), to compare it with the
    // recursion they get (`kanegen::mechanics::recursive::RECURSIVE_FROM`)
    include!(concat!(
        env!("OUT_DIR"),
        "/kanegen_nlink_cart_8_unrolled.rs"
    ));
    include!(concat!(
        env!("OUT_DIR"),
        "/kanegen_nlink_cart_12_unrolled.rs"
    ));
    include!(concat!(
        env!("OUT_DIR"),
        "/kanegen_nlink_cart_16_unrolled.rs"
    ));
    include!(concat!(
        env!("OUT_DIR"),
        "/kanegen_nlink_cart_24_unrolled.rs"
    ));
}

/// The large n-link members (kernels in [`kanegen`], `udot` by the
/// articulated-body recursion).
pub const LARGE_NS: [usize; 3] = [32, 48, 64];

/// The members that also have the looped `udot`
/// (`kanegen::nlink_cart_<n>_looped`).
pub const LOOPED_NS: [usize; 7] = [8, 12, 16, 24, 32, 48, 64];

/// SymPy-printed Rust (`gen/sympy/<model>.rs`): `mass_matrix`, `forcing`,
/// `qdot` of each model.
pub mod sympy {
    with_peer_models!(rust_peer, "sympy");
}

/// The harness's arrays as the `wrenfold-traits` spans wrenfold's Rust
/// takes: [`Col`] an input column vector, [`Vector`] and [`Mat`] (row-major)
/// outputs. The generated code is `#[inline]` and the accessors
/// `#[inline(always)]`, so the wrappers cost nothing.
pub mod wrenfold_support {
    use wrenfold_traits::{OutputSpan2D, Span2D};

    /// An input column vector.
    pub struct Col<'a, const N: usize>(pub &'a [f64; N]);
    impl<const N: usize> Span2D<N, 1> for Col<'_, N> {
        type ValueType = f64;
        #[inline(always)]
        fn get(&self, i: usize, _j: usize) -> f64 {
            self.0[i]
        }
    }
    /// An output column vector.
    pub struct Vector<const N: usize>(pub [f64; N]);
    impl<const N: usize> OutputSpan2D<N, 1> for Vector<N> {
        type ValueType = f64;
        #[inline(always)]
        fn set(&mut self, i: usize, _j: usize, val: f64) {
            self.0[i] = val;
        }
    }
    /// An output matrix, row-major.
    pub struct Mat<const N: usize>(pub [[f64; N]; N]);
    impl<const N: usize> OutputSpan2D<N, N> for Mat<N> {
        type ValueType = f64;
        #[inline(always)]
        fn set(&mut self, i: usize, j: usize, val: f64) {
            self.0[i][j] = val;
        }
    }
}

/// wrenfold-generated Rust (`gen/wrenfold/<model>.rs`): `mass_matrix`,
/// `forcing`, `qdot` of each model with the harness layout.
pub mod wrenfold {
    with_peer_models!(rust_peer, "wrenfold");
}

/// SymForce-generated Rust, patched printer (`gen/symforce/<model>.rs`).
pub mod symforce {
    with_peer_models!(rust_peer, "symforce");
}

/// SymForce-generated Rust of the MGA through SymForce 0.12's printer as
/// released (`gen/symforce_unpatched/mga.rs`): not timed; the agreement
/// test shows its forcing wrong.
pub mod symforce_unpatched {
    rust_peer!("symforce_unpatched", mga);
}

/// CasADi-generated C (`gen/casadi/<model>.c`), compiled at `-O3`, behind a
/// safe wrapper.
#[cfg(casadi)]
pub mod casadi {
    use std::os::raw::c_int;

    /// `casadi_int` as generated (`long long int`).
    pub type CasadiInt = i64;
    /// CasADi's two C signatures, written once: `eval` (inputs, outputs,
    /// work vectors, memory slot) and `work` (the four work-vector sizes),
    /// each after the tokens `[…]` that start the declaration and before
    /// an optional `;` that ends it.
    macro_rules! casadi_signature {
        (eval, [$($start:tt)+] $($end:tt)?) => {
            $($start)+(
                arg: *const *const f64,
                res: *const *mut f64,
                iw: *mut CasadiInt,
                w: *mut f64,
                mem: c_int,
            ) -> c_int $($end)?
        };
        (work, [$($start:tt)+] $($end:tt)?) => {
            $($start)+(
                sz_arg: *mut CasadiInt,
                sz_res: *mut CasadiInt,
                sz_iw: *mut CasadiInt,
                sz_w: *mut CasadiInt,
            ) -> c_int $($end)?
        };
    }
    type Eval = casadi_signature!(eval, [unsafe extern "C" fn]);
    type Work = casadi_signature!(work, [unsafe extern "C" fn]);

    /// One CasADi function with its work vectors, allocated once.
    pub struct Function {
        eval: Eval,
        args: Vec<*const f64>,
        res: Vec<*mut f64>,
        iw: Vec<CasadiInt>,
        w: Vec<f64>,
    }

    impl Function {
        fn new(eval: Eval, work: Work) -> Self {
            let (mut a, mut r, mut iw, mut w) = (0, 0, 0, 0);
            // SAFETY: the generated `_work` only writes the four sizes.
            unsafe { work(&mut a, &mut r, &mut iw, &mut w) };
            Function {
                eval,
                args: vec![std::ptr::null(); a.max(6) as usize],
                res: vec![std::ptr::null_mut(); r.max(1) as usize],
                iw: vec![0; iw as usize],
                w: vec![0.0; w as usize],
            }
        }

        /// Evaluates at `(t, q, u, params, specified, inputs)` into `out`
        /// (the function's dense output, row-major for M). The slices must
        /// have the lengths the function was generated for.
        #[inline]
        pub fn call(&mut self, t: f64, args: [&[f64]; 5], out: &mut [f64]) {
            self.args[0] = &t;
            for (slot, a) in self.args[1..6].iter_mut().zip(args) {
                *slot = a.as_ptr();
            }
            self.res[0] = out.as_mut_ptr();
            // SAFETY: the pointers are valid for the lengths the generated
            // code reads and writes (the caller's contract), and `iw`, `w`
            // have the sizes `_work` asked for.
            unsafe {
                (self.eval)(
                    self.args.as_ptr(),
                    self.res.as_ptr(),
                    self.iw.as_mut_ptr(),
                    self.w.as_mut_ptr(),
                    0,
                );
            }
        }
    }

    macro_rules! peer {
        ($($m:ident),*) => {
            $(
                /// The model's CasADi functions.
                pub mod $m {
                    mod ffi {
                        use super::super::CasadiInt;
                        use std::os::raw::c_int;
                        paste_extern!($m);
                    }
                    /// M (row-major), f and q̇ of the model.
                    pub fn functions() -> [super::Function; 3] {
                        [
                            super::Function::new(ffi::mass_matrix, ffi::mass_matrix_work),
                            super::Function::new(ffi::forcing, ffi::forcing_work),
                            super::Function::new(ffi::qdot, ffi::qdot_work),
                        ]
                    }
                }
            )*
        };
    }
    macro_rules! paste_extern {
        ($m:ident) => {
            casadi_extern!($m, mass_matrix, mass_matrix_work);
            casadi_extern!($m, forcing, forcing_work);
            casadi_extern!($m, qdot, qdot_work);
        };
    }
    /// One CasADi function `$f` of model `$m` and its `_work` query, as
    /// CasADi's C names them (`<model>_<function>`).
    macro_rules! casadi_extern {
        ($m:ident, $f:ident, $work:ident) => {
            extern "C" {
    casadi_signature!(eval, [
                    #[link_name = concat!(stringify!($m), "_", stringify!($f))]
                    pub fn $f
                ];);
    casadi_signature!(work, [
                    #[link_name = concat!(stringify!($m), "_", stringify!($work))]
                    pub fn $work
                ];);
            }
        };
    }
    with_peer_models!(peer);
}

/// Pinocchio's `aba()` (C++, `cpp/pinocchio_aba.cpp`), behind a safe
/// wrapper: one [`Aba`] per model and parameter set, built once; `udot`
/// takes kanegen's `(q, u, inputs)` and returns kanegen's u̇.
#[cfg(pinocchio)]
pub mod pinocchio {
    use std::os::raw::{c_int, c_void};

    extern "C" {
        fn kpin_nlink_new(n: c_int, params: *const f64) -> *mut c_void;
        fn kpin_rigid_body_new(params: *const f64) -> *mut c_void;
        fn kpin_mga_locked_new(params: *const f64, delta: *const f64) -> *mut c_void;
        fn kpin_free(h: *mut c_void);
    }

    /// Declares each `kpin_<model>_udot(h, q, u, inputs, udot)`: u̇ of the
    /// model behind `h` into `udot`, 0 on success.
    macro_rules! udot_fns {
        ($($f:ident),+) => {
            extern "C" {
                $(fn $f(
                    h: *mut c_void,
                    q: *const f64,
                    u: *const f64,
                    inputs: *const f64,
                    udot: *mut f64,
                ) -> c_int;)+
            }
        };
    }
    udot_fns!(kpin_nlink_udot, kpin_rigid_body_udot, kpin_mga_udot);

    type Udot =
        unsafe extern "C" fn(*mut c_void, *const f64, *const f64, *const f64, *mut f64) -> c_int;

    /// A Pinocchio model and its data, with the system's u̇.
    pub struct Aba<const N: usize> {
        handle: *mut c_void,
        udot: Udot,
        n_inputs: usize,
    }

    /// Pinocchio threw (the C++ side catches every exception).
    #[derive(Debug, Clone, Copy, PartialEq, Eq)]
    pub struct AbaFailed;

    impl<const N: usize> Aba<N> {
        fn from(handle: *mut c_void, udot: Udot, n_inputs: usize) -> Result<Self, AbaFailed> {
            if handle.is_null() {
                Err(AbaFailed)
            } else {
                Ok(Aba {
                    handle,
                    udot,
                    n_inputs,
                })
            }
        }

        /// u̇ at kanegen's `(q, u, inputs)` (the inputs the model reads:
        /// `[F]` for the n-link cart, six body-frame loads otherwise).
        #[inline]
        pub fn udot(
            &mut self,
            q: &[f64; N],
            u: &[f64; N],
            inputs: &[f64],
        ) -> Result<[f64; N], AbaFailed> {
            let mut out = [0.0; N];
            // SAFETY: `handle` is a live model of N speeds (`new`), the
            // arrays have the lengths the C++ side reads and writes, and
            // `inputs` is checked to be long enough.
            let rc = if inputs.len() >= self.n_inputs {
                unsafe {
                    (self.udot)(
                        self.handle,
                        q.as_ptr(),
                        u.as_ptr(),
                        inputs.as_ptr(),
                        out.as_mut_ptr(),
                    )
                }
            } else {
                1
            };
            if rc == 0 {
                Ok(out)
            } else {
                Err(AbaFailed)
            }
        }
    }

    impl<const N: usize> Drop for Aba<N> {
        fn drop(&mut self) {
            // SAFETY: `handle` came from a `kpin_*_new` and is freed once.
            unsafe { kpin_free(self.handle) }
        }
    }

    /// The n-link cart (N = n + 1 speeds), params `[m0, m, l, g]`.
    pub fn nlink<const N: usize>(params: &[f64; 4]) -> Result<Aba<N>, AbaFailed> {
        let n = c_int::try_from(N.checked_sub(1).ok_or(AbaFailed)?).map_err(|_| AbaFailed)?;
        // SAFETY: reads four parameters.
        Aba::from(
            unsafe { kpin_nlink_new(n, params.as_ptr()) },
            kpin_nlink_udot,
            1,
        )
    }

    /// The free rigid body, params `[m, Ixx, Iyy, Izz, Ixy, Iyz, Ixz, g]`.
    pub fn rigid_body(params: &[f64; 8]) -> Result<Aba<6>, AbaFailed> {
        // SAFETY: reads eight parameters.
        Aba::from(
            unsafe { kpin_rigid_body_new(params.as_ptr()) },
            kpin_rigid_body_udot,
            6,
        )
    }

    /// The MGA with its segments locked at `delta`, params
    /// `[M_F, M_W, Ix, Iy, Iz, I1, I2, I3, g, η, H, L_in, L_out]`.
    pub fn mga_locked(params: &[f64; 13], delta: &[f64; 4]) -> Result<Aba<6>, AbaFailed> {
        // SAFETY: reads thirteen parameters and four Δ.
        Aba::from(
            unsafe { kpin_mga_locked_new(params.as_ptr(), delta.as_ptr()) },
            kpin_mga_udot,
            6,
        )
    }
}
