"""What PlanningModel.signed_distances returns: the close geometry pairs at a stack of configurations."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class SignedDistanceSamples:
    """Geometry pairs closer than a query distance, at a stack of configurations.

    Attributes:
        sample_index: (N,) which configuration each pair belongs to.
        distances: (N,) signed distances [m] (negative: penetration).
        gradients: (N, 7) d distance / d q at that configuration.
        names: (N,) "robot_geometry|obstacle_geometry" names, for messages.
    """

    sample_index: np.ndarray
    distances: np.ndarray
    gradients: np.ndarray
    names: tuple[str, ...]
