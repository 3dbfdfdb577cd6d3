"""Hand the student edition out: commit it to a branch of this repository (``student``).

    python3 course.py release                      # build, commit to the branch student; no push
    python3 course.py release --branch spring-2027
    python3 course.py release --remote students    # the students' repository is another remote

Why a branch. Students get the course through an nbgitpuller link (``course.py hub-link``):
nbgitpuller clones one branch into each student's home and, on every later click, merges that
branch's new commits into the student's copy, keeping the student's edits. So the student
edition (tools/editions.py: the notebooks without worked solutions, speaker notes and
instructor-only cells, plus rotlib and the files to install it) must be a branch that students
can clone, and each release must be a child of the previous one, so that a student's merge sees
only what changed between two hand-outs.

Why a history of its own. The branch's first commit has no parent (an orphan branch), and it
never shares a commit with main: main holds the worked solutions and the speaker notes, and a
branch with main in its history would carry them into every student's ``.git``. A release
refuses a branch that shares history with HEAD (so ``--branch main`` can never overwrite the
source) and a branch whose tip lacks the ``Built-by: course.py release`` trailer (a branch that
someone else made).

Why plumbing. The instructor runs this in the checkout they work in, perhaps with a notebook
half edited. The edition is built into a temporary folder and committed from there with a
temporary index (``GIT_INDEX_FILE``): ``git add`` from that folder, ``write-tree``,
``commit-tree`` with the branch's previous tip as the only parent, ``update-ref`` with the old
tip as the expected value. The work tree, the index and the current branch are never touched;
there is no checkout and no stash.

What the commit says, and determinism. The subject and the ``Source-commit`` trailer name the
commit of main it was built from. Author and committer are you (``git config user.name`` and
``user.email``), both dates are the source commit's committer date: releasing the same commit
onto the same tip gives the same commit id. A build whose tree equals the tip's makes no commit.

Uncommitted changes are refused: what students get should be a commit that anyone can rebuild
(as ``cargo publish`` refuses a dirty tree). Only changes to what the edition is built from
count (the notebooks, ``rotlib``, the files the edition copies and tools/editions.py):
uncommitted tests or benchmarks do not stop a release. ``--allow-dirty`` builds the work tree
as it is, and the commit's subject then says "+ uncommitted changes" and its body names the
files.

Another clone. If the branch is not here but the remote has it (``origin/student`` after a
``git fetch``: a release made on another machine), the release continues that history; a local
branch behind the remote's moves forward with it; if the two have diverged, it refuses.

Pushing is yours: nothing is pushed. The command prints the ``git push`` to run and the matching
``hub-link`` command. The students' repository must be public (their servers clone it without
credentials); if main is pushed to the same public repository, the solutions are one click away
on its web page, so keep the source private and push the branch to a repository of its own
(``--remote`` names it).

Bad input raises :class:`ReleaseError` with a one-line message; ``main`` prints it and exits 2.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import subprocess
import sys
import tempfile
import textwrap
from pathlib import Path
from typing import NamedTuple

ROOT = Path(__file__).resolve().parent.parent
PROG = "course.py release"
TRAILER = "Built-by: course.py release"
GIT_S = 120  # any one git command
# what the user's environment may set that would point git elsewhere than we say
_GIT_ENV = ("GIT_DIR", "GIT_WORK_TREE", "GIT_INDEX_FILE", "GIT_PREFIX")


class ReleaseError(Exception):
    """A problem the instructor can fix, said in one line."""


class Release(NamedTuple):
    """What a release did: the branch's tip afterwards and where it came from."""

    branch: str
    tip: str  # the branch's commit after the release
    parent: str | None  # the previous release the new commit continues (None: the first)
    source: str  # the commit of the course's source it was built from (HEAD)
    created: bool  # False: the branch already held this edition
    remote: str | None  # the remote to push to (None: the repository has none)
    repo: str | None  # hub-link's --repo, if the remote is not the one it defaults to
    dirty: list[str]  # uncommitted files built in (--allow-dirty)


# --- git ----------------------------------------------------------------------------------------


def _env(**extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in _GIT_ENV}
    return {**env, **extra}


def git(root: Path, *args: str, env=None, cwd=None, stdin=None, check=True, strip=True):
    """Run ``git -C root ARGS``; its stdout (stripped), or None if it failed and not ``check``."""
    cmd = ["git", *(["-C", str(root)] if cwd is None else []), *args]
    try:
        done = subprocess.run(
            cmd,
            input=stdin,
            capture_output=True,
            text=True,
            env=env or _env(),
            cwd=cwd,
            timeout=GIT_S,
        )
    except FileNotFoundError:
        raise ReleaseError("git is not installed (or not on PATH); release needs it") from None
    except subprocess.TimeoutExpired:
        raise ReleaseError(f"git {_verb(args)} did not finish within {GIT_S} s") from None
    if done.returncode != 0:
        if not check:
            return None
        lines = [ln for ln in done.stderr.splitlines() if ln.strip()]
        why = lines[-1].strip() if lines else f"exit {done.returncode}"
        if "identity unknown" in done.stderr or "tell me who you are" in done.stderr:
            why = (
                "git does not know who you are: set git config --global user.name and "
                "user.email, then release again"
            )
        raise ReleaseError(f"git {_verb(args)} failed: {why}")
    return done.stdout.strip() if strip else done.stdout


