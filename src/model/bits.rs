//! The light's kernel key ([`key`]) and the kernels' own flags ([`flags`]): which of the model's
//! terms a light needs, as bits, so that a kernel instantiated for one key has every test on them
//! resolved at compile time (the idea of Mesa's fixed-function state key).

/// What a light needs from the model, as bits: the light's kernel key (`LightPlan::key`). A
/// kernel instantiated with [`flags::FIXED`] and a light's key has every test on these bits
/// resolved at compile time; with `0` it tests them at run time. Same arithmetic either way.
pub(crate) mod key {
    /// A point light (else directional).
    pub(crate) const POINT: u32 = 1 << 0;
    /// Polynomial attenuation (point lights).
    pub(crate) const ATT_POLY: u32 = 1 << 1;
    /// Windowed attenuation (point lights).
    pub(crate) const ATT_WINDOW: u32 = 1 << 2;
    /// A spot cone (point lights: a directional light's cone factor is a constant, folded into
    /// its colors).
    pub(crate) const CONE: u32 = 1 << 3;
    /// ... with a smooth edge.
    pub(crate) const SMOOTH: u32 = 1 << 4;
    /// A per-light ambient term.
    pub(crate) const AMBIENT: u32 = 1 << 5;
    /// A specular term (light and material specular colors nonzero).
    pub(crate) const SPECULAR: u32 = 1 << 6;
    /// Phong's `R·V` (else Blinn-Phong's `N·H`).
    pub(crate) const PHONG: u32 = 1 << 7;
    /// A constant `H` (directional light, infinite viewer, Blinn-Phong).
    pub(crate) const HALF: u32 = 1 << 8;
    /// Contributes nothing.
    pub(crate) const OFF: u32 = 1 << 9;
}

/// A kernel's own flags, on its const parameter `K` beside a light's [`key`] bits (above them):
/// what the kernel may assume of its inputs.
pub(crate) mod flags {
    /// Visibility may be given (else the kernel ignores it).
    pub(crate) const VIS: u32 = 1 << 10;
    /// Back faces may have their own exponent (else the kernel assumes not).
    pub(crate) const BACK: u32 = 1 << 11;
    /// The [`super::key`] bits of `K` are the light's, fixed at compile time.
    pub(crate) const FIXED: u32 = 1 << 31;
}

/// Whether the bit set `k` has `bit`: the one test of a key or of a kernel's flags.
#[inline(always)]
pub(crate) const fn has(k: u32, bit: u32) -> bool {
    k & bit != 0
}
