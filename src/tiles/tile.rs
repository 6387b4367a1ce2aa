//! One tile of an image: its points gathered into stack buffers ([`Buffers`]) (only the covered
//! ones, where a coverage mask is given), or decoded from an encoded G-buffer ([`GBuffer`]), its
//! box culled against the lights ([`crate::cull`]), shaded in passes through [`crate::batch`]'s
//! kernels, and its results scattered back, or encoded to display pixels ([`Pixels`]) first.

use glam::Vec3;

use super::gbuffer::{GBuffer, Pixels, Row};
use super::size::{MAX_TILE_LIGHTS, TILE_HEIGHT, TILE_WIDTH, VIS_LIGHTS};
use crate::batch::{self, Surfaces};
use crate::cull::{self, LightCull};
use crate::encode::{self, ToneMap};
use crate::lanes::dispatch::Level;
use crate::lanes::{Body, Exec, Lane};
use crate::types::checks::span;
use crate::types::{Light, Material, Scene};

/// The points of a tile.
const POINTS: usize = TILE_WIDTH * TILE_HEIGHT;

/// One column of a tile.
type Col = [f32; POINTS];

/// The per-call buffers: a tile's points, its light list, its results.
pub(super) struct Buffers {
    position: [Col; 3],
    normal: [Col; 3],
    albedo: [Col; 3],
    /// Per-point specular amount and power.
    specular: [Col; 2],
    /// Per-point ambient occlusion.
    occlusion: Col,
    visibility: [Col; VIS_LIGHTS],
    /// The tile's results (its primary colors, where the lit color is clamped).
    out: [Col; 3],
    /// A later pass's results (its primary colors, where the lit color is clamped).
    pass: [Col; 3],
    /// Where the lit color is clamped: the secondary colors of the tile, and of a later pass
    /// (GL clamps each sum over every light, so the passes add unclamped parts).
    secondary: [[Col; 3]; 2],
    lights: [Light; MAX_TILE_LIGHTS],
    index: [usize; MAX_TILE_LIGHTS],
    /// The tile's display pixels, where they are encoded.
    rgba: [[u8; 4]; POINTS],
    /// The same as `0RGB` words.
    xrgb: [u32; POINTS],
}

impl Buffers {
    pub(super) fn new() -> Self {
        const Z: Col = [0.0; POINTS];
        Buffers {
            position: [Z; 3],
            normal: [Z; 3],
            albedo: [Z; 3],
            specular: [Z; 2],
            occlusion: Z,
            visibility: [Z; VIS_LIGHTS],
            out: [Z; 3],
            pass: [Z; 3],
            secondary: [[Z; 3]; 2],
            lights: [Light::directional(Vec3::Z, Vec3::ZERO); MAX_TILE_LIGHTS],
            index: [0; MAX_TILE_LIGHTS],
            rgba: [[0; 4]; POINTS],
            xrgb: [0; POINTS],
        }
    }
}

/// Where an image's points come from.
#[derive(Clone, Copy)]
enum Input<'a> {
    /// Points as slices (checked), with the mask of those to shade (checked: the points'
    /// length; `None`: all).
    Points(&'a Surfaces<'a>, Option<&'a [bool]>),
    /// An encoded G-buffer (checked) of this many rows, decoded a tile at a time; only its
    /// covered pixels ([`GBuffer::covers`]) are shaded.
    GBuffer(&'a GBuffer<'a>, usize),
}

/// Where an image's (or a band's) results go.
pub(super) enum Out<'o> {
    /// Linear RGB, `[r, g, b]`.
    Linear([&'o mut [f32]; 3]),
    /// Display pixels, after the tone curve.
    Pixels(Pixels<'o>, ToneMap),
}

/// Which optional inputs the shaded points have.
#[derive(Clone, Copy)]
struct Has<'a> {
    albedo: bool,
    amount: bool,
    power: bool,
    occlusion: bool,
    visibility: Option<&'a [&'a [f32]]>,
}

