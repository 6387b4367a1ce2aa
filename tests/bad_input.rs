//! The bad-input table of the README and the crate docs, one test per row.

use glam::{Mat3, Vec3};
use phong::batch::{self, Surfaces};
use phong::{
    Attenuation, Error, Light, Material, NormalMatrix, Param, Scene, Source, Spot, Viewer,
};

const BAD: [f32; 3] = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY];

fn light() -> Light {
    Light::point(
        Vec3::new(1.0, 2.0, 3.0),
        Vec3::ONE,
        Attenuation::new(1.0, 0.1, 0.01).unwrap(),
    )
}

fn scene(lights: &[Light]) -> Scene<'_> {
    Scene {
        ambient: Vec3::splat(0.1),
        ..Scene::new(lights, Viewer::Local(Vec3::new(0.0, 0.0, 5.0)))
    }
}

fn material() -> Material {
    Material::from_coefficients(Vec3::new(0.8, 0.4, 0.2), 0.2, 0.7, 0.5, 16.0)
}

/// Shades 5 points with `batch::shade` into sentinel-filled buffers: the result and whether the
/// buffers were left alone.
fn shade_5(scene: &Scene, m: &Material) -> (Result<(), Error>, bool) {
    let x = [0.0f32, 0.1, 0.2, 0.3, 0.4];
    let z = [0.0f32; 5];
    let n = [1.0f32; 5];
    let s = Surfaces::new([&x, &z, &z], [&z, &z, &n]);
    let mut out = [[42.0f32; 5]; 3];
    let res = batch::shade(scene, m, &s, out.each_mut().map(|c| &mut c[..]));
    (res, out.iter().flatten().all(|&v| v == 42.0))
}

#[test]
fn non_finite_parameters_are_named_errors_and_nothing_is_written() {
    for bad in BAD {
        let mut l = light();
        l.diffuse.y = bad;
        let lights = [light(), l];
        let (r, untouched) = shade_5(&scene(&lights), &material());
        assert_eq!(r, Err(Error::NotFinite(Param::new("diffuse").of_light(1))));
        assert!(untouched);
        assert_eq!(
            r.unwrap_err().to_string(),
            "lights[1].diffuse is not finite"
        );

        let lights = [light()];
        let m = Material {
            emissive: Vec3::new(bad, 0.0, 0.0),
            ..material()
        };
        let (r, untouched) = shade_5(&scene(&lights), &m);
        assert_eq!(r, Err(Error::NotFinite(Param::new("material.emissive"))));
        assert!(untouched);

        let s = Scene {
            ambient: Vec3::splat(bad),
            ..scene(&lights)
        };
        assert_eq!(
            s.validate(),
            Err(Error::NotFinite(Param::new("scene.ambient")))
        );
        let s = Scene {
            viewer: Viewer::Local(Vec3::new(0.0, bad, 0.0)),
            ..scene(&lights)
        };
        assert!(matches!(s.validate(), Err(Error::NotFinite(_))));
        let l = Light {
            source: Source::Point(Vec3::splat(bad)),
            ..light()
        };
        assert_eq!(
            l.validate(),
            Err(Error::NotFinite(Param::new("source.position")))
        );
    }
}

#[test]
fn shade_point_does_not_validate_and_does_not_panic() {
    for bad in BAD {
        let mut l = light();
        l.specular.x = bad;
        let lights = [l];
        let m = Material {
            shininess: bad,
            ..material()
        };
        let _ = phong::shade_point(&scene(&lights), &m, Vec3::ZERO, Vec3::Z, Vec3::ONE);
        let _ = phong::shade_point_split(&scene(&lights), &m, Vec3::ZERO, Vec3::Z, Vec3::ONE);
    }
}

