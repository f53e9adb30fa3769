//! The text being read and the checks every value goes through: a number
//! within its parameter's range ([`Param::bound`], checked by nsb-core's
//! [`check`]), a point of two such coordinates, a required key. The message
//! is the core's; the front end adds only where (`file:line:col: field:`).

use std::ops::Range;

use nsb_core::Param;
use nsb_core::limits::check;
use toml::Spanned;

use super::error::{ErrorKind, ScenarioError};
use super::raw::RawPoint;

/// The text being read, for locating errors.
pub(super) struct Source<'a> {
    pub origin: &'a str,
    pub text: &'a str,
}

impl Source<'_> {
    /// A value that is well-formed TOML but wrong, at `span` (line 1,
    /// column 1 when nothing in the file is to blame, e.g. a missing table).
    pub fn invalid(
        &self,
        span: Option<Range<usize>>,
        field: &str,
        problem: String,
    ) -> ScenarioError {
        ScenarioError::new(
            ErrorKind::Invalid,
            self.origin,
            self.text,
            span,
            field,
            problem,
        )
    }

    /// A number within the bound of `param`.
    pub fn number(
        &self,
        field: &str,
        v: &Spanned<f64>,
        param: Param,
    ) -> Result<f64, ScenarioError> {
        check(*v.get_ref(), param).map_err(|e| self.invalid(Some(v.span()), field, e.to_string()))
    }

    /// An optional number within the bound of `param`.
    pub fn optional(
        &self,
        field: &str,
        v: &Option<Spanned<f64>>,
        param: Param,
    ) -> Result<Option<f64>, ScenarioError> {
        v.as_ref().map(|v| self.number(field, v, param)).transpose()
    }

    /// An optional number within the bound of `param`, `default` if not given.
    pub fn or(
        &self,
        field: &str,
        v: &Option<Spanned<f64>>,
        param: Param,
        default: f64,
    ) -> Result<f64, ScenarioError> {
        Ok(self.optional(field, v, param)?.unwrap_or(default))
    }

    /// A point whose two coordinates are each within the bound of `param`
    /// (its length was checked when parsing).
    pub fn point(
        &self,
        field: &str,
        v: &RawPoint,
        param: Param,
    ) -> Result<[f64; 2], ScenarioError> {
        let p = v.get_ref();
        Ok([
            self.number(&format!("{field}[0]"), &p.x, param)?,
            self.number(&format!("{field}[1]"), &p.y, param)?,
        ])
    }

    /// A required key, refused as `missing: <what> is required` at `around`.
    pub fn required<'v, T>(
        &self,
        field: &str,
        v: &'v Option<T>,
        around: Option<Range<usize>>,
        what: &str,
    ) -> Result<&'v T, ScenarioError> {
        v.as_ref()
            .ok_or_else(|| self.invalid(around, field, format!("missing: {what} is required")))
    }
}
