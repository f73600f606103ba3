"""Shared fixtures: tiny hand-built SUMO junctions made with the real netconvert."""

from __future__ import annotations

from pathlib import Path

import pytest

from netgen.sumo_tools import run_netconvert

def build_net(tmp: Path, name: str, nodes: str, edges: str, extra: list[str] | None = None) -> Path:
    """Write plain-XML nodes/edges and build `<name>.net.xml` with netconvert (source coordinates kept)."""
    tmp.mkdir(parents=True, exist_ok=True)
    nod, edg, net = tmp / f"{name}.nod.xml", tmp / f"{name}.edg.xml", tmp / f"{name}.net.xml"
    nod.write_text(f"<nodes>\n{nodes}\n</nodes>\n")
    edg.write_text(f"<edges>\n{edges}\n</edges>\n")
    run_netconvert(["-n", str(nod), "-e", str(edg), "-o", str(net), "--offset.disable-normalization", "true",
                    "--no-warnings", *(extra or [])], nod)
    return net


def _arm(name: str, x: float, y: float, lanes_in: int, lanes_out: int) -> tuple[str, str]:
    node = f'<node id="{name}" x="{x}" y="{y}" type="dead_end"/>'
    edges = (f'<edge id="{name}2C" from="{name}" to="C" numLanes="{lanes_in}" speed="13.9"/>\n'
             f'<edge id="C2{name}" from="C" to="{name}" numLanes="{lanes_out}" speed="13.9"/>')
    return node, edges


def junction(tmp: Path, name: str, arms: list[tuple[str, float, float, int, int]], control: str = "priority",
             extra: list[str] | None = None) -> Path:
    nodes, edges = [f'<node id="C" x="0" y="0" type="{control}"/>'], []
    for arm in arms:
        n, e = _arm(*arm)
        nodes.append(n)
        edges.append(e)
    return build_net(tmp, name, "\n".join(nodes), "\n".join(edges), extra)


FOUR_ARM = [("E", 200, 0, 2, 2), ("N", 0, 200, 1, 1), ("W", -200, 0, 2, 2), ("S", 0, -200, 1, 1)]
# A skewed T: the stem meets the through road at 60 degrees, not 90.
SKEWED_T = [("E", 200, 0, 1, 1), ("W", -200, 0, 1, 1), ("S", -100, -173.2, 1, 1)]


def three_junction_library(root: Path) -> Path:
    """A catalogue of three tiny junctions (a tee, a skewed tee with a signal, a wye), one in the test split."""
    import json

    for name, arms, control in (("tee", [("E", 80, 0), ("W", -80, 0), ("S", 0, -80)], "priority"),
                                ("skew", [("E", 90, 0), ("W", -90, 0), ("S", -40, -75)], "traffic_light"),
                                ("wye", [("E", 80, 0), ("W", -80, 0), ("N", 30, 75)], "priority")):
        junction(root / name, name, [(a, x, y, 1, 1) for a, x, y in arms], control)
    (root / "catalogue.json").write_text(json.dumps([
        {"id": "a_tee", "net": "tee/tee.net.xml", "junction": "C", "split": "train"},
        {"id": "b_skew", "net": "skew/skew.net.xml", "junction": "C", "split": "test"},
        {"id": "c_wye", "net": "wye/wye.net.xml", "junction": "C", "split": "train"},
    ]))
    return root


@pytest.fixture(scope="session")
def four_arm_net(tmp_path_factory) -> Path:
    return junction(tmp_path_factory.mktemp("four"), "four", FOUR_ARM)


@pytest.fixture(scope="session")
def skewed_t_net(tmp_path_factory) -> Path:
    return junction(tmp_path_factory.mktemp("skewt"), "skewt", SKEWED_T, control="traffic_light")


@pytest.fixture
def one_torch_thread():
    """One torch thread: a test's model steps are a few small matrices, and extra threads on a shared
    two-core machine only spin against other jobs (and make learning tests depend on the load)."""
    import torch

    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)
