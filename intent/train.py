"""Training (paper Sec. III-G, III-H): lane CE + weighted goal BCE, Adam, step decay, checkpoints.

OUT/config.json      the resolved RunConfig (also inside every checkpoint)
OUT/metrics.jsonl    one line per epoch: losses, validation recalls, learning rate, seconds
OUT/last.pt          after every epoch (resume point); OUT/best.pt: best validation score so far

With ema_decay > 0, validation and the checkpoints' `state_dict` hold an exponential moving average
of the weights; last.pt also keeps the raw weights that training resumes from (`train_state_dict`).
"""

from __future__ import annotations

import copy
import json
import os
import sys
import time
from collections.abc import Iterator, Sequence
from pathlib import Path

import numpy as np
import torch

from netgen.errors import InputError
from netgen.io import atomic_write_text, output_dir, writer_lock
from intent.augment import add_perception_noise, load_tracks
from intent.baselines import KNNBaseline
from intent.batch import (Batch, collate, drop_driven_lane, split_items, training_windows, window_in_zone,
                          window_ref)
from intent.checkpoint import read_checkpoint, save_checkpoint
from intent.config import RunConfig
from intent.data import IntersectionFeatures, load_split, release_pages
from intent.evaluate import predict, subset
from intent.metrics import HEADLINE_MAX_TIME_TO_ENTRY_S, summarize
from intent.model import IntentModel, Output, build_model
from intent.run_folder import LOCK_NAME, check_run_out
from intent.threads import use_threads
from simgen.dataset import read_manifest


def intent_loss(out: Output, batch: Batch, config: RunConfig, totals: tuple[int, int] | None = None
                ) -> tuple[torch.Tensor, dict]:
    """w_lane * CE(lanes) + w_goal * BCE(goals, positive weight); means over real frames/elements.

    `totals`: the (goal, lane) element counts to divide the sums by (default: this batch's own,
    loss_totals), so that the losses of a batch's parts add up to the whole batch's."""
    tc = config.train
    real = batch.time_valid  # [B, T]
    y = torch.nn.functional.one_hot(batch.goal_label, batch.goal_x.shape[2]).bool()[:, None, :]  # [B, 1, G]
    goal_real, labelled = _loss_masks(batch, config, out.unmapped_logp is not None)
    logp = out.goal_logp.clamp_min(-30.0)  # -inf on padding would give NaN gradients
    log_not = torch.log1p(-logp.exp().clamp_max(1.0 - 1e-6))
    bce = -(tc.goal_pos_weight * y * logp + (~y) * log_not)
    goal_count = goal_real.sum().clamp_min(1) if totals is None else max(totals[0], 1)
    goal_loss = (bce * goal_real).sum() / goal_count  # a mean that stays finite on no frames
    parts = {"goal_loss": goal_loss.item()}
    loss = tc.goal_loss_weight * goal_loss
    if out.lane_logp is not None:
        nll = -out.lane_logp.gather(2, batch.lane_label.clamp_min(0)[..., None]).squeeze(-1)  # [B, T]
        if out.unmapped_logp is not None:  # frames whose driven lane was removed: the slot is their target
            nll = torch.where(real & batch.lane_unmapped, -out.unmapped_logp, nll)
        if labelled.any():
            lane_loss = nll[labelled].mean() if totals is None else nll[labelled].sum() / totals[1]
            parts["lane_loss"] = lane_loss.item()
            if config.model.lane_loss:
                loss = loss + tc.lane_loss_weight * lane_loss
    return loss, parts


def _loss_masks(batch: Batch, config: RunConfig, has_slot: bool) -> tuple[torch.Tensor, torch.Tensor]:
    """The elements intent_loss averages: goal_real [B, T, G] and the labelled lane frames [B, T]."""
    real = batch.time_valid  # [B, T]
    goal_frames = real & ~(batch.lane_unmapped & batch.before_entry) if config.train.drop_goal_from_entry else real
    labelled = real & (batch.lane_label >= 0)
    if has_slot:  # frames whose driven lane was removed are labelled with the unmapped slot
        labelled = labelled | (real & batch.lane_unmapped)
    return goal_frames[:, :, None] & batch.goal_valid[:, None, :], labelled


