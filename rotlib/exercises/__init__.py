"""Self-checks for the notebooks' exercises.

Each notebook's exercises call a checker from here: ``check(answer)`` returns a
:class:`CheckResult` that displays a short verdict and, when the answer is wrong, *why* (which
entry differs, at which sample point, by how much). The generic checkers are in
:mod:`rotlib.exercises._check`; each notebook's own exercises are in the topic modules
(``matrices``, ``euler``, ``tait_bryan``, ``axis_angle``, ``quaternion_algebra``,
``quaternion_rotation``, ``interpolation``, ``derivative``, ``representations``), imported here
so that a notebook needs one import: ``from rotlib import exercises as ex``. ``__all__`` lists
them all, the checkers (``check_...``) and the data of the exercises.

Every checker answers whatever the student typed with one line: ``✔ ...``, or ``✘ ...`` saying
what is wrong, also when the answer is not of the asked kind at all (a string, NaN, a wrong
shape); see :mod:`rotlib.exercises._check`.
"""

from . import (
    axis_angle,
    derivative,
    euler,
    interpolation,
    matrices,
    quaternion_algebra,
    quaternion_rotation,
    representations,
    tait_bryan,
)
from ._check import NO_ANSWER, CheckResult, check_expression, check_matrix, check_value
from .axis_angle import *
from .derivative import *
from .euler import *
from .interpolation import *
from .matrices import *
from .quaternion_algebra import *
from .quaternion_rotation import *
from .representations import *
from .tait_bryan import *

__all__ = [
    "NO_ANSWER",
    "CheckResult",
    "check_expression",
    "check_matrix",
    "check_value",
    *axis_angle.__all__,
    *derivative.__all__,
    *euler.__all__,
    *interpolation.__all__,
    *matrices.__all__,
    *quaternion_algebra.__all__,
    *quaternion_rotation.__all__,
    *representations.__all__,
    *tait_bryan.__all__,
]
