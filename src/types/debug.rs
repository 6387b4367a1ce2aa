//! `Debug` of the public values as the Rust that builds them: one line (also under `{:#?}`,
//! which proptest prints failing cases with), through the public constructors, so that a
//! shrunk failure pastes into a regression test as it is.
//!
//! ```
//! use phong::glam::Vec3;
//! use phong::{Attenuation, Light, Spot};
//!
//! let l = Light::point(Vec3::new(1.0, 2.0, 0.5), Vec3::ONE, Attenuation::new(1.0, 0.09, 0.032)?)
//!     .with_spot(Spot { direction: Vec3::NEG_Z, cos_cutoff: 0.5, exponent: 8.0 });
//! assert_eq!(
//!     format!("{l:#?}"),
//!     "Light::point(Vec3::new(1.0, 2.0, 0.5), Vec3::ONE, Attenuation::new(1.0, 0.09, 0.032).unwrap())\
//!      .with_spot(Spot { direction: Vec3::NEG_Z, cos_cutoff: 0.5, exponent: 8.0 })"
//! );
//! # Ok::<(), phong::Error>(())
//! ```
//!
//! Floats are written with `f32`'s shortest round-trip form (`0.1`, `1e-7`), so the text
//! rebuilds the same bits (a NaN's payload aside: `f32::NAN`).

use core::fmt::{self, Debug, Display, Formatter};

use glam::Vec3;

use super::attenuation::{Attenuation, Kind};
use super::light::{Light, Source, Spot, SpotEdge};
use super::material::Material;
use super::scene::{ColorMaterial, Scene, Specular, Viewer};

/// An `f32` as a Rust expression: `1.0`, `-0.5`, `1e-7`, `f32::NAN`, `f32::INFINITY`.
#[derive(Clone, Copy)]
pub(crate) struct F(pub(crate) f32);

impl Display for F {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x.is_nan() {
            f.write_str("f32::NAN")
        } else if x == f32::INFINITY {
            f.write_str("f32::INFINITY")
        } else if x == f32::NEG_INFINITY {
            f.write_str("f32::NEG_INFINITY")
        } else {
            // `{:?}` of an `f32`: the shortest text that reads back as the same value, with a
            // `.0` or an exponent, so it is a float literal.
            write!(f, "{x:?}")
        }
    }
}

/// A `Vec3` as a Rust expression: `Vec3::ZERO`, `Vec3::ONE`, `Vec3::Z`, `Vec3::splat(0.2)`,
/// `Vec3::new(1.0, 2.0, 3.0)`.
#[derive(Clone, Copy)]
pub(crate) struct V(pub(crate) Vec3);

impl Display for V {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        let v = self.0;
        let named = [
            (Vec3::ZERO, "ZERO"),
            (Vec3::ONE, "ONE"),
            (Vec3::X, "X"),
            (Vec3::Y, "Y"),
            (Vec3::Z, "Z"),
            (Vec3::NEG_X, "NEG_X"),
            (Vec3::NEG_Y, "NEG_Y"),
            (Vec3::NEG_Z, "NEG_Z"),
        ];
        // Bit for bit, so that `-0.0` is not written as `0.0`.
        let bits = |a: Vec3| a.to_array().map(f32::to_bits);
        if let Some((_, name)) = named.iter().find(|(c, _)| bits(*c) == bits(v)) {
            return write!(f, "Vec3::{name}");
        }
        if v.x.to_bits() == v.y.to_bits() && v.y.to_bits() == v.z.to_bits() {
            write!(f, "Vec3::splat({})", F(v.x))
        } else {
            write!(f, "Vec3::new({}, {}, {})", F(v.x), F(v.y), F(v.z))
        }
    }
}

/// Whether `a` and `b` are the same bits (so that a field equal to its default is left out
/// only where the default rebuilds it exactly).
fn same(a: Vec3, b: Vec3) -> bool {
    a.to_array().map(f32::to_bits) == b.to_array().map(f32::to_bits)
}

impl Debug for Attenuation {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        match self.kind() {
            Kind::None => f.write_str("Attenuation::NONE"),
            Kind::Polynomial { c, max } => {
                let name = if max > 1.0 { "unclamped" } else { "new" };
                write!(
                    f,
                    "Attenuation::{name}({}, {}, {}).unwrap()",
                    F(c[0]),
                    F(c[1]),
                    F(c[2])
                )
            }
            Kind::Windowed { radius, .. } => {
                write!(f, "Attenuation::windowed({}).unwrap()", F(radius))
            }
        }
    }
}

impl Debug for Source {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        match *self {
            Source::Point(p) => write!(f, "Source::Point({})", V(p)),
            Source::Directional(d) => write!(f, "Source::Directional({})", V(d)),
        }
    }
}

impl Debug for Spot {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "Spot {{ direction: {}, cos_cutoff: {}, exponent: {} }}",
            V(self.direction),
            F(self.cos_cutoff),
            F(self.exponent)
        )
    }
}

impl Debug for SpotEdge {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        match *self {
            SpotEdge::Hard => f.write_str("SpotEdge::Hard"),
            SpotEdge::Smooth { cos_inner } => {
                write!(f, "SpotEdge::Smooth {{ cos_inner: {} }}", F(cos_inner))
            }
        }
    }
}

