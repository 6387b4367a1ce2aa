//! The procedural G-buffer of `examples/deferred.rs` and `benches/tiles.rs`: spheres on a
//! ground plane, ray-cast from an elevated camera into a 1280 × 720 G-buffer as a GPU would
//! store it (octahedral normals as two f16, RGBA8 albedo, an f32 depth buffer), and 1024
//! colored point lights of windowed reach (radius 0.5 to 2) in a scene about 18 units deep.
//! Deterministic: the same scene every run. Everything the shading sees is in view space
//! (the eye at the origin, looking down -z).

#![allow(dead_code)]

use glam::{Mat4, Vec3, Vec4};
use phong::decode::{self, DepthRange};
use phong::{Attenuation, Light};

pub const W: usize = 1280;
pub const H: usize = 720;
pub const LIGHTS: usize = 1024;
const NEAR: f32 = 0.5;
const FAR: f32 = 40.0;
/// Vertical field of view, radians.
const FOVY: f32 = 1.0;

/// A small deterministic generator (xorshift64*), so the scene is the same every run.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f32 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let x = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d);
        (x >> 40) as f32 / (1u64 << 24) as f32
    }
    fn range(&mut self, a: f32, b: f32) -> f32 {
        a + (b - a) * self.next()
    }
}

/// OpenGL's perspective projection (`gluPerspective`): right-handed, looking down -z, depth to
/// `[-1, 1]`.
pub fn perspective(fovy: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
    let f = 1.0 / (fovy / 2.0).tan();
    Mat4::from_cols_array(&[
        f / aspect,
        0.0,
        0.0,
        0.0,
        0.0,
        f,
        0.0,
        0.0,
        0.0,
        0.0,
        (far + near) / (near - far),
        -1.0,
        0.0,
        0.0,
        2.0 * far * near / (near - far),
        0.0,
    ])
}

/// A sphere of the scene, in view space.
struct Sphere {
    center: Vec3,
    radius: f32,
    albedo: [u8; 4],
}

/// The G-buffer, as a GPU would store it.
pub struct GBuffer {
    /// Octahedral normals, two f16 (bits) per pixel.
    pub normal_u: Vec<u16>,
    pub normal_v: Vec<u16>,
    pub albedo: Vec<[u8; 4]>,
    /// Depth-buffer values in `[0, 1]` (1: nothing hit).
    pub depth: Vec<f32>,
}

/// The ground plane `y = 0`, in world space; the camera looks at it from above.
const EYE: Vec3 = Vec3::new(0.0, 2.6, 2.0);
const TARGET: Vec3 = Vec3::new(0.0, 0.0, -8.0);

/// World to view space.
pub fn view() -> Mat4 {
    // gluLookAt: the camera's right s, up u and forward f as rows, then the eye to the origin.
    let f = (TARGET - EYE).normalize();
    let s = f.cross(Vec3::Y).normalize();
    let u = s.cross(f);
    Mat4::from_cols(
        Vec4::new(s.x, u.x, -f.x, 0.0),
        Vec4::new(s.y, u.y, -f.y, 0.0),
        Vec4::new(s.z, u.z, -f.z, 0.0),
        Vec4::new(-s.dot(EYE), -u.dot(EYE), f.dot(EYE), 1.0),
    )
}

fn scene_spheres() -> Vec<Sphere> {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut out = Vec::new();
    for row in 0..7 {
        for col in 0..9 {
            let radius = rng.range(0.25, 0.7);
            let z = -1.0 - row as f32 * 2.5 - rng.range(0.0, 1.0);
            let x = (col as f32 - 4.0) * (0.9 + 0.08 * -z) + rng.range(-0.4, 0.4);
            let c = |r: &mut Rng| (r.range(0.3, 1.0) * 255.0) as u8;
            out.push(Sphere {
                center: Vec3::new(x, radius, z),
                radius,
                albedo: [c(&mut rng), c(&mut rng), c(&mut rng), 255],
            });
        }
    }
    out
}

