//! Proptest strategies for the crate's inputs (feature `proptest`, which needs `std`).
//!
//! For harnesses that check a renderer or a GPU shader against this crate: every strategy here
//! produces **valid** parameters only (they pass [`Scene::validate`], [`Material::validate`],
//! [`Surfaces::validate`](crate::batch::Surfaces::validate)), except those under [`invalid`], which produce parameters that are
//! rejected. The crate's own property tests use them.
//!
//! ```
//! use proptest::prelude::*;
//! use phong::strategies::{scene, surface_point};
//!
//! proptest!(|(s in scene(1..=8), (p, n, albedo) in surface_point())| {
//!     let scene = s.scene();
//!     let c = phong::shade_point(&scene, &s.material, p, n, albedo);
//!     prop_assert!(c.is_finite());
//! });
//! ```
//!
//! # A harness for a port, with the documented tolerance
//!
//! A harness checking its own implementation of the model (a GPU shader read back, a port to
//! another language) compares with [`crate::shade_point`] within [`crate::error_bound`]'s
//! [`reference`](crate::ErrorBound::reference) tolerance: the reference's documented bound at
//! that point (`2⁻¹⁹ · S` plus what the point's conditioning does with cosines `2⁻¹⁹` off), which
//! an implementation as careful as the reference meets with a wide margin and a sloppy one does
//! not (an `rsqrt` with two Newton steps, about `5e-6` off, fails it where `1e-4 · max(1, |c|)`
//! passes: `tests/bound.rs`). A failing case prints as the Rust that rebuilds it (the values' `Debug`),
//! to paste into a regression test.
//!
//! ```
//! use proptest::prelude::*;
//! use phong::glam::Vec3;
//! use phong::strategies::{SceneOptions, MaterialOptions, scene_from, color, surface_point};
//! use phong::PointInputs;
//!
//! /// The port under test (here: a stand-in that is the reference's own formula).
//! fn my_shader(scene: &phong::Scene, m: &phong::Material, p: Vec3, n: Vec3, c: Vec3) -> Vec3 {
//!     phong::shade_point(scene, m, p, n, c)
//! }
//!
//! // The port implements shininess up to 128 and GL's lights only: draw only those.
//! let options = SceneOptions {
//!     material: MaterialOptions { shininess: 0.0..=128.0, ..MaterialOptions::default() },
//!     ..SceneOptions::gl()
//! };
//! proptest!(|(s in scene_from(options.clone(), color()), (p, n, c) in surface_point())| {
//!     let scene = s.scene();
//!     let want = phong::shade_point(&scene, &s.material, p, n, c);
//!     let got = my_shader(&scene, &s.material, p, n, c);
//!     let tol = phong::error_bound(&scene, &s.material, p, n, c, &PointInputs::NONE).reference();
//!     prop_assert!((got - want).abs().cmple(tol).all(), "{got} vs {want}, tolerance {tol}");
//! });
//! ```

use std::vec;
use std::vec::Vec;

use core::ops::RangeInclusive;

use glam::Vec3;
use proptest::prelude::*;

use crate::lanes::exponent::MAX_EXPONENT;
use crate::types::debug::{F, V, list};
use crate::types::{
    Attenuation, ColorMaterial, Light, Material, Scene, Source, Specular, Spot, SpotEdge, Viewer,
};

/// Unit vectors, uniform on the sphere (`z` uniform in `[-1, 1]`, azimuth uniform), normalized
/// in `f32` so `|v| = 1` within an ulp.
pub fn unit_vector() -> impl Strategy<Value = Vec3> {
    (-1.0f32..=1.0, 0.0f32..core::f32::consts::TAU).prop_map(|(z, phi)| {
        let r = libm::sqrtf((1.0 - z * z).max(0.0));
        Vec3::new(r * libm::cosf(phi), r * libm::sinf(phi), z).normalize()
    })
}

