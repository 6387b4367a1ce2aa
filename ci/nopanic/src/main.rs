//! Link-time proof that no public function of `phong` can reach a panic, on
//! `thumbv7em-none-eabihf` (release, LTO).
//!
//! `_start` calls every public function and kernel of the crate with inputs the optimizer cannot
//! see (`core::hint::black_box`: values, slice lengths and the lane types' contents are opaque),
//! and feeds every result back into `black_box`, so nothing is optimized away. The
//! `#[panic_handler]` calls `phong_nopanic_a_panic_is_reachable`, which is declared here and
//! defined nowhere: if any panic (an index out of bounds, an `unwrap`, an overflow check, an
//! `unreachable!`) survives optimization anywhere in the code `_start` reaches, the handler is
//! reachable, the symbol is referenced, and the link fails with
//! `undefined symbol: phong_nopanic_a_panic_is_reachable`.
//!
//! The calls are grouped by concern, one module each: [`scalar`] (the scalar API, parameters,
//! attenuation, normal matrices, culling), [`lanes`] (the lane types, `Vec3x`, `pow`),
//! [`batches`] (the batch kernels and tiled shading), [`pixels`] (G-buffer decoding and display
//! encoding), [`errors`] (every error, displayed); [`inputs`] makes their opaque inputs, and
//! [`size`] holds the footprint programs of `ci/nopanic.sh`'s size table.
//! `tests/nopanic_covers_api.rs` checks that the files of this folder together call every
//! public function.
//!
//! Build: `cargo build --release --target thumbv7em-none-eabihf` in `ci/nopanic` (or
//! `bash ci/nopanic.sh` from the repository root, which also prints the kernels' code size).
//! Add `--features canary` to check that the check works: it adds one deliberate panic (an
//! index behind `black_box`), and the link must then fail.

#![no_std]
#![no_main]
#![cfg_attr(
    any(feature = "size-point", feature = "size-api"),
    allow(dead_code, unused_imports)
)]

/// The three mutable slices of `$a` (an array of three `&mut [f32]`), reborrowed for one more
/// call.
macro_rules! again {
    ($a:expr) => {{
        let [x, y, z] = &mut $a;
        [&mut **x, &mut **y, &mut **z]
    }};
}

mod batches;
mod errors;
mod inputs;
mod lanes;
mod pixels;
mod scalar;
#[cfg(any(feature = "size-point", feature = "size-api"))]
mod size;

unsafe extern "C" {
    /// Defined nowhere: a reference to it fails the link.
    fn phong_nopanic_a_panic_is_reachable() -> !;
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    // SAFETY: never runs; the call is what makes a reachable panic a link error.
    unsafe { phong_nopanic_a_panic_is_reachable() }
}

/// The entry point (rust-lld's default entry symbol; no runtime crate, no linker script).
#[unsafe(no_mangle)]
pub extern "C" fn _start() -> ! {
    #[cfg(any(feature = "size-point", feature = "size-api"))]
    size::size_probe();
    #[cfg(not(any(feature = "size-point", feature = "size-api")))]
    all();
    #[allow(clippy::empty_loop)]
    loop {}
}

/// Every public function and kernel.
#[cfg(not(any(feature = "size-point", feature = "size-api")))]
fn all() {
    use phong::wide::{f32x4, f32x8, f32x16};
    scalar::scalar_api();
    scalar::gl_and_point_inputs();
    scalar::parameters();
    scalar::attenuation();
    scalar::normals();
    lanes::lanes::<f32>();
    lanes::lanes::<f32x4>();
    lanes::lanes::<f32x8>();
    lanes::lanes::<f32x16>();
    batches::batches();
    scalar::culling();
    batches::tiled();
    pixels::decoding();
    pixels::encoding();
    pixels::frame();
    errors::errors();
    #[cfg(feature = "canary")]
    canary();
}

/// A deliberate panic, for checking the check: an index the optimizer cannot bound.
#[cfg(feature = "canary")]
fn canary() {
    let a = core::hint::black_box([1.0f32; 4]);
    inputs::sink(a[core::hint::black_box(7usize)]);
}
