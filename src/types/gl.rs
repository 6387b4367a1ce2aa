//! OpenGL-shaped constructors: a [`Light`] from `glLight`'s parameters in one call
//! ([`GlLight`], [`Light::from_gl`]).

use glam::{Vec3, Vec4};

use super::attenuation::Attenuation;
use super::checks::finite3;
use super::error::{Error, Param};
use super::light::{Light, Source, Spot, SpotEdge};

/// OpenGL's `glLight` parameters of one light, as a fixed-function program sets them (eye
/// space: GL transforms `GL_POSITION` and `GL_SPOT_DIRECTION` by the modelview matrix current
/// at the `glLight` call), for [`Light::from_gl`]. [`GlLight::DEFAULT`] and [`GlLight::LIGHT0`]
/// are GL 2.1's defaults (table 2.10), so a port states only what the program changed:
///
/// ```
/// use phong::glam::{Vec3, Vec4};
/// use phong::{GlLight, Light, Source};
///
/// // glLightfv(GL_LIGHT1, GL_POSITION, {1, 2, 3, 1}); glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 25);
/// // glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 10); glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1);
/// let light = Light::from_gl(&GlLight {
///     position: Vec4::new(1.0, 2.0, 3.0, 1.0),
///     diffuse: Vec3::ONE,
///     specular: Vec3::ONE,
///     spot_cutoff: 25.0,
///     spot_exponent: 10.0,
///     attenuation: [1.0, 0.1, 0.0],
///     ..GlLight::DEFAULT
/// })?;
/// assert_eq!(light.source, Source::Point(Vec3::new(1.0, 2.0, 3.0)));
/// assert!(light.spot.is_some());
/// // w = 0: a directional light, `xyz` pointing toward it.
/// let sun = Light::from_gl(&GlLight { position: Vec4::new(0.0, 1.0, 1.0, 0.0), ..GlLight::LIGHT0 })?;
/// assert_eq!(sun.source, Source::Directional(Vec3::new(0.0, 1.0, 1.0)));
/// # Ok::<(), phong::Error>(())
/// ```
///
/// Colors are RGB (GL's alpha does not take part in the lighting of the RGB channels).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GlLight {
    /// `GL_POSITION`, homogeneous: `w = 0` is a directional light whose `xyz` points toward
    /// it; any other `w` a point light at `xyz / w`.
    pub position: Vec4,
    /// `GL_AMBIENT`.
    pub ambient: Vec3,
    /// `GL_DIFFUSE`.
    pub diffuse: Vec3,
    /// `GL_SPECULAR`.
    pub specular: Vec3,
    /// `GL_SPOT_DIRECTION` (from the light into the scene; any nonzero length).
    pub spot_direction: Vec3,
    /// `GL_SPOT_EXPONENT`, in `[0, 4096]` (GL's range is `[0, 128]`).
    pub spot_exponent: f32,
    /// `GL_SPOT_CUTOFF` in degrees: `180` (no cone), or the cone's half-angle in `[0, 90]`.
    pub spot_cutoff: f32,
    /// `GL_CONSTANT_ATTENUATION`, `GL_LINEAR_ATTENUATION`, `GL_QUADRATIC_ATTENUATION`:
    /// `1 / (k0 + k1 d + k2 d²)`, unclamped, for point lights only (GL ignores them for `w = 0`).
    pub attenuation: [f32; 3],
}

impl GlLight {
    /// The defaults of `GL_LIGHT1` to `GL_LIGHT7`: black, at `(0, 0, 1, 0)` (directional, from
    /// `+z`), no cone (`spot_cutoff` 180, direction `(0, 0, -1)`, exponent 0), attenuation
    /// `(1, 0, 0)`.
    pub const DEFAULT: GlLight = GlLight {
        position: Vec4::new(0.0, 0.0, 1.0, 0.0),
        ambient: Vec3::ZERO,
        diffuse: Vec3::ZERO,
        specular: Vec3::ZERO,
        spot_direction: Vec3::NEG_Z,
        spot_exponent: 0.0,
        spot_cutoff: 180.0,
        attenuation: [1.0, 0.0, 0.0],
    };

    /// The defaults of `GL_LIGHT0`: as [`GlLight::DEFAULT`] with white diffuse and specular.
    pub const LIGHT0: GlLight = GlLight {
        diffuse: Vec3::ONE,
        specular: Vec3::ONE,
        ..GlLight::DEFAULT
    };
}

impl Light {
    /// The light OpenGL 2.1's fixed function computes from these `glLight` parameters
    /// (§2.14.1): `w = 0`: [`Source::Directional`]`(xyz)`, never attenuated; else
    /// [`Source::Point`]`(xyz / w)` with [`Attenuation::unclamped`]`(k0, k1, k2)`;
    /// `spot_cutoff = 180`: no cone, else [`Spot::from_degrees`]`(spot_direction, spot_cutoff,
    /// spot_exponent)` with GL's hard edge. The result is validated ([`Light::validate`]).
    ///
    /// # Errors
    /// [`Error::NotFinite`] naming `gl.position` (also where `xyz / w` overflows);
    /// [`Error::ZeroVector`] for a directional light with `xyz = 0`; the attenuation's errors
    /// (all three zero, a negative or non-finite coefficient) for a point light;
    /// [`Error::OutOfRange`] naming `gl.spot_cutoff` for a cutoff other than 180 outside
    /// `[0, 90]`, and the spot's errors ([`Spot::from_degrees`]); a color's
    /// [`Error::NotFinite`].
    pub fn from_gl(gl: &GlLight) -> Result<Light, Error> {
        let pos = Param::new("gl.position");
        if !gl.position.is_finite() {
            return Err(Error::NotFinite(pos));
        }
        let w = gl.position.w;
        let (source, attenuation) = if w == 0.0 {
            let d = gl.position.truncate();
            if d == Vec3::ZERO {
                return Err(Error::ZeroVector(pos));
            }
            (Source::Directional(d), Attenuation::NONE)
        } else {
            let p = finite3(gl.position.truncate() / w, pos)?;
            let [k0, k1, k2] = gl.attenuation;
            (Source::Point(p), Attenuation::unclamped(k0, k1, k2)?)
        };
        let spot = if gl.spot_cutoff == 180.0 {
            None
        } else if (0.0..=90.0).contains(&gl.spot_cutoff) {
            Some(Spot::from_degrees(
                gl.spot_direction,
                gl.spot_cutoff,
                gl.spot_exponent,
            )?)
        } else if gl.spot_cutoff.is_finite() {
            return Err(Error::OutOfRange {
                param: Param::new("gl.spot_cutoff"),
                value: gl.spot_cutoff,
                min: 0.0,
                max: 90.0,
            });
        } else {
            return Err(Error::NotFinite(Param::new("gl.spot_cutoff")));
        };
        let light = Light {
            source,
            ambient: gl.ambient,
            diffuse: gl.diffuse,
            specular: gl.specular,
            attenuation,
            spot,
            spot_edge: SpotEdge::Hard,
        };
        light.validate()?;
        Ok(light)
    }
}
