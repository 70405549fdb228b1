//! The triangles the rasterizer draws and the shader colours: corners in camera space
//! and on the screen.

/// A vertex after the camera transform: camera-space position, normal and value.
#[derive(Debug, Clone, Copy)]
pub(crate) struct CamVertex {
    pub p: [f64; 3],
    pub n: [f64; 3],
    pub value: f64,
}

/// A triangle clipped to the near plane and projected: screen x, y (in samples) and
/// camera depth per corner, the corners' attributes, and its flat normal.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ScreenTriangle {
    pub s: [[f64; 3]; 3],
    pub v: [CamVertex; 3],
    pub flat: [f64; 3],
    pub face_value: f64,
}