/// An image being shaded: the call's checked inputs, the level its kernels run at and the
/// lights' cull, shared by every tile.
pub(super) struct Image<'a> {
    level: Level,
    scene: &'a Scene<'a>,
    material: &'a Material,
    input: Input<'a>,
    width: usize,
    cull: &'a LightCull<'a>,
}

impl<'a> Image<'a> {
    /// The image of `width × len / width` points `surfaces` (checked), shaded at `level`.
    pub(super) fn new(
        level: Level,
        scene: &'a Scene<'a>,
        material: &'a Material,
        surfaces: &'a Surfaces<'a>,
        width: usize,
        cull: &'a LightCull<'a>,
    ) -> Self {
        Image {
            level,
            scene,
            material,
            input: Input::Points(surfaces, None),
            width,
            cull,
        }
    }

    /// The image of the G-buffer `g` (checked: `height` rows), shaded at `level`.
    pub(super) fn gbuffer(
        level: Level,
        scene: &'a Scene<'a>,
        material: &'a Material,
        g: &'a GBuffer<'a>,
        height: usize,
        cull: &'a LightCull<'a>,
    ) -> Self {
        Image {
            level,
            scene,
            material,
            input: Input::GBuffer(g, height),
            width: g.width,
            cull,
        }
    }

    /// The same image with only the points of `coverage` (checked: the points' length) shaded
    /// (of an image of points; a G-buffer's coverage is its depth's).
    pub(super) fn with_coverage(self, coverage: Option<&'a [bool]>) -> Self {
        match self.input {
            Input::Points(s, _) => Image {
                input: Input::Points(s, coverage),
                ..self
            },
            Input::GBuffer(..) => self,
        }
    }

