//! The lecture's cost tables, measured by running the crate's own generic code with `Counted`.

use qp_core::cost::{self, CostGroup};
use qp_core::{AxisAngle, Counted, OpCounts, Quat, Vec3, count_ops};

fn row(name: &str) -> OpCounts {
    cost::cost_table()
        .into_iter()
        .find(|r| r.name == name)
        .unwrap_or_else(|| panic!("no row {name}"))
        .counts
}

#[test]
fn lecture_tables_exactly() {
    let l = OpCounts::lecture;
    // Composition of two rotations.
    assert_eq!(row("Rotation matrices"), l(27, 18, 0));
    assert_eq!(row("Rotation matrices").total(), 45);
    assert_eq!(row("Quaternions"), l(16, 12, 0));
    assert_eq!(row("Quaternions").total(), 28);
    assert_eq!(row("Quaternions (scalar/vector form)"), l(16, 12, 0));
    // Rotating one vector.
    assert_eq!(row("Rotation matrix"), l(9, 6, 0));
    assert_eq!(row("Quaternion (via its matrix)"), l(21, 18, 0));
    assert_eq!(row("Quaternion (via its matrix)").total(), 39);
    assert_eq!(row("Axis and angle (via Rodrigues' matrix)"), l(23, 16, 2));
    assert_eq!(row("Axis and angle (via Rodrigues' matrix)").total(), 41);
    for r in cost::cost_table() {
        if r.lecture.is_some() {
            assert!(r.matches_lecture(), "{r:?}");
        }
    }
}

#[test]
fn better_formulas() {
    let l = OpCounts::lecture;
    assert_eq!(row("Quaternion, direct (t = 2 r×v)"), l(15, 15, 0));
    assert_eq!(row("Quaternion, direct"), l(18, 12, 0));
    assert_eq!(
        row("Axis and angle (matrix, shared products)"),
        l(21, 16, 2)
    );
    assert_eq!(
        row("Axis and angle (Rodrigues' vector formula)"),
        l(19, 12, 2)
    );
    assert_eq!(row("Quaternion sandwich"), l(32, 24, 0));
    assert_eq!(row("Quaternion → matrix"), l(12, 12, 0));
    for n in [0u64, 1, 2, 7, 100] {
        assert_eq!(
            cost::rotate_many_cost(n as usize),
            l(9 * n + 12, 6 * n + 12, 0),
            "n = {n}"
        );
    }
    let groups = cost::cost_table()
        .iter()
        .filter(|r| r.group == CostGroup::Composition)
        .count();
    assert_eq!(groups, 3);
}

#[test]
fn counted_runs_the_same_generic_code() {
    // A direct call through the public API, not via the table: the same function, same count.
    let q: Quat<Counted> = Quat::from_axis_angle(Vec3::new(1.0, 2.0, 3.0), 0.5)
        .unwrap()
        .cast();
    let v: Vec3<Counted> = Vec3::new(1.0, 0.0, 0.0).cast();
    let (r, ops) = count_ops(|| q.mul_vec3(v));
    assert_eq!((ops.mul, ops.add), (15, 15));
    // The counted result equals the f64 result bit for bit.
    let q64 = Quat::from_axis_angle(Vec3::new(1.0, 2.0, 3.0), 0.5).unwrap();
    assert_eq!(r.cast::<f64>(), q64.mul_vec3(Vec3::X));
    // Counting nests: the outer count includes the inner.
    let (_, outer) = count_ops(|| {
        let (_, inner) = count_ops(|| q * q);
        assert_eq!(inner.total(), 28);
        q * q
    });
    assert_eq!(outer.total(), 56);
    let aa = AxisAngle {
        axis: Vec3::<Counted>::X,
        angle: Counted(0.3),
    };
    let (_, ops) = count_ops(|| aa.to_quat());
    assert_eq!(ops.trig, 2);
    assert!(ops.to_string().contains("sin/cos"));
}

#[test]
fn memory_table() {
    for r in cost::memory_table() {
        assert_eq!(r.numbers, r.lecture, "{}", r.name);
    }
    let t = cost::format_cost_table(&cost::cost_table());
    assert!(t.contains("= 41") && t.contains("= 28"));
    println!("{t}");
}

#[test]
fn every_extra_row_is_labelled_by_its_counts() {
    use qp_core::cost::{Standing, cost_table};
    let rows = cost_table();
    let standing = |f: &str| {
        let row = rows.iter().find(|r| r.function == f).unwrap();
        row.standing(&rows)
    };
    let via_matrix = rows
        .iter()
        .find(|r| r.function == "Quat::to_mat3 + Mat3::mul_vec3")
        .unwrap()
        .counts
        .total();
    // The sandwich Q(0 + U)Q* costs more than the lecture's quaternion row, the direct formula less.
    let sandwich = rows
        .iter()
        .find(|r| r.function == "Quat::rotate_sandwich")
        .unwrap();
    assert_eq!(
        standing("Quat::rotate_sandwich"),
        Standing::More {
            than: "Quat::to_mat3 + Mat3::mul_vec3",
            by: sandwich.counts.total() - via_matrix
        }
    );
    assert!(matches!(standing("Quat::mul_vec3"), Standing::Fewer { .. }));
    assert!(matches!(
        standing("Quat::rotate_direct"),
        Standing::Fewer { .. }
    ));
    assert_eq!(standing("Quat::to_mat3"), Standing::NoLectureRow);
    assert_eq!(standing("Mat3 * Mat3"), Standing::Lecture { matches: true });
    for r in &rows {
        // Every extra row names a lecture row that exists, or none at all.
        if let Some(f) = r.alternative_to {
            assert!(
                rows.iter().any(|l| l.function == f && l.lecture.is_some()),
                "{f}"
            );
        }
    }
}
