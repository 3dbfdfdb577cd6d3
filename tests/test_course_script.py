"""course.py, the README's entry point: each command runs what it promises, with paths that
exist, its own help, one-line errors, and a clean stop on Ctrl-C; one registry of commands, "did
you mean" for a mistyped one, --here before or after the command, the URL `lab` prints, what
`test` lints, and what `test --quick` leaves out."""

from __future__ import annotations

import importlib.util
import json
import os
import shutil
import signal
import subprocess
import sys
import textwrap
import threading
import time
import urllib.request
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOK_NAMES = {p.name for p in (ROOT / "notebooks").glob("*.ipynb")}


def _load_course():
    spec = importlib.util.spec_from_file_location("course", ROOT / "course.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture
def course(monkeypatch):
    """course.py with set-up and subprocesses replaced by a recorder (nothing installed or run)."""
    module = _load_course()
    calls = []
    monkeypatch.setattr(module, "setup", lambda extras: Path(sys.executable))
    monkeypatch.setattr(module, "run", lambda cmd, **kw: calls.append([str(c) for c in cmd]) or 0)
    monkeypatch.setattr(module, "serve", lambda cmd: calls.append([str(c) for c in cmd]) or 0)
    module.calls = calls
    return module


def test_lab_opens_the_index_notebook_from_the_repository_root(course):
    assert course.main(["lab"]) == 0
    (cmd,) = course.calls
    assert cmd[1:4] == ["-m", "jupyter", "lab"]
    assert cmd[cmd.index("--notebook-dir") + 1] == str(ROOT)  # README and rotlib in reach
    opened = [Path(c) for c in cmd if c.endswith(".ipynb") and not c.startswith("-")]
    assert opened and all(p.is_file() for p in opened), cmd
    assert opened[0].name == "00_index.ipynb"


def test_lab_passes_other_arguments_to_jupyter(course):
    course.main(["lab", "--port", "8899", "--no-browser"])
    (cmd,) = course.calls
    assert cmd[cmd.index("--port") + 1] == "8899" and "--no-browser" in cmd


def test_lab_makes_the_index_notebook_jupyterlabs_default_url(course):
    """The URL JupyterLab prints (to open by hand after --no-browser) is its default URL: it must
    open 00_index.ipynb, not the Launcher. LabApp's, since JupyterLab overrides ServerApp's."""
    course.main(["lab", "--no-browser", "--LabApp.default_url=/lab/tree/README.md"])
    (cmd,) = course.calls
    ours = "--LabApp.default_url=/lab/tree/notebooks/00_index.ipynb"
    assert ours in cmd and not any(c.startswith("--ServerApp.default_url") for c in cmd)
    # the path under JupyterLab's root (the repository) is the notebook that opens in a browser
    index = ROOT / "notebooks" / "00_index.ipynb"
    assert ROOT / ours.split("/lab/tree/", 1)[1] == Path(cmd[-1]) == index
    # a default URL of the user's own comes later, and so wins
    assert cmd.index(ours) < cmd.index("--LabApp.default_url=/lab/tree/README.md")
    assert course.lab_url_path(ROOT / "notebooks" / "05_quaternion_algebra.ipynb") == (
        "/lab/tree/notebooks/05_quaternion_algebra.ipynb"
    )


def test_test_runs_ruff_then_pytest_with_strict_nbval_on_everything(course):
    assert course.main(["test"]) == 0
    ruff, pytest_cmd = course.calls
    assert ruff[1:] == ["-m", "ruff", "check"]  # what pyproject.toml's [tool.ruff] include names
    assert "--nbval" in pytest_cmd and "--nbval-lax" not in pytest_cmd
    sanitize = Path(pytest_cmd[pytest_cmd.index("--nbval-sanitize-with") + 1])
    assert sanitize.is_file()
    assert {"tests", "rotlib"} <= set(pytest_cmd)
    assert {Path(c).name for c in pytest_cmd if c.endswith(".ipynb")} == NOTEBOOK_NAMES


def test_a_path_narrows_the_test_run_and_options_pass_through(course, monkeypatch):
    monkeypatch.chdir(ROOT / "tests")  # paths are relative to where the user stands
    course.main(["test", "test_sym.py", "-k", "slerp", "-x"])
    ruff, pytest_cmd = course.calls
    assert str(ROOT / "tests" / "test_sym.py") in pytest_cmd
    assert "tests" not in pytest_cmd and not any(c.endswith(".ipynb") for c in pytest_cmd)
    assert pytest_cmd[-3:] == ["-k", "slerp", "-x"]
    assert ruff[1:] == ["-m", "ruff", "check", str(ROOT / "tests" / "test_sym.py")]


def test_a_narrowed_run_lints_only_its_files_once_and_without_node_ids(course, monkeypatch):
    monkeypatch.chdir(ROOT)
    nb = "notebooks/07_interpolation.ipynb"
    course.main(["test", "tests/test_sym.py::test_x", nb, "tests/test_sym.py", "-x"])
    ruff, pytest_cmd = course.calls
    assert ruff[4:] == [str(ROOT / "tests" / "test_sym.py"), str(ROOT / nb)]
    assert str(ROOT / "tests" / "test_sym.py") + "::test_x" in pytest_cmd


def test_ruff_alone_lints_the_course_and_nothing_else():
    """`ruff check` without paths (what the full `test` runs) takes its files from pyproject.toml:
    every tracked Python file and notebook, none of .venv, build/ or the caches."""
    if shutil.which("ruff", path=str(Path(sys.executable).parent)) is None:
        pytest.skip("ruff is not installed in this environment")
    ruff = [sys.executable, "-m", "ruff", "check", "--show-files"]
    shown = subprocess.run(ruff, cwd=ROOT, capture_output=True, text=True, check=True).stdout
    files = {Path(line).resolve().relative_to(ROOT).as_posix() for line in shown.split()}
    assert {"course.py", "conftest.py", "pyproject.toml", "rotlib/quaternion.py"} <= files
    assert {f"notebooks/{n}" for n in NOTEBOOK_NAMES} <= files
    for folder in ("rotlib", "tests", "tools", "benchmarks"):
        assert any(f.startswith(folder + "/") for f in files), folder
    assert not [f for f in files if f.startswith((".venv/", "build/", "docs/", "."))]


def test_k_alone_filters_the_full_run(course):
    course.main(["test", "-k", "slerp"])
    pytest_cmd = course.calls[-1]
    assert "tests" in pytest_cmd and pytest_cmd[-2:] == ["-k", "slerp"]


# --- test --quick --------------------------------------------------------------------------------


def test_quick_runs_the_unit_tests_and_strict_nbval_without_the_slow_files(course):
    assert course.main(["test", "--quick"]) == 0
    ruff, pytest_cmd = course.calls
    assert ruff[1:] == ["-m", "ruff", "check"]  # ruff takes a second: all of it, as in `test`
    assert {"tests", "rotlib"} <= set(pytest_cmd) and "--nbval" in pytest_cmd
    assert "--nbval-lax" not in pytest_cmd
    assert {Path(c).name for c in pytest_cmd if c.endswith(".ipynb")} == NOTEBOOK_NAMES
    ignored = {c.removeprefix("--ignore=") for c in pytest_cmd if c.startswith("--ignore=")}
    assert ignored == {str(ROOT / path) for path in course.QUICK_SKIP}
    for name in ("browser", "site", "hub", "editions", "handouts", "release"):
        assert str(ROOT / "tests" / f"test_{name}.py") in ignored, name
    assert all(Path(path).is_file() for path in ignored)  # a renamed file would run again
    marker = pytest_cmd.index("-m", 3)  # after `python -m pytest`
    assert pytest_cmd[marker + 1] == f"not {course.QUICK_MARKER}" == "not slow"
    workers = pytest_cmd.index("-n")
    assert pytest_cmd[workers + 1 : workers + 5] == [
        "2",
        "--dist",
        "loadgroup",
        "--no-loadscope-reorder",
    ]


def test_the_full_run_runs_everything_on_the_workers(course):
    course.main(["test"])
    pytest_cmd = course.calls[-1]
    options = pytest_cmd[3:]  # after `python -m pytest`
    assert not [c for c in options if c.startswith("--ignore") or c == "-m"]
    assert options[options.index("-n") :][:5] == course.XDIST


def test_a_narrowed_run_is_one_process(course, monkeypatch):
    monkeypatch.chdir(ROOT)
    course.main(["test", "tests/test_sym.py"])
    assert "-n" not in course.calls[-1] and "--dist" not in course.calls[-1]


def test_quick_takes_paths_and_the_users_options_win(course, monkeypatch):
    monkeypatch.chdir(ROOT)
    course.main(["test", "--quick", "notebooks/05_quaternion_algebra.ipynb", "-m", "", "-n", "0"])
    ruff, pytest_cmd = course.calls
    assert ruff[4:] == [str(ROOT / "notebooks" / "05_quaternion_algebra.ipynb")]
    assert pytest_cmd[3:4] == [str(ROOT / "notebooks" / "05_quaternion_algebra.ipynb")]
    assert pytest_cmd[-4:] == ["-m", "", "-n", "0"]  # pytest keeps the last of each
    assert pytest_cmd.index("loadgroup") < len(pytest_cmd) - 4


def test_quick_is_named_in_the_help_and_the_readme(course, capsys):
    with pytest.raises(SystemExit):
        course.main(["test", "--help"])
    assert "--quick" in capsys.readouterr().out
    readme = (ROOT / "README.md").read_text()
    start = readme.index("## Start here")
    assert "python3 course.py test --quick" in readme[start : readme.index("\n## ", start + 1)]
    # the full run stays the README's test command, and CI's
    assert "python3 course.py test    # set up and run the whole test suite" in readme
    ci = [line.strip() for line in (ROOT / ".ci" / "run").read_text().splitlines()]
    assert "python3 course.py test" in ci and not [line for line in ci if "--quick" in line]


def test_quick_needs_xdist_and_its_marker_is_registered():
    course = _load_course()
    pyproject = _pyproject()
    test_extra = pyproject["project"]["optional-dependencies"]["test"]
    assert any(req.startswith("pytest-xdist") for req in test_extra)
    assert "xdist" in course.MODULES["test"]  # --here says so if it is missing
    markers = pyproject["tool"]["pytest"]["ini_options"]["markers"]
    assert any(m.startswith(course.QUICK_MARKER + ":") for m in markers)


def test_a_missing_test_path_is_a_one_line_error(course, capsys):
    assert course.main(["test", "tests/test_nothing_here.py"]) == 2
    err = capsys.readouterr().err
    assert err == "course.py test: no such test file or folder: tests/test_nothing_here.py\n"
    assert course.calls == []  # nothing installed or run


def test_refresh_runs_every_notebook_by_default(course):
    course.main(["refresh"])
    (cmd,) = course.calls
    assert Path(cmd[1]).is_file() and Path(cmd[1]).name == "refresh_notebooks.py"
    assert {Path(c).name for c in cmd[2:]} == NOTEBOOK_NAMES


def test_refresh_takes_paths_relative_to_where_the_user_stands(course, monkeypatch):
    monkeypatch.chdir(ROOT / "notebooks")
    course.main(["refresh", "01_rotation_matrix.ipynb"])
    (cmd,) = course.calls
    assert cmd[2:] == [str(ROOT / "notebooks" / "01_rotation_matrix.ipynb")]


@pytest.mark.parametrize(
    ("arg", "message"),
    [
        ("nonexistent.ipynb", "course.py refresh: no such notebook: nonexistent.ipynb\n"),
        (
            "README.md",
            f"course.py refresh: not a notebook (an .ipynb file): {ROOT / 'README.md'}\n",
        ),
    ],
)
def test_refresh_of_a_bad_path_is_a_one_line_error(course, monkeypatch, capsys, arg, message):
    monkeypatch.chdir(ROOT)
    assert course.main(["refresh", arg]) == 2
    assert capsys.readouterr().err == message
    assert course.calls == []


@pytest.mark.parametrize("command", ["lab", "test", "refresh", "bench", "export"])
def test_each_command_has_its_own_help_and_installs_nothing(course, capsys, command):
    with pytest.raises(SystemExit) as exit_:
        course.main([command, "--help"])
    assert exit_.value.code == 0
    out = capsys.readouterr().out
    assert out.startswith(f"usage: course.py {command}")
    assert course.calls == []


def test_no_arguments_shows_the_commands(course, capsys):
    assert course.main([]) == 0
    out = capsys.readouterr().out
    assert "required" not in out
    for command in ("lab", "test", "refresh", "bench", "export"):
        assert f"    {command} " in out


def test_bench_runs_the_benchmark_script(course):
    course.main(["bench", "--n", "10"])
    (cmd,) = course.calls
    assert Path(cmd[1]) == ROOT / "benchmarks" / "bench.py" and cmd[-2:] == ["--n", "10"]


# --- the registry of commands ----------------------------------------------------------------

PASS_THROUGH = {"lab", "test", "bench", "build", "release", "hub-link"}  # what README promises


def _pyproject() -> dict:
    import tomllib

    return tomllib.loads((ROOT / "pyproject.toml").read_text())


def test_each_command_is_registered_once_with_its_function_extras_and_pass_through():
    course = _load_course()
    top = course.parser()
    names = course.command_names(top)
    assert names == ["lab", "test", "refresh", "export", "build", "release", "hub-link", "bench"]
    extras = set(_pyproject()["project"]["optional-dependencies"])
    for name in names:
        args, _ = top.parse_known_args([name])
        assert args.func is getattr(course, "cmd_" + name.replace("-", "_")), name
        assert args.pass_through is (name in PASS_THROUGH), name
        needed = set(args.extras.split(",")) if args.extras else set()
        assert needed <= extras and needed <= set(course.MODULES), name  # and --here checks them
    for gone in ("COMMANDS", "PASS_THROUGH", "EXTRAS"):
        assert not hasattr(course, gone), f"{gone}: a second registry of commands"


def test_a_command_without_pass_through_refuses_unknown_arguments(course, capsys):
    with pytest.raises(SystemExit) as exit_:
        course.main(["refresh", "--port=1"])
    assert exit_.value.code == 2 and "unrecognized arguments: --port=1" in capsys.readouterr().err
    assert course.calls == []


def test_export_pdf_installs_the_pdf_extra_as_well(course, monkeypatch):
    seen = []
    monkeypatch.setattr(course, "setup", lambda extras: seen.append(extras) or Path("py"))
    monkeypatch.setattr(course.Path, "exists", lambda self: True)  # as if Chromium were there
    course.main(["export"])
    course.main(["export", "--pdf"])
    assert seen == ["course", "course,pdf"]


@pytest.mark.parametrize(
    ("argv", "guess"),
    [
        (["tests"], "did you mean 'test'?"),
        (["bulid", "--only", "student"], "did you mean 'build'?"),
        (["--here", "refesh"], "did you mean 'refresh' or 'release'?"),
        (["hub"], "did you mean 'hub-link'?"),
        (["xyzzy"], "no command 'xyzzy'. The commands"),
    ],
)
def test_a_mistyped_command_gets_one_line_with_the_closest_and_the_commands(
    course, capsys, argv, guess
):
    assert course.main(argv) == 2
    out, err = capsys.readouterr()
    assert out == "" and err.count("\n") == 1 and guess in err, err
    assert err.startswith(f"course.py: no command '{next(a for a in argv if a[0] != '-')}'")
    assert err.rstrip().endswith(
        "The commands: lab, test, refresh, export, build, release, hub-link, bench."
    )
    assert course.calls == []


def test_a_mistyped_command_from_the_shell_has_no_traceback():
    done = subprocess.run(
        [sys.executable, str(ROOT / "course.py"), "tests"], capture_output=True, text=True
    )
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.splitlines() == [
        "course.py: no command 'tests'; did you mean 'test'? The commands: lab, test, refresh, "
        "export, build, release, hub-link, bench."
    ]


def test_close_commands_are_all_named():
    course = _load_course()
    line = course.unknown_command("re", ["refresh", "release", "lab"])
    assert "did you mean 'refresh' or 'release'?" in line


# --- the interpreter and the virtual environment ---------------------------------------------


def test_an_old_python_is_refused_before_anything_is_installed():
    course = _load_course()
    with pytest.raises(
        course.CourseError, match=r"needs Python >= 3\.11, but this is Python 3\.10"
    ):
        course.check_python((3, 10, 12))
    course.check_python((3, 11, 0))
    course.check_python((3, 13, 1))


def _fake_venv(path: Path, version: str, ours: bool) -> Path:
    (path / "bin").mkdir(parents=True)
    (path / "bin" / "python").write_text("")
    (path / "pyvenv.cfg").write_text(f"home = /usr/bin\nversion = {version}\n")
    if ours:
        (path / ".installed-course-test").touch()
    return path


def test_a_venv_of_another_python_is_reported(tmp_path):
    course = _load_course()
    venv = _fake_venv(tmp_path / "venv", "3.10.14", ours=False)
    assert course.venv_version(venv) == (3, 10)
    assert "was made with Python 3.10" in course.venv_problem(venv)
    assert course.venv_problem(tmp_path / "none") is None


def test_someone_elses_broken_venv_is_left_alone_with_what_to_delete(tmp_path):
    course = _load_course()
    venv = _fake_venv(tmp_path / "venv", "3.10.14", ours=False)
    with pytest.raises(course.CourseError, match=r"left alone: delete it \(rm -rf .*venv\)"):
        course.ensure_venv(venv)
    assert venv.exists()


def test_a_broken_venv_that_course_py_made_is_rebuilt(tmp_path, monkeypatch):
    course = _load_course()
    venv = _fake_venv(tmp_path / "venv", "3.10.14", ours=True)
    stale = venv / "stale-file"
    stale.touch()
    made = []

    def fake_run(cmd, **kw):
        cmd = [str(c) for c in cmd]
        if cmd[1:3] == ["-m", "venv"]:
            made.append(cmd[3])
            _fake_venv(Path(cmd[3]), "{}.{}.0".format(*sys.version_info[:2]), ours=False)
        return 0

    monkeypatch.setattr(course, "run", fake_run)
    py = course.ensure_venv(venv)
    assert made == [str(venv)] and not stale.exists()
    assert py == venv / "bin" / "python" and (venv / course.MARKER).exists()


# --- Ctrl-C on `lab` ---------------------------------------------------------------------------


def _interrupt_group(proc: subprocess.Popen, ready: Path, timeout: float = 60.0) -> None:
    deadline = time.monotonic() + timeout
    while not ready.exists():
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline, "the server did not start"
        time.sleep(0.1)
    os.killpg(proc.pid, signal.SIGINT)  # what the terminal does on Ctrl-C: the whole group


@pytest.mark.skipif(os.name == "nt", reason="process groups and SIGINT are POSIX")
def test_ctrl_c_waits_for_the_server_to_clean_up_and_exits_quietly(tmp_path):
    ready, cleaned = tmp_path / "ready", tmp_path / "cleaned"
    server = tmp_path / "server.py"
    server.write_text(
        textwrap.dedent(
            f"""
            import pathlib, signal, sys, time
            def stop(*_):
                time.sleep(0.5)  # a clean shutdown takes a moment
                pathlib.Path({str(cleaned)!r}).touch()
                sys.exit(0)
            signal.signal(signal.SIGTERM, stop)  # what course.py sends on Ctrl-C
            signal.signal(signal.SIGINT, signal.SIG_IGN)  # its own session: no terminal Ctrl-C
            pathlib.Path({str(ready)!r}).touch()
            while True:
                time.sleep(0.1)
            """
        )
    )
    wrapper = f"import sys; sys.path.insert(0, {str(ROOT)!r}); import course; "
    wrapper += f"sys.exit(course.serve([sys.executable, {str(server)!r}]))"
    proc = subprocess.Popen(
        [sys.executable, "-c", wrapper],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )
    try:
        _interrupt_group(proc, ready)
        out, err = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == 0
    assert cleaned.exists(), "course.py did not wait for the server's own shutdown"
    assert "Traceback" not in err and "KeyboardInterrupt" not in err
    assert "JupyterLab stopped" in out


def _stop_lab(proc: subprocess.Popen, runtime: Path) -> None:
    """Ctrl-C to the group of a course.serve wrapper (it stops its server); if that does not
    work, kill the server (its own session: the pid in its runtime file) and the wrapper."""
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGINT)
        try:
            proc.wait(timeout=60)
        except subprocess.TimeoutExpired:
            pass
    for info in runtime.glob("jpserver-*.json"):  # left only by a server still running
        try:
            os.kill(json.loads(info.read_text())["pid"], signal.SIGKILL)
        except (ProcessLookupError, ValueError, KeyError):
            pass
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()


