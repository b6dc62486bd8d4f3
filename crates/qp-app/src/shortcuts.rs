//! Keyboard shortcuts: which keys were pressed this frame, as the lessons' commands count them.

/// Keyboard shortcuts pressed this frame, as counts: on a slow device one frame can hold
/// two presses (play, then pause), and each one must count.
#[derive(Clone, Copy, Debug, Default)]
pub struct Shortcuts {
    /// Space: play / pause.
    pub toggle_play: usize,
    /// Right arrow: step forward.
    pub step_forward: usize,
    /// Left arrow: step back.
    pub step_back: usize,
    /// R: reset.
    pub reset: usize,
}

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
    // A widget the keyboard focused takes Space (a button's click) and the arrows (a
    // slider's steps; a 3D view turns with them): they do not also play or step.
    let focused = ctx.memory(egui::Memory::focused).is_some();
    let space = !focused || crate::viewport::has_keyboard(ctx);
    let arrows = !focused;
    ctx.input(|i| Shortcuts {
        // Holding Space or R must not flicker; holding an arrow steps on (key repeat).
        toggle_play: if space {
            presses(i, egui::Key::Space, false)
        } else {
            0
        },
        step_forward: if arrows {
            presses(i, egui::Key::ArrowRight, true)
        } else {
            0
        },
        step_back: if arrows {
            presses(i, egui::Key::ArrowLeft, true)
        } else {
            0
        },
        reset: presses(i, egui::Key::R, false),
    })
}
