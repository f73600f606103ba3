"""Run configuration: frozen dataclasses with the paper's defaults, a TOML file, command-line flags.

TOML layout: TrainConfig keys at the top level, `[model]` for ModelConfig and `[features]` for
FeatureConfig overrides; unknown keys are refused. On the command line every TrainConfig field is a
flag (`--lr`), every ModelConfig field `--arch-<field>` and every FeatureConfig field
`--feat-<field>` (tuples as comma-separated lists). Precedence: flags > file > --model variant.
"""

from __future__ import annotations

import argparse
import typing
from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path

from netgen.config import config_field
from netgen.errors import InputError
from netgen.options import Leaf, add_options, given_options, type_metavar
from netgen.safe_read import load_toml
from netgen.config import AT_LEAST_ONE, COUNT, NON_NEGATIVE, POSITIVE, SEED, SHARE, Range, RangeError, check_fields
from intent.features import FeatureConfig
from intent.model_config import VARIANTS, ModelConfig


@dataclass(frozen=True)
class TrainConfig:
    """Training (paper Sec. III-G, III-H defaults) and the windows it cuts from trajectories."""

    epochs: int = config_field(50, "passes over the drawn windows")
    batch_size: int = config_field(512, "windows per Adam step")
    lr: float = config_field(0.001, "Adam learning rate")
    lr_decay: float = config_field(0.9, "factor on the learning rate every --lr-decay-every epochs")
    lr_decay_every: int = config_field(10, "epochs between learning-rate decays")
    lane_loss_weight: float = config_field(1.0, "weight of the lane cross-entropy")
    goal_loss_weight: float = config_field(1.0, "weight of the goal binary cross-entropy")
    goal_pos_weight: float = config_field(4.0, "binary cross-entropy weight of the true goal")
    # A window is the GRU's whole history, in training and in evaluation (intent.batch.history_refs).
    # 8 model steps are 1.6 s at the 5 Hz model rate; 16 and 24 did no better on the paper preset
    # (docs/results.md) and took about 1.8 and 2.5 times as long to train.
    window_steps: int = config_field(8, "model steps per training window, the GRU's whole history")
    window_stride_steps: int = config_field(4, "model steps between the starts of a trajectory's windows")
    # An "epoch" is a fresh random draw of this many windows (0: all windows, each once). The `paper`
    # preset cuts ~500k windows; 50 epochs of all of them would take hours on 2 CPU cores, while
    # 50 x 10240 windows (1000 Adam steps of 512) fit the 30-minute budget.
    max_windows_per_epoch: int = config_field(10240, "windows drawn afresh for each epoch (0: every window once)")
    # Most recorded frames are far from the junction or queued at it; the decision happens in the
    # last seconds. This share of each draw comes from windows that end in the decision zone (at
    # most focus_time_to_entry_s before the junction entry, or inside the junction), the rest from
    # the remaining windows.
    focus_time_to_entry_s: float = config_field(3.0, "decision zone: windows ending at most this long before the "
                                                "junction entry [s], or inside it")
    focus_share: float = config_field(0.75, "share of each epoch's windows drawn from the decision zone")
    # A map may lack a connector's centerline (paper Fig. 5a). This share of training windows is drawn
    # with the driven virtual lane removed from the map (and so without a lane label), so that the
    # goal attention learns to find the exit from h_g when P_j holds none of the true lane's state.
    # Not in the paper; without it our MAAM fell from 0.83 to 0.37 goal recall on such maps (paper preset).
    drop_driven_lane_share: float = config_field(0.2,
                                                 "share of windows drawn with the driven virtual lane removed from the map")
    # Before the entry a vehicle on its source lane looks the same whether or not its connector is
    # mapped, so a goal target there teaches the model to doubt complete maps: it picked exits the
    # vehicle's lane does not lead to. With this on, those windows learn the goal from the entry on.
    # Off by default: on the paper preset (3 seeds) it gained 0.012 goal recall on complete maps and
    # cost 0.078 on a missing centerline and 0.012 on the Argoverse 2 tracks (docs/results.md).
    drop_goal_from_entry: bool = config_field(False,
                                              "windows drawn without their driven lane learn the goal only "
                                              "from the junction entry on", experimental=True)
    # Simulated tracks are exact, real ones come from a tracker (paper Fig. 5b). This share of training
    # windows gets white noise on its positions and headings, with sigmas drawn per window between 0
    # and these maxima, and its features recomputed from the noisy points (intent.augment). Not in
    # the paper; off by default because real tracks are smoothed by their tracker: on the paper
    # preset, 0.3 cost 0.027 of clean goal recall and gained 0.110 under 0.3 m / 2 degree noise.
    noise_share: float = config_field(0.0, "share of windows given white position and heading noise", experimental=True)
    noise_max_position_sigma_m: float = config_field(0.5, "largest position noise sigma of a noisy window [m]", experimental=True)
    noise_max_heading_sigma_deg: float = config_field(4.0, "largest heading noise sigma of a noisy window [deg]", experimental=True)
    # Weights are validated and saved as an exponential moving average over Adam steps with this decay
    # (0: the raw weights). Not in the paper.
    ema_decay: float = config_field(0.0,
                                    "validate and save a moving average of the weights with this decay (0: the weights)", experimental=True)
    val_max_trajectories: int = config_field(100, "trajectories in the fixed validation subset of each epoch (0: all)")
    seed: int = config_field(0, "seed of the initial weights and the window draws")
    threads: int = config_field(2, "torch threads")

    def __post_init__(self) -> None:
        check_fields(self, TRAIN_RANGES)


