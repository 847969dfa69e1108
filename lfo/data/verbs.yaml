# Verb vocabulary of the instruction parser: verb phrase -> task.
#
# Tasks follow the Microsoft LfO task vocabulary (GRASP, PTG11 pick, PTG12 bring,
# PTG13 place, PTG3 open, PTG5 rotate, RELEASE) plus pour and wipe. A verb missing here
# parses with task "unknown". Multi-word entries are phrasal verbs; a particle may also
# follow the object ("pick the apple up").
format: lfo-verbs
version: 1
tasks: [grasp, pick, bring, place, release, open, rotate, pour, wipe]
verbs:
  grab: grasp
  grasp: grasp
  hold: grasp
  hold onto: grasp
  seize: grasp
  pick: pick
  pick up: pick
  lift: pick
  lift up: pick
  raise: pick
  take: pick
  take up: pick
  take out: pick
  get: bring
  fetch: bring
  bring: bring
  bring over: bring
  carry: bring
  move: bring
  approach: bring
  return: bring
  set: bring
  hand: bring
  hand over: bring
  give: bring
  pass: bring
  place: place
  put: place
  put down: place
  put back: place
  set down: place
  lay: place
  lay down: place
  release: release
  let go: release
  let go of: release
  drop: release
  open: open
  rotate: rotate
  turn: rotate
  turn over: rotate
  twist: rotate
  flip: rotate
  spin: rotate
  pour: pour
  pour out: pour
  tip: pour
  wipe: wipe
  wipe down: wipe
  clean: wipe
  scrub: wipe
  polish: wipe
# Prepositions that introduce where the object goes, comes from, or what it is used with.
destinations: ["onto", "on top of", "on", "into", "in", "inside", "to", "toward", "towards", "at", "next to", "beside", "near", "under", "underneath", "beneath", "over", "above", "behind", "in front of", "across"]
sources: ["from", "out of", "off of", "off"]
instruments: ["with", "using"]
particles: ["up", "down", "out", "over", "back", "away"]
