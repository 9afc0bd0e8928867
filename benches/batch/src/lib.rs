//! Batched kernels against the scalar kernels (issue 17): the kernels the
//! benchmark `benches/batch.rs` times. The MGA is the committed crate's
//! (`kanegen_kernels::mga`, `kanegen_kernels::batch::mga`); the 8-link cart
//! is derived and emitted by `build.rs` (scalar module [`nlink_cart_8`],
//! batched module [`batch_nlink_cart_8`]), so that the generator's own
//! output is timed.

pub use kanegen_kernels::{batch, real, registry};

/// The 8-link pendulum on a cart, scalar kernels (generic over `Real`).
#[allow(non_snake_case, clippy::all)]
pub mod nlink_cart_8 {
    include!(concat!(env!("OUT_DIR"), "/nlink_cart_8.rs"));
}

/// The 8-link pendulum on a cart, batched kernels (generic over `Lanes`).
#[allow(non_snake_case, clippy::all)]
pub mod batch_nlink_cart_8 {
    include!(concat!(env!("OUT_DIR"), "/nlink_cart_8_batch.rs"));
}
