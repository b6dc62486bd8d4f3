//! Axis–angle (4 numbers) and rotation vector (3 numbers) representations.
//!
//! Slide "Coût mémoire": axis and angle take 4 numbers, or 3 when the axis is multiplied
//! by the angle — "néanmoins, avant de l'utiliser, il faut récupérer le vecteur unitaire et
//! l'angle en renormalisant", which is what [`RotationVector::to_axis_angle`] pays for.

use crate::util::{atan2_over, sinc};
use crate::{Mat3, Quat, RotationError, Scalar, Vec3};

/// A rotation by `angle` radians about the unit vector `axis` (right-hand rule).
///
/// Values made by [`AxisAngle::from_quat`] have the angle in [0, π]; at angle 0 the axis
/// is undefined and set to +x by convention ([`AxisAngle::is_identity`] tells the case).
///
/// ```
/// use qp_core::{AxisAngle, Vec3};
/// let r = AxisAngle::new(Vec3::new(0.0, 0.0, 3.0), std::f64::consts::FRAC_PI_2).unwrap();
/// let v = r.rotate_rodrigues(Vec3::X);
/// assert!((v - Vec3::Y).length() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq)]
#[repr(C)]
pub struct AxisAngle<S> {
    /// Unit rotation axis N.
    pub axis: Vec3<S>,
    /// Rotation angle θ in radians.
    pub angle: S,
}

impl<S: Scalar> AxisAngle<S> {
    /// Builds from any non-zero finite axis (normalised here) and a finite angle in radians.
    ///
    /// # Errors
    /// [`RotationError::ZeroVector`] or [`RotationError::NonFinite`].
    pub fn new(axis: Vec3<S>, angle: S) -> Result<Self, RotationError> {
        if !angle.is_finite() {
            return Err(RotationError::NonFinite);
        }
        Ok(Self {
            axis: axis.normalize()?,
            angle,
        })
    }

    /// Axis and angle of a (not necessarily unit, non-zero) quaternion, angle in [0, π].
    ///
    /// Uses the canonical sign (w ≥ 0), then θ = 2·atan2(‖V‖, w) and N = V/‖V‖, which is
    /// accurate for tiny angles too. For the identity (V = 0) the axis is +x and θ = 0.
    #[must_use]
    pub fn from_quat(q: Quat<S>) -> Self {
        let q = q.canonical();
        let v = q.vector();
        match v.normalize() {
            Ok(n) => Self {
                axis: n,
                // v·n = ‖V‖ without under/overflow for tiny or huge components.
                angle: S::TWO * v.dot(n).atan2(q.w),
            },
            Err(_) => Self {
                axis: Vec3::X,
                angle: S::ZERO,
            },
        }
    }

    /// The axis and angle a quaternion writes, its sign kept (not necessarily unit, non-zero):
    /// θ = 2·atan2(‖V‖, w) in [0, 2π] and N = V/‖V‖, so −Q gives (−N, 2π − θ), the same
    /// rotation written the other way. The axis is `None` when V = 0 (θ is then 0 or 2π).
    #[must_use]
    pub fn as_written(q: Quat<S>) -> (Option<Vec3<S>>, S) {
        let v = q.vector();
        match v.normalize() {
            Ok(n) => (Some(n), S::TWO * v.dot(n).atan2(q.w)),
            Err(_) if q.w < S::ZERO => (None, S::TWO * S::PI),
            Err(_) => (None, S::ZERO),
        }
    }

    /// `true` when the angle is zero, i.e. the axis carries no information.
    #[must_use]
    pub fn is_identity(&self) -> bool {
        self.angle == S::ZERO
    }

    /// The unit quaternion cos(θ/2) + sin(θ/2) N.
    #[must_use]
    pub fn to_quat(&self) -> Quat<S> {
        let (s, c) = (self.angle * S::HALF).sin_cos();
        Quat::from_scalar_vector(c, self.axis * s)
    }

    /// The rotation vector θN (3 numbers).
    #[must_use]
    pub fn to_rotation_vector(&self) -> RotationVector<S> {
        RotationVector::new(self.axis * self.angle)
    }

    /// Rodrigues' matrix R = cos θ I + sin θ \[N\]ₓ + (1 − cos θ) N Nᵀ, products shared (12 mul + 10 add + 2 sin/cos).
    ///
    /// Shares t·x, t·y, t·z (t = 1 − cos θ) between the diagonal and the off-diagonal
    /// terms: two multiplications fewer than [`AxisAngle::to_mat3_textbook`].
    #[must_use]
    pub fn to_mat3(&self) -> Mat3<S> {
        let Vec3 { x, y, z } = self.axis;
        let (s, c) = self.angle.sin_cos();
        let t = S::ONE - c;
        let (tx, ty, tz) = (t * x, t * y, t * z);
        let (txx, tyy, tzz) = (tx * x, ty * y, tz * z);
        let (txy, txz, tyz) = (tx * y, tx * z, ty * z);
        let (sx, sy, sz) = (s * x, s * y, s * z);
        Mat3::from_rows([
            [txx + c, txy - sz, txz + sy],
            [txy + sz, tyy + c, tyz - sx],
            [txz - sy, tyz + sx, tzz + c],
        ])
    }

