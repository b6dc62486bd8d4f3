//! Euler angles in all 24 conventions, named as `scipy.spatial.transform.Rotation` names them.
//!
//! A sequence is three axis letters with no two consecutive alike: 6 Tait–Bryan sequences
//! (three different axes, e.g. `"ZYX"`) and 6 proper Euler sequences (first = last, e.g.
//! `"ZXZ"`). Uppercase letters mean **intrinsic** rotations (about the body's moving axes),
//! lowercase **extrinsic** ones (about the fixed axes):
//!
//! * intrinsic `"ABC"` with angles (α, β, γ): `R = R_A(α)·R_B(β)·R_C(γ)`;
//! * extrinsic `"abc"` with angles (α, β, γ): `R = R_c(γ)·R_b(β)·R_a(α)` — first about a,
//!   then b, then c, composed right to left exactly as the lecture's "R1 puis R2 = Q2·Q1".
//!
//! So intrinsic `"ABC"` (α, β, γ) equals extrinsic `"cba"` (γ, β, α).
//!
//! **Ranges.** Angles are returned in (−π, π]; the middle angle in [−π/2, π/2] for
//! Tait–Bryan and in [0, π] for proper Euler sequences.
//!
//! **Gimbal lock.** When the middle angle is ±π/2 (Tait–Bryan) or 0/π (proper), the first
//! and third axes line up and only their sum or difference is determined. Then
//! [`EulerAngles::gimbal_lock`] is `true`, the **third angle is set to 0** (scipy's choice)
//! and the first carries the whole rotation; the rotation still round-trips exactly.

use core::fmt;
use core::str::FromStr;

use crate::util::wrap_angle;
use crate::{Mat3, Quat, RotationError, Scalar, Vec3};

/// A coordinate axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Axis {
    /// The x axis (index 0).
    X,
    /// The y axis (index 1).
    Y,
    /// The z axis (index 2).
    Z,
}

impl Axis {
    /// Index 0, 1 or 2.
    #[must_use]
    pub const fn index(self) -> usize {
        match self {
            Self::X => 0,
            Self::Y => 1,
            Self::Z => 2,
        }
    }

    /// The unit vector along this axis.
    #[must_use]
    pub const fn unit<S: Scalar>(self) -> Vec3<S> {
        match self {
            Self::X => Vec3::X,
            Self::Y => Vec3::Y,
            Self::Z => Vec3::Z,
        }
    }

    /// The axis of index 0, 1 or 2.
    ///
    /// # Panics
    /// If `i > 2`.
    #[must_use]
    pub const fn from_index(i: usize) -> Self {
        match i {
            0 => Self::X,
            1 => Self::Y,
            2 => Self::Z,
            _ => panic!("axis index out of range 0..3"),
        }
    }

    /// The axis's letter: uppercase for a moving (intrinsic) axis, lowercase for a fixed one.
    #[must_use]
    pub const fn letter(self, upper: bool) -> char {
        match (self, upper) {
            (Self::X, true) => 'X',
            (Self::Y, true) => 'Y',
            (Self::Z, true) => 'Z',
            (Self::X, false) => 'x',
            (Self::Y, false) => 'y',
            (Self::Z, false) => 'z',
        }
    }
}

/// One of the 24 Euler-angle conventions: three axes and intrinsic/extrinsic.
///
/// Parse it from scipy's notation; display gives it back.
///
/// ```
/// use qp_core::euler::EulerSequence;
/// let s: EulerSequence = "ZYX".parse().unwrap();
/// assert!(s.intrinsic && s.is_tait_bryan());
/// assert_eq!(s.to_string(), "ZYX");
/// assert!("zyy".parse::<EulerSequence>().is_err());
/// assert_eq!(EulerSequence::all().len(), 24);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct EulerSequence {
    /// The three axes in the order the angles are given.
    pub axes: [Axis; 3],
    /// `true`: about the moving (body) axes, uppercase; `false`: about the fixed axes, lowercase.
    pub intrinsic: bool,
}

