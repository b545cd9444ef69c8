//! Writing exchange files for `dag export`: names, directories, and which domain writer
//! produces which file.
use super::artifacts::Positioned;
use crate::booster::export::{bench_deck, bench_vtk, booster_deck, booster_vtk, profile_svg};
use crate::booster::{Bench, Booster, Meshed};
use crate::engine::stage::StageError;
use crate::occupant::OccupantModel;
use crate::occupant::export::{svg_placement, transform_deck, vtk};
use std::path::{Path, PathBuf};

use crate::engine::stage::{export_stem as stem, write_export};

fn write(dir: &Path, name: String, text: &str) -> Result<PathBuf, StageError> {
    write_export(dir, &name, text.as_bytes())
}

/// Bench: keyword deck and VTK.
pub fn write_bench(node: &str, bench: &Bench, dir: &Path) -> Result<Vec<PathBuf>, StageError> {
    let s = stem(node);
    let deck = bench_deck(bench, &format!("dag {node}: updated FMVSS 213 bench"))
        .map_err(|e| StageError::msg(e.to_string()))?;
    let vtk = bench_vtk(bench).map_err(|e| StageError::msg(e.to_string()))?;
    Ok(vec![
        write(dir, format!("{s}.k"), &deck)?,
        write(dir, format!("{s}.vtk"), &vtk)?,
    ])
}

/// Booster: deck of booster and bench, VTK of both meshes, SVG profile (Figs. 4 and 7).
pub fn write_booster(
    node: &str,
    b: &Meshed,
    bench: &Bench,
    dir: &Path,
) -> Result<Vec<PathBuf>, StageError> {
    let s = stem(node);
    let deck = booster_deck(b, bench, &format!("dag {node}"))
        .map_err(|e| StageError::msg(e.to_string()))?;
    let vtk = booster_vtk(b, Some(bench)).map_err(|e| StageError::msg(e.to_string()))?;
    let svg = profile_svg(&b.booster, bench);
    Ok(vec![
        write(dir, format!("{s}.k"), &deck)?,
        write(dir, format!("{s}.vtk"), &vtk)?,
        write(dir, format!("{s}.svg"), &svg)?,
    ])
}

/// Placement: SVG like Fig. 12, VTK of the placed occupant, and (when the graph names a
/// seed model file) the `*INCLUDE_TRANSFORM` deck placing it. `{recline}` and `{extension}`
/// in the file name are replaced by the chosen seed's indices (one PIPER file per seed).
pub fn write_placement(
    node: &str,
    p: &Positioned,
    model: &OccupantModel,
    booster: &Booster,
    bench: &Bench,
    seed_model: Option<&str>,
    dir: &Path,
) -> Result<Vec<PathBuf>, StageError> {
    let s = stem(node);
    let outlines = vec![
        ("bench cushion", bench.cushion.corners_mm.to_vec()),
        ("bench back", bench.back.corners_mm.to_vec()),
        (
            "booster cushion",
            booster.profile.cushion_outline_mm.clone(),
        ),
        (
            "booster seatback",
            booster.profile.seatback_outline_mm.clone(),
        ),
    ];
    let outlines: Vec<(&str, Vec<[f64; 2]>)> =
        outlines.into_iter().filter(|(_, o)| o.len() >= 3).collect();
    let svg = svg_placement(model, &p.placement, &p.seat, &outlines, node);
    let vtk = vtk(
        model,
        &p.placement.state,
        &format!("dag {node}: placed occupant (mm)"),
    )
    .map_err(|e| StageError::msg(e.to_string()))?;
    let mut out = vec![
        write(dir, format!("{s}.svg"), &svg)?,
        write(dir, format!("{s}.vtk"), &vtk)?,
    ];
    if let Some(file) = seed_model {
        let file = file
            .replace("{recline}", &p.placement.recline_index.to_string())
            .replace("{extension}", &p.placement.extension_index.to_string());
        let deck = transform_deck(
            &p.placement,
            &file,
            &format!("dag {node}: occupant placement"),
        )
        .map_err(StageError::msg)?;
        out.push(write(dir, format!("{s}.transform.k"), &deck)?);
    }
    Ok(out)
}

/// Export stem of node `name` in the same directory as `node` (`d/settle`, `crash` ->
/// `d_crash`): the name a deck includes a sibling's exported deck by.
fn sibling_stem(node: &str, name: &str) -> String {
    match node.rsplit_once('/') {
        Some((parent, _)) => stem(&format!("{parent}/{name}")),
        None => name.to_string(),
    }
}

