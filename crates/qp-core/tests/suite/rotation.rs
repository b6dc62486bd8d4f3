//! Rotations by unit quaternions: the half angle, three ways to rotate, composition, double cover.

use std::f64::consts::{FRAC_PI_2, PI};

use proptest::prelude::*;
use qp_core::{Mat3, Quat, RotationError, Vec3};

use crate::common::{cases, qclose, unit_quat, vclose, vec3};

#[test]
fn cos_phi_plus_sin_phi_n_rotates_by_two_phi() {
    // Slide: Q = cos Φ + sin Φ N represents R[N, 2Φ].
    let phi = 0.3f64;
    let n = Vec3::new(0.0, 0.0, 1.0);
    let q = Quat::from_scalar_vector(phi.cos(), n * phi.sin());
    let v = q.rotate_sandwich(Vec3::X);
    assert!(vclose(
        v,
        Vec3::new((2.0 * phi).cos(), (2.0 * phi).sin(), 0.0),
        1e-15
    ));
    assert!((q.angle() - 2.0 * phi).abs() < 1e-15);
}

proptest! {
    #![proptest_config(cases(128))]

    #[test]
    fn three_ways_to_rotate_agree(q in unit_quat(), v in vec3()) {
        let a = q.rotate_sandwich(v);
        let b = q.rotate_direct(v);
        let c = q.to_mat3().mul_vec3(v);
        let d = q.mul_vec3(v);
        prop_assert!(vclose(a, b, 1e-13));
        prop_assert!(vclose(a, c, 1e-13));
        prop_assert!(vclose(a, d, 1e-13));
        prop_assert!((d.length() - v.length()).abs() < 1e-12);
    }

    #[test]
    fn r1_then_r2_is_q2_q1(q1 in unit_quat(), q2 in unit_quat(), v in vec3()) {
        // Slide: "si on applique R1 de quaternion Q1 puis R2 de quaternion Q2 → Q2Q1".
        let stepwise = q2.mul_vec3(q1.mul_vec3(v));
        prop_assert!(vclose((q2 * q1).mul_vec3(v), stepwise, 1e-12));
        let m = q2.to_mat3() * q1.to_mat3();
        prop_assert!(m.max_abs_diff(&(q2 * q1).to_mat3()) < 1e-14);
        prop_assert!(vclose(m.mul_vec3(v), stepwise, 1e-12));
        // And not Q1Q2 in general: the order matters as for matrices.
    }

    #[test]
    fn q_and_minus_q_are_the_same_rotation(q in unit_quat(), v in vec3()) {
        prop_assert!(vclose(q.mul_vec3(v), (-q).mul_vec3(v), 1e-13));
        prop_assert!(q.to_mat3().max_abs_diff(&(-q).to_mat3()) == 0.0);
        let c = q.canonical();
        prop_assert!(c.w >= 0.0);
        prop_assert_eq!(c, (-q).canonical());
        prop_assert!(q.same_rotation(-q, 1e-15));
    }

    #[test]
    fn batch_rotation_matches_single(q in unit_quat(), vs in proptest::collection::vec(vec3(), 0..20)) {
        let mut out = vs.clone();
        q.rotate_vectors(&mut out);
        for (a, b) in out.iter().zip(&vs) {
            prop_assert!(vclose(*a, q.mul_vec3(*b), 1e-13));
        }
    }

    #[test]
    fn matrix_to_quat_round_trip(q in unit_quat()) {
        let back = q.to_mat3().to_quat();
        prop_assert!(qclose(back, q.canonical(), 1e-14));
        prop_assert!(back.w >= 0.0);
    }
}

#[test]
fn matrix_to_quat_is_robust_for_every_trace_sign() {
    // Trace 3 (identity), ~1 + 2cos θ for θ near π (negative trace), and each diagonal largest.
    let cases = [
        (Vec3::X, 0.0),
        (Vec3::X, 0.1),
        (Vec3::new(1.0, 1.0, 1.0), 2.0),
        (Vec3::X, PI),
        (Vec3::Y, PI),
        (Vec3::Z, PI),
        (Vec3::new(1.0, 1e-9, 0.0), PI - 1e-9),
        (Vec3::new(0.0, 1.0, 1.0), PI),
        (Vec3::new(1.0, -2.0, 3.0), 3.0),
    ];
    for (axis, angle) in cases {
        let q = Quat::from_axis_angle(axis, angle).unwrap();
        let back = q.to_mat3().to_quat();
        assert!(back.same_rotation(q, 1e-15), "{axis:?} {angle}");
        assert!((back.norm() - 1.0).abs() < 1e-15);
    }
}

