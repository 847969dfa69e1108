"""The base layer of lfo-grasp: errors, YAML and atomic file I/O, poses, offscreen GL.

Everything else (``robots``, ``grasp_map``, ``lfo``) stands on it; it imports none of them.
"""
