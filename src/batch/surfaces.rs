//! [`Surfaces`]: the points a batch shades, as structure-of-arrays slices, and their checks.

use crate::lanes::exponent::MAX_EXPONENT;
use crate::types::checks::same_length;
use crate::types::{Error, Material, Scene};

/// Surface points as structure-of-arrays slices, all of the same length `len = position[0].len()`.
///
/// Build them with [`Surfaces::new`] and the builders ([`Surfaces::with_albedo`],
/// [`Surfaces::with_visibility`], [`Surfaces::with_occlusion`], [`Surfaces::with_specular`], ...)
/// or `..Surfaces::new(..)`: a struct literal that names every field breaks when a field is added.
///
/// ```
/// use phong::batch::Surfaces;
///
/// let (p, n) = ([0.0f32; 4], [1.0f32; 4]);
/// let (albedo, ao) = ([0.5f32; 4], [1.0f32, 0.5, 0.25, 0.0]);
/// let s = Surfaces::new([&p, &p, &p], [&p, &p, &n])
///     .with_albedo([&albedo, &albedo, &albedo])
///     .with_occlusion(&ao);
/// assert_eq!(s.validate(0), Ok(4));
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Surfaces<'a> {
    /// Positions `p`: `[x, y, z]`.
    pub position: [&'a [f32]; 3],
    /// Normals `N` (used as given: pass unit normals): `[x, y, z]`.
    pub normal: [&'a [f32]; 3],
    /// Per-point albedo `C_d`, multiplying the material colors [`crate::Scene::color_material`]
    /// says (by default the ambient and diffuse ones): `[r, g, b]`; `None` is white.
    pub albedo: Option<[&'a [f32]; 3]>,
    /// Per-light, per-point visibility in `[0, 1]` (the lecture's semi-local shadow test,
    /// computed by the caller): one slice per light, in the order of [`Scene::lights`]; it scales
    /// that light's diffuse and specular terms (not its ambient term). `None` is fully visible.
    pub visibility: Option<&'a [&'a [f32]]>,
    /// Per-point specular intensity `a >= 0` (a G-buffer's specular amount, as ISPC's
    /// `specularAmount`): the point's specular term is `a · (S ∘ Σ ...)`. `None` is 1.
    pub specular_amount: Option<&'a [f32]>,
    /// Per-point specular exponent `n` in `[0, 4096]` ([`crate::pow::MAX_EXPONENT`]; a G-buffer's
    /// specular power, ISPC's `specularPower`): it replaces the material's shininess (front and
    /// back) at that point, also in [`crate::Specular::NormalizedBlinnPhong`]'s `(n + 8)/(8π)`.
    /// `None` is the material's. A per-point exponent takes the general `pow` on every lane
    /// (`2^(n·log2 x)`, with its bound and no subnormals: [`crate::pow`]); a uniform one keeps
    /// its fast path (squaring for integers).
    pub specular_power: Option<&'a [f32]>,
    /// Per-point ambient occlusion in `[0, 1]` (a deferred renderer's SSAO or baked AO): it
    /// multiplies every ambient term of the point, the global one and each light's,
    /// `(I_a + Σ f_att spot I_a,l) · occlusion ∘ M_a`, and nothing else. `None` is 1.
    pub occlusion: Option<&'a [f32]>,
}

impl<'a> Surfaces<'a> {
    /// Points with these positions and normals, white albedo, fully visible.
    #[must_use]
    pub fn new(position: [&'a [f32]; 3], normal: [&'a [f32]; 3]) -> Self {
        Surfaces {
            position,
            normal,
            albedo: None,
            visibility: None,
            specular_amount: None,
            specular_power: None,
            occlusion: None,
        }
    }

    /// The same points with per-point albedo ([`Surfaces::albedo`]).
    #[must_use]
    pub fn with_albedo(self, albedo: [&'a [f32]; 3]) -> Self {
        Surfaces {
            albedo: Some(albedo),
            ..self
        }
    }

    /// The same points with per-light visibility ([`Surfaces::visibility`]: one slice per
    /// light).
    #[must_use]
    pub fn with_visibility(self, visibility: &'a [&'a [f32]]) -> Self {
        Surfaces {
            visibility: Some(visibility),
            ..self
        }
    }

    /// The same points with per-point ambient occlusion ([`Surfaces::occlusion`]). Its length
    /// and values (`[0, 1]`) are checked when the points are shaded ([`Surfaces::validate`]).
    #[must_use]
    pub fn with_occlusion(self, occlusion: &'a [f32]) -> Self {
        Surfaces {
            occlusion: Some(occlusion),
            ..self
        }
    }

    /// The same points with per-point specular intensity alone ([`Surfaces::specular_amount`]).
    #[must_use]
    pub fn with_specular_amount(self, amount: &'a [f32]) -> Self {
        Surfaces {
            specular_amount: Some(amount),
            ..self
        }
    }

    /// The same points with a per-point specular exponent alone ([`Surfaces::specular_power`]).
    #[must_use]
    pub fn with_specular_power(self, power: &'a [f32]) -> Self {
        Surfaces {
            specular_power: Some(power),
            ..self
        }
    }

    /// The same points with per-point specular intensity `amount` and exponent `power`
    /// ([`Surfaces::specular_amount`], [`Surfaces::specular_power`]; set either field alone for
    /// one of them). Their lengths and values are checked when the points are shaded
    /// ([`Surfaces::validate`]).
    #[must_use]
    pub fn with_specular(self, amount: &'a [f32], power: &'a [f32]) -> Self {
        Surfaces {
            specular_amount: Some(amount),
            specular_power: Some(power),
            ..self
        }
    }

    /// The number of points, `position[0].len()`.
    #[must_use]
    pub fn len(&self) -> usize {
        self.position[0].len()
    }

    /// Whether there are no points.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Checks that every slice has the same length, that `visibility` has one slice per
    /// light, each of that length, and the per-point values that have a range: every
    /// `specular_amount` finite and `>= 0`, every `specular_power` in `[0, 4096]`
    /// ([`crate::pow::MAX_EXPONENT`]), every `occlusion` in `[0, 1]` (NaN rejected). Returns the
    /// length.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] naming the first slice whose length differs from the one most
    /// of the others share (so a short `position[0]` is blamed, not the slices that agree), or
    /// [`Error::VisibilityCount`], or [`Error::VisibilityLength`] naming the light, or
    /// [`Error::PointOutOfRange`] naming the slice and the first bad value (the specular
    /// amounts, then the powers, then the occlusion).
    pub fn validate(&self, lights: usize) -> Result<usize, Error> {
        let n = self.validate_lengths(lights)?;
        let amount = (self.specular_amount, "specular_amount", f32::MAX);
        let power = (self.specular_power, "specular_power", MAX_EXPONENT);
        let occlusion = (self.occlusion, "occlusion", 1.0);
        for (values, slice, max) in [amount, power, occlusion] {
            let values = values.unwrap_or(&[]);
            // `contains` is false for NaN.
            let bad = values.iter().position(|x| !(0.0..=max).contains(x));
            if let Some((index, &value)) = bad.and_then(|i| Some((i, values.get(i)?))) {
                return Err(Error::PointOutOfRange {
                    slice,
                    index,
                    value,
                    min: 0.0,
                    max,
                });
            }
        }
        Ok(n)
    }

    /// The length checks of [`Surfaces::validate`].
    fn validate_lengths(&self, lights: usize) -> Result<usize, Error> {
        let [p0, p1, p2] = self.position.map(<[f32]>::len);
        let [n0, n1, n2] = self.normal.map(<[f32]>::len);
        let geometry = [
            ("position[0]", p0),
            ("position[1]", p1),
            ("position[2]", p2),
            ("normal[0]", n0),
            ("normal[1]", n1),
            ("normal[2]", n2),
        ];
        // The slices that are there vote (an absent optional one has no say).
        let mut all = [("", 0usize); 12];
        let optional = [
            self.albedo.map(|a| ("albedo[0]", a[0].len())),
            self.albedo.map(|a| ("albedo[1]", a[1].len())),
            self.albedo.map(|a| ("albedo[2]", a[2].len())),
            self.specular_amount.map(|a| ("specular_amount", a.len())),
            self.specular_power.map(|a| ("specular_power", a.len())),
            self.occlusion.map(|a| ("occlusion", a.len())),
        ];
        let mut k = 0;
        for p in geometry.into_iter().map(Some).chain(optional).flatten() {
            if let Some(slot) = all.get_mut(k) {
                *slot = p;
                k += 1;
            }
        }
        // The present ones, in order: `k` of them.
        let n = same_length(all.get(..k).unwrap_or(&[]))?;
        if let Some(v) = self.visibility {
            if v.len() != lights {
                return Err(Error::VisibilityCount {
                    expected: lights,
                    found: v.len(),
                });
            }
            for (light, s) in v.iter().enumerate() {
                if s.len() != n {
                    return Err(Error::VisibilityLength {
                        light,
                        expected: n,
                        found: s.len(),
                    });
                }
            }
        }
        Ok(n)
    }

    /// Checks that every normal is of unit length within `tolerance` (`| |N| - 1 | <=
    /// tolerance`), for harnesses and debug builds: the kernels use normals as given (as OpenGL
    /// does without `GL_NORMALIZE`), so a normal of length 2 quietly shades wrong (its cosines
    /// double, and `pow` raises them above 1). A pass over the normals, which the kernels never
    /// make themselves; it never panics. In debug builds of your own code:
    ///
    /// ```
    /// # use phong::batch::Surfaces;
    /// # let (p, n) = ([0.0f32; 2], [0.0f32, 0.6]);
    /// # let z = [1.0f32, 0.8];
    /// let surfaces = Surfaces::new([&p, &p, &p], [&n, &p, &z]);
    /// debug_assert_eq!(surfaces.check_unit_normals(1e-4), Ok(()));
    /// // For one normal (shade_point), glam has `Vec3::is_normalized`.
    /// ```
    ///
    /// # Errors
    /// [`Error::NotUnitNormal`] for the first normal that is not (a NaN length included), or
    /// [`Error::LengthMismatch`] if the normal slices differ in length.
    pub fn check_unit_normals(&self, tolerance: f32) -> Result<(), Error> {
        let [x, y, z] = self.normal;
        same_length(&[
            ("normal[0]", x.len()),
            ("normal[1]", y.len()),
            ("normal[2]", z.len()),
        ])?;
        for (index, ((&x, &y), &z)) in x.iter().zip(y).zip(z).enumerate() {
            let length = glam::Vec3::new(x, y, z).length();
            let unit = (length - 1.0).abs() <= tolerance; // false for a NaN length
            if !unit {
                return Err(Error::NotUnitNormal { index, length });
            }
        }
        Ok(())
    }
}

/// The checks of every entry point that shades `surfaces` with `scene` and `material`, in their
/// order: the scene, the material, then the points ([`Surfaces::validate`]). Returns the number
/// of points.
pub(crate) fn check(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
) -> Result<usize, Error> {
    scene.validate()?;
    material.validate()?;
    surfaces.validate(scene.lights.len())
}
