"""The nbgitpuller link that hands this course out on a JupyterHub.

    python3 course.py release       # first: commit the student edition to the branch student
    git push origin student
    python3 course.py hub-link https://hub.example.edu/
    python3 course.py hub-link https://hub.example.edu/ --branch spring-2027
    python3 course.py hub-link https://hub.example.edu/ --repo https://github.com/jane/rotations-course

A student who clicks the link logs in to the hub (if not logged in yet), gets their server
started, and nbgitpuller clones the branch into their home (first click) or merges the
instructor's new commits into their copy (later clicks, keeping the student's edits), then opens
``notebooks/00_index.ipynb`` in JupyterLab.

The branch is ``student`` unless ``--branch`` says otherwise: the student edition (no worked
solutions, no speaker notes) that ``course.py release`` commits, with a history of its own
(tools/release.py says why). A link to ``main`` would hand out the answer key.

The link is ``HUB/hub/user-redirect/git-pull?repo=...&urlpath=...&branch=...&targetpath=...``:
``user-redirect`` sends each student to their own server; ``targetpath`` names the folder the
course is cloned into (the repository's name, without ``.git``) and ``urlpath`` opens the index
notebook inside that folder. Every value is percent-encoded.

The repository is the ``origin`` remote of this checkout (an SSH remote is turned into its public
https address, and credentials in a remote URL are dropped), or ``--repo``. A repository on this
machine (a path, a ``file://`` URL) is refused: no student's server can reach it. Only the hub
test, whose hub runs on the same machine as its bare repository, passes
``--allow-local-repo``.

``--path`` must be in what the students get, or the link would open a missing file: it is looked
up in the branch if this checkout has it (``git cat-file -e BRANCH:PATH``, so after a release,
exactly what was committed), else in the student edition that tools/editions.py would build from
this checkout (a branch that is only on the remote, or not released yet).

Bad input raises :class:`HubLinkError` with a one-line message; ``main`` prints it and exits
with 2.
"""

from __future__ import annotations

import argparse
import difflib
import importlib.util
import posixpath
import re
import subprocess
import sys
from pathlib import Path, PurePosixPath
from urllib.parse import quote, urlsplit, urlunsplit

ROOT = Path(__file__).resolve().parent.parent
INDEX = "notebooks/00_index.ipynb"
BRANCH = "student"  # what `course.py release` commits to
GIT_S = 30
# JupyterHub's own routes: a URL copied from the browser ("https://hub.example.edu/hub/login",
# ".../user/jane/lab") is cut back to the hub's address in front of them
_HUB_ROUTE = "hub"
_USER_ROUTE = "user"
_SCP_LIKE = re.compile(r"^(?:[\w.+-]+@)?(?P<host>[\w.-]+\.[\w.-]+):(?!//)(?P<path>[^\s]+)$")
_BRANCH_BAD = re.compile(r"[\s~^:?*\[\\]|\.\.|@\{|//|^[/.-]|[/.]$|\.lock$")


class HubLinkError(ValueError):
    """A bad hub URL, repository URL, branch or path, said in one line."""


# --- validation ---------------------------------------------------------------------------------


def hub_base(hub_url: str) -> str:
    """The hub's address, normalised to end in ``/``: ``https://hub.example.edu/``.

    Accepts the address a student types in (``https://hub.example.edu``), a prefix the hub is
    served under (``https://example.edu/jupyter/``), or a URL copied from the browser on that hub
    (``.../hub/login``, ``.../user/jane/lab/tree/x.ipynb``), which is cut back in front of
    JupyterHub's ``hub`` or ``user`` route.
    """
    text = (hub_url or "").strip()
    if not text:
        raise HubLinkError(
            "no hub URL given: give the hub's address, e.g. https://hub.example.edu/"
        )
    if re.search(r"\s", text):
        raise HubLinkError(f"the hub URL contains white space: {hub_url!r}")
    if "://" not in text:
        guess = "https://" + text.lstrip("/")
        raise HubLinkError(
            f"the hub URL needs its scheme: {text!r} is not a URL; did you mean {guess}/ ?"
        )
    parts = urlsplit(text)
    if parts.scheme.lower() not in ("http", "https"):
        raise HubLinkError(
            f"the hub URL must start with https:// (or http://), not {parts.scheme}://: {text}"
        )
    if not parts.hostname:
        raise HubLinkError(f"the hub URL has no host name: {text}")
    try:
        parts.port  # noqa: B018 -- raises ValueError on a bad port
    except ValueError:
        raise HubLinkError(f"the hub URL has a bad port number: {text}") from None
    if parts.username is not None or parts.password is not None:
        raise HubLinkError(
            "the hub URL contains a user name or password; the link goes to every student, "
            f"give the hub's address only: {parts.scheme}://{parts.hostname}/"
        )
    if parts.query or parts.fragment:
        raise HubLinkError(
            f"the hub URL has a query or fragment ('?' or '#'); give the hub's address only: {text}"
        )
    segments = [s for s in parts.path.split("/") if s]
    for i, seg in enumerate(segments):
        if seg == _HUB_ROUTE or (seg == _USER_ROUTE and i + 1 < len(segments)):
            segments = segments[:i]
            break
    path = "/" + "".join(s + "/" for s in segments)
    return urlunsplit((parts.scheme.lower(), parts.netloc.lower(), path, "", ""))


