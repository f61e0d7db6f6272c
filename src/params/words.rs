//! The words an enum's values are written as (in TOML, on the command line,
//! in the workbench's choice fields), declared once with the enum by
//! [`words!`](crate::params::words): the word of a value, the value of a word
//! and the list of choices all come from that one declaration.

/// An enum whose values are written as words. Implemented by the
/// `words!` macro, never by hand, so that every value has exactly one word.
pub trait Words: Copy + PartialEq + Sized + 'static {
    /// Every value with its word, in the order the choices are offered.
    const ALL: &'static [(Self, &'static str)];
    /// The words alone, in the same order (what a choice field offers).
    const WORDS: &'static [&'static str];

    /// The word of this value.
    fn word(self) -> &'static str;

    /// The value whose word is exactly `word`, if any.
    fn from_word(word: &str) -> Option<Self> {
        Self::ALL.iter().find(|(_, w)| *w == word).map(|(v, _)| *v)
    }
}

/// Declare an enum and the word of each value together:
///
/// ```text
/// words! {
///     /// How the deflection is expanded.
///     pub enum Method {
///         /// The paper's method.
///         Shifting = "shifting",
///         /// An independent check.
///         AssumedModes = "assumed-modes",
///     }
/// }
/// ```
///
/// The enum derives `Debug, Clone, Copy, PartialEq, Eq` and implements
/// [`Words`].
macro_rules! words {
    (
        $(#[$meta:meta])*
        $vis:vis enum $name:ident {
            $( $(#[$vmeta:meta])* $variant:ident = $word:literal ),+ $(,)?
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        $vis enum $name {
            $( $(#[$vmeta])* $variant ),+
        }

        impl $crate::params::Words for $name {
            const ALL: &'static [(Self, &'static str)] = &[$( ($name::$variant, $word) ),+];
            const WORDS: &'static [&'static str] = &[$( $word ),+];

            fn word(self) -> &'static str {
                match self {
                    $( $name::$variant => $word ),+
                }
            }
        }
    };
}
pub(crate) use words;

#[cfg(test)]
mod tests {
    use crate::params::{GapKind, HubModel, Initial, Inverse, Method, Profile, Words};

    fn round_trips<T: Words + std::fmt::Debug>() {
        assert_eq!(T::ALL.len(), T::WORDS.len());
        for (v, w) in T::ALL {
            assert_eq!(v.word(), *w);
            assert_eq!(T::from_word(w), Some(*v));
        }
        assert_eq!(T::from_word("no such word"), None);
    }

    #[test]
    fn every_word_reads_back_as_its_value() {
        round_trips::<Profile>();
        round_trips::<GapKind>();
        round_trips::<Method>();
        round_trips::<Initial>();
        round_trips::<HubModel>();
        round_trips::<Inverse>();
        assert_eq!(Method::WORDS, ["shifting", "assumed-modes"]);
    }
}
