"""simgen's cost over a bare libsumo run of the same demand, trajectories per second per core, and
the Ray backend's against local workers.

    python benchmarks/bench_simgen.py                       # overhead ratio on a built-in 4-arm junction
    python benchmarks/bench_simgen.py --networks networks/  # ... on the library's first intersection
    python benchmarks/bench_simgen.py --networks networks/ --throughput 8   # + paper preset on 8 of them
    python benchmarks/bench_simgen.py --networks networks/ --backends       # local vs Ray, 1 and 2 workers

The ratio compares, on the same network, seed and demand: simgen's whole per-intersection work
(read the map, plan and add the demand, simulate with subscriptions, label, write the shard)
against the same simulation stepped for as long with nothing recorded. Runs alternate and the
fastest of `--repeat` is kept for each, as the machine may be shared.

`--backends` runs `simgen run` on `--preset` (default small) with local worker processes and as Ray
tasks, at 1 and 2 workers, and gives trajectories per second and the ratio Ray / local. Ray runs
against a cluster already up (`ray start --head --num-cpus W`, started here for each W and not
timed), as a cluster is used: each run connects as a new job, ships the networks, starts its
workers and sends every shard back, all of that timed. Once per W it also times a run that starts
its own local cluster (`--backend ray` without an address). Every Ray run's files are checked to be
the local run's bytes.
"""

from __future__ import annotations

import argparse
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
from contextlib import contextmanager
from dataclasses import replace
from pathlib import Path

import numpy as np

from netgen.sumo_tools import run_netconvert
from simgen.config import preset
from simgen.generate import generate_intersection, plan_in_session
from simgen.library import IntersectionJob, read_library, stable_seed
from simgen.simulate import add_demand, bare_run, fix_traffic_lights, sumo_session


def builtin_net(folder: Path) -> Path:
    """A signalised 4-arm junction, two lanes each way, 150 m arms (plain XML through netconvert)."""
    arms = [("E", 150, 0), ("N", 0, 150), ("W", -150, 0), ("S", 0, -150)]
    nodes = ['<node id="C" x="0" y="0" type="traffic_light"/>'] + [
        f'<node id="{a}" x="{x}" y="{y}" type="dead_end"/>' for a, x, y in arms]
    edges = [f'<edge id="{a}2C" from="{a}" to="C" numLanes="2" speed="13.9"/><edge id="C2{a}" from="C" to="{a}" '
             f'numLanes="2" speed="13.9"/>' for a, _, _ in arms]
    (folder / "b.nod.xml").write_text("<nodes>" + "".join(nodes) + "</nodes>")
    (folder / "b.edg.xml").write_text("<edges>" + "".join(edges) + "</edges>")
    net = folder / "b.net.xml"
    run_netconvert(["-n", str(folder / "b.nod.xml"), "-e", str(folder / "b.edg.xml"), "-o", str(net),
                    "--no-warnings"], net)
    return net


def time_simgen(job: IntersectionJob, cfg, target: int, out: Path) -> tuple[float, float, dict]:
    t0, c0 = time.perf_counter(), time.process_time()
    result = generate_intersection(job, cfg, target, out)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    if result.error:
        raise SystemExit(f"bench_simgen: simgen failed on {job.intersection_id}: {result.error}")
    return wall, cpu, result.info


def time_bare(job: IntersectionJob, cfg, target: int, steps: int) -> tuple[float, float]:
    """The same demand (same seed, same plan) stepped `steps` times with nothing subscribed."""
    from netgen.sumo_net import read_intersection

    intersection = read_intersection(job.net_path, job.junction_id, intersection_id=job.intersection_id,
                                     include_uturns=cfg.include_uturns)
    seed = stable_seed(cfg.seed, job.intersection_id)
    t0, c0 = time.perf_counter(), time.process_time()
    with sumo_session(job.net_path, seed, cfg) as sumo:
        fix_traffic_lights(sumo)
        plans, _ = plan_in_session(sumo, intersection, cfg, target, np.random.default_rng(seed))
        add_demand(sumo, plans)
        bare_run(sumo, steps)
    return time.perf_counter() - t0, time.process_time() - c0


def overhead(job: IntersectionJob, target: int, repeat: int) -> None:
    cfg = preset("paper")
    runs: dict[str, list[tuple[float, float]]] = {"simgen": [], "bare": []}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(repeat):
            wall, cpu, info = time_simgen(job, cfg, target, Path(tmp))
            runs["simgen"].append((wall, cpu))
            steps = int(round(info["sim_time_s"] / cfg.step_length_s))
            runs["bare"].append(time_bare(job, cfg, target, steps))
    best = {k: (min(w for w, _ in v), min(c for _, c in v)) for k, v in runs.items()}
    print(f"intersection {job.intersection_id}: {info['trajectories']} trajectories, {info['frames']} frames, "
          f"{info['sim_time_s']:.1f} s simulated ({steps} steps), {info['vehicles_planned']} vehicles planned")
    for k, v in runs.items():
        print(f"{k:7s}: wall {best[k][0]:.3f} s, cpu {best[k][1]:.3f} s  (best of {repeat}; wall runs: "
              f"{', '.join(f'{w:.3f}' for w, _ in v)})")
    print(f"ratio  : {best['simgen'][0] / best['bare'][0]:.2f} wall, {best['simgen'][1] / best['bare'][1]:.2f} cpu "
          f"(target <= 1.5)")
    print(f"one core: {info['trajectories'] / best['simgen'][0]:.1f} trajectories/s on this intersection")


