"""tools/hub_link.py: the nbgitpuller link for a JupyterHub, and its one-line errors.

The link is checked the way nbgitpuller reads it (tornado decodes the query like
``urllib.parse.parse_qs``): every value must come back exactly, whatever characters the
repository URL holds. It hands out the student branch by default, refuses a repository on this
machine (unless a test says so) and a ``--path`` that the students would not get.
tests/test_hub.py follows the link on a real hub.
"""

from __future__ import annotations

import importlib.util
import re
import subprocess
import sys
from pathlib import Path
from urllib.parse import parse_qs, urlsplit

import pytest

ROOT = Path(__file__).resolve().parent.parent
SCRIPT = ROOT / "tools" / "hub_link.py"
REPO = "https://github.com/jane/rotations-course"


def _load():
    spec = importlib.util.spec_from_file_location("hub_link", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


hl = _load()


def parts(link: str) -> tuple[str, dict[str, str]]:
    """The link's address (before ``?``) and its parameters, decoded as the server decodes them;
    every parameter exactly once."""
    split = urlsplit(link)
    query = parse_qs(split.query, keep_blank_values=True, strict_parsing=True)
    assert all(len(v) == 1 for v in query.values()), query
    return split._replace(query="").geturl(), {k: v[0] for k, v in query.items()}


# --- the link -----------------------------------------------------------------------------------


def test_link_opens_the_index_of_the_clone_in_jupyterlab():
    address, query = parts(hl.hub_link("https://hub.example.edu/", REPO))
    assert address == "https://hub.example.edu/hub/user-redirect/git-pull"
    assert query == {
        "repo": REPO,
        "urlpath": "lab/tree/rotations-course/notebooks/00_index.ipynb",
        "branch": "student",
        "targetpath": "rotations-course",
    }


def test_clone_folder_drops_dot_git_and_urlpath_follows_it():
    # nbgitpuller's own default folder would keep ".git"; the link names the folder explicitly
    _, query = parts(hl.hub_link("https://hub.example.edu", REPO + ".git/"))
    assert query["targetpath"] == "rotations-course"
    assert query["urlpath"].startswith("lab/tree/rotations-course/")
    assert query["repo"] == REPO + ".git/"


@pytest.mark.parametrize("branch", ["main", "spring-2027", "teaching/2027", "v1.2"])
def test_branch_is_in_the_link(branch):
    _, query = parts(hl.hub_link("https://hub.example.edu/", REPO, branch=branch))
    assert query["branch"] == branch


def test_default_branch_is_the_student_branch_release_makes():
    # the link is for students: main holds the worked solutions and the speaker notes
    _, query = parts(hl.hub_link("https://hub.example.edu/", REPO))
    assert query["branch"] == "student"
    assert hl.parser().parse_args(["https://hub.example.edu/"]).branch == "student"
    branch_help = next(a.help for a in hl.parser()._actions if "--branch" in a.option_strings)
    assert "course.py release" in branch_help and "student" in branch_help


@pytest.mark.parametrize(
    "repo",
    [
        "https://git.example.edu/teaching/rotations+quaternions",  # '+' would decode as a space
        "https://git.example.edu/a&b=c/rotations-course",  # '&' and '=' would split the query
        "https://git.example.edu/%7Ejane/rotations-course",  # '%' would be decoded twice
        "file:///srv/git+server/rotations-course.git",
    ],
)
def test_repository_url_survives_any_characters(repo):
    local = repo.startswith("file:")
    link = hl.hub_link("https://hub.example.edu/", repo, allow_local_repo=local)
    _, query = parts(link)
    assert query["repo"] == repo
    assert set(query) == {"repo", "urlpath", "branch", "targetpath"}
    assert " " not in link


def test_path_to_open():
    _, query = parts(hl.hub_link("https://h.edu", REPO, path="notebooks/07_interpolation.ipynb"))
    assert query["urlpath"] == "lab/tree/rotations-course/notebooks/07_interpolation.ipynb"
    _, query = parts(hl.hub_link("https://h.edu", REPO, path="./notebooks//00_index.ipynb"))
    assert query["urlpath"] == "lab/tree/rotations-course/notebooks/00_index.ipynb"


@pytest.mark.parametrize(
    ("given", "base"),
    [
        ("https://hub.example.edu", "https://hub.example.edu/"),
        ("  https://hub.example.edu/  ", "https://hub.example.edu/"),
        ("HTTPS://Hub.Example.EDU/", "https://hub.example.edu/"),
        ("http://127.0.0.1:8000", "http://127.0.0.1:8000/"),
        ("https://example.edu/jupyter", "https://example.edu/jupyter/"),
        ("https://example.edu/jupyter/", "https://example.edu/jupyter/"),
        # copied from the browser on the hub
        ("https://hub.example.edu/hub/login", "https://hub.example.edu/"),
        ("https://hub.example.edu/hub/", "https://hub.example.edu/"),
        ("https://example.edu/jupyter/hub/home", "https://example.edu/jupyter/"),
        ("https://hub.example.edu/user/jane/lab/tree/x.ipynb", "https://hub.example.edu/"),
    ],
)
def test_hub_address(given, base):
    assert hl.hub_base(given) == base
    address, _ = parts(hl.hub_link(given, REPO))
    assert address == base + "hub/user-redirect/git-pull"


# --- bad input: one line each -------------------------------------------------------------------


@pytest.mark.parametrize(
    ("hub", "says"),
    [
        ("", "no hub URL"),
        ("hub.example.edu", "did you mean https://hub.example.edu"),
        ("ftp://hub.example.edu/", "https://"),
        ("https://", "no host"),
        ("https:///hub", "no host"),
        ("https://hub.example.edu:99999/", "port"),
        ("https://hub.example.edu:http/", "port"),
        ("https://jane:secret@hub.example.edu/", "password"),
        ("https://hub.example.edu/?next=/hub", "query"),
        ("https://hub.example.edu/#top", "fragment"),
        ("https://hub.example.edu/my hub", "white space"),
    ],
)
def test_bad_hub_url(hub, says):
    with pytest.raises(hl.HubLinkError) as info:
        hl.hub_link(hub, REPO)
    message = str(info.value)
    assert says in message and "\n" not in message


@pytest.mark.parametrize(
    ("repo", "says"),
    [
        ("", "no repository"),
        ("git@github.com:jane/rotations-course.git", "SSH"),
        ("ssh://git@github.com/jane/rotations-course.git", "SSH"),
        ("github.com/jane/rotations-course", "not a repository URL"),
        ("ftp://example.edu/x.git", "https://"),
        ("https://jane:ghp_token@github.com/jane/rotations-course", "token"),
        ("https://github.com/jane/rotations-course?tab=readme", "query"),
        ("https:///jane/x", "no host"),
        ("https://github.com/", "names no repository"),
    ],
)
def test_bad_repository(repo, says):
    with pytest.raises(hl.HubLinkError) as info:
        hl.hub_link("https://hub.example.edu/", repo)
    assert says in str(info.value) and "\n" not in str(info.value)


@pytest.mark.parametrize("branch", ["", "a b", "x..y", "-x", "x.lock", "a:b", "x/"])
def test_bad_branch(branch):
    with pytest.raises(hl.HubLinkError, match="branch"):
        hl.hub_link("https://hub.example.edu/", REPO, branch=branch)


@pytest.mark.parametrize("path", ["", ".", "/etc/passwd", "../other/x.ipynb", "a/../../x"])
def test_bad_path(path):
    with pytest.raises(hl.HubLinkError, match="inside the repository"):
        hl.hub_link("https://hub.example.edu/", REPO, path=path)


@pytest.mark.parametrize(
    "repo",
    ["/srv/git/course.git", "file:///srv/git/course.git", "./course.git", "~/course.git", "."],
)
def test_repository_on_this_machine_is_refused(repo):
    with pytest.raises(hl.HubLinkError) as info:
        hl.hub_link("https://hub.example.edu/", repo)
    message = str(info.value)
    assert "on this machine" in message and "https://" in message and "\n" not in message


def test_local_repository_only_for_tests(tmp_path, capsys):
    # the hub test's hub runs on the same machine as its bare repository: it says so
    _, query = parts(hl.hub_link("https://h.edu/", str(tmp_path / "c.git"), allow_local_repo=True))
    assert query["repo"] == (tmp_path / "c.git").as_uri()
    assert query["targetpath"] == "c"
    argv = ["https://h.edu/", "--repo", str(tmp_path / "c.git")]
    assert hl.main(argv) == 2
    err = capsys.readouterr().err
    assert "on this machine" in err and err.count("\n") == 1
    assert hl.main([*argv, "--allow-local-repo"]) == 0
    assert capsys.readouterr().out.strip() == hl.hub_link(
        "https://h.edu/", str(tmp_path / "c.git"), allow_local_repo=True
    )
    allow = next(a.help for a in hl.parser()._actions if "--allow-local-repo" in a.option_strings)
    assert allow.startswith("for tests: a repository on this machine")


# --- --path: a file the students get ------------------------------------------------------------


def _commit(repo: Path, branch: str, files: list[str]) -> None:
    """Commit empty ``files`` to ``branch`` of ``repo`` (an orphan branch, as release makes)."""
    git = ["git", "-C", str(repo), "-c", "user.name=T", "-c", "user.email=t@example.edu"]
    subprocess.run([*git, "checkout", "-q", "--orphan", branch], check=True, timeout=60)
    for name in files:
        (repo / name).parent.mkdir(parents=True, exist_ok=True)
        (repo / name).write_text("{}\n")
    subprocess.run([*git, "add", *files], check=True, timeout=60)
    subprocess.run([*git, "commit", "-q", "-m", "release"], check=True, timeout=60)


def test_path_is_looked_up_in_the_branch_if_the_checkout_has_it(tmp_path):
    root = _git_repo(tmp_path)
    _commit(root, "student", [hl.INDEX, "notebooks/05_quaternion_algebra.ipynb"])
    link = hl.hub_link(
        "https://h.edu/", REPO, path="notebooks/05_quaternion_algebra.ipynb", root=root
    )
    assert parts(link)[1]["urlpath"].endswith("/notebooks/05_quaternion_algebra.ipynb")
    # in this checkout's notebooks, but not in what the branch holds
    with pytest.raises(hl.HubLinkError) as info:
        hl.hub_link("https://h.edu/", REPO, path="notebooks/07_interpolation.ipynb", root=root)
    assert f"not in branch student of {root}" in str(info.value)
    # a branch the checkout does not have: the edition this checkout builds
    hl.hub_link("https://h.edu/", REPO, "fall", path="notebooks/07_interpolation.ipynb", root=root)


@pytest.mark.parametrize(
    "path", ["notebooks", "notebooks/rise.css", "README.md", "rotlib/__init__.py", "LICENSE"]
)
def test_path_in_the_student_edition(tmp_path, path):
    root = _git_repo(tmp_path)  # no branch student: the edition tools/editions.py builds
    link = hl.hub_link("https://h.edu/", REPO, path=path, root=root)
    assert parts(link)[1]["urlpath"] == f"lab/tree/rotations-course/{path}"


@pytest.mark.parametrize(
    ("path", "says"),
    [
        ("notebooks/07_interpolaton.ipynb", "did you mean notebooks/07_interpolation.ipynb?"),
        ("notebooks/7_interpolation.ipynb", "did you mean notebooks/07_interpolation.ipynb?"),
        ("tools/editions.py", "e.g. notebooks/00_index.ipynb"),  # in the source only
        ("CONTRIBUTING.md", "not in the student edition"),
    ],
)
def test_path_not_in_the_student_edition(tmp_path, path, says):
    with pytest.raises(hl.HubLinkError) as info:
        hl.hub_link("https://h.edu/", REPO, path=path, root=_git_repo(tmp_path))
    message = str(info.value)
    assert message.startswith(f"--path {path} is not in ") and says in message
    assert "\n" not in message


# --- the repository from the git remote ---------------------------------------------------------


def _git_repo(tmp_path: Path, *remotes: tuple[str, str]) -> Path:
    repo = tmp_path / "checkout"
    subprocess.run(["git", "init", "-q", str(repo)], check=True, timeout=60)
    for name, url in remotes:
        subprocess.run(["git", "-C", str(repo), "remote", "add", name, url], check=True, timeout=60)
    return repo


@pytest.mark.parametrize(
    ("remote", "public"),
    [
        (
            "https://github.com/jane/rotations-course.git",
            "https://github.com/jane/rotations-course.git",
        ),
        (
            "git@github.com:jane/rotations-course.git",
            "https://github.com/jane/rotations-course.git",
        ),
        (
            "ssh://git@gitlab.example.edu/t/rotations-course.git",
            "https://gitlab.example.edu/t/rotations-course.git",
        ),
        (
            "https://x-access-token:ghs_abc@github.com/jane/rotations-course",
            "https://github.com/jane/rotations-course",
        ),
    ],
)
def test_repository_from_origin(tmp_path, remote, public):
    root = _git_repo(tmp_path, ("origin", remote))
    _, query = parts(hl.hub_link("https://hub.example.edu/", root=root))
    assert query["repo"] == public
    assert query["targetpath"] == "rotations-course"


@pytest.mark.parametrize("remote", ["/srv/git/rotations-course.git", "file:///srv/git/r.git"])
def test_local_origin_is_refused(tmp_path, remote):
    # a clone of a clone: its origin is a folder, which no student's server can reach
    root = _git_repo(tmp_path, ("origin", remote))
    with pytest.raises(hl.HubLinkError) as info:
        hl.hub_link("https://hub.example.edu/", root=root)
    assert "git remote origin" in str(info.value) and "on this machine" in str(info.value)
    _, query = parts(hl.hub_link("https://hub.example.edu/", root=root, allow_local_repo=True))
    assert query["repo"].startswith("file:///srv/git/")


def test_only_remote_is_used_even_if_not_origin(tmp_path):
    root = _git_repo(tmp_path, ("upstream", REPO))
    _, query = parts(hl.hub_link("https://hub.example.edu/", root=root))
    assert query["repo"] == REPO


def test_no_remote_says_use_repo(tmp_path):
    with pytest.raises(hl.HubLinkError, match="--repo"):
        hl.hub_link("https://hub.example.edu/", root=_git_repo(tmp_path))


def test_several_remotes_without_origin(tmp_path):
    root = _git_repo(tmp_path, ("a", REPO), ("b", REPO + "-2"))
    with pytest.raises(hl.HubLinkError, match="several git remotes"):
        hl.hub_link("https://hub.example.edu/", root=root)


def test_not_a_git_checkout(tmp_path):
    with pytest.raises(hl.HubLinkError, match="--repo"):
        hl.hub_link("https://hub.example.edu/", root=tmp_path)


# --- the command line ---------------------------------------------------------------------------


def test_main_prints_the_link(capsys):
    assert hl.main(["https://hub.example.edu", "--repo", REPO, "--branch", "spring"]) == 0
    out = capsys.readouterr().out
    assert out == hl.hub_link("https://hub.example.edu", REPO, branch="spring") + "\n"


def test_main_bad_url_is_one_line(capsys):
    assert hl.main(["hub.example.edu", "--repo", REPO]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.startswith("course.py hub-link: ")
    assert captured.err.count("\n") == 1


def test_script_runs_on_its_own():
    done = subprocess.run(
        [sys.executable, str(SCRIPT), "https://hub.example.edu/", "--repo", REPO],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == hl.hub_link("https://hub.example.edu/", REPO)
    done = subprocess.run(
        [sys.executable, str(SCRIPT), "--help"], capture_output=True, text=True, timeout=60
    )
    assert done.returncode == 0 and "nbgitpuller" in done.stdout
    assert "course.py release" in done.stdout and "--allow-local-repo" in done.stdout


def test_instructors_guide_shows_the_link_the_command_prints():
    guide = (ROOT / "docs" / "instructors.md").read_text(encoding="utf-8")
    section = guide.partition("## Teaching with a JupyterHub")[2]
    assert section, "docs/instructors.md has no section 'Teaching with a JupyterHub'"
    printed = re.search(
        r"^https://hub\.example\.edu/hub/user-redirect/git-pull\?\S+$", section, re.M
    )
    assert printed, "the guide's hub section shows no example link"
    command = re.search(r"^python3 course\.py hub-link (https://\S+) (.*--repo .*)$", section, re.M)
    assert command, "the guide's hub section shows no `hub-link ... --repo` example"
    argv = [command[1], *command[2].split()]
    link = hl.hub_link(
        argv[0], repo=argv[argv.index("--repo") + 1], branch=argv[argv.index("--branch") + 1]
    )
    assert printed[0] == link
