//! The properties the fuzz targets check, shared by `fuzz/fuzz_targets/*.rs` (libFuzzer) and by
//! `tests/fuzz_corpus.rs` (plain `cargo test`, replaying `fuzz/corpus/*/`), so that an input
//! that once broke a property stays in the corpus and keeps being checked on stable.
//!
//! Each entry point ([`batch_shade`], [`normal_matrix`], [`attenuation`]) decodes arbitrary
//! bytes with a tiny [`Reader`] (missing bytes read as zero, so every byte string is an input)
//! into parameters of every kind, valid and invalid, and panics if a property fails. The
//! decoders favour the values the crate is built for (small grid values, unit normals, colours
//! in `[0, 2]`), but mix in IEEE specials, raw bit patterns and points a hair away from a light
//! or the eye, so that the fuzzer reaches the edges.
//!
//! # The finite domain of `batch_shade`
//! The crate's docs promise finite, `shade_point`-close results without stating for which
//! inputs. The properties "finite", "non-negative for non-negative colours" and "within the
//! bound of `shade_point`" are checked for the points of [`Domain`]:
//!
//! - every parameter valid (`Scene::validate`, `Material::validate`, `Surfaces::validate`);
//! - every position (points, point lights, a local eye) and every colour (material, back
//!   material, lights, global ambient, albedo) and visibility with components of magnitude
//!   `<= 2^20`;
//! - normals of length in `[0.5, 1 + 2^-20]` (unit-ish: an `f32`-normalized vector may be an
//!   ulp longer than 1);
//! - unclamped attenuation ([`Attenuation::unclamped`]) only with `c1 >= 2^-20` (with `c1 = 0`
//!   the factor reaches `f32::MAX` by design, and any colour overflows it);
//!
//! Outside the domain only "no panic", "errors exactly as documented, nothing written", "`f32`
//! lanes bit-identical to `shade_point`" and "`shade` is `primary + secondary`" are checked.
//!
//! # The bound against `shade_point`
//! `batch`'s docs promise `|batch - shade_point| <= 2^-16 · S` per channel, `S` the sum of the
//! magnitudes of the terms. `S` is not exposed, so [`magnitude`] computes an upper bound
//! `Ŝ >= S` from the parameters alone, per channel `c`:
//!
//! ```text
//! Ŝ = |e| + |g||ma| a
//!   + Σ_lights A_l ( |la||ma| a + |v_l| ( |ld||md| a |N| + |ls||ms| k P ) )
//! ```
//!
//! (`e, ma, md, ms` the material's colours, the larger of front and back where two-sided;
//! `g` the global ambient, `a` the albedo, `la, ld, ls` the light's colours, `v_l` the
//! visibility; `A_l` the attenuation's largest value: `1` for the clamped kinds and directional
//! lights, `1/c1` unclamped; the spot factor is `<= 1`; `|N·L| <= |N|`; `k = (n + 8)/(8π)` for
//! `NormalizedBlinnPhong`, else `1`; `P = max(1, |N|)^512 >= spec^n`, since `N·H`, `R·V <= |N|`
//! for unit `L`, `V`). The check is `|batch - shade_point| <= 2^-16 · (1 + Ŝ)`, which is implied
//! by the documented bound. With visibility, no scalar entry point exists: the reference is
//! `shade_point` with each light's diffuse and specular colours multiplied by the point's
//! visibility, which differs from the kernel's `w · v · ...` by a few ulps of `Ŝ` only.

#![allow(
    dead_code,
    clippy::too_many_lines,
    clippy::many_single_char_names,
    clippy::type_complexity
)]

use std::vec::Vec;

use phong::batch::{self, Surfaces};
use phong::glam::{Affine3A, DMat3, DVec3, Mat3, Mat4, Vec3};
use phong::wide::{f32x4, f32x8, f32x16};
use phong::{
    Attenuation, Error, Lane, Light, Material, NormalMatrix, Param, Scene, Source, Specular, Spot,
    SpotEdge, Vec3x, Viewer,
};
use phong_reference::tolerance;

/// `f32`'s unit roundoff, `2^-24`.
pub const U: f64 = 1.0 / 16_777_216.0;
/// `2^20`: the domain's largest magnitude.
pub const BIG: f32 = 1_048_576.0;
/// `2^-20`.
pub const TINY: f32 = 1.0 / 1_048_576.0;
/// The smallest `f32` subnormal, `2^-149`.
const DENORM: f64 = 1.401_298_464_324_817e-45;

/// A NaN with a payload no arithmetic makes: what output buffers are pre-filled with.
const SENTINEL: u32 = 0x7fc0_5eed;

// --------------------------------------------------------------------------------------------
// Decoding
// --------------------------------------------------------------------------------------------

/// Reads bytes front to back; past the end every read is zero.
pub struct Reader<'a> {
    data: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    /// A reader over `data`.
    pub fn new(data: &'a [u8]) -> Self {
        Reader { data, pos: 0 }
    }
    /// The next byte (0 past the end).
    pub fn u8(&mut self) -> u8 {
        let b = self.data.get(self.pos).copied().unwrap_or(0);
        self.pos = self.pos.saturating_add(1);
        b
    }
    /// The next byte as a signed one.
    pub fn i8(&mut self) -> i8 {
        self.u8() as i8
    }
    /// Two bytes, little-endian.
    pub fn u16(&mut self) -> u16 {
        u16::from_le_bytes([self.u8(), self.u8()])
    }
    /// Four bytes, little-endian.
    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }
    /// An `f32` from four bytes of raw bits.
    pub fn raw(&mut self) -> f32 {
        f32::from_bits(self.u32())
    }
    /// A flag from the low bit of a byte.
    pub fn bool(&mut self) -> bool {
        self.u8() & 1 == 1
    }
}

/// The IEEE and domain edges.
const SPECIAL: [f32; 26] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    2.0,
    128.0,
    90.0,
    BIG,
    -BIG,
    TINY,
    f32::MIN_POSITIVE,
    -f32::MIN_POSITIVE,
    f32::from_bits(1),
    f32::MAX,
    f32::MIN,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::NAN,
    f32::EPSILON,
    1.0 - f32::EPSILON / 2.0,
    1.0 + f32::EPSILON,
    3.4e19,
    1e-30,
    4.0 * f32::MIN_POSITIVE,
    1.0e-20,
];

fn special(r: &mut Reader) -> f32 {
    SPECIAL[r.u8() as usize % SPECIAL.len()]
}

/// `2^-k`, exact (also for subnormal results).
fn exp2_neg(k: u32) -> f32 {
    f32::powi(2.0, -(k as i32))
}

/// A scalar: grid values times `scale` mostly, sometimes a special or raw bits.
fn scalar(r: &mut Reader, scale: f32) -> f32 {
    match r.u8() {
        0..=127 => f32::from(r.i8()) * scale / 16.0,
        128..=191 => f32::from(r.u16() as i16) * scale / 8192.0,
        192..=231 => special(r),
        _ => r.raw(),
    }
}

fn vec3_with(r: &mut Reader, mut f: impl FnMut(&mut Reader) -> f32) -> Vec3 {
    let x = f(r);
    let y = f(r);
    let z = f(r);
    Vec3::new(x, y, z)
}

/// A colour: `[0, 2)` mostly, some signed, some specials or raw bits.
fn color(r: &mut Reader) -> Vec3 {
    match r.u8() {
        0..=19 => Vec3::ZERO,
        20..=179 => vec3_with(r, |r| f32::from(r.u8()) / 128.0),
        180..=219 => vec3_with(r, |r| f32::from(r.i8()) / 64.0),
        220..=239 => vec3_with(r, |r| scalar(r, 1.0)),
        _ => vec3_with(r, |r| r.raw()),
    }
}

