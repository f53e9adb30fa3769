//! The text being read and the checks every value goes through: a number in
//! its allowed range, a point of two finite coordinates, a required key.

use std::ops::Range;

use toml::Spanned;

use super::error::{ErrorKind, ScenarioError};
use super::raw::RawPoint;

/// The allowed range of a number.
#[derive(Clone, Copy)]
pub(super) enum Bound {
    /// `(0, ∞)`.
    Positive,
    /// `[0, ∞)`.
    NonNegative,
    /// Any finite number.
    Finite,
}

impl Bound {
    fn text(self) -> &'static str {
        match self {
            Bound::Positive => "(0, ∞)",
            Bound::NonNegative => "[0, ∞)",
            Bound::Finite => "any finite number",
        }
    }

    fn holds(self, x: f64) -> bool {
        match self {
            Bound::Positive => x > 0.0,
            Bound::NonNegative => x >= 0.0,
            Bound::Finite => true,
        }
    }
}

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

    /// A finite number within `bound`.
    pub fn number(
        &self,
        field: &str,
        v: &Spanned<f64>,
        bound: Bound,
    ) -> Result<f64, ScenarioError> {
        let x = *v.get_ref();
        if !x.is_finite() {
            return Err(self.invalid(
                Some(v.span()),
                field,
                format!(
                    "must be a finite number, got {x}; allowed range: {}",
                    bound.text()
                ),
            ));
        }
        if !bound.holds(x) {
            return Err(self.invalid(
                Some(v.span()),
                field,
                format!("{x} is out of range; allowed range: {}", bound.text()),
            ));
        }
        Ok(x)
    }

    /// An optional number within `bound`.
    pub fn optional(
        &self,
        field: &str,
        v: &Option<Spanned<f64>>,
        bound: Bound,
    ) -> Result<Option<f64>, ScenarioError> {
        v.as_ref().map(|v| self.number(field, v, bound)).transpose()
    }

    /// An optional number within `bound`, `default` if not given.
    pub fn or(
        &self,
        field: &str,
        v: &Option<Spanned<f64>>,
        bound: Bound,
        default: f64,
    ) -> Result<f64, ScenarioError> {
        Ok(self.optional(field, v, bound)?.unwrap_or(default))
    }

    /// A point of two finite coordinates (its length was checked when parsing).
    pub fn point(&self, field: &str, v: &RawPoint) -> Result<[f64; 2], ScenarioError> {
        let p = v.get_ref();
        Ok([
            self.number(&format!("{field}[0]"), &p.x, Bound::Finite)?,
            self.number(&format!("{field}[1]"), &p.y, Bound::Finite)?,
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

/// `x` as messages print it: in full for everyday magnitudes, in exponent
/// form (`1e300`) where the full form would run to hundreds of digits.
pub(super) fn short(x: f64) -> String {
    if x != 0.0 && (x.abs() >= 1e15 || x.abs() < 1e-4) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}
