"""Train a learned MultiON baseline (NoMap or ProjNeuralMap) by imitation, on a CPU.

The teacher (--teacher) labels every state: the oracle (the shortest path; it reads the ground
truth) or SGoLAM (it sees only what the learner sees). Round 0 is behaviour cloning: the teacher
runs --bc-episodes train episodes, and the network learns its action at every step. Each later
round is DAgger (Ross et al. 2011): the last round's network drives --dagger-episodes episodes
(the teacher's action instead with probability beta, halved each round), the teacher labels
every state reached, the data is aggregated and the network trained again. --noise and
--found-noise inject random moves into every collected episode (DART; rollouts.Roller.run says
how), each state still labelled by the teacher. After each round the weights are saved as the
agent's .npz (numpy only) and measured on --val-episodes of the val file; the curve goes to
OUT/curve.json. tune_found.py then chooses the FOUND threshold on train. Install the extra
first (torch, a CPU build)::

    pip install -e ".[train]"
    make train-data
    python -m examples.imitation.train --network nomap --out runs/imitation/nomap --teacher sgolam \
        --noise 0.2 --found-noise 0.8

It prints a line per collected episode and per epoch. Run it again with the same arguments to
resume: finished rounds (their data, weights and val point) are kept. Seeded: the same
arguments on the same machine give the same weights.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import torch

from sgolam_cli.sim.gl_backend import configure

configure()  # the eval's GL choice, before anything imports mujoco: the frames it renders

from examples.imitation.colour_labels import REACHES, colour_targets  # noqa: E402
from examples.imitation.models import MODELS  # noqa: E402
from examples.imitation.networks_config import CONFIGS  # noqa: E402
from examples.imitation.rollouts import (TEACHERS, Roller, Trajectory, cylinder_sites, episodes_round_robin,  # noqa: E402
                                        previous_actions)
from sgolam_cli.agents.learned.agent import LearnedAgent, load_weights, weights_sha256  # noqa: E402
from sgolam_cli.agents.learned.inputs import MapGeometry  # noqa: E402
from sgolam_cli.eval.runner import run_episode  # noqa: E402
from sgolam_cli.categories import CATEGORIES  # noqa: E402
from sgolam_cli.task.spec import FOUND, MULTION_RULES  # noqa: E402
from sgolam_cli.world.dataset.episodes import load_episodes  # noqa: E402


def save_trajectory(path: Path, trajectory: Trajectory) -> None:
    np.savez(path, **trajectory.arrays())


def load_trajectory(path: Path) -> Trajectory:
    with np.load(path) as data:
        return Trajectory(**{k: data[k] for k in data.files})


def batch_of(trajectories: list[Trajectory], geometry: MapGeometry | None) -> dict[str, torch.Tensor]:
    """Padded tensors (B, T, ...) of a few episodes, with the loss mask."""
    length = max(len(t.goals) for t in trajectories)

    def pad(a: np.ndarray) -> np.ndarray:
        return np.concatenate([a, np.repeat(a[-1:], length - len(a), axis=0)])

    batch = {
        "images": torch.from_numpy(np.stack([pad(t.images) for t in trajectories]).astype(np.float32)),
        "goals": torch.from_numpy(np.stack([pad(t.goals) for t in trajectories])),
        "previous": torch.from_numpy(np.stack([pad(previous_actions(t.taken)) for t in trajectories])),
        "labels": torch.from_numpy(np.stack([pad(t.labels) for t in trajectories])),
        "mask": torch.from_numpy(np.stack([np.arange(length) < len(t.goals) for t in trajectories])),
    }
    if geometry is not None:
        batch["writes"] = torch.from_numpy(np.stack([pad(t.writes) for t in trajectories]))
        batch["reads"] = torch.from_numpy(np.stack([
            pad(np.stack([geometry.crop_cells_of(p[:2], p[2]) for p in t.poses])) for t in trajectories]))
    return batch


def other_goal_steps(trajectory: Trajectory, colour: int, reach: float) -> np.ndarray:
    """(T,) the steps at which the teacher called FOUND for a goal of another colour than colour,
    with no cylinder of colour within reach [m] (straight-line: FOUND's geodesic is no shorter):
    there, a FOUND for colour would be wrong."""
    if trajectory.cylinders is None:
        raise ValueError("the trajectory has no cylinder sites: give it cylinder_sites(episode)")
    others = trajectory.cylinders[trajectory.cylinders[:, 0] == colour, 1:]
    gaps = np.linalg.norm(trajectory.poses[:, None, :2] - others[None], axis=2)
    far = (gaps > reach).all(axis=1)
    return (trajectory.labels == FOUND) & (trajectory.goals != colour) & far


def other_goal_loss(model: torch.nn.Module, features: torch.Tensor, batch: dict[str, torch.Tensor],
                    trajectories: list[Trajectory], rng: np.random.Generator) -> torch.Tensor:
    """-log(1 - P(FOUND)) at the teacher's FOUND views of each episode, seen again with a goal
    colour drawn from all eight (one per episode, held the whole episode, as in an episode that
    looks for it; the steps whose own goal it is, or near a cylinder of it, do not count): the
    same frames ask for FOUND with one goal and forbid it with another, which only
    the goal's colour against the frame's can tell apart. (The learner's wrong FOUNDs were mostly
    at another goal's cylinder: it had learnt "a cylinder is near", not which colour.) The
    features do not depend on the goal, so only the recurrent core runs again."""
    colours = rng.integers(0, len(CATEGORIES), len(trajectories))
    length = batch["goals"].shape[1]
    steps = torch.from_numpy(np.stack([np.pad(other_goal_steps(t, int(c), MULTION_RULES.success_distance),
                                              (0, length - len(t.goals))) for t, c in zip(trajectories, colours)]))
    goals = torch.from_numpy(np.repeat(colours[:, None], length, axis=1))
    logits = model.core(features, goals, batch["previous"])
    others = [a for a in range(logits.shape[2]) if a != FOUND]
    log_not_found = torch.logsumexp(logits[..., others], dim=2) - torch.logsumexp(logits, dim=2)  # log(1 - P(FOUND))
    return -log_not_found[steps].sum()


def colour_head_for(model: torch.nn.Module) -> torch.nn.Linear:
    """The auxiliary colour head: from a step's features to colour_targets' logits."""
    return torch.nn.Linear(model.gru.input_size - 2 * model.goal_embedding.embedding_dim, len(REACHES) * len(CATEGORIES))


def colour_loss(head: torch.nn.Linear, features: torch.Tensor, batch: dict[str, torch.Tensor],
                trajectories: list[Trajectory]) -> torch.Tensor:
    """Binary cross-entropy of the head's logits against colour_targets, summed over the targets
    and the unpadded steps."""
    length = batch["goals"].shape[1]
    targets = torch.from_numpy(np.stack([
        np.pad(colour_targets(t.poses, t.cylinders, t.images[:, 3].astype(np.float32)), ((0, length - len(t.goals)), (0, 0)))
        for t in trajectories]))
    logits = head(features)
    mask = batch["mask"]
    return torch.nn.functional.binary_cross_entropy_with_logits(logits[mask], targets[mask], reduction="sum")


def resume_colour_head(state: dict, colour_head: torch.nn.Linear | None, checkpoint: Path) -> None:
    """Loads the checkpoint's colour head; refuses a resume that adds or drops the head (the
    optimiser's parameters would not match)."""
    if ("colour_head" in state) != (colour_head is not None):
        had = "with" if "colour_head" in state else "without"
        raise SystemExit(f"{checkpoint}: this run was trained {had} the colour head; resume it {had} "
                         "--colour-weight, or start a new --out with --init from its last round's weights")
    if colour_head is not None:
        colour_head.load_state_dict(state["colour_head"])


def train_epochs(model: torch.nn.Module, optimiser: torch.optim.Optimizer, data: list[Trajectory], epochs: int,
                 batch_size: int, geometry: MapGeometry | None, rng: np.random.Generator, log,
                 found_weight: float = 1.0, other_goal_weight: float = 0.0,
                 colour_head: torch.nn.Linear | None = None, colour_weight: float = 0.0) -> None:
    """Epochs of cross-entropy against the teacher's labels; found_weight scales FOUND's term (1:
    the policy's probabilities stay the teacher's frequencies, which sampling at evaluation needs);
    other_goal_weight scales other_goal_loss and colour_weight colour_loss (through colour_head,
    which the optimiser must hold too), each summed over the steps and divided by their number
    (with found_weight 1 too, a FOUND view counts once with its own goal and once with another).
    The loss logged is the total; the auxiliary parts are also logged alone."""
    weights = torch.tensor([found_weight, 1.0, 1.0, 1.0])
    for epoch in range(epochs):
        start, total, other_total, colour_total, steps, right = time.perf_counter(), 0.0, 0.0, 0.0, 0, 0
        order = rng.permutation(len(data))
        for i in range(0, len(order), batch_size):
            chosen = [data[j] for j in order[i:i + batch_size]]
            batch = batch_of(chosen, geometry)
            features = model.features(batch)
            logits = model.core(features, batch["goals"], batch["previous"])
            mask = batch["mask"]
            n = int(mask.sum())
            loss = torch.nn.functional.cross_entropy(logits[mask], batch["labels"][mask], weight=weights)
            if other_goal_weight:
                other = other_goal_loss(model, features, batch, chosen, rng) / n
                loss = loss + other_goal_weight * other
                other_total += other.item() * n
            if colour_weight:
                colour = colour_loss(colour_head, features, batch, chosen) / n
                loss = loss + colour_weight * colour
                colour_total += colour.item() * n
            optimiser.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
            optimiser.step()
            total, steps = total + loss.item() * n, steps + n
            right += int((logits[mask].argmax(1) == batch["labels"][mask]).sum())
        other_part = f" (other goals {other_total / steps:.3f})" if other_goal_weight else ""
        other_part += f" (colours {colour_total / steps:.3f})" if colour_weight else ""
        log(f"  epoch {epoch + 1}/{epochs}: loss {total / steps:.3f}{other_part}, agrees with the teacher on "
            f"{right / steps:.1%} of {steps} steps ({time.perf_counter() - start:.0f} s)")


def export(model: torch.nn.Module, config: dict, path: Path, provenance: dict) -> None:
    """The agent's weights file: float32 arrays by state-dict name, the config as JSON."""
    params = {k: v.detach().numpy().astype(np.float32) for k, v in model.state_dict().items()}
    np.savez(path, config=np.array(json.dumps({**config, "trained": provenance}, sort_keys=True)), **params)


def val_point(weights: Path, roller: Roller, episodes) -> dict:
    """Mean Success and Progress of the weights' agent on the val episodes, by the eval's own
    episode loop (the agent's every action applied, a wrong FOUND included)."""
    agent = LearnedAgent(weights)
    results = []
    for episode in episodes:
        record = run_episode(roller.task_for(episode), agent, episode)
        results.append({"success": record.metrics.success, "progress": record.metrics.progress, "steps": record.steps})
    return {k: float(np.mean([r[k] for r in results])) for k in ("success", "progress", "steps")}


def seconds_so_far(curve: list[dict]) -> float:
    """The training's seconds over the finished rounds: each round records the total at its end."""
    return curve[-1]["seconds"] if curve else 0


def commit() -> str:
    try:
        return subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--network", choices=sorted(CONFIGS), required=True)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--episodes", default="episodes/train.json")
    parser.add_argument("--val", default="episodes/val.json")
    parser.add_argument("--root", default="scenes")
    parser.add_argument("--bc-episodes", type=int, default=120)
    parser.add_argument("--rounds", type=int, default=3, help="DAgger rounds after behaviour cloning")
    parser.add_argument("--dagger-episodes", type=int, default=40)
    parser.add_argument("--epochs", type=int, default=4, help="epochs over the aggregated data per round")
    parser.add_argument("--batch", type=int, default=8, help="episodes per batch")
    parser.add_argument("--lr", type=float, default=1e-3)
    parser.add_argument("--found-weight", type=float, default=1.0, help="the loss weight of FOUND labels")
    parser.add_argument("--other-goal-weight", type=float, default=0.0,
                        help="the loss weight of the teacher's FOUND views seen again with a goal of another colour, "
                             "where FOUND is wrong (0: off)")
    parser.add_argument("--colour-weight", type=float, default=0.0,
                        help="the loss weight of an auxiliary head that tells from each step's image features which "
                             "goal colours stand in view nearby (0: off); the head is not part of the weights")
    parser.add_argument("--max-steps", type=int, default=400, help="step cap of the collected episodes")
    parser.add_argument("--noise", type=float, default=0.0,
                        help="collection: the probability that a random move replaces the action applied (DART)")
    parser.add_argument("--found-noise", type=float, default=0.0,
                        help="collection: the probability that a random move replaces a teacher's FOUND")
    parser.add_argument("--teacher", choices=sorted(TEACHERS), default="oracle",
                        help="who labels the states: the oracle (reads the ground truth) or sgolam (sees what the "
                             "learner sees)")
    parser.add_argument("--val-episodes", type=int, default=12)
    parser.add_argument("--val-max-steps", type=int, default=500)
    parser.add_argument("--init", type=Path, help="start from these weights (.npz, the same network)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    trained_at = commit()  # the code this process runs (HEAD at its start)
    out = args.out
    (out / "data").mkdir(parents=True, exist_ok=True)
    log_file = (out / "train.log").open("a")

    def log(line: str) -> None:
        print(line, flush=True)
        log_file.write(line + "\n")
        log_file.flush()

    config = CONFIGS[args.network]
    geometry = MapGeometry(**config["map"]) if "map" in config else None
    train_set = load_episodes(args.episodes, args.root).episodes
    val_set = load_episodes(args.val, args.root).episodes[: args.val_episodes]
    torch.manual_seed(args.seed)
    model = MODELS[args.network](config)
    if args.init is not None:
        model.load_state_dict({k: torch.from_numpy(v) for k, v in load_weights(args.init).params.items()})
    colour_head = colour_head_for(model) if args.colour_weight else None
    trained = list(model.parameters()) + (list(colour_head.parameters()) if colour_head else [])
    optimiser = torch.optim.Adam(trained, lr=args.lr)
    checkpoint = out / "checkpoint.pt"
    curve_path = out / "curve.json"
    curve = json.loads(curve_path.read_text()) if curve_path.exists() else []
    if checkpoint.exists():
        state = torch.load(checkpoint)
        model.load_state_dict(state["model"])
        resume_colour_head(state, colour_head, checkpoint)
        optimiser.load_state_dict(state["optimiser"])
        log(f"resuming after round {len(curve) - 1}")
    roller = Roller(args.root, config, args.max_steps, args.noise, args.found_noise, args.teacher)
    val_roller = Roller(args.root, config, args.val_max_steps)
    data: list[Trajectory] = []
    seconds = seconds_so_far(curve)
    for round_ in range(args.rounds + 1):
        round_dir = out / "data" / f"round{round_}"
        round_dir.mkdir(exist_ok=True)
        start = time.perf_counter()
        beta = 1.0 if round_ == 0 else 0.5 ** round_
        learner = None if round_ == 0 else LearnedAgent(out / f"round{round_ - 1}.npz")
        count = args.bc_episodes if round_ == 0 else args.dagger_episodes
        chosen = episodes_round_robin(train_set, count, np.random.default_rng([args.seed, round_]))
        driver = f"the teacher, {args.teacher}" if learner is None else f"the learner, beta {beta}"
        log(f"round {round_}: {count} episodes, {driver}")
        for i, episode in enumerate(chosen):
            path = round_dir / f"{episode.episode_id}.npz"  # one file an episode: a stopped run resumes there
            if path.exists():
                data.append(replace(load_trajectory(path), cylinders=cylinder_sites(episode)))
                continue
            trajectory, m = roller.run(episode, learner, beta, np.random.default_rng([args.seed, round_, i]))
            save_trajectory(path, trajectory)
            data.append(trajectory)
            log(f"  episode {i + 1}/{count} {episode.episode_id}: {m['steps']} steps, "
                f"success {m['success']:.0f}, progress {m['progress']:.2f}")
        rng = np.random.default_rng([args.seed, round_, count])
        if round_ < len(curve):
            continue  # trained and measured before
        train_epochs(model, optimiser, data, args.epochs, args.batch, geometry, rng, log, args.found_weight,
                     args.other_goal_weight, colour_head, args.colour_weight)
        seconds += time.perf_counter() - start
        weights = out / f"round{round_}.npz"
        provenance = {"commit": trained_at, "round": round_, "episodes": len(data), "found_weight": args.found_weight,
                      "other_goal_weight": args.other_goal_weight, "colour_weight": args.colour_weight,
                      "teacher": args.teacher, "noise": args.noise, "found_noise": args.found_noise,
                      "epochs": args.epochs, "init_sha256": weights_sha256(args.init) if args.init else None,
                      "steps": int(sum(len(t.goals) for t in data)), "seed": args.seed,
                      "torch": torch.__version__, "seconds": round(seconds)}
        export(model, config, weights, provenance)
        torch.save({"model": model.state_dict(), "optimiser": optimiser.state_dict(),
                    **({"colour_head": colour_head.state_dict()} if colour_head else {})}, checkpoint)
        point = val_point(weights, val_roller, val_set)
        curve.append({"round": round_, **provenance, **{f"val_{k}": v for k, v in point.items()}, "val_episodes": len(val_set),
                      "val_max_steps": args.val_max_steps})
        curve_path.write_text(json.dumps(curve, indent=1) + "\n")
        log(f"round {round_} done: val ({len(val_set)} episodes, {args.val_max_steps} steps at most) "
            f"success {point['success']:.2f}, progress {point['progress']:.2f}; {seconds / 60:.1f} min so far")
    roller.close()
    val_roller.close()


if __name__ == "__main__":
    main()
