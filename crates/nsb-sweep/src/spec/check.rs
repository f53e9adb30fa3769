//! The checks every `[sweep]` value goes through, with the place of the
//! value in the file: counts, ranges `[min, max]`, boxes, bounded numbers.

use std::ops::Range;

use nsb_core::Param;
use nsb_core::limits::check;
use nsb_scenario::scenario::{ErrorKind, ScenarioError};
use toml::Spanned;

use super::raw::{RawPoint, RawRange};

/// The sweep part of the file, for locating errors.
pub(crate) struct Source<'a> {
    pub origin: &'a str,
    pub text: &'a str,
}

impl Source<'_> {
    /// A well-formed value that is wrong, at `span`.
    pub fn invalid(
        &self,
        span: Option<Range<usize>>,
        field: &str,
        problem: impl Into<String>,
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

    /// A required key, refused at `around` when missing.
    pub fn required<'v, T>(
        &self,
        v: &'v Option<T>,
        field: &str,
        around: Option<Range<usize>>,
    ) -> Result<&'v T, ScenarioError> {
        v.as_ref()
            .ok_or_else(|| self.invalid(around, field, "missing: this key is required"))
    }

    /// A number within the bound of nsb-core's `param`.
    pub fn number(
        &self,
        v: &Spanned<f64>,
        field: &str,
        param: Param,
    ) -> Result<f64, ScenarioError> {
        check(*v.get_ref(), param).map_err(|e| self.invalid(Some(v.span()), field, e.to_string()))
    }

    /// A whole number in `[lo, hi]`.
    pub fn count(
        &self,
        v: &Spanned<i64>,
        field: &str,
        lo: i64,
        hi: i64,
    ) -> Result<i64, ScenarioError> {
        let x = *v.get_ref();
        if (lo..=hi).contains(&x) {
            Ok(x)
        } else {
            Err(self.invalid(
                Some(v.span()),
                field,
                format!("{x} is out of range; allowed range: [{lo}, {hi}]"),
            ))
        }
    }

    /// A point `[x, y]` of coordinates within the bound of `param`.
    pub fn point(
        &self,
        v: &RawPoint,
        field: &str,
        param: Param,
    ) -> Result<[f64; 2], ScenarioError> {
        match v.get_ref().as_slice() {
            [x, y] => Ok([
                self.number(x, &format!("{field}[0]"), param)?,
                self.number(y, &format!("{field}[1]"), param)?,
            ]),
            other => Err(self.invalid(
                Some(v.span()),
                field,
                format!("expected a point [x, y], found {} numbers", other.len()),
            )),
        }
    }

    /// A box: `min` and `max` points of `table`, `min ≤ max` in both coordinates.
    pub fn area(
        &self,
        min: &Option<RawPoint>,
        max: &Option<RawPoint>,
        table: &str,
        around: Range<usize>,
    ) -> Result<Area, ScenarioError> {
        let min_field = format!("{table}.min");
        let max_field = format!("{table}.max");
        let lo = self.point(
            self.required(min, &min_field, Some(around.clone()))?,
            &min_field,
            Param::Position,
        )?;
        let raw_max = self.required(max, &max_field, Some(around))?;
        let hi = self.point(raw_max, &max_field, Param::Position)?;
        for i in 0..2 {
            if lo[i] > hi[i] {
                return Err(self.invalid(
                    Some(raw_max.span()),
                    &format!("{max_field}[{i}]"),
                    format!("max {} is below min {}: an empty box", hi[i], lo[i]),
                ));
            }
        }
        Ok(Area { min: lo, max: hi })
    }

    /// A range: one number (a fixed value) or `[min, max]` with `min ≤ max`,
    /// both within `param`'s bound and not negative.
    pub fn range(
        &self,
        v: &RawRange,
        field: &str,
        param: Option<Param>,
    ) -> Result<[f64; 2], ScenarioError> {
        let bad = |problem: String| self.invalid(Some(v.span()), field, problem);
        let num = |x: &toml::Value| match x {
            toml::Value::Float(f) => Some(*f),
            toml::Value::Integer(i) => Some(*i as f64),
            _ => None,
        };
        let [lo, hi] = match v.get_ref() {
            toml::Value::Array(items) => match items.as_slice() {
                [a, b] => match (num(a), num(b)) {
                    (Some(a), Some(b)) => [a, b],
                    _ => return Err(bad("expected numbers: a number or [min, max]".into())),
                },
                _ => {
                    return Err(bad(format!(
                        "expected a number or [min, max], found {} values",
                        items.len()
                    )));
                }
            },
            x => match num(x) {
                Some(a) => [a, a],
                None => {
                    return Err(bad(format!(
                        "expected a number or [min, max], found {}",
                        x.type_str()
                    )));
                }
            },
        };
        for x in [lo, hi] {
            if !x.is_finite() {
                return Err(bad("not a finite number".into()));
            }
            if x < 0.0 {
                return Err(bad(format!("{x} is negative; a range is of values ≥ 0")));
            }
            if let Some(param) = param {
                check(x, param).map_err(|e| bad(e.to_string()))?;
            }
        }
        if lo > hi {
            return Err(bad(format!("min {lo} is above max {hi}: an empty range")));
        }
        Ok([lo, hi])
    }
}

/// An axis-aligned box of the plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Area {
    /// The lower-left corner.
    pub min: [f64; 2],
    /// The upper-right corner.
    pub max: [f64; 2],
}
