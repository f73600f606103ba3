"""Studies of the models rather than the product: how much of the choice a dataset shows (`ceiling`),
recall under degraded input (`robustness`), and the paper's tables over models and seeds (`report`)."""
