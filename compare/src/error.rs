//! The kit's error type: what a misconfigured comparison reports instead of
//! panicking.

/// What can go wrong setting up or running a comparison (a disagreement of
/// the two sides is not an error: it is in the [`crate::Report`]).
#[derive(Clone, Debug, thiserror::Error, PartialEq)]
pub enum Error {
    /// A range was given for a name the space does not hold.
    #[error("no input named `{0}` (the names are: {1})")]
    UnknownName(String, String),
    /// A name of the space was given no range.
    #[error("no range given for input `{0}`")]
    MissingRange(String),
    /// A range is empty, reversed or not finite.
    #[error("range for `{name}` is [{lo}, {hi}]: it must be finite with lo ≤ hi")]
    BadRange {
        /// The input's name.
        name: String,
        /// Lower bound given.
        lo: f64,
        /// Upper bound given.
        hi: f64,
    },
    /// A name appears twice in a space or a channel list.
    #[error("name `{0}` appears twice")]
    DuplicateName(String),
    /// One side returned a number of outputs other than the channels named.
    #[error("{side} returned {got} outputs, the comparison names {want} channels")]
    OutputCount {
        /// "generated" or "hand-written".
        side: &'static str,
        /// Outputs returned.
        got: usize,
        /// Channels named.
        want: usize,
    },
    /// A manifest could not be read or parsed.
    #[error("manifest {path}: {message}")]
    Manifest {
        /// Where it was read from (or `<text>`).
        path: String,
        /// What went wrong.
        message: String,
    },
    /// A manifest has no group of that name.
    #[error("manifest of `{model}` has no group `{group}` (it has: {groups})")]
    UnknownGroup {
        /// The manifest's model.
        model: String,
        /// The group asked for.
        group: String,
        /// The groups it has.
        groups: String,
    },
    /// A comparison was asked to draw no samples.
    #[error("a comparison needs at least one sample")]
    NoSamples,
}