impl EulerSequence {
    /// Intrinsic Z–Y′–X″: yaw, pitch, roll of aeronautics, the convention most students meet first.
    pub const ZYX: Self = Self {
        axes: [Axis::Z, Axis::Y, Axis::X],
        intrinsic: true,
    };
    /// Intrinsic X–Y′–Z″ (Cardan angles, as many CAD tools give them).
    pub const XYZ: Self = Self {
        axes: [Axis::X, Axis::Y, Axis::Z],
        intrinsic: true,
    };
    /// Intrinsic Z–X′–Z″: the classical (proper) Euler angles of mechanics.
    pub const ZXZ: Self = Self {
        axes: [Axis::Z, Axis::X, Axis::Z],
        intrinsic: true,
    };

    /// Builds a sequence, checking that no two consecutive axes are equal.
    ///
    /// # Errors
    /// [`RotationError::InvalidEulerSequence`] when two consecutive axes are equal.
    pub fn new(axes: [Axis; 3], intrinsic: bool) -> Result<Self, RotationError> {
        let s = Self { axes, intrinsic };
        if axes[0] == axes[1] || axes[1] == axes[2] {
            return Err(RotationError::InvalidEulerSequence(s.to_string()));
        }
        Ok(s)
    }

    /// All 24 conventions: the 12 intrinsic ones, then the 12 extrinsic ones.
    #[must_use]
    pub fn all() -> Vec<Self> {
        let mut v = Vec::with_capacity(24);
        for intrinsic in [true, false] {
            for a in 0..3 {
                for b in 0..3 {
                    for c in 0..3 {
                        let axes = [
                            Axis::from_index(a),
                            Axis::from_index(b),
                            Axis::from_index(c),
                        ];
                        if let Ok(s) = Self::new(axes, intrinsic) {
                            v.push(s);
                        }
                    }
                }
            }
        }
        v
    }

    /// `true` for three different axes (Tait–Bryan: yaw–pitch–roll style).
    #[must_use]
    pub fn is_tait_bryan(&self) -> bool {
        self.axes[0] != self.axes[2]
    }

    /// The middle angle at which the first and third axes line up (gimbal lock), radians:
    /// π/2 for Tait–Bryan sequences (also −π/2), 0 for proper Euler sequences (also π).
    #[must_use]
    pub fn singular_middle_angle<S: Scalar>(&self) -> S {
        if self.is_tait_bryan() {
            S::from_f64(core::f64::consts::FRAC_PI_2)
        } else {
            S::ZERO
        }
    }

    /// How close a middle angle (radians) is to gimbal lock, in [0, 1]: 1 exactly at a
    /// singular value, 0 farthest from it (|sin β| for Tait–Bryan, |cos β| for proper sequences).
    #[must_use]
    pub fn gimbal_lock_closeness<S: Scalar>(&self, middle: S) -> S {
        if self.is_tait_bryan() {
            middle.sin().abs()
        } else {
            middle.cos().abs()
        }
    }

    /// The same rotation written the other way: intrinsic "ABC" ↔ extrinsic "cba" (angles reversed).
    #[must_use]
    pub fn reversed(&self) -> Self {
        Self {
            axes: [self.axes[2], self.axes[1], self.axes[0]],
            intrinsic: !self.intrinsic,
        }
    }
}

impl fmt::Display for EulerSequence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for a in self.axes {
            write!(f, "{}", a.letter(self.intrinsic))?;
        }
        Ok(())
    }
}

impl FromStr for EulerSequence {
    type Err = RotationError;

    /// Parses scipy's notation: `"XYZ"`… intrinsic, `"xyz"`… extrinsic.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let bad = || RotationError::InvalidEulerSequence(s.to_string());
        let chars: Vec<char> = s.chars().collect();
        if chars.len() != 3 {
            return Err(bad());
        }
        let upper = chars.iter().all(char::is_ascii_uppercase);
        let lower = chars.iter().all(char::is_ascii_lowercase);
        if !upper && !lower {
            return Err(bad());
        }
        let mut axes = [Axis::X; 3];
        for (slot, ch) in axes.iter_mut().zip(&chars) {
            *slot = match ch.to_ascii_lowercase() {
                'x' => Axis::X,
                'y' => Axis::Y,
                'z' => Axis::Z,
                _ => return Err(bad()),
            };
        }
        Self::new(axes, upper).map_err(|_| bad())
    }
}

