"""Studies on Dask: an in-process LocalCluster, and a real scheduler with two workers on 127.0.0.1."""

import contextlib
import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from iwmlib.cli import main
from iwmlib.studies import load_study, run_study
from iwmlib.studies.cluster import DASK_ENV, check_dask

distributed = pytest.importorskip("distributed")

LAYOUTS = ("I-1", "III-3")
BIN = Path(sys.executable).parent


def _strip(records):
    """Records without the wall times (which differ between runs)."""
    return [{k: v for k, v in rec.items() if k != "wall_time_s"} for rec in records]


def test_local_cluster_records_equal_joblib_records(tmp_path):
    joblib_records = run_study("strut", "quick", layouts=LAYOUTS, n_jobs=2, results_dir=tmp_path / "joblib")
    with (
        distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None) as cluster,
        distributed.Client(cluster) as client,
    ):
        with distributed.get_task_stream(client) as stream:
            records = run_study("strut", "quick", layouts=LAYOUTS, dask=client, results_dir=tmp_path / "dask")
        assert len(stream.data) >= len(records)  # every optimisation ran on the cluster
    assert _strip(records) == _strip(joblib_records)
    cache = sorted(p.name for p in (tmp_path / "dask" / "cache").glob("*.json"))  # written by this process
    assert cache == sorted(p.name for p in (tmp_path / "joblib" / "cache").glob("*.json")) and cache


@pytest.mark.parametrize(
    "value",
    ["", "local ", "tcp://", "tcp://127.0.0.1", "tcp://127.0.0.1:0", "tcp://127.0.0.1:70000", "http://h:1", "/tmp/x"],
)
def test_bad_dask_values_are_one_line_usage_errors(value, tmp_path, capsys):
    if value == "local ":  # surrounding blanks are allowed
        assert check_dask(value) == "local"
        return
    assert main(["optimise", "strut", "--dask", value, "--results-dir", str(tmp_path), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("iwm: error:") and err.count("\n") == 1 and "Dask" in err
    assert main(["reproduce", "--dask", value, "--no-build", "--only", "bushes"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("iwm: error:") and err.count("\n") == 1


def test_bad_dask_environment_variable(tmp_path, monkeypatch):
    monkeypatch.setenv(DASK_ENV, "tcp://nowhere")
    with pytest.raises(ValueError, match=DASK_ENV):
        run_study("strut", "quick", layouts=LAYOUTS, results_dir=tmp_path)


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_for_workers(address: str, count: int, timeout: float) -> None:
    deadline = time.monotonic() + timeout
    with distributed.Client(address, timeout=timeout) as client:
        while len(client.scheduler_info()["workers"]) < count:
            if time.monotonic() > deadline:
                raise AssertionError(f"{count} Dask workers did not join within {timeout} s")
            time.sleep(0.2)


@pytest.mark.slow
def test_cli_optimise_on_a_real_scheduler_with_two_workers(tmp_path, capsys):
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    env = {**os.environ, "DASK_DISTRIBUTED__WORKER__DAEMON": "False"}
    env.pop(DASK_ENV, None)
    logs = tmp_path / "logs"
    logs.mkdir()
    procs: list[subprocess.Popen] = []

    def start(name, *args):
        log = open(logs / f"{name}.log", "w")  # noqa: SIM115 (closed with the process below)
        procs.append(subprocess.Popen([str(BIN / "dask"), *args], stdout=log, stderr=subprocess.STDOUT, env=env))
        log.close()

    try:
        start("scheduler", "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard")
        for i in range(2):
            start(
                f"worker{i}",
                "worker",
                address,
                "--host",
                "127.0.0.1",
                "--nthreads",
                "1",
                "--nworkers",
                "1",
                "--no-dashboard",
                "--local-directory",
                str(tmp_path / f"worker{i}"),
            )
        _wait_for_workers(address, 2, timeout=60.0)
        results = tmp_path / "results"
        argv = ["optimise", "strut", "--dask", address, "--results-dir", str(results), "--no-progress"]
        assert main(argv) == 0
        out = capsys.readouterr().out
        assert out.startswith("study strut (quick profile, method fast):")
        records = load_study("strut", "quick", results_dir=results)
        assert records and all(rec["feasible"] for rec in records)
        assert len(list((results / "cache").glob("*.json"))) == len(records)  # written by this process
        assert main(argv) == 0  # a rerun reads the cache
    finally:
        for proc in reversed(procs):  # workers first, the scheduler last
            proc.terminate()
        for proc in reversed(procs):
            try:
                proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait(timeout=10)
        with contextlib.suppress(Exception):
            from iwmlib.studies import cluster

            cluster._close_all()
