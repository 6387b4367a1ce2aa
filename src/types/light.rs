//! `Light`, `Source`, `Spot`: the light sources, in OpenGL's general form.

use glam::Vec3;

use super::attenuation::Attenuation;
use super::checks::{direction, finite3, in_range};
use super::error::{Error, Param};
use crate::lanes::exponent::MAX_EXPONENT;

/// Where the light comes from.
#[derive(Clone, Copy, PartialEq)]
pub enum Source {
    /// A point light at this position (GL: `GL_POSITION` with `w = 1`). `L` is
    /// `normalize(position - p)` and varies over the surface (page 15); attenuated by the light's
    /// [`Attenuation`].
    Point(Vec3),
    /// A light at infinity in this direction (GL: `w = 0`): the vector points **toward the light**,
    /// any nonzero length (normalized when the scene is prepared). `L` is constant (page 15) and
    /// the light is never attenuated.
    Directional(Vec3),
}

/// An OpenGL spotlight cone (OpenGL 2.1 §2.14.1): the light's whole contribution is multiplied by
/// `max(-L·S, 0)^exponent` where `-L·S >= cos_cutoff` and by `0` outside, `S` the normalized
/// `direction` (from the light into the scene).
///
/// **Cone edge.** A point exactly on the edge (`-L·S == cos_cutoff`) is **inside**, as the
/// specification's `≥` says and as Mesa implements it (its fixed-function code skips a light only
/// when `PV·S < cos_cutoff`). The test is made on the same `f32` value in every lane type, so the
/// scalar and SIMD paths always agree on which side a point lies.
#[derive(Clone, Copy, PartialEq)]
pub struct Spot {
    /// The axis of the cone, pointing from the light into the scene (GL's `GL_SPOT_DIRECTION`).
    /// Any nonzero length.
    pub direction: Vec3,
    /// `cos` of the half-angle of the cone, in `[0, 1]` (GL's `GL_SPOT_CUTOFF` of 0-90°; GL's
    /// 180°, no cone, is `spot: None`).
    pub cos_cutoff: f32,
    /// The falloff exponent toward the edge, in `[0, 4096]` ([`crate::pow::MAX_EXPONENT`]; GL's `GL_SPOT_EXPONENT` range is `[0, 128]`).
    pub exponent: f32,
}

impl Spot {
    /// A spot from GL's parameters: `cutoff_degrees` in `[0, 90]` (the half-angle), `exponent` in
    /// `[0, 4096]`.
    ///
    /// # Errors
    /// [`Error::NotFinite`] or [`Error::OutOfRange`] for `cutoff_degrees` or `exponent` (GL's
    /// special cutoff 180 means no spot: use `spot: None`); [`Error::ZeroVector`] for a zero
    /// `direction`.
    pub fn from_degrees(
        direction: Vec3,
        cutoff_degrees: f32,
        exponent: f32,
    ) -> Result<Spot, Error> {
        let spot = Spot {
            direction,
            cos_cutoff: cos_degrees(cutoff_degrees, Param::new("spot.cutoff_degrees"))?,
            exponent,
        };
        spot.validate()?;
        Ok(spot)
    }

    /// Checks the fields: `direction` finite and nonzero, `cos_cutoff` in `[0, 1]`, `exponent` in
    /// `[0, 4096]`.
    ///
    /// # Errors
    /// [`Error::NotFinite`], [`Error::ZeroVector`] or [`Error::OutOfRange`] naming the field.
    pub fn validate(&self) -> Result<(), Error> {
        direction(self.direction, Param::new("spot.direction"))?;
        in_range(self.cos_cutoff, 0.0, 1.0, Param::new("spot.cos_cutoff"))?;
        in_range(
            self.exponent,
            0.0,
            MAX_EXPONENT,
            Param::new("spot.exponent"),
        )?;
        Ok(())
    }
}

/// How a spot's cone ends.
#[derive(Clone, Copy, Default, PartialEq)]
pub enum SpotEdge {
    /// OpenGL's hard edge: full strength (times the exponent falloff) inside, `0` outside.
    #[default]
    Hard,
    /// A smooth edge, as the physically based engines do (three.js's `smoothstep(coneCos,
    /// penumbraCos, angleCos)`; Filament and glTF's `KHR_lights_punctual` use a similar ramp):
    /// the spot factor is multiplied by `smoothstep(cos_cutoff, cos_inner, -L·S)`, which is `0` at
    /// and outside the outer cone (`cos_cutoff`), `1` inside the inner cone, and
    /// `t²(3 - 2t)` with `t = (-L·S - cos_cutoff) / (cos_inner - cos_cutoff)` between.
    Smooth {
        /// `cos` of the inner cone's half-angle: `cos_cutoff < cos_inner <= 1`.
        cos_inner: f32,
    },
}

