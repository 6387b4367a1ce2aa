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
//! these functions' bodies.

use core::marker::PhantomData;

#[cfg(target_arch = "x86_64")]
use super::dispatch::Isa;
use super::dispatch::Level;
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

/// `body` on 16 lanes in one AVX-512 register.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq,avx512vl,avx512bw,avx2,fma")]
fn avx512_body<B: Body>(body: B) {
    body.run::<super::x86::Z16>();
}

/// `body` on 16 lanes in two AVX registers.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn avx2_body<B: Body>(body: B) {
    body.run::<super::x86::Y16>();
}

#[cfg(test)]
mod tests {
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
