//! The changes an edit or a movement makes to the state: accept new
//! parameters (with undo), step a field, move the focus or the time cursor,
//! show a notice, ask to quit.

use super::{panel_len, App, Confirm, Effect, Mode, Notice, Quit, Undo, HISTORY_LIMIT, PANELS};
use crate::params::{Checked, Field, Kind, Value, FIELDS};

impl App {
    /// Keep `undo` for `u`, dropping the oldest beyond [`HISTORY_LIMIT`]; a
    /// new edit or load ends what could be redone.
    pub(super) fn remember(&mut self, undo: Undo) {
        self.doc.redo.clear();
        self.keep_for_undo(undo);
    }

    fn keep_for_undo(&mut self, undo: Undo) {
        self.doc.history.push(undo);
        if self.doc.history.len() > HISTORY_LIMIT {
            self.doc.history.remove(0);
        }
    }

    /// Replace the parameters with `p`, remembering the old ones for undo,
    /// and recompute.
    pub(super) fn accept(&mut self, p: Checked) {
        if p == self.doc.params {
            return;
        }
        let old = std::mem::replace(&mut self.doc.params, p);
        self.remember(Undo {
            params: old,
            before_load: None,
        });
        if matches!(self.ui.notice, Some(Notice::Error(_))) {
            self.ui.notice = None;
        }
        self.request_solve();
    }

    /// Show `e` as the last error.
    pub(super) fn error(&mut self, e: impl std::fmt::Display) {
        self.ui.notice = Some(Notice::Error(e.to_string()));
    }

    /// Show `m` as something done.
    pub(super) fn info(&mut self, m: impl std::fmt::Display) {
        self.ui.notice = Some(Notice::Info(m.to_string()));
    }