/// Positions in the box `[-half, half]³`.
pub fn position(half: f32) -> impl Strategy<Value = Vec3> {
    let c = -half..=half;
    (c.clone(), c.clone(), c).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

/// Colors in `[0, 1]³`.
pub fn color() -> impl Strategy<Value = Vec3> + Clone {
    (0.0f32..=1.0, 0.0f32..=1.0, 0.0f32..=1.0).prop_map(|(r, g, b)| Vec3::new(r, g, b))
}

/// Colors in `[-1, 2]³`: OpenGL allows any finite color, negative ones included.
pub fn signed_color() -> impl Strategy<Value = Vec3> + Clone {
    (-1.0f32..=2.0, -1.0f32..=2.0, -1.0f32..=2.0).prop_map(|(r, g, b)| Vec3::new(r, g, b))
}

/// Exponents (shininess or spot) in `[0, MAX_EXPONENT]`: integers up to 128 (the squaring path)
/// and fractions (the polynomial path) equally, exponents above 128 (the polynomial path), with
/// the ends `0`, `128` and `4096` on their own.
pub fn exponent() -> impl Strategy<Value = f32> {
    prop_oneof![
        2 => (0u8..=128).prop_map(f32::from),
        2 => 0.0f32..=128.0,
        1 => 128.0f32..=MAX_EXPONENT,
        1 => Just(0.0f32),
        1 => Just(128.0f32),
        1 => Just(MAX_EXPONENT),
    ]
}

/// Exponents in `range` (within `[0, MAX_EXPONENT]`): integers in it and fractions equally,
/// and its ends on their own ([`exponent`] for the whole range); integers only without
/// `fractional`.
///
/// # Panics
/// If `range` is empty, not within `[0, 4096]`, or has no integer while `fractional` is off.
pub fn exponent_in(range: RangeInclusive<f32>, fractional: bool) -> BoxedStrategy<f32> {
    let (lo, hi) = (*range.start(), *range.end());
    assert!(
        (0.0..=MAX_EXPONENT).contains(&lo) && (lo..=MAX_EXPONENT).contains(&hi),
        "MaterialOptions: shininess {lo}..={hi} is not within [0, 4096]"
    );
    if lo == 0.0 && hi == MAX_EXPONENT && fractional {
        return exponent().boxed();
    }
    // Integers in the range, as u16 (4096 fits).
    let (ilo, ihi) = (lo.ceil() as u16, hi.floor() as u16);
    let mut any: Vec<(u32, BoxedStrategy<f32>)> = Vec::new();
    if ilo <= ihi {
        any.push((2, (ilo..=ihi).prop_map(f32::from).boxed()));
    }
    if fractional {
        any.push((2, (lo..=hi).boxed()));
        any.push((1, Just(lo).boxed()));
        any.push((1, Just(hi).boxed()));
    }
    assert!(
        !any.is_empty(),
        "MaterialOptions: no integer shininess in {lo}..={hi}"
    );
    proptest::strategy::Union::new_weighted(any).boxed()
}

/// Materials: the lecture's form ([`Material::from_coefficients`]) and OpenGL's general form
/// with emission, colors in `[0, 1]`, shininess from [`exponent`] ([`material_from`] with the
/// default options).
pub fn material() -> impl Strategy<Value = Material> {
    material_from(MaterialOptions::default())
}

/// What a material strategy draws ([`material_from`]; [`SceneOptions::material`]). `Default`
/// is [`material`]'s: every shininess in `[0, 4096]`, colors in `[0, 1]`, some emission.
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
/// together: for [`Scene::color_material`] (a [`SceneSpec`] has none of its own:
/// `Scene { color_material: m, ..spec.scene() }`).
pub fn color_material() -> impl Strategy<Value = ColorMaterial> {
    prop_oneof![
        4 => Just(ColorMaterial::AmbientAndDiffuse),
        1 => Just(ColorMaterial::Emission),
        1 => Just(ColorMaterial::Ambient),
        1 => Just(ColorMaterial::Diffuse),
        1 => Just(ColorMaterial::Specular),
    ]
}

/// Every kind of [`Attenuation`]: none, the lecture's clamped polynomial, GL's unclamped one
/// (`c1 >= 0.05`, so it stays bounded), from a range, windowed ([`attenuation_of`] with
/// [`AttenuationKinds::ALL`]).
pub fn attenuation() -> impl Strategy<Value = Attenuation> {
    attenuation_of(AttenuationKinds::ALL)
}

/// Spot cones: any axis, cutoff 0-90°, exponent from [`exponent`].
pub fn spot() -> impl Strategy<Value = Spot> {
    (unit_vector(), 0.0f32..=90.0, exponent())
        .prop_filter_map("valid", |(d, c, e)| Spot::from_degrees(d, c, e).ok())
}

/// Which kinds of [`Attenuation`] a strategy draws (point lights only; directional lights are
/// never attenuated). At least one must be set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AttenuationKinds {
    /// [`Attenuation::NONE`] (GL's default, `1, 0, 0`).
    pub none: bool,
    /// The lecture's clamped polynomial, [`Attenuation::new`].
    pub clamped: bool,
    /// OpenGL's unclamped polynomial, [`Attenuation::unclamped`] (`c1 >= 0.05`).
    pub unclamped: bool,
    /// From a range, [`Attenuation::for_range`].
    pub range: bool,
    /// The windowed inverse square, [`Attenuation::windowed`].
    pub windowed: bool,
}

