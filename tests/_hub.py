"""The machinery of the hub test (tests/test_hub.py): a throw-away JupyterHub, its students, their
kernels, and the /proc readings of what they cost.

* the /proc reader: which processes belong to this hub (they carry ``ROTLIB_HUB_DIR`` in their
  environment), stopping them by id, their memory and CPU time;
* :class:`Hub`: a local JupyterHub (tools/hub_test_config.py) in front of a bare git repository
  standing in for GitHub, into which an instructor's checkout (tests/_git_course.py) released
  the student branch; its admin API; starting every student's server at once;
* :class:`Student`: a browser's session on the hub (DummyAuthenticator's login form; following an
  nbgitpuller link as its page does) and an API token for the student's own server;
* :class:`RemoteKernel`: a kernel of a student's server, driven over its websocket as JupyterLab
  drives it; the outputs of a cell as a notebook stores them;
* :func:`write_report`: the Markdown report (build/hub_results.md; benchmarks/hub_results.md
  when refreshed on purpose, see test_hub.py).

The scenario itself, and what it asserts, is in tests/test_hub.py; starting and stopping process
groups is tests/_procs.py's, comparing outputs as strict nbval does tests/_outputs.py's.
"""

from __future__ import annotations

import datetime
import importlib.util
import json
import os
import platform
import re
import secrets
import signal
import subprocess
import sys
import time
import uuid
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from urllib.parse import unquote, urlencode, urlsplit

import _git_course
import requests  # a dependency of jupyterhub
import websocket  # websocket-client, a dependency of jupyter_server
from _git_course import git
from _procs import free_port, start_group, stop_group, wait_until

ROOT = Path(__file__).resolve().parent.parent
CONFIG = ROOT / "tools" / "hub_test_config.py"

HUB_START_S = 90  # hub up and answering
SERVERS_START_S = 180  # all the single-user servers ready
HTTP_S = 60  # any one request
PULL_S = 120  # one nbgitpuller run
CELL_S = 120  # one notebook cell
KERNEL_START_S = 90
RECONNECTS = 2  # a kernel websocket dropped while its kernel starts
STOP_S = 30  # a process asked to stop, before it is killed


