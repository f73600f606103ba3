"""The real-data importers checked without real tracks: a round trip from a real map through SUMO and back.

For one Lanelet2 (.osm) or CommonRoad (.xml, .xml.xz) map:
1. `netgen import` converts its lane graph to SUMO, one SUMO node per map-model intersection, and
   names the lanelet of every SUMO lane (netgen.lanegraph_net);
2. `simgen run` drives every such node that offers a choice (catalogue junctions `J<k>`), at the
   importers' 10 Hz and without perception noise, so that recorded = true;
3. simgen.export writes that traffic beside the original map in the map's own format;
4. `intent import interaction|commonroad` imports it back, building the map model from the map.
Then every simgen trajectory is followed to its imported track: its goal agrees if the imported goal
holds the lanelet of the SUMO exit lane, its lane if the imported virtual lane runs from and to the
lanelets of the SUMO virtual lane's entry and exit lanes; a track the importer dropped gets the
importer's own drop reason. A checkpoint is scored on both datasets, in both windows, and on the
simulated trajectories the importer kept (`sim_kept/`), the same tracks as the imported ones.
"""

from __future__ import annotations

import json
import shutil
import sys
from collections import Counter
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import numpy as np

from intent.model_config import PRETRAINED
from intent.studies.robustness import select_trajectories, write_variant
from netgen.errors import InputError
from netgen.importer import import_network
from netgen.io import atomic_write_text, check_output_file, check_output_folder, has_keys, json_result, json_written_by
from netgen.lanegraph_net import read_lane_ids
from simgen.config import preset
from simgen.dataset import read_frames, read_manifest, read_map, trajectories
from simgen.export import Exported, track_format, write_commonroad, write_interaction

AGREE, GOAL_DIFFERS, LANE_DIFFERS = "agree", "goal_differs", "lane_differs"
GENERATOR = "intent roundtrip"
# A map's work folder is ours once it holds this marker; only then are its sub-folders removed and remade.
WORK_MARKER = "roundtrip_map.json"
WORK_SUBS = ("net", "sim", "export", "imported", "sim_kept")
RESULT_JSON = "roundtrip.json"
ROUNDTRIP_JSON = json_result(GENERATOR, has_keys("config", "maps"))
ONLY_ELSEWHERE = "kept_only_at_a_neighbour"


@dataclass(frozen=True)
class RoundTripConfig:
    """One round trip per map: the simulated traffic and the checkpoint scored on both sides."""

    trajectories: int = 200   # simgen trajectories per map, spread over its intersections
    seed: int = 0
    step_length_s: float = 0.1  # the importers' rate (INTERACTION and the CommonRoad NGSIM scenarios)
    checkpoint: str = ""      # "" = the shipped MAAM
    sim_overrides: dict = field(default_factory=dict)  # further simgen RunConfig fields


def write_catalogue(net_dir: Path, name: str) -> list[str]:
    """catalogue.json for the converted network: every junction node J<k> with a choice of exits; the ids."""
    import sumolib  # sumolib reads the node list; read_intersection says which nodes offer a choice
    from netgen.sumo_net import read_intersection

    net_path = net_dir / "net.net.xml"
    nodes = sorted((n.getID() for n in sumolib.net.readNet(str(net_path)).getNodes() if n.getID().startswith("J")),
                   key=lambda j: int(j[1:]))
    entries = []
    for j in nodes:
        try:
            read_intersection(net_path, j)
        except InputError:
            continue  # no entrance reaches two exits on the SUMO side: counted as missing intersections
        entries.append({"id": f"{name}_{j}", "net": "net.net.xml", "junction": j, "split": "test"})
    if not entries:
        raise InputError(f"{net_path}: no junction of the converted map offers a choice of exits")
    atomic_write_text(net_dir / "catalogue.json", json.dumps(entries, indent=1) + "\n")
    return [e["id"] for e in entries]


