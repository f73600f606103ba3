"""`simgen run`: every intersection of the library, in parallel processes, resumable, summarised.

Each intersection is one task with its own seed (from the run seed and its id), so the files do
not depend on the number of workers, the backend or the order tasks finish in. Shards appear
atomically; the manifest is rewritten after each one, so a killed run resumes where it stopped. On
Ctrl-C the intersections in progress are finished and listed before the run stops. A run holds a lock
on its dataset (`LOCK_NAME`, a file at its top) from start to end: a second run into it is refused.

Two backends run the tasks: local worker processes (`_execute`), which write their shard into the
dataset themselves, or Ray tasks on a cluster (`simgen.ray_backend`), which send the shard's bytes
back for this process to write. Either way each finished intersection goes through one path,
`run`'s `finish`: its files (where a worker sent them), then its manifest entry, then the progress bar.

A rerun resumes only a dataset made with the same configuration from the same library content: the
manifest keeps a sha256 of the catalogue and of every network file the run reads, and the
`--networks` path only as information. A manifest from before those hashes (path only) resumes when
its path names the same folder; the hashes of the library as it is now are added to it.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import multiprocessing
import os
import sys
import time
from collections import Counter
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from tqdm import tqdm

from netgen.errors import InputError
from netgen.io import atomic_path, holds_output, output_dir, writer_lock
from simgen.config import VEHICLE_CLASSES, RunConfig
from simgen.dataset import Manifest, holds_dataset, map_path, read_manifest, shard_path, write_manifest
from simgen.generate import IntersectionResult, generate_intersection
from simgen.library import CATALOGUE_NAME, IntersectionJob, read_library, select
from simgen.workers import ShippedFiles, first_interrupt_deferred, generator_version, init_worker

if TYPE_CHECKING:
    from simgen.ray_backend import RayOptions

GENERATOR = "simgen"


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


def manifest_config(cfg: RunConfig, networks_dir: Path, jobs: list[IntersectionJob]) -> dict:
    """The full configuration as the manifest keeps it (JSON types, so a re-read compares equal)."""
    data = {"run": cfg.to_dict(), "vehicle_classes": [dataclasses.asdict(c) for c in VEHICLE_CLASSES],
            "networks": str(networks_dir), "library": library_digest(networks_dir, jobs)}
    return json.loads(json.dumps(data))


def library_digest(networks_dir: Path, jobs: list[IntersectionJob]) -> dict:
    """sha256 of the catalogue (None without one) and of each network file the jobs read, by path in the library,
    and the ids of the intersections the run is to make (`simgen validate` fails a dataset that lacks some)."""
    root = Path(networks_dir)
    catalogue = root / CATALOGUE_NAME
    nets = {Path(os.path.relpath(j.net_path, root)).as_posix(): j.net_path for j in jobs}
    return {"catalogue_sha256": _sha256(catalogue) if catalogue.is_file() else None,
            "nets_sha256": {name: _sha256(path) for name, path in sorted(nets.items())},
            "intersections": sorted(j.intersection_id for j in jobs)}


def _sha256(path: Path) -> str | None:
    """None for a missing file: the intersection that needs it fails, as it would without the hash."""
    try:
        return hashlib.sha256(Path(path).read_bytes()).hexdigest()
    except FileNotFoundError:
        return None


def targets(jobs: list[IntersectionJob], cfg: RunConfig) -> dict[str, int]:
    """Trajectories wanted per intersection: each split's total spread evenly over its intersections."""
    per_split = Counter(j.split for j in jobs)
    return {j.intersection_id: cfg.target_for(j.split, per_split[j.split]) for j in jobs}


def config_differences(old: dict, new: dict) -> list[str]:
    """What differs between a manifest's config and this run's, in words (the networks path is not compared)."""
    old_run = old.get("run") if isinstance(old.get("run"), dict) else {}
    diff = sorted(k for k in set(old_run) | set(new["run"]) if old_run.get(k) != new["run"].get(k))
    if old.get("vehicle_classes") != new["vehicle_classes"]:
        diff.append("vehicle_classes")
    lib_old, lib_new = old.get("library"), new["library"]
    if not isinstance(lib_old, dict):
        return diff + ["library (not recorded)"]
    if lib_old.get("catalogue_sha256") != lib_new["catalogue_sha256"]:
        diff.append(f"{CATALOGUE_NAME} content")
    nets_old = lib_old.get("nets_sha256") if isinstance(lib_old.get("nets_sha256"), dict) else {}
    nets = sorted(n for n in set(nets_old) | set(lib_new["nets_sha256"])
                  if nets_old.get(n) != lib_new["nets_sha256"].get(n))
    if nets:
        diff.append(f"network files {', '.join(nets[:3])}" + (f" and {len(nets) - 3} more" if len(nets) > 3 else ""))
    return diff


