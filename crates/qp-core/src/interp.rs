//! Interpolation between rotations: lerp, nlerp, slerp, squad, and the naive methods a course contrasts.
//!
//! Slide "Pourquoi utiliser les quaternions? … utiles pour faire de l'interpolation entre
//! 2 rotations". Slerp moves along the great arc of the unit sphere S³ at constant angular
//! speed; nlerp follows the same arc with varying speed; unnormalised lerp leaves the
//! sphere (the sandwich then also scales by ‖Q‖²).

use crate::euler::EulerSequence;
use crate::util::sinc;
use crate::{Mat3, Quat, RotationError, Scalar};

/// Which of the two arcs between two rotations to follow.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Path {
    /// The shorter arc (rotation angle ≤ π): the default, obtained by flipping the sign of the end if Q·Q′ < 0.
    #[default]
    Shortest,
    /// The longer arc (rotation angle ≥ π) — the other way round.
    Long,
}

/// Unnormalised linear interpolation (1 − t)Q₀ + tQ₁, without sign fix: leaves the unit sphere.
#[inline]
#[must_use]
pub fn lerp<S: Scalar>(q0: Quat<S>, q1: Quat<S>, t: S) -> Quat<S> {
    q0 * (S::ONE - t) + q1 * t
}

/// Normalised lerp along the shorter arc: same path as slerp, non-constant speed.
///
/// Inputs are unit quaternions; the lerp of two unit quaternions with Q₀·Q₁ ≥ 0 has norm
/// ≥ 1/√2, so the normalisation never divides by zero (for invalid input it returns `q0`).
#[must_use]
pub fn nlerp<S: Scalar>(q0: Quat<S>, q1: Quat<S>, t: S) -> Quat<S> {
    let q1 = if q0.dot(q1) < S::ZERO { -q1 } else { q1 };
    lerp(q0, q1, t).normalize().unwrap_or(q0)
}

/// Spherical linear interpolation Q₀ (Q₀*Q₁)^t between unit quaternions, at constant angular speed.
///
/// Written as sin((1−t)Ω)/sin Ω · Q₀ + sin(tΩ)/sin Ω · Q₁ with Ω the 4D angle between the
/// endpoints; near Ω = 0 the weights switch to their sinc series with Ω from
/// 2·atan(‖Q₀ − Q₁‖/‖Q₀ + Q₁‖), so identical endpoints need no special case. On the long path with (nearly) identical rotations the arc
/// direction is undetermined: the tangent towards Q₁ is used when measurable (above √ε), else
/// Q₀·i (a full turn about the body x axis).
///
/// ```
/// use qp_core::{interp::{slerp, Path}, Quat, Vec3};
/// let a = Quat::<f64>::IDENTITY;
/// let b = Quat::from_axis_angle(Vec3::Z, 1.0).unwrap();
/// let m = slerp(a, b, 0.5, Path::Shortest);
/// assert!((m.angle() - 0.5).abs() < 1e-15);
/// let l = slerp(a, b, 0.5, Path::Long); // half of the 2π − 1 radians the other way
/// assert!((l.angle() - (std::f64::consts::PI - 0.5)).abs() < 1e-14);
/// ```
#[inline]
#[must_use]
pub fn slerp<S: Scalar>(q0: Quat<S>, q1: Quat<S>, t: S, path: Path) -> Quat<S> {
    let d = q0.dot(q1);
    let flip = match path {
        Path::Shortest => d < S::ZERO,
        Path::Long => d >= S::ZERO,
    };
    let q1 = if flip { -q1 } else { q1 };
    let sqrt_eps = S::from_f64(S::EPSILON.to_f64().sqrt());
    if path == Path::Long && S::ONE - d.abs() <= sqrt_eps {
        // Great circle through Q₀ and (almost) −Q₀: pick its direction explicitly.
        let omega = S::TWO * crate::util::atan2_nonneg((q0 - q1).norm(), (q0 + q1).norm());
        let tangent = q1 - q0 * q0.dot(q1);
        let tangent = tangent - q0 * q0.dot(tangent); // once more, for orthogonality
        let p = if tangent.norm() > sqrt_eps {
            tangent.normalize().unwrap_or(tangent)
        } else {
            q0 * Quat::unit(crate::Unit::I) // ⟂ Q₀ in 4D: Re(Q₀*·Q₀i) = 0
        };
        let (s, c) = (t * omega).sin_cos();
        return q0 * c + p * s;
    }
    let (w0, w1) = arc_weights(q0, q1, t);
    q0 * w0 + q1 * w1
}

