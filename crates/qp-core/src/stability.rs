//! The lecture's claim "les opérations sont numériquement plus stables que sur les matrices", tested.
//!
//! [`compose_random_rotations`] composes N random small rotations in `f32` three ways — by
//! matrices, by quaternions, and by quaternions renormalised after every step — against an
//! `f64` reference, and reports the drift after each step. The deterministic [`SplitMix64`]
//! generator of [`crate::rng`] makes every run reproducible.
//!
//! **What it shows.** Over 10⁶ steps of ≤ 0.05 rad the quaternion's norm error stays 2–5×
//! below the matrix's orthogonality error, is a pure uniform scale, and one renormalisation
//! per step keeps it at ~1e-8 — the claim holds for *remaining a rotation*. The orientation
//! error, however, grows like a random walk on every path and is 1.5–4.5× *larger* for
//! f32 quaternions (a component error δ is an angle error ≈ 2δ); renormalising does not
//! remove it. Both facts are asserted by the tests.

use crate::rng::SplitMix64;
use crate::{Mat3, Quat, Scalar, Vec3};

/// Setup of the drift experiment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StabilityConfig {
    /// Number of rotations composed.
    pub steps: usize,
    /// Largest angle of one random rotation, radians.
    pub max_angle: f64,
    /// Seed of the random rotations.
    pub seed: u64,
}

impl Default for StabilityConfig {
    fn default() -> Self {
        Self {
            steps: 10_000,
            max_angle: 0.05,
            seed: 2008,
        }
    }
}

/// Errors after one step of the experiment, all in `f64`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StabilityStep {
    /// Number of rotations composed so far.
    pub step: usize,
    /// Matrix path: orthogonality error ‖`RᵀR` − I‖ (Frobenius).
    pub matrix_orthogonality: f64,
    /// Matrix path: angle in radians between its rotation and the reference.
    pub matrix_angle_error: f64,
    /// Quaternion path: norm error |‖q‖ − 1|.
    pub quat_norm_error: f64,
    /// Quaternion path: angle in radians between its rotation and the reference.
    pub quat_angle_error: f64,
    /// Quaternion path renormalised every step: norm error |‖q‖ − 1|.
    pub quat_renorm_norm_error: f64,
    /// Quaternion path renormalised every step: angle error in radians.
    pub quat_renorm_angle_error: f64,
    /// Matrix path: largest distance between a rotated probe vector and its reference (unit probes).
    pub matrix_vector_error: f64,
    /// Quaternion path (rotating with [`Quat::mul_vec3`] as the app does): largest probe distance.
    pub quat_vector_error: f64,
    /// Renormalised quaternion path: largest probe distance.
    pub quat_renorm_vector_error: f64,
    /// Matrix path re-orthonormalised every step (one [`Mat3::polar_step`]): ‖`RᵀR` − I‖.
    pub matrix_reortho_orthogonality: f64,
    /// Matrix path re-orthonormalised every step: angle error in radians.
    pub matrix_reortho_angle_error: f64,
}

/// Unit probe vectors: the three axes and a diagonal.
fn probes() -> [Vec3<f64>; 4] {
    let d = 1.0 / 3f64.sqrt();
    [Vec3::X, Vec3::Y, Vec3::Z, Vec3::new(d, d, d)]
}

fn probe_error(rotate: impl Fn(Vec3<f32>) -> Vec3<f32>, reference: Quat<f64>) -> f64 {
    probes()
        .iter()
        .map(|p| (rotate(p.cast()).cast::<f64>() - reference.mul_vec3(*p)).length())
        .fold(0.0, f64::max)
}

/// Angle in radians between the rotation of a (possibly drifted) f32 matrix and a reference quaternion.
fn matrix_angle_error(m: &Mat3<f32>, reference: Quat<f64>) -> f64 {
    let m = m.cast::<f64>();
    let d = reference.conjugate().to_mat3() * m;
    d.to_quat().normalize().map_or(f64::NAN, Quat::angle)
}

fn quat_angle_error(q: Quat<f32>, reference: Quat<f64>) -> f64 {
    q.cast::<f64>()
        .normalize()
        .map_or(f64::NAN, |q| q.angle_to(reference))
}

