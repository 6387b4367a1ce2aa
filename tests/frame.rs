//! `tiles::shade_gbuffer` (a frame in one pass) against the three passes it fuses: decode the
//! G-buffer into full-frame `f32` buffers (`decode::view_positions_ndc`, `octahedral_rg` or
//! `sphere_map_rg`, `srgb_rgba8`, `coverage`), shade them (`tiles::shade_covered_with`), encode
//! them (`encode::rgba8_at`, `xrgb8888_at`). Bit for bit at every pixel with a surface, the
//! others untouched, over random G-buffers (depths with background, far-plane, NaN and
//! out-of-range pixels; random texels in every normal format; random albedo bytes), random
//! sizes (odd widths, heights that are not a multiple of the tile height, 1 × 1), scenes of a
//! few lights and of more than one tile pass takes, every projection convention, at every
//! instruction-set level of this CPU; and, with the feature `rayon`, `tiles::par_shade_gbuffer`
//! against `shade_gbuffer`.

use glam::{Mat4, Vec3};
use phong::decode::{self, Ndc, Rg};
use phong::dispatch::{Isa, Level};
use phong::encode::{self, ToneMap};
use phong::strategies::{SceneSpec, scene};
use phong::tiles::{self, GBuffer, MAX_TILE_LIGHTS, Normals, Pixels};
use phong::{Attenuation, Light, Material, Specular, Viewer};
use phong_reference::fixtures::soa::{slices as r, slices_mut as m};
use proptest::prelude::*;

/// Every level up to the CPU's (a level it lacks is the best below it).
fn levels() -> Vec<Level> {
    [Isa::Baseline, Isa::Avx2Fma, Isa::Avx512]
        .into_iter()
        .map(|i| Level::detect_or_baseline().at_most(i))
        .collect()
}

/// Normal texels in one of the formats, owned.
#[derive(Clone, Debug)]
enum Texels {
    Rg8Unorm(Vec<[u8; 2]>),
    Rg16Unorm(Vec<[u16; 2]>),
    Rg8Snorm(Vec<[i8; 2]>),
    Rg16Float(Vec<[u16; 2]>),
    Rg32Float(Vec<[f32; 2]>),
}

impl Texels {
    fn rg(&self) -> Rg<'_> {
        match self {
            Texels::Rg8Unorm(t) => Rg::Rg8Unorm(t),
            Texels::Rg16Unorm(t) => Rg::Rg16Unorm(t),
            Texels::Rg8Snorm(t) => Rg::Rg8Snorm(t),
            Texels::Rg16Float(t) => Rg::Rg16Float(t),
            Texels::Rg32Float(t) => Rg::Rg32Float(t),
        }
    }
}

/// `n` random texels of a random format (random bits for the half floats: NaNs and
/// infinities included).
fn texels(n: usize) -> impl Strategy<Value = Texels> {
    use proptest::collection::vec;
    prop_oneof![
        vec(any::<[u8; 2]>(), n).prop_map(Texels::Rg8Unorm),
        vec(any::<[u16; 2]>(), n).prop_map(Texels::Rg16Unorm),
        vec(any::<[i8; 2]>(), n).prop_map(Texels::Rg8Snorm),
        vec(any::<[u16; 2]>(), n).prop_map(Texels::Rg16Float),
        vec([-1.2f32..1.2, -1.2f32..1.2], n).prop_map(Texels::Rg32Float),
    ]
}

/// A camera: the projection's inverse and its NDC (OpenGL, Direct3D, Vulkan reverse-Z with an
/// infinite far plane, or an orthographic view).
fn camera(aspect: f32) -> impl Strategy<Value = (Mat4, Ndc)> {
    use glam::camera::rh::proj::{directx, opengl, vulkan};
    (0usize..4, 0.6f32..1.6).prop_map(move |(k, fovy)| match k {
        0 => (
            opengl::perspective(fovy, aspect, 0.5, 20.0).inverse(),
            Ndc::OPENGL,
        ),
        1 => (
            directx::perspective(fovy, aspect, 0.5, 20.0).inverse(),
            Ndc::DIRECTX,
        ),
        2 => (
            vulkan::perspective_infinite_reverse(fovy, aspect, 0.5).inverse(),
            Ndc::VULKAN.reversed(),
        ),
        _ => (
            Mat4::from_scale(Vec3::new(4.0 * aspect, 4.0, -10.0)),
            Ndc::DIRECTX,
        ),
    })
}

