//! The page's accessibility tree: egui's AccessKit tree, mirrored into a transparent DOM
//! laid over the canvas, so that screen readers, the keyboard and tests by role reach every
//! control (eframe's web runner drops the tree).
//!
//! Each AccessKit node is one element, kept from frame to frame and changed only where its
//! node changed; each element lies over its widget (its bounds, in CSS pixels), so a
//! phone's screen reader can explore by touch, while `pointer-events: none` leaves the
//! mouse and fingers to the canvas. What the elements are asked to do (a click, Enter or
//! Space, a focus, a typed value, a slider's step) comes back to egui as AccessKit action
//! requests, through an egui plugin's input hook; the tree leaves through its output hook.

use std::cell::RefCell;
use std::collections::{HashMap, HashSet};

use egui::accesskit::{
    Action, ActionData, ActionRequest, Node, NodeId, Role, Toggled, TreeId, TreeUpdate,
};
use wasm_bindgen::JsCast;
use wasm_bindgen::closure::Closure;

/// How often, at most, the tree follows an animation that plays by itself (values that
/// change every frame reach a screen reader a few times a second, not sixty).
const TREE_EVERY: std::time::Duration = std::time::Duration::from_millis(500);
/// The frames after one with input that build the tree whatever the time.
const AFTER_INPUT: u8 = 2;

/// The mirror's element id; the element of node `n` is `qp-a11y-n`.
const ROOT_ID: &str = "qp-a11y";

thread_local! {
    /// The one mirror of the page (wasm is single-threaded; egui's plugins must be `Send`).
    static MIRROR: RefCell<Option<Mirror>> = const { RefCell::new(None) };
}

/// The egui plugin that feeds the mirror and hands its requests to egui.
pub struct Plugin;

impl egui::Plugin for Plugin {
    fn debug_name(&self) -> &'static str {
        "qp-web accessibility mirror"
    }

    fn input_hook(&mut self, ctx: &egui::Context, input: &mut egui::RawInput) {
        let tabbed = input.events.iter().any(|e| {
            matches!(
                e,
                egui::Event::Key {
                    key: egui::Key::Tab,
                    pressed: true,
                    ..
                }
            )
        });
        let (events, more) = with_mirror(|m| {
            m.tabbed |= tabbed;
            // A focus that moves starts a frame of its own, as a person's would: what was
            // asked of the field before it must not reach the field after it.
            let cut = m
                .events
                .iter()
                .skip(1)
                .position(is_focus_request)
                .map_or(m.events.len(), |i| i + 1);
            let rest = m.events.split_off(cut);
            (std::mem::replace(&mut m.events, rest), !m.events.is_empty())
        })
        .unwrap_or_default();
        // While nothing is asked (an animation playing by itself), the tree is rebuilt at
        // most every TREE_EVERY: egui builds it for every frame it is on, and a frame whose
        // tree is skipped asks for the one that brings it up to date.
        let eventful = !input.events.is_empty() || !events.is_empty();
        let now = input.time.unwrap_or_default();
        let build = with_mirror(|m| {
            // egui's second pass of a frame (same time, its events taken) decides as the first.
            let (decided_at, building) = m.decided;
            if (now - decided_at).abs() < f64::EPSILON {
                return building;
            }
            let due = now - m.tree_at >= TREE_EVERY.as_secs_f64() || now < m.tree_at;
            // What an input changes (a verdict, a panel that opens) often shows a frame or
            // two after it: those frames build the tree too.
            let building = eventful || due || m.after_input > 0;
            m.after_input = if eventful {
                AFTER_INPUT
            } else {
                m.after_input.saturating_sub(1)
            };
            m.decided = (now, building);
            if building {
                m.tree_at = now;
            }
            building
        })
        .unwrap_or(true);
        if build {
            ctx.enable_accesskit();
        } else {
            ctx.disable_accesskit();
        }
        input.events.extend(events);
        if more {
            ctx.request_repaint();
        }
    }

    fn output_hook(&mut self, ctx: &egui::Context, output: &mut egui::FullOutput) {
        if let Some(update) = output.platform_output.accesskit_update.take() {
            let scale = ctx.zoom_factor();
            with_mirror(|m| m.apply(update, scale));
        } else if let Some(wait) = with_mirror(|m| {
            let (now, building) = m.decided;
            (!building).then(|| (m.tree_at + TREE_EVERY.as_secs_f64() - now).max(0.0))
        })
        .flatten()
        {
            // A frame without its tree asks for the one that brings the tree up to date, as
            // soon as one is due (after the pass, so that the request is for a frame to come).
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(wait));
        }
    }
}