#[test]
fn bad_per_point_data_spoils_only_that_point() {
    // (Exhaustively, over lane types and positions, in tests/batch.rs; here, the table's row.)
    let lights = [light()];
    let s = scene(&lights);
    let x = [0.0f32, f32::NAN, 0.2, f32::INFINITY, 0.4];
    let z = [0.0f32; 5];
    let n = [1.0f32, 1.0, f32::NAN, 1.0, 1.0];
    let surf = Surfaces::new([&x, &z, &z], [&z, &z, &n]);
    let mut out = [[0.0f32; 5]; 3];
    batch::shade(&s, &material(), &surf, out.each_mut().map(|c| &mut c[..])).unwrap();
    for i in [0usize, 4] {
        let p = phong::shade_point(
            &s,
            &material(),
            Vec3::new(x[i], 0.0, 0.0),
            Vec3::Z,
            Vec3::ONE,
        );
        let bound = f64::from(p.x) * phong_reference::tolerance::LANES;
        assert!(f64::from((out[0][i] - p.x).abs()) <= bound, "point {i}");
    }
    // The bad points' own outputs are unspecified (the gates treat a NaN cosine as closed, so
    // they can come out finite); that they cannot reach the others is the point.
}

#[test]
fn zero_normal_gets_emission_and_ambient_only() {
    let lights = [light().with_ambient(Vec3::splat(0.3))];
    let m = Material {
        emissive: Vec3::new(0.01, 0.02, 0.03),
        ..material()
    };
    let s = scene(&lights);
    let c = phong::shade_point(&s, &m, Vec3::ZERO, Vec3::ZERO, Vec3::ONE);
    let att = lights[0]
        .attenuation
        .factor(Vec3::new(1.0, 2.0, 3.0).length());
    let want = m.emissive + (s.ambient + lights[0].ambient * att) * m.ambient;
    assert!((c - want).abs().max_element() < 1e-6, "{c} vs {want}");
}

#[test]
fn zero_directions_are_errors() {
    let l = Light::directional(Vec3::ZERO, Vec3::ONE);
    assert_eq!(
        l.validate(),
        Err(Error::ZeroVector(Param::new("source.direction")))
    );
    let lights = [light()];
    let s = Scene {
        viewer: Viewer::Infinite(Vec3::ZERO),
        ..scene(&lights)
    };
    assert_eq!(
        s.validate(),
        Err(Error::ZeroVector(Param::new("scene.viewer")))
    );
    assert!(matches!(
        shade_5(&s, &material()),
        (Err(Error::ZeroVector(_)), true)
    ));
    assert_eq!(
        Spot::from_degrees(Vec3::ZERO, 30.0, 1.0),
        Err(Error::ZeroVector(Param::new("spot.direction")))
    );
    // Tiny but nonzero directions are fine: they are rescaled before they are normalized.
    assert!(
        Light::directional(Vec3::splat(1e-38), Vec3::ONE)
            .validate()
            .is_ok()
    );
}

#[test]
fn opposite_light_and_view_give_no_half_vector() {
    assert_eq!(phong::half_vector(Vec3::X, -Vec3::X), Vec3::ZERO);
    // In the shading: the light straight behind the point as the viewer sees it, the lit
    // side facing away from the viewer. No highlight, and no NaN.
    let lights = [Light::point(
        Vec3::new(0.0, 0.0, -3.0),
        Vec3::ONE,
        Attenuation::NONE,
    )];
    let s = Scene::new(&lights, Viewer::Local(Vec3::new(0.0, 0.0, 3.0)));
    let m = Material {
        diffuse: Vec3::ZERO,
        ambient: Vec3::ZERO,
        ..material()
    };
    let c = phong::shade_point(&s, &m, Vec3::ZERO, -Vec3::Z, Vec3::ONE);
    assert_eq!(c, Vec3::ZERO);
    let (r, _) = shade_5(&s, &m);
    assert!(r.is_ok());
}

