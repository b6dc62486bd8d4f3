//! A small deterministic random generator for experiments, link fuzzing and tests.
//!
//! The same seed gives the same sequence on every platform, so a failing seed printed by a
//! test reproduces anywhere; the project needs no `rand` dependency for that.

use crate::{Quat, Vec3};

/// A tiny deterministic pseudo-random generator (`SplitMix64`), good enough for experiments and tests.
#[derive(Debug, Clone)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator from a seed; the same seed gives the same sequence on every platform.
    #[must_use]
    pub const fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform number in [0, 1) with 53 random bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform number in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }

    /// Uniformly distributed unit vector (on the sphere).
    pub fn unit_vec3(&mut self) -> Vec3<f64> {
        let z = self.uniform(-1.0, 1.0);
        let phi = self.uniform(0.0, 2.0 * core::f64::consts::PI);
        let r = (1.0 - z * z).max(0.0).sqrt();
        Vec3::new(r * phi.cos(), r * phi.sin(), z)
    }

    /// Uniformly distributed rotation (Shoemake's method: uniform on the sphere S³).
    pub fn unit_quat(&mut self) -> Quat<f64> {
        let (u1, u2, u3) = (self.next_f64(), self.next_f64(), self.next_f64());
        let tau = 2.0 * core::f64::consts::PI;
        let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
        Quat::new(
            b * (tau * u3).cos(),
            a * (tau * u2).sin(),
            a * (tau * u2).cos(),
            b * (tau * u3).sin(),
        )
    }

    /// A rotation about a uniformly random axis by an angle uniform in [0, `max_angle`] radians.
    pub fn small_rotation(&mut self, max_angle: f64) -> Quat<f64> {
        let axis = self.unit_vec3();
        let angle = self.uniform(0.0, max_angle);
        let (s, c) = (0.5 * angle).sin_cos();
        Quat::from_scalar_vector(c, axis * s)
    }
}
