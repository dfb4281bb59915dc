"""The robot moving through a gait: an inline SVG animation for the report (in place of Figs. 7 and 11).

The paper shows Webots renderings of the y-gait (Fig. 7) and the x-gait
(Fig. 11).  Here every frame is the robot of a simulation CSV (links, joint,
pads and the centre-of-mass trail so far), drawn by :func:`animation_html` as
one ``<svg>`` with its frames in a JSON block; :data:`ANIMATION_SCRIPT` (a few
lines, inlined once per page) plays them with a play/pause button and a time
slider.  Nothing is loaded from the network.
"""

from __future__ import annotations

import html
import json

import numpy as np
import pandas as pd

from ..model.kinematics import pose
from ..model.robot import Robot

__all__ = ["robot_frames", "animation_html", "ANIMATION_SCRIPT", "ANIMATION_CSS"]


def _shape(row, n_links: int) -> list:
    return [row.phi] + [getattr(row, f"phi{j}") for j in range(2, n_links)]


def robot_frames(df: pd.DataFrame, robot: Robot, max_frames: int = 600) -> dict:
    """Poses of the robot along a simulation, subsampled to at most ``max_frames`` frames.

    Parameters
    ----------
    df : pandas.DataFrame
        A simulation (columns ``t, x, y, theta, phi`` [, ``phi2`` ...]; x, y in m,
        theta and phi in rad), as in ``results/<run>/simulate/<experiment>.csv``.
    robot : Robot
        Link half-lengths ``L`` and pads ``d`` (m) of the simulated robot.
    max_frames : int
        Upper bound on the number of frames.

    Returns
    -------
    dict
        ``t`` (s), ``chain`` (link end points, back of link 1 to front of the last,
        flattened x, y), ``pads`` (flattened x, y), ``com`` (x, y), rounded to 1 mm.
    """
    if df.empty:
        raise ValueError("no samples to animate")
    idx = np.unique(np.linspace(0, len(df) - 1, min(len(df), max_frames)).round().astype(int))
    t, chain, pads, com = [], [], [], []
    for row in df.iloc[idx].itertuples(index=False):
        p = pose(row.x, row.y, row.theta, _shape(row, robot.n_links), robot)
        pts = np.vstack([p.ends[0, 0], p.ends[:, 1]])
        t.append(round(float(row.t), 3))
        chain.append(np.round(pts.ravel(), 3).tolist())
        pads.append(np.round(p.pads.ravel(), 3).tolist())
        com.append(np.round(p.com, 3).tolist())
    return {"t": t, "chain": chain, "pads": pads, "com": com}


def _bounds(frames: dict, margin: float) -> tuple[float, float, float, float]:
    pts = np.concatenate([np.reshape(frames["chain"], (-1, 2)), np.reshape(frames["pads"], (-1, 2))])
    lo, hi = pts.min(0) - margin, pts.max(0) + margin
    return float(lo[0]), float(lo[1]), float(hi[0] - lo[0]), float(hi[1] - lo[1])


def _grid(x0: float, y0: float, w: float, h: float, width: float) -> str:
    """Light 1 m grid lines (SVG, in the flipped data frame)."""
    lines = []
    for gx in np.arange(np.ceil(x0), x0 + w, 1.0):
        lines.append(f'<line x1="{gx:g}" y1="{y0:g}" x2="{gx:g}" y2="{y0 + h:g}"/>')
    for gy in np.arange(np.ceil(y0), y0 + h, 1.0):
        lines.append(f'<line x1="{x0:g}" y1="{gy:g}" x2="{x0 + w:g}" y2="{gy:g}"/>')
    return f'<g stroke="#e3e3e3" stroke-width="{width:g}">{"".join(lines)}</g>'


