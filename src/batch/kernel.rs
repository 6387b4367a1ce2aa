//! The kernel loops: lane groups loaded from the [`Surfaces`], run through the lights with the
//! model's terms, and handed to a [`Sink`]. [`run`] prepares the scene and picks the kernel: one
//! fully specialized for a scene of one kind of light ([`AllLights`] with `K = FIXED | key`),
//! the general one ([`AllLights`] with `K = 0`), or, past [`CHUNK`] lights, [`Blocked`] (whose
//! chunks of one kind of light take the fully specialized loop too: [`chunk_uniform`]). A
//! caller's plans of one kind ([`run_planned`]: a tile's survivors, up to [`PLANNED`]) take
//! [`AllLights`] whatever their number; where a group's normals agree, that loop tests each of
//! their skips first, without a branch ([`idle`]), and runs only the other lights.
//!
//! Each kernel is a [`Body`]: [`Exec::run`] compiles it for the instruction set it runs at
//! ([`crate::lanes`]), so nothing here may use a closure that touches lanes (see `lanes::run`).

use super::sink::Sink;
use super::surfaces::Surfaces;
use crate::lanes::{Body, COMPACT, Exec, Lane, Vec3x};
use crate::model::prepare::{LightPlan, Prepared, Skip, fired};
use crate::model::specialize::{light_kernel, specialized};
use crate::model::terms::{
    At, Highlight, Sums, begin, beyond_reach, finish, idle, pipelined, pipelined_end,
};
use crate::types::{Light, Material, Scene};

/// Lights prepared at once; more lights are taken in chunks of this many.
const CHUNK: usize = 16;
/// Lights' plans a caller's (`run_planned`) uniform scene may have for the kernel that takes each
/// lane group through all of them (a tile's list holds at most this many: `tiles::MAX_TILE_LIGHTS`).
const PLANNED: usize = 64;
/// Lane groups per block when the lights come in several chunks.
const BLOCK: usize = 8;

/// Lanes from `src` at `at`: a full group (`FULL`) or the zero-padded tail.
#[inline(always)]
fn get<L: Lane, const FULL: bool>(src: &[f32], at: usize) -> L {
    if FULL {
        L::load_full(src, at)
    } else {
        L::load_at(src, at)
    }
}

#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn get3<L: Lane, const FULL: bool>(src: [&[f32]; 3], at: usize) -> Vec3x<L> {
    Vec3x::new(
        get::<L, FULL>(src[0], at),
        get::<L, FULL>(src[1], at),
        get::<L, FULL>(src[2], at),
    )
}

/// Loads and starts lane group `at`.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn load<L: Lane, const FULL: bool>(pre: &Prepared, s: &Surfaces, at: usize) -> At<L> {
    begin(
        pre,
        get3::<L, FULL>(s.position, at),
        get3::<L, FULL>(s.normal, at),
    )
    .with_specular(
        get_some::<L, FULL>(s.specular_amount, at),
        get_some::<L, FULL>(s.specular_power, at),
    )
    .with_occlusion(s.occlusion.map(|o| get::<L, FULL>(o, at)))
}

/// [`get`] of a slice that may be absent: a `match`, not `Option::map` with a closure (a
/// closure is compiled without the dispatched kernel's instruction set: `lanes::run`).
#[inline(always)]
#[allow(clippy::manual_map)] // no closure in a kernel (above)
fn get_some<L: Lane, const FULL: bool>(src: Option<&[f32]>, at: usize) -> Option<L> {
    match src {
        Some(src) => Some(get::<L, FULL>(src, at)),
        None => None,
    }
}

#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn albedo<L: Lane, const FULL: bool>(s: &Surfaces, at: usize) -> Vec3x<L> {
    match s.albedo {
        Some(a) => get3::<L, FULL>(a, at),
        None => Vec3x::splat(glam::Vec3::ONE),
    }
}

#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn visibility<L: Lane, const FULL: bool>(s: &Surfaces, light: usize, at: usize) -> Option<L> {
    let v = s.visibility?;
    Some(get::<L, FULL>(v.get(light)?, at))
}

/// Prepares `lights` into `plans` (the rest `OFF`), returning how many.
fn prepare(pre: &Prepared, lights: &[Light], plans: &mut [LightPlan; CHUNK]) -> usize {
    let mut k = 0;
    for (p, l) in plans.iter_mut().zip(lights) {
        *p = LightPlan::new(l, pre);
        k += 1;
    }
    k
}

