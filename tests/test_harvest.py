"""`netgen harvest`: a hand-built city of five nodes cut into single junctions, with the real netconvert."""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

import pytest

from conftest import SKEWED_T, build_net, junction
from test_import_cut import CROSS_OSM  # a cross of two residential streets in Berlin
from netgen import harvest as harvest_module
from netgen.cli_util import run_cli
from netgen.config import RangeError
from netgen.errors import InputError
from netgen.harvest import (Arm, HarvestConfig, Layout, harvest, harvest_order,
                            layout_signature, split_counts)
from netgen.library import CATALOGUE_JSON
from netgen.sumo_net import read_intersection

NO_LIBRARY = HarvestConfig(exclude_library=())


def _arm(center: str, x: float, y: float, name: str, dx: float, dy: float) -> tuple[str, str]:
    node = f'<node id="{center}{name}" x="{x + dx}" y="{y + dy}" type="dead_end"/>'
    edges = (f'<edge id="{center}{name}2{center}" from="{center}{name}" to="{center}" numLanes="1" speed="13.9"/>\n'
             f'<edge id="{center}2{center}{name}" from="{center}" to="{center}{name}" numLanes="1" speed="13.9"/>')
    return node, edges


def _star(center: str, x: float, y: float, control: str, arms: list[tuple[str, float, float]]) -> tuple[list, list]:
    nodes, edges = [f'<node id="{center}" x="{x}" y="{y}" type="{control}"/>'], []
    for name, dx, dy in arms:
        n, e = _arm(center, x, y, name, dx, dy)
        nodes.append(n)
        edges.append(e)
    return nodes, edges


CROSS = [("E", 250, 0), ("N", 0, 250), ("W", -250, 0), ("S", 0, -250)]
# The skewed T of conftest (a signal, the stem at 60 degrees), 1 km from everything else.
T_ARMS = [(name, x, y) for name, x, y, _, _ in SKEWED_T]


def build_city(tmp: Path) -> Path:
    """C: a skewed-T signal; J1, J2: identical crossings; B: a bend; D: a two-way road splitting into one-way
    carriageways (three roads, no choice). Every arm ends in a dead end."""
    nodes, edges = [], []
    bend = [("W", -250, 0), ("N", 0, 250)]
    for part in (_star("C", 0, 0, "traffic_light", T_ARMS), _star("J1", 1000, 0, "priority", CROSS),
                 _star("J2", 2000, 0, "priority", CROSS), _star("B", 3000, 0, "priority", bend)):
        nodes += part[0]
        edges += part[1]
    nodes += ['<node id="D" x="4000" y="0" type="priority"/>', '<node id="DW" x="3750" y="0" type="dead_end"/>',
              '<node id="DNE" x="4250" y="60" type="dead_end"/>', '<node id="DSE" x="4250" y="-60" type="dead_end"/>']
    edges += ['<edge id="DW2D" from="DW" to="D" numLanes="1" speed="13.9"/>',
              '<edge id="D2DW" from="D" to="DW" numLanes="1" speed="13.9"/>',
              '<edge id="D2DNE" from="D" to="DNE" numLanes="1" speed="13.9"/>',
              '<edge id="DSE2D" from="DSE" to="D" numLanes="1" speed="13.9"/>']
    tmp.mkdir(parents=True, exist_ok=True)
    con = tmp / "city.con.xml"  # no hairpin from one carriageway into the other: nobody chooses at D
    con.write_text('<connections>\n<delete from="DSE2D" to="D2DNE"/>\n</connections>\n')
    return build_net(tmp, "city", "\n".join(nodes), "\n".join(edges), ["-x", str(con)])


@pytest.fixture(scope="module")
def city(tmp_path_factory) -> Path:
    return build_city(tmp_path_factory.mktemp("city"))


