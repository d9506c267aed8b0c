"""Which geoms of a scene cannot show a single pixel from a camera pose, so the renderer skips them.

On llvmpipe a frame's cost grows with the geoms drawn, seen or not: a house draws about 280, a
view sees about 15. A geom is skipped only when it is certain to leave no trace in colour, depth
or segmentation, so the frame is the same to the bit (tested over many poses):

1. **View frustum.** Its box (``geom_aabb`` at its pose) lies wholly outside one of the four side
   planes, or wholly behind the camera: the rasteriser would clip all of it.
2. **Behind a wall.** An opaque box standing upright (an interior wall piece, floor to ceiling)
   hides whatever lies wholly in its shadow. In the top view, the shadow of the box's centre line
   AB seen from the camera P is the part of the wedge between the rays PA and PB that lies beyond
   the line AB; a geom's footprint disc wholly inside it, with every ray from the camera to the
   geom crossing the centre plane between the box's bottom and top, meets the box's inside first.
   The box is nearer by at least its half-thickness, so its fragments win the depth test.

The margins keep every such ray clear of the box's edges by a fraction of a pixel and more, far
more than the rasteriser's sub-pixel precision, and a box within ``_NEAR_CLEARANCE`` of the camera
(where the near plane could cut it) hides nothing.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

_MARGIN = 0.01  # [m] added to every extent: slack for float rounding of the transforms
_PIXELS = 0.5  # an occluded ray stays this many pixels' angle inside the box's silhouette
_NEAR_CLEARANCE = 0.1  # [m] a box nearer the camera than this (the near plane is ~2 cm) hides nothing
_UPRIGHT = 1 - 1e-9  # |cos| between a box axis and world z for the box to count as upright


class HiddenGeoms:
    """Finds the geoms a camera cannot see from its current pose.

    Args:
        model: the compiled scene; its camera's field of view is read at each call.
        camera_id: the camera the frames are rendered from.
        width, height: the image [px] (the horizontal field of view follows from the aspect).
        drawn_groups: the geom groups the renderer draws (MjvOption.geomgroup).
    """

    def __init__(self, model: mujoco.MjModel, camera_id: int, width: int, height: int,
                 drawn_groups: np.ndarray):
        self.model, self.camera_id = model, camera_id
        self.aspect, self.height = width / height, height
        # Perspective cameras with a field of view only: intrinsics or an orthographic projection
        # would need their own frustum, so such a camera culls nothing.
        self.enabled = (int(model.cam_projection[camera_id]) == mujoco.mjtProjection.mjPROJ_PERSPECTIVE
                        and not np.any(model.cam_sensorsize[camera_id]))
        # Geoms without a finite bound (planes, rbound 0) are always drawn.
        self.always = (model.geom_type == mujoco.mjtGeom.mjGEOM_PLANE) | (model.geom_rbound <= 0)
        self._occluder_ids = _occluder_candidates(model, drawn_groups)
        self._walls: np.ndarray | None = None  # upright_boxes of the occluders: world geoms never move
        self._wall_ids = np.zeros(0, np.intp)

    def find(self, data: mujoco.MjData) -> np.ndarray:
        """Returns a bool per geom: True where no pixel of it can show. Needs ``mj_kinematics``
        and ``mj_camlight`` run on data for the current poses."""
        hidden = np.zeros(self.model.ngeom, bool)
        if not self.enabled:
            return hidden
        position = data.cam_xpos[self.camera_id]
        axes = data.cam_xmat[self.camera_id].reshape(3, 3)  # columns: right, up, backwards
        half_v = math.radians(self.model.cam_fovy[self.camera_id]) / 2
        half_h = math.atan(math.tan(half_v) * self.aspect)
        normals = frustum_normals(axes, half_h, half_v)
        # Bounding spheres first, a quick pass; then the boxes of the geoms left.
        hidden = ((data.geom_xpos - position) @ normals.T > self.model.geom_rbound[:, None] + _MARGIN).any(axis=1)
        hidden &= ~self.always
        candidates = np.flatnonzero(~hidden & ~self.always)
        centres, half_axes = oriented_boxes(data, self.model, candidates)
        hidden[candidates] = outside_frustum(centres, half_axes, position, normals)
        in_view = ~hidden[candidates]
        candidates, centres, half_axes = candidates[in_view], centres[in_view], half_axes[in_view]
        if self._walls is None:
            self._walls, self._wall_ids = upright_boxes(data, self.model, self._occluder_ids)
        # Only walls in view and spanning the camera's height can hide anything in view.
        useful = (~hidden[self._wall_ids] & (self._walls[:, 5] < position[2]) & (self._walls[:, 6] > position[2]))
        if useful.any() and candidates.size:
            half = np.abs(half_axes).sum(axis=2)  # their world-aligned boxes' half sizes
            pixel_angle = 2 * math.tan(half_v) / self.height
            with np.errstate(divide="ignore", invalid="ignore"):  # a camera at a wall's end: NaN, never hidden
                hidden[candidates] = behind_walls(position, centres, half, self._walls[useful], _PIXELS * pixel_angle)
        return hidden


def frustum_normals(axes: np.ndarray, half_h: float, half_v: float) -> np.ndarray:
    """The outward unit normals (5, 3) in the world of a camera's four side planes and of the plane
    behind it, all through the camera. axes: its right, up and backward axes as columns (it looks
    along -z, as MuJoCo's cameras do); half_h, half_v: half its horizontal and vertical fields
    of view [rad]."""
    ch, sh, cv, sv = math.cos(half_h), math.sin(half_h), math.cos(half_v), math.sin(half_v)
    return np.array([[ch, 0, sh], [-ch, 0, sh], [0, cv, sv], [0, -cv, sv], [0, 0, 1]]) @ axes.T


def outside_frustum(centres: np.ndarray, half_axes: np.ndarray, camera: np.ndarray,
                    normals: np.ndarray) -> np.ndarray:
    """Where boxes (centres (n, 3); half_axes (n, 3, 3): their axes as columns, each scaled to the
    half size along it) lie wholly beyond one of the planes through camera of ``frustum_normals``."""
    reach = np.abs(np.swapaxes(half_axes, 1, 2) @ normals.T).sum(axis=1)  # (n, 5): a box's reach along each normal
    return ((np.asarray(centres) - camera) @ normals.T > reach + _MARGIN).any(axis=1)


def _occluder_candidates(model: mujoco.MjModel, drawn_groups: np.ndarray) -> np.ndarray:
    """Opaque box geoms of the world body in a drawn group (whether upright is read from the pose)."""
    group_drawn = np.asarray(drawn_groups, bool)[model.geom_group]
    opaque = model.geom_rgba[:, 3] >= 1
    has_material = model.geom_matid >= 0
    opaque[has_material] &= model.mat_rgba[model.geom_matid[has_material], 3] >= 1
    boxes = (model.geom_type == mujoco.mjtGeom.mjGEOM_BOX) & (model.geom_bodyid == 0)
    return np.flatnonzero(boxes & opaque & group_drawn)


def upright_boxes(data: mujoco.MjData, model: mujoco.MjModel, ids: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The upright ones among box geoms, as rows (ax, ay, bx, by, half_thickness, z_bottom, z_top):
    their centre line's ends, shortened by the margin, and their vertical extent; and their ids."""
    rotations = data.geom_xmat[ids].reshape(-1, 3, 3)  # columns: the box's axes in the world
    half = model.geom_size[ids]
    vertical = np.abs(rotations[:, 2, :])  # |z| of each box axis
    up_axis = np.argmax(vertical, axis=1)
    upright = vertical[np.arange(len(ids)), up_axis] >= _UPRIGHT
    rows, kept = [], []
    for k in np.flatnonzero(upright):
        across = [a for a in range(3) if a != up_axis[k]]
        along, thick = sorted(across, key=lambda a: -half[k, a])
        length = half[k, along] - _MARGIN
        if length <= 0:
            continue
        direction = rotations[k, :2, along] / np.hypot(*rotations[k, :2, along])
        centre = data.geom_xpos[ids[k]]
        a, b = centre[:2] - length * direction, centre[:2] + length * direction
        z_half = half[k, up_axis[k]]
        rows.append((a[0], a[1], b[0], b[1], half[k, thick], centre[2] - z_half, centre[2] + z_half))
        kept.append(ids[k])
    return np.array(rows, float).reshape(-1, 7), np.array(kept, np.intp)


def oriented_boxes(data: mujoco.MjData, model: mujoco.MjModel, ids: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Geoms' boxes in the world at their current poses, from their compiled local boxes (geom_aabb):
    centres (n, 3) and half axes (n, 3, 3), each box's axes as columns scaled to its half sizes."""
    rotations = data.geom_xmat[ids].reshape(-1, 3, 3)
    centres = data.geom_xpos[ids] + np.einsum("nij,nj->ni", rotations, model.geom_aabb[ids, :3])
    return centres, rotations * model.geom_aabb[ids, None, 3:]


def behind_walls(camera: np.ndarray, centres: np.ndarray, half: np.ndarray, walls: np.ndarray,
                 angle_margin: float) -> np.ndarray:
    """Where boxes (world centres (n, 3), half sizes (n, 3)) lie wholly in the shadow of one of the
    upright walls (rows of ``upright_boxes``) seen from camera (x, y, z).

    Top view: the box's footprint disc (centre, radius hypot(hx, hy)) must lie beyond the wall's
    centre line and inside the wedge of rays from the camera through its ends, by the margin plus
    angle_margin [rad] of its distance; in height, every ray from the camera to the box must cross
    the centre plane at least as far inside the wall's bottom and top.
    """
    hidden = np.zeros(len(centres), bool)
    if len(centres) == 0 or len(walls) == 0:
        return hidden
    p = np.asarray(camera, float)
    a, b = walls[:, 0:2] - p[:2], walls[:, 2:4] - p[:2]  # (w, 2) wall ends seen from the camera
    ax, ay, bx, by = a[:, 0], a[:, 1], b[:, 0], b[:, 1]
    length = np.hypot(bx - ax, by - ay)
    turn = ax * by - ay * bx  # cross(a, b): the camera's signed distance from the line times length
    d_camera = np.abs(turn) / length
    # Three half-planes per wall, as unit normals n with offsets o (inside where n . c - o >= margin):
    # beyond the line (away from the camera), left of the first ray, right of the second, the
    # ends ordered so that cross(first, second) > 0.
    flip = np.where(turn >= 0, -1.0, 1.0)  # (ay - by, bx - ax) points to the camera's side when turn > 0
    la, lb = np.hypot(ax, ay), np.hypot(bx, by)
    normals = np.empty((2, 3 * len(walls)))
    w = len(walls)
    normals[0, :w], normals[1, :w] = flip * (ay - by) / length, flip * (bx - ax) / length
    first_x, first_y, first_len = np.where(turn >= 0, ax, bx), np.where(turn >= 0, ay, by), np.where(turn >= 0, la, lb)
    second_x, second_y, second_len = np.where(turn >= 0, bx, ax), np.where(turn >= 0, by, ay), np.where(turn >= 0, lb, la)
    normals[0, w:2 * w], normals[1, w:2 * w] = -first_y / first_len, first_x / first_len
    normals[0, 2 * w:], normals[1, 2 * w:] = second_y / second_len, -second_x / second_len
    offsets = np.zeros(3 * w)
    offsets[:w] = normals[0, :w] * ax + normals[1, :w] * ay
    usable = (d_camera - walls[:, 4] >= _NEAR_CLEARANCE) & (turn != 0)

    c = centres[:, :2] - p[:2]  # (n, 2)
    rho = np.hypot(half[:, 0], half[:, 1]) + _MARGIN
    reach = np.hypot(c[:, 0], c[:, 1]) + rho  # the farthest any point of it lies
    margin = (rho + angle_margin * reach)[:, None]
    inside = c @ normals - offsets  # (n, 3w)
    shadow = (inside >= margin).reshape(-1, 3, w).all(axis=1) & usable
    beyond = inside[:, :w]  # distance past each line
    target, wall = np.nonzero(shadow)
    if target.size == 0:
        return hidden
    # Heights: a ray to a point at distance d beyond the line crosses it at the fraction
    # t = d / (d + d_camera) of the way back to the camera; t spans the disc's [beyond - rho,
    # beyond + rho], and the crossing height z + t (camera_z - z) is extreme at the corners.
    d, r, dc = beyond[target, wall], rho[target], d_camera[wall]
    bottom, top = centres[target, 2] - half[target, 2], centres[target, 2] + half[target, 2]
    heights = [z + t * (p[2] - z) for z in (bottom, top) for t in ((d - r) / (d - r + dc), (d + r) / (d + r + dc))]
    z_margin = _MARGIN + angle_margin * reach[target]
    fits = ((np.minimum.reduce(heights) >= walls[wall, 5] + z_margin)
            & (np.maximum.reduce(heights) <= walls[wall, 6] - z_margin))
    hidden[target[fits]] = True
    return hidden
