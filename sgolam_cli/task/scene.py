"""A scene ready for the task: layout, navigation map, renderer and kinematic body, loaded once."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np

from sgolam_cli.embodiment import MULTION_CAMERA, CameraSpec
from sgolam_cli.errors import InputError
from sgolam_cli.sim.body import KinematicBody, layout_body
from sgolam_cli.sim.renderer import SceneRenderer
from sgolam_cli.world.dataset.episodes import CATEGORY_IDS, Goal
from sgolam_cli.world.layout import Layout
from sgolam_cli.world.nav.navigation import NavigationMap
from sgolam_cli.world.scene_store import load_layout, scene_files


class LoadedScene:
    """Everything the task needs of one scene. Create it inside the process that renders."""

    def __init__(self, scene_id: str, layout: Layout, model: mujoco.MjModel | None = None,
                 camera: CameraSpec = MULTION_CAMERA):
        self.scene_id, self.layout, self.camera = scene_id, layout, camera
        self.nav = NavigationMap(layout.free_floor())
        self.body: KinematicBody = layout_body(layout, radius=self.nav.agent_radius)
        self.renderer = SceneRenderer(model, camera) if model is not None else None

    @classmethod
    def from_disk(cls, root: str | Path, scene_id: str, camera: CameraSpec = MULTION_CAMERA,
                  render: bool = True) -> LoadedScene:
        """Load a scene folder; without render, observations carry no images (for planning tests)."""
        layout = load_layout(root, scene_id)
        return cls(scene_id, layout, compile_scene(root, scene_id) if render else None, camera)

    def place_cylinders(self, cylinders: tuple[Goal, ...]) -> None:
        self.body.set_cylinders([(c.position[0], c.position[1], c.radius) for c in cylinders])
        if self.renderer is not None:
            self.renderer.place_cylinders({CATEGORY_IDS[c.category]: c.position[:2] for c in cylinders})

    def render(self, position: np.ndarray, yaw: float) -> tuple[np.ndarray | None, np.ndarray | None]:
        if self.renderer is None:
            return None, None
        return self.renderer.render(position, yaw)

    def close(self) -> None:
        if self.renderer is not None:
            self.renderer.close()
            self.renderer = None


def compile_scene(root: str | Path, scene_id: str, files: tuple[Path, list[str]] | None = None) -> mujoco.MjModel:
    """The compiled model of a scene's checked scene.xml, with MuJoCo's complaint as bad input.
    ``files``: its ``scene_store.scene_files``, when the caller checked them already."""
    xml = (files or scene_files(root, scene_id))[0]
    try:
        return mujoco.MjModel.from_xml_path(str(xml))
    except ValueError as e:
        raise InputError(xml, f"MJCF does not compile: {str(e).splitlines()[0]}",
                         fix=f"regenerate the scene {scene_id}") from None
