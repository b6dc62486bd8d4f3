//! Interpolation: slerp's constant speed, nlerp's varying one, squad's C¹ joins, the naive methods.

use std::f64::consts::PI;

use proptest::prelude::*;
use qp_core::interp::{self, Method, Path, Squad, slerp};
use qp_core::{Mat3, Quat, RotationError, Vec3};

use crate::common::{cases, qclose, unit_quat};

proptest! {
    #![proptest_config(cases(64))]

    #[test]
    fn slerp_endpoints_and_arc(a in unit_quat(), b in unit_quat(), t in 0.0f64..1.0) {
        let s = slerp(a, b, t, Path::Shortest);
        prop_assert!((s.norm() - 1.0).abs() < 1e-14);
        prop_assert!(slerp(a, b, 0.0, Path::Shortest).same_rotation(a, 1e-14));
        prop_assert!(slerp(a, b, 1.0, Path::Shortest).same_rotation(b, 1e-14));
        // Angles add up along the arc.
        let total = a.angle_to(b);
        prop_assert!((a.angle_to(s) - t * total).abs() < 1e-11);
        prop_assert!((s.angle_to(b) - (1.0 - t) * total).abs() < 1e-11);
        // The long path goes the other way round: 2π − angle in total.
        let l = slerp(a, b, t, Path::Long);
        prop_assert!((l.norm() - 1.0).abs() < 1e-13);
        prop_assert!(slerp(a, b, 1.0, Path::Long).same_rotation(b, 1e-12));
        prop_assert!((interp::slerp_speed(a, b, Path::Long) - (2.0 * PI - total)).abs() < 1e-12);
    }

    #[test]
    fn slerp_speed_is_constant_nlerp_is_not(a in unit_quat(), b in unit_quat()) {
        let total = a.angle_to(b);
        prop_assume!(total > 0.5);
        let sp = Method::Slerp.speed_profile(a, b, 21);
        for v in &sp {
            prop_assert!((v - total).abs() < 1e-6 * (1.0 + total), "{sp:?}");
        }
        let np = Method::Nlerp.speed_profile(a, b, 21);
        let (lo, hi) = np.iter().fold((f64::MAX, 0.0f64), |(l, h), v| (l.min(*v), h.max(*v)));
        // Nlerp is slowest at the ends, fastest in the middle: ratio 1/cos²(Ω/2)-ish.
        prop_assert!(hi / lo > 1.0 + 0.01 * total * total, "{np:?}");
        prop_assert!((np[10] - hi).abs() < 1e-6 * hi);
    }

    #[test]
    fn nlerp_follows_the_same_arc(a in unit_quat(), b in unit_quat(), t in 0.0f64..1.0) {
        let n = interp::nlerp(a, b, t);
        prop_assert!((n.norm() - 1.0).abs() < 1e-14);
        // On the arc: the angle from a plus the angle to b is the whole angle.
        prop_assert!((a.angle_to(n) + n.angle_to(b) - a.angle_to(b)).abs() < 1e-10);
    }
}

#[test]
fn slerp_identical_and_antipodal_endpoints() {
    let q = Quat::from_axis_angle(Vec3::new(1.0, 2.0, -1.0), 1.3).unwrap();
    for t in [0.0, 0.25, 0.5, 1.0] {
        // Identical: stays put, no NaN.
        assert!(qclose(slerp(q, q, t, Path::Shortest), q, 1e-15));
        // Antipodal quaternions are the same rotation: shortest path stays put too.
        assert!(qclose(slerp(q, -q, t, Path::Shortest), q, 1e-15));
        // Nearly antipodal.
        let near = -(q + Quat::new(0.0, 1e-12, 0.0, 0.0)).normalize().unwrap();
        let s = slerp(q, near, t, Path::Shortest);
        assert!(s.is_finite() && s.same_rotation(q, 1e-11));
        // The long path between identical rotations is a full turn, still finite and unit.
        let l = slerp(q, q, t, Path::Long);
        assert!(l.is_finite() && (l.norm() - 1.0).abs() < 1e-14, "{l:?}");
        assert!((q.angle_to(l) - (2.0 * PI * t).min(2.0 * PI - 2.0 * PI * t)).abs() < 1e-12);
        let l = slerp(q, near, t, Path::Long);
        assert!(l.is_finite() && (l.norm() - 1.0).abs() < 1e-14);
    }
    // Rotations 180° apart (dot = 0): both paths are half turns.
    let a = Quat::<f64>::IDENTITY;
    let b = Quat::from_axis_angle(Vec3::Z, PI).unwrap();
    assert!((slerp(a, b, 0.5, Path::Shortest).angle() - PI / 2.0).abs() < 1e-15);
}

