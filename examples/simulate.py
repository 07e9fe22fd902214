"""The closed loop of StewartPlatform.fmu with fmpy: the FMU's default case (the verified half-way path)
started 1 mm off the path, its tracking error at t = 0, 0.1 s and 1 s and its peak leg force; then
the paper's path under the actuated law, which the FMU stops at the singularity it crosses, and why.

    .venv/bin/python examples/simulate.py [path of StewartPlatform.fmu, default target/fmu/StewartPlatform.fmu]
"""
import sys

from fmpy import simulate_fmu

fmu = sys.argv[1] if len(sys.argv) > 1 else "target/fmu/StewartPlatform.fmu"
forces = [f"leg[{i}].force" for i in range(1, 7)]

r = simulate_fmu(fmu, stop_time=1.0, output_interval=1e-3, start_values={"initial.offset.x": 1e-3},
                 output=["error.position", *forces])
e = r["error.position"]
print(f"tracking error {e[0]:.3e} m at t = 0, {e[100]:.3e} m at t = 0.1 s, {e[-1]:.3e} m at t = 1 s")
print(f"peak leg force {max(abs(r[f]).max() for f in forces):.1f} N")

# The paper's end pose under the actuated law (control.mode = 1): a refused step (fmi2Discard) ends the
# run, and the FMU's logger says why, even with debug logging off.
messages = []
paper = {"trajectory.end.c1": 0.4, "trajectory.end.c2": 0.6, "trajectory.end.c3": 0.9, "control.mode": 1}
r = simulate_fmu(fmu, stop_time=1.0, output_interval=1e-3, start_values=paper, output=["error.position"],
                 logger=lambda env, name, status, category, text: messages.append((status, text.decode())))
reasons = [text for status, text in messages if status >= 2]  # fmi2Discard, fmi2Error, fmi2Fatal
print(f"stopped at t = {r['time'][-1]:.3f} s: {reasons[-1] if reasons else '(no message)'}")
