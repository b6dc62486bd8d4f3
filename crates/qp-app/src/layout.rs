//! How the window is shared between the picture and the controls, chosen from its size alone
//! (so a share link opened on two screens of the same size looks the same).

/// The arrangement of the full page (the embed is always the view alone).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// A wide window: the side panel, of a width set by the window's, beside the views.
    Desktop,
    /// A tablet, or a phone held sideways: a narrower side panel that folds away.
    Compact,
    /// A phone held upright: the picture on top, the controls in a sheet below, the lesson
    /// list, language and help in a menu.
    Phone,
}

impl Layout {
    /// Windows narrower than this (points) and not wider than tall are phones held upright.
    pub const PHONE_MAX_WIDTH: f32 = 600.0;
    /// Windows at least this wide (points) get the desktop's side panel.
    pub const DESKTOP_MIN_WIDTH: f32 = 960.0;
    /// The share of the window's height an open controls sheet takes on a phone: the picture
    /// keeps more than half of the screen.
    pub const SHEET_SHARE: f32 = 0.4;

    /// The layout for a window of `size` points.
    #[must_use]
    pub fn for_window(size: egui::Vec2) -> Self {
        if size.x < Self::PHONE_MAX_WIDTH && size.y >= size.x {
            Self::Phone
        } else if size.x < Self::DESKTOP_MIN_WIDTH {
            Self::Compact
        } else {
            Self::Desktop
        }
    }

    /// The side panel's width (points) in a window `window` points wide (none on a phone).
    ///
    /// A function of the window alone: a panel that grew with its content would make a
    /// reopened link look different after other lessons were visited.
    #[must_use]
    pub fn side_panel_width(self, window: f32) -> f32 {
        match self {
            Self::Desktop => (window * 0.32).clamp(320.0, 440.0).min(window * 0.5),
            Self::Compact => (window * 0.4).clamp(320.0, 360.0).min(window * 0.5),
            Self::Phone => 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phones_tablets_and_desktops_get_their_layouts() {
        let of = |w, h| Layout::for_window(egui::vec2(w, h));
        assert_eq!(of(390.0, 844.0), Layout::Phone);
        assert_eq!(of(360.0, 640.0), Layout::Phone);
        assert_eq!(of(844.0, 390.0), Layout::Compact);
        assert_eq!(of(768.0, 1024.0), Layout::Compact);
        assert_eq!(of(500.0, 400.0), Layout::Compact);
        assert_eq!(of(1000.0, 640.0), Layout::Desktop);
        assert_eq!(of(1280.0, 800.0), Layout::Desktop);
    }

    #[test]
    fn the_views_keep_most_of_the_width_beside_a_panel() {
        for w in [600.0, 667.0, 768.0, 844.0, 959.0, 960.0, 1280.0, 2560.0] {
            let layout = Layout::for_window(egui::vec2(w, 500.0));
            let panel = layout.side_panel_width(w);
            assert!(panel >= 300.0 && panel <= w * 0.5, "{w}: {panel}");
        }
        assert!((Layout::Desktop.side_panel_width(1280.0) - 409.6).abs() < 1e-3);
        assert!(Layout::Compact.side_panel_width(844.0) <= 0.4 * 844.0);
    }
}
