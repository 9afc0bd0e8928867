//! Diagnostics of declaration files: every independent error of one run,
//! each with its message (the same text the macro gives) and its location
//! (byte range, 1-based line and column), rendered like rustc's with
//! `codespan-reporting` — `path:line:col`, the offending line, the span
//! underlined.

use codespan_reporting::diagnostic::{Diagnostic as Report, Label};
use codespan_reporting::files::SimpleFile;
use codespan_reporting::term::{self, termcolor::NoColor, Chars, Config};
use std::fmt;
use std::ops::Range;

/// Where a diagnostic points in its file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Location {
    /// Byte range of the offending tokens.
    pub range: Range<usize>,
    /// 1-based line of the range's start.
    pub line: usize,
    /// 1-based column (in characters) of the range's start, as rustc counts.
    pub column: usize,
}

/// One error: what is wrong and where.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    /// The message (the same the `model!` macro gives).
    pub message: String,
    /// Where, if the error has a place in the file (a derivation error or an
    /// unreadable file has none).
    pub location: Option<Location>,
}

/// Every independent error of one run over one file, with the file's text
/// to render them against. `Display` renders them all like rustc.
///
/// ```
/// let d = kanegen_lang::parse_str("x.kane", "name m;\ntitle \"T\";\n").err().unwrap();
/// let first = d.iter().next().unwrap();
/// assert!(first.message.starts_with("missing `inertial`"));
/// assert_eq!(first.location.as_ref().map(|l| (l.line, l.column)), Some((1, 1)));
/// ```
#[derive(Clone, Debug)]
pub struct Diagnostics {
    name: String,
    source: String,
    items: Vec<Diagnostic>,
}

/// The largest char boundary of `s` at or below `i`.
fn floor_boundary(s: &str, i: usize) -> usize {
    let mut i = i.min(s.len());
    while i > 0 && !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

impl Location {
    /// The location of a byte range of `source` (clamped to the text).
    fn of(source: &str, range: Range<usize>) -> Location {
        let start = floor_boundary(source, range.start);
        let end = floor_boundary(source, range.end).max(start);
        let before = source.get(..start).unwrap_or_default();
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = before.get(line_start..).map_or(0, |l| l.chars().count()) + 1;
        Location {
            range: start..end,
            line,
            column,
        }
    }
}

impl Diagnostics {
    /// The errors of a `syn::Error` (one per combined message) over `source`.
    pub(crate) fn from_syn(name: &str, source: &str, e: syn::Error) -> Diagnostics {
        let items = e
            .into_iter()
            .map(|e| Diagnostic {
                message: e.to_string(),
                location: Some(Location::of(source, e.span().byte_range())),
            })
            .collect();
        Diagnostics {
            name: name.to_string(),
            source: source.to_string(),
            items,
        }
    }

    /// A lex error (an unterminated string, a stray character, unbalanced
    /// delimiters).
    pub(crate) fn from_lex(name: &str, source: &str, e: &proc_macro2::LexError) -> Diagnostics {
        let message = match e.to_string() {
            m if m.is_empty() || m == "cannot parse string into token stream" => String::from(
                "cannot read this as tokens: check for an unterminated string or comment, an \
                 unbalanced `(`, `[` or `{`, or a character that is not part of the language",
            ),
            m => m,
        };
        Diagnostics {
            name: name.to_string(),
            source: source.to_string(),
            items: vec![Diagnostic {
                message,
                location: Some(Location::of(source, e.span().byte_range())),
            }],
        }
    }

    /// One error about the whole file (no place in it).
    #[cfg(feature = "build")]
    pub(crate) fn whole(name: &str, source: &str, message: String) -> Diagnostics {
        Diagnostics {
            name: name.to_string(),
            source: source.to_string(),
            items: vec![Diagnostic {
                message,
                location: None,
            }],
        }
    }

    /// The file's name as shown.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The errors, in the order found.
    pub fn iter(&self) -> std::slice::Iter<'_, Diagnostic> {
        self.items.iter()
    }

    /// How many errors.
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// Whether there are none (never, for diagnostics returned as an error).
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }
}

impl fmt::Display for Diagnostics {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let file = SimpleFile::new(self.name.as_str(), self.source.as_str());
        let config = Config {
            chars: Chars::ascii(),
            ..Config::default()
        };
        for d in &self.items {
            let Some(loc) = &d.location else {
                writeln!(f, "error: {}\n --> {}", d.message, self.name)?;
                continue;
            };
            let report = Report::error()
                .with_message(&d.message)
                .with_labels(vec![Label::primary((), loc.range.clone())]);
            let mut out = NoColor::new(Vec::new());
            match term::emit(&mut out, &config, &file, &report) {
                Ok(()) => f.write_str(&String::from_utf8_lossy(&out.into_inner()))?,
                // a range the renderer cannot show: still the place, in words
                Err(_) => writeln!(
                    f,
                    "error: {}\n --> {}:{}:{}",
                    d.message, self.name, loc.line, loc.column
                )?,
            }
        }
        Ok(())
    }
}

impl std::error::Error for Diagnostics {}

impl IntoIterator for Diagnostics {
    type Item = Diagnostic;
    type IntoIter = std::vec::IntoIter<Diagnostic>;
    fn into_iter(self) -> Self::IntoIter {
        self.items.into_iter()
    }
}

impl<'a> IntoIterator for &'a Diagnostics {
    type Item = &'a Diagnostic;
    type IntoIter = std::slice::Iter<'a, Diagnostic>;
    fn into_iter(self) -> Self::IntoIter {
        self.items.iter()
    }
}