def loss_totals(batch: Batch, config: RunConfig) -> tuple[int, int]:
    """The (goal, lane) element counts intent_loss divides by on the whole batch."""
    goal_real, labelled = _loss_masks(batch, config, config.model.uses_lanes and config.model.unmapped_lane)
    return int(goal_real.sum()), int(labelled.sum())


# Lanes and goals of a batch part run forward and backward at a time: the GRU's tensors of a part then
# stay in a core's cache. A whole batch of 512 windows of some 40 lanes took 1.5 times as long.
TRAIN_ROWS_PER_PART = 4096


def backward_in_parts(model: IntentModel, batch: Batch, config: RunConfig) -> tuple[float, dict]:
    """intent_loss of the batch and its gradients (accumulated into the model's), computed over parts
    of about TRAIN_ROWS_PER_PART lanes and goals: the gradients of the whole batch, to float rounding.
    A model with batch norm runs whole (its statistics are the whole batch's)."""
    if config.model.embed_norm:
        loss, parts = intent_loss(model(batch), batch, config)
        loss.backward()
        return loss.item(), parts
    totals = loss_totals(batch, config)
    loss_sum, sums = 0.0, {}
    for part in split_items(batch, TRAIN_ROWS_PER_PART):
        loss, parts = intent_loss(model(part), part, config, totals)
        loss.backward()
        loss_sum += loss.item()
        for k, v in parts.items():
            sums[k] = sums.get(k, 0.0) + v
    return loss_sum, sums


NORMALIZATION_FRAMES = 5000  # frames sampled per intersection for the feature statistics


def _normalization(model: IntentModel, feats: list[IntersectionFeatures], seed: int) -> None:
    """Feature means and stds over sampled frames of every intersection, one intersection in memory at a
    time: the same float32 figures, bit for bit, as np.mean and np.std of all samples concatenated."""
    counts, sums = [0, 0], [None, None]  # [lane, goal] rows and column sums
    for rows in _normalization_samples(model, feats, seed):  # pass 1: sums, as np.mean's
        counts = [n + len(x) for n, x in zip(counts, rows)]
        sums = [_ordered_sum(acc, x) for acc, x in zip(sums, rows)]
    means = [_divide(s, n) for s, n in zip(sums, counts)]
    squares = [None, None]
    for rows in _normalization_samples(model, feats, seed):  # pass 2, the same draws: squared deviations, as np.std's
        squares = [_ordered_sum(acc, np.square(x - m)) for acc, x, m in zip(squares, rows, means)]
    lane_std, goal_std = (np.sqrt(_divide(s, n)) for s, n in zip(squares, counts))
    model.set_normalization(means[0], lane_std, means[1], goal_std)


def _normalization_samples(model: IntentModel, feats: list[IntersectionFeatures], seed: int
                           ) -> Iterator[tuple[np.ndarray, np.ndarray]]:
    """Per intersection, the lane rows [n L, F] and goal rows [n G, F] of its sampled frames."""
    rng = np.random.default_rng(seed)
    for f in feats:
        idx = rng.choice(len(f.lane_x), min(len(f.lane_x), NORMALIZATION_FRAMES), replace=False)
        lanes = f.lane_x[idx].reshape(-1, f.lane_x.shape[2])  # a copy: fancy indexing
        if model.lane_encoder is not None:  # statistics of the features as the encoder sees them
            lanes = model.lane_encoder.transform(torch.from_numpy(lanes)).numpy()  # elementwise: chunks as the whole
        yield lanes, f.goal_x[idx].reshape(-1, f.goal_x.shape[2])
        release_pages([f])