/// A light source (OpenGL's `glLight` parameters; the lecture's `I_l` is `diffuse = specular`).
///
/// Colors are linear and may be any finite value (OpenGL allows negative ones).
#[derive(Clone, Copy, PartialEq)]
pub struct Light {
    /// Position or direction.
    pub source: Source,
    /// Ambient intensity, added as `ambient ∘ material.ambient ∘ albedo` under the light's
    /// attenuation and spot factor (GL's per-light `GL_AMBIENT`; not shadowed by visibility).
    pub ambient: Vec3,
    /// Diffuse intensity `I_lλ`, times `material.diffuse ∘ albedo · max(N·L, 0)`.
    pub diffuse: Vec3,
    /// Specular intensity `I_lλ`, times `material.specular · spec^n` where `N·L > 0`.
    pub specular: Vec3,
    /// Distance falloff; ignored for [`Source::Directional`] lights.
    pub attenuation: Attenuation,
    /// An OpenGL spotlight cone, or `None` for a light in every direction.
    pub spot: Option<Spot>,
    /// The edge of the spot's cone (ignored when `spot` is `None`).
    pub spot_edge: SpotEdge,
}

impl Light {
    /// A point light at `position` with `diffuse = specular = color`, no ambient, no spot.
    #[must_use]
    pub fn point(position: Vec3, color: Vec3, attenuation: Attenuation) -> Self {
        Light {
            source: Source::Point(position),
            ambient: Vec3::ZERO,
            diffuse: color,
            specular: color,
            attenuation,
            spot: None,
            spot_edge: SpotEdge::Hard,
        }
    }

    /// A directional light shining from `direction` (pointing toward the light, any nonzero
    /// length) with `diffuse = specular = color`, no ambient, no spot.
    #[must_use]
    pub fn directional(direction: Vec3, color: Vec3) -> Self {
        Light {
            source: Source::Directional(direction),
            attenuation: Attenuation::NONE,
            ..Light::point(Vec3::ZERO, color, Attenuation::NONE)
        }
    }

    /// The same light with this per-light ambient intensity.
    #[must_use]
    pub fn with_ambient(self, ambient: Vec3) -> Self {
        Light { ambient, ..self }
    }

    /// The same light restricted to a spot cone.
    #[must_use]
    pub fn with_spot(self, spot: Spot) -> Self {
        Light {
            spot: Some(spot),
            ..self
        }
    }

    /// The same light with a smooth spot edge (see [`SpotEdge::Smooth`]), given as the
    /// **cosine** of the inner cone's half-angle, like [`Spot::cos_cutoff`]. For degrees, as
    /// [`Spot::from_degrees`] takes the outer cone, use [`Light::with_smooth_edge_degrees`].
    #[must_use]
    pub fn with_smooth_edge(self, cos_inner: f32) -> Self {
        Light {
            spot_edge: SpotEdge::Smooth { cos_inner },
            ..self
        }
    }

    /// The same light with a smooth spot edge from the inner cone's half-angle in degrees, in
    /// `[0, 90]` and smaller than the outer cone's (the units of [`Spot::from_degrees`]):
    /// `cos_inner = cos(inner_degrees)`.
    ///
    /// # Errors
    /// [`Error::NotFinite`] or [`Error::OutOfRange`] for `inner_degrees`;
    /// [`Error::EmptySpotEdge`] if the light has a spot whose cone is not wider than
    /// `inner_degrees`.
    pub fn with_smooth_edge_degrees(self, inner_degrees: f32) -> Result<Self, Error> {
        let cos_inner = cos_degrees(inner_degrees, Param::new("spot_edge.inner_degrees"))?;
        if self.spot.is_some_and(|spot| cos_inner <= spot.cos_cutoff) {
            return Err(Error::EmptySpotEdge { light: None });
        }
        Ok(self.with_smooth_edge(cos_inner))
    }

    /// Checks every field: positions and colors finite, directions finite and nonzero, the spot
    /// as [`Spot::validate`], a smooth edge with `cos_cutoff < cos_inner <= 1`.
    ///
    /// # Errors
    /// The first bad field, as an [`Error`] whose [`Param`] has no light index (a [`crate::Scene`]
    /// adds it).
    pub fn validate(&self) -> Result<(), Error> {
        match self.source {
            Source::Point(p) => {
                finite3(p, Param::new("source.position"))?;
            }
            Source::Directional(d) => {
                direction(d, Param::new("source.direction"))?;
            }
        }
        finite3(self.ambient, Param::new("ambient"))?;
        finite3(self.diffuse, Param::new("diffuse"))?;
        finite3(self.specular, Param::new("specular"))?;
        if let Some(spot) = self.spot {
            spot.validate()?;
            if let SpotEdge::Smooth { cos_inner } = self.spot_edge {
                let c = in_range(cos_inner, 0.0, 1.0, Param::new("spot_edge.cos_inner"))?;
                if c <= spot.cos_cutoff {
                    return Err(Error::EmptySpotEdge { light: None });
                }
            }
        }
        Ok(())
    }
}

/// `cos(degrees)` for `degrees` in `[0, 90]`, with `cos(90°) = 0` exactly (in `f32` it would be
/// `-4.4e-8`, and the 90° cone would not be exactly the half space).
fn cos_degrees(degrees: f32, param: Param) -> Result<f32, Error> {
    let d = in_range(degrees, 0.0, 90.0, param)?;
    Ok(if d == 90.0 {
        0.0
    } else {
        super::float::cos(d.to_radians())
    })
}
