"""A command writes only an output of its own kind: never over one of its inputs, never over a user's file
or into a user's folder. Every command that writes is run against both; each refusal is one line and exit
code 2, comes before any work, and leaves every byte as it was. Rerunning into its own output still works."""

from __future__ import annotations

import json
import shutil
from dataclasses import dataclass, field
from pathlib import Path
from types import SimpleNamespace

import pytest

from intent.cli import main as intent_main
from intent.export import PREDICTIONS, write_predictions
from intent.importers.interaction import import_interaction
from intent.model_config import PRETRAINED
from intent.onnx_export import ONNX_MODEL
from intent.studies.robustness import GENERATOR as ROBUST_GENERATOR, WORK_MARKER as ROBUST_WORK_MARKER
from intent.studies.roundtrip import WORK_MARKER, claim_work_folder
from intent_fixtures import write_fixture_dataset
from lanelet2_fixtures import write_osm, write_scenario
from netgen.cli import main as netgen_main
from netgen.errors import InputError
from netgen.io import FIGURE, check_output_file, figure_suffixes, json_result
from simgen.cli import main as simgen_main
from test_import_commonroad import write_cross_scenario

REPO = Path(__file__).resolve().parents[1]
AV2 = REPO / ".." / "shared" / "realdata" / "av2"
MAINS = {"netgen": netgen_main, "simgen": simgen_main, "intent": intent_main}
USER = b"a user's own bytes, in no format of ours\n"


@pytest.fixture(scope="module")
def w(tmp_path_factory) -> SimpleNamespace:
    """Real inputs of every command: a SUMO net, a dataset, a checkpoint, Lanelet2 / INTERACTION / CommonRoad
    files, a network library, a track file. Copies: a command that wrote over its input would only hurt these."""
    root = tmp_path_factory.mktemp("inputs")
    net = root / "city" / "net.net.xml"
    net.parent.mkdir()
    shutil.copy(REPO / "networks" / "synth" / "synth_0_060" / "net.net.xml", net)
    library = root / "library"
    shutil.copytree(REPO / "networks" / "synth" / "synth_0_060", library / "synth_0_060")
    checkpoint = root / "run" / "best.pt"
    checkpoint.parent.mkdir()
    shutil.copy(PRETRAINED, checkpoint)
    osm = root / "lanelet2" / "DR_TEST_FX.osm"
    osm.parent.mkdir()
    write_osm(osm)
    (root / "commonroad").mkdir()
    tracks = root / "tracks.csv"
    tracks.write_text("vehicle_id,timestamp_s,x_m,y_m\nv1,0.0,0.0,0.0\n")
    maps, track_dir, _ = write_scenario(root / "interaction")
    import_interaction(maps, track_dir, root / "imported")  # vehicles of the classes simgen export writes
    return SimpleNamespace(root=root, net=net, library=library, checkpoint=checkpoint, osm=osm, tracks=tracks,
                           data=write_fixture_dataset(root / "data", n_per_lane=1), maps=maps, track_dir=track_dir,
                           scenario=write_cross_scenario(root / "commonroad" / "cross.xml", []),
                           imported=root / "imported")


def _bytes(path: Path) -> dict[str, bytes] | bytes | None:
    """Every byte at path: a file's, a folder's files by relative name; None where nothing is."""
    if path.is_symlink() or path.is_file():
        return path.read_bytes()
    if path.is_dir():
        return {str(p.relative_to(path)): p.read_bytes() for p in sorted(path.rglob("*")) if p.is_file()}
    return None


def _user_file(path: Path, content: bytes = USER) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(content)
    return path


def _user_folder(path: Path, *names: str) -> Path:
    """A user's folder: notes.txt, and a file of the user's at each of `names`."""
    for name in ("notes.txt", *names):
        _user_file(path / name)
    return path


def _link(path: Path, to: Path) -> Path:
    path.symlink_to(to)
    return path


@dataclass
class Case:
    tool: str
    argv: list[str]
    kept: list[Path]           # what must be byte for byte as it was (and is named in the refusal)
    absent: list[Path] = field(default_factory=list)  # outputs that must not appear


