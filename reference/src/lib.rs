//! The `f64` reference model of `phong`, the one its tests (`tests/common`), its accuracy
//! report (`examples/accuracy/`) and its fuzz checks (`fuzz/checks/`) compare against, as
//! `libm-test` is `libm`'s: the shading equation transcribed plainly from its sources,
//! independent of the crate's code, evaluated in `f64` from the same `f32` inputs.
//!
//! The equation is OpenGL 2.1's (§2.14.1, eq. 2.1), of which the lecture's page-19 aggregate is
//! the special case with white specular and one light color:
//!
//! ```text
//! c = e_cm + a_cm * a_cs
//!   + Σ_i att_i spot_i [ a_cm * a_cli + (n ⊙ VP_pli) d_cm * d_cli + f_i (n ⊙ ĥ_i)^s_rm s_cm * s_cli ]
//! ```
//!
//! with `u ⊙ v = max(u·v, 0)`, `f_i = 1` where `n ⊙ VP_pli ≠ 0`, `ĥ_i = normalize(VP_pli + VP_e)`
//! (or `+ (0,0,1)`-like fixed `V` for an infinite viewer); spot and attenuation as the spec;
//! plus the crate's documented extensions (per-point albedo on the material colors that
//! `glColorMaterial`'s mode names, `a_cm` and `d_cm` by default, multiplying rather than
//! replacing them; ambient occlusion on every ambient term; visibility on the diffuse and
//! specular terms; GL's clamp of the primary and secondary colors and of their sum; Phong's
//! `R·V`, the energy normalization, the windowed falloff, the smooth spot edge, two-sided
//! lighting by `N·V`).
//!
//! Because a few places of the model are discontinuous (the gate `N·L > 0`, the spot cone edge,
//! the two-sided facing test, `H` where `L + V = 0`) or ill-conditioned (`x^n` near `x = 0` for
//! small `n`), the reference returns an **interval** per channel: the range of the model over
//! cosines perturbed by at most `slack` (the rounding an `f32` evaluation of them incurs), with
//! both sides of every discontinuity that close. A correct `f32` result lies in the interval
//! widened by a few ulps of the magnitude `S` (the sum of the magnitudes of the terms).

//!
//! [`tolerance`] names every bound the checks enforce, next to the documented statement it
//! enforces. [`fixtures`] holds what the tests, benches, examples and fuzz checks share besides
//! the model: inputs (the reference workload, the G-buffer scene, a deterministic generator),
//! built with the crate's own types, and small helpers; the model itself uses none of it.

#![allow(clippy::needless_range_loop, clippy::should_implement_trait)]

use phong::glam::{DVec3, Vec3};
use phong::{ColorMaterial, Light, Material, Scene, Source, Specular, SpotEdge, Viewer};

pub mod codecs;
pub mod fixtures;

/// The range table `Attenuation::for_range` documents and reproduces exactly, `[range, c2, c3]`
/// per row (`c1 = 1`): the published table (Ogre3D wiki, "Point Light Attenuation", reproduced by
/// learnopengl.com), copied here independently of the crate's own copy, so that a mistyped entry
/// in either shows.
pub const RANGE_TABLE: [[f32; 3]; 12] = [
    [7.0, 0.7, 1.8],
    [13.0, 0.35, 0.44],
    [20.0, 0.22, 0.20],
    [32.0, 0.14, 0.07],
    [50.0, 0.09, 0.032],
    [65.0, 0.07, 0.017],
    [100.0, 0.045, 0.0075],
    [160.0, 0.027, 0.0028],
    [200.0, 0.022, 0.0019],
    [325.0, 0.014, 0.0007],
    [600.0, 0.007, 0.0002],
    [3250.0, 0.0014, 0.000007],
];

/// `2⁻¹²⁰`: a squared distance at most this is "at the point" (`phong`'s conventions).
const NEAR2: f64 = 7.523_163_845_262_64e-37;

/// `f32`'s unit roundoff, `2⁻²⁴`.
pub const U: f64 = 1.0 / 16_777_216.0;

