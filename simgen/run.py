"""`simgen run`: every intersection of the library, in parallel processes, resumable, summarised.

Each intersection is one task with its own seed (from the run seed and its id), so the files do
not depend on the number of workers or the order tasks finish in. Shards appear atomically; the
manifest is rewritten after each one, so a killed run resumes where it stopped.
"""

from __future__ import annotations

import dataclasses
import json
import multiprocessing
import sys
import time
from collections import Counter
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass
from pathlib import Path

from tqdm import tqdm

from netgen.errors import InputError
from simgen.config import VEHICLE_CLASSES, RunConfig
from simgen.dataset import Manifest, read_manifest, shard_path, write_manifest
from simgen.generate import IntersectionResult, generate_intersection
from simgen.library import IntersectionJob, read_library, select

GENERATOR = "simgen"


def generator_version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("openset-intersection-intent")
    except PackageNotFoundError:
        return "0.1.0"


@dataclass(frozen=True)
class RunSummary:
    done: int
    resumed: int
    failed: dict[str, str]
    trajectories: int
    frames: int
    wall_s: float

    @property
    def ok(self) -> bool:
        return not self.failed


def manifest_config(cfg: RunConfig, networks_dir: Path) -> dict:
    """The full configuration as the manifest keeps it (JSON types, so a re-read compares equal)."""
    data = {"run": cfg.to_dict(), "vehicle_classes": [dataclasses.asdict(c) for c in VEHICLE_CLASSES],
            "networks": str(networks_dir)}
    return json.loads(json.dumps(data))


def targets(jobs: list[IntersectionJob], cfg: RunConfig) -> dict[str, int]:
    """Trajectories wanted per intersection: each split's total spread evenly over its intersections."""
    per_split = Counter(j.split for j in jobs)
    return {j.intersection_id: cfg.target_for(j.split, per_split[j.split]) for j in jobs}


def _open_manifest(out_dir: Path, cfg: RunConfig, config: dict) -> Manifest:
    from simgen.simulate import sumo_version

    if (out_dir / "manifest.json").is_file():
        manifest = read_manifest(out_dir)
        if manifest.generator != GENERATOR or manifest.config != config:
            old = manifest.config.get("run", {}) if isinstance(manifest.config, dict) else {}
            diff = sorted(k for k in set(old) | set(config["run"]) if old.get(k) != config["run"].get(k))
            if manifest.config.get("networks") != config["networks"]:
                diff.append("networks")
            raise InputError(f"{out_dir}: holds a dataset made with another configuration "
                             f"(differs in {', '.join(diff) or 'generator'}); choose another --out")
        return manifest
    return Manifest(generator=GENERATOR, generator_version=generator_version(), config=config,
                    seed=cfg.seed, step_length_s=cfg.step_length_s, sumo_version=sumo_version())


def run(networks_dir: Path, out_dir: Path, cfg: RunConfig, workers: int = 1) -> RunSummary:
    """Generate (or finish generating) the dataset; failed intersections are reported, not raised."""
    t0 = time.perf_counter()
    networks_dir, out_dir = Path(networks_dir), Path(out_dir)
    jobs = select(read_library(networks_dir), cfg.max_intersections)
    wanted = targets(jobs, cfg)
    config = manifest_config(cfg, networks_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise InputError(f"{out_dir}: exists and is not a folder")
    manifest = _open_manifest(out_dir, cfg, config)
    out_dir.mkdir(parents=True, exist_ok=True)
    _remove_stale_temporaries(out_dir)
    finished = {i for i in manifest.intersections if shard_path(out_dir, i).is_file()}
    todo = [j for j in jobs if j.intersection_id not in finished]
    write_manifest(out_dir, manifest)
    failed: dict[str, str] = {}
    bar = tqdm(total=len(jobs), initial=len(jobs) - len(todo), unit="intersection", desc="simgen run",
               disable=None, file=sys.stderr)

    def accept(result: IntersectionResult) -> None:
        bar.update(1)
        if result.error is not None:
            failed[result.intersection_id] = result.error
            bar.write(f"simgen run: {result.intersection_id}: FAILED: {result.error}", file=sys.stderr)
            return
        manifest.intersections[result.intersection_id] = result.info
        manifest.dropped = _total_dropped(manifest)
        write_manifest(out_dir, manifest)
        bar.set_postfix(trajectories=sum(i["trajectories"] for i in manifest.intersections.values()))

    try:
        for result in _execute(todo, cfg, wanted, out_dir, workers):
            accept(result)
    finally:
        bar.close()
    infos = [manifest.intersections[j.intersection_id] for j in jobs if j.intersection_id in manifest.intersections]
    return RunSummary(done=len(infos), resumed=len(jobs) - len(todo), failed=failed,
                      trajectories=sum(i["trajectories"] for i in infos), frames=sum(i["frames"] for i in infos),
                      wall_s=time.perf_counter() - t0)


def _remove_stale_temporaries(out_dir: Path) -> None:
    """A killed run can leave the hidden temporary of a shard it was writing; it is never read."""
    for sub in ("frames", "maps"):
        for tmp in (out_dir / sub).glob(".*.tmp"):
            tmp.unlink(missing_ok=True)


def _total_dropped(manifest: Manifest) -> dict[str, int]:
    total: Counter = Counter()
    for info in manifest.intersections.values():
        total.update(info.get("dropped", {}))
    return dict(sorted(total.items()))


def _execute(todo: list[IntersectionJob], cfg: RunConfig, wanted: dict[str, int], out_dir: Path, workers: int):
    """Yield each intersection's result as it completes: in this process, or in a spawn pool."""
    if workers <= 1 or len(todo) <= 1:
        for job in todo:
            yield generate_intersection(job, cfg, wanted[job.intersection_id], out_dir)
        return
    ctx = multiprocessing.get_context("spawn")  # libsumo: one simulation per (fresh) process
    with ProcessPoolExecutor(max_workers=min(workers, len(todo)), mp_context=ctx) as pool:
        pending = {pool.submit(generate_intersection, j, cfg, wanted[j.intersection_id], out_dir): j for j in todo}
        try:
            while pending:
                done, _ = wait(pending, return_when=FIRST_COMPLETED)
                for fut in done:
                    job = pending.pop(fut)
                    try:
                        yield fut.result()
                    except Exception as exc:  # a worker that died (SUMO crash) fails its task only
                        yield IntersectionResult(job.intersection_id, job.split,
                                                 error=f"worker died: {type(exc).__name__}: {exc}")
        finally:
            for fut in pending:
                fut.cancel()
