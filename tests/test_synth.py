"""`netgen synth`: spec ranges and diversity (pure, no SUMO), then real netconvert builds."""

from __future__ import annotations

import argparse
import importlib.util
import json
from collections import Counter
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import shapely
import sumolib

from netgen import synth, synth_cli
from netgen.cli_util import run_cli
from netgen.errors import InputError
from netgen.geometry import arc_length_m

CONFIG = synth.SynthConfig()


@pytest.fixture(scope="module")
def specs() -> list[synth.JunctionSpec]:
    return synth.draw_library_specs(replace(CONFIG, count=200, seed=11))


def test_spec_is_deterministic_in_seed_and_index():
    a = synth.draw_junction_spec(synth.junction_rng(4, 2), CONFIG)
    b = synth.draw_junction_spec(synth.junction_rng(4, 2), CONFIG)
    c = synth.draw_junction_spec(synth.junction_rng(5, 2), CONFIG)
    assert a == b
    assert a != c


def test_spec_ranges(specs):
    for spec in specs:
        assert 2 <= spec.road_count <= 6
        assert spec.control in synth.CONTROL_TYPES
        for arm in spec.arms:
            assert 0 <= arm.lanes_in <= 4 and 0 <= arm.lanes_out <= 4 and arm.lanes_in + arm.lanes_out >= 1
            assert arc_length_m(synth.arm_centerline_xy_m(arm))[-1] >= CONFIG.min_arm_length_m
        angles = np.array([a.angle_deg for a in spec.arms])
        if spec.layout != "fork":
            assert synth._min_separation_deg(angles) >= CONFIG.min_separation_deg - 1e-6
        # Some entrance has a choice of >= 2 exits (U-turns not counted).
        choices = Counter(c.from_arm for c in {(c.from_arm, c.to_arm): c for c in spec.connections
                                                if c.from_arm != c.to_arm}.values())
        assert max(choices.values()) >= 2
        # Every entrance lane goes somewhere and every exit lane is fed.
        for arm in spec.arms:
            assert {c.from_lane for c in spec.connections if c.from_arm == arm.arm_id} == set(range(arm.lanes_in))
            assert {c.to_lane for c in spec.connections if c.to_arm == arm.arm_id} == set(range(arm.lanes_out))


def test_specs_are_diverse(specs):
    assert set(Counter(s.control for s in specs)) == set(synth.CONTROL_TYPES)
    assert set(Counter(s.layout for s in specs)) == set(synth.LAYOUTS)
    assert set(Counter(s.road_count for s in specs)) == {2, 3, 4, 5, 6}
    arms = [a for s in specs for a in s.arms]
    assert {a.lanes_in for a in arms} == {0, 1, 2, 3, 4} and {a.lanes_out for a in arms} == {0, 1, 2, 3, 4}
    assert any(a.median_m > 0 for a in arms) and any(a.bend_deg != 0 for a in arms)
    assert any(a.stagger_m != 0 for a in arms)
    one_way = [a for s in specs if s.layout != "fork" for a in s.arms if not (a.lanes_in and a.lanes_out)]
    assert one_way
    assert {"dedicated", "shared"} <= {v for s in specs for v in s.turn_layout.values()}
    assert any(c.from_arm == c.to_arm for s in specs for c in s.connections)  # drawn U-turns
    # Angles are irregular: not all multiples of 90 degrees.
    assert np.mean([abs(a.angle_deg % 90.0) > 1.0 for a in arms]) > 0.9


def test_arms_do_not_overlap_away_from_the_junction(specs):
    for spec in specs[:60]:
        assert synth._footprints_clear(spec.arms, CONFIG.clearance_m - 1e-6)


