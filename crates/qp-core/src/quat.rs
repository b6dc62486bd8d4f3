//! Quaternions Q = a + bi + cj + dk and the lecture's algebra on them.
//!
//! Slide "Forme d'un quaternion": a scalar a plus a pure imaginary vector V = bi + cj + dk,
//! with i² = j² = k² = ijk = −1. The product is not commutative — "cohérent avec le fait
//! que les rotations ne sont pas commutatives".

use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

use crate::util::{atan2_over, sinc};
use crate::{AxisAngle, Mat3, RotationError, Scalar, Vec3};

/// A quaternion w + xi + yj + zk, scalar first (the lecture's a + bi + cj + dk).
///
/// Unit quaternions (‖Q‖ = 1) represent rotations: cos Φ + sin Φ N is the rotation by 2Φ
/// about the unit axis N, and Q and −Q are the same rotation (the double cover).
///
/// ```
/// use qp_core::{Quat, Vec3};
/// use std::f64::consts::FRAC_PI_2;
/// let q = Quat::from_axis_angle(Vec3::Z, FRAC_PI_2).unwrap(); // quarter turn about z
/// let v = q.mul_vec3(Vec3::X);
/// assert!((v - Vec3::Y).length() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq)]
#[repr(C)]
pub struct Quat<S> {
    /// Scalar (real) part a.
    pub w: S,
    /// Coefficient b of i.
    pub x: S,
    /// Coefficient c of j.
    pub y: S,
    /// Coefficient d of k.
    pub z: S,
}

/// One of the four basis units 1, i, j, k of the quaternions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Unit {
    /// The real unit 1.
    One,
    /// The imaginary unit i (x axis).
    I,
    /// The imaginary unit j (y axis).
    J,
    /// The imaginary unit k (z axis).
    K,
}

impl Unit {
    /// The four units in table order 1, i, j, k.
    pub const ALL: [Self; 4] = [Self::One, Self::I, Self::J, Self::K];

    /// The symbol as written in the lecture: "1", "i", "j" or "k".
    #[must_use]
    pub const fn symbol(self) -> &'static str {
        match self {
            Self::One => "1",
            Self::I => "i",
            Self::J => "j",
            Self::K => "k",
        }
    }
}

/// The lecture's multiplication table: `UNIT_TABLE[r][c] = (sign, unit)` means row·column = sign·unit.
///
/// Rows and columns are in the order 1, i, j, k (as [`Unit::ALL`]); e.g. `UNIT_TABLE[1][2]`
/// is i·j = +k and `UNIT_TABLE[2][1]` is j·i = −k. It follows from i² = j² = k² = ijk = −1
/// and is checked against [`Quat`]'s product in the tests.
pub const UNIT_TABLE: [[(i8, Unit); 4]; 4] = [
    [(1, Unit::One), (1, Unit::I), (1, Unit::J), (1, Unit::K)],
    [(1, Unit::I), (-1, Unit::One), (1, Unit::K), (-1, Unit::J)],
    [(1, Unit::J), (-1, Unit::K), (-1, Unit::One), (1, Unit::I)],
    [(1, Unit::K), (1, Unit::J), (-1, Unit::I), (-1, Unit::One)],
];

impl<S: Scalar> Quat<S> {
    /// The identity rotation 1 + 0i + 0j + 0k.
    pub const IDENTITY: Self = Self::new(S::ONE, S::ZERO, S::ZERO, S::ZERO);
    /// The zero quaternion (not a rotation; it has no inverse).
    pub const ZERO: Self = Self::new(S::ZERO, S::ZERO, S::ZERO, S::ZERO);

    /// Builds w + xi + yj + zk (scalar first).
    #[inline]
    #[must_use]
    pub const fn new(w: S, x: S, y: S, z: S) -> Self {
        Self { w, x, y, z }
    }

    /// The identity rotation (same as [`Quat::IDENTITY`]).
    #[inline]
    #[must_use]
    pub const fn identity() -> Self {
        Self::IDENTITY
    }

    /// Builds a + V from the scalar part a and the vector part V (the lecture's "Q = a + V").
    #[inline]
    #[must_use]
    pub const fn from_scalar_vector(a: S, v: Vec3<S>) -> Self {
        Self::new(a, v.x, v.y, v.z)
    }

