"""The rastertruth Python module against the command: the same numbers as report.json on the same scene, the
same messages and key paths for bad input, arrays of the documented shapes, the GIL released while rendering,
and examples/notebook.py running. Run by CTest (tests/CMakeLists.txt) with PYTHONPATH naming the module and
RT_BINARY the command."""
import json
import os
import subprocess
import sys
import threading

import numpy as np
import pytest

import rastertruth as rt

BINARY = os.environ["RT_BINARY"]
SOURCE = os.environ["RT_SOURCE_DIR"]
SMALL = {"camera.width": 48, "camera.height": 32}


def cli_report(tmp_path, scene, sets):
    args = [BINARY, "run", scene, "--repeat", "1", "-o", str(tmp_path / "out")]
    for key, value in sets.items():
        args += ["--set", f"{key}={json.dumps(value) if not isinstance(value, str) else value}"]
    subprocess.run(args, check=True, capture_output=True)
    return json.load(open(tmp_path / "out" / "report.json"))


def test_run_gives_the_metrics_of_the_commands_report(tmp_path):
    scene = rt.load_scene("fig15_11_shadow_mapping", set=SMALL)
    report = rt.run(scene, repeat=1)
    cli = cli_report(tmp_path, "fig15_11_shadow_mapping", SMALL)
    assert report["metrics"] == cli["metrics"]  # every metric, overall and per mask, to the last digit
    assert report["effects"] == cli["effects"] == ["shadow"]
    assert report["parameters"] == cli["parameters"]
    assert report["schema_version"] == 1


def test_render_and_compare_give_the_same_numbers_as_run(tmp_path):
    scene = rt.load_scene("fig15_11_shadow_mapping", set=SMALL)
    raster = rt.render(scene, "raster")
    truth = rt.render(scene, "truth")
    assert raster.image.shape == (32, 48, 4) and raster.image.dtype == np.float32
    assert set(truth.masks) >= {"shadow", "shadow_boundary"}
    assert truth.masks["shadow"].shape == (32, 48)
    assert raster.counters["passes.shadow"] == 6  # fig15_11's point light: one map per cube face
    metrics = rt.compare(truth, raster, masks=truth.masks)
    cli = cli_report(tmp_path, "fig15_11_shadow_mapping", SMALL)["metrics"]
    assert metrics["all"] == cli["all"]
    for name in ("shadow", "shadow_boundary"):
        assert metrics["masks"][name] == cli["masks"][name]


def test_compare_on_plain_arrays_is_idiffs_basic_statistics():
    a = np.full((8, 16, 3), 0.1, dtype=np.float32)
    b = a.copy()
    b[2, 3, 1] = 0.6  # one pixel 0.5 apart in G
    m = rt.compare(a, b, metrics="basic")["all"]
    assert m["max"] == pytest.approx(0.5)
    assert m["rmse"] == pytest.approx(np.sqrt(0.25 / (8 * 16 * 3)), rel=1e-6)
    assert m["max_at"] == {"x": 3, "y": 2, "channel": "G"}
    assert "ssim" not in m


def test_bad_input_raises_with_the_commands_message_and_key_path(tmp_path):
    with pytest.raises(rt.InputError) as caught:
        rt.load_scene("fig15_1_basic_texturing", set={"camera.width": -1})
    assert caught.value.key_path == "camera.width"
    assert isinstance(caught.value, ValueError)
    cli = subprocess.run([BINARY, "run", "fig15_1_basic_texturing", "--set", "camera.width=-1", "-o", str(tmp_path)],
                         capture_output=True, text=True)
    assert cli.returncode == 4
    assert str(caught.value) in cli.stderr
    with pytest.raises(rt.InputError) as unknown:
        rt.load_scene(os.path.join(SOURCE, "scenes", "no_such_scene.json"))
    assert "no such file" in str(unknown.value)
    with pytest.raises(rt.InputError):
        rt.compare(np.zeros((4, 4)), np.zeros((4, 4, 3)))


def test_sweep_gives_one_row_per_point_with_the_csv_columns():
    scene = rt.load_scene("fig15_1_basic_texturing", set={"camera.width": 40, "camera.height": 32})
    rows = rt.sweep(scene, vary={"materials.0.filter": ["nearest", "bilinear"]})
    rows = rows.to_dict("records") if hasattr(rows, "to_dict") else rows
    assert [r["materials.0.filter"] for r in rows] == ["nearest", "bilinear"]
    assert all(r["all.rmse"] > 0 and r["raster.total_ms"] > 0 for r in rows)


def test_the_gil_is_released_while_rendering():
    scene = rt.load_scene("fig15_11_shadow_mapping", set={"camera.width": 256, "camera.height": 256})
    done = threading.Event()
    ticks = 0

    def render():
        rt.render(scene, "truth")
        done.set()

    worker = threading.Thread(target=render)
    worker.start()
    while not done.is_set():  # runs only while the render does not hold the GIL
        ticks += 1
    worker.join()
    assert ticks > 1000


def test_the_notebook_example_runs(tmp_path):
    out = subprocess.run([sys.executable, os.path.join(SOURCE, "examples", "notebook.py"), "48",
                          str(tmp_path / "plot.png")], capture_output=True, text=True, cwd=SOURCE)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    sizes = [int(line.split()[0]) for line in lines if line.strip() and line.split()[0].isdigit()]
    assert sizes == [256, 512, 1024, 2048]
