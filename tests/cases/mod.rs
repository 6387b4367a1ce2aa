//! The fixed inputs of the determinism table (`tests/data/determinism.txt`), shared by
//! `tests/determinism.rs` and the Cortex-M4F firmware (`ci/m4f`, which includes this file by
//! path): `no_std`, no allocation, `phong` and `glam` only.
//!
//! [`reference`] writes one line per call of the deterministic reference (`shade_point`,
//! `shade_point_split`, `shade_point_with`, `reflect`, `half_vector`, `Attenuation::factor`,
//! `Attenuation::for_range`, `Spot::from_degrees`, `NormalMatrix` and its `transform`), each
//! result as the hex `to_bits` of its `f32`s: among them every color material mode (`mode`
//! lines), ambient occlusion (`ao`) and GL's clamp of the lit color (`clamp`). [`batch`] writes the same for `batch::shade` (as `batch ...` lines keyed like the
//! `shade ...` lines) and `batch::transform_normals` (`tbatch ...`, keyed like `transform ...`).
//!
//! The scenes cover every light kind (point, directional, spot on either), every attenuation kind
//! (none, clamped and unclamped polynomial, `for_range`, windowed), hard and smooth spot edges,
//! two-sided lighting with and without a back material, Phong, Blinn-Phong and the normalized
//! Blinn-Phong, local and infinite viewers, integer and fractional shininess (`0`, `0.5`, `7.5`,
//! `33.3`, `16`, `64`, `128`). Every color is non-negative, so the magnitude `S` of a channel
//! (the sum of the magnitudes of its terms) is the channel's value itself.

#![allow(dead_code)]

use core::fmt::{self, Write};

use glam::{Mat3, Vec3};
use phong::batch::{self, Surfaces};
use phong::{
    Attenuation, ColorMaterial, Light, Material, NormalMatrix, PointInputs, Scene, Specular, Spot,
    Viewer, half_vector, reflect, shade_point, shade_point_split, shade_point_with,
};

/// Number of surface points.
pub const POINTS: usize = 12;

/// The surface points: `(position, normal)`. Normals are unit to within `f32` rounding; one
/// faces away (`-z`), some graze the lights, one sits on scene 0's light.
pub const AT: [(Vec3, Vec3); POINTS] = [
    (Vec3::new(0.0, 0.0, 0.0), Vec3::new(0.0, 0.0, 1.0)),
    (Vec3::new(0.5, -0.25, 0.0), Vec3::new(0.6, 0.0, 0.8)),
    (Vec3::new(-1.0, 0.5, 0.25), Vec3::new(0.0, 0.6, 0.8)),
    (Vec3::new(1.5, 1.0, -0.5), Vec3::new(0.48, 0.6, 0.64)),
    (Vec3::new(-0.75, -1.25, 0.5), Vec3::new(-0.36, 0.48, 0.8)),
    (Vec3::new(0.25, 0.25, 0.1), Vec3::new(0.0, 0.0, -1.0)),
    (Vec3::new(2.0, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0)),
    (
        Vec3::new(-0.3, 0.7, 1.1),
        Vec3::new(0.267_261_24, 0.534_522_5, 0.801_783_7),
    ),
    (Vec3::new(0.1, -2.0, 0.3), Vec3::new(0.0, 1.0, 0.0)),
    (Vec3::new(0.9, 0.9, -1.9), Vec3::new(-0.6, -0.8, 0.0)),
    (Vec3::new(0.5, 1.0, 2.0), Vec3::new(0.8, 0.0, -0.6)),
    (
        Vec3::new(-1.7, 0.2, -0.4),
        Vec3::new(0.577_350_3, 0.577_350_3, 0.577_350_3),
    ),
];

/// The per-point albedo.
pub fn albedo(j: usize) -> Vec3 {
    match j % 3 {
        0 => Vec3::ONE,
        1 => Vec3::new(0.9, 0.5, 0.2),
        _ => Vec3::new(0.25, 0.75, 1.0),
    }
}

/// Number of scenes.
pub const SCENES: usize = 9;

