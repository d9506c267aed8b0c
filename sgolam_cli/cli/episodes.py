"""`sgolam episodes`: generate episode sets, check them against the rules, export and import MultiON's layout."""

from __future__ import annotations

import time
from pathlib import Path

import typer

from sgolam_cli.cli.exit_codes import BAD_INPUT
from sgolam_cli.cli.options import RootOption
from sgolam_cli.cli.terminal import err, out
from sgolam_cli.errors import InputError
from sgolam_cli.eval.bounds import MAX_EPISODES

app = typer.Typer(help="Generate, check, export and import MultiON episode files.\n\n"
                  "Example: sgolam episodes check episodes/val.json", no_args_is_help=True)


@app.command("generate")
def episodes_generate(
    split: str = typer.Option(..., "--split", help="The scenes split to draw from."),
    goals: int = typer.Option(..., "--goals", min=1, max=5, help="Goals per episode (k of k-ON, 1 to 5)."),
    count: int = typer.Option(..., "--count", min=1, max=MAX_EPISODES, help="Number of episodes."),
    seed: int = typer.Option(0, "--seed", min=0, help="Seed of the set; episode i gets its own seed from it."),
    out_path: Path = typer.Option(..., "--out", help="Episode file (.json or .json.gz)."),
    prefix: str = typer.Option(None, "--prefix", help="Episode id prefix (default: the split)."),
    distractors: int = typer.Option(0, "--distractors", min=0, max=7,
                                    help="Cylinders of other colours placed beside the goals (at most 8 - goals); "
                                         "MultiON 2021 placed none."),
    track: str = typer.Option(None, "--track", help="Record the track the set is made for (eval then runs it on that "
                              "track only); its goals (at most) and distractors must match the track's."),
    root: Path = RootOption,
) -> None:
    """Generate a MultiON episode set over every scene of a split.

    Example: sgolam episodes generate --split val --goals 3 --count 100 --seed 3 --out episodes/val.json
    """
    from sgolam_cli.world.dataset.generator import SceneSampler, generate_episodes, scene_style
    from sgolam_cli.world.dataset.episodes import save_episodes
    from sgolam_cli.world.scene_store import list_scenes, load_layout

    if track is not None:
        check_track_counts(track, goals, distractors)
    t = time.perf_counter()
    samplers = [SceneSampler(sid, load_layout(root, sid)) for sid in list_scenes(root, split)]
    try:
        episodes = generate_episodes(samplers, goals, count, seed, prefix or split, distractors)
    except ValueError as e:
        raise InputError("--distractors", str(e), fix=f"use at most {8 - goals} distractors") from None
    except RuntimeError as e:
        raise InputError(root / split, str(e), fix="use larger houses or fewer goals") from None
    save_episodes(episodes, out_path, scene_style([s.layout for s in samplers], root / split), distractors, track)
    legs = [d for e in episodes for d in e.geodesic_distances]
    out.print(f"wrote {len(episodes)} episodes over {len(samplers)} scenes to {out_path} "
              f"(legs {min(legs):.1f}-{max(legs):.1f} m, mean {sum(legs) / len(legs):.1f} m; "
              f"{time.perf_counter() - t:.1f} s)")


def check_track_counts(name: str, goals: int, distractors: int) -> None:
    """Refuses --goals and --distractors that the named track does not hold."""
    from sgolam_cli.task.tracks import get_track

    track = get_track(name)
    if goals > track.goals:
        raise InputError("--goals", f"{goals} goals; track {name} has 1 to {track.goals}", fix=f"use --goals {track.goals}")
    if distractors != track.distractors:
        raise InputError("--distractors", f"{distractors} distractors; track {name} has {track.distractors}",
                         fix=f"use --distractors {track.distractors}")


