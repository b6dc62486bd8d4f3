//! 3D and 2D vectors: the "vector part" V of a quaternion and the things rotations act on.

use core::ops::{Add, AddAssign, Div, Index, Mul, Neg, Sub, SubAssign};

use crate::{Counted, RotationError, Scalar};

/// A 3D vector (x, y, z), e.g. a point, an axis or the vector part of a quaternion.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
#[repr(C)]
pub struct Vec3<S> {
    /// First coordinate.
    pub x: S,
    /// Second coordinate.
    pub y: S,
    /// Third coordinate.
    pub z: S,
}

impl<S: Scalar> Vec3<S> {
    /// The zero vector.
    pub const ZERO: Self = Self::new(S::ZERO, S::ZERO, S::ZERO);
    /// Unit vector along x (the quaternion unit i).
    pub const X: Self = Self::new(S::ONE, S::ZERO, S::ZERO);
    /// Unit vector along y (the quaternion unit j).
    pub const Y: Self = Self::new(S::ZERO, S::ONE, S::ZERO);
    /// Unit vector along z (the quaternion unit k).
    pub const Z: Self = Self::new(S::ZERO, S::ZERO, S::ONE);

    /// Builds a vector from its coordinates.
    #[inline]
    #[must_use]
    pub const fn new(x: S, y: S, z: S) -> Self {
        Self { x, y, z }
    }

    /// Builds a vector from `[x, y, z]`.
    #[inline]
    #[must_use]
    pub const fn from_array(a: [S; 3]) -> Self {
        Self::new(a[0], a[1], a[2])
    }

    /// The coordinates as `[x, y, z]`.
    #[inline]
    #[must_use]
    pub const fn to_array(self) -> [S; 3] {
        [self.x, self.y, self.z]
    }

    /// Dot product U·V = ux vx + uy vy + uz vz (3 mul + 2 add).
    #[inline]
    #[must_use]
    pub fn dot(self, o: Self) -> S {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// Cross product U×V (6 mul + 3 add), the vector part of the quaternion product of two pure quaternions.
    #[inline]
    #[must_use]
    pub fn cross(self, o: Self) -> Self {
        Self::new(
            self.y * o.z - self.z * o.y,
            self.z * o.x - self.x * o.z,
            self.x * o.y - self.y * o.x,
        )
    }

    /// Squared Euclidean length ‖V‖² (3 mul + 2 add).
    #[inline]
    #[must_use]
    pub fn length_squared(self) -> S {
        self.dot(self)
    }

    /// Euclidean length ‖V‖ (may overflow to infinity for components beyond ~1e154 in f64).
    #[inline]
    #[must_use]
    pub fn length(self) -> S {
        self.length_squared().sqrt()
    }

    /// Largest absolute coordinate (free: comparisons only).
    #[inline]
    #[must_use]
    pub fn max_abs(self) -> S {
        self.x.abs().max(self.y.abs()).max(self.z.abs())
    }

    /// `true` when every coordinate is finite.
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }

    /// The unit vector with the same direction.
    ///
    /// Robust for tiny and huge inputs: the vector is first divided by its largest
    /// coordinate, so `length²` neither underflows nor overflows.
    ///
    /// # Errors
    /// [`RotationError::NonFinite`] if a coordinate is NaN or infinite,
    /// [`RotationError::ZeroVector`] if the vector is zero.
    pub fn normalize(self) -> Result<Self, RotationError> {
        if !self.is_finite() {
            return Err(RotationError::NonFinite);
        }
        let m = self.max_abs();
        if m == S::ZERO {
            return Err(RotationError::ZeroVector);
        }
        let v = self / m;
        Ok(v / v.length())
    }

    /// V/‖V‖ computed directly, or `fallback` when V is zero or not finite: for well-scaled
    /// vectors such as graphics directions, where [`Self::normalize`]'s rescaling is not needed.
    #[must_use]
    pub fn normalize_or(self, fallback: Self) -> Self {
        let len = self.length();
        if len > S::ZERO && len.is_finite() {
            self / len
        } else {
            fallback
        }
    }

