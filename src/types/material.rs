//! `Material`: the surface's reflectance, in OpenGL's general form.

use glam::Vec3;

use super::checks::{finite3, in_range};
use super::error::{Error, Param};
use crate::lanes::exponent::MAX_EXPONENT;

/// A surface's reflectance: OpenGL's per-term material colors (`glMaterial`), of which the
/// lecture's `k_a`, `k_d`, `k_s`, `C_d` are a special case ([`Material::from_coefficients`]).
///
/// Colors are linear and may be any finite value (OpenGL allows negative ones). Multiplied
/// per channel (`∘`) by the lights' colors; `ambient` and `diffuse` also by the per-point albedo.
#[derive(Clone, Copy, PartialEq)]
pub struct Material {
    /// Emitted intensity `I_e` (page 4); GL's `GL_EMISSION`.
    pub emissive: Vec3,
    /// Ambient reflectance `k_a C_d` (page 5); GL's `GL_AMBIENT`.
    pub ambient: Vec3,
    /// Diffuse reflectance `k_d C_d` (pages 9-10); GL's `GL_DIFFUSE`.
    pub diffuse: Vec3,
    /// Specular reflectance `k_s` (white in the lecture, page 19); GL's `GL_SPECULAR`.
    pub specular: Vec3,
    /// The exponent `n` of the specular lobe, in `[0, MAX_EXPONENT]` (`[0, 4096]`; GL's `GL_SHININESS` range is `[0, 128]`); `0`
    /// gives a flat specular wherever the light reaches (`0^0 = 1`).
    pub shininess: f32,
}

impl Material {
    /// The lecture's material (page 19): `ambient = k_a C_d`, `diffuse = k_d C_d`, a white
    /// `specular = (k_s, k_s, k_s)` independent of the surface color, and no emission.
    #[must_use]
    pub fn from_coefficients(color: Vec3, k_a: f32, k_d: f32, k_s: f32, shininess: f32) -> Self {
        Material {
            emissive: Vec3::ZERO,
            ambient: color * k_a,
            diffuse: color * k_d,
            specular: Vec3::splat(k_s),
            shininess,
        }
    }

    /// OpenGL's default material: ambient `0.2`, diffuse `0.8`, specular and emission `0`,
    /// shininess `0` (OpenGL 2.1, table 2.11).
    pub const GL_DEFAULT: Material = Material {
        emissive: Vec3::ZERO,
        ambient: Vec3::splat(0.2),
        diffuse: Vec3::splat(0.8),
        specular: Vec3::ZERO,
        shininess: 0.0,
    };

    /// Checks every field: colors finite, `shininess` finite and in `[0, 4096]` ([`crate::pow::MAX_EXPONENT`]).
    ///
    /// # Errors
    /// [`Error::NotFinite`] or [`Error::OutOfRange`] naming the field.
    pub fn validate(&self) -> Result<(), Error> {
        self.validate_named(&FRONT)
    }

    /// [`Material::validate`] with the fields' names for errors (front or back material).
    pub(crate) fn validate_named(&self, names: &[&'static str; 5]) -> Result<(), Error> {
        finite3(self.emissive, Param::new(names[0]))?;
        finite3(self.ambient, Param::new(names[1]))?;
        finite3(self.diffuse, Param::new(names[2]))?;
        finite3(self.specular, Param::new(names[3]))?;
        in_range(self.shininess, 0.0, MAX_EXPONENT, Param::new(names[4]))?;
        Ok(())
    }
}

/// Field names of the front material, for errors.
const FRONT: [&str; 5] = [
    "material.emissive",
    "material.ambient",
    "material.diffuse",
    "material.specular",
    "material.shininess",
];

/// Field names of the back material ([`crate::Scene::back`]), for errors.
pub(crate) const BACK: [&str; 5] = [
    "scene.back.emissive",
    "scene.back.ambient",
    "scene.back.diffuse",
    "scene.back.specular",
    "scene.back.shininess",
];
