"""The ONNX contract (docs/onnx.md): the map JSON's schema, and a consumer built from the document alone
(examples/onnx_consumer.py: numpy and onnxruntime, no project import) gives the Predictor's probabilities."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from intent.features import FEATURE_SET_VERSION
from intent.model_config import PRETRAINED
from intent.predictor import Predictor
from netgen.intersection import MAP_SCHEMA_VERSION, Intersection
from netgen.load import load_intersection, load_intersections

ort = pytest.importorskip("onnxruntime", reason="the [deploy] extra (onnx, onnxruntime) is not installed")
jsonschema = pytest.importorskip("jsonschema", reason="the [dev] extra (jsonschema) is not installed")
pytestmark = pytest.mark.usefixtures("one_torch_thread")

REPO = Path(__file__).resolve().parents[1]
SCHEMA = REPO / "netgen" / "schema" / "intersection.schema.json"
CONSUMER = REPO / "examples" / "onnx_consumer.py"
DOC = REPO / "docs" / "onnx.md"
AV2 = REPO / ".." / "shared" / "realdata" / "av2"
LIBRARY_JUNCTION = REPO / "networks" / "synth" / "synth_0_060" / "net.net.xml"
# Runs the consumer with torch and the project's packages made unimportable: it must need neither.
GUARD = """
import importlib.abc, runpy, sys
class _Refuse(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in {"torch", "netgen", "intent", "simgen"}:
            raise ImportError(f"the reference consumer must not import {name}")
sys.meta_path.insert(0, _Refuse())
sys.argv = sys.argv[1:]
runpy.run_path(sys.argv[0], run_name="__main__")
"""


def _validator():
    schema = json.loads(SCHEMA.read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def _real_av2_map() -> Path:
    maps = sorted(AV2.glob("forecasting/*/log_map_archive_*.json"))
    if not maps:
        pytest.skip(f"real data not present: {AV2} (the repo's sibling ../shared/realdata)")
    return maps[0]


def test_the_schema_names_the_map_schema_version_and_the_doc_names_both_versions():
    schema = json.loads(SCHEMA.read_text())
    assert schema["properties"]["schema_version"]["const"] == MAP_SCHEMA_VERSION
    doc = DOC.read_text()
    assert f"feature set version {FEATURE_SET_VERSION}" in doc and f"schema_version {MAP_SCHEMA_VERSION}" in doc
    consumer = CONSUMER.read_text()
    assert f"FEATURE_SET_VERSION = {FEATURE_SET_VERSION}" in consumer
    assert f"MAP_SCHEMA_VERSION = {MAP_SCHEMA_VERSION}" in consumer


def test_library_map_jsons_validate_and_a_broken_one_does_not():
    validator = _validator()
    nets = sorted(REPO.glob("networks/*/*/net.net.xml"))
    assert len(nets) > 100
    # every 32nd of the library: roundabouts and splits, junctions cut from cities, synthetic ones (all 193
    # take about 40 s to read)
    for path in nets[::32]:
        doc = json.loads(load_intersection(path).to_json())
        errors = [e.message for e in validator.iter_errors(doc)]
        assert not errors, f"{path}: {errors[:3]}"
    doc = json.loads(load_intersection(LIBRARY_JUNCTION).to_json())
    doc["lanes"][0]["centerline_xy_m"] = [[0.0, 0.0]]  # one point is no line
    doc["goals"][0]["extra_field"] = 1  # a field the schema does not name: the schema must change with the model
    doc["schema_version"] = MAP_SCHEMA_VERSION + 1
    assert len(list(validator.iter_errors(doc))) == 3


def test_a_real_imported_map_json_validates():
    validator = _validator()
    for junction in load_intersections(_real_av2_map()):
        assert not [e.message for e in validator.iter_errors(json.loads(junction.to_json()))]


def _drive(junction: Intersection, lane_no: int, t0_s: float, rate_hz: float, speed_mps: float,
           with_heading: bool, jitter_s: float = 0.0) -> list[tuple]:
    """A vehicle along a virtual lane from 70 m before its goal line to 15 m past it, weaving 0.4 m: rows of
    (timestamp_s, x_m, y_m, heading_rad | None)."""
    lane = junction.lanes[lane_no]
    line = lane.centerline_xy_m
    s_vertex = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(line, axis=0), axis=1))])
    s0 = max(0.0, lane.exit_s_m - 70.0)
    s_end = min(s_vertex[-1], lane.exit_s_m + 15.0)
    n = int((s_end - s0) / speed_mps * rate_hz)
    rng = np.random.default_rng(lane_no)
    t = t0_s + np.arange(n) / rate_hz + rng.uniform(-jitter_s, jitter_s, n) * (np.arange(n) > 0)
    s = s0 + (t - t0_s) * speed_mps
    xy = np.stack([np.interp(s, s_vertex, line[:, 0]), np.interp(s, s_vertex, line[:, 1])], axis=1)
    tangent = np.gradient(xy, axis=0)
    normal = np.stack([-tangent[:, 1], tangent[:, 0]], axis=1) / np.linalg.norm(tangent, axis=1)[:, None]
    xy = xy + 0.4 * np.sin(s / 7.0)[:, None] * normal
    heading = np.arctan2(tangent[:, 1], tangent[:, 0])
    return [(round(float(a), 4), float(p[0]), float(p[1]), float(h) if with_heading else None)
            for a, p, h in zip(t, xy, heading)]


def _write_tracks(path: Path, junction: Intersection) -> None:
    """Three vehicles on three lanes, overlapping in time: 10 Hz with headings, 25 Hz without, 12 Hz jittered."""
    lanes = np.linspace(0, len(junction.lanes) - 1, 3).astype(int)
    vehicles = {"a": _drive(junction, lanes[0], 0.0, 10.0, 9.0, True),
                "b": _drive(junction, lanes[1], 1.3, 25.0, 7.0, False),
                "c": _drive(junction, lanes[2], 2.05, 12.0, 11.0, True, jitter_s=0.01)}
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["vehicle_id", "timestamp_s", "x_m", "y_m", "heading_rad"])
        for vid, rows in vehicles.items():
            for t, x, y, h in rows:
                w.writerow([vid, repr(t), repr(x), repr(y), "" if h is None else repr(h)])


def _predictor_rows(predictor: Predictor, junction: Intersection, tracks: Path) -> dict:
    from intent.track_files import read_tracks

    cols = read_tracks(tracks)
    stream = predictor.stream(junction)
    out, t = {}, cols["timestamp_s"]
    bounds = np.flatnonzero(np.r_[True, t[1:] != t[:-1], True])
    for a, b in zip(bounds[:-1], bounds[1:]):
        states = {cols["vehicle_id"][k]: (cols["x_m"][k], cols["y_m"][k],
                                          None if np.isnan(cols["heading_rad"][k]) else cols["heading_rad"][k])
                  for k in range(a, b)}
        for vid, p in stream.update(float(t[a]), states).items():
            out[vid, float(t[a])] = (p.state.value, p.exit_goal_id, list(p.goals.values()), list(p.lanes.values()))
    return out


@pytest.fixture(scope="module")
def pretrained_onnx(tmp_path_factory) -> Path:
    from intent.onnx_export import export_onnx

    if not PRETRAINED.is_file():
        pytest.skip(f"{PRETRAINED}: the pretrained model is not installed")
    out = tmp_path_factory.mktemp("onnx") / "maam.onnx"
    meta = export_onnx(PRETRAINED, out)
    assert meta["feature_set_version"] == str(FEATURE_SET_VERSION)
    return out


@pytest.fixture(scope="module")
def reachability_onnx(tmp_path_factory) -> tuple[Path, Path]:
    """(checkpoint, its ONNX export) of a small randomly initialised maam with the reachability goal features,
    scaled so that those two move the probabilities well above the contract's tolerance."""
    import torch
    from dataclasses import replace

    from intent.checkpoint import save_checkpoint
    from intent.config import resolve, with_train
    from intent.features import FeatureConfig
    from intent.model import build_model
    from intent.onnx_export import export_onnx

    features = FeatureConfig(reachability=True)
    config = replace(with_train(resolve("maam", None), window_steps=8), features=features)
    torch.manual_seed(0)
    model = build_model(config.model, features)
    for enc in (model.lane_encoder, model.goal_encoder):
        enc.std.fill_(10.0)
    model.goal_encoder.mean[9:], model.goal_encoder.std[9:] = 0.5, 0.25  # 0 and 1 become -2 and 2
    folder = tmp_path_factory.mktemp("reach")
    save_checkpoint(folder / "reach.pt", model, config)
    meta = export_onnx(folder / "reach.pt", folder / "reach.onnx")
    assert meta["goal_features"].endswith(",reach_on_lane,reach_by_lane_change")
    return folder / "reach.pt", folder / "reach.onnx"


def _run_consumer(tmp_path: Path, model: Path, map_json: Path, tracks: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", GUARD, str(CONSUMER), "--model", str(model), "--map", str(map_json),
                           "--tracks", str(tracks), "--out", str(tmp_path / "consumer.json")],
                          capture_output=True, text=True, cwd=tmp_path, timeout=120)


