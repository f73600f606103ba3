"""Train (or load) every model and print our versions of the paper's Tables II, III and IV.

OUT/<model>/            one `intent train` run per model (reused when its best.pt exists)
OUT/<model>/seed<k>/    ... one per seed instead, with `--seeds`
OUT/report.json         every evaluation result, keyed by table and model
OUT/report.md           the three tables

With several seeds a model's entry holds the mean of each figure over its seeds, the sample
standard deviation beside it (`<key>_std`), and every seed's own result (`runs`); the tables print
mean ± std.
"""

from __future__ import annotations

import json
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from netgen.io import atomic_write_text
from intent.checkpoint import read_checkpoint
from intent.config import RunConfig
from intent.evaluate import evaluate_checkpoint
from intent.train import train

TABLE2_MODELS = ("knn", "mlp", "stl", "maam")
TABLE4_MODELS = ("goal-only", "lane-only", "l-gl", "gl-l", "maam")
ALL_MODELS = ("knn", "mlp", "stl", "goal-only", "lane-only", "l-gl", "gl-l", "maam")


def run_report(data_dir: Path, out_dir: Path, configs: dict[str, RunConfig], *, split: str = "unseen",
               real_dirs: tuple[Path, ...] = (), seeds: tuple[int, ...] = (), progress: bool = True) -> dict:
    """Train missing models, evaluate all, write report.json/.md; returns the report dict.

    `seeds` (default: each config's own seed) trains and evaluates every model once per seed."""
    out_dir = Path(out_dir)
    seeds = tuple(dict.fromkeys(seeds))  # a seed given twice is one run
    results: dict = {"data": str(data_dir), "split": split, "models": {}, "real": {}}
    for name, config in configs.items():
        model_seeds = seeds or (config.train.seed,)
        sim_runs, real_runs = [], {str(real): [] for real in real_dirs}
        for seed in model_seeds:
            # explicit seeds get a folder each, so a run of one seed is never read back as another's
            run_dir = out_dir / name / f"seed{seed}" if seeds else out_dir / name
            run_config = replace(config, train=replace(config.train, seed=seed))
            best = run_dir / "best.pt"
            t0 = time.time()
            if not best.is_file():
                if progress:
                    print(f"report: training {name} (seed {seed}) -> {run_dir}", file=sys.stderr)
                train(data_dir, run_dir, run_config, resume=(run_dir / "last.pt").is_file(), progress=progress)
            train_s = time.time() - t0
            result, _ = evaluate_checkpoint(data_dir, split, best, progress=progress, threads=config.train.threads)
            result.pop("per_intersection")
            result.update(layout_figures(result))
            last = run_dir / "last.pt"
            epochs = int(read_checkpoint(last if last.is_file() else best)["epoch"])  # trained, not planned
            sim_runs.append({**result, "seed": seed, "epochs": epochs, "train_seconds_this_run": round(train_s, 1)})
            for real in real_dirs:
                r, _ = evaluate_checkpoint(real, "all", best, progress=progress, threads=config.train.threads)
                r.pop("per_intersection")
                r.update(layout_figures(r))
                real_runs[str(real)].append({**r, "seed": seed})
        results["models"][name] = over_seeds(sim_runs)
        for real, runs in real_runs.items():
            results["real"].setdefault(real, {})[name] = over_seeds(runs)
    out_dir.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out_dir / "report.json", json.dumps(results, indent=1))
    text = format_report(results)
    atomic_write_text(out_dir / "report.md", text + "\n")
    return results


LAYOUTS = ("single node", "roundabout", "multi-node")  # intent.metrics.layout_of


def _layout_key(layout: str) -> str:
    return layout.replace(" ", "_").replace("-", "_")


def layout_figures(result: dict) -> dict:
    """The window's and inside-the-junction goal recall per layout as flat figures, which over_seeds
    averages (it takes scalars only): `goal_recall_roundabout`, `goal_recall_in_junction_roundabout`, ..."""
    out = {}
    for row in result.get("by_layout", []):
        key = _layout_key(row["layout"])
        out[f"goal_recall_{key}"] = row["goal_recall"]
        out[f"goal_recall_in_junction_{key}"] = row["inside"]["goal_recall"]
    return out


