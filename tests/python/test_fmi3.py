"""The FMI 3.0 FMUs (target/fmu/fmi3/, written by scripts/build-fmu from the same tables and model
types as the FMI 2.0 ones): fmpy's validator, the name and value-reference mapping against the FMI
2.0 modelDescription.xml, fmpy's simulate_fmu in Co-Simulation and Model Exchange against the FMI
2.0 FMUs' results, FMU states through fmpy's FMI 3.0 wrapper, and refusals fmpy can provoke.

The FMI 3.0 FMUs must give the FMI 2.0 FMUs' numbers: both libraries run the same model code, so
the results agree to 1e-12 relative (in practice bit for bit)."""

import ctypes
import re
import shutil
import subprocess
import tempfile
import zipfile

import numpy as np
import pytest
from conftest import ACTUATED_MODE, FORCES, PAPER_END, PAPER_MODE, POSE, REPO, STEP, Slave, fmu_dir
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi3 import FMU3Slave, fmi3OK
from fmpy.validation import validate_fmu

NAMES = ["StewartPlatform", "StewartPlatformPlant", "StewartPlatformController"]
WITH_ME = {"StewartPlatform", "StewartPlatformPlant"}
ERRORS = ["error.position", "error.orientation"]
CASES = {"default": {}, "paper": {**PAPER_END, **PAPER_MODE}}
RELATIVE = 1e-12


def fmi2_path(name):
    return fmu_dir() / f"{name}.fmu"


def fmi3_path(name):
    path = fmu_dir() / "fmi3" / f"{name}.fmu"
    if not path.is_file():
        pytest.skip(f"{path} not built (scripts/build-fmu writes it)")
    return path


@pytest.mark.parametrize("name", NAMES)
def test_fmpy_validate_reports_no_problem(name):
    assert validate_fmu(str(fmi3_path(name))) == []


@pytest.mark.parametrize("name", NAMES)
def test_interfaces_identifiers_and_platforms(name):
    md3 = read_model_description(str(fmi3_path(name)))
    md2 = read_model_description(str(fmi2_path(name)))
    assert md3.fmiVersion == "3.0"
    assert md3.coSimulation.modelIdentifier == md2.coSimulation.modelIdentifier == name
    assert (md3.modelExchange is not None) == (name in WITH_ME) == (md2.modelExchange is not None)
    if md3.modelExchange is not None:
        assert md3.modelExchange.modelIdentifier == name
    # the instantiation token is the FMI 2.0 GUID without its braces
    assert md3.instantiationToken == md2.guid.strip("{}")
    with zipfile.ZipFile(fmi3_path(name)) as z3, zipfile.ZipFile(fmi2_path(name)) as z2:
        files3, files2 = set(z3.namelist()), set(z2.namelist())
    assert f"binaries/x86_64-linux/{name}.so" in files3
    # the FMI 3.0 FMU has a Windows binary whenever the FMI 2.0 one has
    if f"binaries/win64/{name}.dll" in files2:
        assert f"binaries/x86_64-windows/{name}.dll" in files3
        assert f"binaries/aarch64-linux/{name}.so" in files3


@pytest.mark.parametrize("name", NAMES)
def test_every_fmi2_variable_keeps_its_name_value_reference_and_attributes(name):
    md3 = read_model_description(str(fmi3_path(name)))
    md2 = read_model_description(str(fmi2_path(name)))
    by_name = {v.name: v for v in md3.modelVariables}
    types = {"Real": "Float64", "Integer": "Int32", "Enumeration": "Enumeration", "Boolean": "Boolean"}
    for v in md2.modelVariables:
        w = by_name.pop(v.name)
        assert (w.valueReference, w.type) == (v.valueReference, types[v.type]), v.name
        for attribute in ["causality", "variability", "initial", "unit", "min", "max"]:
            assert getattr(w, attribute) == getattr(v, attribute), (v.name, attribute)
        # an enumeration has the same type, with the same items
        types2, types3 = (x.declaredType and (x.declaredType.name, [(i.name, i.value) for i in x.declaredType.items]) for x in (v, w))
        assert types2 == types3, v.name
        assert (w.start is None) == (v.start is None), v.name
        if v.start is not None:
            assert float(w.start in ("true", True) if v.type == "Boolean" else w.start) == float(
                v.start in ("true", True) if v.type == "Boolean" else v.start
            ), v.name
    # FMI 3.0 adds the independent variable and, with Model Exchange, the event indicators
    extra = sorted(by_name)
    n = len(md2.modelVariables)
    assert by_name["time"].causality == "independent" and by_name["time"].valueReference == n
    indicators = [k for k in extra if k.startswith("eventIndicator[")]
    assert extra == sorted(["time"] + indicators)
    assert len(indicators) == len(md3.eventIndicators) == (md2.numberOfEventIndicators if md2.modelExchange else 0)
    assert [u.variable.name for u in md3.outputs] == [u.variable.name for u in md2.outputs]
    assert [u.variable.name for u in md3.derivatives] == [u.variable.name for u in md2.derivatives]


