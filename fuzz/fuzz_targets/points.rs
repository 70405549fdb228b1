#![no_main]
//! `cargo +nightly fuzz run points`: see fuzz/README.md and `limitsurf_fuzz::points`.

libfuzzer_sys::fuzz_target!(|data: &[u8]| limitsurf_fuzz::points(data));
