"""`netgen show` and `draw_intersection`: a real picture of a real junction, and its bad inputs."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import build_net
from netgen.cli import main
from netgen.geometry import road_polygons
from netgen.show import draw_intersection, goal_colors
from netgen.sumo_net import lane_shapes, read_intersection

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def test_show_writes_png_with_goal_colours(four_arm_net, tmp_path, capsys):
    out = tmp_path / "fig.png"
    assert main(["show", str(four_arm_net), "-o", str(out)]) == 0
    assert out.read_bytes()[:8] == PNG_MAGIC
    from matplotlib.image import imread

    rgb = imread(out)[..., :3]  # [H, W, 3] in 0..1
    # Every exit's colour appears in the picture (goal line and dotted virtual lanes).
    for color in goal_colors(4):
        close = np.all(np.abs(rgb - np.asarray(color[:3])) < 0.03, axis=-1)
        assert close.sum() > 50, color
    # The road surface is drawn in light grey.
    assert np.all(np.abs(rgb - 220 / 255) < 0.02, axis=-1).sum() > 1000
    assert [p.name for p in tmp_path.iterdir()] == ["fig.png"]


def test_draw_intersection_elements(four_arm_net):
    from matplotlib.figure import Figure

    it = read_intersection(four_arm_net, "C")
    polys = road_polygons(lane_shapes(four_arm_net, it.center_xy_m, 100.0))
    assert len(polys) >= 8 and all(p.shape[1] == 2 for p in polys)
    fig = Figure()
    ax = fig.add_subplot(1, 1, 1)
    colors = draw_intersection(ax, it, polys)
    assert len(colors) == len(it.goals) == 4
    texts = {t.get_text() for t in ax.texts}
    assert {g.goal_id for g in it.goals} <= texts  # exits named as the predictions name them
    assert {str(i) for i in range(len(it.lanes))} <= texts
    dotted = [ln for ln in ax.lines if ln.get_linestyle() not in ("-", "solid")]
    assert len(dotted) == len(it.lanes)
    x0, x1 = ax.get_xlim()
    assert x0 < it.center_xy_m[0] < x1
    assert "4 exits" in ax.get_title()


def test_import_has_no_side_effects():
    code = "import sys, netgen.show; print('matplotlib.pyplot' in sys.modules, 'matplotlib' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["False", "False"]


def test_show_needs_junction_when_several(tmp_path, capsys):
    # Two crosses, A and B, 200 m apart on one east-west road.
    xy = {"A": (0, 0), "B": (200, 0), "W": (-200, 0), "E": (400, 0), "NA": (0, 200), "SA": (0, -200),
          "NB": (200, 200), "SB": (200, -200)}
    nodes = "\n".join(f'<node id="{n}" x="{x}" y="{y}" type="{"priority" if n in "AB" else "dead_end"}"/>'
                      for n, (x, y) in xy.items())
    pairs = [("W", "A"), ("A", "B"), ("B", "E"), ("NA", "A"), ("SA", "A"), ("NB", "B"), ("SB", "B")]
    edges = "\n".join(f'<edge id="{a}{b}" from="{a}" to="{b}"/>\n<edge id="{b}{a}" from="{b}" to="{a}"/>'
                      for a, b in pairs)
    net = build_net(tmp_path / "src", "two", nodes, edges)
    out = tmp_path / "fig.png"
    assert main(["show", str(net), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert "2 intersections" in err and "--junction" in err and not out.exists()
    assert main(["show", str(net), "--junction", "B", "-o", str(out)]) == 0
    assert out.read_bytes()[:8] == PNG_MAGIC


@pytest.mark.parametrize("argv,needle", [
    (["--junction", "nowhere"], "no junction 'nowhere'"),
    (["--junction", "E"], "no choice"),
])
def test_show_bad_junction(four_arm_net, tmp_path, capsys, argv, needle):
    out = tmp_path / "fig.png"
    assert main(["show", str(four_arm_net), *argv, "-o", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and needle in err[0] and "Traceback" not in err[0]
    assert not any(tmp_path.iterdir())


def test_show_bad_files(four_arm_net, tmp_path, capsys):
    (tmp_path / "routes.xml").write_text("<routes/>")
    (tmp_path / "routes.net.xml").write_text("<routes/>")
    cases = [(tmp_path / "nope.net.xml", "no such map file"), (tmp_path / "routes.net.xml", "not a SUMO network"),
             (tmp_path / "routes.xml", "a CommonRoad scenario has <commonRoad>")]  # .xml: read as CommonRoad
    for net, needle in cases:
        assert main(["show", str(net), "-o", str(tmp_path / "fig.png")]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and needle in err[0]
    assert main(["show", str(tmp_path / "routes.xml"), "-o", str(tmp_path / "fig.jpg")]) == 2
    assert "unsupported image format" in capsys.readouterr().err
    assert main(["show", str(four_arm_net), "-o", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "is a folder" in err[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["routes.net.xml", "routes.xml"]


REALDATA = Path(__file__).resolve().parents[1] / ".." / "shared" / "realdata"


@pytest.mark.skipif(not REALDATA.is_dir(), reason=f"real data not present: {REALDATA} (the repo's sibling "
                    "../shared/realdata)")
@pytest.mark.parametrize("relpath,junction", [
    ("lanelet2/sind_Xian__Xian_Shanglin.osm", None),
    ("commonroad-ngsim/USA_Peach-4_1_T-1.xml.xz", None),
    ("av2/forecasting/0a1e6f0a-1817-4a98-b02e-db8c9327d151/log_map_archive_0a1e6f0a-1817-4a98-b02e-db8c9327d151.json",
     "av2_0a1e6f0a-1817-4a98-b02e-db8c9327d151_j0"),
])
def test_show_draws_every_map_format_with_its_exit_ids_and_lanes(relpath, junction, tmp_path):
    from matplotlib.figure import Figure

    from netgen.load import lane_polygons, load_intersection
    from netgen.show import render

    path = REALDATA / relpath
    out = render(path, tmp_path / "fig.png", junction)
    assert out.read_bytes()[:8] == PNG_MAGIC
    it = load_intersection(path, junction)
    polys = lane_polygons(path, it.center_xy_m, 150.0)
    assert len(polys) >= 8  # the lane surfaces around it, from the source's own lane bounds
    ax = Figure().add_subplot(1, 1, 1)
    draw_intersection(ax, it, polys)
    assert {g.goal_id for g in it.goals} <= {t.get_text() for t in ax.texts}


def test_show_draws_a_map_model_json(four_arm_net, tmp_path):
    read_intersection(four_arm_net, "C").save(tmp_path / "map.json")
    assert main(["show", str(tmp_path / "map.json"), "-o", str(tmp_path / "fig.png")]) == 0
    assert (tmp_path / "fig.png").read_bytes()[:8] == PNG_MAGIC
