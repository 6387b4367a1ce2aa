//! The terms of the aggregate illumination model, written once for every lane type: a lane
//! group's start ([`begin`]), one light's ambient, diffuse and specular terms
//! ([`add_light_deferred`], [`add_highlight`]), and the material applied to the sums
//! ([`finish`]).
//!
//! [`crate::shade_point`] is this code at `T = f32`; [`crate::batch`] runs it at
//! `T = f32x4/8/16` and on the dispatched lanes. The parameters are prepared once
//! ([`super::prepare`]) into plain scalar plans that every path shares, so the scalar and SIMD
//! paths see identical numbers and make identical decisions.

use glam::Vec3;

use super::bits::{flags, has, key};
use super::cone::cone_factor;
use super::prepare::{Eye, LightPlan, Prepared, Skip, fired};
use crate::lanes::{Lane, Vec3x, zero_if_tiny};
use crate::types::{ColorMaterial, attenuation};

/// A lane group of surface points, ready for the lights.
#[derive(Clone, Copy, Debug)]
pub(crate) struct At<T: Lane> {
    p: Vec3x<T>,
    /// The normal, flipped where two-sided lighting sees the back face.
    n: Vec3x<T>,
    /// Unit direction toward the viewer (zero where the eye is at the point).
    v: Vec3x<T>,
    /// `N·V`, for Phong's `R·V = 2 (N·L)(N·V) - L·V` and Blinn-Phong's `N·(d + |d| V)`.
    ndv: T,
    /// `|N|²`, the bound of a squared cosine `(N·H)²`.
    n2: T,
    /// Back-facing lanes (none unless two-sided).
    back: T::Mask,
    /// Lanes whose terms may be skipped where they are zero (`|N|² <= SKIP_N2`, so every
    /// highlight is finite: see [`add_light_deferred`]); none where the skips are off.
    tame: T::Mask,
    /// The squared cosine below which every highlight is exactly `+0` (`0`: never), for the
    /// front and the back exponent alike (`Sealed::pow_sq_zero_below`).
    flush: f32,
    /// Per-point specular intensity, scaling the specular sum (`None`: 1).
    amount: Option<T>,
    /// Per-point specular exponent `n` (`None`: the material's shininess), and `n / 2`.
    power: Option<(T, T)>,
    /// Per-point ambient occlusion, scaling every ambient term (`None`: 1).
    occlusion: Option<T>,
}

impl<T: Lane> At<T> {
    /// Whether the skips of [`add_light_deferred`] are worth their tests in this group: one
    /// lane, or every lane's normal within 90° of the first lane's (`N·N₀ > 0`, as flipped by
    /// two-sided lighting). A skip needs every lane to agree (all facing away from a light, all
    /// below the flush), which a group of random normals almost never does (the 16 normals of
    /// a random group pass this test with probability `2⁻¹⁵`), while a surface's neighboring
    /// pixels nearly always pass it. Only a choice of code: skipping or not gives the same
    /// bits. One test per group instead of a masked test and a branch per light and highlight
    /// (5% of the random workload's time at 4 lights).
    #[inline(always)]
    pub(crate) fn coherent(&self) -> bool {
        if T::LANES == 1 {
            return true;
        }
        let n0 = Vec3x::splat(self.n.lane(0));
        T::all(self.n.dot(n0).gt(T::splat(0.0)))
    }

    /// The same lanes with per-point specular intensity and exponent (G-buffer data:
    /// [`crate::batch::Surfaces::specular_amount`], [`crate::batch::Surfaces::specular_power`]).
    #[inline(always)]
    #[allow(clippy::manual_map)] // no closure in a kernel (below)
    pub(crate) fn with_specular(mut self, amount: Option<T>, power: Option<T>) -> Self {
        self.amount = amount;
        // A `match`, not `Option::map` with a closure: a closure is compiled without the
        // dispatched kernel's instruction set (`lanes::run`).
        // A tiny exponent counts as 0 on `n`, before it is halved, as for the material's:
        // decided on `n/2`, `n = 2⁻¹²⁶` counted as 0 and `0^n` gave 1 where the model has 0
        // (the `specular` fuzz target's `per-point-power-min-positive`).
        self.power = match power {
            Some(n) => {
                let n = zero_if_tiny(n);
                Some((n, n * T::splat(0.5)))
            }
            None => None,
        };
        if self.power.is_some() {
            // The general `pow`, with no threshold of its own.
            self.flush = 0.0;
        }
        self
    }

