//! Distance attenuation `f_att(d)` (lecture page 18), OpenGL's unclamped form, and two falloffs
//! past the lecture: coefficients for a range, and a windowed inverse square.

use super::checks::{in_range, non_negative};
use super::error::{Error, Param};
use super::float;
use crate::lanes::Lane;

/// How a point light's intensity falls off with the distance `d` to the surface point.
///
/// **Porting OpenGL or GLSL?** [`Attenuation::new`] is the lecture's *clamped* form,
/// `min(1 / (c1 + c2 d + c3 d²), 1)`; OpenGL's `GL_CONSTANT/LINEAR/QUADRATIC_ATTENUATION` (and
/// the usual GLSL `1.0 / (kc + kl * d + kq * d * d)`) is [`Attenuation::unclamped`]. They differ
/// wherever the denominator is below 1 (a light closer than its falloff).
///
/// Valid by construction: every constructor checks its coefficients. Applies to
/// [`crate::Source::Point`] lights only; directional lights are never attenuated.
///
/// | kind | `factor(d)` | source |
/// | --- | --- | --- |
/// | [`Attenuation::new`] | `min(1 / (c1 + c2 d + c3 d²), 1)` | lecture page 18 |
/// | [`Attenuation::unclamped`] | `1 / (c1 + c2 d + c3 d²)` | OpenGL 2.1 §2.14.1 |
/// | [`Attenuation::NONE`] | `1` | |
/// | [`Attenuation::for_range`] | `min(1 / (1 + c2 d + c3 d²), 1)`, `c2`, `c3` from a table | Ogre3D wiki table |
/// | [`Attenuation::windowed`] | `saturate(1 - (d/r)⁴)² / (d² + 1)` | Karis, *Real Shading in Unreal Engine 4*, 2013 |
#[derive(Clone, Copy, PartialEq)]
pub struct Attenuation {
    kind: Kind,
}

/// The kinds of [`Attenuation`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Kind {
    /// `1`.
    None,
    /// `min(1 / (c[0] + c[1] d + c[2] d²), max)`: `max = 1` (lecture) or `f32::MAX` (GL; the cap only
    /// keeps a vanishing denominator from making `0 · ∞ = NaN`).
    Polynomial { c: [f32; 3], max: f32 },
    /// `max(1 - (d · inv_radius)⁴, 0)² / (d² + 1)`.
    Windowed { radius: f32, inv_radius: f32 },
}

/// `1 + 2⁻²⁰`: the padding of a window's radius (the `f32` window is zero from `d >= r (1 +
/// 2⁻²²)` on; the rest is margin).
pub(crate) const WINDOW_PAD: f32 = 1.0 + 1.0 / 1_048_576.0;

/// The widely used range table (Ogre3D wiki, "Point Light Attenuation", reproduced by
/// learnopengl.com): range, linear `c2`, quadratic `c3`; the constant term is always 1.
const RANGE_TABLE: [[f32; 3]; 12] = [
    [7.0, 0.7, 1.8],
    [13.0, 0.35, 0.44],
    [20.0, 0.22, 0.20],
    [32.0, 0.14, 0.07],
    [50.0, 0.09, 0.032],
    [65.0, 0.07, 0.017],
    [100.0, 0.045, 0.0075],
    [160.0, 0.027, 0.0028],
    [200.0, 0.022, 0.0019],
    [325.0, 0.014, 0.0007],
    [600.0, 0.007, 0.0002],
    [3250.0, 0.0014, 0.000007],
];

/// The last segment of [`RANGE_TABLE`], which extends it beyond its last row.
const LAST_SEGMENT: (&[f32; 3], &[f32; 3]) = (&RANGE_TABLE[10], &RANGE_TABLE[11]);

impl Attenuation {
    /// No attenuation: `factor(d) = 1` for every `d`.
    pub const NONE: Attenuation = Attenuation { kind: Kind::None };

    /// The lecture's `f_att(d) = min(1 / (c1 + c2 d + c3 d²), 1)` (page 18): `c1` keeps close lights
    /// from blowing up, `c2` models linear falloff, `c3` quadratic. Clamped to 1, unlike
    /// OpenGL's attenuation, which is [`Attenuation::unclamped`].
    ///
    /// # Errors
    /// [`Error::NotFinite`] or [`Error::Negative`] for a coefficient that is not finite and `>= 0`;
    /// [`Error::ZeroAttenuation`] if all three are zero.
    pub fn new(c1: f32, c2: f32, c3: f32) -> Result<Attenuation, Error> {
        Self::polynomial(c1, c2, c3, 1.0)
    }

