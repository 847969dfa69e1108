"""The image half of the pipeline: a torchvision CNN giving p(g|i) over grasp types."""