    /// The same lanes with per-point ambient occlusion ([`crate::batch::Surfaces::occlusion`]).
    #[inline(always)]
    pub(crate) fn with_occlusion(mut self, occlusion: Option<T>) -> Self {
        self.occlusion = occlusion;
        self
    }
}

/// `2⁻¹²⁰`: a squared distance below this (points closer than `2⁻⁶⁰`) counts as zero, so a
/// direction is never taken from a squared length that underflowed.
pub(crate) const NEAR2: f32 = 7.523_164e-37;

/// The per-light sums, before the material multiplies them.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Sums<T: Lane> {
    /// `Σ f_att spot · ambient_i`.
    ambient: Vec3x<T>,
    /// `Σ f_att spot vis · max(N·L, 0) · diffuse_i`.
    diffuse: Vec3x<T>,
    /// `Σ f_att spot vis · gate · spec^n · specular_i`.
    specular: Vec3x<T>,
}

impl<T: Lane> Sums<T> {
    #[inline(always)]
    pub(crate) fn zero() -> Self {
        let z = Vec3x::splat(Vec3::ZERO);
        Sums {
            ambient: z,
            diffuse: z,
            specular: z,
        }
    }
}

/// Starts a lane group at positions `p` with normals `n` (used as given, not normalized).
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn begin<T: Lane>(pre: &Prepared, p: Vec3x<T>, n: Vec3x<T>) -> At<T> {
    let zero = T::splat(0.0);
    let (v, facing) = match pre.eye {
        Eye::Local(e) => {
            let d = Vec3x::splat(e) - p;
            let d2 = d.length_squared();
            // The eye (closer than 2⁻⁶⁰) at the point: V = 0.
            let inv = T::select(d2.gt(T::splat(NEAR2)), T::splat(1.0) / d2.sqrt(), zero);
            (d.scale(inv), n.dot(d))
        }
        Eye::Infinite(v) => {
            let v = Vec3x::splat(v);
            (v, n.dot(v))
        }
    };
    let (n, back) = if pre.two_sided {
        let back = zero.gt(facing);
        (Vec3x::select(back, -n, n), back)
    } else {
        (n, zero.gt(zero))
    };
    let ndv = n.dot(v);
    let n2 = n.length_squared();
    let (tame, flush) = if pre.skips {
        let f = T::pow_sq_zero_below(&pre.front.exponent);
        let f = if pre.back_exponent {
            f.min(T::pow_sq_zero_below(&pre.back.exponent))
        } else {
            f
        };
        (T::splat(SKIP_N2).ge(n2), f)
    } else {
        (zero.gt(zero), 0.0)
    };
    At {
        p,
        n,
        v,
        ndv,
        n2,
        back,
        tame,
        flush,
        amount: None,
        power: None,
        occlusion: None,
    }
}

