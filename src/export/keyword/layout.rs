//! The card layout table: `src/export/cards.txt` embedded and parsed once.

use std::collections::BTreeMap;
use std::sync::OnceLock;

/// One field of a card: name, first column (0-based), width, documented default.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldLayout {
    /// Lower-case field name as in the LS-DYNA manual (`secid`, `elform`).
    pub name: String,
    /// First column, 0-based.
    pub offset: usize,
    /// Columns the field owns.
    pub width: usize,
    /// The LS-DYNA default (informational: a blank field gets it from LS-DYNA itself).
    pub default: Option<String>,
}

/// One card (data line) of a keyword.
#[derive(Debug, Clone, PartialEq)]
pub struct CardLayout {
    /// Fields in column order.
    pub fields: Vec<FieldLayout>,
    /// The card repeats for every further data line (node lines, set ids, curve points).
    pub repeat: bool,
}

impl CardLayout {
    /// The field called `name` on this card.
    pub fn field(&self, name: &str) -> Option<&FieldLayout> {
        self.fields
            .iter()
            .find(|f| f.name.eq_ignore_ascii_case(name))
    }
}

/// A keyword's cards: the main sequence plus option cards written first when the keyword
/// carries the option (`TITLE`, `ID`, `MPP`).
#[derive(Debug, Clone, PartialEq)]
pub struct KeywordLayout {
    /// Keyword without the `*`, upper case (`MAT_ELASTIC`).
    pub keyword: String,
    /// Cards in order; only the last may repeat.
    pub cards: Vec<CardLayout>,
    /// Option name -> its cards (written before the main cards).
    pub options: BTreeMap<String, Vec<CardLayout>>,
}

impl KeywordLayout {
    /// The card governing data line `i` of the main sequence (a repeating last card covers
    /// every later line).
    pub fn card(&self, i: usize) -> Option<&CardLayout> {
        match self.cards.get(i) {
            Some(c) => Some(c),
            None => self.cards.last().filter(|c| c.repeat),
        }
    }
}

const CARDS_TXT: &str = include_str!("../cards.txt");

fn table() -> &'static BTreeMap<String, KeywordLayout> {
    static TABLE: OnceLock<BTreeMap<String, KeywordLayout>> = OnceLock::new();
    TABLE.get_or_init(|| parse_table(CARDS_TXT))
}

/// The layout of keyword `name` (upper or lower case, without `*`), if the table has it.
pub fn layout_of(name: &str) -> Option<&'static KeywordLayout> {
    table().get(&name.to_ascii_uppercase())
}

/// Resolve a keyword as written (`MAT_ELASTIC_TITLE`, `BOUNDARY_PRESCRIBED_MOTION_RIGID_ID`)
/// to its base layout and the option cards that come first.
pub(super) fn resolve(name: &str) -> Option<(&'static KeywordLayout, Vec<&'static CardLayout>)> {
    let upper = name.to_ascii_uppercase();
    if let Some(l) = table().get(&upper) {
        return Some((l, Vec::new()));
    }
    // Peel option suffixes off the end; LS-DYNA writes their cards in the order ID, MPP, TITLE.
    let mut base = upper.as_str();
    let mut opts: Vec<&str> = Vec::new();
    loop {
        let (head, opt) = base.rsplit_once('_')?;
        if !["TITLE", "ID", "MPP"].contains(&opt) {
            return None;
        }
        opts.push(opt);
        base = head;
        if let Some(l) = table().get(base) {
            let mut pre = Vec::new();
            for o in ["ID", "MPP", "TITLE"] {
                if opts.contains(&o) {
                    pre.extend(l.options.get(o)?.iter());
                }
            }
            return Some((l, pre));
        }
    }
}

/// Parse the `cards.txt` format: `==== Name KW1 KW2` then `card:` / `repeat:` / `opt X:` lines.
fn parse_table(text: &str) -> BTreeMap<String, KeywordLayout> {
    let mut out = BTreeMap::new();
    let mut cur: Option<KeywordLayout> = None;
    for line in text.lines() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        if let Some(rest) = line.strip_prefix("====") {
            if let Some(k) = cur.take() {
                out.insert(k.keyword.clone(), k);
            }
            let parts: Vec<&str> = rest.split_whitespace().collect();
            let keyword = if parts[1] == parts[2] {
                parts[1].to_string()
            } else {
                format!("{}_{}", parts[1], parts[2])
            };
            cur = Some(KeywordLayout {
                keyword,
                cards: Vec::new(),
                options: BTreeMap::new(),
            });
            continue;
        }
        let k = cur
            .as_mut()
            .expect("cards.txt: card line before any ==== header");
        let (kind, fields) = line.split_once(':').expect("cards.txt: line without ':'");
        let card = |repeat| CardLayout {
            fields: fields.split_whitespace().map(parse_field).collect(),
            repeat,
        };
        match kind.split_whitespace().collect::<Vec<_>>().as_slice() {
            ["card"] => k.cards.push(card(false)),
            ["repeat"] => k.cards.push(card(true)),
            ["opt", name] => k
                .options
                .entry((*name).to_string())
                .or_default()
                .push(card(false)),
            other => panic!("cards.txt: unknown line kind {other:?}"),
        }
    }
    if let Some(k) = cur.take() {
        out.insert(k.keyword.clone(), k);
    }
    out
}

/// `name[offset:width]=default` -> FieldLayout.
fn parse_field(tok: &str) -> FieldLayout {
    let (name, rest) = tok.split_once('[').expect("cards.txt: field without [");
    let (pos, default) = rest.split_once(']').expect("cards.txt: field without ]");
    let (off, w) = pos
        .split_once(':')
        .expect("cards.txt: field without offset:width");
    FieldLayout {
        name: name.to_ascii_lowercase(),
        offset: off.parse().expect("cards.txt: offset"),
        width: w.parse().expect("cards.txt: width"),
        default: default
            .strip_prefix('=')
            .map(|d| d.trim_matches('"').to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_card_fits_80_columns_without_overlap() {
        for k in table().values() {
            let all = k.cards.iter().chain(k.options.values().flatten());
            for c in all {
                let mut end = 0;
                for f in &c.fields {
                    assert!(f.offset >= end, "{} field {} overlaps", k.keyword, f.name);
                    end = f.offset + f.width;
                }
                assert!(end <= 80, "{} card wider than 80", k.keyword);
            }
            let reps = k.cards.iter().filter(|c| c.repeat).count();
            assert!(reps <= 1 && (reps == 0 || k.cards.last().unwrap().repeat));
        }
    }

    #[test]
    fn options_resolve_to_their_base() {
        let (l, pre) = resolve("mat_elastic_title").unwrap();
        assert_eq!(l.keyword, "MAT_ELASTIC");
        assert_eq!(pre.len(), 1);
        assert_eq!(pre[0].fields[0].name, "title");
        let (l, pre) = resolve("BOUNDARY_PRESCRIBED_MOTION_RIGID_ID").unwrap();
        assert_eq!(l.keyword, "BOUNDARY_PRESCRIBED_MOTION_RIGID");
        assert_eq!(pre[0].fields[1].name, "heading");
        assert!(resolve("MAT_NOPE").is_none());
        assert!(resolve("CONTROL_TERMINATION_TITLE").is_none());
        assert_eq!(table().len(), 65);
    }
}
