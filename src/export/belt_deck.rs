//! Exchange files of pipeline step 5, belt routing: the routed belt as LS-DYNA keyword cards
//! (1D seatbelt elements, sliprings, the retractor, the anchor constraints) and as a legacy
//! VTK grid, for users who run the crash themselves.
//!
//! Unlike the rest of `export` this module knows the domain (the scene's [`Routed`], the
//! bench's [`Retractor`]): it is the routing step's exporter, built on the generic writers.
//!
//! # The belt mesh
//!
//! [`belt_mesh`] lays the belt out once for both files: node 0 is the first point (the
//! outboard lap anchor); each span contributes its interior path nodes and then its end
//! point, so consecutive spans share the slipring node between them. Element `i` joins nodes
//! `i` and `i + 1`; a span of `n` path points gives `n - 1` elements. Each element's
//! unstretched length is the span's `webbing_mm` split in proportion to the element chords
//! (as the embedded solver's post-processing does, `sim::Belt::smooth`).
//!
//! # Initial state in LS-DYNA (pretension and slack)
//!
//! LS-DYNA takes a seatbelt element's unstretched length from its node coordinates, plus the
//! element card's SLEN ("initial slack length", LS-DYNA keyword manual). So:
//! - a span whose webbing is longer than its path (slack) gets SLEN = unstretched - chord on
//!   each element: it carries no force until the slack is taken up, as in the routed state;
//! - a span whose path is longer than its webbing (taut, stretched by its tension) starts
//!   stress-free with SLEN = 0: the stretch (a `$` comment line per span gives it, e.g.
//!   0.014 kN / 142.9 kN = 0.01 % for the 14 N spool tension) is lost and the retractor's
//!   spool tension restores the pretension in the first steps. A user who needs the tension
//!   at time zero prestresses the belt in a pre-simulation (or a negative SLEN if their
//!   LS-DYNA version reads it as prestretch; not written here, the sign is not documented
//!   in the card reference).
//!
//! # Ids and what a user must connect
//!
//! [`BeltIds`] holds every id; the defaults (7 000 001+ nodes and elements, parts 700+) are
//! clear of the booster deck (booster and bench parts 8xx / 9xx, nodes and elements
//! 8 000 001+ / 9 000 001+) and of the settling deck (98xxxxx). Points held by the bench
//! (lap anchor, D-ring, retractor, the buckle strap's root) are fixed in space with
//! `*BOUNDARY_SPC_NODE` (the bench does not move in the sled frame). Points held by the
//! booster (rigid guides, the root of a guide's strap) are tied to
//! [`BeltIds::booster_rigid_part`] with `*CONSTRAINED_EXTRA_NODES_NODE` when it is given (a
//! *rigid* part of the booster deck: a high-stiffness booster's guide cover part, a guide's
//! `Attachment::RigidPart`); when it is not (the standalone [`belt_deck`]), they are fixed in
//! space too and each such card is marked by a `$ USER:` comment: connect them to the
//! booster (a rigid part id, or the booster nodes around the guide in a
//! `*CONSTRAINED_NODAL_RIGID_BODY` for a foam booster) before a crash run. A point on a strap
//! hangs on a strap element (part [`BeltIds::strap_part`], the webbing's material) from a
//! node at its strap base; the buckle (SR3) strap's root is the inboard lap anchor on the
//! bench, every other strap's root is on the booster (scene::route builds them so; `Routed`
//! does not record the holder of a strap base).

use crate::booster::Retractor;
use crate::export::keyword::{self, Deck, KeywordError, MatSeatbelt, Slipring, Value};
use crate::export::vtk::{VtkError, VtkGrid};
use crate::scene::{CrashSettings, RouteSettings, Routed};
use crate::sim::WebbingLaw;
use Value::{Int, Real};

