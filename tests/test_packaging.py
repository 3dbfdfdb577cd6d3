"""The project's frame: pyproject.toml and environment.yml agree, the notebook lists match the
files, every notebook is committed in the state strict nbval and RISE expect, and CI runs the
README's test command."""

from __future__ import annotations

import json
import re
import tomllib
from pathlib import Path

import pytest
from packaging.requirements import Requirement

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
SLIDE_TYPES = {"slide", "subslide", "fragment", "skip", "notes", "-"}


def _pyproject_requirements() -> dict[str, str]:
    data = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    reqs = list(data["dependencies"])
    for extra in ("course", "test"):
        reqs += data["optional-dependencies"][extra]
    out = {}
    for r in map(Requirement, reqs):
        out[r.name.lower()] = str(r.specifier)
    return out


def _environment_requirements() -> dict[str, str]:
    out = {}
    for line in (ROOT / "environment.yml").read_text().splitlines():
        m = re.match(r"^\s+-\s+([A-Za-z0-9_.\-]+)\s*([<>=!~][^#]*)?$", line.split("#")[0].rstrip())
        if not m or m.group(1) in ("pip", "python", "conda-forge", "."):
            continue
        out[m.group(1).lower()] = str(Requirement(m.group(1) + (m.group(2) or "")).specifier)
    return out


def test_environment_yml_matches_pyproject():
    py, env = _pyproject_requirements(), _environment_requirements()
    assert py == env, (
        "environment.yml and pyproject.toml disagree: "
        f"only in pyproject {sorted(set(py) - set(env))}, only in environment.yml "
        f"{sorted(set(env) - set(py))}, different ranges "
        f"{ {k: (py[k], env[k]) for k in set(py) & set(env) if py[k] != env[k]} }"
    )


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
    (job,) = flow["jobs"].values()
    runs = [step.get("run", "") for step in job["steps"]]
    assert "bash .ci/run" in runs  # .ci/run installs the system packages and runs the README's
    # test command (test_ci_runs_the_readme_test_command checks that part)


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
