"""`netgen library --preset large` at a tiny --total: no shipped test layout, the same bytes per seed, resumable;
`netgen library` without a preset as it was."""

from __future__ import annotations

import json
import shutil
from dataclasses import replace
from pathlib import Path

import pytest

from netgen import harvest as harvest_module
from netgen import library, library_cli, synth
from netgen.cli import main
from netgen.errors import InputError
from netgen.harvest import layout_of, layout_signature
from netgen.library import CATALOGUE_JSON, LibraryConfig, read_catalogue
from netgen.library_large import BUILD_JSON, LargeLibraryConfig, Screen, build_large_library
from netgen.sumo_net import read_intersection
from netgen.synth import SynthConfig, build_library_junction

REPO = Path(__file__).resolve().parents[1]
SHIPPED = REPO / "networks"


def _signatures(folder: Path, split: str | None = None) -> dict[str, str]:
    """{id: layout signature read from its net} of a library's entries (of one split)."""
    return {e.id: layout_signature(layout_of(read_intersection(folder / e.net, e.junction)))
            for e in read_catalogue(folder) if split in (None, e.split)}


def _one_line_error(capsys, *needles: str) -> None:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("netgen: error: "), err
    for needle in needles:
        assert needle in err[0], err[0]


@pytest.fixture(scope="module")
def other_test_library(tmp_path_factory) -> Path:
    """A library whose one test junction is synthetic junction 96 of seed 0, a draw the large library makes."""
    lib = tmp_path_factory.mktemp("other") / "lib"
    net = build_library_junction(96, lib / "synth", SynthConfig(seed=0)) / "net.net.xml"
    inter = read_intersection(net, "C")
    (lib / CATALOGUE_JSON).write_text(json.dumps({"generator": "test", "intersections": [{
        "id": "twin", "source": "synthetic", "origin": "test", "net": net.relative_to(lib).as_posix(), "junction": "C",
        "exits": len(inter.goals), "virtual_lanes": len(inter.lanes), "entrances": len(inter.entrances), "arms": 0,
        "control": inter.control.value, "split": "test", "command": "none"}]}))
    return lib


@pytest.fixture(scope="module")
def large(other_test_library, tmp_path_factory) -> tuple[Path, LargeLibraryConfig]:
    out = tmp_path_factory.mktemp("large") / "lib"
    config = LargeLibraryConfig(out=out, total=4, cities=("braunschweig_fokr",),
                                exclude_library=(str(SHIPPED), str(other_test_library)))
    build_large_library(config, progress=False)
    return out, config


def test_screen_drops_test_layouts_and_exact_duplicates():
    screen = Screen(frozenset({"t1", "t2"}))
    assert [screen.reason(s) for s in ("a", "t1", "b", "a", "t2", "c", "b")] == [
        None, "duplicate_of_library_test", None, "duplicate", "duplicate_of_library_test", None, "duplicate"]
    assert screen.dropped == {"duplicate_of_library_test": 2, "duplicate": 2, "netconvert_failure": 0}
    assert screen.taken == {"a", "b", "c"}


def test_the_large_library_holds_no_test_layout(large, other_test_library):
    out, _ = large
    forbidden = set(_signatures(SHIPPED, "test").values()) | set(_signatures(other_test_library).values())
    doc = json.loads((out / CATALOGUE_JSON).read_text())
    entries = {e["id"]: e for e in doc["intersections"]}
    signatures = _signatures(out)
    assert not forbidden & set(signatures.values())
    assert all(entries[i]["layout"] == s for i, s in signatures.items())
    assert len(set(signatures.values())) == len(signatures)  # no exact duplicate inside either
    # Junction 96 has the other library's test layout: dropped, counted, and the draws go on to 98.
    assert sorted(i for i in entries if i.startswith("synth_")) == ["synth_0_095", "synth_0_097", "synth_0_098"]
    state = json.loads((out / BUILD_JSON).read_text())
    assert state["synthetic_dropped"] == {"synth_0_096": "duplicate_of_library_test"}
    assert state["counts"]["synthetic"]["dropped"]["duplicate_of_library_test"] == 1
    assert state["counts"]["real"]["kept"] == 1 and state["state"] == "complete"
    assert not (out / "synth" / "synth_0_096").exists()
    assert sorted({e.split for e in read_catalogue(out)}) <= ["test", "train", "val"]


