"""The benchmark's own ablation: each realism switch off in turn, same seeds, scenes regenerated.

usage: python benchmarks/realism_ablation.py [--agents sgolam,sgolam-paper] [--limit N]
           [--switches lit_goals,...] [--workers W] [--out runs/realism-ablation]

For every switch of the realistic style, the val scenes are generated again as `make
realistic-data` makes them (the same seeds, the HouseExpo plan imported the same way) but with
`--style realistic-no-<switch>`, and the 3-ON val episodes with the same seed, so every episode
keeps its id and seed (a switch that changes the geometry moves its start and goals). Each agent
runs on the shipped val and on every ablated val (the first N episodes with --limit), and
`sgolam compare --same-seeds` pairs them. Prints one markdown table: per switch and agent,
Success and PPL with the switch off and the paired difference (realistic minus ablated: what
that part of Matterport3D's difficulty costs the agent) with its 95 % bootstrap interval.
A finished run folder is reused, so a stopped ablation goes on where it was.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

from sgolam_cli.eval.compare import compare_runs
from sgolam_cli.eval.runfolder.folder import read_summary
from sgolam_cli.world.style import REALISTIC, SWITCHES

VAL_SEED, VAL_SCENES, VAL_EPISODES = 200, 10, 110  # the Makefile's realistic-data
HOUSEEXPO = "data/houseexpo/house_expo_room_0000.json"


def sgolam(*args: str) -> None:
    print("+ sgolam " + " ".join(args), file=sys.stderr, flush=True)
    subprocess.run([sys.executable, "-m", "sgolam_cli.cli", *args], check=True)


def make_world(folder: Path, switch: str) -> Path:
    """Scenes and the 3-ON val episodes with one switch off; returns the episode file."""
    root, episodes = folder / "scenes", folder / "val.json"
    if episodes.exists():
        return episodes
    style = f"realistic-no-{switch}"
    sgolam("scenes", "generate", "--root", str(root), "--split", "val", "--count", str(VAL_SCENES),
           "--seed", str(VAL_SEED), "--style", style)
    sgolam("scenes", "import", HOUSEEXPO, "--root", str(root), "--format", "houseexpo", "--split", "val",
           "--furnish-seed", str(VAL_SEED), "--style", style)
    sgolam("episodes", "generate", "--root", str(root), "--split", "val", "--goals", "3", "--count",
           str(VAL_EPISODES), "--seed", str(VAL_SEED), "--out", str(episodes))
    return episodes


def run(episodes: Path, root: Path, agent: str, out: Path, limit: int | None, workers: int) -> Path:
    if not (out / "summary.csv").exists():
        extra = ["--limit", str(limit)] if limit else []
        resume = ["--resume"] if out.exists() else []
        sgolam("eval", str(episodes), "--root", str(root), "--agent", agent, "--out", str(out),
               "--workers", str(workers), *extra, *resume)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--agents", default="sgolam,sgolam-paper")
    parser.add_argument("--switches", default=",".join(s for s in SWITCHES if REALISTIC.on(s)))
    parser.add_argument("--limit", type=int, default=None)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", type=Path, default=Path("runs/realism-ablation"))
    args = parser.parse_args()
    agents, switches = args.agents.split(","), args.switches.split(",")
    rows = ["| switch off | agent | Success | PPL | Success: realistic - off (95 % CI) | PPL: realistic - off (95 % CI) |",
            "| --- | --- | ---: | ---: | --- | --- |"]
    base = {a: run(Path("episodes/val.json"), Path("scenes"), a, args.out / "realistic" / a, args.limit, args.workers)
            for a in agents}
    for agent in agents:
        summary = read_summary(base[agent]).iloc[0]
        rows.append(f"| none (realistic) | `{agent}` | {summary['success']:.3f} | {summary['ppl']:.3f} | | |")
    for switch in switches:
        episodes = make_world(args.out / switch, switch)
        for agent in agents:
            ablated = run(episodes, args.out / switch / "scenes", agent, args.out / switch / agent, args.limit,
                          args.workers)
            # Base and new swapped: the difference is what the switch costs (realistic - off).
            success, ppl = compare_runs(ablated, base[agent], ("Success", "PPL"), same_seeds=True).overall.metrics
            rows.append(f"| `{switch}` | `{agent}` | {success.base:.3f} | {ppl.base:.3f} | "
                        f"{success.diff:+.3f} ({success.low:+.3f}..{success.high:+.3f}) | "
                        f"{ppl.diff:+.3f} ({ppl.low:+.3f}..{ppl.high:+.3f}) |")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
