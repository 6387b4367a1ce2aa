//! Lights: attenuations ([`AttenuationKinds`]), spot cones, and whole lights ([`LightOptions`],
//! [`light_from`]).

use std::vec::Vec;

use glam::Vec3;
use proptest::prelude::*;

use super::values::{color, exponent, float_in, position, unit_vector};
use crate::types::{Attenuation, Light, Source, Spot, SpotEdge};

/// Every kind of [`Attenuation`]: none, the lecture's clamped polynomial, GL's unclamped one
/// (`c1 >= 0.05`, so it stays bounded), from a range, windowed ([`attenuation_of`] with
/// [`AttenuationKinds::ALL`]).
pub fn attenuation() -> impl Strategy<Value = Attenuation> {
    attenuation_of(AttenuationKinds::ALL)
}

/// Spot cones: any axis, cutoff 0-90°, exponent from [`exponent`].
pub fn spot() -> impl Strategy<Value = Spot> {
    (unit_vector(), 0.0f32..=90.0, exponent())
        .prop_filter_map("valid", |(d, c, e)| Spot::from_degrees(d, c, e).ok())
}

/// Which kinds of [`Attenuation`] a strategy draws (point lights only; directional lights are
/// never attenuated). At least one must be set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AttenuationKinds {
    /// [`Attenuation::NONE`] (GL's default, `1, 0, 0`).
    pub none: bool,
    /// The lecture's clamped polynomial, [`Attenuation::new`].
    pub clamped: bool,
    /// OpenGL's unclamped polynomial, [`Attenuation::unclamped`] (`c1 >= 0.05`).
    pub unclamped: bool,
    /// From a range, [`Attenuation::for_range`].
    pub range: bool,
    /// The windowed inverse square, [`Attenuation::windowed`].
    pub windowed: bool,
}

impl AttenuationKinds {
    /// Every kind.
    pub const ALL: AttenuationKinds = AttenuationKinds {
        none: true,
        clamped: true,
        unclamped: true,
        range: true,
        windowed: true,
    };
    /// The polynomial kinds only (`1 / (c1 + c2 d + c3 d²)`, clamped or not), and none.
    pub const POLYNOMIAL: AttenuationKinds = AttenuationKinds {
        none: true,
        clamped: true,
        unclamped: true,
        range: true,
        windowed: false,
    };
    /// What OpenGL 2.1 has: none or the unclamped polynomial.
    pub const GL: AttenuationKinds = AttenuationKinds {
        none: true,
        clamped: false,
        unclamped: true,
        range: false,
        windowed: false,
    };
}

impl AttenuationKinds {
    /// No kind (a starting point for `..` updates).
    pub const NONE: AttenuationKinds = AttenuationKinds {
        none: false,
        clamped: false,
        unclamped: false,
        range: false,
        windowed: false,
    };
}

/// The attenuations of `kinds`, as [`attenuation`] draws them.
///
/// # Panics
/// If `kinds` has none set (a mistake in the harness, reported when the strategy is made).
pub fn attenuation_of(kinds: AttenuationKinds) -> BoxedStrategy<Attenuation> {
    let c = || 0.0f32..=1.0;
    let mut any: Vec<BoxedStrategy<Attenuation>> = Vec::new();
    if kinds.none {
        any.push(Just(Attenuation::NONE).boxed());
    }
    if kinds.clamped {
        any.push(
            (float_in(0.05f32..=2.0), c(), c())
                .prop_filter_map("valid", |(a, b, q)| Attenuation::new(a, b, q).ok())
                .boxed(),
        );
    }
    if kinds.unclamped {
        any.push(
            (float_in(0.05f32..=2.0), c(), c())
                .prop_filter_map("valid", |(a, b, q)| Attenuation::unclamped(a, b, q).ok())
                .boxed(),
        );
    }
    if kinds.range {
        any.push(
            (1.0f32..=4000.0)
                .prop_filter_map("valid", |r| Attenuation::for_range(r).ok())
                .boxed(),
        );
    }
    if kinds.windowed {
        any.push(
            (0.5f32..=20.0)
                .prop_filter_map("valid", |r| Attenuation::windowed(r).ok())
                .boxed(),
        );
    }
    assert!(!any.is_empty(), "AttenuationKinds: no kind is set");
    proptest::strategy::Union::new(any).boxed()
}

