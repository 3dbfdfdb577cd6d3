"""tools/release.py (`course.py release`): the student edition committed to a branch of its own.

Every test works in a clone of a throw-away repository holding this checkout's files
(tests/_git_course.py), whose ``origin`` is a bare repository standing in for GitHub. What is
checked: the branch holds exactly the student edition (no solution, speaker note or instructor
cell, no "worked solution" text in a notebook) and shares no history with main; the user's HEAD,
branch, index and work tree are as they were; a release without changes makes no commit, one
after a change makes a child of the previous release; refusals are one line with exit 2 and
change no ref; nothing is ever pushed.
"""

from __future__ import annotations

import hashlib
import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import _git_course
import pytest
from _git_course import git, leaks

ROOT = Path(__file__).resolve().parent.parent
SCRIPT = ROOT / "tools" / "release.py"
EDITED = "notebooks/02_euler_angles.ipynb"


def _load(path: Path, name: str):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


rl = _load(SCRIPT, "release")
ed = _load(ROOT / "tools" / "editions.py", "_test_release_editions")


@pytest.fixture(scope="module")
def bare_course(tmp_path_factory) -> Path:
    """A bare repository of this checkout's files (main only): the course on "GitHub"."""
    tmp = tmp_path_factory.mktemp("release")
    env = _git_course.git_env(tmp / "home")
    work = _git_course.course_repo(tmp / "course", env)
    git(tmp, "clone", "-q", "--bare", str(work), str(tmp / "course.git"), env=env)
    return tmp / "course.git"


@pytest.fixture
def env(tmp_path, monkeypatch) -> dict[str, str]:
    """The test's git environment, also in os.environ (release() runs git in this process)."""
    env = _git_course.git_env(tmp_path / "home")
    env["GIT_CEILING_DIRECTORIES"] = str(tmp_path)
    for key in [k for k in __import__("os").environ if k.startswith("GIT_")]:
        monkeypatch.delenv(key)
    for key, value in env.items():
        monkeypatch.setenv(key, value)
    return env


@pytest.fixture
def clone(tmp_path, bare_course, env) -> Path:
    """The instructor's checkout: a clone of the course, origin = a bare repository of its own."""
    origin = tmp_path / "origin.git"
    git(tmp_path, "clone", "-q", "--bare", str(bare_course), str(origin), env=env)
    git(tmp_path, "clone", "-q", str(origin), str(tmp_path / "work"), env=env)
    return tmp_path / "work"


def edit(repo: Path, words: str) -> None:
    """Add ``words`` to the last markdown cell of EDITED that students get, as a student-visible
    change that leaves the title (and so the edition's README) alone."""
    nb = json.loads((repo / EDITED).read_text(encoding="utf-8"))
    cell = [c for c in nb["cells"] if c["cell_type"] == "markdown" and ed.for_students(c)][-1]
    cell["source"] = "".join(cell["source"]) + f"\n\n{words}"
    ed.write(nb, repo / EDITED)


def release(repo: Path, **kw):
    return rl.release(repo_root=repo, progress=lambda line: None, **kw)


def refs(repo: Path, env) -> str:
    return git(repo, "for-each-ref", "--format=%(refname) %(objectname)", env=env)


def notebook_at(repo: Path, rev: str, path: str, env) -> dict:
    return json.loads(git(repo, "show", f"{rev}:{path}", env=env))


def state(repo: Path, env) -> dict:
    """Everything of the user's checkout that a release must leave alone."""
    git(repo, "status", env=env)  # let git refresh the index's stat data first
    files = {
        p.relative_to(repo).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(repo.rglob("*"))
        if p.is_file() and ".git" not in p.relative_to(repo).parts
    }
    return {
        "status": git(repo, "status", "--porcelain=v2", "--branch", "-uall", env=env),
        "head": git(repo, "rev-parse", "HEAD", env=env),
        "branch": git(repo, "symbolic-ref", "HEAD", env=env),
        "staged": git(repo, "diff", "--cached", env=env),
        "changed": git(repo, "diff", env=env),
        "index": hashlib.sha256((repo / ".git" / "index").read_bytes()).hexdigest(),
        "files": files,
        "refs": [r for r in refs(repo, env).splitlines() if "refs/heads/student" not in r],
    }


# --- what the branch holds ----------------------------------------------------------------------