/// Every lane group through `plans` with the kernel `K`: the full groups, then the tail. A
/// [`Body`], so it is compiled for each instruction set, and each kernel (`L`, `S`, `K`) is a
/// function of its own (and, unoptimized, a stack frame of its own).
struct AllLights<'a, 'o, S, const K: u32> {
    pre: &'a Prepared,
    plans: &'a [LightPlan],
    s: &'a Surfaces<'a>,
    n: usize,
    sink: &'o mut S,
}

impl<S: Sink, const K: u32> Body for AllLights<'_, '_, S, K> {
    #[inline(always)]
    fn run<L: Lane>(self) {
        all_lights_body::<L, S, K>(self.pre, self.plans, self.s, self.n, self.sink);
    }
}

/// The loop of [`AllLights`].
#[inline(always)]
fn all_lights_body<L: Lane, S: Sink, const K: u32>(
    pre: &Prepared,
    plans: &[LightPlan],
    s: &Surfaces,
    n: usize,
    sink: &mut S,
) {
    // Every slice has length `n` (validated); saying so here, once, lets the compiler drop the
    // bounds checks of the full groups' loads.
    let lens_ok = s.position.iter().chain(&s.normal).all(|c| c.len() == n)
        && s.albedo.is_none_or(|a| a.iter().all(|c| c.len() == n))
        && s.specular_amount.is_none_or(|c| c.len() == n)
        && s.specular_power.is_none_or(|c| c.len() == n)
        && s.occlusion.is_none_or(|c| c.len() == n)
        && sink.len_is(n);
    // The callers validated the lengths (`Surfaces::validate`, the output checks): a mismatch
    // is a bug of the crate, loud in debug builds; in release the kernel then writes nothing
    // rather than index out of bounds (the test lets the compiler drop the bounds checks).
    debug_assert!(lens_ok, "all_lights_body: slice lengths not as validated");
    if !lens_ok {
        return;
    }
    let local = Surfaces {
        position: s.position.map(|c| c.get(..n).unwrap_or(&[])),
        normal: s.normal.map(|c| c.get(..n).unwrap_or(&[])),
        albedo: s.albedo.map(|a| a.map(|c| c.get(..n).unwrap_or(&[]))),
        specular_amount: s.specular_amount.map(|c| c.get(..n).unwrap_or(&[])),
        specular_power: s.specular_power.map(|c| c.get(..n).unwrap_or(&[])),
        occlusion: s.occlusion.map(|c| c.get(..n).unwrap_or(&[])),
        ..*s
    };
    let mut at = 0;
    while at + L::LANES <= n {
        group::<L, S, K, true>(pre, plans, &local, at, sink);
        at += L::LANES;
    }
    if at < n {
        tail_group::<L, S, K>(pre, plans, &local, at, sink);
    }
}

/// The most lanes of any lane type.
const MAX_LANES: usize = 16;