def animation_html(frames: dict, anim_id: str, title: str, duration_s: float = 20.0) -> str:
    """One animation: SVG, controls and its frames as JSON (an HTML fragment).

    Parameters
    ----------
    frames : dict
        Output of :func:`robot_frames`.
    anim_id : str
        Unique HTML id (letters, digits, ``-``).
    title : str
        Shown above the drawing.
    duration_s : float
        Wall-clock time of one play-through at speed 1 (the simulated time is scaled to it).

    Returns
    -------
    str
        HTML; :data:`ANIMATION_SCRIPT` must be on the page once to play it.
    """
    x0, y0, w, h = _bounds(frames, margin=0.4)
    n = len(frames["t"])
    lw = max(w, h) / 120
    com0 = frames["com"][0]
    speed = (frames["t"][-1] - frames["t"][0]) / duration_s if n > 1 else 1.0
    data = json.dumps({**frames, "speed": speed}, separators=(",", ":"))
    tr = f"translate(0,{2 * y0 + h:g}) scale(1,-1)"  # y up, as in the paper's figures
    svg = (
        f'<svg viewBox="{x0:g} {y0:g} {w:g} {h:g}" role="img" aria-label="{html.escape(title)}">'
        f'<g transform="{tr}">{_grid(x0, y0, w, h, lw / 3)}'
        f'<polyline class="trail-all" fill="none" stroke="#d0d0d0" stroke-width="{lw:g}"/>'
        f'<polyline class="trail" fill="none" stroke="#777" stroke-width="{lw * 1.3:g}"/>'
        f'<polyline class="links" fill="none" stroke="#1f77b4" stroke-width="{lw * 4:g}" '
        f'stroke-linecap="round" stroke-linejoin="round"/>'
        f'<g class="pads" fill="#d62728"></g>'
        f'<circle class="com" r="{lw * 2.5:g}" cx="{com0[0]:g}" cy="{com0[1]:g}" fill="#000"/>'
        "</g></svg>"
    )
    return (
        f'<div class="anim" id="{html.escape(anim_id)}" data-pad="{lw * 5:g}">'
        f'<div class="anim-title">{html.escape(title)}</div>{svg}'
        '<div class="anim-controls"><button type="button" class="play">▶ play</button>'
        f'<input type="range" class="slider" min="0" max="{n - 1}" value="0" step="1" aria-label="time">'
        f'<span class="time">t = {frames["t"][0]:.1f} s</span></div>'
        '<div class="anim-legend"><span class="k-link"></span> links <span class="k-pad"></span> pads '
        '<span class="k-com"></span> centre of mass and its trail; grid 1 m</div>'
        f'<script type="application/json" class="anim-data">{data}</script></div>'
    )


ANIMATION_CSS = """
.anim{border:1px solid #ddd;border-radius:6px;padding:.5em;margin:1em 0;max-width:900px}
.anim svg{width:100%;max-height:420px;display:block;background:#fff}
.anim-title{font-weight:600;margin-bottom:.3em}
.anim-controls{display:flex;gap:.8em;align-items:center;margin-top:.4em}
.anim-controls .slider{flex:1}.anim-controls .time{font-variant-numeric:tabular-nums;min-width:7em}
.anim-legend{font-size:.8em;color:#555}.anim-legend span{display:inline-block;width:1.4em;height:.5em;margin-left:.6em}
.k-link{background:#1f77b4}.k-pad{background:#d62728}.k-com{background:#000}
"""

ANIMATION_SCRIPT = """
document.querySelectorAll('.anim').forEach(function (box) {
  var d = JSON.parse(box.querySelector('.anim-data').textContent), n = d.t.length, k = 0, timer = null;
  var links = box.querySelector('.links'), trail = box.querySelector('.trail'), com = box.querySelector('.com');
  var pads = box.querySelector('.pads'), slider = box.querySelector('.slider'), label = box.querySelector('.time');
  var play = box.querySelector('.play'), size = parseFloat(box.dataset.pad), ns = 'http://www.w3.org/2000/svg';
  var pts = function (a) { var s = []; for (var i = 0; i < a.length; i += 2) s.push(a[i] + ',' + a[i + 1]); return s.join(' '); };
  box.querySelector('.trail-all').setAttribute('points', d.com.map(function (c) { return c.join(','); }).join(' '));
  for (var i = 0; i < d.pads[0].length / 2; i++) {
    var r = document.createElementNS(ns, 'rect'); r.setAttribute('width', size); r.setAttribute('height', size); pads.appendChild(r);
  }
  function show(j) {
    k = j; links.setAttribute('points', pts(d.chain[j]));
    trail.setAttribute('points', d.com.slice(0, j + 1).map(function (c) { return c.join(','); }).join(' '));
    com.setAttribute('cx', d.com[j][0]); com.setAttribute('cy', d.com[j][1]);
    Array.prototype.forEach.call(pads.children, function (r, i) {
      r.setAttribute('x', d.pads[j][2 * i] - size / 2); r.setAttribute('y', d.pads[j][2 * i + 1] - size / 2);
    });
    slider.value = j; label.textContent = 't = ' + d.t[j].toFixed(1) + ' s';
  }
  var dtf = n > 1 ? (d.t[n - 1] - d.t[0]) / (n - 1) / d.speed * 1000 : 100;
  function stop() { clearInterval(timer); timer = null; play.textContent = '\\u25b6 play'; }
  play.addEventListener('click', function () {
    if (timer) { stop(); return; }
    if (k >= n - 1) show(0);
    play.textContent = '\\u23f8 pause';
    timer = setInterval(function () { if (k >= n - 1) { stop(); } else { show(k + 1); } }, Math.max(dtf, 16));
  });
  slider.addEventListener('input', function () { show(parseInt(slider.value, 10)); });
  show(0);
});
"""
"""Plays every ``.anim`` on the page (inline it once, after the animations)."""