def simulated_labels(sim_dir: Path, lane_ids: dict[str, str]) -> dict[str, dict]:
    """simgen trajectory id -> its intersection, goal and lane, and the lanelets they were built from."""
    edge_lanelets: dict[str, list[str]] = {}  # SUMO edge -> the lanelets of its lanes
    for sumo_lane, lanelet in sorted(lane_ids.items()):
        edge_lanelets.setdefault(sumo_lane.rsplit("_", 1)[0], []).append(lanelet)
    out = {}
    for iid in sorted(read_manifest(sim_dir).intersections):
        lanes = {v.lane_id: v for v in read_map(sim_dir, iid).lanes}
        for t in trajectories(read_frames(sim_dir, iid)):
            lane = lanes.get(t.lane_label_id or "")
            out[t.trajectory_id] = {
                "intersection_id": iid, "goal_lanelets": sorted(edge_lanelets.get(t.goal_id, [])),
                "lane_lanelets": None if lane is None else [lane_ids.get(lane.from_lane_id), lane_ids.get(lane.to_lane_id)]}
    return out


def imported_labels(imp_dir: Path, source_track) -> dict[str, list[dict]]:
    """simgen trajectory id -> its imported trajectories (one per intersection it was matched to);
    `source_track(track id)` names the simgen trajectory of an imported track id."""
    out: dict[str, list[dict]] = {}
    for iid in sorted(read_manifest(imp_dir).intersections):
        inter = read_map(imp_dir, iid)
        goals = {g.goal_id: g for g in inter.goals}
        lanes = {v.lane_id: v for v in inter.lanes}
        for t in trajectories(read_frames(imp_dir, iid)):
            track = t.trajectory_id[len(iid) + 1:]  # the writer names trajectories <intersection>/<track id>
            lane = lanes[t.lane_label_id]
            out.setdefault(source_track(track), []).append({
                "intersection_id": iid, "goal_lanelets": goals[t.goal_id].road_id.split(","),
                "lane_lanelets": [lane.from_lane_id, lane.to_lane_id]})
    return out


def compare_labels(sim: dict[str, dict], imported: dict[str, list[dict]], drop_reason: dict[str, str]) -> dict:
    """Track-for-track agreement: counts per outcome, and the ids of every disagreeing track.

    The imported intersection of a simulated one is the one where their tracks' goals agree; a track the
    importer kept only at another intersection (its window reaches into a neighbour) is counted apart."""
    pairs: dict[str, str] = {}
    for tid, s in sorted(sim.items()):
        for m in imported.get(tid, []):
            if set(m["goal_lanelets"]) & set(s["goal_lanelets"]):
                pairs.setdefault(s["intersection_id"], m["intersection_id"])
    outcome: dict[str, str] = {}
    elsewhere = 0
    for tid, s in sim.items():
        if tid not in imported:
            outcome[tid] = f"dropped: {drop_reason.get(tid, 'unknown')}"
            continue
        here = [m for m in imported[tid] if m["intersection_id"] == pairs.get(s["intersection_id"])]
        elsewhere += len(imported[tid]) - len(here)
        if not here:
            outcome[tid] = ONLY_ELSEWHERE
        elif not set(here[0]["goal_lanelets"]) & set(s["goal_lanelets"]):
            outcome[tid] = GOAL_DIFFERS
        else:
            outcome[tid] = AGREE if here[0]["lane_lanelets"] == s["lane_lanelets"] else LANE_DIFFERS
    counts = Counter(outcome.values())
    compared = counts[AGREE] + counts[GOAL_DIFFERS] + counts[LANE_DIFFERS]
    n = len(sim)
    return {"trajectories": n, "outcomes": dict(sorted(counts.items())),
            "goal_agreement": (counts[AGREE] + counts[LANE_DIFFERS]) / max(compared, 1),
            "lane_agreement": counts[AGREE] / max(compared, 1),
            "kept_share": compared / max(n, 1),
            "also_matched_elsewhere": elsewhere, "intersection_pairs": pairs,
            "disagreeing": sorted(t for t, o in outcome.items() if o in (GOAL_DIFFERS, LANE_DIFFERS))}


