//! Round trips between representations: quaternion, matrix, axis–angle, rotation vector, 2D complex.

use std::f64::consts::PI;

use proptest::prelude::*;
use qp_core::{AxisAngle, Complex, Quat, RotationVector, Vec2, Vec3};

use crate::common::{cases, qclose, unit_quat, vclose, vec3};

proptest! {
    #![proptest_config(cases(128))]

    #[test]
    fn quat_axis_angle_round_trip(q in unit_quat()) {
        let aa = q.to_axis_angle();
        prop_assert!((0.0..=PI).contains(&aa.angle));
        prop_assert!((aa.axis.length() - 1.0).abs() < 1e-15);
        prop_assert!(qclose(aa.to_quat(), q.canonical(), 1e-12));
        prop_assert!(aa.to_mat3().max_abs_diff(&q.to_mat3()) < 1e-12);
        prop_assert!(aa.to_mat3_textbook().max_abs_diff(&q.to_mat3()) < 1e-12);
    }

    #[test]
    fn axis_angle_quat_round_trip(axis in vec3(), angle in 0.0f64..PI) {
        prop_assume!(axis.length() > 1e-3 && angle > 1e-6);
        let aa = AxisAngle::new(axis, angle).unwrap();
        let back = aa.to_quat().to_axis_angle();
        prop_assert!((back.angle - angle).abs() < 1e-12);
        prop_assert!(vclose(back.axis, aa.axis, 1e-12 / angle.min(PI - angle).max(1e-3)));
    }

    #[test]
    fn rotation_vector_round_trip(q in unit_quat()) {
        let r = RotationVector::from_quat(q);
        prop_assert!(r.angle() <= PI + 1e-15);
        prop_assert!(qclose(r.to_quat(), q.canonical(), 1e-12));
        let aa = r.to_axis_angle();
        prop_assert!(qclose(aa.to_quat(), q.canonical(), 1e-12));
    }

    #[test]
    fn rotation_vector_small_angles(v in vec3(), e in -30i32..-2) {
        let v = v * 10f64.powi(e);
        let r = RotationVector::new(v);
        let back = RotationVector::from_quat(r.to_quat());
        prop_assert!((back.v - v).max_abs() <= 1e-15 * v.max_abs());
    }

    #[test]
    fn rodrigues_forms_agree(axis in vec3(), angle in -7.0f64..7.0, v in vec3()) {
        prop_assume!(axis.length() > 1e-3);
        let aa = AxisAngle::new(axis, angle).unwrap();
        let q = aa.to_quat();
        let want = q.mul_vec3(v);
        prop_assert!(vclose(aa.rotate_rodrigues(v), want, 1e-12));
        prop_assert!(vclose(aa.rotate_textbook(v), want, 1e-12));
        prop_assert!(vclose(aa.rotate_via_matrix(v), want, 1e-12));
    }

    #[test]
    fn f32_round_trips(q in unit_quat()) {
        let q = q.cast::<f32>();
        let qc = q.canonical();
        let close = |a: Quat<f32>, b: Quat<f32>| (a - b).max_abs() < 1e-5;
        prop_assert!(close(q.to_mat3().to_quat(), qc));
        prop_assert!(close(q.to_axis_angle().to_quat(), qc));
        prop_assert!(close(RotationVector::from_quat(q).to_quat(), qc));
    }

    #[test]
    fn complex_product_composes_2d_rotations(a in -4.0f64..4.0, b in -4.0f64..4.0, x in -5.0f64..5.0, y in -5.0f64..5.0) {
        let (za, zb) = (Complex::from_angle(a), Complex::from_angle(b));
        let v = Vec2::new(x, y);
        let stepwise = zb.rotate(za.rotate(v));
        let once = (zb * za).rotate(v);
        prop_assert!((stepwise - once).length() < 1e-13);
        prop_assert!(((zb * za).norm() - 1.0).abs() < 1e-15);
        // Same as the quaternion rotation about z by a.
        let q = za.to_quat();
        let r = q.mul_vec3(Vec3::new(x, y, 0.0));
        prop_assert!((r.x - za.rotate(v).x).abs() < 1e-13 && (r.y - za.rotate(v).y).abs() < 1e-13);
        prop_assert!(q.same_rotation(Quat::from_axis_angle(Vec3::Z, a).unwrap(), 1e-13));
    }
}

#[test]
fn complex_edge_cases() {
    assert!(Complex::<f64>::new(0.0, 0.0).normalize().is_err());
    assert!(Complex::new(f64::NAN, 0.0).normalize().is_err());
    let z = Complex::new(1e-300, 1e-300).normalize().unwrap();
    assert!((z.angle() - PI / 4.0).abs() < 1e-15);
    let z = Complex::from_angle(0.7f64);
    assert!(((z * z.conjugate()).re - 1.0).abs() < 1e-15);
}

#[test]
fn memory_sizes_are_the_lectures() {
    use std::mem::size_of;
    assert_eq!(size_of::<qp_core::Mat3<f32>>(), 9 * size_of::<f32>());
    assert_eq!(size_of::<Quat<f32>>(), 4 * size_of::<f32>());
    assert_eq!(size_of::<AxisAngle<f32>>(), 4 * size_of::<f32>());
    assert_eq!(size_of::<RotationVector<f32>>(), 3 * size_of::<f32>());
    assert_eq!(size_of::<Complex<f32>>(), 2 * size_of::<f32>());
}

proptest! {
    #![proptest_config(cases(64))]

    /// The lecture's trace route gives Shepperd's quaternion wherever w is not small.
    #[test]
    fn the_trace_route_agrees_with_to_quat_away_from_half_turns(q in unit_quat()) {
        let r = q.to_mat3();
        let expected = r.to_quat();
        match r.quat_by_trace(0.1) {
            Some((w, v)) => {
                prop_assert!(expected.w > 0.1 - 1e-12);
                prop_assert!(qclose(Quat::from_scalar_vector(w, v), expected, 1e-12));
            }
            None => prop_assert!(expected.w <= 0.1 + 1e-12),
        }
    }
}

#[test]
fn the_trace_route_refuses_a_half_turn() {
    let half_turn = Quat::<f64>::from_axis_angle(Vec3::X, std::f64::consts::PI)
        .unwrap()
        .to_mat3();
    assert!(half_turn.quat_by_trace(1e-3).is_none());
    let quarter = Quat::<f64>::from_axis_angle(Vec3::Z, std::f64::consts::FRAC_PI_2).unwrap();
    let (w, v) = quarter
        .to_mat3()
        .quat_by_trace(1e-3)
        .expect("a quarter turn");
    assert!((w - quarter.w).abs() < 1e-12 && (v.z - quarter.z).abs() < 1e-12 && v.x.abs() < 1e-12);
}
