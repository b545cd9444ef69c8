//! A deck with every typed helper is read by an independent parser (dynars) with no
//! validation errors, and the node coordinates and element connectivities it reads back are
//! the ones written.

use crate::readers;
use dag::export::keyword::{
    Contact, Deck, IdOffsets, MatSeatbelt, PrescribedMotion, Retractor, Slipring, TransformOp,
};
use dynars::deck::parse_deck;

/// splitmix64: a deterministic source of awkward coordinates.
fn splitmix(state: &mut u64) -> f64 {
    dag::rng::unit_f64(dag::rng::splitmix64(state))
}

struct Model {
    nodes: Vec<(u32, [f64; 3])>,
    solids: Vec<(u32, u32, [u32; 8])>,
    shells: Vec<(u32, u32, [u32; 4])>,
}

fn build() -> (String, Model) {
    let mut rng = 7u64;
    let mut nodes = Vec::new();
    // a 2 x 1 x 1 block of hexes: nodes on a 3 x 2 x 2 lattice, jittered by odd decimals
    for k in 0..2u32 {
        for j in 0..2u32 {
            for i in 0..3u32 {
                let nid = 1 + i + 3 * j + 6 * k;
                let jitter = |r: &mut u64| (splitmix(r) - 0.5) * 1.234_567;
                let x = -1234.5 + 10.0 * i as f64 + jitter(&mut rng);
                let y = 20.0 * j as f64 + jitter(&mut rng) * 1e-3;
                let z = 300.0 * k as f64 + jitter(&mut rng) * 1e4;
                nodes.push((nid, [x, y, z]));
            }
        }
    }
    let n = |i: u32, j: u32, k: u32| 1 + i + 3 * j + 6 * k;
    let solids: Vec<(u32, u32, [u32; 8])> = (0..2)
        .map(|i| {
            (
                1 + i,
                1,
                [
                    n(i, 0, 0),
                    n(i + 1, 0, 0),
                    n(i + 1, 1, 0),
                    n(i, 1, 0),
                    n(i, 0, 1),
                    n(i + 1, 0, 1),
                    n(i + 1, 1, 1),
                    n(i, 1, 1),
                ],
            )
        })
        .collect();
    let shells: Vec<(u32, u32, [u32; 4])> = (0..2)
        .map(|i| {
            (
                11 + i,
                2,
                [n(i, 0, 1), n(i + 1, 0, 1), n(i + 1, 1, 1), n(i, 1, 1)],
            )
        })
        .collect();
    // belt nodes
    for (k, nid) in (20..24u32).enumerate() {
        nodes.push((nid, [100.0 * k as f64, 250.0, 400.0 - 50.0 * k as f64]));
    }

    let mut d = Deck::new("round trip, every helper");
    d.comment("mesh");
    for &(nid, xyz) in &nodes {
        d.node(nid, xyz);
    }
    for &(eid, pid, c) in &solids {
        d.solid(eid, pid, c);
    }
    for &(eid, pid, c) in &shells {
        d.shell(eid, pid, c);
    }
    d.part(1, "booster foam", 1, 1);
    d.part(2, "cover, shells", 2, 2);
    d.part(3, "rigid fixture", 3, 3);
    d.part(4, "belt", 4, 4);
    d.section_solid(1, 1);
    d.section_solid(3, 1);
    d.section_shell(2, 2, 1.5);
    d.section_seatbelt(4);
    d.mat_low_density_foam(1, "EPS foam", 2.34e-7, 0.002, 1, 0.1, 0.5, 0.05, 5.0);
    d.mat_elastic(2, "cover", 1.0e-6, 2.0, 0.3);
    d.mat_rigid(3, "", 7.85e-6, 210.0, 0.3);
    d.mat_seatbelt(
        "webbing",
        &MatSeatbelt {
            mid: 4,
            mpul_kg_per_mm: 4.0e-5,
            llcid: 2,
            ulcid: 2,
            lmin_mm: 2.0,
        },
    );
    d.define_curve(
        1,
        "foam stress-strain",
        &[(0.0, 0.0), (0.5, 1.0e-4), (0.9, 5.0e-3)],
    );
    d.define_curve(2, "", &[(0.0, 0.0), (0.1, 10.0)]);
    d.define_curve(
        3,
        "retractor",
        &[(0.0, 0.014), (50.8, 0.014), (51.0, 100.0)],
    );
    d.define_curve(5, "gravity", &[(0.0, 9.81e-3), (1000.0, 9.81e-3)]);
    d.set_node_list(1, &[1, 2, 3, 4, 5, 6, 7, 8, 9, 10]);
    d.constrained_nodal_rigid_body(90, 1);
    d.set_part_list(2, &[1, 2]);
    for (eid, pair) in [(101, [20, 21]), (102, [21, 22]), (103, [22, 23])] {
        d.seatbelt(eid, 4, pair, 0, 0.0);
    }
    d.slipring(&Slipring {
        sbsrid: 201,
        sbid1: 101,
        sbid2: 102,
        fc: 0.3,
        sbrnid: 21,
        ltime_ms: 1e20,
        fcs: 0.3,
        direct: 0,
    });
    d.retractor(&Retractor {
        sbrid: 301,
        sbrnid: 20,
        sbid: 101,
        sensors: [0; 4],
        tdel_ms: 0.0,
        pull_mm: 0.0,
        llcid: 3,
        ulcid: 3,
        lfed_mm: 0.0,
    });
    d.control_termination(120.0);
    d.control_timestep(0.0, 0.9, 0.0);
    d.control_energy();
    d.load_body_z(5, 1.0);
    d.load_body_x(5, 0.0);
    d.damping_global(0, 0.15);
    d.initial_velocity_generation(2, 1, [0.65, 0.0, 0.0], 1);
    d.boundary_prescribed_motion_rigid(&PrescribedMotion {
        pid: 3,
        dof: 1,
        vad: 0,
        lcid: 5,
        sf: 1.0,
        death_ms: 1e28,
        birth_ms: 0.0,
    });
    d.contact_automatic_surface_to_surface(&Contact {
        cid: 1,
        heading: "foam vs cover".into(),
        surfa: 1,
        surfb: 2,
        fs: 0.4,
        fd: 0.3,
        soft: Some(2),
        ..Contact::default()
    });
    d.database_ascii("glstat", 0.1, 1);
    d.database_ascii("sbtout", 0.1, 1);
    d.database_binary_d3plot(5.0);
    d.database_history_node(&[20, 21, 22, 23]);
    d.define_transformation(
        1,
        &[
            TransformOp::Translate([10.0, 0.0, 5.0]),
            TransformOp::Rotate {
                axis: [0.0, 1.0, 0.0],
                point: [0.0; 3],
                angle_deg: -12.5,
            },
        ],
    );
    d.include_transform(
        "occupant.k",
        IdOffsets {
            node: 100_000,
            element: 100_000,
            part: 1000,
            material: 1000,
            section: 1000,
        },
        1,
    );
    let text = d.try_finish().expect("no helper error");
    (
        text,
        Model {
            nodes,
            solids,
            shells,
        },
    )
}

