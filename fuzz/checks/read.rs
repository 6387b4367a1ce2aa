//! The input readers every target shares: a [`Reader`] over the fuzzer's bytes (missing bytes
//! read as zero, so every byte string is an input) and structure-aware readers on top of it,
//! one per kind of parameter (scalars, colours, exponents, positions, directions, normals,
//! visibilities, attenuations, spots, lights, materials), valid and invalid.
//!
//! The readers favour the values the crate is built for (small grid values, unit normals,
//! colours in `[0, 2]`), but mix in IEEE specials ([`SPECIAL`]), raw bit patterns and points a
//! hair away from a light or the eye, so that the fuzzer reaches the edges. Each reader reads
//! a fixed pattern of bytes for a given input, so a corpus file keeps decoding to the same
//! parameters as long as the readers do not change: change one, and the corpus inputs that
//! once found a bug may no longer reach it.

use phong::glam::Vec3;
use phong::{Attenuation, Light, Material, Source, Spot, SpotEdge};
use phong_reference::RANGE_TABLE;

/// `2^20`: the largest magnitude of `batch_shade`'s finite domain (an edge the readers favour).
pub const BIG: f32 = 1_048_576.0;
/// `2^-20`: the domain's smallest `c1` of unclamped attenuation, and its slack on normals.
pub const TINY: f32 = 1.0 / 1_048_576.0;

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
pub const SPECIAL: [f32; 26] = [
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

/// One of [`SPECIAL`].
pub fn special(r: &mut Reader) -> f32 {
    SPECIAL[r.u8() as usize % SPECIAL.len()]
}

/// `2^-k`, exact (also for subnormal results).
pub fn exp2_neg(k: u32) -> f32 {
    f32::powi(2.0, -(k as i32))
}

/// A scalar: grid values times `scale` mostly, sometimes a special or raw bits.
pub fn scalar(r: &mut Reader, scale: f32) -> f32 {
    match r.u8() {
        0..=127 => f32::from(r.i8()) * scale / 16.0,
        128..=191 => f32::from(r.u16() as i16) * scale / 8192.0,
        192..=231 => special(r),
        _ => r.raw(),
    }
}

/// A vector of three reads of `f`, `x` first.
pub fn vec3_with(r: &mut Reader, mut f: impl FnMut(&mut Reader) -> f32) -> Vec3 {
    let x = f(r);
    let y = f(r);
    let z = f(r);
    Vec3::new(x, y, z)
}

/// A colour: `[0, 2)` mostly, some signed, some specials or raw bits.
pub fn color(r: &mut Reader) -> Vec3 {
    match r.u8() {
        0..=19 => Vec3::ZERO,
        20..=179 => vec3_with(r, |r| f32::from(r.u8()) / 128.0),
        180..=219 => vec3_with(r, |r| f32::from(r.i8()) / 64.0),
        220..=239 => vec3_with(r, |r| scalar(r, 1.0)),
        _ => vec3_with(r, |r| r.raw()),
    }
}

/// A shininess or spot exponent: integers and fractions of `[0, 128]`, and invalid ones.
pub fn exponent(r: &mut Reader) -> f32 {
    match r.u8() {
        0..=119 => f32::from(r.u8() % 129),
        120..=219 => f32::from(r.u16()) / 65535.0 * 128.0,
        220..=239 => [0.0, 128.0, 0.5, 1.0, 1e-6, 127.99, 64.5, 0.01][r.u8() as usize % 8],
        _ => scalar(r, 64.0),
    }
}

/// A position: grid values in `[-16, 16]`, a tiny offset from an anchor (a light, the eye, the
/// origin), specials or raw bits.
pub fn position(r: &mut Reader, anchors: &[Vec3]) -> Vec3 {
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
pub fn direction(r: &mut Reader) -> Vec3 {
    match r.u8() {
        0..=199 => vec3_with(r, |r| f32::from(r.i8())),
        200..=229 => vec3_with(r, |r| scalar(r, 1.0)),
        _ => vec3_with(r, |r| r.raw()),
    }
}

/// A normal: `f32`-normalized grid directions of length 1 or in `[0.5, 1]`, and others.
pub fn normal(r: &mut Reader) -> Vec3 {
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

/// A light's visibility at a point: 1 or 0 mostly, fractions of `[0, 1]`, some out of range.
pub fn visibility(r: &mut Reader) -> f32 {
    match r.u8() {
        0..=99 => 1.0,
        100..=149 => 0.0,
        150..=229 => f32::from(r.u8()) / 255.0,
        230..=244 => f32::from(r.i8()) / 32.0,
        _ => scalar(r, 1.0),
    }
}

/// An attenuation coefficient: 0, small multiples of `1/64` and `2^-16`, and any scalar.
pub fn coefficient(r: &mut Reader) -> f32 {
    match r.u8() {
        0..=63 => 0.0,
        64..=191 => f32::from(r.u8()) / 64.0,
        192..=223 => f32::from(r.u16()) / 65536.0,
        _ => scalar(r, 1.0),
    }
}

/// A range or radius: fractions of `[0, 8192)`, the rows of [`RANGE_TABLE`], small values, any
/// scalar.
pub fn range(r: &mut Reader) -> f32 {
    match r.u8() {
        0..=99 => f32::from(r.u16()) / 8.0,
        100..=149 => RANGE_TABLE[r.u8() as usize % RANGE_TABLE.len()][0],
        150..=199 => f32::from(r.u8()) / 16.0,
        _ => scalar(r, 64.0),
    }
}

/// An attenuation of every kind (`NONE` where a constructor rejects its parameters).
pub fn attenuation_of(r: &mut Reader) -> Attenuation {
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

/// A spot cone (none, from degrees, or raw fields, valid or not) and its edge (hard, a valid
/// smooth one, or any inner cosine).
pub fn spot_of(r: &mut Reader) -> (Option<Spot>, SpotEdge) {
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

/// A light: a point light near `anchors` or a directional one, with or without ambient, its
/// own specular colour or the diffuse one, and an attenuation and a spot from the readers above.
pub fn light_of(r: &mut Reader, anchors: &[Vec3]) -> Light {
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

/// A material: colours from [`color`] (no emission mostly), shininess from [`exponent`].
pub fn material_of(r: &mut Reader) -> Material {
    Material {
        emissive: if r.u8() < 160 { Vec3::ZERO } else { color(r) },
        ambient: color(r),
        diffuse: color(r),
        specular: color(r),
        shininess: exponent(r),
    }
}

// --------------------------------------------------------------------------------------------
// The G-buffer and display formats: one reader per format (`decode`, `encode`).

/// A length of a slice meant to be `n` long: `n` mostly, now and then 1 to 3 off (how the
/// codec targets make a length mismatch).
pub fn len_near(r: &mut Reader, n: usize) -> usize {
    match r.u8() {
        0..=233 => n,
        b if b & 1 == 0 => n + 1 + usize::from(b % 3),
        b => n.saturating_sub(1 + usize::from(b % 3)),
    }
}

/// IEEE binary16 bits: any pattern mostly, the format's edges (zeros, the smallest and largest
/// subnormal and normal, 1, the largest finite, infinities, NaNs) now and then.
pub fn f16_bits(r: &mut Reader) -> u16 {
    const EDGES: [u16; 14] = [
        0x0000, 0x8000, 0x0001, 0x03ff, 0x0400, 0x3c00, 0xbc00, 0x7bff, 0xfbff, 0x7c00, 0xfc00,
        0x7e00, 0x7c01, 0xfe00,
    ];
    match r.u8() {
        0..=199 => r.u16(),
        b => EDGES[usize::from(b) % EDGES.len()],
    }
}

/// An 8-bit unorm code.
pub fn unorm8_byte(r: &mut Reader) -> u8 {
    r.u8()
}

/// An octahedral coordinate: a grid of `[-1, 1]` mostly, its edges (`±1`, `±0`), a hair
/// outside, specials or raw bits.
pub fn octahedral_coord(r: &mut Reader) -> f32 {
    match r.u8() {
        0..=159 => f32::from(r.i8()) / 127.0,
        160..=199 => f32::from(r.u16() as i16) / 32767.0,
        200..=219 => [
            1.0,
            -1.0,
            0.0,
            -0.0,
            1.0 + f32::EPSILON,
            -1.0 - f32::EPSILON,
            0.5,
        ][usize::from(r.u8() % 7)],
        220..=239 => special(r),
        _ => r.raw(),
    }
}

/// A sphere-map coordinate: a grid of `[0, 1]` mostly (the disc and the corners outside it),
/// its edges, a hair outside, specials or raw bits.
pub fn sphere_map_coord(r: &mut Reader) -> f32 {
    match r.u8() {
        0..=159 => f32::from(r.u8()) / 255.0,
        160..=199 => f32::from(r.u16()) / 65535.0,
        200..=219 => {
            [0.0, 1.0, 0.5, -0.0, 1.0 + f32::EPSILON, -f32::EPSILON, 0.25][usize::from(r.u8() % 7)]
        }
        220..=239 => special(r),
        _ => r.raw(),
    }
}

/// A depth-buffer value: a grid of `[0, 1]` mostly (and values crowding 1, as perspective
/// depth does), the ends, a hair outside, specials or raw bits.
pub fn depth(r: &mut Reader) -> f32 {
    match r.u8() {
        0..=119 => f32::from(r.u16()) / 65535.0,
        120..=169 => 1.0 - exp2_neg(u32::from(r.u8() % 25)),
        170..=199 => {
            [0.0, 1.0, 0.5, -0.0, 1.0 + f32::EPSILON, -f32::EPSILON][usize::from(r.u8() % 6)]
        }
        200..=229 => special(r),
        _ => r.raw(),
    }
}

/// An inverse projection: of a perspective (either depth range; fields of view from 10° to
/// 170°, aspects from 1/4 to 4, near planes from `2⁻¹⁰` to 16, far ones up to `2¹⁶` times
/// farther), of an orthographic box, or any matrix of scalars (singular ones too).
pub fn inverse_projection(r: &mut Reader) -> phong::glam::Mat4 {
    use phong::decode::DepthRange;
    use phong::glam::{Mat4, Vec4};
    let range = if r.bool() {
        DepthRange::ZeroToOne
    } else {
        DepthRange::MinusOneToOne
    };
    match r.u8() % 4 {
        0 | 1 => {
            let fovy = (10.0 + f32::from(r.u8()) * (160.0 / 255.0)).to_radians();
            let aspect = 0.25 + f32::from(r.u8()) / 255.0 * 3.75;
            let near = exp2_neg(u32::from(r.u8() % 15)) * 16.0;
            let far = near * (1.0 + f32::from(r.u16()));
            phong_reference::fixtures::perspective(fovy, aspect, near, far, range).inverse()
        }
        2 => {
            let (w, h) = (1.0 + f32::from(r.u8()), 1.0 + f32::from(r.u8()));
            let (near, far) = (f32::from(r.i8()), 1.0 + f32::from(r.u8()) * 4.0);
            // The box `[-w, w] × [-h, h] × [-near - far, -near]` (right-handed, looking down -z).
            let f = near + far;
            let (a, b) = match range {
                DepthRange::ZeroToOne => (-1.0 / (f - near), -near / (f - near)),
                DepthRange::MinusOneToOne => (-2.0 / (f - near), -(f + near) / (f - near)),
            };
            Mat4::from_cols(
                Vec4::new(1.0 / w, 0.0, 0.0, 0.0),
                Vec4::new(0.0, 1.0 / h, 0.0, 0.0),
                Vec4::new(0.0, 0.0, a, 0.0),
                Vec4::new(0.0, 0.0, b, 1.0),
            )
            .inverse()
        }
        _ => {
            let mut col = || {
                Vec4::new(
                    scalar(r, 2.0),
                    scalar(r, 2.0),
                    scalar(r, 2.0),
                    scalar(r, 2.0),
                )
            };
            let (a, b, c, d) = (col(), col(), col(), col());
            Mat4::from_cols(a, b, c, d)
        }
    }
}

/// A linear value to encode: `[0, 1]` on a fine grid mostly, values a few ulps from a
/// boundary between two codes (where the polynomial may round the other way) or from the
/// curve's knee, above 1 (tone curves), negative, specials or raw bits.
pub fn linear(r: &mut Reader) -> f32 {
    match r.u8() {
        0..=99 => f32::from(r.u16()) / 65535.0,
        100..=159 => {
            // The boundary between codes k and k + 1: srgb = (k + 1/2) / 255, inverted in f64.
            let s = (f64::from(r.u8()) + 0.5) / 255.0;
            let c = if s <= 0.040_45 {
                s / 12.92
            } else {
                ((s + 0.055) / 1.055).powf(2.4)
            };
            let ulps = i32::from(r.i8() % 4);
            f32::from_bits((c as f32).to_bits().wrapping_add_signed(ulps))
        }
        160..=179 => f32::from_bits(
            0.003_130_8f32
                .to_bits()
                .wrapping_add_signed(i32::from(r.i8() % 4)),
        ),
        180..=209 => f32::from(r.u16()) / 4096.0,
        210..=219 => -f32::from(r.u8()) / 64.0,
        220..=239 => special(r),
        _ => r.raw(),
    }
}

/// A tone curve of `phong::encode::ToneMap`, with its index in `phong_reference::codecs::tone`.
pub fn tone_map(r: &mut Reader) -> (phong::encode::ToneMap, usize) {
    use phong::encode::ToneMap;
    match r.u8() % 3 {
        0 => (ToneMap::None, 0),
        1 => (ToneMap::Reinhard, 1),
        _ => (ToneMap::AcesFitted, 2),
    }
}
