//! Measures the crate's floating-point error against a plain `f64` reference, per lane type and
//! per term, and checks the documented bounds.
//!
//! `cargo run --release --example accuracy` prints a markdown report; with `--write` it also
//! replaces the block between `<!-- accuracy:begin -->` and `<!-- accuracy:end -->` in
//! `ACCURACY.md` at the repository root (creating the file if it does not exist).
//!
//! Every input is generated deterministically (xorshift64*, fixed seeds), so two runs on the same
//! build print the same numbers. The reference is computed in `f64` from the same `f32` inputs
//! the crate sees, so the figures are the crate's own error, not the error of rounding the inputs.
//!
//! Error measures, for a computed `g` and a reference `r` (per value, or per component):
//! - `rel`: `|g - r| / |r|`, over values with `|r| >= 2⁻⁶³` (the SIMD `pow` flushes results whose
//!   true value is below that to zero, by contract: no subnormal slow path);
//! - `ulps`: `|g - r| / ulp(r)`, `ulp(r)` the spacing of `f32` at `|r|`, over the same values;
//! - `abs/M`: `|g - r| / max(1, M)`, `M` the magnitude of the quantity: `|r|` for scalars and for
//!   the shade (per channel), `1` for unit vectors;
//! - `u·S` (shade only): `|g - r| / (2⁻²⁴ · S)`, `S` the sum of the magnitudes of the terms added
//!   for that channel: the unit the crate's shading bounds are stated in.

use std::fmt::Write as _;

use glam::{DMat3, DQuat, DVec3, Vec3};
use phong::batch::{self, Surfaces};
use phong::strategies::SceneSpec;
use phong::wide::{f32x4, f32x8, f32x16};
use phong::{
    Attenuation, Exponent, Lane, Light, Material, NormalMatrix, Scene, Source, Specular, Spot,
    SpotEdge, Vec3x, Viewer,
};
use phong_reference::fixtures::{Rng, lane_name, soa};

/// `f32`'s unit roundoff `2⁻²⁴`.
const U: f64 = 1.0 / 16_777_216.0;
/// `2⁻⁶³`: relative errors are measured above this; below it the SIMD `pow` may flush to 0.
const REL_FLOOR: f64 = 1.084_202_172_485_504_4e-19;
/// Samples per `pow` exponent (a multiple of 16, the widest lane count).
const POW_X: usize = 4096;
/// Fractional exponents tried.
const POW_FRACTIONS: usize = 256;
/// Vectors per vector term.
const VECTORS: usize = 1 << 18;
/// Random scenes, and points per scene.
const SCENES: usize = 3000;
const POINTS: usize = 256;
/// The cosine slacks tried against the documented `shade_point` bound, as powers of two: the
/// documented `2⁻¹⁹` first, then tighter ones, to see how much of it is needed.
const SLACKS: [i32; 5] = [-19, -20, -21, -22, -23];

// ---------------------------------------------------------------------------------------------
// Deterministic inputs.

/// What the report draws beyond `fixtures::Rng`'s uniform numbers (xorshift64*, fixed seeds).
trait Draw {
    /// Uniform on the sphere, normalized in `f32`.
    fn unit_vector(&mut self) -> Vec3;
    /// Uniform in the cube `[-half, half]³`.
    fn in_box(&mut self, half: f32) -> Vec3;
    /// Uniform in `[0, 1]³`.
    fn color(&mut self) -> Vec3;
    /// `x` in `[0, 1]`: a third uniform, a third log-uniform down to `2⁻³⁰`, a third near 1.
    fn cosine(&mut self) -> f32;
    /// Exponents in `[0, 128]` as the crate's strategies draw them: integers and fractions, and
    /// the ends.
    fn exponent(&mut self) -> f32;
}

