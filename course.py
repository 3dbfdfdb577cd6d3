#!/usr/bin/env python3
"""The course's one entry point: set up, open, test, refresh, benchmark, export.

    python3 course.py lab        # set up (once) and open the course in JupyterLab
    python3 course.py test       # set up (once) and run the whole test suite
    python3 course.py refresh    # re-execute every notebook in place (after changing rotlib)
    python3 course.py bench      # the benchmark against scipy and numpy-quaternion
    python3 course.py build      # the editions: student workbook, course website, instructor's
    python3 course.py release    # commit the student workbook to the branch `student` (no push)
    python3 course.py export     # every notebook as an offline slide deck and page (build/export)
    python3 course.py hub-link   # the nbgitpuller link that hands the course out on a JupyterHub

`python3 course.py COMMAND --help` explains each command. Set-up makes a virtual environment in
``.venv`` next to this file and installs the package with the extras the command needs
(``pip install -e .[course,test]``, from pyproject.toml). It needs only a Python >= 3.11 with
venv; nothing is installed outside ``.venv``. Set ``ROTLIB_VENV`` to use another location, or
give ``--here`` (``python course.py --here test``) to use the active environment as it is (a conda
environment made from environment.yml): then nothing is installed at all.

Each command is one `command(...)` call in `parser()`: its name, help and options, the function
that runs it (`cmd_*`), the extras of pyproject.toml its set-up installs, and whether arguments
it does not know go on to the tool it runs (JupyterLab, pytest, the benchmark, tools/).
"""

from __future__ import annotations

import argparse
import difflib
import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent
VENV = Path(os.environ.get("ROTLIB_VENV", ROOT / ".venv"))
NOTEBOOKS = ROOT / "notebooks"
INDEX = NOTEBOOKS / "00_index.ipynb"  # what `lab` opens
EXPORT_DIR = ROOT / "build" / "export"
PYTHON_MIN = (3, 11)
MARKER = ".made-by-course-py"  # in a venv that course.py made, and so may rebuild
SHUTDOWN_WAIT_S = 30.0
# `test --quick` (the unit tests, doctests and strict nbval, in about 80 s on 2 cores) leaves
# out these files, which start a browser or a hub, build the editions or run a tool end to end
# (the full `test` and CI run them), and the tests marked QUICK_MARKER (pyproject.toml has it)
QUICK_SKIP = {
    "tests/test_browser.py": "Chromium through JupyterLab: every notebook, slideshow and export",
    "tests/test_site.py": "builds the course website and runs axe-core on it in Chromium",
    "tests/test_hub.py": "a JupyterHub with students on it",
    "tests/test_editions.py": "builds the three editions",
    "tests/test_handouts.py": "prints handouts with Chromium",
    "tests/test_release.py": "builds the student edition into clones of the repository",
    "tests/test_refresh.py": "re-executes notebooks with tools/refresh_notebooks.py",
    "tests/test_benchmark_smoke.py": "runs the benchmark script",
}
QUICK_MARKER = "slow"
# the whole suite and --quick run on pytest-xdist processes, in units (tests/_shared.py: a test
# file, or a notebook, whole on one worker; the longest first); a narrowed run is one process
WORKERS = 2
XDIST = ["-n", str(WORKERS), "--dist", "loadgroup", "--no-loadscope-reorder"]
# what each extra must make importable, for --here (the active environment is used as it is)
MODULES = {
    "course": ["jupyterlab", "jupyterlab_rise", "ipywidgets", "ipykernel"],
    "test": ["pytest", "nbval", "hypothesis", "scipy", "ruff", "nbclient", "pypdf", "xdist"],
    "bench": ["scipy", "quaternion"],
    "site": ["sphinx", "myst_nb", "sphinx_book_theme"],
    "pdf": ["playwright"],
}
use_active_env = False  # set by --here


class CourseError(Exception):
    """A problem the user can fix, reported as one line (no traceback)."""


def venv_python(venv: Path = VENV) -> Path:
    sub = "Scripts/python.exe" if os.name == "nt" else "bin/python"
    return venv / sub