impl AttenuationKinds {
    /// Every kind.
    pub const ALL: AttenuationKinds = AttenuationKinds {
        none: true,
        clamped: true,
        unclamped: true,
        range: true,
        windowed: true,
    };
    /// The polynomial kinds only (`1 / (c1 + c2 d + c3 d²)`, clamped or not), and none.
    pub const POLYNOMIAL: AttenuationKinds = AttenuationKinds {
        none: true,
        clamped: true,
        unclamped: true,
        range: true,
        windowed: false,
    };
    /// What OpenGL 2.1 has: none or the unclamped polynomial.
    pub const GL: AttenuationKinds = AttenuationKinds {
        none: true,
        clamped: false,
        unclamped: true,
        range: false,
        windowed: false,
    };
}

/// The attenuations of `kinds`, as [`attenuation`] draws them.
///
/// # Panics
/// If `kinds` has none set (a mistake in the harness, reported when the strategy is made).
pub fn attenuation_of(kinds: AttenuationKinds) -> BoxedStrategy<Attenuation> {
    let c = || 0.0f32..=1.0;
    let mut any: Vec<BoxedStrategy<Attenuation>> = Vec::new();
    if kinds.none {
        any.push(Just(Attenuation::NONE).boxed());
    }
    if kinds.clamped {
        any.push(
            (0.05f32..=2.0, c(), c())
                .prop_filter_map("valid", |(a, b, q)| Attenuation::new(a, b, q).ok())
                .boxed(),
        );
    }
    if kinds.unclamped {
        any.push(
            (0.05f32..=2.0, c(), c())
                .prop_filter_map("valid", |(a, b, q)| Attenuation::unclamped(a, b, q).ok())
                .boxed(),
        );
    }
    if kinds.range {
        any.push(
            (1.0f32..=4000.0)
                .prop_filter_map("valid", |r| Attenuation::for_range(r).ok())
                .boxed(),
        );
    }
    if kinds.windowed {
        any.push(
            (0.5f32..=20.0)
                .prop_filter_map("valid", |r| Attenuation::windowed(r).ok())
                .boxed(),
        );
    }
    assert!(!any.is_empty(), "AttenuationKinds: no kind is set");
    proptest::strategy::Union::new(any).boxed()
}

/// What a light strategy draws ([`light_from`]). `Default` is every kind; narrow it to what the
/// renderer under test implements, and every light drawn is one it can shade (no filtering,
/// so no rejects).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LightOptions {
    /// Point lights, in `[-4, 4]³`.
    pub point: bool,
    /// Directional lights.
    pub directional: bool,
    /// The attenuations of point lights.
    pub attenuation: AttenuationKinds,
    /// Spot cones (cutoff 0-90°, exponent from [`exponent`]) on some lights.
    pub spot: bool,
    /// Smooth spot edges on some spots (with `spot`).
    pub smooth_edge: bool,
    /// A per-light ambient color on some lights.
    pub ambient: bool,
}

impl Default for LightOptions {
    fn default() -> Self {
        LightOptions {
            point: true,
            directional: true,
            attenuation: AttenuationKinds::ALL,
            spot: true,
            smooth_edge: true,
            ambient: true,
        }
    }
}

