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
    // no key is longer than this: do not search for one like a megabyte of text
    if key.len() > 64 {
        return String::new();
    }
    let candidates = || {
        FIELDS
            .iter()
            .map(|f| f.key)
            .chain(SECTIONS.iter().copied().filter(|s| !s.is_empty()))
    };
    // a key the user wrote short (`surface.alpha`, `alpha_deg`) first
    let extends = candidates()
        .filter(|_| key.len() >= 3)
        .find(|k| k.starts_with(key) || k.ends_with(&format!(".{key}")));
    let best = extends.map(|k| (0, k)).or_else(|| {
        candidates()
            .map(|k| (edit_distance(key, k), k))
            .min_by_key(|(d, _)| *d)
    });
    match best {
        Some((d, k)) if d <= 3 => {
            format!(", did you mean `{k}`?")
        }
        _ => String::new(),
    }
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != *cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}
