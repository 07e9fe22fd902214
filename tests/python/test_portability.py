"""The binaries of every FMU are portable (issue 9): linux64 needs glibc <= 2.17 and no libgcc_s,
is stripped and at most 1 MiB; win64 needs only system DLLs and exports exactly the 34 FMI 2.0
functions; no import libraries in the archive; documentation/licenses/ covers every crate linked.

Read with binutils (objdump, readelf, x86_64-w64-mingw32-objdump), not with the build's tools."""

import pathlib
import re
import shutil
import subprocess
import zipfile

import pytest
from conftest import CONTROLLER_FMU, FMU_NAME, LOOP_SSP, PLANT_FMU, REPO, existing

FMUS = [FMU_NAME, PLANT_FMU, CONTROLLER_FMU]
LINUX_LIBS = {"libc.so.6", "libm.so.6", "libpthread.so.0", "libdl.so.2", "librt.so.1", "ld-linux-x86-64.so.2"}
WIN_SYSTEM = re.compile(r"^(kernel32|ntdll|msvcrt|ucrtbase|bcryptprimitives|api-ms-win-[a-z0-9-]+)\.dll$", re.I)
# The 44 functions of FMI 2.0: the 34 of CS as the C harness resolves them, and the ME ones as the
# ME harness does (every FMU exports all: importers resolve every symbol).
FMI2_FUNCTIONS = set(re.findall(r'"(fmi2\w+)"', (REPO / "tests/harness/common.c").read_text())) | {
    f"fmi2{name}" for name in re.findall(r"SYM\(([A-Z]\w+)\)", (REPO / "tests/harness/me/me.c").read_text())
}
assert len(FMI2_FUNCTIONS) == 44, sorted(FMI2_FUNCTIONS)


def tool(name):
    path = shutil.which(name)
    if path is None:
        pytest.fail(f"{name} not found: scripts/setup-toolchain installs it")
    return path


def run(*args):
    return subprocess.run(args, capture_output=True, text=True, check=True).stdout


@pytest.fixture(scope="module", params=FMUS)
def unpacked(request, tmp_path_factory):
    path = existing(request.param)
    out = tmp_path_factory.mktemp(path.stem)
    with zipfile.ZipFile(path) as z:
        names = z.namelist()
        z.extractall(out)
    return path.stem, out, names


def test_exactly_linux64_and_win64_and_no_import_libraries(unpacked):
    model, _, names = unpacked
    binaries = sorted(n for n in names if n.startswith("binaries/"))
    assert binaries == [f"binaries/linux64/{model}.so", f"binaries/win64/{model}.dll"]
    assert not [n for n in names if n.endswith((".lib", ".exp", ".a", ".dll.a", ".pdb"))]


def test_linux64_needs_glibc_2_17_and_no_libgcc_s(unpacked):
    model, out, _ = unpacked
    so = out / "binaries/linux64" / f"{model}.so"
    versions = set(re.findall(r"GLIBC_([0-9.]+)", run(tool("objdump"), "-T", str(so))))
    assert versions, "no versioned glibc symbol at all: not a glibc build?"
    highest = max(versions, key=lambda v: tuple(int(x) for x in v.split(".")))
    assert tuple(int(x) for x in highest.split(".")) <= (2, 17), f"needs GLIBC_{highest}"
    needed = set(re.findall(r"\(NEEDED\)\s+Shared library: \[(.+?)\]", run(tool("readelf"), "-d", str(so))))
    assert needed <= LINUX_LIBS, needed - LINUX_LIBS
    print(f"{model}.so: highest GLIBC_{highest}, needs {sorted(needed)}, {so.stat().st_size} bytes")


def test_linux64_is_stripped_and_small(unpacked):
    model, out, _ = unpacked
    so = out / "binaries/linux64" / f"{model}.so"
    sections = run(tool("readelf"), "-S", "-W", str(so))
    assert ".symtab" not in sections and ".debug_info" not in sections
    assert so.stat().st_size <= 1 << 20
    exported = set(re.findall(r"\s(fmi2\w+)$", run(tool("objdump"), "-T", str(so)), re.M))
    assert exported == FMI2_FUNCTIONS


def test_win64_needs_only_system_dlls_and_exports_exactly_fmi2(unpacked):
    model, out, _ = unpacked
    dll = out / "binaries/win64" / f"{model}.dll"
    dump = run(tool("x86_64-w64-mingw32-objdump"), "-p", str(dll))
    imports = set(re.findall(r"DLL Name: (\S+)", dump))
    assert imports and all(WIN_SYSTEM.match(d) for d in imports), imports
    table = dump.split("[Ordinal/Name Pointer] Table", 1)[1].split("\n\n", 1)[0]
    exports = set(re.findall(r"\]\s+(\S+)\s*$", table, re.M))
    assert exports == FMI2_FUNCTIONS, exports ^ FMI2_FUNCTIONS
    print(f"{model}.dll: imports {sorted(imports)}, {len(exports)} exports, {dll.stat().st_size} bytes")


def locked_crates():
    """(name, version) of every package in Cargo.lock."""
    text = (REPO / "Cargo.lock").read_text()
    return set(re.findall(r'\[\[package\]\]\nname = "([^"]+)"\nversion = "([^"]+)"', text))


def test_licenses_cover_every_linked_crate(unpacked):
    _, out, _ = unpacked
    lic = out / "documentation/licenses"
    assert "MIT License" in (lic / "LICENSE-MIT").read_text()
    assert "Apache License" in (lic / "LICENSE-APACHE").read_text()
    rows = [line.split() for line in (lic / "README.txt").read_text().splitlines()[4:] if line.strip()]
    listed = {(r[0], r[1]): r for r in rows}
    assert set(listed) <= locked_crates()
    names = {n for n, _ in listed}
    # the model's and the archive's own dependencies are linked, build-only crates are not
    assert {"nalgebra", "srspm", "fmi2", "srspm-fmus"} <= names
    assert not names & {"autocfg", "zeroize_derive", "syn", "proc-macro2"}
    for (name, version), row in listed.items():
        if " ".join(row).endswith("(this project)"):
            continue
        text = (lic / f"{name}-{version}.txt").read_text()
        assert len(text) > 200 and re.search(r"licen[cs]e|copyright|permission", text, re.I), name


def test_ssp_carries_the_portable_fmus(tmp_path):
    with zipfile.ZipFile(existing(LOOP_SSP)) as ssp:
        inner = [n for n in ssp.namelist() if n.endswith(".fmu")]
        assert len(inner) == 2
        for name in inner:
            (tmp_path / "x.fmu").write_bytes(ssp.read(name))
            with zipfile.ZipFile(tmp_path / "x.fmu") as fmu:
                platforms = {n.split("/")[1] for n in fmu.namelist() if n.startswith("binaries/")}
            assert platforms == {"linux64", "win64"}, name
