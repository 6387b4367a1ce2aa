//! The measurement: every term (`pow`, the vector terms, the whole shade) on every lane type
//! against the `f64` reference, into the report's rows and the documented bounds' ratios.

use glam::{DVec3, Vec3};
use phong::batch::{self, Surfaces};
use phong::wide::{f32x4, f32x8, f32x16};
use phong::{Exponent, Lane, Material, Scene, Vec3x};
use phong_reference::fixtures::{Rng, lane_name, soa};

use crate::inputs::{Draw, VectorInputs, random_scene};
use crate::stats::{REL_FLOOR, Rows, Stat, U};

/// Random scenes, and points per scene.
pub(crate) const SCENES: usize = 3000;
const POINTS: usize = 256;
/// The cosine slacks tried against the documented `shade_point` bound, as powers of two: the
/// documented `2⁻¹⁹` first, then tighter ones, to see how much of it is needed.
pub(crate) const SLACKS: [i32; 5] = [-19, -20, -21, -22, -23];

// ---------------------------------------------------------------------------------------------
// Terms.

/// `Lane::pow` and `Lane::pow_sq`, integer and fractional exponents, over `xs` in `[0, 1]`.
/// Also returns the worst `rel / ((2n - 1)·2⁻²⁴)` of the integer path (`n >= 1`) and the worst
/// absolute error of the fractional path, for the bounds.
pub(crate) fn pow_terms<L: Lane>(xs: &[f32], fractions: &[f32], rows: &mut Rows, b: &mut Bounds) {
    let name = lane_name::<L>();
    let (mut pi, mut pf, mut si, mut sf) = Default::default();
    let mut worst_int = 0.0f64;
    let mut worst_poly = 0.0f64;
    let ints = (0..=128).map(|n| n as f32);
    for n in ints.chain(fractions.iter().copied()) {
        let e = Exponent::new(n);
        let integer = e.integer().is_some();
        let (p, s): (&mut Stat, &mut Stat) = if integer {
            (&mut pi, &mut si)
        } else {
            (&mut pf, &mut sf)
        };
        let mut int_rel = 0.0f64;
        for chunk in xs.chunks_exact(L::LANES) {
            let x = L::load(chunk);
            let y = x * x;
            let (gp, gs) = (Lane::pow(x, &e), Lane::pow_sq(y, &e));
            for (i, &xi) in chunk.iter().enumerate() {
                let r = f64::from(xi).powf(f64::from(n));
                p.add(gp.lane(i), r, r.abs(), None);
                let yi = y.lane(i);
                let rs = f64::from(yi).powf(f64::from(n) / 2.0);
                s.add(gs.lane(i), rs, rs.abs(), None);
                let err = (f64::from(gp.lane(i)) - r).abs();
                if integer && r >= REL_FLOOR {
                    int_rel = int_rel.max(err / r);
                }
                if !integer {
                    worst_poly = worst_poly.max(err);
                }
            }
        }
        if integer && n >= 1.0 {
            worst_int = worst_int.max(int_rel / ((2.0 * f64::from(n) - 1.0) * U));
        }
    }
    rows.push(("`pow`, integer n".into(), name, pi));
    rows.push(("`pow`, fractional n".into(), name, pf));
    rows.push(("`pow_sq`, integer n".into(), name, si));
    rows.push(("`pow_sq`, fractional n".into(), name, sf));
    b.pow_int.push((name, worst_int));
    b.pow_poly.push((name, worst_poly));
}

/// Lanes `at..at + L::LANES` of `v`.
fn gather<L: Lane>(v: &[Vec3], at: usize) -> Vec3x<L> {
    let mut a = [[0.0f32; 16]; 3];
    for (i, p) in v.iter().skip(at).take(L::LANES).enumerate() {
        a[0][i] = p.x;
        a[1][i] = p.y;
        a[2][i] = p.z;
    }
    Vec3x::load([&a[0], &a[1], &a[2]])
}