/// A G-buffer, owned.
#[derive(Clone, Debug)]
struct Frame {
    width: usize,
    depth: Vec<f32>,
    inverse_projection: Mat4,
    ndc: Ndc,
    sphere_map: bool,
    normals: Texels,
    albedo: Vec<[u8; 4]>,
    specular: Option<(Vec<f32>, Vec<f32>)>,
    occlusion: Option<Vec<f32>>,
}

impl Frame {
    fn gbuffer(&self) -> GBuffer<'_> {
        let rg = self.normals.rg();
        let normals = if self.sphere_map {
            Normals::SphereMap(rg)
        } else {
            Normals::Octahedral(rg)
        };
        let g = GBuffer::new(
            self.width,
            &self.depth,
            self.inverse_projection,
            self.ndc,
            normals,
            &self.albedo,
        );
        let g = match &self.specular {
            Some((a, p)) => g.with_specular(a, p),
            None => g,
        };
        match &self.occlusion {
            Some(o) => g.with_occlusion(o),
            None => g,
        }
    }
}

/// A `w × h` G-buffer: depths mostly in the visible range, some at the far plane (the
/// background), NaN, or out of `[0, 1]`.
fn frame(w: usize, h: usize) -> impl Strategy<Value = Frame> {
    use proptest::collection::vec;
    let n = w * h;
    (
        camera(w as f32 / h as f32),
        vec((0usize..10, 0.0f32..1.0, -0.5f32..1.5), n),
        any::<bool>(),
        texels(n),
        vec(any::<[u8; 4]>(), n),
        proptest::option::of((vec(0.0f32..2.0, n), vec(0.0f32..200.0, n))),
        proptest::option::of(vec(0.0f32..=1.0, n)),
    )
        .prop_map(
            move |((inv, ndc), d, sphere_map, normals, albedo, specular, occlusion)| {
                let depth = d
                    .into_iter()
                    .map(|(k, d, out)| match k {
                        0 | 1 => ndc.far_depth(),
                        2 => f32::NAN,
                        3 => out,
                        _ => d,
                    })
                    .collect();
                Frame {
                    width: w,
                    depth,
                    inverse_projection: inv,
                    ndc,
                    sphere_map,
                    normals,
                    albedo,
                    specular,
                    occlusion,
                }
            },
        )
}

/// Windowed point lights in front of the camera, small (culled per tile) to large (reaching
/// every tile).
fn windowed() -> impl Strategy<Value = Light> {
    (
        (-4.0f32..4.0, -3.0f32..3.0, -20.0f32..0.5),
        prop_oneof![phong::strategies::float_in(0.3f32..3.0), 3.0f32..40.0],
        phong::strategies::color(),
    )
        .prop_map(|((x, y, z), r, c)| {
            Light::point(Vec3::new(x, y, z), c, Attenuation::windowed(r).unwrap())
        })
}

/// A scene of `0..=3` lights of any kind plus a few windowed ones, or more than one tile pass
/// takes ([`MAX_TILE_LIGHTS`]).
fn scene_spec() -> impl Strategy<Value = SceneSpec> {
    let many = MAX_TILE_LIGHTS + 1..MAX_TILE_LIGHTS + 20;
    (
        scene(0..=3),
        prop_oneof![3 => proptest::collection::vec(windowed(), 0..8), 1 => proptest::collection::vec(windowed(), many)],
    )
        .prop_map(|(mut s, w)| {
            s.lights.extend(w);
            s
        })
}

/// The display format, alpha and tone curve.
#[derive(Clone, Copy, Debug)]
struct Output {
    xrgb: bool,
    alpha: u8,
    tone: ToneMap,
}

fn output() -> impl Strategy<Value = Output> {
    (
        any::<bool>(),
        any::<u8>(),
        prop_oneof![
            Just(ToneMap::None),
            Just(ToneMap::Reinhard),
            Just(ToneMap::AcesFitted)
        ],
    )
        .prop_map(|(xrgb, alpha, tone)| Output { xrgb, alpha, tone })
}

