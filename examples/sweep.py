"""A parameter study through the package's API, in this process: examples/sweep.toml's six end
orientations, each run's status, where it ended and why, its largest condition number of J and peak leg
force.
`scripts/sweep examples/sweep.toml` runs the same SPEC on dask and writes the table and the pictures.

    .venv/bin/python examples/sweep.py [path of StewartPlatform.fmu, default the SPEC's]
"""
import pathlib
import sys

from srspm.sweep import engine, spec

study = spec.load(pathlib.Path(__file__).with_name("sweep.toml"), fmu=sys.argv[1] if len(sys.argv) > 1 else None)
table = engine.run(study, workers=0)  # workers=N: a local dask cluster; scheduler="tcp://...": any cluster
for row in table.to_dict("records"):
    print(f"c1 = {row['trajectory.end.c1']:.2f}, c2 = {row['trajectory.end.c2']:.2f}: {row['status']:7s} "
          f"at t = {row['t_last']:.3f} s, max cond J {row['max_cond']:.3g}, peak leg force {row['peak_force']:.1f} N"
          + (f" ({row['message'].split(' at t = ')[0]})" if row["message"] else ""))
