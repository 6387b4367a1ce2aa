//! `Scene`: the lights, the global ambient, the viewer and the specular model, and what OpenGL's
//! light model adds (two-sided lighting, the color material, the clamp of the lit color).

use glam::Vec3;

use super::checks::{direction, finite3};
use super::error::{Error, Param};
use super::light::Light;
use super::material::{self, Material};

/// Where the viewer is.
#[derive(Clone, Copy, PartialEq)]
pub enum Viewer {
    /// A viewer at this position: `V = normalize(eye - p)` per point (GL's local viewer, with the
    /// eye at `Vec3::ZERO` in eye space).
    Local(Vec3),
    /// A viewer at infinity in this direction (pointing **toward the viewer**, any nonzero length):
    /// `V` is the same for every point. GL's default infinite viewer is `Viewer::Infinite(Vec3::Z)`
    /// in eye space.
    Infinite(Vec3),
}

/// The specular lobe.
#[derive(Clone, Copy, Default, PartialEq, Eq)]
pub enum Specular {
    /// Blinn-Phong `max(N·H, 0)^n`, `H = (L + V)/|L + V|` (lecture pages 13-14, 17; OpenGL's).
    #[default]
    BlinnPhong,
    /// Phong `max(R·V, 0)^n`, `R = 2 N (N·L) - L` (pages 12-16).
    Phong,
    /// Energy-normalized Blinn-Phong: `(n + 8)/(8π) · max(N·H, 0)^n`, so the highlight's energy
    /// stays about the same as `n` changes (a broad dim lobe at low `n`, a sharp bright one at
    /// high `n`).
    ///
    /// `(n + 8)/(8π)` is Sloan and Hoffman's approximation for the Blinn-Phong lobe *including*
    /// the `N·L` cosine of the rendering equation (Akenine-Möller, Haines, Hoffman, *Real-Time
    /// Rendering*, 3rd ed., §7.6). The `(n + 2)/(8π)` found elsewhere is the microfacet view:
    /// the Blinn-Phong distribution normalized as an NDF, `(n + 2)/(2π)`, times the `1/4` of the
    /// microfacet BRDF's denominator with an implicit geometry term. The two agree for large `n`
    /// (their ratio tends to 1) and differ most for broad lobes: at `n = 0`, `8/(8π)` vs
    /// `2/(8π)`, a factor of 4. Note that the factor exceeds 1 for `n > 8π - 8 ≈ 17`: normalized
    /// highlights are brighter than the light's color, as a sharp reflection is.
    NormalizedBlinnPhong,
}

/// Which material colors the per-point albedo `C_d` multiplies: OpenGL's `glColorMaterial`
/// modes, [`ColorMaterial::AmbientAndDiffuse`] by default.
///
/// GL *replaces* the chosen material color with the vertex color; the crate *multiplies* it by
/// the albedo, which is more general (an albedo texture over a tinted material): a material color
/// of `1` (white) gives GL's behaviour exactly. The other terms use the material's colors alone.
///
/// | mode | `glColorMaterial` | what `C_d` multiplies |
/// | --- | --- | --- |
/// | [`ColorMaterial::Emission`] | `GL_EMISSION` | `I_e ∘ C_d` |
/// | [`ColorMaterial::Ambient`] | `GL_AMBIENT` | every ambient term: `(I_a + Σ f_att spot I_a,l) ∘ M_a ∘ C_d` |
/// | [`ColorMaterial::Diffuse`] | `GL_DIFFUSE` | the diffuse terms: `Σ f_att spot I_d,l ∘ M_d ∘ C_d max(N·L, 0)` |
/// | [`ColorMaterial::Specular`] | `GL_SPECULAR` | the specular terms: `Σ f_att spot gate I_s,l ∘ M_s ∘ C_d spec^n` |
/// | [`ColorMaterial::AmbientAndDiffuse`] | `GL_AMBIENT_AND_DIFFUSE` (GL's default mode) | the ambient and diffuse terms (the lecture's `C_d`) |
///
/// A GLSL shader that multiplies its texture into the diffuse term only is
/// [`ColorMaterial::Diffuse`], in one pass.
#[derive(Clone, Copy, Default, PartialEq, Eq, Hash)]
pub enum ColorMaterial {
    /// `GL_EMISSION`: the albedo multiplies the emission `I_e`.
    Emission,
    /// `GL_AMBIENT`: the albedo multiplies the ambient terms (global and per light).
    Ambient,
    /// `GL_DIFFUSE`: the albedo multiplies the diffuse terms only.
    Diffuse,
    /// `GL_SPECULAR`: the albedo multiplies the specular terms only (a colored highlight).
    Specular,
    /// `GL_AMBIENT_AND_DIFFUSE`: the albedo multiplies the ambient and diffuse terms (the
    /// lecture's `C_d`, and the crate's behaviour before this mode existed).
    #[default]
    AmbientAndDiffuse,
}

