//! Every user-facing string, in English and French.
//!
//! The strings are fields of one struct, so the compiler itself checks that a key
//! exists in both languages: a missing translation does not build.

/// A language of the interface.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Lang {
    /// English.
    #[default]
    En,
    /// French (the lecture's language).
    Fr,
}

impl Lang {
    /// Both languages, in the order the switcher shows them.
    pub const ALL: [Self; 2] = [Self::En, Self::Fr];

    /// The strings of this language.
    #[must_use]
    pub fn strings(self) -> &'static Strings {
        match self {
            Self::En => &EN,
            Self::Fr => &FR,
        }
    }

    /// Picks the language from a BCP 47 tag such as `fr-CA`; anything not French is English.
    #[must_use]
    pub fn from_tag(tag: &str) -> Self {
        if tag.to_ascii_lowercase().starts_with("fr") {
            Self::Fr
        } else {
            Self::En
        }
    }

    /// The code a share link uses: `en` or `fr`.
    #[must_use]
    pub fn code(self) -> &'static str {
        match self {
            Self::En => "en",
            Self::Fr => "fr",
        }
    }

    /// The language of a link's code; `None` for anything else.
    #[must_use]
    pub fn from_code(code: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|l| l.code() == code)
    }

    /// The language's own name, as the switcher shows it.
    #[must_use]
    pub fn native_name(self) -> &'static str {
        match self {
            Self::En => "English",
            Self::Fr => "Français",
        }
    }
}

/// The user-facing strings of one language.
#[allow(missing_docs, reason = "each field is the UI string its name says")]
#[derive(Debug)]
pub struct Strings {
    // App chrome (lib.rs, viewport.rs, link.rs, num.rs): panel, help, share, link notes.
    /// Numbers are written 0,5 (French) rather than 0.5.
    pub decimal_comma: bool,
    /// Between groups of three digits of a whole number of four digits or more (none in English).
    pub digit_group: Option<&'static str>,
    /// Between numbers of a tuple: ", " in English; " ; " in French, where the comma is the decimal separator.
    pub list_separator: &'static str,
    /// What follows a label before its value: ":" in English, a no-break space and ":" in French.
    pub colon: &'static str,
    /// Opening quotation mark (“ in English, « and a no-break space in French).
    pub quote_open: &'static str,
    /// Closing quotation mark.
    pub quote_close: &'static str,
    pub app_title: &'static str,
    pub lessons: &'static str,
    pub language: &'static str,
    pub backend: &'static str,
    pub msaa: &'static str,
    pub no_gpu: &'static str,
    pub viewport: &'static str,
    pub viewport_hint: &'static str,
    /// Over a picture in a scrolling list on a touch screen, until a tap hands it the finger.
    pub viewport_tap_to_turn: &'static str,
    /// A rotation in words ({angle}, {axis}).
    pub told_turn: &'static str,
    /// Where the aeroplane points ({nose}, {fin}: unit vectors).
    pub told_pose: &'static str,
    /// Said after every 3D view's description: how the keyboard turns it.
    pub view_keys: &'static str,
    /// A plot in words, first sentence ({x}: the x axis, {from}, {to}).
    pub plot_told: &'static str,
    /// One curve of a plot ({name}, {first}, {last}, {max}).
    pub plot_told_series: &'static str,
    /// Where a plot's cursor stands ({x}).
    pub plot_told_cursor: &'static str,
    pub help: &'static str,
    pub help_title: &'static str,
    pub help_space: &'static str,
    pub help_drag: &'static str,
    pub help_wheel: &'static str,
    pub help_double_click: &'static str,
    pub help_arrows: &'static str,
    pub help_reset: &'static str,
    pub help_touch: &'static str,
    /// The phone's menu (lessons, language, help) and its controls sheet's toggle.
    pub menu: &'static str,
    pub controls_show: &'static str,
    pub controls_hide: &'static str,
    /// The compact layout's side panel: fold it away, bring it back.
    pub panel_hide: &'static str,
    pub panel_show: &'static str,
    /// The landmark of the side panel or the phone's sheet, for a screen reader's list of
    /// regions.
    pub controls_region: &'static str,
    /// A link that plays, opened paused because the system asks for reduced motion.
    pub reduced_motion_paused: &'static str,
    pub close: &'static str,
    pub reset: &'static str,
    /// The lesson's own starting state, whatever link opened it.
    pub reset_defaults: &'static str,
    /// The checkbox that enlarges every text, and its hover text.
    pub large_text: &'static str,
    pub large_text_hint: &'static str,
    /// `render-link` with several frames of a paused link.
    pub render_plays_paused_link: &'static str,
    pub share: &'static str,
    pub copy_link: &'static str,
    pub copy_embed: &'static str,
    pub copied: &'static str,
    pub embed_code: &'static str,
    pub share_hint: &'static str,
    pub open_full: &'static str,
    pub fullscreen_enter: &'static str,
    pub fullscreen_exit: &'static str,
    pub embed_options: &'static str,
    pub embed_full_link: &'static str,
    pub embed_fullscreen: &'static str,
    pub embed_lock: &'static str,
    pub embed_strip: &'static str,
    pub embed_values: &'static str,
    pub compose_views: &'static str,
    pub link_notes_title: &'static str,
    pub link_notes_rest: &'static str,
    pub dismiss: &'static str,
    pub note_too_long: &'static str,
    pub note_future_version: &'static str,
    pub note_bad_version: &'static str,
    pub note_unknown_lesson: &'static str,
    pub note_unknown_key: &'static str,
    pub note_unreadable: &'static str,
    pub note_out_of_range: &'static str,
    pub note_zero_axis: &'static str,
    pub typed_empty: &'static str,
    pub typed_refused: &'static str,
    pub typed_clamped: &'static str,
    pub note_normalised: &'static str,
    pub note_repeated: &'static str,
    pub bytes: &'static str,
    pub save_png: &'static str,
    pub record_video: &'static str,
    pub recording: &'static str,

    // Page loader (web/loader.js, through the generated web/strings.js): before the app runs.
    /// Before the bytes loaded so far: "Loading 1.2 MB / 3.4 MB".
    pub loader_loading: &'static str,
    pub loader_starting: &'static str,
    /// The error screen when no WebGPU or WebGL2 device starts: title, what happened, what to try.
    pub loader_no_gpu_title: &'static str,
    pub loader_no_gpu_what: &'static str,
    pub loader_no_gpu_try: &'static str,
    /// The error screen after a panic or an uncaught error.
    pub loader_crash_title: &'static str,
    pub loader_crash_what: &'static str,
    pub loader_crash_try: &'static str,
    pub loader_restarted_at_start: &'static str,
    /// The error screen when the wasm cannot be fetched or compiled.
    pub loader_load_title: &'static str,
    pub loader_load_what: &'static str,
    pub loader_load_try: &'static str,
    /// The notice while the page restarts after the GPU was lost, and the screen when it
    /// keeps being lost, with its Reload button.
    pub loader_gpu_lost: &'static str,
    pub loader_gpu_lost_title: &'static str,
    pub loader_gpu_lost_what: &'static str,
    pub loader_gpu_lost_try: &'static str,
    pub loader_reload: &'static str,

    // Shared by several lessons: timeline.rs, lessons/common.rs, and what two lessons use.
    pub play: &'static str,
    /// Said to a screen reader when a lesson starts playing, and when it stops.
    pub now_playing: &'static str,
    pub now_paused: &'static str,
    pub pause: &'static str,
    pub speed: &'static str,
    pub step_back: &'static str,
    pub step_back_hint: &'static str,
    pub step_forward: &'static str,
    pub step_forward_hint: &'static str,
    pub looping: &'static str,
    pub axis: &'static str,
    pub axis_x: &'static str,
    pub axis_y: &'static str,
    pub axis_z: &'static str,
    pub axis_gizmo: &'static str,
    pub angle_short: &'static str,
    pub err_zero_axis: &'static str,
    pub err_not_finite: &'static str,
    pub quaternion: &'static str,
    pub legend: &'static str,
    pub legend_axes: &'static str,
    pub legend_plane: &'static str,
    pub presets: &'static str,
    pub choose: &'static str,
    pub start_orientation: &'static str,
    pub end_orientation: &'static str,

    // Lesson complex (lessons/complex2d.rs): 2D, unit complex numbers.
    pub complex_title: &'static str,
    pub complex_intro: &'static str,
    pub extra_turn: &'static str,
    pub complex_swap: &'static str,
    pub complex_commutes: &'static str,
    pub complex_to_3d: &'static str,
    pub complex_canvas: &'static str,
    pub complex_canvas_hint: &'static str,
    /// The complex plane in words ({z1}, {a1}, {z2}, {a2}, {product}, {p}, {ap}).
    pub complex_told: &'static str,
    /// The same while playing ({product}).
    pub complex_told_playing: &'static str,

    // Lesson algebra (lessons/algebra.rs): quaternion algebra.
    pub algebra_title: &'static str,
    pub algebra_intro: &'static str,
    pub table_title: &'static str,
    pub table_hint: &'static str,
    pub why_one: &'static str,
    pub why_square: &'static str,
    /// Why ab = c for a, b, c in cyclic order; `{ab}`, `{abc}`, `{c}` are filled in.
    pub why_cyclic: &'static str,
    /// Why ba = −c when ab = c; `{ba}`, `{ab}`, `{a}`, `{b}`, `{c}` are filled in.
    pub why_anticyclic: &'static str,
    pub product_title: &'static str,
    pub product_hint: &'static str,
    pub scalar_part: &'static str,
    pub vector_part: &'static str,
    pub cross_note: &'static str,
    pub scalar_vector_form: &'static str,
    pub identities_title: &'static str,
    pub identity: &'static str,
    pub left_side: &'static str,
    pub right_side: &'static str,
    pub holds: &'static str,
    pub fails: &'static str,
    pub no_inverse: &'static str,

    // Lesson rotate (lessons/rotation.rs): rotation by a quaternion.
    pub rotation_title: &'static str,
    pub rotation_intro: &'static str,
    pub speed_unit: &'static str,
    pub angle: &'static str,
    pub half_angle: &'static str,
    pub legend_axis_n: &'static str,
    pub ex_title: &'static str,
    pub ex_intro: &'static str,
    pub ex_how: &'static str,
    pub ex_score: &'static str,
    pub ex_teacher: &'static str,
    pub ex_kind_units: &'static str,
    pub ex_kind_product: &'static str,
    pub ex_kind_axis_angle: &'static str,
    pub ex_kind_compose: &'static str,
    pub ex_kind_slerp: &'static str,
    pub ex_prompt_slerp: &'static str,
    pub ex_m_not_normalised: &'static str,
    pub ex_m_long_way: &'static str,
    pub ex_count: &'static str,
    pub ex_new_numbers: &'static str,
    pub ex_share_hint: &'static str,
    pub ex_scorm_title: &'static str,
    pub ex_scorm_heading: &'static str,
    pub ex_scorm_pass_right: &'static str,
    pub ex_scorm_pass_tried: &'static str,
    pub ex_scorm_mastery: &'static str,
    pub ex_scorm_download: &'static str,
    pub ex_scorm_making: &'static str,
    pub ex_scorm_saved: &'static str,
    pub ex_scorm_failed: &'static str,
    pub ex_scorm_no_page: &'static str,
    pub ex_scorm_hint: &'static str,
    pub ex_course_connected: &'static str,
    pub ex_course_not_connected: &'static str,
    pub ex_prompt_units: &'static str,
    pub ex_prompt_product: &'static str,
    pub ex_prompt_axis_angle: &'static str,
    pub ex_prompt_compose: &'static str,
    pub ex_check: &'static str,
    /// An exercise's name in the accessibility tree ({n}: its number).
    pub ex_number: &'static str,
    /// An exercise's picture with a ghost ({target}, {now}: poses).
    pub ex_view_target: &'static str,
    /// One of three pictures of an end orientation ({letter}, {pose}).
    pub ex_view_pick: &'static str,
    /// One of three paths ({letter}, {from}, {to}, {steps}: the turn between successive dots).
    pub ex_view_path: &'static str,
    pub ex_see: &'static str,
    pub polar_half_turn: &'static str,
    pub ex_show: &'static str,
    pub ex_right: &'static str,
    pub ex_right_negated: &'static str,
    pub ex_wrong: &'static str,
    pub ex_wrong_plain: &'static str,
    pub ex_m_order: &'static str,
    pub ex_m_square: &'static str,
    pub ex_axis_x: &'static str,
    pub code_scalar_last: &'static str,
    pub code_scalar_first: &'static str,
    pub code_three_axes: &'static str,
    pub code_unity_frame: &'static str,
    pub ex_m_cross: &'static str,
    pub ex_m_componentwise: &'static str,
    pub ex_m_full_angle: &'static str,
    pub ex_m_doubled_angle: &'static str,
    pub ex_m_degrees: &'static str,
    pub predict_toggle: &'static str,
    pub predict_first: &'static str,
    pub reveal: &'static str,
    pub predict_yours: &'static str,
    pub predict_page: &'static str,
    pub predict_right: &'static str,
    pub predict_wrong: &'static str,
    pub predict_other_order: &'static str,
    pub predict_inverse: &'static str,
    pub predict_not_normalised: &'static str,
    pub predict_other_path: &'static str,
    pub predict_again: &'static str,
    pub ex_other_numbers: &'static str,
    pub quality: &'static str,
    pub quality_full: &'static str,
    pub quality_reduced: &'static str,
    pub quality_reduced_software: &'static str,
    /// `{ms}`: the median time between animated frames that lowered the quality.
    pub quality_reduced_slow: &'static str,
    /// `{ms}`: the median time between animated frames that raised the quality again.
    pub quality_full_fast: &'static str,
    pub quality_toggle: &'static str,
    /// Under the backend: the link's `gpu={api}` chose it.
    pub backend_chosen: &'static str,
    /// Under the backend: WebGL2 chosen by itself in Safari's engine.
    pub backend_webkit: &'static str,
    /// Under the backend: `{why}`, how WebGPU failed at start before the page went on WebGL2.
    pub backend_fell_back: &'static str,
    pub ex_m_scalar_last: &'static str,
    pub ex_kind_ghost: &'static str,
    pub ex_kind_pick_compose: &'static str,
    pub ex_kind_pick_path: &'static str,
    pub ex_kind_matrix: &'static str,
    pub ex_kind_euler: &'static str,
    pub ex_kind_is_rotation: &'static str,
    pub ex_kind_cost: &'static str,
    pub ex_prompt_ghost: &'static str,
    pub ex_prompt_pick_compose: &'static str,
    pub ex_prompt_pick_path: &'static str,
    pub ex_prompt_matrix: &'static str,
    pub ex_prompt_euler: &'static str,
    pub ex_turn_about: &'static str,
    pub ex_axis_own: &'static str,
    pub ex_axis_new: &'static str,
    pub ex_axis_fixed: &'static str,
    pub ex_prompt_is_rotation: &'static str,
    pub ex_prompt_cost: &'static str,
    pub ex_cost_mat_mat: &'static str,
    pub ex_cost_quat_quat: &'static str,
    pub ex_cost_mat_vec: &'static str,
    pub ex_cost_quat_via_mat: &'static str,
    pub ex_cost_axis_angle: &'static str,
    pub ex_yes: &'static str,
    pub ex_no: &'static str,
    pub ex_mul: &'static str,
    pub ex_add: &'static str,
    pub ex_picture: &'static str,
    pub ex_choose_first: &'static str,
    pub ex_m_half_angle: &'static str,
    pub ex_m_inverse: &'static str,
    pub ex_m_radians: &'static str,
    pub ex_m_one_turn: &'static str,
    pub ex_m_euler_path: &'static str,
    pub ex_m_transposed: &'static str,
    pub ex_m_convention: &'static str,
    pub ex_m_reflection: &'static str,
    pub ex_m_not_orthonormal: &'static str,
    pub ex_m_swapped_counts: &'static str,
    pub ex_m_other_method: &'static str,
    pub ex_step_euler: &'static str,
    pub ex_step_path: &'static str,
    pub ex_step_counted: &'static str,
    pub polar_title: &'static str,
    pub polar_intro: &'static str,
    pub polar_zero: &'static str,
    pub polar_no_axis: &'static str,
    pub polar_slide_slip: &'static str,
    pub polar_u: &'static str,
    pub polar_with_conjugate: &'static str,
    pub polar_with_inverse: &'static str,
    pub polar_drawn_smaller: &'static str,
    pub polar_legend: &'static str,
    /// The view in words ({angle}, {n}, {scale}, {u}, {image}).
    pub polar_told: &'static str,
    /// The same with Q⁻¹ ({angle}, {n}, {u}, {image}).
    pub polar_told_inverse: &'static str,
    /// The same for a real Q ({scale}, {u}, {image}).
    pub polar_told_real: &'static str,
    pub show_minus_q: &'static str,
    /// The quaternion's heading while −Q is shown.
    pub quaternion_negated: &'static str,
    pub home_at_360: &'static str,
    pub home_at_720: &'static str,
    /// The rotation view in words ({angle}, {n}, {u}, {image}: U′).
    pub rot_view_told: &'static str,
    /// The same while U′ is to be predicted (it is not told).
    pub rot_view_told_predicting: &'static str,
    /// The same while playing (the angle changes every frame).
    pub rot_view_playing: &'static str,
    pub legend_u: &'static str,

