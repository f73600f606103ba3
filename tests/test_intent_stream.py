"""Training that streams its features from disk: the memory-mappable cache, pages handed back while
training, normalisation without concatenating, the same model as from memory, and dataset lists."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import torch

from intent.cli import main
from intent.config import resolve
from intent.data import STAMP, _ARRAYS, _MAPPED, _mapping, cache_root, compute_intersection, feature_key, \
    load_split, release_pages
from intent.features import FeatureConfig, model_lag
from intent.model import build_model
from intent.train import _normalization, _ordered_sum, _divide, dataset_folders
from intent_fixtures import write_fixture_dataset
from netgen.errors import InputError
from simgen.dataset import shard_path

FAST = ["--epochs", "2", "--batch-size", "32", "--window-steps", "8", "--window-stride-steps", "8",
        "--max-windows-per-epoch", "96", "--val-max-trajectories", "12", "--threads", "1", "--no-progress"]
KEY = feature_key(FeatureConfig())


@pytest.fixture(scope="module")
def data(tmp_path_factory) -> Path:
    return write_fixture_dataset(tmp_path_factory.mktemp("stream_data"), n_per_lane=2, step_s=0.04)


def fresh(tmp_path: Path) -> Path:
    return write_fixture_dataset(tmp_path / "data", n_per_lane=1)


def computed(data_dir: Path, iid: str):
    return compute_intersection(data_dir, iid, model_lag(0.04, FeatureConfig()))


def assert_same_features(a, b) -> None:
    for k in _ARRAYS:
        x, y = getattr(a, k), getattr(b, k)
        assert x.dtype == y.dtype and x.shape == y.shape and np.array_equal(x, y), k


def unwritable(tmp_path: Path) -> Path:
    """A cache place no one can create, root included: below a regular file."""
    (tmp_path / "a_file").write_text("")
    return tmp_path / "a_file" / "cache"


def resident_kb(under: Path) -> int:
    """kB of this process's resident memory mapped from the files below `under` (/proc/self/smaps)."""
    total, counting, under = 0, False, str(under.resolve())
    for line in Path("/proc/self/smaps").read_text().splitlines():
        if re.match(r"^[0-9a-f]+-[0-9a-f]+ ", line):
            counting = line.split(maxsplit=5)[-1].startswith(under)
        elif counting and line.startswith("Rss:"):
            total += int(line.split()[1])
    return total


needs_smaps = pytest.mark.skipif(not Path("/proc/self/smaps").is_file(), reason="reads Linux /proc/self/smaps")


# --- the cache ---------------------------------------------------------------------------------------

def test_features_are_cached_as_one_npy_file_per_array_and_read_back_as_read_only_maps(tmp_path):
    data = fresh(tmp_path)
    (f,) = load_split(data, "test", FeatureConfig(), progress=False)
    folder = cache_root(data) / KEY / "y3t"
    assert sorted(p.name for p in folder.iterdir()) == sorted([STAMP, *(f"{k}.npy" for k in _ARRAYS)])
    assert json.loads((folder / STAMP).read_text())["lag"] == f.lag
    for k in _ARRAYS:  # lane_x and goal_x (nearly all the bytes) are maps, the rest in memory
        assert (_mapping(getattr(f, k)) is not None) == (k in _MAPPED), k
    assert not f.lane_x.flags.writeable and not f.goal_x.flags.writeable
    with pytest.raises(ValueError):
        f.lane_x[0, 0, 0] = 1.0  # nothing downstream may write into them
    assert_same_features(f, computed(data, "y3t"))
    (again,) = load_split(data, "test", FeatureConfig(), progress=False, mapped=False)
    assert all(_mapping(getattr(again, k)) is None for k in _ARRAYS) and again.lane_x.flags.writeable
    assert_same_features(again, f)


