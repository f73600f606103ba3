"""`netgen import` and `netgen cut` with the real netconvert, and every kind of bad input they meet."""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import pytest

from conftest import junction
from netgen.cli import main
from netgen.importer import circle_polygon, junction_xy_m
from netgen.sumo_tools import netconvert_binary
from netgen.sumo_net import discover_intersections, read_intersection

DRT_JUNCTION = "1560223254"  # a three-exit priority junction of Berlin-Adlershof (eclipse-sumo 1.28.0)
PEDESTRIAN_SIGNAL = "1371616214"  # a signal where a footway crosses a road: no driver has a choice there

# A cross of two residential streets, about 200 m arms, around node 1 in Berlin.
CROSS_OSM = """<?xml version="1.0" encoding="UTF-8"?>
<osm version="0.6" generator="netgen-test">
  <node id="1" lat="52.5000" lon="13.4000"/>
  <node id="2" lat="52.5018" lon="13.4000"/>
  <node id="3" lat="52.4982" lon="13.4000"/>
  <node id="4" lat="52.5000" lon="13.4030"/>
  <node id="5" lat="52.5000" lon="13.3970"/>
  <way id="10"><nd ref="3"/><nd ref="1"/><nd ref="2"/><tag k="highway" v="residential"/></way>
  <way id="11"><nd ref="5"/><nd ref="1"/><nd ref="4"/><tag k="highway" v="residential"/></way>
</osm>
"""


def drt_net() -> Path:
    import sumo

    return Path(sumo.SUMO_HOME) / "tools" / "game" / "DRT" / "osm.net.xml"


def run(argv: list[str], capsys) -> tuple[int, str, str]:
    rc = main([str(a) for a in argv])
    captured = capsys.readouterr()
    return rc, captured.out, captured.err


def assert_one_line_error(rc: int, err: str, *needles: str) -> None:
    assert rc == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("netgen: error: ")
    assert "Traceback" not in err
    for needle in needles:
        assert needle in lines[0], lines[0]