/// How a frame is shaded.
#[derive(Clone, Copy, PartialEq)]
enum Way {
    /// `tiles::shade_gbuffer_with`.
    OnePass,
    /// `tiles::par_shade_gbuffer` (feature `rayon`; at the CPU's best level).
    #[cfg(feature = "rayon")]
    Par,
    /// Decode, `tiles::shade_covered_with`, encode.
    ThreePasses,
}

/// The frame's pixels as `u32`s (RGBA8 as its bytes in order), shaded `way`, from pixels
/// filled with `fill`.
fn shade(s: &SceneSpec, f: &Frame, o: Output, level: Level, way: Way, fill: u32) -> Vec<u32> {
    let n = f.depth.len();
    let scene = s.scene();
    let mut rgba = vec![fill.to_le_bytes(); n];
    let mut xrgb = vec![fill; n];
    if way != Way::ThreePasses {
        let out = if o.xrgb {
            Pixels::Xrgb8888(&mut xrgb)
        } else {
            Pixels::Rgba8 {
                pixels: &mut rgba,
                alpha: o.alpha,
            }
        };
        let (m, g) = (&s.material, &f.gbuffer());
        let r = match way {
            #[cfg(feature = "rayon")]
            Way::Par => tiles::par_shade_gbuffer(&scene, m, g, o.tone, out),
            _ => tiles::shade_gbuffer_with(level, &scene, m, g, o.tone, out),
        };
        r.expect("valid input");
    } else {
        let zeros = || vec![0.0f32; n];
        let (mut p, mut nr, mut a) = (
            [zeros(), zeros(), zeros()],
            [zeros(), zeros(), zeros()],
            [zeros(), zeros(), zeros()],
        );
        decode::view_positions_ndc(f.inverse_projection, f.ndc, f.width, &f.depth, m(&mut p))
            .unwrap();
        if f.sphere_map {
            decode::sphere_map_rg(f.normals.rg(), m(&mut nr)).unwrap();
        } else {
            decode::octahedral_rg(f.normals.rg(), m(&mut nr)).unwrap();
        }
        decode::srgb_rgba8(&f.albedo, m(&mut a)).unwrap();
        let mut covered = vec![false; n];
        decode::coverage(f.ndc, &f.depth, &mut covered).unwrap();
        let mut surf = phong::batch::Surfaces::new(r(&p), r(&nr)).with_albedo(r(&a));
        if let Some((amount, power)) = &f.specular {
            surf = surf.with_specular(amount, power);
        }
        if let Some(o) = &f.occlusion {
            surf = surf.with_occlusion(o);
        }
        let mut lin = [zeros(), zeros(), zeros()];
        tiles::shade_covered_with(
            level,
            &scene,
            &s.material,
            &surf,
            f.width,
            &covered,
            m(&mut lin),
        )
        .expect("valid input");
        if o.xrgb {
            encode::xrgb8888_at(level, r(&lin), o.tone, &mut xrgb).unwrap();
        } else {
            encode::rgba8_at(level, r(&lin), o.alpha, o.tone, &mut rgba).unwrap();
        }
    }
    if o.xrgb {
        xrgb
    } else {
        rgba.into_iter().map(u32::from_le_bytes).collect()
    }
}

/// A scene and a G-buffer of `width × height` pixels.
fn case(
    width: std::ops::RangeInclusive<usize>,
    height: std::ops::RangeInclusive<usize>,
) -> impl Strategy<Value = (SceneSpec, Frame, Output)> {
    (width, height).prop_flat_map(|(w, h)| (scene_spec(), frame(w, h), output()))
}

