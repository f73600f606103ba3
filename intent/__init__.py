"""intent: open-set intention prediction (the MAAM model, baselines, training and evaluation)."""