def test_a_cache_of_an_earlier_format_is_recomputed_not_trusted(tmp_path):
    # one .npz stamped by size and mtime: the stamp cannot tell a rewritten shard from its own
    data = fresh(tmp_path)
    feats = computed(data, "y3t")
    st = shard_path(data, "y3t").stat(), (data / "maps" / "y3t.json").stat()
    stamp = {"shard": [st[0].st_size, st[0].st_mtime_ns], "map": [st[1].st_size, st[1].st_mtime_ns]}
    old = cache_root(data) / KEY / "y3t.npz"
    old.parent.mkdir(parents=True)
    stale = {k: getattr(feats, k) for k in _ARRAYS} | {"lane_x": np.zeros_like(feats.lane_x)}
    np.savez(old, stamp=json.dumps(stamp), lag=feats.lag, **stale)
    (f,) = load_split(data, "test", FeatureConfig(), progress=False)
    assert_same_features(f, feats)
    assert _mapping(f.lane_x) is not None and (old.parent / "y3t" / STAMP).is_file()


@pytest.mark.parametrize("damage", ["truncated array", "missing array", "garbled stamp", "wrong shape"])
def test_a_damaged_cache_is_recomputed(tmp_path, damage):
    data = fresh(tmp_path)
    load_split(data, "test", FeatureConfig(), progress=False)
    folder = cache_root(data) / KEY / "y3t"
    lane = folder / "lane_x.npy"
    if damage == "truncated array":
        lane.write_bytes(lane.read_bytes()[:1000])
    elif damage == "missing array":
        lane.unlink()
    elif damage == "garbled stamp":
        (folder / STAMP).write_bytes(b"\xff{")
    else:  # a whole, readable file of the wrong intersection's frame count
        np.save(lane, np.zeros((3, 6, 7), np.float32))
    (f,) = load_split(data, "test", FeatureConfig(), progress=False)
    assert_same_features(f, computed(data, "y3t"))
    (again,) = load_split(data, "test", FeatureConfig(), progress=False)  # the recomputed cache is whole again
    assert _mapping(again.lane_x) is not None and np.array_equal(again.lane_x, f.lane_x)


def test_a_regenerated_shard_replaces_its_cache_and_leaves_no_other_folder(tmp_path):
    data = fresh(tmp_path)
    load_split(data, "test", FeatureConfig(), progress=False)
    stale = write_fixture_dataset(tmp_path / "other", n_per_lane=2)  # other trajectories, same ids
    for sub in ("frames", "maps"):
        src = shard_path(stale, "y3t") if sub == "frames" else stale / "maps" / "y3t.json"
        dst = shard_path(data, "y3t") if sub == "frames" else data / "maps" / "y3t.json"
        dst.write_bytes(src.read_bytes())
    (f,) = load_split(data, "test", FeatureConfig(), progress=False)
    assert_same_features(f, computed(data, "y3t"))
    assert len(f.lane_x) == len(computed(stale, "y3t").lane_x)
    assert sorted(p.name for p in (cache_root(data) / KEY).iterdir()) == ["y3t"]  # no temporary or stale folder


def test_an_unwritable_cache_place_keeps_the_features_in_memory(tmp_path, monkeypatch):
    data = fresh(tmp_path)
    monkeypatch.setenv("INTENT_CACHE_DIR", str(unwritable(tmp_path)))
    (f,) = load_split(data, "test", FeatureConfig(), progress=False)
    assert _mapping(f.lane_x) is None and not (data / ".intent_cache").exists()
    assert_same_features(f, computed(data, "y3t"))


def test_intent_cache_dir_holds_the_maps_and_the_dataset_stays_untouched(tmp_path, monkeypatch):
    data = fresh(tmp_path)
    monkeypatch.setenv("INTENT_CACHE_DIR", str(tmp_path / "cache"))
    (f,) = load_split(data, "test", FeatureConfig(), progress=False)
    assert not (data / ".intent_cache").exists() and _mapping(f.lane_x) is not None
    assert Path(f.lane_x.filename).resolve().is_relative_to((tmp_path / "cache").resolve())


def test_mapped_features_lift_the_open_file_limit_to_the_hard_one(tmp_path):
    resource = pytest.importorskip("resource")
    data = fresh(tmp_path)
    before = resource.getrlimit(resource.RLIMIT_NOFILE)
    if before[1] == resource.RLIM_INFINITY or before[1] < 512:
        pytest.skip("no finite hard limit to lift to")
    try:
        resource.setrlimit(resource.RLIMIT_NOFILE, (256, before[1]))  # each map holds a descriptor
        load_split(data, "test", FeatureConfig(), progress=False)
        assert resource.getrlimit(resource.RLIMIT_NOFILE) == (before[1], before[1])
    finally:
        resource.setrlimit(resource.RLIMIT_NOFILE, before)


