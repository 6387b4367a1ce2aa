//! Link-time proof that no public function of `phong` can reach a panic, on
//! `thumbv7em-none-eabihf` (release, LTO).
//!
//! `_start` calls every public function and kernel of the crate with inputs the optimizer cannot
//! see (`core::hint::black_box`: values, slice lengths and the lane types' contents are opaque),
//! and feeds every result back into `black_box`, so nothing is optimized away. The
//! `#[panic_handler]` calls `phong_nopanic_a_panic_is_reachable`, which is declared here and
//! defined nowhere: if any panic (an index out of bounds, an `unwrap`, an overflow check, an
//! `unreachable!`) survives optimization anywhere in the code `_start` reaches, the handler is
//! reachable, the symbol is referenced, and the link fails with
//! `undefined symbol: phong_nopanic_a_panic_is_reachable`.
//!
//! Build: `cargo build --release --target thumbv7em-none-eabihf` in `ci/nopanic` (or
//! `bash ci/nopanic.sh` from the repository root, which also prints the kernels' code size).
//! Add `--features canary` to check that the check works: it adds one deliberate panic (an
//! index behind `black_box`), and the link must then fail.

#![no_std]
#![no_main]
#![cfg_attr(
    any(feature = "size-point", feature = "size-api"),
    allow(dead_code, unused_imports)
)]

use core::fmt::Write;
use core::hint::black_box;

use phong::batch::{self, Surfaces};
use phong::dispatch::{Isa, Level};
use phong::glam::{Affine3A, Mat3, Mat4, Vec3};
use phong::pow::{self, Exponent};
use phong::wide::{f32x4, f32x8, f32x16};
use phong::{
    Attenuation, Error, Lane, Light, Material, NormalMatrix, Param, Scene, Source, Specular, Spot,
    SpotEdge, Vec3x, Viewer,
};

unsafe extern "C" {
    /// Defined nowhere: a reference to it fails the link.
    fn phong_nopanic_a_panic_is_reachable() -> !;
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    // SAFETY: never runs; the call is what makes a reachable panic a link error.
    unsafe { phong_nopanic_a_panic_is_reachable() }
}

/// The entry point (rust-lld's default entry symbol; no runtime crate, no linker script).
#[unsafe(no_mangle)]
pub extern "C" fn _start() -> ! {
    #[cfg(any(feature = "size-point", feature = "size-api"))]
    size_probe();
    #[cfg(not(any(feature = "size-point", feature = "size-api")))]
    all();
    #[allow(clippy::empty_loop)]
    loop {}
}

/// Every public function and kernel.
#[cfg(not(any(feature = "size-point", feature = "size-api")))]
fn all() {
    scalar_api();
    parameters();
    attenuation();
    normals();
    lanes::<f32>();
    lanes::<f32x4>();
    lanes::<f32x8>();
    lanes::<f32x16>();
    batches();
    culling();
    tiled();
    decoding();
    encoding();
    errors();
    #[cfg(feature = "canary")]
    canary();
}

