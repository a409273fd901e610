"""The studies built on the library `ftc`, each a module that runs as `python -m ftc.studies.<name>`:

- `reproduce`: the paper's two cases with all three laws (results/table2.md, CSVs, Figures 3-12)
- `tuning`: the tuning study beyond the paper (results/tuning.md, tuning.png)
- `robots`: the paper's controller on the UR5 and the Panda (results/robots.md and plots)
- `survey`: every URDF of a collection through the packager and pinocchio (results/robots_all.md)

They write under ftc.paths.results_dir() unless told otherwise (--out).
"""
