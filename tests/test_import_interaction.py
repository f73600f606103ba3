"""`intent import interaction` on a Lanelet2 intersection with tracks built in code (known labels), and bad input."""

from __future__ import annotations

import csv
import re
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from intent.importers.cli import main
from intent.importers.interaction import import_interaction, read_track_file
from netgen.lanelet2_map import read_lanelet2
from lanelet2_fixtures import (ARMS, CENTER_XY_M, STEP_S, _drive, build_tracks, centerline, connector_lanelet_id,
                               in_lanelet_id, out_lanelet_id, write_osm, write_scenario, write_tracks_csv)
from netgen.errors import InputError
from netgen.geometry import wrap_angle
from netgen.projection import TransverseMercator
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


# --- The TAF-BW variant of the format: a georeferenced map, tracks in metres from meta_data.csv's origin
# (scaled spherical Mercator), capitalised agent types, columns in another order, box axes for psi, a
# frame counter that stalls, tracks cut off inside the junction.

TAF_ORIGIN_DEG = (49.0, 8.4)
TAF_ORIGIN_XY_M = CENTER_XY_M - np.array([150.0, 100.0])  # the origin lies well off the junction
TAF_TYPES = {"car": "Car", "truck": "Truck", "pedestrian/bicycle": "Bike", "hovercraft": "Hovercraft"}
CUT_INSIDE_ID, STALLED_ID = 300, 3  # a S->N car seen until 15 m into the junction; a car whose frame_id stalls


def write_taf_variant(root: Path) -> tuple[Path, Path, list]:
    """maps/<name>.osm at 49 N, recorded_trackfiles/<name>/{vehicle_tracks_000.csv, meta_data.csv}; truth."""
    from netgen.projection import ScaledMercator
    utm0, merc = TransverseMercator.utm_at(0.0, 0.0), ScaledMercator(*TAF_ORIGIN_DEG)
    name = "k000_2020-01-01"
    write_osm(root / "maps" / f"{name}.osm")

    def georeference(m: re.Match) -> str:
        xy = utm0.forward(np.array([float(m[1])]), np.array([float(m[2])])) - TAF_ORIGIN_XY_M
        lat, lon = merc.inverse(xy)
        return f'lat="{lat[0]:.11f}" lon="{lon[0]:.11f}"'

    osm = root / "maps" / f"{name}.osm"
    osm.write_text(re.sub(r'lat="([-0-9.e]+)" lon="([-0-9.e]+)"', georeference, osm.read_text()))
    truth = build_tracks()
    cut = _drive(centerline("S", "N"), 15.0, 75.0, np.random.default_rng(5), 0.1)  # the entry is at 60 m
    truth.append(type(truth[0])(CUT_INSIDE_ID, "car", cut, frame0=900, entrance_arm="S", exit_arm="N"))
    folder = root / "recorded_trackfiles" / name
    folder.mkdir(parents=True)
    rows = []
    for t in truth:
        d = np.gradient(t.xy_m, axis=0) / STEP_S
        axis = wrap_angle(np.arctan2(d[:, 1], d[:, 0]))
        axis = np.where(axis > np.pi / 2, axis - np.pi, np.where(axis < -np.pi / 2, axis + np.pi, axis))
        frames = t.frame0 + np.arange(len(t.xy_m))
        if t.track_id == STALLED_ID:
            frames[10:13] = frames[10]  # the counter stalls for three rows; the time runs on
        for i, (p, v, h) in enumerate(zip(t.xy_m - TAF_ORIGIN_XY_M, d, axis)):
            rows.append([t.track_id, frames[i], 100 * (t.frame0 + i), TAF_TYPES[t.agent_type], v[0], v[1], h, 4.5, 1.8,
                         f"2020-01-01 12:00:{i % 60:02d}.000", p[0], p[1]])
    with open(folder / "vehicle_tracks_000.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["track_id", "frame_id", "timestamp_ms", "agent_type", "vx", "vy", "psi_rad", "length", "width",
                    "time", "x", "y"])
        w.writerows([f"{v:.4f}" if isinstance(v, float) else v for v in r] for r in rows)
    (folder / "meta_data.csv").write_text("id,frameRate_hz,locationId,originLat,originLon\n"
                                          f"000,10,K000,{TAF_ORIGIN_DEG[0]},{TAF_ORIGIN_DEG[1]}\n")
    return root / "maps", root / "recorded_trackfiles", truth