/// Adds one light's ambient and diffuse terms to `sums` and returns its specular term, up to
/// the `pow` ([`Highlight`]), if it has one. `vis` is the light's visibility for these lanes
/// (`None`: fully visible); it scales the diffuse and specular terms, not the ambient one.
/// Highlights must be added in light order (the sums are then the same, bit for bit, as with
/// [`add_light`]).
///
/// `K` is `0` (test the light's key at run time) or [`flags::FIXED`] plus the light's key (tests
/// resolved at compile time; the caller guarantees `light.key == K & !FIXED`). `SKIP` compiles
/// the skips below in (`true`) or out (`false`: the same bits, without their tests; for lane
/// groups whose lanes are unlikely to agree, [`At::coherent`]).
///
/// # What is skipped, bit-exactly
/// Where every lane of the group needs none of it, this skips the rest of the light (every lane
/// facing away from it, with no per-light ambient term; every lane outside a point spot's cone
/// or beyond a windowed light's reach), its diffuse and specular terms (every lane facing away,
/// after the ambient term), or its highlight (every lane's squared cosine below the `pow`
/// flush: no `pow` evaluated). Each gives the bits of not skipping:
/// - **The sums are never `-0`**: they start at `+0`, and an IEEE sum is `-0` only when both
///   addends are. So adding `±0` changes no sum (`x + ±0 = x` for every `x` but `-0`, NaN
///   included), and a skipped term only has to be exactly `±0` in every lane: a product
///   `c · t` of a (validated, finite) light color `c` and a lane value `t` is `±0` where `t` is.
/// - **Facing away**, `0 >= N·d` (`N·L` for a directional light), with the normal as `begin`
///   left it: flipped to the face toward the viewer under two-sided lighting, so each lane's
///   own lit face is the one tested, front or back. Then `N·L = (N·d)·(1/|d|) <= 0` (`1/|d|`
///   is finite and `>= 0`, or the `L = 0` of a light at the point), the gate is closed, the
///   diffuse term is `w · (+0)` and the highlight's weight is `+0`. These are `±0` where `w`
///   (attenuation, spot factor, visibility) and `y^(n/2)` are finite: a NaN `N·d` (a NaN
///   position or normal) fails `0 >= N·d`, so no NaN lane is skipped; with `N·d` not NaN,
///   `d` is not NaN, so each attenuation is finite (the polynomial's is at most its clamp,
///   `f32::MAX` for GL's; the window's in `[0, 1]`, `0` at an infinite distance) and so is
///   the spot factor; a visibility is taken only where `|v| <= 1` ([`At::tame`] with
///   `vis_ok`, a NaN fails it); and `|N|² <= 1.01` ([`SKIP_N2`], in `tame`) bounds every
///   squared cosine (Blinn-Phong's by `|N|²` through `blinn_sq`'s `min`, NaN included; a NaN
///   cosine squares to `0`), so `y^(n/2)` is finite for every exponent up to
///   [`crate::pow::MAX_EXPONENT`].
/// - **Outside the cone** (`c < cos_cutoff`; `c <= cos_cutoff` for a smooth edge, where the
///   smoothstep is `+0`), **beyond the reach** (`|d|² >= reach²`, as [`beyond_reach`]): the
///   weight `w` is exactly `0` (the attenuation above is finite, times a spot factor of `0`;
///   a NaN `c` or `|d|²` fails the test), so every term, the ambient one too, is `±0` under
///   the same conditions on visibility and `y`.
/// - **Below the flush**, `y < At::flush` in every lane (an integer exponent on SIMD lanes:
///   `Sealed::pow_sq_zero_below`): `pow` is exactly `+0` there (the test is the flush's own,
///   `floor > y`, false for NaN), and the weight is finite (a lit lane's `d` is finite, so is
///   its `w`; visibility as above).
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn add_light_deferred<T: Lane, const K: u32, const SKIP: bool>(
    light: &LightPlan,
    at: &At<T>,
    vis: Option<T>,
    sums: &mut Sums<T>,
) -> Option<Highlight<T>> {
    let k = if has(K, flags::FIXED) { K } else { light.key };
    if has(k, key::OFF) {
        return None;
    }
    let zero = T::splat(0.0);
    let spec = has(k, key::SPECULAR);
    let phong = has(k, key::PHONG);
    let ambient = has(k, key::AMBIENT);
    let vis = match vis {
        Some(v) if !has(K, flags::FIXED) || has(K, flags::VIS) => Some(v),
        _ => None,
    };
    // The lanes that may be skipped at all, and those whose visibility allows the highlight's.
    let (tame, vis_ok) = match vis {
        Some(v) => {
            let ok = T::splat(1.0).ge(v.abs());
            (T::and(at.tame, ok), Some(ok))
        }
        None => (at.tame, None),
    };
    let (lit, ndl, w, y, away) = if has(k, key::POINT) {
        let d = Vec3x::splat(light.at) - at.p;
        let d2 = d.length_squared();
        let nd = at.n.dot(d);
        let away = T::and(tame, zero.ge(nd));
        // Lanes where every term of this light is zero, ambient included (beyond the reach;
        // outside the cone, below).
        let mut gone = if has(k, key::ATT_WINDOW) {
            T::and(tame, d2.ge(T::splat(light.att[1])))
        } else {
            zero.gt(zero)
        };
        if SKIP && !has(k, key::CONE) && T::all(if ambient { gone } else { T::or(gone, away) }) {
            fired(Skip::Light);
            return None;
        }
        let dist = d2.sqrt();
        // A light at the point (closer than 2⁻⁶⁰: its squared distance may have underflowed)
        // has no direction: L = 0, so no diffuse and no specular, and no NaN.
        let inv = T::select(d2.gt(T::splat(NEAR2)), T::splat(1.0) / dist, zero);
        let ndl = nd * inv;
        let [c1, c2, c3, max] = light.att;
        // Every weight is flushed below 2⁻³² on SIMD lanes (`flush_weight`, the identity for
        // `f32`): far from a light, at a cone's edge, so no product below is subnormal.
        let mut w = if has(k, key::ATT_POLY) {
            attenuation::polynomial([c1, c2, c3], max, dist).flush_weight()
        } else if has(k, key::ATT_WINDOW) {
            attenuation::windowed(c1, dist).flush_weight()
        } else {
            T::splat(1.0)
        };
        if has(k, key::CONE) {
            let c = -d.dot(Vec3x::splat(light.cone.axis)) * inv;
            let edge = T::splat(light.cone.cos_cutoff);
            let outside = if has(k, key::SMOOTH) {
                edge.ge(c)
            } else {
                edge.gt(c)
            };
            gone = T::or(gone, T::and(tame, outside));
            if SKIP && T::all(if ambient { gone } else { T::or(gone, away) }) {
                fired(Skip::Light);
                return None;
            }
            let c = cone_factor(&light.cone, &light.cone_exponent, k, c);
            w = (w * c.flush_weight()).flush_weight();
        }
        let y = if !spec {
            zero
        } else if phong {
            squared(phong_cos(at, d.scale(inv), ndl))
        } else {
            // H ∝ L + V ∝ d + |d| V, and N·(d + |d| V) = N·d + |d| N·V: the squared cosine
            // (N·H)² without a square root.
            let hu = at.v.scale_add(dist, d);
            blinn_sq(at.ndv.mul_add(dist, nd), hu.length_squared(), at.n2)
        };
        // The gate: N·L > 0, which is N·d > 0 except for a light at the point (L = 0).
        (ndl.gt(zero), ndl, w, y, T::or(gone, away))
    } else {
        let l = Vec3x::splat(light.at);
        let ndl = at.n.dot(l);
        let away = T::and(tame, zero.ge(ndl));
        if SKIP && !ambient && T::all(away) {
            fired(Skip::Light);
            return None;
        }
        let y = if !spec {
            zero
        } else if phong {
            squared(phong_cos(at, l, ndl))
        } else if has(k, key::HALF) {
            squared(at.n.dot(Vec3x::splat(light.h)))
        } else {
            blinn_sq(ndl + at.ndv, (l + at.v).length_squared(), at.n2)
        };
        (ndl.gt(zero), ndl, T::splat(1.0), y, away)
    };
    if ambient {
        sums.ambient = Vec3x::splat(light.ambient).scale_add(w, sums.ambient);
        if SKIP && T::all(away) {
            fired(Skip::Lit);
            return None;
        }
    }
    let wv = match vis {
        Some(v) => (w * v).flush_weight(),
        None => w,
    };
    let diffuse = T::select(lit, ndl, zero);
    sums.diffuse = Vec3x::splat(light.diffuse).scale_add(wv * diffuse, sums.diffuse);
    if !spec {
        return None;
    }
    if SKIP && T::FLUSHES && at.flush > 0.0 {
        let below = T::splat(at.flush).gt(y);
        if T::all(match vis_ok {
            Some(ok) => T::and(below, ok),
            None => below,
        }) {
            fired(Skip::Flush);
            return None;
        }
    }
    Some(Highlight {
        y,
        weight: T::select(lit, wv, zero),
        color: light.specular,
    })
}