def test_first_release_is_the_student_edition_on_a_branch_of_its_own(clone, env, tmp_path):
    done = release(clone)
    head = git(clone, "rev-parse", "HEAD", env=env)
    assert done.created and done.parent is None and done.source == head
    assert git(clone, "rev-parse", "refs/heads/student", env=env) == done.tip
    # an orphan branch: one commit, no common ancestor with main
    assert git(clone, "rev-list", "--count", "student", env=env) == "1"
    assert git(clone, "merge-base", "HEAD", "student", env=env, check=False) is None
    log = git(clone, "log", "-1", "--format=%s%n%B", "student", env=env)
    assert log.startswith(f"Student edition of {head[:7]} (main)")
    assert f"Source-commit: {head}" in log and rl.TRAILER in log.splitlines()
    assert "uncommitted" not in log
    # exactly the student edition, byte for byte, and nothing of the source beside it
    tree = git(clone, "ls-tree", "-r", "--name-only", "student", env=env).splitlines()
    built = tmp_path / "edition"
    _load(clone / "tools" / "editions.py", "_clone_editions").build_student(
        built, progress=lambda line: None
    )
    want = sorted(p.relative_to(built).as_posix() for p in built.rglob("*") if p.is_file())
    assert sorted(tree) == want
    for name in tree:
        blob = subprocess.run(
            ["git", "-C", str(clone), "show", f"student:{name}"], capture_output=True, env=env
        ).stdout
        assert blob == (built / name).read_bytes(), name
    required = ["rotlib/__init__.py", "README.md", "environment.yml", "pyproject.toml", "LICENSE"]
    assert set(required) | {"notebooks/rise.css"} <= set(tree)
    assert not [n for n in tree if n.startswith(("tools/", "tests/", "benchmarks/", ".ci"))]
    notebooks = [n for n in tree if n.endswith(".ipynb")]
    assert len(notebooks) == len(ed.notebook_paths()) >= 10


def test_no_solution_or_speaker_note_in_the_branch(clone, env):
    release(clone)
    removed = 0
    for name in git(clone, "ls-tree", "-r", "--name-only", "student", env=env).splitlines():
        if not name.endswith(".ipynb"):
            continue
        source = notebook_at(clone, "main", name, env)["cells"]
        cells = notebook_at(clone, "student", name, env)["cells"]
        removed += len(source) - len(cells)
        for cell in cells:
            meta, text = cell.get("metadata", {}), "".join(cell["source"])
            assert not {"solution", "instructor"} & set(meta.get("tags", [])), (name, text)
            assert meta.get("slideshow", {}).get("slide_type") != "notes", (name, text)
            assert "worked solution" not in text.lower(), (name, text)
    # the source had them (else this test could not fail)
    assert removed > 50


def test_a_students_clone_holds_nothing_of_the_answer_key(clone, env, tmp_path):
    release(clone)
    git(clone, "push", "-q", "origin", "main", "student", env=env)  # both, in one repository
    origin = (clone / ".." / "origin.git").resolve().as_uri()
    home = tmp_path / "home-of-a-student"
    # as nbgitpuller clones: --depth 1 (its default), so only the one branch comes along
    git(tmp_path, "clone", "-q", "--depth", "1", "-b", "student", origin, str(home / "c"), env=env)
    assert leaks(home, clone, env) == []
    assert len(list((home / "c" / "notebooks").glob("*.ipynb"))) == len(ed.notebook_paths())
    # a full clone of the same repository brings main along: what --depth 1 avoids, and why
    # the students' repository should not hold main at all (tools/release.py's docstring)
    full = ["clone", "-q", "-b", "student", str(clone / ".." / "origin.git"), str(home / "full")]
    git(tmp_path, *full, env=env)
    (found,) = leaks(home, clone, env)
    assert found.startswith(f"{home / 'full'} holds main, the source")


# --- the user's checkout ------------------------------------------------------------------------


def test_work_tree_index_and_branch_are_left_alone(clone, env):
    # work in progress outside what the edition is built from: staged, changed, untracked
    (clone / "CONTRIBUTING.md").write_text("staged\n")
    git(clone, "add", "CONTRIBUTING.md", env=env)
    with (clone / "tests" / "test_api.py").open("a") as f:
        f.write("# half written\n")
    (clone / "scratch.txt").write_text("untracked\n")
    before = state(clone, env)
    done = release(clone)
    assert done.created and not done.dirty
    assert state(clone, env) == before
    # uncommitted changes to a notebook: refused, then released with allow_dirty
    edit(clone, "Work in progress.")
    before = state(clone, env)
    with pytest.raises(rl.ReleaseError, match=f"uncommitted changes .*{EDITED}.*--allow-dirty"):
        release(clone)
    assert state(clone, env) == before and git(clone, "rev-parse", "student", env=env) == done.tip
    dirty = release(clone, allow_dirty=True)
    assert state(clone, env) == before
    assert dirty.created and dirty.parent == done.tip and dirty.dirty == [EDITED]
    subject, body = git(clone, "log", "-1", "--format=%s%n%b", "student", env=env).split("\n", 1)
    assert subject.endswith("+ uncommitted changes (main)") and EDITED in body
    assert "Work in progress." in git(clone, "show", f"student:{EDITED}", env=env)