#[test]
fn light_or_eye_at_the_surface_point() {
    let lights = [Light::point(
        Vec3::ZERO,
        Vec3::ONE,
        Attenuation::new(0.5, 1.0, 1.0).unwrap(),
    )
    .with_ambient(Vec3::splat(0.25))];
    let s = scene(&lights);
    let m = material();
    let c = phong::shade_point(&s, &m, Vec3::ZERO, Vec3::Z, Vec3::ONE);
    // L = 0: no diffuse, no specular; the light's ambient at f_att(0) = min(1/0.5, 1) = 1.
    let want = (s.ambient + Vec3::splat(0.25)) * m.ambient;
    assert!((c - want).abs().max_element() < 1e-7, "{c} vs {want}");
    // GL's unclamped factor with c1 = 0 at d = 0: capped at f32::MAX, so a zero color still
    // contributes 0, not NaN.
    let lights = [Light::point(
        Vec3::ZERO,
        Vec3::ONE,
        Attenuation::unclamped(0.0, 0.0, 1.0).unwrap(),
    )];
    let c = phong::shade_point(&scene(&lights), &m, Vec3::ZERO, Vec3::Z, Vec3::ONE);
    assert!(c.is_finite(), "{c}");
    // The eye at the point: V = 0 (H = L), finite.
    let lights = [light()];
    let s = Scene::new(&lights, Viewer::Local(Vec3::ZERO));
    assert!(phong::shade_point(&s, &m, Vec3::ZERO, Vec3::Z, Vec3::ONE).is_finite());
}

#[test]
fn mismatched_lengths_and_visibility_counts() {
    // (Every slice, both entry points, in tests/batch.rs.)
    let lights = [light()];
    let s = scene(&lights);
    let a = [0.0f32; 4];
    let b = [0.0f32; 3];
    let surf = Surfaces::new([&a, &a, &b], [&a, &a, &a]);
    let mut out = [[42.0f32; 4]; 3];
    assert_eq!(
        batch::shade(&s, &material(), &surf, out.each_mut().map(|c| &mut c[..])),
        Err(Error::LengthMismatch {
            slice: "position[2]",
            expected: 4,
            found: 3
        })
    );
    let v: [&[f32]; 2] = [&a, &a];
    let surf = Surfaces {
        visibility: Some(&v),
        ..Surfaces::new([&a, &a, &a], [&a, &a, &a])
    };
    let [r, g, bb] = &mut out;
    assert_eq!(
        batch::shade(&s, &material(), &surf, [r, g, bb]),
        Err(Error::VisibilityCount {
            expected: 1,
            found: 2
        })
    );
    assert!(out.iter().flatten().all(|&x| x == 42.0));
}

#[test]
fn attenuation_coefficients() {
    assert_eq!(
        Attenuation::new(-1.0, 0.0, 0.0),
        Err(Error::Negative(Param::new("attenuation.c1")))
    );
    assert_eq!(
        Attenuation::unclamped(1.0, -0.5, 0.0),
        Err(Error::Negative(Param::new("attenuation.c2")))
    );
    for bad in BAD {
        assert_eq!(
            Attenuation::new(1.0, 0.0, bad),
            Err(Error::NotFinite(Param::new("attenuation.c3")))
        );
    }
    assert_eq!(Attenuation::new(0.0, 0.0, 0.0), Err(Error::ZeroAttenuation));
    assert_eq!(
        Attenuation::unclamped(0.0, 0.0, 0.0),
        Err(Error::ZeroAttenuation)
    );
    assert!(Attenuation::new(0.0, 0.0, 1.0).is_ok());
    for bad in [0.0, -1.0] {
        assert!(matches!(
            Attenuation::for_range(bad),
            Err(Error::OutOfRange { .. })
        ));
        assert!(matches!(
            Attenuation::windowed(bad),
            Err(Error::OutOfRange { .. })
        ));
    }
    for bad in BAD {
        assert!(matches!(
            Attenuation::for_range(bad),
            Err(Error::NotFinite(_)) | Err(Error::OutOfRange { .. })
        ));
    }
}

