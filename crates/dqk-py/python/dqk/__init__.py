"""Robot arm kinematics with dual quaternions, from numpy.

>>> import numpy as np, dqk
>>> arm = dqk.Robot("ur5")
>>> q = np.array([0.1, -1.2, 1.3, -0.4, 0.5, 0.6])
>>> sols = arm.ik(arm.fk(q))
>>> len(sols)
8
>>> bool(np.abs(sols.joints - q).max(axis=1).min() < 1e-9)
True
"""

from ._dqk import CollisionReport, DqkError, Robot, Solutions, built_in_names

__all__ = ["CollisionReport", "DqkError", "Robot", "Solutions", "built_in_names"]
