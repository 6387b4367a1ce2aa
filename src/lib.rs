//! Shading math: the local illumination model of the classic lecture (MIT 6.837, lecture 5),
//! scalar and SIMD, `no_std`, exact enough to serve as a test oracle.
//!
//! Emissive, ambient, Lambert diffuse, Phong and Blinn-Phong specular, the reflection vector
//! `R`, the half-vector `H`, distance attenuation, colored lights, normals under the inverse
//! transpose, in OpenGL's general form (per-term material and light colors, spot cones,
//! two-sided lighting, a separate specular color), plus a few models past the lecture and GL.
//! One formula, written once over a lane type, serves [`shade_point`] (one point, `f32`) and
//! [`batch::shade`] (structure-of-arrays slices over `wide`'s SIMD lanes).
//!
#![doc = concat!("![The chart of lit spheres: rows vary k_s from 0 to 1, columns the shininess n from 1 to 128](data:image/png;base64,", include_str!("../docs/spheres-small.b64"), ")")]
//!
//! *Rows: `k_s` = 0, 0.25, 0.5, 0.75, 1. Columns: shininess `n` = 1, 4, 10, 30, 80, 128. One
//! warm point light and a cool ambient; `cargo run --release --example spheres`.*
//!
//! # The equation
//!
//! For a point `p` with normal `N`, per color channel (`∘` is the per-channel product):
//!
//! ```text
//! I = I_e + I_a ∘ M_a ∘ C_d
//!   + Σ_lights f_att(d) · spot · [ I_a,l ∘ M_a ∘ C_d                      ambient    (page 5)
//!                                + I_d,l ∘ M_d ∘ C_d · max(N·L, 0)         Lambert    (pages 9-10)
//!                                + gate · I_s,l ∘ M_s · max(N·H, 0)^n ]    Blinn-Phong (pages 13-17)
//! ```
//!
//! with `gate = (N·L > 0)` (no highlight on a face turned from the light), `H = (L + V)/|L + V|`
//! (or Phong's `max(R·V, 0)^n` with `R = 2 N (N·L) - L`, pages 12-16), `f_att` the light's
//! [`Attenuation`] (page 18: `min(1/(c1 + c2 d + c3 d²), 1)`), `spot` its cone factor, `M_*`
//! the [`Material`]'s colors and `C_d` the per-point albedo. The lecture's page-19 aggregate
//! `I_λ = I_aλ k_a C_dλ + f_att I_lλ [k_d C_dλ (N·L) + k_s (N·H)^n]` is the special case
//! [`Material::from_coefficients`] + [`Light::point`]. Output is linear and unclamped.
//!
//! # Conventions
//!
//! - **Every direction points away from the surface**: `L` toward the light, `V` toward the
//!   viewer, `N` the outward unit normal. A [`Source::Directional`] vector points *toward* the
//!   light, as OpenGL's `GL_POSITION` with `w = 0` does.
//! - [`reflect`]`(l, n)` is the lecture's `R = 2 N (N·L) - L`. **glam's** [`glam::Vec3::reflect`]
//!   takes the incident direction instead: `reflect(l, n) == (-l).reflect(n)`.
//! - Normals are used as given (pass unit normals; OpenGL does not normalize them either).
//!   [`NormalMatrix`] transforms and renormalizes them.
//! - Degenerate geometry has defined answers: `L + V = 0` gives `H = 0` (no highlight); a light
//!   at the surface point has no direction (`L = 0`, so only its ambient term, at `f_att(0)`
//!   on the point itself, and within `2⁻⁶⁰` of it at `f_att` of some distance between 0 and
//!   the true one: the `f32` squared distance has underflowed); an eye at the point gives `V = 0`; a singular matrix is an [`Error`], never a NaN normal.
//!   "At the point" means closer than `2⁻⁶⁰` (a squared distance under `2⁻¹²⁰`), where `f32`'s
//!   `|d|²` would underflow and no direction could be computed from it.
//!
//! # Quick start
//!
//! ```
//! use phong::glam::Vec3;
//! use phong::{Attenuation, Light, Material, Scene, Viewer};
//!
//! let lights = [Light::point(Vec3::new(2.0, 2.0, 2.0), Vec3::ONE, Attenuation::new(1.0, 0.09, 0.032)?)];
//! let scene = Scene { ambient: Vec3::splat(0.2), ..Scene::new(&lights, Viewer::Local(Vec3::new(0.0, 0.0, 5.0))) };
//! let material = Material::from_coefficients(Vec3::new(0.8, 0.2, 0.1), 0.1, 0.7, 0.5, 32.0);
//! scene.validate()?;
//! material.validate()?;
//!
//! // One point...
//! let c = phong::shade_point(&scene, &material, Vec3::ZERO, Vec3::Z, Vec3::ONE);
//!
//! // ... or many, as structure-of-arrays slices, on SIMD lanes.
//! let (px, py, pz) = ([0.0, 0.5], [0.0, 0.0], [0.0, 0.0]);
//! let (nx, ny, nz) = ([0.0, 0.0], [0.0, 0.0], [1.0, 1.0]);
//! let mut out = [[0.0f32; 2]; 3];
//! let surfaces = phong::batch::Surfaces::new([&px, &py, &pz], [&nx, &ny, &nz]);
//! phong::batch::shade(&scene, &material, &surfaces, out.each_mut().map(|c| &mut c[..]))?;
//! assert!((out[0][0] - c.x).abs() <= 1e-5 * c.x.max(1.0));
//! # Ok::<(), phong::Error>(())
//! ```
//!
//! # Accuracy
//!
//! - [`shade_point`] is the reference: correctly rounded `sqrt` and division, `libm::powf`. Each
//!   channel lies within `2⁻¹⁹ · S` of the model evaluated exactly with every cosine (`N·L`,
//!   `N·H` or `R·V`, `-L·S`, `N·V`) and distance moved by at most `2⁻¹⁹` (relative), `S` the sum
//!   of the magnitudes of the terms added. The cosine part matters only where the model is
//!   ill-conditioned: `x^n` amplifies a cosine's error `n` times (at `n = 128` a plain
//!   evaluation is off by up to about 300 ulps of `S`, the best any `f32` evaluation can do).
//!   `tests/reference.rs` checks this against an `f64` transcription over the whole domain.
//! - The reference is **deterministic**: [`shade_point`], [`shade_point_split`], [`reflect`],
//!   [`half_vector`], [`Attenuation::factor`], [`Attenuation::for_range`] and [`NormalMatrix`]
//!   with its [`NormalMatrix::transform`] return the same bits for the same inputs on every
//!   target, build and CPU (x86_64 with or without FMA or AVX-512, aarch64, wasm32 with or without
//!   `simd128`, Cortex-M): no fused multiply-add, and `libm` (never the platform's C library) for
//!   `powf`, `logf`, `expf`, `cosf`, also with the `std` feature. `tests/determinism.rs` checks
//!   a table of bits recorded on x86_64, and CI runs it on aarch64, wasm32 and a Cortex-M4F.
//!   One exception, which IEEE leaves to the hardware: where a result is NaN (non-finite or
//!   overflowing input), it is NaN everywhere, but its sign and payload differ (x86 makes
//!   `0xffc0_0000`, ARM `0x7fc0_0000`).
//! - The SIMD lanes compute **bit-identical geometry** to the reference, on every target (every
//!   operation but `pow` is IEEE, unfused and the same in every lane type: see [`lanes`]), so they
//!   make the same decisions at every discontinuity (the gate, the cone edge, the facing test) and
//!   differ from [`shade_point`] only by [`pow`]'s polynomial: at most `2⁻¹⁶ · S` per channel,
//!   anywhere in the valid domain (15 times inside the `1e-4 · max(1, |c|)` that OpenGL parity
//!   asks). That polynomial may use FMA, so for a fractional exponent the SIMD results may differ
//!   between targets and builds in the last bits, within the same bound. `f32` lanes are
//!   bit-identical to [`shade_point`], everywhere; [`lanes::Single`] (one lane, the SIMD
//!   lanes' `pow` and flush) gives each lane of `f32x4`'s results.
//! - **No subnormals on the SIMD lanes**, so no slow path on Intel cores (which take a ~100-cycle
//!   microcode assist per subnormal result) at any shininess or spot exponent; the caller's
//!   FTZ/DAZ state is never touched. [`pow`] flushes results below `2⁻⁶⁴` to 0 (a flushed
//!   result's true value is below `2⁻⁶³`), and the kernels flush a light's weight (attenuation,
//!   spot factor, their product, times visibility) below `2⁻³²`. The full bound is then
//!   `|batch - shade_point| <= 2⁻¹⁶ · S + 2⁻³² · C` per channel, `C` the sum over lights of
//!   `max(1, f_att · spot)` times that light's colors (`|I_a,l ∘ M_a ∘ C_d| + |I_d,l ∘ M_d ∘ C_d|
//!   + |I_s,l ∘ M_s|`: its terms with every cosine and `pow` at 1). Every product the kernels form
//!   then stays normal when the nonzero colors, albedo and visibility are at least `2⁻¹²` in
//!   magnitude and the geometry is not within `2⁻⁵⁸` of grazing (`0 < N·L < 2⁻⁵⁸`); outside that
//!   (tiny colors, coefficients that make `c1 + c2 d + c3 d²` exceed `2¹²⁶`) results are as
//!   stated, only slower. The scalar reference flushes nothing.
//! - `ACCURACY.md` has the measured errors of every term and lane type
//!   (`cargo run --release --example accuracy`).
//!
//! # Choosing a lane type
//!
//! [`batch::shade`] picks [`lanes::Widest`] for the build: `f32x16` on x86 (measured fastest
//! with AVX-512, AVX2 and SSE2 alike: see `BENCHMARKS.md`), `f32x4` on aarch64 (NEON) and on
//! wasm32 with `simd128`, and one lane, [`lanes::Single`], on targets without SIMD (a
//! Cortex-M4F, RISC-V, wasm32 without `simd128`), where `wide`'s vectors would be scalar copies
//! of every operation: more code, no speed. There `batch::shade` also keeps only its general
//! kernel (as with the feature `compact`). `Single` is `f32` with the SIMD lanes' `pow` (an
//! integer shininess by squaring, not by `libm::powf`: a third fewer instructions per light on
//! a Cortex-M4F) and flush, so its results are the SIMD lanes' (within the bound above of
//! [`shade_point`]); `batch::shade_lanes::<f32>` keeps the reference's bits.
//!
//! On x86_64 with `std` (a default feature), [`batch::shade`] also chooses the instruction set
//! at run time ([`dispatch`]): once per process it asks the CPU, and runs the kernels compiled
//! for AVX-512 or for AVX2 + FMA when the CPU has them (no `-C target-cpu=native` needed); a
//! `no_std` caller that knows the CPU passes a [`dispatch::Level`] to [`batch::shade_with`]
//! (or [`tiles::shade_with`], `encode::*_at`, `batch::transform_normals_with`).
//! The levels agree bit for bit except in the non-integer `pow`, within its bound.
//! [`batch::shade_lanes`] takes the lane type explicitly (compiled for the build's features):
//! `f32` for the smallest code (and results bit-identical to [`shade_point`]), `Single` for
//! one lane with the SIMD lanes' `pow` (the fast path where there is no SIMD), `f32x4` for
//! 128-bit SIMD (SSE, NEON, WASM `simd128`), `f32x8` for AVX2, `f32x16` for AVX-512. Every lane
//! type gives results within the bound above; the choice is speed and code size only.
//!
//! # Features and `no_std`
//!
//! The crate is `#![no_std]` and never allocates; nothing in it panics (checked at link time for
//! `thumbv7em-none-eabihf` by `ci/nopanic`). Its only `unsafe` code is the x86_64 SIMD of the
//! run-time dispatch (`core::arch` intrinsics, reached only after the CPU was found to have
//! them: `src/lanes/x86.rs` and `src/lanes/run.rs` state the proof) and, without `std` on
//! 32-bit ARM with the hard-float ABI (a Cortex-M4F), the FPU's `vsqrt.f32` for `f32`'s square
//! root, where `libm`'s is a software routine (`src/lanes/scalar.rs`: the same bits, IEEE's
//! square root being correctly rounded).
//!
//! | feature | default | what it adds | needs |
//! | --- | --- | --- | --- |
//! | `std` | **yes** | run-time CPU detection ([`dispatch::Level::detect`]): `batch::shade`, `batch::transform_normals` and `encode` run AVX-512 or AVX2 + FMA kernels on x86_64 CPUs that have them; `sqrt` from `std` (the hardware instruction; correctly rounded, so the same bits as `libm`'s). `powf`, `logf`, `expf`, `cosf` stay `libm`'s: `std`'s differ between targets. Embedded users set `default-features = false`: `no_std`, and these run the build's own lanes (or the level the caller passes: `shade_with`, `srgb8_at`, ...) | `std` |
//! | `rayon` | no | `batch::par_shade`: the batch across threads (one task per thread, at most 16,384 points each); `tiles::par_shade`, `tiles::par_shade_gbuffer`: rows of tiles across threads | `std` |
//! | `proptest` | no | `strategies`: proptest strategies for valid (and invalid) inputs | `std` |
//! | `compact` | no | smaller code on SIMD targets (x86, aarch64, wasm32 `simd128`): `batch` keeps only its general kernel (each light's kind tested at run time), not one per common kind of light. Same results, bit for bit; slower (`BENCHMARKS.md`). Targets without SIMD (a Cortex-M4F) always get this, with `f32` lanes: no feature to know about | |
//! | `approx` | no | `approx` 0.5's `AbsDiffEq`, `RelativeEq`, `UlpsEq` for [`Vec3x`] (lane-wise), [`Material`], [`Light`], [`Source`], [`Spot`], [`SpotEdge`], [`Attenuation`] | |
//!
//! # Bad input
//!
//! Parameters (scene, material, lights, coefficients, matrices, slice lengths) are checked, and a
//! bad one is an [`Error`] before anything is written. Per-point data (positions, normals,
//! albedo, visibility) is not checked, which would cost a pass over the input; lanes are
//! independent, so a bad point spoils only its own output, and every other output is
//! bit-identical to a run without it. The optional per-point specular amount and power
//! ([`batch::Surfaces::with_specular`]) are checked, as the material's shininess is: one pass
//! over those two slices, only when they are given.
//!
//! | input | function | result |
//! | --- | --- | --- |
//! | NaN or ±∞ in a scene, light or material parameter | `validate`, `batch::*` | [`Error::NotFinite`] naming it |
//! | ... the same, unvalidated | [`shade_point`] | unspecified values, no panic |
//! | NaN or ±∞ in a position, normal, albedo, visibility | `batch::*`, [`shade_point`] | that point's output only (NaN or meaningless) |
//! | zero normal | `batch::*`, [`shade_point`] | emission and ambient only (`N·L = 0`: no diffuse, gate closed) |
//! | zero light or viewer direction, zero spot axis | `validate`, `batch::*`, [`Spot::from_degrees`] | [`Error::ZeroVector`] |
//! | `l + v = 0` | [`half_vector`], the shading | `Vec3::ZERO`: no highlight |
//! | light at the surface point (closer than `2⁻⁶⁰`) | the shading | `L = 0`: no diffuse or specular; its ambient term at `f_att` of a distance in `[0, d]` (`f_att(0)` at the point itself: the `f32` squared distance underflows) |
//! | eye at the surface point (closer than `2⁻⁶⁰`) | the shading | `V = 0` |
//! | mismatched slice lengths | `batch::*` | [`Error::LengthMismatch`] naming the slice the others outvote; nothing written |
//! | `linear` and `out` (or the three channels) of different lengths | [`encode::srgb8`] and the other encoders | [`Error::LengthMismatch`]; nothing written |
//! | NaN, ±∞ or out-of-range linear values | [`encode::srgb8`] and the other encoders | clamped to `[0, 1]`, NaN to 0 |
//! | a normal that is not of unit length | [`batch::Surfaces::check_unit_normals`] (on request: the kernels use normals as given) | [`Error::NotUnitNormal`] naming the point |
//! | `width == 0` | [`tiles::shade`], `tiles::par_shade`, [`tiles::shade_gbuffer`] (and `par_shade_gbuffer`), [`decode::view_positions`] | [`Error::ZeroWidth`]; nothing written |
//! | a length that is not a multiple of `width` | [`tiles::shade`], `tiles::par_shade`, [`tiles::shade_gbuffer`] (and `par_shade_gbuffer`), [`decode::view_positions`] | [`Error::NotRectangular`]; nothing written |
//! | a G-buffer's `depth`, `normals`, `albedo`, `specular_amount`, `specular_power`, `occlusion` of different lengths, or output pixels of another length | [`tiles::shade_gbuffer`] | [`Error::LengthMismatch`] naming the slice the others outvote (then `out`); nothing written |
//! | a G-buffer pixel with no surface (depth at the far plane, [`decode::Ndc::far_depth`], or beyond it, or NaN) | [`tiles::shade_gbuffer`] | not shaded: its output pixel is left untouched |
//! | a non-finite position or normal (or a normal longer than `√1.01`) in a tile | `tiles::*` | that tile keeps every light: each point gets what [`batch::shade`] gives it (a non-finite visibility of a light that cannot reach the tile is not read) |
//! | a `specular_amount` or `specular_power` slice of another length | `batch::*`, `tiles::*` | [`Error::LengthMismatch`] naming it; nothing written |
//! | a specular amount negative or not finite, a specular power outside `[0, 4096]` or NaN | `batch::*`, `tiles::*`, [`batch::Surfaces::validate`] | [`Error::PointOutOfRange`] naming the slice and the point; nothing written |
//! | an `occlusion` slice of another length | `batch::*`, `tiles::*` | [`Error::LengthMismatch`] naming `occlusion`; nothing written |
//! | an occlusion factor outside `[0, 1]` or NaN | `batch::*`, `tiles::*`, [`batch::Surfaces::validate`] | [`Error::PointOutOfRange`] naming `occlusion` and the point; nothing written |
//! | a `coverage` mask of another length than the points | [`tiles::shade_covered`], `tiles::par_shade_covered`, [`decode::coverage`] | [`Error::LengthMismatch`] naming `coverage`; nothing written |
//! | a zero, NaN or infinite normal | [`encode::octahedral_rg`], [`encode::sphere_map_rg`] and the lane encoders | the code of `+z` (octahedral `(0, 0)`), never a panic |
//! | a non-finite `glLight` parameter, `w = 0` with `xyz = 0`, a cutoff other than 180 outside `[0, 90]` | [`Light::from_gl`] | [`Error::NotFinite`], [`Error::ZeroVector`], [`Error::OutOfRange`] naming the `gl.` field |
//! | decoder inputs and outputs of different lengths | `decode::*` | [`Error::LengthMismatch`]; nothing written |
//! | NaN or out-of-range encoded values (normals, depth) | `decode::*` | that pixel's output only |
//! | a visibility slice of another length | `batch::*` | [`Error::VisibilityLength`] naming the light; nothing written |
//! | `visibility` count ≠ light count | `batch::*` | [`Error::VisibilityCount`]; nothing written |
//! | negative or non-finite attenuation coefficient | [`Attenuation::new`], [`Attenuation::unclamped`] | [`Error::Negative`], [`Error::NotFinite`] |
//! | all-zero coefficients | the same | [`Error::ZeroAttenuation`] |
//! | range or radius not finite and positive | [`Attenuation::for_range`], [`Attenuation::windowed`] | [`Error::OutOfRange`], [`Error::NotFinite`] |
//! | shininess or spot exponent outside `[0, 4096]` (`pow::MAX_EXPONENT`; GL's range is `[0, 128]`) | `validate`, `batch::*` | [`Error::OutOfRange`] |
//! | spot cutoff outside `[0°, 90°]` (`cos_cutoff` outside `[0, 1]`) | [`Spot::from_degrees`], `validate` | [`Error::OutOfRange`] (GL's 180° is `spot: None`) |
//! | smooth spot edge with `cos_inner <= cos_cutoff` | `validate`, [`Light::with_smooth_edge_degrees`] | [`Error::EmptySpotEdge`] |
//! | smooth spot edge outside `[0°, 90°]` | [`Light::with_smooth_edge_degrees`] | [`Error::OutOfRange`] |
//! | singular matrix (`|det| <= 2⁻²⁰ Π|columns|`) | [`NormalMatrix::from_mat3`] etc. | [`Error::SingularMatrix`] |
//! | non-finite matrix, or cofactors that overflow | the same | [`Error::NonFiniteMatrix`] |
//! | zero normal | [`NormalMatrix::transform`], [`batch::transform_normals`] | `Vec3::ZERO` |
//! | negative or non-finite distance | [`Attenuation::factor`] | unspecified value, no panic |
//!
//! For valid parameters and finite per-point data whose magnitudes (coordinates, colors, albedo)
//! stay at most `2²⁰`, with normals no longer than 1 and unclamped attenuation only with
//! `c1 >= 2⁻²⁰`, every output is finite (and non-negative when every color is).
//!
//! # Porting OpenGL 1.x/2.x lighting
//!
//! OpenGL 2.1's fixed-function lighting (§2.14.1) is reproduced term for term. GL lights in eye
//! space; so does this crate if you give it eye-space inputs (or any one space, consistently).
//! GL transforms a light's position and spot direction by the modelview matrix current **at the
//! `glLight` call**: do the same when you build the [`Light`]
//! (`modelview.transform_point3(p)` for `w = 1`, `modelview.transform_vector3(d)` for `w = 0`
//! and for the spot direction), and transform normals with [`NormalMatrix::from_mat4`]`(modelview)`.
//!
//! | OpenGL | default | here |
//! | --- | --- | --- |
//! | `glLightModel(GL_LIGHT_MODEL_AMBIENT)` | `(0.2, 0.2, 0.2)` | [`Scene::ambient`] |
//! | `glLightModel(GL_LIGHT_MODEL_LOCAL_VIEWER)` | `GL_FALSE` | [`Scene::viewer`]: `Viewer::Infinite(Vec3::Z)` (false), `Viewer::Local(Vec3::ZERO)` (true) |
//! | `glLightModel(GL_LIGHT_MODEL_TWO_SIDE)` | `GL_FALSE` | [`Scene::two_sided`] (facing decided by `N·V`, not by winding) |
//! | `glLightModel(GL_LIGHT_MODEL_COLOR_CONTROL)` | `GL_SINGLE_COLOR` | [`shade_point`], [`batch::shade`]; `GL_SEPARATE_SPECULAR_COLOR`: [`shade_point_split`], [`batch::shade_split`] |
//! | `glLight(GL_AMBIENT)` | `(0, 0, 0)` | [`Light::ambient`] |
//! | `glLight(GL_DIFFUSE)` | `(1, 1, 1)` light 0, else `0` | [`Light::diffuse`] |
//! | `glLight(GL_SPECULAR)` | `(1, 1, 1)` light 0, else `0` | [`Light::specular`] |
//! | `glLight(GL_POSITION)` | `(0, 0, 1, 0)` | [`Light::source`]: `w ≠ 0`: `Source::Point(xyz / w)`; `w = 0`: `Source::Directional(xyz)` |
//! | `glLight(GL_SPOT_DIRECTION)` | `(0, 0, -1)` | [`Spot::direction`] |
//! | `glLight(GL_SPOT_EXPONENT)` | `0` | [`Spot::exponent`] |
//! | `glLight(GL_SPOT_CUTOFF)` | `180` | `180`: `spot: None`; `0`-`90`: [`Spot::from_degrees`] |
//! | `glLight(GL_CONSTANT/LINEAR/QUADRATIC_ATTENUATION)` | `1, 0, 0` | [`Attenuation::unclamped`]`(k0, k1, k2)` (positional lights only, as in GL), **not** [`Attenuation::new`], which is the lecture's form clamped to 1 |
//! | `glMaterial(GL_AMBIENT)` | `(0.2, 0.2, 0.2)` | [`Material::ambient`] |
//! | `glMaterial(GL_DIFFUSE)` | `(0.8, 0.8, 0.8)` | [`Material::diffuse`] |
//! | `glMaterial(GL_AMBIENT_AND_DIFFUSE)` | | both |
//! | `glMaterial(GL_SPECULAR)` | `(0, 0, 0)` | [`Material::specular`] |
//! | `glMaterial(GL_EMISSION)` | `(0, 0, 0)` | [`Material::emissive`] |
//! | `glMaterial(GL_SHININESS)` | `0` | [`Material::shininess`] |
//! | `glMaterial(GL_FRONT / GL_BACK, ...)` | | the `material` argument / [`Scene::back`] |
//! | `glColorMaterial(GL_EMISSION)` | | [`Scene::color_material`] = [`ColorMaterial::Emission`], material emission `1`, the vertex color as the per-point albedo |
//! | `glColorMaterial(GL_AMBIENT)` | | [`ColorMaterial::Ambient`], material ambient `1` |
//! | `glColorMaterial(GL_DIFFUSE)` | | [`ColorMaterial::Diffuse`], material diffuse `1` (a GLSL shader with its albedo on the diffuse term only) |
//! | `glColorMaterial(GL_SPECULAR)` | | [`ColorMaterial::Specular`], material specular `1` |
//! | `glColorMaterial(GL_AMBIENT_AND_DIFFUSE)` | GL's default mode | [`ColorMaterial::AmbientAndDiffuse`] (the default), material ambient = diffuse = `1` |
//! | `glDisable(GL_COLOR_MATERIAL)` | off | any mode, albedo `(1, 1, 1)` (GL then uses the material's colors alone) |
//! | `glLight*` of one light, all at once | | [`Light::from_gl`]`(&`[`GlLight`]` { .. })`: homogeneous position, colors, spot, attenuation; [`GlLight::DEFAULT`], [`GlLight::LIGHT0`] |
//! | the fixed function's light model | | [`Scene::gl`]: global ambient `0.2`, infinite viewer, one-sided, clamped |
//! | `GL_CLAMP_VERTEX_COLOR` (always on in GL 2.1) | on | [`Scene::clamp_color`] (`false` in [`Scene::new`], `true` in [`Scene::gl`]): primary and secondary clamped to `[0, 1]`, their sum clamped again |
//! | `glEnable(GL_NORMALIZE)` | off | [`NormalMatrix::transform`] normalizes; without it, pass `M⁻ᵀ n` as you have it |
//!
//! [`Material::GL_DEFAULT`] is GL's default material. GL *replaces* the color-material colors by
//! the vertex color where the crate *multiplies* them by the per-point albedo: a material color
//! of `1` there gives GL's result exactly. Not modelled: alpha (GL takes it from the diffuse
//! material).
#![no_std]
#![cfg_attr(docsrs, feature(doc_cfg))]
#![deny(unsafe_code)]
#![warn(missing_docs)]

#[cfg(feature = "std")]
extern crate std;

pub mod batch;
pub mod cull;
pub mod decode;
pub mod encode;
mod harness;
pub mod lanes;
mod model;
mod shader;
pub mod tiles;
mod types;

pub use glam;
pub use wide;

pub use lanes::{Lane, exponent::Exponent, vec3::Vec3x};
#[doc(inline)]
pub use lanes::{dispatch, pow};
pub use model::{ErrorBound, error_bound, shade_point, shade_point_split, shade_point_with};
pub use shader::{MAX_PREPARED_LIGHTS, Shader};
pub use types::{
    Attenuation, ColorMaterial, Error, GlLight, Light, Material, NormalMatrix, Param, PointInputs,
    Scene, Source, Specular, Spot, SpotEdge, Viewer, blinn_phong_specular, half_vector, lambert,
    phong_specular, reflect,
};

#[cfg(feature = "proptest")]
#[cfg_attr(docsrs, doc(cfg(feature = "proptest")))]
pub use harness::strategies;

/// The README's examples, compiled and run as doctests so that they stay true.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
mod readme {}