@pytest.fixture(scope="module")
def cross_osm(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("osm") / "cross.osm"
    path.write_text(CROSS_OSM)
    return path


def test_import_osm_cross(cross_osm, tmp_path, capsys):
    rc, out, _ = run(["import", cross_osm, "--out", tmp_path / "net"], capsys)
    assert rc == 0
    net = tmp_path / "net" / "net.net.xml"
    assert "wrote" in out and net.is_file()
    assert discover_intersections(net) == ["1"]
    it = read_intersection(net, "1")
    assert len(it.goals) == 4
    # Four entrances times three other exits; u-turns are built only at dead ends.
    assert len(it.lanes) == 12
    assert not any(v.is_uturn for v in it.lanes)
    # Projected to metres: the 0.0018 deg arms are about 200 m long.
    d = np.linalg.norm(np.concatenate([g.line_xy_m for g in it.goals]) - it.center_xy_m, axis=1)
    assert np.all(d < 20)
    assert [p.name for p in (tmp_path / "net").iterdir()] == ["net.net.xml"]


def test_import_opendrive(cross_osm, tmp_path, capsys):
    assert run(["import", cross_osm, "--out", tmp_path / "osm"], capsys)[0] == 0
    xodr = tmp_path / "cross.xodr"
    subprocess.run([netconvert_binary(), "-s", str(tmp_path / "osm" / "net.net.xml"), "--opendrive-output", str(xodr)],
                   check=True, capture_output=True)
    rc, _, _ = run(["import", xodr, "--out", tmp_path / "xodr"], capsys)
    assert rc == 0
    net = tmp_path / "xodr" / "net.net.xml"
    found = discover_intersections(net)
    assert len(found) == 1
    assert len(read_intersection(net, found[0]).goals) == 4


def test_cut_keeps_junction_in_source_frame(tmp_path, capsys):
    city = drt_net()
    rc, out, _ = run(["cut", city, "--junction", DRT_JUNCTION, "--radius-m", "60", "--out", tmp_path / "cut"], capsys)
    assert rc == 0, out
    net = tmp_path / "cut" / "net.net.xml"
    assert DRT_JUNCTION in discover_intersections(net)
    np.testing.assert_allclose(junction_xy_m(net, DRT_JUNCTION), junction_xy_m(city, DRT_JUNCTION), atol=1e-2)
    whole, part = read_intersection(city, DRT_JUNCTION), read_intersection(net, DRT_JUNCTION)
    assert {g.goal_id for g in part.goals} == {g.goal_id for g in whole.goals}
    assert len(part.lanes) == len(whole.lanes)
    assert net.stat().st_size < city.stat().st_size / 20
    # Byte-stable: the same cut again gives the same file (no build time in the header).
    again = ["cut", city, "--junction", DRT_JUNCTION, "--radius-m", "60", "--out", tmp_path / "again"]
    assert run(again, capsys)[0] == 0
    assert (tmp_path / "again" / "net.net.xml").read_bytes() == net.read_bytes()


def test_circle_polygon_contains_the_circle():
    poly = circle_polygon(np.array([10.0, -5.0]), 100.0, vertices=32)
    assert poly.shape == (32, 2)
    edge_mid = (poly + np.roll(poly, -1, axis=0)) / 2
    np.testing.assert_allclose(np.linalg.norm(edge_mid - [10.0, -5.0], axis=1), 100.0, rtol=1e-9)


@pytest.fixture(scope="module")
def straight_road(tmp_path_factory) -> Path:
    """A two-arm road: at C every entrance leads only straight on (or back)."""
    return junction(tmp_path_factory.mktemp("straight"), "straight", [("E", 200, 0, 1, 1), ("W", -200, 0, 1, 1)])


def _bad_inputs(tmp: Path, straight: Path) -> list[tuple[str, list, tuple[str, ...]]]:
    tmp.mkdir(parents=True, exist_ok=True)
    (tmp / "broken.osm").write_text('<osm version="0.6"><node id="1" lat="52.5"')
    (tmp / "dangling.osm").write_text('<osm version="0.6"><way id="3"><nd ref="98"/><nd ref="99"/>'
                                      '<tag k="highway" v="residential"/></way></osm>')
    (tmp / "routes.xml").write_text("<routes/>")
    (tmp / "routes.osm").write_text("<routes/>")
    (tmp / "notxml.net.xml").write_text("this is not xml\n")
    (tmp / "map.txt").write_text("x")
    return [
        ("missing OSM", ["import", tmp / "nope.osm"], ("nope.osm", "no such file")),
        ("unknown format", ["import", tmp / "map.txt"], ("map.txt", "unknown map format")),
        ("OSM that is not OSM", ["import", tmp / "routes.osm"], ("routes.osm", "not an osm file")),
        ("netconvert failure", ["import", tmp / "dangling.osm"], ("dangling.osm", "netconvert failed")),
        ("malformed OSM", ["import", tmp / "broken.osm"], ("broken.osm",)),
        ("missing net", ["cut", tmp / "nope.net.xml", "--junction", "C"], ("nope.net.xml", "no such file")),
        ("malformed net", ["cut", tmp / "notxml.net.xml", "--junction", "C"], ("notxml.net.xml", "not a readable XML")),
        ("not a SUMO net", ["cut", tmp / "routes.xml", "--junction", "C"], ("routes.xml", "not a SUMO network")),
        ("unknown junction", ["cut", straight, "--junction", "nowhere"], ("no junction 'nowhere'",)),
        ("no choice", ["cut", straight, "--junction", "C"], ("'C'", "no choice")),
        ("no choice (city)", ["cut", drt_net(), "--junction", PEDESTRIAN_SIGNAL], (PEDESTRIAN_SIGNAL, "no choice")),
        ("bad radius", ["cut", straight, "--junction", "C", "--radius-m", "0"], ("radius",)),
    ]


@pytest.mark.parametrize("case", range(12))
def test_bad_input_is_one_line_exit_2_nothing_written(case, tmp_path, straight_road, capsys):
    name, argv, needles = _bad_inputs(tmp_path / "in", straight_road)[case]
    out_dir = tmp_path / "out" / "fresh"
    rc, _, err = run([*argv, "--out", out_dir], capsys)
    assert_one_line_error(rc, err, *needles)
    assert not (tmp_path / "out").exists(), name


def test_failed_cut_keeps_the_previous_result(tmp_path, straight_road, capsys):
    out_dir = tmp_path / "cut"
    out_dir.mkdir()
    previous = ('<!-- generated by Eclipse SUMO netconvert 1.28.0\n<sumo-net-file value="city.net.xml"/>\n'
                '<keep-edges.in-boundary value="0,0,1,1"/>\n<offset.disable-normalization value="true"/>\n-->\n')
    (out_dir / "net.net.xml").write_text(previous)  # the header of an earlier cut: a folder cut may replace
    rc, _, err = run(["cut", straight_road, "--junction", "C", "--out", out_dir], capsys)
    assert_one_line_error(rc, err, "no choice")
    assert (out_dir / "net.net.xml").read_text() == previous
    assert [p.name for p in out_dir.iterdir()] == ["net.net.xml"]


def test_cut_that_sumo_would_reject_is_redone(tmp_path, capsys):
    """netconvert 1.28 drops a crossing from Ingolstadt's signal but keeps its link index; the cut must still load."""
    import sumo

    from netgen.importer import CutConfig, cut_args
    from netgen.sumo_tools import SumoRejects, check_loads_in_sumo

    city = Path(sumo.SUMO_HOME) / "tools" / "game" / "fkk_in" / "ingolstadt.net.xml.gz"
    # The plain vehicles-only cut, made by hand, is what SUMO refuses ...
    raw = tmp_path / "raw.net.xml"
    args = cut_args(city, junction_xy_m(city, "gneJ21"), CutConfig(radius_m=100.0))
    subprocess.run([netconvert_binary(), *args, "--output-file", str(raw)], check=True, capture_output=True)
    with pytest.raises(SumoRejects, match="linkIndex"):
        check_loads_in_sumo(raw, city)
    # ... so `netgen cut` makes it again with every edge kept, and the result loads.
    rc, _, err = run(["cut", city, "--junction", "gneJ21", "--radius-m", "100", "--out", tmp_path / "cut"], capsys)
    assert rc == 0, err
    net = tmp_path / "cut" / "net.net.xml"
    check_loads_in_sumo(net, city)
    assert len(read_intersection(net, "gneJ21").goals) == 4
