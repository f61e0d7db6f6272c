//! Finding a field by its key, with a suggestion for a key that no field has.

use super::{Field, ParamError, FIELDS, SECTIONS};

/// The field with this dotted key.
pub fn field(key: &str) -> Option<&'static Field> {
    FIELDS.iter().find(|f| f.key == key)
}

/// The field with this key, or an `UnknownKey` error suggesting the closest one.
pub fn lookup(key: &str) -> Result<&'static Field, ParamError> {
    field(key).ok_or_else(|| ParamError::UnknownKey {
        key: key.to_string(),
        hint: suggestion(key),
    })
}

/// ", did you mean `…`?" naming the key or table closest to `key`, or
/// empty when none is close.
pub(super) fn suggestion(key: &str) -> String {
    let candidates = FIELDS
        .iter()
        .map(|f| f.key)
        .chain(SECTIONS.iter().copied().filter(|s| !s.is_empty()));
    match closest(key, candidates, 3) {
        Some(k) => format!(", did you mean `{k}`?"),
        None => String::new(),
    }
}

/// The candidate a mistyped `word` most likely meant, if one is close: one
/// that `word` begins or ends (after a `.`) when it has three characters or
/// more (`surface.alpha`, `alpha_deg`, `key` for `keys`), else the nearest
/// within `max` edits, letters compared without case (`Fig4d` for `fig4d`)
/// and two neighbours swapped counting as one edit (`rnu` for `run`). The
/// one helper for suggestions: keys and tables, commands, preset names.
pub fn closest<'a>(
    word: &str,
    candidates: impl IntoIterator<Item = &'a str>,
    max: usize,
) -> Option<&'a str> {
    // no candidate is longer than this: do not search for one like a
    // megabyte of text
    if word.len() > 64 {
        return None;
    }
    let candidates: Vec<&str> = candidates.into_iter().collect();
    let lower = word.to_lowercase();
    let extends = candidates
        .iter()
        .copied()
        .filter(|_| word.len() >= 3)
        .find(|k| {
            let k = k.to_lowercase();
            k.starts_with(&lower) || k.ends_with(&format!(".{lower}"))
        });
    extends.or_else(|| {
        candidates
            .iter()
            .map(|k| (edit_distance(&lower, &k.to_lowercase()), *k))
            .filter(|(d, _)| *d <= max)
            .min_by_key(|(d, _)| *d)
            .map(|(_, k)| k)
    })
}

/// The edits (insert, delete, replace one character, or swap two
/// neighbours) that turn `a` into `b`.
fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    // rows i - 2, i - 1 and i of the table
    let mut before: Vec<usize> = vec![0; b.len() + 1];
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.iter().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
            if i > 0 && j > 0 && *ca == b[j - 1] && a[i - 1] == *cb {
                cur[j + 1] = cur[j + 1].min(before[j - 1] + 1);
            }
        }
        before = std::mem::replace(&mut prev, cur);
    }
    prev[b.len()]
}

#[cfg(test)]
mod tests {
    use super::closest;

    #[test]
    fn near_misses_are_found_and_far_ones_not() {
        let commands = ["run", "keys", "presets", "plot", "simulate"];
        assert_eq!(closest("rnu", commands, 1), Some("run"));
        assert_eq!(closest("key", commands, 1), Some("keys"));
        assert_eq!(closest("preset", commands, 1), Some("presets"));
        assert_eq!(closest("Fig4d", ["fig4c", "fig4d"], 1), Some("fig4d"));
        assert_eq!(closest("abc", commands, 1), None);
        assert_eq!(
            closest("surface.alpha", ["surface.alpha_deg"], 3),
            Some("surface.alpha_deg")
        );
    }
}