/// Builds the mirror beside `canvas` (replacing one an earlier start left) and has egui
/// build its tree for it.
pub fn install(ctx: &egui::Context, canvas: &web_sys::HtmlCanvasElement) {
    let Some(mirror) = Mirror::new(ctx, canvas) else {
        log::warn!("the accessibility tree could not be added to the page");
        return;
    };
    MIRROR.with(|m| {
        if let Some(old) = m.borrow_mut().replace(mirror) {
            old.root.remove();
        }
    });
    ctx.enable_accesskit();
    ctx.add_plugin(Plugin);
}

/// Says `text` in the page's polite live region (a screen reader reads it when it is idle).
pub fn say(text: &str) {
    with_mirror(|m| {
        // The same words again are a change too (a second identical verdict): a no-break
        // space, added or taken away, makes them one.
        let mut said = text.to_owned();
        if m.status
            .text_content()
            .is_some_and(|t| t.trim_end_matches('\u{a0}') == text)
        {
            m.repeat = !m.repeat;
            if m.repeat {
                said.push('\u{a0}');
            }
        }
        m.status.set_text_content(Some(&said));
    });
}

/// Takes the mirror off the page (the app stops).
pub fn remove() {
    MIRROR.with(|m| {
        if let Some(old) = m.borrow_mut().take() {
            old.root.remove();
        }
    });
}

/// What the mirror did over some frames: the benchmark mode reports it beside the frame
/// times, so that the tree's cost can be told apart from the rest of the frame.
#[derive(Clone, Copy, Debug, Default)]
pub struct Work {
    /// Trees egui built and the mirror applied.
    pub trees: u32,
    /// Nodes that differed from their last version (each one written to the DOM).
    pub changed: u32,
    /// Wall time spent applying them, milliseconds.
    pub ms: f64,
}

/// The mirror's work since the last call (zero without a mirror), and starts again.
pub fn take_work() -> Work {
    with_mirror(|m| std::mem::take(&mut m.work)).unwrap_or_default()
}

fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or(0.0, |p| p.now())
}

fn with_mirror<R>(f: impl FnOnce(&mut Mirror) -> R) -> Option<R> {
    MIRROR.with(|m| m.try_borrow_mut().ok()?.as_mut().map(f))
}

/// What kind of element a node is mirrored as; an element keeps its kind while its node
/// lives (a number field that is being typed into changes role, not element, so its focus
/// stays).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Kind {
    /// `<button>`, with an ARIA role when it is a checkbox, a radio, a combo box, a link…
    Button,
    /// `<input type="text">`: text fields and number fields.
    Field,
    /// `<input type="range">`.
    Range,
    /// `<h1>`…`<h6>`.
    Heading(u8),
    /// `<span>`: a label's text.
    Text,
    /// `<div>`: containers, pictures, anything else.
    Block,
}

impl Kind {
    fn of(node: &Node) -> Self {
        let kind = Self::of_role(node);
        // What can be clicked and is nothing else (egui's collapsing headers) is a button.
        if kind == Self::Block
            && node.supports_action(Action::Click)
            && aria_role(node.role()).is_none()
            && !matches!(node.role(), Role::ScrollBar | Role::Canvas | Role::Image)
        {
            return Self::Button;
        }
        kind
    }