#[test]
fn lerp_leaves_the_sphere_and_matrix_lerp_is_not_a_rotation() {
    let a = Quat::<f64>::IDENTITY;
    let b = Quat::from_axis_angle(Vec3::Z, 2.5).unwrap();
    let l = interp::lerp(a, b, 0.5);
    assert!(l.norm() < 0.85); // √((1 + cos 1.25)/2) ≈ 0.81
    let m = Method::MatrixLerp.eval_mat3(a, b, 0.5);
    assert!(m.orthogonality_error() > 0.5);
    assert!(m.determinant() < 0.5);
    let m = Method::Lerp.eval_mat3(a, b, 0.5);
    assert!((m.determinant() - l.norm().powi(6)).abs() < 1e-12); // uniform scale ‖Q‖²
    assert!(Method::Slerp.eval_mat3(a, b, 0.5).orthogonality_error() < 1e-15);
}

#[test]
fn euler_lerp_is_not_slerp() {
    let seq = "ZYX".parse().unwrap();
    let a0 = [0.0, 0.0, 0.0];
    let a1 = [2.0, 1.2, -1.0];
    let q0 = Quat::from_euler(seq, a0);
    let q1 = Quat::from_euler(seq, a1);
    let e = interp::euler_lerp(seq, a0, a1, 0.5);
    let s = slerp(q0, q1, 0.5, Path::Shortest);
    assert!(!e.same_rotation(s, 1e-3));
    assert!(interp::euler_lerp(seq, a0, a1, 1.0).same_rotation(q1, 1e-14));
    let sp = Method::EulerLerp(seq).speed_profile(q0, q1, 11);
    let (lo, hi) = sp
        .iter()
        .fold((f64::MAX, 0.0f64), |(l, h), v| (l.min(*v), h.max(*v)));
    assert!(hi / lo > 1.01, "{sp:?}");
}

fn omega(s: &Squad<f64>, u: f64, h: f64) -> (Vec3<f64>, Vec3<f64>) {
    // One-sided angular velocities ω = 2 ln(q(u+h) q(u)*)/h, left and right of u.
    let q = s.eval(u);
    let left = (q * s.eval(u - h).conjugate()).ln_unit().vector() * (2.0 / h);
    let right = (s.eval(u + h) * q.conjugate()).ln_unit().vector() * (2.0 / h);
    (left, right)
}

#[test]
fn squad_passes_through_keys_and_is_c1() {
    let keys: Vec<Quat<f64>> = [
        (Vec3::new(1.0, 0.0, 0.0), 0.0),
        (Vec3::new(0.0, 1.0, 0.3), 1.2),
        (Vec3::new(1.0, 1.0, 0.0), 2.4),
        (Vec3::new(0.0, 0.2, 1.0), -1.0),
        (Vec3::new(1.0, -1.0, 0.5), 2.9),
    ]
    .iter()
    .enumerate()
    // Flip some signs on purpose: the spline must not care.
    .map(|(i, &(a, t))| Quat::from_axis_angle(a, t).unwrap() * if i % 2 == 0 { 1.0 } else { -1.0 })
    .collect();
    let s = Squad::new(&keys).unwrap();
    for (i, k) in keys.iter().enumerate() {
        assert!(s.eval(i as f64).same_rotation(*k, 1e-13), "key {i}");
    }
    let h = 1e-5;
    for i in 1..keys.len() - 1 {
        let (l, r) = omega(&s, i as f64, h);
        let jump = (l - r).length();
        assert!(
            jump < 1e-3 * (1.0 + l.length()),
            "kink at key {i}: {l:?} vs {r:?}"
        );
    }
    // Compare with slerp through the same keys: its angular velocity jumps at the keys.
    let slerp_curve = |u: f64| {
        let i = (u.floor() as usize).min(keys.len() - 2);
        slerp(s.keys()[i], s.keys()[i + 1], u - i as f64, Path::Shortest)
    };
    let q = slerp_curve(2.0);
    let left = (q * slerp_curve(2.0 - h).conjugate()).ln_unit().vector() * (2.0 / h);
    let right = (slerp_curve(2.0 + h) * q.conjugate()).ln_unit().vector() * (2.0 / h);
    assert!((left - right).length() > 0.1);
    assert_eq!(
        Squad::<f64>::new(&keys[..1]),
        Err(RotationError::TooFewKeyframes {
            given: 1,
            required: 2
        })
    );
    assert!(Squad::<f64>::new(&[Quat::IDENTITY, Quat::ZERO]).is_err());
    assert!(s.eval(-1.0).same_rotation(keys[0], 1e-13));
    assert!(s.eval(99.0).same_rotation(keys[4], 1e-13));
}