/// A light's specular term, computed up to the `pow`: `weight · color · y^(n/2)` is still to be
/// added (by [`add_highlight`]). Splitting it off lets a kernel start the next light's geometry
/// before this light's `pow`, whose chain of products is the end of a long dependency chain.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Highlight<T: Lane> {
    /// The squared specular cosine.
    y: T,
    /// `f_att · spot · visibility`, or 0 where the gate `N·L > 0` is closed.
    weight: T,
    /// The light's specular color.
    color: Vec3,
}

/// `|N|²` up to which a skipped light's terms are certainly zero: `y ≤ |N|²` for Blinn-Phong,
/// `y ≤ 1 + 4 (|N|² - 1)` for Phong, and any exponent up to [`crate::pow::MAX_EXPONENT`] keeps
/// `y^(n/2)` finite below `1.044`, so `0 · y^(n/2) = 0`.
const SKIP_N2: f32 = 1.01;

/// Whether every lane of `at` is beyond the reach of `light`, a windowed point light (key `k`):
/// there its attenuation, and with it each of its terms, is exactly `+0` (the reach is the
/// radius padded by `2⁻²⁰`, as [`crate::cull::reach`]'s, squared: `LightPlan::att[1]`), so the
/// kernels skip it, bit-exactly (the sums are never `-0`, and adding `+0` changes no other
/// value). Never where a lane's distance or normal is NaN, or a normal is longer than
/// `√1.01` (where `pow` could overflow and `0 · ∞` would not be zero: `At::tame`, which also
/// turns the skip off where the skips are). [`add_light_deferred`] skips such lanes too, with
/// the others it may skip; this test, before the light's visibility is read and its kernel
/// chosen, keeps the blocked loop's many-light scenes cheap.
#[inline(always)]
pub(crate) fn beyond_reach<T: Lane>(light: &LightPlan, k: u32, at: &At<T>) -> bool {
    if !(has(k, key::POINT) && has(k, key::ATT_WINDOW)) {
        return false;
    }
    let d2 = (Vec3x::splat(light.at) - at.p).length_squared();
    let out = T::and(d2.ge(T::splat(light.att[1])), at.tame);
    !T::any(T::not(out))
}