    fn of_role(node: &Node) -> Self {
        match node.role() {
            Role::Button
            | Role::DefaultButton
            | Role::CheckBox
            | Role::RadioButton
            | Role::Switch
            | Role::ComboBox
            | Role::Link
            | Role::Tab
            | Role::MenuItem => Self::Button,
            Role::TextInput
            | Role::SearchInput
            | Role::SpinButton
            | Role::MultilineTextInput
            | Role::NumberInput => Self::Field,
            Role::Slider => Self::Range,
            Role::Heading => {
                Self::Heading(u8::try_from(node.level().unwrap_or(2).clamp(1, 6)).unwrap_or(2))
            }
            Role::Label => Self::Text,
            _ => Self::Block,
        }
    }

    fn tag(self) -> &'static str {
        match self {
            Self::Button => "button",
            Self::Field | Self::Range => "input",
            Self::Heading(1) => "h1",
            Self::Heading(2) => "h2",
            Self::Heading(3) => "h3",
            Self::Heading(4) => "h4",
            Self::Heading(5) => "h5",
            Self::Heading(_) => "h6",
            Self::Text => "span",
            Self::Block => "div",
        }
    }

    /// Whether two kinds can share one element (a field becomes a spin button and back).
    fn same_element(self, other: Self) -> bool {
        self == other
    }
}

/// The ARIA role written on the element, where its tag alone does not say it.
fn aria_role(role: Role) -> Option<&'static str> {
    Some(match role {
        Role::CheckBox => "checkbox",
        Role::RadioButton => "radio",
        Role::Switch => "switch",
        // A button that opens a list: egui's combo box has no text field to be a combobox.
        Role::ComboBox => "button",
        Role::Link => "link",
        Role::Tab => "tab",
        Role::TabList => "tablist",
        Role::TabPanel => "tabpanel",
        Role::MenuItem => "menuitem",
        Role::Menu => "menu",
        Role::MenuBar => "menubar",
        Role::SpinButton => "spinbutton",
        Role::Image | Role::Canvas => "img",
        Role::List => "list",
        Role::ListItem => "listitem",
        Role::ListBox => "listbox",
        Role::ListBoxOption => "option",
        Role::RadioGroup => "radiogroup",
        Role::Group => "group",
        Role::Window | Role::Dialog => "dialog",
        Role::ProgressIndicator => "progressbar",
        Role::Status => "status",
        Role::Alert => "alert",
        // egui's panels are unnamed panes: a landmark only where the app makes one.
        Role::Region => "region",
        Role::Main => "main",
        Role::Tooltip => "tooltip",
        Role::Table | Role::Grid => "table",
        Role::Row => "row",
        Role::Cell | Role::GridCell => "cell",
        Role::ColumnHeader => "columnheader",
        Role::RowHeader => "rowheader",
        Role::Splitter => "separator",
        _ => return None,
    })
}

struct Entry {
    element: web_sys::HtmlElement,
    kind: Kind,
    node: Node,
    /// The position and size last written (left, top, width, height), so that an unmoved
    /// element is not touched.
    place: [u64; 4],
}

struct Mirror {
    document: web_sys::Document,
    root: web_sys::HtmlElement,
    nodes: HashMap<NodeId, Entry>,
    tree_root: Option<NodeId>,
    focus: Option<NodeId>,
    /// What the page's elements asked of egui since the last frame.
    events: Vec<egui::Event>,
    /// Set while the mirror itself moves the DOM's focus (not a request to send back).
    focusing: bool,
    /// When egui last built the tree (egui's input time, seconds).
    tree_at: f64,
    /// The frame (its input time) last decided for, and whether it builds the tree.
    decided: (f64, bool),
    /// How many of the coming frames still build the tree because of a recent input.
    after_input: u8,
    /// The polite live region, after the tree.
    status: web_sys::HtmlElement,
    /// Whether the last words said were marked as a repeat.
    repeat: bool,
    /// Tab was pressed in eframe's canvas since the last tree: egui's focus moved by the
    /// keyboard, and the DOM's focus goes with it into the mirror.
    tabbed: bool,
    /// The name last given to eframe's typing input.
    typing_name: String,
    /// What the mirror did since [`take_work`] last read it.
    work: Work,
    _listeners: Vec<Closure<dyn FnMut(web_sys::Event)>>,
}