def drop_reasons(kind: str, exported_dir: Path, map_path: Path, names: dict[str, str], kept: set[str]
                 ) -> tuple[dict[str, str], dict[str, float]]:
    """simgen trajectory id -> the importer's reason for every exported track it matched to no intersection
    (those in `kept` it did match, and are not matched again); and for those that crossed no exit, how far
    short of the nearest goal line of the map the track ends (m)."""
    from intent.importers.matching import _DEPTH, NO_EXIT_CROSSED, match_track

    if kind == "interaction":
        from intent.importers.config import InteractionImportConfig
        from intent.importers.interaction import read_track_file, _safe
        from netgen.lanegraph import build_intersections
        from netgen.lanelet2_map import read_lanelet2

        cfg = InteractionImportConfig()
        m = read_lanelet2(map_path, cfg.projection)
        scenario = map_path.name.split(".")[0]
        inters = build_intersections(m.graph, source="", id_prefix=_safe(scenario), cfg=cfg.build)
        files = sorted((exported_dir / "recorded_trackfiles" / scenario).glob("vehicle_tracks_*.csv"))
        tracks = [t for f in files for t in read_track_file(f, scenario, {})]
        graph, match_cfg = m.graph, cfg.match
    else:
        from intent.importers.commonroad import read_obstacle_tracks
        from intent.importers.config import CommonRoadImportConfig
        from netgen.commonroad_map import commonroad_intersections, parse_scenario, read_commonroad_map

        cfg = CommonRoadImportConfig()
        (path,) = sorted(exported_dir.glob("*.xml"))
        root = parse_scenario(path)
        m = read_commonroad_map(path, root)
        inters = commonroad_intersections(m, cfg.build)
        tracks = read_obstacle_tracks(root, m.benchmark_id, m.step_s, {})
        graph, match_cfg = m.graph, cfg.match
    out, short = {}, {}
    for t in tracks:
        tid = names[_source_number(kind, t.track_id)]
        if tid in kept:
            continue
        results = [match_track(t, i, match_cfg, graph) for i in inters]
        if all(isinstance(r, str) for r in results):
            out[tid] = max(results, key=lambda r: _DEPTH[r]) if results else "no_intersection"
            if out[tid] == NO_EXIT_CROSSED:
                short[tid] = _short_of_goal_m(t.xy_m[-1], [g for i in inters for g in i.goals])
    return out, short


def _short_of_goal_m(xy_m, goals) -> float:
    """How far before the nearest goal line (along its heading) a point lies; negative: past it."""
    best = None
    for g in goals:
        a, b = g.line_xy_m
        u = (b - a) / max(float(np.linalg.norm(b - a)), 1e-9)
        along = float((xy_m - a) @ u)
        off = max(0.0, -along, along - float(np.linalg.norm(b - a)))  # beyond the line's ends
        ahead = float((a - xy_m) @ np.array([np.cos(g.heading_rad), np.sin(g.heading_rad)]))
        if best is None or abs(ahead) + off < best[0]:
            best = (abs(ahead) + off, ahead)
    return float("nan") if best is None else best[1]


def _source_number(kind: str, track_id: str) -> str:
    """The exported track number inside an importer's track id (`scenario/file/N#k`, `benchmark:N#k`)."""
    tail = track_id.rsplit("/", 1)[-1] if kind == "interaction" else track_id.rsplit(":", 1)[-1]
    return tail.split("#", 1)[0]


def _scores(data_dir: Path, checkpoint: Path) -> dict:
    from intent.evaluate import evaluate_checkpoint  # torch: only when a model is scored

    r, _ = evaluate_checkpoint(data_dir, "all", checkpoint, progress=False)
    keys = ("trajectories", "frames", "goal_recall", "goal_recall_ci95", "lane_recall", "lane_recall_ci95",
            "goal_recall_in_junction", "goal_recall_in_junction_ci95", "lane_recall_in_junction",
            "lane_recall_in_junction_ci95")
    return {k: r[k] for k in keys}


def _kept_only(kept: set[str]):
    """A write_variant transform (intent.studies.robustness) keeping the trajectories named in `kept`."""

    def transform(inter, cols, start):
        ids = np.asarray(cols["trajectory_id"], dtype=object)[start[:-1]]
        keep = np.flatnonzero([i in kept for i in ids])
        if not len(keep):
            return [], {}
        sub, sub_start = select_trajectories(cols, start, keep)
        return [(inter, sub, sub_start, {})], {}
    return transform


def is_work_folder(folder: Path) -> bool:
    """Whether a folder is a map's round-trip work folder: its WORK_MARKER of intent roundtrip, or (from
    before that marker) the roundtrip.json beside it reports its map."""
    folder = Path(folder)
    if json_written_by(folder / WORK_MARKER, GENERATOR):
        return True
    study = folder.parent / RESULT_JSON
    if not ROUNDTRIP_JSON.is_ours(study):
        return False
    reports = json.loads(study.read_text()).get("maps")
    return isinstance(reports, list) and any(
        isinstance(r, dict) and Path(str(r.get("map", ""))).name.split(".")[0] == folder.name for r in reports)