def _layout_rows(source: dict) -> tuple[tuple[str, str], ...]:
    """Rows per layout, where some model's result holds a layout other than single nodes."""
    present = [l for l in LAYOUTS if any(f"goal_recall_{_layout_key(l)}" in r for r in source.values())]
    if present in ([], ["single node"]):
        return ()
    return tuple(row for l in present for row in ((f"Goal, {l}", f"goal_recall_{_layout_key(l)}"),
                                                  (f"Goal inside the junction, {l}",
                                                   f"goal_recall_in_junction_{_layout_key(l)}")))


def over_seeds(runs: list[dict]) -> dict:
    """One run's result as it is; several runs' as the mean and sample std of every figure they all
    have, with the runs themselves under `runs`."""
    if len(runs) == 1:
        return runs[0]
    out: dict = {k: v for k, v in runs[0].items() if isinstance(v, str)}  # split, model, frame window
    for key, v in runs[0].items():
        values = [r.get(key) for r in runs]
        if isinstance(v, (int, float)) and not isinstance(v, bool) and key != "seed" and \
                all(isinstance(x, (int, float)) for x in values):
            out[key] = float(np.mean(values))
            out[f"{key}_std"] = float(np.std(values, ddof=1))
    out["seeds"] = [r["seed"] for r in runs]
    out["runs"] = runs
    return out


def _v(d: dict | None, key: str) -> str:
    if d is None or d.get(key) is None:
        return "-"
    if f"{key}_std" in d:  # over seeds
        return f"{d[key]:g}" if key == "epochs" else f"{d[key]:.3f} ± {d[f'{key}_std']:.3f}"
    return str(d[key]) if isinstance(d[key], int) else f"{d[key]:.3f}"


def _table(title: str, models: tuple[str, ...], rows: tuple[tuple[str, str], ...], source: dict) -> list[str]:
    present = [m for m in models if m in source]
    if not present:
        return []
    lines = [f"### {title}", "", "| | " + " | ".join(present) + " |", "|---|" + "---|" * len(present)]
    for label, key in rows:
        lines.append(f"| {label} | " + " | ".join(_v(source.get(m), key) for m in present) + " |")
    return lines + [""]


def format_report(results: dict) -> str:
    sim = results["models"]
    window = next(iter(sim.values()))["frame_window"] if sim else "-"
    lines = [f"Data {results['data']}, split {results['split']}; per-frame top-1 recall over {window}."]
    seeds = sorted({tuple(m["seeds"]) for m in sim.values() if "seeds" in m})
    if seeds:
        lines.append("Mean ± sample standard deviation over seeds " + "; ".join(",".join(map(str, s)) for s in seeds) + ".")
    lines.append("")
    sim_rows = (("Goal intention", "goal_recall"), ("Lane intention", "lane_recall"),
                ("Goal, inside the junction", "goal_recall_in_junction"),
                ("Goal, every stored frame", "goal_recall_every_frame"),
                ("Lane, every stored frame", "lane_recall_every_frame"),
                ("Goal top-1 off the vehicle's lane, before entry", "goal_off_lane_before_entry"),
                ("Epochs trained", "epochs"))
    case_rows = (("Straight case", "goal_recall_straight"), ("Curved case", "goal_recall_curved")) + _layout_rows(sim)
    lines += _table("Table II: recall on the simulated test set (unseen intersections)", TABLE2_MODELS, sim_rows, sim)
    # the paper's Table IV is on real data; on the simulated set the ablations get every row
    lines += _table("Table IV: ablations on the simulated test set", TABLE4_MODELS, sim_rows + case_rows, sim)
    if not results["real"]:
        lines += _table("Table III: goal recall by case on the simulated test set (no real data given)",
                        TABLE2_MODELS, case_rows, sim)
    for real, source in results["real"].items():
        real_rows = (("Goal intention", "goal_recall"), ("Lane intention", "lane_recall"),
                     ("Straight case", "goal_recall_straight"), ("Curved case", "goal_recall_curved")) \
            + _layout_rows(source)
        lines += _table(f"Table III: goal recall on {real} (no fine tuning)", TABLE2_MODELS, real_rows, source)
        lines += _table(f"Table IV: ablations on {real}", TABLE4_MODELS, real_rows, source)
    return "\n".join(lines)
