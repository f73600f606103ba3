"""`intent`: train, evaluate, show and compare the open-set intention models."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path

from netgen.cli_util import run_cli
from netgen.errors import InputError
from netgen.io import (FIGURE, OutputKind, atomic_write_text, check_output_file, has_keys, is_within, json_result,
                       same_path)
from netgen.config import AT_LEAST_ONE, SEED, Range, check_range
from intent.studies.ceiling import CEILING_RANGES, DEFAULT_INPUTS, INPUT_GROUPS, MODEL_INPUTS
from intent.config import TRAIN_RANGES, add_config_flags, resolve
from intent.metrics import HEADLINE_MAX_TIME_TO_ENTRY_S
from intent.importers import cli as importers_cli
from intent.model_config import READOUTS, VARIANTS
from intent.studies.robustness import NOISE_RANGES


# The numeric options of eval, robust and ceiling (argparse dest -> allowed values); train and report
# options are config fields, checked by their dataclasses.
OPTION_RANGES: dict[str, Range] = {**NOISE_RANGES, **CEILING_RANGES, "threads": TRAIN_RANGES["threads"]}


ANY_FILE = OutputKind("file", lambda path: True)  # a bare output dest: only where it can be written
EVAL_JSON = json_result("intent eval", has_keys("model", "split", "frame_window", "goal_recall"))
ROBUST_JSON = json_result("intent robust", lambda d: bool(d) and all(
    isinstance(v, dict) and v.get("variant") == k for k, v in d.items()))  # {variant: its summary}
REPORT_JSON = json_result("intent report", has_keys("data", "split", "models", "real"))
REPORT_MD = OutputKind("table of intent report (report.json beside it)",
                       lambda p: REPORT_JSON.is_ours(p.with_suffix(".json")))
COMPARE_JSON = json_result("intent compare", has_keys("data", "split", "a", "b", "approach", "inside"))
CEILING_JSON = json_result("intent ceiling", has_keys("shared_lane_frames", "window_recall_if_every_other_frame_right"))


def check_options(args: argparse.Namespace, outputs: Sequence[str] | Mapping[str, OutputKind] = (),
                  inputs: Sequence[str] = ()) -> None:
    """Every numeric option given in range and every output file one that may be written (a dest with its
    kind; a bare dest: writable), none of the `inputs` dests, before any work starts."""
    for dest, allowed in OPTION_RANGES.items():
        value = getattr(args, dest, None)
        if value is not None:
            check_range("--" + dest.replace("_", "-"), value, allowed)
    kinds = outputs if isinstance(outputs, Mapping) else dict.fromkeys(outputs, ANY_FILE)
    sources = [getattr(args, dest) for dest in inputs]
    for dest, kind in kinds.items():
        if getattr(args, dest) is not None:
            check_output_file(getattr(args, dest), kind, sources, "--" + dest.replace("_", "-"))


def _cmd_train(args: argparse.Namespace) -> int:
    from intent.run_folder import check_run_out

    config = resolve(args.model, args.config, args)
    check_run_out(args.out, args.resume)  # before torch is imported (seconds): a wrong --out is refused at once
    from intent.train import train

    row = train(args.data, args.out, config, resume=args.resume, progress=args.progress)
    print(json.dumps(row))
    return 0


def _cmd_eval(args: argparse.Namespace) -> int:
    from intent.evaluate import evaluate_checkpoint, plot_calibration, plot_recall_vs_entry
    from intent.metrics import format_summary

    from intent.export import PREDICTIONS

    check_options(args, {"json": EVAL_JSON, "predictions": PREDICTIONS, "plot": FIGURE, "calibration_plot": FIGURE,
                         "roundabout_plot": FIGURE}, inputs=("checkpoint", "data"))  # before the evaluation, not after it
    _distinct_outputs(args, ("json", "predictions", "plot", "calibration_plot", "roundabout_plot"))
    if args.roundabout_plot is not None:
        from intent.roundabout import has_roundabout

        if not has_roundabout(args.data):  # before the evaluation, not after it
            raise InputError(f"--roundabout-plot: {args.data} has no roundabout")
    window = None if args.every_frame else args.max_time_to_entry_s
    result, preds = evaluate_checkpoint(args.data, args.split, args.checkpoint, progress=args.progress,
                                        max_time_to_entry_s=window, threads=args.threads,
                                        goal_readout=args.goal_readout)
    from intent.roundabout import format_roundabout, plot_roundabout, roundabout_result

    roundabouts = roundabout_result(args.data, preds, window)
    if roundabouts is not None:
        result["roundabout_exits"] = roundabouts
    print(format_summary(result))
    if roundabouts is not None:
        print(format_roundabout(roundabouts))
    if args.predictions is not None:
        from intent.export import write_predictions

        provenance = {"checkpoint": str(args.checkpoint), "model": result["model"], "data": str(args.data),
                      "split": args.split, "goal_readout": result["goal_readout"]}
        write_predictions(args.predictions, args.data, preds, provenance)
    if args.json is not None:
        atomic_write_text(args.json, json.dumps({"generator": "intent eval", **result}, indent=1))
    if args.plot is not None:
        plot_recall_vs_entry(result, args.plot)
    if args.calibration_plot is not None:
        plot_calibration(result, args.calibration_plot)
    if args.roundabout_plot is not None:
        if roundabouts is None:
            raise InputError(f"--roundabout-plot: {args.data} has no roundabout in split {args.split!r}")
        plot_roundabout(roundabouts, args.roundabout_plot, f"{result['model']} on {result['split']}: "
                        f"leave or stay at roundabout exits")
    return 0


def _distinct_outputs(args: argparse.Namespace, dests: Sequence[str]) -> None:
    """InputError where two output options name the same file: the later write would replace the earlier."""
    given = [(d, getattr(args, d)) for d in dests if getattr(args, d) is not None]
    for i, (a, path_a) in enumerate(given):
        for b, path_b in given[i + 1:]:
            if same_path(path_a, path_b):
                raise InputError(f"--{a.replace('_', '-')} and --{b.replace('_', '-')} both name {path_a}")


def _cmd_show(args: argparse.Namespace) -> int:
    from intent.show import show_trajectory

    check_options(args, {"output": FIGURE}, inputs=("checkpoint", "data"))
    print(json.dumps(show_trajectory(args.data, args.trajectory, args.checkpoint, args.output)))
    return 0


def _cmd_predict(args: argparse.Namespace) -> int:
    from intent.export import PREDICTIONS, TRACK_PREDICTIONS_SCHEMA, write_tables
    from intent.predictor import Predictor
    from intent.track_files import WIDE, load_junction, predict_file, read_tracks, track_source, wide_path, write_wide

    wide = wide_path(args.out)
    check_options(args, {"out": PREDICTIONS}, inputs=("map", "tracks", "checkpoint"))
    check_output_file(wide, WIDE, [args.map, args.tracks, args.checkpoint], option="--out (its wide table)")
    junction = load_junction(args.map, args.tracks, args.junction)  # a TAF-BW map about its tracks' origin
    not_read: dict[str, int] = {}  # a recording's tracks (CommonRoad: obstacles) that are no vehicle tracks
    tracks = read_tracks(args.tracks, not_read)
    predictor = (Predictor.pretrained(threads=args.threads) if args.checkpoint is None
                 else Predictor.from_checkpoint(args.checkpoint, threads=args.threads))
    result = predict_file(predictor, junction, tracks, progress=args.progress)
    provenance = {"checkpoint": str(args.checkpoint or "pretrained"), "map": str(args.map),
                  "junction": junction.intersection_id, "tracks": str(args.tracks), "goal_readout": predictor.readout,
                  "skipped": result.skipped, "resets": result.resets, "not_read": not_read}
    write_tables(args.out, [result.long], provenance, TRACK_PREDICTIONS_SCHEMA)
    write_wide(wide, result.wide, provenance)
    vehicles = len(set(result.wide.column("vehicle_id").to_pylist()))
    dropped = ", ".join(f"{k} {v}" for k, v in result.skipped.items()) or "none"
    restarted = "".join(f"; restarted: {k} {v}" for k, v in result.resets.items())
    if not_read:
        what = "obstacles" if track_source(args.tracks) == "commonroad" else "tracks"
        restarted += f"; {what} not read: " + ", ".join(f"{k} {v}" for k, v in sorted(not_read.items()))
    print(f"intent predict: {result.wide.num_rows} frames of {vehicles} vehicles at {junction.intersection_id} "
          f"({len(junction.goals)} exits, {len(junction.lanes)} virtual lanes); no prediction: {dropped}{restarted} "
          f"-> {args.out}, {wide}")
    return 0


def _cmd_replay(args: argparse.Namespace) -> int:
    from intent.replay import REPLAY, predictions_from_tables, read_predictions, replay_html, write_replay
    from intent.track_files import load_junction, read_tracks

    check_options(args, {"out": REPLAY}, inputs=("map", "tracks", "predictions", "checkpoint"))
    if args.predictions is not None and args.checkpoint is not None:
        raise InputError("--predictions reads the predictions from a file, --checkpoint makes them here: give one")
    junction = load_junction(args.map, args.tracks, args.junction)  # in the tracks' frame, as intent predict reads it
    tracks = read_tracks(args.tracks)
    if args.predictions is not None:
        preds, source = read_predictions(args.predictions, junction), str(args.predictions)
    else:
        from intent.predictor import Predictor
        from intent.track_files import predict_file

        predictor = (Predictor.pretrained(threads=args.threads) if args.checkpoint is None
                     else Predictor.from_checkpoint(args.checkpoint, threads=args.threads))
        result = predict_file(predictor, junction, tracks, progress=args.progress)
        source = f"made by intent replay with {args.checkpoint or 'the pretrained model'}"
        preds = predictions_from_tables(junction, result.long, result.wide, source)
    page = replay_html(junction, tracks, preds, f"{junction.intersection_id}: {args.tracks.name}", source)
    write_replay(args.out, page)
    vehicles = len(set(tracks["vehicle_id"].tolist()))
    print(f"intent replay: {vehicles} vehicles over {len(set(tracks['timestamp_s'].tolist()))} frames at "
          f"{junction.intersection_id}, {len(preds.frame)} of their {len(tracks['timestamp_s'])} rows predicted "
          f"-> {args.out}")
    return 0


def _cmd_export(args: argparse.Namespace) -> int:
    from intent.onnx_export import export_onnx

    meta = export_onnx(args.checkpoint, args.out, goal_readout=args.goal_readout)
    print(json.dumps({"out": str(args.out), **meta}))
    return 0


def _cmd_report(args: argparse.Namespace) -> int:
    from intent.studies.report import ALL_MODELS, format_report, run_report

    models = tuple(m for m in args.models.split(",") if m) if args.models else ALL_MODELS
    unknown = [m for m in models if m not in VARIANTS]
    if unknown:
        raise InputError(f"--models: unknown model {unknown[0]!r}; choose from {', '.join(VARIANTS)}")
    configs = {m: resolve(m, args.config, args) for m in models}
    seeds = _seeds(args.seeds)
    for data in (args.data, *args.real):
        if is_within(args.out, data):
            raise InputError(f"--out {args.out}: lies inside the input dataset {data}; nothing written")
    check_output_file(args.out / "report.json", REPORT_JSON, option="--out")
    check_output_file(args.out / "report.md", REPORT_MD, option="--out")
    results = run_report(args.data, args.out, configs, split=args.split, real_dirs=tuple(args.real),
                         seeds=seeds, progress=args.progress)
    print(format_report(results))
    return 0


def _seeds(text: str | None) -> tuple[int, ...]:
    """--seeds S,S,.. as integers, each checked; () where not given."""
    try:
        seeds = tuple(int(s) for s in text.split(",") if s.strip()) if text else ()
    except ValueError:
        raise InputError(f"--seeds: expected comma-separated integers, got {text!r}") from None
    for seed in seeds:
        check_range("--seeds", seed, SEED)
    return seeds


def _cmd_scale(args: argparse.Namespace) -> int:
    from intent.studies.scale import format_scale, run_scale

    check_range("--draw-seed", args.draw_seed, SEED)
    if args.out.exists() and not args.out.is_dir():
        raise InputError(f"--out {args.out}: is a file, not a study folder")
    config = resolve(args.model, args.config, args)
    results = run_scale(args.base, args.extra, args.out, config, sizes=[s.strip() for s in args.sizes.split(",")],
                        seeds=_seeds(args.seeds) or (config.train.seed,), draw_seed=args.draw_seed,
                        split=args.split, real_dirs=tuple(args.real), progress=args.progress)
    print(format_scale(results))
    print(f"wrote {args.out / 'scale.md'} and {args.out / 'scale.png'}")
    return 0


def _cmd_robust(args: argparse.Namespace) -> int:
    from intent.studies.robustness import NoiseSpec, format_robustness, run_robustness

    check_options(args, {"json": ROBUST_JSON}, inputs=("checkpoint", "data"))
    variants = tuple(v for v in args.variants.split(",") if v)
    noise = NoiseSpec(position_sigma_m=args.position_sigma_m, heading_sigma_deg=args.heading_sigma_deg,
                      drop_prob=args.drop_prob)
    results = run_robustness(args.data, args.split, args.checkpoint, work_dir=args.work, seed=args.seed,
                             max_time_to_entry_s=args.max_time_to_entry_s, every_frame=args.every_frame,
                             variants=variants, noise=noise, progress=args.progress, threads=args.threads,
                             goal_readout=args.goal_readout)
    print(format_robustness(results))
    if args.json is not None:
        atomic_write_text(args.json, json.dumps(results, indent=1))
    return 0


def _cmd_compare(args: argparse.Namespace) -> int:
    from intent.studies.paired import compare_checkpoints, format_comparison

    check_options(args)
    if args.json is not None:  # never over the dataset or a checkpoint it reads
        check_output_file(args.json, COMPARE_JSON, [*args.data, *args.a, *args.b], "--json")
    result = compare_checkpoints(args.data, args.split, args.a, args.b, progress=args.progress,
                                 max_time_to_entry_s=args.max_time_to_entry_s)
    print(format_comparison(result))
    if args.json is not None:
        atomic_write_text(args.json, json.dumps(result, indent=1))
    return 0


def _cmd_ceiling(args: argparse.Namespace) -> int:
    from intent.studies.ceiling import format_ceiling, run_ceiling

    check_options(args, {"json": CEILING_JSON}, inputs=("data", "fit_data"))
    result = run_ceiling(args.data, args.split, history_s=args.history_s, max_time_to_entry_s=args.max_time_to_entry_s,
                         seed=args.seed, max_train_frames=args.max_train_frames, fit_data_dir=args.fit_data,
                         inputs=tuple(g for g in args.inputs.split(",") if g), progress=args.progress)
    print(format_ceiling(result))
    if args.json is not None:
        atomic_write_text(args.json, json.dumps(result, indent=1))
    return 0


def _cmd_roundtrip(args: argparse.Namespace) -> int:
    from intent.studies.roundtrip import RoundTripConfig, format_round_trips, run_round_trips

    check_range("--trajectories", args.trajectories, AT_LEAST_ONE)
    cfg = RoundTripConfig(trajectories=args.trajectories, seed=args.seed, checkpoint=str(args.checkpoint or ""))
    result = run_round_trips(args.maps, args.out, cfg, progress=args.progress)
    print(format_round_trips(result))
    print(f"wrote {args.out / 'roundtrip.json'}")
    return 0


_READOUT_HELP = ("read the exit probabilities from the goal attention (goal, the paper), the lane attention's mass "
                 "per exit (lanes) or their geometric mean (both); default: the run's --arch-goal-readout")


def _add_map_args(p: argparse.ArgumentParser) -> None:
    """--map and --junction, as predict and replay read a junction (intent.track_files.load_junction)."""
    p.add_argument("--map", type=Path, required=True, help="the junction's map: SUMO .net.xml[.gz], Lanelet2 .osm, "
                   "CommonRoad .xml[.xz], an Argoverse 2 log_map_archive_*.json or map-model .json")
    p.add_argument("--junction", help="which intersection of the map (a SUMO node id or the importer's id)")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="intent",
        description="Open-set intersection intention prediction: the MAAM model, its baselines, training and "
        "per-frame evaluation on unseen intersections.")
    sub = parser.add_subparsers(title="commands", metavar="COMMAND")
    progress = dict(action=argparse.BooleanOptionalAction, default=True, help="progress bars on stderr")

    p = sub.add_parser("train", help="train one model on a dataset's train split, validating on val")
    p.add_argument("--data", type=Path, required=True, action="append",
                   help="dataset folder (manifest.json, maps/, frames/), or a text file that lists dataset folders, "
                   "one a line (relative to the file; # starts a comment); repeat it to train on several together")
    p.add_argument("--out", type=Path, required=True,
                   help="run folder (runs/NAME): checkpoints, config, metrics, the datasets it used (data.json)")
    p.add_argument("--model", default="maam", choices=list(VARIANTS), help="model variant (default maam)")
    p.add_argument("--config", type=Path, help="TOML file of overrides (train keys, [model], [features])")
    p.add_argument("--resume", action=argparse.BooleanOptionalAction, default=False,
                   help="continue the run in --out from its last.pt")
    p.add_argument("--progress", **progress)
    add_config_flags(p)
    p.set_defaults(func=_cmd_train)

    p = sub.add_parser("eval", help="per-frame recall of a checkpoint on one split")
    p.add_argument("--data", type=Path, required=True)
    p.add_argument("--split", default="unseen", choices=["unseen", "seen", "train", "val", "test", "all"],
                   help="unseen = test intersections (default), seen = train, all = every intersection")
    p.add_argument("--checkpoint", type=Path, required=True, help="best.pt or last.pt of a run")
    p.add_argument("--json", type=Path, help="write the full result as JSON here")
    p.add_argument("--predictions", type=Path, metavar="PARQUET",
                   help="write the probability of every goal and lane at every stored frame here, a row per "
                   "frame and candidate (docs/dataset.md)")
    p.add_argument("--plot", type=Path, help="write recall vs. distance/time to the junction entry (PNG, or any "
                   "image suffix matplotlib writes: .pdf, .svg, ...)")
    p.add_argument("--calibration-plot", type=Path, metavar="PNG",
                   help="write the reliability diagram of the goal and lane probabilities in the window")
    p.add_argument("--roundabout-plot", type=Path, metavar="PNG",
                   help="write leave-or-stay accuracy at roundabout exits against the distance before each exit's "
                   "diverge point, leave and stay passes (intent.roundabout)")
    p.add_argument("--max-time-to-entry-s", type=float, metavar="S", default=HEADLINE_MAX_TIME_TO_ENTRY_S,
                   help="headline window: frames at most S seconds before the junction entry, and all after "
                   "it up to the goal line")
    p.add_argument("--every-frame", action="store_true",
                   help="headline figures over every stored frame instead (queues and far approach included)")
    p.add_argument("--threads", type=int, help="torch threads (default: the run's training threads)")
    p.add_argument("--goal-readout", choices=READOUTS, help=_READOUT_HELP)
    p.add_argument("--progress", **progress)
    p.set_defaults(func=_cmd_eval)

    p = sub.add_parser("show", help="figure: junction, trajectory and intention probabilities over time")
    p.add_argument("--data", type=Path, required=True)
    p.add_argument("--trajectory", required=True, help="trajectory id")
    p.add_argument("--checkpoint", type=Path, required=True)
    p.add_argument("-o", "--output", type=Path, required=True, help="image file (PNG)")
    p.set_defaults(func=_cmd_show)

    p = sub.add_parser(
        "predict", help="predict exits and virtual lanes for your own tracks at your own junction",
        description="Stream a track file (CSV or Parquet: vehicle_id, timestamp_s, x_m, y_m and optionally "
        "heading_rad, any rate) frame by frame through the predictor and write every frame's probability of every "
        "exit and virtual lane (the predictions schema of docs/dataset.md) and, beside it, a table of a row a frame: "
        "the vehicle's state (approaching, inside, exited) and its top exit and lane. Vehicles outside the junction's "
        "scope, and after the frame that crosses a goal line, get no prediction.")
    _add_map_args(p)
    p.add_argument("--tracks", type=Path, required=True, help="CSV or Parquet track file, or a real recording read "
                   "as intent import reads it: a CommonRoad scenario (.xml, .xml.xz; e.g. the --map file itself), an "
                   "INTERACTION or TAF-BW vehicle_tracks_NNN.csv (with its Lanelet2 --map), an Argoverse 2 sensor log "
                   "folder or a scenario_*.parquet (with its log_map_archive_*.json --map)")
    p.add_argument("--out", type=Path, required=True, help="predictions Parquet file to write (a row per frame and "
                   "candidate); the wide table (a row per frame) goes beside it, OUT less .parquet plus .wide.parquet")
    p.add_argument("--checkpoint", type=Path, help="best.pt of a run (default: the shipped pretrained model)")
    p.add_argument("--threads", type=int, default=1, help="torch threads (one model step is a few small matrices)")
    p.add_argument("--progress", **progress)
    p.set_defaults(func=_cmd_predict)

    p = sub.add_parser(
        "replay", help="a recording and its predictions as one HTML page that plays the scene over the map",
        description="Write one self-contained HTML page (no network needed) that plays the tracks over the junction: "
        "its outline, virtual lanes and goal lines, each vehicle at its recorded position, coloured by its top exit "
        "with that exit's probability; clicking a vehicle plots its exit probabilities over time. The predictions "
        "are read from a file of intent predict (--predictions) or made here (the pretrained model or --checkpoint).")
    _add_map_args(p)
    p.add_argument("--tracks", type=Path, required=True, help="what intent predict reads: a CSV or Parquet track "
                   "file, or a CommonRoad scenario")
    p.add_argument("--predictions", type=Path, metavar="PARQUET", help="the predictions of intent predict --out on "
                   "these tracks (the long table, its .wide.parquet beside it giving the states; or the wide one "
                   "alone: the top exit only); default: predict here")
    p.add_argument("--checkpoint", type=Path, help="best.pt of a run to predict with (default: the shipped "
                   "pretrained model)")
    p.add_argument("--out", type=Path, required=True, help="the page to write (.html; an existing file is replaced "
                   "only if an earlier replay wrote it)")
    p.add_argument("--threads", type=int, default=1, help="torch threads (one model step is a few small matrices)")
    p.add_argument("--progress", **progress)
    p.set_defaults(func=_cmd_replay)

    p = sub.add_parser("export", help="the per-step network as ONNX (one model step; GRU states in and out)",
                       description="Write one model step of a checkpoint as ONNX for a C++ or ROS consumer: the new "
                       "frame's lane and goal features and the GRU states in, the probabilities and the next states "
                       "out (intent/onnx_export.py documents the tensors; the file's metadata the streaming rules). "
                       "Needs the [deploy] extra (onnx).")
    p.add_argument("--checkpoint", type=Path, required=True, help="best.pt or last.pt of a run")
    p.add_argument("--out", type=Path, required=True,
                   help="ONNX file to write (.onnx; an existing file is replaced only if an earlier export wrote it)")
    p.add_argument("--goal-readout", choices=READOUTS, help=_READOUT_HELP)
    p.set_defaults(func=_cmd_export)

    p = sub.add_parser("report", help="train or load every model and print Tables II, III and IV")
    p.add_argument("--data", type=Path, required=True)
    p.add_argument("--out", type=Path, required=True, help="report folder: one run per model, report.json/.md")
    p.add_argument("--models", help="comma-separated subset (default: all eight)")
    p.add_argument("--split", default="unseen", choices=["unseen", "val", "seen", "all"])
    p.add_argument("--real", type=Path, action="append", default=[],
                   help="an imported real dataset for Tables III/IV (split 'all'); repeatable")
    p.add_argument("--config", type=Path, help="TOML overrides applied to every model")
    p.add_argument("--seeds", metavar="S,S,..",
                   help="train and evaluate every model once per seed; tables give mean ± std (default: --seed only)")
    p.add_argument("--progress", **progress)
    add_config_flags(p)
    p.set_defaults(func=_cmd_report)

    p = sub.add_parser(
        "scale", help="does scale pay? one recipe on more and more training junctions, scored on one fixed split",
        description="Train the recipe on the train split of --base plus more and more junctions drawn from the train "
        "split of --extra (nested: each size holds the smaller ones' junctions; an --extra junction with an id --base "
        "holds is left out), validating on the pooled val splits, and score every size and seed on --base's --split "
        "and on each --real dataset. Runs and evaluations already in --out are reused, so processes given different "
        "--seeds can share the work; the last one to finish writes OUT/scale.json, scale.md and scale.png. OUT is "
        "absent, empty or a study of ours (its study.json), and holds none of the datasets.")
    p.add_argument("--base", type=Path, required=True, help="dataset whose train split every size holds and whose "
                   "--split scores them (e.g. the paper preset)")
    p.add_argument("--extra", type=Path, required=True, help="dataset the added training junctions are drawn from")
    p.add_argument("--out", type=Path, required=True, help="study folder: views/, n<N>/seed<S>/, scale.json/.md/.png")
    p.add_argument("--sizes", default="300,all", metavar="N,N,..",
                   help="training junction counts, 'all' = base plus every drawable extra junction "
                   "(default: %(default)s; the base's own count is always one of them)")
    p.add_argument("--seeds", metavar="S,S,..", help="train and evaluate every size once per seed (default: --seed)")
    p.add_argument("--draw-seed", type=int, default=0, help="seed of the order the extra junctions are drawn in")
    p.add_argument("--split", default="unseen", choices=["unseen", "val", "seen", "all"])
    p.add_argument("--real", type=Path, action="append", default=[],
                   help="an imported real dataset scored zero-shot (split 'all'); repeatable")
    p.add_argument("--model", default="maam", choices=sorted(VARIANTS), help="model variant (default: maam)")
    p.add_argument("--config", type=Path, help="TOML overrides of the recipe")
    p.add_argument("--progress", **progress)
    add_config_flags(p)
    p.set_defaults(func=_cmd_scale)

    p = sub.add_parser("robust", help="recall of one checkpoint on clean, 10 Hz, noisy and missing-lane variants")
    p.add_argument("--data", type=Path, required=True)
    # no argparse choices: an unknown split is one InputError line, like the other bad inputs
    p.add_argument("--split", default="unseen", help="unseen (default), seen, train, val, test or all")
    p.add_argument("--checkpoint", type=Path, required=True, help="best.pt or last.pt of a run")
    p.add_argument("--json", type=Path, help="write {variant: result summary} as JSON here")
    p.add_argument("--work", type=Path, help="keep the derived datasets here: a folder absent, empty or an "
                   "earlier --work of intent robust (default: a temporary folder)")
    p.add_argument("--variants", default="clean,10hz,noise,missing-lane", help="comma-separated subset")
    p.add_argument("--seed", type=int, default=0, help="seed of the noise variant")
    p.add_argument("--position-sigma-m", type=float, default=0.3, help="noise: position sigma [m]")
    p.add_argument("--heading-sigma-deg", type=float, default=2.0, help="noise: heading sigma [deg]")
    p.add_argument("--drop-prob", type=float, default=0.05, help="noise: probability that a frame goes missing")
    p.add_argument("--max-time-to-entry-s", type=float, metavar="S",
                   help="count only frames at most S seconds before the junction entry (default: intent eval's window)")
    p.add_argument("--every-frame", action="store_true", help="count every stored frame")
    p.add_argument("--threads", type=int, help="torch threads (default: the run's training threads)")
    p.add_argument("--goal-readout", choices=READOUTS, help=_READOUT_HELP)
    p.add_argument("--progress", **progress)
    p.set_defaults(func=_cmd_robust)

    p = sub.add_parser(
        "compare", help="two recipes, several seeds each, on the same frames: recall of each and B - A, paired",
        description="Each checkpoint predicts the same split; a recipe's recall is the mean over its seeds, in the "
        "approach window (3 s before the entry to the goal line) and inside the junction. The 95 % intervals, of "
        "each recipe and of B - A, resample whole trajectories with one draw shared by every run.")
    p.add_argument("--data", type=Path, required=True, action="append",
                   help="dataset folder; repeat it to pool several (each scored on --split)")
    p.add_argument("--split", default="unseen", help="unseen (default), seen, train, val, test or all")
    p.add_argument("--a", type=Path, nargs="+", required=True, metavar="CHECKPOINT", help="recipe A's runs (best.pt)")
    p.add_argument("--b", type=Path, nargs="+", required=True, metavar="CHECKPOINT", help="recipe B's runs")
    p.add_argument("--max-time-to-entry-s", type=float, default=HEADLINE_MAX_TIME_TO_ENTRY_S, metavar="S",
                   help="the approach window's start, seconds before the entry (default %(default)s)")
    p.add_argument("--json", type=Path, help="write the comparison as JSON here")
    p.add_argument("--progress", **progress)
    p.set_defaults(func=_cmd_compare)

    p = sub.add_parser(
        "ceiling", help="how much of the exit choice the approach on a shared lane shows, whatever the model",
        description="Fit gradient-boosted trees (scikit-learn) on the train split's approach frames on a lane that "
        "leads to several exits (the vehicle's speed and acceleration history, its offset and heading in the lane, "
        "its distance to the entry, each candidate exit's goal features) and score those frames of --split: recall "
        "by open exits and time to the entry, and the headline window's recall if every other frame were right.")
    p.add_argument("--data", type=Path, required=True, help="dataset folder it is scored on")
    p.add_argument("--split", default="unseen", help="split it is scored on: unseen (default), val, seen or all; "
                   "it is fitted on the train split of --fit-data")
    p.add_argument("--fit-data", type=Path, help="dataset whose train split it is fitted on (default: --data); "
                   "a simulated one to score imported real data zero-shot")
    p.add_argument("--history-s", type=float, default=1.6, metavar="S",
                   help="seconds of speed and acceleration history, every 0.4 s (default 1.6, MAAM's window)")
    p.add_argument("--max-time-to-entry-s", type=float, metavar="S", default=HEADLINE_MAX_TIME_TO_ENTRY_S,
                   help="headline window, as intent eval's")
    p.add_argument("--max-train-frames", type=int, default=200_000,
                   help="fit on at most this many train frames, drawn with --seed (0: all)")
    p.add_argument("--seed", type=int, default=0, help="seed of the train-frame draw and of the trees")
    p.add_argument("--inputs", default=",".join(DEFAULT_INPUTS), metavar="G,G,...",
                   help=f"the trees' input groups, of {', '.join(INPUT_GROUPS)} (default: %(default)s; "
                   f"{','.join(MODEL_INPUTS)} is what MAAM reads per candidate)")
    p.add_argument("--json", type=Path, help="write the result as JSON here")
    p.add_argument("--progress", **progress)
    p.set_defaults(func=_cmd_ceiling)

    p = sub.add_parser(
        "roundtrip", help="check the real-data importers on simulated traffic: map -> SUMO -> simgen -> map format -> import",
        description="For each Lanelet2 (.osm) or CommonRoad (.xml, .xml.xz) map: convert it to SUMO (netgen import), "
        "drive it with simgen at 10 Hz without noise, write the traffic beside the map in the map's own format "
        "(INTERACTION CSV, CommonRoad XML), import it back (intent import interaction|commonroad), and compare "
        "track for track: kept, same goal, same virtual lane, and the checkpoint's recall on both datasets. "
        "Writes OUT/<map>/ (net, sim, export, imported) and OUT/roundtrip.json; OUT is absent, empty or an earlier "
        "round trip's, and only its own work folders are remade.")
    p.add_argument("maps", type=Path, nargs="+", metavar="MAP", help="Lanelet2 or CommonRoad map files")
    p.add_argument("--out", type=Path, required=True, metavar="DIR", help="work and result folder")
    p.add_argument("--trajectories", type=int, default=200, help="simulated trajectories per map (default 200)")
    p.add_argument("--seed", type=int, default=0, help="simgen seed (default 0)")
    p.add_argument("--checkpoint", type=Path, help="model scored on both sides (default: the shipped MAAM)")
    p.add_argument("--progress", **progress)
    p.set_defaults(func=_cmd_roundtrip)

    importers_cli.register(sub)  # intent import interaction|av2|commonroad
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    return run_cli(build_parser(), argv)


if __name__ == "__main__":
    sys.exit(main())
