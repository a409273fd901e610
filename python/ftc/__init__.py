"""ftc-fmu's Python side: a library around the FMUs the packager writes, and studies built on it.

The library:

- `ftc.master`: the fixed-step co-simulation master over fmpy (a controller and a plant of any
  joint count, any FMI 2.0 or 3.0 plant), selectors and presets read from the FMUs
- `ftc.ssp`: SSP archives (ArmLoop.ssp, <NAME>Loop.ssp and their per-set archives), their
  parameter sets checked against the FMUs, run under fmpy's SSP master, libcosim or ecos
- `ftc.libcosim`, `ftc.ecos`: the loop under libcosim, and ecos (ecospy) as a host
- `ftc.sweep`: scenario sweeps from TOML specs on Dask
- `ftc.archive`: FMUs and SSPs checked whole before anything reads or unpacks them
- `ftc.paths`: where the FMUs, SSPs and results are by default (FTC_FMU_DIR, FTC_FMU3_DIR,
  FTC_SSP_DIR, FTC_RESULTS_DIR, else the packager's own layout)

The studies (`python -m ftc.studies.<name>`): `reproduce` (the paper's Table 2 and figures),
`tuning`, `robots` (UR5 and Panda), `survey` (every URDF of a collection).

`pip install ./` (the repository root; extras `sweep`, `hosts`, `dev`) installs it anywhere: every
function takes the FMUs it runs, and the defaults follow ftc.paths.
"""