impl LightOptions {
    /// The lights of OpenGL 2.1's fixed function: point and directional, no or unclamped
    /// attenuation, hard-edged spots, per-light ambient.
    pub const GL: LightOptions = LightOptions {
        point: true,
        directional: true,
        attenuation: AttenuationKinds::GL,
        spot: true,
        smooth_edge: false,
        ambient: true,
    };
}

/// Lights as `options` say, colors from `color`.
///
/// # Panics
/// If `options` allows neither point nor directional lights, or no attenuation.
pub fn light_from(
    options: LightOptions,
    color: impl Strategy<Value = Vec3> + Clone + 'static,
) -> BoxedStrategy<Light> {
    let mut sources: Vec<BoxedStrategy<Source>> = Vec::new();
    if options.point {
        sources.push(position(4.0).prop_map(Source::Point).boxed());
    }
    if options.directional {
        sources.push(
            unit_vector()
                .prop_map(|d| Source::Directional(d * 3.0))
                .boxed(),
        );
    }
    assert!(
        !sources.is_empty(),
        "LightOptions: neither point nor directional lights"
    );
    let source = proptest::strategy::Union::new(sources);
    let ambient = if options.ambient {
        prop_oneof![Just(Vec3::ZERO), color.clone()].boxed()
    } else {
        Just(Vec3::ZERO).boxed()
    };
    let spot = if options.spot {
        proptest::option::of(spot()).boxed()
    } else {
        Just(None).boxed()
    };
    let edge = if options.smooth_edge {
        prop_oneof![Just(None), (0.0f32..=1.0).prop_map(Some)].boxed()
    } else {
        Just(None).boxed()
    };
    (
        source,
        ambient,
        color.clone(),
        color,
        attenuation_of(options.attenuation),
        spot,
        edge,
    )
        .prop_map(
            |(source, ambient, diffuse, specular, attenuation, spot, edge)| {
                let spot_edge = match (spot, edge) {
                    // Put the inner cone a fraction `t` of the way from the cutoff to the axis,
                    // where that leaves an edge at all.
                    (Some(s), Some(t)) if s.cos_cutoff < 1.0 => {
                        let cos_inner =
                            (s.cos_cutoff + t.max(0.01) * (1.0 - s.cos_cutoff)).min(1.0);
                        if cos_inner > s.cos_cutoff {
                            SpotEdge::Smooth { cos_inner }
                        } else {
                            SpotEdge::Hard
                        }
                    }
                    _ => SpotEdge::Hard,
                };
                let light = Light {
                    ambient,
                    specular,
                    spot,
                    spot_edge,
                    ..Light::point(Vec3::ZERO, diffuse, attenuation)
                };
                Light { source, ..light }
            },
        )
        .boxed()
}

/// Lights of every kind: point lights in `[-4, 4]³` (so some are close to the surface points of
/// [`surface_point`]) and directional lights, each with or without per-light ambient, a spot
/// cone and a smooth edge. Colors from `color`. ([`light_from`] with the default options.)
pub fn light_with(
    color: impl Strategy<Value = Vec3> + Clone + 'static,
) -> impl Strategy<Value = Light> {
    light_from(LightOptions::default(), color)
}

/// OpenGL 2.1's lights only ([`LightOptions::GL`]), colors in `[0, 1]`: for a harness checking
/// a port of the fixed-function pipeline.
pub fn gl_light() -> impl Strategy<Value = Light> {
    light_from(LightOptions::GL, color())
}

/// [`light_with`] with colors in `[0, 1]`.
pub fn light() -> impl Strategy<Value = Light> {
    light_with(color())
}

/// An owned scene: what [`Scene`] borrows, plus the front material. Its `Debug` is the Rust that
/// builds it (one line, also under `{:#?}`), to paste a shrunk failure into a regression test.
#[derive(Clone, PartialEq)]
pub struct SceneSpec {
    /// The lights.
    pub lights: Vec<Light>,
    /// Global ambient.
    pub ambient: Vec3,
    /// The viewer.
    pub viewer: Viewer,
    /// The specular model.
    pub specular: Specular,
    /// Two-sided lighting.
    pub two_sided: bool,
    /// The back material.
    pub back: Option<Material>,
    /// The (front) material.
    pub material: Material,
}