impl Mirror {
    fn new(ctx: &egui::Context, canvas: &web_sys::HtmlCanvasElement) -> Option<Self> {
        let document = canvas.owner_document()?;
        if let Some(old) = document.get_element_by_id(ROOT_ID) {
            old.remove();
        }
        let root: web_sys::HtmlElement = document.create_element("div").ok()?.dyn_into().ok()?;
        root.set_id(ROOT_ID);
        canvas.after_with_node_1(&root).ok()?;
        let status: web_sys::HtmlElement = document.create_element("div").ok()?.dyn_into().ok()?;
        status.set_id("qp-said");
        status.set_attribute("role", "status").ok()?;
        root.append_child(&status).ok()?;
        let mut listeners = Vec::new();
        for name in ["click", "focusin", "input", "change", "keydown"] {
            let ctx = ctx.clone();
            let listener =
                Closure::<dyn FnMut(web_sys::Event)>::new(move |event: web_sys::Event| {
                    let asked = with_mirror(|m| m.on_event(&event)).unwrap_or(false);
                    if asked {
                        ctx.request_repaint();
                    }
                });
            root.add_event_listener_with_callback(name, listener.as_ref().unchecked_ref())
                .ok()?;
            listeners.push(listener);
        }
        Some(Self {
            document,
            root,
            nodes: HashMap::new(),
            tree_root: None,
            focus: None,
            events: Vec::new(),
            focusing: false,
            tabbed: false,
            typing_name: String::new(),
            work: Work::default(),
            status,
            repeat: false,
            tree_at: f64::NEG_INFINITY,
            decided: (f64::NEG_INFINITY, true),
            after_input: 0,
            _listeners: listeners,
        })
    }

    /// Applies one tree update: new and changed nodes rewrite their elements, children are
    /// put in their order, nodes no longer in the tree leave the page.
    fn apply(&mut self, update: TreeUpdate, scale: f32) {
        let started = now_ms();
        self.apply_update(update, scale);
        self.work.trees += 1;
        self.work.ms += now_ms() - started;
    }

    fn apply_update(&mut self, update: TreeUpdate, scale: f32) {
        if let Some(tree) = &update.tree {
            self.tree_root = Some(tree.root);
        }
        let mut parents: Vec<NodeId> = Vec::new();
        let active = self.document.active_element();
        for (id, node) in update.nodes {
            // The root is the page itself (egui calls it a window).
            let root = Some(id) == self.tree_root;
            let kind = if root { Kind::Block } else { Kind::of(&node) };
            match self.nodes.get_mut(&id) {
                Some(entry) if entry.node == node => {}
                Some(entry) if entry.kind.same_element(kind) => {
                    self.work.changed += 1;
                    if entry.node.children() != node.children() {
                        parents.push(id);
                    }
                    // What the person is typing stays as typed until egui lets the field go.
                    let typing =
                        id == update.focus && active.as_ref().is_some_and(|a| *a == *entry.element);
                    write_node(&entry.element, kind, root, typing, &node, Some(&entry.node));
                    entry.node = node;
                }
                _ => {
                    let Some(element) = self.create(id, kind) else {
                        continue;
                    };
                    write_node(&element, kind, root, false, &node, None);
                    if let Some(old) = self.nodes.remove(&id) {
                        // The element changed kind: its children's elements move to the new
                        // one; its own text (a label's) does not, the new one has its name.
                        let mut child = old.element.first_element_child();
                        while let Some(moving) = child {
                            child = moving.next_element_sibling();
                            let _ = element.append_child(&moving);
                        }
                        let _ = old.element.replace_with_with_node_1(&element);
                    }
                    parents.push(id);
                    self.nodes.insert(
                        id,
                        Entry {
                            element,
                            kind,
                            node,
                            place: [u64::MAX; 4],
                        },
                    );
                }
            }
        }
        let Some(tree_root) = self.tree_root else {
            return;
        };
        for parent in parents {
            self.order_children(parent);
        }
        let root_node: &web_sys::Node = &self.root;
        if let Some(entry) = self.nodes.get(&tree_root)
            && entry.element.parent_node().as_ref() != Some(root_node)
        {
            let _ = self.root.insert_before(&entry.element, Some(&self.status));
        }
        let reached = self.place(tree_root, scale);
        self.nodes.retain(|id, entry| {
            let keep = reached.contains(id);
            if !keep {
                entry.element.remove();
            }
            keep
        });
        self.follow_focus(update.focus);
        self.name_the_typing_input();
    }

