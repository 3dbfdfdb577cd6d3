"""Benchmark rotlib against scipy.spatial.transform.Rotation and numpy-quaternion.

Run from the repository root (needs the ``bench`` extra: ``pip install -e .[bench]``, or
``python3 course.py bench``)::

    python benchmarks/bench.py                  # N = 10^6, best of 5, writes benchmarks/results.md
    python benchmarks/bench.py --n 10000 --repeat 1 --steps 1000 --out /tmp/smoke.md  # seconds

All libraries work on the same seeded data, in one process. Every repeat times every operation
once per library, the libraries interleaved (a slow moment of the machine hits all of them alike),
and the table reports the best time of each. Each library's inputs are built beforehand in its own
representation, so no conversion is timed. A second, untimed pass measures rotlib's peak memory
per operation with tracemalloc (numpy reports its buffers to tracemalloc), divides it by the size
of the result, and checks that rotlib and the other library computed the same thing.

The targets (the PASS/FAIL column; the script always exits with 0, it is a report):

* rotlib ahead of scipy by a margin (ratio <= 0.7) for every operation scipy has, so that the
  claim survives another CPU or a slow moment of the machine;
* compose, rotate and slerp of N pairs at most as slow as numpy-quaternion's compiled loops
  (ratio <= 1.0);
* integrating sampled angular velocity (method "exp") at least 10x faster than a plain Python
  loop over the same steps (scipy has no counterpart);
* rotlib's peak memory at most 3x the size of the result;
* ``import rotlib`` in at most 0.3 s, loading numpy only (timed in a fresh interpreter).

The speed, memory and integration targets are judged only at full size (N >= 10^6 and 10^5
integration steps): at a smoke-test size fixed per-call costs dominate and the ratios mean
nothing, so a smaller run reports its numbers with "not judged" in the targets column. The import
target is judged at every size.
"""

from __future__ import annotations

import argparse
import gc
import math
import os
import platform
import subprocess
import sys
import time
import tracemalloc
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:  # run from a checkout without installing
    sys.path.insert(0, str(ROOT))

import rotlib as rl  # noqa: E402

try:
    from scipy.spatial.transform import Rotation, Slerp
except ImportError:  # the bench extra is missing: rotlib alone
    Rotation = Slerp = None
try:
    import quaternion as npq
except ImportError:
    npq = None

SCIPY_RATIO_MAX = 0.7
NPQ_RATIO_MAX = 1.0
NPQ_JUDGED = ("compose (q * p)", "rotate vectors", "slerp, N pairs at 1 t")
"""The operations judged against numpy-quaternion (its other loops are slower than scipy's)."""
LOOP_RATIO_MAX = 0.1
MEMORY_RATIO_MAX = 3.0
IMPORT_SECONDS_MAX = 0.3
SLOW_SECONDS = 5.0
"""A counterpart that takes longer than this once (numpy-quaternion's from_rotation_matrix) is
not run again: its best time is its only time."""
LIBRARIES = ("rotlib", "scipy", "npq", "loop")
FINDINGS = ROOT / "benchmarks" / "findings.md"
"""Where the time goes, measured per kernel (written by hand): appended to a full run's table."""


@dataclass
class Operation:
    """One row of the table: the rotlib call and its counterparts, functions of no arguments.

    `agree(rotlib_result, other_result)` returns the largest difference between the two results
    (after making them comparable: q ~ -q, angles modulo 2 pi, ...).
    """

    name: str
    rotlib: Callable[[], object]
    scipy: Callable[[], object] | None = None
    npq: Callable[[], object] | None = None
    loop: Callable[[], object] | None = None  # a plain Python loop, where scipy has nothing
    agree: Callable[[object, object], float] | None = None
    npq_ratio_max: float | None = None
    times: dict = field(default_factory=dict)
    peak_bytes: int = 0
    peak_ratio: float = math.nan
    difference: float | None = None


# --- comparing results -------------------------------------------------------------------------


