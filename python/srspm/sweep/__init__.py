"""Parameter studies of the project's FMUs on dask (scripts/sweep; the README's "Parameter studies").

``spec`` reads and checks a SPEC, ``engine`` runs it (serially, on a local cluster or on any dask
cluster), ``worker`` is the part shipped to the workers, ``plots`` draws the pictures. This file
imports nothing: a worker imports ``srspm.sweep.worker`` alone, and ``--help`` answers at once.
"""

MAX_CHUNK = 8  # runs per dask task at most (engine.chunk_size)
# Through the native runner (a run costs about a tenth of an fmpy one): larger tasks keep the scheduler's share small.
MAX_CHUNK_NATIVE = 32
RUNNERS = ("auto", "native", "fmpy")  # engine.run's `runner`, scripts/sweep's --runner
