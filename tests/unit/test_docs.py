"""Generated docs stay true to the code: the committed JSON Schema and docs/case-format.md."""

import json
import subprocess
import sys
from pathlib import Path

from sph_floating.case.loading import json_schema

REPO = Path(__file__).resolve().parents[2]
MAKE_CASE_DOCS = REPO / "scripts" / "make_case_docs.py"


def _make_case_docs(*args: str) -> str:
    # run as a script, not imported: tests do not import scripts/
    done = subprocess.run([sys.executable, str(MAKE_CASE_DOCS), "-o", "-", *args],
                          capture_output=True, text=True, check=True, cwd=REPO)
    return done.stdout


def test_committed_schema_is_what_sphfloat_schema_writes():
    committed = (REPO / "schema" / "case.schema.json").read_text()
    assert committed == json_schema() + "\n", (
        "schema/case.schema.json is stale: run `sphfloat schema -o schema/case.schema.json`")


def test_case_format_doc_is_up_to_date():
    committed = (REPO / "docs" / "case-format.md").read_text()
    assert committed == _make_case_docs(), (
        "docs/case-format.md is stale: run `python scripts/make_case_docs.py`")


def test_case_format_doc_lists_every_field_of_the_schema():
    schema = json.loads(json_schema())
    doc = (REPO / "docs" / "case-format.md").read_text()
    objects = [schema, *(d for d in schema["$defs"].values() if "properties" in d)]
    for obj in objects:
        for field in obj["properties"]:
            assert f"| `{field}` |" in doc, f"field {field!r} of {obj.get('title')} missing from the doc"


def test_generator_handles_shapes_the_case_models_do_not_use_yet(tmp_path):
    """Inline nested objects, Literal enums, allOf, $ref to a non-object, maps of numbers."""
    schema = {
        "title": "Case", "type": "object", "required": ["numerics"],
        "properties": {
            "numerics": {"$ref": "#/$defs/Numerics"},
            "preset": {"allOf": [{"$ref": "#/$defs/Scheme"}], "default": "doring", "description": "A | B"},
        },
        "$defs": {
            "Scheme": {"enum": ["doring", "recommended"], "type": "string"},
            "Numerics": {
                "type": "object",
                "properties": {
                    "diffusion": {"anyOf": [{"title": "Diffusion", "type": "object",
                                             "properties": {"delta": {"type": "number", "exclusiveMaximum": 1}}},
                                            {"type": "null"}], "default": None},
                    "weights": {"type": "object", "additionalProperties": {"type": "number"}},
                },
            },
        },
    }
    path = tmp_path / "schema.json"
    path.write_text(json.dumps(schema))
    doc = _make_case_docs("--schema", str(path))
    assert "| `preset` | one of `\"doring\"`, `\"recommended\"` | `\"doring\"` |  | A \\| B |" in doc
    assert "| `diffusion` | [Diffusion](#diffusion) or null | `null` |" in doc
    assert "## Diffusion\n\nPath: `numerics.diffusion`" in doc
    assert "| `delta` | number |  | < 1 |" in doc
    assert "| `weights` | map of name to number |" in doc