/// The tolerances of the checks, each named once, next to the documented bound it enforces.
/// Units: `U = 2⁻²⁴` of `S`, the sum of the magnitudes of the terms (see [`Reference`]).
pub mod tolerance {
    /// `shade_point`'s documented bound: every cosine moved by at most `2⁻¹⁹` (the slack of
    /// [`super::reference`], in units of `U`), and then the result within `2⁻¹⁹ · S` of the
    /// model's interval: 32 units of `U · S`.
    pub const SCALAR: f64 = 32.0;
    /// The SIMD lanes' documented bound against `shade_point`: `|batch - shade_point| <=
    /// 2⁻¹⁶ · S` (a fraction of `S`, not in units of `U`).
    pub const LANES: f64 = 1.0 / 65_536.0;
    /// [`LANES`] in units of `U · S` (256), to add to [`SCALAR`] where a SIMD result is
    /// checked against the model directly (no scalar path takes visibility).
    pub const LANES_IN_U: f64 = LANES / super::U;
    /// The SIMD kernels' subnormal flush: a light's weight below `2⁻³²` is 0, which adds at most
    /// `2⁻³² · C` to [`LANES`]'s bound, `C` from [`super::flush_magnitude`].
    pub const FLUSH: f64 = 1.0 / 4_294_967_296.0;
}

/// Whether `L` is phong's scalar reference lane type, `f32`: the lanes that are bit-identical
/// to `shade_point` (`phong::lanes::Single`, also one lane, computes as the SIMD lanes do and
/// is held to their bound).
pub fn is_reference_lanes<L: 'static>() -> bool {
    core::any::TypeId::of::<L>() == core::any::TypeId::of::<f32>()
}

/// `C` of the SIMD lanes' flush bound (`phong`'s crate docs, accuracy section), per channel, from
/// above: the sum over lights of the largest attenuation factor (`1` for the clamped kinds,
/// windowed and none; `1/c1` unclamped; never below 1) times the light's terms with every
/// cosine, spot factor and `pow` at 1 (`|I_a,l ∘ M_a ∘ C_d| + |I_d,l ∘ M_d ∘ C_d| + |I_s,l ∘ M_s|`,
/// the larger of the front and back materials, the specular normalization included; the
/// albedo on the colors the scene's color material mode names, the occlusion on the ambient
/// ones).
pub fn flush_magnitude(scene: &Scene, material: &Material, albedo: Vec3) -> [f64; 3] {
    flush_magnitude_per_point(scene, material, albedo, PerPoint::default())
}

/// [`flush_magnitude`] with per-point specular data (the amount scales the specular colors,
/// the power replaces the shininess in the normalization).
pub fn flush_magnitude_per_point(
    scene: &Scene,
    material: &Material,
    albedo: Vec3,
    per_point: PerPoint,
) -> [f64; 3] {
    let materials = [Some(*material), scene.back].into_iter().flatten();
    let mut out = [0.0f64; 3];
    for m in materials {
        let shin = per_point.power.map_or(m.shininess, |p| p);
        let norm = match scene.specular {
            Specular::NormalizedBlinnPhong => {
                (exponent_of(shin) + 8.0) / (8.0 * std::f64::consts::PI)
            }
            _ => 1.0,
        } * per_point.amount.map_or(1.0, f64::from);
        for c in 0..3 {
            let f = |v: Vec3| f64::from(v[c]).abs();
            let [_, ca, cd, cs] = albedo_on(scene.color_material, f64::from(albedo[c]));
            let ao = per_point.occlusion.map_or(1.0, f64::from);
            let (ca, cd, cs) = (ca.abs() * ao, cd.abs(), cs.abs());
            let mut sum = 0.0;
            for l in scene.lights {
                let att = match (l.source, l.attenuation.is_clamped()) {
                    (Source::Point(_), false) => l
                        .attenuation
                        .coefficients()
                        .map_or(1.0, |k| 1.0 / f64::from(k[0])),
                    _ => 1.0,
                };
                sum += att.max(1.0)
                    * (f(l.ambient) * f(m.ambient) * ca
                        + f(l.diffuse) * f(m.diffuse) * cd
                        + f(l.specular) * f(m.specular) * norm * cs);
            }
            out[c] = out[c].max(sum);
        }
    }
    out
}