@pytest.mark.parametrize("model", ["pretrained", "reachability"])
@pytest.mark.parametrize("which", ["library", "real_av2"])
def test_the_reference_consumer_gives_the_predictors_probabilities(tmp_path, request, which, model):
    junction = (load_intersection(LIBRARY_JUNCTION) if which == "library" else
                load_intersections(_real_av2_map())[0])
    # every lane scored: skip_far_lanes drops lanes a vehicle can no longer drive, an approximation the
    # contract leaves to the consumer (docs/onnx.md)
    if model == "pretrained":
        onnx_path = request.getfixturevalue("pretrained_onnx")
        predictor = Predictor.pretrained(skip_far_lanes=False)
    else:  # goal_x [V, G, 11]: the consumer reads the columns from the metadata and computes the two
        checkpoint, onnx_path = request.getfixturevalue("reachability_onnx")
        predictor = Predictor.from_checkpoint(checkpoint, skip_far_lanes=False)
    map_json = tmp_path / "junction.json"
    junction.save(map_json)
    junction = Intersection.load(map_json)  # the map both sides read, to the JSON's 0.1 mm
    _write_tracks(tmp_path / "tracks.csv", junction)
    run = _run_consumer(tmp_path, onnx_path, map_json, tmp_path / "tracks.csv")
    assert run.returncode == 0, run.stderr
    got = json.loads((tmp_path / "consumer.json").read_text())
    assert got["goal_ids"] == [g.goal_id for g in junction.goals]
    assert got["lane_ids"] == [v.lane_id for v in junction.lanes]
    want = _predictor_rows(predictor, junction, tmp_path / "tracks.csv")
    rows = {(p["vehicle_id"], p["timestamp_s"]): p for p in got["predictions"]}
    assert len(want) > 200 and set(rows) == set(want)
    assert {p["state"] for p in rows.values()} == {"approaching", "inside", "exited"}
    worst = 0.0
    for key, (state, exit_goal, goals, lanes) in want.items():
        p = rows[key]
        assert (p["state"], p["exit_goal_id"]) == (state, exit_goal), key
        worst = max(worst, np.abs(np.subtract(p["goal_prob"], goals)).max(),
                    np.abs(np.subtract(p["lane_prob"], lanes)).max())
    assert worst <= 1e-5