#[test]
fn shininess_and_spot_ranges() {
    let lights = [light()];
    for n in [-0.5f32, 4096.5, 1e9] {
        let m = Material {
            shininess: n,
            ..material()
        };
        let (r, untouched) = shade_5(&scene(&lights), &m);
        assert_eq!(
            r,
            Err(Error::OutOfRange {
                param: Param::new("material.shininess"),
                value: n,
                min: 0.0,
                max: phong::pow::MAX_EXPONENT
            })
        );
        assert!(untouched);
    }
    for (cutoff, ok) in [
        (-1.0, false),
        (0.0, true),
        (90.0, true),
        (90.5, false),
        (180.0, false),
    ] {
        assert_eq!(
            Spot::from_degrees(-Vec3::Z, cutoff, 1.0).is_ok(),
            ok,
            "cutoff {cutoff}"
        );
    }
    let spot = Spot {
        direction: Vec3::Z,
        cos_cutoff: 1.5,
        exponent: 1.0,
    };
    assert!(matches!(spot.validate(), Err(Error::OutOfRange { .. })));
    let lights = [light().with_spot(Spot {
        exponent: 5000.0,
        ..Spot::from_degrees(Vec3::Z, 10.0, 0.0).unwrap()
    })];
    assert!(matches!(
        shade_5(&scene(&lights), &material()),
        (Err(Error::OutOfRange { .. }), true)
    ));
    let lights = [light()
        .with_spot(Spot::from_degrees(Vec3::Z, 30.0, 0.0).unwrap())
        .with_smooth_edge(0.1)];
    assert_eq!(
        shade_5(&scene(&lights), &material()).0,
        Err(Error::EmptySpotEdge { light: Some(0) })
    );
    // The smooth edge in degrees, the unit of `Spot::from_degrees`: the same light as the
    // cosine form, and checked where it is given.
    let spotted = light().with_spot(Spot::from_degrees(Vec3::Z, 30.0, 0.0).unwrap());
    let by_degrees = spotted.with_smooth_edge_degrees(20.0).unwrap();
    assert_eq!(
        by_degrees,
        spotted.with_smooth_edge(20.0f32.to_radians().cos())
    );
    assert_eq!(by_degrees.validate(), Ok(()));
    for (inner, want) in [
        (
            95.0,
            Error::OutOfRange {
                param: Param::new("spot_edge.inner_degrees"),
                value: 95.0,
                min: 0.0,
                max: 90.0,
            },
        ),
        (
            f32::NAN,
            Error::NotFinite(Param::new("spot_edge.inner_degrees")),
        ),
        (30.0, Error::EmptySpotEdge { light: None }),
        (45.0, Error::EmptySpotEdge { light: None }),
    ] {
        assert_eq!(
            spotted.with_smooth_edge_degrees(inner),
            Err(want),
            "{inner}"
        );
    }
}

#[test]
fn normals_that_are_not_unit_length_are_caught_on_request() {
    let p = [0.0f32; 4];
    let (nx, ny) = ([0.0f32, 0.6, 0.0, 0.0], [0.0f32, 0.0, 0.0, f32::NAN]);
    let nz = [1.0f32, 0.8, 2.0, 1.0];
    let s = Surfaces::new([&p, &p, &p], [&nx, &ny, &nz]);
    assert_eq!(
        s.check_unit_normals(1e-4),
        Err(Error::NotUnitNormal {
            index: 2,
            length: 2.0
        })
    );
    assert_eq!(
        Error::NotUnitNormal {
            index: 2,
            length: 2.0
        }
        .to_string(),
        "normal 2 has length 2, not 1"
    );
    // The first two are unit length; a NaN length is caught too.
    let ok = Surfaces::new([&p[..2], &p[..2], &p[..2]], [&nx[..2], &ny[..2], &nz[..2]]);
    assert_eq!(ok.check_unit_normals(1e-6), Ok(()));
    let nz_nan_only = [1.0f32, 0.8, 1.0, 1.0];
    let nan = Surfaces::new([&p, &p, &p], [&nx, &ny, &nz_nan_only]);
    assert!(matches!(
        nan.check_unit_normals(1e-4),
        Err(Error::NotUnitNormal { index: 3, .. })
    ));
    let short = Surfaces::new([&p, &p, &p], [&nx, &ny[..3], &nz]);
    assert!(matches!(
        short.check_unit_normals(1e-4),
        Err(Error::LengthMismatch {
            slice: "normal[1]",
            ..
        })
    ));
}

