//! `wide`'s `f32x4`, `f32x8` and `f32x16` as lane types: the build's own SIMD (SSE2 on x86_64
//! by default, NEON on aarch64, `simd128` on wasm32), chosen by `cfg` when the crate is compiled.
//! The only file that names `wide`'s vector types.

use super::lane::{Lane, SHIFT_BITS, SQRT_HALF_BITS, sealed};
use super::simd::{Array, simd_common};

macro_rules! wide_lane {
    ($t:ident, $u:ident, $i:ident, $n:literal) => {
        impl Array<$n> for wide::$t {
            #[inline(always)]
            fn from_array(a: &[f32; $n]) -> Self {
                wide::$t::from(*a)
            }
            #[inline(always)]
            fn write_array(self, d: &mut [f32; $n]) {
                *d = wide::$t::to_array(self);
            }
        }

        impl sealed::Sealed for wide::$t {
            #[inline(always)]
            fn poly_mul_add(self, b: Self, c: Self) -> Self {
                wide::$t::mul_add(self, b, c)
            }
            #[inline(always)]
            fn abs(self) -> Self {
                wide::$t::abs(self)
            }
            simd_common!(sealed, $n);
            #[inline(always)]
            fn or(a: Self, b: Self) -> Self {
                a | b
            }
            #[inline(always)]
            fn mask_bits(m: Self) -> u32 {
                // (`u32` in wide 1.7, a narrower integer in 1.8.)
                u32::from(m.to_bitmask())
            }
            #[inline(always)]
            fn low_bytes(self, dst: &mut [u8]) {
                let b = self.to_array().map(|v| v.to_bits() as u8);
                match dst.first_chunk_mut::<$n>() {
                    Some(d) => *d = b,
                    None => {
                        for (d, v) in dst.iter_mut().zip(b) {
                            *d = v;
                        }
                    }
                }
            }
            #[inline(always)]
            fn split_exponent_normal(self) -> (Self, Self) {
                let bits: wide::$i = self.to_bits().cast_signed();
                let i: wide::$i = bits - wide::$i::splat(SQRT_HALF_BITS as i32);
                let e: wide::$i = i >> 23_u32;
                let shifted: wide::$i = e << 23_u32;
                let m = wide::$t::from_bits((bits - shifted).cast_unsigned());
                (m - wide::$t::splat(1.0), e.round_float())
            }
            #[inline(always)]
            fn half_exp2_from_shifted(self) -> Self {
                let k: wide::$i = self.to_bits().cast_signed() - wide::$i::splat(SHIFT_BITS as i32);
                let biased: wide::$i = (k + wide::$i::splat(126)) << 23_u32;
                wide::$t::from_bits(biased.cast_unsigned())
            }
        }

        impl Lane for wide::$t {
            type Mask = wide::$t;
            const LANES: usize = $n;

            #[inline(always)]
            fn splat(x: f32) -> Self {
                wide::$t::splat(x)
            }
            simd_common!(lane, $n);
            #[inline(always)]
            fn max(self, o: Self) -> Self {
                // `fast_max` is `maxps` where x86 has SSE (`self > o ? self : o`); elsewhere
                // (other architectures, and x86 without SSE, `i586`, where `wide`'s fallback
                // gives `max(NaN, 0) = NaN` and `max(-0, +0) = -0`) spell it out so every
                // target has the same semantics as the `f32` impl.
                #[cfg(any(all(target_arch = "x86", target_feature = "sse"), target_arch = "x86_64"))]
                {
                    wide::$t::fast_max(self, o)
                }
                #[cfg(not(any(all(target_arch = "x86", target_feature = "sse"), target_arch = "x86_64")))]
                {
                    self.simd_gt(o).select(self, o)
                }
            }
            #[inline(always)]
            fn min(self, o: Self) -> Self {
                #[cfg(any(all(target_arch = "x86", target_feature = "sse"), target_arch = "x86_64"))]
                {
                    wide::$t::fast_min(self, o)
                }
                #[cfg(not(any(all(target_arch = "x86", target_feature = "sse"), target_arch = "x86_64")))]
                {
                    self.simd_lt(o).select(self, o)
                }
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                wide::$t::sqrt(self)
            }
            #[inline(always)]
            fn gt(self, o: Self) -> Self {
                self.simd_gt(o)
            }
            #[inline(always)]
            fn ge(self, o: Self) -> Self {
                self.simd_ge(o)
            }
            #[inline(always)]
            fn eq(self, o: Self) -> Self {
                self.simd_eq(o)
            }
            #[inline(always)]
            fn select(m: Self, t: Self, f: Self) -> Self {
                m.select(t, f)
            }
            #[inline(always)]
            fn and(a: Self, b: Self) -> Self {
                a & b
            }
            #[inline(always)]
            fn not(m: Self) -> Self {
                !m
            }
            #[inline(always)]
            fn any(m: Self) -> bool {
                m.any()
            }
        }
    };
}

