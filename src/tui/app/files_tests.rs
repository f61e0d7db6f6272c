//! The unit tests of `files.rs` (src/tui/app/files.rs), kept apart so that the module reads as what it does.

use super::super::inline::update;
use super::super::{Msg, View};
use super::*;
use crate::presets::recovery;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("flexarm-files-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// fig4d with alpha 100 deg and l2 0.7 m (an edit the key parameters
/// of a title do not show).
fn fig4d_edited() -> App {
    let mut a = App::with_preset("fig4d").unwrap();
    a.modify_params(|p| {
        p.surface.alpha_deg = 100.0;
        p.arm.l2 = 0.7;
    })
    .unwrap();
    update(&mut a, Msg::Tick(std::time::Duration::ZERO));
    a
}

fn prompt_text(a: &App) -> String {
    match &a.ui.mode {
        Mode::Prompt(p) => p.text.clone(),
        m => panic!("a prompt expected, not {m:?}"),
    }
}

#[test]
fn an_edited_case_is_exported_and_drawn_as_edited_with_every_edit() {
    let mut a = fig4d_edited();
    assert_eq!(a.edited_label(), "fig4d*");
    update(&mut a, Msg::Export);
    assert_eq!(prompt_text(&a), "fig4d-edited.csv");
    update(&mut a, Msg::Cancel);
    update(&mut a, Msg::Figure);
    assert_eq!(prompt_text(&a), "fig4d-edited.svg");
    update(&mut a, Msg::Cancel);
    let svg = a.view_svg().unwrap();
    assert!(svg.contains("Fig. 4d, edited (fig4d*)"), "the title");
    assert!(
        svg.contains("edited: arm.l2 = 0.7 m, surface.alpha_deg = 100 deg"),
        "every edit listed"
    );
    assert!(!svg.contains("Fig. 4d (fig4d)"), "never the preset's title");
    // the alphas: alpha is the compared field, l2 is still an edit
    a.ui.view = View::Alphas;
    update(&mut a, Msg::Tick(std::time::Duration::ZERO));
    update(&mut a, Msg::Figure);
    assert_eq!(prompt_text(&a), "fig4d-edited-alphas.svg");
    update(&mut a, Msg::Cancel);
    let svg = a.view_svg().unwrap();
    assert!(svg.contains("edited: arm.l2 = 0.7 m"), "{}", &svg[..2000]);
    // the heat map: rx and alpha are its axes, l2 is an edit
    a.ui.view = View::HeatMap;
    update(&mut a, Msg::Tick(std::time::Duration::ZERO));
    update(&mut a, Msg::Tick(std::time::Duration::ZERO));
    let svg = a.view_svg().unwrap();
    assert!(svg.contains("fig4d*: "), "named as edited");
    assert!(svg.contains("(edited: arm.l2 = 0.7 m)"), "its edit listed");
    // as it is, the preset keeps its name
    let plain = App::with_preset("fig4d").unwrap();
    assert_eq!(plain.default_path(PromptKind::Export), "fig4d.csv");
    let svg = plain.view_svg().unwrap();
    assert!(svg.contains("Fig. 4d (fig4d): Paper case") && !svg.contains("edited"));
}

#[test]
fn set_at_start_is_an_edit_of_the_preset() {
    let base = crate::presets::load_embedded("quintic-profile").unwrap();
    let mut p = base.clone();
    p.set_text("flex.hub", "root").unwrap();
    let case = crate::presets::Case {
        base,
        checked: p.check().unwrap(),
        origin: Origin::Embedded("quintic-profile".into()),
    };
    let mut a = App::from_case(case);
    assert!(a.modified(), "shown with *");
    assert_eq!(a.edited_label(), "quintic-profile*");
    let saved = a.to_save(&a.ui.cwd.join("x.toml")).unwrap();
    assert!(saved.name.ends_with(", edited"), "{}", saved.name);
    assert!(
        saved.description.contains("flex.hub = root"),
        "{}",
        saved.description
    );
    update(&mut a, Msg::Reset);
    assert!(!a.modified(), "r returns to the preset as loaded");
    assert_eq!(a.doc.params.flex.hub, crate::params::HubModel::Chord);
}

#[test]
fn kept_edits_come_back_on_top_of_their_preset() {
    let dir = scratch("kept");
    let state = dir.join("state");
    // a preset file of the user's, edited, then interrupted
    let file = dir.join("fig4a-edited.toml");
    let mut own = crate::presets::load_embedded("fig4a").unwrap();
    own.name = "Mine".into();
    std::fs::write(&file, own.to_toml_string()).unwrap();
    let mut a = App::new(own.check().unwrap(), Origin::File(file.clone()));
    a.modify_params(|p| p.surface.alpha_deg = 101.0).unwrap();
    let kept = recovery::save(&state, &a.doc.params, &a.doc.origin).unwrap();
    let name = kept.file_name().unwrap().to_string_lossy().into_owned();
    assert!(name.starts_with("recovered-fig4a-edited-2"), "{name}");
    // the next start offers them, saying how many wait
    let mut b = App::with_preset("fig3a").unwrap();
    b.ui.cwd = dir.clone();
    b.offer_kept_edits(&state);
    let said = format!("{:?}", b.ui.notice);
    assert!(
        said.contains("unsaved edits of fig4a-edited.toml"),
        "{said}"
    );
    assert!(said.contains("R loads them"), "{said}");
    crate::tui::dispatch(&mut b, Msg::LoadRecovered);
    assert_eq!(
        b.doc.origin,
        Origin::File(file.clone()),
        "the original file"
    );
    assert_eq!(b.edited_label(), "fig4a-edited.toml*");
    assert_eq!(
        b.doc.params.name, "Mine",
        "its name, not the recovery file's"
    );
    assert_eq!(b.doc.params.surface.alpha_deg, 101.0);
    assert_eq!(b.default_path(PromptKind::Save), file.display().to_string());
    assert!(recovery::latest(&state).is_none(), "offered once");
    // interrupted again: named after the original, one kept
    let again = recovery::save(&state, &b.doc.params, &b.doc.origin).unwrap();
    let name = again.file_name().unwrap().to_string_lossy().into_owned();
    assert!(name.starts_with("recovered-fig4a-edited-2"), "{name}");
    assert_eq!(std::fs::read_dir(&state).unwrap().count(), 1);
    // r goes back to the file as it reads
    update(&mut b, Msg::Reset);
    assert!(!b.modified());
    assert_eq!(b.doc.params.surface.alpha_deg, 90.0);
    // u goes back to what was loaded before
    update(&mut b, Msg::Undo);
    update(&mut b, Msg::Undo);
    assert_eq!(b.preset_label(), "fig3a");
    // an embedded preset's kept edits too
    let mut c = App::with_preset("fig4d").unwrap();
    c.offer_kept_edits(&state);
    crate::tui::dispatch(&mut c, Msg::LoadRecovered);
    assert_eq!(c.doc.origin, Origin::File(file));
    // two presets' edits waiting: the message says so
    recovery::save(&state, &c.doc.params, &Origin::Embedded("fig3b".into())).unwrap();
    recovery::save(&state, &c.doc.params, &Origin::Embedded("fig5a".into())).unwrap();
    let mut d = App::with_preset("fig4d").unwrap();
    d.offer_kept_edits(&state);
    let said = format!("{:?}", d.ui.notice);
    assert!(said.contains("(the newest of 2 kept in "), "{said}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_shipped_preset_is_never_proposed_and_any_other_file_is_asked_for() {
    let shipped = Path::new(env!("CARGO_MANIFEST_DIR")).join("presets/fig4d.toml");
    let p = crate::presets::load_file(&shipped).unwrap();
    let mut a = App::new(p.check().unwrap(), Origin::File(shipped.clone()));
    assert_eq!(a.shipped().as_deref(), Some("fig4d"));
    a.modify_params(|p| p.surface.alpha_deg = 100.0).unwrap();
    assert_eq!(a.default_path(PromptKind::Save), "fig4d-edited.toml");
    assert_eq!(a.default_path(PromptKind::Export), "fig4d-edited.csv");
    // a file of the user's: proposed, and asked for by name
    let dir = scratch("ask");
    let mine = dir.join("mine.toml");
    std::fs::write(&mine, p.to_toml_string()).unwrap();
    let mut b = App::new(p.check().unwrap(), Origin::File(mine.clone()));
    assert_eq!(b.shipped(), None);
    b.modify_params(|p| p.surface.alpha_deg = 100.0).unwrap();
    crate::tui::dispatch(&mut b, Msg::Save);
    assert_eq!(prompt_text(&b), mine.display().to_string());
    crate::tui::dispatch(&mut b, Msg::Enter);
    assert_eq!(
        b.ui.mode,
        Mode::Confirm(Confirm::Overwrite {
            kind: PromptKind::Save,
            path: mine.clone()
        })
    );
    let read = crate::presets::load_file(&mine).unwrap();
    assert_eq!(
        read.surface.alpha_deg, 120.0,
        "not written before the answer"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_kept_edits_file_loaded_as_it_is_proposes_nothing_in_the_state_directory() {
    let p = crate::presets::load_embedded("fig4a").unwrap();
    let kept = PathBuf::from("/state/flexarm/recovered-fig4a-20261225-0130.toml");
    let mut a = App::new(p.check().unwrap(), Origin::File(kept));
    a.modify_params(|p| p.surface.alpha_deg = 100.0).unwrap();
    assert_eq!(
        a.default_path(PromptKind::Save),
        "fig4a-20261225-0130-edited.toml"
    );
    assert_eq!(
        a.default_path(PromptKind::Export),
        "fig4a-20261225-0130-edited.csv"
    );
}

#[test]
fn prompts_expand_the_home_directory_and_add_the_extension() {
    let mut a = App::with_preset("fig4d").unwrap();
    a.ui.cwd = PathBuf::from("/somewhere");
    if let Some(home) = std::env::var_os("HOME").filter(|h| !h.is_empty()) {
        assert_eq!(
            a.prompt_path(PromptKind::Export, "~/x.csv").unwrap(),
            PathBuf::from(home).join("x.csv")
        );
    }
    for (kind, file) in [
        (PromptKind::Export, "out.csv"),
        (PromptKind::Figure, "out.svg"),
        (PromptKind::Save, "out.toml"),
    ] {
        assert_eq!(
            a.prompt_path(kind, "out").unwrap(),
            PathBuf::from("/somewhere").join(file)
        );
    }
    // a name with its own extension keeps it
    assert_eq!(
        a.prompt_path(PromptKind::Export, "run.txt").unwrap(),
        PathBuf::from("/somewhere/run.txt")
    );
    assert!(a.prompt_path(PromptKind::Save, "a.json").is_err());
    assert!(a.prompt_path(PromptKind::Save, "  ").is_err());
}

#[test]
fn x_in_edited_vs_loaded_with_nothing_edited_refuses_at_once() {
    let mut a = App::with_preset("fig4d").unwrap();
    a.ui.view = View::Loaded;
    update(&mut a, Msg::Figure);
    assert_eq!(a.ui.mode, Mode::Normal, "no prompt");
    assert!(
        matches!(&a.ui.notice, Some(super::super::Notice::Error(e)) if e.contains("nothing is edited")),
        "{:?}",
        a.ui.notice
    );
}

#[test]
fn the_prompt_names_the_directory_relative_paths_are_taken_from() {
    let mut a = App::with_preset("fig4d").unwrap();
    a.ui.cwd = PathBuf::from("/srv/runs");
    update(&mut a, Msg::Resize(120, 40));
    update(&mut a, Msg::Export);
    let area = ratatui::layout::Rect::new(0, 0, 120, 40);
    let mut buf = ratatui::buffer::Buffer::empty(area);
    ratatui::widgets::Widget::render(&a, area, &mut buf);
    let text: String = buf.content().iter().map(|c| c.symbol()).collect();
    assert!(text.contains("/srv/runs"), "the directory is named");
}
