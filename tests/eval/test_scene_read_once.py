"""One process reads a scene once: `sgolam eval`'s checks (the style of the scenes, the MJCF, the
episodes' placement and legs, the hash run.json keeps) share one parse of its layout.json and
one check of its scene.xml, and a worker in the same process reuses that layout."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

from sgolam_cli.eval.evaluate import EvalRequest, prepare
from sgolam_cli.eval.runner import EpisodeRunner, RunSpec
from sgolam_cli.world import scene_store
from sgolam_cli.world.layout import Layout

REPO = Path(__file__).resolve().parents[2]
SCENES = REPO / "scenes"


def counted(monkeypatch) -> tuple[Counter, Counter]:
    """The layout.json parses and scene.xml checks from now on, by scene folder."""
    layouts, xmls = Counter(), Counter()
    load, check = Layout.load.__func__, scene_store.check_scene_xml
    monkeypatch.setattr(Layout, "load", classmethod(lambda cls, path: layouts.update([Path(path).parent.name])
                                                    or load(cls, path)))
    monkeypatch.setattr(scene_store, "check_scene_xml", lambda path, folder: xmls.update([Path(folder).name])
                        or check(path, folder))
    scene_store._parsed_layout.cache_clear()  # what earlier tests of this process read
    return layouts, xmls


def test_eval_checks_read_each_scene_once_and_its_worker_reuses_the_layout(tmp_path, monkeypatch):
    layouts, xmls = counted(monkeypatch)
    run = prepare(EvalRequest(REPO / "episodes" / "minival.json", "random", tmp_path / "run", SCENES, workers=1))
    run.lock.release()
    scenes = sorted({episode.scene_id for _, episode in run.selected})
    once = Counter({scene_id.split("/")[-1]: 1 for scene_id in scenes})
    assert len(scenes) == 2 and layouts == once and xmls == once
    runner = EpisodeRunner(RunSpec(SCENES, "random"), render=False)
    try:
        runner.run(*run.selected[0])
    finally:
        runner.close()
    assert layouts == once  # the worker of a one-worker run is this process


def test_a_changed_layout_is_read_again(tmp_path, monkeypatch):
    layouts, _ = counted(monkeypatch)
    folder = tmp_path / "val" / "house"
    folder.mkdir(parents=True)
    source = (SCENES / "val" / "house_0000" / "layout.json").read_text()
    (folder / "layout.json").write_text(source)
    first = scene_store.load_layout(tmp_path, "val/house")
    assert scene_store.load_layout(tmp_path, "val/house") is first
    (folder / "layout.json").write_text(source.replace('"wall_height": 2.5', '"wall_height": 2.6') + "\n")
    assert scene_store.load_layout(tmp_path, "val/house").wall_height != first.wall_height
    assert layouts["house"] == 2
