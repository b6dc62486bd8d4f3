//! 3×3 matrices, row-major: the rotation-matrix representation (9 numbers).

use core::ops::{Add, Mul, Sub};

use crate::{Quat, RotationError, Scalar, Vec3};

/// A 3×3 matrix stored row-major, `m[row][col]`, acting on column vectors (v′ = M v).
///
/// A rotation matrix is orthogonal (`RᵀR` = I) with determinant +1. The lecture's memory
/// table: 9 numbers, against 4 for a quaternion.
///
/// ```
/// use qp_core::{Mat3, Quat, Vec3};
/// let q = Quat::from_axis_angle(Vec3::new(1.0, 2.0, 3.0), 0.7).unwrap();
/// let m = q.to_mat3();
/// let v = Vec3::new(0.3, -1.0, 2.0);
/// assert!((m.mul_vec3(v) - q.mul_vec3(v)).length() < 1e-15);
/// assert!(m.to_quat().same_rotation(q, 1e-15));
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq)]
#[repr(C)]
pub struct Mat3<S> {
    /// Entries by row then column: `m[row][col]`.
    pub m: [[S; 3]; 3],
}

impl<S: Scalar> Mat3<S> {
    /// The identity matrix.
    pub const IDENTITY: Self = Self::from_rows([
        [S::ONE, S::ZERO, S::ZERO],
        [S::ZERO, S::ONE, S::ZERO],
        [S::ZERO, S::ZERO, S::ONE],
    ]);
    /// The zero matrix.
    pub const ZERO: Self = Self::from_rows([[S::ZERO; 3]; 3]);

    /// Builds from rows: `rows[r][c]` is the entry at row r, column c.
    #[inline]
    #[must_use]
    pub const fn from_rows(rows: [[S; 3]; 3]) -> Self {
        Self { m: rows }
    }

    /// Builds from three column vectors (the images of x, y, z for a rotation).
    #[inline]
    #[must_use]
    pub const fn from_cols(c0: Vec3<S>, c1: Vec3<S>, c2: Vec3<S>) -> Self {
        Self::from_rows([[c0.x, c1.x, c2.x], [c0.y, c1.y, c2.y], [c0.z, c1.z, c2.z]])
    }

    /// The identity matrix (same as [`Mat3::IDENTITY`]).
    #[inline]
    #[must_use]
    pub const fn identity() -> Self {
        Self::IDENTITY
    }

    /// Row `r` as a vector.
    ///
    /// # Panics
    /// If `r > 2`.
    #[inline]
    #[must_use]
    pub const fn row(&self, r: usize) -> Vec3<S> {
        Vec3::new(self.m[r][0], self.m[r][1], self.m[r][2])
    }

    /// Column `c` as a vector.
    ///
    /// # Panics
    /// If `c > 2`.
    #[inline]
    #[must_use]
    pub const fn col(&self, c: usize) -> Vec3<S> {
        Vec3::new(self.m[0][c], self.m[1][c], self.m[2][c])
    }

    /// Matrix–vector product M v (9 mul + 6 add, the lecture's cheapest way to rotate a vector).
    #[inline]
    #[must_use]
    pub fn mul_vec3(&self, v: Vec3<S>) -> Vec3<S> {
        let m = &self.m;
        Vec3::new(
            m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z,
        )
    }

    /// Rotates every vector of `vs` in place (9 mul + 6 add each).
    #[inline]
    pub fn rotate_vectors(&self, vs: &mut [Vec3<S>]) {
        let m = *self;
        for v in vs {
            *v = m.mul_vec3(*v);
        }
    }

    /// Transpose Mᵀ (the inverse of a rotation matrix).
    #[inline]
    #[must_use]
    pub fn transpose(&self) -> Self {
        let m = &self.m;
        Self::from_rows([
            [m[0][0], m[1][0], m[2][0]],
            [m[0][1], m[1][1], m[2][1]],
            [m[0][2], m[1][2], m[2][2]],
        ])
    }

    /// Trace m00 + m11 + m22 (for a rotation by θ it is 1 + 2 cos θ).
    #[inline]
    #[must_use]
    pub fn trace(&self) -> S {
        self.m[0][0] + self.m[1][1] + self.m[2][2]
    }