/// Whether [`add_light_deferred`] with its skips (`SKIP`), given no visibility, returns at its
/// first test with nothing added to any lane of `at`: `light` is off, or every lane is gone
/// (beyond a windowed light's reach, as [`beyond_reach`]), or, where the light has no ambient
/// term, every lane is gone or faces away (`N·d ≤ 0`, `N·L ≤ 0` for a directional light). A spot
/// is idle only beyond its reach here (its other test needs its cone). The same tests on the same
/// values, so the same decisions, without a branch between them: a kernel tests a chunk of
/// lights this way first and runs only the others (a group's skip tests, each a branch the
/// lights of a frame take in no pattern, are then mostly not taken).
#[inline(always)]
pub(crate) fn idle<T: Lane, const K: u32>(light: &LightPlan, at: &At<T>) -> bool {
    let k = if has(K, flags::FIXED) { K } else { light.key };
    if has(k, key::OFF) {
        return true;
    }
    let zero = T::splat(0.0);
    let ambient = has(k, key::AMBIENT);
    if has(k, key::POINT) {
        let d = Vec3x::splat(light.at) - at.p;
        let gone = if has(k, key::ATT_WINDOW) {
            T::and(at.tame, d.length_squared().ge(T::splat(light.att[1])))
        } else {
            zero.gt(zero)
        };
        if ambient || has(k, key::CONE) {
            return T::all(gone);
        }
        let away = T::and(at.tame, zero.ge(at.n.dot(d)));
        T::all(T::or(gone, away))
    } else {
        let away = T::and(at.tame, zero.ge(at.n.dot(Vec3x::splat(light.at))));
        !ambient && T::all(away)
    }
}

/// Adds a [`Highlight`] to `sums`: `weight · color · y^(n/2)` (front or back exponent).
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn add_highlight<T: Lane, const K: u32>(
    pre: &Prepared,
    at: &At<T>,
    h: Highlight<T>,
    sums: &mut Sums<T>,
) {
    let s = if let Some((_, half)) = at.power {
        // A per-point exponent (for both faces): the general `pow`, lane by lane.
        h.y.pow_lanes(half)
    } else {
        let mut s = h.y.pow_sq(&pre.front.exponent);
        if (!has(K, flags::FIXED) || has(K, flags::BACK)) && pre.back_exponent {
            s = T::select(at.back, h.y.pow_sq(&pre.back.exponent), s);
        }
        s
    };
    sums.specular = Vec3x::splat(h.color).scale_add(h.weight * s, sums.specular);
}