/// The webbing the belt cards describe: its law, mass, element length and section.
#[derive(Debug, Clone, PartialEq)]
pub struct Webbing {
    /// Loading stiffness EA (kN per unit strain).
    pub ea_kn: f64,
    /// Unloading stiffness over EA (1: elastic; see `sim::BeltParams::backbone`).
    pub unloading_ratio: f64,
    pub mass_kg_per_mm: f64,
    /// Target element length (mm), for LMIN.
    pub element_length_mm: f64,
    pub width_mm: f64,
    pub thickness_mm: f64,
}

impl From<&RouteSettings> for Webbing {
    /// The routing's elastic webbing.
    fn from(s: &RouteSettings) -> Self {
        Self {
            ea_kn: s.webbing_ea_kn,
            unloading_ratio: 1.0,
            mass_kg_per_mm: s.webbing_mass_kg_per_mm,
            element_length_mm: s.element_length_mm,
            width_mm: s.webbing_width_mm,
            thickness_mm: s.webbing_thickness_mm,
        }
    }
}

impl From<&CrashSettings> for Webbing {
    /// The crash's hysteretic webbing.
    fn from(s: &CrashSettings) -> Self {
        Self {
            ea_kn: s.webbing_ea_kn,
            unloading_ratio: s.webbing_unloading_ratio,
            mass_kg_per_mm: s.webbing_mass_kg_per_mm,
            element_length_mm: s.element_length_mm,
            width_mm: s.webbing_width_mm,
            thickness_mm: s.webbing_thickness_mm,
        }
    }
}

/// Strain of the first non-zero point of a hysteretic webbing's loading curve: LS-DYNA
/// takes that point's load as the yield below which the webbing unloads along its loading
/// curve, so it sits low and hysteresis acts from there. estimate: 0.1 % (0.14 kN at the
/// default EA), far under the kilonewtons a crash loads the belt to.
pub const YIELD_STRAIN: f64 = 0.001;

/// Engineering strain up to which the webbing load curve is written: 20 %, beyond any strain
/// the belt reaches (the default EA stretches 7 % at 10 kN). LS-DYNA extrapolates a curve
/// with its last slope, so a linear law is exact beyond it too.
pub const CURVE_MAX_STRAIN: f64 = 0.2;

/// LMIN, the shortest an element next to a slipring or the retractor may become, as a
/// fraction of the target element length. estimate: a quarter of the 12 mm elements (3 mm)
/// traps little webbing at a ring yet keeps the element's own time step reasonable.
pub const LMIN_FRACTION: f64 = 0.25;

/// Stiffness of the locked retractor (kN per mm of pull-out after locking). estimate: the
/// paper's retractor simply locks; 1 kN/mm is a stiff spool (10 mm film-spool pull-out at
/// 10 kN, the low end of production retractors), soft enough not to set the time step.
pub const LOCKED_RETRACTOR_KN_PER_MM: f64 = 1.0;

/// Pull-out (mm) up to which the locked retractor curve is written (then extrapolated).
pub const LOCKED_CURVE_PULLOUT_MM: f64 = 50.0;

/// Every id the belt cards use. Defaults well away from the booster and bench decks (module
/// doc).
#[derive(Debug, Clone, PartialEq)]
pub struct BeltIds {
    /// First node id; belt nodes are consecutive from here, then the strap base nodes.
    pub first_node: u32,
    /// First element id; belt elements are consecutive from here, then the strap elements.
    pub first_element: u32,
    /// Part of the belt webbing.
    pub part: u32,
    /// Part of the strap elements (buckle stalk, guide straps).
    pub strap_part: u32,
    /// `*SECTION_SEATBELT` id.
    pub section: u32,
    /// `*MAT_SEATBELT` id.
    pub material: u32,
    /// First curve id: webbing load curve, then retractor curve.
    pub first_curve: u32,
    /// First slipring id (SBSRID), consecutive along the belt. Distinct from element ids
    /// (some readers share the spaces).
    pub first_slipring: u32,
    /// Retractor id (SBRID).
    pub retractor: u32,
    /// Id of the `*ELEMENT_SEATBELT_SENSOR` that starts the retractor's locking sequence.
    pub sensor: u32,
    /// A rigid part of the booster deck to tie booster-held points to
    /// (`*CONSTRAINED_EXTRA_NODES_NODE`); `None`: fixed in space, marked `$ USER:`.
    pub booster_rigid_part: Option<u32>,
}

