import os
from pathlib import Path

import pytest

from lfo.affordance import AffordanceDB
from lfo.affordance_csv import export_csv, import_csv, read_csv
from lfo_base.errors import InputError, NotFoundError, ValidationError

# A CSV in the sample code's exact layout: 12 grasp rows in ASCII label order, CamelCase
# columns (the sample code calls the cooking skillet "Skillet" and the chip can "ChipsCan").
SAMPLE_LAYOUT = """,Skillet,ChipsCan,Mug,Thermos
AdductedThumb,1.0,0.0,0.0,0.0
ExtensionType,0.0,0.0,0.0,0.0
LargeDiameter,0.0,0.42,0.37,0.5
MediumWrap,0.0,0.0,0.0,0.5
PowerDisk,0.0,0.0,0.0,0.0
PowerSphere,0.0,0.0,0.0,0.0
PrecisionSphere,0.0,0.0,0.26,0.0
Prismatic_2-finger,0.0,0.0,0.07,0.0
Prismatic_3-finger,0.0,0.0,0.0,0.0
Prismatic_4-finger,0.0,0.0,0.0,0.0
Sphere_4-finger,0.0,0.58,0.3,0.0
Tripod,0.0,0.0,0.0,0.0
"""


def _write(tmp_path, text, name="aff.csv"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_import_into_an_empty_database_keeps_values_exactly(tmp_path):
    db, report = import_csv(AffordanceDB({}), _write(tmp_path, SAMPLE_LAYOUT))
    assert [(r.column, r.key, r.action) for r in report] == [
        ("Skillet", "cooking_skillet", "added"),
        ("ChipsCan", "chip_can", "added"),
        ("Mug", "mug", "added"),
        ("Thermos", "thermos", "added"),
    ]
    assert db.entries["cooking_skillet"].varied == {"adducted_thumb": 1.0}
    assert db.entries["mug"].varied == {
        "large_diameter": 0.37,
        "prismatic_2_finger": 0.07,
        "precision_sphere": 0.26,
        "sphere_4_finger": 0.3,
    }
    assert db.entries["mug"].varied == {g: p for g, p in AffordanceDB.shipped().entries["mug"].varied.items()}


def test_export_writes_the_used_rows_of_the_sample_layout_exactly(tmp_path):
    db, _ = import_csv(AffordanceDB({}), _write(tmp_path, SAMPLE_LAYOUT))
    text = export_csv(db)
    rows = [line.split(",")[0] for line in text.splitlines()[1:]]
    assert text.splitlines()[0] == ",Skillet,ChipsCan,Mug,Thermos"
    assert rows == sorted(rows) and len(rows) == 6  # only the used grasp types
    full = [line for line in SAMPLE_LAYOUT.splitlines() if line.split(",")[0] in rows or line.startswith(",")]
    assert text == "\n".join(full) + "\n"


def test_shipped_database_round_trips_through_csv(tmp_path):
    shipped = AffordanceDB.shipped()
    path = _write(tmp_path, export_csv(shipped, all_grasp_types=True))
    assert len(Path(path).read_text().splitlines()) == 14  # header + 13 grasp types
    again, report = import_csv(AffordanceDB({}), path)
    assert len(report) == 21
    for key, entry in shipped.entries.items():
        assert again.entries[key].varied == entry.varied


def test_uniform_export_is_flat(tmp_path):
    text = export_csv(AffordanceDB.shipped(), "uniform")
    header = text.splitlines()[0].split(",")
    mug = header.index("Mug")
    values = [float(line.split(",")[mug]) for line in text.splitlines()[1:]]
    assert sorted(v for v in values if v > 0) == [0.25] * 4


def test_existing_entries_need_explicit_replace(tmp_path):
    path = _write(tmp_path, SAMPLE_LAYOUT)
    shipped = AffordanceDB.shipped()
    with pytest.raises(InputError, match="'Skillet' is already entry 'cooking_skillet'"):
        import_csv(shipped, path)
    db, report = import_csv(shipped, path, replace_existing=True)
    assert db.entries["cooking_skillet"].varied == {"adducted_thumb": 1.0}
    assert db.entries["cooking_skillet"].synonyms == shipped.entries["cooking_skillet"].synonyms
    assert not db.entries["cooking_skillet"].assumed


def test_sums_off_one_are_rejected_unless_renormalised(tmp_path):
    path = _write(tmp_path, ",Thermos\nLargeDiameter,0.5\nMediumWrap,0.4\n")
    with pytest.raises(ValidationError, match="entry 'Thermos', field 'column'.*sums to 0.9"):
        import_csv(AffordanceDB({}), path)
    db, report = import_csv(AffordanceDB({}), path, renormalize=True)
    assert db.entries["thermos"].varied == pytest.approx({"large_diameter": 5 / 9, "medium_wrap": 4 / 9})
    assert report[0].renormalized_from == pytest.approx(0.9)


def test_sample_uniform_values_are_within_tolerance(tmp_path):
    third = "0.33333334"
    path = _write(tmp_path, f",Banana\nMediumWrap,{third}\nPrismatic_4-finger,{third}\nTripod,{third}\n")
    db, _ = import_csv(AffordanceDB({}), path)
    assert db.entries["banana"].varied["tripod"] == 0.33333334


@pytest.mark.parametrize(
    "text, problem",
    [
        (",Mug\nLateral,1.0\n", "'Lateral' is not a known grasp type"),
        (",Mug\nTripod,abc\n", "'abc' is not a number"),
        (",Mug\nTripod,0.5,0.5\n", "has 2 values for 1 columns"),
        (",Mug,Mug\nTripod,1.0,1.0\n", "appears twice"),
        (",Mug\n", "at least one grasp-type row"),
        (",Mug\nTripod,0.0\n", "empty support"),
        (",Mug\nTripod,1.0\nTripod,0.0\n", "appears twice"),
    ],
)
def test_bad_csv_files(tmp_path, text, problem):
    with pytest.raises(InputError, match=problem):
        import_csv(AffordanceDB({}), _write(tmp_path, text))


def test_missing_or_binary_csv(tmp_path):
    with pytest.raises(NotFoundError, match="file does not exist"):
        read_csv(tmp_path / "none.csv", AffordanceDB.shipped().taxonomy)
    bad = tmp_path / "bin.csv"
    bad.write_bytes(b"\xff\xfe\x00\x01")
    with pytest.raises(InputError, match="not UTF-8"):
        read_csv(bad, AffordanceDB.shipped().taxonomy)


SEED = os.environ.get("LFO_SEED_DATA")


@pytest.mark.skipif(not SEED, reason="set LFO_SEED_DATA to the folder of the sample code's CSVs")
def test_the_sample_codes_own_csv_round_trips_exactly(tmp_path):
    original = Path(SEED, "varied_affordance.csv")
    db, report = import_csv(AffordanceDB({}), original)
    assert len(report) == 19
    assert export_csv(db) == original.read_text()
    shipped = AffordanceDB.shipped()
    for key, entry in db.entries.items():
        if key not in ("pitcher", "cooking_skillet"):
            assert entry.varied == shipped.entries[key].varied
