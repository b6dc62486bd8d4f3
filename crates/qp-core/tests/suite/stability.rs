//! The lecture's stability claim, tested honestly on a deterministic f32 experiment.

use qp_core::Mat3;
use qp_core::rng::SplitMix64;
use qp_core::stability::{
    StabilityConfig, StabilityStep, compose_random_rotations, reorthonormalize_report,
};

fn max_of(run: &[StabilityStep], f: impl Fn(&StabilityStep) -> f64) -> f64 {
    run.iter().map(f).fold(0.0, f64::max)
}

#[test]
fn quaternions_stay_closer_to_a_rotation_but_not_to_the_right_one() {
    let cfg = StabilityConfig {
        steps: 20_000,
        ..StabilityConfig::default()
    };
    let run = compose_random_rotations(cfg);
    assert_eq!(run.len(), cfg.steps);
    let ortho = max_of(&run, |s| s.matrix_orthogonality);
    let norm = max_of(&run, |s| s.quat_norm_error);
    let renorm = max_of(&run, |s| s.quat_renorm_norm_error);
    let mat_angle = max_of(&run, |s| s.matrix_angle_error);
    let quat_angle = max_of(&run, |s| s.quat_angle_error);
    let renorm_angle = max_of(&run, |s| s.quat_renorm_angle_error);
    // Both drift away from the constraint (9 numbers / 6 constraints vs 4 numbers / 1).
    assert!(ortho > 1e-6 && norm > 1e-7, "{ortho:e} {norm:e}");
    // The claim holds for the constraint: the quaternion's single norm drifts less than the
    // matrix's orthogonality, and one cheap renormalisation puts it back to rounding level.
    assert!(norm < ortho / 2.0, "{norm:e} vs {ortho:e}");
    assert!(renorm < 1e-6, "{renorm:e}");
    // Its limit: the orientation itself drifts like a random walk on both paths, and in f32
    // the quaternion's is not smaller (an error δ in Q is an angle error ~2δ);
    // renormalising does not remove it.
    assert!(mat_angle < quat_angle, "{mat_angle:e} vs {quat_angle:e}");
    assert!(renorm_angle > 1e-7, "{renorm_angle:e}");
    // Everything stays usable at this length of run.
    for e in [ortho, norm, mat_angle, quat_angle, renorm_angle] {
        assert!(e < 1e-3, "{e:e}");
    }
    // Re-orthonormalising the matrix every step also holds its constraint.
    assert!(max_of(&run, |s| s.matrix_reortho_orthogonality) < 1e-5);
}

#[test]
fn reorthonormalising_a_drifted_matrix() {
    let mut rng = SplitMix64::new(7);
    let mut m = Mat3::<f32>::IDENTITY;
    for _ in 0..20_000 {
        m = rng.small_rotation(0.05).to_mat3().cast::<f32>() * m;
    }
    let r = reorthonormalize_report(&m);
    assert!(r.before > 1e-6, "{r:?}");
    assert!(r.after_gram_schmidt < 1e-6, "{r:?}");
    assert!(r.after_polar_step < 1e-6, "{r:?}");
    assert!(r.after_via_quat < 1e-6, "{r:?}");
    // A strongly perturbed matrix needs several polar steps, converging quadratically.
    let mut bad = Mat3::<f64>::IDENTITY;
    bad.m[0][1] = 0.2;
    bad.m[2][2] = 1.1;
    let mut p = bad;
    let mut errs = vec![];
    for _ in 0..5 {
        p = p.polar_step();
        errs.push(p.orthogonality_error());
    }
    assert!(errs[4] < 1e-14, "{errs:?}");
    assert!((p.determinant() - 1.0).abs() < 1e-14);
}

#[test]
fn prng_is_deterministic_and_uniform_enough() {
    let mut a = SplitMix64::new(42);
    let mut b = SplitMix64::new(42);
    for _ in 0..100 {
        assert_eq!(a.next_u64(), b.next_u64());
    }
    let mean = (0..10_000).map(|_| a.next_f64()).sum::<f64>() / 10_000.0;
    assert!((mean - 0.5).abs() < 0.02);
    for _ in 0..100 {
        assert!((a.unit_quat().norm() - 1.0).abs() < 1e-15);
        assert!((a.unit_vec3().length() - 1.0).abs() < 1e-15);
        assert!(a.small_rotation(0.1).angle() <= 0.1 + 1e-15);
    }
}