/// The partial lane group at `at` (the last `n - at < L::LANES` points): copied into zero-padded
/// buffers of a full group, through the full group's kernel (the same values as a partial
/// load's, so the same results; one compilation of the kernel instead of two), and the real
/// lanes written back.
#[cfg_attr(debug_assertions, inline(never))]
#[cfg_attr(not(debug_assertions), inline(always))]
fn tail_group<L: Lane, S: Sink, const K: u32>(
    pre: &Prepared,
    plans: &[LightPlan],
    s: &Surfaces,
    at: usize,
    sink: &mut S,
) {
    // The buffers hold a group of every lane type, and the visibility of a chunk of lights
    // (`AllLights` is made for at most `CHUNK` lights, or up to `PLANNED` without visibility:
    // `run_planned`).
    const { assert!(L::LANES <= MAX_LANES) };
    debug_assert!(
        plans.len() <= CHUNK || s.visibility.is_none(),
        "tail_group: more lights than a chunk, with visibility"
    );
    debug_assert!(
        s.visibility.is_none_or(|v| v.len() <= CHUNK),
        "tail_group: visibility of more lights than a chunk"
    );
    let lanes = L::LANES;
    let pad = |src: &[f32], buf: &mut [f32; MAX_LANES]| {
        for (d, v) in buf.iter_mut().zip(src.get(at..).unwrap_or(&[])) {
            *d = *v;
        }
    };
    let mut buf = [[0.0; MAX_LANES]; 12];
    let [p0, p1, p2, n0, n1, n2, a0, a1, a2, sa, sp, oc] = &mut buf;
    for (src, b) in s
        .position
        .iter()
        .chain(&s.normal)
        .zip([p0, p1, p2, n0, n1, n2])
    {
        pad(src, b);
    }
    if let Some(a) = s.albedo {
        for (src, b) in a.iter().zip([a0, a1, a2]) {
            pad(src, b);
        }
    }
    for (src, b) in [
        (s.specular_amount, sa),
        (s.specular_power, sp),
        (s.occlusion, oc),
    ] {
        if let Some(src) = src {
            pad(src, b);
        }
    }
    let mut vis_buf = [[0.0; MAX_LANES]; CHUNK];
    let mut vis_refs: [&[f32]; CHUNK] = [&[]; CHUNK];
    if let Some(v) = s.visibility {
        for (src, b) in v.iter().zip(vis_buf.iter_mut()) {
            pad(src, b);
        }
    }
    for (r, b) in vis_refs.iter_mut().zip(&vis_buf) {
        *r = first(b, lanes);
    }
    let [p0, p1, p2, n0, n1, n2, a0, a1, a2, sa, sp, oc] = &buf;
    let cut = |b| first(b, lanes);
    let padded = Surfaces {
        position: [cut(p0), cut(p1), cut(p2)],
        normal: [cut(n0), cut(n1), cut(n2)],
        albedo: s.albedo.map(|_| [cut(a0), cut(a1), cut(a2)]),
        visibility: s.visibility.map(|v| vis_refs.get(..v.len()).unwrap_or(&[])),
        specular_amount: s.specular_amount.map(|_| cut(sa)),
        specular_power: s.specular_power.map(|_| cut(sp)),
        occlusion: s.occlusion.map(|_| cut(oc)),
    };
    let (primary, secondary) = eval::<L, K, true>(pre, plans, &padded, 0);
    sink.put::<L, false>(at, primary, secondary);
}

/// `b[..lanes]`.
#[inline(always)]
fn first(b: &[f32; MAX_LANES], lanes: usize) -> &[f32] {
    b.get(..lanes).unwrap_or(&[])
}

/// Lane group `at` through `plans` with the kernel `K` (`FULL`: all its lanes exist).
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn group<L: Lane, S: Sink, const K: u32, const FULL: bool>(
    pre: &Prepared,
    plans: &[LightPlan],
    s: &Surfaces,
    at: usize,
    sink: &mut S,
) {
    let (primary, secondary) = eval::<L, K, FULL>(pre, plans, s, at);
    sink.put::<L, FULL>(at, primary, secondary);
}

/// The primary and secondary colors of lane group `at` through `plans` with the kernel `K`.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn eval<L: Lane, const K: u32, const FULL: bool>(
    pre: &Prepared,
    plans: &[LightPlan],
    s: &Surfaces,
    at: usize,
) -> (Vec3x<L>, Vec3x<L>) {
    let p = load::<L, FULL>(pre, s, at);
    let mut sums = Sums::zero();
    // A windowed light beyond every lane's reach is skipped (its terms are exactly zero there:
    // `beyond_reach`); not with visibility, whose NaNs would otherwise reach the sums.
    if K == 0 {
        for (i, light) in plans.iter().enumerate() {
            let vis = visibility::<L, FULL>(s, i, at);
            if vis.is_none() && beyond_reach(light, light.key, &p) {
                fired(Skip::Reach);
                continue;
            }
            light_kernel(pre, light, &p, vis, &mut sums);
        }
    } else {
        // The per-group skips, where the lanes may agree (`At::coherent`); the same bits
        // either way.
        if p.coherent() {
            uniform_lights::<L, K, FULL, true>(pre, plans, s, at, &p, &mut sums);
        } else {
            uniform_lights::<L, K, FULL, false>(pre, plans, s, at, &p, &mut sums);
        }
    }
    finish(pre, &p, albedo::<L, FULL>(s, at), &sums)
}