def _open_manifest(out_dir: Path, cfg: RunConfig, config: dict, networks_dir: Path) -> Manifest:
    from simgen.simulate import sumo_version

    if not (out_dir / "manifest.json").is_file():
        return Manifest(generator=GENERATOR, generator_version=generator_version(), config=config,
                        seed=cfg.seed, step_length_s=cfg.step_length_s, sumo_version=sumo_version())
    manifest = read_manifest(out_dir)
    if manifest.generator != GENERATOR:
        raise InputError(f"{out_dir}: holds a dataset made by {manifest.generator!r}, not {GENERATOR}; "
                         "choose another --out")
    old = manifest.config
    if "library" not in old and "networks" in old:  # from before the hashes: the path as the old rule had it
        if Path(str(old["networks"])).resolve() != Path(networks_dir).resolve():
            raise InputError(f"{out_dir}: made by an older simgen that recorded its library by path only "
                             f"({old['networks']}), not {networks_dir}; resume it with that --networks "
                             "or choose another --out")
        old = {**old, "library": config["library"]}
    diff = config_differences(old, config)
    if diff:
        raise InputError(f"{out_dir}: holds a dataset made with another configuration "
                         f"(differs in {'; '.join(diff)}); choose another --out")
    manifest.config = old
    return manifest


def run(networks_dir: Path, out_dir: Path, cfg: RunConfig, workers: int | None = None,
        ray: "RayOptions | None" = None) -> RunSummary:
    """Generate (or finish generating) the dataset; failed intersections are reported, not raised.

    `ray`: run the intersections as Ray tasks (`simgen.ray_backend.RayOptions`); None = local worker
    processes. `workers`: local processes (None = 1), or Ray tasks at once (None = the cluster's CPUs).
    A Ray worker that died on every try of its task raises `ray_backend.WorkerLost` at the end, after
    every other intersection is written.
    """
    t0 = time.perf_counter()
    networks_dir, out_dir = Path(networks_dir), Path(out_dir)
    jobs = select(read_library(networks_dir), cfg.max_intersections)
    wanted = targets(jobs, cfg)
    holds_output(out_dir, _holds_dataset_or_lock, "dataset (manifest.json)")  # refuses a folder of anything else
    config = manifest_config(cfg, networks_dir, jobs)
    # Held to the end, so that a second run into the folder cannot mix its shards and manifest into ours;
    # what was created for it goes again if nothing gets written (a cluster that does not answer).
    with output_dir(out_dir), writer_lock(out_dir / LOCK_NAME, "simgen run"):
        manifest = _open_manifest(out_dir, cfg, config, networks_dir)
        finished = {i for i in manifest.intersections if shard_path(out_dir, i).is_file()}
        todo = [j for j in jobs if j.intersection_id not in finished]
        failed: dict[str, str] = {}
        with _backend(ray, workers, bool(todo)) as execute:
            _write_all(out_dir, jobs, todo, cfg, wanted, manifest, execute, failed)
    infos = [manifest.intersections[j.intersection_id] for j in jobs if j.intersection_id in manifest.intersections]
    return RunSummary(done=len(infos), resumed=len(jobs) - len(todo), failed=failed,
                      trajectories=sum(i["trajectories"] for i in infos), frames=sum(i["frames"] for i in infos),
                      wall_s=time.perf_counter() - t0)


LOCK_NAME = ".simgen.lock"  # a hidden file at the top of the dataset, which `simgen validate` does not list


def _holds_dataset_or_lock(folder: Path) -> bool:
    """A dataset, or what a run killed before its first manifest leaves: the lock file alone."""
    return holds_dataset(folder) or [p.name for p in folder.iterdir()] == [LOCK_NAME]


def _write_all(out_dir: Path, jobs: list[IntersectionJob], todo: list[IntersectionJob], cfg: RunConfig,
               wanted: dict[str, int], manifest: Manifest, execute: "Execute", failed: dict[str, str]) -> None:
    """Run `todo` through `execute`, recording each finished intersection in the manifest (and in `failed`)."""
    _remove_stale_temporaries(out_dir)  # only in a dataset of ours, or in a folder that was empty
    write_manifest(out_dir, manifest)
    bar = tqdm(total=len(jobs), initial=len(jobs) - len(todo), unit="intersection", desc="simgen run",
               disable=None, file=sys.stderr)

    def finish(result: IntersectionResult, shipped: ShippedFiles | None = None) -> None:
        """One intersection done, whichever backend ran it: its files (if sent back), its manifest entry."""
        bar.update(1)
        if result.error is not None:
            failed[result.intersection_id] = result.error
            bar.write(f"simgen run: {result.intersection_id}: FAILED: {result.error}", file=sys.stderr)
            return
        if shipped is not None:
            _write_shipped(out_dir, result.intersection_id, shipped)
        manifest.intersections[result.intersection_id] = result.info
        manifest.dropped = _total_dropped(manifest)
        write_manifest(out_dir, manifest)
        bar.set_postfix(trajectories=sum(i["trajectories"] for i in manifest.intersections.values()))

    try:
        execute(todo, cfg, wanted, out_dir, finish)
    finally:
        bar.close()


