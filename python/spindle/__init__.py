"""spindle: kinematics and dynamics of series-parallel hybrid robots.

Coordinates: q (spanning tree), y (independent joints), u (actuators). Twists are (ω, v), wrenches
(n, f). Results that live in a Data / HybridData are returned as read-only numpy views of it: the
next call with the same data overwrites them, so take a .copy() to keep one.
"""

from ._spindle import *  # noqa: F401,F403
from ._spindle import __version__  # noqa: F401
