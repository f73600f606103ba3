"""Hostile input is one line and exit code 2, never a traceback or an unbounded read (netgen.safe_read).

Bombs are tiny: an entity bomb of three levels, and compressed files that expand past a bound lowered
for the test (the real bounds are checked against the largest real inputs instead).
"""

from __future__ import annotations

import gzip
import json
import lzma
import re
from pathlib import Path

import pytest

from intent import cli as intent_cli
from intent.importers.av2 import read_av2_map
from intent.importers.commonroad import import_commonroad
from netgen import cli as netgen_cli
from netgen import importer, safe_read
from netgen.commonroad_map import file_safe_id
from netgen.errors import InputError
from netgen.library import read_catalogue
from netgen.load import load_intersection
from simgen import cli as simgen_cli
from simgen.dataset import check_id, read_manifest
from simgen.library import read_library
from test_import_commonroad import _obstacle, _route, write_cross_scenario

ROOT = Path(__file__).resolve().parents[1]
REALDATA = ROOT.parent / "shared" / "realdata"
SYNTH_NET = ROOT / "networks" / "synth" / "synth_0_000" / "net.net.xml"

# Three levels of ten: harmless to expand, but the shape of a "billion laughs".
ENTITY_BOMB = ('<?xml version="1.0"?>\n<!DOCTYPE osm [\n <!ENTITY lol "lol">\n'
               ' <!ENTITY lol1 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">\n'
               ' <!ENTITY lol2 "&lol1;&lol1;&lol1;&lol1;&lol1;&lol1;&lol1;&lol1;&lol1;&lol1;">\n]>\n')


def _one_line(capsys, *needles: str) -> str:
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    for needle in needles:
        assert needle in err, err
    return err


def _osm_bomb(path: Path) -> Path:
    path.write_text(ENTITY_BOMB + '<osm version="0.6"><node id="1" lat="0" lon="0"><tag k="name" v="&lol2;"/></node>'
                    '<node id="2" lat="0" lon="0.001"/><way id="3"><nd ref="1"/><nd ref="2"/>'
                    '<tag k="highway" v="primary"/></way></osm>\n')
    return path


@pytest.fixture
def netconvert_calls(monkeypatch) -> list:
    """The real netconvert, with each call recorded."""
    calls = []
    real = importer.run_netconvert

    def recording(*args, **kw):
        calls.append(args)
        return real(*args, **kw)

    monkeypatch.setattr(importer, "run_netconvert", recording)
    return calls


# --- XML entities ---------------------------------------------------------------------------------


def test_an_osm_entity_bomb_is_refused_before_netconvert_runs(tmp_path, capsys, netconvert_calls):
    bomb = _osm_bomb(tmp_path / "laughs.osm")
    assert netgen_cli.main(["import", str(bomb), "--out", str(tmp_path / "out")]) == 2
    _one_line(capsys, "laughs.osm", "<!DOCTYPE", "refused")
    assert netconvert_calls == []
    assert not (tmp_path / "out").exists()


def test_a_gzipped_entity_bomb_and_a_utf16_one_are_refused_too(tmp_path, capsys, netconvert_calls):
    gz = tmp_path / "laughs.osm.gz"
    gz.write_bytes(gzip.compress(_osm_bomb(tmp_path / "plain.osm").read_bytes()))
    assert netgen_cli.main(["import", str(gz), "--out", str(tmp_path / "out")]) == 2
    _one_line(capsys, "laughs.osm.gz", "<!DOCTYPE")
    wide = tmp_path / "wide.osm"
    wide.write_bytes(b"\xff\xfe" + (tmp_path / "plain.osm").read_text().replace("utf-8", "utf-16").encode("utf-16-le"))
    assert netgen_cli.main(["import", str(wide), "--out", str(tmp_path / "out")]) == 2
    _one_line(capsys, "wide.osm", "<!DOCTYPE")
    assert netconvert_calls == []


