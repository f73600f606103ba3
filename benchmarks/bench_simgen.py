"""simgen's cost over a bare libsumo run of the same demand, and trajectories per second per core.

    python benchmarks/bench_simgen.py                       # overhead ratio on a built-in 4-arm junction
    python benchmarks/bench_simgen.py --networks networks/  # ... on the library's first intersection
    python benchmarks/bench_simgen.py --networks networks/ --throughput 8   # + paper preset on 8 of them

The ratio compares, on the same network, seed and demand: simgen's whole per-intersection work
(read the map, plan and add the demand, simulate with subscriptions, label, write the shard)
against the same simulation stepped for as long with nothing recorded. Runs alternate and the
fastest of `--repeat` is kept for each, as the machine may be shared.
"""

from __future__ import annotations

import argparse
import tempfile
import time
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

    cfg = preset("paper")
    from dataclasses import replace

    cfg = replace(cfg, max_intersections=n)
    with tempfile.TemporaryDirectory() as tmp:
        summary = run(networks, Path(tmp) / "data", cfg, workers=workers)
    per_core = summary.trajectories / summary.wall_s / workers
    print(f"paper preset on {summary.done} intersections ({len(summary.failed)} failed), {workers} worker(s): "
          f"{summary.trajectories} trajectories, {summary.frames} frames in {summary.wall_s:.1f} s "
          f"-> {per_core:.2f} trajectories/s/core")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--networks", type=Path, help="network library (default: a built-in 4-arm junction)")
    parser.add_argument("--intersection", help="intersection id for the ratio (default: the library's first)")
    parser.add_argument("--trajectories", type=int, default=76, help="per intersection (paper: 5800 / 77)")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--throughput", type=int, default=0, metavar="N",
                        help="also run the paper preset on N library intersections and report trajectories/s/core")
    parser.add_argument("--workers", type=int, default=1)
    args = parser.parse_args()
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
