"""Copy a run's best checkpoint into the package as the pretrained model (weights, config, provenance only).

    python scripts/ship_pretrained.py runs/maam/best.pt [--out intent/models/maam_paper.pt]

Drops the optimizer and scheduler state (what `--resume` needs, not what a user needs) and keeps the
epoch and validation figures it was selected at; the rest is copied as saved, and the file gets the
content hash of intent.checkpoint. Run on the shipped file itself, it adds that hash to an older
one and changes nothing else. The model card is intent/models/README.md.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from intent.checkpoint import load_model, write_payload
from intent.predictor import PRETRAINED

# What a user of the model needs: what rebuilds it, its weights, and when it was selected.
SHIPPED = ("format", "model_name", "feature_set_version", "feature_names", "config", "state_dict", "epoch",
           "best_score", "val")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("checkpoint", type=Path, help="a run's best.pt")
    ap.add_argument("--out", type=Path, default=PRETRAINED, help=f"where to write it (default {PRETRAINED})")
    args = ap.parse_args()
    _, _, payload = load_model(args.checkpoint)  # refused unless it rebuilds a model
    write_payload(args.out, {k: payload[k] for k in SHIPPED if k in payload})
    print(f"{args.out}: {args.out.stat().st_size / 1e6:.2f} MB, epoch {payload.get('epoch')}")


if __name__ == "__main__":
    main()
