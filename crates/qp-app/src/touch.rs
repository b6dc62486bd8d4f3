//! A finger on a page of lists: a swipe that starts on a number field or on a picture in a
//! scrolling list scrolls the list, and changes no value and no camera. A mouse drags them
//! as before; a finger changes a value by a horizontal drag (or by typing after a tap), and
//! turns a picture in a list after a tap has handed it the finger.

use std::cell::Cell;

/// Points the finger moves before its swipe counts as vertical or horizontal (egui's own
/// click slop, so the decision comes before any widget starts dragging).
const DECIDE_AFTER: f32 = 6.0;

/// What the finger now down is doing.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
enum Swipe {
    /// No finger down, or a mouse.
    #[default]
    None,
    /// A finger down, not yet moved far enough to tell.
    Undecided,
    /// Mostly vertical: the list scrolls.
    Scroll,
    /// Mostly horizontal: the field under it drags its value.
    Drag,
}

#[derive(Clone, Copy, Debug, Default)]
struct Finger {
    swipe: Swipe,
    /// Whether the last press was a finger's (kept after it lifts, for the tap it made).
    pressed_by_finger: bool,
}

thread_local! {
    /// Whether number fields refuse drags this frame: egui calls their setters inside
    /// `ui.add`, where nothing else reaches them.
    static HOLD_VALUES: Cell<bool> = const { Cell::new(false) };
}

fn finger_id() -> egui::Id {
    egui::Id::unique("qp_touch_finger")
}

fn finger(ctx: &egui::Context) -> Finger {
    ctx.data(|d| d.get_temp::<Finger>(finger_id()))
        .unwrap_or_default()
}

/// Tells, once at the start of each frame, what the finger now down is doing.
pub fn begin_frame(ctx: &egui::Context) {
    let (touching, pressed, origin, pos) = ctx.input(|i| {
        (
            i.any_touches(),
            i.pointer.any_pressed(),
            i.pointer.press_origin(),
            i.pointer.latest_pos(),
        )
    });
    let mut now = finger(ctx);
    if pressed {
        now.pressed_by_finger = touching;
    }
    now.swipe = match (touching, origin, pos) {
        (true, Some(origin), Some(pos)) => match now.swipe {
            Swipe::None | Swipe::Undecided => {
                let moved = pos - origin;
                if moved.length() < DECIDE_AFTER {
                    Swipe::Undecided
                } else if moved.y.abs() > moved.x.abs() {
                    Swipe::Scroll
                } else {
                    Swipe::Drag
                }
            }
            decided => decided,
        },
        _ => Swipe::None,
    };
    HOLD_VALUES.with(|h| h.set(matches!(now.swipe, Swipe::Undecided | Swipe::Scroll)));
    ctx.data_mut(|d| d.insert_temp(finger_id(), now));
}

/// Whether a number field's setter must keep its value: a finger is down and has not
/// (yet) moved sideways.
#[must_use]
pub fn holds_values() -> bool {
    HOLD_VALUES.with(Cell::get)
}

/// Whether the last press (or the one still down) was a finger's.
#[must_use]
pub fn pressed_by_finger(ctx: &egui::Context) -> bool {
    finger(ctx).pressed_by_finger
}

/// Whether `ui` is inside a scrolling list, where a swipe is meant for the list.
#[must_use]
pub fn in_a_list(ui: &egui::Ui) -> bool {
    ui.stack().contained_in(egui::UiKind::ScrollArea)
}

/// After a widget that a finger's vertical swipe started on: scrolls its list with the
/// finger instead (egui gives the drag to the widget, not to the list behind it).
pub fn scroll_list_instead(ui: &egui::Ui, response: &egui::Response) {
    if response.dragged() && finger(ui.ctx()).swipe == Swipe::Scroll {
        scroll_list(ui, response);
    }
}

/// Scrolls the list around `ui` as the finger dragging `response` moved this frame.
pub fn scroll_list(ui: &egui::Ui, response: &egui::Response) {
    if in_a_list(ui) {
        ui.scroll_with_delta_animation(
            egui::vec2(0.0, response.drag_delta().y),
            egui::style::ScrollAnimation::none(),
        );
    }
}