impl Draw for Rng {
    fn unit_vector(&mut self) -> Vec3 {
        let z = self.uniform(-1.0, 1.0);
        let phi = self.uniform(0.0, std::f32::consts::TAU);
        let r = (1.0 - z * z).max(0.0).sqrt();
        Vec3::new(r * phi.cos(), r * phi.sin(), z).normalize()
    }
    fn in_box(&mut self, half: f32) -> Vec3 {
        Vec3::new(
            self.uniform(-half, half),
            self.uniform(-half, half),
            self.uniform(-half, half),
        )
    }
    fn color(&mut self) -> Vec3 {
        Vec3::new(
            self.uniform(0.0, 1.0),
            self.uniform(0.0, 1.0),
            self.uniform(0.0, 1.0),
        )
    }
    fn cosine(&mut self) -> f32 {
        match self.below(3) {
            0 => self.uniform(0.0, 1.0),
            1 => (-30.0 * self.unit()).exp2() as f32,
            _ => 1.0 - (-24.0 * self.unit()).exp2() as f32,
        }
    }
    fn exponent(&mut self) -> f32 {
        match self.below(6) {
            0 | 1 => self.below(129) as f32,
            2 | 3 => self.uniform(0.0, 128.0),
            4 => 0.0,
            _ => 128.0,
        }
    }
}

fn material(r: &mut Rng) -> Material {
    if r.coin() {
        let c = r.color();
        let (ka, kd, ks) = (
            r.uniform(0.0, 1.0),
            r.uniform(0.0, 1.0),
            r.uniform(0.0, 1.0),
        );
        Material::from_coefficients(c, ka, kd, ks, r.exponent())
    } else {
        Material {
            emissive: r.color() * 0.2,
            ambient: r.color(),
            diffuse: r.color(),
            specular: r.color(),
            shininess: r.exponent(),
        }
    }
}

fn attenuation(r: &mut Rng) -> Attenuation {
    let c = |r: &mut Rng| {
        (
            r.uniform(0.05, 2.0),
            r.uniform(0.0, 1.0),
            r.uniform(0.0, 1.0),
        )
    };
    let a = match r.below(5) {
        0 => Ok(Attenuation::NONE),
        1 => {
            let (a, b, q) = c(r);
            Attenuation::new(a, b, q)
        }
        2 => {
            let (a, b, q) = c(r);
            Attenuation::unclamped(a, b, q)
        }
        3 => Attenuation::for_range(r.uniform(1.0, 4000.0)),
        _ => Attenuation::windowed(r.uniform(0.5, 20.0)),
    };
    a.unwrap_or(Attenuation::NONE)
}

/// Lights of every kind: point lights in `[-4, 4]³`, directional ones; per-light ambient or
/// not; a spot cone (cutoff 0-90°) or not, hard or smooth.
fn light(r: &mut Rng) -> Light {
    let source = if r.coin() {
        Source::Point(r.in_box(4.0))
    } else {
        Source::Directional(r.unit_vector() * 3.0)
    };
    let ambient = if r.coin() { Vec3::ZERO } else { r.color() };
    let mut l = Light {
        source,
        ambient,
        diffuse: r.color(),
        specular: r.color(),
        attenuation: attenuation(r),
        spot: None,
        spot_edge: SpotEdge::Hard,
    };
    if r.coin() {
        let (axis, cut, e) = (r.unit_vector(), r.uniform(0.0, 90.0), r.exponent());
        if let Ok(s) = Spot::from_degrees(axis, cut, e) {
            l.spot = Some(s);
            let t = r.uniform(0.0, 1.0);
            let inner = (s.cos_cutoff + t.max(0.01) * (1.0 - s.cos_cutoff)).min(1.0);
            if r.coin() && inner > s.cos_cutoff {
                l.spot_edge = SpotEdge::Smooth { cos_inner: inner };
            }
        }
    }
    l
}

/// A random scene: 1 to 8 lights of every kind, any viewer, specular model and sides.
fn random_scene(r: &mut Rng) -> SceneSpec {
    let n = 1 + r.below(8) as usize;
    SceneSpec {
        lights: (0..n).map(|_| light(r)).collect(),
        ambient: r.color() * 0.3,
        viewer: if r.coin() {
            Viewer::Local(r.in_box(6.0))
        } else {
            Viewer::Infinite(r.unit_vector())
        },
        specular: [
            Specular::BlinnPhong,
            Specular::Phong,
            Specular::NormalizedBlinnPhong,
        ][r.below(3) as usize],
        two_sided: r.coin(),
        back: r.coin().then(|| material(r)),
        material: material(r),
    }
}

// ---------------------------------------------------------------------------------------------
// Error statistics.

/// The spacing of `f32` at `|r|` (`r` normal).
fn ulp(r: f64) -> f64 {
    let e = ((r.abs().to_bits() >> 52) & 0x7ff) as i32 - 1023;
    2f64.powi(e.max(-126) - 23)
}