/// A shininess or spot exponent: integers and fractions of `[0, 128]`, and invalid ones.
fn exponent(r: &mut Reader) -> f32 {
    match r.u8() {
        0..=119 => f32::from(r.u8() % 129),
        120..=219 => f32::from(r.u16()) / 65535.0 * 128.0,
        220..=239 => [0.0, 128.0, 0.5, 1.0, 1e-6, 127.99, 64.5, 0.01][r.u8() as usize % 8],
        _ => scalar(r, 64.0),
    }
}

/// A position: grid values in `[-16, 16]`, a tiny offset from an anchor (a light, the eye, the
/// origin), specials or raw bits.
fn position(r: &mut Reader, anchors: &[Vec3]) -> Vec3 {
    match r.u8() {
        0..=159 => vec3_with(r, |r| f32::from(r.i8()) / 8.0),
        160..=199 => {
            let a = if anchors.is_empty() {
                Vec3::ZERO
            } else {
                anchors[r.u8() as usize % anchors.len()]
            };
            let s = exp2_neg(u32::from(r.u8() % 150));
            a + vec3_with(r, |r| f32::from(r.i8())) * s
        }
        200..=229 => vec3_with(r, |r| scalar(r, 4.0)),
        _ => vec3_with(r, |r| r.raw()),
    }
}

/// A direction (any length; zero sometimes).
fn direction(r: &mut Reader) -> Vec3 {
    match r.u8() {
        0..=199 => vec3_with(r, |r| f32::from(r.i8())),
        200..=229 => vec3_with(r, |r| scalar(r, 1.0)),
        _ => vec3_with(r, |r| r.raw()),
    }
}

/// A normal: `f32`-normalized grid directions of length 1 or in `[0.5, 1]`, and others.
fn normal(r: &mut Reader) -> Vec3 {
    match r.u8() {
        0..=179 => {
            let v = vec3_with(r, |r| f32::from(r.i8()));
            let v = if v == Vec3::ZERO {
                Vec3::Z
            } else {
                v.normalize()
            };
            let s = match r.u8() {
                0..=127 => 1.0,
                b => 0.5 + f32::from(b - 128) / 254.0,
            };
            v * s
        }
        180..=199 => vec3_with(r, |r| f32::from(r.i8()) / 64.0),
        200..=229 => vec3_with(r, |r| scalar(r, 1.0)),
        _ => vec3_with(r, |r| r.raw()),
    }
}

fn visibility(r: &mut Reader) -> f32 {
    match r.u8() {
        0..=99 => 1.0,
        100..=149 => 0.0,
        150..=229 => f32::from(r.u8()) / 255.0,
        230..=244 => f32::from(r.i8()) / 32.0,
        _ => scalar(r, 1.0),
    }
}

fn coefficient(r: &mut Reader) -> f32 {
    match r.u8() {
        0..=63 => 0.0,
        64..=191 => f32::from(r.u8()) / 64.0,
        192..=223 => f32::from(r.u16()) / 65536.0,
        _ => scalar(r, 1.0),
    }
}

