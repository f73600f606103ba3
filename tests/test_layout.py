"""The layout reads as the architecture: no import cycles, and the command lines start without torch."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("netgen", "simgen", "intent")


def _module_imports(lazy: bool = True) -> dict[str, set[str]]:
    """Each module of ours -> the modules of ours it imports (`lazy`: also inside functions, where a module
    defers a heavy dependency; deferring an import does not make a cycle go away)."""
    graph = {}
    for pkg in PACKAGES:
        for path in (ROOT / pkg).rglob("*.py"):
            name = ".".join(path.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__")
            deps = set()
            tree = ast.parse(path.read_text())
            for node in (ast.walk(tree) if lazy else tree.body):
                if isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] in PACKAGES:
                    deps.add(node.module)
                elif isinstance(node, ast.Import):
                    deps.update(a.name for a in node.names if a.name.split(".")[0] in PACKAGES)
            graph[name] = deps - {name}
    return graph


def test_no_module_imports_itself_through_others():
    graph = _module_imports()
    done: set[str] = set()

    def visit(name: str, path: list[str]) -> None:
        if name in path:
            raise AssertionError("import cycle: " + " -> ".join(path[path.index(name):] + [name]))
        if name in done or name not in graph:
            return
        for dep in sorted(graph[name]):
            visit(dep, path + [name])
        done.add(name)

    for name in sorted(graph):
        visit(name, [])


def test_the_model_does_not_import_a_command_line_helper_or_the_simulator():
    graph = _module_imports(lazy=False)
    for module in ("intent.model", "intent.model_config", "intent.features"):
        assert not {d for d in graph[module] if d.endswith("cli_util") or d.startswith("simgen")}, module


def test_the_command_lines_load_without_torch():
    code = "import sys, intent.cli, simgen.cli, netgen.cli; print('torch' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, check=True)
    assert out.stdout.strip() == "False"


def test_research_switches_leave_the_main_help_but_their_study_files_still_set_them(capsys):
    import dataclasses

    from intent.cli import build_parser
    from intent.config import TrainConfig, resolve
    from intent.features import FeatureConfig
    from intent.model_config import ModelConfig

    with pytest.raises(SystemExit):
        build_parser().parse_args(["train", "--help"])
    shown = capsys.readouterr().out
    experimental = [f for cls in (TrainConfig, ModelConfig, FeatureConfig) for f in dataclasses.fields(cls)
                    if f.metadata.get("experimental")]
    assert len(experimental) == 10
    for f in experimental:
        assert f.name.replace("_", "-") not in shown, f.name
        assert f.default in (False, 0, 0.0, 1, "goal") or f.name.startswith("noise_max")  # off by default
    studies = sorted((ROOT / "configs" / "experiments").glob("*.toml"))
    assert len(studies) >= 6
    for path in studies:
        config = resolve("maam", path)
        assert config.to_dict() != resolve("maam", None).to_dict(), path.name  # each file changes something