/// The worst errors seen for one term and lane type.
#[derive(Clone, Copy, Default)]
struct Stat {
    n: u64,
    rel: f64,
    ulps: f64,
    abs: f64,
    us: Option<f64>,
    usn: Option<f64>,
}

impl Stat {
    /// One value `g` against the reference `r`, of magnitude `m` (for `abs/M`) and, for the
    /// shade, `(S, n)`: the sum of term magnitudes and the largest exponent in play.
    fn add(&mut self, g: f32, r: f64, m: f64, shade: Option<(f64, f64)>) {
        let err = (f64::from(g) - r).abs();
        let err = if err.is_nan() { f64::INFINITY } else { err };
        self.n += 1;
        if r.abs() >= REL_FLOOR {
            self.rel = self.rel.max(err / r.abs());
            self.ulps = self.ulps.max(err / ulp(r));
        }
        self.abs = self.abs.max(err / m.max(1.0));
        if let Some((s, n)) = shade {
            let e = if err == 0.0 { 0.0 } else { err / (U * s) };
            self.us = Some(self.us.unwrap_or(0.0).max(e));
            self.usn = Some(self.usn.unwrap_or(0.0).max(e / (1.0 + n)));
        }
    }
    fn add3(&mut self, g: Vec3, r: DVec3, m: f64) {
        for c in 0..3 {
            self.add(g[c], r[c], m, None);
        }
    }
}

