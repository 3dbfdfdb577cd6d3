"""The course on a real JupyterHub: five students, one nbgitpuller link, their own kernels.

A throw-away JupyterHub on 127.0.0.1 (tools/hub_test_config.py: DummyAuthenticator,
SimpleLocalProcessSpawner with the students' homes under a temporary folder,
configurable-http-proxy in front) and a bare git repository standing in for GitHub: the
instructor's checkout (this checkout's files, tests/_git_course.py) runs ``course.py release``
and pushes main and the branch ``student`` to it. The test, as a class would use the hub:

1. creates five students through the hub's REST API and starts their servers (timed);
2. each student logs in (DummyAuthenticator's form) and follows the link that
   ``tools/hub_link.py`` builds for the branch ``student``: the hub sends them to their own
   server, nbgitpuller's page there starts the clone (the page's script calls ``git-pull/api``
   and streams its progress; the test does the same) and then sends them on to ``urlpath``, the
   index notebook in JupyterLab; the course must be in the student's home, ``urlpath`` must
   name that notebook, and nothing the student received (every notebook's cells, every text
   file in their home, their clone's git objects) may hold a worked solution or a speaker note;
3. all five run the heaviest notebook at once, each on a kernel of their own server (started
   through the server's sessions API, driven over its kernel websocket, as JupyterLab does), and
   the outputs are compared with the stored ones the way strict nbval compares them (text
   outputs equal after the sanitizers in tools/nbval_sanitize.cfg; images not compared); each
   kernel must import rotlib from that student's own copy of the course;
4. the memory (RSS from /proc) of each student's server and kernel after that notebook, and the
   kernel's CPU time for it, are measured;
5. one student edits a notebook and saves it, the instructor commits a change to the same
   notebook and a new notebook (with a solution and a speaker note) to main, releases and
   pushes the branch, the student follows the link again: the update arrived, the student's
   edit is still there (nbgitpuller commits the student's changes and merges the instructor's
   with ``-Xours``), and the new solution and note did not;
6. the numbers go to benchmarks/hub_results.md (a report; nothing is asserted about time).

Every process the test starts is stopped by its process id whatever happens: the hub's process
group, then every process still carrying this hub's marker in its environment (the proxy, the
single-user servers, their kernels). Every wait has a timeout, and the whole test a budget
(SIGALRM). Skipped, with the reason, only
when configurable-http-proxy (npm) is not installed; .ci/run installs it.
"""

from __future__ import annotations

import configparser
import datetime
import importlib.util
import json
import os
import platform
import re
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import time
import uuid
from collections import defaultdict
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from urllib.parse import unquote, urlencode, urlsplit

import _git_course
import nbformat
import pytest
import requests  # a dependency of jupyterhub
import websocket  # websocket-client, a dependency of jupyter_server
from _git_course import git, leaks

ROOT = Path(__file__).resolve().parent.parent
CONFIG = ROOT / "tools" / "hub_test_config.py"
RESULTS = ROOT / "benchmarks" / "hub_results.md"
SANITIZE = ROOT / "tools" / "nbval_sanitize.cfg"
CHP = shutil.which("configurable-http-proxy")

STUDENTS = [f"student{n}" for n in range(1, 6)]
COURSE = "rotations-course"  # the remote's name, so the folder each student gets
INDEX = "notebooks/00_index.ipynb"
# the heaviest notebook: the largest kernel after a run (each notebook on a fresh kernel, RSS:
# 04 about 200 MB, 09 200, 08 190, 06 180, 02 and 03 170, 07 170, 01 160, 05 160, 00 65), so the
# sizing numbers are the worst case of a class that works through the course in step
HEAVIEST = "notebooks/04_axis_angle.ipynb"
EDITED = "notebooks/01_rotation_matrix.ipynb"
WEEK2 = "notebooks/10_week_2.ipynb"  # the instructor's update adds it

HUB_START_S = 90  # hub up and answering
SERVERS_START_S = 180  # all five single-user servers ready
HTTP_S = 60  # any one request
PULL_S = 120  # one nbgitpuller run
CELL_S = 120  # one notebook cell
KERNEL_START_S = 90
STOP_S = 30  # a process asked to stop, before it is killed
TEST_BUDGET_S = 420  # the whole test body (about a minute on 2 cores)

# outputs strict nbval does not compare (its defaults, without --nbdime)
SKIP_MIME = {"image/png", "image/jpeg", "application/vnd.jupyter.widget-view+json"}

pytestmark = pytest.mark.skipif(
    CHP is None,
    reason="configurable-http-proxy is not installed (npm install -g configurable-http-proxy; "
    ".ci/run does this): the hub test needs JupyterHub's proxy",
)