/// Composes `steps` random small rotations in f32 by matrices and by quaternions, reporting the drift after every step.
///
/// Four paths: matrices, matrices re-orthonormalised by a polar step, quaternions, and
/// quaternions renormalised after every step.
///
/// ```
/// use qp_core::stability::{compose_random_rotations, StabilityConfig};
/// let run = compose_random_rotations(StabilityConfig { steps: 1000, ..Default::default() });
/// let last = run.last().unwrap();
/// assert!(last.quat_renorm_norm_error < 1e-6); // renormalised: stays unit
/// assert!(last.matrix_orthogonality > 0.0); // the matrix drifts
/// ```
///
/// Each path applies the new rotation after the previous ones (Rₖ = ΔRₖ·Rₖ₋₁,
/// Qₖ = ΔQₖ·Qₖ₋₁); the increments are the f64 ones rounded to f32, the reference is the
/// f64 quaternion product renormalised every step.
#[must_use]
pub fn compose_random_rotations(cfg: StabilityConfig) -> Vec<StabilityStep> {
    let mut rng = SplitMix64::new(cfg.seed);
    let mut reference = Quat::<f64>::IDENTITY;
    let mut m = Mat3::<f32>::IDENTITY;
    let mut q = Quat::<f32>::IDENTITY;
    let mut qn = Quat::<f32>::IDENTITY;
    let mut mn = Mat3::<f32>::IDENTITY;
    let mut out = Vec::with_capacity(cfg.steps);
    for step in 1..=cfg.steps {
        let d = rng.small_rotation(cfg.max_angle);
        reference = (d * reference).normalize().unwrap_or(reference);
        m = d.to_mat3().cast::<f32>() * m;
        q = d.cast::<f32>() * q;
        qn = d.cast::<f32>() * qn;
        qn = qn.normalize().unwrap_or(qn);
        mn = (d.to_mat3().cast::<f32>() * mn).polar_step();
        out.push(StabilityStep {
            step,
            matrix_orthogonality: m.cast::<f64>().orthogonality_error(),
            matrix_angle_error: matrix_angle_error(&m, reference),
            quat_norm_error: (q.cast::<f64>().norm() - 1.0).abs(),
            quat_angle_error: quat_angle_error(q, reference),
            quat_renorm_norm_error: (qn.cast::<f64>().norm() - 1.0).abs(),
            quat_renorm_angle_error: quat_angle_error(qn, reference),
            matrix_vector_error: probe_error(|v| m.mul_vec3(v), reference),
            quat_vector_error: probe_error(|v| q.mul_vec3(v), reference),
            quat_renorm_vector_error: probe_error(|v| qn.mul_vec3(v), reference),
            matrix_reortho_orthogonality: mn.cast::<f64>().orthogonality_error(),
            matrix_reortho_angle_error: matrix_angle_error(&mn, reference),
        });
    }
    out
}

/// Re-orthonormalisation of a drifted matrix: its errors before and after both methods.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReorthoReport {
    /// ‖`RᵀR` − I‖ of the drifted matrix.
    pub before: f64,
    /// ‖`RᵀR` − I‖ after Gram–Schmidt ([`Mat3::orthonormalize`]).
    pub after_gram_schmidt: f64,
    /// ‖`RᵀR` − I‖ after one Newton polar step ([`Mat3::polar_step`]).
    pub after_polar_step: f64,
    /// ‖`RᵀR` − I‖ after renormalising its quaternion and converting back.
    pub after_via_quat: f64,
}

/// Measures how the three re-orthonormalisations repair a drifted matrix (computed in the matrix's own scalar type).
#[must_use]
pub fn reorthonormalize_report<S: Scalar>(drifted: &Mat3<S>) -> ReorthoReport {
    let err = |m: &Mat3<S>| m.cast::<f64>().orthogonality_error();
    ReorthoReport {
        before: err(drifted),
        after_gram_schmidt: drifted.orthonormalize().map_or(f64::NAN, |m| err(&m)),
        after_polar_step: err(&drifted.polar_step()),
        after_via_quat: drifted
            .to_quat()
            .normalize()
            .map_or(f64::NAN, |q| err(&q.to_mat3())),
    }
}