/// Three Euler angles in radians for a given sequence, with the gimbal-lock flag.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EulerAngles<S> {
    /// The convention the angles are expressed in.
    pub seq: EulerSequence,
    /// Angles in radians, in the order of `seq.axes`.
    pub angles: [S; 3],
    /// `true` when the middle angle is at a singularity and the third angle was set to 0.
    pub gimbal_lock: bool,
}

/// Levi-Civita sign ε(a, b, c) of three distinct axis indices: +1 for x→y→z order, −1 otherwise.
const fn parity(a: usize, b: usize, c: usize) -> i32 {
    if (a + 1) % 3 == b && (b + 1) % 3 == c {
        1
    } else {
        -1
    }
}

/// The rotation matrix of an intrinsic sequence `R_A(α)·R_B(β)·R_C(γ)`.
fn intrinsic_matrix<S: Scalar>(axes: [usize; 3], angles: [S; 3]) -> Mat3<S> {
    Mat3::from_axis_index(axes[0], angles[0])
        * Mat3::from_axis_index(axes[1], angles[1])
        * Mat3::from_axis_index(axes[2], angles[2])
}

/// Angles of `r` for the intrinsic sequence `axes`; in gimbal lock the angle `zero` (0 or 2) is set to 0.
///
/// The middle angle comes from one row/column with atan2 (accurate everywhere); one outer
/// angle from its closed form; the other from the residual rotation, so that the rotation
/// round-trips even where the angles are ill-conditioned.
fn intrinsic_angles<S: Scalar>(r: &Mat3<S>, axes: [usize; 3], zero: usize) -> ([S; 3], bool) {
    let (a, b, c) = (axes[0], axes[1], axes[2]);
    let m = &r.m;
    let tol = S::from_f64(16.0) * S::EPSILON;
    let (beta, locked, gamma_free, alpha_free);
    if a == c {
        // Proper Euler A-B-A; x is the third axis, s = ε(a, b, x).
        let x = 3 - a - b;
        let s = S::from_f64(f64::from(parity(a, b, x)));
        let sin_beta = (m[a][b] * m[a][b] + m[a][x] * m[a][x]).sqrt();
        let sin_beta_col = (m[b][a] * m[b][a] + m[x][a] * m[x][a]).sqrt();
        beta = sin_beta.atan2(m[a][a]);
        locked = sin_beta.max(sin_beta_col) <= tol;
        // Row a: (cos β, sin β sin γ, s sin β cos γ); column a: (cos β, sin β sin α, −s sin β cos α).
        gamma_free = m[a][b].atan2(s * m[a][x]);
        alpha_free = m[b][a].atan2(-s * m[x][a]);
    } else {
        // Tait–Bryan A-B-C, s = ε(a, b, c).
        let s = S::from_f64(f64::from(parity(a, b, c)));
        let cos_beta = (m[a][a] * m[a][a] + m[a][b] * m[a][b]).sqrt();
        let cos_beta_col = (m[b][c] * m[b][c] + m[c][c] * m[c][c]).sqrt();
        beta = (s * m[a][c]).atan2(cos_beta);
        locked = cos_beta.max(cos_beta_col) <= tol;
        // Row a: (cos β cos γ, −s cos β sin γ, s sin β); column c: (s sin β, −s sin α cos β, cos α cos β).
        gamma_free = (-s * m[a][b]).atan2(m[a][a]);
        alpha_free = (-s * m[b][c]).atan2(m[c][c]);
    }
    let mut out = [S::ZERO, beta, S::ZERO];
    if zero == 0 {
        // α fixed (0 in lock); γ from the residual R_C(γ) = R_B(β)ᵀ R_A(α)ᵀ R,
        // read off R_C(γ) e_b = cos γ e_b + ε(c, b, y) sin γ e_y.
        let alpha = if locked { S::ZERO } else { alpha_free };
        let left = Mat3::from_axis_index(a, alpha) * Mat3::from_axis_index(b, beta);
        let res = left.transpose() * *r;
        let y = 3 - b - c;
        let e = S::from_f64(f64::from(parity(c, b, y)));
        out[0] = alpha;
        out[2] = (e * res.m[y][b]).atan2(res.m[b][b]);
    } else {
        // γ fixed (0 in lock); α from the residual R_A(α) = R R_C(γ)ᵀ R_B(β)ᵀ,
        // read off R_A(α) e_b = cos α e_b + ε(a, b, x) sin α e_x.
        let gamma = if locked { S::ZERO } else { gamma_free };
        let right = Mat3::from_axis_index(b, beta) * Mat3::from_axis_index(c, gamma);
        let res = *r * right.transpose();
        let x = 3 - a - b;
        let e = S::from_f64(f64::from(parity(a, b, x)));
        out[0] = (e * res.m[x][b]).atan2(res.m[b][b]);
        out[2] = gamma;
    }
    (out.map(wrap_angle), locked)
}