def test_netgen_cut_refuses_a_network_with_entities_before_netconvert_runs(tmp_path, capsys, netconvert_calls):
    text = SYNTH_NET.read_text()
    net = tmp_path / "city.net.xml"
    net.write_text(text.replace("<net ", '<!DOCTYPE net [<!ENTITY e "x">]>\n<net ', 1))
    assert netgen_cli.main(["cut", str(net), "--junction", "C", "--out", str(tmp_path / "out")]) == 2
    _one_line(capsys, "city.net.xml", "<!DOCTYPE")
    assert netconvert_calls == []


@pytest.mark.parametrize("name", ["net.net.xml", "map.osm", "scenario.xml"])
def test_every_map_reader_refuses_a_doctype(tmp_path, name):
    if name == "net.net.xml":
        text = SYNTH_NET.read_text().replace("<net ", "<!DOCTYPE net [<!ENTITY e 'x'>]>\n<net ", 1)
    elif name == "map.osm":
        text = ENTITY_BOMB + '<osm><node id="1" lat="0" lon="0"><tag k="n" v="&lol2;"/></node></osm>'
    else:
        text = write_cross_scenario(tmp_path / "plain.xml", []).read_text()
        text = text.replace("<commonRoad ", ENTITY_BOMB.split("\n", 1)[1] + "<commonRoad ", 1)
    (tmp_path / name).write_text(text)
    with pytest.raises(InputError, match=f"{name}: holds a <!DOCTYPE declaration"):
        load_intersection(tmp_path / name)


def test_a_doctype_split_between_small_reads_is_still_found(tmp_path):
    path = tmp_path / "split.osm"
    path.write_bytes(b"<?xml version='1.0'?>\n<!DOCTYPE osm []><osm/>")
    with safe_read.open_xml(path) as fh, pytest.raises(InputError, match="split.osm: holds a <!DOCTYPE"):
        while fh.read(3):
            pass


# --- decompressed size -----------------------------------------------------------------------------


