//! A G-buffer both ways: written with the crate's encoders (sRGB albedo, `RG16_UNORM`
//! octahedral normals, a reverse-Z depth buffer under glam 0.34's Vulkan projection), read back
//! with its decoders within the stated round-trip bounds, and shaded with `tiles::shade_covered`,
//! which leaves the background's pixels untouched and gives the others `tiles::shade`'s bits.

use glam::camera::rh::proj::vulkan;
use glam::{DVec3, Vec3};
use phong::batch::Surfaces;
use phong::decode::{self, Ndc, Rg};
use phong::encode::{self, RgMut};
use phong::{Attenuation, Light, Material, Scene, Viewer, tiles};

const W: usize = 96;
const H: usize = 40;

/// The linear sRGB curve (IEC 61966-2-1's encoding), in `f64`.
fn srgb(c: f64) -> f64 {
    if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// What the renderer had before writing its G-buffer: per pixel, the view-space point and
/// normal and the linear albedo of the surface hit, or nothing (sky).
struct Truth {
    point: Vec<Option<(Vec3, Vec3, Vec3)>>,
}

/// Ray-casts a sphere on a ground plane under a sky, the eye at the origin looking down `-z`,
/// through Vulkan's NDC (row 0 at the top, `y` down in NDC, up in view space).
fn scene_truth(proj: glam::Mat4) -> Truth {
    let inv = proj.inverse();
    let center = Vec3::new(0.3, -0.2, -4.0);
    let mut point = Vec::with_capacity(W * H);
    for j in 0..H {
        for i in 0..W {
            let x = (2 * i + 1) as f32 / W as f32 - 1.0;
            let y = (2 * j + 1) as f32 / H as f32 - 1.0; // Vulkan: down
            let dir = inv.project_point3(Vec3::new(x, y, 1.0)).normalize();
            // The sphere (radius 1.2), then the ground (y = -1), else sky.
            let b = dir.dot(center);
            let disc = b * b - center.length_squared() + 1.44;
            let sphere = (disc >= 0.0).then(|| b - disc.sqrt()).filter(|&t| t > 0.0);
            let ground = (dir.y < -1e-3).then(|| -1.0 / dir.y).filter(|&t| t < 30.0);
            let hit = match (sphere, ground) {
                (Some(t), _) => Some((
                    dir * t,
                    (dir * t - center).normalize(),
                    Vec3::new(0.8, 0.3, 0.2),
                )),
                (None, Some(t)) => {
                    let p = dir * t;
                    let check = ((p.x.floor() + p.z.floor()) as i32).rem_euclid(2) == 0;
                    let a = if check {
                        Vec3::new(0.7, 0.7, 0.65)
                    } else {
                        Vec3::new(0.05, 0.06, 0.1)
                    };
                    Some((p, Vec3::Y, a))
                }
                _ => None,
            };
            point.push(hit);
        }
    }
    Truth { point }
}

#[test]
fn a_gbuffer_round_trips_and_the_background_is_left_alone() {
    let proj = vulkan::perspective_infinite_reverse(1.0, W as f32 / H as f32, 0.1);
    let ndc = Ndc::VULKAN.reversed();
    let truth = scene_truth(proj);
    let n = W * H;
    let sky = truth.point.iter().filter(|p| p.is_none()).count();
    assert!(
        sky * 5 > n && sky * 5 < n * 4,
        "{sky} of {n} pixels are sky"
    );

    // Write the G-buffer as a GPU would: depth z/w (reverse-Z: sky cleared to 0), sRGB8 albedo,
    // RG16_UNORM octahedral normals.
    let mut depth = vec![ndc.far_depth(); n];
    let mut linear = [vec![0.0f32; n], vec![0.0; n], vec![0.0; n]];
    let mut normal = [vec![0.0f32; n], vec![0.0; n], vec![1.0; n]];
    for (k, hit) in truth.point.iter().enumerate() {
        if let Some((p, nn, a)) = *hit {
            let clip = proj * p.extend(1.0);
            depth[k] = clip.z / clip.w;
            for c in 0..3 {
                linear[c][k] = a[c];
                normal[c][k] = nn[c];
            }
        }
    }
    let mut codes = [vec![0u8; n], vec![0u8; n], vec![0u8; n]];
    for c in 0..3 {
        encode::srgb8(&linear[c], &mut codes[c]).unwrap();
    }
    let albedo_texels: Vec<[u8; 4]> = (0..n)
        .map(|k| [codes[0][k], codes[1][k], codes[2][k], 255])
        .collect();
    let mut normal_texels = vec![[0u16; 2]; n];
    let [nx, ny, nz] = &normal;
    encode::octahedral_rg([nx, ny, nz], RgMut::Rg16Unorm(&mut normal_texels)).unwrap();

    // Read it back.
    let mut albedo = [vec![0.0f32; n], vec![0.0; n], vec![0.0; n]];
    decode::srgb_rgba8(&albedo_texels, albedo.each_mut().map(|c| &mut c[..])).unwrap();
    let mut normals = [vec![0.0f32; n], vec![0.0; n], vec![0.0; n]];
    decode::octahedral_rg(
        Rg::Rg16Unorm(&normal_texels),
        normals.each_mut().map(|c| &mut c[..]),
    )
    .unwrap();
    let mut position = [vec![0.0f32; n], vec![0.0; n], vec![0.0; n]];
    decode::view_positions_ndc(
        proj.inverse(),
        ndc,
        W,
        &depth,
        position.each_mut().map(|c| &mut c[..]),
    )
    .unwrap();
    let mut covered = vec![false; n];
    decode::coverage(ndc, &depth, &mut covered).unwrap();

    // Within the stated bounds: RG16_UNORM octahedral normals 0.004°; sRGB8 albedo within half
    // a code of the curve; positions within the rounding of the depth and the unprojection.
    let at = |v: &[Vec<f32>; 3], k: usize| Vec3::new(v[0][k], v[1][k], v[2][k]);
    for (k, hit) in truth.point.iter().enumerate() {
        assert_eq!(covered[k], hit.is_some(), "pixel {k}");
        let Some((p, nn, a)) = *hit else { continue };
        let (n64, back) = (
            nn.as_dvec3().normalize(),
            at(&normals, k).as_dvec3().normalize(),
        );
        let angle = n64.cross(back).length().atan2(n64.dot(back)).to_degrees();
        assert!(
            angle <= 0.004,
            "pixel {k}: normal {nn} back as {} ({angle}°)",
            at(&normals, k)
        );
        for c in 0..3 {
            let (want, got) = (srgb(f64::from(a[c])), srgb(f64::from(albedo[c][k])));
            assert!(
                (got - want).abs() <= 0.5 / 255.0 + 1e-6,
                "pixel {k} albedo {c}: {a} back as {}",
                at(&albedo, k)
            );
        }
        let q = at(&position, k).as_dvec3();
        assert!(
            (q - p.as_dvec3()).length() <= 1e-4 * p.length() as f64,
            "pixel {k}: {p} back as {q}"
        );
    }

    // Shade it: the sky's outputs stay what they were, the rest are `tiles::shade`'s.
    let lights: Vec<Light> = (0..40)
        .map(|i| {
            let f = i as f32;
            Light::point(
                Vec3::new(
                    (f * 0.37) % 4.0 - 2.0,
                    -0.8 + (f * 0.11) % 1.5,
                    -2.0 - (f * 0.53) % 6.0,
                ),
                Vec3::new(0.8, 0.6 + 0.01 * f, 0.5),
                Attenuation::windowed(1.5).unwrap(),
            )
        })
        .chain([Light::directional(
            Vec3::new(0.2, 1.0, 0.3),
            Vec3::splat(0.3),
        )])
        .collect();
    let scene = Scene {
        ambient: Vec3::splat(0.03),
        ..Scene::new(&lights, Viewer::Local(Vec3::ZERO))
    };
    let m = Material::from_coefficients(Vec3::ONE, 0.3, 0.8, 0.4, 24.0);
    let [px, py, pz] = &position;
    let [qx, qy, qz] = &normals;
    let [ar, ag, ab] = &albedo;
    let surfaces = Surfaces::new([px, py, pz], [qx, qy, qz]).with_albedo([ar, ag, ab]);
    const SENTINEL: f32 = -7.25;
    let mut out = [vec![SENTINEL; n], vec![SENTINEL; n], vec![SENTINEL; n]];
    tiles::shade_covered(
        &scene,
        &m,
        &surfaces,
        W,
        &covered,
        out.each_mut().map(|c| &mut c[..]),
    )
    .unwrap();
    let mut all = [vec![0.0f32; n], vec![0.0; n], vec![0.0; n]];
    // The sky's positions are infinities and NaN (an infinite projection): `tiles::shade`
    // shades them anyway (and its tiles with sky keep every light); their outputs differ.
    tiles::shade(&scene, &m, &surfaces, W, all.each_mut().map(|c| &mut c[..])).unwrap();
    let mut differ = 0;
    for k in 0..n {
        for c in 0..3 {
            if covered[k] {
                let (a, b) = (out[c][k], all[c][k]);
                assert!(a.is_finite(), "pixel {k}: {a}");
                // Bit for bit where the tile took one pass; the sky's NaN positions keep every
                // light in `tiles::shade`'s tile, so some of its tiles take several passes.
                differ += usize::from(a.to_bits() != b.to_bits());
                assert!(
                    (a - b).abs() <= 1e-5 * b.abs().max(1.0),
                    "pixel {k}: {a} vs {b}"
                );
            } else {
                assert_eq!(
                    out[c][k].to_bits(),
                    SENTINEL.to_bits(),
                    "sky pixel {k} written"
                );
            }
        }
    }
    assert!(
        differ * 100 <= 3 * n,
        "{differ} channels differ in their last bits"
    );
    let _ = DVec3::ZERO;
}

/// A covered tile gives `tiles::shade`'s bits (one pass), and a whole tile of sky costs no
/// shading: its outputs are never written (checked with a NaN position there, which would
/// otherwise keep every light and write NaN).
#[test]
fn covered_points_get_tiles_shade_bits() {
    let (w, h) = (70, 9);
    let n = w * h;
    let x: Vec<f32> = (0..n).map(|i| (i % w) as f32 * 0.05).collect();
    let y: Vec<f32> = (0..n).map(|i| (i / w) as f32 * 0.05).collect();
    let mut z = vec![-1.0f32; n];
    // The top-left tile is sky, with a NaN position in it; the tiles right of it are partly
    // covered (their covered points gathered and shaded alone), the rows below fully.
    let covered: Vec<bool> = (0..n)
        .map(|i| i / w >= 4 || (i % w >= 32 && (i % w + i / w) % 3 != 0))
        .collect();
    z[0] = f32::NAN;
    let (zero, one) = (vec![0.0f32; n], vec![1.0f32; n]);
    let s = Surfaces::new([&x, &y, &z], [&zero, &zero, &one]);
    let lights = [
        Light::point(
            Vec3::new(1.0, 0.2, 0.0),
            Vec3::ONE,
            Attenuation::windowed(1.0).unwrap(),
        ),
        Light::point(
            Vec3::new(3.0, 0.3, 0.0),
            Vec3::ONE,
            Attenuation::windowed(0.8).unwrap(),
        ),
    ];
    let scene = Scene::new(&lights, Viewer::Local(Vec3::new(1.5, 0.2, 3.0)));
    let m = Material::from_coefficients(Vec3::ONE, 0.1, 0.8, 0.4, 16.0);
    let mut a = [vec![5.0f32; n], vec![5.0; n], vec![5.0; n]];
    let mut b = [vec![0.0f32; n], vec![0.0; n], vec![0.0; n]];
    tiles::shade_covered(
        &scene,
        &m,
        &s,
        w,
        &covered,
        a.each_mut().map(|c| &mut c[..]),
    )
    .unwrap();
    tiles::shade(&scene, &m, &s, w, b.each_mut().map(|c| &mut c[..])).unwrap();
    for k in 0..n {
        for c in 0..3 {
            if covered[k] {
                assert_eq!(a[c][k].to_bits(), b[c][k].to_bits(), "point {k}");
            } else {
                assert_eq!(a[c][k], 5.0, "point {k} written");
            }
        }
    }
    assert!(b[0][0].is_nan(), "tiles::shade does shade the NaN point");
    // The mask's length is checked first.
    let r = tiles::shade_covered(
        &scene,
        &m,
        &s,
        w,
        &covered[1..],
        a.each_mut().map(|c| &mut c[..]),
    );
    assert_eq!(
        r,
        Err(phong::Error::LengthMismatch {
            slice: "coverage",
            expected: n,
            found: n - 1
        })
    );
}
