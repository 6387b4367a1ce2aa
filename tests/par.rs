//! `batch::par_shade` (feature `rayon`) is `batch::shade`, bit for bit, with the same errors.
#![cfg(feature = "rayon")]

use phong::batch;
use phong::strategies::scene;
use proptest::prelude::*;

mod common;
use common::fixtures::strategies::with_surfaces;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn par_shade_is_shade((s, b) in with_surfaces(scene(0..=8), 0..=20_000)) {
        let n = b.len();
        let vis = b.visibility_slices();
        let surf = b.surfaces(vis.as_deref());
        let scene = s.scene();
        let mut a = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        let mut p = a.clone();
        batch::shade(&scene, &s.material, &surf, a.each_mut().map(|c| &mut c[..])).unwrap();
        batch::par_shade(&scene, &s.material, &surf, p.each_mut().map(|c| &mut c[..])).unwrap();
        for c in 0..3 {
            prop_assert!(a[c].iter().zip(&p[c]).all(|(x, y)| x.to_bits() == y.to_bits()));
        }
        // Errors before any thread starts, nothing written.
        let mut short = [vec![7.0; n + 1], vec![7.0; n + 1], vec![7.0; n + 1]];
        prop_assert!(batch::par_shade(&scene, &s.material, &surf, short.each_mut().map(|c| &mut c[..])).is_err());
        prop_assert!(short.iter().flatten().all(|&x| x == 7.0));
    }
}