#[test]
fn axis_angle_edge_cases() {
    for axis in [Vec3::X, Vec3::Y, Vec3::Z, -Vec3::Z] {
        // Angle 0: identity, axis undefined.
        let q = Quat::from_axis_angle(axis, 0.0).unwrap();
        assert_eq!(q, Quat::IDENTITY);
        assert_eq!(q.axis(), None);
        let aa = q.to_axis_angle();
        assert!(aa.is_identity() && aa.axis == Vec3::X);
        // Angle π: a half turn, w = 0, the axis is recovered up to sign.
        let q = Quat::from_axis_angle(axis, PI).unwrap();
        let aa = q.to_axis_angle();
        assert!((aa.angle - PI).abs() < 1e-15);
        assert!(vclose(aa.axis, axis, 1e-15) || vclose(aa.axis, -axis, 1e-15));
        // Angle 2π: −1, the same rotation as the identity (double cover).
        let q = Quat::from_axis_angle(axis, 2.0 * PI).unwrap();
        assert!(qclose(q, -Quat::IDENTITY, 1e-15));
        assert!(q.same_rotation(Quat::IDENTITY, 1e-15));
        assert!(q.to_axis_angle().angle < 1e-15);
        assert!(vclose(
            q.mul_vec3(Vec3::new(1.0, 2.0, 3.0)),
            Vec3::new(1.0, 2.0, 3.0),
            1e-15
        ));
        // Quarter turn about each coordinate axis maps the next axis as the right-hand rule says.
        let q = Quat::from_axis_angle(axis, FRAC_PI_2).unwrap();
        assert!((q.to_mat3().determinant() - 1.0).abs() < 1e-15);
    }
    let q = Quat::from_axis_angle(Vec3::X, FRAC_PI_2).unwrap();
    assert!(vclose(q.mul_vec3(Vec3::Y), Vec3::Z, 1e-15));
    let q = Quat::from_axis_angle(Vec3::Y, FRAC_PI_2).unwrap();
    assert!(vclose(q.mul_vec3(Vec3::Z), Vec3::X, 1e-15));
    // Non-unit, tiny and huge axes are normalised.
    for s in [1e-300, 1e-20, 3.0, 1e20, 1e300] {
        let q = Quat::from_axis_angle(Vec3::new(0.0, s, s), 1.0).unwrap();
        let r = Quat::from_axis_angle(Vec3::new(0.0, 1.0, 1.0), 1.0).unwrap();
        assert!(qclose(q, r, 1e-15), "{s}");
    }
    // Angles beyond 2π and tiny angles.
    let q = Quat::from_axis_angle(Vec3::Z, 1e-30f64).unwrap();
    assert!((q.to_axis_angle().angle - 1e-30).abs() < 1e-45);
    let q = Quat::from_axis_angle(Vec3::Z, 2.0 * PI + 0.5).unwrap();
    assert!((q.to_axis_angle().angle - 0.5).abs() < 1e-14);
    // Bad input is refused.
    assert_eq!(
        Quat::from_axis_angle(Vec3::ZERO, 1.0),
        Err(RotationError::ZeroVector)
    );
    assert_eq!(
        Quat::from_axis_angle(Vec3::X, f64::NAN),
        Err(RotationError::NonFinite)
    );
    assert_eq!(
        Quat::from_axis_angle(Vec3::new(f64::INFINITY, 0.0, 0.0), 1.0),
        Err(RotationError::NonFinite)
    );
}

#[test]
fn try_from_mat3_refuses_non_rotations() {
    let scaled = Mat3::<f64>::IDENTITY * 2.0;
    let e = Quat::try_from_mat3(&scaled, 1e-9).unwrap_err();
    assert!(matches!(e, RotationError::NotARotation { .. }));
    assert!(e.to_string().contains("not a rotation"));
    let mut reflect = Mat3::<f64>::IDENTITY;
    reflect.m[2][2] = -1.0;
    assert!(Quat::try_from_mat3(&reflect, 1e-9).is_err());
    let mut nan = Mat3::<f64>::IDENTITY;
    nan.m[0][1] = f64::NAN;
    assert_eq!(
        Quat::try_from_mat3(&nan, 1e-9),
        Err(RotationError::NonFinite)
    );
    let q = Quat::from_axis_angle(Vec3::new(1.0, 2.0, 3.0), 1.0).unwrap();
    assert!(
        Quat::try_from_mat3(&q.to_mat3(), 1e-12)
            .unwrap()
            .same_rotation(q, 1e-15)
    );
}

