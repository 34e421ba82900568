"""Inputs and interruptions an attacker or a careless user could give the tool:
one error line, the right exit code, and never a file left behind or replaced."""
import os
import signal
import stat
import subprocess
import threading
import time

import numpy as np
import pytest

from cli_support import assert_error, grid_mesh, grid_points, read_ply, write_ply


def only(directory, *names):
    """The directory holds exactly `names`: no temporary left, nothing else created."""
    assert sorted(p.name for p in directory.iterdir()) == sorted(names)


def test_far_point_is_refused_naming_it(semcollapse, small_inputs, tmp_path):
    points, labels = grid_points()
    points[17, 0] = 1e154  # once a SIGSEGV: the nearest-face search overflowed
    far = write_ply(tmp_path / "far.ply", points, vertex_properties={"label": labels})
    run = semcollapse("simplify", small_inputs[0], far, "-o", tmp_path / "out.ply", "--edges", "50")
    assert_error(run, 1, "point 17", "beyond 1e+15")
    assert not (tmp_path / "out.ply").exists()


def test_huge_vertex_is_refused_before_anything_is_written(semcollapse, small_inputs, tmp_path):
    vertices, faces = grid_mesh()
    vertices[5, 2] = 1e308  # once an output of NaN vertices and exit 0 with --quiet
    mesh = write_ply(tmp_path / "huge.ply", vertices, faces)
    run = semcollapse("simplify", mesh, small_inputs[1], "-o", tmp_path / "out.ply", "--edges", "50", "--quiet")
    assert_error(run, 1, "mesh vertex 5")
    assert run.stderr.count("\n") == 1
    assert not (tmp_path / "out.ply").exists()


def test_output_equal_to_an_input_is_refused(semcollapse, small_inputs, tmp_path):
    mesh, points = small_inputs
    os.symlink(mesh, tmp_path / "alias.ply")
    before = mesh.read_bytes()
    for output in (mesh, points, tmp_path / "alias.ply"):
        run = semcollapse("simplify", mesh, points, "-o", output, "--edges", "50")
        assert_error(run, 2, "is the input")
    assert mesh.read_bytes() == before


def test_symbolic_link_output_is_followed(semcollapse, small_inputs, tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "target.ply").write_text("old")
    os.symlink("target.ply", out / "link.ply")
    run = semcollapse("simplify", *small_inputs, "-o", out / "link.ply", "--edges", "50", "--quiet")
    assert run.returncode == 0, run.stderr
    assert (out / "link.ply").is_symlink()
    assert len(read_ply(out / "target.ply")["face"]) > 0
    only(out, "link.ply", "target.ply")


def test_fifo_output_is_written_through(semcollapse, small_inputs, tmp_path):
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    received = []
    reader = threading.Thread(target=lambda: received.append(fifo.read_bytes()))
    reader.start()
    run = semcollapse("simplify", *small_inputs, "-o", fifo, "--edges", "50", "--quiet")
    reader.join(timeout=60)
    assert run.returncode == 0, run.stderr
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    assert received and received[0].startswith(b"ply\nformat binary_little_endian")


@pytest.mark.skipif(not os.access("/dev/full", os.W_OK), reason="/dev/full is not writable here")
def test_full_device_fails_and_stays_a_device(semcollapse, small_inputs):
    run = semcollapse("simplify", *small_inputs, "-o", "/dev/full", "--edges", "50", "--quiet")
    assert_error(run, 1, "/dev/full", "no space left on device")
    assert stat.S_ISCHR(os.stat("/dev/full").st_mode)


