from ._limitsurf import (
    Evaluator as Evaluator,
    LimitsurfError as LimitsurfError,
    Mesh as Mesh,
    RefinementPlan as RefinementPlan,
    Scheme as Scheme,
    __version__ as __version__,
    compare as compare,
    methods as methods,
    read as read,
    render as render,
    shape as shape,
    tessellate as tessellate,
    tune as tune,
)

def from_trimesh(mesh: object) -> Mesh: ...
def to_trimesh(mesh: Mesh) -> object: ...
def to_pyvista(mesh: Mesh) -> object: ...
