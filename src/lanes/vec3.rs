//! `Vec3x<T>`: three lanes of `T`, one 3-vector per lane (structure of arrays).

use core::ops::{Add, Mul, Neg, Sub};

use glam::Vec3;

use super::lane::Lane;

/// A 3-vector per lane: `x`, `y` and `z` each hold [`Lane::LANES`] values.
///
/// `Vec3x<f32>` is one vector and converts to and from [`glam::Vec3`]; `Vec3x<wide::f32x8>` is
/// eight. Arithmetic is lane-wise IEEE, identical for every lane type (see [`crate::lanes`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vec3x<T> {
    /// The `x` components.
    pub x: T,
    /// The `y` components.
    pub y: T,
    /// The `z` components.
    pub z: T,
}

impl<T: Lane> Vec3x<T> {
    /// `(x, y, z)`.
    #[inline(always)]
    #[must_use]
    pub fn new(x: T, y: T, z: T) -> Self {
        Vec3x { x, y, z }
    }

    /// `v` in every lane.
    #[inline(always)]
    #[must_use]
    pub fn splat(v: Vec3) -> Self {
        Vec3x::new(T::splat(v.x), T::splat(v.y), T::splat(v.z))
    }

    /// Lanes from three slices (see [`Lane::load`]: short slices pad with zeros).
    #[inline(always)]
    #[must_use]
    pub fn load(src: [&[f32]; 3]) -> Self {
        Vec3x::new(T::load(src[0]), T::load(src[1]), T::load(src[2]))
    }

    /// Writes the lanes to three slices (see [`Lane::store`]).
    #[inline(always)]
    pub fn store(self, dst: [&mut [f32]; 3]) {
        let [x, y, z] = dst;
        self.x.store(x);
        self.y.store(y);
        self.z.store(z);
    }

    /// Lane `i` as a [`glam::Vec3`] (zero if `i >= LANES`).
    #[inline(always)]
    #[must_use]
    pub fn lane(self, i: usize) -> Vec3 {
        Vec3::new(self.x.lane(i), self.y.lane(i), self.z.lane(i))
    }

    /// `a·b = a.x b.x + a.y b.y + a.z b.z`, summed in that order with [`Lane::mul_add`].
    #[inline(always)]
    #[must_use]
    pub fn dot(self, b: Self) -> T {
        self.z.mul_add(b.z, self.y.mul_add(b.y, self.x * b.x))
    }

    /// `self·self`.
    #[inline(always)]
    #[must_use]
    pub fn length_squared(self) -> T {
        self.dot(self)
    }

    /// `self · s` for a lane scalar `s`.
    #[inline(always)]
    #[must_use]
    pub fn scale(self, s: T) -> Self {
        Vec3x::new(self.x * s, self.y * s, self.z * s)
    }

    /// `self · s + c`, lane-wise with [`Lane::mul_add`].
    #[inline(always)]
    #[must_use]
    pub fn scale_add(self, s: T, c: Self) -> Self {
        Vec3x::new(
            self.x.mul_add(s, c.x),
            self.y.mul_add(s, c.y),
            self.z.mul_add(s, c.z),
        )
    }

    /// Component-wise product (the lecture's per-channel `∘`).
    #[inline(always)]
    #[must_use]
    pub fn mul_elem(self, b: Self) -> Self {
        Vec3x::new(self.x * b.x, self.y * b.y, self.z * b.z)
    }

    /// `self ∘ b + c`, lane-wise with [`Lane::mul_add`].
    #[inline(always)]
    #[must_use]
    pub fn mul_elem_add(self, b: Self, c: Self) -> Self {
        Vec3x::new(
            self.x.mul_add(b.x, c.x),
            self.y.mul_add(b.y, c.y),
            self.z.mul_add(b.z, c.z),
        )
    }

    /// Lane-wise `if m { a } else { b }`.
    #[inline(always)]
    #[must_use]
    pub fn select(m: T::Mask, a: Self, b: Self) -> Self {
        Vec3x::new(
            T::select(m, a.x, b.x),
            T::select(m, a.y, b.y),
            T::select(m, a.z, b.z),
        )
    }
}

impl<T: Lane> Add for Vec3x<T> {
    type Output = Self;
    #[inline(always)]
    fn add(self, b: Self) -> Self {
        Vec3x::new(self.x + b.x, self.y + b.y, self.z + b.z)
    }
}

impl<T: Lane> Sub for Vec3x<T> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, b: Self) -> Self {
        Vec3x::new(self.x - b.x, self.y - b.y, self.z - b.z)
    }
}

impl<T: Lane> Neg for Vec3x<T> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Vec3x::new(-self.x, -self.y, -self.z)
    }
}

impl<T: Lane> Mul<T> for Vec3x<T> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, s: T) -> Self {
        self.scale(s)
    }
}

impl From<Vec3> for Vec3x<f32> {
    #[inline(always)]
    fn from(v: Vec3) -> Self {
        Vec3x::new(v.x, v.y, v.z)
    }
}

impl From<Vec3x<f32>> for Vec3 {
    #[inline(always)]
    fn from(v: Vec3x<f32>) -> Self {
        Vec3::new(v.x, v.y, v.z)
    }
}
