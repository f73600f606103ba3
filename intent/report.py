"""Train (or load) every model and print our versions of the paper's Tables II, III and IV.

OUT/<model>/            one `intent train` run per model (reused when its best.pt exists)
OUT/report.json         every evaluation result, keyed by table and model
OUT/report.md           the three tables
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

from netgen.io import atomic_write_text
from intent.checkpoint import read_checkpoint
from intent.config import RunConfig
from intent.evaluate import evaluate_checkpoint
from intent.train import train

TABLE2_MODELS = ("knn", "mlp", "stl", "maam")
TABLE4_MODELS = ("goal-only", "lane-only", "l-gl", "gl-l", "maam")
ALL_MODELS = ("knn", "mlp", "stl", "goal-only", "lane-only", "l-gl", "gl-l", "maam")


def run_report(data_dir: Path, out_dir: Path, configs: dict[str, RunConfig], *, split: str = "unseen",
               real_dirs: tuple[Path, ...] = (), progress: bool = True) -> dict:
    """Train missing models, evaluate all, write report.json/.md; returns the report dict."""
    out_dir = Path(out_dir)
    results: dict = {"data": str(data_dir), "split": split, "models": {}, "real": {}}
    for name, config in configs.items():
        run_dir = out_dir / name
        best = run_dir / "best.pt"
        t0 = time.time()
        if not best.is_file():
            if progress:
                print(f"report: training {name} -> {run_dir}", file=sys.stderr)
            train(data_dir, run_dir, config, resume=(run_dir / "last.pt").is_file(), progress=progress)
        train_s = time.time() - t0
        result, _ = evaluate_checkpoint(data_dir, split, best, progress=progress, threads=config.train.threads)
        result.pop("per_intersection")
        last = run_dir / "last.pt"
        epochs = int(read_checkpoint(last if last.is_file() else best)["epoch"])  # trained, not planned
        results["models"][name] = {**result, "epochs": epochs, "train_seconds_this_run": round(train_s, 1)}
        for real in real_dirs:
            r, _ = evaluate_checkpoint(real, "all", best, progress=progress, threads=config.train.threads)
            r.pop("per_intersection")
            results["real"].setdefault(str(real), {})[name] = r
    out_dir.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out_dir / "report.json", json.dumps(results, indent=1))
    text = format_report(results)
    atomic_write_text(out_dir / "report.md", text + "\n")
    return results


def _v(d: dict | None, key: str) -> str:
    if d is None or d.get(key) is None:
        return "-"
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
    lines = [f"Data {results['data']}, split {results['split']}; per-frame top-1 recall over {window}.", ""]
    lines += _table("Table II: recall on the simulated test set (unseen intersections)", TABLE2_MODELS,
                    (("Goal intention", "goal_recall"), ("Lane intention", "lane_recall"),
                     ("Goal, every stored frame", "goal_recall_every_frame"),
                     ("Lane, every stored frame", "lane_recall_every_frame"), ("Epochs trained", "epochs")), sim)
    case_rows = (("Straight case", "goal_recall_straight"), ("Curved case", "goal_recall_curved"))
    if results["real"]:
        for real, source in results["real"].items():
            lines += _table(f"Table III: goal recall on {real} (no fine tuning)", TABLE2_MODELS, case_rows, source)
            lines += _table(f"Table IV: ablations on {real}", TABLE4_MODELS, case_rows, source)
    else:
        lines += _table("Table III: goal recall by case on the simulated test set (no real data given)",
                        TABLE2_MODELS, case_rows, sim)
        lines += _table("Table IV: ablations on the simulated test set", TABLE4_MODELS,
                        case_rows + (("Lane intention", "lane_recall"), ("Epochs trained", "epochs")), sim)
    return "\n".join(lines)