/// `f` applied lane group by lane group to `a` (and `b`), collected back into `Vec3`s.
fn map_lanes<L: Lane>(
    a: &[Vec3],
    b: &[Vec3],
    f: impl Fn(Vec3x<L>, Vec3x<L>) -> Vec3x<L>,
) -> Vec<Vec3> {
    let mut out = Vec::with_capacity(a.len());
    for at in (0..a.len()).step_by(L::LANES) {
        let r = f(gather(a, at), gather(b, at));
        out.extend((0..L::LANES).map(|i| r.lane(i)).take(a.len() - at));
    }
    out
}

fn dvec(v: Vec3) -> DVec3 {
    v.as_dvec3()
}

pub(crate) fn vector_terms<L: Lane>(inp: &VectorInputs, rows: &mut Rows) {
    let name = lane_name::<L>();
    for (label, vs) in [("2^±20", &inp.moderate), ("2^±120", &inp.extreme)] {
        let mut st = Stat::default();
        let got = map_lanes::<L>(vs, vs, |a, _| a.normalize_robust());
        for (g, v) in got.iter().zip(vs) {
            st.add3(*g, dvec(*v).normalize(), 1.0);
        }
        rows.push((format!("`normalize_robust`, \\|v\\| in {label}"), name, st));
    }

    let mut st = Stat::default();
    let got = if L::LANES == 1 {
        inp.l
            .iter()
            .zip(&inp.v)
            .map(|(l, v)| phong::half_vector(*l, *v))
            .collect()
    } else {
        map_lanes::<L>(&inp.l, &inp.v, Vec3x::half_vector)
    };
    for ((g, l), v) in got.iter().zip(&inp.l).zip(&inp.v) {
        st.add3(*g, (dvec(*l) + dvec(*v)).normalize_or_zero(), 1.0);
    }
    rows.push(("`half_vector`".into(), name, st));

    let mut st = Stat::default();
    let per = inp.normals.len() / inp.matrices.len();
    for (k, (m, exact)) in inp.matrices.iter().zip(&inp.exact).enumerate() {
        let ns = &inp.normals[k * per..(k + 1) * per];
        let got = if L::LANES == 1 {
            ns.iter().map(|n| m.transform(*n)).collect()
        } else {
            map_lanes::<L>(ns, ns, |n, _| m.transform_lanes(n))
        };
        for (g, n) in got.iter().zip(ns) {
            st.add3(*g, (*exact * dvec(*n)).normalize(), 1.0);
        }
    }
    rows.push(("`NormalMatrix::transform`".into(), name, st));
}

// ---------------------------------------------------------------------------------------------
// The whole shade.