def _ours_json(path: Path, generator: str, **rest) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"generator": generator, **rest}))
    return path


def _user_folder_in_a_study(w, t: Path) -> Case:
    """A study of ours whose folder for the map is the user's: its net/ and sim/ are not removed."""
    study = t / "rt"
    _ours_json(study / "roundtrip.json", "intent roundtrip", config={}, maps=[])
    mine = _user_folder(study / w.osm.stem, "net/net.net.xml", "sim/manifest.json")
    return Case("intent", ["roundtrip", str(w.osm), "--out", str(study), "--no-progress"], [mine])


def _cut_folder(w, path: Path) -> Path:
    """A folder of `netgen cut`: a SUMO network of ours, but of another command's kind."""
    assert netgen_main(["cut", str(w.net), "--junction", "C", "--out", str(path), "--radius-m", "80"]) == 0
    return path


def _user_folder_in_robust_work(w, t: Path) -> Case:
    """A work folder of ours (its marker) where a user's folder stands in a variant's place: not even the
    variant before it is written."""
    work = t / "work"
    _ours_json(work / ROBUST_WORK_MARKER, ROBUST_GENERATOR)
    _user_folder(work / "noise")
    return Case("intent", ["robust", "--data", str(w.data), "--checkpoint", str(w.checkpoint), "--work", str(work),
                           "--variants", "10hz,noise", "--no-progress"], [work], [work / "10hz"])


def _unreadable_av2_logs(folder: Path) -> Path:
    """A forecasting scenario and map that fail as soon as they are read: a refusal naming --out came first."""
    _user_file(folder / "s1" / "scenario_s1.parquet")
    _user_file(folder / "s1" / "log_map_archive_s1.json")
    return folder


def _unreadable_tracks(folder: Path) -> Path:
    """An INTERACTION track folder of the fixture's scenario whose CSV fails as soon as it is read."""
    return _user_file(folder / "DR_TEST_Intersection_FX" / "vehicle_tracks_000.csv").parent.parent