/// The rotation part of (1 − t)R₀ + tR₁ in closed form: R₀ turned about the axis of `R₀ᵀR₁`
/// by atan2(t sin θ, 1 − t + t cos θ), since the lerp acts on that axis's plane as a scaled turn.
fn matrix_lerp_rotation_part(q0: Quat<f64>, q1: Quat<f64>, t: f64) -> (Quat<f64>, f64) {
    let delta = q0.conjugate() * q1;
    let theta = delta.angle();
    let axis = if delta.w < 0.0 { -delta } else { delta }.vector();
    let phi = (t * theta.sin()).atan2(1.0 - t + t * theta.cos());
    let turn = Quat::from_axis_angle(axis, phi).unwrap_or(Quat::IDENTITY);
    (q0 * turn, phi)
}

proptest! {
    #![proptest_config(cases(1000))]

    #[test]
    fn matrix_lerp_angle_curve_is_continuous(a in unit_quat(), b in unit_quat()) {
        let theta = a.angle_to(b);
        prop_assume!(theta < PI - 1e-6);
        let mut last = 0.0;
        for i in 0..=200 {
            let t = f64::from(i) / 200.0;
            let q = Method::MatrixLerp.eval(a, b, t);
            let (expected, phi) = matrix_lerp_rotation_part(a, b, t);
            prop_assert!(q.same_rotation(expected, 1e-9), "t = {t}: {q:?} vs {expected:?}");
            let angle = interp::rotation_angle_between(a, q);
            prop_assert!((angle - phi).abs() < 1e-8, "t = {t}: {angle} vs {phi}");
            // The angle travelled never falls back, and never leaps.
            prop_assert!(angle >= last - 1e-12, "t = {t}: {angle} after {last}");
            last = angle;
        }
        prop_assert!((last - theta).abs() < 1e-9);
    }

    #[test]
    fn nearest_rotation_undoes_a_stretch(r in unit_quat(), d in (0.2f64..5.0, 0.2f64..5.0, 0.2f64..5.0), s in unit_quat()) {
        // M = R·P with P = S diag(d) Sᵀ symmetric positive: the polar factor is R.
        let (sm, rm) = (s.to_mat3(), r.to_mat3());
        let diag = Mat3::from_rows([[d.0, 0.0, 0.0], [0.0, d.1, 0.0], [0.0, 0.0, d.2]]);
        let m = rm * (sm * diag * sm.transpose());
        let found = m.nearest_rotation().unwrap();
        prop_assert!(found.max_abs_diff(&rm) < 1e-10, "{found:?} vs {rm:?}");
        prop_assert!((m.inverse().unwrap() * m).max_abs_diff(&Mat3::IDENTITY) < 1e-10);
    }
}

