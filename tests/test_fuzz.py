"""Property-based fuzzing of everything that reads user text or files.

Each property says: any input either works (with the stated invariants) or raises a
one-line :class:`LfoError`; nothing else escapes. The normal suite runs a slice
(``FUZZ_EXAMPLES``, default 150 each); ``make fuzz`` runs 10,000 cases per property
with random seeds (``HYPOTHESIS_PROFILE=fuzz``) and prints hypothesis's statistics.
"""

import copy
import json
import math
import os
import re

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st
from PIL import Image

from grasp_map.taxonomy import default_taxonomy
from lfo.affordance import AffordanceDB, AffordanceEntry
from lfo.affordance_csv import export_csv, import_csv, read_csv
from lfo.matching import make_key
from lfo.parsing import default_vocabulary, parse_instruction
from lfo.skill.export import TEXT_FORMATS, export
from lfo.skill.record import load_record, validate
from lfo_base.errors import LfoError
from lfo_base.yamlio import parse_yaml

EXAMPLES = int(os.environ.get("FUZZ_EXAMPLES", "150"))
fuzz = settings(
    max_examples=EXAMPLES,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)

DB = AffordanceDB.shipped()
TAX = default_taxonomy()
TASKS = set(default_vocabulary().tasks) | {"unknown"}

words = st.sampled_from(
    "pick up grab take the a mug apple red cup it and then put on table pour into bowl with your left right "
    "hand please could you rotate open wipe bring me scissors power drill , . ! ? 's 2 big".split()
)
text = st.one_of(
    st.text(max_size=200),
    st.lists(words, max_size=25).map(" ".join),
    st.text(alphabet=st.characters(codec="utf-8"), max_size=60),
)


@fuzz
@given(text)
def test_parser_never_crashes_and_names_only_what_was_said(instruction):
    try:
        parsed = parse_instruction(instruction, DB)
    except LfoError as err:
        assert "\n" not in str(err)
        event("refused")
        return
    event(f"parsed, object {'matched' if parsed.object_match and parsed.object_match.found else 'not matched'}")
    assert parsed.task in TASKS
    if parsed.object is not None:
        assert all(w in instruction.lower().replace("’", "'") for w in parsed.object.split())
    if parsed.object_match is not None and parsed.object_match.found:
        assert parsed.object_match.key in DB
    json.dumps(parsed.to_dict())  # the JSON contract holds for any instruction


@fuzz
@given(text)
def test_matcher_returns_a_consistent_match_for_any_name(name):
    try:
        m = DB.match(name)
    except LfoError as err:  # a name without letters or digits
        assert "\n" not in str(err)
        event("refused")
        return
    event(m.method)
    assert m.method in ("exact", "normalised", "synonym", "fuzzy", "ambiguous", "none")
    assert 0.0 <= m.score <= 1.0
    assert m.found == (m.key is not None) and (m.key is None or m.key in DB)
    try:
        key = make_key(name)
    except LfoError:
        return
    assert key and key == key.lower() and " " not in key


distributions = st.lists(st.floats(0.01, 1.0), min_size=1, max_size=len(TAX)).map(
    lambda ps: {g: p / sum(ps) for g, p in zip(TAX.ids, ps, strict=False)}
)
grasp_names = st.sampled_from(list(TAX.ids) + ["PowerSphere", "power sphere", "bogus", ""])
scalars = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(-5, 5),
    st.text(max_size=8),
    st.booleans(),
    st.none(),
)


def mostly(good, bad):
    """``good`` nine times in ten: enough well-formed input to get past the first check."""
    return st.integers(0, 9).flatmap(lambda i: bad if i == 0 else good)


keys = st.from_regex(r"[a-z][a-z0-9]{0,7}(_[a-z0-9]{1,5}){0,2}", fullmatch=True)
raw_entry = st.fixed_dictionaries(
    {"varied": mostly(distributions, st.one_of(st.dictionaries(grasp_names, scalars, max_size=5), scalars))},
    optional={
        "synonyms": mostly(st.lists(st.text(max_size=10), max_size=3), scalars),
        "label": mostly(st.text(max_size=10), scalars),
        "notes": mostly(st.text(max_size=20), scalars),
        "assumed": mostly(st.booleans(), scalars),
        "provenance": mostly(st.text(max_size=20), scalars),
        "bogus_field": scalars,
    },
)
objects = st.dictionaries(mostly(keys, st.text(max_size=12)), raw_entry, max_size=4)
raw_db = st.fixed_dictionaries(  # mostly well-formed around the edges, so the entries get exercised
    {"objects": mostly(objects, scalars)},
    optional={
        "format": st.sampled_from(["lfo-affordance"] * 4 + ["other"]),
        "version": st.sampled_from([1, 1, 1, 1, 2, "1"]),
    },
)