def _ordered_sum(acc: np.ndarray | None, rows: np.ndarray) -> np.ndarray:
    """acc + rows[0] + rows[1] + ... [F], in that order. numpy sums a C-contiguous [M, F > 1] array
    over axis 0 row after row (pairwise only along a contiguous axis), so the sums of chunks chained
    so equal the sum of their concatenation bit for bit (tests/test_intent_stream.py holds it)."""
    if len(rows) == 0:
        return acc
    return np.add.reduce(rows if acc is None else np.concatenate([acc[None], rows]), axis=0)


def _divide(total: np.ndarray, count: int) -> np.ndarray:
    """total / count as np.mean and np.std divide (by an intp count, into the float32 sum)."""
    return np.true_divide(total, np.intp(count), out=total.copy(), casting="unsafe")


def _validate(model, val_feats: list[IntersectionFeatures], config: RunConfig) -> dict:
    """Validation recall in the headline frame window (the figure a run is selected on)."""
    preds = predict(model, val_feats, history_steps=config.train.window_steps, progress=False)
    return summarize(preds, split="val", model=config.model.name, max_time_to_entry_s=HEADLINE_MAX_TIME_TO_ENTRY_S)


def validation_score(result: dict) -> float:
    lane = result["lane_recall"]
    return result["goal_recall"] if lane is None else 0.5 * (result["goal_recall"] + lane)


class WeightAverage:
    """Exponential moving average of a model's weights and buffers (Polyak averaging).

    The decay ramps up as (1 + step) / (10 + step), so that the average soon forgets the random init.
    """

    def __init__(self, model: torch.nn.Module, decay: float):
        self.decay, self.steps = decay, 0
        self.model = copy.deepcopy(model) if decay > 0 else model  # decay 0: the raw model itself

    @torch.no_grad()
    def update(self, model: torch.nn.Module) -> None:
        self.steps += 1
        if self.model is model:
            return
        keep = min(self.decay, (1.0 + self.steps) / (10.0 + self.steps))
        for avg, raw in zip(self.model.state_dict().values(), model.state_dict().values()):
            if avg.is_floating_point():
                avg.lerp_(raw, 1.0 - keep)
            else:
                avg.copy_(raw)  # counters (batch norm's num_batches_tracked)


DATA_RECORD = "data.json"  # beside config.json: the dataset folders a run was trained on, in order


def _pooled(per_dir: list[tuple[Path, list[IntersectionFeatures]]]) -> list[IntersectionFeatures]:
    """The intersections of several datasets in one list; InputError where two share an id."""
    seen: dict[str, Path] = {}
    for d, feats in per_dir:
        for f in feats:
            if f.intersection_id in seen:
                raise InputError(f"{d}: intersection {f.intersection_id!r} is also in {seen[f.intersection_id]}; "
                                 "datasets trained on together need distinct intersection ids")
            seen[f.intersection_id] = d
    return [f for _, feats in per_dir for f in feats]


def _split_per_dir(data_dirs: list[Path], split: str, config: RunConfig, progress: bool, mapped: bool
                   ) -> list[tuple[Path, list[IntersectionFeatures]]]:
    """One split of each dataset; one without that split adds nothing (a library of train junctions
    only, say), but some must hold it (else load_split's InputError)."""
    holding = [d for d in data_dirs if read_manifest(d).ids_in(split)] or data_dirs[:1]
    return [(d, load_split(d, split, config.features, progress=progress, mapped=mapped)) for d in holding]


def dataset_folders(paths: Path | Sequence[Path]) -> list[Path]:
    """The dataset folders `paths` name: each a dataset folder, or a text file that lists them."""
    paths = [paths] if isinstance(paths, (str, Path)) else paths
    return [d for p in map(Path, paths) for d in (_listed_folders(p) if p.is_file() else [p])]


