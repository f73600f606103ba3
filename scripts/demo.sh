#!/usr/bin/env bash
# The main job end to end on the shipped library, small enough for a laptop (a few minutes):
# install, look at the library, simulate the `small` dataset, train MAAM briefly, evaluate it on unseen
# junctions beside the pretrained model that ships with the package (trained on the `paper` preset).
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
intent eval --data "$OUT/data" --split unseen --checkpoint intent/models/maam_paper.pt \
  --json "$OUT/eval_unseen_pretrained.json" --no-progress > /dev/null
python - "$OUT" <<'EOF'
import json, sys
print("\nunseen junctions of the small dataset, goal / lane recall (95 % interval of the goal recall):")
for name, file in (("demo model (a few epochs on small)", "eval_unseen.json"),
                   ("pretrained (50 epochs on paper)", "eval_unseen_pretrained.json")):
    r = json.load(open(f"{sys.argv[1]}/{file}"))
    ci = r["goal_recall_ci95"]
    print(f"  {name:36s} approach window {r['goal_recall']:.3f} / {r['lane_recall']:.3f} ({ci[0]:.3f}-{ci[1]:.3f}), "
          f"inside the junction {r['goal_recall_in_junction']:.3f} / {r['lane_recall_in_junction']:.3f}")
EOF
echo "demo done: $OUT (junction.png, data/, run/, eval_unseen.json, eval_unseen_pretrained.json, recall_vs_entry.png)"