/// The great circle of the 3-sphere through two unit quaternions: the unit quaternions of
/// the plane (through 0) that holds both. Slerp runs along an arc of it; the whole circle
/// passes through both −a and −b, the same rotations again.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GreatCircle<S> {
    /// Where the circle starts (angle 0).
    pub start: Quat<S>,
    /// The unit quaternion a quarter turn on along the circle (orthogonal to `start`).
    pub quarter: Quat<S>,
}

impl<S: Scalar> GreatCircle<S> {
    /// The circle from unit `a` towards unit `b`, or `None` when `b` is ±`a` to within
    /// `min_gap` (the distance of `b` from the line of `a`): then no one circle holds both.
    #[must_use]
    pub fn through(a: Quat<S>, b: Quat<S>, min_gap: S) -> Option<Self> {
        let towards = b - a * a.dot(b);
        let gap = towards.norm();
        (gap > min_gap).then(|| Self {
            start: a,
            quarter: towards * (S::ONE / gap),
        })
    }

    /// The point `angle` radians on from `start` along the circle: cos φ·start + sin φ·quarter.
    #[must_use]
    pub fn at(&self, angle: S) -> Quat<S> {
        let (s, c) = angle.sin_cos();
        self.start * c + self.quarter * s
    }
}

/// The great circle of the rotations about the unit `axis` N, 1 at angle 0: cos h + sin h·N
/// for the half-angle h. It passes through −1 at h = π (a full turn: the same rotation).
#[must_use]
pub fn rotations_about<S: Scalar>(axis: crate::Vec3<S>) -> GreatCircle<S> {
    GreatCircle {
        start: Quat::IDENTITY,
        quarter: Quat::new(S::ZERO, axis.x, axis.y, axis.z),
    }
}

/// Slerp weights (sin((1−t)Ω)/sin Ω, sin(tΩ)/sin Ω) for unit Q₀, Q₁ with Ω < π.
///
/// Ω = acos(Q₀·Q₁), sin Ω = √((1 − cos Ω)(1 + cos Ω)) and sin((1−t)Ω) = sin Ω cos tΩ −
/// cos Ω sin tΩ: one acos and one sin/cos pair. When Ω is below ε^¼ — where acos of the
/// dot product loses accuracy and sin Ω → 0 — Ω is taken as 2·atan(‖Q₀ − Q₁‖/‖Q₀ + Q₁‖)
/// and the weights from their sinc series, so identical endpoints are exact.
#[inline]
fn arc_weights<S: Scalar>(q0: Quat<S>, q1: Quat<S>, t: S) -> (S, S) {
    let d = q0.dot(q1).clamp_to(-S::ONE, S::ONE);
    let thr = crate::util::series_threshold::<S>();
    if S::ONE - d < thr * thr * S::HALF {
        let omega = S::TWO * crate::util::atan2_nonneg((q0 - q1).norm(), (q0 + q1).norm());
        let u = S::ONE - t;
        let so = sinc(omega);
        return (u * sinc(u * omega) / so, t * sinc(t * omega) / so);
    }
    let omega = d.acos();
    let sin_omega = ((S::ONE - d) * (S::ONE + d)).sqrt();
    let (st, ct) = (t * omega).sin_cos();
    let w1 = st / sin_omega;
    (ct - d * w1, w1)
}

/// Slerp along the 4D arc exactly as given (no sign flip); for endpoints already in one hemisphere.
fn slerp_arc<S: Scalar>(q0: Quat<S>, q1: Quat<S>, t: S) -> Quat<S> {
    let (w0, w1) = arc_weights(q0, q1, t);
    q0 * w0 + q1 * w1
}

/// Shoemake's spherical quadrangle step: slerp(slerp(Q₀, Q₁, t), slerp(S₀, S₁, t), 2t(1 − t)).
#[must_use]
pub fn squad<S: Scalar>(q0: Quat<S>, q1: Quat<S>, s0: Quat<S>, s1: Quat<S>, t: S) -> Quat<S> {
    let h = S::TWO * t * (S::ONE - t);
    slerp_arc(slerp_arc(q0, q1, t), slerp_arc(s0, s1, t), h)
}

/// A C¹ rotation spline through any number (≥ 2) of keyframes (Shoemake's squad).
///
/// Keyframes are normalised and their signs made continuous (each in the hemisphere of the
/// previous one, so every segment takes the shorter arc). Inner control points
/// Sᵢ = Qᵢ·exp(−(ln(Qᵢ*Qᵢ₊₁) + ln(Qᵢ*Qᵢ₋₁))/4) make the angular velocity continuous at
/// every keyframe; the end control points are the end keyframes.
///
/// ```
/// use qp_core::{interp::Squad, Quat, Vec3};
/// let keys: Vec<Quat<f64>> = (0..4)
///     .map(|i| Quat::from_axis_angle(Vec3::new(1.0, i as f64, 0.5), 0.6 * i as f64).unwrap())
///     .collect();
/// let s = Squad::new(&keys).unwrap();
/// assert!(s.eval(2.0).same_rotation(keys[2], 1e-12)); // passes through the keys
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Squad<S> {
    keys: Vec<Quat<S>>,
    ctrl: Vec<Quat<S>>,
}