def test_the_consumer_refuses_a_model_of_another_feature_set(tmp_path, pretrained_onnx):
    import onnx

    proto = onnx.load(str(pretrained_onnx))
    for p in proto.metadata_props:
        if p.key == "feature_set_version":
            p.value = str(FEATURE_SET_VERSION + 1)
    onnx.save(proto, str(tmp_path / "other.onnx"))
    junction = load_intersection(LIBRARY_JUNCTION)
    junction.save(tmp_path / "junction.json")
    _write_tracks(tmp_path / "tracks.csv", junction)
    run = _run_consumer(tmp_path, tmp_path / "other.onnx", tmp_path / "junction.json", tmp_path / "tracks.csv")
    assert run.returncode == 2
    assert run.stderr.strip().splitlines() == [
        f"onnx_consumer: error: {tmp_path / 'other.onnx'}: feature_set_version '{FEATURE_SET_VERSION + 1}'; this "
        f"consumer computes feature set {FEATURE_SET_VERSION} (docs/onnx.md)"]
    assert not (tmp_path / "consumer.json").exists()


@pytest.mark.parametrize("key, columns", [
    ("goal_features", "x_m,y_m,sin_rel_heading,cos_rel_heading,dist_m,dx_mps,dy_mps,drel_heading_radps,ddist_mps,"
                      "reach_on_lane"),
    ("lane_features", "s_m,d_m,sin_rel_heading,cos_rel_heading,ds_mps,dd_mps,drel_heading_radps,s_exit_m")],
    ids=["one_reach_column", "unknown_lane_column"])