    /// The pure quaternion 0 + U that the lecture builds from a vector U to rotate it.
    #[inline]
    #[must_use]
    pub const fn pure(u: Vec3<S>) -> Self {
        Self::from_scalar_vector(S::ZERO, u)
    }

    /// A basis unit 1, i, j or k as a quaternion.
    #[must_use]
    pub const fn unit(u: Unit) -> Self {
        let (o, z) = (S::ONE, S::ZERO);
        match u {
            Unit::One => Self::new(o, z, z, z),
            Unit::I => Self::new(z, o, z, z),
            Unit::J => Self::new(z, z, o, z),
            Unit::K => Self::new(z, z, z, o),
        }
    }

    /// Builds from `[w, x, y, z]` (scalar first, as this crate, nalgebra's constructor and the lecture).
    #[inline]
    #[must_use]
    pub const fn from_wxyz(a: [S; 4]) -> Self {
        Self::new(a[0], a[1], a[2], a[3])
    }

    /// The components as `[w, x, y, z]` (scalar first).
    #[inline]
    #[must_use]
    pub const fn to_wxyz(self) -> [S; 4] {
        [self.w, self.x, self.y, self.z]
    }

    /// Builds from `[x, y, z, w]` (scalar last, as glam, scipy and GPU buffers).
    #[inline]
    #[must_use]
    pub const fn from_xyzw(a: [S; 4]) -> Self {
        Self::new(a[3], a[0], a[1], a[2])
    }

    /// The components as `[x, y, z, w]` (scalar last).
    #[inline]
    #[must_use]
    pub const fn to_xyzw(self) -> [S; 4] {
        [self.x, self.y, self.z, self.w]
    }

    /// Scalar part a.
    #[inline]
    #[must_use]
    pub const fn scalar(self) -> S {
        self.w
    }

    /// Vector part V = (b, c, d).
    #[inline]
    #[must_use]
    pub const fn vector(self) -> Vec3<S> {
        Vec3::new(self.x, self.y, self.z)
    }

    /// The rotation by `angle` radians about `axis` (right-hand rule): cos(θ/2) + sin(θ/2) N.
    ///
    /// The lecture's Q = cos Φ + sin Φ N rotates by 2Φ, hence the half angle. The axis is
    /// normalised here (it need not be unit). Angles beyond π are kept as given, so
    /// `angle = 2π` yields −1: the same rotation as the identity, the other sheet of the
    /// double cover.
    ///
    /// # Errors
    /// [`RotationError::ZeroVector`] for a zero axis, [`RotationError::NonFinite`] for a
    /// NaN/infinite axis or angle.
    ///
    /// ```
    /// use qp_core::{Quat, Vec3};
    /// let q = Quat::from_axis_angle(Vec3::new(0.0, 0.0, 2.0), std::f64::consts::PI).unwrap();
    /// assert!((q.z - 1.0).abs() < 1e-15 && q.w.abs() < 1e-15);
    /// assert!(Quat::from_axis_angle(Vec3::ZERO, 1.0).is_err());
    /// ```
    pub fn from_axis_angle(axis: Vec3<S>, angle: S) -> Result<Self, RotationError> {
        if !angle.is_finite() {
            return Err(RotationError::NonFinite);
        }
        let n = axis.normalize()?;
        let (s, c) = (angle * S::HALF).sin_cos();
        Ok(Self::from_scalar_vector(c, n * s))
    }

    /// Rotation by `angle` radians about a coordinate axis (0 = x, 1 = y, 2 = z), infallible.
    ///
    /// # Panics
    /// If `axis > 2`.
    #[must_use]
    pub fn from_axis_index(axis: usize, angle: S) -> Self {
        let (s, c) = (angle * S::HALF).sin_cos();
        let z = S::ZERO;
        match axis {
            0 => Self::new(c, s, z, z),
            1 => Self::new(c, z, s, z),
            2 => Self::new(c, z, z, s),
            _ => panic!("axis index {axis} out of range 0..3"),
        }
    }

    /// Axis and angle of the rotation, with the angle in [0, π] (see [`AxisAngle::from_quat`]).
    ///
    /// At angle 0 the axis is undefined; the convention returns +x (check
    /// [`AxisAngle::angle`] or use [`Quat::axis`] to see the undefined case explicitly).
    #[must_use]
    pub fn to_axis_angle(self) -> AxisAngle<S> {
        AxisAngle::from_quat(self)
    }

