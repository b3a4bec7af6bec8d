//! The row cursor of a tab's parameter panel (Dampers, Road, Tyre): Up and
//! Down move one row and stop at the ends, Home and End jump to them.

use crate::tui::action::Action;

/// Apply a cursor `action` to `selected` in a panel of `rows` rows (at
/// least one); true when the action was a cursor move (and so handled).
pub fn move_cursor(selected: &mut usize, rows: usize, action: &Action) -> bool {
    let last = rows.saturating_sub(1);
    *selected = match action {
        Action::Up => selected.saturating_sub(1),
        Action::Down => (*selected + 1).min(last),
        Action::Home => 0,
        Action::End => last,
        _ => return false,
    };
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stops_at_both_ends_and_ignores_other_actions() {
        let mut s = 0;
        assert!(move_cursor(&mut s, 3, &Action::Up));
        assert_eq!(s, 0);
        for expected in [1, 2, 2] {
            move_cursor(&mut s, 3, &Action::Down);
            assert_eq!(s, expected);
        }
        move_cursor(&mut s, 3, &Action::Home);
        assert_eq!(s, 0);
        move_cursor(&mut s, 3, &Action::End);
        assert_eq!(s, 2);
        assert!(!move_cursor(&mut s, 3, &Action::NudgeUp));
        assert_eq!(s, 2);
    }
}
