"""Challenge tracks: each a named, versioned set of task rules (goal count, distractors, success
distance and what it is measured to, step limit, noise). ``sgolam eval --track NAME`` picks one;
an episode file may name the track it was made for, run.json records every rule of its track,
the leaderboard groups runs by track and compare refuses two tracks, naming the rule that differs.

Sources: MultiON 2021 and 2022 from the challenge repository 3dlg-hcvc/multion-challenge (2022:
5-ON, SUCCESS_DISTANCE 1.0, MAX_EPISODE_STEPS 2500, distractors, the same sensors); the noise
recipe of the Habitat 2020 PointNav challenge (facebookresearch/habitat-challenge,
configs/challenge_pointnav2020.local.rgbd.yaml: GaussianNoiseModel intensity_constant 0.1,
RedwoodDepthNoiseModel, LoCoBot Proportional actuation at NOISE_MULTIPLIER 0.5). Every MultiON
track gives MultiON's goal sensor (saimwani/multiON, MultiGoalSensor: ``multiobjectgoal``, the
current goal only); the one track that hands out the goal list and our ids says so in its note,
and its runs are marked.
A change of a track's rules is a new version of it.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace

from sgolam_cli.errors import InputError
from sgolam_cli.task.spec import GOAL_LIST_SENSOR, GOAL_LIST_TRACK, NoiseSpec, TaskConfig
from sgolam_cli.world.dataset.episodes import EpisodeSet

DEFAULT_TRACK = "multion2021"


@dataclass(frozen=True)
class Track:
    """One challenge's rules.

    goals: goals per episode of the track's val set; its episode files hold 1 to goals.
    distractors: cylinders of other colours per episode.
    """

    name: str
    version: int
    goals: int
    distractors: int
    rules: TaskConfig
    note: str

    def describe(self) -> dict:
        """Every rule the track sets, as run.json records it."""
        return {"name": self.name, "version": self.version, "goals": self.goals, "distractors": self.distractors,
                **asdict(self.rules), "note": self.note}


TRACKS = {t.name: t for t in (
    Track("multion2021", 1, 3, 0, TaskConfig(),
          "MultiON 2021: 1-3 goals, FOUND within 1.5 m of the goal's centre, 2500 steps, no noise"),
    Track("multion2022", 1, 5, 3, TaskConfig(success_distance=1.0),
          "MultiON 2022 (5-ON): FOUND within 1.0 m, 2500 steps, distractors (here the 3 other colours)"),
    Track("multion2021-noisy", 1, 3, 0, TaskConfig(noise=NoiseSpec(rgb_intensity=0.1, depth_multiplier=1.0,
                                                                   actuation_multiplier=0.5)),
          "MultiON 2021 with the Habitat 2020 PointNav noise: Gaussian RGB (0.1), Redwood-style depth "
          "(no distortion table), LoCoBot Proportional actuation at 0.5; GPS and compass noiseless"),
    Track("multion2023-cylinders", 1, 3, 5, TaskConfig(success_distance=1.0, success_to="view_points"),
          "MultiON 2023 style with cylinders: 3 goals, 5 distractors, FOUND within 1.0 m of the goal's view "
          "points; the 2023 challenge used ShapeNet objects, not cylinders"),
    Track(GOAL_LIST_TRACK, 1, 3, 0, TaskConfig(goal_sensor=GOAL_LIST_SENSOR),
          "MultiON 2021's rules, but agents are also handed every goal in visiting order and our category ids "
          "(objectgoal, goals, TaskInfo.goals), which MultiON's agents never got: for clients written "
          "against them; its runs are marked (goal list)"),
)}


def get_track(name: str, source: str = "--track") -> Track:
    """The track of that name; bad input naming ``source`` for any other name."""
    if name not in TRACKS:
        raise InputError(source, f"unknown track {name!r}", fix="use one of " + ", ".join(TRACKS))
    return TRACKS[name]


def rule_differences(a: dict, b: dict) -> list[str]:
    """The rules two recorded tracks (``Track.describe()`` dicts) differ in: 'rule: a -> b' each."""
    keys = [k for k in dict.fromkeys([*a, *b]) if k != "note"]
    return [f"{k}: {a.get(k)!r} -> {b.get(k)!r}" for k in keys if a.get(k) != b.get(k)]


def same_episodes(a: Track, b: Track) -> bool:
    """Whether two tracks take the same episodes and judge them alike: they differ at most in the
    goal sensor, which changes what agents are told, not the episodes."""
    same_rules = replace(a.rules, goal_sensor=b.rules.goal_sensor) == b.rules
    return (a.goals, a.distractors) == (b.goals, b.distractors) and same_rules


def check_track_episodes(track: Track, episode_set: EpisodeSet) -> None:
    """Refuses an episode file made for another track (one that differs only in its goal sensor
    is this one's), and, in a file made for this one, an episode with more goals or another
    number of distractors than the track sets. A file that names no track (one made before
    tracks) runs on any."""
    if episode_set.track is None:
        return
    made_for = TRACKS.get(episode_set.track)
    if episode_set.track != track.name and not (made_for and same_episodes(made_for, track)):
        rules = "; ".join(rule_differences(made_for.describe(), track.describe())) if made_for else "an unknown track"
        raise InputError(episode_set.path, f"made for track {episode_set.track!r}, not {track.name!r} ({rules})",
                         field="track", fix=f"pass --track {episode_set.track}, or an episode file of {track.name}")
    for i, ep in enumerate(episode_set.episodes):
        if ep.num_goals > track.goals or len(ep.distractors) != track.distractors:
            raise InputError(episode_set.path, f"{ep.num_goals} goals and {len(ep.distractors)} distractors; track "
                             f"{track.name} has 1 to {track.goals} goals and {track.distractors} distractors",
                             field=f"episodes[{i}]", fix=f"regenerate it with `sgolam episodes generate --track {track.name}`")
