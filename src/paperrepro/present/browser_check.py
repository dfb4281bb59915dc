"""Open a report in headless Chromium as a reader would, check it, and screenshot it.

``python -m paperrepro.present.browser_check report/paper/index.html`` runs the
same checks as ``tests/test_report.py`` on any built report and writes
``screenshot_top.png`` and ``screenshot_figure.png`` beside it.  Needs the
``playwright`` package and the system Chromium (Debian package ``chromium``);
no browser is downloaded.
"""

from __future__ import annotations

import shutil
import sys
from dataclasses import dataclass, field
from pathlib import Path

__all__ = ["CHROMIUM_ARGS", "WIDTH", "chromium", "BrowserCheck", "check_report"]

CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
WIDTH = 1280
"""Window width (px) the report must fit without horizontal scrolling."""


def chromium() -> str | None:
    """Path of the system Chromium, or None."""
    return shutil.which("chromium") or shutil.which("chromium-browser")


@dataclass
class BrowserCheck:
    """What the browser saw: sizes, errors, requests, animation frames, screenshot paths."""

    scroll_width: int = 0
    client_width: int = 0
    images: list = field(default_factory=list)
    math_in_erratum: int = 0
    animations: dict = field(default_factory=dict)
    requests: list = field(default_factory=list)
    errors: list = field(default_factory=list)
    screenshots: list = field(default_factory=list)

    @property
    def external_requests(self) -> list:
        return [u for u in self.requests if not u.startswith(("file:", "data:"))]

    def problems(self) -> list[str]:
        """Every failed check, one line each (empty when the report reads well)."""
        out = []
        if self.scroll_width > self.client_width:
            out.append(f"page scrolls sideways: scrollWidth {self.scroll_width} > clientWidth {self.client_width}")
        out += [f"image {i} not decoded ({alt})" for i, (w, h, alt) in enumerate(self.images) if not (w and h)]
        if self.math_in_erratum == 0:
            out.append("no MathML in the erratum section")
        out += [f"animation {k} did not change frame when played" for k, moved in self.animations.items() if not moved]
        out += [f"request left the file: {u}" for u in self.external_requests]
        out += [f"console error: {e}" for e in self.errors]
        return out


_PLAY = """async (box) => {
  const links = box.querySelector('.links'), slider = box.querySelector('.slider');
  const before = links.getAttribute('points'), k0 = slider.value;
  box.querySelector('.play').click();
  await new Promise(r => setTimeout(r, 700));
  const moved = links.getAttribute('points') !== before && slider.value !== k0;
  box.querySelector('.play').click();
  return moved;
}"""


def check_report(path: str | Path, screenshots: bool = True, figure: str = "#fig12") -> BrowserCheck:
    """Load ``path`` in headless Chromium at :data:`WIDTH` px and record what a reader would meet.

    Parameters
    ----------
    path : path
        The report's ``index.html``.
    screenshots : bool
        Write ``screenshot_top.png`` (first screen) and ``screenshot_figure.png`` (the ``figure``
        section) beside the report.
    figure : str
        CSS selector of the figure to screenshot (first figure if absent).
    """
    from playwright.sync_api import sync_playwright

    path = Path(path).resolve()
    res = BrowserCheck()
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=chromium(), args=CHROMIUM_ARGS)
        page = browser.new_page(viewport={"width": WIDTH, "height": 900})
        page.on("console", lambda m: res.errors.append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda e: res.errors.append(str(e)))
        page.on("request", lambda r: res.requests.append(r.url))
        page.goto(path.as_uri())
        page.wait_for_load_state("load")
        res.scroll_width, res.client_width = page.evaluate(
            "[document.documentElement.scrollWidth, document.documentElement.clientWidth]"
        )
        res.images = page.eval_on_selector_all(
            "img", "imgs => imgs.map(i => [i.complete ? i.naturalWidth : 0, i.naturalHeight, i.alt.slice(0, 40)])"
        )
        res.math_in_erratum = page.eval_on_selector_all("#erratum math", "m => m.length")
        for box in page.query_selector_all(".anim"):
            box.scroll_into_view_if_needed()
            res.animations[box.get_attribute("id")] = bool(page.evaluate(_PLAY, box))
        if screenshots:
            res.screenshots = _screenshots(page, path.parent, figure)
        browser.close()
    return res


def _screenshots(page, folder: Path, figure: str) -> list[Path]:
    page.evaluate("window.scrollTo(0, 0)")
    top = folder / "screenshot_top.png"
    page.screenshot(path=str(top))
    target = page.query_selector(figure) or page.query_selector("figure")
    shots = [top]
    if target is not None:
        target.scroll_into_view_if_needed()
        fig = folder / "screenshot_figure.png"
        target.screenshot(path=str(fig))
        shots.append(fig)
    return shots


if __name__ == "__main__":  # pragma: no cover - a reviewer's tool
    result = check_report(sys.argv[1])
    for line in result.problems() or ["no problem found"]:
        print(line)
    print("screenshots:", *result.screenshots)
    sys.exit(1 if result.problems() else 0)