/// The factors the albedo channel `c` puts on the emissive, ambient, diffuse and specular
/// material colors under the color material mode `mode` (`glColorMaterial`; 1 where it puts
/// none).
pub fn albedo_on(mode: ColorMaterial, c: f64) -> [f64; 4] {
    match mode {
        ColorMaterial::Emission => [c, 1.0, 1.0, 1.0],
        ColorMaterial::Ambient => [1.0, c, 1.0, 1.0],
        ColorMaterial::Diffuse => [1.0, 1.0, c, 1.0],
        ColorMaterial::Specular => [1.0, 1.0, 1.0, c],
        ColorMaterial::AmbientAndDiffuse => [1.0, c, c, 1.0],
    }
}

/// A closed interval `[lo, hi]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct R {
    /// The lower end.
    pub lo: f64,
    /// The upper end.
    pub hi: f64,
}

impl R {
    /// `[x, x]`.
    pub fn at(x: f64) -> R {
        R { lo: x, hi: x }
    }
    /// The interval between `a` and `b`, in either order.
    pub fn new(a: f64, b: f64) -> R {
        R {
            lo: a.min(b),
            hi: a.max(b),
        }
    }
    /// The sum of every pair of points.
    pub fn add(self, o: R) -> R {
        R {
            lo: self.lo + o.lo,
            hi: self.hi + o.hi,
        }
    }
    /// The range of the products of every pair of points.
    pub fn mul(self, o: R) -> R {
        let p = [
            self.lo * o.lo,
            self.lo * o.hi,
            self.hi * o.lo,
            self.hi * o.hi,
        ];
        R {
            lo: p.iter().copied().fold(f64::INFINITY, f64::min),
            hi: p.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        }
    }
    /// Times `c`.
    pub fn scale(self, c: f64) -> R {
        R::new(self.lo * c, self.hi * c)
    }
    /// The smallest interval holding both.
    pub fn union(self, o: R) -> R {
        R {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }
    /// The interval clamped to `[0, 1]` (GL's clamp of the lit color: monotone, so the ends').
    pub fn clamp01(self) -> R {
        R {
            lo: self.lo.clamp(0.0, 1.0),
            hi: self.hi.clamp(0.0, 1.0),
        }
    }
    /// The largest magnitude in the interval.
    pub fn mag(self) -> f64 {
        self.lo.abs().max(self.hi.abs())
    }
    /// How far `g` lies outside the interval (`0` inside).
    pub fn outside(self, g: f64) -> f64 {
        (self.lo - g).max(g - self.hi).max(0.0)
    }
}

/// An interval per channel.
pub type R3 = [R; 3];

fn r3(v: DVec3) -> R3 {
    [R::at(v.x), R::at(v.y), R::at(v.z)]
}
fn add3(a: R3, b: R3) -> R3 {
    [a[0].add(b[0]), a[1].add(b[1]), a[2].add(b[2])]
}
fn mul3(c: DVec3, w: R) -> R3 {
    [w.scale(c.x), w.scale(c.y), w.scale(c.z)]
}
fn union3(a: R3, b: R3) -> R3 {
    [a[0].union(b[0]), a[1].union(b[1]), a[2].union(b[2])]
}

/// `v` in `f64`.
pub fn d(v: Vec3) -> DVec3 {
    v.as_dvec3()
}

/// The reference result for one point.
#[derive(Clone, Copy, Debug)]
pub struct Reference {
    /// Everything but the specular terms.
    pub primary: R3,
    /// The specular terms.
    pub secondary: R3,
    /// Per channel: the sum of the magnitudes of every term added.
    pub magnitude: [f64; 3],
    /// The largest exponent in play (shininess, spot exponents).
    pub exponent: f64,
    /// GL's clamp of the lit color ([`Scene::clamp_color`]): `primary` and `secondary` are
    /// clamped, and [`Reference::total`] clamps their sum too.
    pub clamp: bool,
    /// None of the model's ill-conditioned places is near: every light has `|N·L| > 1e-3` and
    /// (Blinn-Phong) `|L + V| > 1e-2`; shininess `>= 1`; a hard spot edge is more than `1e-3`
    /// away in cosine; a spot exponent is 0, `>= 1` or its cosine `> 1e-3`; under two-sided
    /// lighting `|N·V| > 1e-3`. (For the accuracy report's well-conditioned subset.)
    pub well_conditioned: bool,
}

impl Reference {
    /// `primary + secondary`, clamped to `[0, 1]` where the scene clamps the lit color.
    pub fn total(&self) -> R3 {
        let t = add3(self.primary, self.secondary);
        if self.clamp { t.map(R::clamp01) } else { t }
    }
}

/// An exponent as the crate defines it (`phong::Exponent::new`): below `2⁻¹²⁶` it counts as
/// `0`, so `x^n = 1` (also at `x = 0`).
fn exponent_of(n: f32) -> f64 {
    if n.abs() < f32::MIN_POSITIVE {
        0.0
    } else {
        f64::from(n)
    }
}

/// `max(c, 0)^e` over `c` in `[c - s, c + s]` (monotone in `c`).
fn pow_range(c: f64, s: f64, e: f64) -> R {
    let f = |x: f64| x.max(0.0).powf(e);
    R::new(f(c - s), f(c + s))
}

/// `smoothstep(e0, e1, x)`.
fn smoothstep(e0: f64, e1: f64, x: f64) -> f64 {
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// The attenuation factor, from the parameters the light was built with.
fn attenuation(light: &Light, dist: f64) -> f64 {
    let a = light.attenuation;
    if let Some([c1, c2, c3]) = a.coefficients() {
        let f = 1.0 / (f64::from(c1) + f64::from(c2) * dist + f64::from(c3) * dist * dist);
        if a.is_clamped() { f.min(1.0) } else { f }
    } else if let Some(r) = a.radius() {
        let u = dist / f64::from(r);
        let w = (1.0 - u.powi(4)).clamp(0.0, 1.0);
        w * w / (dist * dist + 1.0)
    } else {
        1.0
    }
}

/// Per-point G-buffer data beyond position, normal and albedo: the specular intensity (it
/// scales the point's specular terms) and exponent (it replaces the material's shininess, on
/// both faces and in the energy normalization), and the ambient occlusion (it scales every
/// ambient term).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PerPoint {
    /// The specular amount (`None`: 1).
    pub amount: Option<f32>,
    /// The specular power (`None`: the material's shininess).
    pub power: Option<f32>,
    /// The ambient occlusion (`None`: 1).
    pub occlusion: Option<f32>,
}

/// The reference for one point, with cosines perturbed by up to `slack` (in units of `U`,
/// scaled by the lengths involved: `max(1, |N|)` for `N·L`, `N·V` and `-L·S`, times
/// `1 + 4/|L + V|` for `N·H`, `3 max(1, |N|)²` for Phong's `R·V`; distances relative). With
/// `slack = 0` it is the model's value at the point (an interval only where the point sits on
/// a discontinuity exactly).
pub fn reference(
    scene: &Scene,
    material: &Material,
    p: Vec3,
    n: Vec3,
    albedo: Vec3,
    visibility: Option<&[f32]>,
    slack: f64,
) -> Reference {
    let at = Point {
        p,
        n,
        albedo,
        visibility,
        per_point: PerPoint::default(),
    };
    reference_per_point(scene, material, at, slack)
}

/// One point's inputs besides the scene and the material, for [`reference_per_point`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Point<'a> {
    /// The position.
    pub p: Vec3,
    /// The normal.
    pub n: Vec3,
    /// The albedo (it scales the ambient and diffuse colors of the material).
    pub albedo: Vec3,
    /// Each light's visibility (it scales its diffuse and specular terms), if any.
    pub visibility: Option<&'a [f32]>,
    /// The per-point specular intensity and exponent.
    pub per_point: PerPoint,
}

