"""What the report says about each figure: the paper's caption, what to look for, the claims it shows.

The captions are quoted from the paper (``paper/paper.txt``); no sentence here
holds a number of ours: values come from the results files when the report is
built.
"""

from __future__ import annotations

from dataclasses import dataclass, field

__all__ = ["FigureInfo", "FIGURES", "SECTIONS"]


@dataclass(frozen=True)
class FigureInfo:
    """One figure of the report.

    Attributes
    ----------
    key : str
        Input name of its PNG in the report rule (``fig05``, ``fig_sweep_y_gait``, ...).
    label : str
        ``Fig. 5`` for the paper's figures, a short name for ours.
    paper_caption : str
        The paper's caption, verbatim (empty for figures beyond the paper).
    shows : str
        What our figure shows.
    look_for : str
        One line: what to look for.
    claims : tuple
        ``claim_id`` s of ``claims.csv`` the figure supports (claims whose ``section`` names the
        figure are added when the report is built).
    section : str
        Report section id it belongs to.
    wide : bool
        Shown across the page's width with its caption below (many small panels).
    """

    key: str
    label: str
    paper_caption: str
    shows: str
    look_for: str
    claims: tuple = field(default_factory=tuple)
    section: str = ""
    wide: bool = False


SECTIONS = {
    "inputs": "Sec. 3.1: allowable inputs",
    "prop1": "Sec. 4.3: Proposition 1 and Table 1",
    "y": "Sec. 4.4: locomotion along y",
    "x": "Sec. 4.5: locomotion along x",
    "roller": "Sec. 4.6: the roller racer",
    "engine": "Independent engine",
    "sweeps": "Beyond the paper: pad position and friction ratio",
    "sensitivity": "Beyond the paper: how the claims move with the gait's reading",
    "three-link": "Beyond the paper: three links, two inputs",
    "optimisation": "Beyond the paper: gait optimisation",
    "turning": "Turning, which the paper says cannot be done",
}

_Y = ("y_gait_net_y", "y_gait_net_x_theta")
_X = ("x_gait_net_x", "x_gait_net_y", "x_gait_net_theta")