    /// The unit rotation axis N, or `None` when the rotation is the identity (axis undefined).
    #[must_use]
    pub fn axis(self) -> Option<Vec3<S>> {
        self.canonical().vector().normalize().ok()
    }

    /// Rotation angle 2Φ in radians, in [0, π] (the shorter way round); exact also near 0.
    #[must_use]
    pub fn angle(self) -> S {
        S::TWO * crate::util::atan2_nonneg(self.vector().length(), self.w.abs())
    }

    /// Hamilton product in the lecture's scalar/vector form: Q·Q′ = (aa′ − V·V′) + (aV′ + a′V + V×V′).
    ///
    /// Same result and same cost (16 mul + 12 add) as the component form used by `*`;
    /// it shows where the dot and cross products of the two vector parts appear.
    #[inline]
    #[must_use]
    pub fn mul_scalar_vector_form(self, o: Self) -> Self {
        let (a, v) = (self.w, self.vector());
        let (a2, v2) = (o.w, o.vector());
        // Slide "Si on note Q = a + V et Q′ = a′ + V′ … produits scalaire et vectoriel".
        Self::from_scalar_vector(a * a2 - v.dot(v2), v2 * a + v * a2 + v.cross(v2))
    }

    /// Conjugate Q* = a − V (slide "Conjugué d'un quaternion").
    #[inline]
    #[must_use]
    pub fn conjugate(self) -> Self {
        Self::new(self.w, -self.x, -self.y, -self.z)
    }

    /// 4D dot product a a′ + b b′ + c c′ + d d′ (its sign picks the shorter interpolation path).
    #[inline]
    #[must_use]
    pub fn dot(self, o: Self) -> S {
        self.w * o.w + self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// Squared norm ‖Q‖² = Q·Q* = a² + V² (4 mul + 3 add).
    #[inline]
    #[must_use]
    pub fn norm_squared(self) -> S {
        self.dot(self)
    }

    /// Norm ‖Q‖ = √(a² + V²).
    #[inline]
    #[must_use]
    pub fn norm(self) -> S {
        self.norm_squared().sqrt()
    }

    /// Largest absolute component (free: comparisons only).
    #[inline]
    #[must_use]
    pub fn max_abs(self) -> S {
        self.w
            .abs()
            .max(self.x.abs())
            .max(self.y.abs())
            .max(self.z.abs())
    }

    /// `true` when every component is finite.
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.w.is_finite() && self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }

    /// Inverse Q⁻¹ = Q*/‖Q‖² (slide "Inverse d'un quaternion"); for a unit quaternion it is Q*.
    ///
    /// # Errors
    /// [`RotationError::ZeroNorm`] if Q is zero (or so tiny that Q⁻¹ overflows),
    /// [`RotationError::NonFinite`] for NaN/infinite components.
    pub fn inverse(self) -> Result<Self, RotationError> {
        if !self.is_finite() {
            return Err(RotationError::NonFinite);
        }
        let n2 = self.norm_squared();
        if n2 >= S::MIN_POSITIVE && n2.is_finite() {
            return Ok(self.conjugate() / n2);
        }
        // ‖Q‖² under- or overflowed: Q⁻¹ = (Q/m)⁻¹/m with m the largest component.
        let m = self.max_abs();
        if m == S::ZERO {
            return Err(RotationError::ZeroNorm);
        }
        let q = self / m;
        let inv = q.conjugate() / q.norm_squared() / m;
        if inv.is_finite() {
            Ok(inv)
        } else {
            Err(RotationError::ZeroNorm)
        }
    }

    /// Q/‖Q‖, the unit quaternion of the same rotation.
    ///
    /// Robust for tiny and huge components (scaled by the largest component first).
    ///
    /// # Errors
    /// [`RotationError::ZeroNorm`] for the zero quaternion, [`RotationError::NonFinite`]
    /// for NaN/infinite components.
    pub fn normalize(self) -> Result<Self, RotationError> {
        if !self.is_finite() {
            return Err(RotationError::NonFinite);
        }
        let m = self.max_abs();
        if m == S::ZERO {
            return Err(RotationError::ZeroNorm);
        }
        let q = self / m;
        Ok(q / q.norm())
    }

