"""Smooth spline surfaces through polygon meshes and scattered points.

The methods: globally G2 and G1 Coons B-spline patches (Shi et al.), G1 biquartic, bicubic and
IDW patches over a Hermite curve net (Xue, Demkowicz and Rachowicz) and C1 Clough-Tocher
surfaces (Sharma and Sha). `build` makes a surface from a `Mesh`, `build_points` from
scattered points; a `Result` evaluates, samples, checks and writes it. Refused input raises
`InputError` (a ValueError) with the message the command-line tool prints; warnings come as
`MeshsplineWarning`. `python3 -m meshspline.batch` builds many meshes on a Dask cluster.
"""

from ._meshspline import (
    InputError,
    Mesh,
    MeshsplineWarning,
    Result,
    __version__,
    build,
    build_points,
    read_mesh,
    read_result,
    repair,
)

__all__ = [
    "InputError",
    "Mesh",
    "MeshsplineWarning",
    "Result",
    "__version__",
    "build",
    "build_points",
    "read_mesh",
    "read_result",
    "repair",
]
