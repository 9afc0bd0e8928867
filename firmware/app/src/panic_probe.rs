//! The panic check's control: a firmware that can panic (an index the
//! compiler cannot prove in bounds). Its ELF must contain the panic handler
//! and `core::panicking`, which the real firmware's must not
//! (`firmware/host/tests/firmware.rs`): the check can see a panic path.
#![no_std]
#![no_main]

mod halt;

use cortex_m_rt::entry;
use cortex_m_semihosting::debug;

#[entry]
fn main() -> ! {
    let table = [1u8, 2, 3, 4];
    let i = core::hint::black_box(2usize);
    let v = table[i];
    core::hint::black_box(v);
    halt::exit(debug::EXIT_SUCCESS)
}
