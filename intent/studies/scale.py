"""Does scale pay? One recipe trained on nested sets of more and more junctions, scored on one fixed split.

Arm N trains on BASE's train split plus the first N - n_base junctions of a seeded draw from EXTRA's
train split (every arm's junctions hold the smaller arms'), and validates on the pooled val splits,
so with an EXTRA of train junctions only every arm selects its epoch on BASE's val split. An EXTRA
junction whose id BASE also holds (a city junction both libraries cut) is left out of the draw.
Every arm is scored on BASE's unseen split and zero-shot on each real dataset.

OUT/views/draw<D>_extra_<K>/  the first K junctions of draw D of EXTRA, as a dataset of links to its
                              maps, shards and feature cache
OUT/n<N>/seed<S>/             one `intent train` run per size and seed (reused when its best.pt is
                              there), with eval_<name>.json beside it (reused too), so several
                              processes can share the work
OUT/scale.json, .md, .png     every size over its seeds, the table and the figure
OUT/study.json                what makes OUT a study of intent scale, written before the first run: a
                              folder that is neither empty nor one is refused, and so is one that
                              overlaps an input dataset
"""

from __future__ import annotations

import json
import os
from collections import Counter
import shutil
import sys
import tempfile
from dataclasses import replace
from pathlib import Path

import numpy as np

from netgen.errors import InputError
from netgen.io import atomic_write_text, check_output_folder, has_keys, json_written_by, plain_permissions
from intent.config import RunConfig
from intent.data import cache_root
from intent.evaluate import evaluate_checkpoint
from intent.studies.report import over_seeds
from intent.train import DATA_RECORD, train
from simgen.dataset import Manifest, map_path, read_manifest, shard_path, write_manifest

SYNTHETIC_PREFIX = "synth_"  # netgen synth names its junctions synth_<seed>_<index>; the rest are cut from cities
HEADLINE = ("goal_recall", "goal_recall_in_junction", "lane_recall")
GENERATOR = "intent scale"
STUDY_JSON = "study.json"


def is_study(folder: Path) -> bool:
    """Whether a folder is a study of intent scale: its study.json, or (from before that marker) its scale.json."""
    folder = Path(folder)
    return (json_written_by(folder / STUDY_JSON, GENERATOR)
            or json_written_by(folder / "scale.json", GENERATOR, has_keys("base", "extra", "arms")))


def check_study(out: Path, inputs: list[Path]) -> bool:
    """InputError unless out is absent, empty or a study of ours, and overlaps none of the input datasets."""
    return check_output_folder(out, is_study, f"scale study ({STUDY_JSON} of {GENERATOR})", inputs)


def is_city(intersection_id: str) -> bool:
    return not intersection_id.startswith(SYNTHETIC_PREFIX)


def drawn_extra(base: Path, extra: Path, seed: int) -> tuple[list[str], int]:
    """EXTRA's train junctions in a seeded random order, without those whose id BASE holds; and how
    many were left out for that."""
    base_ids = set(read_manifest(base).intersections)
    ids = read_manifest(extra).ids_in("train")
    kept = [i for i in ids if i not in base_ids]
    order = np.random.default_rng(seed).permutation(len(kept))
    return [kept[k] for k in order], len(ids) - len(kept)


def arm_sizes(sizes: list[str], n_base: int, n_pool: int) -> list[int]:
    """The training junction counts asked for ('all' = BASE plus every drawable EXTRA junction), sorted."""
    out = {n_base}
    for s in sizes:
        n = n_base + n_pool if s == "all" else int(s) if s.isdigit() else None
        if n is None or not n_base <= n <= n_base + n_pool:
            raise InputError(f"--sizes: {s!r} is not a junction count from {n_base} (the base's train split) "
                             f"to {n_base + n_pool} (all), or 'all'")
        out.add(n)
    return sorted(out)


def linked_view(extra: Path, ids: list[str], out: Path) -> Path:
    """A dataset at `out` of EXTRA's junctions `ids`: links to their maps, shards and feature cache,
    and a manifest of just them (reused where one of the same ids is there; written whole or not at all)."""
    if out.exists():
        return _checked_view(out, ids)
    manifest = read_manifest(extra)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    try:
        _fill_view(tmp, extra, manifest, ids)
        plain_permissions(tmp, 0o777)  # mkdtemp folders are private; the view is not
        os.rename(tmp, out)
    except OSError:
        if not out.exists():
            raise
        # another process of the study made it first
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return _checked_view(out, ids)


