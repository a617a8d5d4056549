"""How the benchmark scales on Dask: episodes per minute with 1 and 2 LocalCluster workers, and the
time Dask adds to an episode.

    python benchmarks/bench_scale.py                          # 6 episodes, each capped at 4 s
    python benchmarks/bench_scale.py --episodes 8 --max-duration 0   # full-length episodes

Three measurements of the same episodes (seed, indices), in one process, side by side:
  1. in process: tasks.run_episode called one after the other (the grounding model loaded first);
  2. on a 1-worker LocalCluster, and 3. on a 2-worker one, all episodes submitted together and
     timed until the last row is back.
Every process (this one, each worker) first loads the grounding model and runs one short episode
of another seed, untimed.
Dask's overhead per episode is (2) minus (1), per episode, as a share of (1); and, separately, the
round trip of an empty task on the 1-worker cluster (200 of them, one at a time). The same overhead
in CPU time, which the machine's load changes much less than wall time: what the worker process's
other threads (Dask's event loop, profiler, monitors) used next to its task thread while it ran the
episodes, and the worker process's CPU against this process's for (1) (under heavy load, CPU times
of the same episode still vary by 20-40%: cache and core sharing).
This process runs with one BLAS/OpenMP thread, as Dask's nanny gives its workers
(distributed.nanny.pre-spawn-environ); with the default threads the in-process episodes took
2.4-3.9x as long on the shared machine, which made Dask look faster than no Dask.
Timings depend on what else runs on the machine: the script prints the load average with them.
Nothing is asserted.
"""

from __future__ import annotations

import os

for _variable in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")  # before numpy is imported; as the Dask workers have it

import argparse  # noqa: E402
import time  # noqa: E402

from dgg_drake.benchmark import tasks  # noqa: E402
from dgg_drake.benchmark.runner import _open_client  # noqa: E402


def _noop(x):
    return x


def _episodes_cpu(seed: int, indices, max_duration, kinds) -> tuple[float, float]:
    """CPU time [s] of this whole process (every thread) and of the calling thread while it runs the
    episodes one by one."""
    started, thread_started = time.process_time(), time.thread_time()
    for i in indices:
        tasks.run_episode(seed, i, max_duration, kinds)
    return time.process_time() - started, time.thread_time() - thread_started


def _warm_up(seed: int, max_duration, kinds) -> None:
    """Loads the grounding model and runs one short episode of another seed (untimed), so that
    the timed episodes find the imports and caches of a process that has run an episode."""
    tasks._grounder()
    tasks.run_episode(seed + 1, 0, min(max_duration or 1.0, 1.0), kinds)


def _on_cluster(workers: int, seed: int, indices, max_duration, kinds) -> tuple[float, float | None, tuple | None]:
    """(seconds for the episodes after the warm-up, empty-task round trip [ms] or None, the worker
    process's and its task thread's CPU time for the episodes [s] or None); the last two on a 1-worker
    cluster only."""
    client, cluster = _open_client(workers, None)
    try:
        client.wait_for_workers(workers)
        client.run(_warm_up, seed, max_duration, kinds)  # on every worker
        round_trip = cpu = None
        if workers == 1:
            cpu = client.submit(_episodes_cpu, seed, indices, max_duration, kinds, pure=False).result()
            client.submit(_noop, 0, pure=False).result()
            started = time.perf_counter()
            for i in range(200):
                client.submit(_noop, i, pure=False).result()
            round_trip = (time.perf_counter() - started) / 200 * 1e3
        started = time.perf_counter()
        futures = [client.submit(tasks.run_episode, seed, i, max_duration, kinds, pure=False) for i in indices]
        rows = client.gather(futures)
        elapsed = time.perf_counter() - started
        errors = [r["error"] for r in rows if r.get("error")]
        if errors:
            print(f"  ({len(errors)} episodes ended in an error: {errors[0]})")
        return elapsed, round_trip, cpu
    finally:
        client.close()
        cluster.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--episodes", type=int, default=6)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--max-duration", type=float, default=4.0, help="cap per episode [s]; 0 for none")
    parser.add_argument("--kinds", default=None, help="comma-separated episode kinds (default: all)")
    args = parser.parse_args()
    max_duration = args.max_duration or None
    kinds = tuple(args.kinds.split(",")) if args.kinds else None
    indices = list(range(args.episodes))
    print(
        f"{args.episodes} episodes of seed {args.seed}, capped at {max_duration} s; "
        f"{os.cpu_count()} cores; load average before: {os.getloadavg()[0]:.1f}"
    )

    _warm_up(args.seed, max_duration, kinds)
    started, cpu_started = time.perf_counter(), time.process_time()
    for i in indices:
        tasks.run_episode(args.seed, i, max_duration, kinds)
    direct = time.perf_counter() - started
    direct_cpu = time.process_time() - cpu_started
    print(
        f"in process:  {direct:7.1f} s  {60 * args.episodes / direct:6.2f} episodes/min  "
        f"({direct / args.episodes:.2f} s per episode)  load {os.getloadavg()[0]:.1f}"
    )

    one, round_trip, worker_cpu = _on_cluster(1, args.seed, indices, max_duration, kinds)
    print(f"1 worker:    {one:7.1f} s  {60 * args.episodes / one:6.2f} episodes/min  load {os.getloadavg()[0]:.1f}")
    two, _, _ = _on_cluster(2, args.seed, indices, max_duration, kinds)
    print(f"2 workers:   {two:7.1f} s  {60 * args.episodes / two:6.2f} episodes/min  load {os.getloadavg()[0]:.1f}")
    print(f"speed-up 2 vs 1 workers: {one / two:.2f}x (goal >= 1.8x)")
    overhead = (one - direct) / args.episodes
    print(
        f"Dask overhead per episode: {overhead:+.3f} s = {100 * overhead / (direct / args.episodes):+.1f}% of an "
        f"episode (goal < 5%); an empty task's round trip: {round_trip:.1f} ms = "
        f"{100 * round_trip / 1e3 / (direct / args.episodes):.3f}% of an episode"
    )
    worker_process, worker_thread = worker_cpu
    print(
        f"CPU for the episodes: {direct_cpu:.2f} s in process; {worker_process:.2f} s in the worker process, "
        f"{worker_thread:.2f} s of it the task's thread: Dask's own threads add "
        f"{100 * (worker_process - worker_thread) / worker_thread:+.1f}% (goal < 5%); the whole worker process "
        f"{100 * (worker_process - direct_cpu) / direct_cpu:+.1f}% on this process"
    )


if __name__ == "__main__":
    main()
