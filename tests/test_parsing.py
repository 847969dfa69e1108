import pytest

from lfo.affordance import AffordanceDB
from lfo.parsing import default_vocabulary, parse_instruction
from lfo_base.errors import InputError


@pytest.fixture(scope="module")
def db():
    return AffordanceDB.shipped()


def parse(text, db):
    return parse_instruction(text, db)


def test_pick_up_the_apple(db):
    r = parse("Pick up the apple.", db)
    assert (r.verb, r.task, r.object, r.object_match.key) == ("pick up", "pick", "apple", "apple")
    assert r.laterality is None and r.attributes == ()


def test_question_and_politeness(db):
    r = parse("Could you grab the coffee mug?", db)
    assert (r.verb, r.task, r.object_match.key, r.object) == ("grab", "grasp", "mug", "coffee mug")
    r = parse("Can you please open the pitcher for me?", db)
    assert (r.task, r.object_match.key) == ("open", "pitcher")


def test_adjectives_become_attributes(db):
    r = parse("Grab the big red mug", db)
    assert r.object_match.key == "mug" and r.attributes == ("big", "red")


def test_destination(db):
    r = parse("Put the banana on the plate", db)
    assert (r.task, r.object_match.key, r.destination) == ("place", "banana", "plate")
    assert r.destination_match.key == "plate"


@pytest.mark.parametrize(
    "text, side",
    [
        ("Pick up the mug with your left hand", "left"),
        ("With the right hand, lift the wine glass", "right"),
        ("left-handed, grab the spoon", "left"),
    ],
)
def test_laterality(db, text, side):
    r = parse(text, db)
    assert r.laterality == side and r.object_match.found


def test_known_graspable_object_is_preferred(db):
    r = parse("Pour water from the pitcher", db)
    assert (r.task, r.object_match.key) == ("pour", "pitcher")
    r = parse("Wipe the table with the sponge", db)
    assert (r.task, r.object_match.key) == ("wipe", "abrasive_sponge")


def test_destination_is_never_the_grasped_object(db):
    r = parse("Put water in the mug", db)
    assert r.object == "water" and r.object_match is not None and not r.object_match.found
    assert r.destination == "mug"


def test_separated_phrasal_verb(db):
    r = parse("Pick the apple up", db)
    assert (r.verb, r.task, r.object_match.key) == ("pick up", "pick", "apple")
    assert parse("Turn the mug over", db).verb == "turn over"


@pytest.mark.parametrize(
    "verb, task",
    [
        ("grab", "grasp"),
        ("grasp", "grasp"),
        ("pick up", "pick"),
        ("bring", "bring"),
        ("carry", "bring"),
        ("place", "place"),
        ("put", "place"),
        ("release", "release"),
        ("open", "open"),
        ("rotate", "rotate"),
        ("pour", "pour"),
        ("wipe", "wipe"),
    ],
)
def test_verb_vocabulary(db, verb, task):
    assert parse(f"{verb} the mug", db).task == task


def test_unknown_verb(db):
    r = parse("Squeeze the sponge", db)
    assert (r.verb, r.task, r.object_match.key) == ("squeeze", "unknown", "abrasive_sponge")


def test_two_clauses_with_a_pronoun(db):
    r = parse("Pick up the cup and put it on the plate", db)
    assert r.task == "pick" and r.object_match.key == "mug"
    assert [(a.task, a.object, a.destination) for a in r.actions] == [("pick", "cup", None), ("place", "cup", "plate")]


def test_coordinated_objects_take_the_first(db):
    assert parse("Pick up the apple and the banana", db).object_match.key == "apple"


def test_indirect_object_is_skipped(db):
    r = parse("Hand me the knife, please.", db)
    assert (r.task, r.object_match.key) == ("bring", "knife")


@pytest.mark.parametrize("text", ["", "   ", "?!", "with your left hand"])
def test_empty_or_unparsable_text(db, text):
    with pytest.raises(InputError):
        parse(text, db)


def test_every_verb_maps_to_a_declared_task():
    vocab = default_vocabulary()
    assert set(vocab.verbs.values()) <= set(vocab.tasks)
    assert set(vocab.tasks) == {"grasp", "pick", "bring", "place", "release", "open", "rotate", "pour", "wipe"}


def test_to_dict_is_json_ready(db):
    import json

    d = parse("Put the banana on the plate", db).to_dict()
    json.dumps(d)
    assert d["object_key"] == "banana" and d["object_match"]["method"] in ("exact", "normalised")