@pytest.mark.slow  # starts JupyterLab (about 10 s): not in `test --quick`
@pytest.mark.skipif(os.name == "nt", reason="process groups and SIGINT are POSIX")
@pytest.mark.skipif(
    shutil.which("jupyter", path=str(Path(sys.executable).parent)) is None,
    reason="JupyterLab is not installed in this environment",
)
def test_real_lab_prints_the_url_of_the_index_and_ctrl_c_leaves_no_runtime_files(course, tmp_path):
    """`course.py lab --no-browser` as it runs JupyterLab (set-up skipped): the URL it prints
    serves 00_index.ipynb, and Ctrl-C stops the server with its runtime files removed."""
    course.main(["lab", "--no-browser", "--port=0"])  # port 0: a free port, printed in the URL
    (cmd,) = course.calls
    cmd[0] = sys.executable
    runtime = tmp_path / "runtime"
    env = dict(os.environ, JUPYTER_RUNTIME_DIR=str(runtime), JUPYTER_CONFIG_DIR=str(tmp_path / "c"))
    wrapper = f"import sys; sys.path.insert(0, {str(ROOT)!r}); import course; "
    wrapper += f"sys.exit(course.serve({cmd!r}))"
    proc = subprocess.Popen(
        [sys.executable, "-c", wrapper],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,  # Jupyter logs the URL on stderr
        text=True,
        env=env,
        start_new_session=True,
    )
    lines: list[str] = []
    reader = threading.Thread(target=lambda: lines.extend(proc.stdout), daemon=True)
    reader.start()
    try:
        deadline = time.monotonic() + 90
        while not (urls := [w for line in lines for w in line.split() if "?token=" in w]):
            assert proc.poll() is None, "".join(lines)
            assert time.monotonic() < deadline, "JupyterLab printed no URL:\n" + "".join(lines)
            time.sleep(0.2)
        url = urls[-1]
        with urllib.request.urlopen(url, timeout=30) as page:
            status, html = page.status, page.read().decode()
        started = list(runtime.glob("jpserver-*.json"))
    finally:
        _stop_lab(proc, runtime)
        reader.join(timeout=10)
        if not reader.is_alive():
            proc.stdout.close()
    assert url.split("/")[2].rsplit(":", 1)[0] in ("127.0.0.1", "localhost")
    assert "/lab/tree/notebooks/00_index.ipynb?token=" in url, url  # not /lab?token=: Launcher
    assert status == 200 and '"treePath": "notebooks/00_index.ipynb"' in html
    assert started
    out = "".join(lines)
    assert proc.returncode == 0
    assert "Traceback" not in out and "Shut down this Jupyter server" not in out
    assert list(runtime.glob("jpserver-*")) == []