def _load_hub_link():
    spec = importlib.util.spec_from_file_location("hub_link", ROOT / "tools" / "hub_link.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


hub_link = _load_hub_link().hub_link


# --- the /proc reader ---------------------------------------------------------------------------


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
    """User + system CPU time of a process so far, from /proc/PID/stat."""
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


def make_remote(tmp: Path, course: str) -> Path:
    """A bare repository standing in for the course's GitHub repository: the instructor's
    checkout (``tmp/instructor``) released the student edition and pushed main and student."""
    env = _git_course.git_env(tmp / "git-home")
    work = _git_course.course_repo(tmp / "instructor", env)
    remote = tmp / "git+server" / f"{course}.git"
    remote.parent.mkdir()
    git(tmp, "init", "-q", "--bare", "-b", "main", str(remote), env=env)
    git(work, "remote", "add", "origin", str(remote), env=env)
    release(work, env)
    return remote


class Hub:
    """The running hub: its URL, its admin API, its log; :meth:`start` and :meth:`stop` it."""

    def __init__(self, tmp: Path, remote: Path, proc: subprocess.Popen, port: int, token: str):
        self.tmp, self.remote, self.proc, self.token = tmp, remote, proc, token
        # the URL as written, '+' and all: a link that does not escape it (a '+' in a query
        # decodes as a space) sends nbgitpuller to a repository that does not exist
        self.remote_url = f"file://{remote}"
        self.url = f"http://127.0.0.1:{port}/"
        self.headers = {"Authorization": f"token {token}"}
        self.instructor, self.git_env = tmp / "instructor", _git_course.git_env(tmp / "git-home")

    @classmethod
    def start(cls, tmp: Path, course: str) -> Hub:
        """The remote (:func:`make_remote`), then the hub on free ports, its processes marked
        with ``ROTLIB_HUB_DIR=tmp``; returns once its API answers (stopped if it never does)."""
        remote = make_remote(tmp, course)
        (tmp / "homes").mkdir()
        port, token = free_port(), secrets.token_hex(32)
        env = {
            **os.environ,
            "ROTLIB_HUB_DIR": str(tmp),
            "ROTLIB_HUB_PORT": str(port),
            "ROTLIB_HUB_API_PORT": str(free_port()),
            "ROTLIB_HUB_HUB_PORT": str(free_port()),
            "ROTLIB_HUB_TOKEN": token,
            "ROTLIB_HUB_COURSE": course,
            "ROTLIB_HUB_SINGLEUSER": str(Path(sys.executable).parent / "jupyterhub-singleuser"),
            "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}",
        }
        env.pop("PYTHONPATH", None)
        env.pop("JUPYTERHUB_API_TOKEN", None)
        cmd = [sys.executable, "-m", "jupyterhub", "-f", str(CONFIG)]
        hub = cls(tmp, remote, start_group(cmd, tmp / "hub.log", cwd=tmp, env=env), port, token)
        try:
            wait_until(hub.answers, hub.proc, HUB_START_S, "the hub", tmp / "hub.log")
        except BaseException:
            hub.stop()
            raise
        return hub

    def answers(self) -> bool:
        return requests.get(self.url + "hub/api/", timeout=5).status_code == 200

    def stop(self) -> None:
        """The hub's process group (it stops the servers it spawned, cleanup_servers, and its
        proxy), then whatever still carries its marker: proxy, servers, kernels."""
        stop_group(self.proc, wait_s=STOP_S)
        stop_pids(marked_pids(str(self.tmp)))
        leftover = marked_pids(str(self.tmp))
        assert not leftover, f"processes of the test hub still running: {leftover}"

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

    def server_pid(self, name: str) -> int:
        for pid in marked_pids(str(self.tmp)):
            if any("jupyterhub-singleuser" in a for a in cmdline(pid)[:2]):
                if environ(pid).get("JUPYTERHUB_USER") == name:
                    return pid
        raise AssertionError(f"no single-user server process found for {name}")

    def fixed_rss(self) -> dict[str, int]:
        """RSS (kB) of the hub and of the proxy: the cost that does not grow with the class."""
        fixed = {}
        for pid in marked_pids(str(self.tmp)):
            args = " ".join(cmdline(pid))
            if "configurable-http-proxy" in args:
                fixed["proxy"] = proc_status(pid)["VmRSS"]
            elif "-m jupyterhub -f" in args:
                fixed["hub"] = proc_status(pid)["VmRSS"]
        return fixed

    def start_servers(self, names: list[str]) -> tuple[dict[str, float], dict[str, float]]:
        """Create the users and start every server at once (a class clicking at the same
        time); the seconds until each was ready, and the CPU time each server took to get there."""
        self.call("POST", "users", expect=(201,), json={"usernames": names})
        ready: dict[str, float] = {}
        cpu: dict[str, float] = {}
        t0 = time.monotonic()
        deadline = t0 + SERVERS_START_S
        with ThreadPoolExecutor(len(names)) as pool:
            # each request returns when the server is up, or after the hub's slow_spawn_timeout
            posts = [
                pool.submit(self.call, "POST", f"users/{name}/server", expect=(201, 202))
                for name in names
            ]
            while len(ready) < len(names):
                for name in names:
                    if name not in ready:
                        server = self.call("GET", f"users/{name}")["servers"].get("", {})
                        if server.get("ready"):
                            ready[name] = time.monotonic() - t0
                            cpu[name] = cpu_seconds(self.server_pid(name))
                failed = [f.exception() for f in posts if f.done() and f.exception()]
                if failed:
                    raise failed[0]
                assert time.monotonic() < deadline, (
                    f"servers not ready after {SERVERS_START_S} s: "
                    f"{sorted(set(names) - set(ready))}\n{self.log_tail()}"
                )
                time.sleep(0.2)
            for f in posts:
                f.result(timeout=HTTP_S)
        return ready, cpu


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
                assert event.get("phase") != "error", (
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
        self.reconnects = 0
        self.ws = self._connect()
        deadline = time.monotonic() + KERNEL_START_S
        while True:  # ready once it answers kernel_info (it may still be starting)
            try:
                msg_id = self._send("kernel_info_request", {})
                self._wait_reply(msg_id, timeout=5)
                break
            except TimeoutError:
                if time.monotonic() > deadline:
                    raise
            except (websocket.WebSocketConnectionClosedException, ConnectionError):
                # the server dropped the socket while the kernel was starting (seen once in
                # CI, with every student's kernel starting at once): JupyterLab reconnects
                # with the same client session, and so does this, once or twice at most
                self.reconnects += 1
                assert self.reconnects <= RECONNECTS and time.monotonic() < deadline, (
                    f"{student.name}'s kernel websocket closed {self.reconnects} times while "
                    f"the kernel started\n{student.hub.log_tail()}"
                )
                self.ws.close()
                time.sleep(1)
                self.ws = self._connect()
        self.ws.settimeout(CELL_S)

    def _connect(self) -> websocket.WebSocket:
        ws_url = self.student.server.replace("http://", "ws://", 1)
        return websocket.create_connection(
            f"{ws_url}api/kernels/{self.kernel_id}/channels?session_id={self.client_session}",
            header=[f"Authorization: token {self.student.token}"],
            timeout=KERNEL_START_S,
        )

    def pid(self) -> int:
        """The kernel's process: the one started with this kernel's connection file."""
        for pid in marked_pids(str(self.student.hub.tmp)):
            if any(f"kernel-{self.kernel_id}.json" in arg for arg in cmdline(pid)):
                return pid
        raise AssertionError(f"no process found for kernel {self.kernel_id}")

    def _send(self, msg_type: str, content: dict) -> str:
        msg_id = uuid.uuid4().hex
        header = {
            "msg_id": msg_id,
            "msg_type": msg_type,
            "username": self.student.name,
            "session": self.client_session,
            "date": datetime.datetime.now(datetime.UTC).isoformat(),
            "version": "5.3",
        }
        message = {"header": header, "parent_header": {}, "metadata": {}, "content": content}
        self.ws.send(json.dumps({**message, "channel": "shell", "buffers": []}))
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


# --- the report ---------------------------------------------------------------------------------


def write_report(path: Path, notebook: str, m: dict) -> None:
    """The measurements ``m`` of the hub test (per student: ``ready``, ``start_cpu``, ``runs``,
    ``disk``; ``concurrent_wall``, ``fixed``, ``total_s``) as a Markdown report at ``path``."""
    names, runs, ready, disk = list(m["ready"]), m["runs"], m["ready"], m["disk"]
    cores = os.cpu_count()
    mem_total = next(
        int(line.split()[1]) // 1024
        for line in Path("/proc/meminfo").read_text().splitlines()
        if line.startswith("MemTotal")
    )
    mb = 1 / 1024
    rows = []
    for name, run in zip(names, runs, strict=True):
        rows.append(
            f"| {name} | {ready[name]:.1f} | {m['start_cpu'][name]:.1f} "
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
    fixed = m["fixed"]
    text = f"""# The course on a JupyterHub: measurements

Written by `tests/test_hub.py` (part of `python3 course.py test`) on
{datetime.datetime.now(datetime.UTC):%Y-%m-%d %H:%M} UTC: a local JupyterHub
(SimpleLocalProcessSpawner, configurable-http-proxy), five students, each on their own
single-user server (JupyterLab, nbgitpuller) and kernel. Machine: {cores} cores,
{mem_total} MB RAM, Python {platform.python_version()}, {platform.system()}
{platform.machine()}. A report, not a test of speed: a shared machine makes the times noisy.

- Starting the five servers at once: **{max(ready.values()):.1f} s** until the last was
  ready (each: {", ".join(f"{ready[n]:.1f}" for n in names)} s).
- `{notebook}` (the heaviest notebook) on all five kernels at once: **{m["concurrent_wall"]:.1f} s**
  wall time; the kernel's own CPU time for it {min(cpu):.1f}-{max(cpu):.1f} s per student.
- Memory per active student after that notebook, server + kernel (RSS):
  **{min(per_student):.0f}-{max(per_student):.0f} MB**; with the kernel's peak during the run
  {max(peak):.0f} MB.
- Fixed cost: the hub {fixed.get("hub", 0) * mb:.0f} MB, the proxy
  {fixed.get("proxy", 0) * mb:.0f} MB (RSS).
- Disk per student: {min(disk.values()):.0f}-{max(disk.values()):.0f} MB in their home (the
  shallow clone of the course, caches, their work).
- The whole hub test: {m["total_s"]:.0f} s (without starting and stopping the hub).
- Kernel websockets the server dropped while the kernel started, and the test reopened (as
  JupyterLab does): {sum(r.get("reconnects", 0) for r in runs)}.

{header}
{chr(10).join(rows)}

Server ready: from the start requests (all five at once) to the hub reporting the server ready.
Server start CPU: user + system time of the single-user server process when it was ready.
Kernel CPU: user + system time of the kernel process for the notebook's cells. Both from
/proc/PID/stat; RSS and peak RSS (VmHWM) from /proc/PID/status.
Notebook wall: with all five running on {cores} cores at once. Each kernel is the first in a
fresh home, so its CPU time includes building matplotlib's font cache, as on a new hub.
"""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