    /// OpenGL's `1 / (k0 + k1 d + k2 d²)`, **not** clamped to 1 (OpenGL 2.1 §2.14.1), so a light
    /// closer than its falloff makes a surface brighter than the light's color. Where the
    /// denominator is zero (`c1 = 0` at `d = 0`) the factor is `f32::MAX`, not `∞`, so a zero color
    /// still contributes `0` rather than NaN.
    ///
    /// # Errors
    /// As [`Attenuation::new`].
    pub fn unclamped(c1: f32, c2: f32, c3: f32) -> Result<Attenuation, Error> {
        Self::polynomial(c1, c2, c3, f32::MAX)
    }

    fn polynomial(c1: f32, c2: f32, c3: f32, max: f32) -> Result<Attenuation, Error> {
        // `+ 0.0` turns an accepted `-0.0` into `+0.0`, so `1 / (c1 + ...)` is never `-∞`.
        let c = [
            non_negative(c1, Param::new("attenuation.c1"))? + 0.0,
            non_negative(c2, Param::new("attenuation.c2"))? + 0.0,
            non_negative(c3, Param::new("attenuation.c3"))? + 0.0,
        ];
        if c == [0.0; 3] {
            return Err(Error::ZeroAttenuation);
        }
        Ok(Attenuation {
            kind: Kind::Polynomial { c, max },
        })
    }

    /// Coefficients for a light that should reach about `range` units: `c1 = 1` and `c2`, `c3`
    /// from the widely used table (range 7 → `(1, 0.7, 1.8)`, 50 → `(1, 0.09, 0.032)`, 3250 →
    /// `(1, 0.0014, 0.000007)`; Ogre3D wiki, reproduced by learnopengl.com), clamped as
    /// [`Attenuation::new`]. Between rows `c2` and `c3` are interpolated linearly in
    /// `log(range)`-`log(c)` (the table follows power laws, `c2 ≈ 4.5 / range`,
    /// `c3 ≈ 75 / range²`), so table rows are reproduced exactly; below 7 and above 3250 the end
    /// segments' power laws extend the table.
    ///
    /// # Errors
    /// [`Error::NotFinite`] or [`Error::OutOfRange`] unless `range` is finite and `> 0`
    /// (`[f32::MIN_POSITIVE, f32::MAX]`).
    pub fn for_range(range: f32) -> Result<Attenuation, Error> {
        let range = in_range(
            range,
            f32::MIN_POSITIVE,
            f32::MAX,
            Param::new("attenuation.range"),
        )?;
        // The table's segment (a, b) with range <= b's range, or the last one beyond it.
        let (a, b) = RANGE_TABLE
            .iter()
            .zip(RANGE_TABLE.iter().skip(1))
            .find(|(_, b)| range <= b[0])
            .unwrap_or(LAST_SEGMENT);
        let t = (float::ln(range) - float::ln(a[0])) / (float::ln(b[0]) - float::ln(a[0]));
        // Extrapolating far below the table can overflow: cap at f32::MAX (the factor is then
        // about 0 for any d > 0, which is what a light of such a tiny range does).
        let lerp_log = |x: f32, y: f32| {
            let ln_x = float::ln(x);
            float::exp(ln_x + t * (float::ln(y) - ln_x)).min(f32::MAX)
        };
        let (c2, c3) = if range == a[0] {
            (a[1], a[2])
        } else if range == b[0] {
            (b[1], b[2])
        } else {
            (lerp_log(a[1], b[1]), lerp_log(a[2], b[2]))
        };
        // c1 = 1 > 0, and c2, c3 are finite and positive for any finite positive range (or
        // underflow to 0 for ranges near f32::MAX, which the check accepts).
        Self::new(1.0, c2, c3)
    }

    /// A windowed inverse-square falloff that reaches exactly zero at `radius`:
    /// `saturate(1 - (d/r)⁴)² / (d² + 1)` (Karis, *Real Shading in Unreal Engine 4*, SIGGRAPH 2013
    /// course notes, eq. 9). Equal to 1 at `d = 0`, smooth, and 0 for `d >= r`.
    ///
    /// # Errors
    /// [`Error::NotFinite`] or [`Error::OutOfRange`] unless `radius` is finite and at least
    /// `4 · f32::MIN_POSITIVE` (so that `1/radius` is finite).
    pub fn windowed(radius: f32) -> Result<Attenuation, Error> {
        let r = in_range(
            radius,
            f32::MIN_POSITIVE * 4.0,
            f32::MAX,
            Param::new("attenuation.radius"),
        )?;
        Ok(Attenuation {
            kind: Kind::Windowed {
                radius: r,
                inv_radius: 1.0 / r,
            },
        })
    }

