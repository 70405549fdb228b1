//! Checking written glTF files: the Khronos validator (through `web/validate-gltf.mjs`)
//! and a minimal reader of our own (GLB framing, the embedded buffer, accessors), so
//! that the tests compare what was written with what was meant. Shared by the library's
//! and the command line's tests (the latter include it by path).
#![allow(dead_code)]

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The repository's root.
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Run the Khronos glTF validator on `files` and return its summary of each (the
/// script's JSON lines), after asserting that none has an error or a warning. Panics,
/// failing the test, when Node or the validator is missing: never passes quietly.
pub fn validate(files: &[PathBuf]) -> Vec<Value> {
    let (summaries, success) = report(files);
    for s in &summaries {
        assert_eq!(s["numErrors"], 0, "{s}");
        assert_eq!(s["numWarnings"], 0, "{s}");
    }
    assert!(success, "validator: {summaries:?}");
    summaries
}

/// The validator's summary of each file, and whether it passed them all (no error, no
/// warning). Panics when Node or the validator is missing.
pub fn report(files: &[PathBuf]) -> (Vec<Value>, bool) {
    let root = repo_root();
    let script = root.join("web/validate-gltf.mjs");
    let package = root.join("web/node_modules/gltf-validator/package.json");
    assert!(
        package.is_file(),
        "the Khronos glTF validator is not installed ({} is missing); run \
         `npm ci --prefix web` (scripts/test does)",
        package.display()
    );
    let output = Command::new("node").arg(&script).args(files).output();
    let output = output.unwrap_or_else(|e| {
        panic!(
            "cannot run `node` ({e}); install Node.js and run `npm ci --prefix web` to \
             validate glTF files"
        )
    });
    let stdout = String::from_utf8_lossy(&output.stdout);
    let summaries: Vec<Value> = stdout
        .lines()
        .map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("{e}: {l}")))
        .collect();
    assert_eq!(
        summaries.len(),
        files.len(),
        "validator output: {stdout}\nstderr: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    (summaries, output.status.success())
}

/// A glTF file read back: its JSON and its binary buffer.
pub struct Asset {
    pub json: Value,
    pub buffer: Vec<u8>,
}

impl Asset {
    /// Parse a `.glb` or a `.gltf` with an embedded buffer, checking the framing: the
    /// GLB header's length, 4-byte chunk lengths, the chunk types, and the buffer's
    /// `byteLength`.
    pub fn read(path: &Path) -> Asset {
        let bytes = std::fs::read(path).unwrap();
        let asset = if bytes.starts_with(b"glTF") {
            let word = |at: usize| u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap());
            assert_eq!(word(4), 2, "GLB version");
            assert_eq!(word(8) as usize, bytes.len(), "GLB length");
            let json_length = word(12) as usize;
            assert_eq!(json_length % 4, 0);
            assert_eq!(&bytes[16..20], b"JSON");
            let json = serde_json::from_slice(&bytes[20..20 + json_length]).unwrap();
            let bin = 20 + json_length;
            let bin_length = word(bin) as usize;
            assert_eq!(bin_length % 4, 0);
            assert_eq!(&bytes[bin + 4..bin + 8], b"BIN\0");
            assert_eq!(bin + 8 + bin_length, bytes.len(), "BIN chunk ends the file");
            let buffer = bytes[bin + 8..].to_vec();
            Asset { json, buffer }
        } else {
            let json: Value = serde_json::from_slice(&bytes).unwrap();
            let uri = json["buffers"][0]["uri"].as_str().unwrap().to_string();
            let data = uri
                .strip_prefix("data:application/octet-stream;base64,")
                .expect("an embedded buffer");
            Asset {
                buffer: decode_base64(data),
                json,
            }
        };
        assert_eq!(asset.json["asset"]["version"], "2.0");
        assert_eq!(
            asset.json["buffers"][0]["byteLength"].as_u64(),
            Some(asset.buffer.len() as u64)
        );
        asset
    }

    /// The primitive's accessor of attribute `name` (or `indices`), if present.
    fn accessor(&self, name: &str) -> Option<&Value> {
        let primitive = &self.json["meshes"][0]["primitives"][0];
        let index = if name == "indices" {
            &primitive["indices"]
        } else {
            &primitive["attributes"][name]
        };
        self.json["accessors"].get(index.as_u64()? as usize)
    }

    /// The number of elements of attribute `name`.
    pub fn count(&self, name: &str) -> Option<u64> {
        self.accessor(name)?["count"].as_u64()
    }

    /// The f32 components of attribute `name`, in order.
    pub fn floats(&self, name: &str) -> Option<Vec<f32>> {
        let (accessor, bytes) = self.data(name)?;
        assert_eq!(accessor["componentType"], 5126, "{name} is FLOAT");
        Some(
            bytes
                .chunks_exact(4)
                .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
                .collect(),
        )
    }

    /// The triangle indices, whatever their component type.
    pub fn indices(&self) -> Vec<u32> {
        let (accessor, bytes) = self.data("indices").unwrap();
        match accessor["componentType"].as_u64() {
            Some(5123) => bytes
                .chunks_exact(2)
                .map(|c| u32::from(u16::from_le_bytes([c[0], c[1]])))
                .collect(),
            Some(5125) => bytes
                .chunks_exact(4)
                .map(|c| u32::from_le_bytes(c.try_into().unwrap()))
                .collect(),
            other => panic!("index component type {other:?}"),
        }
    }

    /// The accessor and its bytes (the view's, cut to the accessor's size).
    fn data(&self, name: &str) -> Option<(&Value, &[u8])> {
        let accessor = self.accessor(name)?;
        let view = &self.json["bufferViews"][accessor["bufferView"].as_u64()? as usize];
        let offset = view["byteOffset"].as_u64().unwrap_or(0) as usize
            + accessor["byteOffset"].as_u64().unwrap_or(0) as usize;
        let width = match accessor["type"].as_str()? {
            "SCALAR" => 1,
            "VEC2" => 2,
            "VEC3" => 3,
            t => panic!("type {t}"),
        };
        let size = match accessor["componentType"].as_u64()? {
            5123 => 2,
            _ => 4,
        };
        let length = accessor["count"].as_u64()? as usize * width * size;
        assert!(length <= view["byteLength"].as_u64()? as usize);
        Some((accessor, &self.buffer[offset..offset + length]))
    }
}

/// Standard base64 with padding.
pub fn decode_base64(text: &str) -> Vec<u8> {
    let digit = |c: u8| match c {
        b'A'..=b'Z' => c - b'A',
        b'a'..=b'z' => c - b'a' + 26,
        b'0'..=b'9' => c - b'0' + 52,
        b'+' => 62,
        b'/' => 63,
        _ => panic!("not base64: {c}"),
    };
    let mut out = Vec::new();
    for chunk in text.as_bytes().chunks(4) {
        let data: Vec<u8> = chunk.iter().copied().filter(|&c| c != b'=').collect();
        let n = data
            .iter()
            .enumerate()
            .fold(0u32, |n, (k, &c)| n | u32::from(digit(c)) << (18 - 6 * k));
        out.extend_from_slice(&n.to_be_bytes()[1..data.len()]);
    }
    out
}
