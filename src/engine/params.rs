//! Node parameters: a typed, ordered tree (TOML's data model) with one canonical encoding.
//!
//! Keys are kept in a `BTreeMap`, so the postcard encoding is canonical: two graph files that
//! say the same thing produce the same key bytes whatever the order they were written in.
//! Integers and floats are distinct (`1` and `1.0` give different keys).
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt;

/// One parameter value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum ParamValue {
    Bool(bool),
    Int(i64),
    Float(f64),
    Str(String),
    List(Vec<ParamValue>),
    Table(BTreeMap<String, ParamValue>),
}

/// A node's parameters.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Params(pub BTreeMap<String, ParamValue>);

impl ParamValue {
    /// Converts a TOML value (datetimes become strings).
    pub fn from_toml(v: &toml::Value) -> ParamValue {
        match v {
            toml::Value::Boolean(b) => ParamValue::Bool(*b),
            toml::Value::Integer(i) => ParamValue::Int(*i),
            toml::Value::Float(f) => ParamValue::Float(*f),
            toml::Value::String(s) => ParamValue::Str(s.clone()),
            toml::Value::Datetime(d) => ParamValue::Str(d.to_string()),
            toml::Value::Array(a) => {
                ParamValue::List(a.iter().map(ParamValue::from_toml).collect())
            }
            toml::Value::Table(t) => ParamValue::Table(
                t.iter()
                    .map(|(k, v)| (k.clone(), ParamValue::from_toml(v)))
                    .collect(),
            ),
        }
    }

    /// Converts back to TOML, so typed settings structs can be deserialized with serde.
    pub fn to_toml(&self) -> toml::Value {
        match self {
            ParamValue::Bool(b) => toml::Value::Boolean(*b),
            ParamValue::Int(i) => toml::Value::Integer(*i),
            ParamValue::Float(f) => toml::Value::Float(*f),
            ParamValue::Str(s) => toml::Value::String(s.clone()),
            ParamValue::List(a) => toml::Value::Array(a.iter().map(|v| v.to_toml()).collect()),
            ParamValue::Table(t) => {
                toml::Value::Table(t.iter().map(|(k, v)| (k.clone(), v.to_toml())).collect())
            }
        }
    }

    /// JSON form for `--json` output.
    pub fn to_json(&self) -> serde_json::Value {
        match self {
            ParamValue::Bool(b) => (*b).into(),
            ParamValue::Int(i) => (*i).into(),
            ParamValue::Float(f) => serde_json::Number::from_f64(*f)
                .map(serde_json::Value::Number)
                .unwrap_or_else(|| f.to_string().into()),
            ParamValue::Str(s) => s.clone().into(),
            ParamValue::List(a) => a.iter().map(|v| v.to_json()).collect(),
            ParamValue::Table(t) => {
                serde_json::Value::Object(t.iter().map(|(k, v)| (k.clone(), v.to_json())).collect())
            }
        }
    }
}

impl fmt::Display for ParamValue {
    /// TOML-like rendering used in dirty reasons (`lap_anchor changed "aft" -> "forward"`).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParamValue::Bool(b) => write!(f, "{b}"),
            ParamValue::Int(i) => write!(f, "{i}"),
            ParamValue::Float(x) => write!(f, "{x:?}"),
            ParamValue::Str(s) => write!(f, "{s:?}"),
            ParamValue::List(a) => {
                f.write_str("[")?;
                for (i, v) in a.iter().enumerate() {
                    if i > 0 {
                        f.write_str(", ")?;
                    }
                    write!(f, "{v}")?;
                }
                f.write_str("]")
            }
            ParamValue::Table(t) => {
                f.write_str("{")?;
                for (i, (k, v)) in t.iter().enumerate() {
                    if i > 0 {
                        f.write_str(", ")?;
                    }
                    write!(f, "{k} = {v}")?;
                }
                f.write_str("}")
            }
        }
    }
}

impl Params {
    /// Canonical bytes hashed into the node key.
    pub fn canonical_bytes(&self) -> Vec<u8> {
        postcard::to_allocvec(self).expect("params encode")
    }

    pub fn get(&self, name: &str) -> Option<&ParamValue> {
        self.0.get(name)
    }

    /// A string parameter, if present and a string.
    pub fn str(&self, name: &str) -> Option<&str> {
        match self.0.get(name) {
            Some(ParamValue::Str(s)) => Some(s),
            _ => None,
        }
    }

    /// An integer parameter, if present and an integer.
    pub fn int(&self, name: &str) -> Option<i64> {
        match self.0.get(name) {
            Some(ParamValue::Int(i)) => Some(*i),
            _ => None,
        }
    }

    /// The whole table as TOML.
    pub fn to_toml(&self) -> toml::Value {
        ParamValue::Table(self.0.clone()).to_toml()
    }

    /// Deserializes the parameters into a typed settings struct; the error names the field.
    pub fn deserialize<T: serde::de::DeserializeOwned>(&self) -> Result<T, String> {
        self.to_toml()
            .try_into::<T>()
            .map_err(|e| e.message().to_string())
    }

    /// Deserializes the parameters minus the keys in `skip` (keys that another layer owns).
    pub fn deserialize_without<T: serde::de::DeserializeOwned>(
        &self,
        skip: &[&str],
    ) -> Result<T, String> {
        let mut p = self.clone();
        for k in skip {
            p.0.remove(*k);
        }
        p.deserialize()
    }

    /// Differences, by dotted leaf name (`foam.density`): (name, old, new); `None` = absent
    /// on that side. Tables are descended into, so a changed nested default names its leaf.
    pub fn diff(&self, new: &Params) -> Vec<(String, Option<ParamValue>, Option<ParamValue>)> {
        let old_l = super::settings::leaves(self);
        let new_l = super::settings::leaves(new);
        let new_map: BTreeMap<&str, &ParamValue> =
            new_l.iter().map(|(k, v)| (k.as_str(), *v)).collect();
        let old_map: BTreeMap<&str, &ParamValue> =
            old_l.iter().map(|(k, v)| (k.as_str(), *v)).collect();
        let mut out = Vec::new();
        for (k, old) in &old_l {
            match new_map.get(k.as_str()) {
                Some(nv) if *nv == *old => {}
                nv => out.push((k.clone(), Some((*old).clone()), nv.map(|v| (*v).clone()))),
            }
        }
        for (k, nv) in &new_l {
            if !old_map.contains_key(k.as_str()) {
                out.push((k.clone(), None, Some((*nv).clone())));
            }
        }
        out
    }

    pub fn to_json(&self) -> serde_json::Value {
        ParamValue::Table(self.0.clone()).to_json()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn canonical_bytes_ignore_source_order() {
        let a: toml::Table = toml::from_str("x = 1\ny = 'a'").unwrap();
        let b: toml::Table = toml::from_str("y = 'a'\nx = 1").unwrap();
        let pa = Params(
            a.iter()
                .map(|(k, v)| (k.clone(), ParamValue::from_toml(v)))
                .collect(),
        );
        let pb = Params(
            b.iter()
                .map(|(k, v)| (k.clone(), ParamValue::from_toml(v)))
                .collect(),
        );
        assert_eq!(pa.canonical_bytes(), pb.canonical_bytes());
        let mut pc = pa.clone();
        pc.0.insert("x".into(), ParamValue::Float(1.0));
        assert_ne!(pa.canonical_bytes(), pc.canonical_bytes());
        assert_eq!(pa.diff(&pc).len(), 1);
    }
}
