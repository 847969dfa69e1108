"""From a recognised demonstration to a robot skill: scene, planning, skill records, exporters."""
