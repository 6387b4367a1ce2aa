//! The tiles' cull: the box of a tile's points ([`tile_box`]), the cached reach spheres of a
//! scene's lights ([`LightCull`]) and the survivors of a box in scene order ([`Survivors`]).

use glam::Vec3;

use super::region::{MARGIN, Reach, reach, sphere_intersects_box};
use crate::lanes::dispatch::Level;
use crate::lanes::{Body, Exec, Lane, Vec3x};
use crate::types::checks::span;
use crate::types::geometry::normalize_robust;
use crate::types::{Light, Source};

/// The largest `|N|²` of a tile that may cull: up to it, `pow` cannot overflow for any
/// exponent up to [`crate::pow::MAX_EXPONENT`] (Blinn-Phong's `(N·H)² <= |N|²`, Phong's
/// `(R·V)² <= 1 + 4 (|N|² - 1) |N|²`), so a skipped light is an exact zero.
const MAX_N2: f32 = 1.01;

/// The box of a tile's points (`position` and `normal`, each of length `n`), or `None` (keep
/// every light) if a position is not finite, or a normal is not finite or longer than
/// `√MAX_N2`: outside that domain a light beyond its reach is not an exact zero.
///
/// Runs at `level` (on its lanes: the box is the same on any, a minimum and a maximum being
/// exact).
pub(crate) fn tile_box(
    level: Level,
    position: [&[f32]; 3],
    normal: [&[f32]; 3],
    n: usize,
) -> Option<(Vec3, Vec3)> {
    let mut out = None;
    level.run(TileBox {
        position,
        normal,
        n,
        out: &mut out,
    });
    out
}

