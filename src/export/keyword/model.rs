//! Typed helpers for the mesh and model definition: nodes, elements, parts, sections,
//! materials, curves, sets, nodal rigid bodies.

use super::deck::{Deck, sanitize_text};
use super::value::Value;
use Value::{Int, Real};

/// `Int` of an unsigned id.
fn id(v: u32) -> Value {
    Int(v.into())
}

/// The keyword with `_TITLE` when a title is given, and the title card (if any).
fn titled(base: &str, title: &str) -> (String, Option<Value>) {
    let t = sanitize_text(title, 80);
    if t.is_empty() {
        (base.to_string(), None)
    } else {
        (format!("{base}_TITLE"), Some(Value::Text(t)))
    }
}

impl Deck {
    /// One `*NODE` line (nid I8, x y z E16 in mm); consecutive calls share one block.
    pub fn node(&mut self, nid: u32, xyz_mm: [f64; 3]) {
        self.append_row(
            "NODE",
            &[
                ("nid", id(nid)),
                ("x", Real(xyz_mm[0])),
                ("y", Real(xyz_mm[1])),
                ("z", Real(xyz_mm[2])),
            ],
        );
    }

    /// One 8-node `*ELEMENT_SOLID` line (one-line format); consecutive calls share a block.
    pub fn solid(&mut self, eid: u32, pid: u32, n: [u32; 8]) {
        let names = ["n1", "n2", "n3", "n4", "n5", "n6", "n7", "n8"];
        let mut v: Vec<(&str, Value)> = vec![("eid", id(eid)), ("pid", id(pid))];
        v.extend(names.iter().zip(n).map(|(k, x)| (*k, id(x))));
        self.append_row("ELEMENT_SOLID", &v);
    }

    /// One 4-node `*ELEMENT_SHELL` line (n3 = n4 for a triangle); consecutive calls share.
    pub fn shell(&mut self, eid: u32, pid: u32, n: [u32; 4]) {
        self.append_row(
            "ELEMENT_SHELL",
            &[
                ("eid", id(eid)),
                ("pid", id(pid)),
                ("n1", id(n[0])),
                ("n2", id(n[1])),
                ("n3", id(n[2])),
                ("n4", id(n[3])),
            ],
        );
    }

    /// One `*ELEMENT_MASS` line (lumped mass in kg on a node); consecutive calls share.
    pub fn element_mass(&mut self, eid: u32, nid: u32, mass_kg: f64) {
        self.append_row(
            "ELEMENT_MASS",
            &[("eid", id(eid)), ("nid", id(nid)), ("mass", Real(mass_kg))],
        );
    }

    /// `*PART`: heading card `title`, then pid, secid, mid.
    pub fn part(&mut self, pid: u32, title: &str, secid: u32, mid: u32) {
        let heading = sanitize_text(title, 80);
        let heading = if heading.is_empty() {
            format!("part {pid}")
        } else {
            heading
        };
        let r = self.block(
            "PART",
            &[
                &[("heading", Value::Text(heading))],
                &[("pid", id(pid)), ("secid", id(secid)), ("mid", id(mid))],
            ],
        );
        self.record(r);
    }

    /// `*SECTION_SOLID` with element formulation `elform` (1 = constant stress, 2 = fully
    /// integrated S/R).
    pub fn section_solid(&mut self, secid: u32, elform: i32) {
        let r = self.block(
            "SECTION_SOLID",
            &[&[("secid", id(secid)), ("elform", Int(elform.into()))]],
        );
        self.record(r);
    }

    /// `*SECTION_SHELL` with formulation `elform` and uniform thickness t1..t4 in mm.
    pub fn section_shell(&mut self, secid: u32, elform: i32, thickness_mm: f64) {
        let t = Real(thickness_mm);
        let r = self.block(
            "SECTION_SHELL",
            &[
                &[("secid", id(secid)), ("elform", Int(elform.into()))],
                &[
                    ("t1", t.clone()),
                    ("t2", t.clone()),
                    ("t3", t.clone()),
                    ("t4", t),
                ],
            ],
        );
        self.record(r);
    }

    /// `*MAT_ELASTIC` (`_TITLE` if `title` is not empty): density kg/mm^3, E in GPa, Poisson.
    pub fn mat_elastic(&mut self, mid: u32, title: &str, ro_kg_mm3: f64, e_gpa: f64, pr: f64) {
        let (kw, t) = titled("MAT_ELASTIC", title);
        let main: &[(&str, Value)] = &[
            ("mid", id(mid)),
            ("ro", Real(ro_kg_mm3)),
            ("e", Real(e_gpa)),
            ("pr", Real(pr)),
        ];
        let r = match t {
            Some(t) => self.block(&kw, &[&[("title", t)], main]),
            None => self.block(&kw, &[main]),
        };
        self.record(r);
    }

