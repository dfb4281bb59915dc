# The paper's parameters. Every key is explained in config/README.md and
# checked against the schema (src/paperrepro/data/config.schema.yaml) before any rule runs.
# `run` is not set here: the paper's values give results/paper/, and any
# override gives a run named after it (or pass run=NAME).

# Robot, Eq. (21): two identical links
mass: 1.0            # link mass (kg)
inertia: 0.08333333333333333   # link inertia about its centre, 1/12 (kg m^2)
half_length: 1.0            # link half-length (m)
mu: 0.5           # viscous coefficient along a link (N s/m)
nu: 1.0           # viscous coefficient across a link (N s/m)
pad: 1.0            # pad distance from the link centre (m); y-gait d1=-d, d2=d; x-gait d1=d2=d

# Inputs, Eq. (17)-(18), (27), (30)
sigmoid: logistic # reading of the garbled Eq. (17): logistic | logistic_normalised | quintic
slope: 5.0            # logistic slope (1/s)
active_start: 0.0            # active section start (s)
active_end: 5.0            # active section end (s)
phi_from: 0.0            # shape before the active section (rad)
phi_to: 1.0            # shape after the active section (rad)
kappa: 15.0       # shift of Eq. (18) (s); y-gait lasts 2*kappa
x_period: 30.0    # shift between x-gait segments, Eq. (30) (s); x-gait lasts 4*x_period

# Fig. 3 input f_{0.5,5.5,0.2,5} (Sec. 4.3)
fig3_a: 0.5
fig3_b: 5.5
fig3_B: 0.2
fig3_duration: 15.0

# Roller racer penalty model, Sec. 4.6
roller_mu: 0.0
roller_nu: 10000.0

# Numerics
dt: 0.01          # output sampling (s)
rtol: 1.0e-10     # LSODA relative tolerance
atol: 1.0e-12     # LSODA absolute tolerance
cycles: 4         # gait cycles in the traces of Figs. 7 and 11
mujoco_step: 0.005  # RK4 step of the MuJoCo runs (s)

# Sweeps over pad position d/L and friction ratio nu/mu (snakemake --cores 2 sweeps)
sweep_dL_min: -2.0
sweep_dL_max: 2.0
sweep_n_dL: 32
sweep_ratio_min: 0.1
sweep_ratio_max: 10.0
sweep_n_ratio: 32
sweep_chunks: 1
sweep_rtol: 1.0e-8
sweep_n_slope: 1     # >1: a third axis, the logistic slope s in [sweep_slope_min, sweep_slope_max]
sweep_slope_min: 3.0
sweep_slope_max: 7.0

# Studies
sensitivity_n: 8  # points per sensitivity grid (2..8), taken evenly from the default grids incl. both ends
optimise_maxiter: 40  # SLSQP iteration budget of the gait optimisation (1..200)

# Robustness study: worlds not the model (snakemake --cores 2 robustness)
robustness_seed: 0
robustness_worlds: 20
robustness_worlds_other: 2
robustness_mu: 0.2
robustness_nu: 0.2
robustness_pad: 0.05
robustness_mass: 0.1
robustness_inertia: 0.1
robustness_noise_position: 0.001
robustness_noise_angle: 0.002
robustness_budget: 60
robustness_tol_position: 0.005
robustness_tol_angle: 0.01