/// What lights a surface: the lights, the global ambient `I_a`, the viewer and the specular
/// model, plus OpenGL's two-sided lighting, color material and color clamp.
///
/// Adding fields to this struct breaks a struct literal that names every field; build scenes
/// with [`Scene::new`] (or [`Scene::gl`]) and `..` or the builders instead.
#[derive(Clone, Copy, PartialEq)]
pub struct Scene<'a> {
    /// The lights, summed in order.
    pub lights: &'a [Light],
    /// The global ambient intensity `I_aλ` (page 5; GL's `GL_LIGHT_MODEL_AMBIENT`), times
    /// `material.ambient ∘ albedo`.
    pub ambient: Vec3,
    /// The viewer.
    pub viewer: Viewer,
    /// The specular lobe.
    pub specular: Specular,
    /// OpenGL's two-sided lighting (`GL_LIGHT_MODEL_TWO_SIDE`): a point whose normal faces away
    /// from the viewer (`N·(eye - p) < 0`, or `N·V < 0` for an infinite viewer) is lit with the
    /// flipped normal `-N` and the [`Scene::back`] material. `N·V = 0` counts as front-facing.
    pub two_sided: bool,
    /// The material of back faces under two-sided lighting (`None`: the front material).
    pub back: Option<Material>,
    /// Which material colors the per-point albedo multiplies (`glColorMaterial`; default
    /// [`ColorMaterial::AmbientAndDiffuse`]).
    pub color_material: ColorMaterial,
    /// OpenGL's clamp of the lit color (`GL_CLAMP_VERTEX_COLOR`, always on in GL 2.1's fixed
    /// function): the primary and secondary colors each clamped to `[0, 1]`, and their sum
    /// clamped again (GL's color sum, `GL_SEPARATE_SPECULAR_COLOR`). Where every term is
    /// non-negative this equals `GL_SINGLE_COLOR`'s one clamp of `primary + secondary` (GL's
    /// default); they differ only with negative light or material colors, whose parts GL sums
    /// before it clamps. `false` (the default): linear and unclamped. A NaN stays
    /// NaN (`min(1, max(0, c))` with the lanes' `max` and `min`, which pass a NaN operand on the
    /// right through).
    pub clamp_color: bool,
}

impl<'a> Scene<'a> {
    /// A scene with these lights and viewer, no global ambient, Blinn-Phong, one-sided.
    #[must_use]
    pub fn new(lights: &'a [Light], viewer: Viewer) -> Self {
        Scene {
            lights,
            ambient: Vec3::ZERO,
            viewer,
            specular: Specular::BlinnPhong,
            two_sided: false,
            back: None,
            color_material: ColorMaterial::AmbientAndDiffuse,
            clamp_color: false,
        }
    }

    /// OpenGL 2.1's default light model (§2.14.1, table 2.10) with these lights: global ambient
    /// `(0.2, 0.2, 0.2)` (`GL_LIGHT_MODEL_AMBIENT`), the infinite viewer `(0, 0, 1)`
    /// (`GL_LIGHT_MODEL_LOCAL_VIEWER` false), one-sided, Blinn-Phong, and the lit color clamped
    /// to `[0, 1]` as the fixed function does ([`Scene::clamp_color`]).
    #[must_use]
    pub fn gl(lights: &'a [Light]) -> Self {
        Scene {
            ambient: Vec3::splat(0.2),
            clamp_color: true,
            ..Scene::new(lights, Viewer::Infinite(Vec3::Z))
        }
    }

    /// The same scene with this color material mode ([`Scene::color_material`]).
    #[must_use]
    pub fn with_color_material(self, color_material: ColorMaterial) -> Self {
        Scene {
            color_material,
            ..self
        }
    }

    /// The same scene with GL's clamp of the lit color on or off ([`Scene::clamp_color`]).
    #[must_use]
    pub fn with_clamp_color(self, clamp_color: bool) -> Self {
        Scene {
            clamp_color,
            ..self
        }
    }

    /// Checks the scene: `ambient` finite, the viewer finite (an infinite viewer's direction
    /// nonzero), every light as [`Light::validate`] and the back material as
    /// [`Material::validate`].
    ///
    /// # Errors
    /// The first bad parameter; a light's errors carry its index.
    pub fn validate(&self) -> Result<(), Error> {
        finite3(self.ambient, Param::new("scene.ambient"))?;
        match self.viewer {
            Viewer::Local(e) => {
                finite3(e, Param::new("scene.viewer"))?;
            }
            Viewer::Infinite(v) => {
                direction(v, Param::new("scene.viewer"))?;
            }
        }
        for (i, light) in self.lights.iter().enumerate() {
            light.validate().map_err(|e| e.of_light(i))?;
        }
        if let Some(back) = &self.back {
            back.validate_named(&material::BACK)?;
        }
        Ok(())
    }
}
