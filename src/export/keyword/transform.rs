//! `*DEFINE_TRANSFORMATION`, `*INCLUDE` and `*INCLUDE_TRANSFORM` (placing a user model, such as
//! a PIPER occupant, in the deck with id offsets and a rigid transform).

use serde::{Deserialize, Serialize};

use super::deck::Deck;
use super::value::Value::{self, Int, Real, Text};

/// One operation of `*DEFINE_TRANSFORMATION`; LS-DYNA applies them in the order given.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum TransformOp {
    /// `TRANSL dx dy dz` in mm.
    Translate([f64; 3]),
    /// `ROTATE`: about the axis direction `axis` through `point` (mm) by `angle_deg`
    /// (right-hand rule).
    Rotate {
        axis: [f64; 3],
        point: [f64; 3],
        angle_deg: f64,
    },
    /// `SCALE sx sy sz` (about the origin).
    Scale([f64; 3]),
}

/// Id offsets of `*INCLUDE_TRANSFORM` (all 0 by default).
///
/// `node` = IDNOFF, `element` = IDEOFF, `part` = IDPOFF, `material` = IDMOFF (materials and
/// EOS). `section` is written to IDROFF: in LS-DYNA section ids (with hourglass, contact and
/// all other ids not covered by a dedicated offset) shift by IDROFF, while IDSOFF shifts *SET
/// ids (LS-DYNA manual; dynars 1.1 `TransformOffsets::for_kind` agrees). For set, curve and
/// define offsets use [`IncludeTransform`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct IdOffsets {
    pub node: u32,
    pub element: u32,
    pub part: u32,
    pub material: u32,
    pub section: u32,
}

/// Every field of `*INCLUDE_TRANSFORM` (for what [`IdOffsets`] does not cover).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IncludeTransform {
    /// File name, at most 80 characters, no comma.
    pub file: String,
    /// IDNOFF, IDEOFF, IDPOFF, IDMOFF: node, element, part, material/EOS id offsets.
    pub idnoff: u32,
    pub ideoff: u32,
    pub idpoff: u32,
    pub idmoff: u32,
    /// IDSOFF: offset of *SET ids.
    pub idsoff: u32,
    /// IDFOFF: offset of curve, table and function ids.
    pub idfoff: u32,
    /// IDDOFF: offset of the other *DEFINE ids (coordinate systems, vectors, boxes, ...).
    pub iddoff: u32,
    /// IDROFF: offset of every other id (sections, hourglass, contacts, ...).
    pub idroff: u32,
    /// FCTMAS, FCTTIM, FCTLEN: unit conversion factors of the included file (1.0 = none).
    pub fctmas: f64,
    pub fcttim: f64,
    pub fctlen: f64,
    /// TRANID: the `*DEFINE_TRANSFORMATION` applied (0 = none).
    pub tranid: u32,
}

impl Default for IncludeTransform {
    fn default() -> Self {
        IncludeTransform {
            file: String::new(),
            idnoff: 0,
            ideoff: 0,
            idpoff: 0,
            idmoff: 0,
            idsoff: 0,
            idfoff: 0,
            iddoff: 0,
            idroff: 0,
            fctmas: 1.0,
            fcttim: 1.0,
            fctlen: 1.0,
            tranid: 0,
        }
    }
}

impl Deck {
    /// `*DEFINE_TRANSFORMATION` `tranid`: one `TRANSL` / `ROTATE` / `SCALE` card per op.
    pub fn define_transformation(&mut self, tranid: u32, ops: &[TransformOp]) {
        let rows: Vec<Vec<(&str, Value)>> = ops.iter().map(|op| op_card(*op)).collect();
        let head = [("tranid", Int(tranid.into()))];
        let mut cards: Vec<&[(&str, Value)]> = vec![&head];
        cards.extend(rows.iter().map(Vec::as_slice));
        let r = self.block("DEFINE_TRANSFORMATION", &cards);
        self.record(r);
    }

    /// `*INCLUDE_TRANSFORM` of `file` with id `offsets` and transformation `tranid`
    /// (unit factors 1.0).
    pub fn include_transform(&mut self, file: &str, offsets: IdOffsets, tranid: u32) {
        self.include_transform_full(&IncludeTransform {
            file: file.to_string(),
            idnoff: offsets.node,
            ideoff: offsets.element,
            idpoff: offsets.part,
            idmoff: offsets.material,
            idroff: offsets.section,
            tranid,
            ..IncludeTransform::default()
        });
    }

    /// `*INCLUDE_TRANSFORM` with every offset and factor given. All five cards are written
    /// with explicit values (a blank card would be skipped by some readers).
    pub fn include_transform_full(&mut self, t: &IncludeTransform) {
        let i = |v: u32| Int(v.into());
        let r = self.block(
            "INCLUDE_TRANSFORM",
            &[
                &[("filename", Text(t.file.clone()))],
                &[
                    ("idnoff", i(t.idnoff)),
                    ("ideoff", i(t.ideoff)),
                    ("idpoff", i(t.idpoff)),
                    ("idmoff", i(t.idmoff)),
                    ("idsoff", i(t.idsoff)),
                    ("idfoff", i(t.idfoff)),
                    ("iddoff", i(t.iddoff)),
                ],
                &[("idroff", i(t.idroff))],
                &[
                    ("fctmas", Real(t.fctmas)),
                    ("fcttim", Real(t.fcttim)),
                    ("fctlen", Real(t.fctlen)),
                    ("incout1", Int(0)),
                ],
                &[("tranid", i(t.tranid))],
            ],
        );
        self.record(r);
    }

    /// `*INCLUDE` of `file` (at most 80 characters, no comma).
    pub fn include(&mut self, file: &str) {
        let r = self.block("INCLUDE", &[&[("filename", Text(file.to_string()))]]);
        self.record(r);
    }
}

/// The option card of one transformation operation.
fn op_card(op: TransformOp) -> Vec<(&'static str, Value)> {
    let a = ["a1", "a2", "a3", "a4", "a5", "a6", "a7"];
    let (name, vals): (&str, Vec<f64>) = match op {
        TransformOp::Translate(d) => ("TRANSL", d.to_vec()),
        TransformOp::Rotate {
            axis,
            point,
            angle_deg,
        } => (
            "ROTATE",
            vec![
                axis[0], axis[1], axis[2], point[0], point[1], point[2], angle_deg,
            ],
        ),
        TransformOp::Scale(s) => ("SCALE", s.to_vec()),
    };
    let mut card = vec![("option", Text(name.to_string()))];
    card.extend(a.iter().zip(vals).map(|(k, v)| (*k, Real(v))));
    card
}
