//! `[x, y]` values: exactly two numbers, each with its span. serde's arrays
//! `[T; 2]` take the first two items of a longer TOML array and drop the rest,
//! so `start = [0.0, 0.0, "junk"]` would pass; this type refuses it.

use std::fmt;

use serde::de::{self, Deserialize, Deserializer, IgnoredAny, SeqAccess, Visitor};
use toml::Spanned;

/// A point `[x, y]` with the span of the whole array.
pub(crate) type RawPoint = Spanned<Point>;

/// The two coordinates of an `[x, y]` value, each spanned.
#[derive(Debug)]
pub(crate) struct Point {
    pub x: Spanned<f64>,
    pub y: Spanned<f64>,
}

impl<'de> Deserialize<'de> for Point {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_seq(PointVisitor)
    }
}

struct PointVisitor;

impl<'de> Visitor<'de> for PointVisitor {
    type Value = Point;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("[x, y], 2 numbers")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Point, A::Error> {
        let x = seq.next_element::<Spanned<f64>>()?;
        let y = match x {
            Some(_) => seq.next_element::<Spanned<f64>>()?,
            None => None,
        };
        // Count the rest whatever their type: the length is the first problem.
        let mut extra = 0;
        while seq.next_element::<IgnoredAny>()?.is_some() {
            extra += 1;
        }
        match (x, y) {
            (Some(x), Some(y)) if extra == 0 => Ok(Point { x, y }),
            (x, y) => {
                let n = usize::from(x.is_some()) + usize::from(y.is_some()) + extra;
                let items = if n == 1 { "item" } else { "items" };
                Err(de::Error::custom(format!(
                    "expected [x, y], 2 numbers, got {n} {items}"
                )))
            }
        }
    }
}