    /// Names the input eframe types through (its text agent, beside the canvas, focused
    /// while a pointer user types into a field) after the field it types into, or after the
    /// page when none: unnamed, a screen reader says only "text field".
    fn name_the_typing_input(&mut self) {
        let field = self
            .focus
            .filter(|id| self.nodes.get(id).is_some_and(|e| e.kind == Kind::Field));
        let name = field.map_or_else(|| self.document.title(), |id| self.name_of(id));
        if name == self.typing_name {
            return;
        }
        let input = self.root.parent_element().and_then(|p| {
            p.query_selector(":scope > input[type='text']")
                .ok()
                .flatten()
        });
        if let Some(input) = input {
            let _ = input.set_attribute("aria-label", &name);
            self.typing_name = name;
        }
    }

    /// A node's name as a screen reader reads it: its label, or its labels' text.
    fn name_of(&self, id: NodeId) -> String {
        let Some(entry) = self.nodes.get(&id) else {
            return String::new();
        };
        if let Some(label) = entry.node.label() {
            return label.to_owned();
        }
        let text = |id: &NodeId| {
            self.nodes
                .get(id)
                .and_then(|e| e.node.label().or(e.node.value()))
                .unwrap_or_default()
        };
        entry
            .node
            .labelled_by()
            .iter()
            .map(text)
            .collect::<Vec<_>>()
            .join(" ")
    }

    fn create(&self, id: NodeId, kind: Kind) -> Option<web_sys::HtmlElement> {
        let element: web_sys::HtmlElement = self
            .document
            .create_element(kind.tag())
            .ok()?
            .dyn_into()
            .ok()?;
        element.set_id(&element_id(id));
        match kind {
            Kind::Button => element.set_attribute("type", "button").ok()?,
            Kind::Field => element.set_attribute("type", "text").ok()?,
            Kind::Range => element.set_attribute("type", "range").ok()?,
            _ => {}
        }
        Some(element)
    }

    /// Puts the children of `parent` in their order under its element.
    fn order_children(&self, parent: NodeId) {
        let Some(entry) = self.nodes.get(&parent) else {
            return;
        };
        let mut next = entry.element.first_child();
        for child in entry.node.children() {
            let Some(child) = self.nodes.get(child) else {
                continue;
            };
            let child_node: &web_sys::Node = &child.element;
            if next.as_ref() == Some(child_node) {
                next = child_node.next_sibling();
            } else {
                let _ = entry.element.insert_before(child_node, next.as_ref());
            }
        }
    }

