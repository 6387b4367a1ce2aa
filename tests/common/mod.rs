//! The `f64` reference model and the tolerance table, from the `phong-reference` crate
//! (`reference/`), which the accuracy example and the fuzz checks share.

#![allow(dead_code, unused_imports)]

pub use phong_reference::*;
