//! For the unit tests: [`update`] with the solves and views' work it asks
//! for done at once ([`crate::tui::Inline`]), their answers applied; the
//! other effects (file I/O, the terminal's, quitting) returned to look at.

use super::{App, Effect, Msg};
use crate::tui::Executor;

/// Apply `msg` as [`super::update()`] does, then do every solve and view's
/// work it asks for (and those their answers ask for) at once; the other
/// effects, in order.
pub(crate) fn update(app: &mut App, msg: Msg) -> Vec<Effect> {
    let mut inline = crate::tui::Inline::default();
    let mut queue = std::collections::VecDeque::from(super::update(app, msg));
    let mut rest = Vec::new();
    while let Some(effect) = queue.pop_front() {
        match effect {
            Effect::Solve(_) | Effect::ComputeView(_) => {
                if let Ok(Some(answer)) = inline.execute(effect) {
                    queue.extend(super::update(app, answer));
                }
            }
            Effect::CancelSolve | Effect::CancelView | Effect::MouseCapture(_) => {}
            other => rest.push(other),
        }
    }
    rest
}

/// True when `effects` ask to quit.
pub(crate) fn quits(effects: &[Effect]) -> bool {
    effects.iter().any(|e| matches!(e, Effect::Quit(_)))
}
