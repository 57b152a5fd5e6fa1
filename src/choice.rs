//! The closed sets of named values: methods, modes, observers, formats and
//! the rest. Each value has one spelling, used on the command line, in the
//! playground's query, in the JSON and in the emitted comments.
//!
//! Each set is declared once, through [`choice!`]: the variant list with each
//! variant's name gives the enum, [`Choice`], [`FromStr`](std::str::FromStr)
//! and serde, so the spellings cannot drift apart.

use thiserror::Error;

/// A value of a closed set with a stable name.
///
/// ```
/// use specgen::{Choice, Mode};
///
/// assert_eq!(Mode::Gaussian.name(), "gaussian");
/// assert_eq!(Mode::from_name("linear"), Some(Mode::Linear));
/// assert_eq!("linear".parse::<Mode>(), Ok(Mode::Linear));
/// assert!(Mode::ALL.iter().all(|&m| Mode::from_name(m.name()) == Some(m)));
/// ```
pub trait Choice: Copy + Eq + 'static {
    /// Every value, in the order `--help` lists them.
    const ALL: &'static [Self];

    /// The name used on the command line and in JSON.
    fn name(self) -> &'static str;

    /// The value spelt `name` exactly as [`Choice::name`] writes it.
    fn from_name(name: &str) -> Option<Self> {
        Self::ALL.iter().copied().find(|v| v.name() == name)
    }
}

/// A name that is not one of a closed set's, from `str::parse` or serde.
///
/// ```
/// use specgen::Mode;
///
/// let e = "cubic".parse::<Mode>().unwrap_err();
/// assert_eq!(e.to_string(), "unknown Mode 'cubic' (allowed: fraunhofer, gaussian, linear)");
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("unknown {set} '{given}' (allowed: {})", allowed.join(", "))]
pub struct UnknownName {
    /// The set's type name, e.g. `Mode`.
    pub set: &'static str,
    /// The name given.
    pub given: String,
    /// The set's names, in [`Choice::ALL`] order.
    pub allowed: &'static [&'static str],
}

/// Declares a closed set: the enum, [`Choice`] (`ALL` in the order written,
/// `name`), `FromStr` (erring with [`UnknownName`]) and serde `Serialize` /
/// `Deserialize` as that same name. Each variant is written `Variant = "name"`;
/// attributes (docs, `#[default]`) go before it, the enum's derives before
/// `enum` (without `Serialize`, which the macro writes).
macro_rules! choice {
    (
        $(#[$meta:meta])*
        $vis:vis enum $set:ident {
            $(
                $(#[$variant_meta:meta])*
                $variant:ident = $name:literal
            ),+ $(,)?
        }
    ) => {
        $(#[$meta])*
        $vis enum $set {
            $(
                $(#[$variant_meta])*
                $variant,
            )+
        }

        impl $crate::Choice for $set {
            const ALL: &'static [$set] = &[$($set::$variant),+];

            fn name(self) -> &'static str {
                match self {
                    $($set::$variant => $name,)+
                }
            }
        }

        impl ::std::str::FromStr for $set {
            type Err = $crate::UnknownName;

            fn from_str(s: &str) -> Result<Self, Self::Err> {
                <$set as $crate::Choice>::from_name(s).ok_or_else(|| $crate::UnknownName {
                    set: stringify!($set),
                    given: s.to_string(),
                    allowed: &[$($name),+],
                })
            }
        }

        impl ::serde::Serialize for $set {
            fn serialize<S: ::serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
                serializer.serialize_str($crate::Choice::name(*self))
            }
        }

        impl<'de> ::serde::Deserialize<'de> for $set {
            fn deserialize<D: ::serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
                let name = <::std::borrow::Cow<'de, str> as ::serde::Deserialize>::deserialize(deserializer)?;
                name.parse().map_err(::serde::de::Error::custom)
            }
        }
    };
}

pub(crate) use choice;

/// Checks that a set's `name`, `FromStr`, serde and [`UnknownName`] agree on
/// every value of [`Choice::ALL`].
#[cfg(test)]
pub(crate) fn assert_names_agree<T>()
where
    T: Choice
        + std::fmt::Debug
        + std::str::FromStr<Err = UnknownName>
        + serde::Serialize
        + serde::de::DeserializeOwned,
{
    let names: Vec<&str> = T::ALL.iter().map(|v| v.name()).collect();
    let mut unique = names.clone();
    unique.sort_unstable();
    unique.dedup();
    assert_eq!(unique.len(), names.len(), "a name is used twice: {names:?}");
    for &value in T::ALL {
        let name = value.name();
        assert_eq!(name.parse::<T>(), Ok(value), "{name}");
        assert_eq!(T::from_name(name), Some(value), "{name}");
        let json = serde_json::to_string(&value).unwrap();
        assert_eq!(json, format!("\"{name}\""), "{value:?}");
        assert_eq!(serde_json::from_str::<T>(&json).unwrap(), value, "{json}");
    }
    let wrong = "no such name";
    let error = wrong.parse::<T>().unwrap_err();
    assert_eq!(error.given, wrong);
    assert_eq!(error.allowed, names.as_slice());
    assert!(error.to_string().contains(&names.join(", ")), "{error}");
    let refused = serde_json::from_str::<T>("\"no such name\"").unwrap_err();
    assert!(
        refused.to_string().contains(&error.to_string()),
        "{refused}"
    );
}

#[cfg(test)]
mod tests {
    use super::assert_names_agree;

    // Every closed set, one line each: a set declared with `choice!` and not
    // listed here is not checked.
    #[test]
    fn every_set_spells_each_value_one_way() {
        assert_names_agree::<crate::Basis>();
        assert_names_agree::<crate::Cmf>();
        assert_names_agree::<crate::DispersionModel>();
        assert_names_agree::<crate::MethodKind>();
        assert_names_agree::<crate::Mode>();
        assert_names_agree::<crate::ReferenceLine>();
        assert_names_agree::<crate::emit::Format>();
        assert_names_agree::<crate::emit::buffer::Layout>();
        assert_names_agree::<crate::interleave::Pattern>();
        assert_names_agree::<crate::methods::spectral::scheme::Correction>();
    }

    #[cfg(feature = "cli")]
    #[test]
    fn every_cli_set_spells_each_value_one_way() {
        assert_names_agree::<crate::cli::ReportFormat>();
    }

    #[cfg(feature = "judge")]
    #[test]
    fn every_judge_set_spells_each_value_one_way() {
        assert_names_agree::<crate::judge::compare::Encoding>();
        assert_names_agree::<crate::judge::preview::SceneKind>();
        assert_names_agree::<crate::judge::SceneSet>();
        assert_names_agree::<crate::judge::Rectify>();
    }
}
