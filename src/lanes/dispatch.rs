//! Run-time choice of the instruction set the batch kernels run on.
//!
//! A library is compiled for its target's baseline (SSE2 on x86_64), while the CPU it runs on
//! usually has more. On x86_64, [`crate::batch::shade`] (and `shade_split`, `par_shade`,
//! [`crate::batch::transform_normals`], `tiles::shade`, and the [`crate::encode`] encoders) runs
//! one of three compilations of the same generic kernel:
//!
//! | [`Isa`] | compiled with | lanes |
//! | --- | --- | --- |
//! | [`Isa::Avx512`] | AVX-512 F, DQ, VL, BW, with AVX2, FMA and F16C (all of [`Isa::target_features`]) | 16 `f32` lanes, one `zmm` register |
//! | [`Isa::Avx2Fma`] | AVX2 and FMA (all of [`Isa::target_features`]) | 16 `f32` lanes, two `ymm` registers |
//! | [`Isa::Baseline`] | the build's own target features | [`crate::lanes::Widest`] |
//!
//! With the feature `std`, [`Level::detect`] asks the CPU (`is_x86_feature_detected!`) the first
//! time and caches the answer, and [`crate::batch::shade`] uses it. Without `std` (no detection in
//! `core`), `batch::shade` runs the baseline; a caller that has detected the CPU itself passes
//! what it found to [`crate::batch::shade_with`] through [`Level::new_unchecked`]. A build whose
//! own target features already include an instruction set (`-C target-cpu=native`) detects it
//! at compile time, with or without `std`. On every other architecture there is one level, the
//! baseline (NEON on aarch64, `simd128` on wasm32 when enabled), and every `Level` is it.
//!
//! The levels agree as the lane types do ([`crate::lanes`]): the geometry and every decision of
//! the model are bit-identical; only the non-integer `pow`'s polynomial may be fused (AVX2 + FMA
//! and AVX-512 with `std`), within [`crate::pow`]'s bound.
//!
//! ```
//! use phong::dispatch::{Isa, Level};
//!
//! let best = Level::detect_or_baseline();
//! // Any lower level is always safe to ask for (for example, to compare them).
//! let sse2 = best.at_most(Isa::Baseline);
//! assert_eq!(sse2.isa(), Isa::Baseline);
//! assert!(best.isa() >= sse2.isa());
//! ```

/// Calls `$m!(.. [features])` with the target features the kernels of an [`Isa`] above the
/// baseline are compiled with: every feature the `#[target_feature]` attribute of
/// `lanes::run`'s `avx512_body` / `avx2_body` enables, which is every feature rustc implies from
/// the ones the kernels need (`avx512f` implies `avx2`, `fma` and `f16c`; `avx2` implies `avx`,
/// which implies `sse4.2` down to `sse3`), above the x86_64 baseline (`fxsr`, `sse`, `sse2`).
/// One list for the attribute, for [`Level::detect`] (which checks each) and for the contract
/// ([`Isa::target_features`], [`Level::new_unchecked`]); `tests/dispatch.rs` asks `rustc` that
/// the list is closed under its implications.
macro_rules! with_features {
    (Avx512, $m:ident!($($pre:tt)*)) => {
        $m! {
            $($pre)* [
                "avx512f", "avx512dq", "avx512vl", "avx512bw", "avx2", "fma", "f16c", "avx",
                "sse4.2", "sse4.1", "ssse3", "sse3"
            ]
        }
    };
    (Avx2Fma, $m:ident!($($pre:tt)*)) => {
        $m! { $($pre)* ["avx2", "fma", "avx", "sse4.2", "sse4.1", "ssse3", "sse3"] }
    };
}
#[cfg(target_arch = "x86_64")]
pub(crate) use with_features;

/// The features of [`with_features`] as a slice.
macro_rules! feature_list {
    ([$($f:tt),*]) => {
        &[$($f),*]
    };
}

/// An instruction set the batch kernels are compiled for, lowest first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Isa {
    /// The build's own target features (on x86_64 by default SSE2, the `wide` lanes).
    Baseline,
    /// x86_64 with AVX2 and FMA (Haswell, Zen 1 and later).
    Avx2Fma,
    /// x86_64 with AVX-512 F, DQ, VL and BW, with AVX2 and FMA (Skylake-SP, Ice Lake, Sapphire
    /// Rapids, Zen 4 and later).
    Avx512,
}

impl Isa {
    /// Every target feature the kernels of this level are compiled with (`#[target_feature]`
    /// and what rustc implies from it), above the x86_64 baseline (`fxsr`, `sse`, `sse2`):
    /// what a CPU must have for [`Level::new_unchecked`]`(self)`, and what [`Level::detect`]
    /// checks. Empty for [`Isa::Baseline`].
    ///
    /// | `Isa` | target features |
    /// | --- | --- |
    /// | [`Isa::Avx512`] | `avx512f`, `avx512dq`, `avx512vl`, `avx512bw`, `avx2`, `fma`, `f16c`, `avx`, `sse4.2`, `sse4.1`, `ssse3`, `sse3` |
    /// | [`Isa::Avx2Fma`] | `avx2`, `fma`, `avx`, `sse4.2`, `sse4.1`, `ssse3`, `sse3` |
    ///
    /// ```
    /// use phong::dispatch::Isa;
    /// assert!(Isa::Avx512.target_features().contains(&"f16c"));
    /// assert!(Isa::Baseline.target_features().is_empty());
    /// ```
    #[must_use]
    pub const fn target_features(self) -> &'static [&'static str] {
        match self {
            Isa::Baseline => &[],
            Isa::Avx2Fma => with_features!(Avx2Fma, feature_list!()),
            Isa::Avx512 => with_features!(Avx512, feature_list!()),
        }
    }
}