impl Default for BeltIds {
    fn default() -> Self {
        BeltIds {
            first_node: 7_000_001,
            first_element: 7_000_001,
            part: 700,
            strap_part: 701,
            section: 700,
            material: 700,
            first_curve: 700,
            first_slipring: 7_100_001,
            retractor: 7_200_001,
            sensor: 7_300_001,
            booster_rigid_part: None,
        }
    }
}

/// Why the belt could not be exported.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BeltExportError {
    /// The routed belt is not a chain the exporter can mesh (the message says why).
    #[error("routed belt: {0}")]
    Inconsistent(String),
    /// The keyword writer refused a field.
    #[error("belt deck: {0}")]
    Keyword(#[from] KeywordError),
    /// The VTK writer refused the grid.
    #[error("belt vtk: {0}")]
    Vtk(#[from] VtkError),
}

/// One 2-node belt element of [`BeltMesh`].
#[derive(Debug, Clone, PartialEq)]
pub struct BeltElement {
    /// Index of its span in `Routed::spans`.
    pub span: usize,
    /// Indices of its nodes in [`BeltMesh::nodes_mm`], along the belt.
    pub nodes: [usize; 2],
    /// Chord between its nodes (mm).
    pub length_mm: f64,
    /// Its share of the span's unstretched webbing (mm).
    pub unstretched_mm: f64,
}

/// The belt as nodes and elements (module doc, "The belt mesh").
#[derive(Debug, Clone, PartialEq)]
pub struct BeltMesh {
    /// Node positions (mm), along the belt from the first point to the retractor.
    pub nodes_mm: Vec<[f64; 3]>,
    /// Node index of each of `Routed::points`.
    pub point_nodes: Vec<usize>,
    /// Elements, along the belt.
    pub elements: Vec<BeltElement>,
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// Lays the routed belt out as nodes and elements. Refuses a belt that is not a chain of
/// spans between consecutive points, a span of fewer than 2 path points or with a
/// zero-length element, a non-finite position, or a non-positive webbing length.
pub fn belt_mesh(routed: &Routed) -> Result<BeltMesh, BeltExportError> {
    let bad = |m: String| Err(BeltExportError::Inconsistent(m));
    let (pts, spans) = (&routed.points, &routed.spans);
    if pts.len() < 2 || spans.len() + 1 != pts.len() {
        return bad(format!(
            "{} points need {} spans, got {}",
            pts.len(),
            pts.len().saturating_sub(1),
            spans.len()
        ));
    }
    let mut nodes_mm = vec![pts[0].position_mm];
    let mut point_nodes = vec![0];
    let mut elements = Vec::new();
    for (k, sp) in spans.iter().enumerate() {
        if sp.from != pts[k].name || sp.to != pts[k + 1].name {
            return bad(format!(
                "span {k} runs {} -> {}, expected {} -> {}",
                sp.from,
                sp.to,
                pts[k].name,
                pts[k + 1].name
            ));
        }
        if sp.path_mm.len() < 2 {
            return bad(format!("span {k} has {} path points", sp.path_mm.len()));
        }
        if !(sp.webbing_mm.is_finite() && sp.webbing_mm > 0.0) {
            return bad(format!("span {k} webbing {} mm", sp.webbing_mm));
        }
        // the span's own end points are the shared point nodes
        let mut chain: Vec<[f64; 3]> = vec![pts[k].position_mm];
        chain.extend_from_slice(&sp.path_mm[1..sp.path_mm.len() - 1]);
        chain.push(pts[k + 1].position_mm);
        if chain.iter().flatten().any(|v| !v.is_finite()) {
            return bad(format!("span {k} has a non-finite position"));
        }
        let chords: Vec<f64> = chain.windows(2).map(|w| dist(w[0], w[1])).collect();
        if let Some(i) = chords.iter().position(|&c| c < 1e-6) {
            return bad(format!("span {k} element {i} has zero length"));
        }
        let path: f64 = chords.iter().sum();
        let first = nodes_mm.len() - 1;
        nodes_mm.extend_from_slice(&chain[1..]);
        for (i, &c) in chords.iter().enumerate() {
            elements.push(BeltElement {
                span: k,
                nodes: [first + i, first + i + 1],
                length_mm: c,
                unstretched_mm: c * sp.webbing_mm / path,
            });
        }
        point_nodes.push(nodes_mm.len() - 1);
    }
    Ok(BeltMesh {
        nodes_mm,
        point_nodes,
        elements,
    })
}

/// What holds a node: fixed in space, or tied to the booster.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Holder {
    Bench,
    Booster,
}

fn spc_row(nid: u32) -> Vec<(&'static str, Value)> {
    vec![
        ("nid", Int(nid.into())),
        ("cid", Int(0)),
        ("dofx", Int(1)),
        ("dofy", Int(1)),
        ("dofz", Int(1)),
        ("dofrx", Int(0)),
        ("dofry", Int(0)),
        ("dofrz", Int(0)),
    ]
}

/// Writes the routed belt's cards into `deck` (module doc): webbing curve, `*MAT_SEATBELT`,
/// `*SECTION_SEATBELT`, the belt and strap `*PART`s, `*NODE`s, one `*ELEMENT_SEATBELT` block
/// per element, one `*ELEMENT_SEATBELT_SLIPRING` block (both cards) per slipring point, the
/// retractor with its locking sensor and curve, and the anchor constraints.
///
/// `w` gives the webbing (EA and its unloading ratio, mass per length, width and thickness
/// for contact, the target element length for LMIN); `retractor` the spool force and the
/// lock payout.
///
/// Fields set (blank fields take LS-DYNA's defaults):
/// - `*DEFINE_CURVE` (webbing): load (kN) against engineering strain, `(0, 0)` and
///   `(CURVE_MAX_STRAIN, EA * CURVE_MAX_STRAIN)` of the linear law `w.ea_kn`, with a first
///   point at [`YIELD_STRAIN`] when the webbing is hysteretic;
/// - `*DEFINE_CURVE` (unloading, hysteretic webbing only): `(0, 0)` and
///   `(CURVE_MAX_STRAIN / k, EA * CURVE_MAX_STRAIN)`, `k = w.unloading_ratio` times steeper
///   (LS-DYNA shifts it along the strain to the largest load reached, as the embedded law);
/// - `*MAT_SEATBELT`: MPUL = `w.mass_kg_per_mm`, LLCID = the loading curve, ULCID = the
///   unloading curve (the loading one for elastic webbing: below the curve's first non-zero
///   point LS-DYNA unloads along it), LMIN = [`LMIN_FRACTION`] x `w.element_length_mm`;
/// - `*SECTION_SEATBELT`: AREA = width x thickness, THICK = thickness (used by contact only);
/// - `*ELEMENT_SEATBELT`: SBRID 0 on every element (the retractor names its element itself),
///   SLEN = the element's slack (module doc, "Initial state");
/// - `*ELEMENT_SEATBELT_SLIPRING`: SBID1 = the element ending at the ring node, SBID2 = the one
///   starting at it, SBRNID = the ring node, FC = FCS = the point's friction (the embedded
///   model has one coefficient), LTIME = 1e20 ms (never locks); card 2: DIRECT = 0 (slips
///   both ways), LCNFFD = LCNFFS = 0 (no normal-force-dependent friction), K, FUNCID, DC blank;
/// - `*ELEMENT_SEATBELT_SENSOR`: SBSTYP = 3 (time), SBSFL = 0 (active), TIME = 0 ms;
/// - `*ELEMENT_SEATBELT_RETRACTOR`: SBRNID = the retractor node, SBID = the last belt element,
///   SID1 = the sensor, TDEL = 0, PULL = `retractor.lock_payout_mm` (50.8 mm), LLCID = ULCID =
///   the retractor curve, LFED = 0 (default). Unlocked, LS-DYNA's retractor holds the force of
///   the loading curve's first point (keyword manual remarks): the curve starts at
///   `(0, retractor.force_kn)` (14 N) and rises by [`LOCKED_RETRACTOR_KN_PER_MM`] to
///   [`LOCKED_CURVE_PULLOUT_MM`];
/// - `*BOUNDARY_SPC_NODE`: DOFX = DOFY = DOFZ = 1, rotations free (a belt node carries no
///   moment); `*CONSTRAINED_EXTRA_NODES_NODE`: PID = [`BeltIds::booster_rigid_part`].
pub fn belt_cards(
    deck: &mut Deck,
    routed: &Routed,
    w: &Webbing,
    retractor: &Retractor,
    ids: &BeltIds,
) -> Result<(), BeltExportError> {
    let mesh = belt_mesh(routed)?;
    let errors_before = deck.errors().len();
    let pts = &routed.points;
    let last = pts.len() - 1;
    if pts[last].kind != "retractor" {
        return Err(BeltExportError::Inconsistent(format!(
            "the last point {} is a {}, not the retractor",
            pts[last].name, pts[last].kind
        )));
    }
    let nid = |i: usize| ids.first_node + i as u32;
    let eid = |i: usize| ids.first_element + i as u32;
    let (load_curve, retractor_curve) = (ids.first_curve, ids.first_curve + 1);
    let hysteretic = w.unloading_ratio > 1.0;
    let unload_curve = if hysteretic {
        ids.first_curve + 2
    } else {
        load_curve
    };

    deck.comment(&format!(
        "routed belt (pipeline step 5): {} points, {} spans, {} elements,\n\
         webbing {:.1} mm; pretension at the retractor {:.4} kN;\n\
         retractor payout over the routing {:.1} mm. Units mm, ms, kg, kN.",
        pts.len(),
        routed.spans.len(),
        mesh.elements.len(),
        routed.webbing_mm,
        routed.pretension_kn,
        routed.retractor_payout_mm
    ));

    // -- material, section, parts
    let law = WebbingLaw::Linear { ea_kn: w.ea_kn };
    let mut pts_curve: Vec<(f64, f64)> = law
        .points(CURVE_MAX_STRAIN)
        .iter()
        .map(|p| (p[0], p[1]))
        .collect();
    if hysteretic {
        pts_curve.insert(1, (YIELD_STRAIN, w.ea_kn * YIELD_STRAIN));
        deck.comment(&format!(
            "webbing load (kN) vs engineering strain: linear, EA = {:.3} kN to {}\n\
             strain, yield at its first point ({} strain); it unloads along the\n\
             next curve, {} times steeper, shifted to the largest load reached",
            w.ea_kn, CURVE_MAX_STRAIN, YIELD_STRAIN, w.unloading_ratio
        ));
    } else {
        deck.comment(&format!(
            "webbing load (kN) vs engineering strain: linear, EA = {:.3} kN\n\
             to {} strain; the same curve unloads (elastic: no\n\
             point below it is taken as yield)",
            w.ea_kn, CURVE_MAX_STRAIN
        ));
    }
    deck.define_curve(load_curve, "webbing load (kN) vs strain", &pts_curve);
    if hysteretic {
        let top = w.ea_kn * CURVE_MAX_STRAIN;
        deck.define_curve(
            unload_curve,
            "webbing unloading (kN) vs strain",
            &[(0.0, 0.0), (CURVE_MAX_STRAIN / w.unloading_ratio, top)],
        );
    }
    let lmin = LMIN_FRACTION * w.element_length_mm;
    deck.comment(&format!(
        "MPUL: webbing mass per length (kg/mm); LMIN = {LMIN_FRACTION} x the\n\
         {} mm target element length",
        w.element_length_mm
    ));
    deck.mat_seatbelt(
        "belt webbing",
        &MatSeatbelt {
            mid: ids.material,
            mpul_kg_per_mm: w.mass_kg_per_mm,
            llcid: load_curve,
            ulcid: unload_curve,
            lmin_mm: lmin,
        },
    );
    deck.comment("contact area (width x thickness, mm^2) and thickness (mm) of the webbing");
    deck.block(
        "SECTION_SEATBELT",
        &[&[
            ("secid", Int(ids.section.into())),
            ("area", Real(w.width_mm * w.thickness_mm)),
            ("thick", Real(w.thickness_mm)),
        ]],
    )?;
    deck.part(ids.part, "belt webbing", ids.section, ids.material);
    let straps: Vec<usize> = (0..pts.len())
        .filter(|&i| pts[i].held_by == "strap")
        .collect();
    if !straps.is_empty() {
        deck.part(
            ids.strap_part,
            "belt straps (buckle stalk; guide straps)",
            ids.section,
            ids.material,
        );
    }

    // -- nodes: the belt, then one strap base node per strap point
    for (i, p) in mesh.nodes_mm.iter().enumerate() {
        deck.node(nid(i), *p);
    }
    let mut strap_bases = Vec::new();
    for (j, &i) in straps.iter().enumerate() {
        let p = &pts[i];
        let base = p.base_mm.ok_or_else(|| {
            BeltExportError::Inconsistent(format!("{} is on a strap without a base", p.name))
        })?;
        if base.iter().any(|v| !v.is_finite()) {
            return Err(BeltExportError::Inconsistent(format!(
                "{} strap base is not finite",
                p.name
            )));
        }
        let n = nid(mesh.nodes_mm.len() + j);
        deck.node(n, base);
        strap_bases.push((i, n, base));
    }

    // -- belt elements, one block each (facts.md)
    for (k, sp) in routed.spans.iter().enumerate() {
        let els: Vec<(usize, &BeltElement)> = mesh
            .elements
            .iter()
            .enumerate()
            .filter(|(_, e)| e.span == k)
            .collect();
        let path: f64 = els.iter().map(|(_, e)| e.length_mm).sum();
        let d = path - sp.webbing_mm;
        let state = if d >= 0.0 {
            format!("stretched by {d:.4} mm, starts stress-free (SLEN 0)")
        } else {
            format!("slack by {:.4} mm, carried by SLEN", -d)
        };
        deck.comment(&format!(
            "span {k} {} -> {}: {} elements, mean tension {:.4} kN,\n  \
             path {path:.4} mm, webbing {:.4} mm:\n  {state}",
            sp.from,
            sp.to,
            els.len(),
            sp.tension_kn,
            sp.webbing_mm
        ));
        for &(i, e) in &els {
            let slen = (e.unstretched_mm - e.length_mm).max(0.0);
            deck.seatbelt(
                eid(i),
                ids.part,
                [nid(e.nodes[0]), nid(e.nodes[1])],
                0,
                slen,
            );
        }
    }
    // strap elements: base -> ring, unstretched length = the strap's
    let n_el = mesh.elements.len();
    for (j, &(i, base_nid, base)) in strap_bases.iter().enumerate() {
        let p = &pts[i];
        let chord = dist(base, p.position_mm);
        let strap = p.strap_mm.unwrap_or(chord);
        deck.comment(&format!(
            "strap of {}: {strap:.3} mm from its base, chord {chord:.3} mm",
            p.name
        ));
        deck.seatbelt(
            eid(n_el + j),
            ids.strap_part,
            [base_nid, nid(mesh.point_nodes[i])],
            0,
            (strap - chord).max(0.0),
        );
    }

    // -- sliprings: element 1 ends at the ring, element 2 starts at it
    let mut sbsrid = ids.first_slipring;
    for (i, p) in pts.iter().enumerate() {
        if p.kind != "slipring" {
            continue;
        }
        let node = mesh.point_nodes[i];
        let before = mesh.elements.iter().position(|e| e.nodes[1] == node);
        let after = mesh.elements.iter().position(|e| e.nodes[0] == node);
        let (Some(a), Some(b)) = (before, after) else {
            return Err(BeltExportError::Inconsistent(format!(
                "slipring {} is not between two elements",
                p.name
            )));
        };
        deck.comment(&format!(
            "slipring {} (held by {}): FC = FCS = {}, wrap {:.1} deg",
            p.name, p.held_by, p.friction, p.wrap_deg
        ));
        deck.slipring(&Slipring {
            sbsrid,
            sbid1: eid(a),
            sbid2: eid(b),
            fc: p.friction,
            sbrnid: nid(node),
            ltime_ms: 1e20,
            fcs: p.friction,
            direct: 0,
        });
        sbsrid += 1;
    }

    // -- retractor
    let f0 = retractor.force_kn;
    let lock = retractor.lock_payout_mm;
    deck.comment(&format!(
        "retractor: unlocked it holds the first force of LLCID, {f0} kN (the\n\
         spool); a time sensor fires at 0 ms, TDEL = 0, so it locks after\n\
         PULL = {lock} mm of pull-out; locked: {LOCKED_RETRACTOR_KN_PER_MM} kN/mm of further \
         pull-out\n\
         (estimate), unloading on the same curve"
    ));
    let locked = f0 + LOCKED_RETRACTOR_KN_PER_MM * LOCKED_CURVE_PULLOUT_MM;
    deck.define_curve(
        retractor_curve,
        "retractor force (kN) vs pull-out (mm)",
        &[(0.0, f0), (LOCKED_CURVE_PULLOUT_MM, locked)],
    );
    deck.block(
        "ELEMENT_SEATBELT_SENSOR",
        &[
            &[
                ("sbsid", Int(ids.sensor.into())),
                ("sbstyp", Int(3)),
                ("sbsfl", Int(0)),
            ],
            &[("time", Real(0.0))],
        ],
    )?;
    deck.retractor(&keyword::Retractor {
        sbrid: ids.retractor,
        sbrnid: nid(mesh.point_nodes[last]),
        sbid: eid(n_el - 1),
        sensors: [ids.sensor, 0, 0, 0],
        tdel_ms: 0.0,
        pull_mm: lock,
        llcid: retractor_curve,
        ulcid: retractor_curve,
        lfed_mm: 0.0,
    });

    // -- anchors and held points
    let mut held: Vec<(String, u32, Holder)> = Vec::new();
    for (i, p) in pts.iter().enumerate() {
        let h = match p.held_by.as_str() {
            "bench" => Holder::Bench,
            "booster" => Holder::Booster,
            "strap" => continue,
            other => {
                return Err(BeltExportError::Inconsistent(format!(
                    "{} is held by {other:?}",
                    p.name
                )));
            }
        };
        held.push((p.name.clone(), nid(mesh.point_nodes[i]), h));
    }
    for &(i, n, _) in &strap_bases {
        let h = if pts[i].name == "SR3" {
            Holder::Bench
        } else {
            Holder::Booster
        };
        held.push((format!("{} strap base", pts[i].name), n, h));
    }
    let bench: Vec<&(String, u32, Holder)> = held.iter().filter(|h| h.2 == Holder::Bench).collect();
    let booster: Vec<&(String, u32, Holder)> =
        held.iter().filter(|h| h.2 == Holder::Booster).collect();
    // one comment line per held node: the lines stay within 80 columns
    let names = |v: &[&(String, u32, Holder)]| {
        v.iter()
            .map(|h| format!("  {}: node {}", h.0, h.1))
            .collect::<Vec<_>>()
            .join("\n")
    };
    deck.comment(&format!(
        "fixed in space, held by the bench:\n{}",
        names(&bench)
    ));
    let rows: Vec<Vec<(&str, Value)>> = bench.iter().map(|h| spc_row(h.1)).collect();
    let cards: Vec<&[(&str, Value)]> = rows.iter().map(Vec::as_slice).collect();
    deck.block("BOUNDARY_SPC_NODE", &cards)?;
    if !booster.is_empty() {
        match ids.booster_rigid_part {
            Some(pid) => {
                deck.comment(&format!(
                    "held by the booster, tied to its rigid part {pid}:\n{}",
                    names(&booster)
                ));
                let rows: Vec<Vec<(&str, Value)>> = booster
                    .iter()
                    .map(|h| vec![("pid", Int(pid.into())), ("nid", Int(h.1.into()))])
                    .collect();
                let cards: Vec<&[(&str, Value)]> = rows.iter().map(Vec::as_slice).collect();
                deck.block("CONSTRAINED_EXTRA_NODES_NODE", &cards)?;
            }
            None => {
                deck.comment(&format!(
                    "USER: held by the booster, fixed in space here: tie them to the booster\n\
                     (a rigid part: *CONSTRAINED_EXTRA_NODES_NODE; a foam booster: a\n\
                     *CONSTRAINED_NODAL_RIGID_BODY with the booster nodes around the guide):\n{}",
                    names(&booster)
                ));
                let rows: Vec<Vec<(&str, Value)>> = booster.iter().map(|h| spc_row(h.1)).collect();
                let cards: Vec<&[(&str, Value)]> = rows.iter().map(Vec::as_slice).collect();
                deck.block("BOUNDARY_SPC_NODE", &cards)?;
            }
        }
    }
    // typed helpers record their errors in the deck: report the first one they made here
    if let Some(e) = deck.errors().get(errors_before) {
        return Err(e.clone().into());
    }
    Ok(())
}

/// A standalone deck (`*KEYWORD` ... `*END`) of the belt alone, default [`BeltIds`]
/// (booster-held points fixed in space and marked `$ USER:`).
pub fn belt_deck(
    routed: &Routed,
    webbing: &Webbing,
    retractor: &Retractor,
    title: &str,
) -> Result<String, BeltExportError> {
    let mut d = Deck::new(title);
    belt_cards(&mut d, routed, webbing, retractor, &BeltIds::default())?;
    Ok(d.try_finish()?)
}

/// Legacy VTK grid of the belt: the points of [`belt_mesh`] (the deck's node order), one
/// VTK_LINE per element then one VTK_VERTEX per belt point; cell data `span` (span index,
/// -1 on vertices) and `point` (belt point index, -1 on lines); point data `tension_kn`
/// (a span's mean tension on its interior nodes, the mean of the adjacent spans' on a point).
pub fn belt_vtk(routed: &Routed) -> Result<String, BeltExportError> {
    let mesh = belt_mesh(routed)?;
    let mut g = VtkGrid::new("dag routed belt (mm, kN)");
    g.add_points(&mesh.nodes_mm)?;
    let lines: Vec<[u32; 2]> = mesh
        .elements
        .iter()
        .map(|e| [e.nodes[0] as u32, e.nodes[1] as u32])
        .collect();
    g.add_lines(&lines)?;
    let verts: Vec<u32> = mesh.point_nodes.iter().map(|&n| n as u32).collect();
    g.add_vertices(&verts)?;
    let mut span: Vec<i32> = mesh.elements.iter().map(|e| e.span as i32).collect();
    span.extend(std::iter::repeat_n(-1, verts.len()));
    let mut point: Vec<i32> = vec![-1; mesh.elements.len()];
    point.extend((0..verts.len()).map(|i| i as i32));
    g.add_cell_int("span", &span)?;
    g.add_cell_int("point", &point)?;
    // each element gives its span's tension to both of its nodes; a node takes the mean
    let mut sum = vec![0.0; mesh.nodes_mm.len()];
    let mut count = vec![0u32; mesh.nodes_mm.len()];
    for e in &mesh.elements {
        for n in e.nodes {
            sum[n] += routed.spans[e.span].tension_kn;
            count[n] += 1;
        }
    }
    let tension: Vec<f64> = sum
        .iter()
        .zip(&count)
        .map(|(s, &c)| s / f64::from(c.max(1)))
        .collect();
    g.add_point_scalar("tension_kn", &tension)?;
    Ok(g.to_string())
}
