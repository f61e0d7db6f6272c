//! Every equation number the source cites exists in docs/model.md.
//!
//! A citation is a label `(N.M)` — `N` a section number or one capital letter
//! (an appendix-like part such as `(C.1)`), `M` a number, an optional
//! lower-case suffix (`(13.5z)`) — written in a comment (`//`, `///`, `//!`,
//! `/* */`) or a string literal of a file under `src/`. Labels in code proper
//! are numbers (`max(0.0)`), not citations, and are skipped.
//!
//! A label is defined in docs/model.md when it is an equation's number: the
//! first thing on a line of an indented code block (four spaces or more, how
//! the document sets its equations, e.g. `    (7.11) inside a run: ...`), or
//! anywhere in a heading. A label that only appears in prose ("as (8.2)
//! gives") or further along an equation line (`Mcc = (13.4)`) is a reference,
//! not a definition.

use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};

/// The label starting at byte `i` of `s`, if one does: `(` then digits or one
/// capital, `.`, digits, an optional lower-case letter, `)`.
fn label_at(s: &str, i: usize) -> Option<&str> {
    let b = s.as_bytes();
    if b.get(i) != Some(&b'(') {
        return None;
    }
    let mut j = i + 1;
    if b.get(j).is_some_and(u8::is_ascii_uppercase) {
        j += 1;
    } else {
        let start = j;
        while b.get(j).is_some_and(u8::is_ascii_digit) {
            j += 1;
        }
        if j == start {
            return None;
        }
    }
    if b.get(j) != Some(&b'.') {
        return None;
    }
    j += 1;
    let start = j;
    while b.get(j).is_some_and(u8::is_ascii_digit) {
        j += 1;
    }
    if j == start {
        return None;
    }
    if b.get(j).is_some_and(u8::is_ascii_lowercase) {
        j += 1;
    }
    (b.get(j) == Some(&b')')).then(|| &s[i..=j])
}

fn labels(s: &str) -> Vec<&str> {
    (0..s.len()).filter_map(|i| label_at(s, i)).collect()
}

/// The labels of a Rust file that sit in comments or string literals, with
/// their line numbers. A small lexer: line and block comments, strings (with
/// escapes; raw strings are read as plain ones), char literals told apart
/// from lifetimes.
fn cited(text: &str) -> Vec<(usize, String)> {
    #[derive(PartialEq)]
    enum State {
        Code,
        LineComment,
        BlockComment,
        Str,
    }
    let b = text.as_bytes();
    let mut state = State::Code;
    let mut line = 1;
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        match state {
            State::Code => {
                if b[i..].starts_with(b"//") {
                    state = State::LineComment;
                    i += 2;
                    continue;
                }
                if b[i..].starts_with(b"/*") {
                    state = State::BlockComment;
                    i += 2;
                    continue;
                }
                if c == b'"' {
                    state = State::Str;
                } else if c == b'\'' {
                    // 'x' or '\x': skip the char literal; otherwise a lifetime
                    if b.get(i + 1) == Some(&b'\\') {
                        while i + 1 < b.len() && b[i + 1] != b'\'' {
                            i += 1;
                        }
                        i += 1;
                    } else if b.get(i + 2) == Some(&b'\'') {
                        i += 2;
                    }
                }
            }
            State::LineComment => {
                if c == b'\n' {
                    state = State::Code;
                }
            }
            State::BlockComment => {
                if b[i..].starts_with(b"*/") {
                    state = State::Code;
                    i += 2;
                    continue;
                }
            }
            State::Str => {
                if c == b'\\' {
                    if b.get(i + 1) == Some(&b'\n') {
                        line += 1;
                    }
                    i += 2;
                    continue;
                }
                if c == b'"' {
                    state = State::Code;
                }
            }
        }
        if state != State::Code {
            if let Some(l) = label_at(text, i) {
                out.push((line, l.to_string()));
            }
        }
        if c == b'\n' {
            line += 1;
        }
        i += 1;
    }
    out
}

/// The labels docs/model.md defines (see the module comment).
fn defined(doc: &str) -> BTreeSet<String> {
    let mut set = BTreeSet::new();
    for l in doc.lines() {
        if l.starts_with('#') {
            set.extend(labels(l).into_iter().map(str::to_string));
            continue;
        }
        let body = l.trim_start();
        if l.len() - body.len() >= 4 {
            if let Some(label) = label_at(body, 0) {
                set.insert(label.to_string());
            }
        }
    }
    set
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("directory entry").path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn every_cited_equation_is_numbered_in_the_model() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let doc = fs::read_to_string(root.join("docs/model.md")).expect("docs/model.md");
    let known = defined(&doc);
    let mut files = Vec::new();
    rust_files(&root.join("src"), &mut files);
    let mut missing = Vec::new();
    let mut count = 0;
    for f in &files {
        let text = fs::read_to_string(f).expect("source file");
        for (line, label) in cited(&text) {
            count += 1;
            if !known.contains(&label) {
                let rel = f.strip_prefix(root).unwrap_or(f);
                missing.push(format!("{}:{line}: {label}", rel.display()));
            }
        }
    }
    assert!(
        count > 50,
        "only {count} citations found: the scan is broken"
    );
    assert!(
        missing.is_empty(),
        "{} citation(s) not numbered in docs/model.md:\n{}",
        missing.len(),
        missing.join("\n")
    );
}

#[test]
fn the_scan_reads_comments_and_strings_only() {
    let src = "let a = x.max(0.0); // (7.2) and (13.5z)\n\
               /// see (C.1)\n\
               let s = \"by (14.2)\"; let c = '\"'; let d = f(1.0);\n\
               /* (8.1) */ fn g<'a>(x: &'a str) {}\n";
    let got: Vec<_> = cited(src).into_iter().collect();
    let want: Vec<(usize, String)> = [
        (1, "(7.2)"),
        (1, "(13.5z)"),
        (2, "(C.1)"),
        (3, "(14.2)"),
        (4, "(8.1)"),
    ]
    .into_iter()
    .map(|(l, s)| (l, s.to_string()))
    .collect();
    assert_eq!(got, want);
    let doc = "## 5. Contact (5.0)\n    (5.1)  d_h = ...\n    M = (5.9)\nsee (5.7)\n  (5.8) list\n";
    let d = defined(doc);
    assert_eq!(
        d.into_iter().collect::<Vec<_>>(),
        vec!["(5.0)".to_string(), "(5.1)".to_string()]
    );
}
