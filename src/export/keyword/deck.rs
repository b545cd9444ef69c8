//! The deck being written: header, generic `block`, shared node/element blocks, `*END`.

use super::error::KeywordError;
use super::format::{format_int, format_real};
use super::layout::{CardLayout, FieldLayout, resolve};
use super::value::Value;

/// An LS-DYNA keyword deck under construction (fixed format, 80 columns).
///
/// Typed helpers never panic: a value that cannot be written is recorded (see
/// [`Deck::errors`]) and marked in the deck by a `$ ERROR:` comment in place of the card;
/// [`Deck::try_finish`] turns the first such error into an `Err`.
#[derive(Debug, Clone)]
pub struct Deck {
    out: String,
    /// Keyword of the block that `node` / `solid` / `shell` / `element_mass` may extend.
    open: Option<&'static str>,
    errors: Vec<KeywordError>,
    rulers: bool,
}

impl Deck {
    /// A new deck: `*KEYWORD` and `*TITLE` with `title` (sanitised to one 80-column line).
    pub fn new(title: &str) -> Deck {
        let mut out = String::with_capacity(4096);
        out.push_str("*KEYWORD\n*TITLE\n");
        out.push_str(&sanitize_text(title, 80));
        out.push('\n');
        Deck {
            out,
            open: None,
            errors: Vec::new(),
            rulers: true,
        }
    }

    /// Turn the `$#` column-ruler comments above each card on (default) or off.
    pub fn set_rulers(&mut self, on: bool) {
        self.rulers = on;
    }

    /// A comment line per line of `text`, each `$ text`.
    pub fn comment(&mut self, text: &str) {
        for line in text.lines() {
            self.out.push_str("$ ");
            self.out.push_str(line.trim_end());
            self.out.push('\n');
        }
    }

    /// Generic: one keyword block with cards filled by field name from the layout table.
    ///
    /// `keyword` is written as given (upper-cased), options included (`MAT_ELASTIC_TITLE`,
    /// `..._ID`): option cards come first, then the main cards in order; a repeating last card
    /// takes any number of further lines. Fields not named stay blank (LS-DYNA default).
    /// Unknown keyword or field name, overflow, bad text -> [`KeywordError`]; nothing is
    /// written then.
    pub fn block(&mut self, keyword: &str, cards: &[&[(&str, Value)]]) -> Result<(), KeywordError> {
        let text = self.render_block(keyword, cards)?;
        self.open = None;
        self.out.push_str(&text);
        Ok(())
    }

    /// The errors recorded by typed helpers so far (empty for a valid deck).
    pub fn errors(&self) -> &[KeywordError] {
        &self.errors
    }

    /// The deck text written so far (without `*END`).
    pub fn as_str(&self) -> &str {
        &self.out
    }

    /// The finished deck text, `*END` appended (check [`Deck::errors`] or use `try_finish`).
    pub fn finish(mut self) -> String {
        self.out.push_str("*END\n");
        self.out
    }

    /// The finished deck, or the first error a typed helper recorded.
    pub fn try_finish(self) -> Result<String, KeywordError> {
        match self.errors.first() {
            Some(e) => Err(e.clone()),
            None => Ok(self.finish()),
        }
    }

    /// Record the outcome of a typed helper: an error becomes a `$ ERROR:` comment.
    pub(super) fn record(&mut self, r: Result<(), KeywordError>) {
        if let Err(e) = r {
            self.open = None;
            self.out.push_str(&format!("$ ERROR: {e}\n"));
            self.errors.push(e);
        }
    }

    /// Append one data line to the shared block `keyword` (opened if it is not the last block).
    pub(super) fn append_row(&mut self, keyword: &'static str, values: &[(&str, Value)]) {
        let r = (|| {
            let (layout, _) = resolve(keyword).ok_or_else(|| KeywordError::UnknownKeyword {
                keyword: keyword.to_string(),
            })?;
            let card = layout.card(0).expect("shared blocks have a repeating card");
            let line = render_line(keyword, 0, card, values)?;
            if self.open != Some(keyword) {
                self.out.push('*');
                self.out.push_str(keyword);
                self.out.push('\n');
                if self.rulers {
                    self.out.push_str(&ruler(card));
                }
                self.open = Some(keyword);
            }
            self.out.push_str(&line);
            self.out.push('\n');
            Ok(())
        })();
        self.record(r);
    }

    fn render_block(
        &self,
        keyword: &str,
        cards: &[&[(&str, Value)]],
    ) -> Result<String, KeywordError> {
        let upper = keyword.trim_start_matches('*').to_ascii_uppercase();
        let (layout, pre) = resolve(&upper).ok_or_else(|| KeywordError::UnknownKeyword {
            keyword: upper.clone(),
        })?;
        let mut text = format!("*{upper}\n");
        let mut last_ruled: Option<*const CardLayout> = None;
        for (i, values) in cards.iter().enumerate() {
            let card = if i < pre.len() {
                pre[i]
            } else {
                layout
                    .card(i - pre.len())
                    .ok_or_else(|| KeywordError::TooManyCards {
                        keyword: upper.clone(),
                        given: cards.len(),
                        max: pre.len() + layout.cards.len(),
                    })?
            };
            let line = render_line(&upper, i, card, values)?;
            if self.rulers && last_ruled != Some(card as *const _) {
                text.push_str(&ruler(card));
            }
            last_ruled = Some(card as *const _);
            text.push_str(&line);
            text.push('\n');
        }
        Ok(text)
    }
}

