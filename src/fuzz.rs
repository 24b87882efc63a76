//! Bounded fuzzing on the stable toolchain (proptest): the corpus in `tests/data/fuzz/`
//! mutated at random, fed to intake (bytes → image) and to the chain notation. Neither may
//! panic, whatever the input; a parsed chain prints and parses back to itself. An input that
//! ever broke either is added to the corpus, so it is run again on every test run.

use proptest::prelude::*;

use crate::model::notation::{MAX_MODULES, parse_at_most};
use crate::pipeline::intake::{Limits, intake};

fn corpus(dir: &str) -> Vec<Vec<u8>> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/fuzz")
        .join(dir);
    let mut files: Vec<_> = std::fs::read_dir(&path)
        .unwrap_or_else(|e| panic!("the fuzz corpus {}: {e}", path.display()))
        .map(|entry| entry.unwrap().path())
        .collect();
    files.sort();
    files.iter().map(|f| std::fs::read(f).unwrap()).collect()
}

/// A corpus entry with some bytes overwritten, some inserted or removed, and maybe cut short.
fn mutated(seeds: Vec<Vec<u8>>) -> impl Strategy<Value = Vec<u8>> {
    let n = seeds.len();
    (
        0..n,
        prop::collection::vec((any::<prop::sample::Index>(), any::<u8>(), 0..3u8), 0..12),
        prop::option::of(any::<prop::sample::Index>()),
    )
        .prop_map(move |(which, edits, cut)| {
            let mut bytes = seeds[which].clone();
            for (at, byte, kind) in edits {
                if bytes.is_empty() {
                    bytes.push(byte);
                    continue;
                }
                let i = at.index(bytes.len());
                match kind {
                    0 => bytes[i] = byte,
                    1 => bytes.insert(i, byte),
                    _ => {
                        bytes.remove(i);
                    }
                }
            }
            if let Some(cut) = cut {
                let keep = cut.index(bytes.len() + 1);
                bytes.truncate(keep);
            }
            bytes
        })
}

const SMALL: Limits = Limits {
    max_bytes: 1 << 20,
    max_pixels: 1 << 20,
};

proptest! {
    #![proptest_config(ProptestConfig { cases: 4000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn intake_never_panics_on_mutated_images(bytes in mutated(corpus("intake"))) {
        // Ok or a named error; a panic fails the test.
        let _ = intake(&bytes, SMALL);
    }

    #[test]
    fn the_notation_never_panics_and_round_trips(text in mutated(
        corpus("notation").concat().split(|b| *b == b'\n').map(<[u8]>::to_vec).filter(|l| !l.is_empty()).collect()
    )) {
        let text = String::from_utf8_lossy(&text);
        if let Ok(parsed) = parse_at_most(&text, MAX_MODULES) {
            let printed = parsed.assembly.to_notation();
            let again = parse_at_most(&printed, MAX_MODULES).expect("a printed chain parses");
            prop_assert_eq!(again.assembly, parsed.assembly);
        }
    }
}

#[test]
fn every_corpus_entry_runs_as_is() {
    for bytes in corpus("intake") {
        assert!(intake(&bytes, SMALL).is_ok(), "a seed image decodes");
    }
}
