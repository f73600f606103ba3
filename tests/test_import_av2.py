"""`intent import av2` on the real Argoverse 2 samples in ../shared/realdata/av2 (skipped where absent)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from intent.importers.av2 import find_sources, read_av2_map, read_scenario_tracks, read_sensor_tracks
from intent.importers.cli import main
from intent.importers.matching import _DEPTH
from simgen.dataset import read_frames, read_manifest, read_map, trajectories

AV2 = Path(__file__).resolve().parents[1] / ".." / "shared" / "realdata" / "av2"
KNOWN_REASONS = set(_DEPTH) | {"not_a_vehicle", "unknown_agent_type", "no_intersection_in_map"}


@pytest.fixture(scope="module")
def av2_dir() -> Path:
    if not AV2.exists():
        pytest.skip(f"real data not present: {AV2} (the repo's sibling ../shared/realdata)")
    return AV2


@pytest.fixture(scope="module")
def imported(av2_dir, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("av2") / "data"
    assert main(["import", "av2", "--logs", str(av2_dir), "--out", str(out)]) == 0
    return out


def test_cuboids_land_in_the_city_frame(av2_dir):
    """The ego vehicle's own cuboid, composed with its pose, sits on the pose (within the axle-centre offset)."""
    src = next(s for s in find_sources(av2_dir) if s.tracks_path.name == "annotations_with_ego.feather")
    tracks = read_sensor_tracks(src, include_ego=False, dropped={})
    ego = next(t for t in tracks if t.agent_type == "EGO_VEHICLE")
    import pyarrow.feather as feather
    pose = feather.read_table(src.poses_path).to_pydict()
    by_t = dict(zip(np.array(pose["timestamp_ns"]) * 1e-9, zip(pose["tx_m"], pose["ty_m"])))
    ref = np.array([by_t[t] for t in ego.timestamp_s])
    assert np.max(np.linalg.norm(ego.xy_m - ref, axis=1)) < 3.0
    step = np.diff(ego.xy_m, axis=0)
    moving = np.linalg.norm(step, axis=1) > 0.3
    travel = np.arctan2(step[moving, 1], step[moving, 0])
    err = np.angle(np.exp(1j * (travel - ego.heading_rad[1:][moving])))
    assert np.median(np.abs(err)) < np.radians(10)  # the composed yaw points where it drives


def test_map_lanes_and_connectors(av2_dir):
    for src in find_sources(av2_dir):
        graph = read_av2_map(src.map_path)
        raw = json.loads(src.map_path.read_text())["lane_segments"]
        assert all(raw[k]["lane_type"] in ("VEHICLE", "BUS") for k in graph.lanes)
        assert all(lane.is_connector == raw[k]["is_intersection"] for k, lane in graph.lanes.items())


def test_import_counts_and_labels(imported):
    m = read_manifest(imported)
    assert m.generator == "intent import av2"
    assert set(m.dropped) <= KNOWN_REASONS
    n = sum(v["trajectories"] for v in m.intersections.values())
    assert n >= 30  # the README: roughly 30 vehicles traverse an intersection across the logs
    assert {v["split"] for v in m.intersections.values()} == {"all"}
    seen = set()
    for iid in m.ids_in("all"):
        inter = read_map(imported, iid)
        goals = {g.goal_id for g in inter.goals}
        for t in trajectories(read_frames(imported, iid)):
            assert t.trajectory_id not in seen
            seen.add(t.trajectory_id)
            assert t.goal_id in goals
            lane = inter.lanes[inter.lane_index(t.lane_label_id)]
            assert lane.goal_id == t.goal_id
            assert t.dist_to_entry_m[-1] < 0  # inside the junction at its end (first seen before it or not)
    assert len(seen) == n


def test_each_frame_names_a_lane_of_its_own_path(imported, av2_dir):
    """Before the entry a frame is on an entrance lane of the junction (never a stub for a cropped lane)
    or unknown; past it, on the connectors of its matched virtual lane or its exit lane."""
    m = read_manifest(imported)
    named_before = 0
    for iid in m.ids_in("all"):
        inter = read_map(imported, iid)
        entrances = {v.from_lane_id for v in inter.lanes}
        cols = read_frames(imported, iid).to_pydict()
        for lane_id, label, d in zip(cols["source_lane_id"], cols["lane_label_id"], cols["dist_to_entry_m"]):
            if lane_id is None:
                continue
            assert not lane_id.endswith(("^", "$"))
            v = inter.lanes[inter.lane_index(label)]
            if d > 2.0:
                assert lane_id in entrances, (iid, lane_id)
                named_before += 1
            elif d < -2.0:
                assert lane_id in (*v.via_ids, v.to_lane_id), (iid, lane_id)
    assert named_before > 300  # most approach frames are on a mapped entrance lane