FIGURES = [
    FigureInfo(
        "fig02",
        "Fig. 2",
        "An allowable input, r_i = f_{a,b,A,B,s}(t) − f_{a,b,A,B,s}(t + κ)",
        "The y-gait's input φ₁(t) (Eqs. 17–18, our reading of the garbled Eq. 17) with its first and "
        "second derivatives.",
        "Locked, active, locked, active, locked; the derivatives vanish where the sections meet.",
        (),
        "inputs",
    ),
    FigureInfo(
        "fig03",
        "Fig. 3",
        "Numerical simulation for the two inputs, φ₁(t) = f_{0.5,5.5,0.2,5}(t) and its "
        "reverse φ̄₁(t) = −f_{0.5,5.5,0.2,5}(t)",
        "φ₁, x, y, θ for the input (solid) and its reverse (dashed).",
        "Whether the x curves coincide and y, θ are mirror images (Prop. 1).",
        ("prop1_x_even", "prop1_y_odd", "prop1_theta_odd"),
        "prop1",
    ),
    FigureInfo(
        "fig04",
        "Fig. 4",
        "Same signed regions for the push term Γ_p",
        "Largest input angle before Γ_p changes sign, over pad position d/L and friction ratio ν/μ, with "
        "the derived Γ_p (left) and the printed one of Eq. 26 (right); star: the paper's worked example.",
        "Where the two maps differ (the erratum shows how the printed Γ_p differs from the derived one).",
        (),
        "y",
    ),
    FigureInfo(
        "fig05",
        "Fig. 5",
        "The evolution of y, ϕ₁, the push term, and the drift term for the two-link system",
        "y, φ₁, Γ_p and Γ_d along the y-gait (Eq. 27), from the derived terms.",
        "Whether the push term keeps one sign while φ₁ moves and the drift term stays positive.",
        ("y_gait_net_y", "y_gait_push_sign", "y_gait_time_constant"),
        "y",
    ),
    FigureInfo(
        "fig06",
        "Fig. 6",
        "Net motion along the y of the two-link system, t_i ⇔ (t = i sec)",
        "The robot at the ends of the y-gait's sections and its centre-of-mass path.",
        "Whether the robot ends straight and displaced along y only.",
        _Y + ("y_gait_first_half_larger",),
        "y",
    ),
    FigureInfo(
        "fig07",
        "Fig. 7",
        "Simulation using WEBOTS depicting motion along y",
        "As the paper made it, from an independent physics engine: MuJoCo (in place of Webots) runs the y-gait; "
        "frames over one cycle, then the centre of mass over several consecutive cycles of the same run.",
        "Whether each cycle adds the same step along y with no motion along x (end-of-cycle points on one line).",
        _Y + ("webots_identical_motion", "engine_agrees_y_gait"),
        "y",
        wide=True,
    ),
    FigureInfo(
        "fig08",
        "Fig. 8",
        "The drift terms of the two-link system",
        "The diagonal drift terms for pads d₁ = d₂ over |φ₁| ≤ π with their averages (dashed).",
        "Which average belongs to which degree of freedom, against the labels printed in Sec. 4.5.2.",
        ("drift_time_constants", "drift_average_x", "drift_average_y", "drift_average_theta"),
        "x",
    ),
    FigureInfo(
        "fig09",
        "Fig. 9",
        "The evolution of the degrees of freedom for the two-link system",
        "φ₁, x, y, θ along the x-gait (Eq. 30).",
        "Whether y and θ return to zero at the end while x ends displaced.",
        _X,
        "x",
    ),
    FigureInfo(
        "fig10",
        "Fig. 10",
        "Net motion along the x direction of the two-link system",
        "The robot at the end of each section of the x-gait, on common axes, with the centre-of-mass path "
        "so far; the net shift along x is marked in the last panel.",
        "How much of the intermediate motion in y and θ is undone at the end (last panel: the net shift).",
        _X + ("x_gait_theta_restored_60",),
        "x",
        wide=True,
    ),
    FigureInfo(
        "fig11",
        "Fig. 11",
        "Simulation using WEBOTS depicting motion along x",
        "As the paper made it, from an independent physics engine: MuJoCo (in place of Webots) runs the x-gait; "
        "frames over one cycle, then the centre of mass over several consecutive cycles of the same run.",
        "Whether x advances by the same step every cycle (end-of-cycle points), and whether they drift off the x axis.",
        _X + ("webots_identical_motion", "engine_agrees_x_gait"),
        "x",
        wide=True,
    ),
    FigureInfo(
        "fig12",
        "Fig. 12",
        "Motion of the proposed two-link robot in a viscous environment (dashed lines) "
        "versus the motion of the roller racer (solid lines). (a) Motion along the y axis. (b) Motion along "
        "the x axis.",
        "Viscous robot (dashed) vs roller racer: exact no-slip model (solid) and the paper's penalty model "
        "(thin); (a) y against time (all three move along y only), (b) paths in the plane and the viscous "
        "robot's at its own scale; dots mark the ends.",
        "(a) whether the roller racer moves at all under the y-gait; (b) how far it travels under the x-gait, "
        "whether the penalty path follows the exact one, and whether either is at rest at the end.",
        (
            "roller_y_gait_no_motion",
            "roller_x_gait_larger",
            "roller_exact_y_gait_no_motion",
            "roller_penalty_is_roller_racer_x",
            "roller_x_gait_at_rest",
        ),
        "roller",
        wide=True,
    ),
    FigureInfo(
        "fig_convergence",
        "Roller racer: penalty vs exact",
        "",
        "Distance between the penalty and the exact roller-racer trajectories over time, for growing ν.",
        "How the gap shrinks as ν grows, and for how long the two agree.",
        ("roller_penalty_is_roller_racer_x",),
        "roller",
    ),
    FigureInfo(
        "fig_sweep_y_gait",
        "Sweep: y-gait",
        "",
        "Net yΔ of the y-gait over pad position d/L and friction ratio ν/μ (batched integrator); black line: "
        "where the derived Γ_p changes sign at the gait's amplitude (Fig. 4); star: the paper's robot.",
        "Whether the sign of yΔ flips across the Γ_p boundary; where the paper's robot sits.",
        (),
        "sweeps",
    ),
    FigureInfo(
        "fig_sweep_x_gait",
        "Sweep: x-gait",
        "",
        "Net xΔ, yΔ and θΔ of the x-gait over d/L and ν/μ; star: the paper's robot.",
        "Where xΔ is large and yΔ, θΔ stay small; where the paper's robot sits.",
        (),
        "sweeps",
        wide=True,
    ),
    FigureInfo(
        "fig_sensitivity",
        "Sensitivity",
        "",
        "The claims' values against the logistic slope s, the locked duration and the reading of Eq. 17.",
        "Whether one slope s reaches both printed distances; how the x-gait's residuals fall with longer locking.",
        ("y_gait_net_y", "x_gait_net_x", "x_gait_net_y", "x_gait_net_theta"),
        "sensitivity",
    ),
    FigureInfo(
        "fig_three_link",
        "Three links",
        "",
        "Experiment three_link_y_gait: both inputs, the motion and the robot along its path.",
        "Whether the motion is along y only, as for two links.",
        (),
        "three-link",
    ),
    FigureInfo(
        "fig_optimised",
        "Optimised x-gait",
        "",
        "The optimised x-gaits (per unit time, per unit energy) beside the paper's.",
        "How much further the optimum goes per unit time (or energy) with its off-axis residuals held small.",
        (),
        "optimisation",
    ),
    FigureInfo(
        "fig_theta_gait",
        "Theta-gait",
        "",
        "Experiment mujoco_theta_gait: the gait of allowable segments found by the pipeline to turn the robot "
        "in place (pads d1 = d2 = d), in MuJoCo, frame by frame and over several cycles.",
        "The last frame: the robot back at the start, at rest and turned, which the paper says it cannot do "
        "(Sec. 1.2); over cycles the centre of mass keeps returning to the origin.",
        ("theta_gait_turns",),
        "turning",
    ),
    FigureInfo(
        "fig_turning_pads",
        "Stroke vs pads",
        "",
        "One stroke of the y-gait's input (φ: 0 → 1 → 0, at rest) for pad positions d1, d2: net rotation and "
        "displacement.",
        "Zero rotation on the line d1 = -d2 (the y-gait's pads, Eq. 25) and only there nearby; the x-gait's "
        "pads d1 = d2 = d turn the robot.",
        ("orientation_fixed",),
        "turning",
    ),
    FigureInfo(
        "fig_plan_example",
        "Planned motion",
        "",
        "paperrepro plan to (0.5 m, 0.5 m, π/2): the verifying simulation's path, the robot at key poses.",
        "The robot ends on the target, turned by a quarter turn; turning costs detours and many segments.",
        (),
        "turning",
    ),
]
"""Every figure of the report in reading order."""
