#![no_main]
//! `cargo +nightly fuzz run pipeline`: see fuzz/README.md and `limitsurf_fuzz::pipeline`.

libfuzzer_sys::fuzz_target!(|data: &[u8]| limitsurf_fuzz::pipeline(data));