def _verb(args: tuple[str, ...]) -> str:
    """The git command in ``args``, past the global options (``--git-dir=...``, ``-c k=v``)."""
    words = iter(args)
    for word in words:
        if word == "-c":
            next(words, None)
        elif not word.startswith("-"):
            return word
    return "git"


def commit_of(root: Path, ref: str) -> str | None:
    return git(root, "rev-parse", "--verify", "--quiet", f"{ref}^{{commit}}", check=False) or None


def is_ancestor(root: Path, older: str, newer: str) -> bool:
    return git(root, "merge-base", "--is-ancestor", older, newer, check=False) is not None


def check_branch(root: Path, branch: str) -> str:
    """A branch name git accepts (``git check-ref-format``, and what ``git branch`` refuses)."""
    name = (branch or "").strip()
    bad = not name or name.startswith("-") or name in ("HEAD", "@")
    if bad or git(root, "check-ref-format", f"refs/heads/{name}", check=False) is None:
        raise ReleaseError(
            f"not a valid branch name: {branch!r} (git check-ref-format refuses it); "
            "give e.g. --branch student"
        )
    return name


def pick_remote(root: Path, remote: str | None) -> str | None:
    """The remote to push to: the one named, else origin, else the only one (None if none)."""
    remotes = (git(root, "remote") or "").split()
    if remote is not None:
        if remote not in remotes:
            have = ", ".join(remotes) or "none"
            raise ReleaseError(f"no git remote called {remote!r} (this repository has: {have})")
        return remote
    if "origin" in remotes:
        return "origin"
    return remotes[0] if len(remotes) == 1 else None


def checked_out_in(root: Path, branch: str) -> str | None:
    """The work tree that has ``branch`` checked out, if any (``git worktree list``)."""
    listing = git(root, "worktree", "list", "--porcelain", check=False) or ""
    where = None
    for line in listing.splitlines():
        if line.startswith("worktree "):
            where = line[len("worktree ") :]
        elif line == f"branch refs/heads/{branch}":
            return where
    return None


def made_by_release(root: Path, name: str, tip: str, source_branch: str) -> None:
    """Refuse a branch that shares history with HEAD, or whose tip release did not make."""
    if git(root, "merge-base", "HEAD", tip, check=False) is not None:
        what = (
            "is the branch you are on"
            if name == source_branch
            else f"shares history with {source_branch}"
        )
        raise ReleaseError(
            f"{name} {what}: it holds the course's source, and release never overwrites it; "
            "give a branch of its own, e.g. --branch student"
        )
    if TRAILER not in git(root, "log", "-1", "--format=%B", tip).splitlines():
        raise ReleaseError(
            f"{name} was not made by course.py release (its tip {tip[:7]} has no "
            f"'{TRAILER}' line), so release will not add to it; give another --branch"
        )


def uncommitted(root: Path, pathspecs: list[str]) -> list[str]:
    """Files under ``pathspecs`` that differ from HEAD (staged, changed or untracked)."""
    # --no-optional-locks: a plain status may refresh (rewrite) the user's index
    out = git(
        root,
        "--no-optional-locks",
        "status",
        "--porcelain",
        "-z",
        "-uall",
        "--",
        *pathspecs,
        strip=False,
    )
    entries, files = (out or "").split("\0"), []
    i = 0
    while i < len(entries):
        entry = entries[i]
        if entry:
            files.append(entry[3:])
            if {"R", "C"} & set(entry[:2]):  # a rename or copy: the next entry is the old name
                i += 1
        i += 1
    return sorted(set(files))


# --- the edition --------------------------------------------------------------------------------


def _load(path: Path, name: str):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def load_editions(root: Path):
    """The repository's own tools/editions.py (its ROOT is then ``root``)."""
    path = root / "tools" / "editions.py"
    if not path.is_file():
        raise ReleaseError(f"{root} has no tools/editions.py: run release in the course's checkout")
    return _load(path, f"_editions_{abs(hash(str(root)))}")


