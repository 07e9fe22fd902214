"""StewartPlatformPlant.fmu driven by StewartPlatformController.fmu at 1 ms, wired by hand with fmpy: the
forces held over each step, then interpolated from the time derivatives both FMUs exchange too.

    .venv/bin/python examples/couple.py [directory of the FMUs, default target/fmu]
"""
import sys
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

fmu_dir = sys.argv[1] if len(sys.argv) > 1 else "target/fmu"
pose = [f"pose.{c}" for c in ("x", "y", "z", "c1", "c2", "c3")]
measured = pose + [name.replace("pose", "pose_rate") for name in pose]
forces = [f"force[{i}]" for i in range(1, 7)]


def load(name):
    path = f"{fmu_dir}/{name}.fmu"
    md = read_model_description(path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier=name, instanceName=name)
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return fmu, lambda names: [vr[n] for n in names]


def couple(interpolate, h=1e-3, worst=0.0):
    (plant, p), (controller, c) = load("StewartPlatformPlant"), load("StewartPlatformController")
    for k in range(1001):  # t = 0, 1 ms, ..., 1 s: the default half-way path
        # The pose and its rate to the controller; its forces (direct feedthrough) back to the plant.
        controller.setReal(c(measured), plant.getReal(p(measured)))
        plant.setReal(p(forces), controller.getReal(c(forces)))
        if interpolate:  # then d/dt of pose and rate (pose_rate, pose_acc under these forces), and dF/dt
            controller.setRealInputDerivatives(c(measured), [1] * 12, plant.getRealOutputDerivatives(p(measured), [1] * 12))
            plant.setRealInputDerivatives(p(forces), [1] * 6, controller.getRealOutputDerivatives(c(forces), [1] * 6))
        worst = max(worst, controller.getReal(c(["error.position"]))[0])
        if k < 1000:
            plant.doStep(k * h, h)
            controller.doStep(k * h, h)
    for fmu in (plant, controller):
        fmu.terminate()
        fmu.freeInstance()
    print(f"max tracking error {worst:.4e} m", "interpolating the forces" if interpolate else "holding the forces")


couple(interpolate=False)
couple(interpolate=True)