# --- the active environment (conda) -------------------------------------------------------------


def test_here_uses_the_running_python_when_it_has_everything(monkeypatch):
    course = _load_course()
    monkeypatch.setattr(course, "ensure_venv", lambda: pytest.fail("--here must not make a venv"))
    course.use_active_env = True
    assert course.setup("course,test") == Path(sys.executable)  # this test runs in such an env


def test_here_names_what_the_active_environment_lacks(monkeypatch):
    course = _load_course()
    monkeypatch.setitem(course.MODULES, "test", ["pytest", "no_such_module_for_the_course"])
    with pytest.raises(course.CourseError, match="lacks no_such_module_for_the_course"):
        course.check_active_env("test")


def test_here_is_a_flag_before_the_command(course):
    course.main(["--here", "test", "-x"])
    assert course.use_active_env is True and course.calls[-1][-1] == "-x"
    course.main(["test"])
    assert course.use_active_env is False


@pytest.mark.parametrize(
    "argv",
    [
        ["lab", "--here"],
        ["lab", "--port", "8899", "--here", "--no-browser"],
        ["--here", "lab", "--here"],
        ["test", "-x", "--here"],
        ["refresh", "--here"],
        ["bench", "--here", "--n", "10"],
    ],
)
def test_here_after_the_command_means_the_same_and_is_not_passed_on(course, argv):
    assert course.main(argv) == 0
    assert course.use_active_env is True
    assert course.calls and not any("--here" in cmd for cmd in course.calls)
    if argv[0] == "lab":
        assert "--no-browser" in course.calls[0] or "--no-browser" not in argv