/// Settling exports: the settled state over the initial one and the kinetic energy history
/// (SVG), the settled occupant surface (VTK), the history (CSV) and the LS-DYNA settling
/// deck. The deck includes the sibling nodes' exported decks by their export names
/// (`<dir>/position` -> `<dir>_position.transform.k`, `<dir>/booster` -> `<dir>_booster.k`),
/// so export those to the same directory.
#[allow(clippy::too_many_arguments)]
pub fn write_settled(
    node: &str,
    settled: &crate::scene::Settled,
    model: &OccupantModel,
    booster: &Booster,
    bench: &crate::booster::BenchSeat,
    placement: &Positioned,
    settings: &crate::scene::SettleSettings,
    dir: &Path,
) -> Result<Vec<PathBuf>, StageError> {
    use crate::export::settle::{settle_deck, settle_history_svg, settle_svg, settle_vtk};
    let s = stem(node);
    let sibling = |name: &str| sibling_stem(node, name);
    let svg = settle_svg(model, settled, booster, bench, node);
    let history = settle_history_svg(settled, &format!("{node}: kinetic energy"));
    let vtk = settle_vtk(
        model,
        settled,
        &format!("dag {node}: settled occupant (mm)"),
    )
    .map_err(|e| StageError::msg(e.to_string()))?;
    let mut csv = crate::export::csv::CsvWriter::new(&[
        "time_ms",
        "kinetic_energy_mj",
        "h_point_z_mm",
        "booster_bight_z_mm",
    ]);
    for h in &settled.history {
        csv.row(&h.map(|v| format!("{v:.6}")))
            .map_err(|e| StageError::msg(e.to_string()))?;
    }
    let deck = settle_deck(
        settled,
        booster,
        bench,
        settings,
        &format!("{}.transform.k", sibling("position")),
        &format!("{}.k", sibling("booster")),
        placement.seat.seatback_frame.axis_xz,
    )
    .map_err(|e| StageError::msg(e.to_string()))?;
    Ok(vec![
        write(dir, format!("{s}.svg"), &svg)?,
        write(dir, format!("{s}.history.svg"), &history)?,
        write(dir, format!("{s}.vtk"), &vtk)?,
        write(dir, format!("{s}.history.csv"), &csv.finish())?,
        write(dir, format!("{s}.k"), &deck)?,
    ])
}

/// The routing step's files for `dag export`: the belt over occupant and booster (SVG, side
/// and front view), the routing sweep (SVG, Fig. 13), the belt path (CSV), VTK, and the
/// belt's LS-DYNA cards as a standalone deck.
#[allow(clippy::too_many_arguments)]
pub fn write_routed(
    node: &str,
    routed: &crate::scene::Routed,
    model: &OccupantModel,
    settled: &crate::scene::Settled,
    booster: &Booster,
    bench: &crate::booster::Bench,
    settings: &crate::scene::RouteSettings,
    dir: &Path,
) -> Result<Vec<PathBuf>, StageError> {
    use crate::export::belt_deck::{belt_deck, belt_vtk};
    use crate::export::route::{route_frames_svg, route_svg};
    let s = stem(node);
    let svg = route_svg(model, settled, booster, routed, node);
    let frames = route_frames_svg(model, settled, routed, &format!("{node}: routing"));
    let vtk = belt_vtk(routed).map_err(|e| StageError::msg(e.to_string()))?;
    let deck = belt_deck(
        routed,
        &settings.into(),
        &bench.retractor,
        &format!("dag {node}: routed belt"),
    )
    .map_err(|e| StageError::msg(e.to_string()))?;
    let mut csv =
        crate::export::csv::CsvWriter::new(&["span", "from", "to", "x_mm", "y_mm", "z_mm"]);
    for (k, sp) in routed.spans.iter().enumerate() {
        for p in &sp.path_mm {
            csv.row(&[
                k.to_string(),
                sp.from.clone(),
                sp.to.clone(),
                format!("{:.3}", p[0]),
                format!("{:.3}", p[1]),
                format!("{:.3}", p[2]),
            ])
            .map_err(|e| StageError::msg(e.to_string()))?;
        }
    }
    Ok(vec![
        write(dir, format!("{s}.svg"), &svg)?,
        write(dir, format!("{s}.frames.svg"), &frames)?,
        write(dir, format!("{s}.vtk"), &vtk)?,
        write(dir, format!("{s}.path.csv"), &csv.finish())?,
        write(dir, format!("{s}.k"), &deck)?,
    ])
}

/// USER placeholder node ids of the metric landmarks in the crash deck's
/// `*DATABASE_HISTORY_NODE` (replace them with the PIPER model's landmark nodes, as the
/// settling deck's 99900xx placeholders).
const HISTORY_PLACEHOLDERS: [(&str, u32); 8] = [
    ("head CG", 9_990_201),
    ("T1", 9_990_202),
    ("upper torso (chest accelerometer)", 9_990_203),
    ("H-point left", 9_990_204),
    ("H-point right", 9_990_205),
    ("knee left", 9_990_206),
    ("knee right", 9_990_207),
    ("ASIS left", 9_990_208),
];