    /// The optional inputs of the shaded points.
    fn has(&self) -> Has<'a> {
        match self.input {
            Input::Points(s, _) => Has {
                albedo: s.albedo.is_some(),
                amount: s.specular_amount.is_some(),
                power: s.specular_power.is_some(),
                occlusion: s.occlusion.is_some(),
                visibility: s.visibility,
            },
            Input::GBuffer(g, _) => Has {
                albedo: true,
                amount: g.specular_amount.is_some(),
                power: g.specular_power.is_some(),
                occlusion: g.occlusion.is_some(),
                visibility: None,
            },
        }
    }

    /// Rows `y0..y0 + rows` of the image, tile by tile. `out` holds those rows only (its index
    /// 0 is point `y0 · width`).
    pub(super) fn band(&self, y0: usize, rows: usize, out: &mut Out, b: &mut Buffers) {
        let mut ty = 0;
        while ty < rows {
            let th = (rows - ty).min(TILE_HEIGHT);
            let mut tx = 0;
            while tx < self.width {
                let tw = (self.width - tx).min(TILE_WIDTH);
                let tile = Rect {
                    x: tx,
                    y: y0 + ty,
                    w: tw,
                    h: th,
                };
                self.tile(tile, ty, out, b);
                tx += tw;
            }
            ty += th;
        }
    }

    /// Shades one tile: gather (or decode), bound, cull, shade in passes, scatter (or encode
    /// and scatter). `ty` is the tile's first row within `out`. A tile with no covered point is
    /// left as it is, at the cost of reading its mask (or depths); a tile with some gathers,
    /// shades and writes only those.
    fn tile(&self, t: Rect, ty: usize, out: &mut Out, b: &mut Buffers) {
        let width = self.width;
        // The gathered points' places in the tile, where a coverage mask drops some.
        let mut places = [0u8; POINTS];
        let n = match self.input {
            Input::Points(_, None) => t.w * t.h,
            Input::Points(_, Some(mask)) => covered(
                |i| mask.get(i).copied().unwrap_or(false),
                |from, w| span(mask, from, w).iter().filter(|&&c| c).count(),
                width,
                t,
                &mut places,
            ),
            Input::GBuffer(g, _) => covered(
                |i| g.covers(i),
                |from, w| g.covered_in(from, w),
                width,
                t,
                &mut places,
            ),
        };
        if n == 0 {
            return;
        }
        // Every point of the tile, or the covered ones only.
        let slots = (n < t.w * t.h).then(|| places.get(..n).unwrap_or(&[]));
        let pick = Pick { width, t, slots };
        match self.input {
            Input::Points(s, _) => gather_points(s, pick, b),
            Input::GBuffer(g, height) => decode(self.level, g, height, pick, b),
        }
        self.shade(pick, n, b);
        let y0 = t.y - ty;
        match out {
            Out::Linear(out) => {
                for (d, src) in out.iter_mut().zip(&b.out) {
                    pick.scatter(d, src, y0);
                }
            }
            Out::Pixels(px, tone) => self.encode(pick, n, px, *tone, y0, b),
        }
    }

    /// Encodes the tile's `n` shaded points (in `b.out`) as `px` at the image's level (the
    /// encoders' own loop: [`encode::rgba8_at`]'s and [`encode::xrgb8888_at`]'s bits) and
    /// scatters them.
    fn encode(
        &self,
        pick: Pick,
        n: usize,
        px: &mut Pixels,
        tone: ToneMap,
        y0: usize,
        b: &mut Buffers,
    ) {
        let rgb = cut(&b.out, n);
        match px {
            Pixels::Rgba8 { pixels, alpha } => {
                let alpha = *alpha;
                let codes = b.rgba.get_mut(..n).unwrap_or(&mut []);
                let pack = |c| encode::pack_rgba(c, alpha);
                encode::pixels_checked(self.level, rgb, n, tone, codes, pack);
                pick.scatter(pixels, codes, y0);
            }
            Pixels::Xrgb8888(words) => {
                let codes = b.xrgb.get_mut(..n).unwrap_or(&mut []);
                encode::pixels_checked(self.level, rgb, n, tone, codes, encode::pack_xrgb);
                pick.scatter(words, codes, y0);
            }
        }
    }

    /// The tile's `n` gathered points (in `b`) culled and shaded into `b.out`.
    fn shade(&self, pick: Pick, n: usize, b: &mut Buffers) {
        let bounds = cull::tile_box(self.level, cut(&b.position, n), cut(&b.normal, n), n);
        let cap = if self.has().visibility.is_some() {
            VIS_LIGHTS
        } else {
            MAX_TILE_LIGHTS
        };
        // The survivors, in scene order, a pass whenever the list is full.
        let mut k = 0;
        let mut first = true;
        for i in self.cull.survivors(self.level, bounds) {
            if let (Some(l), Some(x), Some(light)) = (
                b.lights.get_mut(k),
                b.index.get_mut(k),
                self.scene.lights.get(i),
            ) {
                *l = *light;
                *x = i;
                k += 1;
            }
            if k >= cap {
                self.pass(pick, n, k, first, b);
                first = false;
                k = 0;
            }
        }
        if k > 0 || first {
            self.pass(pick, n, k, first, b);
        }
        if self.scene.clamp_color {
            // GL's clamp of the sums over every light: each part, then their sum.
            let [sec, _] = &b.secondary;
            for (o, s) in b.out.iter_mut().zip(sec) {
                for (o, s) in o.iter_mut().zip(s).take(n) {
                    *o = batch::color_sum(true, *o, *s);
                }
            }
        }
    }

    /// One pass over the tile's `n` gathered points with the first `k` lights of the list: into
    /// `b.out` for the `first` pass (with the emission and the global ambient), added to it for
    /// the others (their lights' terms only). Where the scene clamps the lit color, the passes
    /// are unclamped and split (primary into `b.out`, secondary into `b.secondary[0]`), and the
    /// tile clamps their sums.
    fn pass(&self, pick: Pick, n: usize, k: usize, first: bool, b: &mut Buffers) {
        let (scene, material, s) = (self.scene, self.material, self.has());
        let lights = b.lights.get(..k).unwrap_or(&[]);
        // Visibility: the pass's lights' slices, gathered for the tile.
        let mut vis: [&[f32]; VIS_LIGHTS] = [&[]; VIS_LIGHTS];
        if let Some(v) = s.visibility {
            for (d, &i) in b.visibility.iter_mut().zip(b.index.get(..k).unwrap_or(&[])) {
                pick.gather(d, v.get(i).copied().unwrap_or(&[]));
            }
            for (r, c) in vis.iter_mut().zip(&b.visibility) {
                *r = c.get(..n).unwrap_or(&[]);
            }
        }
        let [amount, power] = &b.specular;
        let tile = Surfaces {
            albedo: s.albedo.then(|| cut(&b.albedo, n)),
            visibility: s.visibility.map(|_| vis.get(..k).unwrap_or(&[])),
            specular_amount: s.amount.then(|| amount.get(..n).unwrap_or(&[])),
            specular_power: s.power.then(|| power.get(..n).unwrap_or(&[])),
            occlusion: s.occlusion.then(|| b.occlusion.get(..n).unwrap_or(&[])),
            ..Surfaces::new(cut(&b.position, n), cut(&b.normal, n))
        };
        let clamp = scene.clamp_color;
        let first_of = |scene: &Scene| Scene {
            lights,
            clamp_color: false,
            ..*scene
        };
        if first && clamp {
            let o = b.out.each_mut().map(|c| c.get_mut(..n).unwrap_or(&mut []));
            let [sec, _] = &mut b.secondary;
            let sec = sec.each_mut().map(|c| c.get_mut(..n).unwrap_or(&mut []));
            let scene = first_of(scene);
            batch::shade_checked_split(self.level, &scene, material, &tile, n, o, sec);
        } else if first {
            let scene = Scene { lights, ..*scene };
            let o = b.out.each_mut().map(|c| c.get_mut(..n).unwrap_or(&mut []));
            batch::shade_checked(self.level, &scene, material, &tile, n, o);
        } else {
            // The lights' terms only: no emission, no global ambient (the first pass has them).
            let dark = |m: &Material| Material {
                emissive: Vec3::ZERO,
                ..*m
            };
            let scene = Scene {
                ambient: Vec3::ZERO,
                back: scene.back.as_ref().map(dark),
                ..first_of(scene)
            };
            let p = b.pass.each_mut().map(|c| c.get_mut(..n).unwrap_or(&mut []));
            if clamp {
                let [_, sec] = &mut b.secondary;
                let sec = sec.each_mut().map(|c| c.get_mut(..n).unwrap_or(&mut []));
                batch::shade_checked_split(self.level, &scene, &dark(material), &tile, n, p, sec);
                let [acc, pass] = &mut b.secondary;
                add(acc, pass, n);
            } else {
                batch::shade_checked(self.level, &scene, &dark(material), &tile, n, p);
            }
            add(&mut b.out, &b.pass, n);
        }
    }
}