/// [`reference()`] with per-point specular intensity and exponent (the point's inputs as a
/// [`Point`]).
pub fn reference_per_point(
    scene: &Scene,
    material: &Material,
    at: Point<'_>,
    slack: f64,
) -> Reference {
    let Point {
        p,
        n,
        albedo,
        visibility,
        per_point,
    } = at;
    let (p, n0) = (d(p), d(n));
    let s = slack * U;
    let v_raw = match scene.viewer {
        Viewer::Local(e) => d(e) - p,
        Viewer::Infinite(v) => d(v),
    };
    // The crate's rule: an eye closer than 2⁻⁶⁰ (a squared distance of at most 2⁻¹²⁰) is at
    // the point, V = 0 (an infinite viewer's direction is never that short after validation).
    let v = if matches!(scene.viewer, Viewer::Local(_)) && v_raw.length_squared() <= NEAR2 {
        DVec3::ZERO
    } else {
        v_raw.normalize_or_zero()
    };
    let facing = n0.dot(v);
    let sides: &[bool] = if !scene.two_sided {
        &[false]
    } else if facing.abs() <= s * n0.length().max(1.0) {
        &[false, true]
    } else if facing < 0.0 {
        &[true]
    } else {
        &[false]
    };
    let mut out: Option<Reference> = None;
    for &back in sides {
        let mut r = one_side(
            scene,
            material,
            p,
            n0,
            v,
            d(albedo),
            visibility,
            per_point,
            s,
            back,
        );
        r.well_conditioned &= !scene.two_sided || facing.abs() > 1e-3;
        out = Some(match out {
            None => r,
            Some(o) => Reference {
                primary: union3(o.primary, r.primary),
                secondary: union3(o.secondary, r.secondary),
                magnitude: [
                    o.magnitude[0].max(r.magnitude[0]),
                    o.magnitude[1].max(r.magnitude[1]),
                    o.magnitude[2].max(r.magnitude[2]),
                ],
                exponent: o.exponent.max(r.exponent),
                clamp: o.clamp,
                well_conditioned: false,
            },
        });
    }
    let mut r = out.expect("at least one side");
    if r.clamp {
        r.primary = r.primary.map(R::clamp01);
        r.secondary = r.secondary.map(R::clamp01);
    }
    r
}

