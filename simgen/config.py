"""What a `simgen run` is made of: one frozen config per concern, the presets, and the CLI overrides.

`RunConfig` is saved in the manifest; every field can be overridden on the command line
(`--traffic.sigma-max 0.3`, `--noise.enabled`). The number of worker processes is not part of it:
the data do not depend on it.
"""

from __future__ import annotations

import argparse
import dataclasses
from dataclasses import dataclass, field

from netgen.config import (AT_LEAST_ONE, COUNT, NON_NEGATIVE, POSITIVE, SEED, SHARE, Range, RangeError, check_fields,
                            check_order)
from netgen.errors import InputError
from netgen.options import add_options, long_flag, read_options, type_metavar

STEP_LENGTH_S = 0.04  # 25 Hz, as the paper's data
MULTINODE_TURN_ALIGNMENT_SHARE = 0.8  # not calibrated: we hold no real roundabout tracks



@dataclass(frozen=True)
class VehicleClass:
    """One vehicle class: its SUMO vClass, share of the demand, and ranges its vehicles are drawn from."""

    name: str
    sumo_vclass: str
    share: float
    length_m: tuple[float, float]
    width_m: tuple[float, float]
    accel_mps2: tuple[float, float]
    decel_mps2: tuple[float, float]
    max_speed_mps: tuple[float, float]
    min_gap_m: tuple[float, float]


# Sizes and dynamics after SUMO's vehicle-type defaults per class, widened into ranges.
VEHICLE_CLASSES: tuple[VehicleClass, ...] = (
    VehicleClass("car", "passenger", 0.62, (3.8, 5.0), (1.65, 1.95), (2.0, 3.2), (3.8, 5.5), (36.0, 55.0), (1.5, 3.0)),
    VehicleClass("van", "delivery", 0.12, (4.8, 6.5), (1.9, 2.2), (1.6, 2.6), (3.5, 5.0), (30.0, 42.0), (2.0, 3.0)),
    VehicleClass("truck", "truck", 0.08, (7.0, 12.0), (2.35, 2.55), (0.9, 1.5), (3.0, 4.5), (22.0, 30.0), (2.5, 3.5)),
    VehicleClass("bus", "bus", 0.06, (10.0, 13.0), (2.45, 2.55), (1.0, 1.4), (3.0, 4.5), (20.0, 27.0), (2.5, 3.5)),
    VehicleClass("motorcycle", "motorcycle", 0.12, (1.9, 2.4), (0.7, 0.95), (3.0, 5.5), (6.0, 9.0), (35.0, 55.0), (1.0, 2.0)),
)


@dataclass(frozen=True)
class TrafficConfig:
    """Randomized demand and driver behaviour (all drawn per vehicle unless said otherwise)."""

    # Demand: each virtual lane gets its own Poisson stream, so rare movements are as frequent as
    # common ones; the rate is redrawn per entrance every `demand_window_s`, from free flow to
    # saturation (queues at signals, waiting to yield).
    flow_per_movement_vph_min: float = 60.0
    flow_per_movement_vph_max: float = 700.0
    demand_window_s: float = 60.0
    # Initial state (the paper samples initial speed and acceleration; acceleration then follows
    # from the car-following model).
    depart_speed_frac_min: float = 0.3  # of the lane's speed limit
    depart_speed_frac_max: float = 1.0
    # Driver: speed factor ~ N(mean, std) clipped; Krauss imperfection sigma ~ U(min, max);
    # reaction time tau ~ U(min, max).
    speed_factor_mean: float = 1.0
    speed_factor_std: float = 0.1
    sigma_min: float = 0.0
    sigma_max: float = 0.7
    tau_s_min: float = 0.6
    tau_s_max: float = 1.4
    # Lateral behaviour (sublane model): where in the lane a vehicle rides, how fast it moves sideways.
    lateral_resolution_m: float = 0.8
    max_speed_lat_mps_min: float = 0.5
    max_speed_lat_mps_max: float = 1.5
    # Turn alignment: within a distance of its turn a vehicle rides on the turning side of its lane
    # (SUMO's lcTurnAlignmentDistance), as drivers do on a lane shared by several movements. A share
    # of the drivers does it, each from a distance ~ U(min, max), in whole metres; share 0 is off.
    turn_alignment_share: float = 0.0
    turn_alignment_m_min: float = 10.0
    turn_alignment_m_max: float = 50.0
    # Where in the lane: a share of the drivers hold an offset from the lane centre ~ N(mean, std) m
    # (SUMO's numeric latAlignment, positive to the left) instead of a named alignment; share 0 is off.
    lateral_offset_share: float = 0.0
    lateral_offset_m_mean: float = 0.15
    lateral_offset_m_std: float = 0.3
    # Share of vehicles inserted on a different lane of their approach, so that they change lanes
    # before the junction (their label is the lane they finally take).
    lane_change_share: float = 0.25
    # Vehicles leave the simulation this far past the start of their exit lane (plus their length).
    exit_margin_m: float = 8.0


