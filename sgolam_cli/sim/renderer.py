"""Offscreen RGB-D rendering of a scene from the agent's camera: one render pass per frame.

Each frame places the ``agent`` mocap body, updates kinematics and the camera, renders once and
reads colour and depth from the same framebuffer (exact because anti-aliasing is off in our
scenes). Depth is converted from the OpenGL buffer to metric z-depth along the camera axis the way
``mujoco.Renderer`` does, then clipped to [0, max_depth]. In a scene with depth holes (the
realistic style's ``depth_holes``, flagged in scene.xml) a pixel where nothing was drawn reads 0,
as Habitat reads Matterport3D's mesh holes: such a scene's far plane lies beyond the house, so
only its holes (window panes, which MuJoCo draws transparent and without depth) show background.
The visual-only fixtures of the realistic style (group ``VISUAL_GROUP``) are drawn too.

The camera is the one a ``CameraSpec`` describes: the scene's camera is set to its field of view
and height when they differ from what scene.xml was built with, so the images agree with what
``TaskInfo`` tells the agent.

The renderer takes its GL context from the backend ``sgolam_cli.sim.gl_backend`` chose (choosing
one first if nobody did), whatever mujoco bound at import, through ``gl_context``, which keeps a
closed renderer's context for the next one (a scene switch) and says what it runs on
(``gl_info``: GL vendor, renderer, version). Create renderers in the process that renders: a GL
context does not survive ``fork``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import mujoco
import numpy as np

from sgolam_cli.embodiment import MULTION_CAMERA, CameraSpec
from sgolam_cli.sim import gl_context
from sgolam_cli.sim.gl_backend import GLBackendError, context_class
from sgolam_cli.sim.hidden_geoms import HiddenGeoms
from sgolam_cli.world.mjcf.builder import AGENT_BODY, AGENT_CAMERA, CYLINDER_NAMES, DEPTH_HOLES_FLAG, PARK_Z, VISUAL_GROUP

_SAME = 1e-6  # a camera value this close to the compiled one is left as compiled (bit-exact images)


class SceneRenderer:
    """Renders RGB and depth images of one compiled scene from the agent's camera.

    Args:
        model: a model compiled from a scene.xml of ``sgolam_cli.world.mjcf.builder``; its agent camera
            is set to the spec's field of view and height, so the renderer owns the model (give
            two renderers of different cameras a model each, as LoadedScene compiles one).
        camera: the sensor: image size [px] (at most the model's offscreen buffer), horizontal
            field of view, height above the floor and depth clip (within the far plane).
        skip_hidden: leave out of each frame the geoms that cannot show a pixel of it
            (``sim.hidden_geoms``): the same frame to the bit, drawn faster. Off only to measure it.

    The GL context is taken here (``gl_context.acquire``: one per live renderer); call
    :meth:`close` when done, which hands it on to the next renderer, or use the renderer as a
    context manager.
    """

    def __init__(self, model: mujoco.MjModel, camera: CameraSpec = MULTION_CAMERA, skip_hidden: bool = True):
        self._gl = None
        self._con = None
        self.gl_info: dict[str, str] = {}  # GL_VENDOR, GL_RENDERER, GL_VERSION of its context
        width, height = int(camera.width), int(camera.height)
        buf_w, buf_h = model.vis.global_.offwidth, model.vis.global_.offheight
        if width > buf_w or height > buf_h:
            raise ValueError(f"image {width}x{height} exceeds the scene's offscreen buffer "
                             f"{buf_w}x{buf_h}; rebuild the scene with image_size=({width}, {height})")
        self.model, self.camera, self.width, self.height = model, camera, width, height
        self.data = mujoco.MjData(model)
        self._agent_mocap = _mocap_id(model, AGENT_BODY)
        self._cylinder_mocap = [_mocap_id(model, name) for name in CYLINDER_NAMES]
        self.cylinder_geoms = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name) for name in CYLINDER_NAMES]
        camera_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, AGENT_CAMERA)
        if camera_id < 0:
            raise ValueError(f"the model has no camera named {AGENT_CAMERA!r}")
        _set_camera(model, camera_id, camera)
        self._camera = mujoco.MjvCamera()
        self._camera.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self._camera.fixedcamid = camera_id
        self._option = mujoco.MjvOption()
        self._option.geomgroup[VISUAL_GROUP] = 1
        # Hidden geoms are moved, frame by frame, to a group the option does not draw.
        undrawn = np.flatnonzero(np.asarray(self._option.geomgroup) == 0)
        self._hidden = (HiddenGeoms(model, camera_id, width, height, np.asarray(self._option.geomgroup))
                        if skip_hidden and undrawn.size else None)
        self._skipped_group = int(undrawn[-1]) if undrawn.size else -1
        self._groups = model.geom_group.copy()
        self._depth_holes = _has_depth_holes(model)
        self._scene = mujoco.MjvScene(model, maxgeom=model.ngeom + 16)
        for flag in (mujoco.mjtRndFlag.mjRND_SHADOW, mujoco.mjtRndFlag.mjRND_REFLECTION,
                     mujoco.mjtRndFlag.mjRND_SKYBOX, mujoco.mjtRndFlag.mjRND_FOG,
                     mujoco.mjtRndFlag.mjRND_HAZE):
            self._scene.flags[flag] = False
        self._rect = mujoco.MjrRect(0, 0, self.width, self.height)
        self._rgb = np.empty((self.height, self.width, 3), np.uint8)
        self._depth = np.empty((self.height, self.width), np.float32)
        self._depth_work = np.empty((self.height, self.width), np.float64)
        self._depth_coefs = _depth_coefficients(model)
        self._open_context()
        self.park_cylinders()

    def _open_context(self) -> None:
        try:
            self._gl = gl_context.acquire(self.width, self.height)
            self._con = mujoco.MjrContext(self.model, mujoco.mjtFontScale.mjFONTSCALE_50)
        except Exception as e:  # the GL stack reports missing pieces with many exception types
            if self._gl is not None:  # a context that failed is not kept for the next renderer
                self._gl.free()
                self._gl = None
            if isinstance(e, GLBackendError):
                raise
            raise GLBackendError(f"cannot create an OpenGL context ({context_class().__module__}): {e}") from e
        self.gl_info = gl_context.describe()
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._con)
        self._con.readDepthMap = mujoco.mjtDepthMap.mjDEPTH_ZEROFAR

    # --- scene state ---

    def place_agent(self, position_xy: tuple[float, float], yaw: float) -> None:
        """Puts the agent's body at (x, y) on the floor [m], heading yaw [rad] (0 = +x, CCW)."""
        self.data.mocap_pos[self._agent_mocap] = (position_xy[0], position_xy[1], 0.0)
        self.data.mocap_quat[self._agent_mocap] = (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))

    def place_cylinders(self, positions: Mapping[int | str, tuple[float, float]],
                        park_others: bool = True) -> None:
        """Stands cylinders on the floor at (x, y) [m], keyed by category id or body name.

        Args:
            positions: {category id (0..7) or name ("cylinder_red"): (x, y)}.
            park_others: move every cylinder not in positions out of sight.
        """
        if park_others:
            self.park_cylinders()
        for key, (x, y) in positions.items():
            self.data.mocap_pos[self._cylinder_mocap[_category_id(key)]] = (x, y, 0.0)

    def park_cylinders(self) -> None:
        """Moves every cylinder out of sight, below the floor."""
        for k, mocap in enumerate(self._cylinder_mocap):
            self.data.mocap_pos[mocap] = (k, 0.0, PARK_Z)

    # --- rendering ---

    def render(self, position_xy: tuple[float, float], yaw: float) -> tuple[np.ndarray, np.ndarray]:
        """Returns (rgb uint8 HxWx3, depth float32 HxW [m], clipped to [0, max_depth]; 0 at a depth
        hole) seen from a pose.

        Args:
            position_xy: the agent's position on the floor [m].
            yaw: the agent's heading [rad], counter-clockwise from +x.
        """
        self._draw(position_xy, yaw, segmentation=False)
        mujoco.mjr_readPixels(self._rgb, self._depth, self._rect, self._con)
        near_term, offset = self._depth_coefs
        buffer, work = self._depth[::-1], self._depth_work
        # In float64 like mujoco.Renderer, in place: the same values as (d / (b + c)).clip(...).
        np.add(buffer, offset, out=work, dtype=np.float64)
        np.divide(near_term, work, out=work)
        np.clip(work, 0.0, self.camera.max_depth, out=work)
        depth = work.astype(np.float32)
        if self._depth_holes:
            depth[buffer == 0] = 0.0  # nothing drawn: the buffer kept its clear value (reversed Z)
        return self._rgb[::-1].copy(), depth

    def drawn_geoms(self) -> int:
        """How many geoms the last frame drew (the others could not show in it)."""
        return int(self._scene.ngeom)

    def last_z_depth(self, rows: slice, cols: slice) -> np.ndarray:
        """The z-depth [m] of the last ``render()`` frame in a block of the image (row 0 at the
        top), unclipped: the far plane where nothing was drawn. The frame is not changed."""
        near_term, offset = self._depth_coefs
        buffer = self._depth[::-1][rows, cols]
        return near_term / (buffer.astype(np.float64) + offset)

    def render_segmentation(self, position_xy: tuple[float, float], yaw: float) -> np.ndarray:
        """Returns the geom id seen at each pixel (int32 HxW, -1 for none). For tests and oracles."""
        self._draw(position_xy, yaw, segmentation=True)
        mujoco.mjr_readPixels(self._rgb, None, self._rect, self._con)
        seg = self._rgb[::-1].astype(np.int32)
        seg = seg[..., 0] + (seg[..., 1] << 8) + (seg[..., 2] << 16)
        n = self._scene.ngeom
        lookup = np.full(n + 1, -1, np.int32)  # segid + 1 -> geom id; 0 is background
        for g in self._scene.geoms[:n]:
            if g.segid >= 0 and g.objtype == mujoco.mjtObj.mjOBJ_GEOM:
                lookup[g.segid + 1] = g.objid
        return lookup[np.minimum(seg, n)]

    def _draw(self, position_xy: tuple[float, float], yaw: float, segmentation: bool) -> None:
        if self._con is None:
            raise RuntimeError("the renderer was closed")
        self.place_agent(position_xy, yaw)
        mujoco.mj_kinematics(self.model, self.data)
        mujoco.mj_camlight(self.model, self.data)
        if self._hidden is not None:
            self.model.geom_group[:] = np.where(self._hidden.find(self.data), self._skipped_group, self._groups)
        mujoco.mjv_updateScene(self.model, self.data, self._option, None, self._camera,
                               mujoco.mjtCatBit.mjCAT_ALL, self._scene)
        self.model.geom_group[:] = self._groups  # the scene is built: the model is left as compiled
        self._scene.flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = segmentation
        self._scene.flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = segmentation
        self._gl.make_current()
        mujoco.mjr_render(self._rect, self._scene, self._con)

    # --- lifetime ---

    def close(self) -> None:
        """Frees the GL resources; the renderer cannot render afterwards."""
        if self._con is not None:
            if self._gl is not None:
                self._gl.make_current()
            self._con.free()
            self._con = None
        if self._gl is not None:
            gl_context.release(self._gl, self.width, self.height)  # for the next renderer: far faster than a new one
            self._gl = None

    def __enter__(self) -> SceneRenderer:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:  # interpreter shutdown may have torn down the GL modules
            pass