def test_running_out_of_file_descriptors_is_an_error_not_a_damaged_cache(tmp_path, monkeypatch):
    import errno

    data = fresh(tmp_path)
    load_split(data, "test", FeatureConfig(), progress=False)
    real_load = np.load

    def no_descriptors(path, *args, mmap_mode=None, **kwargs):
        if mmap_mode:
            raise OSError(errno.EMFILE, "Too many open files")
        return real_load(path, *args, **kwargs)

    monkeypatch.setattr(np, "load", no_descriptors)
    with pytest.raises(OSError, match="Too many open files"):  # the CLIs: one line, exit code 1
        load_split(data, "test", FeatureConfig(), progress=False)


def test_an_interrupted_cache_write_leaves_nothing_behind(tmp_path, monkeypatch):
    data = fresh(tmp_path)
    saves = []

    def interrupted(*args, **kwargs):
        saves.append(1)
        if len(saves) == 3:
            raise KeyboardInterrupt
        return real_save(*args, **kwargs)

    real_save = np.save
    monkeypatch.setattr(np, "save", interrupted)
    with pytest.raises(KeyboardInterrupt):
        load_split(data, "test", FeatureConfig(), progress=False)
    assert list((cache_root(data) / KEY).iterdir()) == []


def test_a_killed_cache_write_leaves_no_half_written_cache(tmp_path):
    data = fresh(tmp_path)
    # a child killed (SIGKILL: no cleanup runs) after writing the first of the intersection's files
    child = ("import os, signal, numpy as np\n"
             "from intent.data import load_split\nfrom intent.features import FeatureConfig\n"
             "real = np.save\n"
             "def save(*a, **k):\n    real(*a, **k)\n    os.kill(os.getpid(), signal.SIGKILL)\n"
             "np.save = save\n"
             f"load_split({str(data)!r}, 'test', FeatureConfig(), progress=False)\n")
    run = subprocess.run([sys.executable, "-c", child], capture_output=True, cwd=Path(__file__).parents[1])
    assert run.returncode == -9, run.stderr.decode()
    key_dir = cache_root(data) / KEY
    written = list(key_dir.iterdir())
    assert [p.name.startswith(".y3t.") for p in written] == [True]  # only a hidden temporary folder, never y3t
    (f,) = load_split(data, "test", FeatureConfig(), progress=False)
    assert_same_features(f, computed(data, "y3t"))
    assert (key_dir / "y3t" / STAMP).is_file()


# --- memory ----------------------------------------------------------------------------------------------

@needs_smaps
def test_release_pages_hands_back_touched_pages_and_keeps_the_values(data):
    feats = load_split(data, "train", FeatureConfig(), progress=False)
    cache = cache_root(data)
    before = [float(f.lane_x.sum()) + float(f.goal_x.sum()) for f in feats]  # touches every page
    assert resident_kb(cache) > 1000
    release_pages(feats)
    assert resident_kb(cache) == 0
    assert [float(f.lane_x.sum()) + float(f.goal_x.sum()) for f in feats] == before  # read again, same bytes
    release_pages(load_split(data, "train", FeatureConfig(), progress=False, mapped=False))  # in memory: a no-op


@needs_smaps
def test_collate_can_hand_back_each_intersection_s_pages_once_copied(data):
    from intent.batch import collate, training_windows, window_ref

    feats = load_split(data, "train", FeatureConfig(), progress=False)
    rows = training_windows(feats, 8, 4)
    refs = [window_ref(feats, r, 8, 0) for r in rows[::7]]
    assert len({id(r.feats) for r in refs}) == 2
    kept = collate(refs)
    assert resident_kb(cache_root(data)) > 0
    release_pages(feats)
    released = collate(refs, release=True)
    assert resident_kb(cache_root(data)) == 0
    assert all(torch.equal(getattr(kept, k), getattr(released, k)) for k in kept.__dataclass_fields__)


