"""What simgen draws per driver reaches SUMO and shows in the motion (real libsumo on a hand-built tee)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from conftest import junction
from netgen.sumo_net import read_intersection
from simgen.config import preset
from simgen.generate import plan_in_session
from simgen.simulate import add_demand, sumo_session

# A tee whose west approach has one lane, shared by the straight movement (to E) and the right turn (to S).
TEE = [("E", 150, 0, 1, 1), ("W", -150, 0, 1, 1), ("S", 0, -150, 1, 1)]
STRAIGHT, RIGHT = "W2C_0>C2E_0", "W2C_0>C2S_0"


@pytest.fixture(scope="module")
def tee(tmp_path_factory):
    net = junction(tmp_path_factory.mktemp("tee"), "tee", TEE)
    return net, read_intersection(net, "C", intersection_id="tee")


def _approach_offsets(tee, share: float) -> tuple[dict[str, list[float]], dict[str, tuple[float, str]]]:
    """Lateral offsets (m, left +) on the shared lane 5 to 25 m before the junction, by movement; and
    each vehicle's lcAssertive as drawn and as SUMO reads it back."""
    net, intersection = tee
    base = preset("small")
    cfg = replace(base, traffic=replace(base.traffic, turn_alignment_share=share, turn_alignment_m_min=40.0,
                                        turn_alignment_m_max=40.0, lane_change_share=0.0))
    offsets: dict[str, list[float]] = {STRAIGHT: [], RIGHT: []}
    assertive = {}
    with sumo_session(net, 1, cfg) as sumo:
        plans, _ = plan_in_session(sumo, intersection, cfg, 12, np.random.default_rng(1))
        plans = [replace(p, lat_alignment="center") for p in plans if p.planned_lane_id in offsets][:24]
        add_demand(sumo, plans)
        lane_of = {p.vehicle_id: p.planned_lane_id for p in plans}
        length_m = sumo.lane.getLength("W2C_0")
        for _ in range(2500):
            sumo.simulationStep()
            for vid in sumo.vehicle.getIDList():
                if vid not in assertive:
                    assertive[vid] = sumo.vehicle.getParameter(vid, "laneChangeModel.lcAssertive")
                if sumo.vehicle.getLaneID(vid) == "W2C_0" and 5.0 < length_m - sumo.vehicle.getLanePosition(vid) < 25.0:
                    offsets[lane_of[vid]].append(sumo.vehicle.getLateralLanePosition(vid))
            if sumo.simulation.getMinExpectedNumber() == 0:
                break
    drawn = {p.vehicle_id: p.lc_assertive for p in plans}
    return offsets, {v: (drawn[v], a) for v, a in assertive.items()}


@pytest.fixture(scope="module")
def plain(tee):
    """The run without turn alignment, which both tests read."""
    return _approach_offsets(tee, share=0.0)


@pytest.mark.slow
def test_turn_alignment_moves_turning_drivers_to_the_turning_side_of_a_shared_lane(tee, plain):
    aligned, _ = _approach_offsets(tee, share=1.0)
    plain, _ = plain
    assert all(len(v) > 50 for v in (*aligned.values(), *plain.values()))
    assert np.mean(aligned[RIGHT]) < -0.3  # right of the lane centre: the side of the turn
    assert abs(np.mean(aligned[STRAIGHT])) < 0.15  # going straight keeps the centre
    assert abs(np.mean(plain[RIGHT])) < 0.15


@pytest.mark.slow
def test_lane_change_parameters_drawn_per_vehicle_reach_sumo(plain):
    _, assertive = plain
    assert len(assertive) >= 10
    # SUMO reads the value back with 2 decimals
    assert all(float(sumo_value) == pytest.approx(drawn, abs=0.006) for drawn, sumo_value in assertive.values())
    assert len({round(d, 3) for d, _ in assertive.values()}) > 1


@pytest.mark.slow
def test_a_drawn_lateral_offset_holds_drivers_off_the_lane_centre_and_leaves_the_other_draws(tee):
    net, intersection = tee
    base = preset("small")
    plain = replace(base, traffic=replace(base.traffic, lane_change_share=0.0))
    offset = replace(plain, traffic=replace(plain.traffic, lateral_offset_share=1.0, lateral_offset_m_mean=0.4,
                                            lateral_offset_m_std=0.0))
    with sumo_session(net, 1, plain) as sumo:
        before, _ = plan_in_session(sumo, intersection, plain, 12, np.random.default_rng(1))
    seen: list[float] = []
    with sumo_session(net, 1, offset) as sumo:
        plans, _ = plan_in_session(sumo, intersection, offset, 12, np.random.default_rng(1))
        assert [replace(p, lat_alignment="") for p in plans] == [replace(p, lat_alignment="") for p in before]
        assert {p.lat_alignment for p in plans} == {"0.40"}
        add_demand(sumo, plans)
        length_m = sumo.lane.getLength("W2C_0")
        for _ in range(2500):
            sumo.simulationStep()
            for vid in sumo.vehicle.getIDList():
                if sumo.vehicle.getLaneID(vid) == "W2C_0" and 5.0 < length_m - sumo.vehicle.getLanePosition(vid) < 25.0:
                    seen.append(sumo.vehicle.getLateralLanePosition(vid))
            if sumo.simulation.getMinExpectedNumber() == 0:
                break
    assert len(seen) > 50 and np.median(seen) == pytest.approx(0.4, abs=0.05)  # left of the centre