/// Lane group `p` (at `at`) through `plans`, every light of kind `K`, into `sums`, with the
/// per-group skips compiled in or out (`SKIP`, [`add_light_deferred`]).
#[inline(always)]
fn uniform_lights<L: Lane, const K: u32, const FULL: bool, const SKIP: bool>(
    pre: &Prepared,
    plans: &[LightPlan],
    s: &Surfaces,
    at: usize,
    p: &At<L>,
    sums: &mut Sums<L>,
) {
    // Software-pipelined: each light's geometry is issued before the previous light's
    // highlight (its `pow`), so the two long chains overlap. Highlights still go in order.
    let mut pending: Option<Highlight<L>> = None;
    if SKIP && L::LANES > 1 && plans.len() > CHUNK && plans.len() <= PLANNED {
        // The skip tests first, for every light without a branch, then only the lights that
        // may add something ([`idle`]: the same decisions as the tests in the loop below). For
        // a tile's many survivors only ([`run_planned`]): a few lights' branches go the same way
        // group after group, and there the tests in the loop cost less (`coherent/16k` in
        // `benches/shade.rs`, 4 lights, ran 1.1-1.6x the time with this). Not on one lane,
        // whose tests are its own anyway (the microcontroller's code stays as it was).
        let mut live = 0u64;
        for (i, light) in plans.iter().enumerate() {
            let vis = visibility::<L, FULL>(s, i, at);
            let idle = vis.is_none() && idle::<L, K>(light, p);
            if idle {
                fired(Skip::Light);
            }
            live |= u64::from(!idle).wrapping_shl(i as u32);
        }
        while live != 0 {
            let i = live.trailing_zeros() as usize;
            live &= live - 1;
            let Some(light) = plans.get(i) else {
                break;
            };
            let vis = visibility::<L, FULL>(s, i, at);
            pipelined::<L, K, SKIP>(pre, light, p, vis, sums, &mut pending);
        }
        pipelined_end::<L, K>(pre, p, sums, pending);
        return;
    }
    for (i, light) in plans.iter().enumerate() {
        let vis = visibility::<L, FULL>(s, i, at);
        if vis.is_none() && beyond_reach(light, K, p) {
            fired(Skip::Reach);
            continue;
        }
        pipelined::<L, K, SKIP>(pre, light, p, vis, sums, &mut pending);
    }
    pipelined_end::<L, K>(pre, p, sums, pending);
}

/// The kernel: each lane group through the lights in scene order (as `shade_point` sums them),
/// then the material, on `exec` (a [`crate::dispatch::Level`], or the lanes of
/// `shade_lanes::<L>`). Up to [`CHUNK`] lights are prepared once; more are prepared a chunk at a
/// time for blocks of [`BLOCK`] groups, whose state waits between chunks.
pub(crate) fn run<E: Exec, S: Sink>(
    exec: E,
    scene: &Scene,
    material: &Material,
    s: &Surfaces,
    n: usize,
    sink: &mut S,
) {
    run_planned(exec, scene, material, None, s, n, sink);
}

/// [`run`], with the lights already prepared where `planned` is given: `planned` then stands for
/// `scene.lights` (each plan `LightPlan::new(light, pre)` for a `pre` with this scene's and
/// material's viewer, specular model and specular colors, which is all a plan reads of it), and
/// nothing is prepared. The tiles keep their lights' plans from tile to tile this way.
pub(crate) fn run_planned<E: Exec, S: Sink>(
    exec: E,
    scene: &Scene,
    material: &Material,
    planned: Option<&[LightPlan]>,
    s: &Surfaces,
    n: usize,
    sink: &mut S,
) {
    let pre = Prepared::new(scene, material);
    let count = planned.map_or(scene.lights.len(), <[LightPlan]>::len);
    // (With `COMPACT`, every scene takes the blocked path below: one copy of the general
    // kernel.)
    // A tile's survivors (up to `PLANNED` plans of one kind, no visibility) take the fully
    // specialized loop too: each group through all of them, not a chunk at a time.
    let long = planned.is_some_and(|p| p.len() <= PLANNED && uniform_key(&pre, p, s).is_some());
    if !COMPACT && (count <= CHUNK || long) {
        let mut local;
        let plans = match planned {
            Some(p) => p,
            None => {
                local = [LightPlan::OFF; CHUNK];
                let count = prepare(&pre, scene.lights, &mut local);
                local.get(..count).unwrap_or(&[])
            }
        };
        use crate::model::bits::{flags::*, key::*};
        let uniform = uniform_key(&pre, plans, s);
        let pre = &pre;
        macro_rules! uniform {
            ($($k:expr),*) => {
                match uniform {
                    $( Some(x) if x == $k => return exec.run(AllLights::<S, { FIXED | $k }> { pre, plans, s, n, sink }), )*
                    _ => return exec.run(AllLights::<S, 0> { pre, plans, s, n, sink }),
                }
            };
        }
        specialized!(uniform);
    }
    exec.run(Blocked {
        scene,
        planned,
        pre: &pre,
        s,
        n,
        sink,
    });
}

