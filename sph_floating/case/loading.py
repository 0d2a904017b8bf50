"""YAML loading, `--set PATH=VALUE` overrides and readable validation errors."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from ..errors import CaseError
from .models import Case

SCHEMA_MODELINE = "# yaml-language-server: $schema=../schema/case.schema.json"


class _SafeLoader(yaml.SafeLoader):
    """Safe YAML without aliases: anchors can blow up memory ("billion laughs")."""

    def compose_node(self, parent, index):  # noqa: D401
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            raise CaseError(f"line {event.start_mark.line + 1}: YAML aliases (*{event.anchor}) are not allowed in case files")
        return super().compose_node(parent, index)


def parse_overrides(items: list[str] | None) -> list[tuple[str, Any]]:
    """Parse `PATH=VALUE` strings; VALUE is read as YAML (numbers, lists, `auto`, ...)."""
    out = []
    for item in items or []:
        path, sep, raw = item.partition("=")
        path = path.strip()
        if not sep or not path or any(not part for part in path.split(".")):
            raise CaseError(f"--set {item!r}: expected PATH=VALUE, e.g. numerics.dx=0.01")
        try:
            value = yaml.load(raw, Loader=_SafeLoader) if raw.strip() else None
        except yaml.YAMLError as exc:
            raise CaseError(f"--set {item!r}: value is not valid YAML ({exc.__class__.__name__})") from None
        out.append((path, value))
    return out


def apply_overrides(data: dict, overrides: list[tuple[str, Any]]) -> dict:
    for path, value in overrides:
        node = data
        keys = path.split(".")
        for depth, key in enumerate(keys[:-1]):
            if isinstance(node, list):
                key = _list_index(node, key, keys[: depth + 1])
                node = node[key]
                continue
            if not isinstance(node, dict):
                raise CaseError(f"--set {path}: {'.'.join(keys[:depth])} is not a mapping")
            if node.get(key) is None:
                node[key] = {}
            node = node[key]
        last = keys[-1]
        if isinstance(node, list):
            node[_list_index(node, last, keys)] = value
        elif isinstance(node, dict):
            node[last] = value
        else:
            raise CaseError(f"--set {path}: {'.'.join(keys[:-1])} is not a mapping")
    return data


def _list_index(node: list, key: str, keys: list[str]) -> int:
    if not key.isdigit() or int(key) >= len(node):
        raise CaseError(f"--set {'.'.join(keys)}: {key!r} is not an index of a list of {len(node)}")
    return int(key)


def format_validation_error(exc: ValidationError) -> str:
    lines = []
    for err in exc.errors():
        path = ".".join(str(p) for p in err["loc"] if not _is_union_tag(p))
        msg = err["msg"].removeprefix("Value error, ")
        if err["type"] == "extra_forbidden":
            msg = "unknown key (check spelling; `sphfloat schema` lists the allowed keys)"
        elif err["type"] == "missing":
            msg = "required field is missing"
        value = err.get("input")
        shown = "" if err["type"] in ("missing",) or isinstance(value, dict) else f" (got {json.dumps(value, default=str)[:80]})"
        lines.append(f"{path}: {msg}{shown}" if path else msg)
    return "\n".join(lines)


def _is_union_tag(p) -> bool:
    # pydantic inserts the tag of a discriminated union or the branch of a Union into the path
    return isinstance(p, str) and (p in ("wedge", "box", "pierced_box", "polygon")
                                   or p.startswith(("float", "literal[", "constrained-float")))


def load_case_data(path: str | Path) -> dict:
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise CaseError(f"{path}: cannot read the case file ({exc.strerror})") from None
    try:
        data = yaml.load(text, Loader=_SafeLoader)
    except yaml.YAMLError as exc:
        raise CaseError(f"{path}: not valid YAML: {exc}") from None
    if not isinstance(data, dict):
        raise CaseError(f"{path}: a case file must be a YAML mapping, got {type(data).__name__}")
    return data


def validate_case(data: dict) -> Case:
    try:
        return Case.model_validate(data)
    except ValidationError as exc:
        raise CaseError(format_validation_error(exc)) from None


def load_case(path: str | Path, overrides: list[str] | None = None) -> Case:
    data = load_case_data(path)
    data = apply_overrides(data, parse_overrides(overrides))
    return validate_case(data)


def load_run_case(run_dir: str | Path, overrides: list[str] | None = None) -> tuple[Case, list[str]]:
    """A run directory's case.resolved.yaml, which records every numerics value of its run. A field
    it lacks was written before the field existed: it takes the behaviour of that time
    (schemes.BEFORE_THE_FIELD), not today's preset. Returns the case and a note per such field."""
    from .schemes import BEFORE_THE_FIELD

    path = Path(run_dir) / "case.resolved.yaml"
    data = load_case_data(path)
    numerics = data.get("numerics")
    notes = []
    if isinstance(numerics, dict):
        for field, value in BEFORE_THE_FIELD.items():
            if field not in numerics:
                numerics[field] = value
                notes.append(f"{path}: no numerics.{field} (written before it existed): read as '{value}', "
                             "what that run ran with")
    data = apply_overrides(data, parse_overrides(overrides))
    return validate_case(data), notes


def case_to_yaml(case: Case) -> str:
    return yaml.safe_dump(case.model_dump(mode="json", exclude_none=True), sort_keys=False)


def json_schema() -> str:
    return json.dumps(Case.model_json_schema(), indent=2)
