"""Camera geometry, with numbers worked by hand."""

from __future__ import annotations

import pytest

from boustro.camera import Camera, preset, presets
from boustro.errors import InvalidSettings

# 1-inch sensor 13.2 x 8.8 mm, 8.8 mm lens, 5472 x 3648 px (a Phantom 4 Pro).
CAM = Camera(13.2, 8.8, 8.8, 5472, 3648)


def test_gsd_footprint_spacing_trigger_at_100_m():
    # GSD = 100 * 13.2 * 100 / (5472 * 8.8) = 132000 / 48153.6 = 2.7412 cm/px.
    assert CAM.gsd(100) == pytest.approx(2.7412, abs=1e-4)
    # Footprint 100 * 13.2 / 8.8 = 150 m across, 100 * 8.8 / 8.8 = 100 m along.
    assert CAM.footprint(100) == pytest.approx((150.0, 100.0))
    assert CAM.spacing(100, side_overlap=0.7) == pytest.approx(45.0)
    assert CAM.trigger_distance(100, front_overlap=0.8) == pytest.approx(20.0)


def test_default_overlaps_are_80_percent():
    assert CAM.spacing(100) == pytest.approx(30.0)
    assert CAM.trigger_distance(100) == pytest.approx(20.0)


def test_altitude_from_gsd_inverts_gsd():
    assert CAM.altitude_for_gsd(2.7412) == pytest.approx(100.0, rel=1e-4)
    assert CAM.gsd(CAM.altitude_for_gsd(1.5)) == pytest.approx(1.5)


def test_portrait_swaps_the_footprint():
    cam = Camera(13.2, 8.8, 8.8, 5472, 3648, portrait=True)
    assert cam.footprint(100) == pytest.approx((100.0, 150.0))
    assert cam.spacing(100, 0.7) == pytest.approx(30.0)


@pytest.mark.parametrize("bad", [1.0, -0.1, 1.5])
def test_bad_overlap_names_the_parameter(bad):
    with pytest.raises(InvalidSettings, match="side_overlap"):
        CAM.spacing(100, bad)


@pytest.mark.parametrize("argv,flag", [
    (["--camera", "dji-phantom-4-pro", "--side-overlap", "1.5"], "--side-overlap"),
    (["--sensor", "0", "8.8", "--focal", "8.8", "--image", "5472", "3648"], "--sensor"),
    (["--sensor", "13.2", "8.8", "--focal", "8.8", "--image", "5472", "-1"], "--image")])
def test_the_command_names_the_camera_flag(tmp_path, capsys, argv, flag):
    from boustro.main import main
    from conftest import shared

    out = tmp_path / "m.plan"
    assert main(["plan", str(shared("cases", "a_L_2holes.geojson")), "--altitude", "40",
                 "-o", str(out), *argv]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"boustro: error: {flag}: ") and "_" not in err.split(":")[2]
    assert not out.exists()


def test_presets_load_and_each_names_its_source():
    table = presets()
    assert "dji-phantom-4-pro" in table
    for cam, label, source in table.values():
        assert label and len(source) > 20
        assert cam.gsd(100) > 0
    assert preset("dji-phantom-4-pro").gsd(100) == pytest.approx(CAM.gsd(100))
    with pytest.raises(InvalidSettings, match="unknown camera"):
        preset("no-such-camera")