/// `acc += pass` for the first `n` points of three columns.
fn add(acc: &mut [Col; 3], pass: &[Col; 3], n: usize) {
    for (o, p) in acc.iter_mut().zip(pass) {
        for (o, p) in o.iter_mut().zip(p).take(n) {
            *o += *p;
        }
    }
}

/// The tile's points of `s`, the picked ones, into `b`.
fn gather_points(s: &Surfaces, pick: Pick, b: &mut Buffers) {
    for (d, src) in b.position.iter_mut().zip(s.position) {
        pick.gather(d, src);
    }
    for (d, src) in b.normal.iter_mut().zip(s.normal) {
        pick.gather(d, src);
    }
    if let Some(a) = s.albedo {
        for (d, src) in b.albedo.iter_mut().zip(a) {
            pick.gather(d, src);
        }
    }
    gather_per_point([s.specular_amount, s.specular_power, s.occlusion], pick, b);
}

/// The picked points' optional per-point inputs (specular amount and power, occlusion: those
/// given) into `b`, for points and G-buffers alike.
fn gather_per_point(inputs: [Option<&[f32]>; 3], pick: Pick, b: &mut Buffers) {
    let [amount, power] = &mut b.specular;
    for (dst, src) in [amount, power, &mut b.occlusion].into_iter().zip(inputs) {
        if let Some(src) = src {
            pick.gather(dst, src);
        }
    }
}

