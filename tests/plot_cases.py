"""A synthetic simulation table for the drawing tests (columns of ``simulate/<experiment>.csv``)."""

import numpy as np
import pandas as pd


def synthetic_simulation(n=301, duration=30.0, seed=0) -> pd.DataFrame:
    """``t, x, y, theta, phi`` over ``duration`` s: a random walk in x, slow waves in y and theta, a ramp in phi."""
    rng = np.random.default_rng(seed)
    t = np.linspace(0, duration, n)
    return pd.DataFrame(
        {
            "t": t,
            "x": np.cumsum(rng.normal(size=n)) * 1e-3,
            "y": np.sin(t / 5),
            "theta": 0.1 * np.cos(t / 3),
            "phi": np.clip(t / 5, 0, 1),
        }
    )
