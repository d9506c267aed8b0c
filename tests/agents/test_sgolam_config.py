"""SGoLAM configuration: the shipped files, and errors that name the key and the allowed set."""

from __future__ import annotations

import dataclasses
from pathlib import Path
import tomllib

import pytest

from sgolam_cli.agents.sgolam.config import CONFIG_DIR, SGoLAMConfig, config_from_dict, load_config
from sgolam_cli.errors import InputError


def test_paper_config_lists_every_field_with_the_papers_values():
    data = tomllib.loads((CONFIG_DIR / "paper.toml").read_text())
    defaults = SGoLAMConfig()
    for section in dataclasses.fields(SGoLAMConfig):
        listed = set(data[section.name])
        expected = {f.name for f in dataclasses.fields(getattr(defaults, section.name))}
        assert listed == expected, section.name
    paper = load_config("paper")
    assert paper.goals.epsilon == 0.001
    assert paper.goals.min_component == 50
    assert paper.policy.found_distance == 0.7
    assert paper.policy.frontier_rule == "largest"
    assert paper.policy.startup_turns == 12
    assert paper.policy.waypoint_lookahead == 0.3
    assert paper.policy.heading_tolerance_deg == 20.0
    assert paper.policy.collision_distance == 0.03
    assert paper.goals.cache_all_colours is True


def test_named_and_path_configs_load(tmp_path):
    assert load_config("default") == load_config(CONFIG_DIR / "default.toml")
    path = tmp_path / "mine.toml"
    path.write_text('[planner]\nplanner = "astar"\n[mapping]\nmap_size = 400\n')
    config = load_config(str(path))
    assert config.planner.planner == "astar"
    assert config.mapping.map_size == 400
    assert config.policy == SGoLAMConfig().policy  # untouched sections keep their defaults


def test_unknown_key_names_the_key_and_lists_the_allowed_ones():
    with pytest.raises(InputError, match=r"mine.toml: goals.epsilom: unknown key 'epsilom'.*epsilon, min_component"):
        config_from_dict({"goals": {"epsilom": 0.1}}, source="mine.toml")


def test_unknown_section_is_refused():
    with pytest.raises(InputError, match=r"unknown section 'mapper'.*mapping, goals, planner, policy"):
        config_from_dict({"mapper": {}})


@pytest.mark.parametrize("section, key, value, message", [
    ("policy", "frontier_rule", "random", r"unknown value 'random'.*largest, nearest, utility"),
    ("planner", "planner", "wavefront", r"use one of: dstar_lite, astar, dijkstra"),
    ("mapping", "occupancy_update", "max", r"use one of: sticky, logodds"),
    ("mapping", "registration", "bilinear", r"use one of: exact, entry_warp"),
    ("goals", "min_component", 0, r"out of range.*>= 1"),
    ("goals", "epsilon", 0.9, r"out of range.*<= 0.5"),
    ("goals", "cache_all_colours", 1, r"expected bool"),
    ("policy", "startup_turns", 2.5, r"expected int"),
    ("planner", "unknown_cost", 0.5, r">= 1.0"),
    ("policy", "recovery_side", "random", r"use one of: episode, streak"),
    ("policy", "startup_side", "up", r"use one of: left, right"),
    ("policy", "hover_steps", -1, r"out of range"),
    ("mapping", "cell_size", float("nan"), r"expected float, got nan"),  # NaN passed every range check
    ("goals", "epsilon", float("nan"), r"expected float, got nan"),
    ("policy", "startup_turns", True, r"expected int, got True"),
])
def test_bad_values_are_refused_with_the_field(section, key, value, message):
    with pytest.raises(InputError, match=message) as caught:
        config_from_dict({section: {key: value}})
    assert caught.value.field == f"{section}.{key}"


def test_inconsistent_values_are_refused():
    with pytest.raises(InputError, match="height band"):
        config_from_dict({"mapping": {"obstacle_min_height": 0.9}})
    with pytest.raises(InputError, match="divisible by planner.downsample"):
        config_from_dict({"mapping": {"map_size": 551}})
    with pytest.raises(InputError, match="odd size") as caught:
        config_from_dict({"goals": {"rgb_denoise_kernel": 4}})
    assert caught.value.field == "goals.rgb_denoise_kernel"


@pytest.mark.parametrize("mapping", [{"free_space": "fan"}, {"free_space": "band_samples", "occupancy_update": "logodds"}])
def test_entry_warp_registration_needs_the_entrys_vacant_map_and_sticky_cells(mapping):
    with pytest.raises(InputError, match=r"registration 'entry_warp' needs free_space 'band_samples' and "
                       r"occupancy_update 'sticky'") as caught:
        config_from_dict({"mapping": {"registration": "entry_warp", **mapping}})
    assert caught.value.field == "mapping.registration"
    config = config_from_dict({"mapping": {"registration": "entry_warp", "free_space": "band_samples"}})
    assert config.mapping.registration == "entry_warp"
    assert load_config("paper").mapping.registration == "exact"
    with pytest.raises(InputError, match="under half a cell") as caught:
        config_from_dict({"mapping": {"registration": "entry_warp", "free_space": "band_samples", "max_range": 0.04}})
    assert caught.value.field == "mapping.max_range"