    /// Lays each element over its widget (positions relative to its parent element, whose
    /// origin a node without bounds shares) and returns the nodes reached from `root`.
    fn place(&mut self, root: NodeId, scale: f32) -> HashSet<NodeId> {
        let mut reached = HashSet::new();
        let mut stack = vec![(root, (0.0_f64, 0.0_f64))];
        let scale = f64::from(scale);
        while let Some((id, origin)) = stack.pop() {
            if !reached.insert(id) {
                continue;
            }
            let Some(entry) = self.nodes.get_mut(&id) else {
                continue;
            };
            let (place, own) = match entry.node.bounds() {
                Some(b) if b.x1 >= b.x0 && b.y1 >= b.y0 => {
                    let (x, y) = (b.x0 * scale, b.y0 * scale);
                    let (w, h) = ((b.x1 - b.x0) * scale, (b.y1 - b.y0) * scale);
                    ([x - origin.0, y - origin.1, w, h], (x, y))
                }
                _ => ([0.0; 4], origin),
            };
            // In tenths of a CSS pixel (their bits: exact), compared before anything is written.
            let place = place.map(|v| (v * 10.0).round().to_bits());
            if place != entry.place {
                // Through the style object: the page's CSP refuses style attributes.
                let style = entry.element.style();
                for (name, tenths) in ["left", "top", "width", "height"].iter().zip(place) {
                    let _ =
                        style.set_property(name, &format!("{}px", f64::from_bits(tenths) / 10.0));
                }
                entry.place = place;
            }
            for child in entry.node.children().iter().rev() {
                stack.push((*child, own));
            }
        }
        reached
    }

    /// egui's focus shown as the DOM's, while the DOM's focus is in the mirror (a keyboard or
    /// screen-reader user there; a pointer user keeps eframe's canvas and text input).
    fn follow_focus(&mut self, focus: NodeId) {
        let tabbed = std::mem::take(&mut self.tabbed);
        let focus = (Some(focus) != self.tree_root).then_some(focus);
        if focus == self.focus {
            return;
        }
        self.focus = focus;
        let in_mirror = self
            .document
            .active_element()
            .is_some_and(|a| self.root.contains(Some(&a)));
        if !(in_mirror || tabbed) {
            return;
        }
        if let Some(entry) = focus.and_then(|id| self.nodes.get(&id)) {
            let options = web_sys::FocusOptions::new();
            options.set_prevent_scroll(true);
            self.focusing = true;
            let _ = entry.element.focus_with_options(&options);
            self.focusing = false;
        }
    }

    /// A DOM event inside the mirror; true when it asked something of egui.
    fn on_event(&mut self, event: &web_sys::Event) -> bool {
        let Some(target) = event
            .target()
            .and_then(|t| t.dyn_into::<web_sys::Element>().ok())
        else {
            return false;
        };
        let Ok(Some(element)) = target.closest("[id^='qp-a11y-']") else {
            return false;
        };
        let Some(id) = node_id(&element.id()) else {
            return false;
        };
        let Some(entry) = self.nodes.get(&id) else {
            return false;
        };
        let node = &entry.node;
        let request = |action, data| {
            egui::Event::AccessKitActionRequest(ActionRequest {
                action,
                target_tree: TreeId::ROOT,
                target_node: id,
                data,
            })
        };
        let before = self.events.len();
        match event.type_().as_str() {
            "click" if node.supports_action(Action::Click) => {
                self.events.push(request(Action::Click, None));
            }
            "focusin" if !self.focusing && node.supports_action(Action::Focus) => {
                self.focus = Some(id);
                self.events.push(request(Action::Focus, None));
            }
            "input" => {
                let Some(input) = element.dyn_ref::<web_sys::HtmlInputElement>() else {
                    return false;
                };
                if entry.kind == Kind::Range {
                    if let Ok(value) = input.value().parse::<f64>() {
                        self.events.push(request(
                            Action::SetValue,
                            Some(ActionData::NumericValue(value)),
                        ));
                    }
                } else {
                    // egui edits a focused number field as text: both take the text.
                    let text = input.value().into_boxed_str();
                    self.events
                        .push(request(Action::SetValue, Some(ActionData::Value(text))));
                }
            }
            "keydown" if entry.kind == Kind::Block => {
                let Some(key) = event.dyn_ref::<web_sys::KeyboardEvent>() else {
                    return false;
                };
                // A focused view's keys go to egui, as they would from the canvas.
                if let Some(pressed) = view_key(&key.key()) {
                    key.prevent_default();
                    self.events.extend(key_press(pressed));
                }
            }
            "keydown" if entry.kind == Kind::Field => {
                let Some(key) = event.dyn_ref::<web_sys::KeyboardEvent>() else {
                    return false;
                };
                // Enter and Escape end typing as they do in egui's own field (Enter reads a
                // number with the app's own parser, as if typed in the canvas).
                let pressed = match key.key().as_str() {
                    "Enter" => Some(egui::Key::Enter),
                    "Escape" => Some(egui::Key::Escape),
                    _ => None,
                };
                if let Some(pressed) = pressed {
                    key.prevent_default();
                    self.events.extend(key_press(pressed));
                }
            }
            _ => {}
        }
        self.events.len() > before
    }
}

