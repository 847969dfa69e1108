"""From a recognised demonstration to a robot skill: scene, planning, skill records, exporters."""

# Here rather than in lfo.skill.export, so the command line lists them without importing it.
EXPORT_FORMATS = ("ites", "tasqsym", "moveit", "rosbag")
