#![no_main]
//! `cargo +nightly fuzz run obj`: see fuzz/README.md and `limitsurf_fuzz::obj`.

libfuzzer_sys::fuzz_target!(|data: &[u8]| limitsurf_fuzz::obj(data));
