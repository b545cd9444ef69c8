//! Typed helpers for controls, loads, boundary conditions, initial conditions, damping,
//! contacts and output requests.

use serde::{Deserialize, Serialize};

use super::deck::{Deck, sanitize_text};
use super::error::KeywordError;
use super::value::Value::{self, Int, Real, Text};

fn id(v: u32) -> Value {
    Int(v.into())
}

/// `*BOUNDARY_PRESCRIBED_MOTION_RIGID`: motion of rigid part `pid`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PrescribedMotion {
    /// PID of the rigid part.
    pub pid: u32,
    /// DOF: 1/2/3 = x/y/z translation, 5/6/7 = rotations, ...
    pub dof: i32,
    /// VAD: 0 = velocity, 2 = displacement (1 = acceleration is refused for rigid parts:
    /// facts.md, "VAD=1 applies to nodes only").
    pub vad: i32,
    /// LCID: curve of the motion vs time (ms).
    pub lcid: u32,
    /// SF: curve scale factor.
    pub sf: f64,
    /// DEATH, BIRTH times in ms.
    pub death_ms: f64,
    pub birth_ms: f64,
}

/// `*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE` cards 1-3 (optional `_ID` heading).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Contact {
    /// Contact id and heading (written with the `_ID` option when `cid` > 0).
    pub cid: u32,
    pub heading: String,
    /// SURFA / SURFB ids and their types (0 = segment set, 2 = part set, 3 = part, ...).
    pub surfa: u32,
    pub surfb: u32,
    pub surfatyp: i32,
    pub surfbtyp: i32,
    /// FS, FD static and dynamic friction; DC decay coefficient (1/(mm/ms)); VDC viscous
    /// damping in percent of critical.
    pub fs: f64,
    pub fd: f64,
    pub dc: f64,
    pub vdc: f64,
    /// SFSA, SFSB penalty scale factors.
    pub sfsa: f64,
    pub sfsb: f64,
    /// SOFT option (optional card A): None = not written, Some(2) = segment-based.
    pub soft: Option<i32>,
}

impl Default for Contact {
    fn default() -> Self {
        Contact {
            cid: 0,
            heading: String::new(),
            surfa: 0,
            surfb: 0,
            surfatyp: 3,
            surfbtyp: 3,
            fs: 0.0,
            fd: 0.0,
            dc: 0.0,
            vdc: 0.0,
            sfsa: 1.0,
            sfsb: 1.0,
            soft: None,
        }
    }
}

impl Deck {
    /// `*CONTROL_TERMINATION` at `endtim_ms`.
    pub fn control_termination(&mut self, endtim_ms: f64) {
        let r = self.block("CONTROL_TERMINATION", &[&[("endtim", Real(endtim_ms))]]);
        self.record(r);
    }

    /// `*CONTROL_TIMESTEP`: initial step (0 = solver's choice), scale factor TSSFAC, and
    /// DT2MS (negative = mass scaling to keep the step at |dt2ms|), all times in ms.
    pub fn control_timestep(&mut self, dtinit_ms: f64, tssfac: f64, dt2ms_ms: f64) {
        let r = self.block(
            "CONTROL_TIMESTEP",
            &[&[
                ("dtinit", Real(dtinit_ms)),
                ("tssfac", Real(tssfac)),
                ("dt2ms", Real(dt2ms_ms)),
            ]],
        );
        self.record(r);
    }

    /// `*CONTROL_ENERGY` with hourglass, stonewall, sliding and damping energies computed
    /// (HGEN = RWEN = SLNTEN = RYLEN = 2).
    pub fn control_energy(&mut self) {
        let r = self.block(
            "CONTROL_ENERGY",
            &[&[
                ("hgen", Int(2)),
                ("rwen", Int(2)),
                ("slnten", Int(2)),
                ("rylen", Int(2)),
            ]],
        );
        self.record(r);
    }

