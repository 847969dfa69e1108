"""Importing MuJoCo through lfo_base.mj: warnings go to logging, not to MUJOCO_LOG.TXT."""

import pytest


def test_mujoco_warnings_never_write_a_log_file_into_the_working_folder(tmp_path, monkeypatch, caplog):
    from lfo_base.mj import import_mujoco

    monkeypatch.chdir(tmp_path)
    mujoco = import_mujoco()
    outer, inner = mujoco.MjSpec(), mujoco.MjSpec()
    inner.worldbody.add_body(name="part")
    with pytest.warns(UserWarning, match="empty prefix"):  # the same warning myo-sim's hand gives
        outer.attach(inner, prefix="", frame=outer.worldbody.add_frame())
        outer.compile()
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()
    assert any("empty prefix" in r.getMessage() for r in caplog.records)
