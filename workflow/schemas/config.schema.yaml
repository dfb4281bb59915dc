$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  paperrepro configuration. Flat keys, overridable with `--config key=value`.
  Defaults are the paper's values (Eq. 21, Eqs. 27 and 30, Sec. 4.6).
  Cross-key rules (a < b, kappa > b, ...) are checked by paperrepro.config.
type: object
additionalProperties: false
properties:
  run:
    type: string
    description: >
      Output folder name under results/ and report/. Omit it: the paper's
      parameters give `paper`, any override gives a name made from the overrides.
    pattern: "^[A-Za-z0-9][A-Za-z0-9._=+-]*$"
    maxLength: 80
  mass:
    type: number
    exclusiveMinimum: 0
    default: 1.0
    description: "Mass of each link, M (kg), Eq. 21."
  inertia:
    type: number
    exclusiveMinimum: 0
    default: 0.08333333333333333
    description: "Inertia of each link about its centre, J (kg m^2), Eq. 21 (1/12)."
  half_length:
    type: number
    exclusiveMinimum: 0
    default: 1.0
    description: "Half-length of each link, L (m); a link is 2L long. Eq. 21."
  mu:
    type: number
    minimum: 0
    default: 0.5
    description: "Viscous coefficient along a link, mu (N s/m), Eq. 21."
  nu:
    type: number
    minimum: 0
    default: 1.0
    description: "Viscous coefficient across a link, nu (N s/m), Eq. 21."
  pad:
    type: number
    minimum: -10
    maximum: 10
    default: 1.0
    description: >
      Pad distance from each link centre, d (m), Eq. 21. y-gait pads
      d1 = -d, d2 = +d (Eq. 25); x-gait pads d1 = d2 = d (Eq. 29).
  slope:
    type: number
    exclusiveMinimum: 0
    maximum: 200
    default: 5.0
    description: "Slope of the logistic step of Eq. 17, s (1/s); unused by the quintic reading."
  sigmoid:
    type: string
    enum: [logistic, logistic_normalised, quintic]
    default: logistic
    description: "Reading of the garbled Eq. 17 (see config/README.md)."
  active_start:
    type: number
    minimum: 0
    default: 0.0
    description: "Start of the first active section, a (s), Eqs. 27 and 30."
  active_end:
    type: number
    exclusiveMinimum: 0
    default: 5.0
    description: "End of the first active section, b (s), must be > a."
  phi_from:
    type: number
    default: 0.0
    description: "Shape before the active section, A (rad)."
  phi_to:
    type: number
    minimum: -3.14159
    maximum: 3.14159
    default: 1.0
    description: "Shape after the active section, B (rad), between -pi and pi."
  kappa:
    type: number
    exclusiveMinimum: 0
    default: 15.0
    description: "Shift of the second step of Eq. 18, kappa (s), must be > b. The y-gait lasts 2 kappa."
  x_period:
    type: number
    exclusiveMinimum: 0
    default: 30.0
    description: "Shift between the four segments of the x-gait, Eq. 30 (s); must be >= kappa + b - a. The x-gait lasts 4 x_period."
  fig3_a:
    type: number
    minimum: 0
    default: 0.5
    description: "Fig. 3 input f_{a,b,A,B,s}: start a (s)."
  fig3_b:
    type: number
    exclusiveMinimum: 0
    default: 5.5
    description: "Fig. 3 input: end b (s), must be > fig3_a."
  fig3_B:
    type: number
    minimum: -3.14159
    maximum: 3.14159
    default: 0.2
    description: "Fig. 3 input: final shape B (rad); A = 0."
  fig3_duration:
    type: number
    exclusiveMinimum: 0
    maximum: 1000
    default: 15.0
    description: "Fig. 3 simulated time (s), must be >= fig3_b."
  roller_mu:
    type: number
    minimum: 0
    default: 0.0
    description: "Roller racer penalty model: coefficient along the link (N s/m), Sec. 4.6 (0)."
  roller_nu:
    type: number
    exclusiveMinimum: 0
    maximum: 1.0e+8
    default: 10000.0
    description: "Roller racer penalty model: coefficient across the link (N s/m), Sec. 4.6 (10000)."
  dt:
    type: number
    exclusiveMinimum: 0
    maximum: 1
    default: 0.01
    description: "Output sampling interval of every simulation CSV (s)."
  rtol:
    type: number
    exclusiveMinimum: 0
    maximum: 0.001
    default: 1.0e-10
    description: "Relative tolerance of the viscous-robot integrator (LSODA)."
  atol:
    type: number
    exclusiveMinimum: 0
    maximum: 0.001
    default: 1.0e-12
    description: "Absolute tolerance of the viscous-robot integrator (LSODA)."
  cycles:
    type: integer
    minimum: 1
    maximum: 20
    default: 4
    description: "Consecutive gait cycles drawn in the centre-of-mass traces of Figs. 7 and 11."
  sweep_dL_min:
    type: number
    minimum: -10
    maximum: 10
    default: -2.0
    description: "Sweeps: smallest pad position d/L."
  sweep_dL_max:
    type: number
    minimum: -10
    maximum: 10
    default: 2.0
    description: "Sweeps: largest pad position d/L (must be > sweep_dL_min)."
  sweep_n_dL:
    type: integer
    minimum: 2
    maximum: 512
    default: 32
    description: "Sweeps: number of d/L values."
  sweep_ratio_min:
    type: number
    exclusiveMinimum: 0
    default: 0.1
    description: "Sweeps: smallest friction ratio nu/mu (log grid)."
  sweep_ratio_max:
    type: number
    exclusiveMinimum: 0
    maximum: 1000
    default: 10.0
    description: "Sweeps: largest friction ratio nu/mu (must be > sweep_ratio_min)."
  sweep_n_ratio:
    type: integer
    minimum: 2
    maximum: 512
    default: 32
    description: "Sweeps: number of nu/mu values."
  sweep_chunks:
    type: integer
    minimum: 1
    maximum: 1024
    default: 2
    description: "Sweeps: number of chunk jobs per gait (spread over cores or cluster nodes)."
  sweep_rtol:
    type: number
    exclusiveMinimum: 0
    maximum: 0.001
    default: 1.0e-8
    description: "Sweeps: relative tolerance of the batched Dormand-Prince 5(4) integrator (atol = rtol/100)."
required: []