/// [`tile_box`]'s arguments and its result, as a [`Body`].
struct TileBox<'a, 'o> {
    position: [&'a [f32]; 3],
    normal: [&'a [f32]; 3],
    n: usize,
    out: &'o mut Option<(Vec3, Vec3)>,
}

impl Body for TileBox<'_, '_> {
    #[inline(always)]
    fn run<L: Lane>(self) {
        *self.out = tile_box_on::<L>(self.position, self.normal, self.n);
    }
}

/// [`tile_box`] on the lanes `L`.
#[inline(always)]
fn tile_box_on<L: Lane>(
    position: [&[f32]; 3],
    normal: [&[f32]; 3],
    n: usize,
) -> Option<(Vec3, Vec3)> {
    let [px, py, pz] = position;
    let [nx, ny, nz] = normal;
    // Full lane groups on lanes (min, max, and the checks as masks), the rest one by one.
    let lanes = L::LANES;
    let full = n - n % lanes;
    let zero = L::splat(0.0);
    let (mut lo3, mut hi3) = (
        Vec3x::<L>::splat(Vec3::INFINITY),
        Vec3x::<L>::splat(Vec3::NEG_INFINITY),
    );
    let mut bad = L::splat(0.0).gt(zero);
    let mut at = 0;
    while at < full {
        // Full groups only (`at + LANES <= full <= n`): loads with no partial path.
        let p = Vec3x::new(
            L::load_full(px, at),
            L::load_full(py, at),
            L::load_full(pz, at),
        );
        let nn = Vec3x::new(
            L::load_full(nx, at),
            L::load_full(ny, at),
            L::load_full(nz, at),
        );
        // 0 · x is ±0 for finite x, NaN for ±∞ and NaN.
        let finite = L::and(
            L::and((p.x * zero).eq(zero), (p.y * zero).eq(zero)),
            (p.z * zero).eq(zero),
        );
        let short = L::splat(MAX_N2).ge(nn.length_squared());
        bad = L::not(L::and(L::not(bad), L::and(finite, short)));
        lo3 = Vec3x::new(lo3.x.min(p.x), lo3.y.min(p.y), lo3.z.min(p.z));
        hi3 = Vec3x::new(hi3.x.max(p.x), hi3.y.max(p.y), hi3.z.max(p.z));
        at += lanes;
    }
    let mut ok = !L::any(bad);
    let mut lo = Vec3::INFINITY;
    let mut hi = Vec3::NEG_INFINITY;
    for i in 0..lanes.min(full) {
        lo = lo.min(lo3.lane(i));
        hi = hi.max(hi3.lane(i));
    }
    // The tail, as slices (an iterator's `skip` is a call out of a dispatched body).
    let t = n - full;
    let (px, py, pz) = (span(px, full, t), span(py, full, t), span(pz, full, t));
    let (nx, ny, nz) = (span(nx, full, t), span(ny, full, t), span(nz, full, t));
    let points = px.iter().zip(py).zip(pz).zip(nx.iter().zip(ny).zip(nz));
    for (((&x, &y), &z), ((&a, &b), &c)) in points {
        let p = Vec3::new(x, y, z);
        ok &= p.is_finite() & (a * a + b * b + c * c <= MAX_N2);
        lo = lo.min(p);
        hi = hi.max(p);
    }
    ok.then_some((lo, hi))
}

/// The lights' reach, for the first [`CACHED`] lights of a scene, as lanes load it: centers and
/// `radius² · (1 + 2⁻²⁰)`, the limit of [`sphere_intersects_box`] (`+∞` for a light that
/// reaches everywhere).
struct Spheres {
    x: [f32; CACHED],
    y: [f32; CACHED],
    z: [f32; CACHED],
    limit: [f32; CACHED],
    len: usize,
}

/// The lights whose reach [`Spheres`] caches (16 KiB); the lights past them are tested one at a
/// time, as they come.
const CACHED: usize = 1024;

impl Spheres {
    fn new(lights: &[Light]) -> Self {
        let mut s = Spheres {
            x: [0.0; CACHED],
            y: [0.0; CACHED],
            z: [0.0; CACHED],
            limit: [0.0; CACHED],
            len: lights.len().min(CACHED),
        };
        let slots = s.x.iter_mut().zip(&mut s.y).zip(&mut s.z).zip(&mut s.limit);
        for ((((x, y), z), limit), light) in slots.zip(lights) {
            (*x, *y, *z, *limit) = match reach(light) {
                Reach::Sphere { center, radius } => {
                    // Not culled where the square is not normal, as `sphere_intersects_box`.
                    let r2 = radius * radius;
                    let limit = if r2 >= f32::MIN_POSITIVE {
                        r2 * MARGIN
                    } else {
                        f32::INFINITY
                    };
                    (center.x, center.y, center.z, limit)
                }
                Reach::Everywhere => (0.0, 0.0, 0.0, f32::INFINITY),
            };
        }
        s
    }

    /// [`sphere_intersects_box`] for lights `at..at + L::LANES` and the box `[lo, hi]`,
    /// the same operations in the same order (so the same answers): the squared distance
    /// `Σ max(lo - c, 0, c - hi)²` is not above the limit.
    #[cfg(test)]
    fn meets<L: Lane>(&self, at: usize, lo: Vec3, hi: Vec3) -> L::Mask {
        self.meets_box::<L>(at, Vec3x::splat(lo), Vec3x::splat(hi))
    }

    /// [`Spheres::meets`] with the box already in every lane.
    #[inline(always)]
    fn meets_box<L: Lane>(&self, at: usize, lo: Vec3x<L>, hi: Vec3x<L>) -> L::Mask {
        // `at` is a group start below `CACHED` (a multiple of every lane count): full loads.
        let dx = axis_gap(L::load_full(&self.x, at), lo.x, hi.x);
        let dy = axis_gap(L::load_full(&self.y, at), lo.y, hi.y);
        let dz = axis_gap(L::load_full(&self.z, at), lo.z, hi.z);
        let d2 = dx * dx + dy * dy + dz * dz;
        L::not(d2.gt(L::load_full(&self.limit, at)))
    }
}

/// `max(lo - c, 0) + max(c - hi, 0)`: how far `c` is outside `[lo, hi]` on one axis. A
/// function, not a closure: it runs inside the dispatched kernels (`lanes::run`).
#[inline(always)]
fn axis_gap<L: Lane>(c: L, lo: L, hi: L) -> L {
    let z = L::splat(0.0);
    (lo - c).max(z) + (c - hi).max(z)
}

/// Whether a point light's spot cone may reach the box `[lo, hi]` (`true` for a light without
/// a cone). Outside the cone (`-L·S < cos_cutoff`, hard or smooth edge) the spot factor, and
/// with it every term of the light, is exactly zero. The test bounds the box by its sphere
/// (center `m`, radius `ρ`) and, with `V = m - apex`, `a = V·S`, `q = |V - a S|` (the distance
/// from the axis), takes `cos θ · q - sin θ · a` (`|V| sin(φ - θ)`, `φ` the angle of `V` to the
/// axis): at most the distance from `m` to the cone, so the box is outside where it exceeds
/// `ρ`. Culled only past a margin of `(2⁻¹⁷ + 2⁻¹⁰)(|V| + ρ)`: the rounding of this test, and
/// the kernels' own edge, which their cosine's few ulps move by about `kε / sin θ` radians, up
/// to `√(2kε)` for a cutoff near 1 (a cone of zero angle, `cos θ = 1`, lights the points its
/// cosine rounds to 1 at). NaN anywhere keeps the light.
///
/// A box within [`AT_APEX`] of the apex on every axis is kept first: it may hold points the
/// kernels take as at the light (closer than `2⁻⁶⁰`, [`NEAR2`](crate::model::terms::NEAR2)),
/// where `L = 0`, so `-L·S = 0`, which a 90° cone (`cos_cutoff = 0`, hard edge) counts as
/// inside whatever side of the apex the point lies on; and this test's lengths would
/// underflow there.
fn cone_meets(light: &Light, lo: Vec3, hi: Vec3) -> bool {
    let (Source::Point(apex), Some(spot)) = (light.source, light.spot) else {
        return true;
    };
    let Some(axis) = normalize_robust(spot.direction) else {
        return true;
    };
    // Each gap is exact or rounded toward it (one of its two terms is 0), and rounding is
    // monotonic: a gap above `AT_APEX` is a true one, so every point of the box is farther
    // than `2⁻⁵⁹` on that axis, its squared distance at least `2⁻¹¹⁸` with the kernels'
    // rounding, above their `2⁻¹²⁰`. NaN gives a gap of 0: kept.
    let gap = |lo: f32, hi: f32, c: f32| (lo - c).max(0.0) + (c - hi).max(0.0);
    if gap(lo.x, hi.x, apex.x) <= AT_APEX
        && gap(lo.y, hi.y, apex.y) <= AT_APEX
        && gap(lo.z, hi.z, apex.z) <= AT_APEX
    {
        return true;
    }
    let cos = spot.cos_cutoff;
    let sin = libm::sqrtf((1.0 - cos * cos).max(0.0));
    let m = (lo + hi) * 0.5;
    let rho = (hi - lo).length() * 0.5;
    let v = m - apex;
    let a = v.dot(axis);
    // The perpendicular part's length, not `sqrt(|v|² - a²)`, which cancels (`2√ε·|v|` off).
    let q = (v - axis * a).length();
    let outside = cos * q - sin * a;
    let margin = rho + (v.length() + rho) * (1.0 / 131_072.0 + 1.0 / 1024.0);
    // Outside only where the comparison holds: NaN compares false, and is kept.
    let apart = outside > margin;
    !apart
}

/// `2⁻⁵⁹`: a box this close to a spot's apex on every axis keeps the light ([`cone_meets`]),
/// twice the distance (`2⁻⁶⁰`) below which the kernels take a point as at the light.
const AT_APEX: f32 = 1.0 / 576_460_752_303_423_488.0;

/// Whether `light` may reach the box `bounds` (`None`: keep every light).
fn keep(light: &Light, bounds: Option<(Vec3, Vec3)>) -> bool {
    match (bounds, reach(light)) {
        (Some((lo, hi)), Reach::Sphere { center, radius }) => {
            sphere_intersects_box(center, radius, lo, hi)
        }
        _ => true,
    }
}

/// The lights of a scene, ready to be culled against many tiles' boxes: the reach spheres of
/// the first [`CACHED`] lights, computed once (16 KiB), tested a lane group at a time.
pub(crate) struct LightCull<'a> {
    lights: &'a [Light],
    spheres: Spheres,
}

impl<'a> LightCull<'a> {
    /// The cull of `lights`.
    pub(crate) fn new(lights: &'a [Light]) -> Self {
        LightCull {
            lights,
            spheres: Spheres::new(lights),
        }
    }