def run(cmd: list[str], **kw) -> int:
    print("+", " ".join(str(c) for c in cmd), flush=True)
    return subprocess.call([str(c) for c in cmd], **kw)


# --- set-up -----------------------------------------------------------------------------------


def check_python(version: tuple[int, ...] = tuple(sys.version_info)) -> None:
    """Refuse, in one line, a Python older than the course needs (before installing anything)."""
    if tuple(version[:2]) < PYTHON_MIN:
        need = ".".join(map(str, PYTHON_MIN))
        have = ".".join(map(str, version[:3]))
        raise CourseError(
            f"the course needs Python >= {need}, but this is Python {have} ({sys.executable}); "
            f"run course.py with a newer one, e.g. `python{need} course.py ...`"
        )


def venv_version(venv: Path = VENV) -> tuple[int, int] | None:
    """The (major, minor) Python version a venv was made with, from its pyvenv.cfg."""
    cfg = venv / "pyvenv.cfg"
    if not cfg.is_file():
        return None
    for line in cfg.read_text(errors="replace").splitlines():
        key, _, value = line.partition("=")
        if key.strip() in ("version", "version_info"):
            parts = value.strip().split(".")
            try:
                return int(parts[0]), int(parts[1])
            except (IndexError, ValueError):
                return None
    return None


