"""What this machine's arithmetic runs on: CPU, BLAS kernel, SIMD level, libm, versions.

A seeded simulated trial gives the same bits on every CPU of the same OS image (see
``docs/numerics.md``), but what is not guaranteed — another C library, a CPU without FMA —
can still move a last bit. So every trial file and every ``labkit simulate`` design records
:func:`numeric_environment`, and a difference between two runs can be traced to its cause.
It is a description, read once per process; nothing computes with it.
"""

from __future__ import annotations

import functools
import os
import platform

__all__ = ["numeric_environment"]


@functools.cache
def numeric_environment() -> dict[str, str]:
    """The numeric environment of this process, as strings (an MCAP metadata record's form).

    Keys: ``cpu`` (the processor's model name), ``machine`` (``x86_64``, ``aarch64``),
    ``libc`` (name and version, whose ``exp``/``log``/``sin`` the kernel calls), ``numpy``,
    ``numba``, ``llvm_target_cpu`` (what numba compiles for), ``numpy_simd`` (the SIMD levels
    numpy found and may dispatch to), ``blas`` (the library, its version and the kernel it
    picked for this CPU) and ``numeric_env_vars`` (any of the variables that change those
    choices, as ``NAME=value``, or ``none``).

    Examples
    --------
    >>> env = numeric_environment()
    >>> sorted(env) == sorted(["cpu", "machine", "libc", "numpy", "numba", "llvm_target_cpu",
    ...                        "numpy_simd", "blas", "numeric_env_vars"])
    True
    """
    import numpy as np

    libc, libc_version = platform.libc_ver()
    return {
        "cpu": _cpu_model(),
        "machine": platform.machine(),
        "libc": f"{libc} {libc_version}".strip() or "unknown",
        "numpy": np.__version__,
        "numba": _numba_version(),
        "llvm_target_cpu": _llvm_target_cpu(),
        "numpy_simd": _numpy_simd(),
        "blas": _blas(),
        "numeric_env_vars": " ".join(
            f"{name}={os.environ[name]}" for name in _ENV_VARS if name in os.environ
        )
        or "none",
    }


#: Environment variables that change which kernels the numeric libraries pick.
_ENV_VARS = (
    "OPENBLAS_CORETYPE",
    "OPENBLAS_L2_SIZE",
    "NPY_DISABLE_CPU_FEATURES",
    "NPY_ENABLE_CPU_FEATURES",
    "NUMBA_CPU_NAME",
    "NUMBA_CPU_FEATURES",
    "GLIBC_TUNABLES",
)


def _cpu_model() -> str:
    try:
        with open("/proc/cpuinfo", encoding="utf-8", errors="replace") as f:
            for line in f:
                key, _, value = line.partition(":")
                if key.strip() in ("model name", "Model", "Hardware"):
                    return value.strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def _numba_version() -> str:
    try:
        import numba  # type: ignore[import-untyped]
    except ImportError:
        return "not installed"
    return str(numba.__version__)


def _llvm_target_cpu() -> str:
    try:
        import llvmlite.binding as llvm  # type: ignore[import-untyped]
        from numba.core import config  # type: ignore[import-untyped]
    except ImportError:
        return "unknown"
    return str(getattr(config, "CPU_NAME", None) or llvm.get_host_cpu_name())


def _numpy_simd() -> str:
    try:
        from numpy._core._multiarray_umath import (  # type: ignore[attr-defined]
            __cpu_baseline__,
            __cpu_dispatch__,
            __cpu_features__,
        )
    except ImportError:  # a numpy that moved them: say so rather than guess
        return "unknown"
    found = [name for name in __cpu_dispatch__ if __cpu_features__.get(name)]
    return f"baseline {' '.join(__cpu_baseline__)}; dispatch {' '.join(found) or 'none'}"


def _blas() -> str:
    try:
        from threadpoolctl import threadpool_info
    except ImportError:
        return "unknown (threadpoolctl is not installed)"
    import numpy  # noqa: F401  (loads numpy's BLAS, so threadpoolctl sees it)

    found = [
        f"{info.get('internal_api', '?')} {info.get('version', '?')} "
        f"kernel {info.get('architecture', '?')}"
        for info in threadpool_info()
        if info.get("user_api") == "blas"
    ]
    return "; ".join(found) or "none loaded"