@needs_smaps
def test_training_reads_batches_through_the_maps_and_keeps_no_page_resident(data, tmp_path, monkeypatch):
    import intent.batch
    import intent.train

    per_junction, after_batch, at_checkpoint = [], [], []
    release, collate, save = intent.batch.release_pages, intent.train.collate, intent.train.save_checkpoint

    def release_spy(feats):
        if all(isinstance(f.lane_x, np.memmap) for f in feats):  # not validation's subset, copied into memory
            per_junction.append(resident_kb(cache_root(data)))  # what one intersection's windows touched
        release(feats)

    def collate_spy(refs, **kwargs):
        batch = collate(refs, **kwargs)
        after_batch.append(resident_kb(cache_root(data)))
        return batch

    def save_spy(*args, **kwargs):
        at_checkpoint.append(resident_kb(cache_root(data)))
        return save(*args, **kwargs)

    monkeypatch.setattr(intent.batch, "release_pages", release_spy)
    monkeypatch.setattr(intent.train, "collate", collate_spy)
    monkeypatch.setattr(intent.train, "save_checkpoint", save_spy)
    assert main(["train", "--data", str(data), "--out", str(tmp_path / "r"), *FAST]) == 0
    assert per_junction and all(kb > 0 for kb in per_junction)
    assert after_batch == [0] * 6  # 96 windows in batches of 32, two epochs
    assert len(at_checkpoint) >= 2 and not any(at_checkpoint)  # nor after validation


# --- normalisation --------------------------------------------------------------------------------------

@pytest.mark.parametrize("columns", [7, 9])  # the lane and goal feature counts
def test_chained_chunk_sums_equal_numpy_statistics_of_the_concatenation_bit_for_bit(columns):
    rng = np.random.default_rng(columns)
    chunks = [(rng.standard_normal((n, columns)) * rng.uniform(0.01, 300, columns) + rng.uniform(-90, 90, columns))
              .astype(np.float32) for n in rng.integers(0, 40_000, 25)]
    whole = np.concatenate(chunks)
    total, squares = None, None
    for c in chunks:
        total = _ordered_sum(total, c)
    mean = _divide(total, len(whole))
    for c in chunks:
        squares = _ordered_sum(squares, np.square(c - mean))
    std = np.sqrt(_divide(squares, len(whole)))
    assert total.tobytes() == whole.sum(0).tobytes()
    assert mean.dtype == std.dtype == np.float32
    assert mean.tobytes() == whole.mean(0).tobytes() and std.tobytes() == whole.std(0).tobytes()


def concatenated_normalization(model, feats, seed: int) -> None:
    """intent.train._normalization before streaming: every sample concatenated, then np.mean / np.std."""
    rng = np.random.default_rng(seed)
    lanes, goals = [], []
    for f in feats:
        idx = rng.choice(len(f.lane_x), min(len(f.lane_x), 5000), replace=False)
        lanes.append(f.lane_x[idx].reshape(-1, f.lane_x.shape[2]))
        goals.append(f.goal_x[idx].reshape(-1, f.goal_x.shape[2]))
    lanes, goals = np.concatenate(lanes), np.concatenate(goals)
    if model.lane_encoder is not None:
        lanes = model.lane_encoder.transform(torch.from_numpy(lanes)).numpy()
    model.set_normalization(lanes.mean(0), lanes.std(0), goals.mean(0), goals.std(0))


@pytest.mark.parametrize("variant,flags", [("maam", {}), ("goal-only", {}), ("maam", {"lane_lateral_log_m": 0.5})])
def test_normalization_is_bit_identical_to_concatenating_every_sample(data, tmp_path, variant, flags):
    other = write_fixture_dataset(tmp_path / "other", n_per_lane=3, id_prefix="b_", seed=4)  # > 5000 frames: sampled
    feats = [f for d in (data, other) for f in load_split(d, "all", FeatureConfig(), progress=False)]
    assert max(len(f.lane_x) for f in feats) > 5000
    model_config = replace(resolve(variant, None).model, **flags)
    streamed, concatenated = build_model(model_config), build_model(model_config)
    _normalization(streamed, feats, seed=3)
    concatenated_normalization(concatenated, feats, seed=3)
    a, b = streamed.state_dict(), concatenated.state_dict()
    stats = [k for k in a if k.endswith((".mean", ".std"))]
    assert stats and all(torch.equal(a[k], b[k]) for k in stats)
    assert not all(torch.equal(a[k], build_model(model_config).state_dict()[k]) for k in stats)  # not the defaults


# --- the same model -------------------------------------------------------------------------------------

