"""Matterport3D's floors as published, and the draw of one floor's size and room count that the
``matterport_scale`` style switch generates from.

Published figures (MP3D is the dataset MultiON 2021 ran on):

- Navigable area: HM3D "contains 112.5k m^2 of navigable space, which is 1.4 - 3.7x larger than
  other building-scale datasets such as MP3D and Gibson" (Ramakrishnan et al., "Habitat-Matterport
  3D Dataset (HM3D)", NeurIPS 2021 Datasets and Benchmarks, abstract). Gibson is the larger of the
  two (572 models against 90), so MP3D is the 3.7x: 112.5k / 3.7 = 30.4k m^2. HM3D measures it as
  the navmesh area of a 0.1 m radius, 1.5 m tall cylinder, our agent's body
  (``compute_navigable_area`` in facebookresearch/habitat-matterport3d-dataset,
  scale_comparison/metrics.py).
- Buildings: 90 (Chang et al., "Matterport3D: Learning from RGB-D Data in Indoor Environments",
  3DV 2017, abstract); rooms: 2,056 over those 90 ("90 building-scale scenes covering 2056
  rooms", Ling et al., "DL3DV-10K", CVPR 2024, Table 1, on Matterport3D).
- Floors: not in either source. Gibson, also building-scale scans of homes and offices, has
  "572 models and 1440 floors" (StanfordVL/GibsonEnv, gibson/data/README.md): 2.52 floors a
  building, which we take for MP3D too.

MultiON episodes live on one floor, so a generated house is one floor: 30.4k m^2 / 90 / 2.52 =
134 m^2 navigable and 2,056 / 90 / 2.52 = 9.1 rooms. The area per room, 30.4k / 2,056 = 14.8 m^2,
needs no floor count at all, so rooms follow from the drawn area through it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import stats

MP3D_NAVIGABLE_AREA = 112_500 / 3.7  # [m^2], all 90 buildings
MP3D_BUILDINGS = 90
MP3D_ROOMS = 2056
FLOORS_PER_BUILDING = 1440 / 572  # Gibson's, see above
NAVIGABLE_PER_FLOOR = MP3D_NAVIGABLE_AREA / MP3D_BUILDINGS / FLOORS_PER_BUILDING  # 134 m^2
ROOMS_PER_FLOOR = MP3D_ROOMS / MP3D_BUILDINGS / FLOORS_PER_BUILDING  # 9.1
NAVIGABLE_PER_ROOM = MP3D_NAVIGABLE_AREA / MP3D_ROOMS  # 14.8 m^2

# Homes' floor areas are right-skewed, so a lognormal; truncated to the benchmark's 50-300 m^2,
# a median of 125 m^2 and sigma 0.45 give NAVIGABLE_PER_FLOOR as the mean.
NAVIGABLE_RANGE = (50.0, 300.0)  # [m^2]
NAVIGABLE_MEDIAN = 125.0  # [m^2]
NAVIGABLE_SIGMA = 0.45
ROOMS_SIGMA = 0.2  # spread of a floor's area per room around NAVIGABLE_PER_ROOM
ROOMS_RANGE = (4, 20)


@dataclass(frozen=True)
class FloorTarget:
    """What one generated floor should come to: navigable area [m^2] and room count."""

    navigable_area: float
    rooms: int


def draw_floor(rng: np.random.Generator, max_navigable: float = NAVIGABLE_RANGE[1]) -> FloorTarget:
    """One floor from the distributions above; two draws from rng.

    Args:
        rng: the only source of randomness.
        max_navigable: a lower cap than 300 m^2 for small houses (CI sets); never below 50 m^2.
    """
    lo, hi = NAVIGABLE_RANGE[0], max(NAVIGABLE_RANGE[0], min(max_navigable, NAVIGABLE_RANGE[1]))
    # Inverse CDF of the truncated lognormal: one draw, exact truncation, even when lo == hi.
    z = stats.norm.cdf([(math.log(bound) - math.log(NAVIGABLE_MEDIAN)) / NAVIGABLE_SIGMA for bound in (lo, hi)])
    area = float(np.exp(math.log(NAVIGABLE_MEDIAN) + NAVIGABLE_SIGMA * stats.norm.ppf(rng.uniform(*z))))
    area = min(max(area, lo), hi)  # the ppf's rounding may step a hair outside
    per_room = NAVIGABLE_PER_ROOM * float(rng.lognormal(0.0, ROOMS_SIGMA))
    return FloorTarget(area, int(np.clip(round(area / per_room), *ROOMS_RANGE)))