def link_repo(root: Path, remote: str | None) -> str | None:
    """The ``--repo`` that hub-link needs for ``remote``: None if hub-link takes that remote
    anyway (origin, or the only one), else the remote's public address."""
    if remote is None or remote == pick_remote(root, None):
        return None
    hub_link = _load(Path(__file__).resolve().with_name("hub_link.py"), "_release_hub_link")
    return hub_link.public_url(git(root, "remote", "get-url", remote))


def sources(ed, root: Path) -> list[str]:
    """Pathspecs of what the student edition is built from, relative to ``root``."""
    root = root.resolve()
    notebooks = Path(ed.NOTEBOOKS).resolve().relative_to(root).as_posix()
    return [
        f"{notebooks}/*.ipynb",
        *(f"{notebooks}/{name}" for name in ed.NOTEBOOK_FILES),
        *ed.STUDENT_TREES,
        *ed.STUDENT_FILES,
        Path(ed.__file__).resolve().relative_to(root).as_posix(),
    ]


def leak(cell: dict, ed) -> str | None:
    """What a cell of the student edition gives away, if anything (read from its metadata and
    text here, not with editions' own filter, so that a bug there cannot hide itself)."""
    meta = cell.get("metadata", {})
    tags = set(meta.get("tags", []))
    text = cell.get("source", "")
    text = text if isinstance(text, str) else "".join(text)
    if ed.SOLUTION in tags or "worked solution" in text.lower():
        return "a worked solution"
    if meta.get("slideshow", {}).get("slide_type") == ed.NOTES:
        return "a speaker note"
    if ed.INSTRUCTOR in tags:
        return "an instructor-only cell"
    return None


def build(ed, out: Path, progress) -> None:
    """The student edition into ``out``, checked once more before anything is committed."""
    try:
        notebooks = ed.build_student(out, progress=progress)
    except ed.BuildError as exc:
        raise ReleaseError(f"could not build the student edition: {exc}") from None
    except OSError as exc:
        raise ReleaseError(f"could not build the student edition: {exc}") from None
    for path in notebooks:
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
        for number, cell in enumerate(cells, 1):
            what = leak(cell, ed)
            if what:
                raise ReleaseError(
                    f"the student edition's {path.name} would still hold {what} (its cell "
                    f"{number}); nothing was committed: mark the cell's role in the notebook "
                    "(CONTRIBUTING.md, 'Cell roles'), or fix tools/editions.py"
                )


def message(source: str, source_branch: str, dirty: list[str], ed) -> str:
    on = f" ({source_branch})" if source_branch != "HEAD" else ""
    extra = " + uncommitted changes" if dirty else ""
    copied = ", ".join(["README.md", *ed.STUDENT_TREES, *ed.STUDENT_FILES])
    about = (
        f"Built by `python3 course.py release` from commit {source}{on}{extra}: the notebooks "
        f"without worked solutions, speaker notes and instructor-only cells, with {copied}."
    )
    body = [f"Student edition of {source[:7]}{extra}{on}", "", textwrap.fill(about, 72)]
    if dirty:
        body += ["", "Uncommitted changes built in:", *(f"    {name}" for name in dirty)]
    return "\n".join([*body, "", f"Source-commit: {source}", TRAILER, ""])


# --- the release --------------------------------------------------------------------------------


