"""`intent replay`: the page holds the recording and its predictions, and a real browser plays it.

The browser is Debian's chromium (scripts/setup.sh dev installs it), driven over the DevTools protocol
on a pipe (--remote-debugging-pipe: JSON messages ending in a NUL byte on fds 3 and 4), so no
websocket client and no port are needed.
"""

from __future__ import annotations

import base64
import fcntl
import json
import os
import re
import select
import shutil
import subprocess
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.csv as pacsv
import pytest

from intent.cli import main
from netgen.intersection import Intersection
from tests.intent_fixtures import follow_lane, make_junction

pytestmark = pytest.mark.usefixtures("one_torch_thread")

CHROMIUM = Path("/usr/bin/chromium")
NO_CHROMIUM = f"{CHROMIUM} is absent (apt-get install chromium; scripts/setup.sh dev does it as root)"
# A name that would end the page's data script if it were pasted in unescaped
ODD_ID = "</script><b>2"
# (vehicle, its virtual lane, start time): one turns left, one drives straight on, one turns right
VEHICLES = (("car 1", "in0_0>out1_0", 0.0), (ODD_ID, "in3_0>out1_0", 0.5), ("car 3", "in2_0>out3_0", 1.0))


def _scene(tmp_path: Path) -> tuple[Path, Path, dict[str, np.ndarray]]:
    """A four-arm junction's map JSON and a 10 Hz track CSV of VEHICLES; the tracks' columns."""
    junction = make_junction("x4", [0.0, np.pi / 2, np.pi, 3 * np.pi / 2])
    rng = np.random.default_rng(0)
    cols: dict[str, list] = {"vehicle_id": [], "timestamp_s": [], "x_m": [], "y_m": []}
    for vid, lane_id, start_s in VEHICLES:
        f = follow_lane(junction.lanes[junction.lane_index(lane_id)], rng, 0.1, start_before_entry_m=30.0,
                        end_after_exit_m=8.0, speed_mps=10.0, noise_m=0.0, lateral_m=0.0)
        cols["vehicle_id"] += [vid] * len(f["timestamp_s"])
        cols["timestamp_s"] += list(np.round(f["timestamp_s"] + start_s, 6))
        cols["x_m"] += list(np.round(f["xy"][:, 0], 3))
        cols["y_m"] += list(np.round(f["xy"][:, 1], 3))
    tracks = {k: np.array(v) for k, v in cols.items()}
    map_json, csv = tmp_path / "x4.json", tmp_path / "tracks.csv"
    junction.save(map_json)
    pacsv.write_csv(pa.table(cols), csv)
    return map_json, csv, tracks


def _page_data(page: Path) -> dict:
    m = re.search(r'<script type="application/json" id="scene-data">(.*?)</script>', page.read_text(), re.S)
    return json.loads(m.group(1))


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    """The scene's files, its predictions by `intent predict` (pretrained model) and the replay of them."""
    tmp = tmp_path_factory.mktemp("replay")
    map_json, csv, tracks = _scene(tmp)
    pred = tmp / "pred.parquet"
    assert main(["predict", "--map", str(map_json), "--tracks", str(csv), "--out", str(pred), "--no-progress"]) == 0
    page = tmp / "scene.html"
    assert main(["replay", "--map", str(map_json), "--tracks", str(csv), "--predictions", str(pred),
                 "--out", str(page), "--no-progress"]) == 0
    return {"tmp": tmp, "map": map_json, "csv": csv, "tracks": tracks, "pred": pred, "page": page}


