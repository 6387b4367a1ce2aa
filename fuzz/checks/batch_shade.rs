//! The `batch_shade` target: a scene, a material and a batch of points decoded from the
//! fuzzer's bytes, and every `batch` entry point run on them ([`check`]), against
//! `Scene/Material/Surfaces::validate` and `shade_point`.
//!
//! # The finite domain
//! The crate's docs promise finite, `shade_point`-close results without stating for which
//! inputs. The properties "finite", "non-negative for non-negative colours" and "within the
//! bound of `shade_point`" are checked for the points of this domain:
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

use std::vec::Vec;

use phong::batch::{self, Surfaces};
use phong::glam::Vec3;
use phong::strategies::{SceneSpec, SurfaceBatch};
use phong::wide::{f32x4, f32x8, f32x16};
use phong::{Error, Lane, Light, Material, Scene, Source, Specular, Viewer};
use phong_reference::fixtures::{lane_name, soa};
use phong_reference::tolerance;

use super::read::{
    BIG, Reader, TINY, color, direction, light_of, material_of, normal, position, visibility,
};
use super::same3;

/// A NaN with a payload no arithmetic makes: what output buffers are pre-filled with.
pub const SENTINEL: u32 = 0x7fc0_5eed;

/// `v` resized to `len` (padding with `0.25`): how the decoder makes a length mismatch.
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
    /// The scene and the front material.
    pub spec: SceneSpec,
    /// The points (positions, normals, albedo, visibility), with the lengths as decoded: now
    /// and then one of them differs from the others.
    pub points: SurfaceBatch,
    /// Lengths of `out` (`shade`) and `primary` (`shade_split`).
    pub out_len: [usize; 3],
    /// Lengths of `secondary` (`shade_split`).
    pub sec_len: [usize; 3],
}

impl BatchCase {
    /// Decodes any bytes.
    pub fn decode(data: &[u8]) -> Self {
        Self::read(&mut Reader::new(data))
    }

    /// Reads a case from `r` (what [`BatchCase::decode`] reads from the start of the bytes;
    /// the other targets read theirs after a few bytes of their own).
    pub fn read(r: &mut Reader) -> Self {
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
            spec: SceneSpec {
                lights,
                ambient,
                viewer,
                specular,
                two_sided,
                back,
                material,
            },
            points: SurfaceBatch {
                position,
                normal,
                albedo,
                visibility,
            },
            out_len: [lens[10], lens[11], lens[12]],
            sec_len: [lens[13], lens[14], lens[15]],
        }
    }

    /// The materials in play: the front one, and the back one under two-sided lighting.
    pub fn materials(&self) -> Vec<Material> {
        let mut m = vec![self.spec.material];
        if let (true, Some(b)) = (self.spec.two_sided, self.spec.back) {
            m.push(b);
        }
        m
    }

    /// Point `i`: `(position, normal, albedo, visibility)`.
    pub fn point(&self, i: usize) -> (Vec3, Vec3, Vec3, Option<Vec<f32>>) {
        let (p, n, albedo) = self.points.point(i);
        let vis = self
            .points
            .visibility
            .as_ref()
            .map(|v| v.iter().map(|s| s[i]).collect());
        (p, n, albedo, vis)
    }

    /// Whether the scene and material are inside the finite domain (module docs) (the per-point part aside).
    pub fn scene_in_domain(&self) -> bool {
        let lights_ok = self.spec.lights.iter().all(|l| {
            let source_ok = match l.source {
                Source::Point(p) => small3(p),
                Source::Directional(_) => true,
            };
            let att_ok = l.attenuation.is_clamped()
                || l.attenuation.coefficients().is_some_and(|c| c[0] >= TINY);
            source_ok && att_ok && small3(l.ambient) && small3(l.diffuse) && small3(l.specular)
        });
        let viewer_ok = match self.spec.viewer {
            Viewer::Local(e) => small3(e),
            Viewer::Infinite(_) => true,
        };
        let materials_ok = self.materials().iter().all(|m| {
            small3(m.emissive) && small3(m.ambient) && small3(m.diffuse) && small3(m.specular)
        });
        lights_ok && viewer_ok && materials_ok && small3(self.spec.ambient)
    }

    /// Whether point `i` is inside the finite domain (given a scene inside it).
    pub fn point_in_domain(&self, p: Vec3, n: Vec3, albedo: Vec3, vis: Option<&[f32]>) -> bool {
        let len = n.as_dvec3().length();
        small3(p)
            && (0.5..=1.0 + f64::from(TINY)).contains(&len)
            && small3(albedo)
            && vis.is_none_or(|v| v.iter().all(|x| x.abs() <= BIG))
    }

    /// Whether every colour of the scene and material is `>= 0`.
    pub fn colours_non_negative(&self) -> bool {
        let nn = |v: Vec3| v.cmpge(Vec3::ZERO).all();
        self.spec
            .lights
            .iter()
            .all(|l| nn(l.ambient) && nn(l.diffuse) && nn(l.specular))
            && self
                .materials()
                .iter()
                .all(|m| nn(m.emissive) && nn(m.ambient) && nn(m.diffuse) && nn(m.specular))
            && nn(self.spec.ambient)
    }

    /// The reference for one point: `shade_point_split` (with the visibility folded into the
    /// lights' colours, if any).
    pub fn reference(&self, p: Vec3, n: Vec3, albedo: Vec3, vis: Option<&[f32]>) -> (Vec3, Vec3) {
        match vis {
            None => phong::shade_point_split(&self.spec.scene(), &self.spec.material, p, n, albedo),
            Some(v) => {
                let lights: Vec<Light> = self
                    .spec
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
                    ..self.spec.scene()
                };
                phong::shade_point_split(&scene, &self.spec.material, p, n, albedo)
            }
        }
    }

    /// Runs every batch entry point and checks the properties (see the module docs).
    pub fn check(&self) {
        let scene = self.spec.scene();
        let m = &self.spec.material;
        let vis_refs = self.points.visibility_slices();
        let surf = self.points.surfaces(vis_refs.as_deref());
        let k = self.spec.lights.len();
        let valid = scene
            .validate()
            .and_then(|()| m.validate())
            .and_then(|()| surf.validate(k));
        // `Surfaces::validate` agrees with the lengths as decoded.
        let n = self.points.len();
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
            self.lanes::<f32>(&scene, &surf, total, split),
            self.lanes::<phong::lanes::Single>(&scene, &surf, total, split),
            self.lanes::<f32x4>(&scene, &surf, total, split),
            self.lanes::<f32x8>(&scene, &surf, total, split),
            self.lanes::<f32x16>(&scene, &surf, total, split),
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
                let got = soa::at(tot, i);
                let (gp, gs) = (soa::at(pri, i), soa::at(sec, i));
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

    /// `shade_lanes::<L>` and `shade_split_lanes::<L>` on sentinel-filled outputs
    /// ([`run_total`], [`run_split`]): the lane type's name and what each wrote.
    fn lanes<L: Lane>(
        &self,
        scene: &Scene,
        surf: &Surfaces,
        total: Result<usize, Error>,
        split: Result<usize, Error>,
    ) -> (&'static str, Option<[Vec<f32>; 3]>, Option<Pair>) {
        let m = &self.spec.material;
        let name = lane_name::<L>();
        let tot = run_total(
            &format!("shade_lanes::<{name}>"),
            self.out_len,
            total,
            &|o| batch::shade_lanes::<L>(scene, m, surf, o),
        );
        let spl = run_split(
            &format!("shade_split_lanes::<{name}>"),
            self.out_len,
            self.sec_len,
            split,
            &|p, s| batch::shade_split_lanes::<L>(scene, m, surf, p, s),
        );
        (name, tot, spl)
    }
}