/// A level the batch kernels may run at on this CPU: an [`Isa`] that is known to be supported.
///
/// Obtained from [`Level::detect`] (with `std`), [`Level::BASELINE`], a lower level of one of
/// those ([`Level::at_most`]), or, for a caller that checked the CPU itself,
/// [`Level::new_unchecked`]. So holding a `Level` is the proof that its instructions exist.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Level(Isa);

impl Level {
    /// The build's baseline: valid on every CPU the build targets.
    pub const BASELINE: Level = Level(Isa::Baseline);

    /// The highest level the build's own target features guarantee (`-C target-cpu=native` or
    /// `-C target-feature=+avx512f,...`), known at compile time.
    #[must_use]
    pub const fn compiled() -> Level {
        Level(compiled_isa())
    }

    /// The highest level this CPU supports, detected once and cached (feature `std`; x86_64; on
    /// other architectures, [`Level::BASELINE`]).
    #[cfg(feature = "std")]
    #[cfg_attr(docsrs, doc(cfg(feature = "std")))]
    #[must_use]
    pub fn detect() -> Level {
        Level(detected())
    }

    /// [`Level::detect`] with `std`, else [`Level::compiled`]: what [`crate::batch::shade`] runs.
    #[must_use]
    pub fn detect_or_baseline() -> Level {
        #[cfg(feature = "std")]
        {
            Level::detect()
        }
        #[cfg(not(feature = "std"))]
        {
            Level::compiled()
        }
    }

    /// The level `isa`, on the caller's word (on architectures other than x86_64, always the
    /// baseline, and this is safe for any `isa`).
    ///
    /// # Safety
    /// On x86_64, the CPU the level is used on must support every target feature the level is
    /// compiled with, implied ones included: each of [`Isa::target_features`] (for
    /// [`Isa::Avx512`] that is `f16c` and `fma` too, which rustc implies from `avx512f`; for
    /// every level above the baseline, `avx` down to `sse3`), and the operating system must
    /// have enabled the register state they use in `XCR0` (for [`Isa::Avx512`], bits 1-2, SSE
    /// and AVX, and 5-7, the opmask and upper ZMM registers; for [`Isa::Avx2Fma`], bits 1-2):
    /// what `is_x86_feature_detected!` checks for each feature of the list, and what
    /// [`Level::detect`] asks. Otherwise the kernels execute instructions the CPU does not
    /// have (the compiler may use any feature of the list anywhere in them).
    #[must_use]
    #[allow(unsafe_code)]
    pub const unsafe fn new_unchecked(isa: Isa) -> Level {
        if cfg!(target_arch = "x86_64") {
            Level(isa)
        } else {
            Level::BASELINE
        }
    }

    /// The instruction set.
    #[must_use]
    pub const fn isa(self) -> Isa {
        self.0
    }

    /// This level, or `isa` if that is lower: always valid, since a CPU that has a level has
    /// every level below it.
    #[must_use]
    pub fn at_most(self, isa: Isa) -> Level {
        Level(self.0.min(isa))
    }
}

/// The highest [`Isa`] in the build's own target features.
const fn compiled_isa() -> Isa {
    if cfg!(all(
        target_arch = "x86_64",
        target_feature = "avx512f",
        target_feature = "avx512dq",
        target_feature = "avx512vl",
        target_feature = "avx512bw",
        target_feature = "avx2",
        target_feature = "fma"
    )) {
        Isa::Avx512
    } else if cfg!(all(
        target_arch = "x86_64",
        target_feature = "avx2",
        target_feature = "fma"
    )) {
        Isa::Avx2Fma
    } else {
        Isa::Baseline
    }
}

/// The CPU's level, detected on the first call and cached (a relaxed atomic: every thread that
/// races on the first call finds the same answer).
#[cfg(feature = "std")]
fn detected() -> Isa {
    use core::sync::atomic::{AtomicU8, Ordering};
    /// 0: not yet; else `1 + Isa as u8`.
    static CACHE: AtomicU8 = AtomicU8::new(0);
    match CACHE.load(Ordering::Relaxed) {
        1 => Isa::Baseline,
        2 => Isa::Avx2Fma,
        3 => Isa::Avx512,
        _ => {
            let isa = ask_cpu();
            CACHE.store(1 + isa as u8, Ordering::Relaxed);
            isa
        }
    }
}

/// Whether the CPU has every feature of a [`with_features`] list (and the OS its registers'
/// state: `is_x86_feature_detected!` checks `XCR0` for each).
#[cfg(all(feature = "std", target_arch = "x86_64"))]
macro_rules! detected_all {
    ([$($f:tt),*]) => {
        true $(&& std::is_x86_feature_detected!($f))*
    };
}

#[cfg(all(feature = "std", target_arch = "x86_64"))]
fn ask_cpu() -> Isa {
    if with_features!(Avx512, detected_all!()) {
        Isa::Avx512
    } else if with_features!(Avx2Fma, detected_all!()) {
        Isa::Avx2Fma
    } else {
        Isa::Baseline
    }
}

#[cfg(all(feature = "std", not(target_arch = "x86_64")))]
fn ask_cpu() -> Isa {
    Isa::Baseline
}
