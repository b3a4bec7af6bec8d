//! The tab bar's layout: which tabs are shown where. Every tab is reachable
//! at any width: when the titles do not fit, the bar scrolls so the current
//! tab is always shown, with `‹` / `›` marking tabs hidden to either side.
//! The view draws from [`layout`] and a mouse click is hit-tested against
//! the same layout, so what is clicked is what is drawn.

/// One shown tab: its index and its columns in the bar.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Slot {
    /// Index of the tab.
    pub index: usize,
    /// First column [columns from the bar's left edge].
    pub x: u16,
    /// Width including one space of padding each side [columns].
    pub width: u16,
}

/// The bar at one width.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BarLayout {
    /// The shown tabs, left to right.
    pub slots: Vec<Slot>,
    /// Tabs hidden to the left (`‹` drawn at column 0).
    pub hidden_left: bool,
    /// Tabs hidden to the right (`›` drawn after the last slot).
    pub hidden_right: bool,
    /// Columns the tabs (and markers) take [columns].
    pub used: u16,
}

/// Width of a marker with its space [columns].
const MARKER: u16 = 2;

/// Lay out tabs of `titles` (their character counts) in `width` columns
/// with `active` always shown. Titles are padded by a space each side and
/// divided by `|`.
pub fn layout(titles: &[usize], active: usize, width: u16) -> BarLayout {
    let w = |i: usize| titles[i] as u16 + 2;
    let span =
        |from: usize, to: usize| -> u16 { (from..to).map(w).sum::<u16>() + (to - from).saturating_sub(1) as u16 };
    let n = titles.len();
    let (start, end) = if span(0, n) <= width {
        (0, n)
    } else {
        // Room left for tabs between the two markers.
        let room = |from: usize, to: usize| {
            let markers = if from > 0 { MARKER } else { 0 } + if to < n { MARKER } else { 0 };
            span(from, to) + markers <= width
        };
        let mut start = 0;
        while start < active && !room(start, active + 1) {
            start += 1;
        }
        let mut end = active + 1;
        while end < n && room(start, end + 1) {
            end += 1;
        }
        (start, end)
    };
    let hidden_left = start > 0;
    let mut x = if hidden_left { MARKER } else { 0 };
    let mut slots = Vec::new();
    for index in start..end {
        slots.push(Slot { index, x, width: w(index) });
        x += w(index) + 1;
    }
    let hidden_right = end < n;
    let used = x.saturating_sub(1) + if hidden_right { MARKER } else { 0 };
    BarLayout { slots, hidden_left, hidden_right, used: used.min(width) }
}

impl BarLayout {
    /// The tab drawn at column `x`, if any.
    pub fn hit(&self, x: u16) -> Option<usize> {
        self.slots.iter().find(|s| x >= s.x && x < s.x + s.width).map(|s| s.index)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The workbench's eleven titles.
    const TITLES: [&str; 11] = [
        "Setup",
        "Ride",
        "Dampers",
        "Response",
        "Ride sim",
        "Handling",
        "Kinematics",
        "Optimise",
        "Tyre",
        "Road",
        "Bridge",
    ];

    fn lens() -> Vec<usize> {
        TITLES.iter().map(|t| t.len()).collect()
    }

    #[test]
    fn all_tabs_fit_a_wide_bar() {
        let l = layout(&lens(), 0, 200);
        assert_eq!(l.slots.len(), 11);
        assert!(!l.hidden_left && !l.hidden_right);
        // 72 title characters + 2 padding each + 10 dividers.
        assert_eq!(l.used, 72 + 22 + 10);
        assert_eq!(l.hit(0), Some(0));
        assert_eq!(l.hit(6), Some(0), "` Setup ` is columns 0..=6");
        assert_eq!(l.hit(7), None, "the divider is no tab");
        assert_eq!(l.hit(8), Some(1), "` Ride ` starts after the divider");
    }

    #[test]
    fn at_80_columns_every_tab_is_shown_when_it_is_the_current_one() {
        for active in 0..TITLES.len() {
            let l = layout(&lens(), active, 60);
            assert!(l.slots.iter().any(|s| s.index == active), "tab {active} shown");
            assert!(l.used <= 60, "{l:?}");
            let shown: Vec<usize> = l.slots.iter().map(|s| s.index).collect();
            assert_eq!(l.hidden_left, shown[0] > 0);
            assert_eq!(l.hidden_right, *shown.last().unwrap() < TITLES.len() - 1);
            // Consecutive tabs: none is skipped inside the window.
            assert!(shown.windows(2).all(|p| p[1] == p[0] + 1));
        }
    }
}