/// The rows of the range table `Attenuation::for_range` documents exactly.
const TABLE_ROWS: [[f32; 3]; 12] = [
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

fn range(r: &mut Reader) -> f32 {
    match r.u8() {
        0..=99 => f32::from(r.u16()) / 8.0,
        100..=149 => TABLE_ROWS[r.u8() as usize % 12][0],
        150..=199 => f32::from(r.u8()) / 16.0,
        _ => scalar(r, 64.0),
    }
}

fn attenuation_of(r: &mut Reader) -> Attenuation {
    match r.u8() % 8 {
        0 | 1 => Attenuation::NONE,
        2 | 3 => {
            let (a, b, c) = (coefficient(r), coefficient(r), coefficient(r));
            Attenuation::new(a, b, c).unwrap_or(Attenuation::NONE)
        }
        4 | 5 => {
            let (a, b, c) = (coefficient(r), coefficient(r), coefficient(r));
            Attenuation::unclamped(a, b, c).unwrap_or(Attenuation::NONE)
        }
        6 => Attenuation::for_range(range(r)).unwrap_or(Attenuation::NONE),
        _ => Attenuation::windowed(range(r)).unwrap_or(Attenuation::NONE),
    }
}

fn spot_of(r: &mut Reader) -> (Option<Spot>, SpotEdge) {
    let spot = match r.u8() % 4 {
        0 | 1 => None,
        2 => {
            let d = direction(r);
            let deg = match r.u8() {
                0..=199 => f32::from(r.u8() % 91),
                200..=229 => f32::from(r.u16()) / 65535.0 * 90.0,
                _ => scalar(r, 32.0),
            };
            Spot::from_degrees(d, deg, exponent(r)).ok()
        }
        _ => {
            let direction = direction(r);
            let cos_cutoff = match r.u8() {
                0..=199 => f32::from(r.u16()) / 65535.0,
                _ => scalar(r, 0.25),
            };
            Some(Spot {
                direction,
                cos_cutoff,
                exponent: exponent(r),
            })
        }
    };
    let edge = match r.u8() % 4 {
        0 | 1 => SpotEdge::Hard,
        2 => {
            let c = spot.map_or(0.5, |s| s.cos_cutoff);
            let t = (f32::from(r.u8()) + 1.0) / 256.0;
            SpotEdge::Smooth {
                cos_inner: c + t * (1.0 - c),
            }
        }
        _ => SpotEdge::Smooth {
            cos_inner: scalar(r, 0.25),
        },
    };
    (spot, edge)
}

fn light_of(r: &mut Reader, anchors: &[Vec3]) -> Light {
    let source = if r.u8() < 160 {
        Source::Point(position(r, anchors))
    } else {
        Source::Directional(direction(r))
    };
    let ambient = if r.u8() < 160 { Vec3::ZERO } else { color(r) };
    let diffuse = color(r);
    let specular = if r.u8() < 64 { diffuse } else { color(r) };
    let attenuation = attenuation_of(r);
    let (spot, spot_edge) = spot_of(r);
    Light {
        source,
        ambient,
        diffuse,
        specular,
        attenuation,
        spot,
        spot_edge,
    }
}

fn material_of(r: &mut Reader) -> Material {
    Material {
        emissive: if r.u8() < 160 { Vec3::ZERO } else { color(r) },
        ambient: color(r),
        diffuse: color(r),
        specular: color(r),
        shininess: exponent(r),
    }
}

/// `v` resized to `len` (padding with `0.25`).
fn resized(mut v: Vec<f32>, len: usize) -> Vec<f32> {
    v.resize(len, 0.25);
    v
}

// --------------------------------------------------------------------------------------------
// batch_shade
// --------------------------------------------------------------------------------------------

/// A decoded `batch_shade` input: owned scene, material, surfaces and output lengths.
#[derive(Clone, Debug)]
pub struct BatchCase {
    pub lights: Vec<Light>,
    pub ambient: Vec3,
    pub viewer: Viewer,
    pub specular: Specular,
    pub two_sided: bool,
    pub back: Option<Material>,
    pub material: Material,
    pub position: [Vec<f32>; 3],
    pub normal: [Vec<f32>; 3],
    pub albedo: Option<[Vec<f32>; 3]>,
    pub visibility: Option<Vec<Vec<f32>>>,
    /// Lengths of `out` (`shade`) and `primary` (`shade_split`).
    pub out_len: [usize; 3],
    /// Lengths of `secondary` (`shade_split`).
    pub sec_len: [usize; 3],
}

impl BatchCase {
    /// Decodes any bytes.
    pub fn decode(data: &[u8]) -> Self {
        let r = &mut Reader::new(data);
        let count = match r.u8() {
            b @ 0..=239 => 1 + usize::from(b % 8),
            b => 9 + usize::from(b % 12),
        };
        let viewer = if r.u8() < 128 {
            Viewer::Local(position(r, &[]))
        } else {
            Viewer::Infinite(direction(r))
        };
        let mut anchors = vec![Vec3::ZERO];
        if let Viewer::Local(e) = viewer {
            anchors.push(e);
        }
        let mut lights = Vec::new();
        for _ in 0..count {
            let l = light_of(r, &anchors);
            if let Source::Point(p) = l.source {
                anchors.push(p);
            }
            lights.push(l);
        }
        let ambient = if r.u8() < 128 {
            Vec3::ZERO
        } else {
            color(r) * 0.25
        };
        let specular = match r.u8() % 3 {
            0 => Specular::BlinnPhong,
            1 => Specular::Phong,
            _ => Specular::NormalizedBlinnPhong,
        };
        let flags = r.u8();
        let two_sided = flags & 1 != 0;
        let back = if flags & 2 != 0 {
            Some(material_of(r))
        } else {
            None
        };
        let material = material_of(r);
        let n = usize::from(r.u8() % 68);
        let has_albedo = r.u8() < 128;
        let has_vis = r.u8() < 96;
        let mut position = [vec![], vec![], vec![]];
        let mut normals = [vec![], vec![], vec![]];
        let mut albedo = [vec![], vec![], vec![]];
        let mut vis = vec![vec![]; count];
        for _ in 0..n {
            let p = self::position(r, &anchors);
            let nn = normal(r);
            for c in 0..3 {
                position[c].push(p[c]);
                normals[c].push(nn[c]);
            }
            if has_albedo {
                let a = color(r);
                for c in 0..3 {
                    albedo[c].push(a[c]);
                }
            }
            if has_vis {
                for v in &mut vis {
                    v.push(visibility(r));
                }
            }
        }
        // Mismatched lengths, now and then.
        let mut lens = [n; 16];
        if r.u8() >= 224 {
            let which = usize::from(r.u8() % 16);
            let delta = 1 + usize::from(r.u8() % 3);
            lens[which] = if r.bool() {
                n + delta
            } else {
                n.saturating_sub(delta)
            };
        }
        let [p0, p1, p2] = position;
        let position = [p0, resized(p1, lens[0]), resized(p2, lens[1])];
        let [n0, n1, n2] = normals;
        let normal = [
            resized(n0, lens[2]),
            resized(n1, lens[3]),
            resized(n2, lens[4]),
        ];
        let albedo = has_albedo.then(|| {
            let [a0, a1, a2] = albedo;
            [
                resized(a0, lens[5]),
                resized(a1, lens[6]),
                resized(a2, lens[7]),
            ]
        });
        let visibility = has_vis.then(|| {
            let mut vis = vis;
            if lens[8] > n {
                vis.push(vec![1.0; n]);
            } else if lens[8] < n {
                vis.pop();
            }
            if let Some(first) = vis.first_mut() {
                first.resize(lens[9], 0.5);
            }
            vis
        });
        BatchCase {
            lights,
            ambient,
            viewer,
            specular,
            two_sided,
            back,
            material,
            position,
            normal,
            albedo,
            visibility,
            out_len: [lens[10], lens[11], lens[12]],
            sec_len: [lens[13], lens[14], lens[15]],
        }
    }

    /// The scene, borrowing the lights.
    pub fn scene(&self) -> Scene<'_> {
        Scene {
            lights: &self.lights,
            ambient: self.ambient,
            viewer: self.viewer,
            specular: self.specular,
            two_sided: self.two_sided,
            back: self.back,
        }
    }

    /// The materials in play: the front one, and the back one under two-sided lighting.
    fn materials(&self) -> Vec<Material> {
        let mut m = vec![self.material];
        if let (true, Some(b)) = (self.two_sided, self.back) {
            m.push(b);
        }
        m
    }

    /// Point `i`: `(position, normal, albedo, visibility)`.
    fn point(&self, i: usize) -> (Vec3, Vec3, Vec3, Option<Vec<f32>>) {
        let at = |s: &[Vec<f32>; 3]| Vec3::new(s[0][i], s[1][i], s[2][i]);
        let albedo = self.albedo.as_ref().map_or(Vec3::ONE, at);
        let vis = self
            .visibility
            .as_ref()
            .map(|v| v.iter().map(|s| s[i]).collect());
        (at(&self.position), at(&self.normal), albedo, vis)
    }

    /// Whether the scene and material are inside the [`Domain`] (the per-point part aside).
    fn scene_in_domain(&self) -> bool {
        let lights_ok = self.lights.iter().all(|l| {
            let source_ok = match l.source {
                Source::Point(p) => small3(p),
                Source::Directional(_) => true,
            };
            let att_ok = l.attenuation.is_clamped()
                || l.attenuation.coefficients().is_some_and(|c| c[0] >= TINY);
            source_ok && att_ok && small3(l.ambient) && small3(l.diffuse) && small3(l.specular)
        });
        let viewer_ok = match self.viewer {
            Viewer::Local(e) => small3(e),
            Viewer::Infinite(_) => true,
        };
        let materials_ok = self.materials().iter().all(|m| {
            small3(m.emissive) && small3(m.ambient) && small3(m.diffuse) && small3(m.specular)
        });
        lights_ok && viewer_ok && materials_ok && small3(self.ambient)
    }

    /// Whether point `i` is inside the [`Domain`] (given a scene inside it).
    fn point_in_domain(&self, p: Vec3, n: Vec3, albedo: Vec3, vis: Option<&[f32]>) -> bool {
        let len = n.as_dvec3().length();
        small3(p)
            && (0.5..=1.0 + f64::from(TINY)).contains(&len)
            && small3(albedo)
            && vis.is_none_or(|v| v.iter().all(|x| x.abs() <= BIG))
    }

    /// Whether every colour of the scene and material is `>= 0`.
    fn colours_non_negative(&self) -> bool {
        let nn = |v: Vec3| v.cmpge(Vec3::ZERO).all();
        self.lights
            .iter()
            .all(|l| nn(l.ambient) && nn(l.diffuse) && nn(l.specular))
            && self
                .materials()
                .iter()
                .all(|m| nn(m.emissive) && nn(m.ambient) && nn(m.diffuse) && nn(m.specular))
            && nn(self.ambient)
    }

    /// The reference for one point: `shade_point_split` (with the visibility folded into the
    /// lights' colours, if any).
    fn reference(&self, p: Vec3, n: Vec3, albedo: Vec3, vis: Option<&[f32]>) -> (Vec3, Vec3) {
        match vis {
            None => phong::shade_point_split(&self.scene(), &self.material, p, n, albedo),
            Some(v) => {
                let lights: Vec<Light> = self
                    .lights
                    .iter()
                    .zip(v)
                    .map(|(l, &v)| Light {
                        diffuse: l.diffuse * v,
                        specular: l.specular * v,
                        ..*l
                    })
                    .collect();
                let scene = Scene {
                    lights: &lights,
                    ..self.scene()
                };
                phong::shade_point_split(&scene, &self.material, p, n, albedo)
            }
        }
    }

    /// Runs every batch entry point and checks the properties (see the module docs).
    pub fn check(&self) {
        let scene = self.scene();
        let m = &self.material;
        let vis_refs: Option<Vec<&[f32]>> = self
            .visibility
            .as_ref()
            .map(|v| v.iter().map(Vec::as_slice).collect());
        let surf = Surfaces {
            albedo: self.albedo.as_ref().map(s3),
            visibility: vis_refs.as_deref(),
            ..Surfaces::new(s3(&self.position), s3(&self.normal))
        };
        let k = self.lights.len();
        let valid = scene
            .validate()
            .and_then(|()| m.validate())
            .and_then(|()| surf.validate(k));
        // `Surfaces::validate` agrees with the lengths as decoded.
        let n = self.position[0].len();
        if let Ok(len) = valid {
            assert_eq!(len, n);
        }
        let total = valid.and_then(|n| lengths(&self.out_len, ["out[0]", "out[1]", "out[2]"], n));
        let split = valid.and_then(|n| {
            lengths(&self.out_len, ["primary[0]", "primary[1]", "primary[2]"], n)?;
            lengths(
                &self.sec_len,
                ["secondary[0]", "secondary[1]", "secondary[2]"],
                n,
            )
        });

        let t = |name, f: &dyn Fn([&mut [f32]; 3]) -> Result<(), Error>| {
            run_total(name, self.out_len, total, f)
        };
        let sp = |name, f: &dyn Fn([&mut [f32]; 3], [&mut [f32]; 3]) -> Result<(), Error>| {
            run_split(name, self.out_len, self.sec_len, split, f)
        };
        let outs = [
            (
                "shade",
                t("shade", &|o| batch::shade(&scene, m, &surf, o)),
                sp("shade_split", &|p, s| {
                    batch::shade_split(&scene, m, &surf, p, s)
                }),
            ),
            (
                "f32",
                t("shade_lanes::<f32>", &|o| {
                    batch::shade_lanes::<f32>(&scene, m, &surf, o)
                }),
                sp("shade_split_lanes::<f32>", &|p, s| {
                    batch::shade_split_lanes::<f32>(&scene, m, &surf, p, s)
                }),
            ),
            (
                "f32x4",
                t("shade_lanes::<f32x4>", &|o| {
                    batch::shade_lanes::<f32x4>(&scene, m, &surf, o)
                }),
                sp("shade_split_lanes::<f32x4>", &|p, s| {
                    batch::shade_split_lanes::<f32x4>(&scene, m, &surf, p, s)
                }),
            ),
            (
                "f32x8",
                t("shade_lanes::<f32x8>", &|o| {
                    batch::shade_lanes::<f32x8>(&scene, m, &surf, o)
                }),
                sp("shade_split_lanes::<f32x8>", &|p, s| {
                    batch::shade_split_lanes::<f32x8>(&scene, m, &surf, p, s)
                }),
            ),
            (
                "f32x16",
                t("shade_lanes::<f32x16>", &|o| {
                    batch::shade_lanes::<f32x16>(&scene, m, &surf, o)
                }),
                sp("shade_split_lanes::<f32x16>", &|p, s| {
                    batch::shade_split_lanes::<f32x16>(&scene, m, &surf, p, s)
                }),
            ),
        ];
        if total.is_err() || split.is_err() {
            return;
        }
        let scene_ok = self.scene_in_domain();
        let non_negative = self.colours_non_negative();
        for i in 0..n {
            let (p, nrm, albedo, vis) = self.point(i);
            let vis = vis.as_deref();
            let (rp, rs) = self.reference(p, nrm, albedo, vis);
            let rt = rp + rs;
            if vis.is_none() {
                let whole = phong::shade_point(&scene, m, p, nrm, albedo);
                assert!(
                    same3(whole, rt),
                    "point {i}: shade_point {whole} != primary + secondary {rt}"
                );
            }
            let in_domain = scene_ok && self.point_in_domain(p, nrm, albedo, vis);
            let tol = in_domain.then(|| {
                let s = magnitude(&scene, m, p, nrm, albedo, vis);
                (s.map(|s| (1.0 + s) * tolerance::LANES), s)
            });
            let non_negative = non_negative
                && albedo.cmpge(Vec3::ZERO).all()
                && vis.is_none_or(|v| v.iter().all(|&x| x >= 0.0));
            for (lanes, tot, spl) in &outs {
                let (Some(tot), Some((pri, sec))) = (tot, spl) else {
                    unreachable!("valid input, no output");
                };
                let got = at(tot, i);
                let (gp, gs) = (at(pri, i), at(sec, i));
                // `shade` writes `primary + secondary` (module docs of `batch`, `shade_split`).
                assert!(
                    same3(got, gp + gs),
                    "{lanes} point {i}: shade {got} != shade_split's sum {}",
                    gp + gs
                );
                // f32 lanes are shade_point, bit for bit (without visibility, where shade_point
                // is the same computation).
                if *lanes == "f32" && vis.is_none() {
                    assert!(
                        same3(got, rt) && same3(gp, rp) && same3(gs, rs),
                        "f32 lanes point {i}: {got} ({gp} + {gs}) != shade_point {rt} ({rp} + {rs})\n{self:?}"
                    );
                }
                let Some((tol, bound)) = tol else { continue };
                // No channel exceeds the sum of the magnitudes of its terms.
                for c in 0..3 {
                    let w = f64::from(rt[c])
                        .abs()
                        .max(f64::from(rp[c]).abs())
                        .max(f64::from(rs[c]).abs());
                    assert!(
                        w <= bound[c] * (1.0 + 1.0 / 1024.0) + 1e-30,
                        "point {i} channel {c}: shade_point {rt} ({rp} + {rs}) exceeds the sum of the magnitudes of the terms, {:e}\n{self:?}",
                        bound[c]
                    );
                }
                for (what, g, w) in [
                    ("total", got, rt),
                    ("primary", gp, rp),
                    ("secondary", gs, rs),
                ] {
                    for c in 0..3 {
                        let (g, w) = (g[c], w[c]);
                        assert!(
                            g.is_finite() && w.is_finite(),
                            "{lanes} point {i} {what}[{c}]: not finite: batch {g}, shade_point {w}\n{self:?}"
                        );
                        if non_negative {
                            assert!(
                                g >= 0.0 && w >= 0.0,
                                "{lanes} point {i} {what}[{c}]: negative from non-negative colours: batch {g}, shade_point {w}\n{self:?}"
                            );
                        }
                        let diff = (f64::from(g) - f64::from(w)).abs();
                        assert!(
                            diff <= tol[c],
                            "{lanes} point {i} {what}[{c}]: batch {g} vs shade_point {w}: |diff| {diff:e} > 2^-16 (1 + S) = {:e}\n{self:?}",
                            tol[c]
                        );
                    }
                }
            }
        }
    }
}

