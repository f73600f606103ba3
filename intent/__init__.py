"""intent: open-set intention prediction (the MAAM model, baselines, training and evaluation).

Data flow: simgen.dataset (any source) -> intent.data (per-intersection feature arrays, cached beside
the data) -> intent.batch (one padded Batch with *_valid masks; in training, intent.augment may redo a
share of its windows' features from noisy tracks) -> intent.model (MAAM and variants)
or intent.baselines (kNN) -> intent.evaluate / intent.metrics (per-frame recall).
Commands: `intent train | eval | show | report | import` (intent.cli).
"""
