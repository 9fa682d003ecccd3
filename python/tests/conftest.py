"""Shared fixtures: the bundled models and the C++ command-line tool, whose JSON output is the
C++ reference the bindings are compared with."""

import json
import os
import subprocess

import numpy as np
import pytest

import spindle

MODELS = os.environ.get("SPINDLE_MODELS_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "models"))
CLI = os.environ.get("SPINDLE_CLI", "")

HYBRID = {
    # name: (urdf, submechanisms, a valid y)
    "rh5_leg": ("dfki-hyrodyn/robot/leg/urdf/leg.urdf", "arc-opt-wbc/models/rh5/hyrodyn/rh5_single_leg_hybrid.yml",
                [0.1, -0.2, 0.1, 0.5, 0.1, -0.15]),
    "lambda": ("arc-opt-wbc/models/rh5/hyrodyn/LLKnee.urdf", "spindle/rh5_knee_lambda.yml", [0.7]),
}


def model_path(relative: str) -> str:
    return os.path.join(MODELS, relative)


@pytest.fixture(params=sorted(HYBRID))
def hybrid(request):
    urdf, yml, y = HYBRID[request.param]
    hm = spindle.load_hybrid(model_path(urdf), model_path(yml))
    return request.param, hm, (model_path(urdf), model_path(yml)), np.array(y)


def run_cli(*args: str) -> dict:
    if not CLI:
        pytest.fail("SPINDLE_CLI is not set: run the tests through ctest, which sets it")
    out = subprocess.run([CLI, *args, "--json"], capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def vec(x) -> str:
    return ",".join(repr(float(v)) for v in np.ravel(x))
