"""intent: open-set intention prediction (the MAAM model, baselines, training and evaluation).

Data flow: simgen.dataset (any source) -> intent.data (per-intersection feature arrays, cached beside
the data) -> intent.batch (one padded Batch with *_valid masks; in training, intent.augment may redo a
share of its windows' features from noisy tracks) -> intent.model (MAAM and variants)
or intent.baselines (kNN) -> intent.evaluate / intent.metrics (per-frame recall).
Online use: intent.predictor (a Predictor streamed over one junction, frame by frame).
Commands: `intent train | eval | predict | show | report | robust | ceiling | import` (intent.cli).
"""

__all__ = ["Prediction", "PredictionError", "Predictor", "Stream"]


def __getattr__(name: str):
    # The predictor needs torch; importing it lazily keeps `intent --help` and the light modules fast.
    if name in __all__:
        from intent import predictor

        return getattr(predictor, name)
    raise AttributeError(f"module 'intent' has no attribute {name!r}")
