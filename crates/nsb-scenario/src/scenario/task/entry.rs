//! One `[[tasks]]` entry being built: where it is written, how its fields
//! are named in messages, and the refusal of keys its kind does not read.

use std::ops::Range;

use super::super::error::ScenarioError;
use super::super::raw::RawTask;
use super::super::source::Source;

/// Keys that every kind reads: the name, the LCS dead-band and the MSC weight.
pub(crate) const EVERY_KIND: &[&str] = &["name", "dead_band", "weight"];

/// A task entry and its place in the file.
pub(super) struct Entry<'a> {
    pub src: &'a Source<'a>,
    /// `tasks[i]`, the prefix of the entry's field paths.
    pub base: String,
    /// The whole entry, for errors about a missing key.
    pub span: Option<Range<usize>>,
    pub raw: &'a RawTask,
}

impl Entry<'_> {
    /// The dotted path of `key` in this entry: `tasks[i].key`.
    pub fn field(&self, key: &str) -> String {
        format!("{}.{key}", self.base)
    }

    /// An error nsb-core gave for the value of `key`, at the entry.
    pub fn core(&self, key: &str, e: nsb_core::Error) -> ScenarioError {
        self.src
            .invalid(self.span.clone(), &self.field(key), e.to_string())
    }

    /// Refuses the first key this entry gives that is neither in `allowed`
    /// nor read by every kind; `what` names the kind (or shape) in the message.
    pub fn only(&self, what: &str, allowed: &[&str]) -> Result<(), ScenarioError> {
        let refused = self
            .raw
            .given_keys()
            .into_iter()
            .find(|(k, _)| !allowed.contains(k) && !EVERY_KIND.contains(k));
        match refused {
            Some((key, span)) => Err(self.src.invalid(
                Some(span),
                &self.field(key),
                format!("`{key}` does not apply to {what}"),
            )),
            None => Ok(()),
        }
    }
}
