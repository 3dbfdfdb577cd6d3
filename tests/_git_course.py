"""A throw-away git repository of the course, for the tests that hand it out (test_release,
test_hub): every git command of theirs runs in one of these, never in this checkout; and
:func:`leaks`, what of the answer key a student's home holds.

The repository holds this checkout's files as they are now (tracked and untracked, without what
.gitignore leaves out), committed as ``main``: the tests check the course in front of them,
committed or not. Git runs with a test identity and fixed dates, and without the user's and the
system's git configuration (a global ``commit.gpgsign`` or hook path must not reach the tests).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DATE = "1767225600 +0100"  # 2026-01-01 01:00 +01:00: every commit of a test has this date


def git_env(home: Path) -> dict[str, str]:
    """The environment for git in a test: its own (empty) global configuration in ``home``."""
    home.mkdir(parents=True, exist_ok=True)
    (home / "gitconfig").touch()
    env = {k: v for k, v in os.environ.items() if not k.startswith("GIT_")}
    return {
        **env,
        "GIT_CONFIG_GLOBAL": str(home / "gitconfig"),
        "GIT_CONFIG_NOSYSTEM": "1",
        "GIT_AUTHOR_NAME": "Instructor",
        "GIT_AUTHOR_EMAIL": "instructor@example.edu",
        "GIT_COMMITTER_NAME": "Instructor",
        "GIT_COMMITTER_EMAIL": "instructor@example.edu",
        "GIT_AUTHOR_DATE": DATE,
        "GIT_COMMITTER_DATE": DATE,
    }


def git(repo: Path, *args: str, env: dict[str, str], check: bool = True) -> str | None:
    """``git -C repo ARGS``: its output, stripped; if it fails, an assertion error (``check``)
    or None."""
    done = subprocess.run(
        ["git", "-C", str(repo), *args], capture_output=True, text=True, env=env, timeout=120
    )
    if done.returncode != 0:
        assert not check, f"git {' '.join(args)}: {done.stderr}"
        return None
    return done.stdout.strip()


def course_repo(dest: Path, env: dict[str, str]) -> Path:
    """``dest``: a new repository with this checkout's files committed as ``main``."""
    listed = subprocess.run(
        ["git", "-C", str(ROOT), "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
        capture_output=True,
        check=True,
        timeout=120,
    ).stdout.decode()
    for name in filter(None, listed.split("\0")):
        src = ROOT / name
        if src.is_file():  # a tracked file deleted in the work tree is not copied
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / name)
    git(dest, "init", "-q", "-b", "main", env=env)
    git(dest, "add", "-A", env=env)
    git(dest, "commit", "-q", "-m", "The course", env=env)
    return dest


def leaks(home: Path, instructor: Path, env: dict[str, str]) -> list[str]:
    """What of the answer key a student received in ``home``: a notebook cell tagged solution
    or instructor, a speaker note or the text "worked solution"; the text of any solution,
    speaker note or instructor cell of the notebooks in ``instructor`` (the source's checkout)
    in any file; main's commit (the source, in git's packed objects) in a clone."""
    hidden = [
        "".join(c["source"]).strip()
        for path in sorted((instructor / "notebooks").glob("*.ipynb"))
        for c in json.loads(path.read_text(encoding="utf-8"))["cells"]
        if {"solution", "instructor"} & set(c["metadata"].get("tags", []))
        or c["metadata"].get("slideshow", {}).get("slide_type") == "notes"
    ]
    found = []
    for path in sorted(p for p in home.rglob("*") if p.is_file() and not p.is_symlink()):
        try:
            text = path.read_text(encoding="utf-8")
        except (UnicodeDecodeError, OSError):
            continue  # binary: git's packed objects are checked below
        texts = [text]
        if path.suffix == ".ipynb":
            cells = json.loads(text)["cells"]
            texts = ["".join(c["source"]) for c in cells]
            for n, c in enumerate(cells):
                meta = c.get("metadata", {})
                if {"solution", "instructor"} & set(meta.get("tags", [])):
                    found.append(f"{path} cell {n}: tagged {meta['tags']}")
                if meta.get("slideshow", {}).get("slide_type") == "notes":
                    found.append(f"{path} cell {n}: a speaker note")
                if "worked solution" in texts[n].lower():
                    found.append(f"{path} cell {n}: 'worked solution'")
        found += [f"{path}: {h[:60]!r}" for h in hidden for t in texts if h in t]
    main = git(instructor, "rev-parse", "main", env=env)
    for clone in {p.parent for p in home.rglob(".git")}:
        refs = git(clone, "for-each-ref", "--format=%(refname)", env=env).split()
        has_main = git(clone, "cat-file", "-e", main, env=env, check=False) is not None
        if has_main or any(r.endswith("/main") for r in refs):
            found.append(f"{clone} holds main, the source ({refs})")
    return found