    /// Stereographic projection of a unit quaternion to 3D from the pole −1: V/(1 + w).
    ///
    /// It maps the 3-sphere minus −1 onto all of space and circles to circles (or lines):
    /// 1 goes to the origin, the w = 0 half-turns to the unit sphere. `None` within
    /// `min_gap` of the pole (1 + w ≤ `min_gap`), where the image runs off to infinity.
    #[must_use]
    pub fn stereographic(self, min_gap: S) -> Option<Vec3<S>> {
        let d = S::ONE + self.w;
        (d > min_gap).then(|| self.vector() / d)
    }

    /// Stereographic projection from the pole −k instead: (w, x, y)/(1 + z), which keeps the
    /// identity and its rotations about z on a visible circle.
    #[must_use]
    pub fn stereographic_from_minus_k(self, min_gap: S) -> Option<Vec3<S>> {
        let d = S::ONE + self.z;
        (d > min_gap).then(|| Vec3::new(self.w, self.x, self.y) / d)
    }

    /// Canonical representative of the rotation: w > 0, or on the w = 0 great sphere the first non-zero of x, y, z positive.
    ///
    /// Q and −Q are the same rotation; this picks one so that equal rotations compare equal.
    /// [`Mat3::to_quat`] returns this form.
    #[inline]
    #[must_use]
    pub fn canonical(self) -> Self {
        let z = S::ZERO;
        let flip = self.w < z
            || (self.w == z
                && (self.x < z || (self.x == z && (self.y < z || (self.y == z && self.z < z)))));
        if flip { -self } else { self }
    }

    /// `true` when both unit quaternions are the same rotation within `tol` (Q and −Q agree).
    #[must_use]
    pub fn same_rotation(self, other: Self, tol: S) -> bool {
        (self - other).max_abs() <= tol || (self + other).max_abs() <= tol
    }

    /// Angle in radians, in [0, π], of the rotation taking `self` to `other` (both unit).
    ///
    /// Computed as 2·atan2(‖V‖, |a|) of self*·other, accurate also for tiny angles.
    #[must_use]
    pub fn angle_to(self, other: Self) -> S {
        (self.conjugate() * other).angle()
    }

    /// Rotates `v` by this unit quaternion with the fast direct formula (15 mul + 15 add).
    ///
    /// With t = 2 r×v: v′ = v + w t + r×t, the lecture's sandwich Q(0+U)Q* expanded and
    /// simplified for ‖Q‖ = 1 (r is the vector part, w the scalar part).
    #[inline]
    #[must_use]
    pub fn mul_vec3(self, v: Vec3<S>) -> Vec3<S> {
        let r = self.vector();
        let c = r.cross(v);
        let t = c + c; // 2 r×v by an addition, cheaper than three multiplications.
        v + t * self.w + r.cross(t)
    }

    /// Rotates `v` with the direct formula as usually written, v + 2r×(r×v + wv) (18 mul + 12 add).
    #[inline]
    #[must_use]
    pub fn rotate_direct(self, v: Vec3<S>) -> Vec3<S> {
        let r = self.vector();
        v + r.cross(r.cross(v) + v * self.w) * S::TWO
    }

    /// Rotates `u` literally as the lecture writes it: U′ = Q·(0 + U)·Q* (two Hamilton products, 32 mul + 24 add).
    ///
    /// For a non-unit Q this also scales by ‖Q‖² — which is what unnormalised lerp shows.
    #[inline]
    #[must_use]
    pub fn rotate_sandwich(self, u: Vec3<S>) -> Vec3<S> {
        (self * Self::pure(u) * self.conjugate()).vector()
    }

    /// Rotates every vector of `vs` in place: converts to a matrix once (12 mul + 12 add), then 9 mul + 6 add per vector.
    #[inline]
    pub fn rotate_vectors(self, vs: &mut [Vec3<S>]) {
        self.to_mat3().rotate_vectors(vs);
    }