#[test]
fn nearest_rotation_refuses_what_has_no_rotation_part() {
    let flat = Mat3::<f64>::from_rows([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]]);
    assert!(matches!(
        flat.nearest_rotation(),
        Err(RotationError::NotARotation { .. })
    ));
    let mirror = Mat3::<f64>::from_rows([[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    assert!(matches!(
        mirror.nearest_rotation(),
        Err(RotationError::NotARotation { .. })
    ));
    let mut nan = Mat3::<f64>::IDENTITY;
    nan.m[1][2] = f64::NAN;
    assert_eq!(nan.nearest_rotation(), Err(RotationError::NonFinite));
    assert_eq!(Mat3::<f64>::IDENTITY.nearest_rotation(), Ok(Mat3::IDENTITY));
    // The lecture's f32: a lerped matrix's rotation part is a rotation to f32 rounding.
    let (a, b) = (
        Quat::<f32>::IDENTITY,
        Quat::from_axis_angle(Vec3::Z, 2.5).unwrap(),
    );
    let r = a
        .to_mat3()
        .lerp(&b.to_mat3(), 0.59)
        .nearest_rotation()
        .unwrap();
    assert!(r.orthogonality_error() < 1e-6 && (r.determinant() - 1.0).abs() < 1e-6);
}

proptest! {
    #![proptest_config(cases(64))]

    #[test]
    fn the_long_way_is_the_other_arc_for_slerp_and_lerp_and_changes_nothing_else(
        a in unit_quat(), b in unit_quat(), t in 0.05f64..0.95
    ) {
        let b = if a.dot(b) < 0.0 { -b } else { b };
        let (m, end) = Method::Slerp.long_way(b);
        prop_assert_eq!(m, Method::SlerpLong);
        prop_assert!(qclose(m.eval(a, end, t), slerp(a, b, t, Path::Long), 1e-12));
        // Lerp towards −Q₁ passes nearer the origin than towards Q₁: the longer chord.
        let (m, end) = Method::Lerp.long_way(b);
        prop_assert!(m.eval(a, end, 0.5).norm() <= Method::Lerp.eval(a, b, 0.5).norm() + 1e-12);
        prop_assert!(qclose(end, -b, 0.0));
        for m in [Method::Nlerp, Method::EulerLerp(qp_core::EulerSequence::ZYX), Method::MatrixLerp] {
            let (same, end) = m.long_way(b);
            prop_assert_eq!(same, m);
            prop_assert!(qclose(end, b, 0.0));
        }
    }
}

#[test]
fn a_great_circle_holds_both_ends_and_stays_on_the_sphere() {
    use qp_core::interp::GreatCircle;
    let a =
        Quat::<f64>::from_axis_angle(Vec3::new(1.0, 2.0, 2.0).normalize().unwrap(), 0.7).unwrap();
    let b = Quat::from_axis_angle(Vec3::new(-1.0, 0.5, 3.0).normalize().unwrap(), 2.1).unwrap();
    let circle = GreatCircle::through(a, b, 1e-9).expect("a circle");
    assert!(
        circle.start.dot(circle.quarter).abs() < 1e-12,
        "not orthogonal"
    );
    let omega = a.dot(b).acos();
    assert!(
        (circle.at(omega) - b).norm() < 1e-12,
        "b is not at the angle Ω"
    );
    assert!(
        (circle.at(std::f64::consts::PI) + a).norm() < 1e-12,
        "−a is not half way round"
    );
    for i in 0..=64 {
        let q = circle.at(f64::from(i) / 64.0 * std::f64::consts::TAU);
        assert!((q.norm() - 1.0).abs() < 1e-12, "off the sphere at {i}");
    }
    // Slerp's arc is part of it.
    let mid = qp_core::interp::slerp(a, b, 0.5, qp_core::Path::Shortest);
    assert!((circle.at(omega / 2.0) - mid).norm() < 1e-12);
}

#[test]
fn no_great_circle_through_a_quaternion_and_itself_or_its_opposite() {
    use qp_core::interp::GreatCircle;
    let a = Quat::<f64>::from_axis_angle(Vec3::Z, 1.0).unwrap();
    assert!(GreatCircle::through(a, a, 1e-9).is_none());
    assert!(GreatCircle::through(a, -a, 1e-9).is_none());
}

#[test]
fn the_rotations_about_an_axis_are_cos_h_plus_sin_h_n() {
    let n = Vec3::<f64>::new(0.0, 0.6, 0.8);
    let circle = qp_core::interp::rotations_about(n);
    for h in [0.0, 0.4, 1.0, std::f64::consts::PI, 5.5] {
        let expected = Quat::from_axis_angle(n, 2.0 * h).unwrap();
        assert!((circle.at(h) - expected).norm() < 1e-12, "h = {h}");
    }
}