def is_local(text: str) -> bool:
    """A repository on this machine: a ``file:`` URL, or a path (not ``scheme://``)."""
    if text.lower().startswith("file:"):
        return True
    if "://" in text:
        return False
    return text.startswith(("/", "./", "../", "~")) or text in (".", "..") or Path(text).exists()


LOCAL = (
    "is a repository on this machine, which no student's server can reach: push the student "
    "branch to a public repository and give its address, e.g. --repo https://github.com/OWNER/REPO"
)


def repo_url(repo: str, allow_local: bool = False) -> str:
    """The repository URL as a student's server will clone it (https, http or git; a path or
    file URL only with ``allow_local``, for tests)."""
    text = (repo or "").strip()
    if not text:
        raise HubLinkError("no repository URL given (--repo https://github.com/OWNER/REPO)")
    if re.search(r"\s", text):
        raise HubLinkError(f"the repository URL contains white space: {repo!r}")
    if _SCP_LIKE.match(text) or text.startswith("ssh://"):
        raise HubLinkError(
            f"{text} is an SSH address, which a student's server cannot clone (it has no SSH "
            "key): give the public https:// address, e.g. https://github.com/OWNER/REPO"
        )
    if is_local(text):
        if not allow_local:
            raise HubLinkError(f"{text} {LOCAL}")
        if not text.lower().startswith("file:"):
            return Path(text).expanduser().absolute().as_uri()
    if "://" not in text:
        raise HubLinkError(
            f"not a repository URL: {text!r}; give e.g. https://github.com/OWNER/REPO"
        )
    parts = urlsplit(text)
    scheme = parts.scheme.lower()
    if scheme not in ("https", "http", "git", "file"):
        raise HubLinkError(f"the repository URL must be https://, not {scheme}://: {text}")
    if scheme != "file" and not parts.hostname:
        raise HubLinkError(f"the repository URL has no host name: {text}")
    if parts.username is not None or parts.password is not None:
        raise HubLinkError(
            "the repository URL contains a user name or token; the link goes to every student, "
            "give the public address (the repository must be public, or the hub must hold the "
            "credentials)"
        )
    if parts.query or parts.fragment:
        raise HubLinkError(f"the repository URL has a query or fragment ('?' or '#'): {text}")
    if not clone_folder(text):
        raise HubLinkError(f"the repository URL names no repository: {text}")
    return text


def public_url(remote: str) -> str:
    """A git remote as the public address students clone: SSH forms become https, and a user
    name or token in an https remote is dropped."""
    text = remote.strip()
    m = _SCP_LIKE.match(text)
    if m:  # git@github.com:OWNER/REPO.git
        return f"https://{m['host']}/{m['path'].lstrip('/')}"
    parts = urlsplit(text)
    if parts.scheme == "ssh":  # ssh://git@github.com/OWNER/REPO.git
        return urlunsplit(("https", parts.hostname or "", parts.path, "", ""))
    if parts.scheme in ("http", "https") and (parts.username or parts.password):
        host = parts.hostname or ""
        netloc = host if parts.port is None else f"{host}:{parts.port}"
        return urlunsplit((parts.scheme, netloc, parts.path, parts.query, parts.fragment))
    return text


