#![no_main]
//! `cargo +nightly fuzz run scheme_file`: see fuzz/README.md and `limitsurf_fuzz::scheme_file`.

libfuzzer_sys::fuzz_target!(|data: &[u8]| limitsurf_fuzz::scheme_file(data));