def test_here_before_the_command_is_kept_when_none_follows(course):
    course.main(["--here", "lab", "--no-browser"])
    assert course.use_active_env is True
    course.main(["lab", "--no-browser"])
    assert course.use_active_env is False


def test_here_after_the_command_is_in_its_help(course, capsys):
    with pytest.raises(SystemExit):
        course.main(["lab", "--help"])
    assert "--here" in capsys.readouterr().out


def test_here_after_the_command_checks_the_active_environment(monkeypatch, capsys):
    course = _load_course()
    monkeypatch.setitem(course.MODULES, "course", ["no_such_module_for_the_course"])
    monkeypatch.setattr(course, "ensure_venv", lambda: pytest.fail("--here must not make a venv"))
    assert course.main(["lab", "--here"]) == 2
    assert "--here: the active environment" in capsys.readouterr().err


# --- export -----------------------------------------------------------------------------------


def test_export_writes_every_notebook_into_build_export(course):
    assert course.main(["export"]) == 0
    (cmd,) = course.calls
    assert Path(cmd[1]) == ROOT / "tools" / "export_notebooks.py" and Path(cmd[1]).is_file()
    assert cmd[cmd.index("--out") + 1] == str(ROOT / "build" / "export")
    assert not any(c.endswith(".ipynb") for c in cmd)  # the tool's default: every notebook


