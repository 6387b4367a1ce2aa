//! The preparation: a scene, a material and each light turned once into the plain scalar plans
//! ([`Prepared`], [`LightPlan`]) that every path shares, with the light's kernel key
//! ([`super::key`]) that says which of the model's terms it needs. [`super::terms`] has the
//! terms.

use core::f32::consts::PI;

use glam::Vec3;

use super::bits::{has, key};
use super::cone::{Cone, cone_factor};
use crate::lanes::Exponent;
use crate::types::attenuation::{Kind, WINDOW_PAD};
use crate::types::geometry::{half_vector, normalize_robust};
use crate::types::{ColorMaterial, Light, Material, Scene, Source, Specular, SpotEdge, Viewer};

/// A material ready to shade with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct MaterialPlan {
    pub(crate) emissive: Vec3,
    pub(crate) ambient: Vec3,
    pub(crate) diffuse: Vec3,
    /// `material.specular`, times the energy normalization if the model has one.
    pub(crate) specular: Vec3,
    /// `material.specular` as given (for a per-point exponent's own normalization).
    pub(crate) raw_specular: Vec3,
    pub(crate) exponent: Exponent,
}

impl MaterialPlan {
    // Inlined: a plan built apart was copied into `Prepared` with two `memcpy` calls (230 of
    // 1,850 instructions per `shade_point` on a Cortex-M4F).
    #[inline(always)]
    fn new(m: &Material, model: Specular) -> Self {
        let norm = match model {
            Specular::NormalizedBlinnPhong => (m.shininess + 8.0) / (8.0 * PI),
            Specular::BlinnPhong | Specular::Phong => 1.0,
        };
        MaterialPlan {
            emissive: m.emissive,
            ambient: m.ambient,
            diffuse: m.diffuse,
            specular: m.specular * norm,
            raw_specular: m.specular,
            exponent: Exponent::new(m.shininess),
        }
    }
}

/// The viewer, prepared.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Eye {
    /// The eye position.
    Local(Vec3),
    /// The unit direction toward the viewer.
    Infinite(Vec3),
}

/// A scene and material ready to shade with (everything but the lights).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Prepared {
    pub(crate) front: MaterialPlan,
    pub(crate) back: MaterialPlan,
    /// Two-sided with a back material that differs from the front one.
    pub(crate) has_back: bool,
    /// ... and whose shininess differs, so back faces need their own `pow`.
    pub(crate) back_exponent: bool,
    pub(crate) two_sided: bool,
    pub(crate) global: Vec3,
    pub(crate) eye: Eye,
    pub(crate) phong: bool,
    /// Energy-normalized Blinn-Phong ([`Specular::NormalizedBlinnPhong`]).
    pub(crate) normalized: bool,
    /// Some material has a nonzero specular color.
    pub(crate) specular_on: bool,
    /// Which material colors the albedo multiplies ([`Scene::color_material`]): `finish`
    /// takes today's arithmetic, unchanged, for the default
    /// ([`ColorMaterial::AmbientAndDiffuse`]).
    pub(crate) color: ColorMaterial,
    /// GL's clamp of the lit color ([`Scene::clamp_color`]).
    pub(crate) clamp: bool,
    /// The kernels may skip, per lane group, the terms that are exactly zero in every lane
    /// (`terms::begin`): always, but in the unit tests that compare them against not skipping.
    pub(crate) skips: bool,
}

impl Prepared {
    /// Prepares `scene` and `material`. Does not validate: invalid parameters give unspecified
    /// (but never panicking) results.
    pub(crate) fn new(scene: &Scene, material: &Material) -> Self {
        let front = MaterialPlan::new(material, scene.specular);
        let back_material = match (scene.two_sided, &scene.back) {
            (true, Some(b)) => b,
            _ => material,
        };
        let back = MaterialPlan::new(back_material, scene.specular);
        let has_back = scene.two_sided && back != front;
        let eye = match scene.viewer {
            Viewer::Local(e) => Eye::Local(e),
            Viewer::Infinite(v) => Eye::Infinite(normalize_robust(v).unwrap_or(Vec3::ZERO)),
        };
        Prepared {
            front,
            back,
            has_back,
            back_exponent: has_back && back.exponent != front.exponent,
            two_sided: scene.two_sided,
            global: scene.ambient,
            eye,
            phong: scene.specular == Specular::Phong,
            normalized: scene.specular == Specular::NormalizedBlinnPhong,
            specular_on: front.specular != Vec3::ZERO || (has_back && back.specular != Vec3::ZERO),
            color: scene.color_material,
            clamp: scene.clamp_color,
            skips: skips(),
        }
    }
}

/// Whether the kernels skip what no lane needs: always, but where a unit test turned it off
/// for its thread (`no_skips`), to compare the two bit for bit.
#[inline(always)]
fn skips() -> bool {
    #[cfg(test)]
    {
        !tests::NO_SKIPS.with(core::cell::Cell::get)
    }
    #[cfg(not(test))]
    {
        true
    }
}

/// `f` with the kernels' skips off on this thread (unit tests only).
#[cfg(test)]
pub(crate) fn no_skips<R>(f: impl FnOnce() -> R) -> R {
    tests::NO_SKIPS.with(|c| c.set(true));
    let r = f();
    tests::NO_SKIPS.with(|c| c.set(false));
    r
}

#[cfg(test)]
pub(crate) mod tests {
    extern crate std;

