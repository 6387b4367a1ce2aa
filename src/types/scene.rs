//! `Scene`: the lights, the global ambient, the viewer and the specular model.

use glam::Vec3;

use super::checks::{direction, finite3};
use super::error::{Error, Param};
use super::light::Light;
use super::material::{self, Material};

/// Where the viewer is.
#[derive(Clone, Copy, Debug, PartialEq)]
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
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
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

/// What lights a surface: the lights, the global ambient `I_a`, the viewer and the specular
/// model, plus OpenGL's two-sided lighting.
#[derive(Clone, Copy, Debug, PartialEq)]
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