@fuzz
@given(raw_db)
def test_affordance_loader_accepts_only_valid_databases(data):
    try:
        db = AffordanceDB.from_dict(data, "fuzz.yaml")
    except LfoError as err:
        assert str(err).startswith("fuzz.yaml")
        event("refused")
        return
    event(f"loaded ({len(db)} entries)")
    for entry in db.entries.values():  # what loads is a distribution over known types
        assert math.isclose(sum(entry.varied.values()), 1.0, abs_tol=1e-6)
        assert all(g in TAX.ids and 0 < p <= 1 for g, p in entry.varied.items())
    again = AffordanceDB.from_dict(parse_yaml(yaml.safe_dump(db.to_dict()), "again"), "again")
    assert again.entries == db.entries  # and it survives a save


@fuzz
@given(st.text(max_size=300))
def test_affordance_yaml_text_never_crashes_the_loader(source):
    try:
        AffordanceDB.from_dict(parse_yaml(source, "fuzz.yaml"), "fuzz.yaml")
    except LfoError as err:
        assert "\n" not in str(err)


cells = st.one_of(
    st.sampled_from(["0", "0.5", "1", "0.25", "0.75"]),
    st.sampled_from(["nan", "-1", "", "x", "1e309", "inf"]),
    st.text(max_size=5),
)
row_names = st.one_of(st.sampled_from(list(TAX.ids) + [g.label for g in TAX]), st.text(max_size=8))
csv_text = st.one_of(
    st.text(max_size=300),
    st.lists(st.tuples(row_names, st.lists(cells, min_size=2, max_size=2)), max_size=6).map(
        lambda rows: "\n".join([",Mug,Apple"] + [",".join([g, *values]) for g, values in rows])
    ),
)


@fuzz
@given(csv_text)
def test_affordance_csv_reader_never_crashes(tmp_path, source):
    try:
        data = source.encode("utf-8")
    except UnicodeEncodeError:  # lone surrogates: no file holds such text
        return
    path = tmp_path / "fuzz.csv"
    path.write_bytes(data)
    try:
        columns = read_csv(path, TAX)
    except LfoError as err:
        assert "\n" not in str(err)
        event("refused")
        return
    event("read")
    for _column, values in columns:
        assert all(isinstance(v, float) for v in values.values())


@fuzz
@given(st.dictionaries(keys, distributions, min_size=1, max_size=5))
def test_csv_export_and_import_round_trip_any_valid_database(tmp_path, entries):
    try:
        db = AffordanceDB({k: AffordanceEntry(k, v) for k, v in entries.items()})
    except LfoError:  # two keys that read as the same name ("a_00", "a_0_0") are refused
        return
    path = tmp_path / "out.csv"
    path.write_text(export_csv(db, "varied", all_grasp_types=True), encoding="utf-8")
    back, _ = import_csv(AffordanceDB({}), path)
    assert sorted(back.keys()) == sorted(entries)
    for key, dist in entries.items():
        assert back.entries[key].varied == pytest.approx(dist, abs=1e-9)


# -- skill records ----------------------------------------------------------------------------
@pytest.fixture(scope="module")
def record(tmp_path_factory):
    from lfo.skill.scene import default_scene
    from lfo.skill.teach import Teacher

    folder = tmp_path_factory.mktemp("record")
    image = folder / "hand.png"
    Image.fromarray(np.zeros((64, 64, 3), dtype=np.uint8)).save(image)
    result = Teacher(DB).teach(
        str(image), "Pick up the apple", "panda", default_scene(), grasp_type="power_sphere", physics=False
    )
    assert result.feasible
    return result.record.to_data()


json_values = st.recursive(
    st.one_of(st.none(), st.booleans(), st.floats(), st.integers(-(10**6), 10**6), st.text(max_size=10)),
    lambda inner: st.one_of(st.lists(inner, max_size=3), st.dictionaries(st.text(max_size=6), inner, max_size=3)),
    max_leaves=6,
)


