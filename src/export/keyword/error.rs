//! Typed errors of the keyword writer; each names the keyword, the field and the value.

/// Why a keyword block or field could not be written.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum KeywordError {
    /// The keyword (or its `_TITLE` / `_ID` option) is not in the layout table.
    #[error("unknown keyword *{keyword} (not in src/export/cards.txt)")]
    UnknownKeyword { keyword: String },
    /// A field name that the given card of the keyword does not have.
    #[error("*{keyword}: card {card} has no field named '{field}'")]
    UnknownField {
        keyword: String,
        card: usize,
        field: String,
    },
    /// More cards than the layout defines (and its last card does not repeat).
    #[error("*{keyword}: {given} cards given but the layout has {max}")]
    TooManyCards {
        keyword: String,
        given: usize,
        max: usize,
    },
    /// The same field given twice on one card.
    #[error("*{keyword}: field '{field}' given twice on card {card}")]
    DuplicateField {
        keyword: String,
        card: usize,
        field: String,
    },
    /// A value whose text needs more columns than the field has.
    #[error("*{keyword} field '{field}': value {value} does not fit in {width} columns")]
    FieldOverflow {
        keyword: String,
        field: String,
        value: String,
        width: usize,
    },
    /// NaN or infinity: LS-DYNA cannot read it.
    #[error("*{keyword} field '{field}': non-finite value {value}")]
    NonFinite {
        keyword: String,
        field: String,
        value: f64,
    },
    /// Text that would change how the line is read (comma = free format, leading `*` or `$`,
    /// newline, non-ASCII).
    #[error("*{keyword} field '{field}': text {text:?} is not allowed: {reason}")]
    BadText {
        keyword: String,
        field: String,
        text: String,
        reason: &'static str,
    },
    /// A value the keyword accepts in general but not in this use (named rule).
    #[error("*{keyword} field '{field}': value {value} refused: {reason}")]
    Refused {
        keyword: String,
        field: String,
        value: String,
        reason: &'static str,
    },
}
