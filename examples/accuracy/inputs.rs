//! The report's inputs: `fixtures::Rng`'s draws for it ([`Draw`]), random materials, lights and
//! scenes, and the vectors and matrices of the vector terms ([`vector_inputs`]). Every input
//! comes from a fixed seed, so two runs print the same numbers.

use glam::{DMat3, DQuat, DVec3, Vec3};
use phong::strategies::SceneSpec;
use phong::{Attenuation, Light, Material, NormalMatrix, Source, Specular, Spot, SpotEdge, Viewer};
use phong_reference::fixtures::Rng;

/// Vectors per vector term.
const VECTORS: usize = 1 << 18;

/// What the report draws beyond `fixtures::Rng`'s uniform numbers (xorshift64*, fixed seeds).
pub(crate) trait Draw {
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
pub(crate) fn random_scene(r: &mut Rng) -> SceneSpec {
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

/// The vector terms: both normalizations, the half-vector and the normal matrix.
pub(crate) struct VectorInputs {
    /// Directions times `2^k`, `k` in `[-20, 20]` and, for `normalize_robust`, `[-120, 120]`.
    pub(crate) moderate: Vec<Vec3>,
    pub(crate) extreme: Vec<Vec3>,
    /// Unit `L` and `V`.
    pub(crate) l: Vec<Vec3>,
    pub(crate) v: Vec<Vec3>,
    /// Matrices (condition number at most 100) and unit normals.
    pub(crate) matrices: Vec<NormalMatrix>,
    pub(crate) exact: Vec<DMat3>,
    pub(crate) normals: Vec<Vec3>,
}

pub(crate) fn vector_inputs(r: &mut Rng) -> VectorInputs {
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