    /// Determinant (+1 for a rotation, −1 for a reflection).
    #[must_use]
    pub fn determinant(&self) -> S {
        self.row(0).dot(self.row(1).cross(self.row(2)))
    }

    /// `true` when every entry is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.m.iter().flatten().all(|e| e.is_finite())
    }

    /// Largest absolute entry difference to `other`.
    #[must_use]
    pub fn max_abs_diff(&self, other: &Self) -> S {
        let mut d = S::ZERO;
        for r in 0..3 {
            for c in 0..3 {
                d = d.max((self.m[r][c] - other.m[r][c]).abs());
            }
        }
        d
    }

    /// Frobenius norm √(Σ mᵢⱼ²).
    #[must_use]
    pub fn frobenius_norm(&self) -> S {
        let mut s = S::ZERO;
        for e in self.m.iter().flatten() {
            s += *e * *e;
        }
        s.sqrt()
    }

    /// Orthogonality error ‖`MᵀM` − I‖ (Frobenius); 0 for an exact rotation.
    #[must_use]
    pub fn orthogonality_error(&self) -> S {
        (self.transpose() * *self - Self::IDENTITY).frobenius_norm()
    }

    /// Checks that the matrix is a rotation: finite, ‖`MᵀM` − I‖ ≤ `tol` and det > 0.
    ///
    /// # Errors
    /// [`RotationError::NonFinite`] or [`RotationError::NotARotation`].
    pub fn check_rotation(&self, tol: S) -> Result<(), RotationError> {
        if !self.is_finite() {
            return Err(RotationError::NonFinite);
        }
        let e = self.orthogonality_error();
        let d = self.determinant();
        if e > tol || d <= S::ZERO {
            return Err(RotationError::NotARotation {
                orthogonality_error: e.to_f64(),
                determinant: d.to_f64(),
            });
        }
        Ok(())
    }

    /// The lecture's route from a rotation matrix to its quaternion, step by step: w =
    /// √(1 + tr R)/2, then (x, y, z) = (R₃₂ − R₂₃, R₁₃ − R₃₁, R₂₁ − R₁₂)/(4w). Returns
    /// (w, (x, y, z)), or `None` when w is not above `min_w`: near a half-turn the division
    /// loses the axis (then [`Mat3::to_quat`] takes another diagonal).
    #[must_use]
    pub fn quat_by_trace(&self, min_w: S) -> Option<(S, Vec3<S>)> {
        let m = &self.m;
        let w = (S::ONE + self.trace()).max(S::ZERO).sqrt() * S::HALF;
        (w > min_w).then(|| {
            let k = S::ONE / (S::from_f64(4.0) * w);
            (
                w,
                Vec3::new(
                    (m[2][1] - m[1][2]) * k,
                    (m[0][2] - m[2][0]) * k,
                    (m[1][0] - m[0][1]) * k,
                ),
            )
        })
    }

    /// The unit quaternion of a rotation matrix, in canonical form (w ≥ 0, see [`Quat::canonical`]).
    ///
    /// Shepperd's method: of 4w² = 1 + tr, 4x² = 1 + 2m₀₀ − tr, … it takes the square root
    /// of the largest (so the divisor is never small, whatever the sign of the trace) and
    /// gets the other three components from sums and differences of the off-diagonal
    /// entries. For a rotation matrix the result is unit up to rounding; a drifted matrix
    /// gives a nearly unit quaternion (call [`Quat::normalize`]).
    #[inline]
    #[must_use]
    pub fn to_quat(&self) -> Quat<S> {
        let m = &self.m;
        let (m00, m11, m22) = (m[0][0], m[1][1], m[2][2]);
        let tr = m00 + m11 + m22;
        // One reciprocal, then multiplications: s = 4·(largest component), 1/s shared.
        let q = if tr >= m00 && tr >= m11 && tr >= m22 {
            let r = (S::ONE + tr).sqrt(); // r = 2w
            let inv = S::HALF / r; // 1/(4w)
            Quat::new(
                r * S::HALF,
                (m[2][1] - m[1][2]) * inv,
                (m[0][2] - m[2][0]) * inv,
                (m[1][0] - m[0][1]) * inv,
            )
        } else if m00 >= m11 && m00 >= m22 {
            let r = (S::ONE + m00 - m11 - m22).sqrt(); // r = 2|x|
            let inv = S::HALF / r;
            Quat::new(
                (m[2][1] - m[1][2]) * inv,
                r * S::HALF,
                (m[0][1] + m[1][0]) * inv,
                (m[0][2] + m[2][0]) * inv,
            )
        } else if m11 >= m22 {
            let r = (S::ONE + m11 - m00 - m22).sqrt(); // r = 2|y|
            let inv = S::HALF / r;
            Quat::new(
                (m[0][2] - m[2][0]) * inv,
                (m[0][1] + m[1][0]) * inv,
                r * S::HALF,
                (m[1][2] + m[2][1]) * inv,
            )
        } else {
            let r = (S::ONE + m22 - m00 - m11).sqrt(); // r = 2|z|
            let inv = S::HALF / r;
            Quat::new(
                (m[1][0] - m[0][1]) * inv,
                (m[0][2] + m[2][0]) * inv,
                (m[1][2] + m[2][1]) * inv,
                r * S::HALF,
            )
        };
        // Canonical sign: a select rather than a branch in the common case w ≠ 0.
        let q = if q.w < S::ZERO { -q } else { q };
        if q.w == S::ZERO {
            return q.canonical();
        }
        q
    }

    /// Rotation by `angle` radians about a coordinate axis (0 = x, 1 = y, 2 = z).
    ///
    /// # Panics
    /// If `axis > 2`.
    #[must_use]
    pub fn from_axis_index(axis: usize, angle: S) -> Self {
        let (s, c) = angle.sin_cos();
        let (o, z) = (S::ONE, S::ZERO);
        match axis {
            0 => Self::from_rows([[o, z, z], [z, c, -s], [z, s, c]]),
            1 => Self::from_rows([[c, z, s], [z, o, z], [-s, z, c]]),
            2 => Self::from_rows([[c, -s, z], [s, c, z], [z, z, o]]),
            _ => panic!("axis index {axis} out of range 0..3"),
        }
    }

    /// Re-orthonormalises a drifted rotation matrix by Gram–Schmidt on its columns.
    ///
    /// The first column keeps its direction, the second is made orthogonal to it, and the
    /// third is their cross product (so the determinant is +1).
    ///
    /// # Errors
    /// [`RotationError::NonFinite`] or [`RotationError::ZeroVector`] if the first two
    /// columns are zero or parallel.
    pub fn orthonormalize(&self) -> Result<Self, RotationError> {
        let c0 = self.col(0).normalize()?;
        let c1 = self.col(1);
        let c1 = (c1 - c0 * c0.dot(c1)).normalize()?;
        Ok(Self::from_cols(c0, c1, c0.cross(c1)))
    }

    /// One Newton step towards the nearest rotation, M ← M (3I − `MᵀM`)/2 (treats all columns alike).
    ///
    /// Converges quadratically to the orthogonal polar factor when ‖`MᵀM` − I‖ < 1.
    #[must_use]
    pub fn polar_step(&self) -> Self {
        let e = self.transpose() * *self;
        let three = S::from_f64(3.0);
        let mut k = Self::ZERO;
        for r in 0..3 {
            for c in 0..3 {
                let i = if r == c { three } else { S::ZERO };
                k.m[r][c] = (i - e.m[r][c]) * S::HALF;
            }
        }
        *self * k
    }

    /// Inverse M⁻¹ from the adjugate: the transposed cofactors over the determinant.
    ///
    /// # Errors
    /// [`RotationError::NonFinite`] for a non-finite matrix; [`RotationError::NotARotation`]
    /// when |det M| ≤ ε‖M‖³ (singular to working precision).
    pub fn inverse(&self) -> Result<Self, RotationError> {
        if !self.is_finite() {
            return Err(RotationError::NonFinite);
        }
        let (r0, r1, r2) = (self.row(0), self.row(1), self.row(2));
        // The columns of the adjugate are the cross products of the rows.
        let (c0, c1, c2) = (r1.cross(r2), r2.cross(r0), r0.cross(r1));
        let det = r0.dot(c0);
        let scale = self.frobenius_norm();
        if det.abs() <= S::EPSILON * scale * scale * scale {
            return Err(RotationError::NotARotation {
                orthogonality_error: self.orthogonality_error().to_f64(),
                determinant: det.to_f64(),
            });
        }
        Ok(Self::from_cols(c0, c1, c2) * (S::ONE / det))
    }

    /// The rotation nearest to M in the Frobenius norm: the orthogonal factor of its polar decomposition M = R·P.
    ///
    /// For a drifted or interpolated matrix this is "the rotation part": R is what M does
    /// after its stretch P (symmetric, positive) is taken out. Computed by Newton's
    /// iteration X ← (γX + X⁻ᵀ/γ)/2 with Higham's scaling γ = √(‖X⁻¹‖/‖X‖), which converges
    /// for every invertible M (quadratically once close), unlike [`Mat3::polar_step`].
    ///
    /// # Errors
    /// [`RotationError::NonFinite`]; [`RotationError::NotARotation`] when M is singular
    /// (the rotation part is not unique) or det M < 0 (the orthogonal factor is a reflection).
    pub fn nearest_rotation(&self) -> Result<Self, RotationError> {
        let refuse = |m: &Self| RotationError::NotARotation {
            orthogonality_error: m.orthogonality_error().to_f64(),
            determinant: m.determinant().to_f64(),
        };
        let mut x = *self;
        for _ in 0..64 {
            let inv = x.inverse()?;
            let gamma = (inv.frobenius_norm() / x.frobenius_norm()).sqrt();
            let next = (x * gamma + inv.transpose() * (S::ONE / gamma)) * S::HALF;
            let step = next.max_abs_diff(&x);
            x = next;
            if step <= S::from_f64(16.0) * S::EPSILON {
                break;
            }
        }
        if !x.is_finite() || self.determinant() <= S::ZERO {
            return Err(refuse(self));
        }
        Ok(x)
    }

    /// Element-wise linear interpolation (1 − t)A + tB — not a rotation in between (the naive method).
    #[must_use]
    pub fn lerp(&self, other: &Self, t: S) -> Self {
        *self * (S::ONE - t) + *other * t
    }

    /// Converts every entry to another scalar type (through `f64`).
    #[must_use]
    pub fn cast<T: Scalar>(&self) -> Mat3<T> {
        let mut out = Mat3::<T>::ZERO;
        for r in 0..3 {
            for c in 0..3 {
                out.m[r][c] = T::from_f64(self.m[r][c].to_f64());
            }
        }
        out
    }
}