impl core::fmt::Debug for SceneSpec {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("SceneSpec { lights: vec![")?;
        list(f, &self.lights)?;
        write!(
            f,
            "], ambient: {}, viewer: {:?}, specular: {:?}, two_sided: {}, back: {:?}, material: {:?} }}",
            V(self.ambient),
            self.viewer,
            self.specular,
            self.two_sided,
            self.back,
            self.material
        )
    }
}

/// `f32`s as the Rust of a `vec![..]`.
pub(crate) struct Floats<'a>(pub(crate) &'a [f32]);

impl core::fmt::Debug for Floats<'_> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("vec![")?;
        for (i, x) in self.0.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            write!(f, "{}", F(*x))?;
        }
        f.write_str("]")
    }
}

impl SceneSpec {
    /// The [`Scene`] borrowing these lights.
    #[must_use]
    pub fn scene(&self) -> Scene<'_> {
        Scene {
            ambient: self.ambient,
            specular: self.specular,
            two_sided: self.two_sided,
            back: self.back,
            ..Scene::new(&self.lights, self.viewer)
        }
    }
}

/// Viewers: local, in `[-6, 6]³`, or infinite, any direction.
pub fn viewer() -> impl Strategy<Value = Viewer> {
    prop_oneof![
        position(6.0).prop_map(Viewer::Local),
        unit_vector().prop_map(Viewer::Infinite),
    ]
}

/// What a scene strategy draws ([`scene_from`]). `Default` is everything the crate models;
/// narrow it to what the renderer under test implements: every scene drawn is then one it can
/// shade, without filtering (so no "too many global rejects").
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SceneOptions {
    /// How many lights.
    pub lights: RangeInclusive<usize>,
    /// What kinds of light.
    pub light: LightOptions,
    /// The specular models to draw from (at least one).
    pub specular: Vec<Specular>,
    /// Local viewers, in `[-6, 6]³`.
    pub local_viewer: bool,
    /// Infinite viewers, any direction.
    pub infinite_viewer: bool,
    /// One-sided scenes.
    pub one_sided: bool,
    /// Two-sided scenes (with `back_material`, sometimes with a back material of their own).
    pub two_sided: bool,
    /// A back material of its own on some scenes.
    pub back_material: bool,
    /// What materials (front and back) to draw: shininess and color ranges.
    pub material: MaterialOptions,
}

impl Default for SceneOptions {
    fn default() -> Self {
        SceneOptions {
            lights: 1..=8,
            light: LightOptions::default(),
            specular: vec![
                Specular::BlinnPhong,
                Specular::Phong,
                Specular::NormalizedBlinnPhong,
            ],
            local_viewer: true,
            infinite_viewer: true,
            one_sided: true,
            two_sided: true,
            back_material: true,
            material: MaterialOptions::default(),
        }
    }
}

impl SceneOptions {
    /// OpenGL 2.1's fixed function: its lights ([`LightOptions::GL`]), Blinn-Phong, both
    /// viewers, one- and two-sided, shininess in GL's `[0, 128]`.
    #[must_use]
    pub fn gl() -> SceneOptions {
        SceneOptions {
            light: LightOptions::GL,
            specular: vec![Specular::BlinnPhong],
            material: MaterialOptions {
                shininess: 0.0..=128.0,
                ..MaterialOptions::default()
            },
            ..SceneOptions::default()
        }
    }

    /// The plainest port: point lights with the lecture's clamped attenuation (or none), no
    /// spots, no per-light ambient, Blinn-Phong, a local viewer, one-sided.
    #[must_use]
    pub fn blinn_phong() -> SceneOptions {
        SceneOptions {
            light: LightOptions {
                point: true,
                directional: false,
                attenuation: AttenuationKinds {
                    none: true,
                    clamped: true,
                    ..AttenuationKinds::NONE
                },
                spot: false,
                smooth_edge: false,
                ambient: false,
            },
            specular: vec![Specular::BlinnPhong],
            infinite_viewer: false,
            two_sided: false,
            back_material: false,
            ..SceneOptions::default()
        }
    }
}