def _xz_expanding_past(path: Path, text: bytes, total_bytes: int) -> Path:
    """`text` with XML comments appended until it holds `total_bytes`, xz-compressed (a few KB)."""
    head, tail = text.rsplit(b"</commonRoad>", 1)
    pad = b"<!--" + b" " * (2**16 - 7) + b"-->"
    path.write_bytes(lzma.compress(head + pad * (total_bytes // len(pad) + 1) + b"</commonRoad>" + tail))
    return path


def test_an_xz_map_that_expands_past_the_bound_is_one_line_in_every_command(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(safe_read, "MAP_LIMIT_BYTES", 2**20)
    scenarios = tmp_path / "scenarios"
    scenarios.mkdir()
    text = write_cross_scenario(tmp_path / "plain.xml", [_obstacle(1, "car", _route("inS", "cSE", "outE"))]).read_bytes()
    bomb = _xz_expanding_past(scenarios / "bomb.xml.xz", text, 4 * 2**20)
    assert bomb.stat().st_size < 20_000
    message = "bomb.xml.xz: expands past 1 MiB, the limit for a CommonRoad XML file"
    with pytest.raises(InputError, match=re.escape(message)):
        load_intersection(bomb)
    assert intent_cli.main(["import", "commonroad", "--scenarios", str(scenarios), "--out", str(tmp_path / "d")]) == 2
    _one_line(capsys, message)
    assert not (tmp_path / "d").exists()
    assert intent_cli.main(["predict", "--map", str(bomb), "--tracks", str(tmp_path / "t.csv"),
                            "--out", str(tmp_path / "p.parquet")]) == 2
    _one_line(capsys, message)
    # Below the bound the same scenario reads: the bound is what refused it.
    monkeypatch.setattr(safe_read, "MAP_LIMIT_BYTES", 8 * 2**20)
    assert load_intersection(bomb).intersection_id == "cr_TEST_Cross-1_1_T-1_100"


def test_a_compressed_map_is_measured_before_any_parser_sees_it(tmp_path, monkeypatch):
    monkeypatch.setattr(safe_read, "MAP_LIMIT_BYTES", 2**20)
    # Broken XML at byte 13, then 2 MiB: the size is the error, so no parse was started.
    bomb = tmp_path / "broken.xml.xz"
    bomb.write_bytes(lzma.compress(b"<commonRoad><<" + b" " * 2**21 + b"</commonRoad>"))
    with pytest.raises(InputError, match="broken.xml.xz: expands past 1 MiB"):
        load_intersection(bomb)
    plain = tmp_path / "broken.xml"
    plain.write_bytes(lzma.decompress(bomb.read_bytes()))
    with pytest.raises(InputError, match="broken.xml: is larger than 1 MiB, the limit for a CommonRoad XML file"):
        load_intersection(plain)


def test_a_gzipped_osm_that_expands_past_the_real_bound_never_reaches_netconvert(tmp_path, capsys, netconvert_calls):
    member = gzip.compress(b" " * 2**24, compresslevel=1)  # 16 MiB of blanks in ~16 KB; members concatenate
    big = tmp_path / "big.osm.gz"
    n = safe_read.MAP_LIMIT_BYTES // 2**24 + 1
    big.write_bytes(gzip.compress(b'<?xml version="1.0"?><osm version="0.6">') + member * n
                    + gzip.compress(b"</osm>\n"))
    assert netgen_cli.main(["import", str(big), "--out", str(tmp_path / "out")]) == 2
    _one_line(capsys, "big.osm.gz: expands past 256 MiB, the limit for a map file")
    assert netconvert_calls == []


def test_the_bounds_sit_far_above_the_largest_real_inputs():
    import sumo

    city = Path(sumo.SUMO_HOME) / "tools" / "game" / "DRT" / "osm.net.xml"  # 1,911 junctions
    if not city.is_file():
        pytest.skip(f"{city}: the eclipse-sumo wheel's city network is not installed")
    assert safe_read.MAP_LIMIT_BYTES >= 20 * city.stat().st_size
    scenarios = sorted((REALDATA / "commonroad-ngsim").glob("*.xml.xz"))
    if not scenarios:
        pytest.skip("../shared/realdata/commonroad-ngsim is not on this machine")
    largest = max(len(safe_read.read_bytes_bounded(p, safe_read.MAP_LIMIT_BYTES, xml=True)) for p in scenarios)
    assert safe_read.MAP_LIMIT_BYTES >= 20 * largest
    maps = sorted((REALDATA / "av2").rglob("log_map_archive_*.json"))
    assert max(p.stat().st_size for p in maps) * 20 <= safe_read.JSON_LIMIT_BYTES
    assert all(safe_read.nesting_depth(safe_read.load_json(p)) <= 5 for p in maps)


# --- JSON and TOML --------------------------------------------------------------------------------


def test_nesting_depth_counts_levels_of_lists_and_objects():
    assert safe_read.nesting_depth(3) == 0
    assert safe_read.nesting_depth([]) == 1
    assert safe_read.nesting_depth({"a": [1, {"b": []}], "c": 2}) == 4


def test_a_manifest_that_is_not_utf8_or_nested_too_deep_is_one_line(tmp_path, capsys):
    data = tmp_path / "data"
    data.mkdir()
    (data / "manifest.json").write_bytes(b'{"generator": "simgen \xff"}')
    with pytest.raises(InputError, match=r"manifest.json: not UTF-8 text \(byte 22"):
        read_manifest(data)
    (data / "manifest.json").write_text("[" * 100_000 + "]" * 100_000)
    with pytest.raises(InputError, match="manifest.json: nested deeper than 64 levels"):
        read_manifest(data)
    assert simgen_cli.main(["stats", str(data)]) == 2
    _one_line(capsys, "manifest.json: nested deeper than 64 levels")


def test_a_catalogue_that_is_not_utf8_or_nested_too_deep_is_one_line(tmp_path):
    lib = tmp_path / "lib"
    lib.mkdir()
    (lib / "catalogue.json").write_bytes(b'{"intersections": [{"id": "\xe9"}]}')
    with pytest.raises(InputError, match="catalogue.json: not UTF-8 text"):
        read_library(lib)
    (lib / "catalogue.json").write_text('{"intersections": ' + "[" * 5000 + "]" * 5000 + "}")
    for read in (read_library, read_catalogue):
        with pytest.raises(InputError, match="catalogue.json: nested deeper than 64 levels"):
            read(lib)


def test_a_map_model_json_nested_too_deep_is_one_line(tmp_path):
    (tmp_path / "map.json").write_text('{"schema_version": ' + "[" * 100_000 + "]" * 100_000 + "}")
    with pytest.raises(InputError, match="map.json: nested deeper than 64 levels"):
        load_intersection(tmp_path / "map.json")
    (tmp_path / "list.json").write_text("[1, 2]")
    with pytest.raises(InputError, match="list.json: not a map-model JSON"):
        load_intersection(tmp_path / "list.json")


@pytest.mark.parametrize("content, problem", [
    (b'lr = "\xff"\n', "not UTF-8 text"),
    (b"lr = " + b"[" * 5000 + b"]" * 5000 + b"\n", "nested deeper than 64 levels"),
    (b"x" + b".x" * 100 + b" = 1\n", "nested deeper than 64 levels"),
])
def test_a_toml_config_that_is_not_utf8_or_nested_too_deep_is_one_line(tmp_path, capsys, content, problem):
    (tmp_path / "c.toml").write_bytes(content)
    assert intent_cli.main(["train", "--data", str(tmp_path / "none"), "--out", str(tmp_path / "run"),
                            "--config", str(tmp_path / "c.toml")]) == 2
    _one_line(capsys, f"c.toml: {problem}")
    assert not (tmp_path / "run").exists()


# --- Argoverse 2 maps -------------------------------------------------------------------------------


def _segment(**changes) -> dict:
    seg = {"id": 1, "is_intersection": False, "lane_type": "VEHICLE", "successors": [], "predecessors": [],
           "left_lane_boundary": [{"x": 0.0, "y": 1.5, "z": 0.0}, {"x": 30.0, "y": 1.5, "z": 0.0}],
           "right_lane_boundary": [{"x": 0.0, "y": -1.5, "z": 0.0}, {"x": 30.0, "y": -1.5, "z": 0.0}]}
    seg.update(changes)
    return {k: v for k, v in seg.items() if v is not ...}


def _av2_map(tmp_path: Path, doc) -> Path:
    path = tmp_path / "log_map_archive_test.json"
    path.write_text(json.dumps(doc))
    return path


def test_a_well_formed_av2_map_reads(tmp_path):
    graph = read_av2_map(_av2_map(tmp_path, {"lane_segments": {"1": _segment()}}))
    assert list(graph.lanes) == ["1"]
    assert graph.lanes["1"].centerline_xy_m[0].tolist() == [0.0, 0.0]


@pytest.mark.parametrize("doc, problem", [
    ([1, 2], "no \"lane_segments\" object"),
    ({"lane_segments": [_segment()]}, "no \"lane_segments\" object"),
    ({"lane_segments": {"1": [1, 2]}}, "lane segment 1 is not an object"),
    ({"lane_segments": {"1": _segment(lane_type=["VEHICLE"])}}, "no vehicle lane segments"),
    ({"lane_segments": {"1": _segment(left_lane_boundary=...)}}, "lane segment 1 lacks 'left_lane_boundary'"),
    ({"lane_segments": {"1": _segment(left_lane_boundary=3)}}, "left_lane_boundary must be a list"),
    ({"lane_segments": {"1": _segment(left_lane_boundary=[[0, 1], [2, 3]])}}, "left_lane_boundary must be a list"),
    ({"lane_segments": {"1": _segment(right_lane_boundary=[{"x": 0}, {"x": 1}])}}, "lacks 'y'"),
    ({"lane_segments": {"1": _segment(right_lane_boundary=[{"x": "a", "y": 0}, {"x": 1, "y": 0}])}}, "non-numeric"),
    ({"lane_segments": {"1": _segment(right_lane_boundary=[{"x": 0, "y": 0}])}}, "at least two finite points"),
    ({"lane_segments": {"1": _segment(centerline={"x": 0})}}, "centerline must be a list"),
    ({"lane_segments": {"1": _segment(successors=7)}}, "successors must be a list of lane segment ids"),
    ({"lane_segments": {"1": _segment(predecessors=[{"id": 2}])}}, "predecessors must be a list"),
    ({"lane_segments": {"1": _segment(is_intersection="yes")}}, "is_intersection must be true or false"),
])
def test_an_av2_map_of_the_wrong_shape_is_one_error_naming_the_file(tmp_path, doc, problem):
    with pytest.raises(InputError, match=re.escape(problem)) as info:
        read_av2_map(_av2_map(tmp_path, doc))
    assert "log_map_archive_test.json" in str(info.value)


def test_an_av2_map_that_is_not_utf8_is_one_line(tmp_path):
    path = tmp_path / "log_map_archive_test.json"
    path.write_bytes(b'{"lane_segments": {"\xff": {}}}')
    with pytest.raises(InputError, match="log_map_archive_test.json: not UTF-8 text"):
        read_av2_map(path)


# --- CommonRoad ids ---------------------------------------------------------------------------------


def test_file_safe_id_folds_accents_and_keeps_ids_apart():
    assert file_safe_id("cr_USA_Lanker-1_10_T-1_100") == "cr_USA_Lanker-1_10_T-1_100"  # ASCII ids unchanged
    assert file_safe_id("cr_A b#c_1") == "cr_A_b_c_1"
    folded = file_safe_id("cr_Ñandú_1")
    assert re.fullmatch(r"cr_Nandu_1_[0-9a-f]{8}", folded) and folded == file_safe_id("cr_Ñandú_1")
    assert file_safe_id("cr_Nandú_1") not in (folded, "cr_Nandu_1")
    assert check_id(file_safe_id("cr_北京_1")) != check_id(file_safe_id("cr_上海_1"))


def test_a_scenario_whose_benchmark_id_holds_a_non_ascii_letter_imports_beside_the_others(tmp_path):
    scenarios = tmp_path / "scenarios"
    scenarios.mkdir()
    car = [_obstacle(1, "car", _route("inS", "cSE", "outE"))]
    write_cross_scenario(scenarios / "a.xml", car)
    text = write_cross_scenario(tmp_path / "b.xml", car).read_text()
    (scenarios / "b.xml").write_text(text.replace('benchmarkID="TEST_Cross-1_1_T-1"', 'benchmarkID="TEST_Ñandú-1_1_T-1"'))
    manifest = import_commonroad(scenarios, tmp_path / "data")
    iid = file_safe_id("cr_TEST_Ñandú-1_1_T-1_100")
    assert iid.startswith("cr_TEST_Nandu-1_1_T-1_100_")
    assert sorted(manifest.intersections) == sorted(["cr_TEST_Cross-1_1_T-1_100", iid])
    assert manifest.intersections[iid]["trajectories"] == 1


def test_a_broken_junction_json_beside_a_net_is_ignored_and_lane_ids_json_is_one_error(tmp_path):
    from netgen.lanegraph_net import read_lane_ids
    from netgen.synth_cluster import synth_cluster_junction

    (tmp_path / "net.net.xml").write_text(SYNTH_NET.read_text())
    (tmp_path / "junction.json").write_text('{"junction": ' + "[" * 100_000 + "]" * 100_000 + "}")
    assert synth_cluster_junction(tmp_path / "net.net.xml") is None
    assert load_intersection(tmp_path / "net.net.xml").junction_ids == ("C",)
    (tmp_path / "lane_ids.json").write_text('{"a": ' + "[" * 100_000 + "]" * 100_000 + "}")
    with pytest.raises(InputError, match="lane_ids.json: nested deeper than 64 levels"):
        read_lane_ids(tmp_path)


def test_a_deeply_nested_json_is_never_ours_and_netgen_check_of_one_is_one_line(tmp_path, capsys):
    # The "is this output ours?" readers and netgen check's catalogue reader go through the same bound.
    from intent.run_folder import holds_run_config
    from netgen.io import json_written_by

    nested = "[" * 5000 + "]" * 5000
    (tmp_path / "run").mkdir()
    (tmp_path / "run" / "config.json").write_text(nested)
    (tmp_path / "result.json").write_text(nested)
    (tmp_path / "catalogue.json").write_text(nested)
    assert not json_written_by(tmp_path / "result.json", "intent eval")
    assert not holds_run_config(tmp_path / "run")
    assert netgen_cli.main(["check", str(tmp_path / "catalogue.json")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "nested deeper than" in err[0], err