    /// `*LOAD_BODY_X`: base acceleration along global X from curve `lcid` (mm/ms^2 vs ms)
    /// times `sf`. (LS-DYNA body loads act opposite to the given acceleration.)
    pub fn load_body_x(&mut self, lcid: u32, sf: f64) {
        self.load_body("LOAD_BODY_X", lcid, sf);
    }

    /// `*LOAD_BODY_Y`, as [`Deck::load_body_x`] along Y.
    pub fn load_body_y(&mut self, lcid: u32, sf: f64) {
        self.load_body("LOAD_BODY_Y", lcid, sf);
    }

    /// `*LOAD_BODY_Z`, as [`Deck::load_body_x`] along Z (gravity: a constant 9.81e-3 curve).
    pub fn load_body_z(&mut self, lcid: u32, sf: f64) {
        self.load_body("LOAD_BODY_Z", lcid, sf);
    }

    fn load_body(&mut self, kw: &str, lcid: u32, sf: f64) {
        let r = self.block(kw, &[&[("lcid", id(lcid)), ("sf", Real(sf))]]);
        self.record(r);
    }

    /// `*BOUNDARY_PRESCRIBED_MOTION_RIGID`; VAD = 1 (acceleration) on a rigid part is refused
    /// (recorded as an error, facts.md): prescribe the integrated velocity or use LOAD_BODY.
    pub fn boundary_prescribed_motion_rigid(&mut self, m: &PrescribedMotion) {
        if m.vad == 1 {
            self.record(Err(KeywordError::Refused {
                keyword: "BOUNDARY_PRESCRIBED_MOTION_RIGID".into(),
                field: "vad".into(),
                value: "1".into(),
                reason: "acceleration (VAD=1) applies to nodes only; give VAD=0 velocity",
            }));
            return;
        }
        let r = self.block(
            "BOUNDARY_PRESCRIBED_MOTION_RIGID",
            &[&[
                ("pid", id(m.pid)),
                ("dof", Int(m.dof.into())),
                ("vad", Int(m.vad.into())),
                ("lcid", id(m.lcid)),
                ("sf", Real(m.sf)),
                ("death", Real(m.death_ms)),
                ("birth", Real(m.birth_ms)),
            ]],
        );
        self.record(r);
    }

    /// `*BOUNDARY_SPC_SET`: node set `nsid` with the six dofs fixed where `dofs[i]` is true
    /// (x, y, z, rx, ry, rz).
    pub fn boundary_spc_set(&mut self, nsid: u32, dofs: [bool; 6]) {
        let n = ["dofx", "dofy", "dofz", "dofrx", "dofry", "dofrz"];
        let mut c: Vec<(&str, Value)> = vec![("nsid", id(nsid)), ("cid", Int(0))];
        c.extend(n.iter().zip(dofs).map(|(k, d)| (*k, Int(d.into()))));
        let r = self.block("BOUNDARY_SPC_SET", &[&c]);
        self.record(r);
    }

    /// `*INITIAL_VELOCITY_GENERATION`: translational velocity `v_mm_per_ms` of entity `id`
    /// of type `styp` (1 = part set, 2 = part, 3 = node set); `irigid` = 1 also sets rigid
    /// bodies of the set.
    pub fn initial_velocity_generation(
        &mut self,
        set: u32,
        styp: i32,
        v_mm_per_ms: [f64; 3],
        irigid: i32,
    ) {
        let r = self.block(
            "INITIAL_VELOCITY_GENERATION",
            &[
                &[
                    ("id", id(set)),
                    ("styp", Int(styp.into())),
                    ("omega", Real(0.0)),
                    ("vx", Real(v_mm_per_ms[0])),
                    ("vy", Real(v_mm_per_ms[1])),
                    ("vz", Real(v_mm_per_ms[2])),
                ],
                &[
                    ("xc", Real(0.0)),
                    ("yc", Real(0.0)),
                    ("zc", Real(0.0)),
                    ("nx", Real(0.0)),
                    ("ny", Real(0.0)),
                    ("nz", Real(0.0)),
                    ("phase", Int(0)),
                    ("irigid", Int(irigid.into())),
                ],
            ],
        );
        self.record(r);
    }