def clone_folder(repo: str) -> str:
    """The folder nbgitpuller clones into: the repository's name without ``.git``."""
    name = urlsplit(repo).path.rstrip("/").rsplit("/", 1)[-1]
    return name[: -len(".git")] if name.endswith(".git") else name


def check_branch(branch: str) -> str:
    text = (branch or "").strip()
    if not text or _BRANCH_BAD.search(text):
        raise HubLinkError(f"not a git branch name: {branch!r}")
    return text


def _git(root: Path, *args: str) -> str | None:
    """``git -C root ARGS``: its output, or None if git failed (or is missing)."""
    try:
        done = subprocess.run(
            ["git", "-C", str(root), *args], capture_output=True, text=True, timeout=GIT_S
        )
    except (OSError, subprocess.TimeoutExpired):
        return None
    return done.stdout if done.returncode == 0 else None


def edition_paths() -> set[str]:
    """Every file and folder of the student edition that tools/editions.py builds from this
    checkout (without building it)."""
    spec = importlib.util.spec_from_file_location("_hub_link_editions", ROOT / "tools/editions.py")
    ed = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(ed)
    try:
        notebooks = ed.notebook_paths()
    except ed.BuildError:
        notebooks = []
    names = {"README.md", "notebooks", *ed.STUDENT_FILES}
    names |= {f"notebooks/{p.name}" for p in notebooks}
    names |= {f"notebooks/{name}" for name in ed.NOTEBOOK_FILES}
    for tree in ed.STUDENT_TREES:
        for p in [ed.ROOT / tree, *sorted((ed.ROOT / tree).rglob("*"))]:
            rel = p.relative_to(ed.ROOT)
            skip = any(part in ed.SKIP_NAMES or part.endswith(".egg-info") for part in rel.parts)
            if not skip and p.suffix not in (".pyc", ".pyo"):
                names.add(rel.as_posix())
    return names


def check_in_edition(path: str, branch: str, root: Path = ROOT) -> str:
    """``path`` if the students get it: in ``branch`` of the checkout at ``root`` if it has that
    branch, else in the student edition this checkout builds; a one-line error if not."""
    ref = f"refs/heads/{branch}"
    if _git(root, "rev-parse", "--verify", "--quiet", ref + "^{commit}") is not None:
        if _git(root, "cat-file", "-e", f"{ref}:{path}") is not None:
            return path
        names = (_git(root, "ls-tree", "-r", "-t", "--name-only", ref) or "").splitlines()
        where = f"branch {branch} of {root}"
    else:
        names = edition_paths()
        if path in names:
            return path
        where = f"the student edition of {ROOT} (no branch {branch} here to look in)"
    notebooks = sorted(n for n in names if n.endswith(".ipynb"))
    guess = difflib.get_close_matches(path, notebooks, n=1, cutoff=0.6)
    hint = f"did you mean {guess[0]}?" if guess else f"e.g. {INDEX}"
    raise HubLinkError(f"--path {path} is not in {where}: give a notebook it holds, {hint}")


def check_path(path: str) -> str:
    """A notebook or folder inside the repository, as a relative POSIX path."""
    text = (path or "").strip().replace("\\", "/")
    norm = posixpath.normpath(text) if text else ""
    if not norm or norm == "." or norm.startswith(("/", "../")) or norm == "..":
        raise HubLinkError(f"the path to open must lie inside the repository: {path!r}")
    return PurePosixPath(norm).as_posix()


# --- the link -----------------------------------------------------------------------------------


def origin_url(root: Path = ROOT, allow_local: bool = False) -> str:
    """The public URL of this checkout's git remote (``origin``, or its only remote)."""
    try:
        names = subprocess.run(
            ["git", "-C", str(root), "remote"], capture_output=True, text=True, timeout=30
        )
    except (OSError, subprocess.TimeoutExpired) as exc:
        raise HubLinkError(
            f"could not run git to find the repository's URL ({exc}); "
            "give it with --repo https://github.com/OWNER/REPO"
        ) from None
    remotes = names.stdout.split() if names.returncode == 0 else []
    if not remotes:
        raise HubLinkError(
            f"{root} has no git remote to take the repository URL from; give it with "
            "--repo https://github.com/OWNER/REPO"
        )
    name = "origin" if "origin" in remotes else remotes[0] if len(remotes) == 1 else None
    if name is None:
        raise HubLinkError(
            f"{root} has several git remotes and none is called origin ({', '.join(remotes)}); "
            "give the repository with --repo URL"
        )
    url = subprocess.run(
        ["git", "-C", str(root), "remote", "get-url", name],
        capture_output=True,
        text=True,
        timeout=30,
    ).stdout.strip()
    if is_local(url) and not allow_local:
        raise HubLinkError(f"the git remote {name} of {root}, {url}, {LOCAL}")
    return repo_url(public_url(url), allow_local)


