"""`intent import interaction` on a Lanelet2 intersection with tracks built in code (known labels), and bad input."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from intent.importers.cli import main
from intent.importers.interaction import import_interaction, read_track_file
from netgen.lanelet2_map import read_lanelet2
from lanelet2_fixtures import (ARMS, connector_lanelet_id, in_lanelet_id, out_lanelet_id, write_osm,
                               write_scenario, write_tracks_csv)
from simgen.dataset import FRAME_SCHEMA, read_frames, read_manifest, read_map, trajectories

REALDATA = Path(__file__).resolve().parents[1] / ".." / "shared" / "realdata"
SCENARIO = "DR_TEST_Intersection_FX"


@pytest.fixture(scope="module")
def imported(tmp_path_factory):
    root = tmp_path_factory.mktemp("fx")
    maps, tracks, truth = write_scenario(root)
    out = root / "data"
    assert main(["import", "interaction", "--maps", str(maps), "--tracks", str(tracks), "--out", str(out)]) == 0
    return out, {t.track_id: t for t in truth}


def test_labels_match_what_each_vehicle_did(imported):
    out, truth = imported
    manifest = read_manifest(out)
    assert manifest.generator == "intent import interaction" and manifest.step_length_s == pytest.approx(0.1)
    (iid,) = manifest.ids_in("all")
    assert manifest.intersections[iid]["split"] == "all"
    trajs = trajectories(read_frames(out, iid))
    assert len(trajs) == 24  # 12 movements x 2 vehicles
    inter = read_map(out, iid)
    for t in trajs:
        f = truth[int(t.trajectory_id.rsplit("/", 1)[1])]
        assert t.goal_id == f"x{out_lanelet_id(f.exit_arm)}"
        assert t.lane_label_id == f"{in_lanelet_id(f.entrance_arm)}>{out_lanelet_id(f.exit_arm)}"
        assert inter.lanes[inter.lane_index(t.lane_label_id)].via_ids == (str(connector_lanelet_id(f.entrance_arm, f.exit_arm)),)
        straight = ARMS.index(f.exit_arm) == (ARMS.index(f.entrance_arm) + 2) % 4
        assert t.is_curved == (not straight)
        assert t.vehicle_class == ("car" if f.agent_type == "car" else "truck")
        assert t.dist_to_entry_m[0] > 30.0 and t.dist_to_entry_m[-1] < 0  # seen well before, kept until past the exit
        assert t.time_to_entry_s[0] > 0 and np.all(np.diff(t.time_to_entry_s) < 0)
        assert np.allclose(np.diff(t.timestamp_s), 0.1)


def test_frames_follow_schema_for_real_data(imported):
    out, _ = imported
    (iid,) = read_manifest(out).ids_in("all")
    table = pq.read_table(out / "frames" / f"{iid}.parquet")
    assert table.schema.equals(FRAME_SCHEMA)
    cols = table.to_pydict()
    assert cols["x_true_m"] == cols["x_m"] and cols["heading_true_rad"] == cols["heading_rad"]
    assert all(v is not None for v in cols["lane_label_id"])


def test_each_frame_names_the_lane_it_is_on(imported):
    """Approach frames lie on the entrance lanelet, whose connectors reach the three other arms; in the
    junction on the connector the vehicle took; past the goal line on its exit lanelet."""
    from simgen.stats import open_exits
    out, truth = imported
    (iid,) = read_manifest(out).ids_in("all")
    table = read_frames(out, iid)
    cols = table.to_pydict()
    for k, tid in enumerate(cols["trajectory_id"]):
        f = truth[int(tid.rsplit("/", 1)[1])]
        lane, d = cols["source_lane_id"][k], cols["dist_to_entry_m"][k]
        if d > 1.0:
            assert lane == str(in_lanelet_id(f.entrance_arm)), (tid, d)
        elif d < -1.0:
            assert lane in (str(connector_lanelet_id(f.entrance_arm, f.exit_arm)), str(out_lanelet_id(f.exit_arm))), (tid, d)
    before = np.array(cols["dist_to_entry_m"]) > 1.0
    assert set(open_exits(table.column("source_lane_id").filter(before), read_map(out, iid))) == {3}


def test_import_passes_simgen_validate(imported):
    from simgen.validate import validate
    report = validate(imported[0])
    assert report.problems == [], report.problems[:3]


def test_unmatchable_tracks_are_counted_per_reason(imported):
    out, _ = imported
    assert read_manifest(out).dropped == {"not_a_vehicle": 1, "unknown_agent_type": 1, "no_exit_crossed": 1,
                                          "outside_map": 1, "timestamps_out_of_order": 1}


def test_missing_connector_drops_only_its_movement(tmp_path):
    maps, tracks, _ = write_scenario(tmp_path)
    write_osm(maps / f"{SCENARIO}.osm", drop_lanelets=(connector_lanelet_id("S", "N"),))
    m = import_interaction(maps, tracks, tmp_path / "data")
    assert sum(v["trajectories"] for v in m.intersections.values()) == 22
    assert m.dropped["no_lane_fits"] == 2  # the two S->N vehicles: no virtual lane leads there


def _bad(tmp_path, argv: list[str], capsys) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and err.startswith("intent: error: ")
    return err


def test_bad_input_one_line_exit_2(tmp_path, capsys):
    maps, tracks, truth = write_scenario(tmp_path / "ok")
    out = tmp_path / "out"
    # missing column
    write_tracks_csv(tmp_path / "nocol" / SCENARIO / "vehicle_tracks_000.csv", truth, drop_column="psi_rad")
    err = _bad(tmp_path, ["import", "interaction", "--maps", str(maps), "--tracks", str(tmp_path / "nocol"), "--out", str(out)], capsys)
    assert "missing columns psi_rad" in err
    # a track folder whose map is not there
    write_tracks_csv(tmp_path / "other" / "DR_OTHER" / "vehicle_tracks_000.csv", truth)
    err = _bad(tmp_path, ["import", "interaction", "--maps", str(maps), "--tracks", str(tmp_path / "other"), "--out", str(out)], capsys)
    assert "do not match" in err
    # a map without intersections
    write_osm(tmp_path / "roads" / f"{SCENARIO}.osm", only_roads=True)
    err = _bad(tmp_path, ["import", "interaction", "--maps", str(tmp_path / "roads"), "--tracks", str(tracks), "--out", str(out)], capsys)
    assert "no intersection found" in err
    # every track off the map
    moved = [type(t)(t.track_id, t.agent_type, t.xy_m + 10000.0, t.frame0) for t in truth]
    write_tracks_csv(tmp_path / "far" / SCENARIO / "vehicle_tracks_000.csv", moved, with_bad_order=False)
    err = _bad(tmp_path, ["import", "interaction", "--maps", str(maps), "--tracks", str(tmp_path / "far"), "--out", str(out)], capsys)
    assert "do not match" in err
    assert not out.exists()  # nothing half-written
    # an existing dataset is not replaced silently
    assert main(["import", "interaction", "--maps", str(maps), "--tracks", str(tracks), "--out", str(out)]) == 0
    capsys.readouterr()
    err = _bad(tmp_path, ["import", "interaction", "--maps", str(maps), "--tracks", str(tracks), "--out", str(out)], capsys)
    assert "--overwrite" in err
    assert main(["import", "interaction", "--maps", str(maps), "--tracks", str(tracks), "--out", str(out), "--overwrite"]) == 0


def test_interaction_format_sample_lies_on_its_map():
    """The real format sample: UTM at (0, 0) puts its car (y = 2.5) inside lanelet 20 (bounds y = 1 and 4)."""
    base = REALDATA / "interaction-format"
    if not base.exists():
        pytest.skip(f"real data not present: {base} (the repo's sibling ../shared/realdata)")
    m = read_lanelet2(base / "maps" / "TestScenarioForScripts.osm")
    dropped: dict[str, int] = {}
    tracks = read_track_file(base / "recorded_trackfiles" / "TestScenarioForScripts" / "vehicle_tracks_000.csv", "T", dropped)
    assert len(tracks) == 2 and dropped == {}
    for track, lanelet in zip(sorted(tracks, key=lambda t: t.track_id), ("20", "21")):
        lane = m.graph.lanes[lanelet]
        lo = min(lane.left_xy_m[:, 1].min(), lane.right_xy_m[:, 1].min())
        hi = max(lane.left_xy_m[:, 1].max(), lane.right_xy_m[:, 1].max())
        assert np.all((track.xy_m[:, 1] > lo) & (track.xy_m[:, 1] < hi))
        travel = lane.centerline_xy_m[-1] - lane.centerline_xy_m[0]
        assert travel @ (track.xy_m[-1] - track.xy_m[0]) > 0  # the lanelet points the way its car drives
    lane20 = m.graph.lanes["20"]
    assert lane20.right_xy_m[:, 1] == pytest.approx(1.0, abs=0.01) and lane20.left_xy_m[:, 1] == pytest.approx(4.0, abs=0.01)