fn ok<T>(r: Result<T, phong::Error>) -> T {
    match r {
        Ok(v) => v,
        Err(_) => panic!("a determinism case has invalid parameters"),
    }
}

fn spot(dir: Vec3, cutoff: f32, exponent: f32) -> Spot {
    ok(Spot::from_degrees(dir, cutoff, exponent))
}

/// Calls `f` with scene `i` (`0..SCENES`) and its material.
pub fn scene<R>(i: usize, f: impl FnOnce(&Scene, &Material) -> R) -> R {
    let warm = Vec3::new(1.0, 0.9, 0.7);
    let cool = Vec3::new(0.4, 0.6, 1.0);
    let color = Vec3::new(0.9, 0.5, 0.2);
    let local = Viewer::Local(Vec3::new(0.0, 0.5, 4.0));
    let infinite = Viewer::Infinite(Vec3::new(0.1, 0.2, 1.0));
    match i {
        // The lecture's setup: one point light, its attenuation, Blinn-Phong, local viewer.
        0 => {
            let l = [Light::point(
                Vec3::new(0.5, 1.0, 2.0),
                warm,
                ok(Attenuation::new(1.0, 0.1, 0.01)),
            )];
            let s = Scene::new(&l, local);
            f(&s, &Material::from_coefficients(color, 0.1, 0.7, 0.4, 16.0))
        }
        // Phong, infinite viewer, a directional light, fractional shininess.
        1 => {
            let l = [Light::directional(Vec3::new(1.0, 2.0, 2.0), warm)];
            let mut s = Scene::new(&l, infinite);
            s.specular = Specular::Phong;
            f(&s, &Material::from_coefficients(color, 0.1, 0.6, 0.5, 7.5))
        }
        // Normalized Blinn-Phong, unclamped polynomial attenuation, global ambient.
        2 => {
            let l = [Light::point(
                Vec3::new(-1.0, 2.0, 1.5),
                cool,
                ok(Attenuation::unclamped(0.25, 0.5, 0.125)),
            )];
            let mut s = Scene::new(&l, local);
            s.specular = Specular::NormalizedBlinnPhong;
            s.ambient = Vec3::splat(0.2);
            f(&s, &Material::from_coefficients(color, 0.2, 0.5, 0.3, 33.3))
        }
        // A hard-edged spot, `for_range` attenuation, a per-light ambient term.
        3 => {
            let l = [Light::point(
                Vec3::new(0.0, 0.0, 3.0),
                warm,
                ok(Attenuation::for_range(20.0)),
            )
            .with_spot(spot(Vec3::new(0.0, 0.1, -1.0), 30.0, 8.0))
            .with_ambient(Vec3::splat(0.05))];
            let s = Scene::new(&l, local);
            f(&s, &Material::from_coefficients(color, 0.1, 0.7, 0.4, 64.0))
        }
        // A smooth-edged spot with a fractional exponent, windowed attenuation, shininess 0.5.
        4 => {
            let l = [Light::point(
                Vec3::new(1.0, 1.0, 2.5),
                cool,
                ok(Attenuation::windowed(6.0)),
            )
            .with_spot(spot(Vec3::new(-0.3, -0.3, -1.0), 40.0, 2.5))
            .with_smooth_edge(0.9)];
            let s = Scene::new(&l, local);
            f(&s, &Material::from_coefficients(color, 0.1, 0.7, 0.4, 0.5))
        }
        // Two-sided, a back material of another shininess, a point and a directional light.
        5 => {
            let l = [
                Light::point(Vec3::new(0.0, -1.0, -2.0), warm, Attenuation::NONE),
                Light::directional(Vec3::new(-1.0, 0.5, 1.0), cool),
            ];
            let mut s = Scene::new(&l, local);
            s.two_sided = true;
            s.back = Some(Material::from_coefficients(cool, 0.2, 0.6, 0.6, 12.25));
            f(&s, &Material::from_coefficients(color, 0.1, 0.7, 0.4, 24.0))
        }
        // A directional spot (its factor folded into the colors), Blinn-Phong's constant `H`,
        // shininess 128.
        6 => {
            let l = [
                Light::directional(Vec3::new(0.2, 0.3, 1.0), warm).with_spot(spot(
                    Vec3::new(0.0, 0.0, -1.0),
                    25.0,
                    3.0,
                )),
            ];
            let s = Scene::new(&l, infinite);
            f(
                &s,
                &Material::from_coefficients(color, 0.1, 0.7, 0.9, 128.0),
            )
        }
        // Four lights of mixed kinds, emission, global ambient, Phong, shininess 0 (`0^0 = 1`).
        7 => {
            let l = [
                Light::point(
                    Vec3::new(2.0, 2.0, 2.0),
                    warm,
                    ok(Attenuation::new(1.0, 0.2, 0.05)),
                ),
                Light::point(Vec3::new(-2.0, 1.0, 1.0), cool, Attenuation::NONE)
                    .with_ambient(Vec3::splat(0.1)),
                Light::directional(Vec3::new(0.0, -1.0, 0.5), Vec3::splat(0.3)),
                Light::point(
                    Vec3::new(0.0, -3.0, 0.5),
                    warm,
                    ok(Attenuation::windowed(4.0)),
                )
                .with_spot(spot(Vec3::new(0.0, 1.0, 0.0), 60.0, 0.0)),
            ];
            let mut s = Scene::new(&l, local);
            s.specular = Specular::Phong;
            s.ambient = Vec3::new(0.1, 0.1, 0.15);
            let mut m = Material::from_coefficients(color, 0.3, 0.6, 0.2, 0.0);
            m.emissive = Vec3::new(0.05, 0.02, 0.0);
            f(&s, &m)
        }
        // Two-sided without a back material, infinite viewer, Phong, shininess 2.75.
        _ => {
            let l = [Light::point(
                Vec3::new(0.0, 0.0, -3.0),
                warm,
                ok(Attenuation::new(0.5, 0.0, 0.1)),
            )];
            let mut s = Scene::new(&l, infinite);
            s.two_sided = true;
            s.specular = Specular::Phong;
            f(&s, &Material::from_coefficients(color, 0.1, 0.7, 0.4, 2.75))
        }
    }
}