/// What a light strategy draws ([`light_from`]). `Default` is every kind; narrow it to what the
/// renderer under test implements, and every light drawn is one it can shade (no filtering,
/// so no rejects).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LightOptions {
    /// Point lights, in `[-4, 4]³`.
    pub point: bool,
    /// Directional lights.
    pub directional: bool,
    /// The attenuations of point lights.
    pub attenuation: AttenuationKinds,
    /// Spot cones (cutoff 0-90°, exponent from [`exponent`]) on some lights.
    pub spot: bool,
    /// Smooth spot edges on some spots (with `spot`).
    pub smooth_edge: bool,
    /// A per-light ambient color on some lights.
    pub ambient: bool,
}

impl Default for LightOptions {
    fn default() -> Self {
        LightOptions {
            point: true,
            directional: true,
            attenuation: AttenuationKinds::ALL,
            spot: true,
            smooth_edge: true,
            ambient: true,
        }
    }
}

impl LightOptions {
    /// The lights of OpenGL 2.1's fixed function: point and directional, no or unclamped
    /// attenuation, hard-edged spots, per-light ambient.
    pub const GL: LightOptions = LightOptions {
        point: true,
        directional: true,
        attenuation: AttenuationKinds::GL,
        spot: true,
        smooth_edge: false,
        ambient: true,
    };
}

/// Lights as `options` say, colors from `color`.
///
/// # Panics
/// If `options` allows neither point nor directional lights, or no attenuation.
pub fn light_from(
    options: LightOptions,
    color: impl Strategy<Value = Vec3> + Clone + 'static,
) -> BoxedStrategy<Light> {
    let mut sources: Vec<BoxedStrategy<Source>> = Vec::new();
    if options.point {
        sources.push(position(4.0).prop_map(Source::Point).boxed());
    }
    if options.directional {
        sources.push(
            unit_vector()
                .prop_map(|d| Source::Directional(d * 3.0))
                .boxed(),
        );
    }
    assert!(
        !sources.is_empty(),
        "LightOptions: neither point nor directional lights"
    );
    let source = proptest::strategy::Union::new(sources);
    let ambient = if options.ambient {
        prop_oneof![Just(Vec3::ZERO), color.clone()].boxed()
    } else {
        Just(Vec3::ZERO).boxed()
    };
    let spot = if options.spot {
        proptest::option::of(spot()).boxed()
    } else {
        Just(None).boxed()
    };
    let edge = if options.smooth_edge {
        prop_oneof![Just(None), (0.0f32..=1.0).prop_map(Some)].boxed()
    } else {
        Just(None).boxed()
    };
    (
        source,
        ambient,
        color.clone(),
        color,
        attenuation_of(options.attenuation),
        spot,
        edge,
    )
        .prop_map(
            |(source, ambient, diffuse, specular, attenuation, spot, edge)| {
                let spot_edge = match (spot, edge) {
                    // Put the inner cone a fraction `t` of the way from the cutoff to the axis,
                    // where that leaves an edge at all.
                    (Some(s), Some(t)) if s.cos_cutoff < 1.0 => {
                        let cos_inner =
                            (s.cos_cutoff + t.max(0.01) * (1.0 - s.cos_cutoff)).min(1.0);
                        if cos_inner > s.cos_cutoff {
                            SpotEdge::Smooth { cos_inner }
                        } else {
                            SpotEdge::Hard
                        }
                    }
                    _ => SpotEdge::Hard,
                };
                let light = Light {
                    ambient,
                    specular,
                    spot,
                    spot_edge,
                    ..Light::point(Vec3::ZERO, diffuse, attenuation)
                };
                Light { source, ..light }
            },
        )
        .boxed()
}

/// Lights of every kind: point lights in `[-4, 4]³` (so some are close to the surface points of
/// [`surface_point`](super::values::surface_point)) and directional lights, each with or
/// without per-light ambient, a spot cone and a smooth edge. Colors from `color`. ([`light_from`] with the default options.)
pub fn light_with(
    color: impl Strategy<Value = Vec3> + Clone + 'static,
) -> impl Strategy<Value = Light> {
    light_from(LightOptions::default(), color)
}

/// OpenGL 2.1's lights only ([`LightOptions::GL`]), colors in `[0, 1]`: for a harness checking
/// a port of the fixed-function pipeline.
pub fn gl_light() -> impl Strategy<Value = Light> {
    light_from(LightOptions::GL, color())
}

/// [`light_with`] with colors in `[0, 1]`.
pub fn light() -> impl Strategy<Value = Light> {
    light_with(color())
}