#[test]
fn singular_and_non_finite_matrices() {
    assert_eq!(
        NormalMatrix::from_mat3(Mat3::ZERO),
        Err(Error::SingularMatrix)
    );
    assert_eq!(
        NormalMatrix::from_mat3(Mat3::from_cols(Vec3::X, Vec3::Y, Vec3::X + Vec3::Y)),
        Err(Error::SingularMatrix)
    );
    for bad in BAD {
        assert_eq!(
            NormalMatrix::from_mat3(Mat3::from_diagonal(Vec3::new(1.0, bad, 1.0))),
            Err(Error::NonFiniteMatrix)
        );
    }
    let m = NormalMatrix::from_mat3(Mat3::from_diagonal(Vec3::new(2.0, 3.0, 4.0))).unwrap();
    assert_eq!(m.transform(Vec3::ZERO), Vec3::ZERO);
    let (mut x, mut y, mut z) = ([0.0f32, 1.0], [0.0f32, 0.0], [0.0f32, 0.0]);
    batch::transform_normals(&m, [&mut x, &mut y, &mut z]).unwrap();
    assert_eq!((x, y, z), ([0.0, 1.0], [0.0, 0.0], [0.0, 0.0]));
}

#[test]
fn attenuation_factor_of_bad_distances_does_not_panic() {
    let a = Attenuation::new(1.0, 0.1, 0.01).unwrap();
    for d in [-1.0, f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        let _ = a.factor(d);
        let _ = Attenuation::windowed(2.0).unwrap().factor(d);
    }
}

#[test]
fn errors_display_and_are_core_errors() {
    fn is_error<E: core::error::Error>(_: &E) {}
    let all = [
        Error::NotFinite(Param::new("x")),
        Error::Negative(Param::new("x").of_light(3)),
        Error::OutOfRange {
            param: Param::new("x"),
            value: 2.0,
            min: 0.0,
            max: 1.0,
        },
        Error::ZeroVector(Param::new("x")),
        Error::ZeroAttenuation,
        Error::EmptySpotEdge { light: None },
        Error::SingularMatrix,
        Error::NonFiniteMatrix,
        Error::LengthMismatch {
            slice: "normal[0]",
            expected: 2,
            found: 1,
        },
        Error::VisibilityCount {
            expected: 2,
            found: 1,
        },
        Error::VisibilityLength {
            light: 3,
            expected: 2,
            found: 1,
        },
    ];
    for e in all {
        is_error(&e);
        assert!(!e.to_string().is_empty());
    }
    assert_eq!(
        Error::Negative(Param::new("x").of_light(3)).to_string(),
        "lights[3].x is negative"
    );
    // Messages a newcomer reads: the index of the light, and plurals that agree.
    assert_eq!(
        Error::VisibilityLength {
            light: 3,
            expected: 10,
            found: 9
        }
        .to_string(),
        "visibility[3] has length 9, but there are 10 points"
    );
    assert_eq!(
        Error::VisibilityCount {
            expected: 1,
            found: 2
        }
        .to_string(),
        "visibility has 2 slices, but the scene has 1 light"
    );
    assert_eq!(
        Error::LengthMismatch {
            slice: "position[0]",
            expected: 10,
            found: 9
        }
        .to_string(),
        "position[0] has length 9, but the other slices have length 10"
    );
}

