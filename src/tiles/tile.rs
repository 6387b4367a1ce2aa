//! One tile of an image: its points gathered into stack buffers ([`Buffers`]) (only the covered
//! ones, where a coverage mask is given), or decoded from an encoded G-buffer ([`GBuffer`]), its
//! box culled against the lights ([`crate::cull`]), shaded in passes through [`crate::batch`]'s
//! kernels, and its results scattered back, or encoded to display pixels ([`Pixels`]) first.

use glam::Vec3;

use super::gbuffer::{GBuffer, Pixels, Row};
use super::list::Lists;
use super::size::{MAX_TILE_LIGHTS, TILE_HEIGHT, TILE_WIDTH, VIS_LIGHTS};
use crate::batch::{self, Surfaces};
use crate::cull::{self, LightCull};
use crate::encode::{self, ToneMap};
use crate::lanes::dispatch::Level;
use crate::lanes::{Body, Exec, Lane};
use crate::model::prepare::Prepared;
use crate::types::checks::span;
use crate::types::{Material, Scene};

/// The points of a tile.
const POINTS: usize = TILE_WIDTH * TILE_HEIGHT;

/// The columns of a block. A tile's points are held in its buffers **block by block**: blocks of
/// `BLOCK` columns (the last one narrower where the tile is), left to right, each block's rows
/// one after another ([`held`]). So a lane group of 16 points is a `4 × 4` square of pixels in a
/// full tile, not 16 pixels of one row: on `examples/deferred.rs`'s frame, 9% fewer of the
/// groups have some light to evaluate (`BENCHMARKS.md`). Each point's result does not depend on
/// where it is held (the kernel's lanes are independent, its skips exact).
const BLOCK: usize = 4;

/// Where a tile `w` points wide and `h` high holds its point at row `r`, column `c`
/// ([`BLOCK`]): the block's first column `j = c - c mod BLOCK`, its width `b = min(BLOCK, w - j)`,
/// and `j · h + r · b + (c - j)`.
#[inline(always)]
fn held(r: usize, c: usize, w: usize, h: usize) -> usize {
    let j = c - c % BLOCK;
    let b = w.saturating_sub(j).min(BLOCK);
    j * h + r * b + (c - j)
}

/// The runs of a tile `w` wide and `h` high: for each row `r` and block of first column `j`,
/// `(r, j, b)` with `b` the block's width. A run is `b` points next to each other both in the
/// tile's rows and where the tile holds them (at [`held`]`(r, j, w, h)`).
fn runs(w: usize, h: usize) -> impl Iterator<Item = (usize, usize, usize)> {
    (0..h).flat_map(move |r| blocks(w).map(move |(j, b)| (r, j, b)))
}

/// The blocks of a tile `w` wide: each one's first column `j` and width `b` ([`BLOCK`], the
/// last one narrower). (Not `step_by`, whose check of a zero step can stay in the code at
/// `opt-level = "z"`, a panic path.)
fn blocks(w: usize) -> impl Iterator<Item = (usize, usize)> {
    (0..w.div_ceil(BLOCK)).map(move |k| {
        let j = k * BLOCK;
        (j, w.saturating_sub(j).min(BLOCK))
    })
}

