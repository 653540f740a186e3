"""Test geometry made with numpy (float32 positions, uint32 indices) and the test scene:
a ground plane, a box and a sphere, seen from above at an angle."""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import List, Optional, Tuple

import numpy as np

from antumbra import Light, LightType, matrices


def plane(half: float) -> Tuple[np.ndarray, np.ndarray]:
    p = np.array([[-half, 0, -half], [-half, 0, half], [half, 0, half], [half, 0, -half]], np.float32)
    return p, np.array([[0, 1, 2], [0, 2, 3]], np.uint32)


def box(hx: float, hy: float, hz: float) -> Tuple[np.ndarray, np.ndarray]:
    """A closed box, outward counter-clockwise faces, 8 shared corners."""
    p = np.array([[x * hx, y * hy, z * hz] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)],
                 np.float32)
    # corner index = 4*(x>0) + 2*(y>0) + (z>0)
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    tris = [t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))]
    return p, np.array(tris, np.uint32)


def uv_sphere(radius: float, rings: int, segments: int) -> Tuple[np.ndarray, np.ndarray]:
    """A closed sphere: poles shared, seam welded (every edge has two triangles)."""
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

    tris = []
    for s in range(segments):
        tris.append((0, ring(1, s + 1), ring(1, s)))
        tris.append((south, ring(rings - 1, s), ring(rings - 1, s + 1)))
    for r in range(1, rings - 1):
        for s in range(segments):
            a, b, c, d = ring(r, s), ring(r, s + 1), ring(r + 1, s + 1), ring(r + 1, s)
            tris += [(a, b, c), (a, c, d)]
    return np.array(verts, np.float32), np.array(tris, np.uint32)


@dataclass
class TestScene:
    meshes: List[Tuple[np.ndarray, np.ndarray]] = field(default_factory=list)
    instances: List[Tuple[int, np.ndarray]] = field(default_factory=list)  # (mesh, model)
    view: np.ndarray = field(default_factory=lambda: np.identity(4))
    projection: np.ndarray = field(default_factory=lambda: np.identity(4))


def default_scene(width: int, height: int) -> TestScene:
    scene = TestScene()
    scene.meshes = [plane(4.0), box(0.6, 0.6, 0.6), uv_sphere(0.7, 10, 16)]
    scene.instances = [
        (0, np.identity(4)),
        (1, matrices.translation(-0.9, 0.6, 0.3) @ matrices.rotation((0, 1, 0), 0.5)),
        (2, matrices.translation(1.1, 1.2, -0.4)),
    ]
    scene.view = matrices.look_at((3.0, 4.0, 5.5), (0.0, 0.3, 0.0))
    scene.projection = matrices.perspective(0.9, width / height, 0.5, 30.0)
    return scene


def light_for(light_type: LightType) -> Optional[Light]:
    """A light of each type placed so that the box and sphere cast onto the plane."""
    if light_type == LightType.NONE:
        return None
    return {
        LightType.DIRECTIONAL: Light.directional((-0.4, -1.0, -0.3)),
        LightType.SPOT: Light.spot((2.0, 5.0, 1.5), (-0.35, -1.0, -0.3), 0.7, range=20.0),
        LightType.POINT: Light.point((0.5, 3.5, 1.0), range=20.0),
        LightType.AREA_RECT: Light.rect((1.0, 4.0, 1.0), (0.0, -1.0, 0.0), 0.8, 0.5),
        LightType.AREA_DISC: Light.disc((1.0, 4.0, 1.0), (0.0, -1.0, 0.0), 0.4),
        LightType.AREA_SPHERE: Light.sphere((1.0, 4.0, 1.0), 0.3),
    }[light_type]
