//! The scalar API: `shade_point` and the geometry helpers, the parameters' constructors and
//! validation, attenuation (scalar and lane forms), normal matrices and light culling.

use core::hint::black_box;

use phong::batch;
use phong::dispatch::{Isa, Level};
use phong::glam::{Affine3A, Mat3, Mat4, Vec3};
use phong::pow::Exponent;
use phong::wide::{f32x4, f32x8, f32x16};
use phong::{
    Attenuation, ColorMaterial, GlLight, Light, Material, NormalMatrix, Param, PointInputs,
    Scene, Shader, Spot, Vec3x,
};

use crate::inputs::{f, lights, material, point, scene, sink, v};

/// `shade_point`, `shade_point_split` and the geometry helpers.
pub fn scalar_api() {
    let lights = lights();
    let scene = scene(&lights);
    let m = material();
    let (p, n, a) = point();
    sink(phong::shade_point(&scene, &m, p, n, a));
    sink(phong::shade_point_split(&scene, &m, p, n, a));
    let (l, n) = reflect_and_half_vector();
    sink(phong::lambert(n, l));
    sink(phong::phong_specular(l, n, f(16.0)));
    sink(phong::blinn_phong_specular(n, l, f(16.5)));
}

/// The GL-shaped constructors, every color material mode, GL's clamp, and the per-point inputs
/// of the scalar entry points (`shade_point_with`, `Shader::shade_with`).
pub fn gl_and_point_inputs() {
    let gl = black_box(GlLight {
        position: black_box(phong::glam::Vec4::new(1.0, 2.0, 3.0, 1.0)),
        spot_cutoff: f(25.0),
        spot_exponent: f(10.0),
        attenuation: [f(1.0), f(0.1), f(0.01)],
        ..GlLight::LIGHT0
    });
    let lights = [
        Light::from_gl(&gl).unwrap_or(lights()[0]),
        Light::from_gl(&GlLight::DEFAULT).unwrap_or(lights()[1]),
    ];
    let m = material();
    let (p, n, a) = point();
    let occlusion = [f(0.5), f(0.5)];
    let inputs = PointInputs::NONE
        .with_occlusion(f(0.5))
        .with_specular(f(0.5), f(16.0))
        .with_visibility(&occlusion);
    sink(inputs.validate(black_box(2)));
    for mode in black_box([
        ColorMaterial::Emission,
        ColorMaterial::Ambient,
        ColorMaterial::Diffuse,
        ColorMaterial::Specular,
        ColorMaterial::AmbientAndDiffuse,
    ]) {
        let scene = Scene::gl(&lights)
            .with_color_material(mode)
            .with_clamp_color(black_box(true));
        sink(phong::shade_point_with(&scene, &m, p, n, a, &inputs));
        let b = phong::error_bound(&scene, &m, p, n, a, &inputs);
        sink((b.reference(), b.lanes(), b.batch()));
        if let Ok(sh) = Shader::new(&scene, &m) {
            sink(sh.shade_with(p, n, a, &inputs));
            sink(sh.shade_split_with(p, n, a, &inputs));
        }
    }
}

/// `reflect` and `half_vector` (both footprint programs link them too), of opaque directions;
/// returns the light direction and the normal.
#[inline(always)]
pub fn reflect_and_half_vector() -> (Vec3, Vec3) {
    let (l, n) = (v(1.0, 1.0, 0.0), v(0.0, 1.0, 0.0));
    sink(phong::reflect(l, n));
    sink(phong::half_vector(l, v(0.0, 0.0, 1.0)));
    (l, n)
}

/// The parameters: validation of scenes, materials, lights and spots, their other
/// constructors, `Exponent` and `Param`.
pub fn parameters() {
    let lights = lights();
    let scene = scene(&lights);
    sink(scene.validate());
    sink(material().validate());
    sink(Material::GL_DEFAULT.validate());
    for l in &lights {
        sink(l.validate());
        if let Some(s) = l.spot {
            sink(s.validate());
        }
    }
    sink(Spot::from_degrees(v(0.0, 0.0, -1.0), f(90.0), f(0.0)));
    sink(lights[2].with_smooth_edge_degrees(f(20.0)));
    let e = Exponent::new(f(12.5));
    sink((e.value(), e.half(), e.integer(), Exponent::ZERO));
    sink(Param::new("x").of_light(black_box(3)));
}

