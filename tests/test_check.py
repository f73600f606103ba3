"""netgen.check: the map model's invariants, each broken once by a hand-built junction, on every real map
and on every library junction."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from netgen.check import check_intersection, check_map
from netgen.cli import main
from netgen.intersection import ControlType, DrivingSide, Entrance, ExitGoal, Intersection, VirtualLane
from netgen.load import load_intersections

ROOT = Path(__file__).resolve().parents[1]
REALDATA = ROOT / ".." / "shared" / "realdata"
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def _lane(lane_id: str, goal_id: str, entrance_id: str, xy, entry_s_m: float, exit_s_m: float) -> VirtualLane:
    return VirtualLane(lane_id, goal_id, entrance_id, f"{lane_id}:in", f"{lane_id}:out", (),
                       np.asarray(xy, dtype=float), entry_s_m, exit_s_m)


def junction(dx_m: float = 0.0, iid: str = "J", dy_m: float = 0.0) -> Intersection:
    """A sound T: the box [-10, 10]^2, entering from the west (lanes y in [-3.5, 0], right-hand traffic),
    leaving east (straight on) or north (a left turn). The west lane's centreline starts 50 m before the box."""
    d = np.array([dx_m, dy_m])
    straight = _lane("W>E", "xE", "eW", [(-60, -1.75), (60, -1.75)], 50.0, 70.0)
    left = _lane("W>N", "xN", "eW", [(-60, -1.75), (1.75, -1.75), (1.75, 60)], 50.0, 73.5)
    return Intersection(
        iid, "test", (iid,), ControlType.PRIORITY, DrivingSide.RIGHT, d.copy(),
        np.array([(-10, -10), (10, -10), (10, 10), (-10, 10)], dtype=float) + d,
        (Entrance("eW", "W", np.array([(-10, -3.5), (-10, 0.0)]) + d, 0.0, ("W_0",)),),
        (ExitGoal("xE", "E", np.array([(10, -3.5), (10, 0.0)]) + d, 0.0, 1),
         ExitGoal("xN", "N", np.array([(3.5, 10), (0.0, 10)]) + d, np.pi / 2, 1)),
        tuple(replace(v, centerline_xy_m=v.centerline_xy_m + d) for v in (straight, left)))


def found(violations) -> set[tuple[str, str]]:
    return {(v.invariant, v.element) for v in violations}


def test_a_sound_junction_breaks_no_invariant():
    assert check_intersection(junction()) == []
    assert check_map([junction(), junction(100.0, "K")]) == []


def test_a_goal_line_in_the_middle_of_the_box_is_inside_the_outline():
    j = junction()
    bad = replace(j, goals=(replace(j.goals[0], line_xy_m=np.array([(0.0, -3.5), (0.0, 0.0)])), j.goals[1]))
    assert ("inside", "xE") in found(check_intersection(bad))


def test_an_entrance_inside_the_box_is_inside_the_outline():
    j = junction()
    bad = replace(j, entrances=(replace(j.entrances[0], line_xy_m=np.array([(-2.0, -3.5), (-2.0, 0.0)])),))
    assert ("inside", "eW") in found(check_intersection(bad))


def test_an_entering_road_read_as_an_exit_does_not_leave():
    # From the south, driving north: its "goal line" is where it enters the box.
    j = junction()
    north = _lane("S>S", "xS", "eS", [(1.75, -60), (1.75, 60)], 49.5, 50.0)
    bad = replace(j, goals=(*j.goals, ExitGoal("xS", "S", np.array([(0.0, -10), (3.5, -10)]), np.pi / 2, 1)),
                  entrances=(*j.entrances, Entrance("eS", "S", np.array([(0.0, -10), (3.5, -10)]), np.pi / 2, ())),
                  lanes=(*j.lanes, north))
    assert found(check_intersection(bad)) == {("leaves", "xS")}


def test_a_leaving_road_read_as_an_entrance_does_not_enter():
    j = junction()
    out = _lane("E>E", "xE", "eE", [(-60, -1.75), (60, -1.75)], 70.0, 70.5)
    bad = replace(j, entrances=(*j.entrances, Entrance("eE", "E", np.array([(10, -3.5), (10, 0.0)]), 0.0, ())),
                  lanes=(*j.lanes, out))
    assert found(check_intersection(bad)) == {("enters", "eE")}


def test_an_exit_road_that_turns_back_into_the_box_within_20_m_does_not_leave():
    # After the east goal line the road bends north and west into the box again, 12 m on: an inner road.
    j = junction()
    loop = _lane("W>E", "xE", "eW", [(-60, -1.75), (12, -1.75), (12, 5), (-30, 5)], 50.0, 70.0)
    (v,) = [v for v in check_intersection(replace(j, lanes=(loop, j.lanes[1])))]
    assert (v.invariant, v.element) == ("leaves", "xE") and "comes back into the outline" in v.detail


