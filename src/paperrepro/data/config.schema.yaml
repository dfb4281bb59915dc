$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  paperrepro configuration. Flat keys, overridable with `--config key=value`.
  Defaults are the paper's values (Eq. 21, Eqs. 27 and 30, Sec. 4.6). The bounds
  below are checked by jsonschema (Draft 2020-12); the relative rules in each
  key's `x-rule` (pad within the links, slope against dt and the active section,
  ...) are checked by paperrepro.config.check_config. Each `x-reason` says why the
  bound is there (config/README.md shows them all). Package data: this file is
  src/paperrepro/data/config.schema.yaml; workflow/schemas/config.schema.yaml is a
  symbolic link to it.
type: object
additionalProperties: false
properties:
  run:
    type: string
    description: >
      Output folder name under results/, report/ and logs/. Omit it: the paper's
      parameters give `paper`, any override gives a name made from the overrides.
    pattern: "^[A-Za-z0-9][A-Za-z0-9._=+-]*$"
    maxLength: 80
    x-symbol: "—"
    x-unit: "—"
    x-reason: >
      a folder name on every file system: no path separators or `..`, at most 80
      characters; `paper` is the paper's values only; `symbolic` and `logs` are
      reserved; an existing run folder built with other values is updated in place when named explicitly (not paper), refused otherwise.
  mass:
    type: number
    minimum: 0.001
    maximum: 1000
    default: 1.0
    description: "Mass of each link, M (kg), Eq. 21."
    x-symbol: M
    x-unit: kg
    x-rule: >
      sqrt(mass inertia) / (half_length max(mu, nu)) >= 1e-5 s;
      sqrt(mass inertia) / (half_length max(roller_nu, 1e5)) >= 3e-7 s;
      sqrt(mass inertia) / (half_length mu sweep_ratio_max (1 + max|d/L|^2)) >= 3e-4 s
    x-reason: >
      six decades around the paper's 1 kg (M = 1e-300 divided by zero in the
      sweeps, M = 1e308 overflowed the integrator). The relaxation time
      sqrt(M J)/(L nu) of a damped link is the model's stiffness: measured on
      the tiny gaits, LSODA failed at 1e-6 s ("Excess work done") and the stiff
      roller penalty model at 1e-7 s ("Repeated convergence failures"); the
      sweeps' explicit integrator takes steps of about that time (the paper's
      stiffest sweep point: 0.012 s), so below 3e-4 s a sweep takes hours.
  inertia:
    type: number
    minimum: 1.0e-09
    maximum: 1.0e+9
    default: 0.08333333333333333
    description: "Inertia of each link about its centre, J (kg m^2), Eq. 21 (1/12)."
    x-symbol: J
    x-unit: kg m^2
    x-rule: "0.001 <= inertia / (mass half_length^2) <= 10"
    x-reason: >
      relative to the link: the paper's J/(M L^2) is 1/12 (a uniform rod of
      length 2L has 1/3); outside [0.001, 10] the mass matrix of Eq. 13 is
      condition number > 1e4 away from the paper's and the body frame rotation
      decouples from the translation numerically.
  half_length:
    type: number
    minimum: 0.001
    maximum: 1000
    default: 1.0
    description: "Half-length of each link, L (m); a link is 2L long. Eq. 21."
    x-symbol: L
    x-unit: m
    x-reason: "six decades around the paper's 1 m (1 mm to 1 km links)."
  mu:
    type: number
    minimum: 0.001
    maximum: 1000
    default: 0.5
    description: "Viscous coefficient along a link, mu (N s/m), Eq. 21."
    x-symbol: "μ"
    x-unit: N s/m
    x-rule: "see mass (relaxation times)"
    x-reason: >
      must be > 0: the sweeps use nu = ratio * mu, so mu = 0 makes every sweep
      point frictionless (singular damping); six decades keep M/mu within
      [1e-6 s, 1e6 s]. The frictionless limit along the link is the roller
      racer (roller_mu).
  nu:
    type: number
    minimum: 0.001
    maximum: 1000
    default: 1.0
    description: "Viscous coefficient across a link, nu (N s/m), Eq. 21."
    x-symbol: "ν"
    x-unit: N s/m
    x-rule: "see mass (relaxation times)"
    x-reason: >
      must be > 0: with nu = 0 the x-gait's net x is exactly 0 (measured), which
      the x-gait claims and the optimiser's constraint x / x_start divide by;
      1000 as mu. The frictionless limits are the roller racer's keys.
  pad:
    type: number
    minimum: -4000
    maximum: 4000
    default: 1.0
    description: >
      Pad distance from each link centre, d (m), Eq. 21. y-gait pads
      d1 = -d, d2 = +d (Eq. 25); x-gait pads d1 = d2 = d (Eq. 29).
    x-symbol: "d (d₁, d₂)"
    x-unit: m
    x-rule: "|pad| <= 4 half_length"
    x-reason: >
      relative to the link: within two link lengths (4 L) of the link's centre;
      the pad's lever arm enters the damping matrix as (d/L)^2, and d = 10 with
      L = 0.001 (a pad 5 km-link-lengths away) is no longer a robot.
  slope:
    type: number
    exclusiveMinimum: 0
    maximum: 10000
    default: 5.0
    description: "Slope of the logistic step of Eq. 17, s (1/s); unused by the quintic reading."
    x-symbol: s
    x-unit: 1/s
    x-rule: >
      logistic readings: slope (active_end - active_start) >= 2 ln 99 and
      slope (fig3_b - fig3_a) >= 2 ln 99; slope dt <= 1
    x-reason: >
      the transition must fit in the active section (at most a 1 % jump of
      B - A at a and b; s = 1e-6 never reaches B and left no locked rest to
      measure) and span at least a few output samples (its 10-90 % rise,
      2 ln 9 / s, covers >= 4 samples of dt).
  sigmoid:
    type: string
    enum: [logistic, logistic_normalised, quintic]
    default: logistic
    description: "Reading of the garbled Eq. 17 (see config/README.md)."
    x-symbol: Eq. 17
    x-unit: "—"
    x-reason: "the three readings implemented (see Interpretations below)."
  active_start:
    type: number
    minimum: 0
    maximum: 10000
    default: 0.0
    description: "Start of the first active section, a (s), Eqs. 27 and 30."
    x-symbol: a
    x-unit: s
    x-rule: "active_start < active_end"
    x-reason: "the gait starts at t = 0; the section must have positive length."
  active_end:
    type: number
    exclusiveMinimum: 0
    maximum: 10000
    default: 5.0
    description: "End of the first active section, b (s), must be > a."
    x-symbol: b
    x-unit: s
    x-rule: "active_end - active_start >= 4 dt"
    x-reason: "the active section must hold a few output samples."
  phi_from:
    type: number
    minimum: -1.5
    maximum: 1.5
    default: 0.0
    description: "Shape before the active section, A (rad), between -1.5 and 1.5."
    x-symbol: A
    x-unit: rad
    x-rule: "0.01 <= |phi_to - phi_from| <= 1.5; phi_from phi_to >= 0"
    x-reason: >
      phi is half the inter-link angle (Eq. 1). The exact roller racer of Sec. 4.6, part of
      every run, is singular where its wheels meet (|phi| = pi/2 for the y-gait's pads) and where
      the y-gait moves through phi = 0 (phi_from = -1, phi_to = 1 never finishes), so |phi| <= 1.5
      and phi_from, phi_to on one side of 0; the paper itself keeps |phi_1| <= pi/2 (Sec. 4.4.3).
  phi_to:
    type: number
    minimum: -1.5
    maximum: 1.5
    default: 1.0
    description: "Shape after the active section, B (rad), between -1.5 and 1.5."
    x-symbol: B
    x-unit: rad
    x-rule: "0.01 <= |phi_to - phi_from| <= 1.5; phi_from phi_to >= 0"
    x-reason: >
      as phi_from; the step must move: net motions scale with (B - A)^2, so
      B = A gives no motion at all and every relative claim divides by zero
      (B = 0 with A = 0 crashed the optimiser); 0.01 rad gives motions of about
      1e-5 L, still far above the integrator's tolerance.
  kappa:
    type: number
    exclusiveMinimum: 0
    maximum: 10000
    default: 15.0
    description: "Shift of the second step of Eq. 18, kappa (s), must be > b. The y-gait lasts 2 kappa."
    x-symbol: "κ"
    x-unit: s
    x-rule: "kappa > active_end; 2 kappa a multiple of dt"
    x-reason: "Eq. 18 needs the second step to start after the first has ended."
  x_period:
    type: number
    exclusiveMinimum: 0
    maximum: 10000
    default: 30.0
    description: "Shift between the four segments of the x-gait, Eq. 30 (s); must be >= kappa + b - a. The x-gait lasts 4 x_period."
    x-symbol: "— (30 in Eq. 30)"
    x-unit: s
    x-rule: "x_period >= kappa + active_end - active_start; 4 x_period a multiple of dt"
    x-reason: "the four segments of Eq. 30 must not overlap."
  fig3_a:
    type: number
    minimum: 0
    maximum: 1000
    default: 0.5
    description: "Fig. 3 input f_{a,b,A,B,s}: start a (s)."
    x-symbol: a (Fig. 3)
    x-unit: s
    x-rule: "fig3_a < fig3_b; fig3_b - fig3_a >= 4 dt"
    x-reason: "as active_start."
  fig3_b:
    type: number
    exclusiveMinimum: 0
    maximum: 1000
    default: 5.5
    description: "Fig. 3 input: end b (s), must be > fig3_a."
    x-symbol: b (Fig. 3)
    x-unit: s
    x-rule: "fig3_b <= fig3_duration"
    x-reason: "as active_end; the step must end inside the simulated time."
  fig3_B:
    type: number
    minimum: -3.141592653589793
    maximum: 3.141592653589793
    default: 0.2
    description: "Fig. 3 input: final shape B (rad); A = 0."
    x-symbol: B (Fig. 3)
    x-unit: rad
    x-rule: "|fig3_B| >= 0.01"
    x-reason: "as phi_to (A = 0): Prop. 1 compares x, y, theta of the forward and reverse runs relative to their size."
  fig3_duration:
    type: number
    exclusiveMinimum: 0
    maximum: 1000
    default: 15.0
    description: "Fig. 3 simulated time (s), must be >= fig3_b."
    x-symbol: "—"
    x-unit: s
    x-rule: "a multiple of dt"
    x-reason: "at most 1000 s (1e5 samples at the default dt)."
  roller_mu:
    type: number
    minimum: 0
    maximum: 1000
    default: 0.0
    description: "Roller racer penalty model: coefficient along the link (N s/m), Sec. 4.6 (0)."
    x-symbol: "μ (roller)"
    x-unit: N s/m
    x-rule: "roller_mu <= roller_nu / 10"
    x-reason: "a wheel rolls along the link: its friction along must be well below the penalty across."
  roller_nu:
    type: number
    minimum: 1
    maximum: 1.0e+8
    default: 10000.0
    description: "Roller racer penalty model: coefficient across the link (N s/m), Sec. 4.6 (10000)."
    x-symbol: "ν (roller)"
    x-unit: N s/m
    x-rule: "roller_nu >= 10 roller_mu; see mass (relaxation times)"
    x-reason: >
      the penalty approximating the no-slip constraint (>= 1: a penalty);
      how large it may be depends on the links (the relaxation-time rule of mass).
  dt:
    type: number
    minimum: 0.0001
    maximum: 1
    default: 0.01
    description: "Output sampling interval of every simulation CSV (s)."
    x-symbol: "—"
    x-unit: s
    x-rule: "every duration (2 kappa, 4 x_period, fig3_duration) a multiple of dt, at most 2e6 samples"
    x-reason: "0.1 ms to 1 s; the CSVs stay below 2e6 rows."
  rtol:
    type: number
    minimum: 1.0e-13
    maximum: 0.001
    default: 1.0e-10
    description: "Relative tolerance of the viscous-robot integrator (LSODA)."
    x-symbol: "—"
    x-unit: "—"
    x-reason: >
      float64 resolves about 2.2e-16; LSODA needs rtol >= ~100 eps (rtol = 1e-300
      failed); above 1e-3 the claims' tolerances are not met.
  atol:
    type: number
    minimum: 1.0e-15
    maximum: 0.001
    default: 1.0e-12
    description: "Absolute tolerance of the viscous-robot integrator (LSODA)."
    x-symbol: "—"
    x-unit: m, rad
    x-reason: "positions and angles are O(1): 1e-15 is a few eps of them."
  cycles:
    type: integer
    minimum: 1
    maximum: 20
    default: 4
    description: "Consecutive gait cycles drawn in the centre-of-mass traces of Figs. 7 and 11."
    x-symbol: "—"
    x-unit: "—"
    x-reason: "enough to show the drift; 20 x-gaits are 2400 s of simulation."
  mujoco_step:
    type: number
    minimum: 0.0005
    maximum: 0.005
    default: 0.005
    description: "RK4 step of the MuJoCo runs (Figs. 7 and 11, the engine check; the check's coarse run uses 2 mujoco_step)."
    x-symbol: h
    x-unit: s
    x-rule: "dt a multiple of 2 mujoco_step (both engine-check runs sample every dt)"
    x-reason: >
      at 5e-3 s MuJoCo ends the x-gait 2e-7 m from our rtol-1e-12 solution (1e-2 s: 3e-6 m, above the
      1e-6 agreement tolerance); below 5e-4 s a run costs minutes and the difference is at our own error.
  sweep_dL_min:
    type: number
    minimum: -4
    maximum: 4
    default: -2.0
    description: "Sweeps: smallest pad position d/L."
    x-symbol: d/L
    x-unit: "—"
    x-rule: "sweep_dL_min < sweep_dL_max"
    x-reason: "as pad: within two link lengths of the centre."
  sweep_dL_max:
    type: number
    minimum: -4
    maximum: 4
    default: 2.0
    description: "Sweeps: largest pad position d/L (must be > sweep_dL_min)."
    x-symbol: d/L
    x-unit: "—"
    x-reason: "as pad: within two link lengths of the centre."
  sweep_n_dL:
    type: integer
    minimum: 2
    maximum: 512
    default: 32
    description: "Sweeps: number of d/L values."
    x-symbol: "—"
    x-unit: "—"
    x-reason: "a grid needs both ends; 512 x 512 is 256 times the default grid (a sweep that large prints its estimated time before it starts)."
  sweep_ratio_min:
    type: number
    minimum: 0.001
    maximum: 1000
    default: 0.1
    description: "Sweeps: smallest friction ratio nu/mu (log grid)."
    x-symbol: "ν/μ"
    x-unit: "—"
    x-rule: "sweep_ratio_min < sweep_ratio_max"
    x-reason: "a log grid needs ratio > 0; six decades around isotropic friction."
  sweep_ratio_max:
    type: number
    minimum: 0.001
    maximum: 1000
    default: 10.0
    description: "Sweeps: largest friction ratio nu/mu (must be > sweep_ratio_min)."
    x-symbol: "ν/μ"
    x-unit: "—"
    x-reason: "as sweep_ratio_min."
  sweep_n_ratio:
    type: integer
    minimum: 2
    maximum: 512
    default: 32
    description: "Sweeps: number of nu/mu values."
    x-symbol: "—"
    x-unit: "—"
    x-reason: "as sweep_n_dL."
  sweep_chunks:
    type: integer
    minimum: 1
    maximum: 1024
    default: 1
    description: "Sweeps: number of chunk jobs per gait (spread over cores or cluster nodes)."
    x-symbol: "—"
    x-unit: "—"
    x-rule: "sweep_chunks <= sweep_n_dL sweep_n_ratio"
    x-reason: "every chunk needs at least one grid point; a sweep of the paper's grid is seconds of work, so one job per gait; raise it on a cluster for large grids."
  sweep_rtol:
    type: number
    minimum: 1.0e-12
    maximum: 0.001
    default: 1.0e-8
    description: "Sweeps: relative tolerance of the batched Dormand-Prince 5(4) integrator (atol = rtol/100)."
    x-symbol: "—"
    x-unit: "—"
    x-reason: >
      an explicit 5(4) pair in float64 stalls below ~1e-12 (atol = rtol/100
      reaches 1e-14; sweep_rtol = 1e-300 failed).
  sweep_n_slope:
    type: integer
    minimum: 1
    maximum: 64
    default: 1
    description: "Sweeps: number of logistic slopes s (a third grid axis); 1 keeps the run's own slope."
    x-symbol: "s"
    x-unit: "—"
    x-reason: "1 gives the paper's two-dimensional grid; 64 slopes of a 32 x 32 grid are 64 times the default sweep (see the estimate printed before a large sweep)."
  sweep_slope_min:
    type: number
    minimum: 0.5
    maximum: 200
    default: 3.0
    description: "Sweeps: smallest logistic slope s of the third axis (1/s); used only when sweep_n_slope > 1."
    x-symbol: "s"
    x-unit: "1/s"
    x-rule: "< sweep_slope_max when sweep_n_slope > 1"
    x-reason: "the same physical range as slope: a step that spans its active section at both ends."
  sweep_slope_max:
    type: number
    minimum: 0.5
    maximum: 200
    default: 7.0
    description: "Sweeps: largest logistic slope s of the third axis (1/s); used only when sweep_n_slope > 1."
    x-symbol: "s"
    x-unit: "1/s"
    x-rule: "> sweep_slope_min when sweep_n_slope > 1"
    x-reason: "as sweep_slope_min."
  sensitivity_n:
    type: integer
    minimum: 2
    maximum: 8
    default: 8
    description: "Points per sensitivity grid, taken evenly from the default grids including both ends."
    x-symbol: "—"
    x-unit: "—"
    x-reason: "a grid needs both ends; the default grids have 8 points."
  optimise_maxiter:
    type: integer
    minimum: 1
    maximum: 200
    default: 40
    description: "SLSQP iteration budget of the gait optimisation."
    x-symbol: "—"
    x-unit: "—"
    x-reason: "at least one step; 200 iterations of SLSQP with finite-difference gradients take about an hour."
  robustness_seed:
    type: integer
    minimum: 0
    maximum: 4294967295
    default: 0
    description: "Robustness study: seed of its first mismatched world (worlds use robustness_seed, robustness_seed + 1, ...)."
    x-symbol: "—"
    x-unit: "—"
    x-reason: "numpy's generator takes any non-negative integer; 32 bits are plenty and print in one line."
  robustness_worlds:
    type: integer
    minimum: 1
    maximum: 1000
    default: 20
    description: "Robustness study: mismatched worlds for the first target, (0.5 m, 0.5 m, pi/2)."
    x-symbol: "—"
    x-unit: "—"
    x-reason: "at least one; each world costs about a minute of CPU for its three modes."
  robustness_worlds_other:
    type: integer
    minimum: 0
    maximum: 1000
    default: 2
    description: "Robustness study: mismatched worlds for each of the two other targets (the first ones of the first target's)."
    x-symbol: "—"
    x-unit: "—"
    x-reason: "zero skips them; as robustness_worlds otherwise."
  robustness_mu:
    type: number
    minimum: 0.0
    maximum: 0.5
    default: 0.2
    description: "Mismatched worlds: each link's mu is drawn uniformly within +- this fraction of mu."
    x-symbol: "Δμ/μ"
    x-unit: "—"
    x-reason: "below 1 so mu stays > 0; above 0.5 the worlds leave the range the planner's allowable segments were made for."
  robustness_nu:
    type: number
    minimum: 0.0
    maximum: 0.5
    default: 0.2
    description: "Mismatched worlds: each link's nu is drawn uniformly within +- this fraction of nu."
    x-symbol: "Δν/ν"
    x-unit: "—"
    x-reason: "as robustness_mu."
  robustness_pad:
    type: number
    minimum: 0.0
    maximum: 0.25
    default: 0.05
    description: "Mismatched worlds: each pad position d is drawn uniformly within +- this distance of the planner's."
    x-symbol: "Δd"
    x-unit: "m"
    x-reason: "a quarter of the paper's half-length at most: the pads stay on the links."
  robustness_mass:
    type: number
    minimum: 0.0
    maximum: 0.5
    default: 0.1
    description: "Mismatched worlds: each link's mass M is drawn uniformly within +- this fraction of M."
    x-symbol: "ΔM/M"
    x-unit: "—"
    x-reason: "as robustness_mu (M > 0)."
  robustness_inertia:
    type: number
    minimum: 0.0
    maximum: 0.5
    default: 0.1
    description: "Mismatched worlds: each link's inertia J is drawn uniformly within +- this fraction of J."
    x-symbol: "ΔJ/J"
    x-unit: "—"
    x-reason: "as robustness_mu (J > 0)."
  robustness_noise_position:
    type: number
    minimum: 0.0
    maximum: 0.01
    default: 0.001
    description: "Mismatched worlds: standard deviation of the measured x and y (Gaussian)."
    x-symbol: "σ_xy"
    x-unit: "m"
    x-reason: "at most 1 cm, the study's accepted miss: a noisier sensor cannot tell a reached target."
  robustness_noise_angle:
    type: number
    minimum: 0.0
    maximum: 0.02
    default: 0.002
    description: "Mismatched worlds: standard deviation of the measured theta (Gaussian)."
    x-symbol: "σ_θ"
    x-unit: "rad"
    x-reason: "at most 0.02 rad, the study's accepted heading miss."
  robustness_budget:
    type: integer
    minimum: 1
    maximum: 200
    default: 60
    description: "Closed loop: most segments executed before it stops short of the target."
    x-symbol: "—"
    x-unit: "segments"
    x-reason: "a plan to (0.5 m, 0.5 m, pi/2) takes about 40 segments; 200 rest-to-rest segments are 2.5 h of input."
  robustness_tol_position:
    type: number
    minimum: 0.0001
    maximum: 0.01
    default: 0.005
    description: "Closed loop: it stops when straight and the measured position is within this distance of the target."
    x-symbol: "—"
    x-unit: "m"
    x-reason: "above the sensor's noise, below the study's accepted miss of 1 cm."
  robustness_tol_angle:
    type: number
    minimum: 0.0002
    maximum: 0.02
    default: 0.01
    description: "Closed loop: it stops when straight and the measured heading is within this angle of the target."
    x-symbol: "—"
    x-unit: "rad"
    x-reason: "above the sensor's noise, below the study's accepted miss of 0.02 rad."
required: []
