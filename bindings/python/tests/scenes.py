"""Test geometry made with numpy (float32 positions, uint32 indices) and the test scene:
a ground plane, a box and a sphere, seen from above at an angle."""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import List, Optional, Tuple

import numpy as np

from antumbra import Light, LightType, matrices


from antumbra.shapes import box, plane, uv_sphere  # noqa: E402,F401  (the tests' geometry)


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