/// Rows of the report: `(term, lanes, stat)`.
type Rows = Vec<(String, &'static str, Stat)>;

// ---------------------------------------------------------------------------------------------
// Terms.

/// `Lane::pow` and `Lane::pow_sq`, integer and fractional exponents, over `xs` in `[0, 1]`.
/// Also returns the worst `rel / ((2n - 1)·2⁻²⁴)` of the integer path (`n >= 1`) and the worst
/// absolute error of the fractional path, for the bounds.
fn pow_terms<L: Lane>(xs: &[f32], fractions: &[f32], rows: &mut Rows, b: &mut Bounds) {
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

/// The vector terms: both normalizations, the half-vector and the normal matrix.
struct VectorInputs {
    /// Directions times `2^k`, `k` in `[-20, 20]` and, for `normalize_robust`, `[-120, 120]`.
    moderate: Vec<Vec3>,
    extreme: Vec<Vec3>,
    /// Unit `L` and `V`.
    l: Vec<Vec3>,
    v: Vec<Vec3>,
    /// Matrices (condition number at most 100) and unit normals.
    matrices: Vec<NormalMatrix>,
    exact: Vec<DMat3>,
    normals: Vec<Vec3>,
}

fn vector_inputs(r: &mut Rng) -> VectorInputs {
    let scaled = |r: &mut Rng, k: f64| r.unit_vector() * ((2.0 * r.unit() - 1.0) * k).exp2() as f32;
    let moderate = (0..VECTORS).map(|_| scaled(r, 20.0)).collect();
    let extreme = (0..VECTORS).map(|_| scaled(r, 120.0)).collect();
    let l: Vec<Vec3> = (0..VECTORS).map(|_| r.unit_vector()).collect();
    // Half of the viewers near the light's opposite, where L + V nearly cancels: -L tilted by
    // an angle down to 2⁻²⁰ rad.
    let v = l
        .iter()
        .enumerate()
        .map(|(i, l): (usize, &Vec3)| {
            if i % 2 == 0 {
                r.unit_vector()
            } else {
                let t = (-20.0 * r.unit()).exp2() as f32;
                (-*l + r.unit_vector() * t).normalize()
            }
        })
        .collect();
    let quat = |r: &mut Rng| {
        let q = DQuat::from_xyzw(
            r.unit() - 0.5,
            r.unit() - 0.5,
            r.unit() - 0.5,
            r.unit() - 0.5,
        );
        DMat3::from_quat(q.normalize())
    };
    let mut matrices = Vec::new();
    let mut exact = Vec::new();
    while matrices.len() < 64 {
        let s = DVec3::new(
            (r.unit() * 6.64 - 3.32).exp2(),
            (r.unit() * 6.64 - 3.32).exp2(),
            (r.unit() * 6.64 - 3.32).exp2() * if r.coin() { -1.0 } else { 1.0 },
        );
        let m = (quat(r) * DMat3::from_diagonal(s) * quat(r)).as_mat3();
        if let Ok(nm) = NormalMatrix::from_mat3(m) {
            matrices.push(nm);
            exact.push(m.as_dmat3().inverse().transpose());
        }
    }
    let normals = (0..VECTORS).map(|_| r.unit_vector()).collect();
    VectorInputs {
        moderate,
        extreme,
        l,
        v,
        matrices,
        exact,
        normals,
    }
}

fn vector_terms<L: Lane>(inp: &VectorInputs, rows: &mut Rows) {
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
struct Bounds {
    /// Integer `pow`: worst `rel / ((2n - 1)·2⁻²⁴)`.
    pow_int: Vec<(&'static str, f64)>,
    /// Fractional `pow`, `x <= 1`: worst absolute error.
    pow_poly: Vec<(&'static str, f64)>,
    /// `shade_point` outside the model with cosines moved by `2^SLACKS[i]`, in `2⁻²⁴·S`.
    scalar_interval: [f64; SLACKS.len()],
    /// SIMD lanes vs `shade_point`, in `2⁻¹⁶·S`.
    lanes_vs_scalar: Vec<(&'static str, f64)>,
    /// `shade_lanes::<f32>` values that differ from `shade_point` in any bit.
    f32_lanes_mismatches: u64,
    /// Points, and how many were well-conditioned.
    points: u64,
    well: u64,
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
fn shade_terms(r: &mut Rng, rows: &mut Rows, b: &mut Bounds) {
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

// ---------------------------------------------------------------------------------------------
// The report.

fn sci(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if x.is_infinite() {
        "∞".into()
    } else {
        format!("{x:.2e}")
    }
}

fn fixed(x: f64) -> String {
    if x.is_infinite() {
        "∞".into()
    } else if x >= 1e5 {
        format!("{x:.2e}")
    } else {
        format!("{x:.1}")
    }
}

fn verdict(ratio: f64) -> &'static str {
    if ratio <= 1.0 {
        "holds"
    } else {
        "**exceeded**"
    }
}

fn report(rows: &Rows, b: &Bounds) -> String {
    let mut s = String::new();
    let w = &mut s;
    let _ = writeln!(
        w,
        "Generated by `cargo run --release --example accuracy -- --write` ({} build, {} points \
         in {} scenes for the shade).\n",
        std::env::consts::ARCH,
        b.points,
        SCENES
    );
    let _ = writeln!(w, "### Errors against the `f64` reference\n");
    let _ = writeln!(
        w,
        "| term | lanes | values | max rel | max ulps | max abs/M | max u·S | max u·S/(1+n) |"
    );
    let _ = writeln!(w, "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |");
    for (term, lanes, st) in rows {
        let _ = writeln!(
            w,
            "| {term} | {lanes} | {} | {} | {} | {} | {} | {} |",
            st.n,
            sci(st.rel),
            fixed(st.ulps),
            sci(st.abs),
            st.us.map_or("–".into(), fixed),
            st.usn.map_or("–".into(), fixed)
        );
    }
    let _ = writeln!(
        w,
        "\nWell-conditioned points: {} of {} ({:.1} %).\n",
        b.well,
        b.points,
        100.0 * b.well as f64 / b.points.max(1) as f64
    );
    let _ = writeln!(w, "### The documented bounds\n");
    let _ = writeln!(
        w,
        "| documented bound | lanes | worst measured / bound | verdict |"
    );
    let _ = writeln!(w, "| --- | --- | ---: | --- |");
    for (lanes, r) in &b.pow_int {
        let _ = writeln!(
            w,
            "| `pow`, integer n: rel ≤ (2n − 1)·2⁻²⁴ | {lanes} | {} | {} |",
            fixed(*r),
            verdict(*r)
        );
    }
    for (lanes, a) in &b.pow_poly {
        let r = a / 5e-7;
        let _ = writeln!(
            w,
            "| `pow`, fractional n, x ≤ 1: abs < 5e-7 | {lanes} | {} (abs {}) | {} |",
            fixed(r),
            sci(*a),
            verdict(r)
        );
    }
    let r = b.scalar_interval[0] / 32.0;
    let _ = writeln!(
        w,
        "| `shade_point` within 2⁻¹⁹·S of the model with every cosine moved by ≤ 2⁻¹⁹ | f32 | \
         {} ({} u·S outside) | {} |",
        fixed(r),
        fixed(b.scalar_interval[0]),
        verdict(r)
    );
    for (lanes, r) in &b.lanes_vs_scalar {
        let _ = writeln!(
            w,
            "| `batch` within 2⁻¹⁶·S of `shade_point` | {lanes} | {} | {} |",
            fixed(*r),
            verdict(*r)
        );
    }
    let _ = writeln!(
        w,
        "| `shade_lanes::<f32>` bit-identical to `shade_point` | f32 | {} differing values | {} |",
        b.f32_lanes_mismatches,
        if b.f32_lanes_mismatches == 0 {
            "holds"
        } else {
            "**exceeded**"
        }
    );
    let _ = writeln!(
        w,
        "\nHow much of the cosine slack is needed: the worst distance of `shade_point` outside the \
         model with every cosine moved by at most 2^k (the bound allows 32 u·S):\n"
    );
    let _ = writeln!(w, "| slack | worst u·S outside |");
    let _ = writeln!(w, "| --- | ---: |");
    for (k, x) in SLACKS.iter().zip(&b.scalar_interval) {
        let _ = writeln!(w, "| 2^{k} | {} |", fixed(*x));
    }
    s
}

const BEGIN: &str = "<!-- accuracy:begin -->";
const END: &str = "<!-- accuracy:end -->";

const INTRO: &str = "# Accuracy\n\n\
Measured error of every term of the crate against an `f64` reference, per lane type, by \
`examples/accuracy.rs`. Rerun with `cargo run --release --example accuracy -- --write`, which \
replaces the block between the markers below.\n\n";

/// Writes `block` between the markers of `ACCURACY.md`, creating the file if need be.
fn write(block: &str) -> std::io::Result<std::path::PathBuf> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("ACCURACY.md");
    let old = std::fs::read_to_string(&path).unwrap_or_else(|_| INTRO.to_string());
    let fenced = format!("{BEGIN}\n{block}{END}");
    let new = match (old.find(BEGIN), old.find(END)) {
        (Some(a), Some(z)) if a < z => format!("{}{fenced}{}", &old[..a], &old[z + END.len()..]),
        _ => format!("{}\n{fenced}\n", old.trim_end()),
    };
    std::fs::write(&path, new)?;
    Ok(path)
}

fn main() -> std::io::Result<()> {
    let mut rows = Rows::new();
    let mut bounds = Bounds::default();

    let mut r = Rng(0x9e37_79b9_7f4a_7c15);
    let xs: Vec<f32> = (0..POW_X)
        .map(|_| r.cosine())
        .chain([0.0, 1.0].into_iter().cycle().take(16))
        .collect();
    let fractions: Vec<f32> = (0..POW_FRACTIONS)
        .map(|_| r.uniform(0.0, 128.0))
        .filter(|n| n.fract() != 0.0)
        .collect();
    pow_terms::<f32>(&xs, &fractions, &mut rows, &mut bounds);
    pow_terms::<f32x4>(&xs, &fractions, &mut rows, &mut bounds);
    pow_terms::<f32x8>(&xs, &fractions, &mut rows, &mut bounds);
    pow_terms::<f32x16>(&xs, &fractions, &mut rows, &mut bounds);

    let inputs = vector_inputs(&mut Rng(0x2545_f491_4f6c_dd1d));
    vector_terms::<f32>(&inputs, &mut rows);
    vector_terms::<f32x4>(&inputs, &mut rows);
    vector_terms::<f32x8>(&inputs, &mut rows);
    vector_terms::<f32x16>(&inputs, &mut rows);

    shade_terms(&mut Rng(0xd1b5_4a32_d192_ed03), &mut rows, &mut bounds);

    // Group the rows by term, lane types in order within each.
    let mut order: Vec<String> = Vec::new();
    for (t, _, _) in &rows {
        if !order.contains(t) {
            order.push(t.clone());
        }
    }
    rows.sort_by_key(|(t, _, _)| order.iter().position(|o| o == t));

    let block = report(&rows, &bounds);
    print!("{block}");
    if std::env::args().any(|a| a == "--write") {
        let path = write(&block)?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}
