"""Synthetic first-person grasp images: the MyoHand right hand holding object stand-ins,
rendered offscreen with MuJoCo (see :mod:`lfo.synth.run` for the output layout)."""