def test_export_takes_notebooks_and_out_relative_to_where_the_user_stands(
    course, monkeypatch, tmp_path
):
    monkeypatch.chdir(ROOT / "notebooks")
    course.main(["export", "05_quaternion_algebra.ipynb", "--out", "../build/x"])
    (cmd,) = course.calls
    assert cmd[cmd.index("--out") + 1] == str(ROOT / "build" / "x")
    assert cmd[-1] == str(ROOT / "notebooks" / "05_quaternion_algebra.ipynb")


def test_export_of_a_bad_path_is_a_one_line_error(course, monkeypatch, capsys):
    monkeypatch.chdir(ROOT)
    assert course.main(["export", "README.md"]) == 2
    assert capsys.readouterr().err == (
        f"course.py export: not a notebook (an .ipynb file): {ROOT / 'README.md'}\n"
    )
    assert course.calls == []


def test_export_has_its_own_help(course, capsys):
    with pytest.raises(SystemExit) as exit_:
        course.main(["export", "--help"])
    assert exit_.value.code == 0
    out = capsys.readouterr().out
    assert out.startswith("usage: course.py export") and "build/export" in out
    assert course.calls == []


def test_the_export_folder_is_ignored_by_git():
    if not (ROOT / ".git").exists():
        pytest.skip("not a git checkout")
    for path in ("build/export/index.html", "build/npm-cache/reveal.js-4.0.2.tgz"):
        assert subprocess.call(["git", "check-ignore", "-q", path], cwd=ROOT) == 0, path


