"""The tables of the report's section "Turning, which the paper says cannot be done".

The section's figures are :mod:`paperrepro.present.turning_view`; these tables are the report's
own, so ``build_report`` does not import matplotlib for them.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd
from markupsafe import Markup, escape

from . import tables

__all__ = ["turning_tables"]


def turning_tables(paths: dict, claims: pd.DataFrame | None = None) -> dict:
    """HTML tables of the section: the theta-gait (ours, MuJoCo), the planned motion's segments.

    The theta-gait's table opens with the paper's sentence (claim ``orientation_fixed``) and the
    verdict and reading of the finding ``theta_gait_turns``, both as ``claims`` (``claims.csv``) has them.
    """
    specs = {
        "theta_gait_summary": "The theta-gait: our integration and MuJoCo",
        "plan_example": "A planned motion: its segments and the pose after each",
    }
    rows = {} if claims is None else claims.set_index("claim_id").to_dict("index")
    out = {}
    for key, title in specs.items():
        if key in paths and Path(paths[key]).exists():
            html = tables.table_html(pd.read_csv(paths[key]), title=title, collapse_after=14)
            said, found = rows.get("orientation_fixed"), rows.get("theta_gait_turns")
            if key == "theta_gait_summary" and said and found:
                verdict = "holds" if found["status"] == "reproduced" else "does not hold"
                html = (
                    f"<p>The paper: \u201c{escape(said['quote'])}\u201d ({escape(said['where'])}). Found here "
                    f"({verdict}): {escape(found['interpretation'])}</p>\n{html}"
                )
            out[key] = Markup(html)
    return out
