"""What puts the package on a dask worker or scheduler that lacks it: the bytes of a pure-Python wheel
of srspm, written to the node's local directory and put first on its sys.path (a pure-Python wheel
imports as it is). The nodes lack srspm, so engine.ship pickles this module by value: it imports only
the standard library and distributed."""

import importlib
import os
import sys

from distributed.diagnostics.plugin import SchedulerPlugin, WorkerPlugin


def install(directory, filename, data):
    """Writes the wheel into directory and imports srspm from it from now on (an srspm imported
    before, from another wheel, is forgotten)."""
    path = os.path.join(directory, filename)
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