def venv_problem(venv: Path = VENV) -> str | None:
    """Why an existing venv cannot be used (None if it can, or if there is none yet)."""
    if not venv.exists():
        return None
    py = venv_python(venv)
    if not py.exists():
        return f"{venv} has no {py.relative_to(venv)}"
    made_with = venv_version(venv)
    if made_with != tuple(sys.version_info[:2]):
        found = "an unknown Python" if made_with is None else "Python {}.{}".format(*made_with)
        this = "{}.{}".format(*sys.version_info[:2])
        return f"{venv} was made with {found}, this is Python {this}"
    has_pip = subprocess.call(
        [str(py), "-m", "pip", "--version"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
    )
    if has_pip != 0:
        return f"{venv} has no pip"
    return None


def made_by_course(venv: Path = VENV) -> bool:
    """Whether course.py made this venv (its marker or its install stamps are in it)."""
    return (venv / MARKER).exists() or any(venv.glob(".installed-*"))


def ensure_venv(venv: Path = VENV) -> Path:
    """A working venv for this Python: made if missing, rebuilt if course.py made it and it is
    broken or from another Python, refused (saying what to delete) if someone else made it."""
    check_python()
    problem = venv_problem(venv)
    if problem is not None:
        if not made_by_course(venv):
            raise CourseError(
                f"{problem}. It was not made by course.py, so it is left alone: delete it "
                f"(rm -rf {venv}) or point ROTLIB_VENV at another folder, and run again."
            )
        print(f"course.py: {problem}; rebuilding it.", flush=True)
        shutil.rmtree(venv)
    py = venv_python(venv)
    if not py.exists():
        if run([sys.executable, "-m", "venv", venv]) != 0:
            raise CourseError(
                "could not create the virtual environment: is Python's venv module installed? "
                "(Debian/Ubuntu: apt install python3-venv)"
            )
        (venv / MARKER).touch()
        if run([py, "-m", "pip", "--version"], stdout=subprocess.DEVNULL) != 0:
            raise CourseError(
                f"the new virtual environment {venv} has no pip (Debian/Ubuntu: apt install "
                "python3-venv, then delete the folder and run again)"
            )
        run([py, "-m", "pip", "install", "--quiet", "--upgrade", "pip"])
    return py


def check_active_env(extras: str) -> Path:
    """With --here: the running Python, if it has rotlib (from this checkout) and the extras."""
    import importlib.util

    needed = ["numpy", "sympy", "matplotlib"]
    for extra in extras.split(","):
        needed += MODULES[extra]
    missing = [m for m in needed if importlib.util.find_spec(m) is None]
    if missing:
        raise CourseError(
            f"--here: the active environment ({sys.prefix}) lacks {', '.join(missing)}; "
            "create it from environment.yml (conda env create -f environment.yml) or drop --here"
        )
    spec = importlib.util.find_spec("rotlib")
    if spec is None or Path(spec.origin).resolve().parent.parent != ROOT:
        raise CourseError(
            f"--here: the active environment does not use rotlib from {ROOT}; "
            f"run `python -m pip install -e {ROOT}` in it (environment.yml does this)"
        )
    return Path(sys.executable)


def setup(extras: str) -> Path:
    """Make .venv if needed and install the package with `extras` (idempotent, quick if done)."""
    if use_active_env:
        return check_active_env(extras)
    py = ensure_venv()
    stamp = VENV / f".installed-{extras.replace(',', '-')}"
    pyproject = ROOT / "pyproject.toml"
    if not stamp.exists() or stamp.stat().st_mtime < pyproject.stat().st_mtime:
        install = [py, "-m", "pip", "install", "--quiet", "--disable-pip-version-check"]
        code = run([*install, "-e", f"{ROOT}[{extras}]"], env=_quiet_build_env())
        if code != 0:
            raise CourseError(f"pip install failed (exit {code}); the lines above say why")
        stamp.touch()
    return py


def _quiet_build_env() -> dict[str, str]:
    # setuptools warns at length ("Editable installation ... folders in your working directory
    # with the same name as your package ... may take precedence"): here the folder *is* the
    # package, so for a newcomer that is noise. Filtered by its message, so no category needs
    # importing (an unimportable category would itself warn in every Python that pip starts).
    env = dict(os.environ)
    quiet = "ignore:Editable installation"
    env["PYTHONWARNINGS"] = ",".join(filter(None, [env.get("PYTHONWARNINGS"), quiet]))
    return env


# --- arguments --------------------------------------------------------------------------------


def user_path(arg: str, what: str) -> Path:
    """An argument naming a file, relative to where the user stands; one-line error if missing."""
    path = Path(arg).expanduser()
    path = path if path.is_absolute() else Path.cwd() / path
    if not path.exists():
        raise CourseError(f"no such {what}: {arg}")
    return path.resolve()


def _looks_like_path(arg: str) -> bool:
    if not arg or arg.startswith("-"):  # "" is an option's value (-m ""), not the current folder
        return False
    head = arg.split("::", 1)[0]
    return "/" in head or head.endswith((".py", ".ipynb")) or Path(head).exists()


def pytest_targets(extra: list[str]) -> tuple[list[str], list[str]]:
    """Split `course.py test` arguments into test paths (resolved) and other pytest options."""
    paths, options = [], []
    for arg in extra:
        if _looks_like_path(arg):
            head, sep, node = arg.partition("::")
            paths.append(str(user_path(head, "test file or folder")) + sep + node)
        else:
            options.append(arg)
    return paths, options


# --- commands ---------------------------------------------------------------------------------


def serve(cmd: list[str]) -> int:
    """Run a server in the foreground until it exits; on Ctrl-C stop it cleanly and quietly.

    The server runs in a session of its own, so the terminal's Ctrl-C reaches only course.py,
    which then sends the server SIGTERM: Jupyter's clean shutdown (kernels stopped, its runtime
    files removed), without its "Shut down this Jupyter server (y/[n])?" prompt and without a
    traceback. A server that is still running after SHUTDOWN_WAIT_S seconds is killed.
    """
    print("+", " ".join(str(c) for c in cmd), flush=True)
    proc = subprocess.Popen([str(c) for c in cmd], start_new_session=os.name != "nt")
    try:
        return proc.wait()
    except KeyboardInterrupt:
        print("\ncourse.py: stopping JupyterLab ...", flush=True)
    for sig in (signal.SIGTERM, signal.SIGKILL if os.name != "nt" else signal.SIGTERM):
        proc.send_signal(sig)
        try:
            proc.wait(timeout=SHUTDOWN_WAIT_S)
            break
        except subprocess.TimeoutExpired:
            continue
        except KeyboardInterrupt:  # a second Ctrl-C: do not wait any longer
            continue
    print("course.py: JupyterLab stopped.")
    return 0


def lab_url_path(notebook: Path = INDEX) -> str:
    """The JupyterLab path that opens `notebook` (a file under ROOT): /lab/tree/notebooks/...

    Given to JupyterLab as its default URL, so that the URL it prints (the one to open by hand
    after --no-browser) and the redirect from / open the notebook instead of the Launcher."""
    return "/lab/tree/" + notebook.relative_to(ROOT).as_posix()


def cmd_lab(args: argparse.Namespace) -> int:
    py = setup(args.extras)
    # Jupyter refuses to start as root unless told (containers, CI boxes); a student is not root
    as_root = ["--allow-root"] if hasattr(os, "geteuid") and os.geteuid() == 0 else []
    return serve(
        [
            py,
            "-m",
            "jupyter",
            "lab",
            "--notebook-dir",
            ROOT,
            # LabApp's, not ServerApp's: JupyterLab sets the server's default_url from its own
            f"--LabApp.default_url={lab_url_path()}",
            *as_root,
            *args.extra,
            INDEX,  # what the browser opens when JupyterLab starts one
        ]
    )


def lint_targets(paths: list[str]) -> list[str]:
    """What ruff checks before pytest runs `paths` (resolved, maybe with ::node ids): the files
    and folders themselves, or, for the whole suite, nothing, so that ruff lints the paths
    pyproject.toml's [tool.ruff] include names."""
    return list(dict.fromkeys(p.split("::", 1)[0] for p in paths))


def pytest_command(args: argparse.Namespace, paths: list[str], options: list[str]) -> list[str]:
    """pytest's arguments for `course.py test`: the paths (the whole suite if none), strict
    nbval, the workers (not for a narrowed run), and for --quick the skips."""
    targets = paths or ["tests", "rotlib", *map(str, sorted(NOTEBOOKS.glob("*.ipynb")))]
    nbval = ["--nbval", "--nbval-sanitize-with", str(ROOT / "tools" / "nbval_sanitize.cfg")]
    # nbval's cells share their notebook's kernel: a notebook is one unit (tests/_shared.py)
    workers = XDIST if args.quick or not paths else []
    quick = []
    if args.quick:
        # --ignore only narrows a folder it is under: a file named on the command line still runs
        quick += [f"--ignore={ROOT / path}" for path in QUICK_SKIP]
        quick += ["-m", f"not {QUICK_MARKER}"]
    # the user's options last: theirs win (pytest keeps the last -m, -n)
    return [*targets, *nbval, *workers, *quick, "--durations=15", *options]


def cmd_test(args: argparse.Namespace) -> int:
    paths, options = pytest_targets(args.extra)
    py = setup(args.extras)
    code = run([py, "-m", "ruff", "check", *lint_targets(paths)], cwd=ROOT)
    if code != 0:
        print("ruff found problems (above); fix them or run `ruff check --fix`.")
        return code
    return run([py, "-m", "pytest", *pytest_command(args, paths, options)], cwd=ROOT)


def cmd_refresh(args: argparse.Namespace) -> int:
    targets = [user_path(a, "notebook") for a in args.notebooks]
    for t in targets:
        if t.suffix != ".ipynb" or not t.is_file():
            raise CourseError(f"not a notebook (an .ipynb file): {t}")
    py = setup(args.extras)
    targets = targets or sorted(NOTEBOOKS.glob("*.ipynb"))
    return run([py, ROOT / "tools" / "refresh_notebooks.py", *targets], cwd=ROOT)


def cmd_export(args: argparse.Namespace) -> int:
    targets = [user_path(a, "notebook") for a in args.notebooks]
    for t in targets:
        if t.suffix != ".ipynb" or not t.is_file():
            raise CourseError(f"not a notebook (an .ipynb file): {t}")
    out = Path(args.out).expanduser() if args.out else EXPORT_DIR
    out = out if out.is_absolute() else Path.cwd() / out
    if args.pdf and not Path("/usr/bin/chromium").exists():
        raise CourseError(
            "export --pdf prints with Chromium: install it (`sudo apt-get install chromium`) "
            "and run the command again"
        )
    py = setup(args.extras + (",pdf" if args.pdf else ""))
    tool = ROOT / "tools" / "export_notebooks.py"
    code = run([py, tool, "--out", out.resolve(), *targets], cwd=ROOT)
    if code or not args.pdf:
        return code
    handouts = ROOT / "tools" / "handouts.py"
    return run([py, handouts, "--out", (out / "handouts").resolve(), *targets], cwd=ROOT)


def _tool(name: str):
    """A module of tools/, loaded from its file (for the tools that need the standard library
    only, and so no set-up)."""
    import importlib.util

    sys.path.insert(0, str(ROOT / "tools"))  # the tools import each other
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module  # before it runs: dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


def cmd_hub_link(args: argparse.Namespace) -> int:
    """No set-up needed: tools/hub_link.py uses the standard library only."""
    return _tool("hub_link").main(args.extra)


def cmd_release(args: argparse.Namespace) -> int:
    """No set-up needed: the student edition and git are all it takes."""
    return _tool("release").main(args.extra)


def cmd_build(args: argparse.Namespace) -> int:
    if {"-h", "--help"} & set(args.extra):  # the tool's own help, before any set-up
        return _tool("editions").main(args.extra)
    py = setup(args.extras)
    # no cwd: --out is relative to where the user stands
    return run([py, ROOT / "tools" / "editions.py", *args.extra])


def cmd_bench(args: argparse.Namespace) -> int:
    py = setup(args.extras)
    return run([py, ROOT / "benchmarks" / "bench.py", *args.extra], cwd=ROOT)


HERE_HELP = (
    "use the active Python environment (e.g. conda, from environment.yml) instead of .venv; "
    "nothing is installed (before or after the command)"
)


def command(
    sub: argparse._SubParsersAction,
    name: str,
    func,
    *,
    extras: str | None = None,
    pass_through: bool = False,
    **parser_kw,
) -> argparse.ArgumentParser:
    """Register one command: its parser (`parser_kw` go to add_parser), the function that runs
    it, the pyproject extras its set-up installs (None: no set-up), and whether the arguments it
    does not know go on to the tool it runs. The one place where a command is described."""
    cmd = sub.add_parser(name, **parser_kw)
    # after the command too (`course.py lab --here`); SUPPRESS keeps a --here given before it
    cmd.add_argument("--here", action="store_true", default=argparse.SUPPRESS, help=HERE_HELP)
    cmd.set_defaults(func=func, extras=extras, pass_through=pass_through)
    return cmd


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(
        prog="course.py",
        description=__doc__.split("\n\n")[0] + "\n\n" + __doc__.split("\n\n")[1],
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    top.add_argument("--here", action="store_true", help=HERE_HELP)
    sub = top.add_subparsers(dest="command", metavar="COMMAND")
    command(
        sub,
        "lab",
        cmd_lab,
        extras="course",
        pass_through=True,
        help="set up (once) and open the course in JupyterLab",
        description="Set up .venv (once) and open notebooks/00_index.ipynb in JupyterLab, with the "
        "repository as the file browser's root; the URL it prints opens the same notebook. "
        "Ctrl-C stops the server cleanly. Other arguments go to `jupyter lab` (e.g. --port 8899 "
        "--no-browser).",
    )
    test = command(
        sub,
        "test",
        cmd_test,
        extras="course,site,test",
        pass_through=True,
        help="set up (once) and run the whole test suite",
        description="Set up .venv (once), run ruff, then pytest on tests/, rotlib's doctests and "
        "every notebook under strict nbval. Paths narrow the run, and what ruff checks (relative "
        "to where you stand: `course.py test tests/test_sym.py`, `course.py test "
        "notebooks/05_quaternion_algebra.ipynb`); other arguments go to pytest (e.g. -k slerp, "
        "-x).",
    )
    test.add_argument(
        "--quick",
        action="store_true",
        help=f"the unit tests, doctests and strict nbval of the notebooks on {WORKERS} "
        "processes, without the browser, hub, website, editions, handouts, release, refresh and "
        f"benchmark tests and those marked {QUICK_MARKER!r}: about 80 s instead of 9 min, for "
        "a student or author who changed a notebook or rotlib",
    )
    refresh = command(
        sub,
        "refresh",
        cmd_refresh,
        extras="course,test",
        help="re-execute notebooks in place on a fresh kernel",
        description="Re-execute notebooks in place, top to bottom on a fresh kernel, as strict "
        "nbval will check them (all of notebooks/ if none is named). Review `git diff` afterwards.",
    )
    refresh.add_argument("notebooks", nargs="*", metavar="NOTEBOOK", help="paths of .ipynb files")
    export = command(
        sub,
        "export",
        cmd_export,
        extras="course",  # and pdf, with --pdf
        help="export every notebook as an offline reveal.js deck and HTML page",
        description="Write every notebook (or the ones named) as a reveal.js slide deck "
        "(NN_name.slides.html) and an HTML page (NN_name.html) into build/export/, with "
        "everything they load copied next to them (MathJax, reveal.js, require.js, jQuery, the "
        "slide theme): open build/export/index.html from disk, no internet needed. The first "
        "export fetches reveal.js, require.js and jQuery with npm into build/npm-cache/.",
    )
    export.add_argument("notebooks", nargs="*", metavar="NOTEBOOK", help="paths of .ipynb files")
    export.add_argument("--out", metavar="DIR", help="output folder (default: build/export)")
    export.add_argument(
        "--pdf",
        action="store_true",
        help="also print the handouts into DIR/handouts/ with Chromium: each student deck (one "
        "slide per page) and page, and the instructor's deck with its speaker notes",
    )
    command(
        sub,
        "build",
        cmd_build,
        extras="course,site",
        pass_through=True,
        help="build the editions: student workbook, course website, instructor's edition",
        add_help=False,  # tools/editions.py has its own --help, with prog "course.py build"
    )
    command(
        sub,
        "release",
        cmd_release,
        pass_through=True,
        help="commit the student edition to a branch of this repository (never pushes)",
        add_help=False,  # tools/release.py has its own --help, with prog "course.py release"
    )
    command(
        sub,
        "hub-link",
        cmd_hub_link,
        pass_through=True,
        help="print the nbgitpuller link that hands the course out on a JupyterHub",
        add_help=False,  # tools/hub_link.py has its own --help, with prog "course.py hub-link"
    )
    command(
        sub,
        "bench",
        cmd_bench,
        extras="bench",
        pass_through=True,
        help="benchmark rotlib against scipy and numpy-quaternion",
        description="Run benchmarks/bench.py (N = 10^6 by default). Its options: --n N, "
        "--repeat R, --steps S, --only NAME, --out FILE.md.",
    )
    return top


def command_names(top: argparse.ArgumentParser) -> list[str]:
    """The names of the commands registered on `top`, in the order of its help."""
    for action in top._actions:
        if isinstance(action, argparse._SubParsersAction):
            return list(action.choices)
    return []


def unknown_command(word: str, names: list[str]) -> str:
    """The one line for a mistyped command: the closest names (difflib, or a name it begins)
    and every command."""
    close = [n for n in names if word and n.startswith(word)]
    close += [n for n in difflib.get_close_matches(word, names, n=3, cutoff=0.6) if n not in close]
    guess = " or ".join(f"'{n}'" for n in close)
    hint = f"; did you mean {guess}?" if close else "."
    return f"course.py: no command '{word}'{hint} The commands: {', '.join(names)}."


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    top = parser()
    if not argv:
        top.print_help()
        return 0
    # the command is the first word that is not an option (the top-level options take no value)
    word = next((a for a in argv if not a.startswith("-")), None)
    names = command_names(top)
    if word is not None and word not in names:
        print(unknown_command(word, names), file=sys.stderr)
        return 2
    args, extra = top.parse_known_args(argv)
    if args.command is None:
        top.print_help()
        return 0
    global use_active_env
    use_active_env = args.here
    if args.pass_through:
        args.extra = [a for a in extra if a != "--"] if extra[:1] != ["--"] else extra[1:]
    elif extra:
        top.error(f"unrecognized arguments: {' '.join(extra)}")
    try:
        return args.func(args)
    except CourseError as exc:
        print(f"course.py {args.command}: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
