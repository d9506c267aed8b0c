"""The learned agents (NoMap, ProjNeuralMap): the numpy forward pass is the torch one, the
shipped weights run an episode and are pinned by their sha256 in run.json's config text, bad
weights files are one line of bad input, and (where torch is installed) training learns."""

from __future__ import annotations

import hashlib
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from sgolam_cli.agents.learned.agent import WEIGHTS_DIR, LearnedAgent, WeightsError, resolve_weights
from sgolam_cli.agents.learned.inputs import MapGeometry, goal_input
from sgolam_cli.agents.base import FOUND, MOVE_FORWARD, TURN_LEFT, TaskInfo
from sgolam_cli.agents.registry import config_text, load_agent
from sgolam_cli.errors import InputError

REPO = Path(__file__).resolve().parents[2]
NETWORKS = ("nomap", "projneural")


def synthetic_trajectory(config: dict, steps: int, seed: int):
    """Network inputs along a made-up walk: random images (depth with holes and far returns),
    poses that move and turn, goals that change, actions and labels."""
    from examples.imitation.rollouts import Trajectory

    rng = np.random.default_rng(seed)
    size = config["image_size"]
    images = rng.random((steps, 4, size, size)).astype(np.float32)
    images[:, 3] = np.where(rng.random((steps, size, size)) < 0.1, 0.0, images[:, 3])
    goals = np.repeat(rng.integers(0, 8, 3), -(-steps // 3))[:steps]
    poses = np.cumsum(rng.normal(0, 0.3, (steps, 3)), axis=0)
    geometry = MapGeometry(**config["map"]) if "map" in config else None
    writes = np.stack([geometry.write_cells(images[t, 3], poses[t, :2], poses[t, 2]) if geometry else np.zeros(0, int)
                       for t in range(steps)])
    taken = rng.integers(0, 4, steps)
    labels = (goals % 3) + 1  # a function of the goal: learnable from the goal embedding
    return Trajectory(images.astype(np.float16), goals, taken, labels, writes.astype(np.int64), poses)


@pytest.mark.parametrize("network", NETWORKS)
def test_the_numpy_forward_pass_is_the_torch_one(network, tmp_path):
    torch = pytest.importorskip("torch")
    from examples.imitation.models import MODELS
    from examples.imitation.networks_config import CONFIGS
    from examples.imitation.rollouts import previous_actions
    from examples.imitation.train import batch_of, export

    config = CONFIGS[network]
    torch.manual_seed(0)
    model = MODELS[network](config)
    export(model, config, tmp_path / "w.npz", {})
    trajectory = synthetic_trajectory(config, 30, seed=1)
    geometry = MapGeometry(**config["map"]) if "map" in config else None
    with torch.no_grad():
        expected = model(batch_of([trajectory], geometry))[0].numpy()
    net = LearnedAgent(tmp_path / "w.npz").net
    net.reset()
    previous = previous_actions(trajectory.taken)
    got = [net.step(trajectory.images[t].astype(np.float32), int(trajectory.goals[t]), int(previous[t]),
                    (trajectory.poses[t, :2], trajectory.poses[t, 2])) for t in range(30)]
    assert np.abs(expected).max() > 1e-3
    np.testing.assert_allclose(np.array(got), expected, atol=1e-4, rtol=1e-3)


def test_training_a_few_hundred_steps_learns_the_labels():
    torch = pytest.importorskip("torch")
    from examples.imitation.models import MODELS
    from examples.imitation.networks_config import CONFIGS
    from examples.imitation.train import train_epochs

    config = CONFIGS["nomap"]
    torch.manual_seed(0)
    model = MODELS["nomap"](config)
    data = [synthetic_trajectory(config, 60, seed=s) for s in range(5)]  # 300 steps
    optimiser = torch.optim.Adam(model.parameters(), lr=3e-3)
    lines: list[str] = []
    train_epochs(model, optimiser, data, 8, 5, None, np.random.default_rng(0), lines.append)
    first, last = (float(line.split("loss ")[1].split(",")[0]) for line in (lines[0], lines[-1]))
    assert last < 0.2 * first, lines


def labelled_found_everywhere(config: dict, seed: int, goal: int, cylinders: np.ndarray, steps: int = 40):
    t = synthetic_trajectory(config, steps, seed=seed)
    return replace(t, goals=np.full(steps, goal), labels=np.full(steps, FOUND), cylinders=cylinders)


@pytest.mark.parametrize("other_goal_weight", [0.0, 1.0])
def test_the_other_goal_loss_teaches_that_found_depends_on_the_goal(other_goal_weight):
    """Every label FOUND, for goals of colour 1, every cylinder far away: cross-entropy alone
    learns FOUND whatever the goal; with the other-goal term, FOUND for colour 1 only."""
    torch = pytest.importorskip("torch")
    from examples.imitation.models import MODELS
    from examples.imitation.networks_config import CONFIGS
    from examples.imitation.train import batch_of, train_epochs

    config = CONFIGS["nomap"]
    torch.manual_seed(0)
    model = MODELS["nomap"](config)
    far = np.array([[c, 1e3, 1e3] for c in range(8)], float)
    data = [labelled_found_everywhere(config, s, 1, far, steps=40 - 4 * s) for s in range(6)]  # padded batches
    optimiser = torch.optim.Adam(model.parameters(), lr=3e-3)
    train_epochs(model, optimiser, data, 15, 2, None, np.random.default_rng(0), lambda line: None,
                 other_goal_weight=other_goal_weight)
    batch = batch_of(data, None)
    with torch.no_grad():
        own_found = torch.softmax(model(batch), 2)[..., FOUND][batch["mask"]].mean().item()
        batch["goals"] = (torch.arange(6)[:, None] + 2).expand(6, 40)  # colours 2-7: FOUND for none of them
        other_found = torch.softmax(model(batch), 2)[..., FOUND][batch["mask"]].mean().item()
    assert own_found > 0.9
    assert (other_found < 0.1) if other_goal_weight else (other_found > 0.5), (own_found, other_found)


def test_another_goal_s_found_is_wrong_only_at_the_teacher_s_founds_away_from_its_colour():
    pytest.importorskip("torch")
    from examples.imitation.networks_config import CONFIGS
    from examples.imitation.train import other_goal_steps

    cylinders = np.array([[2, 0.0, 0.0], [5, 10.0, 0.0]])  # colour 2 at the start, 5 ten metres ahead
    t = replace(labelled_found_everywhere(CONFIGS["nomap"], 0, 2, cylinders),
                poses=np.column_stack([np.linspace(0, 10, 40), np.zeros(40), np.zeros(40)]))
    t.labels[::2] = MOVE_FORWARD  # every other step the teacher moves on: no FOUND view there
    near_five = t.poses[:, 0] >= 10 - 1.5
    np.testing.assert_array_equal(other_goal_steps(t, 5, 1.5), (t.labels == FOUND) & ~near_five)
    assert not other_goal_steps(t, 2, 1.5).any()  # the goal itself
    np.testing.assert_array_equal(other_goal_steps(t, 7, 1.5), t.labels == FOUND)  # a colour not in the house


def shown(poses, cylinders, depth_m: float = 10.0, size: int = 64) -> np.ndarray:
    from examples.imitation.colour_labels import colour_targets

    depth = np.full((len(poses), size, size), depth_m / 10.0, np.float32)
    return colour_targets(np.asarray(poses, float), np.asarray(cylinders, float), depth).reshape(len(poses), 2, 8)


def test_a_colour_is_shown_ahead_within_the_view_and_reach_and_not_behind_a_wall():
    red_ahead, pink_at_3m = [0, 1.0, 0.0], [5, 3.0, 0.3]
    at_start = [[0.0, 0.0, 0.0]]
    got = shown(at_start, [red_ahead, pink_at_3m])[0]
    assert got[0].tolist() == [1, 0, 0, 0, 0, 0, 0, 0]  # FOUND's reach: red only
    assert got[1].tolist() == [1, 0, 0, 0, 0, 1, 0, 0]  # the approach's: pink too
    assert not shown(at_start, [red_ahead], depth_m=0.4).any()  # a wall 0.4 m ahead hides it
    assert not shown([[2.0, 0.0, 0.0]], [red_ahead]).any()  # behind the agent
    assert not shown(at_start, [[0, 0.5, 0.9]]).any()  # 61 degrees left: outside the 79 degree view
    assert shown([[0.0, 0.0, np.pi / 2]], [[0, 0.0, 1.0]])[0, 0, 0] == 1  # turned left, it faces the left


def test_the_wall_that_hides_a_colour_is_the_one_in_its_own_column():
    from examples.imitation.colour_labels import colour_targets

    depth = np.full((1, 64, 64), 1.0, np.float32)
    depth[:, :, 32:] = 0.04  # a wall 0.4 m ahead on the right half of the frame only
    left, right = [1, 1.0, 0.3], [2, 1.0, -0.3]
    got = colour_targets(np.zeros((1, 3)), np.array([left, right]), depth).reshape(2, 8)
    assert got[0, 1] == 1 and got[0, 2] == 0


def test_the_colour_head_learns_which_colour_the_frames_show():
    """Frames whose colour labels follow their red channel: the head, through the features, learns it."""
    torch = pytest.importorskip("torch")
    from examples.imitation.models import MODELS
    from examples.imitation.networks_config import CONFIGS
    from examples.imitation.train import batch_of, colour_head_for, colour_loss, train_epochs

    torch.set_num_threads(1)  # small batches: threads only contend on a busy machine
    config = CONFIGS["nomap"]
    torch.manual_seed(0)
    model = MODELS["nomap"](config)
    ahead = np.column_stack([np.zeros(40), np.zeros(40), np.zeros(40)])
    data = []
    for s in range(6):
        colour = s % 2 * 3  # red (0) or yellow (3), 1 m ahead in open space
        t = replace(synthetic_trajectory(config, 40, seed=s), poses=ahead, cylinders=np.array([[colour, 1.0, 0.0]]))
        t.images[:, 3] = 1.0
        t.images[:, 0] = float(colour == 0)
        data.append(t)
    head = colour_head_for(model)
    optimiser = torch.optim.Adam(list(model.parameters()) + list(head.parameters()), lr=3e-3)
    batch = batch_of(data, None)
    before = colour_loss(head, model.features(batch), batch, data).item()
    lines: list[str] = []
    train_epochs(model, optimiser, data, 30, 2, None, np.random.default_rng(0), lines.append,
                 colour_head=head, colour_weight=1.0)
    after = colour_loss(head, model.features(batch), batch, data).item()
    assert "colours" in lines[-1]
    assert after < 0.02 * before, (before, after)  # a bias alone leaves about a quarter of it


@pytest.mark.parametrize("encoded", [True, False])
def test_the_colour_probe_finds_a_colour_only_where_the_features_hold_it(encoded):
    torch = pytest.importorskip("torch")
    from examples.imitation.colour_probe import probe, roc_auc

    torch.set_num_threads(1)  # a linear layer: threads only contend on a busy machine
    assert roc_auc(np.array([0, 0, 1, 1]), np.array([0.1, 0.2, 0.3, 0.4])) == 1.0
    assert roc_auc(np.array([0, 1, 0, 1]), np.array([0.1, 0.2, 0.3, 0.4])) == 0.75
    rng = np.random.default_rng(0)
    features, targets = [], []
    for _ in range(8):
        colour = rng.integers(0, 8, 200)
        y = np.zeros((200, 16), np.float32)
        y[np.arange(200), colour] = y[np.arange(200), 8 + colour] = 1
        x = rng.normal(size=(200, 32)).astype(np.float32)
        if encoded:
            x[np.arange(200), colour] += 4.0
        features.append(x)
        targets.append(y)
    m = probe(features, targets, steps=500)
    assert m["near_steps"] == 400
    assert (m["top_colour_right"] > 0.9) if encoded else (m["top_colour_right"] < 0.3), m


def test_a_resume_that_adds_or_drops_the_colour_head_is_refused_in_one_line(tmp_path):
    torch = pytest.importorskip("torch")
    from examples.imitation.train import resume_colour_head

    head = torch.nn.Linear(3, 16)
    with pytest.raises(SystemExit, match="trained without the colour head; resume it without --colour-weight"):
        resume_colour_head({"model": {}}, head, tmp_path / "checkpoint.pt")
    with pytest.raises(SystemExit, match="trained with the colour head; resume it with --colour-weight"):
        resume_colour_head({"colour_head": head.state_dict()}, None, tmp_path / "checkpoint.pt")
    other = torch.nn.Linear(3, 16)
    resume_colour_head({"colour_head": head.state_dict()}, other, tmp_path / "checkpoint.pt")
    assert torch.equal(other.weight, head.weight)


def test_the_cylinder_sites_are_where_the_gps_puts_an_agent_at_each_cylinder():
    from examples.imitation.rollouts import cylinder_sites
    from sgolam_cli.task.multion import MultiONTask
    from sgolam_cli.task.scene import LoadedScene
    from sgolam_cli.world.dataset.episodes import load_episodes

    episode = load_episodes(REPO / "episodes" / "minival.json", REPO / "scenes").episodes[0]
    scene = LoadedScene.from_disk(REPO / "scenes", episode.scene_id, render=False)
    try:
        task = MultiONTask(scene)
        task.reset(episode)
        for cylinder, site in zip(episode.cylinders, cylinder_sites(episode)):
            task.position = np.asarray(cylinder.position[:2], float)
            assert site[0] == cylinder.category_id
            np.testing.assert_allclose(site[1:], task.observe()["gps"], atol=1e-5)
    finally:
        scene.close()


def test_a_wrong_found_at_another_goal_is_told_from_one_at_none():
    """The oracle walks to the second goal as if it were the first: replayed on the episode as
    it is, its FOUND there is a wrong FOUND at goal 2; a FOUND at the start is at no goal."""
    from examples.imitation.wrong_found_sites import ANOTHER_GOAL, NO_GOAL, site_of_wrong_found
    from sgolam_cli.agents.baselines import OracleAgent
    from sgolam_cli.eval.runner import run_episode
    from sgolam_cli.task.multion import MultiONTask
    from sgolam_cli.task.scene import LoadedScene
    from sgolam_cli.world.dataset.episodes import load_episodes

    episode = load_episodes(REPO / "episodes" / "minival.json", REPO / "scenes").episodes[0]
    swapped = replace(episode, goals=(episode.goals[1], episode.goals[0], *episode.goals[2:]))
    scene = LoadedScene.from_disk(REPO / "scenes", episode.scene_id, render=False)
    try:
        task, actions = MultiONTask(scene), []
        run_episode(task, OracleAgent(), swapped, actions)
        to_second = actions[: actions.index(FOUND) + 1]
        assert site_of_wrong_found(task, episode, to_second) == (ANOTHER_GOAL, 1)
        task.reset(episode)
        start_far = all(task.goal_distance(i) > task.config.success_distance for i in range(episode.num_goals))
        assert start_far and site_of_wrong_found(task, episode, [FOUND]) == (NO_GOAL, None)
        with pytest.raises(ValueError, match="not a wrong FOUND"):
            site_of_wrong_found(task, episode, [MOVE_FORWARD, TURN_LEFT])
    finally:
        scene.close()


@pytest.mark.parametrize("network", NETWORKS)
def test_the_shipped_weights_run_a_minival_episode(network, realistic_scene):
    from sgolam_cli.eval.runner import run_episode
    from sgolam_cli.task.multion import MultiONTask
    from sgolam_cli.task.spec import MULTION_RULES

    scene, episode = realistic_scene
    task = MultiONTask(scene, replace(MULTION_RULES, max_steps=30))
    actions: list[int] = []
    record = run_episode(task, load_agent(network), episode, actions)
    assert record.end_reason in ("success", "wrong_found", "max_steps") and 1 <= len(actions) <= 30


@pytest.mark.parametrize("network", NETWORKS)
def test_the_network_is_fed_our_id_of_the_multion_goal(network):
    """The embedding's rows are our category ids (the shipped weights were trained on them)."""
    agent = load_agent(network)
    fed = []
    agent.net.step = lambda image, goal, previous, pose: fed.append(goal) or np.zeros(4, np.float32)
    agent.reset(TaskInfo())
    for multion in range(8):
        agent.act({"rgb": np.zeros((256, 256, 3), np.uint8), "depth": np.ones((256, 256), np.float32),
                   "gps": np.zeros(2, np.float32), "compass": 0.0, "multiobjectgoal": multion, "collided": False})
    ours = {"red": 0, "green": 1, "blue": 2, "cyan": 3, "magenta": 4, "yellow": 5, "black": 6, "white": 7}
    assert fed == [ours[c] for c in ("red", "green", "blue", "yellow", "white", "magenta", "black", "cyan")]
    assert [goal_input({"multiobjectgoal": m}) for m in range(8)] == fed  # what training records


@pytest.mark.parametrize("network", NETWORKS)
def test_run_json_records_the_shipped_weights_sha256(network):
    sha = hashlib.sha256((WEIGHTS_DIR / f"{network}.npz").read_bytes()).hexdigest()
    text = config_text(network)
    assert f"weights_sha256 = '{sha}'" in text and f'"network": "{network}"' in text


def test_a_run_s_record_finds_the_shipped_weights_only_while_their_sha_matches(tmp_path):
    shipped = WEIGHTS_DIR / "nomap.npz"
    record = tmp_path / "config.toml"
    record.write_text(config_text("nomap"))
    assert resolve_weights(shipped, record) == shipped
    record.write_text("weights_sha256 = '" + "0" * 64 + "'\n")
    with pytest.raises(WeightsError, match="records weights 000000000000"):
        resolve_weights(shipped, record)


@pytest.mark.parametrize("content", [b"not a zip", b"PK\x03\x04 broken zip"])
def test_a_file_that_is_not_weights_is_bad_input(tmp_path, content):
    bad = tmp_path / "weights.npz"
    bad.write_bytes(content)
    with pytest.raises(InputError) as e:
        load_agent("nomap", bad)
    assert "weights.npz" in str(e.value) and "examples/imitation/train.py" in str(e.value)


def test_weights_without_a_known_network_are_refused(tmp_path):
    path = tmp_path / "w.npz"
    np.savez(path, config=np.array('{"network": "vismemory"}'))
    with pytest.raises(InputError, match="names no known network"):
        load_agent("projneural", path)


def test_noise_injection_applies_random_moves_and_keeps_the_oracle_s_labels():
    from examples.imitation.networks_config import CONFIGS
    from examples.imitation.rollouts import Roller
    from sgolam_cli.world.dataset.episodes import load_episodes

    episode = load_episodes(REPO / "episodes" / "minival.json", REPO / "scenes").episodes[0]
    clean = Roller(str(REPO / "scenes"), CONFIGS["nomap"], 40)
    noisy = Roller(str(REPO / "scenes"), CONFIGS["nomap"], 40, noise=1.0, found_noise=1.0)
    half = Roller(str(REPO / "scenes"), CONFIGS["nomap"], 40, noise=0.5)
    try:
        followed, _ = clean.run(episode, None, 1.0, np.random.default_rng(0))
        perturbed, _ = noisy.run(episode, None, 1.0, np.random.default_rng(0))
        mixed, _ = half.run(episode, None, 1.0, np.random.default_rng(0))
    finally:
        for roller in (clean, noisy, half):
            roller.close()
    off_path = mixed.taken != mixed.labels  # a random move can be the oracle's own
    assert off_path.any() and not off_path.all() and off_path.mean() < 0.5
    np.testing.assert_array_equal(followed.taken, followed.labels)  # no noise: the oracle's own episode
    assert 0 not in perturbed.taken  # every action applied is a random move, a FOUND included
    assert (perturbed.taken != perturbed.labels).any()
    assert len(perturbed.labels) == 40


def test_the_found_threshold_is_the_one_whose_first_found_finds_the_most_first_goals():
    from examples.imitation.tune_found import choose, first_found

    reach = np.array([False, False, True, True])
    assert first_found(np.array([0.2, 0.6, 0.9, 0.1]), reach, 0.5) == "wrong"
    assert first_found(np.array([0.2, 0.6, 0.9, 0.1]), reach, 0.7) == "right"
    assert first_found(np.array([0.2, 0.6, 0.9, 0.1]), reach, 0.95) == "none"
    traces = [(np.array([0.2, 0.6, 0.9]), np.array([False, False, True])),  # right from 0.65 to 0.9
              (np.array([0.5, 0.2, 0.8]), np.array([False, False, True]))]  # right from 0.55 to 0.8
    best, table = choose(traces)
    assert best == 0.8 and table[best] == {"right": 2, "wrong": 0, "none": 0}
    assert table[0.5] == {"right": 0, "wrong": 2, "none": 0}
    sure = [(np.array([0.96, 0.985]), np.array([False, True]))]  # wrong at 0.96, right at 0.985
    assert choose(sure)[0] == 0.98  # the grid goes on past 0.95


def test_a_resumed_training_counts_each_finished_round_once():
    pytest.importorskip("torch")
    from examples.imitation.train import seconds_so_far

    # each round's seconds is the run's total at its end: a resume goes on from the last one
    assert seconds_so_far([{"seconds": 600}, {"seconds": 1000}, {"seconds": 1900}]) == 1900
    assert seconds_so_far([]) == 0


def test_the_sgolam_teacher_is_the_shipped_agent_and_reads_the_action_applied():
    from examples.imitation.networks_config import CONFIGS
    from examples.imitation.rollouts import Roller
    from sgolam_cli.agents.sgolam.agent import SGoLAMAgent
    from sgolam_cli.eval.runner import StepHook, run_episode
    from sgolam_cli.task.spec import FOUND, TURN_LEFT
    from sgolam_cli.world.dataset.episodes import load_episodes

    class Actions(StepHook):
        def __init__(self):
            self.taken, self.first = [], None

        def started(self, task) -> None:
            self.task_info = task.task_info()

        def acted(self, obs: dict, action: int) -> None:
            self.taken.append(action)
            self.first = self.first or obs

        def go_on(self) -> bool:
            return len(self.taken) < 60

    episode = load_episodes(REPO / "episodes" / "minival.json", REPO / "scenes").episodes[0]
    roller = Roller(str(REPO / "scenes"), CONFIGS["nomap"], 60, teacher="sgolam")
    try:
        taught, _ = roller.run(episode, None, 1.0, np.random.default_rng(0))
        own = Actions()
        run_episode(roller.task_for(episode), SGoLAMAgent(), episode, hook=own)
    finally:
        roller.close()
    np.testing.assert_array_equal(taught.labels, own.taken)  # its own episode: the eval's sgolam
    second = []  # the entry's rule: a TURN_LEFT after every FOUND applied
    for apply in (False, True):
        paper = SGoLAMAgent("paper")
        paper.reset(own.task_info)
        assert paper.act(own.first) != FOUND
        if apply:
            paper.applied(FOUND)
        second.append(paper.act(own.first))
    assert second[0] != TURN_LEFT and second[1] == TURN_LEFT