def _tree_bytes(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> tuple[Path, list[Path]]:
    out = tmp_path_factory.mktemp("synth_a")
    return out, synth.build_synth_library(3, 21, out, progress=False)


def test_build_is_byte_deterministic(built, tmp_path):
    out_a, dirs = built
    assert [d.name for d in dirs] == ["synth_21_000", "synth_21_001", "synth_21_002"]
    synth.build_synth_library(3, 21, tmp_path / "b", progress=False)
    a, b = _tree_bytes(out_a), _tree_bytes(tmp_path / "b")
    assert a.keys() == b.keys() and a == b
    assert not (a.keys() - {k for k in a if not k.startswith(".")})  # no temp dirs left behind
    synth.build_synth_library(1, 22, tmp_path / "c", progress=False)
    assert (tmp_path / "c/synth_22_000/net.net.xml").read_bytes() != a["synth_21_000/net.net.xml"]


def test_built_nets_parse_and_match_the_spec(built):
    _, dirs = built
    for d in dirs:
        for name in ("net.nod.xml", "net.edg.xml", "net.net.xml", "junction.json"):
            assert (d / name).exists()
        meta = json.loads((d / "junction.json").read_text())
        net = sumolib.net.readNet(str(d / "net.net.xml"), withInternal=True)
        centre = net.getNode("C")
        assert centre.getType() == meta["control"]
        assert {n.getType() for n in net.getNodes() if n.getID() != "C"} == {"dead_end"}
        exits: dict[str, set[str]] = {}
        for edge in (e for e in centre.getIncoming() if e.getFunction() != "internal"):
            assert edge.getLength() >= CONFIG.min_arm_length_m
            for conns in edge.getOutgoing().values():
                for con in conns:
                    exits.setdefault(edge.getID(), set()).add(con.getTo().getID())
        for edge in (e for e in centre.getOutgoing() if e.getFunction() != "internal"):
            assert edge.getLength() >= CONFIG.min_arm_length_m
        assert max(len(v) for v in exits.values()) >= 2
        assert synth.net_problems(d / "net.net.xml", CONFIG.min_arm_length_m) == []
        # Lanes of different arms never overlap (absurd geometry would).
        lanes = [(e.getID().split("_")[0], shapely.LineString(lane.getShape()).buffer(lane.getWidth() / 2 - 0.2))
                 for e in net.getEdges(withInternal=False) for lane in e.getLanes()]
        for i, (arm_i, poly_i) in enumerate(lanes):
            for arm_j, poly_j in lanes[i + 1:]:
                assert arm_i == arm_j or not poly_i.intersects(poly_j), (d.name, arm_i, arm_j)


@pytest.mark.skipif(importlib.util.find_spec("netgen.sumo_net") is None, reason="netgen.sumo_net not written yet")
def test_read_intersection_finds_goals(built):
    from netgen.sumo_net import read_intersection

    for d in built[1]:
        assert len(read_intersection(d / "net.net.xml", "C").goals) >= 2


def test_netconvert_failure_is_input_error_and_leaves_nothing(tmp_path):
    spec = synth.draw_junction_spec(synth.junction_rng(0, 0), CONFIG, "broken")
    bad = replace(spec, connections=(replace(spec.connections[0], to_lane=9),) + spec.connections[1:])
    with pytest.raises(InputError, match=r"broken: netconvert failed: Could not insert connection"):
        synth.build_junction(bad, tmp_path)
    assert list(tmp_path.iterdir()) == []


def test_cli(tmp_path, capsys):
    parser = argparse.ArgumentParser(prog="netgen")
    synth_cli.register(parser.add_subparsers())
    assert run_cli(parser, ["synth", "--count", "1", "--seed", "3", "--out", str(tmp_path)]) == 0
    meta = json.loads((tmp_path / "synth_3_000/junction.json").read_text())
    assert meta["config"]["seed"] == 3 and meta["config"]["min_arm_length_m"] == 150.0
    assert run_cli(parser, ["synth", "--count", "0", "--out", str(tmp_path)]) == 2
    assert "--count: must be at least 1" in capsys.readouterr().err
    a_file = tmp_path / "synth_3_000" / "junction.json"
    assert run_cli(parser, ["synth", "--count", "1", "--out", str(a_file)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"netgen: error: {a_file}: exists and is not a folder"]


def test_net_problems_catch_a_folded_junction(built, tmp_path):
    text = (built[1][0] / "net.net.xml").read_text()
    start = text.index('<junction id="C"')
    shape_at = text.index(' shape="', start) + len(' shape="')
    end = text.index('"', shape_at)
    bowtie = text[:shape_at] + "0.00,0.00 10.00,10.00 10.00,0.00 0.00,10.00" + text[end:]
    (tmp_path / "bad.net.xml").write_text(bowtie)
    assert synth.net_problems(tmp_path / "bad.net.xml", CONFIG.min_arm_length_m) == ["junction C: degenerate outline"]
    assert synth.net_problems(tmp_path / "bad.net.xml", 1e4)[1:]  # every arm edge is now "too short"


def test_a_folded_build_is_redrawn(tmp_path):
    # Junction 12 of seed 99 is a real case (SUMO 1.28, default knobs): netconvert folds the first
    # draw's junction onto itself, so the library builder draws again from the same stream.
    cfg = replace(CONFIG, seed=99)
    first = synth.draw_library_specs(replace(cfg, count=13))[12]
    with pytest.raises(synth.RejectedGeometry, match="synth_99_012: junction C: degenerate outline"):
        synth.build_junction(first, tmp_path, cfg)
    assert list(tmp_path.iterdir()) == []
    d = synth.build_library_junction(12, tmp_path, cfg)
    assert json.loads((d / "junction.json").read_text())["arms"] != json.loads(json.dumps(first.to_dict()))["arms"]
    assert synth.net_problems(d / "net.net.xml", cfg.min_arm_length_m) == []
