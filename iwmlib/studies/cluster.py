"""Where the optimisations of a study run: joblib processes here, or a Dask cluster.

By default :meth:`~iwmlib.studies.engine.Context.run` runs the optimisations
of a stage in joblib's process pool on this machine. With a Dask address it
sends them, through joblib's Dask backend, to a cluster instead:

``"local"``
    a ``distributed.LocalCluster`` started in this process (one worker
    process per CPU, one thread each), kept for the life of the process;
``"tcp://HOST:PORT"`` (or ``tls://``)
    an existing ``dask scheduler`` (with its ``dask worker`` processes);
``"inproc://..."``
    the scheduler of an in-process ``LocalCluster(processes=False)`` (tests).

A ``distributed.Client`` is accepted too (Python only). Where no address is
given, the environment variable :data:`DASK_ENV` is read: ``iwm reproduce
--dask ...`` sets it for the notebooks it runs, so every chapter's studies
go to the same cluster. Workers only compute and return records; the parent
process writes the cache, so workers need no access to its file system.
"""

from __future__ import annotations

import atexit
import contextlib
import os
import re
from collections.abc import Iterator
from typing import Any

__all__ = ["DASK_ENV", "check_dask", "dask_from_env", "dask_client", "dask_backend"]

#: Environment variable holding the Dask address of studies run without an explicit one.
DASK_ENV = "IWM_DASK"

_ADDRESS = re.compile(r"^(?:tcp|tls)://(?:\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9.\-]+):(\d{1,5})$")
_USAGE = "use 'local', tcp://HOST:PORT or tls://HOST:PORT"

#: Clients of this process, by address (one per scheduler; "local" owns its LocalCluster).
_CLIENTS: dict[str, Any] = {}
#: Seconds to wait for a scheduler to answer, and for at least one worker to join.
CONNECT_TIMEOUT_S = 20.0


def check_dask(value: Any) -> Any:
    """``value`` checked as a Dask target: None, ``"local"``, an address, or a ``distributed.Client``.

    Parameters
    ----------
    value : str, distributed.Client or None
        None (no cluster: joblib), ``"local"``, ``"tcp://HOST:PORT"`` or
        ``"tls://HOST:PORT"`` (surrounding blanks ignored), the
        ``inproc://`` address of a scheduler of this process, or a client.

    Returns
    -------
    str, distributed.Client or None
        ``value``, an address stripped of blanks.

    Raises
    ------
    ValueError
        One line, for anything else (an empty string, another scheme, a port
        outside 1 to 65535, a path, ...).

    Examples
    --------
    >>> check_dask(" tcp://127.0.0.1:8786 "), check_dask("local"), check_dask(None)
    ('tcp://127.0.0.1:8786', 'local', None)
    """
    if value is None:
        return None
    if type(value).__name__ == "Client" and hasattr(value, "scheduler_info"):
        return value
    if not isinstance(value, str):
        raise ValueError(f"dask must be 'local', an address such as tcp://HOST:PORT or a Client, got {value!r}")
    text = value.strip()
    if text == "local":
        return text
    if text.startswith("inproc://"):  # only a scheduler of this very process can be reached: say so now
        try:
            from distributed.comm.inproc import global_manager

            listening = global_manager.get_listener_for(text.removeprefix("inproc://")) is not None
        except (ImportError, ValueError, IndexError):
            listening = False
        if not listening:
            raise ValueError(f"no in-process Dask scheduler at {value!r} (inproc:// only reaches one of this process)")
        return text
    match = _ADDRESS.match(text)
    if not match or not 1 <= int(match.group(1)) <= 65535:
        raise ValueError(f"bad Dask address {value!r}: {_USAGE}")
    return text


def dask_from_env() -> Any:
    """The Dask target in :data:`DASK_ENV` (None if unset or empty), checked."""
    value = os.environ.get(DASK_ENV, "").strip()
    if not value:
        return None
    try:
        return check_dask(value)
    except ValueError as exc:
        raise ValueError(f"environment variable {DASK_ENV}: {exc}") from None


def _close_all() -> None:
    for client in list(_CLIENTS.values()):
        cluster = client.cluster if getattr(client, "_iwm_owns_cluster", False) else None
        with contextlib.suppress(Exception):
            client.close()
        if cluster is not None:
            with contextlib.suppress(Exception):
                cluster.close()
    _CLIENTS.clear()


def dask_client(target: Any):
    """A ``distributed.Client`` for ``target`` (see :func:`check_dask`), created once per process.

    ``"local"`` starts a ``LocalCluster`` of one single-threaded worker
    process per CPU (no dashboard), closed when the process exits.

    Parameters
    ----------
    target : str or distributed.Client
        ``"local"``, a scheduler address, or a client (returned as it is);
        checked by :func:`check_dask`.

    Returns
    -------
    distributed.Client
        The process's client of that scheduler (reused while running).

    Raises
    ------
    OSError
        If the scheduler cannot be reached within :data:`CONNECT_TIMEOUT_S`.
    """
    target = check_dask(target)
    if not isinstance(target, str):
        return target
    client = _CLIENTS.get(target)
    if client is not None and client.status == "running":
        return client
    from distributed import Client, LocalCluster

    if target == "local":
        cluster = LocalCluster(
            n_workers=os.cpu_count() or 1, threads_per_worker=1, processes=True, dashboard_address=None
        )
        client = Client(cluster, set_as_default=False)
        client._iwm_owns_cluster = True  # type: ignore[attr-defined]  # our mark: close the cluster we made
    else:
        try:
            client = Client(target, timeout=CONNECT_TIMEOUT_S, set_as_default=False)
        except (OSError, TimeoutError) as exc:
            raise OSError(f"cannot reach the Dask scheduler at {target} ({exc})") from None
    if not _CLIENTS:
        atexit.register(_close_all)
    _CLIENTS[target] = client
    return client


@contextlib.contextmanager
def dask_backend(target: Any) -> Iterator[None]:
    """Within this context joblib's ``Parallel`` runs on the Dask cluster of ``target``."""
    from joblib import parallel_config

    client = dask_client(target)
    with parallel_config(backend="dask", client=client, wait_for_workers_timeout=CONNECT_TIMEOUT_S):
        yield
