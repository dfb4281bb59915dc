# A softer medium than the paper's (Eq. 21: mu = 0.5, nu = 1), as a named run.
#   snakemake --cores 2 --configfile config/examples/soft.yaml     -> results/soft/
# Only the keys that differ from config/config.yaml are needed; every key: config/README.md.
run: soft
mu: 0.3      # viscous coefficient along a link (N s/m)
nu: 2.0      # viscous coefficient across a link (N s/m)
