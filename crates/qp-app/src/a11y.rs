//! What the accessibility tree says beyond egui's own widgets: the page's headings and the
//! pictures in words. Screen readers read it (through `qp-web`'s mirror in the page) and
//! the tests find the page by it.

use egui::accesskit::{Action, Role};

use crate::i18n::Strings;

/// Makes the label just drawn (`response`) a heading of `level`: 1 the page, 2 the lesson
/// list and the lesson, 3 a section of the lesson's panel.
pub fn heading(ui: &egui::Ui, response: &egui::Response, level: usize) {
    ui.ctx().accesskit_node_builder(response.id, |node| {
        node.set_role(Role::Heading);
        node.set_level(level);
    });
}

/// A heading that only the accessibility tree has, where the page shows the same words in
/// another way (the lesson's title is the lesson list's pressed button): it takes no room.
pub fn unseen_heading(ui: &egui::Ui, text: &str, level: usize) {
    let rect = egui::Rect::from_min_size(ui.cursor().min, egui::Vec2::ZERO);
    let response = ui.interact(
        rect,
        ui.scope_id().with("unseen heading"),
        egui::Sense::hover(),
    );
    ui.ctx().accesskit_node_builder(response.id, |node| {
        node.set_role(Role::Heading);
        node.set_level(level);
        node.set_label(text);
    });
}

/// Makes the panel `ui` draws in a landmark a screen reader lists (`Role::Main` for the
/// lesson's pictures, a named `Role::Region` for the controls), over `rect`: egui gives a
/// panel a role but no bounds, and the page's tests find the regions by them.
pub fn landmark(ui: &egui::Ui, role: Role, label: Option<&str>, rect: egui::Rect) {
    ui.ctx().accesskit_node_builder(ui.unique_id(), |node| {
        node.set_role(role);
        if let Some(label) = label {
            node.set_label(label);
        }
        node.set_bounds(egui::accesskit::Rect {
            x0: rect.min.x.into(),
            y0: rect.min.y.into(),
            x1: rect.max.x.into(),
            y1: rect.max.y.into(),
        });
    });
}

/// Says in words what a picture (`response`, a plot or the plane) shows now. `told` runs
/// only on the frames that build the tree.
pub fn describe(ui: &egui::Ui, response: &egui::Response, told: impl FnOnce() -> String) {
    // The node builder holds the context's lock: `told` must not use the context.
    ui.ctx().accesskit_node_builder(response.id, |node| {
        node.set_description(told());
    });
}

/// The same for a 3D view, followed by how the keyboard turns it.
pub fn describe_view(
    ui: &egui::Ui,
    s: &Strings,
    response: &egui::Response,
    told: impl FnOnce() -> String,
) {
    describe(ui, response, || format!("{} {}", told(), s.view_keys));
}

/// Rings the focused widget while the keyboard (Tab, or a screen reader's focus) put the
/// focus there, until the pointer is pressed: egui's own look for focus is a faint fill.
pub fn focus_ring(ctx: &egui::Context) {
    let id = egui::Id::unique("qp keyboard focus");
    let (keyboard, pointer) = ctx.input(|i| {
        let keyboard = i.events.iter().any(|e| match e {
            egui::Event::Key {
                key: egui::Key::Tab,
                pressed: true,
                ..
            } => true,
            egui::Event::AccessKitActionRequest(r) => r.action == Action::Focus,
            _ => false,
        });
        (keyboard, i.pointer.any_pressed())
    });
    let was = ctx.data(|d| d.get_temp::<bool>(id)).unwrap_or(false);
    let on = keyboard || (was && !pointer);
    if on != was {
        ctx.data_mut(|d| d.insert_temp(id, on));
    }
    let focused = ctx.memory(egui::Memory::focused);
    let Some(rect) = focused
        .filter(|_| on)
        .and_then(|f| ctx.read_response(f))
        .map(|r| r.rect)
    else {
        return;
    };
    ctx.layer_painter(egui::LayerId::new(egui::Order::Foreground, id))
        .rect_stroke(
            rect.expand(2.0),
            3.0,
            egui::Stroke::new(2.0, crate::style::palette::FOCUS),
            egui::StrokeKind::Outside,
        );
}

fn announcement_id() -> egui::Id {
    egui::Id::unique("qp announcement")
}

/// Says `text` once to a screen reader, politely (the page's live region): what a sighted
/// student sees happen — playing or paused, an exercise's verdict, a refused entry.
pub fn announce(ctx: &egui::Context, text: impl Into<String>) {
    ctx.data_mut(|d| d.insert_temp(announcement_id(), text.into()));
}

/// What this frame asked to say (the last of it), once.
#[must_use]
pub fn take_announcement(ctx: &egui::Context) -> Option<String> {
    ctx.data_mut(|d| {
        let said = d.get_temp::<String>(announcement_id());
        d.remove::<String>(announcement_id());
        said
    })
}
