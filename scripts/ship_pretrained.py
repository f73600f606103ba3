"""Copy a run's best checkpoint into the package as the pretrained model (weights, config, provenance only).

    python scripts/ship_pretrained.py runs/maam/best.pt [--out intent/models/maam_paper.pt]

Drops the optimizer and scheduler state (what `--resume` needs, not what a user needs) and keeps the
epoch and validation figures it was selected at. The model card is intent/models/README.md.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from intent.checkpoint import load_model, save_checkpoint
from intent.predictor import PRETRAINED


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("checkpoint", type=Path, help="a run's best.pt")
    ap.add_argument("--out", type=Path, default=PRETRAINED, help=f"where to write it (default {PRETRAINED})")
    args = ap.parse_args()
    model, config, payload = load_model(args.checkpoint)
    save_checkpoint(args.out, model, config, epoch=payload.get("epoch"), best_score=payload.get("best_score"),
                    val=payload.get("val"))
    print(f"{args.out}: {args.out.stat().st_size / 1e6:.2f} MB, epoch {payload.get('epoch')}")


if __name__ == "__main__":
    main()
