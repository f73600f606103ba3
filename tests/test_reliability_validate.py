"""`simgen validate` fails on what a dataset does not hold, and bad files give one line and exit code 2.

Small hand-made datasets (tests/intent_fixtures.py), rewritten as simgen or `intent import` output;
each test copies one and breaks one thing.
"""

from __future__ import annotations

import json
import shutil
import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from conftest import junction
from intent_fixtures import fixture_junctions, trajectory_columns, write_fixture_dataset
from netgen.errors import InputError
from simgen.cli import main
from simgen.config import NoiseConfig, RunConfig
from simgen.dataset import frames_table, read_frames, shard_path, write_shard
from simgen.library import stable_seed
from simgen.validate import check_map, target_possible

# Fixture sizes, one trajectory per virtual lane: t3a 6 and x4a 12 (train), x4v 12 (val), y3t 6 (test).
# The fixture's recorded states carry 0.1 m and 0.02 rad of noise: the run says so.
RUN = RunConfig(preset="small", trajectories_train=12, trajectories_val=12, trajectories_test=6, min_per_intersection=4,
                noise=NoiseConfig(enabled=True, position_std_m=0.1, heading_std_rad=0.02))
TARGETS = {"train": 6, "val": 12, "test": 6}  # RUN.target_for(split, intersections in the split)


def _manifest(data: Path) -> dict:
    return json.loads((data / "manifest.json").read_text())


def _write_manifest(data: Path, manifest: dict) -> None:
    (data / "manifest.json").write_text(json.dumps(manifest))


def _edit(data: Path, change: Callable[[dict], None]) -> Path:
    manifest = _manifest(data)
    change(manifest)
    _write_manifest(data, manifest)
    return data


def _claims(data: Path, iid: str) -> dict:
    """What a generator states about a shard it wrote: its counts, from the shard and the map."""
    table = read_frames(data, iid)
    first = table.group_by("trajectory_id").aggregate([("is_curved", "max"), ("lane_label_id", "min")])
    curved = sum(first.column("is_curved_max").to_pylist())
    return {"trajectories": first.num_rows, "frames": table.num_rows, "curved": curved,
            "straight": first.num_rows - curved, "virtual_lanes": len(fixture_junctions()[iid][0].lanes),
            "virtual_lanes_driven": len(set(first.column("lane_label_id_min").to_pylist()))}


def _column(data: Path, iid: str, name: str) -> np.ndarray:
    return pq.read_table(shard_path(data, iid)).column(name).to_numpy().copy()


def _set_columns(data: Path, iid: str, **columns: np.ndarray) -> None:
    """Rewrite one shard with some columns replaced (their types kept)."""
    table = pq.read_table(shard_path(data, iid))
    for name, values in columns.items():
        k = table.schema.get_field_index(name)
        table = table.set_column(k, table.schema.field(k), pa.array(values, table.schema.field(k).type))
    pq.write_table(table, shard_path(data, iid))


@pytest.fixture(scope="module")
def simgen_data(tmp_path_factory) -> Path:
    """The fixture dataset as `simgen run` would have written it with RUN."""
    data = write_fixture_dataset(tmp_path_factory.mktemp("simgen") / "data", n_per_lane=1)
    manifest = _manifest(data)
    config = {"run": json.loads(json.dumps(RUN.to_dict())), "networks": "networks"}  # what validate reads of it
    manifest.update(generator="simgen", config=config, seed=RUN.seed, dropped={})
    for iid, info in manifest["intersections"].items():
        info.update(_claims(data, iid), target=TARGETS[info["split"]], seed=stable_seed(RUN.seed, iid), dropped={},
                    surplus=0, sim_time_s=120.0, junction="C", net="net.net.xml")
    _write_manifest(data, manifest)
    return data


