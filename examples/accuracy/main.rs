//! Measures the crate's floating-point error against a plain `f64` reference, per lane type and
//! per term, and checks the documented bounds.
//!
//! `cargo run --release --example accuracy` prints a markdown report; with `--write` it also
//! replaces the block between `<!-- accuracy:begin -->` and `<!-- accuracy:end -->` in
//! `ACCURACY.md` at the repository root (creating the file if it does not exist).
//!
//! Every input is generated deterministically (xorshift64*, fixed seeds), so two runs on the same
//! build print the same numbers. The reference is computed in `f64` from the same `f32` inputs
//! the crate sees, so the figures are the crate's own error, not the error of rounding the inputs.
//!
//! Error measures, for a computed `g` and a reference `r` (per value, or per component):
//! - `rel`: `|g - r| / |r|`, over values with `|r| >= 2⁻⁶³` (the SIMD `pow` flushes results whose
//!   true value is below that to zero, by contract: no subnormal slow path);
//! - `ulps`: `|g - r| / ulp(r)`, `ulp(r)` the spacing of `f32` at `|r|`, over the same values;
//! - `abs/M`: `|g - r| / max(1, M)`, `M` the magnitude of the quantity: `|r|` for scalars and for
//!   the shade (per channel), `1` for unit vectors;
//! - `u·S` (shade only): `|g - r| / (2⁻²⁴ · S)`, `S` the sum of the magnitudes of the terms added
//!   for that channel: the unit the crate's shading bounds are stated in.

mod inputs;
mod measure;
mod report;
mod stats;

use phong::wide::{f32x4, f32x8, f32x16};
use phong_reference::fixtures::Rng;

use inputs::{Draw, vector_inputs};
use measure::{Bounds, pow_terms, shade_terms, vector_terms};
use report::{report, write};
use stats::Rows;

/// Samples per `pow` exponent (a multiple of 16, the widest lane count).
const POW_X: usize = 4096;
/// Fractional exponents tried.
const POW_FRACTIONS: usize = 256;

fn main() -> std::io::Result<()> {
    let mut rows = Rows::new();
    let mut bounds = Bounds::default();

    let mut r = Rng(0x9e37_79b9_7f4a_7c15);
    let xs: Vec<f32> = (0..POW_X)
        .map(|_| r.cosine())
        .chain([0.0, 1.0].into_iter().cycle().take(16))
        .collect();
    let fractions: Vec<f32> = (0..POW_FRACTIONS)
        .map(|_| r.uniform(0.0, 128.0))
        .filter(|n| n.fract() != 0.0)
        .collect();
    pow_terms::<f32>(&xs, &fractions, &mut rows, &mut bounds);
    pow_terms::<f32x4>(&xs, &fractions, &mut rows, &mut bounds);
    pow_terms::<f32x8>(&xs, &fractions, &mut rows, &mut bounds);
    pow_terms::<f32x16>(&xs, &fractions, &mut rows, &mut bounds);

    let inputs = vector_inputs(&mut Rng(0x2545_f491_4f6c_dd1d));
    vector_terms::<f32>(&inputs, &mut rows);
    vector_terms::<f32x4>(&inputs, &mut rows);
    vector_terms::<f32x8>(&inputs, &mut rows);
    vector_terms::<f32x16>(&inputs, &mut rows);

    shade_terms(&mut Rng(0xd1b5_4a32_d192_ed03), &mut rows, &mut bounds);

    // Group the rows by term, lane types in order within each.
    let mut order: Vec<String> = Vec::new();
    for (t, _, _) in &rows {
        if !order.contains(t) {
            order.push(t.clone());
        }
    }
    rows.sort_by_key(|(t, _, _)| order.iter().position(|o| o == t));

    let block = report(&rows, &bounds);
    print!("{block}");
    if std::env::args().any(|a| a == "--write") {
        let path = write(&block)?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}
