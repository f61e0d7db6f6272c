//! The crate's floors (issue 17 item 6), checked on the source text: each
//! top module of `src/` may name only the top modules its floor allows.
//!
//! The floors, lowest first (a floor uses only floors below it; `presets`,
//! next to `params`, holds data both the analysis and the workbench need):
//!
//! 0. `format` (the number formatters), `atomic` (the atomic file writer):
//!    nothing of the crate;
//! 1. `params`; `presets` (the embedded cases, the paper's grid; it writes its
//!    recovery file through `atomic`);
//! 2. `engine`;
//! 3. the analysis: `sweep`, `simulate`, `study`;
//! 4. the outputs: `export` (CSV), `figure` (SVG), `report` (text, JSON,
//!    Markdown; `report::study` draws the study's figures and `figure` writes
//!    the validity line of `report`: the one floor's parts use each other);
//! 5. `tui`; 6. `cli` (and `main.rs`, through `flexarm::`).
//!
//! What is read: every `.rs` file under `src/<module>/` and `src/<module>.rs`,
//! with line comments (`//`, `///`, `//!`) removed and the file cut at its
//! first `#[cfg(test)]` (unit tests may load a preset to build a case). What
//! counts as naming a module: every `crate::NAME` path (`use crate::x::…`,
//! `use crate::x;`, inline `crate::x::f(…)`, `$crate::x` in a macro), and
//! every first segment of an item of a `use crate::{a, b::c, …}` group.
//! `super::` and `self::` paths stay within their module and are not read.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// The top modules each module may name, besides itself.
const ALLOWED: &[(&str, &[&str])] = &[
    ("format", &[]),
    ("atomic", &[]),
    ("params", &["format"]),
    ("presets", &["params", "format", "atomic"]),
    ("engine", &["params", "format"]),
    ("sweep", &["engine", "params", "format"]),
    ("simulate", &["engine", "params", "format"]),
    (
        "study",
        &["sweep", "simulate", "engine", "presets", "params", "format"],
    ),
    (
        "export",
        &[
            "study", "sweep", "simulate", "engine", "presets", "params", "format", "atomic",
        ],
    ),
    (
        "figure",
        &[
            "report", "study", "sweep", "simulate", "engine", "presets", "params", "format",
        ],
    ),
    (
        "report",
        &[
            "figure", "study", "sweep", "simulate", "engine", "presets", "params", "format",
        ],
    ),
    (
        "tui",
        &[
            "export", "figure", "report", "study", "sweep", "simulate", "engine", "presets",
            "params", "format", "atomic",
        ],
    ),
    (
        "cli",
        &[
            "tui", "export", "figure", "report", "study", "sweep", "simulate", "engine", "presets",
            "params", "format", "atomic",
        ],
    ),
];

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

/// The files of top module `m`: `src/m.rs` and everything under `src/m/`.
fn files_of(m: &str) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let file = src().join(format!("{m}.rs"));
    if file.is_file() {
        out.push(file);
    }
    let mut dirs = vec![src().join(m)];
    while let Some(d) = dirs.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries {
            let p = e.expect("dir entry").path();
            if p.is_dir() {
                dirs.push(p);
            } else if p.extension().is_some_and(|x| x == "rs")
                && !p.to_string_lossy().ends_with("_tests.rs")
            {
                // a `*_tests.rs` file is a `#[cfg(test)]` module as a whole
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// The code of a file as read: line comments removed, cut at `#[cfg(test)]`.
fn code(text: &str) -> String {
    let text = text.split("#[cfg(test)]").next().unwrap_or("");
    text.lines()
        .map(|l| l.find("//").map_or(l, |i| &l[..i]))
        .collect::<Vec<_>>()
        .join("\n")
}

fn ident_at(s: &str) -> &str {
    let end = s
        .find(|c: char| !(c.is_alphanumeric() || c == '_'))
        .unwrap_or(s.len());
    &s[..end]
}

/// The top modules `code` names through `crate::` paths.
fn named(code: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for (i, _) in code.match_indices("crate::") {
        // `crate` as a whole word (also `$crate`), not e.g. `my_crate::`
        let before = code[..i].chars().next_back();
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
            continue;
        }
        let rest = &code[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            // the first segment of every item at depth 1 of the group
            let mut depth = 1;
            let mut item_start = true;
            for (k, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' => {
                        depth -= 1;
                        if depth == 0 {
                            break;
                        }
                    }
                    ',' if depth == 1 => item_start = true,
                    c if c.is_whitespace() => {}
                    _ if item_start && depth == 1 => {
                        item_start = false;
                        let name = ident_at(&group[k..]);
                        if !name.is_empty() && name != "self" {
                            out.insert(name.to_string());
                        }
                    }
                    _ => {}
                }
            }
        } else {
            let name = ident_at(rest);
            if !name.is_empty() {
                out.insert(name.to_string());
            }
        }
    }
    out
}