@pytest.fixture(scope="module")
def imported_data(tmp_path_factory) -> Path:
    """The fixture dataset as `intent import` would have written it (split "all", no run target)."""
    data = write_fixture_dataset(tmp_path_factory.mktemp("imported") / "data", n_per_lane=1)
    for iid in fixture_junctions():  # an importer records the track as it is: the truth
        _set_columns(data, iid, x_m=_column(data, iid, "x_true_m"), y_m=_column(data, iid, "y_true_m"),
                     heading_rad=_column(data, iid, "heading_true_rad"))
    manifest = _manifest(data)
    manifest.update(generator="intent import interaction", generator_version="0.3.0", seed=None,
                    config={"intersections_without_tracks": []}, dropped={"no_exit_crossed": 2})
    for iid, info in manifest["intersections"].items():
        info.update(_claims(data, iid), split="all", source="fixture.osm",
                    goals=len(fixture_junctions()[iid][0].goals))
    _write_manifest(data, manifest)
    return data


@pytest.fixture(params=["simgen", "imported"])
def data(request, tmp_path) -> Path:
    """A private copy of either dataset, free to break."""
    source = request.getfixturevalue(f"{request.param}_data")
    return Path(shutil.copytree(source, tmp_path / request.param))


def _fails(data: Path, capsys, expect: str) -> None:
    assert main(["validate", str(data)]) == 1
    err = capsys.readouterr().err
    assert any(expect in line for line in err.splitlines() if line.startswith("simgen validate: FAIL")), err


def test_both_kinds_of_hand_made_dataset_pass(data, capsys):
    assert main(["validate", str(data)]) == 0, capsys.readouterr().err
    assert "OK" in capsys.readouterr().out


# --- the folder against the manifest -------------------------------------------------------------

def test_zero_intersections_fails(data, capsys):
    for sub in ("frames", "maps"):
        shutil.rmtree(data / sub)
    _fails(_edit(data, lambda m: m.update(intersections={})), capsys, "manifest.json: lists no intersections")


def test_a_shard_the_manifest_does_not_list_fails(data, capsys):
    # a failed run's leftover: shard and map written, the manifest never updated
    _fails(_edit(data, lambda m: m["intersections"].pop("y3t")), capsys, "y3t.parquet: not listed in the manifest")


def test_a_map_the_manifest_does_not_list_fails(data, capsys):
    (data / "frames" / "y3t.parquet").unlink()  # killed between the map and the shard
    _fails(_edit(data, lambda m: m["intersections"].pop("y3t")), capsys, "y3t.json: not listed in the manifest")


@pytest.mark.parametrize("missing", ["frames/x4v.parquet", "maps/x4v.json"])
def test_a_listed_file_that_is_missing_fails(data, capsys, missing):
    (data / missing).unlink()
    _fails(data, capsys, f"{missing}: missing")


@pytest.mark.parametrize("leftover", ["frames/.t3a.parquet.k2j4.tmp", "maps/.t3a.json.x81b.tmp",
                                      ".manifest.json.aa1.tmp"])
def test_the_temporary_of_an_unfinished_write_fails(data, capsys, leftover):
    (data / leftover).write_bytes(b"half")
    _fails(data, capsys, f"{leftover}: ")


# --- what the manifest claims against the files --------------------------------------------------

@pytest.mark.parametrize(("key", "expect"), [
    ("curved", "curved in the shard"), ("straight", "straight in the shard"),
    ("virtual_lanes", "virtual lanes in the map"), ("virtual_lanes_driven", "virtual lanes driven in the shard"),
    ("trajectories", "trajectories, the manifest says"), ("frames", "frames, the manifest says")])
def test_a_count_the_shard_does_not_hold_fails(data, capsys, key, expect):
    _fails(_edit(data, lambda m: m["intersections"]["x4a"].update({key: m["intersections"]["x4a"][key] + 1})),
           capsys, expect)


def test_imported_goals_must_be_the_maps(imported_data, tmp_path, capsys):
    data = Path(shutil.copytree(imported_data, tmp_path / "d"))
    _fails(_edit(data, lambda m: m["intersections"]["t3a"].update(goals=5)), capsys, "3 goals in the map")


def test_curved_and_straight_must_add_up(data, capsys):
    def change(m):
        m["intersections"]["x4a"].update(curved=m["intersections"]["x4a"]["curved"] + 1)
        m["intersections"]["x4a"].update(straight=m["intersections"]["x4a"]["straight"] - 1)
    _fails(_edit(data, change), capsys, "curved in the shard")


