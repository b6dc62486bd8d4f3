//! Runs the drift experiment: N random small rotations composed in f32 by matrices and quaternions.
//!
//! `cargo run -p qp-core --release --example stability -- 100000`

use qp_core::stability::{StabilityConfig, compose_random_rotations, reorthonormalize_report};

fn main() {
    let steps = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_000);
    let seed = std::env::args()
        .nth(2)
        .and_then(|s| s.parse().ok())
        .unwrap_or(2008);
    let cfg = StabilityConfig {
        steps,
        seed,
        ..StabilityConfig::default()
    };
    let run = compose_random_rotations(cfg);
    println!(
        "{:>8} {:>12} {:>12} {:>12} {:>12} {:>12} {:>12}",
        "step", "‖RᵀR−I‖", "mat angle", "|‖q‖−1|", "quat angle", "renorm |‖q‖−1|", "renorm angle"
    );
    let max =
        |f: fn(&qp_core::stability::StabilityStep) -> f64| run.iter().map(f).fold(0.0, f64::max);
    println!(
        "max over run: ‖RᵀR−I‖ {:.3e} (reortho {:.3e}, angle {:.3e}), |‖q‖−1| {:.3e}; angle: mat {:.3e} quat {:.3e} renorm {:.3e}; probe: mat {:.3e} quat {:.3e} renorm {:.3e}",
        max(|s| s.matrix_orthogonality),
        max(|s| s.matrix_reortho_orthogonality),
        max(|s| s.matrix_reortho_angle_error),
        max(|s| s.quat_norm_error),
        max(|s| s.matrix_angle_error),
        max(|s| s.quat_angle_error),
        max(|s| s.quat_renorm_angle_error),
        max(|s| s.matrix_vector_error),
        max(|s| s.quat_vector_error),
        max(|s| s.quat_renorm_vector_error),
    );
    let mut k = 1;
    while k <= steps {
        let s = run[k - 1];
        println!(
            "{:>8} {:>12.3e} {:>12.3e} {:>12.3e} {:>12.3e} {:>12.3e} {:>12.3e}",
            s.step,
            s.matrix_orthogonality,
            s.matrix_angle_error,
            s.quat_norm_error,
            s.quat_angle_error,
            s.quat_renorm_norm_error,
            s.quat_renorm_angle_error
        );
        k *= 10;
    }
    let mut m = qp_core::Mat3::<f32>::IDENTITY;
    let mut rng = qp_core::rng::SplitMix64::new(1);
    for _ in 0..steps {
        m = rng.small_rotation(0.05).to_mat3().cast::<f32>() * m;
    }
    println!("{:?}", reorthonormalize_report(&m));
}
