"""rotlib.plot: the course's figures, one short call each (matplotlib, loaded on first use).

The notebooks keep their cells about the mathematics; the drawing code lives here, where a
reader can open it with ``rotlib.plot.draw_frame??``. Every function draws into a matplotlib
``Axes`` it is given (or makes one) and returns what it made, so figures can be combined.

Colours follow one rule everywhere: the Okabe-Ito palette (``PALETTE``, safe for readers with
any common colour-vision deficiency) and greys, nothing else; x / i vermillion, y / j bluish
green, z / k blue (``AXIS_COLORS``); the world frame is drawn thin and grey, a rotated frame
bold. Colour never carries the information alone: a frame's axes are labelled at their arrow
tips, and the curves of one figure differ in line style or marker as well (the legend shows
both).
"""

# One module per notebook (matrices 01, euler 02 and its demonstrations, tait_bryan 03, ...,
# representations 09), each with its figures and demonstrations in __all__; core holds the
# building blocks and the private helpers they share, _explorer the widget and animation
# machinery of the demonstrations (Explorer). The package exports every module's __all__, so
# that a notebook needs one import (``import rotlib.plot as rp``) and one short call per figure.
from . import (
    _explorer,
    axis_angle,
    core,
    derivative,
    euler,
    interpolation,
    matrices,
    quaternion_algebra,
    quaternion_rotation,
    representations,
    tait_bryan,
)
from ._explorer import *
from .axis_angle import *
from .core import *
from .derivative import *
from .euler import *
from .interpolation import *
from .matrices import *
from .quaternion_algebra import *
from .quaternion_rotation import *
from .representations import *
from .tait_bryan import *

__all__ = [
    name
    for module in (
        core,
        matrices,
        euler,
        tait_bryan,
        axis_angle,
        quaternion_algebra,
        quaternion_rotation,
        interpolation,
        derivative,
        representations,
        _explorer,
    )
    for name in module.__all__
]
