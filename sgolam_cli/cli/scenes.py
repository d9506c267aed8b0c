"""`sgolam scenes`: generate procedural houses, import real floor plans, draw a scene from above."""

from __future__ import annotations

import time
from pathlib import Path

import typer

from sgolam_cli.cli.options import RootOption, StyleOption
from sgolam_cli.cli.terminal import out
from sgolam_cli.errors import InputError
from sgolam_cli.eval.bounds import MAX_SCENES

app = typer.Typer(help="Make, import and look at scenes.\n\n"
                  "Example: sgolam scenes generate --split train --count 20 --seed 1", no_args_is_help=True)


@app.command("generate")
def scenes_generate(
    split: str = typer.Option(..., "--split", help="train, val, test or minival."),
    count: int = typer.Option(..., "--count", min=1, max=MAX_SCENES, help="How many houses."),
    seed: int = typer.Option(0, "--seed", min=0, help="Seed of the split; house i gets its own seed from it."),
    first: int = typer.Option(0, "--first", min=0, help="Index of the first house (house_<index>)."),
    max_footprint: float = typer.Option(320.0, "--max-footprint", min=60, max=320,
                                        help="Largest footprint drawn [m^2]; small values give small houses."),
    style: str = StyleOption,
    root: Path = RootOption,
) -> None:
    """Generate procedural houses into ROOT/SPLIT/house_NNNN.

    Example: sgolam scenes generate --split train --count 20 --seed 1 --style realistic
    """
    from sgolam_cli.world.scene_store import check_split, save_scene
    from sgolam_cli.world.style import style_named

    check_split(split)
    scene_style = style_named(style)
    from sgolam_cli.world.dataset.generator import episode_seed
    from sgolam_cli.world.houses.generate import generate_house

    for i in range(first, first + count):
        scene_id = f"{split}/house_{i:04d}"
        t = time.perf_counter()
        layout = generate_house(episode_seed(seed, i), house_id=scene_id.split("/")[1], style=scene_style,
                                max_footprint=max_footprint)
        folder = save_scene(layout, root, scene_id)
        out.print(f"{scene_id}: {len(layout.rooms)} rooms, {layout.free_floor().area:.0f} m^2 free floor, "
                  f"{len(layout.furniture)} furniture -> {folder} ({time.perf_counter() - t:.1f} s)")


@app.command("import")
def scenes_import(
    plan: Path = typer.Argument(..., help="A floor-plan file."),
    fmt: str = typer.Option("houseexpo", "--format", help="Plan format (houseexpo)."),
    split: str = typer.Option(..., "--split", help="train, val, test or minival."),
    scene_id: str = typer.Option(None, "--scene-id", help="Name inside the split (default: the plan's id)."),
    furnish_seed: int = typer.Option(0, "--furnish-seed", help="Seed of the added furniture; -1 for none."),
    style: str = StyleOption,
    root: Path = RootOption,
) -> None:
    """Import a real floor plan as a scene.

    Example: sgolam scenes import house_expo_room_0000.json --format houseexpo --split val
    """
    from sgolam_cli.world.houses.houseexpo import import_houseexpo
    from sgolam_cli.world.scene_store import check_split, save_scene
    from sgolam_cli.world.style import style_named

    check_split(split)
    scene_style = style_named(style)
    if fmt != "houseexpo":
        raise InputError("--format", f"unknown plan format {fmt!r}", fix="use houseexpo")
    name = scene_id or f"houseexpo_{plan.stem}"
    full_id = f"{split}/{name}"
    layout = import_houseexpo(plan, name, None if furnish_seed < 0 else furnish_seed, style=scene_style)
    folder = save_scene(layout, root, full_id)
    out.print(f"{full_id}: {len(layout.rooms)} rooms, {layout.free_floor().area:.0f} m^2 free floor -> {folder}")


@app.command("show")
def scenes_show(
    scene_id: str = typer.Argument(..., help="Scene id, e.g. val/house_0000."),
    episode: str = typer.Option(None, "--episode", help="FILE:EPISODE_ID to draw start and goals."),
    out_path: Path = typer.Option(..., "--out", help="PNG file to write."),
    scale: float = typer.Option(40.0, "--scale", min=5, max=200, help="Pixels per metre."),
    root: Path = RootOption,
) -> None:
    """Draw a scene from above: rooms, obstacles, navigable area, and an episode.

    Example: sgolam scenes show val/house_0000 --episode episodes/val.json:val-0000 --out house.png
    """
    from sgolam_cli.world.dataset.generator import episode_leg_paths
    from sgolam_cli.world.nav.navigation import NavigationMap
    from sgolam_cli.world.scene_store import load_layout
    from sgolam_cli.eval.pictures.topdown import draw_episode, draw_layout, legend, picture_size

    layout = load_layout(root, scene_id)
    picture_size(layout.bounds(), scale, scene_id)  # before the navigation of a scene too large to draw
    nav = NavigationMap(layout.free_floor())
    canvas = draw_layout(layout, nav.region, scale)
    lines = [f"{scene_id}  {nav.area:.0f} m^2 navigable  {len(layout.rooms)} rooms"]
    if episode:
        ep = _find_episode(episode, root)
        if ep.scene_id != scene_id:
            raise InputError("--episode", f"episode {ep.episode_id} is in scene {ep.scene_id}, not {scene_id}")
        draw_episode(canvas, ep, episode_leg_paths(nav, ep))
        legs = " + ".join(f"{d:.1f}" for d in ep.geodesic_distances)
        lines.append(f"{ep.episode_id}: {ep.num_goals} goals, geodesic {legs} m (dashed)")
    legend(canvas, lines)
    out.print(f"wrote {canvas.save(out_path)}")


def _find_episode(spec: str, root: Path):
    from sgolam_cli.world.dataset.episodes import load_episodes

    path, sep, episode_id = spec.rpartition(":")
    if not sep or not path:
        raise InputError("--episode", f"{spec!r} is not FILE:EPISODE_ID", fix="e.g. episodes/val.json:val-0003")
    for ep in load_episodes(path, root).episodes:
        if ep.episode_id == episode_id:
            return ep
    raise InputError(path, f"no episode with id {episode_id!r}", field="episode_id")
