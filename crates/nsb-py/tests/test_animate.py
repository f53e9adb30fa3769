"""nsb.animate writes a swarm run as a GIF (matplotlib's Pillow writer), one
frame per kept state; skipped where matplotlib or its writer is missing."""

from __future__ import annotations

import pytest

import nsb

matplotlib = pytest.importorskip("matplotlib", reason="animations need matplotlib (nsb[plot])")
matplotlib.use("Agg")


def tiny_record() -> nsb.SwarmRecord:
    s = nsb.SwarmScenario.from_str(
        "[swarm]\nradius = 0.5\nmax_speed = 1.0\n[[swarm.circle]]\nn = 4\nradius = 3.0\n"
        "[simulation]\ndt = 0.25\nduration = 2.0\n"
    )
    return nsb.record(nsb.Swarm.from_scenario(s, "lcs"), s.max_steps, every=2)


@pytest.mark.skipif(not nsb._animate.writer_available(".gif"), reason="no Pillow writer for GIF")
def test_a_tiny_gif_has_one_frame_per_kept_state(tmp_path):
    record = tiny_record()
    path = nsb.animate(record, tmp_path / "swarm.gif", fps=10, dpi=30, size=2.0)
    data = path.read_bytes()
    assert data[:6] in (b"GIF87a", b"GIF89a")
    from PIL import Image

    with Image.open(path) as im:
        assert im.n_frames == len(record.steps) > 2


def test_bad_arguments_are_refused_before_anything_is_written(tmp_path):
    record = tiny_record()
    with pytest.raises(ValueError, match="must end in .gif or .mp4"):
        nsb.animate(record, tmp_path / "swarm.avi")
    with pytest.raises(ValueError, match="fps"):
        nsb.animate(record, tmp_path / "swarm.gif", fps=0)
    assert not any(tmp_path.iterdir())


@pytest.mark.skipif(nsb._animate.writer_available(".mp4"), reason="ffmpeg is installed here")
def test_a_missing_writer_is_a_clear_error(tmp_path):
    with pytest.raises(RuntimeError, match="cannot write .mp4 here"):
        nsb.animate(tiny_record(), tmp_path / "swarm.mp4")
