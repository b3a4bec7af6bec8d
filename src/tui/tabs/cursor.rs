//! The row cursor of a tab's parameter panel (Dampers, Road, Tyre,
//! Optimise): Up and Down move one row and stop at the ends, Home and End
//! jump to them, and `+`/`-` step the selected parameter.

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

/// What an action asks of a parameter panel.
#[derive(Debug, PartialEq)]
pub enum PanelInput<'a> {
    /// A cursor move, already applied to the selection.
    Moved,
    /// Step the selected parameter one notch, up (larger) or down.
    Step {
        /// True for `NudgeUp`.
        up: bool,
    },
    /// Any other action, for the tab itself.
    Other(&'a Action),
}

/// Sort `action` for a panel of `rows` rows: apply a cursor move to
/// `selected`, or say which step or other action it is.
pub fn panel_input<'a>(selected: &mut usize, rows: usize, action: &'a Action) -> PanelInput<'a> {
    if move_cursor(selected, rows, action) {
        return PanelInput::Moved;
    }
    match action {
        Action::NudgeUp => PanelInput::Step { up: true },
        Action::NudgeDown => PanelInput::Step { up: false },
        other => PanelInput::Other(other),
    }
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

    #[test]
    fn panel_input_sorts_moves_steps_and_the_rest() {
        let mut s = 1;
        assert_eq!(panel_input(&mut s, 3, &Action::Down), PanelInput::Moved);
        assert_eq!(s, 2);
        assert_eq!(panel_input(&mut s, 3, &Action::NudgeUp), PanelInput::Step { up: true });
        assert_eq!(panel_input(&mut s, 3, &Action::NudgeDown), PanelInput::Step { up: false });
        assert_eq!(panel_input(&mut s, 3, &Action::NextDamper), PanelInput::Other(&Action::NextDamper));
        assert_eq!(s, 2);
    }
}