def _fill_view(folder: Path, extra: Path, manifest: Manifest, ids: list[str]) -> None:
    """Links to EXTRA's maps, shards and cache for `ids`, and their manifest, in an empty folder."""
    for sub in ("maps", "frames"):
        (folder / sub).mkdir()
    for iid in ids:
        for path in (map_path(extra, iid), shard_path(extra, iid)):
            # a link reads the shard's own bytes, what the feature cache's stamp hashes: the cache stays valid
            (folder / path.parent.name / path.name).symlink_to(path.resolve())
    if not os.environ.get("INTENT_CACHE_DIR"):  # else the view gets a cache of its own there
        cache = cache_root(extra).resolve()
        cache.mkdir(parents=True, exist_ok=True)
        cache_root(folder).symlink_to(cache)
    entries = {iid: manifest.intersections[iid] for iid in ids}
    dropped = sum((Counter(info.get("dropped", {})) for info in entries.values()), Counter())
    write_manifest(folder, replace(manifest, intersections=entries, dropped=dict(dropped)))


def _checked_view(out: Path, ids: list[str]) -> Path:
    if not (out / "manifest.json").is_file() or sorted(read_manifest(out).intersections) != sorted(ids):
        raise InputError(f"{out}: not a view of the junctions drawn now (other data or draw?); remove it")
    return out


def _same_config(run_dir: Path, config: RunConfig) -> bool:
    """Whether a finished run was trained with `config`, threads aside (they change speed, not the model)."""
    saved = RunConfig.from_saved(json.loads((run_dir / "config.json").read_text())).to_dict()
    wanted = config.to_dict()
    for d in (saved, wanted):
        d["train"].pop("threads")
    return saved == wanted


def trained_run(data: list[Path], run_dir: Path, config: RunConfig, progress: bool) -> Path:
    """best.pt of the run at run_dir: trained (or resumed) unless there; InputError where a run there was
    trained with another recipe or on other data."""
    best = run_dir / "best.pt"
    if best.is_file():
        wanted = [str(d.resolve()) for d in data]
        if not _same_config(run_dir, config):
            raise InputError(f"{run_dir}: a run of another recipe is there; move it or use another --out")
        if json.loads((run_dir / DATA_RECORD).read_text())["data"] != wanted:
            raise InputError(f"{run_dir / DATA_RECORD}: trained on other data than {', '.join(wanted)}")
        return best
    if progress:
        print(f"scale: training {run_dir}", file=sys.stderr)
    train(data, run_dir, config, resume=(run_dir / "last.pt").is_file(), progress=progress)
    return best


def evaluated(best: Path, name: str, data: Path, split: str, threads: int, progress: bool) -> dict:
    """The evaluation of best.pt on data's split, read from eval_<name>.json beside it when that was
    made from this best.pt (its size and mtime)."""
    path = best.parent / f"eval_{name}.json"
    st = best.stat()
    stamp = [st.st_size, st.st_mtime_ns]
    if path.is_file():
        result = json.loads(path.read_text())
        if result.get("checkpoint_stamp") == stamp:
            return result
    result, _ = evaluate_checkpoint(data, split, best, progress=progress, threads=threads)
    result["checkpoint_stamp"] = stamp
    atomic_write_text(path, json.dumps(result))
    return result


def by_source(per_intersection: dict) -> dict:
    """Frame-weighted goal recall over the synthetic and the city junctions of a per-intersection result."""
    out = {}
    for source, city in (("synthetic", False), ("city", True)):
        rows = [r for i, r in per_intersection.items() if is_city(i) == city]
        frames = sum(r["frames"] for r in rows)
        out[f"goal_recall_{source}"] = sum(r["goal_recall"] * r["frames"] for r in rows) / frames if frames else None
        out[f"junctions_{source}"] = len(rows)
    return out


def composition(data: list[Path]) -> dict:
    """What an arm trains on: junctions, of them cut from cities, and trajectories."""
    ids = {i: info for d in data for i, info in read_manifest(d).intersections.items() if info["split"] == "train"}
    return {"train_junctions": len(ids), "train_city_junctions": sum(map(is_city, ids)),
            "train_trajectories": sum(info["trajectories"] for info in ids.values())}