def _array(x) -> np.ndarray:
    if isinstance(x, rl.Quaternion):
        return x.array
    if Rotation is not None and isinstance(x, Rotation):
        return x.as_quat(scalar_first=True)
    if npq is not None and isinstance(x, np.ndarray) and x.dtype == np.quaternion:
        return npq.as_float_array(x)
    return np.asarray(x, dtype=np.float64)


def _same(a, b) -> float:
    return float(np.max(np.abs(_array(a) - _array(b))))


def _same_rotation(a, b) -> float:
    """Quaternions up to sign (q and -q are one rotation)."""
    a, b = _array(a), _array(b)
    sign = np.where(np.sum(a * b, axis=-1, keepdims=True) < 0, -1.0, 1.0)
    return float(np.max(np.abs(a - sign * b)))


def _same_angles(a, b) -> float:
    d = _array(a) - _array(b)
    return float(np.max(np.abs(np.angle(np.exp(1j * d)))))  # modulo 2 pi


# --- the operations on seeded data ---------------------------------------------------------------


def make_operations(n: int, steps: int, seed: int) -> list[Operation]:
    """The operations; every input is built here, outside the timed calls."""
    rng = np.random.default_rng(seed)
    qa = rl.Quaternion.random(n, rng=rng)
    qb = rl.Quaternion.random(n, rng=rng)
    vecs = rng.standard_normal((n, 3))
    mats = qa.to_matrix()
    angles = rng.uniform(-np.pi, np.pi, (n, 3))
    angles[:, 1] = rng.uniform(0.1, np.pi - 0.1, n)  # in range for ZXZ and zyx, never locked
    angles_tb = angles.copy()
    angles_tb[:, 1] -= np.pi / 2
    t_many = rng.uniform(0.0, 1.0, n)
    t_one = 0.3
    q0, q1 = qa[0], qb[0]

    ops = [
        Operation("compose (q * p)", lambda: qa * qb, agree=_same_rotation),
        Operation("rotate vectors", lambda: qa.rotate(vecs), agree=_same),
        Operation("quaternion -> matrix", lambda: qa.to_matrix(), agree=_same),
        Operation(
            "matrix -> quaternion", lambda: rl.Quaternion.from_matrix(mats), agree=_same_rotation
        ),
        Operation("Euler ZXZ -> matrix", lambda: rl.euler_to_matrix(angles, "ZXZ"), agree=_same),
        Operation("Euler zyx -> matrix", lambda: rl.euler_to_matrix(angles_tb, "zyx"), agree=_same),
        Operation(
            "matrix -> Euler ZXZ", lambda: rl.matrix_to_euler(mats, "ZXZ"), agree=_same_angles
        ),
        Operation(
            "matrix -> Euler zyx", lambda: rl.matrix_to_euler(mats, "zyx"), agree=_same_angles
        ),
        Operation("slerp, 1 pair at N t", lambda: rl.slerp(q0, q1, t_many), agree=_same_rotation),
        Operation("slerp, N pairs at 1 t", lambda: rl.slerp(qa, qb, t_one), agree=_same_rotation),
    ]
    by_name = {op.name: op for op in ops}

    if Rotation is not None:
        ra = Rotation.from_quat(qa.array, scalar_first=True)
        rb = Rotation.from_quat(qb.array, scalar_first=True)
        r01 = Rotation.from_quat(np.stack([q0.array, q1.array]), scalar_first=True)
        for name, fn in {
            "compose (q * p)": lambda: ra * rb,
            "rotate vectors": lambda: ra.apply(vecs),
            "quaternion -> matrix": lambda: ra.as_matrix(),
            "matrix -> quaternion": lambda: Rotation.from_matrix(mats),
            "Euler ZXZ -> matrix": lambda: Rotation.from_euler("ZXZ", angles).as_matrix(),
            "Euler zyx -> matrix": lambda: Rotation.from_euler("zyx", angles_tb).as_matrix(),
            "matrix -> Euler ZXZ": lambda: Rotation.from_matrix(mats).as_euler("ZXZ"),
            "matrix -> Euler zyx": lambda: Rotation.from_matrix(mats).as_euler("zyx"),
            "slerp, 1 pair at N t": lambda: Slerp([0.0, 1.0], r01)(t_many),
            # Slerp interpolates one sequence of key rotations; for N independent pairs the
            # closest idiom is the lecture's Delta q(t) q0 = (q1 q0^-1)^t q0
            "slerp, N pairs at 1 t": lambda: (rb * ra.inv()) ** t_one * ra,
        }.items():
            by_name[name].scipy = fn

    if npq is not None:
        na = npq.as_quat_array(qa.array)
        nb = npq.as_quat_array(qb.array)
        nvec = npq.from_vector_part(vecs)
        # its slerp does not take the short way itself: give it q1 on q0's side beforehand
        flip = np.where(np.einsum("ij,ij->i", qa.array, qb.array) < 0, -1.0, 1.0)[:, None]
        nb_short = npq.as_quat_array(qb.array * flip)
        n0 = npq.as_quat_array(q0.array)
        n1 = npq.as_quat_array(q1.array * (1.0 if q0.dot(q1) >= 0 else -1.0))
        slerp_ufunc = np.slerp_vectorized  # numpy-quaternion's compiled slerp (npq.slerp wraps it)
        for name, fn in {
            "compose (q * p)": lambda: na * nb,
            # rotate_vectors(R, v) rotates every vector by every quaternion (an outer product);
            # for one vector per quaternion its documentation recommends this product
            "rotate vectors": lambda: npq.as_vector_part(na * nvec * na.conjugate()),
            "quaternion -> matrix": lambda: npq.as_rotation_matrix(na),
            "matrix -> quaternion": lambda: npq.from_rotation_matrix(mats),
            "slerp, 1 pair at N t": lambda: slerp_ufunc(n0, n1, t_many),
            "slerp, N pairs at 1 t": lambda: slerp_ufunc(na, nb_short, t_one),
        }.items():
            by_name[name].npq = fn
        for name in NPQ_JUDGED:
            by_name[name].npq_ratio_max = NPQ_RATIO_MAX

    # integrating sampled omega over `steps` steps: rotlib's scan against a plain Python loop
    times = np.linspace(0.0, 10.0, steps + 1)
    omega = np.stack([np.sin(times), np.cos(0.7 * times), 0.5 + 0.1 * times], axis=-1)
    omega += 0.1 * rng.standard_normal((steps + 1, 3))
    start = rl.Quaternion.identity()
    h_list = np.diff(times).tolist()
    w_list = omega[:-1].tolist()

    def integrate():
        return rl.integrate_angular_velocity(start, omega, times, method="exp")

    ops.append(
        Operation(
            f"integrate omega, {steps} steps (exp)",
            integrate,
            loop=lambda: integrate_loop(h_list, w_list),
            agree=_same_rotation,
        )
    )
    return ops


