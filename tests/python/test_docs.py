"""What the README and docs/ quote of the FMUs still holds: the README's fmpy example prints what the README
says it prints (run as quoted, on the built FMU), and the plant's reference results end where
docs/portability.md says. Links, paths and the Rust example's output: tests/docs.rs, tests/examples.rs."""

import os
import pathlib
import re
import subprocess
import sys
import zipfile

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = pathlib.Path(os.environ.get("SRSPM_FMU_DIR", REPO / "target" / "fmu"))
NUMBER = re.compile(r"[-+]?\d+(?:\.\d+)?(?:e[-+]?\d+)?")


def block(text, fence, start=0):
    """The body of the first ```fence block at or after index start, and the index after it."""
    i = text.index(f"```{fence}\n", start) + len(fence) + 4
    j = text.index("```", i)
    return text[i:j], j + 3


def same_text_and_numbers(printed, quoted, rel=1e-3):
    """Equal but for the numbers, which agree to rel (the last printed digit)."""
    assert NUMBER.sub("#", printed) == NUMBER.sub("#", quoted), f"printed:\n{printed}\nquoted:\n{quoted}"
    for p, q in zip(NUMBER.findall(printed), NUMBER.findall(quoted)):
        assert float(p) == pytest.approx(float(q), rel=rel, abs=1e-300), f"{p} printed, {q} quoted"


def test_the_readmes_fmpy_example_prints_what_the_readme_quotes(tmp_path):
    fmu = FMU_DIR / "StewartPlatform.fmu"
    if not fmu.is_file():
        raise FileNotFoundError(f"{fmu} not found: run scripts/build-fmu, or set SRSPM_FMU_DIR")
    readme = (REPO / "README.md").read_text()
    code, end = block(readme, "python")
    quoted, _ = block(readme, "text", end)
    assert 5 <= len([line for line in code.splitlines() if line.strip()]) <= 10
    assert '"target/fmu/StewartPlatform.fmu"' in code
    script = tmp_path / "example.py"
    script.write_text(code.replace('"target/fmu/StewartPlatform.fmu"', repr(str(fmu))))
    run = subprocess.run([sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stdout + run.stderr
    same_text_and_numbers(run.stdout.strip(), quoted.strip())
    # The stopped run's reason is in the quoted output: the singularity the paper's path crosses.
    assert "[DISCARD]" in quoted and "platform singularity at t = 0.766205 s" in quoted


def test_the_plants_reference_results_end_where_the_docs_say():
    text = (REPO / "docs" / "portability.md").read_text()
    quoted = float(re.search(r"so its file ends at ([0-9.]+) s", text).group(1))
    name = "StewartPlatformPlant"
    with zipfile.ZipFile(FMU_DIR / f"{name}.fmu") as z:
        rows = z.read(f"extra/org.fmi-standard.fmi-ls-ref/{name}_out.csv").decode().strip().splitlines()
    header, last = rows[0].split(","), rows[-1].split(",")
    assert float(last[0]) == quoted
    # ... because leg 1 reaches its stroke limit (leg.stroke.min = 1.55 m) there.
    assert "leg 1 reaches its stroke" in text
    lengths = [float(last[header.index(f"leg[{i}].length")]) for i in range(1, 7)]
    assert min(lengths) == lengths[0] and 1.55 < lengths[0] < 1.56
