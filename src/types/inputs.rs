//! [`PointInputs`]: one point's optional inputs past its position, normal and albedo, for the
//! scalar entry points ([`crate::shade_point_with`], [`crate::Shader::shade_with`]), as
//! [`crate::batch::Surfaces`] carries them for many points.

use super::error::Error;
use crate::lanes::exponent::MAX_EXPONENT;

/// One surface point's optional inputs past position, normal and albedo: what a ray tracer's
/// hit or a G-buffer texel has besides them. `None` (every field of [`PointInputs::NONE`])
/// leaves the model as [`crate::shade_point`] has it, bit for bit.
///
/// ```
/// use phong::glam::Vec3;
/// use phong::{Light, Material, PointInputs, Scene, Shader, Viewer};
///
/// let lights = [Light::directional(Vec3::Z, Vec3::ONE).with_ambient(Vec3::splat(0.5))];
/// let scene = Scene { ambient: Vec3::splat(0.2), ..Scene::new(&lights, Viewer::Infinite(Vec3::Z)) };
/// let shader = Shader::new(&scene, &Material::GL_DEFAULT)?;
/// let (p, n) = (Vec3::ZERO, Vec3::Z);
/// // Half occluded (ambient occlusion 0.5) and in the light's shadow: ambient terms only, halved.
/// let inputs = PointInputs::NONE.with_occlusion(0.5).with_visibility(&[0.0]);
/// let c = shader.shade_with(p, n, Vec3::ONE, &inputs)?;
/// assert_eq!(c, (scene.ambient + lights[0].ambient) * 0.5 * Material::GL_DEFAULT.ambient);
/// # Ok::<(), phong::Error>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PointInputs<'a> {
    /// Ambient occlusion in `[0, 1]`: multiplies every ambient term (the global one and each
    /// light's), as [`crate::batch::Surfaces::occlusion`]. `None` is 1.
    pub occlusion: Option<f32>,
    /// The specular intensity `a >= 0`, as [`crate::batch::Surfaces::specular_amount`]. `None`
    /// is 1.
    pub specular_amount: Option<f32>,
    /// The specular exponent in `[0, 4096]`, as [`crate::batch::Surfaces::specular_power`].
    /// `None` is the material's shininess.
    pub specular_power: Option<f32>,
    /// Each light's visibility in `[0, 1]`, one value per light, as
    /// [`crate::batch::Surfaces::visibility`] (and [`crate::Shader::shade_visible`]). `None` is
    /// fully visible.
    pub visibility: Option<&'a [f32]>,
}

impl<'a> PointInputs<'a> {
    /// No extra inputs: the model of [`crate::shade_point`].
    pub const NONE: PointInputs<'static> = PointInputs {
        occlusion: None,
        specular_amount: None,
        specular_power: None,
        visibility: None,
    };

    /// The same inputs with this ambient occlusion factor.
    #[must_use]
    pub fn with_occlusion(self, occlusion: f32) -> Self {
        PointInputs {
            occlusion: Some(occlusion),
            ..self
        }
    }

    /// The same inputs with this specular intensity and exponent.
    #[must_use]
    pub fn with_specular(self, amount: f32, power: f32) -> Self {
        PointInputs {
            specular_amount: Some(amount),
            specular_power: Some(power),
            ..self
        }
    }

    /// The same inputs with per-light visibility.
    #[must_use]
    pub fn with_visibility<'b>(self, visibility: &'b [f32]) -> PointInputs<'b>
    where
        'a: 'b,
    {
        PointInputs {
            visibility: Some(visibility),
            ..self
        }
    }

    /// Checks the values against their ranges, as [`crate::batch::Surfaces::validate`] checks
    /// the slices: `occlusion` in `[0, 1]`, `specular_amount` finite and `>= 0`,
    /// `specular_power` in `[0, 4096]`, and one visibility value per light (`lights` of them).
    ///
    /// # Errors
    /// [`Error::PointOutOfRange`] naming the input (its `index` is 0), or
    /// [`Error::VisibilityCount`].
    pub fn validate(&self, lights: usize) -> Result<(), Error> {
        let checks = [
            (self.occlusion, "occlusion", 1.0),
            (self.specular_amount, "specular_amount", f32::MAX),
            (self.specular_power, "specular_power", MAX_EXPONENT),
        ];
        for (value, slice, max) in checks {
            if let Some(value) = value.filter(|x| !(0.0..=max).contains(x)) {
                return Err(Error::PointOutOfRange {
                    slice,
                    index: 0,
                    value,
                    min: 0.0,
                    max,
                });
            }
        }
        match self.visibility {
            Some(v) if v.len() != lights => Err(Error::VisibilityCount {
                expected: lights,
                found: v.len(),
            }),
            _ => Ok(()),
        }
    }
}
