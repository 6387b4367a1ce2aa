//! [`Shader`]: a scene and material prepared once, for callers that shade one point at a time.

use glam::Vec3;

use crate::lanes::COMPACT;
use crate::model::point::start;
use crate::model::prepare::{LightPlan, Prepared};
use crate::model::specialize::{light_kernel, specialized};
use crate::model::terms::{At, Highlight, Sums, finish, pipelined, pipelined_end, total};
use crate::types::{Error, Light, Material, PointInputs, Scene};

/// Lights a [`Shader`] prepares up front; lights past these are prepared at each call.
pub const MAX_PREPARED_LIGHTS: usize = 16;

/// A scene and a material, validated and prepared once, to shade one point at a time: what a
/// ray tracer wants at each hit.
///
/// [`crate::shade_point`] prepares the scene (the material's exponents, each light's plan) at
/// every call; a `Shader` does it in [`Shader::new`], so [`Shader::shade`] is only the model's
/// arithmetic. It also takes per-light visibility ([`Shader::shade_visible`]), the lecture's
/// semi-local shadow test done by the caller, and every other per-point input of
/// [`crate::batch::Surfaces`] ([`Shader::shade_with`]: ambient occlusion, specular intensity
/// and exponent). No allocation: the first
/// [`MAX_PREPARED_LIGHTS`] lights are prepared into a fixed array inside the `Shader`, and any
/// further ones are prepared again at each call (same results, slower), borrowing the scene's
/// light slice for that.
///
/// Results are **bit-identical** to [`crate::shade_point`] (and to
/// [`crate::batch::shade_lanes`]`::<f32>`): the same code on `f32` lanes, with `libm::powf`.
///
/// ```
/// use phong::glam::Vec3;
/// use phong::{Attenuation, Light, Material, Scene, Shader, Viewer};
///
/// let lights = [Light::point(Vec3::new(2.0, 2.0, 2.0), Vec3::ONE, Attenuation::new(1.0, 0.09, 0.032)?)];
/// let scene = Scene::new(&lights, Viewer::Local(Vec3::new(0.0, 0.0, 5.0)));
/// let material = Material::from_coefficients(Vec3::new(0.8, 0.2, 0.1), 0.1, 0.7, 0.5, 32.0);
/// let shader = Shader::new(&scene, &material)?;
/// let (p, n) = (Vec3::new(0.1, 0.2, 0.0), Vec3::Z);
/// let c = shader.shade(p, n, Vec3::ONE);
/// assert_eq!(c, phong::shade_point(&scene, &material, p, n, Vec3::ONE));
/// // The light half hidden from this point: its diffuse and specular terms halve.
/// let shadowed = shader.shade_visible(p, n, Vec3::ONE, &[0.5])?;
/// assert!(shadowed.x < c.x);
/// # Ok::<(), phong::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct Shader<'a> {
    pre: Prepared,
    lights: &'a [Light],
    plans: [LightPlan; MAX_PREPARED_LIGHTS],
    /// The lights' one key, where the uniform kernel applies.
    uniform: Option<u32>,
}

impl<'a> Shader<'a> {
    /// Validates `scene` and `material` ([`Scene::validate`], [`Material::validate`]) and
    /// prepares them.
    ///
    /// # Errors
    /// The first invalid parameter, as [`Scene::validate`] and [`Material::validate`] report it.
    pub fn new(scene: &Scene<'a>, material: &Material) -> Result<Self, Error> {
        scene.validate()?;
        material.validate()?;
        let pre = Prepared::new(scene, material);
        let mut plans = [LightPlan::OFF; MAX_PREPARED_LIGHTS];
        for (p, l) in plans.iter_mut().zip(scene.lights) {
            *p = LightPlan::new(l, &pre);
        }
        // One kind of light, all prepared, one exponent: the kernel with every test resolved
        // (as `batch`'s uniform kernels; not on targets without SIMD, where code size rules).
        let n = scene.lights.len();
        let uniform = plans
            .first()
            .map(|p| p.key)
            .filter(|&k0| plans.iter().take(n).all(|p| p.key == k0))
            .filter(|_| !COMPACT && n <= MAX_PREPARED_LIGHTS && !pre.back_exponent);
        Ok(Shader {
            pre,
            lights: scene.lights,
            plans,
            uniform,
        })
    }

    /// The color at `position` with `normal` (used as given) and per-point `albedo` (`C_d`;
    /// `Vec3::ONE` for none): the crate's equation, every light fully visible. Bit-identical to
    /// [`crate::shade_point`]`(scene, material, position, normal, albedo)`.
    #[inline]
    #[must_use]
    pub fn shade(&self, position: Vec3, normal: Vec3, albedo: Vec3) -> Vec3 {
        let (p, s) = self.run(position, normal, albedo, &PointInputs::NONE);
        self.sum(p, s)
    }

