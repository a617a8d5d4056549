"""The cost parameters H of the paper: the weight and parameters of every cost term of the planner.

The paper (Sec. III-A, footnote 1) describes H as one real vector of at most 22 entries: 5 weights,
16 positions/orientations and 1 exponential constant. `CostParameters` is the typed form of that
vector, with a few more entries that the paper leaves implicit (the collision weight, the up-vector
term, a speed zone and a variable number of repulsion sources). `to_vector()` / `from_vector()`
convert to and from the flat layout below; a weight of 0 switches a term off.

Flat layout (index: meaning), all SI units, world frame:

    0      collision_weight
    1      smoothness_weight
    2      position_weight
    3:6    target_position (x, y, z) [m]
    6      orientation_weight
    7:11   target_orientation, unit quaternion (w, x, y, z) of gripper_link in the world
    11     upvector_weight
    12:15  target_upvector, unit direction (x, y, z)
    15     speed_weight
    16:19  target_velocity of the end effector (x, y, z) [m/s]
    19     max_speed, the end-effector speed the plan's timing aims for [m/s]; with a speed zone,
           the speed inside the zone (outside it the plan is timed at a nominal speed)
    20:23  speed_zone_center (x, y, z) [m]
    23     speed_zone_radius [m]; 0 means the speed term applies everywhere
    24     repulsion_weight
    25     repulsion_constant c of exp(-c |p_ee - p_r|) [1/m]
    26     number of repulsion sources k
    27:    k repulsion sources, 3 entries each (x, y, z) [m]

So len(H) = 27 + 3k. The paper's 22 are the weights at 1, 2, 6, 15, 24, the 16 entries at 3:6,
7:11, 16:19, 20:23 and 27:30 (one source), and the constant at 25.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

FIXED_LENGTH = 27
"""Entries of H before the repulsion sources."""


def _vec(*values: float) -> np.ndarray:
    return np.array(values, dtype=float)


@dataclass(frozen=True)
class CostParameters:
    """Weights and parameters of the planner's cost terms (the paper's H).

    All positions are in the world frame [m]. Defaults give a plain collision-free, smooth motion
    with no target: every task term has weight 0.
    """

    collision_weight: float = 1.0  # penetration-depth penalty (the paper's C_collision)
    smoothness_weight: float = 1.0  # integral of |q'(t)|^2 (C_smoothness)
    position_weight: float = 0.0  # integral of |p_ee(t) - target_position|^2 (C_position)
    target_position: np.ndarray = field(default_factory=lambda: _vec(0, 0, 0))
    orientation_weight: float = 0.0  # integral of angledist(q_ee(t), target_orientation)^2
    target_orientation: np.ndarray = field(default_factory=lambda: _vec(1, 0, 0, 0))  # wxyz
    upvector_weight: float = 0.0  # integral of angle(n_up(t), target_upvector)^2
    target_upvector: np.ndarray = field(default_factory=lambda: _vec(0, 0, 1))
    speed_weight: float = 0.0  # integral of |v_ee(t) - target_velocity|^2 (C_speed)
    target_velocity: np.ndarray = field(default_factory=lambda: _vec(0, 0, 0))
    max_speed: float = 0.25  # end-effector speed the timing aims for (inside the zone, if any) [m/s]
    speed_zone_center: np.ndarray = field(default_factory=lambda: _vec(0, 0, 0))
    speed_zone_radius: float = 0.0  # 0: the speed term applies along the whole trajectory
    repulsion_weight: float = 0.0  # integral of sum_r exp(-c |p_ee(t) - p_r|) (C_repulsion)
    repulsion_constant: float = 10.0  # c [1/m]
    repulsion_sources: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))  # (k, 3)

    def __post_init__(self):
        # Normalise array fields so that equal parameters compare and hash the same way.
        for name, shape in _ARRAY_SHAPES.items():
            value = np.array(getattr(self, name), dtype=float)
            if name == "repulsion_sources":
                value = value.reshape(-1, 3)
            elif value.shape != shape:
                raise ValueError(f"CostParameters.{name} must have shape {shape}, got {value.shape}")
            value.setflags(write=False)
            object.__setattr__(self, name, value)
        for name in _WEIGHT_NAMES:
            if not np.isfinite(getattr(self, name)) or getattr(self, name) < 0:
                raise ValueError(f"CostParameters.{name} must be finite and >= 0, got {getattr(self, name)}")
        norm = np.linalg.norm(self.target_orientation)
        if norm < 1e-9:
            raise ValueError("CostParameters.target_orientation must be a non-zero quaternion (w, x, y, z)")
        object.__setattr__(self, "target_orientation", _frozen(self.target_orientation / norm))
        norm = np.linalg.norm(self.target_upvector)
        if norm < 1e-9:
            raise ValueError("CostParameters.target_upvector must be a non-zero direction")
        object.__setattr__(self, "target_upvector", _frozen(self.target_upvector / norm))
        if self.max_speed <= 0:
            raise ValueError(f"CostParameters.max_speed must be > 0 m/s, got {self.max_speed}")

    def to_vector(self) -> np.ndarray:
        """The flat vector H, laid out as in the module docstring; length 27 + 3k."""
        return np.concatenate(
            [
                [self.collision_weight, self.smoothness_weight, self.position_weight],
                self.target_position,
                [self.orientation_weight],
                self.target_orientation,
                [self.upvector_weight],
                self.target_upvector,
                [self.speed_weight],
                self.target_velocity,
                [self.max_speed],
                self.speed_zone_center,
                [self.speed_zone_radius, self.repulsion_weight, self.repulsion_constant],
                [len(self.repulsion_sources)],
                self.repulsion_sources.reshape(-1),
            ]
        )

    @staticmethod
    def from_vector(H) -> CostParameters:
        """The inverse of to_vector(); raises ValueError if the length does not match the layout."""
        H = np.asarray(H, dtype=float).reshape(-1)
        if len(H) < FIXED_LENGTH:
            raise ValueError(f"a cost-parameter vector has at least {FIXED_LENGTH} entries, got {len(H)}")
        k = int(round(H[26]))
        if k < 0 or len(H) != FIXED_LENGTH + 3 * k:
            raise ValueError(
                f"a cost-parameter vector with {k} repulsion sources has {FIXED_LENGTH + 3 * k} entries, got {len(H)}"
            )
        return CostParameters(
            collision_weight=H[0],
            smoothness_weight=H[1],
            position_weight=H[2],
            target_position=H[3:6],
            orientation_weight=H[6],
            target_orientation=H[7:11],
            upvector_weight=H[11],
            target_upvector=H[12:15],
            speed_weight=H[15],
            target_velocity=H[16:19],
            max_speed=H[19],
            speed_zone_center=H[20:23],
            speed_zone_radius=H[23],
            repulsion_weight=H[24],
            repulsion_constant=H[25],
            repulsion_sources=H[27:].reshape(k, 3),
        )

    def replace(self, **changes) -> CostParameters:
        """A copy with some fields changed (dataclasses.replace)."""
        return dataclasses.replace(self, **changes)

    def active_terms(self) -> tuple[str, ...]:
        """Names of the terms with a positive weight, e.g. ("collision", "smoothness", "position")."""
        return tuple(n.removesuffix("_weight") for n in _WEIGHT_NAMES if getattr(self, n) > 0)

    def to_dict(self) -> dict:
        """JSON-ready form: floats and lists."""
        out = {}
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            out[f.name] = value.tolist() if isinstance(value, np.ndarray) else float(value)
        return out

    def __eq__(self, other) -> bool:
        if not isinstance(other, CostParameters):
            return NotImplemented
        a, b = self.to_vector(), other.to_vector()
        return a.shape == b.shape and bool(np.array_equal(a, b))

    def __hash__(self) -> int:
        return hash(self.to_vector().tobytes())


_WEIGHT_NAMES = (
    "collision_weight",
    "smoothness_weight",
    "position_weight",
    "orientation_weight",
    "upvector_weight",
    "speed_weight",
    "repulsion_weight",
)
_ARRAY_SHAPES = {
    "target_position": (3,),
    "target_orientation": (4,),
    "target_upvector": (3,),
    "target_velocity": (3,),
    "speed_zone_center": (3,),
    "repulsion_sources": (-1, 3),
}


def _frozen(value: np.ndarray) -> np.ndarray:
    value = np.array(value, dtype=float)
    value.setflags(write=False)
    return value
