//! How a case file may write a value: one number or one per fin or
//! cavity, one ND or a list, pairs of exactly two numbers, a land by
//! name; each read by hand so that a wrong type is told in the user's
//! words.

use serde::{Deserialize, Serialize};

/// One number or a list of numbers.
#[derive(Debug, Clone, Serialize)]
#[serde(untagged)]
pub enum OneOrManyF64 {
    /// The same for every fin.
    One(f64),
    /// One per fin.
    Many(Vec<f64>),
}

/// Read by hand rather than as an untagged enum, so that a wrong type is
/// told in the user's words ("expected a number, or a list of numbers
/// with one per fin") instead of serde's "did not match any variant".
impl<'de> Deserialize<'de> for OneOrManyF64 {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        one_or_many(d, "a number, or a list of numbers with one per fin")
    }
}

/// A [`OneOrManyF64`] whose list has one number per cavity.
#[derive(Debug, Clone, Serialize)]
#[serde(transparent)]
pub struct PerCavity(pub OneOrManyF64);

impl<'de> Deserialize<'de> for PerCavity {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        one_or_many(d, "a number, or a list of numbers with one per cavity").map(PerCavity)
    }
}

/// One number or a list, `expecting` told when it is neither.
fn one_or_many<'de, D: serde::Deserializer<'de>>(d: D, expecting: &'static str) -> Result<OneOrManyF64, D::Error> {
    struct V(&'static str);
    impl<'de> serde::de::Visitor<'de> for V {
        type Value = OneOrManyF64;
        fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str(self.0)
        }
        fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<Self::Value, E> {
            Ok(OneOrManyF64::One(v))
        }
        fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<Self::Value, E> {
            Ok(OneOrManyF64::One(v as f64))
        }
        fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<Self::Value, E> {
            Ok(OneOrManyF64::One(v as f64))
        }
        fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
            let mut v = Vec::new();
            while let Some(x) = seq.next_element::<f64>()? {
                v.push(x);
            }
            Ok(OneOrManyF64::Many(v))
        }
    }
    d.deserialize_any(V(expecting))
}

impl OneOrManyF64 {
    /// `n` values: the one repeated, or the list when it has `n`; `None`
    /// for a list of another length.
    pub fn to_vec(&self, n: usize) -> Option<Vec<f64>> {
        match self {
            OneOrManyF64::One(x) => Some(vec![*x; n]),
            OneOrManyF64::Many(v) if v.len() == n => Some(v.clone()),
            OneOrManyF64::Many(_) => None,
        }
    }

    /// How many values were written.
    pub fn len(&self) -> usize {
        match self {
            OneOrManyF64::One(_) => 1,
            OneOrManyF64::Many(v) => v.len(),
        }
    }

    /// Whether an empty list was written.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// One value or a list (for `nd = 2` or `nd = [2, 3]`).
#[derive(Debug, Clone, Serialize)]
#[serde(untagged)]
pub enum OneOrMany {
    /// One value.
    One(i64),
    /// A list.
    Many(Vec<i64>),
}

/// Read by hand, as [`OneOrManyF64`], so that a wrong type names what is
/// expected: an integer or a list of integers.
impl<'de> Deserialize<'de> for OneOrMany {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = OneOrMany;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("an integer nodal diameter, or a list of them")
            }
            fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<Self::Value, E> {
                Ok(OneOrMany::One(v))
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<Self::Value, E> {
                i64::try_from(v)
                    .map(OneOrMany::One)
                    .map_err(|_| E::custom(format!("{v} is too large for a nodal diameter")))
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
                let mut v = Vec::new();
                while let Some(x) = seq.next_element::<i64>()? {
                    v.push(x);
                }
                Ok(OneOrMany::Many(v))
            }
        }
        d.deserialize_any(V)
    }
}

impl OneOrMany {
    /// The value or values as a list.
    pub fn to_vec(&self) -> Vec<i64> {
        match self {
            OneOrMany::One(v) => vec![*v],
            OneOrMany::Many(v) => v.clone(),
        }
    }

    /// How many values.
    pub fn len(&self) -> usize {
        match self {
            OneOrMany::One(_) => 1,
            OneOrMany::Many(v) => v.len(),
        }
    }

    /// Whether there is none (an empty list).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// A list of `[re, im]` pairs, each exactly two numbers (serde's fixed
/// arrays let a TOML reader drop a third entry silently).
pub(super) fn pairs<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<Vec<[f64; 2]>>, D::Error> {
    two_each(d, "each entry is one [re, im] pair of two numbers")
}

/// The land normals: a list of `[n_z, n_r]`, each exactly two numbers.
pub(super) fn normals<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<Vec<[f64; 2]>>, D::Error> {
    two_each(d, "each fin's normal is [n_z, n_r], two numbers")
}

/// A list of two-number entries; `what` says what each entry is.
fn two_each<'de, D: serde::Deserializer<'de>>(d: D, what: &str) -> Result<Option<Vec<[f64; 2]>>, D::Error> {
    let raw: Vec<Vec<f64>> = Deserialize::deserialize(d)?;
    raw.into_iter()
        .enumerate()
        .map(|(i, v)| match v[..] {
            [a, b] => Ok([a, b]),
            _ => Err(serde::de::Error::custom(format!("entry {} has {} numbers: {what}", i + 1, v.len()))),
        })
        .collect::<Result<Vec<_>, _>>()
        .map(Some)
}

/// `land = "outside" | "inside"`, with a wrong type or name told as such.
pub(super) fn land<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<seal_linear::Land>, D::Error> {
    struct V;
    impl serde::de::Visitor<'_> for V {
        type Value = seal_linear::Land;
        fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str("\"outside\" (the land radially outside the tips) or \"inside\"")
        }
        fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Self::Value, E> {
            match v {
                "outside" => Ok(seal_linear::Land::Outside),
                "inside" => Ok(seal_linear::Land::Inside),
                other => Err(E::invalid_value(serde::de::Unexpected::Str(other), &self)),
            }
        }
    }
    d.deserialize_str(V).map(Some)
}

/// Exactly two numbers `[z_c, r_c]` (serde's fixed arrays let a TOML
/// reader drop a third entry silently).
pub(super) fn pair<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<[f64; 2]>, D::Error> {
    let raw: Vec<f64> = Deserialize::deserialize(d)?;
    match raw[..] {
        [z, r] => Ok(Some([z, r])),
        _ => Err(serde::de::Error::custom(format!(
            "has {} numbers: give exactly two, [z_c, r_c] (m: z from the seal midpoint, r absolute)",
            raw.len()
        ))),
    }
}
