"""The project's frame: environment.yml is pyproject's student environment (its dependencies and
the `course` extra, no test tool), .ci/minimum-versions.txt pins pyproject's lower bounds, the
notebook lists match the files, every notebook is committed in the state strict nbval and RISE
expect, and CI runs the README's test command."""

from __future__ import annotations

import json
import re
import tomllib
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.specifiers import SpecifierSet
from packaging.version import Version

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
SLIDE_TYPES = {"slide", "subslide", "fragment", "skip", "notes", "-"}


STUDENT_EXTRAS = ("course",)  # what environment.yml holds besides the dependencies
# test and CI tools that must stay out of the student environment, whichever extra lists them
TEST_TOOLS = {"pytest", "pytest-xdist", "nbval", "hypothesis", "ruff", "check-jsonschema"}
TEST_TOOLS |= {"playwright", "jupyterhub", "pypdf", "nbclient", "sphinx", "myst-nb"}
MINIMUM_PINS = ROOT / ".ci" / "minimum-versions.txt"


def _requirements(extras: tuple[str, ...] | None = None) -> list[Requirement]:
    """pyproject's dependencies and the named extras (every extra if None), as written."""
    data = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    optional = data["optional-dependencies"]
    reqs = list(data["dependencies"])
    for extra in optional if extras is None else extras:
        reqs += optional[extra]
    return [Requirement(r) for r in reqs]


def _pyproject_requirements(extras: tuple[str, ...] = STUDENT_EXTRAS) -> dict[str, str]:
    out: dict[str, str] = {}
    for r in _requirements(extras):
        name = r.name.lower()
        assert out.get(name, str(r.specifier)) == str(r.specifier), (
            f"pyproject.toml gives {name} two ranges: {out[name]} and {r.specifier}"
        )
        out[name] = str(r.specifier)
    return out


def _environment_requirements() -> dict[str, str]:
    out = {}
    for line in (ROOT / "environment.yml").read_text().splitlines():
        m = re.match(r"^\s+-\s+([A-Za-z0-9_.\-]+)\s*([<>=!~][^#]*)?$", line.split("#")[0].rstrip())
        if not m or m.group(1) in ("pip", "python", "conda-forge", "."):
            continue
        out[m.group(1).lower()] = str(Requirement(m.group(1) + (m.group(2) or "")).specifier)
    return out


def test_environment_yml_is_the_student_environment_of_pyproject():
    # environment.yml = pyproject's dependencies + the `course` extra, with the same ranges
    py, env = _pyproject_requirements(), _environment_requirements()
    assert py == env, (
        "environment.yml and pyproject.toml (dependencies + course) disagree: "
        f"only in pyproject {sorted(set(py) - set(env))}, only in environment.yml "
        f"{sorted(set(env) - set(py))}, different ranges "
        f"{ {k: (py[k], env[k]) for k in set(py) & set(env) if py[k] != env[k]} }"
    )


def test_environment_yml_holds_no_test_or_ci_tool():
    env = set(_environment_requirements())
    only_elsewhere = {r.name.lower() for r in _requirements()} - set(_pyproject_requirements())
    assert not env & (TEST_TOOLS | only_elsewhere), (
        f"environment.yml installs test/CI tools {sorted(env & (TEST_TOOLS | only_elsewhere))}: "
        "they belong in pyproject's extras only"
    )
    assert not TEST_TOOLS & set(_pyproject_requirements()), "a test tool in the course extra"


def _lower_bound(specifier) -> Version | None:
    lows = [Version(s.version) for s in specifier if s.operator in (">=", "==", "~=")]
    return max(lows) if lows else None


def _minimum_pins() -> dict[str, str]:
    pins = {}
    for line in MINIMUM_PINS.read_text().splitlines():
        line = line.split("#")[0].strip()
        if line:
            name, sep, version = line.partition("==")
            assert sep and version, f"{MINIMUM_PINS.name}: not name==version: {line!r}"
            pins[name.strip().lower()] = version.strip()
    return pins