def outputs_to_compare(name):
    md = read_model_description(str(fmi2_path(name)))
    return [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]


def worst_relative(r2, r3, names):
    assert np.array_equal(r2["time"], r3["time"])
    worst = 0.0
    for k in names:
        a, b = r2[k], r3[k]
        both = np.isfinite(a) & np.isfinite(b)
        assert np.array_equal(np.isfinite(a), np.isfinite(b)), k
        d = np.abs(b[both] - a[both])
        scale = np.abs(a[both])
        # exact where a is zero; relative elsewhere
        rel = np.where(scale > 0, d / np.where(scale > 0, scale, 1.0), np.where(d > 0, np.inf, 0.0))
        worst = max(worst, float(np.max(rel, initial=0.0)))
    return worst


RUNS = [(n, "CoSimulation") for n in NAMES] + [(n, "ModelExchange") for n in sorted(WITH_ME)]
# The plant and the controller have no trajectory parameters: only the closed loop runs the paper case.
RUNS_AND_CASES = [(n, t, "default") for n, t in RUNS] + [
    ("StewartPlatform", t, "paper") for n, t in RUNS if n == "StewartPlatform"
]


@pytest.mark.parametrize("name,fmi_type,case", RUNS_AND_CASES)
def test_results_equal_the_fmi2_fmus(name, fmi_type, case):
    """Pose, leg forces and tracking errors (every Real output) of one run in FMI 3.0 and one in
    FMI 2.0."""
    start = CASES[case]
    names = outputs_to_compare(name)
    if name == "StewartPlatform":
        assert set(POSE + FORCES + ERRORS) <= set(names)
    # The plant under no forces leaves its workspace (a leg its stroke) at 0.231 s and ends the run
    # there (fmi2Discard in FMI 2.0, terminateSimulation in FMI 3.0), so it is compared up to 0.2 s.
    stop = 0.2 if name == "StewartPlatformPlant" else 1.0
    kwargs = dict(fmi_type=fmi_type, stop_time=stop, output_interval=STEP, start_values=dict(start), output=names)
    if fmi_type == "ModelExchange":
        kwargs.update(solver="CVode", relative_tolerance=1e-8)
    r2 = simulate_fmu(str(fmi2_path(name)), **kwargs)
    r3 = simulate_fmu(str(fmi3_path(name)), **kwargs)
    assert len(r3) > 100
    assert worst_relative(r2, r3, names) <= RELATIVE


@pytest.fixture
def slave3():
    """An FMI 3.0 Co-Simulation instance of StewartPlatform through fmpy, its log captured."""
    path = fmi3_path("StewartPlatform")
    directory = tempfile.mkdtemp(prefix="srspm-fmi3-")
    extract(str(path), directory)
    md = read_model_description(str(path))
    messages = []

    def log(env, status, category, message):
        messages.append((status, message.decode(errors="replace")))

    made = []

    def make():
        s = FMU3Slave(
            guid=md.guid,
            unzipDirectory=directory,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName="sp3",
        )
        s.instantiate(logMessage=log)
        made.append(s)
        return s

    make.md = md
    make.vr = {v.name: v.valueReference for v in md.modelVariables}
    make.messages = messages
    yield make
    for s in made:
        s.freeInstance()
    shutil.rmtree(directory, ignore_errors=True)


def raw(s, function, *args):
    """The status of one call through the bare C function (fmpy's wrappers raise on errors)."""
    return s._functions[function](s.component, *args)


def step_n(s, t, n, h=STEP):
    for _ in range(n):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
    return t


def test_serialized_state_continues_bit_identically(slave3):
    s = slave3()
    out = [slave3.vr[k] for k in POSE + FORCES]
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    t = step_n(s, 0.0, 100)
    blob = s.serializeFMUState(s.getFMUState())
    t_end = step_n(s, t, 100)
    expected = s.getFloat64(out)
    state = s.deserializeFMUState(blob)
    s.setFMUState(state)
    assert s.getFloat64([slave3.vr["time"]]) == [pytest.approx(t, abs=0)]
    assert step_n(s, t, 100) == t_end
    assert s.getFloat64(out) == expected
    s.freeFMUState(state)