def throughput(networks: Path, n: int, workers: int) -> None:
    from simgen.run import run

    cfg = replace(preset("paper"), max_intersections=n)
    with tempfile.TemporaryDirectory() as tmp:
        summary = run(networks, Path(tmp) / "data", cfg, workers=workers)
    per_core = summary.trajectories / summary.wall_s / workers
    print(f"paper preset on {summary.done} intersections ({len(summary.failed)} failed), {workers} worker(s): "
          f"{summary.trajectories} trajectories, {summary.frames} frames in {summary.wall_s:.1f} s "
          f"-> {per_core:.2f} trajectories/s/core")


def _files(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


@contextmanager
def ray_head(cpus: int):
    """`ray start --head --num-cpus CPUS --block` on a free port, its address; stopped at the end."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    with tempfile.NamedTemporaryFile("w+", suffix=".log") as log:
        proc = subprocess.Popen([str(Path(sys.executable).with_name("ray")), "start", "--head", f"--port={port}",
                                 f"--num-cpus={cpus}", "--include-dashboard=false", "--disable-usage-stats",
                                 "--block"], stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        try:
            deadline = time.monotonic() + 120
            while "Ray runtime started" not in Path(log.name).read_text():
                if proc.poll() is not None or time.monotonic() > deadline:
                    raise SystemExit(f"bench_simgen: ray start failed:\n{Path(log.name).read_text()}")
                time.sleep(0.2)
            yield f"127.0.0.1:{port}"
        finally:
            proc.terminate()
            try:
                proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)


def backends(networks: Path, preset_name: str, n_intersections: int, repeat: int) -> None:
    from simgen.ray_backend import RayOptions
    from simgen.run import run

    cfg = preset(preset_name)
    if n_intersections:
        cfg = replace(cfg, max_intersections=n_intersections)
    print(f"simgen run --preset {preset_name}{f' --max-intersections {n_intersections}' if n_intersections else ''}"
          f" on {networks}, best of {repeat} (runs alternate); load average before: "
          f"{', '.join(f'{x:.2f}' for x in os.getloadavg())}")
    best: dict[tuple[str, int], float] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for w in (1, 2):
            walls: dict[str, list[float]] = {"local": [], "ray": []}
            with ray_head(w) as address:
                for k in range(repeat):
                    local = run(networks, Path(tmp) / f"local{w}_{k}", cfg, workers=w)
                    walls["local"].append(local.wall_s)
                    on_ray = run(networks, Path(tmp) / f"ray{w}_{k}", cfg, workers=w, ray=RayOptions(address))
                    walls["ray"].append(on_ray.wall_s)
                    same = _files(Path(tmp) / f"local{w}_{k}") == _files(Path(tmp) / f"ray{w}_{k}")
                    if not same or local.failed or on_ray.failed:
                        raise SystemExit(f"bench_simgen: Ray and local runs differ (same bytes: {same}; failed: "
                                         f"{local.failed or on_ray.failed})")
            cold = run(networks, Path(tmp) / f"cold{w}", cfg, workers=w, ray=RayOptions())
            trajectories = local.trajectories
            for name, v in walls.items():
                best[(name, w)] = min(v)
                print(f"{name:5s} {w} worker(s): {trajectories / min(v):6.2f} trajectories/s  (wall {min(v):.1f} s "
                      f"best; runs {', '.join(f'{x:.1f}' for x in v)})")
            print(f"ray   {w} worker(s), starting its own local cluster: {cold.trajectories / cold.wall_s:6.2f} "
                  f"trajectories/s (wall {cold.wall_s:.1f} s, one run)")
            print(f"ratio {w} worker(s): Ray / local throughput {best[('local', w)] / best[('ray', w)]:.3f} "
                  f"(overhead {best[('ray', w)] / best[('local', w)] - 1:+.1%}{'; target <= +10%' if w == 2 else ''})"
                  f"; same bytes: yes")
    print(f"load average after: {', '.join(f'{x:.2f}' for x in os.getloadavg())}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--networks", type=Path, help="network library (default: a built-in 4-arm junction)")
    parser.add_argument("--intersection", help="intersection id for the ratio (default: the library's first)")
    parser.add_argument("--trajectories", type=int, default=76, help="per intersection (paper: 5800 / 77)")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--throughput", type=int, default=0, metavar="N",
                        help="also run the paper preset on N library intersections and report trajectories/s/core")
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument("--backends", action="store_true",
                        help="only compare local workers and Ray tasks at 1 and 2 workers on --preset "
                        "(needs --networks)")
    parser.add_argument("--preset", default="small", help="preset of --backends")
    parser.add_argument("--max-intersections", type=int, default=0, help="for --backends: instead of the preset's")
    args = parser.parse_args()
    if args.backends:
        if args.networks is None:
            raise SystemExit("bench_simgen: --backends needs --networks")
        backends(args.networks, args.preset, args.max_intersections, args.repeat)
        return
    with tempfile.TemporaryDirectory() as tmp:
        if args.networks is None:
            job = IntersectionJob("builtin_4arm", builtin_net(Path(tmp)), "C", "train")
        else:
            jobs = read_library(args.networks)
            job = next((j for j in jobs if j.intersection_id == args.intersection), jobs[0])
        overhead(job, args.trajectories, args.repeat)
    if args.throughput:
        if args.networks is None:
            raise SystemExit("bench_simgen: --throughput needs --networks")
        throughput(args.networks, args.throughput, args.workers)


if __name__ == "__main__":
    main()
