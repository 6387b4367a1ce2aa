//! The footprint programs of `ci/nopanic.sh`'s size table (features `size-point`, `size-api`).

use core::hint::black_box;

use phong::batch::{self, Surfaces};
use phong::glam::{Mat3, Vec3};
use phong::{Attenuation, Light, Material, NormalMatrix, Scene, Specular, Spot, Viewer};

use crate::inputs::{f, lights, material, scene, sink, v};
use crate::scalar::reflect_and_half_vector;

/// The footprint programs of `ci/nopanic.sh`'s size table. `size-point`: what a renderer that
/// shades one point at a time links (`shade_point`, with attenuation, `reflect` and
/// `half_vector`). `size-api`: the whole public API a firmware would use (`reflect`,
/// `half_vector`, the attenuation constructors and factor, `NormalMatrix`, `shade_point`,
/// `batch::shade`, `batch::transform_normals`).
pub fn size_probe() {
    #[cfg(feature = "size-api")]
    let lights = lights();
    // Only `shade_point`'s code, for lights of every kind (polynomial and windowed attenuation,
    // hard and smooth spot edges, directional), from numbers the optimizer cannot see (read
    // through an opaque reference, as a firmware reads its scene from memory).
    #[cfg(not(feature = "size-api"))]
    let lights = {
        static K: [f32; 16] = [
            1.0, 0.1, 0.01, 1.0, 2.0, 3.0, 1.0, 0.9, 0.8, 0.0, -1.0, 0.0, 0.5, 0.0, 1.0, 1.0,
        ];
        let k: &[f32; 16] = black_box(&K);
        let at = |i: usize| Vec3::new(k[i], k[i + 1], k[i + 2]);
        let att = Attenuation::new(k[0], k[1], k[2]).unwrap_or(Attenuation::NONE);
        let spot = Spot {
            direction: at(9),
            cos_cutoff: k[12],
            exponent: k[15],
        };
        let window = Attenuation::windowed(k[3]).unwrap_or(Attenuation::NONE);
        [
            Light::point(at(3), at(6), att).with_spot(spot),
            Light::point(at(6), at(3), window)
                .with_spot(spot)
                .with_smooth_edge(k[13]),
            Light::directional(at(12), at(6)),
        ]
    };
    #[cfg(feature = "size-api")]
    let (scene, m) = (scene(&lights), material());
    #[cfg(not(feature = "size-api"))]
    let (scene, m) = {
        // Every kind of scene stays possible: the viewer, the specular model, the sides and
        // the back material come from opaque numbers too.
        let k: &[f32; 4] = black_box(&[0.0, 0.1, 0.7, 32.0]);
        let m = Material::from_coefficients(Vec3::ONE, k[1], k[2], k[1], k[3]);
        let viewer = if k[0] > 0.5 {
            Viewer::Infinite(Vec3::Z)
        } else {
            Viewer::Local(Vec3::new(k[0], k[1], k[3]))
        };
        let specular = match k[0] as u8 {
            0 => Specular::BlinnPhong,
            1 => Specular::Phong,
            _ => Specular::NormalizedBlinnPhong,
        };
        let scene = Scene {
            ambient: Vec3::splat(k[1]),
            specular,
            two_sided: k[0] < 0.5,
            back: if k[0] < 0.25 { Some(m) } else { None },
            ..Scene::new(&lights, viewer)
        };
        (scene, m)
    };
    // Through a pointer: `shade_point` is then a symbol of its own in the size report.
    type Point = fn(&Scene, &Material, Vec3, Vec3, Vec3) -> Vec3;
    let point: Point = black_box(phong::shade_point);
    sink(point(
        &scene,
        &m,
        v(0.1, 0.2, 0.3),
        v(0.0, 0.0, 1.0),
        v(1.0, 1.0, 1.0),
    ));
    reflect_and_half_vector();
    #[cfg(feature = "size-api")]
    {
        attenuation_scalar();
        let mat = black_box(Mat3::from_cols(
            v(1.0, 0.0, 0.0),
            v(1.0, 1.0, 0.0),
            v(0.0, 0.0, 2.0),
        ));
        let data = black_box([[0.25f32; 41]; 6]);
        let n = black_box(41usize).min(41);
        let s = |k: usize| -> &[f32] { black_box(data[k % 6].get(..n).unwrap_or(&[])) };
        let surf = Surfaces::new([s(0), s(1), s(2)], [s(3), s(4), s(5)]);
        let mut o = [[0.0f32; 41]; 3];
        let [x, y, z] = &mut o;
        let (x, y, z) = (
            black_box(&mut x[..]),
            black_box(&mut y[..]),
            black_box(&mut z[..]),
        );
        sink(batch::shade(&scene, &m, &surf, [&mut *x, &mut *y, &mut *z]));
        if let Ok(sh) = phong::Shader::new(&scene, &m) {
            let (p, q, a) = (v(0.1, 0.2, 0.3), v(0.0, 0.0, 1.0), v(1.0, 1.0, 1.0));
            sink(sh.shade(p, q, a));
            sink(sh.shade_split(p, q, a));
            sink(sh.shade_visible(p, q, a, black_box(&data[0][..3])));
        }
        if let Ok(nm) = NormalMatrix::from_mat3(mat) {
            sink(nm.transform(v(0.0, 1.0, 0.0)));
            sink(batch::transform_normals(&nm, [x, y, z]));
        }
        sink(o);
    }
}

/// The attenuation constructors and the scalar factor (the size table's API program).
#[cfg(feature = "size-api")]
pub fn attenuation_scalar() {
    let all = [
        Attenuation::NONE,
        Attenuation::new(f(1.0), f(0.5), f(0.25)).unwrap_or(Attenuation::NONE),
        Attenuation::unclamped(f(0.0), f(1.0), f(0.0)).unwrap_or(Attenuation::NONE),
        Attenuation::for_range(f(50.0)).unwrap_or(Attenuation::NONE),
        Attenuation::windowed(f(3.0)).unwrap_or(Attenuation::NONE),
    ];
    for a in black_box(all) {
        sink(a.factor(f(2.5)));
    }
}