    /// Rodrigues' matrix as usually tabulated, diagonal c + x²(1 − c) (14 mul + 10 add + 2 sin/cos).
    ///
    /// The textbook entries R₀₀ = c + x²(1 − c), R₀₁ = xy(1 − c) − z s, … with only the
    /// obvious common subexpressions (t = 1 − c, tx = t x, ty = t y) shared. This is the
    /// conversion behind the lecture's "Axe et angle: 23 + 16 + 2 sin/cos = 41" row.
    #[must_use]
    pub fn to_mat3_textbook(&self) -> Mat3<S> {
        let Vec3 { x, y, z } = self.axis;
        let (s, c) = self.angle.sin_cos();
        let t = S::ONE - c;
        let (tx, ty) = (t * x, t * y);
        let (txy, txz, tyz) = (tx * y, tx * z, ty * z);
        let (sx, sy, sz) = (s * x, s * y, s * z);
        Mat3::from_rows([
            [c + x * x * t, txy - sz, txz + sy],
            [txy + sz, c + y * y * t, tyz - sx],
            [txz - sy, tyz + sx, c + z * z * t],
        ])
    }

    /// Rotates `v` through the textbook matrix (23 mul + 16 add + 2 sin/cos: the lecture's axis–angle row).
    #[must_use]
    pub fn rotate_textbook(&self, v: Vec3<S>) -> Vec3<S> {
        self.to_mat3_textbook().mul_vec3(v)
    }

    /// Rotates `v` through the shared-product matrix (21 mul + 16 add + 2 sin/cos).
    #[must_use]
    pub fn rotate_via_matrix(&self, v: Vec3<S>) -> Vec3<S> {
        self.to_mat3().mul_vec3(v)
    }

    /// Rotates `v` by Rodrigues' vector formula v cos θ + (N×v) sin θ + N (N·v)(1 − cos θ) (19 mul + 12 add + 2 sin/cos).
    #[must_use]
    pub fn rotate_rodrigues(&self, v: Vec3<S>) -> Vec3<S> {
        let n = self.axis;
        let (s, c) = self.angle.sin_cos();
        v * c + n.cross(v) * s + n * (n.dot(v) * (S::ONE - c))
    }
}

/// A rotation vector θN: axis times angle in radians, 3 numbers (the logarithm of the quaternion, doubled).
///
/// ```
/// use qp_core::{RotationVector, Vec3};
/// let r = RotationVector::new(Vec3::new(0.0, 1e-9, 0.0)); // tiny angles are exact
/// let q = r.to_quat();
/// assert!((RotationVector::from_quat(q).v - r.v).length() < 1e-24);
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq)]
#[repr(C)]
pub struct RotationVector<S> {
    /// The vector θN (radians along the unit axis N).
    pub v: Vec3<S>,
}

impl<S: Scalar> RotationVector<S> {
    /// Wraps the vector θN.
    #[must_use]
    pub const fn new(v: Vec3<S>) -> Self {
        Self { v }
    }

    /// The rotation vector of a unit quaternion, with angle in [0, π] (canonical sign).
    ///
    /// θN = 2·atan2(‖V‖, w)·V/‖V‖, with the series of atan(r)/r when ‖V‖ is tiny.
    #[must_use]
    pub fn from_quat(q: Quat<S>) -> Self {
        let q = q.canonical();
        let v = q.vector();
        let s = v.length();
        if s == S::ZERO {
            return Self::new(Vec3::ZERO);
        }
        Self::new(v * (S::TWO * atan2_over(s, q.w)))
    }

    /// The unit quaternion cos(θ/2) + sin(θ/2) N = cos(θ/2) + (sin(θ/2)/θ)·θN, with a series near θ = 0.
    ///
    /// Finite input always gives a finite unit quaternion, even for huge angles.
    #[must_use]
    pub fn to_quat(&self) -> Quat<S> {
        // ‖θN‖ without overflow for huge components (v·(v/‖v‖)); NaN input stays NaN.
        let theta = match self.v.normalize() {
            Ok(n) => self.v.dot(n),
            Err(_) if self.v.is_finite() => S::ZERO,
            Err(_) => self.v.length(),
        };
        let h = theta * S::HALF;
        Quat::from_scalar_vector(h.cos(), self.v * (S::HALF * sinc(h)))
    }

    /// The angle θ = ‖θN‖ in radians.
    #[must_use]
    pub fn angle(&self) -> S {
        self.v.length()
    }

    /// Recovers axis and angle by renormalising (the extra cost the lecture warns about); +x at θ = 0.
    #[must_use]
    pub fn to_axis_angle(&self) -> AxisAngle<S> {
        match self.v.normalize() {
            Ok(n) => AxisAngle {
                axis: n,
                angle: self.v.dot(n),
            },
            Err(_) => AxisAngle {
                axis: Vec3::X,
                angle: S::ZERO,
            },
        }
    }
}