    /// Step the focused field `steps` times (refused beyond its range).
    pub(super) fn step(&mut self, steps: i32) {
        let f = self.focused_field();
        let before = f.get(&self.doc.params);
        let (v, cut) =
            f.step_within_auto(&self.doc.params, steps, engine_auto(f, &self.doc.params));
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
        let is_choice = matches!(f.kind, Kind::Choice(_) | Kind::Bool);
        let first = self.edited(f, v.clone());
        if is_choice && first.is_err() {
            if let Some((v, p, skipped)) = self.next_allowed(f, steps) {
                let e = first.err().map(|e| e.to_string()).unwrap_or_default();
                self.accept(p);
                self.info(format!(
                    "{} = {v} ({} skipped: {e})",
                    f.key,
                    skipped.join(", ")
                ));
                return;
            }
        }
        match first {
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

    /// A choice `steps` away refused by the check: the next one in that
    /// direction that the check takes, its parameters and the choices
    /// skipped (None when only the current one is taken).
    fn next_allowed(&self, f: &Field, steps: i32) -> Option<(Value, Checked, Vec<String>)> {
        let n = match f.kind {
            Kind::Choice(options) => options.len() as i32,
            _ => 2,
        };
        let before = f.get(&self.doc.params);
        let dir = steps.signum();
        let mut skipped = Vec::new();
        for k in 0..n {
            let (v, _) = f.step_within(&self.doc.params, steps + dir * k);
            if v == before {
                return None;
            }
            match self.edited(f, v.clone()) {
                Ok(p) => return Some((v, p, skipped)),
                Err(_) => skipped.push(v.to_string()),
            }
        }
        None
    }

    /// `u`: back to the state before the last edit or load, saying what
    /// changed (the field, old → new; for a load, which preset); `U` can
    /// take it forward again.
    pub(super) fn undo(&mut self) {
        // an edit whose run could not be computed was taken back already
        // (App::refuse): nothing to undo in it
        while self
            .doc
            .history
            .last()
            .is_some_and(|u| u.before_load.is_none() && u.params == self.doc.params)
        {
            self.doc.history.pop();
        }
        let Some(u) = self.doc.history.pop() else {
            self.info(if self.doc.redo.is_empty() {
                "nothing to undo"
            } else {
                "nothing more to undo (U redoes)"
            });
            return;
        };
        let loaded = self.preset_label();
        let (inverse, changes) = self.go_to(u);
        let what = if inverse.before_load.is_some() {
            format!(
                "undone: the load of {loaded}, back to {}",
                self.preset_label()
            )
        } else {
            format!("undone: {changes}")
        };
        self.doc.redo.push(inverse);
        let more = match self.doc.history.len() {
            0 => "nothing more to undo".to_string(),
            n => format!("{n} more to undo"),
        };
        self.info(format!("{what} ({more}; U redoes)"));
    }

    /// `U` / Ctrl-R: what the last `u` undid, done again.
    pub(super) fn redo(&mut self) {
        let Some(r) = self.doc.redo.pop() else {
            self.info("nothing to redo");
            return;
        };
        let (inverse, changes) = self.go_to(r);
        let what = if inverse.before_load.is_some() {
            format!("redone: loaded {} again", self.preset_label())
        } else {
            format!("redone: {changes}")
        };
        self.keep_for_undo(inverse);
        let more = match self.doc.redo.len() {
            0 => String::new(),
            n => format!(" ({n} more to redo)"),
        };
        self.info(format!("{what}{more}"));
    }

    /// Go to the state `to` keeps, recomputed; the step back and the fields
    /// changed, in words.
    fn go_to(&mut self, to: Undo) -> (Undo, String) {
        let changes = changes(&self.doc.params, &to.params);
        let before_load = to.before_load.map(|b| {
            let (origin, baseline) = *b;
            Box::new((
                std::mem::replace(&mut self.doc.origin, origin),
                std::mem::replace(&mut self.doc.baseline, baseline),
            ))
        });
        let inverse = Undo {
            params: std::mem::replace(&mut self.doc.params, to.params),
            before_load,
        };
        if matches!(self.ui.notice, Some(Notice::Error(_))) {
            self.ui.notice = None;
        }
        self.request_solve();
        (inverse, changes)
    }

    /// After an edit of `f`: if another setting makes it unused, say that
    /// the value is kept but not used (the panel shows what is used).
    pub(super) fn say_if_unused(&mut self, f: &Field) {
        if let Some(u) = f.unused(&self.doc.params) {
            let v = f.get(&self.doc.params);
            self.info(format!("{} = {v} is kept but {}", f.key, u.reason));
        }
    }

    /// Focus the field `delta` places down the panel (wrapping).
    pub(super) fn move_field(&mut self, delta: i32) {
        let i = self.ui.panel % PANELS.len();
        let n = panel_len(PANELS[i]) as i32;
        if n > 0 {
            self.ui.field[i] = (self.ui.field[i] as i32 + delta).rem_euclid(n) as usize;
        }
    }

    /// Move the time cursor by hundredths of the solved series' span
    /// ([`App::time_span`]), within it.
    pub(super) fn move_cursor(&mut self, hundredths: i32) {
        let [t0, t1] = self.time_span();
        let t = t1 - t0;
        self.ui.cursor_t = (self.ui.cursor_t + f64::from(hundredths) * t / 100.0).clamp(t0, t1);
    }

    /// Quit, or ask first when there are unsaved edits (an entry or a
    /// prompt open is kept for the question's Esc, its text with it).
    pub(super) fn quit_requested(&mut self) -> Option<Effect> {
        let open = std::mem::replace(&mut self.ui.mode, Mode::Normal);
        self.ui.notice = None;
        if self.modified() {
            if matches!(open, Mode::Editing(_) | Mode::Prompt(_)) {
                self.ui.before_quit = Some(Box::new(open));
            }
            self.ui.mode = Mode::Confirm(Confirm::Quit);
            None
        } else {
            Some(Effect::Quit(Quit::AsAsked))
        }
    }
}

/// The fields that differ from `from` to `to`, in words: `key old → new`,
/// two at most and how many more.
fn changes(from: &Checked, to: &Checked) -> String {
    let all: Vec<String> = FIELDS
        .iter()
        .filter_map(|f| {
            let (a, b) = (f.get(from), f.get(to));
            (a != b).then(|| format!("{} {a} → {b}", f.key))
        })
        .collect();
    match all.len() {
        0 => "no field changed".to_string(),
        1 | 2 => all.join(", "),
        n => format!("{}, {} and {} more fields", all[0], all[1], n - 2),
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
