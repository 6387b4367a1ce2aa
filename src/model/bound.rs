//! [`error_bound`]: the error bounds the crate documents, at one point, for test harnesses:
//! the `S` of the accuracy section (the sum of the magnitudes of the terms), what the model
//! does with its cosines moved by `2⁻¹⁹`, the flush magnitude `C`, and the tolerances built from
//! them.
//!
//! Evaluated in `f64` from the same `f32` inputs, term by term as the crate docs state the
//! bound (the `phong-reference` crate evaluates the same statement as intervals, independently;
//! `tests/bound.rs` checks that the two agree).

use glam::{DVec3, Vec3};

use crate::types::{
    ColorMaterial, Light, Material, PointInputs, Scene, Source, Specular, SpotEdge, Viewer,
};

/// `2⁻¹⁹`: how far the reference's cosines and distances may be moved (relative), and its
/// bound's unit of `S`.
const SLACK: f64 = 1.0 / 524_288.0;
/// `2⁻¹⁶`: the SIMD lanes' bound against the reference, in units of `S`.
const LANES: f64 = 1.0 / 65_536.0;
/// `2⁻³²`: the SIMD kernels' flush of tiny weights, in units of `C`.
const FLUSH: f64 = 1.0 / 4_294_967_296.0;
/// `2⁻¹²⁰`: a squared distance at most this is "at the point".
const NEAR2: f64 = 7.523_163_845_262_64e-37;

/// The error bounds of the crate's accuracy section at one point, per channel (from
/// [`error_bound`]).
///
/// `magnitude` is the `S` of the docs and `flush` the `C`; `spread` is how far the model moves
/// from its exact value where every cosine (`N·L`, `N·H` or `R·V`, `-L·S`, `N·V`) and distance
/// moves as the docs allow (`2⁻¹⁹`, times the lengths involved): the ill-conditioning of the
/// point (a highlight's `x^n` near `x = 1`, a window's edge, a gate or a cone edge within
/// reach, where the answer may be either side's). The tolerances:
///
/// | method | bounds | value |
/// | --- | --- | --- |
/// | [`ErrorBound::reference`] | `|shade_point − exact|` (and [`crate::Shader`], `shade_lanes::<f32>`) | `spread + 2⁻¹⁹ · S` |
/// | [`ErrorBound::lanes`] | `|batch::shade − shade_point|` (every SIMD lane type and dispatch level) | `2⁻¹⁶ · S + 2⁻³² · C` |
/// | [`ErrorBound::batch`] | `|batch::shade − exact|` | `reference + lanes` |
///
/// With [`Scene::clamp_color`] the `S` terms count twice (the primary and secondary colors are
/// clamped apart, and each may be off by the bound). "Exact" is the model evaluated in real
/// arithmetic from the same `f32` inputs.
///
/// **For a harness checking a port** (a GPU shader read back, another implementation):
/// `|port − shade_point| <= reference()` holds the port to the accuracy the reference
/// documents for itself, with `shade_point` standing in for the exact model (it is within a
/// few ulps of `S` of it in practice, far inside its bound: `ACCURACY.md`). A port as careful
/// as the reference (IEEE operations, a correctly rounded `sqrt` and division) uses a few
/// percent of it (under 8% for `tests/bound.rs`'s port of a GLSL shader, over 4000 points); the
/// same port with an `rsqrt` of two Newton steps (about `5e-6` off) exceeds it at 263 of the
/// 4000 points, where `1e-4 · max(1, |c|)` passes all of them. (The rigorous bound between two
/// implementations that each meet the documented one is twice it.)
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorBound {
    /// `S`: the sum of the magnitudes of the terms added (emission, the ambient terms, every
    /// light's diffuse and specular terms), each at its largest over the moved cosines.
    pub magnitude: Vec3,
    /// How far the model moves from its exact value over the cosines and distances moved by
    /// `2⁻¹⁹`: `max(hi - v, v - lo)` for its range `[lo, hi]` there and its exact value `v`
    /// (where the point sits on a discontinuity, `v` is either side's).
    pub spread: Vec3,
    /// `C`: the sum over lights of `max(1, f_att)` times the light's colors with every cosine
    /// and `pow` at 1 (`|I_a,l ∘ M_a| + |I_d,l ∘ M_d| + |I_s,l ∘ M_s|`, with the albedo where the
    /// color material puts it), the larger of the front and back materials.
    pub flush: Vec3,
    /// `2` where the scene clamps the lit color (the parts are clamped apart), else `1`.
    parts: f32,
}