# Each case: (w, tmp) -> Case. "user": a user's file or folder that is not of the command's kind;
# "input": one of the command's own inputs (links included).
CASES = {
    # --- netgen -----------------------------------------------------------------------------------
    "netgen synth, user file": lambda w, t: Case(
        "netgen", ["synth", "--count", "1", "--out", str(f := _user_file(t / "nets"))], [f]),
    "netgen import, user file": lambda w, t: Case(
        "netgen", ["import", str(w.osm), "--out", str(f := _user_file(t / "imp"))], [f]),
    "netgen import, user folder with a net.net.xml": lambda w, t: Case(
        "netgen", ["import", str(w.osm), "--out", str(d := _user_folder(t / "imp", "net.net.xml"))], [d]),
    "netgen import, a cut's folder": lambda w, t: Case(
        "netgen", ["import", str(w.osm), "--out", str(d := _cut_folder(w, t / "j"))], [d]),
    "netgen import, its map's folder": lambda w, t: Case(
        "netgen", ["import", str(w.osm), "--out", str(w.osm.parent)], [w.osm.parent]),
    "netgen synth, user folder with a junction's name": lambda w, t: Case(
        "netgen", ["synth", "--count", "1", "--out", str(d := _user_folder(t / "nets", "synth_0_000/net.net.xml"))],
        [d]),
    "netgen cut, user folder": lambda w, t: Case(
        "netgen", ["cut", str(w.net), "--junction", "C", "--out", str(d := _user_folder(t / "j", "net.net.xml"))], [d]),
    "netgen cut, its input's folder": lambda w, t: Case(
        "netgen", ["cut", str(w.net), "--junction", "C", "--out", str(w.net.parent)], [w.net.parent]),
    "netgen cut, a link to its input's folder": lambda w, t: Case(
        "netgen", ["cut", str(w.net), "--junction", "C", "--out", str(_link(t / "city", w.net.parent))],
        [w.net.parent]),
    "netgen harvest, user folder": lambda w, t: Case(
        "netgen", ["harvest", str(w.net), "--out", str(d := _user_folder(t / "h")), "--no-progress"], [d]),
    "netgen harvest, its input's folder": lambda w, t: Case(
        "netgen", ["harvest", str(w.net), "--out", str(w.net.parent), "--no-progress"], [w.net.parent]),
    "netgen show, user file": lambda w, t: Case(
        "netgen", ["show", str(w.net), "-o", str(f := _user_file(t / "j.png"))], [f]),
    "netgen show, not an image suffix": lambda w, t: Case(
        "netgen", ["show", str(w.net), "-o", str(f := _user_file(t / "j.txt"))], [f]),
    "netgen show, a link to its input": lambda w, t: Case(
        "netgen", ["show", str(w.net), "-o", str(_link(t / "j.png", w.net))], [w.net]),
    "netgen library, user folder": lambda w, t: Case(
        "netgen", ["library", "--out", str(d := _user_folder(t / "lib", "catalogue.json")), "--synthetic-count", "1",
                   "--real-count", "0", "--train", "1", "--val", "0", "--test", "0", "--no-progress"], [d]),
    "netgen multinode, user folder": lambda w, t: Case(
        "netgen", ["multinode", "--out", str(d := _user_folder(t / "mn")), "--no-progress"], [d]),
    # --- simgen -----------------------------------------------------------------------------------
    "simgen run, user folder": lambda w, t: Case(
        "simgen", ["run", "--networks", str(w.library), "--out", str(d := _user_folder(t / "d")), "--preset", "small"],
        [d]),
    "simgen run, its input": lambda w, t: Case(
        "simgen", ["run", "--networks", str(w.library), "--out", str(w.library), "--preset", "small"], [w.library]),
    "simgen export, a real INTERACTION folder": lambda w, t: Case(
        "simgen", ["export", "--data", str(w.data), "--map", str(w.osm), "--out", str(d := _user_folder(
            t / "interaction", "maps/DR_TEST_FX.osm", "recorded_trackfiles/DR_TEST_FX/vehicle_tracks_000.csv"))], [d]),
    "simgen export, its map's folder": lambda w, t: Case(
        "simgen", ["export", "--data", str(w.data), "--map", str(w.scenario), "--out", str(w.scenario.parent)],
        [w.scenario.parent]),
    "simgen export, its dataset": lambda w, t: Case(
        "simgen", ["export", "--data", str(w.data), "--map", str(w.scenario), "--out", str(w.data)], [w.data]),
    "simgen compare, user compare.json": lambda w, t: Case(
        "simgen", ["compare", "--sim", str(w.data), "--real", str(w.data), "--out",
                   str(d := _user_folder(t / "cmp", "compare.json")), "--no-progress"], [d]),
    "simgen compare, user compare.png": lambda w, t: Case(
        "simgen", ["compare", "--sim", str(w.data), "--real", str(w.data), "--out",
                   str(d := _user_folder(t / "cmp", "compare.png")), "--no-progress"], [d]),
    "simgen compare, inside its dataset": lambda w, t: Case(
        "simgen", ["compare", "--sim", str(w.data), "--real", str(w.data), "--out", str(w.data / "cmp"),
                   "--no-progress"], [w.data]),
    # --- intent -----------------------------------------------------------------------------------
    "intent train, user folder": lambda w, t: Case(
        "intent", ["train", "--data", str(w.data), "--out", str(d := _user_folder(t / "run")), "--model", "knn"], [d]),
    "intent eval --json, user file": lambda w, t: Case(
        "intent", ["eval", "--data", str(w.data), "--checkpoint", str(w.checkpoint), "--json",
                   str(f := _user_file(t / "r.json", b'{"mine": 1}')), "--no-progress"], [f]),
    "intent eval --json, its checkpoint": lambda w, t: Case(
        "intent", ["eval", "--data", str(w.data), "--checkpoint", str(w.checkpoint), "--json", str(w.checkpoint),
                   "--no-progress"], [w.checkpoint]),
    "intent eval --json, a link to its checkpoint": lambda w, t: Case(
        "intent", ["eval", "--data", str(w.data), "--checkpoint", str(w.checkpoint), "--json",
                   str(_link(t / "r.json", w.checkpoint)), "--no-progress"], [w.checkpoint]),
    "intent eval --plot, user file": lambda w, t: Case(
        "intent", ["eval", "--data", str(w.data), "--checkpoint", str(w.checkpoint), "--plot",
                   str(f := _user_file(t / "r.png")), "--no-progress"], [f]),
    "intent eval --plot, not an image suffix": lambda w, t: Case(
        "intent", ["eval", "--data", str(w.data), "--checkpoint", str(w.checkpoint), "--json", str(t / "r.json"),
                   "--plot", str(t / "r.txt"), "--no-progress"], [], [t / "r.json", t / "r.txt"]),
    "intent eval --calibration-plot, user file": lambda w, t: Case(
        "intent", ["eval", "--data", str(w.data), "--checkpoint", str(w.checkpoint), "--calibration-plot",
                   str(f := _user_file(t / "c.svg")), "--no-progress"], [f]),
    "intent eval --predictions, user file": lambda w, t: Case(
        "intent", ["eval", "--data", str(w.data), "--checkpoint", str(w.checkpoint), "--predictions",
                   str(f := _user_file(t / "p.parquet")), "--no-progress"], [f]),
    "intent eval --predictions, its checkpoint": lambda w, t: Case(
        "intent", ["eval", "--data", str(w.data), "--checkpoint", str(w.checkpoint), "--predictions",
                   str(w.checkpoint), "--no-progress"], [w.checkpoint]),
    "intent show, user file": lambda w, t: Case(
        "intent", ["show", "--data", str(w.data), "--trajectory", "t", "--checkpoint", str(w.checkpoint), "-o",
                   str(f := _user_file(t / "fig.png"))], [f]),
    "intent show, not an image suffix": lambda w, t: Case(
        "intent", ["show", "--data", str(w.data), "--trajectory", "t", "--checkpoint", str(w.checkpoint), "-o",
                   str(t / "fig.txt")], [], [t / "fig.txt"]),
    "intent show, a link to its checkpoint": lambda w, t: Case(
        "intent", ["show", "--data", str(w.data), "--trajectory", "t", "--checkpoint", str(w.checkpoint), "-o",
                   str(_link(t / "fig.png", w.checkpoint))], [w.checkpoint]),
    "intent predict, user file": lambda w, t: Case(
        "intent", ["predict", "--map", str(w.net), "--tracks", str(w.tracks), "--out",
                   str(f := _user_file(t / "p.parquet"))], [f]),
    "intent predict, its tracks": lambda w, t: Case(
        "intent", ["predict", "--map", str(w.net), "--tracks", str(w.tracks), "--out", str(w.tracks)], [w.tracks]),
    "intent replay, user file": lambda w, t: Case(
        "intent", ["replay", "--map", str(w.net), "--tracks", str(w.tracks), "--out",
                   str(f := _user_file(t / "scene.html"))], [f]),
    "intent replay, not a page suffix": lambda w, t: Case(
        "intent", ["replay", "--map", str(w.net), "--tracks", str(w.tracks), "--out", str(t / "scene.txt")], [],
        [t / "scene.txt"]),
    "intent replay, a link to its tracks": lambda w, t: Case(
        "intent", ["replay", "--map", str(w.net), "--tracks", str(w.tracks), "--out",
                   str(_link(t / "scene.html", w.tracks))], [w.tracks]),
    "intent replay, a link to its map": lambda w, t: Case(
        "intent", ["replay", "--map", str(w.net), "--tracks", str(w.tracks), "--out",
                   str(_link(t / "scene.html", w.net))], [w.net]),
    "intent export, user .onnx": lambda w, t: Case(
        "intent", ["export", "--checkpoint", str(w.checkpoint), "--out", str(f := _user_file(t / "m.onnx"))], [f]),
    "intent export, user notes.txt": lambda w, t: Case(
        "intent", ["export", "--checkpoint", str(w.checkpoint), "--out", str(f := _user_file(t / "notes.txt"))], [f]),
    "intent export, its checkpoint": lambda w, t: Case(
        "intent", ["export", "--checkpoint", str(w.checkpoint), "--out", str(w.checkpoint)], [w.checkpoint]),
    "intent export, a link to its checkpoint": lambda w, t: Case(
        "intent", ["export", "--checkpoint", str(w.checkpoint), "--out", str(_link(t / "m.onnx", w.checkpoint))],
        [w.checkpoint]),
    "intent report, user report.json": lambda w, t: Case(
        "intent", ["report", "--data", str(w.data), "--out", str(d := _user_folder(t / "rep", "report.json")),
                   "--models", "knn", "--no-progress"], [d]),
    "intent report, inside its dataset": lambda w, t: Case(
        "intent", ["report", "--data", str(w.data), "--out", str(w.data / "report"), "--models", "knn",
                   "--no-progress"], [w.data]),
    "intent scale, user folder": lambda w, t: Case(
        "intent", ["scale", "--base", str(w.data), "--extra", str(w.data), "--out", str(d := _user_folder(t / "s")),
                   "--sizes", "all", "--epochs", "1", "--no-progress"], [d]),
    "intent scale, its --base": lambda w, t: Case(
        "intent", ["scale", "--base", str(w.data), "--extra", str(w.data), "--out", str(w.data), "--sizes", "all",
                   "--epochs", "1", "--no-progress"], [w.data]),
    "intent scale, inside its --base": lambda w, t: Case(
        "intent", ["scale", "--base", str(w.data), "--extra", str(w.data), "--out", str(w.data / "scale"),
                   "--sizes", "all", "--epochs", "1", "--no-progress"], [w.data]),
    "intent robust --json, user file": lambda w, t: Case(
        "intent", ["robust", "--data", str(w.data), "--checkpoint", str(w.checkpoint), "--json",
                   str(f := _user_file(t / "r.json")), "--no-progress"], [f]),
    "intent robust --json, its checkpoint": lambda w, t: Case(
        "intent", ["robust", "--data", str(w.data), "--checkpoint", str(w.checkpoint), "--json", str(w.checkpoint),
                   "--no-progress"], [w.checkpoint]),
    "intent robust --work, user file": lambda w, t: Case(
        "intent", ["robust", "--data", str(w.data), "--checkpoint", str(w.checkpoint), "--work",
                   str(f := _user_file(t / "work")), "--no-progress"], [f]),
    "intent robust --work, user folder": lambda w, t: Case(
        "intent", ["robust", "--data", str(w.data), "--checkpoint", str(w.checkpoint), "--work",
                   str(d := _user_folder(t / "work")), "--variants", "10hz", "--no-progress"], [d]),
    "intent robust --work, a user's folder in a work folder of ours": lambda w, t: _user_folder_in_robust_work(w, t),
    "intent robust --work, inside its dataset": lambda w, t: Case(
        "intent", ["robust", "--data", str(w.data), "--checkpoint", str(w.checkpoint), "--work", str(w.data / "work"),
                   "--variants", "10hz", "--no-progress"], [w.data]),
    "intent ceiling --json, user file": lambda w, t: Case(
        "intent", ["ceiling", "--data", str(w.data), "--json", str(f := _user_file(t / "c.json")), "--no-progress"],
        [f]),
    "intent ceiling --json, its dataset's manifest": lambda w, t: Case(
        "intent", ["ceiling", "--data", str(w.data), "--json", str(w.data / "manifest.json"), "--no-progress"],
        [w.data / "manifest.json"]),
    "intent roundtrip, user folder": lambda w, t: Case(
        "intent", ["roundtrip", str(w.osm), "--out", str(d := _user_folder(t / "rt")), "--no-progress"], [d]),
    "intent roundtrip, a user's folder in its study": lambda w, t: _user_folder_in_a_study(w, t),
    "intent roundtrip, its map's folder": lambda w, t: Case(
        "intent", ["roundtrip", str(w.osm), "--out", str(w.osm.parent), "--no-progress"], [w.osm.parent]),
    "intent import interaction, user folder": lambda w, t: Case(
        "intent", ["import", "interaction", "--maps", str(w.maps), "--tracks", str(w.track_dir), "--out",
                   str(d := _user_folder(t / "imp")), "--no-progress"], [d]),
    "intent import interaction, its maps": lambda w, t: Case(
        "intent", ["import", "interaction", "--maps", str(w.maps), "--tracks", str(w.track_dir), "--out",
                   str(w.maps), "--overwrite", "--no-progress"], [w.maps]),
    "intent import av2, user folder": lambda w, t: Case(
        "intent", ["import", "av2", "--logs", str(_unreadable_av2_logs(t / "logs")), "--out",
                   str(d := _user_folder(t / "imp")), "--no-progress"], [d]),
    "intent import interaction, user folder, its tracks unread": lambda w, t: Case(
        "intent", ["import", "interaction", "--maps", str(w.maps), "--tracks", str(_unreadable_tracks(t / "tracks")),
                   "--out", str(d := _user_folder(t / "imp")), "--no-progress"], [d]),
    "intent import commonroad, user folder": lambda w, t: Case(
        "intent", ["import", "commonroad", "--scenarios", str(w.scenario), "--out", str(d := _user_folder(t / "imp")),
                   "--no-progress"], [d]),
    "intent import commonroad, its scenario's folder": lambda w, t: Case(
        "intent", ["import", "commonroad", "--scenarios", str(w.scenario), "--out", str(w.scenario.parent),
                   "--overwrite", "--no-progress"], [w.scenario.parent]),
}