impl<S: Scalar> Squad<S> {
    /// Builds the spline through `keys` (unit or not; each is normalised).
    ///
    /// # Errors
    /// [`RotationError::TooFewKeyframes`] for fewer than 2 keys; the error of
    /// [`Quat::normalize`] for a zero or non-finite key.
    pub fn new(keys: &[Quat<S>]) -> Result<Self, RotationError> {
        if keys.len() < 2 {
            return Err(RotationError::TooFewKeyframes {
                given: keys.len(),
                required: 2,
            });
        }
        let mut k: Vec<Quat<S>> = Vec::with_capacity(keys.len());
        for q in keys {
            let mut q = q.normalize()?;
            if let Some(p) = k.last()
                && p.dot(q) < S::ZERO
            {
                q = -q;
            }
            k.push(q);
        }
        let n = k.len();
        let quarter = S::HALF * S::HALF;
        let ctrl = (0..n)
            .map(|i| {
                if i == 0 || i == n - 1 {
                    return k[i];
                }
                let qi = k[i].conjugate();
                let a = (qi * k[i + 1]).ln_unit();
                let b = (qi * k[i - 1]).ln_unit();
                k[i] * ((a + b) * (-quarter)).exp()
            })
            .collect();
        Ok(Self { keys: k, ctrl })
    }

    /// The (normalised, sign-continuous) keyframes.
    #[must_use]
    pub fn keys(&self) -> &[Quat<S>] {
        &self.keys
    }

    /// The spline at parameter `u` in [0, n − 1] (clamped): keyframe i is at u = i.
    #[must_use]
    pub fn eval(&self, u: S) -> Quat<S> {
        let last = self.keys.len() - 1;
        let u = u.clamp_to(S::ZERO, S::from_f64(last as f64));
        let i = (u.to_f64().floor() as usize).min(last - 1);
        let t = u - S::from_f64(i as f64);
        squad(
            self.keys[i],
            self.keys[i + 1],
            self.ctrl[i],
            self.ctrl[i + 1],
            t,
        )
    }
}

/// Naive Euler-angle interpolation: lerp each angle, then build the rotation (no shortest path, no constant speed).
#[must_use]
pub fn euler_lerp<S: Scalar>(seq: EulerSequence, a0: [S; 3], a1: [S; 3], t: S) -> Quat<S> {
    let u = S::ONE - t;
    let a = [0, 1, 2].map(|i| a0[i] * u + a1[i] * t);
    Quat::from_euler(seq, a)
}

/// Naive element-wise matrix interpolation (1 − t)R₀ + tR₁: shrinks and shears in between.
#[must_use]
pub fn matrix_lerp<S: Scalar>(m0: &Mat3<S>, m1: &Mat3<S>, t: S) -> Mat3<S> {
    m0.lerp(m1, t)
}

/// Rotation angle in radians between the rotations of two non-zero quaternions (normalised first).
#[must_use]
pub fn rotation_angle_between<S: Scalar>(a: Quat<S>, b: Quat<S>) -> S {
    match (a.normalize(), b.normalize()) {
        (Ok(a), Ok(b)) => a.angle_to(b),
        _ => S::ZERO,
    }
}

/// Angular speed in radians per unit of t of a rotation curve, by a central difference of step `h`.
///
/// The curve may return non-unit quaternions (it is the rotation that is measured). Near
/// t = 0 or 1 the difference is one-sided so the curve is only sampled inside [0, 1].
#[must_use]
pub fn angular_speed<S: Scalar>(curve: impl Fn(S) -> Quat<S>, t: S, h: S) -> S {
    let lo = (t - h).max(S::ZERO);
    let hi = (t + h).min(S::ONE);
    rotation_angle_between(curve(lo), curve(hi)) / (hi - lo)
}

/// Analytic angular speed of slerp (radians per unit of t): the constant angle between the endpoints' rotations.
#[must_use]
pub fn slerp_speed<S: Scalar>(q0: Quat<S>, q1: Quat<S>, path: Path) -> S {
    let a = rotation_angle_between(q0, q1);
    match path {
        Path::Shortest => a,
        Path::Long => S::TWO * S::PI - a,
    }
}