    /// The indices of the lights that may reach the box `bounds` (every light for `None`), in
    /// scene order: the lights whose reach sphere meets the box ([`sphere_intersects_box`]'s
    /// answer) and, for a spot light, whose cone may meet it. Every other light's terms are
    /// exactly zero at every point of the box whose normal is at most `√1.01` long. The cached
    /// spheres are tested at once on `exec`'s lanes (the same answers on every lane type:
    /// the same IEEE operations), into a bitset.
    pub(crate) fn survivors<E: Exec>(
        &self,
        exec: E,
        bounds: Option<(Vec3, Vec3)>,
    ) -> Survivors<'_, 'a> {
        let cached = self.spheres.len.min(self.lights.len());
        let mut bits = [0u32; WORDS];
        match bounds {
            Some((lo, hi)) => exec.run(MeetAll {
                spheres: &self.spheres,
                cached,
                lo,
                hi,
                bits: &mut bits,
            }),
            None => {
                for (w, word) in bits.iter_mut().enumerate() {
                    let real = cached.saturating_sub(w * 32).min(32);
                    *word = low_bits(real);
                }
            }
        }
        Survivors {
            cull: self,
            bounds,
            bits,
            cached,
            next: 0,
            base: 0,
            pending: 0,
        }
    }
}

/// The words of the bitset of the cached lights' survivors.
const WORDS: usize = CACHED / 32;

/// The lowest `real` bits set (`real <= 32`).
#[inline(always)]
fn low_bits(real: usize) -> u32 {
    if real >= 32 {
        u32::MAX
    } else {
        (1u32 << real) - 1
    }
}

/// Every cached sphere against the box `[lo, hi]`, a lane group at a time, into `bits` (light
/// `i` at bit `i % 32` of word `i / 32`; the lanes past `cached` clear). A [`Body`], so the
/// test runs on the level's lanes (16 at a time with AVX-512).
struct MeetAll<'s> {
    spheres: &'s Spheres,
    cached: usize,
    lo: Vec3,
    hi: Vec3,
    bits: &'s mut [u32; WORDS],
}