def test_a_goal_line_away_from_the_outline_does_not_leave():
    j = junction()
    far = replace(j.goals[0], line_xy_m=np.array([(25.0, -3.5), (25.0, 0.0)]))
    bad = replace(j, goals=(far, j.goals[1]), lanes=(replace(j.lanes[0], exit_s_m=85.0), j.lanes[1]))
    assert {("leaves", "xE"), ("nodes", "W>E")} <= found(check_intersection(bad))


def test_a_virtual_lane_through_another_node_is_outside_the_outline():
    # The left turn detours 10 m south of the box: it crosses a node the outline does not hold.
    j = junction()
    detour = _lane("W>N", "xN", "eW", [(-60, -1.75), (-10, -1.75), (-10, -20), (1.75, -20), (1.75, 60)],
                   50.0, 50.0 + 18.25 + 11.75 + 30.0)
    assert found(check_intersection(replace(j, lanes=(j.lanes[0], detour)))) == {("nodes", "W>N")}


def test_one_junction_read_as_two_intersections_is_caught_on_the_map():
    # B's box starts 10 m after A's east goal line: one junction, by the 20 m rule, read as two.
    a, b = junction(), junction(30.0, "B")
    assert found(check_map([a, b])) == {("nodes", "xE")}
    assert [v.intersection_id for v in check_map([a, b])] == ["J"]


def test_a_roundabout_read_as_two_intersections_is_caught_on_the_map():
    # A's east exit bends left round a ring (radius 15 m, a quarter turn) and runs north into B's box
    # (x 15..35, y 20..40) 30 m on; nothing leads from B back to A.
    a, b = junction(), junction(25.0, "B", 30.0)
    arc = [(10 + 15 * np.sin(t), 13.25 - 15 * np.cos(t)) for t in np.linspace(0, np.pi / 2, 10)]
    ring = _lane("W>E", "xE", "eW", [(-60, -1.75), *arc, (25, 80)], 50.0, 70.0)
    a = replace(a, lanes=(ring, a.lanes[1]))
    assert check_intersection(a) == [] and check_intersection(b) == []
    (v,) = check_map([a, b])
    assert (v.intersection_id, v.invariant, v.element) == ("J", "nodes", "xE") and "round a ring" in v.detail
    # The same bend with a road back from B into A is two junctions on a curved two-way road.
    back = _lane("B>A", "xN", "eW", [(23.25, 30), (23.25, 13.25), (-5.0, -5.0)], 0.0, 1.0)
    assert not any("ring" in v.detail for v in check_map([a, replace(b, lanes=(*b.lanes, back))]))


def test_an_outline_that_is_no_area_is_a_violation():
    bad = replace(junction(), outline_xy_m=np.array([(0.0, 0.0), (1.0, 0.0)]))
    assert found(check_intersection(bad)) == {("nodes", "outline")}


def test_cli_prints_one_line_per_violation_and_draws_the_intersection(tmp_path, capsys):
    j = junction()
    bad = replace(j, goals=(replace(j.goals[0], line_xy_m=np.array([(0.0, -3.5), (0.0, 0.0)])), j.goals[1]))
    bad.save(tmp_path / "bad.json")
    junction().save(tmp_path / "good.json")
    assert main(["check", str(tmp_path / "good.json")]) == 0
    assert "1 intersection(s), 0 with violations" in capsys.readouterr().out
    assert main(["check", str(tmp_path / "bad.json"), "--plot-dir", str(tmp_path / "figs")]) == 1
    out = capsys.readouterr().out.splitlines()
    assert any(line.startswith(f"{tmp_path / 'bad.json'}: J: inside: xE: goal line runs") for line in out)
    assert (tmp_path / "figs" / "J.png").read_bytes()[:8] == PNG_MAGIC
    assert [p.name for p in (tmp_path / "figs").iterdir()] == ["J.png"]
    (tmp_path / "afile").write_text("")
    assert main(["check", str(tmp_path / "bad.json"), "--plot-dir", str(tmp_path / "afile")]) == 2
    assert "--plot-dir" in capsys.readouterr().err


def test_cli_checks_every_junction_a_catalogue_lists(tmp_path, capsys):
    import json

    j = junction()
    replace(j, goals=(replace(j.goals[0], line_xy_m=np.array([(0.0, -3.5), (0.0, 0.0)])), j.goals[1])).save(
        tmp_path / "bad.json")
    j.save(tmp_path / "good.json")
    items = [{"id": "J", "net": name, "junction": "J"} for name in ("good.json", "bad.json")]
    (tmp_path / "catalogue.json").write_text(json.dumps({"intersections": items}))
    assert main(["check", str(tmp_path / "catalogue.json")]) == 1
    out = capsys.readouterr().out
    assert "2 intersection(s), 1 with violations" in out and "bad.json: J: inside: xE" in out
    assert main(["check", str(tmp_path / "catalogue.json"), "--junction", "J"]) == 2


def _map_lane(lane_id: str, x0: float, x1: float, y: float, succ=(), pred=()):
    from netgen.lanegraph import MapLane

    xs = np.array([x0, x1], dtype=float)
    return MapLane(lane_id, np.stack([xs, [y, y]], 1), np.stack([xs, [y + 1.75] * 2], 1),
                   np.stack([xs, [y - 1.75] * 2], 1), tuple(succ), tuple(pred))