Finish = Callable[..., None]  # finish(result, shipped=None): one intersection done
Execute = Callable[[list[IntersectionJob], RunConfig, dict[str, int], Path, Finish], None]


@contextmanager
def _backend(ray: "RayOptions | None", workers: int | None, needed: bool) -> Iterator[Execute]:
    """The chosen backend's `execute(todo, cfg, wanted, out_dir, finish)`, connected (Ray) only if work is left."""
    if ray is None:
        n = workers or 1
        yield lambda todo, cfg, wanted, out_dir, finish: _execute(todo, cfg, wanted, out_dir, n, finish)
        return
    from simgen import ray_backend

    if not needed:
        yield lambda *args: None
        return
    with ray_backend.connected(ray, workers) as in_flight:
        yield lambda todo, cfg, wanted, out_dir, finish: ray_backend.execute(todo, cfg, wanted, in_flight, finish)


def _write_shipped(out_dir: Path, intersection_id: str, shipped: ShippedFiles) -> None:
    """Put a worker's files where its `write_shard` would have: the map, then the shard, each atomically."""
    for path, data in ((map_path(out_dir, intersection_id), shipped.map_json),
                       (shard_path(out_dir, intersection_id), shipped.shard_parquet)):
        with atomic_path(path) as tmp:
            tmp.write_bytes(data)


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


def _execute(todo: list[IntersectionJob], cfg: RunConfig, wanted: dict[str, int], out_dir: Path, workers: int,
             finish: Finish) -> None:
    """Run every job and `finish` each result as it completes: in this process, or in a spawn pool.

    The first Ctrl-C starts nothing new: the intersections in progress finish and are finished, then
    KeyboardInterrupt goes on. A second Ctrl-C stops them (and the workers) at once.
    """
    if workers <= 1 or len(todo) <= 1:
        def tell() -> None:  # from the signal handler: this thread is inside the simulation
            print("simgen run: interrupted; finishing the intersection in progress (Ctrl-C again to stop it)",
                  file=sys.stderr)

        with first_interrupt_deferred(on_first=tell) as interrupted:
            for job in todo:
                if interrupted():
                    break
                finish(generate_intersection(job, cfg, wanted[job.intersection_id], out_dir))
        if interrupted():
            raise KeyboardInterrupt
        return
    ctx = multiprocessing.get_context("spawn")  # libsumo: one simulation per (fresh) process
    waiting = list(reversed(todo))
    pending: dict[Future, IntersectionJob] = {}
    n_workers = min(workers, len(todo))
    told = False
    with first_interrupt_deferred() as interrupted:
        # No more jobs in the pool than workers: one queued behind them would still run after Ctrl-C.
        pool = ProcessPoolExecutor(max_workers=n_workers, mp_context=ctx, initializer=init_worker,
                                   initargs=(os.getpid(),))
        ended = False
        try:
            while pending or (waiting and not interrupted()):
                while waiting and len(pending) < n_workers and not interrupted():
                    job = waiting.pop()
                    try:
                        pending[pool.submit(generate_intersection, job, cfg, wanted[job.intersection_id],
                                            out_dir)] = job
                    except BrokenProcessPool as exc:
                        finish(_died(job, exc))
                if interrupted() and pending and not told:
                    told = True
                    print(f"simgen run: interrupted; finishing the {len(pending)} intersection(s) in progress "
                          "(Ctrl-C again to stop them)", file=sys.stderr)
                done, _ = wait(pending, timeout=0.2, return_when=FIRST_COMPLETED)
                for fut in done:
                    finish(_result(fut, pending.pop(fut)))
            ended = True
        finally:
            pool.shutdown(wait=ended, cancel_futures=True)
    if interrupted():
        raise KeyboardInterrupt


def _result(fut: Future, job: IntersectionJob) -> IntersectionResult:
    try:
        return fut.result()
    except Exception as exc:  # a worker that died (SUMO crash) fails its task only
        return _died(job, exc)


def _died(job: IntersectionJob, exc: BaseException) -> IntersectionResult:
    return IntersectionResult(job.intersection_id, job.split, error=f"worker died: {type(exc).__name__}: {exc}")