    /// `*MAT_RIGID` (all three cards; no centre-of-mass constraint: CMO = 0).
    pub fn mat_rigid(&mut self, mid: u32, title: &str, ro_kg_mm3: f64, e_gpa: f64, pr: f64) {
        let (kw, t) = titled("MAT_RIGID", title);
        let c1: &[(&str, Value)] = &[
            ("mid", id(mid)),
            ("ro", Real(ro_kg_mm3)),
            ("e", Real(e_gpa)),
            ("pr", Real(pr)),
        ];
        let c2: &[(&str, Value)] = &[("cmo", Real(0.0)), ("con1", Int(0)), ("con2", Int(0))];
        let c3: &[(&str, Value)] = &[("lco_or_a1", Real(0.0))];
        let r = match t {
            Some(t) => self.block(&kw, &[&[("title", t)], c1, c2, c3]),
            None => self.block(&kw, &[c1, c2, c3]),
        };
        self.record(r);
    }

    /// `*MAT_LOW_DENSITY_FOAM`: density kg/mm^3, E GPa, stress-strain curve `lcid`,
    /// hysteretic unloading `hu`, decay `beta_per_ms`, viscous `damp`, unloading `shape`.
    #[allow(clippy::too_many_arguments)]
    pub fn mat_low_density_foam(
        &mut self,
        mid: u32,
        title: &str,
        ro_kg_mm3: f64,
        e_gpa: f64,
        lcid: u32,
        hu: f64,
        beta_per_ms: f64,
        damp: f64,
        shape: f64,
    ) {
        let (kw, t) = titled("MAT_LOW_DENSITY_FOAM", title);
        let c1: &[(&str, Value)] = &[
            ("mid", id(mid)),
            ("ro", Real(ro_kg_mm3)),
            ("e", Real(e_gpa)),
            ("lcid", id(lcid)),
            ("hu", Real(hu)),
            ("beta", Real(beta_per_ms)),
            ("damp", Real(damp)),
        ];
        let c2: &[(&str, Value)] = &[("shape", Real(shape))];
        let r = match t {
            Some(t) => self.block(&kw, &[&[("title", t)], c1, c2]),
            None => self.block(&kw, &[c1, c2]),
        };
        self.record(r);
    }

    /// `*DEFINE_CURVE` (`_TITLE` if titled): points (abscissa, ordinate), 2E20 per line.
    pub fn define_curve(&mut self, lcid: u32, title: &str, points: &[(f64, f64)]) {
        let (kw, t) = titled("DEFINE_CURVE", title);
        let rows: Vec<Vec<(&str, Value)>> = points
            .iter()
            .map(|&(a, o)| vec![("a1", Real(a)), ("o1", Real(o))])
            .collect();
        let mut cards: Vec<&[(&str, Value)]> = Vec::with_capacity(points.len() + 2);
        let tcard;
        if let Some(t) = t {
            tcard = [("title", t)];
            cards.push(&tcard);
        }
        let head = [("lcid", id(lcid))];
        cards.push(&head);
        cards.extend(rows.iter().map(Vec::as_slice));
        let r = self.block(&kw, &cards);
        self.record(r);
    }

    /// `*SET_NODE_LIST` `sid` with the node ids, 8 per line.
    pub fn set_node_list(&mut self, sid: u32, nodes: &[u32]) {
        self.id_list("SET_NODE_LIST", "nid", sid, nodes);
    }

    /// `*SET_PART_LIST` `sid` with the part ids, 8 per line.
    pub fn set_part_list(&mut self, sid: u32, parts: &[u32]) {
        self.id_list("SET_PART_LIST", "pid", sid, parts);
    }

    fn id_list(&mut self, keyword: &str, prefix: &str, sid: u32, ids: &[u32]) {
        let names: Vec<String> = (1..=8).map(|i| format!("{prefix}{i}")).collect();
        let rows: Vec<Vec<(&str, Value)>> = ids
            .chunks(8)
            .map(|c| {
                names
                    .iter()
                    .map(String::as_str)
                    .zip(c.iter().map(|&v| id(v)))
                    .collect()
            })
            .collect();
        let head = [("sid", id(sid))];
        let mut cards: Vec<&[(&str, Value)]> = vec![&head];
        cards.extend(rows.iter().map(Vec::as_slice));
        let r = self.block(keyword, &cards);
        self.record(r);
    }

    /// `*CONSTRAINED_NODAL_RIGID_BODY` part `pid` made of node set `nsid`.
    pub fn constrained_nodal_rigid_body(&mut self, pid: u32, nsid: u32) {
        let r = self.block(
            "CONSTRAINED_NODAL_RIGID_BODY",
            &[&[("pid", id(pid)), ("nsid", id(nsid))]],
        );
        self.record(r);
    }
}
