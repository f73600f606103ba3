"""`intent scale`: nested training sets drawn from an extra dataset, linked views, reuse, the table."""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
import pytest

from intent.cli import main
from intent.data import cache_root, load_split
from intent.features import FeatureConfig
from intent.studies.scale import arm_sizes, drawn_extra, linked_view
from intent_fixtures import write_fixture_dataset
from netgen.errors import InputError
from simgen.dataset import read_manifest

FAST = ["--epochs", "1", "--batch-size", "32", "--window-steps", "8", "--window-stride-steps", "8",
        "--max-windows-per-epoch", "64", "--val-max-trajectories", "8", "--threads", "1", "--no-progress"]


@pytest.fixture(scope="module")
def base(tmp_path_factory) -> Path:
    return write_fixture_dataset(tmp_path_factory.mktemp("base"), n_per_lane=1)


@pytest.fixture(scope="module")
def extra(tmp_path_factory) -> Path:
    """Two datasets' worth of train junctions under new ids (b_*, c_*) and two whose ids the base holds."""
    root = tmp_path_factory.mktemp("extra")
    data = write_fixture_dataset(root / "extra", n_per_lane=1, id_prefix="b_", seed=1)
    other = write_fixture_dataset(root / "c", n_per_lane=1, id_prefix="c_", seed=2)
    same = write_fixture_dataset(root / "same", n_per_lane=1, seed=3)
    manifest = read_manifest(data)
    for source in (other, same):
        for iid, info in read_manifest(source).intersections.items():
            if info["split"] == "train":
                for sub, suffix in (("maps", ".json"), ("frames", ".parquet")):
                    (data / sub / f"{iid}{suffix}").write_bytes((source / sub / f"{iid}{suffix}").read_bytes())
                manifest.intersections[iid] = info
    (data / "manifest.json").write_text(manifest.to_json())
    return data


def test_the_draw_leaves_out_the_base_ids_and_is_fixed_by_its_seed(base, extra):
    pool, clashes = drawn_extra(base, extra, seed=0)
    assert clashes == 2  # t3a and x4a are the base's own
    assert sorted(pool) == ["b_t3a", "b_x4a", "c_t3a", "c_x4a"]
    assert drawn_extra(base, extra, seed=0)[0] == pool
    orders = {tuple(drawn_extra(base, extra, seed=s)[0]) for s in range(8)}
    assert len(orders) > 1


def test_sizes_always_hold_the_base_and_all_means_every_drawable_junction():
    assert arm_sizes(["all", "3"], n_base=2, n_pool=4) == [2, 3, 6]
    for bad in ("1", "7", "many"):
        with pytest.raises(InputError, match="--sizes"):
            arm_sizes([bad], n_base=2, n_pool=4)


def test_a_view_reads_the_same_features_through_the_extras_cache(extra, tmp_path):
    config = FeatureConfig()
    full = {f.intersection_id: f for f in load_split(extra, "train", config, progress=False)}
    cached = sorted(p.name for p in (cache_root(extra)).rglob("*"))
    view = linked_view(extra, ["c_x4a", "b_t3a"], tmp_path / "view")
    feats = load_split(view, "train", config, progress=False)
    assert sorted(f.intersection_id for f in feats) == ["b_t3a", "c_x4a"]
    for f in feats:
        np.testing.assert_array_equal(np.asarray(f.goal_x), np.asarray(full[f.intersection_id].goal_x))
    assert sorted(p.name for p in (cache_root(extra)).rglob("*")) == cached  # read, nothing recomputed
    assert sorted(read_manifest(view).intersections) == ["b_t3a", "c_x4a"]
    umask = os.umask(0)
    os.umask(umask)
    assert view.stat().st_mode & 0o777 == 0o777 & ~umask  # not mkdtemp's private folder
    assert [p.name for p in view.parent.iterdir()] == ["view"]  # no staging folder left beside it
    assert linked_view(extra, ["b_t3a", "c_x4a"], tmp_path / "view") == tmp_path / "view"  # reused
    with pytest.raises(InputError, match="not a view of the junctions drawn now"):
        linked_view(extra, ["b_t3a"], tmp_path / "view")


def test_scale_trains_nested_sizes_reuses_them_and_writes_table_and_figure(base, extra, tmp_path, capsys):
    out = tmp_path / "study"
    args = ["scale", "--base", str(base), "--extra", str(extra), "--out", str(out), "--sizes", "3,all", *FAST]
    assert main(args) == 0
    results = json.loads((out / "scale.json").read_text())
    assert [a["train_junctions"] for a in results["arms"]] == [2, 3, 6]
    assert results["extra_left_out_same_id"] == 2
    pool = drawn_extra(base, extra, seed=0)[0]
    assert sorted(read_manifest(out / "views" / "draw0_extra_1").intersections) == pool[:1]  # nested: the first of the draw
    trained = json.loads((out / "n3" / "seed0" / "data.json").read_text())["data"]
    assert trained == [str(base.resolve()), str((out / "views" / "draw0_extra_1").resolve())]
    for arm in results["arms"]:
        assert 0.0 <= arm["goal_recall"] <= 1.0 and arm["split"] == "unseen"
        assert arm["goal_recall_synthetic"] is None and arm["junctions_city"] == 1  # the fixture's one test junction
    table = (out / "scale.md").read_text()
    assert table.count("\n| 2 (2) |") == 1 and "| 6 (6) |" in table
    assert (out / "scale.png").stat().st_size > 0
    stamp = (out / "n6" / "seed0" / "best.pt").stat().st_mtime_ns
    assert main(args) == 0  # everything reused
    assert (out / "n6" / "seed0" / "best.pt").stat().st_mtime_ns == stamp
    assert "scale: training" not in capsys.readouterr().err
    # an evaluation is read back only for the checkpoint it was made from
    best, scored = out / "n6" / "seed0" / "best.pt", out / "n6" / "seed0" / "eval_unseen.json"
    before = scored.stat().st_mtime_ns
    os.utime(best, ns=(stamp + 10**9, stamp + 10**9))
    assert main(args) == 0 and scored.stat().st_mtime_ns != before
    # a run of another recipe where one is expected: refused, not read back as this one
    assert main([a if a != "64" else "32" for a in args]) == 2
    assert "a run of another recipe is there" in capsys.readouterr().err


def test_bad_sizes_are_one_line_and_exit_2(base, extra, tmp_path, capsys):
    assert main(["scale", "--base", str(base), "--extra", str(extra), "--out", str(tmp_path / "s"),
                 "--sizes", "1", *FAST]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "--sizes: '1'" in err
    assert not (tmp_path / "s").exists()