/// The color material modes of the `mode` lines, in the order of their numbers.
pub const MODES: [ColorMaterial; 5] = [
    ColorMaterial::Emission,
    ColorMaterial::Ambient,
    ColorMaterial::Diffuse,
    ColorMaterial::Specular,
    ColorMaterial::AmbientAndDiffuse,
];

/// The scenes of the `mode` lines: the lecture's, per-light ambient, two-sided with a back
/// material, and four lights with emission and global ambient.
pub const MODE_SCENES: [usize; 4] = [0, 3, 5, 7];

/// The per-point occlusion of the `ao` lines (point `j`).
pub fn occlusion(j: usize) -> f32 {
    [0.0, 0.37, 1.0, 0.8125][j % 4]
}

/// Number of matrices for [`NormalMatrix`].
pub const MATRICES: usize = 5;

/// Matrix `k` (`0..MATRICES`): the lecture's shear, a rotation with non-uniform scale, a mirror,
/// a tiny and a huge scale.
pub fn matrix(k: usize) -> Mat3 {
    let rot = Mat3::from_cols(
        Vec3::new(0.8, 0.6, 0.0),
        Vec3::new(-0.6, 0.8, 0.0),
        Vec3::new(0.0, 0.0, 1.0),
    );
    match k {
        0 => Mat3::from_cols(Vec3::X, Vec3::new(1.0, 1.0, 0.0), Vec3::Z),
        1 => rot * Mat3::from_diagonal(Vec3::new(2.0, 0.5, 3.0)),
        2 => Mat3::from_cols(Vec3::new(-1.0, 0.0, 0.0), Vec3::new(0.3, 1.0, 0.2), Vec3::Z),
        3 => Mat3::from_cols(
            Vec3::new(1e-20, 3e-21, 0.0),
            Vec3::new(0.0, 2e-20, 1e-21),
            Vec3::new(5e-21, 0.0, 7e-20),
        ),
        _ => Mat3::from_cols(
            Vec3::new(3e18, 1e18, 0.0),
            Vec3::new(-2e17, 5e18, 1e18),
            Vec3::new(0.0, 4e17, 9e18),
        ),
    }
}

