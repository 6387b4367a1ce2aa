//! The kernels run on small stacks: a thread of 512 KiB shades with every lane type, optimized
//! or not (the optimized kernels need under 16 KiB; unoptimized, `f32x16` needs under 128 KiB).
//! An overflow aborts the test binary, which fails the suite.

use glam::Vec3;
use phong::batch::{self, Surfaces};
use phong::{Attenuation, Lane, Light, Material, Scene, Viewer};

fn shade<L: Lane>() {
    let lights = [
        Light::point(
            Vec3::ONE,
            Vec3::ONE,
            Attenuation::new(1.0, 0.1, 0.01).unwrap(),
        ),
        Light::directional(Vec3::Y, Vec3::ONE),
    ];
    let scene = Scene::new(&lights, Viewer::Local(Vec3::Z * 3.0));
    let a = vec![0.5f32; 37];
    let mut o = [vec![0.0f32; 37], vec![0.0; 37], vec![0.0; 37]];
    let [x, y, z] = &mut o;
    let s = Surfaces::new([&a, &a, &a], [&a, &a, &a]);
    batch::shade_lanes::<L>(&scene, &Material::GL_DEFAULT, &s, [x, y, z]).unwrap();
    batch::shade(
        &scene,
        &Material::GL_DEFAULT,
        &s,
        o.each_mut().map(|c| &mut c[..]),
    )
    .unwrap();
    std::hint::black_box(phong::shade_point(
        &scene,
        &Material::GL_DEFAULT,
        Vec3::ZERO,
        Vec3::Z,
        Vec3::ONE,
    ));
    assert!(o.iter().flatten().all(|c| c.is_finite()));
}

#[test]
fn kernels_fit_a_512_kib_stack() {
    for f in [
        shade::<f32>,
        shade::<phong::wide::f32x4>,
        shade::<phong::wide::f32x8>,
        shade::<phong::wide::f32x16>,
    ] {
        let t = std::thread::Builder::new()
            .stack_size(512 * 1024)
            .spawn(f)
            .unwrap();
        t.join().unwrap();
    }
}