    /// `*DAMPING_GLOBAL`: mass-weighted damping `valdmp` (1/ms) or curve `lcid` (0 = none).
    pub fn damping_global(&mut self, lcid: u32, valdmp: f64) {
        let r = self.block(
            "DAMPING_GLOBAL",
            &[&[("lcid", id(lcid)), ("valdmp", Real(valdmp))]],
        );
        self.record(r);
    }

    /// `*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE` (`_ID` when `cid` > 0), cards 1-3 and
    /// optional card A (SOFT).
    pub fn contact_automatic_surface_to_surface(&mut self, c: &Contact) {
        let c1: &[(&str, Value)] = &[
            ("surfa", id(c.surfa)),
            ("surfb", id(c.surfb)),
            ("surfatyp", Int(c.surfatyp.into())),
            ("surfbtyp", Int(c.surfbtyp.into())),
        ];
        let c2: &[(&str, Value)] = &[
            ("fs", Real(c.fs)),
            ("fd", Real(c.fd)),
            ("dc", Real(c.dc)),
            ("vdc", Real(c.vdc)),
        ];
        let c3: &[(&str, Value)] = &[("sfsa", Real(c.sfsa)), ("sfsb", Real(c.sfsb))];
        let ca_vals;
        let mut cards: Vec<&[(&str, Value)]> = Vec::new();
        let idc;
        let kw = if c.cid > 0 {
            idc = [
                ("cid", id(c.cid)),
                ("heading", Text(sanitize_text(&c.heading, 70))),
            ];
            cards.push(&idc);
            "CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID"
        } else {
            "CONTACT_AUTOMATIC_SURFACE_TO_SURFACE"
        };
        cards.extend([c1, c2, c3]);
        if let Some(soft) = c.soft {
            ca_vals = [("soft", Int(soft.into()))];
            cards.push(&ca_vals);
        }
        let r = self.block(kw, &cards);
        self.record(r);
    }

    /// An ASCII output request `*DATABASE_<which>` (GLSTAT, MATSUM, RCFORC, NODOUT, SBTOUT,
    /// DEFORC, BNDOUT, JNTFORC) every `dt_ms`; `binary` 1 = ASCII file, 2 = binout, 3 = both.
    pub fn database_ascii(&mut self, which: &str, dt_ms: f64, binary: i32) {
        let kw = format!("DATABASE_{}", which.to_ascii_uppercase());
        let r = self.block(
            &kw,
            &[&[("dt", Real(dt_ms)), ("binary", Int(binary.into()))]],
        );
        self.record(r);
    }

    /// `*DATABASE_BINARY_D3PLOT` every `dt_ms`.
    pub fn database_binary_d3plot(&mut self, dt_ms: f64) {
        let r = self.block("DATABASE_BINARY_D3PLOT", &[&[("dt", Real(dt_ms))]]);
        self.record(r);
    }

    /// `*DATABASE_HISTORY_NODE`: nodes written to NODOUT, 8 per line.
    pub fn database_history_node(&mut self, nodes: &[u32]) {
        let names = ["id1", "id2", "id3", "id4", "id5", "id6", "id7", "id8"];
        let rows: Vec<Vec<(&str, Value)>> = nodes
            .chunks(8)
            .map(|c| {
                names
                    .iter()
                    .copied()
                    .zip(c.iter().map(|&v| id(v)))
                    .collect()
            })
            .collect();
        let cards: Vec<&[(&str, Value)]> = rows.iter().map(Vec::as_slice).collect();
        let r = self.block("DATABASE_HISTORY_NODE", &cards);
        self.record(r);
    }
}