/// One pass against three, at every level: the same pixels where there is a surface; the
/// background untouched.
fn check(s: &SceneSpec, f: &Frame, o: Output) -> Result<(), TestCaseError> {
    const FILL: u32 = 0xa5c3_5a3c;
    let g = f.gbuffer();
    for level in levels() {
        let one = shade(s, f, o, level, Way::OnePass, FILL);
        let three = shade(s, f, o, level, Way::ThreePasses, FILL);
        for i in 0..f.depth.len() {
            let surface = if f.ndc.reverse_z {
                f.depth[i] > 0.0
            } else {
                f.depth[i] < 1.0
            };
            if surface {
                prop_assert_eq!(
                    one[i],
                    three[i],
                    "pixel {} at {:?} ({:?})",
                    i,
                    level.isa(),
                    g.normals
                );
            } else {
                prop_assert_eq!(one[i], FILL, "background pixel {} written", i);
            }
        }
    }
    #[cfg(feature = "rayon")]
    {
        // Across threads: the same pixels as one thread, at the CPU's best level.
        let best = Level::detect_or_baseline();
        let one = shade(s, f, o, best, Way::OnePass, FILL);
        let par = shade(s, f, o, best, Way::Par, FILL);
        prop_assert_eq!(one, par, "par_shade_gbuffer differs");
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// Sizes from 1 × 1 to a few tiles each way (odd widths, heights not a multiple of 4).
    #[test]
    fn one_pass_equals_three((s, f, o) in case(1..=70, 1..=11)) {
        check(&s, &f, o)?;
    }

    /// One pixel.
    #[test]
    fn one_pixel((s, f, o) in case(1..=1, 1..=1)) {
        check(&s, &f, o)?;
    }

    /// Single rows and columns.
    #[test]
    fn thin_frames((s, f, o) in prop_oneof![case(1..=1, 1..=40), case(1..=40, 1..=1)]) {
        check(&s, &f, o)?;
    }
}

/// A frame whose tiles all take more than one pass (more lights that reach everywhere than a
/// pass takes) and whose background is a whole tile and parts of others, checked once
/// deterministically (the property tests draw such scenes a quarter of the time).
#[test]
fn multi_pass_tiles_and_a_background_tile() {
    let (w, h) = (70, 9);
    let n = w * h;
    let lights: Vec<Light> = (0..MAX_TILE_LIGHTS + 5)
        .map(|k| {
            let x = k as f32 * 0.1 - 3.0;
            Light::point(
                Vec3::new(x, 1.0, -3.0),
                Vec3::splat(0.02),
                Attenuation::NONE,
            )
        })
        .collect();
    let s = SceneSpec {
        lights,
        ambient: Vec3::splat(0.05),
        viewer: Viewer::Local(Vec3::ZERO),
        specular: Specular::BlinnPhong,
        two_sided: false,
        back: None,
        material: Material::from_coefficients(Vec3::ONE, 0.2, 0.8, 0.5, 24.0),
    };
    let depth: Vec<f32> = (0..n)
        .map(|i| {
            let (x, y) = (i % w, i / w);
            if x < 32 && y < 4 || (x + y) % 7 == 0 {
                1.0
            } else {
                0.9 + 0.0001 * (x + 3 * y) as f32
            }
        })
        .collect();
    let f = Frame {
        width: w,
        depth,
        inverse_projection: glam::camera::rh::proj::opengl::perspective(1.0, 7.0 / 0.9, 0.5, 20.0)
            .inverse(),
        ndc: Ndc::OPENGL,
        sphere_map: false,
        normals: Texels::Rg8Unorm((0..n).map(|i| [(i * 7) as u8, (i * 13) as u8]).collect()),
        albedo: (0..n)
            .map(|i| [(i * 3) as u8, 200, (i * 5) as u8, 0])
            .collect(),
        specular: None,
        occlusion: Some((0..n).map(|i| (i % 5) as f32 / 4.0).collect()),
    };
    for o in [
        Output {
            xrgb: false,
            alpha: 255,
            tone: ToneMap::Reinhard,
        },
        Output {
            xrgb: true,
            alpha: 0,
            tone: ToneMap::None,
        },
    ] {
        check(&s, &f, o).unwrap();
    }
    // The frame is lit (not a trivially equal black frame).
    let px = shade(
        &s,
        &f,
        Output {
            xrgb: true,
            alpha: 0,
            tone: ToneMap::None,
        },
        Level::detect_or_baseline(),
        Way::OnePass,
        0,
    );
    assert!(px.iter().filter(|&&p| p != 0).count() > n / 2);
}