/// The crash step's files for `dag export`: the kinematics every 20 ms (SVG, like Table IV),
/// the excursion and belt-force time histories (SVG), every channel (CSV), and the LS-DYNA
/// final-simulation deck, which includes the sibling nodes' exported decks by their export
/// names (`<dir>/settle` -> `<dir>_settle.k`, the routed belt `<dir>/route-<anchor>` ->
/// `<dir>_route-<anchor>.k`), so export those to the same directory.
#[allow(clippy::too_many_arguments)]
/// What a crash node's files are written from: its result and its inputs.
pub struct CrashedArtifacts<'a> {
    pub crashed: &'a crate::scene::Crashed,
    pub routed: &'a crate::scene::Routed,
    pub model: &'a OccupantModel,
    pub booster: &'a Booster,
    pub bench: &'a Bench,
    pub pulse: &'a super::pulse::PulseArtifact,
}

/// A crash node's files: kinematics frames, excursion and belt-force plots, the channels
/// (CSV), its own belt deck (the routed belt with the crash's hysteretic webbing) and the
/// final-simulation deck that includes it.
pub fn write_crashed(
    node: &str,
    a: &CrashedArtifacts<'_>,
    settings: &crate::scene::CrashSettings,
    dir: &Path,
) -> Result<Vec<PathBuf>, StageError> {
    let CrashedArtifacts {
        crashed,
        routed,
        model,
        booster,
        bench,
        pulse,
    } = *a;
    use crate::export::crash::crash_frames_svg;
    use crate::export::crash_deck::{CrashDeckInput, CrashDeckSettings, CrashIds, crash_deck};
    use crate::export::plot::{Series, line_chart};
    let s = stem(node);
    let sibling = |name: &str| sibling_stem(node, name);
    let frames = crash_frames_svg(
        model,
        booster,
        crashed,
        20.0,
        bench.point_z_mm[0],
        &format!("{node}: kinematics every 20 ms"),
    );
    let t = &crashed.time_ms;
    let series = |label: &str, name: &str, f: &dyn Fn(f64) -> f64| {
        let v = crashed.channel(name).unwrap_or(&[]);
        Series::line(
            label,
            t.iter().zip(v).map(|(t, x)| (*t, f(*x as f64))).collect(),
        )
    };
    let (srp, pz) = (bench.seat_reference_point_mm[0], bench.point_z_mm[0]);
    let excursions = line_chart(
        &[
            series("head (front of head past the SRP)", "head_front_x", &|x| {
                srp - x
            }),
            series("knee left (past point Z)", "knee_l_x", &|x| pz - x),
            series("knee right (past point Z)", "knee_r_x", &|x| pz - x),
            series("H-point (from its start)", "hpoint_x", &{
                let x0 = crashed.channel("hpoint_x").and_then(|v| v.first()).copied();
                move |x| x0.map_or(f64::NAN, |x0| x0 as f64 - x)
            }),
        ],
        "time (ms)",
        "forward excursion (mm)",
        &format!("{node}: excursions"),
    );
    let belts: Vec<Series> = crashed
        .spans
        .iter()
        .map(|sp| series(sp, &format!("belt_kn:{sp}"), &|x| x))
        .collect();
    let belt_chart = line_chart(
        &belts,
        "time (ms)",
        "largest element tension (kN)",
        &format!("{node}: belt forces"),
    );
    let mut header = vec!["time_ms".to_string()];
    header.extend(
        crashed
            .channels
            .iter()
            .map(|c| format!("{} ({})", c.name, c.unit)),
    );
    let refs: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut csv = crate::export::csv::CsvWriter::new(&refs);
    for (k, t) in crashed.time_ms.iter().enumerate() {
        let mut row = vec![format!("{t:.4}")];
        row.extend(crashed.channels.iter().map(|c| format!("{}", c.values[k])));
        csv.row(&row).map_err(|e| StageError::msg(e.to_string()))?;
    }
    let belt = crate::export::belt_deck::belt_deck(
        routed,
        &settings.into(),
        &bench.retractor,
        &format!("dag {node}: routed belt, crash webbing"),
    )
    .map_err(|e| StageError::msg(e.to_string()))?;
    let deck = crash_deck(&CrashDeckInput {
        title: format!("dag {node}: FMVSS 213 frontal crash"),
        model_includes: vec![format!("{}.k", sibling("settle"))],
        belt_include: format!("{s}.belt.k"),
        pulse: pulse.pulse.clone(),
        history_nodes: HISTORY_PLACEHOLDERS
            .iter()
            .map(|(n, id)| (format!("USER {n}"), *id))
            .collect(),
        settings: CrashDeckSettings {
            gravity_mm_per_ms2: settings.gravity_mm_per_ms2,
            termination_ms: settings.duration_ms,
            output_interval_ms: settings.history_interval_ms,
            ..CrashDeckSettings::default()
        },
        ids: CrashIds::default(),
    })
    .map_err(|e| StageError::msg(e.to_string()))?;
    Ok(vec![
        write(dir, format!("{s}.frames.svg"), &frames)?,
        write(dir, format!("{s}.excursions.svg"), &excursions)?,
        write(dir, format!("{s}.belt.svg"), &belt_chart)?,
        write(dir, format!("{s}.channels.csv"), &csv.finish())?,
        write(dir, format!("{s}.belt.k"), &belt)?,
        write(dir, format!("{s}.k"), &deck)?,
    ])
}
