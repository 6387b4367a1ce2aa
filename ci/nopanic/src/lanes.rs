//! The lane types: every method of the `Lane` trait, `Vec3x`, the lane-wise geometry and
//! `phong::pow`, for one lane type at a time.

use core::hint::black_box;

use phong::glam::Vec3;
use phong::pow::{self, Exponent};
use phong::{Lane, Vec3x};

use crate::inputs::{f, sink, v};

/// Every method of the lane trait, `Vec3x`, the lane-wise geometry and `phong::pow` for `L`.
pub fn lanes<L: Lane>() {
    let buf = black_box([0.5f32; 32]);
    let src: &[f32] = black_box(&buf[..]);
    let a = L::load(src);
    let b = L::load(src.get(3..).unwrap_or(&[]));
    let c = L::splat(f(0.25));
    let mut out = [0.0f32; 32];
    let dst: &mut [f32] = black_box(&mut out[..]);
    a.store(dst);
    sink(a.lane(black_box(2)));
    sink(a.mul_add(b, c));
    sink((a.max(b), a.min(b), a.sqrt()));
    let m = L::and(a.gt(b), L::not(a.ge(c)));
    sink(L::any(L::and(m, a.eq(c))));
    sink(L::select(m, a, b));
    let e = Exponent::new(f(7.0));
    let g = Exponent::new(f(7.3));
    sink((a.pow(&e), a.pow_sq(&g)));
    sink((
        pow::pow(a, &e),
        pow::pow(a, &g),
        pow::pow_sq(a, &e),
        pow::pow_sq(a, &g),
    ));

    let p = Vec3x::<L>::load([src, src, black_box(&buf[1..])]);
    let q = Vec3x::new(a, b, c);
    let s = Vec3x::<L>::splat(v(0.0, 0.0, 1.0));
    sink((p.dot(q), p.length_squared(), p.scale(a), p.scale_add(b, q)));
    sink((p.mul_elem(q), p.mul_elem_add(q, s), Vec3x::select(m, p, q)));
    sink((p.normalize_robust(), p + q, p - q, -p, p * a));
    sink((
        p.lane(black_box(1)),
        Vec3x::reflect(p, s),
        Vec3x::half_vector(p, s),
    ));
    sink(Vec3x::lambert(s, p));
    sink((
        Vec3x::phong_specular(p, s, &e),
        Vec3x::blinn_phong_specular(p, s, &g),
    ));
    let mut o = [[0.0f32; 17]; 3];
    let [ox, oy, oz] = &mut o;
    p.store([
        black_box(&mut ox[..]),
        black_box(&mut oy[..]),
        black_box(&mut oz[..]),
    ]);
    sink(o);
    let one: Vec3 = Vec3x::<f32>::from(v(1.0, 2.0, 3.0)).into();
    sink(one);
}
