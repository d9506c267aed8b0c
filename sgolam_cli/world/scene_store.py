"""Scenes on disk: ``<root>/<split>/<scene_id>/{layout.json, scene.xml, meshes}``, and the
rule that keeps every scene id inside its scenes folder."""

from __future__ import annotations

import functools
import re
import struct
import xml.etree.ElementTree as ET
from pathlib import Path, PurePosixPath

from sgolam_cli.errors import InputError
from sgolam_cli.user_files import read_capped
from sgolam_cli.world.nav.array_cache import digest
from sgolam_cli.world.layout import Layout

SPLITS = ("train", "val", "test", "minival")
_SCENE_ID = re.compile(r"^[A-Za-z0-9_\-]+(/[A-Za-z0-9_\-]+)*$")
# What a scene.xml may hold, so that no scene takes gigabytes in every worker or never finishes
# an episode (ours: a few hundred geoms, 64 px builtin textures, meshes of some kB).
MAX_GEOMS = 20_000
MAX_TEXTURE_SIDE = 2048  # [px] of a builtin or a PNG texture
MAX_SCENE_FILE_BYTES = 32 * 2**20  # [B] scene.xml and each file it names
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"  # then the IHDR chunk: width and height at bytes 16-24


def check_scene_id(scene_id: str, source: str, fld: str) -> str:
    """Reject scene ids that are absolute or could leave the scenes folder."""
    if scene_id.startswith(("/", "\\")) or re.match(r"^[A-Za-z]:", scene_id):
        raise InputError(source, f"scene_id {scene_id!r} is absolute", field=fld,
                         fix="give it relative to the scenes folder, e.g. 'val/house_0001'")
    if ".." in PurePosixPath(scene_id.replace("\\", "/")).parts or not _SCENE_ID.match(scene_id):
        raise InputError(source, f"scene_id {scene_id!r} is not a plain relative path", field=fld,
                         fix="use names of letters, digits, '_' and '-' separated by '/', without '..'")
    return scene_id


def scene_dir(scenes_root: str | Path, scene_id: str) -> Path:
    """The folder of a scene, guaranteed inside scenes_root."""
    root = Path(scenes_root).resolve()
    path = (root / scene_id).resolve()
    if root != path and root not in path.parents:
        raise InputError(scene_id, f"resolves outside the scenes folder {root}", field="scene_id",
                         fix="remove links that point outside the scenes folder")
    return path


def check_split(split: str) -> str:
    if split not in SPLITS:
        raise InputError("--split", f"unknown split {split!r}", fix="use one of " + ", ".join(SPLITS))
    return split


def save_scene(layout: Layout, root: str | Path, scene_id: str, image_size: tuple[int, int] = (256, 256)) -> Path:
    """Write a layout and its compiled-ready MJCF under root/scene_id; returns the folder."""
    from sgolam_cli.world.mjcf.builder import write_scene  # shapely geometry and mesh writing: only when writing

    check_scene_id(scene_id, "--scene-id", "scene_id")
    folder = scene_dir(root, scene_id)
    folder.mkdir(parents=True, exist_ok=True)
    layout.save(folder / "layout.json")
    write_scene(layout, folder, image_size=image_size)
    return folder


def load_layout(root: str | Path, scene_id: str) -> Layout:
    """The layout of a scene, with an error that says how to get the scene when it is missing.

    A process parses a scene's layout.json once (the checks of a run and its episodes in this
    process share it; a layout is immutable), again only when the file changed.
    """
    check_scene_id(scene_id, "scene_id", "scene_id")
    path = scene_dir(root, scene_id) / "layout.json"
    if not path.is_file():
        raise InputError(path, f"scene {scene_id!r} has no layout.json under {Path(root)}",
                         fix="generate the scene (`sgolam scenes generate`) or pass the right --root")
    info = path.stat()
    return _parsed_layout(path, (info.st_ino, info.st_size, info.st_mtime_ns))


@functools.lru_cache(maxsize=64)  # a few MB at most: a worker holds one scene at a time, a check a few
def _parsed_layout(path: Path, version: tuple[int, int, int]) -> Layout:
    return Layout.load(path)


def scene_files(root: str | Path, scene_id: str) -> tuple[Path, list[str]]:
    """The scene.xml of a scene, checked (:func:`check_scene_xml`) before anything compiles it,
    and the files it names."""
    folder = scene_dir(root, scene_id)
    path = folder / "scene.xml"
    if not path.is_file():
        raise InputError(path, f"scene {scene_id!r} has no scene.xml under {Path(root)}",
                         fix="regenerate the scene with `sgolam scenes generate` or pass the right --root")
    return path, check_scene_xml(path, folder)


def scene_xml(root: str | Path, scene_id: str) -> Path:
    """The scene.xml of a scene, checked (:func:`check_scene_xml`) before anything compiles it."""
    return scene_files(root, scene_id)[0]


