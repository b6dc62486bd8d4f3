//! Any quaternion in the lecture's polar form, Q = a + V = q(cos Φ + sin Φ N), and what it
//! does to space: a similarity.
//!
//! Slide "Étant donné un quaternion Q = a + V de norme q, on considère l'angle Φ tel que
//! a/q = cos Φ et ‖V‖/q = sin Φ ; alors Q = q(cos Φ + sin Φ N)". For N to be a unit vector
//! it is V/‖V‖ = V/(q sin Φ): the slide's V/q has length sin Φ.
//!
//! "… avec les rotations 3D et plus généralement avec les similitudes": U ↦ Q(0+U)Q* turns U
//! by 2Φ about N and scales it by q² ([`Quat::rotate_sandwich`]); U ↦ Q(0+U)Q⁻¹ is the pure
//! rotation ([`Quat::inverse_sandwich`]).
//!
//! ```
//! use qp_core::{Polar, Quat};
//! let p = Polar::from_quat(Quat::new(1.0_f64, 1.0, 0.0, 0.0)).unwrap();
//! assert!((p.norm - 2.0_f64.sqrt()).abs() < 1e-15);
//! assert!((p.half_angle - std::f64::consts::FRAC_PI_4).abs() < 1e-15);
//! assert!((p.scale() - 2.0).abs() < 1e-14);
//! ```

use crate::{Quat, RotationError, Scalar, Vec3};

/// A non-zero quaternion as q(cos Φ + sin Φ N).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Polar<S> {
    /// The norm q = ‖Q‖ (> 0).
    pub norm: S,
    /// Φ in radians, in [0, π]: cos Φ = a/q and sin Φ = ‖V‖/q.
    pub half_angle: S,
    /// The unit axis N = V/‖V‖; `None` when V = 0 (a real Q: every axis gives it).
    pub axis: Option<Vec3<S>>,
}

impl<S: Scalar> Polar<S> {
    /// q, Φ and N of `q`.
    ///
    /// # Errors
    /// [`RotationError::ZeroNorm`] for Q = 0 (it has no Φ and no N),
    /// [`RotationError::NonFinite`] for NaN or infinite components, or a norm beyond the
    /// float range.
    pub fn from_quat(q: Quat<S>) -> Result<Self, RotationError> {
        if !q.is_finite() {
            return Err(RotationError::NonFinite);
        }
        // Lengths through components scaled by the largest, so tiny and huge ones keep their digits.
        let m = q.max_abs();
        if m == S::ZERO {
            return Err(RotationError::ZeroNorm);
        }
        let norm = m * (q / m).norm();
        let v = q.vector();
        let vm = v.x.abs().max(v.y.abs()).max(v.z.abs());
        let v_len = if vm == S::ZERO {
            S::ZERO
        } else {
            vm * (v / vm).length()
        };
        if !norm.is_finite() {
            return Err(RotationError::NonFinite);
        }
        Ok(Self {
            norm,
            half_angle: v_len.atan2(q.w),
            axis: v.normalize().ok(),
        })
    }

    /// Q = q(cos Φ + sin Φ N) again (a real Q when there is no axis).
    #[must_use]
    pub fn to_quat(self) -> Quat<S> {
        let (sin, cos) = self.half_angle.sin_cos();
        let axis = self.axis.unwrap_or(Vec3::ZERO);
        Quat::from_scalar_vector(cos, axis * sin) * self.norm
    }

    /// The angle 2Φ that U ↦ Q(0+U)Q* turns by, radians in [0, 2π].
    #[must_use]
    pub fn rotation_angle(self) -> S {
        S::TWO * self.half_angle
    }

    /// The factor q² by which U ↦ Q(0+U)Q* scales lengths.
    #[must_use]
    pub fn scale(self) -> S {
        self.norm * self.norm
    }
}