    // Lesson compose (lessons/composition.rs): composition Q2·Q1.
    pub composition_title: &'static str,
    pub composition_intro: &'static str,
    pub preset_x_then_y: &'static str,
    pub preset_x_then_z: &'static str,
    pub preset_half_turns: &'static str,
    pub preset_three: &'static str,
    pub add_rotation: &'static str,
    pub remove_rotation: &'static str,
    pub swap_order: &'static str,
    pub phase: &'static str,
    pub now_applying: &'static str,
    pub now_single: &'static str,
    /// Before the list of the composition's phases.
    pub phases: &'static str,
    /// The composition's checkbox: one camera for both views.
    pub link_cameras: &'static str,
    pub compose_legend_axis: &'static str,
    pub compose_legend_ghost: &'static str,
    pub compose_legend_path: &'static str,
    /// A composition's step in words ({k} of {n}, rotation R{r}, {turn}).
    pub compose_step: &'static str,
    /// The last phase in words ({names}, {turn}).
    pub compose_single_told: &'static str,
    /// The same while predicting ({names}).
    pub compose_single_hidden: &'static str,
    /// The views while playing.
    pub compose_told_playing: &'static str,
    pub from_matrices: &'static str,
    pub single_rotation: &'static str,
    pub about: &'static str,
    pub order_same: &'static str,
    pub order_differs: &'static str,
    pub matrix_sign_note: &'static str,
    pub order_as_set: &'static str,
    pub order_reversed: &'static str,

    // Lesson interpolate (lessons/interpolation.rs): interpolation.
    pub interpolation_title: &'static str,
    pub interpolation_intro: &'static str,
    pub two_orientations: &'static str,
    pub keyframes: &'static str,
    pub long_path: &'static str,
    pub dot_negative: &'static str,
    pub overlay: &'static str,
    pub m_slerp: &'static str,
    pub m_nlerp: &'static str,
    pub m_lerp: &'static str,
    pub m_euler: &'static str,
    pub m_matrix: &'static str,
    /// One method's picture in words ({method}, {t}, {angle}, {total}).
    pub interp_told: &'static str,
    /// Added when the method changes the aeroplane's size ({size}).
    pub interp_told_size: &'static str,
    /// The views while predicting.
    pub interp_told_hidden: &'static str,
    /// The views while playing ({methods}).
    pub interp_told_playing: &'static str,
    /// The keyframe view in words ({k}, {t}, {from}, {to}, {pose}).
    pub interp_told_keys: &'static str,
    pub preset_quarter_turns: &'static str,
    pub preset_big_turn: &'static str,
    pub preset_antipodal: &'static str,
    pub preset_tumble: &'static str,
    pub plot_angle: &'static str,
    pub plot_speed: &'static str,
    /// The interpolation plots' vertical axes.
    pub plot_angle_y: &'static str,
    pub plot_speed_y: &'static str,
    /// A curve that leaves the top of the speed plot: `{name}`, `{max}`.
    pub plot_above: &'static str,
    pub keyframes_intro: &'static str,
    pub key: &'static str,
    pub move_up: &'static str,
    pub move_down: &'static str,
    pub remove: &'static str,
    pub add_key: &'static str,
    pub keyframes_legend: &'static str,

    // Lesson represent (lessons/represent.rs): representations, gimbal lock.
    pub represent_title: &'static str,
    pub represent_intro: &'static str,
    pub unit_degrees: &'static str,
    pub unit_radians: &'static str,
    pub order_xyzw: &'static str,
    pub matrix_title: &'static str,
    pub row: &'static str,
    pub axis_angle_title: &'static str,
    pub rotation_vector_title: &'static str,
    pub euler_title: &'static str,
    pub convention: &'static str,
    pub intrinsic: &'static str,
    pub extrinsic: &'static str,
    pub about_moving: &'static str,
    pub about_fixed: &'static str,
    pub first: &'static str,
    pub second: &'static str,
    pub third: &'static str,
    pub gimbal_locked: &'static str,
    pub gimbal_hint: &'static str,
    pub gimbal_demo: &'static str,
    pub gimbal_moving_first: &'static str,
    pub gimbal_moving_third: &'static str,
    /// Before the angles and quaternion drawn during the gimbal-lock demonstration.
    pub gimbal_drawn: &'static str,
    /// The view in words ({seq}, {angles}, {pose}).
    pub represent_told: &'static str,
    pub copy_as_code: &'static str,
    pub library: &'static str,
    pub copy_code: &'static str,
    pub nothing_changed: &'static str,
    pub orthonormalise: &'static str,
    pub normalise: &'static str,
    pub err_not_a_number: &'static str,
    pub err_not_rotation: &'static str,
    pub err_not_unit: &'static str,

    // Lesson sphere3 (lessons/sphere3.rs): the 3-sphere of unit quaternions.
    pub sphere3_title: &'static str,
    pub sphere3_intro: &'static str,
    pub pole_minus_k: &'static str,
    pub pole_minus_one: &'static str,
    pub sphere3_legend_points: &'static str,
    pub sphere3_legend_arc: &'static str,
    pub sphere3_legend_family: &'static str,
    pub sphere3_legend_minus: &'static str,
    pub sphere3_legend_sphere: &'static str,
    /// The view in words ({pole}, {q}, {t}, {q0}, {q1}).
    pub sphere3_told: &'static str,
    /// The same while playing ({pole}).
    pub sphere3_told_playing: &'static str,

    // Lesson cost (lessons/cost.rs): memory and operations.
    pub cost_title: &'static str,
    pub cost_intro: &'static str,
    pub memory_title: &'static str,
    pub mem_matrix: &'static str,
    pub mem_quat: &'static str,
    pub mem_axis_angle: &'static str,
    pub mem_rotvec: &'static str,
    pub memory_note: &'static str,
    pub measured: &'static str,
    pub lecture: &'static str,
    pub run_benchmark: &'static str,
    pub benchmark_hint: &'static str,
    pub cost_composition: &'static str,
    pub cost_rotation: &'static str,
    pub cost_conversion: &'static str,
    pub col_code: &'static str,
    pub col_formula: &'static str,
    pub col_total: &'static str,
    pub same_as_lecture: &'static str,
    pub lecture_says: &'static str,
    /// An extra row with fewer operations than the lecture row it replaces: `{n}` against `{lecture}`.
    pub standing_fewer: &'static str,
    /// An extra row with more operations than the lecture row it replaces.
    pub standing_more: &'static str,
    /// An extra row with as many operations as the lecture row it replaces.
    pub standing_as_many: &'static str,
    /// A row the lecture has nothing to compare with.
    pub standing_none: &'static str,
    /// Hover text of an extra row's standing: `{row}` is the lecture row's function.
    pub standing_against: &'static str,
    pub many_vectors: &'static str,
    pub many_vectors_formula: &'static str,
    pub benchmark_title: &'static str,
    pub benchmark_not_run: &'static str,
    pub bench_compose_m: &'static str,
    pub bench_compose_q: &'static str,
    pub bench_rotate_m: &'static str,
    pub bench_rotate_q: &'static str,
    pub ratio_compose: &'static str,
    pub ratio_rotate: &'static str,
    pub op_ratio: &'static str,
    pub why_times_differ: &'static str,

    // Lesson stability (lessons/stability.rs): drift in f32.
    pub stability_title: &'static str,
    pub stability_intro: &'static str,
    pub stab_steps: &'static str,
    pub stab_angle: &'static str,
    pub stab_seed: &'static str,
    pub stab_repair: &'static str,
    pub stab_repair_hint: &'static str,
    pub stab_after: &'static str,
    pub stab_m_reortho: &'static str,
    pub stab_q_renorm: &'static str,
    pub stab_m_angle: &'static str,
    pub stab_q_angle: &'static str,
    pub stab_conclusion: &'static str,
    pub stab_plot_constraint: &'static str,
    /// The constraint plot's vertical axis.
    pub stab_axis_constraint: &'static str,
    pub stab_plot_angle: &'static str,
    /// The angle plot's vertical axis.
    pub stab_axis_angle: &'static str,
    pub stab_legend: &'static str,
    /// The plots' curves as their words name them: the matrix, the quaternion, each repaired.
    pub stab_curve_matrix: &'static str,
    pub stab_curve_quat: &'static str,
    pub stab_curve_matrix_repaired: &'static str,
    pub stab_curve_quat_repaired: &'static str,
    /// The lecture's stability claim when this run's quaternion angle error is the larger: `{n}`, `{ratio}`.
    pub stab_claim_contradicted: &'static str,
    /// The same when it is the smaller.
    pub stab_claim_holds: &'static str,
}

impl Strings {
    /// `label` and the language's colon: "Backend:" / "Moteur graphique\u{a0}:".
    #[must_use]
    pub fn tag(&self, label: &str) -> String {
        format!("{label}{}", self.colon)
    }

    /// `text` between the language's quotation marks.
    #[must_use]
    pub fn quote(&self, text: &str) -> String {
        format!("{}{text}{}", self.quote_open, self.quote_close)
    }

    /// The page loader's messages, under the names `web/loader.js` reads them by.
    #[must_use]
    pub fn loader_text(&self) -> [(&'static str, &'static str); 17] {
        [
            ("loading", self.loader_loading),
            ("starting", self.loader_starting),
            ("noGpuTitle", self.loader_no_gpu_title),
            ("noGpuWhat", self.loader_no_gpu_what),
            ("noGpuTry", self.loader_no_gpu_try),
            ("crashTitle", self.loader_crash_title),
            ("crashWhat", self.loader_crash_what),
            ("crashTry", self.loader_crash_try),
            ("restartedAtStart", self.loader_restarted_at_start),
            ("loadTitle", self.loader_load_title),
            ("loadWhat", self.loader_load_what),
            ("loadTry", self.loader_load_try),
            ("gpuLost", self.loader_gpu_lost),
            ("gpuLostTitle", self.loader_gpu_lost_title),
            ("gpuLostWhat", self.loader_gpu_lost_what),
            ("gpuLostTry", self.loader_gpu_lost_try),
            ("reload", self.loader_reload),
        ]
    }
}

