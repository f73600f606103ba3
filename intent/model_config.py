"""The configuration of the MAAM model and its variants (no torch here: command lines read it to build --help).

The variants are configurations of the same blocks (intent.model): which inputs feed which attention,
whether there is a GRU, whether the lane attention is trained.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

from netgen.config import NON_NEGATIVE, Range, check_fields, config_field

_INPUTS = ("h_g", "e_g", "h_l", "e_l", "P")
READOUTS = ("goal", "lanes", "both")
PRETRAINED = Path(__file__).resolve().parent / "models" / "maam_paper.pt"  # the shipped MAAM (models/README.md)


@dataclass(frozen=True)
class ModelConfig:
    """One model variant; defaults are the paper's full model (Sec. III-H)."""

    name: str = "maam"
    embed_units: tuple[int, ...] = config_field((64, 64), "MLP_l / MLP_g layer widths; the last is the embedding")
    embed_norm: bool = config_field(False, "batch norm after every embedding layer (the mlp baseline)")
    temporal: bool = config_field(True, "a GRU over time (off: h = e, no history)")
    hidden: int = config_field(128, "GRU_l / GRU_g units")
    head_units: tuple[int, ...] = config_field((64,), "hidden layers of the attention scoring MLPs")
    lane_inputs: tuple[str, ...] = config_field(("h_g", "h_l", "e_l"),
                                                "lane attention inputs (eq. 5) of h_g,e_g,h_l,e_l; empty: no lane branch")
    goal_inputs: tuple[str, ...] = config_field(("h_g", "P"), "goal attention inputs (eq. 7) of h_g,e_g,h_l,e_l,P")
    lane_loss: bool = config_field(True, "train the lane attention on the lane labels (off: the goal task only, stl)")
    # Where predictions read the exit distribution from (goal_log_probs): "goal" the goal attention
    # (the paper), "lanes" the lane attention's mass per exit, "both" their normalised geometric mean.
    # "lanes" and "both" are not in the paper. On complete simulated maps they beat "goal"; where the
    # driven connector is missing from the map they follow the lane that is left, and on the real
    # Argoverse 2 tracks they score lower (docs/results.md, Goal readout).
    goal_readout: str = config_field("goal", "where the exit probabilities come from: goal, lanes or both",
                                     experimental=True)
    # A learned slot in the lane softmax for "the driven connector is not in the map", trained on the
    # windows whose driven lane was removed (TrainConfig.drop_driven_lane_share). Its mass is handed
    # to the goal attention by the "lanes" and "both" readouts. Not in the paper.
    unmapped_lane: bool = config_field(False,
                                       "one more lane-softmax element meaning 'the driven connector is not in the map'", experimental=True)
    # The lane standardisation spans every lane of the junction, so d's std is some 25 m and a vehicle's
    # offset within its own lane (tenths of a metre, where a driver rides for a turn) is lost in it.
    # Squashing d and its rate first keeps that resolution near the lane. Not in the paper.
    lane_lateral_log_m: float = config_field(
        0.0, "lane features d and its rate pass through sign(x) log(1 + |x| / S) before standardisation "
        "(S in m and m/s); 0: raw, the paper", experimental=True)
    knn_k: int = config_field(9, "neighbours of the kNN baseline")
    knn_max_samples: int = config_field(10000,
                                        "training (frame, element) samples the kNN baseline keeps (its query cost)")

    def __post_init__(self) -> None:
        for name in (*self.lane_inputs, *self.goal_inputs):
            if name not in _INPUTS:
                raise ValueError(f"model input {name!r}: choose from {', '.join(_INPUTS)}")
        if "P" in self.lane_inputs or ("P" in self.goal_inputs and not self.lane_inputs):
            raise ValueError("goal input 'P' needs a lane branch, and lanes cannot use 'P'")
        if not self.goal_inputs:
            raise ValueError("goal attention needs at least one input")
        if self.goal_readout not in READOUTS:
            raise ValueError(f"goal_readout {self.goal_readout!r}: choose from {', '.join(READOUTS)}")
        if self.goal_readout != "goal" and not self.lane_inputs:
            raise ValueError(f"goal_readout {self.goal_readout!r} needs a lane branch")
        if self.unmapped_lane and not self.lane_inputs:
            raise ValueError("unmapped_lane needs a lane branch")
        check_fields(self, MODEL_RANGES)

    @property
    def uses_lanes(self) -> bool:
        return bool(self.lane_inputs)

    @property
    def uses_goal_encoder(self) -> bool:
        return any(n in ("h_g", "e_g") for n in (*self.lane_inputs, *self.goal_inputs))


# Every numeric ModelConfig field. A checkpoint carries its config, so these bounds (generous: ten
# times the defaults and more) keep a crafted one from building a model of any size it likes.
_WIDTH = Range(1, 2048, integer=True)
MODEL_RANGES: dict[str, Range] = {
    "embed_units": replace(_WIDTH, items=(1, 8)),
    "hidden": _WIDTH,
    "head_units": replace(_WIDTH, items=(0, 8)),
    "lane_lateral_log_m": NON_NEGATIVE,
    "knn_k": Range(1, 1000, integer=True),
    "knn_max_samples": Range(1, 1_000_000, integer=True),
}

_MAAM = ModelConfig()
VARIANTS: dict[str, ModelConfig] = {
    "maam": _MAAM,
    "stl": replace(_MAAM, name="stl", lane_loss=False),
    "goal-only": replace(_MAAM, name="goal-only", lane_inputs=(), goal_inputs=("h_g",)),
    "lane-only": replace(_MAAM, name="lane-only", lane_inputs=("h_l", "e_l"), goal_inputs=("P",)),
    "l-gl": replace(_MAAM, name="l-gl", lane_inputs=("h_g", "h_l", "e_l"), goal_inputs=("P",)),
    "gl-l": replace(_MAAM, name="gl-l", lane_inputs=("h_l", "e_l"), goal_inputs=("h_g", "P")),
    "mlp": replace(_MAAM, name="mlp", embed_units=(128, 128), embed_norm=True, temporal=False, head_units=(),
                   lane_inputs=("e_l",), goal_inputs=("e_g",)),
    "knn": replace(_MAAM, name="knn", temporal=False, lane_inputs=("e_l",), goal_inputs=("e_g",)),
}