impl<S: Scalar> Quat<S> {
    /// U′ = Q(0+U)Q⁻¹: the rotation by 2Φ about N alone, whatever the norm of Q.
    ///
    /// # Errors
    /// Those of [`Quat::inverse`] (Q = 0, non-finite components).
    pub fn inverse_sandwich(self, u: Vec3<S>) -> Result<Vec3<S>, RotationError> {
        Ok((self * Self::pure(u) * self.inverse()?).vector())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::AxisAngle;
    use crate::rng::SplitMix64;

    fn random_quat(r: &mut SplitMix64, scale: f64) -> Quat<f64> {
        let mut c = || (r.next_f64() * 2.0 - 1.0) * scale;
        Quat::new(c(), c(), c(), c())
    }

    #[test]
    fn the_polar_form_gives_the_quaternion_back() {
        let mut r = SplitMix64::new(7);
        for scale in [1e-30, 1e-3, 1.0, 10.0, 1e30] {
            for _ in 0..1000 {
                let q = random_quat(&mut r, scale);
                let p = Polar::from_quat(q).unwrap();
                let back = p.to_quat();
                assert!(
                    (back - q).max_abs() <= 1e-14 * q.max_abs(),
                    "{q:?} → {p:?} → {back:?}"
                );
                assert!((0.0..=std::f64::consts::PI).contains(&p.half_angle));
                let n = p.axis.unwrap();
                assert!((n.length() - 1.0).abs() < 1e-15);
                // cos Φ = a/q and sin Φ = ‖V‖/q, as the slide defines Φ.
                assert!((p.half_angle.cos() - q.w / p.norm).abs() < 1e-14);
                assert!((p.half_angle.sin() - q.vector().length() / p.norm).abs() < 1e-14);
                // The slide's V/q is not unit: its length is sin Φ.
                let slide = q.vector() / p.norm;
                assert!((slide.length() - p.half_angle.sin()).abs() < 1e-14);
            }
        }
    }

    #[test]
    fn real_pure_and_zero_quaternions() {
        let p = Polar::from_quat(Quat::new(-3.0_f64, 0.0, 0.0, 0.0)).unwrap();
        assert_eq!(
            (p.norm, p.half_angle, p.axis),
            (3.0, std::f64::consts::PI, None)
        );
        assert_eq!(p.to_quat(), Quat::new(-3.0, 0.0, 0.0, 0.0));
        let p = Polar::from_quat(Quat::new(2.0_f64, 0.0, 0.0, 0.0)).unwrap();
        assert_eq!((p.half_angle, p.axis), (0.0, None));
        let p = Polar::from_quat(Quat::new(0.0_f64, 0.0, 0.0, 2.0)).unwrap();
        assert!((p.half_angle - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert_eq!(p.axis, Some(Vec3::new(0.0, 0.0, 1.0)));
        // A vector part far below the scalar still has its direction.
        let p = Polar::from_quat(Quat::new(1.0_f64, 0.0, 1e-200, 0.0)).unwrap();
        assert_eq!(p.axis, Some(Vec3::new(0.0, 1.0, 0.0)));
        assert!((p.half_angle - 1e-200).abs() < 1e-214);
        assert_eq!(
            Polar::from_quat(Quat::<f64>::ZERO),
            Err(RotationError::ZeroNorm)
        );
        assert_eq!(
            Polar::from_quat(Quat::new(f64::NAN, 0.0, 0.0, 0.0)),
            Err(RotationError::NonFinite)
        );
    }

    #[test]
    fn the_sandwich_with_the_conjugate_is_a_similarity_and_with_the_inverse_a_rotation() {
        let mut r = SplitMix64::new(11);
        for _ in 0..1000 {
            let q = random_quat(&mut r, 3.0);
            let u = Vec3::new(r.next_f64() - 0.5, r.next_f64() - 0.5, r.next_f64() - 0.5);
            let p = Polar::from_quat(q).unwrap();
            let turn = AxisAngle::new(p.axis.unwrap(), p.rotation_angle())
                .unwrap()
                .rotate_rodrigues(u);
            let similar = q.rotate_sandwich(u);
            assert!((similar - turn * p.scale()).length() < 1e-12 * p.scale().max(1.0));
            let rotated = q.inverse_sandwich(u).unwrap();
            assert!((rotated - turn).length() < 1e-12);
            assert!((rotated.length() - u.length()).abs() < 1e-12);
        }
        assert_eq!(
            Quat::<f64>::ZERO.inverse_sandwich(Vec3::X),
            Err(RotationError::ZeroNorm)
        );
    }
}
