"""`sgolam report`: the HTML file of a minival run, in a real headless browser where Chromium is
installed (CI installs it: see the Makefile's test packages), and its pure pieces."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sgolam_cli.eval.report.data import outcomes
from sgolam_cli.eval.report.plots import difficulty_bins

REPO = Path(__file__).resolve().parents[2]
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


def sgolam(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "sgolam_cli.cli", *args], cwd=REPO, capture_output=True,
                          text=True, timeout=600)


@pytest.fixture(scope="module")
def report(tmp_path_factory) -> Path:
    """The report of two runs of the oracle on two minival episodes (the second a copy of the
    first, so that the compare section is there), with pictures and videos."""
    tmp = tmp_path_factory.mktemp("report")
    done = sgolam("eval", "episodes/minival.json", "--agent", "oracle", "--limit", "2", "--workers", "1",
                  "--topdown", "--video", "--out", str(tmp / "runs" / "oracle"))
    assert done.returncode == 0, done.stderr
    shutil.copytree(tmp / "runs" / "oracle", tmp / "runs" / "oracle-again")
    made = sgolam("report", str(tmp / "runs" / "oracle"), str(tmp / "runs" / "oracle-again"),
                  "--out", str(tmp / "out" / "report.html"))
    assert made.returncode == 0, made.stderr
    return tmp / "out" / "report.html"


def test_the_report_is_one_file_that_needs_no_network_and_is_the_same_twice(report):
    text = report.read_text()
    links = re.findall(r"""(?:src|href)=['"]([^'"]*)['"]""", text)
    assert links and all(link.startswith("data:image/png;base64,") or not re.match(r"[a-z]+:", link)
                         for link in links), "every picture embedded, every other link relative"
    videos = [link for link in links if link.endswith(".mp4")]
    assert len(videos) == 4 and all((report.parent / v).is_file() for v in videos)
    for section in ("Leaderboard", "Failure breakdown", "Success and PPL against difficulty", "Paired differences",
                    "Episodes", "matplotlib", "Counted from the failure column"):
        assert section in text
    again = sgolam("report", *(str(report.parents[1] / "runs" / r) for r in ("oracle", "oracle-again")),
                   "--out", str(report.with_name("again.html")))
    assert again.returncode == 0, again.stderr
    assert report.with_name("again.html").read_bytes() == report.read_bytes()


def test_a_folder_that_is_not_a_run_is_one_line_of_bad_input(tmp_path):
    (tmp_path / "empty").mkdir()
    done = sgolam("report", str(tmp_path / "empty"), "--out", str(tmp_path / "r.html"))
    assert done.returncode == 2
    assert done.stderr.startswith(f"error: {tmp_path / 'empty'}: not a finished run folder") and "Traceback" not in done.stderr
    assert not (tmp_path / "r.html").exists()


def test_outcomes_come_from_the_failure_column_where_a_run_has_one():
    ended = pd.DataFrame({"success": [1, 0, 0], "end_reason": ["success", "max_steps", "wrong_found"]})
    assert outcomes(ended)[0].tolist() == ["success", "max_steps", "wrong_found"]
    assert outcomes(ended)[1] == "end_reason"
    classified = ended.assign(failure=["", "stuck", "wrong_found"])  # empty for a success
    assert outcomes(classified)[0].tolist() == ["success", "stuck", "wrong_found"]
    assert outcomes(classified)[1] == "failure"
    unknown = ended.assign(failure=["", "", "wrong_found"])  # a failed episode without its reason
    assert outcomes(unknown)[1] == "end_reason"


def test_difficulty_bins_hold_equal_counts_and_need_two_distinct_values():
    edges = difficulty_bins(np.arange(100.0))
    assert len(edges) == 6 and edges[0] == 0 and edges[-1] == 99  # 5 bins of 20
    assert len(difficulty_bins(np.array([1.0, 2.0, 3.0, np.nan]))) == 3  # few episodes: 2 bins
    assert difficulty_bins(np.array([2.0, 2.0, 2.0])) is None
    assert difficulty_bins(np.array([np.nan, np.nan])) is None


class DevTools:
    """A page of headless Chromium, driven over its DevTools protocol (JSON over a websocket)."""

    def __init__(self, socket):
        self.socket = socket
        self.events: list[dict] = []
        self.last_id = 0

    def call(self, method: str, **params) -> dict:
        self.last_id += 1
        self.socket.send(json.dumps({"id": self.last_id, "method": method, "params": params}))
        while True:
            message = json.loads(self.socket.recv(timeout=60))
            if message.get("id") == self.last_id:
                assert "error" not in message, message
                return message.get("result", {})
            self.events.append(message)

    def wait_for(self, method: str) -> dict:
        while not any(e.get("method") == method for e in self.events):
            self.events.append(json.loads(self.socket.recv(timeout=60)))
        return next(e for e in self.events if e.get("method") == method)

    def evaluate(self, expression: str):
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True)
        assert "exceptionDetails" not in result, result
        return result["result"].get("value")

    def click(self, selector: str) -> None:
        """A real mouse click (pressed and released) at the middle of the element."""
        box = self.evaluate(f"(() => {{ const e = document.querySelector({json.dumps(selector)}); e.scrollIntoView();"
                            " const r = e.getBoundingClientRect(); return [r.x + r.width / 2, r.y + r.height / 2]; })()")
        for kind in ("mouseMoved", "mousePressed", "mouseReleased"):
            self.call("Input.dispatchMouseEvent", type=kind, x=box[0], y=box[1], button="left", clickCount=1)

    def errors(self) -> list[str]:
        """Every console error, uncaught exception and failed load the page has had."""
        found = []
        for e in self.events:
            method, params = e.get("method"), e.get("params", {})
            if method == "Runtime.exceptionThrown":
                found.append(json.dumps(params["exceptionDetails"])[:300])
            elif method == "Runtime.consoleAPICalled" and params["type"] in ("error", "assert"):
                found.append(json.dumps(params["args"])[:300])
            elif method == "Log.entryAdded" and params["entry"]["level"] == "error":
                found.append(params["entry"]["text"])
            elif method == "Network.loadingFailed":
                found.append(f"failed to load: {params.get('errorText')}")
        return found


@pytest.fixture
def browser(tmp_path):
    """Headless Chromium, started on a blank page; the websocket URL of that page."""
    if CHROMIUM is None:
        pytest.skip("no chromium on this machine (apt-get install chromium; CI installs it with `make test`)")
    process = subprocess.Popen([CHROMIUM, "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run",
                                "--remote-debugging-port=0", f"--user-data-dir={tmp_path / 'profile'}", "about:blank"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        port = None
        deadline = time.monotonic() + 60
        while port is None and time.monotonic() < deadline:
            line = process.stderr.readline()
            match = re.search(r"DevTools listening on ws://[^:]+:(\d+)/", line)
            port = match and int(match.group(1))
            assert line or process.poll() is None, "chromium ended before it listened"
        assert port, "chromium did not say where it listens"
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=30) as answer:
            pages = [t for t in json.load(answer) if t["type"] == "page"]
        yield pages[0]["webSocketDebuggerUrl"]
    finally:
        process.kill()
        process.wait(timeout=30)


def test_the_report_opens_in_chromium_without_errors_and_its_table_sorts_on_a_click(report, browser):
    from websockets.sync.client import connect

    with connect(browser, max_size=None, open_timeout=30) as socket:
        check_report_page(DevTools(socket), report)


def check_report_page(page: DevTools, report: Path) -> None:
    """Loads the report: no request leaves the machine, the pictures are there, a click on the
    Steps head sorts the rows, a second reverses them, and nothing went wrong on the way."""
    for domain in ("Runtime", "Log", "Network", "Page"):
        page.call(f"{domain}.enable")
    page.call("Page.navigate", url=report.as_uri())
    page.wait_for("Page.loadEventFired")
    requested = [e["params"]["request"]["url"] for e in page.events if e.get("method") == "Network.requestWillBeSent"]
    assert requested and all(url.startswith(("file:", "data:")) for url in requested), requested
    assert page.evaluate("document.querySelectorAll('img.plot').length") == 2
    assert page.evaluate("Array.from(document.images).every(i => i.complete && i.naturalWidth > 0)")
    steps_column = page.evaluate("Array.from(document.querySelectorAll('#episodes th')).findIndex("
                                 "h => h.textContent === 'Steps')")
    steps = f"Array.from(document.querySelectorAll('#episodes tbody tr')).map(r => Number(r.cells[{steps_column}].dataset.v))"
    before = page.evaluate(steps)
    assert before != sorted(before)  # two runs of the same episodes, in run order
    page.click(f"#episodes th:nth-child({steps_column + 1})")
    assert page.evaluate(steps) == sorted(before)
    page.click(f"#episodes th:nth-child({steps_column + 1})")
    assert page.evaluate(steps) == sorted(before, reverse=True)
    assert page.evaluate(f"document.querySelectorAll('#episodes th')[{steps_column}].getAttribute('aria-sort')") \
        == "descending"
    assert page.errors() == []