def test_a_trajectory_id_in_two_shards_fails(data, capsys):
    table = pq.read_table(shard_path(data, "y3t"))
    ids = [f"t3a-{int(t.split('-')[1]):04d}" for t in table.column("trajectory_id").to_pylist()]
    pq.write_table(table.set_column(table.schema.get_field_index("trajectory_id"), "trajectory_id",
                                    [ids]), shard_path(data, "y3t"))
    _fails(data, capsys, "is also in t3a")


def test_a_missing_count_fails(data, capsys):
    _fails(_edit(data, lambda m: m["intersections"]["x4v"].pop("virtual_lanes_driven")), capsys,
           "intersection x4v: lacks virtual_lanes_driven")


def test_a_split_of_another_kind_fails(simgen_data, imported_data, tmp_path, capsys):
    sim = Path(shutil.copytree(simgen_data, tmp_path / "s"))
    _fails(_edit(sim, lambda m: m["intersections"]["y3t"].update(split="all")), capsys, "split 'all' is not one of")
    imp = Path(shutil.copytree(imported_data, tmp_path / "i"))
    _fails(_edit(imp, lambda m: m["intersections"]["y3t"].update(split="test")), capsys, "split 'test' is not one of")


def test_imported_intersections_without_tracks_are_not_listed_with_some(imported_data, tmp_path, capsys):
    data = Path(shutil.copytree(imported_data, tmp_path / "d"))
    _fails(_edit(data, lambda m: m["config"].update(intersections_without_tracks=["x4a"])), capsys,
           "x4a is listed both with and without tracks")


# --- a simgen manifest against its run ------------------------------------------------------------

@pytest.fixture
def sim(simgen_data, tmp_path) -> Path:
    return Path(shutil.copytree(simgen_data, tmp_path / "sim"))


def test_dropped_per_intersection_adds_up_to_the_total(sim, capsys):
    def change(m):
        m["intersections"]["t3a"]["dropped"] = {"collision": 2}
        m["intersections"]["x4v"]["dropped"] = {"collision": 1, "teleport": 1}
        m["dropped"] = {"collision": 3, "teleport": 1}
    assert main(["validate", str(_edit(sim, change))]) == 0, capsys.readouterr().err
    _fails(_edit(sim, lambda m: m.update(dropped={"collision": 2, "teleport": 1})), capsys,
           "is not the sum over the intersections")


def test_targets_of_one_split_differ(sim, capsys):
    # the resume that mixed targets of two library sizes
    _fails(_edit(sim, lambda m: m["intersections"]["t3a"].update(target=3)), capsys,
           "split train: intersections with different targets")


def test_a_target_the_run_config_does_not_give(sim, capsys):
    _fails(_edit(sim, lambda m: m["config"]["run"].update(trajectories_val=40)), capsys,
           "split val: target 12 is not what the run's configuration gives")


def test_a_run_may_stop_short_of_its_target_but_then_leaves_nothing_over(sim, capsys):
    def short(m):  # targets of 8: t3a (6 driven lanes) stopped at 6, e.g. at sim_time_cap_s
        m["config"]["run"].update(trajectories_train=16)
        for iid in ("t3a", "x4a"):
            m["intersections"][iid].update(target=8)
    assert main(["validate", str(_edit(sim, short))]) == 0, capsys.readouterr().err
    _fails(_edit(sim, lambda m: m["intersections"]["t3a"].update(surplus=2)), capsys,
           "6 trajectories, short of its target 8, yet 2 surplus dropped")


def test_more_trajectories_than_the_target_and_the_driven_lanes_fails(sim, capsys):
    iid = "t3a"
    junction_, _ = fixture_junctions()[iid]
    write_shard(sim, junction_, frames_table(trajectory_columns(junction_, np.random.default_rng(1), 2, 0.04)))
    _fails(_edit(sim, lambda m: m["intersections"][iid].update(_claims(sim, iid))), capsys,
           "12 trajectories, more than its target 6")