    /// Component-wise linear interpolation (1 − t)·self + t·other.
    #[inline]
    #[must_use]
    pub fn lerp(self, other: Self, t: S) -> Self {
        self * (S::ONE - t) + other * t
    }

    /// Angle between two non-zero vectors in radians, in [0, π] (accurate also for tiny angles).
    #[must_use]
    pub fn angle_between(self, other: Self) -> S {
        self.cross(other).length().atan2(self.dot(other))
    }

    /// Converts every coordinate to another scalar type (through `f64`).
    #[inline]
    #[must_use]
    pub fn cast<T: Scalar>(self) -> Vec3<T> {
        Vec3::new(
            T::from_f64(self.x.to_f64()),
            T::from_f64(self.y.to_f64()),
            T::from_f64(self.z.to_f64()),
        )
    }

    /// Largest absolute coordinate difference to `other`.
    #[must_use]
    pub fn max_abs_diff(self, other: Self) -> S {
        (self - other).max_abs()
    }
}

impl<S: Scalar> Add for Vec3<S> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl<S: Scalar> AddAssign for Vec3<S> {
    #[inline]
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}

impl<S: Scalar> Sub for Vec3<S> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl<S: Scalar> SubAssign for Vec3<S> {
    #[inline]
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o;
    }
}

impl<S: Scalar> Mul<S> for Vec3<S> {
    type Output = Self;
    #[inline]
    fn mul(self, s: S) -> Self {
        Self::new(self.x * s, self.y * s, self.z * s)
    }
}

impl<S: Scalar> Div<S> for Vec3<S> {
    type Output = Self;
    #[inline]
    fn div(self, s: S) -> Self {
        Self::new(self.x / s, self.y / s, self.z / s)
    }
}

impl<S: Scalar> Neg for Vec3<S> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y, -self.z)
    }
}

impl<S> Index<usize> for Vec3<S> {
    type Output = S;
    /// Coordinate by index: 0 → x, 1 → y, 2 → z.
    ///
    /// # Panics
    /// If `i > 2`.
    fn index(&self, i: usize) -> &S {
        match i {
            0 => &self.x,
            1 => &self.y,
            2 => &self.z,
            _ => panic!("Vec3 index {i} out of range 0..3"),
        }
    }
}

macro_rules! scalar_times_vec {
    ($($t:ty),*) => {$(
        impl Mul<Vec3<$t>> for $t {
            type Output = Vec3<$t>;
            #[inline]
            fn mul(self, v: Vec3<$t>) -> Vec3<$t> {
                v * self
            }
        }
        impl Mul<Vec2<$t>> for $t {
            type Output = Vec2<$t>;
            #[inline]
            fn mul(self, v: Vec2<$t>) -> Vec2<$t> {
                v * self
            }
        }
    )*};
}
scalar_times_vec!(f32, f64, Counted);

/// A 2D vector (x, y): what the lecture's unit complex numbers rotate.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
#[repr(C)]
pub struct Vec2<S> {
    /// First coordinate.
    pub x: S,
    /// Second coordinate.
    pub y: S,
}

impl<S: Scalar> Vec2<S> {
    /// Builds a vector from its coordinates.
    #[inline]
    #[must_use]
    pub const fn new(x: S, y: S) -> Self {
        Self { x, y }
    }

    /// Dot product (2 mul + 1 add).
    #[inline]
    #[must_use]
    pub fn dot(self, o: Self) -> S {
        self.x * o.x + self.y * o.y
    }

    /// Euclidean length.
    #[inline]
    #[must_use]
    pub fn length(self) -> S {
        self.dot(self).sqrt()
    }
}

impl<S: Scalar> Add for Vec2<S> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y)
    }
}

impl<S: Scalar> Sub for Vec2<S> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y)
    }
}

impl<S: Scalar> Mul<S> for Vec2<S> {
    type Output = Self;
    #[inline]
    fn mul(self, s: S) -> Self {
        Self::new(self.x * s, self.y * s)
    }
}

impl<S: Scalar> Neg for Vec2<S> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y)
    }
}
