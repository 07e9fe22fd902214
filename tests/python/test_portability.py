"""The binaries of every FMU are portable (issue 9): linux64 needs glibc <= 2.17 and no libgcc_s,
is stripped and at most 1 MiB; win64 needs only system DLLs and exports exactly the 34 FMI 2.0
functions; no import libraries in the archive; documentation/licenses/ covers every crate linked.
The macOS dylibs (issue 27; FMI 2.0's universal darwin64, FMI 3.0's x86_64-darwin and
aarch64-darwin) are checked structurally, slice by slice: nothing here runs them (docs/macos.md).

Read with binutils (objdump, readelf, x86_64-w64-mingw32-objdump) and llvm-objdump, not with the
build's tools."""

import hashlib
import pathlib
import re
import shutil
import struct
import subprocess
import sys
import zipfile

import pytest
from conftest import CONTROLLER_FMU, FMU_NAME, LOOP_SSP, PLANT_FMU, REPO, existing, fmu_dir
from fmpy import read_model_description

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


def test_exactly_linux64_win64_darwin64_and_no_import_libraries(unpacked):
    model, _, names = unpacked
    binaries = sorted(n for n in names if n.startswith("binaries/"))
    assert binaries == [f"binaries/{p}/{model}.{e}" for p, e in [("darwin64", "dylib"), ("linux64", "so"), ("win64", "dll")]]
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
            assert platforms == {"linux64", "win64", "darwin64"}, name


# ---------------------------------------------------------------- macOS (Mach-O)

FMI3_FUNCTIONS = set(re.findall(r'"(fmi3\w+)"', (REPO / "tests/harness3/common.c").read_text()))
# The deployment target of each architecture (llvm-objdump's names): the oldest macOS it loads on.
MINOS = {"x86_64": "10.13", "arm64": "11.0"}
# zig's Mach-O linker exports the image's header under these two names in every dylib (Apple's ld
# keeps them private): data symbols, no function an importer could look up by an FMI name.
ZIG_HEADER_SYMBOLS = {"__mh_dylib_header", "___dso_handle"}


def objdump_macho(*args):
    return run(tool("llvm-objdump"), "--macho", *args)


def slices(path):
    """{architecture: bytes} of a Mach-O file, universal or thin, as llvm-objdump reads it."""
    data = path.read_bytes()
    fat = objdump_macho("--universal-headers", str(path))
    if "fat_magic FAT_MAGIC" not in fat:
        arch = re.search(r"MH_MAGIC_64\s+(\S+)", objdump_macho("--private-header", str(path))).group(1)
        return {arch.lower(): data}
    out = {}
    for block in fat.split("architecture ")[1:]:
        arch = block.split()[0]
        offset, size = (int(re.search(rf"\b{k} (\d+)", block).group(1)) for k in ("offset", "size"))
        assert offset % (1 << 14) == 0 and offset + size <= len(data), (arch, offset, size)
        out[arch] = data[offset : offset + size]
    return out


def load_commands(text):
    """[(cmd, {field: value})] from llvm-objdump --private-headers."""
    commands = []
    for block in text.split("Load command ")[1:]:
        fields = {}
        for line in block.splitlines()[1:]:
            parts = line.split(None, 1)
            if len(parts) == 2:
                fields.setdefault(parts[0], parts[1])
        commands.append((fields["cmd"], fields))
    return commands