def test_import_passes_simgen_validate(imported):
    from simgen.validate import validate
    report = validate(imported)
    assert report.problems == [], report.problems[:3]


def test_every_virtual_lane_runs_through_intersection_segments(av2_dir):
    from intent.importers.av2 import av2_intersections
    from intent.importers.config import Av2ImportConfig
    src = find_sources(av2_dir)[0]
    raw = json.loads(src.map_path.read_text())["lane_segments"]
    for inter in av2_intersections(src, Av2ImportConfig()):
        assert {v.goal_id for v in inter.lanes} == {g.goal_id for g in inter.goals}
        for v in inter.lanes:
            # ... or a lane under 20 m between two junctions, which makes them one intersection
            gaps = [c for c in v.via_ids if not raw[c]["is_intersection"]]
            assert not gaps or inter.meta["cluster"] == "nodes"
            assert v.entry_s_m == pytest.approx(50.0, abs=1.0)


def _segment(xy, *, succ=(), pred=(), junction=False) -> dict:
    """An AV2 lane segment 3.5 m wide around the polyline `xy`, in the log archives' JSON layout."""
    xy = np.asarray(xy, dtype=float)
    t = np.gradient(xy, axis=0)
    n = np.stack([-t[:, 1], t[:, 0]], 1) / np.linalg.norm(t, axis=1)[:, None]  # left normals
    pts = lambda a: [{"x": float(x), "y": float(y), "z": 0.0} for x, y in a]
    return {"lane_type": "VEHICLE", "is_intersection": junction, "left_lane_boundary": pts(xy + 1.75 * n),
            "right_lane_boundary": pts(xy - 1.75 * n), "successors": list(succ), "predecessors": list(pred)}


def test_a_connector_whose_predecessor_is_named_only_from_the_other_end_keeps_its_real_entrance(tmp_path):
    # E leads to a straight connector S and a right turn R. E names both as successors, but S lists no
    # predecessor, as log archives often do: S must still start at E, not at a stub beside it.
    from netgen.lanegraph import build_intersections
    arc = [(20 * np.sin(a), -20 + 20 * np.cos(a)) for a in np.linspace(0, np.pi / 2, 9)]
    segments = {"1": _segment([(-60, 0), (0, 0)], succ=(2, 3)),
                "2": _segment([(0, 0), (20, 0)], succ=(4,), junction=True),
                "3": _segment(arc, succ=(5,), pred=(1,), junction=True),
                "4": _segment([(20, 0), (80, 0)]),
                "5": _segment([(20, -20), (20, -80)], pred=(3,))}
    path = tmp_path / "log_map_archive_test.json"
    path.write_text(json.dumps({"lane_segments": segments, "pedestrian_crossings": {}, "drivable_areas": {}}))
    graph = read_av2_map(path)
    assert graph.lanes["2"].predecessors == ("1",) and graph.lanes["4"].predecessors == ("2",)
    [inter] = build_intersections(graph, source="test", id_prefix="t")
    assert [e.lane_ids for e in inter.entrances] == [("1",)]
    assert sorted(v.lane_id for v in inter.lanes) == ["1>4", "1>5"]


def test_the_real_archives_hold_no_stub_entrance_beside_a_real_one(av2_dir):
    from intent.importers.av2 import av2_intersections
    from intent.importers.config import Av2ImportConfig
    for src in find_sources(av2_dir):
        graph = read_av2_map(src.map_path)
        for k, lane in graph.lanes.items():
            assert all(k in graph.lanes[p].successors for p in lane.predecessors)
            assert all(k in graph.lanes[q].predecessors for q in lane.successors)
        for inter in av2_intersections(src, Av2ImportConfig(), graph):
            stubs = [v for v in inter.lanes if v.from_lane_id.endswith("^")]
            assert all(not graph.lanes[v.via_ids[0]].predecessors for v in stubs)


def test_forecasting_scenario_tracks(av2_dir):
    src = next(s for s in find_sources(av2_dir) if s.kind == "scenario")
    dropped: dict[str, int] = {}
    tracks = read_scenario_tracks(src, dropped)
    assert len(tracks) > 5 and dropped.get("not_a_vehicle", 0) > 0
    for t in tracks:
        assert np.allclose(np.diff(t.timestamp_s), 0.1)


def test_not_an_av2_folder(tmp_path, capsys):
    assert main(["import", "av2", "--logs", str(tmp_path), "--out", str(tmp_path / "o")]) == 2
    assert "no Argoverse 2 logs" in capsys.readouterr().err
