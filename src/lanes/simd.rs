//! What every SIMD lane type (`wide`'s and the x86 intrinsics') spells the same way: its array
//! form ([`Array`]), the padded loads and stores of a partial group, and [`simd_common!`], the
//! methods written once on them.

/// The array form of a SIMD lane type of `N` lanes, on which [`simd_common!`] writes the
/// operations every SIMD lane type spells the same way.
pub(crate) trait Array<const N: usize>: Sized {
    /// The lanes of `a`.
    fn from_array(a: &[f32; N]) -> Self;
    /// The lanes into `d`.
    fn write_array(self, d: &mut [f32; N]);
    /// The lanes as an array.
    #[inline(always)]
    fn to_array(self) -> [f32; N] {
        let mut a = [0.0; N];
        self.write_array(&mut a);
        a
    }
}

/// `[f32; N]` from the first `N` values of `src`, zeros where it is shorter.
#[inline(always)]
pub(crate) fn padded<const N: usize>(src: &[f32]) -> [f32; N] {
    match src.first_chunk::<N>() {
        Some(a) => *a,
        None => {
            let mut a = [0.0; N];
            for (d, s) in a.iter_mut().zip(src) {
                *d = *s;
            }
            a
        }
    }
}

/// The first `min(N, dst.len())` values of `a` into `dst`.
#[inline(always)]
pub(crate) fn unpad<const N: usize>(a: [f32; N], dst: &mut [f32]) {
    match dst.first_chunk_mut::<N>() {
        Some(d) => *d = a,
        None => {
            for (d, s) in dst.iter_mut().zip(a) {
                *d = s;
            }
        }
    }
}

/// The methods every SIMD lane type of `$n` lanes spells the same way from its [`Array`] form:
/// `simd_common!(sealed, $n)` inside its `Sealed` impl (the full-group loads and stores, the
/// per-lane `pow`), `simd_common!(lane, $n)` inside its `Lane` impl (the partial loads and
/// stores, one lane, the unfused `mul_add`, the uniform `pow`s).
macro_rules! simd_common {
    (sealed, $n:literal) => {
        #[inline(always)]
        fn load_full(src: &[f32], at: usize) -> Self {
            match src.get(at..).and_then(<[f32]>::first_chunk::<$n>) {
                Some(a) => <Self as $crate::lanes::simd::Array<$n>>::from_array(a),
                None => <Self as $crate::lanes::lane::Lane>::splat(0.0),
            }
        }
        #[inline(always)]
        fn store_full(self, dst: &mut [f32], at: usize) {
            if let Some(d) = dst.get_mut(at..).and_then(<[f32]>::first_chunk_mut::<$n>) {
                <Self as $crate::lanes::simd::Array<$n>>::write_array(self, d);
            }
        }
        #[inline(always)]
        fn pow_lanes(self, n: Self) -> Self {
            $crate::lanes::pow::pow_lanes(self, n)
        }
    };
    (lane, $n:literal) => {
        #[inline(always)]
        fn load(src: &[f32]) -> Self {
            <Self as $crate::lanes::simd::Array<$n>>::from_array(&$crate::lanes::simd::padded(src))
        }
        #[inline(always)]
        fn store(self, dst: &mut [f32]) {
            let a = <Self as $crate::lanes::simd::Array<$n>>::to_array(self);
            $crate::lanes::simd::unpad(a, dst);
        }
        #[inline(always)]
        fn lane(self, i: usize) -> f32 {
            let a = <Self as $crate::lanes::simd::Array<$n>>::to_array(self);
            a.get(i).copied().unwrap_or(0.0)
        }
        #[inline(always)]
        fn mul_add(self, b: Self, c: Self) -> Self {
            // Unfused, as every lane type's (a fused one would change the geometry's bits).
            self * b + c
        }
        #[inline(always)]
        fn pow(self, n: &$crate::lanes::exponent::Exponent) -> Self {
            $crate::lanes::pow::pow(self, n)
        }
        #[inline(always)]
        fn pow_sq(self, n: &$crate::lanes::exponent::Exponent) -> Self {
            $crate::lanes::pow::pow_sq(self, n)
        }
    };
}

pub(crate) use simd_common;