#[test]
fn per_point_occlusion_is_checked_and_nothing_is_written() {
    let lights = [light()];
    let s = scene(&lights);
    let x = [0.0f32, 0.1, 0.2, 0.3, 0.4];
    let z = [0.0f32; 5];
    let n = [1.0f32; 5];
    for (occ, want) in [
        (&[1.0f32, 0.5, 0.0, 1.5, 0.5][..], Some(1.5)),
        (&[1.0, 0.5, 0.0, -0.25, 0.5][..], Some(-0.25)),
        (&[1.0, 0.5, 0.0, f32::NAN, 0.5][..], None),
        (&[1.0, 0.5, 0.0, 0.5][..], None),
    ] {
        let surf = Surfaces::new([&x, &z, &z], [&z, &z, &n]).with_occlusion(occ);
        let mut out = [[42.0f32; 5]; 3];
        let r = batch::shade(&s, &material(), &surf, out.each_mut().map(|c| &mut c[..]));
        let mut tiled = [[42.0f32; 5]; 3];
        let t = phong::tiles::shade(
            &s,
            &material(),
            &surf,
            5,
            tiled.each_mut().map(|c| &mut c[..]),
        );
        assert_eq!(r.map_err(|e| e.to_string()), t.map_err(|e| e.to_string()));
        match (r, want) {
            (
                Err(Error::PointOutOfRange {
                    slice: "occlusion",
                    index: 3,
                    value,
                    min: 0.0,
                    max: 1.0,
                }),
                Some(w),
            ) => {
                assert_eq!(value, w)
            }
            (
                Err(Error::PointOutOfRange {
                    slice: "occlusion",
                    index: 3,
                    value,
                    ..
                }),
                None,
            ) => {
                assert!(value.is_nan())
            }
            (
                Err(Error::LengthMismatch {
                    slice: "occlusion",
                    expected: 5,
                    found: 4,
                }),
                None,
            ) => {}
            (other, _) => panic!("{other:?}"),
        }
        assert!(
            out.iter().chain(&tiled).flatten().all(|&v| v == 42.0),
            "nothing written"
        );
    }
    assert_eq!(
        Error::PointOutOfRange {
            slice: "occlusion",
            index: 3,
            value: 1.5,
            min: 0.0,
            max: 1.0
        }
        .to_string(),
        "occlusion[3] is 1.5, outside [0, 1]"
    );
}

#[test]
fn the_scalar_entry_points_check_the_point_inputs() {
    let lights = [light(), light()];
    let s = scene(&lights);
    let shader = phong::Shader::new(&s, &material()).unwrap();
    let (p, n, a) = (Vec3::ZERO, Vec3::Z, Vec3::ONE);
    let none = phong::PointInputs::NONE;
    for (inputs, want) in [
        (none.with_occlusion(1.25), "occlusion"),
        (none.with_occlusion(f32::NAN), "occlusion"),
        (none.with_specular(-1.0, 8.0), "specular_amount"),
        (none.with_specular(1.0, 5000.0), "specular_power"),
        (none.with_specular(1.0, f32::NAN), "specular_power"),
    ] {
        assert!(
            matches!(shader.shade_with(p, n, a, &inputs), Err(Error::PointOutOfRange { slice, .. }) if slice == want)
        );
        assert!(
            matches!(shader.shade_split_with(p, n, a, &inputs), Err(Error::PointOutOfRange { slice, .. }) if slice == want)
        );
        assert!(inputs.validate(2).is_err());
        // `shade_point_with` does not validate: unspecified values, no panic.
        let _ = phong::shade_point_with(&s, &material(), p, n, a, &inputs);
    }
    let one = [1.0f32];
    assert_eq!(
        shader.shade_with(p, n, a, &none.with_visibility(&one)),
        Err(Error::VisibilityCount {
            expected: 2,
            found: 1
        })
    );
    let _ = phong::shade_point_with(&s, &material(), p, n, a, &none.with_visibility(&one));
    assert_eq!(
        none.with_occlusion(0.0)
            .with_specular(0.0, 4096.0)
            .validate(0),
        Ok(())
    );
}

