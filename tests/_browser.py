"""The machinery of the real-browser test (tests/test_browser.py): a JupyterLab server on a copy of
the notebooks and a headless Debian Chromium, both started here and stopped by their process ids.

Chromium is started by this module (not by Playwright's launcher) with a DevTools port, and
Playwright attaches to it over CDP: so the test knows the process id of every process it started
and kills exactly those process groups at the end, whatever happens. The process helpers
(``free_port``, ``stop_group``, ...) live in tests/_procs.py, shared with the hub test; they are
re-exported here for the browser tests that import them from this module.
"""

from __future__ import annotations

import json
import os
import re
import secrets
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

from _procs import free_port, start_group, stop_group, wait_until

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"
CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--headless=new",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-dev-shm-usage",
    "--hide-scrollbars",
    "--mute-audio",
    "--disable-breakpad",
    "--disable-crash-reporter",
]
SERVER_START_S = 90.0
CHROMIUM_START_S = 30.0

# JupyterLab user settings for the test: no windowed rendering (every cell is in the DOM), no
# news or update checks (nothing leaves the machine), no extension manager.
LAB_SETTINGS = {
    "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {"windowingMode": "none"},
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings": {
        "fetchNews": "false",
        "checkForUpdates": False,
    },
    "@jupyterlab/extensionmanager-extension/plugin.jupyterlab-settings": {"enabled": False},
}


class LabServer:
    """`jupyter lab` on 127.0.0.1 with a token, serving private copies of notebook folders:
    ``copies`` is {name in the server's root: folder to copy}."""

    def __init__(self, copies: dict[str, Path], python: str = sys.executable):
        self.python = python
        self.copies = copies
        self.tmp = Path(tempfile.mkdtemp(prefix="rotlib-browser-"))
        self.root = self.tmp / "course"
        self.token = secrets.token_hex(16)
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.proc: subprocess.Popen | None = None
        self.log = self.tmp / "jupyter.log"

    def trust(self, copy: str) -> None:
        """Sign the notebooks of one copy, as `jupyter trust` does for an instructor's own files:
        their stored HTML outputs (the kernel-free animations) may then run their scripts."""
        notebooks = sorted(str(p) for p in (self.root / copy).glob("*.ipynb"))
        subprocess.run(
            [self.python, "-m", "jupyter", "trust", *notebooks],
            env=self.env,
            check=True,
            capture_output=True,
            timeout=120,
        )

    def start(self) -> LabServer:
        for name, folder in self.copies.items():  # e.g. one copy to run, one to show as slides
            shutil.copytree(
                folder,
                self.root / name,
                ignore=shutil.ignore_patterns(".ipynb_checkpoints", "*.md"),
            )
        settings = self.tmp / "user-settings"
        for rel, value in LAB_SETTINGS.items():
            path = settings / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(json.dumps(value))
        env = dict(os.environ)
        env.update(
            JUPYTERLAB_SETTINGS_DIR=str(settings),
            JUPYTERLAB_WORKSPACES_DIR=str(self.tmp / "workspaces"),
            JUPYTER_RUNTIME_DIR=str(self.tmp / "runtime"),
            JUPYTER_CONFIG_DIR=str(self.tmp / "config"),
            JUPYTER_DATA_DIR=str(self.tmp / "data"),  # its own notebook-signing secret
            MPLBACKEND="module://matplotlib_inline.backend_inline",
        )
        env.pop("JUPYTER_TOKEN", None)
        self.env = env
        as_root = ["--allow-root"] if hasattr(os, "geteuid") and os.geteuid() == 0 else []
        cmd = [
            self.python,
            "-m",
            "jupyter",
            "lab",
            "--no-browser",
            "--ip=127.0.0.1",
            f"--port={self.port}",
            "--port-retries=0",
            f"--IdentityProvider.token={self.token}",
            f"--ServerApp.root_dir={self.root}",
            "--LabApp.expose_app_in_browser=True",
            *as_root,
        ]
        self.proc = start_group(cmd, self.log, cwd=self.root, env=env)
        wait_until(self.answers, self.proc, SERVER_START_S, "jupyter lab", self.log, every=0.5)
        return self

    def answers(self) -> bool:
        return self.api("GET", "/api/status") is not None

    def api(self, method: str, path: str, timeout: float = 10.0):
        req = urllib.request.Request(
            self.url + path, method=method, headers={"Authorization": f"token {self.token}"}
        )
        with urllib.request.urlopen(req, timeout=timeout) as resp:
            body = resp.read()
        return json.loads(body) if body else None

    def shutdown_kernels(self) -> None:
        for session in self.api("GET", "/api/sessions") or []:
            try:
                self.api("DELETE", f"/api/sessions/{session['id']}")
            except OSError:
                pass

    def stop(self) -> None:
        try:
            stop_group(self.proc)
        finally:
            shutil.rmtree(self.tmp, ignore_errors=True)


class Chromium:
    """Debian's headless Chromium, started here with a DevTools port and a fresh profile."""

    def __init__(self, executable: Path = CHROMIUM):
        self.executable = executable
        self.profile = Path(tempfile.mkdtemp(prefix="rotlib-chromium-"))
        self.proc: subprocess.Popen | None = None
        self.ws_url = ""

    def start(self) -> Chromium:
        port = free_port()
        cmd = [
            str(self.executable),
            *CHROMIUM_ARGS,
            f"--user-data-dir={self.profile}",
            f"--remote-debugging-port={port}",
            "--remote-debugging-address=127.0.0.1",
            "about:blank",
        ]
        self.proc = subprocess.Popen(
            cmd,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
            stdin=subprocess.DEVNULL,
            start_new_session=True,
        )
        deadline = time.monotonic() + CHROMIUM_START_S
        buf = b""
        while time.monotonic() < deadline:
            line = self.proc.stderr.readline()
            if not line and self.proc.poll() is not None:
                raise RuntimeError(f"chromium exited: {buf.decode(errors='replace')[-2000:]}")
            buf += line
            m = re.search(rb"DevTools listening on (ws://\S+)", line)
            if m:
                self.ws_url = m.group(1).decode()
                # keep draining stderr so that chromium never blocks on a full pipe
                import threading

                threading.Thread(target=self._drain, daemon=True).start()
                return self
        raise RuntimeError("chromium did not open its DevTools port")

    def _drain(self) -> None:
        try:
            for _ in iter(self.proc.stderr.readline, b""):
                pass
        except (OSError, ValueError):
            pass

    def stop(self) -> None:
        try:
            stop_group(self.proc, wait_s=5.0)
            if self.proc is not None and self.proc.stderr is not None:
                self.proc.stderr.close()
        finally:
            shutil.rmtree(self.profile, ignore_errors=True)
