#!/usr/bin/env bash
# The main job end to end on the shipped library, small enough for a laptop (a few minutes):
# install, look at the library, simulate the `small` dataset, train MAAM, evaluate on unseen junctions.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$PWD/.venv/bin:$PATH"
OUT=${OUT:-out/demo}
mkdir -p "$OUT"

netgen stats networks
netgen show networks/synth/synth_0_060/net.net.xml -o "$OUT/junction.png"
simgen run --networks networks --out "$OUT/data" --preset small --seed 0
simgen stats "$OUT/data"
intent train --data "$OUT/data" --out "$OUT/run" --epochs "${EPOCHS:-8}"
intent eval --data "$OUT/data" --split unseen --checkpoint "$OUT/run/best.pt" \
  --json "$OUT/eval_unseen.json" --plot "$OUT/recall_vs_entry.png"
echo "demo done: $OUT (junction.png, data/, run/, eval_unseen.json, recall_vs_entry.png)"