    /// The rotation matrix of this unit quaternion (12 mul + 12 add).
    ///
    /// R = [[1 − 2(y²+z²), 2(xy − wz), 2(xz + wy)], [2(xy + wz), 1 − 2(x²+z²), 2(yz − wx)],
    /// [2(xz − wy), 2(yz + wx), 1 − 2(x²+y²)]], row-major, acting on column vectors.
    #[inline]
    #[must_use]
    pub fn to_mat3(self) -> Mat3<S> {
        let Self { w, x, y, z } = self;
        let (x2, y2, z2) = (S::TWO * x, S::TWO * y, S::TWO * z);
        let (xx, yy, zz) = (x * x2, y * y2, z * z2);
        let (xy, xz, yz) = (x * y2, x * z2, y * z2);
        let (wx, wy, wz) = (w * x2, w * y2, w * z2);
        let o = S::ONE;
        Mat3::from_rows([
            [o - (yy + zz), xy - wz, xz + wy],
            [xy + wz, o - (xx + zz), yz - wx],
            [xz - wy, yz + wx, o - (xx + yy)],
        ])
    }

    /// The matrix of U ↦ Q(0+U)Q* for any Q: ‖Q‖² times a rotation (equals [`Quat::to_mat3`] when ‖Q‖ = 1).
    #[must_use]
    pub fn sandwich_matrix(self) -> Mat3<S> {
        let Self { w, x, y, z } = self;
        let t = S::TWO;
        Mat3::from_rows([
            [
                w * w + x * x - y * y - z * z,
                t * (x * y - w * z),
                t * (x * z + w * y),
            ],
            [
                t * (x * y + w * z),
                w * w - x * x + y * y - z * z,
                t * (y * z - w * x),
            ],
            [
                t * (x * z - w * y),
                t * (y * z + w * x),
                w * w - x * x - y * y + z * z,
            ],
        ])
    }

    /// The unit quaternion of a rotation matrix (see [`Mat3::to_quat`]).
    ///
    /// Unchecked: for a matrix that is not a rotation the result is not unit and means
    /// nothing. Use it on matrices built as rotations; for typed or drifted ones use
    /// [`Quat::try_from_mat3`] (refuses) or [`Mat3::nearest_rotation`] first (repairs).
    #[inline]
    #[must_use]
    pub fn from_mat3(m: &Mat3<S>) -> Self {
        m.to_quat()
    }

    /// The unit quaternion of a matrix after checking it is a rotation within `tol` (Frobenius ‖`RᵀR` − I‖).
    ///
    /// # Errors
    /// [`RotationError::NonFinite`] for NaN/infinite entries, [`RotationError::NotARotation`]
    /// if the matrix is not orthogonal within `tol` or has a negative determinant.
    pub fn try_from_mat3(m: &Mat3<S>, tol: S) -> Result<Self, RotationError> {
        m.check_rotation(tol)?;
        Ok(m.to_quat())
    }

    /// Quaternion exponential e^(a+V) = e^a (cos‖V‖ + sin‖V‖ V/‖V‖) (series used near V = 0).
    ///
    /// For a pure quaternion 0 + Φ N it is the unit quaternion cos Φ + sin Φ N.
    #[must_use]
    pub fn exp(self) -> Self {
        let v = self.vector();
        let theta = v.length();
        let ea = self.w.exp();
        Self::from_scalar_vector(ea * theta.cos(), v * (ea * sinc(theta)))
    }

    /// Logarithm of a unit quaternion: the pure quaternion 0 + Φ N with Φ in [0, π].
    ///
    /// Inverse of [`Quat::exp`] on pure quaternions with ‖V‖ ≤ π. For −1 (Φ = π, the axis
    /// undefined) it returns π·i by convention.
    #[must_use]
    pub fn ln_unit(self) -> Self {
        let v = self.vector();
        let s = v.length();
        if s == S::ZERO {
            return if self.w < S::ZERO {
                Self::new(S::ZERO, S::PI, S::ZERO, S::ZERO)
            } else {
                Self::ZERO
            };
        }
        let k = if self.w > S::ZERO {
            atan2_over(s, self.w)
        } else {
            s.atan2(self.w) / s
        };
        Self::pure(v * k)
    }