def test_export_tool_points_nbconvert_at_local_copies_only():
    spec = importlib.util.spec_from_file_location("export", ROOT / "tools" / "export_notebooks.py")
    export = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(export)
    slides, page = export.exporters()
    for exporter in (slides, page):
        for url in (exporter.mathjax_url, exporter.require_js_url, exporter.jquery_url):
            assert url.startswith("assets/"), url
    assert slides.reveal_url_prefix == "assets/reveal.js"
    assert page.mathjax_url == "assets/mathjax/tex-chtml.js"
    # MathJax 3 from the copy, in place of the templates' MathJax 2 block, for page and deck
    for template in export.TEMPLATES.values():
        assert export.MATHJAX_BLOCK in template and "MathJax.Hub.Config" not in template
    # the network-URL scan catches what would load, not what merely mentions a URL
    assert export.network_urls('<script src="https://cdn.example/x.js"></script>')
    assert export.network_urls("@import url(//fonts.example/css);")
    assert export.network_urls("import mermaid from 'https://cdn.example/m.mjs'")
    assert not export.network_urls("// see https://github.com/hakimel/reveal.js#configuration")
    assert not export.network_urls('<script src="assets/require.js"></script>')


def test_export_links_notebooks_to_their_exported_files():
    spec = importlib.util.spec_from_file_location("export", ROOT / "tools" / "export_notebooks.py")
    export = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(export)
    body = '<a href="05_q.ipynb#Slerp">x</a> <a href="other.ipynb">y</a>'
    assert export.link_exports(body, {"05_q.ipynb"}, ".slides.html") == (
        '<a href="05_q.slides.html#Slerp">x</a> <a href="other.ipynb">y</a>'
    )


