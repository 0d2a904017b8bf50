"""Case files: pydantic models, YAML loading, dotted overrides, JSON Schema."""

from .loading import CaseError, load_case, parse_overrides
from .models import Case

__all__ = ["Case", "CaseError", "load_case", "parse_overrides"]
