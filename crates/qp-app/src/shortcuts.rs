//! Keyboard shortcuts: which keys were pressed this frame, as the lessons' commands count them.

use crate::lessons::Shortcuts;

/// Presses of `key` this frame, counting key-repeat events only if `with_repeats`.
fn presses(input: &egui::InputState, key: egui::Key, with_repeats: bool) -> usize {
    input
        .events
        .iter()
        .filter(|e| {
            matches!(e, egui::Event::Key { key: k, pressed: true, repeat, .. }
                if *k == key && (with_repeats || !*repeat))
        })
        .count()
}

pub(crate) fn shortcuts(ctx: &egui::Context) -> Shortcuts {
    // Typing a number in a field must not trigger shortcuts.
    if ctx.egui_wants_keyboard_input() {
        return Shortcuts::default();
    }
    ctx.input(|i| Shortcuts {
        // Holding Space or R must not flicker; holding an arrow steps on (key repeat).
        toggle_play: presses(i, egui::Key::Space, false),
        step_forward: presses(i, egui::Key::ArrowRight, true),
        step_back: presses(i, egui::Key::ArrowLeft, true),
        reset: presses(i, egui::Key::R, false),
    })
}
