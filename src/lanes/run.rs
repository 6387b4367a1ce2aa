//! Running a loop over lane groups at an instruction-set level: [`Body`] (the loop, written once
//! for every lane type) and [`Exec`] (where it runs: at a [`Level`], or on a lane type the caller
//! names).
//!
//! A [`Body`] is a struct of a call's checked arguments with one `run<L: Lane>`: the batch
//! kernels, the normal transform, the encoders. [`Level`]'s [`Exec::run`] compiles it three
//! times on x86_64, once per [`Isa`]: on the build's own [`Fast`] lanes, and inside the
//! `#[target_feature]` functions [`avx512_body`] (on [`Z16`](super::x86::Z16)) and
//! [`avx2_body`] (on [`Y16`](super::x86::Y16)). Everything a body runs must inline into them,
//! with **no closures that touch lanes**: a closure is compiled without the function's
//! `#[target_feature]`, and where LLVM leaves it out of line each lane operation in it is a call
//! on spilled registers (`ci/inlined.sh` reads the disassembly for calls out of these two
//! functions).
//!
//! # Safety
//! The calls of [`avx512_body`] and [`avx2_body`] are the crate's only `unsafe` calls outside
//! the intrinsics lanes (`super::x86`). Each is made only where a [`Level`] of at least its
//! instruction set exists, and a `Level` is the proof that the CPU has it ([`Level::detect`] asks
//! the CPU; [`Level::new_unchecked`] is the caller's word, under its `# Safety` contract); the
//! lane types [`Z16`](super::x86::Z16) and [`Y16`](super::x86::Y16) are made nowhere but in
//! these functions' bodies. Each function is compiled with exactly the features of
//! [`Isa::target_features`](super::dispatch::Isa::target_features) for its level (one list,
//! `dispatch`'s `with_features!`, for the attribute, the detection and the contract), so what
//! the compiler may use is what the `Level` vouches for. The tests below run both lane types
//! operation by operation against `wide`'s; under Miri (`ci/miri.sh`) they run `Y16` only
//! (`super::x86`'s "Safety" says what checks `Z16`).

use core::marker::PhantomData;

use super::dispatch::Level;
#[cfg(target_arch = "x86_64")]
use super::dispatch::{Isa, with_features};
use super::lane::Lane;
use super::width::Fast;

/// A loop over lane groups written once for every lane type, which [`Exec::run`] compiles for
/// an instruction set and runs.
pub(crate) trait Body {
    /// The loop on the lanes `L`. Its input is validated before: it only reads and writes what
    /// the checks allowed.
    fn run<L: Lane>(self);
}

/// Where a [`Body`] runs: at a [`Level`] (the dispatched entry points), or on the lanes `L`
/// compiled for the build's own target features ([`On`]: `batch::shade_lanes::<L>`).
pub(crate) trait Exec: Copy {
    /// Runs `body`.
    fn run<B: Body>(self, body: B);
}

/// The lanes `L`, compiled for the build's target features.
pub(crate) struct On<L>(PhantomData<L>);

impl<L> Clone for On<L> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<L> Copy for On<L> {}

impl<L> On<L> {
    /// The lanes `L`.
    pub(crate) const LANES: Self = On(PhantomData);
}

impl<L: Lane> Exec for On<L> {
    #[inline(always)]
    fn run<B: Body>(self, body: B) {
        on::<L, B>(body);
    }
}

/// `body` on `L`, as a function of its own: each kernel (an `L` and a [`Body`] type) is one
/// function, and, unoptimized, one stack frame (the forced inlining of optimized builds would
/// otherwise pile every kernel's frame into the caller's).
#[inline(never)]
fn on<L: Lane, B: Body>(body: B) {
    body.run::<L>();
}

impl Exec for Level {
    /// The AVX-512 or AVX2 + FMA compilation of `body` at those levels (x86_64), else the
    /// build's [`Fast`] lanes. Also where the build's own target features already include the
    /// level (`-C target-cpu=native`): then a native build runs exactly the kernels the default
    /// build dispatches to, on the intrinsics lanes, never slower for being built for the CPU
    /// (`wide` spells some operations less well than the intrinsics lanes: the encoders'
    /// narrowing ran 3x slower on its AVX-512 lanes). `tests` below check the lane type per
    /// level, and `.ci/run` runs them in a native build.
    #[inline(always)]
    fn run<B: Body>(self, body: B) {
        #[cfg(target_arch = "x86_64")]
        {
            match self.isa() {
                // SAFETY: a `Level` of this instruction set exists, so the CPU has every feature
                // `avx512_body` is compiled with (`Level`'s contract, kept by `Level::detect`
                // and by `Level::new_unchecked`'s caller; module docs).
                #[allow(unsafe_code)]
                Isa::Avx512 => return unsafe { avx512_body(body) },
                // SAFETY: as above, for `avx2_body`.
                #[allow(unsafe_code)]
                Isa::Avx2Fma => return unsafe { avx2_body(body) },
                Isa::Baseline => {}
            }
        }
        On::<Fast>::LANES.run(body);
    }
}