/// One light of a kernel's software pipeline (`batch`'s uniform loop, `Shader`'s): its terms up
/// to the highlight, then the previous light's highlight (`pending`), and this one's left
/// pending.
#[inline(always)]
pub(crate) fn pipelined<T: Lane, const K: u32, const SKIP: bool>(
    pre: &Prepared,
    light: &LightPlan,
    p: &At<T>,
    vis: Option<T>,
    sums: &mut Sums<T>,
    pending: &mut Option<Highlight<T>>,
) {
    let next = add_light_deferred::<T, K, SKIP>(light, p, vis, sums);
    if let Some(h) = *pending {
        add_highlight::<T, K>(pre, p, h, sums);
    }
    *pending = next;
}

/// The end of a [`pipelined`] loop: the last light's highlight, if one is pending.
#[inline(always)]
pub(crate) fn pipelined_end<T: Lane, const K: u32>(
    pre: &Prepared,
    p: &At<T>,
    sums: &mut Sums<T>,
    pending: Option<Highlight<T>>,
) {
    if let Some(h) = pending {
        add_highlight::<T, K>(pre, p, h, sums);
    }
}

/// Adds one light's contribution to `sums`: [`add_light_deferred`], then its highlight.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn add_light<T: Lane, const K: u32>(
    pre: &Prepared,
    light: &LightPlan,
    at: &At<T>,
    vis: Option<T>,
    sums: &mut Sums<T>,
) {
    if let Some(h) = add_light_deferred::<T, K, true>(light, at, vis, sums) {
        add_highlight::<T, K>(pre, at, h, sums);
    }
}

/// `max(x, 0)²`.
#[inline(always)]
fn squared<T: Lane>(x: T) -> T {
    let x = x.max(T::splat(0.0));
    x * x
}

/// `(N·H)²` from `N·u` and `|u|²` for `u ∝ L + V`: `max(N·u, 0)² / |u|²`, at most `|N|²`, and
/// `0` where `u` vanishes (`L + V = 0`: no half-vector, no highlight), since then `N·u = 0`
/// too. The cap matters only where `u` nearly cancels: `N·u` and `|u|²` are rounded
/// separately, so their ratio there is rounding noise, which could otherwise exceed `|N|²` by
/// any amount and overflow the `pow`.
#[inline(always)]
fn blinn_sq<T: Lane>(nu: T, u2: T, n2: T) -> T {
    (squared(nu) / u2.max(T::splat(f32::MIN_POSITIVE))).min(n2)
}

/// Phong's `R·V = 2 (N·L)(N·V) - L·V`, without forming `R`.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn phong_cos<T: Lane>(at: &At<T>, l: Vec3x<T>, ndl: T) -> T {
    (ndl + ndl).mul_add(at.ndv, -l.dot(at.v))
}

