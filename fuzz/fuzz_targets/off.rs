#![no_main]
//! `cargo +nightly fuzz run off`: see fuzz/README.md and `limitsurf_fuzz::off`.

libfuzzer_sys::fuzz_target!(|data: &[u8]| limitsurf_fuzz::off(data));