def test_taf_variant_is_read_and_labelled(tmp_path):
    """Every movement labelled as driven, in the tracks' own frame (x = 0 at the origin), and the car cut
    off 15 m into the junction kept with the exit it was headed for; the rest dropped for their reasons."""
    maps, tracks, truth = write_taf_variant(tmp_path)
    out = tmp_path / "data"
    m = import_interaction(maps, tracks, out)
    (iid,) = m.ids_in("all")
    trajs = {int(t.trajectory_id.rsplit("/", 1)[1]): t for t in trajectories(read_frames(out, iid))}
    assert len(trajs) == 25
    by_id = {t.track_id: t for t in truth}
    for tid, t in trajs.items():
        f = by_id[tid]
        assert t.goal_id == f"x{out_lanelet_id(f.exit_arm)}", tid
        assert t.lane_label_id == f"{in_lanelet_id(f.entrance_arm)}>{out_lanelet_id(f.exit_arm)}", tid
        # in the tracks' frame: each kept point is a recorded one (the CSV rounds to 0.1 mm)
        gap_m = np.linalg.norm(t.xy_m[:, None] + TAF_ORIGIN_XY_M - f.xy_m[None], axis=2).min(axis=1)
        assert gap_m.max() < 1e-3, tid
        step = np.gradient(t.xy_m, axis=0)
        moving = np.abs(wrap_angle(t.heading_rad - np.arctan2(step[:, 1], step[:, 0])))
        assert np.median(moving) < 0.1, tid  # psi was a box axis: the heading is the way it moves
    assert trajs[CUT_INSIDE_ID].dist_to_entry_m[-1] < -10.0 and STALLED_ID in trajs
    assert m.dropped == {"not_a_vehicle": 1, "unknown_agent_type": 1, "no_exit_crossed": 1, "outside_map": 1}
    from simgen.validate import validate
    assert validate(out).problems == []


def test_meta_data_names_the_origin_per_file(tmp_path):
    from intent.importers.interaction import track_origin
    files = [tmp_path / "vehicle_tracks_000.csv", tmp_path / "vehicle_tracks_001.csv"]
    assert track_origin(tmp_path, files) is None  # no meta_data.csv: the INTERACTION convention
    (tmp_path / "meta_data.csv").write_text("id,originLat,originLon\n000,49.0,8.4\n001,49.0,8.4\n")
    assert track_origin(tmp_path, files) == (49.0, 8.4)
    (tmp_path / "meta_data.csv").write_text("id,originLat,originLon\n000,49.0,8.4\n001,49.1,8.4\n")
    with pytest.raises(InputError, match="2 different origins"):
        track_origin(tmp_path, files)
    (tmp_path / "meta_data.csv").write_text("id,originLat,originLon\n000,49.0,8.4\n")
    with pytest.raises(InputError, match="no row with id 001"):
        track_origin(tmp_path, files)


def test_unknown_projection_is_one_line(tmp_path, capsys):
    maps, tracks, _ = write_scenario(tmp_path)
    err = _bad(tmp_path, ["import", "interaction", "--maps", str(maps), "--tracks", str(tracks), "--out",
                          str(tmp_path / "o"), "--projection", "gauss"], capsys)
    assert "--projection" in err and "mercator" in err
    err = _bad(tmp_path, ["import", "interaction", "--maps", str(maps), "--tracks", str(tracks), "--out",
                          str(tmp_path / "o"), "--projection", "mercator"], capsys)
    assert "names no origin" in err
