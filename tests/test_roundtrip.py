"""Round trips through the real-data importers: a map -> SUMO -> simgen -> the map's own track format -> import."""

from __future__ import annotations

import json

import numpy as np
import pytest

from intent.cli import main as intent_main
from intent.importers.interaction import read_track_file
from intent.studies.roundtrip import RoundTripConfig, compare_labels, round_trip
from lanelet2_fixtures import write_osm
from netgen.commonroad_map import read_commonroad_map
from netgen.errors import InputError
from netgen.geometry import arc_length_m
from netgen.importer import import_network
from netgen.lanegraph_net import read_lane_ids
from netgen.sumo_net import read_intersection
from simgen.cli import main as simgen_main
from simgen.dataset import Trajectory
from simgen.export import interaction_table
from test_import_commonroad import write_cross_scenario

import pyarrow.csv as pacsv
import sumolib


def _trajectory(tid: str, n: int, t0_s: float, kind: str = "car") -> Trajectory:
    t = t0_s + 0.1 * np.arange(n)
    xy = np.stack([10.0 + 8.0 * (t - t0_s), np.full(n, -1.75)], axis=1)
    return Trajectory(trajectory_id=tid, intersection_id="j", timestamp_s=t, xy_m=xy, heading_rad=np.full(n, 0.01),
                      speed_mps=np.full(n, 8.0), dist_to_entry_m=np.zeros(n), time_to_entry_s=np.zeros(n),
                      goal_id="g", lane_label_id="l", vehicle_class=kind, is_curved=False)


def test_interaction_csv_holds_each_trajectory_as_one_track_the_importer_reads_back(tmp_path):
    trajs = [_trajectory("j/v1", 30, 12.3), _trajectory("j/v2", 20, 40.0, kind="van")]
    table, names = interaction_table(trajs, 0.1)
    assert names == {"1": "j/v1", "2": "j/v2"}
    pacsv.write_csv(table, tmp_path / "vehicle_tracks_000.csv")
    tracks = read_track_file(tmp_path / "vehicle_tracks_000.csv", "s", dropped := {})
    assert not dropped and [t.track_id for t in tracks] == ["s/vehicle_tracks_000/1", "s/vehicle_tracks_000/2"]
    for src, got in zip(trajs, tracks):
        np.testing.assert_allclose(got.timestamp_s, src.timestamp_s, atol=1e-3)
        np.testing.assert_allclose(got.xy_m, src.xy_m, atol=1e-3)
        np.testing.assert_allclose(got.speed_mps, src.speed_mps, atol=1e-3)
    assert tracks[1].vehicle_class == "car"  # neither source format has a van


def test_labels_agree_when_the_imported_goal_and_lane_hold_the_simulated_lanelets():
    sim = {"a": {"intersection_id": "J0", "goal_lanelets": ["7"], "lane_lanelets": ["1", "7"]},
           "b": {"intersection_id": "J0", "goal_lanelets": ["8"], "lane_lanelets": ["1", "8"]},
           "c": {"intersection_id": "J0", "goal_lanelets": ["9"], "lane_lanelets": ["2", "9"]},
           "d": {"intersection_id": "J0", "goal_lanelets": ["9"], "lane_lanelets": ["2", "9"]},
           "e": {"intersection_id": "J0", "goal_lanelets": ["9"], "lane_lanelets": ["2", "9"]}}
    imp = {"a": [{"intersection_id": "j0", "goal_lanelets": ["7", "6"], "lane_lanelets": ["1", "7"]}],
           "b": [{"intersection_id": "j0", "goal_lanelets": ["9"], "lane_lanelets": ["1", "9"]}],
           "c": [{"intersection_id": "j0", "goal_lanelets": ["9"], "lane_lanelets": ["3", "9"]}],
           "e": [{"intersection_id": "j1", "goal_lanelets": ["4"], "lane_lanelets": ["3", "4"]}]}
    r = compare_labels(sim, imp, {"d": "no_exit_crossed"})
    assert r["outcomes"] == {"agree": 1, "goal_differs": 1, "lane_differs": 1, "dropped: no_exit_crossed": 1,
                             "kept_only_at_a_neighbour": 1}
    assert r["goal_agreement"] == pytest.approx(2 / 3) and r["lane_agreement"] == pytest.approx(1 / 3)
    assert r["disagreeing"] == ["b", "c"] and r["intersection_pairs"] == {"J0": "j0"}


def test_a_commonroad_map_becomes_one_sumo_junction_per_intersection_with_its_lanelets_named(tmp_path):
    scenario = write_cross_scenario(tmp_path / "cross.xml", [])
    net = import_network(scenario, tmp_path / "net")
    inter = read_intersection(net, "J0", include_uturns=False)
    lane_ids = read_lane_ids(tmp_path / "net")
    assert sorted(lane_ids[g.goal_id + "_0"] for g in inter.goals) == ["outE", "outN", "outS", "outW"]
    assert len(inter.lanes) == 12
    # SUMO's junction covers what the map's does: no road lane is cut back, each keeps its lanelet's line
    lanelets = read_commonroad_map(scenario).graph.lanes
    for lane in sumolib.net.readNet(str(net)).getEdge(inter.goals[0].goal_id).getLanes():
        centre = lanelets[lane_ids[lane.getID()]].centerline_xy_m
        assert lane.getLength() == pytest.approx(arc_length_m(centre)[-1], abs=0.1)
        np.testing.assert_allclose(lane.getShape()[0], centre[0], atol=0.05)


@pytest.mark.parametrize("source", ["lanelet2", "commonroad"])
def test_simulated_traffic_imported_back_keeps_its_labels(tmp_path, source):
    if source == "lanelet2":
        write_osm(map_path := tmp_path / "DR_TEST_FX.osm")
    else:
        map_path = write_cross_scenario(tmp_path / "cross.xml", [])
    r = round_trip(map_path, tmp_path / "rt", RoundTripConfig(trajectories=40))
    labels = r["labels"]
    assert labels["trajectories"] >= 40 and labels["kept_share"] >= 0.75
    assert labels["goal_agreement"] == 1.0 and labels["lane_agreement"] == 1.0
    # What the importer drops only misses the map's goal line by the last simulated frame's reach.
    assert set(r["dropped_by_track"]) <= {"no_exit_crossed"}
    if r["no_exit_crossed_short_of_goal_m"]:
        assert r["no_exit_crossed_short_of_goal_m"]["max"] < 1.5
    sim, imp = r["model"]["simulated_kept"], r["model"]["imported"]
    assert sim["trajectories"] == imp["trajectories"]
    assert imp["goal_recall_ci95"][0] <= sim["goal_recall"] <= imp["goal_recall_ci95"][1]
    report = json.loads((tmp_path / "rt" / "sim" / "manifest.json").read_text())
    assert report["config"]["run"]["noise"]["enabled"] is False
    # the same export from the command line
    assert simgen_main(["export", "--data", str(tmp_path / "rt" / "sim"), "--map", str(map_path),
                        "--out", str(tmp_path / "cli")]) == 0
    assert any((tmp_path / "cli").rglob("track_ids.json"))


def test_a_map_of_another_format_is_one_line_and_exit_code_2(tmp_path, capsys):
    (tmp_path / "city.xodr").write_text("<OpenDRIVE/>")
    with pytest.raises(InputError, match="city.xodr: tracks go beside a Lanelet2 .* or CommonRoad"):
        round_trip(tmp_path / "city.xodr", tmp_path / "rt")
    assert intent_main(["roundtrip", str(tmp_path / "city.xodr"), "--out", str(tmp_path / "rt")]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1