def test_nothing_is_pushed(clone, env, capsys):
    origin = Path(git(clone, "remote", "get-url", "origin", env=env))
    before = refs(origin, env)
    release(clone)
    edit(clone, "Another paragraph.")
    release(clone, allow_dirty=True)
    assert refs(origin, env) == before
    assert "refs/remotes/origin/student" not in refs(clone, env)


# --- one release after another ------------------------------------------------------------------


def test_release_without_changes_makes_no_commit(clone, env):
    first = release(clone)
    again = release(clone)
    assert not again.created and again.tip == first.tip
    # a new commit of main that does not change the edition: no new release either
    (clone / "tests" / "test_api.py").write_text("# changed\n")
    git(clone, "commit", "-q", "-am", "tests only", env=env)
    later = release(clone)
    assert not later.created and later.tip == first.tip
    assert git(clone, "rev-list", "--count", "student", env=env) == "1"


def test_release_after_a_change_is_a_child_of_the_previous(clone, env):
    first = release(clone)
    edit(clone, "A clearer sentence.")
    git(clone, "commit", "-q", "-am", "a clearer sentence", env=env)
    second = release(clone)
    assert second.created and second.parent == first.tip
    assert git(clone, "rev-parse", "student^", env=env) == first.tip
    assert git(clone, "rev-list", "--count", "student", env=env) == "2"
    assert git(clone, "merge-base", "HEAD", "student", env=env, check=False) is None
    # what a student's merge will see: the one notebook that changed
    changed = git(clone, "diff", "--name-only", first.tip, second.tip, env=env)
    assert changed.splitlines() == [EDITED]


def test_same_source_and_parent_give_the_same_commit(clone, env):
    first = release(clone)
    git(clone, "update-ref", "-d", "refs/heads/student", env=env)
    assert release(clone).tip == first.tip
    dates = git(clone, "log", "-1", "--format=%ad %cd", "student", env=env)
    source = git(clone, "log", "-1", "--format=%cd", "main", env=env)
    assert dates == f"{source} {source}"


def test_release_continues_the_branch_released_from_another_clone(clone, env, tmp_path):
    first = release(clone)
    git(clone, "push", "-q", "origin", "student", env=env)  # the instructor pushes
    other = tmp_path / "laptop"
    git(tmp_path, "clone", "-q", str(clone / ".." / "origin.git"), str(other), env=env)
    assert git(other, "branch", "--list", "student", env=env) == ""  # only origin/student
    edit(other, "From the laptop.")
    git(other, "commit", "-q", "-am", "from the laptop", env=env)
    second = release(other)
    assert second.parent == first.tip
    git(other, "push", "-q", "origin", "student", env=env)  # a fast-forward, no --force
    # the first clone releases again without fetching first, then fetches: diverged
    edit(clone, "From the desktop.")
    git(clone, "commit", "-q", "-am", "from the desktop", env=env)
    release(clone)
    git(clone, "fetch", "-q", "origin", env=env)
    with pytest.raises(rl.ReleaseError, match="student and origin/student have diverged"):
        release(clone)


def test_a_solution_left_in_by_editions_is_never_committed(clone, env):
    # a bug planted in the clone's tools/editions.py: cells are no longer filtered
    editions = clone / "tools" / "editions.py"
    text = editions.read_text()
    bug = 'out["cells"] = [c for c in out["cells"] if for_students(c)]'
    assert bug in text
    editions.write_text(text.replace(bug, 'out["cells"] = list(out["cells"])'))
    with pytest.raises(rl.ReleaseError, match=r"00_index\.ipynb would still hold a speaker note"):
        release(clone, allow_dirty=True)
    assert "refs/heads/student" not in refs(clone, env)


def test_an_untagged_worked_solution_is_never_committed(clone, env):
    # an author wrote a worked solution and forgot its tag: its first line gives it away
    nb = json.loads((clone / EDITED).read_text(encoding="utf-8"))
    solution = next(c for c in nb["cells"] if ed.is_solution(c))
    solution["metadata"]["tags"].remove("solution")
    ed.write(nb, clone / EDITED)
    with pytest.raises(rl.ReleaseError, match=r"02_euler_angles.ipynb would still hold a worked"):
        release(clone, allow_dirty=True)
    assert "refs/heads/student" not in refs(clone, env)


# --- refusals: one line, exit 2, no ref changed -------------------------------------------------


def run(script: Path, *args: str, env) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, str(script), *args], capture_output=True, text=True, env=env, timeout=120
    )


