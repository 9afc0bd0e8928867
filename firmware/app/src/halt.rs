//! The stop of both firmware binaries (`main.rs`, `panic_probe.rs`): exit
//! QEMU over semihosting and never return, and the panic handler, which
//! exits with failure without formatting anything.

use core::panic::PanicInfo;
use cortex_m_semihosting::debug;

/// Exits QEMU with `status`; never returns.
pub fn exit(status: debug::ExitStatus) -> ! {
    debug::exit(status);
    #[allow(clippy::empty_loop)]
    loop {}
}

/// Never formats, never returns. The release firmware must not reference
/// it at all: nothing in it can panic.
#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    exit(debug::EXIT_FAILURE)
}