impl ErrorBound {
    /// `spread + 2⁻¹⁹ · S`: how far [`crate::shade_point`] (and [`crate::Shader`],
    /// `shade_lanes::<f32>`) may be from the exact model.
    #[must_use]
    pub fn reference(&self) -> Vec3 {
        up(self.spread.as_dvec3() + self.magnitude.as_dvec3() * SLACK * f64::from(self.parts))
    }

    /// `2⁻¹⁶ · S + 2⁻³² · C`: how far [`crate::batch::shade`] (any SIMD lane type, any
    /// dispatch level; [`crate::tiles`] where its tiles take one pass) may be from
    /// [`crate::shade_point`].
    #[must_use]
    pub fn lanes(&self) -> Vec3 {
        let s = self.magnitude.as_dvec3() * LANES + self.flush.as_dvec3() * FLUSH;
        up(s * f64::from(self.parts))
    }

    /// [`ErrorBound::reference`] + [`ErrorBound::lanes`]: how far [`crate::batch::shade`] may be
    /// from the exact model.
    #[must_use]
    pub fn batch(&self) -> Vec3 {
        up(self.reference().as_dvec3() + self.lanes().as_dvec3())
    }
}

/// `v` rounded up to `f32` (a bound must not shrink in the conversion).
fn up(v: DVec3) -> Vec3 {
    (v * (1.0 + 1.0 / 1_048_576.0)).as_vec3()
}