def test_missing_and_broken_files(tmp_path):
    with pytest.raises(InputError, match="no such configuration file.*paper, default"):
        load_config(tmp_path / "absent.toml")
    broken = tmp_path / "broken.toml"
    broken.write_text("[goals\n")
    with pytest.raises(InputError, match="not valid TOML"):
        load_config(broken)


def test_per_colour_lists_need_one_value_per_colour_in_range():
    config = config_from_dict({"goals": {"colour_epsilon": [0.1] * 8}})
    assert config.goals.colour_epsilon == (0.1,) * 8 and config.goals.colour_min_component == ()
    with pytest.raises(InputError, match=r"goals.colour_epsilon: expected a list of 8 values.*red, green"):
        config_from_dict({"goals": {"colour_epsilon": [0.1] * 3}}, "mine.toml")
    with pytest.raises(InputError, match=r"goals.colour_min_component\[2\]: value 0 out of range"):
        config_from_dict({"goals": {"colour_min_component": [10, 10, 0, 10, 10, 10, 50, 50]}}, "mine.toml")
    assert load_config("paper").goals.colour_epsilon[3:5] == (0.5, 0.5)  # the entry's cyan and pink
    with pytest.raises(InputError, match=r"goals.min_top_height: min_top_height 1.2 is above max_height 0.88"):
        config_from_dict({"goals": {"min_top_height": 1.2}}, "mine.toml")


def test_to_dict_round_trips():
    config = load_config("paper")
    assert config_from_dict(config.to_dict()) == config


def test_ints_are_accepted_for_floats():
    assert config_from_dict({"policy": {"found_distance": 1}}).policy.found_distance == 1.0


def test_a_file_can_start_from_a_base_and_change_a_few_keys(tmp_path):
    one = tmp_path / "one.toml"
    one.write_text('base = "default"\n[goals]\ncache_all_colours = false\n')
    two = tmp_path / "two.toml"
    two.write_text('base = "one.toml"\n[planner]\nplanner = "astar"\n')
    config, default = load_config(two), load_config("default")
    assert config.planner.planner == "astar" and not config.goals.cache_all_colours
    assert config.mapping == default.mapping and config.policy == default.policy
    assert config.planner.downsample == default.planner.downsample


def test_bad_bases_are_refused(tmp_path):
    loop = tmp_path / "loop.toml"
    loop.write_text('base = "loop.toml"\n')
    with pytest.raises(InputError, match="cycle"):
        load_config(loop)
    number = tmp_path / "number.toml"
    number.write_text("base = 3\n")
    with pytest.raises(InputError, match="base must be a string"):
        load_config(number)


def test_shipped_ablations_load_and_differ_from_their_base_in_one_place():
    folder = Path(__file__).resolve().parents[2] / "sgolam_cli" / "agents" / "sgolam" / "configs" / "ablations"
    shipped = [(path, "default") for path in sorted(folder.glob("*.toml"))]
    shipped += [(path, "paper") for path in sorted((folder / "paper").glob("*.toml"))]  # the entry's rules
    assert len(shipped) > 6
    for path, base_name in shipped:
        config, base = load_config(path).to_dict(), load_config(base_name).to_dict()
        changed = [(s, k) for s in config for k in config[s] if config[s][k] != base[s][k]]
        assert len(changed) == 1, (path.name, changed)


@pytest.mark.parametrize("value, message", [
    ([[1, 0, 0]] * 7, r"expected a list of 8 RGB triples"),
    ([[1, 0, 0]] * 7 + [[1, 0]], r"white: expected \[r, g, b\] on \[0, 1\]"),
    ([[1, 0, 0]] * 7 + [[1, 0, 300]], r"white: expected \[r, g, b\]"),
])
def test_bad_colour_prototypes_are_refused_with_the_colour(value, message):
    with pytest.raises(InputError, match=message):
        config_from_dict({"goals": {"colour_prototypes": value}})


def test_colour_prototypes_are_matched_to_8_bits_and_default_to_the_category_colours():
    from sgolam_cli.agents.sgolam import SGoLAMAgent
    from sgolam_cli.categories import CATEGORY_RGB

    paper = SGoLAMAgent("paper").prototypes()
    assert paper[1] == (0, 48, 0) and paper[2] == (0, 1, 135)  # the entry's green and blue
    assert SGoLAMAgent(config_from_dict({})).prototypes() == CATEGORY_RGB
