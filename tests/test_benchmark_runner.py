"""The benchmark on Dask: a 2-worker LocalCluster, the same results with 1 worker, resuming, the
output checks, a real `dask scheduler` + `dask worker` reached through --scheduler, and a worker
killed mid-episode.

Episodes are capped at a few simulated seconds (max_duration) so that the file costs well under
two minutes; what is checked is the machinery (the same rows whatever the workers, nothing redone),
not the robot's success, which the full benchmark measures.
"""

import contextlib
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from dgg_drake.benchmark.episodes import generate_episode
from dgg_drake.benchmark.runner import FAILURES_DIR, prepare_output, read_rows, run_benchmark
from dgg_drake.cli import main
from dgg_drake.scenario import LoadScenario

SEED = 3
EPISODES = 6
MAX_DURATION = 1.0  # simulated seconds per test episode
KINDS = ("pick", "move")  # the kinds whose first plan is quick
TIMING_COLUMNS = {
    "wall_time_s",
    "sim_wall_time_s",
    "real_time_factor",
    "planning_ms_max",
    "planning_ms_total",
    "dgg_ms_max",
    "worker",
    "reaction_s_max",
}


def _results(rows, ignore=()):
    """Rows without what depends on timing or on which worker ran them (nor the columns `ignore`)."""
    return {r["index"]: {k: v for k, v in r.items() if k not in TIMING_COLUMNS and k not in ignore} for r in rows}


@pytest.fixture(scope="module")
def two_worker_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("bench") / "two"
    summary = run_benchmark(out, EPISODES, SEED, workers=2, max_duration=MAX_DURATION, kinds=KINDS, progress=False)
    return out, summary


def test_a_two_worker_run_writes_one_row_per_episode_and_the_summaries(two_worker_run):
    out, summary = two_worker_run
    rows = read_rows(out)
    assert sorted(r["index"] for r in rows) == list(range(EPISODES))
    assert len({r["worker"] for r in rows}) == 2  # both workers ran episodes
    assert all(r["error"] is None for r in rows), [r["error"] for r in rows]
    assert all(r["sim_time_s"] == pytest.approx(MAX_DURATION) for r in rows)
    assert {r["kind"] for r in rows} <= set(KINDS)
    assert summary["episodes_in_run"] == EPISODES and summary["errors"] == 0
    assert json.loads((out / "summary.json").read_text()) == json.loads(json.dumps(summary))
    assert (out / "summary.md").read_text().startswith(f"# Benchmark: seed {SEED}, {EPISODES} of {EPISODES}")


def test_a_failed_episode_is_written_as_a_scenario_that_reproduces_it(two_worker_run):
    out, _ = two_worker_run
    rows = read_rows(out)
    failed = [r for r in rows if not r["success"]]
    assert failed  # 1 simulated second is too short for the tasks
    assert sorted(p.stem for p in (out / FAILURES_DIR).glob("*.yaml")) == sorted(r["name"] for r in failed)
    for row in failed:
        scenario = LoadScenario(filename=out / FAILURES_DIR / f"{row['name']}.yaml")
        assert scenario == generate_episode(SEED, row["index"], MAX_DURATION, KINDS).scenario


def test_one_worker_gives_the_same_results_as_two(two_worker_run, tmp_path):
    out, _ = two_worker_run
    run_benchmark(
        tmp_path / "one",
        EPISODES,
        SEED,
        workers=1,
        max_duration=MAX_DURATION,
        kinds=KINDS,
        progress=False,
    )
    assert _results(read_rows(tmp_path / "one")) == _results(read_rows(out))


def test_a_resumed_run_does_not_redo_finished_episodes(two_worker_run, tmp_path):
    out, _ = two_worker_run
    resumed = tmp_path / "resumed"
    shutil.copytree(out, resumed)
    before = {r["index"]: r for r in read_rows(resumed)}
    summary = run_benchmark(
        resumed,
        EPISODES + 1,
        SEED,
        workers=1,
        max_duration=MAX_DURATION,
        kinds=KINDS,
        progress=False,
    )
    after = {r["index"]: r for r in read_rows(resumed)}
    assert sorted(after) == list(range(EPISODES + 1))
    for index, row in before.items():  # the same worker and wall time: not run again
        assert after[index] == row
    assert summary["episodes_in_run"] == EPISODES + 1


def test_an_output_folder_of_another_run_is_refused_before_any_work(two_worker_run, capsys):
    out, _ = two_worker_run
    with pytest.raises(ValueError, match="holds a run with seed=3"):
        prepare_output(
            out,
            {
                "seed": 4,
                "grounding_only": False,
                "max_duration": MAX_DURATION,
                "kinds": list(KINDS),
            },
        )
    status = main(
        [
            "benchmark",
            "--episodes",
            "2",
            "--seed",
            "4",
            "--out",
            str(out),
            "--max-duration",
            "1",
            "--kinds",
            ",".join(KINDS),
        ]
    )
    assert status == 2
    assert "holds a run with seed=3" in capsys.readouterr().err
    assert main(["benchmark", "--episodes", "0", "--out", str(out.parent / "x")]) == 2


