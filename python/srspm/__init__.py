"""The Python side of the SRSPM FMUs: ``reference`` (an independent numpy model of the platform),
``fmu`` (a thin fmpy wrapper that reports a refused step's status and message), ``reproduce`` (the
paper's Section 5), ``sweep`` (parameter studies on dask) and ``peer`` (MuJoCo beside the FMU).

This file imports nothing, so that a dask worker that received the package as a wheel imports only
what its task needs (``srspm.sweep.worker``: numpy and fmpy).
"""

__version__ = "0.2.0"