def test_hub_link_prints_the_link_and_installs_nothing(course, capsys):
    repo = "https://github.com/jane/rotations-course"
    assert course.main(["hub-link", "https://hub.example.edu/", "--repo", repo]) == 0
    link = capsys.readouterr().out.strip()
    assert link.startswith("https://hub.example.edu/hub/user-redirect/git-pull?repo=")
    assert "urlpath=lab%2Ftree%2Frotations-course%2Fnotebooks%2F00_index.ipynb" in link
    assert course.calls == []  # no set-up, no subprocess


def test_hub_link_of_a_bad_url_is_a_one_line_error(course, capsys):
    assert course.main(["hub-link", "ftp://hub.example.edu", "--repo", "https://x.org/a/b"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("course.py hub-link: ")


def test_build_runs_the_editions_tool_with_its_arguments(course, monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)  # --out is relative to where the user stands: no cwd is forced
    assert course.main(["build", "--only", "student", "--out", "out"]) == 0
    (cmd,) = course.calls
    assert Path(cmd[1]) == ROOT / "tools" / "editions.py" and Path(cmd[1]).is_file()
    assert cmd[2:] == ["--only", "student", "--out", "out"]


def test_build_help_is_the_editions_tools_own_and_installs_nothing(course, capsys):
    with pytest.raises(SystemExit) as done:
        course.main(["build", "--help"])
    assert done.value.code == 0
    out = capsys.readouterr().out
    assert out.startswith("usage: course.py build") and "--only" in out and "--repo" in out
    assert course.calls == []


def test_release_calls_the_release_tool_and_installs_nothing(course, monkeypatch):
    seen = []
    fake = type("Release", (), {"main": staticmethod(lambda argv: seen.append(argv) or 0)})
    monkeypatch.setattr(course, "_tool", lambda name: fake if name == "release" else None)
    assert course.main(["release", "--branch", "student-2027"]) == 0
    assert seen == [["--branch", "student-2027"]] and course.calls == []