fn is_focus_request(event: &egui::Event) -> bool {
    matches!(event, egui::Event::AccessKitActionRequest(r) if r.action == Action::Focus)
}

/// The keys a focused 3D view takes (`KeyboardEvent.key` names).
fn view_key(name: &str) -> Option<egui::Key> {
    Some(match name {
        "ArrowLeft" => egui::Key::ArrowLeft,
        "ArrowRight" => egui::Key::ArrowRight,
        "ArrowUp" => egui::Key::ArrowUp,
        "ArrowDown" => egui::Key::ArrowDown,
        "+" => egui::Key::Plus,
        "=" => egui::Key::Equals,
        "-" => egui::Key::Minus,
        "0" => egui::Key::Num0,
        _ => return None,
    })
}

/// A key pressed and released, as egui hears it from a keyboard.
fn key_press(key: egui::Key) -> [egui::Event; 2] {
    [true, false].map(|pressed| egui::Event::Key {
        key,
        physical_key: None,
        pressed,
        repeat: false,
        modifiers: egui::Modifiers::NONE,
    })
}

fn element_id(id: NodeId) -> String {
    format!("{ROOT_ID}-{}", id.0)
}

fn node_id(element_id: &str) -> Option<NodeId> {
    element_id
        .strip_prefix(ROOT_ID)?
        .strip_prefix('-')?
        .parse()
        .ok()
        .map(NodeId)
}

/// Sets or removes one attribute.
fn attribute(element: &web_sys::HtmlElement, name: &str, value: Option<&str>) {
    let _ = match value {
        Some(value) => element.set_attribute(name, value),
        None => element.remove_attribute(name),
    };
}