/// Every attenuation constructor, the factor in scalar and every lane form, the accessors.
pub fn attenuation() {
    let all = [
        Attenuation::NONE,
        Attenuation::new(f(1.0), f(0.5), f(0.25)).unwrap_or(Attenuation::NONE),
        Attenuation::unclamped(f(0.0), f(1.0), f(0.0)).unwrap_or(Attenuation::NONE),
        Attenuation::for_range(f(50.0)).unwrap_or(Attenuation::NONE),
        Attenuation::for_range(f(1.0e-30)).unwrap_or(Attenuation::NONE),
        Attenuation::windowed(f(3.0)).unwrap_or(Attenuation::NONE),
    ];
    for a in black_box(all) {
        sink(a.factor(f(2.5)));
        sink(a.factor_lanes(f(2.5)));
        sink(a.factor_lanes(black_box(f32x4::splat(2.5))));
        sink(a.factor_lanes(black_box(f32x8::splat(2.5))));
        sink(a.factor_lanes(black_box(f32x16::splat(2.5))));
        sink((a.coefficients(), a.radius(), a.is_clamped()));
    }
}

/// Normal matrices: every constructor, `transform` in scalar and every lane form, and the
/// batch transform (plain and at a dispatch level) with a length the optimizer cannot see.
pub fn normals() {
    let m = black_box(Mat3::from_cols(
        v(1.0, 0.0, 0.0),
        v(1.0, 1.0, 0.0),
        v(0.0, 0.0, 2.0),
    ));
    let nm = NormalMatrix::from_mat3(m);
    sink(NormalMatrix::from_mat4(Mat4::from_mat3(m)));
    sink(NormalMatrix::from_affine3(Affine3A::from_mat3(m)));
    if let Ok(nm) = nm {
        sink(nm.matrix());
        sink(nm.transform(v(0.0, 1.0, 0.0)));
        sink(nm.transform_lanes(black_box(Vec3x::<f32>::splat(Vec3::Y))));
        sink(nm.transform_lanes(black_box(Vec3x::<f32x4>::splat(Vec3::Y))));
        sink(nm.transform_lanes(black_box(Vec3x::<f32x8>::splat(Vec3::Y))));
        sink(nm.transform_lanes(black_box(Vec3x::<f32x16>::splat(Vec3::Y))));
        let mut x = [0.0f32; 37];
        let mut y = [1.0f32; 37];
        let mut z = [0.0f32; 37];
        let n = black_box(37usize).min(37);
        let (x, y, z) = (
            black_box(&mut x[..n]),
            black_box(&mut y[..]),
            black_box(&mut z[..]),
        );
        sink(batch::transform_normals(&nm, [x, y, z]));
        let level = Level::detect_or_baseline().at_most(Isa::Avx512);
        sink(batch::transform_normals_with(
            level,
            &nm,
            [
                black_box(&mut [0.0f32; 5][..]),
                &mut [1.0; 5],
                &mut [0.0; 5],
            ],
        ));
    }
}

/// Light culling: reach, the box and the frustum tests.
pub fn culling() {
    use phong::cull::{self, Frustum};
    for l in &lights() {
        sink(cull::reach(l));
    }
    sink(cull::sphere_intersects_box(
        v(0.0, 0.0, 0.0),
        f(1.0),
        v(0.5, 0.5, 0.5),
        v(2.0, 2.0, 2.0),
    ));
    let fr = Frustum::from_matrix(black_box(Mat4::IDENTITY));
    sink(fr.intersects_sphere(v(0.0, 0.0, 0.0), f(0.5)));
}