/// Whether every component of `v` is within the domain's magnitude, `2^20`.
pub fn small3(v: Vec3) -> bool {
    v.abs().cmple(Vec3::splat(BIG)).all()
}

/// `Ok(n)` if every length is `n`, else the `LengthMismatch` for the first that is not.
pub fn lengths(lens: &[usize; 3], names: [&'static str; 3], n: usize) -> Result<usize, Error> {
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

/// `got` is the error `want` (compared as they print: an error may carry a NaN value, which
/// `==` never equals).
pub fn assert_same_error(got: &Result<(), Error>, want: &Error, name: &str) {
    let got = format!("{got:?}");
    let want = format!("{:?}", Err::<(), _>(want));
    assert_eq!(got, want, "{name}: wrong result");
}

/// Output channels of the lengths `lens`, every value [`SENTINEL`].
pub fn sentinel(lens: [usize; 3]) -> [Vec<f32>; 3] {
    lens.map(|n| vec![f32::from_bits(SENTINEL); n])
}

/// Whether every value is still [`SENTINEL`].
pub fn untouched(o: &[Vec<f32>; 3]) -> bool {
    o.iter().flatten().all(|x| x.to_bits() == SENTINEL)
}

/// Runs a `shade`-like entry point on sentinel-filled outputs: `Some(outputs)` if it must
/// succeed, `None` after checking the error and that nothing was written.
pub fn run_total(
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
            assert_same_error(&got, &e, name);
            assert!(untouched(&o), "{name}: wrote output, then returned {e:?}");
            None
        }
        Ok(_) => {
            assert_eq!(got, Ok(()), "{name}: rejected a valid input");
            Some(o)
        }
    }
}

/// The `primary` and `secondary` outputs of a `shade_split`-like entry point.
pub type Pair = ([Vec<f32>; 3], [Vec<f32>; 3]);

/// [`run_total`] for a `shade_split`-like entry point.
pub fn run_split(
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
            assert_same_error(&got, &e, name);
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
pub fn check(data: &[u8]) {
    BatchCase::decode(data).check();
}
