//! `*DEFINE_TRANSFORMATION` and `*INCLUDE_TRANSFORM` card fields read back to the values given:
//! the offsets by dynars (it applies them to the included ids), the transformation cards by
//! a fixed-column reader.

use dag::export::keyword::{Deck, IdOffsets, TransformOp};
use dynars::deck::parse_deck;

fn data_lines<'t>(text: &'t str, keyword: &str) -> Vec<&'t str> {
    let mut out = Vec::new();
    let mut inside = false;
    for l in text.lines() {
        if l.starts_with('*') {
            inside = l.trim() == format!("*{keyword}");
        } else if inside && !l.starts_with('$') {
            out.push(l);
        }
    }
    out
}

fn f(line: &str, i: usize) -> f64 {
    line[10 * i..(10 * i + 10).min(line.len())]
        .trim()
        .parse()
        .unwrap()
}

#[test]
fn transformation_and_include_transform_fields_read_back() {
    let ops = [
        TransformOp::Translate([-12.5, 0.0, 250.0]),
        TransformOp::Rotate {
            axis: [0.0, 1.0, 0.0],
            point: [100.0, 0.0, 50.5],
            angle_deg: -17.25,
        },
        TransformOp::Scale([1.0, 1.0, 0.95]),
    ];
    let mut d = Deck::new("placement");
    d.define_transformation(42, &ops);
    d.include_transform(
        "piper.k",
        IdOffsets {
            node: 1_000_000,
            element: 2_000_000,
            part: 500,
            material: 300,
            section: 700,
        },
        42,
    );
    let text = d.try_finish().unwrap();

    let tr = data_lines(&text, "DEFINE_TRANSFORMATION");
    assert_eq!(tr.len(), 4);
    assert_eq!(tr[0].trim().parse::<u32>().unwrap(), 42);
    assert_eq!(&tr[1][..10].trim(), &"TRANSL");
    assert_eq!([f(tr[1], 1), f(tr[1], 2), f(tr[1], 3)], [-12.5, 0.0, 250.0]);
    assert_eq!(&tr[2][..10].trim(), &"ROTATE");
    let rot: Vec<f64> = (1..=7).map(|i| f(tr[2], i)).collect();
    assert_eq!(rot, [0.0, 1.0, 0.0, 100.0, 0.0, 50.5, -17.25]);
    assert_eq!(&tr[3][..10].trim(), &"SCALE");
    assert_eq!(f(tr[3], 3), 0.95);

    let inc = data_lines(&text, "INCLUDE_TRANSFORM");
    assert_eq!(inc.len(), 5, "all five cards, none blank");
    assert_eq!(inc[0], "piper.k");
    let offs: Vec<i64> = (0..7).map(|i| f(inc[1], i) as i64).collect();
    assert_eq!(offs, [1_000_000, 2_000_000, 500, 300, 0, 0, 0]);
    assert_eq!(f(inc[2], 0), 700.0, "section offset goes to IDROFF");
    assert_eq!(f(inc[4], 0), 42.0);

    // dynars: the included part 1 / material 1 / node 1 appear at their offset ids
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("main.k"), &text).unwrap();
    std::fs::write(
        dir.path().join("piper.k"),
        "*KEYWORD\n*MAT_ELASTIC\n         1     1e-6       1.0       0.3\n*PART\nhead\n         1         1         1\n*END\n",
    )
    .unwrap();
    let deck = parse_deck(&dir.path().join("main.k")).unwrap();
    let part = deck.part(501).expect("part at IDPOFF + 1");
    assert_eq!(part.material().unwrap().id(), Some(301));
    let t = part.transform().unwrap();
    assert_eq!(
        (t.idnoff, t.ideoff, t.idpoff, t.idmoff, t.idsoff, t.idroff),
        (1_000_000, 2_000_000, 500, 300, 0, 700)
    );
    let kw = deck.keywords("DEFINE_TRANSFORMATION").next().unwrap();
    assert_eq!(kw.id(), Some(42));
}
