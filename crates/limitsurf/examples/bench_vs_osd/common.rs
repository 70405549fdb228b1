//! What every section shares: timing, medians, the machine, and handing a mesh to the
//! OpenSubdiv oracle.

use super::oracle;
use limitsurf::mesh::PolyMesh;
use serde_json::Value;
use std::time::Instant;

pub type Error = Box<dyn std::error::Error>;

/// OpenSubdiv's name of the boundary rule limitsurf's options default to.
pub const OSD_BOUNDARY: &str = "edge-only";

pub fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n == 0 {
        return f64::NAN;
    }
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Seconds since `t0`.
pub fn since(t0: Instant) -> f64 {
    t0.elapsed().as_secs_f64()
}

pub fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown".to_string())
}

/// The mesh as the oracle harness takes it: plain arrays.
pub fn arrays(mesh: &PolyMesh) -> (Vec<[f64; 3]>, Vec<Vec<u32>>) {
    let positions = (0..mesh.vertex_count()).map(|v| mesh.position(v)).collect();
    let faces = mesh.faces().map(<[u32]>::to_vec).collect();
    (positions, faces)
}

/// `mesh` as an OBJ file for the oracle, removed when the guard drops.
pub fn write_obj(mesh: &PolyMesh) -> Result<oracle::TempFile, String> {
    let obj = oracle::scratch_file("bench-mesh", "obj")?;
    limitsurf::io::write_mesh(&obj.0, mesh).map_err(|e| format!("cannot write the mesh: {e}"))?;
    Ok(obj)
}

/// One JSON line of the oracle, parsed.
pub fn parse_json(line: &str) -> Result<Value, String> {
    serde_json::from_str(line).map_err(|e| format!("oracle JSON {line:?}: {e}"))
}

/// The number `key` of an oracle JSON object.
pub fn num(raw: &Value, key: &str) -> Result<f64, String> {
    raw[key]
        .as_f64()
        .ok_or_else(|| format!("oracle JSON has no number {key:?}: {raw}"))
}

/// Bytes of a mesh's positions (f64) and face arrays (u32 sizes and indices), what a
/// caller holds before asking for a surface.
pub fn base_bytes(mesh: &PolyMesh) -> usize {
    8 * mesh.positions.len() + 4 * (mesh.face_sizes.len() + mesh.face_vertices.len())
}