def test_a_source_lane_drawn_onto_another_or_ending_short_is_named_as_the_source_fault():
    from netgen.check import Violation, source_faults
    from netgen.lanegraph import LaneGraph

    # "a" runs east into "b" (linked); "over" has no successor and ends 3 m into "back", a lane against it;
    # "short" ends on no lane; "far" has no successor too, 40 m away from the violations.
    lanes = [_map_lane("a", -50, 0, 0, succ=("b",)), _map_lane("b", 0, 50, 0, pred=("a",)),
             _map_lane("over", -50, 13, 10, pred=("x",)), _map_lane("back", 60, 10, 10, succ=("y",), pred=("z",)),
             _map_lane("short", -50, 0, 30, pred=("x",)), _map_lane("far", -50, -40, -40, pred=("x",))]
    graph = LaneGraph(lanes={v.lane_id: v for v in lanes})
    at = lambda *xy: Violation("J", "inside", "e", "", np.array(xy, dtype=float))  # noqa: E731
    over, short, sound = source_faults(graph, [at((11, 8), (11, 12)), at((1, 28), (1, 32)), at((0, -2), (0, 2))])
    assert over.source_fault == "lane over has no successor and ends on lane back"
    assert "source fault: lane over has no successor and ends on lane back" in over.line()
    assert short.source_fault == "lane short has no successor (the lane after it is missing or cropped off)"
    assert sound.source_fault == "" and "source fault" not in sound.line()


# --- every real map -------------------------------------------------------------------------------

# What the check finds on the real maps today (the pictures: netgen check MAP --plot-dir DIR).
REAL_VIOLATIONS = {
    # A fault of the source map: lanelet 43620 (eastbound, after 43610) has no successor and runs 1.5 m past
    # the east mouth onto the westbound entering lanelet 43490.
    **{f"USA_Peach-4_{k}_T-1.xml.xz": "source fault: 43922's entrance e43494 runs 0.8 m into the outline, over "
                                      "lanelet 43620 drawn onto the opposite approach" for k in (1, 2, 3, 4)},
}


def _real_maps() -> list:
    maps = [*sorted((REALDATA / "lanelet2").glob("*.osm")), *sorted((REALDATA / "taf-bw" / "maps").glob("*.osm")),
            *sorted((REALDATA / "commonroad-ngsim").glob("*.xml.xz")),
            *sorted((REALDATA / "av2").rglob("log_map_archive_*.json"))]
    return [pytest.param(m, id=m.name, marks=[pytest.mark.xfail(strict=True, reason=REAL_VIOLATIONS[m.name])]
                         if m.name in REAL_VIOLATIONS else []) for m in maps]


@pytest.mark.skipif(not REALDATA.is_dir(), reason=f"real data not present: {REALDATA} (the repo's sibling "
                    "../shared/realdata)")
@pytest.mark.parametrize("path", _real_maps())
def test_every_real_map_keeps_the_invariants(path):
    inters = load_intersections(path)
    assert inters, path
    assert [v.line(path.name) for v in check_map(inters)] == []


@pytest.mark.skipif(not REALDATA.is_dir(), reason=f"real data not present: {REALDATA}")
def test_the_peach_4_entrance_is_the_source_maps_fault():
    from netgen.check import source_faults
    from netgen.load import lane_graph

    path = REALDATA / "commonroad-ngsim" / "USA_Peach-4_1_T-1.xml.xz"
    (v,) = source_faults(lane_graph(path), check_map(load_intersections(path)))
    assert (v.invariant, v.element) == ("inside", "e43494")
    assert v.source_fault == "lane 43620 has no successor and ends on lane 43490"


# --- every library junction -----------------------------------------------------------------------

LIBRARY_CHUNK = 25  # junctions a test reads (each SUMO net is read with sumolib: about 0.05 s)


def _library_chunks() -> list:
    from netgen.check import catalogue_nets

    out = []
    for catalogue, counted in (("catalogue.json", 145), ("multinode/catalogue.json", 48)):
        listed = catalogue_nets(ROOT / "networks" / catalogue)
        assert len(listed) == counted, catalogue
        out += [pytest.param(catalogue, listed[k:k + LIBRARY_CHUNK], id=f"{catalogue}[{k}:{k + LIBRARY_CHUNK}]")
                for k in range(0, len(listed), LIBRARY_CHUNK)]
    return out


@pytest.mark.parametrize("catalogue,listed", _library_chunks())
def test_every_library_junction_keeps_the_invariants(catalogue, listed):
    # The SUMO reader's outline is the connectors' area (a node's netconvert shape left connectors out, a
    # cluster's convex hull cut across its mouths): all 193 junctions keep every invariant.
    inters = [i for net, junction_id in listed for i in load_intersections(net, junction_id)]
    assert len(inters) == len(listed)
    assert [v.line(catalogue) for i in inters for v in check_intersection(i)] == []