def test_the_consumer_refuses_feature_columns_it_does_not_compute(tmp_path, pretrained_onnx, key, columns):
    import onnx

    proto = onnx.load(str(pretrained_onnx))
    (prop,) = [p for p in proto.metadata_props if p.key == key]
    prop.value = columns
    onnx.save(proto, str(tmp_path / "other.onnx"))
    junction = load_intersection(LIBRARY_JUNCTION)
    junction.save(tmp_path / "junction.json")
    _write_tracks(tmp_path / "tracks.csv", junction)
    run = _run_consumer(tmp_path, tmp_path / "other.onnx", tmp_path / "junction.json", tmp_path / "tracks.csv")
    assert run.returncode == 2
    assert run.stderr.strip().splitlines() == [
        f"onnx_consumer: error: {tmp_path / 'other.onnx'}: {key} {columns!r} are not columns this consumer "
        "computes (docs/onnx.md)"]
    assert not (tmp_path / "consumer.json").exists()


def test_a_vertex_foot_takes_the_earlier_segment_whatever_the_rounding():
    """Off the convex side of a centerline's vertex both its segments are nearest (a tie): the earlier one
    gives d and the tangent (docs/onnx.md), however the float rounding of the two distances falls (before,
    it fell to the later one for 21 of these 15,000 points)."""
    from intent.features import project_to_polylines

    rng = np.random.default_rng(0)
    later = 0
    for _ in range(300):  # arcs of random radius, length and place, rounded as a map JSON rounds them
        n = int(rng.integers(10, 80))
        angle = np.linspace(0.0, rng.uniform(0.3, 2.5), n)
        radius_m, offset_m = rng.uniform(5, 60), rng.uniform(-3000, 3000, 2)
        line = np.round(np.stack([radius_m * np.sin(angle), radius_m * (1.0 - np.cos(angle))], axis=1) + offset_m, 4)
        other = np.round(line[::-1] + rng.uniform(-80, 80, 2), 4)  # a second lane moves the projection's centre
        vertex = rng.integers(1, n - 1, 50)
        before, after = line[vertex] - line[vertex - 1], line[vertex + 1] - line[vertex]
        w = rng.uniform(0.05, 0.95, 50)[:, None]
        right = [np.stack([v[:, 1], -v[:, 0]], axis=1) / np.linalg.norm(v, axis=1)[:, None] for v in (before, after)]
        out = (1 - w) * right[0] + w * right[1]  # into the wedge between the two segments' outer normals
        xy = line[vertex] + rng.uniform(1.0, 40.0, (50, 1)) * out / np.linalg.norm(out, axis=1)[:, None]
        s, d, tangent = project_to_polylines(xy, np.stack([line, other]), np.ones((2, n - 1), dtype=bool))
        np.testing.assert_allclose(s[:, 0], np.cumsum(np.linalg.norm(np.diff(line, axis=0), axis=1))[vertex - 1],
                                   atol=1e-6)
        later += int(np.sum(~np.isclose(tangent[:, 0], np.arctan2(before[:, 1], before[:, 0]), atol=1e-9)))
    assert later == 0