def test_long_output_names(semcollapse, small_inputs, tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    longest = "m" * 251 + ".ply"  # 255 bytes: once refused after the run, for its temporary's name
    run = semcollapse("simplify", *small_inputs, "-o", out / longest, "--edges", "50", "--quiet")
    assert run.returncode == 0, run.stderr
    only(out, longest)
    # Too long: refused before anything is read (the mesh does not even exist).
    run = semcollapse("simplify", tmp_path / "absent.ply", small_inputs[1], "-o", out / ("m" + longest), "--edges", "50")
    assert_error(run, 1, "file name is longer than the 255 bytes")


def test_mislabeled_format_is_refused(semcollapse, small_inputs, tmp_path):
    points, labels = grid_points(count=50)
    rows = "".join(f"{x} {y} {z} {label}\n" for (x, y, z), label in zip(points, labels))
    header = "element vertex 50\nproperty double x\nproperty double y\nproperty double z\nproperty int label\n"
    lying = tmp_path / "lying.ply"
    lying.write_text(f"ply\nformat binary_little_endian 1.0\n{header}end_header\n{rows}")
    run = semcollapse("simplify", small_inputs[0], lying, "-o", tmp_path / "out.ply", "--edges", "50")
    assert_error(run, 1, "lying.ply", "is the format line right?")


def test_library_output_stays_off_stderr(semcollapse, small_inputs, tmp_path):
    vertices, faces = grid_mesh()
    faces = np.vstack([faces, [[0, 1, 50], [1, 0, 60]]])  # edge 0-1 on three faces
    mesh = write_ply(tmp_path / "complex.ply", vertices, faces)
    run = semcollapse("simplify", mesh, small_inputs[1], "-o", tmp_path / "out.ply", "--edges", "50", "--quiet",
                      "--no-repair")  # repaired by default
    assert_error(run, 1, "not manifold")
    assert run.stderr.count("\n") == 1, run.stderr  # OpenMesh once printed its own line first


def test_file_bytes_are_escaped_in_messages(executable, small_inputs, tmp_path):
    bad = tmp_path / "escape.ply"
    bad.write_bytes(b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                    b"property float z\nproperty int label\nend_header\n0 0 \x1b]0;owned\x07\x00 1\n")
    run = subprocess.run([executable, "simplify", small_inputs[0], bad, "-o", tmp_path / "out.ply", "--edges", "5"],
                         capture_output=True, timeout=60)
    assert run.returncode == 1
    line = run.stderr.decode("ascii")  # only printable ASCII
    assert "\\x1b]0;owned\\x07\\x00" in line and all(" " <= c < "\x7f" for c in line.rstrip("\n")), line


def test_threads_are_bounded(semcollapse, small_inputs, tmp_path):
    run = semcollapse("simplify", *small_inputs, "-o", tmp_path / "out.ply", "--edges", "50", "--threads", "100000")
    assert_error(run, 2, f"threads must be between 0 and {os.cpu_count()}")


def test_samples_are_bounded(semcollapse, small_inputs, tmp_path):
    mesh, points = small_inputs
    run = semcollapse("evaluate", mesh, points, mesh, "--samples", "1000000000000")
    assert_error(run, 2, "--samples", "10000000")


# ------------------------------------------------------------------ Ctrl-C

def test_ctrl_c_while_reading(executable, small_inputs, tmp_path):
    """The mesh comes through a FIFO: the tool is reading when the Ctrl-C comes."""
    fifo = tmp_path / "fifo.ply"
    os.mkfifo(fifo)
    out = tmp_path / "out.ply"
    process = subprocess.Popen([executable, "simplify", fifo, small_inputs[1], "-o", out, "--edges", "50"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    data = small_inputs[0].read_bytes()
    with open(fifo, "wb") as writer:  # opens once the tool opened it for reading
        writer.write(data[: len(data) // 2])
        writer.flush()
        time.sleep(0.2)
        process.send_signal(signal.SIGINT)
        time.sleep(0.2)
        writer.write(data[len(data) // 2:])
    stderr = process.communicate(timeout=120)[1]
    assert process.returncode == 130, stderr
    assert stderr.splitlines()[-1] == "semcollapse: error: cancelled"
    assert not out.exists()


def test_ctrl_c_at_any_time(executable, small_inputs, tmp_path):
    """Ctrl-C at several moments of a run, metrics and write included: the run is
    either cancelled (exit 130, "cancelled", nothing written) or was already done."""
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    command = [executable, "simplify", *small_inputs, "-o", out_dir / "out.ply", "--edges", "50"]
    start = time.monotonic()
    subprocess.run(command, capture_output=True, check=True, timeout=120)
    whole = time.monotonic() - start
    (out_dir / "out.ply").unlink()
    # Before main() the dynamic loader runs and no program can handle a signal yet:
    # the moments start after a few times what starting the tool and exiting takes.
    start = time.monotonic()
    subprocess.run([executable, "--version"], capture_output=True, check=True, timeout=120)
    startup = 3 * (time.monotonic() - start)
    outcomes = set()
    for share in np.linspace(0.05, 1.1, 20):
        process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        time.sleep(startup + share * whole)
        process.send_signal(signal.SIGINT)
        stderr = process.communicate(timeout=120)[1]
        assert process.returncode in (0, 130), (share, process.returncode, stderr)  # never killed by the signal
        if process.returncode == 130:
            assert stderr.splitlines()[-1] == "semcollapse: error: cancelled"
            only(out_dir)
        else:
            only(out_dir, "out.ply")
            (out_dir / "out.ply").unlink()
        outcomes.add(process.returncode)
    assert 130 in outcomes
