"""`intent import commonroad`: a hand-written CommonRoad scenario with known answers, and the real NGSIM ones."""

from __future__ import annotations

import lzma
from pathlib import Path

import numpy as np
import pytest
from shapely.geometry import Point, Polygon

from intent.importers.commonroad import INEXACT_STATE, import_commonroad
from intent.importers.tracks import NOT_A_VEHICLE
from netgen.commonroad_map import commonroad_intersections, read_commonroad_map
from netgen.errors import InputError
from simgen.dataset import read_frames, read_manifest

HALF_LANE_M = 1.75
BOX_M = 7.0  # stop lines this far from the centre
ARM_M = 60.0
ARMS = {"E": 0.0, "N": 90.0, "W": 180.0, "S": 270.0}


def _unit(deg: float) -> np.ndarray:
    return np.array([np.cos(np.radians(deg)), np.sin(np.radians(deg))])


def _bounds(center: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Left and right bounds of a lane along a centerline (P, 2)."""
    t = np.gradient(center, axis=0)
    t /= np.linalg.norm(t, axis=1, keepdims=True)
    normal = np.stack([-t[:, 1], t[:, 0]], axis=1)  # to the left of travel
    return center + HALF_LANE_M * normal, center - HALF_LANE_M * normal


def _cross_lanelets() -> tuple[dict[str, np.ndarray], dict[str, list[str]], dict[str, dict[str, list[str]]]]:
    """A four-arm cross, one lane each way: centerlines by lanelet id, successors, and per incoming lanelet its
    successors left / straight / right as CommonRoad 2020a names them (straight connectors are cut in two,
    and only their first half is named)."""
    center, succ, named = {}, {}, {}
    for arm, deg in ARMS.items():
        u = _unit(deg)
        off_in, off_out = HALF_LANE_M * np.array([-u[1], u[0]]), HALF_LANE_M * np.array([u[1], -u[0]])
        r = np.linspace(ARM_M, BOX_M, 12)
        center[f"in{arm}"] = u * r[:, None] + off_in
        center[f"out{arm}"] = u * r[::-1, None] + off_out
    for a, da in ARMS.items():
        named[f"in{a}"] = {"Left": [], "Straight": [], "Right": []}
        for b, db in ARMS.items():
            if a == b:
                continue
            p, q = center[f"in{a}"][-1], center[f"out{b}"][0]
            c1, c2 = p - 5.0 * _unit(da), q - 5.0 * _unit(db)
            s = np.linspace(0, 1, 15)[:, None]
            curve = (1 - s) ** 3 * p + 3 * (1 - s) ** 2 * s * c1 + 3 * (1 - s) * s**2 * c2 + s**3 * q
            turn = (db - (da + 180.0)) % 360.0
            kind = "Straight" if turn == 0 else ("Left" if turn == 90 else "Right")
            cid = f"c{a}{b}"
            if kind == "Straight":
                center[cid], center[cid + "2"] = curve[:8], curve[7:]
                succ[cid], succ[cid + "2"] = [cid + "2"], [f"out{b}"]
            else:
                center[cid] = curve
                succ[cid] = [f"out{b}"]
            succ.setdefault(f"in{a}", []).append(cid)
            named[f"in{a}"][kind].append(cid)
    for arm in ARMS:
        succ.setdefault(f"out{arm}", [])
    return center, succ, named


def _state(t: int, xy, heading: float, speed: float | None, exact_position: bool = True) -> str:
    position = (f"<position><point><x>{xy[0]:.4f}</x><y>{xy[1]:.4f}</y></point></position>" if exact_position else
                "<position><rectangle><length>2</length><width>2</width></rectangle></position>")
    velocity = "" if speed is None else f"<velocity><exact>{speed:.4f}</exact></velocity>"
    return f"{position}<orientation><exact>{heading:.5f}</exact></orientation><time><exact>{t}</exact></time>{velocity}"


def _obstacle(oid: int, kind: str, path_xy: np.ndarray, speed_mps: float = 8.0, step_s: float = 0.1,
              exact_position: bool = True) -> str:
    """An obstacle driving along a polyline at constant speed, one state per time step."""
    seg = np.linalg.norm(np.diff(path_xy, axis=0), axis=1)
    s = np.concatenate([[0], np.cumsum(seg)])
    q = np.arange(0, s[-1], speed_mps * step_s)
    xy = np.stack([np.interp(q, s, path_xy[:, 0]), np.interp(q, s, path_xy[:, 1])], axis=1)
    d = np.gradient(xy, axis=0)
    heading = np.arctan2(d[:, 1], d[:, 0])
    states = [_state(k, xy[k], heading[k], speed_mps, exact_position) for k in range(len(xy))]
    trajectory = "".join(f"<state>{st}</state>" for st in states[1:])
    return (f'<dynamicObstacle id="{oid}"><type>{kind}</type><shape><rectangle><length>4.5</length><width>1.8</width>'
            f"</rectangle></shape><initialState>{states[0]}</initialState><trajectory>{trajectory}</trajectory>"
            "</dynamicObstacle>")


def write_cross_scenario(path: Path, obstacles: list[str], compress: bool = False) -> Path:
    center, succ, named = _cross_lanelets()
    pred: dict[str, list[str]] = {}
    for a, bs in succ.items():
        for b in bs:
            pred.setdefault(b, []).append(a)
    parts = ['<?xml version="1.0" ?><commonRoad benchmarkID="TEST_Cross-1_1_T-1" commonRoadVersion="2020a" '
             'timeStepSize="0.1">']
    for lid, c in center.items():
        left, right = _bounds(c)
        pts = lambda b: "".join(f"<point><x>{x:.4f}</x><y>{y:.4f}</y></point>" for x, y in b)  # noqa: E731
        parts.append(f'<lanelet id="{lid}"><leftBound>{pts(left)}</leftBound><rightBound>{pts(right)}</rightBound>'
                     + "".join(f'<predecessor ref="{p}"/>' for p in pred.get(lid, []))
                     + "".join(f'<successor ref="{s}"/>' for s in succ.get(lid, []))
                     + "<laneletType>urban</laneletType></lanelet>")
    parts.append('<intersection id="100">')
    for k, (inc, kinds) in enumerate(named.items()):
        refs = "".join(f'<successors{kind} ref="{c}"/>' for kind, cs in kinds.items() for c in cs)
        parts.append(f'<incoming id="{101 + k}"><incomingLanelet ref="{inc}"/>{refs}</incoming>')
    parts.append("</intersection>")
    parts.extend(obstacles)
    parts.append("</commonRoad>")
    text = "".join(parts).encode()
    path.write_bytes(lzma.compress(text) if compress else text)
    return path


def _route(*lanelets: str) -> np.ndarray:
    center, _, _ = _cross_lanelets()
    return np.concatenate([center[lid] for lid in lanelets])


def test_one_intersection_element_is_one_junction_with_an_exit_per_arm(tmp_path):
    m = read_commonroad_map(write_cross_scenario(tmp_path / "cross.xml", []))
    # 2020a names only the first half of a straight connector; the second half belongs to the junction too.
    assert m.intersections["100"] >= {"cNS", "cNS2", "cEW2"}
    assert not m.intersections["100"] & {"inE", "outE", "inS", "outS"}
    (inter,) = commonroad_intersections(m)
    assert inter.intersection_id == "cr_TEST_Cross-1_1_T-1_100"
    assert sorted(g.road_id for g in inter.goals) == ["outE", "outN", "outS", "outW"]
    assert len(inter.lanes) == 12  # every arm to each of the three others
    assert {v.lane_id: v.via_ids for v in inter.lanes}["inW>outE"] == ("cWE", "cWE2")
    # Every goal line lies where its exit road leaves the junction, not inside it.
    for g in inter.goals:
        assert np.linalg.norm(g.line_xy_m.mean(axis=0)) >= BOX_M - 0.5


def test_tracks_are_labelled_by_the_exit_they_cross_and_drops_are_counted(tmp_path):
    obstacles = [
        _obstacle(1, "car", _route("inS", "cSE", "outE")),          # right turn
        _obstacle(2, "truck", _route("inW", "cWE", "cWE2", "outE")),  # straight on
        _obstacle(3, "pedestrian", _route("inN", "cNS", "cNS2", "outS"), speed_mps=1.5),
        _obstacle(4, "car", _route("inN", "cNW", "outW"), exact_position=False),
    ]
    (tmp_path / "scenarios").mkdir()
    write_cross_scenario(tmp_path / "scenarios" / "a.xml.xz", obstacles, compress=True)
    manifest = import_commonroad(tmp_path / "scenarios", tmp_path / "data")
    iid = "cr_TEST_Cross-1_1_T-1_100"
    assert manifest.dropped == {NOT_A_VEHICLE: 1, INEXACT_STATE: 1}
    assert manifest.intersections[iid]["trajectories"] == 2
    frames = read_frames(tmp_path / "data", iid)
    labels = dict(zip(frames.column("trajectory_id").to_pylist(), frames.column("lane_label_id").to_pylist()))
    goals = dict(zip(frames.column("trajectory_id").to_pylist(), frames.column("goal_id").to_pylist()))
    assert goals == {f"{iid}/TEST_Cross-1_1_T-1:1": "xoutE", f"{iid}/TEST_Cross-1_1_T-1:2": "xoutE"}
    assert labels[f"{iid}/TEST_Cross-1_1_T-1:1"] == "inS>outE"
    assert labels[f"{iid}/TEST_Cross-1_1_T-1:2"] == "inW>outE"
    assert read_manifest(tmp_path / "data").generator == "intent import commonroad"


def test_bad_scenarios_are_one_line_errors(tmp_path):
    with pytest.raises(InputError, match="no CommonRoad scenarios"):
        import_commonroad(tmp_path, tmp_path / "out")
    bad = tmp_path / "bad.xml"
    bad.write_text("<commonRoad><lanelet id='1'><leftBound><point><x>a</x><y>0</y></point></leftBound></lanelet>"
                   "</commonRoad>")
    with pytest.raises(InputError, match="bad.xml: lanelet 1"):
        read_commonroad_map(bad)
    bad.write_text("<osm/>")
    with pytest.raises(InputError, match="root element <osm>"):
        read_commonroad_map(bad)
    (tmp_path / "bad.xml.xz").write_bytes(b"\xfd7zXZ broken")
    with pytest.raises(InputError, match="bad.xml.xz: not a readable CommonRoad XML"):
        read_commonroad_map(tmp_path / "bad.xml.xz")


REAL = Path(__file__).resolve().parents[2] / "shared" / "realdata" / "commonroad-ngsim"


@pytest.mark.skipif(not REAL.is_dir(), reason="../shared/realdata/commonroad-ngsim is not on this machine")
@pytest.mark.parametrize("name", ["USA_Lanker-1_10_T-1", "USA_Lanker-2_6_T-1", "USA_Peach-3_1_T-1"])
def test_real_junctions_have_their_goal_lines_on_the_edge(name):
    """NGSIM junctions: the four-arm crossings get four exits, and no goal line lies between the stop lines.
    Each <intersection> element is in one intersection; Peachtree's, joined by lanelets under 20 m, two by two."""
    m = read_commonroad_map(REAL / f"{name}.xml.xz")
    inters = commonroad_intersections(m)
    elements = [e for i in inters for e in i.intersection_id.rsplit("_", 1)[1].split("-")]
    assert sorted(elements) == sorted(m.intersections)
    assert len(inters) == (2 if name.startswith("USA_Peach") else len(m.intersections))
    assert all((i.meta.get("cluster") == "nodes") == ("-" in i.intersection_id.rsplit("_", 1)[1]) for i in inters)
    for inter in inters:
        area = Polygon(inter.outline_xy_m).buffer(-3.0)
        assert not any(area.contains(Point(*g.line_xy_m.mean(axis=0))) for g in inter.goals), inter.intersection_id
    assert max(len(i.goals) for i in inters) >= 4


def test_a_full_disk_is_one_line_and_leaves_no_half_dataset(tmp_path, monkeypatch, capsys):
    import errno
    import os

    import intent.importers.writer as writer
    from intent.cli import main

    write_cross_scenario(tmp_path / "a.xml", [_obstacle(1, "car", _route("inS", "cSE", "outE"))])

    def full(*args, **kwargs):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(tmp_path / "data" / "frames"))

    monkeypatch.setattr(writer, "write_shard", full)
    assert main(["import", "commonroad", "--scenarios", str(tmp_path / "a.xml"), "--out", str(tmp_path / "data"),
                 "--no-progress"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "No space left on device" in err[0]
    assert not (tmp_path / "data").exists() or not any((tmp_path / "data").iterdir())