def release(
    branch: str = "student",
    repo_root: Path = ROOT,
    *,
    allow_dirty: bool = False,
    remote: str | None = None,
    progress=print,
) -> Release:
    """Build the student edition of the checkout at ``repo_root`` and commit it to ``branch``
    (see the module's docstring); the work tree, index and current branch stay as they are."""
    root = Path(repo_root)
    if not root.is_dir() or git(root, "rev-parse", "--git-dir", check=False) is None:
        raise ReleaseError(
            f"not a git repository: {root} (release commits to a branch of the course's "
            "repository; run it in a clone)"
        )
    source = commit_of(root, "HEAD")
    if source is None:
        raise ReleaseError(f"{root} has no commit yet: commit the course first, then release")
    source_branch = git(root, "rev-parse", "--abbrev-ref", "HEAD")
    branch = check_branch(root, branch)
    remote = pick_remote(root, remote)
    local = commit_of(root, f"refs/heads/{branch}")
    tracking = commit_of(root, f"refs/remotes/{remote}/{branch}") if remote else None
    for name, tip in ((branch, local), (f"{remote}/{branch}", tracking)):
        if tip is not None:
            made_by_release(root, name, tip, source_branch)
    elsewhere = checked_out_in(root, branch) if local else None
    if elsewhere is not None:  # moving the branch would leave that work tree behind it
        raise ReleaseError(
            f"{branch} is checked out in {elsewhere}; release will not move it under that work "
            "tree: check out another branch there first"
        )
    parent = local
    if tracking is not None and tracking != local:
        if local is None or is_ancestor(root, local, tracking):
            parent = tracking
        elif not is_ancestor(root, tracking, local):
            raise ReleaseError(
                f"{branch} and {remote}/{branch} have diverged (releases from another clone?): "
                f"look at both (git log {branch} {remote}/{branch}); to keep the remote's, "
                f"git branch -f {branch} {remote}/{branch}, then release again"
            )

    ed = load_editions(root)
    dirty = uncommitted(root, sources(ed, root))
    if dirty and not allow_dirty:
        more = f" and {len(dirty) - 3} more" if len(dirty) > 3 else ""
        raise ReleaseError(
            f"uncommitted changes to what the student edition is built from "
            f"({', '.join(dirty[:3])}{more}): commit them first, so that students get a "
            "commit anyone can rebuild, or give --allow-dirty"
        )
    git_dir = git(root, "rev-parse", "--absolute-git-dir")
    with tempfile.TemporaryDirectory(prefix="course-release-") as tmp:
        out = Path(tmp) / "edition"
        build(ed, out, progress)
        env = _env(GIT_INDEX_FILE=str(Path(tmp) / "index"))
        plumbing = [f"--git-dir={git_dir}", f"--work-tree={out}", "-c", "core.autocrlf=false"]
        # --force: the tree is exactly the folder, whatever .gitignore or excludes say
        git(root, *plumbing, "add", "--all", "--force", ".", env=env, cwd=out)
        tree = git(root, *plumbing, "write-tree", env=env, cwd=out)
    repo = link_repo(root, remote)
    base = Release(branch, parent or "", parent, source, False, remote, repo, dirty)
    if parent is not None and git(root, "rev-parse", f"{parent}^{{tree}}") == tree:
        if local != parent:  # the remote's release is this edition: the branch catches up
            git(root, "update-ref", f"refs/heads/{branch}", parent, local or "")
        return base
    date = git(root, "log", "-1", "--format=%cd", "--date=raw", source)
    env = _env(GIT_AUTHOR_DATE=date, GIT_COMMITTER_DATE=date)
    parents = ["-p", parent] if parent else []
    text = message(source, source_branch, dirty, ed)
    tip = git(root, "commit-tree", tree, *parents, "-F", "-", env=env, stdin=text)
    reason = f"course.py release: student edition of {source[:7]}"
    git(root, "update-ref", "-m", reason, f"refs/heads/{branch}", tip, local or "")
    return base._replace(tip=tip, created=True)


# --- command line -------------------------------------------------------------------------------


def report(r: Release) -> str:
    """What to tell the instructor: what happened, then the commands that hand it out."""
    built = f"the student edition of {r.source[:7]}" + (" + uncommitted changes" if r.dirty else "")
    if not r.created:
        head = f"branch {r.branch} already holds {built} ({r.tip[:7]}): no new commit"
        then = "if you have not pushed it yet:"
    else:
        first = (
            f"its parent is the previous release {r.parent[:7]}"
            if r.parent
            else "the branch's first commit, a history of its own"
        )
        head = f"committed {built} to branch {r.branch}: {r.tip[:7]} ({first})"
        then = "to hand it out:"
    push = [f"    git push {r.remote} {r.branch}"]
    if r.remote is None:
        push = [
            "    git remote add origin https://github.com/OWNER/REPOSITORY   # no remote yet",
            f"    git push origin {r.branch}",
        ]
    link = f"    python3 course.py hub-link HUB_URL --branch {r.branch}"
    if r.repo:
        link += f" --repo {r.repo}"
    return "\n".join([head, then, *push, link])


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog=PROG,
        description="Build the student edition (notebooks without worked solutions, speaker "
        "notes and instructor-only cells; rotlib; README; environment.yml; pyproject.toml) and "
        "commit it to a branch of this repository that has a history of its own, without "
        "touching your work tree, index or current branch. Nothing is pushed: the command "
        "prints the git push to run and the hub-link command for the nbgitpuller link.",
    )
    p.add_argument(
        "--branch",
        default="student",
        help="the branch students get (default: student); created on the first release, never "
        "one that shares history with your branch",
    )
    p.add_argument(
        "--remote",
        metavar="NAME",
        help="the remote of the students' repository, whose copy of the branch a release "
        "continues (default: origin, or the only remote)",
    )
    p.add_argument(
        "--allow-dirty",
        action="store_true",
        help="release uncommitted changes to the notebooks, rotlib or the edition's files "
        "(refused otherwise); the commit message names them",
    )
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(sys.argv[1:] if argv is None else argv)
    try:
        done = release(
            args.branch, ROOT, allow_dirty=args.allow_dirty, remote=args.remote, progress=print
        )
    except ReleaseError as exc:
        print(f"{PROG}: {exc}", file=sys.stderr)
        return 2
    print(report(done))
    return 0


if __name__ == "__main__":
    sys.exit(main())
