//! Euler angles: all 24 conventions, parsing, round trips and exact gimbal lock.

use std::f64::consts::{FRAC_PI_2, PI};

use proptest::prelude::*;
use qp_core::euler::{Axis, EulerSequence};
use qp_core::{Mat3, Quat, RotationError, Vec3};

use crate::common::{cases, unit_quat};

#[test]
fn parses_all_24_names() {
    let all = EulerSequence::all();
    assert_eq!(all.len(), 24);
    for s in &all {
        let name = s.to_string();
        assert_eq!(name.parse::<EulerSequence>().unwrap(), *s);
        assert_eq!(s.intrinsic, name.chars().all(|c| c.is_ascii_uppercase()));
    }
    assert_eq!(all.iter().filter(|s| s.is_tait_bryan()).count(), 12);
    for bad in ["", "xy", "xyzx", "xXz", "xxz", "XYY", "abc", "x y"] {
        let e = bad.parse::<EulerSequence>().unwrap_err();
        assert!(matches!(e, RotationError::InvalidEulerSequence(_)), "{bad}");
        assert!(e.to_string().contains("invalid Euler sequence"), "{bad}");
    }
    let s: EulerSequence = "zxz".parse().unwrap();
    assert_eq!(s.axes, [Axis::Z, Axis::X, Axis::Z]);
    assert!(!s.intrinsic && !s.is_tait_bryan());
}

#[test]
fn conventions_mean_what_scipy_says() {
    let (a, b, c) = (0.3, -0.5, 1.2);
    let rx = |t| Mat3::from_axis_index(0, t);
    let ry = |t| Mat3::from_axis_index(1, t);
    let rz = |t| Mat3::from_axis_index(2, t);
    // Intrinsic "XYZ": R = Rx(a) Ry(b) Rz(c); extrinsic "xyz": R = Rz(c) Ry(b) Rx(a).
    let i: EulerSequence = "XYZ".parse().unwrap();
    let e: EulerSequence = "xyz".parse().unwrap();
    assert!(Mat3::from_euler(i, [a, b, c]).max_abs_diff(&(rx(a) * ry(b) * rz(c))) < 1e-15);
    assert!(Mat3::from_euler(e, [a, b, c]).max_abs_diff(&(rz(c) * ry(b) * rx(a))) < 1e-15);
    // Intrinsic "ABC" (α, β, γ) = extrinsic "cba" (γ, β, α).
    for s in EulerSequence::all() {
        let q1 = Quat::from_euler(s, [a, b, c]);
        let q2 = Quat::from_euler(s.reversed(), [c, b, a]);
        assert!(q1.same_rotation(q2, 1e-15), "{s}");
        assert!(
            Mat3::from_euler(s, [a, b, c]).max_abs_diff(&q1.to_mat3()) < 1e-15,
            "{s}"
        );
    }
}

fn in_range(s: EulerSequence, a: [f64; 3]) -> bool {
    let outer = |x: f64| x > -PI && x <= PI;
    let mid = if s.is_tait_bryan() {
        (-FRAC_PI_2..=FRAC_PI_2).contains(&a[1])
    } else {
        (0.0..=PI).contains(&a[1])
    };
    outer(a[0]) && outer(a[2]) && mid
}

