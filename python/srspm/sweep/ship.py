"""What puts the package on a dask worker or scheduler that lacks it: the bytes of a pure-Python wheel
of srspm, written to the node's local directory and put first on its sys.path (a pure-Python wheel
imports as it is). The nodes lack srspm, so engine.ship pickles this module by value: it imports only
the standard library and distributed."""

import importlib
import io
import os
import sys
import zipfile

from distributed.diagnostics.plugin import SchedulerPlugin, WorkerPlugin


def _record(wheel):
    """The wheel's RECORD (its files' hashes: the same for the same files, whenever it was zipped)."""
    with zipfile.ZipFile(wheel) as z:
        return next((z.read(n) for n in z.namelist() if n.endswith(".dist-info/RECORD")), None)


def install(directory, filename, data):
    """Writes the wheel into directory and imports srspm from it from now on (an srspm imported
    before, from another wheel, is forgotten). The same wheel again (the next sweep's) changes nothing:
    the worker keeps its modules, and with them its extracted FMUs, instances and loaded runner."""
    path = os.path.join(directory, filename)
    if sys.path and sys.path[0] == path and os.path.isfile(path) and _record(path) == _record(io.BytesIO(data)):
        return path
    with open(path, "wb") as f:
        f.write(data)
    for name in [m for m in sys.modules if m == "srspm" or m.startswith("srspm.")]:
        del sys.modules[name]
    sys.path[:] = [path] + [p for p in sys.path if not os.path.basename(p).startswith("srspm-")]
    importlib.invalidate_caches()
    return path


class WorkerWheel(WorkerPlugin):
    def __init__(self, filename, data):
        self.filename, self.data = filename, data

    def setup(self, worker):
        install(worker.local_directory, self.filename, self.data)


class SchedulerWheel(SchedulerPlugin):
    def __init__(self, filename, data):
        self.filename, self.data = filename, data

    async def start(self, scheduler):
        install(scheduler.local_directory, self.filename, self.data)
