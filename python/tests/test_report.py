"""`spindle analyze` end to end: the PDF for two models opens, has its sections and pages, every
page shows something, and bad input is one line on stderr with a non-zero exit."""

import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import CLI, model_path

LEG = [model_path("dfki-hyrodyn/robot/leg/urdf/leg.urdf"),
       model_path("arc-opt-wbc/models/rh5/hyrodyn/rh5_single_leg_hybrid.yml")]
LEG_LIMITS = model_path("dfki-hyrodyn/robot/leg/urdf/joint_limits.yml")
KNEE = [model_path("arc-opt-wbc/models/rh5/hyrodyn/LLKnee.urdf"), model_path("spindle/rh5_knee_lambda.yml")]


def analyze(*args, cwd=None):
    cmd = [CLI, "analyze", *args] if CLI else [sys.executable, "-m", "spindle.analyze", *args]
    return subprocess.run(cmd, capture_output=True, text=True, cwd=cwd, check=False)


def pdfinfo(path):
    out = subprocess.run(["pdfinfo", path], capture_output=True, text=True, check=True).stdout
    return dict(line.split(":", 1) for line in out.splitlines() if ":" in line)


def page_ink(path, tmp_path):
    """Fraction of non-white pixels of each page, rendered at low resolution."""
    prefix = str(tmp_path / "page")
    subprocess.run(["pdftoppm", "-r", "20", "-gray", path, prefix], check=True)
    ink = []
    for name in sorted(os.listdir(tmp_path)):
        if name.startswith("page") and name.endswith(".pgm"):
            with open(tmp_path / name, "rb") as f:
                data = f.read()
            # Binary PGM: header "P5\n<w> <h>\n<max>\n", then one byte per pixel.
            parts = data.split(b"\n", 3)
            w, h = map(int, parts[1].split())
            pixels = np.frombuffer(parts[3][: w * h], dtype=np.uint8)
            ink.append(float(np.mean(pixels < 200)))
    return ink


COMMON = ["summary", "module graph", "limits", "workspace", "payload", "parallel module", "joint swing",
          "actuator swing"]


# Pages: summary, graph, limits; workspace and payload per end effector; one per parallel module,
# independent joint and actuator; one task-space page per end effector (three joints or more).
@pytest.mark.parametrize("model,extra,pages,sections", [
    (LEG, ["--joint-limits", LEG_LIMITS, "--samples", "800"], 3 + 2 + 3 + 6 + 6 + 1, COMMON + ["task swing"]),
    # The knee's link origins and centres of mass lie on its axis: analyse the ankle point instead.
    (KNEE, ["--samples", "300", "--end-effector", "LLKnee_Link@0.42,0,0.0015"], 3 + 2 + 1 + 1 + 1, COMMON),
], ids=["rh5_leg", "lambda"])
def test_report_has_every_section_and_no_blank_page(model, extra, pages, sections, tmp_path):
    pdf = str(tmp_path / "report.pdf")
    r = analyze(*model, "-o", pdf, *extra)
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stderr
    info = pdfinfo(pdf)
    assert int(info["Pages"]) == pages, info
    keywords = info.get("Keywords", "")
    for s in sections:
        assert s in keywords, (s, keywords)
    assert "spindle" in info.get("Creator", "")
    ink = page_ink(pdf, tmp_path)
    assert len(ink) == pages
    # A page with only a title and caption has well under 1 % ink; every figure page has more.
    assert min(ink) > 0.01, ink


@pytest.mark.parametrize("args,expect", [
    (["no_such_model.smurf"], "no_such_model.smurf"),
    ([KNEE[0], model_path("spindle/README.md")], "README.md"),
    ([*KNEE, "--end-effector", "no_such_link"], "no_such_link"),
    ([*KNEE, "--joint-limits", "missing_limits.yml"], "missing_limits.yml"),
    ([*KNEE, "--samples", "0"], "--samples"),
    ([*KNEE, "--end-effector", "LLKnee_Link@1,2"], "X,Y,Z"),
])
def test_bad_input_is_one_line_and_a_nonzero_exit(args, expect, tmp_path):
    r = analyze(*args, "-o", str(tmp_path / "r.pdf"))
    assert r.returncode != 0
    lines = [l for l in r.stderr.splitlines() if l.strip()]
    assert len(lines) == 1, r.stderr
    assert expect in lines[0] and "Traceback" not in r.stderr
    assert not (tmp_path / "r.pdf").exists()