proptest! {
    #![proptest_config(cases(64))]

    #[test]
    fn angles_round_trip_away_from_gimbal_lock(
        a in -3.1f64..3.1, b in 0.01f64..0.99, c in -3.1f64..3.1, seq in 0usize..24
    ) {
        let s = EulerSequence::all()[seq];
        // Middle angle at least ~0.03 rad away from the singularities.
        let b = if s.is_tait_bryan() { (b - 0.5) * 3.0 } else { b * 3.08 + 0.03 };
        let q = Quat::from_euler(s, [a, b, c]);
        let e = q.to_euler(s);
        prop_assert!(!e.gimbal_lock);
        prop_assert!(in_range(s, e.angles));
        for k in 0..3 {
            prop_assert!((e.angles[k] - [a, b, c][k]).abs() < 1e-12, "{} {:?} {:?}", s, e.angles, [a, b, c]);
        }
    }

    #[test]
    fn rotation_round_trips_for_any_rotation(q in unit_quat(), seq in 0usize..24) {
        let s = EulerSequence::all()[seq];
        let e = q.to_euler(s);
        prop_assert!(in_range(s, e.angles));
        prop_assert!(Quat::from_euler(s, e.angles).same_rotation(q, 1e-12));
    }

    #[test]
    fn f32_angles_round_trip(a in -3.1f32..3.1, b in 0.1f32..0.9, c in -3.1f32..3.1, seq in 0usize..24) {
        let s = EulerSequence::all()[seq];
        let b = if s.is_tait_bryan() { (b - 0.5) * 3.0 } else { b * 3.0 + 0.07 };
        let e = Quat::from_euler(s, [a, b, c]).to_euler(s);
        for k in 0..3 {
            prop_assert!((e.angles[k] - [a, b, c][k]).abs() < 1e-5, "{} {:?}", s, e.angles);
        }
    }

    #[test]
    fn exact_gimbal_lock_every_sequence(a in -3.0f64..3.0, c in -3.0f64..3.0, seq in 0usize..24, up in any::<bool>()) {
        let s = EulerSequence::all()[seq];
        let b = match (s.is_tait_bryan(), up) {
            (true, true) => FRAC_PI_2,
            (true, false) => -FRAC_PI_2,
            (false, true) => 0.0,
            (false, false) => PI,
        };
        let q = Quat::from_euler(s, [a, b, c]);
        let e = q.to_euler(s);
        prop_assert!(e.gimbal_lock, "{} {:?}", s, e.angles);
        prop_assert_eq!(e.angles[2], 0.0); // the documented choice: third angle = 0
        prop_assert!((e.angles[1] - b).abs() < 1e-7);
        prop_assert!(Quat::from_euler(s, e.angles).same_rotation(q, 1e-12));
        // Same in f32: the rotation round-trips within 1e-5.
        let q32 = Quat::from_euler(s, [a as f32, b as f32, c as f32]);
        let e32 = q32.to_euler(s);
        prop_assert!(e32.gimbal_lock);
        prop_assert!(Quat::from_euler(s, e32.angles).same_rotation(q32, 1e-5));
    }
}

#[test]
fn gimbal_lock_of_yaw_pitch_roll() {
    // Pitch = +90°: yaw and roll turn about the same line; only yaw − roll … is determined.
    let s: EulerSequence = "ZYX".parse().unwrap();
    let q = Quat::from_euler(s, [0.4, FRAC_PI_2, 0.1]);
    let e = q.to_euler(s);
    assert!(e.gimbal_lock);
    assert!((e.angles[0] - 0.3).abs() < 1e-12, "{:?}", e.angles);
    // Identity in a proper sequence: middle angle 0 is a lock too.
    let e = Quat::<f64>::IDENTITY.to_euler("ZXZ".parse().unwrap());
    assert!(e.gimbal_lock && e.angles == [0.0, 0.0, 0.0]);
    let _ = Vec3::<f64>::X;
}

#[test]
fn named_conventions_are_their_names() {
    for (seq, name) in [
        (EulerSequence::ZYX, "ZYX"),
        (EulerSequence::XYZ, "XYZ"),
        (EulerSequence::ZXZ, "ZXZ"),
    ] {
        assert_eq!(seq.to_string(), name);
        assert_eq!(name.parse::<EulerSequence>().unwrap(), seq);
        assert!(EulerSequence::all().contains(&seq), "{name}");
    }
}

#[test]
fn the_singular_middle_angle_is_where_the_conversion_reports_gimbal_lock() {
    for seq in EulerSequence::all() {
        let singular: f64 = seq.singular_middle_angle();
        assert!(
            (seq.gimbal_lock_closeness(singular) - 1.0).abs() < 1e-15,
            "{seq}"
        );
        // Exactly there, the conversion flags the lock; a degree away it does not.
        let locked = Quat::from_euler(seq, [0.4, singular, -0.7]).to_euler(seq);
        assert!(locked.gimbal_lock, "{seq}");
        let free = Quat::from_euler(seq, [0.4, singular + 1_f64.to_radians(), -0.7]).to_euler(seq);
        assert!(!free.gimbal_lock, "{seq}");
        let closeness = seq.gimbal_lock_closeness(free.angles[1]);
        assert!(closeness > 0.999 && closeness < 1.0, "{seq}: {closeness}");
        // Farthest from the lock, the closeness is 0.
        let far = singular + FRAC_PI_2;
        assert!(seq.gimbal_lock_closeness(far) < 1e-15, "{seq}");
    }
}
