//! Keyword fields land in their layout columns, never overflow (an error instead), and a
//! 16-column node coordinate keeps far better than 1e-6 relative precision.

use dag::export::keyword::{Deck, KeywordError, Value};

/// Columns `a..b` of a line, trimmed (an independent fixed-column reader).
fn col(line: &str, a: usize, b: usize) -> &str {
    line.get(a..b.min(line.len())).unwrap_or("").trim()
}

/// The data lines (no comments) of the block `*keyword` in `text`.
fn block_lines<'t>(text: &'t str, keyword: &str) -> Vec<&'t str> {
    let mut out = Vec::new();
    let mut inside = false;
    for l in text.lines() {
        if l.starts_with('*') {
            inside = l.trim() == format!("*{keyword}");
            continue;
        }
        if inside && !l.starts_with('$') {
            out.push(l);
        }
    }
    out
}

#[test]
fn generic_block_places_fields_by_name() {
    let mut d = Deck::new("t");
    d.block(
        "MAT_ELASTIC_TITLE",
        &[
            &[("title", Value::from("steel"))],
            &[
                ("mid", Value::Int(7)),
                ("pr", Value::Real(0.3)),
                ("ro", Value::Real(7.85e-6)),
                ("e", Value::Real(210.0)),
            ],
        ],
    )
    .unwrap();
    let text = d.finish();
    let lines = block_lines(&text, "MAT_ELASTIC_TITLE");
    assert_eq!(lines[0], "steel");
    let l = lines[1];
    assert_eq!(
        [
            col(l, 0, 10),
            col(l, 10, 20),
            col(l, 20, 30),
            col(l, 30, 40)
        ],
        ["7", "7.85e-6", "210.0", "0.3"]
    );
    // right-aligned: the last character of each number is the field's last column
    assert_eq!(&l[9..10], "7");
    assert_eq!(&l[39..40], "3");
    assert!(text.ends_with("*END\n"));
}

#[test]
fn overflow_and_bad_input_are_typed_errors() {
    let mut d = Deck::new("t");
    let big = [("eid", Value::Int(123_456_789))];
    assert!(matches!(
        d.block("ELEMENT_SOLID", &[&big]),
        Err(KeywordError::FieldOverflow { ref field, width: 8, .. }) if field == "eid"
    ));
    assert!(matches!(
        d.block("MAT_NOT_A_MATERIAL", &[]),
        Err(KeywordError::UnknownKeyword { .. })
    ));
    assert!(matches!(
        d.block("CONTROL_TERMINATION", &[&[("endtime", Value::Real(1.0))]]),
        Err(KeywordError::UnknownField { ref field, .. }) if field == "endtime"
    ));
    let one = [("endtim", Value::Real(1.0))];
    assert!(matches!(
        d.block("CONTROL_TERMINATION", &[&one, &one]),
        Err(KeywordError::TooManyCards {
            given: 2,
            max: 1,
            ..
        })
    ));
    assert!(matches!(
        d.block("SET_NODE_LIST", &[&[("solver", Value::from("A,B"))]]),
        Err(KeywordError::BadText { .. })
    ));
    assert!(matches!(
        d.block(
            "SET_NODE_LIST",
            &[&[("solver", Value::from("MUCH_TOO_LONG"))]]
        ),
        Err(KeywordError::FieldOverflow { width: 10, .. })
    ));
    assert!(matches!(
        d.block(
            "CONTROL_TERMINATION",
            &[&[("endtim", Value::Real(f64::NAN))]]
        ),
        Err(KeywordError::NonFinite { .. })
    ));
    // nothing of the refused blocks was written
    assert_eq!(d.as_str(), "*KEYWORD\n*TITLE\nt\n");

    // a typed helper records the error, marks the deck and try_finish refuses it
    d.solid(100_000_000, 1, [1; 8]);
    assert_eq!(d.errors().len(), 1);
    assert!(d.as_str().contains("$ ERROR: *ELEMENT_SOLID field 'eid'"));
    assert!(d.try_finish().is_err());
}

#[test]
fn node_coordinates_keep_1e_minus_6_relative_precision() {
    let mut s = 0x1234_5678_u64;
    let mut next = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        s
    };
    let mut d = Deck::new("precision");
    let mut written = Vec::new();
    for nid in 1..=2000u32 {
        let mut p = [0.0; 3];
        for v in &mut p {
            let r = next();
            let mantissa = (r >> 11) as f64 / (1u64 << 53) as f64; // [0, 1)
            let exp = (r % 15) as i32 - 6; // 1e-6 .. 1e8 mm
            let sign = if r & 1 == 0 { 1.0 } else { -1.0 };
            *v = sign * (1.0 + mantissa) * 10f64.powi(exp);
        }
        d.node(nid, p);
        written.push(p);
    }
    let text = d.finish();
    let lines = block_lines(&text, "NODE");
    assert_eq!(lines.len(), written.len(), "one shared *NODE block");
    for (l, p) in lines.iter().zip(&written) {
        assert!(l.len() <= 72);
        for (a, &want) in p.iter().enumerate() {
            let field = col(l, 8 + 16 * a, 24 + 16 * a);
            let got: f64 = field.parse().unwrap();
            assert!(
                ((got - want) / want).abs() < 1e-6,
                "{want} written as {field:?}"
            );
        }
    }
}
