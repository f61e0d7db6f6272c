//! The changes an edit or a movement makes to the state: accept new
//! parameters (with undo), step a field, move the focus or the time cursor,
//! show a notice, ask to quit.

use super::{panel_len, App, Confirm, Mode, Notice, Undo, HISTORY_LIMIT, PANELS};
use crate::params::{Checked, Field};

impl App {
    /// Keep `undo` for `u`, dropping the oldest beyond [`HISTORY_LIMIT`].
    pub(super) fn remember(&mut self, undo: Undo) {
        self.history.push(undo);
        if self.history.len() > HISTORY_LIMIT {
            self.history.remove(0);
        }
    }

    /// Replace the parameters with `p`, remembering the old ones for undo,
    /// and recompute.
    pub(super) fn accept(&mut self, p: Checked) {
        if p == self.params {
            return;
        }
        let old = std::mem::replace(&mut self.params, p);
        self.remember(Undo {
            params: old,
            before_load: None,
        });
        if matches!(self.notice, Some(Notice::Error(_))) {
            self.notice = None;
        }
        self.request_solve();
    }

    /// Show `e` as the last error.
    pub(super) fn error(&mut self, e: impl std::fmt::Display) {
        self.notice = Some(Notice::Error(e.to_string()));
    }

    /// Show `m` as something done.
    pub(super) fn info(&mut self, m: impl std::fmt::Display) {
        self.notice = Some(Notice::Info(m.to_string()));
    }

    /// Step the focused field `steps` times (refused beyond its range).
    pub(super) fn step(&mut self, steps: i32) {
        let f = self.focused_field();
        let before = f.get(&self.params);
        let (v, cut) = f.step_within_auto(&self.params, steps, engine_auto(f, &self.params));
        if v == before {
            if cut {
                self.info(format!(
                    "{} = {before} is at its limit ({})",
                    f.key,
                    f.allowed()
                ));
            }
            return;
        }
        match self.edited(f, v.clone()) {
            Ok(p) => {
                self.accept(p);
                if cut {
                    self.info(format!(
                        "{} = {v}: stopped at its limit ({})",
                        f.key,
                        f.allowed()
                    ));
                } else {
                    self.say_if_unused(f);
                }
            }
            Err(e) => self.error(e),
        }
    }

    /// After an edit of `f`: if another setting makes it unused, say that
    /// the value is kept but not used (the panel shows what is used).
    pub(super) fn say_if_unused(&mut self, f: &Field) {
        if let Some(u) = f.unused(&self.params) {
            let v = f.get(&self.params);
            self.info(format!("{} = {v} is kept but {}", f.key, u.reason));
        }
    }

    /// Focus the field `delta` places down the panel (wrapping).
    pub(super) fn move_field(&mut self, delta: i32) {
        let i = self.panel % PANELS.len();
        let n = panel_len(PANELS[i]) as i32;
        if n > 0 {
            self.field[i] = (self.field[i] as i32 + delta).rem_euclid(n) as usize;
        }
    }

    /// Move the time cursor by hundredths of the solved series' span
    /// ([`App::time_span`]), within it.
    pub(super) fn move_cursor(&mut self, hundredths: i32) {
        let [t0, t1] = self.time_span();
        let t = t1 - t0;
        self.cursor_t = (self.cursor_t + f64::from(hundredths) * t / 100.0).clamp(t0, t1);
    }

    /// Quit, or ask first when there are unsaved edits.
    pub(super) fn quit_requested(&mut self) {
        if self.modified() {
            self.mode = Mode::Confirm(Confirm::Quit);
        } else {
            self.quit = true;
        }
    }
}

/// The value `auto` stands for where only the engine computes it (the
/// field table's rule is in words): for `flex.preactuation_s` the exact
/// inverse's window as a run of `p` chooses it ([`crate::engine::window`]),
/// 0 s where the exact inverse is not in use. None for the other fields,
/// and for a value that is not `auto`.
fn engine_auto(f: &Field, p: &Checked) -> Option<f64> {
    let auto = f.key == "flex.preactuation_s" && f.get(p) == crate::params::Value::Auto;
    auto.then(|| crate::engine::exact_window(p).map_or(0.0, |w| w.preactuation_s))
}

#[cfg(test)]
mod tests {
    use super::engine_auto;
    use crate::params::{field, HubModel, Inverse, Value};

    #[test]
    fn a_step_from_auto_pre_actuation_starts_at_the_window_the_run_uses() {
        let mut p = crate::presets::load_embedded("quintic-profile").unwrap();
        p.flex.hub = HubModel::Root;
        p.flex.inverse = Inverse::Exact;
        let checked = p.check().unwrap();
        let f = field("flex.preactuation_s").unwrap();
        let window = crate::engine::solve(&checked)
            .unwrap()
            .summary
            .exact
            .unwrap();
        let auto = engine_auto(f, &checked);
        assert_eq!(auto, Some(window.preactuation_s));
        let (v, cut) = f.step_within_auto(&checked, 1, auto);
        let to = window.preactuation_s + f.step;
        assert!(
            matches!(v, Value::Real(x) if (x - to).abs() < 1e-9) && !cut,
            "{v:?} {cut}"
        );
        // another field, or a value given, asks the engine nothing
        assert_eq!(engine_auto(field("flex.modes").unwrap(), &checked), None);
    }
}