def check_scene_xml(path: Path, folder: Path) -> list[str]:
    """Refuses a scene.xml that reaches outside its scene folder (a link, an include, an absolute
    or '..' file name) or that is over the documented limits (geoms, texture sizes, file sizes);
    returns the files it names (its assets), sorted, each once.

    Raises:
        InputError: naming the file, the element and the fix.
    """
    folder = folder.resolve()
    _inside(path, folder, "scene.xml")
    try:
        root = ET.fromstring(read_capped(path, MAX_SCENE_FILE_BYTES))
    except ET.ParseError as e:
        raise InputError(path, f"not valid XML ({e})", fix="regenerate the scene") from None
    fix = "regenerate the scene with `sgolam scenes generate`"
    if root.find(".//include") is not None:
        raise InputError(path, "includes another MJCF file", field="include", fix=fix)
    for compiler in root.iter("compiler"):
        for key in ("meshdir", "texturedir", "assetdir"):
            if key in compiler.attrib:
                raise InputError(path, f"sets {key}={compiler.attrib[key]!r}; our scenes keep their files "
                                 "beside scene.xml", field=f"compiler.{key}", fix=fix)
    assets = set()
    geoms = sum(1 for _ in root.iter("geom"))
    if geoms > MAX_GEOMS:
        raise InputError(path, f"has {geoms} geoms, over the limit of {MAX_GEOMS}", field="geom", fix=fix)
    for element in root.iter():
        for key, name in element.attrib.items():
            if key.startswith("file"):
                _check_asset(path, folder, element.tag, key, name)
                assets.add(name)
        if element.tag == "texture":
            try:
                side = max(float(element.get(k, "0")) for k in ("width", "height"))
            except ValueError:
                raise InputError(path, f"texture {element.get('name', '?')!r} has a size that is not a number",
                                 field="texture", fix=fix) from None
            if side > MAX_TEXTURE_SIDE:
                raise InputError(path, f"texture {element.get('name', '?')!r} is {side:g} px, over the limit of "
                                 f"{MAX_TEXTURE_SIDE}", field="texture", fix=fix)
    return sorted(assets)


def scene_sha256(root: str | Path, scene_id: str, files: tuple[Path, list[str]] | None = None) -> str:
    """A hash of all a scene is made of: its layout.json, its scene.xml and every file that
    names (meshes, textures), each with its name, so that a run records the scenes it ran on and
    a replay on other scenes (walls taken away, say) is told apart. ``files``: its
    :func:`scene_files`, when the caller checked them already."""
    xml, assets = files or scene_files(root, scene_id)
    names = ["layout.json", "scene.xml", *assets]
    return digest(*(part for name in names for part in (name, read_capped(xml.parent / name, MAX_SCENE_FILE_BYTES))))


def _check_asset(path: Path, folder: Path, tag: str, key: str, name: str) -> None:
    fld = f"{tag}.{key}"
    plain = PurePosixPath(name.replace("\\", "/"))
    if plain.is_absolute() or re.match(r"^[A-Za-z]:", name) or ".." in plain.parts:
        raise InputError(path, f"{fld}={name!r} points outside the scene folder", field=fld,
                         fix="name files beside scene.xml by their plain names")
    asset = folder / plain
    _inside(asset, folder, fld)
    data = read_capped(asset, MAX_SCENE_FILE_BYTES, head=24)  # a scene loads once per worker: read no more
    if data[:8] == PNG_SIGNATURE and len(data) >= 24:
        width, height = struct.unpack(">II", data[16:24])  # the IHDR chunk comes first
        if max(width, height) > MAX_TEXTURE_SIDE:
            raise InputError(asset, f"is a {width} x {height} px image, over the limit of {MAX_TEXTURE_SIDE}",
                             field=fld, fix="use smaller textures")


def _inside(path: Path, folder: Path, fld: str) -> None:
    """Refuses a path that resolves (through links) outside folder."""
    resolved = path.resolve()
    if folder not in resolved.parents:
        raise InputError(path, f"resolves to {resolved}, outside the scene folder {folder}", field=fld,
                         fix="copy the file into the scene folder instead of linking it")


def list_scenes(root: str | Path, split: str) -> list[str]:
    """Scene ids of a split, sorted."""
    folder = Path(root) / check_split(split)
    if not folder.is_dir():
        raise InputError(folder, f"no scenes for split {split!r}",
                         fix=f"run `sgolam scenes generate --split {split}` or pass --root")
    ids = sorted(f"{split}/{p.name}" for p in folder.iterdir() if (p / "layout.json").is_file())
    if not ids:
        raise InputError(folder, f"split {split!r} has no scenes", fix=f"run `sgolam scenes generate --split {split}`")
    return ids