def _minimum_mismatches(pins: dict[str, str]) -> list[str]:
    """Where the pins and pyproject's lower bounds disagree (empty: in step)."""
    reqs: dict[str, list[Requirement]] = {}
    for r in _requirements():
        reqs.setdefault(r.name.lower(), []).append(r)
    bad = []
    for name, version in pins.items():
        if name not in reqs:
            bad.append(f"{name} is pinned but pyproject.toml does not require it")
            continue
        lows = [low for r in reqs[name] if (low := _lower_bound(r.specifier)) is not None]
        if not lows or Version(version) != max(lows):
            low = max(lows, default=None)
            bad.append(f"{name}=={version} but pyproject.toml's lower bound is {low}")
        for r in reqs[name]:
            if not r.specifier.contains(version):
                bad.append(f"{name}=={version} is outside pyproject.toml's {name}{r.specifier}")
    for r in _requirements(()):
        if r.name.lower() not in pins:
            bad.append(f"rotlib's dependency {r.name} has no pin")
    return bad


def test_every_requirement_has_a_lower_bound():
    assert [str(r) for r in _requirements() if _lower_bound(r.specifier) is None] == []


def test_minimum_versions_are_pyprojects_lower_bounds():
    assert _minimum_mismatches(_minimum_pins()) == []


def test_minimum_versions_check_notices_a_bound_out_of_step():
    pins = _minimum_pins()
    assert Version(pins["numpy"]) == _lower_bound(SpecifierSet(_pyproject_requirements()["numpy"]))
    older = dict(pins, numpy="1.26.4")
    assert any("numpy==1.26.4" in m for m in _minimum_mismatches(older))
    assert any(
        "sympy has no pin" in m
        for m in _minimum_mismatches({k: v for k, v in pins.items() if k != "sympy"})
    )
    assert any("not require" in m for m in _minimum_mismatches(dict(pins, torch="2.0")))


def test_minimum_versions_job_installs_the_pins_and_ci_runs_it_on_request():
    job = (ROOT / ".ci" / "minimum-versions").read_text()
    assert ".ci/minimum-versions.txt" in job and '-r "$PINS"' in job and "--nbval" in job
    ci = (ROOT / ".ci" / "run").read_text()
    assert re.search(
        r'^if \[ "\$\{ROTLIB_MINIMUM_VERSIONS:-\}" = 1 \]; then\n\s+\.ci/minimum-versions$',
        ci,
        re.M,
    ), "CI runs the minimum-versions job only when asked (it needs PyPI)"


def test_environment_yml_installs_rotlib_itself():
    assert re.search(r"^\s+-\s+-e \.\s*$", (ROOT / "environment.yml").read_text(), re.M)


def _linked_notebooks(text: str) -> set[str]:
    return set(re.findall(r"(\d\d_[a-z0-9_]+\.ipynb)", text))


def test_readme_lists_every_notebook():
    files = {p.name for p in NOTEBOOKS}
    assert files, "no notebooks found"
    assert _linked_notebooks((ROOT / "README.md").read_text()) == files


def test_index_notebook_links_every_other_notebook():
    index = json.loads((ROOT / "notebooks" / "00_index.ipynb").read_text())
    text = "\n".join("".join(c["source"]) for c in index["cells"] if c["cell_type"] == "markdown")
    assert _linked_notebooks(text) == {p.name for p in NOTEBOOKS} - {"00_index.ipynb"}


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_is_committed_executed_and_presentable(path):
    nb = json.loads(path.read_text())
    assert nb["metadata"]["kernelspec"]["name"] == "python3"
    cells = nb["cells"]
    counts = [c["execution_count"] for c in cells if c["cell_type"] == "code"]
    assert counts == list(range(1, len(counts) + 1)), "execution counts must be 1..n: refresh it"
    for n, cell in enumerate(cells):
        slide = cell.get("metadata", {}).get("slideshow", {}).get("slide_type")
        assert slide in SLIDE_TYPES, f"cell {n} has no slideshow metadata"
        for out in cell.get("outputs", []):
            assert out["output_type"] != "error", f"cell {n} stores an error"
            assert out.get("name") != "stderr", f"cell {n} stores stderr output (a warning?)"
    assert cells[0]["metadata"]["slideshow"]["slide_type"] == "slide"


def test_ci_runs_the_readme_test_command():
    readme = (ROOT / "README.md").read_text()
    commands = re.findall(r"^(python3 course\.py test)\b", readme, re.M)
    assert commands, "the README must show the test command"
    ci = (ROOT / ".ci" / "run").read_text()
    assert re.search(r"^python3 course\.py test\s*$", ci, re.M)