wide_lane!(f32x4, u32x4, i32x4, 4);
wide_lane!(f32x8, u32x8, i32x8, 8);
wide_lane!(f32x16, u32x16, i32x16, 16);

#[cfg(test)]
mod tests {
    use super::super::lane::Lane;

    /// `mask_bits` has bit `i` set exactly where lane `i` of the mask is, for every lane type.
    fn mask_bits_are_the_lanes<L: Lane>() {
        let x: [f32; 16] = core::array::from_fn(|i| i as f32);
        for k in 0..=L::LANES {
            for pattern in [0x5555_u32, 0xaaaa, 0xffff, 0x8001, 0] {
                // Lane i is set where bit i of the pattern is and i < k.
                let t: [f32; 16] = core::array::from_fn(|i| {
                    if pattern >> i & 1 == 1 && i < k {
                        -1.0
                    } else {
                        99.0
                    }
                });
                let m = L::load(&x).gt(L::load(&t));
                let want = pattern & ((1u32 << k) - 1);
                assert_eq!(L::mask_bits(m), want, "{} lanes, k = {k}", L::LANES);
            }
        }
    }

    /// `max` and `min` of every lane type are the `f32` ones, bit for bit, at NaN (either
    /// operand), signed zeros, infinities and equal values: the contract of `Lane::max`.
    fn max_min_are_the_f32_ones<L: Lane>() {
        let v = [
            0.0,
            -0.0,
            f32::NAN,
            1.0,
            -1.0,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::MIN_POSITIVE,
        ];
        for i in 0..v.len() {
            let a16: [f32; 16] = core::array::from_fn(|k| v[(i + k) % v.len()]);
            for &b in &v {
                let (x, y) = (L::load(&a16), L::splat(b));
                let (mx, mn) = (x.max(y), x.min(y));
                for (k, &a) in a16.iter().enumerate().take(L::LANES) {
                    let (wmax, wmin) = (<f32 as Lane>::max(a, b), <f32 as Lane>::min(a, b));
                    assert_eq!(mx.lane(k).to_bits(), wmax.to_bits(), "max({a}, {b})");
                    assert_eq!(mn.lane(k).to_bits(), wmin.to_bits(), "min({a}, {b})");
                }
            }
        }
    }

    #[test]
    fn max_min_of_every_lane_type() {
        max_min_are_the_f32_ones::<wide::f32x4>();
        max_min_are_the_f32_ones::<wide::f32x8>();
        max_min_are_the_f32_ones::<wide::f32x16>();
    }

    #[test]
    fn mask_bits_of_every_lane_type() {
        mask_bits_are_the_lanes::<f32>();
        mask_bits_are_the_lanes::<wide::f32x4>();
        mask_bits_are_the_lanes::<wide::f32x8>();
        mask_bits_are_the_lanes::<wide::f32x16>();
    }
}
