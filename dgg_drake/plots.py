"""PNG plots of a run: joints against their limits, end-effector speed, clearance, cost terms.

Every plot marks the language events with vertical lines labelled by what was said.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only; no display is needed (or available on CI)
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from dgg_drake.world import ARM_JOINT_NAMES  # noqa: E402


def _mark_events(ax, events, labels: bool = True) -> None:
    for e in events:
        ax.axvline(e["time"], color="tab:red", alpha=0.5, linewidth=1)
        if labels:
            ax.text(
                e["time"],
                1.0,
                " " + e["text"][:28],
                transform=ax.get_xaxis_transform(),
                rotation=90,
                va="top",
                ha="left",
                fontsize=7,
                color="tab:red",
            )


def plot_run(
    out_dir: str | Path, worlds, clearance_log, events, position_limits, velocity_limits, cost_terms: dict | None = None
) -> list[Path]:
    """Writes the run's plots into `out_dir` and returns their paths.

    Args:
        out_dir: Folder to write into (created if missing).
        worlds: World samples of the run (SimulationDiagram.worlds()).
        clearance_log: ClearanceLog of the run.
        events: dicts with `time` and `text`.
        position_limits: (lower (7,), upper (7,)) arm position limits [rad] (inf for continuous).
        velocity_limits: (7,) arm velocity limits [rad/s].
        cost_terms: Optional {"time": (m,), term name: (m,) integrand values} along the last plan.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    t = np.array([w.time for w in worlds])
    q = np.array([w.robot.q for w in worlds])
    v = np.array([w.robot.v for w in worlds])
    written = []

    fig, axes = plt.subplots(7, 2, figsize=(11, 12), sharex=True)
    lower, upper = position_limits
    for i, name in enumerate(ARM_JOINT_NAMES):
        ax = axes[i, 0]
        ax.plot(t, q[:, i], color="tab:blue")
        for limit in (lower[i], upper[i]):
            if np.isfinite(limit):
                ax.axhline(limit, color="k", linestyle="--", linewidth=0.8)
        ax.set_ylabel(name.replace("_joint", ""), fontsize=8)
        ax = axes[i, 1]
        ax.plot(t, v[:, i], color="tab:green")
        for limit in (-velocity_limits[i], velocity_limits[i]):
            ax.axhline(limit, color="k", linestyle="--", linewidth=0.8)
        for a in axes[i]:
            _mark_events(a, events, labels=i == 0)
    axes[0, 0].set_title("joint positions [rad] (dashed: limits)")
    axes[0, 1].set_title("joint velocities [rad/s] (dashed: limits)")
    axes[-1, 0].set_xlabel("time [s]")
    axes[-1, 1].set_xlabel("time [s]")
    fig.tight_layout()
    written.append(_save(fig, out / "joints.png"))

    fig, ax = plt.subplots(figsize=(9, 3.5))
    speed = np.array([np.linalg.norm(w.robot.V_WG[3:]) for w in worlds])
    ax.plot(t, speed, color="tab:purple")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("end-effector speed [m/s]")
    _mark_events(ax, events)
    fig.tight_layout()
    written.append(_save(fig, out / "end_effector_speed.png"))

    fig, ax = plt.subplots(figsize=(9, 3.5))
    ax.plot(clearance_log.times, clearance_log.min_clearance, color="tab:orange")
    ax.axhline(0.0, color="k", linewidth=0.8)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("min clearance robot-objects [m]")
    _mark_events(ax, events)
    fig.tight_layout()
    written.append(_save(fig, out / "clearance.png"))

    if cost_terms:
        fig, ax = plt.subplots(figsize=(9, 4))
        times = np.asarray(cost_terms["time"])
        for name, values in cost_terms.items():
            if name != "time" and np.any(np.asarray(values) != 0):
                ax.plot(times, values, label=name)
        ax.set_yscale("symlog", linthresh=1e-4)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("weighted cost integrand")
        ax.legend(fontsize=8)
        _mark_events(ax, events)
        fig.tight_layout()
        written.append(_save(fig, out / "cost_terms.png"))
    return written


def _save(fig, path: Path) -> Path:
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