def integrate_loop(h_list: list[float], w_list: list[list[float]]) -> list[tuple]:
    """The same steps as rotlib's method "exp" (world frame), one Python iteration per step:
    q <- exp(h/2 (0, w)) q, on floats with the math module (the fastest plain loop)."""
    s, x, y, z = 1.0, 0.0, 0.0, 0.0
    out = [(s, x, y, z)]
    for h, (wx, wy, wz) in zip(h_list, w_list, strict=True):
        wn = math.sqrt(wx * wx + wy * wy + wz * wz)
        half = 0.5 * h * wn
        c = math.cos(half)
        k = math.sin(half) / wn if wn > 0 else 0.5 * h
        a1, a2, a3 = k * wx, k * wy, k * wz
        s, x, y, z = (
            c * s - a1 * x - a2 * y - a3 * z,
            c * x + a1 * s + a2 * z - a3 * y,
            c * y - a1 * z + a2 * s + a3 * x,
            c * z + a1 * y - a2 * x + a3 * s,
        )
        out.append((s, x, y, z))
    return out


# --- measuring ---------------------------------------------------------------------------------


def _nbytes(result) -> int:
    return _array(result).nbytes


def measure(ops: list[Operation], repeat: int) -> None:
    """Best-of-`repeat` times with the libraries interleaved; then, untimed, rotlib's peak memory
    and the agreement of the results."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # scipy's gimbal-lock warning and the like
        for _ in range(repeat):
            for op in ops:
                for lib in LIBRARIES:
                    fn = getattr(op, lib)
                    if fn is None or op.times.get(lib, 0.0) > SLOW_SECONDS:
                        continue  # missing, or so slow that one run says enough
                    gc.collect()
                    t0 = time.perf_counter()
                    fn()
                    dt = time.perf_counter() - t0
                    op.times[lib] = min(dt, op.times.get(lib, math.inf))
        for op in ops:
            gc.collect()
            tracemalloc.start()
            try:
                before = tracemalloc.get_traced_memory()[0]
                tracemalloc.reset_peak()
                result = op.rotlib()
                op.peak_bytes = tracemalloc.get_traced_memory()[1] - before
            finally:
                tracemalloc.stop()
            op.peak_ratio = op.peak_bytes / max(_nbytes(result), 1)
            other = op.scipy or op.loop
            if other is not None and op.agree is not None:
                op.difference = op.agree(result, other())
            del result


def measure_import(repeat: int) -> tuple[float, list[str]]:
    """Best wall time of ``import rotlib`` in a fresh interpreter, and heavy modules it loaded."""
    code = (
        "import sys, time; t = time.perf_counter(); import rotlib; t = time.perf_counter() - t; "
        "heavy = [m for m in ('scipy', 'sympy', 'matplotlib', 'quaternion') if m in sys.modules]; "
        "print(t); print(','.join(heavy))"
    )
    env = dict(
        os.environ, PYTHONPATH=os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])
    )
    best, heavy = math.inf, []
    for _ in range(max(repeat, 1)):
        lines = subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, check=True, env=env
        ).stdout.split("\n")
        best = min(best, float(lines[0]))
        heavy = [m for m in lines[1].split(",") if m]
    return best, heavy


# --- the table ---------------------------------------------------------------------------------

HEADER = [
    "operation",
    "rotlib",
    "scipy (or loop)",
    "rotlib / scipy",
    "numpy-quaternion",
    "rotlib / npq",
    "rotlib peak / output",
    "max diff",
    "targets",
]


def _ms(t: float | None) -> str:
    if t is None:
        return "—"
    return f"{t * 1e3:.1f} ms" if t >= 0.01 else f"{t * 1e3:.2f} ms"


def _ratio(r: float | None) -> str:
    return "—" if r is None else f"{r:.2f}"


FULL_N = 10**6
"""The smallest N at which the speed and memory targets are judged."""

FULL_STEPS = 10**5
"""The fewest integration steps at which the integration target is judged."""

NOT_JUDGED = "not judged"


def judged(n: int, steps: int) -> bool:
    """Whether a run of this size is large enough for the speed and memory targets."""
    return n >= FULL_N and steps >= FULL_STEPS


def _target(what: str, measured: float, limit: float, digits: int = 2) -> tuple[bool, str]:
    """``(met, sentence)`` for one target: "rotlib/scipy = 0.52 <= 0.7" or "... = 1.14 > 0.7"."""
    met = measured <= limit
    return met, f"{what} = {measured:.{digits}f} {'<=' if met else '>'} {limit:g}"


def build_rows(
    ops: list[Operation],
    import_time: float,
    heavy: list[str],
    judge: bool = True,
    targets: list[tuple[bool, str]] | None = None,
):
    """The table's rows (strings) and the failed targets, each as a readable sentence.

    With ``judge=False`` (a run below full size) only the import target is judged. A list given
    as `targets` receives every judged target as ``(met, sentence)``, met or not, for the
    summary.
    """
    rows, failures = [], []
    for op in ops:
        t = op.times
        other = t.get("scipy", t.get("loop"))
        ratio = t["rotlib"] / other if other else None
        npq_ratio = t["rotlib"] / t["npq"] if "npq" in t else None
        checks = []  # (met, "measured <= target" or "measured > target")
        if "scipy" in t:
            checks.append(_target("rotlib/scipy", ratio, SCIPY_RATIO_MAX))
        elif "loop" in t:
            checks.append(_target("rotlib/loop", ratio, LOOP_RATIO_MAX, digits=3))
        if op.npq_ratio_max is not None and npq_ratio is not None:
            checks.append(_target("rotlib/numpy-quaternion", npq_ratio, op.npq_ratio_max))
        checks.append(_target("peak memory / output", op.peak_ratio, MEMORY_RATIO_MAX))
        failed = [msg for ok, msg in checks if not ok] if judge else []
        failures += [f"{op.name}: {msg}" for msg in failed]
        if judge and targets is not None:
            targets += [(ok, f"{op.name}: {msg}") for ok, msg in checks]
        rows.append(
            [
                op.name,
                _ms(t["rotlib"]),
                _ms(other) + (" (Python loop)" if "loop" in t else ""),
                _ratio(ratio),
                _ms(t.get("npq")),
                _ratio(npq_ratio),
                f"{op.peak_ratio:.2f} ({op.peak_bytes / 2**20:.1f} MiB)",
                "—" if op.difference is None else f"{op.difference:.1e}",
                NOT_JUDGED if not judge else "FAIL" if failed else "PASS",
            ]
        )
    if import_time > IMPORT_SECONDS_MAX:
        failures.append(f"import rotlib: {import_time:.3f} s > {IMPORT_SECONDS_MAX} s")
    if heavy:
        failures.append(f"import rotlib: also loaded {', '.join(heavy)} (numpy only expected)")
    ok = import_time <= IMPORT_SECONDS_MAX and not heavy
    if targets is not None:
        met, sentence = _target("import rotlib (s)", import_time, IMPORT_SECONDS_MAX, digits=3)
        targets.append((met and not heavy, sentence + ("" if not heavy else ", not numpy only")))
    loaded = "numpy only" if not heavy else "also " + ", ".join(heavy)
    rows.append(
        [
            "import rotlib",
            _ms(import_time),
            "—",
            "—",
            "—",
            "—",
            loaded,
            "—",
            "PASS" if ok else "FAIL",
        ]
    )
    return rows, failures


def target_lines(targets: list[tuple[bool, str]]) -> list[str]:
    """One line per judged target, with its measured value: what the summary stands on."""
    return [f"- {'PASS' if met else 'FAIL'} {sentence}" for met, sentence in targets]


def machine() -> str:
    """The CPU model, core count and caches, and the numpy/scipy builds with their BLAS."""
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    parts = [f"CPU {model}, {os.cpu_count()} logical CPUs, {platform.machine()}"]
    caches = []
    for index in range(4):
        base = Path(f"/sys/devices/system/cpu/cpu0/cache/index{index}")
        try:
            level = (base / "level").read_text().strip()
            kind = (base / "type").read_text().strip()
            size = (base / "size").read_text().strip()
        except OSError:
            continue
        suffix = {"Data": "d", "Instruction": "i"}.get(kind, "")
        caches.append(f"L{level}{suffix} {size}")
    if caches:
        parts.append("caches per core " + ", ".join(caches))
    blas = _blas()
    if blas:
        parts.append(f"BLAS {blas}")
    return "; ".join(parts)


def _blas() -> str:
    """numpy's BLAS (name and version), from numpy's build configuration."""
    try:
        config = np.show_config(mode="dicts")
        info = config["Build Dependencies"]["blas"]
        return f"{info.get('name', '?')} {info.get('version', '')}".strip()
    except Exception:  # an old or unusual numpy build: say nothing
        return ""


def summary(failures: list[str], judge: bool = True) -> str:
    scope = (
        ""
        if judge
        else (
            " (a run below N = 10^6 and 10^5 steps: only the import target is judged; "
            "the speed and memory targets need the full run, `python3 course.py bench`)"
        )
    )
    if not failures:
        return f"Summary: all {'targets' if judge else 'judged targets'} PASS{scope}."
    return f"Summary: {len(failures)} target(s) FAIL{scope}: " + "; ".join(failures) + "."


def markdown(
    rows, args, failures, judge: bool = True, targets=(), findings: str = "", where: str = ""
) -> str:
    def line(cells):
        return "| " + " | ".join(cells) + " |"

    versions = [f"Python {platform.python_version()}", f"numpy {np.__version__}"]
    if Rotation is not None:
        import scipy

        versions.append(f"scipy {scipy.__version__}")
    if npq is not None:
        versions.append(f"numpy-quaternion {npq.__version__}")
    versions.append(f"rotlib {rl.__version__}")
    return "\n".join(
        [
            "# rotlib benchmark",
            "",
            f"`python benchmarks/bench.py --n {args.n} --repeat {args.repeat} "
            f"--steps {args.steps}`: N = {args.n}, integration over {args.steps} steps, "
            f"best of {args.repeat} interleaved runs, seed {args.seed}. "
            f"{', '.join(versions)}.",
            "",
            f"Machine: {where or machine()}.",
            "",
            line(HEADER),
            line(["---"] + ["---:"] * (len(HEADER) - 2) + [":---:"]),
            *(line(r) for r in rows),
            "",
            f"Targets: rotlib / scipy <= {SCIPY_RATIO_MAX:g} for every operation; rotlib / "
            f"numpy-quaternion <= {NPQ_RATIO_MAX:g} for {', '.join(NPQ_JUDGED)}; integration "
            "rotlib / Python loop <= 0.1 (the loop: `integrate_loop` in bench.py, the same steps "
            "on floats); rotlib's peak memory (tracemalloc, above what was allocated before the "
            "call) <= 3x its output; `import rotlib` <= 0.3 s in a fresh interpreter, numpy only. "
            "max diff: the largest difference between rotlib's result and scipy's (or the loop's), "
            "quaternions up to sign, angles modulo 2 pi.",
            "",
            "Counterparts: scipy `Rotation.__mul__`, `apply`, `as_matrix`, `from_matrix`, "
            "`from_euler(...).as_matrix()`, `from_matrix(...).as_euler(...)`, `Slerp` (one pair) "
            "and `(r1 * r0.inv()) ** t * r0` (N pairs); numpy-quaternion `q * p`, "
            "`as_vector_part(q * v * q.conjugate())` (its `rotate_vectors` rotates every vector by "
            "every quaternion), `as_rotation_matrix`, `from_rotation_matrix`, `slerp_vectorized` "
            "(given q1 on q0's side: it does not take the short way itself). A counterpart that "
            f"takes more than {SLOW_SECONDS:g} s is timed once.",
            "",
            summary(failures, judge),
            *([""] + target_lines(list(targets)) if targets else []),
            "",
            *([findings.strip(), ""] if findings.strip() else []),
        ]
    )


def print_table(rows) -> None:
    table = [HEADER, *rows]
    widths = [max(len(r[i]) for r in table) for i in range(len(HEADER))]
    for r in table:
        cells = [
            c.ljust(w) if i == 0 else c.rjust(w)
            for i, (c, w) in enumerate(zip(r, widths, strict=True))
        ]
        print("  ".join(cells))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--n", type=int, default=10**6, help="batch size N (default 10^6)")
    parser.add_argument("--repeat", type=int, default=5, help="runs per operation, the best kept")
    parser.add_argument("--steps", type=int, default=10**5, help="integration steps (10^5)")
    parser.add_argument("--seed", type=int, default=20240601)
    parser.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results.md")
    parser.add_argument("--only", default="", help="run only operations whose name contains this")
    args = parser.parse_args(argv)
    if Rotation is None or npq is None:
        print(
            "note: scipy or numpy-quaternion is missing; install the 'bench' extra", file=sys.stderr
        )

    ops = [op for op in make_operations(args.n, args.steps, args.seed) if args.only in op.name]
    measure(ops, args.repeat)
    import_time, heavy = measure_import(args.repeat)
    judge = judged(args.n, args.steps)
    targets: list[tuple[bool, str]] = []
    rows, failures = build_rows(ops, import_time, heavy, judge, targets)

    where = machine()
    print(f"Machine: {where}")
    print_table(rows)
    print()
    print(summary(failures, judge))
    print("\n".join(target_lines(targets)))
    args.out.parent.mkdir(parents=True, exist_ok=True)
    findings = FINDINGS.read_text(encoding="utf-8") if FINDINGS.exists() else ""
    text = markdown(rows, args, failures, judge, targets, findings if judge else "", where)
    args.out.write_text(text, encoding="utf-8")
    print(f"written to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