/// A `#[target_feature]` function running a body on `$lanes`, compiled with the features of
/// `dispatch`'s `with_features!` list (the one `Level::detect` checks).
#[cfg(target_arch = "x86_64")]
macro_rules! body_at {
    ($(#[$doc:meta])* $name:ident, $lanes:ty, [$($f:tt),*]) => {
        $(#[$doc])*
        #[target_feature($(enable = $f),*)]
        fn $name<B: Body>(body: B) {
            body.run::<$lanes>();
        }
    };
}

#[cfg(target_arch = "x86_64")]
with_features!(
    Avx512,
    body_at!(
        /// `body` on 16 lanes in one AVX-512 register.
        avx512_body,
        super::x86::Z16,
    )
);

#[cfg(target_arch = "x86_64")]
with_features!(
    Avx2Fma,
    body_at!(
        /// `body` on 16 lanes in two AVX registers.
        avx2_body,
        super::x86::Y16,
    )
);

#[cfg(all(test, target_arch = "x86_64", feature = "std"))]
mod tests {
    //! The intrinsics lanes (`Z16`, `Y16`) against `wide`'s `f32x16`, operation by operation, in
    //! the `#[target_feature]` functions themselves: bit for bit for every operation but the
    //! polynomial's fused `poly_mul_add` (against `f32::mul_add`). Under Miri (`ci/miri.sh`,
    //! built with the AVX2 features) this runs the `Y16` intrinsics through Miri's checks;
    //! `Z16` is skipped there (Miri lacks `llvm.x86.avx512.max.ps.512`, `min.ps.512` and
    //! `mask.cmp.ps.512`, behind `_mm512_max_ps`, `_mm512_min_ps`, `_mm512_cmp_ps_mask`).

    use super::super::lane::Lane;
    use super::super::pow::Exponent;
    use super::{Body, On};
    use crate::lanes::Exec;

    /// The inputs: IEEE edges, signed zeros, NaN, subnormals, and ordinary values.
    const A: [f32; 16] = [
        0.0,
        -0.0,
        1.0,
        -1.5,
        f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
        1e-40,
        3.25,
        0.7,
        f32::MAX,
        f32::MIN_POSITIVE,
        -2.0,
        0.5,
        1e30,
        -7.0e-3,
    ];
    const B: [f32; 16] = [
        -0.0,
        0.0,
        1.0,
        2.0,
        1.0,
        f32::NAN,
        5.0,
        -1e-40,
        3.25,
        0.25,
        2.0,
        1e-38,
        -2.0,
        0.5,
        -1e30,
        9.0,
    ];
    /// Rows of results: one per operation below, and the bytes of `low_bytes`.
    const ROWS: usize = 26;

    /// Every lane operation on `A` and `B`, a lane group at a time, each result into a row.
    struct Ops<'a>(&'a mut [[f32; 16]; ROWS]);

    impl Body for Ops<'_> {
        fn run<L: Lane>(self) {
            let rows = self.0;
            let mut at = 0;
            while at < 16 {
                let (a, b) = (L::load_at(&A, at), L::load_at(&B, at));
                let (pos, small) = (a.abs(), a.abs().min(L::splat(1.0)));
                let ops = [
                    a + b,
                    a - b,
                    a * b,
                    a / b,
                    -a,
                    a.max(b),
                    a.min(b),
                    pos.sqrt(),
                    L::select(a.gt(b), a, b),
                    L::select(a.ge(b), a, b),
                    L::select(a.eq(b), a, b),
                    L::select(L::and(a.gt(b), L::not(b.eq(b))), a, b),
                    L::splat(if L::any(a.gt(b)) { 1.0 } else { 0.0 }),
                    L::splat(L::mask_bits(a.gt(b)) as f32),
                    a.abs(),
                    a.mul_add(b, a),
                    small.poly_mul_add(L::splat(0.3), L::splat(0.1)),
                    pos.max(L::splat(f32::MIN_POSITIVE))
                        .split_exponent_normal()
                        .0,
                    pos.max(L::splat(f32::MIN_POSITIVE))
                        .split_exponent_normal()
                        .1,
                    (L::splat(12_582_912.0) + L::splat(17.0)).half_exp2_from_shifted(),
                    small.pow(&Exponent::new(37.0)),
                    small.pow_sq(&Exponent::new(5.0)),
                    pos.split_exponent().0,
                    a.flush_weight(),
                    L::load(B.get(at..).unwrap_or(&[])),
                ];
                for (row, v) in rows.iter_mut().zip(ops) {
                    v.store_at(row, at);
                }
                let mut bytes = [0u8; 16];
                let codes = a * L::splat(0.0) + L::splat(8_388_608.0 + 200.0);
                codes.low_bytes(bytes.get_mut(at..).unwrap_or(&mut []));
                for (d, &b) in rows[ROWS - 1].iter_mut().zip(&bytes).skip(at) {
                    *d = f32::from(b);
                }
                at += L::LANES;
            }
        }
    }

    fn results(exec: impl Exec) -> [[f32; 16]; ROWS] {
        let mut rows = [[0.0; 16]; ROWS];
        exec.run(Ops(&mut rows));
        rows
    }

    /// The row of `poly_mul_add`, fused in the intrinsics lanes.
    const FUSED: usize = 16;

    fn check(name: &str, got: &[[f32; 16]; ROWS]) {
        let want = results(On::<wide::f32x16>::LANES);
        for (r, (g, w)) in got.iter().zip(&want).enumerate() {
            for i in 0..16 {
                let w = if r == FUSED {
                    A[i].abs().min(1.0).mul_add(0.3, 0.1)
                } else {
                    w[i]
                };
                let same = g[i].to_bits() == w.to_bits() || (g[i].is_nan() && w.is_nan());
                assert!(same, "{name}: operation {r}, lane {i}: {} != {w}", g[i]);
            }
        }
    }

    #[test]
    #[allow(unsafe_code)]
    fn the_intrinsics_lanes_are_the_wide_lanes() {
        use std::is_x86_feature_detected as has;
        let mut ran = 0;
        if has!("avx2") && has!("fma") {
            let mut rows = [[0.0; 16]; ROWS];
            // SAFETY: the CPU (or Miri's target) has AVX2 and FMA, and so the rest of
            // `with_features!`'s list for that level (`avx` down to `sse3`).
            unsafe { super::avx2_body(Ops(&mut rows)) };
            check("Y16", &rows);
            ran += 1;
        }
        let avx512 = has!("avx512f") && has!("avx512dq") && has!("avx512vl") && has!("avx512bw");
        if !cfg!(miri) && avx512 {
            let mut rows = [[0.0; 16]; ROWS];
            // SAFETY: as above, for the AVX-512 features (and `f16c`, which they imply).
            unsafe { super::avx512_body(Ops(&mut rows)) };
            check("Z16", &rows);
            ran += 1;
        }
        std::eprintln!("intrinsics lanes checked: {ran} of 2");
    }
}