@pytest.mark.parametrize(
    ("args", "says"),
    [
        (["--branch", "main"], "main is the branch you are on"),
        (["--branch", "feature"], "feature shares history with main"),
        (["--branch", "gh-pages"], "gh-pages was not made by course.py release"),
        (["--branch", "a b"], "not a valid branch name: 'a b'"),
        (["--branch", "x..y"], "not a valid branch name"),
        (["--branch=-x"], "not a valid branch name"),
        (["--branch", "HEAD"], "not a valid branch name"),
        (["--branch", "student.lock"], "not a valid branch name"),
        (["--remote", "upstream"], "no git remote called 'upstream'"),
    ],
)
def test_refusals(clone, env, args, says):
    git(clone, "branch", "feature", env=env)  # a branch of main's history
    git(clone, "checkout", "-q", "--orphan", "gh-pages", env=env)  # someone else's orphan
    git(clone, "commit", "-q", "-m", "site", env=env)
    git(clone, "checkout", "-q", "main", env=env)
    before = refs(clone, env)
    done = run(clone / "tools" / "release.py", *args, env=env)
    assert done.returncode == 2, done
    assert done.stdout == "" and "Traceback" not in done.stderr
    assert done.stderr.startswith("course.py release: ") and done.stderr.count("\n") == 1
    assert says in done.stderr, done.stderr
    assert refs(clone, env) == before


def test_branch_checked_out_in_another_work_tree(clone, env, tmp_path):
    first = release(clone)
    git(clone, "worktree", "add", "-q", str(tmp_path / "look"), "student", env=env)
    edit(clone, "Another paragraph.")
    git(clone, "commit", "-q", "-am", "more", env=env)
    with pytest.raises(rl.ReleaseError, match=f"student is checked out in {tmp_path / 'look'}"):
        release(clone)
    assert git(clone, "rev-parse", "student", env=env) == first.tip


def test_git_without_a_name_is_one_line(clone, env, monkeypatch):
    for key in ("GIT_AUTHOR_NAME", "GIT_AUTHOR_EMAIL", "GIT_COMMITTER_NAME", "GIT_COMMITTER_EMAIL"):
        monkeypatch.delenv(key)
    git(clone, "config", "--global", "user.useConfigOnly", "true", env=env)
    with pytest.raises(rl.ReleaseError) as info:
        release(clone)
    assert str(info.value).startswith("git commit-tree failed: git does not know who you are")
    assert "\n" not in str(info.value) and "refs/heads/student" not in refs(clone, env)


def test_not_a_git_repository_and_no_commit(tmp_path, env):
    for name in ("release.py", "editions.py"):
        (tmp_path / "plain" / "tools").mkdir(parents=True, exist_ok=True)
        (tmp_path / "plain" / "tools" / name).write_bytes((ROOT / "tools" / name).read_bytes())
    done = run(tmp_path / "plain" / "tools" / "release.py", env=env)
    assert done.returncode == 2 and done.stderr.count("\n") == 1
    assert done.stderr.startswith(f"course.py release: not a git repository: {tmp_path / 'plain'}")
    git(tmp_path / "plain", "init", "-q", env=env)
    done = run(tmp_path / "plain" / "tools" / "release.py", env=env)
    assert done.returncode == 2 and "has no commit yet" in done.stderr
    with pytest.raises(rl.ReleaseError, match="not a git repository"):
        release(tmp_path / "missing")


# --- the command --------------------------------------------------------------------------------


def test_course_py_release_prints_the_push_and_the_hub_link(clone, env):
    head = git(clone, "rev-parse", "--short=7", "HEAD", env=env)
    done = run(clone / "course.py", "release", env=env)
    assert done.returncode == 0, done.stderr
    out = done.stdout
    assert f"committed the student edition of {head} to branch student: " in out
    assert "(the branch's first commit, a history of its own)" in out
    assert "\n    git push origin student\n" in out
    assert out.endswith("\n    python3 course.py hub-link HUB_URL --branch student\n")
    done = run(clone / "course.py", "release", env=env)
    assert "already holds the student edition" in done.stdout and "no new commit" in done.stdout
    # the students' repository as a remote of its own: hub-link then needs its address
    url = "https://github.com/jane/rotations-student.git"
    git(clone, "remote", "add", "students", url, env=env)
    done = run(
        clone / "course.py", "release", "--branch", "spring", "--remote", "students", env=env
    )
    assert "\n    git push students spring\n" in done.stdout
    assert done.stdout.endswith(f"hub-link HUB_URL --branch spring --repo {url}\n")
    assert refs(Path(git(clone, "remote", "get-url", "origin", env=env)), env).count("\n") == 0
    done = run(clone / "course.py", "release", "--help", env=env)
    assert done.returncode == 0 and done.stdout.startswith("usage: course.py release")
