"""docs/viewer in headless Chromium: a result coloured by class, and a clicked face's class, instance and
confidence."""

import functools
import http.server
import json
import os
import subprocess
import threading

import numpy as np
import pytest

import semcollapse as sc
from gltf_files import VIEWER
from scene import grid

ASPRS = sc.ClassTable.asprs()
CHROMIUM = "/usr/bin/chromium"


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture
def site(tmp_path):
    """A local web server over a folder holding the viewer (a link to docs/viewer) and a result."""
    if not (VIEWER / "node_modules" / "playwright-core").is_dir() or not os.path.exists(CHROMIUM):
        pytest.fail(f"the viewer test needs {CHROMIUM} and `npm ci` in {VIEWER} (scripts/setup.sh installs both)")
    (tmp_path / "viewer").symlink_to(VIEWER)
    vertices, faces, labels, instances = grid()
    sc.write_gltf(tmp_path / "result.glb", vertices, faces, labels, instances, classes=ASPRS, crs="EPSG:2154")
    # The same with confidence: ground faces 0.75 of 12 points each, building faces without points.
    ground = labels == 2
    sc.write_gltf(tmp_path / "confidence.glb", vertices, faces, labels, instances, classes=ASPRS,
                  face_label_share=np.where(ground, 0.75, np.nan), face_point_counts=np.where(ground, 12, 0))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(_Quiet, directory=str(tmp_path)))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}/viewer/index.html?file=../result.glb", tmp_path
    server.shutdown()
    server.server_close()


def snapshot(url, out, click):
    run = subprocess.run(["node", str(VIEWER / "snapshot.mjs"), url, str(out), "--click", f"{click[0]},{click[1]}"],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    return json.loads(run.stdout)


def closest_class(pixel):
    """The class whose colour is nearest the rendered pixel's chromaticity (lighting changes brightness)."""
    def direction(rgb):
        rgb = np.asarray(rgb, float)
        return rgb / np.linalg.norm(rgb)
    return min((2, 6), key=lambda c: np.linalg.norm(direction(pixel) - direction(ASPRS.lookup(c)[1])))


@pytest.mark.parametrize("click, code, name, instance", [
    ((0.35, 0.5), 2, "ground", "0"),       # west of the wavy line: ground, instance 0
    ((0.65, 0.35), 6, "building", "2"),    # east and north: the building's second instance
])
def test_clicked_face_shows_its_class(site, click, code, name, instance):
    url, folder = site
    shot = folder / f"{name}.png"
    result = snapshot(url, shot, click)
    assert result["errors"] == []
    assert result["status"] == "result.glb: 3 features"
    assert result["pick"] == f"Class {code} {name}\nInstance {instance}"
    before, after = result["pixels"]
    assert closest_class(before) == code  # coloured by class where the face was picked
    assert after[0] > before[0] + 20 and after[1] > before[1] + 20  # then highlighted in yellow
    assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and shot.stat().st_size > 10_000


@pytest.mark.parametrize("click, text", [
    ((0.35, 0.5), "Class 2 ground\nInstance 0\nLabel share 0.75 of 12 points"),
    ((0.65, 0.35), "Class 6 building\nInstance 2\nNo points: no label share"),
])
def test_clicked_face_shows_its_confidence(site, click, text):
    url, folder = site
    result = snapshot(url.replace("result.glb", "confidence.glb"), folder / "confidence.png", click)
    assert result["errors"] == []
    assert result["pick"] == text
