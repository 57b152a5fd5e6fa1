//! The closed sets of named values: methods, modes, observers, formats and
//! the rest. Each value has one spelling, used on the command line, in the
//! playground's query, in the JSON and in the emitted comments.

/// A value of a closed set with a stable name.
///
/// ```
/// use specgen::{Choice, Mode};
///
/// assert_eq!(Mode::Gaussian.name(), "gaussian");
/// assert_eq!(Mode::from_name("linear"), Some(Mode::Linear));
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