#[allow(clippy::too_many_arguments)]
fn one_side(
    scene: &Scene,
    front: &Material,
    p: DVec3,
    n0: DVec3,
    v: DVec3,
    albedo: DVec3,
    visibility: Option<&[f32]>,
    per_point: PerPoint,
    s: f64,
    back: bool,
) -> Reference {
    let n = if back { -n0 } else { n0 };
    let m = if back {
        scene.back.unwrap_or(*front)
    } else {
        *front
    };
    let shin = exponent_of(per_point.power.unwrap_or(m.shininess));
    let norm = match scene.specular {
        Specular::NormalizedBlinnPhong => (shin + 8.0) / (8.0 * std::f64::consts::PI),
        _ => 1.0,
    } * per_point.amount.map_or(1.0, f64::from);
    // The albedo where the color material mode puts it, channel by channel; the occlusion on
    // every ambient term.
    let on = |k: usize| {
        let f = |c: f64| albedo_on(scene.color_material, c)[k];
        DVec3::new(f(albedo.x), f(albedo.y), f(albedo.z))
    };
    let ao = per_point.occlusion.map_or(1.0, f64::from);
    let (me, ma, md, ms) = (
        d(m.emissive) * on(0),
        d(m.ambient) * on(1) * ao,
        d(m.diffuse) * on(2),
        d(m.specular) * norm * on(3),
    );
    let ga = d(scene.ambient) * ma;
    let mut primary = add3(r3(me), r3(ga));
    let mut secondary = r3(DVec3::ZERO);
    let mut mag = me.abs() + ga.abs();
    let nlen = n.length().max(1.0);
    let mut exponent = shin;
    let mut well = shin >= 1.0;

    for (i, light) in scene.lights.iter().enumerate() {
        let (l, att) = match light.source {
            Source::Point(q) => {
                let dv = d(q) - p;
                let dist = dv.length();
                // A light closer than 2⁻⁶⁰ is at the point: L = 0 (the crate's rule).
                let near = dist * dist <= NEAR2;
                let l = if near { DVec3::ZERO } else { dv / dist };
                // The factor falls with distance: its range over the distance moved by `s`
                // (relative). Steep near a window's radius, where that matters. At the point
                // the crate's `f32` distance comes from a squared length that may have
                // underflowed (to 0, or to a subnormal): any distance in `[0, dist]`.
                let att = R::new(
                    attenuation(light, if near { 0.0 } else { dist * (1.0 - s) }),
                    attenuation(light, dist * (1.0 + s)),
                );
                (l, att)
            }
            Source::Directional(dir) => (d(dir).normalize_or_zero(), R::at(1.0)),
        };
        let spot = match light.spot {
            None => R::at(1.0),
            Some(sp) => {
                let c = -l.dot(d(sp.direction).normalize_or_zero());
                let cut = f64::from(sp.cos_cutoff);
                let e = exponent_of(sp.exponent);
                exponent = exponent.max(e);
                well &= e == 0.0 || e >= 1.0 || c > 1e-3;
                match light.spot_edge {
                    SpotEdge::Hard => {
                        well &= (c - cut).abs() > 1e-3;
                        if (c - cut).abs() <= s {
                            pow_range(c, s, e).union(R::at(0.0))
                        } else if c >= cut {
                            pow_range(c, s, e)
                        } else {
                            R::at(0.0)
                        }
                    }
                    SpotEdge::Smooth { cos_inner } => {
                        let inner = f64::from(cos_inner);
                        let f = |x: f64| x.max(0.0).powf(e) * smoothstep(cut, inner, x);
                        R::new(f(c - s), f(c + s))
                    }
                }
            }
        };
        let w = spot.mul(att);
        let vis = visibility.map_or(1.0, |v| f64::from(v[i]));

        let ndl = n.dot(l);
        let sg = s * nlen;
        well &= ndl.abs() > 1e-3;
        let gate_ambiguous = ndl.abs() <= sg;
        let diffuse_cos = R::new((ndl - sg).max(0.0), (ndl + sg).max(0.0));

        let amb = mul3(d(light.ambient) * ma, w);
        let dif = mul3(d(light.diffuse) * md, w.mul(diffuse_cos).scale(vis));

        let x = match scene.specular {
            Specular::Phong => {
                let r = 2.0 * n * n.dot(l) - l;
                let x = r.dot(v);
                R::new(x - s * 3.0 * nlen * nlen, x + s * 3.0 * nlen * nlen)
            }
            _ => {
                let hs = l + v;
                let len = hs.length();
                well &= len > 1e-2;
                if len == 0.0 && s == 0.0 {
                    // `L + V = 0`: no half-vector, no highlight (the crate's definition).
                    R::at(0.0)
                } else if len <= 16.0 * s {
                    R::new(0.0, nlen)
                } else {
                    let x = n.dot(hs / len);
                    let sx = s * nlen * (1.0 + 4.0 / len);
                    R::new(x - sx, x + sx)
                }
            }
        };
        let f = |x: f64| x.max(0.0).powf(shin);
        let mut spec = R::new(f(x.lo), f(x.hi));
        if gate_ambiguous {
            spec = spec.union(R::at(0.0));
        } else if ndl <= 0.0 {
            spec = R::at(0.0);
        }
        let spc = mul3(d(light.specular) * ms, w.mul(spec).scale(vis));

        primary = add3(primary, add3(amb, dif));
        secondary = add3(secondary, spc);
        for c in 0..3 {
            mag[c] += amb[c].mag() + dif[c].mag() + spc[c].mag();
        }
    }
    Reference {
        primary,
        secondary,
        magnitude: mag.to_array(),
        exponent,
        clamp: scene.clamp_color,
        well_conditioned: well,
    }
}

/// How far `got` lies outside `[lo, hi]`, in units of `U · max(magnitude, 1)`; `0` inside.
pub fn excess(got: f32, r: R, magnitude: f64) -> f64 {
    let g = f64::from(got);
    if g.is_nan() {
        return f64::INFINITY;
    }
    let out = if g < r.lo {
        r.lo - g
    } else if g > r.hi {
        g - r.hi
    } else {
        0.0
    };
    out / (U * magnitude.max(1e-30))
}