#[test]
fn non_unit_sandwich_scales_by_norm_squared() {
    let q = Quat::from_axis_angle(Vec3::Z, 1.0f64).unwrap() * 0.5;
    let v = Vec3::new(1.0, 2.0, 3.0);
    assert!((q.rotate_sandwich(v).length() - 0.25 * v.length()).abs() < 1e-14);
    assert!(vclose(
        q.sandwich_matrix().mul_vec3(v),
        q.rotate_sandwich(v),
        1e-15
    ));
}

#[test]
fn f32_path_agrees_with_f64() {
    let q = Quat::from_axis_angle(Vec3::new(1.0, -2.0, 0.5), 2.5).unwrap();
    let v = Vec3::new(0.3, 0.1, -0.9);
    let r64 = q.mul_vec3(v);
    let r32 = q.cast::<f32>().mul_vec3(v.cast());
    assert!((r32.cast::<f64>() - r64).max_abs() < 1e-6);
    let m32 = q.cast::<f32>().to_mat3();
    assert!(m32.to_quat().cast::<f64>().same_rotation(q, 1e-6));
}

#[test]
fn extreme_inputs_never_produce_nan() {
    use qp_core::{EulerSequence, RotationVector};
    for s in [1e-300f64, 1e-30, 1e30, 1e300] {
        let v = Vec3::new(s, -2.0 * s, 0.5 * s);
        assert!((v.normalize().unwrap().length() - 1.0).abs() < 1e-15, "{s}");
        let q = RotationVector::new(v).to_quat();
        assert!(q.is_finite() && (q.norm() - 1.0).abs() < 1e-15, "{s}");
        let q = Quat::from_axis_angle(v, s.min(1e15)).unwrap();
        assert!(q.is_finite() && (q.norm() - 1.0).abs() < 1e-15, "{s}");
        let q = Quat::new(s, s, -s, 0.1 * s).normalize().unwrap();
        assert!(q.to_mat3().is_finite() && q.to_axis_angle().angle.is_finite());
        for seq in EulerSequence::all() {
            let e = Quat::from_euler(seq, [s.min(1e6), 0.3, -s.min(1e6)]).to_euler(seq);
            assert!(e.angles.iter().all(|a| a.is_finite()), "{seq} {s}");
        }
    }
    // Non-unit input to the conversions: the rotation part is used.
    let q = Quat::new(2.0, 0.0, 0.0, 2.0);
    let aa = q.to_axis_angle();
    assert!((aa.angle - FRAC_PI_2).abs() < 1e-15 && vclose(aa.axis, Vec3::Z, 1e-15));
    assert!((q.angle() - FRAC_PI_2).abs() < 1e-15);
    // NaN in is refused or stays visible, never silently becomes a rotation.
    assert!(Quat::new(f64::NAN, 0.0, 0.0, 1.0).normalize().is_err());
    assert!(
        !RotationVector::new(Vec3::new(f64::NAN, 0.0, 0.0))
            .to_quat()
            .is_finite()
    );
}

#[test]
fn the_logarithm_of_a_huge_or_tiny_quaternion_is_finite() {
    for scale in [1e300, 1e-300, f64::MAX / 4.0, 1e-310] {
        let q = Quat::new(scale, scale, 0.0, 0.0);
        let l = q.log().unwrap();
        let expected = (2.0_f64.sqrt() * scale).ln();
        assert!(
            l.w.is_finite() && (l.w - expected).abs() < 1e-9 * expected.abs(),
            "{scale}: {l:?}"
        );
        assert!(
            (l.x - std::f64::consts::FRAC_PI_4).abs() < 1e-12,
            "{scale}: {l:?}"
        );
    }
}