/// The interpolation methods a lesson can compare side by side.
///
/// ```
/// use qp_core::{interp::Method, Quat, Vec3};
/// let a = Quat::<f64>::IDENTITY;
/// let b = Quat::from_axis_angle(Vec3::Y, 2.0).unwrap();
/// let slerp = Method::Slerp.speed_profile(a, b, 5); // ≈ [2, 2, 2, 2, 2] rad per unit t
/// let nlerp = Method::Nlerp.speed_profile(a, b, 5); // faster in the middle
/// assert!(slerp.iter().all(|s| (s - 2.0).abs() < 1e-6));
/// assert!(nlerp[2] > nlerp[0] * 1.2);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Method {
    /// Unnormalised quaternion lerp (the rotation part; the raw matrix also scales).
    Lerp,
    /// Normalised quaternion lerp along the shorter arc.
    Nlerp,
    /// Slerp along the shorter arc.
    Slerp,
    /// Slerp along the longer arc.
    SlerpLong,
    /// Lerp of the Euler angles of both endpoints in this convention.
    EulerLerp(EulerSequence),
    /// Element-wise lerp of the two rotation matrices.
    MatrixLerp,
}

impl Method {
    /// A short English name for labels.
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            Self::Lerp => "lerp (unnormalised)",
            Self::Nlerp => "nlerp",
            Self::Slerp => "slerp",
            Self::SlerpLong => "slerp (long path)",
            Self::EulerLerp(_) => "Euler-angle lerp",
            Self::MatrixLerp => "matrix lerp",
        }
    }

    /// The method and end quaternion that go "the long way", as the lecture's "use −Q₁":
    /// slerp takes its long arc ([`Self::SlerpLong`]), lerp runs towards −Q₁; nlerp always
    /// picks the short arc, and Euler and matrix lerp see only the rotation, not the sign, so
    /// they are unchanged.
    #[must_use]
    pub fn long_way<S: Scalar>(self, q1: Quat<S>) -> (Self, Quat<S>) {
        match self {
            Self::Slerp | Self::SlerpLong => (Self::SlerpLong, q1),
            Self::Lerp => (Self::Lerp, -q1),
            Self::Nlerp | Self::EulerLerp(_) | Self::MatrixLerp => (self, q1),
        }
    }

    /// The matrix the method produces at `t` — not always a rotation (lerp scales by ‖Q‖², matrix lerp shears).
    #[must_use]
    pub fn eval_mat3<S: Scalar>(&self, q0: Quat<S>, q1: Quat<S>, t: S) -> Mat3<S> {
        match self {
            Self::Lerp => lerp(q0, q1, t).sandwich_matrix(),
            Self::MatrixLerp => matrix_lerp(&q0.to_mat3(), &q1.to_mat3(), t),
            _ => self.eval(q0, q1, t).to_mat3(),
        }
    }

    /// The rotation the method produces at `t`, as a quaternion (lerp: not unit, the scale is ‖Q‖²).
    ///
    /// For matrix lerp it is the rotation part of the lerped matrix, its nearest rotation
    /// ([`Mat3::nearest_rotation`]): the lerped matrix itself is not a rotation, and reading
    /// a quaternion off it directly jumps wherever that formula changes branch. If the lerped
    /// matrix is singular (endpoints half a turn apart, at t = ½) no rotation part is unique
    /// and the quaternion is read off the matrix as it is.
    #[must_use]
    pub fn eval<S: Scalar>(&self, q0: Quat<S>, q1: Quat<S>, t: S) -> Quat<S> {
        match *self {
            Self::Lerp => lerp(q0, q1, t),
            Self::Nlerp => nlerp(q0, q1, t),
            Self::Slerp => slerp(q0, q1, t, Path::Shortest),
            Self::SlerpLong => slerp(q0, q1, t, Path::Long),
            Self::EulerLerp(seq) => {
                euler_lerp(seq, q0.to_euler(seq).angles, q1.to_euler(seq).angles, t)
            }
            Self::MatrixLerp => {
                let m = matrix_lerp(&q0.to_mat3(), &q1.to_mat3(), t);
                m.nearest_rotation().unwrap_or(m).to_quat()
            }
        }
    }

    /// Angular speed (radians per unit of t) at `samples` evenly spaced t in [0, 1], by central differences.
    #[must_use]
    pub fn speed_profile<S: Scalar>(&self, q0: Quat<S>, q1: Quat<S>, samples: usize) -> Vec<S> {
        let h = S::from_f64(S::EPSILON.to_f64().cbrt());
        let n = samples.max(2) - 1;
        (0..=n)
            .map(|i| {
                let t = S::from_f64(i as f64 / n as f64);
                angular_speed(|t| self.eval(q0, q1, t), t, h)
            })
            .collect()
    }
}