@dataclass(frozen=True)
class NoiseConfig:
    """Optional perception noise on the recorded state; the clean ground truth is kept beside it."""

    enabled: bool = False
    position_std_m: float = 0.15
    heading_std_rad: float = 0.02
    drop_prob: float = 0.02  # a recorded frame goes missing (the row is absent; `frame` keeps counting)


@dataclass(frozen=True)
class RunConfig:
    """One `simgen run`: which intersections, how many trajectories, and how they are simulated."""

    preset: str = "paper"
    seed: int = 0
    step_length_s: float = STEP_LENGTH_S
    # Target trajectory totals per split, spread evenly over that split's intersections.
    trajectories_train: int = 5800
    trajectories_val: int = 2000
    trajectories_test: int = 2000
    min_per_intersection: int = 8
    max_intersections: int = 0  # 0 = all; `small` takes the first few (one per split first)
    sim_time_cap_s: float = 900.0  # stop an intersection's simulation here even if short of its target
    stall_s: float = 300.0  # ... or when no vehicle has arrived for this long (a gridlock)
    # The recorded window: from >= 5 s and >= 60 m before the vehicle enters the junction (where
    # the road is that long) until its centre has crossed its exit's goal line.
    pre_entry_s: float = 5.0
    pre_entry_m: float = 60.0
    # ... but no earlier than this before entry (a long wait in a queue is mostly standing still).
    max_pre_entry_s: float = 20.0
    # A vehicle that stood longer than this at a stretch inside the junction is dropped
    # (`junction_stall`, simgen.label): SUMO keeps some standing there for minutes.
    max_junction_standing_s: float = 60.0
    # Vehicles start at least this far before the junction: where the entrance road is shorter,
    # the road before it is chained into the route (the straight-on predecessor first).
    approach_m: float = 100.0
    include_uturns: bool = True
    traffic: TrafficConfig = field(default_factory=TrafficConfig)
    noise: NoiseConfig = field(default_factory=NoiseConfig)

    def target_for(self, split: str, n_in_split: int) -> int:
        total = {"train": self.trajectories_train, "val": self.trajectories_val,
                 "test": self.trajectories_test}.get(split, self.trajectories_train)
        return max(self.min_per_intersection, -(-total // max(1, n_in_split)))

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


PRESETS: dict[str, RunConfig] = {
    "paper": RunConfig(preset="paper"),
    "small": RunConfig(preset="small", trajectories_train=24, trajectories_val=8, trajectories_test=8,
                       min_per_intersection=8, max_intersections=4, sim_time_cap_s=300.0),
    # `paper` with drivers moved toward the real tracks (docs/experiments/sim_vs_real.md): a share ride
    # off the lane centre, left of it on average, and on the turning side before a turn; fewer queues;
    # the recorded state noisy, as a tracker's is.
    "calibrated": RunConfig(preset="calibrated",
                            traffic=TrafficConfig(flow_per_movement_vph_max=400.0, turn_alignment_share=0.4,
                                                  lateral_offset_share=0.7),
                            noise=NoiseConfig(enabled=True)),
    # The multi-node dataset (version 4; networks/multinode): its trajectory totals, and drivers that ride on
    # the outer side of their ring lane before their exit (SUMO's lcTurnAlignmentDistance: a ring's exit is a
    # right turn, going on round is straight), as a driver about to leave does (docs/results.md, session 28).
    "multinode": RunConfig(preset="multinode", trajectories_train=1824, trajectories_val=708, trajectories_test=708,
                           traffic=TrafficConfig(turn_alignment_share=MULTINODE_TURN_ALIGNMENT_SHARE)),
}


def preset(name: str) -> RunConfig:
    if name not in PRESETS:
        raise InputError(f"unknown preset {name!r}; choose from {', '.join(PRESETS)}")
    return PRESETS[name]


# --- command-line overrides, generated from the dataclass fields (no hand-kept lists) ----------

_CHOSEN_BY_PRESET = {"preset"}  # --preset, not an override


def add_config_arguments(parser: argparse.ArgumentParser) -> None:
    """Add `--field` (and `--traffic.field`, `--noise.field`) for every RunConfig field; default = preset."""
    group = parser.add_argument_group(
        "configuration overrides", "Every field of simgen.config.RunConfig (see docs/dataset.md); unset = the "
        "preset's value (shown for `paper`).")
    add_options(group, PRESETS["paper"], help=lambda leaf: f"(paper: {leaf.default})",
                metavar=type_metavar, overrides=True, skip=_CHOSEN_BY_PRESET)


def config_from_args(args: argparse.Namespace) -> RunConfig:
    """The chosen preset with every command-line override applied."""
    cfg = read_options(args, preset(args.preset), skip=_CHOSEN_BY_PRESET)
    check_config(cfg)
    return cfg


# Every numeric field of RunConfig (dotted: its nested configs), checked before a run starts.
# Upper bounds keep a run finite: the demand is drawn for the whole `sim_time_cap_s` up front (1e12 s
# asked for 497 GiB); a day at 3600 vehicles an hour per movement is some 10^5 arrivals a movement.
MAX_SIM_TIME_S = 86400.0
MAX_FLOW_VPH = 3600.0  # one vehicle a second per movement, about twice a lane's saturation flow
RUN_RANGES: dict[str, Range] = {
    "seed": SEED,
    "step_length_s": Range(0.001, 1.0),  # SUMO counts time in whole milliseconds
    "trajectories_train": COUNT,
    "trajectories_val": COUNT,
    "trajectories_test": COUNT,
    "min_per_intersection": AT_LEAST_ONE,
    "max_intersections": COUNT,
    "sim_time_cap_s": Range(0.0, MAX_SIM_TIME_S, lo_open=True),
    "stall_s": POSITIVE,
    "pre_entry_s": NON_NEGATIVE,
    "pre_entry_m": NON_NEGATIVE,
    "max_pre_entry_s": NON_NEGATIVE,
    "max_junction_standing_s": POSITIVE,
    "approach_m": NON_NEGATIVE,
    "traffic.flow_per_movement_vph_min": Range(0.0, MAX_FLOW_VPH, lo_open=True),
    "traffic.flow_per_movement_vph_max": Range(0.0, MAX_FLOW_VPH, lo_open=True),
    "traffic.demand_window_s": Range(1.0, MAX_SIM_TIME_S),  # a rate drawn per window: sim time / window of them
    "traffic.depart_speed_frac_min": SHARE,
    "traffic.depart_speed_frac_max": SHARE,
    "traffic.speed_factor_mean": POSITIVE,
    "traffic.speed_factor_std": NON_NEGATIVE,
    "traffic.sigma_min": SHARE,  # Krauss imperfection
    "traffic.sigma_max": SHARE,
    "traffic.tau_s_min": POSITIVE,
    "traffic.tau_s_max": POSITIVE,
    "traffic.lateral_resolution_m": POSITIVE,
    "traffic.max_speed_lat_mps_min": POSITIVE,
    "traffic.max_speed_lat_mps_max": POSITIVE,
    "traffic.turn_alignment_share": SHARE,
    "traffic.turn_alignment_m_min": NON_NEGATIVE,
    "traffic.turn_alignment_m_max": NON_NEGATIVE,
    "traffic.lateral_offset_share": SHARE,
    "traffic.lateral_offset_m_mean": Range(-2.0, 2.0),
    "traffic.lateral_offset_m_std": NON_NEGATIVE,
    "traffic.lane_change_share": SHARE,
    "traffic.exit_margin_m": NON_NEGATIVE,
    "noise.position_std_m": NON_NEGATIVE,
    "noise.heading_std_rad": NON_NEGATIVE,
    "noise.drop_prob": Range(0.0, 1.0, hi_open=True),  # 1 would drop every frame
}
RUN_ORDERED = tuple((f"traffic.{k}_min", f"traffic.{k}_max") for k in (
    "flow_per_movement_vph", "depart_speed_frac", "sigma", "tau_s", "max_speed_lat_mps", "turn_alignment_m"))


def check_config(cfg: RunConfig) -> None:
    """Every numeric field in its range (RUN_RANGES) and every min <= its max; the message names the flag."""
    check_fields(cfg, RUN_RANGES, long_flag)
    check_order(cfg, RUN_ORDERED, long_flag)
    if abs(cfg.step_length_s * 1000.0 - round(cfg.step_length_s * 1000.0)) > 1e-6:  # SUMO would round it
        raise RangeError(long_flag("step_length_s"), "a whole number of milliseconds (SUMO's clock)", cfg.step_length_s)


def config_from_dict(data: dict) -> RunConfig:
    """Rebuild a RunConfig from its manifest dict (unknown keys rejected)."""
    data = dict(data)
    try:
        traffic = TrafficConfig(**data.pop("traffic", {}))
        noise = NoiseConfig(**data.pop("noise", {}))
        return RunConfig(**data, traffic=traffic, noise=noise)
    except TypeError as exc:
        raise InputError(f"configuration: {exc}") from None