@pytest.mark.parametrize("name", list(CASES))
def test_every_writing_command_refuses_a_user_file_and_its_own_input(name, w, tmp_path, capsys):
    case = CASES[name](w, tmp_path)
    before = [_bytes(p) for p in case.kept]
    inputs = _bytes(w.root)
    assert MAINS[case.tool](case.argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"{case.tool}: error: "), err
    assert any(str(p) in err[0] for p in [*case.kept, *case.absent]), err  # refused for this, not for another reason
    assert [_bytes(p) for p in case.kept] == before
    assert _bytes(w.root) == inputs  # no input touched, no cache or output left beside them
    assert not any(p.exists() or p.is_symlink() for p in case.absent)


@pytest.mark.skipif(not AV2.exists(), reason=f"real data not present: {AV2} (the repo's sibling ../shared/realdata)")
def test_av2_import_refuses_a_user_folder(tmp_path, capsys):
    log = next(p for p in sorted(AV2.iterdir()) if p.is_dir() and p.name != "forecasting")
    mine = _user_folder(tmp_path / "mine")
    before = _bytes(mine)
    assert intent_main(["import", "av2", "--logs", str(log), "--out", str(mine), "--no-progress"]) == 2
    assert "holds no dataset" in capsys.readouterr().err
    assert _bytes(mine) == before