/// Writes what `node` says onto its element (`old`: what the element said before, so that
/// only what changed is written).
fn write_node(
    element: &web_sys::HtmlElement,
    kind: Kind,
    root: bool,
    typing: bool,
    node: &Node,
    old: Option<&Node>,
) {
    let changed = |get: &dyn Fn(&Node) -> Option<String>| {
        let now = get(node);
        match old {
            Some(old) if get(old) == now => None,
            _ => Some(now),
        }
    };
    if let Some(role) = changed(&|n| aria_role(n.role()).filter(|_| !root).map(str::to_owned)) {
        // A heading's tag says it; a field's tag says textbox.
        attribute(element, "role", role.as_deref());
    }
    let name = |n: &Node| {
        n.label().map(str::to_owned).or_else(|| {
            matches!(n.role(), Role::Label | Role::Heading | Role::ComboBox)
                .then(|| n.value().map(str::to_owned))
                .flatten()
        })
    };
    if let Some(label) = changed(&|n| name(n)) {
        match kind {
            // A button's and a heading's name is their text; a label's text is itself.
            Kind::Button | Kind::Heading(_) | Kind::Text => {
                element.set_text_content(label.as_deref());
            }
            _ => attribute(element, "aria-label", label.as_deref()),
        }
    }
    let own_id = element.id();
    if let Some(by) = changed(&|n| {
        (!n.labelled_by().is_empty()).then(|| {
            let mut ids: Vec<String> = n.labelled_by().iter().map(|id| element_id(*id)).collect();
            // A combo box is named by its label, then what it shows (its own text).
            if n.role() == Role::ComboBox {
                ids.push(own_id.clone());
            }
            ids.join(" ")
        })
    }) {
        attribute(element, "aria-labelledby", by.as_deref());
    }
    // A picture that takes the focus (a 3D view: its keys turn it) is in the Tab order.
    if let Some(tab) = changed(&|n| {
        (kind == Kind::Block && n.supports_action(Action::Focus)).then(|| "0".to_owned())
    }) {
        attribute(element, "tabindex", tab.as_deref());
    }
    if let Some(description) = changed(&|n| n.description().map(str::to_owned)) {
        attribute(element, "aria-description", description.as_deref());
    }
    if let Some(disabled) = changed(&|n| n.is_disabled().then(String::new)) {
        match kind {
            Kind::Button | Kind::Field | Kind::Range => {
                attribute(element, "disabled", disabled.as_deref());
            }
            _ => attribute(element, "aria-disabled", disabled.map(|_| "true")),
        }
    }
    if let Some(toggled) = changed(&|n| {
        n.toggled().map(|t| {
            match t {
                Toggled::True => "true",
                Toggled::False => "false",
                Toggled::Mixed => "mixed",
            }
            .to_owned()
        })
    }) {
        // A toggled button (egui's selectable label) is pressed; the rest are checked.
        let name = if node.role() == Role::Button {
            "aria-pressed"
        } else {
            "aria-checked"
        };
        attribute(element, name, toggled.as_deref());
    }
    if let Some(popup) = changed(&|n| (n.role() == Role::ComboBox).then(|| "listbox".to_owned())) {
        attribute(element, "aria-haspopup", popup.as_deref());
    }
    if let Some(expanded) = changed(&|n| {
        n.is_expanded()
            .or((n.role() == Role::ComboBox).then_some(false))
            .map(|e| e.to_string())
    }) {
        attribute(element, "aria-expanded", expanded.as_deref());
    }
    if let Some(selected) = changed(&|n| n.is_selected().map(|s| s.to_string())) {
        attribute(element, "aria-selected", selected.as_deref());
    }
    if let Some(placeholder) = changed(&|n| n.placeholder().map(str::to_owned)) {
        attribute(element, "placeholder", placeholder.as_deref());
    }
    let number = |x: Option<f64>| x.filter(|x| x.is_finite()).map(|x| x.to_string());
    match kind {
        Kind::Range => {
            for (name, get) in [
                ("min", Node::min_numeric_value as fn(&Node) -> Option<f64>),
                ("max", Node::max_numeric_value),
                ("step", Node::numeric_value_step),
            ] {
                if let Some(value) = changed(&|n| number(get(n))) {
                    attribute(element, name, value.as_deref());
                }
            }
            if let Some(value) = changed(&|n| number(n.numeric_value()))
                && let Some(input) = element.dyn_ref::<web_sys::HtmlInputElement>()
            {
                input.set_value(value.as_deref().unwrap_or_default());
            }
            if let Some(text) = changed(&|n| n.value().map(str::to_owned)) {
                attribute(element, "aria-valuetext", text.as_deref());
            }
        }
        Kind::Field => {
            if let Some(text) = changed(&|n| n.value().map(str::to_owned))
                && !typing
                && let Some(input) = element.dyn_ref::<web_sys::HtmlInputElement>()
            {
                input.set_value(text.as_deref().unwrap_or_default());
            }
            for (name, get) in [
                (
                    "aria-valuemin",
                    Node::min_numeric_value as fn(&Node) -> Option<f64>,
                ),
                ("aria-valuemax", Node::max_numeric_value),
                ("aria-valuenow", Node::numeric_value),
            ] {
                if let Some(value) = changed(&|n| number(get(n))) {
                    attribute(element, name, value.as_deref());
                }
            }
        }
        Kind::Block => {
            if let Some(now) = changed(&|n| number(n.numeric_value())) {
                attribute(element, "aria-valuenow", now.as_deref());
            }
        }
        _ => {}
    }
}
