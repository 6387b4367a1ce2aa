//! Materials ([`MaterialOptions`], [`material_from`]) and the `glColorMaterial` modes.

use core::ops::RangeInclusive;

use glam::Vec3;
use proptest::prelude::*;

use super::values::{color, exponent_in};
use crate::lanes::exponent::MAX_EXPONENT;
use crate::types::{ColorMaterial, Material};

/// Materials: the lecture's form ([`Material::from_coefficients`]) and OpenGL's general form
/// with emission, colors in `[0, 1]`, shininess from [`exponent`](super::values::exponent)
/// ([`material_from`] with the default options).
pub fn material() -> impl Strategy<Value = Material> {
    material_from(MaterialOptions::default())
}

/// What a material strategy draws ([`material_from`];
/// [`SceneOptions::material`](super::scene::SceneOptions::material)). `Default` is
/// [`material`]'s: every shininess in `[0, 4096]`, colors in `[0, 1]`, some emission.
#[derive(Clone, Debug)]
pub struct MaterialOptions {
    /// The shininess range, within `[0, 4096]` (GL's is `[0, 128]`).
    pub shininess: RangeInclusive<f32>,
    /// Fractional shininess (the `pow` polynomial on SIMD lanes); without, integers only (the
    /// squaring path).
    pub fractional_shininess: bool,
    /// The range of each channel of the ambient, diffuse and specular colors (any finite
    /// range; GL allows negative colors).
    pub colors: RangeInclusive<f32>,
    /// Emission on some materials (a fifth of `colors`); without, none.
    pub emission: bool,
}

impl Default for MaterialOptions {
    fn default() -> Self {
        MaterialOptions {
            shininess: 0.0..=MAX_EXPONENT,
            fractional_shininess: true,
            colors: 0.0..=1.0,
            emission: true,
        }
    }
}

impl PartialEq for MaterialOptions {
    /// Bit for bit, so that equality is an equivalence (`Eq`).
    fn eq(&self, o: &Self) -> bool {
        let bits = |r: &RangeInclusive<f32>| (r.start().to_bits(), r.end().to_bits());
        bits(&self.shininess) == bits(&o.shininess)
            && bits(&self.colors) == bits(&o.colors)
            && self.fractional_shininess == o.fractional_shininess
            && self.emission == o.emission
    }
}

impl Eq for MaterialOptions {}

/// Materials as `options` say. The default options draw [`material`]'s distribution: the
/// lecture's form and GL's general form; narrowed colors draw GL's form only (each channel in
/// `colors`), so that every color drawn is in the range.
///
/// # Panics
/// If the shininess range is as [`exponent_in`] refuses, or `colors` is empty or not finite.
pub fn material_from(options: MaterialOptions) -> BoxedStrategy<Material> {
    let n = || exponent_in(options.shininess.clone(), options.fractional_shininess);
    let (lo, hi) = (*options.colors.start(), *options.colors.end());
    assert!(
        lo.is_finite() && hi.is_finite() && lo <= hi,
        "MaterialOptions: colors {lo}..={hi} is empty or not finite"
    );
    let channel = move || lo..=hi;
    let c = move || (channel(), channel(), channel()).prop_map(|(r, g, b)| Vec3::new(r, g, b));
    let emission = options.emission;
    let general = (c(), c(), c(), c(), n()).prop_map(move |(e, a, d, s, n)| Material {
        emissive: if emission { e * 0.2 } else { Vec3::ZERO },
        ambient: a,
        diffuse: d,
        specular: s,
        shininess: n,
    });
    if lo == 0.0 && hi == 1.0 {
        let lecture = (color(), 0.0f32..=1.0, 0.0f32..=1.0, 0.0f32..=1.0, n())
            .prop_map(|(c, ka, kd, ks, n)| Material::from_coefficients(c, ka, kd, ks, n));
        prop_oneof![lecture, general].boxed()
    } else {
        general.boxed()
    }
}

/// Every `glColorMaterial` mode ([`ColorMaterial`]), the default as often as the others
/// together: for [`Scene::color_material`](crate::Scene::color_material) (a
/// [`SceneSpec`](super::scene::SceneSpec) has none of its own: `Scene { color_material: m,
/// ..spec.scene() }`).
pub fn color_material() -> impl Strategy<Value = ColorMaterial> {
    prop_oneof![
        4 => Just(ColorMaterial::AmbientAndDiffuse),
        1 => Just(ColorMaterial::Emission),
        1 => Just(ColorMaterial::Ambient),
        1 => Just(ColorMaterial::Diffuse),
        1 => Just(ColorMaterial::Specular),
    ]
}
