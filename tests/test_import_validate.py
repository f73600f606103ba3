"""Every real set we hold, imported, passes `simgen validate` (the importers' rule for every source).

TAF-BW (INTERACTION layout) and NGSIM (CommonRoad) here; Argoverse 2 in
tests/test_import_av2.py::test_import_passes_simgen_validate. Skipped where ../shared/realdata is absent."""

from __future__ import annotations

from pathlib import Path

import pytest

REALDATA = Path(__file__).resolve().parents[1] / ".." / "shared" / "realdata"
TAF = REALDATA / "taf-bw"
NGSIM = REALDATA / "commonroad-ngsim"


def _import_taf(out: Path):
    from intent.importers.interaction import import_interaction
    return import_interaction(TAF / "maps", TAF / "recorded_trackfiles", out)


# The scenarios whose tracks, cut off inside the junction, once failed validate (the whole set takes 40 s).
NGSIM_CUT_OFF = ("USA_Lanker-1_10_T-1", "USA_Lanker-1_2_T-1", "USA_Lanker-2_10_T-1", "USA_Lanker-2_11_T-1",
                 "USA_Lanker-2_25_T-1", "USA_Lanker-2_6_T-1")


def _import_ngsim(out: Path):
    from intent.importers.commonroad import import_commonroad
    src = out.parent / "ngsim_src"
    src.mkdir()
    for name in NGSIM_CUT_OFF:
        (src / f"{name}.xml.xz").symlink_to((NGSIM / f"{name}.xml.xz").resolve())
    return import_commonroad(src, out)


@pytest.mark.parametrize("source, run", [(TAF, _import_taf), (NGSIM, _import_ngsim)], ids=["taf-bw", "ngsim"])
def test_real_import_passes_simgen_validate(source, run, tmp_path):
    """Tracks cut off inside the junction, first seen inside it, thrown about by the tracker or recorded
    in files of one clock: whatever the importer keeps, validate accepts."""
    if not source.exists():
        pytest.skip(f"real data not present: {source} (the repo's sibling ../shared/realdata)")
    from simgen.validate import validate
    manifest = run(tmp_path / "data")
    assert sum(v["trajectories"] for v in manifest.intersections.values()) > 0
    report = validate(tmp_path / "data")
    assert report.problems == [], report.problems[:3]
