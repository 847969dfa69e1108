import pytest

from lfo.affordance import AffordanceDB
from lfo.matching import NameMatcher, make_key, normalize_words, singular
from lfo_base.errors import InputError


@pytest.fixture(scope="module")
def db():
    return AffordanceDB.shipped()


@pytest.mark.parametrize(
    "word, expected",
    [
        ("boxes", "box"),
        ("cherries", "cherry"),
        ("knives", "knife"),
        ("peaches", "peach"),
        ("glass", "glass"),
        ("glasses", "glass"),
        ("mugs", "mug"),
        ("bus", "bus"),
        ("tomatoes", "tomato"),
        ("can", "can"),
    ],
)
def test_singular(word, expected):
    assert singular(word) == expected


def test_normalize_words_splits_camel_case_and_drops_articles():
    assert normalize_words("The CrackerBoxes!") == ["cracker", "box"]
    assert normalize_words("potted_meat-can") == ["potted", "meat", "can"]
    assert normalize_words("Crème Brûlée") == ["creme", "brulee"]
    assert make_key("The Coffee Cup") == "coffee_cup"
    assert make_key("thermos") == "thermos"


@pytest.mark.parametrize("query", ["Cracker Box", "cracker_box", "CrackerBox", "the cracker boxes", "CRACKER BOX"])
def test_spellings_of_a_key(db, query):
    m = db.match(query)
    assert m.key == "cracker_box" and m.method in ("exact", "normalised") and m.score == 1.0


def test_exact_key_is_reported_as_exact(db):
    assert db.match("cracker_box").method == "exact"
    assert db.match("Skillet").method == "exact"  # the sample code's column label
    assert db.match("Skillet").key == "cooking_skillet"


@pytest.mark.parametrize(
    "query, key",
    [
        ("frying pan", "cooking_skillet"),
        ("windex", "glass_cleaner"),
        ("pringles", "chip_can"),
        ("coffee mug", "mug"),
        ("bowl", "metal_bowl"),
        ("a coffee mugs", "mug"),
    ],
)
def test_synonyms(db, query, key):
    m = db.match(query)
    assert (m.key, m.method) == (key, "synonym")


def test_wineglass_resolves_to_wine_glass(db):
    assert db.match("wineglass").key == "wine_glass"


def test_attribute_words_fall_away(db):
    m = db.match("the red apples")
    assert m.key == "apple" and m.span == "apple" and m.ignored_words == ["red"]


def test_longer_synonym_beats_shorter_key_inside_it(db):
    m = db.match("big coffee mug")
    assert m.method == "synonym" and m.span == "coffee mug" and m.ignored_words == ["big"]


@pytest.mark.parametrize(
    "query, key", [("bananna", "banana"), ("glas cleaner", "glass_cleaner"), ("spatular", "spatula")]
)
def test_fuzzy_matches_typos(db, query, key):
    m = db.match(query)
    assert (m.key, m.method) == (key, "fuzzy") and 0.8 <= m.score < 1.0


def test_no_match_is_explicit_with_candidates(db):
    m = db.match("glass")
    assert m.key is None and m.method == "none" and not m.found
    assert m.candidates[0][0] == "wine_glass" and m.candidates[0][1] < 0.8


def test_near_tie_is_ambiguous_not_a_guess():
    matcher = NameMatcher({"red_cup": ["red_cup"], "red_cap": ["red_cap"]}, {})
    m = matcher.match("red cop")
    assert m.method == "ambiguous" and m.key is None
    assert {k for k, _ in m.candidates[:2]} == {"red_cup", "red_cap"}


def test_empty_query_is_an_input_error(db):
    with pytest.raises(InputError, match="empty"):
        db.match("   ")
    with pytest.raises(InputError, match="no letters"):
        db.match("?!")


def test_two_entries_with_one_name_are_rejected():
    with pytest.raises(ValueError, match="'cups' of 'tumbler' is already a name of 'mug'"):
        NameMatcher({"mug": ["mug"], "tumbler": ["tumbler"]}, {"mug": ["cup"], "tumbler": ["cups"]})