#[cfg(test)]
mod levels {
    use super::{Body, Exec, Lane};
    use crate::dispatch::{Isa, Level};

    /// Records the name of the lane type it runs on.
    struct Name<'a>(&'a mut &'static str);

    impl Body for Name<'_> {
        fn run<L: Lane>(self) {
            *self.0 = core::any::type_name::<L>();
        }
    }

    fn lanes_at(level: Level) -> &'static str {
        let mut name = "";
        level.run(Name(&mut name));
        name
    }

    /// Every level runs its own lane type in every build (the default one, and a native one,
    /// whose own lanes are `wide`'s at the CPU's instruction set: `.ci/run` runs this test
    /// there too), so a native build runs the kernels the default build dispatches to.
    #[test]
    fn each_level_runs_its_lanes_in_any_build() {
        let best = Level::detect_or_baseline();
        let want = |isa| match isa {
            Isa::Avx512 => "phong::lanes::x86::Z16",
            Isa::Avx2Fma => "phong::lanes::x86::Y16",
            Isa::Baseline => core::any::type_name::<crate::lanes::Fast>(),
        };
        for isa in [Isa::Baseline, Isa::Avx2Fma, Isa::Avx512] {
            let level = best.at_most(isa);
            assert_eq!(lanes_at(level), want(level.isa()), "{:?}", level.isa());
        }
        // The compiled level (what a `no_std` build without detection runs) too.
        assert_eq!(lanes_at(Level::compiled()), want(Level::compiled().isa()));
    }
}
