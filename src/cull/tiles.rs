//! The tiles' cull: the box of a tile's points ([`tile_box`]), the cached reach spheres of a
//! scene's lights ([`LightCull`]) and the survivors of a box in scene order ([`Survivors`]).

use glam::Vec3;

use super::cone::cone_meets;
use super::region::{MARGIN, Reach, axis_gap, reach, sphere_intersects_box};
use crate::lanes::dispatch::Level;
use crate::lanes::{Body, Exec, Lane, Vec3x};
use crate::types::Light;
use crate::types::checks::span;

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
    use crate::cull::uniform;
    use crate::lanes::Fast;
    use crate::lanes::dispatch::Isa;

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
