"""`intent predict` reads real recordings directly, through the importers' readers: INTERACTION-layout
track files with their Lanelet2 map (TAF-BW's variant too: the map about meta_data.csv's origin) and
Argoverse 2 sensor logs and forecasting scenarios; the exits it names are those the importers label."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from intent.cli import main
from intent.track_files import load_junction, track_source
from tests.lanelet2_fixtures import out_lanelet_id, write_scenario
from tests.test_import_interaction import CUT_INSIDE_ID, write_taf_variant

pytestmark = pytest.mark.usefixtures("one_torch_thread")
REALDATA = Path(__file__).resolve().parents[1] / ".." / "shared" / "realdata"
TAF = REALDATA / "taf-bw"
AV2 = REALDATA / "av2"
TAF_RECORDING = "k729_2022-03-16"
AV2_LOG = "3b3570b4-7b0b-3268-a571-b0889dbf40b6"  # Miami, annotations with the ego vehicle


def _real(path: Path) -> Path:
    if not path.exists():
        pytest.skip(f"real data not present: {path} (the repo's sibling ../shared/realdata)")
    return path


def _predict(tmp_path: Path, map_path: Path, tracks: Path, *extra: str) -> dict[str, str]:
    """Run intent predict; {vehicle_id: the exit its "exited" row names}."""
    out = tmp_path / "pred.parquet"
    assert main(["predict", "--map", str(map_path), "--tracks", str(tracks), "--out", str(out), "--no-progress",
                 *extra]) == 0
    wide = pq.read_table(tmp_path / "pred.wide.parquet").to_pylist()
    assert wide, "no predictions: the tracks do not lie on the map"
    return {r["vehicle_id"]: r["exit_goal_id"] for r in wide if r["state"] == "exited"}


def _goals(data: Path, iid: str) -> dict[str, str]:
    """{vehicle id: its labelled exit} at one intersection of an imported dataset (trajectory ids are
    `<intersection>/<track id>`)."""
    from simgen.dataset import read_frames, trajectories

    return {t.trajectory_id.removeprefix(f"{iid}/"): t.goal_id for t in trajectories(read_frames(data, iid))}


def _imported_goals(data: Path) -> dict[str, str]:
    """{trajectory id: its labelled exit} of an imported dataset."""
    from simgen.dataset import read_manifest

    out = {}
    for iid in read_manifest(data).ids_in("all"):
        out.update(_goals(data, iid))
    return out


def test_a_built_interaction_file_is_predicted_with_every_vehicles_exit(tmp_path):
    maps, recorded, truth = write_scenario(tmp_path / "in")
    tracks = recorded / "DR_TEST_Intersection_FX" / "vehicle_tracks_000.csv"
    assert track_source(tracks) == "interaction"
    exits = _predict(tmp_path, maps / "DR_TEST_Intersection_FX.osm", tracks)
    want = {f"DR_TEST_Intersection_FX/vehicle_tracks_000/{t.track_id}": f"x{out_lanelet_id(t.exit_arm)}"
            for t in truth if t.exit_arm is not None and t.agent_type in ("car", "truck")}
    assert {v: exits.get(v) for v in want} == want


def test_a_built_taf_bw_file_is_predicted_on_its_map_about_the_origin(tmp_path, capsys):
    """The georeferenced map is projected about meta_data.csv's origin, as the importer projects it; loaded
    on its own (the INTERACTION convention) it lies nowhere near the tracks."""
    maps, recorded, truth = write_taf_variant(tmp_path / "in")
    tracks = recorded / "k000_2020-01-01" / "vehicle_tracks_000.csv"
    map_path = maps / "k000_2020-01-01.osm"
    exits = _predict(tmp_path, map_path, tracks)
    want = {f"k000_2020-01-01/vehicle_tracks_000/{t.track_id}": f"x{out_lanelet_id(t.exit_arm)}" for t in truth
            if t.exit_arm is not None and t.agent_type in ("car", "truck") and t.track_id != CUT_INSIDE_ID}
    assert len(want) == 24 and {v: exits.get(v) for v in want} == want  # the one cut off inside crosses no exit
    assert "tracks not read: not_a_vehicle 1, unknown_agent_type 1" in capsys.readouterr().out
    from netgen.load import load_intersection

    here = load_junction(map_path, tracks).center_xy_m  # the junction lies 150 m east, 100 m north of the origin
    assert np.abs(here - [150.0, 100.0]).max() < 0.01
    assert np.abs(load_intersection(map_path).center_xy_m - here).max() > 100.0


def test_real_taf_bw_recording_gives_the_importers_exits(tmp_path):
    """A TAF-BW recording read directly: the vehicles the importer keeps exit where it labels them."""
    from intent.importers.interaction import import_interaction

    folder = _real(TAF / "recorded_trackfiles" / TAF_RECORDING)
    tracks = folder / "vehicle_tracks_000.csv"
    exits = _predict(tmp_path, TAF / "maps" / f"{TAF_RECORDING}.osm", tracks)
    one = tmp_path / "one" / TAF_RECORDING  # the importer on this one file (links, no copies)
    one.mkdir(parents=True)
    for name in ("vehicle_tracks_000.csv", "meta_data.csv"):
        os.symlink(folder / name, one / name)
    import_interaction(TAF / "maps", tmp_path / "one", tmp_path / "data")
    labels = _imported_goals(tmp_path / "data")
    assert len(labels) >= 4 and {v: exits.get(v) for v in labels} == labels


def test_real_av2_sensor_log_and_scenario_give_the_importers_exits(tmp_path):
    """An Argoverse 2 sensor log (its folder: cuboids composed with the ego poses) and a
    forecasting scenario, each with its map archive: the vehicles `intent import av2` keeps and the stream
    sees leave exit where the importer labels them, at every junction it keeps any."""
    from intent.importers.av2 import import_av2
    from simgen.dataset import read_manifest

    log = _real(AV2 / AV2_LOG)
    (scenario_dir,) = sorted(_real(AV2 / "forecasting").iterdir())
    logs = tmp_path / "logs"  # the importer on these two (links to the files, no copies)
    for d in (log, scenario_dir):
        for f in d.rglob("*"):
            if f.is_file():
                (logs / d.name / f.relative_to(d)).parent.mkdir(parents=True, exist_ok=True)
                os.symlink(f, logs / d.name / f.relative_to(d))
    manifest = import_av2(logs, tmp_path / "data")
    (scenario,) = scenario_dir.glob("scenario_*.parquet")
    assert track_source(log) == "av2_log" and track_source(scenario) == "av2_scenario"
    labels = {iid: _goals(tmp_path / "data", iid) for iid in read_manifest(tmp_path / "data").ids_in("all")}
    of_log = [i for i in labels if Path(manifest.intersections[i]["source"]).name == log.name]
    checked = {True: 0, False: 0}
    # the log's junction with the most labelled vehicles, and every junction of the (short) scenario
    for iid in [max(of_log, key=lambda i: len(labels[i]))] + [i for i in labels if i not in of_log]:
        from_log = iid in of_log
        tracks, folder = (log, log / "map") if from_log else (scenario, scenario_dir)
        (archive,) = folder.glob("log_map_archive_*.json")
        (tmp_path / iid).mkdir()
        exits = _predict(tmp_path / iid, archive, tracks, "--junction", iid)
        # a track the recording cuts off inside the junction crosses no goal line here; the importer may
        # still know its exit
        both = set(labels[iid]) & set(exits)
        assert {v: exits[v] for v in both} == {v: labels[iid][v] for v in both}, iid
        checked[from_log] += len(both)
    assert checked[True] >= 5 and checked[False] >= 1, checked