@pytest.fixture(scope="module")
def harvested(city, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("harvest") / "out"
    harvest(city, out, NO_LIBRARY)
    return out


def catalogue(out: Path) -> list[dict]:
    return json.loads((out / CATALOGUE_JSON).read_text())["intersections"]


def cli(argv: list, capsys) -> tuple[int, str, str]:
    """The harvest subcommand as netgen/cli.py registers it."""
    parser = argparse.ArgumentParser(prog="netgen")
    harvest_module.register(parser.add_subparsers())
    rc = run_cli(parser, [str(a) for a in argv])
    captured = capsys.readouterr()
    return rc, captured.out, captured.err


def one_line_error(rc: int, err: str, *needles: str) -> None:
    lines = err.strip().splitlines()
    assert rc == 2 and len(lines) == 1 and lines[0].startswith("netgen: error: "), err
    for needle in needles:
        assert needle in lines[0], lines[0]


# --- the layout signature ------------------------------------------------------------------------


def _crossing(turn_deg: float = 0.0, lanes_north: int = 1, control: str = "priority") -> Layout:
    arms = tuple(Arm((a + turn_deg) % 360.0, lanes_north if a == 90 else 1, 1) for a in (0, 90, 180, 270))
    return Layout(control, "right", arms, tuple(tuple(1 for _ in arms) for _ in arms))


def test_signature_ignores_rotation_and_a_few_degrees():
    plain = layout_signature(_crossing())
    assert layout_signature(_crossing(turn_deg=137.0)) == plain
    skewed = Layout("priority", "right", (Arm(0, 1, 1), Arm(86, 1, 1), Arm(184, 1, 1), Arm(272, 1, 1)),
                    _crossing().links)
    assert layout_signature(skewed) == plain
    assert plain == "priority right | 0:1/1 90:1/1 180:1/1 270:1/1 | 1,1,1,1;1,1,1,1;1,1,1,1;1,1,1,1"


def test_signature_tells_apart_lanes_connections_control_and_a_mirror_image():
    plain = layout_signature(_crossing())
    assert layout_signature(_crossing(lanes_north=2)) != plain
    assert layout_signature(_crossing(control="traffic_light")) != plain
    no_left = Layout("priority", "right", _crossing().arms, ((1, 1, 1, 0), (1, 1, 1, 1), (1, 1, 1, 1), (1, 1, 1, 1)))
    assert layout_signature(no_left) != plain
    t = Layout("priority", "right", (Arm(0, 1, 1), Arm(60, 1, 1), Arm(180, 1, 1)), ((1, 1, 1),) * 3)
    mirror = Layout("priority", "right", (Arm(0, 1, 1), Arm(180, 1, 1), Arm(300, 1, 1)), ((1, 1, 1),) * 3)
    assert layout_signature(t) != layout_signature(mirror)


def test_signature_of_a_read_junction_counts_its_virtual_lanes_per_arm_pair(skewed_t_net):
    from netgen.harvest import layout_of

    layout = layout_of(read_intersection(skewed_t_net, "C"))
    assert len(layout.arms) == 3 and all((a.lanes_in, a.lanes_out) == (1, 1) for a in layout.arms)
    assert sum(map(sum, layout.links)) == len(read_intersection(skewed_t_net, "C").lanes)
    assert layout_signature(layout).startswith("traffic_light right | 0:1/1 60:1/1 180:1/1 |")


# --- pure pieces ---------------------------------------------------------------------------------


def test_order_is_a_seeded_permutation_of_the_sorted_specs():
    specs = [f"n{k}" for k in range(20)]
    assert harvest_order(specs, 3) == harvest_order(specs[::-1], 3)
    assert sorted(harvest_order(specs, 3)) == sorted(specs)
    assert harvest_order(specs, 3) != harvest_order(specs, 4)


def test_split_counts_are_exact_and_train_takes_the_rest():
    assert split_counts(20, 0.15, 0.15) == {"train": 14, "val": 3, "test": 3}
    assert split_counts(1, 0.15, 0.15) == {"train": 1, "val": 0, "test": 0}
    assert sum(split_counts(7, 0.5, 0.5).values()) == 7


def test_config_ranges_are_checked_before_any_work():
    with pytest.raises(RangeError, match="--radius-m must be"):
        HarvestConfig(radius_m=0)
    with pytest.raises(RangeError, match="--val-share \\+ --test-share"):
        HarvestConfig(val_share=0.6, test_share=0.6)
    with pytest.raises(InputError, match="--exclude-splits"):
        HarvestConfig(exclude_splits=("unseen",))


# --- harvesting the city -------------------------------------------------------------------------


def test_one_of_two_identical_crossings_is_kept_and_every_drop_has_its_reason(harvested, city):
    state = json.loads((harvested / "harvest.json").read_text())
    # 16 arm ends and the bend are too small; D has three roads but no choice.
    assert state["counts"] == {"found": 21, "kept": 2, "not_drawn": 0, "dropped": {
        "too_small": 17, "no_through_traffic": 1, "duplicate_of_library_test": 0, "duplicate": 1,
        "netconvert_failure": 0}}
    assert state["state"] == "complete" and len(state["source"]["sha256"]) == 64
    entries = catalogue(harvested)
    first_crossing = [s for s in harvest_order(["C", "J1", "J2"], 0) if s != "C"][0]
    assert [e["junction"] for e in entries] == sorted(["C", first_crossing])
    assert {e["split"] for e in entries} <= {"train", "val", "test"}
    for e in entries:
        inter = read_intersection(harvested / e["net"], e["junction"])
        assert e["exits"] == len(inter.goals) and e["virtual_lanes"] == len(inter.lanes)
        assert len(e["signature"]) == 12 and e["layout"].split(" | ")[0] in ("priority right", "traffic_light right")
    assert sorted(p.name for p in harvested.iterdir()) == sorted(["catalogue.json", "harvest.json",
                                                                  *(e["id"] for e in entries)])


def test_the_same_seed_gives_the_same_bytes(harvested, city, tmp_path):
    again = tmp_path / "again"
    harvest(city, again, NO_LIBRARY)
    assert (again / CATALOGUE_JSON).read_bytes() == (harvested / CATALOGUE_JSON).read_bytes()
    for e in catalogue(harvested):
        assert (again / e["net"]).read_bytes() == (harvested / e["net"]).read_bytes()


def test_a_rerun_cuts_only_what_is_missing(harvested, city, tmp_path, monkeypatch):
    out = tmp_path / "resumed"
    shutil.copytree(harvested, out)
    victim = catalogue(out)[0]
    shutil.rmtree(out / victim["id"])
    (out / CATALOGUE_JSON).unlink()  # as if killed before the end
    cuts = []
    real_cut = harvest_module.cut_network
    monkeypatch.setattr(harvest_module, "cut_network", lambda net, spec, *a, **k: cuts.append(spec) or real_cut(
        net, spec, *a, **k))
    harvest(city, out, NO_LIBRARY)
    assert cuts == [victim["junction"]]
    assert (out / CATALOGUE_JSON).read_bytes() == (harvested / CATALOGUE_JSON).read_bytes()


def test_a_failed_cut_lets_the_next_duplicate_in_and_is_not_retried(city, tmp_path, monkeypatch):
    first, second = [s for s in harvest_order(["C", "J1", "J2"], 0) if s != "C"]
    real_cut = harvest_module.cut_network
    cuts = []

    def cut(net, spec, *args, **kwargs):
        cuts.append(spec)
        if spec == first:
            raise InputError(f"{net}: junction {spec!r} did not survive the cut")
        return real_cut(net, spec, *args, **kwargs)

    monkeypatch.setattr(harvest_module, "cut_network", cut)
    out = tmp_path / "out"
    report = harvest(city, out, NO_LIBRARY)
    assert report.dropped["netconvert_failure"] == 1 and report.dropped["duplicate"] == 0
    assert {e.junction for e in report.entries} == {"C", second}
    assert "did not survive" in json.loads((out / "harvest.json").read_text())["failed"][f"city_{first}"]
    cuts.clear()
    harvest(city, out, NO_LIBRARY)
    assert cuts == []


def test_max_stops_after_n_kept_in_the_seeded_order(city, tmp_path):
    report = harvest(city, tmp_path / "one", HarvestConfig(exclude_library=(), max=1, seed=5))
    pending = ["C", "J1", "J2"]
    assert [e.junction for e in report.entries] == harvest_order(pending, 5)[:1]
    assert report.kept == 1 and report.not_drawn + report.dropped["duplicate"] == 2


def test_library_test_junctions_are_not_harvested_again(city, tmp_path):
    """C has the layout of a test junction elsewhere; J1 is a test junction cut from this very city (its node, at
    its place, whatever layout the library holds); J2's layout is in the library only as a training junction."""
    lib = tmp_path / "lib"
    skew = junction(lib / "skew", "skew", SKEWED_T, control="traffic_light")
    nodes, edges = _star("J1", 1000, 0, "priority", [("E", 250, 0), ("W", -250, 0), ("S", 0, -250)])
    here = build_net(lib / "j1", "j1", "\n".join(nodes), "\n".join(edges))
    cross_nodes, cross_edges = _star("X", 0, 0, "priority", CROSS)
    cross = build_net(lib / "x", "x", "\n".join(cross_nodes), "\n".join(cross_edges))

    def entry(ident, net, junction_id, split, command="none"):
        return {"id": ident, "source": "real", "origin": "test", "net": net.relative_to(lib).as_posix(),
                "junction": junction_id, "exits": 3, "virtual_lanes": 9, "entrances": 3, "arms": 3,
                "control": "priority", "split": split, "command": command}

    (lib / CATALOGUE_JSON).write_text(json.dumps({"generator": "netgen library", "intersections": [
        entry("skew", skew, "C", "test"), entry("here", here, "J1", "test", f"netgen cut {city} --junction J1"),
        entry("cross", cross, "X", "train")]}))
    report = harvest(city, tmp_path / "out", HarvestConfig(exclude_library=(str(lib),)))
    assert report.dropped["duplicate_of_library_test"] == 2
    assert [e.junction for e in report.entries] == ["J2"]


def test_an_osm_map_is_converted_once_and_cut_from_the_converted_network(tmp_path, monkeypatch):
    osm = tmp_path / "cross.osm"
    osm.write_text(CROSS_OSM)
    out = tmp_path / "out"
    report = harvest(osm, out, NO_LIBRARY)
    assert [(e.id, e.junction, e.exits) for e in report.entries] == [("cross_1", "1", 4)]
    assert report.entries[0].command.startswith("netgen cut source/net.net.xml --junction 1 ")
    # The cut's header names the converted network relative to DIR, not where this machine keeps it.
    assert '<sumo-net-file value="source/net.net.xml"/>' in (out / "cross_1" / "net.net.xml").read_text()
    monkeypatch.setattr(harvest_module, "import_network", lambda *a, **k: pytest.fail("converted again"))
    assert harvest(osm, out, NO_LIBRARY).kept == 1


# --- bad input and reruns ------------------------------------------------------------------------


def test_a_network_with_nothing_left_is_one_line_and_writes_nothing(city, tmp_path, capsys):
    nodes, edges = _star("B", 0, 0, "priority", [("W", -250, 0), ("N", 0, 250)])
    bend = build_net(tmp_path / "bend", "bend", "\n".join(nodes), "\n".join(edges))
    rc, _, err = cli(["harvest", bend, "--out", tmp_path / "out", "--exclude-library", ""], capsys)
    one_line_error(rc, err, "no intersection left after filtering", "3 too_small")
    rc, _, err = cli(["harvest", city, "--out", tmp_path / "out", "--exclude-library", "", "--min-exits", "5"], capsys)
    one_line_error(rc, err, "no intersection left after filtering (21 found: 21 too_small)")
    assert not (tmp_path / "out").exists()


def test_a_rerun_with_other_settings_or_source_is_refused(harvested, city, tmp_path, capsys):
    before = {p: p.stat().st_mtime_ns for p in harvested.rglob("*")}
    rc, _, err = cli(["harvest", city, "--out", harvested, "--exclude-library", "", "--radius-m", "150"], capsys)
    one_line_error(rc, err, "other settings (--radius-m)", "nothing written")
    nodes, edges = _star("C", 0, 0, "priority", CROSS)
    other = build_net(tmp_path / "other", "other", "\n".join(nodes), "\n".join(edges))
    rc, _, err = cli(["harvest", other, "--out", harvested, "--exclude-library", ""], capsys)
    one_line_error(rc, err, "another source (city.net.xml)")
    rc, _, err = cli(["harvest", city, "--out", tmp_path / "other", "--exclude-library", ""], capsys)
    one_line_error(rc, err, "not empty and holds no harvest")
    assert {p: p.stat().st_mtime_ns for p in harvested.rglob("*")} == before


def test_the_command_line_runs_a_harvest(city, tmp_path, capsys):
    rc, out, err = cli(["harvest", city, "--out", tmp_path / "out", "--min-exits", "3", "--radius-m", "150",
                        "--max", "1", "--seed", "2", "--exclude-library", "", "--no-progress"], capsys)
    assert rc == 0, err
    assert out.startswith("wrote 1 junctions to ") and "found 21" in out
    config = json.loads((tmp_path / "out" / "harvest.json").read_text())["config"]
    assert (config["min_exits"], config["radius_m"], config["max"], config["seed"]) == (3, 150.0, 1, 2)
    rc, _, err = cli(["harvest", city, "--out", tmp_path / "bad", "--max", "-1"], capsys)
    one_line_error(rc, err, "--max must be an integer >= 0, got -1")
