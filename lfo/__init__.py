"""lfo: learning grasp skills from observation (first-person grasp image + verbal instruction).

Submodules are imported on use, so that ``import lfo`` and ``lfo --help`` stay fast.
"""

__version__ = "0.1.0"
