"""--help and --version."""
import re

import pytest

# Every Params field has an option; weights show the paper's default (section 7).
SIMPLIFY_OPTIONS = [
    "--output", "--edges", "--ratio", "--max-cost", "--alpha", "--beta", "--gamma", "--delta",
    *[f"--lambda{i}" for i in range(1, 8)], "--svm-c", "--svm-max-error", "--edge-point-neighbours",
    "--label-support", "--max-fold-angle", "--division-angle", "--max-division-rounds", "--occupancy",
    "--min-occupancy", "--unknown-label", "--point-fraction", "--boundaries", "--seed", "--threads",
    "--no-point-cloud", "--no-segmentation-placement", "--no-direct-search", "--no-initial-division",
    "--no-edge-points", "--no-surface-distances", "--no-unsampled-surface", "--no-geometric-candidate", "--preset",
    "--label-property", "--instance-property", "--classes", "--quiet", "--no-metrics",
]
PAPER_DEFAULTS = {"--alpha": "2", "--beta": "1", "--gamma": "0.01", "--delta": "0.01", "--lambda1": "10",
                  "--lambda2": "1", "--lambda3": "10", "--lambda4": "1", "--lambda5": "1e-05", "--lambda6": "1",
                  "--lambda7": "0.01", "--svm-c": "100000"}


def help_line(text, option):
    lines = [line for line in text.splitlines() if re.match(rf"\s+(-\w, )?{re.escape(option)}\b", line)]
    assert len(lines) == 1, f"{option} in:\n{text}"
    return lines[0]


def test_main_help(semcollapse):
    result = semcollapse("--help")
    assert result.returncode == 0 and result.stderr == ""
    assert "simplify MESH POINTS -o OUT.ply" in result.stdout and "evaluate ORIGINAL POINTS RESULT" in result.stdout


def test_version(semcollapse):
    result = semcollapse("--version")
    assert result.returncode == 0 and re.fullmatch(r"semcollapse \d+\.\d+\.\d+\n", result.stdout)


def test_simplify_help_lists_every_option(semcollapse):
    result = semcollapse("simplify", "--help")
    assert result.returncode == 0 and result.stderr == ""
    assert result.stdout.startswith("usage: semcollapse simplify MESH POINTS -o OUT.ply")
    for option in SIMPLIFY_OPTIONS:
        help_line(result.stdout, option)


@pytest.mark.parametrize("option, default", PAPER_DEFAULTS.items())
def test_simplify_help_shows_paper_defaults(semcollapse, option, default):
    assert help_line(semcollapse("simplify", "--help").stdout, option).endswith(f"[{default}]")


def test_simplify_help_lists_presets(semcollapse):
    text = semcollapse("simplify", "--help").stdout
    for preset in ["complete", "without_point_cloud", "without_segmentation_placement", "without_direct_search",
                   "without_initial_division", "without_edge_points", "urban", "lidar"]:
        assert preset in text


def test_evaluate_help(semcollapse):
    result = semcollapse("evaluate", "--help")
    assert result.returncode == 0 and result.stdout.startswith("usage: semcollapse evaluate ORIGINAL POINTS RESULT")
    for option in ["--json", "--label-property", "--samples", "--seed"]:
        help_line(result.stdout, option)