#[test]
fn gl_light_parameters_are_checked() {
    use phong::GlLight;
    use phong::glam::Vec4;
    let bad = |g: GlLight| Light::from_gl(&g).unwrap_err();
    assert_eq!(
        bad(GlLight {
            position: Vec4::new(0.0, f32::INFINITY, 0.0, 1.0),
            ..GlLight::LIGHT0
        }),
        Error::NotFinite(Param::new("gl.position"))
    );
    assert_eq!(
        bad(GlLight {
            position: Vec4::ZERO,
            ..GlLight::LIGHT0
        }),
        Error::ZeroVector(Param::new("gl.position"))
    );
    assert_eq!(
        bad(GlLight {
            position: Vec4::W,
            attenuation: [1.0, -0.5, 0.0],
            ..GlLight::LIGHT0
        }),
        Error::Negative(Param::new("attenuation.c2"))
    );
    assert!(matches!(
        bad(GlLight {
            spot_cutoff: 91.0,
            ..GlLight::LIGHT0
        }),
        Error::OutOfRange { .. }
    ));
    assert_eq!(
        bad(GlLight {
            spot_cutoff: f32::NAN,
            ..GlLight::LIGHT0
        }),
        Error::NotFinite(Param::new("gl.spot_cutoff"))
    );
    assert_eq!(
        bad(GlLight {
            spot_cutoff: 45.0,
            spot_direction: Vec3::ZERO,
            ..GlLight::LIGHT0
        }),
        Error::ZeroVector(Param::new("spot.direction"))
    );
}

#[test]
fn a_coverage_mask_of_another_length_is_an_error_and_nothing_is_written() {
    let lights = [light()];
    let s = scene(&lights);
    let x = [0.0f32; 6];
    let n = [1.0f32; 6];
    let surf = Surfaces::new([&x, &x, &x], [&x, &x, &n]);
    let mut out = [[42.0f32; 6]; 3];
    let r = phong::tiles::shade_covered(
        &s,
        &material(),
        &surf,
        3,
        &[true; 5],
        out.each_mut().map(|c| &mut c[..]),
    );
    assert_eq!(
        r,
        Err(Error::LengthMismatch {
            slice: "coverage",
            expected: 6,
            found: 5
        })
    );
    // The other checks come first, as in `tiles::shade`.
    let r = phong::tiles::shade_covered(
        &s,
        &material(),
        &surf,
        4,
        &[true; 5],
        out.each_mut().map(|c| &mut c[..]),
    );
    assert_eq!(r, Err(Error::NotRectangular { len: 6, width: 4 }));
    assert!(out.iter().flatten().all(|&v| v == 42.0));
}

#[test]
fn encoders_give_bad_normals_a_code_and_decoders_check_lengths() {
    use phong::decode::{self, Rg};
    use phong::encode::{self, RgMut};
    let (x, y, z) = (
        [0.0f32, f32::NAN, f32::INFINITY],
        [0.0f32; 3],
        [0.0f32, 1.0, 1.0],
    );
    let mut t = [[1u8; 2]; 3];
    encode::octahedral_rg([&x, &y, &z], RgMut::Rg8Unorm(&mut t)).unwrap();
    assert_eq!(t, [[128, 128]; 3], "+z's code");
    encode::sphere_map_rg([&x, &y, &z], RgMut::Rg8Unorm(&mut t)).unwrap();
    assert_eq!(t, [[128, 128]; 3], "+z's code");
    let mut short = [[0u8; 2]; 2];
    assert!(encode::octahedral_rg([&x, &y, &z], RgMut::Rg8Unorm(&mut short)).is_err());
    assert_eq!(short, [[0; 2]; 2], "nothing written");
    let (mut a, mut b, mut c) = ([9.0f32; 3], [9.0f32; 3], [9.0f32; 2]);
    assert!(decode::octahedral_rg(Rg::Rg8Unorm(&t), [&mut a, &mut b, &mut c]).is_err());
    assert!(decode::srgb8(&[0; 2], &mut a).is_err());
    assert!(
        decode::view_positions_ndc(
            phong::glam::Mat4::IDENTITY,
            decode::Ndc::VULKAN,
            0,
            &[],
            [&mut a, &mut b, &mut c]
        ) == Err(Error::ZeroWidth)
    );
    assert!(
        a.iter().chain(&b).chain(&c).all(|&v| v == 9.0),
        "nothing written"
    );
}

