//! The inputs every part of the program shares: opaque numbers, vectors and output buffers, the
//! scene (lights of every kind, a material, a two-sided scene), and batches of points with
//! albedo and visibility, all behind `black_box`.

use core::hint::black_box;

use phong::batch::Surfaces;
use phong::glam::Vec3;
use phong::{Attenuation, Light, Material, Scene, Source, Specular, Spot, SpotEdge, Viewer};

/// An opaque `f32`.
#[inline(always)]
pub fn f(x: f32) -> f32 {
    black_box(x)
}

/// An opaque `Vec3`.
#[inline(always)]
pub fn v(x: f32, y: f32, z: f32) -> Vec3 {
    black_box(Vec3::new(x, y, z))
}

/// Keeps a result alive.
#[inline(always)]
pub fn sink<T>(x: T) {
    black_box(x);
}

/// A surface point, opaque: `(position, normal, albedo)`.
#[inline(always)]
pub fn point() -> (Vec3, Vec3, Vec3) {
    (v(0.1, 0.2, 0.3), v(0.0, 0.0, 1.0), v(1.0, 1.0, 1.0))
}

/// Three output channels as slices the optimizer cannot see into (nor see the length of).
#[inline(always)]
pub fn opaque3<const N: usize>(o: &mut [[f32; N]; 3]) -> [&mut [f32]; 3] {
    let [x, y, z] = o;
    [
        black_box(&mut x[..]),
        black_box(&mut y[..]),
        black_box(&mut z[..]),
    ]
}

/// Lights of every kind: polynomial attenuation, directional with ambient, a smooth-edged
/// spot, windowed attenuation with a hard-edged spot.
pub fn lights() -> [Light; 4] {
    let att = Attenuation::new(f(1.0), f(0.1), f(0.01)).unwrap_or(Attenuation::NONE);
    let spot = Spot::from_degrees(v(0.0, -1.0, 0.0), f(30.0), f(8.0)).unwrap_or(Spot {
        direction: Vec3::NEG_Y,
        cos_cutoff: 0.5,
        exponent: 1.0,
    });
    black_box([
        Light::point(v(1.0, 2.0, 3.0), v(1.0, 1.0, 1.0), att),
        Light::directional(v(0.0, 1.0, 1.0), v(0.5, 0.5, 0.5)).with_ambient(v(0.1, 0.1, 0.1)),
        Light::point(v(0.0, 4.0, 0.0), v(1.0, 0.9, 0.8), Attenuation::NONE)
            .with_spot(spot)
            .with_smooth_edge(f(0.95)),
        Light {
            source: Source::Point(v(-2.0, 1.0, 0.0)),
            ambient: v(0.0, 0.0, 0.0),
            diffuse: v(0.3, 0.3, 0.3),
            specular: v(0.3, 0.3, 0.3),
            attenuation: Attenuation::windowed(f(10.0)).unwrap_or(Attenuation::NONE),
            spot: Some(spot),
            spot_edge: SpotEdge::Hard,
        },
    ])
}

/// 70 windowed point lights in a row: more than a tile's list holds (several passes).
pub fn many_windowed() -> [Light; 70] {
    let windowed = Attenuation::windowed(f(0.5)).unwrap_or(Attenuation::NONE);
    let mut many = [lights()[0]; 70];
    for (i, l) in many.iter_mut().enumerate() {
        *l = Light::point(v(i as f32 * 0.1, 0.0, -1.0), v(1.0, 1.0, 1.0), windowed);
    }
    black_box(many)
}

/// An opaque material.
pub fn material() -> Material {
    black_box(Material::from_coefficients(
        v(0.8, 0.2, 0.1),
        f(0.1),
        f(0.7),
        f(0.5),
        f(32.0),
    ))
}

/// A scene of `lights` whose viewer, specular model and sides the optimizer cannot see: every
/// kind stays possible.
pub fn scene<'a>(lights: &'a [Light]) -> Scene<'a> {
    let viewer = if black_box(true) {
        Viewer::Local(v(0.0, 0.0, 5.0))
    } else {
        Viewer::Infinite(v(0.0, 0.0, 1.0))
    };
    let specular = match black_box(0u8) {
        0 => Specular::BlinnPhong,
        1 => Specular::Phong,
        _ => Specular::NormalizedBlinnPhong,
    };
    black_box(Scene {
        ambient: v(0.05, 0.05, 0.05),
        specular,
        two_sided: black_box(true),
        back: Some(Material::GL_DEFAULT),
        ..Scene::new(lights, viewer)
    })
}

/// Nine input channels of `N` points, cut to a length the optimizer cannot see: positions
/// (0-2), normals (3-5, also the albedo), a visibility row (6), and per-point specular
/// intensity and exponent (7, 8).
pub struct Channels<const N: usize> {
    data: [[f32; N]; 9],
    n: usize,
}

impl<const N: usize> Channels<N> {
    /// Every value `0.25`, behind `black_box`.
    pub fn new() -> Self {
        Channels {
            data: black_box([[0.25f32; N]; 9]),
            n: black_box(N).min(N),
        }
    }

    /// Channel `k` (modulo 9), opaque.
    pub fn s(&self, k: usize) -> &[f32] {
        black_box(self.data[k % 9].get(..self.n).unwrap_or(&[]))
    }
}

/// For each of `counts` (opaque, at most `K`): a scene of the first `count` of `lights`, and
/// surfaces with albedo and visibility for that many lights (each behind an opaque flag, so
/// the kernels without them stay possible), over the points of `ch`; `f` gets the scene and
/// the surfaces.
pub fn with_scenes<const N: usize, const K: usize>(
    lights: &[Light; K],
    counts: [usize; 2],
    ch: &Channels<N>,
    mut f: impl FnMut(&Scene, &Surfaces),
) {
    let vis_all = [ch.s(6); K];
    for count in counts.map(|c| black_box(c).min(K)) {
        let lights = lights.get(..count).unwrap_or(&[]);
        let scene = scene(lights);
        let vis: &[&[f32]] = black_box(vis_all.get(..count).unwrap_or(&[]));
        let surf = Surfaces {
            albedo: if black_box(true) {
                Some([ch.s(3), ch.s(4), ch.s(5)])
            } else {
                None
            },
            visibility: if black_box(true) { Some(vis) } else { None },
            ..Surfaces::new([ch.s(0), ch.s(1), ch.s(2)], [ch.s(3), ch.s(4), ch.s(5)])
        };
        f(&scene, &surf);
    }
}