# Every numeric TrainConfig field. A checkpoint carries its config, so the upper bounds (generous: some
# ten times the defaults) also keep a crafted one from asking for a window or a thread count without end.
TRAIN_RANGES: dict[str, Range] = {
    "epochs": AT_LEAST_ONE,
    "batch_size": AT_LEAST_ONE,
    "lr": Range(0.0, 1.0, lo_open=True),  # Adam steps of more than 1 send the weights to inf
    "lr_decay": Range(0.0, 1.0, lo_open=True),
    "lr_decay_every": AT_LEAST_ONE,
    "lane_loss_weight": NON_NEGATIVE,
    "goal_loss_weight": NON_NEGATIVE,
    "goal_pos_weight": POSITIVE,
    "window_steps": Range(1, 128, integer=True),
    "window_stride_steps": AT_LEAST_ONE,
    "max_windows_per_epoch": COUNT,
    "focus_time_to_entry_s": NON_NEGATIVE,
    "focus_share": SHARE,
    "drop_driven_lane_share": SHARE,
    "noise_share": SHARE,
    "noise_max_position_sigma_m": NON_NEGATIVE,
    "noise_max_heading_sigma_deg": NON_NEGATIVE,
    "ema_decay": Range(0.0, 1.0, hi_open=True),  # 1 would never move the average
    "val_max_trajectories": COUNT,
    "seed": SEED,
    "threads": Range(1, 256, integer=True),
}


@dataclass(frozen=True)
class RunConfig:
    model: ModelConfig
    train: TrainConfig
    features: FeatureConfig

    def to_dict(self) -> dict:
        return {"model": asdict(self.model), "train": asdict(self.train), "features": asdict(self.features)}

    @classmethod
    def from_dict(cls, data: dict) -> "RunConfig":
        """InputError unless data holds a mapping per section; a RangeError names its field `section.field`."""
        sections = _sections(data)
        return cls(**{name: _build(name, sections[name]) for name in _SECTIONS})

    @classmethod
    def from_saved(cls, data: dict) -> "RunConfig":
        """The config a checkpoint was trained with, also where it predates a field."""
        sections = _sections(data)
        return cls.from_dict({**sections, "train": {**BEFORE_FIELD_EXISTED, **sections["train"]},
                              "features": {**FEATURES_BEFORE_FIELD_EXISTED, **sections["features"]}})


# A saved config without one of these fields was trained before it existed, i.e. with this value,
# not with today's default.
BEFORE_FIELD_EXISTED = {"drop_driven_lane_share": 0.0, "drop_goal_from_entry": False, "noise_share": 0.0,
                        "ema_decay": 0.0}
FEATURES_BEFORE_FIELD_EXISTED = {"reachability": False}


_SECTIONS = {"model": (ModelConfig, "arch-"), "features": (FeatureConfig, "feat-"), "train": (TrainConfig, "")}
_SKIPPED = {"model": {"name"}, "features": set(), "train": set()}  # the model's name is chosen by --model