impl Body for MeetAll<'_> {
    #[inline(always)]
    fn run<L: Lane>(self) {
        let (lo, hi) = (Vec3x::<L>::splat(self.lo), Vec3x::<L>::splat(self.hi));
        // Every lane count divides 32, so a group's bits stay in one word.
        const { assert!(32 % L::LANES == 0) };
        let mut at = 0;
        while at < self.cached {
            let real = (self.cached - at).min(L::LANES);
            let m = L::mask_bits(self.spheres.meets_box::<L>(at, lo, hi)) & low_bits(real);
            if let Some(word) = self.bits.get_mut(at / 32) {
                *word |= m << (at % 32);
            }
            at += L::LANES;
        }
    }
}

/// The lights that survive the cull of one box ([`LightCull::survivors`]).
pub(crate) struct Survivors<'c, 'a> {
    cull: &'c LightCull<'a>,
    bounds: Option<(Vec3, Vec3)>,
    /// Which cached lights meet the box (bit `i % 32` of word `i / 32`).
    bits: [u32; WORDS],
    /// The lights of the cache (`min(CACHED, lights)`).
    cached: usize,
    /// The next light not yet handed out (a word start, a multiple of 32, while in the cache).
    next: usize,
    /// The first light of the word whose survivors `pending` holds.
    base: usize,
    /// The lights of the word at `base` that met the box, not yet handed out.
    pending: u32,
}

impl Survivors<'_, '_> {
    /// Whether light `i`'s cone may meet the box (always, without a box or a cone).
    #[inline]
    fn cone_ok(&self, i: usize) -> bool {
        match (self.bounds, self.cull.lights.get(i)) {
            (Some((lo, hi)), Some(light)) => cone_meets(light, lo, hi),
            _ => true,
        }
    }
}

impl Iterator for Survivors<'_, '_> {
    type Item = usize;

