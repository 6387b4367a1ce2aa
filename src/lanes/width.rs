//! Which lanes this build runs: [`Widest`], the lane type of [`crate::batch::shade`] at the
//! baseline level, and whether the target has SIMD at all ([`SIMD`], [`COMPACT`]).

/// Whether the build's target has a SIMD unit that `wide` uses: SSE2 on x86, NEON on aarch64,
/// `simd128` on wasm32. Elsewhere (a Cortex-M4F, RISC-V without V, wasm32 without `simd128`)
/// `wide`'s vectors are arrays of scalars, so wider lanes only multiply the code.
pub(crate) const SIMD: bool = cfg!(any(
    all(
        any(target_arch = "x86", target_arch = "x86_64"),
        target_feature = "sse2"
    ),
    all(target_arch = "aarch64", target_feature = "neon"),
    all(target_arch = "wasm32", target_feature = "simd128"),
));

/// Whether [`crate::batch`] keeps only its general kernel (each light's kind tested at run
/// time) instead of one specialized kernel per common kind of light: with the feature
/// `compact`, and always on targets without SIMD ([`SIMD`]), where the code size matters more
/// than the tests the specialization saves. The same results either way, bit for bit.
pub(crate) const COMPACT: bool = cfg!(feature = "compact") || !SIMD;

/// The lane width [`crate::batch::shade`] uses in this build at [`crate::dispatch::Level::BASELINE`]
/// (on x86_64 with `std` it may run a wider instruction set: [`crate::dispatch`]), chosen by
/// measurement from the target features the crate is compiled with (`BENCHMARKS.md`): `f32x16` on x86 with SSE2
/// (one AVX-512 register, two AVX ones or four SSE ones: on the machines measured, the widest
/// was the fastest with every instruction set).
#[cfg(all(
    any(target_arch = "x86", target_arch = "x86_64"),
    target_feature = "sse2"
))]
pub type Widest = wide::f32x16;

/// The lane width [`crate::batch::shade`] uses in this build: `f32x4` on aarch64 with NEON and
/// on wasm32 with `simd128` (both 128 bits wide).
#[cfg(any(
    all(target_arch = "aarch64", target_feature = "neon"),
    all(target_arch = "wasm32", target_feature = "simd128"),
))]
pub type Widest = wide::f32x4;

/// The lane type [`crate::batch::shade`] uses in this build: one lane, [`super::Single`], on
/// targets without a SIMD unit (`wide` would spell every vector operation as scalar copies, for
/// more code and no speed). `Single` is `f32` with the SIMD lanes' `pow` (squaring for integer
/// exponents, instead of the reference's `libm::powf`) and flush, so `batch::shade` there gives
/// the SIMD lanes' results (the same bits as each lane of `f32x4`, with integer exponents),
/// within [`crate::pow`]'s bound of [`crate::shade_point`]; `batch::shade_lanes::<f32>` is
/// the reference, bit for bit.
#[cfg(not(any(
    all(
        any(target_arch = "x86", target_arch = "x86_64"),
        target_feature = "sse2"
    ),
    all(target_arch = "aarch64", target_feature = "neon"),
    all(target_arch = "wasm32", target_feature = "simd128"),
)))]
pub type Widest = super::Single;

/// The kernel lane type of [`crate::batch::shade`].
pub(crate) type Fast = Widest;
