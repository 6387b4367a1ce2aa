//! Compile-time specialization per kind of light: the list of light keys that get a kernel of
//! their own ([`specialized!`]), and [`light_kernel`], one light through the kernel specialized
//! for its key where there is one. `crate::batch` and [`crate::Shader`] share both.

use super::prepare::{LightPlan, Prepared};
use super::terms::{At, Sums, add_light};
use crate::lanes::{COMPACT, Lane};

/// Calls the macro `$m` with the light keys that get a kernel of their own (the common kinds of
/// light), so that the per-light and the uniform dispatch specialize the same list.
macro_rules! specialized {
    ($m:ident) => {
        $m!(
            POINT | ATT_POLY | SPECULAR,
            POINT | ATT_WINDOW | SPECULAR,
            POINT | SPECULAR,
            POINT | ATT_POLY | SPECULAR | PHONG,
            POINT | ATT_POLY,
            SPECULAR,
            SPECULAR | HALF
        )
    };
}

pub(crate) use specialized;

/// One light for one lane group, through the kernel specialized for the light's key where
/// there is one (the common kinds of light; any other goes through the kernel that tests the key
/// at run time). A branch per light and group, always the same way for the same light.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn light_kernel<L: Lane>(
    pre: &Prepared,
    light: &LightPlan,
    p: &At<L>,
    vis: Option<L>,
    sums: &mut Sums<L>,
) {
    if COMPACT {
        add_light::<L, 0>(pre, light, p, vis, sums);
    } else {
        use super::bits::{flags::*, key::*};
        macro_rules! fixed {
            ($($k:expr),*) => {
                match light.key {
                    $( x if x == $k => add_light::<L, { FIXED | VIS | BACK | $k }>(pre, light, p, vis, sums), )*
                    _ => add_light::<L, 0>(pre, light, p, vis, sums),
                }
            };
        }
        specialized!(fixed)
    }
}