def _load_hub_link():
    spec = importlib.util.spec_from_file_location("hub_link", ROOT / "tools" / "hub_link.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


hub_link_module = _load_hub_link()


# --- processes ----------------------------------------------------------------------------------


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def marked_pids(marker: str) -> list[int]:
    """The processes whose environment carries ``ROTLIB_HUB_DIR=marker`` (this hub's)."""
    want = f"ROTLIB_HUB_DIR={marker}".encode()
    found = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit() or int(entry.name) == os.getpid():
            continue
        try:
            if want in (entry / "environ").read_bytes().split(b"\0"):
                found.append(int(entry.name))
        except OSError:  # gone, or not ours to read
            continue
    return found


def alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return False
    return state != "Z"


def stop_pids(pids: list[int], timeout: float = STOP_S) -> None:
    """SIGTERM each process by its id, SIGKILL whatever is still alive after ``timeout``."""
    for sig in (signal.SIGTERM, signal.SIGKILL):
        for pid in pids:
            try:
                os.kill(pid, sig)
            except (ProcessLookupError, PermissionError):
                pass
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and any(alive(p) for p in pids):
            time.sleep(0.2)
        pids = [p for p in pids if alive(p)]
        if not pids:
            return


def proc_status(pid: int) -> dict[str, int]:
    """VmRSS and VmHWM (peak RSS) of a process, in kB."""
    out = {}
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        key, _, value = line.partition(":")
        if key in ("VmRSS", "VmHWM"):
            out[key] = int(value.split()[0])
    return out


def disk_mb(folder: Path) -> float:
    """What the files under ``folder`` take on disk (allocated blocks), in MB."""
    total = 0
    for dirpath, _, files in os.walk(folder):
        for name in files:
            try:
                total += os.lstat(os.path.join(dirpath, name)).st_blocks * 512
            except OSError:
                continue
    return total / 2**20


def cpu_seconds(pid: int) -> float:
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def cmdline(pid: int) -> list[str]:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().decode(errors="replace").split("\0")
    except OSError:
        return []


def environ(pid: int) -> dict[str, str]:
    try:
        raw = Path(f"/proc/{pid}/environ").read_bytes().decode(errors="replace")
    except OSError:
        return {}
    return dict(item.partition("=")[::2] for item in raw.split("\0") if item)


# --- the hub ------------------------------------------------------------------------------------


class Hub:
    """The running hub: its URL, its admin API, its log."""

    def __init__(self, tmp: Path, remote: Path, proc: subprocess.Popen, port: int, token: str):
        self.tmp, self.remote, self.proc, self.token = tmp, remote, proc, token
        # the URL as written, '+' and all: a link that does not escape it (a '+' in a query
        # decodes as a space) sends nbgitpuller to a repository that does not exist
        self.remote_url = f"file://{remote}"
        self.url = f"http://127.0.0.1:{port}/"
        self.headers = {"Authorization": f"token {token}"}
        self.instructor, self.git_env = tmp / "instructor", _git_course.git_env(tmp / "git-home")

    def log_tail(self, lines: int = 60) -> str:
        text = (self.tmp / "hub.log").read_text(errors="replace").splitlines()
        return "\n".join(text[-lines:])

    def call(self, method: str, path: str, expect=(200,), **kw):
        # a request of its own (no shared session): called from several threads at once
        r = requests.request(
            method, self.url + "hub/api/" + path, headers=self.headers, timeout=HTTP_S, **kw
        )
        assert r.status_code in expect, (
            f"{method} hub/api/{path}: {r.status_code} {r.text[:500]}\n{self.log_tail()}"
        )
        return r.json() if r.content else None

    def home(self, name: str) -> Path:
        return self.tmp / "homes" / name


def release(work: Path, env: dict[str, str]) -> None:
    """The instructor: `course.py release`, then the `git push` it prints."""
    done = subprocess.run(
        [sys.executable, str(work / "course.py"), "release"],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr
    git(work, "push", "-q", "origin", "main", "student", env=env)


def make_remote(tmp: Path) -> Path:
    """A bare repository standing in for the course's GitHub repository: the instructor's
    checkout (``tmp/instructor``) released the student edition and pushed main and student."""
    env = _git_course.git_env(tmp / "git-home")
    work = _git_course.course_repo(tmp / "instructor", env)
    remote = tmp / "git+server" / f"{COURSE}.git"
    remote.parent.mkdir()
    git(tmp, "init", "-q", "--bare", "-b", "main", str(remote), env=env)
    git(work, "remote", "add", "origin", str(remote), env=env)
    release(work, env)
    return remote


@pytest.fixture(scope="module")
def hub(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("hub")
    remote = make_remote(tmp)
    (tmp / "homes").mkdir()
    port = free_port()
    token = secrets.token_hex(32)
    env = {
        **os.environ,
        "ROTLIB_HUB_DIR": str(tmp),
        "ROTLIB_HUB_PORT": str(port),
        "ROTLIB_HUB_API_PORT": str(free_port()),
        "ROTLIB_HUB_HUB_PORT": str(free_port()),
        "ROTLIB_HUB_TOKEN": token,
        "ROTLIB_HUB_COURSE": COURSE,
        "ROTLIB_HUB_SINGLEUSER": str(Path(sys.executable).parent / "jupyterhub-singleuser"),
        "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}",
    }
    env.pop("PYTHONPATH", None)
    env.pop("JUPYTERHUB_API_TOKEN", None)
    log = (tmp / "hub.log").open("wb")
    proc = subprocess.Popen(
        [sys.executable, "-m", "jupyterhub", "-f", str(CONFIG)],
        cwd=tmp,
        env=env,
        stdout=log,
        stderr=subprocess.STDOUT,
        start_new_session=True,  # its own process group, stopped as one
    )
    h = Hub(tmp, remote, proc, port, token)
    try:
        deadline = time.monotonic() + HUB_START_S
        while True:
            if proc.poll() is not None:
                pytest.fail(f"the hub exited with {proc.returncode}:\n{h.log_tail()}")
            try:
                if requests.get(h.url + "hub/api/", timeout=5).status_code == 200:
                    break
            except requests.ConnectionError:
                pass
            if time.monotonic() > deadline:
                pytest.fail(f"the hub did not answer within {HUB_START_S} s:\n{h.log_tail()}")
            time.sleep(0.3)
        yield h
    finally:
        try:  # the hub stops the servers it spawned (cleanup_servers) and its proxy
            os.killpg(proc.pid, signal.SIGTERM)
            proc.wait(timeout=STOP_S)
        except ProcessLookupError:
            pass
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=STOP_S)
        finally:
            log.close()
        stop_pids(marked_pids(str(tmp)))  # whatever is left: proxy, servers, kernels
        leftover = marked_pids(str(tmp))
        assert not leftover, f"processes of the test hub still running: {leftover}"


# --- a student in a browser ---------------------------------------------------------------------


class Student:
    """One student: a browser session (cookies) on the hub, and an API token for their server."""

    def __init__(self, hub: Hub, name: str):
        self.hub, self.name = hub, name
        self.web = requests.Session()
        self.server = f"{hub.url}user/{name}/"
        self.token = hub.call(
            "POST",
            f"users/{name}/tokens",
            expect=(200, 201),
            json={"note": "hub test", "expires_in": 3600},
        )["token"]
        self.api = requests.Session()
        self.api.headers["Authorization"] = f"token {self.token}"

    def close(self):
        self.web.close()
        self.api.close()

    def login(self) -> None:
        """DummyAuthenticator's login form, as a browser submits it."""
        page = self.web.get(self.hub.url + "hub/login", timeout=HTTP_S)
        page.raise_for_status()
        xsrf = re.search(r'name="_xsrf" value="([^"]+)"', page.text)
        assert xsrf, f"no _xsrf field on the login page:\n{page.text[:1000]}"
        r = self.web.post(
            self.hub.url + "hub/login",
            data={"username": self.name, "password": "", "_xsrf": xsrf[1]},
            timeout=HTTP_S,
            allow_redirects=False,
        )
        assert r.status_code == 302, f"login of {self.name}: {r.status_code} {r.text[:500]}"

    def follow(self, link: str) -> dict:
        """Click the link: the hub redirects to this student's server, nbgitpuller's page there
        runs the pull (its script calls git-pull/api and reads the event stream until
        'finished'), then sends the browser on to ``urlpath``. Returns what happened."""
        page = self.web.get(link, timeout=HTTP_S)
        assert page.status_code == 200, f"{self.name}: {page.status_code} for {page.url}"
        assert urlsplit(page.url).path == f"/user/{self.name}/git-pull", (
            f"the link did not lead {self.name} to nbgitpuller on their server: {page.url}"
        )
        data = {k: unquote(v) for k, v in re.findall(r'data-([\w-]+)="([^"]*)"', page.text)}
        params = {"_xsrf": data["xsrf"], "repo": data["repo"], "targetpath": data["targetpath"]}
        for key in ("depth", "branch", "backup"):  # as the page's script: only those it has
            if key in data:
                params[key] = data[key]
        api = f"{self.hub.url.rstrip('/')}{data['base-url']}git-pull/api?{urlencode(params)}"
        events, deadline = [], time.monotonic() + PULL_S
        with self.web.get(api, stream=True, timeout=(HTTP_S, PULL_S)) as stream:
            assert stream.status_code == 200, f"git-pull/api: {stream.status_code}"
            for line in stream.iter_lines(decode_unicode=True):
                assert time.monotonic() < deadline, f"nbgitpuller took over {PULL_S} s"
                if not line or not line.startswith("data:"):
                    continue
                event = json.loads(line[len("data:") :])
                events.append(event)
                if event.get("phase") == "error":
                    pytest.fail(
                        f"nbgitpuller failed for {self.name}: {event.get('message')}\n"
                        + str(event.get("output", ""))[-2000:]
                    )
                if event.get("phase") == "finished":
                    break
        assert events and events[-1].get("phase") == "finished", (
            f"nbgitpuller's stream ended without 'finished': {events[-3:]}"
        )
        landing = self.web.get(
            f"{self.hub.url.rstrip('/')}{data['base-url']}{data['path']}", timeout=HTTP_S
        )
        return {
            "targetpath": data["targetpath"],
            "branch": data.get("branch"),
            "repo": data["repo"],
            "path": data["path"],
            "landing": landing,
            "output": "".join(e.get("output", "") for e in events),
        }

    def get(self, path: str, **kw):
        r = self.api.get(self.server + path, timeout=HTTP_S, **kw)
        r.raise_for_status()
        return r.json()

    def send(self, method: str, path: str, **kw):
        r = self.api.request(method, self.server + path, timeout=HTTP_S, **kw)
        assert r.ok, f"{method} {path}: {r.status_code} {r.text[:500]}"
        return r.json() if r.content else None


# --- a kernel over the server's websocket, as JupyterLab drives it ------------------------------


class RemoteKernel:
    """A kernel of a student's server: a session of the notebook (POST api/sessions, as
    JupyterLab opening it), driven over the server's kernel websocket (JSON messages)."""

    def __init__(self, student: Student, notebook_path: str):
        self.student = student
        model = student.send(
            "POST",
            "api/sessions",
            json={
                "path": notebook_path,
                "name": Path(notebook_path).name,
                "type": "notebook",
                "kernel": {"name": "python3"},
            },
        )
        self.session_id, self.kernel_id = model["id"], model["kernel"]["id"]
        self.client_session = uuid.uuid4().hex
        ws_url = student.server.replace("http://", "ws://", 1)
        self.ws = websocket.create_connection(
            f"{ws_url}api/kernels/{self.kernel_id}/channels?session_id={self.client_session}",
            header=[f"Authorization: token {student.token}"],
            timeout=KERNEL_START_S,
        )
        deadline = time.monotonic() + KERNEL_START_S
        while True:  # ready once it answers kernel_info (it may still be starting)
            msg_id = self._send("kernel_info_request", {})
            try:
                self._wait_reply(msg_id, timeout=5)
                break
            except TimeoutError:
                if time.monotonic() > deadline:
                    raise
        self.ws.settimeout(CELL_S)

    def pid(self) -> int:
        """The kernel's process: the one started with this kernel's connection file."""
        for pid in marked_pids(str(self.student.hub.tmp)):
            if any(f"kernel-{self.kernel_id}.json" in arg for arg in cmdline(pid)):
                return pid
        raise AssertionError(f"no process found for kernel {self.kernel_id}")

    def _send(self, msg_type: str, content: dict) -> str:
        msg_id = uuid.uuid4().hex
        self.ws.send(
            json.dumps(
                {
                    "header": {
                        "msg_id": msg_id,
                        "msg_type": msg_type,
                        "username": self.student.name,
                        "session": self.client_session,
                        "date": datetime.datetime.now(datetime.UTC).isoformat(),
                        "version": "5.3",
                    },
                    "parent_header": {},
                    "metadata": {},
                    "content": content,
                    "channel": "shell",
                    "buffers": [],
                }
            )
        )
        return msg_id

    def _messages(self, timeout: float):
        deadline = time.monotonic() + timeout
        while True:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise TimeoutError
            self.ws.settimeout(remaining)
            try:
                raw = self.ws.recv()
            except websocket.WebSocketTimeoutException:
                raise TimeoutError from None
            if isinstance(raw, str):  # binary frames carry comm buffers (widgets): not outputs
                yield json.loads(raw)

    def _wait_reply(self, msg_id: str, timeout: float) -> dict:
        for msg in self._messages(timeout):
            if msg.get("channel") == "shell" and msg["parent_header"].get("msg_id") == msg_id:
                return msg
        raise AssertionError("unreachable")

    def execute(self, code: str) -> tuple[list[dict], dict]:
        """Run one cell; its outputs (as a notebook stores them) and the execute_reply."""
        msg_id = self._send(
            "execute_request",
            {
                "code": code,
                "silent": False,
                "store_history": True,
                "user_expressions": {},
                "allow_stdin": False,
                "stop_on_error": True,
            },
        )
        outputs: list[dict] = []
        reply, idle, clear_pending = None, False, False
        for msg in self._messages(CELL_S):
            if msg["parent_header"].get("msg_id") != msg_id:
                continue
            kind, content = msg["header"]["msg_type"], msg["content"]
            if msg.get("channel") == "shell" and kind == "execute_reply":
                reply = content
            elif kind == "status" and content.get("execution_state") == "idle":
                idle = True
            elif kind == "clear_output":
                if content.get("wait"):
                    clear_pending = True
                else:
                    outputs.clear()
            elif kind in ("stream", "display_data", "execute_result", "error"):
                if clear_pending:
                    outputs.clear()
                    clear_pending = False
                out = {"output_type": kind}
                if kind == "stream":
                    out.update(name=content["name"], text=content["text"])
                elif kind == "error":
                    out.update(ename=content["ename"], evalue=content["evalue"])
                else:
                    out["data"] = content["data"]
                outputs.append(out)
            if reply is not None and idle:
                return outputs, reply
        raise AssertionError("unreachable")

    def close(self) -> None:
        try:
            self.ws.close()
        finally:
            self.student.send("DELETE", f"api/sessions/{self.session_id}")


# --- comparing outputs as strict nbval does -----------------------------------------------------


def sanitizers() -> list[tuple[re.Pattern, str]]:
    cfg = configparser.ConfigParser(interpolation=None)
    cfg.read(SANITIZE)
    return [(re.compile(cfg[s]["regex"]), cfg[s]["replace"]) for s in cfg.sections()]


def _text(value) -> str:
    return "".join(value) if isinstance(value, list) else value


def comparable(outputs: list[dict], patterns) -> dict[str, list]:
    """Outputs flattened as nbval compares them: streams of one name joined (carriage returns
    applied), every MIME type of the rich outputs except images and widget views, error names
    and values; each text through the sanitizers."""

    def clean(text: str) -> str:
        for regex, replace in patterns:
            text = regex.sub(replace, text)
        return text

    streams: dict[str, str] = {}
    flat: dict[str, list] = defaultdict(list)
    for out in outputs:
        kind = out["output_type"]
        if kind == "stream":
            streams[out["name"]] = streams.get(out["name"], "") + _text(out["text"])
        elif kind == "error":
            flat["ename"].append(out["ename"])
            flat["evalue"].append(clean(out["evalue"]))
        else:
            for mime, value in out.get("data", {}).items():
                if mime not in SKIP_MIME:
                    value = _text(value) if isinstance(value, (str, list)) else value
                    flat[mime].append(clean(value) if isinstance(value, str) else value)
    for name, text in streams.items():
        text = re.sub(r"^.*\r(?=[^\n])", "", text, flags=re.MULTILINE)
        flat[f"stream {name}"].append(clean(text))
    return dict(flat)


def run_notebook(kernel: RemoteKernel, nb: dict, patterns) -> list[str]:
    """Execute the notebook's code cells in order; the differences from its stored outputs."""
    problems = []
    for n, cell in enumerate(nb["cells"]):
        if cell["cell_type"] != "code":
            continue
        tags = set(cell.get("metadata", {}).get("tags", []))
        if "nbval-skip" in tags:
            continue
        outputs, reply = kernel.execute(_text(cell["source"]))
        if reply.get("status") == "error" and "raises-exception" not in tags:
            problems.append(f"cell {n} raised {reply.get('ename')}: {reply.get('evalue')}")
            break
        if "nbval-ignore-output" in tags:
            continue
        got, want = comparable(outputs, patterns), comparable(cell.get("outputs", []), patterns)
        if got != want:
            keys = sorted(set(got) | set(want))
            diff = [k for k in keys if got.get(k) != want.get(k)]
            got_s, want_s = (str({k: d.get(k) for k in diff})[:400] for d in (got, want))
            problems.append(f"cell {n}: outputs differ in {diff}: got {got_s} want {want_s}")
    return problems


# --- the test -----------------------------------------------------------------------------------


def server_pid(hub: Hub, name: str) -> int:
    for pid in marked_pids(str(hub.tmp)):
        args = cmdline(pid)
        if any("jupyterhub-singleuser" in a for a in args[:2]):
            if environ(pid).get("JUPYTERHUB_USER") == name:
                return pid
    raise AssertionError(f"no single-user server process found for {name}")


def start_servers(hub: Hub) -> tuple[dict[str, float], dict[str, float]]:
    """Start every student's server at once (five students clicking at the same time); the
    seconds until each was ready, and the CPU time each server process took to get there."""
    hub.call("POST", "users", expect=(201,), json={"usernames": STUDENTS})
    ready: dict[str, float] = {}
    cpu: dict[str, float] = {}
    t0 = time.monotonic()
    deadline = t0 + SERVERS_START_S
    with ThreadPoolExecutor(len(STUDENTS)) as pool:
        # each request returns when the server is up, or after the hub's slow_spawn_timeout
        posts = [
            pool.submit(hub.call, "POST", f"users/{name}/server", expect=(201, 202))
            for name in STUDENTS
        ]
        while len(ready) < len(STUDENTS):
            for name in STUDENTS:
                if name not in ready:
                    server = hub.call("GET", f"users/{name}")["servers"].get("", {})
                    if server.get("ready"):
                        ready[name] = time.monotonic() - t0
                        cpu[name] = cpu_seconds(server_pid(hub, name))
            failed = [f.exception() for f in posts if f.done() and f.exception()]
            if failed:
                raise failed[0]
            if time.monotonic() > deadline:
                pytest.fail(
                    f"servers not ready after {SERVERS_START_S} s: "
                    f"{sorted(set(STUDENTS) - set(ready))}\n{hub.log_tail()}"
                )
            time.sleep(0.2)
        for f in posts:
            f.result(timeout=HTTP_S)
    return ready, cpu


def first_click(student: Student, link: str) -> dict:
    student.login()
    result = student.follow(link)
    home = student.hub.home(student.name)
    index = home / COURSE / INDEX
    deadline = time.monotonic() + PULL_S
    while not index.exists():  # the stream said 'finished': the clone must be complete
        assert time.monotonic() < deadline, f"{index} did not appear"
        time.sleep(0.2)
    return result


def heaviest_notebook(student: Student, patterns) -> dict:
    """Run HEAVIEST on the student's own kernel; compare outputs; measure the processes."""
    path = f"{COURSE}/{HEAVIEST}"
    nb = student.get(f"api/contents/{path}", params={"content": "1"})["content"]
    kernel = RemoteKernel(student, path)
    try:
        kpid = kernel.pid()
        cpu0, t0 = cpu_seconds(kpid), time.monotonic()
        problems = run_notebook(kernel, nb, patterns)
        wall, cpu = time.monotonic() - t0, cpu_seconds(kpid) - cpu0
        where, _ = kernel.execute("import rotlib\nprint(rotlib.__file__)")
        spid = server_pid(student.hub, student.name)
        return {
            "problems": problems,
            "wall_s": wall,
            "kernel_cpu_s": cpu,
            "kernel": proc_status(kpid),
            "server": proc_status(spid),
            "rotlib": "".join(o.get("text", "") for o in where).strip(),
        }
    finally:
        kernel.close()


def edit_and_update(hub: Hub, student: Student, link: str) -> dict:
    """The student edits a notebook and adds a file; the instructor commits to the remote;
    the student clicks the link again."""
    course = hub.home(student.name) / COURSE
    # the student: a cell of their own at the end of EDITED, saved as JupyterLab saves it
    model = student.get(f"api/contents/{COURSE}/{EDITED}", params={"content": "1"})
    nb = model["content"]
    note = "My note: R.T undoes R, so the inverse of a rotation is free."
    nb["cells"].append(
        {"cell_type": "markdown", "id": "student-note", "metadata": {}, "source": note}
    )
    student.send(
        "PUT",
        f"api/contents/{COURSE}/{EDITED}",
        json={"type": "notebook", "format": "json", "content": nb},
    )
    student.send(
        "PUT",
        f"api/contents/{COURSE}/my_answers.txt",
        json={"type": "file", "format": "text", "content": "exercise 3: 90 degrees\n"},
    )
    # the instructor: a clarified title in the same notebook and a new notebook, released
    work = hub.instructor
    edited = work / EDITED
    text = edited.read_text(encoding="utf-8")
    title = json.loads(text)["cells"][0]["source"][0]  # '# 01 · The rotation matrix\n'
    encoded = json.dumps(title, ensure_ascii=False)[1:-1]
    assert encoded in text
    new_title = title.rstrip("\n") + " (revised)\n"
    text = text.replace(encoded, json.dumps(new_title, ensure_ascii=False)[1:-1], 1)
    edited.write_text(text, encoding="utf-8")
    v4 = nbformat.v4
    week2 = v4.new_notebook(
        cells=[
            v4.new_markdown_cell("# 10 · Week 2\n\nExercise 4 is due on Friday."),
            v4.new_code_cell("# Worked solution\nanswer = 4", metadata={"tags": ["solution"]}),
            v4.new_markdown_cell(
                "Say: 4 is the one they ask about.", metadata={"slideshow": {"slide_type": "notes"}}
            ),
        ],
        metadata={"course": {"summary": "What is due in week 2.", "minutes": 5}},
    )
    nbformat.write(week2, work / WEEK2)
    git(work, "add", "-A", env=hub.git_env)
    git(work, "commit", "-q", "-m", "Week 2: title, announcement", env=hub.git_env)
    release(work, hub.git_env)
    # the student: the same link again
    result = student.follow(link)
    merged = json.loads((course / EDITED).read_text(encoding="utf-8"))
    log = git(course, "log", "--format=%an: %s", "-5", env=hub.git_env)
    return {
        "result": result,
        "title": "".join(merged["cells"][0]["source"]).splitlines()[0],
        "new_title": new_title.rstrip("\n"),
        "note_kept": any(_text(c["source"]) == note for c in merged["cells"]),
        "announcement": (course / WEEK2).is_file(),
        "answers": (course / "my_answers.txt").read_text()
        if (course / "my_answers.txt").exists()
        else None,
        "merged_nb": merged,
        "git_log": log,
    }


@pytest.fixture
def budget():
    """A cap on the whole test body (each step has its own, smaller timeouts)."""

    def expired(signum, frame):
        raise TimeoutError(f"the hub test ran over its {TEST_BUDGET_S} s budget")

    previous = signal.signal(signal.SIGALRM, expired)
    signal.alarm(TEST_BUDGET_S)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


def test_course_on_a_hub(hub, budget):
    patterns = sanitizers()
    t_start = time.monotonic()
    ready, start_cpu = start_servers(hub)
    link = hub_link_module.hub_link(
        hub.url, repo=hub.remote_url, branch="student", root=hub.instructor, allow_local_repo=True
    )
    students = [Student(hub, name) for name in STUDENTS]
    try:
        # every student clicks the link (at the same time, as at the start of a class)
        with ThreadPoolExecutor(len(students)) as pool:
            clicks = list(pool.map(lambda s: first_click(s, link), students))
        tracked = git(hub.remote, "ls-tree", "-r", "--name-only", "student", env=hub.git_env)
        tracked = tracked.split()
        assert INDEX in tracked and HEAVIEST in tracked and EDITED in tracked
        for student, click in zip(students, clicks, strict=True):
            course = hub.home(student.name) / COURSE
            assert click["targetpath"] == COURSE, f"the link clones into {click['targetpath']}"
            assert click["branch"] == "student", f"the link asks for branch {click['branch']}"
            assert click["repo"] == hub.remote_url
            head = git(course, "rev-parse", "HEAD", env=hub.git_env)
            want = git(hub.remote, "rev-parse", "student", env=hub.git_env)
            assert head == want, f"{student.name} has {head}, the remote's student is {want}"
            missing = [f for f in tracked if not (course / f).is_file()]
            assert not missing, f"{student.name}'s copy lacks {missing[:10]}"
            # the student edition, and nothing of the answer key
            assert len(list((course / "notebooks").glob("*.ipynb"))) >= 10
            found = leaks(hub.home(student.name), hub.instructor, hub.git_env)
            assert not found, f"{student.name} received:\n" + "\n".join(found[:20])
            # the link opens the index notebook of the clone, in JupyterLab
            assert click["path"] == f"lab/tree/{COURSE}/{INDEX}", click["path"]
            assert click["landing"].status_code == 200, click["landing"].url
            assert "JupyterLab" in click["landing"].text
            opened = click["path"].removeprefix("lab/tree/")
            index = student.get(f"api/contents/{opened}", params={"content": "0"})
            assert index["type"] == "notebook", index
        # every student runs the heaviest notebook on their own kernel, all at once
        t_nb = time.monotonic()
        with ThreadPoolExecutor(len(students)) as pool:
            runs = list(pool.map(lambda s: heaviest_notebook(s, patterns), students))
        concurrent_wall = time.monotonic() - t_nb
        for student, run in zip(students, runs, strict=True):
            assert not run["problems"], f"{student.name}, {HEAVIEST}:\n" + "\n".join(
                run["problems"]
            )
            own = str(hub.home(student.name) / COURSE / "rotlib")
            assert run["rotlib"].startswith(own), (
                f"{student.name}'s kernel imports rotlib from {run['rotlib']}, not from {own}"
            )
        # hub and proxy: the fixed cost
        fixed = {}
        for pid in marked_pids(str(hub.tmp)):
            args = " ".join(cmdline(pid))
            if "configurable-http-proxy" in args:
                fixed["proxy"] = proc_status(pid)["VmRSS"]
            elif "-m jupyterhub -f" in args:
                fixed["hub"] = proc_status(pid)["VmRSS"]
        # one student edits, the instructor updates, the student clicks again
        update = edit_and_update(hub, students[0], link)
        assert update["title"] == update["new_title"], (
            f"the instructor's update did not arrive: title {update['title']!r}\n"
            + update["result"]["output"][-2000:]
        )
        assert update["announcement"], "the instructor's new notebook did not arrive"
        found = leaks(hub.home(students[0].name), hub.instructor, hub.git_env)
        assert not found, "after the update:\n" + "\n".join(found[:20])
        assert update["note_kept"], "the student's own cell was lost in the update"
        assert update["answers"] == "exercise 3: 90 degrees\n", "the student's file changed"
        assert "nbgitpuller: Automatic commit by nbgitpuller" in update["git_log"], update
        # the merged notebook is still a valid notebook
        nbformat.validate(nbformat.from_dict(update["merged_nb"]))
    finally:
        for student in students:
            student.close()
    disk = {name: disk_mb(hub.home(name)) for name in STUDENTS}
    total_s = time.monotonic() - t_start
    write_results(ready, start_cpu, runs, concurrent_wall, fixed, disk, total_s)


def write_results(ready, start_cpu, runs, concurrent_wall, fixed, disk, total_s) -> None:
    cores = os.cpu_count()
    mem_total = next(
        int(line.split()[1]) // 1024
        for line in Path("/proc/meminfo").read_text().splitlines()
        if line.startswith("MemTotal")
    )
    mb = 1 / 1024
    rows = []
    for name, run in zip(STUDENTS, runs, strict=True):
        rows.append(
            f"| {name} | {ready[name]:.1f} | {start_cpu[name]:.1f} "
            f"| {run['server']['VmRSS'] * mb:.0f} "
            f"| {run['kernel']['VmRSS'] * mb:.0f} | {run['kernel']['VmHWM'] * mb:.0f} "
            f"| {(run['server']['VmRSS'] + run['kernel']['VmRSS']) * mb:.0f} "
            f"| {run['kernel_cpu_s']:.1f} | {run['wall_s']:.1f} | {disk[name]:.0f} |"
        )
    columns = [
        "student",
        "server ready (s)",
        "server start CPU (s)",
        "server RSS (MB)",
        "kernel RSS (MB)",
        "kernel peak (MB)",
        "server + kernel (MB)",
        "kernel CPU (s)",
        "notebook wall (s)",
        "home on disk (MB)",
    ]
    header = "| " + " | ".join(columns) + " |\n" + "|---" * len(columns) + "|"
    per_student = [(r["server"]["VmRSS"] + r["kernel"]["VmRSS"]) * mb for r in runs]
    peak = [(r["server"]["VmRSS"] + r["kernel"]["VmHWM"]) * mb for r in runs]
    cpu = [r["kernel_cpu_s"] for r in runs]
    text = f"""# The course on a JupyterHub: measurements

Written by `tests/test_hub.py` (part of `python3 course.py test`) on
{datetime.datetime.now(datetime.UTC):%Y-%m-%d %H:%M} UTC: a local JupyterHub
(SimpleLocalProcessSpawner, configurable-http-proxy), five students, each on their own
single-user server (JupyterLab, nbgitpuller) and kernel. Machine: {cores} cores,
{mem_total} MB RAM, Python {platform.python_version()}, {platform.system()}
{platform.machine()}. A report, not a test of speed: a shared machine makes the times noisy.

- Starting the five servers at once: **{max(ready.values()):.1f} s** until the last was
  ready (each: {", ".join(f"{ready[n]:.1f}" for n in STUDENTS)} s).
- `{HEAVIEST}` (the heaviest notebook) on all five kernels at once: **{concurrent_wall:.1f} s**
  wall time; the kernel's own CPU time for it {min(cpu):.1f}-{max(cpu):.1f} s per student.
- Memory per active student after that notebook, server + kernel (RSS):
  **{min(per_student):.0f}-{max(per_student):.0f} MB**; with the kernel's peak during the run
  {max(peak):.0f} MB.
- Fixed cost: the hub {fixed.get("hub", 0) * mb:.0f} MB, the proxy
  {fixed.get("proxy", 0) * mb:.0f} MB (RSS).
- Disk per student: {min(disk.values()):.0f}-{max(disk.values()):.0f} MB in their home (the
  shallow clone of the course, caches, their work).
- The whole hub test: {total_s:.0f} s (without starting and stopping the hub).

{header}
{chr(10).join(rows)}

Server ready: from the start requests (all five at once) to the hub reporting the server ready.
Server start CPU: user + system time of the single-user server process when it was ready.
Kernel CPU: user + system time of the kernel process for the notebook's cells. Both from
/proc/PID/stat; RSS and peak RSS (VmHWM) from /proc/PID/status.
Notebook wall: with all five running on {cores} cores at once. Each kernel is the first in a
fresh home, so its CPU time includes building matplotlib's font cache, as on a new hub.
"""
    RESULTS.write_text(text, encoding="utf-8")