@app.command("check")
def episodes_check(
    path: Path = typer.Argument(..., help="Episode file."),
    root: Path = RootOption,
) -> None:
    """Check every episode against the rules: navigable points, legs 2-20 m, recorded distances.

    Example: sgolam episodes check episodes/val.json
    """
    from sgolam_cli.world.dataset.checks import check_episode_file

    check = check_episode_file(path, root)
    for episode_id, problems in check.problems.items():
        for p in problems:
            err.print(f"{path}: {episode_id}: {p}")
    out.print(f"{path}: {check.valid}/{check.episodes} episodes valid over {check.scenes} scenes")
    if check.problems:
        raise typer.Exit(BAD_INPUT)


FORMAT_HELP = ("MultiON version: multion2021 (the 2021 challenge's loader: no distractors field) or "
               "multion2022 (MultiON 2.0, the 2022 challenge: distractors); multion is multion2021.")


def multion_version(fmt: str) -> str:
    """The MultiON version a --format names; a usage error for any other name."""
    from sgolam_cli.world.dataset.multion_format import FORMAT_ALIASES, MULTION_FORMATS

    version = FORMAT_ALIASES.get(fmt, fmt)
    if version not in MULTION_FORMATS:
        raise InputError("--format", f"unknown episode format {fmt!r}",
                         fix="use " + " or ".join(MULTION_FORMATS))
    return version


@app.command("export")
def episodes_export(
    path: Path = typer.Argument(..., help="Our episode file (.json or .json.gz)."),
    fmt: str = typer.Option("multion2021", "--format", help=FORMAT_HELP),
    out_path: Path = typer.Option(..., "--out", help="File to write (.json or .json.gz)."),
) -> None:
    """Write episodes in the original MultiON layout: Habitat's y-up frame, 'pink' for magenta,
    exactly the fields the chosen version's loader accepts.

    Example: sgolam episodes export episodes/minival.json --format multion2021 --out minival_multion.json
    """
    from sgolam_cli.world.dataset.episodes import load_episodes
    from sgolam_cli.world.dataset.multion_format import save_multion

    version = multion_version(fmt)
    episodes = load_episodes(path).episodes
    out.print(f"wrote {len(episodes)} episodes in {version}'s layout to {save_multion(episodes, out_path, version)}")


@app.command("import")
def episodes_import(
    path: Path = typer.Argument(..., help="A MultiON episode file (.json or .json.gz)."),
    fmt: str = typer.Option("multion2021", "--format", help=FORMAT_HELP + " Either reads both."),
    out_path: Path = typer.Option(..., "--out", help="Our episode file to write (.json or .json.gz)."),
    scene_map: list[str] = typer.Option(None, "--scene-map", help="MULTION_SCENE=OUR_SCENE, repeatable; the "
                                        "left side is a scene_id or its file stem (2azQ1b91cZZ). Unmapped "
                                        "scene ids are kept as they are."),
    root: Path = RootOption,
) -> None:
    """Read a MultiON episode file into ours; the scenes must exist under --root.

    Legs missing from the file (info.geodesic_distances) are computed with exact geodesics in the scene.

    Example: sgolam episodes import minival_multion.json --out minival_again.json
    Example: sgolam episodes import val_mp3d.json.gz --scene-map 2azQ1b91cZZ=val/house_0003 --out mine.json
    """
    from sgolam_cli.world.dataset.episodes import save_episodes
    from sgolam_cli.world.dataset.multion_format import import_multion

    multion_version(fmt)  # the reader takes either version's fields
    mapping = {}
    for pair in scene_map or []:
        multion_id, sep, ours = pair.partition("=")
        if not sep or not multion_id or not ours:
            raise InputError("--scene-map", f"{pair!r} is not MULTION_SCENE=OUR_SCENE",
                             fix="e.g. 2azQ1b91cZZ=val/house_0003")
        mapping[multion_id] = ours
    imported = import_multion(path, mapping, root)
    episodes = imported.episodes
    save_episodes(episodes, out_path, imported.scene_style, imported.distractors)
    out.print(f"wrote {len(episodes)} episodes over {len({ep.scene_id for ep in episodes})} scenes to {out_path} "
              f"({imported.scenes_computed} scenes needed their legs computed)")
