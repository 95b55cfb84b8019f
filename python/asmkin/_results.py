"""Result types of the batch calls: named tuples of NumPy arrays (or NumPy scalars for scalar calls)."""

from typing import NamedTuple, Optional

import numpy as np


class CylinderLengths(NamedTuple):
    """Pin-to-pin cylinder lengths [m], each float64 of the broadcast input shape."""

    steer_right: np.ndarray  #: BC, right steer cylinder (y < 0), eq. (11)
    steer_left: np.ndarray  #: AD, left steer cylinder (y > 0), eq. (12) corrected
    rear_pitch: np.ndarray  #: EF, the rear pitch pair, eq. (22)
    front_pitch: np.ndarray  #: CD, front pitch cylinder, eq. (25)


class ActuatedAngles(NamedTuple):
    """Actuated joint angles [rad] from cylinder lengths; None where no length was given."""

    theta_r: Optional[np.ndarray]  #: rear pitch
    phi: Optional[np.ndarray]  #: steer
    theta_f: Optional[np.ndarray]  #: front pitch