def trained_weights(data: Path, out: Path, *extra: str) -> dict:
    assert main(["train", "--data", str(data), "--out", str(out), *FAST, *extra]) == 0
    return torch.load(out / "last.pt", weights_only=True)["state_dict"]


def record_mapped(monkeypatch) -> list[bool]:
    """Whether each split train() loads has its features memory-mapped, in load order."""
    import intent.train

    seen, load = [], intent.train.load_split

    def spy(*args, **kwargs):
        feats = load(*args, **kwargs)
        seen.append(all(_mapping(f.lane_x) is not None for f in feats))
        return feats

    monkeypatch.setattr(intent.train, "load_split", spy)
    return seen


@pytest.fixture(scope="module")
def streamed_weights(data, tmp_path_factory) -> dict:
    with pytest.MonkeyPatch.context() as mp:
        seen = record_mapped(mp)
        weights = trained_weights(data, tmp_path_factory.mktemp("streamed") / "r")
    assert seen == [True, True]  # train and val read through maps
    return weights


@pytest.mark.parametrize("in_memory", ["unwritable cache", "mapped=False"])
def test_training_from_maps_gives_the_model_trained_from_memory(data, streamed_weights, tmp_path, monkeypatch,
                                                                 in_memory):
    seen = record_mapped(monkeypatch)
    if in_memory == "unwritable cache":  # features computed afresh, never cached
        monkeypatch.setenv("INTENT_CACHE_DIR", str(unwritable(tmp_path)))
        weights = trained_weights(data, tmp_path / "r")
    else:  # from the same cache, read into memory: what the command line would train, with mapped=False
        from intent.cli import build_parser
        from intent.train import train

        args = build_parser().parse_args(["train", "--data", str(data), "--out", str(tmp_path / "r"), *FAST])
        train(args.data, args.out, resolve(args.model, args.config, args), progress=False, mapped=False)
        weights = torch.load(tmp_path / "r" / "last.pt", weights_only=True)["state_dict"]
    assert seen == [False, False]
    assert weights.keys() == streamed_weights.keys()
    assert all(torch.equal(weights[k], streamed_weights[k]) for k in weights)


def test_the_weights_compared_are_seed_sensitive(data, streamed_weights, tmp_path):
    other = trained_weights(data, tmp_path / "r", "--seed", "1")  # the comparison above can fail
    assert not all(torch.equal(other[k], streamed_weights[k]) for k in other)


# --- dataset lists ---------------------------------------------------------------------------------------

def test_a_dataset_list_names_folders_relative_to_itself_with_comments(data, tmp_path):
    (tmp_path / "lists").mkdir()
    (tmp_path / "b").mkdir()
    listing = tmp_path / "lists" / "datasets.txt"
    listing.write_text(f"# training data\n\n{data}   # absolute\n  ../b  \n")
    assert dataset_folders([listing]) == [data, tmp_path / "lists" / ".." / "b"]
    assert dataset_folders([data, listing]) == [data, data, tmp_path / "lists" / ".." / "b"]  # folders stay


def test_train_on_a_dataset_list_records_the_folders_it_named(data, tmp_path):
    other = write_fixture_dataset(tmp_path / "other", n_per_lane=1, id_prefix="b_")
    listing = tmp_path / "datasets.txt"
    listing.write_text(f"{data}\nother  # beside the list\n")
    out = tmp_path / "run"
    assert main(["train", "--data", str(listing), "--out", str(out), *FAST]) == 0
    assert json.loads((out / "data.json").read_text())["data"] == [str(data.resolve()), str(other.resolve())]


@pytest.mark.parametrize("content,problem", [("# nothing yet\n\n", "names no folder"),
                                             ("missing_dataset\n", "line 1: dataset folder"),
                                             ("# a file\ndatasets.txt\n", "line 2: dataset folder")])
def test_a_bad_dataset_list_is_one_line_exit_2_and_nothing_written(tmp_path, capsys, content, problem):
    listing = tmp_path / "datasets.txt"
    listing.write_text(content)
    out = tmp_path / "run"
    assert main(["train", "--data", str(listing), "--out", str(out), *FAST]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and str(listing) in err and problem in err, err
    assert not out.exists()
    with pytest.raises(InputError):
        dataset_folders(listing)