/// The key of `plans` where a kernel can have every test resolved: one kind of light, no
/// visibility, one exponent for both faces.
fn uniform_key(pre: &Prepared, plans: &[LightPlan], s: &Surfaces) -> Option<u32> {
    plans
        .first()
        .map(|p| p.key)
        .filter(|&k0| plans.iter().all(|p| p.key == k0))
        .filter(|_| s.visibility.is_none() && !pre.back_exponent)
}

/// Any number of lights (the general kernel): blocks of [`BLOCK`]
/// lane groups, through the lights a chunk of [`CHUNK`] at a time.
struct Blocked<'a, 'o, S> {
    scene: &'a Scene<'a>,
    /// The lights' plans, where the caller has them ([`run_planned`]).
    planned: Option<&'a [LightPlan]>,
    pre: &'a Prepared,
    s: &'a Surfaces<'a>,
    n: usize,
    sink: &'o mut S,
}

impl<S: Sink> Body for Blocked<'_, '_, S> {
    #[inline(always)]
    fn run<L: Lane>(self) {
        blocked_body::<L, S>(
            self.scene,
            self.planned,
            self.pre,
            self.s,
            self.n,
            self.sink,
        );
    }
}

/// The loop of [`Blocked`].
#[inline(always)]
fn blocked_body<L: Lane, S: Sink>(
    scene: &Scene,
    planned: Option<&[LightPlan]>,
    pre: &Prepared,
    s: &Surfaces,
    n: usize,
    sink: &mut S,
) {
    let mut plans = [LightPlan::OFF; CHUNK];
    // One chunk of lights (every scene of a `COMPACT` build up to `CHUNK` lights) is prepared
    // once, not for each block (on a Cortex-M4F, 16 of 360 instructions per lane-light).
    let one = planned.is_none() && scene.lights.len() <= CHUNK;
    let count = planned.map_or(scene.lights.len(), <[LightPlan]>::len);
    let prepared = if one {
        prepare(pre, scene.lights, &mut plans)
    } else {
        0
    };
    let mut state = [(load::<L, false>(pre, s, n), Sums::<L>::zero()); BLOCK];
    let mut at = 0;
    while at < n {
        let groups = (n - at).div_ceil(L::LANES).min(BLOCK);
        let block = state.get_mut(..groups).unwrap_or(&mut []);
        for (g, st) in block.iter_mut().enumerate() {
            *st = (load::<L, false>(pre, s, at + g * L::LANES), Sums::zero());
        }
        for c in 0..count.div_ceil(CHUNK) {
            let (from, to) = (c * CHUNK, (c * CHUNK + CHUNK).min(count));
            let chunk = match planned {
                Some(p) => p.get(from..to).unwrap_or(&[]),
                None => {
                    let k = if one {
                        prepared
                    } else {
                        let lights = scene.lights.get(from..to).unwrap_or(&[]);
                        prepare(pre, lights, &mut plans)
                    };
                    plans.get(..k).unwrap_or(&[])
                }
            };
            // A chunk of one kind of light (a tile's survivors, usually) goes through the
            // uniform kernel, as `run` sends a scene of one kind: every test resolved, the
            // highlights pipelined, the skips where a group's normals agree. The same bits as
            // the general loop (each light's terms, in order).
            if !COMPACT {
                use crate::model::bits::{flags::*, key::*};
                let uniform = uniform_key(pre, chunk, s);
                macro_rules! uniform {
                    ($($key:expr),*) => {
                        match uniform {
                            $( Some(x) if x == $key => {
                                chunk_uniform::<L, { FIXED | $key }>(pre, chunk, s, at, block);
                                continue;
                            } )*
                            _ => {}
                        }
                    };
                }
                specialized!(uniform);
            }
            for (g, (p, sums)) in block.iter_mut().enumerate() {
                let o = at + g * L::LANES;
                for (i, light) in chunk.iter().enumerate() {
                    let vis = visibility::<L, false>(s, c * CHUNK + i, o);
                    if vis.is_none() && beyond_reach(light, light.key, p) {
                        fired(Skip::Reach);
                        continue;
                    }
                    light_kernel(pre, light, p, vis, sums);
                }
            }
        }
        for (g, (p, sums)) in block.iter().enumerate() {
            let o = at + g * L::LANES;
            let (primary, secondary) = finish(pre, p, albedo::<L, false>(s, o), sums);
            sink.put::<L, false>(o, primary, secondary);
        }
        at += groups * L::LANES;
    }
}

