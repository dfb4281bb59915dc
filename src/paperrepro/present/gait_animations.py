"""The report's two animations (y-gait and x-gait) from the run's simulation CSVs."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
from markupsafe import Markup

from ..setup import x_gait_robot, y_gait_robot
from .animation import animation_html, robot_frames

__all__ = ["ANIMATED", "gait_robots", "animations"]

ANIMATED = {
    "y": ("y_gait_cycles", "y_gait", "y-gait (Eq. 27), pads d₁ = −d₂: the robot over {n} consecutive cycles"),
    "x": ("x_gait_cycles", "x_gait", "x-gait (Eq. 30), pads d₁ = d₂: the robot over {n} consecutive cycles"),
}
"""Section -> (input with several cycles, input with one cycle, title)."""


def gait_robots(cfg: dict) -> dict:
    """The y-gait and x-gait robots of a run (the setup layer's, from the configuration)."""
    return {"y": y_gait_robot(cfg), "x": x_gait_robot(cfg)}


def animations(paths: dict, cfg: dict) -> dict:
    """Section id (``y``, ``x``) -> HTML of its animation, for the simulations present in ``paths``."""
    robots = gait_robots(cfg)
    out = {}
    for key, (many, one, title) in ANIMATED.items():
        name = many if many in paths and Path(paths[many]).exists() else one
        if name not in paths or not Path(paths[name]).exists():
            continue
        df = pd.read_csv(paths[name])
        period = pd.read_csv(paths[one]).t.iloc[-1] if one in paths and Path(paths[one]).exists() else df.t.iloc[-1]
        n = max(1, round(df.t.iloc[-1] / period))
        frames = robot_frames(df, robots[key], max_frames=240 * n)
        out[key] = Markup(animation_html(frames, f"anim-{key}", title.format(n=n), duration_s=12.0 * n))
    return out
