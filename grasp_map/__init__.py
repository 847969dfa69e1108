"""Grasp type to robot-hand posture and approach, and the object catalog they use."""
