"""Every FMU carries the reference results of its DefaultExperiment after the FMI layered standard
fmi-ls-ref (as the Reference-FMUs do): extra/org.fmi-standard.fmi-ls-ref/fmi-ls-manifest.xml naming
<modelIdentifier>_out.csv. Re-running the FMU through fmpy at the same communication points gives
that file again."""

import csv
import io
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest
from conftest import CONTROLLER_FMU, FMU_NAME, PLANT_FMU, existing
from fmpy import extract, read_model_description, simulate_fmu

LS_REF = "extra/org.fmi-standard.fmi-ls-ref"
LS = "{http://fmi-standard.org/fmi-ls-manifest}"


@pytest.fixture(scope="module", params=[FMU_NAME, PLANT_FMU, CONTROLLER_FMU])
def packaged(request, tmp_path_factory):
    path = existing(request.param)
    md = read_model_description(str(path))
    unzipdir = extract(str(path), str(tmp_path_factory.mktemp(path.stem)))
    with zipfile.ZipFile(path) as z:
        manifest = ET.fromstring(z.read(f"{LS_REF}/fmi-ls-manifest.xml"))
        related = manifest.findall("Related")
        assert manifest.tag == "fmiReferences"
        assert manifest.get(f"{LS}fmi-ls-name") == "org.fmi-standard.fmi-ls-ref"
        assert len(related) == 1 and related[0].get("role") == "result"
        assert related[0].get("source") == f"{md.coSimulation.modelIdentifier}_out.csv"
        text = z.read(f"{LS_REF}/{related[0].get('source')}").decode()
    rows = list(csv.reader(io.StringIO(text)))
    return md, unzipdir, rows[0], np.array(rows[1:], dtype=float)


def test_reference_csv_has_time_and_every_real_output(packaged):
    md, _, header, data = packaged
    outputs = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    assert header == ["time"] + outputs
    e = md.defaultExperiment
    t = data[:, 0]
    assert t[0] == float(e.startTime)
    assert np.allclose(np.diff(t), float(e.stepSize), rtol=1e-9)
    assert np.all(np.isfinite(data))


def test_fmu_reproduces_its_reference_results(packaged):
    """fmpy's simulate_fmu, the DefaultExperiment as an importing tool runs it."""
    md, unzipdir, header, data = packaged
    e = md.defaultExperiment
    stop = float(e.stopTime)
    if data[-1, 0] < stop:  # the file ends at the last completed point (the plant, free of forces, falls)
        print(f"{md.modelName}: the reference ends at t = {data[-1, 0]} s")
        stop = data[-1, 0]
    result = simulate_fmu(unzipdir, stop_time=stop, output_interval=float(e.stepSize), output=header[1:])
    rerun = np.column_stack([result[n] for n in header])
    assert rerun.shape == data.shape, f"{len(rerun)} rows re-run, {len(data)} in the file"
    scale = np.maximum(np.abs(data).max(axis=0), 1e-300)
    rel = np.abs(rerun - data) / scale
    print(f"{md.modelName}: {data.shape[0]} x {data.shape[1]}, max relative difference {rel.max():.2e}")
    bad = np.argwhere(rel > 1e-12)
    assert rel.max() <= 1e-12, [(int(k), header[j], data[k, j], rerun[k, j]) for k, j in bad[:5]]
