//! The scalar reference: [`shade_point`] and [`shade_point_split`], the model's terms at `f32`
//! for one point.

use glam::Vec3;

use super::prepare::{LightPlan, Prepared};
use super::terms::{Sums, add_light, begin, finish};
use crate::types::{Material, Scene};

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
    let (primary, secondary) = shade_point_split(scene, material, position, normal, albedo);
    primary + secondary
}

/// [`shade_point`] with the specular sum apart: `(primary, secondary)`, as OpenGL's separate
/// specular color (`GL_SEPARATE_SPECULAR_COLOR`) has it; `shade_point = primary + secondary`.
///
/// `primary = I_e + I_a ∘ M_a ∘ C_d + Σ f_att spot [I_a,l ∘ M_a ∘ C_d + I_d,l ∘ M_d ∘ C_d max(N·L, 0)]`,
/// `secondary = Σ f_att spot · gate · I_s,l ∘ M_s · spec^n`.
#[must_use]
pub fn shade_point_split(
    scene: &Scene,
    material: &Material,
    position: Vec3,
    normal: Vec3,
    albedo: Vec3,
) -> (Vec3, Vec3) {
    let pre = Prepared::new(scene, material);
    let at = begin::<f32>(&pre, position.into(), normal.into());
    let mut sums = Sums::zero();
    for light in scene.lights {
        add_light::<f32, 0>(&pre, &LightPlan::new(light, &pre), &at, None, &mut sums);
    }
    let (p, s) = finish(&pre, &at, albedo.into(), &sums);
    (p.into(), s.into())
}