/// The included file: a part 1 with its own node 1 (clashing ids unless offset).
const OCCUPANT: &str = "*KEYWORD\n*NODE\n       1             0.0             0.0             0.0\n       2             1.0             0.0             0.0\n*ELEMENT_SEATBELT\n       1       1       1       2       0             0.0\n*PART\nocc\n         1         1         1\n*SECTION_SEATBELT\n         1\n*MAT_SEATBELT\n         1     1e-5         0         0\n*END\n";

#[test]
fn dynars_reads_the_deck_clean_and_gets_the_mesh_back() {
    let (text, m) = build();
    let dir = tempfile::tempdir().unwrap();
    let main = dir.path().join("main.k");
    std::fs::write(&main, &text).unwrap();
    std::fs::write(dir.path().join("occupant.k"), OCCUPANT).unwrap();

    let deck = parse_deck(&main).unwrap();
    assert_eq!(deck.files.len(), 2, "the include was followed");
    let errors: Vec<String> = readers::deck::errors(&deck);
    assert!(
        errors.is_empty(),
        "dynars errors:\n{}\n\n{text}",
        errors.join("\n")
    );

    // node coordinates: 15 of the 16 columns carry 10+ significant digits
    let nodes = deck.table("NODE").unwrap();
    let nid = nodes.column("nid").unwrap().as_int().unwrap().to_vec();
    let xyz: Vec<&[f64]> = ["x", "y", "z"]
        .iter()
        .map(|c| nodes.column(c).unwrap().as_float().unwrap())
        .collect();
    // the table spans the root file first, then the include (its 2 nodes at raw ids)
    assert_eq!(nid.len(), m.nodes.len() + 2);
    let mine: Vec<usize> = (0..m.nodes.len()).collect();
    for (row, &(id, p)) in mine.iter().zip(&m.nodes) {
        assert_eq!(nid[*row], i64::from(id));
        for a in 0..3 {
            let got = xyz[a][*row];
            assert!(
                (got - p[a]).abs() <= 1e-9 * p[a].abs(),
                "node {id} axis {a}: wrote {} read {got}",
                p[a]
            );
        }
    }

    // element connectivity
    let check = |kw: &str, n: usize, want: Vec<(u32, u32, Vec<u32>)>| {
        let t = deck.table(kw).unwrap();
        let col = |name: &str| t.column(name).unwrap().as_int().unwrap().to_vec();
        let (eid, pid) = (col("EID"), col("PID"));
        let nodes: Vec<Vec<i64>> = (1..=n).map(|i| col(&format!("N{i}"))).collect();
        assert_eq!(eid.len(), want.len(), "{kw} rows");
        for (r, (e, p, c)) in want.iter().enumerate() {
            assert_eq!((eid[r], pid[r]), (i64::from(*e), i64::from(*p)));
            let got: Vec<u32> = nodes.iter().map(|col| col[r] as u32).collect();
            assert_eq!(&got, c, "{kw} {e}");
        }
    };
    check(
        "ELEMENT_SOLID",
        8,
        m.solids
            .iter()
            .map(|(e, p, c)| (*e, *p, c.to_vec()))
            .collect(),
    );
    check(
        "ELEMENT_SHELL",
        4,
        m.shells
            .iter()
            .map(|(e, p, c)| (*e, *p, c.to_vec()))
            .collect(),
    );

    // a material and a part read back by field name
    let foam = deck.material(1).unwrap();
    assert_eq!(foam.field("RO").unwrap().as_f64(), Some(2.34e-7));
    assert_eq!(foam.field("DAMP").unwrap().as_f64(), Some(0.05));
    let part = deck.part(2).unwrap();
    assert_eq!(part.material().unwrap().id(), Some(2));
    // the included part sits at its offset id
    assert!(deck.part(1001).is_some());
}