impl AttenuationKinds {
    /// No kind (a starting point for `..` updates).
    pub const NONE: AttenuationKinds = AttenuationKinds {
        none: false,
        clamped: false,
        unclamped: false,
        range: false,
        windowed: false,
    };
}

/// Scenes as `options` say, light and material colors from `color`.
///
/// ```
/// use proptest::prelude::*;
/// use phong::strategies::{SceneOptions, scene_from, color, surface_point};
///
/// // A harness for a plain Blinn-Phong port: only scenes it implements.
/// proptest!(|(s in scene_from(SceneOptions::blinn_phong(), color()), (p, n, a) in surface_point())| {
///     let scene = s.scene();
///     prop_assert!(scene.lights.iter().all(|l| l.spot.is_none()));
///     prop_assert!(phong::shade_point(&scene, &s.material, p, n, a).is_finite());
/// });
/// ```
///
/// # Panics
/// If `options` allows no light kind, no attenuation, no specular model, no viewer or no
/// sidedness (a mistake in the harness, reported when the strategy is made).
pub fn scene_from(
    options: SceneOptions,
    color: impl Strategy<Value = Vec3> + Clone + 'static,
) -> BoxedStrategy<SceneSpec> {
    assert!(
        !options.specular.is_empty(),
        "SceneOptions: no specular model"
    );
    let mut viewers: Vec<BoxedStrategy<Viewer>> = Vec::new();
    if options.local_viewer {
        viewers.push(position(6.0).prop_map(Viewer::Local).boxed());
    }
    if options.infinite_viewer {
        viewers.push(unit_vector().prop_map(Viewer::Infinite).boxed());
    }
    assert!(!viewers.is_empty(), "SceneOptions: no viewer");
    let sides: Vec<bool> = [(options.one_sided, false), (options.two_sided, true)]
        .into_iter()
        .filter_map(|(on, two)| on.then_some(two))
        .collect();
    assert!(
        !sides.is_empty(),
        "SceneOptions: neither one- nor two-sided"
    );
    let back = if options.back_material {
        proptest::option::of(material_from(options.material.clone())).boxed()
    } else {
        Just(None).boxed()
    };
    (
        proptest::collection::vec(light_from(options.light, color.clone()), options.lights),
        color,
        proptest::strategy::Union::new(viewers),
        proptest::sample::select(options.specular),
        proptest::sample::select(sides),
        back,
        material_from(options.material.clone()),
    )
        .prop_map(
            |(lights, ambient, viewer, specular, two_sided, back, material)| SceneSpec {
                lights,
                ambient: ambient * 0.3,
                viewer,
                specular,
                two_sided,
                back,
                material,
            },
        )
        .boxed()
}

/// Whole scenes with `lights` lights of every kind, both viewers, every specular model,
/// one- and two-sided, with and without a back material.
pub fn scene(lights: RangeInclusive<usize>) -> impl Strategy<Value = SceneSpec> {
    scene_with(lights, color())
}

/// [`scene`] with light and material colors from `color` (e.g. [`signed_color`]).
pub fn scene_with(
    lights: RangeInclusive<usize>,
    color: impl Strategy<Value = Vec3> + Clone + 'static,
) -> impl Strategy<Value = SceneSpec> {
    scene_from(
        SceneOptions {
            lights,
            ..SceneOptions::default()
        },
        color,
    )
}

/// OpenGL 2.1 scenes ([`SceneOptions::gl`]) with `lights` lights, colors in `[0, 1]`.
pub fn gl_scene(lights: RangeInclusive<usize>) -> impl Strategy<Value = SceneSpec> {
    scene_from(
        SceneOptions {
            lights,
            ..SceneOptions::gl()
        },
        color(),
    )
}

/// One surface point: `(position in [-1, 1]³, unit normal, albedo in [0, 1]³)`.
pub fn surface_point() -> impl Strategy<Value = (Vec3, Vec3, Vec3)> {
    (position(1.0), unit_vector(), color())
}

mod batch;

pub use batch::{SurfaceBatch, surfaces};

pub mod invalid;