#[test]
fn a_bad_gbuffer_is_an_error_and_no_pixel_is_written() {
    use phong::decode::{Ndc, Rg};
    use phong::encode::ToneMap;
    use phong::glam::Mat4;
    use phong::tiles::{self, GBuffer, Normals, Pixels};
    let lights = [light()];
    let (d6, d5) = ([0.5f32; 6], [0.5f32; 5]);
    let (n6, n5) = ([[0u8; 2]; 6], [[0u8; 2]; 5]);
    let (a6, a5) = ([[9u8; 4]; 6], [[9u8; 4]; 5]);
    let (one, five) = ([1.0f32; 6], [1.0f32; 5]);
    let (negative, huge) = (
        [1.0f32, 1.0, -0.5, 1.0, 1.0, 1.0],
        [1.0f32, 1.0, 1.0, 5000.0, 1.0, 1.0],
    );
    let g = |depth, normals, albedo| {
        let normals = Normals::Octahedral(Rg::Rg8Unorm(normals));
        GBuffer::new(3, depth, Mat4::IDENTITY, Ndc::OPENGL, normals, albedo)
    };
    let good = g(&d6, &n6, &a6);
    let length = |slice, found| Error::LengthMismatch {
        slice,
        expected: 6,
        found,
    };
    let range = |slice, index, value, max| Error::PointOutOfRange {
        slice,
        index,
        value,
        min: 0.0,
        max,
    };
    let mut bad_light = light();
    bad_light.diffuse.x = f32::NAN;
    let bad_lights = [bad_light];
    let over = [1.0f32, 1.0, 1.0, 1.0, 1.5, 1.0];
    let cases: [(GBuffer, &[Light], usize, Error); 12] = [
        (
            GBuffer { width: 0, ..good },
            &bad_lights,
            6,
            Error::NotFinite(Param::new("diffuse").of_light(0)),
        ),
        (g(&d6, &n5, &a6), &lights, 6, length("normals", 5)),
        (g(&d6, &n6, &a5), &lights, 6, length("albedo", 5)),
        (g(&d5, &n6, &a6), &lights, 6, length("depth", 5)),
        (
            good.with_specular(&five, &one),
            &lights,
            6,
            length("specular_amount", 5),
        ),
        (good, &lights, 5, length("out", 5)),
        (
            good.with_specular(&negative, &one),
            &lights,
            6,
            range("specular_amount", 2, -0.5, f32::MAX),
        ),
        (
            good.with_specular(&one, &huge),
            &lights,
            6,
            range("specular_power", 3, 5000.0, 4096.0),
        ),
        (
            good.with_occlusion(&five),
            &lights,
            6,
            length("occlusion", 5),
        ),
        (
            good.with_occlusion(&over),
            &lights,
            6,
            range("occlusion", 4, 1.5, 1.0),
        ),
        (GBuffer { width: 0, ..good }, &lights, 6, Error::ZeroWidth),
        (
            GBuffer { width: 4, ..good },
            &lights,
            6,
            Error::NotRectangular { len: 6, width: 4 },
        ),
    ];
    for (gb, lights, out_len, want) in cases {
        let s = scene(lights);
        let mut rgba = [[42u8; 4]; 6];
        let mut words = [42u32; 6];
        let r = tiles::shade_gbuffer(
            &s,
            &material(),
            &gb,
            ToneMap::Reinhard,
            Pixels::Rgba8 {
                pixels: &mut rgba[..out_len],
                alpha: 255,
            },
        );
        assert_eq!(r, Err(want));
        assert!(!want.to_string().is_empty());
        let level = phong::dispatch::Level::detect_or_baseline();
        let out = Pixels::Xrgb8888(&mut words[..out_len]);
        let r = tiles::shade_gbuffer_with(level, &s, &material(), &gb, ToneMap::None, out);
        assert_eq!(r, Err(want));
        assert!(rgba.iter().flatten().all(|&b| b == 42), "nothing written");
        assert!(words.iter().all(|&w| w == 42), "nothing written");
    }
    // And the good G-buffer writes every pixel (all have a surface).
    let s = scene(&lights);
    let mut rgba = [[42u8; 4]; 6];
    let out = Pixels::Rgba8 {
        pixels: &mut rgba,
        alpha: 7,
    };
    tiles::shade_gbuffer(&s, &material(), &good, ToneMap::None, out).unwrap();
    assert!(rgba.iter().all(|p| p[3] == 7));
}