def _sections(data) -> dict:
    """data if it is a mapping with a mapping per config section (a checkpoint's may be anything)."""
    if not isinstance(data, dict):
        raise InputError(f"config is a {type(data).__name__}, not a mapping of {', '.join(_SECTIONS)}")
    for name in _SECTIONS:
        if name not in data:
            raise InputError(f"config lacks its {name!r} section")
        if not isinstance(data[name], dict):
            raise InputError(f"config section {name!r} is a {type(data[name]).__name__}, not a mapping")
    return data


def _build(section: str, values: dict):
    cls = _SECTIONS[section][0]
    names = {f.name for f in fields(cls)}
    unknown = set(values) - names
    if unknown:
        raise InputError(f"unknown {cls.__name__} keys {sorted(unknown)}")
    hints = typing.get_type_hints(cls)
    try:
        kwargs = {k: tuple(v) if typing.get_origin(hints[k]) is tuple else v for k, v in values.items()}
        return cls(**kwargs)
    except RangeError as exc:
        raise exc.named(f"{section}.{exc.name}") from None
    except (TypeError, ValueError) as exc:
        raise InputError(f"{cls.__name__}: {exc}") from None


def flag(section: str, name: str) -> str:
    """The command-line flag of a config field (`--lr`, `--arch-hidden`, `--feat-rate-span-steps`)."""
    return "--" + _SECTIONS[section][1] + name.replace("_", "-")


def add_config_flags(parser: argparse.ArgumentParser) -> None:
    """One flag per config field, generated from the dataclasses (no hand-kept lists)."""
    for section, (cls, _) in _SECTIONS.items():
        group = parser.add_argument_group(
            f"{section} overrides ({cls.__name__})", "research switches, off by default, are accepted too but not "
            "listed: see configs/experiments/ and docs/results.md" if section == "train" else None)
        add_options(group, cls(), flag=lambda name, s=section: flag(s, name), help=_help, metavar=type_metavar,
                    overrides=True, section=section, skip=_SKIPPED[section])


def _help(leaf: Leaf) -> str:
    shown = ",".join(map(str, leaf.default)) if isinstance(leaf.default, tuple) else leaf.default
    return f"{leaf.field.metadata['help']} (default {shown})"


def resolve(model_name: str, config_file: Path | None, args: argparse.Namespace | None = None) -> RunConfig:
    """The --model variant, then the TOML file, then the flags."""
    if model_name not in VARIANTS:
        raise InputError(f"unknown model {model_name!r}; choose from {', '.join(VARIANTS)}")
    values: dict[str, dict] = {"model": asdict(VARIANTS[model_name]), "train": {}, "features": {}}
    if config_file is not None:
        if not Path(config_file).is_file():
            raise InputError(f"{config_file}: config file missing")
        data = load_toml(config_file)  # bounded, UTF-8, nesting checked
        for section in ("model", "features"):
            sub = data.pop(section, {})
            if not isinstance(sub, dict):
                raise InputError(f"{config_file}: [{section}] must be a table")
            if "name" in sub:
                raise InputError(f"{config_file}: choose the model with --model, not [model] name")
            _check_keys(config_file, section, sub)
            values[section].update(sub)
        _check_keys(config_file, "train", data)
        values["train"].update(data)
    flagged: set[str] = set()
    if args is not None:
        for section, (cls, _) in _SECTIONS.items():
            given = given_options(args, cls(), section=section, skip=_SKIPPED[section])
            values[section].update(given)
            flagged.update(f"{section}.{name}" for name in given)
    try:
        return RunConfig.from_dict(values)
    except RangeError as exc:  # named `section.field`: say it as the user typed it, a flag or a file key
        section, name = exc.name.split(".", 1)
        if exc.name in flagged or config_file is None:
            raise exc.named(flag(section, name)) from None
        raise InputError(f"{config_file}: {exc.named(name if section == 'train' else f'[{section}] {name}')}") from None
    except InputError as exc:
        raise InputError(f"{config_file or 'flags'}: {exc}") from None


def _check_keys(path: Path, section: str, values: dict) -> None:
    cls = _SECTIONS[section][0]
    unknown = set(values) - {f.name for f in fields(cls)}
    if unknown:
        where = "top level" if section == "train" else f"[{section}]"
        raise InputError(f"{path}: unknown keys {sorted(unknown)} at {where}")


def with_train(config: RunConfig, **changes) -> RunConfig:
    return replace(config, train=replace(config.train, **changes))

