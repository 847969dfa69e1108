"""Grasp types (the taxonomy), grasp type to hand posture and approach, and the object catalog they use."""