/// The lane groups of `block` (the first at `at`) through `chunk`, lights of one kind `K`
/// and no visibility ([`uniform_key`]), with the skips where a group's normals agree.
#[inline(always)]
fn chunk_uniform<L: Lane, const K: u32>(
    pre: &Prepared,
    chunk: &[LightPlan],
    s: &Surfaces,
    at: usize,
    block: &mut [(At<L>, Sums<L>)],
) {
    for (g, (p, sums)) in block.iter_mut().enumerate() {
        let o = at + g * L::LANES;
        if p.coherent() {
            uniform_lights::<L, K, false, true>(pre, chunk, s, o, p, sums);
        } else {
            uniform_lights::<L, K, false, false>(pre, chunk, s, o, p, sums);
        }
    }
}

#[cfg(all(test, debug_assertions))]
mod tests {
    use super::super::sink::Sum;
    use super::super::surfaces::Surfaces;
    use super::all_lights_body;
    use crate::model::prepare::{LightPlan, Prepared};
    use crate::types::{Light, Material, Scene, Viewer};

    /// The invariant `all_lights_body` assumes (every slice as long as validated) is asserted
    /// in debug builds, not passed over in silence.
    #[test]
    #[should_panic(expected = "slice lengths not as validated")]
    fn a_length_the_checks_would_reject_is_asserted() {
        let lights = [Light::directional(glam::Vec3::Z, glam::Vec3::ONE)];
        let scene = Scene::new(&lights, Viewer::Infinite(glam::Vec3::Z));
        let m = Material::GL_DEFAULT;
        let pre = Prepared::new(&scene, &m);
        let plans = [LightPlan::new(&lights[0], &pre)];
        let (a, b) = ([0.0f32; 3], [0.0f32; 2]);
        let s = Surfaces::new([&a, &a, &a], [&a, &a, &b]);
        let (mut x, mut y, mut z) = ([0.0f32; 3], [0.0f32; 3], [0.0f32; 3]);
        let mut sink = Sum::new(&scene, [&mut x, &mut y, &mut z]);
        all_lights_body::<f32, Sum, 0>(&pre, &plans, &s, 3, &mut sink);
    }

    /// `n` points on a sphere of radius 2 about the origin, their normals outward, facing `+z`
    /// (`flip`: inward), as columns.
    fn sphere(n: usize, flip: bool) -> ([std::vec::Vec<f32>; 3], [std::vec::Vec<f32>; 3]) {
        let (mut p, mut q) = ([(); 3].map(|_| std::vec![]), [(); 3].map(|_| std::vec![]));
        for i in 0..n {
            let (a, b) = (i as f32 * 0.61, 0.2 + (i % 7) as f32 * 0.17);
            let u = glam::Vec3::new(
                libm::cosf(a) * libm::sinf(b),
                libm::sinf(a) * libm::sinf(b),
                libm::cosf(b),
            );
            let nrm = if flip { -u } else { u };
            for c in 0..3 {
                p[c].push(u[c] * 2.0);
                q[c].push(nrm[c]);
            }
        }
        (p, q)
    }

    /// [`crate::batch::shade`] of `n` points of `sphere`, as columns.
    fn shaded(
        scene: &Scene,
        m: &Material,
        p: &[std::vec::Vec<f32>; 3],
        q: &[std::vec::Vec<f32>; 3],
        visibility: Option<&[&[f32]]>,
    ) -> [std::vec::Vec<f32>; 3] {
        let n = p[0].len();
        let s = Surfaces {
            visibility,
            ..Surfaces::new([&p[0], &p[1], &p[2]], [&q[0], &q[1], &q[2]])
        };
        let mut out = [(); 3].map(|_| std::vec![0.0f32; n]);
        let [x, y, z] = &mut out;
        crate::batch::shade(scene, m, &s, [x, y, z]).unwrap();
        out
    }