/// The tile's pixels of the G-buffer `g` (`height` rows), decoded into `b` (positions,
/// normals, albedo: every pixel of the tile, row after row, then the picked ones moved to the
/// front), and the picked pixels' specular data and occlusion.
fn decode(level: Level, g: &GBuffer, height: usize, pick: Pick, b: &mut Buffers) {
    let t = pick.t;
    level.run(DecodeTile {
        g,
        height,
        t,
        position: &mut b.position,
        normal: &mut b.normal,
        albedo: &mut b.albedo,
    });
    if let Some(slots) = pick.slots {
        let columns = b.position.iter_mut().chain(&mut b.normal);
        for c in columns.chain(&mut b.albedo) {
            compact(c, slots, t.w);
        }
    }
    gather_per_point([g.specular_amount, g.specular_power, g.occlusion], pick, b);
}

/// The rows of tile `t` of the G-buffer `g` (checked: `height` rows) decoded into the tile's
/// columns, a row after another (`row · t.w + column`), at a [`Level`]: a [`Body`], so that
/// the decoders run on the level's lanes (the slice decoders' bits on any).
struct DecodeTile<'a, 'b> {
    g: &'a GBuffer<'a>,
    height: usize,
    t: Rect,
    position: &'b mut [Col; 3],
    normal: &'b mut [Col; 3],
    albedo: &'b mut [Col; 3],
}

impl Body for DecodeTile<'_, '_> {
    #[inline(always)]
    fn run<L: Lane>(self) {
        let t = self.t;
        let [px, py, pz] = self.position;
        let [nx, ny, nz] = self.normal;
        let [ar, ag, ab] = self.albedo;
        for r in 0..t.h {
            let at = r * t.w;
            let row = Row {
                position: [tail(px, at), tail(py, at), tail(pz, at)],
                normal: [tail(nx, at), tail(ny, at), tail(nz, at)],
                albedo: [tail(ar, at), tail(ag, at), tail(ab, at)],
            };
            self.g
                .decode_row::<L>([t.x, t.y + r, t.w], self.height, row);
        }
    }
}

/// `c[at..]` (empty past the end).
#[inline(always)]
fn tail(c: &mut Col, at: usize) -> &mut [f32] {
    c.get_mut(at..).unwrap_or(&mut [])
}

/// Moves the values of a tile `w` wide (row after row in `c`) at `slots` (places in the tile,
/// `row · TILE_WIDTH + column`, increasing) to the front of `c`, in order. In place: the `k`-th
/// slot's value is at `row · w + column >= k`, not yet overwritten.
fn compact(c: &mut Col, slots: &[u8], w: usize) {
    for (k, &slot) in slots.iter().enumerate() {
        let (r, col) = (
            usize::from(slot) / TILE_WIDTH,
            usize::from(slot) % TILE_WIDTH,
        );
        if let Some(&v) = c.get(r * w + col)
            && let Some(d) = c.get_mut(k)
        {
            *d = v;
        }
    }
}