/// Writes the hex bits of `v`'s components, space-separated, after a space each.
fn bits(out: &mut dyn Write, v: &[f32]) -> fmt::Result {
    for x in v {
        write!(out, " {:08x}", x.to_bits())?;
    }
    Ok(())
}

fn line(out: &mut dyn Write, key: fmt::Arguments, v: &[f32]) -> fmt::Result {
    out.write_fmt(key)?;
    bits(out, v)?;
    out.write_char('\n')
}

/// The `(l, n)` pairs for `reflect` and `(l, v)` pairs for `half_vector`: unit and not, the
/// degenerate `L + V = 0`, huge and tiny.
pub const PAIRS: [(Vec3, Vec3); 6] = [
    (Vec3::new(0.6, 0.8, 0.0), Vec3::new(0.0, 1.0, 0.0)),
    (
        Vec3::new(0.267_261_24, 0.534_522_5, 0.801_783_7),
        Vec3::new(0.48, 0.6, 0.64),
    ),
    (Vec3::new(1.0, 2.0, 3.0), Vec3::new(-0.36, 0.48, 0.8)),
    (Vec3::new(0.0, 0.0, 1.0), Vec3::new(0.0, 0.0, -1.0)),
    (Vec3::new(3e30, -1e30, 2e30), Vec3::new(1e30, 1e30, 1e30)),
    (
        Vec3::new(1e-30, 2e-30, -3e-31),
        Vec3::new(0.577_350_3, 0.577_350_3, 0.577_350_3),
    ),
];

/// Distances for the attenuation factors.
pub const DISTANCES: [f32; 7] = [0.0, 0.001, 0.5, 1.0, 3.7, 10.0, 1000.0];

/// The attenuations whose factors the table holds.
pub fn attenuations() -> [Attenuation; 5] {
    [
        ok(Attenuation::new(1.0, 0.1, 0.01)),
        ok(Attenuation::unclamped(0.25, 0.5, 0.125)),
        ok(Attenuation::for_range(20.0)),
        ok(Attenuation::for_range(777.0)),
        ok(Attenuation::windowed(6.0)),
    ]
}