def test_the_page_holds_every_track_row_and_every_exit_probability_of_intent_predict(scene, capsys):
    import pyarrow.parquet as pq

    data = _page_data(scene["page"])
    tracks, junction = scene["tracks"], Intersection.load(scene["map"])
    goal_ids = [g.goal_id for g in junction.goals]
    assert [g["id"] for g in data["map"]["goals"]] == goal_ids and len(data["map"]["lanes"]) == 12
    long = pq.read_table(scene["pred"]).to_pylist()
    prob = {(r["trajectory_id"], r["frame"], r["candidate_id"]): r["prob"] for r in long if r["kind"] == "goal"}
    wide = {(r["vehicle_id"], r["frame"]): r for r in pq.read_table(scene["tmp"] / "pred.wide.parquet").to_pylist()}
    assert [v["id"] for v in data["vehicles"]] == [v for v, _, _ in VEHICLES]
    for v, (_, lane_id, _) in zip(data["vehicles"], VEHICLES):
        mine = tracks["vehicle_id"] == v["id"]
        np.testing.assert_allclose([data["times"][k] for k in v["k"]], tracks["timestamp_s"][mine], atol=1e-4)
        np.testing.assert_allclose(v["x"], tracks["x_m"][mine], atol=1e-3)
        np.testing.assert_allclose(v["y"], tracks["y_m"][mine], atol=1e-3)
        predicted = [j for j, p in enumerate(v["probs"]) if p is not None]
        assert predicted and predicted == [j for j in range(len(v["k"])) if (v["id"], j) in wide]
        for j in predicted:
            np.testing.assert_allclose(v["probs"][j], [prob[(v["id"], j, g)] for g in goal_ids], atol=1e-4)
            assert v["top"][j] == int(np.argmax(v["probs"][j])) and v["state"][j] == wide[(v["id"], j)]["state"]
        assert all(v["top"][j] == -1 for j in range(len(v["k"])) if j not in predicted)
        exit_goal = junction.lanes[junction.lane_index(lane_id)].goal_id
        last = predicted[-1]  # the frame crossing the goal line: the last prediction, naming the exit driven
        assert v["state"][last] == "exited" and goal_ids[v["exit"][last]] == exit_goal
        assert v["exit"][:last] == [-1] * last

    # Predicted here with the same (pretrained) model: the same page data, only the source differs
    fresh = scene["tmp"] / "fresh.html"
    assert main(["replay", "--map", str(scene["map"]), "--tracks", str(scene["csv"]), "--out", str(fresh),
                 "--no-progress"]) == 0
    assert "3 vehicles over" in capsys.readouterr().out
    again = _page_data(fresh)
    assert again["vehicles"] == data["vehicles"] and again["source"] != data["source"]

    # The wide table alone knows each frame's top exit and its probability only
    top_only = scene["tmp"] / "top_only.html"
    assert main(["replay", "--map", str(scene["map"]), "--tracks", str(scene["csv"]), "--predictions",
                 str(scene["tmp"] / "pred.wide.parquet"), "--out", str(top_only), "--no-progress"]) == 0
    for v, w in zip(_page_data(top_only)["vehicles"], data["vehicles"]):
        assert v["top"] == w["top"]
        for p, q, top in zip(v["probs"], w["probs"], w["top"]):
            assert (p is None) == (q is None) and (p is None or p[top] == pytest.approx(q[top], abs=1e-4) and
                                                   sum(x is not None for x in p) == 1)


def test_intent_replay_refuses_bad_input_in_one_line_before_writing(scene, capsys):
    tmp = scene["tmp"]
    base = ["replay", "--map", str(scene["map"]), "--tracks", str(scene["csv"]), "--no-progress"]
    notes = tmp / "notes.html"
    notes.write_text("<html>someone's notes</html>")
    other_map = tmp / "y4.json"  # the same junction under another id
    replace(Intersection.load(scene["map"]), intersection_id="y4").save(other_map)
    shifted = tmp / "shifted.csv"  # the same vehicles 100 s later: not the rows the predictions were made on
    t = scene["tracks"]
    pacsv.write_csv(pa.table({**t, "timestamp_s": t["timestamp_s"] + 100.0}), shifted)
    cases = [
        (["--out", str(tmp / "scene.png")], "is not written as .png (use .html)"),
        (["--out", str(notes)], "exists and is not a page of intent replay"),
        (["--predictions", str(scene["csv"]), "--out", str(tmp / "a.html")],
         "not a predictions file of intent predict"),
        (["--predictions", str(scene["pred"]), "--checkpoint", str(tmp / "best.pt"), "--out", str(tmp / "a.html")],
         "give one"),
        (["--map", str(other_map), "--predictions", str(scene["pred"]), "--out", str(tmp / "a.html")],
         "predictions for intersection 'x4', not the map's 'y4'"),
        (["--tracks", str(shifted), "--predictions", str(scene["pred"]), "--out", str(tmp / "a.html")],
         "is not a row of the tracks"),
        (["--predictions", str(tmp / "none.parquet"), "--out", str(tmp / "a.html")], "no such file")]
    for args, message in cases:
        assert main([*base, *args]) == 2, args
        err = capsys.readouterr().err
        assert message in err and len(err.strip().splitlines()) == 1, err
    assert not (tmp / "a.html").exists() and not (tmp / "scene.png").exists()
    assert notes.read_text() == "<html>someone's notes</html>"
    # An earlier replay is replaced
    before = scene["page"].stat().st_mtime_ns
    assert main([*base, "--predictions", str(scene["pred"]), "--out", str(scene["page"])]) == 0
    assert scene["page"].stat().st_mtime_ns >= before and "intent replay:" in capsys.readouterr().out


