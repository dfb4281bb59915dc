"""Writing the report's HTML: templates, embedded images, files readable by all."""

from __future__ import annotations

import base64
import io
from importlib import resources
from pathlib import Path

import jinja2
from markupsafe import Markup

from paperrepro.io import atomic_path

from .inline_math import symbols_html

__all__ = ["write_text", "render", "image", "figure_image"]


def write_text(text: str, out: str | Path, mode: int = 0o644) -> None:
    """Write ``text`` atomically to ``out`` with permissions ``mode`` (readable by all, to share or serve)."""
    with atomic_path(out, mode=mode) as tmp:  # a full disk or no permission: one line naming the file
        tmp.write_text(text, encoding="utf-8")


def _template_source(name: str) -> str:
    return resources.files("paperrepro.present").joinpath("templates", name).read_text(encoding="utf-8")


def render(template: str, **context) -> str:
    """Render a template of ``paperrepro/present/templates`` (autoescaped; ``Markup`` passes through)."""
    env = jinja2.Environment(
        loader=jinja2.FunctionLoader(_template_source),
        autoescape=True,
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
    )
    env.filters["num"] = _number
    env.filters["symbols"] = _symbols
    return env.get_template(template).render(**context)


def _symbols(text) -> Markup:
    """A plain-text sentence of the result files with its symbol names typeset (:func:`.inline_math.symbols_html`)."""
    return text if isinstance(text, Markup) else Markup(symbols_html(str(text)))


def _number(v) -> str:
    """A configuration value as typed: 2.0 -> 2, 0.08333333333 -> 0.0833333 (6 significant digits)."""
    return f"{v:.6g}" if isinstance(v, float) else str(v)


def image(data: bytes) -> dict:
    """A PNG as a ``data:`` URI with its pixel size (``wide`` when much wider than tall)."""
    w, h = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    return {
        "src": "data:image/png;base64," + base64.b64encode(data).decode("ascii"),
        "width": w,
        "height": h,
        "wide": w > 2.2 * h or w > 1250,
    }


def figure_image(fig, dpi: int = 110) -> dict:
    """:func:`image` of a matplotlib Figure (closed afterwards)."""
    import matplotlib.pyplot as plt

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, metadata={"Software": None})
    plt.close(fig)
    return image(buf.getvalue())
