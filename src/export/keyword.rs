//! Fixed-format LS-DYNA keyword deck writer driven by the card layouts of `cards.txt`.
//!
//! Every field is placed at its layout offset and width: numbers right-aligned and formatted to
//! the most precision that fits (never overflowing: too-wide integers or text are a
//! [`KeywordError`]), text left-aligned, fields not given left blank so LS-DYNA applies its own
//! default. `Deck::block` writes any keyword of the table by field name; the typed helpers
//! (`node`, `solid`, `part`, `mat_*`, seatbelt, controls, ...) cover what the pipeline writes.
//! Consecutive `node` / `solid` / `shell` / `seatbelt` calls share one block.
mod belt;
mod control;
mod deck;
mod error;
mod format;
mod layout;
mod model;
mod transform;
mod value;

pub use belt::{MatSeatbelt, Retractor, Slipring};
pub use control::{Contact, PrescribedMotion};
pub use deck::Deck;
pub use error::KeywordError;
pub use format::{format_int, format_real};
pub use layout::{CardLayout, FieldLayout, KeywordLayout, layout_of};
pub use transform::{IdOffsets, IncludeTransform, TransformOp};
pub use value::Value;
