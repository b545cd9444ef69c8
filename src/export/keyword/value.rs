//! One field value of a keyword card.

/// A field value: integer, real, text, or blank (LS-DYNA then applies its default).
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// An integer field (ids, flags).
    Int(i64),
    /// A real field, written with the most precision that fits the width.
    Real(f64),
    /// A text field, left-aligned.
    Text(String),
    /// Left blank: LS-DYNA uses the field's default.
    Blank,
}

impl From<i64> for Value {
    fn from(v: i64) -> Self {
        Value::Int(v)
    }
}
impl From<i32> for Value {
    fn from(v: i32) -> Self {
        Value::Int(v.into())
    }
}
impl From<u32> for Value {
    fn from(v: u32) -> Self {
        Value::Int(v.into())
    }
}
impl From<f64> for Value {
    fn from(v: f64) -> Self {
        Value::Real(v)
    }
}
impl From<&str> for Value {
    fn from(v: &str) -> Self {
        Value::Text(v.to_string())
    }
}
impl From<String> for Value {
    fn from(v: String) -> Self {
        Value::Text(v)
    }
}
impl<T: Into<Value>> From<Option<T>> for Value {
    fn from(v: Option<T>) -> Self {
        v.map_or(Value::Blank, Into::into)
    }
}