#[test]
fn the_reader_finds_every_form_of_a_crate_path() {
    let sample = "use crate::engine::{self, Solution};\n\
                  use crate::{format::sig3, presets::{self, Entry}, tui};\n\
                  let x = crate::report::caution(p); // crate::cli in a comment\n\
                  impl $crate::params::Words for X {}\n\
                  use my_crate::study;\n\
                  #[cfg(test)]\nuse crate::export;";
    let got = named(&code(sample));
    let want: BTreeSet<String> = ["engine", "format", "presets", "tui", "report", "params"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(got, want);
}

#[test]
fn every_top_module_of_src_has_a_floor() {
    let mut tops = BTreeSet::new();
    for e in std::fs::read_dir(src()).expect("src") {
        let p = e.expect("entry").path();
        let name = p.file_stem().expect("name").to_string_lossy().to_string();
        if name != "lib" && name != "main" {
            tops.insert(name);
        }
    }
    let listed: BTreeSet<String> = ALLOWED.iter().map(|(m, _)| m.to_string()).collect();
    assert_eq!(tops, listed, "src/'s top modules and the floors' table");
}

/// Known crossings, each (file under src/, module it names): left for their
/// own change, listed so that no other one comes in and so that this list is
/// emptied when one is gone. None today.
const KNOWN: &[(&str, &str)] = &[];

#[test]
fn each_module_names_only_the_floors_below_it() {
    let mut known_seen = Vec::new();
    let mut wrong = Vec::new();
    for (m, allowed) in ALLOWED {
        let files = files_of(m);
        assert!(!files.is_empty(), "no files for {m}");
        for f in files {
            let text = std::fs::read_to_string(&f).expect("read");
            for n in named(&code(&text)) {
                let rel = f.strip_prefix(src()).unwrap_or(&f).display().to_string();
                if KNOWN.contains(&(rel.as_str(), n.as_str())) {
                    known_seen.push((rel.clone(), n.clone()));
                } else if n != *m && !allowed.contains(&n.as_str()) {
                    wrong.push(format!("{rel} names crate::{n}"));
                }
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "imports against the floors:\n{}",
        wrong.join("\n")
    );
    assert_eq!(
        known_seen.len(),
        KNOWN.len(),
        "a known crossing is gone: {known_seen:?}"
    );
}

#[test]
fn the_analysis_names_no_output_and_params_no_engine() {
    // the review's findings, stated on their own
    for m in ["engine", "params", "sweep", "simulate", "study", "presets"] {
        for f in files_of(m) {
            let names = named(&code(&std::fs::read_to_string(&f).expect("read")));
            for out in ["figure", "report", "export", "tui", "cli"] {
                assert!(!names.contains(out), "{} names crate::{out}", f.display());
            }
            let rel = f.strip_prefix(src()).unwrap_or(&f).display().to_string();
            if m == "params" && !KNOWN.contains(&(rel.as_str(), "engine")) {
                assert!(!names.contains("engine"), "{rel} names crate::engine");
            }
        }
    }
}
