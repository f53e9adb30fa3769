//! Serde for outlines, by hand: serde derives arrays only up to 32 elements,
//! not of a const length `V`, and a deserialized outline must be checked
//! like a built one. The form is `{ vertices: [...], radius }`, only the
//! vertices in use.

use core::fmt;
use core::marker::PhantomData;

use nalgebra::SVector;
use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use serde::ser::{Serialize, SerializeStruct, Serializer};

use super::{OutlineError, Polygon, Polyline};
use crate::error::Error;
use crate::real::Real;

const FIELDS: &[&str] = &["vertices", "radius"];

/// Up to `V` vertices read into a fixed array.
struct Fixed<T: Real, const N: usize, const V: usize>([SVector<T, N>; V], usize);

impl<'de, T, const N: usize, const V: usize> Deserialize<'de> for Fixed<T, N, V>
where
    T: Real + Deserialize<'de>,
{
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Seq<T, const N: usize, const V: usize>(PhantomData<T>);
        impl<'de, T: Real + Deserialize<'de>, const N: usize, const V: usize> Visitor<'de>
            for Seq<T, N, V>
        {
            type Value = Fixed<T, N, V>;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write!(f, "a list of at most {V} vertices")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
                let mut out = Fixed([SVector::zeros(); V], 0);
                while let Some(v) = seq.next_element::<SVector<T, N>>()? {
                    if out.1 == V {
                        return Err(de::Error::invalid_length(V + 1, &self));
                    }
                    out.0[out.1] = v;
                    out.1 += 1;
                }
                Ok(out)
            }
        }
        d.deserialize_seq(Seq(PhantomData))
    }
}

fn serialize<S: Serializer, T: Real + Serialize, const N: usize>(
    s: S,
    name: &'static str,
    vertices: &[SVector<T, N>],
    radius: T,
) -> Result<S::Ok, S::Error> {
    let mut st = s.serialize_struct(name, 2)?;
    st.serialize_field("vertices", vertices)?;
    st.serialize_field("radius", &radius)?;
    st.end()
}

/// Reads `{ vertices, radius }` (radius optional, 0) and hands them to `build`.
struct Fields<T, const N: usize, const V: usize, F>(&'static str, F, PhantomData<T>);

impl<'de, T, const N: usize, const V: usize, O, F> Visitor<'de> for Fields<T, N, V, F>
where
    T: Real + Deserialize<'de>,
    F: FnOnce(&[SVector<T, N>], T) -> Result<O, Refused>,
{
    type Value = O;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "a {} as {{ vertices, radius }}", self.0)
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<O, A::Error> {
        let (mut vertices, mut radius) = (None::<Fixed<T, N, V>>, None::<T>);
        while let Some(key) = map.next_key::<&str>()? {
            match key {
                "vertices" => vertices = Some(map.next_value()?),
                "radius" => radius = Some(map.next_value()?),
                other => return Err(de::Error::unknown_field(other, FIELDS)),
            }
        }
        let v = vertices.ok_or_else(|| de::Error::missing_field("vertices"))?;
        (self.1)(&v.0[..v.1], radius.unwrap_or_else(T::zero)).map_err(de::Error::custom)
    }
}

macro_rules! outline_serde {
    ($ty:ident, $name:literal) => {
        impl<T: Real + Serialize, const N: usize, const V: usize> Serialize for $ty<T, N, V> {
            fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                serialize(s, $name, self.vertices(), self.radius())
            }
        }

        impl<'de, T: Real + Deserialize<'de>, const N: usize, const V: usize> Deserialize<'de>
            for $ty<T, N, V>
        {
            fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let build = |v: &[SVector<T, N>], r: T| -> Result<Self, Refused> {
                    let outline = $ty::from_vertices(v).map_err(Refused::Outline)?;
                    outline.with_radius(r).map_err(Refused::Radius)
                };
                d.deserialize_struct(
                    $name,
                    FIELDS,
                    Fields::<T, N, V, _>($name, build, PhantomData),
                )
            }
        }
    };
}

/// Why a deserialized outline was refused: the constructors' own errors.
enum Refused {
    Outline(OutlineError),
    Radius(Error),
}

impl fmt::Display for Refused {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Refused::Outline(e) => e.fmt(f),
            Refused::Radius(e) => e.fmt(f),
        }
    }
}

outline_serde!(Polygon, "Polygon");
outline_serde!(Polyline, "Polyline");
