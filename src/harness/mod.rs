//! Support for test harnesses, on top of everything else: proptest strategies for the crate's
//! inputs (`strategies`, feature `proptest`) and `approx` comparisons of its values (feature
//! `approx`). Neither is part of a `no_std` build.

#[cfg(feature = "approx")]
mod approx_impls;
#[cfg(feature = "proptest")]
pub mod strategies;
