"""The goal visibility test agrees with the segmentation rendering, pixel for pixel, and needs
that second pass only where the frame's depth leaves a goal possible."""

from __future__ import annotations

import math

import numpy as np
import shapely

from sgolam_cli.sim.goal_visibility import Cylinder, GoalVisibility


def test_it_says_what_the_segmentation_shows_at_poses_around_the_goals(realistic_scene):
    scene, episode = realistic_scene
    visibility = GoalVisibility(scene.renderer)
    goals = [Cylinder(g.category_id, g.position[0], g.position[1], g.radius) for g in episode.goals]
    rng = np.random.default_rng(3)
    poses = shown = 0
    while poses < 40:
        goal = episode.goals[poses % len(episode.goals)]
        position = np.asarray(goal.position[:2]) + rng.normal(0.0, 2.5, 2)
        if not scene.nav.region.contains(shapely.Point(position)):
            continue
        yaw = rng.uniform(-math.pi, math.pi)
        scene.render(position, yaw)
        seg = scene.renderer.render_segmentation(position, yaw)
        want = [scene.renderer.cylinder_geoms[c.category_id] in seg for c in goals]
        assert visibility.visible(position, yaw, goals) == want, (position, yaw)
        poses, shown = poses + 1, shown + sum(want)
    assert 0 < shown < poses * len(goals)  # both answers were tested


def test_a_goal_behind_the_camera_needs_no_segmentation_pass(realistic_scene):
    scene, episode = realistic_scene
    visibility = GoalVisibility(scene.renderer)
    goal = episode.goals[0]
    x, y = goal.position[:2]
    cylinder = Cylinder(goal.category_id, x, y, goal.radius)
    start = np.asarray(episode.start_position[:2])
    away = math.atan2(start[1] - y, start[0] - x)  # from the goal towards the start: facing away
    scene.render(start, away)
    assert visibility.visible(start, away, [cylinder]) == [False]
    assert visibility.segmentation_passes == 0
