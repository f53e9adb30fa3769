//! One `[[tasks]]` entry being built: where it is written, how its fields
//! are named in messages, and the refusal of keys its kind does not read.

use std::ops::Range;
use std::str::FromStr;

use nsb_core::Param;
use nsb_core::error::UnknownName;

use super::super::error::ScenarioError;
use super::super::meta::{name_problem, valid_name};
use super::super::raw::RawTask;
use super::super::source::Source;

/// Keys that every kind reads: the name, the LCS dead-band and the MSC weight.
pub(crate) const EVERY_KIND: &[&str] = &["name", "dead_band", "weight"];

/// A task entry and its place in the file.
pub(in crate::scenario) struct Entry<'a> {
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

    /// Where `key` (or, for `escape.tangential`, its table `escape`) is
    /// written; the whole entry if it is not.
    pub fn span_of(&self, key: &str) -> Option<Range<usize>> {
        let top = key.split('.').next().unwrap_or(key);
        self.raw
            .given_keys()
            .into_iter()
            .find(|(k, _)| *k == top)
            .map(|(_, span)| span)
            .or(self.span.clone())
    }

    /// An error nsb-core gave for the value of `key`, at that key.
    pub fn core(&self, key: &str, e: nsb_core::Error) -> ScenarioError {
        self.src
            .invalid(self.span_of(key), &self.field(key), e.to_string())
    }

    /// An error nsb-core gave for one of several values: at the key of its
    /// parameter in `keys`, else at `fallback`.
    pub fn core_of(
        &self,
        keys: &[(Param, &str)],
        fallback: &str,
        e: nsb_core::Error,
    ) -> ScenarioError {
        let key = e
            .param()
            .and_then(|p| keys.iter().find(|(q, _)| *q == p))
            .map_or(fallback, |(_, k)| k);
        self.core(key, e)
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

    /// The entry's `kind`, parsed as `K` (the one-robot or the team kinds).
    pub fn kind<K: FromStr<Err = UnknownName>>(&self) -> Result<K, ScenarioError> {
        let k = &self.raw.kind;
        k.get_ref().parse().map_err(|err: UnknownName| {
            self.src.invalid(
                Some(k.span()),
                &self.field("kind"),
                err.given(k.get_ref()).to_string(),
            )
        })
    }

    /// The entry's name: `name`, else `default`; unique among `earlier`,
    /// the names of the entries above it.
    pub fn name<'n>(
        &self,
        default: String,
        earlier: impl IntoIterator<Item = &'n str>,
    ) -> Result<String, ScenarioError> {
        let name = match &self.raw.name {
            None => default,
            Some(n) if valid_name(n.get_ref()) => n.get_ref().clone(),
            Some(n) => {
                return Err(self.src.invalid(
                    Some(n.span()),
                    &self.field("name"),
                    name_problem(n.get_ref()),
                ));
            }
        };
        if let Some(j) = earlier.into_iter().position(|s| s == name) {
            let at = self
                .raw
                .name
                .as_ref()
                .map(|n| n.span())
                .or(self.span.clone());
            return Err(self.src.invalid(
                at,
                &self.field("name"),
                format!("task name `{name}` is already used by tasks[{j}]; names must be unique"),
            ));
        }
        Ok(name)
    }
}
