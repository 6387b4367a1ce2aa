//! What the tests share, from the `phong-reference` crate (`reference/`): the `f64` reference
//! model and the tolerance table (which the accuracy example and the fuzz checks use too), and
//! `fixtures` (inputs, SoA helpers and proptest strategies shared with the benches and
//! examples).

#![allow(dead_code, unused_imports)]

pub use phong_reference::*;