impl<S: Scalar> Mul for Mat3<S> {
    type Output = Self;
    /// Matrix product (27 mul + 18 add): applying `rhs` then `self`.
    #[inline]
    fn mul(self, rhs: Self) -> Self {
        let (a, b) = (&self.m, &rhs.m);
        let e = |r: usize, c: usize| a[r][0] * b[0][c] + a[r][1] * b[1][c] + a[r][2] * b[2][c];
        Self::from_rows([
            [e(0, 0), e(0, 1), e(0, 2)],
            [e(1, 0), e(1, 1), e(1, 2)],
            [e(2, 0), e(2, 1), e(2, 2)],
        ])
    }
}

impl<S: Scalar> Mul<Vec3<S>> for Mat3<S> {
    type Output = Vec3<S>;
    /// Matrix–vector product (same as [`Mat3::mul_vec3`]).
    #[inline]
    fn mul(self, v: Vec3<S>) -> Vec3<S> {
        self.mul_vec3(v)
    }
}

impl<S: Scalar> Mul<S> for Mat3<S> {
    type Output = Self;
    #[inline]
    fn mul(self, s: S) -> Self {
        let mut out = self;
        for e in out.m.iter_mut().flatten() {
            *e *= s;
        }
        out
    }
}

impl<S: Scalar> Add for Mat3<S> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        let mut out = self;
        for r in 0..3 {
            for c in 0..3 {
                out.m[r][c] += o.m[r][c];
            }
        }
        out
    }
}

impl<S: Scalar> Sub for Mat3<S> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        let mut out = self;
        for r in 0..3 {
            for c in 0..3 {
                out.m[r][c] -= o.m[r][c];
            }
        }
        out
    }
}