def is_study(folder: Path) -> bool:
    """Whether a folder holds a round-trip study: its roundtrip.json, or a map's work folder."""
    folder = Path(folder)
    return ROUNDTRIP_JSON.is_ours(folder / RESULT_JSON) or any(is_work_folder(c) for c in folder.iterdir() if c.is_dir())


def check_work_folder(work_dir: Path, inputs: list[Path | None]) -> None:
    """InputError unless work_dir is absent, empty or a work folder of ours, and holds none of `inputs`."""
    check_output_folder(work_dir, is_work_folder, f"round-trip work folder ({WORK_MARKER} of {GENERATOR})", inputs)


def claim_work_folder(map_path: Path, work_dir: Path, inputs: list[Path | None]) -> None:
    """check_work_folder, then the marker that makes it ours, then its sub-folders of an earlier trip removed."""
    check_work_folder(work_dir, inputs)
    work_dir.mkdir(parents=True, exist_ok=True)
    atomic_write_text(work_dir / WORK_MARKER, json.dumps({"generator": GENERATOR, "map": str(map_path)}) + "\n")
    for sub in WORK_SUBS:
        shutil.rmtree(work_dir / sub, ignore_errors=True)


def drive_map(map_path: Path, work_dir: Path, cfg: RoundTripConfig = RoundTripConfig()) -> tuple[str, list[str], Exported]:
    """Steps 1 to 3 in work_dir (net/, sim/, export/): the map's kind, the simulated intersections, the export."""
    from simgen.run import run as simgen_run

    map_path, work_dir = Path(map_path), Path(work_dir)
    kind = track_format(map_path)
    name = "".join(c if c.isalnum() or c in "_.-" else "_" for c in map_path.name.split(".")[0])
    claim_work_folder(map_path, work_dir, [map_path, Path(cfg.checkpoint) if cfg.checkpoint else None])
    import_network(map_path, work_dir / "net")
    sim_ids = write_catalogue(work_dir / "net", name)
    run_cfg = replace(preset("small"), seed=cfg.seed, step_length_s=cfg.step_length_s, max_intersections=0,
                      trajectories_train=0, trajectories_val=0, trajectories_test=cfg.trajectories,
                      noise=replace(preset("small").noise, enabled=False), **cfg.sim_overrides)
    summary = simgen_run(work_dir / "net", work_dir / "sim", run_cfg)
    if not summary.ok:
        raise InputError(f"{map_path}: simgen failed at {', '.join(sorted(summary.failed))}")
    write = write_interaction if kind == "interaction" else write_commonroad
    return kind, sim_ids, write(work_dir / "sim", map_path, work_dir / "export")


def import_back(kind: str, exported: Exported, out_dir: Path):
    """Step 4: the exported traffic through the map format's own importer; returns the manifest."""
    from intent.importers.commonroad import import_commonroad
    from intent.importers.interaction import import_interaction

    if kind == "interaction":
        return import_interaction(exported.maps_dir, exported.tracks_dir, out_dir)
    return import_commonroad(exported.maps_dir, out_dir)


