//! One triangle primitive as a glTF 2.0 asset: the binary buffer with one view and one
//! accessor per attribute, the JSON that describes them, and the two containers (GLB,
//! and JSON with the buffer embedded as a base64 data URI).

use super::GltfForm;
use crate::{Error, Result};
use serde_json::{json, Map, Value};

/// glTF's `componentType` codes and buffer-view targets (the WebGL enums).
const FLOAT: u32 = 5126;
const UNSIGNED_SHORT: u32 = 5123;
const UNSIGNED_INT: u32 = 5125;
const ARRAY_BUFFER: u32 = 34962;
const ELEMENT_ARRAY_BUFFER: u32 = 34963;
const TRIANGLES: u32 = 4;
/// The accessor type of 1, 2 and 3 values per vertex.
const TYPES: [&str; 3] = ["SCALAR", "VEC2", "VEC3"];

/// One per-vertex attribute of f32 values.
#[derive(Debug)]
pub(super) struct Attribute {
    /// The glTF semantic: `POSITION`, `NORMAL`, `TEXCOORD_0`, or `_NAME` for ours.
    pub name: &'static str,
    /// Values per vertex: 1, 2 or 3 (`SCALAR`, `VEC2`, `VEC3`).
    pub width: usize,
    /// `width` values per vertex, all finite.
    pub values: Vec<f32>,
}

/// A triangle list over `vertex_count` vertices.
#[derive(Debug)]
pub(super) struct Primitive {
    pub vertex_count: usize,
    pub attributes: Vec<Attribute>,
    /// Three vertex indices per triangle, counter-clockwise.
    pub indices: Vec<u32>,
    /// What the mesh's `extras` say (the meaning of our own attributes).
    pub extras: Value,
}

/// The largest vertex count whose indices avoid the primitive-restart value (the
/// all-ones index, which glTF forbids in a triangle list).
pub(super) const MAX_VERTICES: usize = u32::MAX as usize;

/// The asset's bytes in the given form.
pub(super) fn encode(primitive: &Primitive, form: GltfForm) -> Result<Vec<u8>> {
    if primitive.indices.is_empty() || primitive.vertex_count == 0 {
        // glTF accessors must have at least one element.
        return Err(Error::invalid(
            "mesh",
            "has no triangles; a glTF file needs at least one",
        ));
    }
    let (json, buffer) = describe(primitive, form);
    match form {
        GltfForm::Binary => glb(&json, &buffer),
        GltfForm::Embedded => Ok(json),
    }
}

/// The JSON document and the binary buffer (padded to 4 bytes).
fn describe(primitive: &Primitive, form: GltfForm) -> (Vec<u8>, Vec<u8>) {
    let mut buffer = Vec::new();
    let mut views = Vec::new();
    let mut accessors = Vec::new();
    let mut attributes = Map::new();
    let mut add_view = |buffer: &mut Vec<u8>, bytes: &[u8], target: u32| {
        let offset = buffer.len();
        buffer.extend_from_slice(bytes);
        buffer.resize(buffer.len().next_multiple_of(4), 0);
        views.push(json!({
            "buffer": 0,
            "byteOffset": offset,
            "byteLength": bytes.len(),
            "target": target,
        }));
        views.len() - 1
    };
    for a in &primitive.attributes {
        let bytes: Vec<u8> = a.values.iter().flat_map(|x| x.to_le_bytes()).collect();
        let view = add_view(&mut buffer, &bytes, ARRAY_BUFFER);
        let mut accessor = json!({
            "bufferView": view,
            "componentType": FLOAT,
            "count": primitive.vertex_count,
            "type": TYPES.get(a.width - 1),
        });
        if a.name == "POSITION" {
            let (min, max) = bounds(&a.values, a.width);
            accessor["min"] = json!(min);
            accessor["max"] = json!(max);
        }
        accessors.push(accessor);
        attributes.insert(a.name.to_string(), json!(accessors.len() - 1));
    }
    // Indices in 16 bits when every index fits below the restart value 0xFFFF.
    let (bytes, component): (Vec<u8>, u32) = if primitive.vertex_count <= 0xFFFF {
        let bytes = primitive.indices.iter();
        (
            bytes.flat_map(|&i| (i as u16).to_le_bytes()).collect(),
            UNSIGNED_SHORT,
        )
    } else {
        let bytes = primitive.indices.iter();
        (bytes.flat_map(|&i| i.to_le_bytes()).collect(), UNSIGNED_INT)
    };
    let view = add_view(&mut buffer, &bytes, ELEMENT_ARRAY_BUFFER);
    accessors.push(json!({
        "bufferView": view,
        "componentType": component,
        "count": primitive.indices.len(),
        "type": "SCALAR",
    }));
    let mut buffer_json = json!({ "byteLength": buffer.len() });
    if form == GltfForm::Embedded {
        let uri = format!(
            "data:application/octet-stream;base64,{}",
            crate::io::base64::encode(&buffer)
        );
        buffer_json["uri"] = json!(uri);
    }
    let mut mesh = json!({
        "name": "limitsurf",
        "primitives": [{
            "attributes": attributes,
            "indices": accessors.len() - 1,
            "mode": TRIANGLES,
        }],
    });
    if primitive.extras.is_object() {
        mesh["extras"] = primitive.extras.clone();
    }
    let document = json!({
        "asset": {
            "version": "2.0",
            "generator": concat!("limitsurf ", env!("CARGO_PKG_VERSION")),
        },
        "scene": 0,
        "scenes": [{ "nodes": [0] }],
        "nodes": [{ "mesh": 0 }],
        "meshes": [mesh],
        "buffers": [buffer_json],
        "bufferViews": views,
        "accessors": accessors,
    });
    // A `Value` always serializes (its map keys are strings).
    let json = serde_json::to_vec(&document).unwrap_or_default();
    (json, buffer)
}

/// Per-component minimum and maximum, as glTF requires for `POSITION` (of the f32
/// values written, so that the validator's check is exact).
fn bounds(values: &[f32], width: usize) -> (Vec<f64>, Vec<f64>) {
    let mut min = vec![f64::INFINITY; width];
    let mut max = vec![f64::NEG_INFINITY; width];
    for v in values.chunks_exact(width) {
        for k in 0..width {
            min[k] = min[k].min(f64::from(v[k]));
            max[k] = max[k].max(f64::from(v[k]));
        }
    }
    (min, max)
}

/// The GLB container: a 12-byte header, the JSON chunk (padded with spaces) and the
/// BIN chunk (the buffer, already padded with zeros).
fn glb(json: &[u8], buffer: &[u8]) -> Result<Vec<u8>> {
    let json_length = json.len().next_multiple_of(4);
    let total = 12 + 8 + json_length + 8 + buffer.len();
    let Ok(total32) = u32::try_from(total) else {
        return Err(Error::Unsupported(format!(
            "the GLB would be {total} bytes, and GLB's length fields are 32-bit \
             (at most 4 GiB); write .gltf instead"
        )));
    };
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&total32.to_le_bytes());
    // Both chunk lengths are below `total`, so they fit too.
    out.extend_from_slice(&(json_length as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(json);
    out.resize(20 + json_length, b' ');
    out.extend_from_slice(&(buffer.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(buffer);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_empty_primitive_is_refused() {
        let p = Primitive {
            vertex_count: 0,
            attributes: Vec::new(),
            indices: Vec::new(),
            extras: Value::Null,
        };
        let e = encode(&p, GltfForm::Binary).err().map(|e| e.to_string());
        assert!(e.unwrap_or_default().contains("no triangles"));
    }
}
