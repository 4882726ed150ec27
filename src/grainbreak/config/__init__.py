"""The configuration: its one declaration (schema: typed models, from which the JSON schema file is
generated) and its validation with one-line errors and defaults filled in (validate)."""

from ..core.lazy import exports

__all__, __getattr__, __dir__ = exports(__name__, {
    "schema": ["Config", "json_schema"],
    "validate": ["load_config", "validate_config"],
})
