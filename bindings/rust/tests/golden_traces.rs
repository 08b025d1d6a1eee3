//! Every golden trace replayed through the safe API on every stepping path
//! (the stored raycaster, two phases, a raycaster per call), and proof that
//! the replayer can fail on each.
mod trace;

use std::path::{Path, PathBuf};

use trace::replay::{replay, PATHS};
use trace::xxh64::xxh64;

fn traces() -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/golden/traces");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "mfpt"))
        .collect();
    paths.sort();
    assert!(!paths.is_empty(), "no golden traces in {}", dir.display());
    paths
}

fn name(path: &Path) -> String {
    path.file_name().unwrap().to_string_lossy().into_owned()
}

#[test]
fn every_golden_trace_matches() {
    let paths = traces();
    let (mut matched, mut frames, mut failures) = (0, 0u64, Vec::new());
    for path in &paths {
        let data = std::fs::read(path).unwrap();
        let results: Vec<_> = PATHS.iter().map(|&how| (how, replay(data.clone(), how))).collect();
        let failed: Vec<String> = results
            .iter()
            .filter_map(|(how, result)| result.as_ref().err().map(|why| format!("FAIL {} ({how:?}): {why}", name(path))))
            .collect();
        if failed.is_empty() {
            let n = *results[0].1.as_ref().unwrap();
            println!("ok   {}: {n} frames on each path", name(path));
            matched += 1;
            frames += n as u64;
        }
        failures.extend(failed);
    }
    println!(
        "{matched} of {} golden traces match ({frames} frames) through the callback, two-phase and step_with paths",
        paths.len()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Flips one byte at `at` and re-seals the checksum, so that only the replay
/// itself can notice.
fn corrupted(mut data: Vec<u8>, at: usize) -> Vec<u8> {
    data[at] ^= 0x10;
    sealed(data)
}

/// `data` with its trailing checksum recomputed.
fn sealed(mut data: Vec<u8>) -> Vec<u8> {
    let body = data.len() - 8;
    let sum = xxh64(&data[..body], 0);
    data[body..].copy_from_slice(&sum.to_le_bytes());
    data
}

#[test]
fn corrupted_traces_are_reported() {
    for path in traces() {
        let data = std::fs::read(&path).unwrap();
        let n = data.len();
        // The last character's expected state hash of the last frame ends
        // just before the 8-byte trailer; its output hash is the 8 before it.
        let cases = [(n - 8 - 1, "state hash differs"), (n - 8 - 16, "output hash differs"), (0, "not a version 2 trace")];
        for how in PATHS {
            for (at, expected) in cases {
                match replay(corrupted(data.clone(), at), how) {
                    Ok(_) => panic!("{} ({how:?}): a flip at byte {at} replayed clean", name(&path)),
                    Err(why) => assert!(why.contains(expected), "{} ({how:?}): flip at {at}: {why}", name(&path)),
                }
            }
            // Bytes 4-5, the format version: a version 1 trace is refused by name.
            let mut old = data.clone();
            old[4..6].copy_from_slice(&1u16.to_le_bytes());
            let why = replay(sealed(old), how).expect_err("a version 1 trace replayed");
            assert!(why.contains("a version 1 trace"), "{} ({how:?}): version 1: {why}", name(&path));
            let mut unsealed = data.clone();
            unsealed[n / 2] ^= 1;
            assert_eq!(replay(unsealed, how), Err("file checksum mismatch".to_string()));
        }
    }
}

/// Reference values from the C xxHash (XXH64 with XXH_INLINE_ALL, seed 0)
/// over bytes i * 7 + 3, i = 0..100, computed once by a small C program.
#[test]
fn xxh64_matches_the_c_implementation() {
    let bytes: Vec<u8> = (0..100u32).map(|i| (i * 7 + 3) as u8).collect();
    let expected: [(usize, u64); 9] = [
        (0, 0xef46db3751d8e999),
        (1, 0x1f25c8d0bc1f4bb6),
        (3, 0x31d2363f52e564c9),
        (4, 0x9bb64b7d66ee9fda),
        (8, 0xdab99d95c6f90092),
        (31, 0xa2aa5f33cc4a6119),
        (32, 0x23c3c17ef790fd97),
        (33, 0x50a7cfc7ba588784),
        (100, 0xa61f8d4c170fe531),
    ];
    for (len, hash) in expected {
        assert_eq!(xxh64(&bytes[..len], 0), hash, "length {len}");
    }
    assert_eq!(xxh64(b"abc", 0), 0x44bc2cf5ad770999);
}