class Browser:
    """Headless chromium driven over the DevTools protocol on a pipe; one page, its events kept."""

    FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             "--remote-debugging-pipe")

    def __init__(self, profile: Path):
        r, self._out = os.pipe()
        self._in, w = os.pipe()
        # bash places the two ends on fds 3 and 4 and execs chromium (no preexec_fn: not safe beside threads);
        # from copies above 9, so that placing one cannot overwrite the other
        to_browser_r, from_browser_w = (fcntl.fcntl(fd, fcntl.F_DUPFD_CLOEXEC, 10) for fd in (r, w))
        os.close(r)
        os.close(w)
        place = f"exec \"$0\" \"$@\" 3<&{to_browser_r} 4>&{from_browser_w} {to_browser_r}<&- {from_browser_w}>&-"
        self.proc = subprocess.Popen(["bash", "-c", place, str(CHROMIUM), *self.FLAGS, f"--user-data-dir={profile}",
                                      "about:blank"], pass_fds=(to_browser_r, from_browser_w),
                                     stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self._buf, self._id, self.events = b"", 0, []
        target = self.call("Target.createTarget", url="about:blank")["targetId"]
        self.session = self.call("Target.attachToTarget", targetId=target, flatten=True)["sessionId"]
        for domain in ("Page", "Runtime", "Log", "Network"):
            self.page(f"{domain}.enable")
        self.page("Emulation.setDeviceMetricsOverride", width=1200, height=800, deviceScaleFactor=1, mobile=False)

    def call(self, method: str, session: str | None = None, timeout_s: float = 60.0, **params) -> dict:
        self._id += 1
        msg = {"id": self._id, "method": method, "params": params, **({"sessionId": session} if session else {})}
        os.write(self._out, json.dumps(msg).encode() + b"\0")
        deadline = time.monotonic() + timeout_s
        while True:
            reply = self._next(deadline)
            if reply.get("id") == self._id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply["result"]
            self.events.append(reply)

    def page(self, method: str, **params) -> dict:
        return self.call(method, self.session, **params)

    def _next(self, deadline: float) -> dict:
        while b"\0" not in self._buf:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([self._in], [], [], left)[0]:
                raise TimeoutError("chromium did not answer")
            chunk = os.read(self._in, 1 << 20)
            if not chunk:
                raise EOFError("chromium closed its pipe")
            self._buf += chunk
        msg, self._buf = self._buf.split(b"\0", 1)
        return json.loads(msg)

    def eval(self, expression: str):
        result = self.page("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in result:
            raise RuntimeError(f"{expression}: {result['exceptionDetails']}")
        return result["result"].get("value")

    def open(self, url: str) -> None:
        self.events.clear()
        self.page("Page.navigate", url=url)
        deadline = time.monotonic() + 60.0
        while not any(e.get("method") == "Page.loadEventFired" for e in self.events):
            self.events.append(self._next(deadline))

    def click(self, x: float, y: float) -> None:
        for kind in ("mousePressed", "mouseReleased"):
            self.page("Input.dispatchMouseEvent", type=kind, x=x, y=y, button="left", clickCount=1)

    def errors(self) -> list[str]:
        """What the page logged as an error or threw, as the console shows it."""
        out = []
        for e in self.events:
            method, params = e.get("method"), e.get("params", {})
            if method == "Runtime.exceptionThrown":
                out.append(params["exceptionDetails"].get("exception", {}).get("description", "exception"))
            elif method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert", "warning"):
                out.append(" ".join(str(a.get("value", a.get("description"))) for a in params.get("args", [])))
            elif method == "Log.entryAdded" and params["entry"]["level"] in ("error", "warning"):
                out.append(params["entry"]["text"])
        return out

    def requests(self) -> list[str]:
        return [e["params"]["request"]["url"] for e in self.events if e.get("method") == "Network.requestWillBeSent"]

    def screenshot(self, path: Path) -> None:
        path.write_bytes(base64.b64decode(self.page("Page.captureScreenshot", format="png")["data"]))

    def close(self) -> None:
        try:
            self.call("Browser.close", timeout_s=10.0)
        except (OSError, RuntimeError, TimeoutError, EOFError):
            pass
        try:
            self.proc.wait(10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        os.close(self._out)
        os.close(self._in)


@pytest.fixture(scope="module")
def browser():
    if not CHROMIUM.is_file():
        pytest.skip(NO_CHROMIUM)
    profile = Path(tempfile.mkdtemp(prefix="intent-replay-chromium-"))
    b = Browser(profile)
    yield b
    b.close()
    shutil.rmtree(profile, ignore_errors=True)


# What the test reads back: every shown circle's centre on the screen, and the SVG's box and viewBox, from
# which the test itself maps screen pixels to map metres (preserveAspectRatio xMidYMid meet, y up)
DRAWN = """(() => {
  const svg = document.getElementById("scene"), box = svg.getBoundingClientRect();
  const circles = [...document.querySelectorAll("circle[data-vehicle]")]
    .filter(c => c.getAttribute("display") !== "none")
    .map(c => { const r = c.getBoundingClientRect();
                return {id: c.dataset.vehicle, px: r.left + r.width / 2, py: r.top + r.height / 2,
                        fill: c.getAttribute("fill")}; });
  const goals = Object.fromEntries([...document.querySelectorAll("line[data-goal]")]
    .map(l => [l.dataset.goal, l.getAttribute("stroke")]));
  return {box: [box.left, box.top, box.width, box.height], viewBox: svg.getAttribute("viewBox").split(" ").map(Number),
          circles, goals, frame: Number(document.getElementById("time").value),
          button: document.getElementById("play").textContent};
})()"""


def _to_map_m(drawn: dict, px: float, py: float) -> tuple[float, float]:
    left, top, width, height = drawn["box"]
    vx, vy, vw, vh = drawn["viewBox"]
    scale = min(width / vw, height / vh)
    ox, oy = left + (width - vw * scale) / 2, top + (height - vh * scale) / 2
    return (px - ox) / scale + vx, -((py - oy) / scale + vy)  # the page draws y_m upward


def _show_frame(b: Browser, k: int) -> None:
    """Move the time slider to frame k as a user does (its input event)."""
    b.eval(f'(() => {{ const s = document.getElementById("time"); s.value = {k};'
           ' s.dispatchEvent(new Event("input")); })()')


def _drawn_where_recorded(b: Browser, tracks: dict[str, np.ndarray], k: int) -> dict:
    """Show frame k and check that exactly the vehicles with a row at its time are drawn, each at its recorded
    position; returns what is drawn."""
    _show_frame(b, k)
    drawn = b.eval(DRAWN)
    t_s = np.unique(tracks["timestamp_s"])[k]
    at = np.flatnonzero(np.abs(tracks["timestamp_s"] - t_s) < 1e-6)
    assert sorted(c["id"] for c in drawn["circles"]) == sorted(tracks["vehicle_id"][at]), k
    for c in drawn["circles"]:
        row = at[tracks["vehicle_id"][at] == c["id"]][0]
        x_m, y_m = _to_map_m(drawn, c["px"], c["py"])
        assert (x_m, y_m) == pytest.approx((tracks["x_m"][row], tracks["y_m"][row]), abs=0.02), (k, c)
    return drawn


def _element_centre(b: Browser, selector: str) -> tuple[float, float]:
    return tuple(b.eval(f"(() => {{ const r = document.querySelector({json.dumps(selector)})"
                        ".getBoundingClientRect(); return [r.left + r.width / 2, r.top + r.height / 2]; })()"))


@pytest.mark.skipif(not CHROMIUM.is_file(), reason=NO_CHROMIUM)
def test_a_headless_browser_plays_the_page_and_draws_each_frame_s_vehicles_where_they_were(scene, browser, tmp_path):
    import pyarrow.parquet as pq

    tracks = scene["tracks"]
    times = np.unique(tracks["timestamp_s"])
    browser.open(scene["page"].as_uri())
    assert browser.requests() == [scene["page"].as_uri()]  # nothing fetched: the page is self-contained
    drawn = browser.eval(DRAWN)
    assert drawn["frame"] == 0 and [c["id"] for c in drawn["circles"]] == ["car 1"]  # alone at t = 0

    # Play at 8x: the frames advance (the slider with them) until the last, where it stops, in an eighth of
    # the recording's 6.3 s (0.8 s; a busy machine's slow drawing skips frames, it does not slow the clock)
    browser.eval('(() => { const s = document.getElementById("speed"); s.value = "8";'
                 ' s.dispatchEvent(new Event("change")); })()')
    browser.click(*_element_centre(browser, "#play"))
    seen, start = [], time.monotonic()
    while time.monotonic() < start + 30.0:
        state = browser.eval(DRAWN)
        seen.append(state["frame"])
        if state["button"] == "Play":
            break
        time.sleep(0.05)
    played_s = time.monotonic() - start
    assert seen[-1] == len(times) - 1 and len(set(seen)) > 3 and seen == sorted(seen), seen
    assert played_s < (times[-1] - times[0]) / 2, played_s

    # At a given frame, each vehicle with a row at that time is drawn at its recorded position
    long = pq.read_table(scene["pred"]).to_pylist()
    by_row = {}
    for r in long:
        if r["kind"] == "goal":
            by_row.setdefault((r["trajectory_id"], r["timestamp_s"]), {})[r["candidate_id"]] = r["prob"]
    for k in (12, 30, len(times) - 20):
        drawn = _drawn_where_recorded(browser, tracks, k)
        for c in drawn["circles"]:
            probs = by_row.get((c["id"], times[k]))
            top = max(probs, key=probs.get) if probs else None  # coloured as its top exit's goal line is
            assert c["fill"] == (drawn["goals"][top] if top else "#9e9e9e"), (k, c)
    assert len({c["id"] for c in drawn["circles"]}) >= 2

    # Clicking a vehicle plots its exit probabilities: one line per exit, a point per predicted frame
    _show_frame(browser, 30)
    odd = next(c for c in browser.eval(DRAWN)["circles"] if c["id"] == ODD_ID)
    browser.click(odd["px"], odd["py"])
    panel = browser.eval("""(() => ({title: document.getElementById("vehicle-id").textContent,
        lines: [...document.querySelectorAll("#chart polyline")].map(p => [p.dataset.goal,
                                                                          p.getAttribute("points").split(" ").length]),
        cursor: document.getElementById("cursor").getAttribute("display")}))()""")
    predicted = sum(1 for r in long if r["trajectory_id"] == ODD_ID and r["kind"] == "goal") // 4
    assert panel["title"] == ODD_ID and panel["cursor"] == "inline"
    assert sorted(g for g, _ in panel["lines"]) == ["out0", "out1", "out2", "out3"]
    assert all(n == predicted for _, n in panel["lines"]), panel

    # The arrow keys step one frame (the page has the focus: the vehicle was clicked last)
    for key, code, frame in (("ArrowRight", 39, 31), ("ArrowRight", 39, 32), ("ArrowLeft", 37, 31)):
        for kind in ("keyDown", "keyUp"):
            browser.page("Input.dispatchKeyEvent", type=kind, key=key, code=key, windowsVirtualKeyCode=code)
        assert browser.eval(DRAWN)["frame"] == frame
    browser.screenshot(tmp_path / "replay.png")
    assert browser.errors() == []


REAL = Path(__file__).resolve().parents[1] / ".." / "shared" / "realdata" / "commonroad-ngsim"


@pytest.mark.skipif(not CHROMIUM.is_file(), reason=NO_CHROMIUM)
@pytest.mark.skipif(not REAL.is_dir(), reason="../shared/realdata/commonroad-ngsim is not on this machine")
def test_a_real_ngsim_scene_replays_its_vehicles_where_they_were(browser, tmp_path):
    from intent.track_files import read_tracks

    scenario = REAL / "USA_Lanker-1_10_T-1.xml.xz"  # 32 vehicles over 16 frames at 10 Hz
    page = tmp_path / "lanker.html"
    assert main(["replay", "--map", str(scenario), "--tracks", str(scenario), "--out", str(page), "--no-progress"]) == 0
    tracks = read_tracks(scenario)
    browser.open(page.as_uri())
    for k in (0, 8, 15):
        drawn = _drawn_where_recorded(browser, tracks, k)
        colours = set(drawn["goals"].values())
        assert all(c["fill"] in colours | {"#9e9e9e"} for c in drawn["circles"])
        assert sum(c["fill"] in colours for c in drawn["circles"]) >= 5  # most are in the junction's scope
    assert browser.errors() == [] and browser.requests() == [page.as_uri()]