    /// [`Shader::shade`] with per-light visibility: `visibility[i]` (in `[0, 1]`, computed by
    /// the caller: a shadow ray, a shadow map) scales light `i`'s diffuse and specular terms,
    /// not its ambient term, as [`crate::batch::Surfaces::visibility`] does. With every value
    /// `1` it equals [`Shader::shade`], bit for bit.
    ///
    /// # Errors
    /// [`Error::VisibilityCount`] unless `visibility` has one value per light.
    #[inline]
    pub fn shade_visible(
        &self,
        position: Vec3,
        normal: Vec3,
        albedo: Vec3,
        visibility: &[f32],
    ) -> Result<Vec3, Error> {
        if visibility.len() != self.lights.len() {
            return Err(Error::VisibilityCount {
                expected: self.lights.len(),
                found: visibility.len(),
            });
        }
        let (p, s) = self.run(
            position,
            normal,
            albedo,
            &PointInputs::NONE.with_visibility(visibility),
        );
        Ok(self.sum(p, s))
    }

    /// [`Shader::shade`] with the point's optional inputs ([`PointInputs`]: ambient occlusion,
    /// specular intensity and exponent, per-light visibility), checked first: bit-identical to
    /// [`crate::shade_point_with`] and to [`crate::batch::shade_lanes`]`::<f32>` of the point with
    /// the same per-point data. With [`PointInputs::NONE`] it equals [`Shader::shade`].
    ///
    /// # Errors
    /// As [`PointInputs::validate`]: [`Error::PointOutOfRange`] for an occlusion outside
    /// `[0, 1]`, a negative or non-finite specular amount, a specular power outside `[0, 4096]`
    /// (NaN included); [`Error::VisibilityCount`] unless a visibility slice has one value per
    /// light.
    #[inline]
    pub fn shade_with(
        &self,
        position: Vec3,
        normal: Vec3,
        albedo: Vec3,
        inputs: &PointInputs,
    ) -> Result<Vec3, Error> {
        inputs.validate(self.lights.len())?;
        let (p, s) = self.run(position, normal, albedo, inputs);
        Ok(self.sum(p, s))
    }

    /// [`Shader::shade_with`] with the specular sum apart: `(primary, secondary)`.
    ///
    /// # Errors
    /// As [`Shader::shade_with`].
    #[inline]
    pub fn shade_split_with(
        &self,
        position: Vec3,
        normal: Vec3,
        albedo: Vec3,
        inputs: &PointInputs,
    ) -> Result<(Vec3, Vec3), Error> {
        inputs.validate(self.lights.len())?;
        Ok(self.run(position, normal, albedo, inputs))
    }

    /// [`Shader::shade`] with the specular sum apart, as [`crate::shade_point_split`]:
    /// `(primary, secondary)`.
    #[inline]
    #[must_use]
    pub fn shade_split(&self, position: Vec3, normal: Vec3, albedo: Vec3) -> (Vec3, Vec3) {
        self.run(position, normal, albedo, &PointInputs::NONE)
    }

    /// `primary + secondary`, clamped as the scene says.
    #[inline]
    fn sum(&self, p: Vec3, s: Vec3) -> Vec3 {
        total::<f32>(self.pre.clamp, p.into(), s.into()).into()
    }

    #[inline]
    fn run(
        &self,
        position: Vec3,
        normal: Vec3,
        albedo: Vec3,
        inputs: &PointInputs,
    ) -> (Vec3, Vec3) {
        let pre = &self.pre;
        let vis = inputs.visibility;
        let at = start(pre, position, normal, inputs);
        let mut sums = Sums::zero();
        // (`COMPACT` is a constant: without SIMD the specialized kernels are not compiled.)
        if let (false, Some(k), None) = (COMPACT, self.uniform, vis) {
            use crate::model::bits::{flags::FIXED, key::*};
            macro_rules! fixed {
                ($($k:expr),*) => {
                    match k {
                        $( x if x == $k => self.uniform_lights::<{ FIXED | $k }>(&at, &mut sums), )*
                        _ => self.uniform_lights::<0>(&at, &mut sums),
                    }
                };
            }
            specialized!(fixed);
            let (p, s) = finish(pre, &at, albedo.into(), &sums);
            return (p.into(), s.into());
        }
        for (i, light) in self.lights.iter().enumerate() {
            let v = vis.and_then(|v| v.get(i).copied());
            // The kernel specialized for the light's kind where there is one (as `batch`'s;
            // the same bits as the general one, with the tests resolved at compile time).
            match self.plans.get(i) {
                Some(plan) => light_kernel::<f32>(pre, plan, &at, v, &mut sums),
                None => light_kernel::<f32>(pre, &LightPlan::new(light, pre), &at, v, &mut sums),
            }
        }
        let (p, s) = finish(pre, &at, albedo.into(), &sums);
        (p.into(), s.into())
    }

    /// Every light through the kernel `K` (the lights' one key, with every test resolved),
    /// software-pipelined as `batch`'s: each light's geometry is issued before the previous
    /// light's `pow`. The same sums, bit for bit, as one light at a time.
    #[inline(always)]
    fn uniform_lights<const K: u32>(&self, at: &At<f32>, sums: &mut Sums<f32>) {
        let pre = &self.pre;
        let mut pending: Option<Highlight<f32>> = None;
        for plan in self.plans.iter().take(self.lights.len()) {
            pipelined::<f32, K, true>(pre, plan, at, None, sums, &mut pending);
        }
        pipelined_end::<f32, K>(pre, at, sums, pending);
    }
}
