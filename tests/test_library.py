"""The shipped library: split assignment, real picks, a small real rebuild, `netgen stats`, the shipped catalogue."""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

import numpy as np
import pytest

from netgen.cli import main
from netgen.library import (
    CATALOGUE_JSON,
    LibraryConfig,
    assign_splits,
    build_library,
    count_arms,
    pick_order,
    read_catalogue,
    real_entry_id,
    sumo_home,
)
from netgen.load import catalogue_junction
from netgen.sumo_net import read_intersection

REPO = Path(__file__).resolve().parents[1]
SHIPPED = REPO / "networks" / CATALOGUE_JSON


def _entry(ident: str, split: str, exits: int, control: str, source: str = "synthetic") -> dict:
    return {"id": ident, "source": source, "origin": "test", "net": f"{ident}/net.net.xml", "junction": "C",
            "exits": exits, "virtual_lanes": 3 * exits, "entrances": exits, "arms": exits, "control": control,
            "split": split, "command": "none"}


def test_stats_on_tiny_catalogue(tmp_path, capsys):
    entries = [_entry("a", "train", 3, "priority"), _entry("b", "train", 4, "traffic_light", "real"),
               _entry("c", "val", 3, "priority"), _entry("d", "test", 5, "right_before_left", "real")]
    path = tmp_path / CATALOGUE_JSON
    path.write_text(json.dumps({"intersections": entries}))
    assert main(["stats", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    rows = {line.split()[0]: line.split()[1:] for line in out.splitlines()[1:] if len(line.split()) == 5}
    assert out.splitlines()[0].split() == ["train", "val", "test", "all"]
    assert rows["3"] == ["1", "1", "0", "2"]
    assert rows["5"] == ["0", "0", "1", "1"]
    assert rows["traffic_light"] == ["1", "0", "0", "1"]
    assert rows["real"] == ["1", "0", "1", "2"]
    assert rows["total"] == ["2", "1", "1", "4"]


@pytest.mark.parametrize("content,needle", [
    (None, "no such file"),
    ("{not json", "not valid JSON"),
    ('{"intersections": [{"id": "a"}]}', "lacks"),
    ('{"intersections": 3}', "expected a list"),
])
def test_stats_bad_catalogue(tmp_path, capsys, content, needle):
    path = tmp_path / CATALOGUE_JSON
    if content is not None:
        path.write_text(content)
    assert main(["stats", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and needle in err[0] and CATALOGUE_JSON in err[0]


def test_assign_splits_exact_and_stratified():
    rng = np.random.default_rng(3)
    entries = [_entry(f"s{k}", "", int(rng.integers(2, 7)), str(rng.choice(["priority", "traffic_light"])),
                      "synthetic" if k < 95 else "real") for k in range(145)]
    counts = {"train": 77, "val": 34, "test": 34}
    labels = assign_splits(entries, counts, seed=0)
    assert Counter(labels) == counts
    assert labels == assign_splits(entries, counts, seed=0)
    assert labels != assign_splits(entries, counts, seed=1)
    for source in ("synthetic", "real"):
        per = Counter(s for e, s in zip(entries, labels) if e["source"] == source)
        n = sum(per.values())
        for split, size in counts.items():
            assert abs(per[split] - n * size / 145) <= 2, (source, per)
    for exits in range(2, 7):  # every exit count is spread over the splits in proportion
        per = Counter(s for e, s in zip(entries, labels) if e["exits"] == exits)
        n = sum(per.values())
        for split, size in counts.items():
            assert abs(per[split] - n * size / 145) <= 2, (exits, per)
    with pytest.raises(Exception, match="add up"):
        assign_splits(entries[:10], counts, seed=0)


def test_pick_order_round_robin_and_seeded():
    cands = {"b": ["b1", "b2", "b3"], "a": ["a1"], "c": ["c1", "c2"]}
    order = pick_order(cands, seed=0)
    assert sorted(x for _, x in order) == sorted(sum(cands.values(), []))
    assert [city for city, _ in order[:3]] == ["a", "b", "c"]
    assert [city for city, _ in order[3:]] == ["b", "c", "b"]
    assert order == pick_order(cands, seed=0)
    assert any(pick_order(cands, seed=s) != order for s in range(1, 6))


def test_real_entry_id_is_safe_and_unique():
    long_a = "cluster_101333380_1652675105_1704693841_2169462573"
    long_b = "cluster_101333380_1652675105_1704693841_9999999999"
    a, b = real_entry_id("berlin", long_a), real_entry_id("berlin", long_b)
    assert a != b and len(a) < 45
    assert real_entry_id("x", "gne J#1") == "x_gne-J-1"


def test_count_arms(four_arm_net, skewed_t_net):
    assert count_arms(read_intersection(four_arm_net, "C")) == 4
    assert count_arms(read_intersection(skewed_t_net, "C")) == 3


def test_small_library_build_is_reproducible(tmp_path, capsys):
    config = LibraryConfig(out=tmp_path / "lib", seed=5, synthetic_count=3, real_count=1,
                           cities=("braunschweig_fokr",), train=2, val=1, test=1)
    entries = build_library(config, progress=False)
    assert [p.name for p in tmp_path.iterdir()] == ["lib"]  # the staging folder is gone
    assert Counter(e.split for e in entries) == {"train": 2, "val": 1, "test": 1}
    assert Counter(e.source for e in entries) == {"synthetic": 3, "real": 1}
    for e in read_catalogue(tmp_path / "lib"):
        it = read_intersection(tmp_path / "lib" / e.net, e.junction)
        assert len(it.goals) == e.exits and len(it.lanes) == e.virtual_lanes and it.control.value == e.control
    real = next(e for e in entries if e.source == "real")
    assert real.junction == "38" and real.net == f"real/{real.id}/net.net.xml"
    assert catalogue_junction(tmp_path / "lib" / real.net) == "38"  # `netgen show` needs no --junction
    # The catalogue's command rebuilds the real entry: same bytes once the header names the same input.
    home = str(sumo_home().resolve())
    argv = real.command.replace("$SUMO_HOME", home).split()[1:]
    argv[argv.index("--out") + 1] = str(tmp_path / "again")
    assert main(argv) == 0
    again = (tmp_path / "again" / "net.net.xml").read_text().replace(home, "$SUMO_HOME")
    assert again == (tmp_path / "lib" / real.net).read_text()
    first = (tmp_path / "lib" / CATALOGUE_JSON).read_bytes()
    build_library(config, progress=False)
    assert (tmp_path / "lib" / CATALOGUE_JSON).read_bytes() == first
    capsys.readouterr()


def test_library_bad_split_sizes(tmp_path, capsys):
    assert main(["library", "--out", str(tmp_path / "lib"), "--synthetic-count", "2", "--real-count", "1",
                 "--train", "1", "--val", "1", "--test", "0", "--no-progress"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--train/--val/--test" in err[0]
    assert main(["library", "--out", str(tmp_path / "lib"), "--synthetic-count", "1", "--real-count", "0",
                 "--train", "1", "--val", "0", "--test", "0", "--cities", "atlantis", "--no-progress"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--cities: unknown atlantis" in err[0]
    assert not (tmp_path / "lib").exists()


def test_shipped_library_split():
    entries = read_catalogue(SHIPPED)
    assert len(entries) == 145
    assert len({e.id for e in entries}) == 145
    assert Counter(e.split for e in entries) == {"train": 77, "val": 34, "test": 34}
    for split in ("train", "val", "test"):
        part = [e for e in entries if e.split == split]
        assert {e.source for e in part} == {"synthetic", "real"}
        assert len({e.exits for e in part}) >= 4  # a range of exit counts in every split
        assert len({e.control for e in part}) >= 3
    for e in entries:
        net = SHIPPED.parent / e.net
        assert net.is_file(), e.net
        if e.source == "synthetic":
            assert (net.parent / "net.nod.xml").is_file() and (net.parent / "net.edg.xml").is_file()
        else:
            assert e.command.startswith("netgen cut $SUMO_HOME/tools/")
    assert sum(e.source == "real" for e in entries) >= 40
