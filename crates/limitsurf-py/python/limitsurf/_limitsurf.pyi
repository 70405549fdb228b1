"""Type stubs of the compiled module (`limitsurf._limitsurf`)."""

from os import PathLike
from typing import Dict, List, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str

SchemeLike = Union["Scheme", str]
IntArray = npt.NDArray[np.int64]
FloatArray = npt.NDArray[np.float64]

class LimitsurfError(ValueError):
    """Bad input: the message is the one the command line prints."""

class Scheme:
    """A subdivision scheme by the command line's name: "catmull-clark" ("cc"),
    "bounded", "bounded:lambda=X", "bounded-2ring", "bounded-2ring:lambda=X" or
    "file:PATH"."""

    def __init__(self, name: str) -> None: ...
    @property
    def name(self) -> str: ...
    def analyze(self, valence: int, reach: Optional[str] = None) -> Dict[str, object]: ...

class Mesh:
    """A polygon mesh: (N, 3) float64 vertices and faces of any size."""

    def __init__(
        self,
        vertices: FloatArray,
        faces: Union[Sequence[Sequence[int]], IntArray],
        face_sizes: Optional[IntArray] = None,
        uvs: Optional[FloatArray] = None,
        uv_indices: Optional[IntArray] = None,
    ) -> None: ...
    @property
    def vertices(self) -> FloatArray: ...
    @property
    def uvs(self) -> Optional[FloatArray]: ...
    @property
    def uv_indices(self) -> Optional[IntArray]: ...
    @property
    def face_sizes(self) -> IntArray: ...
    @property
    def face_indices(self) -> IntArray: ...
    @property
    def faces(self) -> List[List[int]]: ...
    @property
    def normals(self) -> Optional[FloatArray]: ...
    @property
    def vertex_count(self) -> int: ...
    @property
    def face_count(self) -> int: ...
    def info(self) -> Dict[str, object]: ...
    def write(self, path: Union[str, PathLike]) -> None: ...
    def refine(
        self,
        levels: int,
        scheme: Optional[SchemeLike] = None,
        boundary: Optional[str] = None,
        crease_method: Optional[str] = None,
        triangles: Optional[str] = None,
        limit: bool = False,
        fvar: Optional[str] = None,
    ) -> "Mesh": ...
    @staticmethod
    def from_trimesh(mesh: object) -> "Mesh": ...
    def to_trimesh(self) -> object: ...
    def to_pyvista(self) -> object: ...

class Evaluator:
    """The exact limit surface of a mesh under a scheme."""

    def __init__(
        self,
        mesh: Mesh,
        scheme: Optional[SchemeLike] = None,
        boundary: Optional[str] = None,
        crease_method: Optional[str] = None,
        triangles: Optional[str] = None,
    ) -> None: ...
    def evaluate(
        self,
        face: Union[int, IntArray],
        u: Union[float, FloatArray],
        v: Union[float, FloatArray],
        derivatives: int = 1,
    ) -> Dict[str, npt.NDArray]: ...
    @property
    def face_count(self) -> int: ...
    @property
    def irregular_vertex_count(self) -> int: ...

class RefinementPlan:
    """A cage's refinement topology and stencils, built once and re-applied."""

    def __init__(
        self,
        mesh: Mesh,
        levels: int,
        scheme: Optional[SchemeLike] = None,
        boundary: Optional[str] = None,
        crease_method: Optional[str] = None,
        triangles: Optional[str] = None,
    ) -> None: ...
    def apply(self, values: FloatArray) -> FloatArray: ...
    def mesh(self, positions: FloatArray) -> Mesh: ...
    @property
    def vertex_count(self) -> int: ...
    @property
    def levels(self) -> int: ...

def read(path: Union[str, PathLike]) -> Mesh: ...
@overload
def shape(name: str) -> Mesh: ...
@overload
def shape(name: None = None) -> Dict[str, Tuple[int, int]]: ...
def tessellate(
    mesh: Mesh,
    method: str,
    levels: int = 3,
    scheme: Optional[SchemeLike] = None,
    ring_density: int = 1,
    boundary: Optional[str] = None,
    crease_method: Optional[str] = None,
    triangles: Optional[str] = None,
    fvar: Optional[str] = None,
) -> Dict[str, npt.NDArray]: ...
def methods() -> List[str]: ...
def compare(
    mesh: Mesh,
    levels: int = 3,
    scheme: Optional[SchemeLike] = None,
    ring_density: int = 1,
    boundary: Optional[str] = None,
    crease_method: Optional[str] = None,
    triangles: Optional[str] = None,
    methods: Optional[Sequence[str]] = None,
) -> Dict[str, object]: ...
def render(
    mesh: Mesh,
    method: Optional[str] = None,
    levels: int = 3,
    scheme: Optional[SchemeLike] = None,
    view: str = "three-quarter",
    focus: Optional[int] = None,
    shading: Optional[str] = None,
    edges: bool = False,
    color: Optional[str] = None,
    width: int = 800,
    height: int = 600,
    supersample: int = 3,
    ring_density: int = 1,
    boundary: Optional[str] = None,
    crease_method: Optional[str] = None,
    triangles: Optional[str] = None,
    output: Optional[Union[str, PathLike]] = None,
) -> npt.NDArray[np.uint8]: ...
def tune(
    valences: Union[str, Sequence[int]],
    family: str = "bounded",
    two_ring: bool = False,
    lambda_: Optional[float] = None,
    evaluations: Optional[int] = None,
) -> Dict[str, object]: ...