def test_refusals_name_the_argument(slave3):
    s = slave3()
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    time_vr = slave3.vr["time"]
    mass = slave3.vr["platform.mass"]
    status = raw(s, "fmi3SetFloat64", (ctypes.c_uint32 * 1)(time_vr), 1, (ctypes.c_double * 1)(1.0), 1)
    assert status != fmi3OK and "independent variable" in slave3.messages[-1][1]
    value = (ctypes.c_double * 2)()
    status = raw(s, "fmi3GetFloat64", (ctypes.c_uint32 * 1)(mass), 1, value, 2)
    assert status != fmi3OK and "nValues = 2" in slave3.messages[-1][1]
    status = raw(s, "fmi3SetFloat64", (ctypes.c_uint32 * 1)(mass), 1, (ctypes.c_double * 1)(float("nan")), 1)
    assert status != fmi3OK and "platform.mass" in slave3.messages[-1][1]
    status = raw(s, "fmi3SetTime", 0.5)
    assert status != fmi3OK and "fmi3SetTime" in slave3.messages[-1][1]
    status = raw(s, "fmi3EnterConfigurationMode")
    assert status != fmi3OK and "structural parameters" in slave3.messages[-1][1]
    # still usable: a refusal keeps the state
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=STEP)


def test_a_wrong_instantiation_token_is_refused():
    path = fmi3_path("StewartPlatform")
    directory = tempfile.mkdtemp(prefix="srspm-fmi3-")
    try:
        extract(str(path), directory)
        md = read_model_description(str(path))
        messages = []
        s = FMU3Slave(guid="not-the-token", unzipDirectory=directory, modelIdentifier=md.coSimulation.modelIdentifier)
        with pytest.raises(Exception):
            s.instantiate(logMessage=lambda env, status, category, message: messages.append(message.decode()))
        assert any("instantiationToken" in m and md.guid in m for m in messages)
        s.freeLibrary()
    finally:
        shutil.rmtree(directory, ignore_errors=True)


def test_the_actuated_paper_case_requests_termination_at_the_singularity(slave3):
    """At the singularity on the paper's path the actuated mode cannot go on: fmi3DoStep answers
    fmi3OK with terminateSimulation and the step's start as lastSuccessfulTime (FMI 3.0 §4.2.1),
    and no step after it."""
    s = slave3()
    s.setFloat64([slave3.vr[k] for k in PAPER_END], [PAPER_END[k] for k in PAPER_END])
    # control.mode is an Enumeration: FMI 3.0 sets it through fmi3SetInt64
    s.setInt64([slave3.vr["control.mode"]], [ACTUATED_MODE["control.mode"]])
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    t = 0.0
    for _ in range(1000):
        event = ctypes.c_bool()
        terminate = ctypes.c_bool()
        early = ctypes.c_bool()
        last = ctypes.c_double()
        status = raw(s, "fmi3DoStep", t, STEP, True, ctypes.byref(event), ctypes.byref(terminate), ctypes.byref(early), ctypes.byref(last))
        if status != fmi3OK or terminate.value:
            break
        assert last.value == t + STEP
        t += STEP
    assert status == fmi3OK and terminate.value and not early.value and last.value == t and 0.0 < t < 1.0
    assert raw(s, "fmi3DoStep", t, STEP, True, ctypes.byref(event), ctypes.byref(terminate), ctypes.byref(early), ctypes.byref(last)) == 3
    s.terminate()


@pytest.mark.parametrize("version", [2, 3])
def test_fmpy_stops_cleanly_at_the_singularity_with_the_results_so_far(version, capsys):
    """fmpy's plainest call on the paper's path, FMI 2.0 and 3.0 alike: no exception, the rows up
    to the singularity, and the reason printed by fmpy's default logger (debug logging off)."""
    path = fmi2_path("StewartPlatform") if version == 2 else fmi3_path("StewartPlatform")
    result = simulate_fmu(str(path), start_values=PAPER_END, output=["pose.z"])
    out = capsys.readouterr().out
    assert "singularity" in out and "control.force_limit" in out, out
    crossing = float(re.search(r"singularity at t = ([0-9.]+) s", out).group(1))
    assert 0.7 < crossing < 0.8
    assert result["time"][-1] == pytest.approx(crossing, abs=2e-3)
    assert np.isfinite(result["pose.z"]).all()


# ---------------------------------------------------------------- the binaries

LINUX_LIBS = {"libc.so.6", "libm.so.6", "libpthread.so.0", "libdl.so.2", "librt.so.1"}
# Every function of fmi3Functions.h, as the FMI 3 harness resolves them.
FMI3_FUNCTIONS = set(re.findall(r'"(fmi3\w+)"', (REPO / "tests/harness3/common.c").read_text()))


