"""Runs benchmark episodes on Dask and streams their rows to DIR/episodes.parquet.

    run_benchmark(out_dir, episodes, seed, workers=K)              # an embedded LocalCluster
    run_benchmark(out_dir, episodes, seed, scheduler="tcp://h:8786")  # an existing cluster

Only seeds and indices go to the workers (tasks.py); rows come back. The run is resumable: rows
already in DIR/episodes.parquet are not run again, and DIR/run.json records what the folder holds
(seed, mode, duration cap) so that a different run cannot be appended to it. A task whose worker
dies is tried once more and then recorded as an error row; the run goes on.

Every file is written atomically (a temporary file in the same folder, then a rename), so a crash
or a full disk leaves the previous version intact.
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

from dgg_drake.benchmark import tasks
from dgg_drake.benchmark.episodes import check_kinds, generate_episode
from dgg_drake.benchmark.summary import failure_mode, summarise, summary_markdown
from dgg_drake.output_files import atomic_path

EPISODES_FILE = "episodes.parquet"
RUN_FILE = "run.json"
FAILURES_DIR = "failures"
FLUSH_SECONDS = 15.0  # episodes.parquet is rewritten at most this often (and at the end)
FLUSH_SHARE = 0.02  # ... and at most this share of the time: a rewrite costs ~1 s at 80,000 rows
GROUNDING_BATCH = 250  # episodes per Dask task in --grounding-only mode
ATTEMPTS = 2  # a task whose worker died is tried this many times in all
QUIET_WORKER = {
    "distributed.worker.profile.enabled": False,
    "distributed.admin.tick.interval": "1s",
    "distributed.admin.system-monitor.interval": "5s",
}
"""The LocalCluster's worker settings that keep its own threads off the episode's core: Dask's
statistical profiler (a stack sample every 10 ms), the event-loop tick (20 ms) and the system
monitor (0.5 s) took 8-15% on top of an episode's CPU in a worker process (docs/benchmark.md). On
an external cluster, start the workers with the same settings (DASK_DISTRIBUTED__... variables)."""


def write_atomically(path: Path, data: bytes | str) -> None:
    """Writes `data` to `path` through a temporary file in the same folder and a rename
    (output_files.atomic_path)."""
    payload = data.encode("utf-8") if isinstance(data, str) else data
    with atomic_path(path) as temporary:
        with open(temporary, "wb") as f:
            f.write(payload)
            f.flush()
            os.fsync(f.fileno())


def prepare_output(out_dir: str | Path, run_spec: dict) -> Path:
    """Checks (before any work) that `out_dir` can hold this run, and makes it.

    Raises:
        ValueError: the folder's parent is missing, the path is a file, it is not writable, or it
            holds a different run (another seed, mode or duration cap).
    """
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise ValueError(f"--out {out}: is a file; give a folder")
    if not out.resolve().parent.is_dir():
        raise ValueError(f"--out {out}: the folder {out.resolve().parent} does not exist")
    out.mkdir(exist_ok=True)
    (out / FAILURES_DIR).mkdir(exist_ok=True)
    if not os.access(out, os.W_OK):
        raise ValueError(f"--out {out}: the folder is not writable")
    run_file = out / RUN_FILE
    if run_file.exists():
        try:
            previous = json.loads(run_file.read_text(encoding="utf-8"))
        except (OSError, json.JSONDecodeError) as error:
            raise ValueError(f"--out {out}: {RUN_FILE} is unreadable ({error}); use another folder") from None
        previous.setdefault("kinds", list(check_kinds(None)))
        for key in ("seed", "grounding_only", "max_duration", "kinds"):
            if previous.get(key) != run_spec[key]:
                raise ValueError(
                    f"--out {out} holds a run with {key}={previous.get(key)!r}, not "
                    f"{run_spec[key]!r}; use another folder to start a new run"
                )
    else:
        write_atomically(run_file, json.dumps(run_spec, indent=2) + "\n")
    return out


def read_rows(out: Path) -> list[dict]:
    """The rows of DIR/episodes.parquet ([] if there is none)."""
    path = out / EPISODES_FILE
    if not path.exists():
        return []
    import pyarrow.parquet as pq  # noqa: PLC0415

    return pq.read_table(path).to_pylist()


def write_rows(out: Path, rows: list[dict]) -> None:
    """Rewrites DIR/episodes.parquet with `rows` (sorted by index; every row has every column)."""
    import pyarrow as pa  # noqa: PLC0415
    import pyarrow.parquet as pq  # noqa: PLC0415

    columns = list(dict.fromkeys(key for row in rows for key in row))
    ordered = sorted(rows, key=lambda r: r["index"])
    table = pa.Table.from_pylist([{c: row.get(c) for c in columns} for row in ordered])
    sink = pa.BufferOutputStream()
    pq.write_table(table, sink)
    write_atomically(out / EPISODES_FILE, sink.getvalue().to_pybytes())


def _open_client(workers: int | None, scheduler: str | None):
    """A Dask client: on `scheduler` if given, else on a new LocalCluster of `workers` processes
    with one thread each. Returns (client, cluster or None)."""
    import dask  # noqa: PLC0415
    from distributed import Client, LocalCluster  # noqa: PLC0415

    if scheduler is not None:
        try:
            return Client(scheduler, timeout="20s"), None
        except OSError as error:
            raise ValueError(f"--scheduler {scheduler}: cannot connect ({error})") from None
    # A worker that dies while running an episode fails that task at once (no silent scheduler
    # retries); run_benchmark retries it once itself. Workers are not restarted for memory.
    with dask.config.set(
        {"distributed.scheduler.allowed-failures": 0, "distributed.worker.daemon": False, **QUIET_WORKER}
    ):
        cluster = LocalCluster(
            n_workers=workers,
            threads_per_worker=1,
            processes=True,
            dashboard_address=":0",
            memory_limit=0,
        )
    return Client(cluster), cluster


def run_benchmark(
    out_dir: str | Path,
    episodes: int,
    seed: int,
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    grounding_only: bool = False,
    max_duration: float | None = None,
    kinds: tuple[str, ...] | None = None,
    progress: bool = True,
) -> dict:
    """Runs episodes 0 .. episodes-1 of run `seed` (those not already in `out_dir`) and writes
    episodes.parquet, failures/<name>.yaml, summary.json and summary.md there.

    Args:
        out_dir: The output folder (made if missing; its parent must exist).
        episodes: How many episodes the run has (>= 1).
        seed: The run's seed (>= 0).
        workers: LocalCluster worker processes (default: the machine's cores).
        scheduler: Address of an existing Dask scheduler (then `workers` is not used).
        grounding_only: Ground every command without simulating.
        max_duration: Cap on each episode's simulated time [s] (quick checks).
        kinds: Only episodes of these kinds (episodes.KINDS); None for all.
        progress: Show a progress bar.

    Returns:
        The summary (the dict written to summary.json).
    """
    if episodes < 1:
        raise ValueError(f"--episodes must be >= 1, got {episodes}")
    if seed < 0:
        raise ValueError(f"--seed must be >= 0, got {seed}")
    if workers is not None and workers < 1:
        raise ValueError(f"--workers must be >= 1, got {workers}")
    if max_duration is not None and not max_duration > 0:
        raise ValueError(f"--max-duration must be > 0 s, got {max_duration}")
    kinds = check_kinds(kinds)
    spec = {
        "seed": seed,
        "grounding_only": grounding_only,
        "max_duration": max_duration,
        "kinds": list(kinds),
    }
    out = prepare_output(out_dir, spec)
    rows = {row["index"]: row for row in read_rows(out)}
    todo = [i for i in range(episodes) if i not in rows]
    if todo:
        client, cluster = _open_client(workers or os.cpu_count() or 1, scheduler)
        try:
            _run_tasks(client, out, rows, todo, (seed, max_duration, kinds), grounding_only, progress)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    selected = [rows[i] for i in range(episodes) if i in rows]
    summary = summarise(selected, spec | {"episodes": episodes})
    write_atomically(out / "summary.json", json.dumps(summary, indent=2) + "\n")
    write_atomically(out / "summary.md", summary_markdown(summary))
    return summary


def _run_tasks(
    client,
    out: Path,
    rows: dict,
    todo: list[int],
    episode_spec: tuple,
    grounding_only: bool,
    progress: bool,
) -> None:
    """Submits the episodes `todo`, retries a task whose worker died once, and records the rows;
    episode_spec = (seed, max_duration, kinds)."""
    from distributed import as_completed  # noqa: PLC0415
    from tqdm import tqdm  # noqa: PLC0415

    seed, max_duration, kinds = episode_spec
    if grounding_only:
        batches = [todo[i : i + GROUNDING_BATCH] for i in range(0, len(todo), GROUNDING_BATCH)]
        submit = {tuple(b): (tasks.ground_episodes, seed, list(b), max_duration, kinds) for b in batches}
    else:
        submit = {(i,): (tasks.run_episode, seed, i, max_duration, kinds) for i in todo}
    futures = {}
    for key, (function, *args) in submit.items():
        future = client.submit(function, *args, pure=False, key=f"{function.__name__}-{seed}-{key[0]}-a1")
        futures[future] = (key, 1)
    bar = tqdm(total=len(todo), desc="episodes", unit="ep", disable=not progress, smoothing=0.05)
    next_flush = time.monotonic() + FLUSH_SECONDS
    pending = as_completed(list(futures))
    try:
        for future in pending:
            key, attempt = futures.pop(future)
            if future.status == "finished":
                result = future.result()
                new = result if isinstance(result, list) else [result]
            elif attempt < ATTEMPTS:  # the worker died (or the task could not run): once more
                function, *args = submit[key]
                retry = client.submit(
                    function,
                    *args,
                    pure=False,
                    key=f"{function.__name__}-{seed}-{key[0]}-a{attempt + 1}",
                )
                futures[retry] = (key, attempt + 1)
                pending.add(retry)
                continue
            else:
                error = tasks.error_text(future.exception())
                new = [_lost_row(episode_spec, i, f"worker lost {ATTEMPTS} times: {error}") for i in key]
            for row in new:
                row["attempts"] = attempt
                _record(out, rows, row)
            bar.update(len(new))
            if time.monotonic() > next_flush:
                started = time.monotonic()
                write_rows(out, list(rows.values()))
                spent = time.monotonic() - started
                next_flush = time.monotonic() + max(FLUSH_SECONDS, spent / FLUSH_SHARE)
    finally:
        bar.close()
        if rows:
            write_rows(out, list(rows.values()))


def _lost_row(episode_spec: tuple, index: int, error: str) -> dict:
    """The row of an episode whose task never finished (with its scenario, to reproduce it)."""
    seed, max_duration, kinds = episode_spec
    episode = generate_episode(seed, index, max_duration, kinds)
    return {
        **tasks.episode_columns(episode),
        "success": False,
        "error": error,
        "failure_yaml": episode.scenario_yaml,
    }


def _record(out: Path, rows: dict, row: dict) -> None:
    """Keeps a finished row; a failed episode's scenario goes to failures/<name>.yaml."""
    yaml_text = row.pop("failure_yaml", None)
    row["failure_mode"] = failure_mode(row)
    if yaml_text is not None and row.get("name"):
        write_atomically(out / FAILURES_DIR / f"{row['name']}.yaml", yaml_text)
    rows[row["index"]] = row
