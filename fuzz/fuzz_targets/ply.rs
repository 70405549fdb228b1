#![no_main]
//! `cargo +nightly fuzz run ply`: see fuzz/README.md and `limitsurf_fuzz::ply`.

libfuzzer_sys::fuzz_target!(|data: &[u8]| limitsurf_fuzz::ply(data));