    std::thread_local! {
        /// Set by `no_skips`.
        pub(crate) static NO_SKIPS: core::cell::Cell<bool> = const { core::cell::Cell::new(false) };
        /// How often each kind of skip fired on this thread ([`Skip`] as the index).
        pub(crate) static FIRED: core::cell::Cell<[u64; 4]> = const { core::cell::Cell::new([0; 4]) };
    }
}

/// The kinds of skip the kernels count in the unit tests ([`fired`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Skip {
    /// A whole light: every lane facing away, outside the cone or beyond the reach.
    Light,
    /// A light's diffuse and specular terms (its ambient term added): every lane facing away.
    Lit,
    /// A highlight: every lane below the `pow` flush.
    Flush,
    /// A windowed light before its kernel is chosen: every lane beyond its reach
    /// ([`super::terms::beyond_reach`]).
    Reach,
}

/// Counts a skip of kind `k` (unit tests; nothing otherwise).
#[inline(always)]
pub(crate) fn fired(k: Skip) {
    #[cfg(test)]
    tests::FIRED.with(|c| {
        let mut a = c.get();
        if let Some(x) = a.get_mut(k as usize) {
            *x += 1;
        }
        c.set(a);
    });
    #[cfg(not(test))]
    let _ = k;
}

/// A light ready to shade with: plain fields, of which the light's [`key`] says which count.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct LightPlan {
    pub(crate) key: u32,
    /// A point light's position, or a directional light's unit `L`.
    pub(crate) at: Vec3,
    /// The constant unit `H` (with [`key::HALF`]).
    pub(crate) h: Vec3,
    /// Polynomial coefficients `c1, c2, c3` and the clamp; or `1/radius` first.
    pub(crate) att: [f32; 4],
    /// The spot cone (with [`key::CONE`]) and its exponent.
    pub(crate) cone: Cone,
    pub(crate) cone_exponent: Exponent,
    pub(crate) ambient: Vec3,
    pub(crate) diffuse: Vec3,
    pub(crate) specular: Vec3,
}

impl LightPlan {
    /// A light that contributes nothing (fills unused plan slots).
    pub(crate) const OFF: LightPlan = LightPlan {
        key: key::OFF,
        at: Vec3::ZERO,
        h: Vec3::ZERO,
        att: [1.0, 0.0, 0.0, 1.0],
        cone: Cone::NONE,
        cone_exponent: Exponent::ZERO,
        ambient: Vec3::ZERO,
        diffuse: Vec3::ZERO,
        specular: Vec3::ZERO,
    };

    /// Prepares `light` for `pre`. Does not validate.
    pub(crate) fn new(light: &Light, pre: &Prepared) -> Self {
        let mut p = LightPlan {
            ambient: light.ambient,
            diffuse: light.diffuse,
            specular: light.specular,
            key: 0,
            ..LightPlan::OFF
        };
        let mut k = 0;
        if let Some(spot) = light.spot {
            let inv_width = match light.spot_edge {
                SpotEdge::Hard => 0.0,
                SpotEdge::Smooth { cos_inner } => {
                    k |= key::SMOOTH;
                    1.0 / (cos_inner - spot.cos_cutoff)
                }
            };
            let s = normalize_robust(spot.direction).unwrap_or(Vec3::ZERO);
            p.cone = Cone {
                axis: s,
                cos_cutoff: spot.cos_cutoff,
                inv_width,
            };
            p.cone_exponent = Exponent::new(spot.exponent);
            k |= key::CONE;
        }
        match light.source {
            Source::Point(pos) => {
                k |= key::POINT;
                p.at = pos;
                match light.attenuation.kind() {
                    Kind::None => {}
                    Kind::Polynomial { c, max } => {
                        k |= key::ATT_POLY;
                        p.att = [c[0], c[1], c[2], max];
                    }
                    Kind::Windowed { radius, inv_radius } => {
                        k |= key::ATT_WINDOW;
                        // The squared reach (the padded radius of `Attenuation::reach`, as
                        // culling takes it) for the kernels' skip (`terms::beyond_reach`); `+∞`
                        // where it overflows, and where it
                        // is not a normal number (a radius below about 2⁻⁶³: a subnormal or
                        // zero square has lost the precision the padding allows for, and
                        // `0 >= 0` would skip the light at its own position).
                        let reach = radius * WINDOW_PAD;
                        let reach2 = reach * reach;
                        let reach2 = if reach2 >= f32::MIN_POSITIVE {
                            reach2
                        } else {
                            f32::INFINITY
                        };
                        p.att = [inv_radius, reach2, 0.0, 0.0];
                    }
                }
            }
            Source::Directional(d) => {
                let l = normalize_robust(d).unwrap_or(Vec3::ZERO);
                p.at = l;
                if let (Eye::Infinite(v), false) = (pre.eye, pre.phong) {
                    p.h = half_vector(l, v);
                    k |= key::HALF;
                }
                // -L·S is the same everywhere: fold the spot factor into the colors.
                if has(k, key::CONE) {
                    let f = cone_factor(&p.cone, &p.cone_exponent, k, -l.dot(p.cone.axis));
                    p.ambient *= f;
                    p.diffuse *= f;
                    p.specular *= f;
                    k &= !(key::CONE | key::SMOOTH);
                }
            }
        }
        if p.ambient != Vec3::ZERO {
            k |= key::AMBIENT;
        }
        if pre.specular_on && p.specular != Vec3::ZERO {
            k |= key::SPECULAR;
            if pre.phong {
                k |= key::PHONG;
            }
        }
        if p.ambient == Vec3::ZERO && p.diffuse == Vec3::ZERO && p.specular == Vec3::ZERO {
            k = key::OFF;
        }
        p.key = k;
        p
    }
}
