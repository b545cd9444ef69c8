//! Typed helpers for the seatbelt family: material, section, 1D belt elements, sliprings,
//! retractors.

use serde::{Deserialize, Serialize};

use super::deck::{Deck, sanitize_text};
use super::value::Value::{self, Int, Real};

fn id(v: u32) -> Value {
    Int(v.into())
}

/// `*MAT_SEATBELT` card 1 (1D belt elements).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MatSeatbelt {
    /// MID.
    pub mid: u32,
    /// MPUL: mass per unit length, kg/mm.
    pub mpul_kg_per_mm: f64,
    /// LLCID: loading curve, force (kN) vs engineering strain.
    pub llcid: u32,
    /// ULCID: unloading curve, force (kN) vs engineering strain.
    pub ulcid: u32,
    /// LMIN: minimum element length next to sliprings / retractors, mm.
    pub lmin_mm: f64,
}

/// `*ELEMENT_SEATBELT_SLIPRING`, both cards.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Slipring {
    /// SBSRID: slipring id (shares the element id space in some readers: keep it distinct).
    pub sbsrid: u32,
    /// SBID1, SBID2: the belt elements on either side.
    pub sbid1: u32,
    pub sbid2: u32,
    /// FC: Coulomb friction coefficient.
    pub fc: f64,
    /// SBRNID: the slipring node.
    pub sbrnid: u32,
    /// LTIME: time after which the slipring locks, ms (1e20 = never).
    pub ltime_ms: f64,
    /// FCS: static friction coefficient.
    pub fcs: f64,
    /// DIRECT: 12 = belt slips only from SBID1 to SBID2, 21 = the reverse, 0 = both ways.
    pub direct: i32,
}

/// `*ELEMENT_SEATBELT_RETRACTOR`, both cards.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Retractor {
    /// SBRID: retractor id (keep distinct from element ids).
    pub sbrid: u32,
    /// SBRNID: the retractor node.
    pub sbrnid: u32,
    /// SBID: the belt element attached.
    pub sbid: u32,
    /// SID1..SID4: locking sensors (0 = none).
    pub sensors: [u32; 4],
    /// TDEL: delay after a sensor triggers before locking, ms.
    pub tdel_ms: f64,
    /// PULL: webbing pulled out before locking, mm.
    pub pull_mm: f64,
    /// LLCID: loading curve, pull-out (mm) vs force (kN).
    pub llcid: u32,
    /// ULCID: unloading curve, pull-out (mm) vs force (kN).
    pub ulcid: u32,
    /// LFED: fed length, mm.
    pub lfed_mm: f64,
}

impl Deck {
    /// `*MAT_SEATBELT` (`_TITLE` if titled); area, shell and failure fields stay default.
    pub fn mat_seatbelt(&mut self, title: &str, m: &MatSeatbelt) {
        let c1: &[(&str, Value)] = &[
            ("mid", id(m.mid)),
            ("mpul", Real(m.mpul_kg_per_mm)),
            ("llcid", id(m.llcid)),
            ("ulcid", id(m.ulcid)),
            ("lmin", Real(m.lmin_mm)),
        ];
        let t = sanitize_text(title, 80);
        let r = if t.is_empty() {
            self.block("MAT_SEATBELT", &[c1])
        } else {
            self.block("MAT_SEATBELT_TITLE", &[&[("title", Value::Text(t))], c1])
        };
        self.record(r);
    }

    /// `*SECTION_SEATBELT` `secid` (1D belt: area and shell thickness left default).
    pub fn section_seatbelt(&mut self, secid: u32) {
        let r = self.block("SECTION_SEATBELT", &[&[("secid", id(secid))]]);
        self.record(r);
    }

    /// One 1D `*ELEMENT_SEATBELT` (n1 -> n2, retractor `sbrid` or 0, initial slack length
    /// `slen_mm`), one block per element (the safest form for picky readers, facts.md).
    pub fn seatbelt(&mut self, eid: u32, pid: u32, n: [u32; 2], sbrid: u32, slen_mm: f64) {
        let r = self.block(
            "ELEMENT_SEATBELT",
            &[&[
                ("eid", id(eid)),
                ("pid", id(pid)),
                ("n1", id(n[0])),
                ("n2", id(n[1])),
                ("sbrid", id(sbrid)),
                ("slen", Real(slen_mm)),
            ]],
        );
        self.record(r);
    }

    /// One `*ELEMENT_SEATBELT_SLIPRING` block with both of its cards (facts.md).
    pub fn slipring(&mut self, s: &Slipring) {
        let r = self.block(
            "ELEMENT_SEATBELT_SLIPRING",
            &[
                &[
                    ("sbsrid", id(s.sbsrid)),
                    ("sbid1", id(s.sbid1)),
                    ("sbid2", id(s.sbid2)),
                    ("fc", Real(s.fc)),
                    ("sbrnid", id(s.sbrnid)),
                    ("ltime", Real(s.ltime_ms)),
                    ("fcs", Real(s.fcs)),
                ],
                &[
                    ("direct", Int(s.direct.into())),
                    ("lcnffd", Int(0)),
                    ("lcnffs", Int(0)),
                ],
            ],
        );
        self.record(r);
    }

    /// One `*ELEMENT_SEATBELT_RETRACTOR` block, both cards.
    pub fn retractor(&mut self, t: &Retractor) {
        let r = self.block(
            "ELEMENT_SEATBELT_RETRACTOR",
            &[
                &[
                    ("sbrid", id(t.sbrid)),
                    ("sbrnid", id(t.sbrnid)),
                    ("sbid", id(t.sbid)),
                    ("sid1", id(t.sensors[0])),
                    ("sid2", id(t.sensors[1])),
                    ("sid3", id(t.sensors[2])),
                    ("sid4", id(t.sensors[3])),
                ],
                &[
                    ("tdel", Real(t.tdel_ms)),
                    ("pull", Real(t.pull_mm)),
                    ("llcid", id(t.llcid)),
                    ("ulcid", id(t.ulcid)),
                    ("lfed", Real(t.lfed_mm)),
                ],
            ],
        );
        self.record(r);
    }
}
