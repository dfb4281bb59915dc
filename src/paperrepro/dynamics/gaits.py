"""Allowable inputs of Sec. 3.1: the sigmoid step (Eq. 17), the gait segment
(Eq. 18), the reverse input (Definition 4) and the paper's gaits (Eqs. 27, 30).

Every gait is returned as a :class:`Gait`: a callable giving ``(phi, dphi,
ddphi)`` with analytic derivatives, plus the breakpoints at which its pieces
join (the integrator restarts there).

Eq. (17) is garbled in print (``(B - A)/(1 + exp((t - a)/s))`` is neither
increasing nor continuous).  Readings, selected by the ``sigmoid`` config key:

``logistic`` (project default)
    ``f = A + (B - A) / (1 + exp(-s (t - (a + b)/2)))`` on ``a < t < b``, ``A``
    before, ``B`` after; ``s`` in 1/s.  With ``s (b - a)/2 = 12.5`` (the
    paper's gaits) the step has jumps of ``3.7e-6 (B - A)`` at ``a`` and ``b``;
    they are ignored by the dynamics (no impulse).
``logistic_normalised``
    The same logistic, affinely rescaled on ``[a, b]`` so it is continuous
    (``f(a) = A``, ``f(b) = B``).
``quintic``
    The C^2-smooth polynomial step ``A + (B - A)(10u^3 - 15u^4 + 6u^5)``,
    ``u = (t - a)/(b - a)``; zero first and second derivatives at both ends,
    as Sec. 3.1 requires.  ``s`` is unused.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

__all__ = [
    "SIGMOIDS",
    "Step",
    "Gait",
    "sigmoid_step",
    "gait_segment",
    "reverse",
    "fig3_input",
    "y_gait",
    "x_gait",
    "repeat",
]

SIGMOIDS = ("logistic", "logistic_normalised", "quintic")


def _check_step(a: float, b: float, s: float, kind: str) -> None:
    if kind not in SIGMOIDS:
        raise ValueError(f"sigmoid must be one of {SIGMOIDS}, got {kind!r}")
    if not a < b:
        raise ValueError(f"sigmoid needs a < b, got a={a}, b={b}")
    if kind != "quintic" and not s > 0:
        raise ValueError(f"sigmoid slope s must be > 0 (1/s), got s={s}")


@dataclass(frozen=True)
class Step:
    """One sigmoid step ``f_{a,b,A,B,s}`` of Eq. (17), shifted by ``shift`` and scaled by ``sign``.

    Parameters
    ----------
    a, b : float
        Start and end of the active segment (s).
    A, B : float
        Values before and after (rad).
    s : float
        Slope parameter (1/s) of the logistic readings.
    kind : str
        Reading of Eq. (17), one of :data:`SIGMOIDS`.
    shift : float
        Time shift ``kappa``: the step evaluated at ``t - shift``.
    sign : float
        Multiplier (+1 or -1).
    """

    a: float
    b: float
    A: float
    B: float
    s: float = 5.0
    kind: str = "logistic"
    shift: float = 0.0
    sign: float = 1.0

    def __post_init__(self):
        _check_step(self.a, self.b, self.s, self.kind)

    def __call__(self, t):
        """Return ``(f, f', f'')`` at times ``t`` (array-like, s)."""
        t = np.asarray(t, dtype=float) - self.shift
        a, b, A, B = self.a, self.b, self.A, self.B
        inside = (t > a) & (t < b)
        f = np.where(t <= a, A, B).astype(float)
        df = np.zeros_like(f)
        ddf = np.zeros_like(f)
        if self.kind == "quintic":
            h = b - a
            u = np.clip((t - a) / h, 0.0, 1.0)
            g = u**3 * (10 - 15 * u + 6 * u**2)
            dg = 30 * u**2 * (1 - u) ** 2 / h
            ddg = 60 * u * (1 - u) * (1 - 2 * u) / h**2
        else:
            z = -self.s * (t - 0.5 * (a + b))
            sig = 0.5 * (1.0 + np.tanh(-0.5 * z))  # 1/(1+exp(z)), overflow-free
            g = sig
            dg = self.s * sig * (1 - sig)
            ddg = self.s**2 * sig * (1 - sig) * (1 - 2 * sig)
            if self.kind == "logistic_normalised":
                lo = 1.0 / (1.0 + np.exp(self.s * 0.5 * (b - a)))
                hi = 1.0 - lo
                g = (g - lo) / (hi - lo)
                dg = dg / (hi - lo)
                ddg = ddg / (hi - lo)
        f = np.where(inside, A + (B - A) * g, f)
        df = np.where(inside, (B - A) * dg, df)
        ddf = np.where(inside, (B - A) * ddg, ddf)
        return self.sign * f, self.sign * df, self.sign * ddf

    def at(self, t: float) -> tuple[float, float, float]:
        """Scalar ``(f, f', f'')`` at one time ``t`` (fast path for the integrator)."""
        t = float(t) - self.shift
        a, b, A, B = self.a, self.b, self.A, self.B
        if t <= a:
            return self.sign * A, 0.0, 0.0
        if t >= b:
            return self.sign * B, 0.0, 0.0
        if self.kind == "quintic":
            h = b - a
            u = (t - a) / h
            g = u**3 * (10 - 15 * u + 6 * u**2)
            dg = 30 * u**2 * (1 - u) ** 2 / h
            ddg = 60 * u * (1 - u) * (1 - 2 * u) / h**2
        else:
            z = -self.s * (t - 0.5 * (a + b))
            g = 0.5 * (1.0 + math.tanh(-0.5 * z))
            dg = self.s * g * (1 - g)
            ddg = self.s**2 * g * (1 - g) * (1 - 2 * g)
            if self.kind == "logistic_normalised":
                lo = 1.0 / (1.0 + math.exp(self.s * 0.5 * (b - a)))
                span = 1.0 - 2.0 * lo
                g, dg, ddg = (g - lo) / span, dg / span, ddg / span
        k = self.sign * (B - A)
        return self.sign * A + k * g, k * dg, k * ddg

    @property
    def time_scale(self) -> float:
        """Width (s) of the step's transition: ``1/s`` (logistic) or ``(b - a)/5`` (quintic).

        An integrator's step must stay below it: at the start of the active
        interval the input is flat to machine precision (``e^{-s (b - a)/2}``
        for the logistic, zero rate for the quintic), so an unbounded first
        step would jump over the whole transition and miss the motion.
        """
        return (self.b - self.a) / 5.0 if self.kind == "quintic" else 1.0 / self.s

    @property
    def breaks(self) -> tuple[float, float]:
        """Times (s) where the step's pieces join."""
        return (self.a + self.shift, self.b + self.shift)


@dataclass(frozen=True)
class Gait:
    """A shape input ``phi_1(t)`` built as a signed sum of :class:`Step` s.

    Parameters
    ----------
    steps : tuple of Step
        Terms of the sum.
    duration : float
        End time of the gait (s).
    name : str
        Label used in error messages and plots.
    offset : float
        Constant added to ``phi`` (rad).
    """

    steps: tuple
    duration: float
    name: str = "gait"
    offset: float = 0.0
    meta: dict = field(default_factory=dict, compare=False)

    def __call__(self, t):
        """Return ``(phi, dphi, ddphi)`` (rad, rad/s, rad/s^2) at ``t``."""
        t = np.asarray(t, dtype=float)
        phi = np.full(t.shape, float(self.offset))
        dphi = np.zeros(t.shape)
        ddphi = np.zeros(t.shape)
        for st in self.steps:
            f, df, ddf = st(t)
            phi = phi + f
            dphi = dphi + df
            ddphi = ddphi + ddf
        return phi, dphi, ddphi

    def at(self, t: float) -> tuple[float, float, float]:
        """Scalar ``(phi, dphi, ddphi)`` at one time ``t``; equals ``self(t)``."""
        phi, dphi, ddphi = float(self.offset), 0.0, 0.0
        for st in self.steps:
            f, df, ddf = st.at(t)
            phi += f
            dphi += df
            ddphi += ddf
        return phi, dphi, ddphi

    @property
    def breaks(self) -> np.ndarray:
        """Sorted breakpoints inside ``(0, duration)`` plus both ends."""
        pts = {0.0, float(self.duration)}
        for st in self.steps:
            pts.update(b for b in st.breaks if 0.0 < b < self.duration)
        return np.array(sorted(pts))

    def segment(self, t0: float, t1: float) -> Gait:
        """The same input restricted to ``[t0, t1]``, with every step inactive there folded into the offset.

        Exact on the closed interval when ``(t0, t1)`` contains no breakpoint: a
        step that is not active inside it is constant there (``A`` before its
        start, ``B`` after its end).  The integrator evaluates one or no steps
        per call instead of all of them.
        """
        mid = 0.5 * (t0 + t1)
        keep, offset = [], float(self.offset)
        for st in self.steps:
            a, b = st.breaks
            if a < t1 and b > t0:
                keep.append(st)
            else:
                offset += st.at(mid)[0]
        return dataclasses.replace(self, steps=tuple(keep), offset=offset)

    def max_step(self) -> float:
        """Largest safe integrator step (s): half the narrowest transition of the steps (inf if none)."""
        return min((0.5 * st.time_scale for st in self.steps), default=math.inf)

    def active_intervals(self) -> list[tuple[float, float]]:
        """Intervals ``(a, b)`` (s) where some step is active."""
        return sorted({st.breaks for st in self.steps})

    def scaled(self, factor: float) -> Gait:
        """The gait multiplied by ``factor`` (``-1`` gives Definition 4's reverse)."""
        steps = tuple(Step(st.a, st.b, st.A, st.B, st.s, st.kind, st.shift, st.sign * factor) for st in self.steps)
        return Gait(steps, self.duration, self.name, self.offset * factor, dict(self.meta))


def sigmoid_step(a, b, A, B, s=5.0, kind="logistic", shift=0.0, sign=1.0) -> Step:
    """Eq. (17): the step ``f_{a,b,A,B,s}(t - shift)``; see :class:`Step`."""
    return Step(float(a), float(b), float(A), float(B), float(s), kind, float(shift), float(sign))


def gait_segment(a, b, A, B, s, kappa, kind="logistic", shift=0.0, sign=1.0) -> tuple:
    """Eq. (18): ``F_{a,b,A,B,s,kappa}(t) = f(t) - f(t - kappa)``, with ``kappa > b``.

    Returns
    -------
    tuple of Step
        The two steps; add them to a :class:`Gait`.

    Raises
    ------
    ValueError
        If ``kappa <= b`` (the two active sections would overlap).
    """
    if not kappa > b:
        raise ValueError(f"gait segment needs kappa > b, got kappa={kappa}, b={b}")
    return (
        sigmoid_step(a, b, A, B, s, kind, shift, sign),
        sigmoid_step(a, b, A, B, s, kind, shift + kappa, -sign),
    )


def reverse(gait: Gait) -> Gait:
    """Definition 4: the reverse input ``r_bar(t) = -F(t)``."""
    rev = gait.scaled(-1.0)
    return Gait(rev.steps, rev.duration, gait.name + "_reverse", rev.offset, rev.meta)


def fig3_input(a=0.5, b=5.5, A=0.0, B=0.2, s=5.0, duration=15.0, kind="logistic") -> Gait:
    """Input of Sec. 4.3 / Fig. 3, ``phi_1 = f_{0.5,5.5,0.2,5}(t)``.

    The print gives four numbers for five parameters; the project reads them as
    ``a = 0.5, b = 5.5, B = 0.2, s = 5`` with ``A = 0`` (the robot starts
    straight), and simulates until ``duration``.
    """
    return Gait((sigmoid_step(a, b, A, B, s, kind),), float(duration), "fig3_forward")


def y_gait(a=0.0, b=5.0, A=0.0, B=1.0, s=5.0, kappa=15.0, duration=30.0, kind="logistic") -> Gait:
    """Eq. (27): ``phi_1 = F_{0,5,0,1,5,15}(t)`` on ``[0, 30]`` s."""
    return Gait(gait_segment(a, b, A, B, s, kappa, kind), float(duration), "y_gait")


def x_gait(a=0.0, b=5.0, A=0.0, B=1.0, s=5.0, kappa=15.0, period=30.0, duration=120.0, kind="logistic") -> Gait:
    """Eq. (30): ``F(t) - F(t - 30) - F(t - 60) + F(t - 90)`` on ``[0, 120]`` s.

    ``period`` is the shift between the four segments (30 s in the paper).
    """
    if not period >= kappa + (b - a):
        raise ValueError(
            f"x-gait needs period >= kappa + (b - a) so segments do not overlap, "
            f"got period={period}, kappa={kappa}, b - a={b - a}"
        )
    steps = ()
    for k, sign in enumerate((1.0, -1.0, -1.0, 1.0)):
        steps += gait_segment(a, b, A, B, s, kappa, kind, shift=k * period, sign=sign)
    return Gait(steps, float(duration), "x_gait")


def repeat(gait: Gait, cycles: int) -> Gait:
    """``cycles`` consecutive copies of a rest-to-rest gait (Figs. 7 and 11 traces)."""
    if int(cycles) != cycles or cycles < 1:
        raise ValueError(f"cycles must be a positive integer, got {cycles!r}")
    steps = tuple(
        Step(st.a, st.b, st.A, st.B, st.s, st.kind, st.shift + k * gait.duration, st.sign)
        for k in range(int(cycles))
        for st in gait.steps
    )
    return Gait(steps, gait.duration * cycles, f"{gait.name}_x{cycles}", gait.offset, dict(gait.meta))