/// `dst[d..d + b] = src[s..s + b]` (nothing where either is out of bounds), with the common
/// `b = BLOCK` as one fixed-size copy. (Not `copy_from_slice`, whose length check can stay in
/// the code at `opt-level = "z"`.)
#[inline(always)]
fn copy_run<T: Copy>(dst: &mut [T], d: usize, src: &[T], s: usize, b: usize) {
    let (Some(d), Some(s)) = (dst.get_mut(d..d + b), src.get(s..s + b)) else {
        return;
    };
    if let (Ok(d), Ok(s)) = (
        <&mut [T; BLOCK]>::try_from(&mut *d),
        <&[T; BLOCK]>::try_from(s),
    ) {
        *d = *s;
    } else {
        for (d, s) in d.iter_mut().zip(s) {
            *d = *s;
        }
    }
}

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
    /// The tile's light list, and the previous tile's.
    list: Lists,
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
            list: Lists::new(),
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
    /// The scene and material prepared, for the lights' plans.
    pre: Prepared,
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
            pre: Prepared::new(scene, material),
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
            pre: Prepared::new(scene, material),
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
        b.list.begin();
        for i in self.cull.survivors(self.level, bounds) {
            if let Some(light) = self.scene.lights.get(i) {
                b.list.put(k, i, light, &self.pre);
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
        b.list.end(k);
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
        // The pass's lights, as their plans (the kernel's scene has none of its own).
        let (plans, index) = b.list.current(k);
        let (lights, planned) = (&[], Some(plans));
        // Visibility: the pass's lights' slices, gathered for the tile.
        let mut vis: [&[f32]; VIS_LIGHTS] = [&[]; VIS_LIGHTS];
        if let Some(v) = s.visibility {
            for (d, &i) in b.visibility.iter_mut().zip(index) {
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
            let parts = [o, sec];
            batch::shade_checked_split(self.level, &scene, material, planned, &tile, n, parts);
        } else if first {
            let scene = Scene { lights, ..*scene };
            let o = b.out.each_mut().map(|c| c.get_mut(..n).unwrap_or(&mut []));
            batch::shade_checked(self.level, &scene, material, planned, &tile, n, o);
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
                let m = dark(material);
                batch::shade_checked_split(self.level, &scene, &m, planned, &tile, n, [p, sec]);
                let [acc, pass] = &mut b.secondary;
                add(acc, pass, n);
            } else {
                batch::shade_checked(self.level, &scene, &dark(material), planned, &tile, n, p);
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
/// normals, albedo: every pixel of the tile, row after row, then moved to where the tile holds
/// them, [`BLOCK`], or the picked ones to the front), and the picked pixels' specular data and
/// occlusion.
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
    let columns = b.position.iter_mut().chain(&mut b.normal);
    for c in columns.chain(&mut b.albedo) {
        match pick.slots {
            None => to_blocks(c, t),
            Some(slots) => compact(c, slots, t.w),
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

/// Moves the values of tile `t` (row after row in `c`) to where the tile holds them
/// ([`held`]).
fn to_blocks(c: &mut Col, t: Rect) {
    let rows = *c;
    if full(t) {
        let (rows, _) = rows.as_chunks::<BLOCK>();
        let (runs, _) = c.as_chunks_mut::<BLOCK>();
        // Block `b`'s run of row `r` is the row's run `b`.
        let (blocks, _) = runs.as_chunks_mut::<TILE_HEIGHT>();
        for (b, block) in blocks.iter_mut().enumerate() {
            for (r, run) in block.iter_mut().enumerate() {
                if let Some(s) = rows.get(r * (TILE_WIDTH / BLOCK) + b) {
                    *run = *s;
                }
            }
        }
    } else {
        for (r, j, b) in runs(t.w, t.h) {
            copy_run(c, held(r, j, t.w, t.h), &rows, r * t.w + j, b);
        }
    }
}

/// Whether `t` is a whole tile, [`TILE_WIDTH`] × [`TILE_HEIGHT`] (most are): its runs are all
/// [`BLOCK`] long, and the moves take constant bounds.
#[inline(always)]
fn full(t: Rect) -> bool {
    (t.w, t.h) == (TILE_WIDTH, TILE_HEIGHT)
}

/// The row and column of a place in a tile, `row · TILE_WIDTH + column` (a slot of
/// [`covered`]).
#[inline(always)]
fn place(slot: u8) -> (usize, usize) {
    let slot = usize::from(slot);
    (slot / TILE_WIDTH, slot % TILE_WIDTH)
}

/// Moves the values of a tile `w` wide (row after row in `c`) at `slots` (places in the tile,
/// `row · TILE_WIDTH + column`) to the front of `c`, in the slots' order.
fn compact(c: &mut Col, slots: &[u8], w: usize) {
    let rows = *c;
    for (d, &slot) in c.iter_mut().zip(slots) {
        let (r, col) = place(slot);
        if let Some(&v) = rows.get(r * w + col) {
            *d = v;
        }
    }
}

/// The covered points of tile `t` of an image `width` wide (`on(i)`: point `i` has a surface;
/// `count(from, w)`: how many of points `from..from + w` have one): their places in the tile
/// (`row · TILE_WIDTH + column`), block by block and row by row in each ([`BLOCK`]), into
/// `slots`; returns how many. Where every point is covered, `slots` is not written (the caller
/// takes every point then, held as [`held`] says).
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
    for (j, b) in blocks(t.w) {
        for r in 0..t.h {
            let from = (t.y + r) * width + t.x;
            for c in j..j + b {
                if let (true, Some(slot)) = (on(from + c), slots.get_mut(k)) {
                    // r · TILE_WIDTH + c < POINTS = 128: a u8.
                    *slot = (r * TILE_WIDTH + c) as u8;
                    k += 1;
                }
            }
        }
    }
    k
}

/// Which points of a tile are gathered and scattered: all of tile `t` (`slots` is `None`, held
/// as [`held`] says), or those at `slots` (places in the tile, `row · TILE_WIDTH + column`, held
/// in the slots' order).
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
                    let (r, c) = place(slot);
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
                    let (r, c) = place(slot);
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

/// Copies the tile's points of `src` (the whole image) into `dst`, where the tile holds them
/// ([`held`]).
fn gather(dst: &mut [f32], src: &[f32], width: usize, t: Rect) {
    if full(t) {
        let (runs, _) = dst.as_chunks_mut::<BLOCK>();
        for r in 0..TILE_HEIGHT {
            let from = (t.y + r) * width + t.x;
            let row = src.get(from..from + TILE_WIDTH).unwrap_or(&[]);
            let (row, _) = row.as_chunks::<BLOCK>();
            for (b, run) in row.iter().enumerate() {
                if let Some(d) = runs.get_mut(b * TILE_HEIGHT + r) {
                    *d = *run;
                }
            }
        }
    } else {
        for (r, j, b) in runs(t.w, t.h) {
            let from = (t.y + r) * width + t.x + j;
            copy_run(dst, held(r, j, t.w, t.h), src, from, b);
        }
    }
}

/// Copies the tile's results `src` (held as [`held`] says) into `dst`, whose row 0 is image
/// row `y0`.
fn scatter<T: Copy>(dst: &mut [T], src: &[T], width: usize, t: Rect, y0: usize) {
    if full(t) {
        let (runs, _) = src.as_chunks::<BLOCK>();
        for r in 0..TILE_HEIGHT {
            let to = (t.y - y0 + r) * width + t.x;
            let row = dst.get_mut(to..to + TILE_WIDTH).unwrap_or(&mut []);
            let (row, _) = row.as_chunks_mut::<BLOCK>();
            for (b, d) in row.iter_mut().enumerate() {
                if let Some(run) = runs.get(b * TILE_HEIGHT + r) {
                    *d = *run;
                }
            }
        }
    } else {
        for (r, j, b) in runs(t.w, t.h) {
            let to = (t.y - y0 + r) * width + t.x + j;
            copy_run(dst, to, src, held(r, j, t.w, t.h), b);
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
