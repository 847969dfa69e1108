import math

import numpy as np
import pytest

from grasp_map.catalog import default_catalog
from grasp_map.taxonomy import default_taxonomy
from lfo.affordance import AffordanceDB, AffordanceEntry, heterogeneity, validate_distribution
from lfo_base.errors import InputError, ValidationError

# The reference table (sample code, 100 labelled images per object) for a few entries.
REFERENCE = {
    "mug": {"large_diameter": 0.37, "precision_sphere": 0.26, "prismatic_2_finger": 0.07, "sphere_4_finger": 0.30},
    "fork": {"prismatic_2_finger": 0.16, "prismatic_3_finger": 0.23, "prismatic_4_finger": 0.24, "tripod": 0.37},
    "banana": {"medium_wrap": 0.28, "prismatic_4_finger": 0.34, "tripod": 0.38},
    "apple": {"power_sphere": 0.54, "sphere_4_finger": 0.46},
}


@pytest.fixture(scope="module")
def db():
    return AffordanceDB.shipped()


def test_shipped_database_has_the_21_objects_of_the_catalog(db):
    assert len(db) == 21
    assert set(db.keys()) <= set(default_catalog().keys())


def test_the_everyday_database_finds_what_people_name_and_marks_it_assumed():
    everyday = AffordanceDB.everyday()
    assert len(everyday) == 67 and set(everyday.keys()) == set(default_catalog().keys())
    for name, key in [("round bottle", "water_bottle"), ("jar", "glass_jar"), ("bread", "bread_loaf"), ("cheese", "cheese"),
                      ("the remote", "tv_remote"), ("cup", "mug"), ("bowl", "metal_bowl")]:
        assert everyday.match(name).key == key, name
    for key, entry in everyday.entries.items():
        if key not in AffordanceDB.shipped().entries:
            assert entry.assumed and abs(sum(entry.varied.values()) - 1) < 1e-6, key
    paper = AffordanceDB.shipped()
    for key, entry in paper.entries.items():  # the everyday names never take a paper object's names
        for name in [key.replace("_", " "), entry.label, *entry.synonyms]:
            for said in (name, f"the red {name}", f"{name}s"):
                if paper.match(said).key == key:
                    assert everyday.match(said).key == key, said
    bottle = everyday.entries["water_bottle"].varied
    assert "large_diameter" in bottle  # a hand around a bottle: what real first-person photos show most


@pytest.mark.parametrize("key", sorted(REFERENCE))
def test_shipped_values_are_the_reference_values(db, key):
    assert db.entries[key].varied == REFERENCE[key]


def test_every_entry_sums_to_one_and_uses_known_types(db):
    for entry in db.entries.values():
        assert math.isclose(sum(entry.varied.values()), 1.0, abs_tol=1e-6)
        assert all(p > 0 for p in entry.varied.values())
        assert all(g in db.taxonomy.ids for g in entry.varied)


def test_the_four_assumed_entries_are_marked(db):
    assumed = {k for k, e in db.entries.items() if e.assumed}
    assert assumed == {"pitcher", "cooking_skillet", "glass_cleaner", "wine_glass"}
    for key in ("pitcher", "cooking_skillet"):
        assert set(db.entries[key].support) == {"adducted_thumb", "small_diameter"}
    assert "small_diameter" in db.entries["wine_glass"].support
    assert all("assumption" in db.entries[k].provenance for k in assumed)


def test_uniform_is_flat_on_the_varied_support(db):
    mug = db.entries["mug"]
    assert mug.uniform == {g: 0.25 for g in mug.varied}
    v = mug.vector(db.taxonomy, "uniform")
    assert v.shape == (13,) and v.sum() == pytest.approx(1.0) and np.count_nonzero(v) == 4


def test_matrix_rows_follow_taxonomy_order(db):
    m = db.matrix(["apple", "mug"])
    tax = db.taxonomy
    assert m.shape == (2, 13)
    assert m[0, tax.index("power_sphere")] == 0.54 and m[1, tax.index("large_diameter")] == 0.37


@pytest.mark.parametrize(
    "raw, problem",
    [
        ({"lateral": 1.0}, "unknown grasp type"),
        ({"tripod": -0.1, "medium_wrap": 1.1}, "negative"),
        ({"tripod": 0.0}, "empty support"),
        ({"tripod": 0.5, "medium_wrap": 0.4}, "sums to 0.9"),
        ({"tripod": float("nan")}, "finite"),
        ({"tripod": "half"}, "expected a number"),
        ({}, "non-empty mapping"),
    ],
)
def test_bad_distributions_name_source_entry_field(raw, problem):
    with pytest.raises(ValidationError, match=problem) as err:
        validate_distribution(raw, default_taxonomy(), "db.yaml", "thermos")
    assert "db.yaml, entry 'thermos', field 'varied" in str(err.value)


def test_sum_within_tolerance_is_accepted_and_renormalise_is_explicit():
    tax = default_taxonomy()
    third = 0.33333334
    assert validate_distribution({"tripod": third, "medium_wrap": third, "power_disk": third}, tax, "f", "e")
    scaled = validate_distribution({"tripod": 2.0, "medium_wrap": 6.0}, tax, "f", "e", renormalize=True)
    assert scaled == {"medium_wrap": 0.75, "tripod": 0.25}


def test_aliases_in_files_are_stored_as_canonical_ids(tmp_path):
    path = tmp_path / "db.yaml"
    path.write_text("objects:\n  thermos:\n    varied: {LargeDiameter: 0.5, Prismatic_2-finger: 0.5}\n")
    db = AffordanceDB.load(path)
    assert db.entries["thermos"].varied == {"large_diameter": 0.5, "prismatic_2_finger": 0.5}