def _paths(value, prefix=()):
    yield prefix
    if isinstance(value, dict):
        for k, v in value.items():
            yield from _paths(v, prefix + (k,))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from _paths(v, prefix + (i,))


def _set(record, path, value):
    out = copy.deepcopy(record)
    if not path:
        return value
    target = out
    for step in path[:-1]:
        target = target[step]
    target[path[-1]] = value
    return out


@fuzz
@given(st.data())
def test_record_loader_rejects_every_broken_record_cleanly(record, tmp_path, data):
    paths = list(_paths(record))
    path = data.draw(st.sampled_from(paths), label="field")
    value = data.draw(json_values, label="value")
    mutated = _set(record, path, value)
    try:
        checked = validate(mutated, "fuzz.yaml")
    except LfoError as err:
        assert str(err).startswith("fuzz.yaml") and "\n" not in str(err)
        event("refused")
        return
    event("still valid: exported")
    for fmt in TEXT_FORMATS:  # what validates, every exporter writes without NaN, or refuses in one line
        try:
            out = export(checked, fmt)
        except LfoError as err:  # e.g. a record without its robot's links cannot become a ROS message
            assert "\n" not in str(err) and fmt == "moveit"
            continue
        assert "NaN" not in out and "Infinity" not in out and ".nan" not in out
    target = tmp_path / "record.yaml"
    target.write_text(yaml.safe_dump(mutated, allow_unicode=True), encoding="utf-8")
    load_record(target)


numbers = st.floats(-10.0, 10.0, allow_nan=False)


@fuzz
@given(st.data())
def test_exporters_write_every_valid_record(record, data):
    mutated = copy.deepcopy(record)
    for skill in mutated["skills"]:  # move every pose somewhere else, keeping the schema
        poses = [wp["pose"] for wp in skill.get("waypoints", [])]
        poses += [skill[k] for k in ("pregrasp_pose", "grasp_pose") if k in skill]
        for pose in poses:
            pose["position"] = data.draw(st.lists(numbers, min_size=3, max_size=3))
    mutated["recognition"]["grasp_type"] = data.draw(st.sampled_from(list(TAX.ids)))
    checked = validate(mutated, "mutated")
    for fmt in TEXT_FORMATS:
        out = export(checked, fmt)
        parsed = json.loads(out) if out.lstrip().startswith(("{", "[")) else yaml.safe_load(out)
        assert parsed
        assert "NaN" not in out and ".nan" not in out


# -- what the fuzz run found, kept as regression tests -------------------------------------------
@pytest.mark.parametrize(
    "path, value, words",
    [
        (("skills", 1, "detach_direction"), None, "detach_direction"),  # exporters raised TypeError
        (("skills", 1, "detach_direction"), [], "detach_direction"),  # IndexError
        (("skills", 1, "detach_direction"), ":", "detach_direction"),  # ValueError
        (("skills", 0, "grasp_type"), None, "grasp_type"),  # AttributeError in tasqsym
        (("skills", 0, "waypoints"), [], "waypoints"),
        (("object", "pose", "position", 0), float("nan"), "'object.pose.position[0]': is not a finite number"),
        (("skills", 0, "standoff_m"), float("inf"), "standoff_m"),
    ],
)
def test_found_records_that_passed_the_schema_but_crashed_an_exporter(record, path, value, words):
    with pytest.raises(LfoError, match=re.escape(words)):
        validate(_set(record, path, value), "found.yaml")


def test_found_csv_columns_that_imported_as_other_keys(tmp_path):
    keys = ("a_0", "a0", "b_0", "pan")  # "Pan" would import as the shipped cooking_skillet's synonym
    db = AffordanceDB({k: AffordanceEntry(k, {"tripod": 1.0}) for k in keys})
    path = tmp_path / "x.csv"
    path.write_text(export_csv(db, "varied"), encoding="utf-8")
    assert import_csv(AffordanceDB({}), path)[0].keys() == list(keys)


def test_found_empty_label_did_not_survive_a_save():
    db = AffordanceDB.from_dict({"objects": {"cup": {"varied": {"tripod": 1.0}, "label": ""}}}, "x")
    again = AffordanceDB.from_dict(parse_yaml(yaml.safe_dump(db.to_dict()), "y"), "y")
    assert again.entries == db.entries and db.entries["cup"].label is None