    /// Logarithm of any non-zero quaternion: ln‖Q‖ + Φ N with Φ in [0, π].
    ///
    /// # Errors
    /// [`RotationError::ZeroNorm`] for zero, [`RotationError::NonFinite`] for NaN/infinite components.
    pub fn log(self) -> Result<Self, RotationError> {
        let u = self.normalize()?;
        // ln‖Q‖ = ln m + ln‖Q/m‖ with m the largest component: ‖Q‖ itself overflows for
        // components near the largest float and underflows near the smallest.
        let m = self.max_abs();
        let ln_norm = m.ln() + (self / m).norm().ln();
        let l = u.ln_unit();
        Ok(Self::from_scalar_vector(ln_norm, l.vector()))
    }

    /// Power Q^t of a unit quaternion, exp(t ln Q): the same axis, t times the angle.
    ///
    /// A power of the quaternion, not of its rotation: Q and −Q (one rotation) have different
    /// powers for a non-integer t (−Q's angle Φ is π minus Q's). For "t times the rotation
    /// the shorter way", take `self.canonical().powf(t)`.
    #[must_use]
    pub fn powf(self, t: S) -> Self {
        (self.ln_unit() * t).exp()
    }

    /// Spherical linear interpolation along the shorter arc (see [`crate::interp::slerp`]).
    #[inline]
    #[must_use]
    pub fn slerp(self, other: Self, t: S) -> Self {
        crate::interp::slerp(self, other, t, crate::interp::Path::Shortest)
    }

    /// Normalised linear interpolation along the shorter arc (see [`crate::interp::nlerp`]).
    #[must_use]
    pub fn nlerp(self, other: Self, t: S) -> Self {
        crate::interp::nlerp(self, other, t)
    }

    /// Converts every component to another scalar type (through `f64`).
    #[inline]
    #[must_use]
    pub fn cast<T: Scalar>(self) -> Quat<T> {
        Quat::new(
            T::from_f64(self.w.to_f64()),
            T::from_f64(self.x.to_f64()),
            T::from_f64(self.y.to_f64()),
            T::from_f64(self.z.to_f64()),
        )
    }
}

impl<S: Scalar> Mul for Quat<S> {
    type Output = Self;
    /// Hamilton product in component form (16 mul + 12 add), written as on the lecture's slide.
    #[inline]
    fn mul(self, o: Self) -> Self {
        let (a, b, c, d) = (self.w, self.x, self.y, self.z);
        let (a2, b2, c2, d2) = (o.w, o.x, o.y, o.z);
        // Q·Q′ = (aa′ − (bb′ + cc′ + dd′)) + (ab′ + ba′)i + (ac′ + ca′)j + (ad′ + da′)k
        //        + (cd′ − c′d)i + (db′ − d′b)j + (bc′ − cb′)k
        Self::new(
            a * a2 - b * b2 - c * c2 - d * d2,
            a * b2 + b * a2 + c * d2 - d * c2,
            a * c2 + c * a2 + d * b2 - b * d2,
            a * d2 + d * a2 + b * c2 - c * b2,
        )
    }
}

impl<S: Scalar> MulAssign for Quat<S> {
    #[inline]
    fn mul_assign(&mut self, o: Self) {
        *self = *self * o;
    }
}

impl<S: Scalar> Mul<Vec3<S>> for Quat<S> {
    type Output = Vec3<S>;
    /// Rotates a vector (same as [`Quat::mul_vec3`]).
    #[inline]
    fn mul(self, v: Vec3<S>) -> Vec3<S> {
        self.mul_vec3(v)
    }
}

impl<S: Scalar> Mul<S> for Quat<S> {
    type Output = Self;
    #[inline]
    fn mul(self, s: S) -> Self {
        Self::new(self.w * s, self.x * s, self.y * s, self.z * s)
    }
}

impl<S: Scalar> Div<S> for Quat<S> {
    type Output = Self;
    #[inline]
    fn div(self, s: S) -> Self {
        Self::new(self.w / s, self.x / s, self.y / s, self.z / s)
    }
}

impl<S: Scalar> Add for Quat<S> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.w + o.w, self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl<S: Scalar> AddAssign for Quat<S> {
    #[inline]
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}

impl<S: Scalar> Sub for Quat<S> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.w - o.w, self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl<S: Scalar> SubAssign for Quat<S> {
    #[inline]
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o;
    }
}

impl<S: Scalar> Neg for Quat<S> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.w, -self.x, -self.y, -self.z)
    }
}