def test_a_seed_that_is_not_the_runs_fails(sim, capsys):
    _fails(_edit(sim, lambda m: m["intersections"]["y3t"].update(seed=7)), capsys, "is not the run's seed for it")


def test_a_simulation_past_the_time_cap_fails(sim, capsys):
    _fails(_edit(sim, lambda m: m["intersections"]["y3t"].update(sim_time_s=RUN.sim_time_cap_s + 10)), capsys,
           "beyond the run's sim_time_cap_s")


def test_target_possible_is_target_for_over_the_split_sizes():
    for total in range(0, 40):
        for minimum in (0, 1, 4):
            for lo in (1, 2, 5):
                for hi in (lo, lo + 2, 30, float("inf")):
                    top = int(hi) if hi != float("inf") else max(lo, total) + 3
                    cfg = RunConfig(trajectories_train=total, min_per_intersection=minimum)
                    given = {cfg.target_for("train", n) for n in range(lo, top + 1)}
                    for target in range(0, 45):
                        assert target_possible(target, total, minimum, lo, hi) == (target in given), \
                            (target, total, minimum, lo, hi)


# --- a run that did not finish ----------------------------------------------------------------------

FIXTURE_NETS = {f"{iid}/net.net.xml": "0" * 64 for iid in ("t3a", "x4a", "x4v", "y3t")}


def test_a_run_that_did_not_make_every_intersection_of_its_library_fails(sim, capsys):
    library = {"catalogue_sha256": "0" * 64, "nets_sha256": FIXTURE_NETS, "intersections": ["t3a", "x4a", "x4v", "y3t"]}
    assert main(["validate", str(_edit(sim, lambda m: m["config"].update(library=library)))]) == 0, \
        capsys.readouterr().err
    _fails(_edit(sim, lambda m: m["config"]["library"]["intersections"].append("z5t")), capsys,
           "manifest.json: unfinished: 1 of the 5 intersections its run was to make are missing (z5t)")


def test_a_manifest_from_before_the_ids_lists_one_intersection_a_network_at_least(sim, capsys):
    # the killed run of the review: two networks hashed, one intersection written
    library = {"catalogue_sha256": "0" * 64, "nets_sha256": FIXTURE_NETS}
    assert main(["validate", str(_edit(sim, lambda m: m["config"].update(library=library)))]) == 0, \
        capsys.readouterr().err
    _fails(_edit(sim, lambda m: m["config"]["library"]["nets_sha256"].update({"z5t/net.net.xml": "1" * 64})),
           capsys, "manifest.json: unfinished: lists 4 intersections, its run read 5 network files")


@pytest.mark.slow
def test_a_run_with_a_failed_intersection_does_not_validate_until_it_is_complete(tmp_path, capsys):
    # two intersections of one network file: only the ids the run recorded tell that one is missing
    lib = tmp_path / "lib"
    junction(lib / "tee", "tee", [("E", 80, 0, 1, 1), ("W", -80, 0, 1, 1), ("S", 0, -80, 1, 1)])
    catalogue = [{"id": "a_tee", "net": "tee/tee.net.xml", "junction": "C", "split": "train"},
                 {"id": "b_tee", "net": "tee/tee.net.xml", "junction": "NOPE", "split": "train"}]
    (lib / "catalogue.json").write_text(json.dumps(catalogue))
    out = tmp_path / "data"
    run = ["run", "--networks", str(lib), "--out", str(out), "--preset", "small", "--trajectories-train", "4",
           "--min-per-intersection", "2", "--sim-time-cap-s", "120"]
    assert main(run) == 1  # b_tee failed: no junction NOPE
    capsys.readouterr()
    _fails(out, capsys, "unfinished: 1 of the 2 intersections its run was to make are missing (b_tee)")


# --- the recorded columns the model reads -----------------------------------------------------------

def _rows_of_second_trajectory(ids: np.ndarray) -> slice:
    starts = np.flatnonzero(np.r_[True, ids[1:] != ids[:-1]])
    return slice(int(starts[1]), int(starts[2]))


def _changed(col: dict, name: str, rows, change) -> dict:
    values = col[name].copy()
    values[rows] = change(values[rows])
    return {name: values}


