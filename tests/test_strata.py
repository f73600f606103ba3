"""The strata library (issue 38 §5): long divided-road crossings, large signalised junctions and close
exits, each drawn the same for the same seed, each with its class's property measured on the built
net, each passing `netgen check`, and the shipped catalogue listing what is on disk."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest
from shapely.geometry import LineString

from netgen.cli import main as netgen_main
from netgen.sumo_net import read_intersection
from netgen.synth import junction_rng
from netgen.synth_strata import (_STREAM_OFFSET, STRATA_LAYOUTS, build_strata_junction, draw_strata_spec,
                                 plain_xml)

SHIPPED = Path(__file__).resolve().parents[1] / "networks" / "strata"


def _draw(layout: str, seed: int, index: int):
    return draw_strata_spec(junction_rng(seed, _STREAM_OFFSET[layout] + index), layout, "x")


@pytest.mark.parametrize("layout", STRATA_LAYOUTS)
def test_each_layout_is_drawn_the_same_for_the_same_seed_and_differently_for_another(layout):
    a, b = _draw(layout, 5, 2), _draw(layout, 5, 2)
    assert a.to_dict() == b.to_dict() and plain_xml(a) == plain_xml(b)
    assert plain_xml(_draw(layout, 5, 3)) != plain_xml(a)
    assert plain_xml(_draw(layout, 6, 2)) != plain_xml(a)


def _bytes(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir()) if p.is_file()}


def _built(tmp_path: Path, name: str) -> tuple[Path, dict]:
    """Junction `name` of the shipped library (seed 0) built afresh; the same bytes as the shipped one."""
    layout = {"dualx": "long_dual_crossing", "signal": "large_signalised", "slip": "close_exits"}[name.split("_")[0]]
    folder = build_strata_junction(layout, int(name.rsplit("_", 1)[1]), tmp_path, 0)
    assert folder.name == name and _bytes(folder) == _bytes(SHIPPED / name)
    return folder, json.loads((folder / "junction.json").read_text())


def _passes_netgen_check(folder: Path, junction: str, capsys) -> None:
    code = netgen_main(["check", str(folder / "net.net.xml"), "--junction", junction])
    out = capsys.readouterr().out
    assert code == 0, out
    assert "1 intersection(s), 0 with violations" in out


@pytest.mark.parametrize("name", ["dualx_0_003", "dualx_0_002"])  # road B undivided (2 nodes), divided (4)
def test_a_long_dual_crossing_has_inner_roads_of_20_to_60_m_and_is_one_intersection(name, tmp_path, capsys):
    import sumolib

    folder, meta = _built(tmp_path, name)
    nodes = set(meta["cluster_nodes"])
    assert len(nodes) == (2 if name == "dualx_0_003" else 4)
    net = sumolib.net.readNet(str(folder / "net.net.xml"))
    inner = [e for e in net.getEdges() if e.getFromNode().getID() in nodes and e.getToNode().getID() in nodes]
    assert inner and all(20.0 <= e.getLength() <= 60.0 for e in inner)
    # Longer than the multi-node library's medians (8 to 20 m) and than the 20 m joining rule.
    assert min(e.getLength() for e in inner) > 20.0
    it = read_intersection(folder / "net.net.xml", meta["junction"])
    inner_ids = {e.getID() for e in inner}
    assert not inner_ids & {g.goal_id for g in it.goals}  # no exit on an inner road
    assert it.junction_ids == tuple(sorted(nodes))
    _passes_netgen_check(folder, meta["junction"], capsys)


def _turn_deg(v) -> float:
    """Heading change over the connector, from the straight stretches either side of it."""
    xy, s = v.centerline_xy_m, np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(v.centerline_xy_m, axis=0),
                                                                                axis=1))])
    at = lambda q: np.array([np.interp(q, s, xy[:, 0]), np.interp(q, s, xy[:, 1])])  # noqa: E731
    d0, d1 = at(v.entry_s_m) - at(v.entry_s_m - 5.0), at(v.exit_s_m + 5.0) - at(v.exit_s_m)
    return math.degrees(math.remainder(math.atan2(d1[1], d1[0]) - math.atan2(d0[1], d0[0]), 2 * math.pi))


def test_a_large_signalised_junction_has_straight_and_left_connectors_of_60_to_90_m(tmp_path, capsys):
    folder, meta = _built(tmp_path, "signal_0_000")
    it = read_intersection(folder / "net.net.xml", "C")
    assert it.control.value == "traffic_light" and meta["cluster_nodes"] == ["C"]
    turns = {v.lane_id: _turn_deg(v) for v in it.lanes}
    long = [v.connector_m for v in it.lanes if turns[v.lane_id] > -45.0]
    right = [v.connector_m for v in it.lanes if turns[v.lane_id] <= -45.0]
    assert long and right and all(60.0 <= x <= 90.0 for x in long)
    # Wide arms: 2 to 4 lanes in, 2 to 3 out, the stop lines set back 36 to 45 m from the centre.
    params = meta["params"]
    assert all(2 <= n <= 4 for n in params["lanes_in"]) and all(36 <= s <= 45 for s in params["setback_m"])
    _passes_netgen_check(folder, "C", capsys)


@pytest.mark.parametrize("name, variant", [("slip_0_000", "slip_lane"), ("slip_0_012", "fork")])
def test_close_exits_have_two_goal_lines_within_a_few_metres(name, variant, tmp_path, capsys):
    folder, meta = _built(tmp_path, name)
    assert meta["params"]["variant"] == variant
    it = read_intersection(folder / "net.net.xml", meta["junction"])
    lines = {g.goal_id: LineString(g.line_xy_m) for g in it.goals}
    j = meta["params"]["to_arm"]
    pair = ("slip_out", f"A{j}_out") if variant == "slip_lane" else (f"A{j}_out1", f"A{j}_out2")
    assert lines[pair[0]].distance(lines[pair[1]]) <= 6.0
    # Every other pair of exits lies further apart: this one pair is the class's.
    others = [lines[a].distance(lines[b]) for a in lines for b in lines if a < b and {a, b} != set(pair)]
    assert min(others) > 6.0
    if variant == "slip_lane":
        # The slip road leaves the approach 45 to 70 m before the junction: its node D is in the cluster.
        assert "D" in it.junction_ids and 45.0 <= meta["params"]["slip_leaves_m"] <= 70.0
        via_slip = [v for v in it.lanes if v.goal_id == "slip_out"]
        assert via_slip and all("slip_0" in v.via_ids for v in via_slip)
    _passes_netgen_check(folder, meta["junction"], capsys)


def test_the_road_to_a_fork_is_one_lane_that_leads_on_to_both_branches(tmp_path):
    # Two lanes there, each leading to one branch, left paths that change lanes on 10 to 15 m of road:
    # SUMO's vehicles stalled and jumped there (slip_0_005: 11 of 13 paths driven, 17 tracks dropped).
    import sumolib
    from simgen.demand import changes_lanes_inside

    folder, meta = _built(tmp_path, "slip_0_012")
    j = meta["params"]["to_arm"]
    to_fork = sumolib.net.readNet(str(folder / "net.net.xml")).getEdge(f"A{j}_out")
    assert to_fork.getToNode().getID() == "F" and to_fork.getLaneNumber() == 1
    assert {c.getTo().getID() for c in to_fork.getLanes()[0].getOutgoing()} == {f"A{j}_out1", f"A{j}_out2"}
    it = read_intersection(folder / "net.net.xml", meta["junction"])
    assert not [v.lane_id for v in it.lanes if changes_lanes_inside(v.via_ids)]


def test_the_shipped_catalogue_lists_what_is_on_disk():
    doc = json.loads((SHIPPED / "catalogue.json").read_text())
    entries = doc["intersections"]
    assert doc["generator"] == "netgen strata"
    on_disk = {p.name for p in SHIPPED.iterdir() if p.is_dir()}
    assert {e["id"] for e in entries} == on_disk
    with open(SHIPPED / "catalogue.csv", newline="") as f:
        assert [r["id"] for r in csv.DictReader(f)] == [e["id"] for e in entries]
    for e in entries:
        meta = json.loads((SHIPPED / e["id"] / "junction.json").read_text())
        assert (SHIPPED / e["net"]).is_file() and meta["junction"] == e["junction"] and meta["layout"] == e["origin"]
        m = e["measure"]
        if e["origin"] == "long_dual_crossing":
            assert 20.0 <= m["inner_road_m"][0] <= m["inner_road_m"][1] <= 60.0
        elif e["origin"] == "large_signalised":
            assert 60.0 <= m["straight_left_connector_m"][0] <= m["straight_left_connector_m"][1] <= 90.0
        else:
            assert m["closest_exits_m"] <= 6.0
    # Split by intersection, every layout in every split.
    splits = {s: [e for e in entries if e["split"] == s] for s in ("train", "val", "test")}
    assert {s: len(v) for s, v in splits.items()} == {"train": 24, "val": 12, "test": 12}
    assert all({e["origin"] for e in v} == set(STRATA_LAYOUTS) for v in splits.values())


@pytest.mark.parametrize("prefix", ["dualx_0_00", "dualx_0_01", "signal", "slip"])  # a few seconds each
def test_every_shipped_junction_passes_netgen_checks_invariants(prefix):
    from netgen.check import catalogue_nets, check_map
    from netgen.load import load_intersections

    listed = [(net, j) for net, j in catalogue_nets(SHIPPED / "catalogue.json") if net.parent.name.startswith(prefix)]
    assert len(listed) == (10 if prefix == "dualx_0_00" else 6 if prefix == "dualx_0_01" else 16)
    maps = [load_intersections(net, j) for net, j in listed]  # each its own map: they share one frame
    assert [len(m) for m in maps] == [1] * len(listed)
    assert [v.line() for m in maps for v in check_map(m)] == []


def test_split_sizes_that_do_not_add_up_are_one_line_and_exit_2(tmp_path, capsys):
    assert netgen_main(["strata", "--out", str(tmp_path / "lib"), "--train", "1", "--no-progress"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "--train + --val + --test must be the 48 junctions built" in err
    assert not (tmp_path / "lib").exists()