    #[inline]
    fn next(&mut self) -> Option<usize> {
        loop {
            if self.pending != 0 {
                let lane = self.pending.trailing_zeros() as usize;
                self.pending &= self.pending - 1;
                let i = self.base + lane;
                if self.cone_ok(i) {
                    return Some(i);
                }
            } else if self.next < self.cached {
                // The cached spheres' bits, a word at a time.
                self.base = self.next;
                self.pending = self.bits.get(self.next / 32).copied().unwrap_or(0);
                self.next = (self.next + 32).min(self.cached);
            } else {
                // The lights past the cache, one by one.
                let i = self.next;
                let light = self.cull.lights.get(i)?;
                self.next += 1;
                if keep(light, self.bounds) && self.cone_ok(i) {
                    return Some(i);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Attenuation;
    use crate::lanes::Fast;
    use crate::lanes::dispatch::Isa;

    /// A deterministic generator of `[0, 1)` (xorshift64), for the tests below.
    fn uniform(mut state: u64) -> impl FnMut() -> f32 {
        move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 40) as f32 / (1u64 << 24) as f32
        }
    }

    /// `tile_box` is the exact box of a tile's points, at every length (full lane groups and
    /// the tail), and `None` where one point is not finite or one normal is longer than
    /// `√MAX_N2`, in a full group or in the tail.
    #[test]
    fn the_tile_box_is_the_points_box_or_none() {
        fn cut(c: &[std::vec::Vec<f32>; 3]) -> [&[f32]; 3] {
            [&c[0][..], &c[1][..], &c[2][..]]
        }
        let mut u = uniform(0x005e_ed0f_b0c5_u64);
        let mut next = move || u() * 8.0 - 4.0;
        // At every level this CPU has (each its own lanes: the same box).
        let top = Level::detect_or_baseline();
        let levels = [Isa::Baseline, Isa::Avx2Fma, Isa::Avx512].map(|i| top.at_most(i));
        let cases = levels
            .into_iter()
            .flat_map(|l| [1usize, 3, 15, 16, 17, 40, 64].map(move |n| (l, n)));
        for (level, n) in cases {
            // Away from the origin (in [1, 9)), so that a lane group read past the points (zeros)
            // would show in the box.
            let p: [std::vec::Vec<f32>; 3] =
                [(); 3].map(|_| (0..n).map(|_| next() + 5.0).collect());
            // Unit normals, or as long as the domain allows.
            let mut nrm: [std::vec::Vec<f32>; 3] = [(); 3].map(|_| std::vec::Vec::new());
            for i in 0..n {
                let v = Vec3::new(next(), next(), next()).normalize_or(Vec3::Z);
                let v = if i % 5 == 0 { v * 1.004 } else { v };
                for c in 0..3 {
                    nrm[c].push(v[c]);
                }
            }
            let at = |c: &[std::vec::Vec<f32>; 3], i: usize| Vec3::new(c[0][i], c[1][i], c[2][i]);
            let (mut lo, mut hi) = (Vec3::INFINITY, Vec3::NEG_INFINITY);
            for i in 0..n {
                lo = lo.min(at(&p, i));
                hi = hi.max(at(&p, i));
            }
            assert_eq!(
                tile_box(level, cut(&p), cut(&nrm), n),
                Some((lo, hi)),
                "n = {n}"
            );
            // Only the first `n` values are read: NaN past them changes nothing.
            let (mut pl, mut nl) = (p.clone(), nrm.clone());
            for c in pl.iter_mut().chain(nl.iter_mut()) {
                c.extend([f32::NAN; 40]);
            }
            assert_eq!(
                tile_box(level, cut(&pl), cut(&nl), n),
                Some((lo, hi)),
                "n = {n}, longer columns"
            );
            // One bad point, first (a full group where there is one) or last (the tail).
            for (i, c) in [(0, 0), (n - 1, 2)] {
                for bad in [f32::NAN, f32::INFINITY] {
                    let mut q = p.clone();
                    q[c][i] = bad;
                    assert_eq!(
                        tile_box(level, cut(&q), cut(&nrm), n),
                        None,
                        "n = {n}, point {i}"
                    );
                }
                let mut m = nrm.clone();
                let v = at(&m, i) * 1.006;
                for k in 0..3 {
                    m[k][i] = v[k];
                }
                assert_eq!(
                    tile_box(level, cut(&p), cut(&m), n),
                    None,
                    "n = {n}, normal {i}"
                );
            }
        }
    }

    /// Where the cone test culls, no point of the box is inside the cone (sampled: corners,
    /// center, random points), and it does cull boxes well away from the cone.
    #[test]
    fn the_cone_test_is_conservative() {
        let mut next = uniform(0x0bad_5eed_1234_5678u64);
        let mut culled = 0;
        let boxes = if cfg!(miri) { 30 } else { 3000 };
        for _ in 0..boxes {
            let mut v = || Vec3::new(next(), next(), next());
            let apex = (v() * 2.0 - Vec3::ONE) * 3.0;
            let dir = v() * 2.0 - Vec3::ONE;
            let lo = (v() * 2.0 - Vec3::ONE) * 4.0;
            let hi = lo + v() * 2.0;
            let Ok(spot) = crate::Spot::from_degrees(dir, (next() * 90.0).max(1.0), 1.0) else {
                continue;
            };
            let light = Light::point(apex, Vec3::ONE, Attenuation::NONE).with_spot(spot);
            if cone_meets(&light, lo, hi) {
                continue;
            }
            culled += 1;
            let axis = normalize_robust(spot.direction).unwrap();
            for k in 0..40 {
                let f = if k < 8 {
                    Vec3::new((k & 1) as f32, ((k >> 1) & 1) as f32, (k >> 2) as f32)
                } else if k == 8 {
                    Vec3::splat(0.5)
                } else {
                    Vec3::new(next(), next(), next())
                };
                let p = lo + (hi - lo) * f;
                let c = kernel_cosine(apex, p, axis);
                assert!(c < spot.cos_cutoff, "{p} is inside the cone of {light:?}");
            }
        }
        assert!(culled > boxes / 10, "only {culled} boxes culled");
    }

    /// A unit vector at the angle `phi` (radians) to the unit `axis`, turned about it by
    /// `turn` (radians).
    fn at_angle(axis: Vec3, phi: f32, turn: f32) -> Vec3 {
        let (u, v) = axis.any_orthonormal_pair();
        let side = u * libm::cosf(turn) + v * libm::sinf(turn);
        axis * libm::cosf(phi) + side * libm::sinf(phi)
    }

    /// A random apex in `[-3, 3]³` and spot direction in `[-1, 1]³` (six draws of `next`).
    fn apex_and_direction(next: &mut impl FnMut() -> f32) -> (Vec3, Vec3) {
        let apex = (Vec3::new(next(), next(), next()) * 2.0 - Vec3::ONE) * 3.0;
        let dir = Vec3::new(next(), next(), next()) * 2.0 - Vec3::ONE;
        (apex, dir)
    }

    /// A white point light at `apex` with the hard spot `(dir, degrees)`, its unit axis, its
    /// cutoff angle (radians) and cosine; `None` where the spot is invalid.
    fn spot_light(apex: Vec3, dir: Vec3, degrees: f32) -> Option<(Light, Vec3, f32, f32)> {
        let spot = crate::Spot::from_degrees(dir, degrees, 1.0).ok()?;
        let axis = normalize_robust(spot.direction)?;
        let light = Light::point(apex, Vec3::ONE, Attenuation::NONE).with_spot(spot);
        Some((light, axis, libm::acosf(spot.cos_cutoff), spot.cos_cutoff))
    }

    /// The kernels' cosine of `p` in the cone of a light at `apex` along the unit `axis`:
    /// `-L·S = -(d / |d|)·S`, `d = apex - p`; `0` where `|d|² <= 2⁻¹²⁰` (the kernels' `L = 0`
    /// at the light).
    fn kernel_cosine(apex: Vec3, p: Vec3, axis: Vec3) -> f32 {
        let d = apex - p;
        if d.length_squared() <= crate::model::terms::NEAR2 {
            return 0.0;
        }
        -(d / d.length()).dot(axis)
    }

    /// A box that holds points the kernels take as at the light (closer than `2⁻⁶⁰`: `L = 0`,
    /// so `-L·S = 0`, inside a hard 90° cone) is kept, on whatever side of the apex, though
    /// the exact geometry puts it outside the cone (the fuzzer's case: a point at the origin,
    /// the light `2.6·10⁻²⁷` from it); a point `2⁻⁵⁷` behind the apex is still culled.
    #[test]
    fn a_box_at_the_apex_of_a_90_degree_cone_is_kept() {
        let mut next = uniform(0x0a9e_c0de_0090_0001_u64);
        let tiny = 1.0 / 4_611_686_018_427_387_904.0; // 2^-62
        let (mut behind, cases) = (0, if cfg!(miri) { 40 } else { 4000 });
        for i in 0..cases {
            let mut v = || Vec3::new(next(), next(), next()) * 2.0 - Vec3::ONE;
            // Apexes and points of the scale of 2^-62 (or 1e-27), each axis of `d` at most 2^-61.
            let scale = if i % 2 == 0 { tiny } else { 1e-27 };
            let apex = v() * scale;
            let dir = v();
            let p = v() * scale;
            let Some(axis) = normalize_robust(dir) else {
                continue;
            };
            let spot = crate::Spot {
                direction: dir,
                cos_cutoff: 0.0,
                exponent: 0.0,
            };
            let light = Light::point(apex, Vec3::ONE, Attenuation::NONE).with_spot(spot);
            assert_eq!(kernel_cosine(apex, p, axis), 0.0, "{p} is not at the light");
            if (p - apex).dot(axis) < 0.0 {
                behind += 1;
            }
            assert!(
                cone_meets(&light, p, p) && cone_meets(&light, p.min(apex), p.max(apex)),
                "{p} is at the light {light:?} but its box was culled"
            );
            // 2^-57 behind the apex along the axis's largest component: culled.
            let k = axis.abs().max_element();
            let step = Vec3::select(axis.abs().cmpeq(Vec3::splat(k)), -axis.signum(), Vec3::ZERO);
            let far = apex + step * (4.0 * AT_APEX);
            assert!(kernel_cosine(apex, far, axis) < 0.0);
            assert!(!cone_meets(&light, far, far), "{far} is behind {light:?}");
        }
        assert!(behind > cases / 4, "only {behind} points behind the apex");
    }

    /// A box that holds a point inside the cone (strictly: at most 0.99 of the cutoff angle
    /// from the axis), or holds the apex itself (points just in front of it are inside), is
    /// never culled, however the point sits in the box (near a corner too, where the box's
    /// sphere is loosest).
    #[test]
    fn a_box_holding_a_point_of_the_cone_is_kept() {
        let mut next = uniform(0x51ab_c0de_7e57_0001u64);
        let cases = if cfg!(miri) { 30 } else { 4000 };
        for i in 0..cases {
            let (apex, dir) = apex_and_direction(&mut next);
            let Some((light, axis, theta, _)) = spot_light(apex, dir, 1.0 + next() * 89.0) else {
                continue;
            };
            let p = if i % 4 == 0 {
                apex
            } else {
                let d = at_angle(axis, theta * 0.99 * next(), next() * core::f32::consts::TAU);
                apex + d * (0.05 + next() * 8.0)
            };
            // The point at a random place of a random box, near a corner one time in two.
            let size = Vec3::new(next(), next(), next()) * 2.0 + Vec3::splat(0.001);
            let f = Vec3::new(next(), next(), next());
            let f = if i % 2 == 0 { f * 0.02 } else { f };
            let lo = p - size * f;
            let hi = lo + size;
            assert!(
                cone_meets(&light, lo, hi),
                "[{lo}, {hi}] holds {p}, inside the cone of {light:?}"
            );
        }
    }

    /// Where the kernels' cosine puts a point inside the cone (`-L·S >= cos_cutoff`, with their
    /// rounding), a small box around it is kept: points at the edge of the cone, a few ulps of
    /// the cosine either side, for cutoffs down to 0 (a cone of zero angle lights the points its
    /// cosine rounds to 1 at, up to about `√(2ε)` off the axis).
    #[test]
    fn a_box_around_a_point_the_kernels_light_is_kept() {
        let mut next = uniform(0x00ed_6e0f_c0e5_0003_u64);
        let (mut lit, cases) = (0, if cfg!(miri) { 60 } else { 8000 });
        for i in 0..cases {
            let (apex, dir) = apex_and_direction(&mut next);
            let degrees = match i % 4 {
                0 => 0.0,
                1 => next() * 0.1,
                _ => next() * 90.0,
            };
            let Some((light, axis, theta, cos_cutoff)) = spot_light(apex, dir, degrees) else {
                continue;
            };
            // At the edge: the cutoff angle moved by up to 2^-11 radians either way.
            let phi = (theta + (next() * 2.0 - 1.0) / 2048.0).max(0.0);
            let t = 0.5 + next() * 8.0;
            let p = apex + at_angle(axis, phi, next() * core::f32::consts::TAU) * t;
            let c = kernel_cosine(apex, p, axis);
            if c < cos_cutoff {
                continue;
            }
            lit += 1;
            let half = Vec3::splat(t * 1e-6);
            assert!(
                cone_meets(&light, p - half, p + half),
                "{p} is lit by the cone of {light:?} (cosine {c}) but its box was culled"
            );
        }
        assert!(lit > cases / 8, "only {lit} points lit");
    }

    /// The margin for the kernels' edge grows with the distance from the apex of the box's
    /// farthest point, `|V| + ρ`, not of its center: a cone of zero angle lights a point
    /// `r · 3·10⁻⁴` off its axis (where its cosine rounds to 1), and a large box with that point
    /// at its corner nearest the apex, the rest of the box beyond it and off the axis, is kept.
    #[test]
    fn a_large_box_with_a_lit_corner_is_kept() {
        // The axis perpendicular to the box's diagonal (1, 1, 1), along which the box extends.
        let dir = Vec3::new(1.0, -1.0, 0.0);
        let spot = crate::Spot::from_degrees(dir, 0.0, 1.0).unwrap();
        let axis = normalize_robust(dir).unwrap();
        let diagonal = Vec3::ONE.normalize();
        let mut found = 0;
        for k in 0..40 {
            let apex = Vec3::new(0.25 * k as f32, -0.5, 1.0 + 0.125 * k as f32);
            // The widest angle off the axis at which the kernels' cosine still rounds to 1.
            let lit = (0..400).map(|i| 4e-4 - 1e-6 * i as f32).find_map(|phi| {
                let p = apex + (axis * libm::cosf(phi) + diagonal * libm::sinf(phi));
                (kernel_cosine(apex, p, axis) >= spot.cos_cutoff).then_some((p, phi))
            });
            let Some((p, phi)) = lit else { continue };
            if phi < 2e-4 {
                continue;
            }
            found += 1;
            let light = Light::point(apex, Vec3::ONE, Attenuation::NONE).with_spot(spot);
            // ρ = 5: the box's center 5 beyond its lit corner, along the diagonal.
            let hi = p + Vec3::splat(10.0 / 3.0f32.sqrt());
            assert!(
                cone_meets(&light, p, hi),
                "[{p}, {hi}]: {p} is lit ({phi} off the axis)"
            );
        }
        assert!(found > 10, "only {found} lit points found");
    }

    /// A box whose sphere is well outside the cone, by twice the test's margin or more, is
    /// culled: the sphere's distance from the cone is `|V| sin(φ - θ)` for a center at the
    /// angle `φ` in `(θ, θ + 90°)` from the axis, and the test must find it.
    #[test]
    fn a_box_well_outside_the_cone_is_culled() {
        let mut next = uniform(0x0c0f_fee0_5eed_0002u64);
        let (mut tested, cases) = (0, if cfg!(miri) { 30 } else { 4000 });
        for _ in 0..cases {
            let (apex, dir) = apex_and_direction(&mut next);
            let Some((light, axis, theta, _)) = spot_light(apex, dir, 1.0 + next() * 89.0) else {
                continue;
            };
            let past = 0.05 + next() * 1.5;
            let t = 0.5 + next() * 8.0;
            let m = apex + at_angle(axis, theta + past, next() * core::f32::consts::TAU) * t;
            let half = Vec3::new(next(), next(), next()) * 0.3 * t * libm::sinf(past);
            let (lo, hi) = (m - half, m + half);
            let (v, rho) = (f64::from(t), f64::from(half.length()));
            let distance = v * f64::from(past).sin();
            let margin = rho + (v + rho) * (1.0 / 131_072.0 + 1.0 / 1024.0);
            if distance < 2.0 * margin + 1e-3 {
                continue;
            }
            tested += 1;
            assert!(
                !cone_meets(&light, lo, hi),
                "[{lo}, {hi}] is {distance} from the cone of {light:?}, margin {margin}"
            );
        }
        assert!(tested > cases / 4, "only {tested} boxes tested");
    }

    /// The lane test gives [`cull::sphere_intersects_box`]'s answer for every light, boxes
    /// that touch the spheres included.
    #[test]
    fn the_lane_test_is_the_scalar_test() {
        let mut u = uniform(0x1234_5678_9abc_def1u64);
        let mut next = move || u() * 8.0 - 4.0;
        let mut lights = [Light::directional(Vec3::Z, Vec3::ONE); 40];
        for (i, l) in lights.iter_mut().enumerate().skip(3) {
            let c = Vec3::new(next(), next(), next());
            let r = (next() + 4.0) * 0.3 + 0.01;
            *l = Light::point(c, Vec3::ONE, Attenuation::windowed(r).unwrap());
            if i % 7 == 0 {
                *l = Light::point(c, Vec3::ONE, Attenuation::NONE);
            }
        }
        let s = Spheres::new(&lights);
        for _ in 0..if cfg!(miri) { 20 } else { 2000 } {
            let a = Vec3::new(next(), next(), next());
            let b = a + Vec3::new(next(), next(), next()).abs() * 0.5;
            let mut at = 0;
            while at < lights.len() {
                let m16 = s.meets::<Fast>(at, a, b);
                let m = Fast::select(m16, Fast::splat(1.0), Fast::splat(0.0));
                for lane in 0..<Fast as Lane>::LANES {
                    let Some(light) = lights.get(at + lane) else {
                        break;
                    };
                    let want = keep(light, Some((a, b)));
                    assert_eq!(m.lane(lane) != 0.0, want, "light {}", at + lane);
                    assert_eq!(s.meets::<f32>(at + lane, a, b), want);
                }
                at += <Fast as Lane>::LANES;
            }
        }
    }

    /// The survivors of a box are the lights that meet it by the scalar tests (the reach
    /// sphere, then the cone), in scene order, also past the cache of [`CACHED`] lights; and
    /// without a box, every light.
    #[test]
    fn the_survivors_are_the_lights_the_scalar_tests_keep() {
        let mut u = uniform(0x5eed_0fc0_1100_u64);
        let mut next = move || u() * 8.0 - 4.0;
        let mut lights = [Light::directional(Vec3::Z, Vec3::ONE); CACHED + 77];
        for (i, l) in lights.iter_mut().enumerate() {
            let c = Vec3::new(next(), next(), next());
            let r = (next() + 4.0) * 0.2 + 0.01;
            *l = match i % 5 {
                0 => Light::directional(c, Vec3::ONE),
                1 => Light::point(c, Vec3::ONE, Attenuation::NONE),
                _ => Light::point(c, Vec3::ONE, Attenuation::windowed(r).unwrap()),
            };
            if i % 3 == 0 {
                let spot = crate::Spot::from_degrees(Vec3::new(next(), next(), -4.5), 30.0, 1.0);
                *l = l.with_spot(spot.unwrap());
            }
        }
        let cull = LightCull::new(&lights);
        // Every level this CPU has (the lanes of the bitset's test: 4, 8 and 16 wide).
        let top = crate::dispatch::Level::detect_or_baseline();
        let isas = [
            crate::dispatch::Isa::Baseline,
            crate::dispatch::Isa::Avx2Fma,
            crate::dispatch::Isa::Avx512,
        ];
        let mut kept = 0;
        let boxes = if cfg!(miri) { 3 } else { 200 };
        for level in isas.map(|isa| top.at_most(isa)) {
            let all: std::vec::Vec<usize> = cull.survivors(level, None).collect();
            assert_eq!(all, (0..lights.len()).collect::<std::vec::Vec<_>>());
            // A scene of 37 lights, not whole words or groups: the lanes past it (zero
            // spheres, which a box about the origin would meet) are not survivors.
            let few = &lights[..37];
            let (lo, hi) = (Vec3::splat(-0.5), Vec3::splat(0.5));
            let got: std::vec::Vec<usize> = LightCull::new(few)
                .survivors(level, Some((lo, hi)))
                .collect();
            let want: std::vec::Vec<usize> = (0..few.len())
                .filter(|&i| keep(&few[i], Some((lo, hi))) && cone_meets(&few[i], lo, hi))
                .collect();
            assert_eq!(got, want, "{level:?}: 37 lights");
            let none: std::vec::Vec<usize> = LightCull::new(few).survivors(level, None).collect();
            assert_eq!(none, (0..37).collect::<std::vec::Vec<_>>());
            kept = 0;
            let mut next = {
                let mut u = uniform(0xb0c5_5eed_u64);
                move || u() * 8.0 - 4.0
            };
            for _ in 0..boxes {
                let lo = Vec3::new(next(), next(), next());
                let hi = lo + Vec3::new(next(), next(), next()).abs() * 0.3;
                let got: std::vec::Vec<usize> = cull.survivors(level, Some((lo, hi))).collect();
                let want: std::vec::Vec<usize> = (0..lights.len())
                    .filter(|&i| keep(&lights[i], Some((lo, hi))) && cone_meets(&lights[i], lo, hi))
                    .collect();
                assert_eq!(got, want, "{level:?}: box {lo} {hi}");
                kept += got.len();
            }
        }
        // The boxes neither keep every light nor none.
        assert!(kept > boxes && kept < boxes * lights.len() / 2, "{kept}");
    }
}