def _bit_flip(values: np.ndarray, bit: int) -> np.ndarray:
    return (values.view(np.uint64) ^ np.uint64(1 << bit)).view(np.float64)


CORRUPTIONS = {  # name: (change(columns) -> the columns replaced, what validate says)
    "500 m on y_m, 100 rows": (lambda c: _changed(c, "y_m", slice(300, 400), lambda v: v + 500.0),
                               "x_m, y_m: the recorded position jumps 500 m"),
    "an exponent bit of y_m, 351 rows": (lambda c: _changed(c, "y_m", slice(300, 651), lambda v: _bit_flip(v, 60)),
                                         "rows outside the map's extent by up to"),
    "3 m on one x_m": (lambda c: _changed(c, "x_m", 500, lambda v: v + 3.0), "x_m, y_m: 1 rows up to 3"),
    "heading_rad of 40 rad": (lambda c: _changed(c, "heading_rad", slice(500, 520), lambda v: v * 0 + 40.0),
                              "heading_rad: 20 rows beyond +-2 pi"),
    "heading_rad turned round": (lambda c: _changed(c, "heading_rad", slice(500, 520), lambda v: v + np.pi),
                                 "heading_rad: 20 rows up to 3.14 rad from the true heading"),
    "a late last frame": (lambda c: _changed(c, "timestamp_s", _rows_of_second_trajectory(c["trajectory_id"]).stop - 1,
                                             lambda v: v + 1.0),
                          "timestamp_s: 1 steps not their frames' 0.04 s each (first: 1.04 s"),
    "dist_to_entry_m off by 40 m": (lambda c: _changed(c, "dist_to_entry_m", 500, lambda v: v + 40.0),
                                    "dist_to_entry_m: jumps 39.7 m after"),
    "time_to_entry_s of another entry": (
        lambda c: _changed(c, "time_to_entry_s", _rows_of_second_trajectory(c["trajectory_id"]), lambda v: v + 2.0 *
                           (np.arange(len(v)) > len(v) // 2)), "its entry instant (timestamp_s + time_to_entry_s) moves by 2"),
    "a NaN dist_to_entry_m": (lambda c: _changed(c, "dist_to_entry_m", 500, lambda v: v * np.nan),
                              "column dist_to_entry_m has non-finite values"),
}


@pytest.mark.parametrize("corruption", list(CORRUPTIONS))
def test_a_corrupted_recorded_column_fails(data, capsys, corruption):
    change, expect = CORRUPTIONS[corruption]
    col = {n: _column(data, "x4a", n) for n in ("trajectory_id", "x_m", "y_m", "heading_rad", "timestamp_s",
                                                 "speed_mps", "dist_to_entry_m", "time_to_entry_s")}
    _set_columns(data, "x4a", **change(col))
    _fails(data, capsys, f"x4a.parquet: {expect}" if expect.startswith("column") else expect)


def test_a_speed_spike_fails_a_simgen_dataset_not_an_imported_one(simgen_data, imported_data, tmp_path, capsys):
    # SUMO's speeds change smoothly; a tracker's (or differenced positions') need not
    for source in (simgen_data, imported_data):
        data = Path(shutil.copytree(source, tmp_path / source.parent.name))
        _set_columns(data, "x4a", **_changed({"speed_mps": _column(data, "x4a", "speed_mps")}, "speed_mps", 500,
                                             lambda v: v + 8.0))
        if source is simgen_data:
            _fails(data, capsys, "x4a.parquet: speed_mps: changes by 8 m/s in 0.04 s")
        else:
            assert main(["validate", str(data)]) == 0, capsys.readouterr().err


# --- the map's geometry ------------------------------------------------------------------------------

def _edit_map(data: Path, iid: str, change: Callable[[dict], None]) -> Path:
    path = data / "maps" / f"{iid}.json"
    m = json.loads(path.read_text())
    change(m)
    path.write_text(json.dumps(m))
    return data


def _moved(m: dict, dx_m: float, parts: tuple[str, ...] = ("goals", "entrances", "lanes")) -> None:
    """Every point of the map's `parts` (and, for the whole map, its centre and outline) dx_m east."""
    def shift(points):
        return [[x + dx_m, y] for x, y in points] if points and isinstance(points[0], list) else \
            [points[0] + dx_m, points[1]]
    for key in ("center_xy_m", "outline_xy_m"):
        if key in parts:
            m[key] = shift(m[key])
    for key, field in (("goals", "line_xy_m"), ("entrances", "line_xy_m"), ("lanes", "centerline_xy_m")):
        if key in parts:
            for item in m[key]:
                item[field] = shift(item[field])


def test_a_lane_cut_to_one_point_fails(data, capsys):
    def cut(m):
        m["lanes"][2]["centerline_xy_m"] = m["lanes"][2]["centerline_xy_m"][:1] * 2
    lane = json.loads((data / "maps" / "x4v.json").read_text())["lanes"][2]["lane_id"]
    _fails(_edit_map(data, "x4v", cut), capsys,
           f"x4v.json: virtual lane {lane}: centerline_xy_m has 1 distinct point(s), at least 2 needed")


def test_the_whole_map_moved_1000_km_fails(data, capsys):
    parts = ("center_xy_m", "outline_xy_m", "goals", "entrances", "lanes")
    _fails(_edit_map(data, "y3t", lambda m: _moved(m, 1e6, parts)), capsys,
           "y3t.parquet: x_m, y_m: 795 rows outside the map's extent by up to 1e+06 m")


def test_the_lanes_and_goals_moved_away_from_their_junction_fail(data, capsys):
    _fails(_edit_map(data, "t3a", lambda m: _moved(m, 500.0)), capsys,
           "t3a.json: goal out0 is 500 m from the junction's outline")


def test_a_lane_that_crosses_its_goal_line_far_from_it_fails(data, capsys):
    def swap(m):  # lane 0 now leads to the goal of the lane of another exit
        other = next(v for v in m["lanes"] if v["goal_id"] != m["lanes"][0]["goal_id"])
        m["lanes"][0]["goal_id"] = other["goal_id"]
    _fails(_edit_map(data, "x4a", swap), capsys, "crosses its goal line")


@pytest.mark.parametrize(("change", "expect"), [
    (lambda j: replace(j, outline_xy_m=j.outline_xy_m * np.nan), "outline_xy_m has non-finite coordinates"),
    (lambda j: replace(j, center_xy_m=np.array([np.inf, 0.0])), "center_xy_m [inf, 0.0] is not a finite x, y point"),
    (lambda j: replace(j, goals=(replace(j.goals[0], line_xy_m=j.goals[0].line_xy_m[[0, 0]]), *j.goals[1:])),
     "goal out0: line_xy_m has 1 distinct point(s)"),
    (lambda j: replace(j, lanes=(replace(j.lanes[0], entry_s_m=j.lanes[0].exit_s_m + 1), *j.lanes[1:])),
     "do not fit 0 <= entry <= exit <= its length"),
    (lambda j: replace(j, lanes=(replace(j.lanes[0], centerline_xy_m=np.zeros(0)), *j.lanes[1:])),
     "centerline_xy_m is not a list of x, y points (shape (0,))"),
])
def test_check_map_names_what_is_wrong_with_the_geometry(change, expect):
    j, _ = fixture_junctions()["t3a"]
    assert check_map("m.json", j) == []
    problems = check_map("m.json", change(j))
    assert len(problems) == 1 and problems[0].startswith("m.json: ") and expect in problems[0], problems


# --- tracebacks that are one line and exit code 2 ---------------------------------------------------

def _one_line_exit_2(argv: list[str], capsys, expect: str) -> None:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("simgen: error:") and expect in err[0], err


@pytest.mark.parametrize(("manifest", "expect"), [
    ([], "malformed manifest: a JSON array, expected an object"),
    ({"intersections": None}, "malformed manifest: 'intersections' is null, expected an object"),
    ({"intersections": {"../evil": {"split": "train"}}}, "intersection id '../evil' is not file-name safe"),
    ({"intersections": {"t3a": "train"}}, "malformed manifest: intersection t3a is not an object with a split"),
    ({"dropped": None}, "malformed manifest: 'dropped' is null"),
    ({"step_length_s": float("nan")}, "malformed manifest: step_length_s nan is not a positive number"),
])
@pytest.mark.parametrize("command", ["validate", "stats"])
def test_a_malformed_manifest_is_one_line(simgen_data, tmp_path, capsys, manifest, expect, command):
    data = Path(shutil.copytree(simgen_data, tmp_path / "d"))
    if isinstance(manifest, dict):
        manifest = {**_manifest(data), **manifest}
    _write_manifest(data, manifest)
    _one_line_exit_2([command, str(data)], capsys, f"{data / 'manifest.json'}: {expect}")


def test_an_unsafe_id_is_an_input_error_for_library_callers_too(tmp_path):
    with pytest.raises(InputError, match=r"intersection id '\.\./x' is not file-name safe"):
        shard_path(tmp_path, "../x")
    with pytest.raises(InputError, match="not file-name safe"):
        shard_path(tmp_path, ".hidden")  # hidden names are the temporaries of a write


def test_stats_on_a_truncated_shard_is_one_line(simgen_data, tmp_path, capsys):
    data = Path(shutil.copytree(simgen_data, tmp_path / "d"))
    shard = shard_path(data, "x4v")
    shard.write_bytes(shard.read_bytes()[: shard.stat().st_size // 2])
    _one_line_exit_2(["stats", str(data)], capsys, f"{shard}: unreadable Parquet shard")


def test_a_net_whose_edges_name_no_junction_is_one_line(tmp_path, capsys):
    net = junction(tmp_path / "nets", "tee", [("E", 80, 0, 1, 1), ("W", -80, 0, 1, 1), ("S", 0, -80, 1, 1)])
    tree = ET.parse(net)
    for j in tree.getroot().findall("junction"):
        tree.getroot().remove(j)
    tree.write(net)
    assert tree.getroot().findall("edge")
    out = tmp_path / "out"
    _one_line_exit_2(["run", "--networks", str(net.parent), "--out", str(out), "--preset", "small"], capsys,
                     f"{net}: malformed SUMO network (edges end at 4 node(s) without a <junction> element")
    assert not out.exists()


def test_stats_on_a_missing_shard_is_one_line(simgen_data, tmp_path, capsys):
    data = Path(shutil.copytree(simgen_data, tmp_path / "d"))
    shard_path(data, "x4v").unlink()
    _one_line_exit_2(["stats", str(data)], capsys, f"{shard_path(data, 'x4v')}: shard missing")


def test_a_track_cut_off_inside_the_junction_passes_if_recorded_not_if_simulated(simgen_data, imported_data, tmp_path,
                                                                                  capsys):
    # A sensor view may end inside the junction; a simulated vehicle is always followed to its goal line.
    from simgen.label import project_to_polyline

    inter = fixture_junctions()["x4a"][0]
    lanes = {v.lane_id: v for v in inter.lanes}
    for source in (simgen_data, imported_data):
        data = Path(shutil.copytree(source, tmp_path / source.parent.name))
        table = pq.read_table(shard_path(data, "x4a"))
        rows = _rows_of_second_trajectory(table.column("trajectory_id").to_numpy())
        lane = lanes[table.column("lane_label_id")[rows.start].as_py()]
        xy = np.stack([table.column(c).to_numpy()[rows] for c in ("x_true_m", "y_true_m")], axis=1)
        s_m, _, _ = project_to_polyline(xy, lane.centerline_xy_m)
        cut = rows.start + int(np.argmax(s_m > (lane.entry_s_m + lane.exit_s_m) / 2))  # halfway through the junction
        keep = np.r_[np.arange(cut), np.arange(rows.stop, table.num_rows)]
        pq.write_table(table.take(pa.array(keep)), shard_path(data, "x4a"))
        _edit(data, lambda m: m["intersections"]["x4a"].update(frames=len(keep)))
        if source is simgen_data:
            _fails(data, capsys, "never crosses the goal line of")
        else:
            assert main(["validate", str(data)]) == 0, capsys.readouterr().err