def _set_camera(model: mujoco.MjModel, camera_id: int, camera: CameraSpec) -> None:
    """Gives the compiled agent camera the spec's vertical FOV and height (the camera sits on the
    agent body, whose origin is on the floor); refuses a depth clip beyond the far plane."""
    far = model.vis.map.zfar * model.stat.extent
    if not 0 < camera.max_depth <= far:
        raise ValueError(f"max_depth {camera.max_depth} m is outside (0, {far:.1f}], the scene's far plane")
    if not 0 < camera.hfov_deg < 180:
        raise ValueError(f"hfov_deg {camera.hfov_deg} is outside (0, 180)")
    fovy = camera.fovy_deg()
    if abs(model.cam_fovy[camera_id] - fovy) > _SAME:
        model.cam_fovy[camera_id] = fovy
    if abs(model.cam_pos[camera_id][2] - camera.height_m) > _SAME:
        model.cam_pos[camera_id][2] = camera.height_m


def _depth_coefficients(model: mujoco.MjModel) -> tuple[float, float]:
    """(d, c) with metric z-depth = d / (buffer + c), as mujoco.Renderer computes them.

    The buffer holds reversed-Z depth (mjDEPTH_ZEROFAR); near and far planes are
    vis.map.znear/zfar times stat.extent. Coefficients in float32 like glFrustum's.
    """
    extent = model.stat.extent
    znear = np.float32(model.vis.map.znear * extent)
    zfar = np.float32(model.vis.map.zfar * extent)
    c_coef = -(zfar + znear) / (zfar - znear)
    d_coef = -(np.float32(2) * zfar * znear) / (zfar - znear)
    c_coef = np.float32(-0.5) * c_coef - np.float32(0.5)
    d_coef = np.float32(-0.5) * d_coef
    return float(d_coef), float(c_coef)


def _has_depth_holes(model: mujoco.MjModel) -> bool:
    numeric = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_NUMERIC, DEPTH_HOLES_FLAG)
    return numeric >= 0 and model.numeric_data[model.numeric_adr[numeric]] != 0


def _mocap_id(model: mujoco.MjModel, body_name: str) -> int:
    body_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, body_name)
    if body_id < 0 or model.body_mocapid[body_id] < 0:
        raise ValueError(f"the model has no mocap body named {body_name!r}")
    return int(model.body_mocapid[body_id])


def _category_id(key: int | str) -> int:
    if isinstance(key, str):
        if key not in CYLINDER_NAMES:
            raise ValueError(f"unknown cylinder {key!r}; available: {', '.join(CYLINDER_NAMES)}")
        return CYLINDER_NAMES.index(key)
    if not 0 <= int(key) < len(CYLINDER_NAMES):
        raise ValueError(f"cylinder category id {key!r} is outside 0..{len(CYLINDER_NAMES) - 1}")
    return int(key)