# --- the kinds: what each recognises as its own, so that a rerun replaces it ---------------------------------


@pytest.mark.parametrize("suffix", sorted(s for s in figure_suffixes() if s))
def test_every_figure_format_matplotlib_writes_is_recognised_as_a_figure(suffix, tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(1, 1))  # no text: pgf would need a TeX installation for it
    fig.add_artist(matplotlib.lines.Line2D([0, 1], [0, 1]))
    path = tmp_path / f"fig{suffix}"
    fig.savefig(path)
    plt.close(fig)
    assert check_output_file(path, FIGURE) == path
    (tmp_path / f"text{suffix}").write_bytes(USER)
    with pytest.raises(InputError, match="is not a figure"):
        check_output_file(tmp_path / f"text{suffix}", FIGURE)


def test_a_json_result_is_recognised_by_its_generator_or_its_old_keys(tmp_path):
    kind = json_result("intent demo", lambda d: "goal_recall" in d)
    for name, text, ours in (("new.json", '{"generator": "intent demo", "x": 1}', True),
                             ("old.json", '{"goal_recall": 0.8}', True),
                             ("other.json", '{"generator": "intent other", "x": 1}', False),
                             ("list.json", "[1, 2]", False), ("notes.json", "not json", False)):
        (tmp_path / name).write_text(text)
        assert kind.is_ours(tmp_path / name) is ours, name