/// The reference lines of the table, in order.
pub fn reference(out: &mut dyn Write) -> fmt::Result {
    for i in 0..SCENES {
        scene(i, |s, m| {
            for (j, &(p, n)) in AT.iter().enumerate() {
                let c = shade_point(s, m, p, n, albedo(j));
                line(out, format_args!("shade s{i} p{j:02}"), &c.to_array())?;
                let (a, b) = shade_point_split(s, m, p, n, albedo(j));
                let v = [a.x, a.y, a.z, b.x, b.y, b.z];
                line(out, format_args!("split s{i} p{j:02}"), &v)?;
            }
            Ok(())
        })?;
    }
    // The color material modes, ambient occlusion and GL's clamp (lines added after the
    // others' recording; the ones above are unchanged).
    for i in MODE_SCENES {
        scene(i, |s, m| {
            for (k, &mode) in MODES.iter().enumerate() {
                let s = s.with_color_material(mode);
                for (j, &(p, n)) in AT.iter().enumerate() {
                    let (a, b) = shade_point_split(&s, m, p, n, albedo(j));
                    let v = [a.x, a.y, a.z, b.x, b.y, b.z];
                    line(out, format_args!("mode{k} s{i} p{j:02}"), &v)?;
                }
            }
            Ok(())
        })?;
    }
    for i in 0..SCENES {
        scene(i, |s, m| {
            for (j, &(p, n)) in AT.iter().enumerate() {
                let inputs = PointInputs::NONE.with_occlusion(occlusion(j));
                let c = shade_point_with(s, m, p, n, albedo(j), &inputs);
                line(out, format_args!("ao s{i} p{j:02}"), &c.to_array())?;
            }
            Ok(())
        })?;
    }
    scene(7, |s, m| {
        // Bright enough to clamp: twice the albedo, the highlight in its own color.
        let s = s
            .with_color_material(ColorMaterial::Diffuse)
            .with_clamp_color(true);
        for (j, &(p, n)) in AT.iter().enumerate() {
            let c = shade_point(&s, m, p, n, albedo(j) * 4.0);
            line(out, format_args!("clamp s7 p{j:02}"), &c.to_array())?;
        }
        Ok(())
    })?;
    for (k, &(a, b)) in PAIRS.iter().enumerate() {
        line(out, format_args!("reflect {k}"), &reflect(a, b).to_array())?;
        line(out, format_args!("half {k}"), &half_vector(a, b).to_array())?;
    }
    for (k, att) in attenuations().iter().enumerate() {
        line(
            out,
            format_args!("att {k} coefficients"),
            &att.coefficients().unwrap_or([0.0; 3]),
        )?;
        for (j, &d) in DISTANCES.iter().enumerate() {
            line(out, format_args!("att {k} d{j}"), &[att.factor(d)])?;
        }
    }
    for (k, deg) in [0.5f32, 12.5, 30.0, 45.0, 77.7].iter().enumerate() {
        line(
            out,
            format_args!("spot {k}"),
            &[spot(Vec3::Z, *deg, 1.0).cos_cutoff],
        )?;
    }
    for k in 0..MATRICES {
        let nm = ok(NormalMatrix::from_mat3(matrix(k)));
        line(
            out,
            format_args!("matrix {k}"),
            &nm.matrix().to_cols_array(),
        )?;
        for (j, &(_, n)) in AT.iter().enumerate() {
            line(
                out,
                format_args!("transform m{k} p{j:02}"),
                &nm.transform(n).to_array(),
            )?;
        }
    }
    Ok(())
}

/// The batch lines: `batch::shade` of every scene over [`AT`] with [`albedo`], and
/// `batch::transform_normals` of every matrix over [`AT`]'s normals.
pub fn batch(out: &mut dyn Write) -> fmt::Result {
    let col = |c: usize| AT.map(|(p, n)| (p.to_array()[c], n.to_array()[c]));
    let (px, nx) = (col(0).map(|x| x.0), col(0).map(|x| x.1));
    let (py, ny) = (col(1).map(|x| x.0), col(1).map(|x| x.1));
    let (pz, nz) = (col(2).map(|x| x.0), col(2).map(|x| x.1));
    let alb = |c: usize| core::array::from_fn::<f32, POINTS, _>(|j| albedo(j).to_array()[c]);
    let (ar, ag, ab) = (alb(0), alb(1), alb(2));
    for i in 0..SCENES {
        scene(i, |s, m| {
            let mut surf = Surfaces::new([&px, &py, &pz], [&nx, &ny, &nz]);
            surf.albedo = Some([&ar, &ag, &ab]);
            let (mut r, mut g, mut b) = ([0.0; POINTS], [0.0; POINTS], [0.0; POINTS]);
            if batch::shade(s, m, &surf, [&mut r, &mut g, &mut b]).is_err() {
                return Err(fmt::Error);
            }
            for j in 0..POINTS {
                line(out, format_args!("batch s{i} p{j:02}"), &[r[j], g[j], b[j]])?;
            }
            Ok(())
        })?;
    }
    for k in 0..MATRICES {
        let nm = ok(NormalMatrix::from_mat3(matrix(k)));
        let (mut x, mut y, mut z) = (nx, ny, nz);
        if batch::transform_normals(&nm, [&mut x, &mut y, &mut z]).is_err() {
            return Err(fmt::Error);
        }
        for j in 0..POINTS {
            line(
                out,
                format_args!("tbatch m{k} p{j:02}"),
                &[x[j], y[j], z[j]],
            )?;
        }
    }
    Ok(())
}