def run_scale(base: Path, extra: Path, out: Path, config: RunConfig, *, sizes: list[str], seeds: tuple[int, ...],
              draw_seed: int = 0, split: str = "unseen", real_dirs: tuple[Path, ...] = (),
              progress: bool = True) -> dict:
    """Train what is missing, evaluate every arm and seed, write scale.json/.md/.png; returns the results."""
    out = Path(out)
    check_study(out, [base, extra, *real_dirs])
    pool, clashes = drawn_extra(base, extra, draw_seed)
    n_base = len(read_manifest(base).ids_in("train"))
    results: dict = {"generator": GENERATOR, "base": str(base), "extra": str(extra), "split": split,
                     "draw_seed": draw_seed, "extra_left_out_same_id": clashes, "real": [str(r) for r in real_dirs],
                     "arms": []}
    arms = arm_sizes(sizes, n_base, len(pool))
    out.mkdir(parents=True, exist_ok=True)
    if not (out / STUDY_JSON).is_file():
        atomic_write_text(out / STUDY_JSON, json.dumps({"generator": GENERATOR, "base": str(base),
                                                        "extra": str(extra)}) + "\n")
    for n in arms:
        k = n - n_base
        view = out / "views" / f"draw{draw_seed}_extra_{k}"
        data = [base] + ([linked_view(extra, pool[:k], view)] if k else [])
        runs, per_junction = [], []
        for seed in seeds:
            run_config = replace(config, train=replace(config.train, seed=seed))
            best = trained_run(data, out / f"n{n}" / f"seed{seed}", run_config, progress)
            result = evaluated(best, split, base, split, config.train.threads, progress)
            row = {k2: v for k2, v in result.items() if k2 != "per_intersection"}
            row.update(by_source(result["per_intersection"]))
            for real in real_dirs:
                r = evaluated(best, f"real_{Path(real).name}", Path(real), "all", config.train.threads, progress)
                row[f"real_{Path(real).name}_goal_recall"] = r["goal_recall"]
                row[f"real_{Path(real).name}_goal_recall_ci95"] = r["goal_recall_ci95"]
            runs.append({**row, "seed": seed})
            per_junction.append({i: r["goal_recall"] for i, r in result["per_intersection"].items()})
        arm = {**composition(data), **over_seeds(runs)}
        arm["per_intersection_goal_recall"] = {i: float(np.mean([p[i] for p in per_junction])) for i in per_junction[0]}
        results["arms"].append(arm)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / "scale.json", json.dumps(results, indent=1))
    atomic_write_text(out / "scale.md", format_scale(results) + "\n")
    plot_scale(results, out / "scale.png")
    return results


def _cell(arm: dict, key: str) -> str:
    value = arm.get(key)
    if value is None:
        return "-"
    if f"{key}_std" in arm:
        return f"{value:.3f} ± {arm[f'{key}_std']:.3f}"
    ci = arm.get(f"{key}_ci95")
    return f"{value:.3f} ({ci[0]:.3f}-{ci[1]:.3f})" if ci else f"{value:.3f}"


def format_scale(results: dict) -> str:
    """The table: one row per arm, mean ± sample std over its seeds (a single seed with its 95 % interval)."""
    arms = results["arms"]
    reals = [Path(r).name for r in results["real"]]
    window = arms[0]["frame_window"] if arms else "-"
    head = ["train junctions (city)", "train trajectories", "seeds", "goal, approach", "goal, inside",
            "lane, approach", "goal, unseen city junctions", "goal, unseen synthetic junctions",
            *(f"goal, {r} (zero-shot)" for r in reals)]
    lines = [f"Base {results['base']} + extra {results['extra']} (draw seed {results['draw_seed']}; "
             f"{results['extra_left_out_same_id']} extra junctions left out for an id the base holds). "
             f"Split {results['split']}; approach = {window}; inside = junction entry to goal line.", "",
             "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for arm in arms:
        cells = [f"{arm['train_junctions']} ({arm['train_city_junctions']})", str(arm["train_trajectories"]),
                 ",".join(map(str, arm.get("seeds", [arm.get("seed")]))),
                 *(_cell(arm, k) for k in (*HEADLINE[:2], HEADLINE[2], "goal_recall_city", "goal_recall_synthetic")),
                 *(_cell(arm, f"real_{r}_goal_recall") for r in reals)]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def plot_scale(results: dict, path: Path) -> None:
    """Goal recall against training junctions: each seed a dot, the mean a line, one colour per test set."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    arms = results["arms"]
    x = [a["train_junctions"] for a in arms]
    series = [("unseen, approach window", "goal_recall"), ("unseen, inside the junction", "goal_recall_in_junction"),
              ("unseen city junctions, approach", "goal_recall_city"),
              ("unseen synthetic junctions, approach", "goal_recall_synthetic"),
              *((f"{Path(r).name} zero-shot, approach", f"real_{Path(r).name}_goal_recall") for r in results["real"])]
    fig, ax = plt.subplots(figsize=(7.0, 5.2))
    for (label, key), colour in zip(series, plt.rcParams["axes.prop_cycle"].by_key()["color"]):
        per_seed = [[r[key] for r in a.get("runs", [a])] for a in arms]
        if any(y is None for ys in per_seed for y in ys):  # e.g. a split without synthetic junctions
            continue
        for xi, ys in zip(x, per_seed):
            ax.scatter([xi] * len(ys), ys, color=colour, s=14, alpha=0.6)
        ax.plot(x, [np.mean(ys) for ys in per_seed], color=colour, marker="o", label=label)
    ax.set_xscale("log")
    ax.set_xticks(x, [str(v) for v in x])
    ax.minorticks_off()
    ax.set_xlabel("training junctions")
    ax.set_ylabel("goal recall (top-1, per frame)")
    ax.set_title("Does scale pay? Each dot one seed, the line their mean")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2, frameon=False)
    fig.tight_layout()
    tmp = path.with_name(f".{path.name}.tmp.png")
    fig.savefig(tmp, dpi=120)
    plt.close(fig)
    os.replace(tmp, path)