def test_the_json_results_of_robust_ceiling_and_report_are_known_by_their_shape(tmp_path):
    """They carry no generator field: a rerun knows them by the keys their writers give them."""
    from intent.cli import CEILING_JSON, EVAL_JSON, REPORT_JSON, ROBUST_JSON
    from intent.studies.robustness import summary

    shapes = {
        ROBUST_JSON: {v: summary({"goal_recall": 0.5}, variant=v, params={}) for v in ("clean", "noise")},
        CEILING_JSON: {"split": "unseen", "shared_lane_frames": {}, "window_recall_if_every_other_frame_right": 0.9},
        REPORT_JSON: {"data": "d", "split": "unseen", "models": {}, "real": {}},
        EVAL_JSON: {"model": "maam", "split": "unseen", "frame_window": "w", "goal_recall": 0.8},  # from before its marker
    }
    for k, (kind, data) in enumerate(shapes.items()):
        path = tmp_path / f"{k}.json"
        path.write_text(json.dumps(data))
        assert [other.is_ours(path) for other in shapes] == [other is kind for other in shapes], kind.what


def test_only_a_predictions_file_and_an_onnx_export_of_ours_are_replaced(w, tmp_path):
    preds = tmp_path / "p.parquet"
    write_predictions(preds, w.data, [], {"split": "unseen"})
    assert PREDICTIONS.is_ours(preds) and not PREDICTIONS.is_ours(next((w.data / "frames").glob("*.parquet")))
    pytest.importorskip("onnx")
    model = tmp_path / "m.onnx"
    assert intent_main(["export", "--checkpoint", str(w.checkpoint), "--out", str(model)]) == 0
    assert ONNX_MODEL.is_ours(model)
    first = model.stat().st_mtime_ns
    assert intent_main(["export", "--checkpoint", str(w.checkpoint), "--out", str(model)]) == 0  # its own: replaced
    assert model.stat().st_mtime_ns != first and ONNX_MODEL.is_ours(model)


