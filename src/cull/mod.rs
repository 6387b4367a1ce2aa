//! Light culling: where a light can contribute at all, and the tests of that region against a
//! tile's box or frustum, for tiled and clustered shading loops (a CPU G-buffer, a lightmap
//! baker, a GPU-style light list built on the CPU).
//!
//! Only what is exact is culled: a light is skipped only where its contribution is exactly
//! zero, so culling never changes a result.
//!
//! - A point light with [`crate::Attenuation::windowed`] falloff contributes nothing beyond its radius:
//!   [`reach`] gives its sphere, padded by `2⁻²⁰` relative so that the `f32` evaluation of the
//!   window (`1 - (d/r)⁴`, rounded) is zero beyond it too.
//! - Every other light (polynomial or no attenuation, directional) reaches everywhere: its
//!   factor never reaches zero, however small it gets.
//!
//! ```
//! use phong::glam::Vec3;
//! use phong::cull::{self, Reach};
//! use phong::{Attenuation, Light};
//!
//! let light = Light::point(Vec3::new(0.0, 0.0, -5.0), Vec3::ONE, Attenuation::windowed(2.0)?);
//! let Reach::Sphere { center, radius } = cull::reach(&light) else { unreachable!() };
//! // A tile's bounding box, in the same space as the light.
//! let near = cull::sphere_intersects_box(center, radius, Vec3::new(-1.0, -1.0, -4.0), Vec3::new(1.0, 1.0, -3.5));
//! let far = cull::sphere_intersects_box(center, radius, Vec3::new(-1.0, -1.0, -2.0), Vec3::new(1.0, 1.0, -1.0));
//! assert!(near && !far);
//! # Ok::<(), phong::Error>(())
//! ```

mod cone;
mod region;
mod tiles;

pub use region::{Frustum, Reach, reach, sphere_intersects_box};

pub(crate) use tiles::{LightCull, tile_box};

/// A deterministic generator of `[0, 1)` (xorshift64), for the tests of `tiles` and `cone`.
#[cfg(test)]
fn uniform(mut state: u64) -> impl FnMut() -> f32 {
    move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 40) as f32 / (1u64 << 24) as f32
    }
}