/// The documented bounds and the worst measured ratio to each.
#[derive(Default)]
pub(crate) struct Bounds {
    /// Integer `pow`: worst `rel / ((2n - 1)·2⁻²⁴)`.
    pub(crate) pow_int: Vec<(&'static str, f64)>,
    /// Fractional `pow`, `x <= 1`: worst absolute error.
    pub(crate) pow_poly: Vec<(&'static str, f64)>,
    /// `shade_point` outside the model with cosines moved by `2^SLACKS[i]`, in `2⁻²⁴·S`.
    pub(crate) scalar_interval: [f64; SLACKS.len()],
    /// SIMD lanes vs `shade_point`, in `2⁻¹⁶·S`.
    pub(crate) lanes_vs_scalar: Vec<(&'static str, f64)>,
    /// `shade_lanes::<f32>` values that differ from `shade_point` in any bit.
    pub(crate) f32_lanes_mismatches: u64,
    /// Points, and how many were well-conditioned.
    pub(crate) points: u64,
    pub(crate) well: u64,
}

/// One scene's points through every path, against the model.
struct ShadeStats {
    all: [Stat; 4],
    well: [Stat; 4],
}

fn shade_lanes_into<L: Lane>(scene: &Scene, m: &Material, s: &Surfaces, out: &mut [Vec<f32>; 3]) {
    batch::shade_lanes::<L>(scene, m, s, soa::slices_mut(out)).expect("valid scene");
}

/// Every path over random scenes: `shade_point` (the `f32` row) and `shade_lanes` for the SIMD
/// types, against the point model. The well-conditioned subset: every light has
/// `|N·L| > 1e-3` and (Blinn-Phong models) `|L + V| > 1e-2`; shininess `>= 1`; a hard spot
/// edge is more than `1e-3` away in cosine, a spot exponent is 0, `>= 1` or its cosine
/// `> 1e-3`; under two-sided lighting `|N·V| > 1e-3`.
pub(crate) fn shade_terms(r: &mut Rng, rows: &mut Rows, b: &mut Bounds) {
    let mut st = ShadeStats {
        all: [Stat::default(); 4],
        well: [Stat::default(); 4],
    };
    let names = ["f32", "f32x4", "f32x8", "f32x16"];
    let mut lanes_ratio = [0.0f64; 4];
    for _ in 0..SCENES {
        let setup = random_scene(r);
        let scene = setup.scene();
        let m = setup.material;
        let pts: Vec<(Vec3, Vec3, Vec3)> = (0..POINTS)
            .map(|_| (r.in_box(1.0), r.unit_vector(), r.color()))
            .collect();
        let channels = |f: fn(&(Vec3, Vec3, Vec3)) -> Vec3| {
            soa::from_points(&pts.iter().map(f).collect::<Vec<Vec3>>())
        };
        let (pos, nrm, alb) = (channels(|t| t.0), channels(|t| t.1), channels(|t| t.2));
        let surfaces = Surfaces {
            albedo: Some(soa::slices(&alb)),
            ..Surfaces::new(soa::slices(&pos), soa::slices(&nrm))
        };
        let mut outs: [[Vec<f32>; 3]; 4] = core::array::from_fn(|_| soa::zeros(POINTS));
        shade_lanes_into::<f32>(&scene, &m, &surfaces, &mut outs[0]);
        shade_lanes_into::<f32x4>(&scene, &m, &surfaces, &mut outs[1]);
        shade_lanes_into::<f32x8>(&scene, &m, &surfaces, &mut outs[2]);
        shade_lanes_into::<f32x16>(&scene, &m, &surfaces, &mut outs[3]);
        for (i, &(p, n, a)) in pts.iter().enumerate() {
            let scalar = phong::shade_point(&scene, &m, p, n, a);
            // The crate's one f64 model (`phong-reference`): at the point, and with the
            // cosines moved by each slack (in units of U).
            let point = phong_reference::reference(&scene, &m, p, n, a, None, 0.0);
            let moved = SLACKS
                .map(|k| phong_reference::reference(&scene, &m, p, n, a, None, 2f64.powi(k) / U));
            b.points += 1;
            b.well += u64::from(point.well_conditioned);
            for c in 0..3 {
                let (r, s) = (point.total()[c].lo, point.magnitude[c]);
                let mut got = [scalar[c]; 4];
                for k in 1..4 {
                    got[k] = outs[k][c][i];
                }
                if outs[0][c][i].to_bits() != scalar[c].to_bits() {
                    b.f32_lanes_mismatches += 1;
                }
                for k in 0..4 {
                    let shade = Some((s, point.exponent));
                    st.all[k].add(got[k], r, r.abs(), shade);
                    if point.well_conditioned {
                        st.well[k].add(got[k], r, r.abs(), shade);
                    }
                    let d = (f64::from(got[k]) - f64::from(scalar[c])).abs();
                    if d > 0.0 {
                        lanes_ratio[k] = lanes_ratio[k].max(d / (s / 65536.0));
                    }
                }
                for (worst, m) in b.scalar_interval.iter_mut().zip(&moved) {
                    let outside = m.total()[c].outside(f64::from(scalar[c]));
                    if outside > 0.0 {
                        *worst = worst.max(outside / (U * s));
                    }
                }
            }
        }
    }
    for k in 0..4 {
        let label = if k == 0 {
            "`shade_point`"
        } else {
            "`batch::shade_lanes`"
        };
        rows.push((format!("{label}, all points"), names[k], st.all[k]));
        rows.push((format!("{label}, well-conditioned"), names[k], st.well[k]));
        if k > 0 {
            b.lanes_vs_scalar.push((names[k], lanes_ratio[k]));
        }
    }
}
