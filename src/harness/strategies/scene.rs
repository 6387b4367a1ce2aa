//! Scenes: [`SceneSpec`], the owned scene, viewers, and [`SceneOptions`] with [`scene_from`].

use std::vec;
use std::vec::Vec;

use core::ops::RangeInclusive;

use glam::Vec3;
use proptest::prelude::*;

use super::light::{AttenuationKinds, LightOptions, light_from};
use super::material::{MaterialOptions, material_from};
use super::values::{color, position, unit_vector};
use crate::types::debug::{V, list};
use crate::types::{Light, Material, Scene, Specular, Viewer};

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

/// [`scene`] with light and material colors from `color` (e.g.
/// [`signed_color`](super::values::signed_color)).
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