def _listed_folders(list_path: Path) -> list[Path]:
    """The folders a dataset list names, one a line (relative to the list's folder; # starts a comment);
    InputError naming the list where a folder is missing or none is named."""
    try:
        lines = list_path.read_text().splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"{list_path}: cannot read it as a list of dataset folders ({exc})") from None
    out = []
    for n, line in enumerate(lines, 1):
        entry = line.split("#", 1)[0].strip()
        if not entry:
            continue
        folder = list_path.parent / entry  # an absolute entry stays as it is
        if not folder.is_dir():
            what = "is not a folder" if folder.exists() else "does not exist"
            raise InputError(f"{list_path}: line {n}: dataset folder {folder} {what}; nothing trained")
        out.append(folder)
    if not out:
        raise InputError(f"{list_path}: the dataset list names no folder; nothing trained")
    return out


def train(data_dir: Path | Sequence[Path], out_dir: Path, config: RunConfig, *, resume: bool = False,
          progress: bool = True, mapped: bool = True) -> dict:
    """Train one model on one dataset or several together (their train and val splits pooled; a text
    file lists dataset folders, see dataset_folders); returns the last epoch's log row.

    `mapped`: read the features through memory maps of the cache (False: all in memory; the same model)."""
    data_dirs = dataset_folders(data_dir)
    out_dir = Path(out_dir)
    check_run_out(out_dir, resume)
    # Held to the end: two runs into one folder would overwrite each other's checkpoints and log.
    with output_dir(out_dir), writer_lock(out_dir / LOCK_NAME, "intent train"):
        return _train(data_dirs, out_dir, config, resume=resume, progress=progress, mapped=mapped)


