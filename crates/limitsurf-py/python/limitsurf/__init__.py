"""limitsurf: tuned Catmull-Clark subdivision surfaces, their exact limit surfaces, and
polygonizations without the polar artifact (Augsdörfer, Dodgson, Sabin, TR-689).

numpy in, numpy out. The names are the Rust library's and the command line's:

>>> import limitsurf
>>> cage = limitsurf.shape("figure-1")
>>> ev = limitsurf.Evaluator(cage, "bounded:lambda=0.9")
>>> ev.evaluate([0, 0], [0.25, 1e-9], [0.5, 1e-9])["position"].shape
(2, 3)

Bad input raises `LimitsurfError` (a `ValueError`) with the message the command line
prints; a file that cannot be read or written raises `OSError`.
"""

from ._limitsurf import (
    Evaluator,
    LimitsurfError,
    Mesh,
    RefinementPlan,
    Scheme,
    __version__,
    compare,
    methods,
    read,
    render,
    shape,
    tessellate,
    tune,
)

__all__ = [
    "Evaluator",
    "LimitsurfError",
    "Mesh",
    "RefinementPlan",
    "Scheme",
    "__version__",
    "compare",
    "from_trimesh",
    "methods",
    "read",
    "render",
    "shape",
    "tessellate",
    "to_pyvista",
    "to_trimesh",
    "tune",
]


def _require(package: str, purpose: str):
    import importlib

    try:
        return importlib.import_module(package)
    except ImportError as e:
        raise ImportError(
            f"{purpose} needs the '{package}' package, which is not installed "
            f"(pip install {package})"
        ) from e


def from_trimesh(mesh) -> Mesh:
    """A `Mesh` from a `trimesh.Trimesh` (its vertices and triangles)."""
    import numpy as np

    return Mesh(
        np.ascontiguousarray(mesh.vertices, dtype=np.float64),
        np.ascontiguousarray(mesh.faces, dtype=np.int64),
    )


def _triangles(mesh: Mesh):
    """The mesh's faces fanned into triangles, an (M, 3) int64 array."""
    import numpy as np

    tris = []
    for f in mesh.faces:
        tris.extend((f[0], f[i], f[i + 1]) for i in range(1, len(f) - 1))
    return np.asarray(tris, dtype=np.int64).reshape(-1, 3)


def to_trimesh(mesh: Mesh):
    """The mesh as a `trimesh.Trimesh`, n-gons fanned into triangles (trimesh holds
    triangles only)."""
    trimesh = _require("trimesh", "to_trimesh")
    return trimesh.Trimesh(vertices=mesh.vertices, faces=_triangles(mesh), process=False)


def _vtk_cells(mesh: Mesh):
    """The faces as VTK's flat cell array: each face's size, then its indices."""
    import numpy as np

    sizes = mesh.face_sizes
    cells = np.empty(len(sizes) + len(mesh.face_indices), dtype=np.int64)
    at = 0
    for size, f in zip(sizes, mesh.faces):
        cells[at] = size
        cells[at + 1 : at + 1 + size] = f
        at += 1 + size
    return cells


def to_pyvista(mesh: Mesh):
    """The mesh as a `pyvista.PolyData`, with its polygons kept as they are."""
    pv = _require("pyvista", "to_pyvista")
    return pv.PolyData(mesh.vertices, _vtk_cells(mesh))


Mesh.from_trimesh = staticmethod(from_trimesh)
Mesh.to_trimesh = to_trimesh
Mesh.to_pyvista = to_pyvista