def run_tool(*args):
    if shutil.which(args[0]) is None:
        pytest.skip(f"{args[0]} not found: scripts/setup-toolchain installs it")
    return subprocess.run(args, capture_output=True, text=True, check=True).stdout


@pytest.mark.parametrize("name", NAMES)
def test_linux_binaries_need_glibc_2_17_and_only_system_libraries(name, tmp_path):
    with zipfile.ZipFile(fmi3_path(name)) as z:
        z.extractall(tmp_path)
    libs = sorted((tmp_path / "binaries").glob(f"*-linux/{name}.so"))
    assert libs
    for so in libs:
        versions = set(re.findall(r"GLIBC_([0-9.]+)", run_tool("objdump", "-T", str(so))))
        highest = max(versions, key=lambda v: tuple(int(x) for x in v.split(".")))
        assert tuple(int(x) for x in highest.split(".")) <= (2, 17), (so, highest)
        needed = set(re.findall(r"\(NEEDED\).*\[(.+)\]", run_tool("readelf", "-d", str(so))))
        assert needed <= LINUX_LIBS | {"ld-linux-x86-64.so.2", "ld-linux-aarch64.so.1"}, (so, needed)
        exported = set(re.findall(r"\.text.*\s(fmi3\w+)$", run_tool("objdump", "-T", str(so)), re.M))
        assert exported == FMI3_FUNCTIONS and len(exported) == 75, so
        assert so.stat().st_size <= 1 << 20


@pytest.mark.parametrize("name", NAMES)
def test_the_dll_exports_the_75_functions_and_needs_only_system_dlls(name, tmp_path):
    with zipfile.ZipFile(fmi3_path(name)) as z:
        if f"binaries/x86_64-windows/{name}.dll" not in z.namelist():
            pytest.skip("no x86_64-windows binary (scripts/build-fmu --host)")
        z.extractall(tmp_path)
    text = run_tool("x86_64-w64-mingw32-objdump", "-p", str(tmp_path / f"binaries/x86_64-windows/{name}.dll"))
    dlls = {d.lower() for d in re.findall(r"DLL Name: (\S+)", text)}
    assert dlls <= {"kernel32.dll", "msvcrt.dll", "ntdll.dll", "api-ms-win-core-synch-l1-2-0.dll"}, dlls
    assert set(re.findall(r"\]\s+(fmi3\w+)$", text, re.M)) == FMI3_FUNCTIONS


# ---------------------------------------------------------------- output derivatives


def open_both(name, directory):
    """An initialized FMI 2.0 instance of `name` (the tests' `Slave`, with a logger of its own:
    fmpy's default callbacks go through a process-wide logger proxy) and an FMI 3.0 one."""
    made = []
    for version, path in [(2, fmi2_path(name)), (3, fmi3_path(name))]:
        unzipped = directory / f"fmi{version}"
        extract(str(path), str(unzipped))
        md = read_model_description(str(path))
        if version == 2:
            s = Slave(str(unzipped), md, {v.name: v for v in md.modelVariables}, name="sp2")
            s.initialize()
        else:
            s = FMU3Slave(guid=md.guid, unzipDirectory=str(unzipped), modelIdentifier=md.coSimulation.modelIdentifier)
            s.instantiate(logMessage=lambda env, status, category, message: None)
            s.enterInitializationMode(startTime=0.0)
            s.exitInitializationMode()
        made.append((s, md))
    return made


@pytest.mark.parametrize("name", ["StewartPlatformPlant", "StewartPlatformController"])
def test_output_derivatives_equal_the_fmi2_fmus(name, tmp_path):
    """fmi3GetOutputDerivatives answers what fmi2GetRealOutputDerivatives does, to every order the
    model declares (maxOutputDerivativeOrder, the same in both modelDescriptions)."""
    (s2, md2), (s3, md3) = open_both(name, tmp_path)
    try:
        order = int(md3.coSimulation.maxOutputDerivativeOrder)
        assert order == int(md2.coSimulation.maxOutputDerivativeOrder) >= 1
        vrs = [v.valueReference for v in md2.modelVariables if v.causality == "output" and v.type == "Real"]
        t = 0.0
        for _ in range(50):
            s2.step(STEP)
            s3.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
            t += STEP
        for k in range(1, order + 1):
            d2, d3 = [], []
            for vr in vrs:
                try:
                    d2.append(s2.fmu.getRealOutputDerivatives([vr], [k])[0])
                except Exception:
                    d2.append(None)  # no derivative of this order for this output
                try:
                    d3.append(s3.getOutputDerivatives([vr], [k])[0])
                except Exception:
                    d3.append(None)
            assert d3 == d2, k
            assert any(d is not None for d in d3), k
    finally:
        s2.close()
        s3.terminate()
        s3.freeInstance()