def _train(data_dirs: list[Path], out_dir: Path, config: RunConfig, *, resume: bool, progress: bool,
           mapped: bool) -> dict:
    last_path, best_path = out_dir / "last.pt", out_dir / "best.pt"
    start_epoch, best_score, payload = 1, -1.0, None
    if resume:
        if not last_path.is_file():
            raise InputError(f"{last_path}: nothing to resume")
        payload = read_checkpoint(last_path)
        saved = RunConfig.from_saved(payload["config"])
        runtime = {"epochs": 0, "threads": 0}  # how long and on how many threads; not what is trained
        if saved.model != config.model or saved.features != config.features or \
                {**saved.to_dict()["train"], **runtime} != {**config.to_dict()["train"], **runtime}:
            raise InputError(f"{last_path}: --resume with a different configuration "
                             "(only --epochs and --threads may change)")
        start_epoch, best_score = int(payload["epoch"]) + 1, float(payload["best_score"])
        recorded = _recorded_data(out_dir)
        if recorded is not None and recorded != [str(d.resolve()) for d in data_dirs]:
            raise InputError(f"{out_dir / DATA_RECORD}: --resume with other --data than the run was trained on "
                             f"({', '.join(recorded)})")
    elif last_path.exists() or best_path.exists():
        raise InputError(f"{out_dir}: already holds a run; pass --resume or choose another --out")

    tc = config.train
    use_threads(tc.threads)
    torch.manual_seed(tc.seed)
    per_dir = _split_per_dir(data_dirs, "train", config, progress, mapped)
    train_feats = _pooled(per_dir)
    val_feats = subset(_pooled(_split_per_dir(data_dirs, "val", config, progress, mapped)), tc.val_max_trajectories,
                       tc.seed)
    out_dir.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out_dir / "config.json", json.dumps(config.to_dict(), indent=1))
    atomic_write_text(out_dir / DATA_RECORD, json.dumps({"data": [str(d.resolve()) for d in data_dirs]}, indent=1))
    log_path = out_dir / "metrics.jsonl"

    if config.model.name == "knn":
        t0 = time.time()
        model = KNNBaseline.fit(config.model, train_feats, tc.seed)
        result = _validate(model, val_feats, config)
        row = {"epoch": 1, "val_goal_recall": result["goal_recall"], "val_lane_recall": result["lane_recall"],
               "seconds": round(time.time() - t0, 2)}
        for path in (last_path, best_path):
            _save_checkpoint(path, model, config, epoch=1, best_score=validation_score(result), val=row)
        atomic_write_text(log_path, json.dumps(row) + "\n")
        return row

    model = build_model(config.model, config.features)
    _normalization(model, train_feats, tc.seed)
    optimizer = torch.optim.Adam(model.parameters(), lr=tc.lr)
    scheduler = torch.optim.lr_scheduler.StepLR(optimizer, step_size=tc.lr_decay_every, gamma=tc.lr_decay)
    average = WeightAverage(model, tc.ema_decay)
    if payload is not None:
        model.load_state_dict(payload.get("train_state_dict", payload["state_dict"]))
        average.model.load_state_dict(payload["state_dict"])
        average.steps = int(payload.get("ema_steps", 0))
        optimizer.load_state_dict(payload["optimizer"])
        scheduler.load_state_dict(payload["scheduler"])
        kept = [r for r in _read_log(log_path) if r["epoch"] < start_epoch]
        saved_row = payload.get("val")  # the row of the checkpoint's epoch: a kill may have cut it off the log
        if isinstance(saved_row, dict) and (not kept or kept[-1]["epoch"] != start_epoch - 1):
            kept.append(saved_row)
        atomic_write_text(log_path, "".join(json.dumps(r) + "\n" for r in kept))
    elif log_path.exists():
        log_path.unlink()

    windows = training_windows(train_feats, tc.window_steps, tc.window_stride_steps)
    in_zone = window_in_zone(train_feats, windows, tc.window_steps, tc.focus_time_to_entry_s)
    release_pages(train_feats)  # from here on, only a batch's windows are resident at a time
    max_lag = max(f.lag for f in train_feats)
    tracks = {k: v for d, feats in per_dir for k, v in load_tracks(d, feats).items()} if tc.noise_share > 0 else None
    from tqdm import tqdm

    row: dict = {}
    for epoch in range(start_epoch, tc.epochs + 1):
        t0 = time.time()
        rng = np.random.default_rng([tc.seed, epoch])  # per-epoch stream: a resumed run repeats it
        torch.manual_seed(tc.seed * 100003 + epoch)
        order = _draw_windows(rng, in_zone, tc.max_windows_per_epoch, tc.focus_share)
        phases = rng.integers(0, max_lag, size=len(order))
        dropped = rng.random(len(order)) < tc.drop_driven_lane_share
        noisy = rng.random(len(order)) < tc.noise_share
        noise_rng = np.random.default_rng([tc.seed, epoch, 1])
        model.train()
        sums: dict[str, float] = {}
        n_batches = (len(order) + tc.batch_size - 1) // tc.batch_size
        bar = tqdm(range(n_batches), desc=f"epoch {epoch}/{tc.epochs}", unit="batch", disable=not progress,
                   file=sys.stderr, leave=False)
        for i in bar:
            sel = slice(i * tc.batch_size, (i + 1) * tc.batch_size)
            refs = [window_ref(train_feats, windows[w], tc.window_steps, int(p) % train_feats[windows[w][0]].lag)
                    for w, p in zip(order[sel], phases[sel])]
            batch = collate(refs, release=True)  # the batch holds copies; the maps' pages go back
            if config.model.uses_lanes:
                batch = drop_driven_lane(batch, dropped[sel])
            if tracks is not None:
                batch = add_perception_noise(batch, refs, noisy[sel], tracks, noise_rng,
                                             max_position_sigma_m=tc.noise_max_position_sigma_m,
                                             max_heading_sigma_deg=tc.noise_max_heading_sigma_deg)
            optimizer.zero_grad(set_to_none=True)
            loss, parts = backward_in_parts(model, batch, config)
            optimizer.step()
            average.update(model)
            parts["loss"] = loss
            for k, v in parts.items():
                sums[k] = sums.get(k, 0.0) + v
            bar.set_postfix(loss=f"{parts['loss']:.4f}")
        scheduler.step()
        result = _validate(average.model, val_feats, config)
        score = validation_score(result)
        row = {"epoch": epoch, **{k: round(v / max(n_batches, 1), 5) for k, v in sums.items()},
               "val_goal_recall": result["goal_recall"], "val_lane_recall": result["lane_recall"],
               "lr": optimizer.param_groups[0]["lr"], "windows": len(order), "seconds": round(time.time() - t0, 2)}
        best_score_now = max(best_score, score)
        extra = {"epoch": epoch, "best_score": best_score_now, "val": row,
                 "optimizer": optimizer.state_dict(), "scheduler": scheduler.state_dict()}
        # resuming needs the raw weights too, where validation saw their average
        raw = {} if average.model is model else {"train_state_dict": model.state_dict(), "ema_steps": average.steps}
        if score > best_score:
            _save_checkpoint(best_path, average.model, config, **extra)
        best_score = best_score_now
        _save_checkpoint(last_path, average.model, config, **extra, **raw)
        _append_row(log_path, row)
        # one line per epoch even without bars: it is the run's log on a terminal or in a job's stderr
        print(f"epoch {epoch}: loss {row['loss']:.4f}  val goal {_f(row['val_goal_recall'])} "
              f"lane {_f(row['val_lane_recall'])}  {row['seconds']:.1f}s", file=sys.stderr)
    return row