/// The footprint programs of `ci/nopanic.sh`'s size table. `size-point`: what a renderer that
/// shades one point at a time links (`shade_point`, with attenuation, `reflect` and
/// `half_vector`). `size-api`: the whole public API a firmware would use (`reflect`,
/// `half_vector`, the attenuation constructors and factor, `NormalMatrix`, `shade_point`,
/// `batch::shade`, `batch::transform_normals`).
#[cfg(any(feature = "size-point", feature = "size-api"))]
fn size_probe() {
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
    let (l, n) = (v(1.0, 1.0, 0.0), v(0.0, 1.0, 0.0));
    sink(phong::reflect(l, n));
    sink(phong::half_vector(l, v(0.0, 0.0, 1.0)));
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
fn attenuation_scalar() {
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

/// An opaque `f32`.
#[inline(always)]
fn f(x: f32) -> f32 {
    black_box(x)
}

/// An opaque `Vec3`.
#[inline(always)]
fn v(x: f32, y: f32, z: f32) -> Vec3 {
    black_box(Vec3::new(x, y, z))
}

/// Keeps a result alive.
#[inline(always)]
fn sink<T>(x: T) {
    black_box(x);
}

fn lights() -> [Light; 4] {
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

fn material() -> Material {
    black_box(Material::from_coefficients(
        v(0.8, 0.2, 0.1),
        f(0.1),
        f(0.7),
        f(0.5),
        f(32.0),
    ))
}

fn scene<'a>(lights: &'a [Light]) -> Scene<'a> {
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

fn scalar_api() {
    let lights = lights();
    let scene = scene(&lights);
    let m = material();
    sink(phong::shade_point(
        &scene,
        &m,
        v(0.1, 0.2, 0.3),
        v(0.0, 0.0, 1.0),
        v(1.0, 1.0, 1.0),
    ));
    sink(phong::shade_point_split(
        &scene,
        &m,
        v(0.1, 0.2, 0.3),
        v(0.0, 0.0, 1.0),
        v(1.0, 1.0, 1.0),
    ));
    let (l, n) = (v(1.0, 1.0, 0.0), v(0.0, 1.0, 0.0));
    sink(phong::reflect(l, n));
    sink(phong::half_vector(l, v(0.0, 0.0, 1.0)));
    sink(phong::lambert(n, l));
    sink(phong::phong_specular(l, n, f(16.0)));
    sink(phong::blinn_phong_specular(n, l, f(16.5)));
}

fn parameters() {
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

fn attenuation() {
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

fn normals() {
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
            [black_box(&mut [0.0f32; 5][..]), &mut [1.0; 5], &mut [0.0; 5]],
        ));
    }
}

/// Every method of the lane trait, `Vec3x`, the lane-wise geometry and `phong::pow` for `L`.
fn lanes<L: Lane>() {
    let buf = black_box([0.5f32; 32]);
    let src: &[f32] = black_box(&buf[..]);
    let a = L::load(src);
    let b = L::load(src.get(3..).unwrap_or(&[]));
    let c = L::splat(f(0.25));
    let mut out = [0.0f32; 32];
    let dst: &mut [f32] = black_box(&mut out[..]);
    a.store(dst);
    sink(a.lane(black_box(2)));
    sink(a.mul_add(b, c));
    sink((a.max(b), a.min(b), a.sqrt()));
    let m = L::and(a.gt(b), L::not(a.ge(c)));
    sink(L::any(L::and(m, a.eq(c))));
    sink(L::select(m, a, b));
    let e = Exponent::new(f(7.0));
    let g = Exponent::new(f(7.3));
    sink((a.pow(&e), a.pow_sq(&g)));
    sink((
        pow::pow(a, &e),
        pow::pow(a, &g),
        pow::pow_sq(a, &e),
        pow::pow_sq(a, &g),
    ));

    let p = Vec3x::<L>::load([src, src, black_box(&buf[1..])]);
    let q = Vec3x::new(a, b, c);
    let s = Vec3x::<L>::splat(v(0.0, 0.0, 1.0));
    sink((p.dot(q), p.length_squared(), p.scale(a), p.scale_add(b, q)));
    sink((p.mul_elem(q), p.mul_elem_add(q, s), Vec3x::select(m, p, q)));
    sink((p.normalize_robust(), p + q, p - q, -p, p * a));
    sink((
        p.lane(black_box(1)),
        Vec3x::reflect(p, s),
        Vec3x::half_vector(p, s),
    ));
    sink(Vec3x::lambert(s, p));
    sink((
        Vec3x::phong_specular(p, s, &e),
        Vec3x::blinn_phong_specular(p, s, &g),
    ));
    let mut o = [[0.0f32; 17]; 3];
    let [ox, oy, oz] = &mut o;
    p.store([
        black_box(&mut ox[..]),
        black_box(&mut oy[..]),
        black_box(&mut oz[..]),
    ]);
    sink(o);
    let one: Vec3 = Vec3x::<f32>::from(v(1.0, 2.0, 3.0)).into();
    sink(one);
}

/// The batch kernels: every entry point, every lane type, with visibility and albedo, lengths
/// the optimizer cannot see, and more lights than one chunk (the blocked path).
fn batches() {
    let base = lights();
    let mut many = [base[0]; 20];
    for (i, l) in many.iter_mut().enumerate() {
        *l = base[i % 4];
    }
    let many = black_box(many);
    let m = material();
    let data = black_box([[0.25f32; 41]; 9]);
    let n = black_box(41usize).min(41);
    let s = |k: usize| -> &[f32] { black_box(data[k % 9].get(..n).unwrap_or(&[])) };
    let vis_all = [s(6); 20];
    for count in [black_box(4usize).min(20), black_box(20usize).min(20)] {
        let lights = many.get(..count).unwrap_or(&[]);
        let scene = scene(lights);
        let vis: &[&[f32]] = black_box(vis_all.get(..count).unwrap_or(&[]));
        let surf = Surfaces {
            albedo: if black_box(true) {
                Some([s(3), s(4), s(5)])
            } else {
                None
            },
            visibility: if black_box(true) { Some(vis) } else { None },
            ..Surfaces::new([s(0), s(1), s(2)], [s(3), s(4), s(5)])
        };
        sink((surf.len(), surf.is_empty(), surf.validate(count)));
        sink(surf.check_unit_normals(f(1e-4)));
        // Per-point specular intensity and exponent (the general `pow` on every lane).
        let spec = surf.with_specular(s(7), s(8));
        sink(spec.validate(count));
        let mut o = [[0.0f32; 41]; 6];
        let [o0, o1, o2, o3, o4, o5] = &mut o;
        let mut out = [
            black_box(&mut o0[..]),
            black_box(&mut o1[..]),
            black_box(&mut o2[..]),
        ];
        let mut sec = [
            black_box(&mut o3[..]),
            black_box(&mut o4[..]),
            black_box(&mut o5[..]),
        ];
        macro_rules! again {
            ($a:expr) => {{
                let [x, y, z] = &mut $a;
                [&mut **x, &mut **y, &mut **z]
            }};
        }
        sink(batch::shade(&scene, &m, &surf, again!(out)));
        sink(batch::shade_split(
            &scene,
            &m,
            &surf,
            again!(out),
            again!(sec),
        ));
        sink(batch::shade_lanes::<f32>(&scene, &m, &surf, again!(out)));
        sink(batch::shade_lanes::<f32x4>(&scene, &m, &surf, again!(out)));
        sink(batch::shade_lanes::<f32x8>(&scene, &m, &surf, again!(out)));
        sink(batch::shade_lanes::<f32x16>(&scene, &m, &surf, again!(out)));
        sink(batch::shade(&scene, &m, &spec, again!(out)));
        sink(batch::shade_lanes::<f32>(&scene, &m, &spec, again!(out)));
        sink(batch::shade_lanes::<f32x4>(&scene, &m, &spec, again!(out)));
        sink(batch::shade_split_lanes::<f32>(
            &scene,
            &m,
            &surf,
            again!(out),
            again!(sec),
        ));
        sink(batch::shade_split_lanes::<f32x4>(
            &scene,
            &m,
            &surf,
            again!(out),
            again!(sec),
        ));
        sink(batch::shade_split_lanes::<f32x8>(
            &scene,
            &m,
            &surf,
            again!(out),
            again!(sec),
        ));
        sink(batch::shade_split_lanes::<f32x16>(
            &scene,
            &m,
            &surf,
            again!(out),
            again!(sec),
        ));
        // The dispatch levels (on this target every one is the baseline).
        let isa = [Isa::Baseline, Isa::Avx2Fma, Isa::Avx512][black_box(2usize) % 3];
        // SAFETY: on thumbv7em `new_unchecked` gives the baseline for any `isa`.
        let level = if black_box(false) {
            unsafe { Level::new_unchecked(isa) }
        } else {
            Level::detect_or_baseline().at_most(isa)
        };
        sink((level.isa(), Level::compiled()));
        sink(batch::shade_with(level, &scene, &m, &surf, again!(out)));
        sink(batch::shade_split_with(
            level,
            &scene,
            &m,
            &surf,
            again!(out),
            again!(sec),
        ));
        // The uniform kernels: no visibility, one kind of light.
        let uniform = Surfaces::new([s(0), s(1), s(2)], [s(3), s(4), s(5)]);
        let one = [base[0]; 3];
        let scene1 = Scene::new(black_box(&one[..]), Viewer::Infinite(v(0.0, 0.0, 1.0)));
        sink(batch::shade(&scene1, &m, &uniform, again!(out)));
        sink(batch::shade_lanes::<f32>(
            &scene1,
            &m,
            &uniform,
            again!(out),
        ));
        sink(o);
    }
}

/// Light culling: reach, the box and the frustum tests.
fn culling() {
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

/// Tiled shading: an image whose width and length the optimizer cannot see, with albedo and
/// visibility or without, and more lights than a tile's list holds (several passes).
fn tiled() {
    use phong::tiles;
    let base = lights();
    let windowed = Attenuation::windowed(f(0.5)).unwrap_or(Attenuation::NONE);
    let mut many = [base[0]; 70];
    for (i, l) in many.iter_mut().enumerate() {
        *l = Light::point(v(i as f32 * 0.1, 0.0, -1.0), v(1.0, 1.0, 1.0), windowed);
    }
    let many = black_box(many);
    let m = material();
    let data = black_box([[0.25f32; 45]; 9]);
    let n = black_box(45usize).min(45);
    let s = |k: usize| -> &[f32] { black_box(data[k % 9].get(..n).unwrap_or(&[])) };
    let vis_all = [s(6); 70];
    for count in [black_box(3usize).min(70), black_box(70usize).min(70)] {
        let lights = many.get(..count).unwrap_or(&[]);
        let scene = scene(lights);
        let vis: &[&[f32]] = black_box(vis_all.get(..count).unwrap_or(&[]));
        let surf = Surfaces {
            albedo: if black_box(true) {
                Some([s(3), s(4), s(5)])
            } else {
                None
            },
            visibility: if black_box(true) { Some(vis) } else { None },
            ..Surfaces::new([s(0), s(1), s(2)], [s(3), s(4), s(5)])
        };
        let mut o = [[0.0f32; 45]; 3];
        let [x, y, z] = &mut o;
        let (x, y, z) = (
            black_box(&mut x[..]),
            black_box(&mut y[..]),
            black_box(&mut z[..]),
        );
        sink(tiles::shade(&scene, &m, &surf, black_box(9), [&mut *x, &mut *y, &mut *z]));
        let spec = surf.with_specular(s(7), s(8));
        sink(tiles::shade(&scene, &m, &spec, black_box(5), [x, y, z]));
        sink(o);
    }
}

/// G-buffer decoding: every decoder, lengths the optimizer cannot see, and the lane forms.
fn decoding() {
    use phong::decode::{self, DepthRange};
    let n = black_box(37usize).min(37);
    let bits = black_box([0x3c00u16; 37]);
    let bytes = black_box([128u8; 37]);
    let texels = black_box([[1u8, 2, 3, 4]; 37]);
    let data = black_box([0.25f32; 37]);
    let c: &[f32] = black_box(data.get(..n).unwrap_or(&[]));
    let mut o = [[0.0f32; 37]; 3];
    let [x, y, z] = &mut o;
    let (x, y, z) = (
        black_box(&mut x[..]),
        black_box(&mut y[..]),
        black_box(&mut z[..]),
    );
    sink(decode::f16_to_f32(bits.get(..n).unwrap_or(&[]), &mut *x));
    sink(decode::unorm8(bytes.get(..n).unwrap_or(&[]), &mut *y));
    sink(decode::rgba8(
        texels.get(..n).unwrap_or(&[]),
        [&mut *x, &mut *y, &mut *z],
    ));
    sink(decode::octahedral_normals([c, c], [&mut *x, &mut *y, &mut *z]));
    sink(decode::sphere_map_normals([c, c], [&mut *x, &mut *y, &mut *z]));
    let inv = black_box(Mat4::IDENTITY);
    for range in black_box([DepthRange::MinusOneToOne, DepthRange::ZeroToOne]) {
        sink(decode::view_positions(
            inv,
            range,
            black_box(5),
            c,
            [&mut *x, &mut *y, &mut *z],
        ));
    }
    let (u, w) = (black_box(f32x8::splat(0.5)), black_box(f32x8::splat(-0.25)));
    sink(decode::octahedral(u, w));
    sink(decode::sphere_map(u, w));
    sink(decode::octahedral(f(0.5), f(-0.25)));
    sink(decode::sphere_map(f(0.5), f(-0.25)));
    sink(decode::view_position(&inv, Vec3x::new(u, w, u)));
    sink(decode::view_position(&inv, Vec3x::new(f(0.5), f(0.1), f(0.2))));
    sink(o);
}

/// Display output: every encoder and tone curve, lengths the optimizer cannot see.
fn encoding() {
    use phong::encode::{self, ToneMap};
    let data = black_box([0.25f32; 37]);
    let n = black_box(37usize).min(37);
    let c: &[f32] = black_box(data.get(..n).unwrap_or(&[]));
    let mut bytes = [0u8; 37];
    let mut rgba = [[0u8; 4]; 37];
    let mut words = [0u32; 37];
    for tone in black_box([ToneMap::None, ToneMap::Reinhard, ToneMap::AcesFitted]) {
        sink(encode::srgb8(c, black_box(&mut bytes[..])));
        sink(encode::srgb8_with(c, tone, black_box(&mut bytes[..])));
        sink(encode::rgba8(
            [c, c, c],
            255,
            tone,
            black_box(&mut rgba[..]),
        ));
        sink(encode::xrgb8888([c, c, c], tone, black_box(&mut words[..])));
        let level = black_box(Level::detect_or_baseline());
        sink(encode::srgb8_at(level, c, tone, black_box(&mut bytes[..])));
        sink(encode::rgba8_at(
            level,
            [c, c, c],
            1,
            tone,
            black_box(&mut rgba[..]),
        ));
        sink(encode::xrgb8888_at(level, [c, c, c], tone, black_box(&mut words[..])));
    }
    sink(encode::srgb8_of(f(0.5)));
    sink((bytes, rgba, words));
}

/// A fixed-size buffer for `Display` (truncates; never panics).
struct Buf {
    bytes: [u8; 160],
    len: usize,
}

impl Write for Buf {
    fn write_str(&mut self, s: &str) -> core::fmt::Result {
        let room = self.bytes.len().saturating_sub(self.len);
        for (d, b) in self.bytes.iter_mut().skip(self.len).zip(s.bytes()) {
            *d = b;
        }
        self.len = self.len.saturating_add(s.len()).min(self.bytes.len());
        if s.len() > room {
            Err(core::fmt::Error)
        } else {
            Ok(())
        }
    }
}

/// Every error variant, displayed (and `Param`'s `Display`).
///
/// `Error::OutOfRange` holds `f32`s; `src/error.rs` writes them with its own short formatter,
/// since core's float formatting (`core::num::flt2dec`) keeps bounds checks and asserts the
/// optimizer cannot remove, which this check would (rightly) reject.
fn errors() {
    let p = Param::new("material.shininess");
    let all = [
        Error::NotFinite(p),
        Error::Negative(p.of_light(2)),
        Error::OutOfRange {
            param: p,
            value: f(200.0),
            min: 0.0,
            max: 128.0,
        },
        Error::ZeroVector(p),
        Error::ZeroAttenuation,
        Error::EmptySpotEdge { light: Some(1) },
        Error::EmptySpotEdge { light: None },
        Error::SingularMatrix,
        Error::NonFiniteMatrix,
        Error::LengthMismatch {
            slice: "normal[1]",
            expected: 4,
            found: 3,
        },
        Error::VisibilityCount {
            expected: 2,
            found: 1,
        },
        Error::VisibilityLength {
            light: 1,
            expected: 2,
            found: 1,
        },
        Error::ZeroWidth,
        Error::NotRectangular { len: 7, width: 2 },
        Error::PointOutOfRange {
            slice: "specular_power",
            index: 3,
            value: f(5000.0),
            min: 0.0,
            max: 4096.0,
        },
    ];
    for e in black_box(all) {
        let mut b = Buf {
            bytes: [0; 160],
            len: 0,
        };
        sink(write!(b, "{e}"));
        sink(e);
        sink(write!(b, "{}", p.of_light(black_box(7))));
        sink(write!(b, "{p}"));
        sink(b.bytes);
    }
}

/// A deliberate panic, for checking the check: an index the optimizer cannot bound.
#[cfg(feature = "canary")]
fn canary() {
    let a = black_box([1.0f32; 4]);
    sink(a[black_box(7usize)]);
}
