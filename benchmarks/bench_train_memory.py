"""Peak memory and seconds of `intent train` with its features read through memory maps, and in memory.

    python benchmarks/bench_train_memory.py --data data/paper [--data B ...] [--epochs 2] [--threads 1]
    python benchmarks/bench_train_memory.py --data data/paper --in-memory   # + the in-memory path, and the ratio
    python benchmarks/bench_train_memory.py --data data/paper --replicate 13   # 13 copies of each train junction

Each run trains MAAM (paper defaults but --epochs and --threads) in a child process, into a temporary
run folder, and prints the child's peak resident memory (its own getrusage ru_maxrss, by os.wait4) and
its wall seconds: in all, and of the epochs alone (metrics.jsonl); with both, whether they trained the
same weights. Before them a child fills the feature cache where it is missing or of the earlier
format (not measured), so both runs read the same cache. The machine may be shared: seconds vary
more than memory.

--replicate K trains on a dataset of K copies of every train junction of one --data (links to its
maps, shards and filled feature cache, under distinct ids; validation as it is), so how memory
grows with the number of junctions can be read without simulating that many: the copies cost
what distinct junctions of the same size would, and only their content repeats.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def child(mode: str, data: list[Path], out: Path, epochs: int, threads: int) -> None:
    """In the child: fill the cache (mode "cache") or train streaming ("mapped") or in memory ("memory")."""
    from intent.config import RunConfig, resolve
    from intent.data import load_split
    from intent.train import dataset_folders, train
    from simgen.dataset import read_manifest

    config = resolve("maam", None)
    config = RunConfig.from_saved({**config.to_dict(), "train": {**config.to_dict()["train"], "epochs": epochs,
                                                                 "threads": threads}})
    if mode == "cache":
        for d in dataset_folders(data):
            for split in ("train", "val"):
                if read_manifest(d).ids_in(split):  # a library of train junctions only has no val split
                    load_split(d, split, config.features, progress=False, mapped=True)
        return
    train(data, out, config, progress=False, mapped=mode == "mapped")


def replicated(data: Path, copies: int, work: Path) -> Path:
    """A dataset in `work` of `copies` copies of data's train junctions (ids ID.copyK), linked, not copied."""
    from intent.data import cache_root, feature_key
    from intent.features import FeatureConfig
    from simgen.dataset import read_manifest

    manifest = json.loads((data / "manifest.json").read_text())
    out = work / f"{data.name}_x{copies}"
    key = feature_key(FeatureConfig())
    cache_in, cache_out = cache_root(data) / key, out / ".intent_cache" / key
    for sub in ("maps", "frames"):
        (out / sub).mkdir(parents=True)
    cache_out.mkdir(parents=True)
    train_ids = set(read_manifest(data).ids_in("train"))
    entries = {}
    for iid, info in manifest["intersections"].items():
        if info["split"] not in ("train", "val"):
            continue
        for k in range(copies if iid in train_ids else 1):
            new = f"{iid}.copy{k}" if iid in train_ids else iid
            entries[new] = info
            # symlinks: the cache's stamp (size, mtime) follows them to the same files, so it stays valid
            (out / "maps" / f"{new}.json").symlink_to((data / "maps" / f"{iid}.json").resolve())
            (out / "frames" / f"{new}.parquet").symlink_to((data / "frames" / f"{iid}.parquet").resolve())
            (cache_out / new).symlink_to((cache_in / iid).resolve())
    (out / "manifest.json").write_text(json.dumps({**manifest, "intersections": entries}))
    return out


def measure(mode: str, args: argparse.Namespace, work: Path) -> dict:
    """Run one child; its peak RSS [MiB], wall seconds, and the seconds its epochs logged."""
    out = work / mode
    cmd = [sys.executable, __file__, "--child", mode, "--out", str(out), "--epochs", str(args.epochs),
           "--threads", str(args.threads), *(a for d in args.data for a in ("--data", str(d)))]
    log = work / f"{mode}.log"
    t0 = time.perf_counter()
    with log.open("w") as fh:
        proc = subprocess.Popen(cmd, stdout=fh, stderr=subprocess.STDOUT)
        _, status, usage = os.wait4(proc.pid, 0)  # this child's own rusage, not the max over all children
    seconds = time.perf_counter() - t0
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        sys.exit(f"{mode} run failed ({proc.returncode}):\n{log.read_text()[-3000:]}")
    metrics = out / "metrics.jsonl"
    epochs_s = sum(json.loads(l)["seconds"] for l in metrics.read_text().splitlines()) if metrics.is_file() else 0.0
    return {"peak_rss_mib": usage.ru_maxrss / 1024, "seconds": seconds, "epoch_seconds": epochs_s}  # ru_maxrss: KiB


def same_weights(a: Path, b: Path) -> bool:
    """Whether two runs' last.pt hold equal tensors (torch.equal), weights and buffers alike."""
    import torch

    x, y = (torch.load(r / "last.pt", weights_only=True)["state_dict"] for r in (a, b))
    return x.keys() == y.keys() and all(torch.equal(x[k], y[k]) for k in x)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--data", type=Path, action="append", required=True, help="dataset folder or list (repeatable)")
    p.add_argument("--epochs", type=int, default=2)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--in-memory", action="store_true", help="also train with every feature in memory (as before)")
    p.add_argument("--replicate", type=int, default=0, metavar="K",
                   help="train on K copies of every train junction of one --data (a filled cache is made first)")
    p.add_argument("--child", choices=["cache", "mapped", "memory"], help=argparse.SUPPRESS)
    p.add_argument("--out", type=Path, help=argparse.SUPPRESS)
    args = p.parse_args()
    if args.child:
        child(args.child, args.data, args.out, args.epochs, args.threads)
        return
    with tempfile.TemporaryDirectory(prefix="bench_train_memory.") as tmp:
        warm = measure("cache", args, Path(tmp))
        print(f"feature cache ready in {warm['seconds']:.1f} s (peak {warm['peak_rss_mib']:.0f} MiB, not counted)")
        if args.replicate:
            if len(args.data) != 1:
                sys.exit("--replicate takes one --data")
            args.data = [replicated(args.data[0], args.replicate, Path(tmp))]
            print(f"{args.data[0].name}: {args.replicate} copies of each train junction")
        runs = {m: measure(m, args, Path(tmp)) for m in ("mapped", *(["memory"] if args.in_memory else []))}
        same = same_weights(Path(tmp) / "mapped", Path(tmp) / "memory") if args.in_memory else None
    names = ", ".join(str(d) for d in args.data)
    for mode, r in runs.items():
        print(f"{'memory-mapped' if mode == 'mapped' else 'in memory':13s} {names}, {args.epochs} epochs, "
              f"{args.threads} threads: peak RSS {r['peak_rss_mib']:.0f} MiB, {r['seconds']:.1f} s "
              f"({r['epoch_seconds']:.1f} s in epochs)")
    if "memory" in runs:
        m, a = runs["mapped"], runs["memory"]
        print(f"mapped / in memory: peak RSS {m['peak_rss_mib'] / a['peak_rss_mib']:.2f}, "
              f"seconds {m['seconds'] / a['seconds']:.2f}, epoch seconds {m['epoch_seconds'] / max(a['epoch_seconds'], 1e-9):.2f}; "
              f"the same trained weights: {'yes' if same else 'NO'}")


if __name__ == "__main__":
    main()