#[test]
fn a_power_belongs_to_the_quaternion_not_to_its_rotation() {
    let q = Quat::<f64>::from_axis_angle(Vec3::new(0.0, 0.0, 1.0), 1.0).unwrap();
    // −Q is the same rotation, but its half power is not the same rotation as Q's.
    let (a, b) = (q.powf(0.5), (-q).powf(0.5));
    assert!(!a.same_rotation(b, 1e-6));
    assert!((a.angle() - 0.5).abs() < 1e-12);
    // The canonical sign gives the rotation's power, whichever sign one starts from.
    assert!((-q).canonical().powf(0.5).same_rotation(a, 1e-12));
}

proptest! {
    #![proptest_config(cases(256))]

    #[test]
    fn the_axis_and_angle_as_written_keep_the_sign_and_the_rotation(q in unit_quat(), scale in 0.01f64..100.0) {
        let (axis, angle) = qp_core::AxisAngle::as_written(q * scale);
        let axis = axis.expect("a random quaternion has a vector part");
        prop_assert!((0.0..=2.0 * PI).contains(&angle));
        // The same quaternion back, sign included (not only the same rotation).
        let back = Quat::from_axis_angle(axis, angle).unwrap();
        prop_assert!(qclose(back, q, 1e-12), "{back:?} vs {q:?}");
        // −Q: the other way round, 2π − θ about −N.
        let (minus_axis, minus_angle) = qp_core::AxisAngle::as_written(-q);
        prop_assert!(vclose(minus_axis.unwrap(), -axis, 1e-12));
        prop_assert!((minus_angle - (2.0 * PI - angle)).abs() < 1e-12);
    }
}

#[test]
fn the_identity_as_written_has_no_axis_and_its_negative_is_a_full_turn() {
    assert_eq!(
        qp_core::AxisAngle::as_written(Quat::<f64>::IDENTITY),
        (None, 0.0)
    );
    assert_eq!(
        qp_core::AxisAngle::as_written(-Quat::<f64>::IDENTITY),
        (None, 2.0 * PI)
    );
}

#[test]
fn normalize_or_falls_back_only_without_a_direction() {
    let v = Vec3::new(3.0_f32, 0.0, 4.0);
    assert_eq!(v.normalize_or(Vec3::Z), Vec3::new(0.6, 0.0, 0.8));
    for bad in [
        Vec3::ZERO,
        Vec3::new(f32::NAN, 1.0, 0.0),
        Vec3::new(f32::INFINITY, 0.0, 0.0),
    ] {
        assert_eq!(bad.normalize_or(Vec3::Y), Vec3::Y, "{bad:?}");
    }
}

proptest! {
    #![proptest_config(cases(256))]

    #[test]
    fn stereographic_images_lie_at_the_distance_the_pole_gives(q in unit_quat()) {
        // From −1: ‖p‖² = (1 − w)/(1 + w); from −k the same with z. Both invert exactly.
        if let Some(p) = q.stereographic(1e-6) {
            prop_assert!((p.length_squared() - (1.0 - q.w) / (1.0 + q.w)).abs() < 1e-9 * (1.0 + p.length_squared()));
            let r2 = p.length_squared();
            let back = Quat::from_scalar_vector((1.0 - r2) / (1.0 + r2), p * (2.0 / (1.0 + r2)));
            prop_assert!(qclose(back, q, 1e-9));
        }
        if let Some(p) = q.stereographic_from_minus_k(1e-6) {
            prop_assert!((p.length_squared() - (1.0 - q.z) / (1.0 + q.z)).abs() < 1e-9 * (1.0 + p.length_squared()));
        }
    }
}

#[test]
fn stereographic_poles_and_half_turns() {
    assert_eq!(Quat::<f64>::IDENTITY.stereographic(1e-9), Some(Vec3::ZERO));
    assert_eq!((-Quat::<f64>::IDENTITY).stereographic(1e-9), None);
    let half_turn = Quat::new(0.0_f64, 0.6, 0.0, 0.8);
    assert!((half_turn.stereographic(1e-9).unwrap().length() - 1.0).abs() < 1e-15);
    assert_eq!(
        Quat::<f64>::IDENTITY.stereographic_from_minus_k(1e-9),
        Some(Vec3::X)
    );
    assert_eq!(
        Quat::new(0.0, 0.0, 0.0, -1.0).stereographic_from_minus_k(1e-9),
        None
    );
}