fn s3(v: &[Vec<f32>; 3]) -> [&[f32]; 3] {
    [v[0].as_slice(), v[1].as_slice(), v[2].as_slice()]
}

fn small3(v: Vec3) -> bool {
    v.abs().cmple(Vec3::splat(BIG)).all()
}

fn same(a: f32, b: f32) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

fn same3(a: Vec3, b: Vec3) -> bool {
    (0..3).all(|c| same(a[c], b[c]))
}

fn at(o: &[Vec<f32>; 3], i: usize) -> Vec3 {
    Vec3::new(o[0][i], o[1][i], o[2][i])
}

/// `Ok(n)` if every length is `n`, else the `LengthMismatch` for the first that is not.
fn lengths(lens: &[usize; 3], names: [&'static str; 3], n: usize) -> Result<usize, Error> {
    for (&found, slice) in lens.iter().zip(names) {
        if found != n {
            return Err(Error::LengthMismatch {
                slice,
                expected: n,
                found,
            });
        }
    }
    Ok(n)
}

fn sentinel(lens: [usize; 3]) -> [Vec<f32>; 3] {
    lens.map(|n| vec![f32::from_bits(SENTINEL); n])
}

fn untouched(o: &[Vec<f32>; 3]) -> bool {
    o.iter().flatten().all(|x| x.to_bits() == SENTINEL)
}

/// Runs a `shade`-like entry point on sentinel-filled outputs: `Some(outputs)` if it must
/// succeed, `None` after checking the error and that nothing was written.
fn run_total(
    name: &str,
    lens: [usize; 3],
    expected: Result<usize, Error>,
    f: &dyn Fn([&mut [f32]; 3]) -> Result<(), Error>,
) -> Option<[Vec<f32>; 3]> {
    let mut o = sentinel(lens);
    let [a, b, c] = &mut o;
    let got = f([a, b, c]);
    match expected {
        Err(e) => {
            assert_eq!(got, Err(e), "{name}: wrong result");
            assert!(untouched(&o), "{name}: wrote output, then returned {e:?}");
            None
        }
        Ok(_) => {
            assert_eq!(got, Ok(()), "{name}: rejected a valid input");
            Some(o)
        }
    }
}

type Pair = ([Vec<f32>; 3], [Vec<f32>; 3]);

/// [`run_total`] for a `shade_split`-like entry point.
fn run_split(
    name: &str,
    plens: [usize; 3],
    slens: [usize; 3],
    expected: Result<usize, Error>,
    f: &dyn Fn([&mut [f32]; 3], [&mut [f32]; 3]) -> Result<(), Error>,
) -> Option<Pair> {
    let (mut p, mut s) = (sentinel(plens), sentinel(slens));
    let [s0, s1, s2] = &mut s;
    let got = f(p.each_mut().map(|c| &mut c[..]), [s0, s1, s2]);
    match expected {
        Err(e) => {
            assert_eq!(got, Err(e), "{name}: wrong result");
            assert!(
                untouched(&p) && untouched(&s),
                "{name}: wrote output, then returned {e:?}"
            );
            None
        }
        Ok(_) => {
            assert_eq!(got, Ok(()), "{name}: rejected a valid input");
            Some((p, s))
        }
    }
}

/// `S`, the sum of the magnitudes of the terms, per channel, from the crate's one `f64`
/// reference model (`phong-reference`), with the cosines moved by `shade_point`'s documented
/// slack (so both sides of a gate or a cone edge that close count).
pub fn magnitude(
    scene: &phong::Scene,
    m: &Material,
    p: Vec3,
    n: Vec3,
    albedo: Vec3,
    vis: Option<&[f32]>,
) -> [f64; 3] {
    phong_reference::reference(scene, m, p, n, albedo, vis, tolerance::SCALAR).magnitude
}

/// Fuzz entry point: decodes a scene, material and batch and checks `batch::shade` and friends
/// against `Scene/Material/Surfaces::validate` and `shade_point`.
pub fn batch_shade(data: &[u8]) {
    BatchCase::decode(data).check();
}

// --------------------------------------------------------------------------------------------
// normal_matrix
// --------------------------------------------------------------------------------------------

/// A matrix of every shape: grid entries, near-singular ones (a column close to the plane of
/// the other two, at distances around the crate's `2^-20` threshold), columns of very unequal
/// lengths, specials, raw bits; then sometimes scaled by a power of two.
fn mat3_of(r: &mut Reader) -> Mat3 {
    let grid = |r: &mut Reader| vec3_with(r, |r| f32::from(r.i8()) / 16.0);
    let m = match r.u8() {
        0..=99 => Mat3::from_cols(grid(r), grid(r), grid(r)),
        100..=159 => {
            let (a, b) = (grid(r), grid(r));
            let (s, t) = (f32::from(r.i8()) / 16.0, f32::from(r.i8()) / 16.0);
            let e = exp2_neg(u32::from(r.u8() % 40));
            Mat3::from_cols(a, b, a * s + b * t + grid(r) * e)
        }
        160..=199 => {
            let k = |r: &mut Reader| f32::powi(2.0, i32::from(r.i8()) % 60);
            let (a, b, c) = (grid(r) * k(r), grid(r) * k(r), grid(r) * k(r));
            Mat3::from_cols(a, b, c)
        }
        200..=229 => Mat3::from_cols_array(&core::array::from_fn(|_| scalar(r, 1.0))),
        _ => Mat3::from_cols_array(&core::array::from_fn(|_| r.raw())),
    };
    match r.u8() {
        0..=191 => m,
        b => {
            let s = 2f64.powi(i32::from(b % 64) * 4 - 128);
            Mat3::from_cols_array(&m.to_cols_array().map(|x| (f64::from(x) * s) as f32))
        }
    }
}

/// The checks of `NormalMatrix` for one decoded input.
pub fn normal_matrix(data: &[u8]) {
    let r = &mut Reader::new(data);
    let m = mat3_of(r);
    let count = 1 + usize::from(r.u8() % 6);
    let mut normals: Vec<Vec3> = (0..count).map(|_| normal(r)).collect();
    normals.extend([Vec3::X, Vec3::Y, Vec3::Z, Vec3::ONE]);
    let extra_tangent = direction(r);
    let shift = i32::from(r.i8());
    let mismatch = r.u8();
    check_normal_matrix(m, &normals, extra_tangent, shift, mismatch);
}

/// `m`'s entries scaled by `2^-e` with `2^e <= largest < 2^(e+1)` (as the crate scales), and
/// its signed cofactor matrix `sign(det) cof` (a positive multiple of `m⁻ᵀ`), `det`, and
/// Hadamard's bound, in `f64`.
fn reference_cofactors(m: Mat3) -> Option<(DMat3, DMat3, f64, f64)> {
    let largest = m.abs().to_cols_array().into_iter().fold(0.0f32, f32::max);
    if largest == 0.0 {
        return None;
    }
    // The exponent of `largest` from its bits, as the crate takes it (-127 for subnormals).
    let e = (largest.to_bits() >> 23) as i32 - 127;
    let d = m.as_dmat3() * 2f64.powi(-e);
    let (a, b, c) = (d.x_axis, d.y_axis, d.z_axis);
    // det by the rule of Sarrus, independently of the crate's cross products.
    let det = a.x * (b.y * c.z - c.y * b.z) - b.x * (a.y * c.z - c.y * a.z)
        + c.x * (a.y * b.z - b.y * a.z);
    let cof = DMat3::from_cols(b.cross(c), c.cross(a), a.cross(b));
    let signed = if det < 0.0 { -cof } else { cof };
    // ... scaled again by the power of two that puts the largest cofactor in [1, 2).
    let largest = signed
        .abs()
        .to_cols_array()
        .into_iter()
        .fold(0.0f64, f64::max);
    // (From the exponent bits: `log2().floor()` rounds up to the next power for a `largest`
    // just below one, fuzz/corpus/normal_matrix/log2-rounds-up.)
    let e2 = ((largest.to_bits() >> 52) & 0x7ff) as i32 - 1023;
    let signed = if largest > 0.0 {
        signed * 2f64.powi(-e2)
    } else {
        signed
    };
    Some((d, signed, det, a.length() * b.length() * c.length()))
}

/// The smallest of the largest entries of the (scaled) cofactor columns: below `2^-100` the
/// crate calls the matrix singular (its inverse transpose does not fit `f32`).
fn smallest_column(c: DMat3) -> f64 {
    [c.x_axis, c.y_axis, c.z_axis]
        .map(|col| col.abs().max_element())
        .into_iter()
        .fold(f64::INFINITY, f64::min)
}

/// The normal-matrix properties:
///
/// - `from_mat3` is `Err(NonFiniteMatrix)` for a non-finite entry; otherwise `Ok` when
///   `|det M| > 2^-20 |m₀||m₁||m₂|` and `Err(SingularMatrix)` when it is below (either within a
///   relative `10^-9` of the threshold, where our `f64` determinant may round differently);
///   `from_mat4`, `from_affine3` agree.
/// - The stored matrix is `sign(det) cof(2^-e M)` rounded once to `f32`: within
///   `(2^-24 + 2^-51) |c| + 2^-149` of our `f64` cofactors, entry by entry.
/// - `transform(0) = 0`; for every finite `n`, `transform(n)` is finite, and (see below) unit
///   length within `1e-5`, perpendicular to `M t` for tangents `t ⊥ n`, and pointing the way
///   `M⁻ᵀ n` does.
/// - Exact power-of-two scaling of `M` or `n` changes nothing (bit for bit) where no
///   intermediate leaves the normal range.
/// - `transform_lanes` for every lane type and `batch::transform_normals` are bit-identical to
///   `transform`; `transform_normals` rejects mismatched slices and writes nothing.
///
/// **The tolerance.** Computing `v = C̃ n` in `f32` from the stored `C̃` (within `u |C|`
/// of `C = sign(det) cof M'`, `u = 2^-24`) errs, per component, by at most
/// `e_i = 4.01 u Σ_j |C_ij| |n_j| + 4·2^-149` (the stored rounding, plus three products and two
/// sums, `γ₃`; the last term for subnormal products). `(M t)·(C n) = |det| t·n = 0` exactly, so
/// `|(M t)·v| <= |M t| |e|`, and after normalizing,
/// `|(M t)·transform(n)| / |M t| <= |e| / (|C n| - |e|) + 8u` (`8u` for the normalization).
/// The check allows twice that. This is the conditioning of `n ↦ M⁻ᵀ n` at this `n`,
/// `Σ_j |C_ij||n_j| / |C n|`: the crate's `|det M| > 2^-20 Π|mᵢ|` admits matrices where it is
/// about `2^20`, so no tolerance fixed in advance could be both safe and useful (a column
/// `2^-20` out of the plane of the other two, `n` along that plane's normal: `|e|/|C n|` is
/// about `4u · 2^20 = 2^-2`). Where `|e| >= |C n| / 2` the direction is mostly rounding noise,
/// and only finiteness and unit length (or zero, where `|e| >= |C n|`) are checked.
pub fn check_normal_matrix(m: Mat3, normals: &[Vec3], extra: Vec3, shift: i32, mismatch: u8) {
    let res = NormalMatrix::from_mat3(m);
    assert_eq!(
        NormalMatrix::from_mat4(Mat4::from_mat3(m)),
        res,
        "from_mat4"
    );
    assert_eq!(
        NormalMatrix::from_affine3(Affine3A::from_mat3(m)),
        res,
        "from_affine3"
    );
    if !m.is_finite() {
        assert_eq!(res, Err(Error::NonFiniteMatrix), "{m:?}");
        return;
    }
    let Some((d, c, det, hadamard)) = reference_cofactors(m) else {
        assert_eq!(res, Err(Error::SingularMatrix), "zero matrix");
        return;
    };
    let threshold = hadamard / 1_048_576.0;
    let column = smallest_column(c) / 2f64.powi(-100);
    if det.abs() > threshold * (1.0 + 1e-9) && column < 1.0 - 1e-9 {
        assert_eq!(
            res,
            Err(Error::SingularMatrix),
            "{m:?}: a cofactor column is {column:e} of 2^-100 of the largest"
        );
    } else if det.abs() > threshold * (1.0 + 1e-9) && column > 1.0 + 1e-9 {
        assert!(
            res.is_ok(),
            "{m:?}: |det| {det:e} > 2^-20 H = {threshold:e}, got {res:?}"
        );
    } else if det.abs() < threshold * (1.0 - 1e-9) {
        assert_eq!(
            res,
            Err(Error::SingularMatrix),
            "{m:?}: |det| {det:e} < {threshold:e}"
        );
    } else {
        assert!(matches!(res, Ok(_) | Err(Error::SingularMatrix)), "{res:?}");
    }
    let Ok(nm) = res else { return };
    // Accepted: every cofactor column keeps its precision in f32.
    assert!(
        smallest_column(c) >= 2f64.powi(-101),
        "{m:?}: accepted with a lost column"
    );

    // The stored matrix: the signed cofactors, rounded once.
    let stored = nm.matrix();
    assert!(stored.is_finite(), "{m:?}: {stored:?}");
    let (sa, ca) = (stored.to_cols_array(), c.to_cols_array());
    for k in 0..9 {
        // (Fixed: fuzz/corpus/normal_matrix/cofactor-underflow, where columns of lengths
        // 1 : 1e-16 : 1e-32 stored cofactors as subnormals or 0; the cofactors are now scaled
        // to [1, 2) and matrices that would lose a column are rejected. Entries far below
        // their column's largest may still be subnormal: they are negligible.)
        let err = (f64::from(sa[k]) - ca[k]).abs();
        assert!(
            err <= (U + 1.0 / 2f64.powi(51)) * ca[k].abs() + DENORM,
            "{m:?}: stored cofactor {k} is {}, want {} (f64)",
            sa[k],
            ca[k]
        );
    }

    // Scaling M by 2^k changes nothing, where every entry stays normal (or zero).
    let k = shift % 40;
    let scaled = Mat3::from_cols_array(&m.to_cols_array().map(|x| x * f32::powi(2.0, k)));
    let normal_or_zero = |a: [f32; 9]| a.iter().all(|x| *x == 0.0 || x.is_normal());
    let exact = m
        .to_cols_array()
        .iter()
        .zip(scaled.to_cols_array())
        .all(|(&x, y)| f64::from(y) == f64::from(x) * 2f64.powi(k));
    if exact && normal_or_zero(m.to_cols_array()) && normal_or_zero(scaled.to_cols_array()) {
        assert_eq!(
            NormalMatrix::from_mat3(scaled),
            res,
            "{m:?} scaled by 2^{k}"
        );
    }

    assert_eq!(nm.transform(Vec3::ZERO), Vec3::ZERO, "transform(0)");
    for &n in normals {
        check_transform(&nm, d, c, n, extra, shift);
    }

    // Lanes and the batch form: bit-identical to `transform`.
    let ts: Vec<Vec3> = normals.iter().map(|&n| nm.transform(n)).collect();
    lanes_match::<f32x4>(&nm, normals, &ts);
    lanes_match::<f32x8>(&nm, normals, &ts);
    lanes_match::<f32x16>(&nm, normals, &ts);
    let mut soa: [Vec<f32>; 3] = core::array::from_fn(|c| normals.iter().map(|n| n[c]).collect());
    let [x, y, z] = &mut soa;
    batch::transform_normals(&nm, [x, y, z]).expect("equal lengths");
    for (i, t) in ts.iter().enumerate() {
        assert!(same3(at(&soa, i), *t), "transform_normals point {i}");
    }
    if mismatch >= 192 {
        let which = 1 + usize::from(mismatch % 2);
        let mut soa: [Vec<f32>; 3] =
            core::array::from_fn(|c| normals.iter().map(|n| n[c]).collect());
        soa[which].push(1.0);
        let before = soa.clone();
        let [x, y, z] = &mut soa;
        let got = batch::transform_normals(&nm, [x, y, z]);
        assert_eq!(
            got,
            Err(Error::LengthMismatch {
                slice: ["normal[0]", "normal[1]", "normal[2]"][which],
                expected: normals.len(),
                found: normals.len() + 1,
            })
        );
        let bits = |s: &[Vec<f32>; 3]| {
            s.clone()
                .map(|c| c.iter().map(|x| x.to_bits()).collect::<Vec<u32>>())
        };
        assert_eq!(
            bits(&soa),
            bits(&before),
            "transform_normals wrote despite an error"
        );
    }
}

fn lanes_match<L: Lane>(nm: &NormalMatrix, normals: &[Vec3], want: &[Vec3]) {
    for (chunk, want) in normals.chunks(L::LANES).zip(want.chunks(L::LANES)) {
        let col = |c: usize| chunk.iter().map(|n| n[c]).collect::<Vec<f32>>();
        let (x, y, z) = (col(0), col(1), col(2));
        let v = Vec3x::<L>::load([&x, &y, &z]);
        let t = nm.transform_lanes(v);
        for (i, w) in want.iter().enumerate() {
            assert!(
                same3(t.lane(i), *w),
                "transform_lanes::<{}> lane {i}: {} != transform {w}",
                core::any::type_name::<L>(),
                t.lane(i)
            );
        }
    }
}

fn check_transform(nm: &NormalMatrix, d: DMat3, c: DMat3, n: Vec3, extra: Vec3, shift: i32) {
    let t = nm.transform(n);
    if !n.is_finite() {
        return; // unspecified
    }
    // Where the doc's "any finite n" holds in f32 arithmetic: no product C̃_ij n_j overflows.
    let huge = n.abs().max_element() > 2f32.powi(100);
    if !huge {
        assert!(t.is_finite(), "transform({n}) = {t} is not finite");
    }
    if n == Vec3::ZERO {
        assert_eq!(t, Vec3::ZERO);
        return;
    }
    let nd = n.as_dvec3();
    let v = c * nd;
    let abs_c = DMat3::from_cols(c.x_axis.abs(), c.y_axis.abs(), c.z_axis.abs());
    // The stored entries may also be off by a subnormal step each (see the comment above).
    let n1 = nd.abs().element_sum();
    let e = (abs_c * nd.abs()) * (4.01 * U) + DVec3::splat(4.0 * DENORM + DENORM * n1);
    let (e, vl) = (e.length(), v.length());
    let td = t.as_dvec3();
    if !huge && e < vl {
        assert!(
            (td.length() - 1.0).abs() <= 1e-5,
            "|transform({n})| = {} (|e| {e:e}, |C n| {vl:e})",
            td.length()
        );
    } else if !huge {
        assert!(
            td == DVec3::ZERO || (td.length() - 1.0).abs() <= 1e-5,
            "transform({n}) = {t}: neither unit nor zero"
        );
    }
    if !huge && e <= vl / 2.0 {
        let tol = 2.0 * (e / (vl - e) + 8.0 * U);
        // Direction: a positive multiple of M⁻ᵀ n.
        let want = v / vl;
        assert!(
            (td - want).length() <= tol,
            "transform({n}) = {t}, M⁻ᵀn points along {want} (tol {tol:e}); M' = {d:?}, stored {:?}",
            nm.matrix()
        );
        // Perpendicular to the transformed tangents.
        let a = if nd.x.abs() <= nd.y.abs() && nd.x.abs() <= nd.z.abs() {
            DVec3::X
        } else if nd.y.abs() <= nd.z.abs() {
            DVec3::Y
        } else {
            DVec3::Z
        };
        let t1 = nd.cross(a);
        let t2 = nd.cross(t1);
        let t3 = nd.cross(extra.as_dvec3());
        for tan in [t1, t2, t3] {
            if !tan.is_finite() || tan.length() == 0.0 {
                continue;
            }
            let mt = d * tan;
            let ml = mt.length();
            if ml == 0.0 || !ml.is_finite() {
                continue;
            }
            let dot = mt.dot(td).abs() / ml;
            assert!(
                dot <= tol,
                "(M t)·transform(n) / |M t| = {dot:e} > {tol:e} for n = {n}, t = {tan}"
            );
        }
    }
    // Exact power-of-two scaling of n changes nothing where no product leaves the normal range.
    let k = shift % 64;
    let ns = n * f32::powi(2.0, k);
    let stored = nm.matrix().to_cols_array();
    let safe = |v: Vec3| {
        (0..3).all(|j| {
            (0..3).all(|i| {
                let p = f64::from(stored[j * 3 + i]) * f64::from(v[j]);
                p == 0.0 || (p.abs() >= 2f64.powi(-100) && p.abs() <= 2f64.powi(100))
            })
        })
    };
    let exact = (0..3).all(|j| f64::from(ns[j]) == f64::from(n[j]) * 2f64.powi(k));
    if exact && safe(n) && safe(ns) {
        assert!(
            same3(nm.transform(ns), t),
            "transform(2^{k} n) = {} != transform(n) = {t} for n = {n}",
            nm.transform(ns)
        );
    }
}

// --------------------------------------------------------------------------------------------
// attenuation
// --------------------------------------------------------------------------------------------

/// A distance: grid values, small ones, specials (negative and non-finite too), raw bits,
/// powers of two, values a few ulps around `around` (a radius).
fn distance(r: &mut Reader, around: f32) -> f32 {
    match r.u8() {
        0..=79 => f32::from(r.u16()) / 64.0,
        80..=119 => f32::from(r.u8()) / 16.0,
        120..=159 => f32::from_bits(
            around
                .to_bits()
                .wrapping_add(u32::from(r.u8()))
                .wrapping_sub(128),
        ),
        160..=199 => f32::powi(2.0, i32::from(r.i8())),
        200..=229 => special(r),
        _ => r.raw(),
    }
}

/// Which constructor, and with what.
#[derive(Clone, Copy, Debug)]
enum Ctor {
    New(f32, f32, f32),
    Unclamped(f32, f32, f32),
    ForRange(f32),
    Windowed(f32),
    None,
}

/// The result the docs give for `c`: `Err` for invalid input, else `Ok(())`.
fn expected(c: Ctor) -> Result<(), Error> {
    match c {
        Ctor::New(a, b, q) | Ctor::Unclamped(a, b, q) => {
            for (x, name) in [
                (a, "attenuation.c1"),
                (b, "attenuation.c2"),
                (q, "attenuation.c3"),
            ] {
                if !x.is_finite() {
                    return Err(Error::NotFinite(Param::new(name)));
                }
                if x < 0.0 {
                    return Err(Error::Negative(Param::new(name)));
                }
            }
            if a == 0.0 && b == 0.0 && q == 0.0 {
                return Err(Error::ZeroAttenuation);
            }
            Ok(())
        }
        Ctor::ForRange(x) => in_range(x, f32::MIN_POSITIVE, f32::MAX, "attenuation.range"),
        // The docs: "unless radius is finite and > 0, with 1/radius finite"; the code's range
        // is [4 f32::MIN_POSITIVE, f32::MAX] (slightly stricter), checked exactly below.
        Ctor::Windowed(x) => in_range(x, 4.0 * f32::MIN_POSITIVE, f32::MAX, "attenuation.radius"),
        Ctor::None => Ok(()),
    }
}

fn in_range(x: f32, min: f32, max: f32, name: &'static str) -> Result<(), Error> {
    if !x.is_finite() {
        Err(Error::NotFinite(Param::new(name)))
    } else if !(min..=max).contains(&x) {
        Err(Error::OutOfRange {
            param: Param::new(name),
            value: x,
            min,
            max,
        })
    } else {
        Ok(())
    }
}

/// The attenuation properties (see `Attenuation`, `Attenuation::factor`):
///
/// - every constructor returns exactly the documented error for invalid input (non-finite,
///   negative, all zero, a range or radius out of range), and the parameters it was given
///   otherwise (`coefficients`, `radius`, `is_clamped`); `for_range` reproduces the table's rows
///   exactly and gives `c1 = 1`, `c2`, `c3` finite and `>= 0`;
/// - for finite `d >= 0`: the clamped kinds give a factor in `[0, 1]`, the unclamped kind one
///   in `[0, f32::MAX]`, never increasing with `d`, and `0` only where the exact value is below
///   `2^-126` (or, windowed, at `d >= r (1 - 2^-20)`: the `f32` rounding of `d / r` near 1);
///   `windowed` is exactly 1 at `d = 0`, `NONE` is 1 everywhere;
/// - `factor_lanes` for every lane type is bit-identical to `factor` for every `d` (also
///   negative or non-finite).
pub fn attenuation(data: &[u8]) {
    let r = &mut Reader::new(data);
    let ctor = match r.u8() % 5 {
        0 => Ctor::New(coefficient(r), coefficient(r), coefficient(r)),
        1 => Ctor::Unclamped(coefficient(r), coefficient(r), coefficient(r)),
        2 => Ctor::ForRange(range(r)),
        3 => Ctor::Windowed(range(r)),
        _ => Ctor::None,
    };
    let got = match ctor {
        Ctor::New(a, b, c) => Attenuation::new(a, b, c),
        Ctor::Unclamped(a, b, c) => Attenuation::unclamped(a, b, c),
        Ctor::ForRange(x) => Attenuation::for_range(x),
        Ctor::Windowed(x) => Attenuation::windowed(x),
        Ctor::None => Ok(Attenuation::NONE),
    };
    let want = expected(ctor);
    match (&got, want) {
        (Err(g), Err(w)) => assert_eq!(*g, w, "{ctor:?}"),
        (Ok(_), Ok(())) => {}
        (g, w) => panic!("{ctor:?}: got {g:?}, the docs say {w:?}"),
    }
    if let Ctor::Windowed(x) = ctor {
        // The docs' own condition: a radius that is not finite and > 0, or whose 1/r is not
        // finite, is rejected.
        if !(x.is_finite() && x > 0.0 && (1.0 / x).is_finite()) {
            assert!(got.is_err(), "windowed({x:e}) accepted");
        }
    }
    let Ok(a) = got else { return };
    match ctor {
        Ctor::New(c1, c2, c3) | Ctor::Unclamped(c1, c2, c3) => {
            assert_eq!(a.coefficients(), Some([c1, c2, c3]));
            assert_eq!(a.radius(), None);
            assert_eq!(a.is_clamped(), matches!(ctor, Ctor::New(..)));
        }
        Ctor::ForRange(x) => {
            let c = a.coefficients().expect("for_range is polynomial");
            assert_eq!(c[0], 1.0, "for_range({x}): c1");
            assert!(
                c[1].is_finite() && c[1] >= 0.0 && c[2].is_finite() && c[2] >= 0.0,
                "for_range({x}): {c:?}"
            );
            if let Some(row) = TABLE_ROWS.iter().find(|row| row[0] == x) {
                assert_eq!(c, [1.0, row[1], row[2]], "for_range({x}): the table's row");
            }
            assert!(a.is_clamped());
        }
        Ctor::Windowed(x) => {
            assert_eq!(a.radius(), Some(x));
            assert_eq!(a.coefficients(), None);
            assert!(a.is_clamped());
            assert_eq!(a.factor(0.0), 1.0, "windowed({x}) at 0");
        }
        Ctor::None => {}
    }
    let around = a.radius().unwrap_or(1.0);
    let count = 2 + usize::from(r.u8() % 8);
    let mut ds: Vec<f32> = (0..count).map(|_| distance(r, around)).collect();
    ds.push(0.0);
    ds.push(around);
    // Every lane type: bit-identical to `factor`, for every d.
    factor_lanes_match::<f32x4>(&a, &ds);
    factor_lanes_match::<f32x8>(&a, &ds);
    factor_lanes_match::<f32x16>(&a, &ds);
    for &d in &ds {
        let f = a.factor(d);
        if a == Attenuation::NONE {
            assert_eq!(f, 1.0, "NONE at {d}");
        }
    }
    // (Fixed: fuzz/corpus/attenuation/negative-zero-c1, where the constructors kept `c1 = -0.0`
    // and `factor(-0.0)` was `1 / (-0.0) = -∞`; they now store `+0.0`.)
    let mut ok: Vec<f32> = ds
        .iter()
        .copied()
        .filter(|d| d.is_finite() && *d >= 0.0)
        .collect();
    ok.sort_by(f32::total_cmp);
    let mut last: Option<(f32, f32)> = None;
    for &d in &ok {
        let f = a.factor(d);
        let top = if a.is_clamped() { 1.0 } else { f32::MAX };
        assert!((0.0..=top).contains(&f), "{a:?}: factor({d:e}) = {f:e}");
        if let Some((d0, f0)) = last {
            assert!(
                f <= f0,
                "{a:?}: factor({d0:e}) = {f0:e} < factor({d:e}) = {f:e}"
            );
        }
        last = Some((d, f));
        let dd = f64::from(d);
        // Documented (fuzz/corpus/attenuation/horner-overflow): `polynomial` evaluates
        // `c1 + d (c2 + d c3)`, whose inner sum overflows for coefficients near f32::MAX even
        // where the exact `1/q` is far inside f32's range (c2 = c3 = f32::MAX, d = 2^-24:
        // exact 2^-104, computed 0). Term by term would fail elsewhere (`d²` overflowing, and
        // `0 · ∞` where `c3 = 0`), so the crate keeps Horner's rule and says so.
        let horner_overflow = a
            .coefficients()
            .is_some_and(|[_, c2, c3]| f64::from(c2) + f64::from(c3) * dd > f64::from(f32::MAX));
        if f == 0.0 && !horner_overflow {
            let exact = if let Some([c1, c2, c3]) = a.coefficients() {
                1.0 / (f64::from(c1) + f64::from(c2) * dd + f64::from(c3) * dd * dd)
            } else if let Some(r) = a.radius() {
                let r = f64::from(r);
                if dd >= r * (1.0 - 1.0 / 1_048_576.0) {
                    0.0
                } else {
                    let w = 1.0 - (dd / r).powi(4);
                    w * w / (dd * dd + 1.0)
                }
            } else {
                1.0
            };
            assert!(
                exact < 2f64.powi(-126),
                "{a:?}: factor({d:e}) = 0, but the exact value {exact:e} is in f32's range"
            );
        }
    }
}

fn factor_lanes_match<L: Lane>(a: &Attenuation, ds: &[f32]) {
    for chunk in ds.chunks(L::LANES) {
        let f = a.factor_lanes(L::load(chunk));
        for (i, &d) in chunk.iter().enumerate() {
            assert!(
                same(f.lane(i), a.factor(d)),
                "factor_lanes::<{}>({d:e}) = {:e} != factor = {:e}",
                core::any::type_name::<L>(),
                f.lane(i),
                a.factor(d)
            );
        }
    }
}

/// Runs the check named by a corpus directory (`batch_shade`, `normal_matrix`, `attenuation`).
pub fn run(target: &str, data: &[u8]) {
    match target {
        "batch_shade" => batch_shade(data),
        "normal_matrix" => normal_matrix(data),
        "attenuation" => attenuation(data),
        other => panic!("unknown fuzz target {other}"),
    }
}