# --- reruns into the command's own output --------------------------------------------------------------------


def test_eval_reruns_into_its_own_files(w, tmp_path, capsys):
    outs = {"--json": tmp_path / "r.json", "--plot": tmp_path / "r.png", "--calibration-plot": tmp_path / "c.pdf",
            "--predictions": tmp_path / "p.parquet"}
    argv = ["eval", "--data", str(w.data), "--checkpoint", str(w.checkpoint), "--no-progress",
            *(a for flag, path in outs.items() for a in (flag, str(path)))]
    for _ in range(2):
        assert intent_main(argv) == 0
    assert json.loads(outs["--json"].read_text())["generator"] == "intent eval"
    capsys.readouterr()


def test_cut_reruns_into_its_own_cut(w, tmp_path):
    out = tmp_path / "j"
    for _ in range(2):
        assert netgen_main(["cut", str(w.net), "--junction", "C", "--out", str(out), "--radius-m", "80"]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["net.net.xml"]


@pytest.mark.parametrize("source", ["interaction", "commonroad"])
def test_simgen_export_reruns_into_its_own_export(w, tmp_path, source):
    map_path = w.osm if source == "interaction" else w.scenario
    out = tmp_path / "export"
    for _ in range(2):
        assert simgen_main(["export", "--data", str(w.imported), "--map", str(map_path), "--out", str(out)]) == 0
    assert any(out.rglob("track_ids.json"))


def test_compare_accepts_its_own_json_and_figure_for_a_rerun(w, tmp_path):
    from simgen.compare import check_compare_out, compare, dataset_samples, result_json

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = tmp_path / "cmp"
    out.mkdir()
    sim = dataset_samples(w.data, "all", progress=False)
    (out / "compare.json").write_text(result_json(compare(sim, [sim])))  # what `simgen compare` writes
    fig = plt.figure(figsize=(1, 1))
    fig.savefig(out / "compare.png", format="png")
    plt.close(fig)
    check_compare_out(out, [w.data])
    (out / "compare.json").write_text(json.dumps(compare(sim, [sim])))  # an older simgen's: no generator yet
    check_compare_out(out, [w.data])


def test_a_round_trip_remakes_only_its_own_work_folder(w, tmp_path):
    work = tmp_path / "DR_TEST_FX"
    claim_work_folder(w.osm, work, [w.osm])
    (work / "sim").mkdir()
    (work / "sim" / "manifest.json").write_text("from the last trip")
    claim_work_folder(w.osm, work, [w.osm])  # its own: the last trip's folders go
    assert sorted(p.name for p in work.iterdir()) == [WORK_MARKER]
    mine = _user_folder(tmp_path / "mine", "sim/manifest.json")
    with pytest.raises(InputError, match="holds no round-trip work folder"):
        claim_work_folder(w.osm, mine, [w.osm])
    assert (mine / "sim" / "manifest.json").read_bytes() == USER
    # a study from before the marker: the work folder of a map its roundtrip.json reports is its own
    old = _user_folder(tmp_path / "old" / "DR_TEST_FX", "sim/manifest.json")
    (old.parent / "roundtrip.json").write_text(json.dumps({"config": {}, "maps": [{"map": str(w.osm)}]}))
    claim_work_folder(w.osm, old, [w.osm])
    assert not (old / "sim").exists() and (old / WORK_MARKER).is_file()


def test_import_reruns_into_its_own_import_and_leaves_nothing_of_the_last_map(w, tmp_path):
    out = tmp_path / "net"
    for _ in range(2):
        assert netgen_main(["import", str(w.osm), "--out", str(out)]) == 0
    mine = _user_file(out / "notes.txt")
    assert netgen_main(["import", str(w.scenario), "--out", str(out)]) == 0  # another map over it
    assert sorted(p.name for p in out.iterdir()) == ["commonroad.con.xml", "commonroad.edg.xml", "commonroad.nod.xml",
                                                     "lane_ids.json", "net.net.xml", "notes.txt"]
    assert mine.read_bytes() == USER


def test_synth_reruns_into_its_own_junctions(tmp_path, capsys):
    out = tmp_path / "nets"
    for argv in (["synth", "--count", "1"], ["synth", "--count", "1"], ["synth", "--count", "1", "--kind", "split"]):
        assert netgen_main([*argv, "--out", str(out)]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["split_0_000", "synth_0_000"]
    capsys.readouterr()


def test_robust_reruns_into_its_own_work_folder(w, tmp_path, capsys):
    from intent.studies.robustness import WORK_MARKER as MARKER

    work = tmp_path / "work"
    argv = ["robust", "--data", str(w.data), "--checkpoint", str(w.checkpoint), "--work", str(work), "--variants",
            "10hz", "--no-progress"]
    assert intent_main(argv) == 0
    assert sorted(p.name for p in work.iterdir()) == ["10hz", "cache", MARKER]
    (work / MARKER).unlink()  # a work folder from before the marker: known by its derived datasets
    assert intent_main(argv) == 0
    assert (work / MARKER).is_file() and (work / "10hz" / "manifest.json").is_file()
    capsys.readouterr()


def test_replay_reruns_into_its_own_page(w, tmp_path, capsys):
    page = tmp_path / "scene.html"
    for _ in range(2):
        assert intent_main(["replay", "--map", str(w.net), "--tracks", str(w.tracks), "--out", str(page)]) == 0
    from intent.replay import REPLAY

    assert REPLAY.is_ours(page)
    capsys.readouterr()


def test_train_refuses_a_user_folder_before_it_imports_torch(w, tmp_path):
    """Importing torch takes seconds on a busy machine: a wrong --out is refused before it."""
    import subprocess
    import sys

    mine = _user_folder(tmp_path / "run")
    code = ("import sys; from intent.cli import main; "
            f"rc = main(['train', '--data', {str(w.data)!r}, '--out', {str(mine)!r}, '--model', 'knn']); "
            "print(rc, 'torch' in sys.modules)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.stdout.split() == ["2", "False"], done.stderr
    assert "holds no training run" in done.stderr
