//! The scalar reference: [`shade_point`], [`shade_point_split`] and [`shade_point_with`], the
//! model's terms at `f32` for one point.

use glam::Vec3;

use super::prepare::{LightPlan, Prepared};
use super::terms::{At, Sums, add_light, begin, finish, total};
use crate::types::{Material, PointInputs, Scene};

/// Shades one surface point: the lecture's aggregate model (page 19) in OpenGL's general form,
/// linear and unclamped.
///
/// ```text
/// I = I_e + I_a ∘ M_a ∘ C_d
///   + Σ_lights f_att · spot · [ I_a,l ∘ M_a ∘ C_d + I_d,l ∘ M_d ∘ C_d · max(N·L, 0)
///                               + gate · I_s,l ∘ M_s · spec^n ]
/// ```
///
/// with `gate = (N·L > 0)`, `spec = max(N·H, 0)` (Blinn-Phong) or `max(R·V, 0)` (Phong),
/// `∘` the per-channel product, `M` the material's colors, `C_d = albedo` (pass `Vec3::ONE` for
/// none), `f_att` the light's [`crate::Attenuation`] (point lights only) and `spot` its cone
/// factor. `normal` is used as given (pass a unit normal; OpenGL does not normalize either).
/// The albedo multiplies the terms [`Scene::color_material`] says (the ambient and diffuse ones
/// by default, as above); with [`Scene::clamp_color`], `primary` and `secondary` are each
/// clamped to `[0, 1]` and so is their sum (GL's color sum).
///
/// # Accuracy
/// The scalar reference: `libm::powf` (with or without `std`), correctly rounded `sqrt` and
/// division, no fused multiply-add: the same bits for the same inputs on every target, build and
/// CPU (see the crate's accuracy section).
/// Each channel lies within `2⁻¹⁹ · S` of the model evaluated exactly (in real arithmetic,
/// from the same `f32` inputs) with every cosine (`N·L`, `N·H` or `R·V`, `-L·S`, `N·V`)
/// moved by at most `2⁻¹⁹ · max(1, |N|)` (for `N·H`, times `1 + 4/|L + V|`; for Phong's `R·V`,
/// which is `2 (N·L)(N·V) - L·V`, `3 · 2⁻¹⁹ · max(1, |N|)²`) and every distance
/// by at most `2⁻¹⁹` relative; `S` is the sum of the magnitudes of the terms added. That is: a
/// few ulps of `S`, plus whatever the model itself does with a cosine a few ulps off, which
/// only matters where it is ill-conditioned (`x^n` near `x = 1` for large `n`, near `x = 0`
/// for `n < 1`; `H` near `L + V = 0`; a window's edge; a narrow smooth spot edge, whose
/// smoothstep has slope `1.5 / (cos_inner - cos_cutoff)`). Near the model's discontinuities (the
/// gate `N·L = 0`, a hard cone edge, `N·V = 0` under two-sided lighting) the answer may be
/// either side's. `tests/reference.rs` checks exactly this statement against an `f64`
/// transcription, with the observed worst case about 11 ulps of `S` past the interval (of the
/// 32 allowed); `ACCURACY.md` has the measured errors.
///
/// Parameters are not validated here (that is [`Scene::validate`] and [`Material::validate`]);
/// invalid ones give unspecified values, never a panic.
#[must_use]
pub fn shade_point(
    scene: &Scene,
    material: &Material,
    position: Vec3,
    normal: Vec3,
    albedo: Vec3,
) -> Vec3 {
    let pre = Prepared::new(scene, material);
    let (p, s) = split(&pre, scene, position, normal, albedo, &PointInputs::NONE);
    total::<f32>(pre.clamp, p.into(), s.into()).into()
}

/// [`shade_point`] with the specular sum apart: `(primary, secondary)`, as OpenGL's separate
/// specular color (`GL_SEPARATE_SPECULAR_COLOR`) has it; `shade_point = primary + secondary`.
///
/// `primary = I_e + I_a ∘ M_a ∘ C_d + Σ f_att spot [I_a,l ∘ M_a ∘ C_d + I_d,l ∘ M_d ∘ C_d max(N·L, 0)]`,
/// `secondary = Σ f_att spot · gate · I_s,l ∘ M_s · spec^n` (with the albedo where
/// [`Scene::color_material`] puts it; each clamped with [`Scene::clamp_color`], where
/// `shade_point` is the clamped sum of the clamped parts).
#[must_use]
pub fn shade_point_split(
    scene: &Scene,
    material: &Material,
    position: Vec3,
    normal: Vec3,
    albedo: Vec3,
) -> (Vec3, Vec3) {
    let pre = Prepared::new(scene, material);
    split(&pre, scene, position, normal, albedo, &PointInputs::NONE)
}

/// [`shade_point`] with the point's optional inputs ([`PointInputs`]: ambient occlusion,
/// specular intensity and exponent, per-light visibility), as [`crate::batch::shade`] takes
/// them for many points ([`crate::batch::Surfaces`]): bit-identical to
/// [`crate::batch::shade_lanes`]`::<f32>` of the same point. With [`PointInputs::NONE`] it is
/// [`shade_point`].
///
/// Like [`shade_point`], it does not validate (that is [`PointInputs::validate`], and
/// [`crate::Shader::shade_with`] validates): values outside their ranges give unspecified
/// results, never a panic; a visibility slice shorter than the lights leaves the lights past
/// its end fully visible.
#[must_use]
pub fn shade_point_with(
    scene: &Scene,
    material: &Material,
    position: Vec3,
    normal: Vec3,
    albedo: Vec3,
    inputs: &PointInputs,
) -> Vec3 {
    let pre = Prepared::new(scene, material);
    let (p, s) = split(&pre, scene, position, normal, albedo, inputs);
    total::<f32>(pre.clamp, p.into(), s.into()).into()
}

/// `shade_point_split` from the prepared scene and a point's inputs. Inlined, so that
/// [`shade_point`] and [`shade_point_split`] (whose inputs are `NONE`) carry no code for the
/// per-point inputs (the footprint of a program that uses `shade_point` alone).
#[inline(always)]
fn split(
    pre: &Prepared,
    scene: &Scene,
    position: Vec3,
    normal: Vec3,
    albedo: Vec3,
    inputs: &PointInputs,
) -> (Vec3, Vec3) {
    let at = start(pre, position, normal, inputs);
    let mut sums = Sums::zero();
    for (i, light) in scene.lights.iter().enumerate() {
        let vis = inputs.visibility.and_then(|v| v.get(i).copied());
        add_light::<f32, 0>(pre, &LightPlan::new(light, pre), &at, vis, &mut sums);
    }
    let (p, s) = finish(pre, &at, albedo.into(), &sums);
    (p.into(), s.into())
}

/// A point's lanes (`f32`), with its optional inputs.
#[inline(always)]
pub(crate) fn start(pre: &Prepared, position: Vec3, normal: Vec3, inputs: &PointInputs) -> At<f32> {
    begin::<f32>(pre, position.into(), normal.into())
        .with_specular(inputs.specular_amount, inputs.specular_power)
        .with_occlusion(inputs.occlusion)
}
