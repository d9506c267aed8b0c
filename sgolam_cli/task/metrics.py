"""MultiON's episode metrics, as the challenge code computes them.

With goals g1..gk, d_j the cumulative geodesic optimum from the start through goal j, p the
realised path length and P_j the path length when goal j was found:

    Success  = 1 if all k goals were found in order, else 0
    Progress = (goals found) / k
    SPL      = Success * d_k / max(p, d_k)                      (MultiON's "mspl")
    PPL      = Progress * d_j / max(P_j, d_j), j = goals found  (MultiON's "pspl"; 0 if none)
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import accumulate

END_REASONS = ("success", "wrong_found", "max_steps", "error")


@dataclass(frozen=True)
class EpisodeMetrics:
    success: float
    progress: float
    spl: float
    ppl: float


def episode_metrics(legs: list[float] | tuple[float, ...], found_at: list[float] | tuple[float, ...],
                    path_length: float) -> EpisodeMetrics:
    """Metrics of one episode.

    Args:
        legs: geodesic length of each leg, start -> g1, g1 -> g2, ... [m].
        found_at: path length at each successful FOUND, in order [m]; its length is the goals found.
        path_length: total realised path length of the episode [m].
    """
    k, j = len(legs), len(found_at)
    if not 0 <= j <= k:
        raise ValueError(f"{j} goals found out of {k}")
    cumulative = list(accumulate(legs))
    success = 1.0 if j == k else 0.0
    progress = j / k
    spl = success * cumulative[-1] / max(path_length, cumulative[-1])
    ppl = 0.0 if j == 0 else progress * cumulative[j - 1] / max(found_at[-1], cumulative[j - 1])
    return EpisodeMetrics(success, progress, spl, ppl)