def hub_link(
    hub_url: str,
    repo: str | None = None,
    branch: str = BRANCH,
    path: str = INDEX,
    *,
    root: Path = ROOT,
    allow_local_repo: bool = False,
) -> str:
    """The nbgitpuller link that clones (or updates) ``repo`` at ``branch`` into each student's
    home on the hub at ``hub_url`` and opens ``path`` (a file of the edition) in JupyterLab.
    ``repo`` defaults to the git remote of the checkout at ``root``, whose ``branch`` (if it has
    one) ``path`` is looked up in. ``allow_local_repo``: for tests, a repository on this machine.

    >>> hub_link("https://hub.example.edu", "https://github.com/jane/rotations-course")
    'https://hub.example.edu/hub/user-redirect/git-pull?repo=https%3A%2F%2Fgithub.com%2Fjane%2Frotations-course&urlpath=lab%2Ftree%2Frotations-course%2Fnotebooks%2F00_index.ipynb&branch=student&targetpath=rotations-course'
    """
    base = hub_base(hub_url)
    if repo is not None:
        url = repo_url(repo, allow_local_repo)
    else:
        url = origin_url(root, allow_local_repo)
    branch = check_branch(branch)
    folder = clone_folder(url)
    target = f"lab/tree/{folder}/{check_in_edition(check_path(path), branch, root)}"
    query = "&".join(
        f"{key}={quote(value, safe='')}"
        for key, value in (
            ("repo", url),
            ("urlpath", target),
            ("branch", branch),
            ("targetpath", folder),
        )
    )
    return f"{base}hub/user-redirect/git-pull?{query}"


# --- command line -------------------------------------------------------------------------------

DESCRIPTION = (
    "Print the nbgitpuller link that hands the course out on a JupyterHub: a student who clicks "
    "it gets the student branch (made by `course.py release`, then pushed) cloned into their "
    "home on the hub (later clicks merge the instructor's new releases and keep the student's "
    "edits) and notebooks/00_index.ipynb opened in JupyterLab. HUB_URL is the hub's address "
    "(https://hub.example.edu/). The repository is this checkout's git remote (origin), or "
    "--repo; it must be one the students' servers can clone (public, not on this machine). The "
    "hub's single-user image needs nbgitpuller (environment.yml has it). See docs/instructors.md, "
    "'Teaching with a JupyterHub'."
)


def parser(prog: str = "course.py hub-link") -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog=prog, description=DESCRIPTION)
    p.add_argument(
        "hub_url", metavar="HUB_URL", help="the hub's address, e.g. https://hub.example.edu/"
    )
    p.add_argument(
        "--branch",
        default=BRANCH,
        help=f"the branch students get (default: {BRANCH}, the student edition that "
        "`course.py release` commits: no worked solutions, no speaker notes)",
    )
    p.add_argument(
        "--repo",
        metavar="URL",
        help="the repository's public URL (default: this checkout's git remote)",
    )
    p.add_argument(
        "--path",
        default=INDEX,
        help=f"the notebook to open, relative to the repository (default: {INDEX}); it must be "
        "in the branch (checked in this checkout's branch if it has one, else in the student "
        "edition this checkout builds)",
    )
    p.add_argument(
        "--allow-local-repo",
        action="store_true",
        help="for tests: a repository on this machine (a path or file:// URL), which the "
        "students' servers of a real hub cannot reach",
    )
    return p


def main(argv: list[str] | None = None, prog: str = "course.py hub-link") -> int:
    args = parser(prog).parse_args(sys.argv[1:] if argv is None else argv)
    try:
        link = hub_link(
            args.hub_url,
            repo=args.repo,
            branch=args.branch,
            path=args.path,
            allow_local_repo=args.allow_local_repo,
        )
    except HubLinkError as exc:
        print(f"{prog}: {exc}", file=sys.stderr)
        return 2
    print(link)
    return 0


if __name__ == "__main__":
    sys.exit(main())