def test_environment_yml_pins_one_python_version_for_binder():
    # repo2docker reads the Python version only from a `python=X.Y` line; with `python>=3.11` it
    # falls back to its default and then upgrades Python inside the environment
    lines = re.findall(
        r"^\s+-\s+(python\b.*?)\s*(?:#.*)?$", (ROOT / "environment.yml").read_text(), re.M
    )
    assert len(lines) == 1 and re.fullmatch(r"python=3\.\d+", lines[0]), lines
    minor = int(lines[0].split(".")[1])
    required = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["requires-python"]
    assert required == ">=3.11" and minor >= 11


def linted_workflow(path):
    """A GitHub workflow validated offline against GitHub's schema (check-jsonschema ships it):
    the parsed file and its triggers."""
    import subprocess
    import sys

    import yaml

    lint = subprocess.run(
        [sys.executable, "-m", "check_jsonschema", "--builtin-schema", "vendor.github-workflows"]
        + [str(path)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert lint.returncode == 0, lint.stdout + lint.stderr
    flow = yaml.safe_load(path.read_text())
    return flow, flow.get("on", flow.get(True))  # YAML 1.1 reads a bare `on` as True


WORKFLOW = ROOT / ".github" / "workflows" / "ci.yml"


def test_github_workflow_is_valid_and_runs_the_ci_script_on_push_and_pull_request():
    flow, triggers = linted_workflow(WORKFLOW)
    assert {"push", "pull_request"} <= set(triggers)
    assert set(flow["jobs"]) == {"test", "minimum-versions"}
    runs = [step.get("run", "") for step in flow["jobs"]["test"]["steps"]]
    assert "bash .ci/run" in runs  # .ci/run installs the system packages and runs the README's
    # test command (test_ci_runs_the_readme_test_command checks that part)
    runs = [step.get("run", "") for step in flow["jobs"]["minimum-versions"]["steps"]]
    assert "bash .ci/minimum-versions" in runs  # the lower bounds, installed exactly, tested


PAGES = ROOT / ".github" / "workflows" / "pages.yml"


def test_pages_workflow_is_valid_and_publishes_the_site_from_main():
    flow, triggers = linted_workflow(PAGES)
    assert triggers["push"]["branches"] == ["main"]
    build, deploy = flow["jobs"]["build"], flow["jobs"]["deploy"]
    run = " ".join(step.get("run", "") for step in build["steps"])
    assert "python3 course.py build --only site" in run
    assert '--repo "https://github.com/${{ github.repository }}"' in run
    (upload,) = [s for s in build["steps"] if s.get("uses", "").startswith("actions/upload-pages")]
    assert upload["with"]["path"] == "build/site"
    assert deploy["needs"] == "build"
    assert [s["uses"].split("@")[0] for s in deploy["steps"]] == ["actions/deploy-pages"]
    assert deploy["permissions"] == {"pages": "write", "id-token": "write"}
    assert flow["permissions"] == {"contents": "read"}  # the build job can write nothing


def test_readme_example_prints_what_its_comments_say():
    import contextlib
    import io

    readme = (ROOT / "README.md").read_text()
    (code,) = re.findall(r"```python\n(.*?)```", readme, re.S)
    expected = [
        line.split("# ", 1)[1].split(":")[0].strip() if line.startswith("print(") else None
        for line in code.splitlines()
    ]
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, "README.md", "exec"), {})
    printed = out.getvalue().splitlines()
    assert printed == [e for e in expected if e is not None]


def test_the_notebooks_folder_holds_only_what_students_open():
    # maintainer files (CONTRIBUTING.md, tools/nbval_sanitize.cfg) live elsewhere; rise.css must
    # stay here: the slideshow loads it from the notebooks' own folder
    tracked = subprocess_tracked("notebooks")
    assert tracked, "no tracked files under notebooks/"
    extra = [p for p in tracked if not (p.endswith(".ipynb") or p == "notebooks/rise.css")]
    assert extra == [], f"maintainer files in the students' folder: {extra}"


def subprocess_tracked(folder: str) -> list[str]:
    import subprocess

    out = subprocess.run(
        ["git", "ls-files", folder], cwd=ROOT, capture_output=True, text=True, check=False
    )
    return out.stdout.split()