def round_trip(map_path: Path, work_dir: Path, cfg: RoundTripConfig = RoundTripConfig()) -> dict:
    """One map's round trip in work_dir (net/, sim/, export/, imported/, sim_kept/); returns its report."""
    map_path, work_dir = Path(map_path), Path(work_dir)
    kind, sim_ids, exported = drive_map(map_path, work_dir, cfg)
    manifest = import_back(kind, exported, work_dir / "imported")
    names = exported.track_ids
    sim = simulated_labels(work_dir / "sim", read_lane_ids(work_dir / "net"))
    imported = imported_labels(work_dir / "imported", lambda track: names[_source_number(kind, track)])
    reasons, short = drop_reasons(kind, work_dir / "export", map_path, names, set(imported))
    labels = compare_labels(sim, imported, reasons)
    sim_manifest = read_manifest(work_dir / "sim")
    write_variant(work_dir / "sim", work_dir / "sim_kept", "kept by the importer", sorted(sim_manifest.intersections),
                  _kept_only(set(imported)), step_length_s=sim_manifest.step_length_s, params={})
    checkpoint = Path(cfg.checkpoint) if cfg.checkpoint else PRETRAINED
    by_reason = Counter(reasons.values())
    short_m = sorted(short.values())
    return {
        "map": str(map_path), "kind": kind,
        "simulated_intersections": sim_ids,
        "imported_intersections": sorted(manifest.intersections),
        "imported_without_tracks": manifest.config.get("intersections_without_tracks", []),
        "dropped": dict(sorted(manifest.dropped.items())), "dropped_by_track": dict(sorted(by_reason.items())),
        # simgen stops one frame past SUMO's goal line; where the map's own line lies a little further
        # on, the exported track ends short of it
        "no_exit_crossed_short_of_goal_m": {"max": short_m[-1], "median": short_m[len(short_m) // 2]} if short_m else None,
        "labels": labels,
        # "simulated_kept": the simulated trajectories the importer kept, as simgen labelled them
        "model": {"checkpoint": str(checkpoint), "simulated": _scores(work_dir / "sim", checkpoint),
                  "simulated_kept": _scores(work_dir / "sim_kept", checkpoint),
                  "imported": _scores(work_dir / "imported", checkpoint)},
    }


def run_round_trips(maps: list[Path], out_dir: Path, cfg: RoundTripConfig = RoundTripConfig(),
                    progress: bool = True) -> dict:
    """Every map's round trip under out_dir/<map>/; out_dir/roundtrip.json holds the reports and the config."""
    from tqdm import tqdm

    out_dir, maps = Path(out_dir), [Path(m) for m in maps]
    inputs = [*maps, Path(cfg.checkpoint) if cfg.checkpoint else None]
    # every refusal before the first map is driven
    check_output_folder(out_dir, is_study, f"round-trip study ({RESULT_JSON} of {GENERATOR})", inputs)
    check_output_file(out_dir / RESULT_JSON, ROUNDTRIP_JSON, inputs)
    work_dirs = [out_dir / m.name.split(".")[0] for m in maps]
    for m, work_dir in zip(maps, work_dirs):
        track_format(m)
        if work_dirs.count(work_dir) > 1:
            raise InputError(f"{m}: another map has the same name, and so the same work folder {work_dir}")
        check_work_folder(work_dir, inputs)
    reports = []
    for path, work_dir in tqdm(list(zip(maps, work_dirs)), desc="round trips", unit="map", file=sys.stderr,
                               disable=None if progress else True):
        reports.append(round_trip(path, work_dir, cfg))
    result = {"generator": GENERATOR, "config": asdict(cfg), "maps": reports}
    atomic_write_text(out_dir / RESULT_JSON, json.dumps(result, indent=1) + "\n")
    return result


def format_round_trips(result: dict) -> str:
    """One row per map: tracks, kept by the importer, goal and lane agreement, recall on the same tracks
    (simgen's labels and map, and the imported ones)."""
    head = ("| map | sim intersections / imported | tracks | kept | goal agrees | lane agrees | "
            "approach goal sim / imported | inside goal sim / imported |")
    rows = [head, "|" + "---|" * 8]
    for r in result["maps"]:
        lab, sim, imp = r["labels"], r["model"]["simulated_kept"], r["model"]["imported"]
        rows.append(f"| {Path(r['map']).name.split('.')[0]} | {len(r['simulated_intersections'])} / "
                    f"{len(r['imported_intersections'])} | {lab['trajectories']} | {lab['kept_share']:.3f} | "
                    f"{lab['goal_agreement']:.3f} | {lab['lane_agreement']:.3f} | "
                    f"{_ci(sim, 'goal_recall')} / {_ci(imp, 'goal_recall')} | "
                    f"{_ci(sim, 'goal_recall_in_junction')} / {_ci(imp, 'goal_recall_in_junction')} |")
    return "\n".join(rows)


def _ci(scores: dict, key: str) -> str:
    v, ci = scores.get(key), scores.get(f"{key}_ci95")
    if v is None:
        return "-"
    return f"{v:.3f}" + (f" ({ci[0]:.3f}-{ci[1]:.3f})" if ci else "")