    /// `[c1, c2, c3]` for the polynomial kinds ([`Attenuation::new`], [`Attenuation::unclamped`],
    /// [`Attenuation::for_range`]), `None` otherwise.
    #[must_use]
    pub fn coefficients(&self) -> Option<[f32; 3]> {
        match self.kind {
            Kind::Polynomial { c, .. } => Some(c),
            _ => None,
        }
    }

    /// The radius `r` of [`Attenuation::windowed`], `None` for the other kinds.
    #[must_use]
    pub fn radius(&self) -> Option<f32> {
        match self.kind {
            Kind::Windowed { radius, .. } => Some(radius),
            _ => None,
        }
    }

    /// Whether the factor is clamped to at most 1 (every kind but [`Attenuation::unclamped`]).
    #[must_use]
    pub fn is_clamped(&self) -> bool {
        !matches!(self.kind, Kind::Polynomial { max, .. } if max > 1.0)
    }

    pub(crate) fn kind(&self) -> Kind {
        self.kind
    }

    /// The distance from which a windowed falloff's `f32` factor is exactly zero, padded for
    /// rounding: `radius · (1 + 2⁻²⁰)` (capped at `f32::MAX`), `None` for the other kinds. What
    /// culling ([`crate::cull::reach`]) and the kernels' skip of an out-of-reach light take.
    #[inline]
    pub(crate) fn reach(&self) -> Option<f32> {
        self.radius().map(|r| (r * WINDOW_PAD).min(f32::MAX))
    }

    /// `f_att(d)` for a distance `d >= 0` (see the table on [`Attenuation`]).
    ///
    /// In `[0, 1]` for every clamped kind, never increasing with `d` (rounding is monotone, so this
    /// holds for the computed values too), and `0` only where the exact value is below `f32`'s
    /// range (`1/(c1 + c2 d + c3 d²)` under about `2⁻¹²⁸`), or where Horner's inner sum
    /// `c2 + d c3` overflows though the whole denominator would not (coefficients near
    /// `f32::MAX`, below `d = 1`), or, for
    /// [`Attenuation::windowed`], at and past the radius (from about `r (1 - 2⁻²²)` on, by
    /// rounding). Unspecified for negative or non-finite `d`.
    #[inline]
    #[must_use]
    pub fn factor(&self, d: f32) -> f32 {
        self.factor_lanes(d)
    }

    /// [`Attenuation::factor`] for every lane of `d`: the code every lane type and the scalar path
    /// share, so the results are bit-identical.
    #[inline(always)]
    #[must_use]
    pub fn factor_lanes<T: Lane>(&self, d: T) -> T {
        self.kind.factor(d)
    }
}

impl Kind {
    /// The factor at distance `d` (see [`Attenuation`]).
    #[inline(always)]
    pub(crate) fn factor<T: Lane>(self, d: T) -> T {
        match self {
            Kind::None => T::splat(1.0),
            Kind::Polynomial { c, max } => polynomial(c, max, d),
            Kind::Windowed { inv_radius, .. } => windowed(inv_radius, d),
        }
    }
}

/// `min(1 / (c[0] + c[1] d + c[2] d²), max)`, by Horner's rule: `c1 + d (c2 + d c3)`. (Term by
/// term would overflow `d²` for distances past `2⁶⁴` and make `0 · ∞ = NaN` where `c3 = 0`;
/// Horner's inner sum overflows only for coefficients near `f32::MAX`.)
#[inline(always)]
pub(crate) fn polynomial<T: Lane>(c: [f32; 3], max: f32, d: T) -> T {
    let q = d.mul_add(d.mul_add(T::splat(c[2]), T::splat(c[1])), T::splat(c[0]));
    (T::splat(1.0) / q).min(T::splat(max))
}

/// `max(1 - (d · inv_radius)⁴, 0)² / (d² + 1)`.
#[inline(always)]
pub(crate) fn windowed<T: Lane>(inv_radius: f32, d: T) -> T {
    let u = d * T::splat(inv_radius);
    let u2 = u * u;
    let w = (T::splat(1.0) - u2 * u2).max(T::splat(0.0));
    w * w / d.mul_add(d, T::splat(1.0))
}
