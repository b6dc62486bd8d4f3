//! The representations lesson through AccessKit: typing in one group updates the others;
//! a bad entry is refused with a message, changes nothing, and offers its repair.

use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use qp_app::i18n::Lang;
use qp_app::{GpuInfo, PlaygroundApp};

fn harness() -> Harness<'static, PlaygroundApp> {
    let render_state = qp_tests::lavapipe_render_state();
    let gpu = GpuInfo::install(&render_state);
    let mut app = PlaygroundApp::new(Lang::En, gpu);
    assert!(app.select_lesson("represent"));
    // Tall, so every group of the side panel is on screen.
    let mut h = qp_tests::app_harness(app, (1000.0, 1400.0), render_state);
    h.run();
    h
}

/// Replaces the text of the `index`-th field named `label`.
fn type_into(h: &mut Harness<'static, PlaygroundApp>, label: &str, index: usize, text: &str) {
    h.get_all_by_label(label).nth(index).expect("field").focus();
    h.run();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.run();
    h.get_all_by_label(label)
        .nth(index)
        .expect("field")
        .type_text(text);
    h.run();
}

fn value(h: &Harness<'static, PlaygroundApp>, label: &str, index: usize) -> String {
    h.get_all_by_label(label)
        .nth(index)
        .and_then(|n| n.value())
        .unwrap_or_default()
}

#[test]
fn an_axis_and_an_angle_move_the_quaternion_the_matrix_and_the_euler_angles() {
    let mut h = harness();
    // The fields named x: the quaternion's, the axis's, the rotation vector's.
    type_into(&mut h, "x", 1, "0");
    type_into(&mut h, "y", 1, "0");
    type_into(&mut h, "z", 1, "1");
    type_into(&mut h, "Angle", 0, "90");
    assert_eq!(value(&h, "w", 0), "0.707107");
    assert_eq!(value(&h, "z", 0), "0.707107");
    assert_eq!(value(&h, "row 1", 1), "−1");
    assert_eq!(value(&h, "z", 2), "90");
    // ZYX: a quarter turn of yaw.
    assert_eq!(value(&h, "1st, about Z (moving axis)", 0), "90");
}

#[test]
fn a_bad_entry_is_refused_and_a_non_unit_quaternion_can_be_normalised() {
    let mut h = harness();
    let before = value(&h, "row 1", 0);
    type_into(&mut h, "Angle", 0, "NaN");
    assert!(h.query_by_label_contains("not finite").is_some());
    assert_eq!(
        value(&h, "row 1", 0),
        before,
        "a NaN entry changed the matrix"
    );
    type_into(&mut h, "Angle", 0, "abc");
    assert!(h.query_by_label_contains("Not a number").is_some());
    assert_eq!(
        value(&h, "row 1", 0),
        before,
        "a refused entry changed the matrix"
    );
    type_into(&mut h, "w", 0, "1");
    type_into(&mut h, "x", 0, "1");
    type_into(&mut h, "y", 0, "0");
    type_into(&mut h, "z", 0, "0");
    assert!(h.query_by_label_contains("Not a unit quaternion").is_some());
    h.get_by_label("Normalise").click();
    h.run();
    assert_eq!(value(&h, "w", 0), "0.707107");
    assert_eq!(value(&h, "x", 0), "0.707107");
    assert_eq!(value(&h, "row 2", 2), "−1");
    assert!(h.query_by_label_contains("Not a unit quaternion").is_none());
}

#[test]
fn gimbal_lock_is_announced_when_the_middle_angle_reaches_its_limit() {
    let mut h = harness();
    assert!(h.query_by_label_contains("Gimbal lock:").is_none());
    h.get_by_label("Show gimbal lock").click();
    h.run_steps(3);
    assert!(h.query_by_label_contains("Gimbal lock:").is_some());
    assert_eq!(value(&h, "2nd, about Y (moving axis)", 0), "90");
    // While the demonstration swings the aeroplane, the numbers of what is drawn follow.
    let drawn = qp_app::i18n::EN.gimbal_drawn;
    let first = h.get_by_label_contains(drawn).accesskit_node().value();
    h.run_steps(10);
    let later = h.get_by_label_contains(drawn).accesskit_node().value();
    assert_ne!(
        first, later,
        "the drawn angles did not follow the aeroplane"
    );
}