/// The error bounds the crate documents ([`ErrorBound`]) for shading this point with this
/// scene and material, as [`crate::shade_point_with`] takes them (albedo where
/// [`Scene::color_material`] puts it, [`PointInputs`]' occlusion, specular intensity and
/// exponent, visibility), for a test harness:
///
/// ```
/// use phong::glam::Vec3;
/// use phong::{Attenuation, Light, Material, PointInputs, Scene, Viewer};
///
/// let lights = [Light::point(Vec3::new(1.0, 2.0, 3.0), Vec3::ONE, Attenuation::new(1.0, 0.1, 0.01)?)];
/// let scene = Scene::new(&lights, Viewer::Local(Vec3::new(0.0, 0.0, 4.0)));
/// let m = Material::from_coefficients(Vec3::new(0.8, 0.5, 0.2), 0.1, 0.7, 0.4, 48.0);
/// let (p, n, albedo) = (Vec3::ZERO, Vec3::Z, Vec3::ONE);
/// let want = phong::shade_point(&scene, &m, p, n, albedo);
/// let b = phong::error_bound(&scene, &m, p, n, albedo, &PointInputs::NONE);
/// // A shader under test (here the reference itself), held to the reference's accuracy.
/// let got = want;
/// assert!((got - want).abs().cmple(b.reference()).all());
/// // S, the sum of the terms' magnitudes, is about the color itself for non-negative colors
/// // (each term at its largest over the moved cosines: here the highlight's `x^48` a little more).
/// assert!(b.magnitude.cmpge(want).all());
/// assert!((b.magnitude - want).abs().max_element() <= 1e-3 * want.max_element());
/// # Ok::<(), phong::Error>(())
/// ```
///
/// Never panics; for non-finite or invalid inputs the bounds are meaningless (NaN or
/// infinite). The `f64` arithmetic costs about as much as a few `shade_point` calls.
#[must_use]
pub fn error_bound(
    scene: &Scene,
    material: &Material,
    position: Vec3,
    normal: Vec3,
    albedo: Vec3,
    inputs: &PointInputs,
) -> ErrorBound {
    let (p, n0) = (position.as_dvec3(), normal.as_dvec3());
    let v_raw = match scene.viewer {
        Viewer::Local(e) => e.as_dvec3() - p,
        Viewer::Infinite(v) => v.as_dvec3(),
    };
    let v = if matches!(scene.viewer, Viewer::Local(_)) && v_raw.length_squared() <= NEAR2 {
        DVec3::ZERO
    } else {
        v_raw.normalize_or_zero()
    };
    let facing = n0.dot(v);
    let near_edge = facing.abs() <= SLACK * n0.length().max(1.0);
    let sides: &[bool] = if !scene.two_sided {
        &[false]
    } else if near_edge {
        &[false, true]
    } else if facing < 0.0 {
        &[true]
    } else {
        &[false]
    };
    let at = At {
        p,
        v,
        albedo: albedo.as_dvec3(),
        inputs,
    };
    // The range over the moved cosines, and the exact value (a range only on a
    // discontinuity, and on the facing test's: both sides within reach).
    let mut moved: Option<[R; 3]> = None;
    let mut exact: Option<[R; 3]> = None;
    let mut magnitude = [0.0f64; 3];
    let union = |o: Option<[R; 3]>, t: [R; 3]| match o {
        None => t,
        Some(o) => [o[0].union(t[0]), o[1].union(t[1]), o[2].union(t[2])],
    };
    for &back in sides {
        let n = if back { -n0 } else { n0 };
        let m = match (back, &scene.back) {
            (true, Some(b)) => b,
            _ => material,
        };
        let (t, mag) = side(scene, m, n, &at, SLACK);
        moved = Some(union(moved, t));
        exact = Some(union(exact, side(scene, m, n, &at, 0.0).0));
        for (a, b) in magnitude.iter_mut().zip(mag) {
            *a = a.max(b);
        }
    }
    let (moved, exact) = (
        moved.unwrap_or([R::at(0.0); 3]),
        exact.unwrap_or([R::at(0.0); 3]),
    );
    let dev = |c: usize| (moved[c].hi - exact[c].lo).max(exact[c].hi - moved[c].lo);
    let spread = DVec3::new(dev(0), dev(1), dev(2));
    ErrorBound {
        magnitude: up(DVec3::from_array(magnitude)),
        spread: up(spread),
        flush: up(flush(scene, material, albedo.as_dvec3(), inputs)),
        parts: if scene.clamp_color { 2.0 } else { 1.0 },
    }
}

/// A closed interval.
#[derive(Clone, Copy, Debug)]
struct R {
    lo: f64,
    hi: f64,
}