def test_the_consumer_refuses_a_map_of_another_schema(tmp_path, pretrained_onnx):
    junction = load_intersection(LIBRARY_JUNCTION)
    doc = junction.to_dict()
    doc["schema_version"] = MAP_SCHEMA_VERSION + 1
    (tmp_path / "junction.json").write_text(json.dumps(doc))
    _write_tracks(tmp_path / "tracks.csv", junction)
    run = _run_consumer(tmp_path, pretrained_onnx, tmp_path / "junction.json", tmp_path / "tracks.csv")
    assert run.returncode == 2
    assert run.stderr.strip().splitlines() == [
        f"onnx_consumer: error: map schema_version {MAP_SCHEMA_VERSION + 1}; this consumer reads {MAP_SCHEMA_VERSION}"]


def _consumer_module():
    """examples/onnx_consumer.py as a module (it imports numpy and onnxruntime only)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("onnx_consumer", CONSUMER)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # where its dataclasses look their module up
    try:
        spec.loader.exec_module(module)
    finally:
        del sys.modules[spec.name]
    return module


def test_the_consumer_s_reachability_constants_are_the_rule_s():
    from netgen import reachability

    consumer = _consumer_module()
    assert (consumer.HALF_LANE_M, consumer.REACH_SCOPE_M, consumer.LANE_CHANGE_M) == (
        reachability.HALF_LANE_M, reachability.SCOPE_M, reachability.LANE_CHANGE_M)
    from intent.features import GOAL_FEATURES, GOAL_REACH_FEATURES, LANE_ENTRY_FEATURE, LANE_FEATURES

    assert (consumer.LANE_FEATURES, consumer.LANE_ENTRY_FEATURE) == (LANE_FEATURES, LANE_ENTRY_FEATURE)
    assert (consumer.GOAL_FEATURES, consumer.GOAL_REACH_FEATURES) == (GOAL_FEATURES, GOAL_REACH_FEATURES)


def _dataset_frames(junction: Intersection) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(xy [N, 2], heading [N], dist_to_entry_m [N]) of a fixture dataset's trajectories on every lane of
    `junction`, from 75 m before the entry (two lane changes left) to past the exit, with three variants:
    1.6 to 3 m off the centerline (between two lanes, or off the lane), driving the wrong way, heading unknown."""
    from tests.intent_fixtures import follow_lane

    rng = np.random.default_rng(0)
    tracks = [follow_lane(lane, rng, 0.5, start_before_entry_m=75.0, noise_m=0.0) for lane in junction.lanes]
    xy = np.concatenate([f["xy"] for f in tracks])
    heading, to_entry = (np.concatenate([f[k] for f in tracks]) for k in ("heading", "dist_to_entry"))
    side = rng.choice([-1.0, 1.0], len(xy)) * rng.uniform(1.6, 3.0, len(xy))
    off = xy + side[:, None] * np.stack([-np.sin(heading), np.cos(heading)], axis=1)
    return (np.concatenate([xy, off, xy, xy]), np.concatenate([heading, heading, heading + np.pi,
                                                               np.full(len(xy), np.nan)]), np.tile(to_entry, 4))