@pytest.mark.parametrize(
    "text, where",
    [
        ("objects:\n  Thermos Flask:\n    varied: {tripod: 1.0}\n", "entry 'Thermos Flask'"),
        ("objects:\n  thermos:\n    varied: {tripod: 1.0}\n    colour: red\n", "field 'colour'"),
        ("objects:\n  thermos:\n    synonyms: flask\n    varied: {tripod: 1.0}\n", "field 'synonyms'"),
        (
            "objects:\n  a:\n    synonyms: [cup]\n    varied: {tripod: 1.0}\n  b:\n    synonyms: [cups]\n    varied: {tripod: 1.0}\n",
            "already a name of 'a'",
        ),
        ("format: something-else\nobjects: {}\n", "field 'format'"),
        ("version: 99\nobjects: {}\n", "field 'version': is 99"),
        ("objekts: {}\n", "field 'objekts': is not a field here (fields: format, version, grasp_types, objects)"),
        ("objects: [1, 2]\n", "field 'objects'"),
        ("objects:\n  thermos:\n    varied: {tripod: 1.0\n", "not valid YAML"),
    ],
)
def test_bad_files_are_reported_precisely(tmp_path, text, where):
    path = tmp_path / "db.yaml"
    path.write_text(text)
    with pytest.raises(InputError) as err:
        AffordanceDB.load(path)
    assert str(path) in str(err.value) and where in str(err.value)


def test_save_is_atomic_with_backup_and_round_trips(tmp_path, db):
    path = tmp_path / "db.yaml"
    db.save(path)
    first = path.read_text()
    again = AffordanceDB.load(path)
    assert again.entries == db.entries
    edited = again.with_entry(AffordanceEntry("thermos", {"large_diameter": 1.0}))
    edited.save(path)
    assert (tmp_path / "db.yaml.bak").read_text() == first
    assert "thermos" in AffordanceDB.load(path)
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]


def test_invalid_edit_never_reaches_the_file(tmp_path, db):
    path = tmp_path / "db.yaml"
    db.save(path)
    before = path.read_text()
    with pytest.raises(ValidationError):
        db.with_entry(AffordanceEntry("thermos", {"large_diameter": 0.7}))
    with pytest.raises(ValidationError, match="already a name"):
        db.with_entry(AffordanceEntry("thermos", {"large_diameter": 1.0}, synonyms=("cup",)))
    assert path.read_text() == before


def test_heterogeneity_uses_population_std_of_nonzero_values():
    a = np.array([[0.5, 0.5, 0.0], [0.2, 0.0, 0.8], [1.0, 0.0, 0.0]])
    assert heterogeneity(a) == pytest.approx((0.0 + 0.3 + 0.0) / 3)
    assert heterogeneity(np.array([[0.1, 0.2, 0.7]])) == pytest.approx(np.std([0.1, 0.2, 0.7], ddof=0))
    with pytest.raises(InputError):
        heterogeneity(np.zeros((2, 3)))


def test_heterogeneity_of_the_shipped_database(db):
    rows = db.matrix(db.keys())
    h = heterogeneity(rows)
    flat = heterogeneity(db.matrix(db.keys(), "uniform"))
    assert flat == 0.0 and 0.0 < h < 0.2


def test_concurrent_cli_edits_are_all_kept(tmp_path):
    """Eight processes add an object each to the same file at once: none is lost, the file stays valid."""
    import subprocess

    from conftest import LFO, user_env

    path = tmp_path / "db.yaml"
    AffordanceDB.shipped().save(path)
    env = user_env()
    procs = [
        subprocess.Popen(
            [str(LFO), "affordance", "add", f"thing {i}", "--uniform", "power_sphere,tripod", "--db", str(path)],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            env=env,
        )
        for i in range(8)
    ]
    results = [p.communicate(timeout=120) + (p.returncode,) for p in procs]
    assert [r[2] for r in results] == [0] * 8, [r[1] for r in results]
    db = AffordanceDB.load(path)
    assert len(db) == 21 + 8
    assert {f"thing_{i}" for i in range(8)} <= set(db.keys())


def test_save_refuses_to_overwrite_a_file_changed_since_load(tmp_path):
    from lfo.affordance import AffordanceEntry

    path = tmp_path / "db.yaml"
    AffordanceDB.shipped().save(path)
    mine = AffordanceDB.load(path)
    theirs = AffordanceDB.load(path)
    theirs.with_entry(AffordanceEntry("kettle", {"medium_wrap": 1.0})).save(path)
    with pytest.raises(InputError, match="changed by another process since it was loaded"):
        mine.with_entry(AffordanceEntry("ladle", {"extension_type": 1.0})).save(path)
    assert "kettle" in AffordanceDB.load(path) and "ladle" not in AffordanceDB.load(path)


def test_editing_holds_the_lock_from_load_to_save(tmp_path):
    import multiprocessing

    from lfo.affordance import AffordanceEntry, editing

    path = tmp_path / "db.yaml"
    AffordanceDB({}, source="x").save(path)
    ctx = multiprocessing.get_context("spawn")
    workers = [ctx.Process(target=_add_with_editing, args=(str(path), f"item_{i}")) for i in range(4)]
    for w in workers:
        w.start()
    with editing(path) as db:  # the workers queue up behind this block
        db.with_entry(AffordanceEntry("mine", {"tripod": 1.0})).save(path)
    for w in workers:
        w.join(60)
    assert [w.exitcode for w in workers] == [0] * 4
    assert set(AffordanceDB.load(path).keys()) == {"mine", "item_0", "item_1", "item_2", "item_3"}


def _add_with_editing(path: str, key: str) -> None:
    from lfo.affordance import AffordanceEntry, editing

    with editing(path) as db:
        db.with_entry(AffordanceEntry(key, {"tripod": 1.0})).save(path)
