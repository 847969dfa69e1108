"""The YAML writer: what it writes reads back equal, and lists of numbers stay on one line."""

import math

import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from lfo_base.yamlio import dump_yaml, parse_yaml

scalars = st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False) | st.text()
plain_data = st.recursive(
    scalars,
    lambda children: st.lists(children, max_size=5) | st.dictionaries(st.text(), children, max_size=5),
    max_leaves=30,
)


def _typed(value):
    """The value with every scalar's type beside it (True == 1 and 1.0 == 1 in Python)."""
    if isinstance(value, dict):
        return [(_typed(k), _typed(v)) for k, v in value.items()]
    if isinstance(value, list):
        return [_typed(v) for v in value]
    return (type(value).__name__, value)


@settings(max_examples=300, deadline=None)
@given(plain_data)
def test_what_is_written_reads_back_equal_with_its_types(data):
    text = dump_yaml(data)
    assert _typed(parse_yaml(text, "written")) == _typed(data)
    assert _typed(yaml.safe_load(text)) == _typed(data)  # PyYAML's pure-Python reader agrees


def test_strings_that_look_like_other_types_are_quoted():
    words = ["yes", "no", "on", "off", "null", "~", "true", "1.5", "10", "0x1f", "1_000", ".inf", "2020-01-01", ""]
    text = dump_yaml({"words": [{"w": w} for w in words]})
    assert [item["w"] for item in parse_yaml(text, "t")["words"]] == words
    assert "w: panda_link0\n" == dump_yaml({"w": "panda_link0"})  # ordinary names stay plain


def test_numbers_stay_on_one_line_and_floats_keep_their_point():
    assert dump_yaml({"position": [0.5, 0.05, 0.0], "q": [[1.0, 2.0], [3.0, 4.0]]}) == (
        "position: [0.5, 0.05, 0.0]\nq:\n- [1.0, 2.0]\n- [3.0, 4.0]\n"
    )
    assert dump_yaml([1e-05, 2e16, math.inf, -math.inf]) == "[1.0e-05, 2.0e+16, .inf, -.inf]\n"
    assert math.isnan(parse_yaml(dump_yaml({"x": math.nan}), "t")["x"])


def test_nested_layout_is_block_yaml():
    data = {"skills": [{"name": "grasp", "hand": {"open": [0.04, 0.04]}, "steps": []}], "empty": {}}
    assert dump_yaml(data) == "skills:\n- name: grasp\n  hand:\n    open: [0.04, 0.04]\n  steps: []\nempty: {}\n"