/// The material applied to the sums: `(primary, secondary)`. With `A = (I_a + Σ ambient_i) ·
/// occlusion ∘ ambient` (the ambient terms), `D = Σ diffuse_i ∘ diffuse` (the diffuse terms),
/// `E = emissive` and `S = (Σ specular_i ∘ specular) · amount`, per [`ColorMaterial`] mode
/// (`C` the albedo):
///
/// ```text
/// AmbientAndDiffuse   primary = (A + D) ∘ C + E          secondary = S
/// Diffuse             primary = (D ∘ C + A) + E          secondary = S
/// Ambient             primary = (A ∘ C + D) + E          secondary = S
/// Emission            primary = E ∘ C + (A + D)          secondary = S
/// Specular            primary = (A + D) + E              secondary = S ∘ C
/// ```
///
/// each product and sum rounded as written (no fused multiply-add), then, with GL's clamp,
/// each clamped to `[0, 1]`. The default mode is the arithmetic the crate always had.
/// `amount` is the per-point specular intensity (1 without); `specular` is normalized with the
/// per-point exponent, if any; `occlusion` is 1 without.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn finish<T: Lane>(
    pre: &Prepared,
    at: &At<T>,
    albedo: Vec3x<T>,
    sums: &Sums<T>,
) -> (Vec3x<T>, Vec3x<T>) {
    // A function, not a closure: a closure is compiled without the instruction set of the
    // `#[target_feature]` kernel it is used in, and this one was not inlined there.
    #[inline(always)]
    fn pick<T: Lane>(pre: &Prepared, at: &At<T>, f: Vec3, b: Vec3) -> Vec3x<T> {
        if pre.has_back {
            Vec3x::select(at.back, Vec3x::splat(b), Vec3x::splat(f))
        } else {
            Vec3x::splat(f)
        }
    }
    let (f, b) = (&pre.front, &pre.back);
    let emissive = pick(pre, at, f.emissive, b.emissive);
    let lights = Vec3x::splat(pre.global) + sums.ambient;
    let lights = match at.occlusion {
        Some(o) => lights.scale(o),
        None => lights,
    };
    let ambient = lights.mul_elem(pick(pre, at, f.ambient, b.ambient));
    let diffuse = sums.diffuse.mul_elem(pick(pre, at, f.diffuse, b.diffuse));
    let primary = match pre.color {
        ColorMaterial::AmbientAndDiffuse => (ambient + diffuse).mul_elem_add(albedo, emissive),
        ColorMaterial::Diffuse => diffuse.mul_elem_add(albedo, ambient) + emissive,
        ColorMaterial::Ambient => ambient.mul_elem_add(albedo, diffuse) + emissive,
        ColorMaterial::Emission => emissive.mul_elem_add(albedo, ambient + diffuse),
        ColorMaterial::Specular => (ambient + diffuse) + emissive,
    };
    let specular = match at.power {
        // Energy normalization with the per-point exponent: (n + 8)/(8π), as `MaterialPlan`
        // folds it for the material's shininess.
        Some((n, _)) if pre.normalized => {
            let norm = (n + T::splat(8.0)) / T::splat(8.0 * core::f32::consts::PI);
            pick(pre, at, f.raw_specular, b.raw_specular).scale(norm)
        }
        _ => pick(pre, at, f.specular, b.specular),
    };
    let secondary = sums.specular.mul_elem(specular);
    let secondary = match at.amount {
        Some(a) => secondary.scale(a),
        None => secondary,
    };
    let secondary = if pre.color == ColorMaterial::Specular {
        secondary.mul_elem(albedo)
    } else {
        secondary
    };
    if pre.clamp {
        (clamp01(primary), clamp01(secondary))
    } else {
        (primary, secondary)
    }
}

/// `min(1, max(0, c))` per channel (GL's clamp of the lit color): a NaN stays NaN (the lanes'
/// `max` and `min` return their right operand where a comparison with NaN is false), `-0`
/// stays `-0`.
#[inline(always)]
pub(crate) fn clamp01<T: Lane>(v: Vec3x<T>) -> Vec3x<T> {
    // A function, not a closure (see `finish`).
    #[inline(always)]
    fn c<T: Lane>(x: T) -> T {
        T::splat(1.0).min(T::splat(0.0).max(x))
    }
    if T::LANES == 1 {
        // The scalar reference (a Cortex-M4F's only lanes): one copy of the clamp, called,
        // not one inlined per use (code size; the same operations, so the same bits).
        let c = clamp3(Vec3::new(v.x.lane(0), v.y.lane(0), v.z.lane(0)));
        Vec3x::new(T::splat(c.x), T::splat(c.y), T::splat(c.z))
    } else {
        Vec3x::new(c(v.x), c(v.y), c(v.z))
    }
}

/// [`clamp01`] of one `f32` point, out of line (the C ABI passes and returns the three
/// `f32`s in registers on hard-float targets).
#[inline(never)]
extern "C" fn clamp3(v: Vec3) -> Vec3 {
    let c = |x: f32| Lane::min(1.0f32, Lane::max(0.0f32, x));
    Vec3::new(c(v.x), c(v.y), c(v.z))
}

/// The color a sum sink writes: `primary + secondary`, and with GL's clamp (`finish` has
/// clamped each) the sum clamped again, as GL's color sum does.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn total<T: Lane>(clamp: bool, primary: Vec3x<T>, secondary: Vec3x<T>) -> Vec3x<T> {
    let sum = primary + secondary;
    if clamp { clamp01(sum) } else { sum }
}