impl R {
    fn at(x: f64) -> R {
        R { lo: x, hi: x }
    }
    fn new(a: f64, b: f64) -> R {
        R {
            lo: a.min(b),
            hi: a.max(b),
        }
    }
    fn add(self, o: R) -> R {
        R {
            lo: self.lo + o.lo,
            hi: self.hi + o.hi,
        }
    }
    fn mul(self, o: R) -> R {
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
    fn scale(self, c: f64) -> R {
        R::new(self.lo * c, self.hi * c)
    }
    fn union(self, o: R) -> R {
        R {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }
    fn mag(self) -> f64 {
        self.lo.abs().max(self.hi.abs())
    }
}

/// `max(x, 0)^e`.
fn pow0(x: f64, e: f64) -> f64 {
    libm::pow(x.max(0.0), e)
}

/// `max(c, 0)^e` over `[c - s, c + s]` (monotone in `c`).
fn pow_range(c: f64, s: f64, e: f64) -> R {
    R::new(pow0(c - s, e), pow0(c + s, e))
}

/// An exponent as the crate reads it: below `2⁻¹²⁶` it is 0.
fn exponent(n: f32) -> f64 {
    if n.abs() < f32::MIN_POSITIVE {
        0.0
    } else {
        f64::from(n)
    }
}

/// The point, past its normal (which depends on the side).
struct At<'a> {
    p: DVec3,
    v: DVec3,
    albedo: DVec3,
    inputs: &'a PointInputs<'a>,
}

/// The factors the albedo puts on the emissive, ambient, diffuse and specular colors.
fn albedo_on(mode: ColorMaterial, c: DVec3) -> [DVec3; 4] {
    let one = DVec3::ONE;
    match mode {
        ColorMaterial::Emission => [c, one, one, one],
        ColorMaterial::Ambient => [one, c, one, one],
        ColorMaterial::Diffuse => [one, one, c, one],
        ColorMaterial::Specular => [one, one, one, c],
        ColorMaterial::AmbientAndDiffuse => [one, c, c, one],
    }
}

/// The shininess at the point and the specular factor (normalization, intensity).
fn specular_factor(scene: &Scene, m: &Material, inputs: &PointInputs) -> (f64, f64) {
    let shin = exponent(inputs.specular_power.unwrap_or(m.shininess));
    let norm = match scene.specular {
        Specular::NormalizedBlinnPhong => (shin + 8.0) / (8.0 * core::f64::consts::PI),
        Specular::BlinnPhong | Specular::Phong => 1.0,
    };
    (shin, norm * inputs.specular_amount.map_or(1.0, f64::from))
}

/// The attenuation factor at distance `d`, from the light's public parameters.
fn attenuation(light: &Light, d: f64) -> f64 {
    let a = light.attenuation;
    if let Some([c1, c2, c3]) = a.coefficients() {
        let f = 1.0 / (f64::from(c1) + f64::from(c2) * d + f64::from(c3) * d * d);
        if a.is_clamped() { f.min(1.0) } else { f }
    } else if let Some(r) = a.radius() {
        let u = d / f64::from(r);
        let w = (1.0 - u * u * u * u).clamp(0.0, 1.0);
        w * w / (d * d + 1.0)
    } else {
        1.0
    }
}

/// One side's total (per channel, over the cosines moved by `s`) and magnitude `S`.
fn side(scene: &Scene, m: &Material, n: DVec3, at: &At, s: f64) -> ([R; 3], [f64; 3]) {
    let (shin, spec_factor) = specular_factor(scene, m, at.inputs);
    let [ce, ca, cd, cs] = albedo_on(scene.color_material, at.albedo);
    let ao = at.inputs.occlusion.map_or(1.0, f64::from);
    let me = m.emissive.as_dvec3() * ce;
    let ma = m.ambient.as_dvec3() * ca * ao;
    let md = m.diffuse.as_dvec3() * cd;
    let ms = m.specular.as_dvec3() * spec_factor * cs;
    let ga = scene.ambient.as_dvec3() * ma;
    let fixed = me + ga;
    let mut total = [R::at(fixed.x), R::at(fixed.y), R::at(fixed.z)];
    let mut mag = (me.abs() + ga.abs()).to_array();
    let nlen = n.length().max(1.0);
    for (i, light) in scene.lights.iter().enumerate() {
        let (l, att) = match light.source {
            Source::Point(q) => {
                let dv = q.as_dvec3() - at.p;
                let dist = dv.length();
                let l = if dist * dist > NEAR2 {
                    dv / dist
                } else {
                    DVec3::ZERO
                };
                let att = R::new(
                    attenuation(light, dist * (1.0 - s)),
                    attenuation(light, dist * (1.0 + s)),
                );
                (l, att)
            }
            Source::Directional(dir) => (dir.as_dvec3().normalize_or_zero(), R::at(1.0)),
        };
        let spot = match light.spot {
            None => R::at(1.0),
            Some(sp) => {
                let c = -l.dot(sp.direction.as_dvec3().normalize_or_zero());
                let cut = f64::from(sp.cos_cutoff);
                let e = exponent(sp.exponent);
                match light.spot_edge {
                    SpotEdge::Hard if (c - cut).abs() <= s => pow_range(c, s, e).union(R::at(0.0)),
                    SpotEdge::Hard if c >= cut => pow_range(c, s, e),
                    SpotEdge::Hard => R::at(0.0),
                    SpotEdge::Smooth { cos_inner } => {
                        let inner = f64::from(cos_inner);
                        let f = |x: f64| {
                            let t = ((x - cut) / (inner - cut)).clamp(0.0, 1.0);
                            pow0(x, e) * t * t * (3.0 - 2.0 * t)
                        };
                        R::new(f(c - s), f(c + s))
                    }
                }
            }
        };
        let w = spot.mul(att);
        let vis = at
            .inputs
            .visibility
            .and_then(|v| v.get(i))
            .map_or(1.0, |&v| f64::from(v));
        let ndl = n.dot(l);
        let sg = s * nlen;
        let diffuse_cos = R::new((ndl - sg).max(0.0), (ndl + sg).max(0.0));
        let x = match scene.specular {
            Specular::Phong => {
                let x = (2.0 * n * n.dot(l) - l).dot(at.v);
                let sx = s * 3.0 * nlen * nlen;
                R::new(x - sx, x + sx)
            }
            Specular::BlinnPhong | Specular::NormalizedBlinnPhong => {
                let hs = l + at.v;
                let len = hs.length();
                if len == 0.0 && s == 0.0 {
                    // `L + V = 0`: no half-vector, no highlight (the crate's definition).
                    R::at(0.0)
                } else if len <= 16.0 * s {
                    // `L + V` about 0: the highlight's direction is anyone's.
                    R::new(0.0, nlen)
                } else {
                    let x = n.dot(hs / len);
                    let sx = s * nlen * (1.0 + 4.0 / len);
                    R::new(x - sx, x + sx)
                }
            }
        };
        let mut spec = R::new(pow0(x.lo, shin), pow0(x.hi, shin));
        if ndl.abs() <= sg {
            // The gate `N·L > 0` within reach: the highlight is there or not.
            spec = spec.union(R::at(0.0));
        } else if ndl <= 0.0 {
            spec = R::at(0.0);
        }
        let (la, ld, ls) = (
            (light.ambient.as_dvec3() * ma).to_array(),
            (light.diffuse.as_dvec3() * md).to_array(),
            (light.specular.as_dvec3() * ms).to_array(),
        );
        let dif = w.mul(diffuse_cos).scale(vis);
        let spc = w.mul(spec).scale(vis);
        for (((t, m), (a, d)), s) in total
            .iter_mut()
            .zip(mag.iter_mut())
            .zip(la.iter().zip(&ld))
            .zip(&ls)
        {
            for term in [w.scale(*a), dif.scale(*d), spc.scale(*s)] {
                *t = t.add(term);
                *m += term.mag();
            }
        }
    }
    (total, mag)
}

/// `C` of the flush bound (see [`ErrorBound::flush`]).
fn flush(scene: &Scene, material: &Material, albedo: DVec3, inputs: &PointInputs) -> DVec3 {
    let [_, ca, cd, cs] = albedo_on(scene.color_material, albedo.abs());
    let ao = inputs.occlusion.map_or(1.0, f64::from);
    let mut out = DVec3::ZERO;
    for m in [Some(material), scene.back.as_ref()].into_iter().flatten() {
        let (_, spec_factor) = specular_factor(scene, m, inputs);
        let mut sum = DVec3::ZERO;
        for l in scene.lights {
            let att = match (l.source, l.attenuation.is_clamped()) {
                (Source::Point(_), false) => l
                    .attenuation
                    .coefficients()
                    .map_or(1.0, |k| 1.0 / f64::from(k[0])),
                _ => 1.0,
            };
            let colors = l.ambient.as_dvec3().abs() * m.ambient.as_dvec3().abs() * ca * ao
                + l.diffuse.as_dvec3().abs() * m.diffuse.as_dvec3().abs() * cd
                + l.specular.as_dvec3().abs()
                    * m.specular.as_dvec3().abs()
                    * spec_factor.abs()
                    * cs;
            sum += colors * att.max(1.0);
        }
        out = out.max(sum);
    }
    out
}
