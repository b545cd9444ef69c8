//! Same seed gives bit-identical points and designs (also through the postcard encoding the
//! engine caches); a different seed gives different ones.

use dag::study::{ParamSpace, RuleSettings, SamplerSettings, sample_designs};

fn run(seed: u64) -> (Vec<u8>, Vec<u8>) {
    let settings = SamplerSettings {
        seed,
        iterations: 4000,
        ..SamplerSettings::default()
    };
    let (points, designs) = sample_designs(
        &ParamSpace::default(),
        &RuleSettings::default(),
        &settings,
        25,
        &[],
    )
    .unwrap();
    (
        postcard::to_allocvec(&points).unwrap(),
        postcard::to_allocvec(&designs).unwrap(),
    )
}

#[test]
fn same_seed_same_bytes() {
    assert_eq!(run(42), run(42));
}

#[test]
fn different_seed_different_designs() {
    let (pa, da) = run(42);
    let (pb, db) = run(43);
    assert_ne!(pa, pb);
    assert_ne!(da, db);
}