impl<S: Scalar> Mat3<S> {
    /// The rotation matrix of Euler angles (radians) in the given convention.
    #[must_use]
    pub fn from_euler(seq: EulerSequence, angles: [S; 3]) -> Self {
        let ax = seq.axes.map(Axis::index);
        if seq.intrinsic {
            intrinsic_matrix(ax, angles)
        } else {
            intrinsic_matrix([ax[2], ax[1], ax[0]], [angles[2], angles[1], angles[0]])
        }
    }

    /// Euler angles of a rotation matrix in the given convention (see the [module docs](crate::euler) for ranges and gimbal lock).
    #[must_use]
    pub fn to_euler(&self, seq: EulerSequence) -> EulerAngles<S> {
        let ax = seq.axes.map(Axis::index);
        let (angles, gimbal_lock) = if seq.intrinsic {
            intrinsic_angles(self, ax, 2)
        } else {
            // Extrinsic "abc" (α, β, γ) is intrinsic "CBA" (γ, β, α); the user's third
            // angle γ is then the intrinsic first one.
            let (a, l) = intrinsic_angles(self, [ax[2], ax[1], ax[0]], 0);
            ([a[2], a[1], a[0]], l)
        };
        EulerAngles {
            seq,
            angles,
            gimbal_lock,
        }
    }
}

impl<S: Scalar> Quat<S> {
    /// The unit quaternion of Euler angles (radians): the product of the three axis quaternions.
    ///
    /// Intrinsic "ABC": `Q_A(α)·Q_B(β)·Q_C(γ)`; extrinsic "abc": `Q_c(γ)·Q_b(β)·Q_a(α)`.
    ///
    /// ```
    /// use qp_core::{euler::EulerSequence, Quat};
    /// let seq: EulerSequence = "ZYX".parse().unwrap(); // yaw, pitch, roll
    /// let q = Quat::from_euler(seq, [0.3_f64, -0.2, 1.1]);
    /// let e = q.to_euler(seq);
    /// assert!((e.angles[0] - 0.3).abs() < 1e-14 && !e.gimbal_lock);
    /// ```
    #[must_use]
    pub fn from_euler(seq: EulerSequence, angles: [S; 3]) -> Self {
        let ax = seq.axes.map(Axis::index);
        let q = |i: usize| Self::from_axis_index(ax[i], angles[i]);
        if seq.intrinsic {
            q(0) * q(1) * q(2)
        } else {
            q(2) * q(1) * q(0)
        }
    }

    /// Euler angles of this unit quaternion (through its matrix; see [`Mat3::to_euler`]).
    #[must_use]
    pub fn to_euler(self, seq: EulerSequence) -> EulerAngles<S> {
        self.to_mat3().to_euler(seq)
    }
}
