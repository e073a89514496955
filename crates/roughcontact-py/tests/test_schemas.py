"""The CLI's JSON outputs validate against the JSON Schemas `roughcontact schema` writes
(the reference validator: the `jsonschema` package, draft 2020-12), and a changed output
fails: a document without its schema_version or with a field of the wrong type does not
validate."""

import json
import os
import subprocess
from pathlib import Path

import jsonschema
import pytest

ROOT = Path(__file__).resolve().parents[3]
BIN = os.environ.get("ROUGHCONTACT_BIN", str(ROOT / "target" / "release" / "roughcontact"))
TABLE1 = str(ROOT / "examples" / "table1.toml")
THERMAL = str(ROOT / "examples" / "table1-thermal.toml")


def run(*args):
    return subprocess.run([BIN, *args], check=True, capture_output=True, text=True).stdout


def schema(name):
    return json.loads(run("schema", name))


CASES = [
    ("hertz", ["hertz", TABLE1]),
    ("solve", ["solve", TABLE1]),
    ("solve", ["solve", TABLE1, "--model", "approx"]),
    ("compare", ["compare", TABLE1, "--summit-radius", "20um", "--summit-density", "2000/mm^2"]),
    ("thermal", ["thermal", THERMAL]),
    ("thermal", ["thermal", THERMAL, "--gas", "helium", "--gas-pressure", "100torr", "--temperature", "300K",
                 "--solid-molar-mass", "55.85g/mol"]),
    ("gas", ["gas", "--gas", "argon", "--temperature", "300K", "--gas-pressure", "1atm"]),
    ("materials", ["materials"]),
    ("uncertainty", ["uncertainty", str(ROOT / "examples" / "table1-uncertainty.toml"), "--samples", "32"]),
    ("calibrate", ["calibrate", THERMAL, "--data", str(ROOT / "examples" / "table1-synthetic-measurements.csv"),
                   "--fit", "vickers_c1=uniform:1GPa:20GPa", "--model-error", "learned", "--map-only",
                   "--predict", "load=5N:2kN:log:4"]),
    ("validate-calibration", ["validate", "calibration",
                              str(ROOT / "data" / "conforming-vacuum-hegazy1985.csv")]),
    ("validate-thermal", ["validate", "thermal", str(ROOT / "data" / "nonconforming-vacuum-bahrami2004.csv")]),
]


@pytest.mark.parametrize("name,args", CASES, ids=[" ".join(a[:1] + a[2:]) for _, a in CASES])
def test_outputs_validate_against_their_schema(name, args):
    document = json.loads(run(*args, "--format", "json"))
    jsonschema.Draft202012Validator(schema(name)).validate(document)


def test_each_sweep_row_validates():
    rows = run("sweep", TABLE1, "--load", "10N:1kN:log:4", "--format", "jsonl").splitlines()
    validator = jsonschema.Draft202012Validator(schema("sweep-row"))
    assert len(rows) == 4
    for row in rows:
        validator.validate(json.loads(row))


def test_a_changed_output_does_not_validate():
    document = json.loads(run("hertz", TABLE1, "--format", "json"))
    validator = jsonschema.Draft202012Validator(schema("hertz"))
    without = {k: v for k, v in document.items() if k != "schema_version"}
    with pytest.raises(jsonschema.ValidationError, match="schema_version"):
        validator.validate(without)
    wrong = dict(document, alpha="large")
    with pytest.raises(jsonschema.ValidationError):
        validator.validate(wrong)
