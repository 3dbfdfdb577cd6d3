"""Processes the tests start and stop themselves: a free port, a server started as the leader of
a process group of its own, a wait for it to answer, and stopping the whole group by its id.

Shared by the browser tests (tests/_browser.py: JupyterLab, Chromium) and the hub test
(tests/_hub.py: JupyterHub). Every process is stopped by the id the test started it with, never
by a name, so that nothing else on the machine is touched.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import time
from collections.abc import Callable
from pathlib import Path


def free_port() -> int:
    """A TCP port on 127.0.0.1 that nothing listens on now (the OS's choice)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_group(cmd: list[str], log: Path, **popen) -> subprocess.Popen:
    """Start ``cmd`` as the leader of a new session (so its children can be stopped with it),
    its stdout and stderr into the file ``log``, stdin closed; ``popen``: cwd, env, ..."""
    with open(log, "wb") as out:
        return subprocess.Popen(
            cmd,
            stdout=out,
            stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL,
            start_new_session=True,
            **popen,
        )


def wait_until(
    ready: Callable[[], bool],
    proc: subprocess.Popen,
    timeout: float,
    what: str,
    log: Path | None = None,
    every: float = 0.3,
) -> None:
    """Poll ``ready()`` (OSError counts as not yet) until it is true; RuntimeError, with the end
    of ``log``, if ``proc`` exits first or ``timeout`` seconds pass."""

    def tail() -> str:
        return log.read_text(errors="replace")[-3000:] if log is not None else ""

    deadline = time.monotonic() + timeout
    while True:
        if proc.poll() is not None:
            raise RuntimeError(f"{what} exited with {proc.returncode}:\n{tail()}")
        try:
            if ready():
                return
        except OSError:  # requests' ConnectionError is one
            pass
        if time.monotonic() > deadline:
            raise RuntimeError(f"{what} did not answer within {timeout:.0f} s:\n{tail()}")
        time.sleep(every)


def stop_group(proc: subprocess.Popen | None, wait_s: float = 20.0) -> None:
    """Stop a process started by :func:`start_group` (or with ``start_new_session=True``) and its
    process group: SIGTERM, then SIGKILL if it has not exited after wait_s seconds."""
    if proc is None:
        return
    for sig, wait in ((signal.SIGTERM, wait_s), (signal.SIGKILL, 5.0)):
        if proc.poll() is not None:
            break
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            break
        try:
            proc.wait(timeout=wait)
        except subprocess.TimeoutExpired:
            continue
    # children left in the group after the leader exited (kernels, renderers)
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    if proc.poll() is None:
        proc.wait(timeout=5)