    /// The lights of the kernel tests below: a point light with an ambient term, a directional
    /// one.
    fn two_lights() -> [Light; 2] {
        [
            Light::point(
                glam::Vec3::new(1.0, 2.0, 6.0),
                glam::Vec3::new(0.9, 0.7, 0.5),
                crate::Attenuation::new(1.0, 0.1, 0.01).unwrap(),
            )
            .with_ambient(glam::Vec3::splat(0.1)),
            Light::directional(
                glam::Vec3::new(-1.0, 1.0, 2.0),
                glam::Vec3::new(0.3, 0.5, 1.0),
            ),
        ]
    }

    /// Visibility reaches the specialized kernels (`flags::VIS`): a light at visibility 0.5
    /// gives, bit for bit, what the same light with half its diffuse and specular colors
    /// gives (a power of two scales exactly), and a light at visibility 0 what it gives with
    /// neither (its ambient term stays).
    #[test]
    fn visibility_reaches_the_kernels() {
        let lights = two_lights();
        let scene = Scene::new(&lights, Viewer::Local(glam::Vec3::new(0.0, 0.0, 9.0)));
        let m = Material::from_coefficients(glam::Vec3::new(0.8, 0.6, 0.4), 0.2, 0.7, 0.6, 16.0);
        let n = 37;
        let (p, q) = sphere(n, false);
        let (half, none) = (std::vec![0.5f32; n], std::vec![0.0f32; n]);
        let vis: [&[f32]; 2] = [&half, &none];
        let got = shaded(&scene, &m, &p, &q, Some(&vis));
        let [a, b] = lights;
        let dimmed = [
            Light {
                diffuse: a.diffuse * 0.5,
                specular: a.specular * 0.5,
                ..a
            },
            Light {
                diffuse: glam::Vec3::ZERO,
                specular: glam::Vec3::ZERO,
                ..b
            },
        ];
        let want = shaded(
            &Scene {
                lights: &dimmed,
                ..scene
            },
            &m,
            &p,
            &q,
            None,
        );
        assert_eq!(got, want);
        let lit = shaded(&scene, &m, &p, &q, None);
        assert_ne!(got, lit, "the visibility changed nothing");
    }

    /// A back face's own material reaches the specialized kernels, its exponent too
    /// (`flags::BACK`): under two-sided lighting, a face turned from the viewer is shaded as the
    /// front face of the back material with the normal flipped (within the lanes' `2⁻¹⁶`
    /// bound: the back exponent takes the per-lane `pow`).
    #[test]
    fn a_back_material_reaches_the_kernels() {
        let lights = two_lights();
        let front =
            Material::from_coefficients(glam::Vec3::new(0.8, 0.6, 0.4), 0.2, 0.7, 0.6, 64.0);
        let back = Material::from_coefficients(glam::Vec3::new(0.3, 0.5, 0.9), 0.1, 0.6, 0.8, 4.0);
        // Inward normals on the half of the sphere facing the viewer: every one turned from it.
        let viewer = Viewer::Local(glam::Vec3::new(0.0, 0.0, 9.0));
        let two = Scene {
            two_sided: true,
            back: Some(back),
            ..Scene::new(&lights, viewer)
        };
        let n = 37;
        let (p, outward) = sphere(n, false);
        let (_, inward) = sphere(n, true);
        let got = shaded(&two, &front, &p, &inward, None);
        let want = shaded(&Scene::new(&lights, viewer), &back, &p, &outward, None);
        let mut lit = 0;
        for c in 0..3 {
            for i in 0..n {
                let (g, w) = (got[c][i], want[c][i]);
                assert!(
                    (g - w).abs() <= 1e-4 * w.abs().max(1e-3),
                    "point {i} channel {c}: {g} vs {w}"
                );
                lit += usize::from(w > 0.05);
            }
        }
        assert!(
            lit > n,
            "too few lit points ({lit}) to tell the exponents apart"
        );
    }
}