def signature_matches(macho, dataoff, datasize):
    """Whether the ad-hoc signature's CodeDirectory (Apple's cs_blobs.h) hashes every page of the
    slice up to its codeLimit with what the slice holds."""
    blob = macho[dataoff : dataoff + datasize]
    magic, _, count = struct.unpack_from(">III", blob, 0)
    assert magic == 0xFADE0CC0  # CSMAGIC_EMBEDDED_SIGNATURE
    for k in range(count):
        kind, at = struct.unpack_from(">II", blob, 12 + 8 * k)
        if kind != 0:  # CSSLOT_CODEDIRECTORY
            continue
        magic, _, _, _, hash_offset, _, _, n_code, code_limit = struct.unpack_from(">9I", blob, at)
        hash_size, hash_type, _, page_log = struct.unpack_from(">4B", blob, at + 36)
        assert magic == 0xFADE0C02 and hash_type == 2 and hash_size == 32  # SHA-256
        page = 1 << page_log
        assert n_code == -(-code_limit // page) and code_limit == dataoff
        stored = blob[at + hash_offset : at + hash_offset + 32 * n_code]
        computed = b"".join(
            hashlib.sha256(macho[i * page : min((i + 1) * page, code_limit)]).digest() for i in range(n_code)
        )
        return stored == computed
    return False


def check_slice(path, arch, macho, functions):
    """One slice: its CPU, libSystem alone, the install name, the deployment target, the signature
    (arm64), the size, and exactly `functions` exported besides zig's header symbols."""
    model = path.stem
    thin = path.parent / f"{model}.{arch}"
    thin.write_bytes(macho)
    header = objdump_macho("--private-headers", str(thin))
    cpu, filetype = re.search(r"MH_MAGIC_64\s+(\S+)\s+\S+\s+\S+\s+(\S+)", header).groups()
    assert (cpu.lower(), filetype) == (arch, "DYLIB")
    commands = load_commands(header)
    kinds = [c for c, _ in commands]
    libraries = [f["name"].split(" (offset")[0] for c, f in commands if c == "LC_LOAD_DYLIB"]
    assert libraries == ["/usr/lib/libSystem.B.dylib"], libraries
    assert not {"LC_RPATH", "LC_LOAD_WEAK_DYLIB", "LC_REEXPORT_DYLIB"} & set(kinds)
    [install_name] = [f["name"].split(" (offset")[0] for c, f in commands if c == "LC_ID_DYLIB"]
    assert install_name == f"@rpath/{model}.dylib"
    # The deployment target: LC_BUILD_VERSION's minos from macOS 10.14 on; below it, as Apple's ld
    # does, LC_VERSION_MIN_MACOSX (the command the dyld of those versions reads).
    targets = [(c, f.get("minos", f.get("version"))) for c, f in commands if c in ("LC_BUILD_VERSION", "LC_VERSION_MIN_MACOSX")]
    command = "LC_VERSION_MIN_MACOSX" if tuple(map(int, MINOS[arch].split("."))) < (10, 14) else "LC_BUILD_VERSION"
    assert targets == [(command, MINOS[arch])], targets
    assert all(f["platform"] == "macos" for c, f in commands if c == "LC_BUILD_VERSION")
    signatures = [f for c, f in commands if c == "LC_CODE_SIGNATURE"]
    if arch == "arm64":
        [sig] = signatures
        assert signature_matches(macho, int(sig["dataoff"]), int(sig["datasize"])), f"{model} {arch}"
    assert len(macho) <= 1 << 20, f"{model} {arch}: {len(macho)} bytes"
    exported = set(re.findall(r"^0x[0-9A-F]+\s+(\S+)", objdump_macho("--exports-trie", str(thin)), re.M))
    assert ZIG_HEADER_SYMBOLS <= exported and all(s.startswith("_") for s in exported)
    names = {s[1:] for s in exported - ZIG_HEADER_SYMBOLS}
    assert names == functions, sorted(names ^ functions)
    print(f"{model} {arch}: {len(macho)} bytes, {command} {MINOS[arch]}, {len(exported)} exports")


def test_darwin64_is_universal_x86_64_and_arm64_exporting_fmi2(unpacked):
    model, out, _ = unpacked
    dylib = out / "binaries/darwin64" / f"{model}.dylib"
    found = slices(dylib)
    assert sorted(found) == ["arm64", "x86_64"]
    linux = set(re.findall(r"\s(fmi2\w+)$", run(tool("objdump"), "-T", str(out / "binaries/linux64" / f"{model}.so")), re.M))
    assert linux == FMI2_FUNCTIONS
    for arch, macho in found.items():
        check_slice(dylib, arch, macho, linux)


FMI3_NAMES = [pathlib.Path(n).stem for n in FMUS]


@pytest.mark.parametrize("model", FMI3_NAMES)
def test_fmi3_darwin_folders_hold_one_architecture_each_exporting_fmi3(model, tmp_path):
    with zipfile.ZipFile(existing(f"fmi3/{model}.fmu")) as z:
        z.extractall(tmp_path)
    linux = set(
        re.findall(r"\.text.*\s(fmi3\w+)$", run(tool("objdump"), "-T", str(tmp_path / "binaries/x86_64-linux" / f"{model}.so")), re.M)
    )
    assert linux == FMI3_FUNCTIONS and len(linux) == 75
    for folder, arch in [("x86_64-darwin", "x86_64"), ("aarch64-darwin", "arm64")]:
        dylib = tmp_path / "binaries" / folder / f"{model}.dylib"
        found = slices(dylib)
        assert list(found) == [arch], (folder, list(found))
        check_slice(dylib, arch, found[arch], linux)


def model_strings(md):
    """What a library built from this modelDescription's table must carry: the GUID (its
    instantiate compares it) and every variable's name (its error messages name them), but FMI
    3.0's event indicators, numbered at run time."""
    names = [v.name for v in md.modelVariables if not re.fullmatch(r"eventIndicator\[\d+\]", v.name)]
    return [md.guid.encode()] + [n.encode() for n in names]


@pytest.mark.parametrize("fmi", ["2.0", "3.0"])
@pytest.mark.parametrize("model", FMI3_NAMES)
def test_every_platforms_library_carries_the_model_description_it_ships_with(model, fmi, tmp_path):
    # One packaging run writes one modelDescription.xml beside every platform's library: each
    # library, Mach-O slices too, holds that file's GUID and names, so all come from one table.
    path = existing(f"{model}.fmu" if fmi == "2.0" else f"fmi3/{model}.fmu")
    md = read_model_description(str(path))
    assert md.fmiVersion == fmi
    with zipfile.ZipFile(path) as z:
        libraries = {n: z.read(n) for n in z.namelist() if n.startswith("binaries/")}
    assert len(libraries) == (3 if fmi == "2.0" else 5)
    wanted = model_strings(md)
    assert len(wanted) > 20
    for name, data in libraries.items():
        for arch, lib in slices_of(name, data, tmp_path).items():
            missing = [s for s in wanted if s not in lib]
            assert not missing, (name, arch, missing[:5])


def slices_of(name, data, tmp_path):
    if not name.endswith(".dylib"):
        return {"": data}
    path = tmp_path / pathlib.PurePosixPath(name).name
    path.write_bytes(data)
    return slices(path)


def test_the_macos_docs_command_prints_what_they_say_on_linux64():
    # docs/macos.md asks the first macOS user to run one command and compare with the line it
    # prints: that line must be what the same FMU gives here.
    text = (REPO / "docs/macos.md").read_text()
    command, expected = re.search(r"\n    (python -c .+)\n(?:.*\n)+?\n    (\S.*)\n", text).groups()
    code = re.fullmatch(r'python -c "(.+)"', command).group(1)
    out = subprocess.run([sys.executable, "-c", code], cwd=fmu_dir(), capture_output=True, text=True, check=True)
    assert out.stdout.strip() == expected
