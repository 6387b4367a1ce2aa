//! `f32` as a lane type of one lane: the scalar reference ([`crate::shade_point`]) is the model
//! on it. Its `pow` is `libm::powf`, so the reference gives the same bits on every target.

use super::exponent::Exponent;
use super::lane::{Lane, sealed};

impl sealed::Sealed for f32 {
    #[inline(always)]
    fn poly_mul_add(self, b: Self, c: Self) -> Self {
        self * b + c
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f32::from_bits(self.to_bits() & 0x7fff_ffff)
    }
    #[inline(always)]
    fn flush_weight(self) -> Self {
        // The scalar reference flushes nothing.
        self
    }
    #[inline(always)]
    fn load_full(src: &[f32], at: usize) -> Self {
        src.get(at).copied().unwrap_or(0.0)
    }
    #[inline(always)]
    fn store_full(self, dst: &mut [f32], at: usize) {
        if let Some(d) = dst.get_mut(at) {
            *d = self;
        }
    }
    #[inline(always)]
    fn or(a: bool, b: bool) -> bool {
        a | b
    }
    const FLUSHES: bool = false;
    #[inline(always)]
    fn pow_sq_zero_below(_: &Exponent) -> f32 {
        // `libm::powf` flushes nothing.
        0.0
    }
    #[inline(always)]
    fn mask_bits(m: bool) -> u32 {
        u32::from(m)
    }
    #[inline(always)]
    fn low_bytes(self, dst: &mut [u8]) {
        if let Some(d) = dst.first_mut() {
            *d = self.to_bits() as u8;
        }
    }
    #[inline(always)]
    fn split_exponent_normal(self) -> (Self, Self) {
        let i = self.to_bits().wrapping_sub(super::lane::SQRT_HALF_BITS) as i32;
        let e = i >> 23;
        let m = f32::from_bits(self.to_bits().wrapping_sub((e << 23) as u32));
        (m - 1.0, e as f32)
    }
    #[inline(always)]
    fn half_exp2_from_shifted(self) -> Self {
        let k = self.to_bits().wrapping_sub(super::lane::SHIFT_BITS) as i32;
        f32::from_bits(((k + 126) as u32) << 23)
    }
    #[inline(always)]
    fn pow_lanes(self, n: Self) -> Self {
        // The caller took an exponent below 2⁻¹²⁶ as 0 before halving it (`At::with_specular`).
        libm::powf(self, n)
    }
}

impl Lane for f32 {
    type Mask = bool;
    const LANES: usize = 1;

    #[inline(always)]
    fn splat(x: f32) -> Self {
        x
    }
    #[inline(always)]
    fn load(src: &[f32]) -> Self {
        src.first().copied().unwrap_or(0.0)
    }
    #[inline(always)]
    fn store(self, dst: &mut [f32]) {
        if let Some(d) = dst.first_mut() {
            *d = self;
        }
    }
    #[inline(always)]
    fn lane(self, i: usize) -> f32 {
        if i == 0 { self } else { 0.0 }
    }
    #[inline(always)]
    fn mul_add(self, b: Self, c: Self) -> Self {
        // Never fused (Rust does not contract `a * b + c`): the same two roundings on every
        // target, CPU and build. (Also no `f32::mul_add`, a libm call without FMA hardware, and
        // no detour through `wide`, whose four scalar lanes on targets without SIMD cost 2.5 KB
        // of Cortex-M4 code.)
        self * b + c
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        if self > o { self } else { o }
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        if self < o { self } else { o }
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        #[cfg(feature = "std")]
        {
            f32::sqrt(self)
        }
        #[cfg(all(not(feature = "std"), target_arch = "arm", target_abi = "eabihf"))]
        {
            vsqrt(self)
        }
        #[cfg(all(
            not(feature = "std"),
            not(all(target_arch = "arm", target_abi = "eabihf"))
        ))]
        {
            libm::sqrtf(self)
        }
    }
    #[inline(always)]
    fn gt(self, o: Self) -> bool {
        self > o
    }
    #[inline(always)]
    fn ge(self, o: Self) -> bool {
        self >= o
    }
    #[inline(always)]
    fn eq(self, o: Self) -> bool {
        self == o
    }
    #[inline(always)]
    fn select(m: bool, t: Self, f: Self) -> Self {
        if m { t } else { f }
    }
    #[inline(always)]
    fn and(a: bool, b: bool) -> bool {
        a & b
    }
    #[inline(always)]
    fn not(m: bool) -> bool {
        !m
    }
    #[inline(always)]
    fn any(m: bool) -> bool {
        m
    }
    #[inline(always)]
    fn pow(self, n: &Exponent) -> Self {
        // `libm` also with `std`: `std`'s `powf` is the platform's, and differs between targets.
        libm::powf(self, n.value())
    }
    #[inline(always)]
    fn pow_sq(self, n: &Exponent) -> Self {
        libm::powf(self, n.half())
    }
}

/// `√x` by the FPU's `vsqrt.f32`, on 32-bit ARM with the hard-float ABI (a Cortex-M4F, M7,
/// M33, an ARMv7-A): `core` has no stable way to the instruction without `std`, and `libm`'s
/// `sqrtf` is a software routine there (about 50 integer instructions against this one's 6,
/// and `sqrt` is in every light's distance and every point's view direction: `ci/cross.sh m4f`
/// counts the instructions per lane-light). The same bits: IEEE 754 requires a
/// correctly rounded square root, and both are (`vsqrt.f32` rounds by FPSCR's mode, which is
/// round-to-nearest-even as Rust assumes everywhere); `-0` gives `-0`, a NaN stays NaN, a
/// negative number gives the default NaN, as `libm`'s. The determinism table on the Cortex-M4F
/// (`ci/check_bits.py`) holds with it.
#[cfg(all(not(feature = "std"), target_arch = "arm", target_abi = "eabihf"))]
#[inline(always)]
#[allow(unsafe_code)]
fn vsqrt(x: f32) -> f32 {
    let bits: u32;
    // SAFETY: the hard-float ABI (`target_abi = "eabihf"`) means a VFP unit, and every VFP
    // version (VFPv2 on, FPv4-SP of the Cortex-M4F) has `vsqrt.f32`. Rust names no `s`
    // register class without its `vfp2` feature (double precision, which a Cortex-M4F lacks),
    // so the operand and the result travel in core registers, and the block works in `s15`,
    // declared clobbered (`out("s15") _`): no other register changes, no memory or stack is
    // touched (`nomem`, `nostack`), and the result depends on the input alone (`pure`).
    // FPSCR's cumulative exception bits may be set, as by any float operation (hence no
    // `preserves_flags`).
    unsafe {
        core::arch::asm!(
            "vmov s15, {x}",
            "vsqrt.f32 s15, s15",
            "vmov {r}, s15",
            x = in(reg) x.to_bits(),
            r = lateout(reg) bits,
            out("s15") _,
            options(pure, nomem, nostack),
        );
    }
    f32::from_bits(bits)
}
