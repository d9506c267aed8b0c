"""Procedural textures of the realistic style, drawn with numpy and written as PNG files beside
scene.xml: painted plaster with the light of a photograph baked in, wood planks, floor tiles and
a woven fabric (carpets; the furniture may use it too).

Matterport3D's textures are photographs, so their shading is part of the texture: walls darken
towards the floor and brighten towards the ceiling lamps, and a shadow line runs above the
skirting board. The wall texture carries that profile over the wall's height; the floor and
fabric textures carry the grain and weave that make pixels of one surface differ.

Images are (rows, columns, RGB) uint8 with row 0 at the top: on a wall, the ceiling end (MuJoCo
maps a 2D texture's first row to its top). Every texture tiles seamlessly horizontally; each is
a pure function of its random generator, so one layout gives the same bytes every time.
"""

from __future__ import annotations

import cv2
import numpy as np

WALL_TEXTURE_ROWS = 128  # over the wall height: 2 cm per row on a 2.5 m wall
SKIRTING_M = 0.08  # [m] the skirting board at the bottom of every wall
PLANK_PERIOD_M = 1.0  # [m] one wood texture tile (six to eight planks across)
TILE_PERIOD_M = 0.6  # [m] one tile texture: 2 x 2 tiles of 30 cm
FABRIC_PERIOD_M = 0.5  # [m]


def png_bytes(image: np.ndarray) -> bytes:
    """An RGB uint8 image as PNG bytes (zlib level 9: the smallest files, the same bytes each time)."""
    ok, data = cv2.imencode(".png", np.ascontiguousarray(image[..., ::-1]), [cv2.IMWRITE_PNG_COMPRESSION, 9])
    if not ok:
        raise RuntimeError("OpenCV could not encode a texture as PNG")
    return data.tobytes()


def _grey(values: np.ndarray) -> np.ndarray:
    """Luminance in [0, 1] as an RGB uint8 image (paint colours come from the material)."""
    grey = np.round(np.clip(values, 0.0, 1.0) * 255).astype(np.uint8)
    return np.repeat(grey[..., None], 3, axis=-1)


def _smooth_noise(rng: np.random.Generator, rows: int, cols: int, cells: tuple[int, int]) -> np.ndarray:
    """Noise in [-1, 1] that varies over about rows/cells[0] x cols/cells[1] pixels and tiles
    seamlessly: bicubic interpolation of a coarse random grid, tiled 3 x 3 so that the middle
    tile's border pixels interpolate across the wrap."""
    grid = rng.uniform(-1.0, 1.0, size=cells).astype(np.float32)
    big = cv2.resize(np.tile(grid, (3, 3)), (3 * cols, 3 * rows), interpolation=cv2.INTER_CUBIC)
    return np.clip(big[rows:2 * rows, cols:2 * cols], -1.0, 1.0)


def wall_plaster(rng: np.random.Generator, wall_height: float, cols: int = 32) -> np.ndarray:
    """Painted plaster as photographed: a luminance profile over the wall's height (top row at
    the ceiling) times faint blotches.

    From the floor up: the skirting board (a little lighter, as trim paint is), a dark shadow
    line on top of it, a darker band that fades out by 0.6 m (light from the ceiling reaches the
    bottom of a wall least), then the wall brightening slowly towards the ceiling.
    """
    z = (WALL_TEXTURE_ROWS - 0.5 - np.arange(WALL_TEXTURE_ROWS)) / WALL_TEXTURE_ROWS * wall_height
    ramp = np.clip(z / 0.6, 0.0, 1.0)
    profile = 0.62 + 0.26 * ramp * ramp * (3 - 2 * ramp) + 0.1 * (z / wall_height)
    profile = np.where(z < SKIRTING_M, 0.95, profile)
    profile = np.where((z >= SKIRTING_M) & (z < SKIRTING_M + 0.03), 0.42, profile)
    blotches = 0.03 * _smooth_noise(rng, WALL_TEXTURE_ROWS, cols, (6, 3))
    return _grey(profile[:, None] + blotches)


def wood_planks(rng: np.random.Generator, size: int = 128) -> np.ndarray:
    """Wood floor planks along the texture's columns: one tone per plank, grain lines that wander,
    dark joints. Coloured (a mid oak); the material's colour lightens or darkens it."""
    planks = int(rng.integers(6, 9))
    rows = np.arange(size)[:, None]
    plank = rows * planks // size
    tone = rng.uniform(0.8, 1.1, size=planks)[plank]
    wobble = _smooth_noise(rng, size, size, (planks, 4))
    phase = rng.uniform(0, 2 * np.pi, size=planks)[plank]
    grain = 0.5 + 0.5 * np.sin(rows * 2.1 + 3.0 * wobble + phase)
    luminance = tone * (0.86 + 0.14 * grain ** 3)
    joint = (rows * planks) % size < planks  # the first pixel row of every plank
    luminance = np.where(joint, 0.45, luminance)
    oak = np.array([0.72, 0.52, 0.34])
    return np.round(np.clip(luminance[..., None] * oak, 0, 1) * 255).astype(np.uint8)


def floor_tiles(rng: np.random.Generator, size: int = 64) -> np.ndarray:
    """2 x 2 ceramic tiles with grey grout lines, each tile a slightly different tone."""
    half = size // 2
    tones = rng.uniform(0.86, 1.0, size=(2, 2))
    luminance = np.kron(tones, np.ones((half, half)))
    luminance = luminance + 0.02 * _smooth_noise(rng, size, size, (8, 8))
    grout = (np.arange(size) % half) < 2
    luminance[grout, :] = 0.55
    luminance[:, grout] = 0.55
    return _grey(luminance)


def woven_fabric(rng: np.random.Generator, size: int = 64) -> np.ndarray:
    """A plain weave: alternating warp and weft threads of two px, with slubs (thicker threads)."""
    rows, cols = np.mgrid[0:size, 0:size]
    over = ((rows // 2) + (cols // 2)) % 2 == 0
    thread = np.where(over, 0.92, 0.78)
    slubs = 0.06 * _smooth_noise(rng, size, size, (16, 4))
    return _grey(thread + slubs + rng.uniform(-0.03, 0.03, size=(size, size)))