impl Debug for Light {
    /// `Light::point(..)` or `Light::directional(..)`, the fields those do not set as a struct
    /// update (`Light { specular: .., ..Light::point(..) }`), then `.with_ambient(..)`,
    /// `.with_spot(..)`, `.with_smooth_edge(..)`.
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        let directional = matches!(self.source, Source::Directional(_));
        let own_specular = !same(self.specular, self.diffuse);
        let own_attenuation = directional && self.attenuation != Attenuation::NONE;
        let update = own_specular || own_attenuation;
        if update {
            f.write_str("Light { ")?;
            if own_specular {
                write!(f, "specular: {}, ", V(self.specular))?;
            }
            if own_attenuation {
                write!(f, "attenuation: {:?}, ", self.attenuation)?;
            }
            f.write_str("..")?;
        }
        match self.source {
            Source::Point(p) => write!(
                f,
                "Light::point({}, {}, {:?})",
                V(p),
                V(self.diffuse),
                self.attenuation
            )?,
            Source::Directional(d) => {
                write!(f, "Light::directional({}, {})", V(d), V(self.diffuse))?;
            }
        }
        if update {
            f.write_str(" }")?;
        }
        if !same(self.ambient, Vec3::ZERO) {
            write!(f, ".with_ambient({})", V(self.ambient))?;
        }
        if let Some(spot) = self.spot {
            write!(f, ".with_spot({spot:?})")?;
        }
        if let SpotEdge::Smooth { cos_inner } = self.spot_edge {
            write!(f, ".with_smooth_edge({})", F(cos_inner))?;
        }
        Ok(())
    }
}

impl Debug for Material {
    /// `Material::GL_DEFAULT`, or a struct update of it with the fields that differ.
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        let d = Material::GL_DEFAULT;
        let colors = [
            ("emissive", self.emissive, d.emissive),
            ("ambient", self.ambient, d.ambient),
            ("diffuse", self.diffuse, d.diffuse),
            ("specular", self.specular, d.specular),
        ];
        let own_shininess = self.shininess.to_bits() != d.shininess.to_bits();
        let differ = colors.iter().filter(|c| !same(c.1, c.2)).count() + usize::from(own_shininess);
        if differ == 0 {
            return f.write_str("Material::GL_DEFAULT");
        }
        f.write_str("Material { ")?;
        let mut first = true;
        for (name, v, default) in colors {
            if !same(v, default) || differ == 5 {
                if !first {
                    f.write_str(", ")?;
                }
                write!(f, "{name}: {}", V(v))?;
                first = false;
            }
        }
        if own_shininess {
            if !first {
                f.write_str(", ")?;
            }
            write!(f, "shininess: {}", F(self.shininess))?;
        }
        if differ < 5 {
            f.write_str(", ..Material::GL_DEFAULT")?;
        }
        f.write_str(" }")
    }
}

impl Debug for Viewer {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        match *self {
            Viewer::Local(e) => write!(f, "Viewer::Local({})", V(e)),
            Viewer::Infinite(v) => write!(f, "Viewer::Infinite({})", V(v)),
        }
    }
}

impl Debug for Specular {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Specular::BlinnPhong => "Specular::BlinnPhong",
            Specular::Phong => "Specular::Phong",
            Specular::NormalizedBlinnPhong => "Specular::NormalizedBlinnPhong",
        })
    }
}

impl Debug for ColorMaterial {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ColorMaterial::Emission => "ColorMaterial::Emission",
            ColorMaterial::Ambient => "ColorMaterial::Ambient",
            ColorMaterial::Diffuse => "ColorMaterial::Diffuse",
            ColorMaterial::Specular => "ColorMaterial::Specular",
            ColorMaterial::AmbientAndDiffuse => "ColorMaterial::AmbientAndDiffuse",
        })
    }
}

/// The items of a list, `, `-separated.
pub(crate) fn list<T: Debug>(f: &mut Formatter<'_>, items: &[T]) -> fmt::Result {
    for (i, x) in items.iter().enumerate() {
        if i > 0 {
            f.write_str(", ")?;
        }
        write!(f, "{x:?}")?;
    }
    Ok(())
}

impl Debug for Scene<'_> {
    /// `Scene { lights: &[..], <the fields that differ from Scene::new's>, ..Scene::new(&[],
    /// viewer) }` (valid in a `let`: the borrowed array lives as long as the binding), or
    /// `Scene::new(&[], viewer)` alone.
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        let d = Scene::new(&[], self.viewer);
        let mut fields = 0;
        let mut sep = |f: &mut Formatter<'_>| -> fmt::Result {
            fields += 1;
            f.write_str(if fields == 1 { "Scene { " } else { ", " })
        };
        if !self.lights.is_empty() {
            sep(f)?;
            f.write_str("lights: &[")?;
            list(f, self.lights)?;
            f.write_str("]")?;
        }
        if !same(self.ambient, d.ambient) {
            sep(f)?;
            write!(f, "ambient: {}", V(self.ambient))?;
        }
        if self.specular != d.specular {
            sep(f)?;
            write!(f, "specular: {:?}", self.specular)?;
        }
        if self.two_sided {
            sep(f)?;
            f.write_str("two_sided: true")?;
        }
        if let Some(back) = &self.back {
            sep(f)?;
            write!(f, "back: Some({back:?})")?;
        }
        if self.color_material != d.color_material {
            sep(f)?;
            write!(f, "color_material: {:?}", self.color_material)?;
        }
        if self.clamp_color {
            sep(f)?;
            f.write_str("clamp_color: true")?;
        }
        let new = format_args!("Scene::new(&[], {:?})", self.viewer);
        if fields == 0 {
            write!(f, "{new}")
        } else {
            write!(f, ", ..{new} }}")
        }
    }
}