def _save_checkpoint(path: Path, model, config: RunConfig, **extra) -> None:
    """save_checkpoint, where a failing disk names the checkpoint: its bytes are written at once, and a
    bare write's OSError (ENOSPC, EFBIG) has no file name."""
    try:
        save_checkpoint(path, model, config, **extra)
    except OSError as exc:
        if exc.filename is not None:
            raise
        raise OSError(exc.errno, f"{exc.strerror or exc} (writing the checkpoint)", str(path)) from exc


def _append_row(log_path: Path, row: dict) -> None:
    """One whole line in one write, flushed to the disk: a kill cuts off at most this line."""
    with log_path.open("a") as fh:
        fh.write(json.dumps(row) + "\n")
        fh.flush()
        os.fsync(fh.fileno())


def _read_log(log_path: Path) -> list[dict]:
    """The epoch rows of a metrics.jsonl (none without one); a last line cut off by a kill is dropped,
    any other line that is not a row is InputError."""
    if not log_path.is_file():
        return []
    lines = log_path.read_text(errors="replace").splitlines()
    rows = []
    for n, line in enumerate(lines, 1):
        try:
            row = json.loads(line)
        except ValueError:
            row = None
        if isinstance(row, dict) and isinstance(row.get("epoch"), int):
            rows.append(row)
        elif n < len(lines) and line.strip():
            raise InputError(f"{log_path}: line {n} is not an epoch's row; move the file away to resume without it")
    return rows


def _recorded_data(out_dir: Path) -> list[str] | None:
    """The dataset folders a run folder records it was trained on; None for a run from before the record."""
    try:
        return list(json.loads((out_dir / DATA_RECORD).read_text())["data"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


def _draw_windows(rng: np.random.Generator, in_zone: np.ndarray, n: int, focus_share: float) -> np.ndarray:
    """An epoch's window indices: n of them (0: all, once each), focus_share from the decision zone."""
    if n <= 0 or n >= len(in_zone):
        return rng.permutation(len(in_zone))
    zone, rest = np.flatnonzero(in_zone), np.flatnonzero(~in_zone)
    n_zone = min(len(zone), int(round(n * focus_share)))
    n_rest = min(len(rest), n - n_zone)
    n_zone = min(len(zone), n - n_rest)  # a short side's share goes to the other
    picked = np.concatenate([rng.choice(zone, n_zone, replace=False), rng.choice(rest, n_rest, replace=False)])
    return rng.permutation(picked)


def _f(v) -> str:
    return "-" if v is None else f"{v:.4f}"