/// One data line: each value placed in its field (numbers right-aligned, text left-aligned).
pub(super) fn render_line(
    keyword: &str,
    card_index: usize,
    card: &CardLayout,
    values: &[(&str, Value)],
) -> Result<String, KeywordError> {
    let mut buf = vec![b' '; 80];
    let mut used: Vec<&str> = Vec::with_capacity(values.len());
    let mut end = 0;
    for (name, value) in values {
        let f = card.field(name).ok_or_else(|| KeywordError::UnknownField {
            keyword: keyword.to_string(),
            card: card_index,
            field: (*name).to_string(),
        })?;
        if used.contains(&f.name.as_str()) {
            return Err(KeywordError::DuplicateField {
                keyword: keyword.to_string(),
                card: card_index,
                field: f.name.clone(),
            });
        }
        used.push(&f.name);
        let (text, right) = match value {
            Value::Blank => continue,
            Value::Int(v) => (
                format_int(*v, f.width).ok_or_else(|| overflow(keyword, f, v.to_string()))?,
                true,
            ),
            Value::Real(v) => (real_text(keyword, f, *v)?, true),
            Value::Text(t) => (check_text(keyword, f, t)?, false),
        };
        let start = if right {
            f.offset + f.width - text.len()
        } else {
            f.offset
        };
        buf[start..start + text.len()].copy_from_slice(text.as_bytes());
        end = end.max(start + text.len());
    }
    buf.truncate(end);
    Ok(String::from_utf8(buf).expect("fields are ASCII"))
}

/// A `$#` comment naming the fields of `card` over their columns.
fn ruler(card: &CardLayout) -> String {
    let mut buf = vec![b' '; 80];
    buf[0] = b'$';
    buf[1] = b'#';
    let mut end = 2;
    for f in &card.fields {
        let room = if f.offset == 0 {
            f.width.saturating_sub(3)
        } else {
            f.width - 1
        };
        let name: String = f.name.chars().take(room).collect();
        // wide text fields (titles, file names): name at the left, as their text is
        let start = if f.width >= 40 {
            f.offset + if f.offset == 0 { 3 } else { 1 }
        } else {
            f.offset + f.width - name.len()
        };
        buf[start..start + name.len()].copy_from_slice(name.as_bytes());
        end = end.max(start + name.len());
    }
    buf.truncate(end);
    let mut s = String::from_utf8(buf).expect("field names are ASCII");
    s.push('\n');
    s
}

/// A real in `f`, keeping a blank column before it so the deck stays readable: always for
/// fields of 16+ columns (13+ digits remain), for narrower ones only when the value is still
/// exact in one column less; else the best fit of the full width.
fn real_text(keyword: &str, f: &FieldLayout, v: f64) -> Result<String, KeywordError> {
    if !v.is_finite() {
        return Err(KeywordError::NonFinite {
            keyword: keyword.to_string(),
            field: f.name.clone(),
            value: v,
        });
    }
    if let Some(s) = format_real(v, f.width - 1)
        && (f.width >= 16 || s.parse::<f64>().ok() == Some(if v == 0.0 { 0.0 } else { v }))
    {
        return Ok(s);
    }
    format_real(v, f.width).ok_or_else(|| overflow(keyword, f, v.to_string()))
}

fn overflow(keyword: &str, f: &FieldLayout, value: String) -> KeywordError {
    KeywordError::FieldOverflow {
        keyword: keyword.to_string(),
        field: f.name.clone(),
        value,
        width: f.width,
    }
}

/// Text that reads back as itself: fits, ASCII, no comma (free format), no leading `*`/`$`.
fn check_text(keyword: &str, f: &FieldLayout, t: &str) -> Result<String, KeywordError> {
    let bad = |reason| KeywordError::BadText {
        keyword: keyword.to_string(),
        field: f.name.clone(),
        text: t.to_string(),
        reason,
    };
    if t.len() > f.width {
        return Err(overflow(keyword, f, format!("{t:?}")));
    }
    if !t.bytes().all(|b| (0x20..0x7f).contains(&b)) {
        return Err(bad("only printable ASCII is allowed"));
    }
    if t.contains(',') {
        return Err(bad("a comma makes the line free format"));
    }
    if f.offset == 0 && (t.starts_with('*') || t.starts_with('$')) {
        return Err(bad("a line starting with * or $ is a keyword or comment"));
    }
    Ok(t.to_string())
}

/// A title made safe for a fixed card: printable ASCII, commas -> `;`, no leading `*`/`$`,
/// truncated to `width` columns.
pub(super) fn sanitize_text(t: &str, width: usize) -> String {
    let mut s: String = t
        .chars()
        .map(|c| match c {
            ',' => ';',
            c if c.is_ascii() && !c.is_ascii_control() => c,
            _ => '_',
        })
        .take(width)
        .collect();
    if s.starts_with('*') || s.starts_with('$') {
        s.replace_range(0..1, "_");
    }
    s.trim_end().to_string()
}