@pytest.mark.parametrize("which", ["library", "three_lane"])
def test_the_consumer_s_reachability_is_the_rule_s_on_a_fixture_dataset(tmp_path, which):
    """The two reachability features the consumer computes from the map JSON alone (docs/onnx.md) are
    netgen.reachability.reachable_exits on every frame: before the entry with lane changes left, inside, off
    every lane."""
    from netgen.reachability import reachable_exits
    from tests.test_reachability import three_lane_junction

    junction = load_intersection(LIBRARY_JUNCTION) if which == "library" else three_lane_junction()
    junction.save(tmp_path / "junction.json")
    junction = Intersection.load(tmp_path / "junction.json")
    consumer = _consumer_module()
    j = consumer.Junction(json.loads((tmp_path / "junction.json").read_text()))
    xy, heading, to_entry_m = _dataset_frames(junction)
    got = j.reachability(*j.project(xy), heading)  # [N, G, 2]
    on_lane, by_change = reachable_exits(junction, xy, heading)
    assert np.array_equal(got[..., 0], on_lane) and np.array_equal(got[..., 1], by_change)
    # the cases the rule has: a lane change still open, inside, no lane holding the frame
    before = to_entry_m > 0
    assert (by_change & ~on_lane)[before].any() and not (by_change & ~on_lane)[~before].any()
    assert on_lane[~before].any(axis=1).mean() > 0.5
    assert (~by_change.any(axis=1)).sum() > 10


def _staggered_junction() -> Intersection:
    """Two narrow approach lanes 2.4 m apart driving east, `a` (y = 0) entering at x = 0 towards exit e1,
    `b` (y = 2.4) already at x = -10 towards e2: a frame between them can be on both."""
    from netgen.geometry import resample_polyline
    from netgen.intersection import ControlType, DrivingSide, Entrance, ExitGoal, VirtualLane

    def lane(name, y_m, goal, entry_x_m):
        return VirtualLane(lane_id=f"{name}>{goal}", goal_id=goal, entrance_id="west", from_lane_id=name,
                           to_lane_id=goal, via_ids=(), centerline_xy_m=resample_polyline(
                               np.array([[-60.0, y_m], [50.0, y_m]]), 1.0),
                           entry_s_m=60.0 + entry_x_m, exit_s_m=100.0)

    goals = tuple(ExitGoal(goal_id=g, road_id=g, line_xy_m=np.array([[40.0, -2.0], [40.0, 4.0]]), heading_rad=0.0,
                           lane_count=1) for g in ("e1", "e2"))
    entrance = Entrance(entrance_id="west", road_id="west", line_xy_m=np.array([[0.0, -1.2], [0.0, 3.6]]),
                        heading_rad=0.0, lane_ids=("a", "b"))
    return Intersection(intersection_id="staggered", source="test", junction_ids=("j",),
                        control=ControlType.PRIORITY, driving_side=DrivingSide.RIGHT, center_xy_m=np.zeros(2),
                        outline_xy_m=np.zeros((1, 2)), entrances=(entrance,), goals=goals,
                        lanes=(lane("a", 0.0, "e1", 0.0), lane("b", 2.4, "e2", -10.0)))


@pytest.mark.parametrize("xy, on_lane, by_change", [
    ((-5.0, 1.0), {"e1"}, {"e1"}),               # before a's entry, 5 m left; b holds it but is past its own entry
    ((-45.0, 1.0), {"e1", "e2"}, {"e1", "e2"}),  # before both entries: both approach lanes hold it
    ((-45.0, -1.5), {"e1"}, {"e1", "e2"}),       # on a alone, 45 m left: one lane change, to b
    ((5.0, 1.0), {"e1", "e2"}, {"e1", "e2"}),    # past a's entry: the exits of both lanes holding it
])
def test_the_consumer_s_reachability_on_a_staggered_entry(tmp_path, xy, on_lane, by_change):
    from netgen.reachability import reachable_exits

    _staggered_junction().save(tmp_path / "junction.json")
    j = _consumer_module().Junction(json.loads((tmp_path / "junction.json").read_text()))
    point, heading = np.array([xy]), np.zeros(1)
    got = j.reachability(*j.project(point), heading)[0]  # [G, 2]
    names = [{g for g, on in zip(("e1", "e2"), column) if on} for column in got.T]
    assert names == [on_lane, by_change]
    rule = reachable_exits(Intersection.load(tmp_path / "junction.json"), point, heading)
    assert np.array_equal(got.T, np.concatenate(rule))