/// Ray-casts the scene (world space) into the G-buffer (view space).
fn rasterize(spheres: &[Sphere], proj: Mat4) -> GBuffer {
    let n = W * H;
    let mut g = GBuffer {
        normal_u: vec![0; n],
        normal_v: vec![0; n],
        albedo: vec![[0; 4]; n],
        depth: vec![1.0; n],
    };
    let view = view();
    let to_world = view.inverse();
    let t = (FOVY / 2.0).tan();
    let aspect = W as f32 / H as f32;
    let f16 = |x: f32| half::f16::from_f32(x).to_bits();
    for j in 0..H {
        for i in 0..W {
            let x = (2 * i + 1) as f32 / W as f32 - 1.0;
            let y = 1.0 - (2 * j + 1) as f32 / H as f32;
            let dir = to_world
                .transform_vector3(Vec3::new(x * t * aspect, y * t, -1.0))
                .normalize();
            let mut best = (f32::INFINITY, Vec3::Y, [0u8; 4]);
            if dir.y < 0.0 {
                let s = -EYE.y / dir.y;
                let p = EYE + dir * s;
                let check = ((p.x.floor() + p.z.floor()) as i32).rem_euclid(2) == 0;
                let a = if check {
                    [200, 200, 190, 255]
                } else {
                    [90, 90, 100, 255]
                };
                best = (s, Vec3::Y, a);
            }
            for sp in spheres {
                // |o + s dir - c|² = r², |dir| = 1.
                let oc = EYE - sp.center;
                let b = dir.dot(oc);
                let disc = b * b - oc.length_squared() + sp.radius * sp.radius;
                if disc >= 0.0 {
                    let s = -b - disc.sqrt();
                    if s > 0.0 && s < best.0 {
                        best = (s, (EYE + dir * s - sp.center) / sp.radius, sp.albedo);
                    }
                }
            }
            let k = j * W + i;
            let p = view.transform_point3(EYE + dir * best.0);
            let normal = if best.0.is_finite() && p.z > -FAR {
                let clip = proj * p.extend(1.0);
                g.depth[k] = (clip.z / clip.w) * 0.5 + 0.5;
                g.albedo[k] = best.2;
                view.transform_vector3(best.1).normalize()
            } else {
                // Nothing hit: the far plane, facing the viewer.
                Vec3::Z
            };
            let (u, v) = octahedral_encode(normal);
            g.normal_u[k] = f16(u);
            g.normal_v[k] = f16(v);
        }
    }
    g
}

/// The octahedral encode (the inverse of `decode::octahedral`).
fn octahedral_encode(n: Vec3) -> (f32, f32) {
    let s = |t: f32| if t >= 0.0 { 1.0 } else { -1.0 };
    let l1 = n.x.abs() + n.y.abs() + n.z.abs();
    let (u, v) = (n.x / l1, n.y / l1);
    if n.z < 0.0 {
        ((1.0 - v.abs()) * s(u), (1.0 - u.abs()) * s(v))
    } else {
        (u, v)
    }
}

/// `LIGHTS` colored point lights of windowed reach, radius 0.5 to 2, over the ground from
/// `z = 0` to `z = -18` (world space), in view space.
pub fn lights() -> Vec<Light> {
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    let view = view();
    (0..LIGHTS)
        .map(|_| {
            let z = rng.range(-18.0, 0.0);
            let half_w = 3.0 + 0.6 * -z;
            let p = Vec3::new(rng.range(-half_w, half_w), rng.range(0.05, 1.5), z);
            let hue = rng.next() * 6.0;
            let c = Vec3::new(
                (hue - 3.0).abs() - 1.0,
                2.0 - (hue - 2.0).abs(),
                2.0 - (hue - 4.0).abs(),
            )
            .clamp(Vec3::ZERO, Vec3::ONE);
            let radius = rng.range(0.5, 2.0);
            Light::point(
                view.transform_point3(p),
                c * 1.5,
                Attenuation::windowed(radius).expect("radius > 0"),
            )
        })
        .collect()
}

/// The projection of the camera.
pub fn projection() -> Mat4 {
    perspective(FOVY, W as f32 / H as f32, NEAR, FAR)
}

/// The G-buffer of the scene.
pub fn gbuffer() -> GBuffer {
    rasterize(&scene_spheres(), projection())
}

/// The decoded G-buffer: what `Surfaces` borrows.
pub struct Decoded {
    pub uv: [Vec<f32>; 2],
    pub normal: [Vec<f32>; 3],
    pub albedo: [Vec<f32>; 3],
    pub position: [Vec<f32>; 3],
}

impl Decoded {
    pub fn new() -> Self {
        let n = W * H;
        let z = || vec![0.0f32; n];
        Decoded {
            uv: [z(), z()],
            normal: [z(), z(), z()],
            albedo: [z(), z(), z()],
            position: [z(), z(), z()],
        }
    }

    /// Decodes `g`: f16 to f32, octahedral normals, RGBA8 albedo, view-space positions.
    pub fn decode(&mut self, g: &GBuffer, inverse_projection: Mat4) -> Result<(), phong::Error> {
        let [u, v] = &mut self.uv;
        decode::f16_to_f32(&g.normal_u, u)?;
        decode::f16_to_f32(&g.normal_v, v)?;
        decode::octahedral_normals([u, v], self.normal.each_mut().map(|c| &mut c[..]))?;
        decode::rgba8(&g.albedo, self.albedo.each_mut().map(|c| &mut c[..]))?;
        decode::view_positions(
            inverse_projection,
            DepthRange::MinusOneToOne,
            W,
            &g.depth,
            self.position.each_mut().map(|c| &mut c[..]),
        )
    }

    /// The surfaces: positions, normals, albedo.
    pub fn surfaces(&self) -> phong::batch::Surfaces<'_> {
        fn s(a: &[Vec<f32>; 3]) -> [&[f32]; 3] {
            [a[0].as_slice(), a[1].as_slice(), a[2].as_slice()]
        }
        phong::batch::Surfaces {
            albedo: Some(s(&self.albedo)),
            ..phong::batch::Surfaces::new(s(&self.position), s(&self.normal))
        }
    }
}
