"""tests/_procs.py, the process helpers of the browser and hub tests, on small shell processes:
a group is stopped with its children, a wait ends when the process dies or the time is up."""

from __future__ import annotations

import os
import signal
import socket
import sys
import time

import pytest
from _procs import free_port, start_group, stop_group, wait_until


def test_free_port_can_be_listened_on():
    port = free_port()
    assert 1024 <= port <= 65535
    with socket.socket() as s:
        s.bind(("127.0.0.1", port))


def test_stop_group_stops_the_leader_and_its_children(tmp_path):
    # a shell that starts a child which ignores SIGTERM, as a stuck kernel would; the child
    # writes its pid once it ignores SIGTERM
    mark = tmp_path / "child"
    child = (
        "import os, signal, time; signal.signal(signal.SIGTERM, signal.SIG_IGN); "
        f"open({str(mark)!r} + '.tmp', 'w').write(str(os.getpid())); "
        f"os.replace({str(mark)!r} + '.tmp', {str(mark)!r}); time.sleep(60)"
    )
    proc = start_group(["sh", "-c", f'{sys.executable} -c "{child}" & wait'], tmp_path / "log")
    wait_until(mark.exists, proc, 30, "the shell", tmp_path / "log", every=0.05)
    pid = int(mark.read_text())
    stop_group(proc, wait_s=1.0)
    assert proc.poll() is not None
    deadline = time.monotonic() + 5
    while time.monotonic() < deadline:
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            break
        time.sleep(0.05)
    else:
        os.kill(pid, signal.SIGKILL)  # the test's own child, by its id
        pytest.fail(f"the child {pid} survived stop_group")
    stop_group(proc)  # a second stop is harmless
    stop_group(None)


def test_wait_until_reports_an_exit_with_the_log_and_a_timeout(tmp_path):
    log = tmp_path / "log"
    proc = start_group(["sh", "-c", "echo the reason it died; exit 3"], log)
    with pytest.raises(RuntimeError, match=r"(?s)the server exited with 3.*the reason it died"):
        wait_until(lambda: False, proc, 10, "the server", log, every=0.05)
    proc = start_group(["sleep", "30"], log)
    try:
        with pytest.raises(RuntimeError, match="did not answer within 0 s"):
            wait_until(lambda: False, proc, 0.2, "the sleeper", every=0.05)
        calls = []

        def ready() -> bool:  # refused twice (OSError: not up yet), then up
            calls.append(1)
            if len(calls) < 3:
                raise ConnectionRefusedError
            return True

        wait_until(ready, proc, 10, "the sleeper", every=0)
        assert len(calls) == 3
    finally:
        stop_group(proc)
