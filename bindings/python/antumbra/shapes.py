"""Small meshes made with numpy, for samples, tests and first scripts: each returns
(positions float32 N x 3, indices uint32 M x 3), counter-clockwise seen from outside."""
from __future__ import annotations

import math
from typing import List, Tuple

import numpy as np
import numpy.typing as npt

MeshArrays = Tuple[npt.NDArray[np.float32], npt.NDArray[np.uint32]]


def plane(half: float) -> MeshArrays:
    """A square in y = 0 from -half to half in x and z, facing +y (open: one layer)."""
    p = np.array([[-half, 0, -half], [-half, 0, half], [half, 0, half], [half, 0, -half]],
                 np.float32)
    return p, np.array([[0, 1, 2], [0, 2, 3]], np.uint32)


def box(hx: float, hy: float, hz: float) -> MeshArrays:
    """A closed box of half-extents (hx, hy, hz) centred at the origin, 8 shared corners."""
    p = np.array([[x * hx, y * hy, z * hz] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)],
                 np.float32)
    # corner index = 4*(x>0) + 2*(y>0) + (z>0)
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    tris = [t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))]
    return p, np.array(tris, np.uint32)


def uv_sphere(radius: float, rings: int, segments: int, *, open_rings: int = 0) -> MeshArrays:
    """A sphere, poles shared and seam welded, closed unless `open_rings` > 0 leaves out
    that many rings of quads around the south pole (an open mesh: a bowl)."""
    if rings < 2 or segments < 3:
        raise ValueError("uv_sphere needs rings >= 2 and segments >= 3")
    verts = [(0.0, radius, 0.0)]
    for r in range(1, rings):
        theta = math.pi * r / rings
        for s in range(segments):
            phi = 2 * math.pi * s / segments
            verts.append((radius * math.sin(theta) * math.cos(phi), radius * math.cos(theta),
                          radius * math.sin(theta) * math.sin(phi)))
    verts.append((0.0, -radius, 0.0))
    south = len(verts) - 1

    def ring(r: int, s: int) -> int:
        return 1 + (r - 1) * segments + s % segments

    tris: List[Tuple[int, int, int]] = []
    for s in range(segments):
        tris.append((0, ring(1, s + 1), ring(1, s)))
        if open_rings == 0:
            tris.append((south, ring(rings - 1, s), ring(rings - 1, s + 1)))
    for r in range(1, rings - 1 - max(0, open_rings - 1)):
        for s in range(segments):
            a, b, c, d = ring(r, s), ring(r, s + 1), ring(r + 1, s + 1), ring(r + 1, s)
            tris += [(a, b, c), (a, c, d)]
    return np.array(verts, np.float32), np.array(tris, np.uint32)