/// The JS module `web/strings.js`: the page loader's messages in every language, so that
/// the page shows the app's own texts before the app runs. The page shell has no build
/// step, so the file is committed; a unit test checks that it matches (and rewrites it
/// with `UPDATE_SNAPSHOTS=1`).
#[must_use]
pub fn loader_strings_js() -> String {
    let mut lines = vec![
        "// Generated from crates/qp-app/src/i18n.rs (Strings::loader_text): do not edit."
            .to_owned(),
        "// Refresh it with `UPDATE_SNAPSHOTS=1 cargo test -p qp-app --lib i18n`.".to_owned(),
        "export const loaderText = {".to_owned(),
    ];
    for lang in Lang::ALL {
        lines.push(format!("  {}: {{", lang.code()));
        for (key, text) in lang.strings().loader_text() {
            lines.push(format!("    {key}: {},", js_string(text)));
        }
        lines.push("  },".to_owned());
    }
    lines.push("};\n".to_owned());
    lines.join("\n")
}

/// `text` as a JS string literal: backslash, double quote and control characters escaped,
/// everything else (non-ASCII included) kept as it is, in UTF-8.
fn js_string(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 2);
    out.push('"');
    for c in text.chars() {
        match c {
            '\\' => out.push_str("\\\\"),
            '"' => out.push_str("\\\""),
            '\n' => out.push_str("\\n"),
            // `\u{7}`: JS reads the same code point escape as Rust.
            c if c.is_control() => out.extend(c.escape_unicode()),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// English.
pub const EN: Strings = Strings {
    // App chrome (lib.rs, viewport.rs, link.rs, num.rs): panel, help, share, link notes.
    decimal_comma: false,
    digit_group: None,
    list_separator: ", ",
    colon: ":",
    quote_open: "“",
    quote_close: "”",
    app_title: "Quaternion Playground",
    lessons: "Lessons",
    language: "Language",
    backend: "Graphics backend",
    msaa: "Antialiasing (MSAA)",
    no_gpu: "3D drawing is unavailable: no WebGPU or WebGL2 device could be created.",
    viewport: "3D viewport",
    viewport_hint: "Drag to orbit, scroll to zoom, double-click to reset the camera.",
    viewport_tap_to_turn: "Tap the picture to turn it",
    told_turn: "{angle} about {axis}",
    told_pose: "nose towards {nose}, fin towards {fin}",
    view_keys: "With the focus on the view, the arrow keys turn it, + and − zoom, 0 resets it.",
    plot_told: "{x}: from {from} to {to}.",
    plot_told_series: "{name}: {first} at the start, {last} at the end, {max} at most.",
    plot_told_cursor: "The cursor is at {x}.",
    help: "Help",
    help_title: "Keyboard and mouse",
    help_space: "Space: play / pause",
    help_drag: "Drag in the viewport: orbit the camera",
    help_wheel: "Wheel or pinch: zoom",
    help_double_click: "Double-click: reset the camera",
    help_arrows: "Left / Right arrows: step back / forward",
    help_reset: "R: reset — back to the link the lesson was opened with, or to the lesson's defaults",
    help_touch: "Touch: one finger orbits or drags, two fingers pinch to zoom, a double tap resets the camera",
    menu: "≡ Menu",
    controls_show: "▲ Show the controls",
    controls_hide: "▼ Hide the controls",
    panel_hide: "◀ Hide the panel",
    panel_show: "▶ Controls",
    controls_region: "Controls",
    reduced_motion_paused: "Paused: your system asks for reduced motion. Press Play (Space) to start the animation.",
    close: "Close",
    reset: "Reset (R)",
    reset_defaults: "Lesson defaults",
    large_text: "Large text",
    large_text_hint: "Every text about a third larger, for a projector; share links keep it (big=1)",
    render_plays_paused_link: "the link is paused (no p=1): the frames play its animation from the link's instant",
    share: "Share",
    copy_link: "Copy link",
    copy_embed: "Copy embed code",
    copied: "Copied to the clipboard.",
    embed_code: "Code for a slide (an iframe showing this state):",
    share_hint: "The link holds the whole state: lesson, rotations, t, camera, language.",
    open_full: "Open in the full playground",
    fullscreen_enter: "Full screen",
    fullscreen_exit: "Exit full screen",
    embed_options: "In the embed:",
    embed_full_link: "a link to the full playground",
    embed_fullscreen: "a full-screen button",
    embed_lock: "locked view (no drag, no R, no arrows)",
    embed_strip: "play, step and t below the picture",
    embed_values: "the key values over the picture",
    compose_views: "Views",
    link_notes_title: "Parts of this link could not be read",
    link_notes_rest: "Everything else keeps its default value.",
    dismiss: "Close",
    note_too_long: "The link is too long and was ignored",
    note_future_version: "Made by a newer version of the page, read as far as possible",
    note_bad_version: "Unreadable version",
    note_unknown_lesson: "Unknown lesson",
    note_unknown_key: "Unknown field",
    note_unreadable: "Unreadable value for",
    note_out_of_range: "Value out of range for",
    note_zero_axis: "Zero axis (no direction), the default axis is kept, for",
    typed_empty: "Nothing typed: the value is unchanged.",
    typed_refused: "That is not a number: the value is unchanged.",
    typed_clamped: "{typed} is outside this field's range: set to {to}.",
    note_normalised: "Quaternion not unit, normalised, for",
    note_repeated: "Field given twice, the last one is used",
    bytes: "bytes",
    save_png: "Save PNG",
    record_video: "Record WebM (4 s)",
    recording: "Recording… the file downloads when done.",

    // Page loader (web/loader.js, through the generated web/strings.js): before the app runs.
    loader_loading: "Loading",
    loader_starting: "Starting…",
    loader_no_gpu_title: "3D drawing is unavailable",
    loader_no_gpu_what: "This browser could create neither a WebGPU device nor a WebGL2 context.",
    loader_no_gpu_try: "Try a recent browser (Chrome, Edge, Firefox, Safari), turn on hardware acceleration, or update your graphics drivers.",
    loader_crash_title: "The app stopped",
    loader_crash_what: "An internal error stopped the playground.",
    loader_crash_try: "Reload the page. If it happens again, please report it with the detail below.",
    loader_restarted_at_start: "The app stopped while starting: it was started again.",
    loader_load_title: "Loading failed",
    loader_load_what: "The WebAssembly module could not be downloaded or compiled.",
    loader_load_try: "Check the connection and reload the page; a recent browser is required.",
    loader_gpu_lost: "The graphics device was reset (a driver update, a GPU reset, or too many 3D pages open). Restoring the picture…",
    loader_gpu_lost_title: "The graphics device keeps being lost",
    loader_gpu_lost_what: "The browser took the 3D drawing away several times in a minute, so the page stopped restoring it.",
    loader_gpu_lost_try: "Close other tabs with 3D content, then reload: the page comes back in the same state.",
    loader_reload: "Reload",

    // Shared by several lessons: timeline.rs, lessons/common.rs, and what two lessons use.
    play: "Play",
    now_playing: "Playing",
    now_paused: "Paused",
    pause: "Pause",
    speed: "Speed",
    step_back: "<",
    step_back_hint: "Step back (Left arrow)",
    step_forward: ">",
    step_forward_hint: "Step forward (Right arrow)",
    looping: "Loop",
    axis: "Axis N",
    axis_x: "x",
    axis_y: "y",
    axis_z: "z",
    axis_gizmo: "Axis direction: drag the point on the ball",
    angle_short: "Angle",
    err_zero_axis: "The axis must not be the zero vector: the last valid axis is kept.",
    err_not_finite: "That number is not finite: the last valid value is kept.",
    quaternion: "Quaternion Q = cos Φ + sin Φ N",
    legend: "Legend",
    legend_axes: "World axes: x red, y green, z blue",
    legend_plane: "Aeroplane: nose orange, left wing red, right wing green, fin up",
    presets: "Presets",
    choose: "Choose…",
    start_orientation: "Start q0",
    end_orientation: "End q1",

    // Lesson complex (lessons/complex2d.rs): 2D, unit complex numbers.
    complex_title: "2D: unit complex numbers",
    complex_intro: "A unit complex number z = cos θ + i sin θ turns the plane about (0, 0) by θ with one multiplication. Two numbers suffice; multiplying adds the angles, in either order.",
    extra_turn: "extra turn of z1",
    complex_swap: "Compute z2·z1 instead of z1·z2",
    complex_commutes: "in 2D the order does not matter.",
    complex_to_3d: "In 3D a triplet of numbers does not suffice: it takes a quadruplet, a scalar and a pure imaginary vector — the quaternion — and then the order matters.",
    complex_canvas: "The complex plane with z1, z2 and their product",
    complex_canvas_hint: "Drag z1 or z2 along the circle. Grey F: unturned; blue: turned by z1; magenta: by the product.",
    complex_told: "On the unit circle: z1 = {z1} at {a1}, z2 = {z2} at {a2}, and {product} = {p} at {ap}: the angles add.",
    complex_told_playing: "Playing: z1 goes round the circle, and {product} goes round with it.",

    // Lesson algebra (lessons/algebra.rs): quaternion algebra.
    algebra_title: "Quaternion algebra",
    algebra_intro: "Type two quaternions Q and Q′. The central panel multiplies them as the lecture does and checks its identities on your numbers.",
    table_title: "i² = j² = k² = ijk = −1",
    table_hint: "Row times column. Pick a cell to see why.",
    why_one: "1 is the neutral element.",
    why_square: "by definition",
    why_cyclic: "cyclic order (i → j → k → i), so +: multiply {abc} = −1 (ijk = −1 read from another letter) on the right by {c}: {ab}·{c}² = −{c}, so {ab} = {c}.",
    why_anticyclic: "anticyclic order (against i → j → k), so −: {ba}·{ab} = {b}·{a}²·{b} = −{b}² = 1, so {ba} = ({ab})⁻¹ = {c}⁻¹ = −{c}.",
    product_title: "The product Q·Q′ in scalar/vector form",
    product_hint: "With Q = a + V and Q′ = a′ + V′: Q·Q′ = (aa′ − V·V′) + (aV′ + a′V + V×V′).",
    scalar_part: "scalar part",
    vector_part: "vector part",
    cross_note: "the only term that changes sign with the order",
    scalar_vector_form: "computed in scalar/vector form",
    identities_title: "The lecture's identities, on your numbers",
    identity: "identity",
    left_side: "left side",
    right_side: "right side",
    holds: "holds",
    fails: "differs",
    no_inverse: "Q or Q′ is zero: it has no inverse.",

    // Lesson rotate (lessons/rotation.rs): rotation by a quaternion.
    rotation_title: "Rotation by a quaternion",
    rotation_intro: "The unit quaternion cos Φ + sin Φ N turns space by the angle 2Φ about the axis N.",
    speed_unit: "°/s",
    angle: "Rotation angle 2Φ",
    half_angle: "Half angle Φ",
    legend_axis_n: "Yellow arrow: the rotation axis N",
    ex_title: "Exercises",
    ex_intro: "Each exercise asks for numbers (a quaternion's 1, i, j, k; an axis and an angle; angles; counts) or a choice: answer, press Check, and the page says whether it is right and, when it is not, which classic mistake your answer is.",
    ex_how: "Type each answer with three decimals at most; Show me gives the answer and the steps.",
    ex_score: "Right so far: {right} of {count}",
    ex_teacher: "For the teacher: compose a set",
    ex_kind_units: "products of i, j, k",
    ex_kind_product: "a product Q·Q′",
    ex_kind_axis_angle: "Q of an axis and an angle",
    ex_kind_compose: "R1 then R2",
    ex_kind_slerp: "slerp half-way",
    ex_prompt_slerp: "q0 turns by {d1}° and q1 by {d2}°, both about N = {n}: type slerp(q0, q1, 1/2).",
    ex_m_not_normalised: "It is (q0 + q1)/2, the lerp, not normalised: its norm is below 1, so it is not a rotation's quaternion.",
    ex_m_long_way: "It is the slerp to −q1, the long way round: slerp takes the shorter arc, where q0·q1 ≥ 0.",
    ex_count: "exercises",
    ex_new_numbers: "New numbers",
    ex_share_hint: "Copy link (under Share) gives these exercises with these numbers to every student; a student's Copy link sends back the answers and their checks. Other numbers for this one changes one exercise alone: choose each one's numbers, then copy the link.",
    ex_scorm_title: "Quaternion exercises",
    ex_scorm_heading: "For Moodle (SCORM)",
    ex_scorm_pass_right: "Passed when every exercise is right",
    ex_scorm_pass_tried: "Decided when every exercise is checked",
    ex_scorm_mastery: "Score that passes",
    ex_scorm_download: "Download for Moodle (SCORM)",
    ex_scorm_making: "Making the package…",
    ex_scorm_saved: "Saved: {file}. In Moodle, add the activity “SCORM package” and upload this file.",
    ex_scorm_failed: "The package could not be made: {why}",
    ex_scorm_no_page: "this copy of the page has no single-file page beside it; open the set from the playground's web address",
    ex_scorm_hint: "The package holds these exercises with these numbers, in this language, and the whole page: nothing is fetched from elsewhere. Each student's checks, answers and score go to the course's gradebook; a student who leaves finds the attempt again.",
    ex_course_connected: "Connected to the course: each Check is recorded.",
    ex_course_not_connected: "Not connected to the course: these exercises work, but nothing is recorded.",
    ex_prompt_units: "Type the product {p}.",
    ex_prompt_product: "Q = {q} and Q′ = {q2}: type Q·Q′.",
    ex_prompt_axis_angle: "Type the unit quaternion Q of the rotation by {deg}° about N = {n}.",
    ex_prompt_compose: "R1 turns by {d1}° about {n1}, then R2 by {d2}° about {n2}: type the quaternion of R1 then R2.",
    ex_check: "Check",
    ex_number: "Exercise {n}",
    ex_view_target: "The faint aeroplane, the target: {target}. Your aeroplane: {now}.",
    ex_view_pick: "Picture {letter}: from the faint aeroplane, the aeroplane ends with {pose}.",
    ex_view_path: "Picture {letter}: the nose goes from {from} to {to}; between its nine dots it turns by {steps}.",
    ex_see: "→ See it in the lesson {lesson}",
    polar_half_turn: "a = 0: Φ = 90°, so Q(0+U)Q* turns by a half turn, 2Φ = 180°, about N.",
    ex_show: "Show me",
    ex_right: "Right.",
    ex_right_negated: "Right: this is −Q, the same rotation (Q and −Q turn space alike).",
    ex_wrong: "Not this one.",
    ex_wrong_plain: "Not this one. Press Show me for the answer and its steps.",
    ex_m_order: "It is the product in the other order: quaternions do not commute, and R1 then R2 is Q2·Q1.",
    ex_m_square: "i² = j² = k² = −1, not +1: the scalar part of Q·Q′ is aa′ − V·V′.",
    ex_axis_x: "N: x",
    code_scalar_last: "scalar last",
    code_scalar_first: "scalar first",
    code_three_axes: "the same axes as the page (z up: set camera.up to (0, 0, 1))",
    code_unity_frame: "Unity is left-handed with y up: the page's (x, y, z) is Unity's (x, z, y)",
    ex_m_cross: "The cross product is missing: Q·Q′ = (aa′ − V·V′) + (aV′ + a′V + V×V′).",
    ex_m_componentwise: "The components were multiplied one by one: the product mixes them.",
    ex_m_full_angle: "It is cos θ + sin θ N: the quaternion holds half the angle, Q = cos Φ + sin Φ N with 2Φ = θ.",
    ex_m_doubled_angle: "The angle was doubled instead of halved: Φ = θ/2.",
    ex_m_degrees: "cos and sin were given degrees as if they were radians: turn Φ = θ/2 into radians first.",
    predict_toggle: "Predict, then reveal",
    predict_first: "Predict {what} first: type it, then press Reveal.",
    reveal: "Reveal",
    predict_yours: "Your prediction",
    predict_page: "The page",
    predict_right: "Your prediction was right (to 0.01).",
    predict_wrong: "Not quite: compare the two, then look at the picture.",
    predict_other_order: "That is the product in the other order: the rotation applied first is written on the right.",
    predict_inverse: "That is U turned the other way round N, Q*(0+U)Q: the inverse rotation.",
    predict_not_normalised: "That is (q0 + q1)/2 left unnormalised: slerp stays on the unit sphere.",
    predict_other_path: "That is the slerp the other way round the great circle: compare q0·q1 and the long-path box.",
    predict_again: "Hide and predict again",
    ex_other_numbers: "Other numbers for this one",
    quality: "Quality",
    quality_full: "full",
    quality_reduced: "reduced",
    quality_reduced_software: "reduced — software rendering",
    quality_reduced_slow: "reduced — slow frames (median {ms} ms, under 25 per second)",
    quality_full_fast: "full — fast frames (median {ms} ms)",
    quality_toggle: "Reduced quality: no antialiasing, 3D views at half resolution with coarser shapes (faster without a GPU)",
    backend_chosen: "chosen by the link (gpu={api})",
    backend_webkit: "chosen for Safari's engine: some Safari versions draw the 3D views black with WebGPU (the link's gpu=webgpu asks for it)",
    backend_fell_back: "WebGPU failed at start ({why}): the page started again with WebGL2",
    ex_m_scalar_last: "The scalar is written last, as (x, y, z, w): here the fields are 1, i, j, k, scalar first.",
    ex_kind_ghost: "reach the ghost",
    ex_kind_pick_compose: "which picture is R1 then R2",
    ex_kind_pick_path: "which path is slerp's",
    ex_kind_matrix: "Q of a matrix",
    ex_kind_euler: "Euler angles, the other convention",
    ex_kind_is_rotation: "is this matrix a rotation?",
    ex_kind_cost: "operation counts",
    ex_prompt_ghost: "Type an axis N and an angle 2Φ (degrees) that turn the aeroplane onto its ghost. The ghost turned about x, y, z or a diagonal such as (1, 1, 0), by a multiple of 15°; drag the picture to see it from all sides.",
    ex_prompt_pick_compose: "R1 turns by {d1}° about {n1}, then R2 by {d2}° about {n2}. Which picture shows R1 then R2? (The faint aeroplane is where both start.)",
    ex_prompt_pick_path: "Each picture takes the aeroplane from the faint ghost to the solid one; the dots mark the nose at t = 0, 1/8, 2/8, …, 1. Which path is slerp's?",
    ex_prompt_matrix: "R is the rotation matrix below: type its unit quaternion Q.",
    ex_prompt_euler: "The aeroplane turns {t1}, then {t2}, then {t3}. Type the same orientation as three turns α, then β, then γ (degrees) about {u1}, {u2}, {u3}.",
    ex_turn_about: "{deg}° about {axis}",
    ex_axis_own: "its own {a} axis",
    ex_axis_new: "its new {a} axis",
    ex_axis_fixed: "the fixed {a} axis",
    ex_prompt_is_rotation: "Is this matrix a rotation?",
    ex_prompt_cost: "How many multiplications and additions does {what} take, as the code counts them? (The lesson “{lesson}” has the tables.)",
    ex_cost_mat_mat: "composing two rotation matrices",
    ex_cost_quat_quat: "composing two quaternions",
    ex_cost_mat_vec: "rotating a vector by a rotation matrix",
    ex_cost_quat_via_mat: "rotating a vector by a quaternion through its matrix",
    ex_cost_axis_angle: "rotating a vector given an axis and an angle (Rodrigues' matrix; sin and cos apart)",
    ex_yes: "Yes",
    ex_no: "No",
    ex_mul: "multiplications",
    ex_add: "additions",
    ex_picture: "Picture {p}",
    ex_choose_first: "Choose an answer first.",
    ex_m_half_angle: "The aeroplane turned half-way: the rotation's angle is 2Φ, twice the Φ of Q = cos Φ + sin Φ N.",
    ex_m_inverse: "It is the inverse rotation: with N pointing at you, a positive angle turns counter-clockwise (the right-hand rule).",
    ex_m_radians: "The angle is asked in degrees: this is the angle in radians.",
    ex_m_one_turn: "It is R1 alone: R2 comes after it.",
    ex_m_euler_path: "It is the Euler angles interpolated one by one: the path bends and its speed changes. Slerp turns about one fixed axis, at constant speed, the short way.",
    ex_m_transposed: "It is Q*, the inverse rotation: the matrix was read transposed (its rows for its columns).",
    ex_m_convention: "These angles answer the other convention: intrinsic ABC with angles (α, β, γ) is extrinsic CBA with (γ, β, α), the order reversed.",
    ex_m_reflection: "Its columns are orthonormal but det R = −1: it is a mirror, not a rotation.",
    ex_m_not_orthonormal: "Its columns are not orthonormal (RᵀR ≠ I): it stretches or shears, and a rotation keeps lengths and angles.",
    ex_m_swapped_counts: "Multiplications and additions are swapped.",
    ex_m_other_method: "These are the counts of another method of the same table.",
    ex_step_euler: "intrinsic ABC (α, β, γ) = extrinsic cba (γ, β, α)",
    ex_step_path: "slerp: q(t) = (q1·q0*)^t·q0, one axis, constant speed, the short way",
    ex_step_counted: "counted by running the code",
    polar_title: "Any quaternion: q, Φ, N and similarities",
    polar_intro: "Any quaternion Q = a + V of norm q has an angle Φ with a/q = cos Φ and ‖V‖/q = sin Φ, and then Q = q(cos Φ + sin Φ N). Type any Q, unit or not.",
    polar_zero: "Q = 0 has no angle and no axis: type another quaternion.",
    polar_no_axis: "V = 0: Q is real, Φ is 0° or 180°, and every axis N gives the same Q.",
    polar_slide_slip: "The slide writes N = V/q = {v}: its length is sin Φ = {len}, so it is a unit vector only when Φ = 90°. The unit axis is V/‖V‖ = V/(q sin Φ).",
    polar_u: "The vector U",
    polar_with_conjugate: "U′ = Q(0+U)Q*: a similarity, turning by 2Φ about N and scaling by q²",
    polar_with_inverse: "U′ = Q(0+U)Q⁻¹: the rotation by 2Φ about N alone",
    polar_drawn_smaller: "The aeroplane is drawn {max} times its size; Q(0+U)Q* scales by q² = {scale}.",
    polar_legend: "White: U; cyan: U′ and the arc U turns along; magenta: the scaling by q²; faint aeroplane: the rotation alone.",
    polar_told: "The aeroplane has turned by 2Φ = {angle} about N = {n} and is scaled by q² = {scale}; U = {u} becomes U′ = {image}.",
    polar_told_inverse: "The aeroplane has turned by 2Φ = {angle} about N = {n}, at its own size; U = {u} becomes U′ = {image}.",
    polar_told_real: "Q is real: the aeroplane is not turned, its lengths are multiplied by {scale}; U = {u} becomes U′ = {image}.",
    show_minus_q: "Show −Q (the same rotation)",
    quaternion_negated: "Quaternion −Q = −cos Φ − sin Φ N = cos(Φ + π) + sin(Φ + π) N",
    home_at_360: "2Φ = 360°: the aeroplane is home, but Q = −1.",
    home_at_720: "2Φ = 0° or 720°: the aeroplane is home and Q = +1.",
    rot_view_told: "The aeroplane has turned by {angle} about N = {n}; U = {u} becomes U′ = {image}.",
    rot_view_told_predicting: "The aeroplane has turned by {angle} about N = {n}; U = {u}, its image U′ hidden until you predict it.",
    rot_view_playing: "Playing: the aeroplane turns about N = {n}.",
    legend_u: "White arrow: U; cyan: its image U′ and the arc it sweeps",

    // Lesson compose (lessons/composition.rs): composition Q2·Q1.
    composition_title: "Composition Q2·Q1",
    composition_intro: "Applying R1 (quaternion Q1) then R2 (Q2) gives the rotation Q2·Q1. First view (left, or top in a tall window): the chain as set, then the single rotation Q2·Q1 (magenta axis) reaching the same place. Second view: the reverse order.",
    preset_x_then_y: "90° about x, then 90° about y",
    preset_x_then_z: "90° about x, then 90° about z",
    preset_half_turns: "180° about x, then 180° about y",
    preset_three: "Three: 90° z, 90° x, −45° y",
    add_rotation: "Add a rotation",
    remove_rotation: "Remove the last",
    swap_order: "Swap order",
    phase: "phase",
    now_applying: "Now applying",
    now_single: "Now: the single rotation of the product. The aeroplane starts again from where it began, and turns once about the product's own axis to the same end.",
    phases: "Phases",
    link_cameras: "One camera for both views",
    compose_legend_axis: "Yellow arrow: the axis of the rotation being applied; magenta: the axis of the single rotation",
    compose_legend_ghost: "Faint aeroplane: the final orientation of that view's order",
    compose_legend_path: "Yellow curve: the path of the nose so far",
    compose_step: "Step {k} of {n}: R{r}, {turn}.",
    compose_single_told: "The single rotation {names}: {turn}, the same end as the steps one after the other.",
    compose_single_hidden: "The single rotation {names}, hidden until you predict it.",
    compose_told_playing: "Playing: the rotations one after the other, then the single rotation.",
    from_matrices: "From the matrix product",
    single_rotation: "Single rotation",
    about: "about",
    order_same: "Both orders give the same rotation here.",
    order_differs: "The two orders give different rotations: the product does not commute.",
    matrix_sign_note: "A matrix fixes its quaternion only up to sign (Q and −Q): it is shown with w ≥ 0.",
    order_as_set: "As set",
    order_reversed: "Reversed",

    // Lesson interpolate (lessons/interpolation.rs): interpolation.
    interpolation_title: "Interpolation",
    interpolation_intro: "From a start to an end orientation as t goes from 0 to 1. Slerp turns at constant speed along a great arc; nlerp and lerp follow the same arc at a varying speed; the Euler-angle and matrix lerps take other paths.",
    two_orientations: "Two orientations",
    keyframes: "Keyframes (squad)",
    long_path: "Long path (use −q1)",
    dot_negative: "(negative: the short path goes through −q1)",
    overlay: "Overlay in one view",
    m_slerp: "slerp",
    m_nlerp: "nlerp",
    m_lerp: "lerp (not normalised)",
    m_euler: "Euler-angle lerp (ZYX)",
    m_matrix: "matrix lerp",
    interp_told: "{method}, t = {t}: the aeroplane has turned by {angle} from the start, of {total} to the end (the faint aeroplanes).",
    interp_told_size: " It is drawn at {size} times its size.",
    interp_told_hidden: "The start and end aeroplanes; the ones in between are hidden until you predict.",
    interp_told_playing: "Playing: {methods}, from the start to the end.",
    interp_told_keys: "SQUAD through {k} keyframes (the faint aeroplanes), t = {t}, between keyframes {from} and {to}: the aeroplane has its {pose}.",
    preset_quarter_turns: "90° about x to 90° about y",
    preset_big_turn: "identity to 170° about (1, 1, 0)",
    preset_antipodal: "10° to 350° about z (q1 ≈ −q0)",
    preset_tumble: "−60° about x to 140° about (0.3, 1, 0.6)",
    plot_angle: "Angle travelled from q0 against t",
    plot_speed: "Angular speed (° per unit of t) against t",
    plot_angle_y: "angle from q0 (°)",
    plot_speed_y: "angular speed (° per unit of t)",
    plot_above: "Above the top of the plot: {name}, up to {max}° per unit of t.",
    keyframes_intro: "Squad passes through every key with a smooth (C¹) turn; grey: piecewise slerp, with a kink at each key.",
    key: "Key",
    move_up: "Up",
    move_down: "Down",
    remove: "Remove",
    add_key: "Add a key",
    keyframes_legend: "Blue: squad path of the nose; grey: piecewise slerp; faint planes: the keys.",

    // Lesson represent (lessons/represent.rs): representations, gimbal lock.
    represent_title: "Representations, gimbal lock",
    represent_intro: "One rotation, written in every representation of the lecture's memory table. Edit any of them: the others and the aeroplane follow.",
    unit_degrees: "degrees",
    unit_radians: "radians",
    order_xyzw: "order x, y, z, w (scalar last)",
    matrix_title: "Rotation matrix (9 numbers)",
    row: "row",
    axis_angle_title: "Axis and angle (4 numbers)",
    rotation_vector_title: "Rotation vector angle·N (3 numbers)",
    euler_title: "Euler angles (3 numbers)",
    convention: "Convention",
    intrinsic: "intrinsic: about the moving (body) axes",
    extrinsic: "extrinsic: about the fixed (world) axes",
    about_moving: "(moving axis)",
    about_fixed: "(fixed axis)",
    first: "1st, about",
    second: "2nd, about",
    third: "3rd, about",
    gimbal_locked: "Gimbal lock: the middle angle is at its limit, the first and third rings are aligned, and one degree of freedom is lost.",
    gimbal_hint: "The three rings are the gimbals of this convention, coloured in the order they turn (1st orange, 2nd pink, 3rd teal): the first carries the second, which carries the third.",
    gimbal_demo: "Show gimbal lock",
    gimbal_moving_first: "Moving the 1st angle…",
    gimbal_moving_third: "…and now the 3rd: the same motion about the same axis.",
    gimbal_drawn: "Drawn now (the fields above keep the starting rotation)",
    represent_told: "The aeroplane at the {seq} angles {angles}: {pose}. Three gimbal rings: the first carries the second, which carries the third.",
    copy_as_code: "Copy as code",
    library: "Library",
    copy_code: "Copy code",
    nothing_changed: "Nothing else changes until the entry is valid.",
    orthonormalise: "Orthonormalise",
    normalise: "Normalise",
    err_not_a_number: "Not a number",
    err_not_rotation: "Not a rotation matrix",
    err_not_unit: "Not a unit quaternion",

    // Lesson sphere3 (lessons/sphere3.rs): the 3-sphere of unit quaternions.
    sphere3_title: "The 3-sphere of unit quaternions",
    sphere3_intro: "Unit quaternions form a sphere in 4D. Stereographic projection draws it in 3D and keeps circles circles: q and −q (the same rotation) are two points, slerp runs along a great circle.",
    pole_minus_k: "Project from −k: 1 and −1 are both visible",
    pole_minus_one: "Project from −1: the identity at the origin, half-turns on the unit sphere",
    sphere3_legend_points: "White: 1 (the identity); grey: −1; pink and teal: q0 and q1; orange: q(t); violet: −q(t).",
    sphere3_legend_arc: "Cyan: the slerp arc from q0 to q1 (slerp's colour in the interpolation lesson); dim: the rest of its great circle.",
    sphere3_legend_family: "Yellow: the rotations about q0's axis, cos(θ/2) + sin(θ/2) N, a circle through 1 and −1: a full turn (θ = 360°) reaches −1, two turns come back to 1.",
    sphere3_legend_minus: "A point too close to the pole goes off to infinity and is not drawn.",
    sphere3_legend_sphere: "Grey sphere: from −k, the quaternions with no k part; from −1, the half-turns (w = 0).",
    sphere3_told: "Projected from {pole}: q(t) = {q} at t = {t}, on the slerp arc from q0 = {q0} to q1 = {q1}; −q(t), the same rotation, is the other point.",
    sphere3_told_playing: "Projected from {pole}. Playing: q(t) runs along the slerp arc from q0 to q1, and −q(t) with it.",

    // Lesson cost (lessons/cost.rs): memory and operations.
    cost_title: "Cost: memory and operations",
    cost_intro: "How much do rotations cost? Every count below was produced just now by running the library's own code with a scalar that counts its operations.",
    memory_title: "Memory (numbers stored)",
    mem_matrix: "Rotation matrix",
    mem_quat: "Quaternion",
    mem_axis_angle: "Axis and angle",
    mem_rotvec: "Rotation vector (axis × angle)",
    memory_note: "The rotation vector stores 3 numbers, but axis and angle must be recovered by a normalisation (a square root) before use.",
    measured: "measured",
    lecture: "lecture",
    run_benchmark: "Time it in this browser",
    benchmark_hint: "Runs 200 000 operations of each kind, three times, in WebAssembly on this device.",
    cost_composition: "Composing two rotations",
    cost_rotation: "Rotating one vector",
    cost_conversion: "Conversions",
    col_code: "code run",
    col_formula: "Formulas",
    col_total: "total",
    same_as_lecture: "= lecture",
    lecture_says: "lecture:",
    standing_fewer: "better: {n} against {lecture}",
    standing_more: "worse: {n} against {lecture}",
    standing_as_many: "as many: {n}",
    standing_none: "not in the lecture",
    standing_against: "Compared with the lecture's row {row}",
    many_vectors: "Rotating many vectors by one quaternion",
    many_vectors_formula: "matrix once, then 9 × and 6 + − per vector: 9n + 12 and 6n + 12",
    benchmark_title: "Measured time per operation (this device)",
    benchmark_not_run: "Press the button in the side panel to time the operations here.",
    bench_compose_m: "compose: matrix × matrix",
    bench_compose_q: "compose: quaternion × quaternion",
    bench_rotate_m: "rotate a vector: matrix",
    bench_rotate_q: "rotate a vector: quaternion (direct)",
    ratio_compose: "time ratio matrix / quaternion, composition",
    ratio_rotate: "time ratio quaternion / matrix, rotation",
    op_ratio: "operation count ratio",
    why_times_differ: "Times do not follow the counts exactly: the processor runs independent multiplications and additions in parallel (SIMD, pipelines) and fuses some, so a formula's dependency chain and memory traffic matter as much as its operation count. To rotate many vectors, build the matrix once: 9 × and 6 + − per vector.",

    // Lesson stability (lessons/stability.rs): drift in f32.
    stability_title: "Stability: drift in f32",
    stability_intro: "Compose N small random rotations in single precision (f32), by matrices and by quaternions, and compare with an exact (f64) reference.",
    stab_steps: "compositions N",
    stab_angle: "largest step",
    stab_seed: "seed",
    stab_repair: "Repair: re-orthonormalise / renormalise at every step",
    stab_repair_hint: "After every composition the matrix takes one polar step and the quaternion is divided by its norm; the light curves and the extra rows show what that buys.",
    stab_after: "After",
    stab_m_reortho: "‖RᵀR − I‖, re-orthonormalised",
    stab_q_renorm: "|‖q‖ − 1|, renormalised",
    stab_m_angle: "angle error, matrix (°)",
    stab_q_angle: "angle error, quaternion (°)",
    stab_conclusion: "The quaternion's single constraint (|q| = 1) drifts less than the matrix's six and one cheap renormalisation repairs it; the matrix needs Gram-Schmidt or a polar step. But the orientation itself is not more accurate with quaternions in f32: the lecture's claim holds for staying a rotation, not for the angle.",
    stab_plot_constraint: "Constraint error against N, log scales (red: matrix ‖RᵀR − I‖, blue: quaternion |‖q‖ − 1|, light: repaired every step)",
    stab_axis_constraint: "constraint error",
    stab_plot_angle: "Angle error against N, in degrees, log scales",
    stab_axis_angle: "angle error (°)",
    stab_legend: "Repair: re-orthonormalise the matrix (one polar step) or renormalise the quaternion after every composition.",
    stab_curve_matrix: "matrix",
    stab_curve_quat: "quaternion",
    stab_curve_matrix_repaired: "matrix re-orthonormalised",
    stab_curve_quat_repaired: "quaternion renormalised",
    stab_claim_contradicted: "The lecture says quaternions are numerically more stable. For staying a rotation they are (upper plot). For the angle this run says otherwise: after N = {n} compositions the quaternion's angle error is {ratio} times the matrix's.",
    stab_claim_holds: "The lecture says quaternions are numerically more stable. For staying a rotation they are (upper plot); in this run the angle agrees: after N = {n} compositions the quaternion's angle error is {ratio} times the matrix's.",
};

/// French.
pub const FR: Strings = Strings {
    // App chrome (lib.rs, viewport.rs, link.rs, num.rs): panel, help, share, link notes.
    decimal_comma: true,
    digit_group: Some("\u{202f}"),
    list_separator: "\u{a0}; ",
    colon: "\u{a0}:",
    quote_open: "«\u{a0}",
    quote_close: "\u{a0}»",
    app_title: "Quaternion Playground",
    lessons: "Leçons",
    language: "Langue",
    backend: "Moteur graphique",
    msaa: "Anticrénelage (MSAA)",
    no_gpu: "Le dessin 3D est indisponible\u{a0}: aucun périphérique WebGPU ou WebGL2 n'a pu être créé.",
    viewport: "Vue 3D",
    viewport_hint: "Glisser pour tourner autour, molette pour zoomer, double-clic pour recentrer.",
    viewport_tap_to_turn: "Touchez l'image pour la faire tourner",
    told_turn: "{angle} autour de {axis}",
    told_pose: "nez vers {nose}, dérive vers {fin}",
    view_keys: "Quand la vue a le focus, les flèches la tournent, + et − zooment, 0 la remet de face.",
    plot_told: "{x}\u{a0}: de {from} à {to}.",
    plot_told_series: "{name}\u{a0}: {first} au début, {last} à la fin, {max} au plus.",
    plot_told_cursor: "Le curseur est à {x}.",
    help: "Aide",
    help_title: "Clavier et souris",
    help_space: "Espace\u{a0}: lecture / pause",
    help_drag: "Glisser dans la vue\u{a0}: tourner la caméra",
    help_wheel: "Molette ou pincement\u{a0}: zoomer",
    help_double_click: "Double-clic\u{a0}: recentrer la caméra",
    help_arrows: "Flèches gauche / droite\u{a0}: reculer / avancer d'un pas",
    help_reset: "R\u{a0}: réinitialiser — revenir au lien qui a ouvert la leçon, ou à ses valeurs par défaut",
    help_touch: "Au toucher\u{a0}: un doigt fait tourner ou déplace, deux doigts pincent pour zoomer, un double appui recentre la caméra",
    menu: "≡ Menu",
    controls_show: "▲ Afficher les commandes",
    controls_hide: "▼ Masquer les commandes",
    panel_hide: "◀ Masquer le panneau",
    panel_show: "▶ Commandes",
    controls_region: "Commandes",
    reduced_motion_paused: "En pause\u{a0}: votre système demande moins d’animations. Appuyez sur Lecture (Espace) pour lancer l’animation.",
    close: "Fermer",
    reset: "Réinitialiser (R)",
    reset_defaults: "Valeurs par défaut de la leçon",
    large_text: "Grand texte",
    large_text_hint: "Tous les textes plus grands d’environ un tiers, pour un projecteur\u{a0}; les liens partagés le gardent (big=1)",
    render_plays_paused_link: "le lien est en pause (pas de p=1)\u{a0}: les images jouent son animation à partir de l'instant du lien",
    share: "Partager",
    copy_link: "Copier le lien",
    copy_embed: "Copier le code d'intégration",
    copied: "Copié dans le presse-papiers.",
    embed_code: "Code pour une diapositive (un iframe qui montre cet état)\u{a0}:",
    share_hint: "Le lien contient tout l'état\u{a0}: leçon, rotations, t, caméra, langue.",
    open_full: "Ouvrir la version complète",
    fullscreen_enter: "Plein écran",
    fullscreen_exit: "Quitter le plein écran",
    embed_options: "Dans l'intégration\u{a0}:",
    embed_full_link: "un lien vers la version complète",
    embed_fullscreen: "un bouton plein écran",
    embed_lock: "vue verrouillée (ni glisser, ni R, ni flèches)",
    embed_strip: "lecture, pas et t sous l'image",
    embed_values: "les valeurs clés sur l'image",
    compose_views: "Vues",
    link_notes_title: "Une partie de ce lien n'a pas pu être lue",
    link_notes_rest: "Tout le reste garde sa valeur par défaut.",
    dismiss: "Fermer",
    note_too_long: "Le lien est trop long et a été ignoré",
    note_future_version: "Créé par une version plus récente de la page, lu autant que possible",
    note_bad_version: "Version illisible",
    note_unknown_lesson: "Leçon inconnue",
    note_unknown_key: "Champ inconnu",
    note_unreadable: "Valeur illisible pour",
    note_out_of_range: "Valeur hors limites pour",
    note_zero_axis: "Axe nul (sans direction), l'axe par défaut est conservé, pour",
    typed_empty: "Rien n'est tapé\u{a0}: la valeur est inchangée.",
    typed_refused: "Ce n'est pas un nombre\u{a0}: la valeur est inchangée.",
    typed_clamped: "{typed} est hors des limites de ce champ\u{a0}: la valeur est ramenée à {to}.",
    note_normalised: "Quaternion non unitaire, normalisé, pour",
    note_repeated: "Champ donné deux fois, le dernier est utilisé",
    bytes: "octets",
    save_png: "Image PNG",
    record_video: "Vidéo WebM (4 s)",
    recording: "Enregistrement… le fichier se télécharge à la fin.",

    // Page loader (web/loader.js, through the generated web/strings.js): before the app runs.
    loader_loading: "Chargement",
    loader_starting: "Démarrage…",
    loader_no_gpu_title: "Le dessin 3D est indisponible",
    loader_no_gpu_what: "Ce navigateur n'a pu créer ni un périphérique WebGPU ni un contexte WebGL2.",
    loader_no_gpu_try: "Essayez un navigateur récent (Chrome, Edge, Firefox, Safari), activez l'accélération matérielle, ou mettez à jour les pilotes graphiques.",
    loader_crash_title: "L'application s'est arrêtée",
    loader_crash_what: "Une erreur interne a arrêté le playground.",
    loader_crash_try: "Rechargez la page. Si le problème revient, signalez-le avec le détail ci-dessous.",
    loader_restarted_at_start: "L'application s'est arrêtée au démarrage\u{a0}: elle a été relancée.",
    loader_load_title: "Le chargement a échoué",
    loader_load_what: "Le module WebAssembly n'a pas pu être téléchargé ou compilé.",
    loader_load_try: "Vérifiez la connexion et rechargez la page\u{a0}; un navigateur récent est nécessaire.",
    loader_gpu_lost: "Le périphérique graphique a été réinitialisé (mise à jour du pilote, réinitialisation du GPU, ou trop de pages 3D ouvertes). Restauration de l’image…",
    loader_gpu_lost_title: "Le périphérique graphique est perdu à répétition",
    loader_gpu_lost_what: "Le navigateur a retiré le dessin 3D plusieurs fois en une minute\u{a0}; la page a cessé de le restaurer.",
    loader_gpu_lost_try: "Fermez les autres onglets contenant de la 3D, puis rechargez\u{a0}: la page revient dans le même état.",
    loader_reload: "Recharger",

    // Shared by several lessons: timeline.rs, lessons/common.rs, and what two lessons use.
    play: "Lecture",
    now_playing: "En lecture",
    now_paused: "En pause",
    pause: "Pause",
    speed: "Vitesse",
    step_back: "<",
    step_back_hint: "Reculer d'un pas (flèche gauche)",
    step_forward: ">",
    step_forward_hint: "Avancer d'un pas (flèche droite)",
    looping: "Boucle",
    axis: "Axe N",
    axis_x: "x",
    axis_y: "y",
    axis_z: "z",
    axis_gizmo: "Direction de l'axe\u{a0}: faire glisser le point sur la boule",
    angle_short: "Angle",
    err_zero_axis: "L'axe ne doit pas être le vecteur nul\u{a0}: le dernier axe valide est conservé.",
    err_not_finite: "Ce nombre n'est pas fini\u{a0}: la dernière valeur valide est conservée.",
    quaternion: "Quaternion Q = cos Φ + sin Φ N",
    legend: "Légende",
    legend_axes: "Axes du monde\u{a0}: x rouge, y vert, z bleu",
    legend_plane: "Avion\u{a0}: nez orange, aile gauche rouge, aile droite verte, dérive en haut",
    presets: "Préréglages",
    choose: "Choisir…",
    start_orientation: "Départ q0",
    end_orientation: "Arrivée q1",

    // Lesson complex (lessons/complex2d.rs): 2D, unit complex numbers.
    complex_title: "2D\u{a0}: nombres complexes unitaires",
    complex_intro: "Un nombre complexe unitaire z = cos θ + i sin θ tourne le plan autour de (0, 0) de θ par une simple multiplication. Deux nombres suffisent\u{a0}; multiplier ajoute les angles, dans n'importe quel ordre.",
    extra_turn: "tour ajouté à z1",
    complex_swap: "Calculer z2·z1 au lieu de z1·z2",
    complex_commutes: "en 2D l'ordre n'importe pas.",
    complex_to_3d: "En 3D un triplet de nombres ne suffit pas\u{a0}: il faut un quadruplet, un scalaire et un vecteur imaginaire pur — le quaternion — et l'ordre compte alors.",
    complex_canvas: "Le plan complexe avec z1, z2 et leur produit",
    complex_canvas_hint: "Faites glisser z1 ou z2 sur le cercle. F gris\u{a0}: non tourné\u{a0}; bleu\u{a0}: tourné par z1\u{a0}; magenta\u{a0}: par le produit.",
    complex_told: "Sur le cercle unité\u{a0}: z1 = {z1} à {a1}, z2 = {z2} à {a2}, et {product} = {p} à {ap}\u{a0}: les angles s'ajoutent.",
    complex_told_playing: "En lecture\u{a0}: z1 fait le tour du cercle, et {product} tourne avec lui.",

    // Lesson algebra (lessons/algebra.rs): quaternion algebra.
    algebra_title: "Algèbre des quaternions",
    algebra_intro: "Tapez deux quaternions Q et Q′. Le panneau central les multiplie comme le cours et vérifie ses identités sur vos nombres.",
    table_title: "i² = j² = k² = ijk = −1",
    table_hint: "Chaque case vaut (ligne)·(colonne). Choisissez-en une pour voir pourquoi.",
    why_one: "1 est l'élément neutre.",
    why_square: "par définition",
    why_cyclic: "ordre cyclique (i → j → k → i), donc +\u{a0}: on multiplie à droite par {c} l'égalité {abc} = −1 (ijk = −1 lu à partir d'une autre lettre)\u{a0}: {ab}·{c}² = −{c}, donc {ab} = {c}.",
    why_anticyclic: "ordre anticyclique (à rebours de i → j → k), donc −\u{a0}: {ba}·{ab} = {b}·{a}²·{b} = −{b}² = 1, donc {ba} = ({ab})⁻¹ = {c}⁻¹ = −{c}.",
    product_title: "Le produit Q·Q′ sous forme scalaire/vecteur",
    product_hint: "Avec Q = a + V et Q′ = a′ + V′\u{a0}: Q·Q′ = (aa′ − V·V′) + (aV′ + a′V + V×V′).",
    scalar_part: "partie scalaire",
    vector_part: "partie vectorielle",
    cross_note: "le seul terme qui change de signe avec l'ordre",
    scalar_vector_form: "calculé sous forme scalaire/vecteur",
    identities_title: "Les identités du cours, sur vos nombres",
    identity: "identité",
    left_side: "membre de gauche",
    right_side: "membre de droite",
    holds: "vérifiée",
    fails: "diffère",
    no_inverse: "Q ou Q′ est nul\u{a0}: pas d'inverse.",

    // Lesson rotate (lessons/rotation.rs): rotation by a quaternion.
    rotation_title: "Rotation par un quaternion",
    rotation_intro: "Le quaternion unitaire cos Φ + sin Φ N tourne l'espace de l'angle 2Φ autour de l'axe N.",
    speed_unit: "°/s",
    angle: "Angle de rotation 2Φ",
    half_angle: "Demi-angle Φ",
    legend_axis_n: "Flèche jaune\u{a0}: l'axe de rotation N",
    ex_title: "Exercices",
    ex_intro: "Chaque exercice demande des nombres (les 1, i, j, k d'un quaternion\u{a0}; un axe et un angle\u{a0}; des angles\u{a0}; des nombres d'opérations) ou un choix\u{a0}: répondez, appuyez sur Vérifier, et la page dit si c'est juste et, sinon, quelle erreur classique est votre réponse.",
    ex_how: "Tapez chaque réponse avec trois décimales au plus\u{a0}; Montrez-moi donne la réponse et les étapes.",
    ex_score: "Justes pour l'instant\u{a0}: {right} sur {count}",
    ex_teacher: "Pour l'enseignant\u{a0}: composer une série",
    ex_kind_units: "produits de i, j, k",
    ex_kind_product: "un produit Q·Q′",
    ex_kind_axis_angle: "Q d'un axe et d'un angle",
    ex_kind_compose: "R1 puis R2",
    ex_kind_slerp: "slerp à mi-chemin",
    ex_prompt_slerp: "q0 tourne de {d1}° et q1 de {d2}°, autour du même N = {n}\u{a0}: tapez slerp(q0, q1, 1/2).",
    ex_m_not_normalised: "C'est (q0 + q1)/2, le lerp, non normalisé\u{a0}: sa norme est inférieure à 1, ce n'est donc pas le quaternion d'une rotation.",
    ex_m_long_way: "C'est le slerp vers −q1, par le long chemin\u{a0}: le slerp prend l'arc le plus court, où q0·q1 ≥ 0.",
    ex_count: "exercices",
    ex_new_numbers: "Nouveaux nombres",
    ex_share_hint: "Copier le lien (sous Partager) donne ces exercices avec ces nombres à chaque élève\u{a0}; le Copier le lien d'un élève renvoie ses réponses et leurs vérifications. D'autres nombres pour celui-ci change un seul exercice\u{a0}: choisissez les nombres de chacun, puis copiez le lien.",
    ex_scorm_title: "Exercices sur les quaternions",
    ex_scorm_heading: "Pour Moodle (SCORM)",
    ex_scorm_pass_right: "Réussi quand chaque exercice est juste",
    ex_scorm_pass_tried: "Décidé quand chaque exercice est vérifié",
    ex_scorm_mastery: "Score de réussite",
    ex_scorm_download: "Télécharger pour Moodle (SCORM)",
    ex_scorm_making: "Préparation du paquet…",
    ex_scorm_saved: "Enregistré\u{a0}: {file}. Dans Moodle, ajoutez une activité «\u{a0}Paquetage SCORM\u{a0}» et déposez ce fichier.",
    ex_scorm_failed: "Le paquet n'a pas pu être préparé\u{a0}: {why}",
    ex_scorm_no_page: "cette copie de la page n'a pas de page autonome à côté d'elle\u{a0}; ouvrez la série depuis l'adresse web du terrain de jeu",
    ex_scorm_hint: "Le paquet contient ces exercices avec ces nombres, dans cette langue, et toute la page\u{a0}: rien n'est chargé d'ailleurs. Les vérifications, réponses et le score de chaque élève vont au carnet de notes du cours\u{a0}; un élève qui s'en va retrouve sa tentative.",
    ex_course_connected: "Relié au cours\u{a0}: chaque vérification est enregistrée.",
    ex_course_not_connected: "Pas relié au cours\u{a0}: ces exercices fonctionnent, mais rien n'est enregistré.",
    ex_prompt_units: "Tapez le produit {p}.",
    ex_prompt_product: "Q = {q} et Q′ = {q2}\u{a0}: tapez Q·Q′.",
    ex_prompt_axis_angle: "Tapez le quaternion unitaire Q de la rotation de {deg}° autour de N = {n}.",
    ex_prompt_compose: "R1 tourne de {d1}° autour de {n1}, puis R2 de {d2}° autour de {n2}\u{a0}: tapez le quaternion de R1 puis R2.",
    ex_check: "Vérifier",
    ex_number: "Exercice {n}",
    ex_view_target: "L'avion pâle, la cible\u{a0}: {target}. Votre avion\u{a0}: {now}.",
    ex_view_pick: "Image {letter}\u{a0}: depuis l'avion pâle, l'avion arrive avec {pose}.",
    ex_view_path: "Image {letter}\u{a0}: le nez va de {from} à {to}\u{a0}; entre ses neuf points il tourne de {steps}.",
    ex_see: "→ Le voir dans la leçon {lesson}",
    polar_half_turn: "a = 0\u{a0}: Φ = 90°, donc Q(0+U)Q* fait un demi-tour, 2Φ = 180°, autour de N.",
    ex_show: "Montrez-moi",
    ex_right: "Juste.",
    ex_right_negated: "Juste\u{a0}: c'est −Q, la même rotation (Q et −Q tournent l'espace de la même façon).",
    ex_wrong: "Pas celui-ci.",
    ex_wrong_plain: "Pas celui-ci. Montrez-moi donne la réponse et ses étapes.",
    ex_m_order: "C'est le produit dans l'autre ordre\u{a0}: les quaternions ne commutent pas, et R1 puis R2 donne Q2·Q1.",
    ex_m_square: "i² = j² = k² = −1, pas +1\u{a0}: la partie scalaire de Q·Q′ est aa′ − V·V′.",
    ex_axis_x: "N\u{a0}: x",
    code_scalar_last: "partie scalaire en dernier",
    code_scalar_first: "partie scalaire en premier",
    code_three_axes: "les mêmes axes que la page (z vers le haut\u{a0}: réglez camera.up à (0, 0, 1))",
    code_unity_frame: "le repère de Unity est indirect (main gauche), y vers le haut\u{a0}: le (x, y, z) de la page est le (x, z, y) de Unity",
    ex_m_cross: "Il manque le produit vectoriel\u{a0}: Q·Q′ = (aa′ − V·V′) + (aV′ + a′V + V×V′).",
    ex_m_componentwise: "Les composantes ont été multipliées une à une\u{a0}: le produit les mélange.",
    ex_m_full_angle: "C'est cos θ + sin θ N\u{a0}: le quaternion porte la moitié de l'angle, Q = cos Φ + sin Φ N avec 2Φ = θ.",
    ex_m_doubled_angle: "L'angle a été doublé au lieu d'être divisé par deux\u{a0}: Φ = θ/2.",
    ex_m_degrees: "cos et sin ont reçu des degrés comme des radians\u{a0}: convertissez d'abord Φ = θ/2 en radians.",
    predict_toggle: "Prédire, puis révéler",
    predict_first: "Prédisez d'abord {what}\u{a0}: tapez-le, puis appuyez sur Révéler.",
    reveal: "Révéler",
    predict_yours: "Votre prédiction",
    predict_page: "La page",
    predict_right: "Votre prédiction était juste (à 0,01 près).",
    predict_wrong: "Pas tout à fait\u{a0}: comparez les deux, puis regardez l'image.",
    predict_other_order: "C'est le produit dans l'autre ordre\u{a0}: la rotation appliquée en premier s'écrit à droite.",
    predict_inverse: "C'est U tourné dans l'autre sens autour de N, Q*(0+U)Q\u{a0}: la rotation inverse.",
    predict_not_normalised: "C'est (q0 + q1)/2 non normalisé\u{a0}: slerp reste sur la sphère unité.",
    predict_other_path: "C'est le slerp dans l'autre sens sur le grand cercle\u{a0}: comparez q0·q1 et la case du chemin long.",
    predict_again: "Cacher et prédire à nouveau",
    ex_other_numbers: "D'autres nombres pour celui-ci",
    quality: "Qualité",
    quality_full: "complète",
    quality_reduced: "réduite",
    quality_reduced_software: "réduite — rendu logiciel",
    quality_reduced_slow: "réduite — images lentes (médiane {ms}\u{a0}ms, moins de 25 par seconde)",
    quality_full_fast: "complète — images rapides (médiane {ms}\u{a0}ms)",
    quality_toggle: "Qualité réduite\u{a0}: sans anticrénelage, vues 3D à demi-résolution aux formes simplifiées (plus rapide sans GPU)",
    backend_chosen: "choisi par le lien (gpu={api})",
    backend_webkit: "choisi pour le moteur de Safari\u{a0}: certaines versions de Safari dessinent les vues 3D en noir avec WebGPU (le lien gpu=webgpu le demande)",
    backend_fell_back: "WebGPU a échoué au démarrage ({why})\u{a0}: la page a redémarré avec WebGL2",
    ex_m_scalar_last: "Le scalaire est écrit en dernier, comme (x, y, z, w)\u{a0}: ici les champs sont 1, i, j, k, scalaire d'abord.",
    ex_kind_ghost: "rejoindre le fantôme",
    ex_kind_pick_compose: "quelle image est R1 puis R2",
    ex_kind_pick_path: "quel chemin est celui du slerp",
    ex_kind_matrix: "Q d'une matrice",
    ex_kind_euler: "angles d'Euler, l'autre convention",
    ex_kind_is_rotation: "cette matrice est-elle une rotation\u{a0}?",
    ex_kind_cost: "nombres d'opérations",
    ex_prompt_ghost: "Tapez un axe N et un angle 2Φ (en degrés) qui amènent l'avion sur son fantôme. Le fantôme a tourné autour de x, y, z ou d'une diagonale comme (1, 1, 0), d'un multiple de 15°\u{a0}; faites glisser l'image pour le voir sous tous les angles.",
    ex_prompt_pick_compose: "R1 tourne de {d1}° autour de {n1}, puis R2 de {d2}° autour de {n2}. Quelle image montre R1 puis R2\u{a0}? (L'avion pâle est le départ commun.)",
    ex_prompt_pick_path: "Chaque image mène l'avion du fantôme pâle à l'avion plein\u{a0}; les points marquent le nez à t = 0, 1/8, 2/8, …, 1. Quel chemin est celui du slerp\u{a0}?",
    ex_prompt_matrix: "R est la matrice de rotation ci-dessous\u{a0}: tapez son quaternion unitaire Q.",
    ex_prompt_euler: "L'avion tourne {t1}, puis {t2}, puis {t3}. Tapez la même orientation comme trois rotations α, puis β, puis γ (en degrés) autour de {u1}, {u2}, {u3}.",
    ex_turn_about: "de {deg}° autour de {axis}",
    ex_axis_own: "son propre axe {a}",
    ex_axis_new: "son nouvel axe {a}",
    ex_axis_fixed: "l'axe fixe {a}",
    ex_prompt_is_rotation: "Cette matrice est-elle une rotation\u{a0}?",
    ex_prompt_cost: "Combien de multiplications et d'additions faut-il pour {what}, comptées en exécutant le code\u{a0}? (La leçon «\u{a0}{lesson}\u{a0}» a les tableaux.)",
    ex_cost_mat_mat: "composer deux matrices de rotation",
    ex_cost_quat_quat: "composer deux quaternions",
    ex_cost_mat_vec: "tourner un vecteur par une matrice de rotation",
    ex_cost_quat_via_mat: "tourner un vecteur par un quaternion en passant par sa matrice",
    ex_cost_axis_angle: "tourner un vecteur donné par un axe et un angle (matrice de Rodrigues\u{a0}; sin et cos à part)",
    ex_yes: "Oui",
    ex_no: "Non",
    ex_mul: "multiplications",
    ex_add: "additions",
    ex_picture: "Image {p}",
    ex_choose_first: "Choisissez d'abord une réponse.",
    ex_m_half_angle: "L'avion n'a fait que la moitié du chemin\u{a0}: l'angle de la rotation est 2Φ, le double du Φ de Q = cos Φ + sin Φ N.",
    ex_m_inverse: "C'est la rotation inverse\u{a0}: N pointé vers vous, un angle positif tourne dans le sens inverse des aiguilles d'une montre (règle de la main droite).",
    ex_m_radians: "L'angle est demandé en degrés\u{a0}: ceci est l'angle en radians.",
    ex_m_one_turn: "C'est R1 seule\u{a0}: R2 vient après.",
    ex_m_euler_path: "Ce sont les angles d'Euler interpolés un à un\u{a0}: le chemin se courbe et sa vitesse varie. Le slerp tourne autour d'un seul axe fixe, à vitesse constante, par le court chemin.",
    ex_m_transposed: "C'est Q*, la rotation inverse\u{a0}: la matrice a été lue transposée (ses lignes pour ses colonnes).",
    ex_m_convention: "Ces angles répondent pour l'autre convention\u{a0}: la suite intrinsèque ABC d'angles (α, β, γ) équivaut à la suite extrinsèque CBA d'angles (γ, β, α), dans l'ordre inverse.",
    ex_m_reflection: "Ses colonnes sont orthonormées mais det R = −1\u{a0}: c'est un miroir, pas une rotation.",
    ex_m_not_orthonormal: "Ses colonnes ne sont pas orthonormées (RᵀR ≠ I)\u{a0}: elle étire ou cisaille, alors qu'une rotation garde longueurs et angles.",
    ex_m_swapped_counts: "Multiplications et additions sont interverties.",
    ex_m_other_method: "Ce sont les nombres d'une autre méthode du même tableau.",
    ex_step_euler: "intrinsèque ABC (α, β, γ) = extrinsèque cba (γ, β, α)",
    ex_step_path: "slerp\u{a0}: q(t) = (q1·q0*)^t·q0, un seul axe, vitesse constante, le court chemin",
    ex_step_counted: "comptées en exécutant le code",
    polar_title: "Tout quaternion\u{a0}: q, Φ, N et similitudes",
    polar_intro: "Tout quaternion Q = a + V de norme q a un angle Φ tel que a/q = cos Φ et ‖V‖/q = sin Φ, et alors Q = q(cos Φ + sin Φ N). Tapez n'importe quel Q, unitaire ou non.",
    polar_zero: "Q = 0 n'a ni angle ni axe\u{a0}: tapez un autre quaternion.",
    polar_no_axis: "V = 0\u{a0}: Q est réel, Φ vaut 0° ou 180°, et tout axe N donne le même Q.",
    polar_slide_slip: "La diapositive écrit N = V/q = {v}\u{a0}: sa longueur est sin Φ = {len}, il n'est donc unitaire que si Φ = 90°. L'axe unitaire est V/‖V‖ = V/(q sin Φ).",
    polar_u: "Le vecteur U",
    polar_with_conjugate: "U′ = Q(0+U)Q*\u{a0}: une similitude, qui tourne de 2Φ autour de N et multiplie les longueurs par q²",
    polar_with_inverse: "U′ = Q(0+U)Q⁻¹\u{a0}: la rotation de 2Φ autour de N seule",
    polar_drawn_smaller: "L'avion est dessiné {max} fois plus grand\u{a0}; Q(0+U)Q* multiplie par q² = {scale}.",
    polar_legend: "Blanc\u{a0}: U\u{a0}; cyan\u{a0}: U′ et l'arc que parcourt U\u{a0}; magenta\u{a0}: la mise à l'échelle par q²\u{a0}; avion pâle\u{a0}: la rotation seule.",
    polar_told: "L'avion a tourné de 2Φ = {angle} autour de N = {n} et ses longueurs sont multipliées par q² = {scale}\u{a0}; U = {u} devient U′ = {image}.",
    polar_told_inverse: "L'avion a tourné de 2Φ = {angle} autour de N = {n}, à sa taille\u{a0}; U = {u} devient U′ = {image}.",
    polar_told_real: "Q est réel\u{a0}: l'avion ne tourne pas, ses longueurs sont multipliées par {scale}\u{a0}; U = {u} devient U′ = {image}.",
    show_minus_q: "Afficher −Q (la même rotation)",
    quaternion_negated: "Quaternion −Q = −cos Φ − sin Φ N = cos(Φ + π) + sin(Φ + π) N",
    home_at_360: "2Φ = 360°\u{a0}: l'avion est revenu, mais Q = −1.",
    home_at_720: "2Φ = 0° ou 720°\u{a0}: l'avion est revenu et Q = +1.",
    rot_view_told: "L'avion a tourné de {angle} autour de N = {n}\u{a0}; U = {u} devient U′ = {image}.",
    rot_view_told_predicting: "L'avion a tourné de {angle} autour de N = {n}\u{a0}; U = {u}, son image U′ cachée jusqu'à votre prédiction.",
    rot_view_playing: "En lecture\u{a0}: l'avion tourne autour de N = {n}.",
    legend_u: "Flèche blanche\u{a0}: U\u{a0}; cyan\u{a0}: son image U′ et l'arc parcouru",

    // Lesson compose (lessons/composition.rs): composition Q2·Q1.
    composition_title: "Composition Q2·Q1",
    composition_intro: "Appliquer R1 (quaternion Q1) puis R2 (Q2) donne la rotation Q2·Q1. Première vue (à gauche, ou en haut dans une fenêtre haute)\u{a0}: la chaîne telle que réglée, puis la rotation unique Q2·Q1 (axe magenta) qui arrive au même endroit. Seconde vue\u{a0}: l'ordre inverse.",
    preset_x_then_y: "90° autour de x, puis 90° autour de y",
    preset_x_then_z: "90° autour de x, puis 90° autour de z",
    preset_half_turns: "180° autour de x, puis 180° autour de y",
    preset_three: "Trois\u{a0}: 90° z, 90° x, −45° y",
    add_rotation: "Ajouter une rotation",
    remove_rotation: "Retirer la dernière",
    swap_order: "Inverser l'ordre",
    phase: "étape",
    now_applying: "En cours",
    now_single: "En cours\u{a0}: la rotation unique du produit. L'avion repart de sa position de départ et tourne une seule fois autour de l'axe du produit, jusqu'à la même arrivée.",
    phases: "Étapes",
    link_cameras: "Une seule caméra pour les deux vues",
    compose_legend_axis: "Flèche jaune\u{a0}: l'axe de la rotation en cours\u{a0}; magenta\u{a0}: l'axe de la rotation unique",
    compose_legend_ghost: "Avion pâle\u{a0}: l'orientation finale dans l'ordre de cette vue",
    compose_legend_path: "Courbe jaune\u{a0}: le trajet du nez jusqu'ici",
    compose_step: "Étape {k} sur {n}\u{a0}: R{r}, {turn}.",
    compose_single_told: "La rotation unique {names}\u{a0}: {turn}, la même arrivée que les étapes l'une après l'autre.",
    compose_single_hidden: "La rotation unique {names}, cachée jusqu'à votre prédiction.",
    compose_told_playing: "En lecture\u{a0}: les rotations l'une après l'autre, puis la rotation unique.",
    from_matrices: "Du produit des matrices",
    single_rotation: "Rotation unique",
    about: "autour de",
    order_same: "Les deux ordres donnent ici la même rotation.",
    order_differs: "Les deux ordres donnent des rotations différentes\u{a0}: le produit n'est pas commutatif.",
    matrix_sign_note: "Une matrice ne fixe son quaternion qu'au signe près (Q et −Q)\u{a0}: il est affiché avec w ≥ 0.",
    order_as_set: "Ordre choisi",
    order_reversed: "Ordre inverse",

    // Lesson interpolate (lessons/interpolation.rs): interpolation.
    interpolation_title: "Interpolation",
    interpolation_intro: "D'une orientation de départ à une orientation d'arrivée quand t va de 0 à 1. Le slerp tourne à vitesse constante le long d'un grand arc\u{a0}; nlerp et lerp suivent le même arc à vitesse variable\u{a0}; les lerps des angles d'Euler et des matrices prennent d'autres chemins.",
    two_orientations: "Deux orientations",
    keyframes: "Images clés (squad)",
    long_path: "Chemin long (utiliser −q1)",
    dot_negative: "(négatif\u{a0}: le chemin court passe par −q1)",
    overlay: "Superposer dans une seule vue",
    m_slerp: "slerp",
    m_nlerp: "nlerp",
    m_lerp: "lerp (non normalisé)",
    m_euler: "lerp des angles d'Euler (ZYX)",
    m_matrix: "lerp des matrices",
    interp_told: "{method}, t = {t}\u{a0}: l'avion a tourné de {angle} depuis le départ, sur {total} jusqu'à l'arrivée (les avions pâles).",
    interp_told_size: " Il est dessiné à {size} fois sa taille.",
    interp_told_hidden: "Les avions de départ et d'arrivée\u{a0}; ceux d'entre les deux sont cachés jusqu'à votre prédiction.",
    interp_told_playing: "En lecture\u{a0}: {methods}, du départ à l'arrivée.",
    interp_told_keys: "SQUAD par {k} images clés (les avions pâles), t = {t}, entre les images clés {from} et {to}\u{a0}: l'avion a son {pose}.",
    preset_quarter_turns: "90° autour de x vers 90° autour de y",
    preset_big_turn: "identité vers 170° autour de (1, 1, 0)",
    preset_antipodal: "10° vers 350° autour de z (q1 ≈ −q0)",
    preset_tumble: "−60° autour de x vers 140° autour de (0.3, 1, 0.6)",
    plot_angle: "Angle parcouru depuis q0 en fonction de t",
    plot_speed: "Vitesse angulaire (° par unité de t) en fonction de t",
    plot_angle_y: "angle depuis q0 (°)",
    plot_speed_y: "vitesse angulaire (° par unité de t)",
    plot_above: "Au-dessus du graphique\u{a0}: {name}, jusqu'à {max}° par unité de t.",
    keyframes_intro: "Squad passe par chaque image clé avec un virage lisse (C¹)\u{a0}; en gris\u{a0}: slerp par morceaux, avec un coude à chaque clé.",
    key: "Clé",
    move_up: "Monter",
    move_down: "Descendre",
    remove: "Retirer",
    add_key: "Ajouter une clé",
    keyframes_legend: "Bleu\u{a0}: trajet du nez en squad\u{a0}; gris\u{a0}: slerp par morceaux\u{a0}; avions pâles\u{a0}: les clés.",

    // Lesson represent (lessons/represent.rs): representations, gimbal lock.
    represent_title: "Représentations, blocage de cardan",
    represent_intro: "Une rotation, écrite dans chaque représentation du tableau de coût mémoire du cours. Modifiez-en une\u{a0}: les autres et l'avion suivent.",
    unit_degrees: "degrés",
    unit_radians: "radians",
    order_xyzw: "x, y, z, w (scalaire en dernier)",
    matrix_title: "Matrice de rotation (9 nombres)",
    row: "ligne",
    axis_angle_title: "Axe et angle (4 nombres)",
    rotation_vector_title: "Vecteur de rotation angle·N (3 nombres)",
    euler_title: "Angles d'Euler (3 nombres)",
    convention: "Convention",
    intrinsic: "intrinsèque\u{a0}: autour des axes mobiles (de l'objet)",
    extrinsic: "extrinsèque\u{a0}: autour des axes fixes (du monde)",
    about_moving: "(axe mobile)",
    about_fixed: "(axe fixe)",
    first: "1re, autour de",
    second: "2e, autour de",
    third: "3e, autour de",
    gimbal_locked: "Blocage de cardan\u{a0}: l'angle du milieu est à sa limite, le premier et le troisième anneau sont alignés, un degré de liberté est perdu.",
    gimbal_hint: "Les trois anneaux sont les cardans de cette convention, colorés dans l'ordre où ils tournent (1er orange, 2e rose, 3e turquoise)\u{a0}: le premier porte le deuxième, qui porte le troisième.",
    gimbal_demo: "Montrer le blocage",
    gimbal_moving_first: "Le 1er angle bouge…",
    gimbal_moving_third: "…puis le 3e\u{a0}: le même mouvement autour du même axe.",
    gimbal_drawn: "Dessiné maintenant (les champs ci-dessus gardent la rotation de départ)",
    represent_told: "L'avion aux angles {seq} {angles}\u{a0}: {pose}. Trois anneaux de cardan\u{a0}: le premier porte le deuxième, qui porte le troisième.",
    copy_as_code: "Copier en code",
    library: "Bibliothèque",
    copy_code: "Copier le code",
    nothing_changed: "Rien d'autre ne change tant que la saisie n'est pas valide.",
    orthonormalise: "Orthonormaliser",
    normalise: "Normaliser",
    err_not_a_number: "Pas un nombre",
    err_not_rotation: "Pas une matrice de rotation",
    err_not_unit: "Pas un quaternion unitaire",

    // Lesson sphere3 (lessons/sphere3.rs): the 3-sphere of unit quaternions.
    sphere3_title: "La 3-sphère des quaternions unitaires",
    sphere3_intro: "Les quaternions unitaires forment une sphère en 4D. La projection stéréographique la dessine en 3D et garde les cercles\u{a0}: q et −q (la même rotation) sont deux points, le slerp suit un grand cercle.",
    pole_minus_k: "Projeter depuis −k\u{a0}: 1 et −1 sont visibles",
    pole_minus_one: "Projeter depuis −1\u{a0}: l'identité à l'origine, les demi-tours sur la sphère unité",
    sphere3_legend_points: "Blanc\u{a0}: 1 (l'identité)\u{a0}; gris\u{a0}: −1\u{a0}; rose et turquoise\u{a0}: q0 et q1\u{a0}; orange\u{a0}: q(t)\u{a0}; violet\u{a0}: −q(t).",
    sphere3_legend_arc: "Cyan\u{a0}: l'arc du slerp de q0 à q1 (la couleur du slerp dans la leçon d'interpolation)\u{a0}; terne\u{a0}: le reste de son grand cercle.",
    sphere3_legend_family: "Jaune\u{a0}: les rotations autour de l'axe de q0, cos(θ/2) + sin(θ/2) N, un cercle par 1 et −1\u{a0}: un tour (θ = 360°) atteint −1, deux tours reviennent à 1.",
    sphere3_legend_minus: "Un point trop proche du pôle part à l'infini et n'est pas dessiné.",
    sphere3_legend_sphere: "Sphère grise\u{a0}: depuis −k, les quaternions sans partie k\u{a0}; depuis −1, les demi-tours (w = 0).",
    sphere3_told: "Projeté depuis {pole}\u{a0}: q(t) = {q} à t = {t}, sur l'arc du slerp de q0 = {q0} à q1 = {q1}\u{a0}; −q(t), la même rotation, est l'autre point.",
    sphere3_told_playing: "Projeté depuis {pole}. En lecture\u{a0}: q(t) parcourt l'arc du slerp de q0 à q1, et −q(t) avec lui.",

    // Lesson cost (lessons/cost.rs): memory and operations.
    cost_title: "Coût\u{a0}: mémoire et opérations",
    cost_intro: "Combien coûtent les rotations\u{a0}? Chaque nombre ci-dessous vient d'être produit en exécutant le code de la bibliothèque avec un scalaire qui compte ses opérations.",
    memory_title: "Mémoire (nombres stockés)",
    mem_matrix: "Matrice de rotation",
    mem_quat: "Quaternion",
    mem_axis_angle: "Axe et angle",
    mem_rotvec: "Vecteur rotation (axe × angle)",
    memory_note: "Le vecteur rotation stocke 3 nombres, mais il faut retrouver l'axe et l'angle par une normalisation (une racine carrée) avant usage.",
    measured: "mesuré",
    lecture: "cours",
    run_benchmark: "Chronométrer dans ce navigateur",
    benchmark_hint: "Exécute 200 000 opérations de chaque sorte, trois fois, en WebAssembly sur cet appareil.",
    cost_composition: "Composition de deux rotations",
    cost_rotation: "Rotation d'un vecteur",
    cost_conversion: "Conversions",
    col_code: "code exécuté",
    col_formula: "Formules",
    col_total: "total",
    same_as_lecture: "= cours",
    lecture_says: "cours\u{a0}:",
    standing_fewer: "moins coûteux\u{a0}: {n} contre {lecture}",
    standing_more: "plus coûteux\u{a0}: {n} contre {lecture}",
    standing_as_many: "autant\u{a0}: {n}",
    standing_none: "absent du cours",
    standing_against: "Comparé à la ligne du cours {row}",
    many_vectors: "Tourner beaucoup de vecteurs par un quaternion",
    many_vectors_formula: "la matrice une fois, puis 9 × et 6 + − par vecteur\u{a0}: 9n + 12 et 6n + 12",
    benchmark_title: "Temps mesuré par opération (cet appareil)",
    benchmark_not_run: "Appuyez sur le bouton du panneau latéral pour chronométrer ici.",
    bench_compose_m: "composition\u{a0}: matrice × matrice",
    bench_compose_q: "composition\u{a0}: quaternion × quaternion",
    bench_rotate_m: "tourner un vecteur\u{a0}: matrice",
    bench_rotate_q: "tourner un vecteur\u{a0}: quaternion (direct)",
    ratio_compose: "rapport des temps matrice / quaternion, composition",
    ratio_rotate: "rapport des temps quaternion / matrice, rotation",
    op_ratio: "rapport des nombres d'opérations",
    why_times_differ: "Les temps ne suivent pas exactement les comptes\u{a0}: le processeur exécute en parallèle les multiplications et additions indépendantes (SIMD, pipelines) et en fusionne certaines\u{a0}; la chaîne de dépendances et les accès mémoire d'une formule comptent autant que son nombre d'opérations. Pour tourner beaucoup de vecteurs, construisez la matrice une fois\u{a0}: 9 × et 6 + − par vecteur.",

    // Lesson stability (lessons/stability.rs): drift in f32.
    stability_title: "Stabilité\u{a0}: dérive en f32",
    stability_intro: "Composez N petites rotations aléatoires en simple précision (f32), par matrices et par quaternions, et comparez à une référence exacte (f64).",
    stab_steps: "compositions N",
    stab_angle: "plus grand pas",
    stab_seed: "graine",
    stab_repair: "Réparer\u{a0}: réorthonormaliser / renormaliser à chaque pas",
    stab_repair_hint: "Après chaque composition, la matrice fait un pas polaire et le quaternion est divisé par sa norme\u{a0}; les courbes claires et les lignes en plus montrent ce que cela apporte.",
    stab_after: "Après",
    stab_m_reortho: "‖RᵀR − I‖, réorthonormalisée",
    stab_q_renorm: "|‖q‖ − 1|, renormalisé",
    stab_m_angle: "erreur d'angle, matrice (°)",
    stab_q_angle: "erreur d'angle, quaternion (°)",
    stab_conclusion: "La contrainte unique du quaternion (|q| = 1) dérive moins que les six de la matrice et une renormalisation bon marché la répare\u{a0}; la matrice demande Gram-Schmidt ou un pas polaire. Mais l'orientation elle-même n'est pas plus exacte avec les quaternions en f32\u{a0}: l'affirmation du cours vaut pour rester une rotation, pas pour l'angle.",
    stab_plot_constraint: "Erreur de contrainte en fonction de N, échelles logarithmiques (rouge\u{a0}: matrice ‖RᵀR − I‖, bleu\u{a0}: quaternion |‖q‖ − 1|, clair\u{a0}: réparé à chaque pas)",
    stab_axis_constraint: "erreur de contrainte",
    stab_plot_angle: "Erreur d'angle en fonction de N, en degrés, échelles logarithmiques",
    stab_axis_angle: "erreur d'angle (°)",
    stab_legend: "Réparation\u{a0}: réorthonormaliser la matrice (un pas polaire) ou renormaliser le quaternion après chaque composition.",
    stab_curve_matrix: "matrice",
    stab_curve_quat: "quaternion",
    stab_curve_matrix_repaired: "matrice réorthonormalisée",
    stab_curve_quat_repaired: "quaternion renormalisé",
    stab_claim_contradicted: "Le cours dit les quaternions plus stables numériquement. Pour rester une rotation, ils le sont (graphique du haut). Pour l'angle, ce calcul dit le contraire\u{a0}: après N = {n} compositions, l'erreur d'angle du quaternion vaut {ratio} fois celle de la matrice.",
    stab_claim_holds: "Le cours dit les quaternions plus stables numériquement. Pour rester une rotation, ils le sont (graphique du haut)\u{a0}; ici l'angle va dans le même sens\u{a0}: après N = {n} compositions, l'erreur d'angle du quaternion vaut {ratio} fois celle de la matrice.",
};

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    /// The repository's root, two levels above this crate.
    fn root() -> PathBuf {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
    }

    /// Whether the run rewrites generated files (the snapshot tests' convention).
    fn update_snapshots() -> bool {
        std::env::var("UPDATE_SNAPSHOTS")
            .is_ok_and(|v| matches!(v.as_str(), "1" | "true" | "yes" | "on" | "force"))
    }

    #[test]
    fn web_strings_js_is_what_the_tables_render() {
        let path = root().join("web/strings.js");
        let rendered = loader_strings_js();
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        if committed == rendered {
            return;
        }
        if update_snapshots() {
            std::fs::write(&path, &rendered)
                .unwrap_or_else(|e| panic!("cannot write {}: {e}", path.display()));
            return;
        }
        panic!(
            "web/strings.js is not what i18n.rs renders: refresh it with \
             `UPDATE_SNAPSHOTS=1 cargo test -p qp-app --lib i18n`\n--- committed\n{committed}\n--- rendered\n{rendered}"
        );
    }

    #[test]
    fn the_loader_reads_only_rendered_messages() {
        let loader = std::fs::read_to_string(root().join("web/loader.js")).expect("web/loader.js");
        assert!(
            loader.contains("import { loaderText } from \"./strings.js\";\n"),
            "web/loader.js no longer imports loaderText from ./strings.js"
        );
        let keys: Vec<&str> = EN.loader_text().iter().map(|(k, _)| *k).collect();
        let mut read = Vec::new();
        for (i, _) in loader.match_indices("text.") {
            // `text.` as a whole word: not `textContent` nor `.text.`
            if loader[..i].ends_with(|c: char| c.is_alphanumeric() || c == '_' || c == '.') {
                continue;
            }
            let key: String = loader[i + 5..]
                .chars()
                .take_while(char::is_ascii_alphanumeric)
                .collect();
            // A method of another `text` (the shader source's `text.replace(…)`) is no message.
            if loader[i + 5 + key.len()..].starts_with('(') {
                continue;
            }
            read.push(key);
        }
        assert!(read.len() >= keys.len(), "only {read:?} read");
        for key in &read {
            assert!(
                keys.contains(&key.as_str()),
                "loader.js reads text.{key}, which i18n.rs does not render"
            );
        }
        for key in keys {
            assert!(read.iter().any(|k| k == key), "loader.js never shows {key}");
        }
    }

    #[test]
    fn js_strings_escape_backslash_quote_and_controls_only() {
        assert_eq!(js_string("plain"), "\"plain\"");
        assert_eq!(js_string("a\"b\\c"), "\"a\\\"b\\\\c\"");
        assert_eq!(
            js_string("page\u{a0}; Démarrage…"),
            "\"page\u{a0}; Démarrage…\""
        );
        assert_eq!(js_string("1\n2\u{7}"), "\"1\\n2\\u{7}\"");
    }

    #[test]
    fn both_languages_render_every_loader_message() {
        let js = loader_strings_js();
        for lang in Lang::ALL {
            for (key, text) in lang.strings().loader_text() {
                assert!(!text.trim().is_empty(), "{key} is empty in {}", lang.code());
                assert!(js.contains(&format!("    {key}: {},\n", js_string(text))));
            }
        }
        assert!(js.contains("\nexport const loaderText = {\n  en: {\n"));
        assert!(js.contains("\n  },\n  fr: {\n"));
        assert!(js.ends_with("\n  },\n};\n"));
        assert!(
            !js.contains("</script"),
            "the offline page inlines this module"
        );
    }
}