def test_grounding_only_scores_every_command_without_simulating(tmp_path):
    summary = run_benchmark(tmp_path / "g", 40, SEED, workers=1, grounding_only=True, progress=False)
    rows = read_rows(tmp_path / "g")
    assert len(rows) == 40 and summary["errors"] == 0
    assert all(r["success"] == r["grounding_correct"] for r in rows)
    assert all("sim_time_s" not in r or r["sim_time_s"] is None for r in rows)
    assert summary["grounding"]["commands"] == sum(len(generate_episode(SEED, i).commands) for i in range(40))


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def _dask_cluster(workers: int, **env):
    """A `dask scheduler` and `dask worker --nworkers workers` as subprocesses on localhost (the
    venv's `dask` command, `env` added to their environment); yields the scheduler's address."""
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    dask = [str(Path(sys.executable).with_name("dask"))]
    env = dict(os.environ, DASK_DISTRIBUTED__WORKER__DAEMON="False", **env)
    quiet = dict(stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    scheduler = subprocess.Popen(
        [*dask, "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"], **quiet
    )
    worker = subprocess.Popen(
        [*dask, "worker", address, "--nworkers", str(workers), "--nthreads", "1", "--no-dashboard"]
        + ["--memory-limit", "0"],
        **quiet,
    )
    try:
        from distributed import Client

        with Client(address, timeout="60s") as client:
            client.wait_for_workers(workers, timeout=120)
        yield address
    finally:
        for process in (worker, scheduler):
            process.terminate()
        for process in (worker, scheduler):
            try:
                process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()


def test_two_episodes_run_on_a_real_dask_scheduler_and_worker(two_worker_run, tmp_path):
    with _dask_cluster(1) as address:
        summary = run_benchmark(
            tmp_path / "remote",
            2,
            SEED,
            scheduler=address,
            max_duration=MAX_DURATION,
            kinds=KINDS,
            progress=False,
        )
    rows = read_rows(tmp_path / "remote")
    assert summary["errors"] == 0 and sorted(r["index"] for r in rows) == [0, 1]
    assert all(r["worker"].split(":")[1] != str(os.getpid()) for r in rows)  # ran in the worker
    local = {i: r for i, r in _results(read_rows(two_worker_run[0])).items() if i < 2}
    assert _results(rows) == local


def test_a_worker_killed_mid_episode_loses_only_that_episode_which_runs_again(two_worker_run, tmp_path):
    # The scheduler gives up on a task whose worker died at once (as the LocalCluster's does), so
    # the run's own retry is what brings the episode back.
    from distributed import Client

    with _dask_cluster(2, DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES="0") as address:
        outcome = {}
        run = threading.Thread(
            target=lambda: outcome.update(
                summary=run_benchmark(
                    tmp_path / "killed",
                    3,
                    SEED,
                    scheduler=address,
                    max_duration=MAX_DURATION,
                    kinds=KINDS,
                    progress=False,
                )
            )
        )
        run.start()
        with Client(address, timeout="60s") as client:
            victim = None
            deadline = time.monotonic() + 240
            while victim is None and time.monotonic() < deadline:  # a worker running a first attempt
                running = {w: keys for w, keys in client.processing().items() if any("-a1" in k for k in keys)}
                victim = next(iter(running), None)
                time.sleep(0.2)
            assert victim is not None, "no episode started"
            # The episode running on that worker (the scheduler may queue another there before the kill).
            killed = {int(k.split("-")[-2]) for k in running[victim]}
            os.kill(client.run(os.getpid, workers=[victim])[victim], signal.SIGKILL)
        run.join(timeout=600)
    assert not run.is_alive() and outcome["summary"]["errors"] == 0
    rows = {r["index"]: r for r in read_rows(tmp_path / "killed")}
    assert sorted(rows) == [0, 1, 2]
    assert any(rows[i]["attempts"] == 2 for i in killed)
    assert all(r["attempts"] in (1, 2) and r["error"] is None for r in rows.values())  # queued ones may rerun too
    local = {i: r for i, r in _results(read_rows(two_worker_run[0]), ignore={"attempts"}).items() if i < 3}
    assert _results(rows.values(), ignore={"attempts"}) == local  # the episode ran again, the same


def test_the_local_workers_run_without_dasks_profiler_and_fast_ticks():
    """The settings that kept Dask's own threads off the episodes' core reach the worker processes
    (QUIET_WORKER: they took 8-15% on top of an episode's CPU there)."""
    import dask

    from dgg_drake.benchmark.runner import QUIET_WORKER, _open_client

    client, cluster = _open_client(1, None)
    try:
        client.wait_for_workers(1)
        for key, value in QUIET_WORKER.items():
            assert set(client.run(dask.config.get, key).values()) == {value}, key
    finally:
        client.close()
        cluster.close()