/// The covered points of tile `t` of an image `width` wide (`on(i)`: point `i` has a surface;
/// `count(from, w)`: how many of points `from..from + w` have one): their places in the tile
/// (`row · TILE_WIDTH + column`, in row-major order) into `slots`; returns how many. Where every
/// point is covered, `slots` is not written (the caller takes every point then).
fn covered(
    on: impl Fn(usize) -> bool,
    count: impl Fn(usize, usize) -> usize,
    width: usize,
    t: Rect,
    slots: &mut [u8; POINTS],
) -> usize {
    // Most tiles are covered whole: counted a row at a time (a loop without branches, on
    // lanes), and then no slot is needed.
    let all: usize = (0..t.h).map(|r| count((t.y + r) * width + t.x, t.w)).sum();
    if all == t.w * t.h {
        return all;
    }
    let mut k = 0;
    for r in 0..t.h {
        let from = (t.y + r) * width + t.x;
        for c in 0..t.w {
            if let (true, Some(slot)) = (on(from + c), slots.get_mut(k)) {
                // r · TILE_WIDTH + c < POINTS = 128: a u8.
                *slot = (r * TILE_WIDTH + c) as u8;
                k += 1;
            }
        }
    }
    k
}

/// Which points of a tile are gathered and scattered: all of tile `t` (`slots` is `None`), or
/// those at `slots` (places in the tile, `row · TILE_WIDTH + column`).
#[derive(Clone, Copy)]
struct Pick<'s> {
    width: usize,
    t: Rect,
    slots: Option<&'s [u8]>,
}

impl Pick<'_> {
    /// The picked points of `src` (the whole image) into `dst`, in order.
    fn gather(&self, dst: &mut [f32], src: &[f32]) {
        match self.slots {
            None => gather(dst, src, self.width, self.t),
            Some(slots) => {
                let t = self.t;
                for (d, &slot) in dst.iter_mut().zip(slots) {
                    let (r, c) = (
                        usize::from(slot) / TILE_WIDTH,
                        usize::from(slot) % TILE_WIDTH,
                    );
                    if let Some(v) = src.get((t.y + r) * self.width + t.x + c) {
                        *d = *v;
                    }
                }
            }
        }
    }

    /// The picked points' results `src` (in order) into `dst`, whose row 0 is image row `y0`.
    fn scatter<T: Copy>(&self, dst: &mut [T], src: &[T], y0: usize) {
        match self.slots {
            None => scatter(dst, src, self.width, self.t, y0),
            Some(slots) => {
                let t = self.t;
                for (s, &slot) in src.iter().zip(slots) {
                    let (r, c) = (
                        usize::from(slot) / TILE_WIDTH,
                        usize::from(slot) % TILE_WIDTH,
                    );
                    if let Some(d) = dst.get_mut((t.y - y0 + r) * self.width + t.x + c) {
                        *d = *s;
                    }
                }
            }
        }
    }
}

/// A tile: its first column and row, width and height.
#[derive(Clone, Copy)]
struct Rect {
    x: usize,
    y: usize,
    w: usize,
    h: usize,
}

/// Copies the tile's points of `src` (the whole image) into `dst` (row after row).
fn gather(dst: &mut [f32], src: &[f32], width: usize, t: Rect) {
    for r in 0..t.h {
        let from = (t.y + r) * width + t.x;
        let row = src.get(from..from + t.w).unwrap_or(&[]);
        let to = dst.get_mut(r * t.w..).unwrap_or(&mut []);
        for (d, s) in to.iter_mut().zip(row) {
            *d = *s;
        }
    }
}

/// Copies the tile's results `src` (row after row) into `dst`, whose row 0 is image row `y0`.
fn scatter<T: Copy>(dst: &mut [T], src: &[T], width: usize, t: Rect, y0: usize) {
    for r in 0..t.h {
        let to = (t.y - y0 + r) * width + t.x;
        let row = dst.get_mut(to..to + t.w).unwrap_or(&mut []);
        let from = src.get(r * t.w..).unwrap_or(&[]);
        for (d, s) in row.iter_mut().zip(from) {
            *d = *s;
        }
    }
}

/// The first `n` points of three columns.
fn cut(c: &[Col; 3], n: usize) -> [&[f32]; 3] {
    let [x, y, z] = c;
    [
        x.get(..n).unwrap_or(&[]),
        y.get(..n).unwrap_or(&[]),
        z.get(..n).unwrap_or(&[]),
    ]
}