def test_a_killed_build_resumes_and_redoes_only_what_is_missing(large, tmp_path, monkeypatch):
    out, config = large
    again = tmp_path / "again"
    shutil.copytree(out, again)
    (again / CATALOGUE_JSON).unlink()  # as if killed before the end
    shutil.rmtree(again / "synth" / "synth_0_097")
    built = []
    real_build = synth.build_library_junction
    monkeypatch.setattr(synth, "build_library_junction",
                        lambda index, *a, **k: built.append(index) or real_build(index, *a, **k))
    monkeypatch.setattr(harvest_module, "cut_network", lambda *a, **k: pytest.fail("cut again"))
    build_large_library(replace(config, out=again), progress=False)
    assert built == [97]  # junction 96's drop is recorded, not redrawn
    assert (again / CATALOGUE_JSON).read_bytes() == (out / CATALOGUE_JSON).read_bytes()
    net = "synth/synth_0_097/net.net.xml"
    assert (again / net).read_bytes() == (out / net).read_bytes()


def test_the_same_seed_gives_the_same_catalogue(tmp_path, capsys):
    def build(name: str, *extra: str) -> Path:
        argv = ["library", "--preset", "large", "--out", str(tmp_path / name), "--total", "3", "--cities", "",
                "--exclude-library", str(SHIPPED), "--no-progress", *extra]
        assert main(argv) == 0, capsys.readouterr().err
        return tmp_path / name

    a, b, c = build("a"), build("b"), build("c", "--seed", "1")
    assert (a / CATALOGUE_JSON).read_bytes() == (b / CATALOGUE_JSON).read_bytes()
    for e in read_catalogue(a):
        assert (a / e.net).read_bytes() == (b / e.net).read_bytes()
    assert [e.id for e in read_catalogue(c)] == ["synth_1_095", "synth_1_096", "synth_1_097"]
    capsys.readouterr()
    assert main(["stats", str(a)]) == 0
    rows = {line.split()[0]: line.split()[1:] for line in capsys.readouterr().out.splitlines()}
    assert rows["total"][-1] == "3" and rows["synthetic"][-1] == "3"


def test_bad_large_settings_are_one_line_and_write_nothing(large, tmp_path, capsys):
    out, _ = large
    before = sorted(p.relative_to(SHIPPED) for p in SHIPPED.rglob("*"))
    for argv, needle in [
        (["library", "--preset", "large"], "--preset large needs --out DIR"),
        (["library", "--preset", "large", "--out", str(SHIPPED)], "not inside the shipped library"),
        (["library", "--preset", "large", "--out", str(SHIPPED / "large")], "not inside the shipped library"),
        (["library", "--preset", "large", "--out", str(tmp_path / "x"), "--train", "3"], "--train: not an option"),
        (["library", "--out", str(tmp_path / "x"), "--total", "5"], "--total: an option of --preset large only"),
        (["library", "--preset", "large", "--out", str(tmp_path / "x"), "--synthetic-first", "0",
          "--exclude-library", str(SHIPPED)], "junctions 0..94 of seed 0 are those of"),
        (["library", "--preset", "large", "--out", str(out), "--total", "5", "--cities", "braunschweig_fokr",
          "--exclude-library", str(SHIPPED)], "other settings (--total, --exclude-library)"),
    ]:
        assert main([*argv, "--no-progress"]) == 2
        _one_line_error(capsys, needle)
    assert not (tmp_path / "x").exists()
    assert sorted(p.relative_to(SHIPPED) for p in SHIPPED.rglob("*")) == before
    with pytest.raises(InputError, match="--total must be"):
        LargeLibraryConfig(out=tmp_path, total=0)


def test_library_without_a_preset_builds_as_before(tmp_path, monkeypatch, capsys):
    calls = []
    monkeypatch.setattr(library_cli, "build_library", lambda config, progress: calls.append(config) or [])
    assert main(["library", "--out", str(tmp_path / "lib"), "--no-progress"]) == 0
    assert calls == [LibraryConfig(out=tmp_path / "lib")]
    # The shipped catalogue is what these defaults write: no field was added to (or changed in) LibraryConfig.
    assert json.loads((SHIPPED / CATALOGUE_JSON).read_text())["config"] == library._config_dict(LibraryConfig())
    capsys.readouterr()
