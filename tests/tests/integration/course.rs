//! The exercises in a course: what a Check records for the platform, and the package a
//! teacher downloads for Moodle (the platform's side is tested in the browser, course.mjs).

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use qp_app::course::{self, Connection};
use qp_app::i18n::{EN, Lang};
use qp_app::scorm::{Answer, PassRule, Progress, Version};
use qp_app::{GpuInfo, PlaygroundApp};
use qp_core::exercise::{Kind, Problem};

fn harness(size: (f32, f32)) -> Harness<'static, PlaygroundApp> {
    let render_state = qp_tests::lavapipe_render_state();
    let gpu = GpuInfo::install(&render_state);
    let mut app = PlaygroundApp::new(Lang::En, gpu);
    assert!(app.select_lesson("exercises"));
    app.set_lesson_list(false);
    let mut h = qp_tests::app_harness(app, size, render_state);
    h.run();
    h
}

/// The composition exercise the browser suites answer too (`tests/browser/exercise.json`):
/// its link, a mistake (the other order) and the answer.
fn the_exercise() -> (&'static str, String, String) {
    let p = Problem::generate(Kind::Compose, 500);
    let [q1, q2] = p.operands;
    let numbers = |q: [f64; 4]| q.map(|c| format!("{c:.4}")).join(",");
    (
        "v=1&l=exercises&ex=00010&n=1&seed=5",
        numbers((q1 * q2).to_wxyz()),
        numbers(p.answer()),
    )
}

#[test]
fn in_a_course_each_check_is_recorded_with_the_answer_and_the_named_mistake() {
    let (link, mistake, answer) = the_exercise();
    let mut h = harness((1000.0, 640.0));
    course::set_connection(&h.ctx, Connection::Connected);
    assert!(
        h.state_mut()
            .apply_link(&format!("{link}&a0={mistake}"))
            .is_empty()
    );
    h.run_steps(2);
    assert!(h.query_by_label(EN.ex_course_connected).is_some());
    h.get_by_label(EN.ex_check).click();
    h.run_steps(2);
    let checks = course::take_checks(&h.ctx);
    assert_eq!(checks.len(), 1, "{checks:?}");
    let wrong = &checks[0];
    assert_eq!(wrong.id, "ex1-compose");
    let typed: Vec<String> = mistake
        .split(',')
        .map(|n| n.parse::<f32>().unwrap().to_string())
        .collect();
    assert_eq!(wrong.answer, Answer::Numbers(typed));
    assert!(!wrong.correct);
    assert!(wrong.said.contains(EN.ex_m_order), "{}", wrong.said);
    assert_eq!(
        wrong.progress,
        Progress {
            right: 0,
            tried: 1,
            total: 1
        }
    );
    // A student inside the course is not offered a package of it.
    assert!(h.query_by_label(EN.ex_scorm_download).is_none());

    assert!(
        h.state_mut()
            .apply_link(&format!("{link}&a0={answer}"))
            .is_empty()
    );
    h.run_steps(2);
    h.get_by_label(EN.ex_check).click();
    h.run_steps(2);
    let checks = course::take_checks(&h.ctx);
    assert!(checks.len() == 1 && checks[0].correct, "{checks:?}");
    assert_eq!(checks[0].progress.right, 1);
    assert!(
        course::take_checks(&h.ctx).is_empty(),
        "a Check is reported once"
    );

    // Outside a course nothing is kept.
    course::set_connection(&h.ctx, Connection::None);
    h.get_by_label(EN.ex_check).click();
    h.run_steps(2);
    assert!(course::take_checks(&h.ctx).is_empty());
}

#[test]
fn a_teacher_downloads_the_set_for_moodle_without_the_answers() {
    let (link, _, answer) = the_exercise();
    let mut h = harness((1000.0, 1100.0));
    assert!(
        h.state_mut()
            .apply_link(&format!("{link}&a0={answer}&ck=1"))
            .is_empty()
    );
    h.run_steps(2);
    h.get_by_label(EN.ex_scorm_download).click();
    h.run_steps(2);
    let request = course::take_package_request(&h.ctx).expect("a package asked for");
    assert_eq!(request.course.version, Version::Scorm12);
    assert_eq!(request.course.rule, PassRule::AllRight);
    let package = request.package(Lang::Fr);
    assert_eq!(
        package.start,
        "v=1&l=exercises&lang=fr&ex=000100000000&n=1&seed=5"
    );
    assert_eq!(package.title, qp_app::i18n::FR.ex_scorm_title);
    assert!(h.query_by_label(EN.ex_scorm_making).is_some());
    course::set_package_status(&h.ctx, course::PackageStatus::Failed("no page".to_owned()));
    h.run_steps(2);
    assert!(
        h.query_by_label(&EN.ex_scorm_failed.replace("{why}", "no page"))
            .is_some()
    );
    course::set_package_status(&h.ctx, course::PackageStatus::Saved(package.file_name()));
    h.run_steps(2);
    h.snapshot_options("exercises_moodle", &qp_tests::snapshot_options());

    // The other version, decided once every exercise is checked (at the default 80 % right).
    h.get_by_label("SCORM 2004").click();
    h.get_by_label(EN.ex_scorm_pass_tried).click();
    h.run_steps(2);
    h.get_by_label(EN.ex_scorm_download).click();
    h.run_steps(2);
    let request = course::take_package_request(&h.ctx).expect("a second package");
    assert_eq!(request.course.version, Version::Scorm2004);
    assert_eq!(request.course.rule, PassRule::AllTried { mastery: 80 });
}
